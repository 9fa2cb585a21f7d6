/* The shrink factor's 90 % interval: a bootstrap over the held-out curves
 * (clusters), the fitted models held fixed, as percentiles of the resampled
 * shrinks or (INTERVAL=T) as a bootstrap-t on log S with a jackknife
 * standard error, which holds when a few curves carry the pooled error.  It
 * holds the test-data sampling of the shrink only, not the refits'
 * (docs/gap.md, "Intervals").  With one curve held out at a time the
 * held-out curves trained the other folds, a coupling the resampling does
 * not see: the percentile interval's spread of log S is widened by the
 * factor the curves' leverages give (cross_factor), and the judged
 * effect's part of log S is drawn from a noncentral chi-square pivot
 * instead (gap_pivot.c, and pivot below).  Otherwise the percentile
 * interval's spread is an estimate from the few curves that carry the
 * pooled error, so its quantiles are Student's at their effective count
 * less one, not the normal's (few_cluster_factor).  Fewer than PF_GAP_PCT_MIN curves give no
 * interval (NaN: nothing is accepted on it, and the effect's note says
 * why); the bootstrap-t needs PF_GAP_T_MIN curves (with fewer, a twentieth
 * of the resamples or more hold one or two distinct curves, whose
 * jackknife error is near zero, so the t* tails run off: [0.44, 32043] on
 * four or five curves) and below that bounds nothing either. */
#include "calib/gap_int.h"

#include <gsl/gsl_cdf.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Squared errors inside [lo, hi) of x, weighted by w when not NULL; *n
 * counts them. */
static double sse_in(const double *m, const pf_curve *c, const double *w, double lo, double hi,
                     long *n)
{
    double s = 0;
    for (int i = 0; i < c->n; i++)
        if (c->x[i] >= lo && c->x[i] < hi)
            s += (w ? w[i] : 1.0) * (m[i] - c->y[i]) * (m[i] - c->y[i]), (*n)++;
    return s;
}

void pf_gap_percentiles(double *s, int B, double *lo, double *hi)
{
    qsort(s, (size_t)B, sizeof *s, cmp_double);
    *lo = s[(int)(0.05 * (B - 1))];
    *hi = s[(int)(0.95 * (B - 1))];
}

/* Jackknife standard error of log S = 0.5 log(sum br / sum be) over m
 * clusters (v: m values of workspace). */
static double jackknife_se(const double *br, const double *be, int m, double *v)
{
    double tr = 0, te = 0, mean = 0, ss = 0;
    for (int k = 0; k < m; k++)
        tr += br[k], te += be[k];
    for (int k = 0; k < m; k++) {
        double a = tr - br[k], b = te - be[k];
        v[k] = a > 0 && b > 0 ? 0.5 * log(a / b) : 0.0;
        mean += v[k] / m;
    }
    for (int k = 0; k < m; k++)
        ss += (v[k] - mean) * (v[k] - mean);
    return m > 1 ? sqrt((m - 1.0) / m * ss) : 0.0;
}

/* One resample of the nc clusters' squared errors c (ref, then eff): their
 * sums, and the drawn clusters' values in kr, ke when not NULL. */
static void draw(const double *c, int nc, unsigned long long *st, double *kr, double *ke,
                 double *sr, double *se)
{
    *sr = *se = 0;
    for (int k = 0; k < nc; k++) {
        int j = (int)(pf_fit_uniform(st) * nc);
        if (kr)
            kr[k] = c[j], ke[k] = c[nc + j];
        *sr += c[j], *se += c[nc + j];
    }
}

/* Bootstrap-t on log S: t* = (log S* - log S) / se*, the interval
 * exp(log S - t*_(95 %) se .. log S - t*_(5 %) se); c: the clusters' squared
 * errors (br then be, nc each), work: 3 nc + B doubles.  Leaves out the
 * interval when the curves cannot give a standard error. */
