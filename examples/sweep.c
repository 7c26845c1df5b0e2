/* sweep: many independent evolutions (the paper's protocol: 30 bodies over the 5th-95th percentiles)
 * as one command, on the local cores or over MPI ranks, each run in its own resumable folder, with a
 * summary table rewritten as runs finish.
 *
 * usage: sweep [--list FILE] [--out DIR] [--jobs N] [--threads-per-run T] [--gens G] [--pop N]
 *              [--trial-seconds X] [--harness-gens H] [--quiet]
 *        mpirun -n N sweep --mpi [...the same options]
 * The list (default DATA/configs/sweep-paper.json) names a config and runs:
 *   {"config": "paper.json", "gens": 500, "runs": [{"morph": "female-h5-w5-b50", "seed": 1}, ...]}
 * (config relative to the list's folder). Run k goes to DIR/<morph>-s<seed>, run by the evolve beside
 * this program with --threads T; a folder that holds a checkpoint is continued with --resume, so
 * running the same command again resumes the sweep. Locally N runs at a time (default: cores / T);
 * with --mpi, rank 0 schedules and each other rank runs one at a time. DIR/summary.csv and
 * DIR/summary.json (per run: body, seed, status, generations, best unassisted distance, first
 * generation with a champion >= 2 m) are rewritten atomically whenever a run ends. Each run's output
 * is appended to its folder's evolve.log. SIGINT/SIGTERM (with --mpi: to rank 0, or SIGUSR1 to
 * mpirun) stop every run after its generation (each checkpoints) and exit 128+N.
 * Exit status: 0 every run done, 1 a run failed, 2 bad usage, 128+N stopped by signal N. */
#include "neatbiped/neatbiped.h"
#include "cli.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#ifdef NB_WITH_MPI
#include <mpi.h>
enum { SW_TAG_RUN = 21, SW_TAG_DONE = 22, SW_TAG_TERM = 23, SW_TAG_STOP = 24 };
#endif

#define MAXARG 40

typedef struct {
    char morph[64];
    unsigned long long seed;
    char dir[4096];
    int state;                 /* 0 pending, 1 running, 2 ended */
    int exit_status;           /* of the last evolve, -1 none */
    int generations;           /* rows in stats.csv */
    double best_m;             /* the champion's unassisted distance (last row's champion_m) */
    int first_2m;              /* first generation whose champion is >= 2 m, -1 none */
    int has_checkpoint;
} run_row;

static volatile sig_atomic_t g_stop;
static void on_signal(int sig) { if (!g_stop) g_stop = sig; }

static void nap(double s)
{
    struct timespec ts;
    ts.tv_sec = (time_t)s;
    ts.tv_nsec = (long)((s - (double)ts.tv_sec) * 1e9);
    nanosleep(&ts, NULL);
}

static int mkdirs(const char *path)
{
    char tmp[4096];
    size_t i, n = strlen(path);
    if (n >= sizeof tmp) return -1;
    memcpy(tmp, path, n + 1);
    for (i = 1; i <= n; i++)
        if (tmp[i] == '/' || tmp[i] == 0) {
            char c = tmp[i];
            tmp[i] = 0;
            if (mkdir(tmp, 0777) != 0 && errno != EEXIST) return -1;
            tmp[i] = c;
        }
    return 0;
}

/* What a run's folder says: rows of stats.csv, the champion's distance, the first >= 2 m generation. */
static void read_row(run_row *r)
{
    char path[4200], *text = NULL, *line, *save = NULL;
    r->generations = 0;
    r->best_m = 0;
    r->first_2m = -1;
    snprintf(path, sizeof path, "%s/checkpoint.json", r->dir);
    r->has_checkpoint = access(path, F_OK) == 0;
    snprintf(path, sizeof path, "%s/stats.csv", r->dir);
    if (nb_file_read(path, &text, NULL, NULL, 0) != NB_OK) return;
    for (line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        char *f[12], *p = line;
        int k = 0, gen;
        if (line[0] < '0' || line[0] > '9') continue;   /* header */
        while (k < 12 && p) { f[k++] = p; p = strchr(p, ','); if (p) *p++ = 0; }
        if (k < 10) continue;
        gen = atoi(f[0]);
        r->generations = gen + 1;
        r->best_m = atof(f[9]);
        if (r->first_2m < 0 && r->best_m >= 2.0) r->first_2m = gen;
    }
    nb_free(text);
}

