/* Controller and trial: the bilateral wiring, the embeddable state, the harness schedule, the
 * fitness and early stops, determinism across runs and threads, and bad input. */
#include <check.h>
#include <cJSON.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "neatbiped/neatbiped.h"
#include "support/alloc_count.h"
#include "support/fixtures.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static nb_genome *controller_genome(uint64_t seed)
{
    nb_neat_config cfg;
    nb_genome *g = NULL;
    char msg[256];
    nb_neat_config_default(&cfg);
    cfg.num_inputs = NB_CONTROLLER_NUM_INPUTS;
    cfg.num_outputs = NB_CONTROLLER_NUM_OUTPUTS;
    ck_assert_int_eq(nb_genome_create_minimal(&cfg, seed, &g, msg, sizeof msg), NB_OK);
    return g;
}

static nb_biped_sensors some_sensors(void)
{
    nb_biped_sensors s;
    int i;
    memset(&s, 0, sizeof s);
    for (i = 0; i < NB_CTRL_COUNT; i++) s.joint[i] = 0.1 * (i + 1) - 0.35;
    s.contact[0] = -1; s.contact[1] = 1;
    s.foot_offset[0][0] = 0.12; s.foot_offset[0][1] = -0.09;
    s.foot_offset[1][0] = -0.05; s.foot_offset[1][1] = 0.11;
    s.waist_height = 0.93;
    s.com_vel[0] = 0.7; s.com_vel[1] = -0.2;
    return s;
}

START_TEST(test_harness_schedule)
{
    ck_assert_double_eq_tol(nb_harness_strength(0, 150), 1.0, 1e-15);
    ck_assert_double_eq_tol(nb_harness_strength(75, 150), 1.0 - sin(M_PI / 4), 1e-15);
    ck_assert_double_eq_tol(nb_harness_strength(149, 150), 1.0 - sin(M_PI / 2 * 149.0 / 150.0), 1e-15);
    ck_assert(nb_harness_strength(150, 150) == 0.0);
    ck_assert(nb_harness_strength(1000, 150) == 0.0);
    ck_assert(nb_harness_strength(0, 0) == 0.0);
}
END_TEST

/* The left network must see the mirror image: mirroring the body's sensors and swapping the sides
 * gives the left network exactly what the right one saw. */
