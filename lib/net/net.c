/* Recurrent network runtime (paper eq. 1).
 *
 * Compiled form: neurons in genome node order (0 constant bias, 1 side bias, inputs, outputs,
 * hidden). For every non-input neuron i (i >= 2 + num_inputs) its incoming connections are the
 * slice row[i - first] .. row[i - first + 1] of the parallel arrays src[] (source neuron index)
 * and w[] (weight), in the genome's connection (marker) order.
 *
 * Timing, precisely. The state holds the activations y(t) of the last cycle. nb_net_step(x):
 *   1. y_0(t) = 1, y_1(t) = side bias, y_{2+k}(t) = x_k: the biases and the inputs given to THIS
 *      step overwrite their slots of the current activations;
 *   2. y_i(t+1) = sigma(sum_j w_ji * y_j(t)) for every output and hidden neuron i, all from the
 *      same y(t) (synchronous); sigma(z) = 1 / (1 + e^-z), the paper's plain logistic;
 *   3. y(t+1) becomes the current activations (biases and inputs carried over).
 * So an input given at step t reaches a neuron it feeds directly in the outputs of step t, and a
 * neuron d connections downstream of an input after d steps. A neuron without incoming
 * connections sits at sigma(0) = 0.5 after the first step. After reset every activation is 0.
 *
 * The state is two buffers of doubles that are swapped each step: no allocation, no copying. */
#include "neatbiped/net.h"
#include "nb_internal.h"
#include "../neat/neat_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct nb_net {
    int n, ni, no, nc, first;
    int *row;  /* n - first + 1 offsets */
    int *src;  /* nc source indices */
    double *w; /* nc weights */
};

struct nb_net_state {
    const nb_net *net;
    double *cur, *nxt;
    double side;
    int owned;
};

nb_status nb_net_compile(const nb_genome *g, nb_net **out, char *msg, size_t msg_size)
{
    nb_net *net;
    int i, k, nt;
    int *fill = NULL;
    if (!out)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_compile: out is NULL");
    *out = NULL;
    if (!g)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_compile: genome is NULL");
    net = (nb_net *)calloc(1, sizeof *net);
    if (!net)
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_net_compile: out of memory");
    net->n = g->num_nodes;
    net->ni = g->num_inputs;
    net->no = g->num_outputs;
    net->nc = g->num_conns;
    net->first = 2 + g->num_inputs;
    nt = net->n - net->first;
    net->row = (int *)calloc((size_t)nt + 1, sizeof *net->row);
    net->src = (int *)malloc(((size_t)net->nc + 1) * sizeof *net->src);
    net->w = (double *)malloc(((size_t)net->nc + 1) * sizeof *net->w);
    fill = (int *)calloc((size_t)nt + 1, sizeof *fill);
    if (!net->row || !net->src || !net->w || !fill) {
        free(fill);
        nb_net_destroy(net);
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_net_compile: out of memory");
    }
    for (k = 0; k < g->num_conns; k++) {
        int to = nb__genome_find_node(g, g->conns[k].to);
        if (to < net->first || nb__genome_find_node(g, g->conns[k].from) < 0) {
            free(fill);
            nb_net_destroy(net);
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_compile: connection %lu has a bad endpoint",
                           (unsigned long)g->conns[k].marker);
        }
        net->row[to - net->first + 1]++;
    }
    for (i = 0; i < nt; i++)
        net->row[i + 1] += net->row[i];
    for (k = 0; k < g->num_conns; k++) {
        int to = nb__genome_find_node(g, g->conns[k].to) - net->first;
        int at = net->row[to] + fill[to]++;
        net->src[at] = nb__genome_find_node(g, g->conns[k].from);
        net->w[at] = g->conns[k].weight;
    }
    free(fill);
    *out = net;
    return NB_OK;
}

void nb_net_destroy(nb_net *net)
{
    if (!net)
        return;
    free(net->row);
    free(net->src);
    free(net->w);
    free(net);
}

int nb_net_num_inputs(const nb_net *net) { return net ? net->ni : 0; }
int nb_net_num_outputs(const nb_net *net) { return net ? net->no : 0; }
int nb_net_num_neurons(const nb_net *net) { return net ? net->n : 0; }
int nb_net_num_conns(const nb_net *net) { return net ? net->nc : 0; }

/* header rounded up to a multiple of sizeof(double), then two buffers of n doubles */
static size_t header_size(void)
{
    return (sizeof(struct nb_net_state) + sizeof(double) - 1) / sizeof(double) * sizeof(double);
}

size_t nb_net_state_size(const nb_net *net)
{
    if (!net)
        return 0;
    return header_size() + 2 * (size_t)net->n * sizeof(double);
}

static nb_net_state *place(const nb_net *net, void *mem)
{
    nb_net_state *st = (nb_net_state *)mem;
    st->net = net;
    st->cur = (double *)(void *)((char *)mem + header_size());
    st->nxt = st->cur + net->n;
    st->side = 1.0;
    st->owned = 0;
    nb_net_state_reset(st);
    return st;
}

nb_status nb_net_state_init(const nb_net *net, void *mem, size_t mem_size, nb_net_state **out)
{
    if (out)
        *out = NULL;
    if (!net || !mem || !out)
        return NB_ERR_INVALID_ARG;
    if ((uintptr_t)mem % sizeof(double) != 0)
        return NB_ERR_INVALID_ARG;
    if (mem_size < nb_net_state_size(net))
        return NB_ERR_BUFFER;
    *out = place(net, mem);
    return NB_OK;
}

nb_status nb_net_state_create(const nb_net *net, nb_net_state **out)
{
    void *mem;
    if (out)
        *out = NULL;
    if (!net || !out)
        return NB_ERR_INVALID_ARG;
    if (!(mem = malloc(nb_net_state_size(net))))
        return NB_ERR_NOMEM;
    *out = place(net, mem);
    (*out)->owned = 1;
    return NB_OK;
}

void nb_net_state_destroy(nb_net_state *st)
{
    if (st && st->owned)
        free(st);
}

void nb_net_state_reset(nb_net_state *st)
{
    int n;
    if (!st)
        return;
    n = st->net->n;
    memset(st->cur, 0, (size_t)n * sizeof(double));
    memset(st->nxt, 0, (size_t)n * sizeof(double));
    st->cur[0] = st->nxt[0] = 1.0;
    st->cur[1] = st->nxt[1] = st->side;
}

void nb_net_state_set_side_bias(nb_net_state *st, double v)
{
    if (!st)
        return;
    st->side = v;
    st->cur[1] = st->nxt[1] = v;
}

void nb_net_step(nb_net_state *st, const double *inputs)
{
    const nb_net *net = st->net;
    double *restrict y = st->cur, *restrict z = st->nxt;
    const int *restrict row = net->row, *restrict src = net->src;
    const double *restrict w = net->w;
    int i, first = net->first, n = net->n;
    y[0] = 1.0;
    y[1] = st->side;
    for (i = 0; i < net->ni; i++)
        y[2 + i] = inputs[i];
    for (i = 0; i < first; i++)
        z[i] = y[i];
    for (i = first; i < n; i++) {
        int k, e = row[i - first + 1];
        double sum = 0.0;
        for (k = row[i - first]; k < e; k++)
            sum += w[k] * y[src[k]];
        z[i] = 1.0 / (1.0 + exp(-sum));
    }
    st->cur = z;
    st->nxt = y;
}

const double *nb_net_outputs(const nb_net_state *st)
{
    return st ? st->cur + 2 + st->net->ni : NULL;
}

const double *nb_net_activations(const nb_net_state *st)
{
    return st ? st->cur : NULL;
}
