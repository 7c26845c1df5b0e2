/* A walking trial (paper §IV-B, §IV-C) and its configuration. */
#include "neatbiped/trial.h"
#include "neatbiped/io.h"
#include "nb_internal.h"
#include "nb_rng.h"
#include "../biped/biped_fields.h"

#include <cjson/cJSON.h>
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const char *distance_of_name(int v) { return nb_distance_of_name((nb_distance_of)v); }
typedef char nb__enum_is_int[sizeof(nb_distance_of) == sizeof(int) ? 1 : -1];   /* stored as an int */

/* The trial's own fields, in the order the JSON has them ("biped" follows: lib/biped/biped_config.c):
 * name, type, lo, hi, open ends, default, later (1: absent from the first recorded files), ran with. */
#define LO NB__LO_OPEN
#define HI NB__HI_OPEN
#define F(name, type, lo, hi, open, def, later, ran_with) \
    { #name, offsetof(nb_trial_config, name), NB__FIELD_##type, lo, hi, open, def, def, later, ran_with, NULL }
static const nb__field trial_fields[] = {
    F(duration_s, DOUBLE, 0, 3600, LO, 15.0, 0, 0),
    F(control_period_s, DOUBLE, 0, 1, LO, 0.07, 0, 0),
    F(k_d, DOUBLE, 0, DBL_MAX, LO, 1.0, 0, 0),
    F(epsilon, DOUBLE, 0, 1, LO | HI, 0.001, 0, 0),
    F(fall_fraction, DOUBLE, 0, 1, LO | HI, 0.5, 0, 0),
    F(harness_gens, INT, 0, 1000000, 0, 150, 0, 0),
    F(unassisted_duration_s, DOUBLE, 0, 3600, 0, 0.0, 1, 0.0),
    F(output_tau_s, DOUBLE, 0, 10, 0, 0.0, 1, 0.0),
    F(clock_hz, DOUBLE, 0, 10, 0, 0.0, 1, 0.0),
    F(clock_reset, INT, 0, 1, 0, 0, 1, 0),
    F(vestibular, INT, 0, 1, 0, 0, 1, 0),
    F(upright_weight, DOUBLE, 0, 4, 0, 0.0, 1, 0.0),
    F(bodies, INT, 1, 9, 0, 1, 1, 1),
    F(bodies_spread_sd, DOUBLE, 0, 2, 0, 1.0, 1, 1.0),
    F(bodies_min, INT, 0, 1, 0, 0, 1, 0),
    F(novelty_weight, DOUBLE, 0, 1, 0, 0.0, 1, 0.0),
    F(novelty_k, INT, 1, 256, 0, 15, 1, 15),
    F(novelty_archive_add, INT, 0, 1000, 0, 4, 1, 4),
    F(novelty_archive_max, INT, 0, 100000, 0, 2500, 1, 2500),
    F(push_dv_mps, DOUBLE, 0, 2, 0, 0.0, 1, 0.0),
    F(push_period_s, DOUBLE, 0.5, 60, 0, 3.0, 1, 3.0),
    F(push_seed, INT, 0, 2147483647, 0, 1, 1, 1),
    F(push_trials, INT, 1, 64, 0, 1, 1, 1),
    F(push_reseed, INT, 0, 1, 0, 0, 1, 0),
    F(output_noise, DOUBLE, 0, 0.2, 0, 0.0, 1, 0.0),
    F(sensor_noise, DOUBLE, 0, 0.2, 0, 0.0, 1, 0.0),
    F(judge_trials, INT, 0, 64, 0, 0, 1, 0),
    F(judge_candidates, INT, 1, 64, 0, 1, 1, 1),
    F(gated_inputs, INT, 0, 1, 0, 0, 1, 0),
    F(speed_cap_mps, DOUBLE, 0, 10, 0, 0.0, 1, 0.0),
    F(upright_bonus_mps, DOUBLE, 0, 1, 0, 0.0, 1, 0.0),
    F(ankle_outputs, INT, 0, 1, 0, 0, 1, 0),
    /* the first files measured the paper's distance, and ended a trial only on the waist's height */
    { "distance_of", offsetof(nb_trial_config, distance_of), NB__FIELD_ENUM, NB_DISTANCE_FOOT_AND_COM,
      NB_DISTANCE_HINDMOST_FOOT, 0, NB_DISTANCE_FOOT_AND_COM, NB_DISTANCE_FOOT_AND_COM, 1, NB_DISTANCE_HINDMOST_FOOT,
      distance_of_name },
    F(fall_on_touch, BOOL, 0, 1, 0, 1, 1, 0),
};
#define NUM_TRIAL_FIELDS ((int)(sizeof trial_fields / sizeof trial_fields[0]))

void nb_trial_config_default(nb_trial_config *cfg)
{
    if (!cfg) return;
    memset(cfg, 0, sizeof *cfg);
    nb__fields_default(trial_fields, NUM_TRIAL_FIELDS, cfg, 0);
    nb_biped_config_default(&cfg->biped);
}

/* Does push_seed seed anything: pushes, motor noise or sensor noise? */
static int seeded(const nb_trial_config *cfg)
{
    return cfg->push_dv_mps > 0 || cfg->output_noise > 0 || cfg->sensor_noise > 0;
}

static int steps_per_tick(const nb_trial_config *cfg)
{
    return (int)floor(cfg->control_period_s / cfg->biped.dt + 0.5);
}

nb_status nb_trial_config_validate(const nb_trial_config *cfg, char *msg, size_t msg_size)
{
    int n;
    if (!cfg) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "trial config: NULL");
    if (nb__fields_validate(trial_fields, NUM_TRIAL_FIELDS, cfg, "trial config: field ", msg, msg_size) != NB_OK ||
        nb__fields_validate(nb__biped_fields, nb__biped_num_fields, &cfg->biped, "trial config: field biped.", msg,
                            msg_size) != NB_OK ||
        nb__biped_config_check_pairs(&cfg->biped, "trial config: field biped.", msg, msg_size) != NB_OK)
        return NB_ERR_INVALID_ARG;
    if (cfg->bodies % 2 == 0)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "trial config: field bodies = %d must be odd (the own body and "
                       "pairs of taller and shorter ones)", cfg->bodies);
    if (cfg->clock_reset && !(cfg->clock_hz > 0))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "trial config: field clock_reset = 1 needs a clock (clock_hz > 0, "
                       "it is %g)", cfg->clock_hz);
    if (cfg->ankle_outputs && cfg->biped.ankle_stiffness > 0)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "trial config: field ankle_outputs = 1 needs servoed ankles, and "
                       "biped.ankle_stiffness = %g makes the sagittal ankles springs (set it to 0)", cfg->biped.ankle_stiffness);
    if (cfg->push_reseed && !seeded(cfg))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "trial config: field push_reseed = 1 reseeds the pushes and the "
                       "noise, and push_dv_mps = %g, output_noise = %g, sensor_noise = %g give none (set one > 0)",
                       cfg->push_dv_mps, cfg->output_noise, cfg->sensor_noise);
    if (cfg->gated_inputs && !(cfg->clock_hz > 0))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "trial config: field gated_inputs = 1 gates the inputs by the clock's "
                       "half and needs a clock (clock_hz > 0, it is %g)", cfg->clock_hz);
    if (cfg->judge_trials > 0 && !seeded(cfg))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "trial config: field judge_trials = %d judges the champion on that "
                       "many pushes' and noise's seeds, and push_dv_mps = %g, output_noise = %g, sensor_noise = %g give "
                       "none (set one > 0, or judge_trials to 0)", cfg->judge_trials, cfg->push_dv_mps, cfg->output_noise,
                       cfg->sensor_noise);
    n = steps_per_tick(cfg);
    if (cfg->control_period_s / cfg->biped.dt > 1e6 || n < 1)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "trial config: field control_period_s = %.17g out of range: "
                       "%.17g physics steps of %g s", cfg->control_period_s, cfg->control_period_s / cfg->biped.dt,
                       cfg->biped.dt);
    /* the controller runs every n physics steps: the period must be a whole number of steps */
    if (fabs(n * cfg->biped.dt - cfg->control_period_s) > 1e-9 * cfg->control_period_s)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                       "trial config: control_period_s %g is not a whole number of physics steps of %g s",
                       cfg->control_period_s, cfg->biped.dt);
    return NB_OK;
}

