/* plyform gap --selftest --menu interface: twins of the interface diagnosis.
 *
 * Data: friction-sled pulls (pull-through, 100 x 50 mm, 2 mm) through PF_FRIC
 * at velocities 1, 3, 10, 30, 100 mm/s x pressures 0.05, 0.1, 0.2 MPa, NREP
 * replicates each whose friction coefficient scatters normally (MU_SD,
 * surface variability), 0.5 % noise on the force.  Base: Coulomb (mu free).
 * Hold out one velocity at a time.  The menu: viscous (eta free), adhesion
 * (tau0 free), Stribeck (dmu and vs free: four velocities per fold pin the
 * velocity scale).  Scenarios, each hidden effect first on its plan's menu:
 *   viscous   truth mu p + eta v (eta log-uniform): recovered when viscous
 *             is accepted and is the ladder's top;
 *   adhesion  truth mu p + tau0 (tau0 log-uniform): recovered likewise;
 *   stribeck  truth (mu + dmu exp(-v/vs)) p, dmu and vs log-uniform:
 *             recovered likewise;
 *   none      truth Coulomb: a false positive when any effect is accepted;
 *   offmenu   truth mu p + tau0 (OFF_TAU0), menu {viscous, Stribeck}:
 *             detected when the report says the gap is not explained;
 *   temperature  every pull also at 180, 200, 220 C (NTEMP, the curves'
 *             COND3), truth Coulomb with mu's Arrhenius factor (QMU
 *             log-uniform, TREF 200 C), menu {temperature (QMU free),
 *             viscous, adhesion, Stribeck}: recovered likewise;
 *   none_t    the same design, truth Coulomb: a false positive when any
 *             effect is accepted.
 * Coverage: the hidden twins whose interval holds the shrink of the fitted
 * models (their held-out predictions) on the twin's population, computed
 * exactly: F is linear in mu, so E(b - F)^2 = (b - F(mu))^2 + (dF/dmu MU_SD
 * mu)^2 + NOISE^2 E F^2.  The size of a hidden effect, measured without the
 * tool: the RMSE the best Coulomb law leaves on the nominal truth, over the
 * RMSE of the data about it. */
#include "calib/gap_int.h"

#include "calib/fit.h"
#include "driver/io/json.h"
#include "driver/rigs/sled.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MU 0.2
#define MU_SD 0.03        /* replicate scatter of mu, relative */
#define NOISE 0.005       /* force noise, relative standard deviation */
#define NREP 3
#define ETA_LO 1e-5       /* MPa s / mm: sizes about 1 to 40 */
#define ETA_HI 1e-3
#define TAU0_LO 1e-3      /* MPa: likewise */
#define TAU0_HI 0.1
#define OFF_TAU0 5e-3
#define DMU_LO 0.005      /* likewise */
#define DMU_HI 0.5
#define VS_LO 3.0         /* mm/s: the truth's Stribeck velocity */
#define VS_HI 30.0
#define QMU_LO 500.0      /* K: mu's activation temperature, sizes about 1 to 30 */
#define QMU_HI 12000.0
#define TREF 200.0        /* C: the temperature twins' reference */
#define TREF_ONE 20.0     /* C: the one-temperature twins' (no temperature passed) */

#define NVEL 5
#define NPRES 3
#define NTEMP 3
static const double VEL[NVEL] = {1, 3, 10, 30, 100}, PRES[NPRES] = {0.05, 0.1, 0.2};
static const double TEMP[NTEMP] = {180, 200, 220};
#define SLED_L 100.0      /* mm: the patch, as RIG below */
#define SLED_W 50.0

typedef enum {
    IT_VISCOUS, IT_ADHESION, IT_STRIBECK, IT_NONE, IT_OFFMENU, IT_TEMPERATURE, IT_NONE_T,
    IT_KINDS
} ikind;

/* The kinds that hide an effect on their menu, and their names in the JSON. */
#define IT_HIDDEN 4
static const ikind HIDDEN[IT_HIDDEN] = {IT_VISCOUS, IT_ADHESION, IT_STRIBECK, IT_TEMPERATURE};
static const char *const HIDDEN_NAME[IT_HIDDEN] = {"viscous", "adhesion", "stribeck",
                                                   "temperature"};

/* Every kind's name (--only, the sizes' CSV). */
static const char *const KIND_NAME[IT_KINDS] = {"viscous",     "adhesion",   "stribeck", "none",
                                                "offmenu",     "temperature", "none_t"};

