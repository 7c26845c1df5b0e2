/* Standalone C99 export of a bilateral controller (see include/neatbiped/export.h).
 *
 * The generated code mirrors lib/trial/controller.c and lib/net/net.c operation for operation:
 *  - the per-side inputs are the expressions of nb_controller_inputs, written the same way so that
 *    they round the same way ((m * v) / speed, not m * (v / speed));
 *  - the network is the CSR form nb_net_compile builds: for every non-input neuron (index >= 2 +
 *    the inputs: 13; 15, 16 or 18 with the clock, the vestibular sense or both), its incoming
 *    connections in the genome's connection (marker) order, summed from 0.0 left to right as
 *    sum += w * y[src], then y = 1 / (1 + exp(-sum)), every neuron from the previous
 *    cycle's activations (synchronous);
 *  - the spine target is the mean 0.5 * (oR + oL) (paper §III-B).
 * Weights are printed with 17 significant digits (%.16e), which reads back as the same double; in
 * float mode the weight is first rounded to float and printed with 9 digits, which reads back as
 * that float. */
#include "neatbiped/export.h"
#include "neatbiped/io.h"
#include "neatbiped/net.h"
#include "nb_internal.h"
#include "../net/nb_net_exp.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* the sensor values of the generated sensor struct and array: 16, 19 with the waist's angles */
#define NB_EXPORT_SENSORS 16
#define NB_EXPORT_SENSORS_VESTIBULAR (NB_EXPORT_SENSORS + NB_CONTROLLER_NUM_VESTIBULAR_INPUTS)

#ifndef M_PI
#define M_PI 3.14159265358979323846   /* as lib/trial/controller.c */
#endif

/* ------------------------------------------------------------------ the library's sigmoid
 * The double export must use exactly the exponential lib/net uses. Two are known: libm's exp and
 * the inline polynomial of lib/net (fast_exp, from lib/net/nb_net_exp.h), taken here as the same
 * macro so that the runtime, the probe below and the emitted text are the same code. nb_controller_export_c probes the library
 * (a small compiled net, public API) and emits the one that matches it bit for bit; if neither
 * does, it refuses rather than emit a controller that would differ. */
/* lib/net's exponential, as a function body (lib/net/nb_net_exp.h, shared with the runtime) */
#define POLY_EXP_BODY NB_POLY_EXP_BODY
#define STR_(...) #__VA_ARGS__
#define STR(...) STR_(__VA_ARGS__)

static double poly_exp(double x) POLY_EXP_BODY
static const char poly_exp_text[] = STR(POLY_EXP_BODY);

typedef enum sig_kind { SIG_LIBM = 0, SIG_POLY = 1 } sig_kind;

/* Which exponential does nb_net_step use? Steps a 1-input, 1-output net over sums in [-60, 60]
 * (plus the clamp region) and compares its outputs with both candidates, bit for bit. */
static nb_status probe_sigmoid(sig_kind *out, char *msg, size_t msg_size)
{
    nb_neat_config cfg;
    nb_genome *g = NULL;
    nb_net *net = NULL;
    nb_net_state *st = NULL;
    nb_conn_info ci;
    double wx = 0, sum0, x, z, y;
    int i, k, libm_ok = 1, poly_ok = 1;
    uint64_t seed;
    nb_status s = NB_OK;
    nb_neat_config_default(&cfg);
    cfg.num_inputs = 1;
    cfg.num_outputs = 1;
    cfg.init_weight_range = 1.0;
    for (seed = 1; seed < 50 && fabs(wx) < 0.1; seed++) {
        nb_genome_destroy(g);
        g = NULL;
        if ((s = nb_genome_create_minimal(&cfg, seed, &g, msg, msg_size)) != NB_OK) return s;
        for (k = 0; k < nb_genome_num_conns(g); k++)
            if (nb_genome_conn(g, k, &ci, NULL, 0) == NB_OK && ci.from == 2) wx = ci.weight;
    }
    if ((s = nb_net_compile(g, &net, msg, msg_size)) != NB_OK) goto done;
    if ((s = nb_net_state_create(net, &st, NULL, 0)) != NB_OK) {
        s = nb_fail(msg, msg_size, s, "export: %s", nb_status_str(s));
        goto done;
    }
    for (i = 0; i <= 400 && (libm_ok || poly_ok); i++) {
        x = (i < 380 ? -60.0 + 120.0 * i / 379.0 : (i % 2 ? 800.0 : -800.0) * (1 + i - 380)) / wx;
        nb_net_step(st, &x);
        y = nb_net_outputs(st)[0];
        /* the sum as nb_net_step forms it: connection order, y = (1, +1, x) */
        sum0 = 0.0;
        for (k = 0; k < nb_genome_num_conns(g); k++) {
            nb_genome_conn(g, k, &ci, NULL, 0);
            sum0 += ci.weight * (ci.from == 2 ? x : 1.0);
        }
        z = 1.0 / (1.0 + exp(-sum0));
        libm_ok &= memcmp(&z, &y, sizeof z) == 0;
        z = 1.0 / (1.0 + poly_exp(-sum0));
        poly_ok &= memcmp(&z, &y, sizeof z) == 0;
    }
    if (poly_ok) *out = SIG_POLY;
    else if (libm_ok) *out = SIG_LIBM;
    else
        s = nb_fail(msg, msg_size, NB_ERR_INTERNAL,
                    "export: the library's sigmoid (lib/net) is neither 1/(1+exp(-x)) nor the known polynomial; "
                    "update lib/export so that exported controllers stay bit-identical");
done:
    nb_net_state_destroy(st);
    nb_net_destroy(net);
    nb_genome_destroy(g);
    return s;
}
#define MAX_PREFIX 32

/* ------------------------------------------------------------------ growable text buffer */

typedef struct sbuf {
    char *p;
    size_t n, cap;
    int oom;
} sbuf;

static void sb_vprintf(sbuf *b, const char *fmt, va_list ap)
{
    va_list aq;
    int k;
    if (b->oom) return;
    va_copy(aq, ap);
    k = vsnprintf(b->p ? b->p + b->n : NULL, b->p ? b->cap - b->n : 0, fmt, aq);
    va_end(aq);
    if (k < 0) { b->oom = 1; return; }
    if (!b->p || b->n + (size_t)k + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        char *np;
        while (cap < b->n + (size_t)k + 1) cap *= 2;
        np = (char *)realloc(b->p, cap);
        if (!np) { b->oom = 1; return; }
        b->p = np;
        b->cap = cap;
        vsnprintf(b->p + b->n, b->cap - b->n, fmt, ap);
    }
    b->n += (size_t)k;
}

static void sb_printf(sbuf *b, const char *fmt, ...) NB_PRINTF(2, 3);
static void sb_printf(sbuf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    sb_vprintf(b, fmt, ap);
    va_end(ap);
}

/* ------------------------------------------------------------------ the network in CSR form */

typedef struct csr {
    int n, nc, nt;   /* neurons, connections, non-input neurons */
    int ni, first;   /* network inputs (11, 13, 14 or 16); first non-input neuron, 2 + ni */
    int *row;        /* nt + 1 */
    int *src;        /* nc */
    double *w;       /* nc */
    uint64_t hash;   /* FNV-1a of the structure and the weights' bits */
} csr;

static void csr_free(csr *c)
{
    free(c->row);
    free(c->src);
    free(c->w);
    memset(c, 0, sizeof *c);
}

static uint64_t fnv(uint64_t h, const void *data, size_t len)
{
    const unsigned char *p = (const unsigned char *)data;
    size_t i;
    for (i = 0; i < len; i++) { h ^= p[i]; h *= 1099511628211ull; }
    return h;
}

