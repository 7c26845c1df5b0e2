/* Novelty search (novelty.h): the k-nearest score against hand-worked values, the archive's picks
 * (most novel first, ties by index) and its ring (the oldest dropped), the blend, the JSON (exact
 * bits back; bad input named), a checkpoint that carries the archive, and the trial's path (one
 * point a second, a fall holding its last point), which is the walking behaviour. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "neatbiped/neatbiped.h"
#include "support/fixtures.h"

START_TEST(test_score_by_hand)
{
    nb_novelty *a = NULL;
    const double b[3] = {0.0, 1.0, 3.0}, far[1] = {10.0}, nov_far[1] = {1.0};
    double nov[3];
    char msg[256];
    ck_assert_int_eq(nb_novelty_create(1, 4, &a, msg, sizeof msg), NB_OK);
    /* k = 1: the nearest other; k = 2: the mean of both others */
    ck_assert_int_eq(nb_novelty_score(a, b, 3, 1, nov, msg, sizeof msg), NB_OK);
    ck_assert_double_eq(nov[0], 1.0);
    ck_assert_double_eq(nov[1], 1.0);
    ck_assert_double_eq(nov[2], 2.0);
    ck_assert_int_eq(nb_novelty_score(a, b, 3, 2, nov, msg, sizeof msg), NB_OK);
    ck_assert_double_eq(nov[0], 2.0);
    ck_assert_double_eq(nov[1], 1.5);
    ck_assert_double_eq(nov[2], 2.5);
    /* k larger than the neighbours there are: the mean of those there are */
    ck_assert_int_eq(nb_novelty_score(a, b, 3, 5, nov, msg, sizeof msg), NB_OK);
    ck_assert_double_eq(nov[1], 1.5);
    ck_assert_int_eq(nb_novelty_score(a, b, 1, 3, nov, msg, sizeof msg), NB_OK);
    ck_assert_double_eq(nov[0], 0.0);   /* alone, no archive */
    /* the archive's behaviours are neighbours too */
    ck_assert_int_eq(nb_novelty_add(a, far, nov_far, 1, 1, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_novelty_score(a, b, 3, 3, nov, msg, sizeof msg), NB_OK);
    ck_assert_double_eq(nov[2], (2.0 + 3.0 + 7.0) / 3.0);
    ck_assert_double_eq(nov[0], (1.0 + 3.0 + 10.0) / 3.0);
    /* Euclidean in several dimensions */
    nb_novelty_destroy(a);
    ck_assert_int_eq(nb_novelty_create(2, 0, &a, msg, sizeof msg), NB_OK);
    {
        const double p[4] = {0, 0, 3, 4};
        ck_assert_int_eq(nb_novelty_score(a, p, 2, 1, nov, msg, sizeof msg), NB_OK);
        ck_assert_double_eq(nov[0], 5.0);
        ck_assert_double_eq(nov[1], 5.0);
    }
    nb_novelty_destroy(a);
}
END_TEST

