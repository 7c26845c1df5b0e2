/* MJCF export of a morphology: the same boxes, masses, inertias, joint axes, ranges and torque limits as
 * the Bullet body, with position actuators (forcerange = the torque limits) so the body can be opened
 * and compared in MuJoCo. The hips' locked transverse axes are left out (15 hinge joints). */
#include "neatbiped/biped.h"
#include "neatbiped/io.h"
#include "nb_internal.h"
#include "biped_fields.h"
#include <stdlib.h>

#include <errno.h>
#include <stdio.h>
#include <string.h>

/* World axis (0 x, 1 y, 2 z) and anatomical sign of each DoF: nb angle = sign * rotation about +axis.
 * The same table as lib/biped/biped.cpp (kDof). */
static const int mj_axis[NB_DOF_COUNT] = {2, 0, 1, 0, 1, 1, 2, 0, 1, 0, 1, 1, 2, 0, 1};
static const int mj_sign[NB_DOF_COUNT] = {+1, +1, +1, -1, -1, +1, -1, -1, -1, +1, -1, +1, +1, +1, -1};

/* The compliant ankle (ankle_stiffness > 0): the ankles' sagittal axes are springs, not servos. */
static int spring_dof(const nb_biped_config *cfg, int d)
{
    return cfg->ankle_stiffness > 0 && (d == NB_DOF_ANKLE_R_SAGITTAL || d == NB_DOF_ANKLE_L_SAGITTAL);
}

/* The passive and extensor knees (knee_mode 1, 3): a damped hinge; the extensor's actuator is a
 * position servo whose force range is the straightening side alone (full torque 0.2 rad past the
 * target, as lib/biped/biped.cpp's kExtensorSpan), the passive knee has none. */
static int knee_dof(int d) { return d == NB_DOF_KNEE_R || d == NB_DOF_KNEE_L; }
static int damped_knee_dof(const nb_biped_config *cfg, int d)
{
    return (cfg->knee_mode == 1 || cfg->knee_mode == 3) && knee_dof(d);
}

static void joint(FILE *f, const nb_body_spec *sp, const nb_biped_config *cfg, int d, double px, double py, double pz,
                  const char *ind)
{
    double ax[3] = {0, 0, 0};
    ax[mj_axis[d]] = mj_sign[d];
    fprintf(f, "%s<joint name=\"%s\" type=\"hinge\" pos=\"%.9g %.9g %.9g\" axis=\"%g %g %g\" range=\"%.12g %.12g\"",
            ind, nb_dof_name((nb_dof)d), px, py, pz, ax[0], ax[1], ax[2], sp->dof_range[d][0], sp->dof_range[d][1]);
    if (spring_dof(cfg, d))
        fprintf(f, " stiffness=\"%.12g\" damping=\"%.12g\" springref=\"0\"", cfg->ankle_stiffness * sp->total_mass,
                cfg->ankle_damping * sp->total_mass);
    if (damped_knee_dof(cfg, d)) fprintf(f, " damping=\"%.12g\"", cfg->knee_damping * sp->total_mass);
    fprintf(f, "/>\n");
}

static void body_open(FILE *f, const nb_body_spec *sp, int s, double x, double y, double z, const char *ind,
                      int contype, int conaff, const char *geom_extra)
{
    fprintf(f, "%s<body name=\"%s\" pos=\"%.9g %.9g %.9g\">\n", ind, nb_segment_name((nb_segment)s), x, y, z);
    fprintf(f, "%s  <inertial pos=\"0 0 0\" mass=\"%.12g\" diaginertia=\"%.12g %.12g %.12g\"/>\n", ind, sp->seg_mass[s],
            sp->seg_inertia[s][0], sp->seg_inertia[s][1], sp->seg_inertia[s][2]);
    fprintf(f, "%s  <geom name=\"%s_geom\" type=\"box\" size=\"%.9g %.9g %.9g\" contype=\"%d\" conaffinity=\"%d\"%s/>\n", ind,
            nb_segment_name((nb_segment)s), sp->seg_size[s][0] / 2, sp->seg_size[s][1] / 2, sp->seg_size[s][2] / 2,
            contype, conaff, geom_extra);
}