static void boot_t(const double *c, int nc, int B, unsigned long long st, double *work,
                   pf_gap_interval *out)
{
    const double *br = c, *be = c + nc;
    double *kr = work, *ke = work + nc, *v = work + 2 * nc, *t = work + 3 * nc;
    double tr = 0, te = 0;
    for (int k = 0; k < nc; k++)
        tr += br[k], te += be[k];
    double l0 = 0.5 * log(tr / te), se0 = jackknife_se(br, be, nc, v);
    int nt = 0;
    for (int b = 0; b < B; b++) {
        double sr, se;
        draw(c, nc, &st, kr, ke, &sr, &se);
        double sd = jackknife_se(kr, ke, nc, v);
        if (sr > 0 && se > 0 && sd > 0)
            t[nt++] = (0.5 * log(sr / se) - l0) / sd;
    }
    if (nt < 2 || !(se0 > 0))
        return;
    double tlo, thi;
    pf_gap_percentiles(t, nt, &tlo, &thi);
    out->lo = exp(l0 - thi * se0), out->hi = exp(l0 - tlo * se0);
}

/* HOLDOUT=SPECIMEN: the factor by which the percentile spread of log S
 * falls short.  Curve k, of leverage h (the share of its residual the fit
 * follows), carries e^2 + 2 e d of error, d the fold's error from the other
 * curves' scatter.  The cross terms of two curves are correlated (each
 * trained the other's fold), which the resampling misses: in a linear
 * model the variance it sees falls short by (1 - h)(1 + 3 h) (h capped at
 * 1/3, where that stops growing), and, as for any plug-in bootstrap, by
 * (n - 1)/n.  A model's shortfall is its curves' weighted by their squared
 * errors; the larger of the two models' is taken.  1 without leverages. */
static double cross_factor(const pf_gap_fitted *ref, const pf_gap_fitted *eff, const double *c,
                           const int *idx, int nc)
{
    const pf_gap_fitted *m[2] = {ref, eff};
    double g2 = 1.0;
    for (int i = 0; i < 2; i++) {
        double r = 0, q = 0;
        if (idx[nc - 1] >= m[i]->nlev)
            return 1.0;
        for (int k = 0; k < nc; k++) {
            double x = c[i * nc + k], h = fmin(fmax(m[i]->lev[idx[k]], 0.0), 1.0 / 3);
            r += x * x * (1 - h) * (1 + 3 * h), q += x * x;
        }
        g2 = q > 0 ? fmax(g2, r / q) : g2;
    }
    return sqrt(g2 * nc / (nc - 1.0));
}

/* The effective number of curves behind the spread of a model's held-out
 * error c (nc curves, idx into cs): a curve's squared error is about a
 * chi-square term of scale a_k, variance 2 a_k^2, so the spread estimated
 * from them has (sum a_k^2)^2 / sum a_k^4 degrees of freedom
 * (Satterthwaite): nc for equal curves, about one when one dominates.
 * a_k, the curve's expected error, is the mean of c over its replicates
 * (the curves sharing every condition): c_k alone is one chi-square draw,
 * whose scatter would make the count look smaller than the design's. */
static double effective_curves(const pf_curves *cs, const int *idx, const double *c, int nc)
{
    double s2 = 0, s4 = 0;
    for (int k = 0; k < nc; k++) {
        double a = 0;
        int n = 0;
        for (int j = 0; j < nc; j++)
            if (pf_gap_replicates(cs, &cs->c[idx[k]], &cs->c[idx[j]]))
                a += c[j], n++;
        a /= n;
        s2 += a * a, s4 += a * a * a * a;
    }
    return s4 > 0 ? s2 * s2 / s4 : 0.0;
}

/* The percentile interval reads the bootstrap's spread of log S* as if it
 * were known, i.e. with the normal's quantiles.  It is an estimate: each
 * curve's squared error is about one chi-square term (its specimen's own
 * deviation), and the spread comes from the m curves that carry the pooled
 * error, m = the smaller effective count of the two models (about three at
 * the fastest speed of a rate design, nine of nine in the readings
 * twins).  Studentizing by a spread estimated from m clusters gives
 * Student's t with m - 1 degrees of freedom (the few-cluster rule, Cameron
 * & Miller 2015; the effective count for unequal clusters, Carter,
 * Schnepel & Steigerwald 2017), so the deviations of log S* are scaled by
 * t_(m-1)(95 %) / z(95 %): 1.78 for m = 3, 1.29 for m = 5, 1.06 for 17;
 * below m = 2 (one curve carries most of the error) one degree of freedom,
 * 3.84. */
static double few_cluster_factor(double m)
{
    return gsl_cdf_tdist_Pinv(0.95, fmax(m - 1.0, 1.0)) / gsl_cdf_ugaussian_Pinv(0.95);
}

