/* plyform gap --selftest --menu readings: twins of effects in the rig's
 * readings rather than in the law, which a richer law cannot express.
 *
 * Data: the rotation-bending rig at 0.1 / 1 / 10 rpm, an elastic section
 * (E), NREP replicates per speed whose thickness scatters normally
 * (THICK_SD), 0.5 % noise on the moment, window 0.05-0.5 rad read.  Base:
 * elastic (E free), one speed held out at a time; on every menu a
 * Voigt-Kelvin rate dependence too, the law effect a reading effect must
 * not be taken for.  Scenarios:
 *   zero   the rotation column reads phi - phi0 (phi0 log-uniform): the
 *          curve shifted in rotation, a moment offset E I phi0 / L_b alike
 *          at every speed, which a viscous offset (proportional to the
 *          speed) cannot give; menu {zero offset (PHI0 free), drift, VK}:
 *          recovered when the zero offset is the ladder's top;
 *   drift  the moment column reads M + mdrift t (mdrift log-uniform): a
 *          moment growing with the test's time, largest in rotation at
 *          the slowest speed, the opposite of a viscous term; menu {drift
 *          (MDRIFT free), zero offset, VK}: recovered when the drift is
 *          the top;
 *   none   neither; menu {zero offset, drift, VK}: a false positive when
 *          any is accepted;
 *   offmenu a fixture friction (MF_OFF beyond PHIF_OFF), neither reading
 *          effect; menu {zero offset, drift, VK}: detected when the report
 *          says the gap is not explained;
 *   pivot  a pivot offset (offset log-uniform): the bending length L_b +
 *          offset, a pure scale of the curvature that the elastic law's E
 *          takes up exactly (E L_b / (L_b + offset)), so its size is 0 and
 *          nothing may be accepted; menu {pivot offset (OFFSET free), zero
 *          offset, drift, VK}: a false positive when any is accepted.
 * Coverage: the hidden twins whose interval holds the shrink of the fitted
 * models on the twin's population, exactly (pf_gap_cubic_mse: the law's
 * moment, the zero offset's included, scales with the thickness cubed and
 * the drift and the friction do not).  The size of a hidden effect, measured without the
 * tool: the RMSE the best elastic law leaves on the nominal truth (E by
 * least squares at the readings), over the RMSE of the data about it. */
#include "calib/gap_int.h"

#include "calib/fit.h"
#include "calib/measure.h"
#include "driver/io/errbuf.h"
#include "driver/io/interp.h"
#include "driver/io/json.h"
#include "driver/rigs/rotation_bending.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define E_MPA 125.0
#define T0 0.2             /* mm, nominal thickness */
#define PHI0_LO 0.05       /* rad: the hidden zero offsets, sizes about 1 to 6.5 */
#define PHI0_HI 0.8
#define DRIFT_LO 5e-5      /* N mm/s: the hidden drifts, sizes about 0.3 to 38 */
#define DRIFT_HI 5e-3
#define OFFSET_LO 0.5      /* mm: the hidden pivot offsets, on L_b = 20 mm */
#define OFFSET_HI 10.0
#define MF_OFF 0.02        /* N mm beyond PHIF_OFF: the off-menu friction */
#define PHIF_OFF 0.2
#define THICK_SD 0.02
#define NOISE 0.005
#define NREP 3
#define NINC 52            /* the cases' INC, to ROTATION = PHI_MAX */
#define PHI_MAX 0.52
static const double RPM[3] = {0.1, 1, 10};
static const pf_window WINDOW = {-HUGE_VAL, 0.5, 0.05};

typedef enum { RD_ZERO, RD_DRIFT, RD_NONE, RD_OFFMENU, RD_PIVOT, RD_KINDS } rkind;

/* Every kind's name (--only). */
static const char *const KIND_NAME[RD_KINDS] = {"zero", "drift", "none", "offmenu", "pivot"};

typedef struct {
    rkind kind;
    double phi0, mdrift, offset;
    unsigned long long rng;
    double size;
} rtwin;

