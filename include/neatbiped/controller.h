/// @file controller.h
/// The paper's bilateral controller (§III-B): two structurally identical networks built from one
/// genome, one per body side. Each reads the shared sensors and its own side's sensors, with
/// lateral quantities mirrored for the left side so that both networks see the same world; the
/// host-set bias neuron is +1 for the right network and -1 for the left. Each network drives its
/// side's hip coronal, hip sagittal and knee; the spine transverse target is the mean of the two
/// networks' spine outputs, as the paper says (not mirrored: the left network's spine output is
/// averaged as it is, so the two networks must agree, through their side bias, on the turn).
///
/// Embedding: the compiled nb_controller is immutable and may be shared by threads. Its run-time
/// state is plain memory the host supplies (nb_controller_state_size bytes); nb_controller_step
/// allocates nothing, does no I/O and touches no global state. Call it once per control period
/// (the paper: 0.07 s) with the latest sensors; it returns the 7 joint targets in [0, 1].
///
/// Network inputs, per side (NB_CONTROLLER_NUM_INPUTS = 11; the two bias neurons come on top):
///   0 spine transverse angle (scaled [-1, 1]; negated for the left side)
///   1 waist height / standing waist height
///   2 CoM forward velocity / v_d     3 CoM lateral velocity / v_d (negated for the left side)
///   4 own hip coronal angle          5 own hip sagittal angle        6 own knee angle  (scaled)
///   7 own foot's forward offset from the CoM / leg length
///   8 own foot's lateral offset from the CoM / leg length (negated for the left side)
///   9 own foot contact (-1 / +1)    10 opposite foot contact (-1 / +1)
/// With a clock (issue 13; nb_controller_state_set_clock), two inputs more (a 13-input genome):
///  11 sin(phi)   12 cos(phi),   phi = 2 pi (f t mod 1) for the right side, phi + pi for the left,
/// t = ticks since the reset x the control period: a rhythm at the stride frequency f that both
/// networks share half a period apart, as the two legs of a walk are (a central pattern generator's
/// output, which a 0.07 s discrete network cannot easily make itself: its natural rhythm is the
/// period-2, 7 Hz flip).
/// With the vestibular sense (issue 13; trial.vestibular), three inputs more after those (a 14-input
/// genome, 16 with the clock): the waist's orientation, rad (nb_biped_sensors.waist_angles),
///  roll (leaning toward +y; negated for the left side), pitch (leaning forward), yaw (heading from
///  the walking direction +x, counter-clockwise; negated for the left side),
/// the sense of the trunk's tilt and heading that the inner ear and the eyes give a walker and that
/// the paper's inputs leave out (they tell a leaning waist from an upright one only through the
/// waist's height and the feet's offsets).
/// With gated inputs (issue 13, session 17; trial.gated_inputs; needs the clock), after all of those:
/// the clock's half g = +1 while the side's own phase is in [0, 1/2) (its leg's stance half: a strike
/// restarts its phase at 0), -1 otherwise (the left's g is the right's negated), then g times each
/// continuous input in order (inputs 0-8, the clock's sin and cos, and with the vestibular sense the
/// roll, pitch and yaw): 12 inputs more (a 25-input genome), 15 with the vestibular sense (31). A gain
/// that differs between stance and swing is a product of two inputs, which a network of sigmoid
/// neurons without hidden ones cannot form; given these, one holds a scripted walk that survives
/// motor noise (data/runs/noise-s16, section 4).
/// Network outputs (NB_CONTROLLER_NUM_OUTPUTS = 4): hip coronal, hip sagittal, knee, spine transverse.
/// With the ankles (issue 13; trial.ankle_outputs), two outputs more (a 6-output genome): 4 the own
/// ankle's sagittal, 5 its coronal target, offsets on the ankle's set-point (nb_biped_set_ankle_targets),
/// read after each step with nb_controller_ankle_targets: the paper's ankles are held, so no network
/// could shift its weight over the stance foot as a person's ankle strategy does (a scripted
/// controller on this body stays up 60 s with ankle feedback, and falls within 3-7 s without:
/// data/runs/scripted-s13).
#ifndef NEATBIPED_CONTROLLER_H
#define NEATBIPED_CONTROLLER_H

