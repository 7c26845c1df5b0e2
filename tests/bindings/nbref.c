/* nbref — the C side of the binding suites' comparisons (Java, Lua; built by bindings/bindings.mk).
 *
 *   nbref replay FILE            a champion's trial as build/bin/replay runs it (its morphology and
 *                                trial settings, harness 0): "distance_m fitness ticks" with %.17g
 *   nbref ctrl FILE TICKS SEED   its controller (scales of its body, its output filter, clock and phase resetting) stepped
 *                                TICKS times on pseudo-random sensors (nbref_sensors below, which
 *                                the suites repeat): "hash last0 ... last6" (hash: FNV-1a style
 *                                over the bits of every output, last: %.17g)
 *   nbref step FILE TICKS        the cost of one nb_controller_step, ns (make bench)
 *   nbref clockchamp OUT [RESET] writes a champion with a clock: a 13-input genome grown 10
 *                                generations (32 genomes, fitness = its structure's size, the one
 *                                with the most connections; hidden neurons, recurrent links, links
 *                                from the clock inputs), on female-p50, trial clock_hz 0.9 and
 *                                output_tau_s 0.1, trial clock_reset RESET (0 or 1, default 0);
 *                                deterministic (the same genome either way)
 *   nbref vestchamp OUT [CLOCK]  writes a champion with the vestibular sense, grown as clockchamp's:
 *                                a 14-input genome (trial vestibular 1, output_tau_s 0.1), or with
 *                                CLOCK 1 a 16-input one (also clock_hz 0.9 and clock_reset 1); links
 *                                from the vestibular inputs
 *
 * The sensors: x <- xorshift64*(x); value = (x >> 11) * 2^-53 * 2 - 1 for the 16 values of a
 * tick, in the order of the bindings' sensor vector; contacts (7, 8) are -1 (touching) when value > 0,
 * else +1. For a controller with the vestibular sense 19 values a tick: the last three are the waist's
 * roll, pitch and yaw (rad, in [-1, 1)); the angles are 0 otherwise (and not drawn: the sequence of a
 * controller without the sense is the 16-value one of before). */
#define _POSIX_C_SOURCE 200809L   /* clock_gettime */
#include <neatbiped/neatbiped.h>

/* NB_TICK_MSG: nb_trial_tick and nb_controller_step take a message buffer (issue 20's API, probed
 * by tests/bindings/nbref.mk), so this file builds before and after that change. */
#ifdef NB_TICK_MSG
#  define NBREF_MSG , NULL, 0
#else
#  define NBREF_MSG
#endif

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static uint64_t next(uint64_t *x)
{
    *x ^= *x >> 12;
    *x ^= *x << 25;
    *x ^= *x >> 27;
    return *x * 2685821657736338717ULL;
}

static void sensors(uint64_t *x, nb_biped_sensors *s, int vestibular)
{
    double v[19] = {0};
    const int n = vestibular ? 19 : 16;
    int i;
    for (i = 0; i < n; i++) v[i] = (double)(next(x) >> 11) * (1.0 / 9007199254740992.0) * 2.0 - 1.0;
    v[7] = v[7] > 0 ? -1.0 : 1.0;
    v[8] = v[8] > 0 ? -1.0 : 1.0;
    for (i = 0; i < NB_CTRL_COUNT; i++) s->joint[i] = v[i];
    s->contact[0] = v[7]; s->contact[1] = v[8];
    s->foot_offset[0][0] = v[9]; s->foot_offset[0][1] = v[10];
    s->foot_offset[1][0] = v[11]; s->foot_offset[1][1] = v[12];
    s->waist_height = v[13]; s->com_vel[0] = v[14]; s->com_vel[1] = v[15];
    s->waist_angles[0] = v[16]; s->waist_angles[1] = v[17]; s->waist_angles[2] = v[18];
}

static int fail(const char *msg) { fprintf(stderr, "nbref: %s\n", msg); return 1; }

/* A grown genome of num_inputs inputs (the one with the most connections of 10 generations) as a
 * champion on female-p50 with trial output_tau_s 0.1 and the given clock, phase resetting and
 * vestibular settings. */
static int grown_champion(const char *out, int num_inputs, double clock_hz, int reset, int vestibular)
{
    nb_neat_config cfg;
    nb_trial_config tc;
    nb_pop *p = NULL;
    nb_champion *c = NULL;
    char msg[512];
    int gen, i, best = 0;
    nb_neat_config_default(&cfg);
    cfg.pop_size = 32;
    cfg.num_inputs = num_inputs;
    cfg.num_outputs = NB_CONTROLLER_NUM_OUTPUTS;
    cfg.add_node_prob = 0.6;
    cfg.add_conn_prob = 0.9;
    cfg.target_species = 3;
    if (nb_pop_create(&cfg, 13, &p, msg, sizeof msg)) return fail(msg);
    for (gen = 0; gen < 10; gen++) {
        for (i = 0; i < nb_pop_size(p); i++) {
            const nb_genome *g = nb_pop_genome(p, i);
            nb_pop_set_fitness(p, i, nb_genome_num_nodes(g) + 0.1 * nb_genome_num_conns(g), NULL, 0);
        }
        if (nb_pop_advance(p, msg, sizeof msg)) return fail(msg);
    }
    for (i = 1; i < nb_pop_size(p); i++)
        if (nb_genome_num_conns(nb_pop_genome(p, i)) > nb_genome_num_conns(nb_pop_genome(p, best))) best = i;
    nb_trial_config_default(&tc);
    tc.clock_hz = clock_hz;
    tc.output_tau_s = 0.1;
    tc.clock_reset = reset;
    tc.vestibular = vestibular;
    if (nb_champion_create(nb_pop_genome(p, best), &c, msg, sizeof msg) || nb_champion_set_morph(c, "female-p50", msg, sizeof msg) ||
        nb_champion_set_trial(c, &tc, msg, sizeof msg) || nb_champion_save(c, out, msg, sizeof msg))
        return fail(msg);
    nb_champion_destroy(c);
    nb_pop_destroy(p);
    return 0;
}

