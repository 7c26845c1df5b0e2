/* NEAT on pole balancing with velocities (the Markovian tasks of Stanley & Miikkulainen 2002,
 * section 4.2 and Table 1) with libneatbiped.
 *
 *   build/bin/pole [--task single|double] [--seed S] [--config FILE] [--pop N] [--max-gens G]
 *                  [--max-steps N] [--json]
 *   build/bin/pole --task T --physics STEPS   prints the cart's state after STEPS control steps at a
 *                  constant output of 0.55 (a check that bench/pole_neat_python.py simulates the same)
 *   (defaults: double, seed 1, data/configs/stanley2002-pole.json's values built in, at most 500
 *   generations, success at 100,000 steps)
 *
 * Physics (Wieland's cart with one or two poles, as in Stanley's NEAT C++ release and Gomez &
 * Miikkulainen's ESP code): cart 1 kg on a 4.8 m track; long pole 1 m (half-length 0.5 m),
 * 0.1 kg; short pole 0.1 m (half-length 0.05 m), 0.01 kg; pole-hinge friction 2e-6, g = 9.8 m/s^2;
 * fourth-order Runge-Kutta with 0.01 s steps, two per control step (0.02 s); the force is
 * 10 N * (2y - 1) for the network's output y in (0, 1). Start: everything 0 but the long pole at
 * 0.07 rad (4.0 degrees; Stanley's code). Failure when |x| > 2.4 m or a pole is beyond 36 degrees
 * (0.628329 rad); success after max_steps control steps. The single-pole task is the same cart
 * with the long pole only.
 * Network inputs, scaled as Stanley's: x/4.8, x'/2, theta1/0.52, theta1'/2 (, theta2/0.52,
 * theta2'/2); the constant bias is node 0. One nb_net_step per control step under the config's
 * net_steepness and net_cycles.
 * Fitness: the number of control steps balanced (Stanley's). "evaluations" counts the networks
 * evaluated up to and including the first solver (index order), as near as we can come to the count
 * behind S&M 2002's Table 1 (NEAT C++: pop_size * (gen - 1) + the winner's genome id, its index
 * among its species' children, so a little lower); "generation_evals"
 * every network of the generations up to and including the solver's (G x pop_size; the rest of
 * the solver's generation is not simulated). Unsolved: both are the evaluations used.
 * Prints progress, or with --json ONE line:
 *   {"task":"double","seed":S,"solved":true,"generations":G,"evaluations":E,"nodes":N,"conns":C,
 *    "generation_evals":F}
 * Exit status: 0 solved, 3 not solved, 1 error, 2 bad usage. */
#include <neatbiped/io.h>
#include <neatbiped/neat.h>
#include <neatbiped/net.h>

#include "cli.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MUP 0.000002
#define GRAVITY -9.8
#define MASSCART 1.0
#define MASSPOLE_1 0.1
#define MASSPOLE_2 0.01
#define LENGTH_1 0.5  /* half-lengths */
#define LENGTH_2 0.05
#define FORCE_MAG 10.0
#define TAU 0.01
#define FAIL_ANGLE 0.628329 /* 36 degrees */

typedef struct cart {
    int poles;       /* 1 or 2 */
    double s[6];     /* x, x', theta1, theta1', theta2, theta2' */
} cart;

