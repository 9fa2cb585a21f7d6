#include "calib/fit.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_multimin.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define BAD_F 1e300
#define PF_FIT_MAX_WORKERS 8

typedef struct {
    const pf_fit_problem *pb;
    double *r;          /* nr residuals, scratch */
    double p[PF_FIT_MAX_PARAMS];
    int iter;
    const char *method;
    int stopped;        /* a residual call said PF_FIT_STOP: the fit fails */
} fit_ctx;

/* Bounded parameter from the free variable u, and back; a log-scaled one
 * (pb->logscale[i], 0 < lo) is bounded in log p, so that the optimiser's
 * steps are relative ones across the decades of a viscosity. */
static double to_p(const pf_fit_problem *pb, int i, double u)
{
    int lg = pb->logscale && pb->logscale[i];
    double lo = lg ? log(pb->lo[i]) : pb->lo[i], hi = lg ? log(pb->hi[i]) : pb->hi[i], p;
    if (isfinite(lo) && isfinite(hi))
        p = lo + (hi - lo) * 0.5 * (1.0 + sin(u));
    else if (isfinite(lo))
        p = lo + exp(u);
    else if (isfinite(hi))
        p = hi - exp(u);
    else
        p = u;
    return lg ? exp(p) : p;
}

static double to_u(const pf_fit_problem *pb, int i, double p)
{
    int lg = pb->logscale && pb->logscale[i];
    double lo = lg ? log(pb->lo[i]) : pb->lo[i], hi = lg ? log(pb->hi[i]) : pb->hi[i];
    p = lg ? log(p) : p;
    if (isfinite(lo) && isfinite(hi))
        return asin(fmax(-1.0, fmin(1.0, 2.0 * (p - lo) / (hi - lo) - 1.0)));
    if (isfinite(lo))
        return log(fmax(p - lo, 1e-300));
    if (isfinite(hi))
        return log(fmax(hi - p, 1e-300));
    return p;
}

static void u_to_p(const pf_fit_problem *pb, const double *u, double *p)
{
    for (int i = 0; i < pb->np; i++)
        p[i] = to_p(pb, i, u[i]);
}

/* Residuals at p; 0 if all finite. */
static int eval(fit_ctx *c, const double *p)
{
    int rc = c->pb->residuals(c->pb->ctx, p, c->r);
    if (rc == PF_FIT_STOP)
        c->stopped = 1;
    if (rc != 0)
        return -1;
    for (int i = 0; i < c->pb->nr; i++)
        if (!isfinite(c->r[i]))
            return -1;
    return 0;
}

static double mean_sq(const double *r, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++)
        s += r[i] * r[i];
    return s / n;
}

double pf_fit_objective(const pf_fit_problem *pb, const double *p)
{
    double *r = malloc((size_t)pb->nr * sizeof *r);
    double f = NAN;
    if (r && pb->residuals(pb->ctx, p, r) == 0)
        f = mean_sq(r, pb->nr);
    free(r);
    return f;
}

/* ---- Nelder-Mead ------------------------------------------------------ */

static double nm_f(const gsl_vector *u, void *params)
{
    fit_ctx *c = params;
    u_to_p(c->pb, u->data, c->p);
    if (eval(c, c->p) != 0)
        return BAD_F;
    double f = mean_sq(c->r, c->pb->nr);
    return isfinite(f) ? f : BAD_F;
}

static int run_nm(fit_ctx *c, const double *u0, const pf_fit_options *o, pf_fit_result *res)
{
    int np = c->pb->np;
    gsl_multimin_function fn = {nm_f, (size_t)np, c};
    gsl_vector *x = gsl_vector_alloc((size_t)np), *step = gsl_vector_alloc((size_t)np);
    gsl_multimin_fminimizer *s =
        gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, (size_t)np);
    int rc = -1;
    if (!x || !step || !s) {
        c->stopped = 1;
        goto done;
    }
    for (int i = 0; i < np; i++) {
        gsl_vector_set(x, i, u0[i]);
        gsl_vector_set(step, i, 0.2);
    }
    /* nm_f keeps every value finite (a bad point is BAD_F): the set fails
     * only when an evaluation stopped the fit. */
    if (gsl_multimin_fminimizer_set(s, &fn, x, step) != GSL_SUCCESS || c->stopped)
        goto done;
    int it = 0, status = GSL_CONTINUE, maxit = o->max_iter > 0 ? o->max_iter : 2000;
    double tol = o->tol > 0 ? o->tol : 1e-8;
    while (status == GSL_CONTINUE && it < maxit && !c->stopped) {
        it++;
        if (gsl_multimin_fminimizer_iterate(s))
            break;
        status = gsl_multimin_test_size(gsl_multimin_fminimizer_size(s), tol);
        if (c->pb->progress) {
            u_to_p(c->pb, s->x->data, c->p);
            c->pb->progress(c->pb->ctx, "Nelder-Mead", it, s->fval, c->p);
        }
    }
    u_to_p(c->pb, s->x->data, res->p);
    res->f = s->fval;
    res->iterations = it;
    res->converged = status == GSL_SUCCESS;
    rc = res->f < BAD_F && !c->stopped ? 0 : -1;
