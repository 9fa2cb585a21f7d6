/* The "confounded" verdict of plyform gap, on the design that produces it in a
 * friction lab: every velocity tested at its own temperature (hotter at
 * higher speed), so a velocity effect and a temperature effect are two
 * readings of the same trend.  Data: friction-sled steady-slip forces from
 * the closed form (docs/verification.md section 9) with a viscous term and no temperature
 * dependence, replicate scatter of mu and noise; menu: the viscous term,
 * PF_FRIC's Arrhenius factor on mu (T as COND3), and the two together written
 * as a rung-2 case (AFTER=viscous, ADDS=temperature).  The tool must accept
 * both alone, climb the viscous term, find that the temperature adds nothing
 * on top of it, and call it confounded, naming the separating experiment. */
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

#define NV 5

static const double VEL[NV] = {1, 3, 10, 30, 100};

/* The temperature (deg C) of each velocity as the lab reads it, to 1 C:
 * near the one at which PF_FRIC's Arrhenius factor exp(Q (1/T - 1/T_ref))
 * on mu (Q = -5000 K, T_ref = 200 C at 10 mm/s; the case's own eta 1e-4
 * fixed) gives the data's force mu p + eta v: 194 C at 1 mm/s to 238 C at
 * 100.  So the design confounds the two effects almost completely, a
 * velocity effect and a temperature effect being one trend read two ways,
 * the reading's rounding leaving the temperature a little behind.  (A
 * weaker proxy, temperatures linear in the test order, is refused by the
 * held-out curves: shrink 1.33, interval [0.96, 1.41].) */
static double temp_of(double v, double mu, double eta)
{
    const double p = 0.1, eta_case = 1e-4, vref = 10.0;
    double r = (mu + (eta - eta_case) * v / p) / (mu + (eta - eta_case) * vref / p);
    return round(1.0 / (1.0 / 473.15 - log(r) / 5000.0) - 273.15);
}

/* Forces F = (mu_r p + eta v) A of 3 replicates per velocity (mu_r = mu
 * (1 + 0.03 z), z in -1, 0, 1 shifted per velocity), 0.5 % noise. */
static void write_data(double mu, double eta)
{
    const double p = 0.1, A = 100.0 * 50.0, z[3] = {-1.0, 0.0, 1.0};
    char path[512];
    snprintf(path, sizeof path, "%s/confound.csv", cli_dir());
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "# closed-form sled pulls, viscous term, temperature rising with velocity\n"
               "curve,velocity,pressure,T,disp,force\n");
    int k = 0;
    for (int i = 0; i < NV; i++)
        for (int r = 0; r < 3; r++) {
            double mr = mu * (1 + 0.03 * z[(r + i) % 3]);
            for (int q = 2; q <= 20; q++, k++) {
                double noise = 0.005 * fmod(sin(78.233 * (k + 1)) * 43758.5453, 1.0);
                fprintf(f, "v%g_%d,%g,%g,%.17g,%.17g,%.17g\n", VEL[i], r, VEL[i], p,
                        temp_of(VEL[i], mu, eta),
                        0.1 * q, (mr * p + eta * VEL[i]) * A * (1 + noise));
            }
        }
    fclose(f);
}

/* A sled case with PF_FRIC's 12 props (Arrhenius reference 200 deg C) and
 * the given *FREE lines. */
static void write_case(const char *name, const char *free_lines)
{
    char text[1024];
    snprintf(text, sizeof text,
             "*SURFACE INTERACTION, NAME=PF_FRIC_T, USER, PROPERTIES=12, DEPVAR=8\n"
             " 1000., 100., 0.3, 0.0001, 0., 0., 0., 0.\n 0., 0., 200., 273.15\n"
             "*RIG, TYPE=FRICTION SLED, INTERACTION=PF_FRIC_T, VARIANT=PULL-THROUGH, "
             "LENGTH=100., WIDTH=50., DISTANCE=2., POINTS=1, INC=20\n"
             "*FIT, DATA=confound.csv, CURVE=curve, X=disp, Y=force, COND1=velocity, "
             "COND2=pressure, COND3=T, SKIP=0.15, STARTS=1, SEED=1\n*FREE\n 3, 0.01, 1.\n%s",
             free_lines);
    cli_write(name, text);
}

/* The verdict string of the effect NAME in the gap JSON in buf. */
static const char *verdict_of(const char *buf, const char *name, char *out, size_t n)
{
    const char *v = cli_json_member(buf, name, "verdict") + 1;
    size_t len = strcspn(v, "\"");
    snprintf(out, n, "%.*s", (int)(len < n ? len : n - 1), v);
    return out;
}

static void test_confounded_by_design(void **state)
{
    (void)state;
    write_data(0.2, 0.0004);
    write_case("coulomb.inp", "");
    write_case("viscous.inp", " 4, 1e-7, 0.01\n");
    write_case("temperature.inp", " 8, -20000., 20000.\n");
    write_case("both.inp", " 4, 1e-7, 0.01\n 8, -20000., 20000.\n");
    cli_write("plan.inp",
              "*GAP, NAME=confound\n*BASE, CASE=coulomb.inp\n"
              "*EFFECT, NAME=viscous, CASE=viscous.inp\n"
              "*EFFECT, NAME=temperature, CASE=temperature.inp, "
              "SEPARATE=pull at one velocity over several temperatures\n"
              "*EFFECT, NAME=viscous + temperature, CASE=both.inp, AFTER=viscous, "
              "ADDS=temperature\n"
              "*REGIMES\n 0.15, 2.01\n*BOOTSTRAP, B=200, SEED=2\n");
    char err[8192];
    assert_int_equal(cli_plyform("gap %s/plan.inp --json %s/confound.json --quiet > "
                                 "%s/confound.txt", err, sizeof err), 0);
    static char buf[65536];
    cli_slurp("confound.json", buf, sizeof buf);
    char v1[32], v2[32], v3[32];
    verdict_of(buf, "viscous", v1, sizeof v1);
    verdict_of(buf, "temperature", v2, sizeof v2);
    verdict_of(buf, "viscous + temperature", v3, sizeof v3);
    /* not supported on top of the viscous term: set against the interface
     * temperature's own detectable size (PF_FRIC's QMU, the one param it
     * adds), not the general 3 */
    double det = atof(cli_json_member(buf, "viscous + temperature", "detectable_size"));
    print_message("viscous + temperature: detectable size %g\n", det);
    assert_true(det == 1.5);
    cli_slurp("confound.txt", buf, sizeof buf);
    print_message("viscous: %s; temperature: %s; viscous + temperature: %s\n", v1, v2, v3);
    const char *note = strstr(buf, "confounded with");
    if (note)
        print_message("  %.*s\n", (int)strcspn(note, "\n"), note);
    assert_string_equal(v1, "accepted");
    assert_string_equal(v2, "confounded");
    assert_string_equal(v3, "not supported");
    assert_non_null(strstr(buf, "confounded with viscous"));
    assert_non_null(strstr(buf, "pull at one velocity over several temperatures"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_confounded_by_design),
    };
    return cmocka_run_group_tests(tests, cli_setup, cli_teardown);
}