static const char *status_of(const run_row *r, int gens)
{
    if (r->state == 1) return "running";
    if (r->state == 0) return r->has_checkpoint ? (r->generations >= gens ? "done" : "partial") : "pending";
    if (r->exit_status == 0) return r->generations >= gens ? "done" : "partial";
    if (r->exit_status > 128) return "stopped";
    return "failed";
}

static void write_summary(const char *out, const run_row *rows, int n, int gens)
{
    char path[4200], msg[512], *js;
    size_t cap = 256 + (size_t)n * 256, len = 0;
    char *csv = malloc(cap);
    cJSON *doc = cJSON_CreateObject(), *arr;
    int i;
    if (!csv || !doc) { free(csv); cJSON_Delete(doc); return; }
    cJSON_AddStringToObject(doc, "schema", "neatbiped.sweep_summary");
    cJSON_AddNumberToObject(doc, "version", 1);
    cJSON_AddNumberToObject(doc, "gens", gens);
    if (!(arr = cJSON_AddArrayToObject(doc, "runs"))) { free(csv); cJSON_Delete(doc); return; }
    len += (size_t)snprintf(csv + len, cap - len, "morph,seed,status,generations,best_unassisted_m,first_gen_2m,exit_status,folder\n");
    for (i = 0; i < n; i++) {
        const run_row *r = &rows[i];
        cJSON *o = cJSON_CreateObject();
        char seed[32];
        snprintf(seed, sizeof seed, "%llu", r->seed);
        cJSON_AddStringToObject(o, "morph", r->morph);
        cJSON_AddStringToObject(o, "seed", seed);   /* 64 bits do not fit a JSON number */
        cJSON_AddStringToObject(o, "status", status_of(r, gens));
        cJSON_AddNumberToObject(o, "generations", r->generations);
        if (r->generations > 0) cJSON_AddNumberToObject(o, "best_unassisted_m", r->best_m);
        else cJSON_AddNullToObject(o, "best_unassisted_m");
        if (r->first_2m >= 0) cJSON_AddNumberToObject(o, "first_gen_2m", r->first_2m);
        else cJSON_AddNullToObject(o, "first_gen_2m");
        if (r->exit_status >= 0) cJSON_AddNumberToObject(o, "exit_status", r->exit_status);
        else cJSON_AddNullToObject(o, "exit_status");
        cJSON_AddStringToObject(o, "folder", r->dir);
        cJSON_AddItemToArray(arr, o);
        len += (size_t)snprintf(csv + len, cap - len, "%s,%s,%s,%d,", r->morph, seed, status_of(r, gens), r->generations);
        if (r->generations > 0) len += (size_t)snprintf(csv + len, cap - len, "%.3f", r->best_m);
        len += (size_t)snprintf(csv + len, cap - len, ",");
        if (r->first_2m >= 0) len += (size_t)snprintf(csv + len, cap - len, "%d", r->first_2m);
        len += (size_t)snprintf(csv + len, cap - len, ",");
        if (r->exit_status >= 0) len += (size_t)snprintf(csv + len, cap - len, "%d", r->exit_status);
        len += (size_t)snprintf(csv + len, cap - len, ",%s\n", r->dir);
    }
    snprintf(path, sizeof path, "%s/summary.csv", out);
    if (nb_file_write_atomic(path, csv, len, msg, sizeof msg) != NB_OK) fprintf(stderr, "sweep: warning: %s\n", msg);
    if ((js = cJSON_Print(doc)) != NULL) {
        size_t jl = strlen(js);
        snprintf(path, sizeof path, "%s/summary.json", out);
        js = realloc(js, jl + 2);
        if (js) {
            js[jl] = '\n';
            js[jl + 1] = 0;
            if (nb_file_write_atomic(path, js, jl + 1, msg, sizeof msg) != NB_OK) fprintf(stderr, "sweep: warning: %s\n", msg);
        }
        free(js);
    }
    cJSON_Delete(doc);
    free(csv);
}

