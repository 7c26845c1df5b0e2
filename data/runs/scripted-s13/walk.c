/* walk.c (issue 13, session 13): a scripted feedback walking controller, in the manner of SIMBICON (Yin, Loken &
 * van de Panne 2007), on sx's body and physics (male-p50, physics v2, extensor knees, parallel ankle, the soles'
 * torsional friction 0.12, coronal hips x2, heading-frame sensors), acting as an evolved network does: the same 7
 * targets (spine transverse, hip coronal and sagittal, knee, per leg) every 0.07 s behind the same 0.1 s output
 * filter, harness off. A measurement, not part of the library: it asks whether this body can walk at all with
 * these actuators when the controller is hand-structured feedback, its gains found by search.py.
 *
 * Stance switches at the swing foot's strike (after 0.2 s) or after tmax. Swing hip: thf + cd d + cv (v - v*) +
 * kpitch pitch (SIMBICON's foot placement: d the CoM ahead of the stance foot, v its speed, both in the heading
 * frame); stance hip: -the + ed d + ev (v - v*) + kps pitch; swing knee's target 1.5 rad (free to fold) for ksw
 * seconds then 0, stance knee 0; swing hip coronal cl + cdl dl + cvl vl + krw roll, stance krs roll (lateral,
 * outward positive); spine transverse kyaw yaw. Gains in that order on the command line (21; search.py holds
 * those it does not search at 0, which gives the earlier, smaller forms exactly):
 *   thf cd cv the ed ev ksw tmax cl cdl cvl kyaw kpitch v* krs krw ka1 ka2 kc1 kc2 kps
 * ka1..kc2 act only with ANK=1: the ankles then take targets (parallel linkage plus ka1 d + ka2 (v - v*) in the
 * sagittal plane, kc1 dl + kc2 vl in the coronal) instead of being held / parallel. ANK=2 (session 14) gives the
 * same feedback through the library's nb_biped_set_ankle_targets, as trial.ankle_outputs does: the biped's own
 * parallel linkage (biped.ankle_parallel 1, recomputed every physics step) plus the filtered offsets, each as a
 * [0, 1] target (0.5 + 0.4 offset / half-range, clamped to [0.1, 0.9]).
 * Environment: MORPH (male-p50), MP (contact_multipoint), SF (foot_spinning_friction), HT h (the harness's
 * torsional support alone at strength h: its forward force off, its lateral and vertical springs ~0; with a
 * library built with harness_axes.patch, HAX picks the axes: 1 roll, 2 pitch, 4 yaw), PER (control period, s),
 * FTAU (output filter, s; 0 none), TS (torque_scale: every joint's torque limit times TS), AOR (ANK=2:
 * biped.ankle_offset_range, the offsets' span, session 15), NOISE sd and NSEED n (session 16: every target plus
 * N(0, sd^2) in a network's [0, 1] output units each tick, before the filter; noise seed n, default 1), OBS=1
 * (session 17: the stance leg and tau from what a network sees, the library's clock with phase resetting at CLK Hz,
 * default 0.9: a right foot's strike sets the phase to 0, a left one's to 0.5, the phase runs on at CLK between
 * strikes; the right leg is in stance in the first half; tau is the time into the half; no 0.2 s debounce, tmax
 * unused), SPG=1 (session 17: the spine's yaw term kyaw yaw changes sign with the stance leg, + on the right: all
 * that a mirrored pair of networks with inputs gated by the clock's half can make of it), WHY (say what ended a
 * fall), TRACE (one line a tick).
 * usage: walk SECONDS HIP_RANGE PUSH_DV g1..g21 -> "distance_m seconds fell strikes/min ... knees ... air ..."
 * build: cc -O2 -I../../../include walk.c -L../../../build/lib -lneatbiped -lm -Wl,-rpath,../../../build/lib -o walk */