/* Wieland's equations: the accelerations into d[1], d[3], d[5] (d[0], d[2], d[4] set by the caller) */
static void derivs(const cart *c, double action, const double *st, double *d)
{
    double force = (action - 0.5) * FORCE_MAG * 2.0;
    double ct1 = cos(st[2]), st1 = sin(st[2]), gst1 = GRAVITY * st1;
    double ml1 = LENGTH_1 * MASSPOLE_1, t1 = MUP * st[3] / ml1;
    double fi1 = ml1 * st[3] * st[3] * st1 + 0.75 * MASSPOLE_1 * ct1 * (t1 + gst1);
    double mi1 = MASSPOLE_1 * (1.0 - 0.75 * ct1 * ct1);
    if (c->poles == 2) {
        double ct2 = cos(st[4]), st2 = sin(st[4]), gst2 = GRAVITY * st2;
        double ml2 = LENGTH_2 * MASSPOLE_2, t2 = MUP * st[5] / ml2;
        double fi2 = ml2 * st[5] * st[5] * st2 + 0.75 * MASSPOLE_2 * ct2 * (t2 + gst2);
        double mi2 = MASSPOLE_2 * (1.0 - 0.75 * ct2 * ct2);
        d[1] = (force + fi1 + fi2) / (mi1 + mi2 + MASSCART);
        d[3] = -0.75 * (d[1] * ct1 + gst1 + t1) / LENGTH_1;
        d[5] = -0.75 * (d[1] * ct2 + gst2 + t2) / LENGTH_2;
    } else {
        d[1] = (force + fi1) / (mi1 + MASSCART);
        d[3] = -0.75 * (d[1] * ct1 + gst1 + t1) / LENGTH_1;
        d[5] = 0.0;
    }
}

static void deriv_full(const cart *c, double action, const double *st, double *d)
{
    d[0] = st[1];
    d[2] = st[3];
    d[4] = st[5];
    derivs(c, action, st, d);
}

