/* Running a fit case and writing what it found. */
#include "calib/fitcase.h"
#include "calib/fitdesign.h"

#include "driver/hosts/abqerr.h"
#include "driver/io/csv_write.h"
#include "driver/io/errbuf.h"
#include "driver/io/json.h"
#include "driver/io/plot.h"
#include "driver/io/progress.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Threads the starts of `plyform fit` run on (pf_fit_case.threads). */
#define RUN_THREADS 2

/* The progress line the fit's threads share. */
typedef struct {
    pf_progress line;
    pthread_mutex_t lock;
} run_line;

typedef struct {
    const pf_fit_case *fc;      /* the case, or a copy of it on a model of its own */
    double props[256];          /* full vector, free props overwritten per trial */
    double *y;                  /* model scratch, longest curve */
    long evals;
    int last_iter;              /* an iteration count that starts again: the next start */
    int threaded;               /* on a thread of the fit's own: the law's messages quiet there */
    run_line *line;
    char err[512];
} run_ctx;

static int nr_of(const pf_fit_case *fc)
{
    int n = 0;
    for (int i = 0; i < fc->curves.ncurves; i++)
        n += fc->curves.c[i].n;
    return n;
}

static int longest_curve(const pf_fit_case *fc)
{
    int n = 0;
    for (int i = 0; i < fc->curves.ncurves; i++)
        n = fc->curves.c[i].n > n ? fc->curves.c[i].n : n;
    return n;
}

/* The measure's residual of point i of cv, RSSN's |data| floored when the
 * case says where (fc->floor). */
static double residual(const pf_fit_case *fc, const pf_curve *cv, int i, double m, double range)
{
    double d = cv->y[i];
    if (fc->measure == PF_MEASURE_RSSN && fc->floor) {
        double f = fc->floor(fc->floor_ctx, cv, cv->x[i]);
        if (fabs(d) < f)
            return (m - d) / copysign(f, d);
    }
    return pf_measure_residual(fc->measure, m, d, range);
}

static int residuals(void *ctx, const double *p, double *r)
{
    run_ctx *c = ctx;
    const pf_fit_case *fc = c->fc;
    c->evals++;
    if (c->threaded)   /* per thread, as pf_fit_case_run does on its own */
        pf_abqerr_set_quiet(1);
    for (int k = 0, j = 0; k < fc->curves.ncurves; k++) {
        const pf_curve *cv = &fc->curves.c[k];
        pf_fit_case_props(fc, p, cv, c->props);
        /* A run that failed for want of memory says nothing about p. */
        errno = 0;
        if (fc->model->eval(fc->model_ctx, c->props, cv, c->y, c->err, sizeof c->err))
            return errno == ENOMEM ? PF_FIT_STOP : -1;
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (int i = 0; i < cv->n; i++)
            lo = fmin(lo, cv->y[i]), hi = fmax(hi, cv->y[i]);
        for (int i = 0; i < cv->n; i++)
            r[j++] = residual(fc, cv, i, c->y[i], hi - lo);
    }
    return 0;
}

static void progress(void *ctx, const char *method, int iter, double f, const double *p)
{
    run_ctx *c = ctx;
    char detail[128];
    pthread_mutex_lock(&c->line->lock);
    if (iter < c->last_iter)
        c->line->line.done++;
    c->last_iter = iter;
    /* the time left from the starts finished: when one converges is unknown */
    snprintf(detail, sizeof detail, "%s iteration %d, objective %.6e, %ld rig runs", method,
             iter, f, c->evals);
    pf_progress_step(&c->line->line, c->line->line.done, detail);
    pthread_mutex_unlock(&c->line->lock);
    (void)p;
}

/* The reported RSSN, over the points whose data are not 0 (a record that
 * starts at rest, e.g. a rotation at t = 0, has no relative error there);
 * NaN if none is. */
static double rssn_of(const double *m, const double *d, int n)
{
    double s = 0.0;
    int k = 0;
    for (int i = 0; i < n; i++)
        if (d[i] != 0.0) {
            double r = pf_measure_residual(PF_MEASURE_RSSN, m[i], d[i], 1.0);
            s += r * r, k++;
        }
    return k ? s / k : NAN;
}

