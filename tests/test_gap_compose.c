/* plyform gap composes a modifier with any law and keeps near ties: a twin
 * whose truth is a sinh Maxwell branch whose viscosity shifts with
 * temperature (a_T Arrhenius, Q 24000 K about 260 C), at 0.1 / 1 / 10 rpm,
 * each at 240, 260 and 280 C (two replicates, thickness +-2 %, 0.5 %
 * noise).  Menu: two isothermal laws (the cross viscosity, the sinh branch)
 * and the temperature as a MODIFIER (written once, on Voigt-Kelvin).  The
 * isothermal laws nearly tie on rung 1; the search must compose the
 * temperature onto both (the sinh law's props padded to its thermal place)
 * and name sinh + temperature as the best model judged, whichever law a
 * greedy climb would have taken. */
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
#include "driver/rigs/rotation_bending.h"

#define TRUTH_Q 24000.0

static void write_twin(void)
{
    pf_entries e;
    pf_entries_builtin(&e);
    FILE *f = cli_open("thermal.csv");
    fprintf(f, "# twin: sinh Maxwell branch with a_T (Q %g K, TREF 260 C)\n"
               "curve,rate_rpm,temp_C,angle_rad,moment_Nmm\n", TRUTH_Q);
    const double rpm[3] = {0.1, 1, 10}, temp[3] = {240, 260, 280}, dt[2] = {-0.02, 0.02};
    int k = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            for (int r = 0; r < 2; r++) {
                double t = 0.2 * (1 + dt[r]), p[28] = {t, 1, 0, 90, 1, 1, 0, 100, 1, 1600,
                                                       2e4, 20, -0.25};
                p[25] = TRUTH_Q, p[26] = 260, p[27] = 273.15;
                pf_section_case sec = {.thickness = t, .nprops = 28, .nstatev = 7, .props = p};
                snprintf(sec.elset, sizeof sec.elset, "PF_BEND_MAXWELL_TWIN");
                pf_rotbend_setup s = {.rpm = rpm[i], .length = 20, .width = 25, .phi_max = 0.5,
                                      .n = 50, .every = 1, .entry = PF_SENTRY_UGENS,
                                      .temperature = temp[j]};
                pf_rig_table tb;
                char err[512];
                assert_int_equal(pf_rotbend_run(&sec, &e, &s, &tb, err, sizeof err), 0);
                for (int n = 1; n < tb.nrows; n++, k++) {
                    double noise = 0.005 * fmod(sin(78.233 * (k + 1)) * 43758.5453, 1.0);
                    fprintf(f, "c%g_%g_%d,%g,%g,%.17g,%.17g\n", rpm[i], temp[j], r, rpm[i],
                            temp[j], tb.v[n * tb.ncols + 1], tb.v[n * tb.ncols + 3] * (1 + noise));
                }
                pf_rig_table_free(&tb);
            }
    fclose(f);
}

#define SEC(law, n) "*SHELL GENERAL SECTION, ELSET=PF_BEND_" law "_T, USER, PROPERTIES=" #n \
                    ", VARIABLES=7\n 0.2\n 0.2, 1., 0., 90., 1., 1., 0., "
#define FIT "*RIG, TYPE=ROTATION BENDING, LENGTH=20, WIDTH=25, ROTATION=0.52, INC=52\n" \
            "*FIT, DATA=thermal.csv, CURVE=curve, X=angle_rad, Y=moment_Nmm, COND1=rate_rpm, " \
            "COND2=temp_C, XMAX=0.5, SKIP=0.05, OPTIMIZER=LEVENBERG MARQUARDT\n*FREE\n"

static void write_cases(void)
{
    cli_write("elastic.inp", SEC("ELASTIC", 8) "300.\n" FIT " 8, 1., 10000.\n");
    cli_write("cross.inp", SEC("VK", 12) "300.\n 500., 0., 1., 0.167\n" FIT
              " 8, 1., 10000.\n 9, 1., 100000.\n 11, 0., 10000.\n 12, 0., 1.\n");
    /* the sinh branch free, its equilibrium spring held at 55 MPa (an earlier
     * fit's, not the truth's 100): on rung 1 it ends just behind the cross law */
    cli_write("sinh.inp", SEC("MAXWELL", 13) "55.\n 1., 1000., 5000., 20., -0.25\n" FIT
              " 10, 1., 1e5\n 11, 1., 1e6\n 12, 1., 100.\n 13, -5., 0.9\n");
    cli_write("temperature.inp", SEC("VK", 15) "300.\n 500., 0., 0., 1., 1000., 260., 273.15\n"
              FIT " 8, 1., 10000.\n 9, 1., 100000.\n 13, -30000., 30000.\n");
}

static void test_modifier_on_every_near_tie(void **state)
{
    (void)state;
    write_twin();
    write_cases();
    cli_write("plan.inp", "*GAP, NAME=compose\n*BASE, CASE=elastic.inp\n"
                          "*EFFECT, NAME=cross, CASE=cross.inp\n"
                          "*EFFECT, NAME=sinh, CASE=sinh.inp\n"
                          "*EFFECT, NAME=temperature, CASE=temperature.inp, MODIFIER\n"
                          "*REGIMES\n 0.05, 0.25, 0.5\n*BOOTSTRAP, B=100, SEED=3\n");
    char err[8192];
    assert_int_equal(cli_plyform("gap %s/plan.inp --json %s/c.json --quiet > %s/c.txt", err,
                                 sizeof err), 0);
    static char buf[1 << 17];
    cli_slurp("c.json", buf, sizeof buf);
    const char *best = strstr(buf, "\"best\": {");
    assert_non_null(best);
    double rc = atof(cli_json_member(buf, "cross", "rmse_heldout"));
    double rs = atof(cli_json_member(buf, "sinh", "rmse_heldout"));
    double rst = atof(cli_json_member(buf, "sinh + temperature", "rmse_heldout"));
    double rct = atof(cli_json_member(buf, "cross + temperature", "rmse_heldout"));
    print_message("held-out RMSE: cross %.5g, sinh %.5g, cross + temperature %.5g, sinh + "
                  "temperature %.5g\n", rc, rs, rct, rst);
    /* the near tie the greedy climb would have settled for the cross law */
    assert_true(rc < rs && rs < 1.05 * rc);
    assert_non_null(strstr(best, "\"greedy_first\": \"cross\""));
    assert_non_null(strstr(best, "\"name\": \"sinh + temperature\""));
    assert_non_null(strstr(best, "\"on_ladder\": true"));
    assert_true(rst < rct && rst < rs);
    const char *ladder = strstr(buf, "\"ladder\": [");
    assert_non_null(ladder);
    assert_non_null(strstr(ladder, "\"sinh\",\n    \"sinh + temperature\""));
    /* the temperature fitted on the sinh law (its props padded to their place) */
    const char *q = strstr(strstr(buf, "\"name\": \"sinh + temperature\""), "\"name\": \"Q\"");
    assert_non_null(q);
    double qfit = atof(strstr(q, "\"value\": ") + 9);
    print_message("sinh + temperature: Q = %.0f K (truth %g)\n", qfit, TRUTH_Q);
    assert_true(fabs(qfit - TRUTH_Q) < 0.05 * TRUTH_Q);
    char rep[1 << 14];
    cli_slurp("c.txt", rep, sizeof rep);
    assert_non_null(strstr(rep, "best judged: sinh + temperature"));
    assert_non_null(strstr(rep, "not the greedy climb: rung 1's lowest held-out RMSE was cross"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_modifier_on_every_near_tie),
    };
    return cmocka_run_group_tests(tests, cli_setup, cli_teardown);
}
