/* Genomes: creation, copies, invariants, compatibility distance, mutations and crossover.
 * See neat_internal.h for the layout and its invariants. */
#include "neat_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int nb__num_fixed(int ni, int no) { return 2 + ni + no; }

nb_genome *nb__genome_new(int ni, int no, int cap_nodes, int cap_conns)
{
    nb_genome *g = (nb_genome *)calloc(1, sizeof *g);
    if (!g)
        return NULL;
    g->num_inputs = ni;
    g->num_outputs = no;
    if (cap_nodes < 1) cap_nodes = 1;
    if (cap_conns < 1) cap_conns = 1;
    g->nodes = (nb_node_gene *)malloc((size_t)cap_nodes * sizeof *g->nodes);
    g->conns = (nb_conn_gene *)malloc((size_t)cap_conns * sizeof *g->conns);
    if (!g->nodes || !g->conns) {
        free(g->nodes);
        free(g->conns);
        free(g);
        return NULL;
    }
    g->cap_nodes = cap_nodes;
    g->cap_conns = cap_conns;
    return g;
}

int nb__genome_reserve(nb_genome *g, int nodes, int conns)
{
    if (nodes > g->cap_nodes) {
        int cap = g->cap_nodes * 2 > nodes ? g->cap_nodes * 2 : nodes;
        nb_node_gene *v = (nb_node_gene *)realloc(g->nodes, (size_t)cap * sizeof *v);
        if (!v)
            return -1;
        g->nodes = v;
        g->cap_nodes = cap;
    }
    if (conns > g->cap_conns) {
        int cap = g->cap_conns * 2 > conns ? g->cap_conns * 2 : conns;
        nb_conn_gene *v = (nb_conn_gene *)realloc(g->conns, (size_t)cap * sizeof *v);
        if (!v)
            return -1;
        g->conns = v;
        g->cap_conns = cap;
    }
    return 0;
}

void nb_genome_destroy(nb_genome *g)
{
    if (!g)
        return;
    free(g->nodes);
    free(g->conns);
    free(g->node_ix);
    free(g);
}

nb_status nb_genome_clone(const nb_genome *g, nb_genome **out, char *msg, size_t msg_size)
{
    nb_genome *c;
    if (!g || !out)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_genome_clone: g or out is NULL");
    *out = NULL;
    /* a little headroom so the usual mutation does not reallocate */
    c = nb__genome_new(g->num_inputs, g->num_outputs, g->num_nodes + 2, g->num_conns + 4);
    if (!c)
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_genome_clone: out of memory");
    memcpy(c->nodes, g->nodes, (size_t)g->num_nodes * sizeof *c->nodes);
    memcpy(c->conns, g->conns, (size_t)g->num_conns * sizeof *c->conns);
    c->num_nodes = g->num_nodes;
    c->num_conns = g->num_conns;
    *out = c;
    return NB_OK;
}

nb_status nb_genome_create_minimal(const nb_neat_config *cfg, uint64_t seed, nb_genome **out, char *msg, size_t msg_size)
{
    nb_status st;
    nb_genome *g;
    nb_rng rng;
    int ni, no, nf, i, j, k;
    if (!out)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_genome_create_minimal: out is NULL");
    *out = NULL;
    if ((st = nb_neat_config_validate(cfg, msg, msg_size)) != NB_OK)
        return st;
    ni = cfg->num_inputs;
    no = cfg->num_outputs;
    nf = nb__num_fixed(ni, no);
    g = nb__genome_new(ni, no, nf + 2, (2 + ni) * no + 4); /* <= NB_MAX_MINIMAL_CONNS + 4: validated */
    if (!g)
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_genome_create_minimal: out of memory");
    for (i = 0; i < nf; i++) {
        g->nodes[i].marker = (uint32_t)i;
        g->nodes[i].kind = i < 2 ? NB_NODE_BIAS : i < 2 + ni ? NB_NODE_INPUT : NB_NODE_OUTPUT;
        g->nodes[i].born = 0;
    }
    g->num_nodes = nf;
    nb_rng_seed(&rng, seed, 1);
    /* connection from source s (bias or input) to output o has marker o_index*(2+ni) + s; without
     * the side bias (cfg->side_bias 0) the source 1 is left out and its markers stay unused, so
     * the others keep their numbers */
    k = 0;
    for (j = 0; j < no; j++)
        for (i = 0; i < 2 + ni; i++) {
            nb_conn_gene *c = &g->conns[k];
            if (i == 1 && !cfg->side_bias)
                continue;
            c->marker = (uint32_t)(j * (2 + ni) + i);
            c->from = (uint32_t)i;
            c->to = (uint32_t)(2 + ni + j);
            c->weight = (2.0 * nb_rng_uniform(&rng) - 1.0) * cfg->init_weight_range;
            c->born = 0;
            k++;
        }
    g->num_conns = k;
    *out = g;
    return NB_OK;
}