START_TEST(test_inputs_mirrored)
{
    nb_controller_scales sc = {0.95, 1.45, 0.85};
    nb_biped_sensors s = some_sensors(), m;
    double inR[NB_CONTROLLER_NUM_INPUTS], inL[NB_CONTROLLER_NUM_INPUTS];
    int i;
    m = s;
    m.joint[NB_CTRL_SPINE_TRANSVERSE] = -s.joint[NB_CTRL_SPINE_TRANSVERSE];
    for (i = 0; i < 3; i++) {
        m.joint[NB_CTRL_HIP_L_CORONAL + i] = s.joint[NB_CTRL_HIP_R_CORONAL + i];
        m.joint[NB_CTRL_HIP_R_CORONAL + i] = s.joint[NB_CTRL_HIP_L_CORONAL + i];
    }
    m.contact[0] = s.contact[1]; m.contact[1] = s.contact[0];
    m.foot_offset[1][0] = s.foot_offset[0][0]; m.foot_offset[1][1] = -s.foot_offset[0][1];
    m.foot_offset[0][0] = s.foot_offset[1][0]; m.foot_offset[0][1] = -s.foot_offset[1][1];
    m.com_vel[1] = -s.com_vel[1];
    ck_assert_int_eq(nb_controller_inputs(&sc, &s, 0, inR, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_controller_inputs(&sc, &m, 1, inL, NULL, 0), NB_OK);
    for (i = 0; i < NB_CONTROLLER_NUM_INPUTS; i++) ck_assert_double_eq(inR[i], inL[i]);
    /* a side other than 0/1, or a NULL argument: refused, inputs untouched */
    {
        double keep[NB_CONTROLLER_NUM_INPUTS];
        memcpy(keep, inL, sizeof keep);
        ck_assert_int_eq(nb_controller_inputs(&sc, &s, 2, inL, NULL, 0), NB_ERR_INVALID_ARG);
        ck_assert_int_eq(nb_controller_inputs(&sc, &s, -1, inL, NULL, 0), NB_ERR_INVALID_ARG);
        ck_assert_int_eq(nb_controller_inputs(NULL, &s, 0, inL, NULL, 0), NB_ERR_INVALID_ARG);
        ck_assert_int_eq(nb_controller_inputs(&sc, NULL, 0, inL, NULL, 0), NB_ERR_INVALID_ARG);
        ck_assert_int_eq(nb_controller_inputs(&sc, &s, 0, NULL, NULL, 0), NB_ERR_INVALID_ARG);
        ck_assert_int_eq(memcmp(keep, inL, sizeof keep), 0);
    }
    /* and the scaling is what the header says */
    ck_assert_double_eq_tol(inR[1], 0.93 / 0.95, 1e-15);
    ck_assert_double_eq_tol(inR[2], 0.7 / 1.45, 1e-15);
    ck_assert_double_eq_tol(inR[8], -0.09 / 0.85, 1e-15);
    ck_assert_double_eq(inR[9], -1);
    ck_assert_double_eq(inR[10], 1);
}
END_TEST

/* The controller's targets equal two independent network runs with side biases +1 / -1. */
START_TEST(test_controller_matches_two_networks)
{
    nb_genome *g = controller_genome(7);
    nb_controller *c = NULL;
    nb_controller_state *st = NULL;
    nb_net *net = NULL;
    nb_net_state *nR = NULL, *nL = NULL;
    nb_controller_scales sc = {0.95, 1.45, 0.85};
    nb_biped_sensors s = some_sensors();
    double t[NB_CTRL_COUNT], inR[NB_CONTROLLER_NUM_INPUTS], inL[NB_CONTROLLER_NUM_INPUTS];
    void *mem;
    long before;
    int k;
    char msg[256];
    ck_assert_int_eq(nb_controller_create(g, &c, msg, sizeof msg), NB_OK);
    mem = malloc(nb_controller_state_size(c));
    ck_assert_int_eq(nb_controller_state_init(c, &sc, mem, nb_controller_state_size(c), &st, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_net_compile(g, &net, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_net_state_create(net, &nR, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_state_create(net, &nL, NULL, 0), NB_OK);
    nb_net_state_set_side_bias(nR, 1.0);
    nb_net_state_set_side_bias(nL, -1.0);
    for (k = 0; k < 5; k++) {
        const double *oR, *oL;
        nb_status rc;
        long after;
        s.com_vel[0] += 0.1;
        /* no Check assertion between the two counts: Check itself allocates when it records one */
        before = nb_test_alloc_count();
        rc = nb_controller_step(st, &s, t, NULL, 0);
        after = nb_test_alloc_count();
        ck_assert_int_eq(rc, NB_OK);
        ck_assert_int_eq(after, before);   /* a tick never allocates */
        nb_controller_inputs(&sc, &s, 0, inR, NULL, 0);
        nb_controller_inputs(&sc, &s, 1, inL, NULL, 0);
        nb_net_step(nR, inR);
        nb_net_step(nL, inL);
        oR = nb_net_outputs(nR);
        oL = nb_net_outputs(nL);
        ck_assert_double_eq(t[NB_CTRL_HIP_R_CORONAL], oR[0]);
        ck_assert_double_eq(t[NB_CTRL_HIP_R_SAGITTAL], oR[1]);
        ck_assert_double_eq(t[NB_CTRL_KNEE_R], oR[2]);
        ck_assert_double_eq(t[NB_CTRL_HIP_L_CORONAL], oL[0]);
        ck_assert_double_eq(t[NB_CTRL_HIP_L_SAGITTAL], oL[1]);
        ck_assert_double_eq(t[NB_CTRL_KNEE_L], oL[2]);
        ck_assert_double_eq(t[NB_CTRL_SPINE_TRANSVERSE], 0.5 * (oR[3] + oL[3]));
    }
    /* the side bias matters: the two sides differ */
    ck_assert(t[NB_CTRL_HIP_R_SAGITTAL] != t[NB_CTRL_HIP_L_SAGITTAL]);
    nb_net_state_destroy(nR);
    nb_net_state_destroy(nL);
    nb_net_destroy(net);
    free(mem);
    nb_controller_destroy(c);
    nb_genome_destroy(g);
}
END_TEST

/* A controller compiled into caller memory (no heap at all) steps exactly like an allocated one. */
START_TEST(test_controller_in_caller_memory)
{
    static union { double d; unsigned char b[65536]; } cmem, smem1, smem2;
    nb_genome *g = controller_genome(13);
    nb_controller *heap = NULL, *into = NULL;
    nb_controller_state *s1 = NULL, *s2 = NULL;
    nb_controller_scales sc = {0.95, 1.45, 0.85};
    nb_biped_sensors s = some_sensors();
    double t1[NB_CTRL_COUNT], t2[NB_CTRL_COUNT];
    size_t need = 0;
    long before, after;
    nb_status rc;
    int k;
    char msg[256] = "";
    ck_assert_int_eq(nb_controller_compiled_size(g, &need, NULL, 0), NB_OK);
    ck_assert(need > 0 && need < sizeof cmem.b);
    ck_assert_int_eq(nb_controller_create_into(g, cmem.b + 3, need - 1, &into, msg, sizeof msg), NB_ERR_BUFFER);
    ck_assert_ptr_null(into);
    ck_assert_ptr_nonnull(strstr(msg, "needed"));
    before = nb_test_alloc_count();
    rc = nb_controller_create_into(g, cmem.b + 3, need, &into, msg, sizeof msg);   /* odd alignment on purpose */
    after = nb_test_alloc_count();
    ck_assert_int_eq(rc, NB_OK);
    ck_assert_int_eq(after, before);   /* no allocation */
    ck_assert_int_eq(nb_controller_create(g, &heap, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_state_init(heap, &sc, smem1.b, sizeof smem1.b, &s1, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_state_init(into, &sc, smem2.b, sizeof smem2.b, &s2, msg, sizeof msg), NB_OK);
    for (k = 0; k < 20; k++) {
        s.com_vel[0] = 0.05 * k;
        ck_assert_int_eq(nb_controller_step(s1, &s, t1, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_controller_step(s2, &s, t2, NULL, 0), NB_OK);
        ck_assert_int_eq(memcmp(t1, t2, sizeof t1), 0);
    }
    nb_controller_destroy(into);   /* a no-op: the memory is the host's */
    nb_controller_destroy(heap);
    nb_genome_destroy(g);
}
END_TEST

START_TEST(test_controller_bad_input)
{
    nb_genome *g = controller_genome(3), *wrong = NULL;
    nb_controller *c = NULL;
    nb_controller_state *st = NULL;
    nb_controller_scales sc = {0.95, 1.45, 0.85}, bad = {0.95, NAN, 0.85};
    nb_biped_sensors s = some_sensors();
    nb_neat_config cfg;
    double t[NB_CTRL_COUNT], t2[NB_CTRL_COUNT];
    char msg[256] = "", small[8];
    void *mem;
    nb_neat_config_default(&cfg);
    cfg.num_inputs = 3;
    cfg.num_outputs = 4;
    ck_assert_int_eq(nb_genome_create_minimal(&cfg, 1, &wrong, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_create(wrong, &c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(c);
    ck_assert_ptr_nonnull(strstr(msg, "11 inputs"));
    ck_assert_int_eq(nb_controller_create(g, &c, msg, sizeof msg), NB_OK);
    mem = malloc(nb_controller_state_size(c));
    ck_assert_int_eq(nb_controller_state_init(c, &sc, mem, 16, &st, msg, sizeof msg), NB_ERR_BUFFER);
    ck_assert_int_eq(nb_controller_state_init(c, &bad, mem, nb_controller_state_size(c), &st, msg, sizeof msg),
                     NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_controller_state_init(c, &sc, mem, nb_controller_state_size(c), &st, small, sizeof small), NB_OK);
    /* NaN sensors are refused and leave the state as it was */
    s.waist_height = NAN;
    ck_assert_int_eq(nb_controller_step(st, &s, t, NULL, 0), NB_ERR_INVALID_ARG);
    s = some_sensors();
    ck_assert_int_eq(nb_controller_step(st, &s, t, NULL, 0), NB_OK);
    nb_controller_state_reset(st);
    ck_assert_int_eq(nb_controller_step(st, &s, t2, NULL, 0), NB_OK);
    ck_assert_int_eq(memcmp(t, t2, sizeof t), 0);
    free(mem);
    nb_controller_destroy(c);
    nb_genome_destroy(g);
    nb_genome_destroy(wrong);
}
END_TEST

static nb_trial_config short_trial(double seconds)
{
    nb_trial_config c;
    nb_trial_config_default(&c);
    c.duration_s = seconds;
    return c;
}

START_TEST(test_trial_ends_and_is_deterministic)
{
    nb_genome *g = controller_genome(11);
    nb_morph m;
    nb_trial_config tc = short_trial(6.0);
    nb_trial_result a, b;
    char msg[256];
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_run(g, &m, &tc, 0.0, &a, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_run(g, &m, &tc, 0.0, &b, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(memcmp(&a, &b, sizeof a), 0);
    ck_assert_int_ne(a.termination, NB_TERM_RUNNING);
    ck_assert(a.fitness >= tc.k_d * tc.epsilon);
    ck_assert(a.duration_s > 0 && a.duration_s <= tc.duration_s + 1e-9);
    if (a.termination == NB_TERM_TIME) ck_assert(fabs(a.duration_s - tc.duration_s) < 0.1);
    ck_assert_int_eq(a.ticks, (int)ceil(a.duration_s / tc.control_period_s - 1e-9));
    nb_genome_destroy(g);
}
END_TEST

/* With full weight support the harness holds a passive controller up and the forward force tows it;
 * with the default partial support it cannot hang in the harness with bent knees and be towed
 * (the strategy our first runs found: 22 m in 15 s without touching the ground). */
START_TEST(test_trial_harness_supports)
{
    nb_genome *g = controller_genome(5);
    nb_morph m;
    nb_trial_config tc = short_trial(4.0);
    nb_trial_result r, partial;
    char msg[256];
    ck_assert_int_eq(nb_morph_from_name("male-p50", &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_run(g, &m, &tc, 1.0, &partial, msg, sizeof msg), NB_OK);
    tc.biped.harness_weight_support = 1.5;
    ck_assert_int_eq(nb_trial_run(g, &m, &tc, 1.0, &r, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(r.termination, NB_TERM_TIME);
    /* the forward force h_s m (v_d - v) pulls the body forward */
    ck_assert(r.distance_m > 0.5);
    ck_assert_double_eq(r.fitness, tc.k_d * r.distance_m);
    ck_assert_msg(partial.distance_m < 0.5 * r.distance_m, "partial support: %.2f m, full support: %.2f m",
                  partial.distance_m, r.distance_m);
    nb_genome_destroy(g);
}
END_TEST

/* A limp body (no joint torque) falls. The trial's result must equal an independent replay of its
 * definition through the biped and controller APIs: the fitness is k_d * max(d, eps) of the LAST
 * physics step before the waist dropped below half its start height (not of the falling step). */
/* Both measures of d, checked step by step against the poses: the default caps the hindmost
 * foot's travel by the centre of mass's (_i = 0), the paper's is the hindmost foot alone (_i = 1).
 * (This limp body never trips the cap; test_trial_feet_thrown_forward does.) */
START_TEST(test_trial_fall_keeps_previous_fitness)
{
    nb_genome *g = controller_genome(9);
    nb_morph m;
    nb_trial_config tc = short_trial(5.0);
    nb_trial_result r;
    nb_biped *b = NULL;
    nb_controller *c = NULL;
    nb_controller_state *st = NULL;
    nb_controller_scales sc;
    static union { double d; unsigned char b[65536]; } mem;
    double pos[3], q[4], fr[3], fl[3], start_x, start_com, waist0, last_fit, last_d = 0, t_fall = -1;
    int k, fell = 0;
    char msg[256];
    tc.biped.torque_scale = 0.0;
    tc.distance_of = _i == 0 ? NB_DISTANCE_FOOT_AND_COM : NB_DISTANCE_HINDMOST_FOOT;
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_run(g, &m, &tc, 0.0, &r, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(r.termination, NB_TERM_FELL);
    ck_assert(r.duration_s < 3.0);
    /* the same trial by hand */
    ck_assert_int_eq(nb_biped_create(&m, &tc.biped, &b, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_create(g, &c, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_scales_for(&m, &sc, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_state_init(c, &sc, mem.b, sizeof mem.b, &st, msg, sizeof msg), NB_OK);
    nb_biped_segment_pose(b, NB_SEG_FOOT_R, fr, q, NULL, 0);
    nb_biped_segment_pose(b, NB_SEG_FOOT_L, fl, q, NULL, 0);
    start_x = fr[0] < fl[0] ? fr[0] : fl[0];
    nb_biped_com(b, pos, NULL, NULL, 0);
    start_com = pos[0];
    nb_biped_segment_pose(b, NB_SEG_WAIST, pos, q, NULL, 0);
    waist0 = pos[2];
    last_fit = tc.k_d * tc.epsilon;
    while (!fell && nb_biped_time(b) < tc.duration_s) {
        nb_biped_sensors sen;
        double tg[NB_CTRL_COUNT];
        nb_biped_sensors_get(b, &sen, NULL, 0);
        ck_assert_int_eq(nb_controller_step(st, &sen, tg, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_biped_set_targets(b, tg, NULL, 0), NB_OK);
        for (k = 0; k < 17 && !fell; k++) {
            ck_assert_int_eq(nb_biped_step(b, NULL, 0), NB_OK);
            nb_biped_segment_pose(b, NB_SEG_WAIST, pos, q, NULL, 0);
            if (pos[2] < tc.fall_fraction * waist0) {
                fell = 1;
                t_fall = nb_biped_time(b);
                break;
            }
            nb_biped_segment_pose(b, NB_SEG_FOOT_R, fr, q, NULL, 0);
            nb_biped_segment_pose(b, NB_SEG_FOOT_L, fl, q, NULL, 0);
            last_d = (fr[0] < fl[0] ? fr[0] : fl[0]) - start_x;
            nb_biped_com(b, pos, NULL, NULL, 0);
            if (_i == 0 && pos[0] - start_com < last_d) last_d = pos[0] - start_com;
            last_fit = tc.k_d * (last_d > tc.epsilon ? last_d : tc.epsilon);
        }
    }
    ck_assert(fell);
    ck_assert_double_eq(r.fitness, last_fit);
    ck_assert_double_eq(r.distance_m, last_d);
    ck_assert_double_eq(r.duration_s, t_fall);
    nb_biped_destroy(b);
    nb_controller_destroy(c);
    nb_genome_destroy(g);
}
END_TEST

/* The exploit that the default measure closes, on the genome that showed it (evolved under the
 * paper's measure, data/runs/male-p50-s1): it throws both feet forward and falls on its back. */
START_TEST(test_trial_feet_thrown_forward)
{
    nb_genome *g = NULL;
    nb_morph m;
    nb_trial_config tc;
    nb_trial_result foot, body;
    char msg[256];
    ck_assert_msg(nb_genome_load("data/runs/male-p50-s1/champion.json", &g, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_morph_from_name("male-p50", &m, msg, sizeof msg), NB_OK);
    nb_trial_config_default(&tc);
    nb_biped_config_default_v1(&tc.biped);    /* the settings it was evolved with: physics v1, */
    tc.biped.harness_weight_support = 1.0;   /* full support */
    tc.distance_of = NB_DISTANCE_HINDMOST_FOOT;
    ck_assert_int_eq(nb_trial_run(g, &m, &tc, 0.0, &foot, msg, sizeof msg), NB_OK);
    tc.distance_of = NB_DISTANCE_FOOT_AND_COM;
    ck_assert_int_eq(nb_trial_run(g, &m, &tc, 0.0, &body, msg, sizeof msg), NB_OK);
    printf("feet thrown forward: hindmost foot %.3f m, capped by the CoM %.3f m\n", foot.distance_m, body.distance_m);
    ck_assert_int_eq(foot.termination, NB_TERM_FELL);
    ck_assert(foot.distance_m > 1.0);
    ck_assert(body.distance_m < 0.3);
    ck_assert_double_eq(foot.duration_s, body.duration_s);   /* the same motion, measured twice */
    nb_genome_destroy(g);
}
END_TEST

/* fall_on_touch: a limp body with the waist test out of the way (fall_fraction 0.01) ends when its
 * trunk hits the ground, as "touched", with the fitness of the step before; without the rule it
 * lies there until the time is up. The ground mask says which segment it was. */
START_TEST(test_trial_fall_on_touch)
{
    nb_genome *g = controller_genome(9);
    nb_morph m;
    nb_trial_config tc = short_trial(3.0);
    nb_trial_result on, off;
    nb_trial *t = NULL;
    const unsigned feet = (1u << NB_SEG_FOOT_R) | (1u << NB_SEG_FOOT_L);
    unsigned mask = 0;
    int done = 0;
    char msg[256];
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    tc.biped.torque_scale = 0.0;
    tc.fall_fraction = 0.01;
    ck_assert_int_eq(tc.fall_on_touch, 1);   /* the default */
    ck_assert_int_eq(nb_trial_run(g, &m, &tc, 0.0, &on, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(on.termination, NB_TERM_TOUCHED);
    ck_assert_str_eq(nb_termination_str(on.termination), "touched");
    ck_assert(on.duration_s > 0.3 && on.duration_s < 2.0);
    /* tick by tick: where it ended, a segment other than the feet is on the ground */
    ck_assert_int_eq(nb_trial_create(g, &m, &tc, 0.0, &t, msg, sizeof msg), NB_OK);
    while (!done) {
        ck_assert_uint_eq(nb_biped_ground_mask(nb_trial_biped(t)) & ~feet, 0);
        ck_assert_int_eq(nb_trial_tick(t, &done, NULL, 0), NB_OK);
    }
    mask = nb_biped_ground_mask(nb_trial_biped(t));
    ck_assert_uint_ne(mask & ~feet, 0);
    ck_assert_uint_ne(mask & (1u << NB_SEG_TRUNK), 0);   /* limp, it falls on its trunk */
    nb_trial_destroy(t);
    tc.fall_on_touch = 0;
    ck_assert_int_eq(nb_trial_run(g, &m, &tc, 0.0, &off, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(off.termination, NB_TERM_TIME);
    ck_assert(off.duration_s > on.duration_s);
    nb_genome_destroy(g);
}
END_TEST

/* Settings recorded by older programs lack the later fields: they ran with the paper's distance
 * and without fall_on_touch, and that is what a replay or resume must use. Any other missing field
 * is refused: recorded settings never fall back on today's defaults. */
static char *recorded_doc(const nb_trial_config *c, const char *drop1, const char *drop2)
{
    char *js = NULL, *out;
    cJSON *o, *d;
    char msg[256];
    ck_assert_int_eq(nb_trial_config_to_json(c, &js, msg, sizeof msg), NB_OK);
    o = cJSON_Parse(js);
    nb_free(js);
    if (drop1) cJSON_DeleteItemFromObjectCaseSensitive(o, drop1);
    if (drop2) cJSON_DeleteItemFromObjectCaseSensitive(o, drop2);
    d = cJSON_CreateObject();
    cJSON_AddItemToObject(d, "trial", o);
    out = cJSON_PrintUnformatted(d);
    cJSON_Delete(d);
    return out;
}

START_TEST(test_trial_config_recorded)
{
    nb_trial_config c, w;
    char msg[256], *doc;
    nb_trial_config_default(&w);
    w.duration_s = 12;
    doc = recorded_doc(&w, "distance_of", "fall_on_touch");   /* as a file of session 1 */
    memset(&c, 0xab, sizeof c);
    ck_assert_msg(nb_trial_config_from_recorded_json(doc, &c, msg, sizeof msg) == NB_OK, "%s", msg);
    free(doc);
    ck_assert_double_eq(c.duration_s, 12);
    ck_assert_double_eq(c.fall_fraction, 0.5);
    ck_assert_int_eq(c.distance_of, NB_DISTANCE_HINDMOST_FOOT);
    ck_assert_int_eq(c.fall_on_touch, 0);
    ck_assert_double_eq(c.biped.harness_weight_support, 0.5);   /* it was recorded */
    doc = recorded_doc(&w, NULL, NULL);                         /* as written today */
    ck_assert_msg(nb_trial_config_from_recorded_json(doc, &c, msg, sizeof msg) == NB_OK, "%s", msg);
    free(doc);
    ck_assert_int_eq(c.distance_of, NB_DISTANCE_FOOT_AND_COM);
    ck_assert_int_eq(c.fall_on_touch, 1);
    doc = recorded_doc(&w, "fall_fraction", NULL);              /* a field that always existed */
    ck_assert_int_eq(nb_trial_config_from_recorded_json(doc, &c, msg, sizeof msg), NB_ERR_SCHEMA);
    free(doc);
    ck_assert_ptr_nonnull(strstr(msg, "fall_fraction"));
    ck_assert_int_eq(c.fall_on_touch, 1);   /* unchanged by the failure */
    ck_assert_int_eq(nb_trial_config_from_recorded_json("{\"trial\":{\"duration_s\":12}}", &c, msg, sizeof msg),
                     NB_ERR_SCHEMA);
    ck_assert_int_eq(nb_trial_config_from_recorded_json("{\"other\":1}", &c, msg, sizeof msg), NB_ERR_SCHEMA);
    /* a champion of session 1, before harness_weight_support existed: uncapped vertical support */
    ck_assert_msg(nb_file_read("data/runs/male-p50-s1/champion.json", &doc, NULL, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_msg(nb_trial_config_from_recorded_json(doc, &c, msg, sizeof msg) == NB_OK, "%s", msg);
    nb_free(doc);
    ck_assert_double_eq(c.biped.harness_weight_support, 10.0);
    ck_assert_int_eq(c.distance_of, NB_DISTANCE_HINDMOST_FOOT);
    ck_assert_int_eq(c.fall_on_touch, 0);
    ck_assert_int_eq(nb_trial_config_from_recorded_json("{\"trial\":", &c, msg, sizeof msg), NB_ERR_PARSE);
}
END_TEST

typedef struct { const nb_genome *g; nb_morph m; nb_trial_config tc; nb_trial_result r; } job;
static void *run_job(void *p)
{
    job *j = (job *)p;
    nb_trial_run(j->g, &j->m, &j->tc, 0.5, &j->r, NULL, 0);
    return NULL;
}

START_TEST(test_trial_threads_identical)
{
    nb_genome *g = controller_genome(21);
    job j[2];
    pthread_t th[2];
    nb_trial_result serial;
    char msg[256];
    int i;
    for (i = 0; i < 2; i++) {
        ck_assert_int_eq(nb_morph_from_name("female-p50", &j[i].m, msg, sizeof msg), NB_OK);
        j[i].g = g;
        j[i].tc = short_trial(3.0);
    }
    ck_assert_int_eq(nb_trial_run(g, &j[0].m, &j[0].tc, 0.5, &serial, msg, sizeof msg), NB_OK);
    for (i = 0; i < 2; i++) pthread_create(&th[i], NULL, run_job, &j[i]);
    for (i = 0; i < 2; i++) pthread_join(th[i], NULL);
    for (i = 0; i < 2; i++) ck_assert_int_eq(memcmp(&j[i].r, &serial, sizeof serial), 0);
    nb_genome_destroy(g);
}
END_TEST

/* The one table of trial and physics fields (lib/trial/trial.c, lib/biped/biped_config.c) drives the
 * writer, the reader and the checks: every numeric member the writer emits is read back to the same
 * bits, and -1 (below every field's range) is refused in a document and by the validator, naming
 * the field and the value. */
START_TEST(test_trial_config_table)
{
    nb_trial_config c, back;
    char msg[512], *js = NULL, doc[2048];
    cJSON *o, *b, *it;
    int numeric = 0, pass;
    nb_trial_config_default(&c);
    c.duration_s = 12.345678901234567;
    c.biped.friction = 0.1 + 0.2;   /* 0.30000000000000004: needs 17 digits */
    ck_assert_int_eq(nb_trial_config_to_json(&c, &js, msg, sizeof msg), NB_OK);
    snprintf(doc, sizeof doc, "{\"trial\":%s}", js);
    nb_trial_config_default(&back);
    ck_assert_msg(nb_trial_config_from_json(doc, &back, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(memcmp(&c, &back, sizeof c), 0);
    ck_assert_msg(nb_trial_config_from_recorded_json(doc, &back, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(memcmp(&c, &back, sizeof c), 0);
    o = cJSON_Parse(js);
    nb_free(js);
    b = cJSON_GetObjectItemCaseSensitive(o, "biped");
    ck_assert_ptr_nonnull(b);
    for (pass = 0; pass < 2; pass++)
        cJSON_ArrayForEach(it, (pass ? b : o)) {
            char one[256];
            nb_trial_config v = c;
            if (!cJSON_IsNumber(it)) continue;
            numeric++;
            snprintf(one, sizeof one, pass ? "{\"trial\":{\"biped\":{\"%s\":-1}}}" : "{\"trial\":{\"%s\":-1}}", it->string);
            ck_assert_int_eq(nb_trial_config_from_json(one, &v, msg, sizeof msg), NB_ERR_SCHEMA);
            ck_assert_msg(strstr(msg, it->string) && strstr(msg, "-1"), "%s: %s", one, msg);
            ck_assert_int_eq(memcmp(&v, &c, sizeof c), 0);
        }
    ck_assert_int_eq(numeric, 32 + 29);   /* every numeric field of nb_trial_config and nb_biped_config */
    cJSON_Delete(o);
    /* the validator's messages: the field (biped ones by their path) and the value */
    c.biped.pd_gain = -1;
    ck_assert_int_eq(nb_trial_config_validate(&c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "biped.pd_gain") && strstr(msg, "-1"), "%s", msg);
    ck_assert_int_eq(nb_biped_config_validate(&c.biped, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "pd_gain = -1 out of range (0, 1000]"), "%s", msg);
    c.biped.pd_gain = 20;
    c.epsilon = 1;   /* an open end */
    ck_assert_int_eq(nb_trial_config_validate(&c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "epsilon = 1 out of range (0, 1)"), "%s", msg);
}
END_TEST

/* r1's champion (session 7, falls at 6.7 s) walked n times under its own trial settings, the k-th with
 * the fitness fields upright_weight w[k], speed_cap_mps v[k] and upright_bonus_mps b[k] (NULL: as recorded);
 * *tc gets the last trial's settings. */
static void r1_under(int n, const double *w, const double *v, const double *b, nb_trial_result *r, nb_trial_config *tc)
{
    nb_champion *c = NULL;
    nb_morph m;
    char msg[256];
    int k;
    ck_assert_msg(nb_champion_load("data/runs/r1-female-p50-s1/champion.json", &c, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    for (k = 0; k < n; k++) {
        *tc = *nb_champion_trial(c);
        if (w) tc->upright_weight = w[k];
        if (v) tc->speed_cap_mps = v[k];
        if (b) tc->upright_bonus_mps = b[k];
        ck_assert_msg(nb_trial_run(nb_champion_genome(c), &m, tc, 0.0, &r[k], msg, sizeof msg) == NB_OK, "%s", msg);
    }
    nb_champion_destroy(c);
}

/* trial.upright_weight w: the fitness is the distance times (t / T)^w, t the time the trial ran. r1's
 * champion (session 7) falls at 6.7 s: in a 40 s trial w = 1 scales its fitness by t / 40 (t the fall
 * step's time, the fitness the step's before: within one physics step), w = 2 by its square; a trial
 * that runs to its end keeps its fitness exactly; a weight outside [0, 4] is refused, naming it. */
START_TEST(test_trial_upright_weight)
{
    nb_champion *c = NULL;
    nb_trial_config tc;
    nb_morph m;
    nb_trial_result r[3];
    const double w[3] = {0, 1, 2};
    char msg[256];
    r1_under(3, w, NULL, NULL, r, &tc);
    ck_assert_msg(nb_champion_load("data/runs/r1-female-p50-s1/champion.json", &c, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    printf("upright weight: %.3f m in %.2f s of %g: fitness %.4f (w 0), %.4f (w 1), %.4f (w 2)\n", r[0].distance_m,
           r[0].duration_s, tc.unassisted_duration_s, r[0].fitness, r[1].fitness, r[2].fitness);
    ck_assert_int_eq(r[0].termination, NB_TERM_FELL);
    ck_assert(r[0].duration_s < 10);
    ck_assert_double_eq(r[1].distance_m, r[0].distance_m);
    ck_assert_double_eq_tol(r[1].fitness, r[0].fitness * r[0].duration_s / 40.0, 1e-3 * r[0].fitness);
    ck_assert_double_eq_tol(r[2].fitness, r[0].fitness * pow(r[0].duration_s / 40.0, 2), 1e-3 * r[0].fitness);
    tc = *nb_champion_trial(c);
    tc.unassisted_duration_s = 3.0;   /* ends on time, upright */
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &tc, 0.0, &r[0], msg, sizeof msg), NB_OK);
    tc.upright_weight = 1;
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &tc, 0.0, &r[1], msg, sizeof msg), NB_OK);
    ck_assert_int_eq(r[1].termination, NB_TERM_TIME);
    ck_assert_double_eq(r[1].fitness, r[0].fitness);
    tc.upright_weight = 4.5;
    nb_test_trial_config_refused(&tc, "upright_weight", "4.5");
    nb_champion_destroy(c);
}
END_TEST

/* trial.speed_cap_mps v: the fitness's distance is at most v t, t the time the trial ran; trial.upright_bonus_mps
 * b adds b t. r1's champion (session 7) lunges ~2.8 m and falls at 6.7 s: with v = 0.1 m/s its fitness is v
 * times the time of the last step before the fall (the fall's step is one physics step later), with v = 10 m/s
 * (no body walks that fast) the distance exactly, with b = 0.05 m/s the distance plus b times that time; the
 * distance walked is reported unchanged; a cap outside [0, 10] or a bonus outside [0, 1] is refused, naming it. */
START_TEST(test_trial_speed_cap)
{
    nb_trial_config tc;
    nb_trial_result r[4];
    const double v[4] = {0, 0.1, 10, 0}, b[4] = {0, 0, 0, 0.05};
    r1_under(4, NULL, v, b, r, &tc);
    printf("speed cap: %.3f m in %.2f s: fitness %.4f (no cap), %.4f (0.1 m/s), %.4f (10 m/s), %.4f (bonus 0.05 m/s)\n",
           r[0].distance_m, r[0].duration_s, r[0].fitness, r[1].fitness, r[2].fitness, r[3].fitness);
    ck_assert_int_eq(r[0].termination, NB_TERM_FELL);
    ck_assert(r[0].distance_m > 1.0 && r[0].distance_m > 0.1 * r[0].duration_s);
    ck_assert_double_eq(r[1].distance_m, r[0].distance_m);
    ck_assert_double_eq(r[1].duration_s, r[0].duration_s);
    ck_assert_double_eq_tol(r[1].fitness, 0.1 * (r[0].duration_s - tc.biped.dt), 1e-9);
    ck_assert_double_eq(r[2].fitness, r[0].fitness);
    ck_assert_double_eq(r[3].distance_m, r[0].distance_m);
    ck_assert_double_eq_tol(r[3].fitness, r[0].fitness + 0.05 * (r[0].duration_s - tc.biped.dt), 1e-9);
    tc.upright_bonus_mps = 1.5;
    nb_test_trial_config_refused(&tc, "upright_bonus_mps", "1.5");
    tc.upright_bonus_mps = 0;
    tc.speed_cap_mps = 10.5;
    nb_test_trial_config_refused(&tc, "speed_cap_mps", "10.5");
    tc.speed_cap_mps = -0.1;
    nb_test_trial_config_refused(&tc, "speed_cap_mps", "-0.1");
}
END_TEST

/* The soles' torsional friction (biped.foot_spinning_friction): a stance foot pivots less about the
 * ground's normal. On physics without it the session-7/8 champions' stance feet turn 0.04-0.09 rad
 * per control tick while on the ground (a rigid box on one corner has no torsional friction); r1's
 * champion replayed with it pivots less than half as much per stance tick. 0 is the default, and
 * out of range is refused naming the field. */
static double stance_pivot(const nb_champion *c, const nb_morph *m, double spin, int *ticks)
{
    nb_trial_config tc = *nb_champion_trial(c);
    nb_trial *t = NULL;
    double prev[2] = {0, 0}, sum = 0;
    int had[2] = {0, 0}, done = 0, n = 0, side;
    char msg[256];
    tc.biped.foot_spinning_friction = spin;
    ck_assert_msg(nb_trial_create(nb_champion_genome(c), m, &tc, 0.0, &t, msg, sizeof msg) == NB_OK, "%s", msg);
    while (!done) {
        int con[2];
        ck_assert_int_eq(nb_trial_tick(t, &done, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_biped_contacts(nb_trial_biped(t), con, msg, sizeof msg), NB_OK);
        for (side = 0; side < 2; side++) {
            double pos[3], q[4], yaw;
            nb_biped_segment_pose(nb_trial_biped(t), side ? NB_SEG_FOOT_L : NB_SEG_FOOT_R, pos, q, NULL, 0);
            yaw = atan2(2 * (q[3] * q[2] + q[0] * q[1]), 1 - 2 * (q[1] * q[1] + q[2] * q[2]));
            if (con[side] && had[side]) {
                double d = fmod(yaw - prev[side] + 3 * M_PI, 2 * M_PI) - M_PI;
                sum += fabs(d);
                n++;
            }
            had[side] = con[side];
            prev[side] = yaw;
        }
    }
    nb_trial_destroy(t);
    *ticks = n;
    return n > 0 ? sum / n : 0;
}

START_TEST(test_foot_spinning_friction)
{
    nb_champion *c = NULL;
    nb_morph m;
    nb_trial_config tc;
    double p0, p1;
    int n0, n1;
    char msg[256];
    ck_assert_msg(nb_champion_load("data/runs/r1-female-p50-s1/champion.json", &c, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    ck_assert_double_eq(nb_champion_trial(c)->biped.foot_spinning_friction, 0.0);   /* a file without the field */
    p0 = stance_pivot(c, &m, 0.0, &n0);
    p1 = stance_pivot(c, &m, 0.1, &n1);
    printf("stance-foot pivot: %.4f rad per stance tick (%d) without torsional friction, %.4f (%d) with 0.1 m\n", p0, n0, p1, n1);
    ck_assert(n0 > 40 && n1 > 10);
    ck_assert(p0 > 0.05);
    ck_assert_msg(p1 < 0.5 * p0, "%.4f vs %.4f", p1, p0);
    nb_trial_config_default(&tc);
    ck_assert_double_eq(tc.biped.foot_spinning_friction, 0.0);
    tc.biped.foot_spinning_friction = 0.25;
    nb_test_trial_config_refused(&tc, "biped.foot_spinning_friction", "0.25");
    nb_champion_destroy(c);
}
END_TEST

/* Seeded pushes: nb_biped_push changes the whole body's CoM velocity by impulse / mass at once (bad
 * pushes refused, the body untouched); in a trial the k-th push comes at k periods +- a quarter, from
 * push_seed alone, so a rerun gives the same bits and another seed other pushes; a file without the
 * fields (r1's champion) has none; out-of-range values refused by name and value. */
START_TEST(test_trial_pushes)
{
    nb_champion *c = NULL;
    nb_morph m;
    nb_biped *b = NULL;
    nb_body_spec sp;
    nb_trial_config tc;
    nb_trial_result r0, r1, r1b, r2;
    nb_trial *t = NULL;
    double v0[3], v1[3], pos[3], j[3] = {30.0, -12.0, 0.0}, bad[3] = {0, NAN, 0}, big[3] = {1001, 0, 0};
    double prev_v[3] = {0, 0, 0}, best = 0, best_t = -1;
    uint64_t h;
    int done = 0, first = 1;
    char msg[256];
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_biped_create(&m, NULL, &b, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_biped_spec(b, &sp, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_biped_com(b, pos, v0, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_biped_push(b, NB_SEG_TRUNK, j, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_biped_com(b, pos, v1, msg, sizeof msg), NB_OK);
    ck_assert_double_eq_tol(v1[0] - v0[0], j[0] / sp.total_mass, 1e-12);
    ck_assert_double_eq_tol(v1[1] - v0[1], j[1] / sp.total_mass, 1e-12);
    ck_assert_double_eq_tol(v1[2] - v0[2], 0.0, 1e-12);
    h = nb_biped_state_hash(b);
    ck_assert_int_eq(nb_biped_push(b, NB_SEG_TRUNK, bad, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "component 1 is not finite"), "%s", msg);
    ck_assert_int_eq(nb_biped_push(b, NB_SEG_TRUNK, big, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "1001"), "%s", msg);
    ck_assert_int_eq(nb_biped_push(b, (nb_segment)NB_SEG_COUNT, j, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_biped_push(NULL, NB_SEG_TRUNK, j, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert(nb_biped_state_hash(b) == h);
    nb_biped_destroy(b);

    ck_assert_msg(nb_champion_load("data/runs/r1-female-p50-s1/champion.json", &c, msg, sizeof msg) == NB_OK, "%s", msg);
    tc = *nb_champion_trial(c);
    ck_assert_double_eq(tc.push_dv_mps, 0.0);   /* a file without the field: no pushes */
    ck_assert_double_eq(tc.push_period_s, 3.0);
    ck_assert_int_eq(tc.push_seed, 1);
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &tc, 0.0, &r0, msg, sizeof msg), NB_OK);
    ck_assert_double_eq(r0.distance_m, nb_champion_result_get(c)->distance_m);   /* as recorded: pushes off changes nothing */
    tc.push_dv_mps = 1.0;   /* a hard shove, to find it in the trace */
    ck_assert_int_eq(nb_trial_create(nb_champion_genome(c), &m, &tc, 0.0, &t, msg, sizeof msg), NB_OK);
    while (!done && nb_biped_time(nb_trial_biped(t)) < 4.0) {
        double v[3], dv;
        ck_assert_int_eq(nb_trial_tick(t, &done, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_biped_com(nb_trial_biped(t), pos, v, msg, sizeof msg), NB_OK);
        dv = hypot(v[0] - prev_v[0], v[1] - prev_v[1]);
        if (!first && dv > best) { best = dv; best_t = nb_biped_time(nb_trial_biped(t)); }
        memcpy(prev_v, v, sizeof v);
        first = 0;
    }
    nb_trial_destroy(t);
    printf("pushes: the largest CoM velocity change in a tick of the first 4 s: %.3f m/s at %.3f s (push 1 of 1 m/s "
           "due in [2.25, 3.75] s)\n", best, best_t);
    ck_assert_msg(best > 0.6 && best_t > 2.25 && best_t < 3.75 + 0.071, "%.3f m/s at %.3f s", best, best_t);
    tc.push_dv_mps = 0.3;
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &tc, 0.0, &r1, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &tc, 0.0, &r1b, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(memcmp(&r1, &r1b, sizeof r1), 0);
    tc.push_seed = 2;
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &tc, 0.0, &r2, msg, sizeof msg), NB_OK);
    printf("pushes of 0.3 m/s every ~3 s: %.3f m in %.2f s (seed 1), %.3f m in %.2f s (seed 2); none: %.3f m in %.2f s\n",
           r1.distance_m, r1.duration_s, r2.distance_m, r2.duration_s, r0.distance_m, r0.duration_s);
    ck_assert(r1.distance_m != r0.distance_m);
    ck_assert(r1.distance_m != r2.distance_m);
    {   /* push_trials 3: seeds 1, 2, 3, the result seed 1's with the fitness their mean (bodies_min: the lowest) */
        nb_trial_result one[3], all, low;
        double sum = 0, worst = 1e9;
        int p;
        for (p = 0; p < 3; p++) {
            tc.push_seed = 1 + p;
            ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &tc, 0.0, &one[p], msg, sizeof msg), NB_OK);
            sum += one[p].fitness;
            if (one[p].fitness < worst) worst = one[p].fitness;
        }
        tc.push_seed = 1;
        tc.push_trials = 3;
        ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &tc, 0.0, &all, msg, sizeof msg), NB_OK);
        ck_assert_double_eq(all.distance_m, one[0].distance_m);
        ck_assert_double_eq(all.duration_s, one[0].duration_s);
        ck_assert_double_eq(all.fitness, sum / 3);
        tc.bodies_min = 1;
        ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &tc, 0.0, &low, msg, sizeof msg), NB_OK);
        ck_assert_double_eq(low.fitness, worst);
        tc.bodies_min = 0;
        tc.push_dv_mps = 0;   /* without pushes the count is moot: one trial */
        ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &tc, 0.0, &all, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(memcmp(&all, &r0, sizeof r0), 0);
        printf("push_trials 3: fitness %.4f (the mean of %.4f, %.4f, %.4f)\n", sum / 3, one[0].fitness, one[1].fitness,
               one[2].fitness);
    }
    nb_trial_config_default(&tc);
    tc.push_dv_mps = 2.5;
    nb_test_trial_config_refused(&tc, "push_dv_mps", "2.5");
    nb_trial_config_default(&tc);
    tc.push_period_s = 0.25;
    nb_test_trial_config_refused(&tc, "push_period_s", "0.25");
    nb_trial_config_default(&tc);
    tc.push_trials = 65;
    nb_test_trial_config_refused(&tc, "push_trials", "65");
    nb_champion_destroy(c);
}
END_TEST

/* trial.push_reseed: generation g's trials take push_seed + g * push_trials (mod 2^31), so every generation
 * meets pushes no other generation met; without it (and in files without the field) nothing changes; it
 * needs pushes; the copy can be made in place; the seeds differ, so do the trials. */
START_TEST(test_push_reseed)
{
    nb_trial_config tc, g0, g5, same;
    nb_champion *c = NULL;
    nb_morph m;
    nb_trial_result r0, r5, r5b;
    char msg[256], *json = NULL;
    nb_trial_config_default(&tc);
    ck_assert_int_eq(tc.push_reseed, 0);
    tc.push_reseed = 1;
    nb_test_trial_config_refused(&tc, "push_reseed", "push_dv_mps = 0");
    ck_assert_int_eq(nb_trial_config_for_generation(&tc, 3, &g0, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "push_reseed"), "%s", msg);
    tc.push_reseed = 2;
    nb_test_trial_config_refused(&tc, "push_reseed", "2");
    tc.push_reseed = 0;
    tc.push_dv_mps = 0.01;
    tc.push_seed = 7;
    tc.push_trials = 3;
    ck_assert_int_eq(nb_trial_config_for_generation(&tc, 5, &same, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(same.push_seed, 7);   /* no reseeding: the run's own pushes */
    ck_assert_int_eq(memcmp(&same, &tc, sizeof tc), 0);
    tc.push_reseed = 1;
    ck_assert_int_eq(nb_trial_config_for_generation(&tc, 0, &g0, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_config_for_generation(&tc, 5, &g5, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(g0.push_seed, 7);
    ck_assert_int_eq(g5.push_seed, 7 + 5 * 3);   /* seeds 22, 23, 24: none of generation 4's 19, 20, 21 */
    ck_assert_int_eq(g5.push_reseed, 1);
    g5.push_seed = 7;
    ck_assert_int_eq(memcmp(&g5, &tc, sizeof tc), 0);   /* nothing else changes */
    tc.push_seed = 2147483646;
    ck_assert_int_eq(nb_trial_config_for_generation(&tc, 1, &g5, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(g5.push_seed, 1);   /* (2147483646 + 3) mod 2^31 */
    g5 = tc;
    ck_assert_int_eq(nb_trial_config_for_generation(&g5, 2, &g5, msg, sizeof msg), NB_OK);   /* in place */
    ck_assert_int_eq(g5.push_seed, 4);
    ck_assert_int_eq(nb_trial_config_for_generation(&tc, -1, &g5, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "generation -1"), "%s", msg);
    ck_assert_int_eq(nb_trial_config_for_generation(NULL, 0, &g5, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_trial_config_for_generation(&tc, 0, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    /* JSON: written, read back; a recorded file from before the field reads 0 */
    ck_assert_int_eq(nb_trial_config_to_json(&tc, &json, msg, sizeof msg), NB_OK);
    ck_assert_ptr_nonnull(strstr(json, "\"push_reseed\":1"));
    nb_free(json);
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"push_reseed\":true}}", &same, msg, sizeof msg) != NB_OK, 1);
    ck_assert_msg(nb_champion_load("data/runs/r1-female-p50-s1/champion.json", &c, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_champion_trial(c)->push_reseed, 0);
    /* two generations' trials of one genome differ, and each repeats to the bit */
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    tc = *nb_champion_trial(c);
    tc.push_dv_mps = 0.3;
    tc.push_reseed = 1;
    ck_assert_int_eq(nb_trial_config_for_generation(&tc, 0, &g0, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_config_for_generation(&tc, 5, &g5, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &g0, 0.0, &r0, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &g5, 0.0, &r5, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &g5, 0.0, &r5b, msg, sizeof msg), NB_OK);
    printf("push_reseed: generation 0's pushes %.3f m, generation 5's %.3f m\n", r0.distance_m, r5.distance_m);
    ck_assert(r0.distance_m != r5.distance_m);
    ck_assert_int_eq(memcmp(&r5, &r5b, sizeof r5), 0);
    nb_champion_destroy(c);
}
END_TEST

/* trial.judge_trials and judge_candidates (session 17): nb_trial_config_for_judge gives push_trials judge_trials
 * (0: as it is) and nothing else; judge_trials needs pushes or noise; out-of-range values are refused naming the
 * field; push_trials may now be up to 64; recorded files from before the fields read 0 and 1; a run with the
 * judge's settings is the mean of that many trials. */
START_TEST(test_judge_settings)
{
    nb_trial_config tc, j;
    nb_champion *c = NULL;
    nb_morph m;
    nb_trial_result rj, r1;
    double sum = 0;
    char msg[256], *json = NULL;
    int i;
    nb_trial_config_default(&tc);
    ck_assert_int_eq(tc.judge_trials, 0);
    ck_assert_int_eq(tc.judge_candidates, 1);
    ck_assert_int_eq(nb_trial_config_for_judge(&tc, &j, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(memcmp(&j, &tc, sizeof tc), 0);
    tc.judge_trials = 20;
    nb_test_trial_config_refused(&tc, "judge_trials", "push_dv_mps = 0");
    tc.output_noise = 0.01;
    tc.push_trials = 3;
    ck_assert_int_eq(nb_trial_config_for_judge(&tc, &j, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(j.push_trials, 20);
    j.push_trials = 3;
    ck_assert_int_eq(memcmp(&j, &tc, sizeof tc), 0);   /* nothing else changes */
    j = tc;
    ck_assert_int_eq(nb_trial_config_for_judge(&j, &j, msg, sizeof msg), NB_OK);   /* in place */
    ck_assert_int_eq(j.push_trials, 20);
    tc.judge_trials = 65;
    nb_test_trial_config_refused(&tc, "judge_trials", "65");
    tc.judge_trials = -1;
    nb_test_trial_config_refused(&tc, "judge_trials", "-1");
    tc.judge_trials = 20;
    tc.judge_candidates = 0;
    nb_test_trial_config_refused(&tc, "judge_candidates", "0");
    tc.judge_candidates = 65;
    nb_test_trial_config_refused(&tc, "judge_candidates", "65");
    tc.judge_candidates = 4;
    tc.push_trials = 64;
    ck_assert_int_eq(nb_trial_config_validate(&tc, msg, sizeof msg), NB_OK);
    tc.push_trials = 65;
    nb_test_trial_config_refused(&tc, "push_trials", "65");
    tc.push_trials = 3;
    ck_assert_int_eq(nb_trial_config_for_judge(NULL, &j, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_trial_config_for_judge(&tc, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    /* JSON both ways; a file from before the fields */
    ck_assert_int_eq(nb_trial_config_to_json(&tc, &json, msg, sizeof msg), NB_OK);
    ck_assert_ptr_nonnull(strstr(json, "\"judge_trials\":20"));
    ck_assert_ptr_nonnull(strstr(json, "\"judge_candidates\":4"));
    nb_free(json);
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"judge_candidates\":2.5}}", &j, msg, sizeof msg) != NB_OK, 1);
    ck_assert_msg(strstr(msg, "judge_candidates"), "%s", msg);
    ck_assert_msg(nb_champion_load("data/runs/nz-male-p50-s1/champion.json", &c, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_champion_trial(c)->judge_trials, 0);
    ck_assert_int_eq(nb_champion_trial(c)->judge_candidates, 1);
    /* the judge's run: the mean of judge_trials trials, the first push_seed's */
    ck_assert_int_eq(nb_morph_from_name(nb_champion_morph(c), &m, msg, sizeof msg), NB_OK);
    tc = *nb_champion_trial(c);
    tc.duration_s = tc.unassisted_duration_s = 3;
    tc.judge_trials = 5;
    ck_assert_int_eq(nb_trial_config_for_judge(&tc, &j, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &j, 0.0, &rj, msg, sizeof msg), NB_OK);
    for (i = 0; i < 5; i++) {
        nb_trial_config one = tc;
        one.push_trials = 1;
        one.push_seed = tc.push_seed + i;
        ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &one, 0.0, &r1, msg, sizeof msg), NB_OK);
        if (i == 0) ck_assert(r1.distance_m == rj.distance_m);
        sum += r1.fitness;
    }
    printf("judge: 5 trials' mean fitness %.6f, the judge's %.6f\n", sum / 5, rj.fitness);
    ck_assert_msg(fabs(rj.fitness - sum / 5) < 1e-12, "judge %.17g, mean %.17g", rj.fitness, sum / 5);
    nb_champion_destroy(c);
}
END_TEST

/* trial.output_noise (issue 13, session 16): every target sent gets N(0, sd^2) from push_seed's noise
 * stream, clipped to [0, 1]; the same bits every time, other bits for another seed or none; the first
 * tick's draws have the documented spread; with push_trials the i-th trial has push_seed + i's noise
 * (with no pushes) and the fitness is their mean; push_reseed may reseed the noise alone; files
 * without the field read 0; out-of-range values are refused naming the field. */
START_TEST(test_output_noise)
{
    nb_champion *c = NULL;
    nb_morph m;
    nb_trial_config tc, base, one, gen5;
    nb_trial_result r0, rn, rn2, rs2, r3, ri;
    nb_trial *t = NULL, *t0 = NULL;
    double a[NB_CTRL_COUNT], b[NB_CTRL_COUNT], aa[NB_BIPED_ANKLE_TARGETS], ab[NB_BIPED_ANKLE_TARGETS];
    double sum = 0, sq = 0, mean3;
    char msg[256], *json = NULL;
    int seed, i, n = 0, done = 0;
    nb_trial_config_default(&tc);
    ck_assert(tc.output_noise == 0.0);
    tc.output_noise = -0.01;
    nb_test_trial_config_refused(&tc, "output_noise", "-0.01");
    tc.output_noise = 0.21;
    nb_test_trial_config_refused(&tc, "output_noise", "0.2099");
    tc.output_noise = NAN;
    nb_test_trial_config_refused(&tc, "output_noise", "nan");
    tc.output_noise = 0.02;
    ck_assert_int_eq(nb_trial_config_to_json(&tc, &json, msg, sizeof msg), NB_OK);
    ck_assert_msg(strstr(json, "\"output_noise\":0.02"), "%s", json);
    {
        char doc[4096];
        ck_assert_int_lt(snprintf(doc, sizeof doc, "{\"trial\":%s}", json), (int)sizeof doc);
        ck_assert_msg(nb_trial_config_from_json(doc, &one, msg, sizeof msg) == NB_OK, "%s", msg);
    }
    ck_assert(one.output_noise == 0.02);
    nb_free(json);
    ck_assert_msg(nb_champion_load("data/runs/r1-female-p50-s1/champion.json", &c, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert(nb_champion_trial(c)->output_noise == 0.0);   /* recorded before the field: no noise */
    nb_champion_destroy(c);
    /* push_reseed reseeds the noise alone */
    tc.push_reseed = 1;
    ck_assert_msg(nb_trial_config_validate(&tc, msg, sizeof msg) == NB_OK, "%s", msg);
    tc.push_trials = 2;
    ck_assert_int_eq(nb_trial_config_for_generation(&tc, 5, &gen5, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(gen5.push_seed, 1 + 5 * 2);
    /* an evolved gait with the ankles (all 11 targets) */
    ck_assert_msg(nb_champion_load("data/runs/rs-male-p50-s1/champion.json", &c, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_morph_from_name("male-p50", &m, msg, sizeof msg), NB_OK);
    base = *nb_champion_trial(c);
    ck_assert_int_eq(base.ankle_outputs, 1);
    base.push_dv_mps = 0;
    base.push_trials = 1;
    base.push_reseed = 0;
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &base, 0.0, &r0, msg, sizeof msg), NB_OK);
    one = base;
    one.output_noise = 0.02;
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &one, 0.0, &rn, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &one, 0.0, &rn2, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(memcmp(&rn, &rn2, sizeof rn), 0);
    ck_assert(rn.distance_m != r0.distance_m);
    one.push_seed = 2;
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &one, 0.0, &rs2, msg, sizeof msg), NB_OK);
    ck_assert(rs2.distance_m != rn.distance_m);
    printf("output_noise: no noise %.3f m in %.2f s; 0.02 (seed 1) %.3f m in %.2f s, (seed 2) %.3f m in %.2f s\n",
           r0.distance_m, r0.duration_s, rn.distance_m, rn.duration_s, rs2.distance_m, rs2.duration_s);
    /* three trials without pushes: seeds 1, 2, 3's noise, the fitness their mean */
    one.push_seed = 1;
    one.push_trials = 3;
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &one, 0.0, &r3, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(r3.ticks, rn.ticks);   /* the result is the first trial's */
    ck_assert(r3.distance_m == rn.distance_m);
    mean3 = rn.fitness;
    for (seed = 2; seed <= 3; seed++) {
        nb_trial_config k = one;
        k.push_trials = 1;
        k.push_seed = seed;
        ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &k, 0.0, &ri, msg, sizeof msg), NB_OK);
        mean3 += ri.fitness;
    }
    ck_assert(r3.fitness == mean3 / 3);
    /* the first tick: the same controller outputs, so the difference is the draw; its spread is the sd */
    ck_assert_int_eq(nb_trial_create(nb_champion_genome(c), &m, &base, 0.0, &t0, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_tick(t0, &done, msg, sizeof msg), NB_OK);
    nb_trial_targets(t0, a);
    nb_trial_ankle_targets(t0, aa);
    one.push_trials = 1;
    one.output_noise = 0.05;
    for (seed = 1; seed <= 100; seed++) {
        one.push_seed = seed;
        ck_assert_int_eq(nb_trial_create(nb_champion_genome(c), &m, &one, 0.0, &t, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_trial_tick(t, &done, msg, sizeof msg), NB_OK);
        nb_trial_targets(t, b);
        nb_trial_ankle_targets(t, ab);
        for (i = 0; i < NB_CTRL_COUNT; i++) {
            ck_assert(b[i] > 0 && b[i] < 1);
            sum += b[i] - a[i]; sq += (b[i] - a[i]) * (b[i] - a[i]); n++;
        }
        for (i = 0; i < NB_BIPED_ANKLE_TARGETS; i++) {
            ck_assert(ab[i] > 0 && ab[i] < 1);
            sum += ab[i] - aa[i]; sq += (ab[i] - aa[i]) * (ab[i] - aa[i]); n++;
        }
        nb_trial_destroy(t);
        t = NULL;
    }
    printf("output_noise 0.05: first-tick draws mean %.4f, sd %.4f (%d)\n", sum / n, sqrt(sq / n - (sum / n) * (sum / n)), n);
    ck_assert_double_le(fabs(sum / n), 3 * 0.05 / sqrt((double)n));
    ck_assert_double_le(fabs(sqrt(sq / n - (sum / n) * (sum / n)) - 0.05), 0.005);
    nb_trial_destroy(t0);
    nb_champion_destroy(c);
}
END_TEST

/* trial.sensor_noise (issue 13, session 16): every sensor but the contacts gets N(0, (sd s)^2), s its network
 * input's scale, from push_seed's sensor stream. A genome whose outputs each read one input through a small
 * weight, with the output filter off, shows the first tick's inputs exactly (logit(target) / w): their draws
 * have the documented spread in input units for the waist's height, the CoM's forward speed and the own
 * foot's forward offset; the same bits every time, others for another seed or none; refused out of range. */
START_TEST(test_sensor_noise)
{
    static const char *genome =
        "{\"schema\":\"neatbiped.genome\",\"version\":1,\"num_inputs\":11,\"num_outputs\":4,\"nodes\":["
        "{\"marker\":0,\"kind\":\"bias\",\"born\":0},{\"marker\":1,\"kind\":\"bias\",\"born\":0},"
        "{\"marker\":2,\"kind\":\"input\",\"born\":0},{\"marker\":3,\"kind\":\"input\",\"born\":0},"
        "{\"marker\":4,\"kind\":\"input\",\"born\":0},{\"marker\":5,\"kind\":\"input\",\"born\":0},"
        "{\"marker\":6,\"kind\":\"input\",\"born\":0},{\"marker\":7,\"kind\":\"input\",\"born\":0},"
        "{\"marker\":8,\"kind\":\"input\",\"born\":0},{\"marker\":9,\"kind\":\"input\",\"born\":0},"
        "{\"marker\":10,\"kind\":\"input\",\"born\":0},{\"marker\":11,\"kind\":\"input\",\"born\":0},"
        "{\"marker\":12,\"kind\":\"input\",\"born\":0},{\"marker\":13,\"kind\":\"output\",\"born\":0},"
        "{\"marker\":14,\"kind\":\"output\",\"born\":0},{\"marker\":15,\"kind\":\"output\",\"born\":0},"
        "{\"marker\":16,\"kind\":\"output\",\"born\":0}],\"conns\":["
        "{\"marker\":0,\"from\":3,\"to\":13,\"weight\":0.5,\"born\":0},"    /* input 1: waist height / standing */
        "{\"marker\":1,\"from\":4,\"to\":14,\"weight\":0.5,\"born\":0},"    /* input 2: CoM forward speed / v_d */
        "{\"marker\":2,\"from\":9,\"to\":15,\"weight\":0.5,\"born\":0}]}";  /* input 7: own foot x / leg length */
    static const int out[3] = {NB_CTRL_HIP_R_CORONAL, NB_CTRL_HIP_R_SAGITTAL, NB_CTRL_KNEE_R};
    nb_genome *g = NULL;
    nb_morph m;
    nb_trial_config tc, one;
    nb_trial *t = NULL;
    nb_trial_result r0, rn, rn2, rs2;
    double base[NB_CTRL_COUNT], v[NB_CTRL_COUNT], sum[3] = {0, 0, 0}, sq[3] = {0, 0, 0};
    char msg[256];
    int seed, i, done = 0;
    nb_trial_config_default(&tc);
    ck_assert(tc.sensor_noise == 0.0);
    tc.sensor_noise = -0.01;
    nb_test_trial_config_refused(&tc, "sensor_noise", "-0.01");
    tc.sensor_noise = 0.25;
    nb_test_trial_config_refused(&tc, "sensor_noise", "0.25");
    tc.sensor_noise = 0.0;
    tc.push_reseed = 1;
    nb_test_trial_config_refused(&tc, "push_reseed", "sensor_noise = 0");
    tc.sensor_noise = 0.01;
    ck_assert_msg(nb_trial_config_validate(&tc, msg, sizeof msg) == NB_OK, "%s", msg);   /* reseeds the sensor noise */
    tc.push_reseed = 0;
    ck_assert_msg(nb_genome_from_json(genome, &g, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    tc.sensor_noise = 0.0;
    tc.duration_s = 2.0;
    ck_assert(tc.output_tau_s == 0.0);   /* no filter: the first tick's targets are the network's outputs */
    ck_assert_int_eq(nb_trial_create(g, &m, &tc, 0.0, &t, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_tick(t, &done, msg, sizeof msg), NB_OK);
    nb_trial_targets(t, base);
    nb_trial_destroy(t);
    t = NULL;
    one = tc;
    one.sensor_noise = 0.05;
    for (seed = 1; seed <= 200; seed++) {
        one.push_seed = seed;
        ck_assert_int_eq(nb_trial_create(g, &m, &one, 0.0, &t, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_trial_tick(t, &done, msg, sizeof msg), NB_OK);
        nb_trial_targets(t, v);
        for (i = 0; i < 3; i++) {   /* the input's draw, recovered: logit(y) / w */
            double d = (log(v[out[i]] / (1 - v[out[i]])) - log(base[out[i]] / (1 - base[out[i]]))) / 0.5;
            sum[i] += d;
            sq[i] += d * d;
        }
        nb_trial_destroy(t);
        t = NULL;
    }
    for (i = 0; i < 3; i++) {
        double mean = sum[i] / 200, sd = sqrt(sq[i] / 200 - mean * mean);
        printf("sensor_noise 0.05: input %d's first-tick draws mean %.4f, sd %.4f (200)\n", i == 0 ? 1 : i == 1 ? 2 : 7, mean, sd);
        ck_assert_double_le(fabs(mean), 3 * 0.05 / sqrt(200.0));
        ck_assert_double_le(fabs(sd - 0.05), 0.008);
    }
    /* whole trials: the same bits, another seed's differ, none differs */
    ck_assert_int_eq(nb_trial_run(g, &m, &tc, 0.0, &r0, msg, sizeof msg), NB_OK);
    one.push_seed = 1;
    ck_assert_int_eq(nb_trial_run(g, &m, &one, 0.0, &rn, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_run(g, &m, &one, 0.0, &rn2, msg, sizeof msg), NB_OK);
    one.push_seed = 2;
    ck_assert_int_eq(nb_trial_run(g, &m, &one, 0.0, &rs2, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(memcmp(&rn, &rn2, sizeof rn), 0);
    ck_assert(rn.distance_m != r0.distance_m || rn.duration_s != r0.duration_s);
    ck_assert(rs2.distance_m != rn.distance_m || rs2.duration_s != rn.duration_s);
    nb_genome_destroy(g);
}
END_TEST

/* trial.bodies: nb_trial_run walks the genome on its own body and on shorter and taller ones (the same
 * mass and breadth, statures +- bodies_spread_sd SD of the sex's), the result the own body's with the
 * fitness the bodies' mean (bodies_min: the lowest): the same bits as the single-body trials combined;
 * the statures those of the percentile bodies 1 SD either side (within 1 cm); an even count refused. */
START_TEST(test_trial_bodies)
{
    nb_champion *c = NULL;
    nb_trial_config tc, one;
    nb_morph m, b[3], p16, p84;
    nb_trial_result own, r[3], mean, low;
    char msg[256];
    int k;
    ck_assert_msg(nb_champion_load("data/runs/r1-female-p50-s1/champion.json", &c, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    tc = *nb_champion_trial(c);
    ck_assert_int_eq(tc.bodies, 1);   /* a file written before the field: its own body only */
    one = tc;
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &one, 0.0, &own, msg, sizeof msg), NB_OK);
    tc.bodies = 3;
    for (k = 0; k < 3; k++) {
        double h;
        ck_assert_msg(nb_trial_body_height(&m, &tc, k, &h, msg, sizeof msg) == NB_OK, "%s", msg);
        ck_assert_int_eq(nb_morph_from_measures(m.sex, h, m.mass_kg, m.breadth_m, &b[k], msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &b[k], &one, 0.0, &r[k], msg, sizeof msg), NB_OK);
    }
    ck_assert_double_eq(b[0].height_m, m.height_m);
    ck_assert_int_eq(nb_morph_from_percentiles(NB_SEX_FEMALE, 15.865525, 50, 50, &p16, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_morph_from_percentiles(NB_SEX_FEMALE, 84.134475, 50, 50, &p84, msg, sizeof msg), NB_OK);
    ck_assert_double_eq_tol(b[1].height_m, p16.height_m, 0.01);
    ck_assert_double_eq_tol(b[2].height_m, p84.height_m, 0.01);
    ck_assert_double_eq(r[0].fitness, own.fitness);
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &tc, 0.0, &mean, msg, sizeof msg), NB_OK);
    tc.bodies_min = 1;
    ck_assert_int_eq(nb_trial_run(nb_champion_genome(c), &m, &tc, 0.0, &low, msg, sizeof msg), NB_OK);
    printf("bodies: %.3f m (own, %.3f m tall), %.3f m (%.3f m), %.3f m (%.3f m): mean %.4f, lowest %.4f\n", r[0].distance_m,
           b[0].height_m, r[1].distance_m, b[1].height_m, r[2].distance_m, b[2].height_m, mean.fitness, low.fitness);
    ck_assert_double_eq(mean.fitness, (r[0].fitness + r[1].fitness + r[2].fitness) / 3);
    ck_assert_double_eq(low.fitness, fmin(r[0].fitness, fmin(r[1].fitness, r[2].fitness)));
    ck_assert_double_eq(mean.distance_m, own.distance_m);
    ck_assert_double_eq(mean.duration_s, own.duration_s);
    ck_assert_msg(mean.fitness != own.fitness, "the other bodies changed nothing: the test shows nothing");
    tc.bodies = 2;
    nb_test_trial_config_refused(&tc, "bodies = 2", "odd");
    tc.bodies = 11;
    nb_test_trial_config_refused(&tc, "bodies", "11");
    nb_champion_destroy(c);
}
END_TEST

/* A simulation that diverges ends the trial as NB_TERM_UNSTABLE, and the trial keeps why
 * (nb_trial_message): the physics' message, with the time. Any other ending leaves it empty. */
START_TEST(test_trial_unstable_says_why)
{
    nb_champion *c = NULL;
    nb_trial_config tc;
    nb_morph m;
    nb_trial *t = NULL;
    nb_trial_result r;
    int done = 0;
    char msg[256];
    ck_assert_msg(nb_champion_load("data/champions/v6/male-p50.json", &c, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_morph_from_name("male-p50", &m, msg, sizeof msg), NB_OK);
    nb_trial_config_default(&tc);
    tc.duration_s = 2;
    ck_assert_int_eq(nb_trial_create(nb_champion_genome(c), &m, &tc, 0.0, &t, msg, sizeof msg), NB_OK);
    ck_assert_str_eq(nb_trial_message(t), "");
    while (!done) ck_assert_int_eq(nb_trial_tick(t, &done, msg, sizeof msg), NB_OK);
    nb_trial_result_get(t, &r);
    ck_assert_int_ne(r.termination, NB_TERM_UNSTABLE);
    ck_assert_str_eq(nb_trial_message(t), "");
    nb_trial_destroy(t);
    /* coarse, stiff physics: the joints fly apart */
    tc.biped.dt = 0.02;
    tc.control_period_s = 0.06;
    tc.biped.pd_gain = 1000;
    tc.biped.torque_scale = 100;
    tc.biped.max_servo_speed = 1000;
    tc.biped.solver_iterations = 1;
    tc.biped.joint_erp = 1;
    tc.biped.limit_erp = 1;
    tc.fall_on_touch = 0;
    tc.fall_fraction = 0.001;
    ck_assert_int_eq(nb_trial_create(nb_champion_genome(c), &m, &tc, 0.0, &t, msg, sizeof msg), NB_OK);
    done = 0;
    while (!done) ck_assert_int_eq(nb_trial_tick(t, &done, msg, sizeof msg), NB_OK);
    nb_trial_result_get(t, &r);
    ck_assert_int_eq(r.termination, NB_TERM_UNSTABLE);
    ck_assert_msg(strstr(nb_trial_message(t), "t=") && strstr(nb_trial_message(t), "pulled apart"), "'%s'", nb_trial_message(t));
    nb_trial_destroy(t);
    ck_assert_ptr_null(nb_trial_message(NULL));
    ck_assert_int_eq(nb_trial_tick(NULL, &done, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "nb_trial_tick"));
    nb_champion_destroy(c);
}
END_TEST

/* A generation's trials in one call (nb_pop_run_trials): the results of nb_trial_run one by one, the
 * same bits on 1, 3 and 64 threads; an error names the individual. */
START_TEST(test_pop_run_trials)
{
    nb_neat_config cfg;
    nb_pop *pop = NULL;
    nb_morph m;
    nb_trial_config tc = short_trial(1.5);
    nb_trial_result serial[12], par[12];
    char msg[512];
    int i, k;
    static const int threads[] = {1, 3, 64};
    nb_neat_config_default(&cfg);
    cfg.num_inputs = NB_CONTROLLER_NUM_INPUTS;
    cfg.num_outputs = NB_CONTROLLER_NUM_OUTPUTS;
    cfg.pop_size = 12;
    cfg.add_node_prob = 0.5;
    ck_assert_int_eq(nb_pop_create(&cfg, 8, &pop, msg, sizeof msg), NB_OK);
    for (i = 0; i < 12; i++) ck_assert_int_eq(nb_pop_set_fitness(pop, i, 1.0 + i, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_pop_advance(pop, msg, sizeof msg), NB_OK);   /* varied genomes */
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    for (i = 0; i < 12; i++)
        ck_assert_int_eq(nb_trial_run(nb_pop_genome(pop, i), &m, &tc, 0.5, &serial[i], msg, sizeof msg), NB_OK);
    for (k = 0; k < 3; k++) {
        memset(par, 0xab, sizeof par);
        ck_assert_msg(nb_pop_run_trials(pop, &m, &tc, 0.5, threads[k], par, msg, sizeof msg) == NB_OK, "%s", msg);
        ck_assert_int_eq(memcmp(par, serial, sizeof serial), 0);
    }
    ck_assert_int_eq(nb_pop_run_trials(pop, &m, &tc, 1.5, 2, par, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "individual 0") && strstr(msg, "harness"), "%s", msg);
    tc.duration_s = -1;
    ck_assert_int_eq(nb_pop_run_trials(pop, &m, &tc, 0.5, 2, par, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "duration_s"));
    ck_assert_int_eq(nb_pop_run_trials(NULL, &m, &tc, 0.5, 2, par, msg, sizeof msg), NB_ERR_INVALID_ARG);
    nb_pop_destroy(pop);
}
END_TEST

START_TEST(test_trial_config_json)
{
    nb_trial_config c;
    char msg[256] = "", *js = NULL;
    nb_trial_config_default(&c);
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"duration_s\":20,\"biped\":{\"friction\":0.8}}}", &c, msg,
                                               sizeof msg), NB_OK);
    ck_assert_double_eq(c.duration_s, 20);
    ck_assert_double_eq(c.biped.friction, 0.8);
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"duration\":20}}", &c, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "duration"));
    /* a member twice (issue 17, bug 6): refused, naming it and where, and c unchanged */
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"biped\":{\"dt\":0.005,\"dt\":0.007}}}", &c, msg, sizeof msg),
                     NB_ERR_PARSE);
    ck_assert_msg(strstr(msg, "duplicate member \"dt\"") && strstr(msg, "trial.biped"), "%s", msg);
    ck_assert_double_eq(c.duration_s, 20);
    /* the trial's own non-numeric members are not accepted one level down */
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"biped\":{\"fall_on_touch\":true}}}", &c, msg, sizeof msg),
                     NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "trial.biped"));
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"biped\":{\"biped\":{}}}}", &c, msg, sizeof msg),
                     NB_ERR_SCHEMA);
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"duration_s\":\"x\"}}", &c, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"fall_fraction\":1.5}}", &c, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "fall_fraction"));
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"harness_gens\":1.5}}", &c, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"duration_s\":", &c, msg, sizeof msg), NB_ERR_PARSE);
    ck_assert_ptr_nonnull(strstr(msg, "line 1 column"));
    /* one object, and nothing after it; "trial" an object; no misspelt section */
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"duration_s\":3}} trailing", &c, msg, sizeof msg), NB_ERR_PARSE);
    ck_assert_int_eq(nb_trial_config_from_json("[1,2,3]", &c, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_int_eq(nb_trial_config_from_json("42", &c, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":3}", &c, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_int_eq(nb_trial_config_from_json("{\"Trial\":{\"duration_s\":-1}}", &c, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "'Trial'"));
    ck_assert_double_eq(c.duration_s, 20);
    ck_assert_int_eq(c.distance_of, NB_DISTANCE_FOOT_AND_COM);
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"distance_of\":\"waist\"}}", &c, msg, sizeof msg),
                     NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "distance_of"));
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"distance_of\":1}}", &c, msg, sizeof msg), NB_ERR_SCHEMA);
    c.distance_of = (nb_distance_of)7;
    ck_assert_int_eq(nb_trial_config_validate(&c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    c.distance_of = NB_DISTANCE_FOOT_AND_COM;
    ck_assert_int_eq(c.fall_on_touch, 1);
    ck_assert_int_eq(nb_trial_config_from_json("{\"trial\":{\"fall_on_touch\":\"yes\"}}", &c, msg, sizeof msg),
                     NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "fall_on_touch"));
    c.fall_on_touch = 2;
    ck_assert_int_eq(nb_trial_config_validate(&c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "fall_on_touch"));
    c.fall_on_touch = 1;
    /* failures leave the config as it was */
    ck_assert_double_eq(c.duration_s, 20);
    c.biped.limit_erp = 0.65;
    c.biped.max_servo_speed = 7.5;
    c.biped.torque_scale = 0.9;
    c.biped.harness_vertical = 300;
    c.k_d = 2.5;
    c.harness_gens = 120;
    c.distance_of = NB_DISTANCE_HINDMOST_FOOT;
    c.fall_on_touch = 0;
    ck_assert_int_eq(nb_trial_config_to_json(&c, &js, msg, sizeof msg), NB_OK);
    {
        nb_trial_config d;
        char doc[2048];
        nb_trial_config_default(&d);
        snprintf(doc, sizeof doc, "{\"trial\":%s}", js);
        ck_assert_int_eq(nb_trial_config_from_json(doc, &d, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(memcmp(&c, &d, sizeof c), 0);
    }
    nb_free(js);
}
END_TEST

START_TEST(test_trial_bad_args)
{
    nb_genome *g = controller_genome(1);
    nb_morph m;
    nb_trial_config tc = short_trial(1.0);
    nb_trial *t = NULL;
    char msg[256];
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_create(g, &m, &tc, 1.5, &t, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_trial_create(g, &m, &tc, NAN, &t, msg, sizeof msg), NB_ERR_INVALID_ARG);
    tc.duration_s = -1;
    ck_assert_int_eq(nb_trial_create(g, &m, &tc, 0.0, &t, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(t);
    ck_assert_ptr_nonnull(strstr(msg, "duration_s"));
    tc = short_trial(1.0);
    tc.control_period_s = 0.0705;   /* not a whole number of physics steps */
    ck_assert_int_eq(nb_trial_create(g, &m, &tc, 0.0, &t, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "whole number"));
    tc = short_trial(1.0);   /* several bodies and pushes: a NULL body refused, not read */
    tc.bodies = 3;
    tc.push_dv_mps = 0.1;
    tc.push_trials = 2;
    ck_assert_int_eq(nb_trial_run(g, NULL, &tc, 0.0, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    nb_genome_destroy(g);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("trial");
    TCase *c = tcase_create("controller");
    TCase *t = tcase_create("trial");
    tcase_add_test(c, test_harness_schedule);
    tcase_add_test(c, test_inputs_mirrored);
    tcase_add_test(c, test_controller_matches_two_networks);
    tcase_add_test(c, test_controller_bad_input);
    tcase_add_test(c, test_controller_in_caller_memory);
    tcase_add_test(t, test_trial_ends_and_is_deterministic);
    tcase_add_test(t, test_trial_harness_supports);
    tcase_add_loop_test(t, test_trial_fall_keeps_previous_fitness, 0, 2);
    tcase_add_test(t, test_trial_feet_thrown_forward);
    tcase_add_test(t, test_trial_fall_on_touch);
    tcase_add_test(t, test_trial_config_recorded);
    tcase_add_test(t, test_trial_threads_identical);
    tcase_add_test(t, test_trial_config_json);
    tcase_add_test(t, test_trial_config_table);
    tcase_add_test(t, test_trial_unstable_says_why);
    tcase_add_test(t, test_trial_upright_weight);
    tcase_add_test(t, test_trial_speed_cap);
    tcase_add_test(t, test_trial_bodies);
    tcase_add_test(t, test_foot_spinning_friction);
    tcase_add_test(t, test_trial_pushes);
    tcase_add_test(t, test_push_reseed);
    tcase_add_test(t, test_judge_settings);
    tcase_add_test(t, test_output_noise);
    tcase_add_test(t, test_sensor_noise);
    tcase_add_test(t, test_pop_run_trials);
    tcase_add_test(t, test_trial_bad_args);
    tcase_set_timeout(t, 300);
    suite_add_tcase(s, c);
    suite_add_tcase(s, t);
    return s;
}

int main(void)
{
    SRunner *r = srunner_create(suite());
    int failed;
    srunner_run_all(r, CK_NORMAL);
    failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed ? 1 : 0;
}
