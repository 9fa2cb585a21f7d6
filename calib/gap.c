/* The diagnosis: every model's held-out fits (two threads), then the
 * search of verdicts, rung by rung over the paths it keeps (docs/gap.md). */
#include "calib/gap_int.h"

#include "driver/hosts/abqerr.h"
#include "driver/io/errbuf.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

/* ---- held-out fits, the effects dealt to two threads -------------------- */

/* A model of the plan opened, its RSSN fits floored at the noise of the
 * base's regimes (known before any fit: pf_gap_noise_regimes). */
static int open_model(pf_gap_state *g, pf_gap_fitted *m, const pf_gap_model *pm,
                      const pf_entries *e, char *err, size_t errlen)
{
    int rc = pf_gap_open(m, pm, g->plan, e, err, errlen);
    m->fc.floor = pf_gap_floor, m->fc.floor_ctx = g;
    m->name = pm->name;
    m->meter = g->meter.line.out ? &g->meter : NULL;
    return rc;
}

void pf_gap_tick(const pf_gap_fitted *m)
{
    if (!m->meter)
        return;
    pthread_mutex_lock(&m->meter->lock);
    pf_progress_step(&m->meter->line, m->meter->line.done + 1, m->name);
    pthread_mutex_unlock(&m->meter->lock);
}

/* The held-out fits a model of the plan makes (as pf_gap_fit_one and
 * pf_gap_refit_one tick them): its folds, the fit to every curve, the refits. */
static long model_fits(const pf_gap_state *g)
{
    const pf_gap_fitted *b = &g->base;
    long folds = b->validate ? 1 : b->by_specimen ? b->fc.curves.ncurves : g->ncond;
    return folds + 1 + g->plan->refit;
}

/* One held-out fit of a model: its fit k (k < m->nfit), else its refit
 * k - m->nfit.  Every fit is a task, so that the two threads share the
 * folds of one model too (the ladder's last rung has one). */
typedef struct {
    pf_gap_fitted *m;
    const pf_gap_model *pm;
    int k;
} fit_task;

typedef struct {
    pf_gap_state *g;
    const pf_entries *e;
    fit_task *task;
    int ntask, next, failed;
    pthread_mutex_t lock;
    char err[1024];
} fit_pool;

/* A thread's own copy of the model whose fits it runs: a case's model
 * keeps state (its runs' cache, the rig's params), so none is shared. */
typedef struct {
    const pf_gap_fitted *of;
    pf_gap_fitted w;
} fit_copy;

static int run_task(fit_pool *fp, const fit_task *t, fit_copy *c, char *err, size_t errlen)
{
    if (c->of != t->m) {
        if (c->of)
            pf_gap_close(&c->w);
        c->of = NULL;
        int rc = open_model(fp->g, &c->w, t->pm, fp->e, err, errlen);
        if (rc) {
            pf_gap_close(&c->w);
            return rc;
        }
        c->of = t->m;
    }
    return t->k < t->m->nfit
               ? pf_gap_fit_one(t->m, &c->w, t->k, err, errlen)
               : pf_gap_refit_one(t->m, &c->w, t->k - t->m->nfit, fp->g->plan->seed, err, errlen);
}

static void *fit_worker(void *arg)
{
    fit_pool *fp = arg;
    fit_copy c = {0};
    pf_abqerr_set_quiet(1);   /* per thread: trial props the law refuses are bad points */
    for (;;) {
        pthread_mutex_lock(&fp->lock);
        int i = fp->failed ? fp->ntask : fp->next++;
        pthread_mutex_unlock(&fp->lock);
        if (i >= fp->ntask)
            break;
        char err[1024] = "";
        const fit_task *t = &fp->task[i];
        if (run_task(fp, t, &c, err, sizeof err)) {
            pthread_mutex_lock(&fp->lock);
            if (!fp->failed && t->m == &fp->g->base)
                snprintf(fp->err, sizeof fp->err, "%s", err);
            else if (!fp->failed)
                snprintf(fp->err, sizeof fp->err, "%s: %s", t->pm->name, err);
            fp->failed = 1;
            pthread_mutex_unlock(&fp->lock);
        }
    }
    if (c.of)
        pf_gap_close(&c.w);
    return NULL;
}

/* Model m of the plan (pm) opened when not yet (open) and its fits set
 * out: 0, or -1 with the message in fp. */
