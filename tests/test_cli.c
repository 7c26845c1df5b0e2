/* The programs' command lines (examples/, with examples/cli.h): bad values and unknown options give a
 * message naming the problem and exit status 2, never a silent default; --help goes to stdout with
 * status 0; defaults that come from files (the config, a champion's morphology) are found.
 * Needs NB_BIN (set by make test) pointing at the built programs; runs from the repository root. */
#include "support/fixtures.h"
#include "neatbiped/common.h"

#include <check.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#define CHAMP "data/champions/v6/male-p50.json"

static char g_dir[256], g_bin[1200], g_root[1024];

/* Runs a shell command, stdout and stderr together into *out (caller frees); returns the exit status. */
static int run(char **out, const char *fmt, ...)
{
    char cmd[8192];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd - 8, fmt, ap);
    va_end(ap);
    strcat(cmd, " 2>&1");
    return nb_test_capture(cmd, out);
}

/* exit status and a piece of the output, for one command */
static void expect(int status, const char *needle, const char *fmt, const char *a)
{
    char *out = NULL, cmd[4096];
    int st;
    snprintf(cmd, sizeof cmd, fmt, g_bin, a);
    st = run(&out, "%s", cmd);
    if (st != status || (needle && !strstr(out, needle)))
        ck_abort_msg("%s: status %d (want %d), output:\n%s\n(want to find: %s)", cmd, st, status, out,
                     needle ? needle : "-");
    free(out);
}

static void setup(void)
{
    const char *b = getenv("NB_BIN");
    snprintf(g_dir, sizeof g_dir, "/tmp/nb_cli_XXXXXX");
    ck_assert_ptr_nonnull(mkdtemp(g_dir));
    ck_assert_ptr_nonnull(getcwd(g_root, sizeof g_root));
    b = b ? b : "build/bin";
    if (b[0] == '/') snprintf(g_bin, sizeof g_bin, "%s", b);
    else snprintf(g_bin, sizeof g_bin, "%s/%s", g_root, b);   /* absolute: some commands cd elsewhere */
}

static void teardown(void)
{
    char cmd[512];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
    if (system(cmd) != 0) fprintf(stderr, "cannot remove %s\n", g_dir);
}

START_TEST(test_xor_usage)
{
    expect(2, "xor: --seed expects a whole number in [0, 18446744073709551615], not 'abc'", "%s/xor --seed %s", "abc");
    expect(2, "not '-1'", "%s/xor --seed %s", "-1");
    expect(2, "xor: --pop expects a whole number in [2, 1000000], not 'x'", "%s/xor --pop %s", "x");
    expect(2, "--max-gens expects", "%s/xor --max-gens %s", "0");
    expect(2, "--max-gens expects", "%s/xor --max-gens %s", "-5");
    expect(2, "xor: unknown option '--frob'", "%s/xor %s", "--frob");
    expect(2, "xor: --seed needs a value", "%s/xor %s", "--seed");
    expect(0, "usage: xor [--seed S]", "%s/xor %s", "--help");
    /* the biped's config (11 inputs, 4 outputs): refused, not run out of bounds */
    expect(2, "XOR needs 2 and 1", "%s/xor --config %s", "data/configs/paper.json");
}
END_TEST

START_TEST(test_xor_pop_and_unsolved)
{
    /* --pop overrides the config's pop_size; a run that does not solve exits 3 */
    expect(3, "\"solved\":false,\"generations\":1,\"evaluations\":20,", "%s/xor --seed 5 --max-gens 1 --json --pop 20 --config %s",
           "data/configs/xor.json");
    expect(0, "\"solved\":true", "%s/xor --seed 1 --json --pop %s", "150");
}
END_TEST