int nb_genome_num_inputs(const nb_genome *g) { return g ? g->num_inputs : 0; }
int nb_genome_num_outputs(const nb_genome *g) { return g ? g->num_outputs : 0; }
int nb_genome_num_nodes(const nb_genome *g) { return g ? g->num_nodes : 0; }
int nb_genome_num_conns(const nb_genome *g) { return g ? g->num_conns : 0; }

/* The node index of a loaded genome: an open-addressing table marker -> index, built once by the
 * loaders (nb__genome_index) for genomes too large for a binary search per lookup to be cheap
 * (nb_net_compile looks every connection's endpoints up once per block of neurons). Every answer is
 * verified against the node array, so a table left stale by a later mutation (which moves nodes)
 * can only miss, never mislead: a miss, or a probe run longer than NB_INDEX_PROBES (markers chosen
 * to collide), falls back to the binary search. The table is never written after it is built, so
 * lookups from several threads are safe. */
#define NB_INDEX_MIN_NODES 256
#define NB_INDEX_PROBES 32

/* Fibonacci hashing: the top bits of marker * 2^64/phi, so every bit of the marker counts. */
static uint32_t index_slot(uint32_t marker, int bits) { return (uint32_t)(((uint64_t)marker * 0x9E3779B97F4A7C15ull) >> (64 - bits)); }

int nb__genome_index(nb_genome *g)
{
    uint32_t cap = 2, mask, k;
    int32_t *ix;
    int i, bits = 1;
    free(g->node_ix);
    g->node_ix = NULL;
    g->node_ix_bits = 0;
    if (g->num_nodes < NB_INDEX_MIN_NODES || g->num_nodes > (1 << 28))
        return 0;
    while (cap < 2u * (uint32_t)g->num_nodes) {
        cap <<= 1;
        bits++;
    }
    if (!(ix = (int32_t *)malloc((size_t)cap * sizeof *ix)))
        return -1;
    mask = cap - 1;
    for (k = 0; k < cap; k++)
        ix[k] = -1;
    for (i = 0; i < g->num_nodes; i++) {
        uint32_t h = index_slot(g->nodes[i].marker, bits);
        while (ix[h] >= 0)
            h = (h + 1) & mask;
        ix[h] = (int32_t)i;
    }
    g->node_ix = ix;
    g->node_ix_bits = bits;
    return 0;
}

