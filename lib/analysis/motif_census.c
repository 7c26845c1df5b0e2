/* Motif census (ESU enumeration of connected 3- and 4-node sets on adjacency bitsets) and the
 * degree-preserving edge switching of the null models. Nothing here allocates except
 * nb_motif_work_init and the convenience nb_motif_census. */
#include "motif_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Word of row a holding column b; with W == 1 (a compile-time constant in switch_w1) it is row a. */
#define IDX(W, a, b) ((W) == 1 ? (size_t)(a) : (size_t)(a) * (size_t)(W) + (size_t)((unsigned)(b) >> 6))
#define BIT(m, W, a, b) (((m)[IDX(W, a, b)] >> ((unsigned)(b) & 63u)) & 1u)
#define SETB(m, W, a, b) ((m)[IDX(W, a, b)] |= (uint64_t)1 << ((unsigned)(b) & 63u))
#define TOG(m, W, a, b) ((m)[IDX(W, a, b)] ^= (uint64_t)1 << ((unsigned)(b) & 63u))

static int ctz64(uint64_t x)
{
#if defined(__GNUC__)
    return __builtin_ctzll(x);
#else
    int n = 0;
    while (!(x & 1u)) { x >>= 1; n++; }
    return n;
#endif
}

void nb_motif_work_free(nb_motif_work *w)
{
    if (!w) return;
    free(w->out);
    free(w->s_src);
    free(w->bufs);
    memset(w, 0, sizeof *w);
}

nb_status nb_motif_work_init(nb_motif_work *w, const nb_digraph *g, nb_motif_null model)
{
    size_t nw = (size_t)g->n * (size_t)g->words, ne = (size_t)g->num_edges;
    int i;
    memset(w, 0, sizeof *w);
    w->n = g->n;
    w->words = g->words;
    /* one block each for the bitsets, the edge lists and the census buffers */
    w->out = (uint64_t *)calloc(3 * nw + 1, sizeof(uint64_t));
    w->s_src = (int *)malloc((2 * ne + 2 * (ne / 2 + 1)) * sizeof(int));
    w->bufs = (uint64_t *)calloc(5 * (size_t)g->words + 1, sizeof(uint64_t));
    if (!w->out || !w->s_src || !w->bufs) {
        nb_motif_work_free(w);
        return NB_ERR_NOMEM;
    }
    w->in = w->out + nw;
    w->und = w->in + nw;
    w->s_dst = w->s_src + ne;
    w->m_a = w->s_dst + ne;
    w->m_b = w->m_a + (ne / 2 + 1);
    if (nw) memcpy(w->out, g->out, nw * sizeof(uint64_t));
    for (i = 0; i < g->num_edges; i++) {
        int a = g->src[i], b = g->dst[i];
        if (model == NB_MOTIF_NULL_MUTUAL && BIT(g->out, g->words, b, a)) {
            if (a < b) {
                w->m_a[w->n_mutual] = a;
                w->m_b[w->n_mutual] = b;
                w->n_mutual++;
            }
        } else {
            w->s_src[w->n_single] = a;
            w->s_dst[w->n_single] = b;
            w->n_single++;
        }
    }
    return NB_OK;
}

void nb_motif_work_copy(nb_motif_work *dst, const nb_motif_work *src)
{
    size_t nw = (size_t)src->n * (size_t)src->words;
    if (nw) memcpy(dst->out, src->out, nw * sizeof(uint64_t));
    dst->n_single = src->n_single;
    dst->n_mutual = src->n_mutual;
    if (src->n_single) {
        memcpy(dst->s_src, src->s_src, (size_t)src->n_single * sizeof(int));
        memcpy(dst->s_dst, src->s_dst, (size_t)src->n_single * sizeof(int));
    }
    if (src->n_mutual) {
        memcpy(dst->m_a, src->m_a, (size_t)src->n_mutual * sizeof(int));
        memcpy(dst->m_b, src->m_b, (size_t)src->n_mutual * sizeof(int));
    }
}

long nb_motif_attempts(const nb_digraph *g, double switches_per_edge)
{
    double t = floor(switches_per_edge * (double)g->num_edges + 0.5);
    return t > 4e18 ? (long)4e18 : (long)t;
}

/* Multiply-shift to [0, n) from 32 random bits (Lemire without the rejection step: bias < n / 2^32). */
static uint32_t below32(uint32_t bits, uint32_t n)
{
    return (uint32_t)(((uint64_t)bits * n) >> 32);
}

