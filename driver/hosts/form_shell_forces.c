#include "driver/hosts/form_shell_forces.h"

#include "driver/hosts/form_shell_kin.h"

#define HG_R 0.1            /* hourglass coefficient (LS-DYNA's default QM) */
#define DRILL_R 1.0         /* drilling penalty k_d = DRILL_R D A S */

void pf_form_shell_stiffness(const pf_form_shsec *sec, const double B[8], const double gam[4],
                             double A, double k[4], double *S, double *G)
{
    double s = 0.0, g = 0.0, t = sec->thickness;
    for (int a = 0; a < 4; a++)
        s += B[a] * B[a] + B[4 + a] * B[4 + a], g += gam[a] * gam[a];
    k[0] = HG_R * 0.5 * (sec->kts[0] + sec->kts[1]) * t * t * s / 12.0;
    k[1] = HG_R * sec->bend * A * s / 16.0;
    k[2] = HG_R * sec->memb * A * s / 8.0;
    k[3] = DRILL_R * sec->bend * A * s;
    *S = s, *G = g;
}

/* Q += K dg and its work (trapezoidal over the increment). */
static void shear(pf_form_shell *sh, int e, const pf_form_shsec *sec, const double *kin)
{
    const double A = kin[PF_SHK_A], *dg = kin + PF_SHK_DG;
    double *Q = sh->Q + 2 * e, Q0[2] = {Q[0], Q[1]};
    Q[0] += sec->kts[0] * dg[0] + sec->kts[2] * dg[1];
    Q[1] += sec->kts[2] * dg[0] + sec->kts[1] * dg[1];
    sh->wq[e] += 0.5 * A * ((Q0[0] + Q[0]) * dg[0] + (Q0[1] + Q[1]) * dg[1]);
}

/* H += k q dt, then the corners' drilling moments Dr += k_d (w^3a - W) dt,
 * both works into wh; returns the sum of Dr, whose reaction on the
 * in-plane velocities goes through the spin W. */
static double hourglass_drill(pf_form_shell *sh, int e, const double *kin, const double k[4],
                              double dt)
{
    const double kq[5] = {k[0], k[1], k[1], k[2], k[2]}, *q = kin + PF_SHK_Q;
    double *H = sh->H + 5 * e, *Dr = sh->Dr + 4 * e, dsum = 0.0;
    for (int j = 0; j < 5; j++) {
        double h0 = H[j];
        H[j] += kq[j] * q[j] * dt;
        sh->wh[e] += 0.5 * (h0 + H[j]) * q[j] * dt;
    }
    for (int a = 0; a < 4; a++) {
        double d0 = Dr[a], ps = kin[PF_SHK_PS + a];
        Dr[a] += k[3] * ps * dt;
        sh->wh[e] += 0.5 * (d0 + Dr[a]) * ps * dt;
        dsum += Dr[a];
    }
    return dsum;
}

void pf_form_shell_forces(pf_form_shell *sh, int e, const double k[4], double dt)
{
    const double *kin = pf_form_shell_kin(sh, e), *f = kin + PF_SHK_F, *B = kin + PF_SHK_B;
    const double *gam = kin + PF_SHK_G, A = kin[PF_SHK_A];
    shear(sh, e, &sh->def->secs[sh->def->sec[e]], kin);
    const double dsum = hourglass_drill(sh, e, kin, k, dt);
    const double *N = sh->N + 3 * e, *M = sh->M + 3 * e, *Q = sh->Q + 2 * e, *H = sh->H + 5 * e;
    const double *Dr = sh->Dr + 4 * e;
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
