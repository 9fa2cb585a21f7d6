/* Drive compliance in the rotation-bending rig (*RIG, COMPLIANCE, CDRIVE=):
 * the specimen turns by phi_s = phi - CDRIVE M while the rotation column
 * reads the motor's phi.
 *
 * The rig against closed forms: a linear elastic section of stiffness k_s =
 * w E t^3 / (12 L) behind a drive of stiffness k_d = 1 / CDRIVE reads
 * M / phi = k_s k_d / (k_s + k_d) at every row (springs in series); a
 * Voigt-Kelvin section (k_s, c_s = w eta t^3 / (12 L)) driven at constant
 * speed w solves c_s c M' + beta M = k_s w t + c_s w,
 * beta = 1 + c k_s, so M = a t + b (1 - exp(-t / tau)), a = k_s w / beta,
 * b = c_s w / beta^2, tau = c c_s / beta: the law's increments are backward
 * Euler on the dashpot, so the rig converges to it at first order in the
 * increment.
 *
 * The diagnosis on twins: Voigt-Kelvin curves at 0.1 / 1 / 10 rpm, three
 * replicates (thickness scatter 2 %, 0.5 % noise, seeded), with a hidden
 * compliance or none, one specimen held out at a time (the compliance shows
 * where the moment rises fastest, the 10 rpm start-up, as the drive inertia
 * does); base the isothermal Voigt-Kelvin law, menu the compliance as a rig
 * effect, the pooled errors in noise units (POOL=NOISE: else the 10 rpm
 * curves carry the pooled error alone, too few to bound it).  CDRIVE 0.1
 * (k_d 10 N mm/rad against the specimen's 0.083, w tau 0.044 rad at 10 rpm)
 * must be accepted on every twin, nothing on the twins without; CDRIVE 0.05
 * is reported, not asserted: accepted on 28 of 35 twins on other seeds
 * (0.07 on 35 of 35; every twin above size 4.5 of 140 at CDRIVE 0.02-0.07,
 * the compliance's detectable size in calib/gap.c).  Past the
 * start-up a linear law behind a compliant drive gives that law's curve
 * with other constants (the slope k_s / beta, the offset c_s w / beta^2):
 * only the start-up's rounding over w tau tells it. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tests/support/check.h"
#include "tests/support/cli.h"
#include "calib/fit.h"
#include "driver/rigs/rotation_bending.h"

#define WIDTH 25.0
#define LENGTH 20.0

static pf_section_case section(const char *law, double *p, int np, double t)
{
    pf_section_case sec = {.thickness = t, .nprops = np, .nstatev = 7, .props = p};
    snprintf(sec.elset, sizeof sec.elset, "PF_BEND_%s_T", law);
    return sec;
}

static pf_rotbend_setup setup(double rpm, double c, int n, pf_sentry entry)
{
    return (pf_rotbend_setup){.rpm = rpm, .length = LENGTH, .width = WIDTH, .phi_max = 0.5,
                              .n = n, .every = 1, .entry = entry, .compliance = c > 0,
                              .cdrive = c};
}

static void test_elastic_springs_in_series(void **state)
{
    (void)state;
    pf_entries e;
    pf_entries_builtin(&e);
    double p[8] = {0.2, 1, 0, 90, 1, 1, 0, 100};
    double ks = WIDTH * 100 * 0.008 / 12 / LENGTH, worst = 0;
    const double cs[3] = {0.5, 8, 40};
    for (int k = 0; k < 3; k++) {
        pf_section_case sec = section("ELASTIC", p, 8, 0.2);
        pf_rotbend_setup s = setup(1, cs[k % 3], 20, PF_SENTRY_UGENS);
        pf_rig_table t;
        char err[512];
        assert_int_equal(pf_rotbend_run(&sec, &e, &s, &t, err, sizeof err), 0);
        double want = ks / (1 + cs[k % 3] * ks);
        for (int r = 1; r < t.nrows; r++) {
            const double *row = t.v + r * t.ncols;
            worst = fmax(worst, fabs(row[3] / row[1] / want - 1));
            /* the specimen's curvature: the rotation read less the drive's twist */
            worst = fmax(worst, fabs(row[2] * LENGTH / (row[1] - cs[k % 3] * row[3]) - 1));
        }
        pf_rig_table_free(&t);
    }
    print_message("elastic behind a compliant drive: M / phi against k_s k_d / (k_s + k_d), "
                  "worst relative error %.3g (CDRIVE 0.5, 8, 40)\n", worst);
    assert_true(worst < 1e-12);
    /* VUGENS gives no zero increment to solve the increment from: refused */
    cli_write("v.inp", "*SHELL GENERAL SECTION, ELSET=PF_BEND_ELASTIC_T, USER, PROPERTIES=8, "
              "VARIABLES=3\n 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 100.\n"
              "*RIG, TYPE=ROTATION BENDING, ENTRY=VUGENS, COMPLIANCE, CDRIVE=1.\n");
    char err[4096];
    assert_int_not_equal(cli_plyform("rig %s/v.inp -o %s/v.csv", err, sizeof err), 0);
    assert_non_null(strstr(err, "v.inp:4: rotation bending COMPLIANCE solves each increment"));
}

