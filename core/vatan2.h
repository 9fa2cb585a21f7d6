/* atan2 in straight-line arithmetic and selects, so that a loop of fixed
 * count over it vectorises (the chunk kernels, laws/membrane/xchunk.h).
 *
 * Why not libm's atan2: it is a call, with branches on the arguments, that
 * gcc cannot vectorise without -ffast-math; two of them were a third of
 * PF_WOVEN's chunk kernel (docs/bench.md).  Why one inline function for
 * both the vector and the scalar use: a point must get the same bits in a
 * chunk of eight and alone (the remainder of a block, nblock < 8, the point
 * update), and IEEE operations in SSE lanes round as they do one at a time
 * (-ffp-contract=off), so the same expression gives the same bits either
 * way.
 *
 * Method: t = min(|x|, |y|) / max(|x|, |y|) in [0, 1]; beyond tan(pi/8),
 * atan t = pi/4 + atan((t - 1) / (t + 1)), with the quotient formed in one
 * division; on |q| <= tan(pi/8), atan q = q + q s P(s), s = q^2, P of
 * degree 10 (Chebyshev interpolation of (atan q - q) / q^3, weight s, error
 * 0.05 ulp); then theta = k pi/4 + sign z for the octant (k = 0 .. 4, pi/4
 * split in two so k pi/4 is exact), and the sign of y.
 *
 * Accuracy, measured against glibc's atan2 (correctly rounded) by
 * tests/test_vatan2.c over dense sweeps of all quadrants, ratios from
 * 2^-1074 to 2^1023, denormal and huge arguments: at most 1.5 ulp (the
 * test's bound; the sweep's worst case is in its output).  The special
 * values are libm's: atan2(+-0, +0) = +-0, atan2(+-0, -0) = +-pi,
 * atan2(+-y, +-0) = +-pi/2, the infinities' multiples of pi/4, NaN for a
 * NaN argument. */
#ifndef PF_CORE_VATAN2_H
#define PF_CORE_VATAN2_H

#include <float.h>
#include <math.h>

/* Inlined even where the compiler would not (a call in a loop keeps it
 * from vectorising). */
#define PF_VATAN2_INLINE static inline __attribute__((always_inline))

/* (atan q - q) / q^3 on s = q^2 in [0, (2/3)^2]. */
PF_VATAN2_INLINE double pf_vatan2_poly(double s)
{
    double p = -2.12421883650275745e-03;
    p = p * s + 9.38575092781856850e-03;
    p = p * s + -2.08114113512821892e-02;
    p = p * s + 3.21026136617234142e-02;
    p = p * s + -4.06110986699979651e-02;
    p = p * s + 4.68457759853926001e-02;
    p = p * s + -5.24776351846601985e-02;
    p = p * s + 5.88011814288356277e-02;
    p = p * s + -6.66643496277796038e-02;
    p = p * s + 7.69229109042964126e-02;
    p = p * s + -9.09090830982971221e-02;
    p = p * s + 1.11111110888729631e-01;
    p = p * s + -1.42857142853813263e-01;
    p = p * s + 1.99999999999980249e-01;
    return p * s + -3.33333333333333315e-01;
}

/* |atan2(y, x)| for finite (x, y), not both zero (pf_vatan2_fix answers
 * the others).
 *
 * No select picks the result of an operation, and no flag comes from a
 * comparison: gcc does not speculate floating-point operations (they may
 * trap), it sinks a value used by one arm of a select into a branch, and a
 * 0/1 flag from a comparison becomes a branch too; any of these keeps a
 * loop from vectorising.  So the one select picks an input, the flags are
 * signs (copysign) turned into exact 0 and 1, and the choices are
 * arithmetic on them, exact for finite values. */
