/* The fuzz targets as a regression test (tests/fuzz, README "Reliability"): every file of the
 * committed corpus (tests/fuzz/corpus/<target>: each crash the fuzzer found, and hostile inputs of
 * issue 17) and the shipped documents each target reads, run through the target built with this
 * build's compiler ($NB_FUZZ/fuzz_<target>, set by make test; under `make asan-test` with ASan,
 * UBSan and leak detection). A target aborts on a crash or a failed check, so a status other than
 * 0 is a regression. */
#include "support/fixtures.h"

#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const struct { const char *target, *shipped; } g_targets[] = {
    {"genome", "data/champions/v6/*.json"},
    {"champion", "data/champions/v6/*.json"},
    {"neat_config", "data/configs/*.json"},
    {"trial_config", "data/configs/*.json data/champions/v6/*.json"},
    {"checkpoint", ""},
    {"edges", ""},
    {"morph_name", ""},
};

static void replay(int k)
{
    const char *dir = getenv("NB_FUZZ");
    char cmd[2048], *out = NULL;
    int st;
    snprintf(cmd, sizeof cmd, "%s/fuzz_%s tests/fuzz/corpus/%s %s 2>&1", dir ? dir : "build/fuzz-replay", g_targets[k].target,
             g_targets[k].target, g_targets[k].shipped);
    st = nb_test_capture(cmd, &out);
    ck_assert_msg(st == 0 && strstr(out, " inputs ran") && !strstr(out, "Sanitizer") && !strstr(out, "runtime error"),
                  "%s: status %d:\n%s", cmd, st, out);
    ck_assert_msg(strstr(out, ": 0 inputs ran") == NULL, "%s: no input:\n%s", cmd, out);
    fprintf(stderr, "%s", out);
    free(out);
}

START_TEST(test_corpus_replays) { replay(_i); }
END_TEST

int main(void)
{
    Suite *s = suite_create("fuzz_corpus");
    TCase *tc = tcase_create("replay");
    SRunner *sr;
    int nf;
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, test_corpus_replays, 0, (int)(sizeof g_targets / sizeof g_targets[0]));
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf ? 1 : 0;
}