#include <neatbiped/biped.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
static double clampd(double x, const double r[2]) { return x < r[0] ? r[0] : x > r[1] ? r[1] : x; }
static double gauss(unsigned long long *s)   /* N(0, 1): Box-Muller on a 64-bit LCG (Knuth's MMIX constants) */
{
    double u1, u2;
    *s = *s * 6364136223846793005ull + 1442695040888963407ull; u1 = ((*s >> 11) + 1.0) / 9007199254740993.0;
    *s = *s * 6364136223846793005ull + 1442695040888963407ull; u2 = (*s >> 11) / 9007199254740992.0;
    return sqrt(-2.0 * log(u1)) * cos(6.283185307179586 * u2);
}
int main(int argc, char **argv)
{
    enum { NP = 21 };
    if (argc < 4 + NP) { fprintf(stderr, "usage: walk SECONDS HIP_RANGE PUSH_DV and %d gains (see walk.c)\n", NP); return 2; }
    double T = atof(argv[1]), hr = atof(argv[2]), pdv = atof(argv[3]), P[NP];
    for (int i = 0; i < NP; i++) P[i] = atof(argv[4 + i]);
    const double thf = P[0], cd = P[1], cv = P[2], the = P[3], ed = P[4], ev = P[5], ksw = P[6], tmax = P[7],
                 cl = P[8], cdl = P[9], cvl = P[10], kyaw = P[11], kpitch = P[12], vstar = P[13], krs = P[14], krw = P[15], ka1 = P[16], ka2 = P[17], kc1 = P[18], kc2 = P[19], kps = P[20];
    const int ANK = getenv("ANK") ? atoi(getenv("ANK")) : 0;
    char msg[512]; nb_morph m; nb_biped_config c; nb_biped *b;
    nb_morph_from_name(getenv("MORPH") ? getenv("MORPH") : "male-p50", &m, msg, sizeof msg);
    nb_biped_config_default(&c);
    c.ankle_parallel = 1; c.sensor_frame = 1; c.foot_spinning_friction = 0.12; c.hip_coronal_scale = 2;
    c.knee_mode = 3; c.knee_damping = 0.02; c.hip_sagittal_range = hr; if (ANK == 1) c.ankle_parallel = 0;
    if (getenv("MP")) c.contact_multipoint = atoi(getenv("MP"));
    if (getenv("SF")) c.foot_spinning_friction = atof(getenv("SF"));
    if (getenv("TS")) c.torque_scale = atof(getenv("TS"));
    if (getenv("AOR")) c.ankle_offset_range = atof(getenv("AOR"));   /* ANK=2: biped.ankle_offset_range (session 15) */
    if (getenv("HT")) { c.harness_forward = 0; c.harness_lateral = 1e-9; c.harness_vertical = 1e-9; }
    if (nb_biped_create(&m, &c, &b, msg, sizeof msg)) { printf("%s\n", msg); return 1; }
    nb_body_spec sp; nb_biped_spec(b, &sp, msg, sizeof msg);
    if (getenv("HT")) nb_biped_set_harness(b, atof(getenv("HT")), msg, sizeof msg);
    const int HS[2] = {NB_DOF_HIP_R_SAGITTAL, NB_DOF_HIP_L_SAGITTAL}, HC[2] = {NB_DOF_HIP_R_CORONAL, NB_DOF_HIP_L_CORONAL},
              KN[2] = {NB_DOF_KNEE_R, NB_DOF_KNEE_L};
    const double cp = getenv("PER") ? atof(getenv("PER")) : 0.07, ftau = getenv("FTAU") ? atof(getenv("FTAU")) : 0.1;
    const int per = (int)(cp / nb_biped_dt(b) + 0.5);
    const double alpha = ftau > 0 ? 1 - exp(-cp / ftau) : 1.0;
    double y[NB_DOF_COUNT]; nb_biped_dof_targets(b, y, msg, sizeof msg);
    nb_biped_sensors s; nb_biped_sensors_get(b, &s, msg, sizeof msg);
    const double z0 = s.waist_height;
    int st = 0, prevc[2] = {1, 1}, fell = 0; double tau = 0, kpk[2] = {0, 0}; long strikes = 0, ticks = 0, air[2] = {0, 0};
    double com[3], v[3], x0; nb_biped_com(b, com, v, msg, sizeof msg); x0 = com[0];
    unsigned rng = 12345u; double nextpush = 3.0;
    const double noise = getenv("NOISE") ? atof(getenv("NOISE")) : 0.0;   /* session 16: output noise, [0, 1] units */
    const int obs = getenv("OBS") ? atoi(getenv("OBS")) : 0;               /* session 17: the clock's stance (see the header) */
    const double obs_hz = getenv("CLK") ? atof(getenv("CLK")) : 0.9;
    double phi = 0.0;
    const int spg = getenv("SPG") ? atoi(getenv("SPG")) : 0;   /* session 17: the spine's yaw term's sign flips with the stance */
    unsigned long long nrng = 0x9E3779B97F4A7C15ull * (unsigned long long)(getenv("NSEED") ? atoi(getenv("NSEED")) : 1) + 1ull;
    for (long i = 0; nb_biped_time(b) < T; i++) {
        if (i % per == 0) {
            double a[NB_DOF_COUNT]; nb_biped_joint_angles(b, a, msg, sizeof msg);
            nb_biped_sensors_get(b, &s, msg, sizeof msg);
            int ct[2]; nb_biped_contacts(b, ct, msg, sizeof msg);
            const int sw = 1 - st;
            if (obs) {   /* session 17: the stance and its time from the library's clock with phase resetting alone */
                if (ct[0] && !prevc[0]) phi = 0.0;        /* a right strike restarts the phase at 0, a left one at 0.5 */
                else if (ct[1] && !prevc[1]) phi = 0.5;
                { const int s2 = phi < 0.5 ? 0 : 1; if (s2 != st) strikes++; st = s2; }
                tau = fmod(phi, 0.5) / obs_hz;
                phi = fmod(phi + obs_hz * cp, 1.0);
            } else if ((tau > 0.2 && ct[sw] && !prevc[sw]) || tau > tmax) { st = sw; tau = 0; strikes++; }
            prevc[0] = ct[0]; prevc[1] = ct[1];
            ticks++; air[0] += !ct[0]; air[1] += !ct[1];
            const int w = 1 - st;
            const double d = -s.foot_offset[st][0], vx = s.com_vel[0], dl = -s.foot_offset[st][1], vl = s.com_vel[1];
            const double pitch = s.waist_angles[1], yaw = s.waist_angles[2];
            double out[NB_DOF_COUNT]; for (int k = 0; k < NB_DOF_COUNT; k++) out[k] = y[k];
            out[HS[w]] = clampd(thf + cd * d + cv * (vx - vstar) + kpitch * pitch, sp.dof_range[HS[w]]);   /* foot placement */
            out[HS[st]] = clampd(-the + ed * d + ev * (vx - vstar) + kps * pitch, sp.dof_range[HS[st]]);             /* stance drive */
            out[KN[w]] = tau < ksw ? 1.5 : 0.0;
            out[KN[st]] = 0.0;
            const double sg = w == 0 ? -1 : 1;   /* the right leg abducts toward -y */
            out[HC[w]] = clampd(cl + sg * (cdl * dl + cvl * vl) + krw * sg * s.waist_angles[0], sp.dof_range[HC[w]]);
            out[HC[st]] = clampd(krs * (st == 0 ? -1 : 1) * s.waist_angles[0], sp.dof_range[HC[st]]);
            out[NB_DOF_SPINE_TRANSVERSE] = clampd(kyaw * yaw * (spg && st == 1 ? -1.0 : 1.0), sp.dof_range[NB_DOF_SPINE_TRANSVERSE]);
            const int AS[2] = {NB_DOF_ANKLE_R_SAGITTAL, NB_DOF_ANKLE_L_SAGITTAL}, AC[2] = {NB_DOF_ANKLE_R_CORONAL, NB_DOF_ANKLE_L_CORONAL};
            static double ya[4] = {0.5, 0.5, 0.5, 0.5};   /* ANK=2: the filtered ankle targets */
            if (ANK == 2) {
                double off[4] = {0, 0, 0, 0}, u[4];
                off[2 * st] = ka1 * d + ka2 * (vx - vstar);                       /* the stance ankle's sagittal offset */
                off[2 * st + 1] = (st == 0 ? -1 : 1) * (kc1 * dl + kc2 * vl);     /* and coronal */
                for (int k = 0; k < 4; k++) {
                    const int dd = (k & 1) ? AC[k / 2] : AS[k / 2];
                    const double h = 0.5 * (sp.dof_range[dd][1] - sp.dof_range[dd][0]) * c.ankle_offset_range;
                    u[k] = 0.5 + 0.4 * off[k] / h;
                    if (noise > 0) u[k] += noise * gauss(&nrng);
                    u[k] = u[k] < 0.1 ? 0.1 : u[k] > 0.9 ? 0.9 : u[k];
                    ya[k] += alpha * (u[k] - ya[k]);
                }
                nb_biped_set_ankle_targets(b, ya, msg, sizeof msg);
            } else if (ANK) {
                for (int k = 0; k < 2; k++) out[AS[k]] = clampd(a[KN[k]] - a[HS[k]], sp.dof_range[AS[k]]);   /* the parallel linkage */
                out[AS[st]] = clampd(a[KN[st]] - a[HS[st]] + ka1 * d + ka2 * (vx - vstar), sp.dof_range[AS[st]]);
                out[AC[st]] = clampd((st == 0 ? -1 : 1) * (kc1 * dl + kc2 * vl), sp.dof_range[AC[st]]);
                out[AC[w]] = 0;
            }
            const int ctl[11] = {NB_DOF_SPINE_TRANSVERSE, HS[0], HS[1], HC[0], HC[1], KN[0], KN[1], AS[0], AS[1], AC[0], AC[1]};
            if (noise > 0)
                for (int j = 0; j < (ANK == 1 ? 11 : 7); j++) {
                    const int k = ctl[j];
                    out[k] = clampd(out[k] + noise * (sp.dof_range[k][1] - sp.dof_range[k][0]) / 0.8 * gauss(&nrng), sp.dof_range[k]);
                }
            for (int j = 0; j < (ANK == 1 ? 11 : 7); j++) { int k = ctl[j]; y[k] += alpha * (out[k] - y[k]); nb_biped_set_dof_target(b, k, y[k], msg, sizeof msg); }
            if (getenv("TRACE")) {
                double pf[3], qf[4]; nb_biped_segment_pose(b, st == 0 ? NB_SEG_FOOT_R : NB_SEG_FOOT_L, pf, qf, msg, sizeof msg);
                double fyaw = atan2(2 * (qf[3] * qf[2] + qf[0] * qf[1]), 1 - 2 * (qf[1] * qf[1] + qf[2] * qf[2]));
                printf("t %.2f st %d ct %d%d yaw %.3f stancefoot_yaw %.3f ankT %.3f %.3f hipC %.2f %.2f spineT %.3f vx %.2f vy %.2f\n", nb_biped_time(b), st, ct[0], ct[1], yaw, fyaw,
                       a[NB_DOF_ANKLE_R_TRANSVERSE], a[NB_DOF_ANKLE_L_TRANSVERSE], a[HC[0]], a[HC[1]], a[NB_DOF_SPINE_TRANSVERSE], vx, vl);
            }
            if (!obs) tau += cp;
            for (int k = 0; k < 2; k++) if (a[KN[k]] > kpk[k]) kpk[k] = a[KN[k]];
            unsigned gm = nb_biped_ground_mask(b);
            if ((gm & ~((1u << NB_SEG_FOOT_R) | (1u << NB_SEG_FOOT_L))) || s.waist_height < 0.5 * z0) { fell = 1; if (getenv("WHY")) printf("fall: mask 0x%x waist %.3f of %.3f at %.2f s\n", gm, s.waist_height, z0, nb_biped_time(b)); break; }
            if (pdv > 0 && nb_biped_time(b) >= nextpush) {
                rng = rng * 1103515245u + 12345u; double ang = (rng >> 8) / 16777216.0 * 6.283185307179586;
                { double im[3] = {pdv * sp.total_mass * cos(ang), pdv * sp.total_mass * sin(ang), 0}; nb_biped_push(b, NB_SEG_TRUNK, im, msg, sizeof msg); }
                nextpush += 3.0;
            }
        }
        if (nb_biped_step(b, msg, sizeof msg)) { printf("step: %s\n", msg); return 1; }
    }
    nb_biped_com(b, com, v, msg, sizeof msg);
    printf("%.3f %.3f %d strikes/min %.0f knees %.2f %.2f air %.2f %.2f heading %.2f y %.2f\n", com[0] - x0, nb_biped_time(b), fell,
           strikes / nb_biped_time(b) * 60, kpk[0], kpk[1], (double)air[0] / ticks, (double)air[1] / ticks, s.waist_angles[2], com[1]);
    nb_biped_destroy(b);
    return 0;
}
