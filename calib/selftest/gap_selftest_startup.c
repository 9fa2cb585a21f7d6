/* plyform gap --selftest --menu startup: twins of the start-up diagnosis
 * (fixtures/plans/bending_virtual_startup.inp's design).
 *
 * Data: the rotation-bending rig at 0.1 / 1 / 10 rpm, its drive a servo
 * (WN, ZETA below) lagging the command, a Voigt-Kelvin section (E, ETA),
 * NREP replicates per speed whose thickness scatters normally (THICK_SD),
 * 0.5 % noise on the moment; each curve's time and measured rotation are
 * written with its moment, as a lab's records.  Base: VK driven by the
 * records (DRIVE=RECORD; E, eta free).  Held out: one specimen at a time
 * (HOLDOUT=SPECIMEN: the inertia shows at the fast speeds only).  Window
 * 0.003-0.5 rad; the cases' increments are the records' rows (INC = NINC),
 * so that a VK truth and the VK base differ by nothing but the effect.
 * Scenarios:
 *   inertia  the shaft moment includes J phi'' (J log-uniform), menu {drive
 *            inertia on the measured acceleration (J free)}: recovered when
 *            it is accepted (the ladder's top);
 *   none     J = 0: a false positive when it is accepted;
 *   offmenu  J = 0 and a fixture friction (MF_OFF beyond PHIF_OFF), menu
 *            {drive inertia}: detected when the report says the gap is not
 *            explained.
 * Coverage: the hidden twins whose interval holds the shrink of the fitted
 * models (their held-out predictions) on the twin's population, exactly: the
 * law's moment L scales with the thickness cubed and the inertia's I does
 * not, so with s = t / t0 ~ N(1, THICK_SD^2), E(b - M)^2 = (b - I)^2 - 2 (b -
 * I) L E s^3 + L^2 E s^6, plus NOISE^2 E M^2.  The size of a hidden effect,
 * measured without the tool: the RMSE the best VK law leaves on the nominal
 * truth (M is linear in E and eta on given kinematics: least squares on the
 * elastic and viscous parts), over the RMSE of the data about it. */
#include "calib/gap_int.h"

#include "driver/io/errbuf.h"
#include "calib/fit.h"
#include "driver/io/json.h"
#include "driver/rigs/rotation_bending.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define E_MPA 125.0
#define ETA 100.0         /* MPa s */
#define T0 0.2            /* mm, nominal thickness */
#define WN 60.0           /* rad/s, the servo */
#define ZETA 0.3
#define J_LO 3e-4         /* N mm s^2: sizes about 0.5 to 80 (60 twins: 37 of 60 >= 3) */
#define J_HI 0.05
#define MF_OFF 0.08       /* N mm beyond PHIF_OFF: the off-menu friction, size about 5 */
#define PHIF_OFF 0.2
#define THICK_SD 0.02
#define NOISE 0.005
#define NREP 3
#define NINC 100          /* rig increments a run (a record's rows - 1) */
#define SKIP 0.003
static const double RPM[3] = {0.1, 1, 10};

typedef enum { ST_INERTIA, ST_NONE, ST_OFFMENU, ST_KINDS } skind;

/* Every kind's name (--only). */
static const char *const KIND_NAME[ST_KINDS] = {"inertia", "none", "offmenu"};

typedef struct {
    skind kind;
    double J;
    unsigned long long rng;
    double size;
} stwin;

/* One run at a speed with thickness t: the section's props scaled by t,
 * eta as given (0: elastic only), inertia J, the off-menu friction when
 * friction is set. */
static int run(const pf_entries *e, double rpm, double t, double eta, double J, int friction,
               pf_rig_table *tb, char *err, size_t errlen)
{
    double p[12] = {t, 1, 0, 90, 1, 1, 0, E_MPA, eta > 0 ? eta : 1e-9, 0, 0, 1};
    pf_section_case sec = {.thickness = t, .nprops = 12, .nstatev = 7, .props = p};
    snprintf(sec.elset, sizeof sec.elset, "PF_BEND_VK_STARTUP");
    pf_rotbend_setup s = {.rpm = rpm, .length = 20, .width = 25, .phi_max = 0.5, .n = NINC,
                          .every = 1, .entry = PF_SENTRY_UGENS, .inertia = 1, .wn = WN,
                          .zeta = ZETA, .J = J, .friction = friction,
                          .mf = MF_OFF, .phi_f = PHIF_OFF};
    return pf_rotbend_run(&sec, e, &s, tb, err, errlen);
}

