/// @file neat.h
/// NEAT (Stanley & Miikkulainen 2002) as used by Allen & Faloutsos: genomes with historical
/// markers, the paper's mutations, crossover, speciation with delta = G/N^k + c*W, a population
/// driven by the host without callbacks (get genome i, report its fitness, advance). The
/// defaults are the walking paper's; Stanley & Miikkulainen's own form (delta = c1*E/N + c2*D/N +
/// c3*W, uniform weight perturbation, feed-forward only, no side bias, steepened sigmoid) is
/// selected by config fields (data/configs/stanley2002-*.json).
///
/// Neuron numbering in every genome: node 0 is the constant bias (1.0), node 1 the host-set
/// bias (+1 right / -1 left for the biped), nodes 2 .. 2+num_inputs-1 the inputs, then the
/// num_outputs outputs, then hidden neurons in order of their markers.
#ifndef NEATBIPED_NEAT_H
#define NEATBIPED_NEAT_H

#include "neatbiped/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Most connections a minimal genome may have (both biases and every input to every output).
#define NB_MAX_MINIMAL_CONNS 10000000

/// Every number of the algorithm. nb_neat_config_default() fills in the paper's values
/// (population 512, k = 1, ~10 species, 20 % new-species bonus, ...). Plain data: copy freely.
typedef struct nb_neat_config {
    int    pop_size;               ///< individuals per generation (paper: 512)
    int    num_inputs;             ///< sensor inputs, not counting the two bias neurons (0..100000)
    int    num_outputs;            ///< output neurons (1..; (2 + num_inputs) x num_outputs <= NB_MAX_MINIMAL_CONNS)
    double init_weight_range;      ///< initial weights ~ U(-r, r)
    double weight_mutate_prob;     ///< chance that a child's weights are mutated
    double weight_perturb_sigma;   ///< N(0, sigma^2) perturbation; paper sigma^2 = 0.1
    double weight_replace_prob;    ///< per-gene chance of replacement by U(-replace_range, replace_range)
    double weight_replace_range;   ///< paper 0.1
    double weight_new_gene_factor; ///< how much more likely the newest genes are perturbed/replaced
    double weight_max;             ///< weights are clamped to [-weight_max, weight_max]
    double add_node_prob;          ///< per child: split a connection
    double add_conn_prob;          ///< per child: add a connection (or a self-loop)
    double self_loop_fraction;     ///< share of added connections that are self-loops
    double remove_conn_prob;       ///< per child: remove a connection (and prune orphan hidden nodes)
    double crossover_prob;         ///< chance a child has two parents
    double interspecies_prob;      ///< chance the second parent comes from another species
    double compat_c;               ///< c in delta = G/N^k + c*W
    double compat_k;               ///< k in delta (paper: 1)
    double compat_threshold;       ///< initial threshold; steered each generation
    double compat_threshold_min;   ///< lower bound of the steered threshold
    int    target_species;         ///< paper: 10
    double new_species_bonus;      ///< paper: 0.2 (20 %)
    int    new_species_bonus_gens; ///< "first few generations"
    int    elitism;                ///< champions copied unchanged per species (species above a size)
    double survival_fraction;      ///< share of each species allowed to reproduce
    int    stagnation_gens;        ///< a species not improving this long gets no offspring, unless it holds the generation's best
    double weight_perturb_prob;    ///< per-gene chance of an N(0, sigma^2) perturbation (when not replaced)
    double weight_new_gene_fraction; ///< the newest this share of genes (by marker) count as "new" (Stanley: 0.2)
    int    elitism_min_size;       ///< elitism applies to species with at least this many members
    int    species_passes;         ///< max speciation passes per generation when the count is off target
    /* Added for Stanley & Miikkulainen's form and non-walking hosts; every default below keeps
     * the behaviour of the fields above bit for bit, and a file without them reads as these. */
    int    compat_form;            ///< 0: delta = G/N^k + compat_c*W (paper, default); 1: delta = c1*E/N^k + c2*D/N^k + c3*W (Stanley)
    double compat_c1;              ///< Stanley's excess-gene coefficient (compat_form 1; default 1.0)
    double compat_c2;              ///< Stanley's disjoint-gene coefficient (compat_form 1; default 1.0)
    double compat_c3;              ///< Stanley's mean-weight-difference coefficient (compat_form 1; default 0.4)
    int    compat_norm_min_genes;  ///< N = 1 when the larger genome has fewer connection genes than this (Stanley: 20; default 0: always N)
    int    weight_perturb_uniform; ///< 0: perturbation N(0, weight_perturb_sigma^2) (default); 1: U(-weight_perturb_power, +weight_perturb_power) (Stanley)
    double weight_perturb_power;   ///< half-width of the uniform perturbation (weight_perturb_uniform 1; default 2.5)
    int    allow_recurrent;        ///< 1: new connections may close loops and self-loops (default); 0: the network stays feed-forward
    int    side_bias;              ///< 1: node 1 (the host-set side bias) is connected like an input (default); 0: never connected
    int    target_species_fixed;   ///< 1: the threshold stays compat_threshold (no steering toward target_species); default 0
    double net_steepness;          ///< for hosts: sigma(z) = 1/(1+e^(-s*z)) of the compiled net (nb_net_options_from_config; paper 1, Stanley 4.9)
    int    net_cycles;             ///< for hosts: synchronous network cycles per nb_net_step (nb_net_options_from_config; default 1)
    int    mutate_exclusive;       ///< 0: every mutation drawn independently (default); 1: one per child, add node / add conn / remove conn / weights in that order (Stanley)
    int    add_node_split_bias;    ///< 1: a node may split a connection from a bias (default); 0: never (Stanley's NEAT C++)
    double crossover_mutate_prob;  ///< chance that a child of crossover is also mutated (default 1; Stanley 0.8)
    int    tie_break_hash;         ///< 0: equal fitnesses in a species rank by index (default); 1: by genome hash, then index (no fixed favourite on a plateau)
    double new_conn_weight_range;  ///< an added connection's weight ~ U(-r, r); negative (default -1): r = weight_replace_range (Stanley: 1)
    double crossover_average_prob; ///< chance that a crossover averages the matching weights instead of picking each from a parent (default 0; Stanley 0.4)
    int    add_node_prefer_old;    ///< 0: the split connection is drawn uniformly (default); 1: in genomes of < 15 connections from the oldest on, each taken with 0.3 (Stanley's NEAT C++)
} nb_neat_config;

