/* WHERE: the noise floor, the regimes, the parameter drift. */
#include "calib/gap_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double interp(const pf_curve *c, double x)
{
    return pf_fit_interp(c->x, c->y, c->n, x);
}

int pf_gap_replicates(const pf_curves *cs, const pf_curve *a, const pf_curve *b)
{
    for (int k = 0; k < cs->ncond; k++)
        if (a->cond[k] != b->cond[k])
            return 0;
    return 1;
}

/* Whether curve c of cs covers x and belongs to condition cond (of the
 * condition the plan holds out: cs->hold). */
static int covers(const pf_curves *cs, const pf_curve *c, double cond, double x)
{
    return c->cond[cs->hold] == cond && c->n >= 2 && x >= c->x[0] && x <= c->x[c->n - 1];
}

/* The replicate scatter of condition `cond` on [lo, hi]: the pooled standard
 * deviation within its replicate groups on a 25-point grid, RMS over the grid. */
double pf_gap_noise(const pf_curves *cs, double cond, double lo, double hi)
{
    double s = 0;
    int m = 0;
    for (int g = 0; g < 25; g++) {
        double x = lo + (hi - lo) * (g + 0.5) / 25, ss = 0;
        int dof = 0;
        for (int k = 0; k < cs->ncurves; k++) {
            const pf_curve *c = &cs->c[k];
            int first = 1;
            for (int j = 0; j < k && first; j++)
                first = !(covers(cs, &cs->c[j], cond, x) && pf_gap_replicates(cs, &cs->c[j], c));
            if (!covers(cs, c, cond, x) || !first)
                continue;
            double sum = 0, sum2 = 0;
            int n = 0;
            for (int j = k; j < cs->ncurves; j++)
                if (covers(cs, &cs->c[j], cond, x) && pf_gap_replicates(cs, &cs->c[j], c)) {
                    double y = interp(&cs->c[j], x);
                    sum += y, sum2 += y * y, n++;
                }
            if (n > 1)
                ss += sum2 - sum * sum / n, dof += n - 1;
        }
        if (dof > 0)
            s += ss / dof, m++;
    }
    return m ? sqrt(s / m) : NAN;
}

static void regime_stats(pf_gap_regime *g, const pf_curves *cs, double *const *model)
{
    double se = 0, sb = 0, ac = 0;
    int nac = 0;
    g->n = 0;
    for (int k = 0; k < cs->ncurves; k++) {
        const pf_curve *c = &cs->c[k];
        if (c->cond[cs->hold] != g->cond)
            continue;
        double rs[2048], mean = 0;
        int nr = 0;
        for (int i = 0; i < c->n; i++)
            if (c->x[i] >= g->lo && c->x[i] < g->hi && nr < 2048) {
                double r = model[k][i] - c->y[i];
                se += r * r, sb += r, rs[nr++] = r, mean += r;
            }
        g->n += nr;
        if (nr > 2) {
            mean /= nr;
            double num = 0, den = 0;
            for (int i = 0; i < nr; i++) {
                den += (rs[i] - mean) * (rs[i] - mean);
                if (i + 1 < nr)
                    num += (rs[i] - mean) * (rs[i + 1] - mean);
            }
            if (den > 0)
                ac += num / den, nac++;
        }
    }
    g->bias = g->n ? sb / g->n : NAN;
    g->rmse = g->n ? sqrt(se / g->n) : NAN;
    g->autocorr = nac ? ac / nac : NAN;
}

/* Distinct values of the held-out condition (cs->hold) in curve order. */
int pf_gap_conditions(const pf_curves *cs, double *v, int max)
{
    int n = 0;
    for (int k = 0; k < cs->ncurves; k++) {
        int seen = 0;
        for (int j = 0; j < n; j++)
            seen |= v[j] == cs->c[k].cond[cs->hold];
        if (!seen && n < max)
            v[n++] = cs->c[k].cond[cs->hold];
    }
    return n;
}

/* Points of cs in condition cond and [lo, hi). */
static int points_in(const pf_curves *cs, double cond, double lo, double hi)
{
    int m = 0;
    for (int k = 0; k < cs->ncurves; k++)
        for (int i = 0; cs->c[k].cond[cs->hold] == cond && i < cs->c[k].n; i++)
            m += cs->c[k].x[i] >= lo && cs->c[k].x[i] < hi;
    return m;
}

