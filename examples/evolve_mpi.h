/* evolve --mpi: one run over MPI ranks (included by evolve.c when built with OpenMPI, NB_WITH_MPI).
 *
 * Rank 0 runs evolve as usual (it owns the population, the run folder, the checkpoint and every
 * file); each generation it hands out trials to the other ranks, which only evaluate. A worker gets
 * the morphology's name, the trial settings (the recorded-settings JSON) and the population (the
 * checkpoint's JSON, which reads back bit for bit) once; after that it keeps a replica: each
 * generation rank 0 sends it the fitnesses it reported (and whether it reset stagnation), and the
 * worker makes the same nb_pop_advance calls, which are deterministic. A job is then an index, the
 * generation, the harness and the genome's nb_genome_hash, which the worker checks against its
 * replica (a mismatch stops the run with a message; it cannot go unnoticed). Rank 0 thus never
 * serialises a genome per trial (115 us each here, the bulk of its time at population 512). The
 * worker sends back the whole trial record (nb_trial_result). The results land by index and are
 * reported in index order after the last one arrived, as the threaded evolve does, so a run is
 * bit-identical to --threads 1 whatever order the trials finish in, and the folder is a threaded
 * run's folder.
 *
 * Scheduling is dynamic: each worker holds at most `prefetch` jobs (2: it never waits for the next
 * one) and gets the next as it returns one. When each worker gets fewer than 16 trials, they go out
 * longest-expected-first: a genome's simulated trial length in the last generation when it is an
 * elite copied unchanged (same nb_genome_hash), else the mean of its species there, else the
 * longest, so that a straggler starts first instead of last. With more per worker, index order
 * did better (the prediction is weak: correlation 0.1-0.7 with the true length; bench/sched_sim.py).
 *
 * Faults: a worker that sends nothing for `timeout_s` while it holds a job is reported (rank,
 * genome, generation) and dropped, and its jobs go to the others (trials are deterministic, so
 * the result is the same); with no worker left the run stops with its last checkpoint intact.
 * A worker that dies makes OpenMPI end the whole job unless mpirun runs with --enable-recovery:
 * then it is a silent worker and the above applies; without it rank 0 gets SIGTERM, prints the
 * trials in flight by rank and genome, and the last checkpoint (written atomically) stays intact.
 * Rank 0 waits by polling with short sleeps, so a waiting rank takes no core from the workers. */
#ifndef NB_EXAMPLES_EVOLVE_MPI_H
#define NB_EXAMPLES_EVOLVE_MPI_H

#include <mpi.h>

#include "neatbiped/neatbiped.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

enum { MF_TAG_SETUP = 11, MF_TAG_JOB = 12, MF_TAG_RESULT = 13, MF_TAG_STOP = 14, MF_TAG_ADVANCE = 15 };
#define MF_MAX_PREFETCH 8
#define MF_ERR 400
/* a result: 5 ints, 7 doubles, the message and the path (an int and 2 x NB_TRIAL_PATH_MAX doubles), packed */
#define MF_RESULT_BYTES (MF_ERR + 256 + (int)sizeof(double) * 2 * NB_TRIAL_PATH_MAX + 64)

typedef struct {
    int job, index;           /* job id (unique over the run), position in the batch */
    char *buf;                /* the packed job, sent with MPI_Isend: a genome is larger than the eager */
    MPI_Request req;          /* limit, and a blocking send would wait for a busy worker to receive it */
} mf_slot;

typedef struct {
    int rank, size;
    int prefetch;             /* jobs in flight per worker */
    double timeout_s;         /* a worker silent this long while holding a job is lost */
    int schedule;             /* 0 auto, 1 longest expected first, 2 index order */
    int set_up;               /* the workers have the morphology and the trial settings */
    int next_job;
    int *alive;               /* per rank */
    int lost;                 /* ranks lost so far */
    double *heard;            /* per rank: when it last sent a result (or was given its first job) */
    mf_slot (*inflight)[MF_MAX_PREFETCH];
    int *ninflight;
    /* longest-expected-first: the last main batch's genome hashes, species and simulated lengths */
    uint64_t *prev_hash;
    int *prev_species;
    double *prev_dur;
    int prev_n;
    /* measurements (bench): seconds rank 0 spent packing and sending, and in total per batch */
    double pack_s, batch_s, wait_s, setup_s;
    long batches, jobs_sent;
    const int *cur_only;      /* the batch's individuals (NULL: all) */
    double (*acct)[3];        /* per rank: its seconds in trials, waiting, advancing its replica (cumulative) */
    FILE *trial_log;          /* $NB_EVOLVE_TRIAL_LOG: one line per trial of a main batch (bench/sched_sim.py) */
} mpi_farm;

