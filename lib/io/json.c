/* The genome, NEAT config and population documents, on the JSON toolkit of lib/common/json.c.
 *
 * Documents (all objects carry "schema" and "version"):
 *   genome      {"schema":"neatbiped.genome","version":1,"num_inputs":NI,"num_outputs":NO,
 *                "nodes":[{"marker":M,"kind":"bias"|"input"|"output"|"hidden","born":G},...],
 *                "conns":[{"marker":M,"from":NODE_MARKER,"to":NODE_MARKER,"weight":W,"born":G},...]}
 *               Connection endpoints are NODE MARKERS (stable identities), not indices.
 *               A document whose "genome" member is an object (a champion file) is read from it.
 *   config      {"schema":"neatbiped.config","version":1,"neat":{<every nb_neat_config field>}}
 *   checkpoint  {"schema":"neatbiped.checkpoint","version":1,"config":{...fields...},
 *                "seed":"<decimal>","rng":["<16 hex>" x4],"generation":G,...,"genomes":[...],
 *                "fitness":[F or null,...],"species_of":[id,...],"species":[...],"best":genome|null}
 * 64-bit numbers (seed, RNG state) are strings; doubles are exact (%.17g, lib/common/json.c). The
 * NEAT config's fields are read and written by its table (lib/neat/config.c, nb__fields_*). */
#include "neatbiped/io.h"
#include "neatbiped/neat.h"
#include "nb_internal.h"
#include "../neat/neat_internal.h"
#include "../neat/nb_config_fields.h"

#include <cjson/cJSON.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MSG_MAX 512

static const cJSON *member(const cJSON *o, const char *name) { return cJSON_GetObjectItemCaseSensitive(o, name); }

static int add_double(cJSON *o, const char *name, double v) { return nb__json_add_item(o, name, nb__json_raw_double(v)); }

static int add_num(cJSON *o, const char *name, double v) { return cJSON_AddNumberToObject(o, name, v) ? 0 : -1; }

static int add_str(cJSON *o, const char *name, const char *v) { return cJSON_AddStringToObject(o, name, v) ? 0 : -1; }

static int push(cJSON *a, cJSON *x)
{
    if (!x)
        return -1;
    if (!cJSON_AddItemToArray(a, x)) {
        cJSON_Delete(x);
        return -1;
    }
    return 0;
}

static nb_status get_int(const nb__jctx *c, const cJSON *o, const char *where, const char *name, int lo, int hi, int *out)
{
    double v = 0.0;
    nb_status s = nb__jwhole(c, o, where, name, lo, hi, &v);
    if (s == NB_OK)
        *out = (int)v;
    return s;
}

static nb_status get_u32(const nb__jctx *c, const cJSON *o, const char *where, const char *name, uint32_t *out)
{
    double v = 0.0;
    nb_status s = nb__jwhole(c, o, where, name, 0, 4294967295.0, &v);
    if (s == NB_OK)
        *out = (uint32_t)v;
    return s;
}


static nb_status genome_from_tree(const nb__jctx *c, const cJSON *o, const char *where, nb_genome **out);
static nb_status pop_from_tree(const nb__jctx *c, const cJSON *o, nb_pop **out);

nb_status nb__genome_from_tree(const char *src, const cJSON *o, const char *where, nb_genome **out, char *msg,
                               size_t msg_size)
{
    nb__jctx c = nb__jctx_make(src, msg, msg_size);
    return genome_from_tree(&c, o, where, out);
}

nb_status nb__pop_from_tree(const char *src, const cJSON *o, nb_pop **out, char *msg, size_t msg_size)
{
    nb__jctx c = nb__jctx_make(src, msg, msg_size);
    *out = NULL;
    return pop_from_tree(&c, o, out);
}

/* ------------------------------------------------------------------ genome */

static const char *kind_name(int k)
{
    switch (k) {
    case NB_NODE_BIAS: return "bias";
    case NB_NODE_INPUT: return "input";
    case NB_NODE_OUTPUT: return "output";
    default: return "hidden";
    }
}