static int plan_model(fit_pool *fp, pf_gap_fitted *m, const pf_gap_model *pm, int open)
{
    char err[1024] = "";
    int rc = open ? open_model(fp->g, m, pm, fp->e, err, sizeof err) : 0;
    if (rc == 0)
        rc = pf_gap_plan_fits(m, err, sizeof err);
    if (rc == 0)
        rc = pf_gap_refit_begin(m, fp->g->plan->refit, err, sizeof err);
    if (rc && m == &fp->g->base)
        snprintf(fp->err, sizeof fp->err, "%s", err);
    else if (rc)
        snprintf(fp->err, sizeof fp->err, "%s: %s", pm->name, err);
    fp->failed |= rc != 0;
    return rc;
}

/* m's fit to every curve (its last, the longest) first, then its folds and
 * refits: a rung of one model does not end on that fit alone on one thread
 * while the other idles.  Each fit writes its own slot: the order changes
 * no result. */
static void add_tasks(fit_pool *fp, pf_gap_fitted *m, const pf_gap_model *pm)
{
    fp->task[fp->ntask++] = (fit_task){m, pm, m->nfit - 1};
    for (int k = 0; k < m->nfit + m->nrefit; k++)
        if (k != m->nfit - 1)
            fp->task[fp->ntask++] = (fit_task){m, pm, k};
}

static void run_pool(fit_pool *fp)
{
    pthread_t t[2];
    int n = 0;
    for (; n < 2 && pthread_create(&t[n], NULL, fit_worker, fp) == 0; n++)
        ;
    if (n == 0)
        fit_worker(fp);
    for (int k = 0; k < n; k++)
        pthread_join(t[k], NULL);
}

/* The held-out fits of the base (with_base; it is open) and of effects
 * from..neffects-1 of the plan, every fit a task for two threads. */
static int fit_models(pf_gap_state *g, const pf_entries *e, int with_base, int from, char *err,
                      size_t errlen)
{
    const pf_gap_plan *p = g->plan;
    fit_pool fp = {g, e, NULL, 0, 0, 0, PTHREAD_MUTEX_INITIALIZER, ""};
    g->meter.line.total += (p->neffects - from) * model_fits(g);   /* before the threads */
    g->neff = p->neffects;
    long ntask = 0;
    if (with_base && plan_model(&fp, &g->base, &p->base, 0) == 0)
        ntask += g->base.nfit + g->base.nrefit;
    for (int i = from; !fp.failed && i < p->neffects; i++)
        if (plan_model(&fp, &g->eff[i], &p->effects[i], 1) == 0)
            ntask += g->eff[i].nfit + g->eff[i].nrefit;
    if (!fp.failed && !(fp.task = malloc((size_t)ntask * sizeof *fp.task))) {
        snprintf(fp.err, sizeof fp.err, "gap: out of memory for %ld held-out fits", ntask);
        fp.failed = 1;
    }
    if (!fp.failed) {
        if (with_base)
            add_tasks(&fp, &g->base, &p->base);
        for (int i = from; i < p->neffects; i++)
            add_tasks(&fp, &g->eff[i], &p->effects[i]);
        run_pool(&fp);
    }
    free(fp.task);
    if (with_base && !fp.failed)
        pf_gap_heldout_end(&g->base);
    for (int i = from; !fp.failed && i < g->neff; i++) {
        pf_gap_heldout_end(&g->eff[i]);
        if (g->eff[i].hc->ncurves != g->base.hc->ncurves ||
            g->eff[i].validate != g->base.validate) {
            snprintf(fp.err, sizeof fp.err, "%s: not the same held-out curves as the base",
                     p->effects[i].case_path);
            fp.failed = 1;
        }
    }
    if (fp.failed)
        pf_errbuf(err, errlen, "%s", fp.err);
    return fp.failed ? -1 : 0;
}

/* ---- the ladder -------------------------------------------------------- */

static int accepted(const pf_gap_effect *e)
{
    return strcmp(e->verdict, "accepted") == 0;
}

static const pf_gap_fitted *model(const pf_gap_state *g, int ref)
{
    return ref < 0 ? &g->base : &g->eff[ref];
}

/* The regimes of the held-out curves: their condition tuples x the plan's
 * phases. */
static void held_regimes(pf_gap_state *g)
{
    g->nhreg = pf_gap_regimes(g->base.hc, g->plan, g->hreg);
    for (int r = 0; r < g->nhreg; r++) {
        pf_gap_regime *q = &g->hreg[r];
        q->rmse = pf_gap_regime_rmse(&g->base, q);
        q->noise = g->plan->noise_floor > 0 ? g->plan->noise_floor : pf_gap_noise(g->base.hc, q);
    }
}

