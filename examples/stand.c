/* stand: builds a biped, holds the standing pose for a few seconds and prints its state.
 * usage: stand [MORPH] [SECONDS] [HARNESS] [TORQUE_SCALE]   (defaults male-p50 10 0 1) */
#include "neatbiped/biped.h"
#include "cli.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static void usage(FILE *f)
{
    fprintf(f, "usage: stand [MORPH] [SECONDS] [HARNESS] [TORQUE_SCALE]\n"
               "Holds the standing pose of body MORPH (default male-p50) for SECONDS (default 10) of simulated\n"
               "time, with the harness at HARNESS (0..1, default 0) and the joint torque limits scaled by\n"
               "TORQUE_SCALE (default 1); prints the body's state once a second and the physics speed.\n"
               "Exit status: 0 done, 1 error, 2 bad usage.\n");
}

int main(int argc, char **argv)
{
    const char *name = "male-p50";
    double secs = 10.0, hs = 0.0, ts = 1.0;
    nb_morph m;
    nb_biped_config cfg;
    nb_biped *b;
    char msg[256];
    long i, n;
    struct timespec t0, t1;
    double wall, z0;
    nb_biped_sensors s;
    cli_prog = "stand";
    for (i = 1; i < argc; i++)
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) { usage(stdout); return 0; }
        else if (argv[i][0] == '-' && !(argv[i][1] >= '0' && argv[i][1] <= '9')) {
            fprintf(stderr, "stand: unknown option '%s'\n", argv[i]);
            usage(stderr);
            return 2;
        }
    if (argc > 5) { fprintf(stderr, "stand: at most 4 arguments\n"); usage(stderr); return 2; }
    if (argc > 1) name = argv[1];
    if (argc > 2 && cli_double("SECONDS", argv[2], 0.0, 3600.0, &secs)) return 2;
    if (argc > 3 && cli_double("HARNESS", argv[3], 0.0, 1.0, &hs)) return 2;
    if (argc > 4 && cli_double("TORQUE_SCALE", argv[4], 0.0, 100.0, &ts)) return 2;
    if (nb_morph_from_name(name, &m, msg, sizeof msg) != NB_OK) { fprintf(stderr, "stand: %s\n", msg); return 2; }
    nb_biped_config_default(&cfg);
    cfg.torque_scale = ts;
    if (nb_biped_create(&m, &cfg, &b, msg, sizeof msg) != NB_OK) { fprintf(stderr, "stand: %s\n", msg); return 1; }
    if (nb_biped_set_harness(b, hs, NULL, 0) != NB_OK) { fprintf(stderr, "stand: bad h_s\n"); return 1; }
    nb_biped_sensors_get(b, &s, NULL, 0);
    z0 = s.waist_height;
    n = (long)(secs / nb_biped_dt(b) + 0.5);
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (i = 0; i < n; i++) {
        if (nb_biped_step(b, msg, sizeof msg) != NB_OK) { fprintf(stderr, "stand: step %ld: %s\n", i, msg); break; }
        if ((i + 1) % (long)(1.0 / nb_biped_dt(b)) == 0) {
            nb_biped_sensors_get(b, &s, NULL, 0);
            printf("t=%5.2f waist=%.4f (%.1f%%) contact=%+.0f/%+.0f com_v=(%+.3f,%+.3f) gap=%.4f\n", nb_biped_time(b),
                   s.waist_height, 100 * s.waist_height / z0, s.contact[0], s.contact[1], s.com_vel[0], s.com_vel[1],
                   nb_biped_joint_gap(b));
        }
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    wall = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    printf("%s: %ld steps in %.3f s: %.0f steps/s, %.1f sim-s/s, hash %016llx\n", m.name, i, wall, (double)i / wall,
           (double)i * nb_biped_dt(b) / wall, (unsigned long long)nb_biped_state_hash(b));
    nb_biped_destroy(b);
    return 0;
}
