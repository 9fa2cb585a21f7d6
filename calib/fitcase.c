#include "calib/fitcase.h"

#include "laws/registry.h"
#include "driver/io/csv_read.h"
#include "driver/io/errbuf.h"
#include "driver/io/json.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

/* The law's own name of prop i (0-based), from the table that checks it. */
static void prop_name(const char *material, int i, char *buf, size_t n)
{
    const pf_law *law = pf_law_find(material, strlen(material));
    pf_law_tables t = law ? pf_law_tables_of(law) : (pf_law_tables){0};
    if (i < t.nprops)
        snprintf(buf, n, "%s", t.props[i].name);
    else
        snprintf(buf, n, "prop%d", i + 1);
}

static int add_param(pf_fit_case *fc, const pf_inp_kw *kw, int idx, double lo, double hi,
                     double cond, char *err, size_t errlen)
{
    if (fc->nfree == PF_FIT_MAX_PARAMS) {
        pf_errbuf(err, errlen, "%s:%d: more than %d free parameters", pf_inp_file(kw),
                  pf_inp_line(kw), PF_FIT_MAX_PARAMS);
        return -1;
    }
    int k = fc->nfree++;
    fc->free_index[k] = idx, fc->lo[k] = lo, fc->hi[k] = hi, fc->free_cond[k] = cond;
    fc->free_rig[k][0] = '\0';
    fc->start[k] = fc->mat.props[idx];
    char base[32];
    prop_name(fc->mat.name, idx, base, sizeof base);
    if (isnan(cond))
        snprintf(fc->names[k], sizeof fc->names[k], "%s", base);
    else
        snprintf(fc->names[k], sizeof fc->names[k], "%.24s@%.10g", base, cond);
    return 0;
}

/* *FREE, RIG: name, lower, upper (the start value is the rig's). */
static int read_free_rig(const pf_inp_kw *kw, pf_fit_case *fc, char *err, size_t errlen)
{
    for (int l = 0; l < pf_inp_data_lines(kw); l++) {
        const char *name = pf_inp_data_field(kw, l, 0);
        double lo, hi, v;
        if (pf_inp_data_fields(kw, l) != 3 || pf_inp_data_double(kw, l, 1, &lo, err, errlen) ||
            pf_inp_data_double(kw, l, 2, &hi, err, errlen))
            return -1;
        if (!(lo < hi) || strlen(name) >= sizeof fc->free_rig[0] || !fc->model->rig_get ||
            fc->model->rig_get(fc->model_ctx, name, &v)) {
            pf_errbuf(err, errlen, "%s:%d: a *FREE, RIG line is: a parameter of the %s rig, "
                      "lower, upper (lower < upper); '%s' is not one", pf_inp_data_file(kw, l),
                      pf_inp_data_lineno(kw, l), fc->model->rig, name);
            return -1;
        }
        if (add_param(fc, kw, 0, lo, hi, NAN, err, errlen))
            return -1;
        int k = fc->nfree - 1;
        fc->free_index[k] = -1;
        snprintf(fc->free_rig[k], sizeof fc->free_rig[k], "%s", name);
        snprintf(fc->names[k], sizeof fc->names[k], "%s", name);
        fc->start[k] = v;
    }
    return 0;
}

static int read_free_props(const pf_inp_kw *kw, int per, pf_fit_case *fc, char *err,
                           size_t errlen);

/* One *FREE block; per condition: a param for each distinct COND1 value. */
static int read_free_block(const pf_inp_kw *kw, pf_fit_case *fc, char *err, size_t errlen)
{
    int rig, per, lg, first = fc->nfree;
    if (pf_kw_flag(&pf_fit_piece, kw, "RIG", &rig, err, errlen) ||
        pf_kw_flag(&pf_fit_piece, kw, "PER CONDITION", &per, err, errlen) ||
        pf_kw_flag(&pf_fit_piece, kw, "LOG", &lg, err, errlen))
        return -1;
    int rc = rig ? read_free_rig(kw, fc, err, errlen) : read_free_props(kw, per, fc, err, errlen);
    for (int k = first; rc == 0 && lg && k < fc->nfree; k++) {
        if (!(fc->lo[k] > 0.0 && isfinite(fc->hi[k])))
            return pf_kw_fail(kw, -1, err, errlen, "*FREE, LOG needs bounds 0 < lower < upper < "
                              "inf (%s has [%g, %g])", fc->names[k], fc->lo[k], fc->hi[k]);
        fc->logscale[k] = 1;
    }
    return rc;
}

