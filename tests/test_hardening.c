/* What a hostile tester found (issue 17), one test per finding, each written to fail on the code
 * before its fix: a champion read through a pipe or a FIFO (read once, the right body), unchecked
 * numbers in a checkpoint, quadratic time on large genomes, special files and the document size
 * limit, leaks on error paths (run under `make asan-test`, where LeakSanitizer is on), duplicate
 * JSON members, non-UTF-8 file names in JSON output; and the messages that named no field.
 * Needs NB_BIN (set by make test) pointing at the built programs; runs from the repository root. */
#include "support/fixtures.h"
#include "neatbiped/neatbiped.h"
#include "../lib/neat/neat_internal.h"

#include <check.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define CHAMP "data/champions/v6/male-p50.json"
#if defined(__GNUC__)
#define NB_TEST_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define NB_TEST_PRINTF(a, b)
#endif

static char g_bin[1200], g_root[1024];

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void setup(void)
{
    const char *b = getenv("NB_BIN");
    nb_test_dir_make("harden");
    ck_assert_ptr_nonnull(getcwd(g_root, sizeof g_root));
    b = b ? b : "build/bin";
    if (b[0] == '/') snprintf(g_bin, sizeof g_bin, "%s", b);
    else snprintf(g_bin, sizeof g_bin, "%s/%s", g_root, b);
}

static void teardown(void) { nb_test_dir_remove(); }

/* Runs a shell command (stdout and stderr together into *out, caller frees); the exit status. */
static int run(char **out, const char *fmt, ...) NB_TEST_PRINTF(2, 3);
static int run(char **out, const char *fmt, ...)
{
    char cmd[16384];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd - 8, fmt, ap);
    va_end(ap);
    strcat(cmd, " 2>&1");
    return nb_test_capture(cmd, out);
}

/* The command's status must be want and its output must hold every needle (NULL-terminated). */
static void expect(int want, const char *const *needles, const char *fmt, ...) NB_TEST_PRINTF(3, 4);
static void expect(int want, const char *const *needles, const char *fmt, ...)
{
    char cmd[16384], *out = NULL;
    va_list ap;
    int st, k;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    st = run(&out, "%s", cmd);
    for (k = 0; needles && needles[k]; k++)
        if (!strstr(out, needles[k])) break;
    if (st != want || (needles && needles[k]))
        ck_abort_msg("%s\nstatus %d (want %d), output:\n%s\n(want to find: %s)", cmd, st, want, out,
                     needles && needles[k] ? needles[k] : "-");
    if (strstr(out, "LeakSanitizer") || strstr(out, "runtime error"))
        ck_abort_msg("%s: a sanitizer report:\n%s", cmd, out);
    free(out);
}
#define NEEDLES(...) ((const char *const[]){__VA_ARGS__, NULL})

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    ck_assert_msg(f != NULL, "%s: %s", path, strerror(errno));
    ck_assert_int_eq(fputs(text, f) >= 0, 1);
    ck_assert_int_eq(fclose(f), 0);
}

static char *read_text(const char *path)
{
    char *t = NULL, msg[512];
    ck_assert_msg(nb_file_read(path, &t, NULL, msg, sizeof msg) == NB_OK, "%s", msg);
    return t;
}

/* text with the first occurrence of `from` replaced by `to` (caller frees) */
static char *replace(const char *text, const char *from, const char *to)
{
    const char *at = strstr(text, from);
    char *r;
    ck_assert_msg(at != NULL, "'%s' not found", from);
    r = malloc(strlen(text) - strlen(from) + strlen(to) + 1);
    ck_assert_ptr_nonnull(r);
    sprintf(r, "%.*s%s%s", (int)(at - text), text, to, at + strlen(from));
    return r;
}

/* The value of "key": (the first one) replaced by value, up to the next ',' or '}'. */
static char *set_value(const char *text, const char *key, const char *value)
{
    char pat[128], *r;
    const char *at, *end;
    snprintf(pat, sizeof pat, "\"%s\":", key);
    at = strstr(text, pat);
    ck_assert_msg(at != NULL, "no %s in the document", pat);
    at += strlen(pat);
    while (*at == ' ') at++;
    end = at + strcspn(at, ",}\n");
    r = malloc(strlen(text) + strlen(value) + 1);
    ck_assert_ptr_nonnull(r);
    sprintf(r, "%.*s%s%s", (int)(at - text), text, value, end);
    return r;
}