static nb_status csr_build(const nb_genome *g, csr *c, char *msg, size_t msg_size)
{
    int i, *fill;
    nb_conn_info ci;
    memset(c, 0, sizeof *c);
    c->n = nb_genome_num_nodes(g);
    c->nc = nb_genome_num_conns(g);
    c->ni = nb_genome_num_inputs(g);
    c->first = 2 + c->ni;
    c->nt = c->n - c->first;
    if (c->nt < nb_genome_num_outputs(g) || c->nc < 0)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "export: genome has %d neurons, at least %d needed",
                       c->n, c->first + nb_genome_num_outputs(g));
    c->row = (int *)calloc((size_t)c->nt + 1, sizeof *c->row);
    c->src = (int *)malloc(((size_t)c->nc + 1) * sizeof *c->src);
    c->w = (double *)malloc(((size_t)c->nc + 1) * sizeof *c->w);
    fill = (int *)calloc((size_t)c->nt + 1, sizeof *fill);
    if (!c->row || !c->src || !c->w || !fill) {
        free(fill);
        csr_free(c);
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "export: out of memory");
    }
    for (i = 0; i < c->nc; i++) {
        if (nb_genome_conn(g, i, &ci, NULL, 0) != NB_OK || ci.to < c->first || ci.to >= c->n || ci.from < 0 || ci.from >= c->n) {
            free(fill);
            csr_free(c);
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "export: connection %d (marker %lu) has a bad endpoint",
                           i, (unsigned long)ci.marker);
        }
        if (!isfinite(ci.weight)) {
            free(fill);
            csr_free(c);
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "export: connection marker %lu has a non-finite weight %g",
                           (unsigned long)ci.marker, ci.weight);
        }
        c->row[ci.to - c->first + 1]++;
    }
    for (i = 0; i < c->nt; i++) c->row[i + 1] += c->row[i];
    /* Same fill as nb_net_compile: within a target neuron, genome connection order. */
    c->hash = 1469598103934665603ull;
    c->hash = fnv(c->hash, &c->n, sizeof c->n);
    for (i = 0; i < c->nc; i++) {
        int at;
        nb_genome_conn(g, i, &ci, NULL, 0);
        at = c->row[ci.to - c->first] + fill[ci.to - c->first]++;
        c->src[at] = ci.from;
        c->w[at] = ci.weight;
        c->hash = fnv(c->hash, &ci.from, sizeof ci.from);
        c->hash = fnv(c->hash, &ci.to, sizeof ci.to);
        c->hash = fnv(c->hash, &ci.weight, sizeof ci.weight);
    }
    free(fill);
    return NB_OK;
}

/* ------------------------------------------------------------------ options */

void nb_export_options_default(nb_export_options *opt)
{
    if (!opt) return;
    opt->prefix = "nbc_";
    opt->precision = NB_EXPORT_DOUBLE;
    opt->header_name = NULL;
    opt->scales = NULL;
    opt->filter_tau_s = 0.0;
    opt->period_s = 0.07;
    opt->clock_hz = 0.0;
    opt->clock_reset = 0;
    opt->ankle_offset_range = 1.0;
}

static nb_status check_prefix(const char *p, char *msg, size_t msg_size)
{
    size_t i, n = strlen(p);
    if (n == 0 || n > MAX_PREFIX)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "export: prefix '%s' must have 1 to %d characters", p, MAX_PREFIX);
    for (i = 0; i < n; i++) {
        unsigned char ch = (unsigned char)p[i];
        if (!(ch == '_' || (ch < 128 && isalnum(ch))) || (i == 0 && isdigit(ch)))
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                           "export: prefix '%s' is not a C identifier prefix ([A-Za-z_][A-Za-z0-9_]*)", p);
    }
    return NB_OK;
}

static int scales_ok(const nb_controller_scales *s)
{
    return isfinite(s->waist_height) && isfinite(s->speed) && isfinite(s->length) && s->waist_height > 0 &&
           s->speed > 0 && s->length > 0;
}

/* ------------------------------------------------------------------ generation */

typedef struct gen {
    const char *P;      /* prefix */
    char U[MAX_PREFIX + 1]; /* upper-case prefix */
    int flt;
    const char *R;      /* "P_real" spelled out below via P */
    const char *lit;    /* literal suffix: "" or "f" */
    const char *expf_;  /* "exp" or "expf" */
    const char *itype;  /* index type */
    sig_kind sig;       /* double mode: which exponential */
    double alpha;       /* output filter coefficient; 1 = none */
    int clock;          /* 1: a genome with the clock (13 or 16 inputs): inputs 11 and 12 are its sin and cos */
    int vest;           /* 1: the vestibular sense (14 or 16 inputs): the last three are the waist's roll, pitch, yaw */
    int vi;             /* with vest: the first vestibular input, 11 + 2 clock */
    int gated;          /* 1: gated inputs (trial.gated_inputs): the clock's half g and g times each continuous input */
    int reset;          /* 1: phase resetting (nb_controller_state_set_clock_reset): a foot strike restarts the clock */
    int ank;            /* 1: a 6-output genome (trial.ankle_outputs): targets 7..10 are the ankles' (11 targets) */
    double ank_range;   /* biped.ankle_offset_range, written as P_ANKLE_OFFSET_RANGE for the host */
    double cycles;      /* the clock's cycles per tick, hz * period_s, as nb_controller_state_set_clock */
    unsigned long long cstep; /* float mode: frac(cycles) in units of 2^-64 cycle */
    char expname[MAX_PREFIX + 8];
} gen;

/* The polynomial exponential, one statement a line. */
static void put_poly_exp(sbuf *b, const gen *G)
{
    const char *p = poly_exp_text;
    sb_printf(b,
        "/* e^x exactly as libneatbiped's network runtime computes it (lib/net: x = k ln2 + r, a\n"
        " * e^r = 1 + r + r^2 P(r), P a degree-8 minimax polynomial evaluated by Estrin's scheme, times\n"
        " * 2^k from the exponent bits; x clamped\n"
        " * to [-708, 708]). */\n"
        "static double %s(double x)\n{", G->expname);
    while (*p == ' ' || *p == '{') p++;
    sb_printf(b, "\n    ");
    for (; *p; p++) {
        if (*p == '}' && p[1] == 0) break;
        if (*p == ';' && p[1] == ' ') {
            const char *q = p + 1;
            while (*q == ' ') q++;
            if (*q == '}') { sb_printf(b, ";"); break; }
            sb_printf(b, ";\n    ");
            p++;
            continue;
        }
        sb_printf(b, "%c", *p);
    }
    sb_printf(b, "\n}\n\n");
}

static void put_real(sbuf *b, const gen *G, double v)
{
    if (G->flt) sb_printf(b, "%.8ef", (double)(float)v);
    else sb_printf(b, "%.16e", v);
}

/* v with the fewest digits that read back as v (for a value a reader compares with a config's) */
static void put_shortest(sbuf *b, double v)
{
    char t[40];
    int p;
    for (p = 1; p < 17; p++) {
        snprintf(t, sizeof t, "%.*g", p, v);
        if (strtod(t, NULL) == v) break;
    }
    sb_printf(b, "%.*g", p, v);
}

