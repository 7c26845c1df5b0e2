/* NEAT on XOR (Stanley & Miikkulainen's benchmark) with libneatbiped.
 *
 *   build/bin/xor [--seed S] [--json] [--pop N] [--max-gens G] [--config FILE]
 *   (defaults: seed 1, population 150, at most 300 generations; --pop overrides the config's pop_size)
 *
 * Network: 2 inputs, 1 output; the side-bias neuron stays +1 (a config with side_bias 0 leaves it
 * unconnected); compiled with the config's net_steepness and net_cycles (nb_net_options_from_config).
 * Each of the four patterns is evaluated from a reset state by holding the inputs for XOR_CYCLES = 6 nb_net_step calls and
 * reading the output after the last one (enough for any path of up to 6 connections; the net
 * is recurrent, so nothing guarantees a fixed point, and a fixed count keeps it deterministic).
 * Fitness (4 - sum |error|)^2 as Stanley; solved when every output rounds to its target.
 * The config is data/configs/xor.json's values (built in; --config FILE loads a file on top).
 * Prints progress, or with --json ONE line:
 *   {"seed":S,"solved":true,"generations":G,"evaluations":E,"nodes":N,"conns":C,"to_solver":T}
 * "generations" counts generations evaluated up to and including the solving one; "evaluations"
 * every network of those generations (G x pop_size); "to_solver" the networks evaluated up to and
 * including the first solver (index order), as near as we can come to the count behind S&M 2002's
 * 4,755 (NEAT C++: pop_size * (gen - 1) + the winner's genome id, its index among its species'
 * children: between (G - 1) x pop_size and to_solver). Unsolved: both are the evaluations used. */
#include <neatbiped/io.h>
#include <neatbiped/neat.h>
#include <neatbiped/net.h>

#include "cli.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define XOR_CYCLES 6

static const double X[4][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}};
static const double Y[4] = {0, 1, 1, 0};

static void xor_config(nb_neat_config *c)
{
    /* keep in step with data/configs/xor.json */
    nb_neat_config_default(c);
    c->pop_size = 150;
    c->num_inputs = 2;
    c->num_outputs = 1;
    c->init_weight_range = 5.0;
    c->weight_perturb_sigma = 5.0;
    c->weight_replace_range = 5.0;
    c->weight_max = 60.0;
    c->add_node_prob = 0.1;
    c->add_conn_prob = 0.3;
    c->remove_conn_prob = 0.0;
    c->self_loop_fraction = 0.0;
    /* XOR's weights are ~50x the biped's (|w| up to 60): with the default c = 0.5 the weight term
     * c*W (W ~ 20) swamped the topology term G/N <= 1, so a new hidden neuron was not protected
     * by a species of its own and runs sat for ~70 generations at fitness 9 (3 of 4 patterns
     * saturated). c = 0.05 brings c*W back to ~1: seeds 1-60 all solve, median 25 generations
     * (c = 0.04 / 0.06 / 0.1: 38.5 / 39 / 32.5; c = 0.5: 71). */
    c->compat_c = 0.05;
    c->target_species = 10;
}

/* returns fitness; *solved set when all four outputs round correctly */
static double evaluate(const nb_genome *g, const nb_net_options *opt, void *mem, size_t mem_size, int *solved)
{
    nb_net *net;
    nb_net_state *st;
    double err = 0.0;
    int p, k, ok = 1;
    if (nb_net_compile_with(g, opt, &net, NULL, 0) != NB_OK)
        return 0.0;
    if (nb_net_state_size(net) > mem_size || nb_net_state_init(net, mem, mem_size, &st, NULL, 0) != NB_OK) {
        nb_net_destroy(net);
        return 0.0;
    }
    for (p = 0; p < 4; p++) {
        double out;
        nb_net_state_reset(st);
        for (k = 0; k < XOR_CYCLES; k++)
            nb_net_step(st, X[p]);
        out = nb_net_outputs(st)[0];
        err += fabs(out - Y[p]);
        if ((out > 0.5) != (Y[p] > 0.5))
            ok = 0;
    }
    nb_net_destroy(net);
    *solved = ok;
    return (4.0 - err) * (4.0 - err);
}

static void usage(FILE *f)
{
    fprintf(f, "usage: xor [--seed S] [--json] [--pop N] [--max-gens G] [--config FILE]\n"
               "defaults: --seed 1 --pop 150 --max-gens 300; the config is data/configs/xor.json's values\n"
               "(built in); --config FILE loads a NEAT config on top (2 inputs, 1 output), and --pop\n"
               "overrides its pop_size. Exit status: 0 solved, 3 not solved, 1 error, 2 bad usage.\n");
}