/* One run at a speed with thickness t: the twin's zero offset when zero is
 * set, its drift, friction (what does not scale with the thickness) or
 * pivot offset when more is set, and the run long enough (ROTATION + extra) to share the
 * truth's time grid. */
static int run(const pf_entries *e, const rtwin *tw, double rpm, double t, int zero, int more,
               double extra, pf_rig_table *tb, char *err, size_t errlen)
{
    double p[8] = {t, 1, 0, 90, 1, 1, 0, E_MPA};
    pf_section_case sec = {.thickness = t, .nprops = 8, .nstatev = 3, .props = p};
    snprintf(sec.elset, sizeof sec.elset, "PF_BEND_ELASTIC_READ");
    pf_rotbend_setup s = {.rpm = rpm, .length = 20, .width = 25, .phi_max = PHI_MAX + extra,
                          .n = NINC, .every = 1, .entry = PF_SENTRY_UGENS, .zero = zero,
                          .phi0 = tw->phi0, .drift = more && tw->kind == RD_DRIFT,
                          .mdrift = tw->mdrift, .friction = more && tw->kind == RD_OFFMENU,
                          .mf = MF_OFF, .phi_f = PHIF_OFF,
                          .pivot = more && tw->kind == RD_PIVOT, .offset = tw->offset};
    return pf_rotbend_run(&sec, e, &s, tb, err, errlen);
}

/* The nominal truth at a speed: the whole (all), the law's moment with the
 * zero offset but no drift or friction (law), and the base's moment on the
 * true rotation (el), run on the truth's time grid. */
typedef struct {
    pf_rig_table all, law, el;
} nominal;

static int nominal_open(const pf_entries *e, const rtwin *tw, double rpm, nominal *n, char *err,
                        size_t errlen)
{
    memset(n, 0, sizeof *n);
    int z = tw->kind == RD_ZERO;
    return run(e, tw, rpm, T0, z, 1, 0, &n->all, err, errlen) ||
           run(e, tw, rpm, T0, z, 0, 0, &n->law, err, errlen) ||
           run(e, tw, rpm, T0, 0, 0, z ? tw->phi0 : 0, &n->el, err, errlen);
}

static void nominal_close(nominal *n)
{
    pf_rig_table_free(&n->all), pf_rig_table_free(&n->law), pf_rig_table_free(&n->el);
}

#define COL(t, r, c) ((t)->v[(size_t)(r) * (t)->ncols + (c)])

/* The base's moment at the reading x (its run's rotation is the true one). */
static double base_at(const pf_rig_table *t, double x)
{
    return pf_interp(t->v + 1, t->v + 3, (size_t)t->ncols, t->nrows, x, PF_INTERP_CLAMP);
}

/* The data (DIR/twin.csv) and the twin's size. */
static int write_data(const pf_entries *e, rtwin *tw, const char *dir, char *err,
                      size_t errlen)
{
    FILE *f = pf_gap_twin_csv(dir, "curve,rate_rpm,angle_rad,moment_Nmm", err, errlen);
    if (!f)
        return -1;
    double A = 0, b = 0, mm = 0, se = 0;   /* normal equation, |M|^2 */
    long np = 0;
    int rc = 0;
    for (int i = 0; rc == 0 && i < 3; i++) {
        nominal n;
        if ((rc = nominal_open(e, tw, RPM[i], &n, err, errlen)) != 0) {
            nominal_close(&n);
            break;
        }
        for (int r = 0; r < n.all.nrows; r++) {
            double x = COL(&n.all, r, 1);
            if (!pf_window_keeps(&WINDOW, x))
                continue;
            double le = base_at(&n.el, x), m = COL(&n.all, r, 3);
            A += le * le, b += le * m, mm += m * m;
        }
        for (int k = 0; rc == 0 && k < NREP; k++) {
            pf_rig_table tb;
            double t = T0 * (1 + THICK_SD * pf_fit_normal(&tw->rng));
            if ((rc = run(e, tw, RPM[i], t, tw->kind == RD_ZERO, 1, 0, &tb, err, errlen)) != 0)
                break;
            for (int r = 1; r < tb.nrows; r++) {
                double y = COL(&tb, r, 3) * (1 + NOISE * sqrt(3.0) *
                                                     (2 * pf_fit_uniform(&tw->rng) - 1));
                fprintf(f, "r%g_%d,%g,%.17g,%.17g\n", RPM[i], k, RPM[i], COL(&tb, r, 1), y);
                if (pf_window_keeps(&WINDOW, COL(&tb, r, 1)))
                    se += (COL(&n.all, r, 3) - y) * (COL(&n.all, r, 3) - y), np++;
            }
            pf_rig_table_free(&tb);
        }
        nominal_close(&n);
    }
    rc = pf_gap_twin_close(f, dir, rc, err, errlen);
    /* what the best elastic law (a Le) leaves: |M|^2 - b^2 / A */
    double fit = A > 0 ? b * b / A : 0.0;
    tw->size = np ? sqrt(NREP * fmax(mm - fit, 0.0) / np) / sqrt(se / np) : NAN;
    return rc;
}

