/* The biped on Bullet (rigid bodies + btGeneric6DofSpring2Constraint / btHingeConstraint), behind the
 * C ABI of include/neatbiped/biped.h. No C++ exception leaves this file.
 *
 * Body: 8 boxes stacked at the standing pose (feet flat on the ground at z = 0, legs straight). Joint
 * frames are aligned with the world axes at that pose: x forward, y left, z up.
 *   spine (waist -> trunk), hips (waist -> thigh), ankles (shank -> foot): 6Dof2, rotate order XYZ, the
 *   three angular axes x (coronal), y (sagittal, the middle, singular-at-90-degree axis; no range here
 *   comes near it), z (transverse); linear axes locked; hip z locked (lo = hi = 0).
 *   knees (thigh -> shank): a hinge about y, [0, 3 pi / 4].
 *
 * Servo (the paper's "PD control", exactly): every driven axis has a Bullet velocity motor whose target
 * velocity is  w* = clamp(pd_gain * (target - angle), -max_servo_speed, +max_servo_speed)  and whose
 * maximum torque is the joint's torque limit x torque_scale. The solver finds the torque (within the
 * limit) that brings the joint's relative velocity to w* at the end of the step: an implicit, torque-
 * limited servo, equivalent to a PD controller with kp = kd * pd_gain and a very large kd, saturating at
 * the torque limit. It is unconditionally stable at any step size, unlike explicit PD torques.
 * Bullet's 6Dof2 reports the Euler angle of B relative to A with the opposite sign to the right-hand
 * rule (measured); the per-DoF sign table below maps between Bullet's angles and the header's
 * anatomical, per-side mirrored convention.
 */
#include "neatbiped/biped.h"
#include "nb_internal.h"
extern "C" {
#include "biped_fields.h"
}

#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionDispatch/btSimulationIslandManager.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

