/* Ankles under the networks (issue 13, session 14; trial.ankle_outputs): a 6-output controller genome's
 * outputs 4 and 5 are its side's ankle sagittal and coronal targets (nb_controller_ankle_targets), the
 * biped takes them as offsets on the ankles' set-points (nb_biped_set_ankle_targets), the trial applies
 * them, the config field is read, recorded and checked, and the C export writes them (targets 7..10)
 * bit for bit in double, within the float bound in float32. Run from the repository root. */
#include "neatbiped/neatbiped.h"
#include "neatbiped/export.h"
#include "support/fixtures.h"

#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NS 19   /* sensor values per tick: all of nb_biped_sensors */
typedef char ns_is_nb_biped_sensors[sizeof(nb_biped_sensors) == NS * sizeof(double) ? 1 : -1];
#define NT (NB_CTRL_COUNT + NB_BIPED_ANKLE_TARGETS)   /* targets per tick with the ankles */

static const nb_controller_scales k_scales = {0.98, 1.55, 0.95};

static void setup_dir(void) { nb_test_dir_make("ankles"); }
static void teardown_dir(void) { nb_test_dir_remove(); }

/* a minimal controller genome of ni inputs and no outputs (the fixtures' grown genome at 0 generations) */
static nb_genome *minimal(int ni, int no, uint64_t seed) { return nb_test_grown_genome_shape(seed, 0, ni, no); }

/* n ticks of NS sensor values: smooth motions, switching contacts, a rocking, turning waist. */
static double *sequence(int n)
{
    double *v = (double *)malloc((size_t)n * NS * sizeof *v);
    int t, j;
    for (t = 0; t < n; t++) {
        double *s = v + (size_t)t * NS, ph = 0.07 * t * 2 * 3.14159265358979;
        for (j = 0; j < 7; j++) s[j] = 0.8 * sin(ph * (1 + 0.1 * j) + j) + 0.1 * sin(7.3 * t + j);
        s[7] = sin(ph) > 0 ? -1.0 : 1.0;
        s[8] = sin(ph) < 0.2 ? -1.0 : 1.0;
        s[9] = 0.3 * sin(ph);
        s[10] = -0.1 + 0.02 * sin(3.1 * t);
        s[11] = -0.3 * sin(ph);
        s[12] = 0.1 + 0.02 * cos(2.9 * t);
        s[13] = 0.95 + 0.05 * cos(2 * ph);
        s[14] = 1.2 + 0.4 * sin(ph + 0.3);
        s[15] = 0.2 * sin(ph + 1.0);
        s[16] = 0.12 * sin(ph + 0.4);
        s[17] = 0.05 + 0.08 * cos(2 * ph);
        s[18] = 1.3 * sin(t / 400.0);
        if (t % 97 == 50) for (j = 0; j < NS; j++) s[j] *= 40.0;   /* saturating */
    }
    return v;
}

