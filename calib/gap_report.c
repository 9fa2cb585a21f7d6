/* The report a person reads in a minute, and the JSON summary. */
#include "calib/gap_int.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

/* "1 curve", "7 curves". */
static const char *counted(char *buf, size_t n, long count, const char *noun)
{
    snprintf(buf, n, "%ld %s%s", count, noun, count == 1 ? "" : "s");
    return buf;
}

/* A path as the user would write it: a case named relative to its plan,
 * "plans/../cases/x.inp", shown as "cases/x.inp" (for reading only: the
 * files are opened by the name as joined, which a symlink may make differ). */
static const char *shown_path(char *buf, size_t n, const char *path)
{
    const char *part[64];
    int len[64], k = 0;
    for (const char *c = path; *c;) {
        int w = (int)strcspn(c, "/");
        int up = w == 2 && c[0] == '.' && c[1] == '.';
        if (up && k > 0 && !(len[k - 1] == 2 && strncmp(part[k - 1], "..", 2) == 0))
            k--;
        else if (k == 64) {
            snprintf(buf, n, "%s", path);
            return buf;
        } else if (w > 1 || (w == 1 && c[0] != '.'))
            part[k] = c, len[k++] = w;
        c += w + (c[w] == '/');
    }
    size_t o = (size_t)snprintf(buf, n, "%s", path[0] == '/' ? "/" : k ? "" : ".");
    for (int i = 0; i < k && o < n; i++)
        o += (size_t)snprintf(buf + o, n - o, "%s%.*s", i ? "/" : "", len[i], part[i]);
    return buf;
}

static void print_regimes(const pf_gap_regime *reg, int n)
{
    printf("  %-10s %-13s %5s %11s %11s %11s %8s %8s  %s\n", "condition", "phase", "n", "bias",
           "rmse", "noise", "rmse/n", "lag1", "");
    for (int i = 0; i < n; i++) {
        const pf_gap_regime *q = &reg[i];
        double ratio = q->rmse / q->noise;
        printf("  %-10s %5g-%-7g %5d %11.4g %11.4g %11.4g %8.2f %8.2f  %s\n", q->label, q->lo,
               q->hi, q->n, q->bias, q->rmse, q->noise, ratio, q->autocorr,
               ratio > 2 ? "GAP" : "within noise");
    }
}

/* Per regime of the held-out data: each effect's shrink against the base. */
static void print_regime_shrinks(const pf_gap_state *g)
{
    printf("\n  per regime: held-out RMSE of the base, each effect's shrink against the model "
           "it was judged against\n  (* its 90%% interval above 1 and shrink > 1.2: accepted "
           "there; ! the mirror image, shrink < 1/1.2: worse there)\n");
    printf("  %-10s %-13s %11s", "condition", "phase", "base");
    for (int i = 0; i < g->neff; i++)
        printf("  effect %-3d", i + 1);
    printf("\n");
    for (int r = 0; r < g->nhreg; r++) {
        const pf_gap_regime *q = &g->hreg[r];
        printf("  %-10s %5g-%-7g %11.4g", q->label, q->lo, q->hi, q->rmse);
        for (int i = 0; i < g->neff; i++) {
            const pf_gap_interval *v = &g->ge[i].regime[r];
            if (g->ge[i].rung == 0)
                printf("  %10s", "-");
            else
                printf("  %9.3f%c", v->shrink, v->verdict[0] == 'a'   ? '*'
                                                : v->verdict[0] == 'w' ? '!'
                                                                       : ' ');
        }
        printf("\n");
    }
}

static void print_where(const pf_gap_state *g)
{
    const pf_gap_plan *p = g->plan;
    printf("\nWHERE (base fitted to all curves; noise = replicate scatter)\n");
    print_regimes(g->reg, g->nreg);
    char path[1024];
    if (g->nvreg) {
        printf("\n  on the validation data (%s), the base as fitted above:\n",
               shown_path(path, sizeof path, p->base.validate_path));
        print_regimes(g->vreg, g->nvreg);
    }
    if (g->base.fc.nfree == 0)   /* nothing fitted: nothing to drift */
        return;
    printf("\n  parameter drift (base fitted per condition):\n");
    for (int c = 0; c < g->ncond; c++) {
        printf("  %-10g", g->cond[c]);
        for (int k = 0; k < g->base.fc.nfree; k++)
            printf("  %s = %.5g", g->base.fc.names[k], g->drift[c].p[k]);
        printf("\n");
    }
}