static void gen_header(sbuf *b, const gen *G, const csr *c, const nb_export_options *o)
{
    const char *P = G->P, *U = G->U;
    char vfield[320] = "";
    if (G->vest)
        snprintf(vfield, sizeof vfield,
                 "    %sreal waist_angles[3];   /* the waist's roll (leaning toward +y), pitch (leaning forward) and yaw\n"
                 "                                  (heading from +x, counter-clockwise), rad: the vestibular inputs */\n", P);
    sb_printf(b,
        "/* Generated by libneatbiped %s (nb_controller_export_c); do not edit.\n"
        " * A bilateral walking controller evolved with NEAT (Allen & Faloutsos): two copies of one\n"
        " * recurrent network, %d neurons and %d connections each, %s arithmetic. Needs only libm.\n"
        " * Genome fingerprint %016llx (FNV-1a of its structure and weights).\n"
        " *\n"
        " * Call %sstep (one static state) or %sstate_step (a state you own) once per control period\n"
        " * (0.07 s) with the latest sensors; it writes the %d joint targets in [0, 1]. No allocation,\n"
        " * no I/O. A state whose bytes are all zero is a reset state. Double precision reproduces\n"
        " * libneatbiped's nb_controller_step bit for bit (on IEEE-754 doubles). */\n",
        nb_version(), c->n, c->nc, G->flt ? "float32" : "double", (unsigned long long)c->hash, P, P,
        G->ank ? NB_CTRL_COUNT + NB_BIPED_ANKLE_TARGETS : NB_CTRL_COUNT);
    sb_printf(b, "#ifndef %sCONTROLLER_H\n#define %sCONTROLLER_H\n\n", U, U);
    sb_printf(b, "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n");
    sb_printf(b,
        "#define %sNUM_SENSORS %d  /* values in %ssensors / the sensor array */\n"
        "#define %sNUM_TARGETS %d%s /* joint targets written per step%s */\n"
        "#define %sNUM_INPUTS %d   /* network inputs per side: the 11 sensor inputs%s%s%s */\n"
        "#define %sNUM_NEURONS %d  /* per network, both biases and the %d inputs included */\n"
        "#define %sNUM_CONNS %d\n"
        "#define %sGENOME_HASH 0x%016llxULL\n\n",
        U, G->vest ? NB_EXPORT_SENSORS_VESTIBULAR : NB_EXPORT_SENSORS, P, U,
        G->ank ? NB_CTRL_COUNT + NB_BIPED_ANKLE_TARGETS : NB_CTRL_COUNT, G->ank ? " " : "  ",
        G->ank ? ": the 7 joints' and the 4 ankle targets" : "", U, c->ni,
        G->clock ? (G->vest ? ", the clock's sin and cos," : " and the clock's sin and cos") : "",
        G->vest ? " and the waist's roll, pitch and yaw" : "", G->gated ? ", then the gated ones" : "", U, c->n, c->ni, U, c->nc, U,
        (unsigned long long)c->hash);
    sb_printf(b, "/* Arithmetic type of the controller. */\ntypedef %s %sreal;\n\n", G->flt ? "float" : "double", P);
    sb_printf(b,
        "/* Sensors, same fields and order as libneatbiped's nb_biped_sensors%s. The sensor array of\n"
        " * %sstep_array holds them in this order: joint[0..6], contact[0..1], foot_offset[0][0..1],\n"
        " * foot_offset[1][0..1], waist_height, com_vel[0..1]%s. */\n"
        "typedef struct %ssensors {\n"
        "    %sreal joint[7];          /* controlled joint angles scaled to [-1, 1]: spine transverse,\n"
        "                                  hip_r coronal, hip_r sagittal, knee_r, hip_l coronal, hip_l sagittal, knee_l */\n"
        "    %sreal contact[2];        /* [0] right, [1] left foot: -1 in contact, +1 not */\n"
        "    %sreal foot_offset[2][2]; /* [side][x, y]: foot CoM minus body CoM on the ground plane, m */\n"
        "    %sreal waist_height;      /* waist CoM height, m */\n"
        "    %sreal com_vel[2];        /* body CoM velocity on the ground plane (x forward, y left), m/s */\n"
        "%s"
        "} %ssensors;\n\n",
        G->vest ? "" : ",\n * up to com_vel (no waist_angles: this controller has no vestibular sense)", P,
        G->vest ? ", waist_angles[0..2]" : "", P, P, P, P, P, P, vfield, P);
    sb_printf(b,
        "/* Body constants that scale the sensors (nb_controller_scales). Each must be finite and > 0. */\n"
        "typedef struct %sscales {\n"
        "    %sreal waist_height; /* standing waist CoM height, m */\n"
        "    %sreal speed;        /* v_d = sqrt(g * leg_length / 4), m/s */\n"
        "    %sreal length;       /* leg length, m */\n"
        "} %sscales;\n\n",
        P, P, P, P, P);
    if (G->alpha != 1.0) {
        sb_printf(b,
            "/* Output filter (libneatbiped's nb_controller_state_set_filter, tau %g s at a %g s period): each\n"
            " * target y <- y + ALPHA * (network output - y), starting from the standing pose. */\n"
            "#define %sFILTER_ALPHA ", o->filter_tau_s, o->period_s, U);
        put_real(b, G, G->alpha);
        sb_printf(b, "\n\n");
    }
    if (G->clock) {
        sb_printf(b,
            "/* Clock (libneatbiped's nb_controller_state_set_clock, %g Hz at a %g s period): network inputs 11\n"
            " * and 12 are sin(phi) and cos(phi) for the right side, their negatives for the left (half a period\n"
            " * later), phi = 2 pi frac(k * %g) at the k-th step since the reset (k = 0 first)%s. */\n"
            "#define %sCLOCK_HZ ",
            o->clock_hz, o->period_s, G->cycles, o->clock_hz > 0 ? "" : "; clock_hz 0 holds phi at 0: sin 0, cos 1", U);
        put_shortest(b, o->clock_hz);
        sb_printf(b, "\n\n");
    }
    if (G->reset)
        sb_printf(b,
            "/* Phase resetting (libneatbiped's nb_controller_state_set_clock_reset): a foot strike, its contact\n"
            " * sensor < 0 at this step after > 0 at the previous one, restarts the clock before the phase is\n"
            " * read: the right foot's at phase 0, the left foot's at half a cycle (the right's wins when both\n"
            " * strike at once); phi = 2 pi frac(offset + k * %g), k the steps since the last strike or reset.\n"
            " * After a reset both feet count as down (a foot already down at the first step is no strike). */\n"
            "#define %sCLOCK_RESET 1\n\n", G->cycles, U);
    if (G->vest)
        sb_printf(b,
            "/* Vestibular sense (libneatbiped's trial.vestibular): network inputs %d, %d and %d are the waist's\n"
            " * roll, pitch and yaw (%ssensors.waist_angles, the array's values 16, 17 and 18) for the right\n"
            " * side; the left side's roll and yaw are negated (it sees the world mirrored), its pitch is not. */\n"
            "#define %sVESTIBULAR 1\n\n", G->vi, G->vi + 1, G->vi + 2, P, U);
    if (G->ank)
        sb_printf(b,
            "/* Ankles (libneatbiped's trial.ankle_outputs): each network has two outputs more, its side's ankle\n"
            " * sagittal and coronal targets, written as targets 7 (right sagittal), 8 (right coronal), 9 (left\n"
            " * sagittal) and 10 (left coronal), in [0, 1]: offsets on the ankle's set-point, 0.5 none, the central\n"
            " * 0.8 onto +- ANKLE_OFFSET_RANGE x the half-range of the axis (pi/4 sagittal, pi/12 coronal;\n"
            " * nb_biped_set_ankle_targets, biped.ankle_offset_range), through the same filter as the other targets\n"
            " * (from 0.5). libneatbiped gives them with nb_controller_ankle_targets. */\n"
            "#define %sANKLES 1\n"
            "#define %sANKLE_OFFSET_RANGE %.17g\n\n", U, U, G->ank_range);
    sb_printf(b,
        "/* Run-time state (plain data; all-zero bytes, e.g. a static object, are a reset state): the\n"
        " * activations of the right [0] and left [1] network%s%s. */\n"
        "typedef struct %sstate {\n"
        "    %sreal y[2][%sNUM_NEURONS];\n",
        G->alpha != 1.0 ? ", the filtered targets" : "",
        G->clock ? (G->reset ? ",\n * the clock's step count, its phase offset and the feet's previous contacts" : ",\n * the clock's step count")
                 : "", P, P, U);
    if (G->alpha != 1.0)
        sb_printf(b,
            "    %sreal filtered[%sNUM_TARGETS];\n"
            "    int filter_primed;   /* 0: the filter starts from the standing pose at the next step */\n", P, U);
    if (G->clock)
        sb_printf(b, "    %s clock_tick;   /* steps since the reset%s */\n", G->flt ? "unsigned long long" : "double",
                  G->reset ? " or the last foot strike" : "");
    if (G->reset) {
        if (G->flt)
            sb_printf(b, "    unsigned long long clock_offset;   /* the phase at step 0, 2^-64 cycle: 0, or 2^63 (half a cycle)\n"
                         "                                        * after the left foot's strike */\n");
        else
            sb_printf(b, "    double clock_offset;   /* the phase at step 0, cycles: 0, or 0.5 after the left foot's strike */\n");
        sb_printf(b, "    int foot_up[2];        /* 1: the previous step's contact sensor (right, left) was > 0, the foot\n"
                     "                            * up; 0: down, as after a reset */\n");
    }
    sb_printf(b, "} %sstate;\n\n", P);
    sb_printf(b,
        "/* Zero activations%s (the state after start-up). */\n"
        "void %sstate_reset(%sstate *st);\n"
        "/* One control tick: sensors in, targets[%d] out (spine transverse, hip_r coronal, hip_r sagittal,\n"
        " * knee_r, hip_l coronal, hip_l sagittal, knee_l%s; each in [0, 1]). Returns 0; -1 for a NULL\n"
        " * argument or a non-finite sensor, -2 for bad scales (nothing changed then). */\n"
        "int %sstate_step(%sstate *st, const %ssensors *s, const %sscales *sc, %sreal targets[%sNUM_TARGETS]);\n"
        "/* As %sstate_step, the sensors as an array in the order documented at %ssensors. */\n"
        "int %sstate_step_array(%sstate *st, const %sreal s[%sNUM_SENSORS], const %sscales *sc,\n"
        "    %sreal targets[%sNUM_TARGETS]);\n"
        "/* The same three on one static state (for a single robot, e.g. firmware). Not reentrant. */\n"
        "void %sreset(void);\n"
        "int %sstep(const %ssensors *s, const %sscales *sc, %sreal targets[%sNUM_TARGETS]);\n"
        "int %sstep_array(const %sreal s[%sNUM_SENSORS], const %sscales *sc, %sreal targets[%sNUM_TARGETS]);\n",
        G->alpha != 1.0 || G->clock ? (G->clock ? (G->alpha != 1.0 ? (G->ank ? ", the filter at the standing pose (the ankles' at\n * 0.5), the clock at step 0" : ", the filter at the standing pose,\n * the clock at step 0")
                                                                   : ", the clock at step 0") : ", the filter at the standing pose") : "",
        P, P,
        G->ank ? NB_CTRL_COUNT + NB_BIPED_ANKLE_TARGETS : NB_CTRL_COUNT,
        G->ank ? ",\n * ankle_r sagittal, ankle_r coronal, ankle_l sagittal, ankle_l coronal" : "",
        P, P, P, P, P, U,
        P, P,
        P, P, P, U, P,
        P, U,
        P,
        P, P, P, P, U,
        P, P, U, P, P, U);
    if (o->scales)
        sb_printf(b,
            "\n#define %sHAS_DEFAULT_SCALES 1\n"
            "/* The scales of the body the controller was exported for. */\n"
            "extern const %sscales %sdefault_scales;\n", U, P, P);
    sb_printf(b, "\n#ifdef __cplusplus\n}\n#endif\n#endif\n");
}

