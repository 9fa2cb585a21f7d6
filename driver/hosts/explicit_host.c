#include "driver/hosts/explicit_host.h"

#include "core/clones.h"
#include "core/tensor.h"
#include "vumat/layout.h"
#include "driver/hosts/abqerr.h"
#include "driver/hosts/steptime.h"
#include "driver/hosts/xblock.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const pf_xhost_columns[PF_XHOST_NCOLUMNS] = {
    "time", "F11", "F12", "F13", "F21", "F22", "F23", "F31", "F32", "F33",
    "LE11", "LE22", "LE33", "LE12", "LE13", "LE23",
    "S11", "S22", "S33", "S12", "S13", "S23",
    "GN_S11", "GN_S22", "GN_S33", "GN_S12", "GN_S13", "GN_S23",
    "ENER_INTERN", "ENER_INELAS"};

typedef struct xthread xthread;

/* Two sets of points: the state after the last accepted increment (cur) and
 * the answer of the latest try (1 - cur); accepting swaps them.  Of each
 * set, the stress, state and energies are kept as vumat_'s arrays of each
 * block (img), copied into and out of the block buffers whole, and into
 * the points (s_gn, state, energies) only for the increments read; the
 * stretch and defgrad there too, as the host staged them (the record the
 * next increment's Old arrays are, whatever the VUMAT did to its copy).
 * The kinematic state of a block is in one of two forms (planar): the
 * record's columns, which the whole-block closed form reads and writes
 * (pf_xblock_kinematics_lanes: nshr = 1, the usual case), the points' F, R
 * and U formed from them only when read (load_points); or the points' F,
 * R and U, which the point-by-point kinematics read (3D, the packaging
 * call, and a block where the closed form failed). */
struct pf_xhost {
    const pf_xhost_config *cfg;
    pf_xhost_point *pts[2];
    double *state[2];        /* npoints x nstatev each, point-major */
    double *img[2];          /* npoints x per_point each, block by block */
    size_t per_point;
    double *fixed;           /* npoints x 6: coordMp, charLength, density, temp, as img */
    unsigned char *planar[2]; /* per block: 1 if the set's F and U are img's columns */
    int cur;
    xthread *th;
    int nth;
    char name[80];
};
typedef struct pf_xhost xhost;

/* What plane stress hands in strainInc(k,3), the slot the VUMAT must fill
 * with the thickness strain increment, in place of the 0 the kinematics
 * give: the smallest subnormal.  Added to any normal number it leaves it
 * unchanged to the bit, so a law that reads the slot before writing it gets
 * the answer it would get from 0; and the host can tell whether the slot
 * was written at all (a law that never writes it keeps F33 = 1). */
#define THICK_SENTINEL 0x1p-1074

/* nshr = 1: plane stress, plane strain or axisymmetric. */
static int two_d(const pf_xhost_config *c)
{
    return c->plane_stress || c->plane_strain;
}

/* Points in the block whose first point is first. */
static int block_n(const pf_xhost_config *c, int first)
{
    return c->npoints - first < c->nblock ? c->npoints - first : c->nblock;
}

/* A block's part of one set's img: vumat_'s stressNew, stateNew,
 * enerInternNew, enerInelasNew, stretchNew, defgradNew for its n points. */
typedef struct {
    double *s, *sv, *eint, *einel, *U, *F;
    int n;
} ximage;

static ximage image_of(const xhost *h, int set, int first)
{
    const pf_xhost_config *c = h->cfg;
    size_t nc = two_d(c) ? 4 : 6;
    ximage m;
    m.n = block_n(c, first);
    m.s = h->img[set] + (size_t)first * h->per_point;
    m.sv = m.s + nc * (size_t)m.n;
    m.eint = m.sv + (size_t)c->nstatev * (size_t)m.n;
    m.einel = m.eint + m.n;
    m.U = m.einel + m.n;
    m.F = m.U + nc * (size_t)m.n;
    return m;
}

