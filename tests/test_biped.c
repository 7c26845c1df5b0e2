/* The Bullet biped through its C ABI: standing, falling, joint limits, sensors, harness, contacts,
 * determinism (runs and threads), no allocation while stepping, bad input. */
#include "neatbiped/biped.h"
#include "support/alloc_count.h"
#include "../lib/biped/biped_test.h"
#include "nb_rng.h"

#include <check.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

static nb_biped *make(const char *name, const nb_biped_config *cfg)
{
    nb_morph m;
    nb_biped *b = NULL;
    char msg[256];
    ck_assert_msg(nb_morph_from_name(name, &m, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_msg(nb_biped_create(&m, cfg, &b, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_ptr_nonnull(b);
    return b;
}

static long steps_for(const nb_biped *b, double secs)
{
    return (long)(secs / nb_biped_dt(b) + 0.5);
}

static void step_ok(nb_biped *b)
{
    char msg[256];
    nb_status st = nb_biped_step(b, msg, sizeof msg);
    ck_assert_msg(st == NB_OK, "t=%.3f: %s", nb_biped_time(b), msg);
}

START_TEST(config_default)
{
    nb_biped_config c;
    nb_biped *b;
    nb_body_spec sp;
    nb_morph m;
    char msg[256];
    nb_biped_config_default_v1(&c);   /* physics v1: what files without the v2 fields ran with */
    ck_assert_double_eq_tol(c.dt * 17, 0.07, 1e-15);
    ck_assert_int_eq(c.solver_iterations, 10);
    ck_assert_double_eq(c.joint_erp, 0.2);
    ck_assert_double_eq(c.warmstart, 0.85);
    ck_assert_int_eq(c.split_impulse, 1);
    nb_biped_config_default(&c);      /* physics v2, the default */
    ck_assert_double_eq_tol(c.dt * 10, 0.07, 1e-15);
    ck_assert_int_eq(c.solver_iterations, 8);
    ck_assert_double_eq(c.joint_erp, 0.8);
    ck_assert_double_eq(c.warmstart, 0.85);
    ck_assert_int_eq(c.split_impulse, 1);
    ck_assert_double_eq(c.torque_scale, 1.0);
    b = make("male-p50", &c);
    ck_assert_double_eq(nb_biped_dt(b), c.dt);
    ck_assert_double_eq(nb_biped_time(b), 0.0);
    ck_assert_int_eq(nb_biped_spec(b, &sp, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_morph_from_name("male-p50", &m, msg, sizeof msg), NB_OK);
    {
        nb_body_spec sp2;
        ck_assert_int_eq(nb_body_spec_from_morph(&m, &sp2, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(memcmp(&sp, &sp2, sizeof sp), 0);
    }
    nb_biped_destroy(b);
    nb_biped_destroy(NULL);
}
END_TEST

/* The standing pose built: segment lengths stack up, total mass = the spec's. */
START_TEST(standing_geometry)
{
    nb_biped *b = make("female-p50", NULL);
    nb_body_spec sp;
    double p[3], q[4], com[3], vel[3], a[NB_DOF_COUNT], sum = 0, sumz = 0;
    int s, d;
    nb_biped_spec(b, &sp, NULL, 0);
    for (s = 0; s < NB_SEG_COUNT; s++) {
        ck_assert_int_eq(nb_biped_segment_pose(b, (nb_segment)s, p, q, NULL, 0), NB_OK);
        ck_assert_double_eq_tol(q[3], 1.0, 1e-12);
        sum += sp.seg_mass[s];
        sumz += sp.seg_mass[s] * p[2];
    }
    nb_biped_segment_pose(b, NB_SEG_TRUNK, p, q, NULL, 0);
    ck_assert_double_eq_tol(p[2] + sp.seg_size[NB_SEG_TRUNK][2] / 2, 0.001 + sp.stature, 1e-9);
    nb_biped_segment_pose(b, NB_SEG_FOOT_L, p, q, NULL, 0);
    ck_assert_double_eq_tol(p[2], 0.001 + sp.seg_size[NB_SEG_FOOT_L][2] / 2, 1e-12);
    ck_assert_double_eq_tol(p[1], sp.hip_offset, 1e-12);
    nb_biped_segment_pose(b, NB_SEG_THIGH_R, p, q, NULL, 0);
    ck_assert_double_eq_tol(p[1], -sp.hip_offset, 1e-12);
    ck_assert_double_eq_tol(sum, sp.total_mass, 1e-12);
    ck_assert_int_eq(nb_biped_com(b, com, vel, NULL, 0), NB_OK);
    ck_assert_double_eq_tol(com[2], sumz / sum, 1e-12);
    ck_assert_double_eq_tol(vel[0], 0, 1e-15);
    ck_assert_int_eq(nb_biped_joint_angles(b, a, NULL, 0), NB_OK);
    for (d = 0; d < NB_DOF_COUNT; d++) ck_assert_double_eq_tol(a[d], 0, 1e-12);
    nb_biped_destroy(b);
}
END_TEST

static void stand_for(const char *name, double secs)
{
    nb_biped *b = make(name, NULL);
    nb_biped_sensors s;
    double z0, zmin = 1e9, zmax = -1e9, gapmax = 0;
    long i, n = steps_for(b, secs);
    nb_biped_sensors_get(b, &s, NULL, 0);
    z0 = s.waist_height;
    for (i = 0; i < n; i++) {
        step_ok(b);
        nb_biped_sensors_get(b, &s, NULL, 0);
        if (s.waist_height < zmin) zmin = s.waist_height;
        if (s.waist_height > zmax) zmax = s.waist_height;
        if (nb_biped_joint_gap(b) > gapmax) gapmax = nb_biped_joint_gap(b);
    }
    ck_assert_double_ge(nb_biped_time(b), secs - 1e-9);
    ck_assert_msg(zmin > 0.95 * z0 && zmax < 1.05 * z0, "%s: waist %.4f..%.4f, start %.4f", name, zmin, zmax, z0);
    ck_assert_msg(gapmax < 0.01, "%s: joint gap %.4f m", name, gapmax);
    ck_assert_double_eq(s.contact[0], -1.0);
    ck_assert_double_eq(s.contact[1], -1.0);
    nb_biped_destroy(b);
}

START_TEST(stands_10s)
{
    static const char *names[] = {"male-p50", "female-p50", "female-p5", "male-p95", "male-h5-w95-b95", "female-h95-w5-b5"};
    stand_for(names[_i], 10.0);
}
END_TEST

START_TEST(falls_without_torque)
{
    nb_biped_config c;
    nb_biped *b;
    nb_biped_sensors s;
    double z0;
    long i, n, fell = -1;
    nb_biped_config_default(&c);
    c.torque_scale = 0;
    b = make("male-p50", &c);
    nb_biped_sensors_get(b, &s, NULL, 0);
    z0 = s.waist_height;
    n = steps_for(b, 5.0);
    for (i = 0; i < n && fell < 0; i++) {
        step_ok(b);
        nb_biped_sensors_get(b, &s, NULL, 0);
        if (s.waist_height < 0.5 * z0) fell = i;
    }
    ck_assert_msg(fell > 0, "a limp biped did not fall in 5 s (waist %.3f of %.3f)", s.waist_height, z0);
    ck_assert_msg(fell * nb_biped_dt(b) > 0.2, "fell implausibly fast: %ld steps", fell);
    nb_biped_destroy(b);
}
END_TEST

/* Every joint driven to its extremes (harness on so the body stays up): angles stay within range. */
/* Every joint slammed into its stops at full torque, under the harness. Bullet's limits act once a
 * joint has reached its stop, so the overshoot grows with the step: at most 0.04 rad with physics
 * v1 (4.1 ms), 0.12 rad with v2 (7 ms; spine sagittal, driving the 30 kg trunk), measured. */
START_TEST(joint_limits_hold)
{
    nb_biped_config c;
    nb_biped *b;
    nb_body_spec sp;
    double a[NB_DOF_COUNT], over = 0;
    int phase, d, worst = -1;
    long i;
    const double tol = _i == 0 ? 0.05 : 0.15;
    if (_i == 0) nb_biped_config_default_v1(&c);
    else nb_biped_config_default(&c);
    b = make("male-p50", &c);
    nb_biped_spec(b, &sp, NULL, 0);
    ck_assert_int_eq(nb_biped_set_harness(b, 1.0, NULL, 0), NB_OK);
    for (phase = 0; phase < 4; phase++) {
        double u[NB_CTRL_COUNT];
        for (d = 0; d < NB_CTRL_COUNT; d++) u[d] = (phase & 1) ? 1.0 : 0.0;
        ck_assert_int_eq(nb_biped_set_targets(b, u, NULL, 0), NB_OK);
        for (d = 0; d < NB_DOF_COUNT; d++) {
            if (d == NB_DOF_HIP_R_CORONAL || d == NB_DOF_HIP_R_SAGITTAL || d == NB_DOF_KNEE_R || d == NB_DOF_SPINE_TRANSVERSE ||
                d == NB_DOF_HIP_L_CORONAL || d == NB_DOF_HIP_L_SAGITTAL || d == NB_DOF_KNEE_L)
                continue;
            /* beyond the range: the target is clamped to it */
            ck_assert_int_eq(nb_biped_set_dof_target(b, (nb_dof)d, (phase & 2) ? 10.0 : -10.0, NULL, 0), NB_OK);
        }
        for (i = 0; i < steps_for(b, 1.5); i++) {
            step_ok(b);
            nb_biped_joint_angles(b, a, NULL, 0);
            for (d = 0; d < NB_DOF_COUNT; d++) {
                double o = a[d] < sp.dof_range[d][0] ? sp.dof_range[d][0] - a[d]
                         : a[d] > sp.dof_range[d][1] ? a[d] - sp.dof_range[d][1] : 0;
                if (o > over) { over = o; worst = d; }
            }
        }
        /* the controlled joints reached (near) their extreme */
        if (phase & 1) ck_assert_double_gt(a[NB_DOF_KNEE_R], sp.dof_range[NB_DOF_KNEE_R][1] - 0.15);
        else ck_assert_double_lt(a[NB_DOF_KNEE_L], 0.05);
    }
    ck_assert_msg(over < tol, "joint %s went %.4f rad outside its range", nb_dof_name((nb_dof)worst), over);
    nb_biped_destroy(b);
}
END_TEST

START_TEST(targets_map)
{
    nb_biped *b = make("female-p50", NULL);
    nb_body_spec sp;
    double t[NB_DOF_COUNT];
    double u[NB_CTRL_COUNT] = {0.1, 0.9, 0.5, 0.0, 1.0, 0.3, 0.7};
    double bad[NB_CTRL_COUNT] = {0.5, 0.5, NAN, 0.5, 0.5, 0.5, 0.5};
    nb_biped_spec(b, &sp, NULL, 0);
    ck_assert_int_eq(nb_biped_dof_targets(b, t, NULL, 0), NB_OK);
    ck_assert_double_eq(t[NB_DOF_KNEE_R], 0.0);
    ck_assert_int_eq(nb_biped_set_targets(b, u, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_biped_dof_targets(b, t, NULL, 0), NB_OK);
    ck_assert_double_eq_tol(t[NB_DOF_SPINE_TRANSVERSE], sp.dof_range[NB_DOF_SPINE_TRANSVERSE][0], 1e-12);
    ck_assert_double_eq_tol(t[NB_DOF_HIP_R_CORONAL], sp.dof_range[NB_DOF_HIP_R_CORONAL][1], 1e-12);
    ck_assert_double_eq_tol(t[NB_DOF_HIP_R_SAGITTAL], 0.0, 1e-12);
    ck_assert_double_eq_tol(t[NB_DOF_KNEE_R], 0.0, 1e-12);
    ck_assert_double_eq_tol(t[NB_DOF_HIP_L_CORONAL], 3.14159265358979323846 / 24, 1e-12);
    ck_assert_double_eq_tol(t[NB_DOF_HIP_L_SAGITTAL], -3.14159265358979323846 / 16 * 0.5, 1e-12);
    ck_assert_double_eq_tol(t[NB_DOF_KNEE_L], 0.75 * 3 * 3.14159265358979323846 / 4, 1e-12);
    /* NaN refused, nothing changed */
    ck_assert_int_eq(nb_biped_set_targets(b, bad, NULL, 0), NB_ERR_INVALID_ARG);
    {
        double t2[NB_DOF_COUNT];
        nb_biped_dof_targets(b, t2, NULL, 0);
        ck_assert_int_eq(memcmp(t, t2, sizeof t), 0);
    }
    ck_assert_int_eq(nb_biped_set_targets(b, NULL, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_biped_set_targets(NULL, u, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_KNEE_R, NAN, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_biped_set_dof_target(b, (nb_dof)15, 0, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_biped_set_harness(b, -0.01, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_biped_set_harness(b, 1.01, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_biped_set_harness(b, NAN, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_biped_set_harness(b, 0.5, NULL, 0), NB_OK);
    nb_biped_destroy(b);
}
END_TEST

/* Random controller outputs every 0.07 s for 8 s, no harness: every sensor stays in range. */
START_TEST(sensors_in_range)
{
    nb_biped *b = make("male-p50", NULL);
    nb_rng r;
    nb_biped_sensors s;
    long i, n = steps_for(b, 8.0);
    int k, contacts_seen[2] = {0, 0}, airborne_seen = 0;
    static const nb_dof kDof[NB_CTRL_COUNT] = {NB_DOF_SPINE_TRANSVERSE, NB_DOF_HIP_R_CORONAL, NB_DOF_HIP_R_SAGITTAL,
                                               NB_DOF_KNEE_R, NB_DOF_HIP_L_CORONAL, NB_DOF_HIP_L_SAGITTAL,
                                               NB_DOF_KNEE_L};
    double ang[NB_DOF_COUNT];
    nb_body_spec spec;
    ck_assert_int_eq(nb_biped_spec(b, &spec, NULL, 0), NB_OK);
    nb_rng_seed(&r, 42 + (uint64_t)_i, 0);
    for (i = 0; i < n; i++) {
        if (i % 17 == 0) {
            double u[NB_CTRL_COUNT];
            for (k = 0; k < NB_CTRL_COUNT; k++) u[k] = nb_rng_uniform(&r);
            ck_assert_int_eq(nb_biped_set_targets(b, u, NULL, 0), NB_OK);
        }
        step_ok(b);
        ck_assert_int_eq(nb_biped_sensors_get(b, &s, NULL, 0), NB_OK);
        /* each joint sensor is its measured angle scaled over its range (clamped), and the
         * angle itself never strays far past the range (the limits hold) */
        ck_assert_int_eq(nb_biped_joint_angles(b, ang, NULL, 0), NB_OK);
        for (k = 0; k < NB_CTRL_COUNT; k++) {
            const double *rg = spec.dof_range[kDof[k]];
            double a = ang[kDof[k]], v = 2 * (a - rg[0]) / (rg[1] - rg[0]) - 1;
            v = v < -1 ? -1 : v > 1 ? 1 : v;
            ck_assert_msg(fabs(s.joint[k] - v) < 1e-12, "joint %d: sensor %g, angle %g scales to %g", k, s.joint[k], a, v);
            ck_assert_msg(a > rg[0] - 0.2 && a < rg[1] + 0.2, "joint %d at %g, range [%g, %g]", k, a, rg[0], rg[1]);
        }
        for (k = 0; k < 2; k++) {
            /* contact: -1 exactly when the foot is among the segments on the ground */
            unsigned foot = 1u << (k ? NB_SEG_FOOT_L : NB_SEG_FOOT_R);
            ck_assert(s.contact[k] == ((nb_biped_ground_mask(b) & foot) ? -1.0 : 1.0));
            if (s.contact[k] < 0) contacts_seen[k]++; else airborne_seen++;
            ck_assert(isfinite(s.foot_offset[k][0]) && fabs(s.foot_offset[k][0]) < 2.0);
            ck_assert(isfinite(s.foot_offset[k][1]) && fabs(s.foot_offset[k][1]) < 2.0);
        }
        ck_assert(isfinite(s.waist_height) && s.waist_height > 0 && s.waist_height < 1.5);
        ck_assert(isfinite(s.com_vel[0]) && fabs(s.com_vel[0]) < 10.0);
        ck_assert(isfinite(s.com_vel[1]) && fabs(s.com_vel[1]) < 10.0);
    }
    ck_assert_int_gt(contacts_seen[0] + contacts_seen[1], 0);
    ck_assert_int_gt(airborne_seen, 0);
    nb_biped_destroy(b);
}
END_TEST

/* Lifting the right foot (knee flexed, harness on) is seen by the contact sensor; the left stays down. */
START_TEST(contact_sensor)
{
    nb_biped *b = make("male-p50", NULL);
    nb_biped_sensors s;
    int c[2];
    long i;
    nb_biped_set_harness(b, 1.0, NULL, 0);
    for (i = 0; i < 50; i++) step_ok(b);
    nb_biped_sensors_get(b, &s, NULL, 0);
    ck_assert_double_eq(s.contact[0], -1.0);
    ck_assert_double_eq(s.contact[1], -1.0);
    nb_biped_set_dof_target(b, NB_DOF_KNEE_R, 1.2, NULL, 0);
    for (i = 0; i < steps_for(b, 0.6); i++) step_ok(b);
    nb_biped_sensors_get(b, &s, NULL, 0);
    nb_biped_contacts(b, c, NULL, 0);
    ck_assert_double_eq(s.contact[0], 1.0);
    ck_assert_double_eq(s.contact[1], -1.0);
    ck_assert_int_eq(c[0], 0);
    ck_assert_int_eq(c[1], 1);
    /* the lifted right foot is to the right of (and behind) the CoM */
    ck_assert_double_lt(s.foot_offset[0][1], -0.03);
    ck_assert_double_gt(s.foot_offset[1][1], 0.03);
    ck_assert_double_lt(s.foot_offset[0][0], s.foot_offset[1][0] - 0.05);
    nb_biped_destroy(b);
}
END_TEST

/* Harness: pulls the CoM forward toward v_d and, with full weight support, holds a limp body up.
 * With the default partial support (half the body weight) a limp body is NOT carried: the legs
 * must bear the rest. */
START_TEST(harness_supports)
{
    nb_biped_config c;
    nb_biped *b;
    nb_biped_sensors s;
    double z0;
    long i;
    nb_biped_config_default(&c);
    ck_assert_double_eq(c.harness_weight_support, 0.5);
    c.torque_scale = 0;
    c.harness_weight_support = 1.5;
    b = make("male-p50", &c);
    nb_biped_sensors_get(b, &s, NULL, 0);
    z0 = s.waist_height;
    ck_assert_int_eq(nb_biped_set_harness(b, 1.0, NULL, 0), NB_OK);
    for (i = 0; i < steps_for(b, 3.0); i++) step_ok(b);
    nb_biped_sensors_get(b, &s, NULL, 0);
    ck_assert_msg(s.waist_height > 0.8 * z0, "harnessed limp body sank to %.3f of %.3f", s.waist_height, z0);
    ck_assert_double_gt(s.com_vel[0], 0.05);
    nb_biped_destroy(b);
    c.harness_weight_support = 0.5;   /* the default: half the weight at most */
    b = make("male-p50", &c);
    ck_assert_int_eq(nb_biped_set_harness(b, 1.0, NULL, 0), NB_OK);
    for (i = 0; i < steps_for(b, 3.0); i++) step_ok(b);
    nb_biped_sensors_get(b, &s, NULL, 0);
    ck_assert_msg(s.waist_height < 0.7 * z0, "a limp body hung in partial support at %.3f of %.3f", s.waist_height, z0);
    nb_biped_destroy(b);
    c.harness_weight_support = -1;
    ck_assert_int_eq(nb_biped_config_validate(&c, NULL, 0), NB_ERR_INVALID_ARG);
}
END_TEST

static uint64_t random_run(const char *name, uint64_t seed, double secs, double hs)
{
    nb_biped *b = make(name, NULL);
    nb_rng r;
    long i, n = steps_for(b, secs);
    uint64_t h;
    nb_rng_seed(&r, seed, 1);
    nb_biped_set_harness(b, hs, NULL, 0);
    for (i = 0; i < n; i++) {
        if (i % 17 == 0) {
            double u[NB_CTRL_COUNT];
            int k;
            for (k = 0; k < NB_CTRL_COUNT; k++) u[k] = nb_rng_uniform(&r);
            nb_biped_set_targets(b, u, NULL, 0);
        }
        if (nb_biped_step(b, NULL, 0) != NB_OK) break;
    }
    h = nb_biped_state_hash(b);
    nb_biped_destroy(b);
    return h;
}

START_TEST(deterministic_runs)
{
    uint64_t a = random_run("male-p50", 7, 3.0, 0.5);
    uint64_t b = random_run("male-p50", 7, 3.0, 0.5);
    uint64_t c = random_run("male-p50", 8, 3.0, 0.5);
    uint64_t d = random_run("female-p50", 7, 3.0, 0.5);
    ck_assert_uint_eq(a, b);
    ck_assert_uint_ne(a, c);
    ck_assert_uint_ne(a, d);
}
END_TEST

struct job { uint64_t seed; uint64_t hash; };

static void *thread_run(void *p)
{
    struct job *j = p;
    j->hash = random_run("female-p50", j->seed, 3.0, 0.3);
    return NULL;
}

START_TEST(deterministic_threads)
{
    struct job j[2] = {{11, 0}, {11, 0}};
    pthread_t t[2];
    uint64_t serial = random_run("female-p50", 11, 3.0, 0.3);
    ck_assert_int_eq(pthread_create(&t[0], NULL, thread_run, &j[0]), 0);
    ck_assert_int_eq(pthread_create(&t[1], NULL, thread_run, &j[1]), 0);
    pthread_join(t[0], NULL);
    pthread_join(t[1], NULL);
    ck_assert_uint_eq(j[0].hash, serial);
    ck_assert_uint_eq(j[1].hash, serial);
}
END_TEST

/* nb_biped_step allocates nothing after the first control tick (steps 17..2017), counting both the
 * library's own malloc calls (--wrap) and Bullet's btAlignedAlloc calls (custom hook); the second
 * half runs without the harness and with full-range targets, so the body falls and touches the
 * ground with new segments (new contacts must not grow Bullet's solver arrays either). */
START_TEST(step_no_alloc)
{
    nb_biped *b;
    long i, a0, b0;
    nb_rng r;
    nb_status bad = NB_OK;
    nb_biped_test_count_bullet_allocs();
    b = make("male-p50", NULL);
    nb_rng_seed(&r, 3, 0);
    nb_biped_set_harness(b, 0.8, NULL, 0);
    for (i = 0; i < 17; i++) step_ok(b);
    a0 = nb_test_alloc_count();
    b0 = nb_biped_test_bullet_allocs();
    /* no ck_assert inside the loop: Check's own bookkeeping allocates */
    for (i = 0; i < 2000 && bad == NB_OK; i++) {
        nb_biped_sensors s;
        if (i == 1000) nb_biped_set_harness(b, 0.0, NULL, 0);
        if (i % 17 == 0) {
            double u[NB_CTRL_COUNT];
            int k;
            for (k = 0; k < NB_CTRL_COUNT; k++)
                u[k] = i < 1000 ? 0.3 + 0.4 * nb_rng_uniform(&r) : nb_rng_uniform(&r);
            nb_biped_set_targets(b, u, NULL, 0);
        }
        bad = nb_biped_step(b, NULL, 0);
        nb_biped_sensors_get(b, &s, NULL, 0);
        (void)nb_biped_state_hash(b);
    }
    a0 = nb_test_alloc_count() - a0;
    b0 = nb_biped_test_bullet_allocs() - b0;
    ck_assert_int_eq(bad, NB_OK);
    ck_assert_msg(a0 == 0 && b0 == 0, "%ld allocations (%ld by Bullet) in 2000 steps", a0, b0);
    ck_assert_int_gt(nb_biped_test_bullet_allocs(), 0); /* the hook does count */
    nb_biped_destroy(b);
}
END_TEST

START_TEST(bad_input)
{
    nb_morph m;
    nb_biped_config c;
    nb_biped *b = (nb_biped *)&m;
    char msg[256];
    ck_assert_int_eq(nb_morph_from_name("male-p50", &m, msg, sizeof msg), NB_OK);
    nb_biped_config_default(&c);
    c.dt = NAN;
    ck_assert_int_eq(nb_biped_create(&m, &c, &b, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(b);
    ck_assert_ptr_nonnull(strstr(msg, "dt"));
    nb_biped_config_default(&c);
    c.solver_iterations = 0;
    ck_assert_int_eq(nb_biped_create(&m, &c, &b, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "solver_iterations"));
    nb_biped_config_default(&c);
    c.torque_scale = -1;
    ck_assert_int_eq(nb_biped_create(&m, &c, &b, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "torque_scale"));
    m.height_m = -1.75;
    ck_assert_int_eq(nb_biped_create(&m, NULL, &b, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "height_m"));
    m.height_m = NAN;
    ck_assert_int_eq(nb_biped_create(&m, NULL, &b, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_biped_create(NULL, NULL, &b, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_biped_step(NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_biped_sensors_get(NULL, NULL, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_biped_segment_pose(NULL, NB_SEG_TRUNK, NULL, NULL, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_uint_eq(nb_biped_state_hash(NULL), 0);
}
END_TEST

/* Out of memory in nb_biped_create (the library's own allocation) is reported and leaks nothing. */
START_TEST(create_oom)
{
    nb_morph m;
    nb_biped *b = (nb_biped *)&m;
    char msg[256];
    nb_status st;
    ck_assert_int_eq(nb_morph_from_name("male-p50", &m, msg, sizeof msg), NB_OK);
    nb_test_alloc_fail_after(1);
    st = nb_biped_create(&m, NULL, &b, msg, sizeof msg);
    nb_test_alloc_fail_after(0);
    ck_assert_int_eq(st, NB_ERR_NOMEM);
    ck_assert_ptr_null(b);
    ck_assert_ptr_nonnull(strstr(msg, "memory"));
}
END_TEST

/* A servo far too stiff for the step size is not hidden: the divergence is reported with a message. */
START_TEST(instability_reported)
{
    nb_biped_config c;
    nb_biped *b;
    char msg[256] = "";
    long i;
    nb_status st = NB_OK;
    nb_biped_config_default(&c);
    c.torque_scale = 100; /* 100x the body's torque limits */
    c.pd_gain = 1000;
    c.max_servo_speed = 1000;
    c.dt = 0.02;
    c.solver_iterations = 1;
    b = make("female-p5", &c);
    for (i = 0; i < 2000 && st == NB_OK; i++) {
        double u[NB_CTRL_COUNT];
        int k;
        for (k = 0; k < NB_CTRL_COUNT; k++) u[k] = (i / 3) % 2 ? 1.0 : 0.0;
        nb_biped_set_targets(b, u, NULL, 0);
        st = nb_biped_step(b, msg, sizeof msg);
    }
    ck_assert_int_eq(st, NB_ERR_UNSTABLE);
    ck_assert_msg(strstr(msg, "t=") != NULL && strstr(msg, "joint") != NULL, "message: %s", msg);
    /* a diverged world is not stepped again: time stands still, and it still reads and destroys */
    {
        double t = nb_biped_time(b);
        nb_biped_sensors sn;
        ck_assert_int_eq(nb_biped_step(b, msg, sizeof msg), NB_ERR_STATE);
        ck_assert_msg(strstr(msg, "destroy") != NULL, "message: %s", msg);
        ck_assert_double_eq(nb_biped_time(b), t);
        ck_assert_int_eq(nb_biped_sensors_get(b, &sn, NULL, 0), NB_OK);
    }
    nb_biped_destroy(b);
}
END_TEST


/* ---- fidelity of the physics (v1 and v2) ---------------------------------------------------- */

static void physics_of(int i, nb_biped_config *c)
{
    if (i == 0) nb_biped_config_default_v1(c);
    else nb_biped_config_default(c);
    if (i == 2) c->contact_multipoint = 1;   /* v2 with every contact point at once */
}

/* A passive pendulum: the waist pinned 5 cm up, the right hip's sagittal servo off after a 0.1 rad
 * start, knee and ankle held by their servos (a rigid leg swinging about the hip; a servo that holds
 * its joint still does no work), no damping. The leg's energy stays within 8 % of its swing energy
 * over 10 s (measured: 2.8 % with v1, 4.6 % with v2: the solver's position correction, not a drift). */
START_TEST(pendulum_conserves_energy)
{
    nb_biped_config c;
    nb_biped *b;
    nb_body_spec sp;
    double e0, emin, emax, swing, a[NB_DOF_COUNT], amin = 9, amax = -9;
    const unsigned leg = (1u << NB_SEG_THIGH_R) | (1u << NB_SEG_SHANK_R) | (1u << NB_SEG_FOOT_R);
    long i, n;
    physics_of(_i, &c);
    c.angular_damping = 0;
    b = make("male-p50", &c);
    nb_biped_spec(b, &sp, NULL, 0);
    nb_biped_test_lift(b, 0.05);
    nb_biped_test_pin(b, NB_SEG_WAIST);
    ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_HIP_R_SAGITTAL, 0.10, NULL, 0), NB_OK);
    for (i = 0; i < steps_for(b, 1.0); i++) step_ok(b);
    nb_biped_test_free_dof(b, NB_DOF_HIP_R_SAGITTAL);
    e0 = emin = emax = nb_biped_test_energy(b, leg);
    n = steps_for(b, 10.0);
    for (i = 0; i < n; i++) {
        double e;
        step_ok(b);
        e = nb_biped_test_energy(b, leg);
        if (e < emin) emin = e;
        if (e > emax) emax = e;
        nb_biped_joint_angles(b, a, NULL, 0);
        if (a[NB_DOF_HIP_R_SAGITTAL] < amin) amin = a[NB_DOF_HIP_R_SAGITTAL];
        if (a[NB_DOF_HIP_R_SAGITTAL] > amax) amax = a[NB_DOF_HIP_R_SAGITTAL];
    }
    swing = (sp.seg_mass[NB_SEG_THIGH_R] + sp.seg_mass[NB_SEG_SHANK_R] + sp.seg_mass[NB_SEG_FOOT_R]) * 9.81 *
            0.5 * sp.leg_length * (1 - cos(0.10));
    printf("pendulum (physics v%d): swing %.3f..%.3f rad, energy %.4f..%.4f J (start %.4f), %.1f %% of the swing's %.3f J\n",
           _i + 1, amin, amax, emin, emax, e0, 100 * (emax - emin) / swing, swing);
    ck_assert_msg(amax > 0.09 && amin < -0.09, "the leg did not swing: %.3f..%.3f rad", amin, amax);
    ck_assert_msg(amax < sp.dof_range[NB_DOF_HIP_R_SAGITTAL][1] && amin > sp.dof_range[NB_DOF_HIP_R_SAGITTAL][0],
                  "the swing reached a joint limit");
    ck_assert_msg(emax - emin < 0.08 * swing, "energy varied by %.4f J, %.1f %% of the swing", emax - emin,
                  100 * (emax - emin) / swing);
    nb_biped_destroy(b);
}
END_TEST

/* Dropped from 5 cm, the body lands on its feet and comes to rest standing, its soles less than 5 mm
 * into the ground at rest (the last second). At impact a sole dips deeper (measured 1.8 mm with v1,
 * 10.7 mm with v2, 2.6 mm with v2 and contact_multipoint: a foot landing on an edge gets one contact
 * point per step unless contact_multipoint is on); bounded at 12 mm, 5 mm with multipoint. */
START_TEST(drop_lands_on_feet)
{
    nb_biped_config c;
    nb_biped *b;
    nb_body_spec sp;
    nb_biped_sensors s;
    double z0, sink = 0, rest_sink = 0, p[3];
    int side, contacts[2];
    long i, n;
    physics_of(_i, &c);
    b = make("female-p50", &c);
    nb_biped_spec(b, &sp, NULL, 0);
    nb_biped_sensors_get(b, &s, NULL, 0);
    z0 = s.waist_height;
    nb_biped_test_lift(b, 0.05);
    n = steps_for(b, 3.0);
    for (i = 0; i < n; i++) {
        step_ok(b);
        for (side = 0; side < 2; side++) {
            double half = 0.5 * sp.seg_size[NB_SEG_FOOT_R][2];
            nb_biped_segment_pose(b, side ? NB_SEG_FOOT_L : NB_SEG_FOOT_R, p, NULL, NULL, 0);
            if (half - p[2] > sink) sink = half - p[2];
            if (i >= n - steps_for(b, 1.0) && half - p[2] > rest_sink) rest_sink = half - p[2];
        }
    }
    nb_biped_sensors_get(b, &s, NULL, 0);
    nb_biped_contacts(b, contacts, NULL, 0);
    printf("drop (physics v%d%s): rest waist %.4f m (standing %.4f), soles at most %.2f mm into the ground at rest, "
           "%.2f mm at impact\n", _i ? 2 : 1, _i == 2 ? " + contact_multipoint" : "", s.waist_height, z0, 1e3 * rest_sink,
           1e3 * sink);
    ck_assert(contacts[0] && contacts[1]);
    ck_assert_uint_eq(nb_biped_ground_mask(b), (1u << NB_SEG_FOOT_R) | (1u << NB_SEG_FOOT_L));
    ck_assert_msg(fabs(s.waist_height - z0) < 0.01, "waist at %.4f, standing %.4f", s.waist_height, z0);
    ck_assert_msg(rest_sink < 0.005, "a sole rests %.2f mm into the ground", 1e3 * rest_sink);
    ck_assert_msg(sink < (_i == 1 ? 0.012 : 0.005), "a sole sank %.2f mm at impact", 1e3 * sink);
    nb_biped_destroy(b);
}
END_TEST

/* Standing still for 10 s with compliant ankles: the lowest waist height over its start. */
static double lowest_waist(const char *body, int physics, double stiffness, double damping)
{
    nb_biped_config c;
    nb_biped_sensors s;
    physics_of(physics, &c);
    c.ankle_stiffness = stiffness;
    c.ankle_damping = damping;
    nb_biped *b = make(body, &c);
    nb_biped_sensors_get(b, &s, NULL, 0);
    double z0 = s.waist_height, zmin = z0;
    for (long i = 0; i < steps_for(b, 10.0); i++) {
        step_ok(b);
        nb_biped_sensors_get(b, &s, NULL, 0);
        if (s.waist_height < zmin) zmin = s.waist_height;
    }
    nb_biped_destroy(b);
    return zmin / z0;
}

/* Crouched (both hips flexed h, both knees k) for 5 s: the time the body stood (5 when it did not fall:
 * waist above half its start, nothing but the feet on the ground), and how far the right ankle ended from
 * the parallel set-point (knee flexion - hip flexion), rad. */
static double crouch_stands(const char *body, int physics, int parallel, double h, double k, double *ankle)
{
    nb_biped_config c;
    nb_biped_sensors s;
    double a[NB_DOF_COUNT];
    const unsigned feet = (1u << NB_SEG_FOOT_R) | (1u << NB_SEG_FOOT_L);
    long i, n;
    physics_of(physics, &c);
    c.ankle_parallel = parallel;
    nb_biped *b = make(body, &c);
    nb_biped_sensors_get(b, &s, NULL, 0);
    double z0 = s.waist_height;
    ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_HIP_R_SAGITTAL, h, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_HIP_L_SAGITTAL, h, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_KNEE_R, k, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_KNEE_L, k, NULL, 0), NB_OK);
    n = steps_for(b, 5.0);
    for (i = 0; i < n; i++) {
        step_ok(b);
        nb_biped_sensors_get(b, &s, NULL, 0);
        if (s.waist_height < 0.5 * z0 || (nb_biped_ground_mask(b) & ~feet)) break;
    }
    nb_biped_joint_angles(b, a, NULL, 0);
    *ankle = a[NB_DOF_ANKLE_R_SAGITTAL] - (a[NB_DOF_KNEE_R] - a[NB_DOF_HIP_R_SAGITTAL]);   /* off its set-point */
    double t = i == n ? 5.0 : nb_biped_time(b);
    nb_biped_destroy(b);
    return t;
}

/* The parallel-linkage ankle (issue 13: ankle_parallel = 1): the held ankle's set-point is knee flexion
 * minus hip flexion, so the sole stays parallel to the waist. Measured (both physics, both median bodies):
 * crouched with hips at 0.15 rad and knees at 0.3 rad, the held ankle tips the feet and the body falls
 * within ~1.5 s; the parallel ankle stands the 5 s, within 0.12 rad of its set-point (measured 0.02 on v1,
 * 0.09 on v2: the held servo lags a set-point that moves with the loaded knee). Refused with a compliant
 * ankle (the field names both). */
START_TEST(parallel_ankle)
{
    const int physics = _i;
    const char *bodies[2] = {"female-p50", "male-p50"};
    nb_biped_config c;
    char msg[256];
    for (int j = 0; j < 2; j++) {
        double held_ankle, par_ankle;
        double held = crouch_stands(bodies[j], physics, 0, 0.15, 0.3, &held_ankle);
        double par = crouch_stands(bodies[j], physics, 1, 0.15, 0.3, &par_ankle);
        printf("%s, physics v%d, crouched (hips 0.15, knees 0.3 rad): held ankle %.2f s, parallel ankle %.2f s "
               "(ankle %.4f rad off its set-point)\n", bodies[j], physics + 1, held, par, par_ankle);
        ck_assert_msg(held < 3.0, "%s: the held ankle stood crouched for %.2f s", bodies[j], held);
        ck_assert_msg(par == 5.0, "%s: the parallel ankle fell crouched at %.2f s", bodies[j], par);
        ck_assert_msg(fabs(par_ankle) < 0.12, "%s: parallel ankle %.3f rad off knee - hip", bodies[j], par_ankle);
    }
    nb_biped_config_default(&c);
    c.ankle_parallel = 1;
    c.ankle_stiffness = 12;
    ck_assert_int_eq(nb_biped_config_validate(&c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "ankle_parallel") && strstr(msg, "ankle_stiffness = 12"), "%s", msg);
    c.ankle_stiffness = 0;
    c.ankle_parallel = 3;
    ck_assert_int_eq(nb_biped_config_validate(&c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "ankle_parallel = 3"), "%s", msg);
}
END_TEST

/* Drives dof past its upper limit for 1.5 s under the full harness: the angle it reaches. */
static double reach_upper_limit(nb_biped *b, nb_dof d)
{
    double a[NB_DOF_COUNT];
    ck_assert_int_eq(nb_biped_set_harness(b, 1.0, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_biped_set_dof_target(b, d, 1.0, NULL, 0), NB_OK);   /* past the range: clipped */
    for (long i = 0; i < steps_for(b, 1.5); i++) step_ok(b);
    nb_biped_joint_angles(b, a, NULL, 0);
    return a[d];
}

/* A config with one field set to a value out of range: refused, naming the field and the value. */
static void refused_biped_field(nb_biped_config *c, const char *field, const char *value)
{
    char msg[256];
    ck_assert_int_eq(nb_biped_config_validate(c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, field) && strstr(msg, value), "%s", msg);
}

/* The hips' sagittal half-range (hip_sagittal_range): Table I's pi/16 by default; widened to 0.55 rad, a
 * flexing hip under the harness reaches past 0.45 rad (held at pi/16 otherwise, within 0.02), the joint
 * sensor reads it over the wider range, the spec reports it, and a value outside [pi/32, pi/2] is refused. */
START_TEST(hip_sagittal_range)
{
    double reached[2];
    const double range[2] = {0.19634954084936207, 0.55};
    for (int k = 0; k < 2; k++) {
        nb_biped_config c;
        nb_body_spec sp;
        nb_biped_sensors s;
        nb_biped_config_default(&c);
        ck_assert_double_eq(c.hip_sagittal_range, 3.14159265358979323846 / 16);
        c.hip_sagittal_range = range[k];
        nb_biped *b = make("female-p50", &c);
        ck_assert_int_eq(nb_biped_spec(b, &sp, NULL, 0), NB_OK);
        ck_assert_double_eq(sp.dof_range[NB_DOF_HIP_L_SAGITTAL][0], -range[k]);
        ck_assert_double_eq(sp.dof_range[NB_DOF_HIP_R_SAGITTAL][1], range[k]);
        reached[k] = reach_upper_limit(b, NB_DOF_HIP_R_SAGITTAL);
        nb_biped_sensors_get(b, &s, NULL, 0);
        ck_assert_double_eq_tol(s.joint[NB_CTRL_HIP_R_SAGITTAL], fmin(1.0, 2 * (reached[k] + range[k]) / (2 * range[k]) - 1), 1e-12);
        nb_biped_destroy(b);
    }
    printf("hip sagittal range: a hip flexing to its limit reaches %.3f rad (range pi/16) and %.3f rad (0.55)\n",
           reached[0], reached[1]);
    ck_assert_msg(fabs(reached[0] - range[0]) < 0.02, "Table I range: %.3f", reached[0]);
    ck_assert_msg(reached[1] > 0.45, "widened range: %.3f", reached[1]);
    {
        nb_biped_config c;
        nb_biped_config_default(&c);
        c.hip_sagittal_range = 2.0;
        refused_biped_field(&c, "hip_sagittal_range", "2");
    }
}
END_TEST

/* The hips' coronal range (hip_coronal_scale): Table I's [-pi/48, pi/24] by default, doubled at 2 (the
 * spec reports it, and an abducting hip under the harness reaches past Table I's limit), and a scale
 * outside [1, 4] is refused. */
START_TEST(hip_coronal_scale)
{
    double reached[2];
    const double scale[2] = {1.0, 2.0};
    for (int k = 0; k < 2; k++) {
        nb_biped_config c;
        nb_body_spec sp;
        nb_biped_config_default(&c);
        ck_assert_double_eq(c.hip_coronal_scale, 1.0);
        c.hip_coronal_scale = scale[k];
        nb_biped *b = make("female-p50", &c);
        ck_assert_int_eq(nb_biped_spec(b, &sp, NULL, 0), NB_OK);
        ck_assert_double_eq_tol(sp.dof_range[NB_DOF_HIP_L_CORONAL][0], -scale[k] * 3.14159265358979323846 / 48, 1e-15);
        ck_assert_double_eq_tol(sp.dof_range[NB_DOF_HIP_R_CORONAL][1], scale[k] * 3.14159265358979323846 / 24, 1e-15);
        reached[k] = reach_upper_limit(b, NB_DOF_HIP_R_CORONAL);
        nb_biped_destroy(b);
    }
    printf("hip coronal range: a hip abducting to its limit reaches %.3f rad (Table I, %.3f) and %.3f rad (x2)\n",
           reached[0], 3.14159265358979323846 / 24, reached[1]);
    ck_assert_msg(fabs(reached[0] - 3.14159265358979323846 / 24) < 0.02, "Table I range: %.3f", reached[0]);
    ck_assert_msg(reached[1] > 0.2, "doubled range: %.3f", reached[1]);
    {
        nb_biped_config c;
        nb_biped_config_default(&c);
        c.hip_coronal_scale = 0.5;
        refused_biped_field(&c, "hip_coronal_scale", "0.5");
    }
}
END_TEST

/* Standing on passive or semi-active knees (knee_mode m, knee_damping c, the knees' targets k; the
 * hips' and ankles' held at the standing pose) for 5 s: the time either knee first bends past 0.3 rad
 * (5 when neither does), and the larger knee angle at the end. */
static double knee_buckles(const char *body, int physics, int mode, double c, double k, double *knee)
{
    nb_biped_config cfg;
    double a[NB_DOF_COUNT], t = 5.0;
    physics_of(physics, &cfg);
    cfg.knee_mode = mode;
    cfg.knee_damping = c;
    nb_biped *b = make(body, &cfg);
    ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_KNEE_R, k, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_KNEE_L, k, NULL, 0), NB_OK);
    for (long i = 0; i < steps_for(b, 5.0); i++) {
        step_ok(b);
        nb_biped_joint_angles(b, a, NULL, 0);
        if (t == 5.0 && (a[NB_DOF_KNEE_R] > 0.3 || a[NB_DOF_KNEE_L] > 0.3)) t = nb_biped_time(b);
    }
    *knee = a[NB_DOF_KNEE_R] > a[NB_DOF_KNEE_L] ? a[NB_DOF_KNEE_R] : a[NB_DOF_KNEE_L];
    nb_biped_destroy(b);
    return t;
}

/* The passive and semi-active knees (issue 13, session 12: knee_mode 1, 2). No motor: the knee's range
 * stops it at full extension, and a body standing straight on them is balanced on that stop, so without
 * damping its knees buckle within ~1 s and more damping only slows the buckle (mode 1, 0.05 -> 0.2
 * N m s/rad/kg); with mode 2 the knee's target sets the share of knee_damping, so a target at the top of
 * the range (all of 1 N m s/rad/kg: 60-80 N m s/rad) holds both median bodies straight for 5 s and one at
 * the bottom (none) lets them fold. The servo is the default (knee_mode 0), and the refusals name the
 * field and the value. */
START_TEST(passive_knee)
{
    const int physics = _i;
    const char *bodies[2] = {"female-p50", "male-p50"};
    const double top = 0.75 * 3.14159265358979323846;
    nb_biped_config c;
    char msg[256];
    for (int j = 0; j < 2; j++) {
        double k0, k1, k2, held, free_, t0, t1, t2, th, tf;
        t0 = knee_buckles(bodies[j], physics, 1, 0.0, 0.0, &k0);
        t1 = knee_buckles(bodies[j], physics, 1, 0.05, 0.0, &k1);
        t2 = knee_buckles(bodies[j], physics, 1, 0.2, 0.0, &k2);
        th = knee_buckles(bodies[j], physics, 2, 1.0, top, &held);
        tf = knee_buckles(bodies[j], physics, 2, 1.0, 0.0, &free_);
        printf("%s, physics v%d, passive knees: past 0.3 rad at %.2f s (no damping), %.2f s (0.05), %.2f s (0.2); "
               "semi-active, all damping: %.2f s (knee %.3f rad at 5 s), none: %.2f s\n", bodies[j], physics + 1,
               t0, t1, t2, th, held, tf);
        ck_assert_msg(t0 < 2.0 && k0 > 0.5, "%s: a knee without damping held (%.2f s, %.3f rad)", bodies[j], t0, k0);
        ck_assert_msg(t1 > t0 && t2 > t1, "%s: damping did not slow the buckle (%.2f, %.2f, %.2f s)", bodies[j], t0, t1, t2);
        ck_assert_msg(th == 5.0 && held < 0.05, "%s: the semi-active knee at full damping bent (%.2f s, %.3f rad)",
                      bodies[j], th, held);
        ck_assert_msg(tf < 2.0 && free_ > 0.5, "%s: the semi-active knee at no damping held (%.2f s)", bodies[j], tf);
    }
    nb_biped_config_default(&c);
    ck_assert_int_eq(c.knee_mode, 0);
    ck_assert_double_eq(c.knee_damping, 0.0);
    c.knee_mode = 4;
    refused_biped_field(&c, "knee_mode", "4");
    c.knee_mode = 1;
    c.knee_damping = 11;
    refused_biped_field(&c, "knee_damping", "11");
    c.knee_mode = 2;
    c.knee_damping = 0;
    ck_assert_int_eq(nb_biped_config_validate(&c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "knee_mode = 2") && strstr(msg, "knee_damping = 0"), "%s", msg);
}
END_TEST

/* The right leg hanging from a pinned waist, its hip flexed to 0.4 rad, its knee's target k, for 3 s
 * (knee_mode mode, damping 0.05): the knee's angle at the end. */
static double hanging_knee(int physics, int mode, double k)
{
    nb_biped_config c;
    double a[NB_DOF_COUNT];
    physics_of(physics, &c);
    c.hip_sagittal_range = 0.6;
    c.knee_mode = mode;
    c.knee_damping = mode ? 0.05 : 0.0;
    nb_biped *b = make("male-p50", &c);
    nb_biped_test_lift(b, 0.3);
    nb_biped_test_pin(b, NB_SEG_WAIST);
    ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_HIP_R_SAGITTAL, 0.4, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_KNEE_R, k, NULL, 0), NB_OK);
    for (long i = 0; i < steps_for(b, 3.0); i++) step_ok(b);
    nb_biped_joint_angles(b, a, NULL, 0);
    nb_biped_destroy(b);
    return a[NB_DOF_KNEE_R];
}

/* A scripted walk under the full harness (median man): the hips swing in anti-phase over their range at
 * 1 Hz for 10 s, each knee's output at the bottom while its hip extends (stance) and at the top while it
 * flexes (swing), the other way round for the semi-active knee (whose output is damping, 1 N m s/rad/kg;
 * the others' 0.02), set every 0.07 s tick. Gives the largest knee angle after the first 2 s and the waist's
 * height at the end over its start. */
static void scripted_walk(int physics, int mode, double *knee, double *waist)
{
    nb_biped_config c;
    nb_biped_sensors s;
    double a[NB_DOF_COUNT];
    physics_of(physics, &c);
    c.knee_mode = mode;
    c.knee_damping = mode == 2 ? 1.0 : mode ? 0.02 : 0.0;
    nb_biped *b = make("male-p50", &c);
    /* the knee's output in swing and in stance: for the semi-active knee it is damping, so the other way round */
    const double sw = mode == 2 ? 0.1 : 0.9, st = mode == 2 ? 0.9 : 0.1;
    nb_biped_sensors_get(b, &s, NULL, 0);
    const double z0 = s.waist_height;
    const long per = (long)(0.07 / nb_biped_dt(b) + 0.5);
    ck_assert_int_eq(nb_biped_set_harness(b, 1.0, NULL, 0), NB_OK);
    *knee = 0;
    for (long i = 0; i < steps_for(b, 10.0); i++) {
        if (i % per == 0) {
            const double t = nb_biped_time(b), sn = sin(2 * 3.14159265358979323846 * t), cs = cos(2 * 3.14159265358979323846 * t);
            const double out[NB_CTRL_COUNT] = {0.5, 0.5, 0.5 + 0.4 * sn, cs > 0 ? sw : st, 0.5, 0.5 - 0.4 * sn, cs > 0 ? st : sw};
            ck_assert_int_eq(nb_biped_set_targets(b, out, NULL, 0), NB_OK);
        }
        step_ok(b);
        nb_biped_joint_angles(b, a, NULL, 0);
        if (nb_biped_time(b) > 2.0) {
            if (a[NB_DOF_KNEE_R] > *knee) *knee = a[NB_DOF_KNEE_R];
            if (a[NB_DOF_KNEE_L] > *knee) *knee = a[NB_DOF_KNEE_L];
        }
    }
    nb_biped_sensors_get(b, &s, NULL, 0);
    *waist = s.waist_height / z0;
    nb_biped_destroy(b);
}

/* The extensor knee (knee_mode 3): its actuator only straightens. A hanging leg whose thigh is flexed
 * 0.4 rad: the servo bends the knee to a 1 rad target; the extensor does not (the shank hangs about
 * plumb, the knee near the hip's 0.4 rad); with a target of 0 the extensor holds the knee straight
 * against the shank's weight, and a body standing on it with that target stays up straight 5 s. In the
 * scripted walk (docs/model.md; measured, v1 / v2: extensor 0.82 / 0.94 rad, waist 0.98 / 0.97; servo 2.36 rad;
 * semi-active, damping 1, waist 0.56 / 0.57) the swing knee bends about as much as a person's (~1 rad). */
START_TEST(extensor_knee)
{
    const int physics = _i;
    double servo = hanging_knee(physics, 0, 1.0), freed = hanging_knee(physics, 3, 1.0), held = hanging_knee(physics, 3, 0.0);
    printf("physics v%d, a hanging leg, hip flexed 0.4 rad: knee %.3f rad on the servo (target 1), %.3f on the extensor "
           "(target 1), %.3f on the extensor (target 0)\n", physics + 1, servo, freed, held);
    ck_assert_msg(fabs(servo - 1.0) < 0.05, "the servo did not bend the knee to 1 rad: %.3f", servo);
    ck_assert_msg(freed > 0.25 && freed < 0.55, "the extensor knee did not hang passively: %.3f rad", freed);
    ck_assert_msg(held < 0.05, "the extensor did not hold the knee straight: %.3f rad", held);
    for (int j = 0; j < 2; j++) {
        double knee, t = knee_buckles(j ? "male-p50" : "female-p50", physics, 3, 0.05, 0.0, &knee);
        ck_assert_msg(t == 5.0 && knee < 0.05, "standing on extensor knees (target 0): bent at %.2f s, %.3f rad", t, knee);
    }
    {   /* the scripted walk: the swing knee bends by itself on extensor knees, upright; the servo given the
         * same targets drives the swing knee to the end of its range; semi-active knees sink */
        double k3, w3, k0, w0, k2, w2;
        scripted_walk(physics, 3, &k3, &w3);
        scripted_walk(physics, 0, &k0, &w0);
        scripted_walk(physics, 2, &k2, &w2);
        printf("physics v%d, scripted walk in the harness: extensor knees %.2f rad at most, waist %.2f of its start; "
               "servo %.2f rad, waist %.2f; semi-active %.2f rad, waist %.2f\n", physics + 1, k3, w3, k0, w0, k2, w2);
        ck_assert_msg(k3 > 0.6 && k3 < 1.5 && w3 > 0.9, "extensor knees in the scripted walk: %.3f rad, waist %.3f", k3, w3);
        ck_assert_msg(k0 > 2.2, "the servo did not follow the swing target: %.3f rad", k0);
        ck_assert_msg(w2 < 0.8, "semi-active knees held the scripted walk up: waist %.3f", w2);
    }
}
END_TEST

/* The roll of a segment's up axis about the world's x (the forward direction of a body that has not turned). */
static double roll_of(const nb_biped *b, nb_segment seg)
{
    double p[3], q[4];
    nb_biped_segment_pose(b, seg, p, q, NULL, 0);
    return atan2(2 * (q[1] * q[2] - q[0] * q[3]), 1 - 2 * (q[0] * q[0] + q[1] * q[1]));
}

/* The coronal parallel ankle (ankle_parallel 2): both hips abducted 0.12 rad, the body held by the full
 * harness for 2 s, each sole stays level with the waist (roll within 0.025 rad of it; v1 0.006, v2 0.016); with the sagittal
 * linkage alone (ankle_parallel 1) the soles tilt with the legs (> 0.05 rad), and land on their edges. */
START_TEST(parallel_ankle_coronal)
{
    const int physics = _i;
    double tilt[3] = {0, 0, 0};
    for (int mode = 1; mode <= 2; mode++) {
        nb_biped_config c;
        physics_of(physics, &c);
        c.ankle_parallel = mode;
        nb_biped *b = make("female-p50", &c);
        ck_assert_int_eq(nb_biped_set_harness(b, 1.0, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_HIP_R_CORONAL, 0.12, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_HIP_L_CORONAL, 0.12, NULL, 0), NB_OK);
        for (long i = 0; i < steps_for(b, 2.0); i++) step_ok(b);
        double w = roll_of(b, NB_SEG_WAIST);
        tilt[mode] = fmax(fabs(roll_of(b, NB_SEG_FOOT_R) - w), fabs(roll_of(b, NB_SEG_FOOT_L) - w));
        nb_biped_destroy(b);
    }
    printf("physics v%d, hips abducted 0.12 rad: soles tilted %.3f rad from the waist (ankle_parallel 1), %.3f (2)\n",
           physics + 1, tilt[1], tilt[2]);
    ck_assert_msg(tilt[1] > 0.05, "ankle_parallel 1: the soles tilted only %.3f rad", tilt[1]);
    ck_assert_msg(tilt[2] < 0.025, "ankle_parallel 2: the soles tilted %.3f rad", tilt[2]);
}
END_TEST

/* The harness's tow (harness_forward): a body held in the standing pose under the full harness for
 * 3 s is pulled forward by the paper's force h_s m (v_d - v_x) (harness_forward 1, the default), and
 * not at all with harness_forward 0, while the supports still hold it up in both. */
START_TEST(harness_tow)
{
    double x[2];
    for (int tow = 0; tow < 2; tow++) {
        nb_biped_config c;
        double p[3], v[3], p0[3];
        nb_biped_config_default(&c);
        c.harness_forward = tow;
        nb_biped *b = make("female-p50", &c);
        ck_assert_int_eq(nb_biped_set_harness(b, 1.0, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_biped_com(b, p0, v, NULL, 0), NB_OK);
        for (long i = 0; i < steps_for(b, 3.0); i++) step_ok(b);
        ck_assert_int_eq(nb_biped_com(b, p, v, NULL, 0), NB_OK);
        x[tow] = p[0] - p0[0];
        nb_biped_destroy(b);
    }
    printf("harness 1, standing pose, 3 s: CoM forward %.3f m without the tow, %.3f m with it\n", x[0], x[1]);
    ck_assert_msg(fabs(x[0]) < 0.1, "no tow, yet the CoM moved %.3f m", x[0]);
    ck_assert_msg(x[1] > 0.3, "with the tow the CoM moved only %.3f m", x[1]);
}
END_TEST

/* The harness's springs (harness_restoring): a body crouched on held ankles (hips 0.15, knees 0.3 rad,
 * which falls within 1.2 s unassisted: parallel_ankle) in the full harness for 3 s. With the springs
 * (1, the default) the torsional support holds it up; with dampers only (0) they slow its fall but do
 * not stop it. */
START_TEST(harness_dampers)
{
    double z[2], z0 = 0;
    for (int springs = 0; springs < 2; springs++) {
        nb_biped_config c;
        nb_biped_sensors s;
        double lowest;
        nb_biped_config_default(&c);
        c.harness_restoring = springs;
        nb_biped *b = make("female-p50", &c);
        ck_assert_int_eq(nb_biped_set_harness(b, 1.0, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_HIP_R_SAGITTAL, 0.15, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_HIP_L_SAGITTAL, 0.15, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_KNEE_R, 0.3, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_KNEE_L, 0.3, NULL, 0), NB_OK);
        nb_biped_sensors_get(b, &s, NULL, 0);
        z0 = s.waist_height;
        lowest = z0;
        for (long i = 0; i < steps_for(b, 3.0); i++) {
            step_ok(b);
            nb_biped_sensors_get(b, &s, NULL, 0);
            if (s.waist_height < lowest) lowest = s.waist_height;
        }
        z[springs] = lowest / z0;
        nb_biped_destroy(b);
    }
    printf("crouched body in the full harness, 3 s: lowest waist %.3f of its start with dampers only, %.3f with springs\n",
           z[0], z[1]);
    ck_assert_msg(z[1] > 0.8, "with the springs the crouched body sank to %.3f", z[1]);
    ck_assert_msg(z[0] < z[1] - 0.2, "dampers only: %.3f, springs %.3f", z[0], z[1]);
}
END_TEST

/* The sensors' frame (sensor_frame): two bodies driven alike (an open-loop turning step: the spine turned,
 * one hip flexed, under a weak harness), one reporting in the world's frame, one in the waist's heading.
 * The physics is the same bits (state hashes equal); the heading-frame foot offsets and CoM velocity are
 * the world-frame ones rotated by minus the waist's yaw, to 1e-12, and the body does turn (> 0.1 rad). */
START_TEST(sensor_frame)
{
    nb_biped *b[2];
    double yaw = 0;
    for (int f = 0; f < 2; f++) {
        nb_biped_config c;
        nb_biped_config_default(&c);
        c.sensor_frame = f;
        b[f] = make("male-p50", &c);
        ck_assert_int_eq(nb_biped_set_harness(b[f], 0.3, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_biped_set_dof_target(b[f], NB_DOF_SPINE_TRANSVERSE, 0.25, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_biped_set_dof_target(b[f], NB_DOF_HIP_R_SAGITTAL, 0.19, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_biped_set_dof_target(b[f], NB_DOF_KNEE_R, 0.6, NULL, 0), NB_OK);
    }
    for (long i = 0; i < steps_for(b[0], 2.0); i++) {
        nb_biped_sensors w, h;
        double p[3], q[4];
        step_ok(b[0]);
        step_ok(b[1]);
        ck_assert_uint_eq(nb_biped_state_hash(b[0]), nb_biped_state_hash(b[1]));
        nb_biped_sensors_get(b[0], &w, NULL, 0);
        nb_biped_sensors_get(b[1], &h, NULL, 0);
        nb_biped_segment_pose(b[0], NB_SEG_WAIST, p, q, NULL, 0);
        /* the waist's forward axis from its quaternion (x, y, z, w) */
        double fx = 1 - 2 * (q[1] * q[1] + q[2] * q[2]), fy = 2 * (q[0] * q[1] + q[2] * q[3]);
        yaw = atan2(fy, fx);
        double c = cos(yaw), sn = sin(yaw);
        const double *wv[3] = {w.foot_offset[0], w.foot_offset[1], w.com_vel};
        const double *hv[3] = {h.foot_offset[0], h.foot_offset[1], h.com_vel};
        for (int k = 0; k < 3; k++) {
            ck_assert_double_eq_tol(hv[k][0], c * wv[k][0] + sn * wv[k][1], 1e-12);
            ck_assert_double_eq_tol(hv[k][1], -sn * wv[k][0] + c * wv[k][1], 1e-12);
        }
        ck_assert_double_eq(h.waist_height, w.waist_height);
        for (int k = 0; k < NB_CTRL_COUNT; k++) ck_assert_double_eq(h.joint[k], w.joint[k]);
        /* the vestibular angles: the same in both frames; yaw that of the quaternion, roll and pitch the
         * quaternion's up axis leaning toward the heading's left and forward */
        for (int k = 0; k < 3; k++) ck_assert_double_eq(h.waist_angles[k], w.waist_angles[k]);
        double ux = 2 * (q[0] * q[2] + q[1] * q[3]), uy = 2 * (q[1] * q[2] - q[0] * q[3]),
               uz = 1 - 2 * (q[0] * q[0] + q[1] * q[1]);
        ck_assert_double_eq_tol(w.waist_angles[2], yaw, 1e-12);
        ck_assert_double_eq_tol(w.waist_angles[0], atan2(-sn * ux + c * uy, uz), 1e-12);
        ck_assert_double_eq_tol(w.waist_angles[1], atan2(c * ux + sn * uy, uz), 1e-12);
    }
    printf("sensor frames: the body turned %.3f rad in 2 s\n", yaw);
    ck_assert_msg(fabs(yaw) > 0.1, "the body turned only %.3f rad: the test shows nothing", yaw);
    nb_biped_destroy(b[0]);
    nb_biped_destroy(b[1]);
}
END_TEST

/* The vestibular sense (nb_biped_sensors.waist_angles): 0 at t = 0; standing on held joints the waist
 * settles ~0.05-0.08 rad forward (the body leans onto its toes) and drifts < 0.03 rad in yaw, its roll
 * within 5 mrad; a body whose hips flex (0.6 rad) and whose spine turns (0.3 rad), with no harness,
 * pitches its waist forward (> 0.2 rad) and turns it (the yaw follows the spine's reaction, > 0.01 rad)
 * before it falls; a body whose right hip turns out and left hip in rolls its waist toward +y (the left),
 * and the mirror image rolls as far the other way. */
START_TEST(vestibular_angles)
{
    nb_biped *b = make("female-p50", NULL);
    nb_biped_sensors s;
    double pitch = 0, yaw = 0;
    nb_biped_sensors_get(b, &s, NULL, 0);
    for (int k = 0; k < 3; k++) ck_assert_msg(fabs(s.waist_angles[k]) < 1e-12, "at t = 0: angle %d = %g", k, s.waist_angles[k]);
    for (long i = 0; i < steps_for(b, 0.5); i++) step_ok(b);
    nb_biped_sensors_get(b, &s, NULL, 0);
    printf("vestibular: standing 0.5 s: roll %.4f pitch %.4f yaw %.4f rad\n", s.waist_angles[0], s.waist_angles[1],
           s.waist_angles[2]);
    ck_assert_msg(fabs(s.waist_angles[0]) < 5e-3 && fabs(s.waist_angles[1]) < 0.1 && fabs(s.waist_angles[2]) < 0.05,
                  "standing: roll %g pitch %g yaw %g", s.waist_angles[0], s.waist_angles[1], s.waist_angles[2]);
    ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_HIP_R_SAGITTAL, 0.6, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_HIP_L_SAGITTAL, 0.6, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_biped_set_dof_target(b, NB_DOF_SPINE_TRANSVERSE, 0.3, NULL, 0), NB_OK);
    for (long i = 0; i < steps_for(b, 1.0); i++) {
        step_ok(b);
        nb_biped_sensors_get(b, &s, NULL, 0);
        if (s.waist_angles[1] > pitch) pitch = s.waist_angles[1];
        if (fabs(s.waist_angles[2]) > fabs(yaw)) yaw = s.waist_angles[2];
        if (s.waist_height < 0.5) break;
    }
    printf("vestibular: hips flexed: waist pitch up to %.3f rad, yaw %.3f rad\n", pitch, yaw);
    ck_assert_msg(pitch > 0.2, "pitch %.3f", pitch);
    ck_assert_msg(fabs(yaw) > 0.01, "yaw %.3f", yaw);
    nb_biped_destroy(b);
    double rolls[2] = {0, 0};
    for (int side = 0; side < 2; side++) {   /* one hip abducted, the other adducted; then the mirror image */
        b = make("female-p50", NULL);
        ck_assert_int_eq(nb_biped_set_dof_target(b, side ? NB_DOF_HIP_L_CORONAL : NB_DOF_HIP_R_CORONAL, 3.14159265358979 / 24,
                                                 NULL, 0), NB_OK);
        ck_assert_int_eq(nb_biped_set_dof_target(b, side ? NB_DOF_HIP_R_CORONAL : NB_DOF_HIP_L_CORONAL, -3.14159265358979 / 48,
                                                 NULL, 0), NB_OK);
        for (long i = 0; i < steps_for(b, 1.0); i++) {
            step_ok(b);
            nb_biped_sensors_get(b, &s, NULL, 0);
            if (fabs(s.waist_angles[0]) > fabs(rolls[side])) rolls[side] = s.waist_angles[0];
        }
        nb_biped_destroy(b);
    }
    printf("vestibular: right hip out, left in: waist roll %.3f rad; the mirror image %.3f rad\n", rolls[0], rolls[1]);
    ck_assert_msg(rolls[0] > 0.02 && rolls[1] < -0.02 && fabs(rolls[0] + rolls[1]) < 0.3 * rolls[0], "rolls %.3f, %.3f",
                  rolls[0], rolls[1]);
}
END_TEST

/* The compliant ankle (issue 13: ankle_stiffness > 0): the ankles' sagittal axes are springs about the
 * standing pose, not held servos. (1) Hanging from a pinned shank, the foot's own weight (its centre ahead
 * of the ankle) turns it toes-down until the spring balances it: k delta = m_f g r (r the horizontal
 * offset of the foot's centre from the ankle at the end), within 15 %; the held servo (stiffness 0)
 * keeps it within 0.01 rad. Damping settles it (the last second moves < 2 mrad). (2) With the
 * stiffness evolution uses (12 N m/rad/kg), the median bodies stand 10 s on either physics; with
 * 2 N m/rad/kg, well below the inverted pendulum's g h ~ 10, the median man cannot stand still. */
START_TEST(compliant_ankle)
{
    const int physics = _i;
    double stiff[2] = {0, 0.02}, got[2];
    nb_body_spec sp;
    for (int k = 0; k < 2; k++) {
        nb_biped_config c;
        physics_of(physics, &c);
        c.ankle_stiffness = stiff[k];
        c.ankle_damping = 0.002;
        nb_biped *b = make("male-p50", &c);
        nb_biped_spec(b, &sp, NULL, 0);
        nb_biped_test_lift(b, 0.3);
        nb_biped_test_pin(b, NB_SEG_SHANK_R);
        double a[NB_DOF_COUNT], lo = 9, hi = -9, fp[3], fq[4], sp3[3], sq[4];
        long n = steps_for(b, 6.0);
        for (long i = 0; i < n; i++) {
            step_ok(b);
            if (i >= n - steps_for(b, 1.0)) {
                nb_biped_joint_angles(b, a, NULL, 0);
                if (a[NB_DOF_ANKLE_R_SAGITTAL] < lo) lo = a[NB_DOF_ANKLE_R_SAGITTAL];
                if (a[NB_DOF_ANKLE_R_SAGITTAL] > hi) hi = a[NB_DOF_ANKLE_R_SAGITTAL];
            }
        }
        nb_biped_joint_angles(b, a, NULL, 0);
        got[k] = a[NB_DOF_ANKLE_R_SAGITTAL];
        if (k == 1) {
            /* the ankle pivot: the bottom of the (vertical, pinned) shank */
            nb_biped_segment_pose(b, NB_SEG_SHANK_R, sp3, sq, NULL, 0);
            nb_biped_segment_pose(b, NB_SEG_FOOT_R, fp, fq, NULL, 0);
            double r = fp[0] - sp3[0], torque = sp.seg_mass[NB_SEG_FOOT_R] * 9.81 * r;
            double kk = c.ankle_stiffness * sp.total_mass, want = -torque / kk;
            printf("compliant ankle (physics v%d): foot hangs at %.4f rad, k delta = m g r predicts %.4f "
                   "(r %.4f m, k %.2f N m/rad); last second %.5f..%.5f\n", physics + 1, got[k], want, r, kk, lo, hi);
            ck_assert_msg(r > 0.005, "the foot's centre is not ahead of the ankle (r = %.4f m)", r);
            ck_assert_msg(fabs(got[k] - want) < 0.15 * fabs(want), "ankle %.4f rad, spring law %.4f", got[k], want);
            ck_assert_msg(hi - lo < 0.002, "the ankle still moves: %.5f..%.5f rad", lo, hi);
        } else {
            ck_assert_msg(fabs(got[k]) < 0.01, "the held ankle gave %.4f rad", got[k]);
        }
        nb_biped_destroy(b);
    }
    {
        static const char *bodies[] = {"female-p50", "male-p50"};
        for (int j = 0; j < 2; j++) {
            double low = lowest_waist(bodies[j], physics, 12, 0.2);
            ck_assert_msg(low > 0.95, "%s, compliant ankle 12: waist fell to %.3f of its start", bodies[j], low);
        }
        double low = lowest_waist("male-p50", physics, 2, 0.2);
        ck_assert_msg(low < 0.7, "a 2 N m/rad/kg ankle held the median man up (waist min %.3f of its start)", low);
    }
}
END_TEST

int main(void)
{
    Suite *s = suite_create("biped");
    TCase *tc = tcase_create("biped");
    SRunner *sr;
    int failed;
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, config_default);
    tcase_add_test(tc, standing_geometry);
    tcase_add_loop_test(tc, stands_10s, 0, 6);
    tcase_add_test(tc, falls_without_torque);
    tcase_add_loop_test(tc, joint_limits_hold, 0, 2);   /* physics v1, v2 */
    tcase_add_loop_test(tc, pendulum_conserves_energy, 0, 2);
    tcase_add_loop_test(tc, drop_lands_on_feet, 0, 3);   /* v1, v2, v2 + contact_multipoint */
    tcase_add_loop_test(tc, compliant_ankle, 0, 2);
    tcase_add_loop_test(tc, parallel_ankle, 0, 2);
    tcase_add_loop_test(tc, parallel_ankle_coronal, 0, 2);
    tcase_add_test(tc, hip_sagittal_range);
    tcase_add_test(tc, hip_coronal_scale);
    tcase_add_loop_test(tc, passive_knee, 0, 2);   /* v1, v2 */
    tcase_add_loop_test(tc, extensor_knee, 0, 2);
    tcase_add_test(tc, harness_tow);
    tcase_add_test(tc, harness_dampers);
    tcase_add_test(tc, sensor_frame);
    tcase_add_test(tc, vestibular_angles);
    tcase_add_test(tc, targets_map);
    tcase_add_loop_test(tc, sensors_in_range, 0, 3);
    tcase_add_test(tc, contact_sensor);
    tcase_add_test(tc, harness_supports);
    tcase_add_test(tc, deterministic_runs);
    tcase_add_test(tc, deterministic_threads);
    tcase_add_test(tc, step_no_alloc);
    tcase_add_test(tc, bad_input);
    tcase_add_test(tc, create_oom);
    tcase_add_test(tc, instability_reported);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? 1 : 0;
}
