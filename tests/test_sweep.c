/* sweep, run as a user runs it: three tiny runs (population 16, 1 s trials) on two local processes,
 * stopped by SIGTERM mid-way (exit 143, every running evolve checkpointed, the summary saying which
 * runs stopped and which wait), then the same command again, which resumes them: each run's folder
 * then equals a direct uninterrupted evolve's (stats less timing, champion), and the summary's rows
 * give its body, generations, champion distance and first >= 2 m generation. Where mpirun and an
 * MPI build exist, the same over `mpirun -n 3 sweep --mpi`, stopped by SIGTERM to rank 0. */
#include <check.h>
#include "support/fixtures.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "neatbiped/neatbiped.h"

#define DIR "build/test-sweep"
#define GENS "30"
#define OPTS " --pop 16 --trial-seconds 1 --harness-gens 2 --gens " GENS " --quiet"
static const char *g_morph[3] = {"female-p50", "male-h95-w5-b5", "female-h27.5-w95-b95"};

static char *genome_json(const char *dir)
{
    nb_genome *g = NULL;
    char *js = NULL, msg[256], path[512];
    snprintf(path, sizeof path, "%s/champion.json", dir);
    ck_assert_msg(nb_genome_load(path, &g, msg, sizeof msg) == NB_OK, "%s: %s", path, msg);
    ck_assert_int_eq(nb_genome_to_json(g, &js, msg, sizeof msg), NB_OK);
    nb_genome_destroy(g);
    return js;
}

/* the list (config relative to the list's folder) and the three direct runs, once */
static void setup_once(void)
{
    static int made;
    char cmd[1024];
    int k;
    if (made) return;
    ck_assert_int_eq(nb_test_sh("rm -rf " DIR " && mkdir -p " DIR), 0);
    ck_assert_int_eq(nb_test_sh("printf '%s' '{\"config\": \"../../data/configs/paper.json\", \"gens\": 500, \"runs\": ["
                        "{\"morph\": \"female-p50\", \"seed\": 1}, {\"morph\": \"male-h95-w5-b5\", \"seed\": 2}, "
                        "{\"morph\": \"female-h27.5-w95-b95\", \"seed\": 3}]}' > " DIR "/list.json"), 0);
    for (k = 0; k < 3; k++) {
        snprintf(cmd, sizeof cmd, "@/evolve --config data/configs/paper.json --morph %s --seed %d --threads 1" OPTS
                                  " --out " DIR "/ref/%s-s%d", g_morph[k], k + 1, g_morph[k], k + 1);
        ck_assert_int_eq(nb_test_sh(cmd), 0);
    }
    made = 1;
}

/* the run in folder dir of sweep out was resumed (its checkpoint's command records it), or not */
static void check_resumed(const char *out, const char *run, int resumed)
{
    char path[512], *t;
    snprintf(path, sizeof path, "%s/%s/checkpoint.json", out, run);
    t = nb_test_slurp(path);
    ck_assert_msg((strstr(t, " ; resumed: ") != NULL) == resumed, "%s: %s", path, resumed ? "not resumed" : "resumed");
    nb_free(t);
}

/* every run of sweep folder out equals its direct run, and the summary says so */
static void check_sweep(const char *out)
{
    char a[512], b[512], *x, *y, *sum, line[256], *ref;
    int k;
    snprintf(a, sizeof a, "%s/summary.csv", out);
    sum = nb_test_slurp(a);
    ck_assert_msg(strncmp(sum, "morph,seed,status,generations,best_unassisted_m,first_gen_2m,exit_status,folder\n", 80) == 0,
                  "%s", sum);
    for (k = 0; k < 3; k++) {
        const char *last;
        snprintf(a, sizeof a, DIR "/ref/%s-s%d", g_morph[k], k + 1);
        snprintf(b, sizeof b, "%s/%s-s%d", out, g_morph[k], k + 1);
        x = nb_test_stats_no_timing(a);
        y = nb_test_stats_no_timing(b);
        ck_assert_msg(strcmp(x, y) == 0, "%s differs from the direct run:\n%s\nvs\n%s", b, y, x);
        /* the summary row: body, seed, done, generations, the last row's champion distance */
        last = strrchr(x, '\n');
        while (last > x && last[-1] != '\n') last--;
        ref = strrchr(last, ',');   /* champion_m, the last kept column */
        snprintf(line, sizeof line, "%s,%d,done," GENS ",%.3f,", g_morph[k], k + 1, atof(ref + 1));
        ck_assert_msg(strstr(sum, line) != NULL, "no row '%s' in\n%s", line, sum);
        free(x);
        free(y);
        x = genome_json(a);
        y = genome_json(b);
        ck_assert_str_eq(x, y);
        nb_free(x);
        nb_free(y);
    }
    nb_free(sum);
    snprintf(a, sizeof a, "%s/summary.json", out);
    sum = nb_test_slurp(a);
    ck_assert_msg(strstr(sum, "\"schema\":\t\"neatbiped.sweep_summary\"") && strstr(sum, "\"first_gen_2m\""), "%s", sum);
    nb_free(sum);
}