/* The Old arrays of the block at first: the accepted set's image. */
static void stage_old(const xhost *h, pf_xblock *w, int first)
{
    const pf_xhost_config *c = h->cfg;
    ximage m = image_of(h, h->cur, first);
    size_t n = (size_t)m.n, nshr = two_d(c) ? 1 : 3, d = sizeof(double);
    memcpy(w->stress0, m.s, (3 + nshr) * n * d);
    memcpy(w->state0, m.sv, (size_t)c->nstatev * n * d);
    memcpy(w->eint0, m.eint, n * d);
    memcpy(w->einel0, m.einel, n * d);
    memcpy(w->stretch0, m.U, (3 + nshr) * n * d);
    memcpy(w->defgrad0, m.F, (3 + 2 * nshr) * n * d);
}

/* The VUMAT's answer (stressNew, stateNew, the energies) of the block at
 * first into the tried set's image. */
static void unstage_new(xhost *h, const pf_xblock *w, int first)
{
    const pf_xhost_config *c = h->cfg;
    ximage m = image_of(h, 1 - h->cur, first);
    size_t n = (size_t)m.n, nshr = two_d(c) ? 1 : 3, d = sizeof(double);
    memcpy(m.s, w->stress1, (3 + nshr) * n * d);
    memcpy(m.sv, w->state1, (size_t)c->nstatev * n * d);
    memcpy(m.eint, w->eint1, n * d);
    memcpy(m.einel, w->einel1, n * d);
}

/* The staged stretchNew and defgradNew of the block at first into the
 * tried set's image (the point-by-point kinematics; the whole-block form
 * writes the image itself). */
static void record_new(xhost *h, const pf_xblock *w, int first)
{
    ximage m = image_of(h, 1 - h->cur, first);
    size_t n = (size_t)m.n, nshr = two_d(h->cfg) ? 1 : 3, d = sizeof(double);
    memcpy(m.U, w->stretch1, (3 + nshr) * n * d);
    memcpy(m.F, w->defgrad1, (3 + 2 * nshr) * n * d);
}

/* The points' F, R and U of the block at first from its image's columns
 * (an nshr = 1 block in the planar form): R as the closed form had it
 * (pf_xblock_polar of the same F: the same bits). */
static void load_points(xhost *h, int set, int first)
{
    ximage m = image_of(h, set, first);
    size_t n = (size_t)m.n;
    for (size_t i = 0; i < n; i++) {
        pf_xhost_point *p = &h->pts[set][(size_t)first + i];
        double *F = p->F, *U = p->U, Ur[9];
        memset(F, 0, sizeof p->F), memset(U, 0, sizeof p->U);
        F[0] = m.F[i], F[4] = m.F[i + n], F[8] = m.F[i + 2 * n];
        F[1] = m.F[i + 3 * n], F[3] = m.F[i + 4 * n];
        U[0] = m.U[i], U[4] = m.U[i + n], U[8] = m.U[i + 2 * n];
        U[1] = U[3] = m.U[i + 3 * n];
        pf_xblock_polar(F, p->R, Ur);
    }
}

/* The inputs that never change, laid out once per block as vumat_ takes
 * them: coordMp (the point's number, 3 columns), charLength, density,
 * tempOld = tempNew. */
static double *fixed_of(const xhost *h, int first, int *n)
{
    *n = block_n(h->cfg, first);
    return h->fixed + 6 * (size_t)first;
}

static void init_fixed(xhost *h)
{
    const pf_xhost_config *c = h->cfg;
    for (int first = 0; first < c->npoints; first += c->nblock) {
        int n;
        double *f = fixed_of(h, first, &n);
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < 3; j++)
                f[i + j * n] = (double)(first + i);
            f[i + 3 * n] = c->char_length, f[i + 4 * n] = c->density;
            f[i + 5 * n] = c->temperature;
        }
    }
}

static void stage_fixed(const xhost *h, pf_xblock *w, int first)
{
    int n;
    const double *f = fixed_of(h, first, &n);
    size_t d = sizeof(double) * (size_t)n;
    memcpy(w->coord, f, 3 * d);
    memcpy(w->charlen, f + 3 * n, d);
    memcpy(w->density, f + 4 * n, d);
    memcpy(w->temp, f + 5 * n, d);
}