int nb__genome_find_node(const nb_genome *g, uint32_t marker)
{
    int lo = 0, hi = g->num_nodes - 1;
    if (g->node_ix) {
        uint32_t mask = ((uint32_t)1 << g->node_ix_bits) - 1, h = index_slot(marker, g->node_ix_bits);
        int probe;
        for (probe = 0; probe < NB_INDEX_PROBES; probe++, h = (h + 1) & mask) {
            int32_t i = g->node_ix[h];
            if (i < 0)
                break;
            if (i < g->num_nodes && g->nodes[i].marker == marker)
                return (int)i;
        }
    }
    while (lo <= hi) {
        int mid = lo + (hi - lo) / 2;
        uint32_t m = g->nodes[mid].marker;
        if (m == marker)
            return mid;
        if (m < marker)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}

int nb__genome_find_conn(const nb_genome *g, uint32_t marker)
{
    int lo = 0, hi = g->num_conns - 1;
    while (lo <= hi) {
        int mid = lo + (hi - lo) / 2;
        uint32_t m = g->conns[mid].marker;
        if (m == marker)
            return mid;
        if (m < marker)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}

int nb__genome_has_edge(const nb_genome *g, uint32_t from, uint32_t to)
{
    int i;
    for (i = 0; i < g->num_conns; i++)
        if (g->conns[i].from == from && g->conns[i].to == to)
            return 1;
    return 0;
}

nb_status nb_genome_node(const nb_genome *g, int i, nb_node_info *out, char *msg, size_t msg_size)
{
    if (!g || !out || i < 0 || i >= g->num_nodes)
        return (!g || !out) ? nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_genome_node: g or out is NULL")
                     : nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_genome_node: index %d outside [0, %d)", i, g->num_nodes);
    out->marker = g->nodes[i].marker;
    out->kind = (nb_node_kind)g->nodes[i].kind;
    out->born = g->nodes[i].born;
    return NB_OK;
}

nb_status nb_genome_conn(const nb_genome *g, int i, nb_conn_info *out, char *msg, size_t msg_size)
{
    const nb_conn_gene *c;
    if (!g || !out || i < 0 || i >= g->num_conns)
        return (!g || !out) ? nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_genome_conn: g or out is NULL")
                     : nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_genome_conn: index %d outside [0, %d)", i, g->num_conns);
    c = &g->conns[i];
    out->marker = c->marker;
    out->from = nb__genome_find_node(g, c->from);
    out->to = nb__genome_find_node(g, c->to);
    out->weight = c->weight;
    out->born = c->born;
    return NB_OK;
}

static int cmp_node(const void *a, const void *b)
{
    uint32_t x = ((const nb_node_gene *)a)->marker, y = ((const nb_node_gene *)b)->marker;
    return x < y ? -1 : x > y;
}

static int cmp_conn(const void *a, const void *b)
{
    uint32_t x = ((const nb_conn_gene *)a)->marker, y = ((const nb_conn_gene *)b)->marker;
    return x < y ? -1 : x > y;
}

void nb__genome_sort(nb_genome *g)
{
    if (g->num_nodes > 1)
        qsort(g->nodes, (size_t)g->num_nodes, sizeof *g->nodes, cmp_node);
    if (g->num_conns > 1)
        qsort(g->conns, (size_t)g->num_conns, sizeof *g->conns, cmp_conn);
}

static const char *kind_str(int k)
{
    switch (k) {
    case NB_NODE_BIAS: return "bias";
    case NB_NODE_INPUT: return "input";
    case NB_NODE_OUTPUT: return "output";
    case NB_NODE_HIDDEN: return "hidden";
    default: return "unknown";
    }
}

/* (from, to, marker) of a connection, sorted to find two connections joining the same pair. */
typedef struct edge_key { uint32_t from, to, marker; } edge_key;

static int cmp_edge_key(const void *a, const void *b)
{
    const edge_key *x = (const edge_key *)a, *y = (const edge_key *)b;
    if (x->from != y->from) return x->from < y->from ? -1 : 1;
    if (x->to != y->to) return x->to < y->to ? -1 : 1;
    return x->marker < y->marker ? -1 : x->marker > y->marker;
}

/* Two connections joining the same (from, to): of all such pairs, the one whose first marker is
 * the lowest, and the next marker of that pair (the same pair a scan in marker order meets first).
 * O(n log n). Returns 1 and fills *a, *b if there is one, 0 if none, -1 if out of memory. */
static int duplicate_edge(const nb_genome *g, uint32_t *a, uint32_t *b)
{
    edge_key *k;
    int i, found = 0;
    if (g->num_conns < 2)
        return 0;
    if (!(k = (edge_key *)malloc((size_t)g->num_conns * sizeof *k)))
        return -1;
    for (i = 0; i < g->num_conns; i++) {
        k[i].from = g->conns[i].from;
        k[i].to = g->conns[i].to;
        k[i].marker = g->conns[i].marker;
    }
    qsort(k, (size_t)g->num_conns, sizeof *k, cmp_edge_key);
    for (i = 0; i + 1 < g->num_conns; i++)
        if (k[i].from == k[i + 1].from && k[i].to == k[i + 1].to && (!found || k[i].marker < *a)) {
            *a = k[i].marker;
            *b = k[i + 1].marker;
            found = 1;
            while (i + 1 < g->num_conns && k[i].from == k[i + 1].from && k[i].to == k[i + 1].to)
                i++;   /* the rest of this pair's group */
        }
    free(k);
    return found;
}

nb_status nb__genome_check(const nb_genome *g, char *msg, size_t msg_size)
{
    int i, nf = nb__num_fixed(g->num_inputs, g->num_outputs);
    uint32_t da = 0, db = 0;
    if (g->num_nodes < nf)
        return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "genome has %d nodes, needs at least %d (2 biases + %d inputs + %d outputs)",
                       g->num_nodes, nf, g->num_inputs, g->num_outputs);
    for (i = 0; i < g->num_nodes; i++) {
        const nb_node_gene *n = &g->nodes[i];
        int want = i < 2 ? NB_NODE_BIAS : i < 2 + g->num_inputs ? NB_NODE_INPUT : i < nf ? NB_NODE_OUTPUT : NB_NODE_HIDDEN;
        if (i > 0 && n->marker == g->nodes[i - 1].marker)
            return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "nodes: duplicate marker %lu", (unsigned long)n->marker);
        if (i < nf && n->marker != (uint32_t)i)
            return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "nodes: fixed neuron %d must have marker %d (has %lu)", i, i,
                           (unsigned long)n->marker);
        if (n->kind != want)
            return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "nodes: node with marker %lu has kind \"%s\", expected \"%s\" (the "
                           "first 2 nodes are biases, then %d inputs, %d outputs, then hidden neurons)",
                           (unsigned long)n->marker, kind_str(n->kind), kind_str(want), g->num_inputs, g->num_outputs);
        if (n->born < 0)
            return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "nodes: node %lu has born = %d < 0", (unsigned long)n->marker, n->born);
    }
    for (i = 0; i < g->num_conns; i++) {
        const nb_conn_gene *c = &g->conns[i];
        int t;
        if (i > 0 && c->marker == g->conns[i - 1].marker)
            return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "conns: duplicate marker %lu", (unsigned long)c->marker);
        if (nb__genome_find_node(g, c->from) < 0)
            return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "conns: connection %lu comes from unknown node %lu",
                           (unsigned long)c->marker, (unsigned long)c->from);
        t = nb__genome_find_node(g, c->to);
        if (t < 0)
            return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "conns: connection %lu goes to unknown node %lu",
                           (unsigned long)c->marker, (unsigned long)c->to);
        if (t < 2 + g->num_inputs)
            return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "conns: connection %lu goes into bias/input node %lu",
                           (unsigned long)c->marker, (unsigned long)c->to);
        if (!isfinite(c->weight))
            return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "conns: connection %lu has a non-finite weight",
                           (unsigned long)c->marker);
        if (c->born < 0)
            return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "conns: connection %lu has born = %d < 0", (unsigned long)c->marker, c->born);
    }
    switch (duplicate_edge(g, &da, &db)) {
    case 0:
        return NB_OK;
    case 1: {
        const nb_conn_gene *c = &g->conns[nb__genome_find_conn(g, da)];
        return nb_fail(msg, msg_size, NB_ERR_SCHEMA, "conns: connections %lu and %lu both join %lu -> %lu", (unsigned long)da,
                       (unsigned long)db, (unsigned long)c->from, (unsigned long)c->to);
    }
    default:
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "out of memory checking the genome's %d connections", g->num_conns);
    }
}

