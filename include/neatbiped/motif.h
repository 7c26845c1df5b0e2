/// @file motif.h
/// Network motif analysis (Allen & Faloutsos §V-B; Milo et al. 2002): a census of every connected
/// directed subgraph on 3 and on 4 nodes, and its significance against degree-preserving random
/// networks.
///
/// Graphs: a plain directed graph (nb_digraph) of num_nodes nodes 0 .. num_nodes-1 and simple
/// edges; self-loops are dropped, repeated edges are kept once.
///
/// Motif classes. A labelled k-node graph (k = 3 or 4) has the adjacency code
///     code = sum over edges i->j of 2^(i*k + j)
/// (the k x k adjacency matrix read row-major, bit 0 = entry (0,0); diagonal bits are always 0).
/// The canonical code of an isomorphism class is the smallest code over the k! node
/// permutations; it equals mfinder's motif id (3-node: 6 12 14 36 38 46 74 78 98 102 108 110 238).
/// The class id of a connected class is the rank of its canonical code in increasing order among
/// the connected classes: ids 0..12 for k = 3 (13 classes), 0..198 for k = 4 (199 classes).
/// Examples for k = 3: id 0 = code 6 (out-star 0->1, 0->2), id 1 = 12 (chain 1->0->2), id 3 = 36
/// (in-star), id 4 = 38 (feed-forward loop), id 8 = 98 (3-cycle), id 12 = 238 (complete).
/// nb_motif_class_info() also gives igraph's isoclass number of each class (Graph.isoclass(),
/// motifs_randesu() index) so results can be compared with igraph.
///
/// Counting conventions: induced (mfinder, FANMOD, igraph: a k-node set whose induced subgraph is
/// of the class) and non-induced (MAVisto F1: every subgraph, i.e. node set plus edge subset,
/// isomorphic to the class). Non-induced counts are derived exactly from the induced ones with
/// the containment matrix nb_motif_containment().
///
/// Null models (nb_motif_null): degree-preserving edge switching, each random network built from
/// a fresh copy of the real one with its own seed (seed, index), so results do not depend on the
/// thread count.
#ifndef NEATBIPED_MOTIF_H
#define NEATBIPED_MOTIF_H

#include "neatbiped/common.h"
#include "neatbiped/neat.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Number of connected 3-node directed classes.
#define NB_MOTIF_NUM_CLASSES3 13
/// Number of connected 4-node directed classes.
#define NB_MOTIF_NUM_CLASSES4 199
/// Largest number of nodes of an nb_digraph (the census keeps num_nodes^2 bits per graph).
#define NB_DIGRAPH_MAX_NODES 8192

/* ---------------------------------------------------------------- directed graph */

/// A directed graph without self-loops or duplicate edges (opaque).
typedef struct nb_digraph nb_digraph;

/// Empty graph on num_nodes nodes (0 .. NB_DIGRAPH_MAX_NODES). Caller owns *out (nb_digraph_destroy).
NB_API nb_status nb_digraph_create(int num_nodes, nb_digraph **out, char *msg, size_t msg_size);
/// Graph from an edge list edges[2*i] -> edges[2*i+1], i < num_edges (edges may be NULL if 0).
/// Self-loops and repeats are dropped. Caller owns *out.
NB_API nb_status nb_digraph_from_edges(int num_nodes, int num_edges, const int *edges, nb_digraph **out,
                                       char *msg, size_t msg_size);
/// Graph of a genome: one node per neuron (same indices as nb_genome_node), one edge per
/// connection gene (nb_genome_conn from -> to); self-loops dropped. Caller owns *out.
NB_API nb_status nb_digraph_from_genome(const nb_genome *genome, nb_digraph **out, char *msg, size_t msg_size);
/// Deep copy; caller owns *out.
NB_API nb_status nb_digraph_clone(const nb_digraph *g, nb_digraph **out, char *msg, size_t msg_size);
/// NULL-safe.
NB_API void nb_digraph_destroy(nb_digraph *g);
/// Adds from -> to. A self-loop or an edge already present is ignored (NB_OK, graph unchanged);
/// a node out of range is NB_ERR_INVALID_ARG. On NB_ERR_NOMEM the graph is unchanged.
NB_API nb_status nb_digraph_add_edge(nb_digraph *g, int from, int to, char *msg, size_t msg_size);
/// Number of nodes (0 for NULL).
NB_API int nb_digraph_num_nodes(const nb_digraph *g);
/// Number of directed edges (a mutual pair counts 2; 0 for NULL).
NB_API int nb_digraph_num_edges(const nb_digraph *g);
/// Edge i (0 <= i < num_edges), in insertion order; from/to may be NULL.
NB_API nb_status nb_digraph_edge(const nb_digraph *g, int i, int *from, int *to, char *msg, size_t msg_size);
/// 1 if from -> to is an edge, 0 otherwise (also for out-of-range nodes).
NB_API int nb_digraph_has_edge(const nb_digraph *g, int from, int to);
/// Out-degree of node v (0 if out of range).
NB_API int nb_digraph_out_degree(const nb_digraph *g, int v);
/// In-degree of node v (0 if out of range).
NB_API int nb_digraph_in_degree(const nb_digraph *g, int v);
/// Number of mutual pairs {u, v} with both u -> v and v -> u.
NB_API int nb_digraph_num_mutual(const nb_digraph *g);

