/* A generation's trials in one call (nb_pop_run_trials): every individual of a population on one
 * body and one set of trial settings, on as many threads as asked. Each trial is independent of the
 * others and of the order they run in, so the results are the same bits on any number of threads. */
#include "neatbiped/trial.h"
#include "nb_internal.h"

#include <pthread.h>
#include <stdio.h>
#include <string.h>

#define MAX_THREADS 64

typedef struct {
    const nb_pop *pop;
    const nb_morph *morph;
    const nb_trial_config *cfg;
    double harness;
    int n, next;              /* next index to run (under lock) */
    pthread_mutex_t lock;
    nb_trial_result *res;
    nb_status err;            /* the first error, with its message */
    int err_at;
    char errmsg[512];
} job;

static void *worker(void *arg)
{
    job *j = (job *)arg;
    for (;;) {
        char msg[512] = "";
        nb_status s;
        int i;
        pthread_mutex_lock(&j->lock);
        i = j->err == NB_OK ? j->next++ : j->n;   /* after an error, no new trial starts */
        pthread_mutex_unlock(&j->lock);
        if (i >= j->n) break;
        s = nb_trial_run(nb_pop_genome(j->pop, i), j->morph, j->cfg, j->harness, &j->res[i], msg, sizeof msg);
        if (s != NB_OK) {
            pthread_mutex_lock(&j->lock);
            if (j->err == NB_OK || i < j->err_at) {
                j->err = s;
                j->err_at = i;
                snprintf(j->errmsg, sizeof j->errmsg, "%s", msg);
            }
            pthread_mutex_unlock(&j->lock);
        }
    }
    return NULL;
}

nb_status nb_pop_run_trials(const nb_pop *pop, const nb_morph *m, const nb_trial_config *cfg, double harness, int threads,
                            nb_trial_result *results, char *msg, size_t msg_size)
{
    pthread_t th[MAX_THREADS];
    int t, nt = threads < 1 ? 1 : (threads > MAX_THREADS ? MAX_THREADS : threads);
    job j;
    nb_status s;
    if (!pop || !m || !cfg || !results)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_pop_run_trials: pop, m, cfg or results is NULL");
    if ((s = nb_trial_config_validate(cfg, msg, msg_size)) != NB_OK)
        return s;
    memset(&j, 0, sizeof j);
    j.pop = pop;
    j.morph = m;
    j.cfg = cfg;
    j.harness = harness;
    j.n = nb_pop_size(pop);
    j.res = results;
    if (pthread_mutex_init(&j.lock, NULL) != 0)
        return nb_fail(msg, msg_size, NB_ERR_INTERNAL, "nb_pop_run_trials: cannot create a mutex");
    if (nt > j.n) nt = j.n > 0 ? j.n : 1;
    for (t = 1; t < nt; t++)
        if (pthread_create(&th[t], NULL, worker, &j) != 0) {   /* fewer threads, the same results */
            nt = t;
            break;
        }
    worker(&j);
    for (t = 1; t < nt; t++) pthread_join(th[t], NULL);
    pthread_mutex_destroy(&j.lock);
    if (j.err != NB_OK)
        return nb_fail(msg, msg_size, j.err, "nb_pop_run_trials: individual %d: %s", j.err_at, j.errmsg);
    return NB_OK;
}
