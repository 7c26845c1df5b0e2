/* The champion and run-checkpoint documents (include/neatbiped/document.h, docs/formats.md), on the
 * JSON toolkit of json.c. The library's own JSON (genome, population, trial settings), which writes
 * every double with %.17g, is embedded verbatim with cJSON_CreateRaw, as are the numbers written
 * here (nb__json_double): cJSON's printer is never asked to print a double that must read back.
 *
 * Reading accepts what examples/evolve.c wrote before the library owned these documents: a
 * champion's provenance without "build", a checkpoint's "evolve" without the fields added later,
 * and the population anywhere in the checkpoint (evolve spliced it in last). */
#include "neatbiped/document.h"
#include "neatbiped/io.h"
#include "nb_internal.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MSG_MAX 512

static char *dup_str(const char *s)
{
    size_t n;
    char *d;
    if (!s)
        return NULL;
    n = strlen(s) + 1;
    d = (char *)malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

static const cJSON *member(const cJSON *o, const char *name) { return cJSON_GetObjectItemCaseSensitive(o, name); }

#define add_item nb__json_add_item
static int add_double(cJSON *o, const char *name, double v) { return add_item(o, name, nb__json_double(v)); }
static int add_str(cJSON *o, const char *name, const char *v) { return cJSON_AddStringToObject(o, name, v) ? 0 : -1; }
static int add_raw(cJSON *o, const char *name, const char *raw) { return cJSON_AddRawToObject(o, name, raw) ? 0 : -1; }
static int add_u64(cJSON *o, const char *name, uint64_t v)
{
    char buf[32];
    snprintf(buf, sizeof buf, "%llu", (unsigned long long)v);
    return add_str(o, name, buf);
}

/* cJSON's text copied into memory of our own malloc (nb_free releases it); formatted or not. */
static char *print_doc(const cJSON *doc, int formatted)
{
    char *s = formatted ? cJSON_Print(doc) : cJSON_PrintUnformatted(doc), *copy;
    size_t n;
    if (!s)
        return NULL;
    n = strlen(s);
    copy = (char *)malloc(n + 2);
    if (copy) {
        memcpy(copy, s, n);
        copy[n] = '\n';   /* a text file ends with a newline */
        copy[n + 1] = '\0';
    }
    cJSON_free(s);
    return copy;
}

static nb_status check_morph(const char *src, const char *where, const char *m, char *msg, size_t msg_size)
{
    if (strlen(m) > NB_DOCUMENT_MORPH_MAX)
        return nb__json_fail(src, where, NB_ERR_SCHEMA, msg, msg_size,
                             "field \"morph\" = \"%.40s...\" must be a morphology name of at most %d bytes", m,
                             NB_DOCUMENT_MORPH_MAX);
    return NB_OK;
}

/* nb_termination by its name (nb_termination_from_name); -1 if none. */
static int termination_from_name(const char *name)
{
    nb_termination t;
    return name && nb_termination_from_name(name, &t, NULL, 0) == NB_OK ? (int)t : -1;
}

/* Trial settings recorded in text's "trial" member (nb_trial_config_from_recorded_json), checked. */
static nb_status read_trial(const char *src, const char *text, nb_trial_config *tc, char *msg, size_t msg_size)
{
    char inner[MSG_MAX];
    nb_status s = nb_trial_config_from_recorded_json(text, tc, inner, sizeof inner);
    if (s == NB_OK)
        s = nb_trial_config_validate(tc, inner, sizeof inner) == NB_OK ? NB_OK : NB_ERR_SCHEMA;
    if (s != NB_OK)
        return nb__json_fail(src, "trial settings", s, msg, msg_size, "%s", inner);
    return NB_OK;
}

/* ================================================================== champion */

struct nb_champion {
    nb_genome *genome;
    char *morph;                 /* NULL: none */
    int has_trial, has_prov, has_result;
    nb_trial_config trial;
    nb_provenance prov;          /* its strings owned here */
    nb_champion_result result;
};

static void prov_free(nb_provenance *p)
{
    free((void *)p->command);
    free((void *)p->library);
    free((void *)p->build);
    memset(p, 0, sizeof *p);
}

nb_status nb_champion_create(const nb_genome *g, nb_champion **out, char *msg, size_t msg_size)
{
    nb_champion *c;
    if (out)
        *out = NULL;
    if (!g || !out)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_champion_create: genome or out is NULL");
    if (!(c = (nb_champion *)calloc(1, sizeof *c)))
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_champion_create: out of memory");
    if (nb_genome_clone(g, &c->genome, NULL, 0) != NB_OK) {
        free(c);
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_champion_create: out of memory");
    }
    nb_trial_config_default(&c->trial);
    *out = c;
    return NB_OK;
}

void nb_champion_destroy(nb_champion *c)
{
    if (!c)
        return;
    nb_genome_destroy(c->genome);
    free(c->morph);
    prov_free(&c->prov);
    free(c);
}

const nb_genome *nb_champion_genome(const nb_champion *c) { return c ? c->genome : NULL; }
const char *nb_champion_morph(const nb_champion *c) { return c ? c->morph : NULL; }
const nb_trial_config *nb_champion_trial(const nb_champion *c) { return c && c->has_trial ? &c->trial : NULL; }
const nb_provenance *nb_champion_provenance(const nb_champion *c) { return c && c->has_prov ? &c->prov : NULL; }
const nb_champion_result *nb_champion_result_get(const nb_champion *c) { return c && c->has_result ? &c->result : NULL; }

nb_status nb_champion_run(const nb_champion *c, double harness, nb_trial_result *out, char *msg, size_t msg_size)
{
    nb_trial_config def;
    nb_morph m;
    char inner[MSG_MAX];
    if (!c || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_champion_run: c or out is NULL");
    if (!c->morph)
        return nb_fail(msg, msg_size, NB_ERR_NOT_FOUND, "nb_champion_run: the champion records no morphology (run it with "
                       "nb_trial_run on a body of your choice)");
    if (nb_morph_from_name(c->morph, &m, inner, sizeof inner) != NB_OK)
        return nb_fail(msg, msg_size, NB_ERR_NOT_FOUND, "nb_champion_run: %s", inner);
    if (!c->has_trial) nb_trial_config_default(&def);
    return nb_trial_run(c->genome, &m, c->has_trial ? &c->trial : &def, harness, out, msg, msg_size);
}

nb_status nb_champion_set_morph(nb_champion *c, const char *morph, char *msg, size_t msg_size)
{
    char *m = NULL;
    nb_status s;
    if (!c)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_champion_set_morph: champion is NULL");
    if (morph) {
        if ((s = check_morph("nb_champion_set_morph", "", morph, msg, msg_size)) != NB_OK)
            return s;
        if (!(m = dup_str(morph)))
            return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_champion_set_morph: out of memory");
    }
    free(c->morph);
    c->morph = m;
    return NB_OK;
}

nb_status nb_champion_set_trial(nb_champion *c, const nb_trial_config *trial, char *msg, size_t msg_size)
{
    if (!c)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_champion_set_trial: champion is NULL");
    if (trial && nb_trial_config_validate(trial, msg, msg_size) != NB_OK)
        return NB_ERR_INVALID_ARG;
    c->has_trial = trial != NULL;
    if (trial)
        c->trial = *trial;
    return NB_OK;
}

nb_status nb_champion_set_provenance(nb_champion *c, const nb_provenance *p, char *msg, size_t msg_size)
{
    nb_provenance q;
    if (!c)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_champion_set_provenance: champion is NULL");
    if (!p) {
        prov_free(&c->prov);
        c->has_prov = 0;
        return NB_OK;
    }
    if (!isfinite(p->wall_time_s) || p->wall_time_s < 0 || p->evaluations < 0 ||
        p->evaluations > ((int64_t)1 << 53) || p->generation < -1)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                       "nb_champion_set_provenance: wall_time_s = %.17g, evaluations = %lld, generation = %d: "
                       "finite and >= 0, 0 .. 2^53, >= -1", p->wall_time_s, (long long)p->evaluations, p->generation);
    q = *p;
    q.command = dup_str(p->command);
    q.library = dup_str(p->library);
    q.build = dup_str(p->build);
    if ((p->command && !q.command) || (p->library && !q.library) || (p->build && !q.build)) {
        prov_free(&q);
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_champion_set_provenance: out of memory");
    }
    prov_free(&c->prov);
    c->prov = q;
    c->has_prov = 1;
    return NB_OK;
}

nb_status nb_champion_set_result(nb_champion *c, const nb_champion_result *r, char *msg, size_t msg_size)
{
    if (!c)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_champion_set_result: champion is NULL");
    if (r && (!isfinite(r->distance_m) || !isfinite(r->duration_s) || !isfinite(r->harness) ||
              !isfinite(r->fitness_in_generation) || isinf(r->fitness) || !nb_termination_name(r->termination)))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                       "nb_champion_set_result: every number must be finite (fitness NaN: not recorded) and termination a "
                       "nb_termination");
    c->has_result = r != NULL;
    if (r)
        c->result = *r;
    return NB_OK;
}

