#include "driver/hosts/form_shell.h"

#include "core/msg.h"
#include "driver/hosts/abqerr.h"
#include "vugens/layout.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define HG_R 0.1            /* hourglass coefficient (LS-DYNA's default QM) */
#define DRILL_R 1.0         /* drilling penalty k_d = DRILL_R D A S */
/* The least angle between a shell orientation's 1 axis and the element
 * normal: Abaqus' own limit for its default axis (global x within 0.1 deg
 * of the normal is replaced).  Closer, the projected fibre direction turns
 * with the rounding of the normal (by about its error over the angle). */
#define ORIENT_MIN (0.1 * M_PI / 180.0)

/* Per-element kinematics of the pass, in sh->kin. */
enum {
    K_F = 0,        /* 9: current basis rows f1, f2, n */
    K_B = 9,        /* 8: B_Ja, J-major */
    K_G = 17,       /* 4: hourglass vectors */
    K_A = 21,       /* current area */
    K_DG = 22,      /* 2: transverse shear increments */
    K_Q = 24,       /* 5: hourglass mode rates w, rot1, rot2, mem1, mem2 */
    K_FN = 29,      /* 4: new in-plane F */
    K_PS = 33,      /* 4: drilling rates w^3a - spin */
    K_N = 40
};

static const double HV[4] = {1.0, -1.0, 1.0, -1.0};

void pf_form_shell_def_free(pf_form_shell_def *d)
{
    for (int s = 0; s < d->nsec; s++)
        free(d->secs[s].props);
    free(d->secs), free(d->id), free(d->conn), free(d->sec);
    memset(d, 0, sizeof *d);
}

static double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static double unit3(double *a)
{
    double n = sqrt(dot3(a, a));
    if (n > 0.0)
        for (int i = 0; i < 3; i++)
            a[i] /= n;
    return n;
}

/* Normal (x3 - x1) x (x4 - x2) of the four corners xa (3 each). */
static double normal_of(const double *xa, double n[3])
{
    double d1[3], d2[3];
    for (int i = 0; i < 3; i++)
        d1[i] = xa[6 + i] - xa[i], d2[i] = xa[9 + i] - xa[3 + i];
    cross3(d1, d2, n);
    return unit3(n);
}

/* In-plane coordinates of the corners in basis f (rows f1, f2) about
 * their centroid c; B = mean dN/dx (Belytschko-Tsay), gamma the
 * Flanagan-Belytschko vectors; returns the area (<= 0: inverted). */
static double plane_b(const double *xa, const double *f, double c[3], double B[8],
                      double gam[4])
{
    double p[4], q[4];
    for (int i = 0; i < 3; i++)
        c[i] = 0.25 * (xa[i] + xa[3 + i] + xa[6 + i] + xa[9 + i]);
    for (int a = 0; a < 4; a++) {
        double d[3] = {xa[3 * a] - c[0], xa[3 * a + 1] - c[1], xa[3 * a + 2] - c[2]};
        p[a] = dot3(f, d), q[a] = dot3(f + 3, d);
    }
    double A = 0.5 * ((p[2] - p[0]) * (q[3] - q[1]) - (p[3] - p[1]) * (q[2] - q[0]));
    if (!(A > 0.0))
        return A;
    const double s = 0.5 / A;
    B[0] = s * (q[1] - q[3]), B[1] = s * (q[2] - q[0]);
    B[2] = s * (q[3] - q[1]), B[3] = s * (q[0] - q[2]);
    B[4] = s * (p[3] - p[1]), B[5] = s * (p[0] - p[2]);
    B[6] = s * (p[1] - p[3]), B[7] = s * (p[2] - p[0]);
    double hp = 0.0, hq = 0.0;
    for (int a = 0; a < 4; a++)
        hp += HV[a] * p[a], hq += HV[a] * q[a];
    for (int a = 0; a < 4; a++)
        gam[a] = 0.25 * (HV[a] - hp * B[a] - hq * B[4 + a]);
    return A;
}

/* f: the reference basis E carried to n by the smallest rotation. */
static int carry_basis(const double E[9], const double n[3], double f[9])
{
    const double *N = E + 6;
    double c = dot3(N, n), ax[3];
    if (!(1.0 + c > 1e-6))
        return -1;
    cross3(N, n, ax);
    for (int k = 0; k < 2; k++) {
        const double *v = E + 3 * k;
        double axv[3], s = dot3(ax, v) / (1.0 + c);
        cross3(ax, v, axv);
        for (int i = 0; i < 3; i++)
            f[3 * k + i] = c * v[i] + axv[i] + ax[i] * s;
    }
    memcpy(f + 6, n, 3 * sizeof(double));
    return 0;
}

static void corners(const pf_form_shell *sh, int e, const double *x, double xa[12])
{
    for (int a = 0; a < 4; a++)
        memcpy(xa + 3 * a, x + 3 * sh->def->conn[4 * e + a], 3 * sizeof(double));
}

/* ---- the vugens_ block ---- */

typedef struct {
    double *coord, *strain, *curv, *temp, *field, *def0, *def1, *direct, *thick;
    double *f0, *f1, *m0, *m1, *s0, *s1, *e0, *e1, *i0, *i1, *ddn, *tvs;
} shbuf;

static size_t buf_per(int nsv)
{
    return 3 + 4 + 3 + 1 + 1 + 5 + 5 + 9 + 1 + 12 + 2 * (size_t)(nsv > 0 ? nsv : 1) + 4 + 36 + 1;
}

/* The arrays of a call on n points (column-major, a[i + j n]). */
static void buf_carve(double *p, int n, int nsv, shbuf *b)
{
    const size_t m = (size_t)n, s = (size_t)(nsv > 0 ? nsv : 1);
#define TAKE(f, k) (b->f = p, p += m * (size_t)(k))
    TAKE(coord, 3), TAKE(strain, 4), TAKE(curv, 3), TAKE(temp, 1), TAKE(field, 1);
    TAKE(def0, 5), TAKE(def1, 5), TAKE(direct, 9), TAKE(thick, 1);
    TAKE(f0, 3), TAKE(f1, 3), TAKE(m0, 3), TAKE(m1, 3), TAKE(s0, s), TAKE(s1, s);
    TAKE(e0, 1), TAKE(e1, 1), TAKE(i0, 1), TAKE(i1, 1), TAKE(ddn, 36), TAKE(tvs, 1);
#undef TAKE
}

