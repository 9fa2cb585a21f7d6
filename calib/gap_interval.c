/* The shrink factor's 90 % interval: a percentile bootstrap over the
 * held-out curves (clusters), the fitted models held fixed.  It holds the
 * test-data sampling of the shrink only, not the refits' (docs/gap.md,
 * "Intervals"). */
#include "gap_int.h"

#include <math.h>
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

static void cluster(const pf_gap_fitted *ref, const pf_gap_fitted *eff, int B,
                    unsigned long long st, const pf_gap_regime *q, double *const *w,
                    const int *idx, int nc, pf_gap_interval *out)
{
    double *s = malloc((size_t)B * sizeof *s);
    for (int b = 0; s && b < B; b++) {
        double br = 0, be = 0;
        long n = 0;
        for (int k = 0; k < nc; k++) {
            int j = idx[(int)(pf_fit_uniform(&st) * nc)];
            const double *wj = w ? w[j] : NULL;
            br += sse_in(ref->pred[j], &ref->hc->c[j], wj, q->lo, q->hi, &n);
            be += sse_in(eff->pred[j], &eff->hc->c[j], wj, q->lo, q->hi, &n);
        }
        s[b] = be > 0 ? sqrt(br / be) : HUGE_VAL;
    }
    if (s)
        pf_gap_percentiles(s, B, &out->lo, &out->hi);
    free(s);
}

void pf_gap_shrink_in(const pf_gap_fitted *ref, const pf_gap_fitted *eff, int B,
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
        if ((isnan(q->cond) || c->cond[0] == q->cond) && n > 0)
            idx[nc++] = k, sr += r, se += sse_in(eff->pred[k], c, wk, q->lo, q->hi, &n);
    }
    out->shrink = nc && se > 0 ? sqrt(sr / se) : NAN;
    out->lo = out->hi = out->shrink;
    unsigned long long st = 0x2545F4914F6CDD1DULL ^ seed;
    if (nc)
        cluster(ref, eff, B, st, q, w, idx, nc, out);
    free(idx);
}

void pf_gap_shrink(const pf_gap_fitted *ref, const pf_gap_fitted *eff, int B,
                   unsigned long seed, double *const *w, pf_gap_effect *g)
{
    const pf_gap_regime all = {.cond = NAN, .lo = -HUGE_VAL, .hi = HUGE_VAL};
    pf_gap_interval v;
    pf_gap_shrink_in(ref, eff, B, seed, &all, w, &v);
    g->lo = v.lo, g->hi = v.hi;
    g->shrink = w ? v.shrink : ref->rmse / eff->rmse;
}
