#include "driver/hosts/xblock.h"

#include "core/clones.h"
#include "core/msg.h"
#include "core/polar.h"
#include "core/tensor.h"
#include "vumat/layout.h"
#include "driver/hosts/abqerr.h"
#include "driver/hosts/guard.h"

#include <assert.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { XB_NARRAY = 22 };

/* The arrays' lengths per point, in the order point_at lays them out. */
static void lengths(int nsv, size_t sz[XB_NARRAY])
{
    const size_t n[XB_NARRAY] = {6, 3, 6, 6, 9, 9, 6, 6, (size_t)nsv, (size_t)nsv, 1, 1, 1, 1,
                                 3, 1, 1, 1, 1, 9, 9, 9};
    memcpy(sz, n, sizeof n);
}

/* The buffers of one set from p on, every array followed by its guard
 * words (guard.h). */
static void point_at(pf_xblock *w, double *p)
{
    double **slot[XB_NARRAY] = {&w->strain, &w->spin, &w->stretch0, &w->stretch1,
                                &w->defgrad0, &w->defgrad1, &w->stress0, &w->stress1,
                                &w->state0, &w->state1, &w->eint0, &w->eint1, &w->einel0,
                                &w->einel1, &w->coord, &w->charlen, &w->density, &w->temp,
                                &w->field, &w->F1, &w->R1, &w->U1};
    size_t sz[XB_NARRAY], gw = pf_guard_words((size_t)w->cap);
    lengths(w->nstatev, sz);
    for (size_t i = 0; i < XB_NARRAY; i++) {
        *slot[i] = p;
        p += sz[i] * (size_t)w->cap + gw;
    }
}

int pf_xblock_alloc(pf_xblock *w, int cap, int nsv)
{
    size_t sz[XB_NARRAY], total = 0, gw = pf_guard_words((size_t)cap);
    lengths(nsv, sz);
    for (size_t i = 0; i < XB_NARRAY; i++)
        total += sz[i] * (size_t)cap + gw;
    w->all = calloc(2 * total, sizeof(double));
    if (!w->all)
        return 0;
    w->cap = cap, w->nstatev = nsv;
    w->base[0] = w->all, w->base[1] = w->all + total;
    w->armed[0][0] = w->armed[1][0] = 0;
    w->set = 0;
    point_at(w, w->base[0]);
    return 1;
}

void pf_xblock_shape(pf_xblock *w, int n)
{
    int set = n == w->cap ? 0 : 1;
    if (set != w->set)
        w->set = set, point_at(w, w->base[set]);
}

void pf_xblock_free(pf_xblock *w)
{
    free(w->all);
    w->all = NULL;
}

/* Inline with a constant nc or nshr (pf_xblock_stage), the copies unroll
 * to straight stores. */
static inline void pack_sym(double *a, int nb, int i, int nc, const double M[9])
{
    PF_UNROLL(6)
    for (int j = 0; j < nc; j++)
        a[i + j * nb] = M[PF_IDX(pf_xsym_ij[j][0], pf_xsym_ij[j][1])];
}

static inline void pack_def(double *a, int nb, int i, int nshr, const double F[9])
{
    const int (*ij)[2] = pf_xdef_ij(nshr);
    PF_UNROLL(9)
    for (int j = 0; j < 3 + 2 * nshr; j++)
        a[i + j * nb] = F[PF_IDX(ij[j][0], ij[j][1])];
}

void pf_xblock_pack_sym(double *a, int nb, int i, int nc, const double M[9])
{
    pack_sym(a, nb, i, nc, M);
}

void pf_xblock_pack_def(double *a, int nb, int i, int nshr, const double F[9])
{
    pack_def(a, nb, i, nshr, F);
}