static mpi_farm g_mf;

static double mf_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void mf_nap(double s)
{
    struct timespec ts;
    ts.tv_sec = (time_t)s;
    ts.tv_nsec = (long)((s - (double)ts.tv_sec) * 1e9);
    nanosleep(&ts, NULL);
}

/* Waits for a message from src (MPI_ANY_SOURCE) with tag (MPI_ANY_TAG) by polling with sleeps that
 * grow from 20 us to 2 ms (a blocking MPI_Recv spins on a core in OpenMPI). Returns 1 with *st
 * filled when one is there, 0 if `until` (absolute, mf_now) passed first (until <= 0: never). */
static int mf_wait(int src, int tag, MPI_Status *st, double until, volatile sig_atomic_t *stop, int *stop_seen)
{
    double nap = 20e-6;
    for (;;) {
        int flag = 0;
        MPI_Iprobe(src, tag, MPI_COMM_WORLD, &flag, st);
        if (flag) return 1;
        if (stop && *stop && stop_seen && !*stop_seen) { *stop_seen = 1; return 0; }
        if (until > 0 && mf_now() >= until) return 0;
        mf_nap(nap);
        if (nap < 2e-3) nap *= 1.5;
    }
}

/* --------------------------------------------------------------------------------- worker ranks */

/* Fault injection for the tests: NB_EVOLVE_FAULT="kill:RANK:GEN" (the worker of that rank kills
 * itself with SIGKILL on its first job of generation GEN), "hang:RANK:GEN" (it stops answering) or
 * "diverge:RANK:GEN" (its replica takes a wrong fitness for individual 0 of generation GEN). */
static int mf_fault_diverge(int rank, int gen)
{
    const char *f = getenv("NB_EVOLVE_FAULT");
    int r, g;
    return f && sscanf(f, "diverge:%d:%d", &r, &g) == 2 && r == rank && g == gen;
}

static int mf_fault(int rank, int gen)
{
    const char *f = getenv("NB_EVOLVE_FAULT");
    int r, g;
    char what[8];
    if (!f || sscanf(f, "%7[a-z]:%d:%d", what, &r, &g) != 3 || r != rank || g != gen) return 0;
    if (!strcmp(what, "kill")) raise(SIGKILL);
    if (!strcmp(what, "hang")) for (;;) pause();
    return 0;
}

/* Reads three NUL-terminated strings after three packed lengths (the setup message). */
static int mf_unpack_strings(char *buf, int len, char **part)
{
    int pos = 0, l[3], k, off;
    MPI_Unpack(buf, len, &pos, l, 3, MPI_INT, MPI_COMM_WORLD);
    off = pos;
    for (k = 0; k < 3; k++) {
        if (l[k] < 0 || off + l[k] >= len + 1 || buf[off + l[k]] != 0) return -1;
        part[k] = buf + off;
        off += l[k] + 1;
    }
    return 0;
}