done:
    gsl_multimin_fminimizer_free(s);
    gsl_vector_free(x);
    gsl_vector_free(step);
    return rc;
}

/* ---- Levenberg-Marquardt ---------------------------------------------- */

static int lm_f(const gsl_vector *u, void *params, gsl_vector *f)
{
    fit_ctx *c = params;
    u_to_p(c->pb, u->data, c->p);
    if (eval(c, c->p) != 0)
        return GSL_EDOM;
    for (int i = 0; i < c->pb->nr; i++)
        gsl_vector_set(f, i, c->r[i]);
    return GSL_SUCCESS;
}

static void lm_progress(const size_t iter, void *params, const gsl_multifit_nlinear_workspace *w)
{
    fit_ctx *c = params;
    if (!c->pb->progress)
        return;
    gsl_vector *f = gsl_multifit_nlinear_residual(w);
    double s = 0.0;
    for (size_t i = 0; i < f->size; i++)
        s += gsl_vector_get(f, i) * gsl_vector_get(f, i);
    u_to_p(c->pb, gsl_multifit_nlinear_position(w)->data, c->p);
    c->pb->progress(c->pb->ctx, "Levenberg-Marquardt", (int)iter, s / f->size, c->p);
}

static int run_lm(fit_ctx *c, const double *u0, const pf_fit_options *o, pf_fit_result *res)
{
    int np = c->pb->np, nr = c->pb->nr;
    gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
    gsl_multifit_nlinear_fdf fdf = {lm_f, NULL, NULL, (size_t)nr, (size_t)np, c, 0, 0, 0};
    gsl_multifit_nlinear_workspace *w =
        gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, (size_t)nr, (size_t)np);
    gsl_vector_const_view x0 = gsl_vector_const_view_array(u0, (size_t)np);
    int info = 0, rc = -1;
    if (!w)
        c->stopped = 1;
    else if (gsl_multifit_nlinear_init(&x0.vector, &fdf, w) == GSL_SUCCESS) {
        double tol = o->tol > 0 ? o->tol : 1e-8;
        int st = gsl_multifit_nlinear_driver(o->max_iter > 0 ? (size_t)o->max_iter : 200, tol,
                                             tol, tol, lm_progress, c, &info, w);
        u_to_p(c->pb, gsl_multifit_nlinear_position(w)->data, res->p);
        gsl_vector *f = gsl_multifit_nlinear_residual(w);
        res->f = 0.0;
        for (int i = 0; i < nr; i++)
            res->f += gsl_vector_get(f, i) * gsl_vector_get(f, i) / nr;
        res->iterations = (int)gsl_multifit_nlinear_niter(w);
        res->converged = st == GSL_SUCCESS;
        rc = c->stopped ? -1 : 0;
    }
    gsl_multifit_nlinear_free(w);
    return rc;
}

/* ---- covariance at the optimum, in physical units ---------------------- */

/* J (nr x np, row-major) at p by central differences in p, step 1e-6 |p_j|
 * (1e-12 at 0): 0, -1 if a point could not be evaluated (c->stopped says
 * whether for a reason p does not cause). */
static int jacobian(fit_ctx *c, const double *p0, double *J)
{
    int np = c->pb->np, nr = c->pb->nr;
    double *rp = malloc((size_t)nr * sizeof *rp), p[PF_FIT_MAX_PARAMS];
    if (!rp) {
        c->stopped = 1;
        return -1;
    }
    memcpy(p, p0, (size_t)np * sizeof *p);
    int rc = 0;
    for (int j = 0; j < np && rc == 0; j++) {
        double h = 1e-6 * fmax(fabs(p[j]), 1e-6), pj = p[j];
        p[j] = pj + h;
        int e1 = eval(c, p);
        memcpy(rp, c->r, (size_t)nr * sizeof *rp);
        p[j] = pj - h;
        int e2 = eval(c, p);
        p[j] = pj;
        rc = e1 || e2 ? -1 : 0;
        for (int i = 0; rc == 0 && i < nr; i++)
            J[(size_t)i * np + j] = (rp[i] - c->r[i]) / (2 * h);
    }
    free(rp);
    return rc;
}

/* s^2 (J^T J)^-1 with J by central differences in p and s^2 = sum r^2 /
 * (n - np); 0 if J^T J is singular (a parameter the data do not fix), -1 if
 * it could not be computed (out of memory, a stopped evaluation). */
