/* Gait metrics of a replay (include/neatbiped/gait.h has the definitions). */
#include "neatbiped/gait.h"
#include "nb_internal.h"

#include <cjson/cJSON.h>
#include <stdio.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const kAnkleName[NB_BIPED_ANKLE_TARGETS] = {"ankle_r_sagittal", "ankle_r_coronal", "ankle_l_sagittal",
                                                               "ankle_l_coronal"};

typedef struct sample {
    double t, cx, cy, yaw, work;
    double fx[2], fz[2], knee[2];
    double u[NB_CTRL_COUNT];
    double ua[NB_BIPED_ANKLE_TARGETS];   /* the ankle targets (nb_gait_add_ankles), 0.5 otherwise */
    unsigned char contact[2];
} sample;

struct nb_gait {
    int cap, n;
    int ankles;        /* 1: nb_gait_add_ankles gave some sample's ankle targets */
    int last_ok;       /* 1: the last nb_gait_add recorded its sample (nb_gait_add_ankles may complete it) */
    double mass;       /* of the body of the first sample */
    sample *s;
    double *scratch;   /* cap doubles: percentiles and medians */
};

nb_status nb_gait_create(int capacity, nb_gait **out, char *msg, size_t msg_size)
{
    nb_gait *g;
    if (!out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "gait: out is NULL");
    *out = NULL;
    if (capacity < 1 || capacity > 10000000)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "gait: capacity %d is out of range [1, 10000000]", capacity);
    g = (nb_gait *)calloc(1, sizeof *g);
    if (g) g->s = (sample *)malloc((size_t)capacity * sizeof *g->s);
    if (g && g->s) g->scratch = (double *)malloc((size_t)capacity * sizeof *g->scratch);
    if (!g || !g->s || !g->scratch) {
        nb_gait_destroy(g);
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "gait: out of memory for %d samples", capacity);
    }
    g->cap = capacity;
    *out = g;
    return NB_OK;
}

void nb_gait_destroy(nb_gait *g)
{
    if (!g) return;
    free(g->s);
    free(g->scratch);
    free(g);
}

void nb_gait_clear(nb_gait *g)
{
    if (g) { g->n = 0; g->ankles = 0; g->last_ok = 0; }
}

int nb_gait_samples(const nb_gait *g) { return g ? g->n : 0; }

static double yaw_of(const double q[4])
{
    /* q = (x, y, z, w): rotation about z of the body's x axis */
    return atan2(2.0 * (q[3] * q[2] + q[0] * q[1]), 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]));
}

nb_status nb_gait_add(nb_gait *g, const nb_biped *b, const double targets01[NB_CTRL_COUNT], char *msg, size_t msg_size)
{
    nb_body_spec sp;
    sample *x;
    double p[3], q[4], a[NB_DOF_COUNT];
    int c[2], i;
    if (g) g->last_ok = 0;
    if (!g || !b || !targets01) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_gait_add: g, b or targets01 is NULL");
    for (i = 0; i < NB_CTRL_COUNT; i++)
        if (!isfinite(targets01[i])) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_gait_add: target %d is not finite", i);
    if (g->n >= g->cap) return nb_fail(msg, msg_size, NB_ERR_BUFFER, "nb_gait_add: the recorder is full (%d ticks)", g->cap);
    if (nb_biped_spec(b, &sp, msg, msg_size) != NB_OK) return NB_ERR_INVALID_ARG;
    if (g->n == 0) g->mass = sp.total_mass;
    else if (sp.total_mass != g->mass)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_gait_add: a body of %g kg, the recorder began with %g kg", sp.total_mass, g->mass);
    x = &g->s[g->n];
    x->t = nb_biped_time(b);
    nb_biped_com(b, p, NULL, NULL, 0);
    x->cx = p[0];
    x->cy = p[1];
    nb_biped_segment_pose(b, NB_SEG_WAIST, p, q, NULL, 0);
    x->yaw = yaw_of(q);
    x->work = nb_biped_work(b);
    nb_biped_segment_pose(b, NB_SEG_FOOT_R, p, q, NULL, 0);
    x->fx[0] = p[0];
    x->fz[0] = p[2];
    nb_biped_segment_pose(b, NB_SEG_FOOT_L, p, q, NULL, 0);
    x->fx[1] = p[0];
    x->fz[1] = p[2];
    nb_biped_joint_angles(b, a, NULL, 0);
    x->knee[0] = a[NB_DOF_KNEE_R];
    x->knee[1] = a[NB_DOF_KNEE_L];
    nb_biped_contacts(b, c, NULL, 0);
    x->contact[0] = (unsigned char)(c[0] != 0);
    x->contact[1] = (unsigned char)(c[1] != 0);
    memcpy(x->u, targets01, sizeof x->u);
    for (i = 0; i < NB_BIPED_ANKLE_TARGETS; i++) x->ua[i] = 0.5;
    g->n++;
    g->last_ok = 1;
    return NB_OK;
}

