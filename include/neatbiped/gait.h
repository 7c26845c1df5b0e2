/// @file gait.h
/// Gait metrics of a replay: what a biomechanist reads off a walk (cadence, strides, knee flexion,
/// foot clearance, double support, the cost of transport) and the marks of a vibration (period-2
/// reversals of the targets, a foot's travel made on the ground). A nb_gait records one sample per
/// control tick of a running biped (nb_gait_add, after the tick's physics steps) into memory sized
/// when it is created, so recording allocates nothing; nb_gait_metrics_get computes the figures.
///
/// Definitions (samples k = 0 .. n-1, one per control tick; side 0 right, 1 left):
///   strike: a foot in contact at sample k that was not at k-1 (a foot counts as in contact before
///     sample 0, so the settling of a new biped is not a strike).
///   stride: the samples from one strike of a foot to its next; its time and the foot's forward
///     (x) travel over it are the stride time and length; its peak knee flexion is the largest knee
///     angle of that leg in it. Medians over the strides of both feet (stride time, length), per knee
///     (knee_peak_rad); NaN when a foot made fewer than two strikes.
///   foot lift: the 90th percentile over the samples of the foot's CoM height above its height at
///     sample 0. Air fraction: the share of samples the foot is off the ground.
///   ground travel: of the foot's summed |forward displacement| between samples, the share made
///     between two samples that both have it on the ground (sliding, shuffling); NaN if it never moved.
///   double support: the share of samples with both feet on the ground.
///   period-2 reversal of target i at sample k: |u_k - u_(k-1)| > 0.3 (of the [0, 1] output range) and
///     the next change u_(k+1) - u_k has the opposite sign; the rate is the count over n.
///   heading: the waist's yaw at the last sample less its yaw at the first (+ = turned left).
///   cost of transport: the joints' mechanical work between the first and last sample
///     (nb_biped_work) / (total mass x 9.81 x the CoM's forward travel); NaN when that travel <= 0.
///     Human walking: ~0.05 mechanical (~0.2-0.3 metabolic).
#ifndef NEATBIPED_GAIT_H
#define NEATBIPED_GAIT_H

#include "neatbiped/common.h"
#include "neatbiped/biped.h"

#ifdef __cplusplus
extern "C" {
#endif

/// The figures of nb_gait_metrics_get. Plain data; NaN where a figure is undefined (see above).
typedef struct nb_gait_metrics {
    int    samples;                       ///< samples recorded
    double duration_s;                    ///< time from the first sample to the last, s
    double distance_m;                    ///< forward (x) travel of the CoM, m
    double speed_m_s;                     ///< distance_m / duration_s, m/s
    double lateral_drift_m;               ///< sideways (y) travel of the CoM, m
    double heading_rad;                   ///< change of the waist's yaw, rad (+ = left)
    int    strikes[2];                    ///< foot strikes, right and left
    double cadence_per_min;               ///< strikes of both feet per minute (people: 100-120)
    double stride_time_s;                 ///< median stride time, s
    double stride_length_m;               ///< median stride length, m
    double knee_peak_rad[2];              ///< median per-stride peak knee flexion, right and left, rad
    double foot_lift_m[2];                ///< 90th-percentile foot height above its start, m
    double air_fraction[2];               ///< share of samples the foot is off the ground
    double ground_travel[2];              ///< share of the foot's forward travel made on the ground
    double double_support;                ///< share of samples with both feet down
    double reversal_rate[NB_CTRL_COUNT];  ///< period-2 reversals per sample, per target (nb_ctrl order)
    double reversal_rate_max;             ///< the largest of reversal_rate
    double work_j;                        ///< joints' mechanical work over the samples, J
    double cost_of_transport;             ///< work_j / (m g distance_m), dimensionless
    int    ankles;                        ///< 1: ankle targets were recorded (nb_gait_add_ankles)
    /// Period-2 reversals per sample of the ankle targets (nb_biped_set_ankle_targets's order), NaN
    /// without them; with them reversal_rate_max is the largest of these too.
    double ankle_reversal_rate[NB_BIPED_ANKLE_TARGETS];
} nb_gait_metrics;

/// A gait recorder (opaque).
typedef struct nb_gait nb_gait;

/// A recorder for up to capacity samples (1 .. 10,000,000; 60 s at 0.07 s is 858), its memory
/// allocated here. Caller owns *out (nb_gait_destroy).
NB_API nb_status nb_gait_create(int capacity, nb_gait **out, char *msg, size_t msg_size);
/// NULL-safe.
NB_API void nb_gait_destroy(nb_gait *g);
/// Forgets every sample (keeps the memory).
NB_API void nb_gait_clear(nb_gait *g);
/// One sample of b now (call it once per control tick) with the targets in force (7 values in
/// [0, 1], nb_ctrl order). No allocation. NB_ERR_BUFFER once capacity samples are recorded (the
/// sample is dropped), NB_ERR_INVALID_ARG for a NULL argument, a non-finite target, or a biped of
/// another body than the earlier samples'.
NB_API nb_status nb_gait_add(nb_gait *g, const nb_biped *b, const double targets01[NB_CTRL_COUNT], char *msg, size_t msg_size);
/// The ankle targets in force at the last sample (a controller with the ankles, trial.ankle_outputs: 4
/// values in [0, 1], nb_biped_set_ankle_targets's order); call it after its nb_gait_add. Samples without
/// it count as 0.5 (no offset). NB_ERR_STATE when the last nb_gait_add did not record a sample (or none was
/// called), NB_ERR_INVALID_ARG for a NULL
/// argument or a non-finite value (nothing recorded). No allocation.
NB_API nb_status nb_gait_add_ankles(nb_gait *g, const double ankle01[NB_BIPED_ANKLE_TARGETS], char *msg, size_t msg_size);
/// Samples recorded so far.
NB_API int nb_gait_samples(const nb_gait *g);
/// The metrics of the samples so far (at least 3 needed: NB_ERR_STATE otherwise). No allocation.
NB_API nb_status nb_gait_metrics_get(const nb_gait *g, nb_gait_metrics *out, char *msg, size_t msg_size);

/// The metrics as one JSON object (the field names of nb_gait_metrics; pairs as [right, left],
/// reversal_rate as an object keyed by target name, the ankles' too when recorded; 4 significant digits; null where NaN), as
/// `replay --json` prints it under "gait". Caller frees *json with nb_free.
NB_API nb_status nb_gait_metrics_to_json(const nb_gait_metrics *m, char **json, char *msg, size_t msg_size);

#ifdef __cplusplus
}
#endif
#endif