/* POOL=NOISE: each held-out point weighted by 1 / its regime's noise^2 (the
 * pooled noise outside every regime), so no condition dominates the pooled
 * shrink by the size of its response. */
static int noise_weights(pf_gap_state *g, char *err, size_t errlen)
{
    const pf_curves *hc = g->base.hc;
    if (!g->plan->pool_noise)
        return 0;
    if (!(g->w = calloc((size_t)hc->ncurves, sizeof *g->w))) {
        pf_errbuf(err, errlen, "gap: out of memory for the POOL=NOISE weights of %d curves "
                  "(%zu bytes)", hc->ncurves, (size_t)hc->ncurves * sizeof *g->w);
        return -1;
    }
    for (int k = 0; k < hc->ncurves; k++) {
        const pf_curve *c = &hc->c[k];
        if (!(g->w[k] = malloc(((size_t)c->n + 1) * sizeof(double)))) {
            pf_errbuf(err, errlen, "gap: out of memory for the POOL=NOISE weights of curve '%s' "
                      "(%d points, %zu bytes)", c->id, c->n, ((size_t)c->n + 1) * sizeof(double));
            return -1;
        }
        for (int i = 0; i < c->n; i++) {
            double n2 = g->noise2;
            for (int r = 0; r < g->nhreg; r++)
                if (pf_gap_in_regime(hc, c, &g->hreg[r]) && c->x[i] >= g->hreg[r].lo &&
                    c->x[i] < g->hreg[r].hi && g->hreg[r].noise > 0)
                    n2 = g->hreg[r].noise * g->hreg[r].noise;
            if (!(n2 > 0) || !isfinite(n2)) {
                pf_errbuf(err, errlen, "POOL=NOISE: no noise for held-out curve %s at x = %g "
                          "(no replicates there and no *NOISE, FLOOR=)", c->id, c->x[i]);
                return -1;
            }
            g->w[k][i] = 1.0 / n2;
        }
    }
    return 0;
}

static void free_weights(pf_gap_state *g)
{
    for (int k = 0; g->w && k < g->base.hc->ncurves; k++)
        free(g->w[k]);
    free(g->w);
}

/* A pooled verdict can hide a local gain: say where an effect that is not
 * accepted overall is accepted regime by regime. */
static void note_regimes(pf_gap_state *g, int i)
{
    pf_gap_effect *e = &g->ge[i];
    if (e->rung == 0 || strcmp(e->verdict, "accepted") == 0 || e->note[0])
        return;
    size_t len = 0;
    for (int r = 0; r < g->nhreg && len < sizeof e->note; r++)
        if (strcmp(e->regime[r].verdict, "accepted") == 0)
            len += (size_t)snprintf(e->note + len, sizeof e->note - len, "%s%s/%g-%g (%.2f)",
                                    len ? ", " : "accepted regime by regime in ",
                                    g->hreg[r].label, g->hreg[r].lo, g->hreg[r].hi,
                                    e->regime[r].shrink);
}

/* The same test as the pooled verdict, regime by regime; "worse" is its
 * mirror image (a shrink below 1/1.2 with the interval below 1). */
static void judge_regimes(pf_gap_state *g, int i, const pf_gap_fitted *ref)
{
    for (int r = 0; r < g->nhreg; r++) {
        pf_gap_interval *v = &g->ge[i].regime[r];
        pf_gap_shrink_in(ref, &g->eff[i], g->plan->bootstrap, g->plan->boot_t,
                         g->plan->seed + 97u * (unsigned)r,
                         &g->hreg[r], NULL, v);   /* one noise per regime: no weights */
        v->verdict = (v->lo > 1.0 && v->shrink > 1.2)         ? "accepted"
                     : (v->hi < 1.0 && v->shrink < 1.0 / 1.2) ? "worse"
                                                             : "-";
    }
}

/* The effects of one rung that name ref in AFTER= (none: rung 1, against
 * the base), judged against it. */