/* delta = G / N^k + c * W (compat_form 0) or c1 * E / N^k + c2 * D / N^k + c3 * W (compat_form 1).
 * G = E + D counts CONNECTION genes without a matching marker: excess genes E lie beyond the other
 * genome's highest marker, disjoint genes D within it; node genes are not counted (a node is
 * implied by its connections). N is the number of connection genes of the larger genome, taken
 * as 1 when it is below compat_norm_min_genes (Stanley: "N can be set to 1 if both genomes are
 * small") or below 1. W is the mean |weight difference| of matching connection genes (0 if none
 * match). Form 0 adds the integer G before dividing, as it always did. */
double nb_genome_distance(const nb_genome *a, const nb_genome *b, const nb_neat_config *cfg)
{
    int i = 0, j = 0, match = 0, disjoint = 0, excess, n;
    double wsum = 0.0, nk, d;
    if (!a || !b || !cfg)
        return NAN;
    while (i < a->num_conns && j < b->num_conns) {
        uint32_t ma = a->conns[i].marker, mb = b->conns[j].marker;
        if (ma == mb) {
            wsum += fabs(a->conns[i].weight - b->conns[j].weight);
            match++;
            i++;
            j++;
        } else if (ma < mb) {
            disjoint++;
            i++;
        } else {
            disjoint++;
            j++;
        }
    }
    excess = (a->num_conns - i) + (b->num_conns - j);
    n = a->num_conns > b->num_conns ? a->num_conns : b->num_conns;
    if (n < 1 || n < cfg->compat_norm_min_genes)
        n = 1;
    nk = cfg->compat_k == 1.0 ? (double)n : pow((double)n, cfg->compat_k);
    if (cfg->compat_form == 1) {
        d = cfg->compat_c1 * (double)excess / nk + cfg->compat_c2 * (double)disjoint / nk;
        if (match > 0)
            d += cfg->compat_c3 * (wsum / match);
        return d;
    }
    d = (double)(disjoint + excess) / nk;
    if (match > 0)
        d += cfg->compat_c * (wsum / match);
    return d;
}

/* FNV-1a over 64-bit words, each word mixed first (splitmix64's finaliser) so that nearby values
 * spread; the fields in a fixed order with fixed widths, so the value is the same everywhere. */
static uint64_t mix64(uint64_t x)
{
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ULL;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebULL;
    x ^= x >> 31;
    return x;
}

