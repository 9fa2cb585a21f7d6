/* plyform gap: where does the simulation disagree with the lab, which
 * candidate effect explains it, and how far does the gap shrink once the
 * effect is added -- judged on held-out curves (docs/gap.md).
 *
 * This first version diagnoses with whole fit cases: the base model is one
 * `plyform fit` case, each candidate effect another case that extends it (a
 * richer law, a rig switch) with its own free props.  The plan:
 *
 *   *GAP, NAME=...
 *   *BASE, CASE=fit_elastic.inp
 *   *EFFECT, NAME=rate dependence (Voigt-Kelvin), CASE=fit_vk.inp
 *   *EFFECT, NAME=vk + friction, CASE=..., AFTER=rate dependence (Voigt-Kelvin),
 *            ADDS=fixture friction, SEPARATE=text     (a second rung)
 *   held out: one value of COND1 at a time (*GAP, BY=COND2: of another
 *   condition; HOLDOUT=SPECIMEN: one curve at a time); or, with VALIDATE=case on
 *   *BASE and every *EFFECT, fitted on CASE's data and judged on VALIDATE's
 *   (another test: same law and props, another rig and data)
 *   *REGIMES                       phase edges of the abscissa
 *    0.1, 0.2, 0.35, 0.5
 *   *BOOTSTRAP, B=200, SEED=1, REFIT=0   cluster bootstrap over curves; REFIT=n:
 *                                  pooled intervals from n refits instead
 *   *NOISE, FLOOR=x                optional: a stated uncertainty
 *   *WINDOW, XMIN=, XMAX=, SKIP=   optional: every CASE's window replaced
 *
 * WHERE: with the base model fitted on all curves, per condition and phase:
 * bias, RMSE, RMSE over the noise floor (the replicate scatter: the standard
 * deviation across the curves of one condition, interpolated on a common
 * grid), flagged above 2; residual lag-1 autocorrelation (structure the model
 * misses).  Parameter drift: the base fitted per condition.
 * WHICH / HOW FAR: every model fitted with each condition held out in turn,
 * predicting the held-out curves; shrink S = RMSE_heldout(base) /
 * RMSE_heldout(effect) with a cluster-bootstrap interval over the curves;
 * fraction of the held-out gap above noise removed.  Verdicts: "accepted"
 * (interval above 1 and > 1.2), "prefer simpler" (accepted, but a simpler
 * accepted effect's interval overlaps), "not supported" (otherwise). */
#ifndef PF_CALIB_GAP_H
#define PF_CALIB_GAP_H

#include <stddef.h>

#include "driver/hosts/userlib.h"
#include "calib/curves.h"
#include "calib/measure.h"
#include "driver/cases/schema.h"
#include "driver/io/progress.h"

#define PF_GAP_PLAN_EFFECTS 12   /* *EFFECT lines of a plan */
#define PF_GAP_MAX_EFFECTS 24    /* with the compositions the search makes */
#define PF_GAP_PATHS 3           /* paths the search keeps at a rung (near ties) */
#define PF_GAP_MAX_PHASES 12

typedef struct {
    char name[128];
    char case_path[1024];
    char validate_path[1024];   /* "" or a case on other data: fit here, predict there */
    char after[128];            /* a rung above this effect: judged against that effect */
    char adds[128];             /* the rung-1 effect this one adds (confounding check) */
    char separate[160];         /* the experiment that would tell two effects apart */
    int rig;                    /* a modifier (RIG or MODIFIER): composed onto the laws climbed */
    char other_path[1024];      /* "" or the same model on the plan's other fabric */
} pf_gap_model;

typedef struct {
    char name[64];
    pf_gap_model base;
    pf_gap_model effects[PF_GAP_MAX_EFFECTS];
    int neffects;
    double edges[PF_GAP_MAX_PHASES + 1];   /* phase edges of x */
    int nedges;
    int bootstrap;
    int refit;                             /* REFIT=n: pooled intervals from n refits */
    unsigned long seed;
    double noise_floor;                    /* > 0: stated, else from replicates */
    int pool_noise;                        /* POOL=NOISE: pooled errors in noise units */
    int boot_t;                            /* INTERVAL=T: bootstrap-t on log S, else percentile */
    int windowed;                          /* *WINDOW: replaces every CASE's window */
    pf_window window;
    int by_specimen;                       /* HOLDOUT=SPECIMEN: one curve out at a time */
    char by[32];                           /* BY=: the condition held out and grouped by
                                            * (COND2, or a column's name); "": COND1 */
    char by_at[1040];                      /* where BY= was given (file:line), for errors */
    char fabric_name[64], other_name[64];  /* a plan with two fabrics (OTHER= cases) */
} pf_gap_plan;

