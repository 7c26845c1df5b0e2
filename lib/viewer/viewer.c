/* Replay viewer (include/neatbiped/viewer.h): frames recorded from a trial through the public API
 * (nothing here changes a trial), and the self-contained HTML page: the template lib/viewer/
 * viewer.html, compiled into the library by tools/embed.c, with the replays' data as one JSON
 * object in place of its marker. Numbers are printed here (4 decimals, '.' whatever the locale);
 * strings are escaped so that no "</script>" can end the data early. */
#include "neatbiped/viewer.h"
#include "neatbiped/io.h"
#include "nb_internal.h"

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LABEL_MAX 4096
#define DATA_MARKER "/*NB_REPLAY_DATA*/"

/* the DoF of each controlled joint (nb_ctrl order) */
static const nb_dof ctrl_dof[NB_CTRL_COUNT] = {
    NB_DOF_SPINE_TRANSVERSE, NB_DOF_HIP_R_CORONAL, NB_DOF_HIP_R_SAGITTAL, NB_DOF_KNEE_R,
    NB_DOF_HIP_L_CORONAL, NB_DOF_HIP_L_SAGITTAL, NB_DOF_KNEE_L};

struct nb_replay {
    char *label;
    nb_morph morph;
    nb_trial_config cfg;
    double harness;
    nb_body_spec spec;
    nb_trial_result result;
    nb_replay_frame *frames;
    int num_frames, cap;
};

nb_status nb_replay_create(const char *label, const nb_morph *m, const nb_trial_config *cfg, double harness,
                           nb_replay **out, char *msg, size_t msg_size)
{
    nb_replay *r;
    nb_trial_config d;
    nb_status s;
    size_t n;
    if (out) *out = NULL;
    if (!m || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_replay_create: %s is NULL", m ? "out" : "morph");
    if (!(harness >= 0 && harness <= 1))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_replay_create: harness = %g (expected 0..1)", harness);
    if (!label) label = "genome";
    n = strlen(label);
    if (n > LABEL_MAX)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_replay_create: label of %lu bytes (at most %d)",
                       (unsigned long)n, LABEL_MAX);
    if (!cfg) { nb_trial_config_default(&d); cfg = &d; }
    if ((s = nb_trial_config_validate(cfg, msg, msg_size)) != NB_OK) return s;
    if (!(r = (nb_replay *)calloc(1, sizeof *r)) || !(r->label = (char *)malloc(n + 1))) {
        free(r);
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_replay_create: out of memory");
    }
    memcpy(r->label, label, n + 1);
    if ((s = nb_body_spec_from_morph(m, &r->spec, msg, msg_size)) != NB_OK) {
        nb_replay_destroy(r);
        return s;
    }
    r->morph = *m;
    r->morph.name[sizeof r->morph.name - 1] = '\0';
    r->cfg = *cfg;
    r->harness = harness;
    *out = r;
    return NB_OK;
}

void nb_replay_destroy(nb_replay *r)
{
    if (!r) return;
    free(r->frames);
    free(r->label);
    free(r);
}

