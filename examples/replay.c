/* replay: runs one trial of a genome (harness off by default) and says how far it walked, for how
 * long and why it stopped. --csv writes the joint angles, targets and body positions at every
 * control tick (the data behind the paper's Figs. 3-4).
 *
 * usage: replay GENOME [--morph NAME] [--config FILE] [--harness H] [--seconds X] [--output-noise SD]
 *               [--sensor-noise SD] [--push-seed N] [--json] [--csv FILE]
 * A champion file written by evolve carries its morphology and trial settings; they are the
 * defaults here, so a replay repeats the trial that was measured. --morph and --config override them.
 * CSV columns: time_s; angle_<dof> (rad, the 15 joint angles); target_<ctrl> (the 7 controlled
 * joints' targets in the controller's output units, [0, 1]: 0.1 and 0.9 are the ends of the joint's
 * range, linear in between; with trial.ankle_outputs then target_ankle_r_sagittal, _r_coronal,
 * _l_sagittal, _l_coronal, offsets on the ankles' set-points, 0.5 none); <segment>_x/_y/_z and com_x/_y/_z (m, world frame, x forward, z up);
 * contact_r/_l (1 = the foot touches the ground). One row before the first tick, then one per tick.
 * --html FILE writes the viewer page of the trial (include/neatbiped/viewer.h): the same frames, in 3D. */
#include <cJSON.h>
#include "neatbiped/neatbiped.h"
#include "cli.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *dof_names[NB_DOF_COUNT] = {
    "spine_transverse", "spine_coronal", "spine_sagittal",
    "hip_r_coronal", "hip_r_sagittal", "knee_r", "ankle_r_transverse", "ankle_r_coronal", "ankle_r_sagittal",
    "hip_l_coronal", "hip_l_sagittal", "knee_l", "ankle_l_transverse", "ankle_l_coronal", "ankle_l_sagittal"};
static const char *seg_names[NB_SEG_COUNT] = {"trunk", "waist", "thigh_r", "shank_r", "foot_r",
                                              "thigh_l", "shank_l", "foot_l"};
static const char *ctrl_names[NB_CTRL_COUNT] = {"spine_transverse", "hip_r_coronal", "hip_r_sagittal", "knee_r",
                                                "hip_l_coronal", "hip_l_sagittal", "knee_l"};

static void usage(FILE *f)
{
    fprintf(f, "usage: replay GENOME [--morph NAME] [--config FILE] [--harness H] [--seconds X] [--output-noise SD]\n"
               "              [--sensor-noise SD] [--push-seed N] [--json] [--csv FILE] [--html FILE]\n"
               "Runs one trial of GENOME and prints how far it walked. Defaults: the harness off (H = 0; 1 is\n"
               "the full support of generation 0); the morphology and trial settings a champion file records\n"
               "(else female-p50 and the library defaults); --config FILE takes the \"trial\" section of a\n"
               "config instead; --seconds overrides the trial's length; --output-noise, --sensor-noise and\n"
               "--push-seed the trial's motor and sensor noise (trial.output_noise, sensor_noise, [0, 0.2]) and the\n"
               "seed of its noise and pushes, so that a gait can be tried under noise it was not evolved with.\n"
               "--csv writes one row per control tick:\n"
               "angle_* in rad, target_* in the controller's output units [0, 1] (0.1 and 0.9 are the ends of\n"
               "the joint's range), positions in m (x forward, z up), contact_* 1 when the foot touches.\n"
               "--html writes one self-contained web page that shows the trial in 3D with its joint angles.\n"
               "Exit status: 0 done, 1 error, 2 bad usage.\n");
}

static const char *ankle_names[NB_BIPED_ANKLE_TARGETS] = {"ankle_r_sagittal", "ankle_r_coronal", "ankle_l_sagittal",
                                                          "ankle_l_coronal"};