static void pack_def(double *a, int n, int i, const double F[4], double f33)
{
    const double F9[9] = {F[0], F[1], 0.0, F[2], F[3], 0.0, 0.0, 0.0, f33};
    for (int j = 0; j < PF_VUGENS_NDEFGRAD; j++)
        a[i + j * n] = F9[3 * pf_vugens_def_ij[j][0] + pf_vugens_def_ij[j][1]];
}

/* Inputs of element e (kinematics kin, increments de, dk) into slot i. */
static void stage(const pf_form_shell *sh, const shbuf *b, int n, int i, int e,
                  const double *c, const double de[4], const double dk[3], const double Fn[4])
{
    const pf_form_shsec *sec = &sh->def->secs[sh->def->sec[e]];
    const int nsv = sh->nsv;
    for (int j = 0; j < 3; j++)
        b->coord[i + j * n] = c[j], b->curv[i + j * n] = dk[j];
    for (int j = 0; j < 4; j++)
        b->strain[i + j * n] = de[j];
    b->temp[i] = b->field[i] = 0.0;
    pack_def(b->def0, n, i, sh->F + 4 * e, sh->f33[e]);
    pack_def(b->def1, n, i, Fn, sh->f33[e]);
    for (int j = 0; j < 9; j++)
        b->direct[i + j * n] = (j % 4 == 0) ? 1.0 : 0.0;
    b->thick[i] = sec->thickness * sh->f33[e];
    for (int j = 0; j < 3; j++) {
        b->f0[i + j * n] = b->f1[i + j * n] = sh->N[3 * e + j];
        b->m0[i + j * n] = b->m1[i + j * n] = sh->M[3 * e + j];
    }
    for (int j = 0; j < nsv; j++)
        b->s0[i + j * n] = b->s1[i + j * n] = sh->sv[(size_t)e * nsv + j];
    b->e0[i] = b->e1[i] = sh->eint[e];
    b->i0[i] = b->i1[i] = sh->einel[e];
    for (int j = 0; j < 36; j++)
        b->ddn[i + j * n] = 0.0;
    b->tvs[i] = 1.0;
}

/* Largest absolute row sum of the 3x3 block (r0, r0) of slot i's ddndde. */
static double row_bound(const shbuf *b, int n, int i, int r0)
{
    double best = 0.0;
    for (int r = r0; r < r0 + 3; r++) {
        double s = 0.0;
        for (int c = r0; c < r0 + 3; c++)
            s += fabs(b->ddn[i + n * (r + 6 * c)]);
        best = fmax(best, s);
    }
    return best;
}

/* row_bound of slot i's bending block less the section's viscous part
 * C / dt: the elastic bending bound of a call over dt > 0 (exactly
 * row_bound for an elastic law, C = 0). */
static double elastic_bound(const pf_form_shsec *sec, const shbuf *b, int n, int i, double dt)
{
    double best = 0.0;
    for (int r = 0; r < 3; r++) {
        double s = 0.0;
        for (int c = 0; c < 3; c++)
            s += fabs(b->ddn[i + n * (3 + r + 6 * (3 + c))] - sec->visc[3 * r + c] / dt);
        best = fmax(best, s);
    }
    return best;
}

static int finite_n(const double *a, int k, int n, int i)
{
    for (int j = 0; j < k; j++)
        if (!isfinite(a[i + j * n]))
            return 0;
    return 1;
}

/* The section's bending stiffness the host builds on (the stable increment,
 * the rotary inertia, the hourglass and drilling stiffness, the default
 * transverse shear): dM11/dk11 and dM22/dk22 of every slot's ddndde, both
 * > 0.  A law whose tangent vanished (or softened past zero) would leave
 * the increment bounded by the hourglass alone, and the run would blow up
 * without naming the section. */
static int check_bending(const pf_form_shsec *sec, const shbuf *b, int n, const int *jelem,
                         const char *what, char *err, size_t errlen)
{
    for (int i = 0; i < n; i++) {
        double d11 = b->ddn[i + n * (3 + 6 * 3)], d22 = b->ddn[i + n * (4 + 6 * 4)];
        if (!(d11 > 0.0 && d22 > 0.0)) {
            snprintf(err, errlen, "section %s (%s): vugens_ %s, element %d: ddndde gives the "
                     "bending stiffness dM11/dk11 = %g, dM22/dk22 = %g: the shell needs both "
                     "> 0 (its stable increment, rotary inertia, hourglass and default "
                     "transverse shear are built on them)", sec->name, sec->where, what,
                     jelem[i], d11, d22);
            return -1;
        }
    }
    return 0;
}

/* One vugens_ call on n staged slots of section s. */
static int call_section(pf_form_shell *sh, const pf_form_shsec *sec, const shbuf *b, int n,
                        const int *jelem, long inc, double t, double dt, char *err,
                        size_t errlen)
{
    int ndir = 2, nshr = 1, nsv = sh->nsv, nfv = 0, kpt = 1, kinc = (int)inc;
    int np = sec->nprops;
    double zero[1] = {0.0};
    char name[80];
    pf_fortran_name(name, sizeof name, sec->name);
    pf_abqerr_reset();
    sec->vugens(&n, &ndir, &nshr, &nsv, &nfv, jelem, &kpt, &kinc, &t, &t, &dt, name, b->coord,
                b->strain, b->curv, b->temp, b->field, b->def0, b->direct, &np,
                np > 0 ? sec->props : zero, b->thick, b->temp, b->field, b->def1, b->f0, b->m0,
                b->s0, b->e0, b->i0, b->f1, b->m1, b->s1, b->e1, b->i1, b->ddn, b->tvs, 80);
    const char *what = inc > 0 ? "call" : dt > 0.0 ? "probe call (t = 0, dt > 0)"
                                                    : "packaging call (t = 0)";
    if (pf_abqerr_failed()) {
        snprintf(err, errlen, "section %s (%s): vugens_ %s, elements %d..: %s", sec->name,
                 sec->where, what, jelem[0], pf_abqerr_message());
        return -1;
    }
    for (int i = 0; i < n; i++)
        if (!finite_n(b->f1, 3, n, i) || !finite_n(b->m1, 3, n, i) ||
            !finite_n(b->ddn, 36, n, i) || !(fabs(b->strain[i + PF_VUGENS_E33 * n]) < 2.0)) {
            snprintf(err, errlen, "section %s (%s): vugens_ %s, element %d: a non-finite "
                     "forceNew, momentNew or ddndde, or a thickness strain increment >= 2",
                     sec->name, sec->where, what, jelem[i]);
            return -1;
        }
    return check_bending(sec, b, n, jelem, what, err, errlen);
}

