/* The bilateral controller (paper §III-B) and its embeddable run-time state. */
#include "neatbiped/controller.h"
#include "nb_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

struct nb_controller {
    nb_net *net;
    size_t net_state_bytes;   /* rounded up to 16 */
    int owned;                /* 1: from nb_controller_create (free it); 0: in caller memory */
    int num_inputs;           /* 11, 13 with the clock, 14 with the vestibular sense, 16 with both */
    int clock;                /* 1: inputs 11 and 12 are the clock's sin and cos */
    int vestibular;           /* 1: inputs 13-15 are the waist's roll, pitch and yaw */
    int gated;                /* 1: then the clock's half g and g times each continuous input (trial.gated_inputs) */
    int ankles;               /* 1: a 6-output genome, outputs 4 and 5 its side's ankle sagittal and coronal */
};

struct nb_controller_state {
    const nb_controller *ctrl;
    nb_controller_scales scales;
    nb_net_state *side[2];    /* 0 right, 1 left; both live in the host's memory after this header */
    double alpha;             /* output filter: 1 - exp(-period / tau); 1 = no filter */
    double filtered[NB_CTRL_COUNT];
    double ankle[NB_BIPED_ANKLE_TARGETS];   /* the last step's ankle targets (filtered), 0.5 = no offset */
    double clock_cycles;      /* clock: hz * period, cycles per tick (0 = phase held at 0) */
    double clock_tick;        /* ticks since the reset (an integer, exact in a double to 2^53) */
    double clock_offset;      /* phase at tick 0, cycles: 0, or 0.5 after the left foot's strike */
    int clock_reset;          /* 1: a foot strike restarts the phase (nb_controller_state_set_clock_reset) */
    double prev_contact[2];   /* the contact sensors of the previous step (-1 on the ground), for the strikes */
};

/* The standing pose in output units (nb_biped_set_targets): every controlled joint at 0 rad. The hip
 * coronal range [-pi/48, pi/24] has 0 at a third of the way; the knee's [0, 3 pi/4] at its lower end. */
static const double kPose01[NB_CTRL_COUNT] = {0.5, 0.1 + 0.8 / 3.0, 0.5, 0.1, 0.1 + 0.8 / 3.0, 0.5, 0.1};

const double *nb__controller_pose01(void) { return kPose01; }

#define NB_ALIGN16(n) (((n) + 15u) & ~(size_t)15u)

nb_status nb_controller_scales_for(const nb_morph *m, nb_controller_scales *out, char *msg, size_t msg_size)
{
    nb_body_spec spec;
    nb_status s;
    if (!m || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_controller_scales_for: NULL argument");
    s = nb_body_spec_from_morph(m, &spec, msg, msg_size);
    if (s != NB_OK) return s;
    /* Standing pose: foot, shank, thigh stacked, the waist's CoM half its length above the hips. */
    out->length = spec.leg_length;
    out->waist_height = spec.leg_length + 0.5 * spec.seg_size[NB_SEG_WAIST][2];
    out->speed = sqrt(9.81 * spec.leg_length * 0.25);
    return NB_OK;
}

int nb_controller_inputs_for(int clock, int vestibular)
{
    if ((clock != 0 && clock != 1) || (vestibular != 0 && vestibular != 1)) return -1;
    return NB_CONTROLLER_NUM_INPUTS + clock * NB_CONTROLLER_NUM_CLOCK_INPUTS + vestibular * NB_CONTROLLER_NUM_VESTIBULAR_INPUTS;
}

int nb_controller_inputs_for_gated(int clock, int vestibular, int gated)
{
    const int n = nb_controller_inputs_for(clock, vestibular);
    if (n < 0 || (gated != 0 && gated != 1) || (gated && !clock)) return -1;
    return gated ? n + NB_CONTROLLER_NUM_GATED_INPUTS + vestibular * NB_CONTROLLER_NUM_VESTIBULAR_INPUTS : n;
}

nb_status nb_controller_inputs_layout_gated(int n, int *clock, int *vestibular, int *gated, char *msg, size_t msg_size)
{
    int c, v, q;
    for (q = 0; q < 2; q++)
        for (c = 0; c < 2; c++)
            for (v = 0; v < 2; v++)
                if (nb_controller_inputs_for_gated(c, v, q) == n) {
                    if (clock) *clock = c;
                    if (vestibular) *vestibular = v;
                    if (gated) *gated = q;
                    return NB_OK;
                }
    return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "a controller genome has %d inputs (%d with the clock, %d with the "
                   "vestibular sense, %d with both; %d or %d with gated inputs), not %d", NB_CONTROLLER_NUM_INPUTS,
                   nb_controller_inputs_for(1, 0), nb_controller_inputs_for(0, 1), nb_controller_inputs_for(1, 1),
                   nb_controller_inputs_for_gated(1, 0, 1), nb_controller_inputs_for_gated(1, 1, 1), n);
}

