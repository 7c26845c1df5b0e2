/* Morphologies and the body they give: parses data/morphology/anthropometry.json (compiled into the
 * library), reads percentiles by normal-quantile interpolation, and derives segment sizes, masses,
 * inertias, joint ranges and torque limits (Table I, Table II, Anderson et al. 2007). */
#include "neatbiped/biped.h"
#include "nb_internal.h"

#include <cjson/cJSON.h>
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NB_G 9.81

static const char *const dof_names[NB_DOF_COUNT] = {
    "spine_transverse", "spine_coronal", "spine_sagittal",
    "hip_r_coronal", "hip_r_sagittal", "knee_r",
    "ankle_r_transverse", "ankle_r_coronal", "ankle_r_sagittal",
    "hip_l_coronal", "hip_l_sagittal", "knee_l",
    "ankle_l_transverse", "ankle_l_coronal", "ankle_l_sagittal"};
/* The row of the data file's "ranges" / "torque_c1" tables that each DoF reads. */
static const char *const dof_rows[NB_DOF_COUNT] = {
    "spine_transverse", "spine_coronal", "spine_sagittal",
    "hip_coronal", "hip_sagittal", "knee",
    "ankle_transverse", "ankle_coronal", "ankle_sagittal",
    "hip_coronal", "hip_sagittal", "knee",
    "ankle_transverse", "ankle_coronal", "ankle_sagittal"};
static const char *const seg_names[NB_SEG_COUNT] = {
    "trunk", "waist", "thigh_r", "shank_r", "foot_r", "thigh_l", "shank_l", "foot_l"};
static const char *const seg_rows[NB_SEG_COUNT] = {
    "trunk", "waist", "thigh", "shank", "foot", "thigh", "shank", "foot"};

const char *nb_dof_name(nb_dof d)
{
    return ((int)d >= 0 && d < NB_DOF_COUNT) ? dof_names[d] : "?";
}

const char *nb_segment_name(nb_segment s)
{
    return ((int)s >= 0 && s < NB_SEG_COUNT) ? seg_names[s] : "?";
}

/* ---- the data file ------------------------------------------------------------------------ */

static nb_status load_table(cJSON **out, char *msg, size_t msg_size)
{
    size_t len = 0;
    const char *text = nb_embedded_find("anthropometry.json", &len);
    cJSON *root;
    if (!text)
        return nb_fail(msg, msg_size, NB_ERR_INTERNAL, "anthropometry.json is not compiled into the library");
    root = cJSON_ParseWithLength(text, len);
    if (!root)
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "anthropometry.json: could not be parsed (out of memory?)");
    *out = root;
    return NB_OK;
}

static const cJSON *get(const cJSON *o, const char *key)
{
    return o ? cJSON_GetObjectItemCaseSensitive(o, key) : NULL;
}

/* Member key of o (NULL: missing) as a finite number, on lib/common's toolkit. */
static nb_status get_num(const cJSON *o, const char *key, const char *where, double *v, char *msg, size_t msg_size)
{
    nb__jctx c = nb__jctx_make("anthropometry.json", msg, msg_size);
    return nb__jnumber(&c, o, where, key, v);
}

static const char *sex_key(nb_sex s)
{
    return s == NB_SEX_MALE ? "male" : "female";
}

/* Standard normal quantile by bisection on erfc (deterministic, ~1e-15). */
static double normal_quantile(double p)
{
    double lo = -10.0, hi = 10.0;
    int i;
    for (i = 0; i < 100; i++) {
        double mid = 0.5 * (lo + hi);
        if (0.5 * erfc(-mid / sqrt(2.0)) < p) lo = mid; else hi = mid;
    }
    return 0.5 * (lo + hi);
}

