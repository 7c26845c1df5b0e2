/* Network runtime: compile, exact activations, timing semantics, state in host memory, no
 * allocation in a step, the logistic's accuracy. */
#include <check.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "neatbiped/io.h"
#include "neatbiped/neat.h"
#include "neatbiped/net.h"
#include "support/alloc_count.h"

/* hidden helpers, linkable from the static library */
double nb__net_sigmoid(double z);
void nb__net_step_scalar(nb_net_state *st, const double *inputs);
int nb__net_step_path(nb_net_state *st, const double *inputs, int path);

static double sig(double x) { return 1.0 / (1.0 + exp(-x)); }

static nb_genome *from_json(const char *j)
{
    nb_genome *g = NULL;
    char msg[256];
    nb_status s = nb_genome_from_json(j, &g, msg, sizeof msg);
    ck_assert_msg(s == NB_OK, "%s", msg);
    return g;
}

/* 2 inputs (nodes 2, 3), 1 output (4), hidden 7 with a self-loop:
 *   in0 -> out (0.5), bias1 -> out (-1), in1 -> h7 (2), h7 -> out (1.5), h7 -> h7 (0.25), bias0 -> h7 (-0.5) */
static const char *NET1 =
    "{\"schema\":\"neatbiped.genome\",\"version\":1,\"num_inputs\":2,\"num_outputs\":1,\"nodes\":["
    "{\"marker\":0,\"kind\":\"bias\",\"born\":0},{\"marker\":1,\"kind\":\"bias\",\"born\":0},"
    "{\"marker\":2,\"kind\":\"input\",\"born\":0},{\"marker\":3,\"kind\":\"input\",\"born\":0},"
    "{\"marker\":4,\"kind\":\"output\",\"born\":0},{\"marker\":7,\"kind\":\"hidden\",\"born\":2}],\"conns\":["
    "{\"marker\":0,\"from\":2,\"to\":4,\"weight\":0.5,\"born\":0},"
    "{\"marker\":1,\"from\":1,\"to\":4,\"weight\":-1,\"born\":0},"
    "{\"marker\":10,\"from\":3,\"to\":7,\"weight\":2,\"born\":2},"
    "{\"marker\":11,\"from\":7,\"to\":4,\"weight\":1.5,\"born\":2},"
    "{\"marker\":12,\"from\":7,\"to\":7,\"weight\":0.25,\"born\":3},"
    "{\"marker\":13,\"from\":0,\"to\":7,\"weight\":-0.5,\"born\":3}]}";

