/* Standalone C export (export.h) and the embeddable controller step: the generated source is
 * compiled with `cc -std=c99 -Wall -Wextra -Werror` and nothing but libm, driven by a small driver
 * this test writes, on recorded sensor sequences (a closed-loop biped run and synthetic sequences,
 * generated deterministically here), and its targets are compared with nb_controller_step's:
 * bit for bit in double precision, within a measured bound in float32. Run from the repository
 * root (the Makefile does). */
#include "neatbiped/neatbiped.h"
#include "support/fixtures.h"
#include "neatbiped/export.h"
#include "nb_rng.h"
#include "support/alloc_count.h"

#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define NS 19 /* sensor values per tick: all of nb_biped_sensors, the waist's angles last */
typedef char ns_is_nb_biped_sensors[sizeof(nb_biped_sensors) == NS * sizeof(double) ? 1 : -1];

static void setup_dir(void) { nb_test_dir_make("export"); }
static void teardown_dir(void) { nb_test_dir_remove(); }

/* ---------------------------------------------------------------- genomes */

static nb_genome *minimal_genome(int ni, int no, uint64_t seed)
{
    nb_neat_config cfg;
    nb_genome *g = NULL;
    char msg[256];
    nb_neat_config_default(&cfg);
    cfg.num_inputs = ni;
    cfg.num_outputs = no;
    ck_assert_msg(nb_genome_create_minimal(&cfg, seed, &g, msg, sizeof msg) == NB_OK, "%s", msg);
    return g;
}

/* Does the genome have a hidden neuron and a recurrent connection (a self-loop or one into a
 * neuron at or before its source in node order)? */
static int is_recurrent_with_hidden(const nb_genome *g)
{
    int i, rec = 0, hid = nb_genome_num_nodes(g) > 2 + nb_genome_num_inputs(g) + NB_CONTROLLER_NUM_OUTPUTS;
    nb_conn_info c;
    for (i = 0; i < nb_genome_num_conns(g); i++) {
        nb_genome_conn(g, i, &c, NULL, 0);
        if (c.to <= c.from) rec = 1;
    }
    return hid && rec;
}

/* ---------------------------------------------------------------- sensor sequences */

static const nb_controller_scales k_scales = {0.98, 1.55, 0.95};

/* Synthetic: smooth joint motions with noise, contacts switching, the waist rocking and turning
 * (its angles non-zero), occasional extreme values that saturate the sigmoids. n ticks of NS doubles. */
static double *synthetic_sequence(int n, uint64_t seed)
{
    double *v = (double *)malloc((size_t)n * NS * sizeof *v);
    nb_rng r;
    int t, j;
    nb_rng_seed(&r, seed, 7);
    for (t = 0; t < n; t++) {
        double *s = v + (size_t)t * NS, ph = 0.07 * t * 2 * 3.14159265358979;
        for (j = 0; j < 7; j++) s[j] = 0.8 * sin(ph * (1 + 0.1 * j) + j) + 0.2 * (nb_rng_uniform(&r) - 0.5);
        s[7] = sin(ph) > 0 ? -1.0 : 1.0;
        s[8] = sin(ph) < 0.2 ? -1.0 : 1.0;
        s[9] = 0.3 * sin(ph);
        s[10] = -0.1 + 0.02 * nb_rng_uniform(&r);
        s[11] = -0.3 * sin(ph);
        s[12] = 0.1 + 0.02 * nb_rng_uniform(&r);
        s[13] = 0.95 + 0.05 * cos(2 * ph);
        s[14] = 1.2 + 0.4 * sin(ph + 0.3);
        s[15] = 0.2 * sin(ph + 1.0);
        s[16] = 0.12 * sin(ph + 0.4);             /* roll */
        s[17] = 0.05 + 0.08 * cos(2 * ph);        /* pitch */
        s[18] = 1.3 * sin(t / 400.0);             /* yaw: a slow turn both ways */
        if (t % 97 == 50) for (j = 0; j < NS; j++) s[j] *= 40.0;   /* saturating */
        if (t % 131 == 7) s[14] = 1e6;
    }
    return v;
}

/* Closed loop: the library controller drives the Bullet biped; returns the sensors it saw at each
 * tick (n ticks of NS doubles; *n_out may be smaller if the physics diverged). */
