/// @file biped.h
/// The paper's simulated biped (§II, Tables I and II) on Bullet, behind a plain C ABI: no Bullet
/// type here, and no C++ exception crosses these functions.
///
/// World frame: x forward (the walking direction), y to the robot's left, z up; metres, kg, s, rad.
/// Per-side joint angles are mirrored so that one value means the same anatomical motion on
/// both sides (e.g. hip coronal > 0 is abduction on either side).
#ifndef NEATBIPED_BIPED_H
#define NEATBIPED_BIPED_H

#include "neatbiped/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Which of the anthropometric tables (female or male) a body is drawn from.
typedef enum nb_sex { NB_SEX_FEMALE = 0, NB_SEX_MALE = 1 } nb_sex;

/// A body: sex plus stature, body mass and bi-iliac breadth. Plain data.
typedef struct nb_morph {
    char   name[64];    ///< e.g. "female-p50", or "custom"
    nb_sex sex;         ///< the tables it was drawn from
    double height_m;    ///< stature
    double mass_kg;     ///< total body mass
    double breadth_m;   ///< bi-iliac (bicristal) breadth
} nb_morph;

/// Named morphology from the tables compiled into the library (data/morphology/):
/// "female-p50", "male-p95" (all three measures at one percentile), or
/// "male-h5-w95-b95" (height, weight, breadth percentiles; 5 <= p <= 95). A percentile is a plain
/// decimal written as nb_morph_from_percentiles names it ("p12.5", not "p12.50" or "p05"), so that
/// one body has one name. Reads the embedded tables: allocates temporarily, as every nb_morph_*
/// and nb_body_spec_from_morph call does. *out is untouched on error.
NB_API nb_status nb_morph_from_name(const char *name, nb_morph *out, char *msg, size_t msg_size);
/// Raw measures; refuses non-finite, non-positive or implausible values (outside ~0.5x..2x the tables).
NB_API nb_status nb_morph_from_measures(nb_sex sex, double height_m, double mass_kg, double breadth_m,
                                        nb_morph *out, char *msg, size_t msg_size);
/// Sex plus height, weight and breadth percentiles, each in [5, 95] (normal-quantile interpolation
/// of the P5 / P50 / P95 tables, see data/morphology/anthropometry.json); out->name is set.
NB_API nb_status nb_morph_from_percentiles(nb_sex sex, double p_height, double p_weight, double p_breadth,
                                           nb_morph *out, char *msg, size_t msg_size);

/// Segments.
typedef enum nb_segment {
    NB_SEG_TRUNK = 0, NB_SEG_WAIST,
    NB_SEG_THIGH_R, NB_SEG_SHANK_R, NB_SEG_FOOT_R,
    NB_SEG_THIGH_L, NB_SEG_SHANK_L, NB_SEG_FOOT_L,
    NB_SEG_COUNT
} nb_segment;

/// The 15 degrees of freedom (Table I less the two locked hip transverse axes).
typedef enum nb_dof {
    NB_DOF_SPINE_TRANSVERSE = 0, NB_DOF_SPINE_CORONAL, NB_DOF_SPINE_SAGITTAL,
    NB_DOF_HIP_R_CORONAL, NB_DOF_HIP_R_SAGITTAL, NB_DOF_KNEE_R,
    NB_DOF_ANKLE_R_TRANSVERSE, NB_DOF_ANKLE_R_CORONAL, NB_DOF_ANKLE_R_SAGITTAL,
    NB_DOF_HIP_L_CORONAL, NB_DOF_HIP_L_SAGITTAL, NB_DOF_KNEE_L,
    NB_DOF_ANKLE_L_TRANSVERSE, NB_DOF_ANKLE_L_CORONAL, NB_DOF_ANKLE_L_SAGITTAL,
    NB_DOF_COUNT
} nb_dof;

