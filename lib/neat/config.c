/* NEAT configuration: the paper's defaults and validation.
 *
 * Where the paper gives a value it is the default: population 512, ~10 species, k = 1,
 * perturbation N(0, sigma^2 = 0.1) (sigma = sqrt(0.1)), replacement U(-0.1, 0.1), +20 % fitness
 * for new species. The rest is our choice (paper-notes: "left to us"), documented per field:
 *   init_weight_range 1.0       initial weights of the minimal genome ~ U(-1, 1)
 *   weight_mutate_prob 0.8      a child's weights are mutated with this chance (Stanley 0.8)
 *   weight_perturb_prob 0.9     then each gene is perturbed with this chance ...
 *   weight_replace_prob 0.1     ... or replaced with this chance (checked first)
 *   weight_new_gene_fraction 0.2, weight_new_gene_factor 2.0: the newest 20 % of a genome's
 *                               connection genes (by marker) get 2x the perturb/replace chances
 *   weight_max 8                weights clamped to [-8, 8]
 *   add_node_prob 0.03, add_conn_prob 0.08, self_loop_fraction 0.1, remove_conn_prob 0.02
 *   crossover_prob 0.75, interspecies_prob 0.01
 *   compat_c 0.5, compat_threshold 0.3 (initial; steered), compat_threshold_min 0.01
 *   new_species_bonus_gens 5, elitism 1 (species of >= 5 members), survival_fraction 0.2,
 *   stagnation_gens 20, species_passes 12.
 * Fields for Stanley & Miikkulainen's form and for other hosts, each defaulting to the behaviour
 * the library had before them (a recorded config or checkpoint without them reads as these):
 *   compat_form 0 (the paper's delta), compat_c1 1.0, compat_c2 1.0, compat_c3 0.4 (Stanley's
 *   coefficients, used with compat_form 1), compat_norm_min_genes 0 (always divide by N),
 *   weight_perturb_uniform 0 (Gaussian), weight_perturb_power 2.5 (Stanley's NEAT C++ value, used
 *   with weight_perturb_uniform 1), allow_recurrent 1, side_bias 1, target_species_fixed 0,
 *   net_steepness 1.0, net_cycles 1, mutate_exclusive 0 (each mutation drawn on its own),
 *   add_node_split_bias 1, crossover_mutate_prob 1.0, tie_break_hash 0,
 *   new_conn_weight_range -1 (an added connection's weight ~ U(-weight_replace_range, +)),
 *   crossover_average_prob 0, add_node_prefer_old 0. */
#include "neat_internal.h"
#include "nb_config_fields.h"

#include <math.h>
#include <stddef.h>

void nb_neat_config_default(nb_neat_config *cfg)
{
    if (!cfg)
        return;
    cfg->pop_size = 512;
    cfg->num_inputs = 0;
    cfg->num_outputs = 0;
    cfg->init_weight_range = 1.0;
    cfg->weight_mutate_prob = 0.8;
    cfg->weight_perturb_sigma = 0.31622776601683794; /* sqrt(0.1) */
    cfg->weight_replace_prob = 0.1;
    cfg->weight_replace_range = 0.1;
    cfg->weight_new_gene_factor = 2.0;
    cfg->weight_max = 8.0;
    cfg->add_node_prob = 0.03;
    cfg->add_conn_prob = 0.08;
    cfg->self_loop_fraction = 0.1;
    cfg->remove_conn_prob = 0.02;
    cfg->crossover_prob = 0.75;
    cfg->interspecies_prob = 0.01;
    cfg->compat_c = 0.5;
    cfg->compat_k = 1.0;
    cfg->compat_threshold = 0.3;
    cfg->compat_threshold_min = 0.01;
    cfg->target_species = 10;
    cfg->new_species_bonus = 0.2;
    cfg->new_species_bonus_gens = 5;
    cfg->elitism = 1;
    cfg->survival_fraction = 0.2;
    cfg->stagnation_gens = 20;
    cfg->weight_perturb_prob = 0.9;
    cfg->weight_new_gene_fraction = 0.2;
    cfg->elitism_min_size = 5;
    cfg->species_passes = 12;
    cfg->compat_form = 0;
    cfg->compat_c1 = 1.0;
    cfg->compat_c2 = 1.0;
    cfg->compat_c3 = 0.4;
    cfg->compat_norm_min_genes = 0;
    cfg->weight_perturb_uniform = 0;
    cfg->weight_perturb_power = 2.5;
    cfg->allow_recurrent = 1;
    cfg->side_bias = 1;
    cfg->target_species_fixed = 0;
    cfg->net_steepness = 1.0;
    cfg->net_cycles = 1;
    cfg->mutate_exclusive = 0;
    cfg->add_node_split_bias = 1;
    cfg->crossover_mutate_prob = 1.0;
    cfg->tie_break_hash = 0;
    cfg->new_conn_weight_range = -1.0;
    cfg->crossover_average_prob = 0.0;
    cfg->add_node_prefer_old = 0;
}

