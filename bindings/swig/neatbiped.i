/* neatbiped.i — the language-neutral SWIG interface of libneatbiped.
 *
 * No %module here: each language has its own module file (bindings/<lang>/) that sets %module,
 * includes its typemaps, defines the status -> exception hook and then %includes this file.
 *
 * Contract for the language module file:
 *   - %exception must call nbs_clear() before $action and, when nbs_failed() afterwards, raise the
 *     language's exception for nbs_status() with the text nbs_message() (this file records every
 *     failing C status there; a C status never passes silently);
 *   - typemaps for the array patterns used below:
 *       (const double *IN_ARRAY1, int DIM1)   a vector in (any length; the callee checks it)
 *       double ARGOUT_ARRAY1[ANY]             a fixed-size vector out
 *       (double *ARGOUT_ARRAY1, int DIM1)     a vector out whose length the caller passes
 *       (const int *IN_IARRAY1, int DIM1)     an int vector in (any length; the callee checks it)
 *       (int *ARGOUT_IARRAY1, int DIM1)       an int vector out whose length the caller passes
 *       (uint64_t *ARGOUT_U64ARRAY1, int DIM1) a uint64 vector out whose length the caller passes
 *       (const nb_motif_result *const *IN_RESULTS, int NUM_RESULTS)
 *                                             a sequence of MotifResult objects (None -> NULL),
 *                                             each kept alive for the call
 *       (const nb_replay *const *IN_REPLAYS, int NUM_REPLAYS)   the same for Replay objects
 *     (a call with two input vectors %apply's the IN_ARRAY1 pattern to named pairs, e.g.
 *     (const double *novelty, int num_novelty): the same typemap, no new one);
 *   - objects that borrow from a parent (marked "borrows" below) must keep the parent alive.
 *
 * Handles become classes: Genome, Network, NetworkState, Population, Biped, Controller,
 * ControllerState, Trial, ChampionDocument, Checkpoint (a run checkpoint; its population() is a
 * view that borrows it); plain C structs become value classes: NeatConfig, PopStats, NodeInfo,
 * ConnInfo, Morphology, BipedConfig, TrialConfig, TrialResult, ControllerScales, BodySpec,
 * ChampionResult, RunState.
 * Motif analysis (motif.h): Digraph (handle, guarded), MotifResult (immutable handle), and the
 * value classes MotifConfig, MotifClass, MotifStatC. Replay viewer (viewer.h): Replay (handle).
 * Novelty search (novelty.h): NoveltyArchive (handle, guarded) and the function novelty_blend_into.
 *
 * Concurrency: objects that a long call may be using while the language runtime lets other threads
 * run (Population, Biped, Trial, and a Population's genome views) carry a small atomic guard; a call
 * that would race with a long call on the same object fails with NB_ERR_STATE instead of crashing.
 * Many readers (genome views of one Population evaluated on many threads, set_fitness) may run at
 * once; advance/load need the Population alone. */

%{
#include "neatbiped/neatbiped.h"
#include "neatbiped/export.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ------------------------------------------------------------------ last error, per thread */
#if defined(_MSC_VER)
#  define NBS_TLS __declspec(thread)
#elif defined(__STDC_VERSION__) && __STDC_VERSION__ >= 201112L && !defined(__STDC_NO_THREADS__)
#  define NBS_TLS _Thread_local
#else
#  define NBS_TLS __thread
#endif

typedef struct nbs_error { nb_status status; char msg[1024]; } nbs_error;
static NBS_TLS nbs_error nbs_err;

static void nbs_clear(void) { nbs_err.status = NB_OK; nbs_err.msg[0] = '\0'; }
static int nbs_failed(void) { return nbs_err.status != NB_OK; }
static nb_status nbs_status(void) { return nbs_err.status; }
static const char *nbs_message(void) { return nbs_err.msg[0] ? nbs_err.msg : nb_status_str(nbs_err.status); }
#define NBS_MSG nbs_err.msg, sizeof nbs_err.msg

/* Records s (when not NB_OK); the message is whatever the C call wrote into NBS_MSG, or the status name. */
static int nbs_check(nb_status s)
{
    if (s == NB_OK) return 0;
    nbs_err.status = s;
    if (!nbs_err.msg[0]) snprintf(nbs_err.msg, sizeof nbs_err.msg, "%s", nb_status_str(s));
    return 1;
}

/* Records an error raised by the bindings themselves. */
static int nbs_fail(nb_status s, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(nbs_err.msg, sizeof nbs_err.msg, fmt, ap);
    va_end(ap);
    nbs_err.status = s;
    return 1;
}

static char *nbs_strdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = (char *)malloc(n);
    if (d) memcpy(d, s, n);
    else nbs_fail(NB_ERR_NOMEM, "out of memory copying a string of %lu bytes", (unsigned long)n);
    return d;
}

/* Library strings (nb_free) copied into plain malloc memory, which SWIG's %newobject frees. */
static char *nbs_take_string(char *lib_text)
{
    char *d = lib_text ? nbs_strdup(lib_text) : NULL;
    nb_free(lib_text);
    return d;
}

/* ------------------------------------------------------------------ guards (atomic, fail-fast) */
#if defined(__GNUC__) || defined(__clang__)
#  define NBS_LOAD(p) __atomic_load_n((p), __ATOMIC_ACQUIRE)
#  define NBS_CAS(p, expect, want) __atomic_compare_exchange_n((p), &(expect), (want), 0, __ATOMIC_ACQ_REL, __ATOMIC_ACQUIRE)
#  define NBS_ADD(p, v) __atomic_add_fetch((p), (v), __ATOMIC_ACQ_REL)
#  define NBS_STORE(p, v) __atomic_store_n((p), (v), __ATOMIC_RELEASE)
#else
#  error "libneatbiped bindings: no atomic builtins for this compiler"
#endif

/* guard > 0: that many readers; -1: one writer; 0: free. */
static int nbs_read_enter(int *guard, const char *what)
{
    int v = NBS_LOAD(guard);
    for (;;) {
        if (v < 0) return nbs_fail(NB_ERR_STATE, "%s is being changed by another thread (advance/step/run in progress)", what);
        if (NBS_CAS(guard, v, v + 1)) return 0;
    }
}
static void nbs_read_leave(int *guard) { NBS_ADD(guard, -1); }
static int nbs_write_enter(int *guard, const char *what)
{
    int zero = 0;
    if (NBS_CAS(guard, zero, -1)) return 0;
    return nbs_fail(NB_ERR_STATE, "%s is in use by another thread", what);
}
static void nbs_write_leave(int *guard) { NBS_STORE(guard, 0); }

/* ------------------------------------------------------------------ live handle count */
/* Number of live handle objects (Genome, Population, Network, NetworkState, Biped, Controller,
 * ControllerState, Trial, views included): constructors add one, destructors remove one, so a
 * test can prove that every object is freed exactly once. */
static long nbs_live;
#define NBS_LIVE_INC() ((void)NBS_ADD(&nbs_live, 1))
#define NBS_LIVE_DEC() ((void)NBS_ADD(&nbs_live, -1))

/* ------------------------------------------------------------------ wrapper structs */
/* A Population owns its nb_pop, or (ck != NULL) is the view of a Checkpoint's, which it then
 * borrows (the language keeps the Checkpoint alive) and whose guard it shares: gp is the guard in
 * use, &guard or &ck->guard. */
struct nb_swig_ckpt { nb_checkpoint *ck; int guard; };
struct nb_swig_pop { nb_pop *p; int guard; int *gp; struct nb_swig_ckpt *ck; };

/* A Genome either owns its nb_genome or is a view of individual `index` of a Population in
 * generation `generation`; a view turns stale (NB_ERR_STATE) once the Population advances. */
struct nb_swig_genome {
    nb_genome *own;
    struct nb_swig_pop *pop;
    int index, generation;
};

/* A Biped owns its nb_biped, or is a read-only view of a Trial's. */
struct nb_swig_trial;
struct nb_swig_biped { nb_biped *b; struct nb_swig_trial *trial; int guard; };
struct nb_swig_trial { nb_trial *t; int guard; int ankles; };   /* ankles: trial.ankle_outputs */
struct nb_swig_cstate { nb_controller_state *st; void *mem; const nb_controller *ctrl; };
struct nb_swig_nstate { nb_net_state *st; const nb_net *net; };
struct nb_swig_gait { nb_gait *g; };
/* A NoveltyArchive: score and entry read it (read guard; score runs with Python's GIL released),
 * add changes it (write guard). */
struct nb_swig_novelty { nb_novelty *a; int guard; };
/* A Digraph: census, randomisation and analysis read it with the GIL released (read guard);
 * add_edge needs it alone (write guard). */
struct nb_swig_digraph { nb_digraph *g; int guard; };

typedef struct nb_swig_ckpt nb_swig_ckpt;
typedef struct nb_swig_pop nb_swig_pop;
typedef struct nb_swig_genome nb_swig_genome;
typedef struct nb_swig_biped nb_swig_biped;
typedef struct nb_swig_trial nb_swig_trial;
typedef struct nb_swig_cstate nb_swig_cstate;
typedef struct nb_swig_nstate nb_swig_nstate;
typedef struct nb_swig_gait nb_swig_gait;
typedef struct nb_swig_novelty nb_swig_novelty;
typedef struct nb_swig_digraph nb_swig_digraph;

/* A Trial's biped view shares the Trial's guard. */
#define NBS_BGUARD(w) ((w)->trial ? &(w)->trial->guard : &(w)->guard)

static nb_swig_genome *nbs_genome_wrap(nb_genome *g)
{
    nb_swig_genome *w;
    if (!g) return NULL;
    w = (nb_swig_genome *)calloc(1, sizeof *w);
    if (!w) { nb_genome_destroy(g); nbs_fail(NB_ERR_NOMEM, "out of memory wrapping a genome"); return NULL; }
    w->own = g;
    NBS_LIVE_INC();
    return w;
}

/* A Population wrapper of p: its owner (ck == NULL; p is destroyed on failure), or the view of
 * checkpoint ck's population. */
static nb_swig_pop *nbs_pop_wrap(nb_pop *p, nb_swig_ckpt *ck)
{
    nb_swig_pop *w;
    if (!p) return NULL;
    w = (nb_swig_pop *)calloc(1, sizeof *w);
    if (!w) { if (!ck) nb_pop_destroy(p); nbs_fail(NB_ERR_NOMEM, "out of memory wrapping a population"); return NULL; }
    w->p = p;
    w->ck = ck;
    w->gp = ck ? &ck->guard : &w->guard;
    NBS_LIVE_INC();
    return w;
}

/* A Checkpoint wrapper of ck (destroyed on failure). */
static nb_swig_ckpt *nbs_ckpt_wrap(nb_checkpoint *ck)
{
    nb_swig_ckpt *w;
    if (!ck) return NULL;
    w = (nb_swig_ckpt *)calloc(1, sizeof *w);
    if (!w) { nb_checkpoint_destroy(ck); nbs_fail(NB_ERR_NOMEM, "out of memory wrapping a checkpoint"); return NULL; }
    w->ck = ck;
    NBS_LIVE_INC();
    return w;
}

/* Resolves a Genome for reading; a view also takes a read guard on its Population, released by
 * nbs_genome_release. NULL (error recorded) if g is None, stale or the Population is busy. */
static const nb_genome *nbs_genome_acquire(const nb_swig_genome *g, const char *arg)
{
    const nb_genome *r;
    if (!g) { nbs_fail(NB_ERR_INVALID_ARG, "%s: a Genome is required, got None", arg); return NULL; }
    if (g->own) return g->own;
    if (nbs_read_enter(g->pop->gp, "the Population of this genome view")) return NULL;
    if (nb_pop_generation(g->pop->p) != g->generation) {
        nbs_fail(NB_ERR_STATE, "%s: stale genome view: individual %d of generation %d, but the Population is now at "
                 "generation %d (clone() a genome to keep it across advance())",
                 arg, g->index, g->generation, nb_pop_generation(g->pop->p));
        nbs_read_leave(g->pop->gp);
        return NULL;
    }
    r = nb_pop_genome(g->pop->p, g->index);
    if (!r) {
        nbs_fail(NB_ERR_INTERNAL, "%s: the Population has no individual %d", arg, g->index);
        nbs_read_leave(g->pop->gp);
    }
    return r;
}
static void nbs_genome_release(const nb_swig_genome *g)
{
    if (g && !g->own) nbs_read_leave(g->pop->gp);
}

/* 19 sensor values: joint[0..6], contact right, left, foot_offset right x, y, left x, y,
 * waist_height, com_vel x, y, waist roll, pitch, yaw (the order of nb_biped_sensors, and of export.h's
 * P_step_array for a vestibular genome). The first 16 are the sensors of before the vestibular sense
 * (a plain export's array), which from_array still accepts: the waist's angles are then 0. */
#define NB_SENSOR_COUNT 19
#define NB_SENSOR_COUNT_NO_ANGLES 16
static void nbs_sensors_to_array(const nb_biped_sensors *s, double v[NB_SENSOR_COUNT])
{
    int i;
    for (i = 0; i < NB_CTRL_COUNT; i++) v[i] = s->joint[i];
    v[7] = s->contact[0]; v[8] = s->contact[1];
    v[9] = s->foot_offset[0][0]; v[10] = s->foot_offset[0][1];
    v[11] = s->foot_offset[1][0]; v[12] = s->foot_offset[1][1];
    v[13] = s->waist_height; v[14] = s->com_vel[0]; v[15] = s->com_vel[1];
    v[16] = s->waist_angles[0]; v[17] = s->waist_angles[1]; v[18] = s->waist_angles[2];
}
static int nbs_sensors_from_array(const double *v, int n, nb_biped_sensors *s)
{
    int i;
    if (n != NB_SENSOR_COUNT && n != NB_SENSOR_COUNT_NO_ANGLES)
        return nbs_fail(NB_ERR_INVALID_ARG, "sensors: %d values given, %d needed (or %d without the waist's roll, pitch and yaw)",
                        n, NB_SENSOR_COUNT, NB_SENSOR_COUNT_NO_ANGLES);
    memset(s, 0, sizeof *s);   /* 16 values: the waist's angles (the vestibular inputs) 0 */
    for (i = 0; i < NB_CTRL_COUNT; i++) s->joint[i] = v[i];
    s->contact[0] = v[7]; s->contact[1] = v[8];
    s->foot_offset[0][0] = v[9]; s->foot_offset[0][1] = v[10];
    s->foot_offset[1][0] = v[11]; s->foot_offset[1][1] = v[12];
    s->waist_height = v[13]; s->com_vel[0] = v[14]; s->com_vel[1] = v[15];
    if (n == NB_SENSOR_COUNT) { s->waist_angles[0] = v[16]; s->waist_angles[1] = v[17]; s->waist_angles[2] = v[18]; }
    return 0;
}

static int nbs_need_len(const char *what, int n, int want)
{
    if (n == want) return 0;
    return nbs_fail(NB_ERR_INVALID_ARG, "%s: %d values given, %d needed", what, n, want);
}

/* Inputs of a network step must be finite: NaN or infinity would spread through every neuron it
 * reaches and stay in the recurrent state. */
static int nbs_need_finite(const char *what, const double *v, int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (!isfinite(v[i])) return nbs_fail(NB_ERR_INVALID_ARG, "%s: input %d is %g (inputs must be finite)", what, i, v[i]);
    return 0;
}

static const char *nbs_sensor_names[NB_SENSOR_COUNT] = {
    "joint_spine_transverse", "joint_hip_r_coronal", "joint_hip_r_sagittal", "joint_knee_r",
    "joint_hip_l_coronal", "joint_hip_l_sagittal", "joint_knee_l", "contact_r", "contact_l",
    "foot_r_x", "foot_r_y", "foot_l_x", "foot_l_y", "waist_height", "com_vel_x", "com_vel_y",
    "waist_roll", "waist_pitch", "waist_yaw"};

