/* The population: a host-driven generational loop (get genome i, report its fitness, advance).
 *
 * Determinism: every random number is drawn from the population's one xoshiro256** stream, in
 * nb_pop_create and nb_pop_advance only, in a fixed order that depends on nothing but the config,
 * the seed and the fitness VALUES (ties are broken by index), so the order or thread in which
 * fitnesses arrive cannot matter. nb_pop_save only reads.
 *
 * One generation (nb_pop_advance):
 *  1. species statistics: each species' best fitness (stagnation clock), champion;
 *  2. adjusted fitness (explicit sharing): f_i / |species|, times (1 + new_species_bonus) while
 *     the species is younger than new_species_bonus_gens generations;
 *  3. offspring per species proportional to the summed adjusted fitness (largest remainder);
 *     a species that has not improved for stagnation_gens gets none unless it holds the
 *     generation's best individual; if every share is 0, offspring follow species sizes;
 *  4. per species: the top `elitism` members are copied unchanged (species of at least
 *     elitism_min_size members); the other children come from the best survival_fraction of
 *     the species: crossover (crossover_prob; the second parent is another species' champion
 *     with interspecies_prob) then mutation (neat.c / genome.c);
 *  5. speciation of the new generation against the previous generation's species, each
 *     represented by its champion: each genome joins the first species (by id) within the
 *     threshold, or founds a new one. Species left empty die, so the count can fall as well as
 *     rise;
 *  6. threshold control (unless target_species_fixed): if the count is outside target +- max(1, target/5), the threshold is
 *     scaled by (count/target)^0.5 until a too-high and a too-low threshold are known, then
 *     bisected between them, and step 5 is redone from the same representatives (at most
 *     species_passes passes in all). Because each pass re-speciates from scratch, the count
 *     responds to the threshold at once: no lag, no overshoot from frozen species. */
#include "neat_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

nb_pop *nb__pop_alloc(int size)
{
    nb_pop *p = (nb_pop *)calloc(1, sizeof *p);
    if (!p)
        return NULL;
    p->size = size;
    p->genomes = (nb_genome **)calloc((size_t)size, sizeof *p->genomes);
    p->fitness = (double *)calloc((size_t)size, sizeof *p->fitness);
    p->fit_set = (unsigned char *)calloc((size_t)size, 1);
    p->species_of = (int *)calloc((size_t)size, sizeof *p->species_of);
    if (!p->genomes || !p->fitness || !p->fit_set || !p->species_of) {
        nb__pop_free(p);
        return NULL;
    }
    return p;
}

static void free_species(nb_species *s, int n)
{
    int i;
    if (!s)
        return;
    for (i = 0; i < n; i++)
        nb_genome_destroy(s[i].rep);
    free(s);
}

void nb__pop_free(nb_pop *p)
{
    int i;
    if (!p)
        return;
    if (p->genomes)
        for (i = 0; i < p->size; i++)
            nb_genome_destroy(p->genomes[i]);
    free(p->genomes);
    free(p->fitness);
    free(p->fit_set);
    free(p->species_of);
    free_species(p->species, p->num_species);
    nb_genome_destroy(p->best);
    free(p);
}

void nb_pop_destroy(nb_pop *p) { nb__pop_free(p); }

/* Speciates genomes[0..n) against the representatives of old species (old[0..nold), sorted by
 * id). Writes the species id of each genome into sp_of and builds the new species array
 * (survivors keep id/created/best; new ones get fresh ids; reps are cloned from the founders).
 * Returns 0, or -1 on allocation failure (nothing changed then). */
