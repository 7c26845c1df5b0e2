/* Private to lib/analysis: motif class tables, graph storage, census and switching kernels. */
#ifndef NB_MOTIF_INTERNAL_H
#define NB_MOTIF_INTERNAL_H

#include "neatbiped/motif.h"
#include "nb_internal.h"
#include "nb_rng.h"

#include <stdint.h>

/* Internal labelled codes ("pair layout"): pairs in the order (0,1) (0,2) (1,2) (0,3) (1,3) (2,3);
 * pair p = (i,j), i<j, has bit 2p for i->j and bit 2p+1 for j->i. A 3-node code is the low 6 bits
 * of a 4-node code, so the census extends a 3-node code by 6 bits for the fourth node. */
typedef struct nb_motif_tables {
    uint8_t  cls3[64];      /* internal code -> class id, 0xFF if disconnected */
    uint8_t  cls4[4096];
    uint32_t code3[NB_MOTIF_NUM_CLASSES3]; /* canonical public code per class */
    uint32_t code4[NB_MOTIF_NUM_CLASSES4];
    uint32_t int3[NB_MOTIF_NUM_CLASSES3];  /* internal code of the canonical labelling */
    uint32_t int4[NB_MOTIF_NUM_CLASSES4];
    uint32_t cont3[NB_MOTIF_NUM_CLASSES3][NB_MOTIF_NUM_CLASSES3]; /* [a][b] matches of b in a */
    uint32_t cont4[NB_MOTIF_NUM_CLASSES4][NB_MOTIF_NUM_CLASSES4];
    int      ok;            /* 1 if the class counts came out as 13 and 199 */
} nb_motif_tables;

/* Immutable after the first call (pthread_once). */
NB_HIDDEN const nb_motif_tables *nb_motif_tables_get(void);

struct nb_digraph {
    int       n, words;      /* nodes, 64-bit words per adjacency row */
    int       num_edges, cap;
    int      *src, *dst;     /* edges in insertion order */
    int      *outdeg, *indeg;
    uint64_t *out;           /* n rows of `words` words: bit j of row i = edge i->j */
};

/* Scratch state for one graph: bitsets and switchable edge lists. Allocated once, reused. */
typedef struct nb_motif_work {
    int       n, words;
    uint64_t *out, *in, *und;      /* n * words each */
    int       n_single, n_mutual;  /* single edges; mutual pairs (mutual null) */
    int      *s_src, *s_dst;       /* single edges (all edges for the degree null) */
    int      *m_a, *m_b;           /* mutual pairs a<->b */
    uint64_t *bufs;                /* 5 * words for the census */
    uint64_t  hist3[64];
    uint64_t  hist4[4096];
} nb_motif_work;

NB_HIDDEN nb_status nb_motif_work_init(nb_motif_work *w, const nb_digraph *g, nb_motif_null model);
NB_HIDDEN void nb_motif_work_free(nb_motif_work *w);
/* Copies the graph state (out bitset and edge lists; in/und are derived by the census) of src into dst (same graph size). No allocation. */
NB_HIDDEN void nb_motif_work_copy(nb_motif_work *dst, const nb_motif_work *src);
/* Edge switching in place; returns accepted switches. No allocation. */
NB_HIDDEN long nb_motif_work_switch(nb_motif_work *w, nb_motif_null model, long attempts, nb_rng *rng);
/* Fills und = out | in, runs the census and writes nb_motif_num_motifs(size) counts. No allocation. */
NB_HIDDEN void nb_motif_work_census(nb_motif_work *w, int size, int induced, uint64_t *counts);
NB_HIDDEN long nb_motif_attempts(const nb_digraph *g, double switches_per_edge);

#endif
