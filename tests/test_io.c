/* JSON serialisation: exact round trips, champion files, bad input of every kind (each a status
 * and a message naming the problem), every truncation, atomic files, checkpoints that neither
 * perturb nor diverge, out-of-memory. */
#include <check.h>
#include <cJSON.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "support/fixtures.h"
#include "neatbiped/io.h"
#include "neatbiped/neat.h"
#include "support/alloc_count.h"

static char tmpdir[256];

static const char *tpath(const char *name)
{
    static char buf[4][512];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", tmpdir, name);
    return buf[k];
}

static nb_neat_config small_cfg(int pop)
{
    nb_neat_config c;
    nb_neat_config_default(&c);
    c.num_inputs = 3;
    c.num_outputs = 2;
    c.pop_size = pop;
    c.add_node_prob = 0.3;
    c.add_conn_prob = 0.3;
    c.self_loop_fraction = 0.3;
    return c;
}

static double fit(const nb_genome *g)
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

static void evaluate(nb_pop *p)
{
    int i;
    for (i = 0; i < nb_pop_size(p); i++)
        ck_assert_int_eq(nb_pop_set_fitness(p, i, fit(nb_pop_genome(p, i)), NULL, 0), NB_OK);
}

static void gens(nb_pop *p, int n)
{
    while (n-- > 0) {
        evaluate(p);
        ck_assert_int_eq(nb_pop_advance(p, NULL, 0), NB_OK);
    }
}

static char *genome_text(const nb_genome *g)
{
    char *s = NULL;
    ck_assert_int_eq(nb_genome_to_json(g, &s, NULL, 0), NB_OK);
    return s;
}

static char *pop_text(const nb_pop *p)
{
    char *s = NULL;
    ck_assert_int_eq(nb_pop_to_json(p, &s, NULL, 0), NB_OK);
    return s;
}

static nb_genome *evolved_genome(void)
{
    nb_neat_config c = small_cfg(30);
    nb_pop *p = NULL;
    nb_genome *g = NULL;
    ck_assert_int_eq(nb_pop_create(&c, 77, &p, NULL, 0), NB_OK);
    gens(p, 8);
    ck_assert_int_eq(nb_genome_clone(nb_pop_best(p, NULL), &g, NULL, 0), NB_OK);
    nb_pop_destroy(p);
    return g;
}

START_TEST(test_genome_round_trip_exact)
{
    nb_genome *g = evolved_genome(), *h = NULL;
    char *a, *b;
    int i;
    ck_assert_int_gt(nb_genome_num_nodes(g), 7);
    a = genome_text(g);
    ck_assert_ptr_nonnull(strstr(a, "\"schema\":\"neatbiped.genome\""));
    ck_assert_ptr_nonnull(strstr(a, "\"version\":1"));
    ck_assert_int_eq(nb_genome_from_json(a, &h, NULL, 0), NB_OK);
    b = genome_text(h);
    ck_assert_str_eq(a, b);
    ck_assert_int_eq(nb_genome_num_conns(g), nb_genome_num_conns(h));
    for (i = 0; i < nb_genome_num_conns(g); i++) {
        nb_conn_info x, y;
        nb_genome_conn(g, i, &x, NULL, 0);
        nb_genome_conn(h, i, &y, NULL, 0);
        ck_assert(memcmp(&x.weight, &y.weight, sizeof x.weight) == 0); /* bit for bit */
        ck_assert_uint_eq(x.marker, y.marker);
        ck_assert_int_eq(x.from, y.from);
        ck_assert_int_eq(x.to, y.to);
        ck_assert_int_eq(x.born, y.born);
    }
    nb_free(a);
    nb_free(b);
    nb_genome_destroy(g);
    nb_genome_destroy(h);
}
END_TEST

#define G0 "{\"schema\":\"neatbiped.genome\",\"version\":1,\"num_inputs\":1,\"num_outputs\":1,\"nodes\":[" \
           "{\"marker\":0,\"kind\":\"bias\",\"born\":0},{\"marker\":1,\"kind\":\"bias\",\"born\":0}," \
           "{\"marker\":2,\"kind\":\"input\",\"born\":0},{\"marker\":3,\"kind\":\"output\",\"born\":0}"