namespace {

const double kG = 9.81;
/* Instability thresholds (nb_biped_step reports NB_ERR_UNSTABLE beyond them). */
const double kMaxLinSpeed = 50.0;    /* m/s, any segment */
const double kMaxAngSpeed = 200.0;   /* rad/s, any segment */
const double kMaxGap = 0.05;         /* m, joint pivot separation */
const double kMaxOverRange = 0.35;   /* rad beyond a joint's range */
const double kContactDist = 0.001;   /* m, a manifold point at most this far counts as contact */

enum { J_SPINE = 0, J_HIP_R, J_KNEE_R, J_ANKLE_R, J_HIP_L, J_KNEE_L, J_ANKLE_L, J_COUNT };

struct DofMap {
    int joint;  /* J_* */
    int axis;   /* 0 x, 1 y, 2 z for 6Dof2; -1 for the hinge */
    int sign;   /* nb angle = sign * rotation of B relative to A about +axis (right-hand rule) */
};

const DofMap kDof[NB_DOF_COUNT] = {
    {J_SPINE, 2, +1}, {J_SPINE, 0, +1}, {J_SPINE, 1, +1},        /* spine: turn left, lean right, flex */
    {J_HIP_R, 0, -1}, {J_HIP_R, 1, -1}, {J_KNEE_R, -1, +1},      /* right hip abduct, flex; knee flex */
    {J_ANKLE_R, 2, -1}, {J_ANKLE_R, 0, -1}, {J_ANKLE_R, 1, -1},  /* right ankle toe-out, evert, dorsiflex */
    {J_HIP_L, 0, +1}, {J_HIP_L, 1, -1}, {J_KNEE_L, -1, +1},
    {J_ANKLE_L, 2, +1}, {J_ANKLE_L, 0, +1}, {J_ANKLE_L, 1, -1},
};

const int kCtrlDof[NB_CTRL_COUNT] = {
    NB_DOF_SPINE_TRANSVERSE, NB_DOF_HIP_R_CORONAL, NB_DOF_HIP_R_SAGITTAL, NB_DOF_KNEE_R,
    NB_DOF_HIP_L_CORONAL, NB_DOF_HIP_L_SAGITTAL, NB_DOF_KNEE_L};

const char *const kJointName[J_COUNT] = {"spine", "hip_r", "knee_r", "ankle_r", "hip_l", "knee_l", "ankle_l"};

/* Collision groups: the torso touches only the ground; a leg touches the ground and the other leg. */
enum { G_GROUND = 1, G_TORSO = 2, G_RIGHT = 4, G_LEFT = 8 };

/* Bullet angle of a DoF = k * nb angle. */
inline double bt_sign(int d)
{
    return kDof[d].axis < 0 ? (double)kDof[d].sign : -(double)kDof[d].sign;
}

bool finite3(const btVector3 &v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

/* Bullet's sequential-impulse solver grows its working arrays the first time a step needs more
 * rows (more contact points when a body falls, a new pair touching): an allocation inside a step.
 * Reserving capacity up front changes no result (only the arrays' capacity) and keeps every step
 * allocation-free. 8 bodies, 7 joints (<= 6 rows each), at most ~16 manifolds of 4 points with 2
 * friction directions: 512 of each is ample. */
class NbSolver : public btSequentialImpulseConstraintSolver {
public:
    NbSolver()
    {
        const int n = 512;
        m_tmpSolverBodyPool.reserve(n);
        m_tmpSolverContactConstraintPool.reserve(n);
        m_tmpSolverNonContactConstraintPool.reserve(n);
        m_tmpSolverContactFrictionConstraintPool.reserve(n);
        m_tmpSolverContactRollingFrictionConstraintPool.reserve(n);
        m_orderTmpConstraintPool.reserve(n);
        m_orderNonContactConstraintPool.reserve(n);
        m_orderFrictionConstraintPool.reserve(n);
        m_tmpConstraintSizesPool.reserve(n);
        m_kinematicBodyUniqueIdToSolverBodyTable.reserve(n);
    }
};

}  // namespace

struct nb_biped {
    nb_body_spec spec;
    nb_biped_config cfg;
    btDefaultCollisionConfiguration *ccfg;
    btCollisionDispatcher *disp;
    btBroadphaseInterface *bp;
    btSequentialImpulseConstraintSolver *solver;
    btDiscreteDynamicsWorld *world;
    btCollisionShape *ground_shape;
    btRigidBody *ground;
    btBoxShape *shape[NB_SEG_COUNT];
    btRigidBody *body[NB_SEG_COUNT];
    btTypedConstraint *joint[J_COUNT];
    btJointFeedback feedback[J_COUNT];  /* constraint force and torque on each body, after each step */
    btVector3 pivot_a[J_COUNT], pivot_b[J_COUNT];  /* joint pivot in A's and B's local frames */
    int joint_a[J_COUNT], joint_b[J_COUNT];
    double target[NB_DOF_COUNT];  /* nb convention, rad */
    double angle[NB_DOF_COUNT];   /* nb convention, rad, after the last step */
    double hs;
    double waist_z0;
    double time;
    double gap;
    long steps;
    int contact[2];
    unsigned ground_mask;   /* bit s: segment s touches the ground */
    int failed;             /* a step failed (diverged, out of memory): no further step runs */
    double work;            /* sum over steps and joints of |tau . omega_rel| dt, J */
    unsigned free_mask;     /* test hook: DoFs whose servo is off (bit d) */
    int ankle_ctl;          /* 1 once nb_biped_set_ankle_targets was called: ankle_off is added */
    double ankle_off[NB_DOF_COUNT];   /* the ankles' set-point offsets, rad (sagittal and coronal axes only) */
};

/* ---- helpers ----------------------------------------------------------------------------- */

static void read_angles(nb_biped *b)
{
    int j;
    for (j = 0; j < J_COUNT; j++) {
        if (j == J_KNEE_R || j == J_KNEE_L) continue;
        static_cast<btGeneric6DofSpring2Constraint *>(b->joint[j])->calculateTransforms();
    }
    for (int d = 0; d < NB_DOF_COUNT; d++) {
        const DofMap &m = kDof[d];
        double a;
        if (m.axis < 0)
            a = static_cast<btHingeConstraint *>(b->joint[m.joint])->getHingeAngle();
        else
            a = static_cast<btGeneric6DofSpring2Constraint *>(b->joint[m.joint])->getAngle(m.axis);
        b->angle[d] = a / bt_sign(d);
    }
}

static double joint_gap(nb_biped *b, int j)
{
    btVector3 pa = b->body[b->joint_a[j]]->getCenterOfMassTransform() * b->pivot_a[j];
    btVector3 pb = b->body[b->joint_b[j]]->getCenterOfMassTransform() * b->pivot_b[j];
    return (pa - pb).length();
}

static void read_contacts(nb_biped *b)
{
    int n = b->disp->getNumManifolds();
    unsigned mask = 0;
    for (int i = 0; i < n; i++) {
        btPersistentManifold *pm = b->disp->getManifoldByIndexInternal(i);
        const btCollisionObject *o0 = pm->getBody0(), *o1 = pm->getBody1();
        if (o0 != b->ground && o1 != b->ground) continue;
        const btCollisionObject *other = o0 == b->ground ? o1 : o0;
        int seg = -1;
        for (int s = 0; s < NB_SEG_COUNT; s++)
            if (other == b->body[s]) { seg = s; break; }
        if (seg < 0) continue;
        for (int k = 0; k < pm->getNumContacts(); k++)
            if (pm->getContactPoint(k).getDistance() <= kContactDist) { mask |= 1u << seg; break; }
    }
    b->ground_mask = mask;
    b->contact[0] = (mask >> NB_SEG_FOOT_R) & 1u;
    b->contact[1] = (mask >> NB_SEG_FOOT_L) & 1u;
}

static void com_of(const nb_biped *b, btVector3 &pos, btVector3 &vel)
{
    pos.setZero();
    vel.setZero();
    for (int s = 0; s < NB_SEG_COUNT; s++) {
        pos += b->body[s]->getCenterOfMassPosition() * b->spec.seg_mass[s];
        vel += b->body[s]->getLinearVelocity() * b->spec.seg_mass[s];
    }
    pos /= b->spec.total_mass;
    vel /= b->spec.total_mass;
}

/* The compliant ankle (ankle_stiffness > 0): the ankles' sagittal axes are spring-dampers about the
 * standing pose (Bullet's 6-DoF spring, not stiffness-limited; damping limited to what keeps it
 * stable), their servo off. */
static bool is_spring_dof(const nb_biped_config *cfg, int d)
{
    return cfg->ankle_stiffness > 0 && (d == NB_DOF_ANKLE_R_SAGITTAL || d == NB_DOF_ANKLE_L_SAGITTAL);
}

/* The passive, semi-active and extensor knees (knee_mode 1, 2, 3): no servo; the hinge's motor aims at
 * zero relative velocity with at most damping x |relative velocity| x dt of impulse, viscous damping that
 * cannot reverse the motion (stable at any value). The extensor knee (3) adds a torque that only
 * straightens: the joint's torque limit x min(1, (angle - target) / kExtensorSpan) while the knee is
 * flexed past its target, none otherwise (applied explicitly: its stiffness, limit / span, puts the
 * median bodies' shank and foot at ~34 rad/s about the knee, omega dt = 0.24 at 7 ms, well inside the
 * stable range of the step, < 2). */
const double kExtensorSpan = 0.2;   /* rad past the target at which the extensor gives its full torque */
static bool is_passive_dof(const nb_biped_config *cfg, int d)
{
    return cfg->knee_mode != 0 && (d == NB_DOF_KNEE_R || d == NB_DOF_KNEE_L);
}

static void drive_knee(nb_biped *b, int d)
{
    const DofMap &m = kDof[d];
    btHingeConstraint *h = static_cast<btHingeConstraint *>(b->joint[m.joint]);
    btRigidBody &A = h->getRigidBodyA(), &B = h->getRigidBodyB();   /* thigh, shank */
    btVector3 axis = A.getCenterOfMassTransform().getBasis() * h->getAFrame().getBasis().getColumn(2);
    double wrel = (B.getAngularVelocity() - A.getAngularVelocity()).dot(axis);
    double c = b->cfg.knee_damping * b->spec.total_mass;
    if (b->cfg.knee_mode == 3) {
        const double e = b->angle[d] - b->target[d];
        if (e > 0 && b->cfg.torque_scale > 0) {
            const double tau = b->spec.dof_torque[d] * b->cfg.torque_scale * (e < kExtensorSpan ? e / kExtensorSpan : 1.0);
            const btVector3 v = axis * tau;   /* + about the frame's axis on the shank straightens the knee (measured) */
            B.applyTorque(v);
            A.applyTorque(-v);
        }
    } else if (b->cfg.knee_mode == 2) {
        const double lo = b->spec.dof_range[d][0], hi = b->spec.dof_range[d][1];
        double t = (b->target[d] - lo) / (hi - lo);
        c *= t < 0 ? 0 : t > 1 ? 1 : t;
    }
    double imp = c * std::fabs(wrel) * b->cfg.dt;
    h->enableAngularMotor(imp > 0, 0, imp);
}

/* The ankle axes that nb_biped_set_ankle_targets drives, in its order: right sagittal, right coronal,
 * left sagittal, left coronal. */
static const int kAnkleDof[NB_BIPED_ANKLE_TARGETS] = {NB_DOF_ANKLE_R_SAGITTAL, NB_DOF_ANKLE_R_CORONAL,
                                                     NB_DOF_ANKLE_L_SAGITTAL, NB_DOF_ANKLE_L_CORONAL};
static bool is_ankle_target_dof(int d)
{
    return d == NB_DOF_ANKLE_R_SAGITTAL || d == NB_DOF_ANKLE_R_CORONAL || d == NB_DOF_ANKLE_L_SAGITTAL || d == NB_DOF_ANKLE_L_CORONAL;
}

/* Sets every motor's target velocity from the current angles: the servo law above. */
static void drive(nb_biped *b)
{
    const double gain = b->cfg.pd_gain, vmax = b->cfg.max_servo_speed;
    if (!(b->cfg.torque_scale > 0)) {   /* limp: the motors off, a passive knee's damping still there */
        for (int d = NB_DOF_KNEE_R; d <= NB_DOF_KNEE_L; d += NB_DOF_KNEE_L - NB_DOF_KNEE_R)
            if (is_passive_dof(&b->cfg, d) && !(b->free_mask >> d & 1u)) drive_knee(b, d);
        return;
    }
    for (int d = 0; d < NB_DOF_COUNT; d++) {
        const DofMap &m = kDof[d];
        if (b->free_mask >> d & 1u) continue;
        if (is_spring_dof(&b->cfg, d)) continue;
        if (is_passive_dof(&b->cfg, d)) { drive_knee(b, d); continue; }
        double tg = b->target[d];
        if (b->cfg.ankle_parallel && (d == NB_DOF_ANKLE_R_SAGITTAL || d == NB_DOF_ANKLE_L_SAGITTAL)) {
            /* the parallel-linkage ankle: the sole parallel to the waist (see nb_biped_config) */
            const int r = d == NB_DOF_ANKLE_R_SAGITTAL;
            tg = b->angle[r ? NB_DOF_KNEE_R : NB_DOF_KNEE_L] - b->angle[r ? NB_DOF_HIP_R_SAGITTAL : NB_DOF_HIP_L_SAGITTAL];
            tg = tg < b->spec.dof_range[d][0] ? b->spec.dof_range[d][0] : tg > b->spec.dof_range[d][1] ? b->spec.dof_range[d][1] : tg;
        } else if (b->cfg.ankle_parallel == 2 && (d == NB_DOF_ANKLE_R_CORONAL || d == NB_DOF_ANKLE_L_CORONAL)) {
            /* and in the coronal plane: an abducted leg puts its sole down flat, not on its edge (the
             * ankle turns the foot back by the hip's angle: the two mirrored angles have opposite senses) */
            const int r = d == NB_DOF_ANKLE_R_CORONAL;
            tg = -b->angle[r ? NB_DOF_HIP_R_CORONAL : NB_DOF_HIP_L_CORONAL];
            tg = tg < b->spec.dof_range[d][0] ? b->spec.dof_range[d][0] : tg > b->spec.dof_range[d][1] ? b->spec.dof_range[d][1] : tg;
        }
        if (b->ankle_ctl && is_ankle_target_dof(d)) {   /* the controller's offset on that set-point (nb_biped_set_ankle_targets) */
            tg += b->ankle_off[d];
            tg = tg < b->spec.dof_range[d][0] ? b->spec.dof_range[d][0] : tg > b->spec.dof_range[d][1] ? b->spec.dof_range[d][1] : tg;
        }
        double w = gain * (tg - b->angle[d]);
        if (w > vmax) w = vmax;
        if (w < -vmax) w = -vmax;
        w *= bt_sign(d);
        if (m.axis < 0) {
            btHingeConstraint *h = static_cast<btHingeConstraint *>(b->joint[m.joint]);
            h->enableAngularMotor(true, w, b->spec.dof_torque[d] * b->cfg.torque_scale * b->cfg.dt);
        } else {
            static_cast<btGeneric6DofSpring2Constraint *>(b->joint[m.joint])->setTargetVelocity(3 + m.axis, w);
        }
    }
}

/* Rotation vector (axis * angle) of a quaternion, angle in [0, pi]. */
static btVector3 rotvec(const btQuaternion &q0)
{
    btQuaternion q = q0.getW() < 0 ? -q0 : q0;
    double s = std::sqrt(q.getX() * q.getX() + q.getY() * q.getY() + q.getZ() * q.getZ());
    if (s < 1e-12) return btVector3(2 * q.getX(), 2 * q.getY(), 2 * q.getZ());
    double ang = 2 * std::atan2(s, q.getW());
    return btVector3(q.getX(), q.getY(), q.getZ()) * (ang / s);
}

/* The harness: see nb_biped_config_default for the forms and constants. */
static void apply_harness(nb_biped *b)
{
    const double hs = b->hs, M = b->spec.total_mass;
    if (!(hs > 0)) return;
    btVector3 cp, cv;
    com_of(b, cp, cv);
    btRigidBody *waist = b->body[NB_SEG_WAIST];
    btVector3 wp = waist->getCenterOfMassPosition(), wv = waist->getLinearVelocity();
    /* lateral and vertical spring-dampers on the waist, per unit body mass */
    double wl = std::sqrt(b->cfg.harness_lateral), wz = std::sqrt(b->cfg.harness_vertical);
    const double rs = b->cfg.harness_restoring;   /* x 1 (the default) is exact */
    double fy = -M * (b->cfg.harness_lateral * wp.y() * rs + 2 * wl * wv.y());
    double fz = M * (b->cfg.harness_vertical * (b->waist_z0 - wp.z()) - 2 * wz * wv.z());
    if (fz < 0) fz = 0;
    /* The vertical support is partial body-weight support: it never carries more than
     * harness_weight_support of the body's weight (then scaled by h_s), so the legs must. Without
     * the cap a controller learns to lift both feet and hang in the harness while the forward force
     * tows it at v_d: full distance, no step (measured: 22.3 m in 15 s with no foot contact). */
    if (fz > b->cfg.harness_weight_support * M * kG) fz = b->cfg.harness_weight_support * M * kG;
    waist->applyCentralForce(btVector3(0, hs * fy, hs * fz));
    /* forward force h_s m (v_d - v_CoM,x) x harness_forward, spread over the segments by mass (no torque) */
    double vd = std::sqrt(kG * b->spec.leg_length * 0.25);
    double fx = hs * M * (vd - cv.x()) * b->cfg.harness_forward;   /* x 1 (the default) is exact */
    for (int s = 0; s < NB_SEG_COUNT; s++)
        b->body[s]->applyCentralForce(btVector3(fx * b->spec.seg_mass[s] / M, 0, 0));
    /* torsional: trunk and waist toward upright and facing forward */
    double kt = b->cfg.harness_torsional * M * kG * b->spec.leg_length;
    const int segs[2] = {NB_SEG_TRUNK, NB_SEG_WAIST};
    double mtw = b->spec.seg_mass[NB_SEG_TRUNK] + b->spec.seg_mass[NB_SEG_WAIST];
    for (int i = 0; i < 2; i++) {
        int s = segs[i];
        btRigidBody *rb = b->body[s];
        double k = kt * b->spec.seg_mass[s] / mtw;
        const double *I = b->spec.seg_inertia[s];
        double imax = I[0] > I[1] ? (I[0] > I[2] ? I[0] : I[2]) : (I[1] > I[2] ? I[1] : I[2]);
        double c = 2 * std::sqrt(k * imax);
        btVector3 tq = -(k * rs) * rotvec(rb->getOrientation()) - c * rb->getAngularVelocity();
        rb->applyTorque(hs * tq);
    }
}

static void world_free(nb_biped *b)
{
    if (b->world) {
        for (int j = J_COUNT - 1; j >= 0; j--)
            if (b->joint[j]) b->world->removeConstraint(b->joint[j]);
        for (int s = NB_SEG_COUNT - 1; s >= 0; s--)
            if (b->body[s]) b->world->removeRigidBody(b->body[s]);
        if (b->ground) b->world->removeRigidBody(b->ground);
    }
    for (int j = 0; j < J_COUNT; j++) delete b->joint[j];
    for (int s = 0; s < NB_SEG_COUNT; s++) { delete b->body[s]; delete b->shape[s]; }
    delete b->ground;
    delete b->ground_shape;
    delete b->world;
    delete b->solver;
    delete b->bp;
    delete b->disp;
    delete b->ccfg;
}

struct NoIsland : public btSimulationIslandManager::IslandCallback {
    void processIsland(btCollisionObject **, int, btPersistentManifold **, int, int) {}
};

/* Grows Bullet's pair cache, hash tables, manifold and island arrays to their final sizes before the
 * first step, so that nb_biped_step never allocates later when legs first touch each other: every
 * segment is put in one place for one collision pass (every allowed pair then exists), the contacts
 * found are discarded and the real pose is restored. Deterministic like the rest. */
static void warm_caches(nb_biped *b)
{
    btTransform real[NB_SEG_COUNT], here;
    here.setIdentity();
    here.setOrigin(btVector3(0, 0, 0.05));
    for (int s = 0; s < NB_SEG_COUNT; s++) {
        real[s] = b->body[s]->getWorldTransform();
        b->body[s]->setWorldTransform(here);
    }
    b->world->performDiscreteCollisionDetection();
    NoIsland cb;
    b->world->getSimulationIslandManager()->buildAndProcessIslands(b->disp, b->world, &cb);
    for (int s = 0; s < NB_SEG_COUNT; s++) b->body[s]->setWorldTransform(real[s]);
    b->world->performDiscreteCollisionDetection();
    for (int i = 0; i < b->disp->getNumManifolds(); i++) b->disp->getManifoldByIndexInternal(i)->clearManifold();
}

static nb_status build(nb_biped *b, char *msg, size_t msg_size)
{
    const nb_body_spec &sp = b->spec;
    const nb_biped_config &cfg = b->cfg;

    btDefaultCollisionConstructionInfo ci;
    ci.m_defaultMaxPersistentManifoldPoolSize = 64;  /* a handful of pairs: keep world creation cheap */
    ci.m_defaultMaxCollisionAlgorithmPoolSize = 64;
    b->ccfg = new btDefaultCollisionConfiguration(ci);
    if (cfg.contact_multipoint) b->ccfg->setPlaneConvexMultipointIterations(3, 3);
    b->disp = new btCollisionDispatcher(b->ccfg);
    b->bp = new btDbvtBroadphase();
    b->solver = new NbSolver();
    b->world = new btDiscreteDynamicsWorld(b->disp, b->bp, b->solver, b->ccfg);
    b->world->setGravity(btVector3(0, 0, -kG));
    btContactSolverInfo &si = b->world->getSolverInfo();
    si.m_numIterations = cfg.solver_iterations;
    si.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
    si.m_splitImpulse = cfg.split_impulse;
    si.m_warmstartingFactor = cfg.warmstart;

    /* ground: a static plane z = 0 */
    b->ground_shape = new btStaticPlaneShape(btVector3(0, 0, 1), 0);
    {
        btRigidBody::btRigidBodyConstructionInfo gi(0, NULL, b->ground_shape);
        gi.m_friction = cfg.friction;
        gi.m_restitution = 0;
        b->ground = new btRigidBody(gi);
        b->world->addRigidBody(b->ground, G_GROUND, G_GROUND | G_TORSO | G_RIGHT | G_LEFT);
    }

    /* segment centres at the standing pose */
    const double z0 = 0.001;
    const double hf = sp.seg_size[NB_SEG_FOOT_R][2], hs = sp.seg_size[NB_SEG_SHANK_R][2];
    const double ht = sp.seg_size[NB_SEG_THIGH_R][2], hw = sp.seg_size[NB_SEG_WAIST][2];
    const double htr = sp.seg_size[NB_SEG_TRUNK][2], hy = sp.hip_offset;
    btVector3 centre[NB_SEG_COUNT];
    centre[NB_SEG_TRUNK] = btVector3(0, 0, z0 + hf + hs + ht + hw + htr / 2);
    centre[NB_SEG_WAIST] = btVector3(0, 0, z0 + hf + hs + ht + hw / 2);
    for (int side = 0; side < 2; side++) {
        double y = side == 0 ? -hy : hy;
        int base = side == 0 ? NB_SEG_THIGH_R : NB_SEG_THIGH_L;
        centre[base + 0] = btVector3(0, y, z0 + hf + hs + ht / 2);
        centre[base + 1] = btVector3(0, y, z0 + hf + hs / 2);
        centre[base + 2] = btVector3(sp.ankle_offset, y, z0 + hf / 2);
    }
    for (int s = 0; s < NB_SEG_COUNT; s++) {
        btVector3 half(sp.seg_size[s][0] / 2, sp.seg_size[s][1] / 2, sp.seg_size[s][2] / 2);
        b->shape[s] = new btBoxShape(half);
        btVector3 inertia(sp.seg_inertia[s][0], sp.seg_inertia[s][1], sp.seg_inertia[s][2]);
        btRigidBody::btRigidBodyConstructionInfo ri(sp.seg_mass[s], NULL, b->shape[s], inertia);
        ri.m_startWorldTransform.setIdentity();
        ri.m_startWorldTransform.setOrigin(centre[s]);
        ri.m_friction = cfg.friction;
        ri.m_restitution = 0;
        ri.m_linearDamping = cfg.linear_damping;
        ri.m_angularDamping = cfg.angular_damping;
        b->body[s] = new btRigidBody(ri);
        if ((s == NB_SEG_FOOT_R || s == NB_SEG_FOOT_L) && cfg.foot_spinning_friction > 0) {
            /* Bullet sets up a contact's torsional friction only when it has rolling friction too */
            b->body[s]->setSpinningFriction(cfg.foot_spinning_friction);
            b->body[s]->setRollingFriction(1e-9);
        }
        b->body[s]->setActivationState(DISABLE_DEACTIVATION);
        int group, mask;
        if (s <= NB_SEG_WAIST) { group = G_TORSO; mask = G_GROUND; }
        else if (s <= NB_SEG_FOOT_R) { group = G_RIGHT; mask = G_GROUND | G_LEFT; }
        else { group = G_LEFT; mask = G_GROUND | G_RIGHT; }
        b->world->addRigidBody(b->body[s], group, mask);
    }

    /* joints */
    struct { int a, bb; btVector3 pivot; } jd[J_COUNT] = {
        {NB_SEG_WAIST, NB_SEG_TRUNK, btVector3(0, 0, z0 + hf + hs + ht + hw)},
        {NB_SEG_WAIST, NB_SEG_THIGH_R, btVector3(0, -hy, z0 + hf + hs + ht)},
        {NB_SEG_THIGH_R, NB_SEG_SHANK_R, btVector3(0, -hy, z0 + hf + hs)},
        {NB_SEG_SHANK_R, NB_SEG_FOOT_R, btVector3(0, -hy, z0 + hf)},
        {NB_SEG_WAIST, NB_SEG_THIGH_L, btVector3(0, hy, z0 + hf + hs + ht)},
        {NB_SEG_THIGH_L, NB_SEG_SHANK_L, btVector3(0, hy, z0 + hf + hs)},
        {NB_SEG_SHANK_L, NB_SEG_FOOT_L, btVector3(0, hy, z0 + hf)},
    };
    for (int j = 0; j < J_COUNT; j++) {
        btRigidBody &A = *b->body[jd[j].a], &B = *b->body[jd[j].bb];
        b->joint_a[j] = jd[j].a;
        b->joint_b[j] = jd[j].bb;
        b->pivot_a[j] = jd[j].pivot - centre[jd[j].a];
        b->pivot_b[j] = jd[j].pivot - centre[jd[j].bb];
        btTransform fa, fb;
        fa.setIdentity();
        fb.setIdentity();
        fa.setOrigin(b->pivot_a[j]);
        fb.setOrigin(b->pivot_b[j]);
        if (j == J_KNEE_R || j == J_KNEE_L) {
            /* the hinge axis is the frame's z; turn it onto the world's y (then + = flexion, measured) */
            btQuaternion q(btVector3(1, 0, 0), SIMD_HALF_PI);
            fa.setRotation(q);
            fb.setRotation(q);
            btHingeConstraint *h = new btHingeConstraint(A, B, fa, fb, false);
            /* the pivot and the two locked axes; Bullet's default takes the world's m_erp (0.2) */
            if (cfg.joint_erp != 0.2) h->setParam(BT_CONSTRAINT_ERP, cfg.joint_erp, -1);
            b->joint[j] = h;
        } else {
            btGeneric6DofSpring2Constraint *c = new btGeneric6DofSpring2Constraint(A, B, fa, fb, RO_XYZ);
            for (int k = 0; k < 3; k++) {
                c->setLimit(k, 0, 0);
                if (cfg.joint_erp != 0.2) c->setParam(BT_CONSTRAINT_STOP_ERP, cfg.joint_erp, k);
            }
            b->joint[j] = c;
        }
        /* feedback only records the solver's impulses (zeroed each step): it changes no result */
        b->joint[j]->enableFeedback(true);
        b->joint[j]->setJointFeedback(&b->feedback[j]);
        b->world->addConstraint(b->joint[j], true);
    }
    /* ranges and motors */
    for (int d = 0; d < NB_DOF_COUNT; d++) {
        const DofMap &m = kDof[d];
        double k = bt_sign(d), lo = k * sp.dof_range[d][0], hi = k * sp.dof_range[d][1];
        if (lo > hi) { double t = lo; lo = hi; hi = t; }
        double tmax = sp.dof_torque[d] * cfg.torque_scale;
        if (m.axis < 0) {
            btHingeConstraint *h = static_cast<btHingeConstraint *>(b->joint[m.joint]);
            h->setLimit(lo, hi, 0.9, cfg.limit_erp);
            if (is_passive_dof(&cfg, d)) h->enableAngularMotor(false, 0, 0);  /* drive_knee sets it each step */
            else h->enableAngularMotor(tmax > 0, 0, tmax * cfg.dt);
        } else {
            btGeneric6DofSpring2Constraint *c = static_cast<btGeneric6DofSpring2Constraint *>(b->joint[m.joint]);
            c->setLimit(3 + m.axis, lo, hi);
            c->setParam(BT_CONSTRAINT_STOP_ERP, cfg.limit_erp, 3 + m.axis);
            if (is_spring_dof(&cfg, d)) {
                c->enableSpring(3 + m.axis, true);
                c->setStiffness(3 + m.axis, cfg.ankle_stiffness * sp.total_mass, false);
                c->setDamping(3 + m.axis, cfg.ankle_damping * sp.total_mass, true);
                c->setEquilibriumPoint(3 + m.axis, 0);
            } else if (tmax > 0) {
                c->enableMotor(3 + m.axis, true);
                c->setMaxMotorForce(3 + m.axis, tmax);
                c->setTargetVelocity(3 + m.axis, 0);
            }
        }
    }
    /* the hips' transverse axes: locked */
    for (int j = J_HIP_R; j <= J_HIP_L; j += J_HIP_L - J_HIP_R) {
        btGeneric6DofSpring2Constraint *c = static_cast<btGeneric6DofSpring2Constraint *>(b->joint[j]);
        c->setLimit(5, 0, 0);
        if (cfg.joint_erp != 0.2) c->setParam(BT_CONSTRAINT_STOP_ERP, cfg.joint_erp, 5);
    }

    warm_caches(b);
    for (int d = 0; d < NB_DOF_COUNT; d++) b->target[d] = 0;  /* the standing pose */
    read_angles(b);
    b->waist_z0 = centre[NB_SEG_WAIST].z();
    (void)msg;
    (void)msg_size;
    return NB_OK;
}

/* ---- API ------------------------------------------------------------------------------------ */

extern "C" {

nb_status nb_biped_create(const nb_morph *m, const nb_biped_config *cfg, nb_biped **out, char *msg, size_t msg_size)
{
    nb_biped_config def;
    nb_status st;
    if (!out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "out is NULL");
    *out = NULL;
    if (!m) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "morphology is NULL");
    if (!cfg) { nb_biped_config_default(&def); cfg = &def; }
    if ((st = nb_biped_config_validate(cfg, msg, msg_size)) != NB_OK) return st;
    nb_biped *b = static_cast<nb_biped *>(calloc(1, sizeof *b));
    if (!b) return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_biped_create: out of memory");
    if ((st = nb_body_spec_from_morph(m, &b->spec, msg, msg_size)) != NB_OK) { free(b); return st; }
    b->cfg = *cfg;
    nb__biped_spec_apply_config(&b->spec, cfg);
    try {
        st = build(b, msg, msg_size);
    } catch (const std::bad_alloc &) {
        st = nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_biped_create: out of memory in Bullet");
    } catch (...) {
        st = nb_fail(msg, msg_size, NB_ERR_INTERNAL, "nb_biped_create: unexpected exception in Bullet");
    }
    if (st != NB_OK) {
        try { world_free(b); } catch (...) {}
        free(b);
        return st;
    }
    *out = b;
    return NB_OK;
}

void nb_biped_destroy(nb_biped *b)
{
    if (!b) return;
    try { world_free(b); } catch (...) {}
    free(b);
}

nb_status nb_biped_set_targets(nb_biped *b, const double out01[NB_CTRL_COUNT], char *msg, size_t msg_size)
{
    if (!b || !out01) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_set_targets: b or out01 is NULL");
    for (int i = 0; i < NB_CTRL_COUNT; i++)
        if (!std::isfinite(out01[i]))
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_set_targets: target %d (%s) is not finite", i, nb_ctrl_name((nb_ctrl)i));
    for (int i = 0; i < NB_CTRL_COUNT; i++) {
        int d = kCtrlDof[i];
        double t = (out01[i] - 0.1) / 0.8;
        if (t < 0) t = 0;
        if (t > 1) t = 1;
        b->target[d] = b->spec.dof_range[d][0] + t * (b->spec.dof_range[d][1] - b->spec.dof_range[d][0]);
    }
    return NB_OK;
}

nb_status nb_biped_set_ankle_targets(nb_biped *b, const double out01[NB_BIPED_ANKLE_TARGETS], char *msg, size_t msg_size)
{
    static const char *const names[NB_BIPED_ANKLE_TARGETS] = {"ankle_r_sagittal", "ankle_r_coronal", "ankle_l_sagittal", "ankle_l_coronal"};
    if (!b || !out01) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_set_ankle_targets: b or out01 is NULL");
    for (int i = 0; i < NB_BIPED_ANKLE_TARGETS; i++)
        if (!std::isfinite(out01[i]))
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_set_ankle_targets: target %d (%s) is %g, not finite", i,
                           names[i], out01[i]);
    for (int i = 0; i < NB_BIPED_ANKLE_TARGETS; i++) {
        const int d = kAnkleDof[i];
        double t = (out01[i] - 0.1) / 0.8;
        if (t < 0) t = 0;
        if (t > 1) t = 1;
        /* the central 0.8 onto [-s h, s h], h the half-width of the ankle's range (Table I's are symmetric),
         * s = ankle_offset_range: 0.5 is no offset */
        b->ankle_off[d] = (2.0 * t - 1.0) * 0.5 * (b->spec.dof_range[d][1] - b->spec.dof_range[d][0]) * b->cfg.ankle_offset_range;
    }
    b->ankle_ctl = 1;
    return NB_OK;
}