/// Fills cfg with the paper's defaults (num_inputs/num_outputs: 0; the host sets them).
NB_API void nb_neat_config_default(nb_neat_config *cfg);
/// Checks every field; on error names the field and value in msg.
NB_API nb_status nb_neat_config_validate(const nb_neat_config *cfg, char *msg, size_t msg_size);

/* ---------------------------------------------------------------- genome */

/// A genome: neurons and connections, each gene with its historical marker and birth generation.
/// Opaque; create/clone return one the caller owns (nb_genome_destroy).
typedef struct nb_genome nb_genome;

/// Kind of a neuron gene.
typedef enum nb_node_kind { NB_NODE_BIAS = 0, NB_NODE_INPUT, NB_NODE_OUTPUT, NB_NODE_HIDDEN } nb_node_kind;
/// "bias", "input", "output", "hidden" (the genome document's "kind"); NULL for another value.
NB_API const char *nb_node_kind_name(nb_node_kind k);
/// The kind of a nb_node_kind_name name; NB_ERR_NOT_FOUND otherwise.
NB_API nb_status nb_node_kind_from_name(const char *name, nb_node_kind *out, char *msg, size_t msg_size);

/// Read-only view of one neuron gene.
typedef struct nb_node_info {
    uint32_t     marker;    ///< historical marker (unique id of the gene's origin)
    nb_node_kind kind;      ///< bias, input, output or hidden
    int          born;      ///< generation in which the gene appeared
} nb_node_info;