/* The nominal truth at a speed, split: the law's moment L (VK alone), its
 * elastic part Le, and the whole truth (with the inertia or the off-menu
 * friction), per rig row. */
typedef struct {
    pf_rig_table law, elastic, all;
} nominal;

static int nominal_open(const pf_entries *e, const stwin *tw, double rpm, nominal *n,
                        char *err, size_t errlen)
{
    memset(n, 0, sizeof *n);
    return run(e, rpm, T0, ETA, 0, 0, &n->law, err, errlen) ||
           run(e, rpm, T0, 0, 0, 0, &n->elastic, err, errlen) ||
           run(e, rpm, T0, ETA, tw->J, tw->kind == ST_OFFMENU, &n->all, err, errlen);
}

static void nominal_close(nominal *n)
{
    pf_rig_table_free(&n->law), pf_rig_table_free(&n->elastic), pf_rig_table_free(&n->all);
}

#define COL(t, r, c) ((t)->v[(size_t)(r) * (t)->ncols + (c)])

/* The data (DIR/twin.csv) and the twin's size. */
static int write_data(const pf_entries *e, stwin *tw, const char *dir, char *err,
                      size_t errlen)
{
    FILE *f = pf_gap_twin_csv(dir, "curve,rate_rpm,time_s,angle_rad,moment_Nmm", err, errlen);
    if (!f)
        return -1;
    double A[3] = {0, 0, 0}, b[2] = {0, 0}, mm = 0, se = 0;   /* normal equations, |M|^2 */
    long np = 0;
    int rc = 0;
    for (int i = 0; rc == 0 && i < 3; i++) {
        nominal n;
        if ((rc = nominal_open(e, tw, RPM[i], &n, err, errlen)) != 0) {
            nominal_close(&n);
            break;
        }
        for (int r = 0; r < n.all.nrows; r++) {
            if (COL(&n.all, r, 1) < SKIP)
                continue;
            double le = COL(&n.elastic, r, 3), lv = COL(&n.law, r, 3) - le, m = COL(&n.all, r, 3);
            A[0] += le * le, A[1] += le * lv, A[2] += lv * lv, b[0] += le * m, b[1] += lv * m;
            mm += m * m;
        }
        for (int k = 0; rc == 0 && k < NREP; k++) {
            pf_rig_table tb;
            double t = T0 * (1 + THICK_SD * pf_fit_normal(&tw->rng));
            if ((rc = run(e, RPM[i], t, ETA, tw->J, tw->kind == ST_OFFMENU, &tb, err,
                          errlen)) != 0)
                break;
            for (int r = 0; r < tb.nrows; r++) {
                double y = COL(&tb, r, 3) * (1 + NOISE * sqrt(3.0) *
                                                     (2 * pf_fit_uniform(&tw->rng) - 1));
                fprintf(f, "s%g_%d,%g,%.17g,%.17g,%.17g\n", RPM[i], k, RPM[i], COL(&tb, r, 0),
                        COL(&tb, r, 1), y);
                if (COL(&tb, r, 1) >= SKIP)
                    se += (COL(&n.all, r, 3) - y) * (COL(&n.all, r, 3) - y), np++;
            }
            pf_rig_table_free(&tb);
        }
        nominal_close(&n);
    }
    rc = pf_gap_twin_close(f, dir, rc, err, errlen);
    /* what the best VK (a Le + c Lv) leaves: |M|^2 - b^T A^-1 b */
    double det = A[0] * A[2] - A[1] * A[1];
    double fit = det > 0 ? (A[2] * b[0] * b[0] - 2 * A[1] * b[0] * b[1] + A[0] * b[1] * b[1]) /
                               det : 0.0;
    tw->size = np ? sqrt(NREP * fmax(mm - fit, 0.0) / np) / sqrt(se / np) : NAN;
    return rc;
}