#define CASE_HEAD \
    "*SHELL GENERAL SECTION, ELSET=PF_BEND_ELASTIC_T, USER, PROPERTIES=8, VARIABLES=3\n" \
    " 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 300.\n"
#define CASE_RIG "*RIG, TYPE=ROTATION BENDING, LENGTH=20, WIDTH=25, ROTATION=0.52, INC=52"
#define CASE_TAIL \
    "\n*FIT, DATA=twin.csv, CURVE=curve, X=angle_rad, Y=moment_Nmm, COND1=rate_rpm, " \
    "XMAX=0.5, SKIP=0.05, OPTIMIZER=LEVENBERG MARQUARDT\n*FREE\n 8, 1., 10000.\n"
#define CASE_VK \
    "*SHELL GENERAL SECTION, ELSET=PF_BEND_VK_T, USER, PROPERTIES=12, VARIABLES=7\n" \
    " 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 300.\n 500., 0., 0., 1.\n" CASE_RIG CASE_TAIL \
    " 9, 1., 100000.\n"

static int write_cases(const char *dir, const rtwin *tw, const pf_gap_selftest_opts *o)
{
    static const char *const zero = "*EFFECT, NAME=zero offset, CASE=zero.inp, RIG\n";
    static const char *const drift = "*EFFECT, NAME=drift, CASE=drift.inp, RIG\n";
    static const char *const pivot = "*EFFECT, NAME=pivot offset, CASE=pivot.inp, RIG\n";
    char plan[768];
    /* the hidden effect first on its menu (the tally reads effect 0) */
    snprintf(plan, sizeof plan, "*GAP, NAME=readings_twin, HOLDOUT=SPECIMEN\n"
             "*BASE, CASE=elastic.inp\n%s%s%s*EFFECT, NAME=vk, CASE=vk.inp\n"
             "*REGIMES\n 0.05, 0.25, 0.5\n*BOOTSTRAP, B=200, SEED=5%s\n",
             tw->kind == RD_PIVOT ? pivot : "", tw->kind == RD_DRIFT ? drift : zero,
             tw->kind == RD_DRIFT ? zero : drift, pf_gap_selftest_interval(o, 0));
    return pf_gap_twin_text(dir, "elastic.inp", CASE_HEAD CASE_RIG CASE_TAIL) |
           pf_gap_twin_text(dir, "vk.inp", CASE_VK) |
           pf_gap_twin_text(dir, "zero.inp", CASE_HEAD CASE_RIG ", ZERO, PHI0=0." CASE_TAIL
                            "*FREE, RIG\n PHI0, -0.1, 1.\n") |
           pf_gap_twin_text(dir, "drift.inp", CASE_HEAD CASE_RIG ", DRIFT, MDRIFT=0." CASE_TAIL
                            "*FREE, RIG\n MDRIFT, -0.01, 0.01\n") |
           pf_gap_twin_text(dir, "pivot.inp", CASE_HEAD CASE_RIG ", PIVOT, OFFSET=0." CASE_TAIL
                            "*FREE, RIG\n OFFSET, -10., 20.\n") |
           pf_gap_twin_text(dir, "plan.inp", plan);
}

