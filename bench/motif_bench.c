/* Times the full motif test (sizes 3 and 4, induced counts, N random networks) on an edge-list file.
 * Usage: motif_bench EDGES [--null mutual|degree] [--switches K] [--random N] [--threads T] [--reps R]
 * EDGES: first the node count, then one "from to" pair per line. Prints the median wall time of R
 * runs as "seconds <s>" and a checksum of the random counts (identical for every thread count). */
#include "neatbiped/motif.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    nb_motif_config cfg;
    nb_digraph *g = NULL;
    FILE *f;
    int n, a, b, i, reps = 3;
    double times[64];
    char msg[256];
    if (argc < 2) { fprintf(stderr, "usage: %s EDGES [options]\n", argv[0]); return 2; }
    nb_motif_config_default(&cfg);
    cfg.induced = 1;
    for (i = 2; i + 1 < argc; i += 2) {
        if (!strcmp(argv[i], "--null")) cfg.null_model = strcmp(argv[i + 1], "degree") ? NB_MOTIF_NULL_MUTUAL : NB_MOTIF_NULL_DEGREE;
        else if (!strcmp(argv[i], "--switches")) cfg.switches_per_edge = atof(argv[i + 1]);
        else if (!strcmp(argv[i], "--random")) cfg.num_random = atoi(argv[i + 1]);
        else if (!strcmp(argv[i], "--threads")) cfg.num_threads = atoi(argv[i + 1]);
        else if (!strcmp(argv[i], "--reps")) reps = atoi(argv[i + 1]);
        else { fprintf(stderr, "unknown option %s\n", argv[i]); return 2; }
    }
    if (reps < 1 || reps > 64) reps = 3;
    f = fopen(argv[1], "r");
    if (!f || fscanf(f, "%d", &n) != 1) { fprintf(stderr, "cannot read %s\n", argv[1]); return 1; }
    if (nb_digraph_create(n, &g, msg, sizeof msg) != NB_OK) { fprintf(stderr, "%s\n", msg); return 1; }
    while (fscanf(f, "%d %d", &a, &b) == 2)
        if (nb_digraph_add_edge(g, a, b, msg, sizeof msg) != NB_OK) { fprintf(stderr, "%s\n", msg); return 1; }
    fclose(f);
    for (i = 0; i < reps; i++) {
        nb_motif_result *r = NULL;
        double t0 = now();
        if (nb_motif_analyze(g, &cfg, &r, msg, sizeof msg) != NB_OK) { fprintf(stderr, "%s\n", msg); return 1; }
        times[i] = now() - t0;
        if (i == 0) {
            const uint64_t *rc = nb_motif_result_random_counts(r);
            uint64_t h = 1469598103934665603ULL;
            size_t k, m = (size_t)nb_motif_result_num_motifs(r) * (size_t)nb_motif_result_num_random(r);
            for (k = 0; k < m; k++) h = (h ^ rc[k]) * 1099511628211ULL;
            printf("checksum %016llx\n", (unsigned long long)h);
        }
        nb_motif_result_destroy(r);
    }
    qsort(times, (size_t)reps, sizeof times[0], cmp);
    printf("seconds %.4f\n", times[reps / 2]);
    nb_digraph_destroy(g);
    return 0;
}
