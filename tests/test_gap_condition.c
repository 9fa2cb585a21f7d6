/* plyform gap holds out a condition other than COND1 (*GAP, BY=): twins at
 * one speed (1 rpm) and three temperatures (245, 260, 275 C), three
 * replicates each (thickness scatter 2 %, 0.5 % noise, both seeded), from a
 * Voigt-Kelvin law whose viscosity shifts with temperature (a_T Arrhenius,
 * Q 9600 K about 260 C) or does not (Q = 0).  Held out by temperature
 * (BY=COND2), the base is the isothermal law and the menu the temperature
 * written as a MODIFIER.  Held out by COND1 the design has one condition,
 * and a leave-one-out would have nothing to fit on; by temperature the
 * modifier must be accepted on every twin with a temperature dependence and
 * on none without, the regimes must be the temperatures, and a BY= the data
 * lack must be refused naming the plan's line. */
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

/* Twins a kind: 10, one in the sanitizer build (make test SAN=1 sets
 * PF_TEST_SANITIZED=1: the code paths under ASan and UBSan; the rates are
 * seeded, asserted at the full count in the normal build). */
static int ntwins(void)
{
    const char *v = getenv("PF_TEST_SANITIZED");
    return v && strcmp(v, "1") == 0 ? 1 : 10;
}

static void write_twin(double q, int seed)
{
    pf_entries e;
    pf_entries_builtin(&e);
    unsigned long long st = 0x9E3779B97F4A7C15ULL * (unsigned long long)(seed + 1);
    FILE *f = cli_open("temps.csv");
    fprintf(f, "# twin: Voigt-Kelvin with a_T (Q %g K, TREF 260 C), seed %d\n"
               "curve,rate_rpm,temp_C,angle_rad,moment_Nmm\n", q, seed);
    const double temp[3] = {245, 260, 275};
    for (int j = 0; j < 3; j++)
        for (int r = 0; r < 3; r++) {
            double t = 0.2 * (1 + 0.02 * pf_fit_normal(&st));
            double p[15] = {t, 1, 0, 90, 1, 1, 0, 100, 500, 0, 0, 1, q, 260, 273.15};
            pf_section_case sec = {.thickness = t, .nprops = 15, .nstatev = 7, .props = p};
            snprintf(sec.elset, sizeof sec.elset, "PF_BEND_VK_TWIN");
            pf_rotbend_setup s = {.rpm = 1, .length = 20, .width = 25, .phi_max = 0.5,
                                  .n = 50, .every = 1, .entry = PF_SENTRY_UGENS,
                                  .temperature = temp[j]};
            pf_rig_table tb;
            char err[512];
            assert_int_equal(pf_rotbend_run(&sec, &e, &s, &tb, err, sizeof err), 0);
            for (int n = 1; n < tb.nrows; n++)
                fprintf(f, "c%g_%d,1,%g,%.17g,%.17g\n", temp[j], r, temp[j],
                        tb.v[n * tb.ncols + 1],
                        tb.v[n * tb.ncols + 3] * (1 + 0.005 * pf_fit_normal(&st)));
            pf_rig_table_free(&tb);
        }
    fclose(f);
}

#define SEC(n) "*SHELL GENERAL SECTION, ELSET=PF_BEND_VK_T, USER, PROPERTIES=" #n \
               ", VARIABLES=7\n 0.2\n 0.2, 1., 0., 90., 1., 1., 0., "
#define FIT "*RIG, TYPE=ROTATION BENDING, LENGTH=20, WIDTH=25, ROTATION=0.52, INC=52\n" \
            "*FIT, DATA=temps.csv, CURVE=curve, X=angle_rad, Y=moment_Nmm, COND1=rate_rpm, " \
            "COND2=temp_C, XMAX=0.5, SKIP=0.05, OPTIMIZER=LEVENBERG MARQUARDT\n*FREE\n" \
            " 8, 1., 10000.\n 9, 1., 100000.\n"

static void write_cases(void)
{
    cli_write("vk.inp", SEC(12) "300.\n 1000., 0., 0., 1.\n" FIT);
    cli_write("temperature.inp", SEC(15) "300.\n 1000., 0., 0., 1., 1000., 260., 273.15\n" FIT
              " 13, -30000., 30000.\n");
}

static void write_plan(const char *by)
{
    write_cases();
    char plan[512];
    snprintf(plan, sizeof plan, "*GAP, NAME=by temperature, HOLDOUT=CONDITION, BY=%s\n"
             "*BASE, CASE=vk.inp\n*EFFECT, NAME=temperature, CASE=temperature.inp, MODIFIER\n"
             "*REGIMES\n 0.05, 0.25, 0.5\n*BOOTSTRAP, B=200, SEED=3\n", by);
    cli_write("plan.inp", plan);
}

/* One twin diagnosed: 1 when the temperature is accepted (its shrink and
 * interval printed). */
