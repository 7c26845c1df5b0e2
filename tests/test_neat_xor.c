/* XOR end to end: build/bin/xor --seed S --json must solve, quickly, and print one JSON line. Runs the
 * program from $NB_BIN (set by make test; default build/bin). */
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int run_seed(int seed, char *line, size_t n)
{
    char cmd[512];
    const char *bin = getenv("NB_BIN");
    FILE *f;
    int lines = 0;
    snprintf(cmd, sizeof cmd, "%s/xor --seed %d --json", bin ? bin : "build/bin", seed);
    f = popen(cmd, "r");
    ck_assert_ptr_nonnull(f);
    line[0] = '\0';
    {
        char buf[512];
        while (fgets(buf, sizeof buf, f)) {
            lines++;
            snprintf(line, n, "%s", buf);
        }
    }
    ck_assert_int_eq(lines, 1);
    return pclose(f);
}

START_TEST(test_xor_solves)
{
    int seed = _i + 1, gens = -1, evals = -1, nodes = -1, conns = -1, s = -1;
    char line[512], solved[8];
    ck_assert_int_eq(run_seed(seed, line, sizeof line), 0);
    ck_assert_int_eq(sscanf(line, "{\"seed\":%d,\"solved\":%5[a-z],\"generations\":%d,\"evaluations\":%d,\"nodes\":%d,\"conns\":%d}",
                            &s, solved, &gens, &evals, &nodes, &conns),
                     6);
    ck_assert_int_eq(s, seed);
    ck_assert_str_eq(solved, "true");
    ck_assert_int_ge(gens, 1);
    ck_assert_int_le(gens, 300);
    ck_assert_int_eq(evals, gens * 150);
    ck_assert_int_ge(nodes, 6); /* XOR needs a hidden neuron */
    /* deterministic: the same line again */
    {
        char again[512];
        ck_assert_int_eq(run_seed(seed, again, sizeof again), 0);
        ck_assert_str_eq(line, again);
    }
}
END_TEST

/* Efficiency, not just success: seeds 1-10 must solve in at most 60 generations on average.
 * (Measured with the tuned config: mean 25.8; with the old compat_c = 0.5 it was 96.9, so a
 * regression of the NEAT core or the config fails here.) */
START_TEST(test_xor_efficiency)
{
    int seed, total = 0;
    for (seed = 1; seed <= 10; seed++) {
        char line[512];
        int gens = -1;
        const char *p;
        ck_assert_int_eq(run_seed(seed, line, sizeof line), 0);
        p = strstr(line, "\"generations\":");
        ck_assert_ptr_nonnull(p);
        ck_assert_int_eq(sscanf(p, "\"generations\":%d", &gens), 1);
        total += gens;
    }
    fprintf(stderr, "xor: seeds 1-10 solved in %.1f generations on average\n", total / 10.0);
    ck_assert_int_le(total, 600);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("neat_xor");
    TCase *tc = tcase_create("xor");
    SRunner *sr;
    int nf;
    tcase_set_timeout(tc, 300);
    tcase_add_loop_test(tc, test_xor_solves, 0, 5);
    tcase_add_test(tc, test_xor_efficiency);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf == 0 ? 0 : 1;
}
