/* Bench: walking trials as evolve runs them. A population of N (default 32) generation-0 genomes is
 * evaluated under the full harness (every trial runs its whole length: the cost of the paper's first
 * generations; full weight support so that no trial ends early) on 1 thread and on all cores; prints evaluations/s, simulated s per wall s, and the
 * seconds one generation of 512 would take at that rate.
 * usage: trial_bench [N] [trial_seconds] [repeats] [v1|v2]   (v2: the default physics; v1: the old one) */
#include "neatbiped/neatbiped.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

typedef struct { nb_pop *p; nb_morph m; nb_trial_config tc; int next, n; pthread_mutex_t lk; double sim; } job;

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static void *work(void *a)
{
    job *j = a;
    for (;;) {
        nb_trial_result r;
        int i;
        pthread_mutex_lock(&j->lk);
        i = j->next++;
        pthread_mutex_unlock(&j->lk);
        if (i >= j->n) break;
        nb_trial_run(nb_pop_genome(j->p, i), &j->m, &j->tc, 1.0, &r, NULL, 0);
        pthread_mutex_lock(&j->lk);
        j->sim += r.duration_s;
        pthread_mutex_unlock(&j->lk);
    }
    return NULL;
}

static double run(job *j, int threads, double *sim)
{
    pthread_t th[16];
    double t0 = now();
    int k;
    j->next = 0;
    j->sim = 0;
    for (k = 1; k < threads; k++) pthread_create(&th[k], NULL, work, j);
    work(j);
    for (k = 1; k < threads; k++) pthread_join(th[k], NULL);
    *sim = j->sim;
    return now() - t0;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
    int n = argc > 1 ? atoi(argv[1]) : 32, reps = argc > 3 ? atoi(argv[3]) : 3, cores = (int)sysconf(_SC_NPROCESSORS_ONLN);
    double secs = argc > 2 ? atof(argv[2]) : 15.0;
    nb_neat_config c;
    job j;
    int t, r;
    nb_neat_config_default(&c);
    c.num_inputs = NB_CONTROLLER_NUM_INPUTS;
    c.num_outputs = NB_CONTROLLER_NUM_OUTPUTS;
    c.pop_size = n;
    if (nb_pop_create(&c, 1, &j.p, NULL, 0) != NB_OK || nb_morph_from_name("female-p50", &j.m, NULL, 0) != NB_OK) return 1;
    nb_trial_config_default(&j.tc);
    if (argc > 4 && strcmp(argv[4], "v1") == 0) nb_biped_config_default_v1(&j.tc.biped);
    else if (argc > 4 && strcmp(argv[4], "v2") != 0) { fprintf(stderr, "trial_bench: physics v1 or v2\n"); return 2; }
    /* full weight support and no touch rule: no trial ends early, so this is the cost of a
     * generation in which every trial runs its whole length (the worst case of evolve's generations);
     * the touch test itself still runs every step (nb_biped_step reads the ground contacts) */
    j.tc.biped.harness_weight_support = 1.5;
    j.tc.fall_on_touch = 0;
    j.tc.duration_s = secs;
    j.n = n;
    pthread_mutex_init(&j.lk, NULL);
    if (cores > 16) cores = 16;
    for (t = 1; t <= cores; t = (t == 1) ? cores + (cores == 1) : cores + 1) {
        double wall[16], sim = 0, med;
        for (r = 0; r < reps && r < 16; r++) wall[r] = run(&j, t, &sim);
        qsort(wall, (size_t)r, sizeof wall[0], cmp);
        med = wall[r / 2];
        printf("trial_evals_per_s_%dcore %.1f\n", t, n / med);
        printf("trial_sim_rate_%dcore %.1f\n", t, sim / med);
        printf("trial_gen512_seconds_%dcore %.1f\n", t, 512.0 * med / n);
    }
    nb_pop_destroy(j.p);
    return 0;
}