static void write_model(FILE *f, const nb_morph *m, const nb_biped_config *cfg, const nb_body_spec *sp)
{
    const double hf = sp->seg_size[NB_SEG_FOOT_R][2], hs = sp->seg_size[NB_SEG_SHANK_R][2];
    const double ht = sp->seg_size[NB_SEG_THIGH_R][2], hw = sp->seg_size[NB_SEG_WAIST][2];
    const double htr = sp->seg_size[NB_SEG_TRUNK][2], z0 = 0.001;
    int side, d;
    char foot[96] = "";
    /* the soles' torsional friction: MuJoCo's second friction coefficient, which needs condim 4 */
    if (cfg->foot_spinning_friction > 0)
        snprintf(foot, sizeof foot, " condim=\"4\" friction=\"%.6g %.6g 0.0001\"", cfg->friction,
                 cfg->friction * cfg->foot_spinning_friction);
    fprintf(f, "<!-- libneatbiped %s: morphology %s (%s, %.4f m, %.3f kg, breadth %.4f m). Joint angles follow\n"
               "     include/neatbiped/biped.h (per-side mirrored); the hips' transverse axes are locked and left out. -->\n",
            nb_version(), m->name, m->sex == NB_SEX_MALE ? "male" : "female", m->height_m, m->mass_kg, m->breadth_m);
    fprintf(f, "<mujoco model=\"neatbiped-%s\">\n", m->name);
    fprintf(f, "  <compiler angle=\"radian\" autolimits=\"true\"/>\n");
    fprintf(f, "  <option timestep=\"%.12g\" gravity=\"0 0 -9.81\" iterations=\"%d\" integrator=\"implicitfast\"/>\n", cfg->dt, cfg->solver_iterations);
    fprintf(f, "  <default>\n    <geom friction=\"%.6g 0.005 0.0001\" condim=\"3\"/>\n  </default>\n", cfg->friction);
    fprintf(f, "  <worldbody>\n");
    /* collision: torso only with the floor; a leg with the floor and the other leg */
    fprintf(f, "    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" contype=\"0\" conaffinity=\"14\"/>\n");
    body_open(f, sp, NB_SEG_WAIST, 0, 0, z0 + sp->leg_length + hw / 2, "    ", 2, 0, "");
    fprintf(f, "      <freejoint name=\"root\"/>\n");
    body_open(f, sp, NB_SEG_TRUNK, 0, 0, hw / 2 + htr / 2, "      ", 2, 0, "");
    joint(f, sp, cfg, NB_DOF_SPINE_CORONAL, 0, 0, -htr / 2, "        ");
    joint(f, sp, cfg, NB_DOF_SPINE_SAGITTAL, 0, 0, -htr / 2, "        ");
    joint(f, sp, cfg, NB_DOF_SPINE_TRANSVERSE, 0, 0, -htr / 2, "        ");
    fprintf(f, "      </body>\n");
    for (side = 0; side < 2; side++) {
        int th = side == 0 ? NB_SEG_THIGH_R : NB_SEG_THIGH_L;
        int base = side == 0 ? NB_DOF_HIP_R_CORONAL : NB_DOF_HIP_L_CORONAL;
        int ct = side == 0 ? 4 : 8, ca = side == 0 ? 8 : 4;
        double y = side == 0 ? -sp->hip_offset : sp->hip_offset;
        body_open(f, sp, th, 0, y, -hw / 2 - ht / 2, "      ", ct, ca, "");
        joint(f, sp, cfg, base + 0, 0, 0, ht / 2, "        ");
        joint(f, sp, cfg, base + 1, 0, 0, ht / 2, "        ");
        body_open(f, sp, th + 1, 0, 0, -(ht / 2 + hs / 2), "        ", ct, ca, "");
        joint(f, sp, cfg, base + 2, 0, 0, hs / 2, "          ");
        body_open(f, sp, th + 2, sp->ankle_offset, 0, -(hs / 2 + hf / 2), "          ", ct, ca, foot);
        joint(f, sp, cfg, base + 4, -sp->ankle_offset, 0, hf / 2, "            ");
        joint(f, sp, cfg, base + 5, -sp->ankle_offset, 0, hf / 2, "            ");
        joint(f, sp, cfg, base + 3, -sp->ankle_offset, 0, hf / 2, "            ");
        fprintf(f, "          </body>\n        </body>\n      </body>\n");
    }
    fprintf(f, "    </body>\n  </worldbody>\n");
    /* position servos: full torque at 0.05 rad of error, damping kp / pd_gain (the Bullet servo's time
     * constant); the implicitfast integrator treats that damping implicitly (explicit Euler falls over) */
    fprintf(f, "  <actuator>\n");
    for (d = 0; d < NB_DOF_COUNT; d++) {
        double T = sp->dof_torque[d] * cfg->torque_scale, kp = T / 0.05;
        if (spring_dof(cfg, d) || (cfg->knee_mode == 1 && knee_dof(d))) continue;
        if (cfg->knee_mode == 3 && knee_dof(d)) {   /* + is flexion: the extensor pushes towards - only */
            fprintf(f, "    <position name=\"%s\" joint=\"%s\" kp=\"%.9g\" forcerange=\"%.9g 0\" ctrlrange=\"%.12g %.12g\"/>\n",
                    nb_dof_name((nb_dof)d), nb_dof_name((nb_dof)d), T / 0.2, -T, sp->dof_range[d][0], sp->dof_range[d][1]);
            continue;
        }
        fprintf(f, "    <position name=\"%s\" joint=\"%s\" kp=\"%.9g\" kv=\"%.9g\" forcerange=\"%.9g %.9g\" ctrlrange=\"%.12g %.12g\"/>\n",
                nb_dof_name((nb_dof)d), nb_dof_name((nb_dof)d), kp, kp / cfg->pd_gain, -T, T, sp->dof_range[d][0],
                sp->dof_range[d][1]);
    }
    fprintf(f, "  </actuator>\n</mujoco>\n");
}