static void gen_array_int(sbuf *b, const gen *G, const char *name, const int *v, int n, int decl_n)
{
    int i;
    sb_printf(b, "static const %s %s%s[%d] = {", G->itype, G->P, name, decl_n);
    for (i = 0; i < n; i++) sb_printf(b, "%s%d", i == 0 ? "\n    " : i % 16 ? ", " : ",\n    ", v[i]);
    if (n == 0) sb_printf(b, "0");
    sb_printf(b, "\n};\n");
}

static void gen_source(sbuf *b, const gen *G, const csr *c, const nb_export_options *o, const char *hname)
{
    const char *P = G->P, *U = G->U, *L = G->lit;
    char clock_decl[128] = "", clock_phase[2048] = "", strike[1024] = "", vest_r[512] = "", vest_l[512] = "";
    int i;
    if (G->vest) {   /* the waist's angles, as nb_controller_step: the left side's roll and yaw negated */
        snprintf(vest_r, sizeof vest_r,
                 "    in[%d] = s->waist_angles[0];   /* the vestibular sense: roll, pitch, yaw */\n"
                 "    in[%d] = s->waist_angles[1];\n"
                 "    in[%d] = s->waist_angles[2];\n", G->vi, G->vi + 1, G->vi + 2);
        snprintf(vest_l, sizeof vest_l,
                 "    in[%d] = -s->waist_angles[0];   /* mirrored: roll and yaw negated */\n"
                 "    in[%d] = s->waist_angles[1];\n"
                 "    in[%d] = -s->waist_angles[2];\n", G->vi, G->vi + 1, G->vi + 2);
    }
    if (G->gated) {   /* after the clock and the vestibular inputs: the left's gate is the right's negated */
        size_t n = strlen(vest_r);
        snprintf(vest_r + n, sizeof vest_r - n, "    %sgate(in, g);\n", P);
        n = strlen(vest_l);
        snprintf(vest_l + n, sizeof vest_l - n, "    %sgate(in, -g);\n", P);
    }
    sb_printf(b,
        "/* Generated by libneatbiped %s (nb_controller_export_c); do not edit. See %s.\n"
        " * %d neurons, %d connections, %s arithmetic; genome fingerprint %016llx.\n"
        " * Mirrors nb_controller_step: per side, the 11 inputs of nb_controller_inputs (lateral\n"
        " * quantities negated for the left)%s%s%s, the biases 1 and +1 (right) / -1 (left), then every\n"
        " * non-input neuron i >= %d at once from the previous activations:\n"
        " * y_i = 1 / (1 + exp(-sum_k w[k] * y[src[k]])), k over row[i-%d] .. row[i-%d+1]. */\n",
        nb_version(), hname, c->n, c->nc, G->flt ? "float32" : "double", (unsigned long long)c->hash,
        G->clock ? " and the clock's sin and cos\n * (negated for the left)" : "",
        G->vest ? ", the waist's roll,\n * pitch and yaw (roll and yaw negated for the left)" : "",
        G->gated ? ", then the gated inputs\n * (the clock's half g and g times each continuous input; the left's g negated)" : "", c->first, c->first, c->first);
    sb_printf(b, "#include \"%s\"\n\n#include <math.h>\n#include <stdint.h>\n%s\n", hname,
              !G->flt && G->sig == SIG_POLY ? "#include <string.h>\n" : "");
    sb_printf(b,
        "/* Multiply-adds must not be fused into FMAs (the library computes them unfused); GCC in its\n"
        " * GNU modes and some cross compilers fuse by default. */\n"
        "#if defined(__clang__)\n#pragma STDC FP_CONTRACT OFF\n#elif defined(__GNUC__)\n"
        "#pragma GCC optimize (\"fp-contract=off\")\n#endif\n\n");
    sb_printf(b, "#define %sFIRST %d /* first non-input neuron */\n#define %sNT %d    /* non-input neurons */\n\n",
              U, c->first, U, c->nt);
    if (G->clock && !G->flt) {
        /* the clock, as nb_controller_step: phi = 2.0 * M_PI * fmod(tick * cycles, 1.0) */
        sb_printf(b, "#define %sCLOCK_CYCLES ", U);
        put_real(b, G, G->cycles);
        sb_printf(b, " /* cycles per step: clock_hz * period_s */\n#define %sPI ", U);
        put_real(b, G, M_PI);
        sb_printf(b, "\n\n");
    } else if (G->clock) {
        /* float: the phase in 64-bit fixed point, integer arithmetic (a float tick * cycles would
         * drift by ~1e-3 rad within an hour); then float sin and cos */
        sb_printf(b, "#define %sCLOCK_STEP %lluULL /* frac(clock_hz * period_s) in 2^-64 cycle */\n#define %sTWO_PI ",
                  U, G->cstep, U);
        put_real(b, G, 2.0 * M_PI);
        sb_printf(b, "\n\n");
    }
    gen_array_int(b, G, "row", c->row, c->nt + 1, c->nt + 1);
    gen_array_int(b, G, "src", c->src, c->nc, c->nc > 0 ? c->nc : 1);
    sb_printf(b, "static const %sreal %sw[%d] = {", P, P, c->nc > 0 ? c->nc : 1);
    for (i = 0; i < c->nc; i++) {
        sb_printf(b, "%s", i == 0 ? "\n    " : i % 4 ? ", " : ",\n    ");
        put_real(b, G, c->w[i]);
    }
    if (c->nc == 0) sb_printf(b, "0");
    sb_printf(b, "\n};\n\n");
    if (o->scales) {
        sb_printf(b, "const %sscales %sdefault_scales = {", P, P);
        put_real(b, G, o->scales->waist_height);
        sb_printf(b, ", ");
        put_real(b, G, o->scales->speed);
        sb_printf(b, ", ");
        put_real(b, G, o->scales->length);
        sb_printf(b, "};\n\n");
    }
    sb_printf(b, "static %sstate %sstatic_state;\n\n", P, P);
    if (!G->flt && G->sig == SIG_POLY) put_poly_exp(b, G);
    /* reset */
    sb_printf(b,
        "void %sstate_reset(%sstate *st)\n{\n"
        "    int i;\n"
        "    if (!st) return;\n"
        "    for (i = 0; i < %sNUM_NEURONS; i++) st->y[0][i] = st->y[1][i] = 0;\n"
        "%s%s%s"
        "}\n\n", P, P, U, G->alpha != 1.0 ? "    st->filter_primed = 0;\n" : "", G->clock ? "    st->clock_tick = 0;\n" : "",
        G->reset ? "    st->clock_offset = 0;\n    st->foot_up[0] = st->foot_up[1] = 0;   /* both feet down */\n" : "");
    if (G->alpha != 1.0) {   /* the standing pose in output units, where the library's filter starts */
        const double *pose = nb__controller_pose01();
        sb_printf(b, "static const %sreal %spose[%sNUM_TARGETS] = {", P, P, U);
        for (i = 0; i < NB_CTRL_COUNT + (G->ank ? NB_BIPED_ANKLE_TARGETS : 0); i++) {
            sb_printf(b, i ? ", " : "");
            put_real(b, G, i < NB_CTRL_COUNT ? pose[i] : 0.5);   /* the ankles' filter starts at no offset */
        }
        sb_printf(b, "};\n\n");
    }
    /* checks */
    sb_printf(b,
        "static int %ssensors_ok(const %ssensors *s)\n{\n"
        "    int i, ok = 1;\n"
        "    for (i = 0; i < 7; i++) ok &= isfinite(s->joint[i]) != 0;\n"
        "    for (i = 0; i < 2; i++)\n"
        "        ok &= isfinite(s->contact[i]) && isfinite(s->foot_offset[i][0]) && isfinite(s->foot_offset[i][1]) &&\n"
        "              isfinite(s->com_vel[i]);\n"
        "%s"
        "    return ok && isfinite(s->waist_height);\n"
        "}\n\n"
        "static int %sscales_ok(const %sscales *sc)\n{\n"
        "    return isfinite(sc->waist_height) && isfinite(sc->speed) && isfinite(sc->length) &&\n"
        "           sc->waist_height > 0 && sc->speed > 0 && sc->length > 0;\n"
        "}\n\n", P, P, G->vest ? "    for (i = 0; i < 3; i++) ok &= isfinite(s->waist_angles[i]) != 0;\n" : "", P, P);
    /* inputs, exactly nb_controller_inputs */
    sb_printf(b,
        "/* The 11 inputs of one side (0 right, 1 left); the left side sees the world mirrored. */\n"
        "static void %sinputs(const %ssensors *s, const %sscales *sc, int side, %sreal in[11])\n{\n"
        "    %sreal m = side ? -1.0%s : 1.0%s;\n"
        "    int own = side, other = 1 - side, hc = side ? 4 : 1;\n"
        "    in[0] = m * s->joint[0];\n"
        "    in[1] = s->waist_height / sc->waist_height;\n"
        "    in[2] = s->com_vel[0] / sc->speed;\n"
        "    in[3] = m * s->com_vel[1] / sc->speed;\n"
        "    in[4] = s->joint[hc];\n"
        "    in[5] = s->joint[hc + 1];\n"
        "    in[6] = s->joint[hc + 2];\n"
        "    in[7] = s->foot_offset[own][0] / sc->length;\n"
        "    in[8] = m * s->foot_offset[own][1] / sc->length;\n"
        "    in[9] = s->contact[own];\n"
        "    in[10] = s->contact[other];\n"
        "}\n\n", P, P, P, P, P, L, L);
    if (G->gated) {   /* gated inputs, as nb_controller_step: the gate, then the gate times each continuous input */
        const int first = (int)c->ni - NB_CONTROLLER_NUM_GATED_INPUTS - (G->vest ? NB_CONTROLLER_NUM_VESTIBULAR_INPUTS : 0);
        const int last = NB_CONTROLLER_NUM_INPUTS + NB_CONTROLLER_NUM_CLOCK_INPUTS + (G->vest ? NB_CONTROLLER_NUM_VESTIBULAR_INPUTS : 0);
        int k = first + 1;
        sb_printf(b,
            "/* Gated inputs (libneatbiped's trial.gated_inputs): the clock's half g (+1 in the side's stance half)\n"
            " * and g times each continuous input (not the contacts). */\n"
            "static void %sgate(%sreal in[%sNUM_INPUTS], %sreal g)\n{\n"
            "    in[%d] = g;\n", P, P, U, P, first);
        for (i = 0; (int)i < last; i++)
            if (i != 9 && i != 10) sb_printf(b, "    in[%d] = g * in[%d];\n", k++, (int)i);
        sb_printf(b, "}\n\n");
    }
    /* network step */
    sb_printf(b,
        "/* One synchronous cycle of one network (y: its %sNUM_NEURONS activations). */\n"
        "static void %snet_step(%sreal *y, %sreal side_bias, const %sreal in[%sNUM_INPUTS])\n{\n"
        "    %sreal z[%sNT];\n"
        "    int i, k;\n"
        "    y[0] = 1.0%s;\n"
        "    y[1] = side_bias;\n"
        "    for (i = 0; i < %sNUM_INPUTS; i++) y[2 + i] = in[i];\n"
        "    for (i = 0; i < %sNT; i++) {\n"
        "        %sreal sum = 0.0%s;\n"
        "        for (k = %srow[i]; k < %srow[i + 1]; k++) sum += %sw[k] * y[%ssrc[k]];\n"
        "        z[i] = 1.0%s / (1.0%s + %s(-sum));\n"
        "    }\n"
        "    for (i = 0; i < %sNT; i++) y[%sFIRST + i] = z[i];\n"
        "}\n\n",
        U, P, P, P, P, U, P, U, L, U, U, P, L, P, P, P, P, L, L, G->expf_, U, U);
    /* state step; the clock exactly as nb_controller_step: the phase from the step count, then the count on */
    if (G->reset)   /* phase resetting, as nb_controller_step: before the phase is read */
        snprintf(strike, sizeof strike,
                 "    if (s->contact[0] < 0 && st->foot_up[0]) { st->clock_tick = 0; st->clock_offset = 0; }   /* right strike */\n"
                 "    else if (s->contact[1] < 0 && st->foot_up[1]) { st->clock_tick = 0; st->clock_offset = %s; }   /* left */\n"
                 "    st->foot_up[0] = s->contact[0] > 0;\n"
                 "    st->foot_up[1] = s->contact[1] > 0;\n", G->flt ? "0x8000000000000000ULL" : "0.5");
    if (G->clock && !G->flt) {
        snprintf(clock_decl, sizeof clock_decl, "    double phi, sn, cs%s;\n", G->gated ? ", g" : "");
        if (G->gated)   /* the gate from the same phase, as nb_controller_step */
            snprintf(clock_phase, sizeof clock_phase,
                     "%s"
                     "    phi = fmod(%sst->clock_tick * %sCLOCK_CYCLES, 1.0);\n"
                     "    g = phi < 0.5 ? 1.0 : -1.0;   /* gated inputs: the right leg's stance half of the clock */\n"
                     "    phi = 2.0 * %sPI * phi;\n"
                     "    sn = sin(phi);\n"
                     "    cs = cos(phi);\n"
                     "    st->clock_tick += 1.0;\n", strike, G->reset ? "st->clock_offset + " : "", U, U);
        else
        snprintf(clock_phase, sizeof clock_phase,
                 "%s"
                 "    phi = 2.0 * %sPI * fmod(%sst->clock_tick * %sCLOCK_CYCLES, 1.0);\n"
                 "    sn = sin(phi);\n"
                 "    cs = cos(phi);\n"
                 "    st->clock_tick += 1.0;\n", strike, U, G->reset ? "st->clock_offset + " : "", U);
    } else if (G->clock) {
        snprintf(clock_decl, sizeof clock_decl, "    unsigned long long ph;\n    float phi, sn, cs%s;\n", G->gated ? ", g" : "");
        snprintf(clock_phase, sizeof clock_phase,
                 "%s"
                 "    ph = %sst->clock_tick * %sCLOCK_STEP;   /* frac(%stick * cycles), mod 2^64 */\n"
                 "    phi = %sTWO_PI * ((float)(ph >> 40) * 5.9604644775390625e-08f);   /* 24 bits x 2^-24 */\n"
                 "%s"
                 "    sn = sinf(phi);\n"
                 "    cs = cosf(phi);\n"
                 "    st->clock_tick += 1u;\n", strike, G->reset ? "st->clock_offset + " : "", U,
                 G->reset ? "offset + " : "", U,
                 G->gated ? "    g = (ph >> 63) ? -1.0f : 1.0f;   /* gated inputs: the right leg's stance half of the clock */\n" : "");
    }
    sb_printf(b,
        "int %sstate_step(%sstate *st, const %ssensors *s, const %sscales *sc, %sreal targets[%sNUM_TARGETS])\n{\n"
        "    %sreal in[%sNUM_INPUTS];\n"
        "    const %sreal *oR, *oL;\n"
        "%s%s"
        "    if (!st || !s || !sc || !targets || !%ssensors_ok(s)) return -1;\n"
        "    if (!%sscales_ok(sc)) return -2;\n"
        "%s"
        "    %sinputs(s, sc, 0, in);\n"
        "%s%s"
        "    %snet_step(st->y[0], 1.0%s, in);\n"
        "    %sinputs(s, sc, 1, in);\n"
        "%s%s"
        "    %snet_step(st->y[1], -1.0%s, in);\n"
        "    oR = st->y[0] + %sFIRST;\n"
        "    oL = st->y[1] + %sFIRST;\n"
        "    targets[1] = oR[0];\n"
        "    targets[2] = oR[1];\n"
        "    targets[3] = oR[2];\n"
        "    targets[4] = oL[0];\n"
        "    targets[5] = oL[1];\n"
        "    targets[6] = oL[2];\n"
        "    targets[0] = 0.5%s * (oR[3] + oL[3]);\n",
        P, P, P, P, P, U, P, U, P, G->alpha != 1.0 ? "    int i;\n" : "", clock_decl, P, P, clock_phase, P,
        G->clock ? "    in[11] = sn;\n    in[12] = cs;\n" : "", vest_r, P, L, P,
        G->clock ? "    in[11] = -sn;   /* the left leg half a period later */\n    in[12] = -cs;\n" : "", vest_l, P, L, U, U, L);
    if (G->ank)   /* the ankles, as nb_controller_step / nb_controller_ankle_targets */
        sb_printf(b,
            "    targets[7] = oR[4];   /* the ankles: right sagittal, coronal, left sagittal, coronal */\n"
            "    targets[8] = oR[5];\n"
            "    targets[9] = oL[4];\n"
            "    targets[10] = oL[5];\n");
    if (G->alpha != 1.0)   /* the output filter, as nb_controller_step: f = f + alpha * (t - f) */
        sb_printf(b,
            "    if (!st->filter_primed) {\n"
            "        for (i = 0; i < %sNUM_TARGETS; i++) st->filtered[i] = %spose[i];\n"
            "        st->filter_primed = 1;\n"
            "    }\n"
            "    for (i = 0; i < %sNUM_TARGETS; i++) {\n"
            "        st->filtered[i] = st->filtered[i] + %sFILTER_ALPHA * (targets[i] - st->filtered[i]);\n"
            "        targets[i] = st->filtered[i];\n"
            "    }\n", U, P, U, U);
    sb_printf(b, "    return 0;\n}\n\n");
    sb_printf(b,
        "int %sstate_step_array(%sstate *st, const %sreal a[%sNUM_SENSORS], const %sscales *sc,\n"
        "    %sreal targets[%sNUM_TARGETS])\n{\n"
        "    %ssensors s;\n"
        "    int i;\n"
        "    if (!a) return -1;\n"
        "    for (i = 0; i < 7; i++) s.joint[i] = a[i];\n"
        "    s.contact[0] = a[7];\n"
        "    s.contact[1] = a[8];\n"
        "    s.foot_offset[0][0] = a[9];\n"
        "    s.foot_offset[0][1] = a[10];\n"
        "    s.foot_offset[1][0] = a[11];\n"
        "    s.foot_offset[1][1] = a[12];\n"
        "    s.waist_height = a[13];\n"
        "    s.com_vel[0] = a[14];\n"
        "    s.com_vel[1] = a[15];\n"
        "%s"
        "    return %sstate_step(st, &s, sc, targets);\n"
        "}\n\n",
        P, P, P, U, P, P, U, P, G->vest ? "    for (i = 0; i < 3; i++) s.waist_angles[i] = a[16 + i];\n" : "", P);
    sb_printf(b,
        "void %sreset(void) { %sstate_reset(&%sstatic_state); }\n\n"
        "int %sstep(const %ssensors *s, const %sscales *sc, %sreal targets[%sNUM_TARGETS])\n{\n"
        "    return %sstate_step(&%sstatic_state, s, sc, targets);\n}\n\n"
        "int %sstep_array(const %sreal s[%sNUM_SENSORS], const %sscales *sc, %sreal targets[%sNUM_TARGETS])\n{\n"
        "    return %sstate_step_array(&%sstatic_state, s, sc, targets);\n}\n",
        P, P, P,
        P, P, P, P, U, P, P,
        P, P, U, P, P, U, P, P);
}

