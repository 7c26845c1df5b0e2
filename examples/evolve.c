/* evolve: the paper's experiment. NEAT evolves bilateral controllers for one morphology, every
 * trial run in parallel on all cores (results identical to a one-thread run with the same seed),
 * with the harness fading over the first generations, atomic checkpoints and resume.
 *
 * usage: evolve [--config FILE] [--morph NAME] [--pop N] [--gens G] [--seed S] [--threads T]
 *               [--out DIR] [--resume | --from RUN | --seed-genome FILE] [--trial-seconds X]
 *               [--harness-gens H] [--checkpoint-every K] [--overwrite] [--quiet]
 * Leaves in DIR: checkpoint.json (the population, evolve's own state and the trial settings, one
 * atomic file; --resume continues from it with its own settings; --from starts a new run in DIR from
 * another run's population under new trial settings; --seed-genome makes generation 0 from one genome
 * and its weight-mutated copies), stats.csv (one row per generation),
 * champion.json (the best walker judged with the harness OFF, with its provenance) and best_gen.json
 * (the last generation's best, with its unassisted result). */
#include "neatbiped/neatbiped.h"
#include "cli.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define MSG 512

#ifdef NB_WITH_MPI
#include "evolve_mpi.h"
#endif
static int g_mpi;   /* --mpi: this is rank 0 of an MPI job, the trials run on the other ranks */

static volatile sig_atomic_t g_stop;   /* the signal that asked to stop, or 0 */
static void on_signal(int sig) { g_stop = sig; }
static void on_usr1(int sig) { if (!g_stop) g_stop = sig; }   /* --mpi: mpirun forwards SIGUSR1 to every rank */

/* One evolve per output folder: a POSIX record lock on DIR/.lock, held while the process lives.
 * Returns the descriptor, or -1 if the file cannot be created, -2 if another process holds the
 * lock, -3 if it cannot be locked (errno says why). */
static int lock_folder(const char *dir)
{
    char path[4096];
    struct flock fl;
    int fd, e;
    snprintf(path, sizeof path, "%s/.lock", dir);
    fd = open(path, O_RDWR | O_CREAT, 0644);
    if (fd < 0) return -1;
    memset(&fl, 0, sizeof fl);
    fl.l_type = F_WRLCK;
    fl.l_whence = SEEK_SET;
    if (fcntl(fd, F_SETLK, &fl) != 0) {
        e = errno;
        close(fd);
        errno = e;
        return e == EACCES || e == EAGAIN ? -2 : -3;
    }
    return fd;   /* kept open: the lock lasts until exit */
}