nb_status nb_controller_inputs_layout(int n, int *clock, int *vestibular, char *msg, size_t msg_size)
{
    int c, v, q;
    if (nb_controller_inputs_layout_gated(n, &c, &v, &q, msg, msg_size) != NB_OK) return NB_ERR_INVALID_ARG;
    if (q)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "a controller genome of %d inputs has gated inputs, which "
                       "nb_controller_inputs_layout does not describe (nb_controller_inputs_layout_gated does)", n);
    if (clock) *clock = c;
    if (vestibular) *vestibular = v;
    return NB_OK;
}

static int inputs_ok(int n) { return nb_controller_inputs_layout_gated(n, NULL, NULL, NULL, NULL, 0) == NB_OK; }

int nb_controller_outputs_for(int ankles)
{
    if (ankles != 0 && ankles != 1) return -1;
    return NB_CONTROLLER_NUM_OUTPUTS + ankles * NB_CONTROLLER_NUM_ANKLE_OUTPUTS;
}

static int outputs_ok(int n) { return n == nb_controller_outputs_for(0) || n == nb_controller_outputs_for(1); }

static nb_status check_genome(const nb_genome *g, char *msg, size_t msg_size)
{
    if (!inputs_ok(nb_genome_num_inputs(g)) || !outputs_ok(nb_genome_num_outputs(g)))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG,
                       "controller genome must have %d inputs (%d with the clock, %d with the vestibular sense, %d with both) "
                       "and %d outputs (%d with the ankles), this one has %d and %d",
                       NB_CONTROLLER_NUM_INPUTS, nb_controller_inputs_for(1, 0), nb_controller_inputs_for(0, 1),
                       nb_controller_inputs_for(1, 1), NB_CONTROLLER_NUM_OUTPUTS, nb_controller_outputs_for(1),
                       nb_genome_num_inputs(g), nb_genome_num_outputs(g));
    return NB_OK;
}

static void set_layout(nb_controller *c, const nb_genome *g)
{
    c->num_inputs = nb_genome_num_inputs(g);
    nb_controller_inputs_layout_gated(c->num_inputs, &c->clock, &c->vestibular, &c->gated, NULL, 0);
    c->ankles = nb_genome_num_outputs(g) == nb_controller_outputs_for(1);
}

nb_status nb_controller_create(const nb_genome *g, nb_controller **out, char *msg, size_t msg_size)
{
    nb_controller *c;
    nb_status s;
    if (!g || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_controller_create: NULL argument");
    *out = NULL;
    if ((s = check_genome(g, msg, msg_size)) != NB_OK) return s;
    c = (nb_controller *)calloc(1, sizeof *c);
    if (!c) return nb_fail(msg, msg_size, NB_ERR_NOMEM, "nb_controller_create: out of memory");
    s = nb_net_compile(g, &c->net, msg, msg_size);
    if (s != NB_OK) { free(c); return s; }
    c->net_state_bytes = NB_ALIGN16(nb_net_state_size(c->net));
    set_layout(c, g);
    c->owned = 1;
    *out = c;
    return NB_OK;
}

/* Layout in caller memory: the nb_controller (aligned up to 16 inside mem), then the network. */
nb_status nb_controller_compiled_size(const nb_genome *g, size_t *bytes, char *msg, size_t msg_size)
{
    size_t nb = 0;
    nb_status s;
    if (bytes) *bytes = 0;
    if (!g || !bytes) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_controller_compiled_size: g or bytes is NULL");
    if (!inputs_ok(nb_genome_num_inputs(g)) || !outputs_ok(nb_genome_num_outputs(g)))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_controller_compiled_size: the genome has %d inputs and %d outputs, "
                       "a controller %d (%d with the clock, %d with the vestibular sense, %d with both) and %d (%d with the ankles)",
                       nb_genome_num_inputs(g), nb_genome_num_outputs(g), NB_CONTROLLER_NUM_INPUTS, nb_controller_inputs_for(1, 0),
                       nb_controller_inputs_for(0, 1), nb_controller_inputs_for(1, 1), NB_CONTROLLER_NUM_OUTPUTS,
                       nb_controller_outputs_for(1));
    if ((s = nb_net_compiled_size(g, &nb, msg, msg_size)) != NB_OK) return s;
    *bytes = 15 + NB_ALIGN16(sizeof(nb_controller)) + nb;
    return NB_OK;
}

