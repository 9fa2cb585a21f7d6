#include "driver/hosts/form_membrane.h"

#include "core/tensor.h"
#include "vumat/layout.h"
#include "driver/hosts/abqerr.h"
#include "driver/hosts/form_hourglass.h"
#include "driver/hosts/form_viscous.h"
#include "driver/hosts/form_warp.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define HG_RF 0.005         /* default hourglass modulus / G (Abaqus' r_F) */
#define HG_VISC 0.1         /* viscous form: c / (h0 A0 |dN| rho c_d) */
#define HG_NORMAL 1e-4      /* the normal control / the in-plane one */

/* The per-element steps of an increment, inlined into one copy for each
 * element type (nen 3 or 4) so that their node loops unroll: the same
 * operations in the same order. */
#define ELEMENT_STEP static inline __attribute__((always_inline))

static void cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Unit normal of the node order: diagonals of a quad, edges of a triangle. */
static double normal(const double *x, const int *c, int nen, double n[3])
{
    double d1[3], d2[3];
    const double *p0 = x + 3 * c[0], *p1 = x + 3 * c[1], *p2 = x + 3 * c[2];
    const double *p3 = nen == 4 ? x + 3 * c[3] : p0;
    for (int i = 0; i < 3; i++) {
        d1[i] = nen == 4 ? p2[i] - p0[i] : p1[i] - p0[i];
        d2[i] = nen == 4 ? p3[i] - p1[i] : p2[i] - p0[i];
    }
    cross(d1, d2, n);
    double l = sqrt(dot(n, n));
    for (int i = 0; i < 3 && l > 0.0; i++)
        n[i] /= l;
    return l;
}

int pf_form_ref_basis(const pf_form_orient *o, const double N[3], double E[9])
{
    double a[3] = {1, 0, 0};
    if (o->given)
        memcpy(a, o->a, sizeof a);
    else if (fabs(N[0]) > cos(0.1 * M_PI / 180.0))
        a[0] = 0, a[2] = 1;
    double an = dot(a, N), p[3], l;
    for (int i = 0; i < 3; i++)
        p[i] = a[i] - an * N[i];
    l = sqrt(dot(p, p));
    if (!(l > 1e-6 * sqrt(dot(a, a))))
        return -1;
    double q[3], c = cos(o->angle), s = sin(o->angle);
    for (int i = 0; i < 3; i++)
        p[i] /= l;
    cross(N, p, q);
    for (int i = 0; i < 3; i++) {
        E[i] = c * p[i] + s * q[i];
        E[6 + i] = N[i];
    }
    cross(N, E, E + 3);
    return 0;
}

/* dN/dX of the reference, the area and the hourglass vectors.  -1 if a
 * corner Jacobian is not positive (zero area, inverted, not convex). */
static int ref_shape(const double xl[4][2], int nen, double dn[8], double *area,
                     double hg[4])
{
    memset(dn, 0, 8 * sizeof(double));
    memset(hg, 0, 4 * sizeof(double));
    if (nen == 3) {
        double det = (xl[1][0] - xl[0][0]) * (xl[2][1] - xl[0][1]) -
                     (xl[2][0] - xl[0][0]) * (xl[1][1] - xl[0][1]);
        for (int a = 0; a < 3; a++) {
            int b = (a + 1) % 3, c = (a + 2) % 3;
            dn[2 * a] = (xl[b][1] - xl[c][1]) / det;
            dn[2 * a + 1] = (xl[c][0] - xl[b][0]) / det;
        }
        *area = 0.5 * det;
        return det > 0.0 ? 0 : -1;
    }
    static const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
    for (int k = 0; k < 4; k++) {   /* corner Jacobians: edges k-1 -> k -> k+1 */
        const double *p = xl[k], *a = xl[(k + 1) % 4], *b = xl[(k + 3) % 4];
        if ((a[0] - p[0]) * (b[1] - p[1]) - (a[1] - p[1]) * (b[0] - p[0]) <= 0.0)
            return -1;
    }
    double J[2][2] = {{0, 0}, {0, 0}};
    for (int a = 0; a < 4; a++)
        for (int i = 0; i < 2; i++) {
            J[i][0] += xl[a][i] * 0.25 * sx[a];
            J[i][1] += xl[a][i] * 0.25 * sy[a];
        }
    double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    for (int a = 0; a < 4; a++) {
        double g0 = 0.25 * sx[a], g1 = 0.25 * sy[a];
        dn[2 * a] = (J[1][1] * g0 - J[1][0] * g1) / det;
        dn[2 * a + 1] = (-J[0][1] * g0 + J[0][0] * g1) / det;
    }
    *area = 4.0 * det;
    static const double h[4] = {1, -1, 1, -1};
    double hx = 0, hy = 0;
    for (int a = 0; a < 4; a++)
        hx += h[a] * xl[a][0], hy += h[a] * xl[a][1];
    for (int a = 0; a < 4; a++)
        hg[a] = 0.25 * (h[a] - hx * dn[2 * a] - hy * dn[2 * a + 1]);
    return 0;
}

/* khg of element e (form_membrane.h): the stiffness k, or the viscous c
 * without its sqrt(mscale). */
