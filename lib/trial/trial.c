/* A walking trial (paper §IV-B, §IV-C) and its configuration. */
#include "neatbiped/trial.h"
#include "neatbiped/io.h"
#include "nb_internal.h"

#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

void nb_trial_config_default(nb_trial_config *cfg)
{
    if (!cfg) return;
    memset(cfg, 0, sizeof *cfg);
    cfg->duration_s = 15.0;
    cfg->control_period_s = 0.07;
    cfg->k_d = 1.0;
    cfg->epsilon = 0.001;
    cfg->fall_fraction = 0.5;
    cfg->harness_gens = 150;
    cfg->distance_of = NB_DISTANCE_FOOT_AND_COM;
    cfg->fall_on_touch = 1;
    nb_biped_config_default(&cfg->biped);
}

static int steps_per_tick(const nb_trial_config *cfg)
{
    return (int)floor(cfg->control_period_s / cfg->biped.dt + 0.5);
}

nb_status nb_trial_config_validate(const nb_trial_config *cfg, char *msg, size_t msg_size)
{
    int n;
    if (!cfg) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "trial config: NULL");
#define NB_CHECK(cond, field, val) \
    if (!(cond)) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "trial config: field '%s' out of range: %g", field, (double)(val))
    NB_CHECK(isfinite(cfg->duration_s) && cfg->duration_s > 0 && cfg->duration_s <= 3600, "duration_s", cfg->duration_s);
    NB_CHECK(isfinite(cfg->control_period_s) && cfg->control_period_s > 0 && cfg->control_period_s <= 1,
             "control_period_s", cfg->control_period_s);
    NB_CHECK(isfinite(cfg->k_d) && cfg->k_d > 0, "k_d", cfg->k_d);
    NB_CHECK(isfinite(cfg->epsilon) && cfg->epsilon > 0 && cfg->epsilon < 1, "epsilon", cfg->epsilon);
    NB_CHECK(isfinite(cfg->fall_fraction) && cfg->fall_fraction > 0 && cfg->fall_fraction < 1, "fall_fraction",
             cfg->fall_fraction);
    NB_CHECK(cfg->harness_gens >= 0 && cfg->harness_gens <= 1000000, "harness_gens", cfg->harness_gens);
    NB_CHECK(nb_distance_of_str(cfg->distance_of) != NULL, "distance_of", cfg->distance_of);
    NB_CHECK(cfg->fall_on_touch == 0 || cfg->fall_on_touch == 1, "fall_on_touch", cfg->fall_on_touch);
    NB_CHECK(isfinite(cfg->unassisted_duration_s) && cfg->unassisted_duration_s >= 0 && cfg->unassisted_duration_s <= 3600,
             "unassisted_duration_s", cfg->unassisted_duration_s);
    NB_CHECK(isfinite(cfg->output_tau_s) && cfg->output_tau_s >= 0 && cfg->output_tau_s <= 10, "output_tau_s",
             cfg->output_tau_s);
    if (nb_biped_config_validate(&cfg->biped, msg, msg_size) != NB_OK) return NB_ERR_INVALID_ARG;
    NB_CHECK(cfg->control_period_s / cfg->biped.dt <= 1e6, "control_period_s", cfg->control_period_s);
    n = steps_per_tick(cfg);
    NB_CHECK(n >= 1, "control_period_s", cfg->control_period_s);
    /* the controller runs every n physics steps: the period must be a whole number of steps */
    if (fabs(n * cfg->biped.dt - cfg->control_period_s) > 1e-9 * cfg->control_period_s)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                       "trial config: control_period_s %g is not a whole number of physics steps of %g s",
                       cfg->control_period_s, cfg->biped.dt);
#undef NB_CHECK
    return NB_OK;
}

/* --------------------------------------------------------------- JSON */

typedef struct { const char *name; double *d; int *i; } nb_field;

/* The numeric fields f of obj; any other member is an error unless its name is in others (a
 * NULL-terminated list of the members the caller reads itself). */