static const char *ref_name(const pf_gap_state *g, int ref)
{
    return ref < 0 ? "base" : g->plan->effects[ref].name;
}

/* How the pooled intervals were made, in t. */
/* How the effects were judged: the plan's hold-out scheme. */
static const char *holdout_text(const pf_gap_state *g, char *t, size_t n)
{
    const char *how = g->base.validate ? "fitted on the case's data, judged on the validation "
                                         "case's"
                      : g->base.by_specimen ? "leave one specimen (curve) out"
                                            : "leave one condition out";
    const pf_curves *cs = &g->base.fc.curves;
    if (!g->plan->by[0])   /* COND1: as before BY= was offered */
        return how;
    snprintf(t, n, "%s; %s COND%d (%s)", how,
             g->base.validate || g->base.by_specimen ? "regimes by" : "the condition is",
             cs->hold + 1, cs->cond_names[cs->hold]);
    return t;
}

/* The measures: what the fits minimise (each case's; RSSN with |data|
 * floored at the noise) and what the verdicts compare. */
static const char *fit_measures(const pf_gap_state *g, char *t, size_t n)
{
    size_t len = (size_t)snprintf(t, n, "%s", pf_measure_name(g->base.fc.measure));
    for (int i = 0; i < g->neff && len < n; i++)
        if (!strstr(t, pf_measure_name(g->eff[i].fc.measure)))
            len += (size_t)snprintf(t + len, n - len, ", %s",
                                    pf_measure_name(g->eff[i].fc.measure));
    return t;
}

static const char *verdict_measure(const pf_gap_state *g)
{
    return g->plan->pool_noise ? "the held-out squared errors over their regime's noise^2 "
                                 "(POOL=NOISE)"
                               : "the held-out RMSE in the data's units";
}

static void print_measure(const pf_gap_state *g)
{
    char fits[64];
    printf("  measure: the fits minimise %s", fit_measures(g, fits, sizeof fits));
    if (strstr(fits, "RSSN"))
        printf(" (|data| floored at its regime's noise: %ld of the %ld points)",
               g->nfloored, g->nfloor);
    printf(";\n  the verdicts compare %s\n", verdict_measure(g));
}

static const char *interval_text(const pf_gap_plan *p, char *t, size_t n)
{
    if (p->refit)
        snprintf(t, n, "interval from %d refits of resampled specimens (regimes: curve "
                 "bootstrap, B = %d)", p->refit, p->bootstrap);
    else
        snprintf(t, n, "cluster-bootstrap interval over curves, B = %d", p->bootstrap);
    return t;
}

static int accepted(const pf_gap_effect *e)
{
    return strcmp(e->verdict, "accepted") == 0;
}

/* The accepted effects' params, fitted to every curve of their case. */
static void print_params(const pf_gap_state *g)
{
    int any = 0;
    for (int i = 0; i < g->neff; i++) {
        const pf_gap_fitted *m = &g->eff[i];
        if (!accepted(&g->ge[i]))
            continue;
        if (!any++)
            printf("\n  fitted params of the accepted effects (fit to every curve of its case; "
                   "+- standard error from J^T J)\n");
        printf("  %s:\n   ", g->plan->effects[i].name);
        for (int k = 0; k < m->fc.nfree; k++)
            if (m->all.have_covariance)
                printf("%s %s = %.5g +- %.2g", k ? "," : "", m->fc.names[k], m->all.p[k],
                       m->all.stderr_[k]);
            else
                printf("%s %s = %.5g +- n/a", k ? "," : "", m->fc.names[k], m->all.p[k]);
        printf("%s\n", m->all.have_covariance ? "" : " (J^T J singular: no standard errors)");
    }
}

/* Effect i as its row names it: a combination is read as "+ what it adds"
 * under "judged against". */
static const char *effect_label(const pf_gap_state *g, int i, char *buf, size_t n)
{
    const pf_gap_model *m = &g->plan->effects[i];
    snprintf(buf, n, "%s%s", g->ge[i].rung && g->ge[i].ref >= 0 && m->adds[0] ? "+ " : "",
             g->ge[i].rung && g->ge[i].ref >= 0 && m->adds[0] ? m->adds : m->name);
    return buf;
}

