/* Embedding an evolved controller in a host's control loop (controller.h used the way firmware
 * uses it) and the examples/embed_loop program: state in host memory, no allocation in the loop,
 * reentrancy, refusal of bad input, and the program's walk equal to nb_trial's for the same genome.
 * Run from the repository root (the Makefile does; NB_BIN names the programs' folder). */
#include "neatbiped/neatbiped.h"
#include "support/fixtures.h"
#include "support/alloc_count.h"
#include "../lib/biped/biped_test.h"

#include <check.h>
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static void setup_dir(void) { nb_test_dir_make("embed"); }
static void teardown_dir(void) { nb_test_dir_remove(); }

/* A "stander": every input weight 0, each output held by its constant-bias weight at the target
 * of the standing pose (joint angle 0) of morphology m, so the biped stands still. */
static nb_genome *stander_genome(const nb_morph *m)
{
    static const nb_dof dofs[3] = {NB_DOF_HIP_R_CORONAL, NB_DOF_HIP_R_SAGITTAL, NB_DOF_KNEE_R};
    nb_genome *g = nb_test_grown_genome(1, 0), *out = NULL;
    nb_body_spec spec;
    char *json = NULL, *text;
    cJSON *doc, *c;
    char msg[256];
    ck_assert_int_eq(nb_body_spec_from_morph(m, &spec, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_genome_to_json(g, &json, msg, sizeof msg), NB_OK);
    doc = cJSON_Parse(json);
    nb_free(json);
    cJSON_ArrayForEach(c, cJSON_GetObjectItemCaseSensitive(doc, "conns"))
    {
        int from = cJSON_GetObjectItemCaseSensitive(c, "from")->valueint;
        int to = cJSON_GetObjectItemCaseSensitive(c, "to")->valueint - (2 + NB_CONTROLLER_NUM_INPUTS);
        double w = 0;
        if (from == 0 && to < 3) {
            const double *r = spec.dof_range[dofs[to]];
            double t = 0.1 + 0.8 * (0.0 - r[0]) / (r[1] - r[0]);
            t = t < 0.1 ? 0.1 : t > 0.9 ? 0.9 : t;
            w = log(t / (1 - t));
        }
        cJSON_SetNumberValue(cJSON_GetObjectItemCaseSensitive(c, "weight"), w);
    }
    text = cJSON_PrintUnformatted(doc);
    cJSON_Delete(doc);
    ck_assert_msg(nb_genome_from_json(text, &out, msg, sizeof msg) == NB_OK, "%s", msg);
    cJSON_free(text);
    nb_genome_destroy(g);
    return out;
}

static nb_biped_sensors some_sensors(int t)
{
    nb_biped_sensors s;
    int j;
    double ph = 0.44 * t;
    memset(&s, 0, sizeof s);
    for (j = 0; j < NB_CTRL_COUNT; j++) s.joint[j] = 0.7 * sin(ph + j);
    s.contact[0] = sin(ph) > 0 ? -1 : 1;
    s.contact[1] = -s.contact[0];
    s.foot_offset[0][0] = 0.2 * sin(ph);
    s.foot_offset[0][1] = -0.1;
    s.foot_offset[1][0] = -0.2 * sin(ph);
    s.foot_offset[1][1] = 0.1;
    s.waist_height = 0.95 + 0.03 * cos(ph);
    s.com_vel[0] = 1.1 + 0.2 * sin(ph);
    s.com_vel[1] = 0.1 * cos(ph);
    return s;
}

/* ---------------------------------------------------------------- the embeddable API */

/* The whole firmware tick — sensors, controller step, targets, the physics steps to the next tick —
 * allocates nothing; the controller's state sits in a static buffer. */
START_TEST(test_control_loop_does_not_allocate)
{
    static union { double d; unsigned char b[32768]; } mem;
    nb_genome *g = nb_test_grown_genome(11, 20);
    nb_controller *c = NULL;
    nb_controller_state *st = NULL;
    nb_controller_scales sc;
    nb_morph m;
    nb_biped_config bc;
    nb_biped *b = NULL;
    nb_biped_sensors s;
    double tg[NB_CTRL_COUNT];
    char msg[256];
    long before, bt_before;
    int t, k, bad = 0, ticks = 0;
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_scales_for(&m, &sc, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_create(g, &c, msg, sizeof msg), NB_OK);
    ck_assert_uint_le(nb_controller_state_size(c), sizeof mem.b);
    ck_assert_int_eq(nb_controller_state_init(c, &sc, mem.b, sizeof mem.b, &st, msg, sizeof msg), NB_OK);
    nb_biped_config_default(&bc);
    nb_biped_test_count_bullet_allocs();   /* Bullet lives in shared libraries: count its allocations too */
    ck_assert_msg(nb_biped_create(&m, &bc, &b, msg, sizeof msg) == NB_OK, "%s", msg);
    /* Bullet sizes its solver pools during a new world's first steps: the first tick may allocate */
    for (k = 0; k < 17; k++) ck_assert_int_eq(nb_biped_step(b, NULL, 0), NB_OK);
    before = nb_test_alloc_count();
    bt_before = nb_biped_test_bullet_allocs();
    for (t = 0; t < 40; t++) {
        bad += nb_biped_sensors_get(b, &s, NULL, 0) != NB_OK;
        bad += nb_controller_step(st, &s, tg, NULL, 0) != NB_OK;
        bad += nb_biped_set_targets(b, tg, NULL, 0) != NB_OK;
        for (k = 0; k < 17; k++)
            if (nb_biped_step(b, NULL, 0) != NB_OK) break;
        if (k < 17) break;
        ticks++;
    }
    /* read both counters before any Check assertion: Check itself allocates when it records one */
    before = nb_test_alloc_count() - before;
    bt_before = nb_biped_test_bullet_allocs() - bt_before;
    ck_assert_int_eq(before, 0);
    ck_assert_int_eq(bt_before, 0);
    ck_assert_int_eq(bad, 0);
    ck_assert_int_gt(ticks, 5);
    nb_biped_destroy(b);
    nb_controller_destroy(c);
    nb_genome_destroy(g);
}
END_TEST

/* Two states on one (shared, immutable) controller, stepped interleaved, give exactly what each
 * gives alone; a reset state behaves like a fresh one; the targets are in [0, 1]. */
START_TEST(test_states_are_independent_and_reentrant)
{
    nb_genome *g = nb_test_grown_genome(12, 20);
    nb_controller *c = NULL;
    nb_controller_state *a = NULL, *b = NULL, *solo = NULL;
    nb_controller_scales sc = {0.98, 1.55, 0.95}, sc2 = {1.1, 1.7, 1.0};
    double *ma, *mb, *ms, ta[NB_CTRL_COUNT], tb[NB_CTRL_COUNT], ts[NB_CTRL_COUNT];
    double first[NB_CTRL_COUNT];
    size_t sz;
    int t, j;
    ck_assert_int_eq(nb_controller_create(g, &c, NULL, 0), NB_OK);
    sz = nb_controller_state_size(c);
    ma = (double *)malloc(sz);
    mb = (double *)malloc(sz);
    ms = (double *)malloc(sz);
    ck_assert_int_eq(nb_controller_state_init(c, &sc, ma, sz, &a, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_controller_state_init(c, &sc2, mb, sz, &b, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_controller_state_init(c, &sc, ms, sz, &solo, NULL, 0), NB_OK);
    for (t = 0; t < 300; t++) {
        nb_biped_sensors s = some_sensors(t), s2 = some_sensors(t + 17);
        ck_assert_int_eq(nb_controller_step(a, &s, ta, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_controller_step(b, &s2, tb, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_controller_step(solo, &s, ts, NULL, 0), NB_OK);
        ck_assert_mem_eq(ta, ts, sizeof ta);
        for (j = 0; j < NB_CTRL_COUNT; j++) ck_assert(ta[j] >= 0 && ta[j] <= 1 && tb[j] >= 0 && tb[j] <= 1);
        if (t == 0) memcpy(first, ta, sizeof first);
    }
    nb_controller_state_reset(a);
    {
        nb_biped_sensors s = some_sensors(0);
        ck_assert_int_eq(nb_controller_step(a, &s, ta, NULL, 0), NB_OK);
        ck_assert_mem_eq(ta, first, sizeof ta);
    }
    free(ma);
    free(mb);
    free(ms);
    nb_controller_destroy(c);
    nb_genome_destroy(g);
}
END_TEST

/* Bad input: clear errors, nothing lost (a refused tick leaves the state as it was). */
START_TEST(test_embed_bad_input)
{
    nb_genome *g = nb_test_grown_genome(13, 5), *g10;
    nb_neat_config cfg;
    nb_controller *c = NULL;
    nb_controller_state *st = NULL, *ref = NULL;
    nb_controller_scales sc = {0.98, 1.55, 0.95}, bad_sc = {0.98, 0.0, 0.95};
    static double mem[4096], mem2[4096];
    double t1[NB_CTRL_COUNT], t2[NB_CTRL_COUNT], keep[NB_CTRL_COUNT];
    char msg[256] = "";
    nb_biped_sensors s = some_sensors(3);
    int i;
    nb_neat_config_default(&cfg);
    cfg.num_inputs = 10;
    cfg.num_outputs = 4;
    ck_assert_int_eq(nb_genome_create_minimal(&cfg, 1, &g10, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_controller_create(g10, &c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(c);
    ck_assert_msg(strstr(msg, "11 inputs") != NULL, "%s", msg);
    ck_assert_int_eq(nb_controller_create(g, &c, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_state_init(c, &sc, mem, nb_controller_state_size(c) - 1, &st, msg, sizeof msg),
                     NB_ERR_BUFFER);
    ck_assert_msg(strstr(msg, "needed") != NULL, "%s", msg);
    ck_assert_int_eq(nb_controller_state_init(c, &sc, (char *)mem + 4, sizeof mem - 4, &st, msg, sizeof msg),
                     NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "aligned") != NULL, "%s", msg);
    ck_assert_int_eq(nb_controller_state_init(c, &bad_sc, mem, sizeof mem, &st, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "scales") != NULL, "%s", msg);
    ck_assert_int_eq(nb_controller_state_init(c, &sc, mem, sizeof mem, &st, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_state_init(c, &sc, mem2, sizeof mem2, &ref, msg, sizeof msg), NB_OK);
    for (i = 0; i < 10; i++) {
        s = some_sensors(i);
        ck_assert_int_eq(nb_controller_step(st, &s, t1, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_controller_step(ref, &s, t2, NULL, 0), NB_OK);
        ck_assert_mem_eq(t1, t2, sizeof t1); /* two states, one controller: the same targets */
    }
    /* a NaN or an infinity anywhere: refused, targets and state untouched */
    memcpy(keep, t1, sizeof keep);
    for (i = 0; i < (int)(sizeof s / sizeof(double)); i++) {
        nb_biped_sensors bad = some_sensors(10);
        ((double *)&bad)[i] = i % 2 ? NAN : -INFINITY;
        ck_assert_int_eq(nb_controller_step(st, &bad, t1, NULL, 0), NB_ERR_INVALID_ARG);
        ck_assert_mem_eq(t1, keep, sizeof keep);
    }
    ck_assert_int_eq(nb_controller_step(st, NULL, t1, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_controller_step(NULL, &s, t1, NULL, 0), NB_ERR_INVALID_ARG);
    s = some_sensors(10);
    ck_assert_int_eq(nb_controller_step(st, &s, t1, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_controller_step(ref, &s, t2, NULL, 0), NB_OK);
    ck_assert_mem_eq(t1, t2, sizeof t1);
    nb_controller_destroy(c);
    nb_controller_destroy(NULL);
    nb_genome_destroy(g10);
    nb_genome_destroy(g);
}
END_TEST

/* ---------------------------------------------------------------- the embed_loop program */

static void prog_path(char *out, size_t size)
{
    const char *env = getenv("NB_BIN");
    char cwd[512];
    ck_assert_ptr_nonnull(getcwd(cwd, sizeof cwd));
    if (!env) env = "build/bin";
    if (env[0] == '/') snprintf(out, size, "%s/embed_loop", env);
    else snprintf(out, size, "%s/%s/embed_loop", cwd, env);
    ck_assert_msg(access(out, X_OK) == 0, "%s not built", out);
}

/* Runs a command; returns its exit status and its stdout+stderr in out. */
static int run_capture(const char *cmd, char *out, size_t size)
{
    char full[2048];
    FILE *f;
    size_t n;
    int rc;
    snprintf(full, sizeof full, "%s >'%s' 2>&1", cmd, nb_test_in_dir("out.txt"));
    rc = system(full);
    f = fopen(nb_test_in_dir("out.txt"), "r");
    ck_assert_ptr_nonnull(f);
    n = fread(out, 1, size - 1, f);
    out[n] = 0;
    fclose(f);
    return rc;
}

/* The program's walk is nb_trial's walk: same schedule (controller, then 17 physics steps), same
 * fall test, same distance; so its end line equals nb_trial_run's result to the printed digits. */
START_TEST(test_embed_loop_matches_trial)
{
    static const uint64_t seeds[4] = {21, 22, 23, 0};
    static const int gens[4] = {0, 10, 20, -1};
    char prog[800], cmd[2048], out[16384], want[128], msg[256];
    int k, lines, stood = 0;
    prog_path(prog, sizeof prog);
    for (k = 0; k < 4; k++) {
        nb_morph m;
        nb_genome *g;
        nb_trial_config tc;
        nb_trial_result r;
        const char *p;
        ck_assert_int_eq(nb_morph_from_name("male-p50", &m, msg, sizeof msg), NB_OK);
        g = gens[k] < 0 ? stander_genome(&m) : nb_test_grown_genome(seeds[k], gens[k]);
        ck_assert_msg(nb_genome_save(g, nb_test_in_dir("g.json"), msg, sizeof msg) == NB_OK, "%s", msg);
        snprintf(cmd, sizeof cmd, "'%s' '%s' --morph male-p50 --seconds 4", prog, nb_test_in_dir("g.json"));
        ck_assert_msg(run_capture(cmd, out, sizeof out) == 0, "%s", out);
        nb_trial_config_default(&tc);
        tc.duration_s = 4;
        ck_assert_msg(nb_trial_run(g, &m, &tc, 0.0, &r, msg, sizeof msg) == NB_OK, "%s", msg);
        snprintf(want, sizeof want, "end: t=%.4f s distance=%.6f m\n", r.duration_s, r.distance_m);
        ck_assert_msg(strstr(out, want) != NULL, "genome %d: want '%s' in:\n%s", k, want, out);
        /* one line per whole simulated second reached */
        for (lines = 0, p = out; (p = strstr(p, "\nt=")); p++) lines++;
        ck_assert_int_eq(lines, (int)floor(r.duration_s + 1e-9));
        ck_assert_ptr_nonnull(strstr(out, r.termination == NB_TERM_FELL ? "fell at" : "end:"));
        if (gens[k] < 0) fprintf(stderr, "stander:\n%s", out);
        stood += r.termination == NB_TERM_TIME;
        nb_genome_destroy(g);
    }
    ck_assert_msg(stood >= 1, "no test genome lasted the 4 s; the per-second lines were not exercised");
}
END_TEST

/* embed_loop on a grown genome of num_inputs inputs (seed 24, 10 generations) as a champion whose trial
 * records clock_hz, vestibular and a filter, run 4 s: its walk is the trial's (which refuses a genome
 * without the inputs its settings need). */
static void embed_loop_matches_trial(int num_inputs, double clock_hz, int vestibular, const char *name)
{
    char prog[800], cmd[2048], out[16384], want[128], msg[256];
    nb_morph m;
    nb_genome *g = nb_test_grown_genome_inputs(24, 10, num_inputs);
    nb_champion *ch = NULL;
    nb_trial_config tc;
    nb_trial_result r;
    prog_path(prog, sizeof prog);
    ck_assert_int_eq(nb_morph_from_name("male-p50", &m, msg, sizeof msg), NB_OK);
    nb_trial_config_default(&tc);
    tc.duration_s = 4;
    tc.clock_hz = clock_hz;
    tc.vestibular = vestibular;
    tc.output_tau_s = 0.1;
    ck_assert_int_eq(nb_champion_create(g, &ch, msg, sizeof msg), NB_OK);
    ck_assert_msg(nb_champion_set_trial(ch, &tc, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_msg(nb_champion_set_morph(ch, "male-p50", msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_msg(nb_champion_save(ch, nb_test_in_dir(name), msg, sizeof msg) == NB_OK, "%s", msg);
    nb_champion_destroy(ch);
    snprintf(cmd, sizeof cmd, "'%s' '%s' --seconds 4", prog, nb_test_in_dir(name));
    ck_assert_msg(run_capture(cmd, out, sizeof out) == 0, "%s", out);
    ck_assert_msg(nb_trial_run(g, &m, &tc, 0.0, &r, msg, sizeof msg) == NB_OK, "%s", msg);
    snprintf(want, sizeof want, "end: t=%.4f s distance=%.6f m\n", r.duration_s, r.distance_m);
    ck_assert_msg(strstr(out, want) != NULL, "want '%s' in:\n%s", want, out);
    ck_assert_double_gt(r.duration_s, 0.5);   /* long enough for the clock or the angles to matter */
    nb_genome_destroy(g);
}

/* A 13-input champion with a clock (and a filter) recorded in its trial settings: embed_loop sets
 * both from them, so its walk is the trial's. */
START_TEST(test_embed_loop_clock)
{
    embed_loop_matches_trial(nb_controller_inputs_for(1, 0), 0.9, 0, "clock.json");
}
END_TEST

/* Champions with the vestibular sense (14 inputs; 16 with the clock): embed_loop reads the waist's
 * angles with nb_biped_sensors_get, so its walk is the trial's. */
START_TEST(test_embed_loop_vestibular)
{
    embed_loop_matches_trial(nb_controller_inputs_for(0, 1), 0.0, 1, "vest.json");
    embed_loop_matches_trial(nb_controller_inputs_for(1, 1), 0.9, 1, "vestclock.json");
}
END_TEST

/* A 13-input champion with phase resetting recorded (data/runs/hf-female-p50-s1's evolved clock
 * walker, its trial given clock_reset 1): embed_loop sets the reset from it as it sets the clock, so
 * its walk is the trial's; the reset matters (the free clock's trial ends elsewhere). */
START_TEST(test_embed_loop_clock_reset)
{
    char prog[800], cmd[2048], out[16384], want[128], msg[256];
    nb_morph m;
    nb_champion *ch = NULL, *rc = NULL;
    nb_trial_config tc;
    nb_trial_result r, rf;
    prog_path(prog, sizeof prog);
    ck_assert_msg(nb_champion_load("data/runs/hf-female-p50-s1/champion.json", &ch, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_ptr_nonnull(nb_champion_trial(ch));
    tc = *nb_champion_trial(ch);
    ck_assert_double_gt(tc.clock_hz, 0);
    ck_assert_int_eq(tc.clock_reset, 0);
    tc.clock_reset = 1;
    tc.duration_s = tc.unassisted_duration_s = 8;
    ck_assert_int_eq(nb_morph_from_name(nb_champion_morph(ch), &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_champion_create(nb_champion_genome(ch), &rc, msg, sizeof msg), NB_OK);
    ck_assert_msg(nb_champion_set_trial(rc, &tc, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_msg(nb_champion_set_morph(rc, nb_champion_morph(ch), msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_msg(nb_champion_save(rc, nb_test_in_dir("reset.json"), msg, sizeof msg) == NB_OK, "%s", msg);
    snprintf(cmd, sizeof cmd, "'%s' '%s' --seconds 8", prog, nb_test_in_dir("reset.json"));
    ck_assert_msg(run_capture(cmd, out, sizeof out) == 0, "%s", out);
    ck_assert_msg(nb_trial_run(nb_champion_genome(ch), &m, &tc, 0.0, &r, msg, sizeof msg) == NB_OK, "%s", msg);
    snprintf(want, sizeof want, "end: t=%.4f s distance=%.6f m\n", r.duration_s, r.distance_m);
    ck_assert_msg(strstr(out, want) != NULL, "want '%s' in:\n%s", want, out);
    tc.clock_reset = 0;
    ck_assert_msg(nb_trial_run(nb_champion_genome(ch), &m, &tc, 0.0, &rf, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_msg(rf.duration_s != r.duration_s || rf.distance_m != r.distance_m, "the reset changes nothing");
    nb_champion_destroy(rc);
    nb_champion_destroy(ch);
}
END_TEST

START_TEST(test_embed_loop_errors)
{
    char prog[800], cmd[2048], out[4096], msg[256];
    nb_genome *g10, *g = nb_test_grown_genome(1, 0);
    nb_neat_config cfg;
    prog_path(prog, sizeof prog);
    nb_neat_config_default(&cfg);
    cfg.num_inputs = 10;
    cfg.num_outputs = 4;
    ck_assert_int_eq(nb_genome_create_minimal(&cfg, 1, &g10, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_genome_save(g10, nb_test_in_dir("g10.json"), msg, sizeof msg), NB_OK);
    /* no genome and no champions: a clear error */
    ck_assert_int_eq(mkdir(nb_test_in_dir("data"), 0755), 0);
    snprintf(cmd, sizeof cmd, "NB_DATA='%s' '%s'", nb_test_in_dir("data"), prog);
    ck_assert_int_ne(run_capture(cmd, out, sizeof out), 0);
    ck_assert_msg(strstr(out, "no GENOME given") && strstr(out, "champions"), "%s", out);
    /* the first champion file in name order is the default */
    ck_assert_int_eq(mkdir(nb_test_in_dir("data/champions"), 0755), 0);
    ck_assert_int_eq(nb_genome_save(g, nb_test_in_dir("data/champions/b.json"), msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_genome_save(g, nb_test_in_dir("data/champions/a.json"), msg, sizeof msg), NB_OK);
    snprintf(cmd, sizeof cmd, "NB_DATA='%s' '%s' --seconds 0.5", nb_test_in_dir("data"), prog);
    ck_assert_msg(run_capture(cmd, out, sizeof out) == 0, "%s", out);
    ck_assert_msg(strstr(out, "champions/a.json on female-p50") != NULL, "%s", out);
    /* wrong input count, missing file, bad morphology, bad option */
    snprintf(cmd, sizeof cmd, "'%s' '%s'", prog, nb_test_in_dir("g10.json"));
    ck_assert_int_ne(run_capture(cmd, out, sizeof out), 0);
    ck_assert_msg(strstr(out, "g10.json") && strstr(out, "11 inputs"), "%s", out);
    snprintf(cmd, sizeof cmd, "'%s' '%s'", prog, nb_test_in_dir("missing.json"));
    ck_assert_int_ne(run_capture(cmd, out, sizeof out), 0);
    ck_assert_msg(strstr(out, "missing.json") != NULL, "%s", out);
    snprintf(cmd, sizeof cmd, "'%s' '%s' --morph giant", prog, nb_test_in_dir("data/champions/a.json"));
    ck_assert_int_ne(run_capture(cmd, out, sizeof out), 0);
    ck_assert_msg(strstr(out, "giant") != NULL, "%s", out);
    snprintf(cmd, sizeof cmd, "'%s' --seconds -1", prog);
    ck_assert_int_ne(run_capture(cmd, out, sizeof out), 0);
    ck_assert_msg(strstr(out, "--seconds") != NULL, "%s", out);
    nb_genome_destroy(g10);
    nb_genome_destroy(g);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("embed");
    TCase *tc = tcase_create("embed");
    tcase_add_unchecked_fixture(tc, setup_dir, teardown_dir);
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_control_loop_does_not_allocate);
    tcase_add_test(tc, test_states_are_independent_and_reentrant);
    tcase_add_test(tc, test_embed_bad_input);
    tcase_add_test(tc, test_embed_loop_matches_trial);
    tcase_add_test(tc, test_embed_loop_clock);
    tcase_add_test(tc, test_embed_loop_vestibular);
    tcase_add_test(tc, test_embed_loop_clock_reset);
    tcase_add_test(tc, test_embed_loop_errors);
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
    return failed ? 1 : 0;
}
