#include "driver/hosts/form_warp.h"

#include "core/tensor.h"

#include <math.h>
#include <string.h>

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

/* d ln s_J / d x_a from d qn / d x_a = gamma_a n + (dN_a1 G2 x qt + dN_a2 qt x G1) / l
 * (qt = q - qn n, l = |G1 x G2|) and d |G_J|^2 / d x_a = 2 dN_aJ G_J. */
void pf_form_warp_gradient(const pf_form_warp_geom *g, const double gamma[4], const double dn[8],
                           const double kap[2], double (*dlns)[4][3])
{
    if (g->qn == 0.0) {
        memset(dlns, 0, 2 * sizeof *dlns);
        return;
    }
    const double *n = g->n, qn = g->qn;
    double qt[3], a2[3], a1[3], dqn[4][3];
    for (int i = 0; i < 3; i++)
        qt[i] = g->q[i] - qn * n[i];
    cross(g->G[1], qt, a2);
    cross(qt, g->G[0], a1);
    for (int a = 0; a < 4; a++)     /* the same for both J */
        for (int i = 0; i < 3; i++)
            dqn[a][i] = gamma[a] * n[i] + (dn[2 * a] * a2[i] + dn[2 * a + 1] * a1[i]) / g->l;
    for (int J = 0; J < 2; J++) {
        double C = g->C[J], den = C * (C + g->w[J]), kq = kap[J] * qn;
        for (int a = 0; a < 4; a++)
            for (int i = 0; i < 3; i++)
                dlns[J][a][i] = (kq * dqn[a][i] * C - g->w[J] * g->G[J][i] * dn[2 * a + J]) / den;
    }
}

void pf_form_warp_kappa(const double dn[8], double kap[2])
{
    for (int J = 0; J < 2; J++) {
        double S = 0.0, P = 0.0;    /* P: the diagonals' share, h = (1, -1, 1, -1) */
        for (int a = 0; a < 4; a++) {
            double d2 = dn[2 * a + J] * dn[2 * a + J];
            S += d2, P += a % 2 ? -d2 : d2;
        }
        kap[J] = 4.0 * (S * S - P * P) / S;
    }
}

double pf_form_warp_measure(const double xe[4][3], const double gamma[4], const double dn[8],
                            const double kap[2], double s[2], pf_form_warp_geom *g)
{
    /* The sums in locals (stores to g would make the compiler reload them),
     * stored once.  Node 0's terms are (x_0 - x_0) dN = +-0, and +0 + +-0 is
     * +0: the sums start at node 1, the same bits for finite positions (the
     * caller's, current_F's, are: it fails on any other). */
    double G[2][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}}, q[3] = {0.0, 0.0, 0.0}, n[3];
    PF_UNROLL(3)
    for (int a = 1; a < 4; a++)     /* positions relative to node 0: no cancellation */
        PF_UNROLL(3)
        for (int i = 0; i < 3; i++) {
            double xa = xe[a][i] - xe[0][i];
            G[0][i] += xa * dn[2 * a], G[1][i] += xa * dn[2 * a + 1], q[i] += xa * gamma[a];
        }
    memcpy(g->G, G, sizeof G);
    memcpy(g->q, q, sizeof q);
    cross(G[0], G[1], n);
    double l = sqrt(dot(n, n));
    s[0] = s[1] = 1.0;
    g->l = l, g->qn = 0.0;
    if (!(l > 0.0)) {
        memcpy(g->n, n, sizeof n);
        return 0.0;
    }
    PF_UNROLL(3)
    for (int i = 0; i < 3; i++)
        n[i] /= l;
    memcpy(g->n, n, sizeof n);
    double qn = dot(q, n);
    g->qn = qn;
    if (qn == 0.0)
        return 0.0;
    PF_UNROLL(2)
    for (int J = 0; J < 2; J++) {
        double w = kap[J] * qn * qn, C = dot(G[J], G[J]);
        g->w[J] = w, g->C[J] = C;
        s[J] = sqrt(1.0 + w / C);
    }
    return qn;
}

double pf_form_warp(const double *x, const int c[4], const double gamma[4], const double dn[8],
                    double s[2], double (*dlns)[4][3])
{
    double kap[2], xe[4][3];
    pf_form_warp_geom g;
    for (int a = 0; a < 4; a++)
        for (int i = 0; i < 3; i++)
            xe[a][i] = x[3 * c[a] + i];
    pf_form_warp_kappa(dn, kap);
    double qn = pf_form_warp_measure((const double (*)[3])xe, gamma, dn, kap, s, &g);
    if (dlns)
        pf_form_warp_gradient(&g, gamma, dn, kap, dlns);
    return qn;
}
