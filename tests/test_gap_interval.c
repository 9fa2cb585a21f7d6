/* The shrink interval (calib/gap_interval.c) on held-out errors built by
 * hand: few curves, and the interval of one specimen out (the cross-fold
 * correction and Student's quantiles at the curves' effective count) on a
 * linear model whose truth is known in closed form. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "calib/fit.h"
#include "calib/gap_int.h"
#include "tests/support/check.h"

#define MAXC 9

/* nc curves of four points, the base off by err_ref (alternating sign),
 * the effect by err_eff: the shrink of the pooled squared errors. */
static void few_curves(int nc, int t_interval, pf_gap_effect *g)
{
    static const double xs[4] = {0, 1, 2, 3}, ys[4] = {1, 1, 1, 1};
    static const double err_ref[MAXC] = {0.4, 0.2, 0.3, 0.35, 0.25, 0.45, 0.3, 0.2, 0.4};
    static const double err_eff[MAXC] = {0.1, 0.15, 0.05, 0.12, 0.08, 0.2, 0.1, 0.06, 0.14};
    pf_curve c[MAXC];
    double pr[MAXC][4], pe[MAXC][4], *rp[MAXC], *ep[MAXC];
    for (int k = 0; k < nc; k++) {
        c[k] = (pf_curve){.n = 4, .x = (double *)xs, .y = (double *)ys};
        snprintf(c[k].id, sizeof c[k].id, "c%d", k);
        for (int i = 0; i < 4; i++)
            pr[k][i] = 1 + err_ref[k] * (i % 2 ? 1 : -1), pe[k][i] = 1 + err_eff[k];
        rp[k] = pr[k], ep[k] = pe[k];
    }
    pf_curves hc = {.ncurves = nc, .c = c};
    pf_gap_fitted ref = {.hc = &hc, .pred = rp}, eff = {.hc = &hc, .pred = ep};
    for (int k = 0; k < nc; k++)   /* every point of a curve is off by the same */
        ref.rmse += err_ref[k] * err_ref[k] / nc, eff.rmse += err_eff[k] * err_eff[k] / nc;
    ref.rmse = sqrt(ref.rmse), eff.rmse = sqrt(eff.rmse);
    memset(g, 0, sizeof *g);
    pf_gap_shrink(&ref, &eff, 200, t_interval, 1, NULL, g);
}

/* One curve gives no interval (NaN: nothing can be accepted on it); the
 * percentile interval bounds nothing below PF_GAP_PCT_MIN curves (two
 * specimens covered 40 % of their twins) and the bootstrap-t nothing below
 * PF_GAP_T_MIN (with four curves it gave [0.44, 32043]): NaN, and the note
 * says why; from there on each is a real interval. */
static void test_interval_few_curves(void **state)
{
    (void)state;
    pf_gap_effect g;
    few_curves(1, 0, &g);
    assert_true(isnan(g.lo) && isnan(g.hi));
    few_curves(2, 0, &g);
    assert_true(isnan(g.lo) && isnan(g.hi));
    assert_non_null(strstr(g.note, "too few held-out curves (2) to bound"));
    few_curves(PF_GAP_PCT_MIN, 0, &g);
    print_message("%d curves, percentile: %.3f [%.3f, %.3f]\n", PF_GAP_PCT_MIN, g.shrink, g.lo,
                  g.hi);
    assert_true(g.lo < g.shrink && g.hi > g.shrink && g.note[0] == 0);
    for (int nc = 2; nc < PF_GAP_T_MIN; nc++) {
        few_curves(nc, 1, &g);
        assert_true(isnan(g.lo) && isnan(g.hi));
        char want[64];
        snprintf(want, sizeof want, "too few held-out curves (%d) to bound", nc);
        assert_non_null(strstr(g.note, want));
    }
    few_curves(PF_GAP_T_MIN, 1, &g);
    print_message("%d curves, bootstrap-t: %.3f [%.3f, %.3f]\n", PF_GAP_T_MIN, g.shrink, g.lo,
                  g.hi);
    assert_true(g.lo < g.shrink && g.hi > g.shrink && g.note[0] == 0);
}

static double normal(unsigned long long *st)
{
    double u = pf_fit_uniform(st), v = pf_fit_uniform(st);
    return sqrt(-2 * log(u > 0 ? u : 1e-300)) * cos(2 * M_PI * v);
}