/* The residuals' contexts: one on fc, or (fc->threads > 1, several starts)
 * one a thread, thread t > 0 on a copy of fc whose model is opened again
 * from the case's file (own[t], freed by runs_close).  A copy that cannot
 * be opened leaves the starts to fewer threads: the same result. */
typedef struct {
    int n;
    run_ctx c[RUN_THREADS];
    void *ctx[RUN_THREADS];
    pf_fit_case own[RUN_THREADS], view[RUN_THREADS];
} run_set;

static int runs_open(pf_fit_case *fc, run_line *line, run_set *rs)
{
    int want = fc->threads < RUN_THREADS ? fc->threads : RUN_THREADS, longest = longest_curve(fc);
    want = fc->opt.starts < want ? fc->opt.starts : want;
    rs->n = 0;
    for (int t = 0; t < (want > 1 ? want : 1); t++) {
        const pf_fit_case *on = fc;
        char err[256];
        if (t > 0 && pf_fit_case_read_window(fc->case_path, fc->entries,
                                             fc->has_window ? &fc->window : NULL, &rs->own[t],
                                             err, sizeof err))
            break;
        if (t > 0) {   /* fc's curves (a gap's subset, say) on the copy's model */
            rs->view[t] = *fc;
            rs->view[t].model_ctx = rs->own[t].model_ctx;
            on = &rs->view[t];
        }
        rs->c[t] = (run_ctx){on, {0}, calloc((size_t)longest + 1, sizeof(double)), 0, 0,
                             want > 1, line, ""};
        rs->ctx[t] = &rs->c[t];
        rs->n = t + 1;
        if (!rs->c[t].y)
            return t == 0 ? -1 : (rs->n = t, 0);
    }
    return 0;
}

static void runs_close(run_set *rs, pf_fit_outcome *out)
{
    for (int t = 0; t < rs->n; t++) {
        out->evaluations += rs->c[t].evals;
        free(rs->c[t].y);
        rs->c[t].y = NULL;
    }
    for (int t = 1; t < RUN_THREADS; t++)
        if (rs->own[t].model)
            pf_fit_case_free(&rs->own[t]);
}

/* The fit of fc's free params into out->fit (out->evaluations: the rig runs
 * asked for); progress on stderr unless quiet. */
static int fit_params(pf_fit_case *fc, int quiet, pf_fit_outcome *out, char *err, size_t errlen)
{
    run_line line = {.lock = PTHREAD_MUTEX_INITIALIZER};
    run_set rs;
    memset(&rs, 0, sizeof rs);
    pf_progress_begin(&line.line, "plyform fit", "starts", fc->opt.starts > 1 ? fc->opt.starts : 0,
                      quiet);
    const char *names[PF_FIT_MAX_PARAMS];
    double p0[PF_FIT_MAX_PARAMS];
    for (int i = 0; i < fc->nfree; i++) {
        names[i] = fc->names[i];
        p0[i] = fmin(fmax(fc->start[i], fc->lo[i]), fc->hi[i]);
    }
    int rc = runs_open(fc, &line, &rs);
    pf_fit_problem pb = {fc->nfree, nr_of(fc),    names,  fc->lo, fc->hi, residuals,
                         rs.ctx[0], progress, fc->logscale, rs.ctx, rs.n};
    /* Trial props the law refuses (or cannot integrate) are bad points for
     * the optimiser, not news for the terminal. */
    pf_abqerr_set_quiet(1);
    if (rc)
        pf_errbuf(err, errlen, "out of memory for the model's curves");
    else if (fc->nfree > 0)
        rc = pf_fit_run(&pb, p0, &fc->opt, &out->fit, err, errlen);
    else   /* nothing free: the objective of the model as given */
        out->fit.f = pf_fit_objective(&pb, p0), out->fit.converged = 1;
    pf_abqerr_set_quiet(0);
    pf_progress_end(&line.line);
    for (int t = 0; rc && t < rs.n; t++)
        if (rs.c[t].err[0]) {
            pf_errbuf(err, errlen, "%s", rs.c[t].err);
            break;
        }
    runs_close(&rs, out);
    pthread_mutex_destroy(&line.lock);
    return rc;
}