/* Value of a {p5, p50, p95} row at percentile p (5 <= p <= 95). */
static nb_status row_at(const cJSON *row, const char *where, double p, double *v, char *msg, size_t msg_size)
{
    double p5, p50, p95, z, z95 = normal_quantile(0.95);
    nb_status st;
    if ((st = get_num(row, "p5", where, &p5, msg, msg_size)) != NB_OK) return st;
    if ((st = get_num(row, "p50", where, &p50, msg, msg_size)) != NB_OK) return st;
    if ((st = get_num(row, "p95", where, &p95, msg, msg_size)) != NB_OK) return st;
    if (p == 50.0) { *v = p50; return NB_OK; }
    if (p == 5.0) { *v = p5; return NB_OK; }
    if (p == 95.0) { *v = p95; return NB_OK; }
    z = normal_quantile(p / 100.0);
    *v = z < 0 ? p50 + (p50 - p5) * (z / z95) : p50 + (p95 - p50) * (z / z95);
    return NB_OK;
}

static nb_status check_sex(nb_sex sex, char *msg, size_t msg_size)
{
    if (sex != NB_SEX_MALE && sex != NB_SEX_FEMALE)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "sex: %d is neither NB_SEX_FEMALE nor NB_SEX_MALE", (int)sex);
    return NB_OK;
}

static nb_status check_percentile(const char *what, double p, char *msg, size_t msg_size)
{
    if (!isfinite(p) || p < 5.0 || p > 95.0)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "%s percentile %g is outside [5, 95]", what, p);
    return NB_OK;
}

nb_status nb_morph_from_percentiles(nb_sex sex, double p_height, double p_weight, double p_breadth,
                                    nb_morph *out, char *msg, size_t msg_size)
{
    cJSON *root = NULL;
    const cJSON *sw, *br;
    double h, w, b;
    nb_status st;
    char where[64];
    if (!out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "out is NULL");
    if ((st = check_sex(sex, msg, msg_size)) != NB_OK) return st;
    if ((st = check_percentile("height", p_height, msg, msg_size)) != NB_OK) return st;
    if ((st = check_percentile("weight", p_weight, msg, msg_size)) != NB_OK) return st;
    if ((st = check_percentile("breadth", p_breadth, msg, msg_size)) != NB_OK) return st;
    if ((st = load_table(&root, msg, msg_size)) != NB_OK) return st;
    sw = get(get(root, "stature_weight"), sex_key(sex));
    br = get(get(root, "breadth"), sex_key(sex));
    snprintf(where, sizeof where, "stature_weight.%s.stature_mm", sex_key(sex));
    st = row_at(get(sw, "stature_mm"), where, p_height, &h, msg, msg_size);
    if (st == NB_OK) {
        snprintf(where, sizeof where, "stature_weight.%s.weight_kg", sex_key(sex));
        st = row_at(get(sw, "weight_kg"), where, p_weight, &w, msg, msg_size);
    }
    if (st == NB_OK) {
        snprintf(where, sizeof where, "breadth.%s.bicristal_mm", sex_key(sex));
        st = row_at(get(br, "bicristal_mm"), where, p_breadth, &b, msg, msg_size);
    }
    cJSON_Delete(root);
    if (st != NB_OK) return st;
    memset(out, 0, sizeof *out);
    out->sex = sex;
    out->height_m = h / 1000.0;
    out->mass_kg = w;
    out->breadth_m = b / 1000.0;
    {
        nb_c_numeric cn; /* the name reads back in any locale: "male-p12.5" */
        nb_c_numeric_enter(&cn);
        if (p_height == p_weight && p_weight == p_breadth)
            snprintf(out->name, sizeof out->name, "%s-p%g", sex_key(sex), p_height);
        else
            snprintf(out->name, sizeof out->name, "%s-h%g-w%g-b%g", sex_key(sex), p_height, p_weight, p_breadth);
        nb_c_numeric_leave(&cn);
    }
    return NB_OK;
}

/* Parses a percentile at *s: digits, optionally '.' and more digits ("50", "12.5"; no sign,
 * exponent or hex, which strtod alone would take); advances *s. */