/* ---- set-up ---- */

/* The angle (rad, 0 .. pi/2) between a given orientation's 1 axis and the
 * unit normal N; pi/2 without one (the default axis is chosen off it). */
static double off_normal(const pf_form_orient *o, const double N[3])
{
    double l = sqrt(dot3(o->a, o->a));
    if (!o->given || !(l > 0.0))
        return o->given ? 0.0 : 0.5 * M_PI;
    return acos(fmin(1.0, fabs(dot3(o->a, N)) / l));
}

static int ref_element(pf_form_shell *sh, int e, char *err, size_t errlen)
{
    double xa[12], *E = sh->X0 + 9 * e, c[3], B[8], gam[4];
    corners(sh, e, sh->mesh->X, xa);
    if (!(normal_of(xa, E + 6) > 0.0)) {
        snprintf(err, errlen, "shell element %d: degenerate (its diagonals are parallel)",
                 sh->def->id[e]);
        return -1;
    }
    const pf_form_shsec *sec = &sh->def->secs[sh->def->sec[e]];
    double off = off_normal(&sec->orient, E + 6);
    if (off < ORIENT_MIN || pf_form_ref_basis(&sec->orient, E + 6, E)) {
        snprintf(err, errlen, "shell element %d (section %s, %s): the orientation's 1 axis is "
                 "%.3g deg from the element normal, not in the ply's plane (its projection on "
                 "the plane, the fibre direction, needs it %g deg off the normal or more)",
                 sh->def->id[e], sec->name, sec->where, off * 180.0 / M_PI,
                 ORIENT_MIN * 180.0 / M_PI);
        return -1;
    }
    double A = plane_b(xa, E, c, B, gam);
    if (!(A > 0.0)) {
        snprintf(err, errlen, "shell element %d: zero or inverted area (nodes not "
                 "counter-clockwise about its normal)", sh->def->id[e]);
        return -1;
    }
    sh->area0[e] = A;
    memcpy(sh->dn + 8 * e, B, sizeof B);
    sh->F[4 * e] = sh->F[4 * e + 3] = 1.0;
    sh->f33[e] = 1.0;
    return 0;
}

/* The first increment of the probes (s): small against any increment the
 * shells will take, so that C / dt dominates K_e in both probes unless the
 * law's viscous time is below 1e-6 of it, and C comes out to rounding. */
#define PROBE_DT 1e-6

/* One call of section s on element e's slot of b at F = I, zero forces and
 * the state the element has (the open's: zero), with fictitious increments
 * over dt (0: the packaging call).  Its outputs stay in b, a scratch
 * buffer: nothing the host keeps changes. */
static int probe(pf_form_shell *sh, const pf_form_shsec *sec, int e, const shbuf *b, double dt,
                 char *err, size_t errlen)
{
    static const double de[4] = {1e-6, -3e-7, 0.0, 2e-7}, dk[3] = {1e-6, -5e-7, 3e-7};
    static const double I2[4] = {1.0, 0.0, 0.0, 1.0};
    double c[3] = {0.0, 0.0, 0.0};
    stage(sh, b, 1, 0, e, c, de, dk, I2);
    for (int j = 0; j < 3; j++)
        b->f0[j] = b->f1[j] = b->m0[j] = b->m1[j] = 0.0;
    int id = sh->def->id[e];
    return call_section(sh, sec, b, 1, &id, 0, 0.0, dt, err, errlen);
}

/* The viscous part C of section s's bending tangent: ddndde = K_e + C / dt
 * at two increments, C = 2 h (K(h) - K(2 h)), exactly 0 for a tangent that
 * does not depend on dt (the elastic and Maxwell laws' bound). */
static int probe_viscous(pf_form_shell *sh, pf_form_shsec *sec, int e, const shbuf *b,
                         char *err, size_t errlen)
{
    double k1[9];
    if (probe(sh, sec, e, b, PROBE_DT, err, errlen))
        return -1;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            k1[3 * r + c] = b->ddn[3 + r + 6 * (3 + c)];
    if (probe(sh, sec, e, b, 2.0 * PROBE_DT, err, errlen))
        return -1;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            sec->visc[3 * r + c] = 2.0 * PROBE_DT * (k1[3 * r + c] - b->ddn[3 + r + 6 * (3 + c)]);
    return 0;
}

/* The packaging call of section s: fictitious increments at F = I, the
 * tangents D = dM11/dk11 and C = dN11/de11 from its ddndde; then the
 * probes of its viscous part. */
static int package(pf_form_shell *sh, int s, char *err, size_t errlen)
{
    pf_form_shsec *sec = &sh->def->secs[s];
    int e = 0;
    while (e < sh->nel && sh->def->sec[e] != s)
        e++;
    if (e == sh->nel)
        return 0;
    shbuf b;
    buf_carve(sh->blk, 1, sh->nsv, &b);
    if (probe(sh, sec, e, &b, 0.0, err, errlen))
        return -1;
    sec->bend = b.ddn[3 + 6 * 3], sec->memb = fmax(0.0, b.ddn[0]);
    sec->mrow = row_bound(&b, 1, 0, 0);
    if (sec->kts[0] == 0.0 && sec->kts[1] == 0.0 && sec->kts[2] == 0.0) {
        double t = sec->thickness;
        sec->kts[0] = sec->kts[1] = 5.0 * sec->bend / (t * t);
    }
    for (int k = 0; k < sh->nel; k++)
        if (sh->def->sec[k] == s)
            sh->tan[2 * k] = row_bound(&b, 1, 0, 3), sh->tan[2 * k + 1] = row_bound(&b, 1, 0, 0);
    return probe_viscous(sh, sec, e, &b, err, errlen);
}