static void rung(pf_gap_state *g, int level, int ref)
{
    const pf_gap_plan *p = g->plan;
    const char *after = ref < 0 ? "" : p->effects[ref].name;
    double gap_base = fmax(0.0, g->base.rmse * g->base.rmse - g->noise2);
    for (int i = 0; i < g->neff; i++) {
        if (g->ge[i].rung || strcasecmp(p->effects[i].after, after) != 0)
            continue;
        pf_gap_effect *e = &g->ge[i];
        e->rung = level, e->ref = ref;
        pf_gap_shrink(model(g, ref), &g->eff[i], p->bootstrap, p->boot_t, p->seed + (unsigned)i,
                      g->w, e);
        if (p->refit && pf_gap_refit_interval(model(g, ref), &g->eff[i], &e->lo, &e->hi))
            e->lo = e->hi = NAN;
        judge_regimes(g, i, model(g, ref));
        double ge = fmax(0.0, g->eff[i].rmse * g->eff[i].rmse - g->noise2);
        e->fraction = gap_base > 0 ? 1.0 - ge / gap_base : 0.0;
        double rr = model(g, ref)->rmse, re = g->eff[i].rmse;
        e->size = g->noise2 > 0 ? sqrt(fmax(0.0, rr * rr - re * re) / g->noise2) : NAN;
        e->verdict = (e->lo > 1.0 && e->shrink > 1.2) ? "accepted" : "not supported";
        if (accepted(e) && !g->eff[i].identifiable)
            e->verdict = "not identifiable";
    }
}

/* Prefer simpler: a simpler accepted effect of the rung, judged against the
 * same model, reaching this one's shrink. */
static void prefer_simpler(pf_gap_state *g, int level)
{
    for (int i = 0; i < g->neff; i++)
        for (int j = 0; g->ge[i].rung == level && accepted(&g->ge[i]) && j < g->neff; j++)
            if (j != i && g->ge[j].rung == level && g->ge[j].ref == g->ge[i].ref &&
                accepted(&g->ge[j]) && g->eff[j].nparams < g->eff[i].nparams &&
                g->ge[j].hi >= g->ge[i].shrink)
                g->ge[i].verdict = "prefer simpler";
}

/* The paths the search keeps: the accepted effects of the rung that the
 * held-out curves cannot tell from the best one (its shrink against them
 * has an interval reaching 1), at most PF_GAP_PATHS, best first, into
 * beam; their count.  A near tie is not settled by the order of a greedy
 * climb: a modifier may help the runner-up more (docs/gap.md). */
static int keep_paths(const pf_gap_state *g, int level, int beam[PF_GAP_PATHS])
{
    int n = 0;
    for (int i = 0; i < g->neff; i++) {
        if (g->ge[i].rung != level || !accepted(&g->ge[i]))
            continue;
        int k = n < PF_GAP_PATHS ? n++ : PF_GAP_PATHS;
        for (; k > 0 && g->eff[i].rmse < g->eff[beam[k - 1]].rmse; k--)
            if (k < PF_GAP_PATHS)
                beam[k] = beam[k - 1];
        if (k < PF_GAP_PATHS)
            beam[k] = i;
    }
    int kept = n ? 1 : 0;
    for (int k = 1; k < n; k++) {
        pf_gap_effect *tie = malloc(sizeof *tie);   /* its regimes are large */
        if (!tie)
            break;   /* the greedy path alone */
        pf_gap_shrink(&g->eff[beam[k]], &g->eff[beam[0]], g->plan->bootstrap, g->plan->boot_t,
                      g->plan->seed + 31u * (unsigned)beam[k], g->w, tie);
        if (!(tie->lo > 1.0))
            beam[kept++] = beam[k];
        free(tie);
    }
    return kept;
}

/* The size from which the twins recover an effect that frees the rig
 * parameter or the law's prop `name` (a prop: of a law whose material name
 * starts with `law`; docs/gap.md, "Detectable sizes": every twin above it
 * accepted); an effect that frees none of them is set against
 * PF_GAP_DETECTABLE, the size from which every family's are. */
