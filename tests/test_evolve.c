/* The evolve and replay programs, run as a user runs them (build/bin, from the repo root):
 * (replay is given no --morph or --seconds: a champion file carries its own, so the replay repeats the trial)
 * parallel runs identical to one-thread runs, resume identical to an uninterrupted run, a replay
 * that reproduces the champion's recorded distance, the CSV, and bad input. */
#include <check.h>
#include "support/fixtures.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "neatbiped/neatbiped.h"

static int sh(const char *fmt, const char *a, const char *b)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, fmt, nb_test_bin(), a ? a : "", b ? b : "");
    return system(cmd);
}

static char *genome_json(const char *path)
{
    nb_genome *g = NULL;
    char *js = NULL, msg[256];
    ck_assert_msg(nb_genome_load(path, &g, msg, sizeof msg) == NB_OK, "%s: %s", path, msg);
    ck_assert_int_eq(nb_genome_to_json(g, &js, msg, sizeof msg), NB_OK);
    nb_genome_destroy(g);
    return js;
}

/* A small file the test writes (a config). */
static void put(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    ck_assert_msg(f != NULL, "%s", path);
    fputs(text, f);
    fclose(f);
}

#define EVOLVE "%s/evolve --pop 24 --trial-seconds 2 --harness-gens 2 --seed 5 --quiet "

START_TEST(test_threads_and_resume_identical)
{
    char *a, *b, *c, *ga, *gb, *gc;
    ck_assert_int_eq(system("rm -rf build/test-evolve && mkdir -p build/test-evolve"), 0);
    ck_assert_int_eq(sh(EVOLVE "--gens 4 --threads 1 --out build/test-evolve/t1%s%s", NULL, NULL), 0);
    ck_assert_int_eq(sh(EVOLVE "--gens 4 --threads 2 --out build/test-evolve/t2%s%s", NULL, NULL), 0);
    ck_assert_int_eq(sh(EVOLVE "--gens 2 --threads 2 --out build/test-evolve/r%s%s", NULL, NULL), 0);
    /* the resume repeats none of the settings: they come from the checkpoint */
    ck_assert_int_ne(sh("%s/evolve --gens 4 --resume --seed 6 --out build/test-evolve/r --quiet%s%s 2>/dev/null", NULL, NULL), 0);
    ck_assert_int_ne(sh("%s/evolve --gens 4 --resume --trial-seconds 3 --out build/test-evolve/r --quiet%s%s 2>/dev/null",
                        NULL, NULL), 0);
    ck_assert_int_eq(sh("%s/evolve --gens 4 --threads 2 --resume --out build/test-evolve/r --quiet%s%s", NULL, NULL), 0);
    a = nb_test_stats_no_timing("build/test-evolve/t1");
    b = nb_test_stats_no_timing("build/test-evolve/t2");
    c = nb_test_stats_no_timing("build/test-evolve/r");
    ck_assert_str_eq(a, b);
    ck_assert_str_eq(a, c);
    ck_assert_ptr_nonnull(strstr(a, "\n3,"));   /* four generations were written */
    ga = genome_json("build/test-evolve/t1/champion.json");
    gb = genome_json("build/test-evolve/t2/champion.json");
    gc = genome_json("build/test-evolve/r/champion.json");
    ck_assert_str_eq(ga, gb);
    ck_assert_str_eq(ga, gc);
    free(a); free(b); free(c);
    nb_free(ga); nb_free(gb); nb_free(gc);
}
END_TEST

static double json_num(const char *text, const char *key)
{
    const char *p = strstr(text, key);
    ck_assert_msg(p != NULL, "no %s in %s", key, text);
    p = strchr(p, ':');
    return atof(p + 1);
}

START_TEST(test_replay_reproduces_champion)
{
    char *champ, *out;
    double rec, rep;
    ck_assert_int_eq(system("mkdir -p build/test-evolve"), 0);
    ck_assert_int_eq(sh(EVOLVE "--gens 3 --out build/test-evolve/rp%s%s", NULL, NULL), 0);
    ck_assert_int_eq(sh("%s/replay build/test-evolve/rp/champion.json --json "
                        "--csv build/test-evolve/rp/replay.csv > build/test-evolve/rp/replay.json%s%s", NULL, NULL), 0);
    champ = nb_test_slurp("build/test-evolve/rp/champion.json");
    out = nb_test_slurp("build/test-evolve/rp/replay.json");
    ck_assert_ptr_nonnull(strstr(champ, "\"command\""));
    ck_assert_ptr_nonnull(strstr(champ, "\"seed\":\t\"5\""));
    rec = json_num(strstr(champ, "\"result\""), "\"distance_m\"");
    rep = json_num(out, "\"distance_m\"");
    /* replay --json prints metres to 4 decimals: the same trial agrees to half of that */
    ck_assert_msg(rec - rep <= 5.01e-5 && rep - rec <= 5.01e-5, "champion says %.4f m, replay walked %.4f m", rec, rep);
    ck_assert_ptr_nonnull(strstr(out, "\"duration_s\""));
    ck_assert_ptr_nonnull(strstr(out, "\"termination\""));
    nb_free(champ);
    nb_free(out);
    out = nb_test_slurp("build/test-evolve/rp/replay.csv");
    ck_assert_ptr_nonnull(strstr(out, "time_s,angle_spine_transverse"));
    ck_assert_ptr_nonnull(strstr(out, "\n0.0700,"));   /* a row per control tick */
    nb_free(out);
}
END_TEST

/* With trial.upright_weight > 0 or trial.bodies > 1 (loop 0), or trial.speed_cap_mps > 0 (loop 1), the
 * champion is the best by the unassisted fitness (the objective), not by the distance: with no harness the
 * generation bests' fitnesses are stats.csv's best_fitness (4 decimals), and the champion's recorded fitness
 * is their maximum; in these runs (seed 1) the distance alone would have picked another generation's best.
 * A resume (the champion's fitness kept in the checkpoint) picks the same champion as the uninterrupted run. */