/* The fitted model on every curve: out->props, out->model, the RSSN per
 * curve and over all; each allocation checked, naming what ran out. */
static int evaluate(pf_fit_case *fc, pf_fit_outcome *out, char *err, size_t errlen)
{
    int nr = nr_of(fc), nc = fc->curves.ncurves > 0 ? fc->curves.ncurves : 0, rc = 0;
    double trial[256];
    out->rssn_curve = calloc((size_t)nc, sizeof(double));
    out->model = calloc((size_t)nc, sizeof(double *));
    pf_fit_case_props(fc, out->fit.p, nc ? &fc->curves.c[0] : NULL, out->props);
    double *all_m = calloc((size_t)nr, sizeof(double)), *all_d = calloc((size_t)nr, sizeof(double));
    if (!out->rssn_curve || !out->model || !all_m || !all_d) {
        pf_errbuf(err, errlen, "out of memory for the fitted model's %d points", nr);
        rc = -1;
    }
    for (int k = 0, j = 0; rc == 0 && k < nc; k++) {
        const pf_curve *cv = &fc->curves.c[k];
        out->model[k] = calloc((size_t)cv->n, sizeof(double));
        pf_fit_case_props(fc, out->fit.p, cv, trial);
        if (!out->model[k]) {
            pf_errbuf(err, errlen, "out of memory for the model of curve %d (%d points)",
                      k + 1, cv->n);
            rc = -1;
        } else if (fc->model->eval(fc->model_ctx, trial, cv, out->model[k], err, errlen))
            rc = -1;
        for (int i = 0; rc == 0 && i < cv->n; i++)
            all_m[j] = out->model[k][i], all_d[j++] = cv->y[i];
        if (rc == 0)
            out->rssn_curve[k] = rssn_of(out->model[k], cv->y, cv->n);
    }
    if (rc == 0)
        out->rssn = rssn_of(all_m, all_d, nr);
    free(all_m), free(all_d);
    return rc;
}

int pf_fit_case_run(pf_fit_case *fc, int quiet, pf_fit_outcome *out, char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    int rc = fit_params(fc, quiet, out, err, errlen);
    return rc ? rc : evaluate(fc, out, err, errlen);
}

void pf_fit_outcome_free(const pf_fit_case *fc, pf_fit_outcome *out)
{
    for (int k = 0; out->model && k < fc->curves.ncurves; k++)
        free(out->model[k]);
    free(out->model);
    free(out->rssn_curve);
    memset(out, 0, sizeof *out);
}

/* RSSN of the curves sharing condition value v (first condition). */
static double rssn_condition(const pf_fit_case *fc, const pf_fit_outcome *out, double v)
{
    double s = 0.0;
    int n = 0;
    for (int k = 0; k < fc->curves.ncurves; k++) {
        const pf_curve *cv = &fc->curves.c[k];
        if (cv->cond[0] != v)
            continue;
        s += out->rssn_curve[k] * cv->n;
        n += cv->n;
    }
    return s / n;
}

static void json_by_condition(pf_json *j, const pf_fit_case *fc, const pf_fit_outcome *out)
{
    pf_json_begin_object(j, "rssn_by_condition");
    for (int k = 0; k < fc->curves.ncurves; k++) {
        const pf_curve *cv = &fc->curves.c[k];
        char key[64];
        int seen = 0;
        for (int i = 0; i < k && fc->curves.ncond > 0; i++)
            seen |= fc->curves.c[i].cond[0] == cv->cond[0];
        if (fc->curves.ncond == 0)
            pf_json_number(j, cv->id, out->rssn_curve[k]);
        else if (!seen) {
            snprintf(key, sizeof key, "%g", cv->cond[0]);
            pf_json_number(j, key, rssn_condition(fc, out, cv->cond[0]));
        }
    }
    pf_json_end_object(j);
    pf_json_begin_object(j, "rssn_by_curve");
    for (int k = 0; k < fc->curves.ncurves; k++)
        pf_json_number(j, fc->curves.c[k].id, out->rssn_curve[k]);
    pf_json_end_object(j);
}

