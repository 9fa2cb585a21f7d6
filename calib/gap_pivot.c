/* The judged effect's part of the shrink interval with one specimen held
 * out: a noncentral chi-square pivot for E / E_pop, E the effect's held-out
 * error and E_pop that of the same fits on new specimens (docs/gap.md,
 * "Intervals").  Each replicate group's error (the curves sharing every
 * condition) splits into the scatter about the replicates' mean residual,
 * the specimens' own deviations (n - 1 chi-square(1) terms), and the mean
 * residual itself: the fits' bias there, fixed for these fits (the fitted
 * params carry the sample's mean thickness into every prediction too), plus
 * the replicates' mean deviation, a noncentral chi-square(1).  Resampling
 * the curves estimates the spread of E from the same few chi-square draws,
 * a fourth moment nine draws give about as well as one or two normal ones:
 * a sample whose draws were all low by chance got an interval too narrow
 * exactly when it was wrong (the readings zero offset: 80 % coverage).  The
 * pivot knows the shape and estimates only each group's noncentrality,
 * from the ratio of its two parts; taking it central everywhere (the
 * chi-square pivot tried first) made an effect that leaves a bias, of a
 * smaller relative spread, too wide: the start-up plan's Voigt-Kelvin lost
 * its verdict.  The noncentrality is a lower confidence bound (PV_QUANTILE),
 * so that a group whose bias is not established keeps the central pivot. */
#include "calib/gap_int.h"

#include "calib/fit.h"
#include "driver/io/interp.h"

#include <gsl/gsl_cdf.h>

#include <math.h>

/* lambda: the bound at which the observed F is its distribution's 90 %
 * point: a twin of the readings zero offset (no bias) gets lambda > 0 in a
 * tenth of its groups (90.8 % coverage of 65; at the median-unbiased
 * estimate, 0.5, 89.2 %; central everywhere 92.3 %, and the start-up plan's
 * Voigt-Kelvin [0.97, 2.64] against [1.08, 2.45] here) */
#define PV_QUANTILE 0.9
#define PV_LAMBDA_MAX 1e6

/* A chi-square variate of nu >= 1 degrees of freedom: twice a gamma of
 * shape nu / 2 (Marsaglia & Tsang, "A simple method for generating gamma
 * variables", ACM TOMS 2000; below shape 1, one of shape + 1 times
 * U^(1/shape)). */
static double chisq(double nu, unsigned long long *st)
{
    double a = 0.5 * nu, boost = 1.0;
    if (a < 1.0)
        boost = pow(pf_fit_uniform(st), 1.0 / a), a += 1.0;
    double d = a - 1.0 / 3, c = 1.0 / sqrt(9 * d);
    for (;;) {
        double z = pf_fit_normal(st), v = 1 + c * z;
        if (v <= 0)
            continue;
        v = v * v * v;
        if (log(pf_fit_uniform(st)) < 0.5 * z * z + d - d * v + d * log(v))
            return 2 * d * v * boost;
    }
}

/* Curve c's points: those of l (read at l's index), or x increasing (read
 * by interpolation); 0 when neither. */
static int readable(const pf_curve *c, const pf_curve *l)
{
    int same = c->n == l->n, up = c->n >= 2;
    for (int i = 0; i < c->n && (same || up); i++) {
        same &= c->x[i] == l->x[i];
        up &= i == 0 || c->x[i] > c->x[i - 1];
    }
    return same || up;
}

/* Curve c's value v (its y or a prediction) at l's point i. */
static double value_at(const pf_curve *c, const double *v, const pf_curve *l, int i)
{
    if (c->n == l->n && c->x[i] == l->x[i])
        return v[i];
    return pf_interp(c->x, v, 1, c->n, l->x[i], PF_INTERP_CLAMP);
}

/* P(F <= f) for F noncentral F(1, d) of noncentrality lambda: a Poisson
 * mixture of central ones (Johnson, Kotz & Balakrishnan, "Continuous
 * univariate distributions", vol. 2, ch. 30), through the beta's
 * distribution. */