/* --------------------------------------------------------------- JSON (on lib/common's toolkit) */

static int nb__strcaseeq(const char *a, const char *b)
{
    for (; *a && *b; a++, b++) {
        char x = *a >= 'A' && *a <= 'Z' ? (char)(*a - 'A' + 'a') : *a, y = *b >= 'A' && *b <= 'Z' ? (char)(*b - 'A' + 'a') : *b;
        if (x != y) return 0;
    }
    return *a == *b;
}

/* The whole text must be one JSON object (nothing after it); its "trial" member, if any, in *tr. */
static nb_status parse_doc(const nb__jctx *c, const char *json, cJSON **out, const cJSON **tr)
{
    const cJSON *it;
    nb_status s = nb__jparse(c, json, out);
    *tr = NULL;
    if (s != NB_OK) return s;
    if (!cJSON_IsObject(*out))
        s = nb__jfail(c, NB_ERR_SCHEMA, "", "the document must be a JSON object");
    /* other members belong to other readers, but a misspelt "Trial" would pass silently */
    cJSON_ArrayForEach(it, *out)
        if (s == NB_OK && it->string && strcmp(it->string, "trial") != 0 && nb__strcaseeq(it->string, "trial"))
            s = nb__jfail(c, NB_ERR_SCHEMA, "", "member '%s' (the section is \"trial\")", it->string);
    *tr = cJSON_GetObjectItemCaseSensitive(*out, "trial");
    if (s == NB_OK && *tr && !cJSON_IsObject(*tr)) s = nb__jfail(c, NB_ERR_SCHEMA, "", "\"trial\" must be an object");
    if (s != NB_OK) {
        cJSON_Delete(*out);
        *out = NULL;
    }
    return s;
}