/* D = sym(dU Um^-1), S = axial(skew(dU Um^-1)). */
static pf_status increments(const double U0[9], const double U1[9], double D[9], double S[3])
{
    double dU[9], Um[9], Umi[9], L[9], W[9];
    pf_mat3_axpby(1.0, U1, -1.0, U0, dU);
    pf_mat3_axpby(0.5, U1, 0.5, U0, Um);
    if (!pf_mat3_inverse(Um, Umi))
        return pf_status_make(PF_ERR_SINGULAR, 1, 0.0, "singular mid-increment stretch");
    pf_mat3_mul(dU, Umi, L);
    pf_mat3_sym(L, D);
    pf_mat3_skew(L, W);
    pf_mat3_axial(W, S);
    return pf_status_ok();
}

/* The in-plane closed form in stages, on one point's scalars: the point
 * functions below chain them, and pf_xblock_kinematics_lanes runs each
 * stage over a chunk of lanes (loops that vectorise) with the libm calls
 * between them (hypot, sqrt) one lane at a time: the same operations, so
 * the same bits.  Failures are flags (selects, no branches).
 *
 * Not core/polar.c's pf_polar_decompose_plane, its twin (U from C = F^T F,
 * the scale by sqrt), which rounds differently: that one's bits are the
 * bending laws' (laws/bending/bend.c, which may call only core/), these
 * the hosts' (every point and rig output, the forming host, the R that
 * `plyform replay` rebuilds); one formula for both would move the last
 * digits of one side's outputs. */

/* polar_plane's test of F (1: det F > 0, F33 > 0, finite) and the sum and
 * difference whose hypot scales the rotation. */
PF_CLONE_INLINE int plane_start(double f11, double f12, double f21, double f22, double f33,
                                double *det, double *a, double *b)
{
    double d = f11 * f22 - f12 * f21;
    *det = d, *a = f11 + f22, *b = f21 - f12;
    return (d > 0.0) & (f33 > 0.0) & (fabs(d * f33) <= DBL_MAX);
}

/* hypot(a, b), the rotation's scale: |a| where b = 0 (a symmetric F:
 * picture frame, uniaxial, biaxial), which is hypot's answer to the bit
 * (the true value is a double, and glibc's hypot, faithful, returns it; it
 * returns ax + ay there), for a tenth of its cost. */
PF_CLONE_INLINE double plane_norm(double a, double b)
{
    return b == 0.0 ? fabs(a) : hypot(a, b);
}

/* R1 = [c -s; s c] and the in-plane stretch U1 = sym(R1^T F1), n = hypot(a, b). */
PF_CLONE_INLINE void plane_rotation(double f11, double f12, double f21, double f22, double a,
                                    double b, double n, double *c, double *s, double *u11,
                                    double *u22, double *u12)
{
    double cc = a / n, ss = b / n;
    double p = cc * f12 + ss * f22, q = -ss * f11 + cc * f21;
    *c = cc, *s = ss;
    *u11 = cc * f11 + ss * f21;
    *u22 = -ss * f12 + cc * f22;
    *u12 = 0.5 * (p + q);
}

/* increments() for in-plane U0, U1 (13, 23, 31, 32 zero: U1 from the
 * closed form, U0 its last value or I), bit for bit: the same operations
 * less the products of two zeros.  Each sum of the product and of the norm
 * starts from +0 and so is never -0, and adding a zero of either sign
 * leaves it as it is; on success Um is finite, so each of the zero
 * cofactors (c2, c5, c6, c7) is a zero and so is every product dropped.
 * The 3x3 inverse reduces to its 2x2 block and 1/Um33, with the general
 * formula's norm and test of singularity.  Components by their row-major
 * index (0, 1, 3, 4, 8); first stage: dU, Um's cofactors, det Um and the
 * square of its norm. */
typedef struct {
    double d0, d1, d3, d4, d8;      /* dU = U1 - U0 */
    double c0, c1, c3, c4, c8, det; /* of Um = (U0 + U1) / 2 */
} plane_rates;