static cJSON *genome_tree(const nb_genome *g)
{
    cJSON *o = cJSON_CreateObject(), *nodes, *conns;
    int i;
    if (!o)
        return NULL;
    if (add_str(o, "schema", "neatbiped.genome") || add_num(o, "version", NB_GENOME_SCHEMA_VERSION) ||
        add_num(o, "num_inputs", g->num_inputs) || add_num(o, "num_outputs", g->num_outputs))
        goto fail;
    if (nb__json_add_item(o, "nodes", nodes = cJSON_CreateArray()))
        goto fail;
    for (i = 0; i < g->num_nodes; i++) {
        cJSON *n = cJSON_CreateObject();
        if (push(nodes, n) || add_num(n, "marker", g->nodes[i].marker) || add_str(n, "kind", kind_name(g->nodes[i].kind)) ||
            add_num(n, "born", g->nodes[i].born))
            goto fail;
    }
    if (nb__json_add_item(o, "conns", conns = cJSON_CreateArray()))
        goto fail;
    for (i = 0; i < g->num_conns; i++) {
        const nb_conn_gene *cg = &g->conns[i];
        cJSON *n = cJSON_CreateObject();
        if (push(conns, n) || add_num(n, "marker", cg->marker) || add_num(n, "from", cg->from) || add_num(n, "to", cg->to) ||
            add_double(n, "weight", cg->weight) || add_num(n, "born", cg->born))
            goto fail;
    }
    return o;
fail:
    cJSON_Delete(o);
    return NULL;
}

nb_status nb_genome_to_json(const nb_genome *g, char **json, char *msg, size_t msg_size)
{
    nb__jctx c;
    cJSON *t;
    c = nb__jctx_make("nb_genome_to_json", msg, msg_size);
    if (json)
        *json = NULL;
    if (!g || !json)
        return nb__jfail(&c, NB_ERR_INVALID_ARG, "", "genome or json is NULL");
    if (!(t = genome_tree(g)))
        return nb__jnomem(&c);
    return nb__jto_text(&c, t, json);
}

