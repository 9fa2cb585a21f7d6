/* PF_BEND_MAXWELL: generalized Maxwell bending (Doerr et al. 2017, section 2.5.1): a
 * spring E0 in parallel with up to four Maxwell branches (E_i, eta_i) in the
 * fibre frame.  Branch i, section level, component c (bend.h for w_c, s):
 *   dy_c/dt = w_c K_i (kdot_c - y_c / (w_c K_i tau_i)),   K_i = E_i s,
 *   tau_i = eta_i / E_i,   eta_i = A_i sinh(m_i sigma_i)^(n_i)   (Eq. 31),
 *   sigma_i = (6 / t^2) |y|,  |y|^2 = y_11^2 + y_22^2 + 2 y_12^2   (Eq. 32):
 * the frame-component norm of the branch moment, as the outer-fibre stress
 * 6 M / t^2 of a linear stress profile.  n_i = 0 is the linear dashpot
 * eta_i = A_i.
 *
 * Update (pf_bend_branch_step), for the constant rate dk/h of the increment:
 *   y(n+1) = exp(-h/tau) y(n) + rho(h/tau) w K dk,  rho(z) = (1 - exp(-z)) / z,
 * the exact solution when tau is constant: exact for linear branches under a
 * piecewise-linear curvature path, unconditionally stable and free of
 * oscillation however stiff the branch (exp(-h/tau) in (0, 1]).  For the sinh
 * law tau is evaluated at the mid-increment invariant sigma* = sigma((y(n) +
 * y(n+1))/2): a symmetric (exponential mid-point) rule, second order; sigma*
 * solves the scalar equation R(sigma) = sigma - (6/t^2)|y_mid(sigma)| = 0 by
 * Newton with its exact derivative, safeguarded by bisection on the bracket
 * [0, (6/t^2)(|y(n)| + |w K dk|/2)] where R changes sign, so it always
 * converges.  The tangent is the implicit derivative of that update.
 *
 * sigma -> 0: the update needs only exp(-h/tau) and rho(h/tau), which stay in
 * [0, 1] for tau in [0, inf]: tau -> inf (n_i < 0) gives the elastic limit,
 * tau -> 0 (0 < n_i < 1) the fully relaxed one, with no division by sigma or
 * eta.  tau is computed as exp(log(A/E) + n log sinh(m sigma)), log sinh in
 * a form that does not overflow.  n_i >= 1 is rejected: then s / eta_i(s)
 * does not vanish at s = 0 (it tends to 1/(A m) for n = 1 and to infinity for
 * n > 1), so an unloaded branch could never take load -- a property of the
 * law, not of the integrator. */
#include "laws/bending/bend.h"

#include <math.h>
#include <stddef.h>

