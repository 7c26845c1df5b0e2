/* Recurrent network runtime (paper eq. 1).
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
 * The sum of neuron i is formed from 0.0, left to right, in the genome's connection (marker)
 * order: sum = sum + w * y[src], no fused multiply-add (lib/export emits exactly this).
 *
 * Compiled form (one contiguous block, so that a host can supply the memory): the non-input
 * neurons are grouped in blocks of NB_NET_W "lanes" that are summed side by side, one SIMD lane
 * per neuron. Within chunks of NB_NET_CHUNK neurons, neurons are sorted by in-degree (descending,
 * then by index) before they are cut into blocks, so the neurons of a block have nearly the same
 * number of connections. A block of length L holds L entries {w[W], src[W]}: entry k, lane l is
 * the k-th connection of the block's l-th neuron; a neuron with fewer than L connections is
 * padded with w = 0 from neuron 0 (the constant bias, y_0 = 1), which adds +0.0 and leaves the
 * sum's bits unchanged (the sum, started at +0.0, is never -0.0, and y_0 is finite). A lane
 * without a neuron (the last block of a chunk) writes to neuron 0, whose value is restored
 * afterwards. Each lane thus performs exactly the scalar operations of its neuron, so the SIMD
 * paths (GCC vector extensions: SSE2 baseline, AVX2 and x86-64-v4 clones chosen at load time)
 * and the portable scalar path give the same bits; a test compares every path the CPU has.
 * The logistic's exponential is nb_net_exp.h's (shared with lib/export).
 *
 * Options (nb_net_options): a steepness s is folded into the weights at compile time (w stored as
 * s*w; s = 1 stores w itself, so the default network is unchanged to the bit and its step does
 * not pay for the option); cycles > 1 repeats the whole cycle with the same inputs inside
 * nb_net_step. The test helpers nb__net_step_scalar / _path always do ONE cycle.
 *
 * The state is two buffers of doubles that are swapped each step: no allocation, no copying. */
#include "neatbiped/net.h"
#include "nb_internal.h"
#include "../neat/neat_internal.h"
#include "nb_net_exp.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#ifndef NB_NET_W
#define NB_NET_W 4 /* lanes per block */
#endif
#define W NB_NET_W
#define NB_NET_CHUNK 128 /* neurons sorted together (stack scratch: 3 * 4 * CHUNK bytes) */
#define NB_NET_ALIGN 64

typedef struct nb_net_ent {
    double w[W];
    int32_t s[W];
} nb_net_ent;

struct nb_net {
    int n, ni, no, nc, first, nt, nblk;
    int cycles;              /* options.cycles: cycles per nb_net_step */
    double steepness;        /* options.steepness, already folded into ent[].w */
    size_t nent;             /* entries of all blocks */
    const nb_net_ent *ent;   /* nent entries, block after block */
    const int32_t *blen;     /* nblk block lengths */
    const int32_t *dst;      /* nblk * W destination neurons (0 for an empty lane) */
    void *alloc;             /* what nb_net_compile allocated; NULL in caller memory */
};

struct nb_net_state {
    const nb_net *net;
    double *cur, *nxt; /* y(t) and the buffer y(t+1) is written to, n doubles each */
    double side;
    int owned;
};

static size_t round_up(size_t v, size_t a) { return (v + a - 1) / a * a; }

/* What nb_net_compile (which may allocate) computes once: each connection's source neuron and the
 * connections grouped by target neuron, in marker order within a target. With it a compile is
 * O(c log n + n); without it (nb_net_compile_into and nb_net_compiled_size allocate nothing) each
 * chunk of NB_NET_CHUNK neurons passes over every connection. Both give the same bytes. */
typedef struct nb_net_scratch {
    int32_t *start;   /* nt + 1: the connections into non-input neuron t are by_tgt[start[t] .. start[t + 1]) */
    int32_t *by_tgt;  /* num_conns connection indices */
    int32_t *src;     /* num_conns: the source neuron of connection k */
} nb_net_scratch;

