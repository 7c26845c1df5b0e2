/// @file export.h
/// Export of an evolved bilateral controller (controller.h) as standalone C99: one source file and
/// its header that need nothing but libm — the weights as const CSR arrays, a step function, a reset
/// function, a static state for a microcontroller and a caller-owned state struct for a host that
/// runs several robots. The generated code computes exactly what nb_controller_step computes: the
/// same input mapping (nb_controller_inputs), the same sigmoid 1/(1+exp(-x)), the same synchronous
/// update and the same summation order, so in double precision its targets are bit-identical to
/// the library's on IEEE-754 doubles: the exporter probes which exponential lib/net uses (libm's exp
/// or its own inline polynomial) and emits that one, and the generated source turns off FMA
/// contraction (GCC/Clang pragmas). In float precision (float32 weights, activations and expf) the
/// targets follow the library's within ~2e-6 at worst (measured: max 1.8e-6, mean 2e-8 over 3000-tick
/// recurrent runs; 1e-6 is NOT guaranteed for every genome — see tests/test_export.c).
///
/// The clock (issue 13; nb_controller_state_set_clock): a 13-input (or 16-input) genome's inputs 11 and 12 are
/// sin(phi) and cos(phi) (right side; the left side's are their negatives), phi = 2 pi fmod(k *
/// clock_hz * period_s, 1) at the k-th step since the reset (k = 0 first; the export's clock_hz and
/// period_s options). The generated state then also holds k. In double precision the step
/// computes phi with the library's expression, 2.0 * M_PI * fmod(k * cycles, 1.0) with cycles =
/// clock_hz * period_s rounded as the library rounds it and k a double, then libm's sin and cos:
/// the same bits. In float precision k is an unsigned long long and the phase frac(k * cycles) is
/// formed in 64-bit fixed point, exact to 2^-64 cycle per tick (a float k * cycles would be off by
/// ~1e-3 rad after an hour at 0.07 s, and more after), then 2 pi times its top 24 bits in float and
/// sinf / cosf: the clock inputs within 5e-7 of the library's (checked to 2e7 ticks, 16 days), the
/// targets within the float bound above (test_export: 5.5e-7 at worst over 3200 ticks). clock_hz 0
/// on a genome with the clock holds phi at 0 (clock inputs sin 0 = 0, cos 0 = 1), as the library does
/// without set_clock.
///
/// Phase resetting (clock_reset = 1; nb_controller_state_set_clock_reset): before the phase is read,
/// a right-foot strike (contact[0] < 0 now, > 0 at the previous step) sets k = 0 and the phase offset
/// to 0, else a left-foot strike sets k = 0 and the offset to half a cycle; phi = 2 pi fmod(offset +
/// k * cycles, 1). The generated state then also holds the offset and a "foot up" flag per foot
/// (0 = down), so all-zero bytes are still the reset state: offset 0, both feet down, as
/// nb_controller_state_reset leaves the library's. Double precision uses the library's expression,
/// fmod(offset + k * cycles, 1.0): the same bits. Float precision adds the offset in the 64-bit
/// fixed-point phase (half a cycle = 2^63, exact): the targets within the float bound above
/// (test_export: test_clock_reset_exported). PU_CLOCK_RESET (1) is defined only with it.
///
/// The vestibular sense (issue 13; trial.vestibular): a 14-input genome (16 with the clock) reads the
/// waist's roll, pitch and yaw, rad, as its last three inputs (11..13, or 13..15 after the clock's),
/// the left side's roll and yaw negated, as nb_controller_step does. Its P_sensors then has a fourth
/// group of fields after com_vel, P_real waist_angles[3] (nb_biped_sensors.waist_angles: roll,
/// pitch, yaw), and its sensor array 19 values (PU_NUM_SENSORS 19), the three angles appended;
/// PU_VESTIBULAR (1) is defined. The step also refuses a non-finite angle (-1). The same bits in
/// double; in float within 1e-5, mean < 1e-6 (test_export: test_vestibular_exported, and the clock
/// tests' 16-input genomes; measured 2.2e-6 at worst over 3200 ticks, mean 2e-8). A genome without the sense is exported exactly as before: 16 values, no
/// waist_angles field, so code written against such an export is unchanged.
///
/// Generated API (prefix P, upper-case PU; "nbc_" by default), all in the generated header:
///   PU_NUM_SENSORS (16; 19 with the vestibular sense), PU_NUM_TARGETS (7; 11 with the ankles), PU_NUM_INPUTS (11, 13
///   with the clock, 14 with the vestibular sense, 16 with both), PU_NUM_NEURONS, PU_NUM_CONNS,
///   typedef P_real;
///   P_sensors (the fields of nb_biped_sensors, same order; waist_angles only with the vestibular
///   sense), P_scales (as nb_controller_scales),
///   P_state (plain data; all-zero bytes = reset state); PU_FILTER_ALPHA (only with a filter);
///   PU_CLOCK_HZ (only for a genome with the clock); PU_CLOCK_RESET (only with clock_reset = 1);
///   PU_VESTIBULAR (only for a genome with the vestibular sense); PU_ANKLES (only for a 6-output genome,
///   trial.ankle_outputs: targets 7..10 are the ankles' of nb_controller_ankle_targets, right sagittal,
///   right coronal, left sagittal, left coronal, their filter starting at 0.5; a 4-output genome exports
///   exactly as before);
///   void P_state_reset(P_state *st);
///   int  P_state_step(P_state *st, const P_sensors *s, const P_scales *sc, P_real targets[PU_NUM_TARGETS]);
///   int  P_state_step_array(P_state *st, const P_real s[PU_NUM_SENSORS], const P_scales *sc, P_real targets[PU_NUM_TARGETS]);
///   void P_reset(void); int P_step(...); int P_step_array(...)   (the same on one static state);
///   const P_scales P_default_scales (only when scales were given to the exporter).
/// The step functions return 0, or -1 for a NULL argument or a non-finite sensor value, -2 for
/// scales that are not finite and > 0 (state and targets unchanged on error).
/// The sensor array order: joint[0..6] (nb_ctrl order), contact right, left, foot_offset right x, y,
/// left x, y, waist_height, com_vel x, y (16 values); with the vestibular sense then waist roll,
/// pitch, yaw (19 values). Targets in nb_ctrl order, in [0, 1].
#ifndef NEATBIPED_EXPORT_H
#define NEATBIPED_EXPORT_H