static double kmax(const pf_form_shsec *s)
{
    return fmax(s->kts[0], s->kts[1]) + fabs(s->kts[2]);
}

/* Stiffness bounds kt, kr of element e (its kin's B, gamma, area). */
static void bounds(pf_form_shell *sh, int e, const double *B, const double *gam, double A,
                   double k[4])
{
    const pf_form_shsec *sec = &sh->def->secs[sh->def->sec[e]];
    double S = 0.0, G = 0.0, t = sec->thickness, K = kmax(sec);
    for (int a = 0; a < 4; a++)
        S += B[a] * B[a] + B[4 + a] * B[4 + a], G += gam[a] * gam[a];
    k[0] = HG_R * 0.5 * (sec->kts[0] + sec->kts[1]) * t * t * S / 12.0;
    k[1] = HG_R * sec->bend * A * S / 16.0;
    k[2] = HG_R * sec->memb * A * S / 8.0;
    k[3] = DRILL_R * sec->bend * A * S;
    const double *tn = sh->tan + 2 * e;
    double mem = sh->carried ? fmax(0.0, tn[1] - sec->mrow) : tn[1];
    sh->kt[e] = A * K * S + k[0] * G + 2.0 * A * mem * S + k[2] * G + k[3] * S;
    sh->kr[e] = 2.5 * A * tn[0] * S + 2.0 * k[1] * G + 0.5 * A * K + k[3];
}

static int build_nodes(pf_form_shell *sh)
{
    const int nn = sh->nnode;
    sh->ne_start = calloc((size_t)nn + 1, sizeof(int));
    sh->ne = malloc(4 * (size_t)sh->nel * sizeof(int) + 1);
    if (!sh->ne_start || !sh->ne)
        return -1;
    for (int e = 0; e < sh->nel; e++)
        for (int a = 0; a < 4; a++)
            sh->ne_start[sh->def->conn[4 * e + a] + 1]++;
    for (int k = 0; k < nn; k++)
        sh->ne_start[k + 1] += sh->ne_start[k];
    int *fill = calloc((size_t)nn + 1, sizeof(int));
    if (!fill)
        return -1;
    for (int e = 0; e < sh->nel; e++)
        for (int a = 0; a < 4; a++) {
            int k = sh->def->conn[4 * e + a];
            sh->ne[sh->ne_start[k] + fill[k]++] = 24 * e + 6 * a;
            sh->on[k] = 1;
            sh->tn[k] = fmax(sh->tn[k], sh->def->secs[sh->def->sec[e]].thickness);
        }
    free(fill);
    for (int q = 0; q < 3 * nn; q++)
        sh->presc[q] = -1;
    return 0;
}

static int alloc_shell(pf_form_shell *sh)
{
    const size_t ne = (size_t)sh->nel + 1, nn = (size_t)sh->nnode + 1;
    struct { double **p; size_t n; } d[] = {
        {&sh->X0, 9 * ne}, {&sh->dn, 8 * ne}, {&sh->area0, ne}, {&sh->F, 4 * ne},
        {&sh->f33, ne}, {&sh->N, 3 * ne}, {&sh->M, 3 * ne}, {&sh->Q, 2 * ne},
        {&sh->H, 5 * ne}, {&sh->Dr, 4 * ne}, {&sh->sv, ne * (size_t)(sh->nsv + 1)}, {&sh->eint, ne},
        {&sh->einel, ne}, {&sh->wq, ne}, {&sh->wh, ne}, {&sh->tan, 2 * ne}, {&sh->kt, ne},
        {&sh->kr, ne}, {&sh->fe, 24 * ne}, {&sh->kin, K_N * ne}, {&sh->K, 3 * ne},
        {&sh->Kdot, 3 * ne}, {&sh->w, 3 * nn},
        {&sh->rot, 3 * nn}, {&sh->I, nn}, {&sh->tn, nn}, {&sh->mint, 3 * nn},
        {&sh->react, 3 * nn},
        {&sh->blk, buf_per(sh->nsv) * (size_t)sh->nblock}};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++)
        if (!(*d[i].p = calloc(d[i].n, sizeof(double))))
            return -1;
    sh->on = calloc(nn, sizeof(int));
    sh->presc = malloc(3 * nn * sizeof(int));
    sh->jelem = calloc((size_t)sh->nblock, sizeof(int));
    sh->blk_first = malloc(ne * sizeof(int));
    sh->blk_n = malloc(ne * sizeof(int));
    sh->nth = 1;
    return sh->on && sh->presc && sh->jelem && sh->blk_first && sh->blk_n ? 0 : -1;
}

/* Blocks: runs of consecutive elements of one section, nblock at most. */
static void make_blocks(pf_form_shell *sh)
{
    sh->nblocks = 0;
    for (int e = 0; e < sh->nel;) {
        int n = 0, s = sh->def->sec[e];
        sh->blk_first[sh->nblocks] = e;
        while (e < sh->nel && n < sh->nblock && sh->def->sec[e] == s)
            n++, e++;
        sh->blk_n[sh->nblocks++] = n;
    }
}

/* ---- the rotations' dashpot (form_shell.h, "Rotary inertia") ---- */

static int viscous(const pf_form_shsec *sec)
{
    for (int j = 0; j < 9; j++)
        if (sec->visc[j] != 0.0)
            return 1;
    return 0;
}

/* The node graph of the shells (nodes sharing an element), CSR, for the
 * ordering; -1 out of memory. */
static int node_graph(const pf_form_shell *sh, int **start, int **adj)
{
    const int nn = sh->nnode, *conn = sh->def->conn;
    int *st = calloc((size_t)nn + 1, sizeof(int)), *mark = malloc(((size_t)nn + 1) * sizeof(int));
    int *a = calloc(16 * (size_t)sh->nel + 1, sizeof(int));
    if (!st || !mark || !a) {
        free(st), free(mark), free(a);
        return -1;
    }
    for (int k = 0, n = 0; k < nn; k++) {
        mark[k] = -1;
        for (int j = sh->ne_start[k]; j < sh->ne_start[k + 1]; j++)
            for (int b = 0, e = sh->ne[j] / 24; b < 4; b++) {
                int u = conn[4 * e + b];
                if (u != k && mark[u] != k)
                    mark[u] = k, a[n++] = u;
            }
        st[k + 1] = n;
    }
    free(mark);
    *start = st, *adj = a;
    return 0;
}