static const char *base_name(const char *path)
{
    const char *s = strrchr(path, '/');
    return s ? s + 1 : path;
}

static nb_status export_text_c_locale(const nb_genome *g, const nb_export_options *opt, const char *hname,
                                      char **c_text, char **h_text, char *msg, size_t msg_size);

/* The generated source's numbers use '.' whatever the host's locale. */
static nb_status export_text(const nb_genome *g, const nb_export_options *opt, const char *hname, char **c_text,
                             char **h_text, char *msg, size_t msg_size)
{
    nb_c_numeric cn;
    nb_status s;
    nb_c_numeric_enter(&cn);
    s = export_text_c_locale(g, opt, hname, c_text, h_text, msg, msg_size);
    nb_c_numeric_leave(&cn);
    return s;
}

static nb_status export_text_c_locale(const nb_genome *g, const nb_export_options *opt, const char *hname,
                                      char **c_text, char **h_text, char *msg, size_t msg_size)
{
    nb_export_options o;
    gen G;
    csr c;
    sbuf bc = {NULL, 0, 0, 0}, bh = {NULL, 0, 0, 0};
    char hdef[MAX_PREFIX + 16];
    size_t i;
    sig_kind sig = SIG_LIBM;
    nb_status s;
    int ni, clock = 0, vest = 0, gated = 0;
    if (opt) o = *opt;
    else nb_export_options_default(&o);
    if (!o.prefix) o.prefix = "nbc_";
    ni = nb_genome_num_inputs(g);
    if (nb_controller_inputs_layout_gated(ni, &clock, &vest, &gated, NULL, 0) != NB_OK ||
        (nb_genome_num_outputs(g) != nb_controller_outputs_for(0) && nb_genome_num_outputs(g) != nb_controller_outputs_for(1)))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                       "export: controller genome must have %d inputs (%d with the clock, %d with the vestibular sense, %d with "
                       "both; %d or %d with gated inputs) and %d outputs (%d with the ankles), this one has %d and %d",
                       NB_CONTROLLER_NUM_INPUTS, nb_controller_inputs_for(1, 0), nb_controller_inputs_for(0, 1),
                       nb_controller_inputs_for(1, 1), nb_controller_inputs_for_gated(1, 0, 1), nb_controller_inputs_for_gated(1, 1, 1),
                       NB_CONTROLLER_NUM_OUTPUTS, nb_controller_outputs_for(1), ni, nb_genome_num_outputs(g));
    /* the clock: nb_controller_state_set_clock's rules, in its order */
    if (!isfinite(o.clock_hz) || o.clock_hz < 0 || o.clock_hz > 10)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "export: clock: clock_hz = %g is out of range [0, 10]", o.clock_hz);
    if (!isfinite(o.period_s) || o.period_s <= 0 || o.period_s > 1)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "export: period_s = %g (the control period of the filter and the clock) "
                       "is out of range (0, 1]", o.period_s);
    if (o.clock_hz > 0 && !clock)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "export: clock: clock_hz = %g, but the controller's genome has %d "
                       "inputs, none for the clock (%d with it)", o.clock_hz, ni, ni + NB_CONTROLLER_NUM_CLOCK_INPUTS);
    /* phase resetting: nb_controller_state_set_clock_reset's rules, in its order */
    if (!isfinite(o.ankle_offset_range) || !(o.ankle_offset_range > 0) || o.ankle_offset_range > 1)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "export: ankle_offset_range = %g, not in (0, 1]", o.ankle_offset_range);
    if (o.clock_reset != 0 && o.clock_reset != 1)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "export: clock reset: clock_reset = %d (0 or 1)", o.clock_reset);
    if (o.clock_reset && !clock)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "export: clock reset: clock_reset = 1, but the controller's genome "
                       "has %d inputs, none for the clock (%d with it)", ni, ni + NB_CONTROLLER_NUM_CLOCK_INPUTS);
    if ((s = check_prefix(o.prefix, msg, msg_size)) != NB_OK) return s;
    if (o.precision != NB_EXPORT_DOUBLE && o.precision != NB_EXPORT_FLOAT)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "export: precision %d is neither double (0) nor float (1)",
                       (int)o.precision);
    if (o.scales && !scales_ok(o.scales))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                       "export: scales (waist_height %g, speed %g, length %g) must be finite and > 0",
                       o.scales->waist_height, o.scales->speed, o.scales->length);
    if (!hname) {
        snprintf(hdef, sizeof hdef, "%scontroller.h", o.prefix);
        hname = hdef;
    }
    for (i = 0; hname[i]; i++)
        if (hname[i] == '"' || hname[i] == '\\' || hname[i] == '\n')
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "export: header name '%s' cannot go in an #include", hname);
    if ((s = probe_sigmoid(&sig, msg, msg_size)) != NB_OK) return s;
    if ((s = csr_build(g, &c, msg, msg_size)) != NB_OK) return s;
    memset(&G, 0, sizeof G);
    G.P = o.prefix;
    for (i = 0; o.prefix[i]; i++) G.U[i] = (char)toupper((unsigned char)o.prefix[i]);
    G.U[i] = 0;
    G.flt = o.precision == NB_EXPORT_FLOAT;
    G.lit = G.flt ? "f" : "";
    G.sig = sig;
    if (G.flt) G.expf_ = "expf";
    else if (sig == SIG_LIBM) G.expf_ = "exp";
    else {
        snprintf(G.expname, sizeof G.expname, "%sexp", o.prefix);
        G.expf_ = G.expname;
    }
    G.itype = (c.n <= 65535 && c.nc <= 65535) ? "uint16_t" : "int32_t";
    G.clock = clock;
    G.vest = vest;
    G.vi = NB_CONTROLLER_NUM_INPUTS + (clock ? NB_CONTROLLER_NUM_CLOCK_INPUTS : 0);
    G.gated = gated;
    G.reset = o.clock_reset;
    G.ank = nb_genome_num_outputs(g) == nb_controller_outputs_for(1);
    G.ank_range = o.ankle_offset_range;
    G.cycles = o.clock_hz * o.period_s;   /* st->clock_cycles of nb_controller_state_set_clock */
    G.cstep = (unsigned long long)ldexp(G.cycles - floor(G.cycles), 64);
    if ((s = nb_controller_filter_alpha(o.filter_tau_s, o.period_s, &G.alpha, msg, msg_size)) != NB_OK) {
        csr_free(&c);
        return s;
    }
    gen_header(&bh, &G, &c, &o);
    gen_source(&bc, &G, &c, &o, hname);
    csr_free(&c);
    if (bc.oom || bh.oom || !bc.p || !bh.p) {
        free(bc.p);
        free(bh.p);
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "export: out of memory");
    }
    *c_text = bc.p;
    *h_text = bh.p;
    return NB_OK;
}