static int hg_coefficient(pf_form_membrane *mb, int e, char *err, size_t errlen)
{
    const pf_form_section *sec = &mb->sec[e];
    const pf_form_matl *ml = &mb->matl[sec->mat];
    double sum = 0.0, s = sec->hg.scale > 0.0 ? sec->hg.scale : 1.0;
    if (pf_form_mesh_nen(mb->mesh, e) != 4 || ml->carrier)
        return 0;
    for (int j = 0; j < 8; j++)
        sum += mb->dn[8 * e + j] * mb->dn[8 * e + j];
    double geo = s * sec->thickness * mb->area0[e];
    if (sec->hg.viscous) {
        mb->khg[e] = HG_VISC * geo * sqrt(sum) * sqrt(ml->modulus * ml->mat->density);
        return 0;
    }
    double rG = sec->hg.stiffness > 0.0 ? sec->hg.stiffness : HG_RF * ml->shear;
    if (!(rG > 0.0)) {
        snprintf(err, errlen, "element %d: material %s shows no shear stiffness in the "
                 "packaging call (dsigma12/dgamma12 = %g) to scale the hourglass control "
                 "with: give *HOURGLASS STIFFNESS, or *SECTION CONTROLS, HOURGLASS=VISCOUS",
                 mb->mesh->elem_id[e], ml->mat->name, ml->shear);
        return -1;
    }
    mb->khg[e] = rG * geo * sum;
    if (!sec->hg.enhanced)
        return 0;
    if (!(ml->ebar[0] > 0.0)) {
        snprintf(err, errlen, "element %d: material %s shows no positive uniaxial stiffness "
                 "along both its 1 and 2 axes in the packaging call, which "
                 "HOURGLASS=ENHANCED scales with", mb->mesh->elem_id[e], ml->mat->name);
        return -1;
    }
    /* the element's axes, not the section's: along fibres that cross the
     * element the mode is its trellis shear, which Ebar_1 would lock */
    double *cs = mb->hgax + 2 * e, *dnr = mb->dnax + 8 * e, eax[2];
    pf_form_hg_axes(mb->dn + 8 * e, cs, dnr);
    if (pf_form_hg_axis_moduli((const double (*)[2])ml->tangent, ml->shear, ml->ebar, cs, eax)) {
        snprintf(err, errlen, "element %d: material %s shows no positive uniaxial stiffness "
                 "along the element's axes (%.3g deg from the section's; G = %g in the "
                 "packaging call), which HOURGLASS=ENHANCED scales with",
                 mb->mesh->elem_id[e], ml->mat->name, atan2(cs[1], cs[0]) * 180.0 / M_PI,
                 ml->shear);
        return -1;
    }
    pf_form_hg_enhanced_k(dnr, sec->thickness, mb->area0[e], eax, s, mb->kenh + 2 * e);
    return 0;
}

static int setup_element(pf_form_membrane *mb, int e, char *err, size_t errlen)
{
    const pf_form_mesh *m = mb->mesh;
    const int *c = m->conn + 4 * e;
    int nen = pf_form_mesh_nen(m, e), id = m->elem_id[e];
    double N[3], *E = mb->E + 9 * e, xc[3] = {0, 0, 0}, xl[4][2];
    if (!(normal(m->X, c, nen, N) > 0.0)) {
        snprintf(err, errlen, "element %d has zero area (degenerate, or its nodes cross)", id);
        return -1;
    }
    if (pf_form_ref_basis(&mb->sec[e].orient, N, E)) {
        snprintf(err, errlen, "element %d: the orientation's 1 axis is along the element "
                 "normal", id);
        return -1;
    }
    for (int a = 0; a < nen; a++)
        for (int i = 0; i < 3; i++)
            xc[i] += m->X[3 * c[a] + i] / nen;
    for (int a = 0; a < nen; a++) {
        double d[3];
        for (int i = 0; i < 3; i++)
            d[i] = m->X[3 * c[a] + i] - xc[i];
        xl[a][0] = dot(d, E), xl[a][1] = dot(d, E + 3);
    }
    if (ref_shape(xl, nen, mb->dn + 8 * e, &mb->area0[e], mb->hg + 4 * e)) {
        snprintf(err, errlen, "element %d is inverted, degenerate or not convex", id);
        return -1;
    }
    if (nen == 4)
        pf_form_warp_kappa(mb->dn + 8 * e, mb->kap + 2 * e);
    double *F = mb->F + 9 * e;
    pf_mat3_identity(F), pf_mat3_identity(mb->U + 9 * e);
    mb->R[4 * e] = mb->R[4 * e + 3] = 1.0;    /* R = I, its zeros calloc's */
    memcpy(mb->frame + 9 * e, E, 9 * sizeof(double));
    mb->mscale[e] = 1.0;
    return 0;
}

/* Blocks: elements of each material in increasing order, nblock at most. */
static int make_blocks(pf_form_membrane *mb)
{
    int ne = mb->nelem, k = 0, nb = 0;
    mb->order = malloc((size_t)ne * sizeof(int));
    int cap = ne / mb->nblock + mb->nmat + 1;
    mb->blk_first = malloc((size_t)cap * sizeof(int));
    mb->blk_n = malloc((size_t)cap * sizeof(int));
    mb->blk_mat = malloc((size_t)cap * sizeof(int));
    mb->blk_dte = malloc((size_t)cap * sizeof(double));
    mb->blk_dte_e = malloc((size_t)cap * sizeof(int));
    if (!mb->order || !mb->blk_first || !mb->blk_n || !mb->blk_mat || !mb->blk_dte ||
        !mb->blk_dte_e)
        return -1;
    for (int mat = 0; mat < mb->nmat; mat++) {
        int start = k;
        for (int e = 0; e < ne && !mb->matl[mat].carrier; e++)
            if (mb->sec[e].mat == mat)
                mb->order[k++] = e;
        for (int f = start; f < k; f += mb->nblock, nb++) {
            mb->blk_first[nb] = f, mb->blk_mat[nb] = mat;
            mb->blk_n[nb] = k - f < mb->nblock ? k - f : mb->nblock;
        }
    }
    mb->nblocks = nb;
    return 0;
}