static int parse_pct(const char **s, double *p)
{
    char buf[32], *end;
    size_t n = 0;
    nb_c_numeric cn; /* '.' is the decimal point whatever the host's locale */
    while (isdigit((unsigned char)(*s)[n])) n++;
    if (n == 0) return 0;
    if ((*s)[n] == '.') {
        if (!isdigit((unsigned char)(*s)[n + 1])) return 0;
        n++;
        while (isdigit((unsigned char)(*s)[n])) n++;
    }
    if (n >= sizeof buf) return 0;
    memcpy(buf, *s, n);
    buf[n] = '\0';
    nb_c_numeric_enter(&cn);
    *p = strtod(buf, &end);
    nb_c_numeric_leave(&cn);
    *s += n;
    return 1;
}

nb_status nb_morph_from_name(const char *name, nb_morph *out, char *msg, size_t msg_size)
{
    nb_morph tmp;
    nb_sex sex;
    const char *s;
    double ph, pw, pb;
    nb_status st;
    if (!name) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "morphology name is NULL");
    if (!out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "out is NULL");
    if (strncmp(name, "male-", 5) == 0) { sex = NB_SEX_MALE; s = name + 5; }
    else if (strncmp(name, "female-", 7) == 0) { sex = NB_SEX_FEMALE; s = name + 7; }
    else
        return nb_fail(msg, msg_size, NB_ERR_NOT_FOUND,
                       "unknown morphology '%.80s' (expected e.g. 'female-p50', 'male-p95', 'male-h5-w95-b95')", name);
    if (s[0] == 'p') {
        s++;
        if (!parse_pct(&s, &ph) || *s) goto bad;
        pw = pb = ph;
    } else if (s[0] == 'h') {
        s++;
        if (!parse_pct(&s, &ph) || strncmp(s, "-w", 2) != 0) goto bad;
        s += 2;
        if (!parse_pct(&s, &pw) || strncmp(s, "-b", 2) != 0) goto bad;
        s += 2;
        if (!parse_pct(&s, &pb) || *s) goto bad;
    } else {
        goto bad;
    }
    st = nb_morph_from_percentiles(sex, ph, pw, pb, &tmp, msg, msg_size);
    if (st == NB_ERR_INVALID_ARG) {
        char inner[160];
        snprintf(inner, sizeof inner, "%s", msg && msg_size ? msg : "percentile out of range");
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "morphology '%.60s': %s", name, inner);
    }
    if (st == NB_OK) {
        /* one body, one name, the one nb_morph_from_percentiles gives: "male-p05", "male-p50.0" or
         * "male-h50-w50-b50" name the body "male-p5", "male-p50" and "male-p50" name. A name keeps
         * 6 significant digits (%g): a percentile with more would name another body. */
        const double pct[3] = {ph, pw, pb};
        int k;
        for (k = 0; k < 3; k++) {
            char buf[32], *end;
            double back;
            nb_c_numeric cn;
            nb_c_numeric_enter(&cn);
            snprintf(buf, sizeof buf, "%g", pct[k]);
            back = strtod(buf, &end);
            nb_c_numeric_leave(&cn);
            if (back != pct[k])
                return nb_fail(msg, msg_size, NB_ERR_NOT_FOUND,
                               "morphology '%.60s': a percentile in a name has at most 6 significant digits "
                               "(use nb_morph_from_percentiles for more)", name);
        }
        if (strcmp(tmp.name, name) != 0)
            return nb_fail(msg, msg_size, NB_ERR_NOT_FOUND, "morphology '%.60s': write it as '%s'", name, tmp.name);
        snprintf(tmp.name, sizeof tmp.name, "%.63s", name);
        *out = tmp;   /* out untouched on every error */
    }
    return st;
bad:
    return nb_fail(msg, msg_size, NB_ERR_NOT_FOUND,
                   "unknown morphology '%.80s' (expected <sex>-p<P> or <sex>-h<P>-w<P>-b<P>, P in [5, 95])", name);
}

