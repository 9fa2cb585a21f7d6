/* The refit bootstrap (*BOOTSTRAP, REFIT=n): the whole held-out procedure
 * repeated on n resamples of the specimens.
 *
 * Why: the curve bootstrap holds the fitted models fixed, so its interval
 * is for the shrink of these fits on new specimens, and cross-validation
 * estimates that badly: the curves that judge one fold trained the others
 * (Bates, Hastie & Tibshirani, "Cross-validation: what does it estimate and
 * how well does it do it?", JASA 2023).  What leave-one-condition-out does
 * estimate is the procedure's shrink, the expected held-out error of the
 * base over that of the effect when both are fitted on data like these.
 * Resampling the specimens within their replicate groups (the curves that
 * share every condition, so the design stays) and refitting every fold
 * gives that shrink's sampling distribution: the interval is its 5-95 %
 * percentiles.  Resample b is the same for every model (paired).  Costs n
 * times the held-out fits. */
#include "calib/gap_int.h"

#include "driver/io/errbuf.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A resample of cs: each curve replaced by a random member of its replicate
 * group (itself when alone), drawn from st. */
static int resample(const pf_curves *cs, unsigned long long *st, pf_curves *out)
{
    *out = *cs;
    out->c = malloc((size_t)cs->ncurves * sizeof *out->c);
    if (!out->c)
        return -1;
    int *group = malloc((size_t)cs->ncurves * sizeof *group);
    for (int k = 0; group && k < cs->ncurves; k++) {
        int n = 0;
        for (int j = 0; j < cs->ncurves; j++)
            if (pf_gap_replicates(cs, &cs->c[j], &cs->c[k]))
                group[n++] = j;
        out->c[k] = cs->c[group[(int)(pf_fit_uniform(st) * n)]];
    }
    if (!group) {
        free(out->c);
        out->c = NULL;
        return -1;
    }
    free(group);
    return 0;
}

/* Squared errors of on's model with the params p of fc on the curves of cs
 * in condition cond (NAN: all). */
static int sse_on(const pf_fit_case *fc, const pf_fit_case *on, const double *p,
                  const pf_curves *cs, double cond, double *sse, char *err, size_t errlen)
{
    double props[256];
    for (int k = 0; k < cs->ncurves; k++) {
        const pf_curve *c = &cs->c[k];
        if (!isnan(cond) && c->cond[cs->hold] != cond)
            continue;
        double *y = malloc(((size_t)c->n + 1) * sizeof *y);
        pf_gap_props_on(fc, on, p, c, props);
        int rc = y ? on->model->eval(on->model_ctx, props, c, y, err, errlen) : -1;
        if (!y)
            pf_errbuf(err, errlen, "out of memory for a held-out prediction");
        for (int i = 0; rc == 0 && i < c->n; i++)
            *sse += (y[i] - c->y[i]) * (y[i] - c->y[i]);
        free(y);
        if (rc)
            return -1;
    }
    return 0;
}

/* One resample's held-out squared errors, on w: leave one condition out on
 * the resampled curves, or fit all and predict the resampled validation set. */
static int refit_once(pf_gap_fitted *w, unsigned long long st, double *sse, char *err,
                      size_t errlen)
{
    pf_curves all = w->fc.curves, set = {0}, vset = {0};
    if (resample(&all, &st, &set) || (w->validate && resample(&w->vfc.curves, &st, &vset))) {
        pf_errbuf(err, errlen, "out of memory resampling the curves");
        free(set.c);
        return -1;
    }
    w->fc.curves = set;
    *sse = 0;
    pf_fit_result r;
    int rc = 0;
    if (w->validate) {
        rc = pf_gap_fit_subset(&w->fc, NAN, 0, &r, err, errlen);
        if (rc == 0)
            rc = sse_on(&w->fc, &w->vfc, r.p, &vset, NAN, sse, err, errlen);
    } else {
        double v[PF_GAP_MAX_COND];
        int nc = pf_gap_conditions(&set, v, PF_GAP_MAX_COND);
        for (int c = 0; rc == 0 && c < nc; c++)
            if ((rc = pf_gap_fit_subset(&w->fc, v[c], 0, &r, err, errlen)) == 0)
                rc = sse_on(&w->fc, &w->fc, r.p, &set, v[c], sse, err, errlen);
    }
    w->fc.curves = all;
    free(set.c);
    free(vset.c);
    return rc;
}

int pf_gap_refit_begin(pf_gap_fitted *m, int n, char *err, size_t errlen)
{
    m->nrefit = 0;
    if (n <= 0)
        return 0;
    if (!(m->refit = malloc((size_t)n * sizeof *m->refit))) {
        pf_errbuf(err, errlen, "out of memory for %d refits", n);
        return -1;
    }
    m->nrefit = n;
    return 0;
}

int pf_gap_refit_one(pf_gap_fitted *m, pf_gap_fitted *w, int b, unsigned long seed, char *err,
                     size_t errlen)
{
    unsigned long long st = 0xD6E8FEB86659FD93ULL * ((unsigned long long)seed + 1) +
                            0x9E3779B97F4A7C15ULL * (unsigned long long)(b + 1);
    if (refit_once(w, st, &m->refit[b], err, errlen))
        return -1;
    pf_gap_tick(m);
    return 0;
}

int pf_gap_refit_interval(const pf_gap_fitted *ref, const pf_gap_fitted *eff, double *lo,
                          double *hi)
{
    int n = ref->nrefit < eff->nrefit ? ref->nrefit : eff->nrefit;
    double *s = n > 1 ? malloc((size_t)n * sizeof *s) : NULL;
    if (!s)
        return -1;
    for (int b = 0; b < n; b++)
        s[b] = eff->refit[b] > 0 ? sqrt(ref->refit[b] / eff->refit[b]) : HUGE_VAL;
    pf_gap_percentiles(s, n, lo, hi);
    free(s);
    return 0;
}