/* HOLDOUT=SPECIMEN, the percentile interval.  log S_pop - log S = u - v,
 * u = log(B_pop / B) / 2 for the reference and v = log(E_pop / E) / 2 for
 * the judged effect, _pop on new specimens.  u is resampled: a model that
 * misses an effect carries its bias, and its spread, the bias times each
 * specimen's deviation, is what the curves show (widened by f, the
 * cross-fold factor).  v is drawn from the pivot (g, ng groups;
 * gap_pivot.c).  The two models share the specimens: u moves with v by the
 * resamples' regression slope beta (1 for two models of the same
 * predictions, whose interval stays a point), so a draw is
 * f (u* - beta v*) + (beta - 1) v_pivot, the part of u that does not move
 * with v kept as resampled.  s: 2 B doubles. */
static void pivot(const double *c, int nc, int B, unsigned long long st, double S, double f,
                  const pf_gap_pivot_group *g, int ng, double *s, pf_gap_interval *out)
{
    double br0 = 0, be0 = 0, *u = s + B, mu = 0, mv = 0, cuv = 0, cvv = 0;
    for (int k = 0; k < nc; k++)
        br0 += c[k], be0 += c[nc + k];
    for (int b = 0; b < B; b++) {
        double br, be;
        draw(c, nc, &st, NULL, NULL, &br, &be);
        u[b] = br > 0 ? 0.5 * log(br / br0) : -HUGE_VAL;
        s[b] = be > 0 ? 0.5 * log(be / be0) : -HUGE_VAL;
        if (!isfinite(u[b]) || !isfinite(s[b])) {   /* a resample of error-free curves */
            u[b] = s[b] = 0;
            continue;
        }
        mu += u[b] / B, mv += s[b] / B;
    }
    for (int b = 0; b < B; b++)
        cuv += (u[b] - mu) * (s[b] - mv), cvv += (s[b] - mv) * (s[b] - mv);
    double beta = cvv > 0 ? cuv / cvv : 0.0;
    for (int b = 0; b < B; b++) {
        double vp = -0.5 * log(pf_gap_pivot_draw(g, ng, &st));
        s[b] = S * exp(f * (u[b] - beta * s[b]) + (beta - 1) * vp);
    }
    pf_gap_percentiles(s, B, &out->lo, &out->hi);
}

/* The percentile interval otherwise: B resamples of the curves, each
 * resampled shrink's deviation from S in log widened by f. */
static void percentile(const double *c, int nc, int B, unsigned long long st, double S, double f,
                       double *s, pf_gap_interval *out)
{
    for (int b = 0; b < B; b++) {
        double br, be;
        draw(c, nc, &st, NULL, NULL, &br, &be);
        s[b] = be > 0 ? sqrt(br / be) : HUGE_VAL;
        if (f != 1.0 && s[b] > 0 && isfinite(s[b]))
            s[b] = S * pow(s[b] / S, f);
    }
    pf_gap_percentiles(s, B, &out->lo, &out->hi);
}

static void cluster(const pf_gap_fitted *ref, const pf_gap_fitted *eff, int B, int t_interval,
                    unsigned long long st, const pf_gap_regime *q, double *const *w,
                    const int *idx, int nc, pf_gap_interval *out)
{
    /* the clusters' squared errors (ref, then eff), then the workspace */
    double *c = malloc((size_t)(5 * nc + 2 * B) * sizeof *c);
    if (!c)
        return;
    for (int k = 0; k < nc; k++) {
        long n = 0;
        const double *wk = w ? w[idx[k]] : NULL;
        c[k] = sse_in(ref->pred[idx[k]], &ref->hc->c[idx[k]], wk, q->lo, q->hi, &n);
        c[nc + k] = sse_in(eff->pred[idx[k]], &eff->hc->c[idx[k]], wk, q->lo, q->hi, &n);
    }
    out->neff = fmin(effective_curves(ref->hc, idx, c, nc),
                     effective_curves(ref->hc, idx, c + nc, nc));
    pf_gap_pivot_group g[PF_GAP_MAX_FOLDS];
    int by_pivot = eff->by_specimen && !eff->validate && nc <= PF_GAP_MAX_FOLDS;
    if (nc < (t_interval ? PF_GAP_T_MIN : PF_GAP_PCT_MIN))
        out->lo = out->hi = NAN;
    else if (t_interval)
        boot_t(c, nc, B, st, c + 2 * nc, out);
    else if (by_pivot && isfinite(out->shrink))
        pivot(c, nc, B, st, out->shrink, cross_factor(ref, eff, c, idx, nc), g,
              pf_gap_pivot_groups(eff, idx, c + nc, nc, q, w, g), c + 2 * nc, out);
    else
        percentile(c, nc, B, st, out->shrink,
                   cross_factor(ref, eff, c, idx, nc) * few_cluster_factor(out->neff),
                   c + 2 * nc, out);
    free(c);
}