/* Reads a genome object (header checked). where names its place, e.g. "genomes[3]". */
static nb_status genome_from_tree(const nb__jctx *c, const cJSON *o, const char *where, nb_genome **out)
{
    nb_status s;
    int ni, no, i;
    const cJSON *nodes, *conns, *x;
    nb_genome *g;
    char w[96], inner[MSG_MAX];
    *out = NULL;
    if (!cJSON_IsObject(o))
        return nb__jfail(c, NB_ERR_SCHEMA, where, "a genome must be a JSON object");
    {
        const cJSON *sc = member(o, "schema"), *v = member(o, "version");
        if (!sc || !cJSON_IsString(sc) || strcmp(sc->valuestring, "neatbiped.genome") != 0)
            return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"schema\" must be \"neatbiped.genome\"");
        if (!v || !cJSON_IsNumber(v))
            return nb__jfail(c, NB_ERR_SCHEMA, where, "missing or non-numeric field \"version\"");
        if (v->valuedouble != NB_GENOME_SCHEMA_VERSION)
            return nb__jfail(c, NB_ERR_VERSION, where, "field \"version\" = %.17g: this library reads genome version %d",
                         v->valuedouble, NB_GENOME_SCHEMA_VERSION);
    }
    if ((s = get_int(c, o, where, "num_inputs", 0, 100000, &ni)) || (s = get_int(c, o, where, "num_outputs", 1, 100000, &no)))
        return s;
    nodes = member(o, "nodes");
    conns = member(o, "conns");
    if (!cJSON_IsArray(nodes))
        return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"nodes\" must be an array");
    if (!cJSON_IsArray(conns))
        return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"conns\" must be an array");
    {
        int nn = cJSON_GetArraySize(nodes), nc = cJSON_GetArraySize(conns);
        if (nn > NB_MAX_GENOME_NODES)
            return nb__jfail(c, NB_ERR_SCHEMA, where, "%d nodes: a genome may have at most %d (NB_MAX_GENOME_NODES)", nn,
                         NB_MAX_GENOME_NODES);
        if (nc > NB_MAX_GENOME_CONNS)
            return nb__jfail(c, NB_ERR_SCHEMA, where, "%d connections: a genome may have at most %d (NB_MAX_GENOME_CONNS)", nc,
                         NB_MAX_GENOME_CONNS);
        if (!(g = nb__genome_new(ni, no, nn + 2, nc + 4)))
            return nb__jnomem(c);
    }
    i = 0;
    cJSON_ArrayForEach(x, nodes)
    {
        nb_node_gene *n = &g->nodes[i];
        const cJSON *k;
        snprintf(w, sizeof w, "%s%snodes[%d]", where, *where ? "." : "", i);
        if (!cJSON_IsObject(x)) {
            s = nb__jfail(c, NB_ERR_SCHEMA, w, "must be an object");
            goto fail;
        }
        if ((s = get_u32(c, x, w, "marker", &n->marker)) || (s = get_int(c, x, w, "born", 0, 2000000000, &n->born)))
            goto fail;
        k = member(x, "kind");
        if (!cJSON_IsString(k)) {
            s = nb__jfail(c, NB_ERR_SCHEMA, w, "field \"kind\" must be one of \"bias\", \"input\", \"output\", \"hidden\"");
            goto fail;
        }
        if (!strcmp(k->valuestring, "bias")) n->kind = NB_NODE_BIAS;
        else if (!strcmp(k->valuestring, "input")) n->kind = NB_NODE_INPUT;
        else if (!strcmp(k->valuestring, "output")) n->kind = NB_NODE_OUTPUT;
        else if (!strcmp(k->valuestring, "hidden")) n->kind = NB_NODE_HIDDEN;
        else {
            s = nb__jfail(c, NB_ERR_SCHEMA, w, "field \"kind\" = \"%.40s\" is not bias/input/output/hidden", k->valuestring);
            goto fail;
        }
        i++;
    }
    g->num_nodes = i;
    i = 0;
    cJSON_ArrayForEach(x, conns)
    {
        nb_conn_gene *cg = &g->conns[i];
        snprintf(w, sizeof w, "%s%sconns[%d]", where, *where ? "." : "", i);
        if (!cJSON_IsObject(x)) {
            s = nb__jfail(c, NB_ERR_SCHEMA, w, "must be an object");
            goto fail;
        }
        if ((s = get_u32(c, x, w, "marker", &cg->marker)) || (s = get_u32(c, x, w, "from", &cg->from)) ||
            (s = get_u32(c, x, w, "to", &cg->to)) || (s = nb__jnumber(c, x, w, "weight", &cg->weight)) ||
            (s = get_int(c, x, w, "born", 0, 2000000000, &cg->born)))
            goto fail;
        i++;
    }
    g->num_conns = i;
    nb__genome_sort(g);
    if (nb__genome_index(g) != 0) {   /* a large genome's node lookups in O(1) (compiling, checking) */
        s = nb__jnomem(c);
        goto fail;
    }
    if ((s = nb__genome_check(g, inner, sizeof inner)) != NB_OK) {
        s = nb__jfail(c, s, where, "%s", inner);
        goto fail;
    }
    *out = g;
    return NB_OK;
fail:
    nb_genome_destroy(g);
    return s;
}

static nb_status genome_from_text(const nb__jctx *c, const char *json, nb_genome **out)
{
    cJSON *root;
    const cJSON *o;
    nb_status s;
    if (out)
        *out = NULL;
    if (!out)
        return nb__jfail(c, NB_ERR_INVALID_ARG, "", "out is NULL");
    if ((s = nb__jparse(c, json, &root)) != NB_OK)
        return s;
    o = root;
    if (cJSON_IsObject(root) && cJSON_IsObject(member(root, "genome")) && !member(root, "nodes"))
        o = member(root, "genome");
    s = genome_from_tree(c, o, o == root ? "" : "genome", out);
    cJSON_Delete(root);
    return s;
}

static nb_status genome_text_v(const nb__jctx *c, const char *json, void *out)
{
    return genome_from_text(c, json, (nb_genome **)out);
}

nb_status nb_genome_from_json(const char *json, nb_genome **out, char *msg, size_t msg_size)
{
    nb__jctx c;
    c = nb__jctx_make("genome JSON", msg, msg_size);
    return genome_from_text(&c, json, out);
}

nb_status nb_genome_save(const nb_genome *g, const char *path, char *msg, size_t msg_size)
{
    char *s = NULL;
    if (!path)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_genome_save: path is NULL");
    nb_status st = nb_genome_to_json(g, &s, msg, msg_size);   /* before s is read */
    return nb__json_save_text(st, s, path, msg, msg_size);
}