#include "neatbiped/common.h"
#include "neatbiped/neat.h"
#include "neatbiped/controller.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Arithmetic of the generated code.
typedef enum nb_export_precision {
    NB_EXPORT_DOUBLE = 0,  ///< double weights and activations: bit-identical to nb_controller_step
    NB_EXPORT_FLOAT = 1    ///< float32 weights, activations and expf (for FPUs without double)
} nb_export_precision;
/// "double", "float"; NULL for another value.
NB_API const char *nb_export_precision_name(nb_export_precision p);
/// The precision of a nb_export_precision_name name; NB_ERR_NOT_FOUND otherwise.
NB_API nb_status nb_export_precision_from_name(const char *name, nb_export_precision *out, char *msg, size_t msg_size);

/// Options of the exporter; nb_export_options_default fills in the defaults. Plain data.
typedef struct nb_export_options {
    const char *prefix;                  ///< C identifier prefix of every generated name (default "nbc_"; at most 32 chars)
    nb_export_precision precision;       ///< default NB_EXPORT_DOUBLE
    const char *header_name;             ///< name in the source's #include "..." (NULL: the header path's basename)
    const nb_controller_scales *scales;  ///< if non-NULL, baked in as P_default_scales (borrowed for the call)
    /// The controller's output filter (nb_controller_state_set_filter): time constant, s; 0 (default)
    /// = none. With a filter the state also holds the 7 filtered targets (still: all-zero bytes =
    /// reset state, the filter then starting from the standing pose as the library's does).
    double filter_tau_s;
    double period_s;                     ///< control period the filter and the clock assume, s (default 0.07)
    /// The controller's clock (nb_controller_state_set_clock), stride frequency in Hz, [0, 10]; 0
    /// (default) = none. Only for a genome with the clock, 13 or 16 inputs (refused with 11 or 14, as
    /// the library refuses it); a genome with the clock and 0 gets its phase held at 0 (sin 0, cos 1),
    /// as in the library. A champion records it as trial.clock_hz (nbexport uses that).
    double clock_hz;
    /// Phase resetting (nb_controller_state_set_clock_reset): 1 = a foot strike restarts the clock
    /// (the right foot's at phase 0, the left foot's at half a cycle); 0 (default) = a free clock,
    /// and the generated code has no reset code at all. Refused (as the library refuses it) for a
    /// value other than 0 or 1, and for 1 on a genome without the clock (11 or 14 inputs). A champion records it as
    /// trial.clock_reset (nbexport uses that).
    int clock_reset;
    /// The span of the ankles' offsets as a share of each axis's half-range (biped.ankle_offset_range,
    /// (0, 1], default 1): written as PU_ANKLE_OFFSET_RANGE for a 6-output genome, for the host that maps
    /// targets 7-10 onto its ankles (offset = (2 clamp((u - 0.1) / 0.8, 0, 1) - 1) x it x the half-range);
    /// the generated step does not use it. A champion records it as trial.biped.ankle_offset_range
    /// (nbexport uses that). Refused outside (0, 1].
    double ankle_offset_range;
} nb_export_options;

/// Defaults: prefix "nbc_", double precision, header named after h_path, no default scales, no
/// filter, no clock, no phase resetting, period 0.07 s, the ankles' whole half-range (1).
NB_API void nb_export_options_default(nb_export_options *opt);

/// Generates the source and header text for a controller genome (11 inputs, 13 with the clock, 14
/// with the vestibular sense, 16 with both; 4 outputs). The neuron layout (PU_NUM_NEURONS, the first non-input neuron 2 + inputs) follows
/// the genome's input count. Allocates;
/// not for a hot path. NB_ERR_INTERNAL if lib/net's sigmoid is not one it can reproduce. On success
/// the caller owns *c_text and *h_text (NUL-terminated; free each with nb_export_text_free). opt may
/// be NULL (defaults; the header is then included as "<prefix>controller.h"). On error nothing is
/// returned (*c_text = *h_text = NULL) and msg names the problem (input count, bad prefix,
/// non-finite weight with its connection marker, clock_hz out of [0, 10] or > 0 on a genome
/// without the clock, clock_reset not 0 or 1 or 1 on a genome without the clock, period_s out of (0, 1], ...).
NB_API nb_status nb_controller_export_c_text(const nb_genome *g, const nb_export_options *opt, char **c_text,
                                             char **h_text, char *msg, size_t msg_size);
/// Frees text returned by nb_controller_export_c_text. NULL-safe.
NB_API void nb_export_text_free(char *text);

/// Writes the generated source to c_path and its header to h_path (NULL: c_path with its ".c"
/// replaced by ".h", or ".h" appended). opt may be NULL (defaults). Both files are written to
/// temporary files first and renamed into place only when both were written completely, so a
/// failed export (NB_ERR_IO, the path and the reason in msg) leaves any existing files unchanged.
NB_API nb_status nb_controller_export_c(const nb_genome *g, const char *c_path, const char *h_path,
                                        const nb_export_options *opt, char *msg, size_t msg_size);

#ifdef __cplusplus
}
#endif
#endif
