/* NEAT core: config, genomes, distance, mutations, crossover, population, determinism,
 * speciation control, out-of-memory. */
#include <check.h>
#include <stdio.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "neatbiped/io.h"
#include "neatbiped/neat.h"
#include "support/alloc_count.h"
#include "../lib/neat/neat_internal.h"

static nb_neat_config cfg_io(int ni, int no, int pop)
{
    nb_neat_config c;
    nb_neat_config_default(&c);
    c.num_inputs = ni;
    c.num_outputs = no;
    c.pop_size = pop;
    return c;
}

/* synthetic fitness depending only on the genome: rewards structure and positive weights */
static double synth_fitness(const nb_genome *g)
{
    double f = 1.0;
    int i;
    for (i = 0; i < nb_genome_num_conns(g); i++) {
        nb_conn_info c;
        nb_genome_conn(g, i, &c, NULL, 0);
        f += 1.0 / (1.0 + exp(-c.weight));
    }
    return f;
}

static char *pop_json(const nb_pop *p)
{
    char *s = NULL;
    ck_assert_int_eq(nb_pop_to_json(p, &s, NULL, 0), NB_OK);
    return s;
}

START_TEST(test_config_default_and_validate)
{
    nb_neat_config c;
    char msg[256];
    nb_neat_config_default(&c);
    ck_assert_int_eq(c.pop_size, 512);
    ck_assert_int_eq(c.target_species, 10);
    ck_assert(c.compat_k == 1.0);
    ck_assert(c.new_species_bonus == 0.2);
    ck_assert(c.weight_replace_range == 0.1);
    ck_assert(fabs(c.weight_perturb_sigma * c.weight_perturb_sigma - 0.1) < 1e-15);
    /* outputs must be set by the host */
    ck_assert_int_eq(nb_neat_config_validate(&c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "num_outputs"));
    c.num_outputs = 1;
    ck_assert_int_eq(nb_neat_config_validate(&c, msg, sizeof msg), NB_OK);
    c.add_node_prob = 1.5;
    ck_assert_int_eq(nb_neat_config_validate(&c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "add_node_prob"));
    ck_assert_ptr_nonnull(strstr(msg, "1.5"));
    c.add_node_prob = NAN;
    ck_assert_int_eq(nb_neat_config_validate(&c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_neat_config_validate(NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    /* a minimal genome whose connection count would overflow: refused before anything is built */
    nb_neat_config_default(&c);
    c.num_inputs = 47000;
    c.num_outputs = 47000;
    ck_assert_int_eq(nb_neat_config_validate(&c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "connections in a minimal genome"));
    {
        nb_genome *g = NULL;
        ck_assert_int_eq(nb_genome_create_minimal(&c, 1, &g, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_ptr_null(g);
    }
    c.num_inputs = 100000;
    c.num_outputs = 99;   /* 100002 x 99 < 1e7: allowed */
    ck_assert_int_eq(nb_neat_config_validate(&c, msg, sizeof msg), NB_OK);
}
END_TEST

START_TEST(test_minimal_genome)
{
    nb_neat_config c = cfg_io(3, 2, 10);
    nb_genome *g = NULL, *h = NULL;
    nb_node_info n;
    nb_conn_info ci;
    int i;
    c.init_weight_range = 0.5;
    ck_assert_int_eq(nb_genome_create_minimal(&c, 7, &g, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_genome_num_nodes(g), 7);
    ck_assert_int_eq(nb_genome_num_conns(g), 10); /* (2 biases + 3 inputs) x 2 outputs */
    ck_assert_int_eq(nb_genome_num_inputs(g), 3);
    ck_assert_int_eq(nb_genome_num_outputs(g), 2);
    for (i = 0; i < 7; i++) {
        ck_assert_int_eq(nb_genome_node(g, i, &n, NULL, 0), NB_OK);
        ck_assert_uint_eq(n.marker, (unsigned)i);
        ck_assert_int_eq(n.kind, i < 2 ? NB_NODE_BIAS : i < 5 ? NB_NODE_INPUT : NB_NODE_OUTPUT);
    }
    for (i = 0; i < 10; i++) {
        ck_assert_int_eq(nb_genome_conn(g, i, &ci, NULL, 0), NB_OK);
        ck_assert_uint_eq(ci.marker, (unsigned)i);
        ck_assert_int_eq(ci.from, i % 5);
        ck_assert_int_eq(ci.to, 5 + i / 5);
        ck_assert(fabs(ci.weight) <= 0.5);
        ck_assert_int_eq(ci.born, 0);
    }
    ck_assert_int_eq(nb_genome_node(g, 7, &n, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_genome_conn(g, -1, &ci, NULL, 0), NB_ERR_INVALID_ARG);
    /* same seed, same weights; clone is equal */
    ck_assert_int_eq(nb_genome_create_minimal(&c, 7, &h, NULL, 0), NB_OK);
    ck_assert(nb_genome_distance(g, h, &c) == 0.0);
    nb_genome_destroy(h);
    ck_assert_int_eq(nb_genome_clone(g, &h, NULL, 0), NB_OK);
    ck_assert(nb_genome_distance(g, h, &c) == 0.0);
    nb_genome_destroy(h);
    nb_genome_destroy(g);
    nb_genome_destroy(NULL);
}
END_TEST

static nb_genome *from_json(const char *j)
{
    nb_genome *g = NULL;
    char msg[256];
    nb_status s = nb_genome_from_json(j, &g, msg, sizeof msg);
    ck_assert_msg(s == NB_OK, "%s", msg);
    return g;
}

#define HDR "{\"schema\":\"neatbiped.genome\",\"version\":1,\"num_inputs\":1,\"num_outputs\":1,"
#define NODES3 "\"nodes\":[{\"marker\":0,\"kind\":\"bias\",\"born\":0},{\"marker\":1,\"kind\":\"bias\",\"born\":0}," \
               "{\"marker\":2,\"kind\":\"input\",\"born\":0},{\"marker\":3,\"kind\":\"output\",\"born\":0}"

START_TEST(test_distance_exact)
{
    nb_neat_config c = cfg_io(1, 1, 10);
    /* a: conns 0 (w 1), 1 (w 2), 2 (w 0.5); b: conns 0 (w 1.5), 1 (w 2), 5 (w 3), 6 (w 1) */
    nb_genome *a = from_json(HDR NODES3 "],\"conns\":["
                             "{\"marker\":0,\"from\":0,\"to\":3,\"weight\":1,\"born\":0},"
                             "{\"marker\":1,\"from\":1,\"to\":3,\"weight\":2,\"born\":0},"
                             "{\"marker\":2,\"from\":2,\"to\":3,\"weight\":0.5,\"born\":0}]}");
    nb_genome *b = from_json(HDR NODES3 ",{\"marker\":9,\"kind\":\"hidden\",\"born\":3}],\"conns\":["
                             "{\"marker\":0,\"from\":0,\"to\":3,\"weight\":1.5,\"born\":0},"
                             "{\"marker\":1,\"from\":1,\"to\":3,\"weight\":2,\"born\":0},"
                             "{\"marker\":5,\"from\":2,\"to\":9,\"weight\":3,\"born\":3},"
                             "{\"marker\":6,\"from\":9,\"to\":3,\"weight\":1,\"born\":3}]}");
    /* G = 3 (marker 2 in a; 5, 6 in b), N = 4, W = (0.5 + 0) / 2 = 0.25 */
    c.compat_c = 0.4;
    c.compat_k = 1.0;
    ck_assert(fabs(nb_genome_distance(a, b, &c) - (3.0 / 4.0 + 0.4 * 0.25)) < 1e-15);
    ck_assert(nb_genome_distance(a, b, &c) == nb_genome_distance(b, a, &c));
    c.compat_k = 0.0;
    ck_assert(fabs(nb_genome_distance(a, b, &c) - (3.0 + 0.1)) < 1e-15);
    c.compat_k = 2.0;
    ck_assert(fabs(nb_genome_distance(a, b, &c) - (3.0 / 16.0 + 0.1)) < 1e-15);
    ck_assert(isnan(nb_genome_distance(a, NULL, &c)));
    nb_genome_destroy(a);
    nb_genome_destroy(b);
}
END_TEST

START_TEST(test_add_node_same_markers_same_generation)
{
    nb_neat_config c = cfg_io(1, 1, 10);
    nb_genome *g = NULL, *h = NULL, *k = NULL;
    nb_innov_table t;
    nb_rng r1, r2;
    int i;
    nb_conn_info ci;
    ck_assert_int_eq(nb_genome_create_minimal(&c, 1, &g, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_genome_clone(g, &h, NULL, 0), NB_OK);
    memset(&t, 0, sizeof t);
    t.next_node = 4;
    t.next_conn = 3;
    /* the same stream: both split the same connection -> same node and connection markers */
    nb_rng_seed(&r1, 5, 0);
    r2 = r1;
    ck_assert_int_eq(nb__mutate_add_node(g, &r1, &t, 1), 0);
    ck_assert_int_eq(nb__mutate_add_node(h, &r2, &t, 1), 0);
    ck_assert_int_eq(nb_genome_num_nodes(g), 5);
    ck_assert_int_eq(nb_genome_num_conns(g), 4); /* 3 - 1 + 2 */
    ck_assert_uint_eq(t.next_node, 5);
    ck_assert_uint_eq(t.next_conn, 5);
    ck_assert(nb_genome_distance(g, h, &c) == 0.0);
    ck_assert_int_eq(nb_genome_conn(g, 2, &ci, NULL, 0), NB_OK);
    ck_assert_uint_eq(ci.marker, 3);
    ck_assert(ci.weight == 1.0); /* in-weight 1 */
    ck_assert_int_eq(ci.to, 4);
    ck_assert_int_eq(ci.born, 1);
    /* a new generation: the same split gets new markers */
    nb__innov_clear(&t);
    ck_assert_int_eq(nb_genome_create_minimal(&c, 1, &k, NULL, 0), NB_OK);
    nb_rng_seed(&r1, 5, 0);
    ck_assert_int_eq(nb__mutate_add_node(k, &r1, &t, 2), 0);
    ck_assert_int_eq(nb_genome_node(k, 4, &(nb_node_info){0}, NULL, 0), NB_OK);
    {
        nb_node_info ni;
        nb_genome_node(k, 4, &ni, NULL, 0);
        ck_assert_uint_eq(ni.marker, 5);
        ck_assert_int_eq(ni.kind, NB_NODE_HIDDEN);
        ck_assert_int_eq(ni.born, 2);
    }
    for (i = 0; i < nb_genome_num_conns(k); i++) {
        nb_genome_conn(k, i, &ci, NULL, 0);
        ck_assert(ci.marker != 3 && ci.marker != 4);
    }
    /* the old weight moved to the out-connection */
    ck_assert_int_eq(nb__genome_check(g, NULL, 0), NB_OK);
    nb__innov_free(&t);
    nb_genome_destroy(g);
    nb_genome_destroy(h);
    nb_genome_destroy(k);
}
END_TEST

START_TEST(test_add_conn_same_pair_same_marker)
{
    nb_neat_config c = cfg_io(1, 1, 10);
    nb_genome *g = NULL, *h = NULL;
    nb_innov_table t;
    nb_rng r, r2;
    int i, added = 0;
    ck_assert_int_eq(nb_genome_create_minimal(&c, 1, &g, NULL, 0), NB_OK);
    memset(&t, 0, sizeof t);
    t.next_node = 4;
    t.next_conn = 3;
    nb_rng_seed(&r, 9, 0);
    ck_assert_int_eq(nb__mutate_add_node(g, &r, &t, 1), 0);
    ck_assert_int_eq(nb_genome_clone(g, &h, NULL, 0), NB_OK);
    /* the minimal genome + one node: add connections until one succeeds, twice from the same state */
    for (i = 0; i < 50 && !added; i++) {
        int before = nb_genome_num_conns(g);
        r2 = r;
        ck_assert_int_eq(nb__mutate_add_conn(g, &c, &r, &t, 1), 0);
        ck_assert_int_eq(nb__mutate_add_conn(h, &c, &r2, &t, 1), 0);
        added = nb_genome_num_conns(g) > before;
    }
    ck_assert(added);
    ck_assert_int_eq(nb_genome_num_conns(g), nb_genome_num_conns(h));
    for (i = 0; i < nb_genome_num_conns(g); i++) {
        nb_conn_info a, b;
        nb_genome_conn(g, i, &a, NULL, 0);
        nb_genome_conn(h, i, &b, NULL, 0);
        ck_assert_uint_eq(a.marker, b.marker);
        ck_assert_int_eq(a.from, b.from);
        ck_assert_int_eq(a.to, b.to);
        ck_assert_int_ge(a.to, 3); /* never into a bias or input */
    }
    ck_assert_int_eq(nb__genome_check(g, NULL, 0), NB_OK);
    nb__innov_free(&t);
    nb_genome_destroy(g);
    nb_genome_destroy(h);
}
END_TEST

START_TEST(test_remove_conn_prunes_orphans)
{
    /* in -> h (marker 4) -> out; removing either connection of h leaves h with one; removing
     * both prunes h */
    nb_genome *g = from_json(HDR NODES3 ",{\"marker\":4,\"kind\":\"hidden\",\"born\":1}],\"conns\":["
                             "{\"marker\":0,\"from\":0,\"to\":3,\"weight\":1,\"born\":0},"
                             "{\"marker\":7,\"from\":2,\"to\":4,\"weight\":1,\"born\":1},"
                             "{\"marker\":8,\"from\":4,\"to\":3,\"weight\":1,\"born\":1}]}");
    nb_rng r;
    int tries = 0;
    nb_rng_seed(&r, 3, 0);
    while (nb_genome_num_nodes(g) == 5 && tries++ < 100) {
        nb_genome *h = NULL;
        ck_assert_int_eq(nb_genome_clone(g, &h, NULL, 0), NB_OK);
        nb__mutate_remove_conn(h, &r);
        if (nb_genome_num_conns(h) == 2 && nb__genome_find_conn(h, 0) >= 0) {
            /* one of h's edges went: h still has one connection, stays */
            ck_assert_int_eq(nb_genome_num_nodes(h), 5);
            nb__mutate_remove_conn(h, &r);
            if (nb__genome_find_conn(h, 0) >= 0) {
                ck_assert_int_eq(nb_genome_num_conns(h), 1);
                ck_assert_int_eq(nb_genome_num_nodes(h), 4); /* orphan pruned */
                ck_assert_int_eq(nb__genome_check(h, NULL, 0), NB_OK);
                nb_genome_destroy(h);
                break;
            }
        }
        nb_genome_destroy(h);
    }
    ck_assert_int_lt(tries, 100);
    /* a genome keeps at least one connection; fixed neurons are never pruned */
    {
        nb_genome *m = from_json(HDR NODES3 "],\"conns\":[{\"marker\":0,\"from\":0,\"to\":3,\"weight\":1,\"born\":0}]}");
        nb__mutate_remove_conn(m, &r);
        ck_assert_int_eq(nb_genome_num_conns(m), 1);
        ck_assert_int_eq(nb_genome_num_nodes(m), 4);
        nb_genome_destroy(m);
    }
    nb_genome_destroy(g);
}
END_TEST

START_TEST(test_crossover_by_markers)
{
    nb_genome *a = from_json(HDR NODES3 "],\"conns\":["
                             "{\"marker\":0,\"from\":0,\"to\":3,\"weight\":1,\"born\":0},"
                             "{\"marker\":1,\"from\":1,\"to\":3,\"weight\":2,\"born\":0},"
                             "{\"marker\":2,\"from\":2,\"to\":3,\"weight\":3,\"born\":0}]}");
    nb_genome *b = from_json(HDR NODES3 ",{\"marker\":9,\"kind\":\"hidden\",\"born\":3}],\"conns\":["
                             "{\"marker\":0,\"from\":0,\"to\":3,\"weight\":10,\"born\":0},"
                             "{\"marker\":1,\"from\":1,\"to\":3,\"weight\":20,\"born\":0},"
                             "{\"marker\":5,\"from\":2,\"to\":9,\"weight\":30,\"born\":3},"
                             "{\"marker\":6,\"from\":9,\"to\":3,\"weight\":40,\"born\":3}]}");
    nb_rng r;
    int i, from_b[2] = {0, 0};
    nb_rng_seed(&r, 11, 0);
    for (i = 0; i < 200; i++) {
        nb_genome *c = nb__crossover(a, b, &r);
        nb_conn_info ci;
        int k;
        ck_assert_ptr_nonnull(c);
        /* structure of the fitter parent a: markers 0, 1, 2; marker 2 (disjoint) always a's */
        ck_assert_int_eq(nb_genome_num_conns(c), 3);
        ck_assert_int_eq(nb_genome_num_nodes(c), 4);
        for (k = 0; k < 2; k++) {
            nb_genome_conn(c, k, &ci, NULL, 0);
            ck_assert(ci.weight == (k + 1) * 1.0 || ci.weight == (k + 1) * 10.0);
            from_b[k] += ci.weight > 5;
        }
        nb_genome_conn(c, 2, &ci, NULL, 0);
        ck_assert(ci.weight == 3.0);
        nb_genome_destroy(c);
    }
    /* matching genes come from either parent at random (~100 of 200 each) */
    ck_assert_int_gt(from_b[0], 70);
    ck_assert_int_lt(from_b[0], 130);
    ck_assert_int_gt(from_b[1], 70);
    ck_assert_int_lt(from_b[1], 130);
    nb_genome_destroy(a);
    nb_genome_destroy(b);
}
END_TEST

START_TEST(test_weight_mutation_distribution)
{
    /* perturbation N(0, 0.1): with replace 0 and perturb 1 the variance of the change is 0.1 */
    nb_neat_config c = cfg_io(1, 1, 10);
    nb_genome *g = NULL;
    nb_rng r;
    double s = 0, s2 = 0;
    int i, k, n = 0, replaced_new = 0, replaced_old = 0;
    c.init_weight_range = 0.0;
    c.weight_replace_prob = 0.0;
    c.weight_perturb_prob = 1.0;
    c.weight_max = 1e6;
    nb_rng_seed(&r, 1, 0);
    ck_assert_int_eq(nb_genome_create_minimal(&c, 1, &g, NULL, 0), NB_OK);
    for (i = 0; i < 20000; i++) {
        for (k = 0; k < 3; k++)
            g->conns[k].weight = 0.0;
        nb__mutate_weights(g, &c, &r);
        for (k = 0; k < 3; k++) {
            s += g->conns[k].weight;
            s2 += g->conns[k].weight * g->conns[k].weight;
            n++;
        }
    }
    ck_assert(fabs(s / n) < 0.01);
    ck_assert(fabs(s2 / n - 0.1) < 0.004);
    /* replacement only: values in (-0.1, 0.1); the newest gene (last by marker) replaced ~2x as often */
    c.weight_replace_prob = 0.1;
    c.weight_perturb_prob = 0.0;
    for (i = 0; i < 20000; i++) {
        for (k = 0; k < 3; k++)
            g->conns[k].weight = 5.0;
        nb__mutate_weights(g, &c, &r);
        for (k = 0; k < 3; k++)
            if (g->conns[k].weight != 5.0) {
                ck_assert(fabs(g->conns[k].weight) < 0.1);
                if (k == 2)
                    replaced_new++;
                else if (k == 0)
                    replaced_old++;
            }
    }
    ck_assert(replaced_new > 1.7 * replaced_old && replaced_new < 2.3 * replaced_old);
    nb_genome_destroy(g);
}
END_TEST

static void run_gens(nb_pop *p, int gens, int reverse)
{
    int gi, i, n = nb_pop_size(p);
    for (gi = 0; gi < gens; gi++) {
        for (i = 0; i < n; i++) {
            int k = reverse ? n - 1 - i : i;
            ck_assert_int_eq(nb_pop_set_fitness(p, k, synth_fitness(nb_pop_genome(p, k)), NULL, 0), NB_OK);
        }
        ck_assert_int_eq(nb_pop_advance(p, NULL, 0), NB_OK);
    }
}

START_TEST(test_pop_basic)
{
    nb_neat_config c = cfg_io(3, 2, 64);
    nb_pop *p = NULL;
    nb_pop_stats st;
    char msg[256];
    double bf;
    int i;
    ck_assert_int_eq(nb_pop_create(&c, 42, &p, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_pop_size(p), 64);
    ck_assert_int_eq(nb_pop_generation(p), 0);
    ck_assert_ptr_null(nb_pop_best(p, &bf));
    ck_assert_int_eq(nb_pop_stats_get(p, &st, NULL, 0), NB_ERR_STATE);
    ck_assert_ptr_null(nb_pop_genome(p, 64));
    for (i = 0; i < 64; i++)
        ck_assert_int_ge(nb_pop_species_of(p, i), 0);
    ck_assert_int_eq(nb_pop_species_of(p, 64), -1);
    /* advancing before every fitness is in is refused and changes nothing */
    ck_assert_int_eq(nb_pop_set_fitness(p, 0, 1.0, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_pop_advance(p, msg, sizeof msg), NB_ERR_STATE);
    ck_assert_ptr_nonnull(strstr(msg, "individual 1"));
    ck_assert_int_eq(nb_pop_set_fitness(p, 1, -1.0, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_pop_set_fitness(p, 1, NAN, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_pop_set_fitness(p, 64, 1.0, NULL, 0), NB_ERR_INVALID_ARG);
    run_gens(p, 3, 0);
    ck_assert_int_eq(nb_pop_generation(p), 3);
    ck_assert_int_eq(nb_pop_stats_get(p, &st, NULL, 0), NB_OK);
    ck_assert_int_eq(st.generation, 2);
    ck_assert_ptr_nonnull(nb_pop_best(p, &bf));
    ck_assert(bf >= st.best_fitness);
    ck_assert(synth_fitness(nb_pop_best(p, NULL)) == bf);
    ck_assert(st.mean_fitness <= st.best_fitness);
    ck_assert_int_ge(st.num_species, 1);
    ck_assert_int_eq(nb_pop_config(p)->pop_size, 64);
    nb_pop_destroy(p);
    /* bad config: no population, a message naming the field */
    c.pop_size = 1;
    p = (nb_pop *)&c; /* must be overwritten with NULL */
    ck_assert_int_eq(nb_pop_create(&c, 1, &p, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(p);
    ck_assert_ptr_nonnull(strstr(msg, "pop_size"));
    nb_pop_destroy(NULL);
}
END_TEST

START_TEST(test_pop_deterministic_any_order)
{
    nb_neat_config c = cfg_io(3, 2, 100);
    nb_pop *a = NULL, *b = NULL, *d = NULL;
    char *ja, *jb, *jd;
    c.add_node_prob = 0.2;
    c.add_conn_prob = 0.3;
    ck_assert_int_eq(nb_pop_create(&c, 5, &a, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_pop_create(&c, 5, &b, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_pop_create(&c, 6, &d, NULL, 0), NB_OK);
    run_gens(a, 15, 0);
    run_gens(b, 15, 1); /* fitnesses reported in reverse order */
    run_gens(d, 15, 0);
    ja = pop_json(a);
    jb = pop_json(b);
    jd = pop_json(d);
    ck_assert_str_eq(ja, jb);
    ck_assert_str_ne(ja, jd); /* another seed, another run */
    nb_free(ja);
    nb_free(jb);
    nb_free(jd);
    nb_pop_destroy(a);
    nb_pop_destroy(b);
    nb_pop_destroy(d);
}
END_TEST

/* A population from a genome of one's own: individual 0 is the genome, the others its weight-mutated
 * copies (same structure, other weights); markers of later innovations stay above the genome's; the
 * same seed gives the same run; a genome of the wrong shape is refused with a message, no population. */
START_TEST(test_pop_from_genome)
{
    nb_neat_config c = cfg_io(3, 2, 40), other = cfg_io(4, 2, 40);
    nb_pop *p = NULL, *q = NULL, *r = NULL;
    nb_genome *g = NULL;
    char msg[256], *jp, *jq;
    uint32_t top_node = 0, top_conn = 0;
    int i, k, changed = 0;
    c.add_node_prob = 0.3;
    c.add_conn_prob = 0.3;
    /* a genome with structure of its own: grown in a population, so it has hidden neurons */
    ck_assert_int_eq(nb_pop_create(&c, 3, &r, NULL, 0), NB_OK);
    run_gens(r, 8, 0);
    ck_assert_int_eq(nb_genome_clone(nb_pop_best(r, NULL), &g, NULL, 0), NB_OK);
    nb_pop_destroy(r);
    r = NULL;
    ck_assert_int_gt(nb_genome_num_nodes(g), nb__num_fixed(3, 2));
    for (i = 0; i < nb_genome_num_nodes(g); i++) {
        nb_node_info n;
        nb_genome_node(g, i, &n, NULL, 0);
        if (n.marker > top_node) top_node = n.marker;
    }
    for (i = 0; i < nb_genome_num_conns(g); i++) {
        nb_conn_info ci;
        nb_genome_conn(g, i, &ci, NULL, 0);
        if (ci.marker > top_conn) top_conn = ci.marker;
    }
    c.weight_perturb_prob = 0.5;
    ck_assert_int_eq(nb_pop_create_from_genome(&c, 11, g, &p, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_pop_size(p), 40);
    ck_assert_int_eq(nb_pop_generation(p), 0);
    ck_assert_uint_eq(nb_genome_hash(nb_pop_genome(p, 0)), nb_genome_hash(g));
    for (i = 1; i < 40; i++) {
        const nb_genome *h = nb_pop_genome(p, i);
        ck_assert_int_eq(nb_genome_num_nodes(h), nb_genome_num_nodes(g));
        ck_assert_int_eq(nb_genome_num_conns(h), nb_genome_num_conns(g));
        for (k = 0; k < nb_genome_num_conns(h); k++) {
            nb_conn_info a, b;
            nb_genome_conn(h, k, &a, NULL, 0);
            nb_genome_conn(g, k, &b, NULL, 0);
            ck_assert_uint_eq(a.marker, b.marker);
            changed += a.weight != b.weight;
        }
        ck_assert_uint_ne(nb_genome_hash(h), nb_genome_hash(g));
        ck_assert_int_ge(nb_pop_species_of(p, i), 0);
    }
    ck_assert_int_gt(changed, 39 * nb_genome_num_conns(g) / 4);   /* about half the weights of each copy */
    ck_assert_int_eq(nb_pop_create_from_genome(&c, 11, g, &q, NULL, 0), NB_OK);
    run_gens(p, 6, 0);
    run_gens(q, 6, 1);
    jp = pop_json(p);
    jq = pop_json(q);
    ck_assert_str_eq(jp, jq);
    nb_free(jp);
    nb_free(jq);
    /* every innovation made since (a gene the genome does not have) has a marker above the genome's */
    for (i = 0; i < nb_pop_size(p); i++) {
        const nb_genome *h = nb_pop_genome(p, i);
        for (k = 0; k < nb_genome_num_nodes(h); k++) {
            nb_node_info n;
            nb_genome_node(h, k, &n, NULL, 0);
            if (nb__genome_find_node(g, n.marker) < 0) ck_assert_uint_gt(n.marker, top_node);
        }
        for (k = 0; k < nb_genome_num_conns(h); k++) {
            nb_conn_info ci;
            nb_genome_conn(h, k, &ci, NULL, 0);
            if (nb__genome_find_conn(g, ci.marker) < 0) ck_assert_uint_gt(ci.marker, top_conn);
        }
    }
    nb_pop_destroy(p);
    nb_pop_destroy(q);
    /* the wrong shape, no genome, a bad config: refused, *out NULL */
    p = (nb_pop *)&c;
    ck_assert_int_eq(nb_pop_create_from_genome(&other, 1, g, &p, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(p);
    ck_assert_ptr_nonnull(strstr(msg, "3 inputs"));
    ck_assert_ptr_nonnull(strstr(msg, "neat.num_inputs"));
    ck_assert_int_eq(nb_pop_create_from_genome(&c, 1, NULL, &p, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(p);
    c.pop_size = 1;
    ck_assert_int_eq(nb_pop_create_from_genome(&c, 1, g, &p, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "pop_size"));
    ck_assert_int_eq(nb_pop_create_from_genome(&c, 1, g, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    nb_genome_destroy(g);
    {   /* markers that leave too little room above them (the loader takes any 32-bit marker): refused, not wrapped */
        nb_neat_config m = cfg_io(3, 2, 10);
        nb_genome *h = NULL, *big = NULL;
        char *js = NULL, *at, text[8192];
        ck_assert_int_eq(nb_genome_create_minimal(&m, 1, &h, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_genome_to_json(h, &js, NULL, 0), NB_OK);
        at = strstr(js, "\"marker\":9,");   /* the last connection's: o * (2 + ni) + s = 1 * 5 + 4 */
        ck_assert_ptr_nonnull(at);
        snprintf(text, sizeof text, "%.*s\"marker\":2147483648,%s", (int)(at - js), js, at + strlen("\"marker\":9,"));
        ck_assert_msg(nb_genome_from_json(text, &big, msg, sizeof msg) == NB_OK, "%s", msg);
        p = (nb_pop *)&m;
        ck_assert_int_eq(nb_pop_create_from_genome(&m, 1, big, &p, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_ptr_null(p);
        ck_assert_ptr_nonnull(strstr(msg, "connection marker 2147483648 leaves too little room"));
        nb_genome_destroy(big);
        big = NULL;
        snprintf(text, sizeof text, "%.*s\"marker\":2147483647,%s", (int)(at - js), js, at + strlen("\"marker\":9,"));
        ck_assert_msg(nb_genome_from_json(text, &big, msg, sizeof msg) == NB_OK, "%s", msg);
        ck_assert_int_eq(nb_pop_create_from_genome(&m, 1, big, &p, msg, sizeof msg), NB_OK);   /* the highest taken */
        run_gens(p, 3, 0);   /* its innovations numbered from 2^31 on */
        nb_pop_destroy(p);
        nb_genome_destroy(big);
        nb_genome_destroy(h);
        nb_free(js);
    }
}
END_TEST

START_TEST(test_species_converge_to_target)
{
    /* population 512, target 10, starting from a threshold far too small: the count must be
     * within [7, 13] for most generations 20..60 */
    nb_neat_config c = cfg_io(6, 3, 512);
    nb_pop *p = NULL;
    int g, in = 0, total = 0, maxs = 0;
    c.add_node_prob = 0.1;
    c.add_conn_prob = 0.2;
    c.compat_threshold = 0.02;
    ck_assert_int_eq(nb_pop_create(&c, 2024, &p, NULL, 0), NB_OK);
    for (g = 0; g <= 60; g++) {
        nb_pop_stats st;
        run_gens(p, 1, 0);
        ck_assert_int_eq(nb_pop_stats_get(p, &st, NULL, 0), NB_OK);
        if (g >= 20) {
            total++;
            in += st.num_species >= 7 && st.num_species <= 13;
            if (st.num_species > maxs)
                maxs = st.num_species;
        }
    }
    ck_assert_msg(in >= (total * 9) / 10, "species in [7,13] in only %d of %d generations", in, total);
    ck_assert_int_le(maxs, 20);
    nb_pop_destroy(p);
}
END_TEST

START_TEST(test_new_species_bonus_and_stagnation_fields)
{
    /* after a few generations genes carry their birth generation */
    nb_neat_config c = cfg_io(2, 1, 50);
    nb_pop *p = NULL;
    int i, k, newer = 0;
    c.add_node_prob = 0.5;
    ck_assert_int_eq(nb_pop_create(&c, 3, &p, NULL, 0), NB_OK);
    run_gens(p, 4, 0);
    for (i = 0; i < nb_pop_size(p); i++) {
        const nb_genome *g = nb_pop_genome(p, i);
        for (k = 0; k < nb_genome_num_nodes(g); k++) {
            nb_node_info n;
            nb_genome_node(g, k, &n, NULL, 0);
            if (n.kind == NB_NODE_HIDDEN) {
                ck_assert_int_ge(n.born, 1);
                ck_assert_int_le(n.born, 4);
                newer++;
            } else
                ck_assert_int_eq(n.born, 0);
        }
    }
    ck_assert_int_gt(newer, 0);
    nb_pop_destroy(p);
}
END_TEST

/* The 20 % new-species bonus, alone: a species younger than new_species_bonus_gens gets 1.2x its
 * mean fitness as its share, and so 1.2x the children of an old species of equal fitness. */
START_TEST(test_new_species_bonus_share)
{
    nb_neat_config c;
    double share[3], rem[3];
    int cnt[3] = {40, 40, 30}, kids[3];
    nb_neat_config_default(&c);
    ck_assert_double_eq(c.new_species_bonus, 0.2);
    ck_assert_int_eq(c.new_species_bonus_gens, 5);
    ck_assert_double_eq_tol(nb__species_share(&c, 0, 2.0, 0), 2.4, 1e-15);
    ck_assert_double_eq_tol(nb__species_share(&c, 4, 2.0, 0), 2.4, 1e-15);
    ck_assert_double_eq(nb__species_share(&c, 5, 2.0, 0), 2.0);   /* "first few" = 5 generations */
    ck_assert_double_eq(nb__species_share(&c, 0, 2.0, 1), 0.0);   /* starved: no bonus rescues it */
    /* a new and an old species, equal fitness: children 1.2 : 1 */
    share[0] = nb__species_share(&c, 1, 3.0, 0);
    share[1] = nb__species_share(&c, 9, 3.0, 0);
    nb__offspring_counts(110, 2, share, cnt, kids, rem);
    ck_assert_int_eq(kids[0], 60);
    ck_assert_int_eq(kids[1], 50);
    /* the bonus is a config value: 0 turns it off */
    c.new_species_bonus = 0.0;
    share[0] = nb__species_share(&c, 1, 3.0, 0);
    nb__offspring_counts(110, 2, share, cnt, kids, rem);
    ck_assert_int_eq(kids[0], 55);
    ck_assert_int_eq(kids[1], 55);
    /* largest remainder: every child placed, none to a starved species; all shares 0 -> sizes */
    share[0] = 1.0; share[1] = 0.0; share[2] = 2.0;
    nb__offspring_counts(100, 3, share, cnt, kids, rem);
    ck_assert_int_eq(kids[0] + kids[1] + kids[2], 100);
    ck_assert_int_eq(kids[1], 0);
    ck_assert_int_eq(kids[0], 33);
    ck_assert_int_eq(kids[2], 67);
    share[0] = share[1] = share[2] = 0.0;
    nb__offspring_counts(110, 3, share, cnt, kids, rem);
    ck_assert_int_eq(kids[0], 40);
    ck_assert_int_eq(kids[1], 40);
    ck_assert_int_eq(kids[2], 30);
}
END_TEST

/* A fitness function that changes every generation (a fading harness) must not count as
 * stagnation: with nb_pop_reset_stagnation each generation, species founded early survive;
 * without it, every species but the one holding the best dies stagnation_gens after its founding. */
static int old_species_alive(int reset)
{
    nb_neat_config c = cfg_io(4, 2, 200);
    nb_pop *p = NULL;
    int g, i, n, alive = 0, early[64], nearly = 0;
    c.stagnation_gens = 10;
    ck_assert_int_eq(nb_pop_create(&c, 77, &p, NULL, 0), NB_OK);
    n = nb_pop_size(p);
    for (g = 0; g < 40; g++) {
        double scale = 1.0 - 0.02 * g;   /* every generation scores lower than the one before */
        for (i = 0; i < n; i++)
            ck_assert_int_eq(nb_pop_set_fitness(p, i, scale * synth_fitness(nb_pop_genome(p, i)), NULL, 0), NB_OK);
        if (reset)
            ck_assert_int_eq(nb_pop_reset_stagnation(p, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_pop_advance(p, NULL, 0), NB_OK);
        if (g == 3) {
            for (i = 0; i < n && nearly < 64; i++) {
                int id = nb_pop_species_of(p, i), k, seen = 0;
                for (k = 0; k < nearly; k++) seen |= early[k] == id;
                if (!seen) early[nearly++] = id;
            }
        }
    }
    for (i = 0; i < nearly; i++) {
        int k, here = 0;
        for (k = 0; k < n; k++) here |= nb_pop_species_of(p, k) == early[i];
        alive += here;
    }
    nb_pop_destroy(p);
    return alive;
}

START_TEST(test_reset_stagnation_for_changing_fitness)
{
    int without = old_species_alive(0), with = old_species_alive(1);
    printf("early species alive at generation 40: %d with reset, %d without\n", with, without);
    ck_assert_msg(with >= 3 && with > without, "early species alive at generation 40: %d with reset, %d without",
                  with, without);
    ck_assert_int_eq(nb_pop_reset_stagnation(NULL, NULL, 0), NB_ERR_INVALID_ARG);
}
END_TEST

START_TEST(test_oom_genome_clone_and_pop_create)
{
    nb_neat_config c = cfg_io(3, 2, 20);
    nb_genome *g = NULL, *h = NULL;
    nb_pop *p = NULL;
    long n;
    int ok = 0;
    ck_assert_int_eq(nb_genome_create_minimal(&c, 1, &g, NULL, 0), NB_OK);
    for (n = 1; n < 10 && !ok; n++) {
        nb_status s;
        nb_test_alloc_fail_after(n);
        s = nb_genome_clone(g, &h, NULL, 0);
        nb_test_alloc_fail_after(0);
        if (s == NB_OK)
            ok = 1;
        else {
            ck_assert_int_eq(s, NB_ERR_NOMEM);
            ck_assert_ptr_null(h);
        }
    }
    ck_assert(ok);
    nb_genome_destroy(h);
    for (ok = 0, n = 1; n < 2000 && !ok; n++) {
        nb_status s;
        char msg[128];
        nb_test_alloc_fail_after(n);
        s = nb_pop_create(&c, 1, &p, msg, sizeof msg);
        nb_test_alloc_fail_after(0);
        if (s == NB_OK)
            ok = 1;
        else {
            ck_assert_int_eq(s, NB_ERR_NOMEM);
            ck_assert_ptr_null(p);
        }
    }
    ck_assert(ok);
    nb_pop_destroy(p);
    p = NULL;
    for (ok = 0, n = 1; n < 2000 && !ok; n++) {   /* and from a genome: NOMEM, nothing made, until it fits */
        nb_status s;
        char msg[128];
        nb_test_alloc_fail_after(n);
        s = nb_pop_create_from_genome(&c, 1, g, &p, msg, sizeof msg);
        nb_test_alloc_fail_after(0);
        if (s == NB_OK)
            ok = 1;
        else {
            ck_assert_int_eq(s, NB_ERR_NOMEM);
            ck_assert_ptr_null(p);
        }
    }
    ck_assert(ok);
    ck_assert_uint_eq(nb_genome_hash(nb_pop_genome(p, 0)), nb_genome_hash(g));
    nb_pop_destroy(p);
    nb_genome_destroy(g);
}
END_TEST

START_TEST(test_oom_advance_loses_nothing)
{
    /* every failing advance leaves the population exactly as it was; the eventual successful
     * advance gives the same generation as an undisturbed run */
    nb_neat_config c = cfg_io(3, 2, 30);
    nb_pop *p = NULL, *q = NULL;
    char *before, *after, *ref;
    long n;
    int i, ok = 0;
    c.add_node_prob = 0.3;
    c.add_conn_prob = 0.3;
    ck_assert_int_eq(nb_pop_create(&c, 8, &p, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_pop_create(&c, 8, &q, NULL, 0), NB_OK);
    run_gens(p, 2, 0);
    run_gens(q, 3, 0);
    for (i = 0; i < 30; i++)
        nb_pop_set_fitness(p, i, synth_fitness(nb_pop_genome(p, i)), NULL, 0);
    before = pop_json(p);
    for (n = 1; n < 5000 && !ok; n++) {
        nb_status s;
        nb_test_alloc_fail_after(n);
        s = nb_pop_advance(p, NULL, 0);
        nb_test_alloc_fail_after(0);
        if (s == NB_OK)
            ok = 1;
        else {
            ck_assert_int_eq(s, NB_ERR_NOMEM);
            after = pop_json(p);
            ck_assert_str_eq(before, after);
            nb_free(after);
        }
    }
    ck_assert(ok);
    ck_assert_int_gt(n, 3);
    after = pop_json(p);
    ref = pop_json(q);
    ck_assert_str_eq(after, ref);
    nb_free(before);
    nb_free(after);
    nb_free(ref);
    nb_pop_destroy(p);
    nb_pop_destroy(q);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("neat");
    TCase *tc = tcase_create("core");
    SRunner *sr;
    int nf;
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, test_config_default_and_validate);
    tcase_add_test(tc, test_minimal_genome);
    tcase_add_test(tc, test_distance_exact);
    tcase_add_test(tc, test_add_node_same_markers_same_generation);
    tcase_add_test(tc, test_add_conn_same_pair_same_marker);
    tcase_add_test(tc, test_remove_conn_prunes_orphans);
    tcase_add_test(tc, test_crossover_by_markers);
    tcase_add_test(tc, test_weight_mutation_distribution);
    tcase_add_test(tc, test_pop_basic);
    tcase_add_test(tc, test_pop_deterministic_any_order);
    tcase_add_test(tc, test_species_converge_to_target);
    tcase_add_test(tc, test_new_species_bonus_and_stagnation_fields);
    tcase_add_test(tc, test_new_species_bonus_share);
    tcase_add_test(tc, test_reset_stagnation_for_changing_fitness);
    tcase_add_test(tc, test_pop_from_genome);
    tcase_add_test(tc, test_oom_genome_clone_and_pop_create);
    tcase_add_test(tc, test_oom_advance_loses_nothing);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf == 0 ? 0 : 1;
}