int main(int argc, char **argv)
{
    char msg[512];
    nb_champion *c = NULL;
    nb_trial_config tc;
    nb_morph m;
    const char *morph;
    if (argc < 3) {
        fprintf(stderr, "usage: nbref replay FILE | ctrl FILE TICKS SEED | step FILE TICKS | clockchamp OUT [0|1] | vestchamp OUT [0|1]\n");
        return 2;
    }
    if (!strcmp(argv[1], "clockchamp"))
        return grown_champion(argv[2], nb_controller_inputs_for(1, 0), 0.9, argc > 3 && !strcmp(argv[3], "1"), 0);
    if (!strcmp(argv[1], "vestchamp")) {
        const int clock = argc > 3 && !strcmp(argv[3], "1");
        return grown_champion(argv[2], nb_controller_inputs_for(clock, 1), clock ? 0.9 : 0.0, clock, 1);
    }
    if (nb_champion_load(argv[2], &c, msg, sizeof msg)) return fail(msg);
    if (nb_champion_trial(c)) tc = *nb_champion_trial(c);
    else nb_trial_config_default(&tc);
    morph = nb_champion_morph(c) ? nb_champion_morph(c) : "female-p50";
    if (nb_morph_from_name(morph, &m, msg, sizeof msg)) return fail(msg);
    if (!strcmp(argv[1], "replay")) {
        nb_trial *t = NULL;
        nb_trial_result r;
        int done = 0;
        if (nb_trial_create(nb_champion_genome(c), &m, &tc, 0.0, &t, msg, sizeof msg)) return fail(msg);
        while (!done)
            if (nb_trial_tick(t, &done NBREF_MSG)) return fail("trial tick failed");
        nb_trial_result_get(t, &r);
        printf("%.17g %.17g %d\n", r.distance_m, r.fitness, r.ticks);
        nb_trial_destroy(t);
    } else if (!strcmp(argv[1], "ctrl") || !strcmp(argv[1], "step")) {
        nb_controller *ctl = NULL;
        nb_controller_state *st = NULL;
        nb_controller_scales sc;
        nb_biped_sensors s;
        double out[NB_CTRL_COUNT];
        uint64_t h = 1469598103934665603ULL, x;
        long k, ticks = argc > 3 ? atol(argv[3]) : 10000;
        void *mem;
        int i, vest = 0;
        x = argc > 4 ? strtoull(argv[4], NULL, 10) : 1;
        if (nb_controller_create(nb_champion_genome(c), &ctl, msg, sizeof msg) || nb_controller_scales_for(&m, &sc, msg, sizeof msg))
            return fail(msg);
        mem = malloc(nb_controller_state_size(ctl));
        if (!mem || nb_controller_state_init(ctl, &sc, mem, nb_controller_state_size(ctl), &st, msg, sizeof msg) ||
            nb_controller_state_set_filter(st, tc.output_tau_s, tc.control_period_s, msg, sizeof msg) ||
            nb_controller_state_set_clock(st, tc.clock_hz, tc.control_period_s, msg, sizeof msg) ||
            nb_controller_state_set_clock_reset(st, tc.clock_reset, msg, sizeof msg))
            return fail(mem ? msg : "out of memory");
        if (nb_controller_inputs_layout(nb_controller_num_inputs(ctl), NULL, &vest, msg, sizeof msg)) return fail(msg);
        if (!strcmp(argv[1], "step")) {
            struct timespec a, b;
            double best = 1e300;
            int rep;
            sensors(&x, &s, vest);
            for (rep = 0; rep < 5; rep++) {
                clock_gettime(CLOCK_MONOTONIC, &a);
                for (k = 0; k < ticks; k++) nb_controller_step(st, &s, out NBREF_MSG);
                clock_gettime(CLOCK_MONOTONIC, &b);
                if ((b.tv_sec - a.tv_sec) * 1e9 + (b.tv_nsec - a.tv_nsec) < best) best = (b.tv_sec - a.tv_sec) * 1e9 + (b.tv_nsec - a.tv_nsec);
            }
            printf("%.1f\n", best / (double)ticks);
        } else {
            for (k = 0; k < ticks; k++) {
                sensors(&x, &s, vest);
                if (nb_controller_step(st, &s, out NBREF_MSG)) return fail("controller step failed");
                for (i = 0; i < NB_CTRL_COUNT; i++) {
                    uint64_t bits;
                    memcpy(&bits, &out[i], sizeof bits);
                    h = (h ^ bits) * 1099511628211ULL;
                }
            }
            printf("%llu", (unsigned long long)h);
            for (i = 0; i < NB_CTRL_COUNT; i++) printf(" %.17g", out[i]);
            printf("\n");
        }
        free(mem);
        nb_controller_destroy(ctl);
    } else {
        return fail("unknown command");
    }
    nb_champion_destroy(c);
    return 0;
}