static uint64_t hash_word(uint64_t h, uint64_t w)
{
    h ^= mix64(w);
    h *= 0x100000001b3ULL;
    return h;
}

uint64_t nb_genome_hash(const nb_genome *g)
{
    uint64_t h = 0xcbf29ce484222325ULL;
    int i;
    if (!g)
        return 0;
    h = hash_word(h, ((uint64_t)(uint32_t)g->num_inputs << 32) | (uint32_t)g->num_outputs);
    h = hash_word(h, ((uint64_t)(uint32_t)g->num_nodes << 32) | (uint32_t)g->num_conns);
    for (i = 0; i < g->num_nodes; i++)
        h = hash_word(h, ((uint64_t)g->nodes[i].marker << 8) | (uint64_t)(g->nodes[i].kind & 0xff));
    for (i = 0; i < g->num_conns; i++) {
        const nb_conn_gene *c = &g->conns[i];
        uint64_t wb;
        memcpy(&wb, &c->weight, sizeof wb);
        h = hash_word(h, c->marker);
        h = hash_word(h, ((uint64_t)c->from << 32) | c->to);
        h = hash_word(h, wb);
    }
    return h ? h : 1; /* 0 is kept for "no genome" */
}

/* ------------------------------------------------------------------ innovations */

void nb__innov_clear(nb_innov_table *t) { t->n = 0; }

void nb__innov_free(nb_innov_table *t)
{
    free(t->v);
    free(t->scratch);
    t->v = NULL;
    t->scratch = NULL;
    t->n = t->cap = t->scratch_cap = 0;
}

static nb_innov *innov_push(nb_innov_table *t)
{
    if (t->n == t->cap) {
        int cap = t->cap ? t->cap * 2 : 64;
        nb_innov *v = (nb_innov *)realloc(t->v, (size_t)cap * sizeof *v);
        if (!v)
            return NULL;
        t->v = v;
        t->cap = cap;
    }
    return &t->v[t->n++];
}

/* Marker of connection from -> to in this generation (new if first seen); 0 on success. */
static int innov_conn(nb_innov_table *t, uint32_t from, uint32_t to, uint32_t *marker)
{
    int i;
    nb_innov *e;
    for (i = 0; i < t->n; i++)
        if (t->v[i].kind == 0 && t->v[i].a == from && t->v[i].b == to) {
            *marker = t->v[i].m1;
            return 0;
        }
    if (!(e = innov_push(t)))
        return -1;
    e->kind = 0;
    e->a = from;
    e->b = to;
    e->m1 = t->next_conn++;
    e->node = 0;
    e->m2 = 0;
    *marker = e->m1;
    return 0;
}

/* ------------------------------------------------------------------ mutations */

static double clampw(double w, double m) { return w > m ? m : w < -m ? -m : w; }

int nb__mutate_weights(nb_genome *g, const nb_neat_config *cfg, nb_rng *rng)
{
    int i, n = g->num_conns;
    /* genes at index >= first_new are the newest weight_new_gene_fraction of the genome */
    int first_new = n - (int)ceil(cfg->weight_new_gene_fraction * n);
    for (i = 0; i < n; i++) {
        double f = i >= first_new ? cfg->weight_new_gene_factor : 1.0;
        double pr = cfg->weight_replace_prob * f, pp = cfg->weight_perturb_prob * f;
        double u = nb_rng_uniform(rng);
        nb_conn_gene *c = &g->conns[i];
        if (pr > 1.0) pr = 1.0;
        if (u < pr)
            c->weight = (2.0 * nb_rng_uniform(rng) - 1.0) * cfg->weight_replace_range;
        else if (u < pr + pp) {
            double delta = cfg->weight_perturb_uniform ? (2.0 * nb_rng_uniform(rng) - 1.0) * cfg->weight_perturb_power
                                                       : cfg->weight_perturb_sigma * nb_rng_normal(rng);
            c->weight = clampw(c->weight + delta, cfg->weight_max);
        }
    }
    return 0;
}