/* Least-squares line (slope too when line) through the curves but `out`,
 * evaluated at x[out]. */
static double loo(const double *x, const double *y, int n, int out, int line)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0, m = n - 1;
    for (int k = 0; k < n; k++)
        if (k != out)
            sx += x[k], sy += y[k], sxx += x[k] * x[k], sxy += x[k] * y[k];
    double b = line ? (sxy - sx * sy / m) / (sxx - sx * sx / m) : 0;
    return (sy - b * sx) / m + b * x[out];
}

/* Coverage of the truth by R intervals on a linear twin: nine one-point
 * curves at x = -1, 0, 1 (three replicates), y = 2 x + e, e ~ N(0, 1); the
 * base a constant, the effect a line, each curve predicted by the fit to
 * the other eight (one specimen out).  The truth, these fits' shrink on new
 * specimens: sqrt(sum (1 + bias_base^2) / sum (1 + bias_eff^2)).  corrected:
 * the curves' leverages set (the hat's diagonal: 1/9, and 1/9 + x^2/6 for
 * the line), else the plain curve bootstrap. */
static double linear_coverage(int corrected, int R)
{
    enum { N = 9 };
    double x[N], y[N], pr[N], pe[N], *rp[N], *ep[N], one = 0;
    pf_curve c[N];
    for (int k = 0; k < N; k++) {
        x[k] = k % 3 - 1.0;
        c[k] = (pf_curve){.n = 1, .x = &one, .y = &y[k], .cond = {x[k]}};
        rp[k] = &pr[k], ep[k] = &pe[k];
    }
    pf_curves hc = {.ncurves = N, .ncond = 1, .c = c};   /* replicates share x */
    pf_gap_fitted ref = {.hc = &hc, .pred = rp, .nlev = corrected ? N : 0};
    pf_gap_fitted eff = {.hc = &hc, .pred = ep, .nlev = ref.nlev};
    for (int k = 0; k < N; k++)
        ref.lev[k] = 1.0 / N, eff.lev[k] = 1.0 / N + x[k] * x[k] / 6;
    const pf_gap_regime all = {.cond = NAN, .lo = -HUGE_VAL, .hi = HUGE_VAL};
    unsigned long long st = 0x9E3779B97F4A7C15ULL;
    int covered = 0;
    for (int r = 0; r < R; r++) {
        for (int k = 0; k < N; k++)
            y[k] = 2 * x[k] + normal(&st);
        double tr = 0, te = 0;
        for (int k = 0; k < N; k++) {
            pr[k] = loo(x, y, N, k, 0), pe[k] = loo(x, y, N, k, 1);
            tr += 1 + (2 * x[k] - pr[k]) * (2 * x[k] - pr[k]);
            te += 1 + (2 * x[k] - pe[k]) * (2 * x[k] - pe[k]);
        }
        pf_gap_interval v;
        pf_gap_shrink_in(&ref, &eff, 200, 0, (unsigned long)r, &all, NULL, &v);
        covered += sqrt(tr / te) >= v.lo && sqrt(tr / te) <= v.hi;
    }
    return (double)covered / R;
}

/* The curve bootstrap's percentiles read a spread estimated from the few
 * curves that carry the error as if known, and miss the cross-fold
 * coupling (docs/gap.md, "Intervals"): Student's quantiles at the curves'
 * effective count less one (the base's error is larger at x = +-1 than at
 * 0, so fewer than nine curves carry it) and the cross-fold factor (about
 * 1.2) together bring the linear twin
 * into the 90-98 % band (before either: 78.7 %; the cross-fold factor
 * alone: 84.9 %).  2000 twins, the same for both: a binomial standard
 * error of about 0.6 points each. */
static void test_interval_cross_fold(void **state)
{
    (void)state;
    double plain = linear_coverage(0, 2000), fixed = linear_coverage(1, 2000);
    print_message("linear twin, one specimen out: coverage %.1f %% without the cross-fold "
                  "factor, %.1f %% with it\n", 100 * plain, 100 * fixed);
    assert_true(fixed >= 0.90 && fixed <= 0.98);
    assert_true(fixed > plain + 0.02);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_interval_few_curves),
        cmocka_unit_test(test_interval_cross_fold),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