/* Fills a scratch (arrays of nt + 1, num_conns and num_conns); -1 if a connection has a bad
 * endpoint (*bad = the first, in marker order, as the chunk scan finds it). */
static int scratch_fill(const nb_genome *g, int first, int nt, nb_net_scratch *x, int *bad)
{
    int k, t;
    for (t = 0; t <= nt; t++)
        x->start[t] = 0;
    for (k = 0; k < g->num_conns; k++) {
        int to = nb__genome_find_node(g, g->conns[k].to), from = nb__genome_find_node(g, g->conns[k].from);
        if (to < first || from < 0) {
            *bad = k;
            return -1;
        }
        x->src[k] = (int32_t)from;
        x->start[to - first + 1]++;
    }
    for (t = 0; t < nt; t++)
        x->start[t + 1] += x->start[t];
    for (k = 0; k < g->num_conns; k++) {   /* stable: marker order within each target */
        int to = nb__genome_find_node(g, g->conns[k].to) - first;
        x->by_tgt[x->start[to]++] = (int32_t)k;
    }
    for (t = nt; t > 0; t--)   /* start[t] was advanced to start[t + 1]: shift back */
        x->start[t] = x->start[t - 1];
    x->start[0] = 0;
    return 0;
}

/* In-degrees of the non-input neurons first+c0 .. first+c0+cn-1 and their order (degree
 * descending, index ascending). Returns 0, or -1 if a connection has a bad endpoint (*bad = its
 * index). */
static int chunk_order(const nb_genome *g, int first, int c0, int cn, int32_t *deg, int32_t *ord, int *bad,
                       const nb_net_scratch *x)
{
    int i, j, k;
    for (i = 0; i < cn; i++)
        deg[i] = x ? x->start[c0 + i + 1] - x->start[c0 + i] : 0;
    for (k = 0; !x && k < g->num_conns; k++) {
        int t = nb__genome_find_node(g, g->conns[k].to) - first - c0;
        if (t < -c0 || nb__genome_find_node(g, g->conns[k].from) < 0) {
            *bad = k;
            return -1;
        }
        if (t >= 0 && t < cn)
            deg[t]++;
    }
    for (i = 0; i < cn; i++) { /* insertion sort: stable, small n */
        int32_t v = (int32_t)i;
        for (j = i; j > 0 && deg[ord[j - 1]] < deg[v]; j--)
            ord[j] = ord[j - 1];
        ord[j] = v;
    }
    return 0;
}

/* Entries needed by all blocks; validates the endpoints. */
static nb_status plan(const nb_genome *g, size_t *nent, int *nblk, const nb_net_scratch *x, char *msg, size_t msg_size)
{
    int32_t deg[NB_NET_CHUNK], ord[NB_NET_CHUNK];
    int first = 2 + g->num_inputs, nt = g->num_nodes - first, c0, b, bad = 0;
    size_t total = 0;
    if (nt < 0 || g->num_conns < 0)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_compile: genome has %d nodes for %d inputs",
                       g->num_nodes, g->num_inputs);
    *nblk = 0;
    for (c0 = 0; c0 < nt || (c0 == 0 && g->num_conns > 0); c0 += NB_NET_CHUNK) {
        int cn = nt - c0 < NB_NET_CHUNK ? nt - c0 : NB_NET_CHUNK;
        if (chunk_order(g, first, c0, cn, deg, ord, &bad, x) != 0)
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_compile: connection %lu has a bad endpoint",
                           (unsigned long)g->conns[bad].marker);
        for (b = 0; b * W < cn; b++)
            total += (size_t)deg[ord[b * W]];
        *nblk += (cn + W - 1) / W;
    }
    *nent = total;
    return NB_OK;
}

static size_t layout(size_t nent, int nblk, size_t *off_ent, size_t *off_blen, size_t *off_dst)
{
    size_t at = round_up(sizeof(struct nb_net), NB_NET_ALIGN);
    *off_ent = at;
    at += nent * sizeof(nb_net_ent);
    *off_blen = at;
    at += (size_t)nblk * sizeof(int32_t);
    *off_dst = at;
    at += (size_t)nblk * W * sizeof(int32_t);
    return at;
}

