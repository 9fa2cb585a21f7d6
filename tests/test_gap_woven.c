/* The woven menu's temperature of the shear stiffness (a modifier of the
 * model layer, calib/model_membrane.c: G12's polynomial times exp(QG x),
 * QG free under *FREE, RIG) and a plan with two fabrics.  Twins from the
 * picture-frame rig at known parameters on the thermal design (every Cao et
 * al. 2008 Fig. 28 series at 180, 200, 220 C, lab factor +-6 %, 0.5 %
 * noise), one temperature held out at a time:
 *   plain weave  the published glass/PP law, an isothermal matrix viscosity,
 *                its shear stiffness shifting with temperature (QG 8000 K);
 *   "twill"      a stiffer, differently shaped G12, a stiffness independent
 *                of temperature, its matrix viscosity shifting (QV 20000 K).
 * Menu {matrix temperature (QV free), stiffness temperature (MODIFIER)} on
 * the base isothermal viscous law: on the plain weave the stiffness
 * temperature must be the top of the ladder with QG near the truth, and the
 * report must say that this attribution does not carry to the twill. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tests/support/check.h"
#include "tests/support/cli.h"
#include "calib/fitcase.h"

#define TRUTH_QG 8000.0

static char fixtures[1024];   /* the repository's fixtures/twins, absolute */

/* The law and the rig of every case; G12's polynomial c0..c5 and ETA, QV
 * as given. */
static void law(char *buf, size_t n, const char *g12, double eta, double qv)
{
    snprintf(buf, n, "*Material, name=PF_WOVEN_TWIN\n*Density\n 2.53e-09,\n"
             "*User Material, constants=22\n 35400., 35400., 0., 1., 1., 0., 90., %s, 0., "
             "10., 89.,\n 0., %g, 0.5, %g, 200., 273.15\n*Depvar\n 8,\n"
             "*RIG, TYPE=PICTURE FRAME, LAB=HKUST, THICKNESS=1.2, ANGLE=46, INC=230\n",
             g12, eta, qv);
}

/* A case on DATA (x, y, temperature), its *FREE blocks. */
static void write_case(const char *name, const char *g12, const char *data, const char *free)
{
    char head[1024], text[4096];
    law(head, sizeof head, g12, 0.03, 0.0);
    snprintf(text, sizeof text, "%s*FIT, DATA=%s, CURVE=series, X=shear_angle_deg, "
             "Y=Fnorm_N_per_mm, COND1=temperature_C, MEASURE=RMSE, XMIN=1, XMAX=45, "
             "OPTIMIZER=LEVENBERG MARQUARDT\n*CURVE SETUPS, DATA=%s/fig28_thermal_setups.csv, "
             "KEY=series\n*FREE\n 18, 0., 1.\n 19, 0.05, 1.\n%s", head, data, fixtures, free);
    cli_write(name, text);
}

/* OUT: every curve of the thermal design through the rig with this truth
 * (the stiffness' QG set on the model), lab factor and noise seeded. */
static void write_twin(const char *out, const char *g12, double eta, double qv, double qg)
{
    char head[1024], text[4096], err[1024], path[1024];
    law(head, sizeof head, g12, eta, qv);
    snprintf(text, sizeof text, "%s*FIT, DATA=%s/fig28_thermal_grid.csv, CURVE=series, "
             "X=shear_angle_deg, Y=Fnorm_N_per_mm, COND1=temperature_C, XMIN=1, XMAX=45\n"
             "*CURVE SETUPS, DATA=%s/fig28_thermal_setups.csv, KEY=series\n", head, fixtures,
             fixtures);
    cli_write("truth.inp", text);
    snprintf(path, sizeof path, "%s/truth.inp", cli_dir());
    pf_entries e;
    pf_entries_builtin(&e);
    pf_fit_case fc;
    assert_int_equal(pf_fit_case_read(path, &e, &fc, err, sizeof err), 0);
    assert_int_equal(fc.model->rig_set(fc.model_ctx, "QG", qg), 0);
    FILE *f = cli_open(out);
    fprintf(f, "# twin: %s, ETA %g, QV %g, QG %g\nseries,shear_angle_deg,Fnorm_N_per_mm,"
               "temperature_C\n", g12, eta, qv, qg);
    double props[64], y[512];
    for (int k = 0, j = 0; k < fc.curves.ncurves; k++) {
        const pf_curve *c = &fc.curves.c[k];
        assert_true(c->n <= 512);
        pf_fit_case_props(&fc, fc.start, c, props);
        assert_int_equal(fc.model->eval(fc.model_ctx, props, c, y, err, sizeof err), 0);
        double lab = 1 + 0.06 * fmod(sin(3.7 * (k + 1)) * 9631.77, 1.0);
        for (int i = 0; i < c->n; i++, j++) {
            double noise = 0.005 * fmod(sin(78.233 * (j + 1)) * 43758.5453, 1.0);
            fprintf(f, "%s,%.17g,%.17g,%.17g\n", c->id, c->x[i], y[i] * (lab + noise),
                    c->cond[0]);
        }
    }
    fclose(f);
    pf_fit_case_free(&fc);
}

