/* The plan's models: fitted, predicting their held-out curves, and compared
 * by the shrink of the held-out error. */
#include "calib/gap_int.h"

#include "driver/io/errbuf.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int pf_gap_open(pf_gap_fitted *m, const pf_gap_model *pm, const pf_gap_plan *plan,
                const pf_entries *e, char *err, size_t errlen)
{
    memset(m, 0, sizeof *m);
    m->by_specimen = plan->by_specimen;
    int rc = pf_fit_case_read_window(pm->case_path, e, plan->windowed ? &plan->window : NULL,
                                     &m->fc, err, errlen);
    if (rc == 0)
        rc = pf_gap_plan_hold(plan, &m->fc.curves, pm->case_path, err, errlen);
    if (rc == 0 && pm->validate_path[0]) {
        rc = pf_fit_case_read(pm->validate_path, e, &m->vfc, err, errlen);
        m->validate = rc == 0;
        if (rc == 0)
            rc = pf_gap_plan_hold(plan, &m->vfc.curves, pm->validate_path, err, errlen);
    }
    /* a param fitted on the case's rig is set on the validation rig too */
    for (int k = 0; rc == 0 && m->validate && k < m->fc.nfree; k++) {
        double v;
        if (m->fc.free_rig[k][0] &&
            (!m->vfc.model->rig_get || m->vfc.model->rig_get(m->vfc.model_ctx,
                                                             m->fc.free_rig[k], &v))) {
            pf_errbuf(err, errlen, "%s: its %s rig has no %s, which %s fits under *FREE, RIG",
                      pm->validate_path, m->vfc.model->rig, m->fc.free_rig[k], pm->case_path);
            rc = -1;
        }
    }
    return rc;
}

void pf_gap_props_on(const pf_fit_case *fc, const pf_fit_case *on, const double *p,
                     const pf_curve *c, double *props)
{
    pf_fit_case_props(fc, p, c, props);
    for (int k = 0; on != fc && k < fc->nfree; k++)
        if (fc->free_rig[k][0])   /* checked by pf_gap_open */
            on->model->rig_set(on->model_ctx, fc->free_rig[k], p[k]);
}

void pf_gap_close(pf_gap_fitted *m)
{
    for (int k = 0; m->pred && m->hc && k < m->hc->ncurves; k++)
        free(m->pred[k]);
    free(m->pred);
    free(m->fres);
    free(m->refit);
    pf_fit_case_free(&m->fc);
    if (m->validate)
        pf_fit_case_free(&m->vfc);
}

/* Fits fc on its curves but curve `without` (-1: none) and, unless c is
 * NAN, only those whose condition is c (only) or is not (!only). */
static int fit_some(pf_fit_case *fc, double c, int only, int without, pf_fit_result *res,
                    char *err, size_t errlen)
{
    pf_fit_outcome o;
    pf_curves all = fc->curves, sub = all;
    sub.c = malloc((size_t)all.ncurves * sizeof *sub.c);
    if (!sub.c) {
        pf_errbuf(err, errlen, "out of memory for a subset of the curves");
        return -1;
    }
    sub.ncurves = 0;
    for (int k = 0; k < all.ncurves; k++)
        if (k != without && (isnan(c) || (all.c[k].cond[all.hold] == c) == only))
            sub.c[sub.ncurves++] = all.c[k];
    fc->curves = sub;
    int rc = pf_fit_case_run(fc, 1, &o, err, errlen);
    *res = o.fit;
    pf_fit_outcome_free(fc, &o);
    fc->curves = all;
    free(sub.c);
    return rc;
}

int pf_gap_fit_subset(pf_fit_case *fc, double c, int only, pf_fit_result *res, char *err,
                      size_t errlen)
{
    return fit_some(fc, c, only, -1, res, err, errlen);
}

static double pred_sse(const double *m, const pf_curve *c)
{
    double s = 0;
    for (int i = 0; i < c->n; i++)
        s += (m[i] - c->y[i]) * (m[i] - c->y[i]);
    return s;
}

/* Predicts held-out curve j of m->hc with the params p fitted on w's case
 * (w: m itself or a copy of it, whose model runs the prediction on `on`). */
static int predict(pf_gap_fitted *m, const pf_gap_fitted *w, const pf_fit_case *on,
                   const double *p, int j, char *err, size_t errlen)
{
    const pf_curve *c = &m->hc->c[j];
    double props[256];
    m->pred[j] = calloc((size_t)c->n + 1, sizeof(double));
    pf_gap_props_on(&w->fc, on, p, c, props);
    return m->pred[j] ? on->model->eval(on->model_ctx, props, c, m->pred[j], err, errlen) : -1;
}