/// The 7 controlled joints, in the order of nb_biped_set_targets.
typedef enum nb_ctrl {
    NB_CTRL_SPINE_TRANSVERSE = 0,
    NB_CTRL_HIP_R_CORONAL, NB_CTRL_HIP_R_SAGITTAL, NB_CTRL_KNEE_R,
    NB_CTRL_HIP_L_CORONAL, NB_CTRL_HIP_L_SAGITTAL, NB_CTRL_KNEE_L,
    NB_CTRL_COUNT
} nb_ctrl;

/// Sizes, masses, inertias, ranges and torque limits derived from a morphology.
typedef struct nb_body_spec {
    double seg_size[NB_SEG_COUNT][3];     ///< box extents x (depth), y (width), z (length), m
    double seg_mass[NB_SEG_COUNT];        ///< kg
    double seg_inertia[NB_SEG_COUNT][3];  ///< principal moments about the segment's CoM, kg m^2
    double dof_range[NB_DOF_COUNT][2];    ///< [min, max], rad (Table I, per-side mirrored)
    double dof_torque[NB_DOF_COUNT];      ///< torque limit, N m
    double total_mass;                    ///< kg (sum of seg_mass: Table II shares sum to 0.998)
    double leg_length;                    ///< hip joint to sole, m
    double hip_offset;                    ///< |y| of each hip joint centre from the mid-plane, m
    double ankle_offset;                  ///< x of the ankle axis behind the foot box's centre, m
    double stature;                       ///< sum of the segment lengths (Table II shares sum to 0.999), m
} nb_body_spec;
/// Derives the body from a morphology and the tables in data/morphology/anthropometry.json.
NB_API nb_status nb_body_spec_from_morph(const nb_morph *m, nb_body_spec *out, char *msg, size_t msg_size);

