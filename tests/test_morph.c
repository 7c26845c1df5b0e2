/* Morphologies and the body they give: names, percentiles, raw measures, Table II, torque limits, MJCF. */
#include "support/fixtures.h"
#include "neatbiped/biped.h"
#include "support/alloc_count.h"

#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define G 9.81

START_TEST(named_tables_exact)
{
    nb_morph m;
    char msg[256];
    ck_assert_int_eq(nb_morph_from_name("male-p50", &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(m.sex, NB_SEX_MALE);
    ck_assert_double_eq_tol(m.height_m, 1.756, 1e-12);
    ck_assert_double_eq_tol(m.mass_kg, 77.7, 1e-12);
    ck_assert_double_eq_tol(m.breadth_m, 0.275, 1e-12);
    ck_assert_str_eq(m.name, "male-p50");
    ck_assert_int_eq(nb_morph_from_name("female-p5", &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(m.sex, NB_SEX_FEMALE);
    ck_assert_double_eq_tol(m.height_m, 1.529, 1e-12);
    ck_assert_double_eq_tol(m.mass_kg, 49.7, 1e-12);
    ck_assert_double_eq_tol(m.breadth_m, 0.237, 1e-12);
    ck_assert_int_eq(nb_morph_from_name("male-h5-w95-b95", &m, msg, sizeof msg), NB_OK);
    ck_assert_double_eq_tol(m.height_m, 1.649, 1e-12);
    ck_assert_double_eq_tol(m.mass_kg, 98.7, 1e-12);
    ck_assert_double_eq_tol(m.breadth_m, 0.305, 1e-12);
    ck_assert_str_eq(m.name, "male-h5-w95-b95");
}
END_TEST

START_TEST(percentile_interpolation)
{
    /* z(84.134%) = 1 -> P50 + (P95 - P50) / 1.6449 */
    nb_morph m, lo, hi;
    char msg[256];
    double z95 = 1.6448536269514722;
    ck_assert_int_eq(nb_morph_from_percentiles(NB_SEX_MALE, 84.13447460685429, 50, 50, &m, msg, sizeof msg), NB_OK);
    ck_assert_double_eq_tol(m.height_m, 1.756 + (1.868 - 1.756) / z95, 1e-9);
    ck_assert_double_eq_tol(m.mass_kg, 77.7, 1e-12);
    ck_assert_int_eq(nb_morph_from_percentiles(NB_SEX_FEMALE, 15.865525393145708, 50, 50, &m, msg, sizeof msg), NB_OK);
    ck_assert_double_eq_tol(m.height_m, 1.628 - (1.628 - 1.529) / z95, 1e-9);
    /* monotonic, and continuous at the table points */
    ck_assert_int_eq(nb_morph_from_percentiles(NB_SEX_MALE, 49.999, 49.999, 49.999, &lo, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_morph_from_percentiles(NB_SEX_MALE, 50.001, 50.001, 50.001, &hi, msg, sizeof msg), NB_OK);
    ck_assert(lo.height_m < 1.756 && hi.height_m > 1.756 && hi.height_m - lo.height_m < 1e-5);
    ck_assert_int_eq(nb_morph_from_percentiles(NB_SEX_MALE, 94.999, 5.001, 50, &m, msg, sizeof msg), NB_OK);
    ck_assert_double_eq_tol(m.height_m, 1.868, 1e-4);
    ck_assert_double_eq_tol(m.mass_kg, 61.9, 1e-3);
    ck_assert_int_eq(nb_morph_from_name("female-h12.5-w50-b90", &m, msg, sizeof msg), NB_OK);
    ck_assert(m.height_m > 1.529 && m.height_m < 1.628);
    ck_assert(m.breadth_m > 0.273 && m.breadth_m < 0.310);
}
END_TEST

START_TEST(bad_input_refused)
{
    nb_morph m;
    char msg[256];
    memset(&m, 0x5a, sizeof m);
    msg[0] = 0;
    ck_assert_int_eq(nb_morph_from_name("robot-p50", &m, msg, sizeof msg), NB_ERR_NOT_FOUND);
    ck_assert_ptr_nonnull(strstr(msg, "robot-p50"));
    ck_assert_int_eq(nb_morph_from_name("male-p50x", &m, msg, sizeof msg), NB_ERR_NOT_FOUND);
    ck_assert_int_eq(nb_morph_from_name("male-h50-w50", &m, msg, sizeof msg), NB_ERR_NOT_FOUND);
    /* numbers are plain decimals (no hex, exponent or sign), and each body has one name */
    ck_assert_int_eq(nb_morph_from_name("male-p0x32", &m, msg, sizeof msg), NB_ERR_NOT_FOUND);
    ck_assert_int_eq(nb_morph_from_name("male-p5e1", &m, msg, sizeof msg), NB_ERR_NOT_FOUND);
    ck_assert_int_eq(nb_morph_from_name("male-p50.", &m, msg, sizeof msg), NB_ERR_NOT_FOUND);
    ck_assert_int_eq(nb_morph_from_name("male-p+50", &m, msg, sizeof msg), NB_ERR_NOT_FOUND);
    ck_assert_int_eq(nb_morph_from_name("male-p05", &m, msg, sizeof msg), NB_ERR_NOT_FOUND);
    ck_assert_ptr_nonnull(strstr(msg, "write it as 'male-p5'"));
    ck_assert_int_eq(nb_morph_from_name("female-h12.50-w50-b90", &m, msg, sizeof msg), NB_ERR_NOT_FOUND);
    ck_assert_ptr_nonnull(strstr(msg, "'female-h12.5-w50-b90'"));
    ck_assert_int_eq(nb_morph_from_name("male-h50-w50-b50", &m, msg, sizeof msg), NB_ERR_NOT_FOUND);
    ck_assert_ptr_nonnull(strstr(msg, "write it as 'male-p50'"));
    ck_assert_int_eq(nb_morph_from_name("female-p5.0000001", &m, msg, sizeof msg), NB_ERR_NOT_FOUND);
    ck_assert_ptr_nonnull(strstr(msg, "6 significant digits"));
    ck_assert_int_eq(nb_morph_from_name("male-p0", &m, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "percentile 0"));
    ck_assert_int_eq(nb_morph_from_name("female-p99", &m, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "percentile 99"));
    ck_assert_int_eq(nb_morph_from_name("male-h5-w96-b50", &m, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "weight"));
    ck_assert_int_eq(nb_morph_from_name(NULL, &m, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_morph_from_percentiles(NB_SEX_MALE, NAN, 50, 50, &m, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_morph_from_percentiles(NB_SEX_MALE, 4.99, 50, 50, &m, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_morph_from_measures(NB_SEX_MALE, -1.7, 70, 0.27, &m, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "height_m"));
    ck_assert_int_eq(nb_morph_from_measures(NB_SEX_MALE, 1.7, NAN, 0.27, &m, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "mass_kg"));
    ck_assert_int_eq(nb_morph_from_measures(NB_SEX_FEMALE, 1.7, 60, INFINITY, &m, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "breadth_m"));
    ck_assert_int_eq(nb_morph_from_measures(NB_SEX_FEMALE, 5.0, 60, 0.27, &m, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_ptr_nonnull(strstr(msg, "implausible"));
    ck_assert_int_eq(nb_morph_from_measures((nb_sex)7, 1.7, 60, 0.27, &m, msg, sizeof msg), NB_ERR_INVALID_ARG);
    /* nothing was written on failure */
    ck_assert_int_eq(((unsigned char *)&m)[0], 0x5a);
    /* NULL message buffers are fine */
    ck_assert_int_eq(nb_morph_from_name("male-p99", &m, NULL, 0), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(nb_morph_from_measures(NB_SEX_MALE, 1.8, 80, 0.28, &m, msg, sizeof msg), NB_OK);
    ck_assert_str_eq(m.name, "custom");
}
END_TEST

START_TEST(table2_masses_lengths)
{
    static const double ls[NB_SEG_COUNT] = {0.312, 0.062, 0.310, 0.253, 0.062, 0.310, 0.253, 0.062};
    static const double ms[NB_SEG_COUNT] = {0.516, 0.103, 0.0965, 0.0465, 0.0465, 0.0965, 0.0465, 0.0465};
    static const char *names[] = {"male-p50", "female-p5", "male-h95-w5-b50", "female-p95"};
    size_t k;
    for (k = 0; k < sizeof names / sizeof names[0]; k++) {
        nb_morph m;
        nb_body_spec sp;
        char msg[256];
        double total = 0;
        int s;
        ck_assert_int_eq(nb_morph_from_name(names[k], &m, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_body_spec_from_morph(&m, &sp, msg, sizeof msg), NB_OK);
        for (s = 0; s < NB_SEG_COUNT; s++) {
            ck_assert_double_eq_tol(sp.seg_size[s][2], ls[s] * m.height_m, 1e-12);
            ck_assert_double_eq_tol(sp.seg_mass[s], ms[s] * m.mass_kg, 1e-12);
            /* box inertia */
            ck_assert_double_eq_tol(sp.seg_inertia[s][0],
                                    sp.seg_mass[s] / 12 * (sp.seg_size[s][1] * sp.seg_size[s][1] + sp.seg_size[s][2] * sp.seg_size[s][2]), 1e-12);
            total += sp.seg_mass[s];
        }
        ck_assert_double_eq_tol(sp.total_mass, total, 1e-12);
        ck_assert_double_eq_tol(sp.total_mass, 0.998 * m.mass_kg, 1e-9);
        ck_assert_double_eq_tol(sp.stature, 0.999 * m.height_m, 1e-9);
        ck_assert_double_eq_tol(sp.leg_length, (0.310 + 0.253 + 0.062) * m.height_m, 1e-12);
        /* widths from the breadth: waist = breadth, hips at +-0.3 breadth */
        ck_assert_double_eq_tol(sp.seg_size[NB_SEG_WAIST][1], m.breadth_m, 1e-12);
        ck_assert_double_eq_tol(sp.hip_offset, 0.3 * m.breadth_m, 1e-12);
        ck_assert_double_eq_tol(sp.seg_size[NB_SEG_FOOT_R][0], (m.sex == NB_SEX_MALE ? 0.148 : 0.132) * m.height_m, 1e-12);
    }
}
END_TEST

START_TEST(ranges_and_torques)
{
    nb_morph m;
    nb_body_spec sp;
    char msg[256];
    const double pi = 3.14159265358979323846;
    ck_assert_int_eq(nb_morph_from_name("male-p50", &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_body_spec_from_morph(&m, &sp, msg, sizeof msg), NB_OK);
    ck_assert_double_eq_tol(sp.dof_range[NB_DOF_SPINE_TRANSVERSE][0], -pi / 12, 1e-12);
    ck_assert_double_eq_tol(sp.dof_range[NB_DOF_SPINE_CORONAL][1], pi / 16, 1e-12);
    ck_assert_double_eq_tol(sp.dof_range[NB_DOF_HIP_R_CORONAL][0], -pi / 48, 1e-12);
    ck_assert_double_eq_tol(sp.dof_range[NB_DOF_HIP_L_CORONAL][1], pi / 24, 1e-12);
    ck_assert_double_eq_tol(sp.dof_range[NB_DOF_HIP_L_SAGITTAL][0], -pi / 16, 1e-12);
    ck_assert_double_eq_tol(sp.dof_range[NB_DOF_KNEE_R][0], 0, 1e-12);
    ck_assert_double_eq_tol(sp.dof_range[NB_DOF_KNEE_L][1], 3 * pi / 4, 1e-12);
    ck_assert_double_eq_tol(sp.dof_range[NB_DOF_ANKLE_R_SAGITTAL][1], pi / 4, 1e-12);
    ck_assert_double_eq_tol(sp.dof_range[NB_DOF_ANKLE_L_CORONAL][0], -pi / 12, 1e-12);
    /* Anderson et al. 2007: hip extension c1 = 0.161 (men), about 215 N m for the median man */
    ck_assert_double_eq_tol(sp.dof_torque[NB_DOF_HIP_R_SAGITTAL], 0.161 * 77.7 * G * 1.756, 1e-9);
    ck_assert(sp.dof_torque[NB_DOF_HIP_L_SAGITTAL] > 210 && sp.dof_torque[NB_DOF_HIP_L_SAGITTAL] < 220);
    ck_assert_double_eq_tol(sp.dof_torque[NB_DOF_KNEE_L], 0.163 * 77.7 * G * 1.756, 1e-9);
    ck_assert_double_eq_tol(sp.dof_torque[NB_DOF_ANKLE_R_SAGITTAL], 0.095 * 77.7 * G * 1.756, 1e-9);
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_body_spec_from_morph(&m, &sp, msg, sizeof msg), NB_OK);
    ck_assert_double_eq_tol(sp.dof_torque[NB_DOF_HIP_R_SAGITTAL], 0.181 * 61.3 * G * 1.628, 1e-9);
}
END_TEST

static int count_of(const char *text, const char *needle)
{
    int n = 0;
    const char *p = text;
    while ((p = strstr(p, needle)) != NULL) { n++; p++; }
    return n;
}

START_TEST(mjcf_written)
{
    nb_morph m;
    char msg[256], path[256], *text;
    FILE *f;
    long len;
    int d;
    snprintf(path, sizeof path, "/tmp/nb_test_mjcf_%d.xml", (int)getpid());
    ck_assert_int_eq(nb_morph_from_name("female-p50", &m, msg, sizeof msg), NB_OK);
    ck_assert_int_eq(nb_morph_export_mjcf(&m, NULL, path, msg, sizeof msg), NB_OK);
    f = fopen(path, "rb");
    ck_assert_ptr_nonnull(f);
    fseek(f, 0, SEEK_END);
    len = ftell(f);
    fseek(f, 0, SEEK_SET);
    text = calloc(1, (size_t)len + 1);
    ck_assert_uint_eq(fread(text, 1, (size_t)len, f), (size_t)len);
    fclose(f);
    ck_assert_int_eq(count_of(text, "<joint "), 15);
    ck_assert_int_eq(count_of(text, "<position "), 15);
    ck_assert_int_eq(count_of(text, "<body "), 8);
    ck_assert_int_eq(count_of(text, "<freejoint"), 1);
    for (d = 0; d < NB_DOF_COUNT; d++) {
        char needle[64];
        snprintf(needle, sizeof needle, "<joint name=\"%s\"", nb_dof_name((nb_dof)d));
        ck_assert_msg(strstr(text, needle) != NULL, "missing %s", needle);
    }
    ck_assert_ptr_nonnull(strstr(text, "range=\"0 2.35619449019"));
    ck_assert_ptr_nonnull(strstr(text, "forcerange=\""));
    ck_assert_ptr_nonnull(strstr(text, "</mujoco>"));
    ck_assert_ptr_null(strstr(text, "condim=\"4\""));   /* no torsional friction by default */
    {   /* the soles' torsional friction: MuJoCo's second coefficient on the feet alone (condim 4) */
        nb_biped_config bc;
        char *t2, *p2;
        nb_biped_config_default(&bc);
        bc.foot_spinning_friction = 0.05;
        ck_assert_int_eq(nb_morph_export_mjcf(&m, &bc, path, msg, sizeof msg), NB_OK);
        t2 = nb_test_slurp(path);
        p2 = strstr(t2, "<geom name=\"foot_r_geom\"");
        ck_assert_ptr_nonnull(p2);
        ck_assert_ptr_nonnull(strstr(p2, "condim=\"4\" friction=\"1 0.05 0.0001\"/>"));
        ck_assert(strstr(t2, "condim=\"4\"") > strstr(t2, "<geom name=\"shank_l_geom\"") ||
                  strstr(t2, "condim=\"4\"") > strstr(t2, "<geom name=\"shank_r_geom\""));
        nb_free(t2);
        /* the passive knee (knee_mode 1): a damped hinge (N m s/rad per kg times the body's mass), no
         * actuator; the other joints keep theirs */
        nb_biped_config_default(&bc);
        bc.knee_mode = 1;
        bc.knee_damping = 0.05;
        ck_assert_int_eq(nb_morph_export_mjcf(&m, &bc, path, msg, sizeof msg), NB_OK);
        t2 = nb_test_slurp(path);
        {
            nb_body_spec sp;
            char needle[64];
            ck_assert_int_eq(nb_body_spec_from_morph(&m, &sp, msg, sizeof msg), NB_OK);
            snprintf(needle, sizeof needle, " damping=\"%.12g\"/>", 0.05 * sp.total_mass);
            p2 = strstr(t2, "<joint name=\"knee_r\"");
            ck_assert_ptr_nonnull(p2);
            ck_assert_msg(strstr(p2, needle) && strstr(p2, needle) < strchr(p2, '\n'), "knee_r: %.200s (%s)", p2, needle);
            ck_assert_ptr_null(strstr(t2, "<position name=\"knee_r\""));
            ck_assert_ptr_null(strstr(t2, "<position name=\"knee_l\""));
            ck_assert_ptr_nonnull(strstr(t2, "<position name=\"hip_r_sagittal\""));
        }
        nb_free(t2);
        bc.knee_mode = 3;   /* the extensor knee: damped, its servo's force range the straightening side */
        ck_assert_int_eq(nb_morph_export_mjcf(&m, &bc, path, msg, sizeof msg), NB_OK);
        t2 = nb_test_slurp(path);
        p2 = strstr(t2, "<position name=\"knee_l\"");
        ck_assert_ptr_nonnull(p2);
        ck_assert_msg(strstr(p2, " 0\" ctrlrange=") && strstr(p2, " 0\" ctrlrange=") < strchr(p2, '\n'), "%.200s", p2);
        p2 = strstr(t2, "<joint name=\"knee_l\"");
        ck_assert_ptr_nonnull(p2);
        ck_assert_msg(strstr(p2, " damping=\"") && strstr(p2, " damping=\"") < strchr(p2, '\n'), "%.200s", p2);
        nb_free(t2);
        bc.knee_mode = 2;   /* damping the controller sets every step: no MJCF form */
        bc.knee_damping = 1;
        ck_assert_int_eq(nb_morph_export_mjcf(&m, &bc, path, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_msg(strstr(msg, "knee_mode = 2") != NULL, "%s", msg);
        ck_assert_int_eq(nb_morph_export_mjcf(&m, NULL, path, msg, sizeof msg), NB_OK);
    }
    /* in a host's decimal-comma locale: the same file, and names with a fraction read back */
    if (nb_test_decimal_comma("MJCF and names in a decimal-comma locale")) {
        char *text2;
        nb_morph m2;
        ck_assert_int_eq(nb_morph_export_mjcf(&m, NULL, path, msg, sizeof msg), NB_OK);
        ck_assert_int_eq(nb_morph_from_percentiles(NB_SEX_MALE, 12.5, 12.5, 12.5, &m2, msg, sizeof msg), NB_OK);
        ck_assert_str_eq(m2.name, "male-p12.5");
        ck_assert_int_eq(nb_morph_from_name("male-h12.5-w50-b50", &m2, msg, sizeof msg), NB_OK);
        nb_test_c_numeric();
        ck_assert_int_eq(m2.sex, NB_SEX_MALE);
        f = fopen(path, "rb");
        ck_assert_ptr_nonnull(f);
        text2 = calloc(1, (size_t)len + 2);
        ck_assert_uint_eq(fread(text2, 1, (size_t)len + 1, f), (size_t)len);
        fclose(f);
        ck_assert_str_eq(text2, text);
        free(text2);
        {
            nb_morph m3;
            ck_assert_int_eq(nb_morph_from_percentiles(NB_SEX_MALE, 12.5, 50, 50, &m3, msg, sizeof msg), NB_OK);
            ck_assert_double_eq(m2.height_m, m3.height_m);
        }
    }
    free(text);
    remove(path);
    /* an unwritable place is an IO error naming the file, and leaves nothing behind */
    ck_assert_int_eq(nb_morph_export_mjcf(&m, NULL, "/nonexistent-dir/x.xml", msg, sizeof msg), NB_ERR_IO);
    ck_assert_ptr_nonnull(strstr(msg, "/nonexistent-dir/x.xml"));
    /* a config nb_biped_config_validate refuses, or a name XML cannot hold as it is: refused too */
    {
        nb_biped_config bad;
        nb_morph odd = m;
        nb_biped_config_default(&bad);
        bad.friction = NAN;
        ck_assert_int_eq(nb_morph_export_mjcf(&m, &bad, path, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_msg(strstr(msg, "friction") != NULL, "%s", msg);
        nb_biped_config_default(&bad);
        bad.solver_iterations = -5;
        ck_assert_int_eq(nb_morph_export_mjcf(&m, &bad, path, msg, sizeof msg), NB_ERR_INVALID_ARG);
        nb_biped_config_default(&bad);
        bad.ankle_parallel = 1;   /* valid for the biped, but not expressible in MJCF */
        ck_assert_int_eq(nb_morph_export_mjcf(&m, &bad, path, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_msg(strstr(msg, "ankle_parallel") != NULL, "%s", msg);
        snprintf(odd.name, sizeof odd.name, "a\"><evil/>");
        ck_assert_int_eq(nb_morph_export_mjcf(&odd, NULL, path, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_msg(strstr(msg, "cannot go into MJCF") != NULL, "%s", msg);
        snprintf(odd.name, sizeof odd.name, "a--b");
        ck_assert_int_eq(nb_morph_export_mjcf(&odd, NULL, path, msg, sizeof msg), NB_ERR_INVALID_ARG);
        ck_assert_int_eq(access(path, F_OK), -1);
    }
    m.height_m = -1;
    ck_assert_int_eq(nb_morph_export_mjcf(&m, NULL, path, msg, sizeof msg), NB_ERR_INVALID_ARG);
    ck_assert_int_eq(access(path, F_OK), -1);
}
END_TEST

START_TEST(names)
{
    ck_assert_str_eq(nb_dof_name(NB_DOF_HIP_R_CORONAL), "hip_r_coronal");
    ck_assert_str_eq(nb_dof_name(NB_DOF_ANKLE_L_SAGITTAL), "ankle_l_sagittal");
    ck_assert_str_eq(nb_dof_name((nb_dof)99), "?");
    ck_assert_str_eq(nb_segment_name(NB_SEG_FOOT_L), "foot_l");
}
END_TEST

int main(void)
{
    Suite *s = suite_create("morph");
    TCase *tc = tcase_create("morph");
    SRunner *sr;
    int failed;
    tcase_add_test(tc, named_tables_exact);
    tcase_add_test(tc, percentile_interpolation);
    tcase_add_test(tc, bad_input_refused);
    tcase_add_test(tc, table2_masses_lengths);
    tcase_add_test(tc, ranges_and_torques);
    tcase_add_test(tc, mjcf_written);
    tcase_add_test(tc, names);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? 1 : 0;
}