/* The law's block with the fitted props, 8 a line as Abaqus wants. */
static void user_material(const pf_fit_case *fc, const pf_fit_outcome *out, char *buf,
                          size_t n)
{
    size_t o = (size_t)snprintf(buf, n, "%s", fc->law_head);
    for (int i = 0; i < fc->mat.nprops && o < n; i++)
        o += (size_t)snprintf(buf + o, n - o, "%s%.10g%s", i % 8 ? " " : "", out->props[i],
                              i == fc->mat.nprops - 1 ? "\n" : (i % 8 == 7 ? ",\n" : ","));
}

static int write_json(const pf_fit_case *fc, const pf_fit_outcome *out, const char *case_path,
                      pf_outset *s, const char *path, char *err, size_t errlen)
{
    pf_json j;
    pf_json_init(&j);
    pf_json_begin_object(&j, NULL);
    pf_json_string(&j, "case", case_path);
    pf_json_string(&j, "rig", fc->model->rig);
    pf_json_string(&j, "material", fc->mat.name);
    pf_json_string(&j, "data", fc->data_path);
    pf_json_string(&j, "measure", pf_measure_name(fc->measure));
    pf_json_string(&j, "optimizer", fc->opt.method == PF_FIT_NELDER_MEAD
                                        ? "Nelder-Mead" : "Levenberg-Marquardt");
    pf_json_number(&j, "starts", fc->opt.starts);
    pf_json_number(&j, "seed", (double)fc->opt.seed);
    pf_json_number(&j, "objective", out->fit.f);
    pf_json_number(&j, "rssn", out->rssn);
    json_by_condition(&j, fc, out);
    pf_json_begin_object(&j, "params");
    for (int i = 0; i < fc->nfree; i++)
        pf_json_number(&j, fc->names[i], out->fit.p[i]);
    pf_json_end_object(&j);
    pf_json_begin_object(&j, "stderr");
    for (int i = 0; out->fit.have_covariance && i < fc->nfree; i++)
        pf_json_number(&j, fc->names[i], out->fit.stderr_[i]);
    pf_json_end_object(&j);
    pf_json_begin_array(&j, "correlation");
    for (int i = 0; out->fit.have_covariance && i < fc->nfree; i++) {
        pf_json_begin_array(&j, NULL);
        for (int k = 0; k < fc->nfree; k++)
            pf_json_number(&j, NULL, out->fit.corr[i * fc->nfree + k]);
        pf_json_end_array(&j);
    }
    pf_json_end_array(&j);
    pf_json_begin_array(&j, "props");
    for (int i = 0; i < fc->mat.nprops; i++)
        pf_json_number(&j, NULL, out->props[i]);
    pf_json_end_array(&j);
    char block[4096];
    user_material(fc, out, block, sizeof block);
    pf_json_string(&j, "user_material", block);
    pf_json_number(&j, "iterations", out->fit.iterations);
    pf_json_bool(&j, "converged", out->fit.converged);
    pf_json_number(&j, "rig_runs", (double)out->evaluations);
    if (out->design)
        pf_fit_design_json(&j, fc, out->design);
    pf_json_end_object(&j);
    int rc = pf_json_put(&j, s, path, err, errlen);
    pf_json_free(&j);
    return rc;
}

static int write_csv(const pf_fit_case *fc, const pf_fit_outcome *out, pf_outset *s,
                     const char *path, char *err, size_t errlen)
{
    static const char *const cols[] = {"curve", "condition", "x", "data", "model"};
    pf_csv *csv = pf_csv_open_in(s, path, err, errlen);
    if (!csv)
        return -1;
    pf_csv_comment(csv, "plyform fit: fitted model against the measured points in the window");
    pf_csv_header(csv, 5, cols);
    for (int k = 0; k < fc->curves.ncurves; k++) {
        const pf_curve *cv = &fc->curves.c[k];
        for (int i = 0; i < cv->n; i++) {
            const char *text[5] = {cv->id};
            double v[5] = {0, fc->curves.ncond ? cv->cond[0] : 0, cv->x[i], cv->y[i],
                           out->model[k][i]};
            pf_csv_row_mixed(csv, 5, text, v);
        }
    }
    return pf_csv_commit(csv, err, errlen);
}