/* ------------------------------------------------------------------ motif helpers */
static nb_swig_digraph *nbs_digraph_wrap(nb_digraph *g)
{
    nb_swig_digraph *w;
    if (!g) return NULL;
    w = (nb_swig_digraph *)calloc(1, sizeof *w);
    if (!w) { nb_digraph_destroy(g); nbs_fail(NB_ERR_NOMEM, "out of memory wrapping a graph"); return NULL; }
    w->g = g;
    NBS_LIVE_INC();
    return w;
}

/* Text of a class drawing (dot != 0: DOT, else SVG) in plain malloc memory; NULL with the error recorded. */
static char *nbs_class_text(int dot, int size, int id, const char *caption)
{
    size_t need = 0;
    char *buf;
    nb_status s = dot ? nb_motif_class_dot(size, id, caption, NULL, 0, &need, NBS_MSG)
                      : nb_motif_class_svg(size, id, caption, NULL, 0, &need, NBS_MSG);
    if (s != NB_OK && s != NB_ERR_BUFFER) {
        nbs_fail(s, "motif_class_%s: no %d-node class %d (sizes 3 and 4; ids 0..%d and 0..%d)", dot ? "dot" : "svg",
                 size, id, NB_MOTIF_NUM_CLASSES3 - 1, NB_MOTIF_NUM_CLASSES4 - 1);
        return NULL;
    }
    buf = (char *)malloc(need + 1);
    if (!buf) { nbs_fail(NB_ERR_NOMEM, "out of memory for a %lu-byte drawing", (unsigned long)need); return NULL; }
    s = dot ? nb_motif_class_dot(size, id, caption, buf, need + 1, NULL, NBS_MSG)
            : nb_motif_class_svg(size, id, caption, buf, need + 1, NULL, NBS_MSG);
    if (nbs_check(s)) { free(buf); return NULL; }
    return buf;
}

static int nbs_need_size(const char *what, int size, int allow_both)
{
    if (size == 3 || size == 4 || (allow_both && size == 0)) return 0;
    return nbs_fail(NB_ERR_INVALID_ARG, "%s: size = %d (expected 3, 4%s)", what, size, allow_both ? " or 0 for both" : "");
}

/* ------------------------------------------------------------------ novelty helpers */
static nb_swig_novelty *nbs_novelty_wrap(nb_novelty *a)
{
    nb_swig_novelty *w;
    if (!a) return NULL;
    w = (nb_swig_novelty *)calloc(1, sizeof *w);
    if (!w) { nb_novelty_destroy(a); nbs_fail(NB_ERR_NOMEM, "out of memory wrapping a novelty archive"); return NULL; }
    w->a = a;
    NBS_LIVE_INC();
    return w;
}

/* The number of behaviours in a flat vector of num_values values, dims a row (-1, error recorded,
 * if num_values is not a multiple of dims). */
static int nbs_novelty_rows(const char *what, int num_values, int dims)
{
    if (dims < 1 || num_values % dims != 0) {
        nbs_fail(NB_ERR_INVALID_ARG, "%s: %d behaviour values given, not a multiple of the archive's dims %d", what,
                 num_values, dims);
        return -1;
    }
    return num_values / dims;
}
%}

/* ------------------------------------------------------------------ the C headers: data only */
#define NB_API
/* Free functions of the headers are not wrapped as such (their pointer arguments need the
 * classes below); structs, enums and #define constants are. */
%rename("$ignore", regextarget=1, %$isfunction) "^nb_";
%ignore nb_biped_sensors;
%ignore nb_export_options;
/* The array members of nb_body_spec come back as flat vectors (BodySpec methods below). */
%ignore nb_body_spec::seg_size;
%ignore nb_body_spec::seg_mass;
%ignore nb_body_spec::seg_inertia;
%ignore nb_body_spec::dof_range;
%ignore nb_body_spec::dof_torque;

%rename(NeatConfig) nb_neat_config;
%rename(NodeInfo) nb_node_info;
%rename(ConnInfo) nb_conn_info;
%rename(PopStats) nb_pop_stats;
%rename(Morphology) nb_morph;
%rename(BipedConfig) nb_biped_config;
%rename(ControllerScales) nb_controller_scales;
%rename(TrialConfig) nb_trial_config;
#ifndef SWIGJAVA   /* Java's name is its own (bindings/java/neatbiped_java.i) */
%rename(for_generation) nb_trial_config::x_for_generation;
%rename(for_judge) nb_trial_config::x_for_judge;
#endif
%rename(TrialResult) nb_trial_result;
%rename(Genome) nb_swig_genome;
%rename(Population) nb_swig_pop;
%rename(Network) nb_net;
%rename(NetworkState) nb_swig_nstate;
%rename(Biped) nb_swig_biped;
%rename(Controller) nb_controller;
%rename(ControllerState) nb_swig_cstate;
%rename(Trial) nb_swig_trial;
%rename(Gait) nb_swig_gait;
%rename(NoveltyArchive) nb_swig_novelty;
%rename(BodySpec) nb_body_spec;
%rename(Digraph) nb_swig_digraph;
%rename(MotifConfig) nb_motif_config;
%rename(MotifClass) nb_motif_class;
%rename(MotifStatC) nb_motif_stat;
%rename(MotifResult) nb_motif_result;
%rename(Replay) nb_replay;
%rename(ChampionDocument) nb_champion;
%rename(ChampionResult) nb_champion_result;
/* the provenance's strings are borrowed from the champion: read through ChampionDocument's getters */
%ignore nb_provenance;
/* a run checkpoint: the opaque nb_checkpoint is wrapped as nb_swig_ckpt (the guard its population
 * view shares); its run state is a value class */
%ignore nb_checkpoint;
%rename(Checkpoint) nb_swig_ckpt;
%rename(RunState) nb_run_state;
/* A frame's arrays are read through the page or the C API; the bindings give counts and results. */
%ignore nb_replay_frame;

/* Values made by the library's checked constructors are read-only through the bindings. */
%immutable nb_morph::name;
%immutable nb_morph::sex;
%immutable nb_morph::height_m;
%immutable nb_morph::mass_kg;
%immutable nb_morph::breadth_m;
%immutable nb_trial_result::fitness;
%immutable nb_trial_result::distance_m;
%immutable nb_trial_result::duration_s;
%immutable nb_trial_result::termination;
%immutable nb_trial_result::ticks;
%immutable nb_trial_result::path_samples;
%ignore nb_trial_result::path_m;   /* a 2-D array: read through path_x / path_y */
%immutable nb_champion_result::distance_m;
%immutable nb_champion_result::duration_s;
%immutable nb_champion_result::termination;
%immutable nb_champion_result::harness;
%immutable nb_champion_result::fitness_in_generation;
%immutable nb_champion_result::fitness;
%immutable nb_body_spec::total_mass;
%immutable nb_body_spec::leg_length;
%immutable nb_body_spec::hip_offset;
%immutable nb_body_spec::ankle_offset;
%immutable nb_body_spec::stature;
%immutable nb_motif_class::size;
%immutable nb_motif_class::id;
%immutable nb_motif_class::code;
%immutable nb_motif_class::igraph_isoclass;
%immutable nb_motif_class::num_edges;
%immutable nb_motif_class::num_mutual;
%immutable nb_motif_stat::size;
%immutable nb_motif_stat::id;
%immutable nb_motif_stat::real;
%immutable nb_motif_stat::mean;
%immutable nb_motif_stat::sd;
%immutable nb_motif_stat::z;
%immutable nb_motif_stat::p;

/* %extend members whose C helper name (struct_method) would clash with a library function carry an
 * x_ prefix in this file; the prefix is dropped in every target language. */
%rename("%(strip:[x_])s", regextarget=1, %$ismember) "^x_";

%include <stdint.i>
%include <typemaps.i>
%include "neatbiped/common.h"
%include "neatbiped/neat.h"
%include "neatbiped/net.h"
%include "neatbiped/biped.h"
%include "neatbiped/controller.h"
%include "neatbiped/trial.h"
%include "neatbiped/io.h"
%include "neatbiped/document.h"
%include "neatbiped/export.h"
%include "neatbiped/motif.h"
%include "neatbiped/viewer.h"
%include "neatbiped/novelty.h"

#define NB_SENSOR_COUNT 19           /* values of a sensor vector (Biped.sensors), the waist's angles last */
#define NB_SENSOR_COUNT_NO_ANGLES 16 /* the sensor vector without them, which the steps still accept (angles 0) */

/* ------------------------------------------------------------------ module functions */
%newobject read_file;
%inline %{
/// Static English name of a status code.
const char *status_str(int status) { return nb_status_str((nb_status)status); }
/// Library version string.
const char *version(void) { return nb_version(); }
/// The source the library was built from (git describe of its tree at build time, or "unknown").
const char *build_id(void) { return nb_build_id(); }
/// h_s = 1 - sin(pi/2 * g / gens) for g < gens, else 0.
double harness_strength(int generation, int gens) { return nb_harness_strength(generation, gens); }
/// "running", "time", "fell", "unstable", "touched".
const char *termination_str(int t) { return nb_termination_str((nb_termination)t); }
/// "hindmost_foot_and_com" (the default measure of d), "hindmost_foot" (the paper's); None otherwise.
const char *distance_of_str(int d) { return nb_distance_of_str((nb_distance_of)d); }
/// Static name of a DoF ("hip_r_coronal"); "?" if out of range.
const char *dof_name(int d) { return nb_dof_name((nb_dof)d); }
/// Static name of a segment ("thigh_l"); "?" if out of range.
const char *segment_name(int s) { return nb_segment_name((nb_segment)s); }
/// Name of sensor value i in the 19-value sensor vector; "?" if out of range.
const char *sensor_name(int i) { return i >= 0 && i < NB_SENSOR_COUNT ? nbs_sensor_names[i] : "?"; }
/// Number of live handle objects (all classes with a destructor that frees C memory); for tests.
long live_objects(void) { return NBS_LOAD(&nbs_live); }
/// Whole file as text (nb_file_read); raises IOFailedError naming the file.
char *read_file(const char *path)
{
    char *t = NULL;
    size_t len = 0;
    if (nbs_check(nb_file_read(path, &t, &len, NBS_MSG))) return NULL;
    return nbs_take_string(t);
}
/// Writes text to path atomically (a temporary file renamed into place: the old file survives a failure).
void write_file_atomic(const char *path, const char *text)
{
    if (!text) { nbs_fail(NB_ERR_INVALID_ARG, "write_file_atomic: text is None"); return; }
    nbs_check(nb_file_write_atomic(path, text, strlen(text), NBS_MSG));
}
/// Raises a library error on purpose (tests of the status -> exception mapping).
void raise_status(int status, const char *message)
{
    if (status == NB_OK) return;
    nbs_fail((nb_status)status, "%s", message ? message : "");
    nbs_check((nb_status)status);
}
%}

/* ------------------------------------------------------------------ value classes */
/* copy(): an independent object with the same field values (the language maps its own copy
 * protocol onto it; a shallow copy of the wrapper would share the C struct). */
%define NBS_VALUE_COPY(T)
%extend T {
    %newobject copy;
    /// An independent copy (same field values, its own memory).
    T *copy() {
        T *c = (T *)malloc(sizeof *c);
        if (!c) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        *c = *$self;
        return c;
    }
}
%enddef
NBS_VALUE_COPY(nb_node_info)
NBS_VALUE_COPY(nb_conn_info)
NBS_VALUE_COPY(nb_pop_stats)
NBS_VALUE_COPY(nb_morph)
NBS_VALUE_COPY(nb_body_spec)
NBS_VALUE_COPY(nb_biped_config)
NBS_VALUE_COPY(nb_trial_config)
NBS_VALUE_COPY(nb_controller_scales)
NBS_VALUE_COPY(nb_trial_result)
NBS_VALUE_COPY(nb_champion_result)
NBS_VALUE_COPY(nb_run_state)
NBS_VALUE_COPY(nb_motif_class)
NBS_VALUE_COPY(nb_motif_stat)

%extend nb_neat_config {
    /// The paper's defaults with num_inputs inputs and num_outputs outputs.
    nb_neat_config(int num_inputs = 0, int num_outputs = 0) {
        nb_neat_config *c = (nb_neat_config *)calloc(1, sizeof *c);
        if (!c) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        nb_neat_config_default(c);
        c->num_inputs = num_inputs;
        c->num_outputs = num_outputs;
        return c;
    }
    ~nb_neat_config() { free($self); }
    /// Checks every field; raises with the field and value named.
    void x_validate() { nbs_check(nb_neat_config_validate($self, NBS_MSG)); }
    /// Updates the fields given in JSON text (a bare object or a document with a "neat" member).
    void update_json(const char *json) {
        nb_neat_config tmp = *$self;
        if (!nbs_check(nb_neat_config_from_json(json, &tmp, NBS_MSG))) *$self = tmp;
    }
    /// Updates the fields given in a config file.
    void update_file(const char *path) {
        nb_neat_config tmp = *$self;
        if (!nbs_check(nb_neat_config_load(path, &tmp, NBS_MSG))) *$self = tmp;
    }
    %newobject x_to_json;
    /// The config as a JSON document.
    char *x_to_json() {
        char *j = NULL;
        if (nbs_check(nb_neat_config_to_json($self, &j, NBS_MSG))) return NULL;
        return nbs_take_string(j);
    }
    %newobject copy;
    /// An independent copy.
    nb_neat_config *copy() {
        nb_neat_config *c = (nb_neat_config *)malloc(sizeof *c);
        if (!c) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        *c = *$self;
        return c;
    }
}


%extend nb_morph {
    %newobject x_from_name;
    /// Named morphology ("female-p50", "male-p95", "male-h5-w95-b95").
    static nb_morph *x_from_name(const char *name) {
        nb_morph *m = (nb_morph *)calloc(1, sizeof *m);
        if (!m) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        if (nbs_check(nb_morph_from_name(name, m, NBS_MSG))) { free(m); return NULL; }
        return m;
    }
    %newobject x_from_measures;
    /// Raw measures: sex (NB_SEX_FEMALE / NB_SEX_MALE), stature m, mass kg, bi-iliac breadth m.
    static nb_morph *x_from_measures(int sex, double height_m, double mass_kg, double breadth_m) {
        nb_morph *m = (nb_morph *)calloc(1, sizeof *m);
        if (!m) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        if (nbs_check(nb_morph_from_measures((nb_sex)sex, height_m, mass_kg, breadth_m, m, NBS_MSG))) { free(m); return NULL; }
        return m;
    }
    %newobject x_from_percentiles;
    /// Sex plus height, weight and breadth percentiles in [5, 95].
    static nb_morph *x_from_percentiles(int sex, double p_height, double p_weight, double p_breadth) {
        nb_morph *m = (nb_morph *)calloc(1, sizeof *m);
        if (!m) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        if (nbs_check(nb_morph_from_percentiles((nb_sex)sex, p_height, p_weight, p_breadth, m, NBS_MSG))) { free(m); return NULL; }
        return m;
    }
    ~nb_morph() { free($self); }
    /// Writes the body as an MJCF (MuJoCo XML) file; cfg None = default physics.
    void x_export_mjcf(const char *path, const nb_biped_config *cfg = NULL) {
        nb_biped_config d;
        if (!cfg) { nb_biped_config_default(&d); cfg = &d; }
        nbs_check(nb_morph_export_mjcf($self, cfg, path, NBS_MSG));
    }
    %newobject body_spec;
    /// Segment sizes, masses, inertias, joint ranges and torque limits derived from this body.
    nb_body_spec *body_spec() {
        nb_body_spec *b = (nb_body_spec *)calloc(1, sizeof *b);
        if (!b) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        if (nbs_check(nb_body_spec_from_morph($self, b, NBS_MSG))) { free(b); return NULL; }
        return b;
    }
}