nb_status nb_net_compiled_size(const nb_genome *g, size_t *bytes, char *msg, size_t msg_size)
{
    size_t nent, a, b, c;
    int nblk;
    nb_status s;
    if (bytes)
        *bytes = 0;
    if (!g || !bytes)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_compiled_size: g or bytes is NULL");
    if ((s = plan(g, &nent, &nblk, NULL, msg, msg_size)) != NB_OK)
        return s;
    *bytes = layout(nent, nblk, &a, &b, &c) + NB_NET_ALIGN - 1;
    return NB_OK;
}

void nb_net_options_default(nb_net_options *o)
{
    if (!o)
        return;
    o->steepness = 1.0;
    o->cycles = 1;
}

void nb_net_options_from_config(const nb_neat_config *cfg, nb_net_options *o)
{
    nb_net_options_default(o);
    if (!o || !cfg)
        return;
    o->steepness = cfg->net_steepness;
    o->cycles = cfg->net_cycles;
}

void nb_net_options_get(const nb_net *net, nb_net_options *out)
{
    nb_net_options_default(out);
    if (!out || !net)
        return;
    out->steepness = net->steepness;
    out->cycles = net->cycles;
}

static nb_status check_options(const nb_net_options *o, char *msg, size_t msg_size)
{
    if (!(o->steepness >= 1e-6 && o->steepness <= 1e6)) /* also refuses NaN */
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_compile: option steepness = %.17g out of range [1e-06, 1e+06]",
                       o->steepness);
    if (o->cycles < 1 || o->cycles > 1000)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_compile: option cycles = %d out of range [1, 1000]", o->cycles);
    return NB_OK;
}

