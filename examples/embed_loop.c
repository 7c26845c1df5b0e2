/* embed_loop: an evolved controller in a host's fixed-rate control loop, written the way firmware
 * is: a tick function, static buffers, nothing allocated once the loop runs. The "robot" is the
 * Bullet biped, driven through its C ABI alone (nb_biped_create / step / sensors_get /
 * set_targets); the controller is called every 0.07 s of simulated time; one line per simulated
 * second reports the time, the distance walked (the hindmost foot's forward travel, never more than
 * the centre of mass's: nb_trial's default measure) and the waist height.
 *
 * usage: embed_loop [GENOME] [--morph NAME] [--seconds S]
 *   GENOME     a genome or champion JSON file (default: the first data/champions/NAME.json, in name
 *              order; $NB_DATA replaces "data"; see examples/cli.h)
 *   --morph    the body (default: the champion file's "morph", else female-p50)
 *   --seconds  simulated time (default 10)
 * Exit status 0 when the run ended normally (time up or fell), 1 on an error, 2 on bad usage. */
#include "neatbiped/neatbiped.h"
#include "cli.h"      /* the programs' shared command-line helpers (not part of the library) */

#include <cjson/cJSON.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define STATE_CAPACITY (64 * 1024) /* bytes reserved for the controller state */

/* ---------------------------------------------------------------- static memory of the "firmware" */

/* The controller's run-time state lives here: a static byte array, aligned for double (the union),
 * its capacity checked against nb_controller_state_size at start-up. */
static union {
    double align_d;
    void *align_p;
    unsigned char bytes[STATE_CAPACITY];
} g_state_mem;

static nb_controller_state *g_ctrl;      /* placed in g_state_mem */
static nb_biped_sensors g_sensors;       /* last sensor read (the waist's angles too: a vestibular genome reads them) */
static double g_targets[NB_CTRL_COUNT];  /* last targets sent */
static double g_ankles[NB_BIPED_ANKLE_TARGETS];   /* and the ankles', for a 6-output genome (trial.ankle_outputs) */
static int g_has_ankles;

/* One control tick: sensors in, controller step, targets out. No allocation, no I/O. */
static nb_status control_tick(nb_biped *robot)
{
    nb_status s = nb_biped_sensors_get(robot, &g_sensors, NULL, 0);
    if (s == NB_OK) s = nb_controller_step(g_ctrl, &g_sensors, g_targets, NULL, 0);
    if (s == NB_OK) s = nb_biped_set_targets(robot, g_targets, NULL, 0);
    if (s == NB_OK && g_has_ankles) {   /* the networks drive the ankles too */
        s = nb_controller_ankle_targets(g_ctrl, g_ankles, NULL, 0);
        if (s == NB_OK) s = nb_biped_set_ankle_targets(robot, g_ankles, NULL, 0);
    }
    return s;
}

static double hindmost_foot_x(const nb_biped *b)
{
    double r[3], l[3], q[4];
    nb_biped_segment_pose(b, NB_SEG_FOOT_R, r, q, NULL, 0);
    nb_biped_segment_pose(b, NB_SEG_FOOT_L, l, q, NULL, 0);
    return r[0] < l[0] ? r[0] : l[0];
}

static double com_x(const nb_biped *b)
{
    double p[3];
    nb_biped_com(b, p, NULL, NULL, 0);
    return p[0];
}

/* ---------------------------------------------------------------- start-up (may allocate, may fail) */

/* The first NAME.json in name order of data/champions (the walkers), else of data/champions/v6 (the
 * earlier shufflers), or NULL. */
static const char *first_in(const char *sub, char *buf, size_t size)
{
    char data[4096], dir[4200], best[256] = "";
    DIR *d;
    struct dirent *e;
    snprintf(dir, sizeof dir, "%s/%s", cli_data_dir(data, sizeof data), sub);
    if (!(d = opendir(dir))) return NULL;
    while ((e = readdir(d))) {
        size_t n = strlen(e->d_name);
        if (n > 5 && n < sizeof best && strcmp(e->d_name + n - 5, ".json") == 0 && (!best[0] || strcmp(e->d_name, best) < 0))
            strcpy(best, e->d_name);
    }
    closedir(d);
    if (!best[0]) return NULL;
    snprintf(buf, size, "%s/%s", dir, best);
    return buf;
}