static int covariance(fit_ctx *c, pf_fit_result *res)
{
    int np = c->pb->np, nr = c->pb->nr, ok = -1;
    gsl_matrix *J = gsl_matrix_alloc((size_t)nr, (size_t)np);
    gsl_matrix *A = gsl_matrix_alloc((size_t)np, (size_t)np);
    if (!J || !A)
        goto done;
    int bad = jacobian(c, res->p, J->data);
    ok = c->stopped ? -1 : 0;
    if (bad)
        goto done;
    gsl_blas_dgemm(CblasTrans, CblasNoTrans, 1.0, J, J, 0.0, A);
    if (gsl_linalg_cholesky_decomp1(A) || gsl_linalg_cholesky_invert(A))
        goto done;
    double s2 = res->f * nr / (nr > np ? nr - np : 1);
    for (int i = 0; i < np; i++)
        res->stderr_[i] = sqrt(s2 * gsl_matrix_get(A, i, i));
    for (int i = 0; i < np; i++)
        for (int j = 0; j < np; j++)
            res->corr[i * np + j] = gsl_matrix_get(A, i, j) /
                                    sqrt(gsl_matrix_get(A, i, i) * gsl_matrix_get(A, j, j));
    ok = 1;
done:
    gsl_matrix_free(J);
    gsl_matrix_free(A);
    return ok;
}

/* ---- driver ------------------------------------------------------------ */

double pf_fit_uniform(unsigned long long *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*s >> 11) / 9007199254740992.0;
}

double pf_fit_normal(unsigned long long *s)
{
    double u = 1.0 - pf_fit_uniform(s), v = pf_fit_uniform(s);
    return sqrt(-2.0 * log(u)) * cos(2.0 * M_PI * v);
}

/* Start k: p0 itself first, then uniform in the bounds (or p0 scaled by a
 * factor 10^U(-1,1) where a bound is missing). */
static void start_point(const pf_fit_problem *pb, const double *p0, int k,
                        unsigned long long *s, double *p)
{
    for (int i = 0; i < pb->np; i++) {
        double lo = pb->lo[i], hi = pb->hi[i];
        if (k == 0)
            p[i] = p0[i];
        else if (isfinite(lo) && isfinite(hi))
            p[i] = lo + (hi - lo) * (0.02 + 0.96 * pf_fit_uniform(s));
        else
            p[i] = p0[i] * pow(10.0, 2.0 * pf_fit_uniform(s) - 1.0);
    }
}

static int check(const pf_fit_problem *pb, const double *p0, char *err, size_t errlen)
{
    if (pb->np < 1 || pb->np > PF_FIT_MAX_PARAMS || pb->nr < pb->np) {
        snprintf(err, errlen, "fit: %d parameters and %d residuals (need 1..%d parameters, "
                 "at least as many residuals)", pb->np, pb->nr, PF_FIT_MAX_PARAMS);
        return -1;
    }
    for (int i = 0; i < pb->np; i++)
        if (!(p0[i] >= pb->lo[i] && p0[i] <= pb->hi[i]) || !(pb->lo[i] < pb->hi[i])) {
            snprintf(err, errlen, "fit: start %s = %g outside its bounds [%g, %g]",
                     pb->names ? pb->names[i] : "?", p0[i], pb->lo[i], pb->hi[i]);
            return -1;
        }
    return 0;
}

/* ---- the starts, on one thread or several ------------------------------ */

typedef struct {
    const pf_fit_options *opt;
    int n, next, stop;                  /* starts, the next to run, a stopped evaluation */
    double (*u)[PF_FIT_MAX_PARAMS];     /* each start's free variables */
    pf_fit_result *r;
    int *rc;
    pthread_mutex_t lock;
} start_list;

/* A thread's share: its own problem (ctx), scratch and stop flag. */
typedef struct {
    pf_fit_problem pb;
    fit_ctx c;
    start_list *s;
} start_worker;

static void *run_starts(void *arg)
{
    start_worker *w = arg;
    start_list *s = w->s;
    for (;;) {
        pthread_mutex_lock(&s->lock);
        int k = s->stop ? s->n : s->next++;
        pthread_mutex_unlock(&s->lock);
        if (k >= s->n)
            break;
        pf_fit_result *r = &s->r[k];
        memset(r, 0, sizeof *r);
        s->rc[k] = s->opt->method == PF_FIT_NELDER_MEAD ? run_nm(&w->c, s->u[k], s->opt, r)
                                                        : run_lm(&w->c, s->u[k], s->opt, r);
        r->start = k;
        pthread_mutex_lock(&s->lock);
        s->stop |= w->c.stopped;
        pthread_mutex_unlock(&s->lock);
    }
    return NULL;
}