/* The table of effects, its first column as wide as the longest name. */
static void print_effects(const pf_gap_state *g)
{
    char shown[160];
    int w = 6;   /* "(base)", "effect" */
    for (int i = 0; i < g->neff; i++) {
        int n = (int)strlen(effect_label(g, i, shown, sizeof shown));
        w = n > w ? n : w;
    }
    printf("  %-*s %4s %4s %10s %7s %17s %7s %8s %5s %6s  %s\n", w, "effect", "rung", "prop",
           "rmse held", "shrink", "interval", "removed", "dAIC", "ident", "stable", "verdict");
    printf("  %-*s %4s %4d %10.4g\n", w, "(base)", "", g->base.nparams, g->base.rmse);
    for (int i = 0; i < g->neff; i++) {
        const pf_gap_effect *e = &g->ge[i];
        effect_label(g, i, shown, sizeof shown);
        if (!e->rung) {
            printf("  %-*s %4s %4d %10s  %s\n", w, shown, "-", g->eff[i].nparams, "",
                   e->verdict);
            continue;
        }
        printf("  %-*s %4d %4d %10.4g %7.3f   [%6.3f, %6.3f] %6.1f%% %8.1f %5s %6s  %s\n", w,
               shown, e->rung, g->eff[i].nparams, g->eff[i].rmse, e->shrink, e->lo, e->hi,
               100 * e->fraction, g->eff[i].aic - g->base.aic,
               g->eff[i].identifiable ? "yes" : "NO", g->eff[i].stable ? "yes" : "NO",
               e->verdict);
        if (e->ref >= 0)
            printf("  %*s judged against %s\n", w, "", ref_name(g, e->ref));
        if (e->note[0])
            printf("  %*s %s\n", w, "", e->note);
        if (e->detect[0])
            printf("  %*s %s\n", w, "", e->detect);
    }
}

/* Rung 1's accepted effect of lowest held-out error: the greedy climb's
 * first step (-1: none). */
static int greedy_first(const pf_gap_state *g)
{
    int f = -1;
    for (int i = 0; i < g->neff; i++)
        if (g->ge[i].rung == 1 && strcmp(g->ge[i].verdict, "accepted") == 0 &&
            (f < 0 || g->eff[i].rmse < g->eff[f].rmse))
            f = i;
    return f;
}

static int best_on_ladder(const pf_gap_state *g)
{
    return g->nladder && g->best == g->ladder[g->nladder - 1];
}

/* The best model judged, on the ladder or not, and where the ladder left
 * the greedy climb's first step. */
static void print_best(const pf_gap_state *g)
{
    const pf_gap_plan *p = g->plan;
    if (g->best < 0)
        return;
    printf("\n  best judged: %s (held-out RMSE %.4g, %s)%s", p->effects[g->best].name,
           g->eff[g->best].rmse, g->ge[g->best].verdict,
           best_on_ladder(g) ? ": the top of the ladder" : ": off the ladder");
    int f = greedy_first(g);
    if (g->nladder && f >= 0 && f != g->ladder[0])
        printf("\n  not the greedy climb: rung 1's lowest held-out RMSE was %s (%.4g), a near "
               "tie kept as a second path", p->effects[f].name, g->eff[f].rmse);
}

/* The effect of the other fabric's diagnosis with the name of effect i of
 * g (-1: none). */
static int other_of(const pf_gap_state *g, int i)
{
    for (int j = 0; j < g->other->neff; j++)
        if (strcasecmp(g->other->plan->effects[j].name, g->plan->effects[i].name) == 0)
            return j;
    return -1;
}

/* A plan with two fabrics: the other fabric's ladder, and whether each
 * attribution of this one's carries there. */
