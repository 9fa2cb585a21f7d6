/* Reading a gap plan (calib/gap.h): the plan checked against its schema,
 * then every case it names checked against its own, before any fit. */
#include "calib/gap.h"

#include "calib/fitcase.h"
#include "driver/cases/schema.h"
#include "driver/io/errbuf.h"
#include "driver/io/nearest.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static const pf_param_spec gap_params[] = {
    {"NAME", PF_PARAM_STRING, 1, 63, 0, NULL, "gap", 0, "the diagnosis' name (report, JSON)"},
    PF_P_CHOICE("POOL", "DATA", "NOISE: the pooled shrinks in noise units (docs/gap.md)",
                "DATA", "NOISE"),
    PF_P_CHOICE("HOLDOUT", "CONDITION", "held out in turn: one value of the BY condition, or "
                "one curve (SPECIMEN)", "CONDITION", "SPECIMEN"),
    {"BY", PF_PARAM_STRING, 1, 31, 0, NULL, NULL, 0,
     "the condition held out (HOLDOUT=CONDITION) and the regimes are grouped by: COND1 (the "
     "default) to COND4, or the column's name"},
    {"FABRIC", PF_PARAM_STRING, 1, 63, 0, NULL, "this fabric", 0,
     "a plan with two fabrics: the name of the one CASE= reads"},
    {"OTHER FABRIC", PF_PARAM_STRING, 1, 63, 0, NULL, "the other fabric", 0,
     "a plan with two fabrics: the name of the one OTHER= reads"},
    {0},
};
/* *BASE and *EFFECT: a model is a fit case. */
static const pf_param_spec model_params[] = {
    PF_P_TEXT_REQ("CASE", "a plyform fit case (relative to the plan): the law, its free "
                  "props, the data and the window"),
    {"NAME", PF_PARAM_STRING, 1, 127, 0, NULL, "base", 0, "the model's name in the report"},
    PF_P_TEXT("VALIDATE", NULL, "a case on other data (same law, another rig): fitted on "
              "CASE's data, judged on this one's"),
    {"AFTER", PF_PARAM_STRING, 1, 127, 0, NULL, NULL, 0,
     "a rung above this effect: judged against the effect of this name"},
    {"ADDS", PF_PARAM_STRING, 1, 127, 0, NULL, NULL, 0,
     "the rung-1 effect this one adds (the confounding check)"},
    {"SEPARATE", PF_PARAM_STRING, 1, 159, 0, NULL, NULL, 0,
     "the experiment that would tell two effects apart"},
    PF_P_TEXT("OTHER", NULL, "the same model on another fabric's data (every model of the "
              "plan or none): whether the attributions carry over"),
    PF_P_FLAG("RIG", "a rig effect: the search composes it onto every law it climbs on"),
    PF_P_FLAG("MODIFIER", "a modifier of any law (a section law's temperature props, or rig "
              "params): composed like RIG"),
    {0},
};
static const pf_param_spec bootstrap_params[] = {
    PF_P_INT("B", 1, PF_MAX_BOOTSTRAP, "200", "resamples of the cluster bootstrap over curves"),
    PF_P_INT("SEED", 0, INT_MAX, "1", "the generator seed"),
    PF_P_INT("REFIT", 0, PF_MAX_BOOTSTRAP, "0", "n > 0: the pooled intervals from n refits "
             "instead (POOL=DATA, HOLDOUT=CONDITION)"),
    PF_P_CHOICE("INTERVAL", "PERCENTILE", "T: bootstrap-t on log S", "PERCENTILE", "T"),
    {0},
};
static const pf_param_spec noise_params[] = {
    PF_P_GE0("FLOOR", "0", "a stated uncertainty (0: the replicates' scatter)"),
    {0},
};
static const pf_param_spec window_params[] = {
    PF_P_REAL("XMIN", "-inf", "x >= XMIN"),
    PF_P_REAL("XMAX", "inf", "x <= XMAX"),
    PF_P_REAL("SKIP", "-inf", "points with x < SKIP left out"),
    {0},
};
static const pf_kw_spec plan_kws[] = {
    {.name = "GAP", .meaning = "the diagnosis", .params = PF_PARAMS(gap_params)},
    {.name = "BASE", .meaning = "the base model", .required = 1,
     .params = PF_PARAMS(model_params)},
    {.name = "EFFECT", .meaning = "a candidate effect: a fit case extending the base",
     .repeat = PF_GAP_PLAN_EFFECTS, .params = PF_PARAMS(model_params)},
    {.name = "REGIMES", .meaning = "the phase edges of the abscissa", .required = 1,
     .data = PF_DATA_MANY, .columns = "2 to 13 edges, any number per line"},
    {.name = "BOOTSTRAP", .meaning = "the shrink factors' intervals",
     .params = PF_PARAMS(bootstrap_params)},
    {.name = "NOISE", .meaning = "the noise floor", .params = PF_PARAMS(noise_params)},
    {.name = "WINDOW", .meaning = "one window for every CASE (not VALIDATE): another range of "
     "the same cases without copies", .params = PF_PARAMS(window_params)},
    {0},
};
static const pf_kw_piece plan_piece = {
    "gap plan", "Where and why the model and the lab disagree, judged on held-out curves "
    "(docs/gap.md).  Every case named is checked against its own keywords before the first "
    "fit.", plan_kws};