static int thermal_design(ikind k)
{
    return k == IT_TEMPERATURE || k == IT_NONE_T;
}

typedef struct {
    ikind kind;
    double eta, tau0, dmu, vs;
    unsigned long long rng;
    double size;
    double qmu;
} itwin;

#define RIG "*RIG, TYPE=FRICTION SLED, INTERACTION=PF_FRIC_T, VARIANT=PULL-THROUGH, " \
            "LENGTH=100., WIDTH=50., DISTANCE=2., POINTS=1, INC=20\n"

/* One pull at (v, p) and temperature T (NAN: none passed) with friction
 * coefficient mu: the force at each output row (displacement in d, force in
 * F, n rows). */
static int pull(const pf_entries *e, const itwin *tw, double mu, double v, double p, double T,
                double d[32], double F[32], int *n, char *err, size_t errlen)
{
    double props[14] = {1000, 100, mu, tw->eta, tw->tau0, 0, 0, tw->qmu, 0, 0,
                        isnan(T) ? TREF_ONE : TREF, 273.15, tw->dmu, tw->vs};
    pf_interaction it = {.props = props, .nprops = 14, .nstatev = 8};
    snprintf(it.name, sizeof it.name, "PF_FRIC_TWIN");
    pf_sled_setup s;
    pf_sled_defaults(&s);
    s.pressure = p, s.velocity = v, s.distance = 2, s.points = s.nblock = 1, s.n = 20;
    s.length = SLED_L, s.width = SLED_W, s.penalty = 1000, s.every = 1;
    if (!isnan(T))
        s.temperature = T, s.has_temp = 1;
    pf_rig_table t;
    pf_rig_table_init(&t, PF_SLED_NCOLS, pf_sled_cols);
    int rc = pf_sled_run(&it, e, &s, &t, NULL, err, errlen);
    *n = 0;
    for (int r = 0; rc == 0 && r < t.nrows && *n < 32; r++, ++*n)
        d[*n] = t.v[r * t.ncols + PF_SLED_DISP], F[*n] = t.v[r * t.ncols + PF_SLED_F];
    pf_rig_table_free(&t);
    return rc;
}

/* The temperatures of a twin's design: three, or one with none passed. */
static int design_temps(ikind k, const double **T)
{
    static const double none[1] = {NAN};
    *T = thermal_design(k) ? TEMP : none;
    return thermal_design(k) ? NTEMP : 1;
}

/* Writes the data; the size from the best Coulomb fit to the nominal truth
 * (F0 = mu N is linear in mu: least squares on the nominal pulls). */
static int write_data(const pf_entries *e, itwin *tw, const char *dir, char *err,
                      size_t errlen)
{
    const double *T;
    int nt = design_temps(tw->kind, &T), th = thermal_design(tw->kind);
    FILE *f = pf_gap_twin_csv(dir, th ? "curve,velocity,pressure,temperature,disp_mm,force_N"
                                      : "curve,velocity,pressure,disp_mm,force_N", err, errlen);
    if (!f)
        return -1;
    double ff = 0, fm = 0, mm = 0, se = 0, d[32], F[32], dr[32], Fr[32];
    long np = 0;
    int rc = 0, n, nr;
    for (int i = 0; rc == 0 && i < NVEL; i++)
        for (int j = 0; rc == 0 && j < NPRES; j++)
            for (int m = 0; rc == 0 && m < nt; m++) {
                char tn[32] = "", tc[32] = "";   /* the temperature in the id, its column */
                if (th)
                    snprintf(tn, sizeof tn, "_T%g", T[m]), snprintf(tc, sizeof tc, ",%g", T[m]);
                if ((rc = pull(e, tw, MU, VEL[i], PRES[j], T[m], d, F, &n, err, errlen)) != 0)
                    break;
                for (int q = 1; q < n; q++) {
                    double c = PRES[j] * (SLED_L * SLED_W);   /* N per unit mu */
                    ff += c * c, fm += c * F[q], mm += F[q] * F[q];
                }
                for (int r = 0; rc == 0 && r < NREP; r++) {
                    double mu = MU * (1 + MU_SD * pf_fit_normal(&tw->rng));
                    rc = pull(e, tw, mu, VEL[i], PRES[j], T[m], dr, Fr, &nr, err, errlen);
                    for (int q = 1; rc == 0 && q < nr; q++) {
                        double y = Fr[q] * (1 + NOISE * sqrt(3.0) *
                                                    (2 * pf_fit_uniform(&tw->rng) - 1));
                        fprintf(f, "v%g_p%g%s_%d,%g,%g%s,%.17g,%.17g\n", VEL[i], PRES[j], tn,
                                r, VEL[i], PRES[j], tc, dr[q], y);
                        se += (F[q] - y) * (F[q] - y), np++;
                    }
                }
            }
    rc = pf_gap_twin_close(f, dir, rc, err, errlen);
    double resid = ff > 0 ? fmax(mm - fm * fm / ff, 0.0) : 0.0;
    tw->size = np ? sqrt(NREP * resid / np) / sqrt(se / np) : NAN;
    return rc;
}

