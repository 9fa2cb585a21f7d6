/* The shrink interval (calib/gap_interval.c) on held-out errors built by
 * hand: few curves, and the interval of one specimen out (the cross-fold
 * correction, the effect's noncentral chi-square pivot) on a linear model
 * and on a fitted scale under multiplicative scatter, whose truths are
 * known in closed form, and the pivot's noncentrality on groups whose F is
 * known exactly. */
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
    pf_gap_fitted ref = {.hc = &hc, .pred = rp, .by_specimen = 1, .nlev = corrected ? N : 0};
    pf_gap_fitted eff = {.hc = &hc, .pred = ep, .by_specimen = 1, .nlev = ref.nlev};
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

/* The shipped interval (the base's part resampled and widened by the
 * cross-fold factor, the effect's drawn from the noncentral pivot of its
 * replicate groups; docs/gap.md, "Intervals") lands the linear twin in the
 * 90-98 % band: 90.1 % (86.8 % without the cross-fold factor; the curve
 * bootstrap alone 78.7 %, with the factor and Student's quantiles 93.0 %).
 * 2000 twins, the same for both: a binomial standard error of about 0.7
 * points each. */
static void test_interval_cross_fold(void **state)
{
    (void)state;
    double plain = linear_coverage(0, 2000), fixed = linear_coverage(1, 2000);
    print_message("linear twin, one specimen out: coverage %.1f %% without the cross-fold "
                  "factor, %.1f %% with it\n", 100 * plain, 100 * fixed);
    assert_true(fixed >= 0.90 && fixed <= 0.98);
    assert_true(fixed >= plain);   /* the factor only widens */
}

/* Coverage of the truth by R intervals on a twin of multiplicative scatter
 * (the readings zero offset's structure): nine curves of NP points, three
 * replicates at each of three conditions, y_k = s_k f(x) + noise with s_k =
 * 1 + 0.06 z_k (the thickness cubed) and 0.5 % noise; the effect fits a h(x),
 * h = f + bias (x - 0.275) (the right shape at bias 0, else one that leaves
 * a bias), the base a g(x) (a wrong one), each curve predicted by
 * the scale fitted to the other eight.  The fitted scale carries the
 * sample's mean deviation into every prediction (a common-mode error the
 * held-out curves do not show), and each curve's error is one chi-square
 * term: the effect's held-out error is sometimes a third of its population
 * value (docs/gap.md, "Intervals").  The truth: sum over curves and points
 * of (p - f)^2 + (0.06^2 + 0.005^2 (1 + 0.06^2)) f^2 (the same with g's
 * predictions against f for the base); *width: the mean of log(hi / lo). */
static double scatter_coverage(int R, double bias, double *width)
{
    enum { N = 9, NP = 20 };
    double x[NP], f[NP], g[NP], h[NP], y[N][NP], pr[N][NP], pe[N][NP], *rp[N], *ep[N], s[N];
    pf_curve c[N];
    for (int i = 0; i < NP; i++)
        x[i] = 0.05 + 0.45 * i / (NP - 1), f[i] = 0.3 + x[i], g[i] = x[i],
        h[i] = f[i] + bias * (x[i] - 0.275);
    for (int k = 0; k < N; k++) {
        c[k] = (pf_curve){.n = NP, .x = x, .y = y[k], .cond = {(double)(k / 3)}};
        rp[k] = pr[k], ep[k] = pe[k];
    }
    pf_curves hc = {.ncurves = N, .ncond = 1, .c = c};
    pf_gap_fitted ref = {.hc = &hc, .pred = rp, .by_specimen = 1, .nlev = N};
    pf_gap_fitted eff = {.hc = &hc, .pred = ep, .by_specimen = 1, .nlev = N};
    for (int k = 0; k < N; k++)   /* a scale fitted to nine curves: the hat's diagonal 1/9 */
        ref.lev[k] = eff.lev[k] = 1.0 / N;
    const pf_gap_regime all = {.cond = NAN, .lo = -HUGE_VAL, .hi = HUGE_VAL};
    const double sd = 0.06, noise = 0.005, v = sd * sd + noise * noise * (1 + sd * sd);
    unsigned long long st = 0xD1B54A32D192ED03ULL;
    int covered = 0;
    *width = 0;
    for (int r = 0; r < R; r++) {
        for (int k = 0; k < N; k++) {
            s[k] = 1 + sd * normal(&st);
            for (int i = 0; i < NP; i++)
                y[k][i] = s[k] * f[i] * (1 + noise * normal(&st));
        }
        double tr = 0, te = 0;
        for (int k = 0; k < N; k++) {
            double yf = 0, yg = 0, ff = 0, gg = 0;   /* the scales fitted without curve k */
            for (int j = 0; j < N; j++)
                for (int i = 0; j != k && i < NP; i++)
                    yf += y[j][i] * h[i], yg += y[j][i] * g[i], ff += h[i] * h[i], gg += g[i] * g[i];
            for (int i = 0; i < NP; i++) {
                pe[k][i] = yf / ff * h[i], pr[k][i] = yg / gg * g[i];
                te += (pe[k][i] - f[i]) * (pe[k][i] - f[i]) + v * f[i] * f[i];
                tr += (pr[k][i] - f[i]) * (pr[k][i] - f[i]) + v * f[i] * f[i];
            }
        }
        pf_gap_interval iv;
        pf_gap_shrink_in(&ref, &eff, 200, 0, (unsigned long)r, &all, NULL, &iv);
        covered += sqrt(tr / te) >= iv.lo && sqrt(tr / te) <= iv.hi;
        *width += log(iv.hi / iv.lo) / R;
    }
    return (double)covered / R;
}