/* The compile into caller memory; x: nb_net_compile's connections grouped by target, or NULL. */
static nb_status compile_into(const nb_genome *g, const nb_net_options *opt, void *mem, size_t size, nb_net **out,
                              const nb_net_scratch *x, char *msg, size_t msg_size)
{
    nb_net_options o;
    int32_t deg[NB_NET_CHUNK], ord[NB_NET_CHUNK], fill[NB_NET_CHUNK];
    size_t nent, off_ent, off_blen, off_dst, need, pad, e0;
    int nblk, first, nt, c0, b0, bad = 0, i, k;
    nb_net *net;
    nb_net_ent *ent;
    int32_t *blen, *dst;
    char *base;
    nb_status s;
    if (out)
        *out = NULL;
    if (!out)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_compile: out is NULL");
    if (!g)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_compile: genome is NULL");
    if (!mem)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_compile_into: mem is NULL");
    if (opt)
        o = *opt;
    else
        nb_net_options_default(&o);
    if ((s = check_options(&o, msg, msg_size)) != NB_OK)
        return s;
    if ((s = plan(g, &nent, &nblk, x, msg, msg_size)) != NB_OK)
        return s;
    need = layout(nent, nblk, &off_ent, &off_blen, &off_dst);
    /* the same requirement at every alignment, so a size that works once always works */
    pad = (NB_NET_ALIGN - (size_t)((uintptr_t)mem % NB_NET_ALIGN)) % NB_NET_ALIGN;
    if (size < need + NB_NET_ALIGN - 1)
        return nb_fail(msg, msg_size, NB_ERR_BUFFER,
                       "nb_net_compile_into: buffer of %lu bytes too small, %lu needed (nb_net_compiled_size)",
                       (unsigned long)size, (unsigned long)(need + NB_NET_ALIGN - 1));
    base = (char *)mem + pad;
    net = (nb_net *)(void *)base;
    ent = (nb_net_ent *)(void *)(base + off_ent);
    blen = (int32_t *)(void *)(base + off_blen);
    dst = (int32_t *)(void *)(base + off_dst);
    memset(net, 0, sizeof *net);
    net->n = g->num_nodes;
    net->ni = g->num_inputs;
    net->no = g->num_outputs;
    net->nc = g->num_conns;
    net->first = first = 2 + g->num_inputs;
    net->nt = nt = g->num_nodes - first;
    net->nblk = nblk;
    net->nent = nent;
    net->ent = ent;
    net->blen = blen;
    net->dst = dst;
    net->alloc = NULL;
    net->cycles = o.cycles;
    net->steepness = o.steepness;
    /* padding everywhere (w = +0.0 from neuron 0), then the connections in genome order */
    for (e0 = 0; e0 < nent; e0++)
        for (i = 0; i < W; i++) {
            ent[e0].w[i] = 0.0;
            ent[e0].s[i] = 0;
        }
    e0 = 0;
    b0 = 0;
    for (c0 = 0; c0 < nt; c0 += NB_NET_CHUNK) {
        int cn = nt - c0 < NB_NET_CHUNK ? nt - c0 : NB_NET_CHUNK, nb = (cn + W - 1) / W, b;
        size_t boff[NB_NET_CHUNK / W], at = e0;
        chunk_order(g, first, c0, cn, deg, ord, &bad, x); /* validated by plan */
        for (b = 0; b < nb; b++) {
            blen[b0 + b] = deg[ord[b * W]];
            boff[b] = at;
            at += (size_t)blen[b0 + b];
            for (i = 0; i < W; i++)
                dst[(size_t)(b0 + b) * W + i] = b * W + i < cn ? first + c0 + ord[b * W + i] : 0;
        }
        /* fill[j]: lane position (b * W + l) of chunk neuron j, then its next entry */
        for (i = 0; i < cn; i++)
            deg[ord[i]] = i; /* deg reused: position of neuron j */
        for (i = 0; i < cn; i++)
            fill[i] = 0;
        if (x) {   /* the chunk's connections only, target by target, each target's in marker order */
            for (i = 0; i < cn; i++) {
                int32_t j, q = deg[i];
                for (j = x->start[c0 + i]; j < x->start[c0 + i + 1]; j++) {
                    nb_net_ent *e = &ent[boff[q / W] + (size_t)fill[i]++];
                    e->w[q % W] = o.steepness * g->conns[x->by_tgt[j]].weight; /* as below */
                    e->s[q % W] = x->src[x->by_tgt[j]];
                }
            }
        }
        for (k = 0; !x && k < g->num_conns; k++) {
            int t = nb__genome_find_node(g, g->conns[k].to) - first - c0, q;
            nb_net_ent *e;
            if (t < 0 || t >= cn)
                continue;
            q = deg[t];
            e = &ent[boff[q / W] + (size_t)fill[t]++];
            e->w[q % W] = o.steepness * g->conns[k].weight; /* exact (the weight itself) when 1 */
            e->s[q % W] = (int32_t)nb__genome_find_node(g, g->conns[k].from);
        }
        e0 = at;
        b0 += nb;
    }
    *out = net;
    return NB_OK;
}

nb_status nb_net_compile_into(const nb_genome *g, void *mem, size_t size, nb_net **out, char *msg, size_t msg_size)
{
    return compile_into(g, NULL, mem, size, out, NULL, msg, msg_size);
}

nb_status nb_net_compile_into_with(const nb_genome *g, const nb_net_options *opt, void *mem, size_t size, nb_net **out,
                                   char *msg, size_t msg_size)
{
    return compile_into(g, opt, mem, size, out, NULL, msg, msg_size);
}

nb_status nb_net_compile(const nb_genome *g, nb_net **out, char *msg, size_t msg_size)
{
    return nb_net_compile_with(g, NULL, out, msg, msg_size);
}