/* ------------------------------------------------------------------ bug 1: read every input once */

/* A champion through a pipe and a FIFO: the programs opened the file twice (the genome, then the
 * morphology and trial settings), so a pipe's second read was empty (the wrong body, the default
 * trial; nbexport: "malformed JSON") and a FIFO's second open() blocked for ever. */
START_TEST(test_champion_through_pipe_and_fifo)
{
    char fifo[600], *direct = NULL, *piped = NULL;
    snprintf(fifo, sizeof fifo, "%s", nb_test_in_dir("champ.fifo"));
    ck_assert_int_eq(mkfifo(fifo, 0600), 0);
    /* the piped replay repeats the file's replay: the same body, the same recorded trial */
    ck_assert_int_eq(run(&direct, "%s/replay " CHAMP " --seconds 1", g_bin), 0);
    ck_assert_int_eq(run(&piped, "cat " CHAMP " | %s/replay /dev/stdin --seconds 1", g_bin), 0);
    ck_assert_msg(strstr(piped, "/dev/stdin on male-p50 (harness 0): ") != NULL, "%s", piped);
    ck_assert_msg(strstr(piped, "records no") == NULL, "%s", piped);
    ck_assert_str_eq(strstr(piped, " on male-p50"), strstr(direct, " on male-p50"));
    free(direct);
    free(piped);
    /* a FIFO: one open, one read (a writer in the background; timeout in case the program blocks) */
    expect(0, NEEDLES(" on male-p50 (harness 0): walked"), "cat " CHAMP " > %s & timeout 60 %s/replay %s --seconds 0.2; s=$?; "
           "timeout 5 cat %s > /dev/null 2>&1; wait; exit $s", fifo, g_bin, fifo, fifo);
    expect(0, NEEDLES("default scales of male-p50"), "cat " CHAMP " > %s & timeout 60 %s/nbexport %s -o %s; s=$?; "
           "timeout 5 cat %s > /dev/null 2>&1; wait; exit $s", fifo, g_bin, fifo, nb_test_in_dir("c.c"), fifo);
    expect(0, NEEDLES("default scales of male-p50"), "cat " CHAMP " | %s/nbexport /dev/stdin -o %s", g_bin,
           nb_test_in_dir("d.c"));
    expect(0, NEEDLES(" on male-p50: ", "end: t="), "cat " CHAMP " > %s & timeout 60 %s/embed_loop %s --seconds 0.2; s=$?; "
           "timeout 5 cat %s > /dev/null 2>&1; wait; exit $s", fifo, g_bin, fifo, fifo);
    /* a config through a pipe: evolve reads it once too */
    expect(0, NEEDLES("population 8"), "cat data/configs/paper.json | %s/evolve --config /dev/stdin --pop 8 --gens 1 "
           "--trial-seconds 0.1 --out %s", g_bin, nb_test_in_dir("piped-run"));
}
END_TEST

/* ------------------------------------------------------------------ bug 2: a checkpoint's numbers */

/* evolve --resume cast a checkpoint's "evaluations", "champion_generation", "gens" and
 * "checkpoint_every" to long / int unchecked (3e9 and 1e308 are undefined behaviour; the next
 * checkpoint held -2147483648) and read "seed": "abc" as 0. Each is refused now, naming the field;
 * nothing of the run is changed. */
