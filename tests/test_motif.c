/* Motif analysis: class tables, census on hand-counted graphs and on igraph vectors, null models,
 * significance, determinism, allocation behaviour, drawings. Run from the repository root. */
#include "support/fixtures.h"
#include "neatbiped/motif.h"
#include "support/alloc_count.h"

#include <check.h>
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define VECTORS "tests/vectors/motif_igraph.json"

static nb_digraph *mk(int n, int ne, const int *e)
{
    nb_digraph *g = NULL;
    char msg[256];
    nb_status st = nb_digraph_from_edges(n, ne, e, &g, msg, sizeof msg);
    ck_assert_msg(st == NB_OK, "%s", msg);
    return g;
}

/* class id of a labelled graph given as an edge list on k nodes */
static int cls_of(int k, int ne, const int *e)
{
    uint32_t code = 0;
    int i;
    for (i = 0; i < ne; i++) code |= 1u << (e[2 * i] * k + e[2 * i + 1]);
    return nb_motif_class_of_code(k, code);
}

static nb_digraph *complete(int n)
{
    nb_digraph *g = NULL;
    int a, b;
    ck_assert_int_eq(nb_digraph_create(n, &g, NULL, 0), NB_OK);
    for (a = 0; a < n; a++)
        for (b = 0; b < n; b++) ck_assert_int_eq(nb_digraph_add_edge(g, a, b, NULL, 0), NB_OK);
    return g;
}

static uint64_t sum(const uint64_t *c, int n)
{
    uint64_t s = 0;
    int i;
    for (i = 0; i < n; i++) s += c[i];
    return s;
}

/* ---------------------------------------------------------------- classes */

