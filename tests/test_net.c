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

double nb__net_sigmoid(double z); /* hidden helper, linkable from the static library */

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
    ck_assert_int_eq(nb_net_state_create(net, &st), NB_OK);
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
    nb_neat_config c;
    nb_genome *g = NULL;
    nb_net *net = NULL;
    nb_net_state *st = NULL;
    nb_neat_config_default(&c);
    c.num_inputs = 0;
    c.num_outputs = 2;
    ck_assert_int_eq(nb_genome_create_minimal(&c, 1, &g, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_compile(g, &net, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_net_state_create(net, &st), NB_OK);
    nb_net_step(st, NULL);
    {
        nb_conn_info a, b;
        nb_genome_conn(g, 0, &a);
        nb_genome_conn(g, 1, &b);
        ck_assert(nb_net_outputs(st)[0] == nb__net_sigmoid(a.weight * 1.0 + b.weight * 1.0));
    }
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
    ck_assert_int_eq(nb_net_state_create(net, &st), NB_OK);
    nb_net_step(st, in);
    a = nb_net_activations(st);
    for (i = 3; i < 12; i++)
        ck_assert_msg(a[i] == nb__net_sigmoid((i - 7) * 3.7 * 0.7 + 0.1 * i * 1.0), "neuron %d", i);
    nb_net_state_destroy(st);
    nb_net_destroy(net);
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
    ck_assert_int_eq(nb_net_state_init(net, mem, need - 1, &st), NB_ERR_BUFFER);
    ck_assert_ptr_null(st);
    ck_assert_int_eq(nb_net_state_init(net, (char *)mem + 1, need, &st), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_net_state_init(NULL, mem, need, &st), NB_ERR_INVALID_ARG);
    {
        /* no ck_assert inside the window: Check itself may allocate when it records a mark point */
        nb_status s;
        long after;
        before = nb_test_alloc_count();
        s = nb_net_state_init(net, mem, need, &st);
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
    ck_assert_int_eq(nb_net_state_create(net, &st2), NB_OK);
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
    tcase_add_test(tc, test_state_in_host_memory_no_alloc);
    tcase_add_test(tc, test_compile_errors_and_oom);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf == 0 ? 0 : 1;
}