/* Point k's stress, state and energies from its set's image (for the
 * block's first point, the block's F, R and U if in the planar form). */
static void read_point(xhost *h, int set, int k)
{
    const pf_xhost_config *c = h->cfg;
    int first = k - k % c->nblock, i = k - first, nc = two_d(c) ? 4 : 6;
    ximage m = image_of(h, set, first);
    if (i == 0 && h->planar[set][first / c->nblock])
        load_points(h, set, first);
    pf_xhost_point *p = &h->pts[set][k];
    for (int j = 0; j < nc; j++)
        p->s_gn[j] = m.s[i + j * m.n];
    for (int j = 0; j < c->nstatev; j++)
        h->state[set][(size_t)k * c->nstatev + j] = m.sv[i + j * m.n];
    p->e_intern = m.eint[i], p->e_inelas = m.einel[i];
}

/* Kinematics of point k over [t0, t1], staged in the block buffers (the
 * Old arrays: stage_old); F, R and U at t1 formed in place in the tried set
 * (the packaging call's are I, as there already). */
static int stage_point(xhost *h, pf_xblock *w, int nb, int i, int k, double t1,
                       int packaging, char *err, size_t errlen)
{
    const pf_xhost_config *c = h->cfg;
    const pf_xhost_point *p = &h->pts[h->cur][k];
    pf_xhost_point *p1 = &h->pts[1 - h->cur][k];
    int nshr = two_d(c) ? 1 : 3;
    double *F1 = p1->F, *R1 = p1->R, *U1 = p1->U;
    double D[9], S[9];
    if (packaging) {
        /* Fictitious strains, as Abaqus' data-check call: only a stable,
         * finite response is asked for. */
        static const double fict[6] = {1e-6, -3e-7, 2e-7, 5e-7, 1e-7, 4e-7};
        pf_mat3_identity(F1), pf_mat3_identity(R1), pf_mat3_identity(U1);
        for (int j = 0; j < 6; j++)
            D[PF_IDX(pf_xsym_ij[j][0], pf_xsym_ij[j][1])] =
                D[PF_IDX(pf_xsym_ij[j][1], pf_xsym_ij[j][0])] = fict[j];
        S[0] = S[1] = S[2] = 0.0;
    } else {
        pf_path_eval(&c->paths[k], t1, F1);
        if (two_d(c))
            F1[2] = F1[5] = F1[6] = F1[7] = 0.0;
        if (c->plane_stress)
            F1[8] = p->F[8];   /* thickness stretch is the material's answer */
        pf_status st = pf_xblock_kinematics(p->U, F1, R1, U1, D, S);
        if (st.code != PF_OK) {
            if (st.index == 1)
                snprintf(err, errlen, "point %d at t = %g: singular mid-increment stretch",
                         k + 1, t1);
            else
                snprintf(err, errlen, "point %d at t = %g: %s (det F = %g)", k + 1, t1,
                         st.what, st.value);
            return 0;
        }
    }
    pf_xblock_stage_new(w, nb, i, nshr, D, S, U1, F1);
    double *e33 = &w->strain[i + 2 * nb];
    if (c->plane_stress && !packaging && *e33 == 0.0 && !signbit(*e33))
        *e33 = THICK_SENTINEL;
    return 1;
}

/* Checks the VUMAT's answer for point k and integrates its thickness (into
 * the tried set's F and U, and the record's defgrad and stretch 33);
 * thick[0] counts the plane-stress answers with strainInc(k,3) written,
 * thick[1] those where the sentinel came back. */
