/* See fixtures.h. */
#define _POSIX_C_SOURCE 200809L
#include <locale.h>
#include "fixtures.h"

#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <string.h>

static char g_dir[64];

void nb_test_dir_make(const char *tag)
{
    snprintf(g_dir, sizeof g_dir, "/tmp/nb_%.20s_XXXXXX", tag);
    if (!mkdtemp(g_dir)) { perror(g_dir); exit(1); }
}

void nb_test_dir_remove(void)
{
    char cmd[128];
    if (!g_dir[0]) return;
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
    if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", g_dir);
}

const char *nb_test_dir(void) { return g_dir; }

const char *nb_test_in_dir(const char *name)
{
    static char buf[4][256];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", g_dir, name);
    return buf[k];
}

static int g_grown_outputs = NB_CONTROLLER_NUM_OUTPUTS;   /* nb_test_grown_genome_shape sets it for one call */

static void grown_config(nb_neat_config *cfg, int num_inputs)
{
    nb_neat_config_default(cfg);
    cfg->pop_size = 32;
    cfg->num_inputs = num_inputs;
    cfg->num_outputs = g_grown_outputs;
    cfg->add_node_prob = 0.6;
    cfg->add_conn_prob = 0.9;
    cfg->target_species = 3;
}

static nb_pop *grown_pop(uint64_t seed, int gens, int num_inputs)
{
    nb_neat_config cfg;
    nb_pop *p = NULL;
    char msg[256];
    int g, i;
    grown_config(&cfg, num_inputs);
    ck_assert_msg(nb_pop_create(&cfg, seed, &p, msg, sizeof msg) == NB_OK, "%s", msg);
    for (g = 0; g < gens; g++) {
        for (i = 0; i < nb_pop_size(p); i++) {
            const nb_genome *ge = nb_pop_genome(p, i);
            ck_assert_int_eq(nb_pop_set_fitness(p, i, nb_genome_num_nodes(ge) + 0.1 * nb_genome_num_conns(ge), NULL, 0), NB_OK);
        }
        ck_assert_msg(nb_pop_advance(p, msg, sizeof msg) == NB_OK, "%s", msg);
    }
    return p;
}

nb_pop *nb_test_grown_pop(uint64_t seed, int gens) { return grown_pop(seed, gens, NB_CONTROLLER_NUM_INPUTS); }

nb_genome *nb_test_grown_genome(uint64_t seed, int gens)
{
    return nb_test_grown_genome_inputs(seed, gens, NB_CONTROLLER_NUM_INPUTS);
}

nb_genome *nb_test_grown_genome_shape(uint64_t seed, int gens, int num_inputs, int num_outputs)
{
    nb_genome *g;
    g_grown_outputs = num_outputs;
    g = nb_test_grown_genome_inputs(seed, gens, num_inputs);
    g_grown_outputs = NB_CONTROLLER_NUM_OUTPUTS;
    return g;
}

nb_genome *nb_test_grown_genome_inputs(uint64_t seed, int gens, int num_inputs)
{
    nb_neat_config cfg;
    nb_genome *out = NULL;
    nb_pop *p;
    char msg[256];
    int i, best = 0;
    if (gens == 0) {
        grown_config(&cfg, num_inputs);
        ck_assert_msg(nb_genome_create_minimal(&cfg, seed, &out, msg, sizeof msg) == NB_OK, "%s", msg);
        return out;
    }
    p = grown_pop(seed, gens, num_inputs);
    for (i = 1; i < nb_pop_size(p); i++)
        if (nb_genome_num_conns(nb_pop_genome(p, i)) > nb_genome_num_conns(nb_pop_genome(p, best))) best = i;
    ck_assert_int_eq(nb_genome_clone(nb_pop_genome(p, best), &out, NULL, 0), NB_OK);
    nb_pop_destroy(p);
    return out;
}

int nb_test_decimal_comma(const char *what)
{
    if (setlocale(LC_NUMERIC, "de_DE.UTF-8") || setlocale(LC_NUMERIC, "fr_FR.UTF-8"))
        return 1;
    printf("SKIPPED: %s: no locale with a decimal comma installed (make deps generates de_DE.UTF-8)\n", what);
    return 0;
}

void nb_test_c_numeric(void) { setlocale(LC_NUMERIC, "C"); }

int nb_test_capture(const char *cmd, char **out)
{
    FILE *p = popen(cmd, "r");
    size_t cap = 1 << 16, len = 0, n;
    char *buf = (char *)malloc(cap);
    int st;
    if (!p || !buf) {
        fprintf(stderr, "nb_test_capture: cannot run %s\n", cmd);
        exit(1);
    }
    while ((n = fread(buf + len, 1, cap - len - 1, p)) > 0) {
        len += n;
        if (cap - len < 1024) {
            char *bigger = (char *)realloc(buf, cap *= 2);
            if (!bigger) {
                fprintf(stderr, "nb_test_capture: out of memory\n");
                exit(1);
            }
            buf = bigger;
        }
    }
    buf[len] = 0;
    st = pclose(p);
    *out = buf;
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}


char *nb_test_slurp(const char *path)
{
    char *t = NULL;
    ck_assert_msg(nb_file_read(path, &t, NULL, NULL, 0) == NB_OK, "cannot read %s", path);
    return t;
}

char *nb_test_stats_no_timing(const char *dir)
{
    char path[512];
    snprintf(path, sizeof path, "%s/stats.csv", dir);
    return nb_test_stats_file_no_timing(path);
}

char *nb_test_stats_file_no_timing(const char *path)
{
    char *t, *out, *line, *save = NULL;
    size_t n = 0;
    t = nb_test_slurp(path);
    out = calloc(strlen(t) + 1, 1);
    ck_assert_ptr_nonnull(out);
    for (line = strtok_r(t, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        int commas = 0;
        char *p;
        for (p = line; *p; p++)
            if (*p == ',' && ++commas == 10) { *p = 0; break; }
        n += (size_t)sprintf(out + n, "%s\n", line);
    }
    nb_free(t);
    return out;
}

const char *nb_test_bin(void)
{
    const char *b = getenv("NB_BIN");
    return b ? b : "build/bin";
}

int nb_test_sh(const char *fmt)
{
    char cmd[4096];
    size_t n = 0;
    const char *p;
    for (p = fmt; *p && n + 512 < sizeof cmd; p++) {
        if (*p == '@') n += (size_t)snprintf(cmd + n, sizeof cmd - n, "%s", nb_test_bin());
        else cmd[n++] = *p;
    }
    cmd[n] = 0;
    return system(cmd);
}

void nb_test_trial_config_refused(const nb_trial_config *tc, const char *a, const char *b)
{
    char msg[512];
    ck_assert_int_eq(nb_trial_config_validate(tc, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, a) && strstr(msg, b), "refused, but the message does not name '%s' and '%s': %s", a, b, msg);
}