nb_status nb_biped_set_dof_target(nb_biped *b, nb_dof d, double rad, char *msg, size_t msg_size)
{
    if (!b || (int)d < 0 || d >= NB_DOF_COUNT || !std::isfinite(rad)) return (!b) ? nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_set_dof_target: b is NULL")
                     : nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_set_dof_target: dof %d or its target %g is invalid", (int)d, rad);
    if (rad < b->spec.dof_range[d][0]) rad = b->spec.dof_range[d][0];
    if (rad > b->spec.dof_range[d][1]) rad = b->spec.dof_range[d][1];
    b->target[d] = rad;
    return NB_OK;
}

nb_status nb_biped_dof_targets(const nb_biped *b, double out[NB_DOF_COUNT], char *msg, size_t msg_size)
{
    if (!b || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_dof_targets: b or out is NULL");
    memcpy(out, b->target, sizeof b->target);
    return NB_OK;
}

nb_status nb_biped_set_harness(nb_biped *b, double hs, char *msg, size_t msg_size)
{
    if (!b || !std::isfinite(hs) || hs < 0 || hs > 1) return (!b) ? nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_set_harness: b is NULL")
                     : nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_set_harness: strength %g outside [0, 1]", hs);
    b->hs = hs;
    return NB_OK;
}

nb_status nb_biped_push(nb_biped *b, nb_segment s, const double impulse_ns[3], char *msg, size_t msg_size)
{
    if (!b || !impulse_ns) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_push: b or impulse_ns is NULL");
    if ((int)s < 0 || (int)s >= NB_SEG_COUNT)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_push: segment %d outside 0..%d", (int)s, NB_SEG_COUNT - 1);
    for (int i = 0; i < 3; i++)
        if (!std::isfinite(impulse_ns[i]))
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_push: impulse component %d is not finite", i);
    const btVector3 j(impulse_ns[0], impulse_ns[1], impulse_ns[2]);
    if (j.length() > NB_BIPED_PUSH_MAX_NS)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_push: |impulse| %g N s above %g", (double)j.length(),
                       NB_BIPED_PUSH_MAX_NS);
    b->body[s]->activate(true);
    b->body[s]->applyCentralImpulse(j);
    return NB_OK;
}