/// Read-only view of one connection gene. from/to are node indices (0 .. num_nodes-1).
typedef struct nb_conn_info {
    uint32_t marker;        ///< historical marker: the same structural innovation has the same marker
    int      from, to;      ///< source and target node indices
    double   weight;        ///< connection weight
    int      born;          ///< generation in which the gene appeared
} nb_conn_info;

/// A minimal genome: the biases and inputs each connected to every output with weights ~U(-r, r)
/// drawn from seed. Caller owns *out.
NB_API nb_status nb_genome_create_minimal(const nb_neat_config *cfg, uint64_t seed, nb_genome **out,
                                          char *msg, size_t msg_size);
/// Deep copy; caller owns *out. NB_ERR_INVALID_ARG for NULL arguments, NB_ERR_NOMEM.
NB_API nb_status nb_genome_clone(const nb_genome *g, nb_genome **out, char *msg, size_t msg_size);
/// NULL-safe.
NB_API void nb_genome_destroy(nb_genome *g);
NB_API int nb_genome_num_inputs(const nb_genome *g);   ///< sensor inputs (biases excluded); 0 if g is NULL
NB_API int nb_genome_num_outputs(const nb_genome *g);  ///< output neurons; 0 if g is NULL
NB_API int nb_genome_num_nodes(const nb_genome *g);    ///< all neurons, biases included; 0 if g is NULL
NB_API int nb_genome_num_conns(const nb_genome *g);    ///< connection genes; 0 if g is NULL
/// Node i (0 <= i < num_nodes). Returns NB_ERR_INVALID_ARG out of range.
NB_API nb_status nb_genome_node(const nb_genome *g, int i, nb_node_info *out, char *msg, size_t msg_size);
/// Connection i (0 <= i < num_conns), in marker order.
NB_API nb_status nb_genome_conn(const nb_genome *g, int i, nb_conn_info *out, char *msg, size_t msg_size);
/// Compatibility distance under cfg: delta = G/N^k + c*W (compat_form 0) or c1*E/N^k + c2*D/N^k +
/// c3*W (compat_form 1), over connection genes (G = E + D unmatched: E excess, D disjoint; W the
/// mean |weight difference| of matching genes; N the larger genome's gene count, 1 below
/// compat_norm_min_genes). NaN if an argument is NULL.
NB_API double nb_genome_distance(const nb_genome *a, const nb_genome *b, const nb_neat_config *cfg);
/// Content identity: a 64-bit hash of everything that decides the network (inputs, outputs, node
/// markers and kinds, connection markers, endpoints and weight bits; not the birth generations).
/// Equal genomes hash equal, in every process and build; different ones collide with chance
/// ~2^-64. A host of a deterministic task may reuse the fitness of a genome whose hash it has
/// already evaluated (an elite copied unchanged). 0 if g is NULL.
NB_API uint64_t nb_genome_hash(const nb_genome *g);

/* ---------------------------------------------------------------- population */

/// A population: the current generation, its species, the innovation records and the RNG.
typedef struct nb_pop nb_pop;

/// Generation 0: pop_size mutated copies of the minimal genome. Same cfg + seed -> same run,
/// bit for bit, whatever order the fitnesses arrive in. Caller owns *out.
NB_API nb_status nb_pop_create(const nb_neat_config *cfg, uint64_t seed, nb_pop **out, char *msg, size_t msg_size);
/// Generation 0 from a genome of your own (a champion to go on evolving, a network fitted or designed
/// elsewhere): individual 0 is g unchanged, the other pop_size - 1 are copies of it, each given NEAT's weight
/// mutation once (every weight perturbed or replaced with cfg's weight_perturb_prob, weight_perturb_sigma,
/// weight_replace_prob, ...; unlike an offspring's, not subject to weight_mutate_prob), all speciated as
/// nb_pop_create's. g must have cfg's num_inputs and num_outputs and be a valid genome (hidden neurons and
/// loops are kept as they are) whose markers are at most 2^31 - 1 (the rest is the run's); new innovations get
/// markers above all of g's.
/// g is only read. Same cfg + seed + g -> the same run, bit for bit. Caller owns *out.
/// NB_ERR_INVALID_ARG (a message naming the mismatch), NB_ERR_NOMEM.
NB_API nb_status nb_pop_create_from_genome(const nb_neat_config *cfg, uint64_t seed, const nb_genome *g, nb_pop **out,
                                           char *msg, size_t msg_size);