/* Optional string member name of o (NULL if absent); must be a string. */
static nb_status opt_string(const char *src, const cJSON *o, const char *where, const char *name, const char **out,
                            char *msg, size_t msg_size)
{
    const cJSON *x = member(o, name);
    *out = NULL;
    if (!x)
        return NB_OK;
    if (!cJSON_IsString(x))
        return nb__json_fail(src, where, NB_ERR_SCHEMA, msg, msg_size, "field \"%s\" must be a string", name);
    *out = x->valuestring;
    return NB_OK;
}

/* Optional number member (*out unchanged if absent). */
static nb_status opt_number(const char *src, const cJSON *o, const char *where, const char *name, double lo, double hi,
                            int whole, double *out, char *msg, size_t msg_size)
{
    if (!member(o, name))
        return NB_OK;
    return nb__json_get_number(src, o, where, name, lo, hi, whole, out, msg, msg_size);
}

static nb_status champion_from_tree(const char *src, const char *text, const cJSON *doc, nb_champion *c, char *msg,
                                    size_t msg_size)
{
    const cJSON *g = doc, *prov, *res, *sch = member(doc, "schema");
    const char *m = NULL, *str = NULL;
    nb_status s;
    double v;
    int is_champion = cJSON_IsString(sch) && !strcmp(sch->valuestring, NB_CHAMPION_SCHEMA);
    if (!cJSON_IsObject(doc))
        return nb__json_fail(src, "", NB_ERR_SCHEMA, msg, msg_size, "the document must be a JSON object");
    if (is_champion) {
        const cJSON *ver = member(doc, "version");
        if (!cJSON_IsNumber(ver))
            return nb__json_fail(src, "", NB_ERR_SCHEMA, msg, msg_size, "missing or non-numeric field \"version\"");
        if (ver->valuedouble != NB_CHAMPION_SCHEMA_VERSION)
            return nb__json_fail(src, "", NB_ERR_VERSION, msg, msg_size,
                                 "field \"version\" = %.17g: this library reads champion version %d", ver->valuedouble,
                                 NB_CHAMPION_SCHEMA_VERSION);
        if (!cJSON_IsObject(member(doc, "genome")))
            return nb__json_fail(src, "", NB_ERR_SCHEMA, msg, msg_size, "missing field \"genome\" (an object)");
    }
    /* the genome: the document itself, or its "genome" member (as nb_genome_from_json reads it) */
    if (cJSON_IsObject(member(doc, "genome")) && !member(doc, "nodes"))
        g = member(doc, "genome");
    if ((s = nb__genome_from_tree(src, g, g == doc ? "" : "genome", &c->genome, msg, msg_size)) != NB_OK)
        return s;
    prov = member(doc, "provenance");
    if (prov && !cJSON_IsObject(prov))
        return nb__json_fail(src, "", NB_ERR_SCHEMA, msg, msg_size, "\"provenance\" must be an object");
    if (prov) {
        nb_provenance p;
        const char *lib = NULL, *build = NULL;
        memset(&p, 0, sizeof p);
        p.generation = -1;
        if ((s = opt_string(src, prov, "provenance", "command", &str, msg, msg_size)) != NB_OK ||
            (s = opt_string(src, prov, "provenance", "library", &lib, msg, msg_size)) != NB_OK ||
            (s = opt_string(src, prov, "provenance", "build", &build, msg, msg_size)) != NB_OK ||
            (s = opt_string(src, prov, "provenance", "morph", &m, msg, msg_size)) != NB_OK)
            return s;
        if (member(prov, "seed") && (s = nb__json_get_u64(src, prov, "provenance", "seed", &p.seed, msg, msg_size)) != NB_OK)
            return s;
        v = -1;
        if ((s = opt_number(src, prov, "provenance", "generation", -1, 2147483647.0, 1, &v, msg, msg_size)) != NB_OK)
            return s;
        p.generation = (int)v;
        if ((s = opt_number(src, prov, "provenance", "wall_time_s", 0, 1e15, 0, &p.wall_time_s, msg, msg_size)) != NB_OK)
            return s;
        v = 0;
        if ((s = opt_number(src, prov, "provenance", "evaluations", 0, 9007199254740992.0, 1, &v, msg, msg_size)) != NB_OK)
            return s;
        p.evaluations = (int64_t)v;
        p.command = str;
        p.library = lib;
        p.build = build;
        if ((s = nb_champion_set_provenance(c, &p, msg, msg_size)) != NB_OK)
            return s;
    }
    if (!m && (s = opt_string(src, doc, "", "morph", &m, msg, msg_size)) != NB_OK)
        return s;
    if (m) {
        if ((s = check_morph(src, prov && member(prov, "morph") ? "provenance" : "", m, msg, msg_size)) != NB_OK)
            return s;
        if (!(c->morph = dup_str(m)))
            return nb__json_fail(src, "", NB_ERR_NOMEM, msg, msg_size, "out of memory");
    }
    res = member(doc, "result");
    if (res && !cJSON_IsObject(res))
        return nb__json_fail(src, "", NB_ERR_SCHEMA, msg, msg_size, "\"result\" must be an object");
    if (res) {
        nb_champion_result r;
        int t;
        memset(&r, 0, sizeof r);
        r.fitness = NAN;   /* files before session 17 */
        if ((s = opt_number(src, res, "result", "fitness", -1e300, 1e300, 0, &r.fitness, msg, msg_size)) ||
            (s = nb__json_get_number(src, res, "result", "distance_m", -1e300, 1e300, 0, &r.distance_m, msg, msg_size)) ||
            (s = nb__json_get_number(src, res, "result", "duration_s", 0, 1e300, 0, &r.duration_s, msg, msg_size)) ||
            (s = nb__json_get_number(src, res, "result", "harness", 0, 1, 0, &r.harness, msg, msg_size)) ||
            (s = nb__json_get_number(src, res, "result", "fitness_in_generation", -1e300, 1e300, 0,
                                     &r.fitness_in_generation, msg, msg_size)))
            return s;
        if (!cJSON_IsString(member(res, "termination")))
            return nb__json_fail(src, "result", NB_ERR_SCHEMA, msg, msg_size,
                                 "field \"termination\" must be a string (\"time\", \"fell\", ...)");
        if ((t = termination_from_name(member(res, "termination")->valuestring)) < 0)
            return nb__json_fail(src, "result", NB_ERR_SCHEMA, msg, msg_size,
                                 "field \"termination\" = \"%.40s\" is not one of running, time, fell, unstable, touched",
                                 member(res, "termination")->valuestring);
        r.termination = (nb_termination)t;
        c->result = r;
        c->has_result = 1;
    }
    if (member(doc, "trial")) {
        if ((s = read_trial(src, text, &c->trial, msg, msg_size)) != NB_OK)
            return s;
        c->has_trial = 1;
    }
    return NB_OK;
}