/* One attempt takes one 64-bit random number: its high half picks a directed edge uniformly (a
 * mutual pair weighs 2, its two edges giving the two orientations), its low half the partner: a
 * single edge is switched with another single edge, a mutual pair with another mutual pair. See
 * nb_motif_null for the rejection rules. Only `out` and the edge lists are updated (the census
 * derives `in` from the edge lists). Written once for any row width W; the W == 1 call is a
 * separate instantiation so the row arithmetic folds away. */
#if defined(__GNUC__)
#  define NB_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#  define NB_ALWAYS_INLINE inline
#endif

static NB_ALWAYS_INLINE long switch_impl(nb_motif_work *w, int keep_mutual, long attempts, nb_rng *rng, const int W)
{
    uint64_t *out = w->out;
    const uint32_t ns = (uint32_t)w->n_single, nm = keep_mutual ? (uint32_t)w->n_mutual : 0u;
    const uint32_t units = ns + 2u * nm;
    int *s_src = w->s_src, *s_dst = w->s_dst, *m_a = w->m_a, *m_b = w->m_b;
    long t, accepted = 0;
    if (units == 0) return 0;
    for (t = 0; t < attempts; t++) {
        const uint64_t r = nb_rng_next(rng);
        const uint32_t u = below32((uint32_t)(r >> 32), units);
        if (u >= ns) {
            const uint32_t i = (u - ns) >> 1, j = below32((uint32_t)r, nm);
            int a, b, c, d;
            if (i == j) continue;
            a = m_a[i]; b = m_b[i];
            if ((u - ns) & 1u) { c = m_b[j]; d = m_a[j]; } /* second pair in the other orientation */
            else { c = m_a[j]; d = m_b[j]; }
            /* {a,b}, {c,d} -> {a,d}, {c,b} */
            if (a == d || c == b) continue;
            if (BIT(out, W, a, d) || BIT(out, W, d, a) || BIT(out, W, c, b) || BIT(out, W, b, c)) continue;
            TOG(out, W, a, b); TOG(out, W, a, d); TOG(out, W, c, d); TOG(out, W, c, b);
            TOG(out, W, b, a); TOG(out, W, d, a); TOG(out, W, d, c); TOG(out, W, b, c);
            m_b[i] = d;
            m_a[j] = c;
            m_b[j] = b;
            accepted++;
        } else {
            const uint32_t i = u, j = below32((uint32_t)r, ns);
            int a, b, c, d;
            if (i == j) continue;
            a = s_src[i]; b = s_dst[i];
            c = s_src[j]; d = s_dst[j];
            /* a->b, c->d -> a->d, c->b */
            if (a == d || c == b) continue;
            if (BIT(out, W, a, d) || BIT(out, W, c, b)) continue;
            if (keep_mutual && (BIT(out, W, d, a) || BIT(out, W, b, c))) continue;
            TOG(out, W, a, b); TOG(out, W, a, d); TOG(out, W, c, d); TOG(out, W, c, b);
            s_dst[i] = d;
            s_dst[j] = b;
            accepted++;
        }
    }
    return accepted;
}

static long switch_w1(nb_motif_work *w, int keep_mutual, long attempts, nb_rng *rng)
{
    return switch_impl(w, keep_mutual, attempts, rng, 1);
}

static long switch_wn(nb_motif_work *w, int keep_mutual, long attempts, nb_rng *rng)
{
    return switch_impl(w, keep_mutual, attempts, rng, w->words);
}

long nb_motif_work_switch(nb_motif_work *w, nb_motif_null model, long attempts, nb_rng *rng)
{
    const int keep_mutual = model == NB_MOTIF_NULL_MUTUAL;
    return w->words == 1 ? switch_w1(w, keep_mutual, attempts, rng) : switch_wn(w, keep_mutual, attempts, rng);
}

/* in (bit a of row b = edge a->b) and und = out | in, from the edge lists. */
static void derive_in_und(nb_motif_work *w)
{
    const int W = w->words;
    const size_t nw = (size_t)w->n * (size_t)W;
    size_t k;
    int i;
    memset(w->in, 0, nw * sizeof(uint64_t));
    for (i = 0; i < w->n_single; i++) SETB(w->in, W, w->s_dst[i], w->s_src[i]);
    for (i = 0; i < w->n_mutual; i++) {
        SETB(w->in, W, w->m_a[i], w->m_b[i]);
        SETB(w->in, W, w->m_b[i], w->m_a[i]);
    }
    for (k = 0; k < nw; k++) w->und[k] = w->out[k] | w->in[k];
}