static int alloc_arrays(pf_form_membrane *mb)
{
    size_t ne = (size_t)mb->nelem;
    struct { double **p; size_t n; } a[] = {
        {&mb->dn, 8}, {&mb->hg, 4}, {&mb->E, 9}, {&mb->area0, 1}, {&mb->khg, 1},
        {&mb->mscale, 1}, {&mb->F, 9}, {&mb->U, 9}, {&mb->R, 4}, {&mb->frame, 9},
        {&mb->s, 4}, {&mb->sv, (size_t)mb->nsv}, {&mb->eint, 1}, {&mb->einel, 1},
        {&mb->Q, 3}, {&mb->whg, 1}, {&mb->fe, 12}, {&mb->dte, 1}, {&mb->lchar, 1}, {&mb->wse, 1},
        {&mb->wvd, 1}, {&mb->kenh, 2}, {&mb->hgax, 2}, {&mb->dnax, 8}, {&mb->wenh, 1},
        {&mb->kap, 2}, {&mb->sw, 2}, {&mb->grad, 8}};
    for (size_t i = 0; i < sizeof a / sizeof a[0]; i++)
        if (!(*a[i].p = calloc(ne * a[i].n + 1, sizeof(double))))
            return -1;
    mb->geom = calloc(ne + 1, sizeof *mb->geom);
    return mb->geom ? 0 : -1;
}

void pf_form_membrane_close(pf_form_membrane *mb)
{
    double *a[] = {mb->dn, mb->hg, mb->E, mb->area0, mb->khg, mb->mscale, mb->F, mb->U,
                   mb->R, mb->frame, mb->s, mb->sv, mb->eint, mb->einel, mb->Q, mb->whg, mb->fe,
                   mb->dte, mb->lchar, mb->wse, mb->wvd, mb->kenh, mb->hgax, mb->dnax, mb->wenh,
                   mb->kap, mb->sw, mb->grad};
    for (size_t i = 0; i < sizeof a / sizeof a[0]; i++)
        free(a[i]);
    free(mb->geom);
    free(mb->order), free(mb->blk_first), free(mb->blk_n), free(mb->blk_mat);
    free(mb->blk_dte), free(mb->blk_dte_e);
    memset(mb, 0, sizeof *mb);
}

int pf_form_membrane_work(const pf_form_membrane *mb, pf_xblock *w)
{
    int cap = mb->nblock > 4 ? mb->nblock : 4;
    return pf_xblock_alloc(w, cap, mb->nsv) ? 0 : -1;
}

/* The packaging call of material k: four points, fictitious in-plane
 * strains, M = the largest |dsigma| / |deps|, G = dsigma12 / dgamma12 of
 * the pure-shear point. */
static int package(pf_form_membrane *mb, int k, pf_xblock *w, char *err, size_t errlen)
{
    const double (*probe)[4] = pf_form_probe;
    pf_form_matl *ml = &mb->matl[k];
    pf_form_probe_stage(w, ml->mat->density, ml->mat->nstatev);
    if (pf_xblock_call(w, ml->vumat, 4, 1, ml->mat->nstatev, ml->mat->props,
                       ml->mat->nprops, 0.0, 0.0, ml->name)) {
        snprintf(err, errlen, "material %s, packaging call (t = 0): %s", ml->mat->name,
                 pf_abqerr_message());
        return -1;
    }
    double M = 0.0;
    for (int i = 0; i < 4; i++) {
        double ds = 0.0, de = 0.0;
        for (int j = 0; j < 4; j++) {
            double s = w->stress1[i + 4 * j], wt = j == 3 ? 2.0 : 1.0;
            if (!isfinite(s)) {
                snprintf(err, errlen, "material %s, packaging call: non-finite stress",
                         ml->mat->name);
                return -1;
            }
            ds += wt * s * s;
            de += wt * probe[i][j] * probe[i][j];
        }
        M = fmax(M, sqrt(ds / de));
    }
    if (!(M > 0.0)) {
        snprintf(err, errlen, "material %s: the packaging call shows no stiffness (no "
                 "stable increment can be derived)", ml->mat->name);
        return -1;
    }
    ml->modulus = M;
    ml->shear = w->stress1[3 + 4 * 3] / (2.0 * probe[3][3]);
    /* C[I][J] = d sigma_II / d eps_JJ from the points strained along 1, 2 */
    double C[2][2];
    for (int I = 0; I < 2; I++)
        for (int J = 0; J < 2; J++)
            C[I][J] = w->stress1[J + 4 * I] / probe[J][J];
    if (pf_form_hg_uniaxial(C, ml->ebar))
        ml->ebar[0] = ml->ebar[1] = 0.0;
    memcpy(ml->tangent, C, sizeof C);
    double s_el[16];
    memcpy(s_el, w->stress1, sizeof s_el);
    return pf_form_viscous_time(w, ml->vumat, ml->mat->props, ml->mat->nprops,
                                ml->mat->nstatev, ml->mat->density, ml->name, M, s_el,
                                &ml->vtime, err, errlen);
}

int pf_form_membrane_open(pf_form_membrane *mb, const pf_form_mesh *mesh,
                          const pf_form_section *sec, pf_form_matl *matl, int nmat, int nblock,
                          char *err, size_t errlen)
{
    memset(mb, 0, sizeof *mb);
    mb->mesh = mesh, mb->nelem = mesh->nelem, mb->sec = sec, mb->matl = matl;
    mb->nmat = nmat, mb->nblock = nblock < 1 ? 1 : nblock;
    for (int k = 0; k < nmat; k++) {
        if (!(matl[k].mat->density > 0.0)) {
            snprintf(err, errlen, "material %s needs a *DENSITY > 0 (the explicit host "
                     "lumps mass from it)", matl[k].mat->name);
            return -1;
        }
        if (matl[k].mat->nstatev > mb->nsv)
            mb->nsv = matl[k].mat->nstatev;
    }
    if (alloc_arrays(mb) || make_blocks(mb)) {
        pf_form_membrane_close(mb);
        snprintf(err, errlen, "membrane elements: out of memory for the arrays of %d elements "
                 "(%d state variables each)", mesh->nelem, mb->nsv);
        return -1;
    }
    pf_xblock w;
    if (pf_form_membrane_work(mb, &w)) {
        pf_form_membrane_close(mb);
        snprintf(err, errlen, "membrane elements: out of memory for a vumat_ block of %d "
                 "points", nblock);
        return -1;
    }
    int rc = 0;
    for (int k = 0; rc == 0 && k < nmat; k++)
        rc = matl[k].carrier ? 0 : package(mb, k, &w, err, errlen);
    pf_xblock_free(&w);
    for (int e = 0; rc == 0 && e < mb->nelem; e++)
        rc = setup_element(mb, e, err, errlen) || hg_coefficient(mb, e, err, errlen);
    if (rc)
        pf_form_membrane_close(mb);
    return rc;
}