START_TEST(test_compile_and_exact_steps)
{
    nb_genome *g = from_json(NET1);
    nb_net *net = NULL;
    nb_net_state *st = NULL;
    double in[2] = {0.3, -0.7}, y[6] = {0}, yn[6];
    int t;
    ck_assert_int_eq(nb_net_compile(g, &net, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_num_inputs(net), 2);
    ck_assert_int_eq(nb_net_num_outputs(net), 1);
    ck_assert_int_eq(nb_net_num_neurons(net), 6);
    ck_assert_int_eq(nb_net_num_conns(net), 6);
    ck_assert_int_eq(nb_net_state_create(net, &st, NULL, 0), NB_OK);
    /* after reset: zeros, biases 1 and +1 */
    ck_assert(nb_net_activations(st)[0] == 1.0 && nb_net_activations(st)[1] == 1.0);
    ck_assert(nb_net_outputs(st)[0] == 0.0);
    nb_net_state_set_side_bias(st, -1.0);
    y[0] = 1.0;
    y[1] = -1.0;
    for (t = 0; t < 5; t++) {
        in[0] = 0.3 * (t + 1);
        /* reference: inputs of this step overwrite their slots, then all others from y(t) */
        y[2] = in[0];
        y[3] = in[1];
        memcpy(yn, y, sizeof y);
        yn[4] = nb__net_sigmoid(0.5 * y[2] + -1.0 * y[1] + 1.5 * y[5]);
        yn[5] = nb__net_sigmoid(2.0 * y[3] + 0.25 * y[5] + -0.5 * y[0]);
        memcpy(y, yn, sizeof y);
        nb_net_step(st, in);
        ck_assert(memcmp(nb_net_activations(st), y, sizeof y) == 0);
        ck_assert(nb_net_outputs(st)[0] == y[4]);
    }
    /* first step exactly: input seen by the output at once, the hidden path one step later */
    nb_net_state_reset(st);
    ck_assert(nb_net_activations(st)[1] == -1.0); /* reset keeps the side bias */
    in[0] = 1.0;
    in[1] = 1.0;
    nb_net_step(st, in);
    ck_assert(fabs(nb_net_outputs(st)[0] - sig(0.5 + 1.0)) < 1e-15); /* h was 0 */
    ck_assert(fabs(nb_net_activations(st)[5] - sig(2.0 - 0.5)) < 1e-15);
    nb_net_step(st, in);
    ck_assert(fabs(nb_net_outputs(st)[0] - sig(0.5 + 1.0 + 1.5 * sig(1.5))) < 1e-15);
    nb_net_state_destroy(st);
    nb_net_destroy(net);
    nb_genome_destroy(g);
}
END_TEST

START_TEST(test_unconnected_neuron_is_half)
{
    /* output 4 has no incoming connection (0.5 from the first step on); output 3 is fed by the
     * constant bias and the input; hidden neuron 5 by nothing but feeds output 3 (so output 3
     * sees 0 at the first step and 0.5 from the second) */
    const char *j =
        "{\"schema\":\"neatbiped.genome\",\"version\":1,\"num_inputs\":1,\"num_outputs\":2,\"nodes\":["
        "{\"marker\":0,\"kind\":\"bias\",\"born\":0},{\"marker\":1,\"kind\":\"bias\",\"born\":0},"
        "{\"marker\":2,\"kind\":\"input\",\"born\":0},{\"marker\":3,\"kind\":\"output\",\"born\":0},"
        "{\"marker\":4,\"kind\":\"output\",\"born\":0},{\"marker\":5,\"kind\":\"hidden\",\"born\":0}],"
        "\"conns\":[{\"marker\":0,\"from\":0,\"to\":3,\"weight\":0.75,\"born\":0},"
        "{\"marker\":1,\"from\":2,\"to\":3,\"weight\":-2,\"born\":0},"
        "{\"marker\":2,\"from\":5,\"to\":3,\"weight\":3,\"born\":0}]}";
    nb_genome *g = NULL;
    nb_net *net = NULL;
    nb_net_state *st = NULL;
    const double in[1] = {0.25};
    char msg[256];
    ck_assert_msg(nb_genome_from_json(j, &g, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_net_compile(g, &net, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_state_create(net, &st, NULL, 0), NB_OK);
    nb_net_step(st, in);
    ck_assert(nb_net_outputs(st)[1] == 0.5);
    ck_assert(nb_net_outputs(st)[0] == nb__net_sigmoid(0.75 * 1.0 + -2.0 * 0.25 + 3.0 * 0.0));
    nb_net_step(st, in);
    ck_assert(nb_net_outputs(st)[1] == 0.5);
    ck_assert(nb_net_outputs(st)[0] == nb__net_sigmoid(0.75 * 1.0 + -2.0 * 0.25 + 3.0 * 0.5));
    nb_net_state_destroy(st);
    nb_net_destroy(net);
    nb_genome_destroy(g);
}
END_TEST

START_TEST(test_sigmoid_accuracy)
{
    /* the step's logistic against libm over [-60, 60] and at the extremes */
    double x, worst = 0.0;
    for (x = -60.0; x <= 60.0; x += 0.001) {
        double a = nb__net_sigmoid(x), b = sig(x);
        double rel = fabs(a - b) / b;
        if (rel > worst)
            worst = rel;
    }
    ck_assert_msg(worst < 1e-15, "worst relative error %g", worst);
    ck_assert(nb__net_sigmoid(0.0) == 0.5);
    ck_assert(nb__net_sigmoid(800.0) == 1.0);
    ck_assert(nb__net_sigmoid(-800.0) >= 0.0 && nb__net_sigmoid(-800.0) < 1e-300);
    ck_assert(nb__net_sigmoid(-700.0) > 0.0);
}
END_TEST

START_TEST(test_vector_and_scalar_paths_agree)
{
    /* 9 non-input neurons (2 vector blocks + a tail of 1): every neuron exactly sigma(sum) */
    char j[8192];
    size_t at = 0;
    int i, k = 0;
    nb_genome *g;
    nb_net *net = NULL;
    nb_net_state *st = NULL;
    double in[1] = {0.7};
    const double *a;
    at += (size_t)sprintf(j + at, "{\"schema\":\"neatbiped.genome\",\"version\":1,\"num_inputs\":1,\"num_outputs\":2,\"nodes\":["
                                  "{\"marker\":0,\"kind\":\"bias\",\"born\":0},{\"marker\":1,\"kind\":\"bias\",\"born\":0},"
                                  "{\"marker\":2,\"kind\":\"input\",\"born\":0},{\"marker\":3,\"kind\":\"output\",\"born\":0},"
                                  "{\"marker\":4,\"kind\":\"output\",\"born\":0}");
    for (i = 5; i < 12; i++)
        at += (size_t)sprintf(j + at, ",{\"marker\":%d,\"kind\":\"hidden\",\"born\":1}", i);
    at += (size_t)sprintf(j + at, "],\"conns\":[");
    for (i = 3; i < 12; i++) {
        at += (size_t)sprintf(j + at, "%s{\"marker\":%d,\"from\":2,\"to\":%d,\"weight\":%.17g,\"born\":0}", k ? "," : "", k,
                              i, (i - 7) * 3.7);
        k++;
        at += (size_t)sprintf(j + at, ",{\"marker\":%d,\"from\":0,\"to\":%d,\"weight\":%.17g,\"born\":0}", k, i, 0.1 * i);
        k++;
    }
    sprintf(j + at, "]}");
    g = from_json(j);
    ck_assert_int_eq(nb_net_compile(g, &net, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_state_create(net, &st, NULL, 0), NB_OK);
    nb_net_step(st, in);
    a = nb_net_activations(st);
    for (i = 3; i < 12; i++)
        ck_assert_msg(a[i] == nb__net_sigmoid((i - 7) * 3.7 * 0.7 + 0.1 * i * 1.0), "neuron %d", i);
    nb_net_state_destroy(st);
    nb_net_destroy(net);
    nb_genome_destroy(g);
}
END_TEST

/* A random genome as JSON: ni inputs, no outputs, nh hidden, nc connections (distinct pairs,
 * self-loops allowed), weights of scale wscale, markers in a shuffled order so the connection
 * order differs from the (from, to) order. Deterministic in seed. */
static nb_genome *random_genome(uint64_t seed, int ni, int no, int nh, int nc, double wscale)
{
    size_t cap = 256 + (size_t)(ni + no + nh) * 64 + (size_t)nc * 128, at = 0;
    char *j = malloc(cap);
    int n = 2 + ni + no + nh, i, made = 0, tries = 0;
    unsigned char *used = calloc((size_t)n * (size_t)n, 1);
    uint64_t x = seed * 0x9E3779B97F4A7C15ull + 1;
    nb_genome *g;
    ck_assert_ptr_nonnull(j);
    ck_assert_ptr_nonnull(used);
    at += (size_t)sprintf(j + at, "{\"schema\":\"neatbiped.genome\",\"version\":1,\"num_inputs\":%d,\"num_outputs\":%d,\"nodes\":[", ni, no);
    for (i = 0; i < n; i++)
        at += (size_t)sprintf(j + at, "%s{\"marker\":%d,\"kind\":\"%s\",\"born\":0}", i ? "," : "", i < 2 + ni + no ? i : i * 3,
                              i < 2 ? "bias" : i < 2 + ni ? "input" : i < 2 + ni + no ? "output" : "hidden");
    at += (size_t)sprintf(j + at, "],\"conns\":[");
    while (made < nc && tries++ < nc * 50) {
        int from, to, mf, mt;
        x ^= x << 13; x ^= x >> 7; x ^= x << 17;
        from = (int)(x % (uint64_t)n);
        to = 2 + ni + (int)((x >> 20) % (uint64_t)(n - 2 - ni));
        if (used[from * n + to])
            continue;
        used[from * n + to] = 1;
        mf = from < 2 + ni + no ? from : from * 3;
        mt = to < 2 + ni + no ? to : to * 3;
        at += (size_t)sprintf(j + at, "%s{\"marker\":%d,\"from\":%d,\"to\":%d,\"weight\":%.17g,\"born\":0}", made ? "," : "",
                              (int)((x >> 40) % 1000000) * 64 + made, mf, mt,
                              wscale * (((double)((x >> 8) % 20001) - 10000.0) / 10000.0));
        made++;
    }
    sprintf(j + at, "]}");
    g = from_json(j);
    free(j);
    free(used);
    return g;
}

/* Reference step straight from the definition: per neuron, its connections in genome order. */
static void reference_step(const nb_genome *g, double *y, double side, const double *in)
{
    int n = nb_genome_num_nodes(g), ni = nb_genome_num_inputs(g), i, k;
    double *s = calloc((size_t)n, sizeof *s);
    ck_assert_ptr_nonnull(s);
    y[0] = 1.0;
    y[1] = side;
    for (i = 0; i < ni; i++)
        y[2 + i] = in[i];
    for (k = 0; k < nb_genome_num_conns(g); k++) {
        nb_conn_info c;
        nb_genome_conn(g, k, &c, NULL, 0);
        s[c.to] += c.weight * y[c.from];
    }
    for (i = 2 + ni; i < n; i++)
        s[i] = nb__net_sigmoid(s[i]);
    memcpy(y + 2 + ni, s + 2 + ni, (size_t)(n - 2 - ni) * sizeof *y);
    free(s);
}

START_TEST(test_every_path_bit_identical)
{
    /* sizes around the block width (4) and the sorting chunk (128), weights small to huge (the
     * clamp region), every SIMD path this CPU has against the scalar path and the definition */
    static const int shape[][5] = {
        {1, 1, 0, 2, 1}, {2, 1, 1, 6, 2}, {3, 2, 3, 20, 3}, {6, 4, 18, 100, 4}, {11, 6, 25, 160, 5},
        {5, 3, 7, 0, 6}, {4, 2, 140, 900, 7}, {2, 2, 300, 1500, 8}, {0, 5, 2, 12, 9},
    };
    static const double scales[] = {0.5, 3.0, 40.0, 2000.0};
    int si, wi, path, t, paths_seen = 0;
    for (si = 0; si < (int)(sizeof shape / sizeof shape[0]); si++)
        for (wi = 0; wi < 4; wi++) {
            nb_genome *g = random_genome((uint64_t)(shape[si][4] * 10 + wi), shape[si][0], shape[si][1], shape[si][2],
                                         shape[si][3], scales[wi]);
            nb_net *net = NULL;
            nb_net_state *ref = NULL, *st[4] = {NULL, NULL, NULL, NULL};
            int n = nb_genome_num_nodes(g), ni = nb_genome_num_inputs(g);
            double *y = calloc((size_t)n, sizeof *y), in[16];
            ck_assert_int_eq(nb_net_compile(g, &net, NULL, 0), NB_OK);
            ck_assert_int_eq(nb_net_state_create(net, &ref, NULL, 0), NB_OK);
            for (path = 0; path < 4; path++)
                ck_assert_int_eq(nb_net_state_create(net, &st[path], NULL, 0), NB_OK);
            nb_net_state_set_side_bias(ref, -1.0);
            for (path = 0; path < 4; path++)
                nb_net_state_set_side_bias(st[path], -1.0);
            y[0] = 1.0;
            y[1] = -1.0;
            for (t = 0; t < 12; t++) {
                int i;
                for (i = 0; i < ni; i++)
                    in[i] = sin(1.0 + t * 0.7 + i) * (t % 5 == 4 ? 1e3 : 1.5);
                reference_step(g, y, -1.0, in);
                nb_net_step(ref, in);
                ck_assert_msg(memcmp(nb_net_activations(ref), y, (size_t)n * sizeof *y) == 0,
                              "shape %d scale %g step %d: nb_net_step differs from the definition", si, scales[wi], t);
                for (path = 0; path < 4; path++) {
                    if (!nb__net_step_path(st[path], in, path))
                        continue;
                    if (si == 0 && wi == 0 && t == 0)
                        paths_seen++;
                    ck_assert_msg(memcmp(nb_net_activations(st[path]), y, (size_t)n * sizeof *y) == 0,
                                  "shape %d scale %g step %d: path %d differs", si, scales[wi], t, path);
                }
            }
            for (path = 0; path < 4; path++)
                nb_net_state_destroy(st[path]);
            nb_net_state_destroy(ref);
            nb_net_destroy(net);
            nb_genome_destroy(g);
            free(y);
        }
    fprintf(stderr, "net: %d step paths checked bit for bit\n", paths_seen);
    ck_assert_int_ge(paths_seen, 1);
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
    ck_assert_int_ge(paths_seen, 3); /* scalar, SSE2 baseline and AVX2 at least on any x86-64 CI box */
#endif
}
END_TEST

START_TEST(test_sigmoid_clamp_values)
{
    /* the SIMD path replaces lanes beyond the clamp by the scalar values at the clamp points */
    const char *j =
        "{\"schema\":\"neatbiped.genome\",\"version\":1,\"num_inputs\":1,\"num_outputs\":4,\"nodes\":["
        "{\"marker\":0,\"kind\":\"bias\",\"born\":0},{\"marker\":1,\"kind\":\"bias\",\"born\":0},"
        "{\"marker\":2,\"kind\":\"input\",\"born\":0},{\"marker\":3,\"kind\":\"output\",\"born\":0},"
        "{\"marker\":4,\"kind\":\"output\",\"born\":0},{\"marker\":5,\"kind\":\"output\",\"born\":0},"
        "{\"marker\":6,\"kind\":\"output\",\"born\":0}],\"conns\":["
        "{\"marker\":0,\"from\":2,\"to\":3,\"weight\":1,\"born\":0},{\"marker\":1,\"from\":2,\"to\":4,\"weight\":-1,\"born\":0},"
        "{\"marker\":2,\"from\":2,\"to\":5,\"weight\":0.5,\"born\":0},{\"marker\":3,\"from\":2,\"to\":6,\"weight\":-0.5,\"born\":0}]}";
    static const double xs[] = {0.0, 707.9, 708.0, 708.1, 709.0, 745.0, 800.0, 1e10, 1e300};
    nb_genome *g = from_json(j);
    nb_net *net = NULL;
    nb_net_state *st = NULL;
    int i, k;
    ck_assert_int_eq(nb_net_compile(g, &net, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_state_create(net, &st, NULL, 0), NB_OK);
    for (i = 0; i < (int)(sizeof xs / sizeof xs[0]); i++) {
        double x = xs[i], want[4] = {nb__net_sigmoid(x), nb__net_sigmoid(-x), nb__net_sigmoid(0.5 * x),
                                     nb__net_sigmoid(-0.5 * x)};
        nb_net_step(st, &x);
        for (k = 0; k < 4; k++)
            ck_assert_msg(memcmp(&nb_net_outputs(st)[k], &want[k], sizeof want[k]) == 0, "x = %g, output %d: %.17g vs %.17g", x,
                          k, nb_net_outputs(st)[k], want[k]);
    }
    ck_assert(nb__net_sigmoid(1e300) == 1.0);
    ck_assert(nb__net_sigmoid(-1e300) == nb__net_sigmoid(-708.0));
    ck_assert(nb__net_sigmoid(-708.0) > 3.3e-308 && nb__net_sigmoid(-708.0) < 3.31e-308);
    nb_net_state_destroy(st);
    nb_net_destroy(net);
    nb_genome_destroy(g);
}
END_TEST

START_TEST(test_compile_into_caller_memory)
{
    nb_genome *g = random_genome(77, 6, 4, 30, 160, 2.0);
    nb_net *a = NULL, *b = (nb_net *)g;
    nb_net_state *sa = NULL, *sb = NULL;
    static double buf[8192];
    char *mem = (char *)buf, msg[256];
    size_t need = 0, need2 = 0;
    double in[6] = {0.1, 0.2, -0.3, 0.4, 0.5, -0.6};
    int off, t;
    ck_assert_int_eq(nb_net_compiled_size(g, &need, NULL, 0), NB_OK);
    ck_assert_uint_gt(need, 0);
    ck_assert_uint_le(need + 8, sizeof buf);
    ck_assert_int_eq(nb_net_compiled_size(g, &need2, NULL, 0), NB_OK);
    ck_assert_uint_eq(need, need2);
    ck_assert_int_eq(nb_net_compile(g, &a, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_state_create(a, &sa, NULL, 0), NB_OK);
    for (off = 0; off < 8; off++) {
        long before, after;
        nb_status s;
        /* too small by one byte: NB_ERR_BUFFER, out NULL, the size in the message */
        b = (nb_net *)g;
        msg[0] = 0;
        ck_assert_int_eq(nb_net_compile_into(g, mem + off, need - 1, &b, msg, sizeof msg), NB_ERR_BUFFER);
        ck_assert_ptr_null(b);
        {
            char want[64];
            snprintf(want, sizeof want, "%lu needed", (unsigned long)need);
            ck_assert_msg(strstr(msg, want) != NULL, "%s", msg);
        }
        /* exactly the size: works at every alignment, allocates nothing */
        memset(buf, 0xA5, sizeof buf);
        before = nb_test_alloc_count();
        s = nb_net_compile_into(g, mem + off, need, &b, NULL, 0);
        after = nb_test_alloc_count();
        ck_assert_int_eq(s, NB_OK);
        ck_assert_int_eq(after - before, 0);
        ck_assert_ptr_nonnull(b);
        ck_assert((char *)b >= mem + off && (char *)b < mem + off + need);
        ck_assert_int_eq(nb_net_num_neurons(b), nb_net_num_neurons(a));
        ck_assert_int_eq(nb_net_num_conns(b), nb_net_num_conns(a));
        ck_assert_int_eq(nb_net_num_inputs(b), 6);
        ck_assert_int_eq(nb_net_num_outputs(b), 4);
        ck_assert_uint_eq(nb_net_state_size(b), nb_net_state_size(a));
        ck_assert_int_eq(nb_net_state_create(b, &sb, NULL, 0), NB_OK);
        nb_net_state_reset(sa);
        for (t = 0; t < 50; t++) {
            in[0] = sin(t * 0.3);
            nb_net_step(sa, in);
            nb_net_step(sb, in);
            ck_assert(memcmp(nb_net_activations(sa), nb_net_activations(sb),
                             (size_t)nb_net_num_neurons(a) * sizeof(double)) == 0);
        }
        nb_net_state_destroy(sb);
        nb_net_destroy(b); /* caller memory: a no-op, the net stays usable */
        ck_assert_int_eq(nb_net_num_conns(b), nb_net_num_conns(a));
    }
    /* bad arguments */
    ck_assert_int_eq(nb_net_compiled_size(NULL, &need2, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_net_compiled_size(g, NULL, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_net_compile_into(NULL, mem, need, &b, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(b);
    ck_assert_int_eq(nb_net_compile_into(g, NULL, need, &b, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_net_compile_into(g, mem, need, NULL, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_net_compile_into(g, mem, 0, &b, NULL, 0), NB_ERR_BUFFER);
    nb_net_state_destroy(sa);
    nb_net_destroy(a);
    nb_genome_destroy(g);
}
END_TEST

/* nb_net_compile_with (the connections grouped by target once) and nb_net_compile_into_with (a pass
 * over every connection per chunk of neurons, allocating nothing) under options o (NULL: the
 * defaults) give nets that step the same bits. */
static void compile_paths_agree(const nb_genome *g, const nb_net_options *o)
{
    nb_net *a = NULL, *b = NULL;
    nb_net_state *sa = NULL, *sb = NULL;
    size_t need = 0;
    void *mem;
    double in[6] = {0.3, -0.2, 0.1, 0.7, -0.5, 0.05};
    int t;
    ck_assert_int_eq(nb_net_compile_with(g, o, &a, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_compiled_size(g, &need, NULL, 0), NB_OK);
    mem = malloc(need);
    ck_assert_ptr_nonnull(mem);
    ck_assert_int_eq(nb_net_compile_into_with(g, o, mem, need, &b, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_state_create(a, &sa, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_state_create(b, &sb, NULL, 0), NB_OK);
    for (t = 0; t < 40; t++) {
        in[1] = cos(t * 0.7);
        nb_net_step(sa, in);
        nb_net_step(sb, in);
        ck_assert(memcmp(nb_net_activations(sa), nb_net_activations(sb), (size_t)nb_net_num_neurons(a) * sizeof(double)) == 0);
    }
    nb_net_state_destroy(sa);
    nb_net_state_destroy(sb);
    nb_net_destroy(a);
    free(mem);
}

/* Across many chunks, with the defaults and with options (steepness folded into the weights, two
 * cycles a step). */
START_TEST(test_compile_paths_agree_and_scale)
{
    nb_genome *g = random_genome(91, 6, 4, 700, 5000, 2.0);
    nb_net_options o;
    compile_paths_agree(g, NULL);
    nb_net_options_default(&o);
    o.steepness = 2.5;
    o.cycles = 2;
    compile_paths_agree(g, &o);
    nb_genome_destroy(g);
}
END_TEST

START_TEST(test_compile_into_tiny_nets)
{
    /* no inputs, no hidden neurons, one output fed only by the two biases: sizes exact, nets work */
    nb_neat_config c;
    nb_genome *g = NULL;
    nb_net *net = NULL;
    nb_net_state *st = NULL;
    double mem[512];
    size_t need = 0;
    nb_neat_config_default(&c);
    c.num_inputs = 0;
    c.num_outputs = 1;
    ck_assert_int_eq(nb_genome_create_minimal(&c, 3, &g, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_compiled_size(g, &need, NULL, 0), NB_OK);
    ck_assert_uint_le(need, sizeof mem);
    ck_assert_int_eq(nb_net_compile_into(g, mem, sizeof mem, &net, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_state_create(net, &st, NULL, 0), NB_OK);
    nb_net_step(st, NULL);
    {
        nb_conn_info a, b;
        nb_genome_conn(g, 0, &a, NULL, 0);
        nb_genome_conn(g, 1, &b, NULL, 0);
        ck_assert(nb_net_outputs(st)[0] == nb__net_sigmoid(a.weight * 1.0 + b.weight * 1.0));
    }
    nb_net_state_destroy(st);
    nb_genome_destroy(g);
}
END_TEST

START_TEST(test_state_in_host_memory_no_alloc)
{
    nb_genome *g = from_json(NET1);
    nb_net *net = NULL;
    nb_net_state *st = NULL, *st2 = NULL;
    double mem[64], in[2] = {0.5, 0.25};
    size_t need;
    long before;
    int i;
    ck_assert_int_eq(nb_net_compile(g, &net, NULL, 0), NB_OK);
    need = nb_net_state_size(net);
    ck_assert_uint_ge(need, 2 * 6 * sizeof(double));
    ck_assert_uint_le(need, sizeof mem);
    ck_assert_int_eq(nb_net_state_init(net, mem, need - 1, &st, NULL, 0), NB_ERR_BUFFER);
    ck_assert_ptr_null(st);
    ck_assert_int_eq(nb_net_state_init(net, (char *)mem + 1, need, &st, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_net_state_init(NULL, mem, need, &st, NULL, 0), NB_ERR_INVALID_ARG);
    {
        /* no ck_assert inside the window: Check itself may allocate when it records a mark point */
        nb_status s;
        long after;
        before = nb_test_alloc_count();
        s = nb_net_state_init(net, mem, need, &st, NULL, 0);
        for (i = 0; i < 10000; i++)
            nb_net_step(st, in);
        nb_net_state_reset(st);
        nb_net_state_set_side_bias(st, -1.0);
        (void)nb_net_outputs(st);
        after = nb_test_alloc_count();
        ck_assert_int_eq(s, NB_OK);
        ck_assert_int_eq(after - before, 0);
        ck_assert_ptr_eq(st, (void *)mem);
    }
    /* a second state of the same (shared, immutable) net is independent */
    ck_assert_int_eq(nb_net_state_create(net, &st2, NULL, 0), NB_OK);
    nb_net_step(st2, in);
    nb_net_state_reset(st);
    nb_net_state_set_side_bias(st, 1.0);
    nb_net_step(st, in);
    ck_assert(memcmp(nb_net_activations(st), nb_net_activations(st2), 6 * sizeof(double)) == 0);
    nb_net_state_destroy(st2);
    nb_net_state_destroy(st); /* host memory: a no-op */
    nb_net_state_destroy(NULL);
    nb_net_destroy(net);
    nb_net_destroy(NULL);
    nb_genome_destroy(g);
}
END_TEST

START_TEST(test_compile_errors_and_oom)
{
    nb_genome *g = from_json(NET1);
    nb_net *net = (nb_net *)g;
    long n;
    int ok = 0;
    ck_assert_int_eq(nb_net_compile(NULL, &net, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(net);
    ck_assert_int_eq(nb_net_compile(g, NULL, NULL, 0), NB_ERR_INVALID_ARG);
    for (n = 1; n < 20 && !ok; n++) {
        nb_status s;
        nb_test_alloc_fail_after(n);
        s = nb_net_compile(g, &net, NULL, 0);
        nb_test_alloc_fail_after(0);
        if (s == NB_OK)
            ok = 1;
        else {
            ck_assert_int_eq(s, NB_ERR_NOMEM);
            ck_assert_ptr_null(net);
        }
    }
    ck_assert(ok);
    nb_net_destroy(net);
    nb_genome_destroy(g);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("net");
    TCase *tc = tcase_create("runtime");
    SRunner *sr;
    int nf;
    tcase_add_test(tc, test_compile_and_exact_steps);
    tcase_add_test(tc, test_unconnected_neuron_is_half);
    tcase_add_test(tc, test_sigmoid_accuracy);
    tcase_add_test(tc, test_vector_and_scalar_paths_agree);
    tcase_add_test(tc, test_every_path_bit_identical);
    tcase_add_test(tc, test_sigmoid_clamp_values);
    tcase_add_test(tc, test_compile_into_caller_memory);
    tcase_add_test(tc, test_compile_paths_agree_and_scale);
    tcase_add_test(tc, test_compile_into_tiny_nets);
    tcase_add_test(tc, test_state_in_host_memory_no_alloc);
    tcase_add_test(tc, test_compile_errors_and_oom);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf == 0 ? 0 : 1;
}