/* The members of tr (a "trial" object) into cfg, its "biped" object too. */
static nb_status read_trial(const nb__jctx *c, const cJSON *tr, nb_trial_config *cfg)
{
    static const char *const biped[] = {"biped", NULL};
    const cJSON *bp = cJSON_GetObjectItemCaseSensitive(tr, "biped");
    nb_status s = nb__fields_read(c, tr, "trial", trial_fields, NUM_TRIAL_FIELDS, cfg, biped);
    if (s == NB_OK && bp) s = nb__fields_read(c, bp, "trial.biped", nb__biped_fields, nb__biped_num_fields, &cfg->biped, NULL);
    return s;
}

static nb_status from_json(const nb__jctx *c, const char *json, nb_trial_config *cfg)
{
    cJSON *doc;
    const cJSON *tr;
    nb_trial_config tmp = *cfg;
    nb_status s = parse_doc(c, json, &doc, &tr);
    if (s == NB_OK && tr) s = read_trial(c, tr, &tmp);
    cJSON_Delete(doc);
    if (s == NB_OK && nb_trial_config_validate(&tmp, c->msg, c->msg_size) != NB_OK)
        s = NB_ERR_SCHEMA;   /* a document's field out of range */
    if (s == NB_OK) *cfg = tmp;
    return s;
}

nb_status nb_trial_config_from_json(const char *json, nb_trial_config *cfg, char *msg, size_t msg_size)
{
    nb__jctx c = nb__jctx_make("trial config", msg, msg_size);
    if (!json || !cfg) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_config_from_json: NULL argument");
    return from_json(&c, json, cfg);
}

/* The fields of table f missing from o: each later one set to what the first files ran with, any
 * other an error (recorded settings never fall back on today's defaults). */
static nb_status recorded_missing(const nb__jctx *c, const cJSON *o, const char *prefix, const nb__field *f, int n,
                                  void *base)
{
    int i;
    for (i = 0; i < n; i++) {
        if (cJSON_GetObjectItemCaseSensitive(o, f[i].name)) continue;
        if (!f[i].later)
            return nb__jfail(c, NB_ERR_SCHEMA, "trial", "recorded settings lack field '%s%s'", prefix, f[i].name);
        if (f[i].type == NB__FIELD_DOUBLE) *(double *)(void *)((char *)base + f[i].offset) = f[i].ran_with;
        else *(int *)(void *)((char *)base + f[i].offset) = (int)f[i].ran_with;
    }
    return NB_OK;
}

nb_status nb_trial_config_from_recorded_json(const char *json, nb_trial_config *cfg, char *msg, size_t msg_size)
{
    nb__jctx c = nb__jctx_make("trial config", msg, msg_size);
    nb_trial_config tmp;
    cJSON *doc;
    const cJSON *tr, *bp;
    nb_status s;
    if (!json || !cfg)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_config_from_recorded_json: NULL argument");
    nb_trial_config_default(&tmp);
    if ((s = parse_doc(&c, json, &doc, &tr)) != NB_OK) return s;
    /* every field that nb_trial_config_to_json writes must be there, except for the fields that did
     * not exist when the first files were written */
    if (!tr) s = nb__jfail(&c, NB_ERR_SCHEMA, "trial", "recorded settings missing");
    if (s == NB_OK) s = recorded_missing(&c, tr, "", trial_fields, NUM_TRIAL_FIELDS, &tmp);
    if (s == NB_OK && !(bp = cJSON_GetObjectItemCaseSensitive(tr, "biped")))
        s = nb__jfail(&c, NB_ERR_SCHEMA, "trial", "recorded settings lack field 'biped'");
    if (s == NB_OK && cJSON_IsObject(bp))
        s = recorded_missing(&c, bp, "biped.", nb__biped_fields, nb__biped_num_fields, &tmp.biped);
    cJSON_Delete(doc);
    if (s == NB_OK) s = from_json(&c, json, &tmp);
    if (s == NB_OK) *cfg = tmp;
    return s;
}