nb_status nb_genome_load(const char *path, nb_genome **out, char *msg, size_t msg_size)
{
    if (out)
        *out = NULL;
    return nb__json_load_file(path, genome_text_v, out, msg, msg_size);
}

/* ------------------------------------------------------------------ config */

static cJSON *config_fields_tree(const nb_neat_config *cfg)
{
    cJSON *o = cJSON_CreateObject();
    if (o && nb__fields_write(o, nb__config_fields, nb__config_num_fields, cfg)) {
        cJSON_Delete(o);
        return NULL;
    }
    return o;
}

/* Reads the fields present in o into a copy of *cfg; unknown fields are errors ("schema" and
 * "version" are allowed; at the top level, the other sections of a config document). Only the fields
 * given are range-checked here. */
static nb_status config_from_fields(const nb__jctx *c, const cJSON *o, const char *where, nb_neat_config *cfg)
{
    /* a document without a "neat" section holds the NEAT fields at its top level, beside the
     * other sections a config document may have */
    static const char *const header[] = {"schema", "version", NULL}, *const top[] = {"schema", "version", "about", "trial", NULL};
    nb_neat_config tmp = *cfg;
    nb_status s;
    if (!cJSON_IsObject(o))
        return nb__jfail(c, NB_ERR_SCHEMA, where, "the NEAT config must be a JSON object");
    if ((s = nb__fields_read(c, o, where, nb__config_fields, nb__config_num_fields, &tmp, *where ? header : top)) != NB_OK)
        return s;
    *cfg = tmp;
    return NB_OK;
}

static nb_status config_from_text(const nb__jctx *c, const char *json, nb_neat_config *cfg)
{
    cJSON *root;
    const cJSON *o, *sc;
    nb_status s;
    if (!cfg)
        return nb__jfail(c, NB_ERR_INVALID_ARG, "", "cfg is NULL");
    if ((s = nb__jparse(c, json, &root)) != NB_OK)
        return s;
    o = root;
    if (!cJSON_IsObject(root)) {
        cJSON_Delete(root);
        return nb__jfail(c, NB_ERR_SCHEMA, "", "the document must be a JSON object");
    }
    sc = member(root, "schema");
    if (sc && cJSON_IsString(sc) && !strcmp(sc->valuestring, "neatbiped.config") &&
        (s = nb__jheader(c, root, "neatbiped.config", NB_CONFIG_SCHEMA_VERSION)) != NB_OK) {
        cJSON_Delete(root);
        return s;
    }
    if (member(root, "neat")) {
        o = member(root, "neat");
        s = config_from_fields(c, o, "neat", cfg);
    } else
        s = config_from_fields(c, o, "", cfg);
    cJSON_Delete(root);
    return s;
}

nb_status nb_neat_config_from_json(const char *json, nb_neat_config *cfg, char *msg, size_t msg_size)
{
    nb__jctx c;
    c = nb__jctx_make("config JSON", msg, msg_size);
    return config_from_text(&c, json, cfg);
}

nb_status nb_neat_config_to_json(const nb_neat_config *cfg, char **json, char *msg, size_t msg_size)
{
    nb__jctx c;
    cJSON *o;
    c = nb__jctx_make("nb_neat_config_to_json", msg, msg_size);
    if (json)
        *json = NULL;
    if (!cfg || !json)
        return nb__jfail(&c, NB_ERR_INVALID_ARG, "", "cfg or json is NULL");
    {   /* JSON has no NaN or infinity: such a field would be written as text no reader takes back */
        int i;
        for (i = 0; i < nb__config_num_fields; i++) {
            const nb__field *f = &nb__config_fields[i];
            double v;
            if (f->type != NB__FIELD_DOUBLE)
                continue;
            v = *(const double *)(const void *)((const char *)cfg + f->offset);
            if (!isfinite(v))
                return nb__jfail(&c, NB_ERR_INVALID_ARG, "", "field \"%s\" = %g is not finite", f->name, v);
        }
    }
    if (!(o = cJSON_CreateObject()))
        return nb__jnomem(&c);
    if (add_str(o, "schema", "neatbiped.config") || add_num(o, "version", NB_CONFIG_SCHEMA_VERSION) ||
        nb__json_add_item(o, "neat", config_fields_tree(cfg))) {
        cJSON_Delete(o);
        return nb__jnomem(&c);
    }
    return nb__jto_text(&c, o, json);
}