/* The Voigt-Kelvin closed form's largest error over the run, relative to
 * the largest moment, at n increments. */
static double vk_error(const pf_entries *e, double c, int n)
{
    double p[12] = {0.2, 1, 0, 90, 1, 1, 0, 100, 500, 0, 0, 1};
    pf_section_case sec = section("VK", p, 12, 0.2);
    pf_rotbend_setup s = setup(10, c, n, PF_SENTRY_UGENS);
    pf_rig_table t;
    char err[512];
    assert_int_equal(pf_rotbend_run(&sec, e, &s, &t, err, sizeof err), 0);
    double ks = WIDTH * 100 * 0.008 / 12 / LENGTH, cv = WIDTH * 500 * 0.008 / 12 / LENGTH;
    double w = 10 * 2 * M_PI / 60, beta = 1 + c * ks, a = ks * w / beta;
    double b = cv * w / (beta * beta), tau = c * cv / beta, worst = 0, top = 0;
    for (int r = 1; r < t.nrows; r++) {
        double tt = t.v[r * t.ncols], m = a * tt + b * (1 - exp(-tt / tau));
        worst = fmax(worst, fabs(t.v[r * t.ncols + 3] - m)), top = fmax(top, fabs(m));
    }
    pf_rig_table_free(&t);
    return worst / top;
}

static void test_viscous_behind_a_compliant_drive(void **state)
{
    (void)state;
    pf_entries e;
    pf_entries_builtin(&e);
    double coarse = vk_error(&e, 0.25, 500), fine = vk_error(&e, 0.25, 4000);
    print_message("Voigt-Kelvin behind CDRIVE 0.25 at 10 rpm (tau 0.094 s): largest error "
                  "against the closed form %.3g (500 increments), %.3g (4000): ratio %.2f\n",
                  coarse, fine, coarse / fine);
    assert_true(fine < 1e-3);
    assert_true(coarse / fine > 6 && coarse / fine < 10);   /* first order: 8 */
}

/* ---- the twins --------------------------------------------------------- */

static void write_twin(double c, int seed)
{
    pf_entries e;
    pf_entries_builtin(&e);
    unsigned long long st = 0xD1B54A32D192ED03ULL * (unsigned long long)(seed + 1);
    FILE *f = cli_open("twin.csv");
    fprintf(f, "# twin: Voigt-Kelvin behind a drive of compliance %g rad/(N mm), seed %d\n"
               "curve,rate_rpm,angle_rad,moment_Nmm\n", c, seed);
    const double rpm[3] = {0.1, 1, 10};
    for (int i = 0; i < 3; i++)
        for (int r = 0; r < 3; r++) {
            double t = 0.2 * (1 + 0.02 * pf_fit_normal(&st));
            double p[12] = {t, 1, 0, 90, 1, 1, 0, 100, 500, 0, 0, 1};
            pf_section_case sec = section("VK", p, 12, t);
            pf_rotbend_setup s = setup(rpm[i], c, 1000, PF_SENTRY_UGENS);
            pf_rig_table tb;
            char err[512];
            assert_int_equal(pf_rotbend_run(&sec, &e, &s, &tb, err, sizeof err), 0);
            for (int n = 5; n < tb.nrows; n += 5)
                fprintf(f, "c%g_%d,%g,%.17g,%.17g\n", rpm[i], r, rpm[i], tb.v[n * tb.ncols + 1],
                        tb.v[n * tb.ncols + 3] * (1 + 0.005 * pf_fit_normal(&st)));
            pf_rig_table_free(&tb);
        }
    fclose(f);
}

