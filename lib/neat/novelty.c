/* Novelty search's archive, scores and blend (include/neatbiped/novelty.h). */
#include "neatbiped/novelty.h"
#include "nb_internal.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct nb_novelty {
    int dims, capacity;
    int size, head;   /* a ring: entry i (0 the oldest) is row (head + i) % capacity */
    double *rows;     /* capacity x dims */
};

nb_status nb_novelty_create(int dims, int capacity, nb_novelty **out, char *msg, size_t msg_size)
{
    nb_novelty *a;
    if (out) *out = NULL;
    if (!out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_create: out is NULL");
    if (dims < 1 || dims > NB_NOVELTY_MAX_DIMS)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_create: dims %d outside 1..%d", dims, NB_NOVELTY_MAX_DIMS);
    if (capacity < 0 || capacity > 1000000)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_create: capacity %d outside 0..1000000", capacity);
    if ((double)capacity * (double)dims > NB_NOVELTY_MAX_VALUES)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_create: capacity %d x dims %d = %.0f values, above %d",
                       capacity, dims, (double)capacity * (double)dims, NB_NOVELTY_MAX_VALUES);
    if (!(a = (nb_novelty *)calloc(1, sizeof *a)) ||
        (capacity > 0 && !(a->rows = (double *)malloc((size_t)capacity * (size_t)dims * sizeof(double))))) {
        free(a);
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_novelty_create: out of memory (%d x %d values)", capacity, dims);
    }
    a->dims = dims;
    a->capacity = capacity;
    *out = a;
    return NB_OK;
}

void nb_novelty_destroy(nb_novelty *a)
{
    if (!a) return;
    free(a->rows);
    free(a);
}

int nb_novelty_dims(const nb_novelty *a) { return a ? a->dims : 0; }
int nb_novelty_capacity(const nb_novelty *a) { return a ? a->capacity : 0; }
int nb_novelty_size(const nb_novelty *a) { return a ? a->size : 0; }

const double *nb_novelty_entry(const nb_novelty *a, int i)
{
    if (!a || i < 0 || i >= a->size) return NULL;
    return a->rows + (size_t)((a->head + i) % a->capacity) * (size_t)a->dims;
}

static double dist(const double *x, const double *y, int d)
{
    double s = 0.0;
    int j;
    for (j = 0; j < d; j++) {
        double e = x[j] - y[j];
        s += e * e;
    }
    return s;   /* squared: the root is taken of the k kept */
}

/* Keeps the k smallest of the values seen in best[0 .. *m) (unordered). */
static void keep(double *best, int *m, int k, double v)
{
    int i, w = 0;
    if (*m < k) { best[(*m)++] = v; return; }
    for (i = 1; i < k; i++) if (best[i] > best[w]) w = i;
    if (v < best[w]) best[w] = v;
}

nb_status nb_novelty_score(const nb_novelty *a, const double *behaviours, int n, int k, double *novelty, char *msg,
                           size_t msg_size)
{
    double best[NB_NOVELTY_MAX_K];
    size_t v;
    int i, j, d;
    if (!a || !behaviours || !novelty) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_score: NULL argument");
    if (n < 0 || k < 1 || k > NB_NOVELTY_MAX_K)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_score: n %d < 0 or k %d outside 1..%d", n, k, NB_NOVELTY_MAX_K);
    d = a->dims;
    for (v = 0; v < (size_t)n * (size_t)d; v++)
        if (!isfinite(behaviours[v]))
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_score: behaviour %d, value %d is not finite (%g)",
                           (int)(v / (size_t)d), (int)(v % (size_t)d), behaviours[v]);
    for (i = 0; i < n; i++) {
        const double *x = behaviours + (size_t)i * (size_t)d;
        double s = 0.0;
        int m = 0;
        for (j = 0; j < n; j++)
            if (j != i) keep(best, &m, k, dist(x, behaviours + (size_t)j * (size_t)d, d));
        for (j = 0; j < a->size; j++) keep(best, &m, k, dist(x, nb_novelty_entry(a, j), d));
        /* the roots in ascending order: the same sum whatever order the neighbours came in */
        for (j = 0; j < m; j++) {
            int b = j, q;
            for (q = j + 1; q < m; q++) if (best[q] < best[b]) b = q;
            if (b != j) { double t = best[j]; best[j] = best[b]; best[b] = t; }
            s += sqrt(best[j]);
        }
        novelty[i] = m > 0 ? s / m : 0.0;
    }
    return NB_OK;
}