nb_status nb_morph_from_measures(nb_sex sex, double height_m, double mass_kg, double breadth_m,
                                 nb_morph *out, char *msg, size_t msg_size)
{
    nb_morph p5, p95;
    nb_status st;
    if (!out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "out is NULL");
    if ((st = check_sex(sex, msg, msg_size)) != NB_OK) return st;
    if (!isfinite(height_m) || height_m <= 0)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "height_m %g must be a positive finite number", height_m);
    if (!isfinite(mass_kg) || mass_kg <= 0)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "mass_kg %g must be a positive finite number", mass_kg);
    if (!isfinite(breadth_m) || breadth_m <= 0)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "breadth_m %g must be a positive finite number", breadth_m);
    if ((st = nb_morph_from_percentiles(sex, 5, 5, 5, &p5, msg, msg_size)) != NB_OK) return st;
    if ((st = nb_morph_from_percentiles(sex, 95, 95, 95, &p95, msg, msg_size)) != NB_OK) return st;
    if (height_m < 0.5 * p5.height_m || height_m > 2.0 * p95.height_m)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "height_m %g is implausible (outside [%.3f, %.3f])",
                       height_m, 0.5 * p5.height_m, 2.0 * p95.height_m);
    if (mass_kg < 0.5 * p5.mass_kg || mass_kg > 2.0 * p95.mass_kg)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "mass_kg %g is implausible (outside [%.1f, %.1f])",
                       mass_kg, 0.5 * p5.mass_kg, 2.0 * p95.mass_kg);
    if (breadth_m < 0.5 * p5.breadth_m || breadth_m > 2.0 * p95.breadth_m)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "breadth_m %g is implausible (outside [%.3f, %.3f])",
                       breadth_m, 0.5 * p5.breadth_m, 2.0 * p95.breadth_m);
    memset(out, 0, sizeof *out);
    snprintf(out->name, sizeof out->name, "custom");
    out->sex = sex;
    out->height_m = height_m;
    out->mass_kg = mass_kg;
    out->breadth_m = breadth_m;
    return NB_OK;
}

static nb_status check_morph(const nb_morph *m, char *msg, size_t msg_size)
{
    nb_morph tmp;
    if (!m) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "morphology is NULL");
    return nb_morph_from_measures(m->sex, m->height_m, m->mass_kg, m->breadth_m, &tmp, msg, msg_size);
}

static void box_inertia(double m, const double e[3], double I[3])
{
    I[0] = m / 12.0 * (e[1] * e[1] + e[2] * e[2]);
    I[1] = m / 12.0 * (e[0] * e[0] + e[2] * e[2]);
    I[2] = m / 12.0 * (e[0] * e[0] + e[1] * e[1]);
}

