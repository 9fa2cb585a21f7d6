/* The gap diagnosis' own pieces (calib/gap*.c): not a public interface. */
#ifndef PF_CALIB_GAP_INT_H
#define PF_CALIB_GAP_INT_H

#include <math.h>
#include <pthread.h>
#include <stddef.h>
#include <stdio.h>

#include "calib/fitcase.h"
#include "calib/gap.h"
#include "driver/io/json.h"
#include "driver/rigs/rigrun.h"

/* Stability is judged on the first 64 folds (HOLDOUT=SPECIMEN: one a curve). */
#define PF_GAP_MAX_FOLDS 64
#define PF_GAP_MAX_COND 64

/* The progress over every model's held-out fits (gap.c), shared by the
 * fitting threads: the line under the lock. */
typedef struct {
    pf_progress line;
    pthread_mutex_t lock;
} pf_gap_meter;

/* A model of the plan, fitted and predicting its held-out curves. */
typedef struct {
    const char *name;       /* the plan's name for it, for progress */
    pf_gap_meter *meter;    /* NULL: no progress */
    pf_fit_case fc;
    pf_fit_case vfc;        /* validation case (VALIDATE=), when given */
    int validate;
    int by_specimen;        /* held out one curve at a time (else one condition) */
    const pf_curves *hc;    /* the held-out curves: fc's, or vfc's */
    int ncv;                /* folds: 1 (VALIDATE=), the curves, or the conditions cv */
    double cv[PF_GAP_MAX_COND];
    int nfit;               /* the folds' fits and the fit to every curve */
    pf_fit_result *fres;    /* each fold's fit */
    double **pred;          /* per held-out curve: the prediction at its x */
    double rmse;            /* held-out, all points */
    int nparams;
    int identifiable;       /* J^T J regular in every fold */
    int nfolds;
    double folds[PF_GAP_MAX_FOLDS][PF_FIT_MAX_PARAMS];   /* params per fold */
    int stable;             /* every param within +-25 % of its mean across folds */
    double aic, bic;        /* of the fit to every curve of its case */
    pf_fit_result all;      /* that fit: the params reported, with standard errors */
    double lev[PF_GAP_MAX_FOLDS];   /* HOLDOUT=SPECIMEN: each curve's leverage on its fit */
    int nlev;               /* curves in lev (0: none, the curve bootstrap uncorrected) */
    double *refit;          /* held-out squared errors of each refit resample */
    int nrefit;
} pf_gap_fitted;

/* A regime: one tuple of the condition columns (a design's every
 * combination: three temperatures at one speed are three) x a phase of the
 * abscissa [lo, hi).  cond is the held-out condition's value in it (NAN: a
 * regime of every curve), label its name in the report. */
typedef struct {
    double cond, lo, hi;
    double tuple[PF_CURVE_MAX_COND];
    char label[48];
    int n;
    double bias, rmse, noise, autocorr;
} pf_gap_regime;

typedef struct {
    double shrink, lo, hi;
    double neff;            /* curves carrying the held-out error (gap_interval.c) */
    const char *verdict;    /* per regime: "accepted", "worse" or "-" */
} pf_gap_interval;

typedef struct {
    double shrink, lo, hi;  /* against the model it was judged against */
    double fraction;        /* of the base's above-noise gap removed */
    const char *verdict;
    int rung;               /* 0: not reached */
    int ref;                /* judged against: -1 the base, else an effect */
    double size;            /* held-out error it removes over the noise (docs/gap.md) */
    double detectable;      /* not supported: the size the twins detect it from */
    char note[200];
    char detect[200];       /* not accepted: below what the design detects, or not */
    pf_gap_interval regime[PF_GAP_MAX_COND * PF_GAP_MAX_PHASES];   /* as g->hreg */
} pf_gap_effect;