/* ESU (Wernicke 2006) for graphs of at most 64 nodes: one word per set. */
static void esu_w1(nb_motif_work *w, int want4)
{
    const int n = w->n;
    const uint64_t *out = w->out, *in = w->in, *und = w->und;
    uint64_t *h3 = w->hist3, *h4 = w->hist4;
    int v;
    for (v = 0; v < n; v++) {
        const uint64_t gt = (~(uint64_t)0 << (v & 63)) << 1;
        const uint64_t cl1 = und[v] | ((uint64_t)1 << v);
        const uint64_t ov = out[v], iv = in[v];
        uint64_t ext1 = und[v] & gt;
        while (ext1) {
            const int u = ctz64(ext1);
            uint64_t ext2, cl2;
            uint32_t code2;
            const uint64_t ou = out[u], iu = in[u];
            ext1 &= ext1 - 1;
            code2 = (uint32_t)((ov >> u) & 1u) | (uint32_t)((iv >> u) & 1u) << 1;
            ext2 = ext1 | (und[u] & ~cl1 & gt);
            cl2 = cl1 | und[u];
            while (ext2) {
                const int x = ctz64(ext2);
                uint32_t code3;
                ext2 &= ext2 - 1;
                code3 = code2 | (uint32_t)((ov >> x) & 1u) << 2 | (uint32_t)((iv >> x) & 1u) << 3 |
                        (uint32_t)((ou >> x) & 1u) << 4 | (uint32_t)((iu >> x) & 1u) << 5;
                h3[code3]++;
                if (want4) {
                    const uint64_t ox = out[x], ix = in[x];
                    uint64_t ext3 = ext2 | (und[x] & ~cl2 & gt);
                    while (ext3) {
                        const int y = ctz64(ext3);
                        ext3 &= ext3 - 1;
                        h4[code3 | (uint32_t)((ov >> y) & 1u) << 6 | (uint32_t)((iv >> y) & 1u) << 7 |
                           (uint32_t)((ou >> y) & 1u) << 8 | (uint32_t)((iu >> y) & 1u) << 9 |
                           (uint32_t)((ox >> y) & 1u) << 10 | (uint32_t)((ix >> y) & 1u) << 11]++;
                    }
                }
            }
        }
    }
}

/* The same on multi-word sets. Words below v/64 are zero in every extension set of root v. */
static void esu_wn(nb_motif_work *w, int want4)
{
    const int n = w->n, W = w->words;
    const uint64_t *out = w->out, *in = w->in, *und = w->und;
    uint64_t *h3 = w->hist3, *h4 = w->hist4;
    uint64_t *ext1 = w->bufs, *ext2 = ext1 + W, *ext3 = ext2 + W, *cl1 = ext3 + W, *cl2 = cl1 + W;
    int v;
    for (v = 0; v < n; v++) {
        const int w0 = v >> 6;
        const uint64_t *Nv = und + (size_t)v * W;
        int i, j;
        for (i = w0; i < W; i++) {
            uint64_t gt = i > w0 ? ~(uint64_t)0 : (~(uint64_t)0 << (v & 63)) << 1;
            ext1[i] = Nv[i] & gt;
            cl1[i] = Nv[i];
        }
        cl1[w0] |= (uint64_t)1 << (v & 63);
        for (i = w0; i < W; i++) {
            while (ext1[i]) {
                const int u = i * 64 + ctz64(ext1[i]);
                const uint64_t *Nu = und + (size_t)u * W;
                uint32_t code2;
                int i2;
                ext1[i] &= ext1[i] - 1;
                code2 = (uint32_t)BIT(out, W, v, u) | (uint32_t)BIT(in, W, v, u) << 1;
                for (j = w0; j < W; j++) {
                    uint64_t gt = j > w0 ? ~(uint64_t)0 : (~(uint64_t)0 << (v & 63)) << 1;
                    ext2[j] = ext1[j] | (Nu[j] & ~cl1[j] & gt);
                    cl2[j] = cl1[j] | Nu[j];
                }
                for (i2 = w0; i2 < W; i2++) {
                    while (ext2[i2]) {
                        const int x = i2 * 64 + ctz64(ext2[i2]);
                        uint32_t code3;
                        ext2[i2] &= ext2[i2] - 1;
                        code3 = code2 | (uint32_t)BIT(out, W, v, x) << 2 | (uint32_t)BIT(in, W, v, x) << 3 |
                                (uint32_t)BIT(out, W, u, x) << 4 | (uint32_t)BIT(in, W, u, x) << 5;
                        h3[code3]++;
                        if (want4) {
                            const uint64_t *Nx = und + (size_t)x * W;
                            int i3;
                            for (j = w0; j < W; j++) {
                                uint64_t gt = j > w0 ? ~(uint64_t)0 : (~(uint64_t)0 << (v & 63)) << 1;
                                ext3[j] = ext2[j] | (Nx[j] & ~cl2[j] & gt);
                            }
                            for (i3 = w0; i3 < W; i3++) {
                                uint64_t e = ext3[i3];
                                const size_t o = (size_t)i3;
                                const uint64_t ov = out[(size_t)v * W + o], iv = in[(size_t)v * W + o];
                                const uint64_t ou = out[(size_t)u * W + o], iu = in[(size_t)u * W + o];
                                const uint64_t ox = out[(size_t)x * W + o], ix = in[(size_t)x * W + o];
                                while (e) {
                                    const int b = ctz64(e);
                                    e &= e - 1;
                                    h4[code3 | (uint32_t)((ov >> b) & 1u) << 6 | (uint32_t)((iv >> b) & 1u) << 7 |
                                       (uint32_t)((ou >> b) & 1u) << 8 | (uint32_t)((iu >> b) & 1u) << 9 |
                                       (uint32_t)((ox >> b) & 1u) << 10 | (uint32_t)((ix >> b) & 1u) << 11]++;
                                }
                            }
                        }
                    }
                }
            }
        }
    }
}