static const struct {
    const char *law, *name, *what;
    double size;
} DETECTS[] = {
    {NULL, "PHI0", "a rotation zero offset", PF_GAP_DETECT_ZERO},
    {NULL, "MDRIFT", "a moment drift", PF_GAP_DETECT_DRIFT},
    {NULL, "J", "the drive inertia", PF_GAP_DETECT_INERTIA},
    {NULL, "MF", "a fixture friction", PF_GAP_DETECT_FRICTION},
    {NULL, "CDRIVE", "a drive compliance", PF_GAP_DETECT_COMPLIANCE},
    {NULL, "QG", "a shear-stiffness temperature", PF_GAP_DETECT_WOVEN_STIFFNESS},
    {NULL, "DGLOCK", "a locking-angle temperature", PF_GAP_DETECT_WOVEN_LOCKING},
    {NULL, "OFFSET", "a pivot offset", PF_GAP_DETECT_NEVER},
    {"PF_BEND_VK", "mc", "a shear thinning", PF_GAP_DETECT_THINNING},
    {"PF_WOVEN", "tauf", "an inter-yarn friction", PF_GAP_DETECT_WOVEN_FRICTION},
    {"PF_WOVEN", "eta", "a matrix viscosity", PF_GAP_DETECT_WOVEN_RATE},
    {"PF_WOVEN", "qv", "a viscosity temperature", PF_GAP_DETECT_WOVEN_TEMPERATURE},
    {"PF_FRIC", "ETA", "an interface viscous term", PF_GAP_DETECT_FRIC_VISCOUS},
    {"PF_FRIC", "DMU", "a Stribeck term", PF_GAP_DETECT_FRIC_STRIBECK},
    {"PF_FRIC", "QMU", "an interface temperature", PF_GAP_DETECT_FRIC_TEMPERATURE},
};

/* Whether param k of fc is entry d of DETECTS. */
static int detects(const pf_fit_case *fc, int k, size_t d)
{
    if (!DETECTS[d].law)
        return fc->free_rig[k][0] && strcasecmp(fc->free_rig[k], DETECTS[d].name) == 0;
    size_t n = strlen(DETECTS[d].law);
    return !fc->free_rig[k][0] && strcmp(fc->names[k], DETECTS[d].name) == 0 &&
           strncasecmp(fc->mat.name, DETECTS[d].law, n) == 0 &&
           (fc->mat.name[n] == '\0' || fc->mat.name[n] == '_');
}

/* The detectable size of effect i and what it is (NULL: the general one):
 * the first rig parameter or prop it frees that the model it was judged
 * against does not. */
static double detectable(const pf_gap_state *g, int i, const char **what)
{
    const pf_fit_case *fc = &g->eff[i].fc, *rc = &model(g, g->ge[i].ref)->fc;
    *what = NULL;
    for (int k = 0; k < fc->nfree; k++) {
        int inref = 0;
        for (int j = 0; j < rc->nfree; j++)
            inref |= strcmp(rc->free_rig[j], fc->free_rig[k]) == 0 &&
                     strcmp(rc->names[j], fc->names[k]) == 0;
        for (size_t d = 0; !inref && d < sizeof DETECTS / sizeof *DETECTS; d++)
            if (detects(fc, k, d))
                return *what = DETECTS[d].what, DETECTS[d].size;
    }
    return PF_GAP_DETECTABLE;
}

/* Why an effect is not supported: too small for the design to tell, or
 * large enough and still not borne out; the size is set against the one
 * from which the twins recover hidden effects (detectable). */
static void detection(pf_gap_state *g, int i)
{
    pf_gap_effect *e = &g->ge[i];
    /* no interval (too few curves: the note says so): nothing was judged */
    if (e->rung == 0 || strcmp(e->verdict, "not supported") != 0 || isnan(e->lo))
        return;
    const char *what;
    e->detectable = detectable(g, i, &what);
    char who[64];   /* "the twins detect[ a zero offset]" */
    snprintf(who, sizeof who, "the twins detect%s%s", what ? " " : "", what ? what : "");
    if (isnan(e->size))
        snprintf(e->detect, sizeof e->detect, "no noise to size it against (no replicates "
                 "and no *NOISE, FLOOR=)");
    else if (g->eff[i].rmse > model(g, e->ref)->rmse)
        snprintf(e->detect, sizeof e->detect, "not a matter of detection: it does worse on the "
                 "held-out curves than what it was judged against");
    else if (isinf(e->detectable))
        snprintf(e->detect, sizeof e->detect, "not identifiable on this design: size %.2f; "
                 "no size detects %s (the law's parameters take it up; docs/gap.md)", e->size,
                 what);
    else if (e->size < e->detectable)
        snprintf(e->detect, sizeof e->detect, "below what the design detects: size %.2f (the "
                 "held-out error it removes over the noise); %s from %g", e->size, who,
                 e->detectable);
    else
        snprintf(e->detect, sizeof e->detect, "not for want of detection: size %.2f, above "
                 "the %g %s from; the held-out curves do not bear it out", e->size,
                 e->detectable, who);
}

