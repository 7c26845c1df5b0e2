/* The public headers follow docs/api.md's rule for errors: every public function that can fail -- it
 * returns nb_status, or a pointer from a create/clone/load -- reports a message, by a message buffer
 * (its last two parameters char *msg, size_t msg_size) or by a message kept on its object (its first
 * parameter an nb_<object> handle whose header declares nb_<object>_message or nb_<object>_error).
 * The test reads the headers of include/neatbiped as text, so a function added without either fails it. */
#include <check.h>
#include <ctype.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_FUNCS 1024

typedef struct { char ret[128], name[96], params[512], header[64]; } decl;
static decl funcs[MAX_FUNCS];
static int nfuncs;

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    long n;
    char *t;
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    t = (char *)malloc((size_t)n + 1);
    if (t && fread(t, 1, (size_t)n, f) != (size_t)n) { free(t); t = NULL; }
    if (t) t[n] = '\0';
    fclose(f);
    return t;
}

/* Comments and preprocessor lines blanked out (newlines kept). */
static void strip(char *t)
{
    char *p = t;
    int bol = 1;
    while (*p) {
        if (p[0] == '/' && p[1] == '/') { while (*p && *p != '\n') *p++ = ' '; continue; }
        if (p[0] == '/' && p[1] == '*') {
            while (*p && !(p[0] == '*' && p[1] == '/')) { if (*p != '\n') *p = ' '; p++; }
            if (*p) { p[0] = p[1] = ' '; p += 2; }
            continue;
        }
        if (bol && *p == '#') { while (*p && *p != '\n') *p++ = ' '; continue; }
        if (*p == '"') { p++; while (*p && *p != '"') p++; if (*p) p++; continue; }
        bol = *p == '\n' ? 1 : (isspace((unsigned char)*p) ? bol : 0);
        p++;
    }
}

static void squeeze(char *s)   /* runs of white space to one blank, none at the ends */
{
    char *r = s, *w = s;
    int sp = 0;
    while (*r && isspace((unsigned char)*r)) r++;
    for (; *r; r++) {
        if (isspace((unsigned char)*r)) { sp = 1; continue; }
        if (sp && w != s) *w++ = ' ';
        sp = 0;
        *w++ = *r;
    }
    *w = '\0';
}

/* Every "NB_API <ret> <name>(<params>);" of one header. */
static void read_header(const char *dir, const char *file)
{
    char path[512], *t, *p;
    snprintf(path, sizeof path, "%s/%s", dir, file);
    t = slurp(path);
    ck_assert_msg(t != NULL, "cannot read %s", path);
    strip(t);
    for (p = strstr(t, "NB_API"); p; p = strstr(p, "NB_API")) {
        char *open, *close, *end = strchr(p, ';'), *name_end, *name;
        decl *d;
        p += 6;
        if (!end) break;
        open = strchr(p, '(');
        if (!open || open > end) continue;   /* a variable */
        ck_assert_int_lt(nfuncs, MAX_FUNCS);
        d = &funcs[nfuncs++];
        for (close = end; close > open && *close != ')'; close--) {}
        name_end = open;
        while (name_end > p && isspace((unsigned char)name_end[-1])) name_end--;
        name = name_end;
        while (name > p && (isalnum((unsigned char)name[-1]) || name[-1] == '_')) name--;
        snprintf(d->name, sizeof d->name, "%.*s", (int)(name_end - name), name);
        snprintf(d->ret, sizeof d->ret, "%.*s", (int)(name - p), p);
        snprintf(d->params, sizeof d->params, "%.*s", (int)(close - open - 1), open + 1);
        snprintf(d->header, sizeof d->header, "%s", file);
        squeeze(d->ret);
        squeeze(d->params);
        p = end;
    }
    free(t);
}

static void read_headers(void)
{
    const char *dir = "include/neatbiped";
    DIR *dp = opendir(dir);
    struct dirent *e;
    nfuncs = 0;
    ck_assert_msg(dp != NULL, "run from the repository's root: %s not found", dir);
    while ((e = readdir(dp))) {
        size_t n = strlen(e->d_name);
        if (n > 2 && strcmp(e->d_name + n - 2, ".h") == 0) read_header(dir, e->d_name);
    }
    closedir(dp);
}