static nb_status read_fields(const cJSON *obj, const char *where, nb_field *f, size_t nf, const char *const *others,
                             char *msg, size_t msg_size)
{
    const cJSON *it;
    size_t k;
    if (!cJSON_IsObject(obj))
        return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "%s: expected an object", where);
    cJSON_ArrayForEach(it, obj) {
        int found = 0;
        for (k = 0; k < nf; k++) {
            if (strcmp(it->string, f[k].name) != 0) continue;
            found = 1;
            if (!cJSON_IsNumber(it) || !isfinite(it->valuedouble))
                return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "%s: field '%s' must be a finite number", where, it->string);
            if (f[k].d) *f[k].d = it->valuedouble;
            else {
                if (it->valuedouble != floor(it->valuedouble) || fabs(it->valuedouble) > 2e9)
                    return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "%s: field '%s' must be an integer, got %g", where,
                                   it->string, it->valuedouble);
                *f[k].i = (int)it->valuedouble;
            }
        }
        for (k = 0; !found && others && others[k]; k++)
            found = strcmp(it->string, others[k]) == 0;
        if (!found)
            return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "%s: unknown field '%s'", where, it->string);
    }
    return NB_OK;
}

static int nb__strcaseeq(const char *a, const char *b)
{
    for (; *a && *b; a++, b++) {
        char x = *a >= 'A' && *a <= 'Z' ? (char)(*a - 'A' + 'a') : *a, y = *b >= 'A' && *b <= 'Z' ? (char)(*b - 'A' + 'a') : *b;
        if (x != y) return 0;
    }
    return *a == *b;
}

/* The whole text must be one JSON object (nothing after it); a parse error gives its line and column. */
static nb_status parse_doc(const char *json, cJSON **out, char *msg, size_t msg_size)
{
    const char *end = NULL;
    cJSON *doc = cJSON_ParseWithOpts(json, &end, 1);
    *out = NULL;
    if (!doc) {
        long line = 1, col = 1;
        const char *p;
        for (p = json; end && p < end && *p; p++) {
            if (*p == '\n') { line++; col = 1; }
            else col++;
        }
        return nb_fail(msg, msg_size, NB_ERR_PARSE, "trial config: malformed JSON at line %ld column %ld", line, col);
    }
    if (!cJSON_IsObject(doc)) {
        cJSON_Delete(doc);
        return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "trial config: the document must be a JSON object");
    }
    {   /* two members of one name: cJSON would take the first, Python the last */
        char where[256] = "";
        const char *name = NULL;
        int r = nb__json_duplicate_member(doc, where, sizeof where, &name);
        if (r != 0) {
            nb_status s = r < 0 ? nb_fail(msg, msg_size, NB_ERR_NOMEM, "trial config: out of memory")
                                : nb_fail(msg, msg_size, NB_ERR_PARSE, "trial config: %s%sduplicate member \"%.60s\"", where,
                                          where[0] ? ": " : "", name);
            cJSON_Delete(doc);
            return s;
        }
    }
    *out = doc;
    return NB_OK;
}