nb_status nb_net_compile_with(const nb_genome *g, const nb_net_options *opt, nb_net **out, char *msg, size_t msg_size)
{
    size_t bytes, nent, a, b, c;
    int nblk, nt, bad = 0;
    void *mem;
    nb_status s;
    nb_net_scratch x;
    if (!out)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_compile: out is NULL");
    *out = NULL;
    if (!g)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_compile: genome is NULL");
    if (opt && (s = check_options(opt, msg, msg_size)) != NB_OK)
        return s;
    nt = g->num_nodes - (2 + g->num_inputs);
    if (nt < 0 || g->num_conns < 0)
        return plan(g, &nent, &nblk, NULL, msg, msg_size);   /* its message */
    x.start = (int32_t *)malloc((size_t)(nt + 1) * sizeof *x.start);
    x.by_tgt = (int32_t *)malloc((size_t)(g->num_conns ? g->num_conns : 1) * sizeof *x.by_tgt);
    x.src = (int32_t *)malloc((size_t)(g->num_conns ? g->num_conns : 1) * sizeof *x.src);
    if (!x.start || !x.by_tgt || !x.src) {
        s = nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_net_compile: out of memory");
        goto done;
    }
    if (scratch_fill(g, 2 + g->num_inputs, nt, &x, &bad) != 0) {
        s = nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_compile: connection %lu has a bad endpoint",
                    (unsigned long)g->conns[bad].marker);
        goto done;
    }
    if ((s = plan(g, &nent, &nblk, &x, msg, msg_size)) != NB_OK)
        goto done;
    bytes = layout(nent, nblk, &a, &b, &c) + NB_NET_ALIGN - 1;
    if (!(mem = malloc(bytes))) {
        s = nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_net_compile: out of memory");
        goto done;
    }
    if ((s = compile_into(g, opt, mem, bytes, out, &x, msg, msg_size)) != NB_OK) {
        free(mem);
        goto done;
    }
    (*out)->alloc = mem;
done:
    free(x.start);
    free(x.by_tgt);
    free(x.src);
    return s;
}