START_TEST(test_replay_usage)
{
    expect(2, "replay: --harness expects a number in [0, 1], not 'abc'", "%s/replay " CHAMP " --harness %s", "abc");
    expect(2, "replay: --harness expects", "%s/replay " CHAMP " --harness %s", "1.5");
    expect(2, "replay: --seconds expects a number in [0.001, 3600], not '0'", "%s/replay " CHAMP " --seconds %s", "0");
    expect(2, "not '-2'", "%s/replay " CHAMP " --seconds %s", "-2");
    expect(2, "not 'nan'", "%s/replay " CHAMP " --seconds %s", "nan");
    expect(2, "not '1e9x'", "%s/replay " CHAMP " --seconds %s", "1e9x");
    expect(2, "replay: unknown option '--frob'", "%s/replay " CHAMP " %s", "--frob");
    expect(0, "the harness off", "%s/replay %s", "--help");
    expect(1, "replay: cannot write /nonexistent/dir/x.csv: No such file or directory", "%s/replay " CHAMP " --seconds 0.1 --csv %s",
           "/nonexistent/dir/x.csv");
    /* --output-noise and --push-seed: checked, and they change the trial (the v6 man walks 1.02 m in 4 s
     * without noise, 0.74 m under 0.05; another seed, another distance) */
    expect(2, "replay: --output-noise expects a number in [0, 0.2], not '0.3'", "%s/replay " CHAMP " --output-noise %s", "0.3");
    expect(2, "replay: --push-seed expects a whole number in [0, 2147483647], not '-1'", "%s/replay " CHAMP " --push-seed %s", "-1");
    expect(2, "replay: --sensor-noise expects a number in [0, 0.2], not 'x'", "%s/replay " CHAMP " --sensor-noise %s", "x");
    {
        char *a = NULL, *b = NULL, *c = NULL, *d = NULL;
        ck_assert_int_eq(run(&a, "%s/replay " CHAMP " --seconds 4", g_bin), 0);
        ck_assert_int_eq(run(&b, "%s/replay " CHAMP " --seconds 4 --output-noise 0.05", g_bin), 0);
        ck_assert_int_eq(run(&c, "%s/replay " CHAMP " --seconds 4 --output-noise 0.05 --push-seed 2", g_bin), 0);
        ck_assert_int_eq(run(&d, "%s/replay " CHAMP " --seconds 4 --output-noise 0.05", g_bin), 0);
        ck_assert_str_ne(a, b);
        ck_assert_str_ne(b, c);
        ck_assert_str_eq(b, d);
        free(b); free(c); free(d);
        ck_assert_int_eq(run(&b, "%s/replay " CHAMP " --seconds 4 --sensor-noise 0.05", g_bin), 0);
        ck_assert_str_ne(a, b);
        free(a); free(b);
    }
    /* a config without a "trial" section says so */
    expect(0, "has no \"trial\" section", "%s/replay " CHAMP " --seconds 0.1 --config %s", "data/configs/xor.json");
    /* the file's own name once, not twice */
    {
        char *out = NULL;
        ck_assert_int_eq(run(&out, "%s/replay " CHAMP " --config /nonexistent.json", g_bin), 2);
        ck_assert_ptr_nonnull(strstr(out, "/nonexistent.json"));
        ck_assert_ptr_null(strstr(strstr(out, "/nonexistent.json") + 1, "/nonexistent.json"));
        free(out);
    }
}
END_TEST

/* A file that cannot be opened is named once by every program that reads one. */
START_TEST(test_missing_file_named_once)
{
    static const char *const progs[] = {"motifs %s", "replay %s", "nbexport %s -o %s/unused.c", "embed_loop %s",
                                        "evolve --config %s --gens 1 --out %s/unused"};
    size_t k;
    for (k = 0; k < sizeof progs / sizeof progs[0]; k++) {
        char fmt[256], cmd[2048], *out = NULL, *at;
        int st;
        snprintf(fmt, sizeof fmt, "%%s/%s", progs[k]);
        snprintf(cmd, sizeof cmd, fmt, g_bin, "/nonexistent-nb.json", g_dir);   /* outputs in the test's folder */
        st = run(&out, "%s", cmd);
        at = strstr(out, "/nonexistent-nb.json: cannot open");
        ck_assert_msg(st == 1 || st == 2, "%s: status %d", cmd, st);
        ck_assert_msg(at && !strstr(at + 1, "/nonexistent-nb.json"), "%s:\n%s", cmd, out);
        ck_assert_msg(strstr(out, "/nonexistent-nb.json") == at, "%s names the file twice:\n%s", cmd, out);
        free(out);
    }
}
END_TEST