/* The rows of the free rotational dofs in the reverse Cuthill-McKee order
 * of their nodes, and the profile the elements' blocks fill. */
static int dash_open(pf_form_shell *sh)
{
    const int nn = sh->nnode, *conn = sh->def->conn;
    int *start = NULL, *adj = NULL, n = 0;
    sh->drow = malloc(3 * ((size_t)nn + 1) * sizeof(int));
    sh->wbc = calloc(3 * (size_t)nn + 1, sizeof(double));
    sh->dw = calloc(3 * (size_t)nn + 1, sizeof(double));
    sh->db = calloc(6 * (size_t)nn + 1, sizeof(double));     /* the dofs', then the rows' */
    int *perm = malloc(3 * ((size_t)nn + 1) * sizeof(int));  /* order and work; then first */
    if (!sh->drow || !sh->wbc || !sh->dw || !sh->db || !perm || node_graph(sh, &start, &adj)) {
        free(perm);
        return -1;
    }
    pf_skyline_rcm(nn, start, adj, perm, perm + nn + 1);
    free(start), free(adj);
    for (int q = 0; q < 3 * nn; q++)
        sh->drow[q] = -1;
    for (int p = 0; p < nn; p++)
        for (int i = 0, k = perm[p]; sh->on[k] && i < 3; i++)
            if (sh->presc[3 * k + i] < 0)
                sh->drow[3 * k + i] = n++;
    for (int r = 0; r < n; r++)
        perm[r] = r;            /* now the first column of each row */
    for (int e = 0; e < sh->nel; e++) {
        int lo = n;
        for (int j = 0; j < 12; j++) {
            int r = sh->drow[3 * conn[4 * e + j / 3] + j % 3];
            if (r >= 0 && r < lo)
                lo = r;
        }
        for (int j = 0; j < 12; j++) {
            int r = sh->drow[3 * conn[4 * e + j / 3] + j % 3];
            if (r >= 0 && lo < perm[r])
                perm[r] = lo;
        }
    }
    int rc = pf_skyline_open(&sh->dash, n, perm);
    free(perm);
    sh->dash_bad = -1;
    return rc;
}

/* Element e's curvature-rate map H (3 x 12: k11, k22, k12 from the corners'
 * global angular velocities, H_a = G_a [f1; f2], the kinematics' rows) and
 * A sym(W C), W = diag(1, 1, 2), of the last pass. */
static void dash_map(const pf_form_shell *sh, int e, double H[3][12], double S[9])
{
    const double *kin = sh->kin + (size_t)K_N * e, *f = kin + K_F, *B = kin + K_B;
    const double *C = sh->def->secs[sh->def->sec[e]].visc, W[3] = {1.0, 1.0, 2.0};
    for (int a = 0; a < 4; a++)
        for (int i = 0; i < 3; i++) {
            double b1 = B[a], b2 = B[4 + a];
            H[0][3 * a + i] = b1 * f[3 + i];
            H[1][3 * a + i] = -b2 * f[i];
            H[2][3 * a + i] = 0.5 * (b2 * f[3 + i] - b1 * f[i]);
        }
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            S[3 * r + c] = 0.5 * kin[K_A] * (W[r] * C[3 * r + c] + W[c] * C[3 * c + r]);
}

/* out += s P dw, P = sum_e H^T S H: into every dof, or the system's rows
 * alone (free_only). */
static void dash_apply(const pf_form_shell *sh, const double *dw, double s, double *out,
                       int free_only)
{
    const int *conn = sh->def->conn;
    for (int e = 0; e < sh->nel; e++) {
        if (!viscous(&sh->def->secs[sh->def->sec[e]]))
            continue;
        double H[3][12], S[9], k[3] = {0, 0, 0}, m[3];
        dash_map(sh, e, H, S);
        for (int j = 0; j < 12; j++)
            for (int r = 0; r < 3; r++)
                k[r] += H[r][j] * dw[3 * conn[4 * e + j / 3] + j % 3];
        for (int r = 0; r < 3; r++)
            m[r] = s * (S[3 * r] * k[0] + S[3 * r + 1] * k[1] + S[3 * r + 2] * k[2]);
        for (int j = 0; j < 12; j++) {
            int q = 3 * conn[4 * e + j / 3] + j % 3;
            if (!free_only || sh->drow[q] >= 0)
                out[q] += H[0][j] * m[0] + H[1][j] * m[1] + H[2][j] * m[2];
        }
    }
}

/* The system I / dta + P / 2 over the free rows. */
static void dash_assemble(pf_form_shell *sh, double dta)
{
    const int *conn = sh->def->conn;
    pf_skyline *K = &sh->dash;
    pf_skyline_zero(K);
    for (int q = 0; q < 3 * sh->nnode; q++)
        if (sh->drow[q] >= 0)
            K->L[K->at[sh->drow[q]]] += sh->I[q / 3] / dta;
    for (int e = 0; e < sh->nel; e++) {
        if (!viscous(&sh->def->secs[sh->def->sec[e]]))
            continue;
        double H[3][12], S[9], SH[3][12];
        int row[12];
        dash_map(sh, e, H, S);
        for (int j = 0; j < 12; j++) {
            row[j] = sh->drow[3 * conn[4 * e + j / 3] + j % 3];
            for (int r = 0; r < 3; r++)     /* S H / 2 */
                SH[r][j] = 0.5 * (S[3 * r] * H[0][j] + S[3 * r + 1] * H[1][j] +
                                  S[3 * r + 2] * H[2][j]);
        }
        for (int j = 0; j < 12; j++) {
            if (row[j] < 0)
                continue;
            double *rj = K->L + K->at[row[j]] - row[j];    /* rj[c]: entry (row j, c) */
            for (int l = 0; l < 12; l++)
                if (row[l] >= 0 && row[l] <= row[j])
                    rj[row[l]] += H[0][l] * SH[0][j] + H[1][l] * SH[1][j] + H[2][l] * SH[2][j];
        }
    }
}