nb_status nb_trial_config_from_json(const char *json, nb_trial_config *cfg, char *msg, size_t msg_size)
{
    cJSON *doc;
    const cJSON *tr, *bp;
    nb_trial_config tmp;
    nb_status s = NB_OK;
    if (!json || !cfg) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_config_from_json: NULL argument");
    if ((s = parse_doc(json, &doc, msg, msg_size)) != NB_OK) return s;
    tmp = *cfg;
    tr = cJSON_GetObjectItemCaseSensitive(doc, "trial");
    {   /* other members belong to other readers, but a misspelt "Trial" would pass silently */
        const cJSON *it;
        cJSON_ArrayForEach(it, doc)
            if (it->string && strcmp(it->string, "trial") != 0 && nb__strcaseeq(it->string, "trial"))
                s = nb_fail(msg, msg_size, NB_ERR_SCHEMA, "trial config: member '%s' (the section is \"trial\")", it->string);
    }
    if (s == NB_OK && tr && !cJSON_IsObject(tr))
        s = nb_fail(msg, msg_size, NB_ERR_SCHEMA, "trial config: \"trial\" must be an object");
    if (s == NB_OK && tr) {
        nb_field f[] = {
            {"duration_s", &tmp.duration_s, NULL}, {"control_period_s", &tmp.control_period_s, NULL},
            {"k_d", &tmp.k_d, NULL}, {"epsilon", &tmp.epsilon, NULL}, {"fall_fraction", &tmp.fall_fraction, NULL},
            {"harness_gens", NULL, &tmp.harness_gens},
            {"unassisted_duration_s", &tmp.unassisted_duration_s, NULL}, {"output_tau_s", &tmp.output_tau_s, NULL},
        };
        const cJSON *dof = cJSON_GetObjectItemCaseSensitive(tr, "distance_of");
        const cJSON *fot = cJSON_GetObjectItemCaseSensitive(tr, "fall_on_touch");
        static const char *const others[] = {"biped", "distance_of", "fall_on_touch", NULL};
        s = read_fields(tr, "trial", f, sizeof f / sizeof f[0], others, msg, msg_size);
        if (s == NB_OK && dof) {
            if (cJSON_IsString(dof) && strcmp(dof->valuestring, "hindmost_foot_and_com") == 0)
                tmp.distance_of = NB_DISTANCE_FOOT_AND_COM;
            else if (cJSON_IsString(dof) && strcmp(dof->valuestring, "hindmost_foot") == 0)
                tmp.distance_of = NB_DISTANCE_HINDMOST_FOOT;
            else
                s = nb_fail(msg, msg_size, NB_ERR_SCHEMA,
                            "trial: field 'distance_of' must be \"hindmost_foot_and_com\" or \"hindmost_foot\"");
        }
        if (s == NB_OK && fot) {
            if (cJSON_IsBool(fot)) tmp.fall_on_touch = cJSON_IsTrue(fot) ? 1 : 0;
            else s = nb_fail(msg, msg_size, NB_ERR_SCHEMA, "trial: field 'fall_on_touch' must be true or false");
        }
        bp = cJSON_GetObjectItemCaseSensitive(tr, "biped");
        if (s == NB_OK && bp) {
            nb_field g[] = {
                {"dt", &tmp.biped.dt, NULL}, {"solver_iterations", NULL, &tmp.biped.solver_iterations},
                {"friction", &tmp.biped.friction, NULL}, {"pd_gain", &tmp.biped.pd_gain, NULL},
                {"harness_lateral", &tmp.biped.harness_lateral, NULL},
                {"harness_vertical", &tmp.biped.harness_vertical, NULL},
                {"harness_torsional", &tmp.biped.harness_torsional, NULL},
                {"harness_weight_support", &tmp.biped.harness_weight_support, NULL},
                {"torque_scale", &tmp.biped.torque_scale, NULL},
                {"linear_damping", &tmp.biped.linear_damping, NULL},
                {"angular_damping", &tmp.biped.angular_damping, NULL},
                {"max_servo_speed", &tmp.biped.max_servo_speed, NULL},
                {"limit_erp", &tmp.biped.limit_erp, NULL},
                {"joint_erp", &tmp.biped.joint_erp, NULL},
                {"split_impulse", NULL, &tmp.biped.split_impulse},
                {"warmstart", &tmp.biped.warmstart, NULL},
                {"contact_multipoint", NULL, &tmp.biped.contact_multipoint},
                {"ankle_stiffness", &tmp.biped.ankle_stiffness, NULL},
                {"ankle_damping", &tmp.biped.ankle_damping, NULL},
            };
            s = read_fields(bp, "trial.biped", g, sizeof g / sizeof g[0], NULL, msg, msg_size);
        }
    }
    cJSON_Delete(doc);
    if (s == NB_OK && nb_trial_config_validate(&tmp, msg, msg_size) != NB_OK)
        s = NB_ERR_SCHEMA;   /* a document's field out of range */
    if (s == NB_OK) *cfg = tmp;
    return s;
}