double pf_form_membrane_mass(const pf_form_membrane *mb, int e)
{
    const pf_form_section *s = &mb->sec[e];
    return mb->matl[s->mat].mat->density * mb->mscale[e] * mb->area0[e] * s->thickness;
}

/* Current basis of element e at x and its in-plane F, its columns scaled by
 * the warp's s (form_warp.h, its measure kept in geom[e] for the forces);
 * -1 when the element has turned over (normal reversed) or collapsed. */
ELEMENT_STEP int current_F(const pf_form_membrane *mb, int e, const double xe[4][3], int nen,
                           double F1[9], double fr[9], double s[2])
{
    const double *dn = mb->dn + 8 * e, *E = mb->E + 9 * e;
    double G1[3] = {0, 0, 0}, G2[3] = {0, 0, 0}, n[3];
    PF_UNROLL(4)
    for (int a = 0; a < nen; a++)
        PF_UNROLL(3)
        for (int i = 0; i < 3; i++) {
            G1[i] += xe[a][i] * dn[2 * a];
            G2[i] += xe[a][i] * dn[2 * a + 1];
        }
    cross(G1, G2, n);
    double l = sqrt(dot(n, n));
    if (!(l > 0.0))
        return -1;
    for (int i = 0; i < 3; i++)
        n[i] /= l;
    double k[3], cth = dot(E + 6, n);
    if (!(cth > -0.999999))
        return -1;
    cross(E + 6, n, k);
    PF_UNROLL(2)
    for (int r = 0; r < 2; r++) {
        double kx[3], kkx[3];
        cross(k, E + 3 * r, kx);
        cross(k, kx, kkx);
        PF_UNROLL(3)
        for (int i = 0; i < 3; i++)
            fr[3 * r + i] = E[3 * r + i] + kx[i] + kkx[i] / (1.0 + cth);
    }
    memcpy(fr + 6, n, 3 * sizeof(double));
    double F33 = F1[8];
    memset(F1, 0, 9 * sizeof(double));
    F1[0] = dot(fr, G1), F1[1] = dot(fr, G2);
    F1[3] = dot(fr + 3, G1), F1[4] = dot(fr + 3, G2);
    F1[8] = F33;
    s[0] = s[1] = 1.0;
    if (nen == 4) {
        pf_form_warp_measure(xe, mb->hg + 4 * e, dn, mb->kap + 2 * e, s, &mb->geom[e]);
        F1[0] *= s[0], F1[3] *= s[0], F1[1] *= s[1], F1[4] *= s[1];
    }
    return 0;
}

/* dN_a/dX_J s_J: their gradients() with the scaled F are F^-T dN_a/dX of the
 * unscaled one, the true grad_x N_a. */
ELEMENT_STEP void scaled_dn(const double *dn, const double s[2], int nen, double dns[8])
{
    PF_UNROLL(4)
    for (int a = 0; a < nen; a++)
        dns[2 * a] = s[0] * dn[2 * a], dns[2 * a + 1] = s[1] * dn[2 * a + 1];
}

/* The characteristic length 2 / sqrt(nen lambda), lambda a bound of the
 * largest eigenvalue of B B^T (tensor strains) at the current gradients g:
 * exact for a square (its side) and for any element with sum gx gy = 0.
 * dt = L / c_d is then the element's uniform-strain stability limit with
 * lumped mass. */
/* fmax, inline (libm's is a call): the larger, or the one that is not a NaN. */
static double larger(double x, double y)
{
    return x > y || isnan(y) ? x : y;
}

ELEMENT_STEP double char_length(const double g[4][2], int nen)
{
    double a = 0, b = 0, c = 0;
    PF_UNROLL(4)
    for (int k = 0; k < nen; k++)
        a += g[k][0] * g[k][0], b += g[k][1] * g[k][1], c += g[k][0] * g[k][1];
    double r = fabs(c) / sqrt(2.0);     /* a, b, r >= +0: no signed zero to tell apart */
    double lam = larger(larger(a + r, b + r), 0.5 * (a + b) + 2.0 * r);
    return 2.0 / sqrt(nen * lam);
}

/* grad_x N_a = F^-T dN_a/dX of the in-plane F; returns det F (2x2). */
ELEMENT_STEP double gradients(const double *dn, const double F[9], int nen, double g[4][2])
{
    double det = F[0] * F[4] - F[1] * F[3];
    PF_UNROLL(4)
    for (int a = 0; a < nen; a++) {
        g[a][0] = (F[4] * dn[2 * a] - F[3] * dn[2 * a + 1]) / det;
        g[a][1] = (-F[1] * dn[2 * a] + F[0] * dn[2 * a + 1]) / det;
    }
    return det;
}

/* Slot i of the block <- element e, all but the kinematics: the nodes'
 * positions, F1 (w->F1, row-major) and the frame, Old stress, state and
 * energies, the gradients and length, coordMp; -1 when e turned over. */
