/* Private: the exponential of the network's logistic, shared by lib/net (scalar and SIMD paths)
 * and lib/export (which emits NB_POLY_EXP_BODY as C text, so an exported controller computes the
 * same bits). Not installed.
 *
 * e^x = 2^k e^r: x = k ln2 + r, |r| <= ln2/2 (k by the 1.5 * 2^52 rounding trick; ln2 split into
 * a head with 32 significant bits and a tail, so k * ln2_hi is exact); e^r = 1 + (r + r^2 P(r)),
 * P of degree 8 fitted by Remez iterations to the relative error of e^r on [-ln2/2, ln2/2]
 * (2.9e-16 before rounding), evaluated by Estrin's scheme (dependency depth 5 instead of
 * Horner's 9); 2^k from the exponent bits of t: bits(t) = 0x4338000000000000 + k, so
 * (bits(t) + 1023) << 52 = (k + 1023) << 52 modulo 2^64. x is clamped to [-708, 708]
 * (e^708 ~ 3e307). Only +, -, * and the final product, in a fixed order: no FMA may be fused
 * (GCC: -std=c99 implies -ffp-contract=off). Measured against libm over [-60, 60]: the logistic
 * 1/(1 + e^-z) within 3e-16 relative (tests/test_net.c). */
#ifndef NB_NET_EXP_H
#define NB_NET_EXP_H

#define NB_EXP_SHIFT 6755399441055744.0 /* 1.5 * 2^52 */
#define NB_EXP_LOG2E 1.4426950408889634
#define NB_EXP_LN2HI 6.93147180369123816490e-01
#define NB_EXP_LN2LO 1.90821492927058770002e-10
#define NB_EXP_P0 0.49999999999998324
#define NB_EXP_P1 0.16666666666611554
#define NB_EXP_P2 0.04166666666813645
#define NB_EXP_P3 0.008333333370870067
#define NB_EXP_P4 0.001388888851623632
#define NB_EXP_P5 0.00019841185236263995
#define NB_EXP_P6 2.4801931708105295e-05
#define NB_EXP_P7 2.7634990757133203e-06
#define NB_EXP_P8 2.7476800483935716e-07

/* The body of `double f(double x)`; needs <stdint.h> and <string.h>. */
#define NB_POLY_EXP_BODY                                                                           \
    {                                                                                              \
        double t, kd, r, r2, r4, p01, p23, p45, p67, p, scale;                                     \
        uint64_t bits;                                                                             \
        x = x > 708.0 ? 708.0 : x < -708.0 ? -708.0 : x;                                           \
        t = x * NB_EXP_LOG2E + NB_EXP_SHIFT;                                                       \
        kd = t - NB_EXP_SHIFT;                                                                     \
        r = (x - kd * NB_EXP_LN2HI) - kd * NB_EXP_LN2LO;                                           \
        r2 = r * r;                                                                                \
        r4 = r2 * r2;                                                                              \
        p01 = NB_EXP_P0 + NB_EXP_P1 * r;                                                           \
        p23 = NB_EXP_P2 + NB_EXP_P3 * r;                                                           \
        p45 = NB_EXP_P4 + NB_EXP_P5 * r;                                                           \
        p67 = NB_EXP_P6 + NB_EXP_P7 * r;                                                           \
        p = (p01 + p23 * r2) + (p45 + (p67 + NB_EXP_P8 * r2) * r2) * r4;                           \
        memcpy(&bits, &t, sizeof bits);                                                            \
        bits = (bits + 1023u) << 52;                                                               \
        memcpy(&scale, &bits, sizeof scale);                                                       \
        return (1.0 + (r + r2 * p)) * scale;                                                       \
    }

#endif
