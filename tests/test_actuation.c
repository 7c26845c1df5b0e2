/* Actuation and gait metrics: the controller's output filter (trial output_tau_s) on a joint's step
 * response and on a 7 Hz square wave, the joints' separation in a walk, and nb_gait on a replay. */
#include "neatbiped/neatbiped.h"
#include "support/fixtures.h"

#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* A controller genome whose networks ignore the sensors: each output k is sigma(bias_w[k] + self_w[k] *
 * its own previous value). Output 1 (hip sagittal) with bias ln(7/3) is a step to 0.7 at the first
 * tick (0.098 rad, inside the range's linear part); with bias 6 and a self-loop of -12 it flips 0/1
 * every tick (period 2: a 7.1 Hz square at 0.07 s). The
 * other outputs hold the standing pose (hip coronal sigma(-0.5466) = 1/3 of its way, the knee sigma(-6)
 * ~ straight, the spine sigma(0) = 0.5). */
static nb_genome *clock_genome(double hip_bias, double self_hip)
{
    const double bias_w[4] = {-0.5466, hip_bias, -6.0, 0.0};
    char json[4096];
    size_t n = 0;
    int i, marker = 0;
    nb_genome *g = NULL;
    char msg[256];
    n += (size_t)snprintf(json + n, sizeof json - n,
                          "{\"schema\": \"neatbiped.genome\", \"version\": 1, \"num_inputs\": 11, \"num_outputs\": 4, \"nodes\": [");
    for (i = 0; i < 17; i++)
        n += (size_t)snprintf(json + n, sizeof json - n, "%s{\"marker\": %d, \"kind\": \"%s\", \"born\": 0}", i ? ", " : "", i,
                              i < 2 ? "bias" : i < 13 ? "input" : "output");
    n += (size_t)snprintf(json + n, sizeof json - n, "], \"conns\": [");
    for (i = 0; i < 4; i++)
        n += (size_t)snprintf(json + n, sizeof json - n, "%s{\"marker\": %d, \"from\": 0, \"to\": %d, \"weight\": %.17g, \"born\": 0}",
                              i ? ", " : "", marker++, 13 + i, bias_w[i]);
    if (self_hip != 0)
        n += (size_t)snprintf(json + n, sizeof json - n, ", {\"marker\": %d, \"from\": 14, \"to\": 14, \"weight\": %.17g, \"born\": 0}",
                              marker++, self_hip);
    snprintf(json + n, sizeof json - n, "]}");
    ck_assert_msg(nb_genome_from_json(json, &g, msg, sizeof msg) == NB_OK, "%s", msg);
    return g;
}

typedef struct response {
    double t[400], angle[400], target01[400];
    int n;
} response;

/* The right hip's sagittal angle and target, once per control tick, for `secs` under the full harness
 * (the body held up: only the joint's response is measured). */
static void drive(nb_genome *g, double tau, double secs, response *r)
{
    nb_morph m;
    nb_trial_config tc;
    nb_trial *t;
    char msg[256];
    int done = 0;
    ck_assert_int_eq(nb_morph_from_name("male-p50", &m, msg, sizeof msg), NB_OK);
    nb_trial_config_default(&tc);
    tc.output_tau_s = tau;
    tc.duration_s = secs;
    tc.fall_on_touch = 0;
    tc.biped.harness_weight_support = 1.5;
    ck_assert_msg(nb_trial_create(g, &m, &tc, 1.0, &t, msg, sizeof msg) == NB_OK, "%s", msg);
    r->n = 0;
    while (!done && r->n < 400) {
        double a[NB_DOF_COUNT], tg[NB_CTRL_COUNT];
        ck_assert_int_eq(nb_trial_tick(t, &done, NULL, 0), NB_OK);
        nb_biped_joint_angles(nb_trial_biped(t), a, NULL, 0);
        nb_trial_targets(t, tg);
        r->t[r->n] = nb_biped_time(nb_trial_biped(t));
        r->angle[r->n] = a[NB_DOF_HIP_R_SAGITTAL];
        r->target01[r->n] = tg[NB_CTRL_HIP_R_SAGITTAL];
        r->n++;
    }
    nb_trial_destroy(t);
}

/* 10-90 % rise time of the angle towards its final value (from 0), and the overshoot past it, rad. */
static void rise(const response *r, double *rise_s, double *overshoot)
{
    double fin = r->angle[r->n - 1], t10 = -1, t90 = -1, peak = 0;
    int k;
    for (k = 0; k < r->n; k++) {
        if (t10 < 0 && r->angle[k] >= 0.1 * fin) t10 = r->t[k];
        if (t90 < 0 && r->angle[k] >= 0.9 * fin) t90 = r->t[k];
        if (r->angle[k] > peak) peak = r->angle[k];
    }
    *rise_s = t90 - t10;
    *overshoot = peak - fin;
}

/* A step of the hip's target from the pose (0 rad) to 0.098 rad: without the filter the servo alone
 * (20/s) answers within 0.15 s (10-90 %, at tick resolution); with tau 0.1 s the filter and the servo
 * in series take 0.2-0.45 s. No overshoot beyond 0.01 rad in either. (Measured: see the printed line.) */
START_TEST(test_step_response)
{
    nb_genome *g = clock_genome(log(7.0 / 3.0), 0);
    response *plain = calloc(1, sizeof *plain), *filt = calloc(1, sizeof *filt);
    double rp, op, rf, of;
    drive(g, 0, 3, plain);
    drive(g, 0.1, 3, filt);
    rise(plain, &rp, &op);
    rise(filt, &rf, &of);
    fprintf(stderr, "step response of the hip (0 -> %.3f rad): 10-90 %% rise %.3f s without the filter, %.3f s with "
            "tau 0.1 s; overshoot %.4f / %.4f rad\n", plain->angle[plain->n - 1], rp, rf, op, of);
    ck_assert_double_gt(plain->angle[plain->n - 1], 0.08);
    ck_assert_double_eq_tol(filt->angle[filt->n - 1], plain->angle[plain->n - 1], 0.01);
    ck_assert_double_le(rp, 0.15);
    ck_assert_double_ge(rf, 0.2);
    ck_assert_double_le(rf, 0.45);
    ck_assert_double_lt(op, 0.01);
    ck_assert_double_lt(of, 0.01);
    /* the filtered target itself: y_k = 1 - (1 - pose) (1 - alpha)^k towards sigma(6) */
    {
        double alpha = 1 - exp(-0.07 / 0.1), s6 = 0.7, y = 0.5;
        int k;
        for (k = 0; k < 5; k++) {
            y = y + alpha * (s6 - y);
            ck_assert_double_eq_tol(filt->target01[k], y, 1e-9);
        }
    }
    free(plain);
    free(filt);
    nb_genome_destroy(g);
}
END_TEST

/* Peak-to-peak over the last half of a response. */
static double swing(const double *v, int n)
{
    double lo = 1e9, hi = -1e9;
    int k;
    for (k = n / 2; k < n; k++) {
        if (v[k] < lo) lo = v[k];
        if (v[k] > hi) hi = v[k];
    }
    return hi - lo;
}

/* A target flipping every tick (7.1 Hz): the filter (tau 0.1 s, alpha 0.503) keeps alpha / (2 - alpha)
 * = 0.336 of its swing, and the joint's swing falls to under half of the unfiltered one (measured
 * 0.36 of it). */
START_TEST(test_square_wave_attenuated)
{
    nb_genome *g = clock_genome(6.0, -12);
    response *plain = calloc(1, sizeof *plain), *filt = calloc(1, sizeof *filt);
    double alpha = 1 - exp(-0.07 / 0.1), ut, uf, at, af;
    drive(g, 0, 4, plain);
    drive(g, 0.1, 4, filt);
    ut = swing(plain->target01, plain->n);
    uf = swing(filt->target01, filt->n);
    at = swing(plain->angle, plain->n);
    af = swing(filt->angle, filt->n);
    fprintf(stderr, "7.1 Hz square: target swing %.3f -> %.3f (x%.3f, alpha/(2-alpha) = %.3f); hip swing %.3f -> %.3f rad (x%.2f)\n",
           ut, uf, uf / ut, alpha / (2 - alpha), at, af, af / at);
    ck_assert_double_gt(ut, 0.99);
    ck_assert_double_eq_tol(uf / ut, alpha / (2 - alpha), 0.005);
    ck_assert_double_gt(at, 0.1);
    ck_assert_double_lt(af / at, 0.5);
    free(plain);
    free(filt);
    nb_genome_destroy(g);
}
END_TEST

/* The filter off is exactly the networks' outputs (the paper), and bad settings are refused. */
START_TEST(test_filter_settings)
{
    nb_genome *g = clock_genome(6.0, 0);
    nb_controller *c;
    nb_controller_state *st;
    nb_controller_scales sc = {1.0, 1.0, 1.0};
    nb_biped_sensors s;
    static double mem[4096];
    double t1[NB_CTRL_COUNT], a;
    char msg[256];
    memset(&s, 0, sizeof s);
    s.waist_height = 1;
    ck_assert_int_eq(nb_controller_create(g, &c, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_state_init(c, &sc, mem, sizeof mem, &st, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_state_set_filter(st, -1, 0.07, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "tau_s = -1"));
    ck_assert_int_eq(nb_controller_state_set_filter(st, NAN, 0.07, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_controller_state_set_filter(st, 0.1, 0, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "period_s = 0"));
    ck_assert_int_eq(nb_controller_filter_alpha(0, 0.07, &a, NULL, 0), NB_OK);
    ck_assert_double_eq(a, 1.0);
    ck_assert_int_eq(nb_controller_filter_alpha(0.1, 0.07, &a, NULL, 0), NB_OK);
    ck_assert_double_eq_tol(a, 1.0 - exp(-0.7), 1e-15);
    /* off: the first tick's hip target is sigma(6), not a step from the pose */
    ck_assert_int_eq(nb_controller_state_set_filter(st, 0, 0.07, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_step(st, &s, t1, NULL, 0), NB_OK);
    ck_assert_double_eq(t1[NB_CTRL_HIP_R_SAGITTAL], 1 / (1 + exp(-6.0)));
    /* reset puts the filter back at the pose */
    ck_assert_int_eq(nb_controller_state_set_filter(st, 0.1, 0.07, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_step(st, &s, t1, NULL, 0), NB_OK);
    ck_assert_double_eq(t1[NB_CTRL_HIP_R_SAGITTAL], 0.5 + a * (1 / (1 + exp(-6.0)) - 0.5));
    nb_controller_step(st, &s, t1, NULL, 0);
    nb_controller_state_reset(st);
    ck_assert_int_eq(nb_controller_step(st, &s, t1, NULL, 0), NB_OK);
    ck_assert_double_eq(t1[NB_CTRL_HIP_R_SAGITTAL], 0.5 + a * (1 / (1 + exp(-6.0)) - 0.5));
    /* the trial config refuses a bad tau, naming it */
    {
        nb_trial_config tc;
        nb_trial_config_default(&tc);
        tc.output_tau_s = 11;
        ck_assert_int_eq(nb_trial_config_validate(&tc, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_ptr_nonnull(strstr(msg, "output_tau_s"));
        nb_trial_config_default(&tc);
        tc.unassisted_duration_s = -1;
        ck_assert_int_eq(nb_trial_config_validate(&tc, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_ptr_nonnull(strstr(msg, "unassisted_duration_s"));
    }
    nb_controller_destroy(c);
    nb_genome_destroy(g);
}
END_TEST

/* The gait metrics of a recorded shuffler (v6 male-p50, 60 s, its own settings): the figures issue 13
 * gives for it (falls at 33.2 s after 6.9 m, straight knees, 1-2 cm of foot lift, hips reversing at
 * most ticks, ~290 strikes a minute), and the cost of transport far above a walker's. */
/* A genome of num_inputs inputs whose hip sagittal output is sigma(w * input from); the other outputs
 * hold the pose as in clock_genome. */
static nb_genome *input_genome(double w, int num_inputs, int from)
{
    const double bias_w[4] = {-0.5466, 0.0, -6.0, 0.0};
    char json[4096];
    size_t n = 0;
    int i, marker = 0, first_out = 2 + num_inputs;
    nb_genome *g = NULL;
    char msg[256];
    n += (size_t)snprintf(json + n, sizeof json - n,
                          "{\"schema\": \"neatbiped.genome\", \"version\": 1, \"num_inputs\": %d, \"num_outputs\": 4, \"nodes\": [",
                          num_inputs);
    for (i = 0; i < first_out + 4; i++)
        n += (size_t)snprintf(json + n, sizeof json - n, "%s{\"marker\": %d, \"kind\": \"%s\", \"born\": 0}", i ? ", " : "", i,
                              i < 2 ? "bias" : i < first_out ? "input" : "output");
    n += (size_t)snprintf(json + n, sizeof json - n, "], \"conns\": [");
    for (i = 0; i < 4; i++)
        n += (size_t)snprintf(json + n, sizeof json - n, "%s{\"marker\": %d, \"from\": 0, \"to\": %d, \"weight\": %.17g, \"born\": 0}",
                              i ? ", " : "", marker++, first_out + i, bias_w[i]);
    n += (size_t)snprintf(json + n, sizeof json - n, ", {\"marker\": %d, \"from\": %d, \"to\": %d, \"weight\": %.17g, \"born\": 0}",
                          marker++, 2 + from, first_out + 1, w);
    snprintf(json + n, sizeof json - n, "]}");
    ck_assert_msg(nb_genome_from_json(json, &g, msg, sizeof msg) == NB_OK, "%s", msg);
    return g;
}

/* A 13-input genome whose right hip sagittal output is sigma(w * input 11), input 11 being the clock's sine. */
static nb_genome *sine_genome(double w, int num_inputs) { return input_genome(w, num_inputs, NB_CONTROLLER_NUM_INPUTS); }

static double sigma(double x) { return 1.0 / (1.0 + exp(-x)); }

/* The clock (trial clock_hz, nb_controller_state_set_clock): the right network's input 11 is
 * sin(2 pi fmod(k f T, 1)) at tick k, the left's its negative (the left leg half a period later);
 * the pattern repeats every 1 / (f T) ticks; a reset starts it again; the refusals name the value. */
START_TEST(test_clock_inputs)
{
    const double w = 3.0, hz = 1.0 / (20 * 0.07);   /* a 20-tick stride */
    nb_genome *g = sine_genome(w, (NB_CONTROLLER_NUM_INPUTS + NB_CONTROLLER_NUM_CLOCK_INPUTS)), *g11 = sine_genome(w, NB_CONTROLLER_NUM_INPUTS);
    nb_controller *c = NULL, *c11 = NULL;
    nb_controller_state *st = NULL, *st11 = NULL;
    nb_controller_scales sc = {1.0, 1.0, 1.0};
    nb_biped_sensors sen;
    double mem[4096], mem11[4096], tg[NB_CTRL_COUNT], first[40][2];
    char msg[256];
    int k;
    memset(&sen, 0, sizeof sen);
    ck_assert_int_eq(nb_controller_create(g, &c, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_num_inputs(c), (NB_CONTROLLER_NUM_INPUTS + NB_CONTROLLER_NUM_CLOCK_INPUTS));
    ck_assert_uint_le(nb_controller_state_size(c), sizeof mem);
    ck_assert_int_eq(nb_controller_state_init(c, &sc, mem, sizeof mem, &st, msg, sizeof msg), NB_OK);
    ck_assert_msg(nb_controller_state_set_clock(st, hz, 0.07, msg, sizeof msg) == NB_OK, "%s", msg);
    for (k = 0; k < 100; k++) {
        double sn = sin(2 * M_PI * fmod(k * (hz * 0.07), 1.0));
        ck_assert_int_eq(nb_controller_step(st, &sen, tg, msg, sizeof msg), NB_OK);
        ck_assert_double_eq_tol(tg[NB_CTRL_HIP_R_SAGITTAL], sigma(w * sn), 1e-14);   /* lib/net's own exp */
        ck_assert_double_eq_tol(tg[NB_CTRL_HIP_L_SAGITTAL], sigma(-w * sn), 1e-14);
        if (k < 40) { first[k][0] = tg[NB_CTRL_HIP_R_SAGITTAL]; first[k][1] = tg[NB_CTRL_HIP_L_SAGITTAL]; }
        if (k >= 20 && k < 40) ck_assert_double_eq_tol(tg[NB_CTRL_HIP_R_SAGITTAL], first[k - 20][0], 1e-12);
        if (k >= 10 && k < 30) ck_assert_double_eq_tol(tg[NB_CTRL_HIP_L_SAGITTAL], first[k - 10][0], 1e-12);
    }
    nb_controller_state_reset(st);
    for (k = 0; k < 5; k++) {
        ck_assert_int_eq(nb_controller_step(st, &sen, tg, msg, sizeof msg), NB_OK);
        ck_assert_double_eq(tg[NB_CTRL_HIP_R_SAGITTAL], first[k][0]);
    }
    /* hz 0 holds the phase: sine 0 */
    ck_assert_int_eq(nb_controller_state_set_clock(st, 0.0, 0.07, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_step(st, &sen, tg, msg, sizeof msg), NB_OK);
    ck_assert_double_eq(tg[NB_CTRL_HIP_R_SAGITTAL], 0.5);
    /* refusals, state unchanged */
    ck_assert_int_eq(nb_controller_state_set_clock(st, 11.0, 0.07, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "hz = 11"), "%s", msg);
    ck_assert_int_eq(nb_controller_state_set_clock(st, 1.0, 0.0, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "period_s = 0"), "%s", msg);
    ck_assert_int_eq(nb_controller_create(g11, &c11, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_num_inputs(c11), NB_CONTROLLER_NUM_INPUTS);
    ck_assert_int_eq(nb_controller_state_init(c11, &sc, mem11, sizeof mem11, &st11, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_state_set_clock(st11, 0.9, 0.07, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "11 inputs"), "%s", msg);
    ck_assert_int_eq(nb_controller_state_set_clock(st11, 0.0, 0.07, msg, sizeof msg), NB_OK);
    nb_controller_destroy(c);
    nb_controller_destroy(c11);
    nb_genome_destroy(g);
    nb_genome_destroy(g11);
}
END_TEST

/* A trial runs the clock of its config, and refuses a genome that does not match it (either way). */
START_TEST(test_clock_trial)
{
    nb_genome *g = sine_genome(3.0, (NB_CONTROLLER_NUM_INPUTS + NB_CONTROLLER_NUM_CLOCK_INPUTS)), *g11 = sine_genome(3.0, NB_CONTROLLER_NUM_INPUTS);
    nb_morph m;
    nb_trial_config tc;
    nb_trial *t = NULL;
    char msg[256];
    int k, done = 0;
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    nb_trial_config_default(&tc);
    tc.clock_hz = 0.9;
    ck_assert_msg(nb_trial_create(g, &m, &tc, 1.0, &t, msg, sizeof msg) == NB_OK, "%s", msg);
    for (k = 0; k < 30 && !done; k++) {
        double tg[NB_CTRL_COUNT];
        ck_assert_int_eq(nb_trial_tick(t, &done, msg, sizeof msg), NB_OK);
        nb_trial_targets(t, tg);
        ck_assert_double_eq_tol(tg[NB_CTRL_HIP_R_SAGITTAL], sigma(3.0 * sin(2 * M_PI * fmod(k * (0.9 * 0.07), 1.0))), 1e-14);
    }
    nb_trial_destroy(t);
    t = NULL;
    ck_assert_int_eq(nb_trial_create(g11, &m, &tc, 1.0, &t, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "clock_hz is 0.9") && strstr(msg, "11 inputs"), "%s", msg);
    ck_assert_ptr_null(t);
    tc.clock_hz = 0;
    ck_assert_int_eq(nb_trial_create(g, &m, &tc, 1.0, &t, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "13 inputs"), "%s", msg);
    tc.clock_hz = 10.5;
    nb_test_trial_config_refused(&tc, "clock_hz", "10.5");
    nb_genome_destroy(g);
    nb_genome_destroy(g11);
}
END_TEST

/* Gated inputs (trial.gated_inputs, session 17): 25 inputs with the clock (31 with the vestibular sense too),
 * after the others the gate g (+1 in the side's stance half of the clock: the right's first half, the left's
 * second) and g times each continuous input (0-8, the clock's sin and cos, the waist's angles), read back
 * through a one-weight network on both sides at a tick of each half; the counts both ways (the ungated
 * layout function refusing a gated count, naming the gated one); a trial refuses
 * the setting without a clock and a genome that does not match it, and runs one that does. */
START_TEST(test_gated_inputs)
{
    const double w = 0.7;
    nb_controller_scales sc = {0.9, 1.3, 0.8};
    nb_biped_sensors sen;
    double mem[8192], tg[NB_CTRL_COUNT];
    char msg[256];
    int clock = -1, vest = -1, gated = -1, n, k, j;
    ck_assert_int_eq(nb_controller_inputs_for_gated(1, 0, 1), 25);
    ck_assert_int_eq(nb_controller_inputs_for_gated(1, 1, 1), 31);
    ck_assert_int_eq(nb_controller_inputs_for_gated(1, 1, 1), NB_CONTROLLER_MAX_INPUTS_GATED);
    ck_assert_int_eq(nb_controller_inputs_for_gated(1, 1, 0), 16);
    ck_assert_int_eq(nb_controller_inputs_for_gated(0, 1, 1), -1);   /* the gate is the clock's */
    ck_assert_int_eq(nb_controller_inputs_for_gated(1, 0, 2), -1);
    ck_assert_int_eq(nb_controller_inputs_layout_gated(25, &clock, &vest, &gated, msg, sizeof msg), NB_OK);
    ck_assert(clock == 1 && vest == 0 && gated == 1);
    ck_assert_int_eq(nb_controller_inputs_layout_gated(31, &clock, &vest, &gated, msg, sizeof msg), NB_OK);
    ck_assert(clock == 1 && vest == 1 && gated == 1);
    ck_assert_int_eq(nb_controller_inputs_layout_gated(16, &clock, &vest, &gated, msg, sizeof msg), NB_OK);
    ck_assert(clock == 1 && vest == 1 && gated == 0);
    ck_assert_int_eq(nb_controller_inputs_layout(31, &clock, &vest, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "31 inputs has gated inputs") && strstr(msg, "nb_controller_inputs_layout_gated"), "%s", msg);
    ck_assert_int_eq(nb_controller_inputs_layout_gated(27, &clock, &vest, &gated, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "not 27") && strstr(msg, "25 or 31 with gated inputs"), "%s", msg);
    memset(&sen, 0, sizeof sen);
    for (j = 0; j < NB_CTRL_COUNT; j++) sen.joint[j] = 0.05 * (j + 1) - 0.17;
    sen.contact[0] = -1; sen.contact[1] = 1;
    sen.foot_offset[0][0] = 0.11; sen.foot_offset[0][1] = -0.07; sen.foot_offset[1][0] = -0.2; sen.foot_offset[1][1] = 0.09;
    sen.waist_height = 0.97; sen.com_vel[0] = 0.41; sen.com_vel[1] = -0.06;
    sen.waist_angles[0] = 0.03; sen.waist_angles[1] = -0.08; sen.waist_angles[2] = 0.2;
    for (n = 25; n <= 31; n += 6) {
        const int vest_on = n == 31, first = n - NB_CONTROLLER_NUM_GATED_INPUTS - (vest_on ? 3 : 0);
        for (k = first; k < n; k++) {
            nb_genome *g = input_genome(w, n, k);
            nb_controller *c = NULL;
            nb_controller_state *st = NULL;
            int tick;
            ck_assert_msg(nb_controller_create(g, &c, msg, sizeof msg) == NB_OK, "%s", msg);
            ck_assert_int_eq(nb_controller_state_init(c, &sc, mem, sizeof mem, &st, msg, sizeof msg), NB_OK);
            ck_assert_int_eq(nb_controller_state_set_clock(st, 0.9, 0.07, msg, sizeof msg), NB_OK);
            for (tick = 0; tick <= 8; tick++) {   /* tick 8: phase 0.504, the right leg's swing half */
                double x[2];
                int side;
                ck_assert_int_eq(nb_controller_step(st, &sen, tg, msg, sizeof msg), NB_OK);
                if (tick != 0 && tick != 8) continue;
                for (side = 0; side < 2; side++) {   /* what input k should be on this side */
                    double in[NB_CONTROLLER_NUM_INPUTS], cont[14], phi = 2.0 * M_PI * fmod(tick * 0.9 * 0.07, 1.0);
                    const double m = side ? -1.0 : 1.0, gate = (fmod(tick * 0.9 * 0.07, 1.0) < 0.5 ? 1.0 : -1.0) * m;
                    int q = 0, i;
                    ck_assert_int_eq(nb_controller_inputs(&sc, &sen, side, in, msg, sizeof msg), NB_OK);
                    for (i = 0; i < 9; i++) cont[q++] = in[i];
                    cont[q++] = m * sin(phi);
                    cont[q++] = m * cos(phi);
                    if (vest_on) { cont[q++] = m * sen.waist_angles[0]; cont[q++] = sen.waist_angles[1]; cont[q++] = m * sen.waist_angles[2]; }
                    x[side] = k == first ? gate : gate * cont[k - first - 1];
                }
                ck_assert_msg(fabs(tg[NB_CTRL_HIP_R_SAGITTAL] - sigma(w * x[0])) < 1e-14 &&
                              fabs(tg[NB_CTRL_HIP_L_SAGITTAL] - sigma(w * x[1])) < 1e-14,
                              "%d inputs, input %d, tick %d: targets %.17g %.17g, expected sigma(w * %.17g), sigma(w * %.17g)",
                              n, k, tick, tg[NB_CTRL_HIP_R_SAGITTAL], tg[NB_CTRL_HIP_L_SAGITTAL], x[0], x[1]);
            }
            nb_controller_destroy(c);
            nb_genome_destroy(g);
        }
    }
    {   /* a trial: the setting needs the clock, and the genome must agree */
        nb_genome *g16 = input_genome(w, 16, 12), *g31 = input_genome(w, 31, 16);   /* the gate */
        nb_morph m;
        nb_trial_config tc;
        nb_trial *t = NULL;
        int done = 0;
        ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
        nb_trial_config_default(&tc);
        tc.vestibular = 1;
        tc.gated_inputs = 1;
        nb_test_trial_config_refused(&tc, "gated_inputs", "clock_hz");
        tc.clock_hz = 0.9;
        ck_assert_int_eq(nb_trial_create(g16, &m, &tc, 1.0, &t, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_msg(strstr(msg, "16 inputs") && strstr(msg, "gated_inputs 1") && strstr(msg, "need 31"), "%s", msg);
        ck_assert_msg(nb_trial_create(g31, &m, &tc, 1.0, &t, msg, sizeof msg) == NB_OK, "%s", msg);
        for (k = 0; k < 12 && !done; k++) {   /* the gate on the right: +1 for 8 ticks (phase < 0.5), then -1 */
            ck_assert_int_eq(nb_trial_tick(t, &done, msg, sizeof msg), NB_OK);
            nb_trial_targets(t, tg);
        }
        nb_trial_destroy(t);
        t = NULL;
        tc.gated_inputs = 0;
        ck_assert_int_eq(nb_trial_create(g31, &m, &tc, 1.0, &t, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_msg(strstr(msg, "31 inputs") && strstr(msg, "need 16"), "%s", msg);
        tc.gated_inputs = 2;
        nb_test_trial_config_refused(&tc, "gated_inputs", "2");
        nb_genome_destroy(g16);
        nb_genome_destroy(g31);
    }
}
END_TEST

/* The vestibular sense (trial vestibular): 14 inputs (16 with the clock), the last three the waist's roll,
 * pitch and yaw, roll and yaw negated for the left network; the counts both ways; a trial refuses a genome
 * that does not match its setting, and runs one that does with the body's angles as inputs. */
START_TEST(test_vestibular_inputs)
{
    const double w = 3.0, ang[3] = {0.21, -0.13, 0.37}, sign_l[3] = {-1, 1, -1};
    nb_controller_scales sc = {1.0, 1.0, 1.0};
    nb_biped_sensors sen;
    double mem[4096], tg[NB_CTRL_COUNT];
    char msg[256];
    int clock = -1, vest = -1, n, j;
    ck_assert_int_eq(nb_controller_inputs_for(0, 0), 11);
    ck_assert_int_eq(nb_controller_inputs_for(1, 0), 13);
    ck_assert_int_eq(nb_controller_inputs_for(0, 1), 14);
    ck_assert_int_eq(nb_controller_inputs_for(1, 1), 16);
    ck_assert_int_eq(nb_controller_inputs_for(1, 1), NB_CONTROLLER_MAX_INPUTS);
    ck_assert_int_eq(nb_controller_inputs_for(2, 0), -1);
    ck_assert_int_eq(nb_controller_inputs_layout(14, &clock, &vest, msg, sizeof msg), NB_OK);
    ck_assert(clock == 0 && vest == 1);
    ck_assert_int_eq(nb_controller_inputs_layout(16, &clock, &vest, msg, sizeof msg), NB_OK);
    ck_assert(clock == 1 && vest == 1);
    ck_assert_int_eq(nb_controller_inputs_layout(13, &clock, &vest, msg, sizeof msg), NB_OK);
    ck_assert(clock == 1 && vest == 0);
    ck_assert_int_eq(nb_controller_inputs_layout(12, &clock, &vest, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "not 12") && clock == 1 && vest == 0, "%s", msg);
    memset(&sen, 0, sizeof sen);
    for (j = 0; j < 3; j++) sen.waist_angles[j] = ang[j];
    for (n = 14; n <= 16; n += 2)
        for (j = 0; j < 3; j++) {
            nb_genome *g = input_genome(w, n, n - NB_CONTROLLER_NUM_VESTIBULAR_INPUTS + j);
            nb_controller *c = NULL;
            nb_controller_state *st = NULL;
            ck_assert_msg(nb_controller_create(g, &c, msg, sizeof msg) == NB_OK, "%s", msg);
            ck_assert_int_eq(nb_controller_num_inputs(c), n);
            ck_assert_int_eq(nb_controller_state_init(c, &sc, mem, sizeof mem, &st, msg, sizeof msg), NB_OK);
            if (n == 16) ck_assert_int_eq(nb_controller_state_set_clock(st, 0.9, 0.07, msg, sizeof msg), NB_OK);
            else ck_assert_int_eq(nb_controller_state_set_clock(st, 0.9, 0.07, msg, sizeof msg), NB_ERR_INVALID_ARG);
            ck_assert_int_eq(nb_controller_step(st, &sen, tg, msg, sizeof msg), NB_OK);
            ck_assert_double_eq_tol(tg[NB_CTRL_HIP_R_SAGITTAL], sigma(w * ang[j]), 1e-14);
            ck_assert_double_eq_tol(tg[NB_CTRL_HIP_L_SAGITTAL], sigma(w * sign_l[j] * ang[j]), 1e-14);
            nb_controller_destroy(c);
            nb_genome_destroy(g);
        }
    {   /* a trial: the setting and the genome must agree */
        nb_genome *g11 = sine_genome(w, 11), *g14 = input_genome(w, 14, 12);   /* from the pitch */
        nb_morph m;
        nb_trial_config tc;
        nb_trial *t = NULL;
        int done = 0, k;
        ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
        nb_trial_config_default(&tc);
        tc.vestibular = 1;
        ck_assert_int_eq(nb_trial_create(g11, &m, &tc, 1.0, &t, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_msg(strstr(msg, "11 inputs") && strstr(msg, "vestibular 1") && strstr(msg, "need 14"), "%s", msg);
        ck_assert_ptr_null(t);
        ck_assert_msg(nb_trial_create(g14, &m, &tc, 1.0, &t, msg, sizeof msg) == NB_OK, "%s", msg);
        for (k = 0; k < 20 && !done; k++) {
            nb_biped_sensors s;
            ck_assert_int_eq(nb_biped_sensors_get(nb_trial_biped(t), &s, msg, sizeof msg), NB_OK);
            ck_assert_int_eq(nb_trial_tick(t, &done, msg, sizeof msg), NB_OK);
            nb_trial_targets(t, tg);
            ck_assert_double_eq_tol(tg[NB_CTRL_HIP_R_SAGITTAL], sigma(w * s.waist_angles[1]), 1e-14);
        }
        nb_trial_destroy(t);
        t = NULL;
        tc.vestibular = 0;
        ck_assert_int_eq(nb_trial_create(g14, &m, &tc, 1.0, &t, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_msg(strstr(msg, "14 inputs") && strstr(msg, "need 11"), "%s", msg);
        tc.vestibular = 2;
        nb_test_trial_config_refused(&tc, "vestibular", "2");
        nb_genome_destroy(g11);
        nb_genome_destroy(g14);
    }
}
END_TEST

/* Phase resetting (trial clock_reset, nb_controller_state_set_clock_reset): a right-foot strike restarts
 * the phase at 0, a left-foot strike at half a cycle; with it off the same contacts change nothing. */
START_TEST(test_clock_reset)
{
    const double w = 3.0, hz = 1.0 / (20 * 0.07), cyc = hz * 0.07;
    nb_genome *g = sine_genome(w, (NB_CONTROLLER_NUM_INPUTS + NB_CONTROLLER_NUM_CLOCK_INPUTS)), *g11 = sine_genome(w, NB_CONTROLLER_NUM_INPUTS);
    nb_controller *c = NULL, *c11 = NULL;
    nb_controller_scales sc = {1.0, 1.0, 1.0};
    double mem[2][4096], mem11[4096];
    nb_controller_state *st[2], *st11 = NULL;
    nb_biped_sensors sen;
    nb_trial_config tc;
    char msg[256];
    int k, on;
    memset(&sen, 0, sizeof sen);
    ck_assert_int_eq(nb_controller_create(g, &c, msg, sizeof msg), NB_OK);
    for (on = 0; on < 2; on++) {
        ck_assert_int_eq(nb_controller_state_init(c, &sc, mem[on], sizeof mem[on], &st[on], msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_controller_state_set_clock(st[on], hz, 0.07, msg, sizeof msg), NB_OK);
        ck_assert_msg(nb_controller_state_set_clock_reset(st[on], on, msg, sizeof msg) == NB_OK, "%s", msg);
    }
    for (k = 0; k < 30; k++) {
        double tg[2][NB_CTRL_COUNT], free_phase = fmod(k * cyc, 1.0), phase;
        /* both feet down, the right one up at ticks 5-7 (strike at 8), the left one up at 12-13 (strike at 14) */
        sen.contact[0] = (k >= 5 && k < 8) ? 1.0 : -1.0;
        sen.contact[1] = (k >= 12 && k < 14) ? 1.0 : -1.0;
        for (on = 0; on < 2; on++) ck_assert_int_eq(nb_controller_step(st[on], &sen, tg[on], msg, sizeof msg), NB_OK);
        phase = k < 8 ? free_phase : k < 14 ? fmod((k - 8) * cyc, 1.0) : fmod(0.5 + (k - 14) * cyc, 1.0);
        ck_assert_double_eq_tol(tg[0][NB_CTRL_HIP_R_SAGITTAL], sigma(w * sin(2 * M_PI * free_phase)), 1e-14);
        ck_assert_double_eq_tol(tg[1][NB_CTRL_HIP_R_SAGITTAL], sigma(w * sin(2 * M_PI * phase)), 1e-14);
    }
    /* a reset restores both feet down: a foot already down at the first step is no strike */
    nb_controller_state_reset(st[1]);
    {
        double tg[NB_CTRL_COUNT];
        sen.contact[0] = sen.contact[1] = -1.0;
        for (k = 0; k < 3; k++) {
            ck_assert_int_eq(nb_controller_step(st[1], &sen, tg, msg, sizeof msg), NB_OK);
            ck_assert_double_eq_tol(tg[NB_CTRL_HIP_R_SAGITTAL], sigma(w * sin(2 * M_PI * fmod(k * cyc, 1.0))), 1e-14);
        }
    }
    ck_assert_int_eq(nb_controller_state_set_clock_reset(st[1], 2, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "on = 2"), "%s", msg);
    ck_assert_int_eq(nb_controller_create(g11, &c11, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_state_init(c11, &sc, mem11, sizeof mem11, &st11, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_state_set_clock_reset(st11, 1, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "11 inputs"), "%s", msg);
    nb_trial_config_default(&tc);
    tc.clock_reset = 1;
    nb_test_trial_config_refused(&tc, "clock_reset = 1", "clock_hz");
    tc.clock_hz = 0.9;
    ck_assert_int_eq(nb_trial_config_validate(&tc, msg, sizeof msg), NB_OK);
    nb_controller_destroy(c);
    nb_controller_destroy(c11);
    nb_genome_destroy(g);
    nb_genome_destroy(g11);
}
END_TEST

START_TEST(test_gait_of_a_shuffler)
{
    nb_genome *g = NULL;
    nb_morph m;
    nb_trial_config tc;
    nb_trial *t;
    nb_gait *gait;
    nb_gait_metrics gm;
    char msg[256], *text = NULL, *json = NULL;
    double tg[NB_CTRL_COUNT];
    int done = 0;
    const char *path = "data/champions/v6/male-p50.json";
    ck_assert_msg(nb_genome_load(path, &g, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_file_read(path, &text, NULL, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_config_from_recorded_json(text, &tc, msg, sizeof msg), NB_OK);
    nb_free(text);
    tc.duration_s = 60;
    ck_assert_int_eq(nb_morph_from_name("male-p50", &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_create(g, &m, &tc, 0.0, &t, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_gait_create(900, &gait, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_gait_metrics_get(gait, &gm, msg, sizeof msg), NB_ERR_STATE);
    nb_trial_targets(t, tg);
    ck_assert_int_eq(nb_gait_add(gait, nb_trial_biped(t), tg, NULL, 0), NB_OK);
    while (!done) {
        ck_assert_int_eq(nb_trial_tick(t, &done, NULL, 0), NB_OK);
        nb_trial_targets(t, tg);
        ck_assert_int_eq(nb_gait_add(gait, nb_trial_biped(t), tg, NULL, 0), NB_OK);
    }
    ck_assert_int_eq(nb_gait_metrics_get(gait, &gm, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_gait_metrics_to_json(&gm, &json, msg, sizeof msg), NB_OK);
    printf("gait of %s: %s\n", path, json);
    ck_assert_ptr_nonnull(strstr(json, "\"cost_of_transport\":"));
    ck_assert_ptr_nonnull(strstr(json, "\"reversal_rate\":{\"spine_transverse\":"));
    nb_free(json);
    ck_assert_double_eq_tol(gm.duration_s, 33.2, 0.1);
    ck_assert_double_eq_tol(gm.distance_m, 6.9, 0.1);
    ck_assert_double_lt(gm.knee_peak_rad[0], 0.01);
    ck_assert_double_lt(gm.knee_peak_rad[1], 0.01);
    ck_assert_double_lt(gm.foot_lift_m[0], 0.02);
    ck_assert_double_gt(gm.cadence_per_min, 200);
    ck_assert_double_gt(gm.reversal_rate[NB_CTRL_HIP_R_CORONAL], 0.3);
    ck_assert_double_eq(gm.reversal_rate[NB_CTRL_KNEE_R], 0);
    ck_assert_double_gt(gm.cost_of_transport, 1);
    ck_assert_double_gt(gm.double_support, 0.3);
    ck_assert_double_gt(gm.ground_travel[0], 0.2);
    ck_assert_int_gt(gm.strikes[0], 50);
    /* full: a sample more is refused, and a NaN target always */
    tg[0] = NAN;
    ck_assert_int_eq(nb_gait_add(gait, nb_trial_biped(t), tg, NULL, 0), NB_ERR_INVALID_ARG);
    tg[0] = 0.5;
    while (nb_gait_samples(gait) < 900) ck_assert_int_eq(nb_gait_add(gait, nb_trial_biped(t), tg, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_gait_add(gait, nb_trial_biped(t), tg, NULL, 0), NB_ERR_BUFFER);
    nb_gait_clear(gait);
    ck_assert_int_eq(nb_gait_samples(gait), 0);
    nb_gait_destroy(gait);
    ck_assert_int_eq(nb_gait_create(0, &gait, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(gait);
    nb_trial_destroy(t);
    nb_genome_destroy(g);
}
END_TEST

/* The joints' pivots in a 10 s walk of each shipped v6 champion on its own physics (v1): the largest
 * separation stays under 5 mm (measured 3.3-4.2 mm; the 1 mm the physics issue asks for is not met by
 * either physics: see bench/README.md). */
START_TEST(test_walk_joint_separation)
{
    static const char *const names[] = {"female-p50", "male-p50", "female-p5", "male-p95"};
    char path[256], msg[256], *text = NULL;
    nb_genome *g = NULL;
    nb_morph m;
    nb_trial_config tc;
    nb_trial *t;
    double gap = 0;
    int done = 0;
    snprintf(path, sizeof path, "data/champions/v6/%s.json", names[_i]);
    ck_assert_msg(nb_genome_load(path, &g, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_file_read(path, &text, NULL, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_config_from_recorded_json(text, &tc, msg, sizeof msg), NB_OK);
    nb_free(text);
    tc.duration_s = 10;
    ck_assert_int_eq(nb_morph_from_name(names[_i], &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_create(g, &m, &tc, 0.0, &t, msg, sizeof msg), NB_OK);
    while (!done) {
        ck_assert_int_eq(nb_trial_tick(t, &done, NULL, 0), NB_OK);
        if (nb_biped_joint_gap(nb_trial_biped(t)) > gap) gap = nb_biped_joint_gap(nb_trial_biped(t));
    }
    printf("%s: largest joint separation in a 10 s walk %.2f mm\n", path, 1e3 * gap);
    ck_assert_double_lt(gap, 0.005);
    nb_trial_destroy(t);
    nb_genome_destroy(g);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("actuation");
    TCase *tc = tcase_create("actuation");
    SRunner *sr;
    int failed;
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_step_response);
    tcase_add_test(tc, test_square_wave_attenuated);
    tcase_add_test(tc, test_filter_settings);
    tcase_add_test(tc, test_clock_inputs);
    tcase_add_test(tc, test_clock_trial);
    tcase_add_test(tc, test_clock_reset);
    tcase_add_test(tc, test_vestibular_inputs);
    tcase_add_test(tc, test_gated_inputs);
    tcase_add_test(tc, test_gait_of_a_shuffler);
    tcase_add_loop_test(tc, test_walk_joint_separation, 0, 4);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? 1 : 0;
}
