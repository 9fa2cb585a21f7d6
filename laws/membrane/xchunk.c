#include "laws/membrane/xchunk.h"

#include <float.h>
#include <math.h>

enum { W = PF_XCHUNK };

/* t = U a (pf_mat3_vec) for yarn y of lane i, and |t|. */
PF_XCHUNK_INLINE void lane_image(const double U[restrict 4][W], int i, const double a[3],
                                 pf_xchunk_frame *restrict f, int y)
{
    double t0 = U[0][i] * a[0] + U[3][i] * a[1] + 0.0 * a[2];
    double t1 = U[3][i] * a[0] + U[1][i] * a[1] + 0.0 * a[2];
    double t2 = 0.0 * a[0] + 0.0 * a[1] + U[2][i] * a[2];
    f->g[y][0][i] = t0, f->g[y][1][i] = t1, f->g[y][2][i] = t2;
    f->n[y][i] = sqrt(t0 * t0 + t1 * t1 + t2 * t2);
}

PF_XCHUNK_INLINE void images(const double U[restrict 4][W], const double *a1,
                             const double *a2, pf_xchunk_frame *restrict f)
{
    const double a[3] = {a1[0], a1[1], a1[2]}, b[3] = {a2[0], a2[1], a2[2]};
    for (int i = 0; i < W; i++) {
        lane_image(U, i, a, f, 0);
        lane_image(U, i, b, f, 1);
    }
}

/* g_i = t_i / |t_i|, cos12 and |g_1 x g_2|^2; unit_image's and frame_cos'
 * failures flag the lane. */
PF_XCHUNK_INLINE void units(pf_xchunk_frame *restrict f, double bad[restrict W])
{
    for (int i = 0; i < W; i++) {
        double n1 = f->n[0][i], n2 = f->n[1][i], b = bad[i];
        double a0 = f->g[0][0][i] / n1, a1 = f->g[0][1][i] / n1, a2 = f->g[0][2][i] / n1;
        double b0 = f->g[1][0][i] / n2, b1 = f->g[1][1][i] / n2, b2 = f->g[1][2][i] / n2;
        f->g[0][0][i] = a0, f->g[0][1][i] = a1, f->g[0][2][i] = a2;
        f->g[1][0][i] = b0, f->g[1][1][i] = b1, f->g[1][2][i] = b2;
        double c = a0 * b0 + a1 * b1 + a2 * b2;
        double x0 = a1 * b2 - a2 * b1, x1 = a2 * b0 - a0 * b2, x2 = a0 * b1 - a1 * b0;
        f->c[i] = c;
        f->s[i] = x0 * x0 + x1 * x1 + x2 * x2;
        /* selects, not &&: a branch would stop the loop vectorising */
        b = n1 > 0.0 ? b : 1.0, b = n1 <= DBL_MAX ? b : 1.0;
        b = n2 > 0.0 ? b : 1.0, b = n2 <= DBL_MAX ? b : 1.0;
        bad[i] = fabs(c) < 1.0 ? b : 1.0;
    }
}

PF_XCHUNK_CLONES void pf_xchunk_frame_of(const double U[restrict 4][W],
                                          const double a1[restrict 3],
                                          const double a2[restrict 3],
                                          pf_xchunk_frame *restrict f, double bad[restrict W])
{
    images(U, a1, a2, f);
    units(f, bad);
}