static nb_status champion_from_text(const char *src, const char *json, nb_champion **out, char *msg, size_t msg_size)
{
    cJSON *doc = NULL;
    nb_champion *c;
    nb_status s;
    if (out)
        *out = NULL;
    if (!out || !json)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "%s: JSON text or out is NULL", src);
    if ((s = nb__json_parse(src, json, &doc, msg, msg_size)) != NB_OK)
        return s;
    if (!(c = (nb_champion *)calloc(1, sizeof *c))) {
        cJSON_Delete(doc);
        return nb__json_fail(src, "", NB_ERR_NOMEM, msg, msg_size, "out of memory");
    }
    nb_trial_config_default(&c->trial);
    s = champion_from_tree(src, json, doc, c, msg, msg_size);
    cJSON_Delete(doc);
    if (s != NB_OK)
        nb_champion_destroy(c);
    else
        *out = c;
    return s;
}

nb_status nb_champion_from_json(const char *json, nb_champion **out, char *msg, size_t msg_size)
{
    return champion_from_text("champion JSON", json, out, msg, msg_size);
}

nb_status nb_champion_load(const char *path, nb_champion **out, char *msg, size_t msg_size)
{
    char *text = NULL;
    nb_status s;
    if (out)
        *out = NULL;
    if (!path)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_champion_load: path is NULL");
    if ((s = nb__json_read_file(path, &text, msg, msg_size)) != NB_OK)
        return s;
    s = champion_from_text(path, text, out, msg, msg_size);
    nb_free(text);
    return s;
}