/* Centred (trapezoidal) dashpot on the rotations: the pass's moments hold
 * P w^{n-1/2}; the update I (w+ - w-) / dta = -mint + P w- - P (w- + w+) / 2
 * is (I / dta + P / 2) dw = -mint, the prescribed dofs' dw given. */
void pf_form_shell_dashpot(pf_form_shell *sh, double dta)
{
    const int n3 = 3 * sh->nnode;
    int bad = -1, given = 0;
    for (int q = 0; q < n3; q++) {
        sh->dw[q] = sh->presc[q] >= 0 && sh->on[q / 3] ? sh->wbc[q] - sh->w[q] : 0.0;
        sh->db[q] = -sh->mint[q];
        given |= sh->dw[q] != 0.0;
    }
    if (given)      /* the prescribed rotations' columns */
        dash_apply(sh, sh->dw, -0.5, sh->db, 1);
    dash_assemble(sh, dta);
    if (pf_skyline_factor(&sh->dash, &bad)) {
        for (int q = 0; q < n3; q++)
            if (sh->drow[q] == bad)
                sh->dash_bad = q / 3;
        return;
    }
    double *b = sh->db + n3;
    for (int q = 0; q < n3; q++)
        if (sh->drow[q] >= 0)
            b[sh->drow[q]] = sh->db[q];
    pf_skyline_solve(&sh->dash, b);
    for (int q = 0; q < n3; q++)
        if (sh->drow[q] >= 0)
            sh->dw[q] = b[sh->drow[q]];
    dash_apply(sh, sh->dw, 0.5, sh->mint, 0);
}

int pf_form_shell_threads(pf_form_shell *sh, int nth)
{
    int damped = 0;
    for (int s = 0; s < sh->def->nsec; s++)
        damped |= viscous(&sh->def->secs[s]);
    if (damped && !sh->drow && dash_open(sh))
        return -1;
    if (nth <= sh->nth)
        return 0;
    size_t per = buf_per(sh->nsv) * (size_t)sh->nblock;
    double *b = realloc(sh->blk, per * (size_t)nth * sizeof(double));
    if (b)
        sh->blk = b;
    int *j = realloc(sh->jelem, (size_t)sh->nblock * (size_t)nth * sizeof(int));
    if (j)
        sh->jelem = j;
    if (!b || !j)
        return -1;
    sh->nth = nth;
    return 0;
}

/* The bounds of every element in its reference placement. */
static void open_bounds(pf_form_shell *sh)
{
    for (int e = 0; e < sh->nel; e++) {
        double c[3], B[8], gam[4], k[4], xa[12];
        corners(sh, e, sh->mesh->X, xa);
        double A = plane_b(xa, sh->X0 + 9 * e, c, B, gam);
        bounds(sh, e, B, gam, A, k);
    }
}

int pf_form_shell_open(pf_form_shell *sh, const pf_form_mesh *mesh,
                       const pf_form_shell_def *def, int nblock, char *err, size_t errlen)
{
    memset(sh, 0, sizeof *sh);
    sh->mesh = mesh, sh->def = def, sh->nel = def->nel, sh->nnode = mesh->nnode;
    sh->nblock = nblock > 0 ? nblock : 256;
    for (int s = 0; s < def->nsec; s++) {
        if (!def->secs[s].vugens) {
            snprintf(err, errlen, "section %s: no vugens_ bound", def->secs[s].name);
            return -1;
        }
        if (def->secs[s].nstatev > sh->nsv)
            sh->nsv = def->secs[s].nstatev;
    }
    if (alloc_shell(sh) || build_nodes(sh)) {
        pf_form_shell_close(sh);
        snprintf(err, errlen, "out of memory for %d shell elements", def->nel);
        return -1;
    }
    make_blocks(sh);
    for (int e = 0; e < sh->nel; e++)
        if (ref_element(sh, e, err, errlen)) {
            pf_form_shell_close(sh);
            return -1;
        }
    for (int s = 0; s < def->nsec; s++)
        if (package(sh, s, err, errlen)) {
            pf_form_shell_close(sh);
            return -1;
        }
    open_bounds(sh);
    return 0;
}

void pf_form_shell_set_carried(pf_form_shell *sh)
{
    sh->carried = 1;
    open_bounds(sh);
}

void pf_form_shell_close(pf_form_shell *sh)
{
    double *d[] = {sh->X0, sh->dn, sh->area0, sh->F, sh->f33, sh->N, sh->M, sh->Q, sh->H, sh->Dr,
                   sh->sv, sh->eint, sh->einel, sh->wq, sh->wh, sh->tan, sh->kt, sh->kr,
                   sh->fe, sh->kin, sh->K, sh->Kdot, sh->w, sh->rot, sh->I, sh->tn,
                   sh->mint, sh->react, sh->blk};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++)
        free(d[i]);
    free(sh->on), free(sh->presc), free(sh->jelem), free(sh->ne_start), free(sh->ne);
    free(sh->blk_first), free(sh->blk_n);
    free(sh->drow), free(sh->wbc), free(sh->dw), free(sh->db);
    pf_skyline_close(&sh->dash);
    memset(sh, 0, sizeof *sh);
}

/* ---- the increment ---- */

/* The rotary inertia: I = max(m t^2 / 12, k d_m^2), k the sum of the
 * node's shells' kr. */
static void rotary_inertia(pf_form_shell *sh, const double *m, double d_m)
{
    const int *conn = sh->def->conn;
    for (int k = 0; k < sh->nnode; k++)
        sh->I[k] = 0.0;
    for (int e = 0; e < sh->nel; e++)
        for (int a = 0; a < 4; a++)
            sh->I[conn[4 * e + a]] += sh->kr[e];
    double dm2 = isfinite(d_m) ? d_m * d_m : 0.0;
    for (int k = 0; k < sh->nnode; k++)
        if (sh->on[k])
            sh->I[k] = fmax(m[k] * sh->tn[k] * sh->tn[k] / 12.0, sh->I[k] * dm2);
}

