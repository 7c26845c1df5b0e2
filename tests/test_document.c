/* The champion and run-checkpoint documents (document.h): every champion shipped or left by a run
 * loads through nb_champion_load with the same bits as before (the genome as nb_genome_load reads
 * it, the trial settings as nb_trial_config_from_recorded_json reads them); a checkpoint written by
 * evolve before the library owned the format (tests/data/legacy-run) loads and resumes exactly as
 * the uninterrupted run went; load -> save is byte-identical for documents this library wrote;
 * doubles are exact under a comma locale; bad documents are refused naming file, field and value. */
#include <check.h>
#include "support/fixtures.h"
#include <cJSON.h>
#include <dirent.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "neatbiped/neatbiped.h"

#define LEGACY "tests/data/legacy-run"

static char *slurp(const char *path)
{
    char *t = NULL, msg[512];
    ck_assert_msg(nb_file_read(path, &t, NULL, msg, sizeof msg) == NB_OK, "%s", msg);
    return t;
}

static char *trial_json(const nb_trial_config *tc)
{
    char *j = NULL, msg[256];
    ck_assert_int_eq(nb_trial_config_to_json(tc, &j, msg, sizeof msg), NB_OK);
    return j;
}

static char *genome_json(const nb_genome *g)
{
    char *j = NULL, msg[256];
    ck_assert_int_eq(nb_genome_to_json(g, &j, msg, sizeof msg), NB_OK);
    return j;
}

/* One champion file as today's readers read it, against nb_champion_load; then load -> save -> load
 * -> save gives the same bytes twice. Returns 1. */
static int check_champion_file(const char *path)
{
    char msg[512], *text = slurp(path), *a, *b, *c1 = NULL, *c2 = NULL;
    nb_champion *ch = NULL, *ch2 = NULL;
    nb_genome *g = NULL;
    nb_trial_config tc;
    cJSON *doc;
    const cJSON *prov, *res;
    const nb_champion_result *r;
    ck_assert_msg(nb_champion_load(path, &ch, msg, sizeof msg) == NB_OK, "%s", msg);
    /* the genome, bit for bit */
    ck_assert_msg(nb_genome_load(path, &g, msg, sizeof msg) == NB_OK, "%s", msg);
    a = genome_json(g);
    b = genome_json(nb_champion_genome(ch));
    ck_assert_str_eq(a, b);
    nb_free(a);
    nb_free(b);
    nb_genome_destroy(g);
    /* the trial settings as recorded */
    ck_assert_msg(nb_trial_config_from_recorded_json(text, &tc, msg, sizeof msg) == NB_OK, "%s: %s", path, msg);
    ck_assert_ptr_nonnull(nb_champion_trial(ch));
    a = trial_json(&tc);
    b = trial_json(nb_champion_trial(ch));
    ck_assert_str_eq(a, b);
    nb_free(a);
    nb_free(b);
    /* provenance, morphology and result as the file says */
    doc = cJSON_Parse(text);
    prov = cJSON_GetObjectItemCaseSensitive(doc, "provenance");
    res = cJSON_GetObjectItemCaseSensitive(doc, "result");
    ck_assert_ptr_nonnull(nb_champion_provenance(ch));
    ck_assert_str_eq(nb_champion_morph(ch), cJSON_GetObjectItemCaseSensitive(prov, "morph")->valuestring);
    ck_assert_str_eq(nb_champion_provenance(ch)->command, cJSON_GetObjectItemCaseSensitive(prov, "command")->valuestring);
    ck_assert_int_eq(nb_champion_provenance(ch)->generation,
                     (int)cJSON_GetObjectItemCaseSensitive(prov, "generation")->valuedouble);
    ck_assert_ptr_nonnull(r = nb_champion_result_get(ch));
    ck_assert(r->distance_m == cJSON_GetObjectItemCaseSensitive(res, "distance_m")->valuedouble);
    ck_assert_str_eq(nb_termination_str(r->termination), cJSON_GetObjectItemCaseSensitive(res, "termination")->valuestring);
    cJSON_Delete(doc);
    /* load -> save is a fixed point from the first save on */
    ck_assert_int_eq(nb_champion_to_json(ch, &c1, msg, sizeof msg), NB_OK);
    ck_assert_msg(nb_champion_from_json(c1, &ch2, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_champion_to_json(ch2, &c2, msg, sizeof msg), NB_OK);
    ck_assert_str_eq(c1, c2);
    nb_free(c1);
    nb_free(c2);
    nb_champion_destroy(ch2);
    nb_champion_destroy(ch);
    nb_free(text);
    return 1;
}

static int check_folder(const char *dir, const char *only)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    int n = 0;
    char path[1024];
    if (!d) return 0;
    while ((e = readdir(d)) != NULL) {
        size_t l = strlen(e->d_name);
        if (l < 6 || strcmp(e->d_name + l - 5, ".json") != 0) continue;
        if (only && strcmp(e->d_name, only) != 0) continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        n += check_champion_file(path);
    }
    closedir(d);
    return n;
}