static int unstage_point(xhost *h, pf_xblock *w, int nb, int i, int k, double t1,
                         long thick[2], char *err, size_t errlen)
{
    const pf_xhost_config *c = h->cfg;
    pf_xhost_point *p = &h->pts[1 - h->cur][k];
    const pf_xhost_point *p0 = &h->pts[h->cur][k];
    int nc = two_d(c) ? 4 : 6;
    for (int j = 0; j < nc; j++)
        if (!isfinite(w->stress1[i + j * nb])) {
            snprintf(err, errlen, "point %d at t = %g: the VUMAT returned a non-finite "
                     "stressNew(%d)", k + 1, t1, j + 1);
            return 0;
        }
    double *F1 = p->F, *U1 = p->U;   /* R as stage_point formed it */
    if (c->plane_stress) {
        /* Mid-point rule for the thickness: de33 = dF33 / F33_mid. */
        double e = w->strain[i + 2 * nb];
        int untouched = e == THICK_SENTINEL;
        thick[untouched]++;
        if (untouched)
            e = 0.0;   /* what the kinematics gave: the run goes on as if handed 0 */
        if (pf_xblock_thickness(p0->F[8], e, &F1[8])) {
            snprintf(err, errlen, "point %d at t = %g: the VUMAT returned thickness strain "
                     "increment %g in strainInc(k,3)", k + 1, t1, e);
            return 0;
        }
        U1[8] = F1[8];
        ximage m = image_of(h, 1 - h->cur, k - i);
        m.F[i + 2 * nb] = m.U[i + 2 * nb] = F1[8];   /* both 33 */
    }
    return 1;
}

/* The block loops below go by chunks of LANES points (loops of a constant
 * count, over copies in local arrays, vectorise at -O2) and the rest one
 * at a time, through the same inline lane function; each built per vector
 * width (core/clones.h: the same bits from each). */
enum { LANES = 8 };

/* The sentinel in place of a +0 in strainInc(k,3) (stage_point's test). */
PF_CLONE_INLINE double sentinel_of(double e)
{
    return ((e == 0.0) & (copysign(1.0, e) > 0.0)) ? THICK_SENTINEL : e;
}

PF_CLONES static void arm_thickness(double *e33, int n)
{
    int i = 0;
    for (; i + LANES <= n; i += LANES) {
        double v[LANES];
        memcpy(v, e33 + i, sizeof v);
        for (int j = 0; j < LANES; j++)
            v[j] = sentinel_of(v[j]);
        memcpy(e33 + i, v, sizeof v);
    }
    for (; i < n; i++)
        e33[i] = sentinel_of(e33[i]);
}

/* The planar form's kinematics of the block at first (nshr = 1): the paths
 * into the tried set's defgrad columns (plane stress: F33 the accepted
 * one, the material's answer), then the whole-block closed form.  0 when
 * it failed at some point (the point-by-point kinematics then redo the
 * block and say why). */
static int stage_lanes(xhost *h, pf_xblock *w, int first, int n, double t1)
{
    const pf_xhost_config *c = h->cfg;
    ximage m0 = image_of(h, h->cur, first), m1 = image_of(h, 1 - h->cur, first);
    pf_path_eval_plane(c->paths + first, n, t1, m1.F, n);
    if (c->plane_stress)
        memcpy(m1.F + 2 * n, m0.F + 2 * n, (size_t)n * sizeof(double));
    if (pf_xblock_kinematics_lanes(w, n, m1.F, m0.U, m1.U))
        return 0;
    if (c->plane_stress)
        arm_thickness(w->strain + 2 * n, n);
    return 1;
}

/* Whether every value of a stressNew block is finite: x - x is +0 for a
 * finite x, NaN otherwise, and a sum of them +0 only when all are. */
PF_CLONES static int all_finite(const double *a, size_t len)
{
    double z[8] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    size_t i = 0;
    for (; i + 8 <= len; i += 8) {
        double v[8];
        memcpy(v, a + i, sizeof v);
        PF_UNROLL(8)
        for (int j = 0; j < 8; j++)
            z[j] += v[j] - v[j];
    }
    for (; i < len; i++)
        z[0] += a[i] - a[i];
    return ((z[0] + z[1]) + (z[2] + z[3])) + ((z[4] + z[5]) + (z[6] + z[7])) == 0.0;
}

/* One point's thickness rule on the strain increment e as returned: with
 * the sentinel itself, not the 0 unstage_point puts in its place (a select
 * would stop the loop vectorising), since 0.5 e rounds to +0 (half the
 * smallest subnormal, a tie, to even) and the rule and its test give what
 * they give for 0, to the bit. */