/// Simulation settings. nb_biped_config_default fills in the library's tuned values.
typedef struct nb_biped_config {
    double dt;                 ///< physics step, s
    int    solver_iterations;  ///< sequential-impulse solver iterations per step (1..1000)
    double friction;           ///< foot-ground friction coefficient
    double pd_gain;            ///< joint servo gain (see lib/biped for its exact meaning)
    double harness_lateral;    ///< harness stiffnesses at h_s = 1 (see lib/biped)
    double harness_vertical;   ///< vertical spring, 1/s^2 (see apply_harness in lib/biped/biped.cpp)
    double harness_torsional;  ///< torsional spring, dimensionless (k = harness_torsional * M g l)
    double harness_weight_support; ///< most of the body weight the vertical support carries at h_s = 1 (fraction)
    double torque_scale;       ///< multiplies every joint torque limit (1 = the body's; 0 = limp, motors off)
    double linear_damping;     ///< Bullet rigid-body damping (fraction of velocity lost per second)
    double angular_damping;    ///< the same for angular velocity
    double max_servo_speed;    ///< servo target-velocity clamp, rad/s
    double limit_erp;          ///< joint-limit error reduction per step, (0, 1] (Bullet's stop ERP)
    /// Error reduction per step of the joints' locked axes (the pivots held together, the hips'
    /// locked transverse axes), (0, 1]. 0.2 is Bullet's own value and what every file written
    /// before this field ran with.
    double joint_erp;
    /// 1: Bullet's split-impulse position correction for contacts (its default, and the value of
    /// every file written before this field); 0: the contacts' position error folded into the velocity
    /// solve (Baumgarte), as the joints are.
    int    split_impulse;
    /// Share of the last step's impulses that the solver starts from (Bullet's warm-starting factor,
    /// [0, 1]); 0.85 is Bullet's value and what every file written before this field ran with.
    double warmstart;
    /// 1: the feet's contact with the ground gets its full set of points (up to 4 corners) in the
    /// step it starts (Bullet's plane-convex multipoint perturbation, 3 iterations); 0: one new point
    /// per step, the manifold filling up over the next steps (Bullet's default, and every file written
    /// before this field). With 0 a foot landing on an edge sinks up to ~1 cm at v2's 7 ms step.
    int    contact_multipoint;
    /// A compliant ankle (issue 13): > 0 makes each ankle's sagittal axis a spring-damper about the
    /// standing pose instead of the held servo, with this stiffness in N m/rad per kg of body mass
    /// (human ankle quasi-stiffness in stance is ~4-7 N m/rad/kg). 0 (the default, and every file
    /// written before this field): held by the servo like the other uncontrolled axes. The ankle's
    /// range still stops it.
    double ankle_stiffness;
    /// The compliant ankle's damping, N m s/rad per kg of body mass (used when ankle_stiffness > 0).
    double ankle_damping;
    /// 1: the held ankles' sagittal set-point follows the leg so that the sole stays parallel to the
    /// waist, dorsiflexion = knee flexion - hip flexion (clipped to the ankle's range), as in a
    /// parallel-linkage (pantograph) leg: a knee bent in stance then no longer tips the foot onto its
    /// heel or toe, and a knee bent in swing lifts the foot level. 0 (the default, the paper's held
    /// ankle, and every file written before this field): the set-point is the standing pose, 0 rad.
    /// 2: the coronal set-point too, eversion = -hip abduction, so that a leg placed out to the side
    /// (the hip's coronal target, a walker's lateral balance) puts its sole down flat rather than on
    /// its edge. Not with ankle_stiffness > 0 (refused).
    int    ankle_parallel;
    /// Scale of the harness's forward force h_s m (v_d - v_CoM,x) (the paper's tow): 1 (the default,
    /// the paper, and every file written before this field); 0 = support without a tow, so that a
    /// harnessed body's distance is its own (issue 13: with the tow the best harnessed trials are
    /// towed at v_d and score v_d x the trial's length whatever their legs do).
    double harness_forward;
    /// Scale of the restoring (spring) part of the harness's lateral and torsional supports: 1 (the
    /// default, the paper's springs, and every file written before this field); 0 = dampers only
    /// (issue 13). A spring makes an unstable gait stable, and the gait falls once it fades (every
    /// run so far collapsed at h_s 0.15-0.3); a damper only slows a fall (an inverted pendulum with
    /// any damping still falls), so the controller must balance from the first generation, with
    /// more time to react while the support is strong. The vertical support is unchanged.
    double harness_restoring;
    /// Half-range of the hips' sagittal joints, rad: [-r, r] (issue 13, session 8). pi/16 (11.25 deg, the
    /// default, the paper's Table I, and every file written before this field). A person's hip moves
    /// from ~10-20 deg of extension to ~30 deg of flexion in a walk (Winter 2009); at +-11.25 deg the
    /// step is at most ~0.33 m for the median woman, and the session-8 champions' hips run into both
    /// limits every stride: a body that speeds up cannot step out far enough to catch itself. The
    /// controller's output still maps its central 0.8 onto the range, so a wider range also widens
    /// what an output means. [pi/32, pi/2].
    double hip_sagittal_range;
    /// The frame of the ground-plane sensors (foot_offset, com_vel of nb_biped_sensors): 0 (the
    /// default, and every file written before this field) the world's x (the walking direction) and
    /// y; 1 the waist's heading, x along its forward axis projected on the ground, y to its left
    /// (issue 13): what a body-mounted sense reports, so the same lateral drift reads the same
    /// whichever way the body has turned. Physics unchanged.
    int    sensor_frame;
    /// Torsional ("spinning") friction of the soles, m (issue 13, session 9): Bullet's spinning friction s
    /// of the feet. Each contact point of a foot resists twisting about the ground's normal with an
    /// impulse per step up to s mu min(its normal impulse, 1 N s): at a walking foot's loads (above
    /// ~1 N s / dt = 143 N a point at v2's 7 ms step) that is a torque of s mu / dt a point (Bullet's
    /// cap, so it depends on dt): 0.12 m gives ~17 N m at 7 ms, a heel pad's (2/3) mu N a for N = 600 N,
    /// a = 4.3 cm. 0 (the default, and every file written before this field): none. A rigid box on
    /// Bullet's plane touches at 1-2 points for most of a step (measured: 45-61 % of the contact time of
    /// the session-8 champions on one corner, 26-38 % on one edge, 4-7 % flat), and a single point has
    /// no torsional friction at all, so a stance foot pivots freely about its corner; a real sole
    /// touches over a patch, which resists twisting. Bullet applies it only with rolling friction, so the
    /// feet then also get a rolling friction of 1e-9 m (nil). [0, 0.2].
    double foot_spinning_friction;
    /// The hips' coronal (ab/adduction) range as a multiple of Table I's [-3.75, +7.5] deg (issue 13,
    /// session 10): 1 (the default, and every file written before this field) is Table I's. Lateral
    /// balance in walking comes mostly from where the swing foot lands (Hof 2008's extrapolated centre
    /// of mass; Bauby & Kuo 2000), and at +7.5 deg of abduction the median woman's foot steps out at
    /// most ~11 cm: sp's champions fall sideways as well as forward. A person's hip abducts ~30-45 deg
    /// (range of motion), ~8 deg in a walk. The controller's output maps its central 0.8 onto the
    /// range, as for the sagittal hips. [1, 4].
    double hip_coronal_scale;
    /// The knees' actuation (issue 13, session 12). 0 (the default, and every file written before this
    /// field): the servo, like every controlled axis. 1: a passive knee, as in a passive-dynamic walker
    /// (McGeer 1990) and Reil & Massey's evolved 3D walkers: no motor, only viscous damping knee_damping
    /// and the range's stop at full extension (the knee cap); the knees' outputs are ignored, and a
    /// swing leg's knee bends by the thigh's swing and straightens against the stop before the foot
    /// lands. 2: semi-active, as in a microprocessor prosthetic knee: the damping is knee_damping times
    /// the knee's output over its range, t = clamp((out - 0.1) / 0.8, 0, 1) (the same map as a
    /// target), so that the network stiffens a stance knee and frees a swing one but never drives it.
    /// Neither can straighten a knee that has bent: a stance leg that folds stays folded. 3: an extensor
    /// knee, like a leg whose knee muscle is the quadriceps alone: the knee's output is a target as with
    /// the servo, but the actuator only straightens, with the joint's torque limit x min(1, (angle -
    /// target) / 0.2 rad) while the knee is bent past its target and no torque otherwise; it never
    /// bends the knee. A low target holds a stance knee straight; a high one frees the swing knee to
    /// bend as the shank lags the thigh (in swing a person's knee flexes mostly passively), and
    /// knee_damping damps it. The damping is applied implicitly (Bullet's motor aiming at zero relative
    /// velocity, its impulse capped at damping x |relative velocity| x dt): it never reverses the
    /// motion, so it is stable at any value and step. [0, 3].
    int    knee_mode;
    /// The knees' damping with knee_mode 1-3, N m s/rad per kg of body mass (a person's knee in swing:
    /// ~0.01-0.05; 1 all but locks a loaded knee). Unused with knee_mode 0. [0, 10].
    double knee_damping;
    /// The share of the ankle's half-range that nb_biped_set_ankle_targets' offsets span (issue 13,
    /// session 15): an output's central 0.8 maps onto +- ankle_offset_range x h, h the half-width of the
    /// axis's range (Table I: pi/4 sagittal, pi/12 coronal). 1 (the default, and every file written
    /// before this field): the whole half-range. A balancing ankle moves by tenths of a radian (the
    /// scripted walker of data/runs/scripted-s13 keeps 90 % of its offsets within 0.3-0.5 of the
    /// half-range; on gains searched at 1 it falls at 13.9 s instead of 29.5 s when they are clipped to
    /// 0.5 of it, within 2 s at 0.25), so at 1 a new random link can move a gait's ankle by up to 0.8
    /// rad; 0.5 gives +-0.39 rad sagittal, +-0.13 coronal.
    /// Unused until nb_biped_set_ankle_targets is called. (0, 1].
    double ankle_offset_range;
} nb_biped_config;
/// Fills cfg with the library's defaults, physics v2: dt = 0.007 s (a 0.07 s control period is 10
/// steps), 8 solver iterations, joint_erp 0.8 (see lib/biped/biped.cpp and bench/README.md).
NB_API void nb_biped_config_default(nb_biped_config *cfg);
/// The physics before v2 (dt = 0.07/17 s, 10 iterations, joint_erp 0.2, split impulse, warm start
/// 0.85), every other field as nb_biped_config_default: what files that do not name the v2 fields
/// (joint_erp, split_impulse, warmstart) ran with. Kept so that they replay and resume bit for bit.
NB_API void nb_biped_config_default_v1(nb_biped_config *cfg);
/// Checks every field (what nb_biped_create checks); the message names the field and its value.
NB_API nb_status nb_biped_config_validate(const nb_biped_config *cfg, char *msg, size_t msg_size);