START_TEST(test_stand_embed_usage)
{
    expect(0, "usage: stand [MORPH]", "%s/stand %s", "--help");
    expect(2, "stand: SECONDS expects a number in [0, 3600], not 'extra'", "%s/stand female-p50 %s", "extra");
    expect(2, "stand: HARNESS expects", "%s/stand female-p50 1 %s", "2");
    expect(2, "unknown morphology 'nobody'", "%s/stand %s", "nobody");
    expect(0, "female-p50: 14 steps in", "%s/stand female-p50 %s", "0.1");   /* 0.1 s of 7 ms steps */
    expect(2, "embed_loop: unknown option '--frob'", "%s/embed_loop %s", "--frob");
    expect(2, "embed_loop: --seconds expects a number in [0.001, 3600], not 'abc'", "%s/embed_loop --seconds %s", "abc");
    expect(2, "embed_loop: --seconds needs a value", "%s/embed_loop %s", "--seconds");
}
END_TEST

START_TEST(test_nbexport)
{
    char c[512], h[512], cmd[4096];
    struct stat st;
    snprintf(c, sizeof c, "%s/a.c", g_dir);
    /* the same file under two names: refused, nothing written */
    snprintf(cmd, sizeof cmd, "%%s/nbexport " CHAMP " -o %s --header %s/./a.c", c, g_dir);
    expect(1, "are the same file", cmd, "");
    ck_assert_int_ne(stat(c, &st), 0);
    /* a champion's morphology gives the default scales without --morph */
    snprintf(cmd, sizeof cmd, "%%s/nbexport " CHAMP " -o %s%%s", c);
    expect(0, "default scales of male-p50", cmd, "");
    snprintf(h, sizeof h, "%s/a.h", g_dir);
    {
        FILE *f = fopen(h, "r");
        char line[512];
        int found = 0;
        ck_assert_ptr_nonnull(f);
        while (fgets(line, sizeof line, f))
            if (strstr(line, "nbc_default_scales")) found = 1;
        fclose(f);
        ck_assert_int_eq(found, 1);
    }
    expect(0, "usage: nbexport", "%s/nbexport %s", "--help");
}
END_TEST

START_TEST(test_evolve_defaults)
{
    char cmd[4096], probe[1400];
    /* started outside the tree, without NB_DATA: the tree's data/configs/paper.json is found, on
     * Linux, from the program's own path (NB_BIN = <tree>/<build>/bin) */
    snprintf(probe, sizeof probe, "%s/../../data/configs/paper.json", g_bin);
#ifdef __linux__
    if (access(probe, F_OK) != 0)
#endif
    {
        fprintf(stderr, "test_evolve_defaults: skipped (not Linux, or NB_BIN is not <tree>/<build>/bin)\n");
        return;
    }
    snprintf(cmd, sizeof cmd, "cd %s && env -u NB_DATA %%s/evolve --pop 8 --gens 1 --trial-seconds 0.1 --threads 0 --out run%%s",
             g_dir);
    expect(0, "population 8", cmd, "");
    /* a run already at its --gens: says so */
    snprintf(cmd, sizeof cmd, "cd %s && env -u NB_DATA %%s/evolve --resume --gens 1 --out run%%s", g_dir);
    expect(0, "is at generation 1 already", cmd, "");
    /* NB_DATA pointing nowhere: the default config's path and what to do, once */
    snprintf(cmd, sizeof cmd, "cd %s && NB_DATA=/nonexistent %%s/evolve --gens 1 --out run2%%s", g_dir);
    expect(2, "/nonexistent/configs/paper.json: cannot open", cmd, "");
    expect(2, "evolve: --threads expects a whole number in [0, 64], not '-1'", "%s/evolve --threads %s", "-1");
}
END_TEST

/* evolve's champion records the build it came from: nb_build_id() of the library (the programs and
 * this test link the same build), a commit of this repository when built from git */