/* The shrink the interval should hold: the held-out predictions, in the
 * order the twin wrote its curves, on the population. */
static int population_shrink(const pf_entries *e, const rtwin *tw, const pf_gap_summary *s,
                             double *shrink, char *err, size_t errlen)
{
    double sb = 0, se = 0;
    int row = 0;
    for (int i = 0; i < 3; i++) {
        nominal n;
        if (nominal_open(e, tw, RPM[i], &n, err, errlen)) {
            nominal_close(&n);
            return -1;
        }
        pf_gap_cubic_rows(s, RPM[i], NREP, &n.all, &n.law, &WINDOW, THICK_SD, NOISE, &row, &sb,
                          &se);
        nominal_close(&n);
    }
    return pf_gap_twin_truth("readings", row, s, sb, se, shrink, err, errlen);
}

_Static_assert(RD_KINDS <= PF_GAP_TALLY_KINDS, "the readings twins' kinds fit a tally");

typedef struct {
    const pf_entries *e;
    rtwin *tw;
    const pf_gap_selftest_opts *o;
} rtwin_job;

static int write_twin(void *ctx, const char *dir, char *err, size_t errlen)
{
    rtwin_job *j = ctx;
    return write_data(j->e, j->tw, dir, err, errlen) ? -1 : write_cases(dir, j->tw, j->o) ? 1
                                                                                          : 0;
}

static int twin_truth(void *ctx, const pf_gap_summary *s, double *shrink, char *err,
                      size_t errlen)
{
    rtwin_job *j = ctx;
    return population_shrink(j->e, j->tw, s, shrink, err, errlen);
}

static int one_twin(const pf_entries *e, rtwin *tw, const pf_gap_selftest_opts *o,
                    pf_gap_tally *t, char *err, size_t errlen)
{
    rtwin_job j = {e, tw, o};
    /* a pivot offset is nothing the elastic data can show (size 0) */
    pf_gap_role role = tw->kind == RD_NONE || tw->kind == RD_PIVOT ? PF_GAP_NOTHING_HIDDEN
                       : tw->kind == RD_OFFMENU ? PF_GAP_OFF_MENU
                                                : PF_GAP_HIDDEN;
    return pf_gap_twin_score(e, write_twin, twin_truth, &j, tw->kind, role, &tw->size, t, err,
                             errlen);
}

static void report(const pf_gap_tally *t, const pf_gap_selftest_opts *o)
{
    printf("plyform gap self-test: %d twin%s per scenario (readings: rotation zero offset, "
           "moment drift; one specimen out, curve-bootstrap intervals%s)\n", o->ntwins,
           o->ntwins == 1 ? "" : "s", pf_gap_selftest_interval(o, 0));
    printf("  hidden zero offset                 %7s  (%d twins, target >= 90), intervals "
           "holding the truth %s\n", PF_GAP_PCT(t->hits[RD_ZERO], t->n[RD_ZERO], 1),
           t->n[RD_ZERO], PF_GAP_PCT(t->covered[RD_ZERO], t->n[RD_ZERO], 1));
    printf("  hidden moment drift                %7s  (%d twins, target >= 90), intervals "
           "holding the truth %s\n", PF_GAP_PCT(t->hits[RD_DRIFT], t->n[RD_DRIFT], 1),
           t->n[RD_DRIFT], PF_GAP_PCT(t->covered[RD_DRIFT], t->n[RD_DRIFT], 1));
    printf("  sizes %.1f-%.1f x noise; below three times the noise %s  (%d twins, not "
           "scored)\n", t->size_lo, t->size_hi, PF_GAP_PCT(t->small_hits, t->nsmall, 1),
           t->nsmall);
    printf("  false positives, nothing hidden    %7s  (target <= 10)\n",
           PF_GAP_PCT(t->hits[RD_NONE], t->n[RD_NONE], 1));
    printf("  off-menu effect reported unexplained %7s\n",
           PF_GAP_PCT(t->hits[RD_OFFMENU], t->n[RD_OFFMENU], 1));
    printf("  hidden pivot offset (taken up by E), anything accepted %7s  (target <= 10)\n",
           PF_GAP_PCT(t->hits[RD_PIVOT], t->n[RD_PIVOT], 1));
}

