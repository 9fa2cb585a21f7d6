/* atan2 in straight-line arithmetic, so that a loop of fixed count over it
 * vectorises (the chunk kernels, laws/membrane/xchunk.h), libm only.
 *
 * Why not libm's atan2: it is a call, with branches on the arguments, that
 * gcc cannot vectorise without -ffast-math; two of them were a third of
 * PF_WOVEN's chunk kernel (docs/bench.md).  Why one definition for the
 * vector and the scalar use: a point must get the same bits in a chunk of
 * eight and alone (the remainder of a block, nblock < 8, the point update),
 * and IEEE operations in SSE lanes round as they do one at a time
 * (-ffp-contract=off), so the same expression gives the same bits either
 * way (tests/test_vatan2.c checks it, and through vumat_ for PF_WOVEN).
 *
 * Method: t = min(|x|, |y|) / max(|x|, |y|) in [0, 1]; beyond 2/3,
 * atan t = pi/4 + atan((t - 1) / (t + 1)) (t - 1 exact); on |q| <= 2/3,
 * atan q = q + q s P(s), s = q^2, P of degree 14 (Chebyshev interpolation
 * of (atan q - q) / q^3 with weight s: 0.06 ulp); then theta = k pi/4 +- z
 * for the octant (k = 0 .. 4; pi/4 in two parts, so that k pi/4 is exact),
 * and the sign of y.
 *
 * Accuracy against atan2l (long double): at most 1.54 ulp measured, over
 * 8e7 arguments (every quadrant, ratios from 2^-2097 to 2^2097, subnormal
 * and huge arguments, results at the binade boundaries), and below 1.7 ulp
 * by the error analysis: the quotient t's half ulp (a whole ulp of the
 * result when t is one binade above atan t, times 1 / (1 + t^2)), the
 * polynomial's 0.06, the roundings of q s P and of the sums.
 * tests/test_vatan2.c asserts 1.6 ulp on its own 1.4e6 arguments; libm's
 * atan2 is within 0.52 ulp.  Special values are libm's to the bit:
 * atan2(+-0, +0) = +-0, atan2(+-0, -0) = +-pi, atan2(+-y, +-0) = +-pi/2,
 * the infinities' multiples of pi/4, NaN for a NaN argument. */
#ifndef PF_CORE_VATAN2_H
#define PF_CORE_VATAN2_H

#include <float.h>
#include <math.h>

/* Inlined even where the compiler would not (a call in a loop keeps it
 * from vectorising). */
#define PF_VATAN2_INLINE static inline __attribute__((always_inline))

/* (atan q - q) / q^3 on s = q^2 in [0, (2/3)^2]: its two leading terms by
 * Horner (the rounding that counts), the rest in Estrin's order (a short
 * dependency chain: Horner's fifteen steps were a point's latency). */
PF_VATAN2_INLINE double pf_vatan2_poly(double s)
{
    const double s2 = s * s, s4 = s2 * s2, s8 = s4 * s4;
    double p0 = -1.42857142853813263e-01 + 1.11111110888729631e-01 * s;
    double p1 = -9.09090830982971221e-02 + 7.69229109042964126e-02 * s;
    double p2 = -6.66643496277796038e-02 + 5.88011814288356277e-02 * s;
    double p3 = -5.24776351846601985e-02 + 4.68457759853926001e-02 * s;
    double p4 = -4.06110986699979651e-02 + 3.21026136617234142e-02 * s;
    double p5 = -2.08114113512821892e-02 + 9.38575092781856850e-03 * s;
    double p6 = -2.12421883650275745e-03;
    double q0 = p0 + p1 * s2, q1 = p2 + p3 * s2, q2 = p4 + p5 * s2;
    double e = (q0 + q1 * s4) + (q2 + p6 * s4) * s8;
    return -3.33333333333333315e-01 + s * (1.99999999999980249e-01 + s * e);
}