/* Fields added after the first recorded files, and what those files ran with. */
static int later_field(const char *name, nb_trial_config *ran_with)
{
    if (strcmp(name, "distance_of") == 0) { ran_with->distance_of = NB_DISTANCE_HINDMOST_FOOT; return 1; }
    if (strcmp(name, "fall_on_touch") == 0) { ran_with->fall_on_touch = 0; return 1; }
    /* before it, the vertical support was uncapped; 10 body weights is the most the field takes */
    if (strcmp(name, "biped.harness_weight_support") == 0) { ran_with->biped.harness_weight_support = 10.0; return 1; }
    if (strcmp(name, "unassisted_duration_s") == 0) { ran_with->unassisted_duration_s = 0.0; return 1; }
    if (strcmp(name, "output_tau_s") == 0) { ran_with->output_tau_s = 0.0; return 1; }
    /* physics v1 (nb_biped_config_default_v1): dt and solver_iterations are in every recorded file */
    if (strcmp(name, "biped.joint_erp") == 0) { ran_with->biped.joint_erp = 0.2; return 1; }
    if (strcmp(name, "biped.split_impulse") == 0) { ran_with->biped.split_impulse = 1; return 1; }
    if (strcmp(name, "biped.warmstart") == 0) { ran_with->biped.warmstart = 0.85; return 1; }
    if (strcmp(name, "biped.contact_multipoint") == 0) { ran_with->biped.contact_multipoint = 0; return 1; }
    if (strcmp(name, "biped.ankle_stiffness") == 0) { ran_with->biped.ankle_stiffness = 0; return 1; }
    if (strcmp(name, "biped.ankle_damping") == 0) { ran_with->biped.ankle_damping = 0; return 1; }
    return 0;
}

nb_status nb_trial_config_from_recorded_json(const char *json, nb_trial_config *cfg, char *msg, size_t msg_size)
{
    nb_trial_config tmp;
    cJSON *doc, *ref = NULL;
    const cJSON *tr, *it;
    char *dj = NULL;
    nb_status s = NB_OK;
    if (!json || !cfg)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_config_from_recorded_json: NULL argument");
    nb_trial_config_default(&tmp);
    if ((s = parse_doc(json, &doc, msg, msg_size)) != NB_OK) return s;
    tr = cJSON_GetObjectItemCaseSensitive(doc, "trial");
    /* every field that nb_trial_config_to_json writes must be there: recorded settings never fall
     * back on today's defaults, except for the fields that did not exist when they were written */
    if (!cJSON_IsObject(tr)) s = nb_fail(msg, msg_size, NB_ERR_SCHEMA, "trial: recorded settings missing");
    if (s == NB_OK && (nb_trial_config_to_json(&tmp, &dj, msg, msg_size) != NB_OK || !(ref = cJSON_Parse(dj))))
        s = nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_trial_config_from_recorded_json: out of memory");
    if (s == NB_OK) {
        cJSON_ArrayForEach(it, ref) {
            const cJSON *mine = cJSON_GetObjectItemCaseSensitive(tr, it->string), *sub;
            if (!mine && later_field(it->string, &tmp)) continue;
            if (!mine) {
                s = nb_fail(msg, msg_size, NB_ERR_SCHEMA, "trial: recorded settings lack field '%s'", it->string);
                break;
            }
            if (cJSON_IsObject(it))
                cJSON_ArrayForEach(sub, it) {
                    char full[96];
                    snprintf(full, sizeof full, "%s.%s", it->string, sub->string);
                    if (s == NB_OK && !cJSON_GetObjectItemCaseSensitive(mine, sub->string) && !later_field(full, &tmp))
                        s = nb_fail(msg, msg_size, NB_ERR_SCHEMA, "trial: recorded settings lack field '%s'", full);
                }
            if (s != NB_OK) break;
        }
    }
    nb_free(dj);
    cJSON_Delete(ref);
    cJSON_Delete(doc);
    if (s == NB_OK) s = nb_trial_config_from_json(json, &tmp, msg, msg_size);
    if (s == NB_OK) *cfg = tmp;
    return s;
}