/* 2000 twins (a binomial standard error of 0.6 points): 91.8 % in the
 * band; the curve bootstrap with the cross-fold factor and Student's
 * quantiles at the effective count (the interval before) covered 87.8 %,
 * short of it the way the readings zero offset was (80 % of 30).  With the
 * effect's shape tilted (a bias the scale cannot follow: the noncentral
 * case) it stays in the band: 94.4 % at a tilt of 0.1. */
static void test_interval_scatter(void **state)
{
    (void)state;
    double w0, w1;
    double cov = scatter_coverage(2000, 0.0, &w0), tilted = scatter_coverage(2000, 0.1, &w1);
    print_message("multiplicative-scatter twin, one specimen out: coverage %.1f %% (mean log "
                  "width %.3f); the effect tilted by 0.1: %.1f %% (%.3f)\n", 100 * cov, w0,
                  100 * tilted, w1);
    assert_true(cov >= 0.90 && cov <= 0.98);
    assert_true(tilted >= 0.90 && tilted <= 0.98);
}

/* R groups of three curves of NP points whose residuals are (b + z_m) f(x),
 * z_m ~ N(0, 1): one specimen direction, so a group's F is exactly F(1, 2)
 * of noncentrality 3 b^2.  The share of groups given lambda > 0, and the
 * mean of lambda and of one pivot draw each. */
static void groups_of_three(double b, int R, double *share, double *lam, double *draw)
{
    enum { NP = 8 };
    double x[NP], y[3][NP], p[3][NP] = {{0}}, *pp[3] = {p[0], p[1], p[2]};
    pf_curve c[3];
    for (int i = 0; i < NP; i++)
        x[i] = 0.1 * (i + 1);
    for (int m = 0; m < 3; m++)
        c[m] = (pf_curve){.n = NP, .x = x, .y = y[m], .cond = {1.0}};
    pf_curves hc = {.ncurves = 3, .ncond = 1, .c = c};
    pf_gap_fitted eff = {.hc = &hc, .pred = pp, .by_specimen = 1};
    const pf_gap_regime all = {.cond = NAN, .lo = -HUGE_VAL, .hi = HUGE_VAL};
    const int idx[3] = {0, 1, 2};
    unsigned long long st = 0x2545F4914F6CDD1DULL;
    *share = *lam = *draw = 0;
    for (int r = 0; r < R; r++) {
        double ce[3] = {0};
        for (int m = 0; m < 3; m++) {
            double z = b + normal(&st);
            for (int i = 0; i < NP; i++)   /* prediction 0: residual -y */
                y[m][i] = -z * (1 + x[i]), ce[m] += y[m][i] * y[m][i];
        }
        pf_gap_pivot_group g[3];
        int ng = pf_gap_pivot_groups(&eff, idx, ce, 3, &all, NULL, g);
        assert_int_equal(ng, 1);
        assert_int_equal(g[0].n, 3);
        *share += (g[0].lambda > 0) / (double)R, *lam += g[0].lambda / R;
        *draw += pf_gap_pivot_draw(g, ng, &st) / R;
    }
}

/* The noncentrality is a 90 % lower bound: with no bias (F exactly F(1, 2))
 * a tenth of the groups get lambda > 0; with a bias of three specimen
 * deviations (lambda = 27) most do, below it on average (a lower bound);
 * a draw of E / E_pop has mean 1 either way (the pivot is centred on the
 * population's error).  4000 groups: a binomial standard error of 0.5
 * points on the share. */
static void test_pivot_noncentrality(void **state)
{
    (void)state;
    double share, lam, draw;
    groups_of_three(0.0, 4000, &share, &lam, &draw);
    print_message("no bias: lambda > 0 in %.1f %% of the groups, mean draw %.3f\n",
                  100 * share, draw);
    assert_true(share > 0.085 && share < 0.115);
    assert_true(fabs(draw - 1) < 0.05);
    groups_of_three(3.0, 4000, &share, &lam, &draw);
    print_message("bias of 3 deviations (lambda 27): lambda > 0 in %.1f %%, mean lambda %.1f, "
                  "mean draw %.3f\n", 100 * share, lam, draw);
    assert_true(share > 0.5 && lam > 0 && lam < 27);
    assert_true(fabs(draw - 1) < 0.05);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_interval_few_curves),
        cmocka_unit_test(test_interval_cross_fold),
        cmocka_unit_test(test_interval_scatter),
        cmocka_unit_test(test_pivot_noncentrality),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
