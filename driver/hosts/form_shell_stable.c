#include "driver/hosts/form_shell_stable.h"

#include "driver/hosts/form_shell_forces.h"
#include "driver/hosts/form_shell_kin.h"

#include <math.h>

/* The transverse shear stiffness's largest row sum. */
static double kmax(const pf_form_shsec *s)
{
    return fmax(s->kts[0], s->kts[1]) + fabs(s->kts[2]);
}

void pf_form_shell_bounds(pf_form_shell *sh, int e, const double B[8], const double gam[4],
                          double A, double k[4])
{
    const pf_form_shsec *sec = &sh->def->secs[sh->def->sec[e]];
    double S, G, K = kmax(sec);
    pf_form_shell_stiffness(sec, B, gam, A, k, &S, &G);
    const double *tn = sh->tan + 2 * e;
    double mem = sh->carried ? fmax(0.0, tn[1] - sec->mrow) : tn[1];
    sh->kt[e] = A * K * S + k[0] * G + 2.0 * A * mem * S + k[2] * G + k[3] * S;
    sh->kr[e] = 2.5 * A * tn[0] * S + 2.0 * k[1] * G + 0.5 * A * K + k[3];
}

void pf_form_shell_bound_all(pf_form_shell *sh)
{
    for (int e = 0; e < sh->nel; e++) {
        double c[3], B[8], gam[4], k[4], xa[12];
        pf_form_shell_corners(sh, e, sh->mesh->X, xa);
        double A = pf_form_shell_plane(xa, sh->X0 + 9 * e, c, B, gam);
        pf_form_shell_bounds(sh, e, B, gam, A, k);
    }
}

void pf_form_shell_set_carried(pf_form_shell *sh)
{
    sh->carried = 1;
    pf_form_shell_bound_all(sh);
}

/* The rotary inertia: I = max(m t^2 / 12, k d_m^2), k the sum of the
 * node's shells' kr in element order (the order of its corners' slots ne):
 * the sum a loop over the elements adding into the nodes makes. */
void pf_form_shell_inertia(pf_form_shell *sh, const double *m, double d_m, int k0, int k1)
{
    double dm2 = isfinite(d_m) ? d_m * d_m : 0.0;
    for (int k = k0; k < k1; k++) {
        double s = 0.0;
        for (int j = sh->ne_start[k]; j < sh->ne_start[k + 1]; j++)
            s += sh->kr[sh->ne[j] / 24];
        sh->I[k] = sh->on[k] ? fmax(m[k] * sh->tn[k] * sh->tn[k] / 12.0, s * dm2) : s;
    }
}

/* Why the largest lam and one square root: 2 / sqrt(lam), each operation
 * correctly rounded and monotone, is the least increment of the elements
 * at the largest lam to the bit, without a root and a division for each.
 * The least masses and inertias compare by < (the masses and inertias are
 * > 0 and finite: the comparison is fmin's, without the call). */
double pf_form_shell_lam(const pf_form_shell *sh, const double *m, int e0, int e1)
{
    const int *conn = sh->def->conn;
    double lmax = 0.0;
    for (int e = e0; e < e1; e++) {
        const int *c = conn + 4 * e;
        double mmin = m[c[0]], imin = sh->I[c[0]];
        for (int a = 1; a < 4; a++) {
            double ma = m[c[a]], ia = sh->I[c[a]];
            mmin = ma < mmin ? ma : mmin, imin = ia < imin ? ia : imin;
        }
        double lam = sh->kt[e] / mmin + sh->kr[e] / imin;
        lmax = lam > lmax ? lam : lmax;
    }
    return lmax;
}

double pf_form_shell_stable(double lmax, double d_m)
{
    double ds = lmax > 0.0 ? 2.0 / sqrt(lmax) : INFINITY;
    if (!isfinite(d_m))
        return ds;
    return isfinite(ds) ? 1.0 / sqrt(1.0 / (d_m * d_m) + 1.0 / (ds * ds)) : d_m;
}
