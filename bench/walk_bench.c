/* Bench: the walking trial's physics rate. A champion's controller drives the biped for the trial's
 * length, harness off, on one thread; the median over runs of simulated seconds per wall second.
 * usage: walk_bench CHAMPION [--physics recorded|v1|v2] [--harness H] [--seconds S] [--runs N] [--targets FILE]
 *   --harness   harness strength (default 0: off)
 *   --physics   the champion's recorded trial settings (default), or its settings with physics v1 / v2
 *   --targets   also write the 15 servo targets (rad, nb_dof order) of every control tick, one line
 *               each, for bench/biped_mujoco.py --targets (the same motion driven open loop in MuJoCo)
 * Prints: sim_rate, sim_seconds (simulated per run), walked (distance, m), ended (termination). */
#include "neatbiped/neatbiped.h"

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
    const char *path = NULL, *physics = "recorded", *targets = NULL;
    double secs = 0, rates[64], harness = 0;
    int runs = 5, r, i;
    char msg[512];
    nb_champion *champ = NULL;
    const nb_genome *g = NULL;
    nb_morph m;
    nb_trial_config tc;
    nb_trial_result res;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--physics") && i + 1 < argc) physics = argv[++i];
        else if (!strcmp(argv[i], "--seconds") && i + 1 < argc) secs = atof(argv[++i]);
        else if (!strcmp(argv[i], "--harness") && i + 1 < argc) harness = atof(argv[++i]);
        else if (!strcmp(argv[i], "--runs") && i + 1 < argc) runs = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--targets") && i + 1 < argc) targets = argv[++i];
        else if (!path && argv[i][0] != '-') path = argv[i];
        else { fprintf(stderr, "walk_bench: bad argument '%s'\n", argv[i]); return 2; }
    }
    if (!path || runs < 1 || runs > 64 || secs < 0) { fprintf(stderr, "usage: walk_bench CHAMPION [--physics recorded|v1|v2] [--seconds S] [--runs N]\n"); return 2; }
    if (nb_champion_load(path, &champ, msg, sizeof msg) != NB_OK) {
        fprintf(stderr, "walk_bench: %s\n", msg);
        return 1;
    }
    g = nb_champion_genome(champ);
    if (!nb_champion_trial(champ)) {
        fprintf(stderr, "walk_bench: %s records no trial settings\n", path);
        return 1;
    }
    tc = *nb_champion_trial(champ);
    if (!nb_champion_morph(champ) || nb_morph_from_name(nb_champion_morph(champ), &m, msg, sizeof msg) != NB_OK) {
        fprintf(stderr, "walk_bench: %s records no usable morphology\n", path);
        return 1;
    }
    if (!strcmp(physics, "v1") || !strcmp(physics, "v2")) {
        nb_biped_config keep = tc.biped;
        if (physics[1] == '1') nb_biped_config_default_v1(&tc.biped);
        else nb_biped_config_default(&tc.biped);
        /* the harness and actuation settings stay the champion's; only the solver's change */
        tc.biped.harness_weight_support = keep.harness_weight_support;
        tc.biped.pd_gain = keep.pd_gain;
        tc.biped.torque_scale = keep.torque_scale;
    } else if (strcmp(physics, "recorded")) {
        fprintf(stderr, "walk_bench: --physics recorded, v1 or v2\n");
        return 2;
    }
    if (secs > 0) { tc.duration_s = secs; tc.unassisted_duration_s = 0; }
    for (r = 0; r < runs; r++) {
        nb_trial *t;
        int done = 0;
        FILE *tf = NULL;
        double t0;
        if (nb_trial_create(g, &m, &tc, harness, &t, msg, sizeof msg) != NB_OK) { fprintf(stderr, "walk_bench: %s\n", msg); return 1; }
        if (r == 0 && targets && !(tf = fopen(targets, "w"))) { fprintf(stderr, "walk_bench: cannot write %s\n", targets); return 1; }
        t0 = now();
        while (!done) {
            if (nb_trial_tick(t, &done, NULL, 0) != NB_OK) break;
            if (tf) {
                double d[NB_DOF_COUNT];
                int k;
                nb_biped_dof_targets(nb_trial_biped(t), d, NULL, 0);
                for (k = 0; k < NB_DOF_COUNT; k++) fprintf(tf, k ? " %.6f" : "%.6f", d[k]);
                fprintf(tf, "\n");
            }
        }
        nb_trial_result_get(t, &res);
        rates[r] = res.duration_s / (now() - t0);
        if (tf) fclose(tf);
        nb_trial_destroy(t);
    }
    qsort(rates, (size_t)runs, sizeof rates[0], cmp);
    printf("# %s on %s, physics %s (dt %.6f s, %d iterations), harness %g, %d runs\n", path, m.name, physics, tc.biped.dt,
           tc.biped.solver_iterations, harness, runs);
    printf("sim_rate %.1f\nsim_seconds %.3f\nwalked %.3f\nended %s\n", rates[runs / 2], res.duration_s, res.distance_m,
           nb_termination_str(res.termination));
    nb_champion_destroy(champ);
    return 0;
}