/* The plan checked against pf_gap_plan_schema and read; every case it
 * names is checked against its own schema too (pf_fit_case_check). */
int pf_gap_plan_read(const char *path, pf_gap_plan *plan, char *err, size_t errlen);
/* The condition column of cs that BY= names (0 without BY=), set as
 * cs->hold: 0, or -1 naming the plan's line and the columns case_path's
 * curves do have. */
int pf_gap_plan_hold(const pf_gap_plan *plan, pf_curves *cs, const char *case_path, char *err,
                     size_t errlen);
extern const pf_schema pf_gap_plan_schema;

#define PF_GAP_SUM_PRED 2048

/* What a diagnosis concluded, for callers that judge it (the self-test). */
typedef struct {
    int neffects;
    char verdict[PF_GAP_MAX_EFFECTS][24];
    double shrink[PF_GAP_MAX_EFFECTS], lo[PF_GAP_MAX_EFFECTS], hi[PF_GAP_MAX_EFFECTS];
    double size[PF_GAP_MAX_EFFECTS];   /* the report's size_over_noise (NAN: not reached) */
    double base_rmse, noise;
    int unexplained;
    /* The held-out predictions (condition, x, base, first effect, second
     * condition or NaN) of the first PF_GAP_SUM_PRED points: what a twin's
     * shrink on new data is computed from. */
    int npred;
    double pred[PF_GAP_SUM_PRED][5];
} pf_gap_summary;

/* Where a diagnosis goes: each output is skipped when NULL / 0. */
typedef struct {
    const char *json;       /* the JSON summary */
    const char *dir;        /* CSV tables and PNG plots (a folder, made if new) */
    int quiet;              /* 0: progress on stderr; < 2: the report on stdout */
    pf_gap_summary *sum;    /* the conclusions, for callers that judge them */
} pf_gap_output;

int pf_gap_run(const pf_gap_plan *plan, const pf_entries *e, const pf_gap_output *out,
               char *err, size_t errlen);

/* How a self-test runs: twins per scenario, and what its twins' plans say. */
typedef struct {
    int ntwins;
    int pool_noise;          /* bending: POOL=NOISE */
    int refit;               /* REFIT= (bending, interface) */
    int interval;            /* -1 the menu's default, else 0 PERCENTILE, 1 T */
    int procedure;           /* bending: new data sets per hidden twin for the procedure's
                                shrink (0: not computed) */
    const char *fixtures;    /* woven: the folder of cases/gap_woven_*.inp */
    const char *json;        /* the summary's file, or NULL */
    pf_progress *progress;   /* the twins done, on stderr (NULL: none) */
    /* interface, woven: one scenario alone (its name in the JSON keys), and
     * a CSV of every hidden twin's size, the report's size and verdict,
     * which the detectable sizes of docs/gap.md are read from (NULL: all
     * scenarios, no CSV) */
    const char *only, *sizes;
} pf_gap_selftest_opts;

/* The self-test on twins (docs/gap.md): JSON keys recovery_rate,
 * false_positive_rate, coverage, offmenu_detected. */
int pf_gap_selftest(const pf_entries *e, const pf_gap_selftest_opts *o, char *err,
                    size_t errlen);
/* The woven twins (gap_selftest_woven.c), from the fixture cases: the same
 * keys, the recovery per hidden effect and the sizes. */
int pf_gap_selftest_woven(const pf_entries *e, const pf_gap_selftest_opts *o, char *err,
                          size_t errlen);
/* The interface twins (gap_selftest_interface.c, friction sled): the same
 * keys as the bending self-test and the recovery per hidden effect. */
/* The start-up twins (gap_selftest_startup.c): hidden drive inertia on the
 * measured drive, one specimen held out at a time; the same keys. */
int pf_gap_selftest_startup(const pf_entries *e, const pf_gap_selftest_opts *o, char *err,
                            size_t errlen);
int pf_gap_selftest_interface(const pf_entries *e, const pf_gap_selftest_opts *o, char *err,
                              size_t errlen);
/* The readings twins (gap_selftest_readings.c): a rotation zero offset or a
 * moment drift hidden in the rotation-bending rig's readings; the same
 * keys and the recovery per hidden effect. */
int pf_gap_selftest_readings(const pf_entries *e, const pf_gap_selftest_opts *o, char *err,
                             size_t errlen);
/* The *BOOTSTRAP option a twin plan gets for o->interval (the menu's own
 * default when it is -1): ", INTERVAL=T", or "" for the percentile one. */
const char *pf_gap_selftest_interval(const pf_gap_selftest_opts *o, int default_t);
/* done of a self-test's total twins finished, on o->progress; done == total
 * clears the line for the report. */
void pf_gap_selftest_step(const pf_gap_selftest_opts *o, long done, long total);

#endif