START_TEST(test_checkpoint_numbers_checked)
{
    static const struct { const char *key, *value, *needle; } bad[] = {
        {"evaluations", "1e308", "\"evaluations\" = 1e+308"},
        {"evaluations", "-3", "\"evaluations\" = -3"},
        {"evaluations", "2.5", "\"evaluations\" = 2.5"},
        {"champion_generation", "3e9", "\"champion_generation\" = 3000000000"},
        {"gens", "3e9", "\"gens\" = 3000000000"},
        {"gens", "0", "\"gens\" = 0"},
        {"checkpoint_every", "1e308", "\"checkpoint_every\" = 1e+308"},
        {"seed", "\"abc\"", "\"seed\" = \"abc\""},
        {"seed", "\"-1\"", "\"seed\" = \"-1\""},
        {"seed", "\"18446744073709551616\"", "\"seed\" = \"18446744073709551616\""},
        {"wall_time_s", "-1", "\"wall_time_s\" = -1"},
        {"version", "1.5", "version"},
    };
    char run_dir[600], ck[700], *orig, *out = NULL;
    size_t k;
    snprintf(run_dir, sizeof run_dir, "%s", nb_test_in_dir("run"));
    ck_assert_int_eq(run(&out, "%s/evolve --pop 8 --gens 1 --trial-seconds 0.1 --quiet --out %s", g_bin, run_dir), 0);
    free(out);
    snprintf(ck, sizeof ck, "%s/checkpoint.json", run_dir);
    orig = read_text(ck);
    for (k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        char *t = set_value(orig, bad[k].key, bad[k].value), *after;
        write_file(ck, t);
        expect(1, NEEDLES("evolve: resume: ", ck, bad[k].needle), "%s/evolve --resume --gens 2 --quiet --out %s", g_bin, run_dir);
        after = read_text(ck);
        ck_assert_msg(strcmp(after, t) == 0, "the refused checkpoint was changed (%s)", bad[k].key);
        nb_free(after);
        free(t);
    }
    /* the checkpoint as written resumes */
    write_file(ck, orig);
    expect(0, NULL, "%s/evolve --resume --gens 2 --quiet --out %s", g_bin, run_dir);
    nb_free(orig);
}
END_TEST

/* ------------------------------------------------------------------ bug 3: large genomes */

/* A valid genome of h hidden neurons (markers spread out, so no lookup can guess an index from a
 * marker), each fed by an input and feeding an output: 2h connections. Caller frees. */
static char *big_genome_json(int h)
{
    size_t cap = (size_t)h * 240 + 4096, n = 0;
    char *t = malloc(cap);
    int i, k, nf = 2 + NB_CONTROLLER_NUM_INPUTS + NB_CONTROLLER_NUM_OUTPUTS;
    ck_assert_ptr_nonnull(t);
    n += (size_t)sprintf(t + n, "{\"schema\":\"neatbiped.genome\",\"version\":1,\"num_inputs\":%d,\"num_outputs\":%d,\"nodes\":[",
                         NB_CONTROLLER_NUM_INPUTS, NB_CONTROLLER_NUM_OUTPUTS);
    for (i = 0; i < nf; i++)
        n += (size_t)sprintf(t + n, "%s{\"marker\":%d,\"kind\":\"%s\",\"born\":0}", i ? "," : "", i,
                             i < 2 ? "bias" : i < 2 + NB_CONTROLLER_NUM_INPUTS ? "input" : "output");
    for (i = 0; i < h; i++)
        n += (size_t)sprintf(t + n, ",{\"marker\":%d,\"kind\":\"hidden\",\"born\":1}", nf + 1000 * i + (i * 7919) % 997);
    n += (size_t)sprintf(t + n, "],\"conns\":[");
    for (i = 0, k = 0; i < h; i++) {
        int m = nf + 1000 * i + (i * 7919) % 997;
        n += (size_t)sprintf(t + n, "%s{\"marker\":%d,\"from\":%d,\"to\":%d,\"weight\":0.001,\"born\":1}", i ? "," : "", k++,
                             2 + i % NB_CONTROLLER_NUM_INPUTS, m);
        n += (size_t)sprintf(t + n, ",{\"marker\":%d,\"from\":%d,\"to\":%d,\"weight\":-0.002,\"born\":1}", k++, m,
                             2 + NB_CONTROLLER_NUM_INPUTS + i % NB_CONTROLLER_NUM_OUTPUTS);
    }
    sprintf(t + n, "]}");
    return t;
}

/* The node index of every marker, by a plain scan (what nb__genome_find_node must agree with). */
static int scan_node(const nb_genome *g, uint32_t marker)
{
    int i;
    for (i = 0; i < g->num_nodes; i++)
        if (g->nodes[i].marker == marker) return i;
    return -1;
}

/* Loading was quadratic: each connection was compared with every other one (duplicate edges), and
 * every endpoint lookup was a binary search from scratch. 100,000 hidden neurons and 200,000
 * connections took minutes; now a second or two (under ASan too). */