double pf_form_shell_stable(pf_form_shell *sh, const double *m, double d_m)
{
    const int *conn = sh->def->conn;
    rotary_inertia(sh, m, d_m);
    double ds = INFINITY;
    for (int e = 0; e < sh->nel; e++) {
        double mmin = INFINITY, imin = INFINITY;
        for (int a = 0; a < 4; a++)
            mmin = fmin(mmin, m[conn[4 * e + a]]), imin = fmin(imin, sh->I[conn[4 * e + a]]);
        double lam = sh->kt[e] / mmin + sh->kr[e] / imin;
        if (lam > 0.0)
            ds = fmin(ds, 2.0 / sqrt(lam));
    }
    if (!isfinite(d_m))
        return ds;
    return isfinite(ds) ? 1.0 / sqrt(1.0 / (d_m * d_m) + 1.0 / (ds * ds)) : d_m;
}

/* G_J = sum_a x_a dN_a/dX_J (J = 1, 2) of the corners xa. */
static void tangents(const double *xa, const double *dn, double G[6])
{
    for (int i = 0; i < 6; i++)
        G[i] = 0.0;
    for (int a = 0; a < 4; a++)
        for (int i = 0; i < 3; i++)
            G[i] += xa[3 * a + i] * dn[a], G[3 + i] += xa[3 * a + i] * dn[4 + a];
}

/* Turns the rows f1, f2 of f about n by the rotation R of the in-plane
 * F = [f_i . G_J] = R U (tan theta = (F21 - F12) / (F11 + F22)): the basis
 * then spins with the material, so the forces and moments kept in it are
 * objective (an in-plane spin, which the smallest-rotation basis alone
 * does not follow, leaves them unchanged) and F in it is U. */
static int corotate(double *f, const double *xa, const double *dn)
{
    double G[6], F[4];
    tangents(xa, dn, G);
    for (int i = 0; i < 2; i++)
        for (int J = 0; J < 2; J++)
            F[2 * i + J] = dot3(f + 3 * i, G + 3 * J);
    double th = atan2(F[2] - F[1], F[0] + F[3]), c = cos(th), s = sin(th);
    if (!(F[0] + F[3] > 0.0))
        return -1;
    for (int i = 0; i < 3; i++) {
        double a = f[i], b = f[3 + i];
        f[i] = c * a + s * b, f[3 + i] = -s * a + c * b;
    }
    return 0;
}

/* Kinematics of element e at x over dt: basis, B, gamma, area, the
 * increments de, dk, and kin's shear increments, mode rates, F. */
static int kinematics(pf_form_shell *sh, int e, const double *x, const double *v, double dt,
                      double c[3], double de[4], double dk[3], char *err, size_t errlen)
{
    double xa[12], n[3], *kin = sh->kin + (size_t)K_N * e, *f = kin + K_F, *B = kin + K_B;
    double *gam = kin + K_G;
    corners(sh, e, x, xa);
    if (!(normal_of(xa, n) > 0.0) || carry_basis(sh->X0 + 9 * e, n, f) ||
        corotate(f, xa, sh->dn + 8 * e) || !((kin[K_A] = plane_b(xa, f, c, B, gam)) > 0.0)) {
        snprintf(err, errlen, "shell element %d: degenerate, inverted or turned over",
                 sh->def->id[e]);
        return -1;
    }
    double L[4] = {0, 0, 0, 0}, r[5] = {0, 0, 0, 0, 0}, q[5] = {0, 0, 0, 0, 0};
    double G[6];
    for (int a = 0; a < 4; a++) {
        int k = sh->def->conn[4 * e + a];
        double vh[3], wh[3];
        for (int i = 0; i < 3; i++)
            vh[i] = dot3(f + 3 * i, v + 3 * k), wh[i] = dot3(f + 3 * i, sh->w + 3 * k);
        for (int i = 0; i < 2; i++)
            for (int J = 0; J < 2; J++)
                L[2 * i + J] += vh[i] * B[4 * J + a];
        r[0] += B[a] * wh[1], r[1] -= B[4 + a] * wh[0];
        r[2] += 0.5 * (B[4 + a] * wh[1] - B[a] * wh[0]);
        r[3] += B[a] * vh[2] + 0.25 * wh[1], r[4] += B[4 + a] * vh[2] - 0.25 * wh[0];
        const double qa[5] = {vh[2], wh[0], wh[1], vh[0], vh[1]};
        for (int j = 0; j < 5; j++)
            q[j] += gam[a] * qa[j];
    }
    tangents(xa, sh->dn + 8 * e, G);
    de[0] = L[0] * dt, de[1] = L[3] * dt, de[2] = 0.0, de[3] = 0.5 * (L[1] + L[2]) * dt;
    for (int a = 0; a < 4; a++)
        kin[K_PS + a] = dot3(n, sh->w + 3 * sh->def->conn[4 * e + a]) - 0.5 * (L[2] - L[1]);
    for (int j = 0; j < 3; j++)
        dk[j] = r[j] * dt;
    kin[K_DG] = r[3] * dt, kin[K_DG + 1] = r[4] * dt;
    memcpy(kin + K_Q, q, sizeof q);
    for (int i = 0; i < 2; i++)
        for (int J = 0; J < 2; J++)
            kin[K_FN + 2 * i + J] = dot3(f + 3 * i, G + 3 * J);
    return 0;
}