PF_VATAN2_INLINE double pf_vatan2_main(double y, double x)
{
    /* pi/4 = HI + LO; HI has 50 significant bits, so k HI is exact for k <= 4 */
    const double pio4_hi = 0x1.921fb54442d18p-1, pio4_lo = 0x1.1a62633145c07p-55;
    double ax = fabs(x), ay = fabs(y);
    double num = ay > ax ? ax : ay, den = ay > ax ? ay : ax;
    double sw = 0.5 + 0.5 * copysign(1.0, ay - ax);  /* 1: swapped, num = |x| */
    /* beyond 2/3: atan t = pi/4 + atan((t - 1) / (t + 1)), in one division;
     * num - den is exact there (Sterbenz), and so is 3 (den - num) for a
     * subnormal den (a product of a subnormal by 2/3 would not be) */
    double mid = 0.5 - 0.5 * copysign(1.0, 3.0 * (den - num) - den);
    /* scaled so that num + den stays finite, exactly: halved for den >= 1
     * (num >= 2/3 den is normal there), doubled below */
    double sc = 1.25 - 0.75 * copysign(1.0, den - 1.0);
    double hn = (num - den) * sc, hd = num * sc + den * sc;
    double q = (mid * hn + (1.0 - mid) * num) / (mid * hd + (1.0 - mid) * den);
    double s = q * q, z = q + q * s * pf_vatan2_poly(s);
    /* the octant: atan t = k pi/4 + z, k = mid; swapped pi/2 - that,
     * k = 2 - k; x < 0 (-0 included) pi - that, k = 4 - k */
    double nx = copysign(1.0, x);
    double k = mid + sw * (2.0 - 2.0 * mid);
    k = k + (1.0 - nx) * (2.0 - k);
    z = z * (1.0 - 2.0 * sw) * nx;
    return k * pio4_hi + (k * pio4_lo + z);
}

/* atan2(y, x) from pf_vatan2_main's t: the special values (zeros,
 * infinities, NaN) are libm's, then the sign of y. */
PF_VATAN2_INLINE double pf_vatan2_fix(double y, double x, double t)
{
    const double pi = 0x1.921fb54442d18p+1, pio2 = 0x1.921fb54442d18p+0;
    const double pio4 = 0x1.921fb54442d18p-1, pi3o4 = 0x1.2d97c7f3321d2p+1;
    double ax = fabs(x), ay = fabs(y);
    int xneg = copysign(1.0, x) < 0.0;
    if (ax == 0.0 && ay == 0.0)
        t = xneg ? pi : 0.0;
    else if (isinf(ax))
        t = isinf(ay) ? (xneg ? pi3o4 : pio4) : (xneg ? pi : 0.0);
    else if (isinf(ay))
        t = pio2;
    else if (isnan(x) || isnan(y))
        t = x + y;
    return copysign(t, y);
}

/* Whether pf_vatan2_fix changes more than the sign: both zero, or one
 * infinite or NaN (or, harmlessly, |x| + |y| overflowing). */
PF_VATAN2_INLINE int pf_vatan2_special(double y, double x)
{
    double s = fabs(x) + fabs(y);
    return s == 0.0 || !(s <= DBL_MAX);
}

static inline double pf_vatan2(double y, double x)
{
    return pf_vatan2_fix(y, x, pf_vatan2_main(y, x));
}

/* a[i] = pf_vatan2(y[i], x[i]), i < n, to the bit; n a constant where it is
 * inlined, so that the loops of fixed count over the main path and the
 * sign vectorise (-fopt-info-vec, docs/bench.md); the special values, rare,
 * are a branch per lane. */
static inline void pf_vatan2_lanes(int n, const double *restrict y, const double *restrict x,
                                   double *restrict a)
{
    for (int i = 0; i < n; i++)
        a[i] = pf_vatan2_main(y[i], x[i]);
    for (int i = 0; i < n; i++)
        a[i] = copysign(a[i], y[i]);
    /* the main path's t >= 0 where fix reads it (both finite) */
    for (int i = 0; i < n; i++)
        if (pf_vatan2_special(y[i], x[i]))
            a[i] = pf_vatan2_fix(y[i], x[i], fabs(a[i]));
}

#endif