/* Every start of s run by nw workers (threads when nw >= 2; those that
 * cannot be made leave their share to the others). */
static void deal_starts(start_worker *w, int nw)
{
    pthread_t t[PF_FIT_MAX_WORKERS];
    int made = 0;
    for (; nw > 1 && made < nw && pthread_create(&t[made], NULL, run_starts, &w[made]) == 0;
         made++)
        ;
    if (made == 0)
        run_starts(&w[0]);
    for (int k = 0; k < made; k++)
        pthread_join(t[k], NULL);
}

/* The workers' problems and scratch: worker t on pb->worker_ctx[t] with a
 * residual vector of its own, or one worker on c itself: 0, -1 out of memory. */
static int workers_open(const pf_fit_problem *pb, fit_ctx *c, start_list *s, start_worker *w,
                        int nw)
{
    int rc = 0;
    for (int t = 0; t < nw; t++) {
        w[t] = (start_worker){*pb, *c, s};
        w[t].c.pb = &w[t].pb;
        if (nw > 1) {
            w[t].pb.ctx = pb->worker_ctx[t];
            w[t].c.r = rc ? NULL : malloc((size_t)pb->nr * sizeof(double));
            rc |= !w[t].c.r;
        }
    }
    return rc ? -1 : 0;
}

/* The starts of pb from p0 on min(pb->nworkers, starts) workers, the best
 * in *res (*found): 0, -1 out of memory; c->stopped set when an evaluation
 * stopped the fit. */
static int all_starts(const pf_fit_problem *pb, const double *p0, const pf_fit_options *opt,
                      fit_ctx *c, pf_fit_result *res, int *found)
{
    int n = opt->starts > 0 ? opt->starts : 1;
    int nw = pb->nworkers > 1 && pb->worker_ctx ? pb->nworkers : 1;
    nw = nw < n ? nw : n;
    nw = nw < PF_FIT_MAX_WORKERS ? nw : PF_FIT_MAX_WORKERS;
    double(*u)[PF_FIT_MAX_PARAMS] = malloc((size_t)n * sizeof *u);
    start_list s = {opt, n, 0, 0, u, malloc((size_t)n * sizeof *s.r),
                    malloc((size_t)n * sizeof *s.rc), PTHREAD_MUTEX_INITIALIZER};
    start_worker w[PF_FIT_MAX_WORKERS];
    int rc = workers_open(pb, c, &s, w, nw) == 0 && u && s.r && s.rc ? 0 : -1;
    /* the starts drawn in turn before any runs: the same for any workers */
    unsigned long long seed = 0x9E3779B97F4A7C15ULL ^ opt->seed;
    for (int k = 0; rc == 0 && k < n; k++) {
        double p[PF_FIT_MAX_PARAMS];
        start_point(pb, p0, k, &seed, p);
        for (int i = 0; i < pb->np; i++)
            u[k][i] = to_u(pb, i, p[i]);
    }
    if (rc == 0)
        deal_starts(w, nw);
    /* every start below s.next has run (a stop leaves the later ones out) */
    for (int k = 0; rc == 0 && k < s.next && k < n; k++)
        if (s.rc[k] == 0 && (!*found || s.r[k].f < res->f))
            *res = s.r[k], *found = 1;
    c->stopped |= s.stop;
    for (int t = 0; nw > 1 && t < nw; t++)
        free(w[t].c.r);
    free(u), free(s.r), free(s.rc);
    pthread_mutex_destroy(&s.lock);
    return rc;
}

int pf_fit_run(const pf_fit_problem *pb, const double *p0, const pf_fit_options *opt,
               pf_fit_result *res, char *err, size_t errlen)
{
    memset(res, 0, sizeof *res);
    if (check(pb, p0, err, errlen))
        return -1;
    fit_ctx c = {pb, malloc((size_t)pb->nr * sizeof(double)), {0}, 0, "", 0};
    if (!c.r) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    /* GSL's default handler aborts; here a failure is an answer (a singular
     * J^T J, a model that cannot be evaluated), so errors come back as codes.
     * Switched off for good, not restored: fits run on several threads at
     * once and the handler is process-wide. */
    gsl_set_error_handler_off();
    int found = 0;
    if (all_starts(pb, p0, opt, &c, res, &found))
        c.stopped = 1, found = 0;
    int cov = found && !c.stopped ? covariance(&c, res) : -1;
    if (cov >= 0)
        res->have_covariance = cov;
    else if (c.stopped || found)
        snprintf(err, errlen, "fit: out of memory");
    else
        snprintf(err, errlen, "fit: the model could not be evaluated from any start");
    free(c.r);
    return cov >= 0 ? 0 : -1;
}