PF_CLONE_INLINE void thickness_lane(double e, double F33_old, double *F33, double *untouched,
                                    double *bad)
{
    *F33 = pf_xblock_thickness_of(F33_old, e);
    *bad = fabs(e) < 2.0 ? 0.0 : 1.0;   /* pf_xblock_thickness's test */
    *untouched = e == THICK_SENTINEL ? 1.0 : 0.0;
}

/* unstage_point over a planar block whose stressNew is finite: the
 * thickness integrated into the record's defgrad and stretch 33 (the
 * points' F and U are formed from them when read).  0 when a strain
 * increment is out of range (nothing counted, nothing said: unstage_point
 * then says it, having counted the points before). */
PF_CLONES static int unstage_lanes(xhost *h, const pf_xblock *w, int first, int n,
                                   long thick[2])
{
    ximage m0 = image_of(h, h->cur, first), m1 = image_of(h, 1 - h->cur, first);
    const double *e = w->strain + 2 * n, *f0 = m0.F + 2 * n;
    double *f1 = m1.F + 2 * n, *u1 = m1.U + 2 * n, untouched = 0.0, bad = 0.0;
    int i = 0;
    for (; i + LANES <= n; i += LANES) {
        double ev[LANES], f0v[LANES], f1v[LANES], uv[LANES], bv[LANES];
        memcpy(ev, e + i, sizeof ev), memcpy(f0v, f0 + i, sizeof f0v);
        for (int j = 0; j < LANES; j++)
            thickness_lane(ev[j], f0v[j], &f1v[j], &uv[j], &bv[j]);
        memcpy(f1 + i, f1v, sizeof f1v), memcpy(u1 + i, f1v, sizeof f1v);
        for (int j = 0; j < LANES; j++)
            untouched += uv[j], bad += bv[j];
    }
    for (; i < n; i++) {
        double u, b;
        thickness_lane(e[i], f0[i], &f1[i], &u, &b);
        u1[i] = f1[i], untouched += u, bad += b;
    }
    if (bad > 0.0)
        return 0;
    thick[0] += n - (long)untouched, thick[1] += (long)untouched;
    return 1;
}

/* The global stress and log strain of a point, from its R, U and GN
 * stress: what is read of a point besides its state, formed only for the
 * increments someone reads (a log and two rotations cost more than the
 * rest of the host's work on a point). */
static void derive_point(pf_xhost_point *p)
{
    double Sg[9], Sx[9], lnU[9], lnV[9];
    for (int j = 0; j < 6; j++)
        Sg[PF_IDX(pf_xsym_ij[j][0], pf_xsym_ij[j][1])] =
            Sg[PF_IDX(pf_xsym_ij[j][1], pf_xsym_ij[j][0])] = p->s_gn[j];
    pf_mat3_rotate(p->R, Sg, Sx);
    pf_mat3_sym_log(p->U, lnU);
    pf_mat3_rotate(p->R, lnU, lnV);
    for (int j = 0; j < 6; j++) {
        p->s[j] = Sx[PF_IDX(pf_xsym_ij[j][0], pf_xsym_ij[j][1])];
        p->le[j] = lnV[PF_IDX(pf_xsym_ij[j][0], pf_xsym_ij[j][1])];
    }
}

/* The arguments that are 0 at the packaging call ("totalTime, stepTime,
 * dt, props(3)"): a law that divides by one of them fails there first. */
static void packaging_zeros(const pf_xhost_config *c, char *buf, size_t n)
{
    int o = snprintf(buf, n, "totalTime, stepTime, dt");
    for (int j = 0; j < c->nprops && o > 0 && (size_t)o < n; j++)
        if (c->props[j] == 0.0)
            o += snprintf(buf + o, n - (size_t)o, ", props(%d)", j + 1);
    if (c->density == 0.0 && o > 0 && (size_t)o < n)
        snprintf(buf + o, n - (size_t)o, ", density");
}

/* A non-finite answer to the packaging call, said as such: the call the user
 * never asked for, the arguments that are 0 in it, and the usual cause. */