static double ncf1_cdf(double f, double d, double lambda)
{
    double x = f / (f + d), h = 0.5 * lambda, p = 0, pw = exp(-h);
    for (int j = 0; j < 4000; j++) {
        p += pw * gsl_cdf_beta_P(x, 0.5 + j, 0.5 * d);
        if (j > h && pw < 1e-14)
            break;
        pw *= h / (j + 1);
    }
    return p;
}

/* The lambda at which f is the PV_QUANTILE point of F(1, d, lambda); 0 when
 * f is below it even at lambda = 0.  P(F <= f) falls as lambda grows. */
static double noncentrality(double f, double d)
{
    if (!isfinite(f))
        return PV_LAMBDA_MAX;
    if (ncf1_cdf(f, d, 0) <= PV_QUANTILE)
        return 0;
    double lo = 0, hi = 1;
    while (hi < PV_LAMBDA_MAX && ncf1_cdf(f, d, hi) > PV_QUANTILE)
        lo = hi, hi *= 2;
    for (int it = 0; it < 60 && hi - lo > 1e-3 * (1 + lo); it++) {
        double mid = 0.5 * (lo + hi);
        if (ncf1_cdf(f, d, mid) > PV_QUANTILE)
            lo = mid;
        else
            hi = mid;
    }
    return fmin(0.5 * (lo + hi), PV_LAMBDA_MAX);
}

/* The group of curves mem[0..n-1]: its effect's error split on its first
 * curve's points in [lo, hi) (the others' residuals read there),
 * bt = n |mean residual|^2 and wt = sum |residual - mean|^2, and the
 * noncentrality F = bt / (wt / (n - 1)) bounds. */
static double group_lambda(const pf_gap_fitted *eff, const int *mem, int n,
                           const pf_gap_regime *q, double *const *w)
{
    const pf_curve *l = &eff->hc->c[mem[0]];
    double bt = 0, wt = 0;
    for (int i = 0; i < l->n; i++) {
        if (l->x[i] < q->lo || l->x[i] >= q->hi)
            continue;
        double r[PF_GAP_MAX_FOLDS], mean = 0, wi = w ? w[mem[0]][i] : 1.0;
        for (int m = 0; m < n; m++) {
            const pf_curve *c = &eff->hc->c[mem[m]];
            r[m] = value_at(c, eff->pred[mem[m]], l, i) - value_at(c, c->y, l, i);
            mean += r[m] / n;
        }
        bt += wi * n * mean * mean;
        for (int m = 0; m < n; m++)
            wt += wi * (r[m] - mean) * (r[m] - mean);
    }
    /* no scatter about the mean: a bias if there is a mean residual, else none */
    double f = wt > 0 ? bt / (wt / (n - 1)) : bt > 0 ? HUGE_VAL : 0.0;
    return noncentrality(f, n - 1.0);
}

int pf_gap_pivot_groups(const pf_gap_fitted *eff, const int *idx, const double *ce, int nc,
                        const pf_gap_regime *q, double *const *w, pf_gap_pivot_group *g)
{
    const pf_curves *cs = eff->hc;
    int ng = 0, done[PF_GAP_MAX_FOLDS] = {0};
    for (int k = 0; k < nc; k++) {
        if (done[k])
            continue;
        int mem[PF_GAP_MAX_FOLDS], n = 0, read = 1;
        g[ng] = (pf_gap_pivot_group){0};
        for (int j = k; j < nc; j++)
            if (!done[j] && pf_gap_replicates(cs, &cs->c[idx[k]], &cs->c[idx[j]])) {
                done[j] = 1, mem[n++] = idx[j], g[ng].c += ce[j];
                read &= readable(&cs->c[idx[j]], &cs->c[idx[k]]);
            }
        g[ng].n = n;
        if (n >= 2 && read)
            g[ng].lambda = group_lambda(eff, mem, n, q, w);
        ng++;
    }
    return ng;
}

double pf_gap_pivot_draw(const pf_gap_pivot_group *g, int ng, unsigned long long *st)
{
    double e = 0, pop = 0;
    for (int k = 0; k < ng; k++) {
        double z = pf_fit_normal(st) + sqrt(g[k].lambda), s = g[k].c / (g[k].n + g[k].lambda);
        e += s * ((g[k].n > 1 ? chisq(g[k].n - 1.0, st) : 0.0) + z * z);
        pop += g[k].c;
    }
    return pop > 0 ? e / pop : 1.0;
}