static void print_other(const pf_gap_state *g)
{
    const pf_gap_state *o = g->other;
    if (!o)
        return;
    const pf_gap_plan *p = g->plan;
    printf("\n  on %s (the OTHER= cases, the same menu): ladder: base", p->other_name);
    for (int k = 0; k < o->nladder; k++)
        printf(" -> %s", o->plan->effects[o->ladder[k]].name);
    for (int k = 0; k < g->nladder; k++) {
        int i = g->ladder[k], j = other_of(g, i);
        const char *name = p->effects[i].name;
        if (j < 0 || o->ge[j].rung == 0)
            printf("\n  %s (on %s) was not judged on %s: its rung was not climbed there", name,
                   p->fabric_name, p->other_name);
        else if (strcmp(o->ge[j].verdict, "accepted") == 0)
            printf("\n  %s (on %s) carries to %s: accepted there too, shrink %.3f [%.3f, %.3f]",
                   name, p->fabric_name, p->other_name, o->ge[j].shrink, o->ge[j].lo,
                   o->ge[j].hi);
        else
            printf("\n  the attribution to %s made on %s does NOT carry to %s: %s there, "
                   "shrink %.3f [%.3f, %.3f]", name, p->fabric_name, p->other_name,
                   o->ge[j].verdict, o->ge[j].shrink, o->ge[j].lo, o->ge[j].hi);
    }
}

void pf_gap_report(const pf_gap_state *g)
{
    const pf_gap_plan *p = g->plan;
    const char *cond = g->base.fc.curves.cond_names[g->base.fc.curves.hold];
    char path[1024], props[48], curves[48], conds[48];
    printf("plyform gap %s: base %s (%s), %s, %s%s%s%s\n", p->name,
           shown_path(path, sizeof path, p->base.case_path),
           counted(props, sizeof props, g->base.nparams, "free prop"),
           counted(curves, sizeof curves, g->base.fc.curves.ncurves, "curve"),
           counted(conds, sizeof conds, g->ncond, "condition"), cond[0] ? " (" : "", cond,
           cond[0] ? ")" : "");
    print_where(g);
    char how[160], held[160];
    printf("\nWHICH / HOW FAR (%s; shrink = held-out RMSE of the model judged against / the "
           "effect's,\n90%% %s; dAIC, dBIC of the fit to every curve against the base)\n",
           holdout_text(g, held, sizeof held), interval_text(p, how, sizeof how));
    print_measure(g);
    print_effects(g);
    print_params(g);
    print_regime_shrinks(g);
    printf("\n  ladder: base");
    for (int k = 0; k < g->nladder; k++)
        printf(" -> %s", p->effects[g->ladder[k]].name);
    print_best(g);
    print_other(g);
    printf("\n  pooled noise %.4g; %s\n", sqrt(g->noise2),
           g->unexplained ? "a gap above twice the noise remains: NOT fully explained by the "
                            "menu"
                          : "what remains is within twice the noise");
    for (int r = 0; r < g->nhreg; r++)
        if (g->hleft[r] > 2 * g->hreg[r].noise)
            printf("  left above twice the noise in %s/%g-%g: %.4g, %.2f x its noise\n",
                   g->hreg[r].label, g->hreg[r].lo, g->hreg[r].hi, g->hleft[r],
                   g->hleft[r] / g->hreg[r].noise);
}

/* Opens a regime's object with its condition and phase. */
static void json_begin_regime(pf_json *j, const pf_gap_regime *q)
{
    char phase[64];
    snprintf(phase, sizeof phase, "%g-%g", q->lo, q->hi);
    pf_json_begin_object(j, NULL);
    pf_json_string(j, "condition", q->label);
    pf_json_string(j, "phase", phase);
}

static void json_regimes(pf_json *j, const char *key, const pf_gap_regime *reg, int n)
{
    pf_json_begin_array(j, key);
    for (int i = 0; i < n; i++) {
        const pf_gap_regime *q = &reg[i];
        json_begin_regime(j, q);
        pf_json_number(j, "n", q->n);
        pf_json_number(j, "bias", q->bias);
        pf_json_number(j, "rmse", q->rmse);
        pf_json_number(j, "noise", q->noise);
        pf_json_number(j, "rmse_over_noise", q->rmse / q->noise);
        pf_json_number(j, "autocorrelation", q->autocorr);
        pf_json_string(j, "flag", q->rmse / q->noise > 2 ? "gap" : "within noise");
        pf_json_end_object(j);
    }
    pf_json_end_array(j);
}