static int speciate(const nb_neat_config *cfg, nb_genome *const *genomes, int n, const nb_species *old, int nold,
                    double thr, int gen, int next_id, int *sp_of, nb_species **out, int *nout, int *next_id_out)
{
    int i, j, ns = 0, cap = nold + 16;
    nb_species *s = (nb_species *)malloc((size_t)cap * sizeof *s);
    int *count = (int *)calloc((size_t)cap, sizeof *count);
    int *founder = (int *)malloc((size_t)cap * sizeof *founder);
    if (!s || !count || !founder)
        goto nomem;
    for (j = 0; j < nold; j++) {
        s[j] = old[j];
        s[j].rep = NULL;
        founder[j] = -1;
    }
    ns = nold;
    for (i = 0; i < n; i++) {
        int found = -1;
        for (j = 0; j < ns && found < 0; j++) {
            const nb_genome *rep = j < nold ? old[j].rep : genomes[founder[j]];
            if (nb_genome_distance(genomes[i], rep, cfg) < thr)
                found = j;
        }
        if (found < 0) {
            if (ns == cap) {
                int nc = cap * 2;
                nb_species *s2 = (nb_species *)realloc(s, (size_t)nc * sizeof *s2);
                int *c2, *f2;
                if (!s2)
                    goto nomem;
                s = s2;
                if (!(c2 = (int *)realloc(count, (size_t)nc * sizeof *c2)))
                    goto nomem;
                count = c2;
                if (!(f2 = (int *)realloc(founder, (size_t)nc * sizeof *f2)))
                    goto nomem;
                founder = f2;
                memset(count + cap, 0, (size_t)(nc - cap) * sizeof *count);
                cap = nc;
            }
            found = ns++;
            s[found].id = next_id++;
            s[found].created = gen;
            s[found].best_fitness = -1.0;
            s[found].last_improved = gen;
            s[found].rep = NULL;
            founder[found] = i;
        }
        count[found]++;
        sp_of[i] = found; /* slot for now; turned into an id below */
    }
    /* compact: drop empty species, clone a representative for each survivor (its first member) */
    {
        int *remap = (int *)malloc((size_t)(ns > 0 ? ns : 1) * sizeof *remap);
        int k = 0;
        if (!remap)
            goto nomem;
        for (j = 0; j < ns; j++) {
            if (count[j] == 0) {
                remap[j] = -1;
                continue;
            }
            remap[j] = k;
            s[k] = s[j];
            s[k].rep = NULL;
            founder[k] = j;
            k++;
        }
        for (i = 0; i < n; i++) {
            int slot = remap[sp_of[i]];
            if (!s[slot].rep && nb_genome_clone(genomes[i], &s[slot].rep, NULL, 0) != NB_OK) {
                free(remap);
                for (j = 0; j < k; j++)
                    nb_genome_destroy(s[j].rep);
                ns = 0;
                goto nomem;
            }
            sp_of[i] = s[slot].id;
        }
        free(remap);
        ns = k;
    }
    free(count);
    free(founder);
    *out = s;
    *nout = ns;
    *next_id_out = next_id;
    return 0;
nomem:
    free(s);
    free(count);
    free(founder);
    return -1;
}

/* Speciation with threshold control (steps 5-6 above). Reads old (whose reps may be borrowed),
 * writes the new species array, *thr_io (threshold for the next generation) and *next_id_io.
 * Returns 0, or -1 on allocation failure (outputs untouched then). */