nb_status nb_champion_to_json(const nb_champion *c, char **json, char *msg, size_t msg_size)
{
    cJSON *doc, *o;
    char *gj = NULL, *tj = NULL;
    int bad;
    nb_status s;
    if (json)
        *json = NULL;
    if (!c || !json)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_champion_to_json: champion or json is NULL");
    if ((s = nb_genome_to_json(c->genome, &gj, msg, msg_size)) != NB_OK)
        return s;
    if (c->has_trial && (s = nb_trial_config_to_json(&c->trial, &tj, msg, msg_size)) != NB_OK) {
        nb_free(gj);
        return s;
    }
    doc = cJSON_CreateObject();
    bad = !doc || add_str(doc, "schema", NB_CHAMPION_SCHEMA) || add_double(doc, "version", NB_CHAMPION_SCHEMA_VERSION);
    if (!bad && c->has_prov) {
        const nb_provenance *p = &c->prov;
        bad = !(o = cJSON_AddObjectToObject(doc, "provenance")) || (p->command && add_str(o, "command", p->command)) ||
              add_u64(o, "seed", p->seed) || add_double(o, "generation", p->generation) ||
              add_double(o, "wall_time_s", p->wall_time_s) || add_double(o, "evaluations", (double)p->evaluations) ||
              (c->morph && add_str(o, "morph", c->morph)) || (p->library && add_str(o, "library", p->library)) ||
              (p->build && add_str(o, "build", p->build));
    } else if (!bad && c->morph)
        bad = add_str(doc, "morph", c->morph);
    if (!bad && c->has_result) {
        const nb_champion_result *r = &c->result;
        bad = !(o = cJSON_AddObjectToObject(doc, "result")) || add_double(o, "distance_m", r->distance_m) ||
              add_double(o, "duration_s", r->duration_s) || add_str(o, "termination", nb_termination_str(r->termination)) ||
              add_double(o, "harness", r->harness) || add_double(o, "fitness_in_generation", r->fitness_in_generation) ||
              (!isnan(r->fitness) && add_double(o, "fitness", r->fitness));
    }
    bad = bad || (tj && add_raw(doc, "trial", tj)) || add_raw(doc, "genome", gj);
    if (!bad)
        *json = print_doc(doc, 1);
    cJSON_Delete(doc);
    nb_free(gj);
    nb_free(tj);
    if (!*json)
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_champion_to_json: out of memory");
    return NB_OK;
}