START_TEST(test_tricky_doubles_round_trip)
{
    /* values cJSON's 15-digit printer would lose; written with %.17g and read back exactly */
    const double w[] = {0.1, 1.0 / 3.0, 2.0 / 3.0, 1e-300, 4.9406564584124654e-324, 0.30000000000000004,
                        -123456.78901234567, 7.0};
    int i;
    for (i = 0; i < (int)(sizeof w / sizeof w[0]); i++) {
        char j[1024], *s;
        nb_genome *g = NULL, *h = NULL;
        nb_conn_info c;
        snprintf(j, sizeof j, G0 "],\"conns\":[{\"marker\":0,\"from\":2,\"to\":3,\"weight\":%.17g,\"born\":0}]}", w[i]);
        ck_assert_int_eq(nb_genome_from_json(j, &g, NULL, 0), NB_OK);
        s = genome_text(g);
        ck_assert_int_eq(nb_genome_from_json(s, &h, NULL, 0), NB_OK);
        nb_genome_conn(h, 0, &c, NULL, 0);
        ck_assert_msg(memcmp(&c.weight, &w[i], sizeof c.weight) == 0, "weight %.17g came back as %.17g", w[i], c.weight);
        nb_free(s);
        nb_genome_destroy(g);
        nb_genome_destroy(h);
    }
    /* a locale with a decimal comma (if installed) changes nothing */
    if (nb_test_decimal_comma("JSON in a decimal-comma locale")) {
        nb_genome *g = evolved_genome(), *h = NULL;
        char *a = genome_text(g), *b;
        ck_assert_ptr_null(strstr(a, "\"weight\":0,"));
        ck_assert_int_eq(nb_genome_from_json(a, &h, NULL, 0), NB_OK);
        b = genome_text(h);
        ck_assert_str_eq(a, b);
        setlocale(LC_NUMERIC, "C");
        nb_free(a);
        nb_free(b);
        nb_genome_destroy(g);
        nb_genome_destroy(h);
    }
}
END_TEST

START_TEST(test_champion_wrapper)
{
    nb_genome *g = evolved_genome(), *h = NULL;
    char *a = genome_text(g), *doc, *b, msg[256];
    size_t n = strlen(a) + 200;
    FILE *f;
    doc = malloc(n);
    snprintf(doc, n, "{\"schema\":\"neatbiped.champion\",\"seed\":\"1\",\"fitness\":3.5,\"genome\":%s}", a);
    ck_assert_int_eq(nb_genome_from_json(doc, &h, msg, sizeof msg), NB_OK);
    b = genome_text(h);
    ck_assert_str_eq(a, b);
    nb_genome_destroy(h);
    f = fopen(tpath("champ.json"), "w");
    fputs(doc, f);
    fclose(f);
    ck_assert_int_eq(nb_genome_load(tpath("champ.json"), &h, msg, sizeof msg), NB_OK);
    nb_genome_destroy(h);
    nb_free(a);
    nb_free(b);
    free(doc);
    nb_genome_destroy(g);
}
END_TEST

static void expect_bad(const char *json, nb_status want, const char *needle)
{
    nb_genome *g = (nb_genome *)1;
    char msg[512] = "";
    nb_status s = nb_genome_from_json(json, &g, msg, sizeof msg);
    ck_assert_msg(s == want, "status %d (%s), wanted %d for %s", s, msg, want, json);
    ck_assert_ptr_null(g);
    ck_assert_msg(strstr(msg, needle) != NULL, "message '%s' lacks '%s'", msg, needle);
}

#define C1 ",\"conns\":[{\"marker\":0,\"from\":2,\"to\":3,\"weight\":0.5,\"born\":0}]}"