/* |atan2(y, x)|, or NaN (pf_vatan2_special answers those).
 *
 * No select picks the result of an operation, and no flag comes from a
 * comparison: gcc does not speculate floating-point operations (they may
 * trap), it sinks a value used by one arm of a select into a branch, and a
 * 0/1 flag from a comparison becomes a branch too; any of these keeps the
 * loop from vectorising.  So the one select picks an input, the flags are
 * signs (copysign) turned into exact 0 and 1, and the choices are
 * arithmetic on them, exact for finite values. */
PF_VATAN2_INLINE double pf_vatan2_main(double y, double x)
{
    /* pi/4 = HI + LO; HI has 50 significant bits, so k HI is exact for k <= 4 */
    const double pio4_hi = 0x1.921fb54442d18p-1, pio4_lo = 0x1.1a62633145c07p-55;
    double ax = fabs(x), ay = fabs(y);
    double num = ax < ay ? ax : ay, den = ay > ax ? ay : ax;
    double sw = 0.5 + 0.5 * copysign(1.0, ay - ax);  /* 1: swapped, num = |x| */
    /* beyond 2/3: atan t = pi/4 + atan((t - 1) / (t + 1)), t - 1 exact */
    double t = num / den, mid = 0.5 - 0.5 * copysign(1.0, 2.0 / 3.0 - t);
    double q = mid * ((t - 1.0) / (t + 1.0)) + (1.0 - mid) * t;
    double s = q * q, z = q + q * s * pf_vatan2_poly(s);
    /* the octant: atan t = k pi/4 + z, k = mid; swapped pi/2 - that,
     * k = 2 - k; x < 0 (-0 included) pi - that, k = 4 - k */
    double nx = copysign(1.0, x);
    double k = mid + sw * (2.0 - 2.0 * mid);
    k = k + (1.0 - nx) * (2.0 - k);
    z = z * (1.0 - 2.0 * sw) * nx;
    return k * pio4_hi + (k * pio4_lo + z);
}

/* |atan2(y, x)| where pf_vatan2_main's is NaN: both zero, both infinite,
 * or a NaN argument (finite / infinite comes out right of the main path). */
PF_VATAN2_INLINE double pf_vatan2_special(double y, double x)
{
    const double pi = 0x1.921fb54442d18p+1;
    const double pio4 = 0x1.921fb54442d18p-1, pi3o4 = 0x1.2d97c7f3321d2p+1;
    int xneg = copysign(1.0, x) < 0.0;
    if (x == 0.0 && y == 0.0)
        return xneg ? pi : 0.0;
    if (isinf(x) && isinf(y))
        return xneg ? pi3o4 : pio4;
    return x + y;
}

static inline double pf_vatan2(double y, double x)
{
    double t = pf_vatan2_main(y, x);
    return copysign(isnan(t) ? pf_vatan2_special(y, x) : t, y);
}

/* a[i] = pf_vatan2(y[i], x[i]), i < n, to the bit; n a constant where it is
 * inlined, so that the loops of fixed count over the main path and the
 * sign vectorise (-fopt-info-vec, docs/bench.md).  The special values, rare,
 * are a branch per lane, taken only when the main results' sum (four
 * running sums, which vectorise; each result is in [0, pi] or NaN) is NaN. */
PF_VATAN2_INLINE void pf_vatan2_lanes(int n, const double *restrict y, const double *restrict x,
                                      double *restrict a)
{
    for (int i = 0; i < n; i++)
        a[i] = pf_vatan2_main(y[i], x[i]);
    double z0 = 0.0, z1 = 0.0, z2 = 0.0, z3 = 0.0;
    int i = 0;
    for (; i + 4 <= n; i += 4)
        z0 += a[i], z1 += a[i + 1], z2 += a[i + 2], z3 += a[i + 3];
    for (; i < n; i++)
        z0 += a[i];
    if (isnan((z0 + z1) + (z2 + z3)))
        for (i = 0; i < n; i++)
            if (isnan(a[i]))
                a[i] = pf_vatan2_special(y[i], x[i]);
    for (i = 0; i < n; i++)
        a[i] = copysign(a[i], y[i]);
}

#endif