/* Rung-1 effects that a rung-2 combination (ADDS=) sheds light on. */
static void confounding(pf_gap_state *g)
{
    const pf_gap_plan *p = g->plan;
    if (g->nladder == 0)
        return;
    int top = g->ladder[0];
    for (int c = 0; c < g->neff; c++) {
        if (g->ge[c].rung != 2 || g->ge[c].ref != top || !p->effects[c].adds[0])
            continue;
        for (int b = 0; b < g->neff; b++) {
            if (b == top || g->ge[b].rung != 1 ||
                strcasecmp(p->effects[b].name, p->effects[c].adds) != 0)
                continue;
            pf_gap_effect *eb = &g->ge[b];
            if (accepted(eb) && !accepted(&g->ge[c])) {
                eb->verdict = "confounded";
                snprintf(eb->note, sizeof eb->note, "confounded with %s: it adds nothing on "
                         "top of it%s%s", p->effects[top].name,
                         p->effects[b].separate[0] ? "; to separate them: " : "",
                         p->effects[b].separate);
            } else if (!accepted(eb) && accepted(&g->ge[c])) {
                snprintf(eb->note, sizeof eb->note, "not supported alone, but accepted on top "
                         "of %s (masked by the larger effect)", p->effects[top].name);
            }
        }
    }
}

static int planned(const pf_gap_plan *p, const char *after, const char *adds)
{
    for (int i = 0; i < p->neffects; i++)
        if (strcasecmp(p->effects[i].after, after) == 0 &&
            strcasecmp(p->effects[i].adds, adds) == 0)
            return 1;
    return 0;
}

/* The next rung's compositions on a path the search keeps: its effect b
 * plus every modifier (RIG) of rung 1 not already on b's path nor written
 * in the plan; returns the index of the first new effect. */
static int compose_rung(pf_gap_state *g, int b, char *err, size_t errlen)
{
    pf_gap_plan *p = &g->work;
    int first = p->neffects;
    const pf_gap_model climbed = p->effects[b], *bm = &climbed;   /* a copy: m is written */
    for (int r = 0; r < first; r++) {
        const pf_gap_model *rm = &p->effects[r];
        int on = 0;   /* on b's path already: b or a rung below it */
        for (int k = b; k >= 0; k = g->ge[k].ref)
            on |= k == r || strcasecmp(p->effects[k].adds, rm->name) == 0;
        if (!rm->rig || rm->after[0] || on || planned(p, bm->name, rm->name))
            continue;
        if (p->neffects == PF_GAP_MAX_EFFECTS) {
            fprintf(stderr, "plyform gap: %d effects: %s + %s and the rest not composed\n",
                    PF_GAP_MAX_EFFECTS, bm->name, rm->name);
            break;
        }
        if (!g->tmpdir[0] && !mkdtemp(strcpy(g->tmpdir, "/tmp/plyform_gap_XXXXXX"))) {
            g->tmpdir[0] = '\0';
            pf_errbuf(err, errlen, "cannot create a folder for the composed cases");
            return -1;
        }
        pf_gap_model *m = &p->effects[p->neffects];
        memset(m, 0, sizeof *m);
        char rname[128];
        memcpy(rname, rm->name, sizeof rname);
        snprintf(m->name, sizeof m->name, "%.60s + %.60s", bm->name, rname);
        snprintf(m->case_path, sizeof m->case_path, "%s/composed%d.inp", g->tmpdir, p->neffects);
        memcpy(m->after, bm->name, sizeof m->after);
        memcpy(m->adds, rm->name, sizeof m->adds);
        /* judged where the climbed one is, with the rig effect on there too */
        if (bm->validate_path[0])
            snprintf(m->validate_path, sizeof m->validate_path, "%s/composed%d_validate.inp",
                     g->tmpdir, p->neffects);
        p->neffects++;   /* its files are removed at the end, made or not */
        int rc = pf_gap_compose(bm->case_path, rm->case_path, m->case_path, err, errlen);
        if (rc == 0 && m->validate_path[0])
            rc = pf_gap_compose(bm->validate_path, rm->validate_path, m->validate_path, err,
                                errlen);
        if (rc < 0)
            return -1;
        if (rc == 1) {   /* a temperature modifier this law cannot take */
            unlink(m->case_path);
            p->neffects--;
        }
    }
    return first;
}

static void clean_tmpdir(pf_gap_state *g)
{
    if (!g->tmpdir[0])
        return;
    for (int i = 0; i < g->work.neffects; i++) {
        const pf_gap_model *m = &g->work.effects[i];
        if (strncmp(m->case_path, g->tmpdir, strlen(g->tmpdir)) == 0)
            unlink(m->case_path);
        if (strncmp(m->validate_path, g->tmpdir, strlen(g->tmpdir)) == 0)
            unlink(m->validate_path);
    }
    rmdir(g->tmpdir);
}