#define PLAIN "0.051, -0.83, 6.1275, -12.0972, 8.48, 0."
#define TWILL "0.12, 0.4, 1.5, -4., 6., 0."

static void test_stiffness_temperature_two_fabrics(void **state)
{
    (void)state;
    char cwd[900];
    assert_non_null(getcwd(cwd, sizeof cwd));
    snprintf(fixtures, sizeof fixtures, "%s/fixtures/twins", cwd);
    write_twin("plain.csv", PLAIN, 0.03, 0.0, TRUTH_QG);
    write_twin("twill.csv", TWILL, 0.1, 20000.0, 0.0);
    const char *fabric[2] = {"plain", "twill"}, *g12[2] = {PLAIN, TWILL};
    for (int k = 0; k < 2; k++) {
        char name[64], data[64];
        snprintf(data, sizeof data, "%s.csv", fabric[k]);
        snprintf(name, sizeof name, "%s_base.inp", fabric[k]);
        write_case(name, g12[k], data, "");
        snprintf(name, sizeof name, "%s_matrix.inp", fabric[k]);
        write_case(name, g12[k], data, " 20, -30000., 30000.\n");
        snprintf(name, sizeof name, "%s_stiffness.inp", fabric[k]);
        write_case(name, g12[k], data, "*FREE, RIG\n QG, -30000., 30000.\n");
    }
    cli_write("plan.inp", "*GAP, NAME=two fabrics, FABRIC=plain weave, OTHER FABRIC=twill\n"
              "*BASE, CASE=plain_base.inp, OTHER=twill_base.inp\n"
              "*EFFECT, NAME=matrix temperature, CASE=plain_matrix.inp, OTHER=twill_matrix.inp\n"
              "*EFFECT, NAME=stiffness temperature, CASE=plain_stiffness.inp, "
              "OTHER=twill_stiffness.inp, MODIFIER\n"
              "*REGIMES\n 1., 10., 45.\n*BOOTSTRAP, B=100, SEED=3\n");
    char err[8192];
    assert_int_equal(cli_plyform("gap %s/plan.inp --json %s/w.json --quiet > %s/w.txt", err,
                                 sizeof err), 0);
    static char buf[1 << 17], rep[1 << 15];
    cli_slurp("w.json", buf, sizeof buf);
    cli_slurp("w.txt", rep, sizeof rep);
    const char *ladder = strstr(buf, "\"ladder\": [");
    assert_non_null(ladder);
    assert_non_null(strstr(ladder, "\"stiffness temperature\""));
    assert_true(strncmp(cli_json_member(buf, "stiffness temperature", "verdict"), "\"accepted",
                        9) == 0);
    const char *q = strstr(strstr(buf, "\"name\": \"stiffness temperature\""), "\"name\": \"QG\"");
    assert_non_null(q);
    double qg = atof(strstr(q, "\"value\": ") + 9);
    print_message("plain weave: stiffness temperature accepted, QG = %.0f K (truth %g)\n", qg,
                  TRUTH_QG);
    assert_true(fabs(qg - TRUTH_QG) < 0.1 * TRUTH_QG);
    const char *other = strstr(buf, "\"other_fabric\": {");
    assert_non_null(other);
    assert_non_null(strstr(other, "\"carries\": false"));
    assert_non_null(strstr(rep, "the attribution to stiffness temperature made on plain weave "
                                "does NOT carry to twill"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_stiffness_temperature_two_fabrics),
    };
    return cmocka_run_group_tests(tests, cli_setup, cli_teardown);
}