/* The arrays of a body spec, flattened row-major (languages reshape them). */
%extend nb_body_spec {
    ~nb_body_spec() { free($self); }
    /// Box extents x, y, z of every segment [NB_SEG_COUNT][3], m.
    void seg_size_flat(double ARGOUT_ARRAY1[NB_SEG_COUNT * 3]) { memcpy(ARGOUT_ARRAY1, $self->seg_size, sizeof $self->seg_size); }
    /// Segment masses [NB_SEG_COUNT], kg.
    void seg_mass_flat(double ARGOUT_ARRAY1[NB_SEG_COUNT]) { memcpy(ARGOUT_ARRAY1, $self->seg_mass, sizeof $self->seg_mass); }
    /// Principal moments about each segment's CoM [NB_SEG_COUNT][3], kg m^2.
    void seg_inertia_flat(double ARGOUT_ARRAY1[NB_SEG_COUNT * 3]) { memcpy(ARGOUT_ARRAY1, $self->seg_inertia, sizeof $self->seg_inertia); }
    /// Joint ranges [NB_DOF_COUNT][2] (min, max), rad.
    void dof_range_flat(double ARGOUT_ARRAY1[NB_DOF_COUNT * 2]) { memcpy(ARGOUT_ARRAY1, $self->dof_range, sizeof $self->dof_range); }
    /// Joint torque limits [NB_DOF_COUNT], N m.
    void dof_torque_flat(double ARGOUT_ARRAY1[NB_DOF_COUNT]) { memcpy(ARGOUT_ARRAY1, $self->dof_torque, sizeof $self->dof_torque); }
}

%extend nb_biped_config {
    /// The library's tuned defaults.
    nb_biped_config() {
        nb_biped_config *c = (nb_biped_config *)calloc(1, sizeof *c);
        if (!c) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        nb_biped_config_default(c);
        return c;
    }
    ~nb_biped_config() { free($self); }
    %newobject v1;
    /// The physics before v2 (nb_biped_config_default_v1: dt 0.07/17 s, 10 iterations, joint ERP 0.2).
    static nb_biped_config *v1() {
        nb_biped_config *c = (nb_biped_config *)calloc(1, sizeof *c);
        if (!c) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        nb_biped_config_default_v1(c);
        return c;
    }
}

%extend nb_trial_config {
    /// The documented defaults (15 s, 0.07 s control period, ...).
    nb_trial_config() {
        nb_trial_config *c = (nb_trial_config *)calloc(1, sizeof *c);
        if (!c) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        nb_trial_config_default(c);
        return c;
    }
    ~nb_trial_config() { free($self); }
    /// Checks every field; raises with the field and value named.
    void x_validate() { nbs_check(nb_trial_config_validate($self, NBS_MSG)); }
    /// Updates from the "trial" member of a config document.
    void update_json(const char *json) {
        nb_trial_config tmp = *$self;
        if (!nbs_check(nb_trial_config_from_json(json, &tmp, NBS_MSG))) *$self = tmp;
    }
    /// Replaces every field with the trial settings a champion or checkpoint document recorded
    /// (its "trial" member; fields added after the file was written read as what it ran with).
    void update_recorded_json(const char *json) {
        nb_trial_config tmp = *$self;
        if (!nbs_check(nb_trial_config_from_recorded_json(json, &tmp, NBS_MSG))) *$self = tmp;
    }
    /// Sets distance_of by its name ("hindmost_foot_and_com" or "hindmost_foot", nb_distance_of_from_name).
    void set_distance_of_name(const char *name) {
        nb_distance_of d;
        char m[512];
        if (nb_distance_of_from_name(name, &d, m, sizeof m) != NB_OK) {
            nbs_fail(NB_ERR_INVALID_ARG, "TrialConfig.distance_of: '%.60s': %s", name ? name : "(null)", m);
            return;
        }
        $self->distance_of = d;
    }
    %newobject x_to_json;
    /// The "trial" member as a JSON object.
    char *x_to_json() {
        char *j = NULL;
        if (nbs_check(nb_trial_config_to_json($self, &j, NBS_MSG))) return NULL;
        return nbs_take_string(j);
    }
    %newobject x_for_generation;
    /// The settings generation `generation` of an evolution runs its trials with (a copy; with
    /// push_reseed its own pushes: nb_trial_config_for_generation). Named for_generation
    /// (forGeneration in Java) by the %renames above and in bindings/java/neatbiped_java.i.
    nb_trial_config *x_for_generation(int generation) {
        nb_trial_config *c = (nb_trial_config *)malloc(sizeof *c);
        if (!c) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        if (nbs_check(nb_trial_config_for_generation($self, generation, c, NBS_MSG))) { free(c); return NULL; }
        return c;
    }
    %newobject x_for_judge;
    /// The settings evolve's champion judge runs its trials with (a copy: push_trials judge_trials
    /// when judge_trials > 0: nb_trial_config_for_judge). Named for_judge (forJudge in Java).
    nb_trial_config *x_for_judge() {
        nb_trial_config *c = (nb_trial_config *)malloc(sizeof *c);
        if (!c) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        if (nbs_check(nb_trial_config_for_judge($self, c, NBS_MSG))) { free(c); return NULL; }
        return c;
    }
}

%extend nb_controller_scales {
    %newobject for_morph;
    /// Scales of the simulated body of a morphology.
    static nb_controller_scales *for_morph(const nb_morph *m) {
        nb_controller_scales *s = (nb_controller_scales *)calloc(1, sizeof *s);
        if (!s) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        if (nbs_check(nb_controller_scales_for(m, s, NBS_MSG))) { free(s); return NULL; }
        return s;
    }
    ~nb_controller_scales() { free($self); }
}

%extend nb_trial_result {
    /// "running", "time", "fell", "unstable" or "touched".
    const char *termination_name() { return nb_termination_str($self->termination); }
    /// Point i (0 .. path_samples - 1) of the centre of mass's path, its forward (x) and lateral (y)
    /// offset from the start in metres, one point a second; NaN outside.
    double path_x(int i) { return i >= 0 && i < $self->path_samples ? $self->path_m[i][0] : NAN; }
    double path_y(int i) { return i >= 0 && i < $self->path_samples ? $self->path_m[i][1] : NAN; }
}


/* ------------------------------------------------------------------ ChampionDocument */
/// A champion document (document.h): a genome with, each optional, its morphology's name, trial
/// settings, provenance and result. Read-only through the bindings.
%nodefaultctor nb_champion;
struct nb_champion {};
%extend nb_champion_result {
    ~nb_champion_result() { free($self); }
    /// "running", "time", "fell", "unstable" or "touched".
    const char *termination_name() { return nb_termination_str($self->termination); }
}
%extend nb_champion {
    %newobject x_load;
    /// A champion (or plain genome) file; errors name the file, the field and the value.
    static nb_champion *x_load(const char *path) {
        nb_champion *c = NULL;
        if (nbs_check(nb_champion_load(path, &c, NBS_MSG))) return NULL;
        NBS_LIVE_INC();
        return c;
    }
    %newobject x_from_json;
    /// A champion from its JSON text.
    static nb_champion *x_from_json(const char *json) {
        nb_champion *c = NULL;
        if (nbs_check(nb_champion_from_json(json, &c, NBS_MSG))) return NULL;
        NBS_LIVE_INC();
        return c;
    }
    ~nb_champion() { NBS_LIVE_DEC(); nb_champion_destroy($self); }
    %newobject x_run;
    /// Runs the genome once on its recorded body with its recorded trial settings (the defaults when
    /// none are recorded) at harness strength harness (nb_champion_run): the measured trial repeated.
    nb_trial_result *x_run(double harness = 0.0) {
        nb_trial_result *r = (nb_trial_result *)calloc(1, sizeof *r);
        if (!r) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        if (nbs_check(nb_champion_run($self, harness, r, NBS_MSG))) { free(r); return NULL; }
        return r;
    }
    %newobject x_to_json;
    /// The champion document's text.
    char *x_to_json() {
        char *j = NULL;
        if (nbs_check(nb_champion_to_json($self, &j, NBS_MSG))) return NULL;
        return nbs_take_string(j);
    }
    /// Writes the champion document to path atomically.
    void x_save(const char *path) { nbs_check(nb_champion_save($self, path, NBS_MSG)); }
    %newobject x_genome;
    /// An owned copy of the genome.
    nb_swig_genome *x_genome() {
        nb_genome *g = NULL;
        if (nbs_check(nb_genome_clone(nb_champion_genome($self), &g, NBS_MSG))) return NULL;
        return nbs_genome_wrap(g);
    }
    /// The recorded morphology's name, or None.
    const char *x_morph_name() { return nb_champion_morph($self); }
    %newobject x_trial;
    /// A copy of the recorded trial settings, or None.
    nb_trial_config *x_trial() {
        const nb_trial_config *t = nb_champion_trial($self);
        nb_trial_config *c;
        if (!t) return NULL;
        if (!(c = (nb_trial_config *)malloc(sizeof *c))) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        *c = *t;
        return c;
    }
    %newobject x_result;
    /// A copy of the recorded result, or None.
    nb_champion_result *x_result() {
        const nb_champion_result *r = nb_champion_result_get($self);
        nb_champion_result *c;
        if (!r) return NULL;
        if (!(c = (nb_champion_result *)malloc(sizeof *c))) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        *c = *r;
        return c;
    }
    /// 1 if the file records a provenance.
    int has_provenance() { return nb_champion_provenance($self) != NULL; }
    /// Provenance: the command line (None if not recorded).
    const char *provenance_command() { const nb_provenance *p = nb_champion_provenance($self); return p ? p->command : NULL; }
    /// Provenance: the run's seed (0 if not recorded).
    uint64_t provenance_seed() { const nb_provenance *p = nb_champion_provenance($self); return p ? p->seed : 0; }
    /// Provenance: the generation (-1 if not recorded).
    int provenance_generation() { const nb_provenance *p = nb_champion_provenance($self); return p ? p->generation : -1; }
    /// Provenance: wall time of the run until then, s.
    double provenance_wall_time_s() { const nb_provenance *p = nb_champion_provenance($self); return p ? p->wall_time_s : 0; }
    /// Provenance: trials run until then.
    int64_t provenance_evaluations() { const nb_provenance *p = nb_champion_provenance($self); return p ? p->evaluations : 0; }
    /// Provenance: the writer's library version (None if not recorded).
    const char *provenance_library() { const nb_provenance *p = nb_champion_provenance($self); return p ? p->library : NULL; }
    /// Provenance: the writer's build (None if not recorded).
    const char *provenance_build() { const nb_provenance *p = nb_champion_provenance($self); return p ? p->build : NULL; }
}