ELEMENT_STEP int stage_shape(pf_form_membrane *mb, pf_xblock *w, int nb, int i, int e,
                             const double *x, int nen, char *err, size_t errlen)
{
    double *F1 = w->F1 + 9 * i, fr[9];
    double *sw = mb->sw + 2 * e, dns[8], (*g)[2] = (double (*)[2])(mb->grad + 8 * e);
    const pf_form_matl *ml = &mb->matl[mb->sec[e].mat];
    const int *c = mb->mesh->conn + 4 * e, nsv = ml->mat->nstatev;
    double xe[4][3];    /* the nodes' positions, gathered once */
    PF_UNROLL(4)
    for (int a = 0; a < nen; a++)
        PF_UNROLL(3)
        for (int j = 0; j < 3; j++)
            xe[a][j] = x[3 * c[a] + j];
    F1[8] = mb->F[9 * e + 8];
    if (current_F(mb, e, (const double (*)[3])xe, nen, F1, fr, sw)) {
        snprintf(err, errlen, "element %d has turned over or collapsed",
                 mb->mesh->elem_id[e]);
        return -1;
    }
    memcpy(mb->frame + 9 * e, fr, sizeof fr);
    PF_UNROLL(4)
    for (int j = 0; j < 4; j++)
        w->stress0[i + j * nb] = mb->s[4 * e + j];
    const double *sv = mb->sv + (size_t)e * mb->nsv;   /* locals: the stores alias neither */
    double *state0 = w->state0 + i;
    PF_UNROLL(2)
    for (int j = 0; j < nsv; j++)
        state0[j * nb] = sv[j];
    w->eint0[i] = mb->eint[e], w->einel0[i] = mb->einel[e];
    w->density[i] = ml->mat->density;
    w->temp[i] = 0.0;
    scaled_dn(mb->dn + 8 * e, sw, nen, dns);
    gradients(dns, F1, nen, g);     /* kept for the forces: unstage leaves them */
    mb->lchar[e] = w->charlen[i] = char_length((const double (*)[2])g, nen);
    PF_UNROLL(3)
    for (int j = 0; j < 3; j++) {
        double s = 0.0;
        PF_UNROLL(4)
        for (int a = 0; a < nen; a++)
            s += xe[a][j];
        w->coord[i + j * nb] = s / nen;
    }
    return 0;
}

/* stage_shape and the kinematics of slot i, point by point: R1 and U1
 * row-major in w->R1, w->U1 (the fallback of stage_lanes, which says
 * why it failed). */
ELEMENT_STEP int stage_nen(pf_form_membrane *mb, pf_xblock *w, int nb, int i, int e,
                          const double *x, int nen, char *err, size_t errlen)
{
    double *F1 = w->F1 + 9 * i, *R1 = w->R1 + 9 * i, *U1 = w->U1 + 9 * i, D[9], S[3];
    if (stage_shape(mb, w, nb, i, e, x, nen, err, errlen))
        return -1;
    pf_status st = pf_xblock_kinematics_plane(mb->U + 9 * e, F1, R1, U1, D, S);
    if (st.code != PF_OK) {
        snprintf(err, errlen, "element %d is inverted or degenerate (%s: %g)",
                 mb->mesh->elem_id[e], st.what, st.value);
        return -1;
    }
    pf_xblock_stage(w, nb, i, 1, D, S, mb->U + 9 * e, U1, mb->F + 9 * e, F1);
    return 0;
}

static int stage(pf_form_membrane *mb, pf_xblock *w, int nb, int i, int e, const double *x,
                 char *err, size_t errlen)
{
    if (mb->mesh->conn[4 * e + 3] < 0)
        return stage_nen(mb, w, nb, i, e, x, 3, err, errlen);
    return stage_nen(mb, w, nb, i, e, x, 4, err, errlen);
}

/* stage_shape of slot i, F1's defgrad columns (11, 22, 33, 12, 21) into Fc
 * for the whole block's kinematics, and the Old stretch and defgrad. */
ELEMENT_STEP int stage_lane_nen(pf_form_membrane *mb, pf_xblock *w, int nb, int i, int e,
                               const double *x, int nen, double *Fc, char *err, size_t errlen)
{
    const double *F1 = w->F1 + 9 * i;
    if (stage_shape(mb, w, nb, i, e, x, nen, err, errlen))
        return -1;
    Fc[i] = F1[0], Fc[i + nb] = F1[4], Fc[i + 2 * nb] = F1[8];
    Fc[i + 3 * nb] = F1[1], Fc[i + 4 * nb] = F1[3];
    pf_xblock_stage_old(w, nb, i, mb->U + 9 * e, mb->F + 9 * e);
    return 0;
}

/* The block's slots with the kinematics of the whole block at once
 * (pf_xblock_kinematics_lanes_rot, the same bits as point by point): F1's
 * columns in w->R1, U1's stretch columns and R1's (c, s) in w->U1 (4 n and
 * 2 n), which unstage reads (staged_rotation).  mb->U is in plane and
 * symmetric (the closed form's, or I), as the lanes need.  0, or -1 when
 * some element failed: the block is then staged point by point, which
 * reports the first failure as it would have. */
static int stage_lanes(pf_form_membrane *mb, pf_xblock *w, int n, const int *order,
                       const double *x, char *err, size_t errlen)
{
    double *Fc = w->R1;
    for (int i = 0; i < n; i++) {
        int e = order[i], rc = mb->mesh->conn[4 * e + 3] < 0
                                   ? stage_lane_nen(mb, w, n, i, e, x, 3, Fc, err, errlen)
                                   : stage_lane_nen(mb, w, n, i, e, x, 4, Fc, err, errlen);
        if (rc)
            return -1;
    }
    return pf_xblock_kinematics_lanes_rot(w, n, Fc, w->stretch0, w->U1, w->U1 + 4 * n);
}

/* R1 and U1 of slot i as stage left them: the lanes' columns, or
 * row-major (stage_nen); U1[8] is the staged F33. */