static const char *default_genome(char *buf, size_t size)
{
    const char *p = first_in("champions", buf, size);
    return p ? p : first_in("champions/v6", buf, size);
}

int main(int argc, char **argv)
{
    const char *path = NULL;
    char pathbuf[4500], morph_name[64] = "", msg[512] = "";
    nb_champion *champ = NULL;
    double seconds = 10.0, waist0, start_x, start_com, next_report = 1.0, distance = 0.0;
    const nb_genome *genome = NULL;
    nb_controller *ctrl = NULL;
    nb_controller_scales scales;
    nb_morph morph;
    nb_biped_config bcfg;
    nb_trial_config tcfg;
    nb_biped *robot = NULL;
    size_t need;
    long step = 0, steps_per_tick;
    int i, rc = 1;
    nb_status s;

    cli_prog = "embed_loop";
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if ((!strcmp(a, "--morph") || !strcmp(a, "--seconds")) && !v) { fprintf(stderr, "embed_loop: %s needs a value\n", a); return 2; }
        if (!strcmp(a, "--morph")) { snprintf(morph_name, sizeof morph_name, "%s", v); i++; }
        else if (!strcmp(a, "--seconds")) { if (cli_double(a, v, 1e-3, 3600, &seconds)) return 2; i++; }
        else if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            printf("usage: embed_loop [GENOME] [--morph NAME] [--seconds S]\n"
                   "Runs GENOME (default: the first DATA/champions/*.json) as a fixed-rate controller of the\n"
                   "biped for S simulated seconds (default 10), on the body the file records (else female-p50).\n");
            return 0;
        }
        else if (a[0] == '-') { fprintf(stderr, "embed_loop: unknown option '%s' (see --help)\n", a); return 2; }
        else if (path) { fprintf(stderr, "embed_loop: one genome at a time ('%s')\n", a); return 2; }
        else path = a;
    }
    if (!path && !(path = default_genome(pathbuf, sizeof pathbuf))) {
        char data[4096];
        fprintf(stderr, "embed_loop: no GENOME given and no %s/champions/*.json found (run evolve, or pass a genome file)\n",
                cli_data_dir(data, sizeof data));
        return 1;
    }
    /* Loading: the only part that parses or allocates. The file is read once (a pipe works). */
    if ((s = nb_champion_load(path, &champ, msg, sizeof msg)) != NB_OK) {
        fprintf(stderr, "embed_loop: %s\n", msg);   /* the message names the file */
        goto out;
    }
    genome = nb_champion_genome(champ);
    if (!morph_name[0])
        snprintf(morph_name, sizeof morph_name, "%s", nb_champion_morph(champ) ? nb_champion_morph(champ) : "female-p50");
    /* the physics, control period, output filter, clock and phase resetting the champion was evolved with
     * (else the defaults) */
    if (nb_champion_trial(champ)) tcfg = *nb_champion_trial(champ);
    else nb_trial_config_default(&tcfg);
    if ((s = nb_controller_create(genome, &ctrl, msg, sizeof msg)) != NB_OK ||
        (s = nb_morph_from_name(morph_name, &morph, msg, sizeof msg)) != NB_OK ||
        (s = nb_controller_scales_for(&morph, &scales, msg, sizeof msg)) != NB_OK) {
        if (strstr(msg, path)) fprintf(stderr, "embed_loop: %s\n", msg);  /* the message names the file already */
        else fprintf(stderr, "embed_loop: %s: %s\n", path, msg);
        goto out;
    }
    need = nb_controller_state_size(ctrl);
    if (need > sizeof g_state_mem.bytes) {
        fprintf(stderr, "embed_loop: the controller state needs %lu bytes, the static buffer has %lu (raise STATE_CAPACITY)\n",
                (unsigned long)need, (unsigned long)sizeof g_state_mem.bytes);
        goto out;
    }
    if ((s = nb_controller_state_init(ctrl, &scales, g_state_mem.bytes, sizeof g_state_mem.bytes, &g_ctrl, msg,
                                      sizeof msg)) != NB_OK ||
        (s = nb_controller_state_set_filter(g_ctrl, tcfg.output_tau_s, tcfg.control_period_s, msg, sizeof msg)) != NB_OK ||
        (s = nb_controller_state_set_clock(g_ctrl, tcfg.clock_hz, tcfg.control_period_s, msg, sizeof msg)) != NB_OK ||
        (s = nb_controller_state_set_clock_reset(g_ctrl, tcfg.clock_reset, msg, sizeof msg)) != NB_OK) {
        fprintf(stderr, "embed_loop: %s\n", msg);
        goto out;
    }
    g_has_ankles = nb_controller_num_outputs(ctrl) == nb_controller_outputs_for(1);   /* trial.ankle_outputs */
    if (g_has_ankles != tcfg.ankle_outputs) {   /* as nb_trial_create refuses it */
        fprintf(stderr, "embed_loop: %s: the genome has %d outputs and the trial's ankle_outputs is %d (which needs %d)\n", path,
                nb_controller_num_outputs(ctrl), tcfg.ankle_outputs, nb_controller_outputs_for(tcfg.ankle_outputs));
        goto out;
    }
    bcfg = tcfg.biped;
    if ((s = nb_biped_create(&morph, &bcfg, &robot, msg, sizeof msg)) != NB_OK) {
        fprintf(stderr, "embed_loop: %s\n", msg);
        goto out;
    }
    steps_per_tick = (long)(tcfg.control_period_s / nb_biped_dt(robot) + 0.5);
    start_x = hindmost_foot_x(robot);
    start_com = com_x(robot);
    {
        double pos[3], q[4];
        nb_biped_segment_pose(robot, NB_SEG_WAIST, pos, q, NULL, 0);
        waist0 = pos[2];
    }
    printf("embed_loop: %s on %s: %d neurons, %d connections, state %lu of %lu static bytes, tick every %ld steps of %.5f s\n",
           path, morph_name, nb_genome_num_nodes(genome), nb_genome_num_conns(genome), (unsigned long)need,
           (unsigned long)sizeof g_state_mem.bytes, steps_per_tick, nb_biped_dt(robot));

    /* The fixed-rate loop: what a timer interrupt would drive. The fall test and the distance are
     * those of nb_trial (waist CoM below half its start height; the hindmost foot's forward travel
     * capped by the CoM's). */
    for (step = 0; nb_biped_time(robot) < seconds - 1e-9; step++) {
        double pos[3], q[4];
        if (step % steps_per_tick == 0 && (s = control_tick(robot)) != NB_OK) {
            fprintf(stderr, "embed_loop: control tick at t=%.2f s: %s\n", nb_biped_time(robot), nb_status_str(s));
            goto out;
        }
        if ((s = nb_biped_step(robot, msg, sizeof msg)) != NB_OK) {
            fprintf(stderr, "embed_loop: physics at t=%.2f s: %s\n", nb_biped_time(robot), msg);
            goto out;
        }
        nb_biped_segment_pose(robot, NB_SEG_WAIST, pos, q, NULL, 0);
        if (pos[2] < 0.5 * waist0) {
            printf("fell at t=%.2f s\n", nb_biped_time(robot));
            break;
        }
        distance = hindmost_foot_x(robot) - start_x;
        if (com_x(robot) - start_com < distance) distance = com_x(robot) - start_com;
        if (nb_biped_time(robot) >= next_report - 1e-9) {
            printf("t=%5.2f s  distance=%+8.4f m  waist=%.4f m\n", nb_biped_time(robot), distance, pos[2]);
            next_report += 1.0;
        }
    }
    printf("end: t=%.4f s distance=%.6f m\n", nb_biped_time(robot), distance);
    rc = 0;
out:
    nb_biped_destroy(robot);
    nb_controller_destroy(ctrl);
    nb_champion_destroy(champ);
    return rc;
}