START_TEST(test_genome_bad_input)
{
    expect_bad("", NB_ERR_PARSE, "truncated");
    expect_bad("{\"schema\":", NB_ERR_PARSE, "line 1");
    expect_bad("{\"a\":1}}", NB_ERR_PARSE, "malformed");
    expect_bad("[1,2]", NB_ERR_SCHEMA, "object");
    expect_bad("{\"schema\":\"neatbiped.config\",\"version\":1}", NB_ERR_SCHEMA, "neatbiped.genome");
    expect_bad("{\"schema\":\"neatbiped.genome\",\"version\":2}", NB_ERR_VERSION, "version");
    expect_bad("{\"schema\":\"neatbiped.genome\",\"version\":1,\"num_inputs\":\"1\"}", NB_ERR_SCHEMA, "num_inputs");
    expect_bad("{\"schema\":\"neatbiped.genome\",\"version\":1,\"num_inputs\":-1,\"num_outputs\":1}", NB_ERR_SCHEMA,
               "num_inputs");
    expect_bad("{\"schema\":\"neatbiped.genome\",\"version\":1,\"num_inputs\":1.5,\"num_outputs\":1}", NB_ERR_SCHEMA,
               "integer");
    expect_bad(G0 "]}", NB_ERR_SCHEMA, "conns");
    expect_bad(G0 "],\"conns\":{}}", NB_ERR_SCHEMA, "conns");
    /* wrong types and ranges inside genes, each named by its place */
    expect_bad(G0 "],\"conns\":[{\"marker\":0,\"from\":2,\"to\":3,\"weight\":\"x\",\"born\":0}]}", NB_ERR_SCHEMA,
               "conns[0]: field \"weight\"");
    expect_bad(G0 "],\"conns\":[{\"marker\":0,\"from\":2,\"to\":3,\"weight\":1e999,\"born\":0}]}", NB_ERR_SCHEMA,
               "not finite");
    expect_bad(G0 "],\"conns\":[{\"marker\":-1,\"from\":2,\"to\":3,\"weight\":1,\"born\":0}]}", NB_ERR_SCHEMA, "marker");
    expect_bad(G0 "],\"conns\":[{\"marker\":0,\"from\":2,\"to\":3,\"weight\":1}]}", NB_ERR_SCHEMA, "born");
    expect_bad(G0 ",{\"marker\":5,\"kind\":\"neuron\",\"born\":0}]" C1, NB_ERR_SCHEMA, "nodes[4]: field \"kind\"");
    /* structure: dangling reference, duplicate markers, edge into an input, wrong layout */
    expect_bad(G0 "],\"conns\":[{\"marker\":0,\"from\":9,\"to\":3,\"weight\":1,\"born\":0}]}", NB_ERR_SCHEMA,
               "unknown node 9");
    expect_bad(G0 "],\"conns\":[{\"marker\":0,\"from\":2,\"to\":3,\"weight\":1,\"born\":0},"
                  "{\"marker\":0,\"from\":0,\"to\":3,\"weight\":1,\"born\":0}]}",
               NB_ERR_SCHEMA, "duplicate marker 0");
    expect_bad(G0 ",{\"marker\":5,\"kind\":\"hidden\",\"born\":0},{\"marker\":5,\"kind\":\"hidden\",\"born\":0}]" C1,
               NB_ERR_SCHEMA, "duplicate marker 5");
    expect_bad(G0 "],\"conns\":[{\"marker\":0,\"from\":3,\"to\":2,\"weight\":1,\"born\":0}]}", NB_ERR_SCHEMA, "input");
    expect_bad(G0 "],\"conns\":[{\"marker\":0,\"from\":2,\"to\":3,\"weight\":1,\"born\":0},"
                  "{\"marker\":1,\"from\":2,\"to\":3,\"weight\":1,\"born\":0}]}",
               NB_ERR_SCHEMA, "both join");
    expect_bad("{\"schema\":\"neatbiped.genome\",\"version\":1,\"num_inputs\":1,\"num_outputs\":1,\"nodes\":["
               "{\"marker\":0,\"kind\":\"bias\",\"born\":0},{\"marker\":1,\"kind\":\"bias\",\"born\":0},"
               "{\"marker\":2,\"kind\":\"output\",\"born\":0},{\"marker\":3,\"kind\":\"input\",\"born\":0}]" C1,
               NB_ERR_SCHEMA, "kind");
    {
        char msg[256];
        nb_genome *g = NULL;
        ck_assert_int_eq(nb_genome_from_json(NULL, &g, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_int_eq(nb_genome_load(tpath("does-not-exist.json"), &g, msg, sizeof msg), NB_ERR_IO);
        ck_assert_ptr_nonnull(strstr(msg, "does-not-exist.json"));
    }
}
END_TEST

START_TEST(test_every_truncation_genome_and_checkpoint)
{
    nb_genome *g = evolved_genome(), *h;
    nb_neat_config c = small_cfg(4);
    nb_pop *p = NULL, *q;
    char *a = genome_text(g), *b, msg[256];
    size_t i, n = strlen(a);
    for (i = 0; i < n; i++) {
        char save = a[i];
        a[i] = '\0';
        h = (nb_genome *)1;
        ck_assert_int_ne(nb_genome_from_json(a, &h, msg, sizeof msg), NB_OK);
        ck_assert_ptr_null(h);
        a[i] = save;
    }
    ck_assert_int_eq(nb_pop_create(&c, 3, &p, NULL, 0), NB_OK);
    gens(p, 2);
    b = pop_text(p);
    n = strlen(b);
    for (i = 0; i < n; i++) {
        char save = b[i];
        b[i] = '\0';
        q = (nb_pop *)1;
        ck_assert_int_ne(nb_pop_from_json(b, &q, msg, sizeof msg), NB_OK);
        ck_assert_ptr_null(q);
        b[i] = save;
    }
    ck_assert_int_eq(nb_pop_from_json(b, &q, msg, sizeof msg), NB_OK);
    nb_pop_destroy(q);
    nb_free(a);
    nb_free(b);
    nb_pop_destroy(p);
    nb_genome_destroy(g);
}
END_TEST

START_TEST(test_config_json)
{
    nb_neat_config c, d;
    char *s = NULL, *t = NULL, msg[256];
    FILE *f;
    nb_neat_config_default(&c);
    c.num_inputs = 12;
    c.num_outputs = 4;
    c.compat_c = 0.123456789012345678;
    ck_assert_int_eq(nb_neat_config_to_json(&c, &s, NULL, 0), NB_OK);
    nb_neat_config_default(&d);
    ck_assert_int_eq(nb_neat_config_from_json(s, &d, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_neat_config_to_json(&d, &t, NULL, 0), NB_OK);
    ck_assert_str_eq(s, t);
    ck_assert(d.compat_c == c.compat_c);
    ck_assert_int_eq(d.num_inputs, 12);
    nb_free(s);
    nb_free(t);
    /* JSON holds no NaN or infinity: refused by name, nothing returned */
    c.weight_max = INFINITY;
    s = (char *)1;
    ck_assert_int_eq(nb_neat_config_to_json(&c, &s, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(s);
    ck_assert_ptr_nonnull(strstr(msg, "weight_max"));
    c.weight_max = 30;
    /* bare object: only the given fields change */
    nb_neat_config_default(&d);
    ck_assert_int_eq(nb_neat_config_from_json("{\"pop_size\":100,\"add_node_prob\":0.5}", &d, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(d.pop_size, 100);
    ck_assert(d.add_node_prob == 0.5);
    ck_assert_int_eq(d.target_species, 10);
    /* no "neat" section: the NEAT fields at the top level, beside "about" and "trial" */
    nb_neat_config_default(&d);
    ck_assert_int_eq(nb_neat_config_from_json("{\"schema\":\"neatbiped.config\",\"version\":1,\"about\":\"x\","
                                              "\"pop_size\":64,\"trial\":{\"duration_s\":3}}", &d, msg, sizeof msg),
                     NB_OK);
    ck_assert_int_eq(d.pop_size, 64);
    ck_assert_int_eq(nb_neat_config_from_json("{\"trial\":{},\"pop_sise\":9}", &d, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "unknown field \"pop_sise\""));
    ck_assert_int_eq(d.pop_size, 64);
    /* a program's file: "neat" read, "trial" (and others) ignored */
    f = fopen(tpath("paper.json"), "w");
    fputs("{\"neat\":{\"pop_size\":256,\"num_inputs\":20,\"num_outputs\":4},\"trial\":{\"duration\":20,\"whatever\":[1]}}",
          f);
    fclose(f);
    nb_neat_config_default(&d);
    ck_assert_int_eq(nb_neat_config_load(tpath("paper.json"), &d, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(d.pop_size, 256);
    ck_assert_int_eq(d.num_inputs, 20);
    ck_assert_int_eq(nb_neat_config_validate(&d, msg, sizeof msg), NB_OK);
    /* errors name the field and value; cfg unchanged */
    nb_neat_config_default(&d);
    ck_assert_int_eq(nb_neat_config_from_json("{\"neat\":{\"pop_size\":100,\"popsize\":3}}", &d, msg, sizeof msg),
                     NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "unknown field \"popsize\""));
    ck_assert_int_eq(d.pop_size, 512);
    ck_assert_int_eq(nb_neat_config_from_json("{\"add_node_prob\":1.5}", &d, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "add_node_prob"));
    ck_assert_ptr_nonnull(strstr(msg, "1.5"));
    ck_assert_int_eq(nb_neat_config_from_json("{\"pop_size\":\"512\"}", &d, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_int_eq(nb_neat_config_from_json("{\"pop_size\":51.2}", &d, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_int_eq(nb_neat_config_from_json("{\"neat\":[]}", &d, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_int_eq(nb_neat_config_from_json("{\"schema\":\"neatbiped.config\",\"version\":9,\"neat\":{}}", &d, msg,
                                              sizeof msg),
                     NB_ERR_VERSION);
    ck_assert_int_eq(nb_neat_config_from_json("{\"neat\":{", &d, msg, sizeof msg), NB_ERR_PARSE);
    ck_assert_int_eq(nb_neat_config_load(tpath("nope.json"), &d, msg, sizeof msg), NB_ERR_IO);
    ck_assert_ptr_nonnull(strstr(msg, "nope.json"));
    f = fopen(tpath("bad.json"), "w");
    fputs("{\"neat\":{\"elitism\":-2}}", f);
    fclose(f);
    ck_assert_int_eq(nb_neat_config_load(tpath("bad.json"), &d, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "bad.json"));
    ck_assert_ptr_nonnull(strstr(msg, "elitism"));
    ck_assert_int_eq(d.elitism, 1);
}
END_TEST

START_TEST(test_checkpoint_resume_bit_identical_and_save_does_not_perturb)
{
    nb_neat_config c = small_cfg(60);
    nb_pop *a = NULL, *b = NULL, *r = NULL;
    char *ja, *jb, *jr, msg[256];
    int i;
    ck_assert_int_eq(nb_pop_create(&c, 99, &a, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_pop_create(&c, 99, &b, NULL, 0), NB_OK);
    gens(a, 6);
    gens(b, 6);
    /* a saves (between generations and in the middle of an evaluation); b never saves */
    ck_assert_int_eq(nb_pop_save(a, tpath("ck1.json"), msg, sizeof msg), NB_OK);
    for (i = 0; i < 30; i++)
        nb_pop_set_fitness(a, i, fit(nb_pop_genome(a, i)), NULL, 0);
    ck_assert_int_eq(nb_pop_save(a, tpath("ck2.json"), msg, sizeof msg), NB_OK);
    for (i = 30; i < 60; i++)
        nb_pop_set_fitness(a, i, fit(nb_pop_genome(a, i)), NULL, 0);
    ck_assert_int_eq(nb_pop_advance(a, NULL, 0), NB_OK);
    gens(a, 9);
    gens(b, 10);
    ja = pop_text(a);
    jb = pop_text(b);
    ck_assert_str_eq(ja, jb);
    /* resume from the first checkpoint */
    ck_assert_int_eq(nb_pop_load(tpath("ck1.json"), &r, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_pop_generation(r), 6);
    gens(r, 10);
    jr = pop_text(r);
    ck_assert_str_eq(ja, jr);
    nb_free(jr);
    nb_pop_destroy(r);
    /* resume from the mid-evaluation checkpoint: the reported half is kept */
    ck_assert_int_eq(nb_pop_load(tpath("ck2.json"), &r, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_pop_advance(r, msg, sizeof msg), NB_ERR_STATE);
    for (i = 30; i < 60; i++)
        nb_pop_set_fitness(r, i, fit(nb_pop_genome(r, i)), NULL, 0);
    ck_assert_int_eq(nb_pop_advance(r, NULL, 0), NB_OK);
    gens(r, 9);
    jr = pop_text(r);
    ck_assert_str_eq(ja, jr);
    {
        nb_pop_stats s1, s2;
        double f1, f2;
        ck_assert_int_eq(nb_pop_stats_get(a, &s1, NULL, 0), NB_OK);
        ck_assert_int_eq(nb_pop_stats_get(r, &s2, NULL, 0), NB_OK);
        ck_assert(memcmp(&s1, &s2, sizeof s1) == 0);
        ck_assert_ptr_nonnull(nb_pop_best(r, &f2));
        nb_pop_best(a, &f1);
        ck_assert(f1 == f2);
    }
    nb_free(ja);
    nb_free(jb);
    nb_free(jr);
    nb_pop_destroy(a);
    nb_pop_destroy(b);
    nb_pop_destroy(r);
}
END_TEST

START_TEST(test_checkpoint_bad_input)
{
    nb_neat_config c = small_cfg(4);
    nb_pop *p = NULL, *q = NULL;
    char *j, *k, msg[512];
    const char *at;
    ck_assert_int_eq(nb_pop_create(&c, 3, &p, NULL, 0), NB_OK);
    gens(p, 1);
    j = pop_text(p);
    ck_assert_ptr_nonnull(strstr(j, "\"seed\":\"3\""));
    /* seed as a number instead of a string */
    k = strdup(j);
    at = strstr(k, "\"seed\":\"3\"");
    memcpy((char *)at, "\"seed\":3  ", 10);
    ck_assert_int_eq(nb_pop_from_json(k, &q, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "seed"));
    ck_assert_ptr_null(q);
    free(k);
    /* a wrong config field */
    k = strdup(j);
    at = strstr(k, "\"pop_size\":4");
    memcpy((char *)at, "\"pop_size\":5", 12);
    ck_assert_int_eq(nb_pop_from_json(k, &q, msg, sizeof msg), NB_ERR_SCHEMA);
    ck_assert_ptr_nonnull(strstr(msg, "genomes"));
    free(k);
    k = strdup(j);
    at = strstr(k, "\"schema\":\"neatbiped.checkpoint\",\"version\":1");
    memcpy((char *)at, "\"schema\":\"neatbiped.checkpoint\",\"version\":7", 43);
    ck_assert_int_eq(nb_pop_from_json(k, &q, msg, sizeof msg), NB_ERR_VERSION);
    free(k);
    ck_assert_int_eq(nb_pop_from_json(NULL, &q, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_pop_load(tpath("missing-ck.json"), &q, msg, sizeof msg), NB_ERR_IO);
    {
        /* a species that no individual belongs to is refused (nb_pop_advance would read past it) */
        nb_neat_config c2 = small_cfg(40);
        nb_pop *p2 = NULL;
        char *j2, *k2;
        cJSON *doc, *so, *sp, *it;
        int first;
        c2.compat_threshold = 0.01;
        ck_assert_int_eq(nb_pop_create(&c2, 5, &p2, NULL, 0), NB_OK);
        gens(p2, 1);
        j2 = pop_text(p2);
        doc = cJSON_Parse(j2);
        sp = cJSON_GetObjectItemCaseSensitive(doc, "species");
        ck_assert_int_ge(cJSON_GetArraySize(sp), 2);
        first = cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(sp, 0), "id")->valueint;
        so = cJSON_GetObjectItemCaseSensitive(doc, "species_of");
        cJSON_ArrayForEach(it, so) cJSON_SetNumberValue(it, first);
        k2 = cJSON_PrintUnformatted(doc);
        ck_assert_int_eq(nb_pop_from_json(k2, &q, msg, sizeof msg), NB_ERR_SCHEMA);
        ck_assert_ptr_nonnull(strstr(msg, "no member"));
        ck_assert_ptr_null(q);
        free(k2);
        cJSON_Delete(doc);
        nb_free(j2);
        nb_pop_destroy(p2);
    }
    nb_free(j);
    nb_pop_destroy(p);
}
END_TEST

START_TEST(test_atomic_writes)
{
    char *text = NULL, msg[256];
    size_t len;
    nb_genome *g = evolved_genome();
    long n;
    ck_assert_int_eq(nb_file_write_atomic(tpath("a.txt"), "old", 3, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_file_read(tpath("a.txt"), &text, &len, msg, sizeof msg), NB_OK);
    ck_assert_uint_eq(len, 3);
    ck_assert_str_eq(text, "old");
    nb_free(text);
    ck_assert_int_eq(nb_file_write_atomic(tpath("a.txt"), "new!", 4, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_file_read(tpath("a.txt"), &text, &len, msg, sizeof msg), NB_OK);
    ck_assert_str_eq(text, "new!");
    nb_free(text);
    /* a new file is 0644; a replaced file keeps its own mode */
    {
        struct stat st;
        ck_assert_int_eq(stat(tpath("a.txt"), &st), 0);
        ck_assert_int_eq(st.st_mode & 07777, 0644);
        ck_assert_int_eq(chmod(tpath("a.txt"), 0600), 0);
        ck_assert_int_eq(nb_file_write_atomic(tpath("a.txt"), "newer", 5, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(stat(tpath("a.txt"), &st), 0);
        ck_assert_int_eq(st.st_mode & 07777, 0600);
    }
    /* a folder that does not exist: an error naming the path, nothing written */
    ck_assert_int_eq(nb_file_write_atomic(tpath("no/such/dir/x.json"), "x", 1, msg, sizeof msg), NB_ERR_IO);
    ck_assert_ptr_nonnull(strstr(msg, "no/such/dir/x.json"));
    /* a save that fails (out of memory at any point) leaves the old file whole and no temporary */
    ck_assert_int_eq(nb_genome_save(g, tpath("g.json"), msg, sizeof msg), NB_OK);
    for (n = 1; n < 100000; n++) {
        nb_status s;
        char *before = NULL, *after = NULL;
        nb_genome *other = NULL;
        ck_assert_int_eq(nb_file_read(tpath("g.json"), &before, NULL, msg, sizeof msg), NB_OK);
        {
            /* a different genome, so a successful save changes the file */
            nb_neat_config c = small_cfg(4);
            ck_assert_int_eq(nb_genome_create_minimal(&c, 1, &other, NULL, 0), NB_OK);
        }
        nb_test_alloc_fail_after(n);
        s = nb_genome_save(other, tpath("g.json"), msg, sizeof msg);
        nb_test_alloc_fail_after(0);
        nb_genome_destroy(other);
        ck_assert_int_eq(nb_file_read(tpath("g.json"), &after, NULL, msg, sizeof msg), NB_OK);
        if (s == NB_OK) {
            ck_assert_str_ne(before, after);
            nb_free(before);
            nb_free(after);
            break;
        }
        ck_assert_int_eq(s, NB_ERR_NOMEM);
        ck_assert_str_eq(before, after);
        nb_free(before);
        nb_free(after);
    }
    ck_assert_int_gt(n, 5);
    {
        /* no temporaries left beside the file */
        char cmd[600];
        snprintf(cmd, sizeof cmd, "ls %s | grep -q tmp", tmpdir);
        ck_assert_int_ne(system(cmd), 0);
    }
    nb_genome_destroy(g);
}
END_TEST

/* A host's cJSON hooks stay in force: the library never replaces them (cJSON's hooks are
 * process-wide and the system libcjson is shared with the host), and text it hands back is its
 * own (nb_free), whatever allocator the host gave cJSON. */
static long g_host_allocs, g_host_frees;
static void *host_malloc(size_t n) { g_host_allocs++; return malloc(n); }
static void host_free(void *p) { if (p) g_host_frees++; free(p); }
void nb__json_install_alloc_hooks(void);

START_TEST(test_host_cjson_hooks_kept)
{
    nb_genome *g = evolved_genome(), *h = NULL;
    cJSON_Hooks hooks = {host_malloc, host_free};
    char *a = NULL, *b = NULL, msg[256];
    cJSON *mine;
    cJSON_InitHooks(&hooks);
    g_host_allocs = g_host_frees = 0;
    ck_assert_int_eq(nb_genome_to_json(g, &a, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_genome_from_json(a, &h, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_genome_to_json(h, &b, msg, sizeof msg), NB_OK);
    ck_assert_str_eq(a, b);
    /* the library's cJSON work went through the host's hooks, and returned every block */
    ck_assert_int_gt(g_host_allocs, 10);
    ck_assert_int_eq(g_host_allocs, g_host_frees);
    /* and the hooks are still the host's */
    mine = cJSON_CreateObject();
    ck_assert_ptr_nonnull(mine);
    ck_assert_int_eq(g_host_allocs, g_host_frees + 1);
    cJSON_Delete(mine);
    nb_free(a);
    nb_free(b);
    nb_genome_destroy(h);
    nb_genome_destroy(g);
    nb__json_install_alloc_hooks(); /* back to the test process's hooks */
}
END_TEST

START_TEST(test_oom_loaders)
{
    nb_genome *g = evolved_genome(), *h = NULL;
    nb_neat_config c = small_cfg(5);
    nb_pop *p = NULL, *q = NULL;
    char *a = genome_text(g), *b;
    long n;
    int ok = 0;
    for (n = 1; n < 100000 && !ok; n++) {
        nb_status s;
        nb_test_alloc_fail_after(n);
        s = nb_genome_from_json(a, &h, NULL, 0);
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
    ck_assert_int_eq(nb_pop_create(&c, 5, &p, NULL, 0), NB_OK);
    gens(p, 2);
    b = pop_text(p);
    for (ok = 0, n = 1; n < 1000000 && !ok; n++) {
        nb_status s;
        nb_test_alloc_fail_after(n);
        s = nb_pop_from_json(b, &q, NULL, 0);
        nb_test_alloc_fail_after(0);
        if (s == NB_OK)
            ok = 1;
        else {
            ck_assert_int_eq(s, NB_ERR_NOMEM);
            ck_assert_ptr_null(q);
        }
    }
    ck_assert(ok);
    {
        char *b2 = pop_text(q);
        ck_assert_str_eq(b, b2);
        nb_free(b2);
    }
    /* writers too */
    for (ok = 0, n = 1; n < 1000000 && !ok; n++) {
        nb_status s;
        char *out = NULL;
        nb_test_alloc_fail_after(n);
        s = nb_pop_to_json(q, &out, NULL, 0);
        nb_test_alloc_fail_after(0);
        if (s == NB_OK)
            ok = 1;
        else
            ck_assert_int_eq(s, NB_ERR_NOMEM);
        nb_free(out);
    }
    ck_assert(ok);
    nb_pop_destroy(q);
    nb_pop_destroy(p);
    nb_free(a);
    nb_free(b);
    nb_genome_destroy(g);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("io");
    TCase *tc = tcase_create("json");
    SRunner *sr;
    int nf;
    char cmd[600];
    snprintf(tmpdir, sizeof tmpdir, "/tmp/nb_test_io_%ld", (long)getpid());
    snprintf(cmd, sizeof cmd, "rm -rf %s && mkdir -p %s", tmpdir, tmpdir);
    if (system(cmd) != 0)
        return 1;
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_genome_round_trip_exact);
    tcase_add_test(tc, test_tricky_doubles_round_trip);
    tcase_add_test(tc, test_champion_wrapper);
    tcase_add_test(tc, test_genome_bad_input);
    tcase_add_test(tc, test_every_truncation_genome_and_checkpoint);
    tcase_add_test(tc, test_config_json);
    tcase_add_test(tc, test_checkpoint_resume_bit_identical_and_save_does_not_perturb);
    tcase_add_test(tc, test_checkpoint_bad_input);
    tcase_add_test(tc, test_atomic_writes);
    tcase_add_test(tc, test_oom_loaders);
    tcase_add_test(tc, test_host_cjson_hooks_kept);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    snprintf(cmd, sizeof cmd, "rm -rf %s", tmpdir);
    if (system(cmd) != 0)
        return 1;
    return nf == 0 ? 0 : 1;
}
