/* Every genome shipped under data/champions/ (the walkers) and data/champions/v6/ (the earlier
 * shufflers, kept) came from our own evolve: it carries its provenance (command, seed, generation,
 * wall time, morphology), and a replay with the harness off walks the distance it records, at least
 * 2 m upright (issue 4's bar; the paper: 28 of 30 runs), stepping: each foot is off the ground at
 * some of the control ticks (a body that skates one foot along the ground the whole way, which evolve
 * also finds, is not walking). A walker under data/champions/ must also walk like one (issue 13):
 * replayed for 60 s, it meets every line of kWalk below, judged by nb_gait's metrics, and walks on the bodies
 * around its own (Fig. 6). */
#include <check.h>
#include <cJSON.h>
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "neatbiped/neatbiped.h"

/* What a walk is (issue 13), in one place: a 60 s replay, harness off. */
static const struct {
    double seconds;        /* replay length, no fall before it */
    double min_distance;   /* CoM forward travel, m (the paper's best walk) */
    double min_knee_peak;  /* median per-stride peak knee flexion, both knees, rad (20 degrees) */
    double min_foot_lift;  /* 90th-percentile foot height above its start, each foot, m */
    double min_air;        /* share of ticks each foot is off the ground */
    double max_reversal;   /* period-2 reversals per tick, every controlled target */
    double min_cadence, max_cadence;   /* foot strikes per minute */
    /* robust, not tuned to one body (the paper's Fig. 6, examples/python/generalize.py): on its recorded trial,
     * bodies of its sex, mass and breadth at fig6_bodies - 1 statures spread evenly over its own +- fig6_sd SD
     * (nb_trial_body_height's, as trial.bodies makes them) each walk at least fig6_share of its own distance,
     * both the mean distance over fig6_trials draws of its noise and pushes (if it has any): one noisy trial
     * per body is a lottery (a stature a millimetre away can fall where this one walks) */
    int fig6_bodies;
    double fig6_sd, fig6_share;
    int fig6_trials;
} kWalk = {60.0, 10.0, 0.35, 0.03, 0.25, 0.10, 60.0, 150.0, 9, 1.0, 0.5, 8};

/* The mean distance over n trials of tc's noise and pushes: the i-th with those of push_seed + i (what push_trials does) */
static double mean_distance(const nb_genome *g, const nb_morph *m, const nb_trial_config *tc, int n, double *first_s)
{
    nb_trial_config one = *tc;
    nb_trial_result r;
    char msg[256];
    double sum = 0;
    int i;
    one.push_trials = 1;
    one.bodies = 1;
    for (i = 0; i < n; i++) {
        one.push_seed = (int)(((long long)tc->push_seed + i) % 2147483648LL);   /* as push_trials numbers them */
        ck_assert_msg(nb_trial_run(g, m, &one, 0.0, &r, msg, sizeof msg) == NB_OK, "%s", msg);
        if (i == 0 && first_s) *first_s = r.duration_s;
        sum += r.distance_m;
    }
    return sum / n;
}