static void packaging_failure(const pf_xhost_config *c, int point, int comp, char *err,
                              size_t errlen)
{
    char zeros[256];
    packaging_zeros(c, zeros, sizeof zeros);
    snprintf(err, errlen, "packaging call (the data check Abaqus/Explicit makes before "
             "increment 1, with fictitious strains of 1e-6): the VUMAT returned a non-finite "
             "stressNew(%d) at point %d; 0 in that call: %s; the usual cause is a law "
             "dividing by dt or by a prop that is 0", comp, point, zeros);
}

/* The block's kinematics into its buffers, in the planar form where it
 * applies, point by point otherwise; *planar says which made them. */
static int stage_block(xhost *h, pf_xblock *w, int first, int n, double t1, int packaging,
                       int *planar, char *err, size_t errlen)
{
    unsigned char *was = &h->planar[h->cur][first / h->cfg->nblock];
    *planar = !packaging && *was && stage_lanes(h, w, first, n, t1);
    if (*planar)
        return 1;
    if (!packaging && *was) {   /* the points' F and U are the state now */
        load_points(h, h->cur, first);
        *was = 0;
    }
    for (int i = 0; i < n; i++)
        if (!stage_point(h, w, n, i, first + i, t1, packaging, err, errlen))
            return 0;
    if (!packaging)
        record_new(h, w, first);
    return 1;
}

/* One vumat_ call on points first .. first+n-1. */
static int run_block(xhost *h, pf_xblock *w, int first, int n, double t1, double dt,
                     int packaging, long thick[2], char *err, size_t errlen)
{
    const pf_xhost_config *c = h->cfg;
    int planar;
    pf_xblock_shape(w, n);
    stage_old(h, w, first);
    stage_fixed(h, w, first);
    if (!stage_block(h, w, first, n, t1, packaging, &planar, err, errlen))
        return 0;
    int nshr = two_d(c) ? 1 : 3;
    if (pf_xblock_call(w, c->vumat, n, nshr, c->nstatev, c->props, c->nprops,
                       packaging ? 0.0 : t1, dt, h->name)) {
        snprintf(err, errlen, "%s call, points %d..%d: %s",
                 packaging ? "packaging (t = 0)" : "increment", first + 1, first + n,
                 pf_abqerr_message());
        return 0;
    }
    int checked = planar && all_finite(w->stress1, (size_t)(3 + nshr) * (size_t)n) &&
                  (!c->plane_stress || unstage_lanes(h, w, first, n, thick));
    for (int i = 0; !checked && i < n; i++) {
        if (packaging) {
            for (int j = 0; j < 3 + nshr; j++)
                if (!isfinite(w->stress1[i + j * n])) {
                    packaging_failure(c, first + i + 1, j + 1, err, errlen);
                    return 0;
                }
        } else if (!unstage_point(h, w, n, i, first + i, t1, thick, err, errlen)) {
            return 0;
        }
    }
    if (!packaging) {
        unstage_new(h, w, first);
        h->planar[1 - h->cur][first / c->nblock] = (unsigned char)planar;
    }
    return 1;
}

struct xthread {
    xhost *h;
    pf_xblock w;
    int tid, nthreads, packaging, ok;
    double t1, dt;
    long thick[2];           /* unstage_point's counts, over the run */
    char err[512];
};

static void *thread_main(void *arg)
{
    xthread *t = arg;
    const pf_xhost_config *c = t->h->cfg;
    int nblocks = (c->npoints + c->nblock - 1) / c->nblock;
    t->ok = 1;
    for (int b = t->tid; b < nblocks && t->ok; b += t->nthreads) {
        int first = b * c->nblock, n = block_n(c, first);
        t->ok = run_block(t->h, &t->w, first, n, t->t1, t->dt, t->packaging, t->thick,
                          t->err, sizeof t->err);
    }
    return NULL;
}