nb_status nb_gait_add_ankles(nb_gait *g, const double ankle01[NB_BIPED_ANKLE_TARGETS], char *msg, size_t msg_size)
{
    int i;
    if (!g || !ankle01) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_gait_add_ankles: g or ankle01 is NULL");
    if (g->n == 0 || !g->last_ok)
        return nb_fail(msg, msg_size, NB_ERR_STATE, "nb_gait_add_ankles: no sample to complete (the last nb_gait_add %s)",
                       g->n == 0 ? "has not been called" : "failed");
    for (i = 0; i < NB_BIPED_ANKLE_TARGETS; i++)
        if (!isfinite(ankle01[i]))
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_gait_add_ankles: ankle target %d (%s) is %g, not finite", i,
                           kAnkleName[i], ankle01[i]);
    memcpy(g->s[g->n - 1].ua, ankle01, sizeof g->s[g->n - 1].ua);
    g->ankles = 1;
    return NB_OK;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* Sorts v[0..n-1] in place; the median (NaN for n = 0). */
static double median(double *v, int n)
{
    if (n <= 0) return NAN;
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* The p-quantile (0..1) by linear interpolation between order statistics; sorts v. */
static double quantile(double *v, int n, double p)
{
    double h;
    int lo;
    if (n <= 0) return NAN;
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    h = p * (n - 1);
    lo = (int)floor(h);
    if (lo >= n - 1) return v[n - 1];
    return v[lo] + (h - lo) * (v[lo + 1] - v[lo]);
}

nb_status nb_gait_metrics_get(const nb_gait *g, nb_gait_metrics *m, char *msg, size_t msg_size)
{
    const sample *s;
    double *w;
    int n, k, side, i, nw;
    if (!g || !m) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "gait: NULL argument");
    n = g->n;
    if (n < 3) return nb_fail(msg, msg_size, NB_ERR_STATE, "gait: %d samples recorded, at least 3 needed", n);
    s = g->s;
    w = g->scratch;
    memset(m, 0, sizeof *m);
    m->samples = n;
    m->duration_s = s[n - 1].t - s[0].t;
    m->distance_m = s[n - 1].cx - s[0].cx;
    m->speed_m_s = m->duration_s > 0 ? m->distance_m / m->duration_s : NAN;
    m->lateral_drift_m = s[n - 1].cy - s[0].cy;
    m->heading_rad = remainder(s[n - 1].yaw - s[0].yaw, 2 * 3.14159265358979323846);
    m->work_j = s[n - 1].work - s[0].work;
    m->cost_of_transport = m->distance_m > 0 ? m->work_j / (g->mass * 9.81 * m->distance_m) : NAN;

    /* strikes and strides; stride times and lengths of both feet pooled in w */
    nw = 0;
    for (side = 0; side < 2; side++) {
        int prev = 1, last = -1, air = 0;
        double moved = 0, on_ground = 0;
        for (k = 0; k < n; k++) {
            int c = s[k].contact[side];
            if (!c) air++;
            if (k > 0) {
                double dx = fabs(s[k].fx[side] - s[k - 1].fx[side]);
                moved += dx;
                if (c && s[k - 1].contact[side]) on_ground += dx;
            }
            if (c && !prev) {
                m->strikes[side]++;
                if (last >= 0) w[nw++] = s[k].t - s[last].t;
                last = k;
            }
            prev = c;
        }
        m->air_fraction[side] = (double)air / n;
        m->ground_travel[side] = moved > 0 ? on_ground / moved : NAN;
    }
    m->cadence_per_min = m->duration_s > 0 ? 60.0 * (m->strikes[0] + m->strikes[1]) / m->duration_s : NAN;
    m->stride_time_s = median(w, nw);
    nw = 0;
    for (side = 0; side < 2; side++) {
        int prev = 1, last = -1;
        for (k = 0; k < n; k++) {
            int c = s[k].contact[side];
            if (c && !prev) {
                if (last >= 0) w[nw++] = s[k].fx[side] - s[last].fx[side];
                last = k;
            }
            prev = c;
        }
    }
    m->stride_length_m = median(w, nw);
    /* per-stride peak knee flexion, per leg */
    for (side = 0; side < 2; side++) {
        int prev = 1, last = -1;
        double peak = 0;
        nw = 0;
        for (k = 0; k < n; k++) {
            int c = s[k].contact[side];
            if (c && !prev) {
                if (last >= 0) w[nw++] = peak;
                last = k;
                peak = s[k].knee[side];
            }
            if (last >= 0 && s[k].knee[side] > peak) peak = s[k].knee[side];
            prev = c;
        }
        m->knee_peak_rad[side] = median(w, nw);
    }
    /* foot lift */
    for (side = 0; side < 2; side++) {
        for (k = 0; k < n; k++) w[k] = s[k].fz[side] - s[0].fz[side];
        m->foot_lift_m[side] = quantile(w, n, 0.9);
    }
    /* double support */
    {
        int both = 0;
        for (k = 0; k < n; k++) both += s[k].contact[0] && s[k].contact[1];
        m->double_support = (double)both / n;
    }
    /* period-2 reversals */
    m->reversal_rate_max = 0;
    for (i = 0; i < NB_CTRL_COUNT; i++) {
        int count = 0;
        for (k = 1; k + 1 < n; k++) {
            double d0 = s[k].u[i] - s[k - 1].u[i], d1 = s[k + 1].u[i] - s[k].u[i];
            if (fabs(d0) > 0.3 && d0 * d1 < 0) count++;
        }
        m->reversal_rate[i] = (double)count / n;
        if (m->reversal_rate[i] > m->reversal_rate_max) m->reversal_rate_max = m->reversal_rate[i];
    }
    m->ankles = g->ankles;
    for (i = 0; i < NB_BIPED_ANKLE_TARGETS; i++) {   /* the same count on the ankle targets, when recorded */
        int count = 0;
        if (!g->ankles) { m->ankle_reversal_rate[i] = NAN; continue; }
        for (k = 1; k + 1 < n; k++) {
            double d0 = s[k].ua[i] - s[k - 1].ua[i], d1 = s[k + 1].ua[i] - s[k].ua[i];
            if (fabs(d0) > 0.3 && d0 * d1 < 0) count++;
        }
        m->ankle_reversal_rate[i] = (double)count / n;
        if (m->ankle_reversal_rate[i] > m->reversal_rate_max) m->reversal_rate_max = m->ankle_reversal_rate[i];
    }
    return NB_OK;
}