static void check_bodies(const char *path, const nb_genome *g, const nb_morph *own, const nb_trial_config *tc)
{
    nb_trial_config spread = *tc;   /* the statures, as trial.bodies spreads them */
    char msg[256];
    double d_own, t;
    const int n = tc->push_dv_mps > 0 || tc->output_noise > 0 || tc->sensor_noise > 0 ? kWalk.fig6_trials : 1;
    int k;
    spread.bodies = kWalk.fig6_bodies;
    spread.bodies_spread_sd = kWalk.fig6_sd;
    d_own = mean_distance(g, own, tc, n, &t);
    for (k = 1; k < kWalk.fig6_bodies; k++) {
        nb_morph m;
        double h, d;
        ck_assert_int_eq(nb_trial_body_height(own, &spread, k, &h, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_morph_from_measures(own->sex, h, own->mass_kg, own->breadth_m, &m, msg, sizeof msg), NB_OK);
        d = mean_distance(g, &m, tc, n, &t);
        printf("%s at %.3f m (own %.3f m): %.2f m (mean of %d trials; the first up %.2f s), own body %.2f m\n", path, h,
               own->height_m, d, n, t, d_own);
        ck_assert_msg(d >= kWalk.fig6_share * d_own, "%s: at a stature of %.3f m (own %.3f m) it walks %.2f m (mean of %d "
                      "trials), under %.0f %% of its own body's %.2f m", path, h, own->height_m, d, n,
                      100 * kWalk.fig6_share, d_own);
    }
}

static void check_walk(const char *path, const nb_genome *g, const nb_morph *m, nb_trial_config tc)
{
    nb_trial *t = NULL;
    nb_gait *gait = NULL;
    nb_gait_metrics gm;
    nb_trial_result r;
    double tg[NB_CTRL_COUNT];
    char msg[256];
    int done = 0, side, i;
    tc.duration_s = kWalk.seconds;
    tc.unassisted_duration_s = 0;
    ck_assert_int_eq(nb_trial_create(g, m, &tc, 0.0, &t, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_gait_create((int)(kWalk.seconds / tc.control_period_s) + 3, &gait, msg, sizeof msg), NB_OK);
    nb_trial_targets(t, tg);
    nb_gait_add(gait, nb_trial_biped(t), tg, NULL, 0);
    while (!done) {
        ck_assert_int_eq(nb_trial_tick(t, &done, NULL, 0), NB_OK);
        nb_trial_targets(t, tg);
        nb_gait_add(gait, nb_trial_biped(t), tg, NULL, 0);
        if (tc.ankle_outputs) {   /* the ankles' targets are controlled targets too */
            double ak[NB_BIPED_ANKLE_TARGETS];
            nb_trial_ankle_targets(t, ak);
            nb_gait_add_ankles(gait, ak, NULL, 0);
        }
    }
    nb_trial_result_get(t, &r);
    ck_assert_int_eq(nb_gait_metrics_get(gait, &gm, msg, sizeof msg), NB_OK);
    printf("%s, %.0f s: %s after %.2f s; CoM %.2f m, knees %.2f/%.2f rad, feet lift %.3f/%.3f m, air %.2f/%.2f, "
           "reversals <= %.3f, cadence %.0f/min, cost of transport %.3f\n", path, kWalk.seconds,
           nb_termination_str(r.termination), r.duration_s, gm.distance_m, gm.knee_peak_rad[0], gm.knee_peak_rad[1],
           gm.foot_lift_m[0], gm.foot_lift_m[1], gm.air_fraction[0], gm.air_fraction[1], gm.reversal_rate_max,
           gm.cadence_per_min, gm.cost_of_transport);
    ck_assert_msg(r.termination == NB_TERM_TIME, "%s: ended (%s) at %.2f s", path, nb_termination_str(r.termination),
                  r.duration_s);
    ck_assert_msg(gm.distance_m >= kWalk.min_distance, "%s: CoM travelled %.2f m", path, gm.distance_m);
    for (side = 0; side < 2; side++) {
        ck_assert_msg(gm.knee_peak_rad[side] >= kWalk.min_knee_peak, "%s: knee %d peaks at %.3f rad", path, side,
                      gm.knee_peak_rad[side]);
        ck_assert_msg(gm.foot_lift_m[side] >= kWalk.min_foot_lift, "%s: foot %d lifts %.3f m", path, side,
                      gm.foot_lift_m[side]);
        ck_assert_msg(gm.air_fraction[side] >= kWalk.min_air, "%s: foot %d off the ground %.2f", path, side,
                      gm.air_fraction[side]);
    }
    for (i = 0; i < NB_CTRL_COUNT; i++)
        ck_assert_msg(gm.reversal_rate[i] <= kWalk.max_reversal, "%s: target %d reverses at %.3f of the ticks", path, i,
                      gm.reversal_rate[i]);
    for (i = 0; gm.ankles && i < NB_BIPED_ANKLE_TARGETS; i++)
        ck_assert_msg(gm.ankle_reversal_rate[i] <= kWalk.max_reversal, "%s: ankle target %d reverses at %.3f of the ticks",
                      path, i, gm.ankle_reversal_rate[i]);
    ck_assert_msg(gm.ankles == tc.ankle_outputs, "%s: ankle targets not recorded", path);
    ck_assert_msg(gm.cadence_per_min >= kWalk.min_cadence && gm.cadence_per_min <= kWalk.max_cadence,
                  "%s: %.0f strikes per minute", path, gm.cadence_per_min);
    nb_gait_destroy(gait);
    nb_trial_destroy(t);
}

static void check_one(const char *path, int walker)
{
    char *text = NULL, msg[512];
    cJSON *doc;
    const cJSON *prov, *res, *it;
    nb_genome *g = NULL;
    nb_morph m;
    nb_trial_config tc;
    nb_trial_result r;
    double recorded;
    ck_assert_msg(nb_file_read(path, &text, NULL, msg, sizeof msg) == NB_OK, "%s", msg);
    doc = cJSON_Parse(text);
    ck_assert_msg(doc != NULL, "%s: not JSON", path);
    prov = cJSON_GetObjectItemCaseSensitive(doc, "provenance");
    ck_assert_msg(cJSON_IsObject(prov), "%s: no provenance", path);
    ck_assert_msg(cJSON_IsString(cJSON_GetObjectItemCaseSensitive(prov, "command")), "%s: no command", path);
    ck_assert_msg(cJSON_IsString(cJSON_GetObjectItemCaseSensitive(prov, "seed")), "%s: no seed", path);
    ck_assert_msg(cJSON_IsNumber(cJSON_GetObjectItemCaseSensitive(prov, "generation")), "%s: no generation", path);
    ck_assert_msg(cJSON_IsNumber(cJSON_GetObjectItemCaseSensitive(prov, "wall_time_s")), "%s: no wall time", path);
    it = cJSON_GetObjectItemCaseSensitive(prov, "morph");
    ck_assert_msg(cJSON_IsString(it), "%s: no morph", path);
    ck_assert_int_eq(nb_morph_from_name(it->valuestring, &m, msg, sizeof msg), NB_OK);
    res = cJSON_GetObjectItemCaseSensitive(doc, "result");
    it = res ? cJSON_GetObjectItemCaseSensitive(res, "distance_m") : NULL;
    ck_assert_msg(cJSON_IsNumber(it), "%s: no result.distance_m", path);
    recorded = it->valuedouble;
    ck_assert_msg(nb_trial_config_from_recorded_json(text, &tc, msg, sizeof msg) == NB_OK, "%s: %s", path, msg);
    ck_assert_msg(nb_genome_load(path, &g, msg, sizeof msg) == NB_OK, "%s: %s", path, msg);
    ck_assert_int_eq(nb_trial_run(g, &m, &tc, 0.0, &r, msg, sizeof msg), NB_OK);
    printf("%s: %s walked %.3f m in %.2f s (%s); recorded %.3f m\n", path, m.name, r.distance_m, r.duration_s,
           nb_termination_str(r.termination), recorded);
    ck_assert_msg(fabs(r.distance_m - recorded) < 1e-6, "%s: replay walked %.4f m, the file records %.4f m", path,
                  r.distance_m, recorded);
    ck_assert_msg(r.distance_m >= 2.0, "%s: walks only %.2f m", path, r.distance_m);
    ck_assert_int_ne(r.termination, NB_TERM_UNSTABLE);
    {   /* the one-call replay of the document (nb_champion_run): the same trial, the same bits */
        nb_champion *c = NULL;
        nb_trial_result once;
        ck_assert_msg(nb_champion_load(path, &c, msg, sizeof msg) == NB_OK, "%s", msg);
        ck_assert_msg(nb_champion_run(c, 0.0, &once, msg, sizeof msg) == NB_OK, "%s", msg);
        ck_assert_int_eq(memcmp(&once, &r, sizeof r), 0);
        ck_assert_int_eq(nb_champion_run(c, 1.5, &once, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_int_eq(nb_champion_set_morph(c, NULL, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_champion_run(c, 0.0, &once, msg, sizeof msg), NB_ERR_NOT_FOUND);
        ck_assert_ptr_nonnull(strstr(msg, "no morphology"));
        nb_champion_destroy(c);
    }
    /* "walked upright": whatever it was evolved with, the body went along, not only the feet, and
     * nothing but the feet touched the ground */
    if (tc.distance_of != NB_DISTANCE_FOOT_AND_COM || !tc.fall_on_touch) {
        tc.distance_of = NB_DISTANCE_FOOT_AND_COM;
        tc.fall_on_touch = 1;
        ck_assert_int_eq(nb_trial_run(g, &m, &tc, 0.0, &r, msg, sizeof msg), NB_OK);
        ck_assert_msg(r.distance_m >= 2.0, "%s: upright, it walks only %.2f m", path, r.distance_m);
    }
    /* stepping: each foot off the ground at >= 5 % of the control ticks of the recorded trial */
    {
        nb_trial *t = NULL;
        int done = 0, ticks = 0, air[2] = {0, 0};
        ck_assert_msg(nb_trial_config_from_recorded_json(text, &tc, msg, sizeof msg) == NB_OK, "%s", msg);
        ck_assert_int_eq(nb_trial_create(g, &m, &tc, 0.0, &t, msg, sizeof msg), NB_OK);
        while (!done) {
            unsigned mask;
            ck_assert_int_eq(nb_trial_tick(t, &done, NULL, 0), NB_OK);
            mask = nb_biped_ground_mask(nb_trial_biped(t));
            air[0] += !(mask & (1u << NB_SEG_FOOT_R));
            air[1] += !(mask & (1u << NB_SEG_FOOT_L));
            ticks++;
        }
        nb_trial_destroy(t);
        printf("%s: feet off the ground at %.0f %% (right) and %.0f %% (left) of %d ticks\n", path,
               100.0 * air[0] / ticks, 100.0 * air[1] / ticks, ticks);
        ck_assert_msg(air[0] >= 0.05 * ticks && air[1] >= 0.05 * ticks,
                      "%s: a foot hardly leaves the ground (right %d, left %d of %d ticks): not stepping", path, air[0],
                      air[1], ticks);
    }
    if (walker) {
        ck_assert_msg(nb_trial_config_from_recorded_json(text, &tc, msg, sizeof msg) == NB_OK, "%s", msg);
        check_walk(path, g, &m, tc);
        check_bodies(path, g, &m, &tc);
    }
    nb_genome_destroy(g);
    cJSON_Delete(doc);
    nb_free(text);
}

/* Every *.json of a folder; returns how many. */
static int check_folder(const char *dir, int walkers)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    int n = 0;
    ck_assert_msg(d != NULL, "no folder %s", dir);
    while ((e = readdir(d)) != NULL) {
        char path[1024];
        size_t len = strlen(e->d_name);
        if (len < 6 || strcmp(e->d_name + len - 5, ".json") != 0) continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        check_one(path, walkers);
        n++;
    }
    closedir(d);
    return n;
}

START_TEST(test_shipped_champions)
{
    int walkers = check_folder("data/champions", 1), v6 = check_folder("data/champions/v6", 0);
    printf("%d walker(s) and %d v6 shuffler(s) checked\n", walkers, v6);
    if (walkers == 0) printf("no walker that meets the walking criteria is shipped (see data/runs/README.md)\n");
    ck_assert_msg(v6 > 0, "no champion under data/champions/v6/");
}
END_TEST

/* data/ holds what a user needs (configs, morphologies, champions, each run's stats, log and champion,
 * compressed checkpoints of runs to resume) and stays under 8 MB. */
static long long folder_bytes(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    long long n = 0;
    ck_assert_msg(d != NULL, "no folder %s", dir);
    while ((e = readdir(d)) != NULL) {
        char path[2048];
        struct stat st;
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (lstat(path, &st) != 0) continue;
        if (S_ISDIR(st.st_mode)) n += folder_bytes(path);
        else n += (long long)st.st_size;
    }
    closedir(d);
    return n;
}

START_TEST(test_data_small)
{
    long long n = folder_bytes("data");
    printf("data/ holds %.2f MB\n", n / 1e6);
    ck_assert_msg(n <= 8000000, "data/ holds %.2f MB, more than 8 MB", n / 1e6);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("champions");
    TCase *t = tcase_create("champions");
    SRunner *r;
    int failed;
    tcase_add_test(t, test_shipped_champions);
    tcase_add_test(t, test_data_small);
    tcase_set_timeout(t, 600);
    suite_add_tcase(s, t);
    r = srunner_create(s);
    srunner_run_all(r, CK_NORMAL);
    failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed ? 1 : 0;
}
