/* Replay viewer (viewer.h): the frames recorded are the trial's own state at every tick (compared
 * with a second run of the same trial), the page holds them all with no external reference and no
 * way for a label to end the data early, numbers use '.' in any locale, every failure (bad
 * arguments, frames out of order, another body, no frames, an unwritable path, out of memory)
 * gives its error and leaves no file, and the replay program's --html refuses a truncated or
 * corrupt genome without writing anything. The page in a browser: bindings/python/tests/test_viewer.py.
 * Needs NB_BIN (set by make test) for the program checks; runs from the repository root. */
#include "neatbiped/neatbiped.h"
#include "support/alloc_count.h"
#include "support/fixtures.h"

#include <check.h>
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define CHAMP "data/champions/v6/male-p50.json"

static void setup_dir(void) { nb_test_dir_make("viewer"); }
static void teardown_dir(void) { nb_test_dir_remove(); }

static nb_morph morph_of(const char *name)
{
    nb_morph m;
    char msg[256];
    ck_assert_msg(nb_morph_from_name(name, &m, msg, sizeof msg) == NB_OK, "%s", msg);
    return m;
}

static nb_trial_config short_trial(double seconds)
{
    nb_trial_config c;
    nb_trial_config_default(&c);
    c.duration_s = seconds;
    return c;
}

/* Each test writes in its own folder under the suite's (made once, in the parent: removed even
 * after a failure), so that it can count what is left there. */
static char g_sub[300];
static void use_sub(const char *name)
{
    snprintf(g_sub, sizeof g_sub, "%s", nb_test_in_dir(name));
    ck_assert_int_eq(mkdir(g_sub, 0755), 0);
}
static const char *in_sub(const char *name)
{
    static char buf[4][600];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", g_sub, name);
    return buf[k];
}