const pf_schema pf_gap_plan_schema = {
    "gap", NULL, "gap-plan", "a diagnosis of the model against the lab, by held-out fits",
    (const pf_kw_piece *const[]){&plan_piece, NULL}};

static void case_path(const char *plan, const char *c, char *out, size_t n)
{
    const char *slash = strrchr(plan, '/');
    if (c[0] == '/' || !slash)
        snprintf(out, n, "%s", c);
    else
        snprintf(out, n, "%.*s/%s", (int)(slash - plan), plan, c);
}

/* A string parameter into buf ("" when absent and without a default). */
static int text(const pf_inp_kw *kw, const char *param, char *buf, size_t n, char *err,
                size_t errlen)
{
    const char *v;
    if (pf_kw_string(&plan_piece, kw, param, &v, err, errlen))
        return -1;
    snprintf(buf, n, "%s", v ? v : "");
    return 0;
}

/* *BASE or *EFFECT, and the cases it names checked. */
static int read_model(const pf_inp_kw *kw, const char *plan, pf_gap_model *m, char *err,
                      size_t errlen)
{
    char c[1024], v[1024], o[1024];
    int modifier = 0;
    if (text(kw, "CASE", c, sizeof c, err, errlen) || text(kw, "OTHER", o, sizeof o, err, errlen) ||
        text(kw, "NAME", m->name, sizeof m->name, err, errlen) ||
        text(kw, "VALIDATE", v, sizeof v, err, errlen) ||
        text(kw, "AFTER", m->after, sizeof m->after, err, errlen) ||
        text(kw, "ADDS", m->adds, sizeof m->adds, err, errlen) ||
        text(kw, "SEPARATE", m->separate, sizeof m->separate, err, errlen) ||
        pf_kw_flag(&plan_piece, kw, "RIG", &m->rig, err, errlen) ||
        pf_kw_flag(&plan_piece, kw, "MODIFIER", &modifier, err, errlen))
        return -1;
    m->rig |= modifier;
    case_path(plan, c, m->case_path, sizeof m->case_path);
    if (v[0])
        case_path(plan, v, m->validate_path, sizeof m->validate_path);
    if (o[0])
        case_path(plan, o, m->other_path, sizeof m->other_path);
    return pf_fit_case_check(m->case_path, err, errlen) ||
                   (m->validate_path[0] && pf_fit_case_check(m->validate_path, err, errlen)) ||
                   (m->other_path[0] && pf_fit_case_check(m->other_path, err, errlen))
               ? -1
               : 0;
}

static int read_window(const pf_inp_kw *kw, pf_gap_plan *plan, char *err, size_t errlen)
{
    pf_window w = {-HUGE_VAL, HUGE_VAL, -HUGE_VAL};
    if (pf_kw_real(&plan_piece, kw, "XMIN", &w.x_min, err, errlen) ||
        pf_kw_real(&plan_piece, kw, "XMAX", &w.x_max, err, errlen) ||
        pf_kw_real(&plan_piece, kw, "SKIP", &w.skip_below, err, errlen))
        return -1;
    if (!(w.x_min <= w.x_max)) {
        pf_errbuf(err, errlen, "%s:%d: *WINDOW needs XMIN <= XMAX (%g, %g)", pf_inp_file(kw),
                  pf_inp_line(kw), w.x_min, w.x_max);
        return -1;
    }
    plan->windowed = 1, plan->window = w;
    return 0;
}