static nb_status config_text_v(const nb__jctx *c, const char *json, void *out)
{
    return config_from_text(c, json, (nb_neat_config *)out);
}

nb_status nb_neat_config_load(const char *path, nb_neat_config *cfg, char *msg, size_t msg_size)
{
    return nb__json_load_file(path, config_text_v, cfg, msg, msg_size);
}

/* ------------------------------------------------------------------ checkpoint */

static cJSON *u64_string(uint64_t v, int hex)
{
    char buf[32];
    if (hex)
        snprintf(buf, sizeof buf, "%016" PRIx64, v);
    else
        snprintf(buf, sizeof buf, "%" PRIu64, v);
    return cJSON_CreateString(buf);
}

static cJSON *pop_tree(const nb_pop *p)
{
    cJSON *o = cJSON_CreateObject(), *a;
    int i;
    if (!o)
        return NULL;
    if (add_str(o, "schema", "neatbiped.checkpoint") || add_num(o, "version", NB_CHECKPOINT_SCHEMA_VERSION) ||
        nb__json_add_item(o, "config", config_fields_tree(&p->cfg)) || nb__json_add_item(o, "seed", u64_string(p->seed, 0)))
        goto fail;
    if (nb__json_add_item(o, "rng", a = cJSON_CreateArray()))
        goto fail;
    for (i = 0; i < 4; i++)
        if (push(a, u64_string(p->rng.s[i], 1)))
            goto fail;
    if (add_num(o, "generation", p->generation) || add_num(o, "next_node_marker", p->next_node_marker) ||
        add_num(o, "next_conn_marker", p->next_conn_marker) || add_num(o, "next_species_id", p->next_species_id) ||
        add_double(o, "threshold", p->threshold))
        goto fail;
    if (nb__json_add_item(o, "genomes", a = cJSON_CreateArray()))
        goto fail;
    for (i = 0; i < p->size; i++)
        if (push(a, genome_tree(p->genomes[i])))
            goto fail;
    if (nb__json_add_item(o, "fitness", a = cJSON_CreateArray()))
        goto fail;
    for (i = 0; i < p->size; i++)
        if (push(a, p->fit_set[i] ? nb__json_raw_double(p->fitness[i]) : cJSON_CreateNull()))
            goto fail;
    if (nb__json_add_item(o, "species_of", a = cJSON_CreateArray()))
        goto fail;
    for (i = 0; i < p->size; i++)
        if (push(a, cJSON_CreateNumber(p->species_of[i])))
            goto fail;
    if (nb__json_add_item(o, "species", a = cJSON_CreateArray()))
        goto fail;
    for (i = 0; i < p->num_species; i++) {
        const nb_species *s = &p->species[i];
        cJSON *x = cJSON_CreateObject();
        if (push(a, x) || add_num(x, "id", s->id) || add_num(x, "created", s->created) ||
            add_double(x, "best_fitness", s->best_fitness) || add_num(x, "last_improved", s->last_improved) ||
            nb__json_add_item(x, "rep", genome_tree(s->rep)))
            goto fail;
    }
    if (p->best) {
        if (nb__json_add_item(o, "best", genome_tree(p->best)) || add_double(o, "best_fitness", p->best_fitness))
            goto fail;
    } else if (nb__json_add_item(o, "best", cJSON_CreateNull()))
        goto fail;
    if (p->has_stats) {
        cJSON *x = cJSON_CreateObject();
        if (nb__json_add_item(o, "stats", x) || add_num(x, "generation", p->stats.generation) ||
            add_double(x, "best_fitness", p->stats.best_fitness) || add_double(x, "mean_fitness", p->stats.mean_fitness) ||
            add_num(x, "num_species", p->stats.num_species) || add_double(x, "compat_threshold", p->stats.compat_threshold) ||
            add_double(x, "mean_nodes", p->stats.mean_nodes) || add_double(x, "mean_conns", p->stats.mean_conns) ||
            add_num(x, "champion", p->stats.champion))
            goto fail;
    } else if (nb__json_add_item(o, "stats", cJSON_CreateNull()))
        goto fail;
    return o;
fail:
    cJSON_Delete(o);
    return NULL;
}