#define CASE_HEAD \
    "*SHELL GENERAL SECTION, ELSET=PF_BEND_VK_T, USER, PROPERTIES=12, VARIABLES=7\n" \
    " 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 300.\n 500., 0., 0., 1.\n" \
    "*RIG, TYPE=ROTATION BENDING, LENGTH=20, WIDTH=25, INC=100, DRIVE=RECORD, TIME=time_s"
#define CASE_TAIL \
    "\n*FIT, DATA=twin.csv, CURVE=curve, X=angle_rad, Y=moment_Nmm, COND1=rate_rpm, " \
    "XMAX=0.5, SKIP=0.003, OPTIMIZER=LEVENBERG MARQUARDT\n*FREE\n 8, 1., 10000.\n" \
    " 9, 1., 100000.\n"

static int write_cases(const char *dir, const pf_gap_selftest_opts *o)
{
    char plan[512];
    snprintf(plan, sizeof plan, "*GAP, NAME=startup_twin, HOLDOUT=SPECIMEN\n"
             "*BASE, CASE=vk.inp\n*EFFECT, NAME=drive inertia, CASE=inertia.inp, RIG\n"
             "*REGIMES\n 0.003, 0.05, 0.5\n*BOOTSTRAP, B=200, SEED=5%s\n",
             pf_gap_selftest_interval(o, 0));
    return pf_gap_twin_text(dir, "vk.inp", CASE_HEAD CASE_TAIL) |
           pf_gap_twin_text(dir, "inertia.inp", CASE_HEAD ", INERTIA, J=0.0003" CASE_TAIL
                            "*FREE, RIG\n J, 0., 0.5\n") |
           pf_gap_twin_text(dir, "plan.inp", plan);
}

/* The shrink the interval should hold (see the top): the held-out
 * predictions, in the order the twin wrote its curves, on the population. */
static int population_shrink(const pf_entries *e, const stwin *tw, const pf_gap_summary *s,
                             double *shrink, char *err, size_t errlen)
{
    const pf_window keep = {-HUGE_VAL, HUGE_VAL, SKIP};
    double sb = 0, se = 0;
    int row = 0;
    for (int i = 0; i < 3; i++) {
        nominal n;
        if (nominal_open(e, tw, RPM[i], &n, err, errlen)) {
            nominal_close(&n);
            return -1;
        }
        pf_gap_cubic_rows(s, RPM[i], NREP, &n.all, &n.law, &keep, THICK_SD, NOISE, &row, &sb,
                          &se);
        nominal_close(&n);
    }
    return pf_gap_twin_truth("start-up", row, s, sb, se, shrink, err, errlen);
}

_Static_assert(ST_KINDS <= PF_GAP_TALLY_KINDS, "the start-up twins' kinds fit a tally");

typedef struct {
    const pf_entries *e;
    stwin *tw;
    const pf_gap_selftest_opts *o;
} stwin_job;

static int write_twin(void *ctx, const char *dir, char *err, size_t errlen)
{
    stwin_job *j = ctx;
    return write_data(j->e, j->tw, dir, err, errlen) ? -1 : write_cases(dir, j->o) ? 1 : 0;
}

static int twin_truth(void *ctx, const pf_gap_summary *s, double *shrink, char *err,
                      size_t errlen)
{
    stwin_job *j = ctx;
    return population_shrink(j->e, j->tw, s, shrink, err, errlen);
}

static int one_twin(const pf_entries *e, stwin *tw, const pf_gap_selftest_opts *o,
                    pf_gap_tally *t, char *err, size_t errlen)
{
    stwin_job j = {e, tw, o};
    int k = tw->kind;
    pf_gap_role role = k == ST_NONE      ? PF_GAP_NOTHING_HIDDEN
                       : k == ST_OFFMENU ? PF_GAP_OFF_MENU
                                         : PF_GAP_HIDDEN;
    return pf_gap_twin_score(e, write_twin, twin_truth, &j, k, role, &tw->size, t, err, errlen);
}