/* The joints' mechanical work in the last step: per joint, the constraint's torque about the pivot
 * (the torque on B less the moment of the pivot force about B's centre) dotted with the relative
 * angular velocity, |.| summed over joints (motors, limits and locked axes alike: the locked ones do
 * no work to speak of). */
static void accumulate_work(nb_biped *b)
{
    double w = 0;
    for (int j = 0; j < J_COUNT; j++) {
        const btRigidBody *A = b->body[b->joint_a[j]], *B = b->body[b->joint_b[j]];
        const btJointFeedback &f = b->feedback[j];
        btVector3 r = B->getCenterOfMassTransform() * b->pivot_b[j] - B->getCenterOfMassPosition();
        btVector3 tau = f.m_appliedTorqueBodyB - r.cross(f.m_appliedForceBodyB);
        w += std::fabs(tau.dot(B->getAngularVelocity() - A->getAngularVelocity()));
    }
    b->work += w * b->cfg.dt;
}

static nb_status step_once(nb_biped *b, char *msg, size_t msg_size)
{
    try {
        drive(b);
        apply_harness(b);
        b->world->stepSimulation(b->cfg.dt, 0);
        b->time += b->cfg.dt;
        b->steps++;
        for (int s = 0; s < NB_SEG_COUNT; s++) {
            const btRigidBody *rb = b->body[s];
            const btVector3 &p = rb->getCenterOfMassPosition();
            const btVector3 &v = rb->getLinearVelocity();
            const btVector3 &w = rb->getAngularVelocity();
            if (!finite3(p) || !finite3(v) || !finite3(w))
                return nb_fail(msg, msg_size, NB_ERR_UNSTABLE, "t=%.4f s: segment %s has a non-finite state",
                               b->time, nb_segment_name((nb_segment)s));
            if (v.length2() > kMaxLinSpeed * kMaxLinSpeed)
                return nb_fail(msg, msg_size, NB_ERR_UNSTABLE, "t=%.4f s: segment %s moves at %.1f m/s (> %.0f)",
                               b->time, nb_segment_name((nb_segment)s), v.length(), kMaxLinSpeed);
            if (w.length2() > kMaxAngSpeed * kMaxAngSpeed)
                return nb_fail(msg, msg_size, NB_ERR_UNSTABLE, "t=%.4f s: segment %s spins at %.1f rad/s (> %.0f)",
                               b->time, nb_segment_name((nb_segment)s), w.length(), kMaxAngSpeed);
        }
        b->gap = 0;
        for (int j = 0; j < J_COUNT; j++) {
            double g = joint_gap(b, j);
            if (!(g <= kMaxGap))
                return nb_fail(msg, msg_size, NB_ERR_UNSTABLE, "t=%.4f s: joint %s pulled apart by %.3f m (> %.2f)",
                               b->time, kJointName[j], g, kMaxGap);
            if (g > b->gap) b->gap = g;
        }
        read_angles(b);
        for (int d = 0; d < NB_DOF_COUNT; d++) {
            double a = b->angle[d];
            if (!(a >= b->spec.dof_range[d][0] - kMaxOverRange && a <= b->spec.dof_range[d][1] + kMaxOverRange))
                return nb_fail(msg, msg_size, NB_ERR_UNSTABLE,
                               "t=%.4f s: joint %s at %.3f rad, far outside its range [%.3f, %.3f]", b->time,
                               nb_dof_name((nb_dof)d), a, b->spec.dof_range[d][0], b->spec.dof_range[d][1]);
        }
        read_contacts(b);
        accumulate_work(b);
    } catch (const std::bad_alloc &) {
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_biped_step: out of memory in Bullet");
    } catch (...) {
        return nb_fail(msg, msg_size, NB_ERR_INTERNAL, "nb_biped_step: unexpected exception in Bullet");
    }
    return NB_OK;
}