/* Temporary files a killed writer left behind (the atomic writes' "NAME.tmp.XXXXXX"). */
static void remove_stale_tmp(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char path[4096];
    if (!d) return;
    while ((e = readdir(d)) != NULL)
        if (strstr(e->d_name, ".tmp.")) {
            snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
            remove(path);
        }
    closedir(d);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ------------------------------------------------------------------ files */

static char *join(const char *dir, const char *name)
{
    size_t n = strlen(dir) + strlen(name) + 2;
    char *p = malloc(n);
    if (p) snprintf(p, n, "%s/%s", dir, name);
    return p;
}

static int mkdirs(const char *path)
{
    char tmp[4096];
    size_t i, n = strlen(path);
    if (n >= sizeof tmp) return -1;
    memcpy(tmp, path, n + 1);
    for (i = 1; i <= n; i++) {
        if (tmp[i] == '/' || tmp[i] == 0) {
            char c = tmp[i];
            tmp[i] = 0;
            if (mkdir(tmp, 0777) != 0 && errno != EEXIST) return -1;
            tmp[i] = c;
        }
    }
    return 0;
}

typedef struct {
    char command[2048];
    char morph[64];
    uint64_t seed;
    double wall_s;            /* wall time spent in earlier runs of this output folder */
    long evaluations;
    int champ_gen;            /* -1: no champion yet; the champion's genome lives in champion.json */
    double champ_distance, champ_duration, champ_fitness_harness, champ_fitness;
    nb_termination champ_term;
    const nb_trial_config *tcfg;  /* the trials' settings, recorded in champion files and checkpoints */
    int gens, ckpt_every;     /* the run's target and checkpoint period (a resume keeps them) */
} run_state;

/* The measure a champion is kept by. The paper's is the distance; with trial.upright_weight, speed_cap_mps or
 * upright_bonus_mps > 0, trial.bodies > 1 or trial.push_trials > 1 (with pushes, output_noise or sensor_noise) it
 * is the unassisted fitness (the time upright, the credited speed, the other bodies, the other pushes or noise),
 * so that the champion is the best by the objective evolution ran with. */
static int by_fitness(const nb_trial_config *tc)
{
    return tc->upright_weight > 0 || tc->speed_cap_mps > 0 || tc->upright_bonus_mps > 0 || tc->bodies > 1 ||
           ((tc->push_dv_mps > 0 || tc->output_noise > 0 || tc->sensor_noise > 0) && tc->push_trials > 1);
}

/* Is this generation's unassisted result a better champion than the one so far? */
static int better_champion(const nb_trial_config *tc, const nb_trial_result *ua, const run_state *rs)
{
    return by_fitness(tc) ? ua->fitness > rs->champ_fitness : ua->distance_m > rs->champ_distance;
}

/* The generation's best k by fitness (ties to the lower index), into cand[0..k-1], best first: the champion's
 * judge's candidates (trial.judge_candidates). O(k n), k <= 64. */
static void top_candidates(const nb_trial_result *res, int n, int k, int *cand)
{
    int j, i, m;
    for (j = 0; j < k; j++) {
        int b = -1;
        for (i = 0; i < n; i++) {
            for (m = 0; m < j && cand[m] != i; m++) {}
            if (m < j) continue;   /* taken */
            if (b < 0 || res[i].fitness > res[b].fitness) b = i;
        }
        cand[j] = b;
    }
}

/* Champion file (the library's champion document): the genome with what produced it. */
static nb_status write_champion(const char *path, const nb_genome *g, const run_state *rs, int gen, double wall,
                                const nb_trial_result *r, double fit_h, char *msg, size_t msg_size)
{
    nb_champion *c = NULL;
    nb_provenance prov;
    nb_champion_result res;
    nb_status s;
    memset(&prov, 0, sizeof prov);
    prov.command = rs->command;
    prov.seed = rs->seed;
    prov.generation = gen;
    prov.wall_time_s = floor(wall * 10 + 0.5) / 10;
    prov.evaluations = rs->evaluations;
    prov.library = nb_version();
    prov.build = nb_build_id();
    res.distance_m = r->distance_m;
    res.duration_s = r->duration_s;
    res.termination = r->termination;
    res.harness = 0;
    res.fitness_in_generation = fit_h;
    res.fitness = r->fitness;   /* the judged fitness (trial.judge_trials' mean) */
    if ((s = nb_champion_create(g, &c, msg, msg_size)) == NB_OK &&
        (s = nb_champion_set_morph(c, rs->morph, msg, msg_size)) == NB_OK &&
        (s = nb_champion_set_trial(c, rs->tcfg, msg, msg_size)) == NB_OK &&   /* a replay repeats exactly these trials */
        (s = nb_champion_set_provenance(c, &prov, msg, msg_size)) == NB_OK &&
        (s = nb_champion_set_result(c, &res, msg, msg_size)) == NB_OK)
        s = nb_champion_save(c, path, msg, msg_size);
    nb_champion_destroy(c);
    return s;
}

/* The checkpoint (the library's run checkpoint): evolve's own state, the trial settings and the
 * population, in ONE file written atomically, so a crash can never leave the two halves out of step. */
static nb_status save_checkpoint(const char *path, nb_checkpoint *ck, const run_state *rs, char *msg, size_t msg_size)
{
    nb_run_state st;
    nb_status s;
    nb_run_state_default(&st);
    st.seed = rs->seed;
    st.wall_time_s = rs->wall_s;
    st.evaluations = rs->evaluations;
    st.gens = rs->gens;
    st.checkpoint_every = rs->ckpt_every;
    st.champion_generation = rs->champ_gen;
    st.champion_distance_m = rs->champ_distance;
    st.champion_duration_s = rs->champ_duration;
    st.champion_fitness_in_generation = rs->champ_fitness_harness;
    st.champion_fitness = rs->champ_fitness;
    st.champion_termination = rs->champ_term;
    if ((s = nb_checkpoint_set_command(ck, rs->command, msg, msg_size)) != NB_OK ||
        (s = nb_checkpoint_set_run_state(ck, &st, msg, msg_size)) != NB_OK)
        return s;
    return nb_checkpoint_save(ck, path, msg, msg_size);
}

/* --mpi: a periodic checkpoint is written by a thread while the next generation's trials run on
 * the workers (rank 0 only waits then), and joined before that generation's fitnesses are set, so
 * it holds exactly what a synchronous save would. The last one, and one after a stop, is synchronous. */
typedef struct {
    pthread_t th;
    int active;
    const char *path;
    nb_checkpoint *ck;
    run_state rs;             /* a copy: the main thread goes on updating its own */
    nb_status s;
    char msg[MSG];
} bg_checkpoint;

static void *bg_checkpoint_main(void *arg)
{
    bg_checkpoint *b = (bg_checkpoint *)arg;
    b->s = save_checkpoint(b->path, b->ck, &b->rs, b->msg, sizeof b->msg);
    return NULL;
}

/* Waits for a checkpoint being written; 1 if it failed (after a warning), else 0. */
static int bg_checkpoint_join(bg_checkpoint *b)
{
    if (!b->active) return 0;
    pthread_join(b->th, NULL);
    b->active = 0;
    if (b->s == NB_OK) return 0;
    fprintf(stderr, "evolve: warning: checkpoint not written: %s\n", b->msg);
    return 1;
}

/* Loads a checkpoint file (read once; every field checked by the library, errors naming the file
 * and the field): the population (owned by *ck), evolve's state into rs and the trial settings. */
static nb_status load_checkpoint(const char *path, nb_checkpoint **ck, run_state *rs, nb_trial_config *tc, char *msg,
                                 size_t msg_size)
{
    const nb_run_state *st;
    nb_status s = nb_checkpoint_load(path, ck, msg, msg_size);
    if (s != NB_OK) return s;
    st = nb_checkpoint_run_state(*ck);
    *tc = *nb_checkpoint_trial(*ck);
    snprintf(rs->command, sizeof rs->command, "%s", nb_checkpoint_command(*ck));
    snprintf(rs->morph, sizeof rs->morph, "%s", nb_checkpoint_morph(*ck));
    rs->seed = st->seed;
    rs->wall_s = st->wall_time_s;
    rs->evaluations = (long)st->evaluations;
    rs->champ_gen = st->champion_generation;
    rs->champ_distance = st->champion_distance_m;
    rs->champ_duration = st->champion_duration_s;
    rs->champ_fitness = st->champion_fitness;
    rs->champ_fitness_harness = st->champion_fitness_in_generation;
    rs->champ_term = st->champion_termination;
    rs->gens = st->gens;
    rs->ckpt_every = st->checkpoint_every;
    return NB_OK;
}

/* stats.csv is rewritten atomically each generation from the rows kept in memory, so a resume
 * drops the rows of generations after the checkpoint. */
typedef struct { char **rows; int n, cap; } csv_rows;

static int csv_push(csv_rows *c, const char *line)
{
    char *copy;
    if (c->n == c->cap) {
        int cap = c->cap ? 2 * c->cap : 256;
        char **rows = realloc(c->rows, (size_t)cap * sizeof *rows);
        if (!rows) return -1;
        c->rows = rows;
        c->cap = cap;
    }
    if (!(copy = strdup(line))) return -1;
    c->rows[c->n++] = copy;
    return 0;
}

static void csv_load(const char *path, csv_rows *c, int below_gen)
{
    char *text = NULL, *line, *save = NULL;
    if (nb_file_read(path, &text, NULL, NULL, 0) != NB_OK) return;
    for (line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        if (line[0] < '0' || line[0] > '9') continue;   /* header */
        if (atoi(line) < below_gen) csv_push(c, line);
    }
    nb_free(text);
}

static nb_status csv_write(const char *path, const csv_rows *c, char *msg, size_t msg_size)
{
    static const char *header = "generation,harness,best_fitness,mean_fitness,species,compat_threshold,"
                                "mean_nodes,mean_conns,best_unassisted_m,champion_m,evals_per_s,gen_seconds\n";
    size_t len = strlen(header), off;
    char *buf;
    int i;
    nb_status s;
    for (i = 0; i < c->n; i++) len += strlen(c->rows[i]) + 1;
    buf = malloc(len + 1);
    if (!buf) return NB_ERR_NOMEM;
    off = (size_t)sprintf(buf, "%s", header);
    for (i = 0; i < c->n; i++) off += (size_t)sprintf(buf + off, "%s\n", c->rows[i]);
    s = nb_file_write_atomic(path, buf, off, msg, msg_size);
    free(buf);
    return s;
}

/* The first NEAT setting in which a and b differ (their JSON, member by member): its name and both
 * values, as the JSON writes them; 0 if they agree. */
static int neat_differs(const nb_neat_config *a, const nb_neat_config *b, char field[64], char va[64], char vb[64])
{
    char *ja = NULL, *jb = NULL, msg[MSG];
    int differ = 0;
    if (nb_neat_config_to_json(a, &ja, msg, sizeof msg) == NB_OK && nb_neat_config_to_json(b, &jb, msg, sizeof msg) == NB_OK &&
        strcmp(ja, jb) != 0) {
        const char *pa = ja, *pb = jb, *k, *e;
        size_t i = 0;
        while (pa[i] && pa[i] == pb[i]) i++;
        for (k = pa + i; k > pa && !(k[-1] == '"' && k > pa + 1 && (k[-2] == ',' || k[-2] == '{')); k--) {}
        e = strchr(k, '"');
        snprintf(field, 64, "%.*s", e ? (int)(e - k) : 0, k);
        differ = 1;
        if (e && e[1] == ':') {
            const char *v = e + 2, *w = pb + (v - pa);
            snprintf(va, 64, "%.*s", (int)strcspn(v, ",}"), v);
            snprintf(vb, 64, "%.*s", (int)strcspn(w, ",}"), w);
        } else {
            snprintf(va, 64, "?");
            snprintf(vb, 64, "?");
        }
    }
    nb_free(ja);
    nb_free(jb);
    return differ;
}

static void usage(FILE *f)
{
    fprintf(f, "usage: evolve [--config FILE] [--morph NAME] [--pop N] [--gens G] [--seed S] [--threads T]\n"
               "              [--out DIR] [--resume | --from RUN | --seed-genome FILE] [--trial-seconds X]\n"
               "              [--harness-gens H] [--checkpoint-every K] [--overwrite] [--quiet]\n"
               "       mpirun -n N evolve --mpi [--mpi-timeout S] [--mpi-schedule auto|longest|index]\n"
               "              [--mpi-prefetch K] [...the same options]\n"
               "defaults: --config DATA/configs/paper.json --morph female-p50 --gens 500 --seed 1\n"
               "          --threads 0 (all cores) --out runs/<morph>-s<seed> --checkpoint-every 1\n"
               "DATA is $NB_DATA, else ./data when it exists, else the data/ folder of the tree this\n"
               "program was built in.\n"
               "A folder that holds a checkpoint is continued with --resume (its settings, and its --gens\n"
               "unless given again) or replaced with --overwrite; evolve refuses to touch it otherwise.\n"
               "--from RUN (a run's folder or its checkpoint.json) starts a new run in --out from RUN's\n"
               "population at its checkpoint (genomes, species, innovations, random state, generation)\n"
               "under the trial settings of --config (else RUN's own) and --morph (else RUN's): NEAT's\n"
               "settings stay RUN's, the species' stagnation counts restart, and --gens is the generation\n"
               "to stop at, as always. A curriculum: change the body or the trial and go on evolving.\n"
               "A population without the ankles' outputs under trial.ankle_outputs 1 gets them, connected to\n"
               "nothing (each reads 0.5: no offset), so its networks walk as they did until mutation links them.\n"
               "--seed-genome FILE (a genome or champion file) makes generation 0 of a new run that genome and\n"
               "pop_size - 1 copies of it, each given NEAT's weight mutation once under --config's settings\n"
               "(nb_pop_create_from_genome), instead of random minimal genomes: a network fitted or designed\n"
               "elsewhere, or a champion to evolve on under other settings. It must fit the trial's controller.\n"
               "--mpi: rank 0 keeps the population and the folder, ranks 1..N-1 run the trials (the same\n"
               "files, bit for bit, as --threads 1); a rank silent for --mpi-timeout S (default 300) while\n"
               "it holds a trial is dropped and its trials go to the others. SIGTERM to rank 0, or SIGUSR1\n"
               "to mpirun, stops the run after the generation (checkpoint written).%s\n"
               "Exit status: 0 done, 1 error, 2 bad usage, 128+N stopped by signal N (checkpoint written).\n",
#ifdef NB_WITH_MPI
            ""
#else
            "\n(This evolve was built without OpenMPI: --mpi is refused.)"
#endif
            );
}

static int evolve_main(int argc, char **argv)
{
    const char *config = NULL, *morph_name = "female-p50", *out = NULL, *from = NULL, *seed_genome = NULL;
    int pop_size = 0, gens = 500, threads = (int)sysconf(_SC_NPROCESSORS_ONLN), resume = 0, quiet = 0;
    int ckpt_every = 1, harness_gens = -1, i, gen, gens_run = 0;
    int set_config = 0, set_morph = 0, set_seed = 0, set_gens = 0, set_ckpt = 0;   /* given on the command line */
    int overwrite = 0, ckpt_failed = 0, mpi_prefetch = 2, mpi_schedule = 0;
    double mpi_timeout = 300;
    double trial_seconds = 0, t_run0 = now_s(), gen_time_sum = 0, cpu0 = 0, loop0 = 0;
    uint64_t seed = 1;
    char msg[MSG] = "", outbuf[512], line[512], cmd_raw[2048], cmd[2048], datadir[4096], defconfig[4200];
    nb_neat_config ncfg;
    nb_trial_config tcfg;
    nb_morph morph;
    nb_pop *pop = NULL;          /* the population, owned by ck once ck exists */
    nb_checkpoint *ck = NULL;
    nb_checkpoint *from_ck = NULL;   /* --from: the source run's checkpoint, until its population is copied */
    int add_ankles = 0;              /* --from a 4-output population under trial.ankle_outputs 1: grow it to 6 */
    nb_genome *seed_g = NULL;        /* --seed-genome: generation 0's genome, until the population is made */
    nb_pop *seed_pop = NULL;         /* --seed-genome: generation 0, made before the folder, until the run takes it */
    char seed_made[2048] = "";       /* --seed-genome: the command that made it, when the file is a champion's */
    nb_trial_result *res = NULL, *judged = NULL;   /* judged: the champion's judge's results (trial.judge_candidates) */
    int *cand = NULL, pick = 0;
    nb_trial_config jcfg;   /* the judge's settings (nb_trial_config_for_judge) */
    double *nov_b = NULL, *nov_n = NULL, *nov_f = NULL, *nov_s = NULL;   /* novelty: behaviours, novelty, fitness, blend */
    int nov_samples = 0;
    run_state rs, from_rs;
    char from_path[1024] = "";
    csv_rows csv = {0};
    bg_checkpoint bg;
    char *ckpt_path = NULL, *csv_path = NULL, *champ_path = NULL, *bestgen_path = NULL, *text = NULL;
    size_t cl = 0;
    int rc = 0;

    memset(&rs, 0, sizeof rs);
    memset(&from_rs, 0, sizeof from_rs);
    memset(&bg, 0, sizeof bg);
    rs.champ_gen = -1;
    cli_prog = "evolve";
    for (i = 0; i < argc; i++) {
        int w = snprintf(cmd_raw + cl, sizeof cmd_raw - cl, "%s%s", i ? " " : "", argv[i]);
        if (w < 0 || (size_t)w >= sizeof cmd_raw - cl) break;
        cl += (size_t)w;
    }
    cli_utf8(cmd_raw, cmd, sizeof cmd);   /* recorded in JSON: a file name that is not UTF-8 gets U+FFFD */
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
#define NEEDV if (!v) { fprintf(stderr, "evolve: %s needs a value\n", a); return 2; } i++
        long lv;
        double dv;
        if (!strcmp(a, "--config")) { NEEDV; config = v; set_config = 1; }
        else if (!strcmp(a, "--morph")) { NEEDV; morph_name = v; set_morph = 1; }
        else if (!strcmp(a, "--pop")) { NEEDV; if (cli_long(a, v, 2, 1000000, &lv)) return 2; pop_size = (int)lv; }
        else if (!strcmp(a, "--gens")) { NEEDV; if (cli_long(a, v, 1, 100000000, &lv)) return 2; gens = (int)lv; set_gens = 1; }
        else if (!strcmp(a, "--seed")) { NEEDV; if (cli_u64(a, v, &seed)) return 2; set_seed = 1; }
        else if (!strcmp(a, "--threads")) {
            NEEDV;
            if (cli_long(a, v, 0, 64, &lv)) return 2;
            if (lv > 0) threads = (int)lv;   /* 0: all cores, the default */
        }
        else if (!strcmp(a, "--out")) { NEEDV; if (!*v) { fprintf(stderr, "evolve: --out needs a folder\n"); return 2; } out = v; }
        else if (!strcmp(a, "--trial-seconds")) { NEEDV; if (cli_double(a, v, 1e-3, 3600, &dv)) return 2; trial_seconds = dv; }
        else if (!strcmp(a, "--harness-gens")) { NEEDV; if (cli_long(a, v, 0, 1000000, &lv)) return 2; harness_gens = (int)lv; }
        else if (!strcmp(a, "--checkpoint-every")) { NEEDV; if (cli_long(a, v, 1, 1000000, &lv)) return 2; ckpt_every = (int)lv; set_ckpt = 1; }
        else if (!strcmp(a, "--overwrite")) overwrite = 1;
        else if (!strcmp(a, "--mpi")) g_mpi = 1;
        else if (!strcmp(a, "--mpi-timeout")) { NEEDV; if (cli_double(a, v, 0, 1e7, &dv)) return 2; mpi_timeout = dv; }
        else if (!strcmp(a, "--mpi-prefetch")) { NEEDV; if (cli_long(a, v, 1, 8, &lv)) return 2; mpi_prefetch = (int)lv; }
        else if (!strcmp(a, "--mpi-schedule")) {
            NEEDV;
            if (strcmp(v, "auto") && strcmp(v, "longest") && strcmp(v, "index")) {
                fprintf(stderr, "evolve: --mpi-schedule expects 'auto', 'longest' or 'index', not '%s'\n", v);
                return 2;
            }
            mpi_schedule = !strcmp(v, "longest") ? 1 : !strcmp(v, "index") ? 2 : 0;
        }
        else if (!strcmp(a, "--resume")) resume = 1;
        else if (!strcmp(a, "--from")) { NEEDV; if (!*v) { fprintf(stderr, "evolve: --from needs a run's folder or checkpoint\n"); return 2; } from = v; }
        else if (!strcmp(a, "--seed-genome")) { NEEDV; if (!*v) { fprintf(stderr, "evolve: --seed-genome needs a genome or champion file\n"); return 2; } seed_genome = v; }
        else if (!strcmp(a, "--quiet")) quiet = 1;
        else if (!strcmp(a, "--help") || !strcmp(a, "-h")) { usage(stdout); return 0; }
        else { fprintf(stderr, "evolve: unknown option '%s'\n", a); usage(stderr); return 2; }
#undef NEEDV
    }
#ifdef NB_WITH_MPI
    if (g_mpi) {
        if (g_mf.size < 2) {
            fprintf(stderr, "evolve: --mpi needs at least 2 ranks (mpirun -n N, N >= 2): rank 0 keeps the population, "
                            "the others run the trials\n");
            return 2;
        }
        if (mf_init_master(mpi_prefetch, mpi_timeout, mpi_schedule) != 0) { fprintf(stderr, "evolve: out of memory\n"); return 1; }
        threads = g_mf.size - 1;
    }
#else
    if (g_mpi) {
        fprintf(stderr, "evolve: --mpi: this evolve was built without OpenMPI (install libopenmpi-dev, or run make deps, "
                        "and rebuild)\n");
        return 2;
    }
    (void)mpi_prefetch; (void)mpi_timeout; (void)mpi_schedule;
#endif
    if (resume && overwrite) { fprintf(stderr, "evolve: --resume and --overwrite exclude each other\n"); return 2; }
    if (from && !out) {   /* the default folder would be named after RUN's body and seed: RUN's own, often */
        fprintf(stderr, "evolve: --from needs --out, a folder of its own for the new run\n");
        return 2;
    }
    if (from && (resume || pop_size > 0 || set_seed)) {
        fprintf(stderr, "evolve: --from starts from another run's population, which brings its own size and random state: "
                        "drop %s\n", resume ? "--resume (--from starts a new run; --resume continues one)" : pop_size > 0 ? "--pop" : "--seed");
        return 2;
    }
    if (seed_genome && (resume || from)) {
        fprintf(stderr, "evolve: --seed-genome makes generation 0 of a new run: drop %s\n",
                resume ? "--resume (the run's population is in its checkpoint)" : "--from (which brings a population of its own)");
        return 2;
    }
    if (!config && !from) {
        snprintf(defconfig, sizeof defconfig, "%s/configs/paper.json", cli_data_dir(datadir, sizeof datadir));
        config = defconfig;
    }
    if (!out) {
        snprintf(outbuf, sizeof outbuf, "runs/%s-s%llu", morph_name, (unsigned long long)seed);
        out = outbuf;
    }
    ckpt_path = join(out, "checkpoint.json");
    csv_path = join(out, "stats.csv");
    champ_path = join(out, "champion.json");
    bestgen_path = join(out, "best_gen.json");
    if (!ckpt_path || !csv_path || !champ_path || !bestgen_path) { fprintf(stderr, "evolve: out of memory\n"); { rc = 1; goto out; } }
    if (resume && access(ckpt_path, F_OK) != 0) {
        fprintf(stderr, "evolve: --resume: no checkpoint at %s\n", ckpt_path);
        { rc = 1; goto out; }
    }
    if (!resume && !overwrite && access(ckpt_path, F_OK) == 0) {
        fprintf(stderr, "evolve: %s holds a run (checkpoint.json): continue it with --resume, or replace it with --overwrite\n", out);
        { rc = 2; goto out; }
    }
    nb_trial_config_default(&tcfg);
    rs.tcfg = &tcfg;
    /* Everything that can be refused is refused before the folder is made or touched. */
    if (resume) {
        /* Everything that decides the run comes from the checkpoint; flags may only repeat it. */
        if (set_config || pop_size > 0 || trial_seconds > 0 || harness_gens >= 0) {
            fprintf(stderr, "evolve: --resume continues %s with its own settings: drop --config, --pop, "
                            "--trial-seconds and --harness-gens\n", ckpt_path);
            { rc = 2; goto out; }
        }
    } else {
        if (from) {   /* the source run: its population, NEAT settings and, unless --config is given, trial settings */
            struct stat fst;
            char *fpath = stat(from, &fst) == 0 && S_ISDIR(fst.st_mode) ? join(from, "checkpoint.json") : strdup(from);
            if (!fpath) { fprintf(stderr, "evolve: out of memory\n"); { rc = 1; goto out; } }
            if (load_checkpoint(fpath, &from_ck, &from_rs, &tcfg, msg, sizeof msg) != NB_OK) {
                fprintf(stderr, "evolve: --from: %s\n", msg);
                free(fpath);
                { rc = 2; goto out; }
            }
            snprintf(from_path, sizeof from_path, "%s", fpath);
            free(fpath);
            if (!set_morph) morph_name = from_rs.morph;
            seed = from_rs.seed;
            ncfg = *nb_pop_config(nb_checkpoint_pop(from_ck));
        }
        if (nb_morph_from_name(morph_name, &morph, msg, sizeof msg) != NB_OK) { fprintf(stderr, "evolve: %s\n", msg); { rc = 2; goto out; } }
        if (from && config) {
            /* --config's trial section; a NEAT section, if it has one, must agree with RUN's (the population's) */
            nb_neat_config given;
            char field[64], va[64], vb[64];
            nb_trial_config_default(&tcfg);
            nb_neat_config_default(&given);
            if (cli_read(config, &text, msg, sizeof msg) != NB_OK) { fprintf(stderr, "evolve: %s\n", msg); { rc = 2; goto out; } }
            if (nb_neat_config_from_json(text, &given, msg, sizeof msg) != NB_OK ||
                nb_trial_config_from_json(text, &tcfg, msg, sizeof msg) != NB_OK) {
                cli_name_source(msg, sizeof msg, "config JSON", config);
                fprintf(stderr, "evolve: %s\n", msg);
                { rc = 2; goto out; }
            }
            if (given.num_inputs == 0) given.num_inputs = ncfg.num_inputs;   /* not given: the population's */
            if (given.num_outputs == 0) given.num_outputs = ncfg.num_outputs;
            if (tcfg.ankle_outputs && given.num_outputs == nb_controller_outputs_for(1) && ncfg.num_outputs == nb_controller_outputs_for(0))
                given.num_outputs = ncfg.num_outputs;   /* the ankles' outputs are added below */
            if (strstr(text, "\"neat\"") && neat_differs(&given, &ncfg, field, va, vb)) {
                fprintf(stderr, "evolve: --from keeps the NEAT settings of %s's population, and %s's \"neat\" section differs: "
                                "neat.%s is %s there and %s in %s (drop the section, or make it agree)\n", from_path, config,
                        field, va, vb, from_path);
                { rc = 2; goto out; }
            }
            nb_free(text);
            text = NULL;
        } else if (!from) {   /* (--from without --config: RUN's own trial settings, read above) */
            /* Config: the NEAT part and the trial part of one document, read once (a pipe works). */
            nb_neat_config_default(&ncfg);
            ncfg.num_inputs = 0;   /* not given: set from the trial's clock below */
            ncfg.num_outputs = 0;   /* not given: set from the trial's ankle_outputs below */
            if (cli_read(config, &text, msg, sizeof msg) != NB_OK) {
                fprintf(stderr, "evolve: %s%s\n", msg, set_config ? "" : " (the default config: give --config FILE, or set NB_DATA)");
                { rc = 2; goto out; }
            }
            /* the NEAT reader also refuses duplicate members anywhere in the document (the trial section too) */
            if (nb_neat_config_from_json(text, &ncfg, msg, sizeof msg) != NB_OK ||
                nb_trial_config_from_json(text, &tcfg, msg, sizeof msg) != NB_OK) {
                cli_name_source(msg, sizeof msg, "config JSON", config);
                fprintf(stderr, "evolve: %s\n", msg);
                { rc = 2; goto out; }
            }
            nb_free(text);
            text = NULL;
        }
        if (from) {
            struct stat a, b;
            char *rdir = strdup(from_path), *slash;
            if (!rdir) { fprintf(stderr, "evolve: out of memory\n"); { rc = 1; goto out; } }
            slash = strrchr(rdir, '/');
            if (slash) *slash = 0; else snprintf(rdir, strlen(rdir) + 1, ".");
            if (stat(rdir, &a) == 0 && stat(out, &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino) {
                fprintf(stderr, "evolve: --out %s is the folder of --from %s: the new run needs a folder of its own\n", out, from_path);
                free(rdir);
                { rc = 2; goto out; }
            }
            free(rdir);
            if (gens < nb_pop_generation(nb_checkpoint_pop(from_ck))) {
                fprintf(stderr, "evolve: --gens %d: the population of %s is at generation %d already (--gens is the generation "
                                "to stop at)\n", gens, from_path, nb_pop_generation(nb_checkpoint_pop(from_ck)));
                { rc = 2; goto out; }
            }
        }
        if (pop_size > 0) ncfg.pop_size = pop_size;
        if (trial_seconds > 0) tcfg.duration_s = trial_seconds;
        if (harness_gens >= 0) tcfg.harness_gens = harness_gens;
        {
            const int need = nb_controller_inputs_for_gated(tcfg.clock_hz > 0, tcfg.vestibular, tcfg.gated_inputs);
            const int need_out = nb_controller_outputs_for(tcfg.ankle_outputs);
            if (ncfg.num_inputs == 0) ncfg.num_inputs = need;
            if (ncfg.num_outputs == 0) ncfg.num_outputs = need_out;
            if (from && ncfg.num_inputs == need && ncfg.num_outputs == nb_controller_outputs_for(0) &&
                need_out == nb_controller_outputs_for(1)) {
                /* a population without the ankles' outputs under trial.ankle_outputs 1: they are added, connected to
                 * nothing (each reads 0.5, no offset), so every network walks as it did (nb_pop_add_outputs) */
                add_ankles = 1;
                ncfg.num_outputs = need_out;
            }
            if (ncfg.num_inputs != need || ncfg.num_outputs != need_out) {
                if (from)
                    fprintf(stderr, "evolve: --from %s: its networks have %d inputs and %d outputs, and the biped controller of "
                                    "%s needs %d and %d (trial.clock_hz %g, trial.vestibular %d, trial.gated_inputs %d, trial.ankle_outputs %d)\n", from_path,
                            ncfg.num_inputs, ncfg.num_outputs, config ? config : "its trial settings", need, need_out,
                            tcfg.clock_hz, tcfg.vestibular, tcfg.gated_inputs, tcfg.ankle_outputs);
                else
                    fprintf(stderr, "evolve: %s: the biped controller needs num_inputs %d (trial.clock_hz %g, trial.vestibular %d, "
                                    "trial.gated_inputs %d) and num_outputs %d (trial.ankle_outputs %d), the config gives %d and %d\n",
                            config ? config : "the config", need, tcfg.clock_hz, tcfg.vestibular, tcfg.gated_inputs, need_out, tcfg.ankle_outputs,
                            ncfg.num_inputs, ncfg.num_outputs);
                { rc = 2; goto out; }
            }
        }
        if (nb_neat_config_validate(&ncfg, msg, sizeof msg) != NB_OK || nb_trial_config_validate(&tcfg, msg, sizeof msg) != NB_OK) {
            fprintf(stderr, "evolve: %s\n", msg);
            { rc = 2; goto out; }
        }
        if (seed_genome) {   /* generation 0 from a genome: it must fit the controller that the trial makes */
            nb_champion *sc = NULL;
            nb_status ps;
            if (nb_genome_load(seed_genome, &seed_g, msg, sizeof msg) != NB_OK) {
                fprintf(stderr, "evolve: --seed-genome %s: %s\n", seed_genome, msg);
                { rc = 2; goto out; }
            }
            if (nb_genome_num_inputs(seed_g) != ncfg.num_inputs || nb_genome_num_outputs(seed_g) != ncfg.num_outputs) {
                fprintf(stderr, "evolve: --seed-genome %s: the genome has %d inputs and %d outputs, and the biped controller of "
                                "%s needs %d and %d (trial.clock_hz %g, trial.vestibular %d, trial.gated_inputs %d, trial.ankle_outputs %d)\n",
                        seed_genome, nb_genome_num_inputs(seed_g), nb_genome_num_outputs(seed_g), config ? config : "the config",
                        ncfg.num_inputs, ncfg.num_outputs, tcfg.clock_hz, tcfg.vestibular, tcfg.gated_inputs, tcfg.ankle_outputs);
                { rc = 2; goto out; }
            }
            if (nb_champion_load(seed_genome, &sc, NULL, 0) == NB_OK) {   /* a champion: its provenance goes on */
                const nb_provenance *pv = nb_champion_provenance(sc);
                if (pv && pv->command) snprintf(seed_made, sizeof seed_made, "%s", pv->command);
                nb_champion_destroy(sc);
            }
            /* the population now, so that a genome it cannot start from is refused before the folder is made */
            if ((ps = nb_pop_create_from_genome(&ncfg, seed, seed_g, &seed_pop, msg, sizeof msg)) != NB_OK) {
                fprintf(stderr, "evolve: --seed-genome %s: %s\n", seed_genome, msg);
                { rc = ps == NB_ERR_NOMEM ? 1 : 2; goto out; }
            }
        }
        /* the biped's controller compiles the paper's network: say so rather than ignore the options */
        if (ncfg.net_steepness != 1.0 || ncfg.net_cycles != 1) {
            fprintf(stderr, "evolve: %s: net_steepness %g / net_cycles %d: the biped controller runs the paper's network "
                            "(steepness 1, one cycle per tick); these fields are for hosts that compile with "
                            "nb_net_options_from_config\n", config ? config : "the config", ncfg.net_steepness, ncfg.net_cycles);
            { rc = 2; goto out; }
        }
    }
    {
        struct stat st;
        if (stat(out, &st) == 0 && !S_ISDIR(st.st_mode)) { fprintf(stderr, "evolve: --out %s is not a folder\n", out); { rc = 1; goto out; } }
    }
    if (mkdirs(out) != 0) { fprintf(stderr, "evolve: cannot create the folder %s: %s\n", out, strerror(errno)); { rc = 1; goto out; } }
    switch (lock_folder(out)) {
    case -1: fprintf(stderr, "evolve: cannot create %s/.lock: %s\n", out, strerror(errno)); { rc = 1; goto out; }
    case -2: fprintf(stderr, "evolve: %s is in use by another evolve (%s/.lock is locked)\n", out, out); { rc = 1; goto out; }
    case -3: fprintf(stderr, "evolve: cannot lock %s/.lock: %s\n", out, strerror(errno)); { rc = 1; goto out; }
    default: break;
    }
    remove_stale_tmp(out);

    if (resume) {
        if (load_checkpoint(ckpt_path, &ck, &rs, &tcfg, msg, sizeof msg) != NB_OK) {
            fprintf(stderr, "evolve: resume: %s\n", msg);
            { rc = 1; goto out; }
        }
        if ((set_morph && strcmp(morph_name, rs.morph) != 0) || (set_seed && seed != rs.seed)) {
            fprintf(stderr, "evolve: --resume: %s was made with --morph %s --seed %llu\n", ckpt_path, rs.morph,
                    (unsigned long long)rs.seed);
            { rc = 2; goto out; }
        }
        pop = nb_checkpoint_pop(ck);
        morph_name = rs.morph;
        seed = rs.seed;
        if (!set_gens) gens = rs.gens;
        if (!set_ckpt) ckpt_every = rs.ckpt_every;
        {   /* provenance: the run's first command, then each resume */
            size_t n = strlen(rs.command);
            snprintf(rs.command + n, sizeof rs.command - n, " ; resumed: %s", cmd);
        }
        csv_load(csv_path, &csv, nb_pop_generation(pop));
        if (nb_morph_from_name(morph_name, &morph, msg, sizeof msg) != NB_OK) { fprintf(stderr, "evolve: %s\n", msg); { rc = 1; goto out; } }
        if (!quiet) printf("resumed %s at generation %d (%.0f s of earlier wall time)\n", ckpt_path, nb_pop_generation(pop), rs.wall_s);
        if (gens <= nb_pop_generation(pop))
            fprintf(stderr, "evolve: note: %s is at generation %d already, and the run stops at --gens %d: nothing to do "
                            "(give a larger --gens to continue it)\n", out, nb_pop_generation(pop), gens);
    } else {
        snprintf(rs.command, sizeof rs.command, "%s", cmd);
        if (overwrite) { remove(csv_path); remove(champ_path); remove(bestgen_path); }
        snprintf(rs.morph, sizeof rs.morph, "%s", morph_name);
        rs.seed = seed;
        if (from) {
            /* a copy of RUN's population (its checkpoint, and the morph name it lends, go once it is made) */
            char *pj = NULL;
            nb_status ps = nb_pop_to_json(nb_checkpoint_pop(from_ck), &pj, msg, sizeof msg);
            if (ps == NB_OK) ps = nb_pop_from_json(pj, &pop, msg, sizeof msg);
            nb_free(pj);
            if (ps == NB_OK) ps = nb_pop_reset_stagnation(pop, msg, sizeof msg);   /* the fitness changed its meaning */
            if (ps == NB_OK && add_ankles) ps = nb_pop_add_outputs(pop, NB_CONTROLLER_NUM_ANKLE_OUTPUTS, msg, sizeof msg);
            if (ps != NB_OK) { fprintf(stderr, "evolve: --from %s: %s\n", from_path, msg); { rc = 1; goto out; } }
            {   /* provenance: this command, then where the population came from and how that run was made
                 * (valid UTF-8 whatever the folder's name, cut at a character) */
                char raw[4096];
                size_t n = strlen(rs.command);
                snprintf(raw, sizeof raw, " ; from %s at generation %d%s, made by: %s", from_path, nb_pop_generation(pop),
                         add_ankles ? " (the ankles' two outputs added, unconnected)" : "", from_rs.command);
                cli_utf8(raw, rs.command + n, sizeof rs.command - n);
            }
        } else if (seed_pop) {   /* generation 0: the genome and its weight-mutated copies, made above */
            char raw[4096];
            size_t n = strlen(rs.command);
            pop = seed_pop;
            seed_pop = NULL;
            nb_genome_destroy(seed_g);
            seed_g = NULL;
            snprintf(raw, sizeof raw, " ; generation 0 from the genome of %s%s%s", seed_genome,
                     *seed_made ? ", made by: " : "", seed_made);
            cli_utf8(raw, rs.command + n, sizeof rs.command - n);
        } else if (nb_pop_create(&ncfg, seed, &pop, msg, sizeof msg) != NB_OK) {
            fprintf(stderr, "evolve: %s\n", msg);
            { rc = 1; goto out; }
        }
        if (nb_checkpoint_create(pop, &tcfg, morph_name, &ck, msg, sizeof msg) != NB_OK) {
            nb_pop_destroy(pop);
            pop = NULL;
            fprintf(stderr, "evolve: %s\n", msg);
            { rc = 1; goto out; }
        }
        pop = nb_checkpoint_pop(ck);
        morph_name = nb_checkpoint_morph(ck);
        if (from_ck) { nb_checkpoint_destroy(from_ck); from_ck = NULL; }
        if (from && !quiet) printf("from %s at generation %d\n", from_path, nb_pop_generation(pop));
        if (from && gens == nb_pop_generation(pop))
            fprintf(stderr, "evolve: note: the population of %s is at generation %d already, and the run stops at --gens %d: "
                            "nothing to do but write the new run's checkpoint (--gens is the generation to stop at)\n",
                    from_path, nb_pop_generation(pop), gens);
    }
    rs.gens = gens;
    rs.ckpt_every = ckpt_every;
    res = calloc((size_t)nb_pop_size(pop), sizeof *res);
    judged = calloc((size_t)tcfg.judge_candidates, sizeof *judged);
    cand = calloc((size_t)tcfg.judge_candidates, sizeof *cand);
    if (!res || !judged || !cand) { fprintf(stderr, "evolve: out of memory\n"); { rc = 1; goto out; } }
    if (nb_trial_config_for_judge(&tcfg, &jcfg, msg, sizeof msg) != NB_OK) { fprintf(stderr, "evolve: %s\n", msg); { rc = 1; goto out; } }
    if (tcfg.novelty_weight > 0) {   /* novelty search: the archive lives in the checkpoint */
        const size_t n = (size_t)nb_pop_size(pop);
        nb_novelty *arch = nb_checkpoint_novelty(ck);
        nov_samples = nb_trial_path_samples(tcfg.unassisted_duration_s > tcfg.duration_s ? tcfg.unassisted_duration_s
                                                                                          : tcfg.duration_s);
        if (!arch && resume && nb_pop_generation(pop) > 0) {
            fprintf(stderr, "evolve: resume: %s searches for novelty (trial.novelty_weight %g) but holds no \"novelty\" archive\n",
                    ckpt_path, tcfg.novelty_weight);
            { rc = 1; goto out; }
        }
        if (!arch) {
            if (nb_novelty_create(2 * nov_samples, tcfg.novelty_archive_max, &arch, msg, sizeof msg) != NB_OK ||
                nb_checkpoint_set_novelty(ck, arch, msg, sizeof msg) != NB_OK) {
                nb_novelty_destroy(arch);
                fprintf(stderr, "evolve: novelty: %s\n", msg);
                { rc = 1; goto out; }
            }
        } else if (nb_novelty_dims(arch) != 2 * nov_samples || nb_novelty_capacity(arch) != tcfg.novelty_archive_max) {
            fprintf(stderr, "evolve: resume: %s: its novelty archive holds behaviours of %d values and %d at most, its trial "
                            "settings give %d and %d\n", ckpt_path, nb_novelty_dims(arch), nb_novelty_capacity(arch),
                    2 * nov_samples, tcfg.novelty_archive_max);
            { rc = 1; goto out; }
        }
        nov_b = malloc(n * (size_t)(2 * nov_samples) * sizeof *nov_b);
        nov_n = malloc(n * sizeof *nov_n);
        nov_f = malloc(n * sizeof *nov_f);
        nov_s = malloc(n * sizeof *nov_s);
        if (!nov_b || !nov_n || !nov_f || !nov_s) { fprintf(stderr, "evolve: out of memory\n"); { rc = 1; goto out; } }
    }
    {   /* the first SIGINT/SIGTERM finishes the generation and checkpoints; a second one kills */
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sa.sa_flags = SA_RESETHAND;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, NULL);
        sigaction(SIGTERM, &sa, NULL);
        if (g_mpi) {   /* no reset: mpirun forwards it, and a Slurm job may send it to every process */
            sa.sa_handler = on_usr1;
            sa.sa_flags = 0;
            sigaction(SIGUSR1, &sa, NULL);
        }
    }
    if (!quiet)
        printf("evolve: morph %s (%.3f m, %.1f kg), population %d, seed %llu, %d %s%s, trial %.1f s, harness over %d gens, out %s\n",
               morph_name, morph.height_m, morph.mass_kg, nb_pop_size(pop), (unsigned long long)seed, threads,
               g_mpi ? "worker rank" : "thread", threads == 1 ? "" : "s", tcfg.duration_s, tcfg.harness_gens, out);

    {
        struct timespec ts;
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
        cpu0 = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
        loop0 = now_s();
    }
    for (gen = nb_pop_generation(pop); gen < gens && !g_stop; gen = nb_pop_generation(pop)) {
        double t0 = now_s(), t1, t2, hs = nb_harness_strength(gen, tcfg.harness_gens), sum = 0, gsec, eps;
        int n = nb_pop_size(pop), best = 0;
        nb_trial_result ua;
        nb_pop_stats st;
        nb_trial_config gcfg;   /* this generation's trials: tcfg, with pushes of its own under trial.push_reseed */
        if (nb_trial_config_for_generation(&tcfg, gen, &gcfg, msg, sizeof msg) != NB_OK) {
            fprintf(stderr, "evolve: generation %d: %s\n", gen, msg);
            { rc = 1; goto out; }
        }
        if ((
#ifdef NB_WITH_MPI
            g_mpi ? mpi_evaluate(pop, morph_name, &tcfg, hs, gen, gen, NULL, 0, res, &g_stop, msg, sizeof msg) :
#endif
            nb_pop_run_trials(pop, &morph, &gcfg, hs, threads, res, msg, sizeof msg)) != NB_OK) {
            fprintf(stderr, "evolve: generation %d: %s\n", gen, msg);
            { rc = 1; goto out; }
        }
        if (bg_checkpoint_join(&bg)) ckpt_failed = 1;   /* before the population changes */
        else if (bg.path) ckpt_failed = 0;
        if (nov_b) {   /* what NEAT selects by: the fitness blended with the paths' novelty (novelty.h) */
            nb_novelty *arch = nb_checkpoint_novelty(ck);
            const int dims = 2 * nov_samples;
            for (i = 0; i < n; i++) {
                nov_f[i] = res[i].fitness;
                if (nb_trial_result_behaviour(&res[i], nov_samples, nov_b + (size_t)i * (size_t)dims, msg, sizeof msg) != NB_OK)
                    break;
            }
            if (i < n || nb_novelty_score(arch, nov_b, n, tcfg.novelty_k, nov_n, msg, sizeof msg) != NB_OK ||
                nb_novelty_blend(nov_f, nov_n, n, tcfg.novelty_weight, tcfg.k_d * tcfg.epsilon, nov_s, msg, sizeof msg) != NB_OK ||
                nb_novelty_add(arch, nov_b, nov_n, n, tcfg.novelty_archive_add < n ? tcfg.novelty_archive_add : n, msg,
                               sizeof msg) != NB_OK) {
                fprintf(stderr, "evolve: generation %d: novelty: %s\n", gen, msg);
                { rc = 1; goto out; }
            }
        }
        for (i = 0; i < n; i++) {
            const double f = nov_b ? nov_s[i] : res[i].fitness;
            if (nb_pop_set_fitness(pop, i, f, NULL, 0) != NB_OK) {
                fprintf(stderr, "evolve: generation %d: individual %d: fitness %g refused\n", gen, i, f);
                { rc = 1; goto out; }
            }
            sum += res[i].fitness;
            if (res[i].fitness > res[best].fitness) best = i;
        }
        rs.evaluations += n;
        /* The champion is judged without the harness: re-run this generation's best (its best
         * trial.judge_candidates) unassisted. Under trial.push_reseed it is judged on the run's own pushes
         * (push_seed's, generation 0's), the same for every generation, so that champions of different
         * generations compare on one yardstick and the one kept is not the generation that drew the
         * easiest pushes; trial.judge_trials gives that yardstick more trials than the fitness's. Without
         * a harness, reseeding or judge_trials the generation's trials are the judge's. */
        {
            const int k = tcfg.judge_candidates < n ? tcfg.judge_candidates : n;
            const int rerun = hs > 0 || tcfg.push_reseed || tcfg.judge_trials > 0;
            int j;
            top_candidates(res, n, k, cand);
            if (!rerun) {
                for (j = 0; j < k; j++) judged[j] = res[cand[j]];
            } else {
#ifdef NB_WITH_MPI
                if (g_mpi) {
                    if (mpi_evaluate(pop, morph_name, &tcfg, 0.0, gen, -1, cand, k, judged, &g_stop, msg, sizeof msg) != NB_OK) {
                        fprintf(stderr, "evolve: %s\n", msg);
                        { rc = 1; goto out; }
                    }
                } else
#endif
                for (j = 0; j < k; j++)
                    if (nb_trial_run(nb_pop_genome(pop, cand[j]), &morph, &jcfg, 0.0, &judged[j], msg, sizeof msg) != NB_OK) {
                        fprintf(stderr, "evolve: %s\n", msg);
                        { rc = 1; goto out; }
                    }
                rs.evaluations += k;
            }
            pick = 0;   /* the best judged (by the champion's measure; ties to the better fitness), never a diverged one */
            for (j = 1; j < k; j++)
                if (judged[j].termination != NB_TERM_UNSTABLE &&
                    (judged[pick].termination == NB_TERM_UNSTABLE ||
                     (by_fitness(&tcfg) ? judged[j].fitness > judged[pick].fitness : judged[j].distance_m > judged[pick].distance_m)))
                    pick = j;
            ua = judged[pick];
        }
        t1 = now_s();
        if (write_champion(bestgen_path, nb_pop_genome(pop, best), &rs, gen, rs.wall_s + (t1 - t_run0), &judged[0],
                           res[best].fitness, msg, sizeof msg) != NB_OK)
            fprintf(stderr, "evolve: warning: %s: %s\n", bestgen_path, msg);
        if (ua.termination != NB_TERM_UNSTABLE && (rs.champ_gen < 0 || better_champion(&tcfg, &ua, &rs))) {
            rs.champ_gen = gen;
            rs.champ_distance = ua.distance_m;
            rs.champ_duration = ua.duration_s;
            rs.champ_fitness_harness = res[cand[pick]].fitness;
            rs.champ_fitness = ua.fitness;
            rs.champ_term = ua.termination;
            if (write_champion(champ_path, nb_pop_genome(pop, cand[pick]), &rs, gen, rs.wall_s + (t1 - t_run0), &ua,
                               res[cand[pick]].fitness, msg, sizeof msg) != NB_OK) {
                fprintf(stderr, "evolve: %s: %s\n", champ_path, msg);
                { rc = 1; goto out; }
            }
        }
        /* A fading harness changes the fitness function every generation: scores are not comparable
         * with earlier generations', so they must not count as stagnation. Nor are novelty blends (each
         * generation's scaled to [0, 1], against an archive that grows): with novelty_weight > 0 no
         * species is culled for stagnation. */
        {
            int reset = (gen > 0 && hs != nb_harness_strength(gen - 1, tcfg.harness_gens)) || nov_b != NULL;
            if (reset) nb_pop_reset_stagnation(pop, NULL, 0);
            if (nb_pop_advance(pop, msg, sizeof msg) != NB_OK) { fprintf(stderr, "evolve: advance: %s\n", msg); { rc = 1; goto out; } }
#ifdef NB_WITH_MPI
            /* the workers' replicas make the same step (they check each job's genome hash) */
            if (g_mpi && mf_advance(res, nov_b ? nov_s : NULL, n, reset, gen, msg, sizeof msg) != NB_OK) { fprintf(stderr, "evolve: %s\n", msg); { rc = 1; goto out; } }
#endif
        }
        if (nb_pop_stats_get(pop, &st, NULL, 0) != NB_OK) memset(&st, 0, sizeof st);
        t2 = now_s();
        gsec = t2 - t0;
        eps = n / (t1 - t0 > 1e-9 ? t1 - t0 : 1e-9);
        gen_time_sum += gsec;
        gens_run++;
        snprintf(line, sizeof line, "%d,%.4f,%.4f,%.4f,%d,%.4f,%.2f,%.2f,%.3f,%.3f,%.1f,%.2f", gen, hs,
                 res[best].fitness, sum / n, st.num_species, st.compat_threshold, st.mean_nodes, st.mean_conns,
                 ua.distance_m, rs.champ_distance, eps, gsec);
        if (csv_push(&csv, line) != 0 || csv_write(csv_path, &csv, msg, sizeof msg) != NB_OK)
            fprintf(stderr, "evolve: warning: %s not written: %s\n", csv_path, msg);
        if (!quiet)
            printf("gen %4d  h %.3f  best %7.3f  mean %6.3f  species %2d  unassisted %6.2f m  champion %6.2f m (g%d)  "
                   "%.0f evals/s  %.1f s/gen  ETA %.0f min\n",
                   gen, hs, res[best].fitness, sum / n, st.num_species, ua.distance_m, rs.champ_distance,
                   rs.champ_gen, eps, gsec, gen_time_sum / gens_run * (gens - gen - 1) / 60.0);
        if (!quiet && nov_b) {
            int m = 0;
            double nsum = 0;
            for (i = 0; i < n; i++) { nsum += nov_n[i]; if (nov_n[i] > nov_n[m]) m = i; }
            printf("          novelty: archive %d, mean %.3f m, most novel %.3f m (its trial %.2f m in %.1f s)\n",
                   nb_novelty_size(nb_checkpoint_novelty(ck)), nsum / n, nov_n[m], res[m].distance_m, res[m].duration_s);
        }
        fflush(stdout);
        if ((nb_pop_generation(pop) % ckpt_every) == 0 || nb_pop_generation(pop) >= gens || g_stop) {
            rs.wall_s += now_s() - t_run0;
            t_run0 = now_s();
            bg.path = NULL;
            if (g_mpi && nb_pop_generation(pop) < gens && !g_stop) {
                bg.path = ckpt_path;
                bg.ck = ck;
                bg.rs = rs;
                bg.active = pthread_create(&bg.th, NULL, bg_checkpoint_main, &bg) == 0;
            }
            if (!bg.active) {
                bg.path = NULL;
                ckpt_failed = save_checkpoint(ckpt_path, ck, &rs, msg, sizeof msg) != NB_OK;
                if (ckpt_failed) fprintf(stderr, "evolve: warning: checkpoint not written: %s\n", msg);
            }
        }
    }
    if (bg_checkpoint_join(&bg)) ckpt_failed = 1;   /* a stop between a periodic checkpoint and the next generation */
    if (!resume && gens_run == 0 && !g_stop) {   /* a new run with nothing to do (--from at --gens): a folder to resume */
        ckpt_failed = save_checkpoint(ckpt_path, ck, &rs, msg, sizeof msg) != NB_OK;
        if (ckpt_failed) fprintf(stderr, "evolve: warning: checkpoint not written: %s\n", msg);
    }
    if (!quiet && rs.champ_gen < 0)
        printf("evolve: stopped at generation %d; no champion yet (%s)\n", nb_pop_generation(pop),
               gens_run == 0 ? "no generation ran" : "no unassisted trial stayed stable");
    else if (!quiet) printf("evolve: stopped at generation %d; champion %.2f m unassisted (generation %d) in %s\n",
                       nb_pop_generation(pop), rs.champ_distance, rs.champ_gen, champ_path);
#ifdef NB_WITH_MPI
    if (g_mpi && !quiet && gens_run > 0) {   /* the master's own cost: all but the time it waited for results */
        struct timespec ts;
        double cpu;
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
        cpu = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec - cpu0;
        /* busy: the loop's wall time less the waits for results and the one-off setup (files included) */
        printf("evolve: mpi: %d generations on %d worker ranks, %ld trials sent; rank 0 busy %.2f ms per generation "
               "(%.2f ms of it sending jobs and fitnesses; CPU time %.2f ms, polling included), waiting %.3f s per "
               "generation; setup %.1f ms once\n", gens_run, g_mf.size - 1, g_mf.jobs_sent,
               1e3 * (now_s() - loop0 - g_mf.wait_s - g_mf.setup_s) / gens_run, 1e3 * g_mf.pack_s / gens_run,
               1e3 * (cpu - g_mf.setup_s) / gens_run, g_mf.wait_s / gens_run, 1e3 * g_mf.setup_s);
        {   /* how the workers spent their time (their own clocks): in trials, waiting for work, advancing */
            double wt[3], sum;
            mf_worker_time(wt);
            sum = wt[0] + wt[1] + wt[2];
            if (sum > 0)
                printf("evolve: mpi: workers spent %.1f %% of their time in trials, %.1f %% waiting for work, %.1f %% "
                       "advancing their population replicas\n", 100 * wt[0] / sum, 100 * wt[1] / sum, 100 * wt[2] / sum);
        }
    }
#endif
    if (ckpt_failed) { fprintf(stderr, "evolve: the last checkpoint could not be written\n"); rc = 1; }
    else rc = g_stop ? 128 + (int)g_stop : 0;
out:   /* every exit once the paths exist: nothing left allocated (LeakSanitizer-clean error paths) */
    bg_checkpoint_join(&bg);
    for (i = 0; i < csv.n; i++) free(csv.rows[i]);
    free(csv.rows);
    free(res); free(judged); free(cand);
    free(nov_b); free(nov_n); free(nov_f); free(nov_s);
    if (ck) nb_checkpoint_destroy(ck);   /* and its population */
    else nb_pop_destroy(pop);
    nb_checkpoint_destroy(from_ck);
    nb_genome_destroy(seed_g);
    nb_pop_destroy(seed_pop);
    free(ckpt_path); free(csv_path); free(champ_path); free(bestgen_path);
    nb_free(text);
    return rc;
}