static int speciate_controlled(const nb_neat_config *cfg, nb_genome *const *genomes, int n, const nb_species *old,
                               int nold, int gen, double *thr_io, int *next_id_io, int *sp_of, nb_species **out,
                               int *nout)
{
    int pass, target = cfg->target_species, tol = target / 5 > 1 ? target / 5 : 1;
    double thr = *thr_io, r;
    /* Bracket and bisect: lo is a threshold known to give too many species, hi one known to give
     * too few. Until both are known the threshold is scaled by the count ratio; then it is
     * bisected (geometrically), so a sharply clustered distance distribution (many genomes at
     * nearly the same distance, e.g. the first generations) cannot make it jump back and forth
     * between "one species" and "every genome its own species". */
    double lo = 0.0, hi = 0.0;
    nb_species *best_s = NULL;
    int best_n = 0, best_next = *next_id_io;
    if (cfg->target_species_fixed) {
        /* Stanley's fixed threshold: one pass at compat_threshold, no steering */
        if (speciate(cfg, genomes, n, old, nold, thr, gen, *next_id_io, sp_of, out, nout, next_id_io) != 0)
            return -1;
        return 0;
    }
    for (pass = 0; pass < cfg->species_passes; pass++) {
        nb_species *s;
        int ns, next;
        if (speciate(cfg, genomes, n, old, nold, thr, gen, *next_id_io, sp_of, &s, &ns, &next) != 0) {
            free_species(best_s, best_n);
            return -1;
        }
        free_species(best_s, best_n);
        best_s = s;
        best_n = ns;
        best_next = next;
        if (abs(ns - target) <= tol || pass + 1 == cfg->species_passes)
            break;
        if (ns > target)
            lo = thr;
        else
            hi = thr;
        if (lo > 0.0 && hi > 0.0) {
            thr = sqrt(lo * hi);
        } else {
            r = (double)ns / (double)target;
            if (r < 0.25) r = 0.25;
            if (r > 4.0) r = 4.0;
            thr *= sqrt(r);
        }
        if (thr < cfg->compat_threshold_min)
            thr = cfg->compat_threshold_min;
    }
    /* a gentle nudge for the next generation even inside the band */
    r = (double)best_n / (double)target;
    thr *= pow(r, 0.1);
    if (thr < cfg->compat_threshold_min)
        thr = cfg->compat_threshold_min;
    *out = best_s;
    *nout = best_n;
    *next_id_io = best_next;
    *thr_io = thr;
    return 0;
}

/* Generation 0's bookkeeping, before its genomes: the config, the seeded stream, the threshold and the
 * marker counters past the minimal genome's (its connection markers are o * (2 + ni) + s, some unused
 * without the side bias). NULL when out of memory. */
static nb_pop *pop_start(const nb_neat_config *cfg, uint64_t seed)
{
    nb_pop *p = nb__pop_alloc(cfg->pop_size);
    if (!p)
        return NULL;
    p->cfg = *cfg;
    p->seed = seed;
    nb_rng_seed(&p->rng, seed, 0);
    p->generation = 0;
    p->threshold = cfg->compat_threshold;
    p->best_fitness = -1.0;
    p->next_node_marker = (uint32_t)nb__num_fixed(cfg->num_inputs, cfg->num_outputs);
    p->next_conn_marker = (uint32_t)((2 + cfg->num_inputs) * cfg->num_outputs);
    return p;
}

nb_status nb_pop_create(const nb_neat_config *cfg, uint64_t seed, nb_pop **out, char *msg, size_t msg_size)
{
    nb_status st;
    nb_pop *p;
    nb_genome *proto = NULL;
    nb_innov_table t;
    int i;
    if (!out)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_pop_create: out is NULL");
    *out = NULL;
    if ((st = nb_neat_config_validate(cfg, msg, msg_size)) != NB_OK)
        return st;
    if (!(p = pop_start(cfg, seed)))
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_pop_create: out of memory");
    if ((st = nb_genome_create_minimal(cfg, seed, &proto, msg, msg_size)) != NB_OK) {
        nb__pop_free(p);
        return st;
    }
    memset(&t, 0, sizeof t);
    t.next_node = p->next_node_marker;
    t.next_conn = p->next_conn_marker;
    /* generation 0: copies of the minimal genome with fresh random weights U(-r, r) */
    for (i = 0; i < p->size; i++) {
        int k;
        if (nb_genome_clone(proto, &p->genomes[i], NULL, 0) != NB_OK)
            goto nomem;
        for (k = 0; k < proto->num_conns; k++)
            p->genomes[i]->conns[k].weight = (2.0 * nb_rng_uniform(&p->rng) - 1.0) * cfg->init_weight_range;
    }
    nb_genome_destroy(proto);
    proto = NULL;
    if (speciate_controlled(cfg, p->genomes, p->size, NULL, 0, 0, &p->threshold, &p->next_species_id, p->species_of,
                            &p->species, &p->num_species) != 0)
        goto nomem;
    nb__innov_free(&t);
    *out = p;
    return NB_OK;
nomem:
    nb_genome_destroy(proto);
    nb__innov_free(&t);
    nb__pop_free(p);
    return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_pop_create: out of memory");
}