nb_status nb_replay_record(nb_replay *r, const nb_trial *t, char *msg, size_t msg_size)
{
    const nb_biped *b;
    nb_body_spec sp;
    nb_replay_frame f;
    double a[NB_DOF_COUNT], tg[NB_DOF_COUNT];
    int i, k;
    if (!r || !t) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_replay_record: %s is NULL", r ? "trial" : "replay");
    b = nb_trial_biped(t);
    if (!b || nb_biped_spec(b, &sp, NULL, 0) != NB_OK)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_replay_record: the trial has no biped");
    for (i = 0; i < NB_SEG_COUNT; i++)
        for (k = 0; k < 3; k++)
            if (sp.seg_size[i][k] != r->spec.seg_size[i][k])
                return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                               "nb_replay_record: the trial's body is not the replay's (%s): %s size %d is %g m, not %g m",
                               r->morph.name, nb_segment_name((nb_segment)i), k, sp.seg_size[i][k], r->spec.seg_size[i][k]);
    if (nb_biped_dt(b) != r->cfg.biped.dt)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                       "nb_replay_record: the trial's physics step is %g s, the replay's settings say %g s", nb_biped_dt(b),
                       r->cfg.biped.dt);
    memset(&f, 0, sizeof f);
    f.time_s = nb_biped_time(b);
    if (r->num_frames > 0 && !(f.time_s > r->frames[r->num_frames - 1].time_s))
        return nb_fail(msg, msg_size, NB_ERR_STATE, "nb_replay_record: frame %d at t = %.4f s is not after the last one (t = %.4f s)",
                       r->num_frames, f.time_s, r->frames[r->num_frames - 1].time_s);
    for (i = 0; i < NB_SEG_COUNT; i++) nb_biped_segment_pose(b, (nb_segment)i, f.seg_pos[i], f.seg_quat[i], NULL, 0);
    nb_biped_com(b, f.com, NULL, NULL, 0);
    nb_biped_joint_angles(b, a, NULL, 0);
    nb_biped_dof_targets(b, tg, NULL, 0);
    for (i = 0; i < NB_CTRL_COUNT; i++) {
        f.angle[i] = a[ctrl_dof[i]];
        f.target[i] = tg[ctrl_dof[i]];
    }
    nb_trial_targets(t, f.target01);
    nb_biped_contacts(b, f.contact, NULL, 0);
    f.ground_mask = nb_biped_ground_mask(b);
    if (r->num_frames == r->cap) {
        int nc = r->cap ? (r->cap < INT_MAX / 2 ? r->cap * 2 : INT_MAX) : 256;
        nb_replay_frame *nf;
        if (r->num_frames == INT_MAX)
            return nb_fail(msg, msg_size, NB_ERR_STATE, "nb_replay_record: the replay holds %d frames, the most it can", INT_MAX);
        if ((size_t)nc > SIZE_MAX / sizeof f || !(nf = (nb_replay_frame *)realloc(r->frames, (size_t)nc * sizeof f)))
            return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_replay_record: out of memory for %d frames", nc);
        r->frames = nf;
        r->cap = nc;
    }
    r->frames[r->num_frames++] = f;
    nb_trial_result_get(t, &r->result);
    return NB_OK;
}