typedef struct pf_gap_state {
    const pf_gap_plan *plan;   /* = &work once the ladder may add composed effects */
    pf_gap_plan work;
    char tmpdir[64];           /* the composed cases, removed at the end */
    pf_gap_fitted base, eff[PF_GAP_MAX_EFFECTS];
    int neff;
    pf_gap_regime reg[PF_GAP_MAX_COND * PF_GAP_MAX_PHASES];
    int nreg;
    pf_gap_regime vreg[PF_GAP_MAX_COND * PF_GAP_MAX_PHASES];   /* base, validation data */
    int nvreg;
    double noise2;          /* pooled noise of the held-out data, mean square */
    pf_gap_effect ge[PF_GAP_MAX_EFFECTS];
    pf_gap_regime hreg[PF_GAP_MAX_COND * PF_GAP_MAX_PHASES];   /* of the held-out curves */
    int nhreg;
    double hleft[PF_GAP_MAX_COND * PF_GAP_MAX_PHASES];   /* top of the ladder's RMSE there */
    double **w;                /* POOL=NOISE: 1 / noise^2 per held-out point, else NULL */
    double cond[PF_GAP_MAX_COND];
    int ncond;
    pf_fit_result drift[PF_GAP_MAX_COND];
    int ladder[PF_GAP_MAX_EFFECTS];   /* the path to the best accepted model, rung by rung */
    int best;                  /* the judged model of lowest held-out RMSE (-1: none) */
    struct pf_gap_state *other;   /* a plan with two fabrics: the other one's, else NULL */
    double floor_pooled;       /* the fitted curves' pooled noise: RSSN's floor elsewhere */
    long nfloored, nfloor;     /* RSSN: the base's points whose |data| the noise floors */
    int nladder;
    int unexplained;
    pf_gap_meter meter;
} pf_gap_state;

/* gap.c: one of m's held-out fits done, for the progress line. */
void pf_gap_tick(const pf_gap_fitted *m);

/* gap_models.c */
int pf_gap_open(pf_gap_fitted *m, const pf_gap_model *pm, const pf_gap_plan *plan,
                const pf_entries *e, char *err,
                size_t errlen);
void pf_gap_close(pf_gap_fitted *m);
/* The props of curve c for the params p fitted on fc, evaluated on the case
 * `on` (fc itself, or a validation case): fc's *FREE, RIG params are set on
 * on's rig too, whose file's values would stand otherwise. */
void pf_gap_props_on(const pf_fit_case *fc, const pf_fit_case *on, const double *p,
                     const pf_curve *c, double *props);
/* Fits fc on the curves with cond != c (only == c when only is set; every
 * curve when c is NAN). */
int pf_gap_fit_subset(pf_fit_case *fc, double c, int only, pf_fit_result *res, char *err,
                      size_t errlen);
/* The held-out fits of m, set out before any is run (m->ncv folds: one
 * condition out, one curve out, or the validation case; then the fit to
 * every curve): 0, or -1 with a message. */
int pf_gap_plan_fits(pf_gap_fitted *m, char *err, size_t errlen);
/* Fit k of m's m->nfit, run on w (m itself, or a copy opened from the same
 * model, so that fits run on several threads: a case's model is not shared
 * between them); its held-out predictions written into m. */
int pf_gap_fit_one(pf_gap_fitted *m, pf_gap_fitted *w, int k, char *err, size_t errlen);
/* Once every fit of m is done: fold stability, information criteria, the
 * held-out RMSE. */
void pf_gap_heldout_end(pf_gap_fitted *m);
/* Replicates: curves that share every condition (a design may vary a second
 * condition, e.g. the pressure, within the first). */
int pf_gap_replicates(const pf_curves *cs, const pf_curve *a, const pf_curve *b);

/* The curves the bootstrap-t needs: with n a resample holds at most two
 * distinct ones with chance (n + C(n,2) (2^n - 2)) / n^n, 34 % for four,
 * 9.8 % for five, 2.0 % for six, the first below the 5 % tail it reads;
 * with fewer its interval bounds nothing (NaN, and the effect's note). */
#define PF_GAP_T_MIN 6
/* The percentile interval's: with two curves a resample of distinct ones is
 * the data itself, and Student's quantile at one degree of freedom bounds
 * nothing useful (the two-specimen twins covered 40 %). */
#define PF_GAP_PCT_MIN 3