START_TEST(test_large_genome_loads_in_n_log_n)
{
    char *t = big_genome_json(100000), msg[512];
    nb_genome *g = NULL;
    double t0 = now_s(), dt;
    int i;
    nb_status s = nb_genome_from_json(t, &g, msg, sizeof msg);
    dt = now_s() - t0;
    free(t);
    ck_assert_msg(s == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_genome_num_nodes(g), 100000 + 17);
    ck_assert_int_eq(nb_genome_num_conns(g), 200000);
    ck_assert_msg(dt < 20.0, "loading 100000 neurons took %.1f s", dt);
    fprintf(stderr, "test_large_genome_loads_in_n_log_n: %.2f s\n", dt);
    /* every lookup agrees with a plain scan, also for markers that are absent */
    for (i = 0; i < g->num_nodes; i += 97) {
        ck_assert_int_eq(nb__genome_find_node(g, g->nodes[i].marker), i);
        ck_assert_int_eq(nb__genome_find_node(g, g->nodes[i].marker + 1), scan_node(g, g->nodes[i].marker + 1));
    }
    for (i = 0; i < g->num_conns; i += 101) {
        nb_conn_info c;
        ck_assert_int_eq(nb_genome_conn(g, i, &c, NULL, 0), NB_OK);
        ck_assert_int_eq(c.from, scan_node(g, g->conns[i].from));
        ck_assert_int_eq(c.to, scan_node(g, g->conns[i].to));
    }
    nb_genome_destroy(g);
    g = NULL;
    /* a duplicate edge among many is found, and named as before: the pair of the lowest marker */
    {
        char *u = big_genome_json(3000), from[96], to[96], *v;
        int m11 = 17 + 1000 * 11 + (11 * 7919) % 997;
        snprintf(from, sizeof from, "{\"marker\":22,\"from\":2,\"to\":%d,", m11);
        snprintf(to, sizeof to, "{\"marker\":22,\"from\":2,\"to\":17,");
        v = replace(u, from, to);   /* 22 joins 2 -> 17, as 0 does */
        ck_assert_int_eq(nb_genome_from_json(v, &g, msg, sizeof msg), NB_ERR_SCHEMA);
        ck_assert_msg(strstr(msg, "connections 0 and 22 both join 2 -> 17"), "%s", msg);
        free(u);
        free(v);
    }
    nb_genome_destroy(g);
}
END_TEST

/* After a genome with a node index is changed (a mutation inserts a neuron, shifting the others),
 * lookups stay right: a stale index entry is never believed. */
START_TEST(test_node_index_survives_mutation)
{
    char *t = big_genome_json(600), msg[512];
    nb_genome *g = NULL;
    nb_neat_config cfg;
    nb_innov_table tab;
    nb_rng rng;
    int round, i;
    ck_assert_msg(nb_genome_from_json(t, &g, msg, sizeof msg) == NB_OK, "%s", msg);
    free(t);
    nb_neat_config_default(&cfg);
    cfg.num_inputs = NB_CONTROLLER_NUM_INPUTS;
    cfg.num_outputs = NB_CONTROLLER_NUM_OUTPUTS;
    memset(&tab, 0, sizeof tab);
    tab.next_node = 2000000;
    tab.next_conn = 2000000;
    nb_rng_seed(&rng, 7, 1);
    for (round = 0; round < 300; round++) {
        ck_assert_int_eq(nb__mutate_add_node(g, &rng, &tab, 2), 0);
        if (round % 3 == 0) ck_assert_int_eq(nb__mutate_remove_conn(g, &rng), 0);
        for (i = 0; i < g->num_nodes; i += 7)
            ck_assert_int_eq(nb__genome_find_node(g, g->nodes[i].marker), i);
    }
    ck_assert_int_eq(nb__genome_check(g, msg, sizeof msg), NB_OK);
    nb__innov_free(&tab);
    nb_genome_destroy(g);
}
END_TEST

/* Limits (docs/formats.md): more neurons than NB_MAX_GENOME_NODES are refused before anything is
 * built, naming the limit. */