static int diagnose(double q, int seed, const char *by)
{
    write_twin(q, seed);
    write_plan(by);
    static char buf[1 << 17];
    cli_gap_json("plan.inp", buf, sizeof buf);
    const char *v = cli_json_member(buf, "temperature", "verdict");
    double s = atof(cli_json_member(buf, "temperature", "shrink"));
    double lo = atof(cli_json_member(buf, "temperature", "shrink_lo"));
    double hi = atof(cli_json_member(buf, "temperature", "shrink_hi"));
    print_message("Q %5g K, seed %d: temperature shrink %.3f [%.3f, %.3f] %.*s\n", q, seed, s,
                  lo, hi, (int)strcspn(v + 1, "\""), v + 1);
    /* the regimes are the temperatures, the held-out axis is named */
    const char *where = strstr(buf, "\"where\": [");
    assert_non_null(where);
    assert_non_null(strstr(where, "\"condition\": \"245\""));
    assert_non_null(strstr(where, "\"condition\": \"275\""));
    assert_non_null(strstr(buf, "\"holdout\": \"leave one condition out; the condition is "
                                "COND2 (temp_C)\""));
    return strncmp(v, "\"accepted\"", 10) == 0;
}

static void test_held_out_by_temperature(void **state)
{
    (void)state;
    int hits = 0, false_pos = 0;
    const int n = ntwins();
    for (int k = 0; k < n; k++) {
        hits += diagnose(9600, k, k % 2 ? "temp_C" : "COND2");   /* by name or by number */
        false_pos += diagnose(0, 100 + k, "COND2");
    }
    print_message("held out by temperature: accepted on %d of %d twins with Q 9600 K, on %d "
                  "of %d with Q = 0\n", hits, n, false_pos, n);
    assert_int_equal(hits, n);
    assert_int_equal(false_pos, 0);
    char rep[1 << 14];
    cli_slurp("report.txt", rep, sizeof rep);
    assert_non_null(strstr(rep, "9 curves, 3 conditions (temp_C)"));
}

/* A condition the data lack: refused before any fit, naming the plan's line
 * and the columns the curves have; a condition with one value: refused
 * before the folds are fitted. */
static void test_by_a_missing_condition(void **state)
{
    (void)state;
    write_twin(0, 7);
    const char *bad[2] = {"COND3", "pressure"};
    for (int i = 0; i < 2; i++) {
        write_plan(bad[i]);
        char err[8192], want[256];
        assert_int_not_equal(cli_plyform("gap %s/plan.inp --quiet", err, sizeof err), 0);
        snprintf(want, sizeof want, "plan.inp:1: *GAP, BY=%s: the curves of ", bad[i]);
        print_message("%s", err);
        assert_non_null(strstr(err, want));
        assert_non_null(strstr(err, "vk.inp have no such condition column (COND1=rate_rpm, "
                                    "COND2=temp_C)"));
    }
    /* by speed the design has one condition: no fold could fit */
    write_plan("COND1");
    char err[8192];
    assert_int_not_equal(cli_plyform("gap %s/plan.inp --quiet", err, sizeof err), 0);
    print_message("%s", err);
    assert_non_null(strstr(err, "HOLDOUT=CONDITION: the curves have 1 value of COND1 "
                                "(rate_rpm), and a fit without it has no curve"));
}

/* The regimes are the condition tuples: held out one specimen at a time and
 * grouped by COND1 (one speed), the three temperatures are three regimes
 * (they were one, "1", while regimes were keyed by COND1 alone), named
 * by the speed and the temperature, each with its own replicate noise,
 * and the temperature dependence shows where it acts: the held-out base
 * is worst at the ends of the range. */
static void test_regimes_by_the_condition_tuple(void **state)
{
    (void)state;
    write_twin(9600, 3);
    write_cases();
    cli_write("plan.inp", "*GAP, NAME=by specimen, HOLDOUT=SPECIMEN\n*BASE, CASE=vk.inp\n"
                          "*EFFECT, NAME=temperature, CASE=temperature.inp, MODIFIER\n"
                          "*REGIMES\n 0.05, 0.25, 0.5\n*BOOTSTRAP, B=200, SEED=3\n");
    static char buf[1 << 17];
    cli_gap_json("plan.inp", buf, sizeof buf);
    const char *where = strstr(buf, "\"where\": [");
    assert_non_null(where);
    const char *end = strchr(where, ']');
    const char *tuple[3] = {"1;245", "1;260", "1;275"};
    double rmse[3];
    for (int t = 0; t < 3; t++) {
        char key[64];
        snprintf(key, sizeof key, "\"condition\": \"%s\"", tuple[t]);
        const char *r = strstr(where, key);
        assert_non_null(r);
        assert_true(r < end);
        const char *n = strstr(r, "\"noise\": ");
        assert_non_null(n);
        assert_true(atof(n + 9) > 0);   /* three replicates: a noise of its own */
        rmse[t] = atof(strstr(r, "\"rmse\": ") + 8);
        print_message("WHERE %s, 0.05-0.25: rmse %.4g, noise %.4g\n", tuple[t], rmse[t],
                      atof(n + 9));
    }
    assert_null(strstr(where, "\"condition\": \"1\""));
    assert_true(rmse[0] > rmse[1] && rmse[2] > rmse[1]);
    const char *v = cli_json_member(buf, "temperature", "verdict");
    print_message("temperature by specimen: %.*s\n", (int)strcspn(v + 1, "\""), v + 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_held_out_by_temperature),
        cmocka_unit_test(test_regimes_by_the_condition_tuple),
        cmocka_unit_test(test_by_a_missing_condition),
    };
    return cmocka_run_group_tests(tests, cli_setup, cli_teardown);
}