/* A seed genome's markers may reach half the 32-bit range: the other half is the run's (a run makes a few per
 * generation; the loader takes any 32-bit marker, and counters past the top would wrap to 0) */
#define NB_SEED_MARKER_MAX 2147483647u

nb_status nb_pop_create_from_genome(const nb_neat_config *cfg, uint64_t seed, const nb_genome *g, nb_pop **out,
                                    char *msg, size_t msg_size)
{
    nb_status st;
    nb_pop *p;
    char why[256];
    int i;
    if (!out)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_pop_create_from_genome: out is NULL");
    *out = NULL;
    if (!g)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_pop_create_from_genome: g is NULL");
    if ((st = nb_neat_config_validate(cfg, msg, msg_size)) != NB_OK)
        return st;
    if (g->num_inputs != cfg->num_inputs || g->num_outputs != cfg->num_outputs)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                       "nb_pop_create_from_genome: the genome has %d inputs and %d outputs, and the config "
                       "(neat.num_inputs, neat.num_outputs) %d and %d", g->num_inputs, g->num_outputs,
                       cfg->num_inputs, cfg->num_outputs);
    if ((st = nb__genome_check(g, why, sizeof why)) != NB_OK)   /* out of memory stays NB_ERR_NOMEM */
        return nb_fail(msg, msg_size, st == NB_ERR_NOMEM ? NB_ERR_NOMEM : NB_ERR_INVALID_ARG, "nb_pop_create_from_genome: %s", why);
    for (i = 0; i < g->num_nodes; i++)   /* room above the genome's markers for a run's innovations */
        if (g->nodes[i].marker > NB_SEED_MARKER_MAX)
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_pop_create_from_genome: node marker %lu leaves too little "
                           "room for new innovations' markers above it (at most %lu)", (unsigned long)g->nodes[i].marker,
                           (unsigned long)NB_SEED_MARKER_MAX);
    for (i = 0; i < g->num_conns; i++)
        if (g->conns[i].marker > NB_SEED_MARKER_MAX)
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_pop_create_from_genome: connection marker %lu leaves too "
                           "little room for new innovations' markers above it (at most %lu)", (unsigned long)g->conns[i].marker,
                           (unsigned long)NB_SEED_MARKER_MAX);
    if (!(p = pop_start(cfg, seed)))
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_pop_create_from_genome: out of memory");
    /* new innovations get markers above every one of the genome's */
    for (i = 0; i < g->num_nodes; i++)
        if (g->nodes[i].marker >= p->next_node_marker) p->next_node_marker = g->nodes[i].marker + 1;
    for (i = 0; i < g->num_conns; i++)
        if (g->conns[i].marker >= p->next_conn_marker) p->next_conn_marker = g->conns[i].marker + 1;
    /* generation 0: the genome itself, then copies with NEAT's weight mutation applied to each once */
    for (i = 0; i < p->size; i++) {
        if (nb_genome_clone(g, &p->genomes[i], NULL, 0) != NB_OK)
            goto nomem;
        if (i > 0)
            nb__mutate_weights(p->genomes[i], cfg, &p->rng);
    }
    if (speciate_controlled(cfg, p->genomes, p->size, NULL, 0, 0, &p->threshold, &p->next_species_id, p->species_of,
                            &p->species, &p->num_species) != 0)
        goto nomem;
    *out = p;
    return NB_OK;
nomem:
    nb__pop_free(p);
    return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_pop_create_from_genome: out of memory");
}

