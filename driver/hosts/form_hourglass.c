#include "driver/hosts/form_hourglass.h"

#include "core/tensor.h"

#include <math.h>
#include <string.h>

int pf_form_hg_uniaxial(const double C[2][2], double ebar[2])
{
    if (!(C[0][0] > 0.0) || !(C[1][1] > 0.0))
        return -1;
    ebar[0] = C[0][0] - C[0][1] * C[1][0] / C[1][1];
    ebar[1] = C[1][1] - C[0][1] * C[1][0] / C[0][0];
    return ebar[0] > 0.0 && ebar[1] > 0.0 ? 0 : -1;
}

void pf_form_hg_enhanced_k(const double dn[8], double h0, double area0, const double ebar[2],
                           double s, double k[2])
{
    for (int J = 0; J < 2; J++) {
        double sum = 0.0;
        for (int a = 0; a < 4; a++)
            sum += dn[2 * a + J] * dn[2 * a + J];
        k[J] = 4.0 / 3.0 * s * ebar[J] * h0 * area0 * sum;
    }
}

void pf_form_hg_axes(const double dn[8], double cs[2], double dnr[8])
{
    /* the reference xi direction dX/dxi: (j_eta,2, -j_eta,1) / det j, with
     * j_eta,J = sum_a eta_a dN_a/dX_J (sum_a xi_a eta_a = 0, sum eta_a^2 = 4) */
    static const double sy[4] = {-1, -1, 1, 1};
    double je[2] = {0.0, 0.0};
    for (int a = 0; a < 4; a++)
        je[0] += sy[a] * dn[2 * a], je[1] += sy[a] * dn[2 * a + 1];
    double l = sqrt(je[0] * je[0] + je[1] * je[1]), c = je[1] / l, s = -je[0] / l;
    /* quarter turns to the element axis nearest the section's axis 1 */
    for (int k = 0; k < 3 && !(c >= fabs(s)); k++) {
        double t = c;
        c = s, s = -t;
    }
    if (fabs(s) < PF_FORM_HG_ALIGNED) {     /* along the section's axes: them, exactly */
        cs[0] = 1.0, cs[1] = 0.0;
        memcpy(dnr, dn, 8 * sizeof(double));
        return;
    }
    cs[0] = c, cs[1] = s;
    for (int a = 0; a < 4; a++) {
        dnr[2 * a] = c * dn[2 * a] + s * dn[2 * a + 1];
        dnr[2 * a + 1] = -s * dn[2 * a] + c * dn[2 * a + 1];
    }
}

int pf_form_hg_axis_moduli(const double C[2][2], double G, const double ebar[2],
                           const double cs[2], double eax[2])
{
    if (cs[1] == 0.0) {
        eax[0] = ebar[0], eax[1] = ebar[1];
        return ebar[0] > 0.0 && ebar[1] > 0.0 ? 0 : -1;
    }
    /* S = C^-1 (engineering shear: S_66 = 1 / G); a law's C may be unsymmetric
     * to rounding, its mean S_12 taken */
    double det = C[0][0] * C[1][1] - C[0][1] * C[1][0];
    double s11 = C[1][1] / det, s22 = C[0][0] / det, s12 = -0.5 * (C[0][1] + C[1][0]) / det;
    double s66 = 1.0 / G, c = cs[0], s = cs[1];
    for (int K = 0; K < 2; K++) {
        /* the axis K's direction (l, m) in the section's axes */
        double l = K == 0 ? c : -s, m = K == 0 ? s : c;
        double sk = l * l * l * l * s11 + m * m * m * m * s22 + l * l * m * m * (2.0 * s12 + s66);
        eax[K] = 1.0 / sk;
    }
    return eax[0] > 0.0 && eax[1] > 0.0 && isfinite(eax[0]) && isfinite(eax[1]) ? 0 : -1;
}

double pf_form_hg_enhanced_fibres(const double G[2][3], const double q[3], const double gamma[4],
                                  const double dn[8], const double k[2], double f[4][3])
{
    /* c_J = G_J . q, G_J = F a_J the current fibre J */
    double Kc[2], W = 0.0;
    PF_UNROLL(2)
    for (int J = 0; J < 2; J++) {
        double c = G[J][0] * q[0] + G[J][1] * q[1] + G[J][2] * q[2];
        Kc[J] = k[J] * c, W += 0.5 * Kc[J] * c;
    }
    /* sum_J Kc_J G_J and q in locals, worked out once: f may alias the
     * inputs as far as the compiler knows, which would reload them for
     * every component (the same operations on the same values) */
    double KG[3], ql[3] = {q[0], q[1], q[2]};
    PF_UNROLL(3)
    for (int i = 0; i < 3; i++)
        KG[i] = Kc[0] * G[0][i] + Kc[1] * G[1][i];
    PF_UNROLL(4)
    for (int a = 0; a < 4; a++) {
        double s = dn[2 * a] * Kc[0] + dn[2 * a + 1] * Kc[1], ga = gamma[a];
        PF_UNROLL(3)
        for (int i = 0; i < 3; i++)
            f[a][i] = s * ql[i] + ga * KG[i];
    }
    return W;
}

double pf_form_hg_enhanced_turned(const double G[2][3], const double cs[2], const double q[3],
                                  const double gamma[4], const double dnr[8], const double k[2],
                                  double f[4][3])
{
    if (cs[1] == 0.0)
        return pf_form_hg_enhanced_fibres(G, q, gamma, dnr, k, f);
    double c = cs[0], s = cs[1], Gr[2][3];
    for (int i = 0; i < 3; i++) {
        Gr[0][i] = c * G[0][i] + s * G[1][i];
        Gr[1][i] = -s * G[0][i] + c * G[1][i];
    }
    return pf_form_hg_enhanced_fibres((const double (*)[3])Gr, q, gamma, dnr, k, f);
}

double pf_form_hg_enhanced_force(const double x[4][3], const double gamma[4],
                                 const double dn[8], const double k[2], double f[4][3])
{
    double q[3] = {0.0, 0.0, 0.0}, G[2][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
    for (int a = 0; a < 4; a++)
        for (int i = 0; i < 3; i++) {
            q[i] += x[a][i] * gamma[a];
            G[0][i] += x[a][i] * dn[2 * a];
            G[1][i] += x[a][i] * dn[2 * a + 1];
        }
    return pf_form_hg_enhanced_fibres((const double (*)[3])G, q, gamma, dn, k, f);
}