void pf_gap_shrink_in(const pf_gap_fitted *ref, const pf_gap_fitted *eff, int B, int t_interval,
                      unsigned long seed, const pf_gap_regime *q, double *const *w,
                      pf_gap_interval *out)
{
    /* the curves of the regime: the clusters the bootstrap draws */
    int nc = 0, *idx = malloc((size_t)ref->hc->ncurves * sizeof *idx);
    double sr = 0, se = 0;
    for (int k = 0; idx && k < ref->hc->ncurves; k++) {
        const pf_curve *c = &ref->hc->c[k];
        long n = 0;
        const double *wk = w ? w[k] : NULL;
        double r = sse_in(ref->pred[k], c, wk, q->lo, q->hi, &n);
        if ((isnan(q->cond) || c->cond[ref->hc->hold] == q->cond) && n > 0)
            idx[nc++] = k, sr += r, se += sse_in(eff->pred[k], c, wk, q->lo, q->hi, &n);
    }
    out->shrink = nc && se > 0 ? sqrt(sr / se) : NAN;
    out->lo = out->hi = out->shrink;
    out->neff = nc;
    unsigned long long st = 0x2545F4914F6CDD1DULL ^ seed;
    if (nc)
        cluster(ref, eff, B, t_interval, st, q, w, idx, nc, out);
    free(idx);
}

void pf_gap_shrink(const pf_gap_fitted *ref, const pf_gap_fitted *eff, int B, int t_interval,
                   unsigned long seed, double *const *w, pf_gap_effect *g)
{
    const pf_gap_regime all = {.cond = NAN, .lo = -HUGE_VAL, .hi = HUGE_VAL};
    pf_gap_interval v;
    pf_gap_shrink_in(ref, eff, B, t_interval, seed, &all, w, &v);
    g->lo = v.lo, g->hi = v.hi;
    int nc = 0;
    for (int k = 0; k < ref->hc->ncurves; k++)
        nc += ref->hc->c[k].n > 0;
    if (nc >= 2 && nc < (t_interval ? PF_GAP_T_MIN : PF_GAP_PCT_MIN))
        snprintf(g->note, sizeof g->note, "too few held-out curves (%d) to bound the shrink: "
                 "%s needs %d", nc, t_interval ? "INTERVAL=T" : "the percentile interval",
                 t_interval ? PF_GAP_T_MIN : PF_GAP_PCT_MIN);
    g->shrink = w ? v.shrink : ref->rmse / eff->rmse;
}

void pf_gap_leverage(pf_gap_fitted *m)
{
    m->nlev = 0;
    if (!m->by_specimen || m->validate || m->hc->ncurves > PF_GAP_MAX_FOLDS)
        return;
    double props[256];
    char err[256];
    for (int j = 0; j < m->hc->ncurves; j++) {
        const pf_curve *c = &m->hc->c[j];
        const double *p = m->pred[j];
        double *y = malloc(((size_t)c->n + 1) * sizeof *y), num = 0, den = 0;
        pf_gap_props_on(&m->fc, &m->fc, m->all.p, c, props);
        if (!y || !p || m->fc.model->eval(m->fc.model_ctx, props, c, y, err, sizeof err)) {
            free(y);
            return;
        }
        /* pall - ploo = P_kk (y - ploo) for a linear fit of hat P: the
         * share of the held-out residual the fit to every curve follows */
        for (int i = 0; i < c->n; i++)
            num += (y[i] - p[i]) * (c->y[i] - p[i]), den += (c->y[i] - p[i]) * (c->y[i] - p[i]);
        m->lev[j] = den > 0 ? num / den : 0.0;
        free(y);
    }
    m->nlev = m->hc->ncurves;
}