nb_status nb_controller_create_into(const nb_genome *g, void *mem, size_t size, nb_controller **out, char *msg,
                                    size_t msg_size)
{
    size_t need = 0, pad;
    nb_controller *c;
    nb_status s;
    if (out) *out = NULL;
    if (!g || !mem || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_controller_create_into: NULL argument");
    if ((s = check_genome(g, msg, msg_size)) != NB_OK) return s;
    if ((s = nb_controller_compiled_size(g, &need, NULL, 0)) != NB_OK)
        return nb_fail(msg, msg_size, s, "nb_controller_create_into: invalid genome");
    if (size < need)
        return nb_fail(msg, msg_size, NB_ERR_BUFFER, "nb_controller_create_into: %zu bytes given, %zu needed", size, need);
    pad = (16 - ((uintptr_t)mem & 15u)) & 15u;
    c = (nb_controller *)((unsigned char *)mem + pad);
    memset(c, 0, sizeof *c);
    s = nb_net_compile_into(g, (unsigned char *)c + NB_ALIGN16(sizeof *c), size - pad - NB_ALIGN16(sizeof *c),
                            &c->net, msg, msg_size);
    if (s != NB_OK) return s;
    c->net_state_bytes = NB_ALIGN16(nb_net_state_size(c->net));
    set_layout(c, g);
    c->owned = 0;
    *out = c;
    return NB_OK;
}

void nb_controller_destroy(nb_controller *c)
{
    if (!c || !c->owned) return;
    nb_net_destroy(c->net);
    free(c);
}

const nb_net *nb_controller_net(const nb_controller *c) { return c ? c->net : NULL; }

int nb_controller_num_inputs(const nb_controller *c) { return c ? c->num_inputs : 0; }

int nb_controller_num_outputs(const nb_controller *c) { return c ? nb_controller_outputs_for(c->ankles) : 0; }

size_t nb_controller_state_size(const nb_controller *c)
{
    if (!c) return 0;
    return NB_ALIGN16(sizeof(nb_controller_state)) + 2 * c->net_state_bytes;
}

static int scales_ok(const nb_controller_scales *s)
{
    return s && isfinite(s->waist_height) && isfinite(s->speed) && isfinite(s->length) &&
           s->waist_height > 0 && s->speed > 0 && s->length > 0;
}

nb_status nb_controller_state_init(const nb_controller *c, const nb_controller_scales *scales, void *mem,
                                   size_t mem_size, nb_controller_state **out, char *msg, size_t msg_size)
{
    nb_controller_state *st;
    unsigned char *base = (unsigned char *)mem;
    size_t head = NB_ALIGN16(sizeof(nb_controller_state));
    int i;
    nb_status s;
    if (!c || !mem || !out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_controller_state_init: NULL argument");
    if (((uintptr_t)mem) % sizeof(double) != 0)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_controller_state_init: memory not aligned for double");
    if (mem_size < nb_controller_state_size(c))
        return nb_fail(msg, msg_size, NB_ERR_BUFFER, "nb_controller_state_init: %zu bytes given, %zu needed",
                       mem_size, nb_controller_state_size(c));
    if (!scales_ok(scales))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_controller_state_init: scales must be finite and > 0");
    st = (nb_controller_state *)mem;
    st->ctrl = c;
    st->scales = *scales;
    for (i = 0; i < 2; i++) {
        s = nb_net_state_init(c->net, base + head + (size_t)i * c->net_state_bytes, c->net_state_bytes, &st->side[i], NULL, 0);
        if (s != NB_OK) return nb_fail(msg, msg_size, s, "nb_controller_state_init: network state: %s", nb_status_str(s));
    }
    nb_net_state_set_side_bias(st->side[0], 1.0);
    nb_net_state_set_side_bias(st->side[1], -1.0);
    st->alpha = 1.0;
    memcpy(st->filtered, kPose01, sizeof st->filtered);
    for (i = 0; i < NB_BIPED_ANKLE_TARGETS; i++) st->ankle[i] = 0.5;
    st->clock_cycles = 0.0;
    st->clock_tick = 0.0;
    st->clock_offset = 0.0;
    st->clock_reset = 0;
    st->prev_contact[0] = st->prev_contact[1] = -1.0;   /* the standing pose: both feet down */
    *out = st;
    return NB_OK;
}

nb_status nb_controller_filter_alpha(double tau_s, double period_s, double *alpha, char *msg, size_t msg_size)
{
    if (!alpha) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "output filter: NULL alpha");
    if (!isfinite(tau_s) || tau_s < 0 || tau_s > 10)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "output filter: tau_s = %g is out of range [0, 10]", tau_s);
    if (!isfinite(period_s) || period_s <= 0 || period_s > 1)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "output filter: period_s = %g is out of range (0, 1]", period_s);
    *alpha = tau_s > 0 ? 1.0 - exp(-period_s / tau_s) : 1.0;
    return NB_OK;
}