/// NULL-safe.
NB_API void nb_pop_destroy(nb_pop *p);
NB_API int nb_pop_size(const nb_pop *p);        ///< individuals per generation; 0 if p is NULL
NB_API int nb_pop_generation(const nb_pop *p);  ///< the current generation (0 first); 0 if p is NULL
/// Borrowed pointer to individual i of the current generation; valid until nb_pop_advance/destroy.
NB_API const nb_genome *nb_pop_genome(const nb_pop *p, int i);
/// Reports the fitness (finite, >= 0) of individual i. May be called from any thread for distinct i.
NB_API nb_status nb_pop_set_fitness(nb_pop *p, int i, double fitness, char *msg, size_t msg_size);
/// Speciates, reproduces and makes the next generation. Every fitness must have been reported.
NB_API nb_status nb_pop_advance(nb_pop *p, char *msg, size_t msg_size);
/// Best genome ever seen (borrowed; NULL before the first advance) and its fitness.
/// "Ever" compares raw reported fitnesses: when the fitness function changes over a run (a fading
/// harness), judge candidates yourself (evolve re-runs each generation's best without the harness).
NB_API const nb_genome *nb_pop_best(const nb_pop *p, double *fitness);
/// Statistics of the generation last evaluated (valid after an advance).
typedef struct nb_pop_stats {
    int    generation;       ///< the generation these numbers describe
    double best_fitness, mean_fitness;  ///< of the reported fitnesses (new-species bonus not included)
    int    num_species;      ///< species after speciation
    double compat_threshold; ///< the steered threshold that gave them
    double mean_nodes, mean_conns;      ///< genome sizes, averaged over the generation
    int    champion;         ///< index (in that generation) of its best individual, the lowest on ties; -1 if unknown (a checkpoint written before this field)
} nb_pop_stats;
/// Fills out; NB_ERR_STATE before the first nb_pop_advance.
NB_API nb_status nb_pop_stats_get(const nb_pop *p, nb_pop_stats *out, char *msg, size_t msg_size);
/// Species id of individual i in the current generation (after speciation), or -1.
NB_API int nb_pop_species_of(const nb_pop *p, int i);
/// Borrowed: the config the population runs with (valid while p lives); NULL if p is NULL.
NB_API const nb_neat_config *nb_pop_config(const nb_pop *p);
/// Tells the population that the fitness function has changed (e.g. a fading support harness):
/// every species forgets its record fitness and restarts its stagnation clock, so fitnesses that
/// are not comparable with earlier generations' do not count as stagnation. Call it before
/// nb_pop_advance in each generation whose fitness function differs from the previous one's.
/// Deterministic; its effect is part of the checkpoint.
NB_API nb_status nb_pop_reset_stagnation(nb_pop *p, char *msg, size_t msg_size);
/// Gives every genome of the population (its individuals, species representatives and best) k more
/// output neurons, after the old ones and connected to nothing, so that each network computes what it
/// did and each new output reads 0.5 (a sigmoid of 0) until mutation connects it; num_outputs grows by
/// k. Hidden neurons' markers move up by k (their order, and every connection marker, unchanged). A
/// curriculum: evolve --from gives a population the ankles' outputs (trial.ankle_outputs), whose 0.5 is
/// no offset, so its gaits carry over bit for bit (issue 13). k in [1, 64]; NB_ERR_NOMEM or
/// NB_ERR_INVALID_ARG leave the population as it was. Deterministic; part of the checkpoint after.
NB_API nb_status nb_pop_add_outputs(nb_pop *p, int k, char *msg, size_t msg_size);

#ifdef __cplusplus
}
#endif
#endif