/* A double as a raw JSON number that reads back to the same bits: %.17g, with '.' as the decimal
 * point whatever the host's locale. */
static int add_num(cJSON *o, const char *name, double v)
{
    char buf[40], *q;
    cJSON *x;
    if (!isfinite(v)) return -1;   /* JSON has no NaN or infinity */
    snprintf(buf, sizeof buf, "%.17g", v);
    for (q = buf; *q; q++)
        if (!((*q >= '0' && *q <= '9') || *q == '-' || *q == '+' || *q == 'e' || *q == 'E'))
            *q = '.';
    x = cJSON_CreateRaw(buf);
    if (!x || !cJSON_AddItemToObject(o, name, x)) {
        cJSON_Delete(x);
        return -1;
    }
    return 0;
}

nb_status nb_trial_config_to_json(const nb_trial_config *cfg, char **json, char *msg, size_t msg_size)
{
    cJSON *o, *b;
    int bad;
    if (!cfg || !json) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_trial_config_to_json: NULL argument");
    *json = NULL;
    o = cJSON_CreateObject();
    b = cJSON_CreateObject();
    bad = !o || !b;
    bad = bad || add_num(o, "duration_s", cfg->duration_s) || add_num(o, "control_period_s", cfg->control_period_s) ||
          add_num(o, "k_d", cfg->k_d) || add_num(o, "epsilon", cfg->epsilon) ||
          add_num(o, "fall_fraction", cfg->fall_fraction) || add_num(o, "harness_gens", cfg->harness_gens) ||
          add_num(o, "unassisted_duration_s", cfg->unassisted_duration_s) || add_num(o, "output_tau_s", cfg->output_tau_s);
    bad = bad || !nb_distance_of_str(cfg->distance_of) ||
          !cJSON_AddStringToObject(o, "distance_of", nb_distance_of_str(cfg->distance_of)) ||
          !cJSON_AddBoolToObject(o, "fall_on_touch", cfg->fall_on_touch != 0);
    bad = bad || add_num(b, "dt", cfg->biped.dt) || add_num(b, "solver_iterations", cfg->biped.solver_iterations) ||
          add_num(b, "friction", cfg->biped.friction) || add_num(b, "pd_gain", cfg->biped.pd_gain) ||
          add_num(b, "harness_lateral", cfg->biped.harness_lateral) ||
          add_num(b, "harness_vertical", cfg->biped.harness_vertical) ||
          add_num(b, "harness_torsional", cfg->biped.harness_torsional) ||
          add_num(b, "harness_weight_support", cfg->biped.harness_weight_support) ||
          add_num(b, "torque_scale", cfg->biped.torque_scale) ||
          add_num(b, "linear_damping", cfg->biped.linear_damping) ||
          add_num(b, "angular_damping", cfg->biped.angular_damping) ||
          add_num(b, "max_servo_speed", cfg->biped.max_servo_speed) || add_num(b, "limit_erp", cfg->biped.limit_erp) ||
          add_num(b, "joint_erp", cfg->biped.joint_erp) || add_num(b, "split_impulse", cfg->biped.split_impulse) ||
          add_num(b, "warmstart", cfg->biped.warmstart) || add_num(b, "contact_multipoint", cfg->biped.contact_multipoint) ||
          add_num(b, "ankle_stiffness", cfg->biped.ankle_stiffness) || add_num(b, "ankle_damping", cfg->biped.ankle_damping);
    if (!bad && cJSON_AddItemToObject(o, "biped", b)) b = NULL;
    else bad = 1;
    if (!bad) *json = nb__json_print(o);
    cJSON_Delete(b);
    cJSON_Delete(o);
    if (!*json) return nb_fail(msg, msg_size, bad ? NB_ERR_INVALID_ARG : NB_ERR_NOMEM,
                               "nb_trial_config_to_json: %s", bad ? "a field is not a finite number (or out of memory)" : "out of memory");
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
    double waist0;         /* waist CoM height at the start */
    double targets[NB_CTRL_COUNT];
    nb_trial_result res;
};