nb_status nb_controller_state_set_filter(nb_controller_state *st, double tau_s, double period_s, char *msg,
                                         size_t msg_size)
{
    double a;
    nb_status s;
    if (!st) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "output filter: NULL state");
    if ((s = nb_controller_filter_alpha(tau_s, period_s, &a, msg, msg_size)) != NB_OK) return s;
    st->alpha = a;
    memcpy(st->filtered, kPose01, sizeof st->filtered);
    st->ankle[0] = st->ankle[1] = st->ankle[2] = st->ankle[3] = 0.5;
    return NB_OK;
}

void nb_controller_state_reset(nb_controller_state *st)
{
    if (!st) return;
    nb_net_state_reset(st->side[0]);
    nb_net_state_reset(st->side[1]);
    memcpy(st->filtered, kPose01, sizeof st->filtered);
    st->ankle[0] = st->ankle[1] = st->ankle[2] = st->ankle[3] = 0.5;
    st->clock_tick = 0.0;
    st->clock_offset = 0.0;
    st->prev_contact[0] = st->prev_contact[1] = -1.0;
}

nb_status nb_controller_state_set_clock(nb_controller_state *st, double hz, double period_s, char *msg, size_t msg_size)
{
    if (!st) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "clock: NULL state");
    if (!isfinite(hz) || hz < 0 || hz > 10)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "clock: hz = %g is out of range [0, 10]", hz);
    if (!isfinite(period_s) || period_s <= 0 || period_s > 1)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "clock: period_s = %g is out of range (0, 1]", period_s);
    if (hz > 0 && !st->ctrl->clock)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "clock: hz = %g, but the controller's genome has %d inputs, "
                       "none for the clock (%d with it)", hz, st->ctrl->num_inputs, st->ctrl->num_inputs + NB_CONTROLLER_NUM_CLOCK_INPUTS);
    st->clock_cycles = hz * period_s;
    st->clock_tick = 0.0;
    st->clock_offset = 0.0;
    return NB_OK;
}

