/* NEAT core, the configurable forms (issue 19): the defaults unchanged to the bit, Stanley's
 * distance and its N rule, uniform weight perturbation, feed-forward-only networks, the optional
 * side bias, the fixed threshold, one mutation per child, the genome hash, the champion index in
 * the stats, the network options (steepness, cycles) and the threshold controller at
 * population 150 as at 512. */
#include <check.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "neatbiped/io.h"
#include "neatbiped/neat.h"
#include "neatbiped/net.h"
#include "../lib/neat/neat_internal.h"

/* ------------------------------------------------------------------ fingerprints */

static uint64_t fp_word(uint64_t h, uint64_t w)
{
    h ^= w;
    h *= 0x100000001b3ULL;
    return h;
}

static uint64_t fp_double(uint64_t h, double d)
{
    uint64_t w;
    memcpy(&w, &d, sizeof w);
    return fp_word(h, w);
}

static double fp_fitness(const nb_genome *g)
{
    double f = 1.0;
    int i;
    for (i = 0; i < nb_genome_num_conns(g); i++) {
        nb_conn_info c;
        nb_genome_conn(g, i, &c, NULL, 0);
        f += 1.0 / (1.0 + exp(-c.weight)) + 0.01 * c.to;
    }
    return f;
}

/* every gene of every genome, the species, and the stats of the last advance, through the API */
static uint64_t fp_pop(const nb_pop *p)
{
    uint64_t h = 0xcbf29ce484222325ULL;
    int i, k;
    nb_pop_stats st;
    for (i = 0; i < nb_pop_size(p); i++) {
        const nb_genome *g = nb_pop_genome(p, i);
        h = fp_word(h, (uint64_t)nb_pop_species_of(p, i));
        for (k = 0; k < nb_genome_num_nodes(g); k++) {
            nb_node_info n;
            nb_genome_node(g, k, &n, NULL, 0);
            h = fp_word(h, n.marker * 16u + (uint64_t)n.kind + ((uint64_t)n.born << 40));
        }
        for (k = 0; k < nb_genome_num_conns(g); k++) {
            nb_conn_info c;
            nb_genome_conn(g, k, &c, NULL, 0);
            h = fp_word(h, c.marker + ((uint64_t)c.from << 32) + ((uint64_t)c.to << 48) + ((uint64_t)c.born << 20));
            h = fp_double(h, c.weight);
        }
    }
    if (nb_pop_stats_get(p, &st, NULL, 0) == NB_OK) {
        h = fp_word(h, (uint64_t)st.num_species);
        h = fp_double(h, st.compat_threshold);
        h = fp_double(h, st.best_fitness);
        h = fp_double(h, st.mean_fitness);
    }
    return h;
}

/* The default config grown quickly (6 inputs, 3 outputs); optionally the first genome's network
 * stepped 20 times (a running sum of its outputs). */