void pf_gap_noise_regimes(pf_gap_state *g)
{
    const pf_curves *cs = &g->base.fc.curves;
    double nsum = 0;
    long npts = 0;
    g->nreg = 0;
    for (int c = 0; c < g->ncond; c++)
        for (int p = 0; p + 1 < g->plan->nedges; p++) {
            pf_gap_regime *q = &g->reg[g->nreg++];
            memset(q, 0, sizeof *q);
            q->cond = g->cond[c], q->lo = g->plan->edges[p], q->hi = g->plan->edges[p + 1];
            q->n = points_in(cs, q->cond, q->lo, q->hi);
            q->noise = g->plan->noise_floor > 0 ? g->plan->noise_floor
                                                 : pf_gap_noise(cs, q->cond, q->lo, q->hi);
            if (isfinite(q->noise))
                nsum += q->noise * q->noise * q->n, npts += q->n;
        }
    g->noise2 = npts ? nsum / npts : NAN;
    g->floor_pooled = g->noise2 > 0 ? sqrt(g->noise2) : 0.0;
    g->nfloored = g->nfloor = 0;
    for (int k = 0; k < cs->ncurves; k++)
        for (int i = 0; i < cs->c[k].n; i++, g->nfloor++)
            g->nfloored += fabs(cs->c[k].y[i]) < pf_gap_floor(g, &cs->c[k], cs->c[k].x[i]);
}

double pf_gap_floor(const void *ctx, const pf_curve *c, double x)
{
    const pf_gap_state *g = ctx;
    for (int r = 0; r < g->nreg; r++) {
        const pf_gap_regime *q = &g->reg[r];
        if (c->cond[g->base.fc.curves.hold] == q->cond && x >= q->lo && x < q->hi &&
            q->noise > 0)
            return q->noise;
    }
    return g->floor_pooled;
}

/* WHERE: the base fitted on every curve, per condition and phase (the
 * regimes and their noise from pf_gap_noise_regimes). */
int pf_gap_where(pf_gap_state *g, char *err, size_t errlen)
{
    pf_fit_case *fc = &g->base.fc;
    pf_curves *cs = &fc->curves;
    pf_fit_result r;
    if (pf_gap_fit_subset(fc, NAN, 0, &r, err, errlen))
        return -1;
    double **model = calloc((size_t)cs->ncurves, sizeof *model), props[256];
    int rc = model ? 0 : -1;
    for (int k = 0; rc == 0 && k < cs->ncurves; k++) {
        model[k] = calloc((size_t)cs->c[k].n + 1, sizeof(double));
        pf_fit_case_props(fc, r.p, &cs->c[k], props);
        rc = model[k] ? fc->model->eval(fc->model_ctx, props, &cs->c[k], model[k], err, errlen)
                      : -1;
    }
    for (int q = 0; rc == 0 && q < g->nreg; q++)
        regime_stats(&g->reg[q], cs, model);
    for (int k = 0; model && k < cs->ncurves; k++)
        free(model[k]);
    free(model);
    /* Parameter drift: the base fitted to each condition alone. */
    for (int c = 0; rc == 0 && c < g->ncond; c++)
        rc = pf_gap_fit_subset(fc, g->cond[c], 1, &g->drift[c], err, errlen);
    return rc;
}

/* The mean-square replicate noise of a set of curves over the regimes,
 * weighted by their points (the floor the held-out errors are set against). */
double pf_gap_pooled_noise2(const pf_curves *cs, const pf_gap_plan *p)
{
    double v[64], s = 0;
    long n = 0;
    int nc = pf_gap_conditions(cs, v, 64);
    for (int c = 0; c < nc; c++)
        for (int e = 0; e + 1 < p->nedges; e++) {
            double noise = p->noise_floor > 0 ? p->noise_floor
                                               : pf_gap_noise(cs, v[c], p->edges[e],
                                                                 p->edges[e + 1]);
            int m = points_in(cs, v[c], p->edges[e], p->edges[e + 1]);
            if (isfinite(noise))
                s += noise * noise * m, n += m;
        }
    return n ? s / n : NAN;
}

/* WHERE on the validation data: the base's predictions there. */
void pf_gap_where_validation(pf_gap_state *g)
{
    const pf_curves *cs = g->base.hc;
    double v[64];
    int nc = pf_gap_conditions(cs, v, 64);
    for (int c = 0; c < nc; c++)
        for (int p = 0; p + 1 < g->plan->nedges; p++) {
            pf_gap_regime *q = &g->vreg[g->nvreg++];
            q->cond = v[c], q->lo = g->plan->edges[p], q->hi = g->plan->edges[p + 1];
            regime_stats(q, cs, g->base.pred);
            q->noise = g->plan->noise_floor > 0 ? g->plan->noise_floor
                                                 : pf_gap_noise(cs, q->cond, q->lo, q->hi);
        }
}

/* Held-out RMSE of a model inside one regime of the held-out curves. */
double pf_gap_regime_rmse(const pf_gap_fitted *m, double cond, double lo, double hi)
{
    double se = 0;
    long n = 0;
    for (int k = 0; k < m->hc->ncurves; k++) {
        const pf_curve *c = &m->hc->c[k];
        for (int i = 0; c->cond[m->hc->hold] == cond && i < c->n; i++)
            if (c->x[i] >= lo && c->x[i] < hi)
                se += (m->pred[k][i] - c->y[i]) * (m->pred[k][i] - c->y[i]), n++;
    }
    return n ? sqrt(se / n) : NAN;
}