START_TEST(test_shipped_and_run_champions_load)
{
    DIR *d = opendir("data/runs");
    struct dirent *e;
    int v6 = check_folder("data/champions/v6", NULL), top = check_folder("data/champions", NULL), runs = 0;
    char dir[1024];
    ck_assert_ptr_nonnull(d);
    while ((e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.') continue;
        snprintf(dir, sizeof dir, "data/runs/%s", e->d_name);
        runs += check_folder(dir, "champion.json") + check_folder(dir, "best_gen.json");
    }
    closedir(d);
    runs += check_folder(LEGACY, "champion.json");
    printf("champions checked: %d under data/champions/v6, %d under data/champions, %d of runs\n", v6, top, runs);
    ck_assert_int_ge(v6, 5);
    ck_assert_int_ge(runs, 20);
}
END_TEST

/* A champion made from parts: the getters give the parts back; save -> load -> save is the same file. */
START_TEST(test_champion_round_trip)
{
    char msg[512], *a = NULL, *b = NULL, *fa, *fb;
    nb_neat_config nc;
    nb_genome *g = NULL;
    nb_champion *c = NULL, *c2 = NULL;
    nb_trial_config tc;
    nb_provenance p;
    nb_champion_result r;
    nb_neat_config_default(&nc);
    nc.num_inputs = NB_CONTROLLER_NUM_INPUTS;
    nc.num_outputs = NB_CONTROLLER_NUM_OUTPUTS;
    ck_assert_int_eq(nb_genome_create_minimal(&nc, 9, &g, msg, sizeof msg), NB_OK);
    nb_trial_config_default(&tc);
    tc.duration_s = 0.1 + 0.2;   /* 0.30000000000000004: cJSON's printer would write 0.3 */
    memset(&p, 0, sizeof p);
    p.command = "evolve --seed 18446744073709551615 \"quoted\" \xc3\xa9";
    p.seed = UINT64_MAX;
    p.generation = 12;
    p.wall_time_s = 1.0 / 3.0;
    p.evaluations = (int64_t)1 << 53;
    p.library = nb_version();
    r.distance_m = 2.0 / 3.0;
    r.duration_s = 15.00058823529352;
    r.termination = NB_TERM_TOUCHED;
    r.harness = 0;
    r.fitness_in_generation = 1e-300;
    r.fitness = 1.0 / 7.0;   /* the judged fitness (session 17) */
    ck_assert_int_eq(nb_champion_create(g, &c, msg, sizeof msg), NB_OK);
    ck_assert_ptr_null(nb_champion_morph(c));
    ck_assert_ptr_null(nb_champion_trial(c));
    ck_assert_ptr_null(nb_champion_provenance(c));
    ck_assert_ptr_null(nb_champion_result_get(c));
    ck_assert_int_eq(nb_champion_set_morph(c, "male-p95", msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_champion_set_trial(c, &tc, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_champion_set_provenance(c, &p, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_champion_set_result(c, &r, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_champion_save(c, "build/test-document/champ.json", msg, sizeof msg), NB_OK);
    ck_assert_msg(nb_champion_load("build/test-document/champ.json", &c2, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_str_eq(nb_champion_morph(c2), "male-p95");
    ck_assert(nb_champion_trial(c2)->duration_s == 0.1 + 0.2);
    ck_assert_str_eq(nb_champion_provenance(c2)->command, p.command);
    ck_assert(nb_champion_provenance(c2)->seed == UINT64_MAX);
    ck_assert(nb_champion_provenance(c2)->wall_time_s == 1.0 / 3.0);
    ck_assert(nb_champion_provenance(c2)->evaluations == ((int64_t)1 << 53));
    ck_assert_ptr_null(nb_champion_provenance(c2)->build);
    ck_assert(nb_champion_result_get(c2)->distance_m == 2.0 / 3.0);
    ck_assert(nb_champion_result_get(c2)->fitness_in_generation == 1e-300);
    ck_assert(nb_champion_result_get(c2)->fitness == 1.0 / 7.0);
    ck_assert_int_eq(nb_champion_result_get(c2)->termination, NB_TERM_TOUCHED);
    {   /* the judged fitness: NaN is "not recorded" (not written, and what a file without it reads); inf refused */
        nb_champion_result q = r;
        nb_champion *c3 = NULL;
        char *js = NULL;
        q.fitness = INFINITY;
        ck_assert_int_eq(nb_champion_set_result(c, &q, msg, sizeof msg), NB_ERR_INVALID_ARG);
        q.fitness = NAN;
        ck_assert_int_eq(nb_champion_set_result(c, &q, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_champion_to_json(c, &js, msg, sizeof msg), NB_OK);
        ck_assert_ptr_null(strstr(js, "\"fitness\""));
        ck_assert_ptr_nonnull(strstr(js, "\"fitness_in_generation\""));
        ck_assert_int_eq(nb_champion_from_json(js, &c3, msg, sizeof msg), NB_OK);
        ck_assert(isnan(nb_champion_result_get(c3)->fitness));
        nb_free(js);
        nb_champion_destroy(c3);
        ck_assert_int_eq(nb_champion_set_result(c, &r, msg, sizeof msg), NB_OK);
    }
    a = genome_json(g);
    b = genome_json(nb_champion_genome(c2));
    ck_assert_str_eq(a, b);
    nb_free(a);
    nb_free(b);
    ck_assert_int_eq(nb_champion_save(c2, "build/test-document/champ2.json", msg, sizeof msg), NB_OK);
    fa = slurp("build/test-document/champ.json");
    fb = slurp("build/test-document/champ2.json");
    ck_assert_str_eq(fa, fb);
    /* the documented layout: schema and version first, a newline at the end */
    ck_assert_ptr_nonnull(strstr(fa, "\"schema\":\t\"neatbiped.champion\""));
    ck_assert(fa[strlen(fa) - 1] == '\n');
    nb_free(fa);
    nb_free(fb);
    /* a plain genome file is a champion with nothing recorded but the genome */
    nb_champion_destroy(c2);
    ck_assert_int_eq(nb_genome_save(g, "build/test-document/plain.json", msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_champion_load("build/test-document/plain.json", &c2, msg, sizeof msg), NB_OK);
    ck_assert_ptr_null(nb_champion_trial(c2));
    ck_assert_ptr_null(nb_champion_provenance(c2));
    ck_assert_ptr_null(nb_champion_morph(c2));
    nb_champion_destroy(c2);
    nb_champion_destroy(c);
    nb_genome_destroy(g);
    /* NULL-safe */
    nb_champion_destroy(NULL);
    ck_assert_ptr_null(nb_champion_genome(NULL));
    ck_assert_int_eq(nb_champion_create(NULL, &c, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(c);
}
END_TEST

/* The legacy checkpoint (evolve before this library owned the format: the population spliced in
 * last) loads with the bits of its population and trial settings; to_json -> from_json -> to_json
 * and save -> load -> save are the same bytes. */
START_TEST(test_checkpoint_legacy_and_round_trip)
{
    char msg[512], *text = slurp(LEGACY "/checkpoint.json"), *pj, *a, *b, *fa, *fb, *t1 = NULL, *t2 = NULL;
    nb_checkpoint *ck = NULL, *ck2 = NULL;
    nb_pop *p = NULL;
    nb_trial_config tc;
    const nb_run_state *rs;
    ck_assert_msg(nb_checkpoint_load(LEGACY "/checkpoint.json", &ck, msg, sizeof msg) == NB_OK, "%s", msg);
    /* the population as nb_pop_from_json reads the text evolve spliced in */
    pj = strstr(text, "\n\"population\": ");
    ck_assert_ptr_nonnull(pj);
    pj += strlen("\n\"population\": ");
    *strrchr(pj, '}') = '\0';
    ck_assert_msg(nb_pop_from_json(pj, &p, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_pop_to_json(p, &a, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_pop_to_json(nb_checkpoint_pop(ck), &b, msg, sizeof msg), NB_OK);
    ck_assert_str_eq(a, b);
    nb_free(a);
    nb_free(b);
    nb_pop_destroy(p);
    nb_free(text);
    text = slurp(LEGACY "/checkpoint.json");
    ck_assert_int_eq(nb_trial_config_from_recorded_json(text, &tc, msg, sizeof msg), NB_OK);
    a = trial_json(&tc);
    b = trial_json(nb_checkpoint_trial(ck));
    ck_assert_str_eq(a, b);
    nb_free(a);
    nb_free(b);
    nb_free(text);
    rs = nb_checkpoint_run_state(ck);
    ck_assert(rs->seed == 3);
    ck_assert_int_eq(rs->gens, 2);
    ck_assert_int_eq(rs->checkpoint_every, 1);
    ck_assert_int_eq(rs->evaluations, 10);   /* 2 generations of 4, and 2 unassisted re-runs */
    ck_assert_int_eq(rs->champion_generation, 1);
    ck_assert_str_eq(nb_checkpoint_morph(ck), "female-p50");
    ck_assert_ptr_nonnull(strstr(nb_checkpoint_command(ck), "--seed 3"));
    /* round trips */
    ck_assert_int_eq(nb_checkpoint_to_json(ck, &t1, msg, sizeof msg), NB_OK);
    ck_assert_msg(nb_checkpoint_from_json(t1, &ck2, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_checkpoint_to_json(ck2, &t2, msg, sizeof msg), NB_OK);
    ck_assert_str_eq(t1, t2);
    nb_free(t1);
    nb_free(t2);
    ck_assert_int_eq(nb_checkpoint_save(ck2, "build/test-document/ck.json", msg, sizeof msg), NB_OK);
    nb_checkpoint_destroy(ck2);
    ck_assert_int_eq(nb_checkpoint_load("build/test-document/ck.json", &ck2, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_checkpoint_save(ck2, "build/test-document/ck2.json", msg, sizeof msg), NB_OK);
    fa = slurp("build/test-document/ck.json");
    fb = slurp("build/test-document/ck2.json");
    ck_assert_str_eq(fa, fb);
    nb_free(fa);
    nb_free(fb);
    nb_checkpoint_destroy(ck2);
    nb_checkpoint_destroy(ck);
    nb_checkpoint_destroy(NULL);
    ck_assert_ptr_null(nb_checkpoint_pop(NULL));
    ck_assert_ptr_null(nb_checkpoint_run_state(NULL));
}
END_TEST

/* A run checkpoint made from parts, a generation on: the state set is the state read. */
START_TEST(test_checkpoint_from_parts)
{
    char msg[512], *a = NULL;
    nb_neat_config nc;
    nb_pop *p = NULL;
    nb_checkpoint *ck = NULL, *ck2 = NULL;
    nb_trial_config tc;
    nb_run_state rs;
    int i;
    nb_neat_config_default(&nc);
    nc.num_inputs = 3;
    nc.num_outputs = 2;
    nc.pop_size = 6;
    nb_trial_config_default(&tc);
    ck_assert_int_eq(nb_pop_create(&nc, 4, &p, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_checkpoint_create(p, &tc, "male-p5", &ck, msg, sizeof msg), NB_OK);
    ck_assert_ptr_eq(nb_checkpoint_pop(ck), p);   /* taken over, not copied */
    for (i = 0; i < 6; i++) ck_assert_int_eq(nb_pop_set_fitness(p, i, 1.0 + i, NULL, 0), NB_OK);
    ck_assert_int_eq(nb_pop_advance(p, msg, sizeof msg), NB_OK);
    nb_run_state_default(&rs);
    ck_assert_int_eq(rs.champion_generation, -1);
    ck_assert_int_eq(rs.gens, 500);
    rs.seed = 4;
    rs.evaluations = 7;
    rs.wall_time_s = 0.1;
    rs.champion_generation = 0;
    rs.champion_distance_m = -1.0 / 7.0;
    rs.champion_termination = NB_TERM_FELL;
    ck_assert_int_eq(nb_checkpoint_set_run_state(ck, &rs, msg, sizeof msg), NB_OK);
    rs.gens = 0;
    ck_assert_int_eq(nb_checkpoint_set_run_state(ck, &rs, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "gens"), "%s", msg);
    ck_assert_int_eq(nb_checkpoint_set_command(ck, "evolve --pop 6", msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_checkpoint_to_json(ck, &a, msg, sizeof msg), NB_OK);
    ck_assert_msg(nb_checkpoint_from_json(a, &ck2, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert(nb_checkpoint_run_state(ck2)->champion_distance_m == -1.0 / 7.0);
    ck_assert(nb_checkpoint_run_state(ck2)->wall_time_s == 0.1);
    ck_assert_int_eq(nb_checkpoint_run_state(ck2)->champion_termination, NB_TERM_FELL);
    ck_assert_int_eq(nb_checkpoint_run_state(ck2)->gens, 500);
    ck_assert_str_eq(nb_checkpoint_command(ck2), "evolve --pop 6");
    ck_assert_str_eq(nb_checkpoint_morph(ck2), "male-p5");
    ck_assert_int_eq(nb_pop_generation(nb_checkpoint_pop(ck2)), 1);
    nb_free(a);
    nb_checkpoint_destroy(ck2);
    nb_checkpoint_destroy(ck);
}
END_TEST

/* Doubles are exact and written with '.' under a locale whose decimal point is ','. */
START_TEST(test_comma_locale)
{
    char msg[512], *a = NULL, *b = NULL;
    nb_champion *c = NULL, *c2 = NULL;
    if (!setlocale(LC_NUMERIC, "de_DE.utf8") && !setlocale(LC_NUMERIC, "de_DE.UTF-8")) {
        printf("no de_DE locale: the comma locale is not tested\n");
        return;
    }
    ck_assert_int_eq(nb_champion_load("data/champions/v6/male-p50.json", &c, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_champion_to_json(c, &a, msg, sizeof msg), NB_OK);
    ck_assert_ptr_null(strstr(a, "0,07"));
    ck_assert_int_eq(nb_champion_from_json(a, &c2, msg, sizeof msg), NB_OK);
    ck_assert(nb_champion_trial(c2)->control_period_s == 0.07);
    ck_assert(nb_champion_result_get(c2)->distance_m == nb_champion_result_get(c)->distance_m);
    ck_assert_int_eq(nb_champion_to_json(c2, &b, msg, sizeof msg), NB_OK);
    ck_assert_str_eq(a, b);
    setlocale(LC_NUMERIC, "C");
    nb_free(a);
    nb_free(b);
    nb_champion_destroy(c);
    nb_champion_destroy(c2);
}
END_TEST

/* text with the first occurrence of from replaced by to (caller frees) */
static char *replace(const char *text, const char *from, const char *to)
{
    const char *at = strstr(text, from);
    size_t n;
    char *out;
    ck_assert_msg(at != NULL, "no %s", from);
    n = strlen(text) - strlen(from) + strlen(to) + 1;
    out = malloc(n);
    snprintf(out, n, "%.*s%s%s", (int)(at - text), text, to, at + strlen(from));
    return out;
}

static void write_text(const char *path, const char *text)
{
    char msg[256];
    ck_assert_int_eq(nb_file_write_atomic(path, text, strlen(text), msg, sizeof msg), NB_OK);
}

/* Refused documents: the status, and a message naming the file, the field and the value. */
START_TEST(test_bad_documents_named)
{
    static const struct { const char *from, *to; nb_status s; const char *n1, *n2; } champ_bad[] = {
        {"\"version\":\t1", "\"version\":\t2", NB_ERR_VERSION, "version", "2"},
        {"\"termination\":\t\"time\"", "\"termination\":\t\"slept\"", NB_ERR_SCHEMA, "result: field \"termination\"", "slept"},
        {"\"seed\":\t\"1\"", "\"seed\":\t\"x1\"", NB_ERR_SCHEMA, "provenance: field \"seed\"", "x1"},
        {"\"generation\":\t155", "\"generation\":\t1.5", NB_ERR_SCHEMA, "provenance: field \"generation\"", "1.5"},
        {"\"morph\":\t\"male-p50\"", "\"morph\":\t\"male-p50\", \"morph\": \"female-p5\"", NB_ERR_PARSE,
         "provenance: duplicate member \"morph\"", "morph"},
        {"\"duration_s\":15,", "\"duration_s\":-15,", NB_ERR_SCHEMA, "trial settings", "duration_s"},
        {"\"distance_m\":\t3.8219661308092157", "\"distance_m\":\t\"far\"", NB_ERR_SCHEMA, "result: field \"distance_m\"",
         "number"},
    };
    static const struct { const char *from, *to; nb_status s; const char *n1, *n2; } ck_bad[] = {
        {"\"seed\":\"3\"", "\"seed\":\"abc\"", NB_ERR_SCHEMA, "evolve: field \"seed\"", "abc"},
        {"\"gens\":2", "\"gens\":0", NB_ERR_SCHEMA, "evolve: field \"gens\"", "0"},
        {"\"champion_generation\":1", "\"champion_generation\":5", NB_ERR_SCHEMA, "\"champion_generation\" = 5", "below"},
        {"\"champion_termination\":\"", "\"champion_termination\":\"z", NB_ERR_SCHEMA, "champion_termination", "z"},
        {"\"schema\":\"neatbiped.evolve_checkpoint\"", "\"schema\":\"neatbiped.other\"", NB_ERR_SCHEMA, "schema",
         "neatbiped.evolve_checkpoint"},
        {"\"morph\":\"female-p50\"", "\"morph\":\"female-p50\",\"morph\":\"male-p50\"", NB_ERR_PARSE,
         "evolve: duplicate member \"morph\"", "morph"},
        {"\"generation\":", "\"generation\":0,\"generation\":", NB_ERR_PARSE, "duplicate member \"generation\"",
         "population"},
    };
    char msg[512], *orig = slurp("data/champions/v6/male-p50.json"), *t;
    const char *path = "build/test-document/bad.json";
    nb_champion *c = NULL;
    nb_checkpoint *ck = NULL;
    size_t k;
    for (k = 0; k < sizeof champ_bad / sizeof champ_bad[0]; k++) {
        t = replace(orig, champ_bad[k].from, champ_bad[k].to);
        write_text(path, t);
        ck_assert_int_eq(nb_champion_load(path, &c, msg, sizeof msg), champ_bad[k].s);
        ck_assert_ptr_null(c);
        ck_assert_msg(strstr(msg, path) && strstr(msg, champ_bad[k].n1) && strstr(msg, champ_bad[k].n2), "%zu: %s", k, msg);
        ck_assert_int_eq(nb_champion_from_json(t, &c, msg, sizeof msg), champ_bad[k].s);
        ck_assert_msg(strstr(msg, "champion JSON"), "%s", msg);
        free(t);
    }
    nb_free(orig);
    ck_assert_int_eq(nb_champion_load("build/test-document/none.json", &c, msg, sizeof msg), NB_ERR_IO);
    ck_assert_msg(strstr(msg, "none.json"), "%s", msg);
    orig = slurp(LEGACY "/checkpoint.json");
    for (k = 0; k < sizeof ck_bad / sizeof ck_bad[0]; k++) {
        t = replace(orig, ck_bad[k].from, ck_bad[k].to);
        write_text(path, t);
        ck_assert_int_eq(nb_checkpoint_load(path, &ck, msg, sizeof msg), ck_bad[k].s);
        ck_assert_ptr_null(ck);
        ck_assert_msg(strstr(msg, path) && strstr(msg, ck_bad[k].n1) && strstr(msg, ck_bad[k].n2), "%zu: %s", k, msg);
        free(t);
    }
    /* cut short anywhere: refused, nothing returned */
    t = strdup(orig);
    t[strlen(t) / 2] = '\0';
    ck_assert_int_eq(nb_checkpoint_from_json(t, &ck, msg, sizeof msg), NB_ERR_PARSE);
    ck_assert_ptr_null(ck);
    free(t);
    nb_free(orig);
}
END_TEST

/* A checkpoint written by evolve before the library owned the format resumes exactly: the resumed
 * run's statistics and champion are those of the run that was never interrupted. */
START_TEST(test_legacy_checkpoint_resumes_exactly)
{
    char cmd[1024], *a, *b, *ga, *gb, msg[512];
    nb_genome *g = NULL;
    ck_assert_int_eq(system("rm -rf build/test-document/legacy && mkdir -p build/test-document/legacy && "
                            "cp " LEGACY "/checkpoint.json " LEGACY "/stats.csv " LEGACY "/champion.json build/test-document/legacy/"),
                     0);
    snprintf(cmd, sizeof cmd, "%s/evolve --resume --gens 4 --threads 1 --quiet --out build/test-document/legacy", nb_test_bin());
    ck_assert_int_eq(system(cmd), 0);
    a = nb_test_stats_file_no_timing("build/test-document/legacy/stats.csv");
    b = nb_test_stats_file_no_timing(LEGACY "/uninterrupted-4-gens.csv");
    ck_assert_str_eq(a, b);
    free(a);
    free(b);
    ck_assert_int_eq(nb_genome_load("build/test-document/legacy/champion.json", &g, msg, sizeof msg), NB_OK);
    ga = genome_json(g);
    nb_genome_destroy(g);
    ck_assert_int_eq(nb_genome_load(LEGACY "/uninterrupted-champion.json", &g, msg, sizeof msg), NB_OK);
    gb = genome_json(g);
    nb_genome_destroy(g);
    ck_assert_str_eq(ga, gb);
    nb_free(ga);
    nb_free(gb);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("document");
    TCase *t = tcase_create("document");
    SRunner *r;
    int failed;
    if (system("mkdir -p build/test-document") != 0) return 1;
    tcase_add_test(t, test_shipped_and_run_champions_load);
    tcase_add_test(t, test_champion_round_trip);
    tcase_add_test(t, test_checkpoint_legacy_and_round_trip);
    tcase_add_test(t, test_checkpoint_from_parts);
    tcase_add_test(t, test_comma_locale);
    tcase_add_test(t, test_bad_documents_named);
    tcase_add_test(t, test_legacy_checkpoint_resumes_exactly);
    tcase_set_timeout(t, 300);
    suite_add_tcase(s, t);
    r = srunner_create(s);
    srunner_run_all(r, CK_NORMAL);
    failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed ? 1 : 0;
}