PF_CLONE_INLINE double plane_rates_start(double a0, double a1, double a3, double a4, double a8,
                                         double b0, double b1, double b3, double b4, double b8,
                                         plane_rates *r)
{
    /* pf_mat3_axpby's operations, U0 = a, U1 = b */
    r->d0 = 1.0 * b0 + -1.0 * a0, r->d1 = 1.0 * b1 + -1.0 * a1, r->d3 = 1.0 * b3 + -1.0 * a3;
    r->d4 = 1.0 * b4 + -1.0 * a4, r->d8 = 1.0 * b8 + -1.0 * a8;
    double A0 = 0.5 * b0 + 0.5 * a0, A1 = 0.5 * b1 + 0.5 * a1, A3 = 0.5 * b3 + 0.5 * a3;
    double A4 = 0.5 * b4 + 0.5 * a4, A8 = 0.5 * b8 + 0.5 * a8;
    r->c0 = A4 * A8, r->c1 = 0.0 - A1 * A8, r->c3 = 0.0 - A3 * A8;
    r->c4 = A0 * A8, r->c8 = A0 * A4 - A1 * A3;
    r->det = A0 * r->c0 + A1 * r->c3;
    return 0.0 + A0 * A0 + A1 * A1 + A3 * A3 + A4 * A4 + A8 * A8;
}

/* 1 unless Um is singular (n = |Um|, the general inverse's test). */
PF_CLONE_INLINE int plane_rates_ok(double det, double n)
{
    return (fabs(det) > 1e-300 * n * n * n) & (fabs(det) <= DBL_MAX);
}

/* A test that implies plane_rates_ok without the square root (vectorises):
 * for |Um|^2 <= 1e4, |Um| <= 100 and the test's 1e-300 |Um|^3 rounds to at
 * most 1.0000000000000002e-294 (no product leaves the normal range), less
 * than 1e-293.  Where it fails, plane_rates_ok decides. */
PF_CLONE_INLINE int plane_rates_surely_ok(double det, double nn)
{
    return (nn <= 1e4) & (fabs(det) > 1e-293) & (fabs(det) <= DBL_MAX);
}

/* Second stage: D (11, 22, 33, 12 = 21) and the spin's 3 component. */
PF_CLONE_INLINE void plane_rates_end(const plane_rates *r, double *D0, double *D4, double *D8,
                                     double *D1, double *S2)
{
    double det = r->det;
    double i0 = r->c0 / det, i1 = r->c1 / det, i3 = r->c3 / det, i4 = r->c4 / det;
    double i8 = r->c8 / det;
    double L0 = 0.0 + r->d0 * i0 + r->d1 * i3, L1 = 0.0 + r->d0 * i1 + r->d1 * i4;
    double L3 = 0.0 + r->d3 * i0 + r->d4 * i3, L4 = 0.0 + r->d3 * i1 + r->d4 * i4;
    double L8 = 0.0 + r->d8 * i8;
    *D0 = 0.5 * (L0 + 1.0 * L0), *D4 = 0.5 * (L4 + 1.0 * L4), *D8 = 0.5 * (L8 + 1.0 * L8);
    *D1 = 0.5 * (L1 + 1.0 * L3);
    *S2 = 0.5 * (0.5 * (L3 + -1.0 * L1) - 0.5 * (L1 + -1.0 * L3));
}

static pf_status increments_plane(const double U0[9], const double U1[9], double D[9],
                                  double S[3])
{
    plane_rates r;
    double nn = plane_rates_start(U0[0], U0[1], U0[3], U0[4], U0[8], U1[0], U1[1], U1[3],
                                  U1[4], U1[8], &r);
    double D0, D4, D8, D1, S2;
    if (!plane_rates_ok(r.det, sqrt(nn)))
        return pf_status_make(PF_ERR_SINGULAR, 1, 0.0, "singular mid-increment stretch");
    plane_rates_end(&r, &D0, &D4, &D8, &D1, &S2);
    memset(D, 0, 9 * sizeof(double));
    D[0] = D0, D[4] = D4, D[8] = D8, D[1] = D[3] = D1;   /* L1 + L3 = L3 + L1 */
    S[0] = S[1] = 0.0;
    S[2] = S2;
    return pf_status_ok();
}