/* gap_interval.c: shrink of eff against ref on the held-out curves, 90 %
 * interval (the plan's method); w (per held-out curve and point) weights the squared
 * errors, NULL: none (errors in the data's units). */
void pf_gap_shrink(const pf_gap_fitted *ref, const pf_gap_fitted *eff, int B, int t_interval,
                   unsigned long seed, double *const *w, pf_gap_effect *g);
/* The same inside one regime (cond NAN: every condition), bootstrapping the
 * curves that have points there; verdict left to the caller. */
void pf_gap_shrink_in(const pf_gap_fitted *ref, const pf_gap_fitted *eff, int B, int t_interval,
                      unsigned long seed, const pf_gap_regime *q, double *const *w,
                      pf_gap_interval *out);

/* gap_pivot.c, HOLDOUT=SPECIMEN: the judged effect's part of the interval
 * as a noncentral chi-square pivot.  A replicate group of a regime's
 * curves: the effect's summed held-out error c there, the count n, the
 * noncentrality lambda of the group's mean residual (0: the specimens'
 * scatter alone, or not established at 90 %; 0 for one curve). */
typedef struct {
    double c, lambda;
    int n;
} pf_gap_pivot_group;
/* The groups of the nc curves idx (into eff->hc) with the effect's errors
 * ce, on [q->lo, q->hi), weighted by w (NULL: none); g: nc entries.  Their
 * number. */
int pf_gap_pivot_groups(const pf_gap_fitted *eff, const int *idx, const double *ce, int nc,
                        const pf_gap_regime *q, double *const *w, pf_gap_pivot_group *g);
/* One draw of E / E_pop: group k's error c_k / (n_k + lambda_k) times
 * chi-square(n_k - 1) (the scatter about the replicates' mean) plus
 * (z + sqrt(lambda_k))^2 (the mean residual), its expectation c_k. */
double pf_gap_pivot_draw(const pf_gap_pivot_group *g, int ng, unsigned long long *st);

/* HOLDOUT=SPECIMEN, once m's fits are done: each held-out curve's leverage
 * on the fit to every curve (m->lev), for the curve bootstrap's cross-fold
 * correction; none (m->nlev = 0) when a prediction fails. */
void pf_gap_leverage(pf_gap_fitted *m);

/* The 5 and 95 % points of n values (sorted in place). */
void pf_gap_percentiles(double *s, int n, double *lo, double *hi);

/* gap_refit.c: room for m's held-out squared errors on n resamples of the
 * specimens (m->refit): 0, or -1 with a message. */
int pf_gap_refit_begin(pf_gap_fitted *m, int n, char *err, size_t errlen);
/* Resample b, the whole procedure refitted on w (m or a copy, as
 * pf_gap_fit_one); resample b is the same for every model of a plan. */
int pf_gap_refit_one(pf_gap_fitted *m, pf_gap_fitted *w, int b, unsigned long seed, char *err,
                     size_t errlen);
/* The 90 % percentile interval of the refitted shrinks of eff against ref. */
int pf_gap_refit_interval(const pf_gap_fitted *ref, const pf_gap_fitted *eff, double *lo,
                          double *hi);

/* gap_compose.c: x's case plus the rig effect r's rig options and free rig
 * params, written to out_path. */
int pf_gap_compose(const char *x_path, const char *r_path, const char *out_path, char *err,
                   size_t errlen);

/* gap_selftest.c, for every twin family: one twin's diagnosis.  A private
 * temporary folder (pf_gap_twin_dir); write(ctx, dir) fills it with the
 * twin's data, cases and plan.inp (0; -1 with a message; 1 when a case file
 * could not be written, worded here); the plan run quietly (conclusions to
 * *s); the folder removed either way. */
typedef int (*pf_gap_twin_writer)(void *ctx, const char *dir, char *err, size_t errlen);
int pf_gap_twin_run(const pf_entries *e, pf_gap_twin_writer write, void *ctx,
                    pf_gap_summary *s, char *err, size_t errlen);
