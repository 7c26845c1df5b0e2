/* The physics settings (nb_biped_config): one table gives each field's JSON name, range, default
 * (physics v2), physics v1's value, and what files written before the field existed ran with; the
 * defaults, nb_biped_config_validate and the trial settings' JSON (lib/trial/trial.c) all read it.
 *
 * Physics v2 (the default since 2026-12): 10 steps of 7 ms per 0.07 s control tick and 8 solver
 * iterations, with the joints' locked axes corrected at ERP 0.8 instead of Bullet's 0.2, which keeps
 * the pivots as close as v1's 17 steps did (measured: standing, the largest pivot gap after the
 * first second is 0.9-1.3 mm in both). 1.8x fewer instructions per simulated second than v1
 * (callgrind, a harness-phase trial); 10 steps with 6 iterations, or 8 steps with 8, are cheaper
 * still but the median and tall women fall over while standing. See bench/README.md.
 *
 * The harness at h_s = 1 (see apply_harness in biped.cpp):
 *  lateral:  F_y = -M (kl y_w + 2 sqrt(kl) vy_w) on the waist, kl in 1/s^2
 *  vertical: F_z = min(ws M g, max(0, M (kv (z_w0 - z_w) - 2 sqrt(kv) vz_w))) on the waist (only pushes
 *            up, carries at most ws = harness_weight_support of the body weight)
 *  torsional: tau = -k q - c w on trunk and waist (q = rotation vector from upright, facing +x),
 *             k = kt M g l shared by mass, c = 2 sqrt(k I_max): kt is dimensionless
 *  forward:  F_x = M (v_d - v_CoM,x), spread over the segments by mass. All scaled by h_s. */
#include "neatbiped/biped.h"
#include "biped_fields.h"

#include <float.h>
#include <stddef.h>

