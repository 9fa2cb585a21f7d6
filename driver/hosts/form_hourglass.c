#include "driver/hosts/form_hourglass.h"

#include "core/tensor.h"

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