/* All blocks of one increment, dealt out to the threads in turn. */
static int run_increment(xthread *th, int nth, double t1, double dt, int packaging,
                         char *err, size_t errlen)
{
    pthread_t id[64];
    int rc;
    for (int i = 0; i < nth; i++) {
        th[i].t1 = t1, th[i].dt = dt, th[i].packaging = packaging;
        if (nth == 1)
            thread_main(&th[i]);
        else if ((rc = pthread_create(&id[i], NULL, thread_main, &th[i])) != 0) {
            snprintf(err, errlen, "explicit host: cannot start host thread %d of %d: %s", i + 1,
                     nth, strerror(rc));
            for (int j = 0; j < i; j++)
                pthread_join(id[j], NULL);
            return 0;
        }
    }
    for (int i = 0; nth > 1 && i < nth; i++)
        pthread_join(id[i], NULL);
    for (int i = 0; i < nth; i++)
        if (!th[i].ok) {
            snprintf(err, errlen, "%s", th[i].err);
            return 0;
        }
    return 1;
}

static int check_config(const pf_xhost_config *c, char *err, size_t errlen)
{
    if (!c->vumat)
        snprintf(err, errlen, "the library does not export vumat_");
    else if (c->npoints < 1 || c->nblock < 1 || c->nincrements < 1 || !(c->step_time > 0.0))
        snprintf(err, errlen, "need points >= 1, nblock >= 1, increments >= 1, time > 0");
    else if (c->nthreads < 1 || c->nthreads > 64)
        snprintf(err, errlen, "threads must be 1..64");
    else if (c->nstatev < 0 || c->nprops < 0)
        snprintf(err, errlen, "negative nstatev or nprops");
    else if (c->plane_stress && c->plane_strain)
        snprintf(err, errlen, "plane stress and plane strain at once");
    else {
        for (int k = 0; two_d(c) && k < c->npoints; k++)
            if (!pf_path_in_plane(&c->paths[k])) {
                snprintf(err, errlen, "%s needs an in-plane path (point %d)",
                         c->plane_stress ? "plane stress" : "plane strain", k + 1);
                return 0;
            }
        return 1;
    }
    return 0;
}

/* Both sets at the initial state: F = R = U = I, the rest 0. */
static void init_points(xhost *h)
{
    const pf_xhost_config *c = h->cfg;
    for (int set = 0; set < 2; set++) {
        for (int k = 0; k < c->npoints; k++) {
            pf_xhost_point *p = &h->pts[set][k];
            memset(p, 0, sizeof *p);
            pf_mat3_identity(p->F), pf_mat3_identity(p->R), pf_mat3_identity(p->U);
            p->state = h->state[set] + (size_t)k * c->nstatev;
        }
        for (int first = 0; first < c->npoints; first += c->nblock) {
            ximage m = image_of(h, set, first);
            for (int j = 0; j < 3 * m.n; j++)   /* the 11, 22, 33 columns */
                m.U[j] = m.F[j] = 1.0;
            h->planar[set][first / c->nblock] = (unsigned char)two_d(c);
        }
    }
}

/* Once per run: a plane-stress VUMAT that never wrote strainInc(k,3). */
static void warn_thickness(const xhost *h)
{
    long written = 0, untouched = 0;
    for (int i = 0; h->th && i < h->nth; i++)
        written += h->th[i].thick[0], untouched += h->th[i].thick[1];
    if (untouched > 0 && written == 0)
        fprintf(stderr, "plyform: warning: material %s, plane stress: the VUMAT never wrote "
                "strainInc(k,3), the thickness strain increment (%ld answers), so F33 stayed "
                "1; a membrane or shell VUMAT must return it (0 for a constant thickness)\n",
                h->cfg->material, untouched);
}

void pf_xhost_close(pf_xhost *h)
{
    if (!h)
        return;
    warn_thickness(h);
    for (int i = 0; h->th && i < h->nth; i++)
        pf_xblock_free(&h->th[i].w);
    free(h->th);
    for (int set = 0; set < 2; set++)
        free(h->pts[set]), free(h->state[set]), free(h->img[set]), free(h->planar[set]);
    free(h->fixed);
    free(h);
}

