/* nb_digraph: a simple directed graph (edge list in insertion order plus an adjacency bit matrix). */
#include "motif_internal.h"

#include <stdlib.h>
#include <string.h>

nb_status nb_digraph_create(int num_nodes, nb_digraph **out, char *msg, size_t msg_size)
{
    nb_digraph *g;
    size_t nn;
    if (!out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_digraph_create: out is NULL");
    *out = NULL;
    if (num_nodes < 0 || num_nodes > NB_DIGRAPH_MAX_NODES)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "num_nodes = %d is out of range 0..%d (NB_DIGRAPH_MAX_NODES, the most a motif graph has)",
                       num_nodes, NB_DIGRAPH_MAX_NODES);
    g = (nb_digraph *)calloc(1, sizeof *g);
    if (!g) return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_digraph_create: out of memory");
    g->n = num_nodes;
    g->words = (num_nodes + 63) / 64;
    nn = (size_t)num_nodes;
    g->outdeg = (int *)calloc(nn ? nn : 1, sizeof(int));
    g->indeg = (int *)calloc(nn ? nn : 1, sizeof(int));
    g->out = (uint64_t *)calloc(nn * (size_t)g->words + 1, sizeof(uint64_t));
    if (!g->outdeg || !g->indeg || !g->out) {
        nb_digraph_destroy(g);
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_digraph_create: out of memory for %d nodes", num_nodes);
    }
    *out = g;
    return NB_OK;
}

void nb_digraph_destroy(nb_digraph *g)
{
    if (!g) return;
    free(g->src);
    free(g->dst);
    free(g->outdeg);
    free(g->indeg);
    free(g->out);
    free(g);
}

static int has_edge(const nb_digraph *g, int a, int b)
{
    return (int)((g->out[(size_t)a * (size_t)g->words + (size_t)(b >> 6)] >> (b & 63)) & 1u);
}

nb_status nb_digraph_add_edge(nb_digraph *g, int from, int to, char *msg, size_t msg_size)
{
    if (!g) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_digraph_add_edge: graph is NULL");
    if (from < 0 || from >= g->n || to < 0 || to >= g->n)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                       "nb_digraph_add_edge: edge %d -> %d has a node out of range 0..%d", from, to, g->n - 1);
    if (from == to || has_edge(g, from, to)) return NB_OK;
    if (g->num_edges == g->cap) {
        int cap = g->cap ? 2 * g->cap : 16;
        int *s = (int *)realloc(g->src, (size_t)cap * sizeof(int));
        int *d;
        if (!s) return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_digraph_add_edge: out of memory for %d edges", cap);
        g->src = s;
        d = (int *)realloc(g->dst, (size_t)cap * sizeof(int));
        if (!d) return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_digraph_add_edge: out of memory for %d edges", cap);
        g->dst = d;
        g->cap = cap;
    }
    g->src[g->num_edges] = from;
    g->dst[g->num_edges] = to;
    g->num_edges++;
    g->outdeg[from]++;
    g->indeg[to]++;
    g->out[(size_t)from * (size_t)g->words + (size_t)(to >> 6)] |= (uint64_t)1 << (to & 63);
    return NB_OK;
}

nb_status nb_digraph_from_edges(int num_nodes, int num_edges, const int *edges, nb_digraph **out, char *msg,
                                size_t msg_size)
{
    nb_digraph *g;
    nb_status st;
    int i;
    if (!out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_digraph_from_edges: out is NULL");
    *out = NULL;
    if (num_edges < 0 || (num_edges > 0 && !edges))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_digraph_from_edges: num_edges = %d with edges %s",
                       num_edges, edges ? "given" : "NULL");
    st = nb_digraph_create(num_nodes, &g, msg, msg_size);
    if (st != NB_OK) return st;
    for (i = 0; i < num_edges; i++) {
        st = nb_digraph_add_edge(g, edges[2 * i], edges[2 * i + 1], msg, msg_size);
        if (st != NB_OK) {
            nb_digraph_destroy(g);
            return st;
        }
    }
    *out = g;
    return NB_OK;
}

nb_status nb_digraph_clone(const nb_digraph *g, nb_digraph **out, char *msg, size_t msg_size)
{
    if (!g) {
        if (out) *out = NULL;
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_digraph_clone: graph is NULL");
    }
    {
        /* from_edges on the interleaved list; cheap and keeps the insertion order */
        int *e = (int *)malloc((size_t)(g->num_edges ? g->num_edges : 1) * 2 * sizeof(int));
        nb_status st;
        int i;
        if (!e) {
            if (out) *out = NULL;
            return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_digraph_clone: out of memory");
        }
        for (i = 0; i < g->num_edges; i++) {
            e[2 * i] = g->src[i];
            e[2 * i + 1] = g->dst[i];
        }
        st = nb_digraph_from_edges(g->n, g->num_edges, e, out, msg, msg_size);
        free(e);
        return st;
    }
}

int nb_digraph_num_nodes(const nb_digraph *g) { return g ? g->n : 0; }
int nb_digraph_num_edges(const nb_digraph *g) { return g ? g->num_edges : 0; }

nb_status nb_digraph_edge(const nb_digraph *g, int i, int *from, int *to, char *msg, size_t msg_size)
{
    if (!g || i < 0 || i >= g->num_edges) return (!g) ? nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_digraph_edge: graph is NULL")
                     : nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_digraph_edge: edge index out of range");
    if (from) *from = g->src[i];
    if (to) *to = g->dst[i];
    return NB_OK;
}

int nb_digraph_has_edge(const nb_digraph *g, int from, int to)
{
    if (!g || from < 0 || to < 0 || from >= g->n || to >= g->n) return 0;
    return has_edge(g, from, to);
}

int nb_digraph_out_degree(const nb_digraph *g, int v)
{
    return (g && v >= 0 && v < g->n) ? g->outdeg[v] : 0;
}

int nb_digraph_in_degree(const nb_digraph *g, int v)
{
    return (g && v >= 0 && v < g->n) ? g->indeg[v] : 0;
}

int nb_digraph_num_mutual(const nb_digraph *g)
{
    int i, m = 0;
    if (!g) return 0;
    for (i = 0; i < g->num_edges; i++)
        if (g->src[i] < g->dst[i] && has_edge(g, g->dst[i], g->src[i])) m++;
    return m;
}