nb_status nb_controller_export_c_text(const nb_genome *g, const nb_export_options *opt, char **c_text, char **h_text,
                                      char *msg, size_t msg_size)
{
    if (c_text) *c_text = NULL;
    if (h_text) *h_text = NULL;
    if (!g || !c_text || !h_text)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_controller_export_c_text: NULL argument");
    return export_text(g, opt, opt ? opt->header_name : NULL, c_text, h_text, msg, msg_size);
}

void nb_export_text_free(char *text) { free(text); }

/* ------------------------------------------------------------------ files */

/* Writes text to a fresh temporary file next to path; *tmp receives its (allocated) name. */
/* The folder of path (its identity: device and inode) and its last component. Returns 0, -1 if the
 * folder cannot be examined, -2 if memory ran out. */
static int folder_of(const char *path, struct stat *st, const char **base)
{
    const char *slash = strrchr(path, '/');
    size_t dl = slash ? (size_t)(slash - path) : 0;
    char *dir = (char *)malloc(dl + 2);
    int r;
    if (!dir) return -2;
    if (!slash) strcpy(dir, ".");
    else if (dl == 0) strcpy(dir, "/");
    else {
        memcpy(dir, path, dl);
        dir[dl] = '\0';
    }
    r = stat(dir, st);
    free(dir);
    *base = slash ? slash + 1 : path;
    return r == 0 ? 0 : -1;
}