nb_status nb_body_spec_from_morph(const nb_morph *m, nb_body_spec *out, char *msg, size_t msg_size)
{
    cJSON *root = NULL;
    const cJSON *segs, *wid, *rng, *tq;
    nb_status st;
    double H, M, B, foot_len, w[12];
    static const char *const wkeys[12] = {"trunk_width", "trunk_depth", "waist_width", "waist_depth",
                                          "thigh_width", "thigh_depth", "shank_width", "shank_depth",
                                          "foot_width", "hip_offset", "ankle_from_heel", NULL};
    int i;
    nb_body_spec sp;
    if (!out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "out is NULL");
    if ((st = check_morph(m, msg, msg_size)) != NB_OK) return st;
    if ((st = load_table(&root, msg, msg_size)) != NB_OK) return st;
    memset(&sp, 0, sizeof sp);
    H = m->height_m; M = m->mass_kg; B = m->breadth_m;
    segs = get(root, "segments");
    wid = get(root, "widths");
    rng = get(root, "ranges");
    tq = get(root, "torque_c1");
    for (i = 0; wkeys[i] && st == NB_OK; i++)
        st = get_num(wid, wkeys[i], "widths", &w[i], msg, msg_size);
    if (st == NB_OK)
        st = get_num(get(root, "foot_length_share"), sex_key(m->sex), "foot_length_share", &foot_len, msg, msg_size);
    for (i = 0; i < NB_SEG_COUNT && st == NB_OK; i++) {
        const cJSON *row = get(segs, seg_rows[i]);
        double ls, ms, count;
        char where[48];
        snprintf(where, sizeof where, "segments.%s", seg_rows[i]);
        if ((st = get_num(row, "length_share", where, &ls, msg, msg_size)) != NB_OK) break;
        if ((st = get_num(row, "mass_share", where, &ms, msg, msg_size)) != NB_OK) break;
        if ((st = get_num(row, "count", where, &count, msg, msg_size)) != NB_OK) break;
        if (count < 1) { st = nb_fail(msg, msg_size, NB_ERR_SCHEMA, "anthropometry.json: %s.count < 1", where); break; }
        sp.seg_size[i][2] = ls * H;
        sp.seg_mass[i] = ms * M / count;
    }
    for (i = 0; i < NB_DOF_COUNT && st == NB_OK; i++) {
        const cJSON *r = get(rng, dof_rows[i]);
        const cJSON *c = get(tq, dof_rows[i]);
        double c1;
        char where[48];
        if (!cJSON_IsArray(r) || cJSON_GetArraySize(r) != 2 || !cJSON_IsNumber(cJSON_GetArrayItem(r, 0)) ||
            !cJSON_IsNumber(cJSON_GetArrayItem(r, 1))) {
            st = nb_fail(msg, msg_size, NB_ERR_SCHEMA, "anthropometry.json: ranges.%s must be [min, max]", dof_rows[i]);
            break;
        }
        sp.dof_range[i][0] = cJSON_GetArrayItem(r, 0)->valuedouble;
        sp.dof_range[i][1] = cJSON_GetArrayItem(r, 1)->valuedouble;
        if (!(sp.dof_range[i][0] <= sp.dof_range[i][1])) {
            st = nb_fail(msg, msg_size, NB_ERR_SCHEMA, "anthropometry.json: ranges.%s has min > max", dof_rows[i]);
            break;
        }
        snprintf(where, sizeof where, "torque_c1.%s", dof_rows[i]);
        if ((st = get_num(c, sex_key(m->sex), where, &c1, msg, msg_size)) != NB_OK) break;
        sp.dof_torque[i] = c1 * M * NB_G * H;
    }
    cJSON_Delete(root);
    if (st != NB_OK) return st;
    /* Widths (y) and depths (x) from the bi-iliac breadth. */
    sp.seg_size[NB_SEG_TRUNK][1] = w[0] * B; sp.seg_size[NB_SEG_TRUNK][0] = w[1] * B;
    sp.seg_size[NB_SEG_WAIST][1] = w[2] * B; sp.seg_size[NB_SEG_WAIST][0] = w[3] * B;
    sp.seg_size[NB_SEG_THIGH_R][1] = sp.seg_size[NB_SEG_THIGH_L][1] = w[4] * B;
    sp.seg_size[NB_SEG_THIGH_R][0] = sp.seg_size[NB_SEG_THIGH_L][0] = w[5] * B;
    sp.seg_size[NB_SEG_SHANK_R][1] = sp.seg_size[NB_SEG_SHANK_L][1] = w[6] * B;
    sp.seg_size[NB_SEG_SHANK_R][0] = sp.seg_size[NB_SEG_SHANK_L][0] = w[7] * B;
    sp.seg_size[NB_SEG_FOOT_R][1] = sp.seg_size[NB_SEG_FOOT_L][1] = w[8] * B;
    sp.seg_size[NB_SEG_FOOT_R][0] = sp.seg_size[NB_SEG_FOOT_L][0] = foot_len * H;
    sp.hip_offset = w[9] * B;
    sp.ankle_offset = (0.5 - w[10]) * foot_len * H;
    sp.total_mass = 0;
    sp.stature = 0;
    for (i = 0; i < NB_SEG_COUNT; i++) {
        box_inertia(sp.seg_mass[i], sp.seg_size[i], sp.seg_inertia[i]);
        sp.total_mass += sp.seg_mass[i];
    }
    for (i = 0; i <= NB_SEG_FOOT_R; i++) sp.stature += sp.seg_size[i][2];
    sp.leg_length = sp.seg_size[NB_SEG_THIGH_R][2] + sp.seg_size[NB_SEG_SHANK_R][2] + sp.seg_size[NB_SEG_FOOT_R][2];
    *out = sp;
    return NB_OK;
}