static const unsigned kFeet = (1u << NB_SEG_FOOT_R) | (1u << NB_SEG_FOOT_L);

static double hindmost_foot_x(const nb_biped *b)
{
    double pr[3], pl[3], q[4];
    nb_biped_segment_pose(b, NB_SEG_FOOT_R, pr, q);
    nb_biped_segment_pose(b, NB_SEG_FOOT_L, pl, q);
    return pr[0] < pl[0] ? pr[0] : pl[0];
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
    sz = nb_controller_state_size(t->ctrl);
    t->cmem = malloc(sz);
    if (!t->cmem) { s = nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_trial_create: out of memory"); goto fail; }
    if ((s = nb_controller_state_init(t->ctrl, &sc, t->cmem, sz, &t->cst, msg, msg_size)) != NB_OK) goto fail;
    if ((s = nb_controller_state_set_filter(t->cst, cfg->output_tau_s, cfg->control_period_s, msg, msg_size)) != NB_OK)
        goto fail;
    if ((s = nb_biped_create(m, &cfg->biped, &t->biped, msg, msg_size)) != NB_OK) goto fail;
    if ((s = nb_biped_set_harness(t->biped, harness)) != NB_OK) { nb_fail(msg, msg_size, s, "nb_trial_create: harness refused"); goto fail; }
    t->start_x = hindmost_foot_x(t->biped);
    nb_biped_com(t->biped, pos, NULL);
    t->start_com_x = pos[0];
    nb_biped_segment_pose(t->biped, NB_SEG_WAIST, pos, q);
    t->waist0 = pos[2];
    for (i = 0; i < NB_CTRL_COUNT; i++) t->targets[i] = 0.5;
    t->res.fitness = cfg->k_d * cfg->epsilon;
    t->res.termination = NB_TERM_RUNNING;
    *out = t;
    return NB_OK;
fail:
    nb_trial_destroy(t);
    return s;
}

nb_status nb_trial_tick(nb_trial *t, int *done)
{
    nb_biped_sensors sen;
    nb_status s;
    int k;
    if (!t) return NB_ERR_INVALID_ARG;
    if (t->res.termination != NB_TERM_RUNNING) { if (done) *done = 1; return NB_OK; }
    nb_biped_sensors_get(t->biped, &sen);
    s = nb_controller_step(t->cst, &sen, t->targets);
    if (s == NB_OK) s = nb_biped_set_targets(t->biped, t->targets);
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
        if (nb_biped_step(t->biped, NULL, 0) != NB_OK) {
            t->res.termination = NB_TERM_UNSTABLE;
            t->res.fitness = t->cfg.k_d * t->cfg.epsilon;
            t->res.distance_m = 0.0;   /* a diverged simulation walked nowhere */
            t->res.duration_s = nb_biped_time(t->biped);
            break;
        }
        nb_biped_segment_pose(t->biped, NB_SEG_WAIST, pos, q);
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
            nb_biped_com(t->biped, pos, NULL);
            c = pos[0] - t->start_com_x;
            if (c < d) d = c;
        }
        t->res.distance_m = d;
        t->res.fitness = t->cfg.k_d * (d > t->cfg.epsilon ? d : t->cfg.epsilon);
        t->res.duration_s = nb_biped_time(t->biped);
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

void nb_trial_targets(const nb_trial *t, double targets01[NB_CTRL_COUNT])
{
    if (t && targets01) memcpy(targets01, t->targets, sizeof t->targets);
}

nb_status nb_trial_run(const nb_genome *g, const nb_morph *m, const nb_trial_config *cfg, double harness,
                       nb_trial_result *out, char *msg, size_t msg_size)
{
    nb_trial *t;
    int done = 0;
    nb_status s = nb_trial_create(g, m, cfg, harness, &t, msg, msg_size);
    if (s != NB_OK) return s;
    while (!done && (s = nb_trial_tick(t, &done)) == NB_OK) {}
    if (out) nb_trial_result_get(t, out);
    nb_trial_destroy(t);
    return s;
}