static void push_row(nb_novelty *a, const double *x)
{
    double *row;
    if (a->capacity == 0) return;
    if (a->size < a->capacity) {
        row = a->rows + (size_t)((a->head + a->size) % a->capacity) * (size_t)a->dims;
        a->size++;
    } else {   /* full: the oldest's row takes the newest */
        row = a->rows + (size_t)a->head * (size_t)a->dims;
        a->head = (a->head + 1) % a->capacity;
    }
    memcpy(row, x, (size_t)a->dims * sizeof(double));
}

nb_status nb_novelty_add(nb_novelty *a, const double *behaviours, const double *novelty, int n, int count, char *msg,
                         size_t msg_size)
{
    int c, i;
    if (!a || (n > 0 && (!behaviours || !novelty)))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_add: NULL argument");
    if (n < 0 || count < 0 || count > n)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_add: count %d outside 0..n (n = %d)", count, n);
    for (i = 0; i < n; i++)
        if (!isfinite(novelty[i]))
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_add: novelty %d is not finite (%g)", i, novelty[i]);
    {   /* a non-finite behaviour would poison every later score */
        const size_t d = (size_t)a->dims, all = (size_t)n * d;
        size_t v;
        for (v = 0; v < all; v++)
            if (!isfinite(behaviours[v]))
                return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_add: behaviour %zu, value %zu is not finite (%g)",
                               v / d, v % d, behaviours[v]);
    }
    /* count passes, each taking the best of those ranked below the previous pick; the ranking:
     * more novel first, equal novelty the lower index first (no memory needed) */
    {
        int prev = -1;
        for (c = 0; c < count; c++) {
            int b = -1;
            for (i = 0; i < n; i++) {
                if (prev >= 0 && !(novelty[i] < novelty[prev] || (novelty[i] == novelty[prev] && i > prev))) continue;
                if (b < 0 || novelty[i] > novelty[b]) b = i;
            }
            push_row(a, behaviours + (size_t)b * (size_t)a->dims);
            prev = b;
        }
    }
    return NB_OK;
}

nb_status nb_novelty_blend(const double *fitness, const double *novelty, int n, double weight, double base, double *out,
                           char *msg, size_t msg_size)
{
    double fl = 0, fh = 0, nl = 0, nh = 0;
    int i;
    if (n > 0 && (!fitness || !novelty || !out)) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_blend: NULL argument");
    if (n < 0 || !(weight >= 0.0 && weight <= 1.0) || !(base >= 0.0) || !isfinite(base))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_blend: n %d, weight %g (0..1) or base %g (>= 0) out of range",
                       n, weight, base);
    for (i = 0; i < n; i++) {
        if (!isfinite(fitness[i]) || !isfinite(novelty[i]))
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_blend: individual %d: fitness %g or novelty %g is not finite",
                           i, fitness[i], novelty[i]);
        if (i == 0 || fitness[i] < fl) fl = fitness[i];
        if (i == 0 || fitness[i] > fh) fh = fitness[i];
        if (i == 0 || novelty[i] < nl) nl = novelty[i];
        if (i == 0 || novelty[i] > nh) nh = novelty[i];
    }
    for (i = 0; i < n; i++) {
        double f = fh > fl ? (fitness[i] - fl) / (fh - fl) : 0.0, v = nh > nl ? (novelty[i] - nl) / (nh - nl) : 0.0;
        out[i] = base + (1.0 - weight) * f + weight * v;
        if (!isfinite(out[i]))   /* a range too wide for a double (fitnesses near +-DBL_MAX) */
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_blend: individual %d: the blend of fitness %g "
                           "(range %g .. %g) and novelty %g is not finite", i, fitness[i], fl, fh, novelty[i]);
    }
    return NB_OK;
}

/* ------------------------------------------------------------------------------------- JSON */