int main(int argc, char **argv)
{
    uint64_t seed = 1;
    int json = 0, pop = 0, max_gens = 300, i, gen;
    const char *config = NULL;
    nb_neat_config cfg;
    nb_net_options opt;
    nb_pop *P;
    char msg[512];
    static double mem[1 << 16];
    long evals = 0, lv;

    cli_prog = "xor";
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
#define NEEDV if (!v) { fprintf(stderr, "xor: %s needs a value\n", a); return 2; } i++
        if (!strcmp(a, "--seed")) { NEEDV; if (cli_u64(a, v, &seed)) return 2; }
        else if (!strcmp(a, "--json")) json = 1;
        else if (!strcmp(a, "--pop")) { NEEDV; if (cli_long(a, v, 2, 1000000, &lv)) return 2; pop = (int)lv; }
        else if (!strcmp(a, "--max-gens")) { NEEDV; if (cli_long(a, v, 1, 100000000, &lv)) return 2; max_gens = (int)lv; }
        else if (!strcmp(a, "--config")) { NEEDV; config = v; }
        else if (!strcmp(a, "--help") || !strcmp(a, "-h")) { usage(stdout); return 0; }
        else { fprintf(stderr, "xor: unknown option '%s'\n", a); usage(stderr); return 2; }
#undef NEEDV
    }
    xor_config(&cfg);
    if (config && nb_neat_config_load(config, &cfg, msg, sizeof msg) != NB_OK) {
        fprintf(stderr, "xor: %s\n", msg);
        return 2;
    }
    if (pop) cfg.pop_size = pop;
    if (cfg.num_inputs != 2 || cfg.num_outputs != 1) {
        fprintf(stderr, "xor: %s sets num_inputs %d and num_outputs %d; XOR needs 2 and 1\n", config ? config : "the config",
                cfg.num_inputs, cfg.num_outputs);
        return 2;
    }
    nb_net_options_from_config(&cfg, &opt); /* the config's net_steepness / net_cycles (defaults: the paper's net) */
    if (nb_pop_create(&cfg, seed, &P, msg, sizeof msg) != NB_OK) {
        fprintf(stderr, "xor: %s\n", msg);
        return 2;
    }
    for (gen = 0; gen < max_gens; gen++) {
        int solved_idx = -1;
        double best = -1.0;
        for (i = 0; i < nb_pop_size(P); i++) {
            int solved = 0;
            double f = evaluate(nb_pop_genome(P, i), &opt, mem, sizeof mem, &solved);
            evals++;
            nb_pop_set_fitness(P, i, f, NULL, 0);
            if (f > best)
                best = f;
            if (solved && solved_idx < 0)
                solved_idx = i;
        }
        if (solved_idx >= 0) {
            const nb_genome *g = nb_pop_genome(P, solved_idx);
            if (json)
                printf("{\"seed\":%llu,\"solved\":true,\"generations\":%d,\"evaluations\":%ld,\"nodes\":%d,\"conns\":%d,"
                       "\"to_solver\":%ld}\n",
                       (unsigned long long)seed, gen + 1, evals, nb_genome_num_nodes(g), nb_genome_num_conns(g),
                       evals - nb_pop_size(P) + solved_idx + 1);
            else
                printf("seed %llu: solved in generation %d (%ld evaluations), %d nodes, %d connections\n", (unsigned long long)seed, gen + 1,
                       evals, nb_genome_num_nodes(g), nb_genome_num_conns(g));
            nb_pop_destroy(P);
            return 0;
        }
        if (nb_pop_advance(P, msg, sizeof msg) != NB_OK) {
            fprintf(stderr, "xor: %s\n", msg);
            nb_pop_destroy(P);
            return 1;
        }
        if (!json) {
            nb_pop_stats s;
            nb_pop_stats_get(P, &s, NULL, 0);
            printf("gen %3d best %.4f mean %.4f species %2d threshold %.4f nodes %.2f conns %.2f\n", s.generation,
                   s.best_fitness, s.mean_fitness, s.num_species, s.compat_threshold, s.mean_nodes, s.mean_conns);
        }
    }
    if (json)
        printf("{\"seed\":%llu,\"solved\":false,\"generations\":%d,\"evaluations\":%ld,\"nodes\":0,\"conns\":0,\"to_solver\":%ld}\n",
               (unsigned long long)seed, max_gens, evals, evals);
    else
        printf("seed %llu: not solved in %d generations\n", (unsigned long long)seed, max_gens);
    nb_pop_destroy(P);
    return 3;
}