/// A simulated biped in its own Bullet world (opaque).
typedef struct nb_biped nb_biped;

/// Builds a fresh world with the biped standing on flat ground, feet together, at time 0.
/// Caller owns *out; cfg NULL = nb_biped_config_default. A biped is not thread-safe: one thread at a
/// time may call its functions. Distinct bipeds may be used on distinct threads at once.
NB_API nb_status nb_biped_create(const nb_morph *m, const nb_biped_config *cfg, nb_biped **out,
                                 char *msg, size_t msg_size);
/// NULL-safe.
NB_API void nb_biped_destroy(nb_biped *b);

/// Controller outputs in [0, 1] for the 7 controlled joints (nb_ctrl order): the central 0.8
/// maps linearly onto the joint's range, the outer 0.1 at each end clamps. NaN is refused.
NB_API nb_status nb_biped_set_targets(nb_biped *b, const double out01[NB_CTRL_COUNT], char *msg, size_t msg_size);
/// Targets a controller gives the ankles (nb_biped_set_ankle_targets): right sagittal, right coronal,
/// left sagittal, left coronal.
#define NB_BIPED_ANKLE_TARGETS 4
/// The ankles under the controller (issue 13; trial.ankle_outputs): out01 in [0, 1] for the ankles'
/// sagittal and coronal axes, in the order right sagittal, right coronal, left sagittal, left coronal
/// (per-side mirrored, as nb_dof). Each is an offset on the axis's set-point: its central 0.8 maps
/// linearly onto [-s h, s h], h the half-width of the axis's range (Table I: pi/4 sagittal, pi/12 coronal)
/// and s the config's ankle_offset_range (1 by default),
/// the outer 0.1 at each end clamps, 0.5 is no offset; the set-point is the one the axis has without
/// it (the standing pose or nb_biped_set_dof_target's, or the parallel linkage's with ankle_parallel,
/// recomputed at every step) plus the offset, clipped to the range. Until the first call the ankles are
/// exactly as before (no offset). Ignored on a spring ankle's sagittal axis (ankle_stiffness > 0). NaN
/// is refused (nothing changed).
NB_API nb_status nb_biped_set_ankle_targets(nb_biped *b, const double out01[NB_BIPED_ANKLE_TARGETS], char *msg, size_t msg_size);
/// Sets one joint's servo target directly, rad in nb_dof's mirrored convention; clamped to its range.
/// Overrides the standing pose (or the controller's target, until the next nb_biped_set_targets).
NB_API nb_status nb_biped_set_dof_target(nb_biped *b, nb_dof d, double rad, char *msg, size_t msg_size);
/// The 15 servo targets now in force (nb_dof order), rad: nb_biped_set_targets' and nb_biped_set_dof_target's,
/// without the parallel linkage's set-points and the ankles' offsets (nb_biped_set_ankle_targets).
NB_API nb_status nb_biped_dof_targets(const nb_biped *b, double out[NB_DOF_COUNT], char *msg, size_t msg_size);
/// Harness strength h_s in [0, 1] (0 = off, the default): lateral, vertical and torsional support
/// plus the forward force h_s * m * (v_d - v_CoM,x), v_d = sqrt(g * leg_length / 4).
NB_API nb_status nb_biped_set_harness(nb_biped *b, double hs, char *msg, size_t msg_size);
/// A push: adds impulse_ns (N s, world frame x forward, y left, z up) to segment s's momentum at its
/// centre of mass now, before the next step (so the whole body's CoM velocity changes by
/// impulse / total_mass at once). Each component finite and |impulse| <= NB_BIPED_PUSH_MAX_NS.
/// The trial's seeded pushes (nb_trial_config.push_dv_mps) use it on the trunk.
NB_API nb_status nb_biped_push(nb_biped *b, nb_segment s, const double impulse_ns[3], char *msg, size_t msg_size);
#define NB_BIPED_PUSH_MAX_NS 1000.0
/// Advances one physics step of cfg.dt. Returns NB_ERR_UNSTABLE (with a message) when the
/// simulation diverged (NaN, runaway speeds, joints pulled apart or far outside their ranges);
/// after that (or NB_ERR_NOMEM / NB_ERR_INTERNAL from a step) every further step returns
/// NB_ERR_STATE, and the biped can only be read and destroyed. Allocates nothing once Bullet has sized its solver pools,
/// which it does during the first few steps of a new biped (about 40 small allocations in steps
/// 0-5); from the first control tick on (17 steps) no step allocates (tests/test_biped, test_embed).
NB_API nb_status nb_biped_step(nb_biped *b, char *msg, size_t msg_size);