nb_status nb_champion_save(const nb_champion *c, const char *path, char *msg, size_t msg_size)
{
    char *text = NULL;
    nb_status s;
    if (!path)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_champion_save: path is NULL");
    if ((s = nb_champion_to_json(c, &text, msg, msg_size)) != NB_OK)
        return s;
    s = nb_file_write_atomic(path, text, strlen(text), msg, msg_size);
    nb_free(text);
    return s;
}

/* ================================================================== run checkpoint */

struct nb_checkpoint {
    nb_pop *pop;
    nb_trial_config trial;
    char *morph, *command;
    nb_run_state run;
    nb_novelty *novelty;   /* evolve's novelty archive (trial.novelty_weight > 0), or NULL */
};

void nb_run_state_default(nb_run_state *rs)
{
    if (!rs)
        return;
    memset(rs, 0, sizeof *rs);
    rs->gens = 500;               /* what the first checkpoints, which lack the field, ran to */
    rs->checkpoint_every = 1;
    rs->champion_generation = -1;
    rs->champion_termination = NB_TERM_RUNNING;
}

/* The ranges of nb_run_state's fields; src/where name them in messages. */
static nb_status check_run_state(const char *src, const nb_run_state *rs, char *msg, size_t msg_size)
{
    const char *bad = NULL;
    double v = 0;
    if (!(isfinite(rs->wall_time_s) && rs->wall_time_s >= 0 && rs->wall_time_s <= 1e15)) bad = "wall_time_s", v = rs->wall_time_s;
    else if (rs->evaluations < 0 || rs->evaluations > ((int64_t)1 << 53)) bad = "evaluations", v = (double)rs->evaluations;
    else if (rs->gens < 1 || rs->gens > 100000000) bad = "gens", v = rs->gens;
    else if (rs->checkpoint_every < 1 || rs->checkpoint_every > 1000000) bad = "checkpoint_every", v = rs->checkpoint_every;
    else if (rs->champion_generation < -1) bad = "champion_generation", v = rs->champion_generation;
    else if (!(isfinite(rs->champion_distance_m) && fabs(rs->champion_distance_m) <= 1e300)) bad = "champion_distance_m", v = rs->champion_distance_m;
    else if (!(isfinite(rs->champion_duration_s) && rs->champion_duration_s >= 0 && rs->champion_duration_s <= 1e300))
        bad = "champion_duration_s", v = rs->champion_duration_s;
    else if (!(isfinite(rs->champion_fitness_in_generation) && fabs(rs->champion_fitness_in_generation) <= 1e300))
        bad = "champion_fitness_in_generation", v = rs->champion_fitness_in_generation;
    else if (!(isfinite(rs->champion_fitness) && fabs(rs->champion_fitness) <= 1e300))
        bad = "champion_fitness", v = rs->champion_fitness;
    else if (!nb_termination_name(rs->champion_termination))
        bad = "champion_termination", v = (double)rs->champion_termination;
    if (bad)
        return nb__json_fail(src, "evolve", NB_ERR_INVALID_ARG, msg, msg_size, "field \"%s\" = %.17g out of range", bad, v);
    return NB_OK;
}

