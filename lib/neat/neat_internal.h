/* Private NEAT structures shared by lib/neat, lib/net and lib/io. Not installed.
 *
 * Genome layout. Node genes are kept sorted by marker. The fixed neurons have markers equal to
 * their index: 0 = constant bias, 1 = host-set bias, 2 .. 2+ni-1 inputs, then the outputs;
 * hidden neurons get markers >= num_fixed from the population's node counter, so the sorted
 * order is also the documented node order (biases, inputs, outputs, hidden by marker).
 * Connection genes are sorted by marker; their endpoints are stored as NODE MARKERS (stable under
 * insertion/removal of hidden nodes); nb_genome_conn() translates them into node indices.
 * There are no disabled genes: splitting an edge removes it (the paper: "splits an existing edge
 * into two edges and a node").
 * Invariants: markers unique; no two connections with the same (from, to); `to` is never a bias
 * or an input; every endpoint exists. */
#ifndef NB_NEAT_INTERNAL_H
#define NB_NEAT_INTERNAL_H

#include "neatbiped/neat.h"
#include "nb_internal.h"
#include "nb_rng.h"

typedef struct nb_node_gene {
    uint32_t marker;
    int kind; /* nb_node_kind */
    int born;
} nb_node_gene;

typedef struct nb_conn_gene {
    uint32_t marker;
    uint32_t from, to; /* node markers */
    double weight;
    int born;
} nb_conn_gene;

struct nb_genome {
    int num_inputs, num_outputs;
    int num_nodes, cap_nodes;
    int num_conns, cap_conns;
    nb_node_gene *nodes;
    nb_conn_gene *conns;
    int32_t *node_ix;       /* loaded genomes of NB_INDEX_MIN_NODES+ nodes: marker -> index table, or NULL */
    int node_ix_bits;       /* its size is 2^node_ix_bits */
};

/* One structural innovation of the current generation. */
typedef struct nb_innov {
    int kind;        /* 0 = connection (a=from, b=to), 1 = node split (a = split conn marker) */
    uint32_t a, b;
    uint32_t node;   /* split: new node marker */
    uint32_t m1, m2; /* conn: m1 = marker; split: in-conn and out-conn markers */
} nb_innov;

typedef struct nb_innov_table {
    int n, cap;
    nb_innov *v;
    uint32_t next_node, next_conn;
    int *scratch, scratch_cap; /* add-conn's loop check (allow_recurrent 0); grown, never shrunk */
} nb_innov_table;

typedef struct nb_species {
    int id;
    int created;          /* generation in which it was founded */
    double best_fitness;  /* best fitness any member ever had (-1: not yet evaluated) */
    int last_improved;    /* generation of the last improvement of best_fitness */
    nb_genome *rep;       /* representative that new genomes are compared with */
} nb_species;

struct nb_pop {
    nb_neat_config cfg;
    uint64_t seed;
    nb_rng rng;
    int generation;
    uint32_t next_node_marker, next_conn_marker;
    int next_species_id;
    double threshold;
    int size;
    nb_genome **genomes;
    double *fitness;
    unsigned char *fit_set;
    int *species_of;      /* species id per individual */
    int num_species;
    nb_species *species;  /* sorted by id */
    nb_genome *best;
    double best_fitness;
    int has_stats;
    nb_pop_stats stats;
};

NB_HIDDEN int nb__num_fixed(int ni, int no);
NB_HIDDEN nb_genome *nb__genome_new(int ni, int no, int cap_nodes, int cap_conns);
NB_HIDDEN int nb__genome_reserve(nb_genome *g, int nodes, int conns);
NB_HIDDEN int nb__genome_find_node(const nb_genome *g, uint32_t marker); /* index or -1 */
/* k more output neurons, unconnected, after the old ones: every hidden marker moves up by k (nodes and
 * connection endpoints), the new outputs take the freed markers. 0, or -1 out of memory (node capacity
 * reserved first: the genome is then unchanged). */
NB_HIDDEN int nb__genome_add_outputs(nb_genome *g, int k, int born);
/* Builds the node index that speeds up nb__genome_find_node on a large genome (loaders call it once
 * the nodes are sorted); 0, or -1 if out of memory (the genome is then unchanged, and still works). */
NB_HIDDEN int nb__genome_index(nb_genome *g);
NB_HIDDEN int nb__genome_find_conn(const nb_genome *g, uint32_t marker); /* index or -1 */
NB_HIDDEN int nb__genome_has_edge(const nb_genome *g, uint32_t from, uint32_t to);
/* Checks every invariant; fills msg and returns NB_ERR_SCHEMA on the first violation. */
NB_HIDDEN nb_status nb__genome_check(const nb_genome *g, char *msg, size_t msg_size);
/* Sorts nodes and conns by marker (used by loaders). */
NB_HIDDEN void nb__genome_sort(nb_genome *g);
/* pop.c, steps 2-3 of a generation (exposed for the tests) */
NB_HIDDEN double nb__species_share(const nb_neat_config *cfg, int age, double mean_fitness, int starved);
NB_HIDDEN void nb__offspring_counts(int n, int ns, const double *share, const int *cnt, int *kids, double *rem);
/* Mutations and crossover; return 0 on success, -1 on allocation failure (g unchanged then). */
NB_HIDDEN int nb__genome_mutate(nb_genome *g, const nb_neat_config *cfg, nb_rng *rng, nb_innov_table *t, int gen);
NB_HIDDEN int nb__mutate_weights(nb_genome *g, const nb_neat_config *cfg, nb_rng *rng);
NB_HIDDEN int nb__mutate_add_node(nb_genome *g, nb_rng *rng, nb_innov_table *t, int gen);
NB_HIDDEN int nb__mutate_add_conn(nb_genome *g, const nb_neat_config *cfg, nb_rng *rng, nb_innov_table *t, int gen);
NB_HIDDEN int nb__mutate_remove_conn(nb_genome *g, nb_rng *rng);
NB_HIDDEN nb_genome *nb__crossover(const nb_genome *fit, const nb_genome *other, nb_rng *rng);
NB_HIDDEN nb_genome *nb__crossover_avg(const nb_genome *fit, const nb_genome *other, int average, nb_rng *rng);
NB_HIDDEN void nb__innov_clear(nb_innov_table *t);
NB_HIDDEN void nb__innov_free(nb_innov_table *t);
/* Builds a population from parts (loader): takes ownership of nothing; validates. */
NB_HIDDEN nb_pop *nb__pop_alloc(int size);
NB_HIDDEN void nb__pop_free(nb_pop *p);

#endif