int nb__genome_add_outputs(nb_genome *g, int k, int born)
{
    const uint32_t nf = (uint32_t)nb__num_fixed(g->num_inputs, g->num_outputs);
    int i;
    if (k < 1) return 0;
    if (nb__genome_reserve(g, g->num_nodes + k, g->num_conns) != 0) return -1;
    /* hidden markers (>= the old fixed count) move up by k, the order unchanged; the new outputs take
     * the freed markers, right after the old outputs */
    for (i = 0; i < g->num_conns; i++) {
        if (g->conns[i].from >= nf) g->conns[i].from += (uint32_t)k;
        if (g->conns[i].to >= nf) g->conns[i].to += (uint32_t)k;
    }
    for (i = g->num_nodes - 1; i >= (int)nf; i--) {
        g->nodes[i + k] = g->nodes[i];
        g->nodes[i + k].marker += (uint32_t)k;
    }
    for (i = 0; i < k; i++) {
        g->nodes[nf + (uint32_t)i].marker = nf + (uint32_t)i;
        g->nodes[nf + (uint32_t)i].kind = NB_NODE_OUTPUT;
        g->nodes[nf + (uint32_t)i].born = born;
    }
    g->num_nodes += k;
    g->num_outputs += k;
    if (g->node_ix) (void)nb__genome_index(g);   /* rebuilt (if memory runs out, dropped: lookups still work) */
    return 0;
}

static int insert_node(nb_genome *g, uint32_t marker, int born)
{
    int i = g->num_nodes;
    while (i > 0 && g->nodes[i - 1].marker > marker) {
        g->nodes[i] = g->nodes[i - 1];
        i--;
    }
    g->nodes[i].marker = marker;
    g->nodes[i].kind = NB_NODE_HIDDEN;
    g->nodes[i].born = born;
    g->num_nodes++;
    return i;
}

static void insert_conn(nb_genome *g, const nb_conn_gene *c)
{
    int i = g->num_conns;
    while (i > 0 && g->conns[i - 1].marker > c->marker) {
        g->conns[i] = g->conns[i - 1];
        i--;
    }
    g->conns[i] = *c;
    g->num_conns++;
}

static void remove_conn_at(nb_genome *g, int i)
{
    memmove(&g->conns[i], &g->conns[i + 1], (size_t)(g->num_conns - i - 1) * sizeof *g->conns);
    g->num_conns--;
}

/* Splits a random connection a -> b (weight w) into a -> n (weight 1) and n -> b (weight w);
 * the split connection is removed. Markers come from the generation's table keyed by the split
 * connection's marker. */
static int add_node_at(nb_genome *g, int ci, nb_innov_table *t, int gen);

int nb__mutate_add_node(nb_genome *g, nb_rng *rng, nb_innov_table *t, int gen)
{
    if (g->num_conns == 0)
        return 0;
    return add_node_at(g, (int)nb_rng_below(rng, (uint32_t)g->num_conns), t, gen);
}

/* add_node_split_bias 0 (Stanley's NEAT C++): the split connection does not come from a bias;
 * up to 20 random picks, no change if all come from one */
static int mutate_add_node_cfg(nb_genome *g, const nb_neat_config *cfg, nb_rng *rng, nb_innov_table *t, int gen)
{
    int attempt;
    if (cfg->add_node_split_bias && !cfg->add_node_prefer_old)
        return nb__mutate_add_node(g, rng, t, gen);
    if (g->num_conns == 0)
        return 0;
    for (attempt = 0; attempt < 20; attempt++) {
        int ci;
        if (cfg->add_node_prefer_old && g->num_conns < 15) {
            /* Stanley's NEAT C++ for small genomes: from the oldest gene on, each taken with 0.3 */
            for (ci = 0; ci < g->num_conns && nb_rng_uniform(rng) >= 0.3; ci++)
                ;
            if (ci == g->num_conns)
                continue;
        } else
            ci = (int)nb_rng_below(rng, (uint32_t)g->num_conns);
        if (cfg->add_node_split_bias || g->conns[ci].from > 1)
            return add_node_at(g, ci, t, gen);
    }
    return 0;
}