/// The paper's sensors.
typedef struct nb_biped_sensors {
    double joint[NB_CTRL_COUNT];     ///< controlled joint angles scaled to [-1, 1] over their ranges
    double contact[2];               ///< [0] right, [1] left foot: -1 in contact, +1 not (see nb_biped_contacts)
    double foot_offset[2][2];        ///< [side][x, y]: foot CoM minus body CoM on the ground plane, m (sensor_frame)
    double waist_height;             ///< waist CoM height, m
    double com_vel[2];               ///< body CoM velocity on the ground plane (x, y), m/s (sensor_frame)
    /// The waist's orientation, rad, the same in either sensor_frame: [0] roll, its up axis leaning
    /// toward the heading frame's +y (left) as atan2(up . left, up . z); [1] pitch, leaning forward,
    /// atan2(up . heading, up . z); [2] yaw, the heading (its forward axis on the ground) from the
    /// world's +x, counter-clockwise, in (-pi, pi]. All 0 standing. Read by a controller with the
    /// vestibular inputs (nb_controller.h); a host filling the struct itself gives its IMU's values.
    double waist_angles[3];
} nb_biped_sensors;
/// The sensors after the last step (at t = 0: the standing pose). No allocation.
NB_API nb_status nb_biped_sensors_get(const nb_biped *b, nb_biped_sensors *out, char *msg, size_t msg_size);