/* R1, U1 of an in-plane F1 in closed form (pf_xblock_kinematics_plane);
 * inline in each of its callers, the fast paths. */
PF_CLONE_INLINE pf_status polar_plane(const double F1[9], double R1[9], double U1[9])
{
    double det, a, b, c, s, u11, u22, u12;
    if (!plane_start(F1[0], F1[1], F1[3], F1[4], F1[8], &det, &a, &b))
        return pf_status_make(PF_ERR_SINGULAR, 0, det * F1[8], "det F <= 0");
    plane_rotation(F1[0], F1[1], F1[3], F1[4], a, b, plane_norm(a, b), &c, &s, &u11, &u22,
                   &u12);
    pf_mat3_identity(R1);
    R1[0] = c, R1[1] = -s, R1[3] = s, R1[4] = c;
    memset(U1, 0, 9 * sizeof(double));
    U1[0] = u11, U1[4] = u22, U1[1] = U1[3] = u12;
    U1[8] = F1[8];
    return pf_status_ok();
}

static inline __attribute__((always_inline)) pf_status kinematics_plane(
    const double U0[9], const double F1[9], double R1[9], double U1[9], double D[9],
    double S[3])
{
    pf_status st = polar_plane(F1, R1, U1);
    if (st.code != PF_OK)
        return st;
    if (U0[2] == 0.0 && U0[5] == 0.0 && U0[6] == 0.0 && U0[7] == 0.0)
        return increments_plane(U0, U1, D, S);
    return increments(U0, U1, D, S);
}

pf_status pf_xblock_kinematics_plane(const double U0[9], const double F1[9], double R1[9],
                                     double U1[9], double D[9], double S[3])
{
    return kinematics_plane(U0, F1, R1, U1, D, S);
}

enum { XL = 8 };   /* lanes per chunk of pf_xblock_kinematics_lanes */

/* The columns of an nshr = 1 block of nb points: F1 (defgrad order 11, 22,
 * 33, 12, 21) and U0 (stretch order 11, 22, 33, 12) in; strainInc,
 * relSpinInc, stretchNew, defgradNew and the caller's U1 out.  Point i up
 * to its hypot: 1 if polar_plane's test holds. */
static inline __attribute__((always_inline)) int lane_start(int nb, const double *restrict F1,
                                                            int i, double *a, double *b)
{
    double det;
    return plane_start(F1[i], F1[i + 3 * nb], F1[i + 4 * nb], F1[i + nb], F1[i + 2 * nb], &det,
                       a, b);
}

/* Point i from its hypot n on: the stretch, the rates, the staged columns;
 * det Um and the square of its norm returned for the singularity test. */
static inline __attribute__((always_inline)) void lane_end(
    int nb, const double *restrict F1, const double *restrict U0, double *restrict strain,
    double *restrict spin, double *restrict stretch, double *restrict defgrad,
    double *restrict U1, double *restrict cs, int i, double a, double b, double n, double *det,
    double *nn)
{
    double f11 = F1[i], f22 = F1[i + nb], f33 = F1[i + 2 * nb], f12 = F1[i + 3 * nb];
    double f21 = F1[i + 4 * nb], w = U0[i + 3 * nb], c, s, u11, u22, u12;
    plane_rotation(f11, f12, f21, f22, a, b, n, &c, &s, &u11, &u22, &u12);
    if (cs)
        cs[i] = c, cs[i + nb] = s;
    plane_rates r;
    *nn = plane_rates_start(U0[i], w, w, U0[i + nb], U0[i + 2 * nb], u11, u12, u12, u22, f33,
                            &r);
    *det = r.det;
    plane_rates_end(&r, &strain[i], &strain[i + nb], &strain[i + 2 * nb],
                    &strain[i + 3 * nb], &spin[i]);
    stretch[i] = U1[i] = u11, stretch[i + nb] = U1[i + nb] = u22;
    stretch[i + 2 * nb] = U1[i + 2 * nb] = f33, stretch[i + 3 * nb] = U1[i + 3 * nb] = u12;
    defgrad[i] = f11, defgrad[i + nb] = f22, defgrad[i + 2 * nb] = f33;
    defgrad[i + 3 * nb] = f12, defgrad[i + 4 * nb] = f21;
}