/* ankles: the trial's controller drives the ankles (trial.ankle_outputs): their 4 targets follow the 7 */
static void csv_header(FILE *f, int ankles)
{
    int i;
    fprintf(f, "time_s");
    for (i = 0; i < NB_DOF_COUNT; i++) fprintf(f, ",angle_%s", dof_names[i]);
    for (i = 0; i < NB_CTRL_COUNT; i++) fprintf(f, ",target_%s", ctrl_names[i]);
    for (i = 0; ankles && i < NB_BIPED_ANKLE_TARGETS; i++) fprintf(f, ",target_%s", ankle_names[i]);
    for (i = 0; i < NB_SEG_COUNT; i++) fprintf(f, ",%s_x,%s_y,%s_z", seg_names[i], seg_names[i], seg_names[i]);
    fprintf(f, ",com_x,com_y,com_z,contact_r,contact_l\n");
}

static void csv_row(FILE *f, const nb_trial *t, int ankles)
{
    const nb_biped *b = nb_trial_biped(t);
    double a[NB_DOF_COUNT], tg[NB_CTRL_COUNT], ak[NB_BIPED_ANKLE_TARGETS], p[3], q[4], v[3];
    int i, c[2];
    nb_biped_joint_angles(b, a, NULL, 0);
    nb_trial_targets(t, tg);
    nb_trial_ankle_targets(t, ak);
    fprintf(f, "%.4f", nb_biped_time(b));
    for (i = 0; i < NB_DOF_COUNT; i++) fprintf(f, ",%.5f", a[i]);
    for (i = 0; i < NB_CTRL_COUNT; i++) fprintf(f, ",%.5f", tg[i]);
    for (i = 0; ankles && i < NB_BIPED_ANKLE_TARGETS; i++) fprintf(f, ",%.5f", ak[i]);
    for (i = 0; i < NB_SEG_COUNT; i++) {
        nb_biped_segment_pose(b, (nb_segment)i, p, q, NULL, 0);
        fprintf(f, ",%.5f,%.5f,%.5f", p[0], p[1], p[2]);
    }
    nb_biped_com(b, p, v, NULL, 0);
    nb_biped_contacts(b, c, NULL, 0);   /* 1 = the foot touches the ground (the sensor reads -1 then) */
    fprintf(f, ",%.5f,%.5f,%.5f,%d,%d\n", p[0], p[1], p[2], c[0], c[1]);
}

/* "gait": the figures of include/neatbiped/gait.h (nb_gait_metrics_to_json), null with < 3 samples. */
static void add_gait(cJSON *o, const nb_gait *gait)
{
    nb_gait_metrics m;
    char *j = NULL;
    if (nb_gait_metrics_get(gait, &m, NULL, 0) != NB_OK || nb_gait_metrics_to_json(&m, &j, NULL, 0) != NB_OK)
        cJSON_AddNullToObject(o, "gait");
    else
        cJSON_AddRawToObject(o, "gait", j);
    nb_free(j);
}