#define F_INT(name, lo, hi) { #name, offsetof(nb_neat_config, name), NB__FIELD_INT, lo, hi, 0, 0, 0, 0, 0, NULL }
#define F_DBL(name, lo, hi) { #name, offsetof(nb_neat_config, name), NB__FIELD_DOUBLE, lo, hi, 0, 0, 0, 0, 0, NULL }
NB_HIDDEN const nb__field nb__config_fields[] = {
    F_INT(pop_size, 2, 1000000),
    F_INT(num_inputs, 0, 100000),
    F_INT(num_outputs, 1, 100000),
    F_DBL(init_weight_range, 0, 1e6),
    F_DBL(weight_mutate_prob, 0, 1),
    F_DBL(weight_perturb_sigma, 0, 1e6),
    F_DBL(weight_replace_prob, 0, 1),
    F_DBL(weight_replace_range, 0, 1e6),
    F_DBL(weight_new_gene_factor, 0, 1e6),
    F_DBL(weight_max, 1e-9, 1e6),
    F_DBL(add_node_prob, 0, 1),
    F_DBL(add_conn_prob, 0, 1),
    F_DBL(self_loop_fraction, 0, 1),
    F_DBL(remove_conn_prob, 0, 1),
    F_DBL(crossover_prob, 0, 1),
    F_DBL(interspecies_prob, 0, 1),
    F_DBL(compat_c, 0, 1e6),
    F_DBL(compat_k, 0, 10),
    F_DBL(compat_threshold, 1e-12, 1e6),
    F_DBL(compat_threshold_min, 1e-12, 1e6),
    F_INT(target_species, 1, 1000000),
    F_DBL(new_species_bonus, 0, 1e6),
    F_INT(new_species_bonus_gens, 0, 1000000),
    F_INT(elitism, 0, 1000000),
    F_DBL(survival_fraction, 1e-9, 1),
    F_INT(stagnation_gens, 1, 1000000000),
    F_DBL(weight_perturb_prob, 0, 1),
    F_DBL(weight_new_gene_fraction, 0, 1),
    F_INT(elitism_min_size, 1, 1000000),
    F_INT(species_passes, 1, 100),
    F_INT(compat_form, 0, 1),
    F_DBL(compat_c1, 0, 1e6),
    F_DBL(compat_c2, 0, 1e6),
    F_DBL(compat_c3, 0, 1e6),
    F_INT(compat_norm_min_genes, 0, 1000000000),
    F_INT(weight_perturb_uniform, 0, 1),
    F_DBL(weight_perturb_power, 0, 1e6),
    F_INT(allow_recurrent, 0, 1),
    F_INT(side_bias, 0, 1),
    F_INT(target_species_fixed, 0, 1),
    F_DBL(net_steepness, 1e-6, 1e6),
    F_INT(net_cycles, 1, 1000),
    F_INT(mutate_exclusive, 0, 1),
    F_INT(add_node_split_bias, 0, 1),
    F_DBL(crossover_mutate_prob, 0, 1),
    F_INT(tie_break_hash, 0, 1),
    F_DBL(new_conn_weight_range, -1, 1e6),
    F_DBL(crossover_average_prob, 0, 1),
    F_INT(add_node_prefer_old, 0, 1),
};
NB_HIDDEN const int nb__config_num_fields = (int)(sizeof nb__config_fields / sizeof nb__config_fields[0]);

nb_status nb_neat_config_validate(const nb_neat_config *cfg, char *msg, size_t msg_size)
{
    if (!cfg)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "config is NULL");
    if (nb__fields_validate(nb__config_fields, nb__config_num_fields, cfg, "config field ", msg, msg_size) != NB_OK)
        return NB_ERR_INVALID_ARG;
    if (cfg->compat_threshold_min > cfg->compat_threshold)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                       "config field compat_threshold_min = %.17g exceeds compat_threshold = %.17g",
                       cfg->compat_threshold_min, cfg->compat_threshold);
    if ((long)cfg->num_inputs + cfg->num_outputs + 2 > 200000)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "config: num_inputs + num_outputs = %ld too large",
                       (long)cfg->num_inputs + cfg->num_outputs);
    /* the minimal genome connects both biases and every input to every output */
    if ((2LL + cfg->num_inputs) * cfg->num_outputs > NB_MAX_MINIMAL_CONNS)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                       "config: (2 + num_inputs %d) x num_outputs %d = %lld connections in a minimal genome, more than %d",
                       cfg->num_inputs, cfg->num_outputs, (2LL + cfg->num_inputs) * cfg->num_outputs, NB_MAX_MINIMAL_CONNS);
    return NB_OK;
}