/* ---------------------------------------------------------------------------- running one evolve */

typedef struct {
    const char *evolve, *config;
    int gens, pop, harness_gens, threads;
    double trial_seconds;
} run_opts;

/* Starts evolve for r in its own process group (a terminal's ^C reaches the sweep alone, which
 * passes one SIGTERM on: two signals would kill an evolve before its checkpoint). */
static pid_t start_run(const run_opts *o, run_row *r)
{
    char *argv[MAXARG], gens[32], pop[32], th[32], hg[32], ts[64], seed[32], ck[4200], log[4200];
    int n = 0, fd;
    pid_t pid;
    snprintf(ck, sizeof ck, "%s/checkpoint.json", r->dir);
    snprintf(gens, sizeof gens, "%d", o->gens);
    snprintf(th, sizeof th, "%d", o->threads);
    argv[n++] = (char *)o->evolve;
    if (access(ck, F_OK) == 0) {
        argv[n++] = "--resume";
    } else {
        snprintf(seed, sizeof seed, "%llu", r->seed);
        argv[n++] = "--config"; argv[n++] = (char *)o->config;
        argv[n++] = "--morph"; argv[n++] = r->morph;
        argv[n++] = "--seed"; argv[n++] = seed;
        if (o->pop > 0) { snprintf(pop, sizeof pop, "%d", o->pop); argv[n++] = "--pop"; argv[n++] = pop; }
        if (o->trial_seconds > 0) { snprintf(ts, sizeof ts, "%.17g", o->trial_seconds); argv[n++] = "--trial-seconds"; argv[n++] = ts; }
        if (o->harness_gens >= 0) { snprintf(hg, sizeof hg, "%d", o->harness_gens); argv[n++] = "--harness-gens"; argv[n++] = hg; }
    }
    argv[n++] = "--gens"; argv[n++] = gens;
    argv[n++] = "--threads"; argv[n++] = th;
    argv[n++] = "--out"; argv[n++] = r->dir;
    argv[n] = NULL;
    if (mkdirs(r->dir) != 0) return -1;
    snprintf(log, sizeof log, "%s/evolve.log", r->dir);
    fflush(stdout);
    fflush(stderr);
    pid = fork();
    if (pid != 0) return pid;
    setpgid(0, 0);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGUSR1, SIG_DFL);
    if ((fd = open(log, O_WRONLY | O_CREAT | O_APPEND, 0644)) >= 0) {
        dup2(fd, 1);
        dup2(fd, 2);
        close(fd);
    }
    execv(o->evolve, argv);
    fprintf(stderr, "sweep: cannot run %s: %s\n", o->evolve, strerror(errno));
    _exit(127);
}

static int exit_code(int st) { return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st); }