static const decl *find(const char *name)
{
    int i;
    for (i = 0; i < nfuncs; i++)
        if (strcmp(funcs[i].name, name) == 0) return &funcs[i];
    return NULL;
}

static int ends_with(const char *s, const char *tail)
{
    size_t a = strlen(s), b = strlen(tail);
    return a >= b && strcmp(s + a - b, tail) == 0;
}

/* A pointer result that means "could not": what a create, clone or load gives back. */
static int is_create(const decl *d)
{
    static const char *const verbs[] = {"_create", "_clone", "_load", "_from_json", "_new", "_open", NULL};
    int i;
    if (!strchr(d->ret, '*')) return 0;
    for (i = 0; verbs[i]; i++)
        if (ends_with(d->name, verbs[i]) || strstr(d->name, "_create_")) return 1;
    return 0;
}

static int can_fail(const decl *d) { return strstr(d->ret, "nb_status") != NULL || is_create(d); }

static int has_msg_buffer(const decl *d) { return ends_with(d->params, "char *msg, size_t msg_size"); }

/* The first parameter is a handle nb_<object> * whose header has nb_<object>_message / _error. */
static int keeps_message(const decl *d)
{
    char obj[96], fn[128];
    const char *p = d->params;
    size_t n = 0;
    if (strncmp(p, "const ", 6) == 0) p += 6;
    if (strncmp(p, "nb_", 3) != 0) return 0;
    while (p[n] && (isalnum((unsigned char)p[n]) || p[n] == '_')) n++;
    if (n >= sizeof obj || p[n] != ' ' || p[n + 1] != '*') return 0;
    snprintf(obj, sizeof obj, "%.*s", (int)n, p);
    snprintf(fn, sizeof fn, "%s_message", obj);
    if (find(fn)) return 1;
    snprintf(fn, sizeof fn, "%s_error", obj);
    return find(fn) != NULL;
}

START_TEST(test_headers_parsed)
{
    const decl *d;
    read_headers();
    ck_assert_int_gt(nfuncs, 150);   /* the walker reads every header, not a few */
    d = find("nb_trial_tick");
    ck_assert_ptr_nonnull(d);
    ck_assert_str_eq(d->ret, "nb_status");
    ck_assert_str_eq(d->params, "nb_trial *t, int *done, char *msg, size_t msg_size");
    d = find("nb_pop_genome");
    ck_assert_ptr_nonnull(d);
    ck_assert_str_eq(d->ret, "const nb_genome *");
    ck_assert(!can_fail(d));   /* a borrowed getter: NULL is "no such individual", not a failure */
    ck_assert(can_fail(find("nb_genome_clone")));
    ck_assert(!can_fail(find("nb_pop_size")));
    ck_assert(!has_msg_buffer(find("nb_pop_size")));
}
END_TEST

START_TEST(test_every_fallible_call_reports_a_message)
{
    char bad[4096] = "";
    size_t k = 0;
    int i, fallible = 0, missing = 0;
    read_headers();
    for (i = 0; i < nfuncs; i++) {
        const decl *d = &funcs[i];
        if (!can_fail(d)) continue;
        fallible++;
        if (has_msg_buffer(d) || keeps_message(d)) continue;
        missing++;
        if (k + 200 < sizeof bad) k += (size_t)snprintf(bad + k, sizeof bad - k, "\n  %s: %s %s(%s)", d->header, d->ret, d->name, d->params);
    }
    ck_assert_int_gt(fallible, 100);
    ck_assert_msg(missing == 0, "%d of %d public functions that can fail report no message (docs/api.md, Errors):%s", missing,
                  fallible, bad);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("api");
    TCase *c = tcase_create("headers");
    SRunner *r;
    int failed;
    tcase_add_test(c, test_headers_parsed);
    tcase_add_test(c, test_every_fallible_call_reports_a_message);
    suite_add_tcase(s, c);
    r = srunner_create(s);
    srunner_run_all(r, CK_NORMAL);
    failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed ? 1 : 0;
}