int pf_gap_plan_fits(pf_gap_fitted *m, char *err, size_t errlen)
{
    m->identifiable = 1;
    if (m->validate && m->vfc.mat.nprops != m->fc.mat.nprops) {
        pf_errbuf(err, errlen, "%s: the validation case's law has %d props, the case's %d",
                  m->vfc.mat.name, m->vfc.mat.nprops, m->fc.mat.nprops);
        return -1;
    }
    for (int k = 0; !m->validate && !m->by_specimen && k < m->fc.nfree; k++)
        if (!isnan(m->fc.free_cond[k])) {
            pf_errbuf(err, errlen, "%s: a prop free PER CONDITION cannot predict a held-out "
                      "condition", m->fc.mat.name);
            return -1;
        }
    m->hc = m->validate ? &m->vfc.curves : &m->fc.curves;
    m->ncv = m->validate ? 1
             : m->by_specimen ? m->fc.curves.ncurves
                              : pf_gap_conditions(&m->fc.curves, m->cv, PF_GAP_MAX_COND);
    if (!m->validate && !m->by_specimen && m->ncv < 2 && m->fc.nfree > 0) {
        const pf_curves *cs = &m->fc.curves;
        pf_errbuf(err, errlen, "HOLDOUT=CONDITION: the curves have %d value%s of COND%d (%s), "
                  "and a fit without %s has no curve: hold out another condition (*GAP, BY=) "
                  "or one curve at a time (HOLDOUT=SPECIMEN)", m->ncv, m->ncv == 1 ? "" : "s",
                  cs->hold + 1, cs->ncond ? cs->cond_names[cs->hold] : "none given",
                  m->ncv == 1 ? "it" : "them");
        return -1;
    }
    m->nfit = m->ncv + 1;
    m->pred = calloc((size_t)m->hc->ncurves, sizeof *m->pred);
    m->fres = calloc((size_t)m->nfit, sizeof *m->fres);
    if (!m->pred || !m->fres) {
        pf_errbuf(err, errlen, "out of memory for the held-out fits of %d curves",
                  m->hc->ncurves);
        return -1;
    }
    return 0;
}

/* Fold k on w (m or a copy of it): with VALIDATE= fitted on every curve of
 * its case, predicting the validation case's curves (another test of the
 * same law); else leave one condition out, every curve of it predicted by a
 * fit without it; or (HOLDOUT=SPECIMEN) leave one curve out, so that an
 * effect seen in one condition only (a start-up inertia at the fastest
 * speed) is judged on that condition's replicates. */
static int fold_fit(pf_gap_fitted *m, pf_gap_fitted *w, int k, char *err, size_t errlen)
{
    pf_fit_result *r = &m->fres[k];
    int rc = m->validate     ? pf_gap_fit_subset(&w->fc, NAN, 0, r, err, errlen)
             : m->by_specimen ? fit_some(&w->fc, NAN, 0, k, r, err, errlen)
                              : pf_gap_fit_subset(&w->fc, m->cv[k], 0, r, err, errlen);
    const pf_fit_case *on = m->validate ? &w->vfc : &w->fc;
    for (int j = 0; rc == 0 && j < m->hc->ncurves; j++)
        if (m->validate ||
            (m->by_specimen ? j == k : m->hc->c[j].cond[m->hc->hold] == m->cv[k]))
            rc = predict(m, w, on, r->p, j, err, errlen);
    return rc;
}

int pf_gap_fit_one(pf_gap_fitted *m, pf_gap_fitted *w, int k, char *err, size_t errlen)
{
    /* the last: the fit to every curve (its params reported, AIC, BIC) */
    int rc = k < m->ncv ? fold_fit(m, w, k, err, errlen)
                        : pf_gap_fit_subset(&w->fc, NAN, 0, &m->all, err, errlen);
    if (rc == 0)
        pf_gap_tick(m);
    return rc;
}

/* Stable: every param within +-25 % of its mean over the folds. */
static int stable(const pf_gap_fitted *m)
{
    for (int k = 0; k < m->fc.nfree; k++) {
        double lo = HUGE_VAL, hi = -HUGE_VAL, mean = 0;
        for (int f = 0; f < m->nfolds; f++)
            lo = fmin(lo, m->folds[f][k]), hi = fmax(hi, m->folds[f][k]),
            mean += m->folds[f][k] / m->nfolds;
        if (hi - lo > 0.5 * fabs(mean))
            return 0;
    }
    return 1;
}

void pf_gap_heldout_end(pf_gap_fitted *m)
{
    for (int k = 0; k < m->ncv; k++) {
        const pf_fit_result *r = &m->fres[k];
        m->identifiable &= m->fc.nfree == 0 || r->have_covariance;
        if (m->nfolds < PF_GAP_MAX_FOLDS)
            memcpy(m->folds[m->nfolds++], r->p, sizeof r->p);
    }
    /* AIC and BIC of the fit to every curve from the mean square of its
     * scaled residuals (the case's measure): n ln f + 2k, n ln f + k ln n */
    long n = 0;
    for (int k = 0; k < m->fc.curves.ncurves; k++)
        n += m->fc.curves.c[k].n;
    int k = m->fc.nfree;
    m->aic = n * log(m->all.f) + 2.0 * k;
    m->bic = n * log(m->all.f) + k * log((double)n);
    double s = 0;
    long np = 0;
    for (int j = 0; j < m->hc->ncurves; j++)
        s += pred_sse(m->pred[j], &m->hc->c[j]), np += m->hc->c[j].n;
    m->rmse = sqrt(s / np);
    m->nparams = m->fc.nfree;
    m->stable = stable(m);
    pf_gap_leverage(m);
}
