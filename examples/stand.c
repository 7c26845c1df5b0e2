/* stand: builds a biped, holds the standing pose for a few seconds and prints its state.
 * usage: stand [morphology-name] [seconds] [harness h_s] [torque_scale] */
#include "neatbiped/biped.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

int main(int argc, char **argv)
{
    const char *name = argc > 1 ? argv[1] : "male-p50";
    double secs = argc > 2 ? atof(argv[2]) : 10.0;
    double hs = argc > 3 ? atof(argv[3]) : 0.0;
    nb_morph m;
    nb_biped_config cfg;
    nb_biped *b;
    char msg[256];
    long i, n;
    struct timespec t0, t1;
    double wall, z0;
    nb_biped_sensors s;
    if (nb_morph_from_name(name, &m, msg, sizeof msg) != NB_OK) { fprintf(stderr, "stand: %s\n", msg); return 1; }
    nb_biped_config_default(&cfg);
    if (argc > 4) cfg.torque_scale = atof(argv[4]);
    if (nb_biped_create(&m, &cfg, &b, msg, sizeof msg) != NB_OK) { fprintf(stderr, "stand: %s\n", msg); return 1; }
    if (nb_biped_set_harness(b, hs) != NB_OK) { fprintf(stderr, "stand: bad h_s\n"); return 1; }
    nb_biped_sensors_get(b, &s);
    z0 = s.waist_height;
    n = (long)(secs / nb_biped_dt(b) + 0.5);
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (i = 0; i < n; i++) {
        if (nb_biped_step(b, msg, sizeof msg) != NB_OK) { fprintf(stderr, "stand: step %ld: %s\n", i, msg); break; }
        if ((i + 1) % (long)(1.0 / nb_biped_dt(b)) == 0) {
            nb_biped_sensors_get(b, &s);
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