/* Whether two paths name the same file: the same inode when both exist, else the same name in the
 * same folder (so "a.c" and "./a.c" are one file, as are names reached through a symlinked folder).
 * Returns 1, 0, or -2 if memory ran out. */
static int same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    const char *ba, *bb;
    int ra, rb;
    if (strcmp(a, b) == 0) return 1;
    if (stat(a, &sa) == 0 && stat(b, &sb) == 0) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    ra = folder_of(a, &sa, &ba);
    rb = ra == -2 ? -2 : folder_of(b, &sb, &bb);
    if (ra == -2 || rb == -2) return -2;
    if (ra != 0 || rb != 0) return 0;   /* a missing folder: the write reports it */
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino && strcmp(ba, bb) == 0;
}

/* What was at the header's path before an export, so that a failed export can put it back:
 * nothing, a regular file (kept as a hard link beside it, or as its text where links are not
 * possible), or a symlink (its target text). Anything else (a folder, a FIFO) is refused up front:
 * it is not a header, and renaming over it would lose it. */
typedef struct hdr_backup {
    int kind;       /* 0 none, 1 hard link `link`, 2 text `text`, 3 symlink to `text` */
    char *link;
    char *text;
    size_t len;
} hdr_backup;

static nb_status backup_header(const char *h, hdr_backup *bk, char *msg, size_t msg_size)
{
    struct stat st;
    memset(bk, 0, sizeof *bk);
    if (lstat(h, &st) != 0) {
        if (errno == ENOENT) return NB_OK;
        return nb_fail(msg, msg_size, NB_ERR_IO, "export: cannot examine '%s': %s", h, strerror(errno));
    }
    if (S_ISLNK(st.st_mode)) {
        size_t cap = (size_t)st.st_size + 2;
        ssize_t n;
        if (!(bk->text = (char *)malloc(cap))) return nb_fail(msg, msg_size, NB_ERR_NOMEM, "export: out of memory");
        n = readlink(h, bk->text, cap - 1);
        if (n < 0 || (size_t)n >= cap - 1) {
            free(bk->text);
            bk->text = NULL;
            return nb_fail(msg, msg_size, NB_ERR_IO, "export: cannot read the symlink '%s'", h);
        }
        bk->text[n] = '\0';
        bk->kind = 3;
        return NB_OK;
    }
    if (!S_ISREG(st.st_mode))
        return nb_fail(msg, msg_size, NB_ERR_IO, "export: '%s' exists and is not a regular file", h);
    {
        size_t n = strlen(h) + 40;
        int k;
        if (!(bk->link = (char *)malloc(n))) return nb_fail(msg, msg_size, NB_ERR_NOMEM, "export: out of memory");
        for (k = 0; k < 100; k++) {
            snprintf(bk->link, n, "%s.bak.%ld.%d", h, (long)getpid(), k);
            if (link(h, bk->link) == 0) {
                bk->kind = 1;
                return NB_OK;
            }
            if (errno != EEXIST) break;
        }
        free(bk->link);
        bk->link = NULL;
    }
    /* no hard links here: keep its text */
    if (nb_file_read(h, &bk->text, &bk->len, NULL, 0) != NB_OK)
        return nb_fail(msg, msg_size, NB_ERR_IO, "export: cannot keep a copy of '%s' while replacing it", h);
    bk->kind = 2;
    return NB_OK;
}