START_TEST(test_champion_by_objective)
{
    FILE *f;
    char line[512], *ga, *gb, *champ;
    int gen, dist_gen = -1, champ_gen;
    double fit, d, best = -1e300, far = -1e300, champ_fit;
    static const char *objective[2] = {"{\"bodies\": 3, \"upright_weight\": 1}", "{\"speed_cap_mps\": 0.1}"};
    char text[256];
    ck_assert_int_eq(system("mkdir -p build/test-evolve && rm -rf build/test-evolve/ob build/test-evolve/ob2"), 0);
    snprintf(text, sizeof text, "{\"schema\": \"neatbiped.config\", \"version\": 1, \"trial\": %s}\n", objective[_i]);
    put("build/test-evolve/objective.json", text);
    ck_assert_int_eq(sh("%s/evolve --config build/test-evolve/objective.json --pop 24 --trial-seconds 2 --harness-gens 0 "
                        "--seed 1 --quiet --gens 8 --out build/test-evolve/ob%s%s", NULL, NULL), 0);
    ck_assert_int_eq(sh("%s/evolve --config build/test-evolve/objective.json --pop 24 --trial-seconds 2 --harness-gens 0 "
                        "--seed 1 --quiet --gens 4 --out build/test-evolve/ob2%s%s", NULL, NULL), 0);
    ck_assert_int_eq(sh("%s/evolve --gens 8 --resume --out build/test-evolve/ob2 --quiet%s%s", NULL, NULL), 0);
    f = fopen("build/test-evolve/ob/stats.csv", "r");
    ck_assert_ptr_nonnull(f);
    ck_assert_ptr_nonnull(fgets(line, sizeof line, f));   /* the header */
    while (fgets(line, sizeof line, f)) {
        ck_assert_int_eq(sscanf(line, "%d,%*f,%lf,%*f,%*d,%*f,%*f,%*f,%lf", &gen, &fit, &d), 3);
        if (fit > best) best = fit;
        if (d > far) { far = d; dist_gen = gen; }
    }
    fclose(f);
    champ = nb_test_slurp("build/test-evolve/ob/champion.json");
    champ_gen = (int)json_num(strstr(champ, "\"provenance\""), "\"generation\"");
    champ_fit = json_num(strstr(champ, "\"result\""), "\"fitness_in_generation\"");
    printf("champion by objective %s: generation %d, fitness %.5f (the bests' highest %.4f); by distance it would be "
           "generation %d (%.3f m)\n", objective[_i], champ_gen, champ_fit, best, dist_gen, far);
    ck_assert_msg(champ_fit >= best - 5e-5, "champion fitness %.5f, a generation's best %.4f", champ_fit, best);
    ck_assert_int_ne(champ_gen, dist_gen);   /* the run tells the two rules apart */
    ga = genome_json("build/test-evolve/ob/champion.json");
    gb = genome_json("build/test-evolve/ob2/champion.json");
    ck_assert_str_eq(ga, gb);
    nb_free(champ);
    nb_free(ga);
    nb_free(gb);
}
END_TEST

/* A run of config `cfg` over `gens` generations, in build/test-evolve/<name>1 on two threads and in <name>2 on one,
 * stopped half-way and resumed, gives the same stats; a run under `other` (NULL: the defaults) in <name>3 does not. */
static void same_on_threads_and_resume(const char *cfg, const char *other, const char *name, int gens)
{
    char cmd[2048], *a, *b, *c;
    snprintf(cmd, sizeof cmd, "mkdir -p build/test-evolve && rm -rf build/test-evolve/%s1 build/test-evolve/%s2 "
             "build/test-evolve/%s3", name, name, name);
    ck_assert_int_eq(system(cmd), 0);
    snprintf(cmd, sizeof cmd, "%%s/evolve --config %s --pop 24 --trial-seconds 2 --harness-gens 0 --seed 1 --quiet --gens %d "
             "--threads 2 --out build/test-evolve/%s1%%s%%s", cfg, gens, name);
    ck_assert_int_eq(sh(cmd, NULL, NULL), 0);
    snprintf(cmd, sizeof cmd, "%%s/evolve --config %s --pop 24 --trial-seconds 2 --harness-gens 0 --seed 1 --quiet --gens %d "
             "--threads 1 --out build/test-evolve/%s2%%s%%s", cfg, gens / 2, name);
    ck_assert_int_eq(sh(cmd, NULL, NULL), 0);
    snprintf(cmd, sizeof cmd, "%%s/evolve --gens %d --resume --out build/test-evolve/%s2 --quiet%%s%%s", gens, name);
    ck_assert_int_eq(sh(cmd, NULL, NULL), 0);
    snprintf(cmd, sizeof cmd, "%%s/evolve%s%s --pop 24 --trial-seconds 2 --harness-gens 0 --seed 1 --quiet --gens %d "
             "--out build/test-evolve/%s3%%s%%s", other ? " --config " : "", other ? other : "", gens, name);
    ck_assert_int_eq(sh(cmd, NULL, NULL), 0);
    snprintf(cmd, sizeof cmd, "build/test-evolve/%s1", name);
    a = nb_test_stats_no_timing(cmd);
    snprintf(cmd, sizeof cmd, "build/test-evolve/%s2", name);
    b = nb_test_stats_no_timing(cmd);
    snprintf(cmd, sizeof cmd, "build/test-evolve/%s3", name);
    c = nb_test_stats_no_timing(cmd);
    ck_assert_str_eq(a, b);
    ck_assert_str_ne(a, c);
    free(a); free(b); free(c);
}

/* trial.push_reseed: each generation meets its own pushes (seed push_seed + generation), the same on any thread
 * count and across a resume; the run differs from one with the same pushes every generation; the champion and
 * the last generation's best are judged on the run's own pushes (push_seed 3, whatever their generation), which
 * their files record, and replay to their recorded distances. */
START_TEST(test_push_reseed_run)
{
    char *champ, *out;
    double rec, rep, seed;
    int gen, k;
    ck_assert_int_eq(system("mkdir -p build/test-evolve"), 0);
    put("build/test-evolve/reseed.json", "{\"schema\": \"neatbiped.config\", \"version\": 1, \"trial\": {\"push_dv_mps\": 0.3, "
        "\"push_period_s\": 0.5, \"push_seed\": 3, \"push_reseed\": 1}}\n");
    put("build/test-evolve/same-pushes.json", "{\"schema\": \"neatbiped.config\", \"version\": 1, \"trial\": {\"push_dv_mps\": 0.3, "
        "\"push_period_s\": 0.5, \"push_seed\": 3}}\n");
    same_on_threads_and_resume("build/test-evolve/reseed.json", "build/test-evolve/same-pushes.json", "pr", 6);
    for (k = 0; k < 2; k++) {
        static const char *const file[2] = {"champion.json", "best_gen.json"};
        char path[256], cmd[512];
        snprintf(path, sizeof path, "build/test-evolve/pr1/%s", file[k]);
        champ = nb_test_slurp(path);
        gen = (int)json_num(strstr(champ, "\"provenance\""), "\"generation\"");
        seed = json_num(strstr(champ, "\"trial\""), "\"push_seed\"");
        printf("push_reseed run: %s of generation %d, judged on push_seed %.0f\n", file[k], gen, seed);
        if (k == 1) ck_assert_int_eq(gen, 5);
        ck_assert_int_eq((int)seed, 3);
        ck_assert_ptr_nonnull(strstr(champ, "\"push_reseed\":1"));
        snprintf(cmd, sizeof cmd, "%%s/replay %s --json > build/test-evolve/pr1/replay.json%%s%%s", path);
        ck_assert_int_eq(sh(cmd, NULL, NULL), 0);
        out = nb_test_slurp("build/test-evolve/pr1/replay.json");
        rec = json_num(strstr(champ, "\"result\""), "\"distance_m\"");
        rep = json_num(out, "\"distance_m\"");
        ck_assert_msg(rec - rep <= 5.01e-5 && rep - rec <= 5.01e-5, "%s says %.4f m, replay walked %.4f m", file[k], rec, rep);
        nb_free(champ);
        nb_free(out);
    }
}
END_TEST

