/* plyform gap with VALIDATE= and a rig effect: the params fitted under
 * *FREE, RIG on the case's rig must be the ones the validation rig runs
 * with, for the rig effect itself and for its composition onto the law the
 * ladder climbs.  Twin: rotation-bending curves from a Voigt-Kelvin section
 * with the rig's fixture friction on (MF 0.02 N mm beyond 0.2 rad), fitted
 * at 0.1 / 1 / 10 rpm and judged at 0.3 / 3 / 5 rpm (two judging speeds,
 * six curves, bound vk's shrink only to [0.79, 2.74] with the few-cluster
 * interval: too few to climb it and compose on it).  The validation cases are
 * written once with MF=0 and once with MF=0.5: the held-out errors must not
 * change, and the composed rung must be judged with the friction on. */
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

/* NAME.csv: 3 replicates (thickness 0.2 mm -2, 0, +2 %) at each of the nrpm
 * speeds, a VK section (E 125 MPa, eta 100 MPa s) in the rig with fixture
 * friction, 0.5 % noise drawn from phase onwards. */
static void write_curves(const char *name, const double *rpm, int nrpm, int phase)
{
    pf_entries e;
    pf_entries_builtin(&e);
    char file[64];
    snprintf(file, sizeof file, "%s.csv", name);
    FILE *f = cli_open(file);
    fprintf(f, "# twin: VK section in the rig with fixture friction\n"
               "curve,rate_rpm,angle_rad,moment_Nmm\n");
    for (int i = 0, k = phase; i < nrpm; i++)
        for (int r = 0; r < 3; r++) {
            double t = 0.2 * (1 + 0.02 * (r - 1));
            double p[12] = {t, 1, 0, 90, 1, 1, 0, 125, 100, 0, 0, 1};
            pf_section_case sec = {.thickness = t, .nprops = 12, .nstatev = 7, .props = p};
            snprintf(sec.elset, sizeof sec.elset, "PF_BEND_VK_TWIN");
            pf_rotbend_setup s = {.rpm = rpm[i], .length = 20, .width = 25, .phi_max = 0.5,
                                  .n = 50, .every = 1, .entry = PF_SENTRY_UGENS,
                                  .friction = 1, .mf = 0.02, .phi_f = 0.2};
            pf_rig_table tb;
            char err[512];
            assert_int_equal(pf_rotbend_run(&sec, &e, &s, &tb, err, sizeof err), 0);
            for (int j = 1; j < tb.nrows; j++, k++) {
                double noise = 0.005 * fmod(sin(12.9898 * (k + 1)) * 43758.5453, 1.0);
                fprintf(f, "%s%g_%d,%g,%.17g,%.17g\n", name, rpm[i], r, rpm[i],
                        tb.v[j * tb.ncols + 1], tb.v[j * tb.ncols + 3] * (1 + noise));
            }
            pf_rig_table_free(&tb);
        }
    fclose(f);
}

#define ELASTIC "*SHELL GENERAL SECTION, ELSET=PF_BEND_ELASTIC_T, USER, PROPERTIES=8, " \
                "VARIABLES=3\n 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 300.\n"
#define VK "*SHELL GENERAL SECTION, ELSET=PF_BEND_VK_T, USER, PROPERTIES=12, VARIABLES=7\n" \
           " 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 300.\n 500., 0., 0., 1.\n"
#define RIG "*RIG, TYPE=ROTATION BENDING, LENGTH=20, WIDTH=25, ROTATION=0.52, INC=52"

/* A case on DATA.csv: law, rig options, *FREE lines. */
static void write_case(const char *name, const char *law, const char *rig, const char *data,
                       const char *free_lines)
{
    char text[2048];
    snprintf(text, sizeof text,
             "%s" RIG "%s\n*FIT, DATA=%s.csv, CURVE=curve, X=angle_rad, Y=moment_Nmm, "
             "COND1=rate_rpm, XMAX=0.5, SKIP=0.05, STARTS=1, SEED=1\n%s",
             law, rig, data, free_lines);
    cli_write(name, text);
}