nb_status nb_pop_to_json(const nb_pop *p, char **json, char *msg, size_t msg_size)
{
    nb__jctx c;
    cJSON *t;
    c = nb__jctx_make("nb_pop_to_json", msg, msg_size);
    if (json)
        *json = NULL;
    if (!p || !json)
        return nb__jfail(&c, NB_ERR_INVALID_ARG, "", "population or json is NULL");
    if (!(t = pop_tree(p)))
        return nb__jnomem(&c);
    return nb__jto_text(&c, t, json);
}

static nb_status genome_matches(const nb__jctx *c, const nb_genome *g, const nb_pop *p, const char *where)
{
    int i;
    if (g->num_inputs != p->cfg.num_inputs || g->num_outputs != p->cfg.num_outputs)
        return nb__jfail(c, NB_ERR_SCHEMA, where, "genome has %d inputs / %d outputs, the config %d / %d", g->num_inputs,
                     g->num_outputs, p->cfg.num_inputs, p->cfg.num_outputs);
    for (i = 0; i < g->num_nodes; i++)
        if (g->nodes[i].marker >= p->next_node_marker)
            return nb__jfail(c, NB_ERR_SCHEMA, where, "node marker %lu >= next_node_marker %lu", (unsigned long)g->nodes[i].marker,
                         (unsigned long)p->next_node_marker);
    for (i = 0; i < g->num_conns; i++)
        if (g->conns[i].marker >= p->next_conn_marker)
            return nb__jfail(c, NB_ERR_SCHEMA, where, "connection marker %lu >= next_conn_marker %lu",
                         (unsigned long)g->conns[i].marker, (unsigned long)p->next_conn_marker);
    return NB_OK;
}