static nb_status export_mjcf_c_locale(const nb_morph *m, const nb_biped_config *cfg, const char *path, char *msg,
                                      size_t msg_size);

/* The file's numbers use '.' whatever the host's locale. */
nb_status nb_morph_export_mjcf(const nb_morph *m, const nb_biped_config *cfg, const char *path, char *msg,
                               size_t msg_size)
{
    nb_c_numeric cn;
    nb_status s;
    nb_c_numeric_enter(&cn);
    s = export_mjcf_c_locale(m, cfg, path, msg, msg_size);
    nb_c_numeric_leave(&cn);
    return s;
}

static nb_status export_mjcf_c_locale(const nb_morph *m, const nb_biped_config *cfg, const char *path, char *msg,
                                      size_t msg_size)
{
    nb_biped_config def;
    nb_body_spec sp;
    nb_status st;
    char *text = NULL;
    size_t len = 0;
    const char *c;
    FILE *f;
    int bad;
    if (!path || !*path) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "path is NULL or empty");
    if (!m) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "morphology is NULL");
    if (!cfg) { nb_biped_config_default(&def); cfg = &def; }
    if ((st = nb_biped_config_validate(cfg, msg, msg_size)) != NB_OK) return st;
    if (cfg->ankle_parallel)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "MJCF export: ankle_parallel = 1 (the ankle's set-point "
                       "follows knee and hip) has no MJCF form here; export with ankle_parallel = 0");
    if (cfg->knee_mode == 2)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "MJCF export: knee_mode = 2 (damping set by the controller "
                       "every step) has no MJCF form here; export with knee_mode 0, 1 or 3");
    /* the name goes into XML attributes and a comment as it is: letters, digits, '.', '_', '-' only,
     * and no "--" (which a comment cannot hold) */
    for (c = m->name; *c; c++)
        if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') || *c == '.' || *c == '_' ||
              (*c == '-' && c[1] != '-')))
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                           "morphology name '%.40s' cannot go into MJCF (letters, digits, '.', '_' and single '-' only)",
                           m->name);
    if ((st = nb_body_spec_from_morph(m, &sp, msg, msg_size)) != NB_OK) return st;
    nb__biped_spec_apply_config(&sp, cfg);   /* as nb_biped_create */
    if (!(f = open_memstream(&text, &len))) return nb_fail(msg, msg_size, NB_ERR_NOMEM, "MJCF export: out of memory");
    write_model(f, m, cfg, &sp);
    bad = ferror(f);
    if (fclose(f) != 0) bad = 1;
    if (bad || !text) {
        free(text);
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "MJCF export: out of memory");
    }
    st = nb_file_write_atomic(path, text, len, msg, msg_size);
    free(text);
    return st;
}