/* The prop lines of one *FREE block (per: PER CONDITION). */
static int read_free_props(const pf_inp_kw *kw, int per, pf_fit_case *fc, char *err,
                           size_t errlen)
{
    if (per && fc->curves.ncond == 0) {
        pf_errbuf(err, errlen, "%s:%d: *FREE, PER CONDITION needs COND1= on *FIT",
                  pf_inp_file(kw), pf_inp_line(kw));
        return -1;
    }
    for (int l = 0; l < pf_inp_data_lines(kw); l++) {
        double v[3];
        int idx;
        if (pf_kw_data_int(kw, l, 0, 1, fc->mat.nprops, "prop index", &idx, err, errlen))
            return -1;
        for (int f = 1; f < 3; f++)
            if (pf_inp_data_double(kw, l, f, &v[f], err, errlen))
                return -1;
        if (pf_inp_data_fields(kw, l) != 3 || !(v[1] < v[2])) {
            pf_errbuf(err, errlen, "%s:%d: a *FREE line is: prop index (1..%d), lower, upper "
                      "(lower < upper)", pf_inp_data_file(kw, l), pf_inp_data_lineno(kw, l),
                      fc->mat.nprops);
            return -1;
        }
        for (int k = 0; k < (per ? fc->curves.ncurves : 1); k++) {
            double c = per ? fc->curves.c[k].cond[0] : NAN;
            int seen = 0;
            for (int j = 0; per && j < k; j++)
                seen |= fc->curves.c[j].cond[0] == c;
            if (!seen && add_param(fc, kw, idx - 1, v[1], v[2], c, err, errlen))
                return -1;
        }
    }
    return 0;
}

static int read_free(const pf_inp *inp, pf_fit_case *fc, char *err, size_t errlen)
{
    for (int i = pf_inp_find(inp, "FREE", -1); i >= 0; i = pf_inp_find(inp, "FREE", i)) {
        if (read_free_block(pf_inp_kw_at(inp, i), fc, err, errlen))
            return -1;
    }
    /* No *FREE: nothing to fit, the case evaluates the model as given (a
     * base model taken from the literature, as in the gap diagnosis). */
    return 0;
}

/* One *DESIGN line: CONDITION, c1[, c2] or HOLD, c1, x, duration[, c2]. */
static int read_test(const pf_inp_kw *kw, int l, pf_fit_case *fc, pf_fit_test *t, char *err,
                     size_t errlen)
{
    const char *kind = pf_inp_data_field(kw, l, 0);
    int n = pf_inp_data_fields(kw, l), hold = strcasecmp(kind, "HOLD") == 0;
    int need = hold ? 4 : 2, ncond = fc->curves.ncond >= 2 ? 2 : 1;
    double v[5] = {0};
    if ((!hold && strcasecmp(kind, "CONDITION") != 0) || n < need || n > need + (ncond > 1))
        return pf_kw_fail(kw, l, err, errlen, "a *DESIGN line is CONDITION, COND1 value%s or "
                          "HOLD, COND1 value, x held, duration%s", ncond > 1 ? "[, COND2 value]"
                          : "", ncond > 1 ? "[, COND2 value]" : " (the data have no COND2)");
    for (int f = 1; f < n; f++)
        if (pf_inp_data_double(kw, l, f, &v[f], err, errlen))
            return -1;
    *t = (pf_fit_test){hold ? PF_FIT_TEST_HOLD : PF_FIT_TEST_CONDITION, {v[1], NAN}, 0, 0,
                       pf_inp_data_lineno(kw, l)};
    if (n > need)
        t->cond[1] = v[n - 1];
    if (hold)
        t->x = v[2], t->duration = v[3];
    if (fc->curves.ncond == 0)
        return pf_kw_fail(kw, l, err, errlen, "*DESIGN needs COND1= on *FIT (a test is a "
                          "condition of the data's)");
    if (hold && (fc->model != &pf_fit_model_rotation_bending || !(v[1] > 0 && v[2] > 0 &&
                                                                 v[3] > 0)))
        return pf_kw_fail(kw, l, err, errlen, "HOLD is a test of the ROTATION BENDING rig: a "
                          "speed > 0 (rpm), a rotation > 0 held (rad) and a duration > 0 (s)");
    return 0;
}

