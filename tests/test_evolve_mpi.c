/* evolve --mpi, run as a user runs it (mpirun --oversubscribe -n 3 build/bin/evolve --mpi ...): the run
 * folder is bit-identical to a --threads 1 run's (stats less the timing columns, champion, best_gen,
 * checkpoint less the command line and the wall time), a run resumes across modes (MPI -> threads ->
 * MPI) identically, a worker killed mid-generation is reported by rank and genome and the run
 * resumes exactly from its last checkpoint, a hung worker is dropped and its trials reassigned, a
 * worker's diverged population replica is caught, and
 * SIGTERM to rank 0 finishes the generation and exits 143. Skipped, saying so, where mpirun is absent
 * or evolve was built without OpenMPI. */
#include <check.h>
#include "support/fixtures.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "neatbiped/neatbiped.h"

#define DIR "build/test-evolve-mpi"
#define ARGS "--pop 24 --trial-seconds 2 --harness-gens 2 --seed 5 --quiet"
/* Every mpirun runs under timeout(1): OpenMPI 4.1.4's mpirun has been seen to hang in its own teardown
 * after MPI_Abort (once in ~5 runs of test_worker_hung, every rank already gone), which would hold the
 * suite until Check's 600 s timeout. */
#define TIMEOUT "timeout -k 10 240 "
#define MPIRUN TIMEOUT "mpirun --oversubscribe -n 3 "

static int exit_status(int rc) { return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc); }

/* After a rank is lost, rank 0 ends the job with MPI_Abort(0) once the run is complete; mpirun then
 * exits 0, but OpenMPI 4.1.4's mpirun has been seen to crash in its own teardown afterwards
 * (PMIx_server_finalize): that counts as a clean end when rank 0 asked for code 0. */
static int ended_cleanly(int rc, const char *out)
{
    int st = exit_status(rc);
    if (st == 0) return 1;
    if (!strstr(out, "ending the MPI job (exit status 0)")) return 0;
    /* rank 0 finished the run and asked for code 0; mpirun then crashed, or hung until timeout(1)
     * ended it (124, or 137 after -k): the run's files are checked against the reference all the same.
     * The crash may come before mpirun prints MPI_Abort's help text: it fails to unpack it
     * ("ORTE_ERROR_LOG: Data unpack would read past end of buffer in file .../show_help.c") and dies in
     * PMIx_server_finalize with SIGSEGV (139; seen in session 9's CI and once in six runs here) */
    if (st == 139 && (strstr(out, "PMIx_server_finalize") || strstr(out, "show_help.c"))) return 1;
    return strstr(out, "with errorcode 0.") != NULL || st == 124 || st == 137;
}

static char *genome_json(const char *dir, const char *file)
{
    nb_genome *g = NULL;
    char *js = NULL, msg[256], path[512];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    ck_assert_msg(nb_genome_load(path, &g, msg, sizeof msg) == NB_OK, "%s: %s", path, msg);
    ck_assert_int_eq(nb_genome_to_json(g, &js, msg, sizeof msg), NB_OK);
    nb_genome_destroy(g);
    return js;
}