/* The path from the base to effect top, rung 1 first, as the ladder. */
static void ladder_to(pf_gap_state *g, int top)
{
    g->nladder = 0;
    for (int k = top; k >= 0; k = g->ge[k].ref)
        g->nladder++;
    int n = g->nladder;
    for (int k = top; k >= 0; k = g->ge[k].ref)
        g->ladder[--n] = k;
}

/* The judged models of lowest held-out error: among the accepted ones (the
 * top of the ladder, -1: none) and among all (g->best). */
static int lowest(pf_gap_state *g)
{
    int top = -1;
    g->best = -1;
    for (int i = 0; i < g->neff; i++) {
        if (g->ge[i].rung == 0)
            continue;
        if (g->best < 0 || g->eff[i].rmse < g->eff[g->best].rmse)
            g->best = i;
        if (accepted(&g->ge[i]) && (top < 0 || g->eff[i].rmse < g->eff[top].rmse))
            top = i;
    }
    return top;
}

/* The search: rung by rung, every effect judged against the path it names
 * (AFTER=), a rung's best accepted effect and its near ties kept as paths
 * (keep_paths) and each given the modifiers it lacks (compose_rung), until
 * a rung accepts nothing; the ladder is the path to the accepted model of
 * lowest held-out error. */
static int search(pf_gap_state *g, const pf_entries *en, char *err, size_t errlen)
{
    int beam[PF_GAP_PATHS] = {-1}, nbeam = 1;
    for (int level = 1; nbeam > 0 && level <= g->neff; level++) {
        for (int k = 0; k < nbeam; k++)
            rung(g, level, beam[k]);
        prefer_simpler(g, level);
        nbeam = keep_paths(g, level, beam);
        int first = g->work.neffects;
        for (int k = 0; k < nbeam; k++)
            if (compose_rung(g, beam[k], err, errlen) < 0)
                return -2;
        if (first < g->work.neffects && fit_models(g, en, 0, first, err, errlen))
            return -2;
        for (int i = first; i < g->neff; i++)
            g->ge[i].verdict = "not reached (its rung was not climbed)", g->ge[i].ref = -1;
    }
    int top = lowest(g);
    if (top >= 0)
        ladder_to(g, top);
    return top;   /* -1: nothing accepted */
}

static int judge(pf_gap_state *g, const pf_entries *en, char *err, size_t errlen)
{
    if (g->base.validate)
        g->noise2 = pf_gap_pooled_noise2(g->base.hc, g->plan);
    held_regimes(g);
    if (noise_weights(g, err, errlen))
        return -1;
    for (int i = 0; i < g->neff; i++)
        g->ge[i].verdict = "not reached (its rung was not climbed)", g->ge[i].ref = -1;
    int ref = search(g, en, err, errlen);
    if (ref < -1)
        return -1;
    confounding(g);
    for (int i = 0; i < g->neff; i++)
        note_regimes(g, i), detection(g, i);
    for (int r = 0; r < g->nhreg; r++)
        g->hleft[r] = pf_gap_regime_rmse(model(g, ref), &g->hreg[r]);
    double left = model(g, ref)->rmse;
    g->unexplained = !(left * left <= 4.0 * g->noise2);
    return 0;
}

static void summarise(const pf_gap_state *g, pf_gap_summary *sum)
{
    memset(sum, 0, sizeof *sum);
    sum->neffects = g->neff;
    for (int i = 0; i < g->neff; i++) {
        snprintf(sum->verdict[i], sizeof sum->verdict[i], "%s", g->ge[i].verdict);
        sum->shrink[i] = g->ge[i].shrink, sum->lo[i] = g->ge[i].lo, sum->hi[i] = g->ge[i].hi;
        sum->size[i] = g->ge[i].rung ? g->ge[i].size : NAN;
    }
    sum->base_rmse = g->base.rmse, sum->noise = sqrt(g->noise2);
    sum->unexplained = g->unexplained;
    const pf_curves *hc = g->base.hc;
    for (int k = 0; k < hc->ncurves; k++)
        for (int i = 0; i < hc->c[k].n && sum->npred < PF_GAP_SUM_PRED; i++, sum->npred++) {
            sum->pred[sum->npred][0] = hc->c[k].cond[0];
            sum->pred[sum->npred][1] = hc->c[k].x[i];
            sum->pred[sum->npred][2] = g->base.pred[k][i];
            sum->pred[sum->npred][3] = g->neff ? g->eff[0].pred[k][i] : NAN;
            sum->pred[sum->npred][4] = hc->ncond >= 2 ? hc->c[k].cond[1] : NAN;
        }
}