/* ---------------------------------------------------------------- classes */

/// One isomorphism class. Plain data.
typedef struct nb_motif_class {
    int      size;            ///< 3 or 4 nodes
    int      id;              ///< class id: rank of code among connected classes of this size
    uint32_t code;            ///< canonical adjacency code (smallest over permutations; mfinder id)
    int      igraph_isoclass; ///< igraph's isoclass number (0..15 for size 3, 0..217 for size 4)
    int      num_edges;       ///< directed edges (a mutual pair counts 2)
    int      num_mutual;      ///< mutual pairs
} nb_motif_class;

/// Number of connected classes of a size: 13 for 3, 199 for 4, 0 for anything else.
NB_API int nb_motif_num_classes(int size);
/// Description of class id of a size. NB_ERR_INVALID_ARG if size or id is out of range.
NB_API nb_status nb_motif_class_info(int size, int id, nb_motif_class *out, char *msg, size_t msg_size);
/// Class id of any labelled adjacency code (bit i*size+j = edge i->j) of a size; -1 if the graph
/// is not weakly connected, has a diagonal bit set, or size/code is out of range.
NB_API int nb_motif_class_of_code(int size, uint32_t code);
/// Class id of igraph's isoclass number; -1 for disconnected igraph classes or out of range.
NB_API int nb_motif_class_of_igraph(int size, int isoclass);
/// Number of non-induced matches of class b inside one induced occurrence of class a (both of the
/// given size): the number of edge subsets of a's edges that form a graph of class b. 0 if out of range.
NB_API uint32_t nb_motif_containment(int size, int a, int b);

/// Graphviz DOT text of class id of a size, in the paper's Fig. 7 style, with an optional caption
/// (e.g. "p = 0.003"; NULL for none). Writes at most buf_size bytes including the NUL; *needed (may be
/// NULL) receives the full length without the NUL. NB_ERR_BUFFER if buf is too small (buf holds a
/// truncated, NUL-terminated prefix when buf_size > 0).
NB_API nb_status nb_motif_class_dot(int size, int id, const char *caption, char *buf, size_t buf_size,
                                    size_t *needed, char *msg, size_t msg_size);
/// Stand-alone SVG picture of class id (nodes on a triangle / square, arrows, mutual edges as two
/// arrows, caption underneath). Same buffer contract as nb_motif_class_dot.
NB_API nb_status nb_motif_class_svg(int size, int id, const char *caption, char *buf, size_t buf_size,
                                    size_t *needed, char *msg, size_t msg_size);

/* ---------------------------------------------------------------- census */

/// Number of motif counters for a size argument: 13 (size 3), 199 (size 4), 212 (size 0 = both:
/// the 13 size-3 classes then the 199 size-4 classes); 0 for anything else.
NB_API int nb_motif_num_motifs(int size);
/// Census of g: counts[i] = occurrences of motif i (layout of nb_motif_num_motifs(size)), induced
/// (induced != 0) or non-induced (MAVisto F1). num_counts must be >= nb_motif_num_motifs(size).
/// Allocates a scratch buffer of about 3 * num_nodes^2 / 8 bytes.
NB_API nb_status nb_motif_census(const nb_digraph *g, int size, int induced, uint64_t *counts, size_t num_counts,
                                 char *msg, size_t msg_size);

/* ---------------------------------------------------------------- null model and significance */

/// Which degree-preserving edge switching makes the random networks.
typedef enum nb_motif_null {
    /// mfinder's default: keeps every node's in- and out-degree and its mutual edges; single edges
    /// are switched among single edges (a->b, c->d => a->d, c->b) and mutual pairs among mutual pairs;
    /// a switch that would make a self-loop, a repeated edge or a new mutual pair is rejected.
    NB_MOTIF_NULL_MUTUAL = 0,
    /// igraph's rewire(): keeps in- and out-degree only (mutual pairs may appear or vanish); a switch
    /// that would make a self-loop or a repeated edge is rejected.
    NB_MOTIF_NULL_DEGREE = 1
} nb_motif_null;
/// "mutual", "degree" (motifs --null); NULL for another value.
NB_API const char *nb_motif_null_name(nb_motif_null m);
/// The null model of a nb_motif_null_name name; NB_ERR_NOT_FOUND otherwise.
NB_API nb_status nb_motif_null_from_name(const char *name, nb_motif_null *out, char *msg, size_t msg_size);