START_TEST(test_class_counts_and_codes)
{
    static const uint32_t mfinder3[13] = {6, 12, 14, 36, 38, 46, 74, 78, 98, 102, 108, 110, 238};
    nb_motif_class c;
    int id, k;
    ck_assert_int_eq(nb_motif_num_classes(3), 13);
    ck_assert_int_eq(nb_motif_num_classes(4), 199);
    ck_assert_int_eq(nb_motif_num_classes(5), 0);
    ck_assert_int_eq(nb_motif_num_motifs(0), 212);
    for (id = 0; id < 13; id++) {
        ck_assert_int_eq(nb_motif_class_info(3, id, &c, NULL, 0), NB_OK);
        ck_assert_uint_eq(c.code, mfinder3[id]);
    }
    for (k = 3; k <= 4; k++) {
        uint32_t prev = 0;
        for (id = 0; id < nb_motif_num_classes(k); id++) {
            ck_assert_int_eq(nb_motif_class_info(k, id, &c, NULL, 0), NB_OK);
            ck_assert_int_eq(c.size, k);
            ck_assert_int_eq(c.id, id);
            ck_assert_uint_gt(c.code, prev); /* ids in increasing code order */
            prev = c.code;
            ck_assert_int_eq(nb_motif_class_of_code(k, c.code), id);
            ck_assert_int_eq(nb_motif_class_of_igraph(k, c.igraph_isoclass), id);
        }
    }
    /* 4-node: smallest code is the out-star 0->1,0->2,0->3 = 2+4+8; largest the complete graph */
    nb_motif_class_info(4, 0, &c, NULL, 0);
    ck_assert_uint_eq(c.code, 14);
    nb_motif_class_info(4, 198, &c, NULL, 0);
    ck_assert_uint_eq(c.code, 0xFFFFu & ~(1u | 1u << 5 | 1u << 10 | 1u << 15));
    ck_assert_int_eq(c.num_edges, 12);
    ck_assert_int_eq(c.num_mutual, 6);
    /* named 3-node classes */
    {
        const int ffl[] = {0, 1, 1, 2, 0, 2}, cyc[] = {0, 1, 1, 2, 2, 0}, chain[] = {2, 1, 1, 0};
        ck_assert_int_eq(cls_of(3, 3, ffl), 4);
        ck_assert_int_eq(cls_of(3, 3, cyc), 8);
        ck_assert_int_eq(cls_of(3, 2, chain), 1);
        nb_motif_class_info(3, 4, &c, NULL, 0);
        ck_assert_int_eq(c.igraph_isoclass, 7);  /* igraph: FFL */
        nb_motif_class_info(3, 8, &c, NULL, 0);
        ck_assert_int_eq(c.igraph_isoclass, 11); /* igraph: 3-cycle */
    }
    /* disconnected, diagonal, out of range */
    ck_assert_int_eq(nb_motif_class_of_code(3, 1u << 1), -1);     /* one edge, third node isolated */
    ck_assert_int_eq(nb_motif_class_of_code(3, 6u | 1u), -1);     /* self-loop bit */
    ck_assert_int_eq(nb_motif_class_of_code(3, 1u << 9), -1);
    ck_assert_int_eq(nb_motif_class_of_code(5, 6), -1);
    ck_assert_int_eq(nb_motif_class_of_igraph(3, 0), -1);         /* empty graph */
    ck_assert_int_eq(nb_motif_class_info(3, 13, &c, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_motif_class_info(4, -1, &c, NULL, 0), NB_ERR_INVALID_ARG);
}
END_TEST

START_TEST(test_containment)
{
    int k, a, b;
    uint64_t s;
    nb_motif_class ca, cb;
    for (k = 3; k <= 4; k++)
        for (a = 0; a < nb_motif_num_classes(k); a++) {
            nb_motif_class_info(k, a, &ca, NULL, 0);
            ck_assert_uint_eq(nb_motif_containment(k, a, a), 1);
            for (b = 0; b < nb_motif_num_classes(k); b++) {
                nb_motif_class_info(k, b, &cb, NULL, 0);
                if (cb.num_edges > ca.num_edges || (cb.num_edges == ca.num_edges && a != b))
                    ck_assert_uint_eq(nb_motif_containment(k, a, b), 0);
            }
        }
    /* weakly connected spanning subgraphs of the bidirected K3: each pair absent or in 3 states,
     * connected iff >= 2 pairs present: 27 + 3*9 = 54; of K4: 16*27 + 15*81 + 6*243 + 729 = 3834 */
    for (s = 0, b = 0; b < 13; b++) s += nb_motif_containment(3, 12, b);
    ck_assert_uint_eq(s, 54);
    for (s = 0, b = 0; b < 199; b++) s += nb_motif_containment(4, 198, b);
    ck_assert_uint_eq(s, 3834);
    ck_assert_uint_eq(nb_motif_containment(3, 8, 1), 3); /* a 3-cycle holds 3 chains */
    ck_assert_uint_eq(nb_motif_containment(5, 0, 0), 0);
}
END_TEST

/* ---------------------------------------------------------------- hand-counted graphs */

START_TEST(test_census_cycle_ffl)
{
    const int cyc[] = {0, 1, 1, 2, 2, 0}, ffl[] = {0, 1, 1, 2, 0, 2};
    uint64_t c[13];
    nb_digraph *g = mk(3, 3, cyc);
    ck_assert_int_eq(nb_motif_census(g, 3, 1, c, 13, NULL, 0), NB_OK);
    ck_assert_uint_eq(c[8], 1);
    ck_assert_uint_eq(sum(c, 13), 1);
    ck_assert_int_eq(nb_motif_census(g, 3, 0, c, 13, NULL, 0), NB_OK);
    ck_assert_uint_eq(c[8], 1);
    ck_assert_uint_eq(c[1], 3);
    ck_assert_uint_eq(sum(c, 13), 4);
    nb_digraph_destroy(g);

    g = mk(3, 3, ffl);
    ck_assert_int_eq(nb_motif_census(g, 3, 1, c, 13, NULL, 0), NB_OK);
    ck_assert_uint_eq(c[4], 1);
    ck_assert_uint_eq(sum(c, 13), 1);
    ck_assert_int_eq(nb_motif_census(g, 3, 0, c, 13, NULL, 0), NB_OK);
    ck_assert_uint_eq(c[4], 1); /* FFL */
    ck_assert_uint_eq(c[0], 1); /* out-star 0->1, 0->2 */
    ck_assert_uint_eq(c[3], 1); /* in-star 0->2, 1->2 */
    ck_assert_uint_eq(c[1], 1); /* chain 0->1->2 */
    ck_assert_uint_eq(sum(c, 13), 4);
    nb_digraph_destroy(g);
}
END_TEST

START_TEST(test_census_complete)
{
    const int cyc4[] = {0, 1, 1, 2, 2, 3, 3, 0};
    uint64_t c[212];
    nb_digraph *g = complete(3);
    ck_assert_int_eq(nb_digraph_num_edges(g), 6); /* self-loops dropped */
    ck_assert_int_eq(nb_motif_census(g, 3, 1, c, 13, NULL, 0), NB_OK);
    ck_assert_uint_eq(c[12], 1);
    ck_assert_uint_eq(sum(c, 13), 1);
    ck_assert_int_eq(nb_motif_census(g, 3, 0, c, 13, NULL, 0), NB_OK);
    ck_assert_uint_eq(c[0], 3);  /* out-stars: one per centre */
    ck_assert_uint_eq(c[3], 3);  /* in-stars */
    ck_assert_uint_eq(c[1], 6);  /* chains: ordered triples */
    ck_assert_uint_eq(c[8], 2);  /* two cycle orientations */
    ck_assert_uint_eq(c[4], 6);  /* FFL: (source, middle, sink) */
    ck_assert_uint_eq(c[2], 6);  /* mutual pair (3) x which end sends to the third (2) */
    ck_assert_uint_eq(c[12], 1);
    ck_assert_uint_eq(sum(c, 13), 54);
    nb_digraph_destroy(g);

    g = complete(4);
    ck_assert_int_eq(nb_motif_census(g, 0, 1, c, 212, NULL, 0), NB_OK);
    ck_assert_uint_eq(c[12], 4);          /* 4 induced 3-node subgraphs, all complete */
    ck_assert_uint_eq(sum(c, 13), 4);
    ck_assert_uint_eq(c[13 + 198], 1);    /* one induced 4-node subgraph */
    ck_assert_uint_eq(sum(c + 13, 199), 1);
    ck_assert_int_eq(nb_motif_census(g, 0, 0, c, 212, NULL, 0), NB_OK);
    ck_assert_uint_eq(c[0], 12);          /* out-stars: centre 4 x C(3,2) */
    ck_assert_uint_eq(c[1], 24);          /* chains: 4*3*2 */
    ck_assert_uint_eq(c[8], 8);           /* 3-cycles: 4 triples x 2 */
    ck_assert_uint_eq(sum(c, 13), 4 * 54);
    ck_assert_uint_eq(c[13 + cls_of(4, 4, cyc4)], 6); /* directed Hamiltonian cycles of K4: 3! */
    ck_assert_uint_eq(c[13 + 0], 4);      /* out-star on 4 nodes: one per centre */
    ck_assert_uint_eq(c[13 + 198], 1);
    ck_assert_uint_eq(sum(c + 13, 199), 3834);
    nb_digraph_destroy(g);
}
END_TEST

START_TEST(test_census_small_and_layout)
{
    const int one[] = {0, 1, 1, 1, 0, 1, 2, 2};
    uint64_t c[212], c3[13], c4[199];
    char msg[256] = "";
    nb_digraph *g = mk(5, 4, one);
    int i;
    ck_assert_int_eq(nb_digraph_num_edges(g), 1);
    ck_assert_int_eq(nb_motif_census(g, 0, 0, c, 212, NULL, 0), NB_OK);
    ck_assert_uint_eq(sum(c, 212), 0);
    nb_digraph_destroy(g);
    g = mk(0, 0, NULL);
    ck_assert_int_eq(nb_motif_census(g, 4, 1, c4, 199, NULL, 0), NB_OK);
    ck_assert_uint_eq(sum(c4, 199), 0);
    ck_assert_int_eq(nb_motif_census(g, 4, 1, c4, 198, msg, sizeof msg), NB_ERR_BUFFER);
    ck_assert_ptr_nonnull(strstr(msg, "199"));
    ck_assert_int_eq(nb_motif_census(g, 4, 1, NULL, 199, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "counts is NULL"));
    ck_assert_int_eq(nb_motif_census(g, 5, 1, c4, 199, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "size = 5"));
    ck_assert_int_eq(nb_motif_census(NULL, 3, 1, c3, 13, NULL, 0), NB_ERR_INVALID_ARG);
    nb_digraph_destroy(g);
    /* size 0 = size 3 counts then size 4 counts */
    {
        const int e[] = {0, 1, 1, 2, 2, 0, 2, 3, 3, 4, 4, 2, 1, 4, 4, 1, 0, 5, 5, 3};
        g = mk(6, 10, e);
    }
    for (i = 0; i < 2; i++) {
        ck_assert_int_eq(nb_motif_census(g, 0, i, c, 212, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_motif_census(g, 3, i, c3, 13, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_motif_census(g, 4, i, c4, 199, NULL, 0), NB_OK);
        ck_assert_mem_eq(c, c3, sizeof c3);
        ck_assert_mem_eq(c + 13, c4, sizeof c4);
    }
    nb_digraph_destroy(g);
}
END_TEST

/* ---------------------------------------------------------------- igraph vectors */

static cJSON *load_vectors(void)
{
    FILE *f = fopen(VECTORS, "rb");
    long n;
    char *txt;
    cJSON *j;
    ck_assert_msg(f != NULL, "cannot open %s (run from the repository root)", VECTORS);
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    txt = (char *)malloc((size_t)n + 1);
    ck_assert_ptr_nonnull(txt);
    ck_assert_int_eq((long)fread(txt, 1, (size_t)n, f), n);
    txt[n] = 0;
    fclose(f);
    j = cJSON_Parse(txt);
    free(txt);
    ck_assert_ptr_nonnull(j);
    return j;
}

static nb_digraph *vector_graph(const cJSON *rec, int extra_nodes)
{
    const cJSON *edges = cJSON_GetObjectItemCaseSensitive(rec, "edges"), *e;
    int n = cJSON_GetObjectItemCaseSensitive(rec, "num_nodes")->valueint;
    nb_digraph *g = NULL;
    ck_assert_int_eq(nb_digraph_create(n + extra_nodes, &g, NULL, 0), NB_OK);
    cJSON_ArrayForEach(e, edges) {
        ck_assert_int_eq(nb_digraph_add_edge(g, cJSON_GetArrayItem(e, 0)->valueint, cJSON_GetArrayItem(e, 1)->valueint,
                                             NULL, 0), NB_OK);
    }
    return g;
}

static void check_against(const cJSON *rec, const char *key, int k, const uint64_t *counts)
{
    const cJSON *arr = cJSON_GetObjectItemCaseSensitive(rec, key), *v;
    const char *name = cJSON_GetObjectItemCaseSensitive(rec, "name")->valuestring;
    int iso = 0, seen = 0;
    ck_assert_ptr_nonnull(arr);
    cJSON_ArrayForEach(v, arr) {
        int id = nb_motif_class_of_igraph(k, iso);
        if (cJSON_IsNull(v)) ck_assert_int_eq(id, -1);
        else {
            ck_assert_int_ge(id, 0);
            ck_assert_msg(counts[id] == (uint64_t)v->valuedouble, "%s %s isoclass %d (class %d): ours %llu, igraph %.0f",
                          name, key, iso, id, (unsigned long long)counts[id], v->valuedouble);
            seen++;
        }
        iso++;
    }
    ck_assert_int_eq(seen, nb_motif_num_classes(k));
}

START_TEST(test_vectors_igraph)
{
    cJSON *j = load_vectors(), *rec, *cl;
    int graphs = 0, k;
    /* the class table: every connected igraph isoclass maps to the class with the same canonical code */
    for (k = 3; k <= 4; k++) {
        char key[2] = {(char)('0' + k), 0};
        cJSON_ArrayForEach(cl, cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(j, "classes"), key)) {
            int iso = cJSON_GetObjectItemCaseSensitive(cl, "isoclass")->valueint;
            uint32_t code = (uint32_t)cJSON_GetObjectItemCaseSensitive(cl, "code")->valuedouble;
            int conn = cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(cl, "connected"));
            ck_assert_int_eq(nb_motif_class_of_code(k, code), nb_motif_class_of_igraph(k, iso));
            ck_assert_int_eq(nb_motif_class_of_code(k, code) >= 0, conn);
        }
    }
    cJSON_ArrayForEach(rec, cJSON_GetObjectItemCaseSensitive(j, "graphs")) {
        uint64_t c[212];
        int extra;
        for (extra = 0; extra <= 1; extra++) { /* + an isolated node: may move to the multi-word path */
            nb_digraph *g = vector_graph(rec, extra);
            ck_assert_int_eq(nb_digraph_num_edges(g), cJSON_GetObjectItemCaseSensitive(rec, "num_edges")->valueint);
            ck_assert_int_eq(nb_digraph_num_mutual(g), cJSON_GetObjectItemCaseSensitive(rec, "num_mutual")->valueint);
            ck_assert_int_eq(nb_motif_census(g, 0, 1, c, 212, NULL, 0), NB_OK);
            check_against(rec, "induced3", 3, c);
            check_against(rec, "induced4", 4, c + 13);
            if (cJSON_GetObjectItemCaseSensitive(rec, "noninduced3")) {
                ck_assert_int_eq(nb_motif_census(g, 0, 0, c, 212, NULL, 0), NB_OK);
                check_against(rec, "noninduced3", 3, c);
                check_against(rec, "noninduced4", 4, c + 13);
            }
            nb_digraph_destroy(g);
        }
        graphs++;
    }
    ck_assert_int_ge(graphs, 5);
    cJSON_Delete(j);
}
END_TEST

/* a random graph: same counts on the 64-node single-word path and with an isolated 65th node, and
 * under a random relabelling of the nodes */
START_TEST(test_census_invariance)
{
    int perm[64], e[2 * 300], pe[2 * 300], i, n = 64, m = 300;
    uint64_t a[212], b[212];
    unsigned s = 12345;
    nb_digraph *g, *h;
    for (i = 0; i < m; i++) {
        s = s * 1103515245u + 12345u; e[2 * i] = (int)((s >> 8) % (unsigned)n);
        s = s * 1103515245u + 12345u; e[2 * i + 1] = (int)((s >> 8) % (unsigned)n);
    }
    for (i = 0; i < n; i++) perm[i] = n - 1 - ((i * 37) % n);
    for (i = 0; i < 2 * m; i++) pe[i] = perm[e[i]];
    g = mk(64, m, e);
    h = mk(65, m, pe);
    ck_assert_int_eq(nb_motif_census(g, 0, 1, a, 212, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_motif_census(h, 0, 1, b, 212, NULL, 0), NB_OK);
    ck_assert_uint_gt(sum(a + 13, 199), 1000);
    ck_assert_mem_eq(a, b, sizeof a);
    nb_digraph_destroy(g);
    nb_digraph_destroy(h);
}
END_TEST

/* ---------------------------------------------------------------- null models */

static nb_digraph *vector_named(const char *name)
{
    cJSON *j = load_vectors(), *rec;
    nb_digraph *g = NULL;
    cJSON_ArrayForEach(rec, cJSON_GetObjectItemCaseSensitive(j, "graphs"))
        if (!strcmp(cJSON_GetObjectItemCaseSensitive(rec, "name")->valuestring, name)) g = vector_graph(rec, 0);
    cJSON_Delete(j);
    ck_assert_ptr_nonnull(g);
    return g;
}

static int same_edges(const nb_digraph *a, const nb_digraph *b)
{
    int i, f, t;
    if (nb_digraph_num_edges(a) != nb_digraph_num_edges(b)) return 0;
    for (i = 0; i < nb_digraph_num_edges(a); i++) {
        nb_digraph_edge(a, i, &f, &t, NULL, 0);
        if (!nb_digraph_has_edge(b, f, t)) return 0;
    }
    return 1;
}

START_TEST(test_null_models)
{
    nb_digraph *g = vector_named("r100_330");
    nb_motif_config cfg;
    int model;
    ck_assert_int_gt(nb_digraph_num_mutual(g), 10);
    for (model = 0; model <= 1; model++) {
        nb_digraph *r = NULL, *r2 = NULL, *r3 = NULL;
        long acc = 0, acc2 = 0;
        int v, kept = 0, i, f, t;
        char msg[256];
        nb_motif_config_default(&cfg);
        cfg.null_model = (nb_motif_null)model;
        cfg.switches_per_edge = model ? 10 : 100;
        ck_assert_int_eq(nb_digraph_randomize(g, &cfg, 7, &r, &acc, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_digraph_num_nodes(r), nb_digraph_num_nodes(g));
        ck_assert_int_eq(nb_digraph_num_edges(r), nb_digraph_num_edges(g));
        for (v = 0; v < nb_digraph_num_nodes(g); v++) {
            ck_assert_int_eq(nb_digraph_out_degree(r, v), nb_digraph_out_degree(g, v));
            ck_assert_int_eq(nb_digraph_in_degree(r, v), nb_digraph_in_degree(g, v));
            ck_assert_int_eq(nb_digraph_has_edge(r, v, v), 0);
        }
        if (model == NB_MOTIF_NULL_MUTUAL) {
            /* each node keeps its number of mutual partners */
            ck_assert_int_eq(nb_digraph_num_mutual(r), nb_digraph_num_mutual(g));
            for (v = 0; v < nb_digraph_num_nodes(g); v++) {
                int mg = 0, mr = 0, u;
                for (u = 0; u < nb_digraph_num_nodes(g); u++) {
                    mg += nb_digraph_has_edge(g, v, u) && nb_digraph_has_edge(g, u, v);
                    mr += nb_digraph_has_edge(r, v, u) && nb_digraph_has_edge(r, u, v);
                }
                ck_assert_int_eq(mr, mg);
            }
        }
        ck_assert_int_gt(acc, nb_digraph_num_edges(g));
        ck_assert_int_le(acc, (long)(cfg.switches_per_edge * nb_digraph_num_edges(g)));
        for (i = 0; i < nb_digraph_num_edges(g); i++) {
            nb_digraph_edge(g, i, &f, &t, NULL, 0);
            kept += nb_digraph_has_edge(r, f, t);
        }
        ck_assert_int_lt(kept, nb_digraph_num_edges(g) / 2); /* well mixed */
        /* deterministic per index, different across indices */
        ck_assert_int_eq(nb_digraph_randomize(g, &cfg, 7, &r2, &acc2, NULL, 0), NB_OK);
        ck_assert_int_eq(acc2, acc);
        ck_assert(same_edges(r, r2));
        ck_assert_int_eq(nb_digraph_randomize(g, &cfg, 8, &r3, NULL, NULL, 0), NB_OK);
        ck_assert(!same_edges(r, r3));
        nb_digraph_destroy(r);
        nb_digraph_destroy(r2);
        nb_digraph_destroy(r3);
    }
    /* zero switches: the graph itself */
    {
        nb_digraph *r = NULL;
        long acc = -1;
        cfg.switches_per_edge = 0;
        ck_assert_int_eq(nb_digraph_randomize(g, &cfg, 0, &r, &acc, NULL, 0), NB_OK);
        ck_assert_int_eq(acc, 0);
        ck_assert(same_edges(r, g));
        nb_digraph_destroy(r);
    }
    nb_digraph_destroy(g);
}
END_TEST

/* the degree null does create and destroy mutual pairs; the mutual null never does */
START_TEST(test_null_degree_changes_mutual)
{
    const int e[] = {0, 1, 1, 0, 2, 3, 3, 2, 4, 5, 5, 4, 6, 7, 7, 6, 1, 2, 3, 4, 5, 6, 7, 0, 0, 4, 2, 6};
    nb_digraph *g = mk(8, 14, e);
    nb_motif_config cfg;
    int idx, differs = 0;
    nb_motif_config_default(&cfg);
    for (idx = 0; idx < 20; idx++) {
        nb_digraph *r = NULL;
        cfg.null_model = NB_MOTIF_NULL_DEGREE;
        ck_assert_int_eq(nb_digraph_randomize(g, &cfg, idx, &r, NULL, NULL, 0), NB_OK);
        differs += nb_digraph_num_mutual(r) != nb_digraph_num_mutual(g);
        nb_digraph_destroy(r);
        cfg.null_model = NB_MOTIF_NULL_MUTUAL;
        ck_assert_int_eq(nb_digraph_randomize(g, &cfg, idx, &r, NULL, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_digraph_num_mutual(r), 4);
        nb_digraph_destroy(r);
    }
    ck_assert_int_gt(differs, 0);
    nb_digraph_destroy(g);
}
END_TEST

/* ---------------------------------------------------------------- significance */

START_TEST(test_analyze_deterministic_and_consistent)
{
    nb_digraph *g = vector_named("r30_110");
    nb_motif_config cfg;
    nb_motif_result *r1 = NULL, *r2 = NULL, *r3 = NULL;
    const int N = 40, M = 212;
    const uint64_t *rc;
    char msg[256];
    int i, k;
    nb_motif_config_default(&cfg);
    cfg.num_random = N;
    cfg.seed = 99;
    cfg.switches_per_edge = 20;
    cfg.num_threads = 1;
    ck_assert_int_eq(nb_motif_analyze(g, &cfg, &r1, msg, sizeof msg), NB_OK);
    cfg.num_threads = 2;
    ck_assert_int_eq(nb_motif_analyze(g, &cfg, &r2, msg, sizeof msg), NB_OK);
    cfg.num_threads = 7;
    ck_assert_int_eq(nb_motif_analyze(g, &cfg, &r3, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_motif_result_num_motifs(r1), M);
    ck_assert_int_eq(nb_motif_result_num_random(r1), N);
    ck_assert_mem_eq(nb_motif_result_random_counts(r1), nb_motif_result_random_counts(r2), sizeof(uint64_t) * N * M);
    ck_assert_mem_eq(nb_motif_result_random_counts(r1), nb_motif_result_random_counts(r3), sizeof(uint64_t) * N * M);
    ck_assert_int_eq(nb_motif_result_config(r3)->num_threads, 7);
    /* real counts = census; random row r = census of nb_digraph_randomize(g, cfg, r) */
    {
        uint64_t c[212];
        ck_assert_int_eq(nb_motif_census(g, 0, 0, c, 212, NULL, 0), NB_OK);
        ck_assert_mem_eq(c, nb_motif_result_real_counts(r1), sizeof c);
        for (i = 0; i < N; i += 13) {
            nb_digraph *rg = NULL;
            ck_assert_int_eq(nb_digraph_randomize(g, &cfg, i, &rg, NULL, NULL, 0), NB_OK);
            ck_assert_int_eq(nb_motif_census(rg, 0, 0, c, 212, NULL, 0), NB_OK);
            ck_assert_mem_eq(c, nb_motif_result_random_counts(r1) + (size_t)i * M, sizeof c);
            nb_digraph_destroy(rg);
        }
    }
    /* statistics recomputed from the raw counts */
    rc = nb_motif_result_random_counts(r1);
    for (i = 0; i < M; i++) {
        nb_motif_stat s;
        double mean = 0, ss = 0, real = (double)nb_motif_result_real_counts(r1)[i];
        int ge = 0;
        ck_assert_int_eq(nb_motif_result_get(r1, i, &s, NULL, 0), NB_OK);
        ck_assert_int_eq(s.size, i < 13 ? 3 : 4);
        ck_assert_int_eq(s.id, i < 13 ? i : i - 13);
        for (k = 0; k < N; k++) { mean += (double)rc[k * M + i]; ge += (double)rc[k * M + i] >= real; }
        mean /= N;
        for (k = 0; k < N; k++) ss += ((double)rc[k * M + i] - mean) * ((double)rc[k * M + i] - mean);
        ck_assert_double_eq_tol(s.mean, mean, 1e-9 * (1 + mean));
        ck_assert_double_eq_tol(s.sd, sqrt(ss / (N - 1)), 1e-9 * (1 + mean));
        ck_assert_double_eq(s.p, (double)ge / N);
        if (s.sd > 0) ck_assert_double_eq_tol(s.z, (real - mean) / s.sd, 1e-9 * (1 + fabs(s.z)));
    }
    /* a different seed gives different random networks */
    {
        nb_motif_result *r4 = NULL;
        cfg.seed = 100;
        ck_assert_int_eq(nb_motif_analyze(g, &cfg, &r4, NULL, 0), NB_OK);
        ck_assert(memcmp(nb_motif_result_random_counts(r1), nb_motif_result_random_counts(r4),
                         sizeof(uint64_t) * N * M) != 0);
        nb_motif_result_destroy(r4);
    }
    ck_assert_int_eq(nb_motif_result_get(r1, M, &(nb_motif_stat){0}, NULL, 0), NB_ERR_INVALID_ARG);
    nb_motif_result_destroy(r1);
    nb_motif_result_destroy(r2);
    nb_motif_result_destroy(r3);
    nb_digraph_destroy(g);
}
END_TEST

/* a 3-cycle planted among feed-forward edges is significant; p of a motif absent from g is 1 */
START_TEST(test_analyze_significance_hand)
{
    /* two disjoint 3-cycles plus a chain fan: cycles cannot survive mutual-keeping switching often */
    const int e[] = {0, 1, 1, 2, 2, 0, 3, 4, 4, 5, 5, 3, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 6};
    nb_digraph *g = mk(12, 12, e);
    nb_motif_config cfg;
    nb_motif_result *r = NULL;
    nb_motif_stat s;
    nb_motif_config_default(&cfg);
    cfg.size = 3;
    cfg.induced = 1;
    cfg.num_random = 200;
    ck_assert_int_eq(nb_motif_analyze(g, &cfg, &r, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_motif_result_num_motifs(r), 13);
    ck_assert_int_eq(nb_motif_result_get(r, 8, &s, NULL, 0), NB_OK);
    ck_assert_int_eq(s.size, 3);
    ck_assert_double_eq(s.real, 2);
    ck_assert_double_lt(s.mean, 1.0);
    ck_assert_double_lt(s.p, 0.05);
    ck_assert_double_gt(s.z, 2.0);
    ck_assert_int_eq(nb_motif_result_get(r, 12, &s, NULL, 0), NB_OK); /* complete triad: never present */
    ck_assert_double_eq(s.real, 0);
    ck_assert_double_eq(s.mean, 0);
    ck_assert_double_eq(s.z, 0);
    ck_assert_double_eq(s.p, 1.0);
    nb_motif_result_destroy(r);
    nb_digraph_destroy(g);
}
END_TEST

START_TEST(test_pool)
{
    nb_digraph *g = vector_named("r12_30"), *h = vector_named("r30_110");
    nb_motif_config cfg;
    nb_motif_result *a = NULL, *b = NULL, *p = NULL;
    const nb_motif_result *both[2];
    char msg[256];
    int i, M, N;
    nb_motif_config_default(&cfg);
    cfg.size = 4;
    cfg.num_random = 30;
    cfg.switches_per_edge = 10;
    ck_assert_int_eq(nb_motif_analyze(g, &cfg, &a, NULL, 0), NB_OK);
    cfg.seed = 5;
    ck_assert_int_eq(nb_motif_analyze(h, &cfg, &b, NULL, 0), NB_OK);
    both[0] = a; both[1] = b;
    ck_assert_int_eq(nb_motif_pool(both, 2, &p, msg, sizeof msg), NB_OK);
    M = nb_motif_result_num_motifs(p);
    N = nb_motif_result_num_random(p);
    ck_assert_int_eq(M, 199);
    ck_assert_int_eq(N, 30);
    for (i = 0; i < M; i++) {
        nb_motif_stat s;
        int k, ge = 0;
        uint64_t real = nb_motif_result_real_counts(a)[i] + nb_motif_result_real_counts(b)[i];
        ck_assert_uint_eq(nb_motif_result_real_counts(p)[i], real);
        for (k = 0; k < N; k++) {
            uint64_t x = nb_motif_result_random_counts(a)[k * M + i] + nb_motif_result_random_counts(b)[k * M + i];
            ck_assert_uint_eq(nb_motif_result_random_counts(p)[k * M + i], x);
            ge += x >= real;
        }
        nb_motif_result_get(p, i, &s, NULL, 0);
        ck_assert_double_eq(s.p, (double)ge / N);
    }
    nb_motif_result_destroy(p);
    p = NULL;
    nb_motif_result_destroy(b);
    cfg.num_random = 31;
    ck_assert_int_eq(nb_motif_analyze(h, &cfg, &b, NULL, 0), NB_OK);
    both[1] = b;
    ck_assert_int_eq(nb_motif_pool(both, 2, &p, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(p);
    ck_assert_ptr_nonnull(strstr(msg, "num_random 31"));
    both[1] = NULL;
    ck_assert_int_eq(nb_motif_pool(both, 2, &p, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_motif_pool(both, 0, &p, msg, sizeof msg), NB_ERR_INVALID_ARG);
    nb_motif_result_destroy(a);
    nb_motif_result_destroy(b);
    nb_digraph_destroy(g);
    nb_digraph_destroy(h);
}
END_TEST

/* ---------------------------------------------------------------- allocation, errors */

START_TEST(test_no_alloc_per_random_network)
{
    nb_digraph *g = vector_named("r100_330");
    nb_motif_config cfg;
    long before, small, large;
    nb_motif_result *r = NULL;
    nb_motif_config_default(&cfg);
    cfg.switches_per_edge = 5;
    cfg.num_threads = 2;
    cfg.num_random = 2;
    before = nb_test_alloc_count();
    ck_assert_int_eq(nb_motif_analyze(g, &cfg, &r, NULL, 0), NB_OK);
    small = nb_test_alloc_count() - before;
    nb_motif_result_destroy(r);
    cfg.num_random = 60;
    before = nb_test_alloc_count();
    ck_assert_int_eq(nb_motif_analyze(g, &cfg, &r, NULL, 0), NB_OK);
    large = nb_test_alloc_count() - before;
    nb_motif_result_destroy(r);
    ck_assert_int_eq(small, large);
    ck_assert_int_gt(small, 0);
    nb_digraph_destroy(g);
}
END_TEST

START_TEST(test_out_of_memory)
{
    nb_digraph *g = vector_named("r12_30");
    nb_motif_config cfg;
    int k, failed = 0;
    uint64_t c[212];
    nb_motif_config_default(&cfg);
    cfg.num_random = 5;
    cfg.num_threads = 2;
    for (k = 1; k < 40; k++) {
        nb_motif_result *r = NULL;
        nb_digraph *rg = NULL;
        char msg[256] = "";
        nb_status st;
        nb_test_alloc_fail_after(k);
        st = nb_motif_analyze(g, &cfg, &r, msg, sizeof msg);
        nb_test_alloc_fail_after(0);
        if (st == NB_OK) { nb_motif_result_destroy(r); continue; }
        ck_assert_int_eq(st, NB_ERR_NOMEM);
        ck_assert_ptr_null(r);
        ck_assert_ptr_nonnull(strstr(msg, "out of memory"));
        failed++;
        nb_test_alloc_fail_after(k);
        st = nb_digraph_randomize(g, &cfg, 0, &rg, NULL, NULL, 0);
        nb_test_alloc_fail_after(0);
        if (st == NB_OK) nb_digraph_destroy(rg); else ck_assert_ptr_null(rg);
        nb_test_alloc_fail_after(k);
        st = nb_motif_census(g, 0, 0, c, 212, NULL, 0);
        nb_test_alloc_fail_after(0);
        ck_assert(st == NB_OK || st == NB_ERR_NOMEM);
    }
    ck_assert_int_ge(failed, 5);
    /* a failed add_edge leaves the graph unchanged */
    {
        nb_digraph *h = NULL;
        int i;
        ck_assert_int_eq(nb_digraph_create(40, &h, NULL, 0), NB_OK);
        for (i = 0; i < 16; i++) ck_assert_int_eq(nb_digraph_add_edge(h, i, i + 1, NULL, 0), NB_OK);
        nb_test_alloc_fail_after(1);
        ck_assert_int_eq(nb_digraph_add_edge(h, 20, 21, NULL, 0), NB_ERR_NOMEM);
        nb_test_alloc_fail_after(0);
        ck_assert_int_eq(nb_digraph_num_edges(h), 16);
        ck_assert_int_eq(nb_digraph_has_edge(h, 20, 21), 0);
        ck_assert_int_eq(nb_digraph_out_degree(h, 20), 0);
        ck_assert_int_eq(nb_digraph_add_edge(h, 20, 21, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_digraph_num_edges(h), 17);
        nb_digraph_destroy(h);
    }
    nb_digraph_destroy(g);
}
END_TEST

START_TEST(test_errors)
{
    nb_digraph *g = NULL;
    nb_motif_config cfg;
    nb_motif_result *r = NULL;
    char msg[256];
    const int bad[] = {0, 1, 1, 9};
    ck_assert_int_eq(nb_digraph_create(-1, &g, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "num_nodes = -1"));
    ck_assert_int_eq(nb_digraph_create(NB_DIGRAPH_MAX_NODES + 1, &g, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(g);
    ck_assert_int_eq(nb_digraph_from_edges(5, 2, bad, &g, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "1 -> 9"));
    ck_assert_ptr_null(g);
    ck_assert_int_eq(nb_digraph_from_edges(5, 2, NULL, &g, msg, sizeof msg), NB_ERR_INVALID_ARG);
    g = mk(3, 1, bad);
    ck_assert_int_eq(nb_digraph_add_edge(g, 0, 3, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_digraph_add_edge(NULL, 0, 1, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_digraph_num_edges(g), 1);
    ck_assert_int_eq(nb_digraph_edge(g, 1, NULL, NULL, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_digraph_has_edge(g, 0, 7), 0);
    ck_assert_int_eq(nb_digraph_out_degree(g, -1), 0);
    {
        nb_digraph *c = NULL;
        ck_assert_int_eq(nb_digraph_clone(g, &c, NULL, 0), NB_OK);
        ck_assert(same_edges(c, g));
        nb_digraph_destroy(c);
    }
    nb_motif_config_default(&cfg);
    ck_assert_int_eq(nb_motif_config_validate(&cfg, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(cfg.num_random, 1000);
    ck_assert_double_eq(cfg.switches_per_edge, 100);
    cfg.size = 5;
    ck_assert_int_eq(nb_motif_analyze(g, &cfg, &r, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "size = 5"));
    ck_assert_ptr_null(r);
    nb_motif_config_default(&cfg);
    cfg.num_random = 0;
    ck_assert_int_eq(nb_motif_config_validate(&cfg, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "num_random = 0"));
    nb_motif_config_default(&cfg);
    cfg.switches_per_edge = NAN;
    ck_assert_int_eq(nb_motif_config_validate(&cfg, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "switches_per_edge"));
    nb_motif_config_default(&cfg);
    cfg.null_model = (nb_motif_null)3;
    ck_assert_int_eq(nb_motif_config_validate(&cfg, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "null_model = 3"));
    nb_motif_config_default(&cfg);
    cfg.num_threads = -2;
    ck_assert_int_eq(nb_motif_config_validate(&cfg, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "num_threads = -2"));
    nb_motif_config_default(&cfg);
    cfg.induced = 2;
    ck_assert_int_eq(nb_motif_config_validate(&cfg, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_motif_analyze(NULL, &cfg, &r, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_motif_config_validate(NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    nb_motif_result_destroy(NULL);
    nb_digraph_destroy(NULL);
    nb_digraph_destroy(g);
}
END_TEST

/* ---------------------------------------------------------------- drawings */

static int occurrences(const char *s, const char *what)
{
    int n = 0;
    for (; (s = strstr(s, what)) != NULL; s++) n++;
    return n;
}

START_TEST(test_drawings)
{
    char buf[4096], tiny[16];
    size_t need = 0, need2 = 0;
    ck_assert_int_eq(nb_motif_class_dot(3, 4, "p = 0.003", buf, sizeof buf, &need, NULL, 0), NB_OK);
    ck_assert_uint_eq(need, strlen(buf));
    ck_assert_int_eq(occurrences(buf, " -> "), 3);
    ck_assert_ptr_nonnull(strstr(buf, "n0 -> n1;"));
    ck_assert_ptr_nonnull(strstr(buf, "n0 -> n2;"));
    ck_assert_ptr_nonnull(strstr(buf, "n1 -> n2;"));
    ck_assert_ptr_nonnull(strstr(buf, "label=\"p = 0.003\""));
    ck_assert_int_eq(nb_motif_class_dot(3, 4, "p = 0.003", tiny, sizeof tiny, &need2, NULL, 0), NB_ERR_BUFFER);
    ck_assert_uint_eq(need2, need);
    ck_assert_uint_eq(strlen(tiny), sizeof tiny - 1);
    ck_assert_int_eq(nb_motif_class_dot(3, 4, NULL, NULL, 0, &need2, NULL, 0), NB_ERR_BUFFER);
    ck_assert_uint_lt(need2, need);
    ck_assert_int_eq(nb_motif_class_svg(4, 198, "a<b & \"c\"", buf, sizeof buf, &need, NULL, 0), NB_OK);
    ck_assert_uint_eq(need, strlen(buf));
    ck_assert_int_eq(occurrences(buf, "<line "), 12);
    ck_assert_int_eq(occurrences(buf, "<circle "), 4);
    ck_assert_ptr_nonnull(strstr(buf, "a&lt;b &amp; &quot;c&quot;"));
    ck_assert_ptr_nonnull(strstr(buf, "</svg>"));
    ck_assert_int_eq(nb_motif_class_svg(3, 8, NULL, buf, sizeof buf, NULL, NULL, 0), NB_OK);
    ck_assert_int_eq(occurrences(buf, "<line "), 3);
    ck_assert_ptr_nonnull(strchr(buf, '.'));
    if (nb_test_decimal_comma("SVG in a decimal-comma locale")) {
        char buf2[4096];
        ck_assert_int_eq(nb_motif_class_svg(3, 8, NULL, buf2, sizeof buf2, NULL, NULL, 0), NB_OK);
        nb_test_c_numeric();
        ck_assert_str_eq(buf2, buf);
    }
    ck_assert_int_eq(nb_motif_class_svg(3, 13, NULL, buf, sizeof buf, NULL, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_motif_class_dot(2, 0, NULL, buf, sizeof buf, NULL, NULL, 0), NB_ERR_INVALID_ARG);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("motif");
    TCase *tc = tcase_create("core");
    SRunner *sr;
    int failed;
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_class_counts_and_codes);
    tcase_add_test(tc, test_containment);
    tcase_add_test(tc, test_census_cycle_ffl);
    tcase_add_test(tc, test_census_complete);
    tcase_add_test(tc, test_census_small_and_layout);
    tcase_add_test(tc, test_vectors_igraph);
    tcase_add_test(tc, test_census_invariance);
    tcase_add_test(tc, test_null_models);
    tcase_add_test(tc, test_null_degree_changes_mutual);
    tcase_add_test(tc, test_analyze_deterministic_and_consistent);
    tcase_add_test(tc, test_analyze_significance_hand);
    tcase_add_test(tc, test_pool);
    tcase_add_test(tc, test_no_alloc_per_random_network);
    tcase_add_test(tc, test_out_of_memory);
    tcase_add_test(tc, test_errors);
    tcase_add_test(tc, test_drawings);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? 1 : 0;
}