int pf_gap_selftest_readings(const pf_entries *e, const pf_gap_selftest_opts *o, char *err,
                             size_t errlen)
{
    if (o->refit) {
        pf_errbuf(err, errlen, "--refit %d: the readings twins hold out one specimen at a "
                  "time, which has no refit intervals", o->refit);
        return -1;
    }
    pf_gap_tally t = {.size_lo = INFINITY};
    int rc = 0;
    for (int k = 0; rc == 0 && k < o->ntwins; k++)
        for (int kind = 0; rc == 0 && kind < RD_KINDS; kind++) {
            if ((rc = pf_gap_only(o, KIND_NAME, RD_KINDS, kind, err, errlen)) != 0) {
                rc = rc < 0 ? rc : 0;
                continue;
            }
            /* the first four kinds keep their seeds of before the pivot */
            unsigned long long seed = kind < RD_PIVOT ? (unsigned long long)(RD_PIVOT * k + kind)
                                                      : (unsigned long long)(RD_PIVOT * o->ntwins + k);
            rtwin tw = {(rkind)kind, 0, 0, 0, 0x94D049BB133111EBULL * (seed + 1), NAN};
            double u = pf_fit_uniform(&tw.rng);
            if (kind == RD_ZERO)
                tw.phi0 = PHI0_LO * pow(PHI0_HI / PHI0_LO, u);
            if (kind == RD_DRIFT)
                tw.mdrift = DRIFT_LO * pow(DRIFT_HI / DRIFT_LO, u);
            if (kind == RD_PIVOT)
                tw.offset = OFFSET_LO * pow(OFFSET_HI / OFFSET_LO, u);
            pf_gap_selftest_step(o, k * RD_KINDS + kind, o->ntwins * RD_KINDS);
            rc = one_twin(e, &tw, o, &t, err, errlen);
        }
    pf_gap_selftest_step(o, o->ntwins * RD_KINDS, o->ntwins * RD_KINDS);
    if (rc)
        return rc;
    report(&t, o);
    int hits = t.hits[RD_ZERO] + t.hits[RD_DRIFT], n = t.n[RD_ZERO] + t.n[RD_DRIFT];
    pf_json j;
    pf_gap_selftest_json_begin(&j, "readings", o->ntwins);
    pf_json_number(&j, "recovery_rate", pf_gap_rate(hits, n));
    pf_gap_json_hidden(&j, n, t.size_lo, t.size_hi, t.nsmall);
    pf_json_number(&j, "recovery_rate_below_3x", pf_gap_rate(t.small_hits, t.nsmall));
    pf_json_number(&j, "false_positive_rate", pf_gap_rate(t.hits[RD_NONE], t.n[RD_NONE]));
    pf_json_number(&j, "coverage",
                   pf_gap_rate(t.covered[RD_ZERO] + t.covered[RD_DRIFT], n));
    pf_json_number(&j, "offmenu_detected", pf_gap_rate(t.hits[RD_OFFMENU], t.n[RD_OFFMENU]));
    pf_json_number(&j, "false_positive_rate_pivot", pf_gap_rate(t.hits[RD_PIVOT], t.n[RD_PIVOT]));
    pf_json_number(&j, "pivot_twins", t.n[RD_PIVOT]);
    pf_gap_json_family(&j, "zero", t.hits[RD_ZERO], t.n[RD_ZERO], t.covered[RD_ZERO]);
    pf_gap_json_family(&j, "drift", t.hits[RD_DRIFT], t.n[RD_DRIFT], t.covered[RD_DRIFT]);
    return pf_gap_selftest_json_end(&j, o, err, errlen);
}