nb_status nb_trial_config_to_json(const nb_trial_config *cfg, char **json, char *msg, size_t msg_size)
{
    cJSON *o, *b;
    int bad;
    if (!cfg || !json) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_config_to_json: NULL argument");
    *json = NULL;
    o = cJSON_CreateObject();
    b = cJSON_CreateObject();
    bad = !o || !b || nb__fields_write(o, trial_fields, NUM_TRIAL_FIELDS, cfg) ||
          nb__fields_write(b, nb__biped_fields, nb__biped_num_fields, &cfg->biped);
    if (!bad && cJSON_AddItemToObject(o, "biped", b)) b = NULL;
    else bad = 1;
    if (!bad) *json = nb__json_print(o);
    cJSON_Delete(b);
    cJSON_Delete(o);
    if (!*json) return nb_fail(msg, msg_size, bad ? NB_ERR_INVALID_ARG : NB_ERR_NOMEM,
                               "nb_trial_config_to_json: %s", bad ? "a field is not a finite number (or out of memory)" : "out of memory");
    return NB_OK;
}

nb_status nb_trial_config_for_generation(const nb_trial_config *cfg, int generation, nb_trial_config *out,
                                        char *msg, size_t msg_size)
{
    nb_status s;
    if (!cfg || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_config_for_generation: cfg or out is NULL");
    if (generation < 0)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_config_for_generation: generation %d is negative", generation);
    if ((s = nb_trial_config_validate(cfg, msg, msg_size)) != NB_OK) return s;
    if (out != cfg) *out = *cfg;
    /* generation g's trials take seeds push_seed + g * push_trials + i, i < push_trials: new ones every generation */
    if (out->push_reseed)
        out->push_seed = (int)(((long long)out->push_seed + (long long)generation * out->push_trials) % 2147483648LL);
    return NB_OK;
}

nb_status nb_trial_config_for_judge(const nb_trial_config *cfg, nb_trial_config *out, char *msg, size_t msg_size)
{
    nb_status s;
    if (!cfg || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_config_for_judge: cfg or out is NULL");
    if ((s = nb_trial_config_validate(cfg, msg, msg_size)) != NB_OK) return s;
    if (out != cfg) *out = *cfg;
    if (out->judge_trials > 0) out->push_trials = out->judge_trials;
    return NB_OK;
}

double nb_harness_strength(int generation, int gens)
{
    if (gens <= 0 || generation >= gens) return 0.0;
    if (generation < 0) generation = 0;
    return 1.0 - sin(0.5 * M_PI * (double)generation / (double)gens);
}

const char *nb_distance_of_str(nb_distance_of d)
{
    switch (d) {
    case NB_DISTANCE_FOOT_AND_COM: return "hindmost_foot_and_com";
    case NB_DISTANCE_HINDMOST_FOOT: return "hindmost_foot";
    }
    return NULL;
}

const char *nb_termination_str(nb_termination t)
{
    switch (t) {
    case NB_TERM_RUNNING: return "running";
    case NB_TERM_TIME: return "time";
    case NB_TERM_FELL: return "fell";
    case NB_TERM_UNSTABLE: return "unstable";
    case NB_TERM_TOUCHED: return "touched";
    }
    return "unknown";
}

/* --------------------------------------------------------------- trial */

struct nb_trial {
    nb_trial_config cfg;
    nb_biped *biped;
    nb_controller *ctrl;
    nb_controller_state *cst;
    void *cmem;
    int steps_per_tick;
    double duration_s;     /* duration_s, or unassisted_duration_s without the harness */
    double start_x;        /* hindmost foot at the start */
    double start_com_x;    /* centre of mass at the start */
    double start_com_y;
    double waist0;         /* waist CoM height at the start */
    double targets[NB_CTRL_COUNT];
    double push_at_s;      /* the next push's time (push_dv_mps > 0), and its number (1 first) */
    int push_k;
    nb_rng noise;          /* output_noise > 0: the motor noise's stream (push_seed's) */
    nb_rng sensor_rng;     /* sensor_noise > 0: the sensor noise's stream (push_seed's) */
    nb_controller_scales scales;   /* the body's sensor scales (sensor_noise's units) */
    double ankle_sent[NB_BIPED_ANKLE_TARGETS];   /* the ankle targets last sent (noise included), 0.5 before */
    nb_trial_result res;
    char why[256];         /* why it ended as NB_TERM_UNSTABLE ("" otherwise): nb_trial_message */
};

static const unsigned kFeet = (1u << NB_SEG_FOOT_R) | (1u << NB_SEG_FOOT_L);

static double hindmost_foot_x(const nb_biped *b)
{
    double pr[3], pl[3], q[4];
    nb_biped_segment_pose(b, NB_SEG_FOOT_R, pr, q, NULL, 0);
    nb_biped_segment_pose(b, NB_SEG_FOOT_L, pl, q, NULL, 0);
    return pr[0] < pl[0] ? pr[0] : pl[0];
}

/* The k-th push (k >= 1) of push_seed's schedule: its time and its direction's angle, from one
 * stream per push, so that a push does not depend on the trial's length or on earlier pushes. */
static void push_of(const nb_trial_config *cfg, int k, double *at_s, double *angle)
{
    nb_rng r;
    nb_rng_seed(&r, (uint64_t)cfg->push_seed, 0x70757368ULL + (uint64_t)k);   /* "push" */
    *at_s = cfg->push_period_s * ((double)k + 0.5 * (nb_rng_uniform(&r) - 0.5));
    *angle = 6.283185307179586 * nb_rng_uniform(&r);
}

/* N(0, 1) by Box-Muller from two uniforms of the noise stream (the cosine branch only: one draw per
 * call, so a draw does not depend on how many came before it in pairs). */
static double noise_normal(nb_rng *r)
{
    double u1 = nb_rng_uniform(r), u2 = nb_rng_uniform(r);
    return sqrt(-2.0 * log(1.0 - u1)) * cos(6.283185307179586 * u2);   /* 1 - u1 in (0, 1] */
}

/* sensor_noise: adds the tick's draws to every sensor but the contacts, each in its network input's units */
static void add_sensor_noise(nb_trial *t, nb_biped_sensors *s)
{
    const double sd = t->cfg.sensor_noise;
    int i, k;
    for (i = 0; i < NB_CTRL_COUNT; i++) s->joint[i] += sd * noise_normal(&t->sensor_rng);
    for (i = 0; i < 2; i++)
        for (k = 0; k < 2; k++) s->foot_offset[i][k] += sd * t->scales.length * noise_normal(&t->sensor_rng);
    s->waist_height += sd * t->scales.waist_height * noise_normal(&t->sensor_rng);
    for (k = 0; k < 2; k++) s->com_vel[k] += sd * t->scales.speed * noise_normal(&t->sensor_rng);
    for (k = 0; k < 3; k++) s->waist_angles[k] += sd * noise_normal(&t->sensor_rng);
}

/* output_noise: adds the tick's draws to n targets in [0, 1], clipped */
static void add_noise(nb_trial *t, double *v, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        double x = v[i] + t->cfg.output_noise * noise_normal(&t->noise);
        v[i] = x < 0.0 ? 0.0 : x > 1.0 ? 1.0 : x;
    }
}

void nb_trial_destroy(nb_trial *t)
{
    if (!t) return;
    nb_biped_destroy(t->biped);
    nb_controller_destroy(t->ctrl);
    free(t->cmem);
    free(t);
}

nb_status nb_trial_create(const nb_genome *g, const nb_morph *m, const nb_trial_config *cfg, double harness,
                          nb_trial **out, char *msg, size_t msg_size)
{
    nb_trial *t;
    nb_controller_scales sc;
    double pos[3], q[4];
    size_t sz;
    nb_status s;
    int i;
    if (!g || !m || !cfg || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_create: NULL argument");
    *out = NULL;
    if (!isfinite(harness) || harness < 0 || harness > 1)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_create: harness %g outside [0, 1]", harness);
    s = nb_trial_config_validate(cfg, msg, msg_size);
    if (s != NB_OK) return s;
    t = (nb_trial *)calloc(1, sizeof *t);
    if (!t) return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_trial_create: out of memory");
    t->cfg = *cfg;
    t->steps_per_tick = steps_per_tick(cfg);
    t->duration_s = harness == 0 && cfg->unassisted_duration_s > 0 ? cfg->unassisted_duration_s : cfg->duration_s;
    if ((s = nb_controller_create(g, &t->ctrl, msg, msg_size)) != NB_OK) goto fail;
    if ((s = nb_controller_scales_for(m, &sc, msg, msg_size)) != NB_OK) goto fail;
    t->scales = sc;
    sz = nb_controller_state_size(t->ctrl);
    t->cmem = malloc(sz);
    if (!t->cmem) { s = nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_trial_create: out of memory"); goto fail; }
    if ((s = nb_controller_state_init(t->ctrl, &sc, t->cmem, sz, &t->cst, msg, msg_size)) != NB_OK) goto fail;
    if ((s = nb_controller_state_set_filter(t->cst, cfg->output_tau_s, cfg->control_period_s, msg, msg_size)) != NB_OK)
        goto fail;
    if (nb_controller_num_inputs(t->ctrl) != nb_controller_inputs_for_gated(cfg->clock_hz > 0, cfg->vestibular, cfg->gated_inputs)) {
        s = nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_create: the genome has %d inputs and the trial's clock_hz is %g, "
                    "vestibular %d%s (which need %d inputs)", nb_controller_num_inputs(t->ctrl), cfg->clock_hz, cfg->vestibular,
                    cfg->gated_inputs ? ", gated_inputs 1" : "",
                    nb_controller_inputs_for_gated(cfg->clock_hz > 0, cfg->vestibular, cfg->gated_inputs));
        goto fail;
    }
    if (nb_controller_num_outputs(t->ctrl) != nb_controller_outputs_for(cfg->ankle_outputs)) {
        s = nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_create: the genome has %d outputs and the trial's ankle_outputs "
                    "is %d (which needs %d outputs)", nb_controller_num_outputs(t->ctrl), cfg->ankle_outputs,
                    nb_controller_outputs_for(cfg->ankle_outputs));
        goto fail;
    }
    if ((s = nb_controller_state_set_clock(t->cst, cfg->clock_hz, cfg->control_period_s, msg, msg_size)) != NB_OK)
        goto fail;
    if ((s = nb_controller_state_set_clock_reset(t->cst, cfg->clock_reset, msg, msg_size)) != NB_OK) goto fail;
    if ((s = nb_biped_create(m, &cfg->biped, &t->biped, msg, msg_size)) != NB_OK) goto fail;
    if ((s = nb_biped_set_harness(t->biped, harness, NULL, 0)) != NB_OK) { nb_fail(msg, msg_size, s, "nb_trial_create: harness refused"); goto fail; }
    t->start_x = hindmost_foot_x(t->biped);
    nb_biped_com(t->biped, pos, NULL, NULL, 0);
    t->start_com_x = pos[0];
    t->start_com_y = pos[1];
    nb_biped_segment_pose(t->biped, NB_SEG_WAIST, pos, q, NULL, 0);
    t->waist0 = pos[2];
    for (i = 0; i < NB_CTRL_COUNT; i++) t->targets[i] = 0.5;
    for (i = 0; i < NB_BIPED_ANKLE_TARGETS; i++) t->ankle_sent[i] = 0.5;
    if (cfg->push_dv_mps > 0) {
        double angle;
        t->push_k = 1;
        push_of(cfg, 1, &t->push_at_s, &angle);
    }
    if (cfg->output_noise > 0) nb_rng_seed(&t->noise, (uint64_t)cfg->push_seed, 0x6e6f697365ULL);   /* "noise" */
    if (cfg->sensor_noise > 0) nb_rng_seed(&t->sensor_rng, (uint64_t)cfg->push_seed, 0x73656e736f72ULL);   /* "sensor" */
    t->res.fitness = cfg->k_d * cfg->epsilon;
    t->res.termination = NB_TERM_RUNNING;
    *out = t;
    return NB_OK;
fail:
    nb_trial_destroy(t);
    return s;
}

nb_status nb_trial_tick(nb_trial *t, int *done, char *msg, size_t msg_size)
{
    nb_biped_sensors sen;
    nb_status s;
    int k;
    if (!t) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_tick: t is NULL");
    if (t->res.termination != NB_TERM_RUNNING) { if (done) *done = 1; return NB_OK; }
    nb_biped_sensors_get(t->biped, &sen, NULL, 0);
    if (t->cfg.sensor_noise > 0) add_sensor_noise(t, &sen);
    s = nb_controller_step(t->cst, &sen, t->targets, t->why, sizeof t->why);
    if (s == NB_OK && t->cfg.output_noise > 0) add_noise(t, t->targets, NB_CTRL_COUNT);
    if (s == NB_OK) s = nb_biped_set_targets(t->biped, t->targets, t->why, sizeof t->why);
    if (s == NB_OK && t->cfg.ankle_outputs) {
        double ank[NB_BIPED_ANKLE_TARGETS];
        nb_controller_ankle_targets(t->cst, ank, NULL, 0);
        if (t->cfg.output_noise > 0) add_noise(t, ank, NB_BIPED_ANKLE_TARGETS);
        s = nb_biped_set_ankle_targets(t->biped, ank, t->why, sizeof t->why);
        if (s == NB_OK) memcpy(t->ankle_sent, ank, sizeof ank);
    }
    if (s != NB_OK) {
        /* Non-finite sensors: the simulation has diverged. */
        t->res.termination = NB_TERM_UNSTABLE;
        t->res.fitness = t->cfg.k_d * t->cfg.epsilon;
        t->res.distance_m = 0.0;
        t->res.duration_s = nb_biped_time(t->biped);
        if (done) *done = 1;
        return NB_OK;
    }
    t->res.ticks++;
    for (k = 0; k < t->steps_per_tick; k++) {
        double pos[3], q[4], d;
        int low;
        if (t->push_k > 0 && nb_biped_time(t->biped) >= t->push_at_s - 1e-9) {   /* a seeded push, then the next */
            nb_body_spec sp;
            double angle, at, j[3], mass;
            push_of(&t->cfg, t->push_k, &at, &angle);
            nb_biped_spec(t->biped, &sp, NULL, 0);
            mass = sp.total_mass;
            j[0] = t->cfg.push_dv_mps * mass * cos(angle);
            j[1] = t->cfg.push_dv_mps * mass * sin(angle);
            j[2] = 0.0;
            nb_biped_push(t->biped, NB_SEG_TRUNK, j, NULL, 0);
            t->push_k++;
            push_of(&t->cfg, t->push_k, &t->push_at_s, &angle);
        }
        if (nb_biped_step(t->biped, t->why, sizeof t->why) != NB_OK) {
            t->res.termination = NB_TERM_UNSTABLE;
            t->res.fitness = t->cfg.k_d * t->cfg.epsilon;
            t->res.distance_m = 0.0;   /* a diverged simulation walked nowhere */
            t->res.duration_s = nb_biped_time(t->biped);
            break;
        }
        nb_biped_segment_pose(t->biped, NB_SEG_WAIST, pos, q, NULL, 0);
        low = pos[2] < t->cfg.fall_fraction * t->waist0;
        if (low || (t->cfg.fall_on_touch && (nb_biped_ground_mask(t->biped) & ~kFeet) != 0)) {
            /* Fell: keep the fitness of the previous step (already in res). */
            t->res.termination = low ? NB_TERM_FELL : NB_TERM_TOUCHED;
            t->res.duration_s = nb_biped_time(t->biped);
            break;
        }
        d = hindmost_foot_x(t->biped) - t->start_x;
        if (t->cfg.distance_of == NB_DISTANCE_FOOT_AND_COM) {
            double c;
            nb_biped_com(t->biped, pos, NULL, NULL, 0);
            c = pos[0] - t->start_com_x;
            if (c < d) d = c;
        }
        t->res.distance_m = d;
        t->res.duration_s = nb_biped_time(t->biped);
        if (t->cfg.speed_cap_mps > 0 && d > t->cfg.speed_cap_mps * t->res.duration_s)
            d = t->cfg.speed_cap_mps * t->res.duration_s;   /* the credited distance: at most the cap's speed for the time so far */
        t->res.fitness = t->cfg.k_d * ((d > t->cfg.epsilon ? d : t->cfg.epsilon) + t->cfg.upright_bonus_mps * t->res.duration_s);
        if (t->cfg.upright_weight > 0) {   /* the share of the trial spent upright, to the weight's power */
            double u = t->res.duration_s / t->duration_s;
            t->res.fitness *= pow(u < 1.0 ? u : 1.0, t->cfg.upright_weight);
        }
        if (t->res.path_samples < NB_TRIAL_PATH_MAX &&
            t->res.duration_s >= NB_TRIAL_PATH_PERIOD_S * (t->res.path_samples + 1) - 1e-9) {
            nb_biped_com(t->biped, pos, NULL, NULL, 0);   /* the path: once a second, not a hot path */
            t->res.path_m[t->res.path_samples][0] = pos[0] - t->start_com_x;
            t->res.path_m[t->res.path_samples][1] = pos[1] - t->start_com_y;
            t->res.path_samples++;
        }
        if (t->res.duration_s >= t->duration_s - 1e-9) {
            t->res.termination = NB_TERM_TIME;
            break;
        }
    }
    if (done) *done = t->res.termination != NB_TERM_RUNNING;
    return NB_OK;
}

void nb_trial_result_get(const nb_trial *t, nb_trial_result *out)
{
    if (t && out) *out = t->res;
}

const nb_biped *nb_trial_biped(const nb_trial *t) { return t ? t->biped : NULL; }

const char *nb_trial_message(const nb_trial *t)
{
    return t && t->res.termination == NB_TERM_UNSTABLE ? t->why : t ? "" : NULL;
}

void nb_trial_targets(const nb_trial *t, double targets01[NB_CTRL_COUNT])
{
    if (t && targets01) memcpy(targets01, t->targets, sizeof t->targets);
}

void nb_trial_ankle_targets(const nb_trial *t, double out01[NB_BIPED_ANKLE_TARGETS])
{
    int i;
    if (!out01) return;
    if (t) memcpy(out01, t->ankle_sent, sizeof t->ankle_sent);   /* 0.5 each before a step, or without the ankles */
    else for (i = 0; i < NB_BIPED_ANKLE_TARGETS; i++) out01[i] = 0.5;
}

int nb_trial_path_samples(double duration_s)
{
    double n = isfinite(duration_s) ? floor(duration_s / NB_TRIAL_PATH_PERIOD_S + 1e-9) : 0.0;
    return n < 1 ? 1 : n > NB_TRIAL_PATH_MAX ? NB_TRIAL_PATH_MAX : (int)n;
}

nb_status nb_trial_result_behaviour(const nb_trial_result *r, int samples, double *out, char *msg, size_t msg_size)
{
    double x = 0.0, y = 0.0;
    int i, n;
    if (!r || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_result_behaviour: r or out is NULL");
    if (samples < 1 || samples > NB_TRIAL_PATH_MAX)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_result_behaviour: samples %d outside 1..%d", samples,
                       NB_TRIAL_PATH_MAX);
    if (r->path_samples < 0 || r->path_samples > NB_TRIAL_PATH_MAX)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_result_behaviour: path_samples %d outside 0..%d",
                       r->path_samples, NB_TRIAL_PATH_MAX);
    n = r->path_samples < samples ? r->path_samples : samples;
    for (i = 0; i < samples; i++) {
        if (i < n) { x = r->path_m[i][0]; y = r->path_m[i][1]; }
        out[2 * i] = x;
        out[2 * i + 1] = y;
    }
    return NB_OK;
}