static inline void staged_rotation(const pf_xblock *w, int nb, int i, int lanes, double R1[9],
                                   double U1[9])
{
    if (!lanes) {
        memcpy(R1, w->R1 + 9 * i, 9 * sizeof(double));
        memcpy(U1, w->U1 + 9 * i, 9 * sizeof(double));
        return;
    }
    const double *u = w->U1, *cs = w->U1 + 4 * nb;
    double c = cs[i], sn = cs[i + nb];
    pf_mat3_identity(R1);   /* polar_plane's R1 and U1, to the bit */
    R1[0] = c, R1[1] = -sn, R1[3] = sn, R1[4] = c;
    memset(U1, 0, 9 * sizeof(double));
    U1[0] = u[i], U1[4] = u[i + nb], U1[1] = U1[3] = u[i + 3 * nb];
    U1[8] = u[i + 2 * nb];
}

/* Element forces of e from its stress Sx (current basis), the bulk
 * viscosity pressure, the hourglass force and ENHANCED's in-plane forces fh
 * (NULL for the other forms). */
ELEMENT_STEP void forces(pf_form_membrane *mb, int e, const double Sx[9], double sbv,
                         double vol, const double g[4][2], int nen, const double (*fh)[3])
{
    double fr[9], hg[4], Q[3];  /* copies: the stores to f would reload them */
    memcpy(fr, mb->frame + 9 * e, sizeof fr);
    memcpy(hg, mb->hg + 4 * e, sizeof hg);
    memcpy(Q, mb->Q + 3 * e, sizeof Q);
    double *f = mb->fe + 12 * e;
    PF_UNROLL(4)
    for (int a = 0; a < 4; a++) {
        double t1 = 0.0, t2 = 0.0, t3 = 0.0;
        if (a < nen) {
            t1 = vol * ((Sx[0] + sbv) * g[a][0] + Sx[1] * g[a][1]) + hg[a] * Q[0];
            t2 = vol * (Sx[3] * g[a][0] + (Sx[4] + sbv) * g[a][1]) + hg[a] * Q[1];
            t3 = hg[a] * Q[2];
        }
        PF_UNROLL(3)
        for (int i = 0; i < 3; i++)
            f[3 * a + i] = t1 * fr[i] + t2 * fr[3 + i] + t3 * fr[6 + i];
        if (fh && a < nen)
            PF_UNROLL(3)
            for (int i = 0; i < 3; i++)
                f[3 * a + i] += fh[a][i];
    }
}

/* sum_a (v_a . d) gamma_a, in the node order (each q_i is its own sum). */
static inline double hg_rate(const double *v, const int c[4], const double d[3],
                             const double hg[4])
{
    double q = 0.0;
    PF_UNROLL(4)
    for (int a = 0; a < 4; a++)
        q += dot(v + 3 * c[a], d) * hg[a];
    return q;
}

/* Hourglass mode rate q_i = sum_a (v_a . e_i) gamma_a in the two in-plane
 * directions and along the normal; Q += k q dt (stiffness) or Q = c q
 * (viscous, its work accumulated). */
static void hourglass(pf_form_membrane *mb, int e, const double *v, double dt)
{
    const int *c = mb->mesh->conn + 4 * e;
    const double *fr = mb->frame + 9 * e, *hg = mb->hg + 4 * e;
    double q[3];
    double *Q = mb->Q + 3 * e;
    q[2] = hg_rate(v, c, fr + 6, hg);
    if (mb->sec[e].hg.enhanced) {   /* the plane: hourglass_enhanced, which needs no q[0..1] */
        Q[2] += HG_NORMAL * mb->khg[e] * q[2] * dt;
        return;
    }
    q[0] = hg_rate(v, c, fr, hg), q[1] = hg_rate(v, c, fr + 3, hg);
    if (mb->sec[e].hg.viscous) {
        double c = mb->khg[e] * sqrt(mb->mscale[e]);
        for (int r = 0; r < 3; r++) {
            Q[r] = (r < 2 ? 1.0 : HG_NORMAL) * c * q[r];
            mb->whg[e] += Q[r] * q[r] * dt;
        }
        return;
    }
    for (int r = 0; r < 3; r++)
        Q[r] += (r < 2 ? 1.0 : HG_NORMAL) * mb->khg[e] * q[r] * dt;
}

/* ENHANCED's in-plane forces fh (global) of element e from the fibres and
 * hourglass vector its warp measure kept, turned to the element's axes
 * (form_hourglass.h); W into wenh. */
static void hourglass_enhanced(pf_form_membrane *mb, int e, double fh[4][3])
{
    const pf_form_warp_geom *g = &mb->geom[e];
    mb->wenh[e] = pf_form_hg_enhanced_turned((const double (*)[3])g->G, mb->hgax + 2 * e, g->q,
                                             mb->hg + 4 * e, mb->dnax + 8 * e,
                                             mb->kenh + 2 * e, fh);
}

/* The warp's share of the nodal forces (form_warp.h), the stress work's
 * gradient through s: vol sum_J (F^-1 (sigma + sbv) F)_JJ d ln s_J / d x_a,
 * F the scaled in-plane F1, sigma in the current basis; added to fh. */
static void warp_forces(const double F1[9], const double Sx[9], double sbv, double vol,
                        const double (*dlns)[4][3], double fh[4][3])
{
    double det = F1[0] * F1[4] - F1[1] * F1[3];
    double inv[2][2] = {{F1[4] / det, -F1[1] / det}, {-F1[3] / det, F1[0] / det}};
    double S[2][2] = {{Sx[0] + sbv, Sx[1]}, {Sx[3], Sx[4] + sbv}};
    for (int J = 0; J < 2; J++) {
        double m = 0.0;
        for (int r = 0; r < 2; r++)
            for (int k = 0; k < 2; k++)
                m += inv[J][r] * S[r][k] * F1[3 * k + J];
        for (int a = 0; a < 4; a++)
            for (int i = 0; i < 3; i++)
                fh[a][i] += vol * m * dlns[J][a][i];
    }
}