static int mpi_worker(void)
{
    nb_morph morph;
    nb_trial_config tc;
    nb_pop *rep = NULL;          /* the replica of rank 0's population */
    int cap = 0, rank = g_mf.rank, rc = 0;
    char *buf = NULL, msg[MF_ERR] = "", failed[MF_ERR] = "";   /* failed: why the replica is unusable */
    double acct[3] = {0, 0, 0};   /* seconds in trials, waiting for a message, advancing the replica */
    signal(SIGUSR1, SIG_IGN);   /* mpirun forwards SIGUSR1 to every rank: it is rank 0's stop request */
    signal(SIGUSR2, SIG_IGN);
    for (;;) {
        MPI_Status st;
        int len = 0;
        double tw = mf_now();
        mf_wait(0, MPI_ANY_TAG, &st, 0, NULL, NULL);
        acct[1] += mf_now() - tw;
        MPI_Get_count(&st, MPI_BYTE, &len);
        if (len + 1 > cap) {
            char *nb = realloc(buf, (size_t)len + 1);
            if (!nb) { fprintf(stderr, "evolve: rank %d: out of memory\n", rank); MPI_Abort(MPI_COMM_WORLD, 1); }
            buf = nb;
            cap = len + 1;
        }
        MPI_Recv(buf, len, MPI_BYTE, 0, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        buf[len] = 0;
        if (st.MPI_TAG == MF_TAG_STOP) break;
        if (st.MPI_TAG == MF_TAG_SETUP) {   /* morphology name, {"trial": ...}, the population */
            char *part[3];
            nb_status s = NB_ERR_PARSE;
            snprintf(msg, sizeof msg, "malformed setup message");
            nb_pop_destroy(rep);
            rep = NULL;
            if (mf_unpack_strings(buf, len, part) == 0 && (s = nb_morph_from_name(part[0], &morph, msg, sizeof msg)) == NB_OK &&
                (s = nb_trial_config_from_recorded_json(part[1], &tc, msg, sizeof msg)) == NB_OK)
                s = nb_pop_from_json(part[2], &rep, msg, sizeof msg);
            if (s != NB_OK) snprintf(failed, sizeof failed, "setup refused: %s", msg);
            else failed[0] = 0;
        } else if (st.MPI_TAG == MF_TAG_ADVANCE) {   /* the generation's fitnesses: advance the replica */
            int pos = 0, hd[3], i;
            double *fit, ta = mf_now();
            MPI_Unpack(buf, len, &pos, hd, 3, MPI_INT, MPI_COMM_WORLD);   /* reset, n, generation */
            if (failed[0] || !rep) continue;
            if (hd[1] != nb_pop_size(rep) || hd[2] != nb_pop_generation(rep) || !(fit = malloc((size_t)hd[1] * sizeof *fit))) {
                snprintf(failed, sizeof failed, "replica at generation %d, population %d: cannot take the fitnesses of "
                         "generation %d, population %d", nb_pop_generation(rep), nb_pop_size(rep), hd[2], hd[1]);
                continue;
            }
            MPI_Unpack(buf, len, &pos, fit, hd[1], MPI_DOUBLE, MPI_COMM_WORLD);
            if (mf_fault_diverge(rank, hd[2])) fit[0] += 1;
            for (i = 0; i < hd[1] && !failed[0]; i++)
                if (nb_pop_set_fitness(rep, i, fit[i], NULL, 0) != NB_OK) snprintf(failed, sizeof failed, "fitness %d refused", i);
            free(fit);
            if (!failed[0] && hd[0] && nb_pop_reset_stagnation(rep, NULL, 0) != NB_OK) snprintf(failed, sizeof failed, "reset refused");
            if (!failed[0] && nb_pop_advance(rep, msg, sizeof msg) != NB_OK) snprintf(failed, sizeof failed, "advance: %s", msg);
            acct[2] += mf_now() - ta;
        } else if (st.MPI_TAG == MF_TAG_JOB) {
            int pos = 0, hd[4], outpos = 0, ist[3];   /* job, index, generation, the pushes' generation */
            unsigned long long hash = 0;
            double harness = 0, d[7], t0 = mf_now();
            char out[MF_RESULT_BYTES];   /* 5 ints, 7 doubles, the message and the path, packed */
            const nb_genome *g = NULL;
            nb_trial_result r;
            nb_status s = NB_ERR_STATE;
            MPI_Unpack(buf, len, &pos, hd, 4, MPI_INT, MPI_COMM_WORLD);
            MPI_Unpack(buf, len, &pos, &harness, 1, MPI_DOUBLE, MPI_COMM_WORLD);
            MPI_Unpack(buf, len, &pos, &hash, 1, MPI_UNSIGNED_LONG_LONG, MPI_COMM_WORLD);
            mf_fault(rank, hd[2]);
            memset(&r, 0, sizeof r);
            msg[0] = 0;
            if (failed[0] || !rep) snprintf(msg, sizeof msg, "rank %d: %s", rank, failed[0] ? failed : "a job before the setup");
            else if (nb_pop_generation(rep) != hd[2] || !(g = nb_pop_genome(rep, hd[1])) || nb_genome_hash(g) != (uint64_t)hash)
                snprintf(msg, sizeof msg, "rank %d: its population replica (generation %d) does not hold genome %d of "
                         "generation %d with hash %016llx: the replicas diverged", rank, nb_pop_generation(rep), hd[1], hd[2], hash);
            else {   /* the settings of the job's pushes' generation (trial.push_reseed), as rank 0's serial path */
                nb_trial_config gc;   /* push_gen -1: the champion's judge (nb_trial_config_for_judge) */
                s = hd[3] < 0 ? nb_trial_config_for_judge(&tc, &gc, msg, sizeof msg)
                              : nb_trial_config_for_generation(&tc, hd[3], &gc, msg, sizeof msg);
                if (s == NB_OK) s = nb_trial_run(g, &morph, &gc, harness, &r, msg, sizeof msg);
            }
            d[0] = r.fitness; d[1] = r.distance_m; d[2] = r.duration_s; d[3] = mf_now() - t0;
            acct[0] += d[3];
            d[4] = acct[0]; d[5] = acct[1]; d[6] = acct[2];
            ist[0] = (int)r.termination; ist[1] = r.ticks; ist[2] = (int)s;
            MPI_Pack(&hd[0], 1, MPI_INT, out, (int)sizeof out, &outpos, MPI_COMM_WORLD);
            MPI_Pack(&hd[1], 1, MPI_INT, out, (int)sizeof out, &outpos, MPI_COMM_WORLD);
            MPI_Pack(d, 7, MPI_DOUBLE, out, (int)sizeof out, &outpos, MPI_COMM_WORLD);
            MPI_Pack(ist, 3, MPI_INT, out, (int)sizeof out, &outpos, MPI_COMM_WORLD);
            MPI_Pack(msg, MF_ERR, MPI_CHAR, out, (int)sizeof out, &outpos, MPI_COMM_WORLD);
            MPI_Pack(&r.path_samples, 1, MPI_INT, out, (int)sizeof out, &outpos, MPI_COMM_WORLD);
            MPI_Pack(&r.path_m[0][0], 2 * NB_TRIAL_PATH_MAX, MPI_DOUBLE, out, (int)sizeof out, &outpos, MPI_COMM_WORLD);
            MPI_Send(out, outpos, MPI_PACKED, 0, MF_TAG_RESULT, MPI_COMM_WORLD);
        }
    }
    nb_pop_destroy(rep);
    free(buf);
    return rc;
}

/* ------------------------------------------------------------------------------------- rank 0 */

static int mf_init_master(int prefetch, double timeout_s, int schedule)
{
    int n = g_mf.size;
    g_mf.prefetch = prefetch < 1 ? 1 : (prefetch > MF_MAX_PREFETCH ? MF_MAX_PREFETCH : prefetch);
    g_mf.timeout_s = timeout_s;
    g_mf.schedule = schedule;
    g_mf.alive = calloc((size_t)n, sizeof *g_mf.alive);
    g_mf.heard = calloc((size_t)n, sizeof *g_mf.heard);
    g_mf.inflight = calloc((size_t)n, sizeof *g_mf.inflight);
    g_mf.ninflight = calloc((size_t)n, sizeof *g_mf.ninflight);
    g_mf.acct = calloc((size_t)n, sizeof *g_mf.acct);
    if (!g_mf.alive || !g_mf.heard || !g_mf.inflight || !g_mf.ninflight || !g_mf.acct) return -1;
    for (n = 1; n < g_mf.size; n++) g_mf.alive[n] = 1;
    if (getenv("NB_EVOLVE_TRIAL_LOG")) g_mf.trial_log = fopen(getenv("NB_EVOLVE_TRIAL_LOG"), "a");
    return 0;
}

/* Tells every live worker to stop. */
static void mf_stop_workers(void)
{
    int r;
    char z = 0;
    for (r = 1; r < g_mf.size; r++)
        if (!g_mf.alive || g_mf.alive[r]) MPI_Send(&z, 0, MPI_BYTE, r, MF_TAG_STOP, MPI_COMM_WORLD);
}

static void mf_free(void)
{
    if (g_mf.trial_log) fclose(g_mf.trial_log);
    g_mf.trial_log = NULL;
    free(g_mf.alive); free(g_mf.heard); free(g_mf.inflight); free(g_mf.ninflight); free(g_mf.acct);
    g_mf.acct = NULL;
    free(g_mf.prev_hash); free(g_mf.prev_species); free(g_mf.prev_dur);
    g_mf.alive = NULL; g_mf.heard = NULL; g_mf.inflight = NULL; g_mf.ninflight = NULL;
    g_mf.prev_hash = NULL; g_mf.prev_species = NULL; g_mf.prev_dur = NULL;
}

/* The setup every worker gets once: the morphology's name, the trial settings and the population. */
static nb_status mf_setup(const char *morph_name, const nb_trial_config *tc, const nb_pop *pop, char *msg, size_t msg_size)
{
    char *tj = NULL, *pj = NULL, *buf, *tdoc;
    int l[3], pos = 0, cap, r;
    MPI_Request *req;
    double t0 = mf_now();
    nb_status s = nb_trial_config_to_json(tc, &tj, msg, msg_size);
    if (s == NB_OK) s = nb_pop_to_json(pop, &pj, msg, msg_size);
    if (s != NB_OK) { nb_free(tj); return s; }
    tdoc = malloc(strlen(tj) + 16);
    req = calloc((size_t)g_mf.size, sizeof *req);
    if (tdoc) snprintf(tdoc, strlen(tj) + 16, "{\"trial\": %s}", tj);
    l[0] = (int)strlen(morph_name); l[1] = tdoc ? (int)strlen(tdoc) : 0; l[2] = (int)strlen(pj);
    cap = l[0] + l[1] + l[2] + 64;
    if (!tdoc || !req || !(buf = malloc((size_t)cap))) {
        free(tdoc); free(req); nb_free(tj); nb_free(pj);
        snprintf(msg, msg_size, "out of memory");
        return NB_ERR_NOMEM;
    }
    MPI_Pack(l, 3, MPI_INT, buf, cap, &pos, MPI_COMM_WORLD);
    memcpy(buf + pos, morph_name, (size_t)l[0] + 1); pos += l[0] + 1;
    memcpy(buf + pos, tdoc, (size_t)l[1] + 1); pos += l[1] + 1;
    memcpy(buf + pos, pj, (size_t)l[2] + 1); pos += l[2] + 1;
    for (r = 1; r < g_mf.size; r++) {   /* all at once: each worker takes its copy when it is ready */
        req[r] = MPI_REQUEST_NULL;
        if (g_mf.alive[r]) MPI_Isend(buf, pos, MPI_BYTE, r, MF_TAG_SETUP, MPI_COMM_WORLD, &req[r]);
    }
    MPI_Waitall(g_mf.size - 1, req + 1, MPI_STATUSES_IGNORE);
    free(buf); free(req); free(tdoc); nb_free(tj); nb_free(pj);
    g_mf.set_up = 1;
    g_mf.setup_s = mf_now() - t0;
    return NB_OK;
}

/* After rank 0's nb_pop_advance: the fitnesses it reported (sel[i] when sel is given: what it selected
 * by, e.g. the novelty blend; else res[i].fitness) and whether it reset stagnation first, so every
 * worker's replica makes the same step. gen is the generation just evaluated. */
static nb_status mf_advance(const nb_trial_result *res, const double *sel, int n, int reset, int gen, char *msg,
                            size_t msg_size)
{
    int hd[3], pos = 0, cap = n * 8 + 64, r, i;
    char *buf = malloc((size_t)cap);
    double *fit = malloc((size_t)n * sizeof *fit);
    MPI_Request *req = calloc((size_t)g_mf.size, sizeof *req);
    double t0 = mf_now();
    if (!buf || !fit || !req) { free(buf); free(fit); free(req); snprintf(msg, msg_size, "out of memory"); return NB_ERR_NOMEM; }
    hd[0] = reset; hd[1] = n; hd[2] = gen;
    for (i = 0; i < n; i++) fit[i] = sel ? sel[i] : res[i].fitness;
    MPI_Pack(hd, 3, MPI_INT, buf, cap, &pos, MPI_COMM_WORLD);
    MPI_Pack(fit, n, MPI_DOUBLE, buf, cap, &pos, MPI_COMM_WORLD);
    for (r = 1; r < g_mf.size; r++) {
        req[r] = MPI_REQUEST_NULL;
        if (g_mf.alive[r]) MPI_Isend(buf, pos, MPI_BYTE, r, MF_TAG_ADVANCE, MPI_COMM_WORLD, &req[r]);
    }
    /* a hung worker never takes it: wait for the others with a deadline, then let it go */
    for (;;) {
        int flag = 0;
        MPI_Testall(g_mf.size - 1, req + 1, &flag, MPI_STATUSES_IGNORE);
        if (flag) break;
        if (g_mf.timeout_s > 0 && mf_now() - t0 > g_mf.timeout_s) {
            for (r = 1; r < g_mf.size; r++) {
                int done_r = 0;
                if (req[r] == MPI_REQUEST_NULL) continue;
                MPI_Test(&req[r], &done_r, MPI_STATUS_IGNORE);
                if (done_r) continue;
                fprintf(stderr, "evolve: rank %d lost: it did not take generation %d's fitnesses in %.1f s (--mpi-timeout %g); "
                                "the other ranks carry on\n", r, gen, mf_now() - t0, g_mf.timeout_s);
                g_mf.alive[r] = 0;
                g_mf.lost++;
                MPI_Cancel(&req[r]);
                MPI_Request_free(&req[r]);
            }
            buf = NULL;   /* a cancelled send may still read it: left to the process's end */
            break;
        }
        mf_nap(20e-6);
    }
    g_mf.pack_s += mf_now() - t0;
    free(buf); free(fit); free(req);
    return NB_OK;
}

/* Expected simulated length of individual i, for longest-expected-first. */
static double mf_expected(const nb_pop *pop, int i, double longest)
{
    uint64_t h = nb_genome_hash(nb_pop_genome(pop, i));
    int k, sp = nb_pop_species_of(pop, i), cnt = 0;
    double sum = 0;
    if (!g_mf.prev_n) return longest;
    for (k = 0; k < g_mf.prev_n; k++)
        if (g_mf.prev_hash[k] == h) return g_mf.prev_dur[k];
    for (k = 0; k < g_mf.prev_n; k++)
        if (sp >= 0 && g_mf.prev_species[k] == sp) { sum += g_mf.prev_dur[k]; cnt++; }
    return cnt ? sum / cnt : longest;
}

static const double *mf_sort_key;
static int mf_cmp_desc(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    if (mf_sort_key[x] != mf_sort_key[y]) return mf_sort_key[x] > mf_sort_key[y] ? -1 : 1;
    return x < y ? -1 : (x > y);
}

/* The workers' time, summed over the ranks: in trials, waiting for work, advancing replicas. */
static void mf_worker_time(double out[3])
{
    int r, k;
    out[0] = out[1] = out[2] = 0;
    for (r = 1; r < g_mf.size; r++)
        for (k = 0; k < 3; k++) out[k] += g_mf.acct[r][k];
}

/* Reports the trials in flight (rank 0 asked to stop, or about to stop, mid-generation), in one write:
 * mpirun may kill rank 0 at any moment once a rank has died, and a message cut between its parts would
 * name no trial (seen in a loaded CI run: "trials in flight:" and nothing after it). */
static void mf_report_inflight(int gen, const char *why)
{
    char buf[4096];
    size_t n = 0;
    int r, k, any = 0;
    double t = mf_now();
    for (r = 1; r < g_mf.size; r++)
        for (k = 0; k < g_mf.ninflight[r]; k++) {
            if (!any && n < sizeof buf)
                n += (size_t)snprintf(buf + n, sizeof buf - n, "evolve: %s during generation %d (finishing it); trials in flight:",
                                      why, gen);
            if (n < sizeof buf)
                n += (size_t)snprintf(buf + n, sizeof buf - n, "%s rank %d genome %d (rank silent for %.1f s)", any ? "," : "", r,
                                      g_mf.cur_only ? g_mf.cur_only[g_mf.inflight[r][k].index] : g_mf.inflight[r][k].index,
                                      t - g_mf.heard[r]);
            any = 1;
        }
    if (!any) return;
    if (n < sizeof buf)
        snprintf(buf + n, sizeof buf - n, ". If mpirun is ending the job because a rank died (mpirun names it), the last checkpoint "
                 "(generation %d, or %d if its writing is cut short) is intact: continue with --resume\n", gen, gen - 1);
    else
        snprintf(buf + sizeof buf - 5, 5, "...\n");
    fputs(buf, stderr);
    fflush(stderr);
}

/* Evaluates individuals only[0..n_only-1] of pop (only NULL: all of them, the main batch) over the
 * worker ranks with harness hs; the result for only[k] (or individual k) lands in res[k]. A stop
 * request (*stop) does not end the batch: it is reported once with the trials in flight. The trials
 * run with generation push_gen's settings (nb_trial_config_for_generation: under trial.push_reseed
 * its pushes; gen for the main batch), or, push_gen -1, the champion's judge's (nb_trial_config_for_judge). */
static nb_status mpi_evaluate(const nb_pop *pop, const char *morph_name, const nb_trial_config *tc, double hs, int gen,
                              int push_gen, const int *only, int n_only, nb_trial_result *res, volatile sig_atomic_t *stop,
                              char *msg, size_t msg_size)
{
    int n = only ? n_only : nb_pop_size(pop), next = 0, done = 0, r, k, *order = NULL, *got = NULL, nrq = 0, *requeue = NULL;
    int first_job = g_mf.next_job, stop_seen = 0;
    double *key = NULL, t_batch = mf_now(), longest = tc->duration_s > tc->unassisted_duration_s ? tc->duration_s : tc->unassisted_duration_s;
    nb_status s = NB_OK;
    if (!g_mf.set_up && (s = mf_setup(morph_name, tc, pop, msg, msg_size)) != NB_OK) return s;
    g_mf.cur_only = only;
    order = malloc((size_t)n * sizeof *order);
    got = calloc((size_t)n, sizeof *got);
    key = malloc((size_t)n * sizeof *key);
    requeue = malloc((size_t)n * sizeof *requeue);
    if (!order || !got || !key || !requeue) { s = NB_ERR_NOMEM; snprintf(msg, msg_size, "out of memory"); goto done; }
    for (k = 0; k < n; k++) {
        int i = only ? only[k] : k;
        order[k] = k;
        key[k] = mf_expected(pop, i, longest);
    }
    mf_sort_key = key;
    /* auto: longest-expected-first only when each worker gets few trials (fewer than 16): with many,
     * index order came out better, the prediction being weak (bench/README.md, "scheduling") */
    if (g_mf.schedule == 1 || (g_mf.schedule == 0 && n < 16 * (g_mf.size - 1 - g_mf.lost)))
        qsort(order, (size_t)n, sizeof *order, mf_cmp_desc);
    for (r = 1; r < g_mf.size; r++) { g_mf.ninflight[r] = 0; g_mf.heard[r] = mf_now(); }
    while (done < n) {
        MPI_Status st;
        int live = 0;
        /* hand out: fill every live worker up to prefetch, requeued jobs first */
        for (r = 1; r < g_mf.size; r++) {
            if (!g_mf.alive[r]) continue;
            live++;
            while (g_mf.ninflight[r] < g_mf.prefetch && (nrq > 0 || next < n)) {
                int slot = nrq > 0 ? requeue[--nrq] : order[next++], i = only ? only[slot] : slot, pos = 0, need = 64, hd[4];
                unsigned long long hash;
                char *pb;
                double tp = mf_now();
                mf_slot *sl;
                if (got[slot]) continue;
                if (!(pb = malloc((size_t)need))) { s = NB_ERR_NOMEM; snprintf(msg, msg_size, "out of memory"); goto done; }
                hd[0] = g_mf.next_job++; hd[1] = i; hd[2] = gen; hd[3] = push_gen;
                hash = (unsigned long long)nb_genome_hash(nb_pop_genome(pop, i));
                MPI_Pack(hd, 4, MPI_INT, pb, need, &pos, MPI_COMM_WORLD);
                MPI_Pack(&hs, 1, MPI_DOUBLE, pb, need, &pos, MPI_COMM_WORLD);
                MPI_Pack(&hash, 1, MPI_UNSIGNED_LONG_LONG, pb, need, &pos, MPI_COMM_WORLD);
                if (g_mf.ninflight[r] == 0) g_mf.heard[r] = mf_now();   /* its clock starts with its first job */
                sl = &g_mf.inflight[r][g_mf.ninflight[r]];
                sl->job = hd[0];
                sl->index = slot;
                sl->buf = pb;
                MPI_Isend(pb, pos, MPI_PACKED, r, MF_TAG_JOB, MPI_COMM_WORLD, &sl->req);
                g_mf.ninflight[r]++;
                g_mf.jobs_sent++;
                g_mf.pack_s += mf_now() - tp;
            }
        }
        if (!live) {
            s = NB_ERR_STATE;
            snprintf(msg, msg_size, "no worker rank is left (%d lost): the run stops at its last checkpoint", g_mf.lost);
            goto done;
        }
        {
            double tw = mf_now(), until = 0;
            if (g_mf.timeout_s > 0) {   /* wake up when the first worker holding a job would time out */
                for (r = 1; r < g_mf.size; r++)
                    if (g_mf.alive[r] && g_mf.ninflight[r] && (until == 0 || g_mf.heard[r] + g_mf.timeout_s < until))
                        until = g_mf.heard[r] + g_mf.timeout_s;
            }
            if (mf_wait(MPI_ANY_SOURCE, MF_TAG_RESULT, &st, until, stop, &stop_seen)) {
                char in[MF_RESULT_BYTES], emsg[MF_ERR];
                int pos = 0, job, index, ist[3], src = st.MPI_SOURCE, len, path_n = 0;
                double d[7], path[NB_TRIAL_PATH_MAX][2];
                g_mf.wait_s += mf_now() - tw;
                MPI_Get_count(&st, MPI_PACKED, &len);
                MPI_Recv(in, (int)sizeof in, MPI_PACKED, src, MF_TAG_RESULT, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
                MPI_Unpack(in, len, &pos, &job, 1, MPI_INT, MPI_COMM_WORLD);
                MPI_Unpack(in, len, &pos, &index, 1, MPI_INT, MPI_COMM_WORLD);
                MPI_Unpack(in, len, &pos, d, 7, MPI_DOUBLE, MPI_COMM_WORLD);
                MPI_Unpack(in, len, &pos, ist, 3, MPI_INT, MPI_COMM_WORLD);
                MPI_Unpack(in, len, &pos, emsg, MF_ERR, MPI_CHAR, MPI_COMM_WORLD);
                MPI_Unpack(in, len, &pos, &path_n, 1, MPI_INT, MPI_COMM_WORLD);
                MPI_Unpack(in, len, &pos, &path[0][0], 2 * NB_TRIAL_PATH_MAX, MPI_DOUBLE, MPI_COMM_WORLD);
                emsg[MF_ERR - 1] = 0;
                if (!g_mf.alive[src]) continue;   /* a lost rank came back late: its work was given away */
                memcpy(g_mf.acct[src], d + 4, sizeof g_mf.acct[src]);
                g_mf.heard[src] = mf_now();
                for (k = 0; k < g_mf.ninflight[src]; k++)
                    if (g_mf.inflight[src][k].job == job) {
                        int slot = g_mf.inflight[src][k].index;
                        MPI_Wait(&g_mf.inflight[src][k].req, MPI_STATUS_IGNORE);   /* it was received: done */
                        free(g_mf.inflight[src][k].buf);
                        memmove(&g_mf.inflight[src][k], &g_mf.inflight[src][k + 1],
                                (size_t)(g_mf.ninflight[src] - k - 1) * sizeof g_mf.inflight[src][0]);
                        g_mf.ninflight[src]--;
                        if (job < first_job || got[slot]) break;   /* an old or duplicate answer */
                        if (ist[2] != NB_OK) {
                            s = (nb_status)ist[2];
                            snprintf(msg, msg_size, "rank %d, individual %d: %s", src, only ? only[slot] : slot, emsg);
                            goto done;
                        }
                        {
                            nb_trial_result *o = &res[slot];
                            o->fitness = d[0]; o->distance_m = d[1]; o->duration_s = d[2];
                            o->termination = (nb_termination)ist[0]; o->ticks = ist[1];
                            o->path_samples = path_n >= 0 && path_n <= NB_TRIAL_PATH_MAX ? path_n : 0;
                            memcpy(o->path_m, path, sizeof o->path_m);   /* the path: novelty search's behaviour */
                        }
                        got[slot] = 1;
                        done++;
                        if (g_mf.trial_log && !only)   /* generation, individual, expected, worker seconds, simulated s, species */
                            fprintf(g_mf.trial_log, "%d %d %.17g %.17g %.17g %d\n", gen, slot, key[slot], d[3], d[2],
                                    nb_pop_species_of(pop, slot));
                        break;
                    }
                continue;
            }
            g_mf.wait_s += mf_now() - tw;
            if (stop_seen == 1) {   /* once: say what is in flight, in case the stop is mpirun ending the job */
                mf_report_inflight(gen, "stop requested");
                stop_seen = 2;
            }
            /* timeouts: a worker that holds jobs and has been silent too long is lost; its jobs go back */
            if (g_mf.timeout_s > 0)
                for (r = 1; r < g_mf.size; r++) {
                    double t = mf_now();
                    if (!g_mf.alive[r] || !g_mf.ninflight[r] || t - g_mf.heard[r] < g_mf.timeout_s) continue;
                    fprintf(stderr, "evolve: rank %d lost: no result for %.1f s (--mpi-timeout %g) while running genome %d "
                                    "of generation %d; its %d trial%s go%s to the other ranks\n", r, t - g_mf.heard[r],
                            g_mf.timeout_s, only ? only[g_mf.inflight[r][0].index] : g_mf.inflight[r][0].index, gen,
                            g_mf.ninflight[r], g_mf.ninflight[r] == 1 ? "" : "s", g_mf.ninflight[r] == 1 ? "es" : "");
                    fflush(stderr);
                    for (k = g_mf.ninflight[r] - 1; k >= 0; k--) {
                        requeue[nrq++] = g_mf.inflight[r][k].index;
                        /* the send may never complete: cancel it; its buffer is left to the process's end */
                        MPI_Cancel(&g_mf.inflight[r][k].req);
                        MPI_Request_free(&g_mf.inflight[r][k].req);
                    }
                    g_mf.ninflight[r] = 0;
                    g_mf.alive[r] = 0;
                    g_mf.lost++;
                }
        }
    }
    if (!only) {   /* remember this generation's lengths for the next one's order */
        free(g_mf.prev_hash); free(g_mf.prev_species); free(g_mf.prev_dur);
        g_mf.prev_hash = malloc((size_t)n * sizeof *g_mf.prev_hash);
        g_mf.prev_species = malloc((size_t)n * sizeof *g_mf.prev_species);
        g_mf.prev_dur = malloc((size_t)n * sizeof *g_mf.prev_dur);
        g_mf.prev_n = 0;
        if (g_mf.prev_hash && g_mf.prev_species && g_mf.prev_dur) {
            for (k = 0; k < n; k++) {
                g_mf.prev_hash[k] = nb_genome_hash(nb_pop_genome(pop, k));
                g_mf.prev_species[k] = nb_pop_species_of(pop, k);
                g_mf.prev_dur[k] = res[k].duration_s;
            }
            g_mf.prev_n = n;
        }
    }
done:
    g_mf.batch_s += mf_now() - t_batch;
    g_mf.batches++;
    free(order); free(got); free(key); free(requeue);
    return s;
}

#endif
