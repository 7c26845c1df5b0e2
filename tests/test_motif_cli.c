/* The motifs program (examples/motifs.c): text, --json, --draw, pooling, genomes and bad input.
 * Needs NB_BIN (set by make test) pointing at the built programs. */
#include "neatbiped/io.h"
#include "neatbiped/motif.h"
#include "neatbiped/neat.h"

#include "support/fixtures.h"

#include <check.h>
#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static char g_dir[256];

/* Runs a command, returns its exit status; stdout into *out (caller frees). */
static int run(const char *cmd, char **out) { return nb_test_capture(cmd, out); }

/* 5 disjoint 3-cycles and a long chain: the 3-cycle is over-represented against the mutual null */
static void write_cycles(const char *path, int offset)
{
    FILE *f = fopen(path, "w");
    int c, i;
    ck_assert_ptr_nonnull(f);
    fprintf(f, "40\n");
    for (c = 0; c < 5; c++)
        fprintf(f, "%d %d\n%d %d\n%d %d\n", 3 * c, 3 * c + 1, 3 * c + 1, 3 * c + 2, 3 * c + 2, 3 * c);
    for (i = 15; i < 39; i++) fprintf(f, "%d %d\n", i, (i + 1 + offset) % 40 < 15 ? 39 : (i + 1 + offset) % 40);
    fprintf(f, "7 7\n"); /* self-loop: dropped */
    fclose(f);
}

static void setup(void)
{
    snprintf(g_dir, sizeof g_dir, "/tmp/nb_motif_cli_XXXXXX");
    ck_assert_ptr_nonnull(mkdtemp(g_dir));
}

static void teardown(void)
{
    char cmd[512];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
    if (system(cmd) != 0) fprintf(stderr, "cannot remove %s\n", g_dir);
}

static const cJSON *motif_entry(const cJSON *net, int size, int id)
{
    const cJSON *m;
    cJSON_ArrayForEach(m, cJSON_GetObjectItemCaseSensitive(net, "motifs"))
        if (cJSON_GetObjectItemCaseSensitive(m, "size")->valueint == size &&
            cJSON_GetObjectItemCaseSensitive(m, "class")->valueint == id) return m;
    return NULL;
}

START_TEST(test_cli_json_draw_pool)
{
    char a[320], b[320], cmd[2048], path[400], *out;
    cJSON *j, *nets;
    const cJSON *m;
    struct stat sb;
    snprintf(a, sizeof a, "%s/a.txt", g_dir);
    snprintf(b, sizeof b, "%s/b.txt", g_dir);
    write_cycles(a, 0);
    write_cycles(b, 3);
    snprintf(cmd, sizeof cmd, "%s/motifs --edges '%s' '%s' --size 3 --induced --random 200 --seed 4 --threads 2 --json --draw '%s/fig'",
             nb_test_bin(), a, b, g_dir);
    ck_assert_int_eq(run(cmd, &out), 0);
    j = cJSON_Parse(out);
    ck_assert_msg(j != NULL, "not JSON: %.300s", out);
    ck_assert_str_eq(cJSON_GetObjectItemCaseSensitive(j, "convention")->valuestring, "induced");
    ck_assert_int_eq(cJSON_GetObjectItemCaseSensitive(j, "random")->valueint, 200);
    nets = cJSON_GetObjectItemCaseSensitive(j, "networks");
    ck_assert_int_eq(cJSON_GetArraySize(nets), 2);
    ck_assert_int_eq(cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(nets, 0), "edges")->valueint, 15 + 24);
    ck_assert_int_eq(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(nets, 0), "motifs")), 13);
    m = motif_entry(cJSON_GetArrayItem(nets, 0), 3, 8); /* 3-cycle */
    ck_assert_ptr_nonnull(m);
    ck_assert_double_eq(cJSON_GetObjectItemCaseSensitive(m, "real")->valuedouble, 5);
    ck_assert_int_eq(cJSON_GetObjectItemCaseSensitive(m, "code")->valueint, 98);
    ck_assert(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(m, "significant")));
    m = motif_entry(cJSON_GetObjectItemCaseSensitive(j, "pooled"), 3, 8);
    ck_assert_ptr_nonnull(m);
    ck_assert_double_eq(cJSON_GetObjectItemCaseSensitive(m, "real")->valuedouble, 10);
    ck_assert(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(m, "significant")));
    cJSON_Delete(j);
    free(out);
    snprintf(path, sizeof path, "%s/fig/net0_s3_c8.svg", g_dir);
    ck_assert_int_eq(stat(path, &sb), 0);
    snprintf(path, sizeof path, "%s/fig/pooled_s3_c8.dot", g_dir);
    ck_assert_int_eq(stat(path, &sb), 0);
    snprintf(path, sizeof path, "%s/fig/net0_s3_c12.svg", g_dir); /* not significant: not drawn */
    ck_assert_int_ne(stat(path, &sb), 0);

    /* text output: the same motif listed per network and pooled; thread count does not matter */
    snprintf(cmd, sizeof cmd, "%s/motifs --edges '%s' '%s' --size 3 --induced --random 200 --seed 4 --threads 1", nb_test_bin(), a, b);
    ck_assert_int_eq(run(cmd, &out), 0);
    ck_assert_ptr_nonnull(strstr(out, "pooled over 2 networks"));
    ck_assert_ptr_nonnull(strstr(out, "     3     8    98     11           5"));
    ck_assert_ptr_nonnull(strstr(out, "     3     8    98     11          10"));
    free(out);
}
END_TEST