/* The lanes of a chunk are independent: a lane's columns (nb apart) never
 * meet another lane's, which gcc cannot see for an unknown nb. */
#if defined(__GNUC__) && !defined(__clang__)
#define XL_INDEPENDENT _Pragma("GCC ivdep")
#else
#define XL_INDEPENDENT
#endif

/* Points i0 .. i0 + XL - 1 (restrict: the loops over the lanes
 * vectorise); *bad counts those whose closed form failed.  hypot is a
 * call: taken only in the lanes where plane_norm needs it. */
PF_CLONE_INLINE void lanes_chunk(int nb, const double *restrict F1, const double *restrict U0,
                                 double *restrict strain, double *restrict spin,
                                 double *restrict stretch, double *restrict defgrad,
                                 double *restrict U1, double *restrict cs, int i0,
                                 double *bad)
{
    double a[XL], b[XL], n[XL], det[XL], nn[XL], ok[XL];
    XL_INDEPENDENT
    for (int j = 0; j < XL; j++)
        ok[j] = lane_start(nb, F1, i0 + j, &a[j], &b[j]) ? 1.0 : 0.0;
    double skew = 0.0;
    for (int j = 0; j < XL; j++)
        n[j] = fabs(a[j]), skew += b[j] == 0.0 ? 0.0 : 1.0;
    for (int j = 0; skew > 0.0 && j < XL; j++)
        n[j] = plane_norm(a[j], b[j]);
    XL_INDEPENDENT
    for (int j = 0; j < XL; j++)
        lane_end(nb, F1, U0, strain, spin, stretch, defgrad, U1, cs, i0 + j, a[j], b[j], n[j],
                 &det[j], &nn[j]);
    double sure = 0.0;
    for (int j = 0; j < XL; j++)
        sure += ((ok[j] == 1.0) & plane_rates_surely_ok(det[j], nn[j])) ? 1.0 : 0.0;
    for (int j = 0; sure < XL && j < XL; j++)
        *bad += ok[j] == 1.0 && plane_rates_ok(det[j], sqrt(nn[j])) ? 0.0 : 1.0;
}

/* The whole block, R1's cosine and sine into cs unless it is NULL (a
 * constant in each caller below: the test folds away). */
PF_CLONE_INLINE int kinematics_lanes(pf_xblock *w, int n, const double *F1, const double *U0,
                                     double *U1, double *cs)
{
    double bad = 0.0, a, b, det, nn;
    int i = 0;
    for (; i + XL <= n; i += XL)
        lanes_chunk(n, F1, U0, w->strain, w->spin, w->stretch1, w->defgrad1, U1, cs, i, &bad);
    for (; i < n; i++) {
        int ok = lane_start(n, F1, i, &a, &b);
        lane_end(n, F1, U0, w->strain, w->spin, w->stretch1, w->defgrad1, U1, cs, i, a, b,
                 plane_norm(a, b), &det, &nn);
        bad += ok && plane_rates_ok(det, sqrt(nn)) ? 0.0 : 1.0;
    }
    return bad == 0.0 ? 0 : -1;
}

/* Built per vector width (core/clones.h): at AVX-512 a chunk is a vector. */
PF_CLONES int pf_xblock_kinematics_lanes(pf_xblock *w, int n, const double *F1,
                                         const double *U0, double *U1)
{
    return kinematics_lanes(w, n, F1, U0, U1, NULL);
}