/* One diagnosis of g's plan: the base, WHERE, every model's held-out fits,
 * the search. */
static int diagnose(pf_gap_state *g, const pf_entries *e, char *err, size_t errlen)
{
    int rc = open_model(g, &g->base, &g->plan->base, e, err, errlen);
    g->ncond = rc ? 0 : pf_gap_conditions(&g->base.fc.curves, g->cond, PF_GAP_MAX_COND);
    g->meter.line.total += model_fits(g);
    if (rc == 0)
        pf_gap_noise_regimes(g);
    if (rc == 0)
        rc = pf_gap_where(g, err, errlen);
    if (rc == 0)
        rc = fit_models(g, e, 1, 0, err, errlen);
    if (rc == 0 && g->base.validate)
        pf_gap_where_validation(g);
    if (rc == 0)
        rc = judge(g, e, err, errlen);
    return rc;
}

static pf_gap_state *state_new(const pf_gap_plan *plan, char *err, size_t errlen)
{
    pf_gap_state *g = calloc(1, sizeof *g);
    if (!g) {
        pf_errbuf(err, errlen, "gap: out of memory for the diagnosis state (%zu bytes)",
                  sizeof *g);
        return NULL;
    }
    g->work = *plan;
    g->plan = &g->work;
    pthread_mutex_init(&g->meter.lock, NULL);
    return g;
}

static void state_free(pf_gap_state *g)
{
    if (!g)
        return;
    state_free(g->other);
    free_weights(g);   /* before the base: its curves count the weights */
    pf_gap_close(&g->base);
    for (int i = 0; i < g->work.neffects; i++)
        pf_gap_close(&g->eff[i]);
    clean_tmpdir(g);
    pthread_mutex_destroy(&g->meter.lock);
    free(g);
}

/* A plan with two fabrics (OTHER=): the same menu diagnosed on the other
 * fabric's cases (each judged by the plan's hold-out on its own data), so
 * that the report can say whether the ladder's attributions carry there. */
static int other_fabric(pf_gap_state *g, const pf_entries *e, char *err, size_t errlen)
{
    const pf_gap_plan *p = g->plan;
    if (!p->base.other_path[0])
        return 0;
    pf_gap_plan *o = malloc(sizeof *o);
    if (!o) {
        pf_errbuf(err, errlen, "gap: out of memory for the other fabric's plan (%zu bytes)",
                  sizeof *o);
        return -1;
    }
    *o = *p;
    o->base.validate_path[0] = '\0';
    memcpy(o->base.case_path, p->base.other_path, sizeof o->base.case_path);
    o->neffects = 0;
    for (int i = 0; i < p->neffects; i++)   /* the search's compositions have none */
        if (p->effects[i].other_path[0]) {
            pf_gap_model *m = &o->effects[o->neffects++];
            *m = p->effects[i];
            m->validate_path[0] = '\0';
            memcpy(m->case_path, m->other_path, sizeof m->case_path);
        }
    g->other = state_new(o, err, errlen);
    free(o);
    if (!g->other)
        return -1;
    char why[1024] = "";
    if (diagnose(g->other, e, why, sizeof why) == 0)
        return 0;
    pf_errbuf(err, errlen, "the other fabric (%s): %s", p->other_name, why);
    return -1;
}

int pf_gap_run(const pf_gap_plan *plan, const pf_entries *e, const pf_gap_output *out,
               char *err, size_t errlen)
{
    int quiet = out->quiet;
    pf_gap_state *g = state_new(plan, err, errlen);
    if (!g)
        return -1;
    /* the time left is estimated from the fits so far: the ladder's
     * compositions, decided on the way, add theirs when they are made */
    pf_progress_begin(&g->meter.line, "plyform gap", "held-out fits", 0, quiet);
    int rc = diagnose(g, e, err, errlen);
    if (rc == 0)
        rc = other_fabric(g, e, err, errlen);
    pf_progress_end(&g->meter.line);
    if (rc == 0) {
        if (quiet < 2)
            pf_gap_report(g);
        if (out->sum)
            summarise(g, out->sum);
        rc = pf_gap_write(g, out->json, out->dir, err, errlen);
    }
    state_free(g);
    return rc;
}