/* The in-plane part of R Sg R^T (Sx 11, 12, 21, 22; the rest 0), Sg the
 * stress s (11, 22, 33, 12 as pf_xsym_ij, 23 = 31 = 0) in the basis R1 of
 * pf_xblock_kinematics_plane, a rotation about e3: pf_mat3_rotate's sums
 * less their products of two zeros (R13, R23, Sg31, Sg32 and so T13, T23
 * of T = R Sg), bit for bit, as each sum starts from +0 and so is never -0,
 * and adding a zero of either sign leaves it as it is. */
ELEMENT_STEP void rotate_plane(const double R[9], const double s[4], double Sx[9])
{
    double t00 = 0.0 + R[0] * s[0] + R[1] * s[3], t01 = 0.0 + R[0] * s[3] + R[1] * s[1];
    double t10 = 0.0 + R[3] * s[0] + R[4] * s[3], t11 = 0.0 + R[3] * s[3] + R[4] * s[1];
    memset(Sx, 0, 9 * sizeof(double));
    Sx[0] = 0.0 + t00 * R[0] + t01 * R[1], Sx[1] = 0.0 + t00 * R[3] + t01 * R[4];
    Sx[3] = 0.0 + t10 * R[0] + t11 * R[1], Sx[4] = 0.0 + t10 * R[3] + t11 * R[4];
}

ELEMENT_STEP int unstage_nen(pf_form_membrane *mb, pf_xblock *w, int nb, int i, int e,
                            const double *v, double dt, int nen, int lanes, char *err,
                            size_t errlen)
{
    const pf_form_section *sec = &mb->sec[e];
    const pf_form_matl *ml = &mb->matl[sec->mat];
    double *F1 = w->F1 + 9 * i, U1[9], R1[9], s1[4], de[4];
    PF_UNROLL(4)
    for (int j = 0; j < 4; j++) {
        s1[j] = w->stress1[i + j * nb], de[j] = w->strain[i + j * nb];
        if (!isfinite(s1[j])) {
            snprintf(err, errlen, "element %d: the VUMAT returned a non-finite stressNew(%d)",
                     mb->mesh->elem_id[e], j + 1);
            return -1;
        }
    }
    double *F0 = mb->F + 9 * e;
    if (pf_xblock_thickness(F0[8], de[2], &F1[8])) {
        snprintf(err, errlen, "element %d: the VUMAT returned thickness strain increment %g "
                 "in strainInc(k,3)", mb->mesh->elem_id[e], de[2]);
        return -1;
    }
    staged_rotation(w, nb, i, lanes, R1, U1);
    U1[8] = F1[8];
    /* stage's gradients and warp measure, of the same positions and F1's plane */
    const double (*g)[2] = (const double (*)[2])(mb->grad + 8 * e), *sw = mb->sw + 2 * e;
    double J0 = (F0[0] * F0[4] - F0[1] * F0[3]) * F0[8];
    double J1 = (F1[0] * F1[4] - F1[1] * F1[3]) * F1[8];
    double v0 = mb->area0[e] * sec->thickness, vmid = 0.5 * (J0 + J1) * v0, ws = 0.0;
    PF_UNROLL(4)
    for (int j = 0; j < 4; j++)
        ws += (j == 3 ? 2.0 : 1.0) * 0.5 * (mb->s[4 * e + j] + s1[j]) * de[j];
    mb->wse[e] += ws * vmid;
    /* Linear bulk viscosity on the in-plane volume rate, with the scaled
     * density and its wave speed (so its damping ratio stays b1). */
    double rho = ml->mat->density * mb->mscale[e], cd = sqrt(ml->modulus / rho);
    double trd = de[0] + de[1];
    double sbv = dt > 0.0 ? mb->bulk_b1 * rho * cd * mb->lchar[e] * trd / dt : 0.0;
    mb->wvd[e] += sbv * trd * vmid;
    mb->dte[e] = pf_form_viscous_dt(mb->lchar[e] / cd, ml->vtime);
    memcpy(F0, F1, 9 * sizeof(double));
    memcpy(mb->U + 9 * e, U1, 9 * sizeof(double));
    double *R = mb->R + 4 * e;   /* in plane: polar_plane's */
    R[0] = R1[0], R[1] = R1[1], R[2] = R1[3], R[3] = R1[4];
    memcpy(mb->s + 4 * e, s1, sizeof s1);
    const int nsv = ml->mat->nstatev;
    const double *state1 = w->state1 + i;   /* locals: the stores alias neither */
    double *sv = mb->sv + (size_t)e * mb->nsv;
    PF_UNROLL(2)
    for (int j = 0; j < nsv; j++)
        sv[j] = state1[j * nb];
    mb->eint[e] = w->eint1[i], mb->einel[e] = w->einel1[i];
    double Sx[9];
    rotate_plane(R1, s1, Sx);
    double fh[4][3] = {{0.0}};
    int enh = nen == 4 && sec->hg.enhanced, warped = sw[0] != 1.0 || sw[1] != 1.0;
    if (nen == 4)
        hourglass(mb, e, v, dt);
    if (enh)
        hourglass_enhanced(mb, e, fh);
    if (warped) {
        double dlns[2][4][3];
        pf_form_warp_gradient(&mb->geom[e], mb->hg + 4 * e, mb->dn + 8 * e, mb->kap + 2 * e,
                              dlns);
        warp_forces(F1, Sx, sbv, J1 * v0, (const double (*)[4][3])dlns, fh);
    }
    forces(mb, e, Sx, sbv, J1 * v0, g, nen, enh || warped ? (const double (*)[3])fh : NULL);
    return 0;
}