/* A case: the law's start values (eta, tau0, dmu) and the props freed
 * beyond mu. */
static int write_case(const char *dir, int thermal, const char *name, double eta, double tau0,
                      double dmu, const char *free_extra)
{
    char text[1024];
    snprintf(text, sizeof text,
             "*SURFACE INTERACTION, NAME=PF_FRIC_T, USER, PROPERTIES=14, DEPVAR=8\n"
             " 1000., 100., 0.3, %g, %g, 0., 0., 0.\n 0., 0., %g., 273.15, %g, 10.\n"
             RIG "*FIT, DATA=twin.csv, CURVE=curve, X=disp_mm, Y=force_N, COND1=velocity, "
             "COND2=pressure%s, SKIP=0.15, STARTS=1, SEED=1\n*FREE\n 3, 0.01, 1.\n%s",
             eta, tau0, thermal ? TREF : TREF_ONE, dmu, thermal ? ", COND3=temperature" : "",
             free_extra);
    return pf_gap_twin_text(dir, name, text);
}

#define EFF_V "*EFFECT, NAME=viscous, CASE=viscous.inp\n"
#define EFF_A "*EFFECT, NAME=adhesion, CASE=adhesion.inp\n"
#define EFF_S "*EFFECT, NAME=stribeck, CASE=stribeck.inp\n"
#define EFF_T "*EFFECT, NAME=temperature, CASE=temperature.inp\n"

static int write_cases(const char *dir, ikind kind, const pf_gap_selftest_opts *o)
{
    static const char *const menu[IT_KINDS] = {
        EFF_V EFF_A EFF_S, EFF_A EFF_V EFF_S, EFF_S EFF_V EFF_A, EFF_V EFF_A EFF_S, EFF_V EFF_S,
        EFF_T EFF_V EFF_A EFF_S, EFF_T EFF_V EFF_A EFF_S,
    };
    int th = thermal_design(kind);
    char plan[768];
    snprintf(plan, sizeof plan, "*GAP, NAME=interface_twin\n*BASE, CASE=coulomb.inp\n%s"
             "*REGIMES\n 0.15, 2.01\n*BOOTSTRAP, B=200, SEED=5, REFIT=%d%s\n", menu[kind],
             o->refit, pf_gap_selftest_interval(o, 0));
    return write_case(dir, th, "coulomb.inp", 0, 0, 0, "") |
           write_case(dir, th, "viscous.inp", 1e-4, 0, 0, " 4, 1e-7, 0.01\n") |
           write_case(dir, th, "adhesion.inp", 0, 1e-3, 0, " 5, 1e-6, 0.1\n") |
           write_case(dir, th, "stribeck.inp", 0, 0, 0.05, " 13, 1e-4, 1.\n 14, 0.3, 300.\n") |
           (th ? write_case(dir, th, "temperature.inp", 0, 0, 0, " 8, -20000., 20000.\n") : 0) |
           pf_gap_twin_text(dir, "plan.inp", plan);
}

/* Row `row` of the summary's held-out predictions (velocity, x, base, first
 * effect), NULL past the last: the rows run over the held-out curves in the
 * order the twin wrote them. */
static const double *pred_at(const pf_gap_summary *s, int row)
{
    return row < s->npred ? s->pred[row] : NULL;
}

/* The shrink the interval should hold: the fitted models' held-out
 * predictions on the twin's population (see the top). */