#ifdef NB_WITH_MPI
/* A worker rank: runs what rank 0 sends, one at a time, passing a stop request on to its evolve. */
static int sweep_worker(const run_opts *o)
{
    signal(SIGUSR1, SIG_IGN);   /* mpirun forwards SIGUSR1 to every rank: it is rank 0's stop request */
    for (;;) {
        MPI_Status st;
        int flag = 0;
        MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
        if (!flag) { nap(0.05); continue; }
        if (st.MPI_TAG == SW_TAG_STOP) { MPI_Recv(NULL, 0, MPI_BYTE, 0, SW_TAG_STOP, MPI_COMM_WORLD, MPI_STATUS_IGNORE); return 0; }
        if (st.MPI_TAG == SW_TAG_TERM) { MPI_Recv(NULL, 0, MPI_BYTE, 0, SW_TAG_TERM, MPI_COMM_WORLD, MPI_STATUS_IGNORE); continue; }
        if (st.MPI_TAG == SW_TAG_RUN) {
            run_row r;
            int msg[2], wst = 0, termed = 0;
            pid_t pid;
            MPI_Recv(&r, (int)sizeof r, MPI_BYTE, 0, SW_TAG_RUN, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            msg[0] = r.state;   /* the run's index travels in state */
            pid = start_run(o, &r);
            if (pid < 0) { msg[1] = 127; MPI_Send(msg, 2, MPI_INT, 0, SW_TAG_DONE, MPI_COMM_WORLD); continue; }
            while (waitpid(pid, &wst, WNOHANG) == 0) {
                MPI_Iprobe(0, SW_TAG_TERM, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
                if (flag) {
                    MPI_Recv(NULL, 0, MPI_BYTE, 0, SW_TAG_TERM, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
                    if (!termed) kill(pid, SIGTERM);
                    termed = 1;
                }
                nap(0.05);
            }
            msg[1] = exit_code(wst);
            MPI_Send(msg, 2, MPI_INT, 0, SW_TAG_DONE, MPI_COMM_WORLD);
        }
    }
}
#endif

static void usage(FILE *f)
{
    fprintf(f, "usage: sweep [--list FILE] [--out DIR] [--jobs N] [--threads-per-run T] [--gens G] [--pop N]\n"
               "             [--trial-seconds X] [--harness-gens H] [--evolve PATH] [--quiet]\n"
               "       mpirun -n N sweep --mpi [...the same options]\n"
               "defaults: --list DATA/configs/sweep-paper.json --out runs/sweep --threads-per-run 1\n"
               "          --jobs cores/T; --gens, and the config, from the list; --evolve: the evolve beside sweep\n"
               "Each run goes to DIR/<morph>-s<seed> (resumed when it holds a checkpoint: the same command\n"
               "continues a sweep); DIR/summary.csv and summary.json are rewritten as runs end.\n"
               "--mpi: rank 0 schedules, every other rank runs one evolve at a time.%s\n"
               "Exit status: 0 every run done, 1 a run failed, 2 bad usage, 128+N stopped by signal N.\n",
#ifdef NB_WITH_MPI
            ""
#else
            "\n(This sweep was built without OpenMPI: --mpi is refused.)"
#endif
            );
}

int main(int argc, char **argv)
{
    const char *list = NULL, *out = "runs/sweep", *evolve = NULL;
    char datadir[4096], deflist[4200], evbuf[4200], cfgbuf[8400], msg[512];
    char *text = NULL;
    cJSON *doc = NULL;
    const cJSON *runs, *it;
    run_opts o;
    run_row *rows = NULL;
    int i, n = 0, jobs = 0, quiet = 0, mpi = 0, rank = 0, size = 1, rc = 0, gens_set = 0, running = 0, next = 0, failed = 0;
    int stopping = 0;
    long lv;
    double dv;
    pid_t *pids = NULL;
    int *slot_run = NULL, nslots;

    cli_prog = "sweep";
    memset(&o, 0, sizeof o);
    o.threads = 1;
    o.harness_gens = -1;
    for (i = 1; i < argc; i++)
        if (!strcmp(argv[i], "--mpi")) mpi = 1;
#ifdef NB_WITH_MPI
    if (mpi) {
        MPI_Init(&argc, &argv);
        MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        MPI_Comm_size(MPI_COMM_WORLD, &size);
    }
#endif
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
#define NEEDV if (!v) { fprintf(stderr, "sweep: %s needs a value\n", a); rc = 2; goto out; } i++
        if (!strcmp(a, "--list")) { NEEDV; list = v; }
        else if (!strcmp(a, "--out")) { NEEDV; out = v; }
        else if (!strcmp(a, "--evolve")) { NEEDV; evolve = v; }
        else if (!strcmp(a, "--jobs")) { NEEDV; if (cli_long(a, v, 1, 4096, &lv)) { rc = 2; goto out; } jobs = (int)lv; }
        else if (!strcmp(a, "--threads-per-run")) { NEEDV; if (cli_long(a, v, 1, 64, &lv)) { rc = 2; goto out; } o.threads = (int)lv; }
        else if (!strcmp(a, "--gens")) { NEEDV; if (cli_long(a, v, 1, 100000000, &lv)) { rc = 2; goto out; } o.gens = (int)lv; gens_set = 1; }
        else if (!strcmp(a, "--pop")) { NEEDV; if (cli_long(a, v, 2, 1000000, &lv)) { rc = 2; goto out; } o.pop = (int)lv; }
        else if (!strcmp(a, "--harness-gens")) { NEEDV; if (cli_long(a, v, 0, 1000000, &lv)) { rc = 2; goto out; } o.harness_gens = (int)lv; }
        else if (!strcmp(a, "--trial-seconds")) { NEEDV; if (cli_double(a, v, 1e-3, 3600, &dv)) { rc = 2; goto out; } o.trial_seconds = dv; }
        else if (!strcmp(a, "--quiet")) quiet = 1;
        else if (!strcmp(a, "--mpi")) ;
        else if (!strcmp(a, "--help") || !strcmp(a, "-h")) { if (rank == 0) usage(stdout); goto out; }
        else { if (rank == 0) { fprintf(stderr, "sweep: unknown option '%s'\n", a); usage(stderr); } rc = 2; goto out; }
#undef NEEDV
    }
#ifndef NB_WITH_MPI
    if (mpi) {
        fprintf(stderr, "sweep: --mpi: this sweep was built without OpenMPI (install libopenmpi-dev, or run make deps, and rebuild)\n");
        rc = 2;
        goto out;
    }
#endif
    if (mpi && size < 2) { fprintf(stderr, "sweep: --mpi needs at least 2 ranks (rank 0 schedules)\n"); rc = 2; goto out; }
    if (!evolve) {   /* the evolve beside this program */
        ssize_t k = readlink("/proc/self/exe", evbuf, sizeof evbuf - 8);
        char *slash;
        if (k > 0) evbuf[k] = 0;
        else snprintf(evbuf, sizeof evbuf, "%s", argv[0]);
        slash = strrchr(evbuf, '/');
        if (slash) strcpy(slash + 1, "evolve");
        else strcpy(evbuf, "./evolve");
        evolve = evbuf;
    }
    o.evolve = evolve;
    if (!list) {
        snprintf(deflist, sizeof deflist, "%s/configs/sweep-paper.json", cli_data_dir(datadir, sizeof datadir));
        list = deflist;
    }
    /* the list: read and checked by every rank (each needs the config path and the options) */
    if (cli_read(list, &text, msg, sizeof msg) != NB_OK) { fprintf(stderr, "sweep: %s\n", msg); rc = 2; goto out; }
    if (!(doc = cJSON_Parse(text)) || !cJSON_IsObject(doc)) { fprintf(stderr, "sweep: %s: not a JSON object\n", list); rc = 2; goto out; }
    if (cli_duplicate_member(doc, "", msg, sizeof msg)) { fprintf(stderr, "sweep: %s: %s\n", list, msg); rc = 2; goto out; }
    {
        const cJSON *c = cJSON_GetObjectItemCaseSensitive(doc, "config"), *g = cJSON_GetObjectItemCaseSensitive(doc, "gens");
        const char *slash = strrchr(list, '/');
        if (!cJSON_IsString(c)) { fprintf(stderr, "sweep: %s: \"config\" (a config file, relative to the list's folder) is missing\n", list); rc = 2; goto out; }
        if (c->valuestring[0] == '/' || !slash) snprintf(cfgbuf, sizeof cfgbuf, "%s", c->valuestring);
        else snprintf(cfgbuf, sizeof cfgbuf, "%.*s/%s", (int)(slash - list), list, c->valuestring);
        o.config = cfgbuf;
        if (!gens_set) {
            if (!cJSON_IsNumber(g) || g->valuedouble < 1 || g->valuedouble > 1e8 || g->valuedouble != (int)g->valuedouble) {
                fprintf(stderr, "sweep: %s: \"gens\" must be a whole number in [1, 1e8] (or give --gens)\n", list);
                rc = 2;
                goto out;
            }
            o.gens = (int)g->valuedouble;
        }
    }
    runs = cJSON_GetObjectItemCaseSensitive(doc, "runs");
    if (!cJSON_IsArray(runs) || cJSON_GetArraySize(runs) < 1) { fprintf(stderr, "sweep: %s: \"runs\" must be a non-empty array\n", list); rc = 2; goto out; }
    n = cJSON_GetArraySize(runs);
    rows = calloc((size_t)n, sizeof *rows);
    if (!rows) { fprintf(stderr, "sweep: out of memory\n"); rc = 1; goto out; }
    i = 0;
    cJSON_ArrayForEach(it, runs) {
        const cJSON *m = cJSON_GetObjectItemCaseSensitive(it, "morph"), *s = cJSON_GetObjectItemCaseSensitive(it, "seed");
        nb_morph body;
        int k;
        if (!cJSON_IsString(m) || !cJSON_IsNumber(s) || s->valuedouble < 0 || s->valuedouble > 9007199254740992.0 ||
            s->valuedouble != (double)(unsigned long long)s->valuedouble) {
            fprintf(stderr, "sweep: %s: runs[%d] needs \"morph\" (a name) and \"seed\" (a whole number >= 0)\n", list, i);
            rc = 2;
            goto out;
        }
        if (nb_morph_from_name(m->valuestring, &body, msg, sizeof msg) != NB_OK || strlen(m->valuestring) >= sizeof rows[i].morph) {
            fprintf(stderr, "sweep: %s: runs[%d]: %s\n", list, i, msg);
            rc = 2;
            goto out;
        }
        snprintf(rows[i].morph, sizeof rows[i].morph, "%s", m->valuestring);
        rows[i].seed = (unsigned long long)s->valuedouble;
        snprintf(rows[i].dir, sizeof rows[i].dir, "%s/%s-s%llu", out, rows[i].morph, rows[i].seed);
        rows[i].exit_status = -1;
        for (k = 0; k < i; k++)
            if (!strcmp(rows[k].dir, rows[i].dir)) {
                fprintf(stderr, "sweep: %s: runs[%d] repeats runs[%d] (%s, seed %llu)\n", list, i, k, rows[i].morph, rows[i].seed);
                rc = 2;
                goto out;
            }
        i++;
    }
    if (access(o.evolve, X_OK) != 0) { fprintf(stderr, "sweep: cannot run %s (give --evolve PATH)\n", o.evolve); rc = 1; goto out; }
#ifdef NB_WITH_MPI
    if (mpi && rank > 0) { rc = sweep_worker(&o); goto out; }
#endif
    if (mkdirs(out) != 0) { fprintf(stderr, "sweep: cannot create %s: %s\n", out, strerror(errno)); rc = 1; goto out; }
    for (i = 0; i < n; i++) read_row(&rows[i]);
    write_summary(out, rows, n, o.gens);
    if (!jobs) {
        long cores = sysconf(_SC_NPROCESSORS_ONLN);
        jobs = (int)(cores / o.threads);
        if (jobs < 1) jobs = 1;
    }
    nslots = mpi ? size - 1 : jobs;
    pids = calloc((size_t)nslots, sizeof *pids);
    slot_run = calloc((size_t)nslots, sizeof *slot_run);
    if (!pids || !slot_run) { fprintf(stderr, "sweep: out of memory\n"); rc = 1; goto out; }
    for (i = 0; i < nslots; i++) slot_run[i] = -1;
    {
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, NULL);
        sigaction(SIGTERM, &sa, NULL);
        if (mpi) sigaction(SIGUSR1, &sa, NULL);
    }
    if (!quiet)
        printf("sweep: %d runs of %d generations from %s into %s, %d at a time (%s), evolve --threads %d\n", n, o.gens, list, out,
               nslots, mpi ? "MPI ranks" : "local processes", o.threads);
    fflush(stdout);
    for (;;) {
        int s, ended = -1, est = 0;
        if (g_stop && !stopping) {   /* pass the stop on to every running evolve, once */
            stopping = 1;
            if (!quiet) printf("sweep: signal %d: stopping the %d running run%s after their generation\n", (int)g_stop, running,
                               running == 1 ? "" : "s");
            fflush(stdout);
            for (s = 0; s < nslots; s++)
                if (slot_run[s] >= 0) {
#ifdef NB_WITH_MPI
                    if (mpi) { MPI_Send(NULL, 0, MPI_BYTE, s + 1, SW_TAG_TERM, MPI_COMM_WORLD); continue; }
#endif
                    kill(pids[s], SIGTERM);
                }
        }
        for (s = 0; s < nslots && !stopping; s++) {   /* start runs in list order on free slots */
            if (slot_run[s] >= 0) continue;
            while (next < n && rows[next].has_checkpoint && rows[next].generations >= o.gens) {   /* done already */
                rows[next].state = 2;
                rows[next].exit_status = 0;
                next++;
            }
            if (next >= n) break;
#ifdef NB_WITH_MPI
            if (mpi) {
                run_row r = rows[next];
                r.state = next;   /* the index travels in state */
                MPI_Send(&r, (int)sizeof r, MPI_BYTE, s + 1, SW_TAG_RUN, MPI_COMM_WORLD);
            } else
#endif
            if ((pids[s] = start_run(&o, &rows[next])) < 0) {
                fprintf(stderr, "sweep: %s: cannot start: %s\n", rows[next].dir, strerror(errno));
                rows[next].state = 2;
                rows[next].exit_status = 127;
                next++;
                failed = 1;
                continue;
            }
            slot_run[s] = next;
            rows[next].state = 1;
            running++;
            if (!quiet) printf("sweep: start %s (seed %llu)%s\n", rows[next].dir, rows[next].seed, rows[next].has_checkpoint ? ", resumed" : "");
            fflush(stdout);
            next++;
            write_summary(out, rows, n, o.gens);
        }
        if (running == 0) break;
#ifdef NB_WITH_MPI
        if (mpi) {
            int flag = 0, m[2];
            MPI_Status st;
            MPI_Iprobe(MPI_ANY_SOURCE, SW_TAG_DONE, MPI_COMM_WORLD, &flag, &st);
            if (flag) {
                MPI_Recv(m, 2, MPI_INT, st.MPI_SOURCE, SW_TAG_DONE, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
                s = st.MPI_SOURCE - 1;
                ended = slot_run[s];
                est = m[1];
            }
        } else
#endif
        {
            int wst;
            pid_t p = waitpid(-1, &wst, WNOHANG);
            if (p > 0)
                for (s = 0; s < nslots; s++)
                    if (slot_run[s] >= 0 && pids[s] == p) { ended = slot_run[s]; est = exit_code(wst); break; }
        }
        if (ended < 0) { nap(0.05); continue; }
        slot_run[s] = -1;
        running--;
        rows[ended].state = 2;
        rows[ended].exit_status = est;
        read_row(&rows[ended]);
        if (est != 0 && est <= 128) failed = 1;
        if (!quiet) {
            char first[32] = "none";
            if (rows[ended].first_2m >= 0) snprintf(first, sizeof first, "generation %d", rows[ended].first_2m);
            printf("sweep: %s %s: exit %d, %d generations, champion %.2f m, first >= 2 m: %s\n", rows[ended].dir,
                   status_of(&rows[ended], o.gens), est, rows[ended].generations, rows[ended].best_m, first);
        }
        fflush(stdout);
        write_summary(out, rows, n, o.gens);
    }
    write_summary(out, rows, n, o.gens);
    rc = g_stop ? 128 + (int)g_stop : failed ? 1 : 0;
    if (!quiet) printf("sweep: %s; summary in %s/summary.csv and summary.json\n", g_stop ? "stopped" : failed ? "a run failed" : "every run done", out);
out:
#ifdef NB_WITH_MPI
    if (mpi) {
        if (rank == 0) {
            int r;
            for (r = 1; r < size; r++) MPI_Send(NULL, 0, MPI_BYTE, r, SW_TAG_STOP, MPI_COMM_WORLD);
        }
        MPI_Finalize();
    }
#endif
    free(pids);
    free(slot_run);
    free(rows);
    cJSON_Delete(doc);
    nb_free(text);
    return rc;
}