PF_CLONES int pf_xblock_kinematics_lanes_rot(pf_xblock *w, int n, const double *F1,
                                             const double *U0, double *U1, double *cs)
{
    return kinematics_lanes(w, n, F1, U0, U1, cs);
}

static int in_plane(const double F[9])
{
    return F[2] == 0.0 && F[5] == 0.0 && F[6] == 0.0 && F[7] == 0.0;
}

/* The closed form where it applies, and where it fails the general
 * decomposition, whose answer (its message) the failure then is. */
pf_status pf_xblock_polar(const double F[9], double R[9], double U[9])
{
    if (in_plane(F)) {
        pf_status st = polar_plane(F, R, U);
        if (st.code == PF_OK)
            return st;
    }
    return pf_polar_decompose(F, R, U);
}

/* Out of line: its frame (the general inverse's temporaries) is not set up
 * on the in-plane path. */
static __attribute__((noinline)) pf_status kinematics_general(const double U0[9],
                                                              const double F1[9],
                                                              double R1[9], double U1[9],
                                                              double D[9], double S[3])
{
    pf_status st = pf_polar_decompose(F1, R1, U1);
    if (st.code != PF_OK)
        return st;
    return increments(U0, U1, D, S);
}

pf_status pf_xblock_kinematics(const double U0[9], const double F1[9], double R1[9],
                               double U1[9], double D[9], double S[3])
{
    if (in_plane(F1)) {
        pf_status st = kinematics_plane(U0, F1, R1, U1, D, S);
        if (st.code == PF_OK)
            return st;
    }
    return kinematics_general(U0, F1, R1, U1, D, S);
}

static inline void stage_new_as(pf_xblock *w, int nb, int i, int nshr, const double D[9],
                                const double S[3], const double U1[9], const double F1[9])
{
    int nc = 3 + nshr;
    pack_sym(w->strain, nb, i, nc, D);
    if (nshr == 1)
        w->spin[i] = S[2];
    else
        for (int j = 0; j < 3; j++)
            w->spin[i + j * nb] = S[j];
    pack_sym(w->stretch1, nb, i, nc, U1);
    pack_def(w->defgrad1, nb, i, nshr, F1);
}

static inline void stage_as(pf_xblock *w, int nb, int i, int nshr, const double D[9],
                            const double S[3], const double U0[9], const double U1[9],
                            const double F0[9], const double F1[9])
{
    stage_new_as(w, nb, i, nshr, D, S, U1, F1);
    pack_sym(w->stretch0, nb, i, 3 + nshr, U0);
    pack_def(w->defgrad0, nb, i, nshr, F0);
}

void pf_xblock_stage(pf_xblock *w, int nb, int i, int nshr, const double D[9],
                     const double S[3], const double U0[9], const double U1[9],
                     const double F0[9], const double F1[9])
{
    if (nshr == 1)
        stage_as(w, nb, i, 1, D, S, U0, U1, F0, F1);
    else
        stage_as(w, nb, i, 3, D, S, U0, U1, F0, F1);
}

void pf_xblock_stage_new(pf_xblock *w, int nb, int i, int nshr, const double D[9],
                         const double S[3], const double U1[9], const double F1[9])
{
    if (nshr == 1)
        stage_new_as(w, nb, i, 1, D, S, U1, F1);
    else
        stage_new_as(w, nb, i, 3, D, S, U1, F1);
}

enum { XB_NGUARD = 19 };

