/* Every genome shipped under data/champions/ came from our own evolve: it carries its provenance
 * (command, seed, generation, wall time, morphology), and a replay with the harness off walks the
 * distance it records, at least 2 m upright (issue 4's bar; the paper: 28 of 30 runs), stepping:
 * each foot is off the ground at some of the control ticks (a body that skates one foot along the
 * ground the whole way, which evolve also finds, is not walking). */
#include <check.h>
#include <cJSON.h>
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "neatbiped/neatbiped.h"

static void check_one(const char *path)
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
            ck_assert_int_eq(nb_trial_tick(t, &done), NB_OK);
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
    nb_genome_destroy(g);
    cJSON_Delete(doc);
    nb_free(text);
}

START_TEST(test_shipped_champions)
{
    DIR *d = opendir("data/champions");
    struct dirent *e;
    int n = 0;
    ck_assert_ptr_nonnull(d);
    while ((e = readdir(d)) != NULL) {
        char path[1024];
        size_t len = strlen(e->d_name);
        if (len < 6 || strcmp(e->d_name + len - 5, ".json") != 0) continue;
        snprintf(path, sizeof path, "data/champions/%s", e->d_name);
        check_one(path);
        n++;
    }
    closedir(d);
    printf("%d champion(s) checked\n", n);
    ck_assert_msg(n > 0, "no champion under data/champions/");
}
END_TEST

int main(void)
{
    Suite *s = suite_create("champions");
    TCase *t = tcase_create("champions");
    SRunner *r;
    int failed;
    tcase_add_test(t, test_shipped_champions);
    tcase_set_timeout(t, 600);
    suite_add_tcase(s, t);
    r = srunner_create(s);
    srunner_run_all(r, CK_NORMAL);
    failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed ? 1 : 0;
}
