/* Parameter identification: the solver kept apart from the problem it
 * solves (SUNDIALS style).  A problem is a residual function of the free
 * parameters, with bounds; the measure (RSSN of Doerr et al. 2017, Eq. 29,
 * weighted least squares, ...) is decided by how the problem scales its
 * residuals: the objective is always f = (1/n) sum r_i^2.
 *
 * Bounds are kept by a smooth change of variables, p = lo + (hi - lo) (1 +
 * sin u) / 2 (both bounds) or p = lo + exp(u) (lower only), of log p for a
 * log-scaled parameter (logscale); the optimisers work on u.  Nelder-Mead: gsl_multimin nmsimplex2, as Doerr et al. 2017 do.
 * Levenberg-Marquardt: gsl_multifit_nlinear (trust region, LM), with the
 * covariance of the parameters s^2 (J^T J)^-1 in physical units, their
 * standard errors and correlation matrix.  Multi-start draws the starts from
 * a fixed-seed generator, every start before the first runs, and may run
 * them on threads: same input and seed, same numbers. */
#ifndef PF_CALIB_FIT_H
#define PF_CALIB_FIT_H

#include <stddef.h>

#define PF_FIT_MAX_PARAMS 16
#define PF_FIT_STOP (-2)

typedef struct {
    int np;                     /* free parameters */
    int nr;                     /* residuals */
    const char *const *names;   /* np names, for progress and reports */
    const double *lo, *hi;      /* bounds; -HUGE_VAL / HUGE_VAL for none */
    /* r[0..nr-1] at parameters p (physical units); 0 on success, nonzero
     * when the model cannot be evaluated there (treated as a bad point),
     * PF_FIT_STOP when the evaluation failed for a reason p does not cause
     * (out of memory): the fit then stops, failed. */
    int (*residuals)(void *ctx, const double *p, double *r);
    void *ctx;
    /* Called after every iteration when not NULL (terminal progress). */
    void (*progress)(void *ctx, const char *method, int iter, double f, const double *p);
    /* NULL, or per parameter nonzero: bounded in log p (0 < lo), the
     * optimiser's steps relative ones (*FREE, LOG). */
    const unsigned char *logscale;
    /* Multi-start on threads: nworkers >= 2 instances of the problem, ctx
     * worker_ctx[t] for thread t (its residuals and progress called from
     * that thread only); the starts dealt to min(nworkers, starts) threads.
     * Each start runs on its own and the best is the lowest f, the first
     * start on a tie: the same bits for any number of threads.  0: the
     * starts in turn on ctx.  The covariance is computed on ctx. */
    void *const *worker_ctx;
    int nworkers;
} pf_fit_problem;

typedef enum { PF_FIT_NELDER_MEAD, PF_FIT_LEVENBERG_MARQUARDT } pf_fit_method;

typedef struct {
    pf_fit_method method;
    int max_iter;               /* default 2000 (NM) / 200 (LM) when 0 */
    double tol;                 /* NM: simplex size; LM: relative step; default 1e-8 */
    int starts;                 /* multi-start: starts in total (>= 1) */
    unsigned long seed;         /* for the starts after the first */
} pf_fit_options;

typedef struct {
    double p[PF_FIT_MAX_PARAMS];
    double f;                   /* (1/n) sum r^2 at p */
    int iterations, converged, start;
    /* LM only (0 otherwise): standard errors and correlation (np x np). */
    int have_covariance;
    double stderr_[PF_FIT_MAX_PARAMS];
    double corr[PF_FIT_MAX_PARAMS * PF_FIT_MAX_PARAMS];
} pf_fit_result;

/* 0 on success (the best of the starts in res), -1 with a message. */
int pf_fit_run(const pf_fit_problem *pb, const double *p0, const pf_fit_options *opt,
               pf_fit_result *res, char *err, size_t errlen);

/* f = (1/n) sum r^2 of the problem at p; NAN if it cannot be evaluated
 * (for want of memory too). */
double pf_fit_objective(const pf_fit_problem *pb, const double *p);

/* The seeded generator every calib module draws from (64-bit LCG, Knuth's
 * MMIX constants): uniform in [0, 1), the state advanced. */
double pf_fit_uniform(unsigned long long *s);
/* A standard normal draw from the same generator (Box-Muller, two draws). */
double pf_fit_normal(unsigned long long *s);

#endif