static void report(const pf_gap_tally *t, const pf_gap_selftest_opts *o)
{
    printf("plyform gap self-test: %d twin%s per scenario (start-up, measured drive, one "
           "specimen out, curve-bootstrap intervals%s)\n", o->ntwins, o->ntwins == 1 ? "" : "s",
           pf_gap_selftest_interval(o, 0));
    printf("  hidden drive inertia, sizes %.1f-%.1f x noise  recovered %7s  (%d twins, "
           "target >= 90)\n", t->size_lo, t->size_hi,
           PF_GAP_PCT(t->hits[ST_INERTIA], t->n[ST_INERTIA], 1), t->n[ST_INERTIA]);
    printf("  ... below three times the noise    %7s  (%d twins, not scored)\n",
           PF_GAP_PCT(t->small_hits, t->nsmall, 1), t->nsmall);
    printf("  false positives, nothing hidden    %7s  (target <= 10)\n",
           PF_GAP_PCT(t->hits[ST_NONE], t->n[ST_NONE], 1));
    printf("  shrink intervals holding the truth %7s  (target 90-98)\n",
           PF_GAP_PCT(t->covered[ST_INERTIA], t->n[ST_INERTIA], 1));
    printf("  off-menu effect reported unexplained %7s\n",
           PF_GAP_PCT(t->hits[ST_OFFMENU], t->n[ST_OFFMENU], 1));
}

int pf_gap_selftest_startup(const pf_entries *e, const pf_gap_selftest_opts *o, char *err,
                            size_t errlen)
{
    if (o->refit) {
        pf_errbuf(err, errlen, "--refit %d: the start-up twins hold out one specimen at a "
                  "time, which has no refit intervals", o->refit);
        return -1;
    }
    pf_gap_tally t = {.size_lo = INFINITY};
    int rc = 0;
    for (int k = 0; rc == 0 && k < o->ntwins; k++)
        for (int kind = 0; rc == 0 && kind < ST_KINDS; kind++) {
            if ((rc = pf_gap_only(o, KIND_NAME, ST_KINDS, kind, err, errlen)) != 0) {
                rc = rc < 0 ? rc : 0;
                continue;
            }
            stwin tw = {(skind)kind, 0, 0xBF58476D1CE4E5B9ULL * (unsigned long long)(3 * k + kind
                                                                                  + 1), NAN};
            double u = pf_fit_uniform(&tw.rng);
            if (kind == ST_INERTIA)
                tw.J = J_LO * pow(J_HI / J_LO, u);
            pf_gap_selftest_step(o, k * ST_KINDS + kind, o->ntwins * ST_KINDS);
            rc = one_twin(e, &tw, o, &t, err, errlen);
        }
    pf_gap_selftest_step(o, o->ntwins * ST_KINDS, o->ntwins * ST_KINDS);
    if (rc)
        return rc;
    report(&t, o);
    pf_json j;
    pf_gap_selftest_json_begin(&j, "startup", o->ntwins);
    pf_json_number(&j, "recovery_rate", pf_gap_rate(t.hits[ST_INERTIA], t.n[ST_INERTIA]));
    pf_gap_json_hidden(&j, t.n[ST_INERTIA], t.size_lo, t.size_hi, t.nsmall);
    pf_json_number(&j, "recovery_rate_below_3x", pf_gap_rate(t.small_hits, t.nsmall));
    pf_json_number(&j, "false_positive_rate", pf_gap_rate(t.hits[ST_NONE], t.n[ST_NONE]));
    pf_json_number(&j, "coverage", pf_gap_rate(t.covered[ST_INERTIA], t.n[ST_INERTIA]));
    pf_json_number(&j, "offmenu_detected", pf_gap_rate(t.hits[ST_OFFMENU], t.n[ST_OFFMENU]));
    return pf_gap_selftest_json_end(&j, o, err, errlen);
}