/// Settings of a significance test. Plain data; nb_motif_config_default() fills it in.
typedef struct nb_motif_config {
    int           size;              ///< 3, 4, or 0 for both (default 0)
    int           induced;           ///< 1 = induced (mfinder/igraph), 0 = non-induced (MAVisto F1, the paper's; default)
    int           num_random;        ///< random networks, >= 1 (default 1000, the paper's)
    uint64_t      seed;              ///< random network r uses the stream (seed, r + 1) (default 1)
    double        switches_per_edge; ///< switch attempts = round(switches_per_edge * num_edges) (default 100)
    nb_motif_null null_model;        ///< default NB_MOTIF_NULL_MUTUAL
    int           num_threads;       ///< worker threads, 0 = all online cores (default 0); results do not depend on it
} nb_motif_config;

/// Fills cfg with the defaults listed in nb_motif_config.
NB_API void nb_motif_config_default(nb_motif_config *cfg);
/// Checks every field; on error names the field and the value.
NB_API nb_status nb_motif_config_validate(const nb_motif_config *cfg, char *msg, size_t msg_size);

/// Random network number index of g under cfg's null model, switch count and seed: the same graph
/// as random network index of nb_motif_analyze(g, cfg). Caller owns *out. accepted (may be NULL)
/// receives the number of accepted switches.
NB_API nb_status nb_digraph_randomize(const nb_digraph *g, const nb_motif_config *cfg, int index, nb_digraph **out,
                                      long *accepted, char *msg, size_t msg_size);

/// Statistics of one motif in a result. Plain data.
typedef struct nb_motif_stat {
    int    size;   ///< 3 or 4
    int    id;     ///< class id (see nb_motif_class_info)
    double real;   ///< frequency in the real network
    double mean;   ///< mean frequency over the random networks
    double sd;     ///< sample standard deviation over the random networks (0 if num_random == 1)
    double z;      ///< (real - mean) / sd; 0 if sd == 0 and real == mean; +-HUGE_VAL if sd == 0 otherwise
    double p;      ///< fraction of random networks whose frequency is >= real (the paper's p)
} nb_motif_stat;

/// An immutable motif analysis result: per motif, the real count and its significance (opaque).
typedef struct nb_motif_result nb_motif_result;

/// Census of g and of cfg->num_random random networks, in parallel. Deterministic: the same g and
/// cfg give the same result whatever cfg->num_threads. Caller owns *out (nb_motif_result_destroy).
/// The work per random network allocates nothing.
NB_API nb_status nb_motif_analyze(const nb_digraph *g, const nb_motif_config *cfg, nb_motif_result **out,
                                  char *msg, size_t msg_size);
/// Pools n results made with the same size, induced and num_random: the real counts are summed, and
/// random network r of the pool has the sum of the counts of random network r of every result (the
/// null distribution of the summed count); mean, sd, z and p are those of the sums. Caller owns *out.
NB_API nb_status nb_motif_pool(const nb_motif_result *const *results, int n, nb_motif_result **out,
                               char *msg, size_t msg_size);
/// NULL-safe.
NB_API void nb_motif_result_destroy(nb_motif_result *r);
/// Number of motifs in r (nb_motif_num_motifs(size)).
NB_API int nb_motif_result_num_motifs(const nb_motif_result *r);
/// Number of random networks in r.
NB_API int nb_motif_result_num_random(const nb_motif_result *r);
/// Statistics of motif i (0 <= i < num_motifs).
NB_API nb_status nb_motif_result_get(const nb_motif_result *r, int i, nb_motif_stat *out, char *msg, size_t msg_size);
/// Real counts [num_motifs], borrowed, valid until nb_motif_result_destroy.
NB_API const uint64_t *nb_motif_result_real_counts(const nb_motif_result *r);
/// Counts of the random networks [num_random][num_motifs] row-major, borrowed, valid until destroy.
NB_API const uint64_t *nb_motif_result_random_counts(const nb_motif_result *r);
/// Settings r was made with (borrowed; for a pool, those of the first result).
NB_API const nb_motif_config *nb_motif_result_config(const nb_motif_result *r);

#ifdef __cplusplus
}
#endif
#endif