static int restore_header(const char *h, hdr_backup *bk)
{
    switch (bk->kind) {
    case 0: return remove(h) == 0 || errno == ENOENT ? 0 : -1;
    case 1:
        if (rename(bk->link, h) != 0) return -1;
        free(bk->link);
        bk->link = NULL;
        bk->kind = 0;
        return 0;
    case 2: return nb_file_write_atomic(h, bk->text, bk->len, NULL, 0) == NB_OK ? 0 : -1;
    default: return (remove(h) == 0 && symlink(bk->text, h) == 0) ? 0 : -1;
    }
}

static void drop_backup(hdr_backup *bk)
{
    if (bk->link) {
        (void)unlink(bk->link);
        free(bk->link);
    }
    free(bk->text);
    memset(bk, 0, sizeof *bk);
}

nb_status nb_controller_export_c(const nb_genome *g, const char *c_path, const char *h_path,
                                 const nb_export_options *opt, char *msg, size_t msg_size)
{
    char *hp = NULL, *ctext = NULL, *htext = NULL, *ctmp = NULL, *htmp = NULL;
    const char *hname;
    nb_status s;
    int err;
    if (!g || !c_path || !*c_path)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_controller_export_c: NULL genome or empty source path");
    if (!h_path || !*h_path) {
        size_t n = strlen(c_path);
        hp = (char *)malloc(n + 3);
        if (!hp) return nb_fail(msg, msg_size, NB_ERR_NOMEM, "export: out of memory");
        memcpy(hp, c_path, n + 1);
        if (n > 2 && strcmp(c_path + n - 2, ".c") == 0) hp[n - 1] = 'h';
        else memcpy(hp + n, ".h", 3);
        h_path = hp;
    }
    if ((err = same_file(h_path, c_path)) != 0) {
        if (err == -2) nb_fail(msg, msg_size, NB_ERR_NOMEM, "export: out of memory");
        else nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "export: source '%s' and header '%s' are the same file", c_path, h_path);
        free(hp);
        return err == -2 ? NB_ERR_NOMEM : NB_ERR_INVALID_ARG;
    }
    hname = opt && opt->header_name ? opt->header_name : base_name(h_path);
    s = export_text(g, opt, hname, &ctext, &htext, msg, msg_size);
    if (s == NB_OK) s = nb__file_write_tmp(h_path, htext, strlen(htext), &htmp, msg, msg_size);
    if (s == NB_OK) s = nb__file_write_tmp(c_path, ctext, strlen(ctext), &ctmp, msg, msg_size);
    if (s == NB_OK) {
        /* Two renames: if the source's fails after the header's, the old header goes back. */
        hdr_backup bk;
        s = backup_header(h_path, &bk, msg, msg_size);
        if (s == NB_OK) {
            s = nb__file_commit(htmp, h_path, msg, msg_size);
            htmp = NULL;   /* freed (and removed on failure) by commit */
            if (s == NB_OK) {
                s = nb__file_commit(ctmp, c_path, msg, msg_size);
                ctmp = NULL;
                if (s != NB_OK && restore_header(h_path, &bk) != 0) {
                    size_t n = strlen(msg ? msg : "");
                    if (msg && msg_size > n + 1)
                        snprintf(msg + n, msg_size - n, "; and the old '%s' could not be put back", h_path);
                }
            }
        }
        drop_backup(&bk);
    }
    if (htmp) {
        remove(htmp);
        free(htmp);
    }
    if (ctmp) {
        remove(ctmp);
        free(ctmp);
    }
    free(ctext);
    free(htext);
    free(hp);
    return s;
}
