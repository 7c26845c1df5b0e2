/* Pole balancing end to end (issue 19): build/bin/pole with Stanley's preset solves both tasks on
 * a few seeds, deterministically, with the built-in config equal to data/configs/stanley2002-pole.json;
 * the presets load with the appendix values; bad usage is refused. Runs the program from $NB_BIN
 * (default build/bin) and reads $NB_DATA (default data). The 50-seed figures are make bench's
 * (bench/bench_pole.sh). */
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "neatbiped/io.h"
#include "neatbiped/neat.h"
#include "support/fixtures.h"

static const char *data(void)
{
    const char *d = getenv("NB_DATA");
    return d ? d : "data";
}

static int run(const char *args, char **out)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "%s/pole %s", nb_test_bin(), args);
    return nb_test_capture(cmd, out);
}

static int field(const char *line, const char *name)
{
    char key[64];
    const char *p;
    int v = -1;
    snprintf(key, sizeof key, "\"%s\":", name);
    p = strstr(line, key);
    ck_assert_msg(p != NULL, "no %s in %s", name, line);
    ck_assert_int_eq(sscanf(p + strlen(key), "%d", &v), 1);
    return v;
}

START_TEST(test_pole_solves)
{
    static const char *tasks[2] = {"double", "single"};
    int t, seed;
    for (t = 0; t < 2; t++)
        for (seed = 1; seed <= 3; seed++) {
            char args[512], *a = NULL, *b = NULL;
            int gens, evals, full;
            snprintf(args, sizeof args, "--task %s --seed %d --json", tasks[t], seed);
            ck_assert_int_eq(run(args, &a), 0);
            ck_assert_ptr_nonnull(strstr(a, "\"solved\":true"));
            gens = field(a, "generations");
            evals = field(a, "evaluations");
            full = field(a, "generation_evals");
            ck_assert_int_eq(full, gens * 150);
            ck_assert_int_gt(evals, full - 150);
            ck_assert_int_le(evals, full);
            /* the double pole within Stanley's budget on these seeds (mean over 1-50: bench) */
            ck_assert_int_le(evals, t == 0 ? 6000 : 1500);
            /* the built-in config is the preset file's, and the run is deterministic */
            snprintf(args, sizeof args, "--task %s --seed %d --json --config %s/configs/stanley2002-pole.json", tasks[t], seed,
                     data());
            ck_assert_int_eq(run(args, &b), 0);
            ck_assert_str_eq(a, b);
            free(a);
            free(b);
        }
}
END_TEST

/* The physics: the state after 25 control steps at output 0.55 (both the C program and
 * bench/pole_neat_python.py print these bits; recorded here from a run that the Python peer matched). */
START_TEST(test_pole_physics)
{
    char *o = NULL;
    ck_assert_int_eq(run("--task double --physics 25", &o), 0);
    ck_assert_str_eq(o, "0.11490728258196299 0.46708800200629536 0.011156945931097477 -0.31444539088255019 "
                        "-5.3813884019240517 -8.8564772107251351\n");
    free(o);
    ck_assert_int_eq(run("--task single --physics 25", &o), 0);
    ck_assert_str_eq(o, "0.1164208962563746 0.46914814239803304 0.0086832388180375537 -0.32127124448771882 0 0\n");
    free(o);
}
END_TEST

START_TEST(test_pole_usage)
{
    char *o = NULL;
    ck_assert_int_eq(run("--task triple 2>&1", &o), 2);
    ck_assert_ptr_nonnull(strstr(o, "single or double"));
    free(o);
    ck_assert_int_eq(run("--seed -1 2>&1", &o), 2);
    free(o);
    /* not solved in one generation: exit 3, the evaluations used */
    ck_assert_int_eq(run("--seed 1 --max-gens 1 --json", &o), 3);
    ck_assert_ptr_nonnull(strstr(o, "\"solved\":false,\"generations\":1,\"evaluations\":150,"));
    free(o);
}
END_TEST

/* The presets: the appendix's values, and they validate. */
START_TEST(test_presets)
{
    static const char *names[2] = {"stanley2002-xor.json", "stanley2002-pole.json"};
    int k;
    for (k = 0; k < 2; k++) {
        nb_neat_config c;
        char path[512], msg[256];
        snprintf(path, sizeof path, "%s/configs/%s", data(), names[k]);
        nb_neat_config_default(&c);
        ck_assert_msg(nb_neat_config_load(path, &c, msg, sizeof msg) == NB_OK, "%s", msg);
        ck_assert_int_eq(nb_neat_config_validate(&c, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(c.pop_size, 150);
        ck_assert_int_eq(c.compat_form, 1);
        ck_assert(c.compat_c1 == 1.0 && c.compat_c2 == 1.0 && c.compat_c3 == 0.4);
        ck_assert_int_eq(c.compat_norm_min_genes, 20);
        ck_assert_int_eq(c.weight_perturb_uniform, 1);
        ck_assert(c.weight_perturb_prob == 0.9 && c.weight_replace_prob == 0.1);
        ck_assert(c.add_node_prob == 0.03 && c.add_conn_prob == 0.05);
        ck_assert(c.crossover_prob == 0.75 && c.interspecies_prob == 0.001);
        ck_assert_int_eq(c.stagnation_gens, 15);
        ck_assert(c.elitism == 1 && c.elitism_min_size == 6);
        ck_assert(c.net_steepness == 4.9);
        ck_assert(c.remove_conn_prob == 0.0 && c.new_species_bonus == 0.0);
        ck_assert_int_eq(c.side_bias, 0);
        ck_assert_int_eq(c.allow_recurrent, 0);
        /* 80 % of the children get weight mutations: directly, or 0.9 of those without a structural one */
        if (c.mutate_exclusive)
            ck_assert_double_eq_tol((1 - c.add_node_prob) * (1 - c.add_conn_prob) * c.weight_mutate_prob, 0.83, 0.005);
        else
            ck_assert(c.weight_mutate_prob == 0.8);
    }
}
END_TEST

int main(void)
{
    Suite *s = suite_create("pole");
    TCase *tc = tcase_create("pole");
    SRunner *sr;
    int nf;
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, test_pole_solves);
    tcase_add_test(tc, test_pole_physics);
    tcase_add_test(tc, test_pole_usage);
    tcase_add_test(tc, test_presets);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf == 0 ? 0 : 1;
}