static nb_status run_one(const nb_genome *g, const nb_morph *m, const nb_trial_config *cfg, double harness,
                         nb_trial_result *out, char *msg, size_t msg_size)
{
    nb_trial *t;
    int done = 0;
    nb_status s = nb_trial_create(g, m, cfg, harness, &t, msg, msg_size);
    if (s != NB_OK) return s;
    while (!done && (s = nb_trial_tick(t, &done, msg, msg_size)) == NB_OK) {}
    if (out) nb_trial_result_get(t, out);
    nb_trial_destroy(t);
    return s;
}

nb_status nb_trial_body_height(const nb_morph *m, const nb_trial_config *cfg, int k, double *height_m, char *msg,
                               size_t msg_size)
{
    nb_morph lo, hi;
    nb_status s;
    int half, j;
    if (!m || !cfg || !height_m) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_body_height: NULL argument");
    if (k < 0 || k >= cfg->bodies || cfg->bodies % 2 == 0)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_body_height: body %d of %d (an odd count)", k, cfg->bodies);
    if (k == 0) { *height_m = m->height_m; return NB_OK; }
    /* the sex's stature SD from its P5 and P95 (the tables' normal-quantile interpolation) */
    if ((s = nb_morph_from_percentiles(m->sex, 5, 50, 50, &lo, msg, msg_size)) != NB_OK ||
        (s = nb_morph_from_percentiles(m->sex, 95, 50, 50, &hi, msg, msg_size)) != NB_OK)
        return s;
    half = (cfg->bodies - 1) / 2;
    j = (k + 1) / 2;   /* 1, 1, 2, 2, ...: shorter for odd k, taller for even */
    *height_m = m->height_m + (k % 2 ? -1.0 : 1.0) * cfg->bodies_spread_sd * (double)j / (double)half *
                                  (hi.height_m - lo.height_m) / (2.0 * 1.6448536269514722);
    return NB_OK;
}