static void json_effect_regimes(pf_json *j, const pf_gap_state *g, int i)
{
    pf_json_begin_array(j, "regimes");
    for (int r = 0; r < g->nhreg; r++) {
        const pf_gap_regime *q = &g->hreg[r];
        const pf_gap_interval *v = &g->ge[i].regime[r];
        json_begin_regime(j, q);
        double re = pf_gap_regime_rmse(&g->eff[i], q);
        pf_json_number(j, "rmse_heldout", re);
        pf_json_number(j, "shrink_vs_base", q->rmse / re);
        if (g->ge[i].rung > 0) {
            pf_json_number(j, "shrink", v->shrink);
            pf_json_number(j, "shrink_lo", v->lo);
            pf_json_number(j, "shrink_hi", v->hi);
            pf_json_string(j, "verdict", v->verdict);
        }
        pf_json_end_object(j);
    }
    pf_json_end_array(j);
}

/* The params of the fit to every curve with their standard errors (null
 * where J^T J is singular); null for an effect not reached. */
static void json_params(pf_json *j, const pf_gap_fitted *m, int reached)
{
    if (!reached) {
        pf_json_number(j, "params", NAN);
        return;
    }
    pf_json_begin_array(j, "params");
    for (int k = 0; k < m->fc.nfree; k++) {
        pf_json_begin_object(j, NULL);
        pf_json_string(j, "name", m->fc.names[k]);
        pf_json_number(j, "value", m->all.p[k]);
        pf_json_number(j, "stderr", m->all.have_covariance ? m->all.stderr_[k] : NAN);
        pf_json_end_object(j);
    }
    pf_json_end_array(j);
}

static void json_effect(pf_json *j, const pf_gap_state *g, int i)
{
    const pf_gap_plan *p = g->plan;
    const pf_gap_effect *e = &g->ge[i];
    pf_json_begin_object(j, NULL);
    pf_json_string(j, "name", p->effects[i].name);
    /* a composition of the ladder has no case file that outlives the run:
     * its temporary name would make the summary differ from run to run */
    const char *c = p->effects[i].case_path;
    pf_json_string(j, "case", g->tmpdir[0] && strncmp(c, g->tmpdir, strlen(g->tmpdir)) == 0
                                  ? NULL : c);
    pf_json_number(j, "props", g->eff[i].nparams);
    pf_json_number(j, "rung", e->rung);
    pf_json_string(j, "judged_against", ref_name(g, e->ref));
    pf_json_number(j, "rmse_heldout", g->eff[i].rmse);
    double judged = e->rung ? 0.0 : NAN;   /* not reached: null, not 0 */
    pf_json_number(j, "shrink", e->shrink + judged);
    pf_json_number(j, "shrink_lo", e->lo + judged);
    pf_json_number(j, "shrink_hi", e->hi + judged);
    pf_json_number(j, "fraction_removed", e->fraction + judged);
    pf_json_number(j, "size_over_noise", e->size + judged);
    pf_json_number(j, "detectable_size", e->detect[0] ? e->detectable : NAN);
    pf_json_string(j, "verdict", e->verdict);
    pf_json_string(j, "note", e->note);
    pf_json_string(j, "detection", e->detect);
    json_params(j, &g->eff[i], e->rung);
    pf_json_bool(j, "identifiable", g->eff[i].identifiable);
    pf_json_bool(j, "stable_across_folds", g->eff[i].stable);
    pf_json_number(j, "delta_aic", g->eff[i].aic - g->base.aic);
    pf_json_number(j, "delta_bic", g->eff[i].bic - g->base.bic);
    json_effect_regimes(j, g, i);
    pf_json_end_object(j);
}

static void json_measure(pf_json *j, const pf_gap_state *g)
{
    char fits[64];
    pf_json_begin_object(j, "measure");
    pf_json_string(j, "fits", fit_measures(g, fits, sizeof fits));
    pf_json_string(j, "rssn_floor", strstr(fits, "RSSN") ? "regime noise" : "");
    pf_json_number(j, "points_floored", strstr(fits, "RSSN") ? (double)g->nfloored : NAN);
    pf_json_number(j, "points", (double)g->nfloor);
    pf_json_string(j, "verdicts", verdict_measure(g));
    pf_json_end_object(j);
}

/* "best": the judged model of lowest held-out error (null: none judged). */
static void json_best(pf_json *j, const pf_gap_state *g)
{
    if (g->best < 0) {
        pf_json_string(j, "best", NULL);
        return;
    }
    int f = greedy_first(g);
    pf_json_begin_object(j, "best");
    pf_json_string(j, "name", g->plan->effects[g->best].name);
    pf_json_number(j, "rmse_heldout", g->eff[g->best].rmse);
    pf_json_string(j, "verdict", g->ge[g->best].verdict);
    pf_json_bool(j, "on_ladder", best_on_ladder(g));
    pf_json_string(j, "greedy_first", f >= 0 ? g->plan->effects[f].name : NULL);
    pf_json_end_object(j);
}