START_TEST(test_local_interrupted_and_resumed)
{
    char *t;
    int rc;
    setup_once();
    /* stop once the first run has 3 generations: the two running runs stop, the third never starts */
    rc = nb_test_sh("(@/sweep --list " DIR "/list.json --out " DIR "/loc --jobs 2" OPTS " & p=$!; i=0; "
            "while [ \"$(cat " DIR "/loc/female-p50-s1/stats.csv 2>/dev/null | wc -l)\" -lt 4 ] && [ $i -lt 1500 ]; do sleep 0.02; i=$((i+1)); done; "
            "kill -TERM $p; wait $p; echo $? > " DIR "/loc.rc)");
    ck_assert_int_eq(rc, 0);
    t = nb_test_slurp(DIR "/loc.rc");
    ck_assert_msg(atoi(t) == 143, "exit status %s", t);
    nb_free(t);
    t = nb_test_slurp(DIR "/loc/summary.csv");
    ck_assert_msg(strstr(t, "female-p50,1,stopped,") && strstr(t, ",143,") && strstr(t, "female-h27.5-w95-b95,3,pending,0,"),
                  "summary after the stop:\n%s", t);
    nb_free(t);
    ck_assert_int_eq(nb_test_sh("@/sweep --list " DIR "/list.json --out " DIR "/loc --jobs 2" OPTS), 0);
    check_sweep(DIR "/loc");
    check_resumed(DIR "/loc", "female-p50-s1", 1);           /* continued, not started again */
    check_resumed(DIR "/loc", "female-h27.5-w95-b95-s3", 0); /* it had not started */
    /* a finished sweep run again has nothing to do and says every run is done */
    ck_assert_int_eq(nb_test_sh("@/sweep --list " DIR "/list.json --out " DIR "/loc --jobs 2" OPTS), 0);
    check_sweep(DIR "/loc");
}
END_TEST

START_TEST(test_mpi_interrupted_and_resumed)
{
    char *t;
    int rc;
    setup_once();
    rc = nb_test_sh("(mpirun --oversubscribe -n 3 @/sweep --mpi --list " DIR "/list.json --out " DIR "/mpi" OPTS " & mp=$!; i=0; "
            "while [ \"$(cat " DIR "/mpi/female-p50-s1/stats.csv 2>/dev/null | wc -l)\" -lt 4 ] && [ $i -lt 1500 ]; do sleep 0.02; i=$((i+1)); done; "
            "for p in $(cat /proc/$mp/task/*/children 2>/dev/null); do "
            "  tr '\\0' '\\n' < /proc/$p/environ 2>/dev/null | grep -qx OMPI_COMM_WORLD_RANK=0 && kill -TERM $p; done; "
            "wait $mp; echo $? > " DIR "/mpi.rc) > " DIR "/mpi.out 2>&1");
    ck_assert_int_eq(rc, 0);
    t = nb_test_slurp(DIR "/mpi.rc");
    ck_assert_msg(atoi(t) == 143, "mpirun's exit status %s", t);
    nb_free(t);
    t = nb_test_slurp(DIR "/mpi/summary.csv");
    ck_assert_msg(strstr(t, "female-p50,1,stopped,") != NULL, "summary after the stop:\n%s", t);
    nb_free(t);
    ck_assert_int_eq(nb_test_sh("mpirun --oversubscribe -n 3 @/sweep --mpi --list " DIR "/list.json --out " DIR "/mpi" OPTS), 0);
    check_sweep(DIR "/mpi");
    check_resumed(DIR "/mpi", "female-p50-s1", 1);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("sweep");
    TCase *t = tcase_create("programs");
    SRunner *r;
    int failed, mpi;
    char cmd[1024];
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
    setenv("OMPI_MCA_btl_vader_single_copy_mechanism", "none", 0);
    snprintf(cmd, sizeof cmd, "command -v mpirun > /dev/null 2>&1 && ! %s/sweep --help | grep -q 'built without OpenMPI'", nb_test_bin());
    mpi = system(cmd) == 0;
    tcase_add_test(t, test_local_interrupted_and_resumed);
    if (mpi) tcase_add_test(t, test_mpi_interrupted_and_resumed);
    else printf("test_sweep: the MPI case SKIPPED: no mpirun, or sweep built without OpenMPI\n");
    tcase_set_timeout(t, 600);
    suite_add_tcase(s, t);
    r = srunner_create(s);
    srunner_set_fork_status(r, CK_NOFORK);   /* the direct runs are made once, shared by the tests */
    srunner_run_all(r, CK_NORMAL);
    failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed ? 1 : 0;
}