#define VK "*SHELL GENERAL SECTION, ELSET=PF_BEND_VK_T, USER, PROPERTIES=12, VARIABLES=7\n" \
           " 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 300.\n 1000., 0., 0., 1.\n" \
           "*RIG, TYPE=ROTATION BENDING, LENGTH=20, WIDTH=25, ROTATION=0.5, INC=500"
#define FIT "\n*FIT, DATA=twin.csv, CURVE=curve, X=angle_rad, Y=moment_Nmm, COND1=rate_rpm, " \
            "XMAX=0.5, SKIP=0.005, OPTIMIZER=LEVENBERG MARQUARDT\n*FREE\n 8, 1., 10000.\n" \
            " 9, 1., 100000.\n"

/* One twin diagnosed: 1 when the compliance is accepted. */
static int diagnose(double c, int seed, double *size)
{
    write_twin(c, seed);
    cli_write("vk.inp", VK FIT);
    cli_write("compliance.inp", VK ", COMPLIANCE, CDRIVE=0.01" FIT
              "*FREE, RIG\n CDRIVE, 0., 2.\n");
    cli_write("plan.inp", "*GAP, NAME=compliance twin, HOLDOUT=SPECIMEN, POOL=NOISE\n"
                          "*BASE, CASE=vk.inp\n"
                          "*EFFECT, NAME=compliance, CASE=compliance.inp, RIG\n"
                          "*REGIMES\n 0.005, 0.05, 0.25, 0.5\n*BOOTSTRAP, B=200, SEED=5\n");
    static char buf[1 << 17];
    cli_gap_json("plan.inp", buf, sizeof buf);
    const char *v = cli_json_member(buf, "compliance", "verdict");
    double s = atof(cli_json_member(buf, "compliance", "shrink"));
    double lo = atof(cli_json_member(buf, "compliance", "shrink_lo"));
    double hi = atof(cli_json_member(buf, "compliance", "shrink_hi"));
    *size = atof(cli_json_member(buf, "compliance", "size_over_noise"));
    const char *q = strstr(strstr(buf, "\"name\": \"compliance\""), "\"name\": \"CDRIVE\"");
    double fit = q ? atof(strstr(q, "\"value\": ") + 9) : NAN;
    print_message("CDRIVE %5g, seed %d: shrink %.3f [%.3f, %.3f], size %.2f, CDRIVE fitted "
                  "%.4g: %.*s\n", c, seed, s, lo, hi, *size, fit, (int)strcspn(v + 1, "\""),
                  v + 1);
    return strncmp(v, "\"accepted\"", 10) == 0;
}

/* Twins a kind: 4, one in the sanitizer build (make test SAN=1 sets
 * PF_TEST_SANITIZED=1: the code paths under ASan and UBSan; the rates are
 * seeded, asserted at the full count in the normal build). */
static int ntwins(void)
{
    const char *v = getenv("PF_TEST_SANITIZED");
    return v && strcmp(v, "1") == 0 ? 1 : 4;
}

static void test_twins(void **state)
{
    (void)state;
    const double hidden[2] = {0.05, 0.1};
    int hits[2] = {0}, false_pos = 0;
    double size;
    const int n = ntwins();
    for (int k = 0; k < n; k++) {
        for (int h = 0; h < 2; h++)
            hits[h] += diagnose(hidden[h], 10 * h + k, &size);
        false_pos += diagnose(0, 100 + k, &size);
    }
    print_message("compliance accepted on %d of %d twins with CDRIVE 0.05, %d of %d with 0.1, "
                  "%d of %d without\n", hits[0], n, hits[1], n, false_pos, n);
    assert_int_equal(hits[1], n);
    assert_int_equal(false_pos, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_elastic_springs_in_series),
        cmocka_unit_test(test_viscous_behind_a_compliant_drive),
        cmocka_unit_test(test_twins),
    };
    return cmocka_run_group_tests(tests, cli_setup, cli_teardown);
}