static nb_status pop_from_tree(const nb__jctx *c, const cJSON *o, nb_pop **out)
{
    nb_status s;
    nb_neat_config cfg;
    nb_pop *p = NULL;
    const cJSON *a, *x;
    int i, n;
    char w[64], inner[MSG_MAX];
    if ((s = nb__jheader(c, o, "neatbiped.checkpoint", NB_CHECKPOINT_SCHEMA_VERSION)) != NB_OK)
        return s;
    nb_neat_config_default(&cfg);
    if ((s = config_from_fields(c, member(o, "config"), "config", &cfg)) != NB_OK)
        return s;
    if (nb_neat_config_validate(&cfg, inner, sizeof inner) != NB_OK)
        return nb__jfail(c, NB_ERR_SCHEMA, "config", "%s", inner);
    n = cfg.pop_size;
    if (!(p = nb__pop_alloc(n)))
        return nb__jnomem(c);
    p->cfg = cfg;
    if ((s = nb__ju64(c, o, "", "seed", 0, &p->seed)))
        goto fail;
    a = member(o, "rng");
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != 4) {
        s = nb__jfail(c, NB_ERR_SCHEMA, "", "field \"rng\" must be an array of 4 hexadecimal strings");
        goto fail;
    }
    i = 0;
    cJSON_ArrayForEach(x, a)
    {
        if (!cJSON_IsString(x)) {
            s = nb__jfail(c, NB_ERR_SCHEMA, "", "rng[%d] must be a hexadecimal string", i);
            goto fail;
        }
        {
            const char *q = x->valuestring;
            uint64_t v = 0;
            int nd = 0;
            for (; *q; q++, nd++) {
                int d = (*q >= '0' && *q <= '9') ? *q - '0' : (*q >= 'a' && *q <= 'f') ? *q - 'a' + 10
                        : (*q >= 'A' && *q <= 'F') ? *q - 'A' + 10 : -1;
                if (d < 0 || nd >= 16) {
                    s = nb__jfail(c, NB_ERR_SCHEMA, "", "rng[%d] = \"%.40s\" is not a 64-bit hexadecimal number", i, x->valuestring);
                    goto fail;
                }
                v = v * 16 + (uint64_t)d;
            }
            if (nd == 0) {
                s = nb__jfail(c, NB_ERR_SCHEMA, "", "rng[%d] is empty", i);
                goto fail;
            }
            p->rng.s[i] = v;
        }
        i++;
    }
    if (!(p->rng.s[0] | p->rng.s[1] | p->rng.s[2] | p->rng.s[3])) {
        s = nb__jfail(c, NB_ERR_SCHEMA, "", "field \"rng\" is all zero (not a valid xoshiro256** state)");
        goto fail;
    }
    if ((s = get_int(c, o, "", "generation", 0, 2000000000, &p->generation)) ||
        (s = get_u32(c, o, "", "next_node_marker", &p->next_node_marker)) ||
        (s = get_u32(c, o, "", "next_conn_marker", &p->next_conn_marker)) ||
        (s = get_int(c, o, "", "next_species_id", 0, 2000000000, &p->next_species_id)) ||
        (s = nb__jnumber(c, o, "", "threshold", &p->threshold)))
        goto fail;
    if (!(p->threshold > 0.0)) {
        s = nb__jfail(c, NB_ERR_SCHEMA, "", "field \"threshold\" = %.17g must be > 0", p->threshold);
        goto fail;
    }
    a = member(o, "genomes");
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != n) {
        s = nb__jfail(c, NB_ERR_SCHEMA, "", "field \"genomes\" must be an array of pop_size = %d genomes", n);
        goto fail;
    }
    i = 0;
    cJSON_ArrayForEach(x, a)
    {
        snprintf(w, sizeof w, "genomes[%d]", i);
        if ((s = genome_from_tree(c, x, w, &p->genomes[i])) || (s = genome_matches(c, p->genomes[i], p, w)))
            goto fail;
        i++;
    }
    a = member(o, "fitness");
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != n) {
        s = nb__jfail(c, NB_ERR_SCHEMA, "", "field \"fitness\" must be an array of %d numbers or nulls", n);
        goto fail;
    }
    i = 0;
    cJSON_ArrayForEach(x, a)
    {
        if (cJSON_IsNull(x))
            p->fit_set[i] = 0;
        else if (cJSON_IsNumber(x) && isfinite(x->valuedouble) && x->valuedouble >= 0.0) {
            p->fitness[i] = x->valuedouble;
            p->fit_set[i] = 1;
        } else {
            s = nb__jfail(c, NB_ERR_SCHEMA, "", "fitness[%d] must be a finite number >= 0 or null", i);
            goto fail;
        }
        i++;
    }
    a = member(o, "species");
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) < 1) {
        s = nb__jfail(c, NB_ERR_SCHEMA, "", "field \"species\" must be a non-empty array");
        goto fail;
    }
    p->species = (nb_species *)calloc((size_t)cJSON_GetArraySize(a), sizeof *p->species);
    if (!p->species) {
        s = nb__jnomem(c);
        goto fail;
    }
    i = 0;
    cJSON_ArrayForEach(x, a)
    {
        nb_species *sp = &p->species[i];
        snprintf(w, sizeof w, "species[%d]", i);
        if (!cJSON_IsObject(x)) {
            s = nb__jfail(c, NB_ERR_SCHEMA, w, "must be an object");
            goto fail;
        }
        p->num_species = i + 1; /* so a failure frees this slot's rep */
        if ((s = get_int(c, x, w, "id", 0, p->next_species_id - 1, &sp->id)) ||
            (s = get_int(c, x, w, "created", 0, p->generation, &sp->created)) ||
            (s = nb__jnumber(c, x, w, "best_fitness", &sp->best_fitness)) ||
            (s = get_int(c, x, w, "last_improved", 0, p->generation, &sp->last_improved)))
            goto fail;
        if (i > 0 && sp->id <= p->species[i - 1].id) {
            s = nb__jfail(c, NB_ERR_SCHEMA, w, "species ids must be increasing (id %d after %d)", sp->id, p->species[i - 1].id);
            goto fail;
        }
        {
            char w2[80];
            snprintf(w2, sizeof w2, "%s.rep", w);
            if ((s = genome_from_tree(c, member(x, "rep"), w2, &sp->rep)) || (s = genome_matches(c, sp->rep, p, w2)))
                goto fail;
        }
        i++;
    }
    a = member(o, "species_of");
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != n) {
        s = nb__jfail(c, NB_ERR_SCHEMA, "", "field \"species_of\" must be an array of %d species ids", n);
        goto fail;
    }
    i = 0;
    cJSON_ArrayForEach(x, a)
    {
        int j, ok = 0;
        if (cJSON_IsNumber(x) && x->valuedouble == floor(x->valuedouble))
            for (j = 0; j < p->num_species && !ok; j++)
                ok = (double)p->species[j].id == x->valuedouble;
        if (!ok) {
            s = nb__jfail(c, NB_ERR_SCHEMA, "", "species_of[%d] is not the id of a listed species", i);
            goto fail;
        }
        p->species_of[i] = (int)x->valuedouble;
        i++;
    }
    /* every listed species must have a member: nb_pop_advance reads each species' best member */
    for (i = 0; i < p->num_species; i++) {
        int j, used = 0;
        for (j = 0; j < n && !used; j++)
            used = p->species_of[j] == p->species[i].id;
        if (!used) {
            s = nb__jfail(c, NB_ERR_SCHEMA, "", "species[%d] (id %d) has no member in species_of", i, p->species[i].id);
            goto fail;
        }
    }
    x = member(o, "best");
    if (x && !cJSON_IsNull(x)) {
        if ((s = genome_from_tree(c, x, "best", &p->best)) || (s = genome_matches(c, p->best, p, "best")) ||
            (s = nb__jnumber(c, o, "", "best_fitness", &p->best_fitness)))
            goto fail;
    } else
        p->best_fitness = -1.0;
    x = member(o, "stats");
    if (x && !cJSON_IsNull(x)) {
        if ((s = get_int(c, x, "stats", "generation", 0, 2000000000, &p->stats.generation)) ||
            (s = nb__jnumber(c, x, "stats", "best_fitness", &p->stats.best_fitness)) ||
            (s = nb__jnumber(c, x, "stats", "mean_fitness", &p->stats.mean_fitness)) ||
            (s = get_int(c, x, "stats", "num_species", 0, 2000000000, &p->stats.num_species)) ||
            (s = nb__jnumber(c, x, "stats", "compat_threshold", &p->stats.compat_threshold)) ||
            (s = nb__jnumber(c, x, "stats", "mean_nodes", &p->stats.mean_nodes)) ||
            (s = nb__jnumber(c, x, "stats", "mean_conns", &p->stats.mean_conns)))
            goto fail;
        /* "champion" came later: -1 (unknown) in a checkpoint written before it, and so written back as -1 */
        p->stats.champion = -1;
        if (member(x, "champion") && (s = get_int(c, x, "stats", "champion", -1, n - 1, &p->stats.champion)))
            goto fail;
        p->has_stats = 1;
    }
    *out = p;
    return NB_OK;