nb_status nb_biped_step(nb_biped *b, char *msg, size_t msg_size)
{
    nb_status s;
    if (!b) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "biped is NULL");
    /* a world that diverged (or lost memory halfway through a step) is not stepped again */
    if (b->failed)
        return nb_fail(msg, msg_size, NB_ERR_STATE, "t=%.4f s: an earlier step failed; destroy this biped", b->time);
    s = step_once(b, msg, msg_size);
    if (s != NB_OK) b->failed = 1;
    return s;
}

nb_status nb_biped_sensors_get(const nb_biped *b, nb_biped_sensors *out, char *msg, size_t msg_size)
{
    if (!b || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_sensors_get: b or out is NULL");
    for (int i = 0; i < NB_CTRL_COUNT; i++) {
        int d = kCtrlDof[i];
        double lo = b->spec.dof_range[d][0], hi = b->spec.dof_range[d][1];
        double v = 2 * (b->angle[d] - lo) / (hi - lo) - 1;
        out->joint[i] = v < -1 ? -1 : v > 1 ? 1 : v;
    }
    btVector3 cp, cv;
    com_of(b, cp, cv);
    const int feet[2] = {NB_SEG_FOOT_R, NB_SEG_FOOT_L};
    for (int s = 0; s < 2; s++) {
        out->contact[s] = b->contact[s] ? -1.0 : 1.0;
        btVector3 fp = b->body[feet[s]]->getCenterOfMassPosition();
        out->foot_offset[s][0] = fp.x() - cp.x();
        out->foot_offset[s][1] = fp.y() - cp.y();
    }
    out->waist_height = b->body[NB_SEG_WAIST]->getCenterOfMassPosition().z();
    out->com_vel[0] = cv.x();
    out->com_vel[1] = cv.y();
    {   /* the vestibular sense: the waist's roll, pitch and yaw (nb_biped_sensors.waist_angles) */
        const btMatrix3x3 &R = b->body[NB_SEG_WAIST]->getCenterOfMassTransform().getBasis();
        const btVector3 fwd = R.getColumn(0), up = R.getColumn(2);
        const double n = std::sqrt(fwd.x() * fwd.x() + fwd.y() * fwd.y());
        const double yaw = n > 1e-9 ? std::atan2(fwd.y(), fwd.x()) : 0.0;
        const double c = std::cos(yaw), sn = std::sin(yaw);
        out->waist_angles[0] = std::atan2(-sn * up.x() + c * up.y(), up.z());
        out->waist_angles[1] = std::atan2(c * up.x() + sn * up.y(), up.z());
        out->waist_angles[2] = yaw;
    }
    if (b->cfg.sensor_frame == 1) {
        /* the waist's heading: its forward axis projected on the ground (a waist pitched 90 degrees,
         * never upright, keeps the world's frame) */
        const btVector3 fwd = b->body[NB_SEG_WAIST]->getCenterOfMassTransform().getBasis().getColumn(0);
        const double n = std::sqrt(fwd.x() * fwd.x() + fwd.y() * fwd.y());
        if (n > 1e-9) {
            const double c = fwd.x() / n, sn = fwd.y() / n;
            double *v[3] = {out->foot_offset[0], out->foot_offset[1], out->com_vel};
            for (int k = 0; k < 3; k++) {
                const double x = v[k][0], y = v[k][1];
                v[k][0] = c * x + sn * y;
                v[k][1] = -sn * x + c * y;
            }
        }
    }
    return NB_OK;
}

double nb_biped_time(const nb_biped *b) { return b ? b->time : 0.0; }

double nb_biped_dt(const nb_biped *b) { return b ? b->cfg.dt : 0.0; }

nb_status nb_biped_spec(const nb_biped *b, nb_body_spec *out, char *msg, size_t msg_size)
{
    if (!b || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_spec: b or out is NULL");
    *out = b->spec;
    return NB_OK;
}

nb_status nb_biped_joint_angles(const nb_biped *b, double out[NB_DOF_COUNT], char *msg, size_t msg_size)
{
    if (!b || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_joint_angles: b or out is NULL");
    memcpy(out, b->angle, sizeof b->angle);
    return NB_OK;
}

nb_status nb_biped_segment_pose(const nb_biped *b, nb_segment s, double pos[3], double quat[4], char *msg, size_t msg_size)
{
    if (!b || (int)s < 0 || s >= NB_SEG_COUNT) return (!b) ? nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_segment_pose: b is NULL")
                     : nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_segment_pose: segment %d out of range", (int)s);
    const btTransform &t = b->body[s]->getCenterOfMassTransform();
    if (pos) { pos[0] = t.getOrigin().x(); pos[1] = t.getOrigin().y(); pos[2] = t.getOrigin().z(); }
    if (quat) {
        btQuaternion q = t.getRotation();
        quat[0] = q.x(); quat[1] = q.y(); quat[2] = q.z(); quat[3] = q.w();
    }
    return NB_OK;
}

nb_status nb_biped_com(const nb_biped *b, double pos[3], double vel[3], char *msg, size_t msg_size)
{
    if (!b) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_com: b is NULL");
    btVector3 cp, cv;
    com_of(b, cp, cv);
    if (pos) { pos[0] = cp.x(); pos[1] = cp.y(); pos[2] = cp.z(); }
    if (vel) { vel[0] = cv.x(); vel[1] = cv.y(); vel[2] = cv.z(); }
    return NB_OK;
}

unsigned nb_biped_ground_mask(const nb_biped *b) { return b ? b->ground_mask : 0u; }

nb_status nb_biped_contacts(const nb_biped *b, int out[2], char *msg, size_t msg_size)
{
    if (!b || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_biped_contacts: b or out is NULL");
    out[0] = b->contact[0];
    out[1] = b->contact[1];
    return NB_OK;
}

double nb_biped_joint_gap(const nb_biped *b) { return b ? b->gap : 0.0; }

double nb_biped_work(const nb_biped *b) { return b ? b->work : 0.0; }

uint64_t nb_biped_state_hash(const nb_biped *b)
{
    uint64_t h = 1469598103934665603ULL;
    if (!b) return 0;
    for (int s = 0; s < NB_SEG_COUNT; s++) {
        const btRigidBody *rb = b->body[s];
        const btTransform &t = rb->getCenterOfMassTransform();
        double v[21];
        int n = 0;
        for (int i = 0; i < 3; i++) v[n++] = t.getOrigin()[i];
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) v[n++] = t.getBasis()[r][c];
        for (int i = 0; i < 3; i++) v[n++] = rb->getLinearVelocity()[i];
        for (int i = 0; i < 3; i++) v[n++] = rb->getAngularVelocity()[i];
        v[n++] = b->time;
        v[n++] = (double)b->contact[0] + 2.0 * b->contact[1];
        v[n++] = 0.0;
        const unsigned char *p = reinterpret_cast<const unsigned char *>(v);
        for (size_t i = 0; i < sizeof v; i++) { h ^= p[i]; h *= 1099511628211ULL; }
    }
    /* every joint angle (the measured state the sensors read), not just the first eight */
    const unsigned char *pa = reinterpret_cast<const unsigned char *>(b->angle);
    for (size_t i = 0; i < sizeof(double) * NB_DOF_COUNT; i++) { h ^= pa[i]; h *= 1099511628211ULL; }
    return h;
}

/* Test hook (lib/biped/biped_test.h): counts Bullet's btAlignedAlloc calls (its arrays, pools and
 * objects) from now on. Global: only for single-purpose test programs. */
static long g_bt_allocs;
static void *count_alloc(size_t n)
{
    __atomic_add_fetch(&g_bt_allocs, 1, __ATOMIC_SEQ_CST);
    return std::malloc(n);
}
static void count_free(void *p) { std::free(p); }

NB_HIDDEN void nb_biped_test_lift(nb_biped *b, double dz);
NB_HIDDEN void nb_biped_test_pin(nb_biped *b, int segment);
NB_HIDDEN void nb_biped_test_free_dof(nb_biped *b, int dof);
NB_HIDDEN double nb_biped_test_energy(const nb_biped *b, unsigned mask);
void nb_biped_test_lift(nb_biped *b, double dz)
{
    for (int s = 0; s < NB_SEG_COUNT; s++) {
        btTransform t = b->body[s]->getWorldTransform();
        t.setOrigin(t.getOrigin() + btVector3(0, 0, dz));
        b->body[s]->setWorldTransform(t);
        b->body[s]->setCenterOfMassTransform(t);
    }
    b->world->updateAabbs();
}
void nb_biped_test_pin(nb_biped *b, int s)
{
    btRigidBody *rb = b->body[s];
    rb->setMassProps(0, btVector3(0, 0, 0));
    rb->updateInertiaTensor();
    rb->setLinearVelocity(btVector3(0, 0, 0));
    rb->setAngularVelocity(btVector3(0, 0, 0));
}
void nb_biped_test_free_dof(nb_biped *b, int d)
{
    const DofMap &m = kDof[d];
    b->free_mask |= 1u << d;
    if (m.axis < 0) static_cast<btHingeConstraint *>(b->joint[m.joint])->enableAngularMotor(false, 0, 0);
    else static_cast<btGeneric6DofSpring2Constraint *>(b->joint[m.joint])->enableMotor(3 + m.axis, false);
}
double nb_biped_test_energy(const nb_biped *b, unsigned mask)
{
    double e = 0;
    for (int s = 0; s < NB_SEG_COUNT; s++) {
        if (!(mask >> s & 1u)) continue;
        const btRigidBody *rb = b->body[s];
        const double mass = b->spec.seg_mass[s];
        btVector3 v = rb->getLinearVelocity(), w = rb->getAngularVelocity();
        /* rotational energy in the body frame: 1/2 w_b . I w_b */
        btVector3 wb = rb->getCenterOfMassTransform().getBasis().transpose() * w;
        const double *I = b->spec.seg_inertia[s];
        e += 0.5 * mass * v.length2() + 0.5 * (I[0] * wb.x() * wb.x() + I[1] * wb.y() * wb.y() + I[2] * wb.z() * wb.z()) +
             mass * kG * rb->getCenterOfMassPosition().z();
    }
    return e;
}
NB_HIDDEN void nb_biped_test_count_bullet_allocs(void);
NB_HIDDEN long nb_biped_test_bullet_allocs(void);
void nb_biped_test_count_bullet_allocs(void) { btAlignedAllocSetCustom(count_alloc, count_free); }
long nb_biped_test_bullet_allocs(void) { return __atomic_load_n(&g_bt_allocs, __ATOMIC_SEQ_CST); }

}  // extern "C"