#define LO NB__LO_OPEN
#define HI NB__HI_OPEN
/* name, type, lo, hi, open ends, default (v2), v1, later (1: absent from the first files), ran with */
#define F(name, type, lo, hi, open, def, v1, later, ran_with) \
    { #name, offsetof(nb_biped_config, name), NB__FIELD_##type, lo, hi, open, def, v1, later, ran_with, NULL }
NB_HIDDEN const nb__field nb__biped_fields[] = {
    F(dt, DOUBLE, 1e-5, 0.02, LO, 0.07 / 10.0, 0.07 / 17.0, 0, 0),   /* s; every recorded file has it */
    F(solver_iterations, INT, 1, 1000, 0, 8, 10, 0, 0),
    F(friction, DOUBLE, 0, 10, 0, 1.0, 1.0, 0, 0),
    F(pd_gain, DOUBLE, 0, 1000, LO, 20.0, 20.0, 0, 0),            /* 1/s: servo target velocity per rad of error */
    F(harness_lateral, DOUBLE, 0, DBL_MAX, 0, 25.0, 25.0, 0, 0),
    F(harness_vertical, DOUBLE, 0, DBL_MAX, 0, 400.0, 400.0, 0, 0),
    F(harness_torsional, DOUBLE, 0, DBL_MAX, 0, 1.0, 1.0, 0, 0),
    /* at most half the body weight at h_s = 1; before the field, the vertical support was uncapped
     * (10 body weights is the most the field takes) */
    F(harness_weight_support, DOUBLE, 0, 10, 0, 0.5, 0.5, 1, 10.0),
    F(torque_scale, DOUBLE, 0, 100, 0, 1.0, 1.0, 0, 0),
    F(linear_damping, DOUBLE, 0, 1, 0, 0.0, 0.0, 0, 0),
    F(angular_damping, DOUBLE, 0, 1, 0, 0.05, 0.05, 0, 0),
    F(max_servo_speed, DOUBLE, 0, 1000, LO, 10.0, 10.0, 0, 0),
    F(limit_erp, DOUBLE, 0, 1, LO, 0.8, 0.8, 0, 0),
    /* the v2 fields: files without them ran physics v1 */
    F(joint_erp, DOUBLE, 0, 1, LO, 0.8, 0.2, 1, 0.2),
    F(split_impulse, INT, 0, 1, 0, 1, 1, 1, 1),
    F(warmstart, DOUBLE, 0, 1, 0, 0.85, 0.85, 1, 0.85),
    F(contact_multipoint, INT, 0, 1, 0, 0, 0, 1, 0),
    /* the compliant ankle (issue 13): N m/rad and N m s/rad per kg; 0, held ankles as in the paper, is
     * the default and what files without the fields ran with */
    F(ankle_stiffness, DOUBLE, 0, 100, 0, 0.0, 0.0, 1, 0.0),
    F(ankle_damping, DOUBLE, 0, 10, 0, 0.0, 0.0, 1, 0.0),
    /* the parallel-linkage ankle (issue 13): 0, the held ankle, for files without the field */
    F(ankle_parallel, INT, 0, 2, 0, 0, 0, 1, 0),
    /* the tow's scale (issue 13): 1, the paper's, for files without the field */
    F(harness_forward, DOUBLE, 0, 10, 0, 1.0, 1.0, 1, 1.0),
    /* the springs' share of the lateral and torsional supports (issue 13): 1 for files without it */
    F(harness_restoring, DOUBLE, 0, 1, 0, 1.0, 1.0, 1, 1.0),
    /* the hips' sagittal half-range (issue 13, session 8): Table I's pi/16 for files without it */
    F(hip_sagittal_range, DOUBLE, 0.09817477042468103, 1.5707963267948966, 0, 0.19634954084936207,
      0.19634954084936207, 1, 0.19634954084936207),
    /* the ground-plane sensors' frame (issue 13): 0, the world's, for files without it */
    F(sensor_frame, INT, 0, 1, 0, 0, 0, 1, 0),
    /* the soles' torsional friction (issue 13, session 9), m: none for files without it */
    F(foot_spinning_friction, DOUBLE, 0, 0.2, 0, 0.0, 0.0, 1, 0.0),
    /* the hips' coronal range, times Table I's (issue 13, session 10): 1 for files without it */
    F(hip_coronal_scale, DOUBLE, 1, 4, 0, 1.0, 1.0, 1, 1.0),
    /* the knees' actuation and their damping, N m s/rad per kg (issue 13, session 12): the servo for
     * files without them */
    F(knee_mode, INT, 0, 3, 0, 0, 0, 1, 0),
    F(knee_damping, DOUBLE, 0, 10, 0, 0.0, 0.0, 1, 0.0),
    /* the span of the ankles' offsets, a share of their half-range (issue 13, session 15): all of it for
     * files without the field */
    F(ankle_offset_range, DOUBLE, 0, 1, LO, 1.0, 1.0, 1, 1.0),
};
NB_HIDDEN const int nb__biped_num_fields = (int)(sizeof nb__biped_fields / sizeof nb__biped_fields[0]);

void nb_biped_config_default(nb_biped_config *cfg)
{
    if (cfg) nb__fields_default(nb__biped_fields, nb__biped_num_fields, cfg, 0);
}

void nb_biped_config_default_v1(nb_biped_config *cfg)
{
    if (cfg) nb__fields_default(nb__biped_fields, nb__biped_num_fields, cfg, 1);
}

nb_status nb_biped_config_validate(const nb_biped_config *cfg, char *msg, size_t msg_size)
{
    if (!cfg) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "biped config: NULL");
    if (nb__fields_validate(nb__biped_fields, nb__biped_num_fields, cfg, "biped config: field ", msg, msg_size) != NB_OK)
        return NB_ERR_INVALID_ARG;
    return nb__biped_config_check_pairs(cfg, "biped config: field ", msg, msg_size);
}

nb_status nb__biped_config_check_pairs(const nb_biped_config *cfg, const char *prefix, char *msg, size_t msg_size)
{
    if (cfg->ankle_parallel && cfg->ankle_stiffness > 0)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "%sankle_parallel = 1 with ankle_stiffness = %g: the parallel "
                       "set-point is for the held ankle; set one of the two", prefix, cfg->ankle_stiffness);
    if (cfg->knee_mode == 2 && !(cfg->knee_damping > 0))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "%sknee_mode = 2 with knee_damping = %g: the semi-active "
                       "knee scales knee_damping by the knee's output; set knee_damping > 0", prefix, cfg->knee_damping);
    return NB_OK;
}

void nb__biped_spec_apply_config(nb_body_spec *sp, const nb_biped_config *cfg)
{
    sp->dof_range[NB_DOF_HIP_R_SAGITTAL][0] = sp->dof_range[NB_DOF_HIP_L_SAGITTAL][0] = -cfg->hip_sagittal_range;
    sp->dof_range[NB_DOF_HIP_R_SAGITTAL][1] = sp->dof_range[NB_DOF_HIP_L_SAGITTAL][1] = cfg->hip_sagittal_range;
    if (cfg->hip_coronal_scale != 1.0) {   /* exactly Table I's otherwise */
        sp->dof_range[NB_DOF_HIP_R_CORONAL][0] *= cfg->hip_coronal_scale;
        sp->dof_range[NB_DOF_HIP_R_CORONAL][1] *= cfg->hip_coronal_scale;
        sp->dof_range[NB_DOF_HIP_L_CORONAL][0] *= cfg->hip_coronal_scale;
        sp->dof_range[NB_DOF_HIP_L_CORONAL][1] *= cfg->hip_coronal_scale;
    }
}
