/* Significance of motifs: census of the real network and of num_random switched copies, in
 * parallel (pthreads); random network r always uses the RNG stream (seed, r + 1) and a fresh copy
 * of the real network, so the result does not depend on the thread count or the scheduling. */
#include "motif_internal.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define NB_MOTIF_MAX_THREADS 256
#define NB_MOTIF_MAX_RANDOM 100000000

struct nb_motif_result {
    nb_motif_config cfg;
    int             num_motifs, num_random;
    uint64_t       *real;  /* [num_motifs] */
    uint64_t       *rnd;   /* [num_random][num_motifs] */
    nb_motif_stat  *stats; /* [num_motifs] */
};

void nb_motif_config_default(nb_motif_config *cfg)
{
    if (!cfg) return;
    memset(cfg, 0, sizeof *cfg);
    cfg->size = 0;
    cfg->induced = 0;
    cfg->num_random = 1000;
    cfg->seed = 1;
    cfg->switches_per_edge = 100.0;
    cfg->null_model = NB_MOTIF_NULL_MUTUAL;
    cfg->num_threads = 0;
}

nb_status nb_motif_config_validate(const nb_motif_config *cfg, char *msg, size_t msg_size)
{
    if (!cfg) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "motif config is NULL");
    if (cfg->size != 0 && cfg->size != 3 && cfg->size != 4)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "motif config: size = %d (expected 3, 4 or 0 for both)",
                       cfg->size);
    if (cfg->induced != 0 && cfg->induced != 1)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "motif config: induced = %d (expected 0 or 1)", cfg->induced);
    if (cfg->num_random < 1 || cfg->num_random > NB_MOTIF_MAX_RANDOM)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "motif config: num_random = %d (expected 1..%d)",
                       cfg->num_random, NB_MOTIF_MAX_RANDOM);
    if (!(cfg->switches_per_edge >= 0.0 && cfg->switches_per_edge <= 1e6))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "motif config: switches_per_edge = %g (expected 0..1e6)",
                       cfg->switches_per_edge);
    if (cfg->null_model != NB_MOTIF_NULL_MUTUAL && cfg->null_model != NB_MOTIF_NULL_DEGREE)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "motif config: null_model = %d (expected %d mutual or %d degree)",
                       (int)cfg->null_model, (int)NB_MOTIF_NULL_MUTUAL, (int)NB_MOTIF_NULL_DEGREE);
    if (cfg->num_threads < 0 || cfg->num_threads > NB_MOTIF_MAX_THREADS)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "motif config: num_threads = %d (expected 0..%d, 0 = all cores)",
                       cfg->num_threads, NB_MOTIF_MAX_THREADS);
    return NB_OK;
}

static void seed_for(nb_rng *rng, const nb_motif_config *cfg, int index)
{
    nb_rng_seed(rng, cfg->seed, (uint64_t)index + 1u);
}