/* The number after "key": in the JSON object named `name`. */
static double effect_number(const char *buf, const char *name, const char *key)
{
    return atof(cli_json_member(buf, name, key));
}

/* The plan run with the friction's validation case written with MF = mf. */
static void run_with(double mf, char *buf, size_t n)
{
    char rig[128];
    snprintf(rig, sizeof rig, ", FRICTION, MF=%g, PHIF=0.3", mf);
    write_case("friction_v.inp", ELASTIC, rig, "val", "");
    cli_gap_json("plan.inp", buf, n);
}

static void test_validate_rig_effect(void **state)
{
    (void)state;
    const double train[3] = {0.1, 1, 10}, val[3] = {0.3, 3, 5};
    write_curves("train", train, 3, 0);
    write_curves("val", val, 3, 1000);
    const char *fr = "*FREE\n 8, 1., 10000.\n*FREE, RIG\n MF, 0., 1.\n PHIF, 0.05, 0.5\n";
    write_case("elastic.inp", ELASTIC, "", "train", "*FREE\n 8, 1., 10000.\n");
    write_case("elastic_v.inp", ELASTIC, "", "val", "");
    write_case("vk.inp", VK, "", "train", "*FREE\n 8, 1., 10000.\n 9, 1., 100000.\n");
    write_case("vk_v.inp", VK, "", "val", "");
    write_case("friction.inp", ELASTIC, ", FRICTION, MF=0.01, PHIF=0.3", "train", fr);
    cli_write("plan.inp", "*GAP, NAME=validate\n"
                          "*BASE, CASE=elastic.inp, VALIDATE=elastic_v.inp\n"
                          "*EFFECT, NAME=vk, CASE=vk.inp, VALIDATE=vk_v.inp\n"
                          "*EFFECT, NAME=friction, CASE=friction.inp, VALIDATE=friction_v.inp, "
                          "RIG\n*REGIMES\n 0.05, 0.25, 0.5\n*BOOTSTRAP, B=100, SEED=3\n");
    static char at0[65536], at05[65536];
    run_with(0.0, at0, sizeof at0);
    run_with(0.5, at05, sizeof at05);
    double f0 = effect_number(at0, "friction", "rmse_heldout");
    double f05 = effect_number(at05, "friction", "rmse_heldout");
    double c0 = effect_number(at0, "vk + friction", "rmse_heldout");
    double c05 = effect_number(at05, "vk + friction", "rmse_heldout");
    double vk = effect_number(at0, "vk", "rmse_heldout");
    print_message("held-out RMSE, validation MF written 0 / 0.5: friction %.6g / %.6g, "
                  "vk + friction %.6g / %.6g (vk %.6g)\n", f0, f05, c0, c05, vk);
    PF_ASSERT_REL(f05, f0, 1e-12);
    PF_ASSERT_REL(c05, c0, 1e-12);
    /* the composition runs the fitted friction on the validation rig: the
     * hidden friction there is explained on top of the law */
    assert_true(strncmp(cli_json_member(at0, "vk + friction", "verdict"), "\"accepted", 9) == 0);
    assert_true(c0 < vk);
    /* its fitted params reported with standard errors: the twin's MF and PHIF */
    const char *params = strstr(strstr(at0, "\"name\": \"vk + friction\""), "\"params\": [");
    assert_non_null(params);
    double mf = effect_number(params, "MF", "value"), se = effect_number(params, "MF", "stderr");
    double phif = effect_number(params, "PHIF", "value");
    double se_phif = effect_number(params, "PHIF", "stderr");
    print_message("vk + friction: MF = %.5g +- %.2g (0.02 hidden), PHIF = %.5g +- %.2g (0.2)\n",
                  mf, se, phif, se_phif);
    assert_true(se > 0 && fabs(mf - 0.02) < 3 * se);
    assert_true(se_phif > 0 && fabs(phif - 0.2) < 3 * se_phif);
    assert_non_null(strstr(at0, "\"measure\": {"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_validate_rig_effect),
    };
    return cmocka_run_group_tests(tests, cli_setup, cli_teardown);
}