/* The arrays vumat_ is handed, as sized for this call (n points). */
static void guards(const pf_xblock *w, int n, int nshr, int nsv, pf_guard g[XB_NGUARD])
{
    const size_t nc = 3 + (size_t)nshr, nf = 3 + 2 * (size_t)nshr, b = (size_t)n;
    const char *cmp = "components", *dep = "*DEPVAR";
    const pf_guard all[XB_NGUARD] = {
        {w->strain, nc, b, PF_GUARD_COLUMNS, "strainInc", cmp},
        {w->spin, (size_t)nshr, b, PF_GUARD_COLUMNS, "relSpinInc", cmp},
        {w->stretch0, nc, b, PF_GUARD_COLUMNS, "stretchOld", cmp},
        {w->stretch1, nc, b, PF_GUARD_COLUMNS, "stretchNew", cmp},
        {w->defgrad0, nf, b, PF_GUARD_COLUMNS, "defgradOld", cmp},
        {w->defgrad1, nf, b, PF_GUARD_COLUMNS, "defgradNew", cmp},
        {w->stress0, nc, b, PF_GUARD_COLUMNS, "stressOld", cmp},
        {w->stress1, nc, b, PF_GUARD_COLUMNS, "stressNew", cmp},
        {w->state0, (size_t)nsv, b, PF_GUARD_COLUMNS, "stateOld", dep},
        {w->state1, (size_t)nsv, b, PF_GUARD_COLUMNS, "stateNew", dep},
        {w->eint0, 1, b, PF_GUARD_COLUMNS, "enerInternOld", cmp},
        {w->eint1, 1, b, PF_GUARD_COLUMNS, "enerInternNew", cmp},
        {w->einel0, 1, b, PF_GUARD_COLUMNS, "enerInelasOld", cmp},
        {w->einel1, 1, b, PF_GUARD_COLUMNS, "enerInelasNew", cmp},
        {w->coord, 3, b, PF_GUARD_COLUMNS, "coordMp", cmp},
        {w->charlen, 1, b, PF_GUARD_COLUMNS, "charLength", cmp},
        {w->density, 1, b, PF_GUARD_COLUMNS, "density", cmp},
        {w->temp, 1, b, PF_GUARD_COLUMNS, "tempOld/tempNew", cmp},
        {w->field, 0, b, PF_GUARD_COLUMNS, "fieldOld/fieldNew (nfieldv 0)", cmp},
    };
    memcpy(g, all, sizeof all);
}

int pf_xblock_call(pf_xblock *w, pf_vumat_fn vumat, int n, int nshr, int nstatev,
                   const double *props, int nprops, double t, double dt, const char *name)
{
    assert(n >= 1 && n <= w->cap && nstatev >= 0 && nstatev <= w->nstatev &&
           (nshr == 1 || nshr == 3) && "a block within the buffers pf_xblock_alloc made");
    int ndir = 3, nsv = nstatev, nfv = 0, lanneal = 0;
    double time = t;
    pf_guard g[XB_NGUARD];
    guards(w, n, nshr, nsv, g);
    int *armed = w->armed[w->set];
    if (!(armed[0] == n && armed[1] == nshr && armed[2] == nsv))
        pf_guard_arm(g, XB_NGUARD);
    armed[0] = 0;
    pf_abqerr_reset();
    vumat(&n, &ndir, &nshr, &nsv, &nfv, &nprops, &lanneal, &time, &time, &dt, name,
          w->coord, w->charlen, props, w->density, w->strain, w->spin, w->temp,
          w->stretch0, w->defgrad0, w->field, w->stress0, w->state0, w->eint0, w->einel0,
          w->temp, w->stretch1, w->defgrad1, w->field, w->stress1, w->state1, w->eint1,
          w->einel1, 80);
    char err[200];
    if (pf_guard_check(g, XB_NGUARD, "vumat_", err, sizeof err))
        pf_abqerr_host_error(err);   /* the cause of whatever else went wrong */
    else
        armed[0] = n, armed[1] = nshr, armed[2] = nsv;
    return pf_abqerr_failed() ? -1 : 0;
}

void pf_xblock_name(const char *material, char name[80])
{
    pf_fortran_name(name, 80, material);
}