/* number of entries in the test's folder (no temporary file may be left) */
static int dir_entries(void)
{
    DIR *d = opendir(g_sub);
    struct dirent *e;
    int n = 0;
    ck_assert_ptr_nonnull(d);
    while ((e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) n++;
    closedir(d);
    return n;
}

static int count(const char *hay, const char *needle)
{
    int n = 0;
    const char *p = hay;
    while ((p = strstr(p, needle))) { n++; p += strlen(needle); }
    return n;
}

static char *slurp(const char *path)
{
    char *t = NULL;
    char msg[256];
    ck_assert_msg(nb_file_read(path, &t, NULL, msg, sizeof msg) == NB_OK, "%s", msg);
    return t;
}

START_TEST(test_create_errors)
{
    nb_morph m = morph_of("female-p50");
    nb_trial_config c = short_trial(-1);
    nb_replay *r = (nb_replay *)1;
    char msg[256] = "";
    nb_replay_destroy(NULL);
    ck_assert_int_eq(nb_replay_num_frames(NULL), 0);
    ck_assert_int_eq(nb_replay_create("g", NULL, NULL, 0, &r, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(r);
    ck_assert_msg(strstr(msg, "morph"), "%s", msg);
    ck_assert_int_eq(nb_replay_create("g", &m, NULL, 1.5, &r, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "harness = 1.5"), "%s", msg);
    ck_assert_int_eq(nb_replay_create("g", &m, &c, 0, &r, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "duration_s"), "the message names the field: %s", msg);
    ck_assert_ptr_null(r);
    m.height_m = -1;
    ck_assert_int_ne(nb_replay_create("g", &m, NULL, 0, &r, msg, sizeof msg), NB_OK);
    ck_assert_ptr_null(r);
}
END_TEST

/* The frames are the trial's state: a second, identical trial ticked by hand gives the same numbers
 * bit for bit at every tick; ticks + 1 frames, the first at t = 0, one control period apart. */
START_TEST(test_frames_are_the_trial)
{
    nb_genome *g = nb_test_grown_genome(3, 6);
    nb_morph m = morph_of("female-p50");
    nb_trial_config c = short_trial(3);
    nb_replay *r = NULL;
    nb_trial *t = NULL;
    nb_trial_result res, rr;
    nb_replay_frame f;
    char msg[256];
    int i = 0, done = 0, k, s;
    ck_assert_msg(nb_replay_run(g, "grown", &m, &c, 0.5, &r, &res, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_replay_num_frames(r), res.ticks + 1);
    ck_assert_int_eq(nb_replay_result(r, &rr, NULL, 0), NB_OK);
    ck_assert(rr.fitness == res.fitness && rr.ticks == res.ticks && rr.termination == res.termination);
    ck_assert_int_eq(nb_replay_frame_get(r, -1, &f, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_replay_frame_get(r, res.ticks + 1, &f, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_trial_create(g, &m, &c, 0.5, &t, msg, sizeof msg), NB_OK);
    for (;;) {
        const nb_biped *b = nb_trial_biped(t);
        double p[3], q[4], a[NB_DOF_COUNT], tg[NB_CTRL_COUNT];
        int cc[2];
        ck_assert_int_eq(nb_replay_frame_get(r, i, &f, NULL, 0), NB_OK);
        ck_assert(f.time_s == nb_biped_time(b));
        if (!i) ck_assert(f.time_s == 0);
        else if (!done) ck_assert(fabs(f.time_s - i * c.control_period_s) < 1e-9);
        else ck_assert(f.time_s > (i - 1) * c.control_period_s && f.time_s <= i * c.control_period_s + 1e-9); /* a fall ends it early */
        for (s = 0; s < NB_SEG_COUNT; s++) {
            nb_biped_segment_pose(b, (nb_segment)s, p, q, NULL, 0);
            for (k = 0; k < 3; k++) ck_assert(f.seg_pos[s][k] == p[k]);
            for (k = 0; k < 4; k++) ck_assert(f.seg_quat[s][k] == q[k]);
        }
        nb_biped_joint_angles(b, a, NULL, 0);
        ck_assert(f.angle[1] == a[NB_DOF_HIP_R_CORONAL] && f.angle[5] == a[NB_DOF_HIP_L_SAGITTAL]);
        ck_assert(f.angle[3] == a[NB_DOF_KNEE_R] && f.angle[0] == a[NB_DOF_SPINE_TRANSVERSE]);
        nb_trial_targets(t, tg);
        for (k = 0; k < NB_CTRL_COUNT; k++) ck_assert(f.target01[k] == tg[k]);
        nb_biped_contacts(b, cc, NULL, 0);
        ck_assert(f.contact[0] == cc[0] && f.contact[1] == cc[1]);
        ck_assert(f.ground_mask == nb_biped_ground_mask(b));
        if (done) break;
        ck_assert_int_eq(nb_trial_tick(t, &done, NULL, 0), NB_OK);
        i++;
    }
    ck_assert_int_eq(i, res.ticks);
    nb_trial_destroy(t);
    nb_replay_destroy(r);
    nb_genome_destroy(g);
}
END_TEST

START_TEST(test_record_errors)
{
    nb_genome *g = nb_test_grown_genome(2, 0);
    nb_morph m = morph_of("female-p50"), other = morph_of("male-p95");
    nb_trial_config c = short_trial(1), c2 = short_trial(1);
    nb_replay *r = NULL, *q = (nb_replay *)1;
    nb_trial *t = NULL, *u = NULL;
    nb_trial_result res;
    char msg[256];
    int done = 0;
    ck_assert_int_eq(nb_replay_create(NULL, &m, &c, 0, &r, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_replay_result(r, &res, NULL, 0), NB_ERR_STATE);
    ck_assert_int_eq(nb_replay_record(r, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_replay_record(NULL, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_trial_create(g, &m, &c, 0, &t, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_replay_record(r, t, msg, sizeof msg), NB_OK);
    /* the same time twice */
    ck_assert_int_eq(nb_replay_record(r, t, msg, sizeof msg), NB_ERR_STATE);
    ck_assert_msg(strstr(msg, "frame 1 at t = 0.0000 s is not after"), "%s", msg);
    ck_assert_int_eq(nb_trial_tick(t, &done, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_replay_record(r, t, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_replay_num_frames(r), 2);
    /* another body */
    ck_assert_int_eq(nb_trial_create(g, &other, &c, 0, &u, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_tick(u, &done, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_trial_tick(u, &done, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_replay_record(r, u, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "not the replay's (female-p50)"), "%s", msg);
    nb_trial_destroy(u);
    u = NULL;
    /* another physics step */
    c2.biped.dt = c.biped.dt / 2;
    ck_assert_int_eq(nb_trial_create(g, &m, &c2, 0, &u, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_trial_tick(u, &done, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_trial_tick(u, &done, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_replay_record(r, u, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "physics step"), "%s", msg);
    ck_assert_int_eq(nb_replay_num_frames(r), 2);
    ck_assert_int_eq(nb_replay_run(NULL, "x", &m, &c, 0, &q, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(q);
    nb_replay_destroy(r);
    nb_trial_destroy(u);
    nb_trial_destroy(t);
    nb_genome_destroy(g);
}
END_TEST

/* The page: the template with the data in place of its marker; every frame's numbers, the labels
 * escaped so that none can close the <script> element; nothing fetched from anywhere. */
START_TEST(test_page_content)
{
    nb_genome *g = nb_test_grown_genome(4, 3);
    nb_morph m1 = morph_of("female-p50"), m2 = morph_of("male-p5");
    nb_trial_config c = short_trial(2);
    nb_replay *r[2] = {NULL, NULL};
    char msg[256], *html = NULL, want[64];
    size_t len = 0;
    int scripts;
    ck_assert_int_eq(nb_replay_run(g, "a</script><b>&\"x\"\\", &m1, &c, 0, &r[0], NULL, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_replay_run(g, "second", &m2, &c, 1, &r[1], NULL, msg, sizeof msg), NB_OK);
    ck_assert_msg(nb_replay_to_html((const nb_replay *const *)r, 2, &html, &len, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_uint_eq(len, strlen(html));
    ck_assert_msg(!strstr(html, "/*NB_REPLAY_DATA*/"), "the marker is replaced");
    ck_assert(strstr(html, "<!DOCTYPE html>") == html);
    ck_assert(strstr(html, "\"schema\":\"neatbiped-replay-page\",\"version\":1"));
    snprintf(want, sizeof want, "\"frames\":%d,", nb_replay_num_frames(r[0]));
    ck_assert_msg(strstr(html, want), "%s", want);
    ck_assert(strstr(html, "\"label\":\"a\\u003c/script\\u003e\\u003cb\\u003e\\u0026\\\"x\\\"\\\\\""));
    ck_assert(strstr(html, "\"label\":\"second\""));
    ck_assert(strstr(html, "\"name\":\"male-p5\""));
    ck_assert(strstr(html, "\"harness\":1,"));
    ck_assert(strstr(html, "\"segments\":[\"trunk\",\"waist\",\"thigh_r\""));
    /* 2 script elements of the template, each closed once: the label added none */
    scripts = count(html, "</script>");
    ck_assert_int_eq(scripts, 2);
    ck_assert_int_eq(count(html, "<script"), 2);
    /* self-contained: no URL, no external resource */
    ck_assert_msg(!strstr(html, "http:") && !strstr(html, "https:") && !strstr(html, "src=") && !strstr(html, "href=") &&
                  !strstr(html, "<link") && !strstr(html, "@import") && !strstr(html, "fetch(") &&
                  !strstr(html, "XMLHttpRequest"), "an external reference in the page");
    nb_free(html);
    ck_assert_int_eq(nb_replay_to_html((const nb_replay *const *)r, 0, &html, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(html);
    ck_assert_int_eq(nb_replay_to_html(NULL, 1, &html, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    nb_replay_destroy(r[0]);
    nb_replay_destroy(r[1]);
    nb_genome_destroy(g);
}
END_TEST

/* Numbers: 4 decimals, trailing zeros dropped, '.' whatever the locale. */
START_TEST(test_page_numbers_and_locale)
{
    nb_genome *g = nb_test_grown_genome(5, 2);
    nb_morph m = morph_of("female-p50");
    nb_trial_config c = short_trial(1);
    nb_replay *r = NULL;
    char msg[256], *a = NULL, *b = NULL;
    ck_assert_int_eq(nb_replay_run(g, "n", &m, &c, 0, &r, NULL, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_replay_to_html((const nb_replay *const *)&r, 1, &a, NULL, msg, sizeof msg), NB_OK);
    ck_assert_msg(strstr(a, "\"t\":[0,0.07,0.14,"), "frame times");
    ck_assert_msg(!strstr(a, "-0,") && !strstr(a, "0000,"), "no negative zero, no trailing zeros");
    if (nb_test_decimal_comma("the viewer page in a decimal-comma locale")) {
        ck_assert_int_eq(nb_replay_to_html((const nb_replay *const *)&r, 1, &b, NULL, msg, sizeof msg), NB_OK);
        nb_test_c_numeric();
        ck_assert_msg(!strcmp(a, b), "the page differs under a decimal-comma locale");
    }
    nb_free(a);
    nb_free(b);
    nb_replay_destroy(r);
    nb_genome_destroy(g);
}
END_TEST

/* Writing: atomic; a failure leaves the old file as it was, or no file, and no temporary file. */
START_TEST(test_write_errors)
{
    nb_genome *g = nb_test_grown_genome(6, 1);
    nb_morph m = morph_of("female-p50");
    nb_trial_config c = short_trial(1);
    nb_replay *r = NULL, *empty = NULL;
    const char *path;
    char msg[512], *text;
    FILE *f;
    use_sub("write");
    path = in_sub("walk.html");
    ck_assert_int_eq(nb_replay_run(g, "w", &m, &c, 0, &r, NULL, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_replay_create("empty", &m, &c, 0, &empty, msg, sizeof msg), NB_OK);
    /* into a folder that does not exist */
    ck_assert_int_eq(nb_replay_write_html((const nb_replay *const *)&r, 1, in_sub("no/such/walk.html"), msg, sizeof msg),
                     NB_ERR_IO);
    ck_assert_msg(strstr(msg, "no/such/walk.html"), "the message names the file: %s", msg);
    ck_assert_int_eq(dir_entries(), 0);
    /* an old file stays as it was when the new page cannot be made */
    f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fputs("old page", f);
    fclose(f);
    ck_assert_int_eq(nb_replay_write_html((const nb_replay *const *)&empty, 1, path, msg, sizeof msg), NB_ERR_STATE);
    ck_assert_msg(strstr(msg, "replay 0 (empty) has no frames"), "%s", msg);
    ck_assert_int_eq(nb_replay_write_html((const nb_replay *const *)&r, 0, path, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_replay_write_html((const nb_replay *const *)&r, 1, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    text = slurp(path);
    ck_assert_str_eq(text, "old page");
    nb_free(text);
    ck_assert_int_eq(dir_entries(), 1);
    /* a folder in the file's place */
    ck_assert_int_eq(mkdir(in_sub("dir.html"), 0755), 0);
    ck_assert_int_ne(nb_replay_write_html((const nb_replay *const *)&r, 1, in_sub("dir.html"), msg, sizeof msg), NB_OK);
    ck_assert_int_eq(dir_entries(), 2);
    /* and the page once it can be written */
    ck_assert_msg(nb_replay_write_html((const nb_replay *const *)&r, 1, path, msg, sizeof msg) == NB_OK, "%s", msg);
    text = slurp(path);
    ck_assert(strstr(text, "\"label\":\"w\""));
    ck_assert(strstr(text, "</html>"));
    nb_free(text);
    ck_assert_int_eq(dir_entries(), 2);
    nb_replay_destroy(empty);
    nb_replay_destroy(r);
    nb_genome_destroy(g);
}
END_TEST

/* Every allocation may fail: NB_ERR_NOMEM, no page, no file, no leak (ASan checks). */
START_TEST(test_out_of_memory)
{
    nb_genome *g = nb_test_grown_genome(7, 1);
    nb_morph m = morph_of("female-p50");
    nb_trial_config c = short_trial(0.5);
    nb_replay *r = NULL, *q;
    nb_trial *t = NULL;
    char msg[256], *html;
    long k;
    nb_status s = NB_ERR_NOMEM;
    use_sub("oom");
    ck_assert_int_eq(nb_replay_run(g, "oom", &m, &c, 0, &r, NULL, msg, sizeof msg), NB_OK);
    for (k = 1; k < 400 && s != NB_OK; k++) {
        html = NULL;
        nb_test_alloc_fail_after(k);
        s = nb_replay_to_html((const nb_replay *const *)&r, 1, &html, NULL, msg, sizeof msg);
        nb_test_alloc_fail_after(0);
        if (s != NB_OK) {
            ck_assert_msg(s == NB_ERR_NOMEM, "k=%ld: %s", k, msg);
            ck_assert_ptr_null(html);
        }
        nb_free(html);
        nb_test_alloc_fail_after(k);
        if (nb_replay_write_html((const nb_replay *const *)&r, 1, in_sub("oom.html"), msg, sizeof msg) != NB_OK)
            ck_assert_int_eq(access(in_sub("oom.html"), F_OK), -1);
        nb_test_alloc_fail_after(0);
        unlink(in_sub("oom.html"));
    }
    ck_assert_msg(s == NB_OK, "the page was never made");
    /* making a replay (its body's tables are read then) */
    for (k = 1, s = NB_ERR_NOMEM; k < 2000 && s != NB_OK; k++) {
        q = (nb_replay *)1;
        nb_test_alloc_fail_after(k);
        s = nb_replay_create("oom", &m, &c, 0, &q, msg, sizeof msg);
        nb_test_alloc_fail_after(0);
        if (s != NB_OK) ck_assert_ptr_null(q);
        else ck_assert_int_gt(k, 2);
    }
    ck_assert_msg(s == NB_OK, "the replay was never made");
    /* the first frame (the frame array's first allocation): refused, nothing recorded */
    ck_assert_int_eq(nb_trial_create(g, &m, &c, 0, &t, msg, sizeof msg), NB_OK);
    nb_test_alloc_fail_after(1);
    s = nb_replay_record(q, t, msg, sizeof msg);
    nb_test_alloc_fail_after(0);
    ck_assert_int_eq(s, NB_ERR_NOMEM);
    ck_assert_int_eq(nb_replay_num_frames(q), 0);
    ck_assert_int_eq(nb_replay_record(q, t, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_replay_num_frames(q), 1);
    nb_trial_destroy(t);
    nb_replay_destroy(q);
    ck_assert_int_eq(dir_entries(), 0);
    nb_replay_destroy(r);
    nb_genome_destroy(g);
}
END_TEST

/* The program: --html writes the page of the trial it ran; a truncated or corrupt genome is an
 * error naming the file, and no page (nor a temporary file) is written. */
START_TEST(test_replay_program)
{
    const char *bin = getenv("NB_BIN") ? getenv("NB_BIN") : "build/bin";
    char cmd[4096], *out = NULL, *text, *champ;
    int st;
    FILE *f;
    size_t n;
    use_sub("program");
    snprintf(cmd, sizeof cmd, "%s/replay %s --seconds 2 --json --html '%s' 2>&1", bin, CHAMP, in_sub("walk.html"));
    st = nb_test_capture(cmd, &out);
    ck_assert_msg(st == 0, "%s: %d\n%s", cmd, st, out);
    ck_assert_msg(strstr(out, "\"ticks\":29"), "%s", out);
    free(out);
    text = slurp(in_sub("walk.html"));
    ck_assert(strstr(text, "\"label\":\"" CHAMP "\""));
    ck_assert(strstr(text, "\"frames\":30,"));
    ck_assert(strstr(text, "\"name\":\"male-p50\""));
    nb_free(text);
    /* a truncated champion: the first half of the file */
    champ = slurp(CHAMP);
    n = strlen(champ) / 2;
    f = fopen(in_sub("trunc.json"), "w");
    ck_assert_ptr_nonnull(f);
    fwrite(champ, 1, n, f);
    fclose(f);
    nb_free(champ);
    snprintf(cmd, sizeof cmd, "%s/replay '%s' --html '%s' 2>&1", bin, in_sub("trunc.json"), in_sub("t.html"));
    st = nb_test_capture(cmd, &out);
    ck_assert_msg(st == 1 && strstr(out, "trunc.json: malformed or truncated JSON"), "%s: %d\n%s", cmd, st, out);
    free(out);
    ck_assert_int_eq(access(in_sub("t.html"), F_OK), -1);
    /* a corrupt one: valid JSON, a wrong field; the old page stays as it was */
    f = fopen(in_sub("bad.json"), "w");
    ck_assert_ptr_nonnull(f);
    fputs("{\"schema\": \"neatbiped.genome\", \"version\": 1, \"nodes\": 7}", f);
    fclose(f);
    snprintf(cmd, sizeof cmd, "%s/replay '%s' --html '%s' 2>&1", bin, in_sub("bad.json"), in_sub("walk.html"));
    st = nb_test_capture(cmd, &out);
    ck_assert_msg(st == 1 && strstr(out, "bad.json: missing field"), "%s: %d\n%s", cmd, st, out);
    free(out);
    text = slurp(in_sub("walk.html"));
    ck_assert(strstr(text, "\"frames\":30,"));
    nb_free(text);
    /* an unwritable page */
    snprintf(cmd, sizeof cmd, "%s/replay %s --seconds 1 --html '%s' 2>&1", bin, CHAMP, in_sub("no/walk.html"));
    st = nb_test_capture(cmd, &out);
    ck_assert_msg(st == 1 && strstr(out, "no/walk.html: cannot create"), "%s: %d\n%s", cmd, st, out);
    free(out);
    ck_assert_int_eq(dir_entries(), 3);   /* walk.html, trunc.json, bad.json */
}
END_TEST

int main(void)
{
    Suite *s = suite_create("viewer");
    TCase *tc = tcase_create("viewer");
    SRunner *sr;
    int failed;
    tcase_add_unchecked_fixture(tc, setup_dir, teardown_dir);
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, test_create_errors);
    tcase_add_test(tc, test_frames_are_the_trial);
    tcase_add_test(tc, test_record_errors);
    tcase_add_test(tc, test_page_content);
    tcase_add_test(tc, test_page_numbers_and_locale);
    tcase_add_test(tc, test_write_errors);
    tcase_add_test(tc, test_out_of_memory);
    tcase_add_test(tc, test_replay_program);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? 1 : 0;
}