/* The checkpoint as text, less what differs between any two runs: the command line and the wall time. */
static char *checkpoint_core(const char *dir)
{
    nb_checkpoint *ck = NULL;
    nb_run_state st;
    char *js = NULL, msg[256], path[512];
    snprintf(path, sizeof path, "%s/checkpoint.json", dir);
    ck_assert_msg(nb_checkpoint_load(path, &ck, msg, sizeof msg) == NB_OK, "%s: %s", path, msg);
    st = *nb_checkpoint_run_state(ck);
    st.wall_time_s = 0;
    ck_assert_int_eq(nb_checkpoint_set_run_state(ck, &st, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_checkpoint_set_command(ck, "", msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_checkpoint_to_json(ck, &js, msg, sizeof msg), NB_OK);
    nb_checkpoint_destroy(ck);
    return js;
}

static int checkpoint_generation(const char *dir)
{
    nb_checkpoint *ck = NULL;
    char msg[256], path[512];
    int g;
    snprintf(path, sizeof path, "%s/checkpoint.json", dir);
    ck_assert_msg(nb_checkpoint_load(path, &ck, msg, sizeof msg) == NB_OK, "%s: %s", path, msg);
    g = nb_pop_generation(nb_checkpoint_pop(ck));
    nb_checkpoint_destroy(ck);
    return g;
}

/* dir's run equals the reference (DIR/t1): stats less timing, champion, best_gen, checkpoint core */
static void same_as_reference(const char *dir)
{
    char *a = nb_test_stats_no_timing(DIR "/t1"), *b = nb_test_stats_no_timing(dir);
    ck_assert_msg(strcmp(a, b) == 0, "%s/stats.csv differs from the --threads 1 run's:\n%s\nvs\n%s", dir, b, a);
    free(a); free(b);
    a = genome_json(DIR "/t1", "champion.json"); b = genome_json(dir, "champion.json");
    ck_assert_msg(strcmp(a, b) == 0, "%s/champion.json: another genome", dir);
    nb_free(a); nb_free(b);
    a = genome_json(DIR "/t1", "best_gen.json"); b = genome_json(dir, "best_gen.json");
    ck_assert_msg(strcmp(a, b) == 0, "%s/best_gen.json: another genome", dir);
    nb_free(a); nb_free(b);
    a = checkpoint_core(DIR "/t1"); b = checkpoint_core(dir);
    ck_assert_msg(strcmp(a, b) == 0, "%s/checkpoint.json differs from the --threads 1 run's", dir);
    nb_free(a); nb_free(b);
}

static void reference(void)
{
    static int made;
    if (made) return;
    ck_assert_int_eq(nb_test_sh("rm -rf " DIR " && mkdir -p " DIR), 0);
    ck_assert_int_eq(nb_test_sh("@/evolve " ARGS " --gens 4 --threads 1 --out " DIR "/t1"), 0);
    made = 1;
}

START_TEST(test_mpi_identical_to_one_thread)
{
    reference();
    ck_assert_int_eq(nb_test_sh(MPIRUN "@/evolve --mpi " ARGS " --gens 4 --out " DIR "/m3"), 0);
    same_as_reference(DIR "/m3");
    /* index order instead of longest-first, one job in flight: the same run */
    ck_assert_int_eq(nb_test_sh(MPIRUN "@/evolve --mpi --mpi-schedule index --mpi-prefetch 1 " ARGS " --gens 4 --out " DIR "/mi"), 0);
    same_as_reference(DIR "/mi");
    /* the test can fail: another seed gives another run */
    ck_assert_int_eq(nb_test_sh(MPIRUN "@/evolve --mpi --pop 24 --trial-seconds 2 --harness-gens 2 --seed 6 --quiet --gens 4 --out " DIR "/s6"), 0);
    {
        char *a = checkpoint_core(DIR "/t1"), *b = checkpoint_core(DIR "/s6");
        ck_assert_str_ne(a, b);
        nb_free(a); nb_free(b);
    }
}
END_TEST

/* Writes DIR/<name>.json with the given trial settings, runs evolve on it with --threads 1 into DIR/<serial>
 * and over MPI into DIR/<mpi> (3 generations each), and checks that the two wrote the same stats.csv. */
static void serial_and_mpi(const char *name, const char *trial, const char *serial, const char *mpi)
{
    char cmd[1024], *a, *b;
    FILE *f;
    snprintf(cmd, sizeof cmd, "rm -rf " DIR "/%s " DIR "/%s && mkdir -p " DIR, serial, mpi);
    ck_assert_int_eq(nb_test_sh(cmd), 0);
    snprintf(cmd, sizeof cmd, DIR "/%s.json", name);
    f = fopen(cmd, "w");
    ck_assert_ptr_nonnull(f);
    fprintf(f, "{\"schema\": \"neatbiped.config\", \"version\": 1, \"trial\": %s}\n", trial);
    fclose(f);
    snprintf(cmd, sizeof cmd, "@/evolve --config " DIR "/%s.json " ARGS " --gens 3 --threads 1 --out " DIR "/%s", name, serial);
    ck_assert_int_eq(nb_test_sh(cmd), 0);
    snprintf(cmd, sizeof cmd, MPIRUN "@/evolve --mpi --config " DIR "/%s.json " ARGS " --gens 3 --out " DIR "/%s", name, mpi);
    ck_assert_int_eq(nb_test_sh(cmd), 0);
    snprintf(cmd, sizeof cmd, DIR "/%s", serial);
    a = nb_test_stats_no_timing(cmd);
    snprintf(cmd, sizeof cmd, DIR "/%s", mpi);
    b = nb_test_stats_no_timing(cmd);
    ck_assert_str_eq(a, b);
    free(a); free(b);
}

/* Novelty search over MPI: the workers send the trials' paths back, so the run (stats, champion, and the
 * checkpoint with its novelty archive) is the --threads 1 run's. */
START_TEST(test_mpi_novelty_identical)
{
    char *a, *b;
    serial_and_mpi("novelty", "{\"novelty_weight\": 0.7, \"novelty_archive_add\": 2}", "n1", "nm");
    a = checkpoint_core(DIR "/n1");
    b = checkpoint_core(DIR "/nm");
    ck_assert_ptr_nonnull(strstr(a, "\"novelty\":{"));
    ck_assert_str_eq(a, b);
    nb_free(a); nb_free(b);
}
END_TEST

/* serial_and_mpi, then the checkpoints (which must record `needle`) and the champions' genomes the same too */
static void serial_and_mpi_all(const char *name, const char *trial, const char *serial, const char *mpi, const char *needle)
{
    char pa[256], pb[256], *a, *b;
    serial_and_mpi(name, trial, serial, mpi);
    snprintf(pa, sizeof pa, DIR "/%s", serial);
    snprintf(pb, sizeof pb, DIR "/%s", mpi);
    a = checkpoint_core(pa);
    b = checkpoint_core(pb);
    ck_assert_ptr_nonnull(strstr(a, needle));
    ck_assert_str_eq(a, b);
    nb_free(a); nb_free(b);
    snprintf(pa, sizeof pa, DIR "/%s/champion.json", serial);
    snprintf(pb, sizeof pb, DIR "/%s/champion.json", mpi);
    a = nb_test_slurp(pa);
    b = nb_test_slurp(pb);
    ck_assert_str_eq(strstr(a, "\"genome\""), strstr(b, "\"genome\""));
    nb_free(a); nb_free(b);
}

/* trial.push_reseed over MPI: each worker runs a generation's trials with that generation's pushes and the
 * champion's judge with the run's own, as the --threads 1 run does (the same stats, checkpoint and champion). */
START_TEST(test_mpi_push_reseed_identical)
{
    serial_and_mpi_all("reseed", "{\"push_dv_mps\": 0.3, \"push_period_s\": 0.5, \"push_reseed\": 1}", "p1", "pm",
                       "\"push_reseed\":1");
}
END_TEST

/* trial.output_noise over MPI (session 16): the workers' trials meet the job's generation's noise (no pushes,
 * push_reseed), so the run (stats, checkpoint, champion) is the --threads 1 run's. */
START_TEST(test_mpi_output_noise_identical)
{
    serial_and_mpi_all("noise", "{\"output_noise\": 0.02, \"push_trials\": 2, \"push_reseed\": 1}", "o1", "om",
                       "\"output_noise\":0.02");
}
END_TEST

/* trial.judge_trials and judge_candidates over MPI (session 17): the champion's judge's jobs (push_gen -1) run
 * with nb_trial_config_for_judge's settings on the workers, so stats, checkpoint and champion are the serial run's. */
START_TEST(test_mpi_judge_identical)
{
    serial_and_mpi_all("judge", "{\"output_noise\": 0.02, \"push_trials\": 2, \"push_reseed\": 1, \"judge_trials\": 5, "
                       "\"judge_candidates\": 3}", "j1", "jm", "\"judge_trials\":5");
}
END_TEST

START_TEST(test_resume_across_modes)
{
    reference();
    ck_assert_int_eq(nb_test_sh(MPIRUN "@/evolve --mpi " ARGS " --gens 2 --out " DIR "/x"), 0);
    ck_assert_int_eq(checkpoint_generation(DIR "/x"), 2);
    ck_assert_int_eq(nb_test_sh("@/evolve --resume --gens 3 --threads 2 --quiet --out " DIR "/x"), 0);
    ck_assert_int_eq(checkpoint_generation(DIR "/x"), 3);
    ck_assert_int_eq(nb_test_sh(MPIRUN "@/evolve --mpi --resume --gens 4 --quiet --out " DIR "/x"), 0);
    same_as_reference(DIR "/x");
}
END_TEST

/* A worker killed mid-generation (NB_EVOLVE_FAULT makes rank 1 SIGKILL itself on its first trial of
 * generation 2). By default OpenMPI ends the job: mpirun names the rank (or, on a loaded machine,
 * rank 0's exit status 143 if it sees that first), rank 0 names the trials
 * in flight when it gets the chance before mpirun's SIGKILL (not asserted: on a loaded machine it
 * may not), the last checkpoint is intact and --resume continues exactly. Under
 * mpirun --enable-recovery the dead rank is a silent one: named with its genome after
 * --mpi-timeout, dropped, its trials reassigned, and the run completes, identical. */
START_TEST(test_worker_killed)
{
    char *e;
    int rc;
    reference();
    rc = nb_test_sh("NB_EVOLVE_FAULT=kill:1:2 " MPIRUN "@/evolve --mpi " ARGS " --gens 4 --out " DIR "/k > " DIR "/k.out 2>&1");
    ck_assert_int_ne(exit_status(rc), 0);
    e = nb_test_slurp(DIR "/k.out");
    /* mpirun names the dead rank ("process rank 1 ... exited on signal 9"); on a loaded machine it may
     * first see rank 0 leave with 143 (rank 0 stops on the SIGTERM mpirun sends when a rank dies) and
     * name that one instead (seen once in session 7): either is OpenMPI's report of the job's end */
    ck_assert_msg(strstr(e, "process rank 1 ") != NULL ||
                  (strstr(e, "exited with non-zero status") != NULL && strstr(e, "Exit code:    143") != NULL),
                  "message: %s", e);
    if (strstr(e, "trials in flight"))
        ck_assert_msg(strstr(e, "during generation 2 (finishing it); trials in flight: rank ") &&
                      strstr(e, "the last checkpoint (generation 2, or 1 if its writing is cut short) is intact"), "message: %s", e);
    nb_free(e);
    /* generation 2's checkpoint is written while generation 2 runs: the kill may cut it short */
    rc = checkpoint_generation(DIR "/k");
    ck_assert_msg(rc == 1 || rc == 2, "checkpoint of generation %d", rc);
    ck_assert_int_eq(nb_test_sh(MPIRUN "@/evolve --mpi --resume --quiet --out " DIR "/k"), 0);
    same_as_reference(DIR "/k");

    rc = nb_test_sh("NB_EVOLVE_FAULT=kill:1:2 " TIMEOUT "mpirun --enable-recovery --oversubscribe -n 3 @/evolve --mpi --mpi-timeout 2 " ARGS
            " --gens 4 --out " DIR "/kr > " DIR "/kr.out 2>&1");
    e = nb_test_slurp(DIR "/kr.out");
    ck_assert_msg(ended_cleanly(rc, e), "exit status %d: %s", exit_status(rc), e);
    ck_assert_msg(strstr(e, "rank 1 lost: no result for ") && strstr(e, " while running genome ") &&
                  strstr(e, "of generation 2;"), "message: %s", e);
    nb_free(e);
    same_as_reference(DIR "/kr");
}
END_TEST

/* A hung worker (rank 2 stops answering in generation 1) is dropped after --mpi-timeout, named with
 * its genome, and its trials go to rank 1: the run completes, identical. */
START_TEST(test_worker_hung)
{
    char *e;
    int rc;
    reference();
    rc = nb_test_sh("NB_EVOLVE_FAULT=hang:2:1 " MPIRUN "@/evolve --mpi --mpi-timeout 2 " ARGS " --gens 4 --out " DIR "/h > " DIR
            "/h.out 2>&1");
    e = nb_test_slurp(DIR "/h.out");
    ck_assert_msg(ended_cleanly(rc, e), "exit status %d: %s", exit_status(rc), e);
    ck_assert_msg(strstr(e, "rank 2 lost: no result for ") != NULL && strstr(e, "of generation 1;") != NULL, "message: %s", e);
    nb_free(e);
    same_as_reference(DIR "/h");
}
END_TEST

/* A worker whose population replica went wrong (NB_EVOLVE_FAULT makes rank 1 take a wrong fitness
 * in generation 1) is caught by the genome hash of its next job: the run stops with a message at
 * generation 2, its checkpoint intact, and resumes to the reference run. */
START_TEST(test_replica_divergence_caught)
{
    char *e;
    int rc;
    reference();
    rc = nb_test_sh("NB_EVOLVE_FAULT=diverge:1:1 " MPIRUN "@/evolve --mpi " ARGS " --gens 4 --out " DIR "/d > " DIR "/d.out 2>&1");
    e = nb_test_slurp(DIR "/d.out");
    ck_assert_msg(exit_status(rc) == 1, "exit status %d: %s", exit_status(rc), e);
    ck_assert_msg(strstr(e, "evolve: generation 2: rank 1, individual ") && strstr(e, "the replicas diverged"), "message: %s", e);
    nb_free(e);
    ck_assert_int_eq(checkpoint_generation(DIR "/d"), 2);
    ck_assert_int_eq(nb_test_sh(MPIRUN "@/evolve --mpi --resume --quiet --out " DIR "/d"), 0);
    same_as_reference(DIR "/d");
}
END_TEST

/* SIGTERM to rank 0 (the process whose OMPI_COMM_WORLD_RANK is 0): it finishes the generation,
 * checkpoints and exits 143; the resumed run equals the uninterrupted one. */
START_TEST(test_rank0_sigterm)
{
    char *a, *b;
    int rc, rows;
    ck_assert_int_eq(nb_test_sh("rm -rf " DIR "/u " DIR "/s && mkdir -p " DIR), 0);
    ck_assert_int_eq(nb_test_sh("@/evolve " ARGS " --gens 30 --threads 1 --out " DIR "/u"), 0);
    rc = nb_test_sh("(mpirun --oversubscribe -n 3 @/evolve --mpi " ARGS " --gens 30 --out " DIR "/s & mp=$!; "   /* $mp: mpirun itself */
            "i=0; while [ \"$(cat " DIR "/s/stats.csv 2>/dev/null | wc -l)\" -lt 3 ] && [ $i -lt 1500 ]; do sleep 0.02; i=$((i+1)); done; "
            "for p in $(cat /proc/$mp/task/*/children 2>/dev/null); do "
            "  tr '\\0' '\\n' < /proc/$p/environ 2>/dev/null | grep -qx OMPI_COMM_WORLD_RANK=0 && kill -TERM $p; done; "
            "wait $mp; echo $? > " DIR "/s.rc)");
    ck_assert_int_eq(rc, 0);
    a = nb_test_slurp(DIR "/s.rc");
    ck_assert_msg(atoi(a) == 143, "mpirun's exit status %s", a);
    nb_free(a);
    rows = checkpoint_generation(DIR "/s");
    ck_assert_msg(rows >= 2 && rows < 30, "stopped at generation %d", rows);
    ck_assert_int_eq(nb_test_sh(MPIRUN "@/evolve --mpi --resume --quiet --out " DIR "/s"), 0);
    a = nb_test_stats_no_timing(DIR "/u");
    b = nb_test_stats_no_timing(DIR "/s");
    ck_assert_str_eq(a, b);
    free(a); free(b);
}
END_TEST

int main(void)
{
    Suite *s;
    TCase *t;
    SRunner *r;
    int failed;
    char cmd[1024];
    /* CI runs as root; containers often forbid the single-copy transfer OpenMPI tries first */
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
    setenv("OMPI_MCA_btl_vader_single_copy_mechanism", "none", 0);
    if (system("command -v mpirun > /dev/null 2>&1") != 0) {
        printf("test_evolve_mpi: SKIPPED: no mpirun on PATH (make deps installs openmpi-bin)\n");
        return 0;
    }
    snprintf(cmd, sizeof cmd, "%s/evolve --help | grep -q 'built without OpenMPI'", nb_test_bin());
    if (system(cmd) == 0) {
        printf("test_evolve_mpi: SKIPPED: %s/evolve was built without OpenMPI (libopenmpi-dev absent, or a sanitizer build)\n", nb_test_bin());
        return 0;
    }
    s = suite_create("evolve_mpi");
    t = tcase_create("mpirun");
    tcase_add_test(t, test_mpi_identical_to_one_thread);
    tcase_add_test(t, test_resume_across_modes);
    tcase_add_test(t, test_mpi_novelty_identical);
    tcase_add_test(t, test_mpi_push_reseed_identical);
    tcase_add_test(t, test_mpi_output_noise_identical);
    tcase_add_test(t, test_mpi_judge_identical);
    tcase_add_test(t, test_worker_killed);
    tcase_add_test(t, test_worker_hung);
    tcase_add_test(t, test_replica_divergence_caught);
    tcase_add_test(t, test_rank0_sigterm);
    tcase_set_timeout(t, 600);
    suite_add_tcase(s, t);
    r = srunner_create(s);
    srunner_set_fork_status(r, CK_NOFORK);   /* the reference run is made once, shared by the tests */
    srunner_run_all(r, CK_NORMAL);
    failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed ? 1 : 0;
}
