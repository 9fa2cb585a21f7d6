/* The frame arithmetic of core/frames.c on a chunk of plane-stress points
 * (pf_xchunk, laws/membrane/xlaw.h), lane by lane, for the laws' chunk
 * kernels.
 *
 * Why not core/frames.c itself: its routines take one point's 3x3 arrays,
 * so a loop over points calls them one at a time and nothing vectorises.
 * Here each quantity is a row of PF_XCHUNK lanes and the loops over lanes
 * have a fixed count, which gcc vectorises at -O2.  The operations are those
 * of core/frames.c and core/tensor.h in the same order, the plane layout's
 * zero entries (U13, U23, the yarns' z components, de13, de23, de33)
 * included, so the results are the same to the bit, signed zeros too. */
#ifndef PF_LAWS_MEMBRANE_XCHUNK_H
#define PF_LAWS_MEMBRANE_XCHUNK_H

#include "core/clones.h"
#include "laws/membrane/xlaw.h"

#include <math.h>

/* The chunk path's entry functions (the kernels, vumat_'s copies and
 * checks) are built once per vector width (core/clones.h): AVX-512 (a whole
 * chunk in one vector), AVX2 (four lanes) and the baseline (16-byte SSE2),
 * to the bit the same.  What an entry calls must be PF_XCHUNK_INLINE. */
#define PF_XCHUNK_CLONES PF_CLONES
#define PF_XCHUNK_INLINE PF_CLONE_INLINE

/* A chunk's frame g_i = U a_i / |U a_i| (pf_frame_nonortho_unit). */
typedef struct {
    double g[2][3][PF_XCHUNK];   /* g_1, g_2: component j of lane i at g[y][j][i] */
    double n[2][PF_XCHUNK];      /* |U a_i|, the stretches */
    double c[PF_XCHUNK];         /* g_1 . g_2 */
    double s[PF_XCHUNK];         /* |g_1 x g_2|^2 (pf_xchunk_roots: its root) */
} pf_xchunk_frame;

/* The frame of the plane stretches U (rows 11, 22, 33, 12) on the unit
 * directions a1, a2 (pf_frame_unit's); a lane where pf_frame_nonortho_unit
 * fails gets bad[i] = 1. */
void pf_xchunk_frame_of(const double U[restrict 4][PF_XCHUNK], const double a1[restrict 3],
                        const double a2[restrict 3], pf_xchunk_frame *restrict f,
                        double bad[restrict PF_XCHUNK]);

/* x[i] = sqrt(x[i]), i < n; inlined with a constant n, the loop vectorises
 * (laws/membrane is built with -fno-math-errno: a sqrt that may set errno
 * is a scalar call; IEEE sqrt is correctly rounded, so the same bits). */
PF_XCHUNK_INLINE void pf_xchunk_roots(double *x, int n)
{
    for (int i = 0; i < n; i++)
        x[i] = sqrt(x[i]);
}

/* x . D y (pf_mat3_bilin) for the plane strain increment d11, d22, d12. */
PF_XCHUNK_INLINE double pf_xchunk_bilin(double d0, double d1, double d3, const double x[3],
                                        const double y[3])
{
    double t0 = d0 * y[0] + d3 * y[1] + 0.0 * y[2];
    double t1 = d3 * y[0] + d1 * y[1] + 0.0 * y[2];
    double t2 = 0.0 * y[0] + 0.0 * y[1] + 0.0 * y[2];
    return x[0] * t0 + x[1] * t1 + x[2] * t2;
}

/* Component (i, j) of s^11 g1g1 + s^22 g2g2 + s^12 (g1g2 + g2g1) (core/frames.c). */
PF_XCHUNK_INLINE double pf_xchunk_sig(const double s[3], double ai, double aj, double bi,
                                      double bj)
{
    return s[0] * ai * aj + s[1] * bi * bj + s[2] * (ai * bj + bi * aj);
}

#endif