START_TEST(test_archive_picks_and_ring)
{
    nb_novelty *a = NULL;
    const double b[5] = {0.0, 1.0, 2.0, 3.0, 4.0}, nov[5] = {0.5, 2.0, 1.0, 2.0, 0.1};
    char msg[256];
    ck_assert_int_eq(nb_novelty_create(1, 3, &a, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_novelty_add(a, b, nov, 5, 2, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_novelty_size(a), 2);
    ck_assert_double_eq(nb_novelty_entry(a, 0)[0], 1.0);   /* 2.0 twice: the lower index first */
    ck_assert_double_eq(nb_novelty_entry(a, 1)[0], 3.0);
    ck_assert_ptr_null(nb_novelty_entry(a, 2));
    ck_assert_int_eq(nb_novelty_add(a, b, nov, 5, 3, msg, sizeof msg), NB_OK);   /* 1, 3, 2 more: the ring drops the oldest */
    ck_assert_int_eq(nb_novelty_size(a), 3);
    ck_assert_double_eq(nb_novelty_entry(a, 0)[0], 1.0);
    ck_assert_double_eq(nb_novelty_entry(a, 1)[0], 3.0);
    ck_assert_double_eq(nb_novelty_entry(a, 2)[0], 2.0);
    ck_assert_int_eq(nb_novelty_add(a, b, nov, 5, 5, msg, sizeof msg), NB_OK);   /* order 1 3 2 0 4: the last three stay */
    ck_assert_double_eq(nb_novelty_entry(a, 0)[0], 2.0);
    ck_assert_double_eq(nb_novelty_entry(a, 1)[0], 0.0);
    ck_assert_double_eq(nb_novelty_entry(a, 2)[0], 4.0);
    ck_assert_int_eq(nb_novelty_add(a, b, nov, 5, 6, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "count 6"));
    {   /* a non-finite behaviour is refused, naming it, and the archive keeps what it had */
        double bad[5] = {0.0, 1.0, 2.0, 3.0, 4.0};
        bad[3] = NAN;
        ck_assert_int_eq(nb_novelty_add(a, bad, nov, 5, 1, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_msg(strstr(msg, "behaviour 3, value 0 is not finite"), "%s", msg);
        ck_assert_int_eq(nb_novelty_size(a), 3);
        ck_assert_double_eq(nb_novelty_entry(a, 2)[0], 4.0);
    }
    nb_novelty_destroy(a);
    /* capacity 0 keeps nothing */
    ck_assert_int_eq(nb_novelty_create(1, 0, &a, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_novelty_add(a, b, nov, 5, 2, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_novelty_size(a), 0);
    nb_novelty_destroy(a);
    ck_assert_int_eq(nb_novelty_create(0, 3, &a, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "dims 0"));
    ck_assert_int_eq(nb_novelty_create(1, -1, &a, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "capacity -1"));
    ck_assert_int_eq(nb_novelty_create(4096, 1000000, &a, msg, sizeof msg), NB_ERR_INVALID_ARG);   /* 32 GB: refused */
    ck_assert_ptr_nonnull(strstr(msg, "capacity 1000000 x dims 4096"));
    ck_assert_ptr_null(a);
}
END_TEST

START_TEST(test_blend_and_bad_values)
{
    const double f[3] = {1.0, 3.0, 2.0}, n[3] = {5.0, 5.0, 9.0}, same[3] = {2, 2, 2};
    double out[3], bad[3] = {0, NAN, 1};
    nb_novelty *a = NULL;
    char msg[256];
    ck_assert_int_eq(nb_novelty_blend(f, n, 3, 0.25, 0.001, out, msg, sizeof msg), NB_OK);
    ck_assert_double_eq_tol(out[0], 0.001 + 0.75 * 0.0 + 0.25 * 0.0, 1e-15);
    ck_assert_double_eq_tol(out[1], 0.001 + 0.75 * 1.0 + 0.25 * 0.0, 1e-15);
    ck_assert_double_eq_tol(out[2], 0.001 + 0.75 * 0.5 + 0.25 * 1.0, 1e-15);
    ck_assert_int_eq(nb_novelty_blend(f, n, 3, 0.0, 0.0, out, msg, sizeof msg), NB_OK);   /* 0: the fitness's order */
    ck_assert(out[1] > out[2] && out[2] > out[0]);
    ck_assert_int_eq(nb_novelty_blend(f, n, 3, 1.0, 0.0, out, msg, sizeof msg), NB_OK);   /* 1: the novelty's */
    ck_assert(out[2] > out[0] && out[0] == out[1]);
    ck_assert_int_eq(nb_novelty_blend(same, same, 3, 0.5, 0.01, out, msg, sizeof msg), NB_OK);
    ck_assert_double_eq(out[0], 0.01);
    ck_assert_int_eq(nb_novelty_blend(f, n, 3, 1.5, 0.0, out, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "weight 1.5"));
    ck_assert_int_eq(nb_novelty_blend(f, bad, 3, 0.5, 0.0, out, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "individual 1"));
    ck_assert_int_eq(nb_novelty_create(1, 2, &a, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_novelty_score(a, bad, 3, 1, out, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "behaviour 1"));
    ck_assert_int_eq(nb_novelty_score(a, f, 3, 0, out, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_novelty_score(a, f, 3, NB_NOVELTY_MAX_K + 1, out, msg, sizeof msg), NB_ERR_INVALID_ARG);
    nb_novelty_destroy(a);
}
END_TEST

START_TEST(test_json_exact_and_refusals)
{
    nb_novelty *a = NULL, *b = NULL;
    double x[6] = {0.1, -2.0 / 3.0, 1e-300, 3.0, 3.14159265358979323846, -0.0}, nov[3] = {3, 2, 1};
    char *js = NULL, *js2 = NULL, msg[256];
    int i;
    ck_assert_int_eq(nb_novelty_create(2, 2, &a, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_novelty_add(a, x, nov, 3, 3, msg, sizeof msg), NB_OK);   /* the first dropped: a ring mid-way */
    ck_assert_int_eq(nb_novelty_to_json(a, &js, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_novelty_from_json(js, &b, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_novelty_size(b), 2);
    ck_assert_int_eq(nb_novelty_capacity(b), 2);
    for (i = 0; i < 2; i++) {
        ck_assert(memcmp(nb_novelty_entry(a, i), nb_novelty_entry(b, i), 2 * sizeof(double)) == 0);
        ck_assert(memcmp(nb_novelty_entry(b, i), x + 2 + 2 * i, 2 * sizeof(double)) == 0);
    }
    ck_assert_int_eq(nb_novelty_to_json(b, &js2, msg, sizeof msg), NB_OK);
    ck_assert_str_eq(js, js2);
    nb_free(js); nb_free(js2);
    nb_novelty_destroy(a); nb_novelty_destroy(b);
    ck_assert_int_eq(nb_novelty_from_json("{\"dims\": 2, \"capacity\": 1, \"archive\": [[1, 2], [3, 4]]}", &b, msg, sizeof msg),
                     NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "above its \"capacity\" 1"));
    ck_assert_int_eq(nb_novelty_from_json("{\"dims\": 2, \"capacity\": 4, \"archive\": [[1, 2], [3]]}", &b, msg, sizeof msg),
                     NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "archive[1] must be an array of 2 numbers"));
    ck_assert_int_eq(nb_novelty_from_json("{\"dims\": 2, \"capacity\": 4, \"archive\": [[1, \"x\"]]}", &b, msg, sizeof msg),
                     NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "archive[0][1]"));
    ck_assert(nb_novelty_from_json("{\"dims\": 0, \"capacity\": 4, \"archive\": []}", &b, msg, sizeof msg) != NB_OK);
    ck_assert_ptr_nonnull(strstr(msg, "dims"));
    ck_assert(nb_novelty_from_json("{\"dims\": 2, \"capacity\": 4}", &b, msg, sizeof msg) != NB_OK);
    ck_assert_ptr_nonnull(strstr(msg, "\"archive\""));
    ck_assert_ptr_null(b);
}
END_TEST

/* A checkpoint keeps the archive ("novelty"), bit for bit; one without it has none. */
START_TEST(test_checkpoint_carries_archive)
{
    nb_neat_config nc;
    nb_trial_config tc;
    nb_pop *pop = NULL;
    nb_checkpoint *ck = NULL, *ck2 = NULL;
    nb_novelty *a = NULL;
    double x[4] = {1.0 / 3.0, 2, 3, 4}, nov[2] = {1, 2};
    char *js = NULL, *js2 = NULL, msg[512];
    nb_neat_config_default(&nc);
    nc.pop_size = 8;
    nc.num_inputs = NB_CONTROLLER_NUM_INPUTS;
    nc.num_outputs = NB_CONTROLLER_NUM_OUTPUTS;
    nb_trial_config_default(&tc);
    tc.novelty_weight = 0.5;
    ck_assert_msg(nb_pop_create(&nc, 3, &pop, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_msg(nb_checkpoint_create(pop, &tc, "female-p50", &ck, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_ptr_null(nb_checkpoint_novelty(ck));
    ck_assert_int_eq(nb_checkpoint_to_json(ck, &js, msg, sizeof msg), NB_OK);
    ck_assert_ptr_null(strstr(js, "\"novelty\":{"));
    ck_assert_int_eq(nb_checkpoint_from_json(js, &ck2, msg, sizeof msg), NB_OK);
    ck_assert_ptr_null(nb_checkpoint_novelty(ck2));
    nb_checkpoint_destroy(ck2);
    nb_free(js);
    ck_assert_int_eq(nb_novelty_create(2, 5, &a, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_novelty_add(a, x, nov, 2, 2, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_checkpoint_set_novelty(ck, a, msg, sizeof msg), NB_OK);
    ck_assert_ptr_eq(nb_checkpoint_novelty(ck), a);
    ck_assert_int_eq(nb_checkpoint_to_json(ck, &js, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_checkpoint_from_json(js, &ck2, msg, sizeof msg), NB_OK);
    ck_assert_ptr_nonnull(nb_checkpoint_novelty(ck2));
    ck_assert_int_eq(nb_novelty_size(nb_checkpoint_novelty(ck2)), 2);
    ck_assert(memcmp(nb_novelty_entry(nb_checkpoint_novelty(ck2), 1), x, 2 * sizeof(double)) == 0);   /* most novel first */
    ck_assert_double_eq(nb_checkpoint_trial(ck2)->novelty_weight, 0.5);
    ck_assert_int_eq(nb_checkpoint_to_json(ck2, &js2, msg, sizeof msg), NB_OK);
    ck_assert_str_eq(js, js2);
    nb_free(js2);
    nb_checkpoint_destroy(ck2);
    {   /* a bad archive names the document's member, the entry and the value */
        char *bad = strstr(js, "\"archive\":[["), *text;
        size_t len = strlen(js) + 8;
        ck_assert_ptr_nonnull(bad);
        text = malloc(len);
        ck_assert_ptr_nonnull(text);
        snprintf(text, len, "%.*s\"x\"%s", (int)(bad + 12 - js), js, strchr(bad + 12, ','));   /* the first value */
        ck_assert_int_eq(nb_checkpoint_from_json(text, &ck2, msg, sizeof msg), NB_ERR_SCHEMA);
        ck_assert_msg(strstr(msg, "novelty") && strstr(msg, "archive[0][0] = \"x\""), "%s", msg);
        ck_assert_ptr_null(ck2);
        free(text);
    }
    nb_free(js);
    ck_assert_int_eq(nb_checkpoint_set_novelty(ck, NULL, msg, sizeof msg), NB_OK);   /* destroys the archive */
    ck_assert_ptr_null(nb_checkpoint_novelty(ck));
    nb_checkpoint_destroy(ck);
}
END_TEST

/* The trial's path: a point a second while it runs; after a fall the behaviour holds the last point. */
START_TEST(test_trial_path)
{
    nb_champion *c = NULL;
    nb_trial_config tc;
    nb_morph m;
    nb_trial_result r;
    double beh[2 * 40];
    char msg[256];
    int i;
    ck_assert_int_eq(nb_trial_path_samples(40.0), 40);
    ck_assert_int_eq(nb_trial_path_samples(15.0), 15);
    ck_assert_int_eq(nb_trial_path_samples(0.5), 1);
    ck_assert_int_eq(nb_trial_path_samples(1000.0), NB_TRIAL_PATH_MAX);
    ck_assert_msg(nb_champion_load("data/runs/r1-female-p50-s1/champion.json", &c, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    tc = *nb_champion_trial(c);
    ck_assert_msg(nb_trial_run(nb_champion_genome(c), &m, &tc, 0.0, &r, msg, sizeof msg) == NB_OK, "%s", msg);
    printf("path: %.3f m in %.2f s (%s), %d points, the last (%.3f, %.3f) m\n", r.distance_m, r.duration_s,
           nb_termination_str(r.termination), r.path_samples, r.path_m[r.path_samples - 1][0], r.path_m[r.path_samples - 1][1]);
    ck_assert_int_eq(r.termination, NB_TERM_FELL);   /* this champion falls at ~6.7 s */
    ck_assert_int_eq(r.path_samples, (int)floor(r.duration_s));
    for (i = 1; i < r.path_samples; i++) ck_assert(r.path_m[i][0] > r.path_m[i - 1][0] - 0.3);   /* walks forward */
    ck_assert(r.path_m[r.path_samples - 1][0] > 0.5 * r.distance_m);   /* the centre of mass has come along */
    ck_assert_double_eq(r.path_m[r.path_samples][0], 0.0);
    ck_assert_int_eq(nb_trial_result_behaviour(&r, 40, beh, msg, sizeof msg), NB_OK);
    for (i = 0; i < 40; i++) {
        const int j = i < r.path_samples ? i : r.path_samples - 1;
        ck_assert_double_eq(beh[2 * i], r.path_m[j][0]);
        ck_assert_double_eq(beh[2 * i + 1], r.path_m[j][1]);
    }
    ck_assert_int_eq(nb_trial_result_behaviour(&r, 0, beh, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_trial_result_behaviour(&r, NB_TRIAL_PATH_MAX + 1, beh, msg, sizeof msg), NB_ERR_INVALID_ARG);
    {   /* a trial that ran to its end on time: one point per whole second */
        tc.unassisted_duration_s = 3.0;
        ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &tc, 0.0, &r, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(r.termination, NB_TERM_TIME);
        ck_assert_int_eq(r.path_samples, 3);
    }
    {   /* no point taken: the behaviour is the start */
        nb_trial_result z;
        memset(&z, 0, sizeof z);
        ck_assert_int_eq(nb_trial_result_behaviour(&z, 3, beh, msg, sizeof msg), NB_OK);
        for (i = 0; i < 6; i++) ck_assert_double_eq(beh[i], 0.0);
    }
    tc.novelty_weight = 1.5;
    nb_test_trial_config_refused(&tc, "novelty_weight", "1.5");
    tc.novelty_weight = 0.5;
    tc.novelty_k = 0;
    nb_test_trial_config_refused(&tc, "novelty_k", "0");
    nb_champion_destroy(c);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("novelty");
    TCase *t = tcase_create("novelty");
    SRunner *sr;
    int nf;
    tcase_set_timeout(t, 120);
    tcase_add_test(t, test_score_by_hand);
    tcase_add_test(t, test_archive_picks_and_ring);
    tcase_add_test(t, test_blend_and_bad_values);
    tcase_add_test(t, test_json_exact_and_refusals);
    tcase_add_test(t, test_checkpoint_carries_archive);
    tcase_add_test(t, test_trial_path);
    suite_add_tcase(s, t);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf == 0 ? 0 : 1;
}
