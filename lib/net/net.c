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
#include <stdint.h>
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

/* e^x for the logistic, accurate to ~2 ulp over the whole range we use: x = k ln2 + r,
 * |r| <= ln2/2, e^r by its Taylor series to degree 13 (truncation < 1e-17 relative), times 2^k
 * built from the exponent bits. The argument is clamped to [-708, 708] (e^708 ~ 3e307); at that
 * point sigma is 0 or 1 to double precision anyway (sigma(-708) ~ 3e-308 instead of a subnormal).
 * Inlined and branch-free so the step loop stays ~3x faster than calling libm's exp. */
static inline double fast_exp(double x)
{
    const double shift = 6755399441055744.0; /* 1.5 * 2^52 */
    const double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
    double t, kd, r, p, scale;
    int64_t k, bits;
    x = x > 708.0 ? 708.0 : x < -708.0 ? -708.0 : x;
    t = x * 1.4426950408889634 + shift;
    kd = t - shift;
    memcpy(&bits, &t, sizeof bits);
    k = bits - (int64_t)0x4338000000000000LL;
    r = (x - kd * ln2_hi) - kd * ln2_lo;
    p = 1.0 / 6227020800.0;
    p = p * r + 1.0 / 479001600.0;
    p = p * r + 1.0 / 39916800.0;
    p = p * r + 1.0 / 3628800.0;
    p = p * r + 1.0 / 362880.0;
    p = p * r + 1.0 / 40320.0;
    p = p * r + 1.0 / 5040.0;
    p = p * r + 1.0 / 720.0;
    p = p * r + 1.0 / 120.0;
    p = p * r + 1.0 / 24.0;
    p = p * r + 1.0 / 6.0;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    bits = (k + 1023) << 52;
    memcpy(&scale, &bits, sizeof scale);
    return p * scale;
}

#if defined(__GNUC__) && !defined(NB_NET_SCALAR)
#define NB_NET_VECTOR 1
/* Four logistics at once with GCC/Clang vector extensions: the same IEEE operations in the same
 * order as fast_exp, so the result is bit-identical to the scalar path on every target (no FMA
 * contraction: -std=c99 implies -ffp-contract=off). */
typedef double nb_v4d __attribute__((vector_size(32)));
typedef int64_t nb_v4i __attribute__((vector_size(32)));
static inline __attribute__((always_inline)) void v4_sigmoid(double *zp)
{
    const nb_v4d shift = {6755399441055744.0, 6755399441055744.0, 6755399441055744.0, 6755399441055744.0};
    const nb_v4d hi = {708.0, 708.0, 708.0, 708.0}, lo = -hi, one = {1.0, 1.0, 1.0, 1.0};
    nb_v4d z, x, t, kd, r, p, scale;
    nb_v4i m, k;
    memcpy(&z, zp, sizeof z);
    x = -z;
    m = x > hi;
    x = (nb_v4d)(((nb_v4i)x & ~m) | ((nb_v4i)hi & m));
    m = x < lo;
    x = (nb_v4d)(((nb_v4i)x & ~m) | ((nb_v4i)lo & m));
    t = x * 1.4426950408889634 + shift;
    kd = t - shift;
    k = (nb_v4i)t - (int64_t)0x4338000000000000LL;
    r = (x - kd * 6.93147180369123816490e-01) - kd * 1.90821492927058770002e-10;
    p = r * (1.0 / 6227020800.0) + 1.0 / 479001600.0;
    p = p * r + 1.0 / 39916800.0;
    p = p * r + 1.0 / 3628800.0;
    p = p * r + 1.0 / 362880.0;
    p = p * r + 1.0 / 40320.0;
    p = p * r + 1.0 / 5040.0;
    p = p * r + 1.0 / 720.0;
    p = p * r + 1.0 / 120.0;
    p = p * r + 1.0 / 24.0;
    p = p * r + 1.0 / 6.0;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    scale = (nb_v4d)((k + 1023) << 52);
    z = one / (one + p * scale);
    memcpy(zp, &z, sizeof z);
}
#endif

#if defined(NB_NET_VECTOR) && defined(__x86_64__) && defined(__linux__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__)
/* an AVX2 clone chosen at load time where the CPU has it; the baseline clone uses SSE2 */
#define NB_STEP_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define NB_STEP_CLONES
#endif

/* hidden helper for the tests: the logistic as the step computes it */
NB_HIDDEN double nb__net_sigmoid(double z);
double nb__net_sigmoid(double z) { return 1.0 / (1.0 + fast_exp(-z)); }

NB_STEP_CLONES void nb_net_step(nb_net_state *st, const double *inputs)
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
    /* sums first, then the logistic over a contiguous run (independent, pipelines well) */
    for (i = first; i < n; i++) {
        int k, e = row[i - first + 1];
        double sum = 0.0;
        for (k = row[i - first]; k < e; k++)
            sum += w[k] * y[src[k]];
        z[i] = sum;
    }
#ifdef NB_NET_VECTOR
    for (i = first; i + 4 <= n; i += 4)
        v4_sigmoid(z + i);
    for (; i < n; i++)
        z[i] = 1.0 / (1.0 + fast_exp(-z[i]));
#else
    for (i = first; i < n; i++)
        z[i] = 1.0 / (1.0 + fast_exp(-z[i]));
#endif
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