nb_status nb_checkpoint_create(nb_pop *pop, const nb_trial_config *trial, const char *morph, nb_checkpoint **out,
                               char *msg, size_t msg_size)
{
    nb_checkpoint *ck;
    nb_status s;
    if (out)
        *out = NULL;
    if (!pop || !trial || !morph || !out)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_checkpoint_create: NULL argument");
    if (nb_trial_config_validate(trial, msg, msg_size) != NB_OK)
        return NB_ERR_INVALID_ARG;
    if ((s = check_morph("nb_checkpoint_create", "", morph, msg, msg_size)) != NB_OK)
        return NB_ERR_INVALID_ARG;
    if (!(ck = (nb_checkpoint *)calloc(1, sizeof *ck)) || !(ck->morph = dup_str(morph)) || !(ck->command = dup_str(""))) {
        if (ck) {
            free(ck->morph);
            free(ck);
        }
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_checkpoint_create: out of memory");
    }
    ck->pop = pop;
    ck->trial = *trial;
    nb_run_state_default(&ck->run);
    *out = ck;
    return NB_OK;
}

void nb_checkpoint_destroy(nb_checkpoint *ck)
{
    if (!ck)
        return;
    nb_pop_destroy(ck->pop);
    nb_novelty_destroy(ck->novelty);
    free(ck->morph);
    free(ck->command);
    free(ck);
}

nb_pop *nb_checkpoint_pop(nb_checkpoint *ck) { return ck ? ck->pop : NULL; }
const nb_trial_config *nb_checkpoint_trial(const nb_checkpoint *ck) { return ck ? &ck->trial : NULL; }
const char *nb_checkpoint_morph(const nb_checkpoint *ck) { return ck ? ck->morph : NULL; }
const char *nb_checkpoint_command(const nb_checkpoint *ck) { return ck ? ck->command : NULL; }
const nb_run_state *nb_checkpoint_run_state(const nb_checkpoint *ck) { return ck ? &ck->run : NULL; }
nb_novelty *nb_checkpoint_novelty(nb_checkpoint *ck) { return ck ? ck->novelty : NULL; }

nb_status nb_checkpoint_set_novelty(nb_checkpoint *ck, nb_novelty *archive, char *msg, size_t msg_size)
{
    if (!ck) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_checkpoint_set_novelty: ck is NULL");
    if (archive != ck->novelty) nb_novelty_destroy(ck->novelty);
    ck->novelty = archive;
    return NB_OK;
}

nb_status nb_checkpoint_set_command(nb_checkpoint *ck, const char *command, char *msg, size_t msg_size)
{
    char *c;
    if (!ck || !command)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_checkpoint_set_command: NULL argument");
    if (!(c = dup_str(command)))
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_checkpoint_set_command: out of memory");
    free(ck->command);
    ck->command = c;
    return NB_OK;
}

nb_status nb_checkpoint_set_run_state(nb_checkpoint *ck, const nb_run_state *rs, char *msg, size_t msg_size)
{
    nb_status s;
    if (!ck || !rs)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_checkpoint_set_run_state: NULL argument");
    if ((s = check_run_state("nb_checkpoint_set_run_state", rs, msg, msg_size)) != NB_OK)
        return s;
    ck->run = *rs;
    return NB_OK;
}