int nb_pop_size(const nb_pop *p) { return p ? p->size : 0; }
int nb_pop_generation(const nb_pop *p) { return p ? p->generation : 0; }
const nb_neat_config *nb_pop_config(const nb_pop *p) { return p ? &p->cfg : NULL; }

nb_status nb_pop_add_outputs(nb_pop *p, int k, char *msg, size_t msg_size)
{
    nb_neat_config c;
    int i, s;
    if (!p) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_pop_add_outputs: p is NULL");
    if (k < 1 || k > 64) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_pop_add_outputs: k = %d outside [1, 64]", k);
    c = p->cfg;
    c.num_outputs += k;
    if (nb_neat_config_validate(&c, msg, msg_size) != NB_OK) return NB_ERR_INVALID_ARG;
    if (p->next_node_marker > UINT32_MAX - (uint32_t)k)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_pop_add_outputs: the node markers would overflow");
    /* room first, so that running out of memory leaves every genome as it was */
    for (i = 0; i < p->size; i++)
        if (nb__genome_reserve(p->genomes[i], p->genomes[i]->num_nodes + k, 0) != 0)
            return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_pop_add_outputs: out of memory");
    for (s = 0; s < p->num_species; s++)
        if (p->species[s].rep && nb__genome_reserve(p->species[s].rep, p->species[s].rep->num_nodes + k, 0) != 0)
            return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_pop_add_outputs: out of memory");
    if (p->best && nb__genome_reserve(p->best, p->best->num_nodes + k, 0) != 0)
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_pop_add_outputs: out of memory");
    for (i = 0; i < p->size; i++) nb__genome_add_outputs(p->genomes[i], k, p->generation);
    for (s = 0; s < p->num_species; s++)
        if (p->species[s].rep) nb__genome_add_outputs(p->species[s].rep, k, p->generation);
    if (p->best) nb__genome_add_outputs(p->best, k, p->generation);
    p->cfg.num_outputs += k;
    p->next_node_marker += (uint32_t)k;
    return NB_OK;
}

nb_status nb_pop_reset_stagnation(nb_pop *p, char *msg, size_t msg_size)
{
    int s;
    if (!p)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_pop_reset_stagnation: p is NULL");
    for (s = 0; s < p->num_species; s++) {
        p->species[s].best_fitness = -1.0;
        p->species[s].last_improved = p->generation;
    }
    return NB_OK;
}

const nb_genome *nb_pop_genome(const nb_pop *p, int i)
{
    if (!p || i < 0 || i >= p->size)
        return NULL;
    return p->genomes[i];
}

nb_status nb_pop_set_fitness(nb_pop *p, int i, double fitness, char *msg, size_t msg_size)
{
    if (!p || i < 0 || i >= p->size || !isfinite(fitness) || fitness < 0.0)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_pop_set_fitness: %s", !p ? "p is NULL"
                       : i < 0 || i >= p->size ? "index outside the population" : "fitness must be finite and >= 0");
    p->fitness[i] = fitness;
    p->fit_set[i] = 1;
    return NB_OK;
}

const nb_genome *nb_pop_best(const nb_pop *p, double *fitness)
{
    if (!p || !p->best)
        return NULL;
    if (fitness)
        *fitness = p->best_fitness;
    return p->best;
}

nb_status nb_pop_stats_get(const nb_pop *p, nb_pop_stats *out, char *msg, size_t msg_size)
{
    if (!p || !out)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_pop_stats_get: p or out is NULL");
    if (!p->has_stats)
        return nb_fail(msg, msg_size, NB_ERR_STATE, "nb_pop_stats_get: no statistics before the first nb_pop_advance");
    *out = p->stats;
    return NB_OK;
}

int nb_pop_species_of(const nb_pop *p, int i)
{
    if (!p || i < 0 || i >= p->size)
        return -1;
    return p->species_of[i];
}

/* member order inside a species: fitness descending, then (tie_break_hash: genome hash ascending,
 * which orders equal fitnesses by content, as arbitrarily as a shuffle but deterministically)
 * index ascending (a total order). key is NULL without tie_break_hash. */