NB_API double nb_biped_time(const nb_biped *b);          ///< simulated seconds since creation
NB_API double nb_biped_dt(const nb_biped *b);            ///< the physics step
/// The body this biped was built from (nb_body_spec_from_morph of its morphology).
NB_API nb_status nb_biped_spec(const nb_biped *b, nb_body_spec *out, char *msg, size_t msg_size);
/// All 15 joint angles (nb_dof order), rad, mirrored per side as described above.
NB_API nb_status nb_biped_joint_angles(const nb_biped *b, double out[NB_DOF_COUNT], char *msg, size_t msg_size);
/// World position of a segment's CoM and its orientation quaternion (x, y, z, w); either output
/// may be NULL when not wanted.
NB_API nb_status nb_biped_segment_pose(const nb_biped *b, nb_segment s, double pos[3], double quat[4], char *msg, size_t msg_size);
/// Body CoM position and velocity, world frame; either output may be NULL when not wanted.
NB_API nb_status nb_biped_com(const nb_biped *b, double pos[3], double vel[3], char *msg, size_t msg_size);
/// Foot contact as seen by the last step: out[0] right, out[1] left, 1 if touching the ground.
/// A new biped stands with its soles 1 mm above the ground (nothing starts interpenetrating) and
/// settles onto it in the first two physics steps: until then, at t = 0 and after step 1, both feet
/// read "not in contact". A trial's first control tick (t = 0) therefore sees both contacts at +1.
NB_API nb_status nb_biped_contacts(const nb_biped *b, int out[2], char *msg, size_t msg_size);
/// Every segment touching the ground after the last step: bit s (1u << nb_segment) set if segment
/// s does (the feet's bits are nb_biped_contacts). 0 before the first step, or if b is NULL.
NB_API unsigned nb_biped_ground_mask(const nb_biped *b);
/// Largest joint pivot gap (m) seen in the last step, a measure of joint separation.
NB_API double nb_biped_joint_gap(const nb_biped *b);
/// Mechanical work of the joints since creation, J: the sum over physics steps and the 7 joints of
/// |tau . (omega_B - omega_A)| dt, tau the joint's constraint torque about its pivot (servos, limits
/// and locked axes together), as the solver applied it. Its ratio to m g d is the mechanical cost
/// of transport (nb_gait_metrics). 0 if b is NULL.
NB_API double nb_biped_work(const nb_biped *b);
/// Static name of a DoF ("hip_r_coronal") or segment ("thigh_l"); "?" if out of range.
NB_API const char *nb_dof_name(nb_dof d);
NB_API const char *nb_segment_name(nb_segment s);  ///< see nb_dof_name
/// The DoF of a nb_dof_name name ("knee_r"); NB_ERR_NOT_FOUND (message listing the names) otherwise.
NB_API nb_status nb_dof_from_name(const char *name, nb_dof *out, char *msg, size_t msg_size);
/// The segment of a nb_segment_name name ("thigh_l"); NB_ERR_NOT_FOUND otherwise.
NB_API nb_status nb_segment_from_name(const char *name, nb_segment *out, char *msg, size_t msg_size);
/// "female", "male"; NULL for another value.
NB_API const char *nb_sex_name(nb_sex s);
/// The sex of a nb_sex_name name; NB_ERR_NOT_FOUND otherwise.
NB_API nb_status nb_sex_from_name(const char *name, nb_sex *out, char *msg, size_t msg_size);
/// Name of a controlled joint ("spine_transverse", "hip_r_coronal", "hip_r_sagittal", "knee_r",
/// "hip_l_coronal", "hip_l_sagittal", "knee_l"); NULL for another value.
NB_API const char *nb_ctrl_name(nb_ctrl c);
/// The controlled joint of a nb_ctrl_name name; NB_ERR_NOT_FOUND otherwise.
NB_API nb_status nb_ctrl_from_name(const char *name, nb_ctrl *out, char *msg, size_t msg_size);
/// Hash of the full dynamic state (positions, orientations, velocities of every segment, bits).
NB_API uint64_t nb_biped_state_hash(const nb_biped *b);

/// Writes the body as an MJCF (MuJoCo XML) model with the same segments, joints, ranges and
/// position actuators; the file is written atomically. NB_ERR_INVALID_ARG for ankle_parallel = 1,
/// which the file cannot express (a set-point that follows two other joints).
NB_API nb_status nb_morph_export_mjcf(const nb_morph *m, const nb_biped_config *cfg, const char *path,
                                      char *msg, size_t msg_size);

#ifdef __cplusplus
}
#endif
#endif