int pf_gap_twin_dir(char *dir, size_t n, char *err, size_t errlen);
/* The accepted effect with the largest shrink (-1: none): the ladder's top. */
int pf_gap_top(const pf_gap_summary *s);
/* hits / n, NAN when n = 0: the self-tests' rates. */
double pf_gap_rate(int hits, int n);
/* A rate (pf_gap_rate) as "12.5 %" with dec decimals into b, or, for the
 * NaN of no twins, "no twins of this kind were scored": not a number. */
const char *pf_gap_pct(char *b, size_t len, double rate, int dec);
/* pf_gap_pct into a buffer of the enclosing block (several in one printf). */
#define PF_GAP_PCT_OF(rate, dec) pf_gap_pct((char[48]){0}, 48, (rate), (dec))
#define PF_GAP_PCT(hits, n, dec) PF_GAP_PCT_OF(pf_gap_rate((hits), (n)), (dec))

/* The interface and start-up self-tests' scores per twin kind: twins
 * scored and hit, for a hidden effect the intervals that held the true
 * shrink; hidden effects below three times the noise apart; the range of
 * the scored sizes (size_lo starts at INFINITY). */
#define PF_GAP_TALLY_KINDS 8
typedef struct {
    int n[PF_GAP_TALLY_KINDS], hits[PF_GAP_TALLY_KINDS], covered[PF_GAP_TALLY_KINDS];
    int nsmall, small_hits;
    double size_lo, size_hi;
    /* the hidden twins' sizes listed (pf_gap_sizes_add) under these kind
     * names: NULL, not listed */
    const pf_gap_selftest_opts *list;
    const char *const *kind_names;
} pf_gap_tally;
typedef enum { PF_GAP_NOTHING_HIDDEN, PF_GAP_OFF_MENU, PF_GAP_HIDDEN } pf_gap_role;
/* The true shrink sqrt(sb / se) from the squared errors summed over the
 * twin's population by the base (sb) and the effect (se), once all of the
 * summary's held-out points were matched (row of them): 0, or -1 naming
 * the twin. */
int pf_gap_twin_truth(const char *twin, int row, const pf_gap_summary *s, double sb, double se,
                      double *shrink, char *err, size_t errlen);
/* The mean squared error over a twin's population of a prediction p of the
 * moment L s^3 + I (the law's part L scales with the thickness cubed, s ~
 * N(1, sd^2) the relative thickness; I does not), the reading carrying a
 * relative noise of standard deviation noise:
 * (p - I)^2 - 2 (p - I) L E s^3 + L^2 E s^6 + noise^2 E M^2. */
double pf_gap_cubic_mse(double p, double L, double I, double sd, double noise);
/* The CSV of o->sizes begun (its header; 0 when not asked), and a hidden
 * twin of this kind added to it: its size (the truth's, the self-test's),
 * the hidden effect's (the menu's first) size in the report, its verdict
 * and whether it tops the ladder.  0, or -1 naming the file. */
int pf_gap_sizes_begin(const pf_gap_selftest_opts *o, char *err, size_t errlen);
int pf_gap_sizes_add(const pf_gap_selftest_opts *o, const char *kind, double size,
                     const pf_gap_summary *s, int top, char *err, size_t errlen);
/* 0 when o->only is NULL or names kind (one of n names), else 1; -1 with a
 * message when it names none of them. */
int pf_gap_only(const pf_gap_selftest_opts *o, const char *const *names, int n, int kind,
                char *err, size_t errlen);
/* 1 when a twin is scored against its true shrink: a hidden effect of at
 * least three times the noise (size). */
int pf_gap_tally_scored(pf_gap_role role, double size);
/* Scores the diagnosis s of a twin of this kind: with nothing hidden a hit
 * is anything accepted, off the menu "unexplained", hidden the effect (the
 * menu's first) on top of the ladder, its interval against truth when
 * pf_gap_tally_scored. */
void pf_gap_tally_add(pf_gap_tally *t, int kind, pf_gap_role role, double size,
                      const pf_gap_summary *s, double truth);
/* One twin run (pf_gap_twin_run, write(ctx, ...)) and scored into t as a
 * twin of this kind and role (pf_gap_tally_add), *size read after the run
 * (the writer measures it), truth(ctx, ...) giving its true shrink when it
 * is scored: 0, or the run's or the truth's failure. */