#define BRANCH(i)                                                                       \
    {"E_" #i, "MPa", 0.0, 1e300, 1, 0, "branch " #i " spring modulus"},                 \
    {"A_" #i, "MPa s", 0.0, 1e300, 1, 0, "branch " #i " viscosity scale A_i"},          \
    {"m_" #i, "1/MPa", 0.0, 1e300, 0, 0, "branch " #i " sinh-law stress scale m_i"},    \
    {"n_" #i, "-", -100.0, 1.0, 0, 1, "branch " #i " sinh-law exponent (0: linear)"}

static const pf_prop_spec mx_props[] = {
    PF_BEND_COMMON_PROPS,
    {"E0", "MPa", 0.0, 1e300, 0, 0, "equilibrium spring modulus along yarn 1"},
    {"nbranch", "-", 0.0, 4.0, 0, 0, "number of Maxwell branches (integer 0..4)"},
    BRANCH(1), BRANCH(2), BRANCH(3), BRANCH(4),
    PF_BEND_THERMAL_PROPS, /* after all four branches: their place does not move */
};

#define MX_FIXED (PF_BEND_NCOMMON + 2)

static const pf_sdv_spec mx_sdvs[] = {
    {"Ms11f", "N mm/mm", "spring moment M^11 (frame)"},
    {"Ms22f", "N mm/mm", "spring moment M^22 (frame)"},
    {"Ms12f", "N mm/mm", "spring twisting moment M^12 (frame)"},
    {"Mi11f", "N mm/mm", "branch i moment M_i^11 (frame); SDV 4 + 4(i-1)"},
    {"Mi22f", "N mm/mm", "branch i moment M_i^22 (frame); SDV 5 + 4(i-1)"},
    {"Mi12f", "N mm/mm", "branch i twisting moment M_i^12 (frame); SDV 6 + 4(i-1)"},
    {"sigma_i", "MPa", "branch i stress invariant (6/t^2)|M_i| at the end; SDV 7 + 4(i-1)"},
};

static pf_status mx_count(const double *props, int nprops, int *nused)
{
    pf_status st = pf_props_check(mx_props, MX_FIXED, props, nprops);
    if (st.code != PF_OK)
        return st;
    double nb = props[MX_FIXED - 1];
    if (nb != floor(nb))
        return pf_status_make(PF_ERR_PROP, MX_FIXED, nb, "nbranch must be an integer 0..4");
    *nused = MX_FIXED + 4 * (int)nb;
    return pf_status_ok();
}

static int mx_nstatev(const double *props)
{
    return 3 + 4 * (int)props[MX_FIXED - 1];
}

static pf_status mx_check(const double *props)
{
    int nb = (int)props[MX_FIXED - 1];
    for (int i = 0; i < nb; i++) {
        const double *b = props + MX_FIXED + 4 * i;
        if (b[2] == 0.0 && b[3] != 0.0)
            return pf_status_make(PF_ERR_PROP, MX_FIXED + 4 * i + 4, b[3],
                                  "n_i must be 0 (linear branch) when m_i = 0");
    }
    return pf_status_ok();
}

static double norm(const double y[3]) { return sqrt(pf_bend_dot(y, y)); }

/* log(sinh(x)) for x > 0 without overflow (-inf at x = 0). */
static double log_sinh(double x)
{
    return x < 20.0 ? log(sinh(x)) : x - 0.69314718055994530942 + log1p(-exp(-2.0 * x));
}

typedef struct {
    double E, rho, rmE, zE; /* exp(-z), (1-exp(-z))/z, rho - E, z exp(-z), z = h/tau */
} decay;

static decay decay_of(double z)
{
    decay d;
    if (!(z < 745.0)) { /* tau -> 0 (or z = inf): fully relaxed */
        d.E = 0.0, d.zE = 0.0, d.rho = isinf(z) ? 0.0 : 1.0 / z, d.rmE = d.rho;
        return d;
    }
    d.E = exp(-z);
    d.zE = z * d.E;
    d.rho = z > 0.0 ? -expm1(-z) / z : 1.0;
    d.rmE = z < 1e-2 ? z * (0.5 - z * (1.0 / 3.0 - z * (0.125 - z / 30.0))) : d.rho - d.E;
    return d;
}

/* y1(sigma) and dy1/dsigma for tau = tau(sigma) (sigma > 0 for the sinh law). */
/* y1 (and dy1/dsigma when asked) of the branch at the invariant sigma;
 * lae = log(A / E), the same at every evaluation of a step, so formed once.
 * Returns rho(sigma), the increment's modulus factor (what y1 is for y0 = 0
 * and q = 1: d.E * 0 + d.rho * 1 is d.rho to the bit). */
static double branch_eval(const pf_bend_branch *b, double h, double lae, double sigma,
                          const double y0[3], const double q[3], double y1[3], double dy1[3])
{
    double z, lam = 0.0;
    if (b->n == 0.0) {
        z = h * b->E / b->A;
    } else {
        double ms = b->m * sigma;
        double ell = lae + b->n * log_sinh(ms);
        z = h * exp(-ell);
        lam = ms > 0.0 ? b->n * b->m / tanh(ms) : INFINITY;
    }
    decay d = decay_of(z);
    for (int c = 0; c < 3; c++) {
        y1[c] = d.E * y0[c] + d.rho * q[c];
        if (dy1)
            dy1[c] = (b->n == 0.0) ? 0.0 : lam * (d.zE * y0[c] + d.rmE * q[c]);
    }
    return d.rho;
}

pf_status pf_bend_branch_step(const pf_bend_branch *b, double h, double c, const double y0[3],
                              const double kw[3], const double dk[3], double y1[3],
                              double J[9], double *sigma_mid)
{
    double q[3] = {kw[0] * dk[0], kw[1] * dk[1], kw[2] * dk[2]};
    *sigma_mid = 0.0;
    if (!(h > 0.0)) { /* no time passes: the branch spring alone */
        for (int k = 0; k < 3; k++) {
            y1[k] = y0[k] + q[k];
            J[4 * k] += kw[k];
        }
        return pf_status_ok();
    }
    double ymid[3], dy1[3];
    if (b->n == 0.0) {
        double rho = branch_eval(b, h, 0.0, 0.0, y0, q, y1, NULL);
        for (int k = 0; k < 3; k++)
            J[4 * k] += rho * kw[k];
        return pf_status_ok();
    }
    const double lae = log(b->A / b->E);
    double hi = c * (norm(y0) + 0.5 * norm(q)), lo = 0.0;
    if (!(hi > 0.0)) {
        for (int k = 0; k < 3; k++)
            y1[k] = 0.0;
        return pf_status_ok();
    }
    const double tol = 1e-15 * hi;
    for (int k = 0; k < 3; k++)
        ymid[k] = y0[k] + 0.5 * q[k];
    double sigma = fmin(c * norm(ymid), hi), R = 0.0, dR = 0.0, ny = 0.0, rho = 0.0;
    int it = 0, done = 0;
    double step = hi - lo;
    for (; it < 300 && !done; it++) {
        rho = branch_eval(b, h, lae, sigma, y0, q, y1, dy1);
        for (int k = 0; k < 3; k++)
            ymid[k] = 0.5 * (y0[k] + y1[k]);
        ny = norm(ymid);
        R = sigma - c * ny;
        dR = ny > 0.0 ? 1.0 - c * 0.5 * pf_bend_dot(ymid, dy1) / ny : 1.0;
        if (fabs(R) <= tol)
            break;
        if (R < 0.0)
            lo = sigma;
        else
            hi = sigma;
        double next = (sigma > 0.0 && isfinite(dR) && dR != 0.0) ? sigma - R / dR : lo;
        /* Where R is S-shaped, Newton from either flat end lands near the
         * other one, inside the bracket, which then shrinks by about 1 % a
         * step (seen at a flange corner at 7,400 times the characterised
         * curvature rate).  From the 20th iteration a step that does not
         * halve the one before is replaced by bisection, so the bracket
         * halves at least every other iteration; before that the iterates
         * are Newton's alone, which every ordinary increment needs. */
        if (!(next > lo && next < hi) || (it >= 20 && fabs(next - sigma) > 0.5 * step))
            next = 0.5 * (lo + hi);
        step = fabs(next - sigma);
        done = fabs(next - sigma) <= tol || hi - lo <= tol;
        sigma = next;
        if (done) {
            rho = branch_eval(b, h, lae, sigma, y0, q, y1, dy1);
            for (int k = 0; k < 3; k++)
                ymid[k] = 0.5 * (y0[k] + y1[k]);
            ny = norm(ymid);
            dR = ny > 0.0 ? 1.0 - c * 0.5 * pf_bend_dot(ymid, dy1) / ny : 1.0;
        }
    }
    if (it >= 300)
        return pf_status_make(PF_ERR_NOCONV, 0, sigma, "sinh-law branch update did not converge");
    *sigma_mid = sigma;
    /* Tangent: y1 = E y0 + rho q with rho(sigma); R(sigma, dk) = 0 gives
     * dsigma/ddk_d = (dS/ddk_d) / R', S = c |y_mid|, dq/ddk = diag(kw);
     * rho: of the last evaluation, which was at this sigma. */
    for (int k = 0; k < 3; k++)
        J[4 * k] += rho * kw[k];
    if (ny > 0.0 && sigma > 0.0 && isfinite(dR) && dR != 0.0) {
        double Wy[3] = {ymid[0], ymid[1], 2.0 * ymid[2]};
        for (int k = 0; k < 3; k++)
            for (int d = 0; d < 3; d++)
                J[3 * k + d] += dy1[k] * (c * Wy[d] * 0.5 * rho * kw[d] / ny) / dR;
    }
    return pf_status_ok();
}

/* Stored energy of a branch moment y with stiffnesses kw: sum W_c y_c^2 / (2 kw_c). */
static double stored(const double y[3], const double kw[3])
{
    return 0.5 * (y[0] * y[0] / kw[0] + y[1] * y[1] / kw[1] + 2.0 * y[2] * y[2] / kw[2]);
}

static pf_status mx_update(const double *props, pf_bend_inc *in)
{
    const double *p = props + PF_BEND_NCOMMON;
    int nb = (int)p[1];
    pf_bend_spring(p[0], in, in->sv_old, in->sv_new);
    for (int k = 0; k < 3; k++)
        in->m_old[k] = in->sv_old[k], in->m[k] = in->sv_new[k];
    double c = 6.0 / (in->t * in->t), diss = 0.0;
    for (int i = 0; i < nb; i++) {
        const double *bp = props + MX_FIXED + 4 * i;
        pf_bend_branch br = {bp[0], bp[1], bp[2], bp[3]};
        double kw[3], sig;
        for (int k = 0; k < 3; k++)
            kw[k] = in->w[k] * br.E * in->s;
        const double *y0 = in->sv_old + 3 + 4 * i;
        double *y1 = in->sv_new + 3 + 4 * i;
        pf_status st = pf_bend_branch_step(&br, in->h, c, y0, kw, in->dk, y1, in->J, &sig);
        if (st.code != PF_OK)
            return st;
        y1[3] = c * norm(y1);
        double mid[3];
        for (int k = 0; k < 3; k++) {
            in->m_old[k] += y0[k];
            in->m[k] += y1[k];
            mid[k] = 0.5 * (y0[k] + y1[k]);
        }
        diss += pf_bend_dot(mid, in->dk) - (stored(y1, kw) - stored(y0, kw));
    }
    double mid[3];
    for (int k = 0; k < 3; k++)
        mid[k] = 0.5 * (in->m_old[k] + in->m[k]);
    in->work = pf_bend_dot(mid, in->dk);
    in->diss = diss;
    return pf_status_ok();
}

/* The instantaneous modulus E0 + sum E_i. */
static double mx_bound(const double *props, double h)
{
    (void)h;
    const double *p = props + PF_BEND_NCOMMON;
    double e = p[0];
    for (int i = 0; i < (int)p[1]; i++)
        e += props[MX_FIXED + 4 * i];
    return e;
}

const pf_bend_law pf_bend_maxwell_law = {
    "PF_BEND_MAXWELL", mx_props, MX_FIXED + 16 + PF_BEND_NTHERMAL, mx_sdvs,
    sizeof mx_sdvs / sizeof mx_sdvs[0],
    mx_count, mx_nstatev, mx_check, mx_update, mx_bound, MX_FIXED + 16,
};