static uint64_t fp_run(uint64_t seed, int pop, int gens, double *net_out)
{
    nb_neat_config c;
    nb_pop *p = NULL;
    uint64_t h;
    int g, i;
    nb_neat_config_default(&c);
    c.num_inputs = 6;
    c.num_outputs = 3;
    c.pop_size = pop;
    c.add_node_prob = 0.2;
    c.add_conn_prob = 0.3;
    c.remove_conn_prob = 0.05;
    ck_assert_int_eq(nb_pop_create(&c, seed, &p, NULL, 0), NB_OK);
    for (g = 0; g < gens; g++) {
        for (i = 0; i < nb_pop_size(p); i++)
            nb_pop_set_fitness(p, i, fp_fitness(nb_pop_genome(p, i)), NULL, 0);
        ck_assert_int_eq(nb_pop_advance(p, NULL, 0), NB_OK);
    }
    if (net_out) {
        nb_net *net = NULL;
        nb_net_state *s = NULL;
        double in[6] = {0.3, -0.2, 0.9, 0.1, -0.7, 0.5}, acc = 0.0;
        int k;
        ck_assert_int_eq(nb_net_compile(nb_pop_genome(p, 0), &net, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_net_state_create(net, &s, NULL, 0), NB_OK);
        for (k = 0; k < 20; k++) {
            nb_net_step(s, in);
            acc = acc * 1.0000001 + nb_net_outputs(s)[0] + nb_net_outputs(s)[1] * 3.0 + nb_net_outputs(s)[2] * 7.0;
            in[k % 6] = -in[k % 6] * 0.9;
        }
        *net_out = acc;
        nb_net_state_destroy(s);
        nb_net_destroy(net);
    }
    h = fp_pop(p);
    nb_pop_destroy(p);
    return h;
}

/* every field equal (through the JSON writer, which covers the whole field table) */
static int same_config(const nb_neat_config *a, const nb_neat_config *b)
{
    char *x = NULL, *y = NULL;
    int same;
    ck_assert_int_eq(nb_neat_config_to_json(a, &x, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_neat_config_to_json(b, &y, NULL, 0), NB_OK);
    same = strcmp(x, y) == 0;
    nb_free(x);
    nb_free(y);
    return same;
}

/* The defaults evolve exactly as before the new fields: these figures were taken with the same
 * code linked against the library of commit d3ad0a2 (before issue 19). */
START_TEST(test_defaults_bit_identical)
{
    double o = 0.0;
    nb_neat_config c, d;
    char msg[256];
    ck_assert_uint_eq(fp_run(7, 120, 25, &o), 0xab597adc81dfd05aULL);
    ck_assert(o == 188.73490314627236);
    ck_assert_uint_eq(fp_run(2024, 150, 12, NULL), 0xe3e31914f4078799ULL);
    /* the new fields' defaults, and a file without them reads as the defaults */
    nb_neat_config_default(&c);
    ck_assert_int_eq(c.compat_form, 0);
    ck_assert_int_eq(c.compat_norm_min_genes, 0);
    ck_assert_int_eq(c.weight_perturb_uniform, 0);
    ck_assert_int_eq(c.allow_recurrent, 1);
    ck_assert_int_eq(c.side_bias, 1);
    ck_assert_int_eq(c.target_species_fixed, 0);
    ck_assert(c.net_steepness == 1.0);
    ck_assert_int_eq(c.net_cycles, 1);
    ck_assert_int_eq(c.mutate_exclusive, 0);
    ck_assert_int_eq(c.add_node_split_bias, 1);
    ck_assert(c.crossover_mutate_prob == 1.0);
    ck_assert_int_eq(c.tie_break_hash, 0);
    ck_assert(c.new_conn_weight_range == -1.0);
    ck_assert(c.crossover_average_prob == 0.0);
    ck_assert_int_eq(c.add_node_prefer_old, 0);
    nb_neat_config_default(&d);
    ck_assert_int_eq(nb_neat_config_from_json("{\"pop_size\":100}", &d, msg, sizeof msg), NB_OK);
    d.pop_size = c.pop_size;
    ck_assert(same_config(&c, &d));
    /* every field in the table: out of range is refused by name */
    c.num_outputs = 1;
    c.compat_form = 2;
    ck_assert_int_eq(nb_neat_config_validate(&c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "compat_form"));
    c.compat_form = 1;
    c.net_steepness = 0.0;
    ck_assert_int_eq(nb_neat_config_validate(&c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "net_steepness"));
    c.net_steepness = 4.9;
    c.net_cycles = 0;
    ck_assert_int_eq(nb_neat_config_validate(&c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "net_cycles"));
    c.net_cycles = 3;
    ck_assert_int_eq(nb_neat_config_validate(&c, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_neat_config_from_json("{\"allow_recurrent\":2}", &d, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "allow_recurrent"));
    /* JSON round trip of the new fields */
    {
        char *s = NULL;
        ck_assert_int_eq(nb_neat_config_to_json(&c, &s, NULL, 0), NB_OK);
        ck_assert_ptr_nonnull(strstr(s, "\"compat_form\""));
        nb_neat_config_default(&d);
        ck_assert_int_eq(nb_neat_config_from_json(s, &d, msg, sizeof msg), NB_OK);
        ck_assert(same_config(&c, &d));
        nb_free(s);
    }
}
END_TEST

/* a genome with connection genes of the given markers and weights (one input, one output; the
 * endpoints do not matter to the distance) */
static nb_genome *conns_genome(const uint32_t *m, const double *w, int n)
{
    nb_genome *g = nb__genome_new(1, 1, 4, n);
    int i;
    ck_assert_ptr_nonnull(g);
    for (i = 0; i < 4; i++) {
        g->nodes[i].marker = (uint32_t)i;
        g->nodes[i].kind = i < 2 ? NB_NODE_BIAS : i == 2 ? NB_NODE_INPUT : NB_NODE_OUTPUT;
        g->nodes[i].born = 0;
    }
    g->num_nodes = 4;
    for (i = 0; i < n; i++) {
        g->conns[i].marker = m[i];
        g->conns[i].from = 0;
        g->conns[i].to = 3;
        g->conns[i].weight = w[i];
        g->conns[i].born = 0;
    }
    g->num_conns = n;
    return g;
}

START_TEST(test_distance_stanley)
{
    /* a: 0 1 2 5; b: 0 1 3 7 8. Matching 0 (|1 - 3| = 2), 1 (|2 - 1.5| = 0.5): W = 1.25.
     * Disjoint (within the other's range): a's 2 and 5, b's 3 -> D = 3. Excess: b's 7, 8 -> E = 2. N = 5. */
    static const uint32_t ma[] = {0, 1, 2, 5}, mb[] = {0, 1, 3, 7, 8};
    static const double wa[] = {1.0, 2.0, 9.0, 9.0}, wb[] = {3.0, 1.5, 9.0, 9.0, 9.0};
    nb_genome *a = conns_genome(ma, wa, 4), *b = conns_genome(mb, wb, 5);
    nb_neat_config c;
    nb_neat_config_default(&c);
    c.num_outputs = 1;
    /* the paper's form: G/N + c W */
    ck_assert(nb_genome_distance(a, b, &c) == 5.0 / 5.0 + 0.5 * 1.25);
    /* Stanley's: c1 E/N + c2 D/N + c3 W, each coefficient where it belongs */
    c.compat_form = 1;
    c.compat_c1 = 1.0;
    c.compat_c2 = 2.0;
    c.compat_c3 = 0.5;
    ck_assert(nb_genome_distance(a, b, &c) == 1.0 * 2.0 / 5.0 + 2.0 * 3.0 / 5.0 + 0.5 * 1.25);
    ck_assert(nb_genome_distance(b, a, &c) == nb_genome_distance(a, b, &c));
    /* N = 1 for genomes below compat_norm_min_genes (5 genes: below 6, not below 5) */
    c.compat_norm_min_genes = 6;
    ck_assert(nb_genome_distance(a, b, &c) == 2.0 + 6.0 + 0.625);
    c.compat_norm_min_genes = 5;
    ck_assert(nb_genome_distance(a, b, &c) == 1.0 * 2.0 / 5.0 + 2.0 * 3.0 / 5.0 + 0.625);
    /* the rule applies to the paper's form too */
    c.compat_form = 0;
    c.compat_norm_min_genes = 20;
    ck_assert(nb_genome_distance(a, b, &c) == 5.0 + 0.5 * 1.25);
    nb_genome_destroy(a);
    nb_genome_destroy(b);
}
END_TEST

START_TEST(test_uniform_perturbation)
{
    /* U(-p, p) has variance p^2 / 3 and never exceeds p; the Gaussian (sigma = p) exceeds it */
    nb_neat_config c;
    nb_genome *g = NULL;
    nb_rng r;
    double s = 0, s2 = 0, mx = 0, p = 2.0;
    int i, k, n = 0, beyond = 0;
    nb_neat_config_default(&c);
    c.num_inputs = 1;
    c.num_outputs = 1;
    c.init_weight_range = 0.0;
    c.weight_replace_prob = 0.0;
    c.weight_perturb_prob = 1.0;
    c.weight_new_gene_factor = 1.0;
    c.weight_max = 1e6;
    c.weight_perturb_uniform = 1;
    c.weight_perturb_power = p;
    nb_rng_seed(&r, 3, 0);
    ck_assert_int_eq(nb_genome_create_minimal(&c, 1, &g, NULL, 0), NB_OK);
    for (i = 0; i < 20000; i++) {
        for (k = 0; k < 3; k++)
            g->conns[k].weight = 0.0;
        nb__mutate_weights(g, &c, &r);
        for (k = 0; k < 3; k++) {
            double w = g->conns[k].weight;
            s += w;
            s2 += w * w;
            if (fabs(w) > mx)
                mx = fabs(w);
            n++;
        }
    }
    ck_assert(fabs(s / n) < 0.03);
    ck_assert(fabs(s2 / n - p * p / 3.0) < 0.04);
    ck_assert(mx <= p && mx > 0.99 * p);
    c.weight_perturb_uniform = 0;
    c.weight_perturb_sigma = p;
    for (i = 0; i < 2000; i++) {
        for (k = 0; k < 3; k++)
            g->conns[k].weight = 0.0;
        nb__mutate_weights(g, &c, &r);
        for (k = 0; k < 3; k++)
            beyond += fabs(g->conns[k].weight) > p;
    }
    ck_assert_int_gt(beyond, 6000 / 5); /* ~32 % of N(0, p^2) lies beyond p */
    nb_genome_destroy(g);
}
END_TEST

/* 1 if the genome's connections form a loop (self-loops included): Kahn's algorithm */
static int has_loop(const nb_genome *g)
{
    int n = nb_genome_num_nodes(g), m = nb_genome_num_conns(g), i, k, done = 0;
    int *indeg = calloc((size_t)n, sizeof *indeg), *queue = malloc((size_t)n * sizeof *queue), qh = 0, qt = 0;
    nb_conn_info c;
    for (k = 0; k < m; k++) {
        nb_genome_conn(g, k, &c, NULL, 0);
        indeg[c.to]++;
    }
    for (i = 0; i < n; i++)
        if (indeg[i] == 0)
            queue[qt++] = i;
    while (qh < qt) {
        int u = queue[qh++];
        done++;
        for (k = 0; k < m; k++) {
            nb_genome_conn(g, k, &c, NULL, 0);
            if (c.from == u && --indeg[c.to] == 0)
                queue[qt++] = c.to;
        }
    }
    free(indeg);
    free(queue);
    return done < n;
}

static nb_pop *grow(nb_neat_config *c, uint64_t seed, int gens)
{
    nb_pop *p = NULL;
    int g, i;
    ck_assert_int_eq(nb_pop_create(c, seed, &p, NULL, 0), NB_OK);
    for (g = 0; g < gens; g++) {
        for (i = 0; i < nb_pop_size(p); i++)
            ck_assert_int_eq(nb_pop_set_fitness(p, i, fp_fitness(nb_pop_genome(p, i)), NULL, 0), NB_OK);
        ck_assert_int_eq(nb_pop_advance(p, NULL, 0), NB_OK);
    }
    return p;
}

START_TEST(test_feed_forward_only)
{
    nb_neat_config c;
    nb_pop *p;
    int i, loops = 0, hidden = 0;
    nb_neat_config_default(&c);
    c.num_inputs = 3;
    c.num_outputs = 2;
    c.pop_size = 60;
    c.add_node_prob = 0.3;
    c.add_conn_prob = 0.6;
    c.self_loop_fraction = 0.3;
    /* the control: with loops allowed, this run makes some */
    p = grow(&c, 11, 20);
    for (i = 0; i < nb_pop_size(p); i++)
        loops += has_loop(nb_pop_genome(p, i));
    ck_assert_int_gt(loops, 0);
    nb_pop_destroy(p);
    c.allow_recurrent = 0;
    p = grow(&c, 11, 20);
    for (i = 0; i < nb_pop_size(p); i++) {
        const nb_genome *g = nb_pop_genome(p, i);
        ck_assert_msg(!has_loop(g), "genome %d has a loop", i);
        ck_assert_int_eq(nb__genome_check(g, NULL, 0), NB_OK);
        hidden += nb_genome_num_nodes(g) - 7;
    }
    ck_assert_int_gt(hidden, 60); /* it did grow */
    nb_pop_destroy(p);
}
END_TEST

START_TEST(test_side_bias_off)
{
    nb_neat_config c;
    nb_genome *g = NULL;
    nb_pop *p, *q = NULL;
    nb_conn_info ci;
    char *s = NULL, *t = NULL, msg[256];
    int i, k;
    nb_neat_config_default(&c);
    c.num_inputs = 3;
    c.num_outputs = 2;
    c.pop_size = 40;
    c.side_bias = 0;
    c.add_conn_prob = 0.8;
    ck_assert_int_eq(nb_genome_create_minimal(&c, 5, &g, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_genome_num_conns(g), 8); /* (1 bias + 3 inputs) x 2 outputs */
    for (k = 0; k < 8; k++) {
        ck_assert_int_eq(nb_genome_conn(g, k, &ci, NULL, 0), NB_OK);
        ck_assert_int_ne(ci.from, 1);
        /* the other markers keep their numbers: o * (2 + ni) + s */
        ck_assert_uint_eq(ci.marker, (uint32_t)((ci.to - 5) * 5 + ci.from));
    }
    ck_assert_int_eq(nb__genome_check(g, NULL, 0), NB_OK);
    nb_genome_destroy(g);
    p = grow(&c, 5, 15);
    for (i = 0; i < nb_pop_size(p); i++)
        for (k = 0; k < nb_genome_num_conns(nb_pop_genome(p, i)); k++) {
            nb_genome_conn(nb_pop_genome(p, i), k, &ci, NULL, 0);
            ck_assert_int_ne(ci.from, 1);
            ck_assert_uint_ge(ci.marker, 0);
        }
    /* a checkpoint of it reads back and writes the same text */
    ck_assert_int_eq(nb_pop_to_json(p, &s, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_pop_from_json(s, &q, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_pop_to_json(q, &t, NULL, 0), NB_OK);
    ck_assert_str_eq(s, t);
    ck_assert_int_eq(nb_pop_config(q)->side_bias, 0);
    nb_free(s);
    nb_free(t);
    nb_pop_destroy(q);
    nb_pop_destroy(p);
}
END_TEST

START_TEST(test_fixed_threshold)
{
    nb_neat_config c;
    nb_pop *p;
    nb_pop_stats st;
    int g, i, moved = 0;
    nb_neat_config_default(&c);
    c.num_inputs = 4;
    c.num_outputs = 2;
    c.pop_size = 80;
    c.add_node_prob = 0.2;
    c.compat_threshold = 0.7;
    for (i = 0; i < 2; i++) {
        c.target_species_fixed = i;
        ck_assert_int_eq(nb_pop_create(&c, 9, &p, NULL, 0), NB_OK);
        for (g = 0; g < 12; g++) {
            int j;
            for (j = 0; j < nb_pop_size(p); j++)
                nb_pop_set_fitness(p, j, fp_fitness(nb_pop_genome(p, j)), NULL, 0);
            ck_assert_int_eq(nb_pop_advance(p, NULL, 0), NB_OK);
            ck_assert_int_eq(nb_pop_stats_get(p, &st, NULL, 0), NB_OK);
            if (i == 1)
                ck_assert(st.compat_threshold == 0.7);
            else
                moved += st.compat_threshold != 0.7;
        }
        nb_pop_destroy(p);
    }
    ck_assert_int_gt(moved, 0); /* the steered control moves */
}
END_TEST

START_TEST(test_mutate_exclusive)
{
    /* one mutation per child: a new node leaves every other weight as it was */
    nb_neat_config c;
    nb_genome *g = NULL, *h = NULL;
    nb_innov_table t;
    nb_rng r;
    int k, same = 0, trial;
    nb_neat_config_default(&c);
    c.num_inputs = 3;
    c.num_outputs = 2;
    c.add_node_prob = 1.0;
    c.weight_mutate_prob = 1.0;
    c.weight_perturb_prob = 1.0;
    memset(&t, 0, sizeof t);
    t.next_node = 7;
    t.next_conn = 10;
    nb_rng_seed(&r, 4, 0);
    ck_assert_int_eq(nb_genome_create_minimal(&c, 2, &g, NULL, 0), NB_OK);
    for (trial = 0; trial < 2; trial++) {
        c.mutate_exclusive = trial;
        ck_assert_int_eq(nb_genome_clone(g, &h, NULL, 0), NB_OK);
        ck_assert_int_eq(nb__genome_mutate(h, &c, &r, &t, 1), 0);
        ck_assert_int_eq(nb_genome_num_nodes(h), 8);
        same = 0;
        for (k = 0; k < nb_genome_num_conns(h); k++) {
            int j = nb__genome_find_conn(g, h->conns[k].marker);
            if (j >= 0)
                same += g->conns[j].weight == h->conns[k].weight;
        }
        if (trial == 1)
            ck_assert_int_eq(same, nb_genome_num_conns(g) - 1); /* all but the split one */
        else
            ck_assert_int_eq(same, 0); /* the control: every weight perturbed */
        nb_genome_destroy(h);
    }
    /* Stanley's add-node never splits a bias connection (when it can find another) */
    c.mutate_exclusive = 1;
    c.add_node_split_bias = 0;
    for (trial = 0; trial < 50; trial++) {
        nb_node_info ni;
        ck_assert_int_eq(nb_genome_clone(g, &h, NULL, 0), NB_OK);
        ck_assert_int_eq(nb__genome_mutate(h, &c, &r, &t, 1), 0);
        ck_assert_int_eq(nb_genome_num_nodes(h), 8);
        for (k = 0; k < nb_genome_num_conns(h); k++)
            if (h->conns[k].to == h->nodes[7].marker) {
                nb_genome_node(h, 7, &ni, NULL, 0);
                ck_assert_uint_gt(h->conns[k].from, 1); /* the new node's input is not a bias */
            }
        nb_genome_destroy(h);
    }
    /* ... and with add_node_prefer_old, in a small genome, mostly one of the oldest: marker 2
     * (input 0 -> output 0) far more often than marker 7 (input 0 -> output 1); uniform: alike */
    for (trial = 0; trial < 2; trial++) {
        int old2 = 0, new7 = 0, i;
        c.add_node_prefer_old = 1 - trial;
        for (i = 0; i < 2000; i++) {
            ck_assert_int_eq(nb_genome_clone(g, &h, NULL, 0), NB_OK);
            nb__innov_clear(&t);
            ck_assert_int_eq(nb__genome_mutate(h, &c, &r, &t, 1), 0);
            old2 += nb__genome_find_conn(h, 2) < 0;
            new7 += nb__genome_find_conn(h, 7) < 0;
            nb_genome_destroy(h);
        }
        if (trial == 0)
            ck_assert_msg(old2 > 3 * new7, "prefer_old: marker 2 split %d times, 7 %d times", old2, new7);
        else
            ck_assert_msg(old2 < 2 * new7 && new7 < 2 * old2, "uniform: marker 2 split %d times, 7 %d times", old2, new7);
    }
    nb__innov_free(&t);
    nb_genome_destroy(g);
}
END_TEST

START_TEST(test_genome_hash)
{
    nb_neat_config c;
    nb_genome *g = NULL, *h = NULL;
    nb_pop *p;
    int i, j, copies = 0, elites = 0;
    uint64_t prev[200];
    nb_neat_config_default(&c);
    c.num_inputs = 2;
    c.num_outputs = 1;
    ck_assert_uint_eq(nb_genome_hash(NULL), 0);
    ck_assert_int_eq(nb_genome_create_minimal(&c, 1, &g, NULL, 0), NB_OK);
    /* the same value in every build and process (recorded) */
    ck_assert_msg(nb_genome_hash(g) == 0xa5d76d5208eda9eeULL, "hash 0x%016" PRIx64, nb_genome_hash(g));
    ck_assert_int_eq(nb_genome_clone(g, &h, NULL, 0), NB_OK);
    ck_assert_uint_eq(nb_genome_hash(g), nb_genome_hash(h));
    h->conns[1].born = 7; /* not part of the network */
    ck_assert_uint_eq(nb_genome_hash(g), nb_genome_hash(h));
    h->conns[1].weight = nextafter(h->conns[1].weight, 2.0); /* one ulp */
    ck_assert_uint_ne(nb_genome_hash(g), nb_genome_hash(h));
    nb_genome_destroy(h);
    ck_assert_int_eq(nb_genome_clone(g, &h, NULL, 0), NB_OK);
    h->conns[2].marker = 9;
    ck_assert_uint_ne(nb_genome_hash(g), nb_genome_hash(h));
    nb_genome_destroy(h);
    nb_genome_destroy(g);
    /* in a run: each species' copied champion is in the next generation under the same hash */
    c.pop_size = 200;
    c.num_inputs = 4;
    c.num_outputs = 2;
    c.add_node_prob = 0.2;
    p = grow(&c, 3, 5);
    for (i = 0; i < 200; i++)
        prev[i] = nb_genome_hash(nb_pop_genome(p, i));
    for (i = 0; i < 200; i++)
        nb_pop_set_fitness(p, i, fp_fitness(nb_pop_genome(p, i)), NULL, 0);
    {
        /* the champions of species of >= elitism_min_size members are elites */
        int ids[200], cnt[200], best[200], ns = 0, s;
        for (i = 0; i < 200; i++) {
            int id = nb_pop_species_of(p, i);
            for (s = 0; s < ns && ids[s] != id; s++)
                ;
            if (s == ns) {
                ids[ns] = id;
                cnt[ns] = 0;
                best[ns++] = i;
            }
            cnt[s]++;
            if (fp_fitness(nb_pop_genome(p, i)) > fp_fitness(nb_pop_genome(p, best[s])))
                best[s] = i;
        }
        ck_assert_int_eq(nb_pop_advance(p, NULL, 0), NB_OK);
        for (s = 0; s < ns; s++) {
            int found = 0;
            if (cnt[s] < c.elitism_min_size)
                continue;
            for (j = 0; j < 200 && !found; j++)
                found = nb_genome_hash(nb_pop_genome(p, j)) == prev[best[s]];
            elites += found;
        }
    }
    for (i = 0; i < 200; i++)
        for (j = 0; j < 200; j++)
            if (nb_genome_hash(nb_pop_genome(p, i)) == prev[j]) {
                copies++;
                break;
            }
    ck_assert_int_gt(elites, 0);
    ck_assert_int_ge(copies, elites);
    ck_assert_int_lt(copies, 200);
    nb_pop_destroy(p);
}
END_TEST

START_TEST(test_stats_champion)
{
    nb_neat_config c;
    nb_pop *p = NULL, *q = NULL;
    nb_pop_stats st;
    char *s = NULL, msg[256];
    int i;
    nb_neat_config_default(&c);
    c.num_inputs = 2;
    c.num_outputs = 1;
    c.pop_size = 30;
    ck_assert_int_eq(nb_pop_create(&c, 1, &p, NULL, 0), NB_OK);
    for (i = 0; i < 30; i++)
        nb_pop_set_fitness(p, i, i == 17 || i == 23 ? 5.0 : 1.0, NULL, 0); /* a tie: the lower index */
    ck_assert_int_eq(nb_pop_advance(p, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_pop_stats_get(p, &st, NULL, 0), NB_OK);
    ck_assert_int_eq(st.champion, 17);
    for (i = 0; i < 30; i++)
        nb_pop_set_fitness(p, i, i == 4 ? 9.0 : 1.0, NULL, 0);
    ck_assert_int_eq(nb_pop_advance(p, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_pop_stats_get(p, &st, NULL, 0), NB_OK);
    ck_assert_int_eq(st.champion, 4);
    ck_assert_int_eq(st.generation, 1);
    /* kept by a checkpoint; -1 from one written before the field */
    ck_assert_int_eq(nb_pop_to_json(p, &s, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_pop_from_json(s, &q, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_pop_stats_get(q, &st, NULL, 0), NB_OK);
    ck_assert_int_eq(st.champion, 4);
    nb_pop_destroy(q);
    {
        char *at = strstr(s, ",\"champion\":4");
        ck_assert_ptr_nonnull(at);
        memmove(at, at + strlen(",\"champion\":4"), strlen(at + strlen(",\"champion\":4")) + 1);
        ck_assert_int_eq(nb_pop_from_json(s, &q, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_pop_stats_get(q, &st, NULL, 0), NB_OK);
        ck_assert_int_eq(st.champion, -1);
        nb_pop_destroy(q);
    }
    nb_free(s);
    nb_pop_destroy(p);
}
END_TEST

START_TEST(test_net_options)
{
    nb_neat_config c;
    nb_genome *g = NULL;
    nb_net *a = NULL, *b = NULL, *m = NULL, *k3 = NULL;
    nb_net_state *sa = NULL, *sb = NULL, *sm = NULL, *s3 = NULL;
    nb_net_options o;
    char msg[256];
    static double mem[4096];
    double in[3] = {0.4, -1.2, 0.7};
    int i, j;
    nb_neat_config_default(&c);
    c.num_inputs = 3;
    c.num_outputs = 2;
    c.init_weight_range = 2.0;
    ck_assert_int_eq(nb_genome_create_minimal(&c, 8, &g, NULL, 0), NB_OK);
    nb_net_options_default(&o);
    ck_assert(o.steepness == 1.0);
    ck_assert_int_eq(o.cycles, 1);
    nb_net_options_from_config(&c, &o);
    ck_assert(o.steepness == 1.0 && o.cycles == 1);
    /* the defaults are nb_net_compile's network, bit for bit */
    ck_assert_int_eq(nb_net_compile(g, &a, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_compile_with(g, &o, &b, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_state_create(a, &sa, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_state_create(b, &sb, NULL, 0), NB_OK);
    for (i = 0; i < 10; i++) {
        nb_net_step(sa, in);
        nb_net_step(sb, in);
        ck_assert_int_eq(memcmp(nb_net_outputs(sa), nb_net_outputs(sb), 2 * sizeof(double)), 0);
    }
    nb_net_state_destroy(sb);
    nb_net_destroy(b);
    /* steepness 4.9: each output is 1 / (1 + e^(-4.9 z)) of its weighted sum */
    o.steepness = 4.9;
    ck_assert_int_eq(nb_net_compile_with(g, &o, &b, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_state_create(b, &sb, NULL, 0), NB_OK);
    nb_net_step(sb, in);
    for (j = 0; j < 2; j++) {
        double z = 0.0;
        nb_conn_info ci;
        for (i = 0; i < nb_genome_num_conns(g); i++) {
            nb_genome_conn(g, i, &ci, NULL, 0);
            if (ci.to == 5 + j)
                z += ci.weight * (ci.from == 0 ? 1.0 : ci.from == 1 ? 1.0 : in[ci.from - 2]);
        }
        ck_assert_double_eq_tol(nb_net_outputs(sb)[j], 1.0 / (1.0 + exp(-4.9 * z)), 1e-14);
    }
    nb_net_options_get(b, &o);
    ck_assert(o.steepness == 4.9 && o.cycles == 1);
    /* three cycles per step are three one-cycle steps, to the bit; compile_into the same */
    o.steepness = 1.0;
    o.cycles = 3;
    ck_assert_int_eq(nb_net_compile_with(g, &o, &k3, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_compile_into_with(g, &o, mem, sizeof mem, &m, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_state_create(k3, &s3, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_state_create(m, &sm, NULL, 0), NB_OK);
    nb_net_state_reset(sa);
    for (i = 0; i < 4; i++) {
        nb_net_step(s3, in);
        nb_net_step(sm, in);
        for (j = 0; j < 3; j++)
            nb_net_step(sa, in);
        ck_assert_int_eq(memcmp(nb_net_activations(sa), nb_net_activations(s3), 7 * sizeof(double)), 0);
        ck_assert_int_eq(memcmp(nb_net_activations(sm), nb_net_activations(s3), 7 * sizeof(double)), 0);
        in[0] = -in[0];
    }
    /* refused, by name */
    nb_net_destroy(b);
    b = NULL;
    o.cycles = 0;
    ck_assert_int_eq(nb_net_compile_with(g, &o, &b, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "cycles"));
    ck_assert_ptr_null(b);
    o.cycles = 1;
    o.steepness = NAN;
    ck_assert_int_eq(nb_net_compile_into_with(g, &o, mem, sizeof mem, &b, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "steepness"));
    nb_net_options_get(NULL, &o);
    ck_assert(o.steepness == 1.0 && o.cycles == 1);
    nb_net_options_default(NULL);
    nb_net_state_destroy(sa);
    nb_net_state_destroy(sb);
    nb_net_state_destroy(s3);
    nb_net_state_destroy(sm);
    nb_net_destroy(a);
    nb_net_destroy(k3);
    nb_net_destroy(m);
    nb_genome_destroy(g);
}
END_TEST

/* Threshold control at population 150 as at 512: the species count reaches the target's band and
 * stays there without swinging across it. Returns how many of generations 20..60 were in the
 * band; *jumps counts consecutive generations on opposite sides outside the band. */
static int species_run(int pop, uint64_t seed, int *jumps, int *maxs)
{
    nb_neat_config c;
    nb_pop *p = NULL;
    int g, in = 0, side = 0;
    nb_neat_config_default(&c);
    c.num_inputs = 6;
    c.num_outputs = 3;
    c.pop_size = pop;
    c.add_node_prob = 0.1;
    c.add_conn_prob = 0.2;
    c.compat_threshold = 0.02; /* far too small: the controller has to find its way */
    *jumps = 0;
    *maxs = 0;
    ck_assert_int_eq(nb_pop_create(&c, seed, &p, NULL, 0), NB_OK);
    for (g = 0; g <= 60; g++) {
        nb_pop_stats st;
        int i, now;
        for (i = 0; i < nb_pop_size(p); i++)
            nb_pop_set_fitness(p, i, fp_fitness(nb_pop_genome(p, i)), NULL, 0);
        ck_assert_int_eq(nb_pop_advance(p, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_pop_stats_get(p, &st, NULL, 0), NB_OK);
        if (g < 20)
            continue;
        now = st.num_species > 12 ? 1 : st.num_species < 8 ? -1 : 0;
        in += now == 0;
        if (now != 0 && side != 0 && now != side)
            (*jumps)++;
        if (now != 0)
            side = now;
        if (st.num_species > *maxs)
            *maxs = st.num_species;
    }
    nb_pop_destroy(p);
    return in;
}

START_TEST(test_controller_pop150)
{
    int pops[2] = {150, 512}, k;
    uint64_t seed;
    for (k = 0; k < 2; k++)
        for (seed = 1; seed <= 3; seed++) {
            int jumps, maxs, in = species_run(pops[k], seed, &jumps, &maxs);
            fprintf(stderr, "controller: population %d seed %d: %d of 41 generations with 8-12 species, %d swings, max %d\n",
                    pops[k], (int)seed, in, jumps, maxs);
            ck_assert_int_ge(in, 37);
            ck_assert_int_eq(jumps, 0);
            ck_assert_int_le(maxs, 15);
        }
}
END_TEST

/* Each Stanley option, set alone, changes the run (it is wired in); set to its default it does not. */
static uint64_t fp_with(const char *json)
{
    nb_neat_config c;
    nb_pop *p;
    uint64_t h;
    char msg[256];
    nb_neat_config_default(&c);
    c.num_inputs = 3;
    c.num_outputs = 2;
    c.pop_size = 60;
    c.add_node_prob = 0.3;
    c.add_conn_prob = 0.4;
    ck_assert_msg(nb_neat_config_from_json(json, &c, msg, sizeof msg) == NB_OK, "%s", msg);
    p = grow(&c, 21, 8);
    h = fp_pop(p);
    nb_pop_destroy(p);
    return h;
}

START_TEST(test_options_wired)
{
    static const char *on[] = {
        "{\"compat_form\":1}", "{\"compat_norm_min_genes\":20}", "{\"weight_perturb_uniform\":1}",
        "{\"allow_recurrent\":0}", "{\"side_bias\":0}", "{\"target_species_fixed\":1}", "{\"mutate_exclusive\":1}",
        "{\"add_node_split_bias\":0}", "{\"crossover_mutate_prob\":0.8}", "{\"tie_break_hash\":1}",
        "{\"new_conn_weight_range\":1.0}", "{\"crossover_average_prob\":0.4}", "{\"add_node_prefer_old\":1}"};
    static const char *defaults = "{\"compat_form\":0,\"compat_norm_min_genes\":0,\"weight_perturb_uniform\":0,"
        "\"allow_recurrent\":1,\"side_bias\":1,\"target_species_fixed\":0,\"mutate_exclusive\":0,\"add_node_split_bias\":1,"
        "\"crossover_mutate_prob\":1.0,\"tie_break_hash\":0,\"new_conn_weight_range\":-1,\"crossover_average_prob\":0,"
        "\"add_node_prefer_old\":0,"
        "\"compat_c1\":3,\"compat_c2\":3,\"compat_c3\":3,\"weight_perturb_power\":9,\"net_steepness\":4.9,\"net_cycles\":5}";
    uint64_t base = fp_with("{}");
    size_t i;
    ck_assert_uint_eq(fp_with(defaults), base); /* the Stanley-only numbers do nothing in the paper's form */
    for (i = 0; i < sizeof on / sizeof on[0]; i++)
        ck_assert_msg(fp_with(on[i]) != base, "%s does not change the run", on[i]);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("neat_forms");
    TCase *tc = tcase_create("forms");
    SRunner *sr;
    int nf;
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, test_defaults_bit_identical);
    tcase_add_test(tc, test_distance_stanley);
    tcase_add_test(tc, test_uniform_perturbation);
    tcase_add_test(tc, test_feed_forward_only);
    tcase_add_test(tc, test_side_bias_off);
    tcase_add_test(tc, test_fixed_threshold);
    tcase_add_test(tc, test_mutate_exclusive);
    tcase_add_test(tc, test_genome_hash);
    tcase_add_test(tc, test_stats_champion);
    tcase_add_test(tc, test_net_options);
    tcase_add_test(tc, test_controller_pop150);
    tcase_add_test(tc, test_options_wired);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf == 0 ? 0 : 1;
}