static int read_design(const pf_inp *inp, pf_fit_case *fc, char *err, size_t errlen)
{
    int i = pf_inp_find(inp, "DESIGN", -1);
    const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
    if (i < 0)
        return 0;
    if (pf_kw_int(&pf_fit_piece, kw, "REPLICATES", &fc->replicates, err, errlen))
        return -1;
    if (pf_inp_data_lines(kw) > PF_FIT_MAX_TESTS)
        return pf_kw_fail(kw, -1, err, errlen, "*DESIGN has %d tests, at most %d",
                          pf_inp_data_lines(kw), PF_FIT_MAX_TESTS);
    for (int l = 0; l < pf_inp_data_lines(kw); l++)
        if (read_test(kw, l, fc, &fc->tests[fc->ntests++], err, errlen))
            return -1;
    return 0;
}

void pf_fit_case_props(const pf_fit_case *fc, const double *p, const pf_curve *c,
                       double *props)
{
    memcpy(props, fc->mat.props, (size_t)fc->mat.nprops * sizeof(double));
    for (int i = 0; i < fc->nfree; i++)
        if (fc->free_rig[i][0])
            fc->model->rig_set(fc->model_ctx, fc->free_rig[i], p[i]);
        else if (isnan(fc->free_cond[i]) || (c && c->cond[0] == fc->free_cond[i]))
            props[fc->free_index[i]] = p[i];
}

void pf_fit_case_resolve(const char *case_path, const char *data, char *out, size_t n)
{
    const char *slash = strrchr(case_path, '/');
    if (data[0] == '/' || access(data, R_OK) == 0 || !slash)
        snprintf(out, n, "%s", data);
    else
        snprintf(out, n, "%.*s/%s", (int)(slash - case_path), case_path, data);
}

/* RSSN divides by the data: a zero inside the window is refused. */
static int nonzero_data(const pf_inp_kw *kw, const pf_fit_case *fc, char *err, size_t errlen)
{
    for (int k = 0; k < fc->curves.ncurves; k++)
        for (int i = 0; i < fc->curves.c[k].n; i++)
            if (fc->curves.c[k].y[i] == 0.0) {
                pf_errbuf(err, errlen, "%s:%d: MEASURE=RSSN divides by the data, and curve '%s' "
                          "of %s is 0 at x = %g (leave it out with SKIP= or XMIN=, or use "
                          "MEASURE=RMSE)", pf_inp_file(kw), pf_inp_line(kw), fc->curves.c[k].id,
                          fc->data_path, fc->curves.c[k].x[i]);
                return -1;
            }
    return 0;
}

static int read_fit(const pf_inp_kw *kw, const char *case_path, const pf_window *over,
                    pf_fit_case *fc, char *err, size_t errlen)
{
    static const char *const conds[] = {"COND1", "COND2", "COND3", "COND4"};
    const pf_kw_piece *p = &pf_fit_piece;
    const char *data, *x, *y, *curve, *cond[4];
    int measure, lm, seed = 0, ncond = 0;
    pf_window w = {-HUGE_VAL, HUGE_VAL, -HUGE_VAL};
    if (pf_kw_string(p, kw, "DATA", &data, err, errlen) ||
        pf_kw_string(p, kw, "X", &x, err, errlen) || pf_kw_string(p, kw, "Y", &y, err, errlen) ||
        pf_kw_string(p, kw, "CURVE", &curve, err, errlen) ||
        pf_kw_choice(p, kw, "MEASURE", &measure, err, errlen) ||
        pf_kw_choice(p, kw, "OPTIMIZER", &lm, err, errlen) ||
        pf_kw_real(p, kw, "XMIN", &w.x_min, err, errlen) ||
        pf_kw_real(p, kw, "XMAX", &w.x_max, err, errlen) ||
        pf_kw_real(p, kw, "SKIP", &w.skip_below, err, errlen) ||
        pf_kw_int(p, kw, "STARTS", &fc->opt.starts, err, errlen) ||
        pf_kw_int(p, kw, "SEED", &seed, err, errlen) ||
        pf_kw_int(p, kw, "MAXITER", &fc->opt.max_iter, err, errlen) ||
        pf_kw_real(p, kw, "TOL", &fc->opt.tol, err, errlen))
        return -1;
    for (int k = 0; k < 4; k++) {
        if (pf_kw_string(p, kw, conds[k], &cond[ncond], err, errlen))
            return -1;
        ncond += cond[ncond] != NULL;
    }
    fc->opt.seed = (unsigned long)seed;
    if (over)
        w = *over;
    /* the choices are in the order of pf_measure and of the optimisers */
    fc->measure = (pf_measure)measure;
    fc->opt.method = lm ? PF_FIT_LEVENBERG_MARQUARDT : PF_FIT_NELDER_MEAD;
    pf_fit_case_resolve(case_path, data, fc->data_path, sizeof fc->data_path);
    if (pf_curves_load(fc->data_path, curve, x, y, cond, ncond, &w, &fc->curves, err, errlen))
        return -1;
    return fc->measure == PF_MEASURE_RSSN ? nonzero_data(kw, fc, err, errlen) : 0;
}

