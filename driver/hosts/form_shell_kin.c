#include "driver/hosts/form_shell_kin.h"

#include "core/tensor.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The least angle between a shell orientation's 1 axis and the element
 * normal: Abaqus' own limit for its default axis (global x within 0.1 deg
 * of the normal is replaced).  Closer, the projected fibre direction turns
 * with the rounding of the normal (by about its error over the angle). */
#define ORIENT_MIN (0.1 * M_PI / 180.0)

/* The hourglass mode's nodal values h_a (h = xi eta). */
static const double HV[4] = {1.0, -1.0, 1.0, -1.0};

static double unit3(double *a)
{
    double n = pf_vec3_norm(a);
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
    pf_vec3_cross(d1, d2, n);
    return unit3(n);
}

double pf_form_shell_plane(const double *xa, const double *f, double c[3], double B[8],
                           double gam[4])
{
    double p[4], q[4];
    for (int i = 0; i < 3; i++)
        c[i] = 0.25 * (xa[i] + xa[3 + i] + xa[6 + i] + xa[9 + i]);
    for (int a = 0; a < 4; a++) {
        double d[3] = {xa[3 * a] - c[0], xa[3 * a + 1] - c[1], xa[3 * a + 2] - c[2]};
        p[a] = pf_vec3_dot(f, d), q[a] = pf_vec3_dot(f + 3, d);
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
    double c = pf_vec3_dot(N, n), ax[3];
    if (!(1.0 + c > 1e-6))
        return -1;
    pf_vec3_cross(N, n, ax);
    for (int k = 0; k < 2; k++) {
        const double *v = E + 3 * k;
        double axv[3], s = pf_vec3_dot(ax, v) / (1.0 + c);
        pf_vec3_cross(ax, v, axv);
        for (int i = 0; i < 3; i++)
            f[3 * k + i] = c * v[i] + axv[i] + ax[i] * s;
    }
    memcpy(f + 6, n, 3 * sizeof(double));
    return 0;
}

void pf_form_shell_corners(const pf_form_shell *sh, int e, const double *x, double xa[12])
{
    for (int a = 0; a < 4; a++)
        memcpy(xa + 3 * a, x + 3 * sh->def->conn[4 * e + a], 3 * sizeof(double));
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

/* The in-plane F = [f_i . G_J] in the basis rows f1, f2. */
static void inplane_F(const double *f, const double G[6], double F[4])
{
    for (int i = 0; i < 2; i++)
        for (int J = 0; J < 2; J++)
            F[2 * i + J] = pf_vec3_dot(f + 3 * i, G + 3 * J);
}

/* Turns the rows f1, f2 of f about n by the rotation R of the in-plane
 * F = [f_i . G_J] = R U (tan theta = (F21 - F12) / (F11 + F22)): the basis
 * then spins with the material, so the forces and moments kept in it are
 * objective (an in-plane spin, which the smallest-rotation basis alone
 * does not follow, leaves them unchanged) and F in it is U. */
static int corotate(double *f, const double G[6])
{
    double F[4];
    inplane_F(f, G, F);
    double th = atan2(F[2] - F[1], F[0] + F[3]), c = cos(th), s = sin(th);
    if (!(F[0] + F[3] > 0.0))
        return -1;
    for (int i = 0; i < 3; i++) {
        double a = f[i], b = f[3 + i];
        f[i] = c * a + s * b, f[3 + i] = -s * a + c * b;
    }
    return 0;
}

/* The angle (rad, 0 .. pi/2) between a given orientation's 1 axis and the
 * unit normal N; pi/2 without one (the default axis is chosen off it). */
static double off_normal(const pf_form_orient *o, const double N[3])
{
    double l = pf_vec3_norm(o->a);
    if (!o->given || !(l > 0.0))
        return o->given ? 0.0 : 0.5 * M_PI;
    return acos(fmin(1.0, fabs(pf_vec3_dot(o->a, N)) / l));
}

int pf_form_shell_reference(pf_form_shell *sh, int e, char *err, size_t errlen)
{
    double xa[12], *E = sh->X0 + 9 * e, c[3], B[8], gam[4];
    pf_form_shell_corners(sh, e, sh->mesh->X, xa);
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
    double A = pf_form_shell_plane(xa, E, c, B, gam);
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

/* The corners' velocities v^ and angular velocities w^ in the basis kin's
 * f, summed with B and gamma: L (the in-plane velocity gradient), r (the
 * curvature rates k11, k22, k12 and the shear rates g13, g23) and q (the
 * hourglass mode rates); form_shell.h has the formulas. */
static void corner_rates(const pf_form_shell *sh, int e, const double *v, const double *kin,
                         double L[4], double r[5], double q[5])
{
    const double *f = kin + PF_SHK_F, *B = kin + PF_SHK_B, *gam = kin + PF_SHK_G;
    for (int j = 0; j < 5; j++)
        r[j] = q[j] = 0.0;
    L[0] = L[1] = L[2] = L[3] = 0.0;
    for (int a = 0; a < 4; a++) {
        const int k = sh->def->conn[4 * e + a];
        double vh[3], wh[3];
        for (int i = 0; i < 3; i++) {
            vh[i] = pf_vec3_dot(f + 3 * i, v + 3 * k);
            wh[i] = pf_vec3_dot(f + 3 * i, sh->w + 3 * k);
        }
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
}

int pf_form_shell_kinematics(pf_form_shell *sh, int e, const double *x, const double *v,
                             double dt, double c[3], double de[4], double dk[3], char *err,
                             size_t errlen)
{
    double xa[12], n[3], G[6], *kin = pf_form_shell_kin(sh, e), *f = kin + PF_SHK_F;
    pf_form_shell_corners(sh, e, x, xa);
    tangents(xa, sh->dn + 8 * e, G);
    double *A = kin + PF_SHK_A;
    if (!(normal_of(xa, n) > 0.0) || carry_basis(sh->X0 + 9 * e, n, f) || corotate(f, G) ||
        !((*A = pf_form_shell_plane(xa, f, c, kin + PF_SHK_B, kin + PF_SHK_G)) > 0.0)) {
        snprintf(err, errlen, "shell element %d: degenerate, inverted or turned over",
                 sh->def->id[e]);
        return -1;
    }
    double L[4], r[5];
    corner_rates(sh, e, v, kin, L, r, kin + PF_SHK_Q);
    de[0] = L[0] * dt, de[1] = L[3] * dt, de[2] = 0.0, de[3] = 0.5 * (L[1] + L[2]) * dt;
    for (int a = 0; a < 4; a++)
        kin[PF_SHK_PS + a] = pf_vec3_dot(n, sh->w + 3 * sh->def->conn[4 * e + a]) -
                             0.5 * (L[2] - L[1]);
    for (int j = 0; j < 3; j++)
        dk[j] = r[j] * dt;
    kin[PF_SHK_DG] = r[3] * dt, kin[PF_SHK_DG + 1] = r[4] * dt;
    inplane_F(f, G, kin + PF_SHK_FN);
    return 0;
}