START_TEST(test_build_id_recorded)
{
    char *out = NULL, cmd[4096], want[128];
    const char *id = nb_build_id();
    int st;
    ck_assert_ptr_nonnull(id);
    ck_assert_int_gt((int)strlen(id), 0);
    snprintf(cmd, sizeof cmd, "%s/evolve --pop 8 --gens 1 --trial-seconds 0.1 --out %s/bid --quiet", g_bin, g_dir);
    st = run(&out, "%s", cmd);
    ck_assert_msg(st == 0, "%s", out);
    free(out);
    snprintf(want, sizeof want, "\"%s\"", id);
    st = run(&out, "grep -o '\"build\":[[:space:]]*\"[^\"]*\"' %s/bid/champion.json %s/bid/best_gen.json", g_dir, g_dir);
    ck_assert_msg(st == 0 && strstr(out, want), "want build %s in the champion's provenance, got:\n%s", id, out);
    free(out);
    if (strcmp(id, "unknown") != 0) {   /* built from git: the id names a commit of this repository */
        char hash[64];
        snprintf(hash, sizeof hash, "%.*s", (int)strcspn(id, "-"), id);
        st = run(&out, "git -C '%s' cat-file -e '%s^{commit}'", g_root, hash);
        ck_assert_msg(st == 0, "build id %s: %s is not a commit here: %s", id, hash, out);
        free(out);
    }
}
END_TEST

START_TEST(test_config_sections)
{
    /* a config document with a "trial" section and the NEAT fields at its top level (no "neat") */
    char path[512], cmd[4096];
    FILE *f;
    snprintf(path, sizeof path, "%s/flat.json", g_dir);
    f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fputs("{\"schema\":\"neatbiped.config\",\"version\":1,\"about\":\"flat\",\"pop_size\":8,"
          "\"num_inputs\":11,\"num_outputs\":4,\"trial\":{\"duration_s\":0.1}}", f);
    fclose(f);
    {
        char *out = NULL;
        snprintf(cmd, sizeof cmd, "%s/evolve --config %s --gens 1 --out %s/flat", g_bin, path, g_dir);
        ck_assert_int_eq(run(&out, "%s", cmd), 0);
        ck_assert_msg(strstr(out, "population 8, seed 1,") && strstr(out, "trial 0.1 s"), "%s", out);
        free(out);
    }
    /* beside such sections, an unknown top-level field is still an error */
    f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fputs("{\"schema\":\"neatbiped.config\",\"version\":1,\"pop_size\":8,\"num_inputs\":11,\"num_outputs\":4,"
          "\"trial\":{},\"pop_sise\":9}", f);
    fclose(f);
    snprintf(cmd, sizeof cmd, "%%s/evolve --config %s --gens 1 --out %s/flat2%%s", path, g_dir);
    expect(2, "unknown field \"pop_sise\"", cmd, "");
    /* network options the biped controller does not run are refused, not ignored */
    f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fputs("{\"neat\":{\"pop_size\":8,\"num_inputs\":11,\"num_outputs\":4,\"net_steepness\":4.9}}", f);
    fclose(f);
    snprintf(cmd, sizeof cmd, "%%s/evolve --config %s --gens 1 --out %s/flat3%%s", path, g_dir);
    expect(2, "the biped controller runs the paper's network", cmd, "");
}
END_TEST

int main(void)
{
    Suite *s = suite_create("cli");
    TCase *tc = tcase_create("programs");
    SRunner *sr;
    int nf;
    tcase_add_checked_fixture(tc, setup, teardown);
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, test_xor_usage);
    tcase_add_test(tc, test_xor_pop_and_unsolved);
    tcase_add_test(tc, test_replay_usage);
    tcase_add_test(tc, test_stand_embed_usage);
    tcase_add_test(tc, test_missing_file_named_once);
    tcase_add_test(tc, test_nbexport);
    tcase_add_test(tc, test_evolve_defaults);
    tcase_add_test(tc, test_config_sections);
    tcase_add_test(tc, test_build_id_recorded);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf ? 1 : 0;
}