#include "neatbiped/common.h"
#include "neatbiped/neat.h"
#include "neatbiped/net.h"
#include "neatbiped/biped.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NB_CONTROLLER_NUM_INPUTS 11
#define NB_CONTROLLER_NUM_OUTPUTS 4
/// Outputs a genome with the ankles has on top of NB_CONTROLLER_NUM_OUTPUTS (ankle sagittal and coronal).
#define NB_CONTROLLER_NUM_ANKLE_OUTPUTS 2
/// The most network outputs a controller genome has (with the ankles).
#define NB_CONTROLLER_MAX_OUTPUTS (NB_CONTROLLER_NUM_OUTPUTS + NB_CONTROLLER_NUM_ANKLE_OUTPUTS)
/// Inputs a genome with the clock has on top of NB_CONTROLLER_NUM_INPUTS (sin and cos of the phase).
#define NB_CONTROLLER_NUM_CLOCK_INPUTS 2
/// Inputs a genome with the vestibular sense has on top of the others (waist roll, pitch, yaw).
#define NB_CONTROLLER_NUM_VESTIBULAR_INPUTS 3
/// Gated inputs a genome with gated inputs has on top of the others (the gate, then the gated copies of the
/// 9 continuous inputs and the clock's 2), without the vestibular sense; 3 more with it.
#define NB_CONTROLLER_NUM_GATED_INPUTS 12
/// The most network inputs a controller genome without gated inputs has (with the clock and the vestibular sense).
#define NB_CONTROLLER_MAX_INPUTS (NB_CONTROLLER_NUM_INPUTS + NB_CONTROLLER_NUM_CLOCK_INPUTS + NB_CONTROLLER_NUM_VESTIBULAR_INPUTS)
/// The most network inputs a controller genome has (with the clock, the vestibular sense and gated inputs: 31).
#define NB_CONTROLLER_MAX_INPUTS_GATED (2 * NB_CONTROLLER_MAX_INPUTS - 1)

/// Body constants that scale the sensors (from nb_controller_scales_for, or the host's own robot).
typedef struct nb_controller_scales {
    double waist_height;  ///< standing waist CoM height, m (> 0)
    double speed;         ///< v_d = sqrt(g * leg_length / 4), m/s (> 0)
    double length;        ///< leg length, m (> 0)
} nb_controller_scales;

/// Scales for a morphology: standing waist height, v_d and leg length of the simulated body.
/// Reads the embedded anthropometric tables, so it allocates (temporarily, freed on return), as
/// every nb_morph_* call does: call it while loading, before the control loop.
NB_API nb_status nb_controller_scales_for(const nb_morph *m, nb_controller_scales *out, char *msg, size_t msg_size);

/// A compiled controller (immutable: one may serve many states and threads).
typedef struct nb_controller nb_controller;
/// The run-time state of one controller (both networks' activations and the scales). It holds
/// pointers into its own memory: it cannot be copied or moved with memcpy; make a second one with
/// nb_controller_state_init instead.
typedef struct nb_controller_state nb_controller_state;