nb_status nb_digraph_randomize(const nb_digraph *g, const nb_motif_config *cfg, int index, nb_digraph **out,
                               long *accepted, char *msg, size_t msg_size)
{
    nb_motif_work w;
    nb_rng rng;
    nb_digraph *r;
    nb_status st;
    long acc;
    int i;
    if (!out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_digraph_randomize: out is NULL");
    *out = NULL;
    if (!g) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_digraph_randomize: graph is NULL");
    st = nb_motif_config_validate(cfg, msg, msg_size);
    if (st != NB_OK) return st;
    if (index < 0) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_digraph_randomize: index = %d < 0", index);
    if (nb_motif_work_init(&w, g, cfg->null_model) != NB_OK)
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_digraph_randomize: out of memory for %d nodes", g->n);
    seed_for(&rng, cfg, index);
    acc = nb_motif_work_switch(&w, cfg->null_model, nb_motif_attempts(g, cfg->switches_per_edge), &rng);
    st = nb_digraph_create(g->n, &r, msg, msg_size);
    for (i = 0; st == NB_OK && i < w.n_single; i++) st = nb_digraph_add_edge(r, w.s_src[i], w.s_dst[i], msg, msg_size);
    for (i = 0; st == NB_OK && i < w.n_mutual; i++) {
        st = nb_digraph_add_edge(r, w.m_a[i], w.m_b[i], msg, msg_size);
        if (st == NB_OK) st = nb_digraph_add_edge(r, w.m_b[i], w.m_a[i], msg, msg_size);
    }
    nb_motif_work_free(&w);
    if (st != NB_OK) {
        nb_digraph_destroy(r);
        return st;
    }
    if (accepted) *accepted = acc;
    *out = r;
    return NB_OK;
}

/* ---------------------------------------------------------------- results */

void nb_motif_result_destroy(nb_motif_result *r)
{
    if (!r) return;
    free(r->real);
    free(r->rnd);
    free(r->stats);
    free(r);
}

static nb_motif_result *result_alloc(const nb_motif_config *cfg)
{
    nb_motif_result *r = (nb_motif_result *)calloc(1, sizeof *r);
    if (!r) return NULL;
    r->cfg = *cfg;
    r->num_motifs = nb_motif_num_motifs(cfg->size);
    r->num_random = cfg->num_random;
    r->real = (uint64_t *)calloc((size_t)r->num_motifs, sizeof(uint64_t));
    r->rnd = (uint64_t *)calloc((size_t)r->num_motifs * (size_t)r->num_random, sizeof(uint64_t));
    r->stats = (nb_motif_stat *)calloc((size_t)r->num_motifs, sizeof(nb_motif_stat));
    if (!r->real || !r->rnd || !r->stats) {
        nb_motif_result_destroy(r);
        return NULL;
    }
    return r;
}

static void result_stats(nb_motif_result *r)
{
    const int M = r->num_motifs, N = r->num_random;
    int i, k;
    for (i = 0; i < M; i++) {
        nb_motif_stat *s = &r->stats[i];
        double real = (double)r->real[i], sum = 0.0, ss = 0.0;
        long ge = 0;
        if (r->cfg.size == 0) {
            s->size = i < NB_MOTIF_NUM_CLASSES3 ? 3 : 4;
            s->id = i < NB_MOTIF_NUM_CLASSES3 ? i : i - NB_MOTIF_NUM_CLASSES3;
        } else {
            s->size = r->cfg.size;
            s->id = i;
        }
        for (k = 0; k < N; k++) {
            uint64_t c = r->rnd[(size_t)k * M + i];
            sum += (double)c;
            if (c >= r->real[i]) ge++;
        }
        s->real = real;
        s->mean = sum / N;
        for (k = 0; k < N; k++) {
            double d = (double)r->rnd[(size_t)k * M + i] - s->mean;
            ss += d * d;
        }
        s->sd = N > 1 ? sqrt(ss / (N - 1)) : 0.0;
        if (s->sd > 0.0) s->z = (real - s->mean) / s->sd;
        else s->z = real == s->mean ? 0.0 : (real > s->mean ? HUGE_VAL : -HUGE_VAL);
        s->p = (double)ge / N;
    }
}

int nb_motif_result_num_motifs(const nb_motif_result *r) { return r ? r->num_motifs : 0; }
int nb_motif_result_num_random(const nb_motif_result *r) { return r ? r->num_random : 0; }
const uint64_t *nb_motif_result_real_counts(const nb_motif_result *r) { return r ? r->real : NULL; }
const uint64_t *nb_motif_result_random_counts(const nb_motif_result *r) { return r ? r->rnd : NULL; }
const nb_motif_config *nb_motif_result_config(const nb_motif_result *r) { return r ? &r->cfg : NULL; }

nb_status nb_motif_result_get(const nb_motif_result *r, int i, nb_motif_stat *out, char *msg, size_t msg_size)
{
    if (!r || !out || i < 0 || i >= r->num_motifs) return (!r || !out) ? nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_result_get: r or out is NULL")
                     : nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_result_get: index %d outside [0, %d)", i, r->num_motifs);
    *out = r->stats[i];
    return NB_OK;
}

/* ---------------------------------------------------------------- parallel analysis */

typedef struct job {
    const nb_motif_work   *real;
    const nb_motif_config *cfg;
    long                   attempts;
    nb_motif_result       *res;
    pthread_mutex_t        lock;
    int                    next;
} job;

typedef struct worker {
    job          *j;
    nb_motif_work w;
    pthread_t     thread;
    int           started;
} worker;

static void *worker_main(void *arg)
{
    worker *wk = (worker *)arg;
    job *j = wk->j;
    const int M = j->res->num_motifs;
    for (;;) {
        int r;
        nb_rng rng;
        pthread_mutex_lock(&j->lock);
        r = j->next++;
        pthread_mutex_unlock(&j->lock);
        if (r >= j->cfg->num_random) break;
        nb_motif_work_copy(&wk->w, j->real);
        seed_for(&rng, j->cfg, r);
        nb_motif_work_switch(&wk->w, j->cfg->null_model, j->attempts, &rng);
        nb_motif_work_census(&wk->w, j->cfg->size, j->cfg->induced, j->res->rnd + (size_t)r * M);
    }
    return NULL;
}

static int online_cores(void)
{
#if defined(_SC_NPROCESSORS_ONLN)
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    if (n >= 1) return n > NB_MOTIF_MAX_THREADS ? NB_MOTIF_MAX_THREADS : (int)n;
#endif
    return 1;
}

nb_status nb_motif_analyze(const nb_digraph *g, const nb_motif_config *cfg, nb_motif_result **out, char *msg,
                           size_t msg_size)
{
    nb_motif_result *res;
    nb_motif_work real;
    worker *workers;
    job j;
    nb_status st;
    int T, t;
    if (!out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_analyze: out is NULL");
    *out = NULL;
    if (!g) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_analyze: graph is NULL");
    st = nb_motif_config_validate(cfg, msg, msg_size);
    if (st != NB_OK) return st;
    T = cfg->num_threads ? cfg->num_threads : online_cores();
    if (T > cfg->num_random) T = cfg->num_random;
    res = result_alloc(cfg);
    if (!res) return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_motif_analyze: out of memory for %d random networks",
                             cfg->num_random);
    if (nb_motif_work_init(&real, g, cfg->null_model) != NB_OK) {
        nb_motif_result_destroy(res);
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_motif_analyze: out of memory for %d nodes", g->n);
    }
    workers = (worker *)calloc((size_t)T, sizeof(worker));
    if (!workers) {
        nb_motif_work_free(&real);
        nb_motif_result_destroy(res);
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_motif_analyze: out of memory for %d threads", T);
    }
    for (t = 0; t < T; t++) {
        if (nb_motif_work_init(&workers[t].w, g, cfg->null_model) != NB_OK) {
            int u;
            for (u = 0; u < t; u++) nb_motif_work_free(&workers[u].w);
            free(workers);
            nb_motif_work_free(&real);
            nb_motif_result_destroy(res);
            return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_motif_analyze: out of memory for %d thread buffers", T);
        }
        workers[t].j = &j;
    }
    nb_motif_work_census(&real, cfg->size, cfg->induced, res->real);
    j.real = &real;
    j.cfg = &res->cfg;
    j.attempts = nb_motif_attempts(g, cfg->switches_per_edge);
    j.res = res;
    j.next = 0;
    if (pthread_mutex_init(&j.lock, NULL) == 0) {
        /* the calling thread is worker 0; a thread that cannot be started leaves its share to the others */
        for (t = 1; t < T; t++)
            workers[t].started = pthread_create(&workers[t].thread, NULL, worker_main, &workers[t]) == 0;
        worker_main(&workers[0]);
        for (t = 1; t < T; t++)
            if (workers[t].started) pthread_join(workers[t].thread, NULL);
        pthread_mutex_destroy(&j.lock);
    }
    if (j.next == 0) {
        /* pthread_mutex_init failed: the same loop on the calling thread, without a lock */
        int r;
        for (r = 0; r < cfg->num_random; r++) {
            nb_rng rng;
            nb_motif_work_copy(&workers[0].w, &real);
            seed_for(&rng, cfg, r);
            nb_motif_work_switch(&workers[0].w, cfg->null_model, j.attempts, &rng);
            nb_motif_work_census(&workers[0].w, cfg->size, cfg->induced, res->rnd + (size_t)r * res->num_motifs);
        }
    }
    for (t = 0; t < T; t++) nb_motif_work_free(&workers[t].w);
    free(workers);
    nb_motif_work_free(&real);
    result_stats(res);
    *out = res;
    return NB_OK;
}

nb_status nb_motif_pool(const nb_motif_result *const *results, int n, nb_motif_result **out, char *msg,
                        size_t msg_size)
{
    nb_motif_result *p;
    const nb_motif_config *c0;
    int i;
    size_t k, M, N;
    if (!out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_pool: out is NULL");
    *out = NULL;
    if (!results || n < 1) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_pool: n = %d results", n);
    for (i = 0; i < n; i++)
        if (!results[i]) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_pool: result %d is NULL", i);
    c0 = &results[0]->cfg;
    for (i = 1; i < n; i++) {
        const nb_motif_config *c = &results[i]->cfg;
        if (c->size != c0->size || c->induced != c0->induced || c->num_random != c0->num_random)
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                           "nb_motif_pool: result %d has size %d, induced %d, num_random %d; result 0 has %d, %d, %d",
                           i, c->size, c->induced, c->num_random, c0->size, c0->induced, c0->num_random);
    }
    p = result_alloc(c0);
    if (!p) return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_motif_pool: out of memory");
    M = (size_t)p->num_motifs;
    N = (size_t)p->num_random;
    for (i = 0; i < n; i++) {
        for (k = 0; k < M; k++) p->real[k] += results[i]->real[k];
        for (k = 0; k < M * N; k++) p->rnd[k] += results[i]->rnd[k];
    }
    result_stats(p);
    *out = p;
    return NB_OK;
}