/* The plot command: a colour per condition (first condition value), its
 * replicates' points and fitted models in it, one key entry per condition
 * ("rate_rpm 10"); without conditions, a colour and an entry per curve. */
static void plot_curves(FILE *g, const pf_fit_case *fc)
{
    const pf_curves *cs = &fc->curves;
    int colour[512], ncol = 0;
    fprintf(g, "plot ");
    for (int k = 0; k < cs->ncurves && k < 512; k++) {
        int first = k;
        for (int i = 0; cs->ncond > 0 && i < k; i++)
            if (cs->c[i].cond[0] == cs->c[k].cond[0]) {
                first = i;
                break;
            }
        colour[k] = first == k ? ++ncol : colour[first];
        fprintf(g, "%s$D%d using 1:2 with points pt 7 ps 0.5 lc %d ", k ? ", " : "", k,
                colour[k]);
        char name[96];
        snprintf(name, sizeof name, "%s %g", cs->cond_names[0], cs->c[k].cond[0]);
        if (first != k)
            fprintf(g, "notitle");
        else {
            fprintf(g, "title ");
            pf_plot_quote(g, cs->ncond > 0 ? name : cs->c[k].id, NULL);
        }
        fprintf(g, ", $D%d using 1:3 with lines lw 2 lc %d notitle", k, colour[k]);
    }
    fprintf(g, "\n");
}

/* OUT.png next to the CSV when gnuplot is there: every curve's points and
 * its fitted model. */
static int write_plot(const pf_fit_case *fc, const pf_fit_outcome *out, pf_outset *s,
                      const char *csv, char *err, size_t errlen)
{
    char png[4096];
    if (!pf_plot_beside(png, sizeof png, csv)[0] || !pf_plot_available())
        return 0;
    pf_outfile *f = pf_outset_reserve(s, png, err, errlen);
    if (!f)
        return -1;
    FILE *g = popen("gnuplot 2>/dev/null", "w");
    if (!g) {
        pf_errbuf(err, errlen, "%s: cannot run gnuplot: %s", png, strerror(errno));
        return -1;
    }
    char title[300];
    snprintf(title, sizeof title, "%s fit of %s: RSSN %.3g",
             fc->opt.method == PF_FIT_NELDER_MEAD ? "Nelder-Mead" : "LM", fc->mat.name,
             out->rssn);
    fprintf(g, "set terminal pngcairo size 1000,650 noenhanced\nset output ");
    pf_plot_quote(g, pf_outfile_now(f), NULL);
    fprintf(g, "\nset key outside right top title 'points: data, lines: fit'\nset grid\n"
               "set xlabel ");
    pf_plot_quote(g, fc->model->x, NULL);
    fprintf(g, "\nset ylabel ");
    pf_plot_quote(g, fc->model->y, NULL);
    fprintf(g, "\nset title ");
    pf_plot_quote(g, title, NULL);
    fprintf(g, "\n");
    for (int k = 0; k < fc->curves.ncurves; k++) {
        const pf_curve *c = &fc->curves.c[k];
        fprintf(g, "$D%d << EOD\n", k);
        for (int i = 0; i < c->n; i++)
            fprintf(g, "%.10g %.10g %.10g\n", c->x[i], c->y[i], out->model[k][i]);
        fprintf(g, "EOD\n");
    }
    plot_curves(g, fc);
    if (pclose(g) == 0)
        return 0;
    pf_errbuf(err, errlen, "gnuplot failed drawing %s", png);
    pf_outfile_fail(f, err);
    return -1;
}

/* The JSON, the CSV and the plot: all of them or none. */
int pf_fit_write(const pf_fit_case *fc, const pf_fit_outcome *out, const char *case_path,
                 const char *json, const char *csv, char *err, size_t errlen)
{
    pf_outset *s = pf_outset_new(err, errlen);
    if (!s)
        return -1;
    if ((json && write_json(fc, out, case_path, s, json, err, errlen)) ||
        (csv && write_csv(fc, out, s, csv, err, errlen)) ||
        write_plot(fc, out, s, csv, err, errlen)) {
        pf_outset_discard(s);
        return -1;
    }
    return pf_outset_commit(s, err, errlen);
}