/* The champion of run folder dir, replayed (replay reads its body and trial from the file), walks the distance
 * the file records (to its 4 decimals). */
static void replays_as_recorded(const char *dir, const char *label)
{
    char cmd[512], path[256], *champ, *out;
    double rec, rep;
    snprintf(cmd, sizeof cmd, "%%s/replay %s/champion.json --json > %s/replay.json%%s%%s", dir, dir);
    ck_assert_int_eq(sh(cmd, NULL, NULL), 0);
    snprintf(path, sizeof path, "%s/champion.json", dir);
    champ = nb_test_slurp(path);
    snprintf(path, sizeof path, "%s/replay.json", dir);
    out = nb_test_slurp(path);
    rec = json_num(strstr(champ, "\"result\""), "\"distance_m\"");
    rep = json_num(out, "\"distance_m\"");
    printf("%s: champion %.4f m recorded, %.4f m replayed\n", label, rec, rep);
    ck_assert_msg(fabs(rec - rep) <= 5.01e-5, "%s: champion says %.4f m, replay walked %.4f m", label, rec, rep);
    nb_free(champ);
    nb_free(out);
}

/* trial.output_noise with push_reseed and no pushes (session 16): each generation's three trials meet noise of
 * their own, the same bits on any thread count and across a resume; the run differs from one without noise;
 * the champion's file records the noise and replays to its recorded distance under it. */
START_TEST(test_output_noise_run)
{
    char *champ;
    ck_assert_int_eq(system("mkdir -p build/test-evolve"), 0);
    put("build/test-evolve/noise.json", "{\"schema\": \"neatbiped.config\", \"version\": 1, \"trial\": {\"output_noise\": 0.02, "
        "\"push_trials\": 3, \"push_seed\": 3, \"push_reseed\": 1}}\n");
    same_on_threads_and_resume("build/test-evolve/noise.json", NULL, "on", 5);
    champ = nb_test_slurp("build/test-evolve/on1/champion.json");
    ck_assert_ptr_nonnull(strstr(champ, "\"output_noise\":0.02"));
    ck_assert_int_eq((int)json_num(strstr(champ, "\"trial\""), "\"push_seed\""), 3);
    replays_as_recorded("build/test-evolve/on1", "output_noise run");
    nb_free(champ);
}
END_TEST

/* trial.gated_inputs (session 17): evolve sizes the networks from the trial (25 inputs with the clock), runs the
 * same on threads and across a resume, and the champion replays to its recorded distance. */
START_TEST(test_gated_run)
{
    char *champ;
    ck_assert_int_eq(system("mkdir -p build/test-evolve"), 0);
    put("build/test-evolve/gated.json", "{\"schema\": \"neatbiped.config\", \"version\": 1, \"trial\": {\"clock_hz\": 0.9, "
        "\"clock_reset\": 1, \"gated_inputs\": 1}}\n");
    same_on_threads_and_resume("build/test-evolve/gated.json", NULL, "gi", 4);
    champ = nb_test_slurp("build/test-evolve/gi1/champion.json");
    ck_assert_ptr_nonnull(strstr(champ, "\"gated_inputs\":1"));
    ck_assert_ptr_nonnull(strstr(champ, "\"num_inputs\":25"));
    replays_as_recorded("build/test-evolve/gi1", "gated run");
    nb_free(champ);
}
END_TEST

/* The champion's judged fitness: the mean of n trials of the file's genome under its recorded settings, with
 * push_trials n (the seeds push_seed .. push_seed + n - 1). */
static double judged_fitness(const char *path, int n)
{
    nb_champion *c = NULL;
    nb_trial_config tc;
    nb_morph m;
    nb_trial_result r;
    char msg[512];
    ck_assert_msg(nb_champion_load(path, &c, msg, sizeof msg) == NB_OK, "%s: %s", path, msg);
    ck_assert_ptr_nonnull(nb_champion_trial(c));
    tc = *nb_champion_trial(c);
    ck_assert_int_eq(nb_morph_from_name(nb_champion_morph(c), &m, msg, sizeof msg), NB_OK);
    tc.push_trials = n;
    ck_assert_msg(nb_trial_run(nb_champion_genome(c), &m, &tc, 0.0, &r, msg, sizeof msg) == NB_OK, "%s", msg);
    nb_champion_destroy(c);
    return r.fitness;
}

/* trial.judge_trials and judge_candidates (session 17): the champion is judged on judge_trials trials of the
 * run's own noise (the judged fitness, result.fitness in its file and evolve.champion_fitness in the checkpoint,
 * is their mean, not the three of the fitness), the same on any thread count
 * and across a resume; with judge_candidates it is the best judged of the generation's best few, so a run judging
 * every genome keeps a better-judged champion than one judging each generation's best alone (where, as here, the
 * judge disagrees with a generation's ranking), while evolution itself (the population) is the same. */