START_TEST(test_cli_genome_and_errors)
{
    nb_neat_config cfg;
    nb_genome *g = NULL;
    char gpath[320], cmd[1024], *out;
    cJSON *j;
    const cJSON *net;
    nb_neat_config_default(&cfg);
    cfg.num_inputs = 3;
    cfg.num_outputs = 2;
    ck_assert_int_eq(nb_genome_create_minimal(&cfg, 3, &g, NULL, 0), NB_OK);
    snprintf(gpath, sizeof gpath, "%s/g.json", g_dir);
    ck_assert_int_eq(nb_genome_save(g, gpath, NULL, 0), NB_OK);
    snprintf(cmd, sizeof cmd, "%s/motifs '%s' --random 20 --json", nb_test_bin(), gpath);
    ck_assert_int_eq(run(cmd, &out), 0);
    j = cJSON_Parse(out);
    ck_assert_ptr_nonnull(j);
    net = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(j, "networks"), 0);
    ck_assert_int_eq(cJSON_GetObjectItemCaseSensitive(net, "nodes")->valueint, nb_genome_num_nodes(g));
    ck_assert_int_eq(cJSON_GetObjectItemCaseSensitive(net, "edges")->valueint, nb_genome_num_conns(g));
    ck_assert_int_eq(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(net, "motifs")), 212);
    ck_assert_ptr_null(cJSON_GetObjectItemCaseSensitive(j, "pooled"));
    cJSON_Delete(j);
    free(out);
    nb_genome_destroy(g);

    snprintf(cmd, sizeof cmd, "%s/motifs '%s/missing.json' 2>&1", nb_test_bin(), g_dir);
    ck_assert_int_eq(run(cmd, &out), 1);
    ck_assert_ptr_nonnull(strstr(out, "missing.json"));
    free(out);
    snprintf(cmd, sizeof cmd, "%s/motifs '%s' --size 5 2>&1", nb_test_bin(), gpath);
    ck_assert_int_eq(run(cmd, &out), 2);
    ck_assert_ptr_nonnull(strstr(out, "--size expects a whole number in [3, 4], not '5'"));
    free(out);
    snprintf(cmd, sizeof cmd, "%s/motifs '%s' --bogus 2>&1", nb_test_bin(), gpath);
    ck_assert_int_eq(run(cmd, &out), 2);
    ck_assert_ptr_nonnull(strstr(out, "unknown option '--bogus'"));
    free(out);
    snprintf(cmd, sizeof cmd, "%s/motifs --edges '%s' 2>&1", nb_test_bin(), gpath); /* a genome is not an edge list */
    ck_assert_int_eq(run(cmd, &out), 1);
    ck_assert_ptr_nonnull(strstr(out, "node count"));
    free(out);
}
END_TEST

/* the committed class table is what the library says */
START_TEST(test_cli_classes_table)
{
    char cmd[512], *out, *want;
    FILE *f = fopen("tests/vectors/motif_classes.tsv", "rb");
    long n;
    ck_assert_msg(f != NULL, "run from the repository root");
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    want = (char *)calloc((size_t)n + 1, 1);
    ck_assert_int_eq((long)fread(want, 1, (size_t)n, f), n);
    fclose(f);
    snprintf(cmd, sizeof cmd, "%s/motifs --classes", nb_test_bin());
    ck_assert_int_eq(run(cmd, &out), 0);
    ck_assert_str_eq(out, want);
    ck_assert_ptr_nonnull(strstr(out, "\n3\t4\t38\t7\t3\t0\t0>1 0>2 1>2\n")); /* FFL */
    free(out);
    free(want);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("motif_cli");
    TCase *tc = tcase_create("cli");
    SRunner *sr;
    int failed;
    tcase_add_checked_fixture(tc, setup, teardown);
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_cli_json_draw_pool);
    tcase_add_test(tc, test_cli_genome_and_errors);
    tcase_add_test(tc, test_cli_classes_table);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? 1 : 0;
}