static void sort_members(int *m, int n, const double *fit, const uint64_t *key)
{
    /* insertion sort: stable and deterministic */
    int i, j;
    for (i = 1; i < n; i++) {
        int v = m[i];
        for (j = i; j > 0; j--) {
            int u = m[j - 1];
            if (fit[u] > fit[v])
                break;
            if (fit[u] == fit[v]) {
                if (key && key[u] != key[v]) {
                    if (key[u] < key[v])
                        break;
                } else if (u < v)
                    break;
            }
            m[j] = u;
        }
        m[j] = v;
    }
}

static int find_slot(const nb_species *sp, int ns, int id)
{
    int lo = 0, hi = ns - 1;
    while (lo <= hi) {
        int mid = lo + (hi - lo) / 2;
        if (sp[mid].id == id)
            return mid;
        if (sp[mid].id < id)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}

/* Everything is built aside and committed at the end; on failure the population (RNG included)
 * is exactly as before, so a retry gives the same run. */
/* Step 2 for one species: its mean fitness, times (1 + new_species_bonus) while it is younger
 * than new_species_bonus_gens generations (age 0 = founded this generation); 0 if it is starved
 * (stagnant without the generation's best). */
double nb__species_share(const nb_neat_config *cfg, int age, double mean_fitness, int starved)
{
    double share = mean_fitness;
    if (age < cfg->new_species_bonus_gens)
        share *= 1.0 + cfg->new_species_bonus;
    return starved ? 0.0 : share;
}

/* Step 3: n children over ns species in proportion to their shares, by largest remainder (ties to
 * the lower index); species sizes decide if every share is 0. rem is scratch of ns doubles. */
void nb__offspring_counts(int n, int ns, const double *share, const int *cnt, int *kids, double *rem)
{
    double sumshare = 0.0;
    int s, total = 0;
    for (s = 0; s < ns; s++)
        sumshare += share[s];
    for (s = 0; s < ns; s++) {
        double q = sumshare > 0.0 ? (double)n * share[s] / sumshare : (double)cnt[s];
        kids[s] = (int)floor(q);
        rem[s] = q - kids[s];
        total += kids[s];
    }
    for (; total < n; total++) {
        int bi = -1;
        for (s = 0; s < ns; s++)
            if ((sumshare <= 0.0 || share[s] > 0.0) && (bi < 0 || rem[s] > rem[bi]))
                bi = s;
        if (bi < 0)
            bi = 0;
        kids[bi]++;
        rem[bi] = -1.0;
    }
}

nb_status nb_pop_advance(nb_pop *p, char *msg, size_t msg_size)
{
    const nb_neat_config *cfg;
    int i, j, s, ns, n, gbest = 0, gen, k;
    int *members = NULL, *start = NULL, *cnt = NULL, *fill = NULL, *kids = NULL, *sp_of = NULL;
    double *share = NULL, *rem = NULL, sumfit = 0.0;
    uint64_t *key = NULL;
    nb_genome **next = NULL, *newbest = NULL;
    nb_species *sp, *cp = NULL, *fresh = NULL;
    int nfresh = 0, next_id;
    double thr;
    nb_innov_table t;
    nb_rng rng;
    nb_status st = NB_ERR_NOMEM;

    if (!p)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_pop_advance: population is NULL");
    for (i = 0; i < p->size; i++)
        if (!p->fit_set[i])
            return nb_fail(msg, msg_size, NB_ERR_STATE,
                           "nb_pop_advance: fitness of individual %d of generation %d not reported", i, p->generation);
    cfg = &p->cfg;
    n = p->size;
    ns = p->num_species;
    sp = p->species;
    rng = p->rng;
    gen = p->generation + 1;
    memset(&t, 0, sizeof t);

    members = (int *)malloc((size_t)n * sizeof *members);
    start = (int *)calloc((size_t)ns + 1, sizeof *start);
    cnt = (int *)calloc((size_t)ns + 1, sizeof *cnt);
    fill = (int *)calloc((size_t)ns + 1, sizeof *fill);
    kids = (int *)calloc((size_t)ns + 1, sizeof *kids);
    share = (double *)calloc((size_t)ns + 1, sizeof *share);
    rem = (double *)calloc((size_t)ns + 1, sizeof *rem);
    cp = (nb_species *)malloc(((size_t)ns + 1) * sizeof *cp);
    next = (nb_genome **)calloc((size_t)n, sizeof *next);
    sp_of = (int *)malloc((size_t)n * sizeof *sp_of);
    if (!members || !start || !cnt || !fill || !kids || !share || !rem || !cp || !next || !sp_of)
        goto fail;

    /* 1. members grouped by species, best first */
    for (i = 0; i < n; i++) {
        int slot = find_slot(sp, ns, p->species_of[i]);
        if (slot < 0) {
            st = nb_fail(msg, msg_size, NB_ERR_INTERNAL, "nb_pop_advance: individual %d has unknown species %d", i,
                         p->species_of[i]);
            goto fail_msg;
        }
        cnt[slot]++;
        sumfit += p->fitness[i];
        if (p->fitness[i] > p->fitness[gbest])
            gbest = i;
    }
    for (s = 0; s < ns; s++)
        start[s + 1] = start[s] + cnt[s];
    for (i = 0; i < n; i++) {
        int slot = find_slot(sp, ns, p->species_of[i]);
        members[start[slot] + fill[slot]++] = i;
    }
    if (cfg->tie_break_hash) {
        if (!(key = (uint64_t *)malloc((size_t)n * sizeof *key)))
            goto fail;
        for (i = 0; i < n; i++)
            key[i] = nb_genome_hash(p->genomes[i]);
    }
    for (s = 0; s < ns; s++)
        sort_members(members + start[s], cnt[s], p->fitness, key);
    if (!p->best || p->fitness[gbest] > p->best_fitness)
        if (nb_genome_clone(p->genomes[gbest], &newbest, NULL, 0) != NB_OK)
            goto fail;

    /* 2-3. shares and offspring counts */
    for (s = 0; s < ns; s++) {
        double sum = 0.0, best = p->fitness[members[start[s]]];
        int has_gbest = 0, stagnant;
        for (j = 0; j < cnt[s]; j++) {
            sum += p->fitness[members[start[s] + j]];
            has_gbest |= members[start[s] + j] == gbest;
        }
        stagnant = best <= sp[s].best_fitness && p->generation - sp[s].last_improved >= cfg->stagnation_gens;
        share[s] = nb__species_share(cfg, p->generation - sp[s].created, sum / cnt[s], stagnant && !has_gbest);
    }
    nb__offspring_counts(n, ns, share, cnt, kids, rem);

    /* 4. reproduction */
    t.next_node = p->next_node_marker;
    t.next_conn = p->next_conn_marker;
    k = 0;
    for (s = 0; s < ns; s++) {
        int *m = members + start[s];
        int pool = (int)ceil(cfg->survival_fraction * cnt[s]);
        int elites = cnt[s] >= cfg->elitism_min_size ? cfg->elitism : 0;
        if (pool < 1) pool = 1;
        if (pool > cnt[s]) pool = cnt[s];
        if (elites > kids[s]) elites = kids[s];
        if (elites > cnt[s]) elites = cnt[s];
        for (j = 0; j < kids[s]; j++, k++) {
            int a;
            if (j < elites) {
                if (nb_genome_clone(p->genomes[m[j]], &next[k], NULL, 0) != NB_OK)
                    goto fail;
                continue;
            }
            a = m[nb_rng_below(&rng, (uint32_t)pool)];
            if (nb_rng_uniform(&rng) < cfg->crossover_prob) {
                int b;
                if (ns > 1 && nb_rng_uniform(&rng) < cfg->interspecies_prob) {
                    int os = (int)nb_rng_below(&rng, (uint32_t)(ns - 1));
                    if (os >= s)
                        os++;
                    b = members[start[os]];
                } else
                    b = m[nb_rng_below(&rng, (uint32_t)pool)];
                /* the fitter parent gives the structure; equal fitness: the lower index */
                if (p->fitness[b] > p->fitness[a] || (p->fitness[b] == p->fitness[a] && b < a)) {
                    int tmp = a;
                    a = b;
                    b = tmp;
                }
                {
                    /* no draw at the default crossover_average_prob 0 */
                    int avg = cfg->crossover_average_prob > 0.0 && nb_rng_uniform(&rng) < cfg->crossover_average_prob;
                    if (!(next[k] = nb__crossover_avg(p->genomes[a], p->genomes[b], avg, &rng)))
                        goto fail;
                }
                /* Stanley: some children of crossover are not mutated (no draw at the default 1) */
                if (cfg->crossover_mutate_prob < 1.0 && nb_rng_uniform(&rng) >= cfg->crossover_mutate_prob)
                    continue;
            } else if (nb_genome_clone(p->genomes[a], &next[k], NULL, 0) != NB_OK)
                goto fail;
            if (nb__genome_mutate(next[k], cfg, &rng, &t, gen) != 0)
                goto fail;
        }
    }

    /* 5-6. speciation against the surviving species, represented by their champions (borrowed) */
    k = 0;
    for (s = 0; s < ns; s++) {
        double best = p->fitness[members[start[s]]];
        if (kids[s] == 0)
            continue; /* extinct */
        cp[k] = sp[s];
        if (best > cp[k].best_fitness) {
            cp[k].best_fitness = best;
            cp[k].last_improved = p->generation;
        }
        cp[k].rep = p->genomes[members[start[s]]];
        k++;
    }
    thr = p->threshold;
    next_id = p->next_species_id;
    if (speciate_controlled(cfg, next, n, cp, k, gen, &thr, &next_id, sp_of, &fresh, &nfresh) != 0)
        goto fail;

    /* commit */
    p->stats.generation = p->generation;
    p->stats.best_fitness = p->fitness[gbest];
    p->stats.mean_fitness = sumfit / n;
    p->stats.num_species = ns;
    p->stats.compat_threshold = p->threshold;
    p->stats.champion = gbest;
    {
        double mn = 0.0, mc = 0.0;
        for (i = 0; i < n; i++) {
            mn += p->genomes[i]->num_nodes;
            mc += p->genomes[i]->num_conns;
        }
        p->stats.mean_nodes = mn / n;
        p->stats.mean_conns = mc / n;
    }
    p->has_stats = 1;
    if (newbest) {
        nb_genome_destroy(p->best);
        p->best = newbest;
        p->best_fitness = p->fitness[gbest];
        newbest = NULL;
    }
    free_species(p->species, p->num_species);
    p->species = fresh;
    p->num_species = nfresh;
    p->next_species_id = next_id;
    p->threshold = thr;
    p->next_node_marker = t.next_node;
    p->next_conn_marker = t.next_conn;
    p->rng = rng;
    p->generation = gen;
    for (i = 0; i < n; i++) {
        nb_genome_destroy(p->genomes[i]);
        p->genomes[i] = next[i];
        next[i] = NULL;
        p->fitness[i] = 0.0;
        p->fit_set[i] = 0;
        p->species_of[i] = sp_of[i];
    }
    st = NB_OK;
    goto done;
fail:
    st = nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_pop_advance: out of memory (population unchanged)");
fail_msg:
done:
    if (next)
        for (i = 0; i < n; i++)
            nb_genome_destroy(next[i]);
    nb_genome_destroy(newbest);
    free(next);
    free(members);
    free(start);
    free(cnt);
    free(fill);
    free(kids);
    free(share);
    free(rem);
    free(cp);
    free(sp_of);
    free(key);
    nb__innov_free(&t);
    return st;
}