/* The library's targets over seq: per tick the step's status and the NT targets (7, then the ankles'). */
static double *library_run(const nb_genome *g, const double *seq, int n, double tau, double hz, int reset, int reset_at)
{
    nb_controller *c = NULL;
    nb_controller_state *st = NULL;
    double *out = (double *)malloc((size_t)n * (NT + 1) * sizeof *out), tg[NB_CTRL_COUNT] = {0}, ank[4];
    void *mem;
    char msg[256];
    int t;
    ck_assert_msg(nb_controller_create(g, &c, msg, sizeof msg) == NB_OK, "%s", msg);
    mem = malloc(nb_controller_state_size(c));
    ck_assert_msg(nb_controller_state_init(c, &k_scales, mem, nb_controller_state_size(c), &st, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_controller_state_set_filter(st, tau, 0.07, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_state_set_clock(st, hz, 0.07, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_state_set_clock_reset(st, reset, msg, sizeof msg), NB_OK);
    for (t = 0; t < n; t++) {
        nb_biped_sensors s;
        if (t == reset_at) nb_controller_state_reset(st);
        memcpy(&s, seq + (size_t)t * NS, sizeof s);
        out[(NT + 1) * t] = nb_controller_step(st, &s, tg, NULL, 0) == NB_OK ? 0.0 : 1.0;
        memcpy(out + (NT + 1) * t + 1, tg, sizeof tg);
        ck_assert_int_eq(nb_controller_ankle_targets(st, ank, NULL, 0), NB_OK);
        memcpy(out + (NT + 1) * t + 1 + NB_CTRL_COUNT, ank, sizeof ank);
    }
    free(mem);
    nb_controller_destroy(c);
    return out;
}

START_TEST(test_layout)
{
    nb_genome *g4 = minimal(11, 4, 1), *g6 = minimal(16, 6, 2), *g5 = minimal(11, 5, 3);
    nb_controller *c = NULL;
    size_t sz = 0;
    char msg[512];
    ck_assert_int_eq(nb_controller_outputs_for(0), 4);
    ck_assert_int_eq(nb_controller_outputs_for(1), 6);
    ck_assert_int_eq(nb_controller_outputs_for(2), -1);
    ck_assert_int_eq(nb_controller_num_outputs(NULL), 0);
    ck_assert_int_eq(nb_controller_create(g4, &c, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_num_outputs(c), 4);
    nb_controller_destroy(c);
    ck_assert_int_eq(nb_controller_create(g6, &c, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_num_outputs(c), 6);
    ck_assert_int_eq(nb_controller_num_inputs(c), 16);
    nb_controller_destroy(c);
    ck_assert_int_eq(nb_controller_create(g5, &c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(c);
    ck_assert_msg(strstr(msg, "6 with the ankles") && strstr(msg, "has 11 and 5"), "%s", msg);
    ck_assert_int_eq(nb_controller_compiled_size(g5, &sz, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_controller_compiled_size(g6, &sz, msg, sizeof msg), NB_OK);
    ck_assert_uint_gt(sz, 0);
    nb_genome_destroy(g4);
    nb_genome_destroy(g6);
    nb_genome_destroy(g5);
}
END_TEST

/* The ankle targets are the networks' outputs 4 and 5 (right network: ankle_r, left: ankle_l), computed
 * here from the network runtime and nb_controller_inputs; 4-output controllers give 0.5. */
START_TEST(test_targets_are_outputs)
{
    nb_genome *g = nb_test_grown_genome_shape(5, 20, 11, 6), *g4 = minimal(11, 4, 4);
    nb_net *net = NULL;
    nb_net_state *side[2];
    void *nm[2];
    double *seq = sequence(400), *ref, *plain;
    char msg[256];
    int t, i, moved = 0;
    ck_assert_int_gt(nb_genome_num_nodes(g), 2 + 11 + 6);   /* hidden neurons */
    ck_assert_int_eq(nb_net_compile(g, &net, msg, sizeof msg), NB_OK);
    for (i = 0; i < 2; i++) {
        nm[i] = malloc(nb_net_state_size(net));
        ck_assert_int_eq(nb_net_state_init(net, nm[i], nb_net_state_size(net), &side[i], msg, sizeof msg), NB_OK);
        nb_net_state_set_side_bias(side[i], i ? -1.0 : 1.0);
    }
    ref = library_run(g, seq, 400, 0.0, 0.0, 0, -1);
    for (t = 0; t < 400; t++) {
        nb_biped_sensors s;
        double in[NB_CONTROLLER_NUM_INPUTS];
        const double *got = ref + (NT + 1) * t;
        memcpy(&s, seq + (size_t)t * NS, sizeof s);
        for (i = 0; i < 2; i++) {
            ck_assert_int_eq(nb_controller_inputs(&k_scales, &s, i, in, NULL, 0), NB_OK);
            nb_net_step(side[i], in);
        }
        ck_assert_double_eq(got[0], 0.0);
        ck_assert_double_eq(got[1 + NB_CTRL_HIP_R_CORONAL], nb_net_outputs(side[0])[0]);
        ck_assert_double_eq(got[1 + 7], nb_net_outputs(side[0])[4]);
        ck_assert_double_eq(got[1 + 8], nb_net_outputs(side[0])[5]);
        ck_assert_double_eq(got[1 + 9], nb_net_outputs(side[1])[4]);
        ck_assert_double_eq(got[1 + 10], nb_net_outputs(side[1])[5]);
        for (i = 7; i < NT; i++) {
            ck_assert(got[1 + i] >= 0.0 && got[1 + i] <= 1.0);
            moved += fabs(got[1 + i] - 0.5) > 0.05;
        }
    }
    ck_assert_int_gt(moved, 100);
    /* the filter: the first tick starts at 0.5, y = 0.5 + alpha (out - 0.5); a reset returns to 0.5 */
    free(ref);
    ref = library_run(g, seq, 400, 0.1, 0.0, 0, 200);
    plain = library_run(g, seq, 400, 0.0, 0.0, 0, 200);
    for (i = 7; i < NT; i++) {
        ck_assert_double_eq_tol(ref[1 + i], 0.5 + (1 - exp(-0.7)) * (plain[1 + i] - 0.5), 1e-15);
        ck_assert_double_eq_tol(ref[(NT + 1) * 200 + 1 + i], 0.5 + (1 - exp(-0.7)) * (plain[(NT + 1) * 200 + 1 + i] - 0.5), 1e-15);
    }
    free(ref);
    free(plain);
    ref = library_run(g4, seq, 50, 0.1, 0.0, 0, -1);
    for (t = 0; t < 50; t++)
        for (i = 7; i < NT; i++) ck_assert_double_eq(ref[(NT + 1) * t + 1 + i], 0.5);
    free(ref);
    ck_assert_int_eq(nb_controller_ankle_targets(NULL, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    for (i = 0; i < 2; i++) free(nm[i]);
    nb_net_destroy(net);
    nb_genome_destroy(g);
    nb_genome_destroy(g4);
    free(seq);
}
END_TEST

static nb_biped *standing(const nb_biped_config *cfg)
{
    nb_morph m;
    nb_biped *b = NULL;
    char msg[256];
    ck_assert_int_eq(nb_morph_from_name("male-p50", &m, msg, sizeof msg), NB_OK);
    ck_assert_msg(nb_biped_create(&m, cfg, &b, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_biped_set_harness(b, 1.0, msg, sizeof msg), NB_OK);
    return b;
}

/* The biped: no offset (0.5) is today's ankle bit for bit; 0.9 and 0.1 move an ankle to the ends of
 * its range; NaN is refused and changes nothing; with the parallel linkage the offset adds to it. */
START_TEST(test_biped_offsets)
{
    nb_biped_config cfg;
    nb_biped *a, *b;
    double half[4] = {0.5, 0.5, 0.5, 0.5}, push[4] = {0.9, 0.5, 0.5, 0.1}, bad[4] = {0.5, NAN, 0.5, 0.5};
    double ang[NB_DOF_COUNT], ang2[NB_DOF_COUNT];
    char msg[256];
    int k;
    nb_biped_config_default(&cfg);
    a = standing(&cfg);
    b = standing(&cfg);
    ck_assert_int_eq(nb_biped_set_ankle_targets(b, half, msg, sizeof msg), NB_OK);
    for (k = 0; k < 300; k++) {
        ck_assert_int_eq(nb_biped_step(a, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_biped_step(b, msg, sizeof msg), NB_OK);
    }
    ck_assert_uint_eq(nb_biped_state_hash(a), nb_biped_state_hash(b));
    ck_assert_int_eq(nb_biped_set_ankle_targets(b, bad, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "ankle_r_coronal") && strstr(msg, "is nan, not finite"), "%s", msg);
    ck_assert_int_eq(nb_biped_set_ankle_targets(NULL, half, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_biped_step(a, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_biped_step(b, msg, sizeof msg), NB_OK);
    ck_assert_uint_eq(nb_biped_state_hash(a), nb_biped_state_hash(b));
    ck_assert_int_eq(nb_biped_set_ankle_targets(b, push, msg, sizeof msg), NB_OK);
    for (k = 0; k < 150; k++) ck_assert_int_eq(nb_biped_step(b, msg, sizeof msg), NB_OK);   /* ~1 s */
    ck_assert_int_eq(nb_biped_joint_angles(b, ang, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_biped_joint_angles(a, ang2, msg, sizeof msg), NB_OK);
    fprintf(stderr, "ankle offsets: ankle_r_sagittal %.3f rad (held: %.3f), ankle_l_coronal %.3f (held: %.3f)\n",
            ang[NB_DOF_ANKLE_R_SAGITTAL], ang2[NB_DOF_ANKLE_R_SAGITTAL], ang[NB_DOF_ANKLE_L_CORONAL], ang2[NB_DOF_ANKLE_L_CORONAL]);
    ck_assert_double_gt(ang[NB_DOF_ANKLE_R_SAGITTAL], 0.5);    /* toward +pi/4 */
    ck_assert_double_lt(ang[NB_DOF_ANKLE_L_CORONAL], -0.15);   /* toward -pi/12 */
    ck_assert_double_lt(fabs(ang[NB_DOF_ANKLE_R_CORONAL]), 0.05);
    ck_assert_double_lt(fabs(ang2[NB_DOF_ANKLE_R_SAGITTAL]), 0.15);
    nb_biped_destroy(a);
    nb_biped_destroy(b);
    /* the parallel linkage: the offset adds to knee - hip; a bent knee shows it */
    cfg.ankle_parallel = 1;
    a = standing(&cfg);
    b = standing(&cfg);
    {
        double off[4] = {0.7, 0.5, 0.5, 0.5};
        ck_assert_int_eq(nb_biped_set_dof_target(a, NB_DOF_KNEE_R, 0.4, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_KNEE_R, 0.4, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_biped_set_ankle_targets(b, off, msg, sizeof msg), NB_OK);
    }
    for (k = 0; k < 150; k++) {
        ck_assert_int_eq(nb_biped_step(a, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_biped_step(b, msg, sizeof msg), NB_OK);
    }
    nb_biped_joint_angles(a, ang, NULL, 0);
    nb_biped_joint_angles(b, ang2, NULL, 0);
    /* a: ankle = knee - hip; b: that + (0.7 - 0.5) / 0.4 * pi/4 = + 0.39 rad */
    ck_assert_double_lt(fabs(ang[NB_DOF_ANKLE_R_SAGITTAL] - (ang[NB_DOF_KNEE_R] - ang[NB_DOF_HIP_R_SAGITTAL])), 0.05);
    ck_assert_double_lt(fabs(ang2[NB_DOF_ANKLE_R_SAGITTAL] - (ang2[NB_DOF_KNEE_R] - ang2[NB_DOF_HIP_R_SAGITTAL]) - 0.3927), 0.06);
    nb_biped_destroy(a);
    nb_biped_destroy(b);
}
END_TEST

START_TEST(test_config)
{
    nb_trial_config tc;
    char *json = NULL, msg[512];
    nb_trial_config_default(&tc);
    ck_assert_int_eq(tc.ankle_outputs, 0);
    tc.ankle_outputs = 2;
    nb_test_trial_config_refused(&tc, "ankle_outputs", "2");
    nb_trial_config_default(&tc);
    tc.ankle_outputs = 1;
    ck_assert_int_eq(nb_trial_config_validate(&tc, msg, sizeof msg), NB_OK);
    tc.biped.ankle_stiffness = 5;
    nb_test_trial_config_refused(&tc, "ankle_outputs", "ankle_stiffness = 5");
    tc.biped.ankle_stiffness = 0;
    ck_assert_int_eq(nb_trial_config_to_json(&tc, &json, msg, sizeof msg), NB_OK);
    ck_assert_ptr_nonnull(strstr(json, "\"ankle_outputs\":1"));
    nb_trial_config_default(&tc);
    {
        char *doc = (char *)malloc(strlen(json) + 32);
        sprintf(doc, "{\"trial\":%s}", json);
        ck_assert_int_eq(nb_trial_config_from_recorded_json(doc, &tc, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(tc.ankle_outputs, 1);
        free(doc);
    }
    nb_free(json);
    /* a recorded file from before the field: the held ankles */
    {
        char *text = nb_test_slurp("data/runs/sxw-female-p50-s1/champion.json");
        ck_assert_ptr_null(strstr(text, "ankle_outputs"));
        tc.ankle_outputs = 1;
        ck_assert_msg(nb_trial_config_from_recorded_json(text, &tc, msg, sizeof msg) == NB_OK, "%s", msg);
        ck_assert_int_eq(tc.ankle_outputs, 0);
        ck_assert_int_eq(tc.vestibular, 1);
        nb_free(text);
    }
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"ankle_outputs\":true}}", &tc, msg, sizeof msg) != NB_OK, 1);
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"ankle_outputs\":1}}", &tc, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(tc.ankle_outputs, 1);
}
END_TEST

/* biped.ankle_offset_range scales the offsets' span: 0.7 on a bent knee's parallel linkage is +0.39 rad
 * at 1 and +0.098 at 0.25; before any ankle call the setting changes nothing; the field is refused
 * outside (0, 1] naming it, and files without it read 1. */
START_TEST(test_offset_range)
{
    nb_biped_config cfg, quarter;
    nb_trial_config tc;
    nb_biped *a, *b;
    double off[4] = {0.7, 0.5, 0.5, 0.3}, ang[NB_DOF_COUNT], angq[NB_DOF_COUNT];
    char msg[512];
    int k;
    nb_biped_config_default(&cfg);
    ck_assert_double_eq(cfg.ankle_offset_range, 1.0);
    cfg.ankle_parallel = 1;
    quarter = cfg;
    quarter.ankle_offset_range = 0.25;
    a = standing(&cfg);
    b = standing(&quarter);
    for (k = 0; k < 100; k++) {   /* no ankle call yet: the same bits */
        ck_assert_int_eq(nb_biped_step(a, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_biped_step(b, msg, sizeof msg), NB_OK);
    }
    ck_assert_uint_eq(nb_biped_state_hash(a), nb_biped_state_hash(b));
    ck_assert_int_eq(nb_biped_set_dof_target(a, NB_DOF_KNEE_R, 0.4, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_KNEE_R, 0.4, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_biped_set_ankle_targets(a, off, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_biped_set_ankle_targets(b, off, msg, sizeof msg), NB_OK);
    for (k = 0; k < 150; k++) {
        ck_assert_int_eq(nb_biped_step(a, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_biped_step(b, msg, sizeof msg), NB_OK);
    }
    nb_biped_joint_angles(a, ang, NULL, 0);
    nb_biped_joint_angles(b, angq, NULL, 0);
    fprintf(stderr, "ankle_offset_range: +%.3f rad at 1, +%.3f at 0.25; left coronal %.3f / %.3f\n",
            ang[NB_DOF_ANKLE_R_SAGITTAL] - (ang[NB_DOF_KNEE_R] - ang[NB_DOF_HIP_R_SAGITTAL]),
            angq[NB_DOF_ANKLE_R_SAGITTAL] - (angq[NB_DOF_KNEE_R] - angq[NB_DOF_HIP_R_SAGITTAL]),
            ang[NB_DOF_ANKLE_L_CORONAL], angq[NB_DOF_ANKLE_L_CORONAL]);
    ck_assert_double_lt(fabs(ang[NB_DOF_ANKLE_R_SAGITTAL] - (ang[NB_DOF_KNEE_R] - ang[NB_DOF_HIP_R_SAGITTAL]) - 0.3927), 0.06);
    ck_assert_double_lt(fabs(angq[NB_DOF_ANKLE_R_SAGITTAL] - (angq[NB_DOF_KNEE_R] - angq[NB_DOF_HIP_R_SAGITTAL]) - 0.0982), 0.03);
    /* left coronal at 0.3: targets -(0.2 / 0.4) pi/12 = -0.131 at 1 and -0.033 at 0.25; the loaded foot
     * gets to ~0.6 of either (measured -0.080 / -0.019), so the quarter's share of the full deflection */
    ck_assert_double_lt(ang[NB_DOF_ANKLE_L_CORONAL], -0.05);
    ck_assert_double_lt(angq[NB_DOF_ANKLE_L_CORONAL], -0.005);
    ck_assert_double_gt(angq[NB_DOF_ANKLE_L_CORONAL] / ang[NB_DOF_ANKLE_L_CORONAL], 0.15);
    ck_assert_double_lt(angq[NB_DOF_ANKLE_L_CORONAL] / ang[NB_DOF_ANKLE_L_CORONAL], 0.35);
    nb_biped_destroy(a);
    nb_biped_destroy(b);
    nb_trial_config_default(&tc);
    tc.biped.ankle_offset_range = 0;
    nb_test_trial_config_refused(&tc, "ankle_offset_range", "0");
    tc.biped.ankle_offset_range = 1.5;
    nb_test_trial_config_refused(&tc, "ankle_offset_range", "1.5");
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"biped\":{\"ankle_offset_range\":0.25}}}", &tc, msg, sizeof msg), NB_OK);
    ck_assert_double_eq(tc.biped.ankle_offset_range, 0.25);
    {
        char *text = nb_test_slurp("data/runs/au-female-p50-s1/champion.json");
        ck_assert_ptr_null(strstr(text, "ankle_offset_range"));
        ck_assert_msg(nb_trial_config_from_recorded_json(text, &tc, msg, sizeof msg) == NB_OK, "%s", msg);
        ck_assert_double_eq(tc.biped.ankle_offset_range, 1.0);
        ck_assert_int_eq(tc.ankle_outputs, 1);
        nb_free(text);
    }
}
END_TEST

/* A trial with the ankles applies them: it is the loop of controller, biped and ankle targets, bit for
 * bit; without the ankle call the body moves otherwise. The genome shape must match the setting. */
START_TEST(test_trial_applies)
{
    nb_genome *g = nb_test_grown_genome_shape(7, 20, 16, 6), *g4 = nb_test_grown_genome_inputs(8, 5, 16);
    nb_trial_config tc;
    nb_trial *t = NULL;
    nb_morph m;
    char msg[512];
    int k, done = 0, run, ticks = 60;
    uint64_t hash[2] = {0, 0};
    double ank[4];
    nb_trial_config_default(&tc);
    tc.harness_gens = 0;
    tc.clock_hz = 0.9;
    tc.clock_reset = 1;
    tc.vestibular = 1;
    tc.output_tau_s = 0.1;
    tc.ankle_outputs = 1;
    tc.biped.ankle_parallel = 1;
    tc.fall_on_touch = 0;   /* a random network: let it fall without ending the trial */
    tc.fall_fraction = 0.01;
    ck_assert_int_eq(nb_morph_from_name("male-p50", &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_create(g4, &m, &tc, 1.0, &t, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "4 outputs") && strstr(msg, "ankle_outputs is 1"), "%s", msg);
    tc.ankle_outputs = 0;
    ck_assert_int_eq(nb_trial_create(g, &m, &tc, 1.0, &t, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "6 outputs") && strstr(msg, "ankle_outputs is 0"), "%s", msg);
    tc.ankle_outputs = 1;
    ck_assert_msg(nb_trial_create(g, &m, &tc, 1.0, &t, msg, sizeof msg) == NB_OK, "%s", msg);
    nb_trial_ankle_targets(t, ank);
    ck_assert_double_eq(ank[0], 0.5);
    for (k = 0; k < ticks && !done; k++) ck_assert_int_eq(nb_trial_tick(t, &done, msg, sizeof msg), NB_OK);
    {
        nb_trial_result r;
        nb_trial_result_get(t, &r);
        ck_assert_msg(!done, "the trial ended at tick %d (%s, %.2f s)", r.ticks, nb_termination_str(r.termination), r.duration_s);
    }
    nb_trial_ankle_targets(t, ank);
    ck_assert_double_ne(ank[0], 0.5);
    {   /* the same loop by hand, with (run 0) and without (run 1) the ankle targets */
        const uint64_t th = nb_biped_state_hash(nb_trial_biped(t));
        for (run = 0; run < 2; run++) {
            nb_controller *c = NULL;
            nb_controller_state *st = NULL;
            nb_controller_scales sc;
            nb_biped *b = NULL;
            double tg[NB_CTRL_COUNT];
            void *mem;
            int i, j;
            ck_assert_int_eq(nb_controller_create(g, &c, msg, sizeof msg), NB_OK);
            ck_assert_int_eq(nb_controller_scales_for(&m, &sc, msg, sizeof msg), NB_OK);
            mem = malloc(nb_controller_state_size(c));
            ck_assert_int_eq(nb_controller_state_init(c, &sc, mem, nb_controller_state_size(c), &st, msg, sizeof msg), NB_OK);
            ck_assert_int_eq(nb_controller_state_set_filter(st, 0.1, 0.07, msg, sizeof msg), NB_OK);
            ck_assert_int_eq(nb_controller_state_set_clock(st, 0.9, 0.07, msg, sizeof msg), NB_OK);
            ck_assert_int_eq(nb_controller_state_set_clock_reset(st, 1, msg, sizeof msg), NB_OK);
            ck_assert_int_eq(nb_biped_create(&m, &tc.biped, &b, msg, sizeof msg), NB_OK);
            ck_assert_int_eq(nb_biped_set_harness(b, 1.0, msg, sizeof msg), NB_OK);
            for (i = 0; i < ticks; i++) {
                nb_biped_sensors s;
                nb_biped_sensors_get(b, &s, NULL, 0);
                ck_assert_int_eq(nb_controller_step(st, &s, tg, msg, sizeof msg), NB_OK);
                ck_assert_int_eq(nb_biped_set_targets(b, tg, msg, sizeof msg), NB_OK);
                if (run == 0) {
                    nb_controller_ankle_targets(st, ank, NULL, 0);
                    ck_assert_int_eq(nb_biped_set_ankle_targets(b, ank, msg, sizeof msg), NB_OK);
                }
                for (j = 0; j < 10; j++) ck_assert_int_eq(nb_biped_step(b, msg, sizeof msg), NB_OK);
            }
            hash[run] = nb_biped_state_hash(b);
            nb_biped_destroy(b);
            free(mem);
            nb_controller_destroy(c);
        }
        ck_assert_uint_eq(hash[0], th);
        ck_assert_uint_ne(hash[1], th);
    }
    nb_trial_destroy(t);
    nb_genome_destroy(g);
    nb_genome_destroy(g4);
}
END_TEST

/* The export: a driver runs the generated controller (array, struct and static APIs must agree) and
 * writes its 11 targets a tick, compared with the library's 7 + 4. */
static const char *k_driver =
    "#include HDR\n"
    "#include <stdio.h>\n"
    "#include <string.h>\n"
    "#define CAT2(a, b) a##b\n"
    "#define CAT(a, b) CAT2(a, b)\n"
    "#define P(x) CAT(PFX, x)\n"
    "#define NSEN (int)(sizeof(P(sensors)) / sizeof(P(real)))\n"
    "int main(int argc, char **argv)\n"
    "{\n"
    "    FILE *fi, *fo;\n"
    "    double hdr[5], v[19], o[12];\n"
    "    P(real) a[NSEN], t1[AK_NUM_TARGETS], t2[AK_NUM_TARGETS];\n"
    "    P(scales) sc;\n"
    "    P(sensors) s;\n"
    "    static P(state) st1;\n"
    "    long n, t, reset_at;\n"
    "    int i, r1, r2;\n"
    "    if (AK_NUM_TARGETS != 11) return 4;\n"
    "    if (argc != 3 || !(fi = fopen(argv[1], \"rb\")) || !(fo = fopen(argv[2], \"wb\"))) return 2;\n"
    "    if (fread(hdr, sizeof(double), 5, fi) != 5) return 2;\n"
    "    sc.waist_height = (P(real))hdr[0]; sc.speed = (P(real))hdr[1]; sc.length = (P(real))hdr[2];\n"
    "    n = (long)hdr[3]; reset_at = (long)hdr[4];\n"
    "    memset(t1, 0, sizeof t1); memset(t2, 0, sizeof t2);\n"
    "    P(state_reset)(&st1); P(reset)();\n"
    "    for (t = 0; t < n; t++) {\n"
    "        if (fread(v, sizeof(double), 19, fi) != 19) return 2;\n"
    "        for (i = 0; i < NSEN; i++) a[i] = (P(real))v[i];\n"
    "        memcpy(&s, a, sizeof s);\n"
    "        if (t == reset_at) { P(state_reset)(&st1); P(reset)(); }\n"
    "        r1 = P(state_step_array)(&st1, a, &sc, t1);\n"
    "        r2 = P(step)(&s, &sc, t2);\n"
    "        if (r1 != r2 || memcmp(t1, t2, sizeof t1)) return 3;\n"
    "        o[0] = r1 ? 1.0 : 0.0;\n"
    "        for (i = 0; i < 11; i++) o[1 + i] = (double)t1[i];\n"
    "        if (fwrite(o, sizeof(double), 12, fo) != 12) return 2;\n"
    "    }\n"
    "    return fclose(fo) != 0;\n"
    "}\n";

static double *exported_run(const nb_genome *g, nb_export_precision prec, const double *seq, int n, int reset_at, double tau,
                            double hz, int reset)
{
    nb_export_options o;
    char msg[256], cmd[2048];
    double hdr[5] = {k_scales.waist_height, k_scales.speed, k_scales.length, (double)n, (double)reset_at};
    double *out = (double *)malloc((size_t)n * (NT + 1) * sizeof *out);
    FILE *f;
    nb_export_options_default(&o);
    o.prefix = "ak_";
    o.precision = prec;
    o.filter_tau_s = tau;
    o.clock_hz = hz;
    o.clock_reset = reset;
    ck_assert_msg(nb_controller_export_c(g, nb_test_in_dir("ak_ctl.c"), nb_test_in_dir("ak_ctl.h"), &o, msg, sizeof msg) == NB_OK,
                  "%s", msg);
    {
        char *h = nb_test_slurp(nb_test_in_dir("ak_ctl.h"));
        ck_assert_ptr_nonnull(strstr(h, "#define AK_ANKLES 1"));
        ck_assert_ptr_nonnull(strstr(h, "#define AK_NUM_TARGETS 11"));
        nb_free(h);
    }
    f = fopen(nb_test_in_dir("drv.c"), "w");
    ck_assert_ptr_nonnull(f);
    fputs(k_driver, f);
    fclose(f);
    snprintf(cmd, sizeof cmd, "cc -std=c99 -Wall -Wextra -Werror -pedantic -O2 '-DHDR=\"ak_ctl.h\"' -DPFX=ak_ -I'%s' '%s' '%s' "
             "-o '%s' -lm", nb_test_dir(), nb_test_in_dir("drv.c"), nb_test_in_dir("ak_ctl.c"), nb_test_in_dir("drv"));
    ck_assert_int_eq(system(cmd), 0);
    f = fopen(nb_test_in_dir("seq.bin"), "wb");
    ck_assert_int_eq((int)fwrite(hdr, sizeof(double), 5, f), 5);
    ck_assert_int_eq((int)fwrite(seq, sizeof(double), (size_t)n * NS, f), n * NS);
    fclose(f);
    snprintf(cmd, sizeof cmd, "'%s' '%s' '%s'", nb_test_in_dir("drv"), nb_test_in_dir("seq.bin"), nb_test_in_dir("out.bin"));
    ck_assert_int_eq(system(cmd), 0);
    f = fopen(nb_test_in_dir("out.bin"), "rb");
    ck_assert_int_eq((int)fread(out, sizeof(double), (size_t)n * (NT + 1), f), n * (NT + 1));
    fclose(f);
    return out;
}

START_TEST(test_export)
{
    const int n = 2400;
    double *seq = sequence(n), worst = 0;
    int k;
    seq[(size_t)900 * NS + 3] = NAN;   /* a refused tick */
    for (k = 0; k < 3; k++) {   /* with the filter, the clock and phase resetting (16 inputs), and (k = 2) none of them */
        nb_genome *g = k == 0 ? nb_test_grown_genome_shape(11, 25, 16, 6) : k == 1 ? minimal(16, 6, 12)
                                                                            : nb_test_grown_genome_shape(13, 25, 11, 6);
        const double tau = k < 2 ? 0.1 : 0.0, hz = k < 2 ? 0.9 : 0.0;
        const int reset = k < 2;
        double *ref = library_run(g, seq, n, tau, hz, reset, 1700), *got = exported_run(g, NB_EXPORT_DOUBLE, seq, n, 1700, tau, hz, reset);
        int t, j;
        ck_assert_double_eq(ref[(NT + 1) * 900], 1.0);
        for (t = 0; t < n; t++)
            for (j = 0; j <= NT; j++)
                ck_assert_msg(ref[(NT + 1) * t + j] == got[(NT + 1) * t + j], "genome %d tick %d value %d: %.17g vs %.17g", k, t, j,
                              ref[(NT + 1) * t + j], got[(NT + 1) * t + j]);
        free(got);
        got = exported_run(g, NB_EXPORT_FLOAT, seq, n, 1700, tau, hz, reset);
        for (t = 0; t < n; t++) {
            ck_assert_double_eq(ref[(NT + 1) * t], got[(NT + 1) * t]);
            for (j = 1; j <= NT; j++) {
                const double d = fabs(ref[(NT + 1) * t + j] - got[(NT + 1) * t + j]);
                if (d > worst) worst = d;
            }
        }
        free(got);
        free(ref);
        nb_genome_destroy(g);
    }
    fprintf(stderr, "ankle export, float: worst %.3g\n", worst);
    {   /* the ankles' span for the host: 1 by default, as given; refused outside (0, 1], naming it */
        nb_genome *g6 = minimal(16, 6, 5);
        nb_export_options eo;
        char *c = NULL, *h = NULL, m2[256];
        nb_export_options_default(&eo);
        ck_assert_int_eq(nb_controller_export_c_text(g6, &eo, &c, &h, m2, sizeof m2), NB_OK);
        ck_assert_msg(strstr(h, "#define NBC_ANKLE_OFFSET_RANGE 1\n") != NULL, "%s", h);
        nb_export_text_free(c);
        nb_export_text_free(h);
        eo.ankle_offset_range = 0.5;
        ck_assert_int_eq(nb_controller_export_c_text(g6, &eo, &c, &h, m2, sizeof m2), NB_OK);
        ck_assert_ptr_nonnull(strstr(h, "#define NBC_ANKLE_OFFSET_RANGE 0.5\n"));
        nb_export_text_free(c);
        nb_export_text_free(h);
        eo.ankle_offset_range = 0;
        ck_assert_int_eq(nb_controller_export_c_text(g6, &eo, &c, &h, m2, sizeof m2), NB_ERR_INVALID_ARG);
        ck_assert_msg(strstr(m2, "ankle_offset_range = 0"), "%s", m2);
        nb_genome_destroy(g6);
    }
    {   /* a 4-output genome exports as before: 7 targets, no ANKLES */
        nb_genome *g4 = minimal(11, 4, 5);
        char *c = NULL, *h = NULL, m2[256];
        ck_assert_int_eq(nb_controller_export_c_text(g4, NULL, &c, &h, m2, sizeof m2), NB_OK);
        ck_assert_ptr_nonnull(strstr(h, "#define NBC_NUM_TARGETS 7   /* joint targets written per step */"));
        ck_assert_ptr_null(strstr(h, "ANKLES"));
        nb_export_text_free(c);
        nb_export_text_free(h);
        nb_genome_destroy(g4);
    }
    ck_assert_double_lt(worst, 1e-5);
    ck_assert_double_gt(worst, 0.0);
    free(seq);
}
END_TEST

/* The gait metrics count the ankle targets' period-2 reversals when given, and only then. */
START_TEST(test_gait_reversals)
{
    nb_biped_config cfg;
    nb_biped *b;
    nb_gait *g = NULL;
    nb_gait_metrics m;
    double tg[NB_CTRL_COUNT] = {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5}, ak[4] = {0.5, 0.5, 0.5, 0.5}, bad[4] = {0.5, 0.5, INFINITY, 0.5};
    char msg[256], *json = NULL;
    int k, j, pass;
    nb_biped_config_default(&cfg);
    b = standing(&cfg);
    ck_assert_int_eq(nb_gait_create(200, &g, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_gait_add_ankles(g, ak, msg, sizeof msg), NB_ERR_STATE);
    for (pass = 0; pass < 2; pass++) {
        nb_gait_clear(g);
        for (k = 0; k < 100; k++) {
            ak[2] = k % 2 ? 0.9 : 0.1;   /* the left ankle's sagittal target flips every tick */
            for (j = 0; j < 10; j++) nb_biped_step(b, NULL, 0);
            ck_assert_int_eq(nb_gait_add(g, b, tg, msg, sizeof msg), NB_OK);
            if (pass) ck_assert_int_eq(nb_gait_add_ankles(g, ak, msg, sizeof msg), NB_OK);
        }
        ck_assert_int_eq(nb_gait_metrics_get(g, &m, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_gait_metrics_to_json(&m, &json, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(m.ankles, pass);
        if (pass) {
            ck_assert_double_eq_tol(m.ankle_reversal_rate[2], 0.98, 1e-12);
            ck_assert_double_eq(m.ankle_reversal_rate[0], 0.0);
            ck_assert_double_eq_tol(m.reversal_rate_max, 0.98, 1e-12);
            ck_assert_ptr_nonnull(strstr(json, "\"ankle_l_sagittal\":0.98"));
        } else {
            ck_assert(isnan(m.ankle_reversal_rate[2]));
            ck_assert_double_eq(m.reversal_rate_max, 0.0);
            ck_assert_ptr_null(strstr(json, "ankle_l_sagittal"));
        }
        nb_free(json);
    }
    ck_assert_int_eq(nb_gait_add_ankles(g, bad, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "ankle_l_sagittal") && strstr(msg, "inf"), "%s", msg);
    {   /* after a refused sample there is nothing to complete: the previous sample keeps its targets */
        double nan7[NB_CTRL_COUNT] = {0.5, 0.5, NAN, 0.5, 0.5, 0.5, 0.5};
        ck_assert_int_eq(nb_gait_add(g, b, nan7, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_int_eq(nb_gait_add_ankles(g, ak, msg, sizeof msg), NB_ERR_STATE);
        ck_assert_msg(strstr(msg, "failed"), "%s", msg);
    }
    ck_assert_int_eq(nb_gait_metrics_get(g, &m, msg, sizeof msg), NB_OK);
    ck_assert_double_eq_tol(m.ankle_reversal_rate[2], 0.98, 1e-12);   /* nothing recorded */
    nb_gait_destroy(g);
    nb_biped_destroy(b);
}
END_TEST

/* nb_pop_add_outputs: a population gets the ankles' two outputs, unconnected; every genome then walks the
 * same bits under trial.ankle_outputs 1 as before without it, its genome is valid (a JSON round trip), and
 * evolution goes on to connect the new outputs. */
START_TEST(test_pop_add_outputs)
{
    nb_pop *p = nb_test_grown_pop(21, 12);
    nb_trial_config t0, t1;
    nb_trial_result r0[6], r1;
    nb_morph m;
    char msg[512], *json = NULL;
    int i, j, k, linked = 0;
    const int n = nb_pop_size(p), ni = NB_CONTROLLER_NUM_INPUTS;
    uint32_t hidden_before = 0;
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    nb_trial_config_default(&t0);
    t0.duration_s = 3;
    t0.output_tau_s = 0.1;
    t0.biped.ankle_parallel = 1;
    t1 = t0;
    t1.ankle_outputs = 1;
    for (i = 0; i < 6; i++) ck_assert_int_eq(nb_trial_run(nb_pop_genome(p, i * (n / 6)), &m, &t0, 0.5, &r0[i], msg, sizeof msg), NB_OK);
    for (i = 0; i < nb_genome_num_nodes(nb_pop_genome(p, 0)); i++) {
        nb_node_info ni_;
        nb_genome_node(nb_pop_genome(p, 0), i, &ni_, NULL, 0);
        if (ni_.kind == NB_NODE_HIDDEN) hidden_before++;
    }
    ck_assert_int_eq(nb_pop_add_outputs(p, 0, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_pop_add_outputs(NULL, 2, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_pop_add_outputs(p, NB_CONTROLLER_NUM_ANKLE_OUTPUTS, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_pop_config(p)->num_outputs, 6);
    for (i = 0; i < 6; i++) {
        const nb_genome *g = nb_pop_genome(p, i * (n / 6));
        nb_genome *back = NULL;
        ck_assert_int_eq(nb_genome_num_outputs(g), 6);
        ck_assert_int_eq(nb_genome_to_json(g, &json, msg, sizeof msg), NB_OK);
        ck_assert_msg(nb_genome_from_json(json, &back, msg, sizeof msg) == NB_OK, "%s", msg);   /* every invariant holds */
        nb_genome_destroy(back);
        nb_free(json);
        ck_assert_int_eq(nb_trial_run(g, &m, &t1, 0.5, &r1, msg, sizeof msg), NB_OK);
        ck_assert_msg(r1.distance_m == r0[i].distance_m && r1.duration_s == r0[i].duration_s && r1.fitness == r0[i].fitness &&
                      r1.ticks == r0[i].ticks, "genome %d: %.17g m in %.17g s, before %.17g m in %.17g s", i * (n / 6),
                      r1.distance_m, r1.duration_s, r0[i].distance_m, r0[i].duration_s);
        ck_assert_int_eq(nb_trial_run(g, &m, &t0, 0.5, &r1, msg, sizeof msg), NB_ERR_INVALID_ARG);   /* 6 outputs need the setting */
    }
    {   /* the new outputs are the fixed neurons 2 + ni + 4 and + 5, the hidden ones follow them */
        const nb_genome *g = nb_pop_genome(p, 0);
        nb_node_info a, b;
        uint32_t hidden_after = 0;
        nb_genome_node(g, 2 + ni + 4, &a, NULL, 0);
        nb_genome_node(g, 2 + ni + 5, &b, NULL, 0);
        ck_assert_int_eq(a.kind, NB_NODE_OUTPUT);
        ck_assert_int_eq(b.kind, NB_NODE_OUTPUT);
        for (i = 0; i < nb_genome_num_nodes(g); i++) {
            nb_genome_node(g, i, &a, NULL, 0);
            if (a.kind == NB_NODE_HIDDEN) { hidden_after++; ck_assert_int_ge(i, 2 + ni + 6); }
        }
        ck_assert_uint_eq(hidden_after, hidden_before);
    }
    for (k = 0; k < 8; k++) {   /* evolution links them */
        for (i = 0; i < n; i++) {
            const nb_genome *g = nb_pop_genome(p, i);
            ck_assert_int_eq(nb_pop_set_fitness(p, i, nb_genome_num_conns(g) + 0.01 * i, NULL, 0), NB_OK);
        }
        ck_assert_msg(nb_pop_advance(p, msg, sizeof msg) == NB_OK, "%s", msg);
    }
    for (i = 0; i < n; i++) {
        const nb_genome *g = nb_pop_genome(p, i);
        for (j = 0; j < nb_genome_num_conns(g); j++) {
            nb_conn_info c;
            nb_genome_conn(g, j, &c, NULL, 0);
            linked += c.to == 2 + ni + 4 || c.to == 2 + ni + 5;
        }
    }
    ck_assert_int_gt(linked, 0);
    nb_pop_destroy(p);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("ankles");
    TCase *tc = tcase_create("core");
    tcase_add_unchecked_fixture(tc, setup_dir, teardown_dir);
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, test_layout);
    tcase_add_test(tc, test_targets_are_outputs);
    tcase_add_test(tc, test_biped_offsets);
    tcase_add_test(tc, test_config);
    tcase_add_test(tc, test_offset_range);
    tcase_add_test(tc, test_trial_applies);
    tcase_add_test(tc, test_export);
    tcase_add_test(tc, test_gait_reversals);
    tcase_add_test(tc, test_pop_add_outputs);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(suite());
    int failed;
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