static int read_gap(const pf_inp_kw *kw, pf_gap_plan *plan, char *err, size_t errlen)
{
    snprintf(plan->name, sizeof plan->name, "gap");
    snprintf(plan->fabric_name, sizeof plan->fabric_name, "this fabric");
    snprintf(plan->other_name, sizeof plan->other_name, "the other fabric");
    if (kw)
        snprintf(plan->by_at, sizeof plan->by_at, "%s:%d", pf_inp_file(kw), pf_inp_line(kw));
    return kw && (text(kw, "NAME", plan->name, sizeof plan->name, err, errlen) ||
                  text(kw, "BY", plan->by, sizeof plan->by, err, errlen) ||
                  text(kw, "FABRIC", plan->fabric_name, sizeof plan->fabric_name, err, errlen) ||
                  text(kw, "OTHER FABRIC", plan->other_name, sizeof plan->other_name, err,
                       errlen) ||
                  pf_kw_choice(&plan_piece, kw, "POOL", &plan->pool_noise, err, errlen) ||
                  pf_kw_choice(&plan_piece, kw, "HOLDOUT", &plan->by_specimen, err, errlen))
               ? -1
               : 0;
}

static int read_regimes(const pf_inp_kw *kw, pf_gap_plan *plan, char *err, size_t errlen)
{
    double *v = NULL;
    int n = 0;
    if (pf_inp_data_doubles(kw, &v, &n, err, errlen))
        return -1;
    if (n < 2 || n > PF_GAP_MAX_PHASES + 1) {
        free(v);
        pf_errbuf(err, errlen, "%s:%d: *REGIMES needs 2 to %d phase edges, not %d",
                  pf_inp_file(kw), pf_inp_line(kw), PF_GAP_MAX_PHASES + 1, n);
        return -1;
    }
    memcpy(plan->edges, v, (size_t)n * sizeof *v);
    plan->nedges = n;
    free(v);
    return 0;
}

static int read_bootstrap(const pf_inp_kw *kw, pf_gap_plan *plan, char *err, size_t errlen)
{
    const pf_kw_piece *p = &plan_piece;
    int seed = 1;
    plan->bootstrap = 200;
    if (kw && (pf_kw_int(p, kw, "B", &plan->bootstrap, err, errlen) ||
               pf_kw_int(p, kw, "REFIT", &plan->refit, err, errlen) ||
               pf_kw_int(p, kw, "SEED", &seed, err, errlen) ||
               pf_kw_choice(p, kw, "INTERVAL", &plan->boot_t, err, errlen)))
        return -1;
    plan->seed = (unsigned long)seed;
    if (plan->refit > 0 && (plan->pool_noise || plan->by_specimen)) {
        pf_errbuf(err, errlen, "%s:%d: *BOOTSTRAP, REFIT=%d needs POOL=DATA and "
                  "HOLDOUT=CONDITION", pf_inp_file(kw), pf_inp_line(kw), plan->refit);
        return -1;
    }
    return 0;
}

/* BY= a column name, or CONDn (n from 1, matched before the names). */
int pf_gap_plan_hold(const pf_gap_plan *plan, pf_curves *cs, const char *case_path, char *err,
                     size_t errlen)
{
    int k = -1;
    char tail;
    if (!plan->by[0])
        k = 0;
    else if (sscanf(plan->by, "%*1[Cc]%*1[Oo]%*1[Nn]%*1[Dd]%d%c", &k, &tail) == 1)
        k = k >= 1 && k <= cs->ncond ? k - 1 : -1;
    else
        for (int j = 0; j < cs->ncond && k < 0; j++)
            k = strcasecmp(plan->by, cs->cond_names[j]) == 0 ? j : -1;
    if (k >= 0) {
        cs->hold = k;
        return 0;
    }
    size_t len = (size_t)snprintf(err, errlen, "%s: *GAP, BY=%s: the curves of %s have no such "
                                  "condition column (", plan->by_at, plan->by, case_path);
    for (int j = 0; j < cs->ncond && len < errlen; j++)
        len += (size_t)snprintf(err + len, errlen - len, "%sCOND%d=%s", j ? ", " : "", j + 1,
                                cs->cond_names[j]);
    if (len < errlen)
        snprintf(err + len, errlen - len, "%s)", cs->ncond ? "" : "they have none");
    return -1;
}

/* The effect named name other than effect self (-1: none), or -1. */
static int effect_named(const pf_gap_plan *plan, const char *name, int self)
{
    for (int i = 0; i < plan->neffects; i++)
        if (i != self && strcasecmp(plan->effects[i].name, name) == 0)
            return i;
    return -1;
}