/* "other_fabric": a plan with two fabrics' other diagnosis, its ladder and
 * each attribution of this one's judged there (null: one fabric). */
static void json_other(pf_json *j, const pf_gap_state *g)
{
    const pf_gap_state *o = g->other;
    if (!o) {
        pf_json_string(j, "other_fabric", NULL);
        return;
    }
    pf_json_begin_object(j, "other_fabric");
    pf_json_string(j, "name", g->plan->other_name);
    pf_json_begin_array(j, "ladder");
    for (int k = 0; k < o->nladder; k++)
        pf_json_string(j, NULL, o->plan->effects[o->ladder[k]].name);
    pf_json_end_array(j);
    pf_json_begin_array(j, "carry");
    for (int k = 0; k < g->nladder; k++) {
        int i = g->ladder[k], jo = other_of(g, i);
        int judged = jo >= 0 && o->ge[jo].rung > 0;
        pf_json_begin_object(j, NULL);
        pf_json_string(j, "effect", g->plan->effects[i].name);
        pf_json_string(j, "verdict", judged ? o->ge[jo].verdict : NULL);
        pf_json_number(j, "shrink", judged ? o->ge[jo].shrink : NAN);
        pf_json_number(j, "shrink_lo", judged ? o->ge[jo].lo : NAN);
        pf_json_number(j, "shrink_hi", judged ? o->ge[jo].hi : NAN);
        pf_json_bool(j, "carries", judged && strcmp(o->ge[jo].verdict, "accepted") == 0);
        pf_json_end_object(j);
    }
    pf_json_end_array(j);
    pf_json_end_object(j);
}

void pf_gap_json(const pf_gap_state *g, pf_json *j)
{
    const pf_gap_plan *p = g->plan;
    pf_json_begin_object(j, NULL);
    pf_json_string(j, "name", p->name);
    pf_json_begin_object(j, "plan");
    pf_json_string(j, "base", p->base.case_path);
    pf_json_begin_array(j, "effects");
    for (int i = 0; i < p->neffects; i++)
        pf_json_string(j, NULL, p->effects[i].name);
    pf_json_end_array(j);
    char held[160];
    pf_json_string(j, "holdout", holdout_text(g, held, sizeof held));
    pf_json_number(j, "bootstrap", p->bootstrap);
    pf_json_number(j, "refit", p->refit);
    pf_json_number(j, "seed", (double)p->seed);
    if (p->windowed) {   /* null: no bound */
        pf_json_begin_object(j, "window");
        pf_json_number(j, "xmin", p->window.x_min);
        pf_json_number(j, "xmax", p->window.x_max);
        pf_json_number(j, "skip", p->window.skip_below);
        pf_json_end_object(j);
    }
    pf_json_end_object(j);
    pf_json_number(j, "noise", sqrt(g->noise2));
    json_measure(j, g);
    json_regimes(j, "where", g->reg, g->nreg);
    if (g->nvreg)
        json_regimes(j, "where_validation", g->vreg, g->nvreg);
    pf_json_number(j, "base_rmse_heldout", g->base.rmse);
    pf_json_begin_array(j, "effects");
    for (int i = 0; i < g->neff; i++)
        json_effect(j, g, i);
    pf_json_end_array(j);
    pf_json_begin_array(j, "ladder");
    for (int k = 0; k < g->nladder; k++)
        pf_json_string(j, NULL, p->effects[g->ladder[k]].name);
    pf_json_end_array(j);
    json_best(j, g);
    json_other(j, g);
    pf_json_bool(j, "unexplained", g->unexplained);
    pf_json_begin_array(j, "unexplained_regimes");
    for (int r = 0; r < g->nhreg; r++)
        if (g->hleft[r] > 2 * g->hreg[r].noise) {
            json_begin_regime(j, &g->hreg[r]);
            pf_json_number(j, "rmse_heldout", g->hleft[r]);
            pf_json_number(j, "rmse_over_noise", g->hleft[r] / g->hreg[r].noise);
            pf_json_end_object(j);
        }
    pf_json_end_array(j);
    pf_json_end_object(j);
}