/* ------------------------------------------------------------------ JSON */

static const char *const kCtrlName[NB_CTRL_COUNT] = {"spine_transverse", "hip_r_coronal", "hip_r_sagittal", "knee_r",
                                                     "hip_l_coronal", "hip_l_sagittal", "knee_l"};

/* v rounded to 4 significant digits as a JSON number, or null for NaN / infinity. */
static cJSON *fig(double v)
{
    char buf[32];
    if (!isfinite(v)) return cJSON_CreateNull();
    snprintf(buf, sizeof buf, "%.4g", v);
    return cJSON_CreateRaw(buf);
}

#define add nb__json_add_item

static int add_pair(cJSON *o, const char *name, double a, double b)
{
    cJSON *arr = cJSON_CreateArray(), *x = fig(a), *y = fig(b);
    if (!arr || !x || !y || !cJSON_AddItemToArray(arr, x) || (x = NULL, !cJSON_AddItemToArray(arr, y))) {
        cJSON_Delete(arr); cJSON_Delete(x); cJSON_Delete(y);
        return -1;
    }
    return add(o, name, arr);
}

nb_status nb_gait_metrics_to_json(const nb_gait_metrics *m, char **json, char *msg, size_t msg_size)
{
    cJSON *o, *rv;
    int bad, i;
    if (json) *json = NULL;
    if (!m || !json) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "gait metrics to JSON: NULL argument");
    o = cJSON_CreateObject();
    rv = cJSON_CreateObject();
    bad = !o || !rv;
    bad = bad || add(o, "samples", cJSON_CreateNumber(m->samples)) || add(o, "duration_s", fig(m->duration_s)) ||
          add(o, "distance_m", fig(m->distance_m)) || add(o, "speed_m_s", fig(m->speed_m_s)) ||
          add(o, "lateral_drift_m", fig(m->lateral_drift_m)) || add(o, "heading_rad", fig(m->heading_rad)) ||
          add_pair(o, "strikes", m->strikes[0], m->strikes[1]) || add(o, "cadence_per_min", fig(m->cadence_per_min)) ||
          add(o, "stride_time_s", fig(m->stride_time_s)) || add(o, "stride_length_m", fig(m->stride_length_m)) ||
          add_pair(o, "knee_peak_rad", m->knee_peak_rad[0], m->knee_peak_rad[1]) ||
          add_pair(o, "foot_lift_m", m->foot_lift_m[0], m->foot_lift_m[1]) ||
          add_pair(o, "air_fraction", m->air_fraction[0], m->air_fraction[1]) ||
          add_pair(o, "ground_travel", m->ground_travel[0], m->ground_travel[1]) ||
          add(o, "double_support", fig(m->double_support));
    for (i = 0; !bad && i < NB_CTRL_COUNT; i++) bad = add(rv, kCtrlName[i], fig(m->reversal_rate[i]));
    for (i = 0; !bad && m->ankles && i < NB_BIPED_ANKLE_TARGETS; i++) bad = add(rv, kAnkleName[i], fig(m->ankle_reversal_rate[i]));
    if (!bad) { bad = add(o, "reversal_rate", rv); rv = NULL; }
    bad = bad || add(o, "reversal_rate_max", fig(m->reversal_rate_max)) || add(o, "work_j", fig(m->work_j)) ||
          add(o, "cost_of_transport", fig(m->cost_of_transport));
    if (!bad) *json = nb__json_print(o);
    cJSON_Delete(rv);
    cJSON_Delete(o);
    if (!*json) return nb_fail(msg, msg_size, NB_ERR_NOMEM, "gait metrics to JSON: out of memory");
    return NB_OK;
}