int pf_xhost_open(const pf_xhost_config *cfg, pf_xhost **out, char *err, size_t errlen)
{
    *out = NULL;
    if (!check_config(cfg, err, errlen))
        return -1;
    xhost *h = calloc(1, sizeof *h);
    int ok = h != NULL;
    if (ok) {
        h->cfg = cfg, h->nth = cfg->nthreads;
        size_t nshr = two_d(cfg) ? 1 : 3;   /* stress, stretch; defgrad; state, energies */
        h->per_point = 2 * (3 + nshr) + 3 + 2 * nshr + (size_t)cfg->nstatev + 2;
        pf_xblock_name(cfg->material, h->name);
        for (int set = 0; set < 2; set++) {
            h->pts[set] = calloc((size_t)cfg->npoints, sizeof *h->pts[set]);
            h->state[set] = calloc((size_t)cfg->npoints * (size_t)cfg->nstatev + 1,
                                   sizeof(double));
            h->img[set] = calloc((size_t)cfg->npoints * h->per_point, sizeof(double));
            h->planar[set] = calloc((size_t)(cfg->npoints / cfg->nblock + 1), 1);
            ok = ok && h->pts[set] && h->state[set] && h->img[set] && h->planar[set];
        }
        h->fixed = calloc(6 * (size_t)cfg->npoints, sizeof(double));
        ok = ok && h->fixed;
        h->th = calloc((size_t)h->nth, sizeof *h->th);
        ok = ok && h->th;
    }
    for (int i = 0; ok && i < h->nth; i++) {
        h->th[i].h = h, h->th[i].tid = i, h->th[i].nthreads = h->nth;
        ok = pf_xblock_alloc(&h->th[i].w, cfg->nblock, cfg->nstatev);
    }
    if (!ok) {
        snprintf(err, errlen, "explicit host: out of memory for %d points", cfg->npoints);
        pf_xhost_close(h);
        return -1;
    }
    init_points(h);
    init_fixed(h);
    if (!run_increment(h->th, h->nth, 0.0, 0.0, 1, err, errlen)) {
        pf_xhost_close(h);
        return -1;
    }
    *out = h;
    return 0;
}

const pf_xhost_point *pf_xhost_points(const pf_xhost *h)
{
    return h->pts[h->cur];
}

double pf_xhost_time(const pf_xhost *h, int n)
{
    const pf_xhost_config *c = h->cfg;
    return pf_step_time(c->step_time, c->nincrements, n);
}

/* Increment n into the tried set; derive: with its points' global stress
 * and log strain. */
static int try_increment(pf_xhost *h, int n, int derive, char *err, size_t errlen)
{
    const pf_xhost_config *c = h->cfg;
    if (n < 1 || n > c->nincrements) {
        snprintf(err, errlen, "increment %d is not in 1..%d", n, c->nincrements);
        return -1;
    }
    double dt = c->step_time / c->nincrements;
    if (!run_increment(h->th, h->nth, pf_xhost_time(h, n), dt, 0, err, errlen))
        return -1;
    for (int k = 0; derive && k < c->npoints; k++) {
        read_point(h, 1 - h->cur, k);
        derive_point(&h->pts[1 - h->cur][k]);
    }
    return 0;
}

int pf_xhost_try(pf_xhost *h, int n, const pf_xhost_point **pts, char *err, size_t errlen)
{
    if (try_increment(h, n, 1, err, errlen))
        return -1;
    if (pts)
        *pts = h->pts[1 - h->cur];
    return 0;
}

void pf_xhost_accept(pf_xhost *h)
{
    h->cur = 1 - h->cur;
}

int pf_xhost_run(const pf_xhost_config *cfg, pf_xhost_output_fn out, void *ctx, char *err,
                 size_t errlen)
{
    pf_xhost *h;
    if (pf_xhost_open(cfg, &h, err, errlen))
        return -1;
    int rc = out ? out(ctx, 0, 0.0, cfg->npoints, pf_xhost_points(h)) : 0;
    for (int n = 1; rc == 0 && n <= cfg->nincrements; n++) {
        int due = out && (cfg->out_every <= 1 || n % cfg->out_every == 0 ||
                          n == cfg->nincrements);
        if (try_increment(h, n, due, err, errlen)) {
            rc = -1;
            break;
        }
        pf_xhost_accept(h);
        if (due)
            rc = out(ctx, n, pf_xhost_time(h, n), cfg->npoints, pf_xhost_points(h));
    }
    pf_xhost_close(h);
    return rc;
}