/// Compiles a genome (11 inputs, 13 with the clock, 14 with the vestibular sense, 16 with both, 25 or 31 with gated inputs; 4 outputs, 6 with the ankles) into a controller, allocating its memory (see
/// nb_controller_create_into for none); the control loop itself never allocates. Caller owns *out.
NB_API nb_status nb_controller_create(const nb_genome *g, nb_controller **out, char *msg, size_t msg_size);
/// Bytes nb_controller_create_into needs for g (any alignment of the memory). Does not allocate.
NB_API nb_status nb_controller_compiled_size(const nb_genome *g, size_t *bytes, char *msg, size_t msg_size);
/// Compiles g into caller memory (at least nb_controller_compiled_size bytes, any alignment),
/// never allocating: with nb_controller_state_init, a host needs no heap at all. *out points into
/// mem and lives as long as mem; nb_controller_destroy on it is a no-op (call it, if at all,
/// before mem is reused). The controller holds pointers into mem: it cannot be copied or moved.
/// NB_ERR_BUFFER (msg gives the size needed) if size is too small.
NB_API nb_status nb_controller_create_into(const nb_genome *g, void *mem, size_t size, nb_controller **out,
                                           char *msg, size_t msg_size);
/// NULL-safe. Frees a controller from nb_controller_create; no-op for one from nb_controller_create_into.
NB_API void nb_controller_destroy(nb_controller *c);
/// Network inputs of c's genome: 11 (NB_CONTROLLER_NUM_INPUTS), 13 with the clock, 14 with the
/// vestibular sense, 16 with both, 25 or 31 with gated inputs (0 for NULL).
NB_API int nb_controller_num_inputs(const nb_controller *c);
/// The network inputs of a controller genome with (1) or without (0) the clock and the vestibular
/// sense: 11, 13, 14 or 16; -1 if either flag is other than 0 or 1.
NB_API int nb_controller_inputs_for(int clock, int vestibular);
/// The other way: which of the clock and the vestibular sense a genome of num_inputs inputs has
/// (either output may be NULL). NB_ERR_INVALID_ARG (outputs untouched) for a count other than 11,
/// 13, 14 or 16.
NB_API nb_status nb_controller_inputs_layout(int num_inputs, int *clock, int *vestibular, char *msg, size_t msg_size);
/// As nb_controller_inputs_for, with (1) or without (0) gated inputs: 11, 13, 14, 16; gated (with the clock
/// only) 25 or 31; -1 for a flag other than 0 or 1, or gated without the clock.
NB_API int nb_controller_inputs_for_gated(int clock, int vestibular, int gated);
/// As nb_controller_inputs_layout, also saying whether the genome has gated inputs (any output may be NULL);
/// nb_controller_inputs_layout itself refuses the gated counts (25, 31), naming this function.
NB_API nb_status nb_controller_inputs_layout_gated(int num_inputs, int *clock, int *vestibular, int *gated, char *msg,
                                                   size_t msg_size);
/// Network outputs of c's genome: 4 (NB_CONTROLLER_NUM_OUTPUTS), 6 with the ankles (0 for NULL).
NB_API int nb_controller_num_outputs(const nb_controller *c);
/// The network outputs of a controller genome with (1) or without (0) the ankles: 4 or 6; -1 for another flag.
NB_API int nb_controller_outputs_for(int ankles);
/// Borrowed: the network both sides share (valid while c lives).
NB_API const nb_net *nb_controller_net(const nb_controller *c);
/// Bytes the host must supply for one run-time state (aligned for double).
NB_API size_t nb_controller_state_size(const nb_controller *c);
/// Places a state in host memory; no allocation. The state borrows c (keep c alive).
NB_API nb_status nb_controller_state_init(const nb_controller *c, const nb_controller_scales *scales,
                                          void *mem, size_t mem_size, nb_controller_state **out,
                                          char *msg, size_t msg_size);