fail:
    nb__pop_free(p);
    return s;
}

static nb_status pop_from_text(const nb__jctx *c, const char *json, nb_pop **out)
{
    cJSON *root;
    nb_status s;
    if (out)
        *out = NULL;
    if (!out)
        return nb__jfail(c, NB_ERR_INVALID_ARG, "", "out is NULL");
    if ((s = nb__jparse(c, json, &root)) != NB_OK)
        return s;
    s = pop_from_tree(c, root, out);
    cJSON_Delete(root);
    return s;
}

static nb_status pop_text_v(const nb__jctx *c, const char *json, void *out)
{
    return pop_from_text(c, json, (nb_pop **)out);
}

nb_status nb_pop_from_json(const char *json, nb_pop **out, char *msg, size_t msg_size)
{
    nb__jctx c;
    c = nb__jctx_make("checkpoint JSON", msg, msg_size);
    return pop_from_text(&c, json, out);
}

nb_status nb_pop_save(const nb_pop *p, const char *path, char *msg, size_t msg_size)
{
    char *s = NULL;
    if (!path)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_pop_save: path is NULL");
    nb_status st = nb_pop_to_json(p, &s, msg, msg_size);   /* before s is read */
    return nb__json_save_text(st, s, path, msg, msg_size);
}

nb_status nb_pop_load(const char *path, nb_pop **out, char *msg, size_t msg_size)
{
    if (out)
        *out = NULL;
    return nb__json_load_file(path, pop_text_v, out, msg, msg_size);
}