nb_status nb_controller_state_set_clock_reset(nb_controller_state *st, int on, char *msg, size_t msg_size)
{
    if (!st) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "clock reset: NULL state");
    if (on != 0 && on != 1) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "clock reset: on = %d (0 or 1)", on);
    if (on && !st->ctrl->clock)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "clock reset: the controller's genome has %d inputs, none for "
                       "the clock (%d with it)", st->ctrl->num_inputs, st->ctrl->num_inputs + NB_CONTROLLER_NUM_CLOCK_INPUTS);
    st->clock_reset = on;
    return NB_OK;
}

static void inputs_of(const nb_controller_scales *sc, const nb_biped_sensors *s, int side,
                      double in[NB_CONTROLLER_NUM_INPUTS])
{
    /* The left network sees the world mirrored in the sagittal plane: lateral (y) quantities and
     * the spine's transverse rotation change sign. Per-side joint angles are already mirrored by
     * the biped, so one value means the same anatomical motion on both sides. */
    double m = side ? -1.0 : 1.0;
    int own = side, other = 1 - side;
    int hc = side ? NB_CTRL_HIP_L_CORONAL : NB_CTRL_HIP_R_CORONAL;
    in[0] = m * s->joint[NB_CTRL_SPINE_TRANSVERSE];
    in[1] = s->waist_height / sc->waist_height;
    in[2] = s->com_vel[0] / sc->speed;
    in[3] = m * s->com_vel[1] / sc->speed;
    in[4] = s->joint[hc];
    in[5] = s->joint[hc + 1];
    in[6] = s->joint[hc + 2];
    in[7] = s->foot_offset[own][0] / sc->length;
    in[8] = m * s->foot_offset[own][1] / sc->length;
    in[9] = s->contact[own];
    in[10] = s->contact[other];
}

nb_status nb_controller_inputs(const nb_controller_scales *sc, const nb_biped_sensors *s, int side,
                               double in[NB_CONTROLLER_NUM_INPUTS], char *msg, size_t msg_size)
{
    if (!sc || !s || !in) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_controller_inputs: scales, s or inputs is NULL");
    if (side != 0 && side != 1) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_controller_inputs: side %d (0 right, 1 left)", side);
    inputs_of(sc, s, side, in);
    return NB_OK;
}

/* Gated inputs (trial.gated_inputs): after the others, the gate g (+1 in the side's stance half of the
 * clock, -1 in the other) and g times each continuous input: 0-8, the clock's sin and cos, and the
 * vestibular ones. A product with +-1 is exact, so the C export gives the same bits. */
static void gate_inputs(double *in, int n, int vestibular, double g)
{
    int k = n - NB_CONTROLLER_NUM_GATED_INPUTS - (vestibular ? NB_CONTROLLER_NUM_VESTIBULAR_INPUTS : 0), i;
    const int last = NB_CONTROLLER_NUM_INPUTS + NB_CONTROLLER_NUM_CLOCK_INPUTS + (vestibular ? NB_CONTROLLER_NUM_VESTIBULAR_INPUTS : 0);
    in[k++] = g;
    for (i = 0; i < last; i++)
        if (i != 9 && i != 10) in[k++] = g * in[i];   /* not the contacts */
}

static int sensors_finite(const nb_biped_sensors *s)
{
    const double *v = (const double *)s;
    size_t i, n = sizeof *s / sizeof(double);
    for (i = 0; i < n; i++)
        if (!isfinite(v[i])) return 0;
    return 1;
}