static int add_node_at(nb_genome *g, int ci, nb_innov_table *t, int gen)
{
    int i;
    nb_conn_gene old, c1, c2;
    nb_innov *e = NULL;
    uint32_t node, m1, m2;
    old = g->conns[ci];
    for (i = 0; i < t->n; i++)
        if (t->v[i].kind == 1 && t->v[i].a == old.marker) {
            e = &t->v[i];
            break;
        }
    if (e) {
        node = e->node;
        m1 = e->m1;
        m2 = e->m2;
    } else {
        node = t->next_node;
        m1 = t->next_conn;
        m2 = t->next_conn + 1;
    }
    if (nb__genome_find_node(g, node) >= 0)
        return 0; /* cannot happen with the invariants; be safe */
    if (nb__genome_reserve(g, g->num_nodes + 1, g->num_conns + 1) != 0)
        return -1;
    if (!e) {
        /* register the split and both new edges (so add-conn of the same pair reuses them) */
        int n0 = t->n;
        nb_innov *x, *y, *z;
        if (!(x = innov_push(t)) || !(y = innov_push(t)) || !(z = innov_push(t))) {
            t->n = n0;
            return -1;
        }
        x = &t->v[n0];
        y = &t->v[n0 + 1];
        z = &t->v[n0 + 2];
        x->kind = 1; x->a = old.marker; x->b = 0; x->node = node; x->m1 = m1; x->m2 = m2;
        y->kind = 0; y->a = old.from; y->b = node; y->m1 = m1; y->node = 0; y->m2 = 0;
        z->kind = 0; z->a = node; z->b = old.to; z->m1 = m2; z->node = 0; z->m2 = 0;
        t->next_node++;
        t->next_conn += 2;
    }
    remove_conn_at(g, ci);
    insert_node(g, node, gen);
    c1.marker = m1; c1.from = old.from; c1.to = node; c1.weight = 1.0; c1.born = gen;
    c2.marker = m2; c2.from = node; c2.to = old.to; c2.weight = old.weight; c2.born = gen;
    insert_conn(g, &c1);
    insert_conn(g, &c2);
    return 0;
}

/* Whether node marker `target` can be reached from node marker `start` along connections (a path
 * of length >= 0). Depth-first over node indices with the table's scratch, which grows only when
 * a genome is larger than any before it (so the inner loop of nb_pop_advance does not allocate).
 * Returns 1 / 0, or -1 on allocation failure. */
static int reaches(const nb_genome *g, nb_innov_table *t, uint32_t start, uint32_t target)
{
    int n = g->num_nodes, top = 0, i, k;
    if (start == target)
        return 1;
    if (t->scratch_cap < 2 * n) {
        int cap = 2 * n > 64 ? 2 * n : 64;
        int *v = (int *)realloc(t->scratch, (size_t)cap * sizeof *v);
        if (!v)
            return -1;
        t->scratch = v;
        t->scratch_cap = cap;
    }
    /* scratch[0 .. n): visited flags by node index; scratch[n ..): the stack of node indices */
    for (i = 0; i < n; i++)
        t->scratch[i] = 0;
    i = nb__genome_find_node(g, start);
    if (i < 0)
        return 0;
    t->scratch[i] = 1;
    t->scratch[n + top++] = i;
    while (top > 0) {
        uint32_t u = g->nodes[t->scratch[n + --top]].marker;
        for (k = 0; k < g->num_conns; k++) {
            int v;
            if (g->conns[k].from != u)
                continue;
            if (g->conns[k].to == target)
                return 1;
            v = nb__genome_find_node(g, g->conns[k].to);
            if (v >= 0 && !t->scratch[v]) {
                t->scratch[v] = 1;
                t->scratch[n + top++] = v; /* each node pushed once: top < n */
            }
        }
    }
    return 0;
}

/* Adds a connection between two unconnected nodes, or (self_loop_fraction of the time) a
 * self-loop; never into a bias or input. With allow_recurrent 0, never a self-loop nor a
 * connection that closes a loop; with side_bias 0, never one from node 1. Up to 20 random
 * attempts; no change if all fail. */
int nb__mutate_add_conn(nb_genome *g, const nb_neat_config *cfg, nb_rng *rng, nb_innov_table *t, int gen)
{
    int attempt, first_target = 2 + g->num_inputs;
    int ntargets = g->num_nodes - first_target;
    if (ntargets <= 0)
        return 0;
    for (attempt = 0; attempt < 20; attempt++) {
        uint32_t from, to, marker;
        nb_conn_gene c;
        int ti = first_target + (int)nb_rng_below(rng, (uint32_t)ntargets);
        to = g->nodes[ti].marker;
        if (cfg->allow_recurrent && nb_rng_uniform(rng) < cfg->self_loop_fraction)
            from = to;
        else {
            from = g->nodes[nb_rng_below(rng, (uint32_t)g->num_nodes)].marker;
            if (from == to)
                continue;
        }
        if (from == 1 && !cfg->side_bias)
            continue;
        if (nb__genome_has_edge(g, from, to))
            continue;
        if (!cfg->allow_recurrent) {
            int r = reaches(g, t, to, from);
            if (r < 0)
                return -1;
            if (r)
                continue;
        }
        if (nb__genome_reserve(g, g->num_nodes, g->num_conns + 1) != 0)
            return -1;
        if (innov_conn(t, from, to, &marker) != 0)
            return -1;
        if (nb__genome_find_conn(g, marker) >= 0)
            return 0; /* defensive: marker already present */
        c.marker = marker;
        c.from = from;
        c.to = to;
        c.weight = (2.0 * nb_rng_uniform(rng) - 1.0) *
                   (cfg->new_conn_weight_range < 0.0 ? cfg->weight_replace_range : cfg->new_conn_weight_range);
        c.born = gen;
        insert_conn(g, &c);
        return 0;
    }
    return 0;
}