static double *biped_sequence(const nb_genome *g, int n, int *n_out, nb_controller_scales *sc_out)
{
    nb_morph m;
    nb_biped_config bc;
    nb_biped *b = NULL;
    nb_controller *c = NULL;
    nb_controller_state *st = NULL;
    void *mem;
    double *v = (double *)malloc((size_t)n * NS * sizeof *v), tg[NB_CTRL_COUNT];
    char msg[256];
    int t, k, spt;
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_controller_scales_for(&m, sc_out, msg, sizeof msg), NB_OK);
    nb_biped_config_default(&bc);
    ck_assert_msg(nb_biped_create(&m, &bc, &b, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_int_eq(nb_controller_create(g, &c, msg, sizeof msg), NB_OK);
    mem = malloc(nb_controller_state_size(c));
    ck_assert_int_eq(nb_controller_state_init(c, sc_out, mem, nb_controller_state_size(c), &st, msg, sizeof msg), NB_OK);
    spt = (int)floor(0.07 / nb_biped_dt(b) + 0.5);
    for (t = 0; t < n; t++) {
        nb_biped_sensors s;
        ck_assert_int_eq(nb_biped_sensors_get(b, &s, NULL, 0), NB_OK);
        memcpy(v + (size_t)t * NS, &s, sizeof s);
        if (nb_controller_step(st, &s, tg, NULL, 0) != NB_OK || nb_biped_set_targets(b, tg, NULL, 0) != NB_OK) break;
        for (k = 0; k < spt; k++)
            if (nb_biped_step(b, NULL, 0) != NB_OK) break;
        if (k < spt) { t++; break; }
    }
    *n_out = t;
    free(mem);
    nb_controller_destroy(c);
    nb_biped_destroy(b);
    return v;
}

/* ---------------------------------------------------------------- reference and exported runs */

/* Per tick 8 doubles: the step's status (0 ok, else nonzero) and the 7 targets (the targets buffer
 * persists, so a refused tick repeats the previous targets). reset_at: tick before which the
 * state is reset (-1: never). */
static double g_filter_tau = 0;   /* the output filter of library_run and build_exported (0 = none) */
static double g_clock_hz = 0;     /* the clock of library_run and build_exported (0 = none) */
static int g_clock_reset = 0;     /* phase resetting in library_run and build_exported (0 = a free clock) */

static double *library_run(const nb_genome *g, const nb_controller_scales *sc, const double *seq, int n, int reset_at)
{
    nb_controller *c = NULL;
    nb_controller_state *st = NULL;
    double *out = (double *)malloc((size_t)n * 8 * sizeof *out), tg[NB_CTRL_COUNT] = {0};
    void *mem;
    char msg[256];
    int t;
    ck_assert_msg(nb_controller_create(g, &c, msg, sizeof msg) == NB_OK, "%s", msg);
    mem = malloc(nb_controller_state_size(c));
    ck_assert_msg(nb_controller_state_init(c, sc, mem, nb_controller_state_size(c), &st, msg, sizeof msg) == NB_OK,
                  "%s", msg);
    ck_assert_msg(nb_controller_state_set_filter(st, g_filter_tau, 0.07, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_msg(nb_controller_state_set_clock(st, g_clock_hz, 0.07, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_msg(nb_controller_state_set_clock_reset(st, g_clock_reset, msg, sizeof msg) == NB_OK, "%s", msg);
    for (t = 0; t < n; t++) {
        nb_biped_sensors s;
        if (t == reset_at) nb_controller_state_reset(st);
        memcpy(&s, seq + (size_t)t * NS, sizeof s);
        out[8 * t] = nb_controller_step(st, &s, tg, NULL, 0) == NB_OK ? 0.0 : 1.0;
        memcpy(out + 8 * t + 1, tg, sizeof tg);
    }
    free(mem);
    nb_controller_destroy(c);
    return out;
}

/* The driver: reads "scales[3] n reset_at" then n*NSEQ (19) sensor doubles, of which the exported
 * code reads the first NSEN (16, 19 with the vestibular sense: its sensor struct); runs it on a
 * caller-owned state (array API), on the static state (struct API) and on a second state
 * interleaved with a throw-away third one (reentrancy); all three must agree exactly (else exit 3);
 * writes n*8 doubles as library_run does. P(x) pastes the prefix. */
static const char *k_driver =
    "#include HDR\n"
    "#include <stdio.h>\n"
    "#include <stdlib.h>\n"
    "#include <string.h>\n"
    "#define CAT2(a, b) a##b\n"
    "#define CAT(a, b) CAT2(a, b)\n"
    "#define P(x) CAT(PFX, x)\n"
    "#define NSEN (int)(sizeof(P(sensors)) / sizeof(P(real)))\n"
    "int main(int argc, char **argv)\n"
    "{\n"
    "    FILE *fi, *fo;\n"
    "    double hdr[5], v[NSEQ];\n"
    "    P(real) a[NSEN], t1[7] = {0}, t2[7] = {0}, t3[7] = {0}, junk[7];\n"
    "    P(scales) sc;\n"
    "    P(sensors) s;\n"
    "    static P(state) st1, st2, st3;\n"
    "    long n, t, reset_at;\n"
    "    int i, r1, r2, r3;\n"
    "    if (argc != 3 || !(fi = fopen(argv[1], \"rb\")) || !(fo = fopen(argv[2], \"wb\"))) return 2;\n"
    "    if (fread(hdr, sizeof(double), 5, fi) != 5) return 2;\n"
    "    sc.waist_height = (P(real))hdr[0]; sc.speed = (P(real))hdr[1]; sc.length = (P(real))hdr[2];\n"
    "    n = (long)hdr[3]; reset_at = (long)hdr[4];\n"
    "    P(state_reset)(&st1); P(reset)();\n"
    "    for (t = 0; t < n; t++) {\n"
    "        double o[8];\n"
    "        if (fread(v, sizeof(double), NSEQ, fi) != NSEQ) return 2;\n"
    "        for (i = 0; i < NSEN; i++) a[i] = (P(real))v[i];\n"
    "        memcpy(&s, a, sizeof s);\n"
    "        if (t == reset_at) { P(state_reset)(&st1); P(reset)(); memset(&st2, 0, sizeof st2); }\n"
    "        r1 = P(state_step_array)(&st1, a, &sc, t1);\n"
    "        r2 = P(step)(&s, &sc, t2);\n"
    "        P(state_step)(&st3, &s, &sc, junk);\n"
    "        r3 = P(state_step)(&st2, &s, &sc, t3);\n"
    "        if (r1 != r2 || r1 != r3 || memcmp(t1, t2, sizeof t1) || memcmp(t1, t3, sizeof t1)) return 3;\n"
    "        o[0] = r1 ? 1.0 : 0.0;\n"
    "        for (i = 0; i < 7; i++) o[1 + i] = (double)t1[i];\n"
    "        if (fwrite(o, sizeof(double), 8, fo) != 8) return 2;\n"
    "    }\n"
    "    return fclose(fo) != 0;\n"
    "}\n";

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    ck_assert_int_eq((int)fwrite(text, 1, strlen(text), f), (int)strlen(text));
    ck_assert_int_eq(fclose(f), 0);
}

static int run(const char *cmd)
{
    int rc = system(cmd);
    if (rc != 0) fprintf(stderr, "command failed (%d): %s\n", rc, cmd);
    return rc;
}

/* Exports g with prefix/precision, compiles driver + controller strictly; returns the binary path. */
static const char *build_exported(const nb_genome *g, const char *prefix, nb_export_precision prec, const char *tag)
{
    static char bin[256];
    char cmd[2048], msg[256], cpath[256], hpath[256], hname[64];
    nb_export_options o;
    nb_export_options_default(&o);
    o.prefix = prefix;
    o.precision = prec;
    o.filter_tau_s = g_filter_tau;
    o.clock_hz = g_clock_hz;
    o.clock_reset = g_clock_reset;
    snprintf(hname, sizeof hname, "%s_ctl.h", tag);
    snprintf(cpath, sizeof cpath, "%s/%s_ctl.c", nb_test_dir(), tag);
    snprintf(hpath, sizeof hpath, "%s/%s", nb_test_dir(), hname);
    ck_assert_msg(nb_controller_export_c(g, cpath, hpath, &o, msg, sizeof msg) == NB_OK, "%s", msg);
    write_text(nb_test_in_dir("driver.c"), k_driver);
    snprintf(bin, sizeof bin, "%s/%s_drv", nb_test_dir(), tag);
    snprintf(cmd, sizeof cmd,
             "cc -std=c99 -Wall -Wextra -Werror -pedantic -O2 '-DHDR=\"%s\"' -DPFX=%s -DNSEQ=%d "
             "-I'%s' '%s/driver.c' '%s' -o '%s' -lm",
             hname, prefix, NS, nb_test_dir(), nb_test_dir(), cpath, bin);
    ck_assert_int_eq(run(cmd), 0);
    return bin;
}

static double *exported_run(const char *bin, const nb_controller_scales *sc, const double *seq, int n, int reset_at)
{
    double hdr[5] = {sc->waist_height, sc->speed, sc->length, (double)n, (double)reset_at};
    double *out = (double *)malloc((size_t)n * 8 * sizeof *out);
    char cmd[1024];
    FILE *f = fopen(nb_test_in_dir("seq.bin"), "wb");
    ck_assert_ptr_nonnull(f);
    ck_assert_int_eq((int)fwrite(hdr, sizeof(double), 5, f), 5);
    ck_assert_int_eq((int)fwrite(seq, sizeof(double), (size_t)n * NS, f), n * NS);
    ck_assert_int_eq(fclose(f), 0);
    snprintf(cmd, sizeof cmd, "'%s' '%s' '%s'", bin, nb_test_in_dir("seq.bin"), nb_test_in_dir("out.bin"));
    ck_assert_int_eq(run(cmd), 0);
    f = fopen(nb_test_in_dir("out.bin"), "rb");
    ck_assert_ptr_nonnull(f);
    ck_assert_int_eq((int)fread(out, sizeof(double), (size_t)n * 8, f), n * 8);
    fclose(f);
    return out;
}

static void first_diff(const double *a, const double *b, int n)
{
    int t, j;
    for (t = 0; t < n; t++)
        for (j = 0; j < 8; j++)
            if (a[8 * t + j] != b[8 * t + j]) {
                fprintf(stderr, "first difference: tick %d value %d: %.17g vs %.17g\n", t, j, a[8 * t + j], b[8 * t + j]);
                return;
            }
}

/* Max |a - b| over n ticks; statuses must agree exactly. */
static double max_diff(const double *a, const double *b, int n)
{
    double m = 0;
    int t, j;
    for (t = 0; t < n; t++) {
        ck_assert_msg(a[8 * t] == b[8 * t], "tick %d: status %g vs %g", t, a[8 * t], b[8 * t]);
        for (j = 1; j < 8; j++) {
            double d = fabs(a[8 * t + j] - b[8 * t + j]);
            if (d > m) m = d;
        }
    }
    return m;
}

/* ---------------------------------------------------------------- tests */

START_TEST(test_grown_genomes_are_complex)
{
    nb_genome *g = nb_test_grown_genome(11, 25);
    ck_assert_msg(is_recurrent_with_hidden(g), "test genome should have hidden neurons and recurrent links");
    ck_assert_int_gt(nb_genome_num_conns(g), 50);
    nb_genome_destroy(g);
}
END_TEST

START_TEST(test_double_bit_identical_synthetic)
{
    static const uint64_t seeds[3] = {11, 12, 13};
    int k, n = 3000;
    double *seq = synthetic_sequence(n, 5);
    /* a NaN tick: both refuse it and keep their state */
    seq[(size_t)1234 * NS + 3] = NAN;
    seq[(size_t)1500 * NS + 13] = INFINITY;
    for (k = 0; k < 4; k++) {
        nb_genome *g = k < 3 ? nb_test_grown_genome(seeds[k], 25) : minimal_genome(11, 4, 3);
        const char *bin = build_exported(g, "nbc_", NB_EXPORT_DOUBLE, "d");
        double *ref = library_run(g, &k_scales, seq, n, 2000);
        double *got = exported_run(bin, &k_scales, seq, n, 2000);
        ck_assert_double_eq(ref[8 * 1234], 1.0);
        ck_assert_double_eq(ref[8 * 1500], 1.0);
        if (memcmp(ref, got, (size_t)n * 8 * sizeof(double))) first_diff(ref, got, n);
        ck_assert_msg(memcmp(ref, got, (size_t)n * 8 * sizeof(double)) == 0,
                      "genome %d: exported double controller differs (max %.3g)", k, max_diff(ref, got, n));
        free(ref);
        free(got);
        nb_genome_destroy(g);
    }
    free(seq);
}
END_TEST

/* Closed loop on the Bullet biped, a plain genome and a vestibular one (the waist's angles as the
 * physics gives them, non-zero). */
START_TEST(test_double_bit_identical_biped)
{
    int gi;
    for (gi = 0; gi < 2; gi++) {
        const int ni = nb_controller_inputs_for(0, gi);
        nb_genome *g = nb_test_grown_genome_inputs(21, 25, ni);
        nb_controller_scales sc;
        int n = 0, t;
        double *seq = biped_sequence(g, 300, &n, &sc), tilt = 0;
        const char *bin = build_exported(g, "walker_", NB_EXPORT_DOUBLE, gi ? "bv" : "b");
        double *ref, *got;
        ck_assert_int_gt(n, 20);
        for (t = 0; t < n; t++) tilt = fmax(tilt, fabs(seq[(size_t)t * NS + 16]) + fabs(seq[(size_t)t * NS + 17]));
        ck_assert_msg(tilt > 1e-3, "the biped's waist never tilts (%g)", tilt);
        ref = library_run(g, &sc, seq, n, -1);
        got = exported_run(bin, &sc, seq, n, -1);
        ck_assert_msg(memcmp(ref, got, (size_t)n * 8 * sizeof(double)) == 0, "biped run, %d inputs: max diff %.3g", ni,
                      max_diff(ref, got, n));
        free(ref);
        free(got);
        free(seq);
        nb_genome_destroy(g);
    }
}
END_TEST

/* The output filter (trial output_tau_s): exported with the controller, bit for bit in double,
 * reset with it, and within the float bound in float32. */
START_TEST(test_filter_exported)
{
    int k, n = 3000;
    double *seq = synthetic_sequence(n, 7), worst = 0;
    g_filter_tau = 0.1;
    for (k = 0; k < 3; k++) {
        nb_genome *g = k < 2 ? nb_test_grown_genome(31 + (uint64_t)k, 25) : minimal_genome(11, 4, 9);
        const char *bin = build_exported(g, "nbc_", NB_EXPORT_DOUBLE, "fd");
        double *ref = library_run(g, &k_scales, seq, n, 1700), *got = exported_run(bin, &k_scales, seq, n, 1700);
        double *plain, d;
        if (memcmp(ref, got, (size_t)n * 8 * sizeof(double))) first_diff(ref, got, n);
        ck_assert_msg(memcmp(ref, got, (size_t)n * 8 * sizeof(double)) == 0,
                      "genome %d: exported filtered controller differs (max %.3g)", k, max_diff(ref, got, n));
        free(got);
        bin = build_exported(g, "nbc_", NB_EXPORT_FLOAT, "ff");
        got = exported_run(bin, &k_scales, seq, n, 1700);
        d = max_diff(ref, got, n);
        if (d > worst) worst = d;
        free(got);
        /* and the filter does something: the unfiltered targets differ */
        g_filter_tau = 0;
        plain = library_run(g, &k_scales, seq, n, 1700);
        g_filter_tau = 0.1;
        ck_assert_double_gt(max_diff(ref, plain, n), 1e-3);
        /* the first tick starts from the standing pose: y = pose + alpha (out - pose) */
        ck_assert_double_eq_tol(ref[1 + 3], 0.1 + (1 - exp(-0.7)) * (plain[1 + 3] - 0.1), 1e-15);
        free(plain);
        free(ref);
        nb_genome_destroy(g);
    }
    g_filter_tau = 0;
    fprintf(stderr, "filtered float export: worst %.3g\n", worst);
    ck_assert_double_lt(worst, 1e-5);
    free(seq);
}
END_TEST

/* float32: weights, activations and expf in float, sensors rounded to float. float's epsilon is
 * 1.2e-7; a weight rounded to float is off by up to 6e-8 of itself, so a neuron's sum is off by
 * ~6e-8 x sum |w y| (here up to ~10), which the sigmoid's slope (<= 1/4) scales down, and the
 * recurrence carries along. Measured on these genomes and 3000-tick sequences (see the stderr line):
 * max |float - double| up to ~1.8e-6, typically ~1e-7 — so 1e-6 holds for most genomes but NOT for
 * every one; the test asserts the honest bound 1e-5 and that the typical (mean) error is < 1e-6. */
START_TEST(test_float_close_to_double)
{
    int k, n = 3000, over = 0;
    double worst = 0, mean_sum = 0;
    double *seq = synthetic_sequence(n, 9);
    for (k = 0; k < 6; k++) {
        nb_genome *g = k < 5 ? nb_test_grown_genome(31 + (uint64_t)k, 25) : minimal_genome(11, 4, 8);
        const char *bin = build_exported(g, "f_", NB_EXPORT_FLOAT, "f");
        double *ref = library_run(g, &k_scales, seq, n, 1000);
        double *got = exported_run(bin, &k_scales, seq, n, 1000);
        double d = max_diff(ref, got, n), mean = 0;
        int t, j;
        for (t = 0; t < n; t++)
            for (j = 1; j < 8; j++) mean += fabs(ref[8 * t + j] - got[8 * t + j]);
        mean /= 7.0 * n;
        fprintf(stderr, "float export, genome %d (%d neurons, %d conns): max %.3g, mean %.3g\n", k,
                nb_genome_num_nodes(g), nb_genome_num_conns(g), d, mean);
        if (d > worst) worst = d;
        if (d >= 1e-6) over++;
        mean_sum += mean;
        ck_assert_msg(d < 1e-5, "genome %d: float export differs by %.3g", k, d);
        ck_assert_msg(mean < 1e-6, "genome %d: float export's mean error %.3g", k, mean);
        ck_assert_msg(d > 0, "float export should not be bit-identical to double (it would not be float)");
        free(ref);
        free(got);
        nb_genome_destroy(g);
    }
    fprintf(stderr, "float export: worst %.3g over 6 genomes x %d ticks, %d of 6 above 1e-6, mean %.3g\n", worst, n,
            over, mean_sum / 6);
    free(seq);
}
END_TEST

/* Connections from node `node` (a clock input is node 2 + 11 or 2 + 12). */
static int conns_from(const nb_genome *g, int node)
{
    int i, k = 0;
    nb_conn_info c;
    for (i = 0; i < nb_genome_num_conns(g); i++) {
        nb_genome_conn(g, i, &c, NULL, 0);
        k += c.from == node;
    }
    return k;
}

/* seq (n ticks) with the waist's angles 0 (a non-finite one kept: that tick is still refused). Caller frees. */
static double *without_angles(const double *seq, int n)
{
    double *v = (double *)malloc((size_t)n * NS * sizeof *v);
    int t, j;
    memcpy(v, seq, (size_t)n * NS * sizeof *v);
    for (t = 0; t < n; t++)
        for (j = 16; j < NS; j++)
            if (isfinite(v[(size_t)t * NS + j])) v[(size_t)t * NS + j] = 0.0;
    return v;
}

/* The loop the clock and vestibular tests share: four genomes of ni inputs (13: the clock; 14: the
 * vestibular sense; 16: both), connected from every clock and vestibular input (two grown ones also
 * with hidden neurons and recurrent links; with a clock, the last with clock_hz 0, which the library
 * allows), exported with g_filter_tau and g_clock_reset, run on seq (n ticks, a refused NaN tick at
 * 900, a reset at 1700) against nb_controller_step: the same bits in double, within the float bound
 * in float32. Then the clock and the waist's angles are shown not idle: with the clock held (reset 0)
 * or, with resetting, with a free clock, the targets differ, and with the angles 0 they differ.
 * Returns the worst float difference. */
static double check_exports(const double *seq, int n, uint64_t seed, int ni, const char *prefix, const char *label)
{
    const int reset = g_clock_reset;
    char tag[8];
    double worst = 0, *flat = NULL;
    int k, clock = -1, vest = -1, gated = -1, vi, gfirst;
    ck_assert_int_eq(nb_controller_inputs_layout_gated(ni, &clock, &vest, &gated, NULL, 0), NB_OK);
    vi = NB_CONTROLLER_NUM_INPUTS + (clock ? NB_CONTROLLER_NUM_CLOCK_INPUTS : 0);
    gfirst = ni - NB_CONTROLLER_NUM_GATED_INPUTS - (vest ? NB_CONTROLLER_NUM_VESTIBULAR_INPUTS : 0);
    ck_assert_msg(clock || vest, "%d inputs: neither a clock nor the vestibular sense", ni);
    ck_assert_msg(clock || !reset, "%d inputs: no clock to reset", ni);
    if (vest) flat = without_angles(seq, n);
    for (k = 0; k < 4; k++) {
        const double hz = clock && k < 3 ? 0.9 : 0.0;
        nb_genome *g = k < 2 ? nb_test_grown_genome_inputs(seed + (uint64_t)k, 25, ni) : minimal_genome(ni, 4, seed / 10 + (uint64_t)k);
        const char *bin;
        double *ref, *got, *other, d, mean = 0;
        int t, j;
        ck_assert_int_eq(nb_genome_num_inputs(g), ni);
        if (clock) {
            ck_assert_int_gt(conns_from(g, 2 + NB_CONTROLLER_NUM_INPUTS), 0);
            ck_assert_int_gt(conns_from(g, 2 + NB_CONTROLLER_NUM_INPUTS + 1), 0);
        }
        for (j = 0; vest && j < NB_CONTROLLER_NUM_VESTIBULAR_INPUTS; j++)   /* after the clock's, before any gated ones */
            ck_assert_msg(conns_from(g, 2 + vi + j) > 0, "genome %d: no link from vestibular input %d", k, vi + j);
        for (j = gfirst; gated && j < ni; j++)
            ck_assert_msg(conns_from(g, 2 + j) > 0, "genome %d: no link from gated input %d", k, j);
        if (k < 2) ck_assert_msg(is_recurrent_with_hidden(g), "genome %d: no hidden neuron or no recurrent link", k);
        g_clock_hz = hz;
        snprintf(tag, sizeof tag, "%.1sd", prefix);
        bin = build_exported(g, prefix, NB_EXPORT_DOUBLE, tag);
        ref = library_run(g, &k_scales, seq, n, 1700);
        got = exported_run(bin, &k_scales, seq, n, 1700);
        ck_assert_double_eq(ref[8 * 900], 1.0);
        if (memcmp(ref, got, (size_t)n * 8 * sizeof(double))) first_diff(ref, got, n);
        ck_assert_msg(memcmp(ref, got, (size_t)n * 8 * sizeof(double)) == 0,
                      "genome %d (%s, %d inputs, clock %g Hz): exported double controller differs (max %.3g)", k, label, ni, hz,
                      max_diff(ref, got, n));
        free(got);
        snprintf(tag, sizeof tag, "%.1sf", prefix);
        bin = build_exported(g, prefix, NB_EXPORT_FLOAT, tag);
        got = exported_run(bin, &k_scales, seq, n, 1700);
        d = max_diff(ref, got, n);
        for (t = 0; t < n; t++)
            for (j = 1; j < 8; j++) mean += fabs(ref[8 * t + j] - got[8 * t + j]);
        mean /= 7.0 * n;
        fprintf(stderr, "%s float export, genome %d (%d inputs, %d neurons, %d conns, %g Hz): max %.3g, mean %.3g\n", label, k,
                ni, nb_genome_num_nodes(g), nb_genome_num_conns(g), hz, d, mean);
        ck_assert_msg(d < 1e-5, "genome %d: %s float export differs by %.3g", k, label, d);
        ck_assert_msg(mean < 1e-6, "genome %d: %s float export's mean error %.3g", k, label, mean);
        if (d > worst) worst = d;
        free(got);
        if (reset || hz > 0) {   /* not idle: a held clock (or a free one, with resetting) gives other targets */
            if (reset) g_clock_reset = 0; else g_clock_hz = 0;
            other = library_run(g, &k_scales, seq, n, 1700);
            g_clock_reset = reset;
            g_clock_hz = hz;
            ck_assert_double_gt(max_diff(ref, other, n), 1e-3);
            free(other);
        }
        if (vest) {   /* nor the angles: with them 0, other targets */
            other = library_run(g, &k_scales, flat, n, 1700);
            ck_assert_msg(max_diff(ref, other, n) > 1e-3, "genome %d: the waist's angles change nothing", k);
            free(other);
        }
        free(ref);
        nb_genome_destroy(g);
    }
    g_clock_hz = 0;
    free(flat);
    fprintf(stderr, "%s float export: worst %.3g\n", label, worst);
    return worst;
}

/* The clock (issue 13): check_exports with the output filter on a synthetic sequence, 13-input genomes
 * and 16-input ones (the clock and the vestibular sense). */
START_TEST(test_clock_exported)
{
    int n = 3200;
    double *seq = synthetic_sequence(n, 11);
    seq[(size_t)900 * NS + 5] = NAN;   /* refused: neither clock moves on */
    g_filter_tau = 0.1;
    check_exports(seq, n, 51, nb_controller_inputs_for(1, 0), "clk_", "clocked");
    check_exports(seq, n, 71, nb_controller_inputs_for(1, 1), "vc_", "clocked vestibular");
    g_filter_tau = 0;
    free(seq);
}
END_TEST

/* The vestibular sense (trial.vestibular): check_exports with the output filter on 14-input genomes
 * (no clock), a synthetic sequence whose NaN tick is a waist angle's (the export checks them too). */
START_TEST(test_vestibular_exported)
{
    int n = 3200;
    double *seq = synthetic_sequence(n, 17), worst;
    seq[(size_t)900 * NS + 17] = NAN;
    g_filter_tau = 0.1;
    worst = check_exports(seq, n, 91, nb_controller_inputs_for(0, 1), "ves_", "vestibular");
    ck_assert_double_gt(worst, 0.0);   /* float is float */
    g_filter_tau = 0;
    free(seq);
}
END_TEST

/* The layout follows the input count (13 inputs: first non-input neuron 15), the clock's constants
 * are in the text, and the export refuses a clock exactly where nb_controller_state_set_clock does:
 * the same status for every (inputs, clock_hz, period_s) of a grid of edge values. */
START_TEST(test_clock_rules)
{
    static const double hzs[] = {0.0, -0.0, 0.9, 10.0, 10.000001, -0.1, NAN, INFINITY};
    static const double periods[] = {0.07, 1.0, 1.0000001, 0.0, -0.07, NAN};
    nb_genome *g11 = minimal_genome(NB_CONTROLLER_NUM_INPUTS, 4, 1), *g13 = minimal_genome((NB_CONTROLLER_NUM_INPUTS + NB_CONTROLLER_NUM_CLOCK_INPUTS), 4, 1);
    nb_export_options o;
    char msg[256] = "", *c = NULL, *h = NULL, want[64];
    size_t a, b;
    int gi, refused = 0;
    nb_export_options_default(&o);
    ck_assert_double_eq(o.clock_hz, 0.0);
    /* the layout and the constants */
    o.clock_hz = 0.9;
    ck_assert_msg(nb_controller_export_c_text(g13, &o, &c, &h, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_ptr_nonnull(strstr(h, "#define NBC_NUM_INPUTS 13 "));
    snprintf(want, sizeof want, "#define NBC_NUM_NEURONS %d ", nb_genome_num_nodes(g13));
    ck_assert_ptr_nonnull(strstr(h, want));
    ck_assert_ptr_nonnull(strstr(h, "#define NBC_CLOCK_HZ 0.9\n"));
    ck_assert_ptr_nonnull(strstr(h, "double clock_tick;"));
    ck_assert_ptr_nonnull(strstr(c, "#define NBC_FIRST 15 "));
    ck_assert_ptr_nonnull(strstr(c, "phi = 2.0 * NBC_PI * fmod(st->clock_tick * NBC_CLOCK_CYCLES, 1.0);"));
    ck_assert_ptr_nonnull(strstr(c, "in[12] = -cs;"));
    ck_assert_ptr_nonnull(strstr(c, "st->clock_tick = 0;"));
    nb_export_text_free(c);
    nb_export_text_free(h);
    o.clock_hz = 0;
    ck_assert_msg(nb_controller_export_c_text(g11, &o, &c, &h, msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_ptr_nonnull(strstr(h, "#define NBC_NUM_INPUTS 11 "));
    ck_assert_ptr_nonnull(strstr(c, "#define NBC_FIRST 13 "));
    ck_assert_ptr_null(strstr(h, "clock"));
    ck_assert_ptr_null(strstr(c, "clock"));
    nb_export_text_free(c);
    nb_export_text_free(h);
    /* a clock on an 11-input genome: refused, naming the input counts, nothing written */
    o.clock_hz = 0.9;
    ck_assert_int_eq(nb_controller_export_c(g11, nb_test_in_dir("clk11.c"), NULL, &o, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "clock_hz = 0.9") && strstr(msg, "11 inputs") && strstr(msg, "13 with it"), "%s", msg);
    ck_assert_int_eq(access(nb_test_in_dir("clk11.c"), F_OK), -1);
    ck_assert_int_eq(access(nb_test_in_dir("clk11.h"), F_OK), -1);
    ck_assert_int_eq(nb_controller_export_c_text(g11, &o, &c, &h, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(c);
    ck_assert_ptr_null(h);
    /* the same rules as the library's, for every input layout */
    for (gi = 0; gi < 4; gi++) {
        const int ni = nb_controller_inputs_for(gi & 1, gi >> 1);
        nb_genome *g = gi == 0 ? g11 : gi == 1 ? g13 : minimal_genome(ni, 4, 1);
        nb_controller *ctl = NULL;
        nb_controller_state *st = NULL;
        void *mem;
        ck_assert_int_eq(nb_controller_create(g, &ctl, msg, sizeof msg), NB_OK);
        mem = malloc(nb_controller_state_size(ctl));
        ck_assert_int_eq(nb_controller_state_init(ctl, &k_scales, mem, nb_controller_state_size(ctl), &st, msg, sizeof msg), NB_OK);
        for (a = 0; a < sizeof hzs / sizeof hzs[0]; a++)
            for (b = 0; b < sizeof periods / sizeof periods[0]; b++) {
                nb_status sl = nb_controller_state_set_clock(st, hzs[a], periods[b], NULL, 0), se;
                o.clock_hz = hzs[a];
                o.period_s = periods[b];
                se = nb_controller_export_c_text(g, &o, &c, &h, msg, sizeof msg);
                ck_assert_msg(se == sl, "%d inputs, clock_hz %g, period_s %g: library %d, export %d (%s)",
                              nb_genome_num_inputs(g), hzs[a], periods[b], (int)sl, (int)se, msg);
                snprintf(want, sizeof want, "NUM_INPUTS %d ", ni);
                if (se == NB_OK) ck_assert_msg(strstr(h, want) && !strstr(h, "clock_tick") == !(gi & 1), "%s", h);
                else {
                    ck_assert_msg(strstr(msg, "export: clock: clock_hz") || strstr(msg, "export: period_s"), "%s", msg);
                    ck_assert_ptr_null(c);
                    refused++;
                }
                nb_export_text_free(c);
                nb_export_text_free(h);
                c = h = NULL;
            }
        free(mem);
        nb_controller_destroy(ctl);
        if (gi > 1) nb_genome_destroy(g);
    }
    ck_assert_int_gt(refused, 80);
    nb_genome_destroy(g11);
    nb_genome_destroy(g13);
}
END_TEST

/* A stepping pattern for phase resetting: synthetic_sequence's values with contacts from a gait
 * whose cadence drifts (a stride of 10 to 22 ticks, never a multiple of the clock's period), each
 * foot lifted for part of each stride; every 301st tick both feet strike at once (the right's wins),
 * every 173rd the right contact reads exactly 0 (no strike, and no "up" before one). Returns the
 * sequence; *strikes_r / *strikes_l count the strikes each foot makes (as the library detects them). */
static double *stepping_sequence(int n, uint64_t seed, int *strikes_r, int *strikes_l, int *both)
{
    double *v = synthetic_sequence(n, seed), p = 0, prev[2] = {-1, -1};
    int t;
    *strikes_r = *strikes_l = *both = 0;
    for (t = 0; t < n; t++) {
        double *s = v + (size_t)t * NS, f;
        p += 1.0 / (16.0 + 6.0 * sin(t / 150.0));
        f = p - floor(p);
        s[7] = f >= 0.05 && f < 0.40 ? 1.0 : -1.0;
        s[8] = f >= 0.55 && f < 0.90 ? 1.0 : -1.0;
        if (t % 301 == 300) s[7] = s[8] = 1.0;         /* both up, then down together */
        if (t % 301 == 0 && t > 0) s[7] = s[8] = -1.0;
        if (t % 173 == 172) s[7] = 0.0;
        if (t % 97 == 50) { s[7] *= 40.0; s[8] *= 40.0; }   /* saturating, as synthetic_sequence */
        if (s[7] < 0 && prev[0] > 0) {
            (*strikes_r)++;
            if (s[8] < 0 && prev[1] > 0) (*both)++;
        } else if (s[8] < 0 && prev[1] > 0) (*strikes_l)++;
        prev[0] = s[7];
        prev[1] = s[8];
    }
    return v;
}

/* Phase resetting (trial.clock_reset; nb_export_options.clock_reset): check_exports with the filter
 * and foot strikes resetting the clock, on a stepping pattern of 3200 ticks (> 100 strikes of each
 * foot, some ticks where both strike), 13-input genomes and 16-input ones (with the vestibular sense). */
START_TEST(test_clock_reset_exported)
{
    int n = 3200, sr, sl, both;
    double *seq = stepping_sequence(n, 13, &sr, &sl, &both);
    ck_assert_int_gt(sr, 100);
    ck_assert_int_gt(sl, 100);
    ck_assert_int_gt(both, 5);
    seq[(size_t)900 * NS + 5] = NAN;   /* refused: neither the clock nor the contacts move on */
    g_filter_tau = 0.1;
    g_clock_reset = 1;
    check_exports(seq, n, 61, nb_controller_inputs_for(1, 0), "rst_", "reset clock");
    check_exports(seq, n, 81, nb_controller_inputs_for(1, 1), "vr_", "reset clock vestibular");
    g_filter_tau = 0;
    g_clock_reset = 0;
    free(seq);
}
END_TEST

/* Gated inputs (trial.gated_inputs, session 17): check_exports with the filter and phase resetting on the
 * stepping pattern, 25-input genomes (the clock) and 31-input ones (and the vestibular sense), every gated
 * input connected: the exported double controller gives the library's bits, the float one its bound. */
START_TEST(test_gated_exported)
{
    int n = 3200, sr, sl, both;
    double *seq = stepping_sequence(n, 19, &sr, &sl, &both);
    seq[(size_t)900 * NS + 5] = NAN;
    g_filter_tau = 0.1;
    g_clock_reset = 1;
    check_exports(seq, n, 67, nb_controller_inputs_for_gated(1, 0, 1), "gt_", "gated");
    check_exports(seq, n, 87, nb_controller_inputs_for_gated(1, 1, 1), "gv_", "gated vestibular");
    g_filter_tau = 0;
    g_clock_reset = 0;
    free(seq);
}
END_TEST

/* The export refuses clock_reset exactly where nb_controller_state_set_clock_reset does (the same
 * status for 11- and 13-input genomes and on in {0, 1, 2, -1}), names the value and the input
 * count, writes nothing; with clock_reset 0 the text has no reset code (free-clock and 11-input
 * exports unchanged), with 1 it has the strike test and the state's offset and flags. */
START_TEST(test_clock_reset_rules)
{
    static const int ons[] = {0, 1, 2, -1};
    nb_genome *g11 = minimal_genome(NB_CONTROLLER_NUM_INPUTS, 4, 1), *g13 = minimal_genome((NB_CONTROLLER_NUM_INPUTS + NB_CONTROLLER_NUM_CLOCK_INPUTS), 4, 1);
    nb_export_options o;
    char msg[256] = "", *c = NULL, *h = NULL;
    size_t a;
    int gi, prec, refused = 0;
    nb_export_options_default(&o);
    ck_assert_int_eq(o.clock_reset, 0);
    for (gi = 0; gi < 4; gi++) {   /* every input layout: 11, 13, 14, 16 */
        const int ni = nb_controller_inputs_for(gi & 1, gi >> 1);
        nb_genome *g = gi == 0 ? g11 : gi == 1 ? g13 : minimal_genome(ni, 4, 1);
        nb_controller *ctl = NULL;
        nb_controller_state *st = NULL;
        void *mem;
        ck_assert_int_eq(nb_controller_create(g, &ctl, msg, sizeof msg), NB_OK);
        mem = malloc(nb_controller_state_size(ctl));
        ck_assert_int_eq(nb_controller_state_init(ctl, &k_scales, mem, nb_controller_state_size(ctl), &st, msg, sizeof msg), NB_OK);
        o.clock_hz = gi & 1 ? 0.9 : 0.0;
        for (a = 0; a < sizeof ons / sizeof ons[0]; a++) {
            nb_status sl = nb_controller_state_set_clock_reset(st, ons[a], NULL, 0), se;
            o.clock_reset = ons[a];
            se = nb_controller_export_c_text(g, &o, &c, &h, msg, sizeof msg);
            ck_assert_msg(se == sl, "%d inputs, clock_reset %d: library %d, export %d (%s)", nb_genome_num_inputs(g), ons[a],
                          (int)sl, (int)se, msg);
            if (se != NB_OK) {
                char want[64], counts[64];
                snprintf(want, sizeof want, "clock_reset = %d", ons[a]);
                snprintf(counts, sizeof counts, "%d inputs, none for the clock (%d with it)", ni, ni + 2);
                ck_assert_msg(strstr(msg, "export: clock reset: ") && strstr(msg, want), "%s", msg);
                if (ons[a] == 1) ck_assert_msg(strstr(msg, counts), "%s", msg);
                ck_assert_ptr_null(c);
                ck_assert_ptr_null(h);
                refused++;
            }
            nb_export_text_free(c);
            nb_export_text_free(h);
            c = h = NULL;
        }
        free(mem);
        nb_controller_destroy(ctl);
        if (gi > 1) nb_genome_destroy(g);
    }
    ck_assert_int_eq(refused, 10);   /* 2 and -1 for all four, 1 for the 11- and 14-input genomes */
    /* refused on an 11-input genome: nothing written */
    o.clock_hz = 0;
    o.clock_reset = 1;
    ck_assert_int_eq(nb_controller_export_c(g11, nb_test_in_dir("rst11.c"), NULL, &o, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(access(nb_test_in_dir("rst11.c"), F_OK), -1);
    ck_assert_int_eq(access(nb_test_in_dir("rst11.h"), F_OK), -1);
    /* the text: reset code only with clock_reset 1, in both precisions */
    o.clock_hz = 0.9;
    for (prec = 0; prec < 2; prec++) {
        o.precision = prec ? NB_EXPORT_FLOAT : NB_EXPORT_DOUBLE;
        o.clock_reset = 0;
        ck_assert_msg(nb_controller_export_c_text(g13, &o, &c, &h, msg, sizeof msg) == NB_OK, "%s", msg);
        ck_assert_ptr_null(strstr(c, "foot_up"));
        ck_assert_ptr_null(strstr(c, "clock_offset"));
        ck_assert_ptr_null(strstr(h, "foot_up"));
        ck_assert_ptr_null(strstr(h, "CLOCK_RESET"));
        ck_assert_ptr_null(strstr(h, "clock_offset"));
        nb_export_text_free(c);
        nb_export_text_free(h);
        o.clock_reset = 1;
        ck_assert_msg(nb_controller_export_c_text(g13, &o, &c, &h, msg, sizeof msg) == NB_OK, "%s", msg);
        ck_assert_ptr_nonnull(strstr(h, "#define NBC_CLOCK_RESET 1\n"));
        ck_assert_ptr_nonnull(strstr(h, "int foot_up[2];"));
        ck_assert_ptr_nonnull(strstr(h, prec ? "unsigned long long clock_offset;" : "double clock_offset;"));
        ck_assert_ptr_nonnull(strstr(c, "if (s->contact[0] < 0 && st->foot_up[0])"));
        ck_assert_ptr_nonnull(strstr(c, prec ? "st->clock_offset = 0x8000000000000000ULL;" : "st->clock_offset = 0.5;"));
        ck_assert_ptr_nonnull(strstr(c, prec ? "ph = st->clock_offset + st->clock_tick * NBC_CLOCK_STEP;"
                                             : "phi = 2.0 * NBC_PI * fmod(st->clock_offset + st->clock_tick * NBC_CLOCK_CYCLES, 1.0);"));
        ck_assert_ptr_nonnull(strstr(c, "st->foot_up[0] = st->foot_up[1] = 0;"));
        nb_export_text_free(c);
        nb_export_text_free(h);
    }
    nb_genome_destroy(g11);
    nb_genome_destroy(g13);
}
END_TEST

/* The vestibular sense's layout: a 14- or 16-input genome's export has the 19-value sensor struct and
 * array (NUM_SENSORS 19, waist_angles last), the vestibular inputs last (the left's roll and yaw
 * negated), the first non-input neuron at 2 + inputs; an 11- or 13-input genome's has neither (the
 * 16-value layout of before). Clock options on a 14-input genome are refused naming its count; input
 * counts between the layouts are refused naming them. */
START_TEST(test_vestibular_rules)
{
    static const int bad_counts[] = {12, 15, 17, 19};
    nb_export_options o;
    char msg[256] = "", *c = NULL, *h = NULL, want[96];
    size_t a;
    int gi, prec;
    nb_export_options_default(&o);
    for (gi = 0; gi < 4; gi++)
        for (prec = 0; prec < 2; prec++) {
            const int clock = gi & 1, vest = gi >> 1, ni = nb_controller_inputs_for(clock, vest), vi = ni - 3;
            nb_genome *g = minimal_genome(ni, 4, 5);
            o.precision = prec ? NB_EXPORT_FLOAT : NB_EXPORT_DOUBLE;
            o.clock_hz = clock ? 0.9 : 0.0;
            ck_assert_msg(nb_controller_export_c_text(g, &o, &c, &h, msg, sizeof msg) == NB_OK, "%d inputs: %s", ni, msg);
            snprintf(want, sizeof want, "#define NBC_NUM_SENSORS %d ", vest ? 19 : 16);
            ck_assert_msg(strstr(h, want), "%d inputs: %s", ni, h);
            snprintf(want, sizeof want, "#define NBC_NUM_INPUTS %d ", ni);
            ck_assert_msg(strstr(h, want), "%d inputs: %s", ni, h);
            snprintf(want, sizeof want, "#define NBC_FIRST %d ", 2 + ni);
            ck_assert_msg(strstr(c, want), "%d inputs", ni);
            if (vest) {
                ck_assert_ptr_nonnull(strstr(h, "    nbc_real waist_angles[3];"));
                ck_assert_ptr_nonnull(strstr(h, "com_vel[0..1], waist_angles[0..2]. */"));
                ck_assert_ptr_nonnull(strstr(h, "#define NBC_VESTIBULAR 1\n"));
                snprintf(want, sizeof want, "    in[%d] = s->waist_angles[0];", vi);
                ck_assert_msg(strstr(c, want), "%s", want);
                snprintf(want, sizeof want, "    in[%d] = -s->waist_angles[0];", vi);
                ck_assert_msg(strstr(c, want), "%s", want);
                snprintf(want, sizeof want, "    in[%d] = s->waist_angles[1];\n    in[%d] = -s->waist_angles[2];", vi + 1, vi + 2);
                ck_assert_msg(strstr(c, want), "%s", want);
                ck_assert_ptr_nonnull(strstr(c, "s.waist_angles[i] = a[16 + i];"));
                ck_assert_ptr_nonnull(strstr(c, "isfinite(s->waist_angles[i])"));
            } else {
                ck_assert_ptr_null(strstr(c, "waist_angles"));
                ck_assert_ptr_null(strstr(h, "waist_angles["));
                ck_assert_ptr_null(strstr(h, "VESTIBULAR"));
            }
            nb_export_text_free(c);
            nb_export_text_free(h);
            if (!clock) {   /* no clock to run or reset */
                o.clock_hz = 0.9;
                ck_assert_int_eq(nb_controller_export_c_text(g, &o, &c, &h, msg, sizeof msg), NB_ERR_INVALID_ARG);
                snprintf(want, sizeof want, "has %d inputs, none for the clock (%d with it)", ni, ni + 2);
                ck_assert_msg(strstr(msg, want), "%s", msg);
                ck_assert_ptr_null(c);
                o.clock_hz = 0;
                o.clock_reset = 1;
                ck_assert_int_eq(nb_controller_export_c_text(g, &o, &c, &h, msg, sizeof msg), NB_ERR_INVALID_ARG);
                ck_assert_msg(strstr(msg, want), "%s", msg);
                o.clock_reset = 0;
            }
            nb_genome_destroy(g);
        }
    o.precision = NB_EXPORT_DOUBLE;
    o.clock_hz = 0;
    for (a = 0; a < sizeof bad_counts / sizeof bad_counts[0]; a++) {
        nb_genome *g = minimal_genome(bad_counts[a], 4, 5);
        ck_assert_int_eq(nb_controller_export_c_text(g, &o, &c, &h, msg, sizeof msg), NB_ERR_INVALID_ARG);
        snprintf(want, sizeof want, "has %d and 4", bad_counts[a]);
        ck_assert_msg(strstr(msg, want) && strstr(msg, "14 with the vestibular sense, 16 with both"), "%s", msg);
        ck_assert_ptr_null(c);
        ck_assert_ptr_null(h);
        nb_genome_destroy(g);
    }
}
END_TEST

START_TEST(test_generated_text_shape)
{
    nb_genome *g = nb_test_grown_genome(11, 25);
    nb_export_options o;
    nb_controller_scales sc = {0.9, 1.5, 0.85};
    char *c = NULL, *h = NULL, msg[256], want[64];
    nb_export_options_default(&o);
    o.prefix = "robo_";
    o.scales = &sc;
    ck_assert_msg(nb_controller_export_c_text(g, &o, &c, &h, msg, sizeof msg) == NB_OK, "%s", msg);
    /* no library, only libm and stdint */
    ck_assert_ptr_null(strstr(c, "neatbiped/"));
    ck_assert_ptr_null(strstr(h, "#include"));
    ck_assert_ptr_nonnull(strstr(c, "#include \"robo_controller.h\""));
    ck_assert_ptr_nonnull(strstr(c, "#include <math.h>"));
    ck_assert_ptr_nonnull(strstr(h, "#ifndef ROBO_CONTROLLER_H"));
    snprintf(want, sizeof want, "#define ROBO_NUM_NEURONS %d ", nb_genome_num_nodes(g));
    ck_assert_ptr_nonnull(strstr(h, want));
    snprintf(want, sizeof want, "#define ROBO_NUM_CONNS %d\n", nb_genome_num_conns(g));
    ck_assert_ptr_nonnull(strstr(h, want));
    ck_assert_ptr_nonnull(strstr(h, "extern const robo_scales robo_default_scales;"));
    ck_assert_ptr_nonnull(strstr(c, "const robo_scales robo_default_scales = {9.0000000000000002e-01, "
                                    "1.5000000000000000e+00, 8.4999999999999998e-01};"));
    ck_assert_ptr_nonnull(strstr(c, "static const robo_real robo_w["));
    /* the library's exponential: libm's exp or lib/net's polynomial, emitted as robo_exp */
    ck_assert(strstr(c, "1.0 / (1.0 + exp(-sum))") || (strstr(c, "1.0 / (1.0 + robo_exp(-sum))") &&
                                                        strstr(c, "static double robo_exp(double x)")));
    nb_export_text_free(c);
    nb_export_text_free(h);
    o.precision = NB_EXPORT_FLOAT;
    o.scales = NULL;
    ck_assert_int_eq(nb_controller_export_c_text(g, &o, &c, &h, msg, sizeof msg), NB_OK);
    ck_assert_ptr_nonnull(strstr(h, "typedef float robo_real;"));
    ck_assert_ptr_nonnull(strstr(c, "1.0f / (1.0f + expf(-sum))"));
    ck_assert_ptr_null(strstr(h, "default_scales"));
    /* a host with a decimal-comma locale gets the same source (not "9,0000e-01") */
    if (nb_test_decimal_comma("export in a decimal-comma locale")) {
        char *c2 = NULL, *h2 = NULL;
        ck_assert_int_eq(nb_controller_export_c_text(g, &o, &c2, &h2, msg, sizeof msg), NB_OK);
        nb_test_c_numeric();
        ck_assert_str_eq(c2, c);
        ck_assert_str_eq(h2, h);
        nb_export_text_free(c2);
        nb_export_text_free(h2);
    }
    nb_export_text_free(c);
    nb_export_text_free(h);
    nb_genome_destroy(g);
}
END_TEST

/* Two controllers with different prefixes link into one program; the default header name follows
 * the header path; the generated code is clean under a microcontroller project's stricter warnings
 * (-Wconversion -Wdouble-promotion ...); the header compiles as C++ too (extern "C"). */
START_TEST(test_two_prefixes_link_together)
{
    nb_genome *g1 = nb_test_grown_genome(11, 10), *g2 = minimal_genome(11, 4, 2),
              *g3 = nb_test_grown_genome_inputs(12, 10, (NB_CONTROLLER_NUM_INPUTS + NB_CONTROLLER_NUM_CLOCK_INPUTS)),
              *g4 = nb_test_grown_genome_inputs(14, 10, nb_controller_inputs_for(1, 1)),
              *g5 = nb_test_grown_genome_inputs(15, 10, nb_controller_inputs_for(0, 1));
    char msg[256], cmd[2048];
    const char *main_c =
        "#include \"a.h\"\n#include \"b.h\"\n"
        "int main(void)\n{\n"
        "    a_sensors s = {{0}, {-1, -1}, {{0}}, 1, {0}};\n"
        "    a_scales sc = {1, 1, 1};\n"
        "    b_real s2[B_NUM_SENSORS] = {0, 0, 0, 0, 0, 0, 0, -1, -1, 0, 0, 0, 0, 1, 0, 0};\n"
        "    b_scales sc2 = {1, 1, 1};\n"
        "    a_real t[7];\n"
        "    b_real u[7];\n"
        "    if (a_step(&s, &sc, t) != 0) return 1;\n"
        "    if (b_step_array(s2, &sc2, u) != 0) return 1;\n"
        "    sc.speed = 0;\n"
        "    if (a_step(&s, &sc, t) != -2) return 1;\n"
        "    if (a_step(0, &sc, t) != -1) return 1;\n"
        "    return !(t[0] >= 0 && t[0] <= 1 && u[6] > 0 && u[6] < 1);\n"
        "}\n";
    nb_export_options o;
    nb_export_options_default(&o);
    o.prefix = "a_";
    ck_assert_msg(nb_controller_export_c(g1, nb_test_in_dir("a.c"), NULL, &o, msg, sizeof msg) == NB_OK, "%s", msg);
    o.prefix = "b_";
    o.precision = NB_EXPORT_FLOAT;
    ck_assert_msg(nb_controller_export_c(g2, nb_test_in_dir("b.c"), nb_test_in_dir("b.h"), &o, msg, sizeof msg) == NB_OK, "%s", msg);
    /* clocked 13-input controllers, float and double, with the filter: the same strict warnings */
    o.prefix = "c_";
    o.clock_hz = 0.9;
    o.filter_tau_s = 0.1;
    ck_assert_msg(nb_controller_export_c(g3, nb_test_in_dir("c.c"), NULL, &o, msg, sizeof msg) == NB_OK, "%s", msg);
    o.prefix = "d_";
    o.precision = NB_EXPORT_DOUBLE;
    ck_assert_msg(nb_controller_export_c(g3, nb_test_in_dir("d.c"), NULL, &o, msg, sizeof msg) == NB_OK, "%s", msg);
    /* and with phase resetting, double and float */
    o.prefix = "e_";
    o.clock_reset = 1;
    ck_assert_msg(nb_controller_export_c(g3, nb_test_in_dir("e.c"), NULL, &o, msg, sizeof msg) == NB_OK, "%s", msg);
    o.prefix = "f_";
    o.precision = NB_EXPORT_FLOAT;
    ck_assert_msg(nb_controller_export_c(g3, nb_test_in_dir("f.c"), NULL, &o, msg, sizeof msg) == NB_OK, "%s", msg);
    /* with the vestibular sense: the clock, resetting and the filter in float; alone in double */
    o.prefix = "g_";
    ck_assert_msg(nb_controller_export_c(g4, nb_test_in_dir("g.c"), NULL, &o, msg, sizeof msg) == NB_OK, "%s", msg);
    o.prefix = "h_";
    o.precision = NB_EXPORT_DOUBLE;
    o.clock_hz = 0;
    o.clock_reset = 0;
    ck_assert_msg(nb_controller_export_c(g5, nb_test_in_dir("h.c"), NULL, &o, msg, sizeof msg) == NB_OK, "%s", msg);
    write_text(nb_test_in_dir("main.c"), main_c);
    snprintf(cmd, sizeof cmd,
             "cd '%s' && cc -std=c99 -Wall -Wextra -Werror -pedantic -Wconversion -Wshadow -Wdouble-promotion "
             "-Wmissing-prototypes -Wstrict-prototypes -Wcast-qual -c a.c b.c c.c d.c e.c f.c g.c h.c && "
             "cc -std=c99 -Wall -Wextra -Werror -pedantic main.c a.o b.o -o two -lm && ./two && "
             "{ ! command -v c++ >/dev/null || { c++ -Wall -Wextra -Werror -x c++ -fsyntax-only a.h && "
             "c++ -Wall -Wextra -Werror -x c++ -fsyntax-only c.h && c++ -Wall -Wextra -Werror -x c++ -fsyntax-only f.h && "
             "c++ -Wall -Wextra -Werror -x c++ -fsyntax-only g.h; }; }",
             nb_test_dir());
    ck_assert_int_eq(run(cmd), 0);
    nb_genome_destroy(g1);
    nb_genome_destroy(g2);
    nb_genome_destroy(g3);
    nb_genome_destroy(g4);
    nb_genome_destroy(g5);
}
END_TEST

START_TEST(test_step_does_not_allocate)
{
    nb_genome *g = nb_test_grown_genome(11, 25);
    nb_controller *c = NULL;
    nb_controller_state *st = NULL;
    static double mem[4096];
    double *seq = synthetic_sequence(500, 3), tg[NB_CTRL_COUNT];
    char msg[256];
    long before;
    int t, bad = 0;
    ck_assert_int_eq(nb_controller_create(g, &c, msg, sizeof msg), NB_OK);
    ck_assert_uint_le(nb_controller_state_size(c), sizeof mem);
    ck_assert_int_eq(nb_controller_state_init(c, &k_scales, mem, sizeof mem, &st, msg, sizeof msg), NB_OK);
    before = nb_test_alloc_count();
    nb_test_alloc_fail_after(1); /* any allocation from here on would fail */
    for (t = 0; t < 500; t++) {
        nb_biped_sensors s;
        memcpy(&s, seq + (size_t)t * NS, sizeof s);
        bad += nb_controller_step(st, &s, tg, NULL, 0) != NB_OK; /* no ck_assert here: Check itself allocates */
        if (t == 250) nb_controller_state_reset(st);
    }
    nb_test_alloc_fail_after(0);
    ck_assert_int_eq(nb_test_alloc_count(), before);
    ck_assert_int_eq(bad, 0);
    nb_controller_destroy(c);
    nb_genome_destroy(g);
    free(seq);
}
END_TEST

START_TEST(test_bad_input)
{
    nb_genome *g10 = minimal_genome(10, 4, 1), *g = minimal_genome(11, 4, 1), *g5 = minimal_genome(11, 5, 1);
    nb_export_options o;
    nb_controller_scales bad = {1.0, NAN, 1.0};
    char msg[256] = "", *c = NULL, *h = NULL, buf[64];
    FILE *f;
    nb_export_options_default(&o);
    ck_assert_int_eq(nb_controller_export_c(g10, nb_test_in_dir("x.c"), NULL, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "11 inputs") && strstr(msg, "has 10 and 4"), "%s", msg);
    ck_assert_int_eq(access(nb_test_in_dir("x.c"), F_OK), -1);
    ck_assert_int_eq(access(nb_test_in_dir("x.h"), F_OK), -1);
    ck_assert_int_eq(nb_controller_export_c_text(g5, NULL, &c, &h, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "4 outputs") && strstr(msg, "has 11 and 5"), "%s", msg);
    ck_assert_ptr_null(c);
    ck_assert_ptr_null(h);
    /* unwritable paths: clear error naming the path; nothing half-written */
    ck_assert_int_eq(nb_controller_export_c(g, "/nonexistent-dir/ctl.c", NULL, NULL, msg, sizeof msg), NB_ERR_IO);
    ck_assert_msg(strstr(msg, "/nonexistent-dir/ctl.h") != NULL, "%s", msg);
    ck_assert_msg(strstr(msg, "No such file") != NULL, "%s", msg);
    /* the source exists already, the header cannot be written: the source is left unchanged */
    write_text(nb_test_in_dir("keep.c"), "old\n");
    ck_assert_int_eq(nb_controller_export_c(g, nb_test_in_dir("keep.c"), "/nonexistent-dir/keep.h", NULL, msg, sizeof msg),
                     NB_ERR_IO);
    f = fopen(nb_test_in_dir("keep.c"), "r");
    ck_assert_ptr_nonnull(f);
    ck_assert_ptr_nonnull(fgets(buf, sizeof buf, f));
    fclose(f);
    ck_assert_str_eq(buf, "old\n");
    /* a directory in the way of the header after the source was written to its temporary file */
    ck_assert_int_eq(mkdir(nb_test_in_dir("dir.h"), 0755), 0);
    ck_assert_int_eq(nb_controller_export_c(g, nb_test_in_dir("keep.c"), nb_test_in_dir("dir.h"), NULL, msg, sizeof msg), NB_ERR_IO);
    ck_assert_msg(strstr(msg, "dir.h") != NULL, "%s", msg);
    f = fopen(nb_test_in_dir("keep.c"), "r");
    ck_assert_ptr_nonnull(fgets(buf, sizeof buf, f));
    fclose(f);
    ck_assert_str_eq(buf, "old\n");
    /* the source's rename fails after the header's (a folder in the source's place): the old header
     * is put back, and no temporary file is left */
    ck_assert_int_eq(mkdir(nb_test_in_dir("src.c"), 0755), 0);
    write_text(nb_test_in_dir("src.h"), "OLD\n");
    ck_assert_int_eq(nb_controller_export_c(g, nb_test_in_dir("src.c"), NULL, NULL, msg, sizeof msg), NB_ERR_IO);
    ck_assert_msg(strstr(msg, "src.c") != NULL, "%s", msg);
    f = fopen(nb_test_in_dir("src.h"), "r");
    ck_assert_ptr_nonnull(f);
    ck_assert_ptr_nonnull(fgets(buf, sizeof buf, f));
    fclose(f);
    ck_assert_str_eq(buf, "OLD\n");
    {
        char cmd[600];
        snprintf(cmd, sizeof cmd, "test -z \"$(ls -A '%s' | grep -e tmp -e bak)\"", nb_test_in_dir(""));
        ck_assert_msg(system(cmd) == 0, "temporary files left in %s", nb_test_in_dir(""));
    }
    /* and with no header before: none after */
    remove(nb_test_in_dir("src.h"));
    ck_assert_int_eq(nb_controller_export_c(g, nb_test_in_dir("src.c"), NULL, NULL, msg, sizeof msg), NB_ERR_IO);
    ck_assert_int_eq(access(nb_test_in_dir("src.h"), F_OK), -1);
    /* a header that is a symlink stays that symlink; a FIFO in its place is refused (no hang) */
    write_text(nb_test_in_dir("real.h"), "OLD\n");
    ck_assert_int_eq(symlink("real.h", nb_test_in_dir("src.h")), 0);
    ck_assert_int_eq(nb_controller_export_c(g, nb_test_in_dir("src.c"), NULL, NULL, msg, sizeof msg), NB_ERR_IO);
    {
        char target[64];
        ssize_t n = readlink(nb_test_in_dir("src.h"), target, sizeof target - 1);
        ck_assert_int_eq((int)n, 6);
        target[n] = '\0';
        ck_assert_str_eq(target, "real.h");
    }
    remove(nb_test_in_dir("src.h"));
    ck_assert_int_eq(mkfifo(nb_test_in_dir("src.h"), 0644), 0);
    ck_assert_int_eq(nb_controller_export_c(g, nb_test_in_dir("src.c"), NULL, NULL, msg, sizeof msg), NB_ERR_IO);
    ck_assert_msg(strstr(msg, "not a regular file") != NULL, "%s", msg);
    remove(nb_test_in_dir("src.h"));
    /* bad options */
    o.prefix = "9lives_";
    ck_assert_int_eq(nb_controller_export_c_text(g, &o, &c, &h, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "9lives_") && strstr(msg, "identifier"), "%s", msg);
    o.prefix = "a-b";
    ck_assert_int_eq(nb_controller_export_c_text(g, &o, &c, &h, msg, sizeof msg), NB_ERR_INVALID_ARG);
    o.prefix = "";
    ck_assert_int_eq(nb_controller_export_c_text(g, &o, &c, &h, msg, sizeof msg), NB_ERR_INVALID_ARG);
    o.prefix = "ok_";
    o.scales = &bad;
    ck_assert_int_eq(nb_controller_export_c_text(g, &o, &c, &h, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_msg(strstr(msg, "speed nan") != NULL, "%s", msg);
    o.scales = NULL;
    o.precision = (nb_export_precision)7;
    ck_assert_int_eq(nb_controller_export_c_text(g, &o, &c, &h, msg, sizeof msg), NB_ERR_INVALID_ARG);
    o.precision = NB_EXPORT_DOUBLE;
    o.header_name = "evil\".h";
    ck_assert_int_eq(nb_controller_export_c_text(g, &o, &c, &h, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_controller_export_c(g, nb_test_in_dir("s.c"), nb_test_in_dir("s.c"), NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    /* the same file under two names (./, or a folder's own name again): refused before writing */
    {
        char two[1024];
        const char *d = nb_test_in_dir("");
        snprintf(two, sizeof two, "%s./s.c", d);
        ck_assert_int_eq(nb_controller_export_c(g, nb_test_in_dir("s.c"), two, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_msg(strstr(msg, "same file") != NULL, "%s", msg);
        /* DIR/../NAME/s.c where NAME is DIR's own last component */
        {
            char dir[512], *base;
            snprintf(dir, sizeof dir, "%s", d);
            dir[strlen(dir) - 1] = '\0';   /* drop the trailing '/' */
            base = strrchr(dir, '/');
            ck_assert_ptr_nonnull(base);
            snprintf(two, sizeof two, "%s/../%s/s.c", dir, base + 1);
        }
        ck_assert_int_eq(nb_controller_export_c(g, nb_test_in_dir("s.c"), two, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_msg(strstr(msg, "same file") != NULL, "%s", msg);
        /* two different files in one folder are fine */
        ck_assert_int_eq(nb_controller_export_c(g, nb_test_in_dir("u.c"), nb_test_in_dir("u_api.h"), NULL, msg, sizeof msg), NB_OK);
        remove(nb_test_in_dir("u.c"));
        remove(nb_test_in_dir("u_api.h"));
    }
    ck_assert_int_eq(nb_controller_export_c(NULL, nb_test_in_dir("s.c"), NULL, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_controller_export_c(g, NULL, NULL, NULL, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_controller_export_c_text(g, NULL, NULL, &h, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_null(c);
    ck_assert_ptr_null(h);
    ck_assert_int_eq(access(nb_test_in_dir("s.c"), F_OK), -1);
    nb_genome_destroy(g10);
    nb_genome_destroy(g5);
    nb_genome_destroy(g);
}
END_TEST

/* Every allocation of the exporter may fail: NB_ERR_NOMEM, no output, no leak (ASan checks). */
START_TEST(test_export_out_of_memory)
{
    nb_genome *g = nb_test_grown_genome(11, 10);
    char msg[256], *c, *h;
    long k;
    nb_status s = NB_ERR_NOMEM;
    for (k = 1; k < 200 && s != NB_OK; k++) {
        c = h = NULL;
        nb_test_alloc_fail_after(k);
        s = nb_controller_export_c(g, nb_test_in_dir("oom.c"), NULL, NULL, msg, sizeof msg);
        nb_test_alloc_fail_after(0);
        if (s != NB_OK) {
            ck_assert_msg(s == NB_ERR_NOMEM || s == NB_ERR_IO, "k=%ld: %s", k, msg);
            ck_assert_int_eq(access(nb_test_in_dir("oom.c"), F_OK), -1);
        }
        nb_test_alloc_fail_after(k);
        s = nb_controller_export_c_text(g, NULL, &c, &h, msg, sizeof msg);
        nb_test_alloc_fail_after(0);
        if (s != NB_OK) {
            ck_assert_int_eq(s, NB_ERR_NOMEM);
            ck_assert_ptr_null(c);
            ck_assert_ptr_null(h);
        }
        nb_export_text_free(c);
        nb_export_text_free(h);
    }
    ck_assert_int_eq(s, NB_OK);
    ck_assert_int_gt(k, 3);
    nb_genome_destroy(g);
}
END_TEST

/* The nbexport program: genome file in, compilable files out; bad genome file -> clear error. */
START_TEST(test_nbexport_program)
{
    const char *env = getenv("NB_BIN");
    nb_genome *g = nb_test_grown_genome(11, 10), *g10 = minimal_genome(10, 4, 1);
    char msg[256], cmd[2048], bin[600], cwd[512];
    ck_assert_ptr_nonnull(getcwd(cwd, sizeof cwd));
    if (!env) env = "build/bin";
    if (env[0] == '/') snprintf(bin, sizeof bin, "%s/nbexport", env);
    else snprintf(bin, sizeof bin, "%s/%s/nbexport", cwd, env);
    ck_assert_msg(access(bin, X_OK) == 0, "%s not built", bin);
    ck_assert_msg(nb_genome_save(g, nb_test_in_dir("g.json"), msg, sizeof msg) == NB_OK, "%s", msg);
    ck_assert_msg(nb_genome_save(g10, nb_test_in_dir("g10.json"), msg, sizeof msg) == NB_OK, "%s", msg);
    snprintf(cmd, sizeof cmd,
             "cd '%s' && '%s' g.json -o ctl.c --header ctl.h --prefix nbc_ --float --morph female-p50 >/dev/null"
             " && printf '#include \"ctl.h\"\\nint main(void){nbc_real t[7]; nbc_sensors s = {{0}, {-1, -1}, {{0}}, 1, {0}};"
             " return nbc_step(&s, &nbc_default_scales, t);}\\n' > m.c"
             " && cc -std=c99 -Wall -Wextra -Werror m.c ctl.c -o m -lm && ./m",
             nb_test_dir(), bin);
    ck_assert_int_eq(run(cmd), 0);
    ck_assert_int_eq(access(nb_test_in_dir("ctl.h"), F_OK), 0);
    /* wrong input count: exit status 1 and a message naming the file and the counts */
    snprintf(cmd, sizeof cmd, "'%s' '%s' -o '%s' 2>'%s'", bin, nb_test_in_dir("g10.json"), nb_test_in_dir("bad.c"), nb_test_in_dir("err.txt"));
    ck_assert_int_ne(system(cmd), 0);
    {
        char line[512] = "";
        FILE *f = fopen(nb_test_in_dir("err.txt"), "r");
        ck_assert_ptr_nonnull(f);
        ck_assert_ptr_nonnull(fgets(line, sizeof line, f));
        fclose(f);
        ck_assert_msg(strstr(line, "g10.json") && strstr(line, "11 inputs"), "%s", line);
    }
    ck_assert_int_eq(access(nb_test_in_dir("bad.c"), F_OK), -1);
    /* the clock: --clock-hz on a 13-input genome; refused on an 11-input one; by default the clock
     * (and the filter) a champion records, which --clock-hz overrides */
    {
        nb_genome *g13 = nb_test_grown_genome_inputs(13, 10, (NB_CONTROLLER_NUM_INPUTS + NB_CONTROLLER_NUM_CLOCK_INPUTS));
        nb_champion *ch = NULL;
        nb_trial_config tc;
        char *text = NULL, line[512] = "";
        size_t len;
        FILE *f;
        ck_assert_msg(nb_genome_save(g13, nb_test_in_dir("g13.json"), msg, sizeof msg) == NB_OK, "%s", msg);
        snprintf(cmd, sizeof cmd,
                 "cd '%s' && '%s' g13.json -o c13.c --clock-hz 0.9 --float >/dev/null"
                 " && printf '#include \"c13.h\"\\nint main(void){nbc_real t[7]; nbc_sensors s = {{0}, {-1, -1}, {{0}}, 1, {0}};"
                 " nbc_scales sc = {1, 1, 1}; return nbc_step(&s, &sc, t) || nbc_step(&s, &sc, t);}\\n' > m13.c"
                 " && cc -std=c99 -Wall -Wextra -Werror m13.c c13.c -o m13 -lm && ./m13",
                 nb_test_dir(), bin);
        ck_assert_int_eq(run(cmd), 0);
        ck_assert_int_eq(nb_file_read(nb_test_in_dir("c13.h"), &text, &len, msg, sizeof msg), NB_OK);
        ck_assert_msg(strstr(text, "#define NBC_CLOCK_HZ 0.9\n") && strstr(text, "#define NBC_NUM_INPUTS 13 "), "%s", text);
        nb_free(text);
        snprintf(cmd, sizeof cmd, "'%s' '%s' --clock-hz 0.9 -o '%s' 2>'%s'", bin, nb_test_in_dir("g.json"),
                 nb_test_in_dir("bad.c"), nb_test_in_dir("err.txt"));
        ck_assert_int_ne(system(cmd), 0);
        f = fopen(nb_test_in_dir("err.txt"), "r");
        ck_assert_ptr_nonnull(f);
        ck_assert_ptr_nonnull(fgets(line, sizeof line, f));
        fclose(f);
        ck_assert_msg(strstr(line, "g.json") && strstr(line, "11 inputs") && strstr(line, "clock"), "%s", line);
        ck_assert_int_eq(access(nb_test_in_dir("bad.c"), F_OK), -1);
        /* a champion's recorded trial settings */
        ck_assert_int_eq(nb_champion_create(g13, &ch, msg, sizeof msg), NB_OK);
        nb_trial_config_default(&tc);
        tc.clock_hz = 0.85;
        tc.output_tau_s = 0.1;
        ck_assert_msg(nb_champion_set_trial(ch, &tc, msg, sizeof msg) == NB_OK, "%s", msg);
        ck_assert_msg(nb_champion_save(ch, nb_test_in_dir("ch13.json"), msg, sizeof msg) == NB_OK, "%s", msg);
        nb_champion_destroy(ch);
        snprintf(cmd, sizeof cmd, "cd '%s' && '%s' ch13.json -o ch.c >/dev/null && '%s' ch13.json -o ch0.c --clock-hz 0 >/dev/null",
                 nb_test_dir(), bin, bin);
        ck_assert_int_eq(run(cmd), 0);
        ck_assert_int_eq(nb_file_read(nb_test_in_dir("ch.h"), &text, &len, msg, sizeof msg), NB_OK);
        ck_assert_msg(strstr(text, "#define NBC_CLOCK_HZ 0.85\n") && strstr(text, "NBC_FILTER_ALPHA"), "%s", text);
        nb_free(text);
        ck_assert_int_eq(nb_file_read(nb_test_in_dir("ch0.h"), &text, &len, msg, sizeof msg), NB_OK);
        ck_assert_msg(strstr(text, "#define NBC_CLOCK_HZ 0\n") && strstr(text, "holds phi at 0"), "%s", text);
        nb_free(text);
        /* phase resetting: the champion above records none, so none by default; one that records
         * clock_reset 1 gets it by default, which --clock-reset 0 overrides; --clock-reset 1 on a plain
         * 11-input genome is refused, naming the input count, and --clock-reset 2 by the parser */
        ck_assert_int_eq(nb_file_read(nb_test_in_dir("ch.h"), &text, &len, msg, sizeof msg), NB_OK);
        ck_assert_msg(!strstr(text, "CLOCK_RESET") && !strstr(text, "foot_up"), "%s", text);
        nb_free(text);
        ck_assert_int_eq(nb_champion_create(g13, &ch, msg, sizeof msg), NB_OK);
        tc.clock_reset = 1;
        ck_assert_msg(nb_champion_set_trial(ch, &tc, msg, sizeof msg) == NB_OK, "%s", msg);
        ck_assert_msg(nb_champion_save(ch, nb_test_in_dir("chr.json"), msg, sizeof msg) == NB_OK, "%s", msg);
        nb_champion_destroy(ch);
        snprintf(cmd, sizeof cmd, "cd '%s' && '%s' chr.json -o chr.c > chr.txt && '%s' chr.json -o chr0.c --clock-reset 0 >/dev/null"
                 " && '%s' g13.json -o g13r.c --clock-reset 1 --float >/dev/null"
                 " && cc -std=c99 -Wall -Wextra -Werror -pedantic -c chr.c g13r.c",
                 nb_test_dir(), bin, bin, bin);
        ck_assert_int_eq(run(cmd), 0);
        ck_assert_int_eq(nb_file_read(nb_test_in_dir("chr.h"), &text, &len, msg, sizeof msg), NB_OK);
        ck_assert_msg(strstr(text, "#define NBC_CLOCK_RESET 1\n") && strstr(text, "#define NBC_CLOCK_HZ 0.85\n") &&
                      strstr(text, "int foot_up[2];"), "%s", text);
        nb_free(text);
        ck_assert_int_eq(nb_file_read(nb_test_in_dir("chr.txt"), &text, &len, msg, sizeof msg), NB_OK);
        ck_assert_msg(strstr(text, "clock 0.85 Hz, reset by foot strikes"), "%s", text);
        nb_free(text);
        ck_assert_int_eq(nb_file_read(nb_test_in_dir("chr0.h"), &text, &len, msg, sizeof msg), NB_OK);
        ck_assert_msg(!strstr(text, "CLOCK_RESET") && strstr(text, "#define NBC_CLOCK_HZ 0.85\n"), "%s", text);
        nb_free(text);
        ck_assert_int_eq(nb_file_read(nb_test_in_dir("g13r.h"), &text, &len, msg, sizeof msg), NB_OK);
        ck_assert_msg(strstr(text, "#define NBC_CLOCK_RESET 1\n") && strstr(text, "unsigned long long clock_offset;"), "%s", text);
        nb_free(text);
        snprintf(cmd, sizeof cmd, "'%s' '%s' --clock-reset 1 -o '%s' 2>'%s'", bin, nb_test_in_dir("g.json"),
                 nb_test_in_dir("bad.c"), nb_test_in_dir("err.txt"));
        ck_assert_int_ne(system(cmd), 0);
        ck_assert_int_eq(nb_file_read(nb_test_in_dir("err.txt"), &text, &len, msg, sizeof msg), NB_OK);
        ck_assert_msg(strstr(text, "g.json") && strstr(text, "clock reset") && strstr(text, "11 inputs"), "%s", text);
        nb_free(text);
        ck_assert_int_eq(access(nb_test_in_dir("bad.c"), F_OK), -1);
        snprintf(cmd, sizeof cmd, "'%s' '%s' --clock-reset 2 -o '%s' 2>'%s'", bin, nb_test_in_dir("g13.json"),
                 nb_test_in_dir("bad.c"), nb_test_in_dir("err.txt"));
        ck_assert_int_eq(system(cmd) != 0, 1);
        ck_assert_int_eq(nb_file_read(nb_test_in_dir("err.txt"), &text, &len, msg, sizeof msg), NB_OK);
        ck_assert_msg(strstr(text, "--clock-reset") && strstr(text, "'2'"), "%s", text);
        nb_free(text);
        ck_assert_int_eq(access(nb_test_in_dir("bad.c"), F_OK), -1);
        nb_genome_destroy(g13);
    }
    /* the vestibular sense: exported (19 sensor values), and the summary line says so; a plain
     * genome's does not */
    {
        nb_genome *g16 = nb_test_grown_genome_inputs(16, 10, nb_controller_inputs_for(1, 1));
        char *text = NULL;
        size_t len;
        ck_assert_msg(nb_genome_save(g16, nb_test_in_dir("g16.json"), msg, sizeof msg) == NB_OK, "%s", msg);
        snprintf(cmd, sizeof cmd, "cd '%s' && '%s' g16.json -o c16.c --clock-hz 0.9 > c16.txt && '%s' g.json -o c11.c > c11.txt"
                 " && cc -std=c99 -Wall -Wextra -Werror -pedantic -c c16.c", nb_test_dir(), bin, bin);
        ck_assert_int_eq(run(cmd), 0);
        ck_assert_int_eq(nb_file_read(nb_test_in_dir("c16.txt"), &text, &len, msg, sizeof msg), NB_OK);
        ck_assert_msg(strstr(text, "clock 0.9 Hz, vestibular sense (19 sensor values))"), "%s", text);
        nb_free(text);
        ck_assert_int_eq(nb_file_read(nb_test_in_dir("c16.h"), &text, &len, msg, sizeof msg), NB_OK);
        ck_assert_msg(strstr(text, "#define NBC_NUM_SENSORS 19 ") && strstr(text, "#define NBC_VESTIBULAR 1\n"), "%s", text);
        nb_free(text);
        ck_assert_int_eq(nb_file_read(nb_test_in_dir("c11.txt"), &text, &len, msg, sizeof msg), NB_OK);
        ck_assert_msg(!strstr(text, "vestibular") && strstr(text, "no output filter)"), "%s", text);
        nb_free(text);
        nb_genome_destroy(g16);
    }
    nb_genome_destroy(g);
    nb_genome_destroy(g10);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("export");
    TCase *tc = tcase_create("export");
    tcase_add_unchecked_fixture(tc, setup_dir, teardown_dir); /* once, in the parent: removed even after a failure */
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_grown_genomes_are_complex);
    tcase_add_test(tc, test_double_bit_identical_synthetic);
    tcase_add_test(tc, test_double_bit_identical_biped);
    tcase_add_test(tc, test_filter_exported);
    tcase_add_test(tc, test_float_close_to_double);
    tcase_add_test(tc, test_clock_exported);
    tcase_add_test(tc, test_vestibular_exported);
    tcase_add_test(tc, test_gated_exported);
    tcase_add_test(tc, test_clock_rules);
    tcase_add_test(tc, test_clock_reset_exported);
    tcase_add_test(tc, test_clock_reset_rules);
    tcase_add_test(tc, test_vestibular_rules);
    tcase_add_test(tc, test_generated_text_shape);
    tcase_add_test(tc, test_two_prefixes_link_together);
    tcase_add_test(tc, test_step_does_not_allocate);
    tcase_add_test(tc, test_bad_input);
    tcase_add_test(tc, test_export_out_of_memory);
    tcase_add_test(tc, test_nbexport_program);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(suite());
    int failed;
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? 1 : 0;
}