/* AFTER= and ADDS= name other effects of the plan: a misspelt one would
 * otherwise leave its effect silently "not reached" at the end of a long
 * run.  Names are unique, or the references would be ambiguous. */
static int check_refs(const pf_inp *inp, const pf_gap_plan *plan, char *err, size_t errlen)
{
    int k = 0;
    for (int i = pf_inp_find(inp, "EFFECT", -1); i >= 0; i = pf_inp_find(inp, "EFFECT", i), k++) {
        const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
        const pf_gap_model *m = &plan->effects[k];
        int twin = effect_named(plan, m->name, k);
        if ((twin >= 0 && twin < k) || strcasecmp(m->name, plan->base.name) == 0) {
            pf_errbuf(err, errlen, "%s:%d: *EFFECT, NAME=%s: another model of the plan has "
                      "this name", pf_inp_file(kw), pf_inp_line(kw), m->name);
            return -1;
        }
        const char *param[2] = {"AFTER", "ADDS"}, *ref[2] = {m->after, m->adds};
        for (int r = 0; r < 2; r++) {
            if (!ref[r][0] || effect_named(plan, ref[r], k) >= 0)
                continue;
            int best = -1, dist = 4;
            for (int j = 0; j < plan->neffects; j++) {
                int d = pf_edit_distance(ref[r], strlen(ref[r]), plan->effects[j].name);
                if (j != k && d < dist)
                    best = j, dist = d;
            }
            pf_errbuf(err, errlen, "%s:%d: *EFFECT, %s=%s names no other effect of the plan%s%s%s",
                      pf_inp_file(kw), pf_inp_line(kw), param[r], ref[r],
                      best >= 0 ? " (did you mean '" : "",
                      best >= 0 ? plan->effects[best].name : "", best >= 0 ? "'?)" : "");
            return -1;
        }
    }
    return 0;
}

/* OTHER= on every model of the plan or on none: a menu half on the other
 * fabric would judge its effects against a ladder it cannot climb. */
static int check_others(const pf_inp *inp, const pf_gap_plan *plan, char *err, size_t errlen)
{
    int want = plan->base.other_path[0] != '\0', k = 0;
    for (int i = pf_inp_find(inp, "EFFECT", -1); i >= 0; i = pf_inp_find(inp, "EFFECT", i), k++)
        if ((plan->effects[k].other_path[0] != '\0') != want) {
            const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
            pf_errbuf(err, errlen, "%s:%d: *EFFECT, NAME=%s: OTHER= %s (a plan with two "
                      "fabrics names the other fabric's case on every model)", pf_inp_file(kw),
                      pf_inp_line(kw), plan->effects[k].name,
                      want ? "is missing, and *BASE has one" : "is given, and *BASE has none");
            return -1;
        }
    return 0;
}

static const pf_inp_kw *first(const pf_inp *inp, const char *name)
{
    return pf_inp_kw_at(inp, pf_inp_find(inp, name, -1));
}

int pf_gap_plan_read(const char *path, pf_gap_plan *plan, char *err, size_t errlen)
{
    memset(plan, 0, sizeof *plan);
    pf_inp *inp = pf_inp_read(path, err, errlen);
    if (!inp)
        return -1;
    int rc = -1;
    const pf_inp_kw *noise = first(inp, "NOISE"), *window = first(inp, "WINDOW");
    if (pf_schema_check(inp, &pf_gap_plan_schema, err, errlen) ||
        read_gap(first(inp, "GAP"), plan, err, errlen) ||
        read_model(first(inp, "BASE"), path, &plan->base, err, errlen))
        goto done;
    for (int i = pf_inp_find(inp, "EFFECT", -1); i >= 0; i = pf_inp_find(inp, "EFFECT", i))
        if (read_model(pf_inp_kw_at(inp, i), path, &plan->effects[plan->neffects++], err,
                       errlen))
            goto done;
    if (check_refs(inp, plan, err, errlen) || check_others(inp, plan, err, errlen) ||
        read_regimes(first(inp, "REGIMES"), plan, err, errlen) ||
        read_bootstrap(first(inp, "BOOTSTRAP"), plan, err, errlen) ||
        (noise && pf_kw_real(&plan_piece, noise, "FLOOR", &plan->noise_floor, err, errlen)) ||
        (window && read_window(window, plan, err, errlen)))
        goto done;
    rc = 0;
done:
    pf_inp_free(inp);
    return rc;
}