int main(int argc, char **argv)
{
    const char *path = NULL, *morph_name = NULL, *config = NULL, *csv = NULL, *html = NULL;
    double harness = 0.0, seconds = 0.0, noise = -1.0, snoise = -1.0;
    long push_seed = -1;
    int json = 0, i, done = 0;
    char msg[512] = "", *text = NULL, champ_morph[64], utf8_path[3 * 4096 + 4];
    nb_champion *champ = NULL;
    const nb_genome *g = NULL;
    nb_morph morph;
    nb_trial_config tcfg;
    nb_trial *t = NULL;
    nb_replay *rec = NULL;   /* --html */
    nb_trial_result r;
    nb_gait *gait = NULL;
    FILE *cf = NULL;
    nb_status s;
    int rc = 1;

    cli_prog = "replay";
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
#define NEEDV if (!v) { fprintf(stderr, "replay: %s needs a value\n", a); return 2; } i++
        if (!strcmp(a, "--morph")) { NEEDV; morph_name = v; }
        else if (!strcmp(a, "--config")) { NEEDV; config = v; }
        else if (!strcmp(a, "--harness")) { NEEDV; if (cli_double(a, v, 0.0, 1.0, &harness)) return 2; }
        else if (!strcmp(a, "--seconds")) { NEEDV; if (cli_double(a, v, 1e-3, 3600, &seconds)) return 2; }
        else if (!strcmp(a, "--output-noise")) { NEEDV; if (cli_double(a, v, 0.0, 0.2, &noise)) return 2; }
        else if (!strcmp(a, "--sensor-noise")) { NEEDV; if (cli_double(a, v, 0.0, 0.2, &snoise)) return 2; }
        else if (!strcmp(a, "--push-seed")) { NEEDV; if (cli_long(a, v, 0, 2147483647L, &push_seed)) return 2; }
        else if (!strcmp(a, "--csv")) { NEEDV; csv = v; }
        else if (!strcmp(a, "--html")) { NEEDV; html = v; }
        else if (!strcmp(a, "--json")) json = 1;
        else if (!strcmp(a, "--help") || !strcmp(a, "-h")) { usage(stdout); return 0; }
        else if (a[0] == '-' && a[1]) { fprintf(stderr, "replay: unknown option '%s'\n", a); usage(stderr); return 2; }
        else if (!path) path = a;
        else { fprintf(stderr, "replay: one genome at a time ('%s')\n", a); return 2; }
#undef NEEDV
    }
    if (!path) { usage(stderr); return 2; }
    /* the file is read once (a pipe works): the genome, and a champion's own morphology and trial settings */
    if ((s = nb_champion_load(path, &champ, msg, sizeof msg)) != NB_OK) { fprintf(stderr, "replay: %s\n", msg); return 1; }
    g = nb_champion_genome(champ);
    if (nb_champion_trial(champ)) tcfg = *nb_champion_trial(champ);
    else nb_trial_config_default(&tcfg);
    if (!morph_name && nb_champion_morph(champ)) {
        snprintf(champ_morph, sizeof champ_morph, "%s", nb_champion_morph(champ));
        morph_name = champ_morph;
    }
    if (!config && !nb_champion_trial(champ) && nb_champion_provenance(champ))
        fprintf(stderr, "replay: note: %s records no trial settings; using the defaults\n", path);
    if (!morph_name && nb_champion_provenance(champ))
        fprintf(stderr, "replay: note: %s records no morphology; using female-p50\n", path);
    if (!morph_name) morph_name = "female-p50";
    if ((s = nb_morph_from_name(morph_name, &morph, msg, sizeof msg)) != NB_OK) { fprintf(stderr, "replay: %s\n", msg); { rc = 2; goto out; } }
    if (config) {
        nb_trial_config_default(&tcfg);
        if (cli_read(config, &text, msg, sizeof msg) != NB_OK) {
            fprintf(stderr, "replay: %s\n", msg);   /* the message names the file */
            { rc = 2; goto out; }
        }
        if (nb_trial_config_from_json(text, &tcfg, msg, sizeof msg) != NB_OK) {
            fprintf(stderr, "replay: %s: %s\n", config, msg);
            { rc = 2; goto out; }
        }
        {
            cJSON *doc = cJSON_Parse(text);
            int dup = cli_duplicate_member(doc, "", msg, sizeof msg);
            if (!dup && !cJSON_GetObjectItemCaseSensitive(doc, "trial"))
                fprintf(stderr, "replay: note: %s has no \"trial\" section; using the default trial settings\n", config);
            cJSON_Delete(doc);
            if (dup) { fprintf(stderr, "replay: %s: %s\n", config, msg); rc = 2; goto out; }
        }
        nb_free(text);
        text = NULL;
    }
    if (seconds > 0) { tcfg.duration_s = seconds; tcfg.unassisted_duration_s = 0; }   /* the one length, with or without harness */
    if (noise >= 0) tcfg.output_noise = noise;
    if (snoise >= 0) tcfg.sensor_noise = snoise;
    if (push_seed >= 0) tcfg.push_seed = (int)push_seed;
    if ((s = nb_trial_create(g, &morph, &tcfg, harness, &t, msg, sizeof msg)) != NB_OK) {
        fprintf(stderr, "replay: %s\n", msg);
        { rc = 1; goto out; }
    }
    {   /* the gait metrics of --json: one sample per control tick, as the CSV's rows */
        double len = tcfg.unassisted_duration_s > 0 && harness == 0 ? tcfg.unassisted_duration_s : tcfg.duration_s;
        double tg[NB_CTRL_COUNT];
        if ((s = nb_gait_create((int)(len / tcfg.control_period_s) + 3, &gait, msg, sizeof msg)) != NB_OK) {
            fprintf(stderr, "replay: %s\n", msg);
            { rc = 1; goto out; }
        }
        nb_trial_targets(t, tg);
        if (nb_gait_add(gait, nb_trial_biped(t), tg, NULL, 0) == NB_OK && tcfg.ankle_outputs) {
            double ak[NB_BIPED_ANKLE_TARGETS];
            nb_trial_ankle_targets(t, ak);
            nb_gait_add_ankles(gait, ak, NULL, 0);
        }
    }
    if (html && ((s = nb_replay_create(path, &morph, &tcfg, harness, &rec, msg, sizeof msg)) != NB_OK ||
                 (s = nb_replay_record(rec, t, msg, sizeof msg)) != NB_OK)) {
        fprintf(stderr, "replay: %s\n", msg);
        { rc = 1; goto out; }
    }
    if (csv) {
        cf = fopen(csv, "w");
        if (!cf) { fprintf(stderr, "replay: cannot write %s: %s\n", csv, strerror(errno)); { rc = 1; goto out; } }
        csv_header(cf, tcfg.ankle_outputs);
        csv_row(cf, t, tcfg.ankle_outputs);
    }
    while (!done) {
        if ((s = nb_trial_tick(t, &done, NULL, 0)) != NB_OK) { fprintf(stderr, "replay: %s\n", nb_status_str(s)); { rc = 1; goto out; } }
        if (cf) csv_row(cf, t, tcfg.ankle_outputs);
        {
            double tg[NB_CTRL_COUNT];
            nb_trial_targets(t, tg);
            if (nb_gait_add(gait, nb_trial_biped(t), tg, NULL, 0) == NB_OK && tcfg.ankle_outputs) {
                double ak[NB_BIPED_ANKLE_TARGETS];
                nb_trial_ankle_targets(t, ak);
                nb_gait_add_ankles(gait, ak, NULL, 0);
            }
        }
        if (rec && (s = nb_replay_record(rec, t, msg, sizeof msg)) != NB_OK) { fprintf(stderr, "replay: %s\n", msg); { rc = 1; goto out; } }
    }
    nb_trial_result_get(t, &r);
    if (cf) {
        int bad = fclose(cf) != 0;
        cf = NULL;
        if (bad) { fprintf(stderr, "replay: cannot write %s: %s\n", csv, strerror(errno)); rc = 1; goto out; }
    }
    if (rec && (s = nb_replay_write_html((const nb_replay *const *)&rec, 1, html, msg, sizeof msg)) != NB_OK) {
        fprintf(stderr, "replay: %s\n", msg);   /* the message names the file; nothing half-written is left */
        rc = 1;
        goto out;
    }
    if (json) {
        cJSON *o = cJSON_CreateObject();
        char *line;
        cJSON_AddStringToObject(o, "genome", cli_utf8(path, utf8_path, sizeof utf8_path));   /* valid JSON for any file name */
        cJSON_AddStringToObject(o, "morph", morph_name);
        cJSON_AddNumberToObject(o, "harness", harness);
        cJSON_AddNumberToObject(o, "distance_m", floor(r.distance_m * 1e4 + 0.5) / 1e4);
        cJSON_AddNumberToObject(o, "duration_s", floor(r.duration_s * 1e3 + 0.5) / 1e3);
        cJSON_AddStringToObject(o, "termination", nb_termination_str(r.termination));
        cJSON_AddStringToObject(o, "distance_of", nb_distance_of_str(tcfg.distance_of));
        cJSON_AddBoolToObject(o, "fall_on_touch", tcfg.fall_on_touch != 0);
        cJSON_AddNumberToObject(o, "fitness", floor(r.fitness * 1e6 + 0.5) / 1e6);
        cJSON_AddNumberToObject(o, "ticks", r.ticks);
        add_gait(o, gait);
        line = cJSON_PrintUnformatted(o);
        if (line) puts(line);
        cJSON_free(line);
        cJSON_Delete(o);
    }
    else
        printf("%s on %s (harness %g): walked %.2f m in %.2f s, ended: %s\n", path, morph_name, harness, r.distance_m,
               r.duration_s, nb_termination_str(r.termination));
    rc = 0;
out:   /* every exit once the genome is loaded: nothing left allocated */
    if (cf) fclose(cf);
    nb_free(text);
    nb_gait_destroy(gait);
    nb_trial_destroy(t);
    nb_replay_destroy(rec);
    nb_champion_destroy(champ);
    return rc;
}
