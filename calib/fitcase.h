/* `plyform fit CASE.inp`: a material (*MATERIAL ... the start values), a
 * rig (*RIG), the data and the fit's definition:
 *
 *   *FIT, DATA=file.csv, CURVE=col, X=col, Y=col, COND1=col, COND2=col,
 *         MEASURE=RSSN|RMSE|NRMSE, XMIN=, XMAX=, SKIP=,
 *         OPTIMIZER=NELDER MEAD|LEVENBERG MARQUARDT, STARTS=n, SEED=n,
 *         MAXITER=n, TOL=x
 *   *FREE                      (and/or *FREE, PER CONDITION)
 *    prop index (1-based), lower bound, upper bound
 *   *FREE, RIG
 *    rig parameter name (e.g. WN, MF), lower bound, upper bound
 *   *DESIGN, REPLICATES=n      (candidate tests for plyform fit --design)
 *    CONDITION, COND1 value[, COND2 value]
 *    HOLD, COND1 value, x held, duration[, COND2 value]
 *
 * *FREE, LOG: the optimiser works on log p (lower bound > 0).
 * A prop free PER CONDITION gets one value per distinct value of the first
 * condition column (COND1) among the curves (named "name@value").
 * DATA is read relative to the current directory, else to the case file's.
 * The window (XMIN <= x <= XMAX, x >= SKIP) is part of the fit.  The
 * keywords: the rig's schema with pf_fit_piece (driver/cases/casekw.h). */
#ifndef PF_CALIB_FITCASE_H
#define PF_CALIB_FITCASE_H

#include <stddef.h>

#include "calib/curves.h"
#include "calib/fit.h"
#include "calib/fitmodel.h"
#include "driver/cases/material.h"

/* A candidate test of *DESIGN (plyform fit --design, calib/fitdesign.h). */
typedef enum { PF_FIT_TEST_CONDITION, PF_FIT_TEST_HOLD } pf_fit_test_kind;

typedef struct {
    pf_fit_test_kind kind;
    double cond[2];             /* COND1, COND2 (NAN: none given) */
    double x, duration;         /* HOLD: the rotation held and for how long (s) */
    int line;                   /* the *DESIGN line, for messages */
} pf_fit_test;

#define PF_FIT_MAX_TESTS 32

typedef struct {
    pf_material mat;
    const pf_fit_model *model;
    void *model_ctx;
    pf_curves curves;
    pf_measure measure;
    pf_fit_options opt;
    int nfree;
    int free_index[PF_FIT_MAX_PARAMS];     /* 0-based prop indices */
    double free_cond[PF_FIT_MAX_PARAMS];   /* the condition a param belongs to, NAN: all */
    char free_rig[PF_FIT_MAX_PARAMS][16];  /* rig parameter name ("" for a prop) */
    double start[PF_FIT_MAX_PARAMS];       /* start values */
    double lo[PF_FIT_MAX_PARAMS], hi[PF_FIT_MAX_PARAMS];
    unsigned char logscale[PF_FIT_MAX_PARAMS];  /* *FREE, LOG */
    pf_fit_test tests[PF_FIT_MAX_TESTS];         /* *DESIGN */
    int ntests, replicates;                      /* replicates: 0, the data's per condition */
    char names[PF_FIT_MAX_PARAMS][48];
    char data_path[1024];
    char law_head[512];                    /* the model's head(): the law block's keywords */
    /* RSSN: |data| floored at floor(floor_ctx, curve, x), a gap plan's noise
     * there, so that a datum within the noise of 0 (a curve's start) has no
     * relative error to blow up; NULL: the plain measure. */
    double (*floor)(const void *ctx, const pf_curve *c, double x);
    const void *floor_ctx;
    /* Multi-start on threads (0, 1: the starts in turn): pf_fit_case_run
     * opens a copy of the model per thread from what the case was read with
     * (a model keeps state, its runs' cache, and is never shared). */
    int threads;
    char case_path[1024];
    const pf_entries *entries;
    pf_window window;            /* the window it was read with (has_window) */
    int has_window;
} pf_fit_case;

/* The props of one curve: the start values with the fit's params p applied
 * (global ones, and the per-condition ones of the curve's condition); the
 * free rig parameters are set on the model too. */
void pf_fit_case_props(const pf_fit_case *fc, const double *p, const pf_curve *c,
                       double *props);

/* DATA as the case reads it: as given when absolute or readable from the
 * current directory, else relative to the case file's folder. */
void pf_fit_case_resolve(const char *case_path, const char *data, char *out, size_t n);
/* The case file against its rig's schema (driver/cases/schema.h), with the
 * *FIT a fit needs: what a gap plan checks of every case before it fits. */
int pf_fit_case_check(const char *path, char *err, size_t errlen);
/* Reads the case (checked as pf_fit_case_check does) and opens the rig
 * model on the given entry points. */
int pf_fit_case_read(const char *path, const pf_entries *e, pf_fit_case *fc, char *err,
                     size_t errlen);
/* The same with the window w instead of the case's XMIN, XMAX, SKIP (a gap
 * plan's *WINDOW); w NULL: the case's. */
int pf_fit_case_read_window(const char *path, const pf_entries *e, const pf_window *w,
                            pf_fit_case *fc, char *err, size_t errlen);
void pf_fit_case_free(pf_fit_case *fc);

typedef struct {
    pf_fit_result fit;
    double props[256];       /* full props at the optimum (per-condition props: the
                              * first condition's value) */
    long evaluations;        /* rig runs asked for by the optimiser */
    double rssn;             /* Eq. 29 over all points at the optimum */
    double *rssn_curve;      /* per curve */
    double **model;          /* per curve, model at the data x */
    const struct pf_fit_design *design;  /* --design: its JSON beside the fit's, else NULL */
} pf_fit_outcome;

/* Runs the fit; progress on stderr unless quiet. */
int pf_fit_case_run(pf_fit_case *fc, int quiet, pf_fit_outcome *out, char *err, size_t errlen);
void pf_fit_outcome_free(const pf_fit_case *fc, pf_fit_outcome *out);

/* The JSON summary, the fitted-vs-measured CSV (NULL: none) and, with the
 * CSV in a file and gnuplot installed, OUT.png: all of them or none. */
int pf_fit_write(const pf_fit_case *fc, const pf_fit_outcome *out, const char *case_path,
                 const char *json, const char *csv, char *err, size_t errlen);

#endif