typedef int (*pf_gap_twin_truth_fn)(void *ctx, const pf_gap_summary *s, double *shrink,
                                    char *err, size_t errlen);
int pf_gap_twin_score(const pf_entries *e, pf_gap_twin_writer write, pf_gap_twin_truth_fn truth,
                      void *ctx, int kind, pf_gap_role role, const double *size,
                      pf_gap_tally *t, char *err, size_t errlen);
/* The population's squared errors (pf_gap_cubic_mse, into *sb for the
 * base, *se for the effect) of the held-out predictions from *row on, for
 * nrep replicates at condition cond of the nominal rows whose reading
 * (column 1) w keeps: all the whole truth, law its part that scales with
 * the thickness cubed (column 3 each); stops a replicate at the first row
 * the predictions do not hold (pf_gap_twin_truth counts them). */
void pf_gap_cubic_rows(const pf_gap_summary *s, double cond, int nrep, const pf_rig_table *all,
                       const pf_rig_table *law, const pf_window *w, double sd, double noise,
                       int *row, double *sb, double *se);
/* A self-test's keys for one hidden effect: recovery_rate_NAME, NAME_scored,
 * coverage_NAME. */
void pf_gap_json_family(pf_json *j, const char *name, int hits, int n, int covered);
/* A self-test's JSON object begun: its menu (NULL: none, the bending one's
 * summary has no key) and the twins per scenario. */
void pf_gap_selftest_json_begin(pf_json *j, const char *menu, int ntwins);
/* The hidden-effect twins scored, their sizes' range and how many were
 * below 3 times the noise. */
void pf_gap_json_hidden(pf_json *j, int scored, double size_lo, double size_hi, int nsmall);
/* A self-test's JSON object closed, written to o->json when asked, freed:
 * 0, or -1 with a message. */
int pf_gap_selftest_json_end(pf_json *j, const pf_gap_selftest_opts *o, char *err,
                             size_t errlen);
/* DIR/twin.csv opened with its comment line and column names (NULL with a
 * message); closed with the close's failure folded into rc. */
FILE *pf_gap_twin_csv(const char *dir, const char *columns, char *err, size_t errlen);
int pf_gap_twin_close(FILE *f, const char *dir, int rc, char *err, size_t errlen);
/* DIR/name holding text: 0, or nonzero when it cannot be written. */
int pf_gap_twin_text(const char *dir, const char *name, const char *text);

/* gap_where.c */
/* The size (held-out error an effect removes over the noise) from which the
 * twins recover 89-100 % of hidden effects, below it 36-78 % (docs/gap.md). */
#define PF_GAP_DETECTABLE 3.0
/* The same for the effects of a rig parameter, measured by their own twins
 * (every twin above it recovered; docs/gap.md, "Detectable sizes"). */
#define PF_GAP_DETECT_ZERO 1.0
#define PF_GAP_DETECT_DRIFT 2.5
#define PF_GAP_DETECT_INERTIA 2.5
#define PF_GAP_DETECT_FRICTION 3.0
/* the drive compliance: twins at CDRIVE 0.02-0.07 rad/(N mm) on the
 * Voigt-Kelvin design of tests/test_gap_compliance.c, every one of the 31
 * above 4.5 recovered (of 140; the largest miss 4.46) */
#define PF_GAP_DETECT_COMPLIANCE 4.5
/* Measured with the self-tests' --only KIND --sizes (docs/gap.md,
 * "Detectable sizes"), in the report's size (size_over_noise), each the
 * smallest from which every twin of the run was accepted.  Interface twins
 * (the friction sled, one velocity held out, 20 a kind): the viscous term
 * (PF_FRIC's ETA) on every one of the 18 from 0.88 (the largest miss
 * 0.46); the Stribeck term (DMU, VS) on every one of the 13 from 1.32 (the
 * largest miss 0.83); the temperature (QMU, three temperatures) on all 20,
 * the smallest 1.43. */
#define PF_GAP_DETECT_FRIC_VISCOUS 0.9
#define PF_GAP_DETECT_FRIC_STRIBECK 1.3
#define PF_GAP_DETECT_FRIC_TEMPERATURE 1.5
/* Woven thermal twins, the shear stiffness' temperature (the model layer's
 * QG, 22 twins): accepted on every one of the 16 from 0.49 (the largest
 * miss 0.29). */