void nb_net_destroy(nb_net *net)
{
    if (net && net->alloc)
        free(net->alloc);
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

nb_status nb_net_state_init(const nb_net *net, void *mem, size_t mem_size, nb_net_state **out, char *msg, size_t msg_size)
{
    if (out)
        *out = NULL;
    if (!net || !mem || !out)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_state_init: net, mem or out is NULL");
    if ((uintptr_t)mem % sizeof(double) != 0)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_state_init: mem is not aligned for doubles");
    if (mem_size < nb_net_state_size(net))
        return nb_fail(msg, msg_size, NB_ERR_BUFFER, "nb_net_state_init: %zu bytes given, %zu needed", mem_size, nb_net_state_size(net));
    *out = place(net, mem);
    return NB_OK;
}

nb_status nb_net_state_create(const nb_net *net, nb_net_state **out, char *msg, size_t msg_size)
{
    void *mem;
    if (out)
        *out = NULL;
    if (!net || !out)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_net_state_create: net or out is NULL");
    if (!(mem = malloc(nb_net_state_size(net))))
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_net_state_create: out of memory");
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

/* ------------------------------------------------------------------ the logistic
 * sigma(z) = 1 / (1 + e^-z), e^x from nb_net_exp.h (accurate to ~1 ulp, branch-free). */
static inline double fast_exp(double x) NB_POLY_EXP_BODY

/* hidden helper for the tests: the logistic as the step computes it */
NB_HIDDEN double nb__net_sigmoid(double z);
double nb__net_sigmoid(double z) { return 1.0 / (1.0 + fast_exp(-z)); }

/* Portable kernels: lane by lane, the same operations as the vector kernels. */
static inline void block_scalar(const nb_net_ent *e, int len, const double *y, double *out)
{
    double sum[W];
    int k, l;
    for (l = 0; l < W; l++)
        sum[l] = 0.0;
    for (k = 0; k < len; k++, e++)
        for (l = 0; l < W; l++)
            sum[l] += e->w[l] * y[e->s[l]];
    for (l = 0; l < W; l++)
        out[l] = 1.0 / (1.0 + fast_exp(-sum[l]));
}

#if defined(__GNUC__) && !defined(NB_NET_SCALAR)
#define NB_NET_VECTOR 1
typedef double nb_vd __attribute__((vector_size(W * 8)));
typedef uint64_t nb_vu __attribute__((vector_size(W * 8)));
typedef int64_t nb_vi __attribute__((vector_size(W * 8)));

#if W == 4
#define NB_GATHER(y, s) {y[s[0]], y[s[1]], y[s[2]], y[s[3]]}
#elif W == 8
#define NB_GATHER(y, s) {y[s[0]], y[s[1]], y[s[2]], y[s[3]], y[s[4]], y[s[5]], y[s[6]], y[s[7]]}
#else
#error "NB_NET_W must be 4 or 8"
#endif

/* W logistics at once: lane by lane the values of 1 / (1 + fast_exp(-z)). Instead of clamping
 * the argument first (on the critical path of the step), the lanes outside [-708, 708] are
 * replaced at the end by the scalar path's values there (sigma(z) for z at the clamp points:
 * exactly 1.0 above, NB_SIG_AT_M708 below); NaN stays NaN as in the scalar path. */
#define NB_SIG_AT_M708 3.3075530036384088e-308 /* 1 / (1 + fast_exp(708)), checked by a test */
static inline __attribute__((always_inline)) void sigmoid_vector(nb_vd *zp)
{
    nb_vd z = *zp, x, t, kd, r, r2, r4, p01, p23, p45, p67, p, scale, zero, one, s;
    nb_vi big, small;
    nb_vu bits;
    zero = z - z;
    one = zero + 1.0;
    x = -z;
    big = x > 708.0;    /* sigma -> the value at z = -708 */
    small = x < -708.0; /* sigma -> 1.0 */
    t = x * NB_EXP_LOG2E + NB_EXP_SHIFT;
    kd = t - NB_EXP_SHIFT;
    r = (x - kd * NB_EXP_LN2HI) - kd * NB_EXP_LN2LO;
    r2 = r * r;
    r4 = r2 * r2;
    p01 = NB_EXP_P0 + NB_EXP_P1 * r;
    p23 = NB_EXP_P2 + NB_EXP_P3 * r;
    p45 = NB_EXP_P4 + NB_EXP_P5 * r;
    p67 = NB_EXP_P6 + NB_EXP_P7 * r;
    p = (p01 + p23 * r2) + (p45 + (p67 + NB_EXP_P8 * r2) * r2) * r4;
    bits = ((nb_vu)t + 1023u) << 52;
    scale = (nb_vd)bits;
    s = one / (one + (one + (r + r2 * p)) * scale);
    *zp = (nb_vd)(((nb_vi)s & ~(big | small)) | ((nb_vi)(zero + NB_SIG_AT_M708) & big) | ((nb_vi)one & small));
}

#endif

/* The biases and this step's inputs overwrite their slots of y(t). */
static inline void set_inputs(const nb_net *net, double *y, double side, const double *inputs)
{
    int i;
    y[0] = 1.0;
    y[1] = side;
    for (i = 0; i < net->ni; i++)
        y[2 + i] = inputs[i];
}

/* After the blocks: the biases and inputs carried over, which also repairs z[0] (empty lanes). */
static inline void finish(nb_net_state *st, const nb_net *net, double *y, double *z)
{
    int i;
    for (i = 0; i < net->first; i++)
        z[i] = y[i];
    st->cur = z;
    st->nxt = y;
}

/* hidden helper for the tests: the portable path, whatever nb_net_step uses */
NB_HIDDEN void nb__net_step_scalar(nb_net_state *st, const double *inputs);
void nb__net_step_scalar(nb_net_state *st, const double *inputs)
{
    const nb_net *net = st->net;
    double *y = st->cur, *z = st->nxt, o[W];
    const nb_net_ent *e = net->ent;
    const int32_t *d = net->dst;
    int b, l;
    set_inputs(net, y, st->side, inputs);
    for (b = 0; b < net->nblk; b++, d += W) {
        block_scalar(e, net->blen[b], y, o);
        e += net->blen[b];
        for (l = 0; l < W; l++)
            z[d[l]] = o[l];
    }
    finish(st, net, y, z);
}

#ifdef NB_NET_VECTOR
/* Block by block: the W sums, their logistics in registers, each lane stored to its neuron. (Two
 * passes, sums to a scratch first, measured 10 % slower: a step's outputs feed the next step, so
 * the latency of sum + logistic matters as much as the operation count.) */
static inline __attribute__((always_inline)) void step_vector(nb_net_state *st, const double *inputs)
{
    const nb_net *net = st->net;
    double *restrict y = st->cur, *restrict z = st->nxt;
    const nb_net_ent *e = net->ent;
    const int32_t *blen = net->blen, *d = net->dst;
    int b, l, nblk = net->nblk;
    set_inputs(net, y, st->side, inputs);
    for (b = 0; b < nblk; b++, d += W) {
        nb_vd sum = {0};
        double o[W];
        int k, len = blen[b];
        for (k = 0; k < len; k++, e++) {
            nb_vd w, v = NB_GATHER(y, e->s);
            memcpy(&w, e->w, sizeof w);
            sum = sum + w * v;
        }
        sigmoid_vector(&sum);
        memcpy(o, &sum, sizeof sum);
        for (l = 0; l < W; l++)
            z[d[l]] = o[l];
    }
    finish(st, net, y, z);
}

#if defined(__x86_64__) && defined(__linux__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
/* Clones chosen at load time: x86-64-v4 (AVX-512; its 32 registers measured 15 % faster on the
 * 30-neuron benchmark), AVX2, and the SSE2 baseline. None may contract into FMA (-std=c99). */
#define NB_STEP_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#define NB_NET_PATHS 1
__attribute__((target("arch=x86-64-v4"))) static void step_v4(nb_net_state *st, const double *in) { step_vector(st, in); }
__attribute__((target("avx2"))) static void step_avx2(nb_net_state *st, const double *in) { step_vector(st, in); }
#else
#define NB_STEP_CLONES
#endif
static void step_base(nb_net_state *st, const double *in) { step_vector(st, in); }

/* cycles > 1 (an option, default 1) repeats the cycle with the same inputs; one inlined copy */
NB_STEP_CLONES void nb_net_step(nb_net_state *st, const double *inputs)
{
    int c = st->net->cycles;
    do
        step_vector(st, inputs);
    while (--c > 0);
}

/* hidden helper for the tests: one step by a given path (0 scalar, 1 SIMD baseline, 2 AVX2,
 * 3 x86-64-v4); returns 0 if this build or CPU lacks the path (nothing done then). */
NB_HIDDEN int nb__net_step_path(nb_net_state *st, const double *inputs, int path);
int nb__net_step_path(nb_net_state *st, const double *inputs, int path)
{
    switch (path) {
    case 0: nb__net_step_scalar(st, inputs); return 1;
    case 1: step_base(st, inputs); return 1;
#ifdef NB_NET_PATHS
    case 2:
        if (!__builtin_cpu_supports("avx2")) return 0;
        step_avx2(st, inputs);
        return 1;
    case 3:
        if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512vl") ||
            !__builtin_cpu_supports("avx512bw") || !__builtin_cpu_supports("avx512dq") || !__builtin_cpu_supports("fma") ||
            !__builtin_cpu_supports("bmi2"))
            return 0;
        step_v4(st, inputs);
        return 1;
#endif
    default: return 0;
    }
}
#else
void nb_net_step(nb_net_state *st, const double *inputs)
{
    int c = st->net->cycles;
    do
        nb__net_step_scalar(st, inputs);
    while (--c > 0);
}
NB_HIDDEN int nb__net_step_path(nb_net_state *st, const double *inputs, int path);
int nb__net_step_path(nb_net_state *st, const double *inputs, int path)
{
    if (path != 0) return 0;
    nb__net_step_scalar(st, inputs);
    return 1;
}
#endif

const double *nb_net_outputs(const nb_net_state *st)
{
    return st ? st->cur + 2 + st->net->ni : NULL;
}

const double *nb_net_activations(const nb_net_state *st)
{
    return st ? st->cur : NULL;
}