/* one RK4 step of TAU */
static void rk4(const cart *c, double action, double *y)
{
    double k1[6], k2[6], k3[6], k4[6], t[6];
    int i;
    deriv_full(c, action, y, k1);
    for (i = 0; i < 6; i++) t[i] = y[i] + 0.5 * TAU * k1[i];
    deriv_full(c, action, t, k2);
    for (i = 0; i < 6; i++) t[i] = y[i] + 0.5 * TAU * k2[i];
    deriv_full(c, action, t, k3);
    for (i = 0; i < 6; i++) t[i] = y[i] + TAU * k3[i];
    deriv_full(c, action, t, k4);
    for (i = 0; i < 6; i++) y[i] += TAU / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

static int failed(const cart *c)
{
    return c->s[0] < -2.4 || c->s[0] > 2.4 || c->s[2] < -FAIL_ANGLE || c->s[2] > FAIL_ANGLE ||
           (c->poles == 2 && (c->s[4] < -FAIL_ANGLE || c->s[4] > FAIL_ANGLE));
}

/* Steps balanced (0 .. max_steps) by the genome's network. */
static long balance(const nb_genome *g, const nb_net_options *opt, int poles, long max_steps, void *mem, size_t mem_size)
{
    nb_net *net;
    nb_net_state *st;
    cart c;
    long steps = 0;
    double in[6];
    if (nb_net_compile_with(g, opt, &net, NULL, 0) != NB_OK)
        return 0;
    if (nb_net_state_size(net) > mem_size || nb_net_state_init(net, mem, mem_size, &st, NULL, 0) != NB_OK) {
        nb_net_destroy(net);
        return 0;
    }
    memset(&c, 0, sizeof c);
    c.poles = poles;
    c.s[2] = 0.07;
    while (steps < max_steps) {
        double y;
        in[0] = c.s[0] / 4.8;
        in[1] = c.s[1] / 2.0;
        in[2] = c.s[2] / 0.52;
        in[3] = c.s[3] / 2.0;
        in[4] = c.s[4] / 0.52;
        in[5] = c.s[5] / 2.0;
        nb_net_step(st, in);
        y = nb_net_outputs(st)[0];
        rk4(&c, y, c.s);
        rk4(&c, y, c.s);
        if (failed(&c))
            break;
        steps++;
    }
    nb_net_destroy(net);
    return steps;
}

/* data/configs/stanley2002-pole.json's values (kept in step with it; tests/test_pole.c compares) */
static void pole_config(nb_neat_config *c, int poles)
{
    nb_neat_config_default(c);
    c->pop_size = 150;
    c->num_inputs = 2 * poles + 2;
    c->num_outputs = 1;
    c->init_weight_range = 1.0;
    c->weight_mutate_prob = 0.8;
    c->weight_replace_prob = 0.1;
    c->weight_replace_range = 2.5;
    c->weight_new_gene_factor = 1.0;
    c->weight_max = 8.0;
    c->add_node_prob = 0.03;
    c->add_conn_prob = 0.05;
    c->self_loop_fraction = 0.0;
    c->remove_conn_prob = 0.0;
    c->crossover_prob = 0.75;
    c->interspecies_prob = 0.001;
    c->compat_threshold = 5.0;
    c->new_species_bonus = 0.0;
    c->new_species_bonus_gens = 0;
    c->elitism = 1;
    c->survival_fraction = 0.2;
    c->stagnation_gens = 15;
    c->weight_perturb_prob = 0.9;
    c->elitism_min_size = 6;
    c->compat_form = 1;
    c->compat_c1 = 1.0;
    c->compat_c2 = 1.0;
    c->compat_c3 = 0.4;
    c->compat_norm_min_genes = 20;
    c->weight_perturb_uniform = 1;
    c->weight_perturb_power = 0.5;
    c->allow_recurrent = 0;
    c->side_bias = 0;
    c->target_species_fixed = 1;
    c->net_steepness = 4.9;
    c->net_cycles = 1;
}

static void usage(FILE *f)
{
    fprintf(f, "usage: pole [--task single|double] [--seed S] [--config FILE] [--pop N] [--max-gens G]\n"
               "            [--max-steps N] [--json]    |    pole --task T --physics STEPS\n"
               "defaults: --task double --seed 1 --max-gens 500 --max-steps 100000; the config is\n"
               "data/configs/stanley2002-pole.json's values (built in); --config FILE loads a NEAT config on\n"
               "top, then num_inputs / num_outputs are set to the task's (4 or 6, 1) and --pop overrides\n"
               "pop_size. Exit status: 0 solved, 3 not solved, 1 error, 2 bad usage.\n");
}

int main(int argc, char **argv)
{
    uint64_t seed = 1;
    int json = 0, pop = 0, max_gens = 500, poles = 2, i, gen;
    long physics = 0;
    long max_steps = 100000, lv, evals = 0;
    const char *config = NULL;
    nb_neat_config cfg;
    nb_net_options opt;
    nb_pop *P;
    char msg[512];
    static double mem[1 << 16];

    cli_prog = "pole";
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
#define NEEDV if (!v) { fprintf(stderr, "pole: %s needs a value\n", a); return 2; } i++
        if (!strcmp(a, "--task")) {
            NEEDV;
            if (!strcmp(v, "single")) poles = 1;
            else if (!strcmp(v, "double")) poles = 2;
            else { fprintf(stderr, "pole: --task expects single or double, not '%s'\n", v); return 2; }
        }
        else if (!strcmp(a, "--seed")) { NEEDV; if (cli_u64(a, v, &seed)) return 2; }
        else if (!strcmp(a, "--json")) json = 1;
        else if (!strcmp(a, "--pop")) { NEEDV; if (cli_long(a, v, 2, 1000000, &lv)) return 2; pop = (int)lv; }
        else if (!strcmp(a, "--max-gens")) { NEEDV; if (cli_long(a, v, 1, 100000000, &lv)) return 2; max_gens = (int)lv; }
        else if (!strcmp(a, "--max-steps")) { NEEDV; if (cli_long(a, v, 1, 100000000, &lv)) return 2; max_steps = lv; }
        else if (!strcmp(a, "--config")) { NEEDV; config = v; }
        else if (!strcmp(a, "--physics")) { NEEDV; if (cli_long(a, v, 0, 100000000, &physics)) return 2; }
        else if (!strcmp(a, "--help") || !strcmp(a, "-h")) { usage(stdout); return 0; }
        else { fprintf(stderr, "pole: unknown option '%s'\n", a); usage(stderr); return 2; }
#undef NEEDV
    }
    if (physics) {
        cart c;
        long k;
        memset(&c, 0, sizeof c);
        c.poles = poles;
        c.s[2] = 0.07;
        for (k = 0; k < physics; k++) {
            rk4(&c, 0.55, c.s);
            rk4(&c, 0.55, c.s);
        }
        printf("%.17g %.17g %.17g %.17g %.17g %.17g\n", c.s[0], c.s[1], c.s[2], c.s[3], c.s[4], c.s[5]);
        return 0;
    }
    pole_config(&cfg, poles);
    if (config && nb_neat_config_load(config, &cfg, msg, sizeof msg) != NB_OK) {
        fprintf(stderr, "pole: %s\n", msg);
        return 2;
    }
    cfg.num_inputs = 2 * poles + 2;
    cfg.num_outputs = 1;
    if (pop) cfg.pop_size = pop;
    nb_net_options_from_config(&cfg, &opt);
    if (nb_pop_create(&cfg, seed, &P, msg, sizeof msg) != NB_OK) {
        fprintf(stderr, "pole: %s\n", msg);
        return 2;
    }
    for (gen = 0; gen < max_gens; gen++) {
        int solved_idx = -1;
        long best = -1;
        for (i = 0; i < nb_pop_size(P); i++) {
            long steps = solved_idx >= 0 ? 0 : balance(nb_pop_genome(P, i), &opt, poles, max_steps, mem, sizeof mem);
            evals++;
            nb_pop_set_fitness(P, i, (double)steps, NULL, 0);
            if (steps > best)
                best = steps;
            if (steps >= max_steps && solved_idx < 0)
                solved_idx = i;
        }
        if (solved_idx >= 0) {
            const nb_genome *g = nb_pop_genome(P, solved_idx);
            long to_solver = evals - nb_pop_size(P) + solved_idx + 1;
            if (json)
                printf("{\"task\":\"%s\",\"seed\":%llu,\"solved\":true,\"generations\":%d,\"evaluations\":%ld,\"nodes\":%d,"
                       "\"conns\":%d,\"generation_evals\":%ld}\n", poles == 2 ? "double" : "single", (unsigned long long)seed,
                       gen + 1, to_solver, nb_genome_num_nodes(g), nb_genome_num_conns(g), evals);
            else
                printf("seed %llu: solved in generation %d (%ld evaluations to the solver), %d nodes, %d connections\n",
                       (unsigned long long)seed, gen + 1, to_solver, nb_genome_num_nodes(g), nb_genome_num_conns(g));
            nb_pop_destroy(P);
            return 0;
        }
        if (nb_pop_advance(P, msg, sizeof msg) != NB_OK) {
            fprintf(stderr, "pole: %s\n", msg);
            nb_pop_destroy(P);
            return 1;
        }
        if (!json) {
            nb_pop_stats s;
            nb_pop_stats_get(P, &s, NULL, 0);
            printf("gen %3d best %6ld mean %9.1f species %2d threshold %.4f nodes %.2f conns %.2f\n", s.generation, best,
                   s.mean_fitness, s.num_species, s.compat_threshold, s.mean_nodes, s.mean_conns);
        }
    }
    if (json)
        printf("{\"task\":\"%s\",\"seed\":%llu,\"solved\":false,\"generations\":%d,\"evaluations\":%ld,\"nodes\":0,\"conns\":0,"
               "\"generation_evals\":%ld}\n", poles == 2 ? "double" : "single", (unsigned long long)seed, max_gens, evals, evals);
    else
        printf("seed %llu: not solved in %d generations\n", (unsigned long long)seed, max_gens);
    nb_pop_destroy(P);
    return 3;
}