START_TEST(test_judge_run)
{
    char *champ, *a, *b;
    double rec, mean8, mean3, fa, fb;
    ck_assert_int_eq(system("mkdir -p build/test-evolve && rm -rf build/test-evolve/ja build/test-evolve/jb"), 0);
    put("build/test-evolve/judge.json", "{\"schema\": \"neatbiped.config\", \"version\": 1, \"trial\": {\"output_noise\": 0.02, "
        "\"push_trials\": 3, \"push_seed\": 3, \"push_reseed\": 1, \"judge_trials\": 8, \"judge_candidates\": 4}}\n");
    same_on_threads_and_resume("build/test-evolve/judge.json", NULL, "jd", 5);
    champ = nb_test_slurp("build/test-evolve/jd1/checkpoint.json");   /* the judged fitness: evolve's own state */
    rec = json_num(strstr(champ, "\"evolve\""), "\"champion_fitness\"");
    nb_free(champ);
    champ = nb_test_slurp("build/test-evolve/jd1/champion.json");   /* and the champion's file */
    ck_assert_ptr_nonnull(strstr(champ, "\"judge_trials\":8"));
    ck_assert(json_num(strstr(champ, "\"result\""), "\"fitness\"") == rec);
    mean8 = judged_fitness("build/test-evolve/jd1/champion.json", 8);
    mean3 = judged_fitness("build/test-evolve/jd1/champion.json", 3);
    printf("judge run: champion's recorded fitness %.6f, mean of 8 trials %.6f, of 3 %.6f\n", rec, mean8, mean3);
    ck_assert_msg(fabs(rec - mean8) <= 5.01e-7, "recorded %.6f, the 8 trials' mean %.6f", rec, mean8);
    ck_assert_msg(fabs(mean8 - mean3) > 1e-6, "8 and 3 trials agree (%.6f): the test cannot tell them apart", mean8);
    nb_free(champ);
    /* every genome judged, against the best alone: strong noise and pushes, seed 3, where the two disagree */
    put("build/test-evolve/judge-all.json", "{\"schema\": \"neatbiped.config\", \"version\": 1, \"trial\": {\"output_noise\": 0.2, "
        "\"push_dv_mps\": 0.3, \"push_period_s\": 0.5, \"push_trials\": 3, \"push_seed\": 3, \"push_reseed\": 1, \"judge_trials\": 8, "
        "\"judge_candidates\": 24}}\n");
    put("build/test-evolve/judge-one.json", "{\"schema\": \"neatbiped.config\", \"version\": 1, \"trial\": {\"output_noise\": 0.2, "
        "\"push_dv_mps\": 0.3, \"push_period_s\": 0.5, \"push_trials\": 3, \"push_seed\": 3, \"push_reseed\": 1, \"judge_trials\": 8}}\n");
    ck_assert_int_eq(sh("%s/evolve --config build/test-evolve/judge-all.json --pop 24 --trial-seconds 2 --harness-gens 0 --seed 3 "
                        "--quiet --gens 3 --out build/test-evolve/ja%s%s", NULL, NULL), 0);
    ck_assert_int_eq(sh("%s/evolve --config build/test-evolve/judge-one.json --pop 24 --trial-seconds 2 --harness-gens 0 --seed 3 "
                        "--quiet --gens 3 --out build/test-evolve/jb%s%s", NULL, NULL), 0);
    a = nb_test_slurp("build/test-evolve/ja/checkpoint.json");
    b = nb_test_slurp("build/test-evolve/jb/checkpoint.json");
    fa = json_num(strstr(a, "\"evolve\""), "\"champion_fitness\"");
    fb = json_num(strstr(b, "\"evolve\""), "\"champion_fitness\"");
    printf("judge run: every genome judged keeps a champion judged %.6f, the best alone %.6f\n", fa, fb);
    ck_assert_msg(fa > fb, "judging every genome kept %.6f, the best alone %.6f", fa, fb);
    ck_assert_str_eq(strstr(a, "\"population\""), strstr(b, "\"population\""));   /* evolution itself is the same */
    nb_free(a);
    nb_free(b);
}
END_TEST

/* trial.novelty_weight > 0: NEAT selects by the blend of distance and the paths' novelty, and the archive
 * lives in the checkpoint: an interrupted run on another thread count resumes to the same bits (stats,
 * champion, archive); the blend changes the search (the population differs from the distance-only run's
 * of the same seed); a checkpoint that lost its archive is refused with a message naming it. */