nb_status nb_replay_run(const nb_genome *g, const char *label, const nb_morph *m, const nb_trial_config *cfg,
                        double harness, nb_replay **out, nb_trial_result *result, char *msg, size_t msg_size)
{
    nb_replay *r = NULL;
    nb_trial *t = NULL;
    nb_status s;
    int done = 0;
    if (out) *out = NULL;
    if (!g || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_replay_run: %s is NULL", g ? "out" : "genome");
    if ((s = nb_replay_create(label, m, cfg, harness, &r, msg, msg_size)) != NB_OK) return s;
    s = nb_trial_create(g, m, &r->cfg, harness, &t, msg, msg_size);
    if (s == NB_OK) s = nb_replay_record(r, t, msg, msg_size);
    while (s == NB_OK && !done) {
        if ((s = nb_trial_tick(t, &done, NULL, 0)) != NB_OK)
            s = nb_fail(msg, msg_size, s, "nb_replay_run: tick %d: %s", r->num_frames, nb_status_str(s));
        else
            s = nb_replay_record(r, t, msg, msg_size);
    }
    if (s == NB_OK && result) nb_trial_result_get(t, result);
    nb_trial_destroy(t);
    if (s != NB_OK) {
        nb_replay_destroy(r);
        return s;
    }
    *out = r;
    return NB_OK;
}

int nb_replay_num_frames(const nb_replay *r) { return r ? r->num_frames : 0; }

nb_status nb_replay_frame_get(const nb_replay *r, int i, nb_replay_frame *out, char *msg, size_t msg_size)
{
    if (!r || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_replay_frame_get: r or out is NULL");
    if (i < 0 || i >= r->num_frames)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_replay_frame_get: frame %d outside [0, %d)", i, r->num_frames);
    *out = r->frames[i];
    return NB_OK;
}

nb_status nb_replay_result(const nb_replay *r, nb_trial_result *out, char *msg, size_t msg_size)
{
    if (!r || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_replay_result: r or out is NULL");
    if (r->num_frames == 0) return nb_fail(msg, msg_size, NB_ERR_STATE, "nb_replay_result: nothing recorded");
    *out = r->result;
    return NB_OK;
}

/* ------------------------------------------------------------------ text */

typedef struct sb { char *p; size_t n, cap; int oom; } sb;

static void sb_put(sb *b, const char *s, size_t n)
{
    if (b->oom) return;
    if (b->n + n + 1 > b->cap) {
        size_t nc = b->cap ? b->cap : 65536;
        char *np;
        while (nc < b->n + n + 1) nc *= 2;
        if (!(np = (char *)realloc(b->p, nc))) { b->oom = 1; return; }
        b->p = np;
        b->cap = nc;
    }
    memcpy(b->p + b->n, s, n);
    b->n += n;
    b->p[b->n] = '\0';
}
static void sb_str(sb *b, const char *s) { sb_put(b, s, strlen(s)); }

/* A JSON string; '<', '>' and '&' as \u escapes, so the text cannot close the <script> element. */
static void sb_json_str(sb *b, const char *s)
{
    const unsigned char *c;
    sb_put(b, "\"", 1);
    for (c = (const unsigned char *)s; *c; c++) {
        char e[8];
        if (*c == '"' || *c == '\\') { e[0] = '\\'; e[1] = (char)*c; sb_put(b, e, 2); }
        else if (*c < 0x20 || *c == '<' || *c == '>' || *c == '&' || *c == 0x7f) {
            snprintf(e, sizeof e, "\\u%04x", *c);
            sb_put(b, e, 6);
        } else sb_put(b, (const char *)c, 1);
    }
    sb_put(b, "\"", 1);
}

/* v with 4 decimals, trailing zeros dropped ("0.07", "-1.2", "0"); null if not finite. */
static void sb_num(sb *b, double v)
{
    char t[48];
    int n, neg0;
    if (!isfinite(v) || fabs(v) > 1e12) { sb_put(b, "null", 4); return; }
    n = snprintf(t, sizeof t, "%.4f", v);
    if (n <= 0 || n >= (int)sizeof t) { sb_put(b, "null", 4); return; }
    if (strchr(t, '.')) {
        while (n > 0 && t[n - 1] == '0') n--;
        if (n > 0 && t[n - 1] == '.') n--;
    }
    t[n] = '\0';
    neg0 = !strcmp(t, "-0");
    sb_put(b, neg0 ? "0" : t, neg0 ? 1 : (size_t)n);
}
/* A number with full precision (settings, results). */
static void sb_num17(sb *b, double v)
{
    char t[48];
    if (!isfinite(v)) { sb_put(b, "null", 4); return; }
    snprintf(t, sizeof t, "%.17g", v);
    sb_str(b, t);
}
static void sb_key(sb *b, const char *k) { sb_json_str(b, k); sb_put(b, ":", 1); }

/* A flat array of one field of every frame: get(frame, j) for j < per. */
typedef double (*frame_get)(const nb_replay_frame *f, int j);
static double get_t(const nb_replay_frame *f, int j) { (void)j; return f->time_s; }
static double get_pos(const nb_replay_frame *f, int j) { return f->seg_pos[j / 3][j % 3]; }
static double get_quat(const nb_replay_frame *f, int j) { return f->seg_quat[j / 4][j % 4]; }
static double get_com(const nb_replay_frame *f, int j) { return f->com[j]; }
static double get_angle(const nb_replay_frame *f, int j) { return f->angle[j]; }
static double get_target(const nb_replay_frame *f, int j) { return f->target[j]; }
static double get_target01(const nb_replay_frame *f, int j) { return f->target01[j]; }
static double get_contact(const nb_replay_frame *f, int j) { return f->contact[j]; }
static double get_mask(const nb_replay_frame *f, int j) { (void)j; return f->ground_mask; }

static void sb_frames(sb *b, const nb_replay *r, const char *key, frame_get get, int per)
{
    int i, j;
    sb_key(b, key);
    sb_put(b, "[", 1);
    for (i = 0; i < r->num_frames; i++)
        for (j = 0; j < per; j++) {
            if (i || j) sb_put(b, ",", 1);
            sb_num(b, get(&r->frames[i], j));
        }
    sb_put(b, "],\n", 3);
}

static nb_status replay_json(sb *b, const nb_replay *r, char *msg, size_t msg_size)
{
    char *tj = NULL;
    int i;
    /* the settings were checked (finite) when the replay was made: a failure is a lack of memory */
    if (nb_trial_config_to_json(&r->cfg, &tj, NULL, 0) != NB_OK)
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_replay_to_html: out of memory");
    sb_str(b, "{");
    sb_key(b, "label"); sb_json_str(b, r->label); sb_str(b, ",\n");
    sb_key(b, "morph"); sb_str(b, "{"); sb_key(b, "name"); sb_json_str(b, r->morph.name);
    sb_str(b, ","); sb_key(b, "sex"); sb_json_str(b, r->morph.sex == NB_SEX_MALE ? "male" : "female");
    sb_str(b, ","); sb_key(b, "height_m"); sb_num17(b, r->morph.height_m);
    sb_str(b, ","); sb_key(b, "mass_kg"); sb_num17(b, r->morph.mass_kg);
    sb_str(b, ","); sb_key(b, "breadth_m"); sb_num17(b, r->morph.breadth_m); sb_str(b, "},\n");
    sb_key(b, "harness"); sb_num17(b, r->harness); sb_str(b, ",\n");
    sb_key(b, "trial"); sb_str(b, tj); sb_str(b, ",\n");   /* the library's own JSON: names and numbers */
    nb_free(tj);
    sb_key(b, "result"); sb_str(b, "{"); sb_key(b, "distance_m"); sb_num17(b, r->result.distance_m);
    sb_str(b, ","); sb_key(b, "duration_s"); sb_num17(b, r->result.duration_s);
    sb_str(b, ","); sb_key(b, "termination"); sb_json_str(b, nb_termination_str(r->result.termination));
    sb_str(b, ","); sb_key(b, "fitness"); sb_num17(b, r->result.fitness);
    sb_str(b, ","); sb_key(b, "ticks"); sb_num17(b, r->result.ticks); sb_str(b, "},\n");
    sb_key(b, "segments"); sb_str(b, "[");
    for (i = 0; i < NB_SEG_COUNT; i++) {
        if (i) sb_str(b, ",");
        sb_json_str(b, nb_segment_name((nb_segment)i));
    }
    sb_str(b, "],\n");
    sb_key(b, "seg_size"); sb_str(b, "[");
    for (i = 0; i < NB_SEG_COUNT; i++) {
        sb_str(b, i ? ",[" : "[");
        sb_num(b, r->spec.seg_size[i][0]); sb_str(b, ",");
        sb_num(b, r->spec.seg_size[i][1]); sb_str(b, ",");
        sb_num(b, r->spec.seg_size[i][2]); sb_str(b, "]");
    }
    sb_str(b, "],\n");
    sb_key(b, "joints"); sb_str(b, "[");
    for (i = 0; i < NB_CTRL_COUNT; i++) {
        if (i) sb_str(b, ",");
        sb_json_str(b, nb_dof_name(ctrl_dof[i]));
    }
    sb_str(b, "],\n");
    sb_key(b, "joint_range"); sb_str(b, "[");
    for (i = 0; i < NB_CTRL_COUNT; i++) {
        sb_str(b, i ? ",[" : "[");
        sb_num(b, r->spec.dof_range[ctrl_dof[i]][0]); sb_str(b, ",");
        sb_num(b, r->spec.dof_range[ctrl_dof[i]][1]); sb_str(b, "]");
    }
    sb_str(b, "],\n");
    sb_key(b, "frames"); sb_num17(b, r->num_frames); sb_str(b, ",\n");
    sb_frames(b, r, "t", get_t, 1);
    sb_frames(b, r, "pos", get_pos, 3 * NB_SEG_COUNT);
    sb_frames(b, r, "quat", get_quat, 4 * NB_SEG_COUNT);
    sb_frames(b, r, "com", get_com, 3);
    sb_frames(b, r, "angle", get_angle, NB_CTRL_COUNT);
    sb_frames(b, r, "target", get_target, NB_CTRL_COUNT);
    sb_frames(b, r, "target01", get_target01, NB_CTRL_COUNT);
    sb_frames(b, r, "contact", get_contact, 2);
    sb_key(b, "mask"); sb_str(b, "[");
    for (i = 0; i < r->num_frames; i++) {
        if (i) sb_str(b, ",");
        sb_num(b, get_mask(&r->frames[i], 0));
    }
    sb_str(b, "]}");
    return NB_OK;
}

nb_status nb_replay_to_html(const nb_replay *const *replays, int n, char **html, size_t *len, char *msg,
                            size_t msg_size)
{
    const char *tpl, *mark;
    size_t tlen;
    nb_c_numeric loc;
    nb_status s = NB_OK;
    sb b = {NULL, 0, 0, 0};
    int i;
    if (html) *html = NULL;
    if (len) *len = 0;
    if (!replays || !html) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_replay_to_html: %s is NULL", html ? "replays" : "html");
    if (n < 1) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_replay_to_html: %d replays (at least 1)", n);
    for (i = 0; i < n; i++) {
        if (!replays[i]) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_replay_to_html: replay %d is NULL", i);
        if (replays[i]->num_frames < 1)
            return nb_fail(msg, msg_size, NB_ERR_STATE, "nb_replay_to_html: replay %d (%s) has no frames", i, replays[i]->label);
    }
    tpl = nb_embedded_find("viewer.html", &tlen);
    mark = tpl ? strstr(tpl, DATA_MARKER) : NULL;
    if (!mark || strstr(mark + 1, DATA_MARKER))
        return nb_fail(msg, msg_size, NB_ERR_INTERNAL, "nb_replay_to_html: the compiled-in page template lacks its data marker");
    nb_c_numeric_enter(&loc);
    sb_put(&b, tpl, (size_t)(mark - tpl));
    sb_str(&b, "{\"schema\":\"neatbiped-replay-page\",\"version\":");
    sb_num(&b, NB_REPLAY_PAGE_VERSION);
    sb_str(&b, ",\"library\":");
    sb_json_str(&b, nb_version());
    sb_str(&b, ",\"build\":");
    sb_json_str(&b, nb_build_id());
    sb_str(&b, ",\n\"replays\":[\n");
    for (i = 0; i < n && s == NB_OK; i++) {
        if (i) sb_str(&b, ",\n");
        s = replay_json(&b, replays[i], msg, msg_size);
    }
    sb_str(&b, "]}");
    sb_str(&b, mark + strlen(DATA_MARKER));
    nb_c_numeric_leave(&loc);
    if (s == NB_OK && b.oom) s = nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_replay_to_html: out of memory (%lu bytes)", (unsigned long)b.n);
    if (s != NB_OK) {
        free(b.p);
        return s;
    }
    *html = b.p;
    if (len) *len = b.n;
    return NB_OK;
}

nb_status nb_replay_write_html(const nb_replay *const *replays, int n, const char *path, char *msg, size_t msg_size)
{
    char *html = NULL;
    size_t len = 0;
    nb_status s;
    if (!path) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_replay_write_html: path is NULL");
    if ((s = nb_replay_to_html(replays, n, &html, &len, msg, msg_size)) != NB_OK) return s;
    s = nb_file_write_atomic(path, html, len, msg, msg_size);
    nb_free(html);
    return s;
}