START_TEST(test_genome_limits)
{
#ifndef NB_MAX_GENOME_NODES
    ck_abort_msg("no NB_MAX_GENOME_NODES: the genome loader states no limit");
#else
    size_t n = (size_t)NB_MAX_GENOME_NODES + 1, i, at;
    char *t = malloc(2 * n + 256), msg[512];
    nb_genome *g = NULL;
    ck_assert_ptr_nonnull(t);
    at = (size_t)sprintf(t, "{\"schema\":\"neatbiped.genome\",\"version\":1,\"num_inputs\":1,\"num_outputs\":1,\"conns\":[],\"nodes\":[");
    for (i = 0; i < n; i++) {
        t[at++] = '0';
        t[at++] = ',';
    }
    strcpy(t + at - 1, "]}");
    ck_assert_int_eq(nb_genome_from_json(t, &g, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_msg(strstr(msg, "1000001 nodes: a genome may have at most 1000000 (NB_MAX_GENOME_NODES)"), "%s", msg);
    ck_assert_ptr_null(g);
    free(t);
#endif
}
END_TEST

/* ------------------------------------------------------------------ bug 4: special files, size */

/* /dev/zero and /dev/urandom were read up to 2 GiB (2.1 GB resident) before "file larger than 2
 * GiB"; a folder gave "read error". Devices and folders are refused before they are opened. */
START_TEST(test_special_files_refused)
{
    static const char *const devs[] = {"/dev/zero", "/dev/urandom", "/dev/null"};
    char *text = NULL, msg[512];
    size_t k;
    for (k = 0; k < sizeof devs / sizeof devs[0]; k++) {
        double t0 = now_s();
        nb_status s = nb_file_read(devs[k], &text, NULL, msg, sizeof msg);
        ck_assert_msg(s == NB_ERR_IO && strstr(msg, devs[k]) && strstr(msg, "is a character device, not a regular file or a pipe"),
                      "%s: status %d: %s", devs[k], s, msg);
        ck_assert_msg(now_s() - t0 < 1.0, "%s: %.1f s to refuse", devs[k], now_s() - t0);
        ck_assert_ptr_null(text);
    }
    ck_assert_int_eq(nb_file_read(nb_test_dir(), &text, NULL, msg, sizeof msg), NB_ERR_IO);
    ck_assert_msg(strstr(msg, ": is a folder, not a file"), "%s", msg);
    expect(1, NEEDLES("replay: /dev/zero: is a character device"), "timeout 20 %s/replay /dev/zero", g_bin);
    expect(1, NEEDLES("motifs: /dev/urandom: is a character device"), "timeout 20 %s/motifs /dev/urandom", g_bin);
    expect(1, NEEDLES("is a folder, not a file"), "%s/nbexport %s -o %s", g_bin, nb_test_dir(), nb_test_in_dir("x.c"));
}
END_TEST

/* A document larger than the limit is refused before it is read (a regular file, by its size) or as
 * soon as a pipe has given more; the environment's NB_MAX_DOCUMENT_BYTES sets the limit. */
START_TEST(test_document_size_limit)
{
    char *text = NULL, msg[512], big[4097], path[600];
    nb_status s;
    snprintf(path, sizeof path, "%s", nb_test_in_dir("big.json"));
    memset(big, ' ', 4096);
    big[0] = '{';
    big[4095] = '}';
    big[4096] = '\0';
    write_file(path, big);
    setenv("NB_MAX_DOCUMENT_BYTES", "4095", 1);
    s = nb_file_read(path, &text, NULL, msg, sizeof msg);
    ck_assert_msg(s == NB_ERR_IO && strstr(msg, "4096 bytes, more than a document may be (4095 bytes: NB_MAX_DOCUMENT_BYTES)"),
                  "status %d: %s", s, msg);
    ck_assert_ptr_null(text);
    setenv("NB_MAX_DOCUMENT_BYTES", "4096", 1);
    ck_assert_int_eq(nb_file_read(path, &text, NULL, msg, sizeof msg), NB_OK);
    nb_free(text);
    setenv("NB_MAX_DOCUMENT_BYTES", "4k", 1);
    ck_assert_int_eq(nb_file_read(path, &text, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "NB_MAX_DOCUMENT_BYTES = '4k' is not a whole number of bytes"), "%s", msg);
    unsetenv("NB_MAX_DOCUMENT_BYTES");
    /* through a pipe, and in the programs */
    expect(1, NEEDLES("/dev/stdin: more than a document may be (1000 bytes: NB_MAX_DOCUMENT_BYTES)"),
           "cat " CHAMP " | NB_MAX_DOCUMENT_BYTES=1000 %s/replay /dev/stdin", g_bin);
    expect(1, NEEDLES(CHAMP ": ", "bytes, more than a document may be (1000 bytes: NB_MAX_DOCUMENT_BYTES)"),
           "NB_MAX_DOCUMENT_BYTES=1000 %s/nbexport " CHAMP " -o %s", g_bin, nb_test_in_dir("x.c"));
    /* a NUL byte inside a document: the reader would stop there and ignore the rest */
    {
        static const char doc[] = "{\"schema\":\"neatbiped.config\",\"version\":1}\0{\"pop_size\":-5}";
        const char *p = nb_test_in_dir("nul.json");
        FILE *f = fopen(p, "wb");
        ck_assert_ptr_nonnull(f);
        fwrite(doc, 1, sizeof doc - 1, f);
        fclose(f);
        ck_assert_int_eq(nb_neat_config_load(p, &(nb_neat_config){0}, msg, sizeof msg), NB_ERR_PARSE);
        ck_assert_msg(strstr(msg, "a NUL byte at offset 41"), "%s", msg);
    }
}
END_TEST

/* ------------------------------------------------------------------ bug 5: leaks on error paths */

/* replay skipped cJSON_Delete(doc) when a champion's recorded trial settings were refused; evolve's
 * error exits leaked too. Under `make asan-test` LeakSanitizer reports any leak, and expect()
 * fails on its report (and on the exit status it changes). */
START_TEST(test_error_exits_leak_free)
{
    char *champ = read_text(CHAMP), *bad = replace(champ, "\"trial\": {\"duration_s\":15", "\"trial\": {\"duration_s\":-1");
    char path[600], cfg[600];
    snprintf(path, sizeof path, "%s", nb_test_in_dir("bad-trial.json"));
    snprintf(cfg, sizeof cfg, "%s", nb_test_in_dir("bad.json"));
    write_file(path, bad);
    expect(1, NEEDLES("replay: ", "bad-trial.json: trial settings: ", "duration_s"), "%s/replay %s", g_bin, path);
    expect(1, NEEDLES("nbexport: ", "cannot open"), "%s/nbexport /nonexistent.json -o %s", g_bin, nb_test_in_dir("y.c"));
    free(bad);
    nb_free(champ);
    /* evolve: a refused config, a missing one, a bad morphology, a folder that cannot be used */
    write_file(cfg, "{\"neat\":{\"pop_size\":-1}}");
    expect(2, NEEDLES("pop_size"), "%s/evolve --config %s --gens 1 --out %s", g_bin, cfg, nb_test_in_dir("e1"));
    write_file(cfg, "{\"trial\":{\"duration_s\":-1}}");
    expect(2, NEEDLES("duration_s"), "%s/evolve --config %s --gens 1 --out %s", g_bin, cfg, nb_test_in_dir("e2"));
    expect(2, NEEDLES("cannot open"), "%s/evolve --config /nonexistent.json --gens 1 --out %s", g_bin, nb_test_in_dir("e3"));
    expect(2, NEEDLES("nobody"), "%s/evolve --morph nobody --gens 1 --out %s", g_bin, nb_test_in_dir("e4"));
    expect(1, NEEDLES("--resume: no checkpoint"), "%s/evolve --resume --out %s", g_bin, nb_test_in_dir("e5"));
    expect(1, NEEDLES("is not a folder"), "%s/evolve --gens 1 --out %s", g_bin, cfg);
    /* a refused config leaves no folder behind */
    ck_assert_int_ne(access(nb_test_in_dir("e1"), F_OK), 0);
    ck_assert_int_ne(access(nb_test_in_dir("e2"), F_OK), 0);
}
END_TEST

/* ------------------------------------------------------------------ bug 6: duplicate members */

/* Python's json took the last of two duplicate members, cJSON the first, so one file replayed on two
 * bodies. Every document with a duplicate member is refused, naming it and where it is. */
START_TEST(test_duplicate_members_refused)
{
    char *champ = read_text(CHAMP), *dup, msg[512];
    nb_genome *g = NULL;
    nb_neat_config cfg;
    char path[600];
    snprintf(path, sizeof path, "%s", nb_test_in_dir("dup.json"));
    /* a champion naming two bodies */
    dup = replace(champ, "\"morph\":", "\"morph\": \"female-p50\", \"morph\":");
    ck_assert_int_eq(nb_genome_from_json(dup, &g, msg, sizeof msg), NB_ERR_PARSE);
    ck_assert_msg(strstr(msg, "provenance: duplicate member \"morph\""), "%s", msg);
    write_file(path, dup);
    expect(1, NEEDLES("replay: ", "dup.json: provenance: duplicate member \"morph\""), "%s/replay %s", g_bin, path);
    expect(1, NEEDLES("nbexport: ", "dup.json: provenance: duplicate member \"morph\""), "%s/nbexport %s -o %s", g_bin, path,
           nb_test_in_dir("x.c"));
    expect(1, NEEDLES("embed_loop: ", "dup.json: provenance: duplicate member \"morph\""), "%s/embed_loop %s", g_bin, path);
    free(dup);
    /* in a genome's nodes */
    dup = replace(champ, "\"kind\":\"bias\"", "\"kind\":\"bias\",\"kind\":\"hidden\"");
    ck_assert_int_eq(nb_genome_from_json(dup, &g, msg, sizeof msg), NB_ERR_PARSE);
    ck_assert_msg(strstr(msg, "genome.nodes[0]: duplicate member \"kind\""), "%s", msg);
    free(dup);
    nb_free(champ);
    /* a NEAT config, a trial section (read by evolve and replay) */
    nb_neat_config_default(&cfg);
    ck_assert_int_eq(nb_neat_config_from_json("{\"neat\":{\"pop_size\":10,\"pop_size\":20}}", &cfg, msg, sizeof msg), NB_ERR_PARSE);
    ck_assert_msg(strstr(msg, "neat: duplicate member \"pop_size\""), "%s", msg);
    write_file(path, "{\"trial\":{\"duration_s\":1,\"duration_s\":2}}");
    expect(2, NEEDLES("trial: duplicate member \"duration_s\""), "%s/replay " CHAMP " --config %s", g_bin, path);
    expect(2, NEEDLES("trial: duplicate member \"duration_s\""), "%s/evolve --config %s --gens 1 --out %s", g_bin, path,
           nb_test_in_dir("r"));
    /* a checkpoint: evolve's own section, and the population */
    {
        char run_dir[600], ck[700], *orig, *t, *out = NULL;
        snprintf(run_dir, sizeof run_dir, "%s", nb_test_in_dir("run"));
        ck_assert_int_eq(run(&out, "%s/evolve --pop 8 --gens 1 --trial-seconds 0.1 --quiet --out %s", g_bin, run_dir), 0);
        free(out);
        snprintf(ck, sizeof ck, "%s/checkpoint.json", run_dir);
        orig = read_text(ck);
        t = replace(orig, "\"morph\":", "\"morph\":\"male-p50\",\"morph\":");
        write_file(ck, t);
        expect(1, NEEDLES("evolve: duplicate member \"morph\""), "%s/evolve --resume --gens 2 --quiet --out %s", g_bin, run_dir);
        free(t);
        t = replace(orig, "\"generation\":", "\"generation\":0,\"generation\":");
        write_file(ck, t);
        expect(1, NEEDLES("duplicate member \"generation\""), "%s/evolve --resume --gens 2 --quiet --out %s", g_bin, run_dir);
        free(t);
        nb_free(orig);
    }
}
END_TEST

/* ------------------------------------------------------------------ bug 7: file names in JSON */

/* Is s well-formed UTF-8? */
static int utf8_ok(const unsigned char *s)
{
    while (*s) {
        int len = *s < 0x80 ? 1 : (*s >= 0xC2 && *s <= 0xDF) ? 2 : (*s >= 0xE0 && *s <= 0xEF) ? 3 : (*s >= 0xF0 && *s <= 0xF4) ? 4 : 0, k;
        if (!len) return 0;
        for (k = 1; k < len; k++)
            if ((s[k] & 0xC0) != 0x80) return 0;
        s += len;
    }
    return 1;
}

/* A file name that is not UTF-8 (a Latin-1 locale's "é") went into replay --json's output as it
 * was: invalid JSON. It is written with U+FFFD for each byte that is not UTF-8. */
START_TEST(test_non_utf8_file_name_in_json)
{
    char path[700], *out = NULL;
    snprintf(path, sizeof path, "%s/champ-\xe9-\xff.json", nb_test_dir());
    ck_assert_int_eq(run(&out, "cp " CHAMP " '%s'", path), 0);
    free(out);
    ck_assert_int_eq(run(&out, "%s/replay '%s' --seconds 0.1 --json", g_bin, path), 0);
    ck_assert_msg(utf8_ok((const unsigned char *)out), "not UTF-8:\n%s", out);
    ck_assert_msg(strstr(out, "champ-\xef\xbf\xbd-\xef\xbf\xbd.json\"") != NULL, "%s", out);
    free(out);
    /* valid UTF-8 is kept as it is */
    snprintf(path, sizeof path, "%s/champ-\xc3\xa9.json", nb_test_dir());
    ck_assert_int_eq(run(&out, "cp " CHAMP " '%s' && %s/replay '%s' --seconds 0.1 --json", path, g_bin, path), 0);
    ck_assert_msg(strstr(out, "champ-\xc3\xa9.json\"") != NULL, "%s", out);
    free(out);
}
END_TEST

/* ------------------------------------------------------------------ messages */

START_TEST(test_messages_name_the_problem)
{
    char *t, msg[512], *champ = read_text(CHAMP), *bad;
    nb_genome *g = NULL;
    size_t i, n = 1001;
    /* nesting deeper than the JSON reader goes: said, not "malformed JSON column 1001" */
    t = malloc(2 * n + 1);
    ck_assert_ptr_nonnull(t);
    for (i = 0; i < n; i++) t[i] = '[';
    for (i = 0; i < n; i++) t[n + i] = ']';
    t[2 * n] = '\0';
    ck_assert_int_eq(nb_genome_from_json(t, &g, msg, sizeof msg), NB_ERR_PARSE);
    ck_assert_msg(strstr(msg, "JSON nested deeper than 1000 levels"), "%s", msg);
    free(t);
    /* node kinds by name */
    bad = replace(champ, "\"kind\":\"input\"", "\"kind\":\"hidden\"");
    ck_assert_int_eq(nb_genome_from_json(bad, &g, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_msg(strstr(msg, "node with marker 2 has kind \"hidden\", expected \"input\""), "%s", msg);
    free(bad);
    nb_free(champ);
    /* evolve: --out naming a file; "1 thread" */
    write_file(nb_test_in_dir("afile"), "x");
    expect(1, NEEDLES("evolve: ", "afile is not a folder"), "%s/evolve --gens 1 --out %s", g_bin, nb_test_in_dir("afile"));
    expect(0, NEEDLES(", 1 thread, "), "%s/evolve --pop 8 --gens 1 --trial-seconds 0.1 --threads 1 --out %s", g_bin,
           nb_test_in_dir("t1"));
    /* nbexport without -o says what is missing */
    expect(2, NEEDLES("nbexport: -o FILE is missing"), "%s/nbexport " CHAMP, g_bin);
    /* an edge list's node count beyond the motif graph's limit: no internal function name */
    write_file(nb_test_in_dir("big.edges"), "9000\n0 1\n");
    expect(1, NEEDLES("big.edges: line 1: 9000 nodes"), "%s/motifs --edges %s", g_bin, nb_test_in_dir("big.edges"));
    {
        char *out = NULL;
        run(&out, "%s/motifs --edges %s", g_bin, nb_test_in_dir("big.edges"));
        ck_assert_msg(!strstr(out, "nb_digraph"), "%s", out);
        free(out);
    }
    /* motifs --draw FILE: one message, before any work */
    {
        char *out = NULL, *first;
        ck_assert_int_eq(run(&out, "%s/motifs " CHAMP " --random 2 --draw %s", g_bin, nb_test_in_dir("afile")), 1);
        first = strstr(out, "afile");
        ck_assert_msg(first && !strstr(first + 1, "afile") && strstr(out, "not a folder"), "%s", out);
        free(out);
    }
}
END_TEST

int main(void)
{
    Suite *s = suite_create("hardening");
    TCase *tc = tcase_create("issue17");
    SRunner *sr;
    int nf;
    tcase_add_checked_fixture(tc, setup, teardown);
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_champion_through_pipe_and_fifo);
    tcase_add_test(tc, test_checkpoint_numbers_checked);
    tcase_add_test(tc, test_large_genome_loads_in_n_log_n);
    tcase_add_test(tc, test_node_index_survives_mutation);
    tcase_add_test(tc, test_genome_limits);
    tcase_add_test(tc, test_special_files_refused);
    tcase_add_test(tc, test_document_size_limit);
    tcase_add_test(tc, test_error_exits_leak_free);
    tcase_add_test(tc, test_duplicate_members_refused);
    tcase_add_test(tc, test_non_utf8_file_name_in_json);
    tcase_add_test(tc, test_messages_name_the_problem);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf ? 1 : 0;
}