/* After the call: shear and hourglass forces, energies, nodal forces. */
static void forces(pf_form_shell *sh, int e, double dt)
{
    const pf_form_shsec *sec = &sh->def->secs[sh->def->sec[e]];
    double *kin = sh->kin + (size_t)K_N * e, *f = kin + K_F, *B = kin + K_B, *gam = kin + K_G;
    double A = kin[K_A], *dg = kin + K_DG, *q = kin + K_Q, *Q = sh->Q + 2 * e, *H = sh->H + 5 * e;
    double k[4], *Dr = sh->Dr + 4 * e, dsum = 0.0;
    bounds(sh, e, B, gam, A, k);
    const double kq[5] = {k[0], k[1], k[1], k[2], k[2]};
    double Q0[2] = {Q[0], Q[1]};
    Q[0] += sec->kts[0] * dg[0] + sec->kts[2] * dg[1];
    Q[1] += sec->kts[2] * dg[0] + sec->kts[1] * dg[1];
    sh->wq[e] += 0.5 * A * ((Q0[0] + Q[0]) * dg[0] + (Q0[1] + Q[1]) * dg[1]);
    for (int j = 0; j < 5; j++) {
        double h0 = H[j];
        H[j] += kq[j] * q[j] * dt;
        sh->wh[e] += 0.5 * (h0 + H[j]) * q[j] * dt;
    }
    for (int a = 0; a < 4; a++) {
        double d0 = Dr[a], ps = kin[K_PS + a];
        Dr[a] += k[3] * ps * dt;
        sh->wh[e] += 0.5 * (d0 + Dr[a]) * ps * dt;
        dsum += Dr[a];
    }
    const double *N = sh->N + 3 * e, *M = sh->M + 3 * e;
    for (int a = 0; a < 4; a++) {
        double b1 = B[a], b2 = B[4 + a], g = gam[a];
        double fl[3] = {A * (N[0] * b1 + N[2] * b2) + g * H[3] + 0.5 * dsum * b2,
                        A * (N[2] * b1 + N[1] * b2) + g * H[4] - 0.5 * dsum * b1,
                        A * (Q[0] * b1 + Q[1] * b2) + g * H[0]};
        double ml[2] = {-A * (M[1] * b2 + M[2] * b1 + 0.25 * Q[1]) + g * H[1],
                        A * (M[0] * b1 + M[2] * b2 + 0.25 * Q[0]) + g * H[2]};
        double *fe = sh->fe + 24 * e + 6 * a;
        for (int i = 0; i < 3; i++) {
            fe[i] = fl[0] * f[i] + fl[1] * f[3 + i] + fl[2] * f[6 + i];
            fe[3 + i] = ml[0] * f[i] + ml[1] * f[3 + i] + Dr[a] * f[6 + i];
        }
    }
}

/* Block k (elements first .. first + n - 1, one section) on thread tid's
 * buffers: kinematics, one call, the answers.  The elements' state changes
 * only after the call is accepted: a refused one leaves it as the last
 * increment left it. */
int pf_form_shell_block(pf_form_shell *sh, int k, int tid, const double *x, const double *v,
                        double t, double dt, long inc, char *err, size_t errlen)
{
    shbuf b;
    const int first = sh->blk_first[k], n = sh->blk_n[k];
    int *jelem = sh->jelem + (size_t)tid * sh->nblock;
    buf_carve(sh->blk + (size_t)tid * buf_per(sh->nsv) * sh->nblock, n, sh->nsv, &b);
    if (k == 0 && sh->drow && sh->dash_bad >= 0) {
        snprintf(err, errlen, "shells: the rotations' dashpot system has a pivot <= 0 at node "
                 "%d (rotary inertia against the section's viscous part beyond rounding)",
                 sh->mesh->node_id[sh->dash_bad]);
        return -1;
    }
    for (int i = 0; i < n; i++) {
        int e = first + i;
        double c[3], de[4], dk[3];
        if (kinematics(sh, e, x, v, dt, c, de, dk, err, errlen))
            return -1;
        stage(sh, &b, n, i, e, c, de, dk, sh->kin + (size_t)K_N * e + K_FN);
        jelem[i] = sh->def->id[e];
    }
    const pf_form_shsec *sec = &sh->def->secs[sh->def->sec[first]];
    if (call_section(sh, sec, &b, n, jelem, inc, t, dt, err, errlen))
        return -1;
    for (int i = 0; i < n; i++) {
        int e = first + i;
        for (int j = 0; j < 3; j++) {   /* curvInc is the increment staged, unchanged */
            sh->K[3 * e + j] += b.curv[i + j * n], sh->Kdot[3 * e + j] = b.curv[i + j * n] / dt;
            sh->N[3 * e + j] = b.f1[i + j * n], sh->M[3 * e + j] = b.m1[i + j * n];
        }
        for (int j = 0; j < sh->nsv; j++)
            sh->sv[(size_t)e * sh->nsv + j] = b.s1[i + j * n];
        sh->eint[e] = b.e1[i], sh->einel[e] = b.i1[i];
        memcpy(sh->F + 4 * e, sh->kin + (size_t)K_N * e + K_FN, 4 * sizeof(double));
        sh->f33[e] *= exp(b.strain[i + PF_VUGENS_E33 * n]);
        sh->tan[2 * e] = elastic_bound(sec, &b, n, i, dt);
        sh->tan[2 * e + 1] = row_bound(&b, n, i, 0);
        forces(sh, e, dt);
    }
    return 0;
}

int pf_form_shell_pass(pf_form_shell *sh, const double *x, const double *v, double t,
                       double dt, long inc, double *fint, char *err, size_t errlen)
{
    for (int k = 0; k < sh->nblocks; k++)
        if (pf_form_shell_block(sh, k, 0, x, v, t, dt, inc, err, errlen)) {
            char msg[700];
            snprintf(msg, sizeof msg, "%s", err);
            snprintf(err, errlen, "increment %ld, t = %g: %s", inc, t, msg);
            return -1;
        }
    pf_form_shell_gather(sh, fint);
    return 0;
}

void pf_form_shell_gather(pf_form_shell *sh, double *fint)
{
    for (int k = 0; k < sh->nnode; k++) {
        if (!sh->on[k])
            continue;
        double f[6] = {0, 0, 0, 0, 0, 0};
        for (int j = sh->ne_start[k]; j < sh->ne_start[k + 1]; j++)
            for (int i = 0; i < 6; i++)
                f[i] += sh->fe[sh->ne[j] + i];
        for (int i = 0; i < 3; i++)
            fint[3 * k + i] += f[i], sh->mint[3 * k + i] = f[3 + i];
    }
}

void pf_form_shell_energies(const pf_form_shell *sh, double *ke, double *se, double *ae)
{
    *ke = *se = *ae = 0.0;
    for (int k = 0; k < sh->nnode; k++)
        if (sh->on[k])
            *ke += 0.5 * sh->I[k] * dot3(sh->w + 3 * k, sh->w + 3 * k);
    for (int e = 0; e < sh->nel; e++)
        *se += sh->area0[e] * sh->eint[e] + sh->wq[e], *ae += sh->wh[e];
}

const double *pf_form_shell_basis(const pf_form_shell *sh, int e)
{
    return sh->kin + (size_t)K_N * e + K_F;
}