/* "evolve" of a checkpoint into ck (its header and the population already checked). */
static nb_status run_from_tree(const char *src, const cJSON *ev, nb_checkpoint *ck, char *msg, size_t msg_size)
{
    nb_run_state *rs = &ck->run;
    const char *str = NULL;
    const cJSON *t;
    double v;
    nb_status s;
    nb_run_state_default(rs);
    if ((s = nb__json_get_u64(src, ev, "evolve", "seed", &rs->seed, msg, msg_size)) != NB_OK)
        return s;
    v = 0;
    if ((s = opt_number(src, ev, "evolve", "wall_time_s", 0, 1e15, 0, &rs->wall_time_s, msg, msg_size)) ||
        (s = opt_number(src, ev, "evolve", "evaluations", 0, 9007199254740992.0, 1, &v, msg, msg_size)))
        return s;
    rs->evaluations = (int64_t)v;
    v = -1;
    if ((s = opt_number(src, ev, "evolve", "champion_generation", -1, 2000000000, 1, &v, msg, msg_size)))
        return s;
    rs->champion_generation = (int)v;
    if ((s = opt_number(src, ev, "evolve", "champion_distance_m", -1e300, 1e300, 0, &rs->champion_distance_m, msg, msg_size)) ||
        (s = opt_number(src, ev, "evolve", "champion_duration_s", 0, 1e300, 0, &rs->champion_duration_s, msg, msg_size)) ||
        (s = opt_number(src, ev, "evolve", "champion_fitness_in_generation", -1e300, 1e300, 0,
                        &rs->champion_fitness_in_generation, msg, msg_size)) ||
        (s = opt_number(src, ev, "evolve", "champion_fitness", -1e300, 1e300, 0, &rs->champion_fitness, msg, msg_size)))
        return s;
    v = rs->gens;
    if ((s = opt_number(src, ev, "evolve", "gens", 1, 100000000, 1, &v, msg, msg_size)))
        return s;
    rs->gens = (int)v;
    v = rs->checkpoint_every;
    if ((s = opt_number(src, ev, "evolve", "checkpoint_every", 1, 1000000, 1, &v, msg, msg_size)))
        return s;
    rs->checkpoint_every = (int)v;
    if ((s = opt_string(src, ev, "evolve", "champion_termination", &str, msg, msg_size)) != NB_OK)
        return s;
    if (str && *str) {
        int k = termination_from_name(str);
        if (k < 0)
            return nb__json_fail(src, "evolve", NB_ERR_SCHEMA, msg, msg_size,
                                 "field \"champion_termination\" = \"%.40s\" is not one of running, time, fell, unstable, "
                                 "touched (or \"\": no champion yet)", str);
        rs->champion_termination = (nb_termination)k;
    }
    if ((s = opt_string(src, ev, "evolve", "command", &str, msg, msg_size)) != NB_OK)
        return s;
    if (str && nb_checkpoint_set_command(ck, str, msg, msg_size) != NB_OK)
        return nb__json_fail(src, "", NB_ERR_NOMEM, msg, msg_size, "out of memory");
    t = member(ev, "morph");
    if ((s = check_morph(src, "evolve", t->valuestring, msg, msg_size)) != NB_OK)
        return s;
    free(ck->morph);
    if (!(ck->morph = dup_str(t->valuestring)))
        return nb__json_fail(src, "", NB_ERR_NOMEM, msg, msg_size, "out of memory");
    return NB_OK;
}

static nb_status checkpoint_from_text(const char *src, const char *json, nb_checkpoint **out, char *msg, size_t msg_size)
{
    cJSON *doc = NULL;
    const cJSON *sch, *ver, *ev;
    nb_checkpoint *ck = NULL;
    nb_status s;
    if (out)
        *out = NULL;
    if (!out || !json)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "%s: JSON text or out is NULL", src);
    if ((s = nb__json_parse(src, json, &doc, msg, msg_size)) != NB_OK)
        return s;
    sch = member(doc, "schema");
    ver = member(doc, "version");
    ev = member(doc, "evolve");
    if (!cJSON_IsObject(doc) || !cJSON_IsString(sch) || strcmp(sch->valuestring, NB_RUN_CHECKPOINT_SCHEMA) != 0)
        s = nb__json_fail(src, "", NB_ERR_SCHEMA, msg, msg_size, "not a run checkpoint (field \"schema\" must be \"%s\")",
                          NB_RUN_CHECKPOINT_SCHEMA);
    else if (!cJSON_IsNumber(ver))
        s = nb__json_fail(src, "", NB_ERR_SCHEMA, msg, msg_size, "missing or non-numeric field \"version\"");
    else if (ver->valuedouble != NB_RUN_CHECKPOINT_SCHEMA_VERSION)
        s = nb__json_fail(src, "", NB_ERR_VERSION, msg, msg_size,
                          "field \"version\" = %.17g: this library reads checkpoint version %d", ver->valuedouble,
                          NB_RUN_CHECKPOINT_SCHEMA_VERSION);
    else if (!cJSON_IsObject(ev) || !cJSON_IsString(member(ev, "seed")) || !cJSON_IsString(member(ev, "morph")))
        s = nb__json_fail(src, "", NB_ERR_SCHEMA, msg, msg_size,
                          "\"evolve\" must be an object giving at least \"seed\" and \"morph\" (strings)");
    else if (!member(doc, "trial"))
        s = nb__json_fail(src, "", NB_ERR_SCHEMA, msg, msg_size, "missing field \"trial\" (the trial settings)");
    else if (!cJSON_IsObject(member(doc, "population")))
        s = nb__json_fail(src, "", NB_ERR_SCHEMA, msg, msg_size, "missing field \"population\" (an object)");
    else if (!(ck = (nb_checkpoint *)calloc(1, sizeof *ck)) || !(ck->command = dup_str("")))
        s = nb__json_fail(src, "", NB_ERR_NOMEM, msg, msg_size, "out of memory");
    if (s == NB_OK)
        s = run_from_tree(src, ev, ck, msg, msg_size);
    if (s == NB_OK)
        s = read_trial(src, json, &ck->trial, msg, msg_size);
    if (s == NB_OK) {
        char where[600];
        snprintf(where, sizeof where, "%s: population", src);
        s = nb__pop_from_tree(where, member(doc, "population"), &ck->pop, msg, msg_size);
    }
    if (s == NB_OK && member(doc, "novelty"))
        s = nb__novelty_from_tree(src, member(doc, "novelty"), &ck->novelty, msg, msg_size);
    if (s == NB_OK && ck->run.champion_generation >= nb_pop_generation(ck->pop))
        s = nb__json_fail(src, "evolve", NB_ERR_SCHEMA, msg, msg_size,
                          "field \"champion_generation\" = %d must be below the population's generation %d",
                          ck->run.champion_generation, nb_pop_generation(ck->pop));
    cJSON_Delete(doc);
    if (s != NB_OK) {
        nb_checkpoint_destroy(ck);
        return s;
    }
    *out = ck;
    return NB_OK;
}