nb_status nb_trial_run(const nb_genome *g, const nb_morph *m, const nb_trial_config *cfg, double harness,
                       nb_trial_result *out, char *msg, size_t msg_size)
{
    nb_trial_result own, r;
    double sum = 0, worst = 0;
    nb_status s;
    int k, p, pushes;
    if (!cfg || !m) return run_one(g, m, cfg, harness, out, msg, msg_size);   /* which refuses a NULL */
    pushes = seeded(cfg) && cfg->push_trials > 1 ? cfg->push_trials : 1;
    if (cfg->bodies <= 1 && pushes == 1) return run_one(g, m, cfg, harness, out, msg, msg_size);
    for (k = 0; k < (cfg->bodies > 1 ? cfg->bodies : 1); k++) {
        nb_morph o = *m;
        if (k > 0) {   /* the same mass and breadth at another stature */
            double h;
            if ((s = nb_trial_body_height(m, cfg, k, &h, msg, msg_size)) != NB_OK ||
                (s = nb_morph_from_measures(m->sex, h, m->mass_kg, m->breadth_m, &o, msg, msg_size)) != NB_OK)
                return s;
        }
        for (p = 0; p < pushes; p++) {   /* the pushes (and noise) of seeds push_seed, push_seed + 1, ... */
            nb_trial_config c = *cfg;
            c.push_seed = (int)(((long long)cfg->push_seed + p) % 2147483648LL);
            if ((s = run_one(g, k ? &o : m, &c, harness, &r, msg, msg_size)) != NB_OK) return s;
            if (k == 0 && p == 0) { own = r; sum = worst = r.fitness; continue; }
            sum += r.fitness;
            if (r.fitness < worst) worst = r.fitness;
        }
    }
    own.fitness = cfg->bodies_min ? worst : sum / ((cfg->bodies > 1 ? cfg->bodies : 1) * pushes);
    if (out) *out = own;
    return NB_OK;
}