/* Removes a random connection, then every hidden node left with no connection at all. A genome
 * keeps at least one connection. */
int nb__mutate_remove_conn(nb_genome *g, nb_rng *rng)
{
    int ci, i, j, k, nf = nb__num_fixed(g->num_inputs, g->num_outputs);
    uint32_t ends[2];
    if (g->num_conns <= 1)
        return 0;
    ci = (int)nb_rng_below(rng, (uint32_t)g->num_conns);
    ends[0] = g->conns[ci].from;
    ends[1] = g->conns[ci].to;
    remove_conn_at(g, ci);
    for (k = 0; k < 2; k++) {
        int ni = nb__genome_find_node(g, ends[k]), used = 0;
        if (ni < nf)
            continue; /* fixed neurons stay (also covers "not found" = -1) */
        for (j = 0; j < g->num_conns && !used; j++)
            used = g->conns[j].from == ends[k] || g->conns[j].to == ends[k];
        if (!used) {
            for (i = ni; i + 1 < g->num_nodes; i++)
                g->nodes[i] = g->nodes[i + 1];
            g->num_nodes--;
        }
    }
    return 0;
}

/* Applies the paper's mutations to a child in a fixed order: structural (add node, add
 * connection, remove connection, each with its probability), then the weights. With
 * mutate_exclusive 1 at most one of them, in that order (the first whose draw succeeds). */
int nb__genome_mutate(nb_genome *g, const nb_neat_config *cfg, nb_rng *rng, nb_innov_table *t, int gen)
{
    if (cfg->mutate_exclusive) {
        /* Stanley's NEAT: a child with a new node or connection keeps its parents' weights, so
         * the innovation is tried on a known network; only the others get weight mutations */
        if (nb_rng_uniform(rng) < cfg->add_node_prob)
            return mutate_add_node_cfg(g, cfg, rng, t, gen);
        if (nb_rng_uniform(rng) < cfg->add_conn_prob)
            return nb__mutate_add_conn(g, cfg, rng, t, gen);
        if (nb_rng_uniform(rng) < cfg->remove_conn_prob)
            return nb__mutate_remove_conn(g, rng);
        if (nb_rng_uniform(rng) < cfg->weight_mutate_prob)
            nb__mutate_weights(g, cfg, rng);
        return 0;
    }
    if (nb_rng_uniform(rng) < cfg->add_node_prob && mutate_add_node_cfg(g, cfg, rng, t, gen) != 0)
        return -1;
    if (nb_rng_uniform(rng) < cfg->add_conn_prob && nb__mutate_add_conn(g, cfg, rng, t, gen) != 0)
        return -1;
    if (nb_rng_uniform(rng) < cfg->remove_conn_prob && nb__mutate_remove_conn(g, rng) != 0)
        return -1;
    if (nb_rng_uniform(rng) < cfg->weight_mutate_prob)
        nb__mutate_weights(g, cfg, rng);
    return 0;
}

/* Crossover by markers. The child has exactly the structure of `fit` (the fitter parent: its
 * disjoint and excess genes, its nodes); each matching connection takes its weight from either
 * parent with equal chance. */
nb_genome *nb__crossover(const nb_genome *fit, const nb_genome *other, nb_rng *rng)
{
    return nb__crossover_avg(fit, other, 0, rng);
}

/* average 1: every matching connection takes the mean of the parents' weights (Stanley's NEAT
 * C++ does this for a share of its crossovers, crossover_average_prob) */
nb_genome *nb__crossover_avg(const nb_genome *fit, const nb_genome *other, int average, nb_rng *rng)
{
    nb_genome *c;
    int i, j = 0;
    if (nb_genome_clone(fit, &c, NULL, 0) != NB_OK)
        return NULL;
    for (i = 0; i < c->num_conns; i++) {
        uint32_t m = c->conns[i].marker;
        while (j < other->num_conns && other->conns[j].marker < m)
            j++;
        if (j < other->num_conns && other->conns[j].marker == m) {
            if (average)
                c->conns[i].weight = 0.5 * (c->conns[i].weight + other->conns[j].weight);
            else if (nb_rng_uniform(rng) < 0.5)
                c->conns[i].weight = other->conns[j].weight;
        }
    }
    return c;
}