static int population_shrink(const pf_entries *e, const itwin *tw, const pf_gap_summary *s,
                             double *shrink, char *err, size_t errlen)
{
    double sb = 0, se = 0, d[32], F[32], d1[32], F1[32];
    const double *T;
    int row = 0, n, n1, nt = design_temps(tw->kind, &T);
    for (int i = 0; i < NVEL; i++)
        for (int j = 0; j < NPRES * nt; j++) {
            double p = PRES[j / nt], t = T[j % nt];
            if (pull(e, tw, MU, VEL[i], p, t, d, F, &n, err, errlen) ||
                pull(e, tw, MU * (1 + MU_SD), VEL[i], p, t, d1, F1, &n1, err, errlen))
                return -1;
            for (int r = 0; r < NREP; r++)
                for (int q = 1; q < n; q++) {
                    const double *b = pred_at(s, row);
                    if (!b || b[0] != VEL[i] || b[1] != d[q])
                        continue;   /* outside the fit's window */
                    row++;
                    double v = (F1[q] - F[q]) * (F1[q] - F[q]) + NOISE * NOISE * F[q] * F[q];
                    sb += (b[2] - F[q]) * (b[2] - F[q]) + v;
                    se += (b[3] - F[q]) * (b[3] - F[q]) + v;
                }
        }
    return pf_gap_twin_truth("interface", row, s, sb, se, shrink, err, errlen);
}

_Static_assert(IT_KINDS <= PF_GAP_TALLY_KINDS, "the interface twins' kinds fit a tally");

typedef struct {
    const pf_entries *e;
    itwin *tw;
    const pf_gap_selftest_opts *o;
} itwin_job;

static int write_twin(void *ctx, const char *dir, char *err, size_t errlen)
{
    itwin_job *j = ctx;
    return write_data(j->e, j->tw, dir, err, errlen) ? -1
           : write_cases(dir, j->tw->kind, j->o)     ? 1
                                                     : 0;
}

static int twin_truth(void *ctx, const pf_gap_summary *s, double *shrink, char *err,
                      size_t errlen)
{
    itwin_job *j = ctx;
    return population_shrink(j->e, j->tw, s, shrink, err, errlen);
}

static int one_twin(const pf_entries *e, itwin *tw, const pf_gap_selftest_opts *o,
                    pf_gap_tally *t, char *err, size_t errlen)
{
    itwin_job j = {e, tw, o};
    int k = tw->kind;
    pf_gap_role role = k == IT_NONE || k == IT_NONE_T ? PF_GAP_NOTHING_HIDDEN
                       : k == IT_OFFMENU              ? PF_GAP_OFF_MENU
                                                      : PF_GAP_HIDDEN;
    return pf_gap_twin_score(e, write_twin, twin_truth, &j, k, role, &tw->size, t, err, errlen);
}

static int hidden_total(const int *a)
{
    int n = 0;
    for (int k = 0; k < IT_HIDDEN; k++)
        n += a[HIDDEN[k]];
    return n;
}

/* Both nothing-hidden scenarios, one temperature and three. */
static double false_positives(const pf_gap_tally *t)
{
    return pf_gap_rate(t->hits[IT_NONE] + t->hits[IT_NONE_T], t->n[IT_NONE] + t->n[IT_NONE_T]);
}

static void report(const pf_gap_tally *t, const pf_gap_selftest_opts *o)
{
    int nh = hidden_total(t->n);
    printf("plyform gap self-test: %d twin%s per scenario (interface, friction sled, %s "
           "intervals%s)\n", o->ntwins, o->ntwins == 1 ? "" : "s", o->refit ? "refit" : "curve-bootstrap",
           pf_gap_selftest_interval(o, 0));
    for (int k = 0; k < IT_HIDDEN; k++)
        printf("  hidden %-11s recovered        %7s  (%d twins)\n", HIDDEN_NAME[k],
               PF_GAP_PCT(t->hits[HIDDEN[k]], t->n[HIDDEN[k]], 1), t->n[HIDDEN[k]]);
    printf("  all, sizes %.1f-%.1f x noise        %7s  (target >= 90)\n", t->size_lo,
           t->size_hi, PF_GAP_PCT(hidden_total(t->hits), nh, 1));
    printf("  ... below three times the noise    %7s  (%d twins, not scored)\n",
           PF_GAP_PCT(t->small_hits, t->nsmall, 1), t->nsmall);
    printf("  false positives, nothing hidden    %7s  (target <= 10; one temperature %s, "
           "three %s)\n", PF_GAP_PCT_OF(false_positives(t), 1), PF_GAP_PCT(t->hits[IT_NONE], t->n[IT_NONE], 1),
           PF_GAP_PCT(t->hits[IT_NONE_T], t->n[IT_NONE_T], 1));
    printf("  shrink intervals holding the truth %7s  (target 90-98; by effect",
           PF_GAP_PCT(hidden_total(t->covered), nh, 1));
    for (int k = 0; k < IT_HIDDEN; k++)
        if (t->n[HIDDEN[k]])
            printf(" %.0f", 100 * pf_gap_rate(t->covered[HIDDEN[k]], t->n[HIDDEN[k]]));
        else
            printf(" none");
    printf(")\n");
    printf("  off-menu effect reported unexplained %7s\n",
           PF_GAP_PCT(t->hits[IT_OFFMENU], t->n[IT_OFFMENU], 1));
}