/// Both networks back to zero activations, the output filter back to the standing pose, the clock
/// back to tick 0. NULL-safe.
NB_API void nb_controller_state_reset(nb_controller_state *st);
/// The output filter: a first-order low-pass on each of the 7 targets, updated once per step,
///   y <- y + alpha * (target - y),   alpha = 1 - exp(-period_s / tau_s),
/// starting from the standing pose (every controlled joint at 0 rad: outputs 0.5, 0.1 + 0.8/3,
/// 0.5, 0.1, ...). tau_s = 0 turns it off (the default: the targets are the networks' outputs, the
/// paper). A muscle-like activation between the networks and the servos: with tau_s 0.1 and the
/// paper's 0.07 s period (alpha 0.50), a target flipping every tick (7.1 Hz) keeps a third of its
/// swing, a 1 Hz stride pattern 0.85 of it. Resets the filter to the pose; no allocation.
/// NB_ERR_INVALID_ARG (state unchanged) for tau_s outside [0, 10] or period_s outside (0, 1].
NB_API nb_status nb_controller_state_set_filter(nb_controller_state *st, double tau_s, double period_s,
                                                char *msg, size_t msg_size);
/// The filter coefficient alpha of nb_controller_state_set_filter (1 when tau_s = 0), as the C
/// export writes it. Same checks and errors.
NB_API nb_status nb_controller_filter_alpha(double tau_s, double period_s, double *alpha, char *msg, size_t msg_size);
/// The clock of a 13- or 16-input controller (see the inputs above): stride frequency hz (cycles per s) at
/// a control period of period_s; the phase at tick k (from 0 after a reset) is
///   phi = 2 pi fmod(k * hz * period_s, 1)   (right side; the left side's inputs are the negatives).
/// Resets the tick count (the activations and the filter are left as they are); no allocation.
/// hz = 0 holds phi at 0 (inputs 0 and 1). NB_ERR_INVALID_ARG (state unchanged) for hz outside
/// [0, 10], period_s outside (0, 1], or hz > 0 on a controller without clock inputs (11 or 14 inputs).
NB_API nb_status nb_controller_state_set_clock(nb_controller_state *st, double hz, double period_s,
                                               char *msg, size_t msg_size);
/// Phase resetting (issue 13; Aoi & Tsuchiya 2005): with on = 1 a foot strike (its contact sensor
/// turning from +1 to -1 since the last step) restarts the clock: the right foot's at phase 0, the
/// left foot's at half a cycle (the right's wins when both strike in one tick), so the body's own
/// steps set the rhythm. Applied in nb_controller_step before the phase is read; a reset restores the
/// standing pose's contacts (both feet down). 0 (the default): the clock runs free. NB_ERR_INVALID_ARG
/// (state unchanged) for on other than 0 or 1, or on = 1 on a controller without clock inputs.
NB_API nb_status nb_controller_state_set_clock_reset(nb_controller_state *st, int on, char *msg, size_t msg_size);
/// One control tick: sensors in, 7 joint targets in [0, 1] out (nb_ctrl order). Refuses non-finite
/// sensors with NB_ERR_INVALID_ARG (state unchanged). No allocation, no I/O, reentrant.
NB_API nb_status nb_controller_step(nb_controller_state *st, const nb_biped_sensors *sensors,
                                    double targets01[NB_CTRL_COUNT], char *msg, size_t msg_size);
/// The ankle targets of the last nb_controller_step, [0, 1], in nb_biped_set_ankle_targets's order (right
/// sagittal, right coronal, left sagittal, left coronal): each side's outputs 4 and 5, through the output
/// filter as the other targets (starting at 0.5, no offset). 0.5 each for a controller without the
/// ankles, or after a reset before the next step. No allocation.
NB_API nb_status nb_controller_ankle_targets(const nb_controller_state *st, double out01[NB_BIPED_ANKLE_TARGETS],
                                             char *msg, size_t msg_size);
/// The 11 network inputs the given side (0 right, 1 left) would see for these sensors.
/// NB_ERR_INVALID_ARG (inputs untouched) for a NULL argument or a side other than 0 or 1.
NB_API nb_status nb_controller_inputs(const nb_controller_scales *scales, const nb_biped_sensors *s, int side,
                                      double inputs[NB_CONTROLLER_NUM_INPUTS], char *msg, size_t msg_size);

#ifdef __cplusplus
}
#endif
#endif