nb_status nb_controller_step(nb_controller_state *st, const nb_biped_sensors *sensors, double t[NB_CTRL_COUNT], char *msg, size_t msg_size)
{
    double in[NB_CONTROLLER_MAX_INPUTS_GATED], sn = 0.0, cs = 1.0, gate = 1.0;
    const double *oR, *oL;
    const int clock = st && st->ctrl->clock;
    const int vi = NB_CONTROLLER_NUM_INPUTS + (clock ? NB_CONTROLLER_NUM_CLOCK_INPUTS : 0);   /* first vestibular input */
    if (!st || !sensors || !t) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_controller_step: st, sensors or targets is NULL");
    if (!sensors_finite(sensors)) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_controller_step: a sensor value is not finite");
    if (clock) {   /* the phase from the tick count: no drift, the same bits in the C export */
        double phi;
        if (st->clock_reset) {   /* a strike restarts the phase: right at 0, left at half a cycle */
            if (sensors->contact[0] < 0 && st->prev_contact[0] > 0) { st->clock_tick = 0.0; st->clock_offset = 0.0; }
            else if (sensors->contact[1] < 0 && st->prev_contact[1] > 0) { st->clock_tick = 0.0; st->clock_offset = 0.5; }
            st->prev_contact[0] = sensors->contact[0];
            st->prev_contact[1] = sensors->contact[1];
        }
        phi = fmod(st->clock_offset + st->clock_tick * st->clock_cycles, 1.0);   /* 0 + x = x */
        gate = phi < 0.5 ? 1.0 : -1.0;   /* gated inputs: the right leg's stance half */
        phi = 2.0 * M_PI * phi;
        sn = sin(phi);
        cs = cos(phi);
        st->clock_tick += 1.0;
    }
    inputs_of(&st->scales, sensors, 0, in);
    in[NB_CONTROLLER_NUM_INPUTS] = sn;   /* without a clock, overwritten by the vestibular inputs or unread */
    in[NB_CONTROLLER_NUM_INPUTS + 1] = cs;
    if (st->ctrl->vestibular) {
        in[vi] = sensors->waist_angles[0];
        in[vi + 1] = sensors->waist_angles[1];
        in[vi + 2] = sensors->waist_angles[2];
    }
    if (st->ctrl->gated) gate_inputs(in, st->ctrl->num_inputs, st->ctrl->vestibular, gate);
    nb_net_step(st->side[0], in);
    inputs_of(&st->scales, sensors, 1, in);
    in[NB_CONTROLLER_NUM_INPUTS] = -sn;   /* the left leg half a period later */
    in[NB_CONTROLLER_NUM_INPUTS + 1] = -cs;
    if (st->ctrl->vestibular) {   /* mirrored, as the lateral inputs: roll and yaw change sign */
        in[vi] = -sensors->waist_angles[0];
        in[vi + 1] = sensors->waist_angles[1];
        in[vi + 2] = -sensors->waist_angles[2];
    }
    if (st->ctrl->gated) gate_inputs(in, st->ctrl->num_inputs, st->ctrl->vestibular, -gate);
    nb_net_step(st->side[1], in);
    oR = nb_net_outputs(st->side[0]);
    oL = nb_net_outputs(st->side[1]);
    t[NB_CTRL_HIP_R_CORONAL] = oR[0];
    t[NB_CTRL_HIP_R_SAGITTAL] = oR[1];
    t[NB_CTRL_KNEE_R] = oR[2];
    t[NB_CTRL_HIP_L_CORONAL] = oL[0];
    t[NB_CTRL_HIP_L_SAGITTAL] = oL[1];
    t[NB_CTRL_KNEE_L] = oL[2];
    t[NB_CTRL_SPINE_TRANSVERSE] = 0.5 * (oR[3] + oL[3]);   /* the paper: the mean of the two outputs */
    if (st->alpha != 1.0) {   /* the first-order activation filter (exactly the targets above when off) */
        int i;
        for (i = 0; i < NB_CTRL_COUNT; i++) {
            st->filtered[i] = st->filtered[i] + st->alpha * (t[i] - st->filtered[i]);
            t[i] = st->filtered[i];
        }
    }
    if (st->ctrl->ankles) {   /* each side's ankle sagittal and coronal, through the same filter (from 0.5, no offset) */
        const double raw[NB_BIPED_ANKLE_TARGETS] = {oR[4], oR[5], oL[4], oL[5]};
        int i;
        for (i = 0; i < NB_BIPED_ANKLE_TARGETS; i++)
            st->ankle[i] = st->alpha != 1.0 ? st->ankle[i] + st->alpha * (raw[i] - st->ankle[i]) : raw[i];
    }
    return NB_OK;
}

nb_status nb_controller_ankle_targets(const nb_controller_state *st, double out01[NB_BIPED_ANKLE_TARGETS], char *msg, size_t msg_size)
{
    if (!st || !out01) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_controller_ankle_targets: st or out01 is NULL");
    memcpy(out01, st->ankle, sizeof st->ankle);
    return NB_OK;
}