/* Twin k of a kind: its seed and hidden effect. */
static itwin draw_twin(int k, ikind kind)
{
    /* the first five kinds keep the seeds they had before the thermal ones */
    unsigned long long seed = kind < IT_TEMPERATURE
                                  ? (unsigned long long)(k * 5 + kind + 1)
                                  : 0x2545F491ULL + (unsigned long long)(2 * k + kind);
    itwin tw = {kind, 0, 0, 0, 1.0, 0xBF58476D1CE4E5B9ULL * seed, NAN, 0.0};
    double u = pf_fit_uniform(&tw.rng);
    if (kind == IT_VISCOUS)
        tw.eta = ETA_LO * pow(ETA_HI / ETA_LO, u);
    else if (kind == IT_ADHESION)
        tw.tau0 = TAU0_LO * pow(TAU0_HI / TAU0_LO, u);
    else if (kind == IT_STRIBECK) {
        tw.dmu = DMU_LO * pow(DMU_HI / DMU_LO, u);
        tw.vs = VS_LO * pow(VS_HI / VS_LO, pf_fit_uniform(&tw.rng));
    } else if (kind == IT_OFFMENU)
        tw.tau0 = OFF_TAU0;
    else if (kind == IT_TEMPERATURE)
        tw.qmu = QMU_LO * pow(QMU_HI / QMU_LO, u);
    return tw;
}

int pf_gap_selftest_interface(const pf_entries *e, const pf_gap_selftest_opts *o, char *err,
                              size_t errlen)
{
    pf_gap_tally t = {.size_lo = INFINITY, .list = o->sizes ? o : NULL, .kind_names = KIND_NAME};
    int rc = pf_gap_sizes_begin(o, err, errlen), ntwins = o->ntwins;
    for (int k = 0; rc == 0 && k < ntwins; k++)
        for (int kind = 0; rc == 0 && kind < IT_KINDS; kind++) {
            if ((rc = pf_gap_only(o, KIND_NAME, IT_KINDS, kind, err, errlen)) != 0) {
                rc = rc < 0 ? rc : 0;
                continue;
            }
            itwin tw = draw_twin(k, (ikind)kind);
            pf_gap_selftest_step(o, k * IT_KINDS + kind, ntwins * IT_KINDS);
            rc = one_twin(e, &tw, o, &t, err, errlen);
        }
    pf_gap_selftest_step(o, ntwins * IT_KINDS, ntwins * IT_KINDS);
    if (rc)
        return rc;
    report(&t, o);
    int nh = hidden_total(t.n);
    pf_json j;
    pf_gap_selftest_json_begin(&j, "interface", ntwins);
    pf_json_number(&j, "recovery_rate", pf_gap_rate(hidden_total(t.hits), nh));
    for (int k = 0; k < IT_HIDDEN; k++)
        pf_gap_json_family(&j, HIDDEN_NAME[k], t.hits[HIDDEN[k]], t.n[HIDDEN[k]],
                           t.covered[HIDDEN[k]]);
    pf_gap_json_hidden(&j, nh, t.size_lo, t.size_hi, t.nsmall);
    pf_json_number(&j, "recovery_rate_below_3x", pf_gap_rate(t.small_hits, t.nsmall));
    pf_json_number(&j, "false_positive_rate", false_positives(&t));
    pf_json_number(&j, "false_positive_rate_three_temperatures",
                   pf_gap_rate(t.hits[IT_NONE_T], t.n[IT_NONE_T]));
    pf_json_number(&j, "coverage", pf_gap_rate(hidden_total(t.covered), nh));
    pf_json_number(&j, "refit", o->refit);
    pf_json_number(&j, "offmenu_detected", pf_gap_rate(t.hits[IT_OFFMENU], t.n[IT_OFFMENU]));
    return pf_gap_selftest_json_end(&j, o, err, errlen);
}
