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

int pf_gap_in_regime(const pf_curves *cs, const pf_curve *c, const pf_gap_regime *q)
{
    for (int j = 0; !isnan(q->cond) && j < cs->ncond; j++)
        if (c->cond[j] != q->tuple[j])
            return 0;
    return 1;
}

/* Whether curve c of cs covers x and belongs to regime q's conditions. */
static int covers(const pf_curves *cs, const pf_curve *c, const pf_gap_regime *q, double x)
{
    return pf_gap_in_regime(cs, c, q) && c->n >= 2 && x >= c->x[0] && x <= c->x[c->n - 1];
}

/* Whether condition column j takes more than one value on cs's curves. */
static int varies(const pf_curves *cs, int j)
{
    for (int k = 1; k < cs->ncurves; k++)
        if (cs->c[k].cond[j] != cs->c[0].cond[j])
            return 1;
    return 0;
}

/* Curve k's conditions as a regime's (its label: the held-out condition's
 * value, then those of the other columns that vary, ";" between). */
static void tuple_of(const pf_curves *cs, int k, pf_gap_regime *q)
{
    const pf_curve *c = &cs->c[k];
    q->cond = c->cond[cs->hold];
    size_t len = (size_t)snprintf(q->label, sizeof q->label, "%g", q->cond);
    for (int j = 0; j < cs->ncond; j++) {
        q->tuple[j] = c->cond[j];
        if (j != cs->hold && varies(cs, j) && len < sizeof q->label)
            len += (size_t)snprintf(q->label + len, sizeof q->label - len, ";%g", c->cond[j]);
    }
}

int pf_gap_regimes(const pf_curves *cs, const pf_gap_plan *p, pf_gap_regime *q)
{
    double v[PF_GAP_MAX_COND];
    int nv = pf_gap_conditions(cs, v, PF_GAP_MAX_COND), nt = 0, n = 0;
    for (int i = 0; i < nv; i++)
        for (int k = 0; k < cs->ncurves && nt < PF_GAP_MAX_COND; k++) {
            int seen = cs->c[k].cond[cs->hold] != v[i];
            for (int j = 0; j < k && !seen; j++)
                seen = pf_gap_replicates(cs, &cs->c[j], &cs->c[k]);
            if (seen)
                continue;
            nt++;
            for (int e = 0; e + 1 < p->nedges; e++, n++) {
                memset(&q[n], 0, sizeof q[n]);
                tuple_of(cs, k, &q[n]);
                q[n].lo = p->edges[e], q[n].hi = p->edges[e + 1];
            }
        }
    return n;
}

/* The replicate scatter of regime q's conditions on [q->lo, q->hi]: the
 * pooled standard deviation within its replicate groups (one, but for a
 * regime of every condition) on a 25-point grid, RMS over the grid. */
double pf_gap_noise(const pf_curves *cs, const pf_gap_regime *q)
{
    const double lo = q->lo, hi = q->hi;
    double s = 0;
    int m = 0;
    for (int g = 0; g < 25; g++) {
        double x = lo + (hi - lo) * (g + 0.5) / 25, ss = 0;
        int dof = 0;
        for (int k = 0; k < cs->ncurves; k++) {
            const pf_curve *c = &cs->c[k];
            int first = 1;
            for (int j = 0; j < k && first; j++)
                first = !(covers(cs, &cs->c[j], q, x) && pf_gap_replicates(cs, &cs->c[j], c));
            if (!covers(cs, c, q, x) || !first)
                continue;
            double sum = 0, sum2 = 0;
            int n = 0;
            for (int j = k; j < cs->ncurves; j++)
                if (covers(cs, &cs->c[j], q, x) && pf_gap_replicates(cs, &cs->c[j], c)) {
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
        if (!pf_gap_in_regime(cs, c, g))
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

/* Points of cs in regime q. */
static int points_in(const pf_curves *cs, const pf_gap_regime *q)
{
    int m = 0;
    for (int k = 0; k < cs->ncurves; k++)
        for (int i = 0; pf_gap_in_regime(cs, &cs->c[k], q) && i < cs->c[k].n; i++)
            m += cs->c[k].x[i] >= q->lo && cs->c[k].x[i] < q->hi;
    return m;
}

/* A regime's noise: the plan's floor, else its replicate scatter. */
static double noise_of(const pf_curves *cs, const pf_gap_plan *p, const pf_gap_regime *q)
{
    return p->noise_floor > 0 ? p->noise_floor : pf_gap_noise(cs, q);
}

void pf_gap_noise_regimes(pf_gap_state *g)
{
    const pf_curves *cs = &g->base.fc.curves;
    double nsum = 0;
    long npts = 0;
    g->nreg = pf_gap_regimes(cs, g->plan, g->reg);
    for (int r = 0; r < g->nreg; r++) {
        pf_gap_regime *q = &g->reg[r];
        q->n = points_in(cs, q);
        q->noise = noise_of(cs, g->plan, q);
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
        if (pf_gap_in_regime(&g->base.fc.curves, c, q) && x >= q->lo && x < q->hi &&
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
    pf_gap_regime *q = malloc(PF_GAP_MAX_COND * PF_GAP_MAX_PHASES * sizeof *q);
    double s = 0;
    long n = 0;
    for (int r = 0, nr = q ? pf_gap_regimes(cs, p, q) : 0; r < nr; r++) {
        double noise = noise_of(cs, p, &q[r]);
        int m = points_in(cs, &q[r]);
        if (isfinite(noise))
            s += noise * noise * m, n += m;
    }
    free(q);
    return n ? s / n : NAN;
}

/* WHERE on the validation data: the base's predictions there. */
void pf_gap_where_validation(pf_gap_state *g)
{
    const pf_curves *cs = g->base.hc;
    g->nvreg = pf_gap_regimes(cs, g->plan, g->vreg);
    for (int r = 0; r < g->nvreg; r++) {
        regime_stats(&g->vreg[r], cs, g->base.pred);
        g->vreg[r].noise = noise_of(cs, g->plan, &g->vreg[r]);
    }
}

/* Held-out RMSE of a model inside one regime of the held-out curves. */
double pf_gap_regime_rmse(const pf_gap_fitted *m, const pf_gap_regime *q)
{
    double se = 0;
    long n = 0;
    for (int k = 0; k < m->hc->ncurves; k++) {
        const pf_curve *c = &m->hc->c[k];
        for (int i = 0; pf_gap_in_regime(m->hc, c, q) && i < c->n; i++)
            if (c->x[i] >= q->lo && c->x[i] < q->hi)
                se += (m->pred[k][i] - c->y[i]) * (m->pred[k][i] - c->y[i]), n++;
    }
    return n ? sqrt(se / n) : NAN;
}