START_TEST(test_novelty_resume_identical)
{
    char *a, *b, *c, *ga, *gb, *na, *nb_, msg[512];
    nb_checkpoint *k1 = NULL, *k2 = NULL;
    ck_assert_int_eq(system("mkdir -p build/test-evolve && rm -rf build/test-evolve/nv*"), 0);
    put("build/test-evolve/novelty.json", "{\"schema\": \"neatbiped.config\", \"version\": 1, \"trial\": {\"novelty_weight\": 0.5, "
               "\"novelty_archive_add\": 3, \"novelty_archive_max\": 10}}\n");
    ck_assert_int_eq(sh(EVOLVE "--config build/test-evolve/novelty.json --gens 5 --threads 1 --out build/test-evolve/nv1%s%s",
                        NULL, NULL), 0);
    ck_assert_int_eq(sh(EVOLVE "--config build/test-evolve/novelty.json --gens 2 --threads 1 --out build/test-evolve/nv2%s%s",
                        NULL, NULL), 0);
    ck_assert_int_eq(sh("%s/evolve --gens 5 --threads 2 --resume --out build/test-evolve/nv2 --quiet%s%s", NULL, NULL), 0);
    ck_assert_int_eq(sh(EVOLVE "--gens 5 --threads 1 --out build/test-evolve/nv0%s%s", NULL, NULL), 0);
    a = nb_test_stats_no_timing("build/test-evolve/nv1");
    b = nb_test_stats_no_timing("build/test-evolve/nv2");
    ck_assert_str_eq(a, b);
    ga = genome_json("build/test-evolve/nv1/champion.json");
    gb = genome_json("build/test-evolve/nv2/champion.json");
    ck_assert_str_eq(ga, gb);
    ck_assert_msg(nb_checkpoint_load("build/test-evolve/nv1/checkpoint.json", &k1, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_msg(nb_checkpoint_load("build/test-evolve/nv2/checkpoint.json", &k2, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_ptr_nonnull(nb_checkpoint_novelty(k1));
    ck_assert_int_eq(nb_novelty_size(nb_checkpoint_novelty(k1)), 10);   /* 5 generations x 3, the oldest 5 dropped */
    ck_assert_int_eq(nb_novelty_dims(nb_checkpoint_novelty(k1)), 2 * 2);   /* 2 s trials: 2 points */
    ck_assert_int_eq(nb_novelty_to_json(nb_checkpoint_novelty(k1), &na, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_novelty_to_json(nb_checkpoint_novelty(k2), &nb_, msg, sizeof msg), NB_OK);
    ck_assert_str_eq(na, nb_);
    c = nb_test_stats_no_timing("build/test-evolve/nv0");
    ck_assert_str_ne(a, c);   /* the same seed by the distance alone searched elsewhere */
    /* an archive lost from the checkpoint: refused, the folder left as it was */
    ck_assert_int_eq(nb_checkpoint_set_novelty(k2, NULL, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_checkpoint_save(k2, "build/test-evolve/nv2/checkpoint.json", msg, sizeof msg), NB_OK);
    ck_assert_int_ne(sh("%s/evolve --gens 6 --resume --out build/test-evolve/nv2 --quiet 2> build/test-evolve/nv2.err%s%s",
                        NULL, NULL), 0);
    nb_free(na);
    na = nb_test_slurp("build/test-evolve/nv2.err");
    ck_assert_msg(strstr(na, "holds no \"novelty\" archive"), "%s", na);
    free(a); free(b); free(c);
    nb_free(ga); nb_free(gb); nb_free(na); nb_free(nb_);
    nb_checkpoint_destroy(k1);
    nb_checkpoint_destroy(k2);
}
END_TEST

static int checkpoint_gen(const char *dir)
{
    char path[512], msg[256];
    nb_checkpoint *k = NULL;
    int g;
    snprintf(path, sizeof path, "%s/checkpoint.json", dir);
    ck_assert_msg(nb_checkpoint_load(path, &k, msg, sizeof msg) == NB_OK, "%s", msg);
    g = nb_pop_generation(nb_checkpoint_pop(k));
    nb_checkpoint_destroy(k);
    return g;
}

/* evolve `args` is refused (exit 2) before it makes build/test-evolve/sgbad, with `want` in what it says */
static void seed_refused(const char *args, const char *want)
{
    char cmd[1024], *err;
    snprintf(cmd, sizeof cmd, "%%s/evolve %s --quiet --out build/test-evolve/sgbad 2> build/test-evolve/sgbad.err%%s%%s", args);
    ck_assert_int_eq(sh(cmd, NULL, NULL) >> 8, 2);
    ck_assert_int_ne(access("build/test-evolve/sgbad", F_OK), 0);
    err = nb_test_slurp("build/test-evolve/sgbad.err");
    ck_assert_msg(strstr(err, want), "%s", err);
    nb_free(err);
}

/* --seed-genome (nb_pop_create_from_genome): generation 0 is the file's genome and its weight-mutated copies, so
 * its best walks at least as the genome did in its own run under the same trial; the same bits on one thread and
 * two and across a resume, and unlike a run from random genomes; the provenance names the file and how it was
 * made; a genome that does not fit the trial's controller, or the flag beside --resume or --from, is refused
 * before any folder is made. */
START_TEST(test_seed_genome_run)
{
    char *champ, *src, line[512];
    double seed_fit, gen0_best = -1;
    int gen;
    FILE *f;
    ck_assert_int_eq(system("mkdir -p build/test-evolve && rm -rf build/test-evolve/sg*"), 0);
    put("build/test-evolve/sg.json", "{\"schema\": \"neatbiped.config\", \"version\": 1, \"trial\": {\"clock_hz\": 0.9}}\n");
    ck_assert_int_eq(sh("%s/evolve --config build/test-evolve/sg.json --pop 24 --trial-seconds 2 --harness-gens 0 --seed 4 "
                        "--quiet --gens 3 --threads 1 --out build/test-evolve/sgsrc%s%s", NULL, NULL), 0);
    src = nb_test_slurp("build/test-evolve/sgsrc/champion.json");
    seed_fit = json_num(strstr(src, "\"result\""), "\"fitness_in_generation\"");
    same_on_threads_and_resume("build/test-evolve/sg.json --seed-genome build/test-evolve/sgsrc/champion.json",
                               "build/test-evolve/sg.json", "sgr", 4);
    f = fopen("build/test-evolve/sgr1/stats.csv", "r");
    ck_assert_ptr_nonnull(f);
    ck_assert_ptr_nonnull(fgets(line, sizeof line, f));   /* the header */
    while (fgets(line, sizeof line, f)) {
        double fit;
        ck_assert_int_eq(sscanf(line, "%d,%*f,%lf", &gen, &fit), 2);
        if (gen == 0) gen0_best = fit;
    }
    fclose(f);
    printf("seed genome: fitness %.5f in its own run, generation 0's best from it %.5f\n", seed_fit, gen0_best);
    ck_assert_msg(gen0_best >= seed_fit - 5e-5, "generation 0's best %.5f, the seed genome's %.5f", gen0_best, seed_fit);
    champ = nb_test_slurp("build/test-evolve/sgr1/champion.json");
    ck_assert_msg(strstr(champ, " ; generation 0 from the genome of build/test-evolve/sgsrc/champion.json, made by: ")
                  && strstr(champ, "--seed 4"), "%s", champ);
    nb_free(champ);
    nb_free(src);
    /* a genome of 13 inputs (the clock's) under a trial without a clock (11): refused, nothing made */
    seed_refused("--seed-genome build/test-evolve/sgsrc/champion.json --pop 24 --gens 2",
                 "--seed-genome build/test-evolve/sgsrc/champion.json: the genome has 13 inputs");
    seed_refused("--seed-genome build/test-evolve/nothing.json --config build/test-evolve/sg.json",
                 "--seed-genome build/test-evolve/nothing.json: ");
    {   /* a genome whose markers leave the run too little room: refused before the folder too */
        nb_neat_config nc;
        nb_genome *h = NULL;
        char *js = NULL, *at, msg[256];
        FILE *w;
        nb_neat_config_default(&nc);
        nc.num_inputs = 13;   /* the clock's */
        nc.num_outputs = 4;
        ck_assert_int_eq(nb_genome_create_minimal(&nc, 1, &h, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_genome_to_json(h, &js, msg, sizeof msg), NB_OK);
        at = strstr(js, "\"marker\":59,");   /* the last connection's: 3 * (2 + 13) + 14 */
        ck_assert_ptr_nonnull(at);
        w = fopen("build/test-evolve/sgbig.json", "w");
        ck_assert_ptr_nonnull(w);
        fprintf(w, "%.*s\"marker\":3000000000,%s", (int)(at - js), js, at + strlen("\"marker\":59,"));
        fclose(w);
        nb_free(js);
        nb_genome_destroy(h);
        seed_refused("--seed-genome build/test-evolve/sgbig.json --config build/test-evolve/sg.json",
                     "connection marker 3000000000 leaves too little room");
    }
    seed_refused("--seed-genome build/test-evolve/sgsrc/champion.json --from build/test-evolve/sgsrc", "drop --from");
    ck_assert_int_eq(sh("%s/evolve --seed-genome build/test-evolve/sgsrc/champion.json --resume --quiet "
                        "--out build/test-evolve/sgr1 2> /dev/null%s%s", NULL, NULL) >> 8, 2);
    ck_assert_int_ne(access("build/test-evolve/sgbad", F_OK), 0);
}
END_TEST

/* --from: a new run from another run's population under new trial settings (a curriculum) */
START_TEST(test_from_another_run)
{
    char *a, *b, *ga, *gb, *err, msg[512];
    nb_checkpoint *k = NULL;
    ck_assert_int_eq(system("mkdir -p build/test-evolve && rm -rf build/test-evolve/fr*"), 0);
    ck_assert_int_eq(sh(EVOLVE "--gens 2 --threads 1 --out build/test-evolve/fr0%s%s", NULL, NULL), 0);
    put("build/test-evolve/fr.json", "{\"schema\": \"neatbiped.config\", \"version\": 1, \"neat\": {\"pop_size\": 24}, "
               "\"trial\": {\"duration_s\": 3, \"harness_gens\": 0, \"biped\": {\"hip_sagittal_range\": 0.3}}}\n");
    put("build/test-evolve/frneat.json", "{\"schema\": \"neatbiped.config\", \"version\": 1, \"neat\": {\"pop_size\": 24, \"add_node_prob\": 0.05}}\n");
    put("build/test-evolve/frclock.json", "{\"schema\": \"neatbiped.config\", \"version\": 1, \"trial\": {\"clock_hz\": 0.9}}\n");
    ck_assert_int_eq(sh("%s/evolve --from build/test-evolve/fr0 --config build/test-evolve/fr.json --gens 4 --threads 1 "
                        "--quiet --out build/test-evolve/fr1%s%s", NULL, NULL), 0);
    ck_assert_int_eq(sh("%s/evolve --from build/test-evolve/fr0/checkpoint.json --config build/test-evolve/fr.json --gens 4 "
                        "--threads 2 --quiet --out build/test-evolve/fr2%s%s", NULL, NULL), 0);
    ck_assert_msg(nb_checkpoint_load("build/test-evolve/fr1/checkpoint.json", &k, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_pop_generation(nb_checkpoint_pop(k)), 4);
    ck_assert_int_eq(nb_pop_size(nb_checkpoint_pop(k)), 24);   /* the population's NEAT settings, not the config's */
    ck_assert(nb_checkpoint_trial(k)->duration_s == 3);
    ck_assert(nb_checkpoint_trial(k)->biped.hip_sagittal_range == 0.3);
    ck_assert_str_eq(nb_checkpoint_morph(k), "female-p50");
    ck_assert_int_eq((int)nb_checkpoint_run_state(k)->seed, 5);
    ck_assert_msg(strstr(nb_checkpoint_command(k), " ; from build/test-evolve/fr0/checkpoint.json at generation 2, made by: ")
                  && strstr(nb_checkpoint_command(k), "--seed 5"), "%s", nb_checkpoint_command(k));
    nb_checkpoint_destroy(k);
    k = NULL;
    a = nb_test_stats_no_timing("build/test-evolve/fr1");
    b = nb_test_stats_no_timing("build/test-evolve/fr2");
    ck_assert_str_eq(a, b);   /* as every run: the same bits on one thread and two */
    ck_assert_msg(strstr(a, "\n2,") && strstr(a, "\n3,") && !strstr(a, "\n1,"), "%s", a);   /* generations 2 and 3 */
    ga = genome_json("build/test-evolve/fr1/champion.json");
    gb = genome_json("build/test-evolve/fr2/champion.json");
    ck_assert_str_eq(ga, gb);
    free(a); free(b);
    nb_free(ga); nb_free(gb);
    /* no --config: the run's own trial settings, on another body */
    ck_assert_int_eq(sh("%s/evolve --from build/test-evolve/fr0 --morph male-p50 --gens 3 --threads 1 --quiet "
                        "--out build/test-evolve/fr3%s%s", NULL, NULL), 0);
    ck_assert_msg(nb_checkpoint_load("build/test-evolve/fr3/checkpoint.json", &k, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_str_eq(nb_checkpoint_morph(k), "male-p50");
    ck_assert(nb_checkpoint_trial(k)->duration_s == 2);
    ck_assert_int_eq(nb_pop_generation(nb_checkpoint_pop(k)), 3);
    nb_checkpoint_destroy(k);
    /* refused, and no folder made: a population that cannot take the config's inputs, a missing run, and
     * what a population brings itself (its size, its random state) or a resume */
    ck_assert_int_eq(sh("%s/evolve --from build/test-evolve/fr0 --config build/test-evolve/frclock.json --gens 4 --quiet "
                        "--out build/test-evolve/fr4 2> build/test-evolve/fr4.err%s%s", NULL, NULL) >> 8, 2);
    err = nb_test_slurp("build/test-evolve/fr4.err");
    ck_assert_msg(strstr(err, "--from build/test-evolve/fr0/checkpoint.json: its networks have 11 inputs"), "%s", err);
    nb_free(err);
    /* under trial.ankle_outputs 1 a 4-output population gets the ankles' two outputs, unconnected (nb_pop_add_outputs;
     * tests/test_ankles.c: the gaits are the same bits); a population with other outputs is refused */
    put("build/test-evolve/frankle.json", "{\"schema\": \"neatbiped.config\", \"version\": 1, \"trial\": {\"duration_s\": 2, "
               "\"ankle_outputs\": 1}}\n");
    ck_assert_int_eq(sh("%s/evolve --from build/test-evolve/fr0 --config build/test-evolve/frankle.json --gens 3 --threads 1 --quiet "
                        "--out build/test-evolve/fr7%s%s", NULL, NULL), 0);
    ck_assert_msg(nb_checkpoint_load("build/test-evolve/fr7/checkpoint.json", &k, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_pop_config(nb_checkpoint_pop(k))->num_outputs, 6);
    ck_assert_int_eq(nb_genome_num_outputs(nb_pop_genome(nb_checkpoint_pop(k), 0)), 6);
    ck_assert_msg(strstr(nb_checkpoint_command(k), "(the ankles' two outputs added, unconnected)"), "%s", nb_checkpoint_command(k));
    nb_checkpoint_destroy(k);
    k = NULL;
    put("build/test-evolve/frankle0.json", "{\"schema\": \"neatbiped.config\", \"version\": 1, \"trial\": {\"ankle_outputs\": 0}}\n");
    ck_assert_int_eq(sh("%s/evolve --from build/test-evolve/fr7 --config build/test-evolve/frankle0.json --gens 4 --quiet "
                        "--out build/test-evolve/fr4 2> build/test-evolve/fr4.err%s%s", NULL, NULL) >> 8, 2);
    err = nb_test_slurp("build/test-evolve/fr4.err");
    ck_assert_msg(strstr(err, "11 inputs and 6 outputs") && strstr(err, "needs 11 and 4") && strstr(err, "trial.ankle_outputs 0"),
                  "%s", err);
    nb_free(err);
    /* a new run takes its output count from the trial: 6 with the ankles */
    put("build/test-evolve/frankle6.json", "{\"schema\": \"neatbiped.config\", \"version\": 1, \"neat\": {\"pop_size\": 12}, "
               "\"trial\": {\"duration_s\": 1, \"harness_gens\": 0, \"ankle_outputs\": 1}}\n");
    ck_assert_int_eq(sh("%s/evolve --config build/test-evolve/frankle6.json --gens 1 --threads 1 --quiet "
                        "--out build/test-evolve/fr6%s%s", NULL, NULL), 0);
    ck_assert_msg(nb_checkpoint_load("build/test-evolve/fr6/checkpoint.json", &k, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_pop_config(nb_checkpoint_pop(k))->num_outputs, 6);
    ck_assert_int_eq(nb_checkpoint_trial(k)->ankle_outputs, 1);
    nb_checkpoint_destroy(k);
    k = NULL;
    /* its champion replays with the ankle targets in the CSV and their reversals in the gait metrics */
    ck_assert_int_eq(sh("%s/replay build/test-evolve/fr6/champion.json --seconds 2 --json --csv build/test-evolve/fr6.csv "
                        "> build/test-evolve/fr6.out%s%s", NULL, NULL), 0);
    err = nb_test_slurp("build/test-evolve/fr6.csv");
    ck_assert_msg(strstr(err, ",target_knee_l,target_ankle_r_sagittal,target_ankle_r_coronal,target_ankle_l_sagittal,"
                              "target_ankle_l_coronal,trunk_x"), "%.300s", err);
    nb_free(err);
    err = nb_test_slurp("build/test-evolve/fr6.out");
    ck_assert_msg(strstr(err, "\"ankle_l_coronal\":"), "%s", err);
    nb_free(err);
    ck_assert_int_eq(sh("%s/evolve --from build/test-evolve/nothing --gens 4 --quiet --out build/test-evolve/fr4 "
                        "2> build/test-evolve/fr4.err%s%s", NULL, NULL) >> 8, 2);
    err = nb_test_slurp("build/test-evolve/fr4.err");
    ck_assert_msg(strstr(err, "--from: ") && strstr(err, "build/test-evolve/nothing"), "%s", err);
    nb_free(err);
    ck_assert_int_eq(sh("%s/evolve --from build/test-evolve/fr0 --seed 6 --out build/test-evolve/fr4 2>/dev/null%s%s", NULL, NULL) >> 8, 2);
    ck_assert_int_eq(sh("%s/evolve --from build/test-evolve/fr0 --pop 30 --out build/test-evolve/fr4 2>/dev/null%s%s", NULL, NULL) >> 8, 2);
    ck_assert_int_eq(sh("%s/evolve --from build/test-evolve/fr0 --resume --out build/test-evolve/fr1 2>/dev/null%s%s", NULL, NULL) >> 8, 2);
    ck_assert_int_eq(sh("%s/evolve --from build/test-evolve/fr0 --config build/test-evolve/frneat.json --gens 4 --out "
                        "build/test-evolve/fr4 2> build/test-evolve/fr4.err%s%s", NULL, NULL) >> 8, 2);
    err = nb_test_slurp("build/test-evolve/fr4.err");
    ck_assert_msg(strstr(err, "neat.add_node_prob is 0.050000000000000003 there and 0.029999999999999999 in "
                              "build/test-evolve/fr0/checkpoint.json"), "%s", err);
    nb_free(err);
    ck_assert_int_eq(sh("%s/evolve --from build/test-evolve/fr0 --gens 1 --out build/test-evolve/fr4 2> build/test-evolve/fr4.err%s%s",
                        NULL, NULL) >> 8, 2);
    err = nb_test_slurp("build/test-evolve/fr4.err");
    ck_assert_msg(strstr(err, "--gens 1: the population of build/test-evolve/fr0/checkpoint.json is at generation 2"), "%s", err);
    nb_free(err);
    ck_assert_int_eq(sh("%s/evolve --from build/test-evolve/fr0 --gens 4 2>/dev/null%s%s", NULL, NULL) >> 8, 2);   /* no --out */
    ck_assert_int_ne(system("test -e build/test-evolve/fr4"), 0);
    /* the source's own folder, even with --overwrite: refused, the source run intact */
    a = nb_test_stats_no_timing("build/test-evolve/fr0");
    ck_assert_int_eq(sh("%s/evolve --from build/test-evolve/fr0 --gens 4 --overwrite --out build/test-evolve/./fr0 "
                        "2> build/test-evolve/fr4.err%s%s", NULL, NULL) >> 8, 2);
    err = nb_test_slurp("build/test-evolve/fr4.err");
    ck_assert_msg(strstr(err, "is the folder of --from"), "%s", err);
    nb_free(err);
    b = nb_test_stats_no_timing("build/test-evolve/fr0");
    ck_assert_str_eq(a, b);
    free(a); free(b);
    ck_assert_int_eq(checkpoint_gen("build/test-evolve/fr0"), 2);
    /* nothing to do (--gens at the population's generation): a folder to resume, no champion claimed */
    ck_assert_int_eq(sh("%s/evolve --from build/test-evolve/fr0 --gens 2 --out build/test-evolve/fr5 > build/test-evolve/fr5.out "
                        "2>&1%s%s", NULL, NULL), 0);
    err = nb_test_slurp("build/test-evolve/fr5.out");
    ck_assert_msg(strstr(err, "nothing to do") && strstr(err, "no champion yet"), "%s", err);
    nb_free(err);
    ck_assert_int_eq(checkpoint_gen("build/test-evolve/fr5"), 2);
    ck_assert_int_eq(sh("%s/evolve --resume --gens 3 --threads 1 --quiet --out build/test-evolve/fr5%s%s", NULL, NULL), 0);
    ck_assert_int_eq(checkpoint_gen("build/test-evolve/fr5"), 3);
    /* the new run resumes as any other, under its new settings */
    ck_assert_int_eq(sh("%s/evolve --resume --gens 5 --threads 1 --quiet --out build/test-evolve/fr1%s%s", NULL, NULL), 0);
    a = nb_test_stats_no_timing("build/test-evolve/fr1");
    ck_assert_msg(strstr(a, "\n4,"), "%s", a);
    free(a);
}
END_TEST

START_TEST(test_bad_input)
{
    ck_assert_int_eq(system("mkdir -p build/test-evolve && printf '{\"schema\":' > build/test-evolve/bad.json"), 0);
    ck_assert_int_ne(sh("%s/evolve --morph nobody --gens 1 --out build/test-evolve/x%s%s 2>/dev/null", NULL, NULL), 0);
    ck_assert_int_ne(sh("%s/evolve --gens 1 --config build/test-evolve/bad.json --out build/test-evolve/x%s%s 2>/dev/null",
                        NULL, NULL), 0);
    ck_assert_int_ne(sh("%s/replay build/test-evolve/bad.json%s%s 2>/dev/null", NULL, NULL), 0);
    ck_assert_int_ne(sh("%s/replay build/test-evolve/missing.json%s%s 2>/dev/null", NULL, NULL), 0);
    ck_assert_int_ne(sh("%s/evolve --pop%s%s 2>/dev/null", NULL, NULL), 0);
    /* the message names the problem */
    ck_assert_int_eq(sh("%s/evolve --morph nobody --gens 1 --out build/test-evolve/x 2> build/test-evolve/err.txt%s%s; true",
                        NULL, NULL), 0);
    {
        char *e = nb_test_slurp("build/test-evolve/err.txt");
        ck_assert_msg(strstr(e, "nobody") != NULL, "message: %s", e);
        nb_free(e);
    }
}
END_TEST

static int count_rows(const char *dir)
{
    char path[512], *t, *p;
    int n = 0;
    snprintf(path, sizeof path, "%s/stats.csv", dir);
    t = nb_test_slurp(path);
    for (p = t; *p; p++) n += *p == '\n';
    nb_free(t);
    return n - 1;   /* header */
}

/* A folder holding a run is never clobbered: a plain run refuses it, --resume needs a checkpoint,
 * --gens is remembered, a damaged checkpoint is refused with a message (no crash), and a run
 * stopped by SIGTERM checkpoints, exits 128+15 and resumes to the same result. */
START_TEST(test_folder_safety_and_signals)
{
    char *a, *b;
    int rc;
    ck_assert_int_eq(system("rm -rf build/test-evolve2 && mkdir -p build/test-evolve2"), 0);
    ck_assert_int_eq(sh(EVOLVE "--gens 2 --out build/test-evolve2/f%s%s", NULL, NULL), 0);
    rc = sh(EVOLVE "--gens 2 --out build/test-evolve2/f%s%s 2>/dev/null", NULL, NULL);
    ck_assert_int_eq(WEXITSTATUS(rc), 2);                                   /* refuses to clobber */
    ck_assert_int_ne(sh("%s/evolve --resume --out build/test-evolve2/none --quiet%s%s 2>/dev/null", NULL, NULL), 0);
    ck_assert_int_eq(sh("%s/evolve --resume --out build/test-evolve2/f --quiet%s%s", NULL, NULL), 0);
    ck_assert_int_eq(count_rows("build/test-evolve2/f"), 2);                /* --gens 2 remembered */
    ck_assert_int_eq(sh("%s/evolve --resume --gens 3 --out build/test-evolve2/f --quiet%s%s", NULL, NULL), 0);
    ck_assert_int_eq(count_rows("build/test-evolve2/f"), 3);
    ck_assert_int_eq(sh(EVOLVE "--gens 1 --overwrite --out build/test-evolve2/f%s%s", NULL, NULL), 0);
    ck_assert_int_eq(count_rows("build/test-evolve2/f"), 1);                /* replaced on request */
    /* damaged checkpoints: truncated, and the population member removed */
    ck_assert_int_eq(system("mkdir -p build/test-evolve2/d && head -c 3000 build/test-evolve2/f/checkpoint.json "
                            "> build/test-evolve2/d/checkpoint.json"), 0);
    rc = sh("%s/evolve --resume --out build/test-evolve2/d --quiet%s%s 2> build/test-evolve2/d/err.txt", NULL, NULL);
    ck_assert(WIFEXITED(rc) && WEXITSTATUS(rc) == 1);
    a = nb_test_slurp("build/test-evolve2/d/err.txt");
    ck_assert_msg(strstr(a, "checkpoint") != NULL, "message: %s", a);
    nb_free(a);
    ck_assert_int_eq(system("printf '{\"schema\":\"neatbiped.evolve_checkpoint\",\"version\":1,\"evolve\":{},"
                            "\"trial\":{}}\\n\"population\": 1' > build/test-evolve2/d/checkpoint.json"), 0);
    rc = sh("%s/evolve --resume --out build/test-evolve2/d --quiet%s%s 2>/dev/null", NULL, NULL);
    ck_assert(WIFEXITED(rc) && WEXITSTATUS(rc) == 1);
    /* SIGTERM: finish the generation, checkpoint, exit 143; the resumed run equals an uninterrupted one */
    ck_assert_int_eq(sh(EVOLVE "--gens 30 --out build/test-evolve2/u%s%s", NULL, NULL), 0);
    /* the signal comes once two generations are done (30 take ~3 s), so it always interrupts */
    rc = sh("(" EVOLVE "--gens 30 --out build/test-evolve2/s & pid=$!; "
            "i=0; while [ \"$(cat build/test-evolve2/s/stats.csv 2>/dev/null | wc -l)\" -lt 3 ] && [ $i -lt 1500 ]; "
            "do sleep 0.02; i=$((i+1)); done; "
            "kill -TERM $pid; wait $pid; echo $? > build/test-evolve2/s.rc)%s%s", NULL, NULL);
    ck_assert_int_eq(rc, 0);
    a = nb_test_slurp("build/test-evolve2/s.rc");
    ck_assert_msg(atoi(a) == 143, "exit status %s", a);
    nb_free(a);
    rc = count_rows("build/test-evolve2/s");
    ck_assert_msg(rc >= 2 && rc < 30, "%d generations before the signal took effect", rc);
    ck_assert_int_eq(sh("%s/evolve --resume --out build/test-evolve2/s --quiet%s%s", NULL, NULL), 0);
    a = nb_test_stats_no_timing("build/test-evolve2/u");
    b = nb_test_stats_no_timing("build/test-evolve2/s");
    ck_assert_str_eq(a, b);
    free(a);
    free(b);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("evolve");
    TCase *t = tcase_create("programs");
    SRunner *r;
    int failed;
    tcase_add_test(t, test_threads_and_resume_identical);
    tcase_add_test(t, test_replay_reproduces_champion);
    tcase_add_loop_test(t, test_champion_by_objective, 0, 2);
    tcase_add_test(t, test_novelty_resume_identical);
    tcase_add_test(t, test_push_reseed_run);
    tcase_add_test(t, test_output_noise_run);
    tcase_add_test(t, test_judge_run);
    tcase_add_test(t, test_gated_run);
    tcase_add_test(t, test_seed_genome_run);
    tcase_add_test(t, test_from_another_run);
    tcase_add_test(t, test_bad_input);
    tcase_add_test(t, test_folder_safety_and_signals);
    tcase_set_timeout(t, 600);
    suite_add_tcase(s, t);
    r = srunner_create(s);
    srunner_run_all(r, CK_NORMAL);
    failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed ? 1 : 0;
}