/* --mpi: every rank starts here; rank 0 runs evolve, the others run trials until it says stop. */
int main(int argc, char **argv)
{
#ifdef NB_WITH_MPI
    int i, rc;
    for (i = 1; i < argc; i++)
        if (!strcmp(argv[i], "--mpi")) break;
    if (i < argc) {
        MPI_Init(&argc, &argv);
        MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);   /* report, do not abort, on an MPI error */
        MPI_Comm_rank(MPI_COMM_WORLD, &g_mf.rank);
        MPI_Comm_size(MPI_COMM_WORLD, &g_mf.size);
        if (g_mf.rank > 0) {
            rc = mpi_worker();
            MPI_Finalize();
            return rc;
        }
        rc = evolve_main(argc, argv);
        fflush(stdout);
        fflush(stderr);
        mf_stop_workers();
        if (g_mf.lost) {   /* a lost rank may never reach MPI_Finalize: end the job from here */
            fprintf(stderr, "evolve: %d rank%s lost during the run; ending the MPI job (exit status %d)\n", g_mf.lost,
                    g_mf.lost == 1 ? "" : "s", rc);
            fflush(stderr);
            MPI_Abort(MPI_COMM_WORLD, rc);
        }
        mf_free();
        MPI_Finalize();
        return rc;
    }
#endif
    return evolve_main(argc, argv);
}