#define PF_GAP_DETECT_WOVEN_STIFFNESS 0.5
/* Woven twins, the inter-yarn friction (PF_WOVEN's tauf, the Fig. 39
 * validation, bootstrap-t, 40 twins): not every twin above any size (one
 * miss at 6.18), so the docs' 90 % rule: from 2.5, 25 of the 26 accepted,
 * 11 of 11 between 2.5 and 5 (the misses 1.24-2.32 and 6.18). */
#define PF_GAP_DETECT_WOVEN_FRICTION 2.5
/* Woven twins in the report's size (docs/gap.md, "Detectable sizes"): the
 * matrix viscosity (PF_WOVEN's eta, 30 twins; the 90 % rule: 9 of the 10
 * from 2.41 accepted, every one from 3.43); the viscosity's temperature
 * (qv, thermal design, 45 twins: every one from 0.61, the largest miss
 * 0.54); the locking angle's temperature (the model layer's DGLOCK,
 * thermal design with locking, 31 twins: every one from 0.81, the largest
 * miss 0.75). */
#define PF_GAP_DETECT_WOVEN_RATE 2.4
#define PF_GAP_DETECT_WOVEN_TEMPERATURE 0.6
#define PF_GAP_DETECT_WOVEN_LOCKING 0.8
/* Bending shear thinning (the cross model's mc of PF_BEND_VK against a
 * constant viscosity; the bending self-test's thinning twins, 60, one speed
 * held out): accepted on every one of the 49 from 8.59 in the report's
 * size (the largest miss 6.29). */
#define PF_GAP_DETECT_THINNING 8.6
/* A rotation-bending pivot offset scales the curvature, kappa = phi /
 * (L + OFFSET), and every law on the menu takes a scale up in its own
 * parameters on one bending length: its 60 twins (OFFSET 0.5-10 mm on
 * 20 mm) left a size of 0 and nothing accepted.  No size detects it. */
#define PF_GAP_DETECT_NEVER INFINITY
int pf_gap_conditions(const pf_curves *cs, double *v, int max);
/* Whether curve c of cs is in regime q's conditions (every column equal). */
int pf_gap_in_regime(const pf_curves *cs, const pf_curve *c, const pf_gap_regime *q);
/* The regimes of cs's curves into q (room for PF_GAP_MAX_COND tuples x
 * PF_GAP_MAX_PHASES): each tuple of condition values (grouped by the
 * held-out condition's values, in curve order) x the plan's phases, their
 * statistics zero; their count. */
int pf_gap_regimes(const pf_curves *cs, const pf_gap_plan *p, pf_gap_regime *q);
double pf_gap_noise(const pf_curves *cs, const pf_gap_regime *q);
double pf_gap_pooled_noise2(const pf_curves *cs, const pf_gap_plan *p);
double pf_gap_regime_rmse(const pf_gap_fitted *m, const pf_gap_regime *q);
/* The noise of every regime of the base's curves (g->reg) and the pooled
 * noise: before any fit, since RSSN fits floor |data| at it. */
void pf_gap_noise_regimes(pf_gap_state *g);
/* The noise at curve c's point x (its regime's, else the pooled one; 0 when
 * there is none): the floor of RSSN's denominators (ctx: the state). */
double pf_gap_floor(const void *ctx, const pf_curve *c, double x);
int pf_gap_where(pf_gap_state *g, char *err, size_t errlen);
void pf_gap_where_validation(pf_gap_state *g);

/* gap_report.c */
void pf_gap_report(const pf_gap_state *g);
/* gap_output.c: the JSON summary (json) and, in dir, where.csv,
 * effects.csv, regimes.csv, heldout.csv (+ PNGs when gnuplot runs): all of
 * them or none; each skipped when NULL. */
int pf_gap_write(const pf_gap_state *g, const char *json, const char *dir, char *err,
                 size_t errlen);
void pf_gap_json(const pf_gap_state *g, pf_json *j);

#endif