/* ------------------------------------------------------------------ Genome */
/// A NEAT genome: neurons and connections with historical markers. Owned (from_json, load, minimal,
/// clone) or a view of a Population's individual (pop[i]), which turns stale once the Population advances.
struct nb_swig_genome {};
%extend nb_swig_genome {
    %newobject minimal;
    /// A minimal genome of cfg (biases and inputs connected to every output) drawn from seed.
    static nb_swig_genome *minimal(const nb_neat_config *cfg, uint64_t seed) {
        nb_genome *g = NULL;
        if (nbs_check(nb_genome_create_minimal(cfg, seed, &g, NBS_MSG))) return NULL;
        return nbs_genome_wrap(g);
    }
    %newobject from_json;
    /// Genome from its JSON text.
    static nb_swig_genome *from_json(const char *json) {
        nb_genome *g = NULL;
        if (nbs_check(nb_genome_from_json(json, &g, NBS_MSG))) return NULL;
        return nbs_genome_wrap(g);
    }
    %newobject load;
    /// Genome from a file (a genome or a champion file).
    static nb_swig_genome *load(const char *path) {
        nb_genome *g = NULL;
        if (nbs_check(nb_genome_load(path, &g, NBS_MSG))) return NULL;
        return nbs_genome_wrap(g);
    }
    ~nb_swig_genome() {
        NBS_LIVE_DEC();
        nb_genome_destroy($self->own);
        free($self);
    }
    %newobject clone;
    /// An owned deep copy (also of a view; the copy survives the Population's advance).
    nb_swig_genome *clone() {
        nb_genome *c = NULL;
        const nb_genome *g = nbs_genome_acquire($self, "Genome.clone");
        nb_status s;
        if (!g) return NULL;
        s = nb_genome_clone(g, &c, NBS_MSG);
        nbs_genome_release($self);
        if (nbs_check(s)) return NULL;
        return nbs_genome_wrap(c);
    }
    %newobject to_json;
    /// The genome as JSON text.
    char *to_json() {
        char *j = NULL;
        const nb_genome *g = nbs_genome_acquire($self, "Genome.to_json");
        nb_status s;
        if (!g) return NULL;
        s = nb_genome_to_json(g, &j, NBS_MSG);
        nbs_genome_release($self);
        if (nbs_check(s)) return NULL;
        return nbs_take_string(j);
    }
    /// Writes the genome to a JSON file (atomically).
    void save(const char *path) {
        const nb_genome *g = nbs_genome_acquire($self, "Genome.save");
        if (!g) return;
        nbs_check(nb_genome_save(g, path, NBS_MSG));
        nbs_genome_release($self);
    }
    /// Index of the individual a view refers to (-1 for an owned genome).
    int view_index() { return $self->own ? -1 : $self->index; }
    /// Generation a view refers to (-1 for an owned genome).
    int view_generation() { return $self->own ? -1 : $self->generation; }
    /// 1 if this is a view of a Population's individual, 0 if the genome is owned.
    int is_view() { return $self->own == NULL; }
    /// 1 if usable (owned, or a view of the Population's current generation).
    int is_valid() {
        const nb_genome *g;
        if ($self->own) return 1;
        if (NBS_LOAD($self->pop->gp) < 0) return 0;
        g = nbs_genome_acquire($self, "Genome.is_valid");
        if (!g) { nbs_clear(); return 0; }
        nbs_genome_release($self);
        return 1;
    }
    /// Sensor inputs (biases excluded).
    int num_inputs() {
        const nb_genome *g = nbs_genome_acquire($self, "Genome.num_inputs"); int r;
        if (!g) return 0;
        r = nb_genome_num_inputs(g); nbs_genome_release($self); return r;
    }
    /// Output neurons.
    int num_outputs() {
        const nb_genome *g = nbs_genome_acquire($self, "Genome.num_outputs"); int r;
        if (!g) return 0;
        r = nb_genome_num_outputs(g); nbs_genome_release($self); return r;
    }
    /// All neurons, biases included.
    int num_nodes() {
        const nb_genome *g = nbs_genome_acquire($self, "Genome.num_nodes"); int r;
        if (!g) return 0;
        r = nb_genome_num_nodes(g); nbs_genome_release($self); return r;
    }
    /// Connection genes.
    int num_conns() {
        const nb_genome *g = nbs_genome_acquire($self, "Genome.num_conns"); int r;
        if (!g) return 0;
        r = nb_genome_num_conns(g); nbs_genome_release($self); return r;
    }
    %newobject node;
    /// Neuron gene i.
    nb_node_info *node(int i) {
        nb_node_info *n;
        const nb_genome *g = nbs_genome_acquire($self, "Genome.node");
        nb_status s;
        if (!g) return NULL;
        n = (nb_node_info *)calloc(1, sizeof *n);
        if (!n) { nbs_genome_release($self); nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        s = nb_genome_node(g, i, n, NBS_MSG);
        if (s != NB_OK) nbs_fail(s, "Genome.node: index %d outside [0, %d)", i, nb_genome_num_nodes(g));
        nbs_genome_release($self);
        if (s != NB_OK) { free(n); return NULL; }
        return n;
    }
    %newobject conn;
    /// Connection gene i (marker order).
    nb_conn_info *conn(int i) {
        nb_conn_info *c;
        const nb_genome *g = nbs_genome_acquire($self, "Genome.conn");
        nb_status s;
        if (!g) return NULL;
        c = (nb_conn_info *)calloc(1, sizeof *c);
        if (!c) { nbs_genome_release($self); nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        s = nb_genome_conn(g, i, c, NBS_MSG);
        if (s != NB_OK) nbs_fail(s, "Genome.conn: index %d outside [0, %d)", i, nb_genome_num_conns(g));
        nbs_genome_release($self);
        if (s != NB_OK) { free(c); return NULL; }
        return c;
    }
    /// Content identity: nb_genome_hash (equal genomes, equal values, in every process).
    uint64_t content_hash() {
        const nb_genome *g;
        uint64_t h;
        if (!(g = nbs_genome_acquire($self, "Genome.content_hash"))) return 0;
        h = nb_genome_hash(g);
        nbs_genome_release($self);
        return h;
    }
    /// Compatibility distance to other under cfg's form and coefficients.
    double distance(const nb_swig_genome *other, const nb_neat_config *cfg) {
        const nb_genome *a, *b;
        double d;
        if (!cfg) { nbs_fail(NB_ERR_INVALID_ARG, "Genome.distance: a NeatConfig is required"); return 0; }
        if (!(a = nbs_genome_acquire($self, "Genome.distance"))) return 0;
        if (!(b = nbs_genome_acquire(other, "Genome.distance"))) { nbs_genome_release($self); return 0; }
        d = nb_genome_distance(a, b, cfg);
        nbs_genome_release(other);
        nbs_genome_release($self);
        return d;
    }
    %newobject export_c_text;
    /// Standalone C99 source of the bilateral controller of this genome (export.h); header=1 gives the header.
    /// scales (ControllerScales or None) are baked in as P_default_scales.
    char *export_c_text(int header = 0, const char *prefix = NULL, int precision = 0, const char *header_name = NULL,
                        const nb_controller_scales *scales = NULL) {
        char *c = NULL, *h = NULL, *r;
        nb_export_options o;
        nb_status s;
        const nb_genome *g = nbs_genome_acquire($self, "Genome.export_c_text");
        if (!g) return NULL;
        nb_export_options_default(&o);
        if (prefix) o.prefix = prefix;
        o.precision = (nb_export_precision)precision;
        if (header_name) o.header_name = header_name;
        o.scales = scales;
        s = nb_controller_export_c_text(g, &o, &c, &h, NBS_MSG);
        nbs_genome_release($self);
        if (nbs_check(s)) return NULL;
        r = nbs_strdup(header ? h : c);
        nb_export_text_free(c);
        nb_export_text_free(h);
        return r;
    }
    /// Writes the controller's C source to c_path and its header to h_path (None: c_path's .h).
    /// header_name: the name in the source's #include (None: h_path's basename); scales as export_c_text.
    void export_c(const char *c_path, const char *h_path = NULL, const char *prefix = NULL, int precision = 0,
                  const char *header_name = NULL, const nb_controller_scales *scales = NULL) {
        nb_export_options o;
        const nb_genome *g = nbs_genome_acquire($self, "Genome.export_c");
        if (!g) return;
        nb_export_options_default(&o);
        if (prefix) o.prefix = prefix;
        o.precision = (nb_export_precision)precision;
        if (header_name) o.header_name = header_name;
        o.scales = scales;
        nbs_check(nb_controller_export_c(g, c_path, h_path, &o, NBS_MSG));
        nbs_genome_release($self);
    }
}

/* ------------------------------------------------------------------ Population */
/// A NEAT population driven without callbacks: evaluate genome i, set_fitness(i, f), advance().
/// Same config and seed give a bit-identical run; save/load checkpoint it.
struct nb_swig_pop {};
%extend nb_swig_pop {
    /// Generation 0 of a run; same cfg and seed give the same run bit for bit.
    nb_swig_pop(const nb_neat_config *cfg, uint64_t seed) {
        nb_pop *p = NULL;
        if (nbs_check(nb_pop_create(cfg, seed, &p, NBS_MSG))) return NULL;
        return nbs_pop_wrap(p, NULL);
    }
    %newobject load;
    /// Population from a checkpoint file.
    static nb_swig_pop *load(const char *path) {
        nb_pop *p = NULL;
        if (nbs_check(nb_pop_load(path, &p, NBS_MSG))) return NULL;
        return nbs_pop_wrap(p, NULL);
    }
    %newobject from_json;
    /// Population from checkpoint JSON text.
    static nb_swig_pop *from_json(const char *json) {
        nb_pop *p = NULL;
        if (nbs_check(nb_pop_from_json(json, &p, NBS_MSG))) return NULL;
        return nbs_pop_wrap(p, NULL);
    }
    %newobject from_genome;
    /// Generation 0 from a genome of one's own (a champion, a network fitted elsewhere): the genome
    /// unchanged, then pop_size - 1 copies with their weights mutated once under cfg
    /// (nb_pop_create_from_genome). The genome must have cfg's num_inputs and num_outputs; it is copied.
    static nb_swig_pop *from_genome(const nb_neat_config *cfg, uint64_t seed, const nb_swig_genome *genome) {
        nb_pop *p = NULL;
        nb_status s;
        const nb_genome *g = nbs_genome_acquire(genome, "Population.from_genome");
        if (!g) return NULL;
        s = nb_pop_create_from_genome(cfg, seed, g, &p, NBS_MSG);
        nbs_genome_release(genome);
        if (nbs_check(s)) return NULL;
        return nbs_pop_wrap(p, NULL);
    }
    ~nb_swig_pop() {
        NBS_LIVE_DEC();
        if (!$self->ck) nb_pop_destroy($self->p);   /* a Checkpoint's population goes with it */
        free($self);
    }
    /// Individuals per generation.
    int size() { return nb_pop_size($self->p); }
    /// Current generation number.
    int generation() {
        int r;
        if (nbs_read_enter($self->gp, "Population")) return 0;
        r = nb_pop_generation($self->p);
        nbs_read_leave($self->gp);
        return r;
    }
    %newobject genome;
    /// View of individual i of the current generation (borrows the Population; stale after advance).
    nb_swig_genome *genome(int i) {
        nb_swig_genome *w;
        int gen;
        if (nbs_read_enter($self->gp, "Population")) return NULL;
        if (i < 0 || i >= nb_pop_size($self->p)) {
            nbs_fail(NB_ERR_INVALID_ARG, "Population.genome: index %d outside [0, %d)", i, nb_pop_size($self->p));
            nbs_read_leave($self->gp);
            return NULL;
        }
        gen = nb_pop_generation($self->p);
        nbs_read_leave($self->gp);
        w = (nb_swig_genome *)calloc(1, sizeof *w);
        if (!w) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        w->pop = $self;
        w->index = i;
        w->generation = gen;
        NBS_LIVE_INC();
        return w;
    }
    /// Reports the fitness (finite, >= 0) of individual i; callable from many threads for distinct i.
    void set_fitness(int i, double fitness) {
        nb_status s;
        if (nbs_read_enter($self->gp, "Population")) return;
        s = nb_pop_set_fitness($self->p, i, fitness, NBS_MSG);
        if (s != NB_OK)
            nbs_fail(s, "Population.set_fitness: individual %d (of %d), fitness %g: must be a valid index and a "
                     "finite fitness >= 0", i, nb_pop_size($self->p), fitness);
        nbs_read_leave($self->gp);
    }
    /// Every individual's trial on morph with cfg at harness strength harness, on up to threads
    /// threads (nb_pop_run_trials: the same bits on any number), each fitness reported
    /// (nb_pop_set_fitness); the fitnesses out (pass pop_size). A generation evaluated in one call.
    void run_trials_into(const nb_morph *morph, const nb_trial_config *cfg, double harness, int threads,
                         double *ARGOUT_ARRAY1, int DIM1) {
        nb_trial_result *r;
        int i, n = nb_pop_size($self->p);
        if (nbs_need_len("Population.run_trials", DIM1, n)) return;
        if (!morph || !cfg) { nbs_fail(NB_ERR_INVALID_ARG, "Population.run_trials: a Morphology and a TrialConfig are required"); return; }
        r = (nb_trial_result *)malloc((size_t)n * sizeof *r);
        if (!r) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return; }
        if (nbs_write_enter($self->gp, "Population")) { free(r); return; }
        if (!nbs_check(nb_pop_run_trials($self->p, morph, cfg, harness, threads, r, NBS_MSG)))
            for (i = 0; i < n && !nbs_check(nb_pop_set_fitness($self->p, i, r[i].fitness, NBS_MSG)); i++)
                ARGOUT_ARRAY1[i] = r[i].fitness;
        nbs_write_leave($self->gp);
        free(r);
    }
    /// Speciates, reproduces and makes the next generation (every fitness reported first).
    void advance() {
        if (nbs_write_enter($self->gp, "Population")) return;
        nbs_check(nb_pop_advance($self->p, NBS_MSG));
        nbs_write_leave($self->gp);
    }
    %newobject stats;
    /// Tells the Population its fitness function changed (e.g. a fading harness): every species
    /// forgets its record fitness and restarts its stagnation clock. Call before advance().
    void reset_stagnation() {
        if (nbs_write_enter($self->gp, "Population")) return;
        nbs_check(nb_pop_reset_stagnation($self->p, NBS_MSG));
        nbs_write_leave($self->gp);
    }
    /// Gives every genome k more outputs, connected to nothing (each reads 0.5 until mutation links it), so the
    /// networks compute what they did: a curriculum, e.g. the ankles' two (trial.ankle_outputs; nb_pop_add_outputs).
    void add_outputs(int k) {
        if (nbs_write_enter($self->gp, "Population")) return;
        nbs_check(nb_pop_add_outputs($self->p, k, NBS_MSG));
        nbs_write_leave($self->gp);
    }
    /// Statistics of the generation last evaluated (after an advance).
    nb_pop_stats *stats() {
        nb_pop_stats *st;
        nb_status s;
        if (nbs_read_enter($self->gp, "Population")) return NULL;
        st = (nb_pop_stats *)calloc(1, sizeof *st);
        if (!st) { nbs_read_leave($self->gp); nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        s = nb_pop_stats_get($self->p, st, NBS_MSG);
        if (s != NB_OK) nbs_fail(s, "Population.stats: no statistics before the first advance()");
        nbs_read_leave($self->gp);
        if (s != NB_OK) { free(st); return NULL; }
        return st;
    }
    %newobject best_clone;
    /// Owned copy of the best genome ever seen (None before the first advance).
    nb_swig_genome *best_clone() {
        const nb_genome *b;
        nb_genome *c = NULL;
        double f = 0.0;
        if (nbs_read_enter($self->gp, "Population")) return NULL;
        b = nb_pop_best($self->p, &f);
        if (b && nbs_check(nb_genome_clone(b, &c, NBS_MSG))) b = NULL;
        nbs_read_leave($self->gp);
        return b ? nbs_genome_wrap(c) : NULL;
    }
    /// Fitness of the best genome ever seen (0 before the first advance).
    double best_fitness() {
        double f = 0.0;
        if (nbs_read_enter($self->gp, "Population")) return 0.0;
        nb_pop_best($self->p, &f);
        nbs_read_leave($self->gp);
        return f;
    }
    /// Species id of individual i in the current generation, or -1.
    int species_of(int i) {
        int r;
        if (nbs_read_enter($self->gp, "Population")) return -1;
        r = nb_pop_species_of($self->p, i);
        nbs_read_leave($self->gp);
        return r;
    }
    %newobject config;
    /// Copy of the run's NEAT config.
    nb_neat_config *config() {
        nb_neat_config *c = (nb_neat_config *)malloc(sizeof *c);
        if (!c) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        *c = *nb_pop_config($self->p);
        return c;
    }
    /// Checkpoint to a file (resuming continues bit-identically).
    void save(const char *path) {
        if (nbs_read_enter($self->gp, "Population")) return;
        nbs_check(nb_pop_save($self->p, path, NBS_MSG));
        nbs_read_leave($self->gp);
    }
    %newobject to_json;
    /// Checkpoint as JSON text.
    char *to_json() {
        char *j = NULL;
        nb_status s;
        if (nbs_read_enter($self->gp, "Population")) return NULL;
        s = nb_pop_to_json($self->p, &j, NBS_MSG);
        nbs_read_leave($self->gp);
        if (nbs_check(s)) return NULL;
        return nbs_take_string(j);
    }
}

/* ------------------------------------------------------------------ Checkpoint */
/// A run checkpoint (document.h): a population, owned by the checkpoint, with the trial settings,
/// the morphology's name, the run's command line and its state (RunState): what evolve writes to
/// DIR/checkpoint.json and resumes from bit for bit. population() is a view that borrows the
/// Checkpoint (and keeps it alive); advancing it advances the checkpoint's population.
%extend nb_run_state {
    /// A fresh run state (nb_run_state_default: seed 0, gens 500, checkpoint_every 1, no champion).
    nb_run_state() {
        nb_run_state *r = (nb_run_state *)calloc(1, sizeof *r);
        if (!r) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        nb_run_state_default(r);
        return r;
    }
    ~nb_run_state() { free($self); }
    /// The champion's termination: "running", "time", "fell", "unstable" or "touched".
    const char *champion_termination_name() { return nb_termination_str($self->champion_termination); }
}
%nodefaultctor nb_swig_ckpt;
struct nb_swig_ckpt {};
%extend nb_swig_ckpt {
    %newobject load;
    /// A run checkpoint file (evolve's DIR/checkpoint.json); errors name the file, the field and the value.
    static nb_swig_ckpt *load(const char *path) {
        nb_checkpoint *ck = NULL;
        if (nbs_check(nb_checkpoint_load(path, &ck, NBS_MSG))) return NULL;
        return nbs_ckpt_wrap(ck);
    }
    %newobject from_json;
    /// A run checkpoint from its JSON text (errors name "checkpoint JSON" and the field).
    static nb_swig_ckpt *from_json(const char *json) {
        nb_checkpoint *ck = NULL;
        if (nbs_check(nb_checkpoint_from_json(json, &ck, NBS_MSG))) return NULL;
        return nbs_ckpt_wrap(ck);
    }
    ~nb_swig_ckpt() {
        NBS_LIVE_DEC();
        nb_checkpoint_destroy($self->ck);   /* and its population */
        free($self);
    }
    %newobject population;
    /// The checkpoint's population (a view: it keeps the Checkpoint alive; run its trials and
    /// advance it as any Population, and the checkpoint saves the advanced population).
    nb_swig_pop *population() { return nbs_pop_wrap(nb_checkpoint_pop($self->ck), $self); }
    %newobject trial;
    /// A copy of the trial settings the run uses.
    nb_trial_config *trial() {
        nb_trial_config *c = (nb_trial_config *)malloc(sizeof *c);
        if (!c) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        *c = *nb_checkpoint_trial($self->ck);
        return c;
    }
    /// The morphology's name ("female-p50").
    const char *morph_name() { return nb_checkpoint_morph($self->ck); }
    %newobject morphology;
    /// The run's body: Morphology.from_name(morph_name()).
    nb_morph *morphology() {
        nb_morph *m = (nb_morph *)calloc(1, sizeof *m);
        if (!m) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        if (nbs_check(nb_morph_from_name(nb_checkpoint_morph($self->ck), m, NBS_MSG))) { free(m); return NULL; }
        return m;
    }
    /// The run's command line, then " ; resumed: ..." per resume ("" if none recorded).
    const char *command() { return nb_checkpoint_command($self->ck); }
    /// Replaces the command line.
    void set_command(const char *command) {
        if (!command) { nbs_fail(NB_ERR_INVALID_ARG, "Checkpoint.set_command: command is None"); return; }
        if (nbs_write_enter(&$self->guard, "Checkpoint")) return;
        nbs_check(nb_checkpoint_set_command($self->ck, command, NBS_MSG));
        nbs_write_leave(&$self->guard);
    }
    %newobject run_state;
    /// A copy of the run's state (seed, wall time, evaluations, gens, checkpoint period, champion).
    nb_run_state *run_state() {
        nb_run_state *r = (nb_run_state *)malloc(sizeof *r);
        if (!r) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        *r = *nb_checkpoint_run_state($self->ck);
        return r;
    }
    /// Replaces the run state (every field checked; raises naming the field).
    void set_run_state(const nb_run_state *state) {
        if (!state) { nbs_fail(NB_ERR_INVALID_ARG, "Checkpoint.set_run_state: a RunState is required"); return; }
        if (nbs_write_enter(&$self->guard, "Checkpoint")) return;
        nbs_check(nb_checkpoint_set_run_state($self->ck, state, NBS_MSG));
        nbs_write_leave(&$self->guard);
    }
    %newobject to_json;
    /// The checkpoint document's text (one line; what save writes).
    char *to_json() {
        char *j = NULL;
        nb_status s;
        if (nbs_read_enter(&$self->guard, "Checkpoint")) return NULL;
        s = nb_checkpoint_to_json($self->ck, &j, NBS_MSG);
        nbs_read_leave(&$self->guard);
        if (nbs_check(s)) return NULL;
        return nbs_take_string(j);
    }
    /// Writes the checkpoint document to path atomically (a failed save leaves the old file).
    void save(const char *path) {
        if (nbs_read_enter(&$self->guard, "Checkpoint")) return;
        nbs_check(nb_checkpoint_save($self->ck, path, NBS_MSG));
        nbs_read_leave(&$self->guard);
    }
}

/* ------------------------------------------------------------------ Network */
/// A genome compiled into an immutable recurrent network (sigmoid neurons, one synchronous update
/// per step); its activations live in a NetworkState.
struct nb_net {};
/// The activations of one Network: step(inputs) advances it one synchronous cycle.
struct nb_swig_nstate {};
%extend nb_net {
    /// Compiles a genome into an immutable network (shareable between threads).
    nb_net(const nb_swig_genome *genome) {
        nb_net *n = NULL;
        const nb_genome *g = nbs_genome_acquire(genome, "Network");
        nb_status s;
        if (!g) return NULL;
        s = nb_net_compile(g, &n, NBS_MSG);
        nbs_genome_release(genome);
        if (nbs_check(s)) return NULL;
        NBS_LIVE_INC();
        return n;
    }
    ~nb_net() { NBS_LIVE_DEC(); nb_net_destroy($self); }
    int x_num_inputs() { return nb_net_num_inputs($self); }
    int x_num_outputs() { return nb_net_num_outputs($self); }
    int x_num_neurons() { return nb_net_num_neurons($self); }
    int x_num_conns() { return nb_net_num_conns($self); }
    /// Bytes of one state of this network (nb_net_state_size), for a host that places states in its own memory.
    size_t x_state_size() { return nb_net_state_size($self); }
    /// Bytes nb_net_compile_into needs for genome (a network in caller memory, e.g. firmware).
    static size_t x_compiled_size(const nb_swig_genome *genome) {
        size_t n = 0;
        nb_status s;
        const nb_genome *g = nbs_genome_acquire(genome, "Network.compiled_size");
        if (!g) return 0;
        s = nb_net_compiled_size(g, &n, NBS_MSG);
        nbs_genome_release(genome);
        if (s != NB_OK) nbs_fail(s, "Network.compiled_size: the genome has a connection with a bad endpoint");
        return n;
    }
}
%extend nb_swig_nstate {
    /// Activations of a network (borrows net): zero activations, side bias +1.
    nb_swig_nstate(const nb_net *net) {
        nb_swig_nstate *w;
        nb_net_state *st = NULL;
        if (!net) { nbs_fail(NB_ERR_INVALID_ARG, "NetworkState: a Network is required"); return NULL; }
        if (nbs_check(nb_net_state_create(net, &st, NBS_MSG))) return NULL;
        w = (nb_swig_nstate *)calloc(1, sizeof *w);
        if (!w) { nb_net_state_destroy(st); nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        w->st = st;
        w->net = net;
        NBS_LIVE_INC();
        return w;
    }
    ~nb_swig_nstate() { NBS_LIVE_DEC(); nb_net_state_destroy($self->st); free($self); }
    /// All activations to 0 (biases keep their values).
    void reset() { nb_net_state_reset($self->st); }
    /// Value of the host-set bias neuron (node 1).
    void set_side_bias(double v) { nb_net_state_set_side_bias($self->st, v); }
    /// Number of inputs / outputs / neurons of the network.
    int num_inputs() { return nb_net_num_inputs($self->net); }
    int num_outputs() { return nb_net_num_outputs($self->net); }
    int num_neurons() { return nb_net_num_neurons($self->net); }
    /// One synchronous cycle with num_inputs inputs; the num_outputs outputs into out (pass num_outputs).
    void step_into(const double *IN_ARRAY1, int DIM1, double *ARGOUT_ARRAY1, int DIM2) {
        const double *o;
        int i;
        if (nbs_need_len("NetworkState.step inputs", DIM1, nb_net_num_inputs($self->net))) return;
        if (nbs_need_len("NetworkState.step outputs", DIM2, nb_net_num_outputs($self->net))) return;
        if (nbs_need_finite("NetworkState.step", IN_ARRAY1, DIM1)) return;
        nb_net_step($self->st, IN_ARRAY1);
        o = nb_net_outputs($self->st);
        for (i = 0; i < DIM2; i++) ARGOUT_ARRAY1[i] = o[i];
    }
    /// Runs `cycles` cycles holding the same inputs; outputs after the last one (pass num_outputs).
    void run_into(const double *IN_ARRAY1, int DIM1, int cycles, double *ARGOUT_ARRAY1, int DIM2) {
        const double *o;
        int i;
        if (nbs_need_len("NetworkState.run inputs", DIM1, nb_net_num_inputs($self->net))) return;
        if (nbs_need_len("NetworkState.run outputs", DIM2, nb_net_num_outputs($self->net))) return;
        if (cycles < 0) { nbs_fail(NB_ERR_INVALID_ARG, "NetworkState.run: cycles = %d must be >= 0", cycles); return; }
        if (nbs_need_finite("NetworkState.run", IN_ARRAY1, DIM1)) return;
        for (i = 0; i < cycles; i++) nb_net_step($self->st, IN_ARRAY1);
        o = nb_net_outputs($self->st);
        for (i = 0; i < DIM2; i++) ARGOUT_ARRAY1[i] = o[i];
    }
    /// Outputs after the last step (pass num_outputs).
    void outputs_into(double *ARGOUT_ARRAY1, int DIM1) {
        const double *o = nb_net_outputs($self->st);
        int i;
        if (nbs_need_len("NetworkState.outputs", DIM1, nb_net_num_outputs($self->net))) return;
        for (i = 0; i < DIM1; i++) ARGOUT_ARRAY1[i] = o[i];
    }
    /// All activations (pass num_neurons), genome node order.
    void activations_into(double *ARGOUT_ARRAY1, int DIM1) {
        const double *a = nb_net_activations($self->st);
        int i;
        if (nbs_need_len("NetworkState.activations", DIM1, nb_net_num_neurons($self->net))) return;
        for (i = 0; i < DIM1; i++) ARGOUT_ARRAY1[i] = a[i];
    }
}

/* ------------------------------------------------------------------ Biped */
%apply double ARGOUT_ARRAY1[ANY] { double pos[3], double quat[4], double vel[3] };
%apply int *OUTPUT { int *right, int *left };
/// The simulated 8-segment, 15-DoF biped (Bullet): set_targets, step, sensors. Owned, or a
/// read-only view of a Trial's body.
struct nb_swig_biped {};
%extend nb_swig_biped {
    /// A fresh world with the biped standing, feet together, at time 0; cfg None = defaults.
    nb_swig_biped(const nb_morph *morph, const nb_biped_config *cfg = NULL) {
        nb_swig_biped *w;
        nb_biped_config d;
        nb_biped *b = NULL;
        if (!morph) { nbs_fail(NB_ERR_INVALID_ARG, "Biped: a Morphology is required"); return NULL; }
        if (!cfg) { nb_biped_config_default(&d); cfg = &d; }
        if (nbs_check(nb_biped_create(morph, cfg, &b, NBS_MSG))) return NULL;
        w = (nb_swig_biped *)calloc(1, sizeof *w);
        if (!w) { nb_biped_destroy(b); nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        w->b = b;
        NBS_LIVE_INC();
        return w;
    }
    ~nb_swig_biped() {
        NBS_LIVE_DEC();
        if (!$self->trial) nb_biped_destroy($self->b);
        free($self);
    }
    /// 1 for the read-only view of a Trial's biped.
    int is_view() { return $self->trial != NULL; }
    /// Advances n physics steps; stops at and raises NB_ERR_UNSTABLE if the simulation diverges. Returns steps done.
    int step(int n = 1) {
        int k;
        if ($self->trial) { nbs_fail(NB_ERR_STATE, "Biped.step: this Biped belongs to a Trial and is read-only"); return 0; }
        if (n < 0) { nbs_fail(NB_ERR_INVALID_ARG, "Biped.step: n = %d must be >= 0", n); return 0; }
        if (nbs_write_enter(NBS_BGUARD($self), "Biped")) return 0;
        for (k = 0; k < n; k++)
            if (nbs_check(nb_biped_step($self->b, NBS_MSG))) break;
        nbs_write_leave(NBS_BGUARD($self));
        return k;
    }
    /// The 7 controller targets in [0, 1] (nb_ctrl order).
    void set_targets(const double *IN_ARRAY1, int DIM1) {
        if ($self->trial) { nbs_fail(NB_ERR_STATE, "Biped.set_targets: this Biped belongs to a Trial and is read-only"); return; }
        if (nbs_need_len("Biped.set_targets", DIM1, NB_CTRL_COUNT)) return;
        if (nbs_write_enter(NBS_BGUARD($self), "Biped")) return;
        if (nb_biped_set_targets($self->b, IN_ARRAY1, NBS_MSG) != NB_OK) {
            int i;
            for (i = 0; i < NB_CTRL_COUNT && IN_ARRAY1[i] == IN_ARRAY1[i]; i++) {}
            nbs_fail(NB_ERR_INVALID_ARG, "Biped.set_targets: target %d (%s) is %g: NaN is refused", i,
                     i < NB_CTRL_COUNT ? nbs_sensor_names[i] + 6 : "?", i < NB_CTRL_COUNT ? IN_ARRAY1[i] : 0.0);
        }
        nbs_write_leave(NBS_BGUARD($self));
    }
    /// The 4 ankle targets in [0, 1] (right sagittal, right coronal, left sagittal, left coronal): offsets on the
    /// ankles' set-points, 0.5 none, the central 0.8 onto +- the axis's half-range times biped.ankle_offset_range
    /// (nb_biped_set_ankle_targets).
    void set_ankle_targets(const double *IN_ARRAY1, int DIM1) {
        if ($self->trial) { nbs_fail(NB_ERR_STATE, "Biped.set_ankle_targets: this Biped belongs to a Trial and is read-only"); return; }
        if (nbs_need_len("Biped.set_ankle_targets", DIM1, NB_BIPED_ANKLE_TARGETS)) return;
        if (nbs_write_enter(NBS_BGUARD($self), "Biped")) return;
        nbs_check(nb_biped_set_ankle_targets($self->b, IN_ARRAY1, NBS_MSG));
        nbs_write_leave(NBS_BGUARD($self));
    }
    /// One joint's servo target, rad (clamped to its range).
    void set_dof_target(int dof, double rad) {
        nb_status s;
        if ($self->trial) { nbs_fail(NB_ERR_STATE, "Biped.set_dof_target: this Biped belongs to a Trial and is read-only"); return; }
        if (nbs_write_enter(NBS_BGUARD($self), "Biped")) return;
        s = nb_biped_set_dof_target($self->b, (nb_dof)dof, rad, NBS_MSG);
        if (s != NB_OK) nbs_fail(s, "Biped.set_dof_target: dof %d, %g rad: dof must be in [0, %d) and the angle finite", dof, rad, NB_DOF_COUNT);
        nbs_write_leave(NBS_BGUARD($self));
    }
    /// Harness strength h_s in [0, 1].
    void set_harness(double hs) {
        nb_status s;
        if ($self->trial) { nbs_fail(NB_ERR_STATE, "Biped.set_harness: this Biped belongs to a Trial and is read-only"); return; }
        if (nbs_write_enter(NBS_BGUARD($self), "Biped")) return;
        s = nb_biped_set_harness($self->b, hs, NBS_MSG);
        if (s != NB_OK) nbs_fail(s, "Biped.set_harness: h_s = %g outside [0, 1]", hs);
        nbs_write_leave(NBS_BGUARD($self));
    }
    /// A push: adds the impulse (x forward, y left, z up; N s) to segment's momentum now (nb_biped_push).
    void push(int segment, double x, double y, double z) {
        nb_status s;
        double j[3];
        j[0] = x; j[1] = y; j[2] = z;
        if ($self->trial) { nbs_fail(NB_ERR_STATE, "Biped.push: this Biped belongs to a Trial and is read-only"); return; }
        if (nbs_write_enter(NBS_BGUARD($self), "Biped")) return;
        if (segment < 0 || segment >= NB_SEG_COUNT) {
            nbs_fail(NB_ERR_INVALID_ARG, "Biped.push: segment %d outside [0, %d)", segment, NB_SEG_COUNT);
        } else {
            s = nb_biped_push($self->b, (nb_segment)segment, j, NBS_MSG);
            if (s != NB_OK) nbs_fail(s, "Biped.push: (%g, %g, %g) N s on segment %d: each component finite, |impulse| <= %g",
                                     x, y, z, segment, NB_BIPED_PUSH_MAX_NS);
        }
        nbs_write_leave(NBS_BGUARD($self));
    }
    /// The 19 sensor values (see sensor_name; the waist's roll, pitch and yaw last).
    void sensors(double ARGOUT_ARRAY1[NB_SENSOR_COUNT]) {
        nb_biped_sensors s;
        if (nbs_read_enter(NBS_BGUARD($self), "Biped")) return;
        if (!nbs_check(nb_biped_sensors_get($self->b, &s, NBS_MSG))) nbs_sensors_to_array(&s, ARGOUT_ARRAY1);
        nbs_read_leave(NBS_BGUARD($self));
    }
    /// The 15 servo targets in force (nb_dof order), rad.
    void dof_targets(double ARGOUT_ARRAY1[NB_DOF_COUNT]) {
        if (nbs_read_enter(NBS_BGUARD($self), "Biped")) return;
        nbs_check(nb_biped_dof_targets($self->b, ARGOUT_ARRAY1, NBS_MSG));
        nbs_read_leave(NBS_BGUARD($self));
    }
    /// The 15 joint angles (nb_dof order), rad, mirrored per side.
    void joint_angles(double ARGOUT_ARRAY1[NB_DOF_COUNT]) {
        if (nbs_read_enter(NBS_BGUARD($self), "Biped")) return;
        nbs_check(nb_biped_joint_angles($self->b, ARGOUT_ARRAY1, NBS_MSG));
        nbs_read_leave(NBS_BGUARD($self));
    }
    /// World CoM position (3) and orientation quaternion x, y, z, w (4) of a segment.
    void segment_pose(int segment, double pos[3], double quat[4]) {
        nb_status s;
        if (nbs_read_enter(NBS_BGUARD($self), "Biped")) return;
        s = nb_biped_segment_pose($self->b, (nb_segment)segment, pos, quat, NBS_MSG);
        if (s != NB_OK) nbs_fail(s, "Biped.segment_pose: segment %d outside [0, %d)", segment, NB_SEG_COUNT);
        nbs_read_leave(NBS_BGUARD($self));
    }
    /// Body CoM position (3) and velocity (3), world frame.
    void com(double pos[3], double vel[3]) {
        if (nbs_read_enter(NBS_BGUARD($self), "Biped")) return;
        nbs_check(nb_biped_com($self->b, pos, vel, NBS_MSG));
        nbs_read_leave(NBS_BGUARD($self));
    }
    /// Foot contacts of the last step: (right, left), 1 if touching.
    void contacts(int *right, int *left) {
        int c[2] = {0, 0};
        if (nbs_read_enter(NBS_BGUARD($self), "Biped")) return;
        nbs_check(nb_biped_contacts($self->b, c, NBS_MSG));
        nbs_read_leave(NBS_BGUARD($self));
        *right = c[0];
        *left = c[1];
    }
    /// Segments touching the ground after the last step: bit s set for segment s (SEGMENT_NAMES order).
    unsigned int ground_mask() {
        unsigned m;
        if (nbs_read_enter(NBS_BGUARD($self), "Biped")) return 0;
        m = nb_biped_ground_mask($self->b);
        nbs_read_leave(NBS_BGUARD($self));
        return m;
    }
    /// Simulated seconds since creation.
    double time() { return nb_biped_time($self->b); }
    /// The physics step, s.
    double dt() { return nb_biped_dt($self->b); }
    /// Largest joint pivot gap of the last step, m.
    double joint_gap() { return nb_biped_joint_gap($self->b); }
    /// Mechanical work of the joints since creation, J (sum of |tau . omega| dt).
    double work() { return nb_biped_work($self->b); }
    %newobject body_spec;
    /// The body this biped simulates (sizes, masses, ranges, torque limits).
    nb_body_spec *body_spec() {
        nb_body_spec *b = (nb_body_spec *)calloc(1, sizeof *b);
        if (!b) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        if (nbs_read_enter(NBS_BGUARD($self), "Biped")) { free(b); return NULL; }
        nbs_check(nb_biped_spec($self->b, b, NBS_MSG));
        nbs_read_leave(NBS_BGUARD($self));
        if (nbs_failed()) { free(b); return NULL; }
        return b;
    }
    /// Hash of the full dynamic state.
    uint64_t state_hash() {
        uint64_t h;
        if (nbs_read_enter(NBS_BGUARD($self), "Biped")) return 0;
        h = nb_biped_state_hash($self->b);
        nbs_read_leave(NBS_BGUARD($self));
        return h;
    }
}

/* ------------------------------------------------------------------ Controller */
/// The paper's bilateral controller: two mirrored copies of one genome's network, reading the
/// body's sensors and writing the seven joint targets.
struct nb_controller {};
/// The run-time state of a Controller (both networks' activations and the sensor scales).
struct nb_swig_cstate {};
%extend nb_controller {
    /// The bilateral controller of a genome with 11 inputs (13 with the clock) and 4 outputs.
    nb_controller(const nb_swig_genome *genome) {
        nb_controller *c = NULL;
        const nb_genome *g = nbs_genome_acquire(genome, "Controller");
        nb_status s;
        if (!g) return NULL;
        s = nb_controller_create(g, &c, NBS_MSG);
        nbs_genome_release(genome);
        if (nbs_check(s)) return NULL;
        NBS_LIVE_INC();
        return c;
    }
    ~nb_controller() { NBS_LIVE_DEC(); nb_controller_destroy($self); }
    /// The network both sides share (borrows the Controller).
    const nb_net *x_net() { return nb_controller_net($self); }
    /// Bytes of one ControllerState (nb_controller_state_size), for a host that supplies the memory.
    size_t x_state_size() { return nb_controller_state_size($self); }
    /// Network inputs of the genome: 11, 13 with the clock's two, 14 with the vestibular sense's three, 16 with
    /// both (nb_controller_num_inputs; controller_inputs_layout tells which).
    int x_num_inputs() { return nb_controller_num_inputs($self); }
    /// Network outputs of the genome: 4, or 6 with the ankles (trial.ankle_outputs; nb_controller_num_outputs).
    int x_num_outputs() { return nb_controller_num_outputs($self); }
}
%extend nb_swig_cstate {
    /// Run-time state of a controller (borrows controller) with the body's sensor scales.
    nb_swig_cstate(const nb_controller *controller, const nb_controller_scales *scales) {
        nb_swig_cstate *w;
        size_t sz;
        if (!controller || !scales) { nbs_fail(NB_ERR_INVALID_ARG, "ControllerState: a Controller and ControllerScales are required"); return NULL; }
        w = (nb_swig_cstate *)calloc(1, sizeof *w);
        sz = nb_controller_state_size(controller);
        if (w) w->mem = malloc(sz);
        if (!w || !w->mem) { if (w) free(w); nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        if (nbs_check(nb_controller_state_init(controller, scales, w->mem, sz, &w->st, NBS_MSG))) {
            free(w->mem); free(w); return NULL;
        }
        w->ctrl = controller;
        NBS_LIVE_INC();
        return w;
    }
    ~nb_swig_cstate() { NBS_LIVE_DEC(); free($self->mem); free($self); }
    /// Both networks back to zero activations (the output filter back to the standing pose, the clock to tick 0,
    /// phase resetting's feet both down).
    void reset() { nb_controller_state_reset($self->st); }
    /// The output filter: y <- y + alpha (target - y), alpha = 1 - exp(-period_s / tau_s); 0 = off.
    void set_filter(double tau_s, double period_s = 0.07) {
        nbs_check(nb_controller_state_set_filter($self->st, tau_s, period_s, NBS_MSG));
    }
    /// The clock of a 13- or 16-input controller: inputs 11, 12 = sin, cos of phi = 2 pi fmod(k hz period_s, 1)
    /// at tick k since the reset (the left side's negated); resets the tick count. hz 0 holds phi at 0;
    /// hz > 0 on a controller without the clock (11 or 14 inputs), hz outside [0, 10] or period_s outside
    /// (0, 1] raise (state unchanged).
    void set_clock(double hz, double period_s = 0.07) {
        nbs_check(nb_controller_state_set_clock($self->st, hz, period_s, NBS_MSG));
    }
    /// Phase resetting (nb_controller_state_set_clock_reset; a champion records it as trial.clock_reset):
    /// on = 1: a foot strike (its contact sensor from > 0 to < 0) restarts the clock, the right foot's at
    /// phase 0, the left foot's at half a cycle; 0: the clock runs free. on other than 0 or 1, or 1 on a
    /// controller without the clock, raise (state unchanged).
    void set_clock_reset(int on) {
        nbs_check(nb_controller_state_set_clock_reset($self->st, on, NBS_MSG));
    }
    /// The ankle targets of the last step (a 6-output controller's outputs 4 and 5 per side, filtered; right
    /// sagittal, right coronal, left sagittal, left coronal; 0.5 each without the ankles).
    void ankle_targets(double ARGOUT_ARRAY1[NB_BIPED_ANKLE_TARGETS]) {
        nbs_check(nb_controller_ankle_targets($self->st, ARGOUT_ARRAY1, NBS_MSG));
    }
    /// One control tick: 19 sensor values in (or 16, the waist's angles then 0), the 7 targets in [0, 1] out.
    void step(const double *IN_ARRAY1, int DIM1, double ARGOUT_ARRAY1[NB_CTRL_COUNT]) {
        nb_biped_sensors s;
        if (nbs_sensors_from_array(IN_ARRAY1, DIM1, &s)) return;
        if (nb_controller_step($self->st, &s, ARGOUT_ARRAY1, NBS_MSG) != NB_OK)
            nbs_fail(NB_ERR_INVALID_ARG, "ControllerState.step: non-finite sensor value (state unchanged)");
    }
}
%inline %{
/// The 11 network inputs side (0 right, 1 left) sees for 19 (or 16) sensor values under scales.
void controller_inputs(const nb_controller_scales *scales, const double *IN_ARRAY1, int DIM1, int side,
                              double ARGOUT_ARRAY1[NB_CONTROLLER_NUM_INPUTS])
{
    nb_biped_sensors s;
    if (!scales) { nbs_fail(NB_ERR_INVALID_ARG, "controller_inputs: ControllerScales required"); return; }
    if (side != 0 && side != 1) { nbs_fail(NB_ERR_INVALID_ARG, "controller_inputs: side %d must be 0 (right) or 1 (left)", side); return; }
    if (nbs_sensors_from_array(IN_ARRAY1, DIM1, &s)) return;
    nb_controller_inputs(scales, &s, side, ARGOUT_ARRAY1, NBS_MSG);
}
/// Network inputs of a controller genome with (1) or without (0) the clock and the vestibular sense:
/// 11, 13, 14 or 16 (nb_controller_inputs_for; NeatConfig(num_inputs, ...) for a trial's setting). A flag
/// other than 0 or 1 raises, naming it.
int controller_inputs_for(int clock, int vestibular)
{
    const int n = nb_controller_inputs_for(clock, vestibular);
    if (n < 0) nbs_fail(NB_ERR_INVALID_ARG, "controller_inputs_for: clock = %d, vestibular = %d (each must be 0 or 1)", clock, vestibular);
    return n;
}
/// As controller_inputs_for, with (1) or without (0) gated inputs (trial.gated_inputs, with the clock only):
/// 25 or 31 gated (nb_controller_inputs_for_gated). A flag other than 0 or 1, or gated without the clock, raises.
int controller_inputs_for_gated(int clock, int vestibular, int gated)
{
    const int n = nb_controller_inputs_for_gated(clock, vestibular, gated);
    if (n < 0) nbs_fail(NB_ERR_INVALID_ARG, "controller_inputs_for_gated: clock = %d, vestibular = %d, gated = %d (each 0 or 1, "
                        "gated only with the clock)", clock, vestibular, gated);
    return n;
}
/// Network outputs of a controller genome with (1) or without (0) the ankles: 4 or 6 (nb_controller_outputs_for;
/// NeatConfig(..., num_outputs) for a trial's ankle_outputs). A flag other than 0 or 1 raises, naming it.
int controller_outputs_for(int ankles)
{
    const int n = nb_controller_outputs_for(ankles);
    if (n < 0) nbs_fail(NB_ERR_INVALID_ARG, "controller_outputs_for: ankles = %d (0 or 1)", ankles);
    return n;
}
%}
/* controller_inputs_layout(num_inputs): which of the clock and the vestibular sense a genome of
 * num_inputs inputs has, two flags (each language returns them its own way: the NBS_FLAG_OUT
 * typemaps); a count other than 11, 13, 14 or 16 raises, naming it (nb_controller_inputs_layout). */
%apply int *NBS_FLAG_OUT { int *clock_out, int *vestibular_out, int *gated_out };
%inline %{
void controller_inputs_layout(int num_inputs, int *clock_out, int *vestibular_out)
{
    char m[256];
    *clock_out = *vestibular_out = 0;
    if (nb_controller_inputs_layout(num_inputs, clock_out, vestibular_out, m, sizeof m) != NB_OK)
        nbs_fail(NB_ERR_INVALID_ARG, "controller_inputs_layout: %s", m);
}
/* controller_inputs_layout_gated(num_inputs): the clock, the vestibular sense and gated inputs (session 17),
 * three flags; any count that is no layout raises, naming it (nb_controller_inputs_layout_gated). */
void controller_inputs_layout_gated(int num_inputs, int *clock_out, int *vestibular_out, int *gated_out)
{
    char m[256];
    *clock_out = *vestibular_out = *gated_out = 0;
    if (nb_controller_inputs_layout_gated(num_inputs, clock_out, vestibular_out, gated_out, m, sizeof m) != NB_OK)
        nbs_fail(NB_ERR_INVALID_ARG, "controller_inputs_layout_gated: %s", m);
}
%}

/* ------------------------------------------------------------------ Gait */
/// Gait metrics of a replay (gait.h): add one sample per control tick, then metrics_json().
struct nb_swig_gait {};
%extend nb_swig_gait {
    /// A recorder for up to capacity samples (60 s at 0.07 s: 858).
    nb_swig_gait(int capacity = 100000) {
        nb_swig_gait *w;
        nb_gait *g = NULL;
        if (nbs_check(nb_gait_create(capacity, &g, NBS_MSG))) return NULL;
        w = (nb_swig_gait *)calloc(1, sizeof *w);
        if (!w) { nb_gait_destroy(g); nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        w->g = g;
        NBS_LIVE_INC();
        return w;
    }
    ~nb_swig_gait() { NBS_LIVE_DEC(); nb_gait_destroy($self->g); free($self); }
    /// One sample of biped with the 7 targets in force.
    void add(const nb_swig_biped *biped, const double IN_ARRAY1[NB_CTRL_COUNT]) {
        nb_status s;
        if (!biped) { nbs_fail(NB_ERR_INVALID_ARG, "Gait.add: a Biped is required"); return; }
        if (nbs_read_enter(NBS_BGUARD(biped), "Biped")) return;
        s = nb_gait_add($self->g, biped->b, IN_ARRAY1, NBS_MSG);
        nbs_read_leave(NBS_BGUARD(biped));
        if (s == NB_ERR_BUFFER) nbs_fail(s, "Gait.add: all %d samples are used", nb_gait_samples($self->g));
        else if (s != NB_OK) nbs_fail(s, "Gait.add: non-finite target, or a biped of another body than the earlier samples'");
    }
    /// The 4 ankle targets in force at the last sample (a controller with the ankles; call it after add).
    void add_ankles(const double IN_ARRAY1[NB_BIPED_ANKLE_TARGETS]) {
        nbs_check(nb_gait_add_ankles($self->g, IN_ARRAY1, NBS_MSG));
    }
    /// One sample of a trial's biped and its last targets (call it after each tick).
    void add_trial(const nb_swig_trial *trial) {
        double tg[NB_CTRL_COUNT];
        nb_status s;
        if (!trial) { nbs_fail(NB_ERR_INVALID_ARG, "Gait.add_trial: a Trial is required"); return; }
        if (nbs_read_enter((int *)&trial->guard, "Trial")) return;
        nb_trial_targets(trial->t, tg);
        s = nb_gait_add($self->g, nb_trial_biped(trial->t), tg, NBS_MSG);
        if (s == NB_OK && trial->ankles) {   /* and the ankles' targets, which it also controls */
            double ak[NB_BIPED_ANKLE_TARGETS];
            nb_trial_ankle_targets(trial->t, ak);
            s = nb_gait_add_ankles($self->g, ak, NBS_MSG);
            if (s != NB_OK) { nbs_read_leave((int *)&trial->guard); nbs_check(s); return; }
        }
        nbs_read_leave((int *)&trial->guard);
        if (s == NB_ERR_BUFFER) nbs_fail(s, "Gait.add_trial: all %d samples are used", nb_gait_samples($self->g));
        else if (s != NB_OK) nbs_fail(s, "Gait.add_trial: a biped of another body than the earlier samples'");
    }
    /// Samples recorded so far.
    int samples() { return nb_gait_samples($self->g); }
    /// Forgets the samples.
    void clear() { nb_gait_clear($self->g); }
    %newobject metrics_json;
    /// The metrics as JSON (nb_gait_metrics_to_json); at least 3 samples needed.
    char *metrics_json() {
        nb_gait_metrics m;
        char *j = NULL, *out;
        if (nbs_check(nb_gait_metrics_get($self->g, &m, NBS_MSG))) return NULL;
        if (nbs_check(nb_gait_metrics_to_json(&m, &j, NBS_MSG))) return NULL;
        out = strdup(j);
        nb_free(j);
        if (!out) nbs_fail(NB_ERR_NOMEM, "out of memory");
        return out;
    }
}

/* ------------------------------------------------------------------ NoveltyArchive (novelty.h) */
/* Behaviours are flat vectors, n x dims values row after row; the outputs follow the file's
 * pattern (the caller passes the length: n for score_into and novelty_blend_into, dims for
 * entry_into; each language's convenience wrapper passes it). A second input vector in one call
 * uses the (const double *IN_ARRAY1, int DIM1) pattern under the names below. */
%apply (const double *IN_ARRAY1, int DIM1) {
    (const double *behaviours, int num_values),
    (const double *novelty, int num_novelty),
    (const double *fitness, int num_fitness)
};
/// Novelty search's archive (novelty.h, Lehman & Stanley 2011): behaviours of dims values, at most
/// capacity of them, the oldest dropped first. score gives each of a generation's behaviours its mean
/// distance to the k nearest among the others and the archive's; add keeps the most novel.
struct nb_swig_novelty {};
%extend nb_swig_novelty {
    /// An empty archive of behaviours of dims values (1 .. NB_NOVELTY_MAX_DIMS) holding at most capacity
    /// (0 .. 10^6; 0 keeps none: novelty is then measured within the generation).
    nb_swig_novelty(int dims, int capacity) {
        nb_novelty *a = NULL;
        if (nbs_check(nb_novelty_create(dims, capacity, &a, NBS_MSG))) return NULL;
        return nbs_novelty_wrap(a);
    }
    %newobject from_json;
    /// The archive of to_json's text; a bad member raises, named with its value.
    static nb_swig_novelty *from_json(const char *json) {
        nb_novelty *a = NULL;
        if (!json) { nbs_fail(NB_ERR_INVALID_ARG, "NoveltyArchive.from_json: the text is None"); return NULL; }
        if (nbs_check(nb_novelty_from_json(json, &a, NBS_MSG))) return NULL;
        return nbs_novelty_wrap(a);
    }
    ~nb_swig_novelty() { NBS_LIVE_DEC(); nb_novelty_destroy($self->a); free($self); }
    /// Values per behaviour.
    int dims() { return nb_novelty_dims($self->a); }
    /// Most behaviours kept.
    int capacity() { return nb_novelty_capacity($self->a); }
    /// Behaviours held now.
    int size() {
        int r;
        if (nbs_read_enter(&$self->guard, "NoveltyArchive")) return 0;
        r = nb_novelty_size($self->a);
        nbs_read_leave(&$self->guard);
        return r;
    }
    /// Behaviour i of the archive (0 the oldest .. size - 1): its dims values (pass dims); an index out
    /// of range raises, naming it.
    void entry_into(int i, double *ARGOUT_ARRAY1, int DIM1) {
        const double *x;
        if (nbs_read_enter(&$self->guard, "NoveltyArchive")) return;
        if (!(x = nb_novelty_entry($self->a, i)))
            nbs_fail(NB_ERR_INVALID_ARG, "NoveltyArchive.entry: index %d outside [0, %d)", i, nb_novelty_size($self->a));
        else if (!nbs_need_len("NoveltyArchive.entry", DIM1, nb_novelty_dims($self->a)))
            memcpy(ARGOUT_ARRAY1, x, (size_t)DIM1 * sizeof(double));
        nbs_read_leave(&$self->guard);
    }
    /// The novelty of each of n behaviours (behaviours: n x dims values, row after row) into out
    /// (pass n): the mean Euclidean distance to its k (1 .. NB_NOVELTY_MAX_K) nearest among the other
    /// n - 1 and the archive's (nb_novelty_score). Values must be finite; the archive is not changed.
    void score_into(const double *behaviours, int num_values, int k, double *ARGOUT_ARRAY1, int DIM1) {
        double none = 0.0;
        int n = nbs_novelty_rows("NoveltyArchive.score", num_values, nb_novelty_dims($self->a));
        if (n < 0) return;
        if (k < 1 || k > NB_NOVELTY_MAX_K) {
            nbs_fail(NB_ERR_INVALID_ARG, "NoveltyArchive.score: k = %d outside 1..%d", k, NB_NOVELTY_MAX_K);
            return;
        }
        if (nbs_need_len("NoveltyArchive.score novelties", DIM1, n)) return;
        if (nbs_read_enter(&$self->guard, "NoveltyArchive")) return;
        nbs_check(nb_novelty_score($self->a, n ? behaviours : &none, n, k, n ? ARGOUT_ARRAY1 : &none, NBS_MSG));
        nbs_read_leave(&$self->guard);
    }
    /// Adds the count (0 .. n) most novel of n behaviours (n x dims values; novelty: their n scores, as
    /// score gave them; equal novelty: the lower index first) to the archive, dropping the oldest beyond
    /// its capacity (nb_novelty_add). Values must be finite; on any error the archive is unchanged.
    void add(const double *behaviours, int num_values, const double *novelty, int num_novelty, int count) {
        int n = nbs_novelty_rows("NoveltyArchive.add", num_values, nb_novelty_dims($self->a));
        if (n < 0) return;
        if (num_novelty != n) {
            nbs_fail(NB_ERR_INVALID_ARG, "NoveltyArchive.add: %d novelty values given for %d behaviours (one each)",
                     num_novelty, n);
            return;
        }
        if (nbs_write_enter(&$self->guard, "NoveltyArchive")) return;
        nbs_check(nb_novelty_add($self->a, behaviours, novelty, n, count, NBS_MSG));
        nbs_write_leave(&$self->guard);
    }
    %newobject to_json;
    /// The archive as JSON: {"dims": d, "capacity": c, "archive": [[...], ...]}, oldest first, numbers
    /// that read back to the same bits (from_json).
    char *to_json() {
        char *j = NULL;
        nb_status s;
        if (nbs_read_enter(&$self->guard, "NoveltyArchive")) return NULL;
        s = nb_novelty_to_json($self->a, &j, NBS_MSG);
        nbs_read_leave(&$self->guard);
        if (nbs_check(s)) return NULL;
        return nbs_take_string(j);
    }
}
%inline %{
/// out[i] = base + (1 - weight) f'(i) + weight n'(i) for n individuals (pass n), f' and n' the fitness
/// and novelty scaled to [0, 1] over them ((x - min) / (max - min); 0 for all when all are equal)
/// (nb_novelty_blend). fitness and novelty: n values each, finite; weight in [0, 1]; base >= 0.
void novelty_blend_into(const double *fitness, int num_fitness, const double *novelty, int num_novelty, double weight,
                        double base, double *ARGOUT_ARRAY1, int DIM1)
{
    if (num_fitness != num_novelty) {
        nbs_fail(NB_ERR_INVALID_ARG, "novelty_blend: %d fitness values and %d novelty values given (one each per individual)",
                 num_fitness, num_novelty);
        return;
    }
    if (nbs_need_len("novelty_blend out", DIM1, num_fitness)) return;
    nbs_check(nb_novelty_blend(fitness, novelty, num_fitness, weight, base, ARGOUT_ARRAY1, NBS_MSG));
}
%}
%clear (const double *behaviours, int num_values);
%clear (const double *novelty, int num_novelty);
%clear (const double *fitness, int num_fitness);

/* ------------------------------------------------------------------ Trial */
%newobject run_trial;
/// One walking trial: a fresh biped driven by a genome's controller, ticked every control period
/// until time is up, the body falls, or the simulation turns unstable.
struct nb_swig_trial {};
%extend nb_swig_trial {
    /// A trial ready to run: a fresh biped and the genome's controller; cfg None = defaults.
    nb_swig_trial(const nb_swig_genome *genome, const nb_morph *morph, const nb_trial_config *cfg = NULL,
                  double harness = 0.0) {
        nb_swig_trial *w;
        nb_trial *t = NULL;
        nb_trial_config d;
        nb_status s;
        const nb_genome *g;
        if (!morph) { nbs_fail(NB_ERR_INVALID_ARG, "Trial: a Morphology is required"); return NULL; }
        if (!cfg) { nb_trial_config_default(&d); cfg = &d; }
        if (!(g = nbs_genome_acquire(genome, "Trial"))) return NULL;
        s = nb_trial_create(g, morph, cfg, harness, &t, NBS_MSG);
        nbs_genome_release(genome);
        if (nbs_check(s)) return NULL;
        w = (nb_swig_trial *)calloc(1, sizeof *w);
        if (!w) { nb_trial_destroy(t); nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        w->t = t;
        w->ankles = cfg->ankle_outputs;
        NBS_LIVE_INC();
        return w;
    }
    ~nb_swig_trial() { NBS_LIVE_DEC(); nb_trial_destroy($self->t); free($self); }
    /// One control period; returns 1 once the trial has ended.
    int tick() {
        int done = 0;
        if (nbs_write_enter(&$self->guard, "Trial")) return 0;
        nbs_check(nb_trial_tick($self->t, &done, NBS_MSG));
        nbs_write_leave(&$self->guard);
        return done;
    }
    %newobject run_to_end;
    /// Ticks to the end (at most max_ticks when >= 0); returns the result so far.
    nb_trial_result *run_to_end(int max_ticks = -1) {
        int done = 0, k = 0;
        nb_trial_result *r = (nb_trial_result *)calloc(1, sizeof *r);
        if (!r) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        if (nbs_write_enter(&$self->guard, "Trial")) { free(r); return NULL; }
        while (!done && (max_ticks < 0 || k < max_ticks)) {
            if (nbs_check(nb_trial_tick($self->t, &done, NBS_MSG))) break;
            k++;
        }
        nb_trial_result_get($self->t, r);
        nbs_write_leave(&$self->guard);
        if (nbs_failed()) { free(r); return NULL; }
        return r;
    }
    %newobject result;
    /// The result so far (final once done).
    nb_trial_result *result() {
        nb_trial_result *r = (nb_trial_result *)calloc(1, sizeof *r);
        if (!r) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        if (nbs_read_enter(&$self->guard, "Trial")) { free(r); return NULL; }
        nb_trial_result_get($self->t, r);
        nbs_read_leave(&$self->guard);
        return r;
    }
    /// Why the trial ended as unstable ("" for any other ending or while it runs; nb_trial_message).
    const char *message() {
        const char *m;
        if (nbs_read_enter(&$self->guard, "Trial")) return NULL;
        m = nb_trial_message($self->t);
        nbs_read_leave(&$self->guard);
        return m;
    }
    /// The last 7 targets sent to the biped.
    void targets(double ARGOUT_ARRAY1[NB_CTRL_COUNT]) {
        if (nbs_read_enter(&$self->guard, "Trial")) return;
        nb_trial_targets($self->t, ARGOUT_ARRAY1);
        nbs_read_leave(&$self->guard);
    }
    /// The last 4 ankle targets sent to the biped (trial.ankle_outputs; right sagittal, right coronal, left
    /// sagittal, left coronal; 0.5 each without the ankles).
    void ankle_targets(double ARGOUT_ARRAY1[NB_BIPED_ANKLE_TARGETS]) {
        if (nbs_read_enter(&$self->guard, "Trial")) return;
        nb_trial_ankle_targets($self->t, ARGOUT_ARRAY1);
        nbs_read_leave(&$self->guard);
    }
    %newobject biped;
    /// Read-only view of the trial's biped (borrows the Trial).
    nb_swig_biped *biped() {
        nb_swig_biped *w = (nb_swig_biped *)calloc(1, sizeof *w);
        if (!w) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        w->b = (nb_biped *)nb_trial_biped($self->t);
        w->trial = $self;
        NBS_LIVE_INC();
        return w;
    }
}
%{
/// Runs a whole trial (create, tick to the end, destroy) and returns its result.
nb_trial_result *run_trial(const nb_swig_genome *genome, const nb_morph *morph, const nb_trial_config *cfg,
                                  double harness)
{
    nb_trial_result *r;
    nb_trial_config d;
    const nb_genome *g;
    nb_status s;
    if (!morph) { nbs_fail(NB_ERR_INVALID_ARG, "run_trial: a Morphology is required"); return NULL; }
    if (!cfg) { nb_trial_config_default(&d); cfg = &d; }
    r = (nb_trial_result *)calloc(1, sizeof *r);
    if (!r) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
    if (!(g = nbs_genome_acquire(genome, "run_trial"))) { free(r); return NULL; }
    s = nb_trial_run(g, morph, cfg, harness, r, NBS_MSG);
    nbs_genome_release(genome);
    if (nbs_check(s)) { free(r); return NULL; }
    return r;
}
%}
/// Runs a whole trial (create, tick to the end, destroy) and returns its result; cfg None = defaults.
nb_trial_result *run_trial(const nb_swig_genome *genome, const nb_morph *morph, const nb_trial_config *cfg = NULL,
                           double harness = 0.0);

/* ------------------------------------------------------------------ motif analysis (motif.h) */

%inline %{
/// Connected classes of a size: 13 for 3, 199 for 4, 0 otherwise.
int motif_num_classes(int size) { return nb_motif_num_classes(size); }
/// Counters of a census of a size: 13 (3), 199 (4), 212 (0 = both: size 3 then size 4), 0 otherwise.
int motif_num_motifs(int size) { return nb_motif_num_motifs(size); }
/// Class id of a labelled adjacency code (bit i*size+j = edge i->j); -1 if disconnected or out of range.
int motif_class_of_code(int size, uint32_t code) { return nb_motif_class_of_code(size, code); }
/// Class id of igraph's isoclass number; -1 for a disconnected igraph class or out of range.
int motif_class_of_igraph(int size, int isoclass) { return nb_motif_class_of_igraph(size, isoclass); }
/// Non-induced matches of class b inside one induced occurrence of class a (0 if out of range).
unsigned long motif_containment(int size, int a, int b) { return (unsigned long)nb_motif_containment(size, a, b); }
%}

%newobject motif_class;
%newobject motif_class_dot;
%newobject motif_class_svg;
%inline %{
/// Description of class id of a size (MotifClass).
nb_motif_class *motif_class(int size, int id)
{
    nb_motif_class *c;
    if (nbs_need_size("motif_class", size, 0)) return NULL;
    c = (nb_motif_class *)calloc(1, sizeof *c);
    if (!c) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
    if (nb_motif_class_info(size, id, c, NBS_MSG) != NB_OK) {
        free(c);
        nbs_fail(NB_ERR_INVALID_ARG, "motif_class: class id %d outside [0, %d) for size %d", id, nb_motif_num_classes(size), size);
        return NULL;
    }
    return c;
}
%}
%{
char *motif_class_dot(int size, int id, const char *caption) { return nbs_class_text(1, size, id, caption); }
char *motif_class_svg(int size, int id, const char *caption) { return nbs_class_text(0, size, id, caption); }
%}
/// Graphviz DOT text of a class in the paper's Fig. 7 style, with an optional caption.
char *motif_class_dot(int size, int id, const char *caption = NULL);
/// Stand-alone SVG picture of a class, with an optional caption.
char *motif_class_svg(int size, int id, const char *caption = NULL);

%extend nb_motif_class {
    ~nb_motif_class() { free($self); }
    %newobject x_dot;
    /// Graphviz DOT text of this class (optional caption, e.g. "p = 0.003").
    char *x_dot(const char *caption = NULL) { return nbs_class_text(1, $self->size, $self->id, caption); }
    %newobject x_svg;
    /// SVG picture of this class (optional caption).
    char *x_svg(const char *caption = NULL) { return nbs_class_text(0, $self->size, $self->id, caption); }
}

%extend nb_motif_stat {
    ~nb_motif_stat() { free($self); }
}

%extend nb_motif_config {
    /// The defaults: both sizes, non-induced (MAVisto F1), 1000 random networks, seed 1, 100
    /// switches per edge, mutual-edge null model, all cores.
    nb_motif_config() {
        nb_motif_config *c = (nb_motif_config *)calloc(1, sizeof *c);
        if (!c) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        nb_motif_config_default(c);
        return c;
    }
    ~nb_motif_config() { free($self); }
    /// Checks every field; raises with the field and value named.
    void x_validate() { nbs_check(nb_motif_config_validate($self, NBS_MSG)); }
    %newobject copy;
    /// An independent copy.
    nb_motif_config *copy() {
        nb_motif_config *c = (nb_motif_config *)malloc(sizeof *c);
        if (!c) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        *c = *$self;
        return c;
    }
}

%apply long *OUTPUT { long *accepted };
/// A directed graph for motif analysis (from a genome, or built edge by edge).
struct nb_swig_digraph {};
%extend nb_swig_digraph {
    /// Graph on num_nodes nodes with the edges edges[2i] -> edges[2i+1] (self-loops and repeats dropped).
    nb_swig_digraph(int num_nodes, const int *IN_IARRAY1, int DIM1) {
        nb_digraph *g = NULL;
        if (DIM1 % 2) { nbs_fail(NB_ERR_INVALID_ARG, "Digraph: %d edge endpoints given, an even number needed", DIM1); return NULL; }
        if (nbs_check(nb_digraph_from_edges(num_nodes, DIM1 / 2, DIM1 ? IN_IARRAY1 : NULL, &g, NBS_MSG))) return NULL;
        return nbs_digraph_wrap(g);
    }
    %newobject from_genome;
    /// Graph of a genome: one node per neuron (genome node order), one edge per connection gene.
    static nb_swig_digraph *from_genome(const nb_swig_genome *genome) {
        nb_digraph *d = NULL;
        nb_status s;
        const nb_genome *g = nbs_genome_acquire(genome, "Digraph.from_genome");
        if (!g) return NULL;
        s = nb_digraph_from_genome(g, &d, NBS_MSG);
        nbs_genome_release(genome);
        if (nbs_check(s)) return NULL;
        return nbs_digraph_wrap(d);
    }
    ~nb_swig_digraph() { NBS_LIVE_DEC(); nb_digraph_destroy($self->g); free($self); }
    %newobject clone;
    /// A deep copy.
    nb_swig_digraph *clone() {
        nb_digraph *c = NULL;
        nb_status s;
        if (nbs_read_enter(&$self->guard, "Digraph")) return NULL;
        s = nb_digraph_clone($self->g, &c, NBS_MSG);
        nbs_read_leave(&$self->guard);
        if (nbs_check(s)) return NULL;
        return nbs_digraph_wrap(c);
    }
    /// Adds from -> to (a self-loop or a repeated edge is ignored; a node out of range raises).
    void add_edge(int from, int to) {
        if (nbs_write_enter(&$self->guard, "Digraph")) return;
        nbs_check(nb_digraph_add_edge($self->g, from, to, NBS_MSG));
        nbs_write_leave(&$self->guard);
    }
    /// Adds the edges e[2i] -> e[2i+1], all or none: on any error the graph is unchanged.
    void add_edges(const int *IN_IARRAY1, int DIM1) {
        nb_digraph *c = NULL;
        int i, n;
        if (DIM1 % 2) { nbs_fail(NB_ERR_INVALID_ARG, "Digraph.add_edges: %d edge endpoints given, an even number needed", DIM1); return; }
        if (nbs_write_enter(&$self->guard, "Digraph")) return;
        n = nb_digraph_num_nodes($self->g);
        for (i = 0; i < DIM1; i += 2)
            if (IN_IARRAY1[i] < 0 || IN_IARRAY1[i] >= n || IN_IARRAY1[i + 1] < 0 || IN_IARRAY1[i + 1] >= n) {
                nbs_fail(NB_ERR_INVALID_ARG, "Digraph.add_edges: edge %d (%d -> %d) has a node out of range 0..%d; no edge added",
                         i / 2, IN_IARRAY1[i], IN_IARRAY1[i + 1], n - 1);
                nbs_write_leave(&$self->guard);
                return;
            }
        if (!nbs_check(nb_digraph_clone($self->g, &c, NBS_MSG))) {
            for (i = 0; i < DIM1; i += 2)
                if (nbs_check(nb_digraph_add_edge(c, IN_IARRAY1[i], IN_IARRAY1[i + 1], NBS_MSG))) break;
            if (nbs_failed()) nb_digraph_destroy(c);
            else { nb_digraph_destroy($self->g); $self->g = c; }
        }
        nbs_write_leave(&$self->guard);
    }
    /// Number of nodes.
    int x_num_nodes() { return nb_digraph_num_nodes($self->g); }
    /// Number of directed edges (a mutual pair counts 2).
    int x_num_edges() { return nb_digraph_num_edges($self->g); }
    /// Number of mutual pairs {u, v} (u -> v and v -> u).
    int x_num_mutual() { return nb_digraph_num_mutual($self->g); }
    /// 1 if from -> to is an edge.
    int x_has_edge(int from, int to) { return nb_digraph_has_edge($self->g, from, to); }
    /// Out-degree of v (0 if out of range).
    int x_out_degree(int v) { return nb_digraph_out_degree($self->g, v); }
    /// In-degree of v (0 if out of range).
    int x_in_degree(int v) { return nb_digraph_in_degree($self->g, v); }
    /// The edges in insertion order, flattened (from0, to0, from1, ...; pass 2 * num_edges).
    void edges_into(int *ARGOUT_IARRAY1, int DIM1) {
        int i, n = nb_digraph_num_edges($self->g);
        if (nbs_need_len("Digraph.edges", DIM1, 2 * n)) return;
        for (i = 0; i < n; i++) nb_digraph_edge($self->g, i, &ARGOUT_IARRAY1[2 * i], &ARGOUT_IARRAY1[2 * i + 1], NBS_MSG);
    }
    /// Census (pass motif_num_motifs(size)): induced != 0 counts induced subgraphs, else non-induced (MAVisto F1).
    void census_into(int size, int induced, uint64_t *ARGOUT_U64ARRAY1, int DIM1) {
        if (nbs_need_size("Digraph.census", size, 1)) return;
        if (nbs_need_len("Digraph.census", DIM1, nb_motif_num_motifs(size))) return;
        if (nbs_read_enter(&$self->guard, "Digraph")) return;
        nbs_check(nb_motif_census($self->g, size, induced, ARGOUT_U64ARRAY1, (size_t)DIM1, NBS_MSG));
        nbs_read_leave(&$self->guard);
    }
    %newobject randomize;
    /// Random network number index under cfg (None = defaults), the same as random network index of
    /// motif_analyze(self, cfg); also gives the number of accepted switches.
    nb_swig_digraph *randomize(const nb_motif_config *cfg, int index, long *accepted) {
        nb_digraph *r = NULL;
        nb_motif_config d;
        nb_status s;
        *accepted = 0;
        if (!cfg) { nb_motif_config_default(&d); cfg = &d; }
        if (nbs_read_enter(&$self->guard, "Digraph")) return NULL;
        s = nb_digraph_randomize($self->g, cfg, index, &r, accepted, NBS_MSG);
        nbs_read_leave(&$self->guard);
        if (nbs_check(s)) return NULL;
        return nbs_digraph_wrap(r);
    }
}

/// A motif census with its significance: for each motif, the real count, the random networks'
/// mean and standard deviation, the z-score and the p-value.
struct nb_motif_result {};
%extend nb_motif_result {
    ~nb_motif_result() { NBS_LIVE_DEC(); nb_motif_result_destroy($self); }
    /// Number of motifs (motif_num_motifs(config.size)).
    int x_num_motifs() { return nb_motif_result_num_motifs($self); }
    /// Number of random networks.
    int x_num_random() { return nb_motif_result_num_random($self); }
    %newobject x_get;
    /// Statistics of motif i.
    nb_motif_stat *x_get(int i) {
        nb_motif_stat *st = (nb_motif_stat *)calloc(1, sizeof *st);
        if (!st) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        if (nb_motif_result_get($self, i, st, NBS_MSG) != NB_OK) {
            free(st);
            nbs_fail(NB_ERR_INVALID_ARG, "MotifResult.get: index %d outside [0, %d)", i, nb_motif_result_num_motifs($self));
            return NULL;
        }
        return st;
    }
    /// real, mean, sd, z, p of every motif, flattened [num_motifs][5] (pass 5 * num_motifs).
    void stats_into(double *ARGOUT_ARRAY1, int DIM1) {
        int i, n = nb_motif_result_num_motifs($self);
        if (nbs_need_len("MotifResult.stats", DIM1, 5 * n)) return;
        for (i = 0; i < n; i++) {
            nb_motif_stat st;
            nb_motif_result_get($self, i, &st, NBS_MSG);
            ARGOUT_ARRAY1[5 * i] = st.real; ARGOUT_ARRAY1[5 * i + 1] = st.mean; ARGOUT_ARRAY1[5 * i + 2] = st.sd;
            ARGOUT_ARRAY1[5 * i + 3] = st.z; ARGOUT_ARRAY1[5 * i + 4] = st.p;
        }
    }
    /// Real counts [num_motifs] (pass num_motifs).
    void real_counts_into(uint64_t *ARGOUT_U64ARRAY1, int DIM1) {
        int n = nb_motif_result_num_motifs($self);
        if (nbs_need_len("MotifResult.real_counts", DIM1, n)) return;
        memcpy(ARGOUT_U64ARRAY1, nb_motif_result_real_counts($self), (size_t)n * sizeof(uint64_t));
    }
    /// Counts of the random networks, flattened [num_random][num_motifs] (pass num_random * num_motifs).
    void random_counts_into(uint64_t *ARGOUT_U64ARRAY1, int DIM1) {
        long n = (long)nb_motif_result_num_motifs($self) * nb_motif_result_num_random($self);
        if (n > 1000000000L) { nbs_fail(NB_ERR_INVALID_ARG, "MotifResult.random_counts: %ld counts is too many for one vector", n); return; }
        if (nbs_need_len("MotifResult.random_counts", DIM1, (int)n)) return;
        memcpy(ARGOUT_U64ARRAY1, nb_motif_result_random_counts($self), (size_t)n * sizeof(uint64_t));
    }
    %newobject x_config;
    /// Copy of the settings the result was made with (for a pool, those of the first result).
    nb_motif_config *x_config() {
        nb_motif_config *c = (nb_motif_config *)malloc(sizeof *c);
        if (!c) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        *c = *nb_motif_result_config($self);
        return c;
    }
}

%newobject motif_analyze;
%newobject motif_pool;
%{
nb_motif_result *motif_analyze(const nb_swig_digraph *graph, const nb_motif_config *cfg)
{
    nb_motif_result *r = NULL;
    nb_motif_config c;
    nb_status s;
    if (!graph) { nbs_fail(NB_ERR_INVALID_ARG, "motif_analyze: a Digraph is required, got None"); return NULL; }
    if (cfg) c = *cfg;
    else nb_motif_config_default(&c);
    if (nbs_read_enter((int *)&graph->guard, "Digraph")) return NULL;
    s = nb_motif_analyze(graph->g, &c, &r, NBS_MSG);
    nbs_read_leave((int *)&graph->guard);
    if (nbs_check(s)) return NULL;
    NBS_LIVE_INC();
    return r;
}
%}
/// Census of graph and of cfg.num_random random networks (cfg None = defaults), in parallel;
/// deterministic for a cfg whatever its num_threads.
nb_motif_result *motif_analyze(const nb_swig_digraph *graph, const nb_motif_config *cfg = NULL);
%inline %{
/// Pools results made with the same size, induced and num_random: counts summed, random network r
/// of the pool = the sum of random network r of every result.
nb_motif_result *motif_pool(const nb_motif_result *const *IN_RESULTS, int NUM_RESULTS)
{
    nb_motif_result *r = NULL;
    if (nbs_check(nb_motif_pool(IN_RESULTS, NUM_RESULTS, &r, NBS_MSG))) return NULL;
    NBS_LIVE_INC();
    return r;
}
%}


/* ------------------------------------------------------------------ replay viewer (viewer.h) */

/// The recording of one trial for the viewer page: every segment's pose, the foot contacts and the
/// controlled joints' angles and targets, one frame per record() (run(): the start and every
/// control tick); to_html() / write_html() give the self-contained page.
struct nb_replay {};
%extend nb_replay {
    /// An empty recording of a trial of morph with settings cfg (None = defaults) and harness;
    /// label names the genome on the page (e.g. its file path; None = "genome").
    nb_replay(const char *label, const nb_morph *morph, const nb_trial_config *cfg = NULL, double harness = 0.0) {
        nb_replay *r = NULL;
        if (!morph) { nbs_fail(NB_ERR_INVALID_ARG, "Replay: a Morphology is required"); return NULL; }
        if (nbs_check(nb_replay_create(label, morph, cfg, harness, &r, NBS_MSG))) return NULL;
        NBS_LIVE_INC();
        return r;
    }
    ~nb_replay() { NBS_LIVE_DEC(); nb_replay_destroy($self); }
    /// Appends a frame: the state of trial now (a trial of this replay's body, later than the last frame).
    void x_record(nb_swig_trial *trial) {
        if (!trial) { nbs_fail(NB_ERR_INVALID_ARG, "Replay.record: a Trial is required, got None"); return; }
        if (nbs_read_enter(&trial->guard, "Trial")) return;
        nbs_check(nb_replay_record($self, trial->t, NBS_MSG));
        nbs_read_leave(&trial->guard);
    }
    %newobject x_run;
    /// Runs a whole trial of genome (cfg None = defaults) and records it: the start and every control tick.
    static nb_replay *x_run(const nb_swig_genome *genome, const nb_morph *morph, const nb_trial_config *cfg = NULL,
                            double harness = 0.0, const char *label = NULL) {
        nb_replay *r = NULL;
        nb_status s;
        const nb_genome *g;
        if (!morph) { nbs_fail(NB_ERR_INVALID_ARG, "Replay.run: a Morphology is required"); return NULL; }
        if (!(g = nbs_genome_acquire(genome, "Replay.run"))) return NULL;
        s = nb_replay_run(g, label, morph, cfg, harness, &r, NULL, NBS_MSG);
        nbs_genome_release(genome);
        if (nbs_check(s)) return NULL;
        NBS_LIVE_INC();
        return r;
    }
    /// Number of frames recorded.
    int x_num_frames() { return nb_replay_num_frames($self); }
    %newobject x_result;
    /// The trial's result as of the last frame (StateError before the first).
    nb_trial_result *x_result() {
        nb_trial_result *r = (nb_trial_result *)calloc(1, sizeof *r);
        if (!r) { nbs_fail(NB_ERR_NOMEM, "out of memory"); return NULL; }
        if (nb_replay_result($self, r, NBS_MSG) != NB_OK) {
            free(r);
            nbs_fail(NB_ERR_STATE, "Replay.result: no frame recorded yet");
            return NULL;
        }
        return r;
    }
    %newobject x_to_html;
    /// The viewer page of this replay alone (text).
    char *x_to_html() {
        char *h = NULL;
        const nb_replay *one = $self;
        if (nbs_check(nb_replay_to_html(&one, 1, &h, NULL, NBS_MSG))) return NULL;
        return nbs_take_string(h);
    }
    /// Writes the viewer page of this replay alone to path, atomically.
    void x_write_html(const char *path) {
        const nb_replay *one = $self;
        nbs_check(nb_replay_write_html(&one, 1, path, NBS_MSG));
    }
}

%newobject replays_to_html;
%inline %{
/// The viewer page of several replays side by side (text).
char *replays_to_html(const nb_replay *const *IN_REPLAYS, int NUM_REPLAYS)
{
    char *h = NULL;
    if (nbs_check(nb_replay_to_html(IN_REPLAYS, NUM_REPLAYS, &h, NULL, NBS_MSG))) return NULL;
    return nbs_take_string(h);
}
/// Writes the viewer page of several replays side by side to path, atomically.
void write_replays_html(const nb_replay *const *IN_REPLAYS, int NUM_REPLAYS, const char *path)
{
    nbs_check(nb_replay_write_html(IN_REPLAYS, NUM_REPLAYS, path, NBS_MSG));
}
%}