nb_status nb_novelty_to_json(const nb_novelty *a, char **json, char *msg, size_t msg_size)
{
    cJSON *doc, *arr;
    int i, j, bad;
    if (json) *json = NULL;
    if (!a || !json) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_to_json: NULL argument");
    doc = cJSON_CreateObject();
    bad = !doc || nb__json_add_item(doc, "dims", nb__json_raw_double(a->dims)) ||
          nb__json_add_item(doc, "capacity", nb__json_raw_double(a->capacity)) || !(arr = cJSON_AddArrayToObject(doc, "archive"));
    for (i = 0; !bad && i < a->size; i++) {
        const double *x = nb_novelty_entry(a, i);
        cJSON *row = cJSON_CreateArray();
        if (!row || !cJSON_AddItemToArray(arr, row)) { cJSON_Delete(row); bad = 1; break; }
        for (j = 0; j < a->dims && !bad; j++) {
            cJSON *v = nb__json_raw_double(x[j]);
            if (!v || !cJSON_AddItemToArray(row, v)) { cJSON_Delete(v); bad = 1; }
        }
    }
    if (!bad) *json = nb__json_print(doc);
    cJSON_Delete(doc);
    if (!*json) return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_novelty_to_json: out of memory");
    return NB_OK;
}

nb_status nb__novelty_from_tree(const char *src, const cJSON *o, nb_novelty **out, char *msg, size_t msg_size)
{
    const cJSON *arr, *row, *v;
    double dims, cap;
    nb_novelty *a = NULL;
    double *x = NULL;
    nb_status s;
    int i = 0, j;
    *out = NULL;
    if (!cJSON_IsObject(o)) return nb__json_fail(src, "novelty", NB_ERR_SCHEMA, msg, msg_size, "must be an object");
    if ((s = nb__json_get_number(src, o, "novelty", "dims", 1, NB_NOVELTY_MAX_DIMS, 1, &dims, msg, msg_size)) != NB_OK ||
        (s = nb__json_get_number(src, o, "novelty", "capacity", 0, 1000000, 1, &cap, msg, msg_size)) != NB_OK)
        return s;
    arr = cJSON_GetObjectItemCaseSensitive(o, "archive");
    if (!cJSON_IsArray(arr))
        return nb__json_fail(src, "novelty", NB_ERR_SCHEMA, msg, msg_size, "missing field \"archive\" (an array of behaviours)");
    if (cJSON_GetArraySize(arr) > (int)cap)
        return nb__json_fail(src, "novelty", NB_ERR_SCHEMA, msg, msg_size, "field \"archive\" holds %d behaviours, above its "
                             "\"capacity\" %d", cJSON_GetArraySize(arr), (int)cap);
    if ((s = nb_novelty_create((int)dims, (int)cap, &a, msg, msg_size)) != NB_OK) return s;
    if (!(x = (double *)malloc((size_t)dims * sizeof(double)))) {
        nb_novelty_destroy(a);
        return nb__json_fail(src, "novelty", NB_ERR_NOMEM, msg, msg_size, "out of memory");
    }
    cJSON_ArrayForEach(row, arr) {
        if (!cJSON_IsArray(row) || cJSON_GetArraySize(row) != (int)dims) {
            s = nb__json_fail(src, "novelty", NB_ERR_SCHEMA, msg, msg_size, "archive[%d] must be an array of %d numbers (\"dims\")",
                              i, (int)dims);
            break;
        }
        j = 0;
        cJSON_ArrayForEach(v, row) {
            if (!cJSON_IsNumber(v) || !isfinite(v->valuedouble)) {
                char *txt = cJSON_PrintUnformatted(v);
                s = nb__json_fail(src, "novelty", NB_ERR_SCHEMA, msg, msg_size, "archive[%d][%d] = %.40s is not a finite number",
                                  i, j, txt ? txt : "?");
                cJSON_free(txt);
                break;
            }
            x[j++] = v->valuedouble;
        }
        if (s != NB_OK) break;
        push_row(a, x);
        i++;
    }
    free(x);
    if (s != NB_OK) { nb_novelty_destroy(a); return s; }
    *out = a;
    return NB_OK;
}

nb_status nb_novelty_from_json(const char *json, nb_novelty **out, char *msg, size_t msg_size)
{
    cJSON *doc = NULL;
    nb_status s;
    if (out) *out = NULL;
    if (!json || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_novelty_from_json: NULL argument");
    if ((s = nb__json_parse("novelty JSON", json, &doc, msg, msg_size)) != NB_OK) return s;
    s = nb__novelty_from_tree("novelty JSON", doc, out, msg, msg_size);
    cJSON_Delete(doc);
    return s;
}
