/* Bench: physics steps per second of the standing biped (one thread).
 * usage: biped_steps [--physics v1|v2] [morphology] [seconds-per-run] [runs]   the median run, a stability check
 *        biped_steps [--physics v1|v2] --export-mjcf PATH [morphology]         the same body as MJCF (its dt)
 * --physics: v2 (nb_biped_config_default, the default) or v1 (nb_biped_config_default_v1). */
#include "neatbiped/biped.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
    nb_morph m;
    char msg[256];
    const char *name = "male-p50";
    double secs = 10.0, rates[32], z0 = 0, zmin = 1e9, zmax = 0;
    int runs = 5, r;
    nb_biped_config cfg;
    nb_biped_config_default(&cfg);
    if (argc > 2 && strcmp(argv[1], "--physics") == 0) {
        if (strcmp(argv[2], "v1") == 0) nb_biped_config_default_v1(&cfg);
        else if (strcmp(argv[2], "v2") != 0) { fprintf(stderr, "biped_steps: --physics v1 or v2\n"); return 2; }
        argv += 2;
        argc -= 2;
    }
    if (argc > 2 && strcmp(argv[1], "--export-mjcf") == 0) {
        if (argc > 3) name = argv[3];
        if (nb_morph_from_name(name, &m, msg, sizeof msg) != NB_OK ||
            nb_morph_export_mjcf(&m, &cfg, argv[2], msg, sizeof msg) != NB_OK) {
            fprintf(stderr, "biped_steps: %s\n", msg);
            return 1;
        }
        return 0;
    }
    if (argc > 1) name = argv[1];
    if (argc > 2) secs = atof(argv[2]);
    if (argc > 3) runs = atoi(argv[3]);
    if (runs < 1 || runs > 32 || !(secs > 0)) { fprintf(stderr, "biped_steps: bad arguments\n"); return 2; }
    if (nb_morph_from_name(name, &m, msg, sizeof msg) != NB_OK) { fprintf(stderr, "biped_steps: %s\n", msg); return 1; }
    for (r = 0; r < runs; r++) {
        nb_biped *b;
        nb_biped_sensors s;
        long i, n;
        double t0, t1;
        if (nb_biped_create(&m, &cfg, &b, msg, sizeof msg) != NB_OK) { fprintf(stderr, "biped_steps: %s\n", msg); return 1; }
        n = (long)(secs / nb_biped_dt(b) + 0.5);
        nb_biped_sensors_get(b, &s, NULL, 0);
        z0 = s.waist_height;
        t0 = now();
        for (i = 0; i < n; i++) {
            if (nb_biped_step(b, msg, sizeof msg) != NB_OK) { fprintf(stderr, "biped_steps: %s\n", msg); return 1; }
        }
        t1 = now();
        nb_biped_sensors_get(b, &s, NULL, 0);
        if (s.waist_height < zmin) zmin = s.waist_height;
        if (s.waist_height > zmax) zmax = s.waist_height;
        rates[r] = (double)n / (t1 - t0);
        if (r == 0) printf("# dt %.6f s, %ld steps per run, %d runs\n", nb_biped_dt(b), n, runs);
        nb_biped_destroy(b);
    }
    qsort(rates, (size_t)runs, sizeof rates[0], cmp);
    printf("steps_per_s %.0f\nsim_rate %.1f\nstood %d\n", rates[runs / 2], rates[runs / 2] * cfg.dt,
           zmin > 0.95 * z0 && zmax < 1.05 * z0);
    return 0;
}