nb_status nb_checkpoint_from_json(const char *json, nb_checkpoint **out, char *msg, size_t msg_size)
{
    return checkpoint_from_text("checkpoint JSON", json, out, msg, msg_size);
}

nb_status nb_checkpoint_load(const char *path, nb_checkpoint **out, char *msg, size_t msg_size)
{
    char *text = NULL;
    nb_status s;
    if (out)
        *out = NULL;
    if (!path)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_checkpoint_load: path is NULL");
    if ((s = nb__json_read_file(path, &text, msg, msg_size)) != NB_OK)
        return s;
    s = checkpoint_from_text(path, text, out, msg, msg_size);
    nb_free(text);
    return s;
}

nb_status nb_checkpoint_to_json(const nb_checkpoint *ck, char **json, char *msg, size_t msg_size)
{
    const nb_run_state *rs;
    cJSON *doc, *ev;
    char *pj = NULL, *tj = NULL, *nj = NULL;
    int bad;
    nb_status s;
    if (json)
        *json = NULL;
    if (!ck || !json)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_checkpoint_to_json: checkpoint or json is NULL");
    rs = &ck->run;
    if (rs->champion_generation >= nb_pop_generation(ck->pop))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                       "nb_checkpoint_to_json: champion_generation %d must be below the population's generation %d",
                       rs->champion_generation, nb_pop_generation(ck->pop));
    if ((s = nb_trial_config_to_json(&ck->trial, &tj, msg, msg_size)) != NB_OK)
        return s;
    if ((s = nb_pop_to_json(ck->pop, &pj, msg, msg_size)) != NB_OK ||
        (ck->novelty && (s = nb_novelty_to_json(ck->novelty, &nj, msg, msg_size)) != NB_OK)) {
        nb_free(tj);
        nb_free(pj);
        return s;
    }
    doc = cJSON_CreateObject();
    bad = !doc || add_str(doc, "schema", NB_RUN_CHECKPOINT_SCHEMA) ||
          add_double(doc, "version", NB_RUN_CHECKPOINT_SCHEMA_VERSION) || !(ev = cJSON_AddObjectToObject(doc, "evolve"));
    bad = bad || add_str(ev, "command", ck->command) || add_str(ev, "morph", ck->morph) || add_u64(ev, "seed", rs->seed) ||
          add_double(ev, "wall_time_s", rs->wall_time_s) || add_double(ev, "evaluations", (double)rs->evaluations) ||
          add_double(ev, "champion_generation", rs->champion_generation) ||
          add_double(ev, "champion_distance_m", rs->champion_distance_m) ||
          add_double(ev, "champion_duration_s", rs->champion_duration_s) ||
          add_double(ev, "champion_fitness_in_generation", rs->champion_fitness_in_generation) ||
          add_double(ev, "champion_fitness", rs->champion_fitness) ||
          add_str(ev, "champion_termination",
                  rs->champion_generation < 0 ? "" : nb_termination_str(rs->champion_termination)) ||
          add_double(ev, "gens", rs->gens) || add_double(ev, "checkpoint_every", rs->checkpoint_every);
    bad = bad || add_raw(doc, "trial", tj) || add_raw(doc, "population", pj) || (nj && add_raw(doc, "novelty", nj));
    if (!bad)
        *json = print_doc(doc, 0);
    cJSON_Delete(doc);
    nb_free(tj);
    nb_free(pj);
    nb_free(nj);
    if (!*json)
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_checkpoint_to_json: out of memory");
    return NB_OK;
}

nb_status nb_checkpoint_save(const nb_checkpoint *ck, const char *path, char *msg, size_t msg_size)
{
    char *text = NULL;
    nb_status s;
    if (!path)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_checkpoint_save: path is NULL");
    if ((s = nb_checkpoint_to_json(ck, &text, msg, msg_size)) != NB_OK)
        return s;
    s = nb_file_write_atomic(path, text, strlen(text), msg, msg_size);
    nb_free(text);
    return s;
}