void nb_motif_work_census(nb_motif_work *w, int size, int induced, uint64_t *counts)
{
    const nb_motif_tables *t = nb_motif_tables_get();
    size_t k;
    uint64_t c3[NB_MOTIF_NUM_CLASSES3], c4[NB_MOTIF_NUM_CLASSES4];
    const int want4 = size != 3;
    int a, b;
    derive_in_und(w);
    memset(w->hist3, 0, sizeof w->hist3);
    if (want4) memset(w->hist4, 0, sizeof w->hist4);
    if (w->words == 1) esu_w1(w, want4);
    else esu_wn(w, want4);
    memset(c3, 0, sizeof c3);
    memset(c4, 0, sizeof c4);
    for (k = 0; k < 64; k++)
        if (t->cls3[k] != 0xFF) c3[t->cls3[k]] += w->hist3[k];
    if (want4)
        for (k = 0; k < 4096; k++)
            if (t->cls4[k] != 0xFF) c4[t->cls4[k]] += w->hist4[k];
    if (size != 4) {
        uint64_t *dst = counts;
        if (induced) memcpy(dst, c3, sizeof c3);
        else {
            memset(dst, 0, sizeof c3);
            for (a = 0; a < NB_MOTIF_NUM_CLASSES3; a++)
                if (c3[a])
                    for (b = 0; b < NB_MOTIF_NUM_CLASSES3; b++) dst[b] += c3[a] * t->cont3[a][b];
        }
    }
    if (want4) {
        uint64_t *dst = counts + (size == 0 ? NB_MOTIF_NUM_CLASSES3 : 0);
        if (induced) memcpy(dst, c4, sizeof c4);
        else {
            memset(dst, 0, sizeof c4);
            for (a = 0; a < NB_MOTIF_NUM_CLASSES4; a++)
                if (c4[a])
                    for (b = 0; b < NB_MOTIF_NUM_CLASSES4; b++) dst[b] += c4[a] * t->cont4[a][b];
        }
    }
}

nb_status nb_motif_census(const nb_digraph *g, int size, int induced, uint64_t *counts, size_t num_counts,
                          char *msg, size_t msg_size)
{
    nb_motif_work w;
    if (!g) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_census: graph is NULL");
    if (size != 0 && size != 3 && size != 4)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_census: size = %d (expected 3, 4 or 0 for both)",
                       size);
    if (!counts) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_census: counts is NULL");
    if (num_counts < (size_t)nb_motif_num_motifs(size))
        return nb_fail(msg, msg_size, NB_ERR_BUFFER, "nb_motif_census: counts holds %lu, needs %d",
                       (unsigned long)num_counts, nb_motif_num_motifs(size));
    if (nb_motif_work_init(&w, g, NB_MOTIF_NULL_DEGREE) != NB_OK)
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_motif_census: out of memory for %d nodes", g->n);
    nb_motif_work_census(&w, size, induced, counts);
    nb_motif_work_free(&w);
    return NB_OK;
}