/* The fit model of the case's *RIG, TYPE=; NULL with a message. */
static const pf_fit_model *case_model(const pf_inp *inp, char *err, size_t errlen)
{
    const pf_inp_kw *rig = pf_inp_kw_at(inp, pf_inp_find(inp, "RIG", -1));
    const char *type = rig ? pf_inp_param(rig, "TYPE") : NULL;
    for (int i = 0; type && pf_fit_models[i]; i++)
        if (strcasecmp(type, pf_fit_models[i]->rig) == 0)
            return pf_fit_models[i];
    char types[256] = "";
    for (int i = 0; pf_fit_models[i]; i++)
        snprintf(types + strlen(types), sizeof types - strlen(types), "%s%s", i ? ", " : "",
                 pf_fit_models[i]->rig);
    pf_errbuf(err, errlen, "%s: a fit case needs *RIG (TYPE= a rig that can be fitted: %s) "
              "and *FIT", pf_inp_name(inp), types);
    return NULL;
}

/* The whole case against its model's schema, with the *FIT a fit needs. */
static const pf_fit_model *check_case(const pf_inp *inp, char *err, size_t errlen)
{
    const pf_fit_model *m = case_model(inp, err, errlen);
    if (!m || pf_schema_check(inp, m->schema, err, errlen))
        return NULL;
    if (pf_inp_find(inp, "FIT", -1) < 0) {
        pf_errbuf(err, errlen, "%s: a fit case needs *FIT", pf_inp_name(inp));
        return NULL;
    }
    return m;
}

int pf_fit_case_check(const char *path, char *err, size_t errlen)
{
    pf_inp *inp = pf_inp_read(path, err, errlen);
    int rc = inp && check_case(inp, err, errlen) ? 0 : -1;
    pf_inp_free(inp);
    return rc;
}

int pf_fit_case_read(const char *path, const pf_entries *e, pf_fit_case *fc, char *err,
                     size_t errlen)
{
    return pf_fit_case_read_window(path, e, NULL, fc, err, errlen);
}

int pf_fit_case_read_window(const char *path, const pf_entries *e, const pf_window *w,
                            pf_fit_case *fc, char *err, size_t errlen)
{
    memset(fc, 0, sizeof *fc);
    snprintf(fc->case_path, sizeof fc->case_path, "%s", path);
    fc->entries = e;
    if (w)
        fc->window = *w, fc->has_window = 1;
    pf_inp *inp = pf_inp_read(path, err, errlen);
    if (!inp)
        return -1;
    int rc = -1;
    const pf_inp_kw *rig = pf_inp_kw_at(inp, pf_inp_find(inp, "RIG", -1));
    const pf_inp_kw *fit = pf_inp_kw_at(inp, pf_inp_find(inp, "FIT", -1));
    if ((fc->model = check_case(inp, err, errlen)) &&
        fc->model->law(inp, rig, &fc->mat, err, errlen) == 0 &&
        (fc->mat.nprops <= 256 || (pf_errbuf(err, errlen, "%s: more than 256 props", path), 0)) &&
        read_fit(fit, path, w, fc, err, errlen) == 0 &&
        fc->model->open(inp, rig, &fc->mat, e, &fc->curves, &fc->model_ctx, err, errlen) == 0 &&
        read_free(inp, fc, err, errlen) == 0 && read_design(inp, fc, err, errlen) == 0) {
        fc->model->head(fc->model_ctx, &fc->mat, fc->law_head, sizeof fc->law_head);
        rc = 0;
    }
    pf_inp_free(inp);
    if (rc)
        pf_fit_case_free(fc);
    return rc;
}

void pf_fit_case_free(pf_fit_case *fc)
{
    if (fc->model && fc->model_ctx)
        fc->model->close(fc->model_ctx);
    pf_curves_free(&fc->curves);
    pf_material_free(&fc->mat);
    memset(fc, 0, sizeof *fc);
}
