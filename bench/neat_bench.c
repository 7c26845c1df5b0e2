/* Benchmarks of the NEAT part (run by bench/bench_neat.sh):
 *   neat_bench advance   -> median ms of one nb_pop_advance (reproduce + speciate) at population
 *                           512 with genomes of ~40 nodes / ~150 connections and ~10 species
 *   neat_bench step      -> median ns of one nb_net_step on a 30-neuron / 100-connection
 *                           recurrent network (the same network as bench/neat_bench.py builds)
 * Prints the figure alone on stdout; details on stderr. */
#include <neatbiped/io.h>
#include <neatbiped/neat.h>
#include <neatbiped/net.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts); /* CPU time: other jobs on a shared host do not count */
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static int cmpd(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double fitness_of(const nb_genome *g)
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

static void set_all(nb_pop *p)
{
    int i;
    for (i = 0; i < nb_pop_size(p); i++)
        nb_pop_set_fitness(p, i, fitness_of(nb_pop_genome(p, i)), NULL, 0);
}

static int bench_advance(void)
{
    nb_neat_config c;
    nb_pop *p;
    char msg[256];
    double t[9];
    int i, runs = 9;
    double mn = 0, mc = 0;
    nb_neat_config_default(&c);
    c.pop_size = 512;
    c.num_inputs = 14; /* 2 biases + 14 inputs + 7 outputs = 23 neurons, 112 connections */
    c.num_outputs = 7;
    c.add_node_prob = 0.3;
    c.add_conn_prob = 0.3;
    c.remove_conn_prob = 0.0;
    if (nb_pop_create(&c, 1, &p, msg, sizeof msg) != NB_OK) {
        fprintf(stderr, "%s\n", msg);
        return 1;
    }
    /* grow to ~40 nodes */
    for (;;) {
        nb_pop_stats st;
        set_all(p);
        nb_pop_advance(p, NULL, 0);
        nb_pop_stats_get(p, &st, NULL, 0);
        if (st.mean_nodes >= 39.0)
            break;
    }
    for (i = 0; i < runs; i++) {
        double t0;
        int k;
        set_all(p);
        t0 = now();
        if (nb_pop_advance(p, msg, sizeof msg) != NB_OK) {
            fprintf(stderr, "%s\n", msg);
            return 1;
        }
        t[i] = now() - t0;
        for (k = 0; k < nb_pop_size(p); k++) {
            mn += nb_genome_num_nodes(nb_pop_genome(p, k));
            mc += nb_genome_num_conns(nb_pop_genome(p, k));
        }
        {
            nb_pop_stats st;
            nb_pop_stats_get(p, &st, NULL, 0);
            fprintf(stderr, "advance %d: %.3f ms, species %d\n", i, t[i] * 1e3, st.num_species);
        }
    }
    fprintf(stderr, "genomes: %.1f nodes, %.1f connections on average\n", mn / (runs * 512.0), mc / (runs * 512.0));
    qsort(t, (size_t)runs, sizeof t[0], cmpd);
    printf("%.3f\n", t[runs / 2] * 1e3);
    nb_pop_destroy(p);
    return 0;
}

/* deterministic 30-neuron / 100-connection network: 6 inputs, 4 outputs, 18 hidden */
static int bench_step(const char *dump)
{
    char *j = malloc(1 << 16);
    size_t at = 0;
    int i, k, n = 30, ni = 6, no = 4, made = 0;
    unsigned long long x = 12345;
    static int used[30][30];
    nb_genome *g;
    nb_net *net;
    nb_net_state *st;
    double in[6], t[7];
    char msg[256];
    at += (size_t)sprintf(j + at, "{\"schema\":\"neatbiped.genome\",\"version\":1,\"num_inputs\":%d,\"num_outputs\":%d,\"nodes\":[", ni, no);
    for (i = 0; i < n; i++)
        at += (size_t)sprintf(j + at, "%s{\"marker\":%d,\"kind\":\"%s\",\"born\":0}", i ? "," : "", i,
                              i < 2 ? "bias" : i < 2 + ni ? "input" : i < 2 + ni + no ? "output" : "hidden");
    at += (size_t)sprintf(j + at, "],\"conns\":[");
    while (made < 100) {
        int from, to;
        x = x * 6364136223846793005ULL + 1442695040888963407ULL;
        from = (int)((x >> 33) % (unsigned)n);
        to = 2 + ni + (int)((x >> 13) % (unsigned)(n - 2 - ni));
        if (used[from][to])
            continue;
        used[from][to] = 1;
        at += (size_t)sprintf(j + at, "%s{\"marker\":%d,\"from\":%d,\"to\":%d,\"weight\":%.17g,\"born\":0}", made ? "," : "",
                              made, from, to, ((double)((x >> 40) % 2001) - 1000.0) / 500.0);
        made++;
    }
    at += (size_t)sprintf(j + at, "]}");
    if (dump) {
        FILE *f = fopen(dump, "w");
        if (f) {
            fputs(j, f);
            fclose(f);
        }
    }
    if (nb_genome_from_json(j, &g, msg, sizeof msg) != NB_OK || nb_net_compile(g, &net, msg, sizeof msg) != NB_OK ||
        nb_net_state_create(net, &st, NULL, 0) != NB_OK) {
        fprintf(stderr, "%s\n", msg);
        return 1;
    }
    for (i = 0; i < ni; i++)
        in[i] = 0.1 * i;
    for (k = 0; k < 7; k++) {
        int steps = 1000000;
        double t0 = now();
        for (i = 0; i < steps; i++) {
            in[0] = (double)(i & 1);
            nb_net_step(st, in);
        }
        t[k] = (now() - t0) / steps;
    }
    fprintf(stderr, "net: %d neurons, %d connections, output[0] %.6f\n", nb_net_num_neurons(net), nb_net_num_conns(net),
            nb_net_outputs(st)[0]);
    qsort(t, 7, sizeof t[0], cmpd);
    fprintf(stderr, "step: min %.1f ns, median %.1f ns\n", t[0] * 1e9, t[3] * 1e9);
    printf("%.1f\n", t[3] * 1e9);
    nb_net_state_destroy(st);
    nb_net_destroy(net);
    nb_genome_destroy(g);
    free(j);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc >= 2 && !strcmp(argv[1], "advance"))
        return bench_advance();
    if (argc >= 2 && !strcmp(argv[1], "step"))
        return bench_step(argc >= 3 ? argv[2] : NULL);
    fprintf(stderr, "usage: neat_bench advance | step [genome.json]\n");
    return 2;
}