static int unstage(pf_form_membrane *mb, pf_xblock *w, int nb, int i, int e, const double *v,
                   double dt, int lanes, char *err, size_t errlen)
{
    if (mb->mesh->conn[4 * e + 3] < 0)
        return unstage_nen(mb, w, nb, i, e, v, dt, 3, lanes, err, errlen);
    return unstage_nen(mb, w, nb, i, e, v, dt, 4, lanes, err, errlen);
}

int pf_form_membrane_block(pf_form_membrane *mb, int b, pf_xblock *w, const double *x,
                           const double *v, double t, double dt, char *err, size_t errlen)
{
    int n = mb->blk_n[b], first = mb->blk_first[b];
    const pf_form_matl *ml = &mb->matl[mb->blk_mat[b]];
    pf_xblock_shape(w, n);
    int lanes = stage_lanes(mb, w, n, mb->order + first, x, err, errlen) == 0;
    for (int i = 0; !lanes && i < n; i++)
        if (stage(mb, w, n, i, mb->order[first + i], x, err, errlen))
            return -1;
    if (pf_xblock_call(w, ml->vumat, n, 1, ml->mat->nstatev, ml->mat->props, ml->mat->nprops,
                       t, dt, ml->name)) {
        snprintf(err, errlen, "elements %d..%d (material %s) at t = %g: %s",
                 mb->mesh->elem_id[mb->order[first]], mb->mesh->elem_id[mb->order[first + n - 1]],
                 ml->mat->name, t, pf_abqerr_message());
        return -1;
    }
    double dmin = INFINITY;
    int emin = -1;
    for (int i = 0; i < n; i++) {
        int e = mb->order[first + i];   /* increasing within a block */
        if (unstage(mb, w, n, i, e, v, dt, lanes, err, errlen))
            return -1;
        if (mb->dte[e] < dmin)
            dmin = mb->dte[e], emin = e;
    }
    mb->blk_dte[b] = dmin, mb->blk_dte_e[b] = emin;
    return 0;
}

double pf_form_membrane_stable(const pf_form_membrane *mb, int *elem)
{
    double d = INFINITY;
    for (int b = 0; b < mb->nblocks; b++) {
        /* blocks are by material, not in element order: of equal minima the
         * lowest element's, as the loop over the elements keeps the first */
        double db = mb->blk_dte[b];
        int eb = mb->blk_dte_e[b];
        if (db < d || (db == d && eb >= 0 && eb < *elem))
            d = db, *elem = eb;
    }
    return d;
}

double pf_form_membrane_hg_energy(const pf_form_membrane *mb, int e)
{
    const double *Q = mb->Q + 3 * e;
    if (mb->sec[e].hg.viscous)
        return mb->whg[e];
    if (mb->sec[e].hg.enhanced)
        return mb->wenh[e] + (mb->khg[e] > 0.0 ? 0.5 * Q[2] * Q[2] / HG_NORMAL / mb->khg[e]
                                               : 0.0);
    return mb->khg[e] > 0.0
               ? 0.5 * (Q[0] * Q[0] + Q[1] * Q[1] + Q[2] * Q[2] / HG_NORMAL) / mb->khg[e]
               : 0.0;
}

void pf_form_membrane_output(const pf_form_membrane *mb, int e, double S[6], double LE[6],
                             double *shear, double *thickness)
{
    const double *U = mb->U + 9 * e, *fr = mb->frame + 9 * e, *r = mb->R + 4 * e;
    double Sg[9], Sl[9], lnU[9], lnV[9], Q[9], R[9];
    pf_mat3_identity(R);
    R[0] = r[0], R[1] = r[1], R[3] = r[2], R[4] = r[3];
    for (int j = 0; j < 6; j++)
        Sg[PF_IDX(pf_xsym_ij[j][0], pf_xsym_ij[j][1])] =
            Sg[PF_IDX(pf_xsym_ij[j][1], pf_xsym_ij[j][0])] = j < 4 ? mb->s[4 * e + j] : 0.0;
    pf_mat3_rotate(R, Sg, Sl);
    pf_mat3_sym_log(U, lnU);
    pf_mat3_rotate(R, lnU, lnV);
    /* current basis -> global: columns of Q are e1, e2, n */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            Q[3 * i + j] = fr[3 * j + i];
    double Sx[9], Lx[9];
    pf_mat3_rotate(Q, Sl, Sx);
    pf_mat3_rotate(Q, lnV, Lx);
    for (int j = 0; j < 6; j++) {
        S[j] = Sx[PF_IDX(pf_xsym_ij[j][0], pf_xsym_ij[j][1])];
        LE[j] = Lx[PF_IDX(pf_xsym_ij[j][0], pf_xsym_ij[j][1])];
    }
    /* U a1 . U a2 with a1, a2 the section's axes 1, 2 */
    double c12 = U[0] * U[1] + U[3] * U[4];
    double l1 = sqrt(U[0] * U[0] + U[3] * U[3]), l2 = sqrt(U[1] * U[1] + U[4] * U[4]);
    *shear = asin(fmax(-1.0, fmin(1.0, c12 / (l1 * l2))));
    *thickness = mb->sec[e].thickness * U[8];
}

void pf_form_membrane_init_dt(pf_form_membrane *mb)
{
    for (int e = 0; e < mb->nelem; e++) {
        const pf_form_matl *ml = &mb->matl[mb->sec[e].mat];
        double g[4][2] = {{0, 0}, {0, 0}, {0, 0}, {0, 0}};
        int nen = pf_form_mesh_nen(mb->mesh, e);
        for (int a = 0; a < nen; a++)
            g[a][0] = mb->dn[8 * e + 2 * a], g[a][1] = mb->dn[8 * e + 2 * a + 1];
        mb->lchar[e] = char_length(g, nen);
        mb->dte[e] = pf_form_viscous_dt(
            mb->lchar[e] / sqrt(ml->modulus / (ml->mat->density * mb->mscale[e])), ml->vtime);
    }
}
