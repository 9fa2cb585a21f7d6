/* The forming host's amplitudes (driver/hosts/form_amp.h): TABULAR as it
 * always was, SMOOTH STEP against its closed form (Abaqus' 5th-order
 * polynomial) and its defining property, zero first and second derivatives
 * at every point, by finite differences; monotone between points; and
 * through the case reader, a bad DEFINITION named at file:line. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "driver/cases/form_case.h"
#include "driver/hosts/form_amp.h"
#include "tests/support/check.h"

static double T[] = {0.0, 0.01, 0.05, 0.2};
static double A[] = {0.0, 1.0, -0.5, 2.0};
#define NP 4

static pf_form_amp amp_of(int definition)
{
    pf_form_amp a = {"A", definition, NP, T, A};
    return a;
}

/* The linear interpolation written independently: the same expression the
 * host used before SMOOTH STEP, so equality is bit for bit. */
static double tabular_ref(double t)
{
    if (t <= T[0])
        return A[0];
    for (int i = 1; i < NP; i++)
        if (t <= T[i])
            return A[i - 1] + (A[i] - A[i - 1]) * (t - T[i - 1]) / (T[i] - T[i - 1]);
    return A[NP - 1];
}

static void test_tabular_unchanged(void **state)
{
    (void)state;
    pf_form_amp a = amp_of(PF_FORM_AMP_TABULAR);
    for (int k = -50; k <= 2500; k++) {
        double t = 1e-4 * k + 1e-7 * (k % 7);
        assert_true(pf_form_amp_value(&a, t) == tabular_ref(t));
    }
    assert_true(pf_form_amp_value(&a, 0.005) == 0.5);
    assert_true(pf_form_amp_value(NULL, 0.3) == 1.0);
}

/* The closed form's values: xi^3 (10 - 15 xi + 6 xi^2) at xi = 1/4, 1/2,
 * 3/4 is 53/512, 1/2, 459/512 (exact in binary), and the amplitude is
 * constant outside the points. */
static void test_smooth_values(void **state)
{
    (void)state;
    pf_form_amp a = amp_of(PF_FORM_AMP_SMOOTH_STEP);
    const double xi[] = {0.25, 0.5, 0.75}, s[] = {53.0 / 512, 0.5, 459.0 / 512};
    for (int i = 0; i + 1 < NP; i++)
        for (int k = 0; k < 3; k++) {
            double t = T[i] + xi[k] * (T[i + 1] - T[i]);
            double want = A[i] + (A[i + 1] - A[i]) * s[k];
            PF_ASSERT_NEAR(pf_form_amp_value(&a, t), want, 1e-14);
        }
    for (int i = 0; i < NP; i++)
        PF_ASSERT_NEAR(pf_form_amp_value(&a, T[i]), A[i], 1e-15);
    assert_true(pf_form_amp_value(&a, -1.0) == A[0]);
    assert_true(pf_form_amp_value(&a, 5.0) == A[NP - 1]);
}

/* Central differences of the value against the polynomial's derivative
 * 30 xi^2 (1 - xi)^2 (A_{i+1} - A_i) / (t_{i+1} - t_i) inside each
 * interval (second order in h), and at each point the one-sided slopes and
 * the second difference, which vanish there: O(h^2) and O(h) (a TABULAR
 * amplitude's slope there is O(1), the jump the smooth step removes). */
static void test_smooth_derivatives(void **state)
{
    (void)state;
    pf_form_amp a = amp_of(PF_FORM_AMP_SMOOTH_STEP), lin = amp_of(PF_FORM_AMP_TABULAR);
    for (int i = 0; i + 1 < NP; i++) {
        double dt = T[i + 1] - T[i], da = A[i + 1] - A[i], h = 1e-5 * dt;
        for (int k = 1; k < 20; k++) {
            double x = k / 20.0, t = T[i] + x * dt;
            double fd = (pf_form_amp_value(&a, t + h) - pf_form_amp_value(&a, t - h)) / (2 * h);
            double exact = 30 * x * x * (1 - x) * (1 - x) * da / dt;
            PF_ASSERT_NEAR(fd, exact, 1e-6 * fabs(da / dt));
        }
    }
    /* Near a point S(xi) = 10 xi^3 + O(xi^4): a side's difference over h is
     * 10 (h / dt)^2 dA / dt, its share of the second difference 10 h dA / dt^3. */
    for (int i = 0; i < NP; i++) {
        double dtm = i > 0 ? T[i] - T[i - 1] : INFINITY, dam = i > 0 ? A[i] - A[i - 1] : 0.0;
        double dtp = i + 1 < NP ? T[i + 1] - T[i] : INFINITY;
        double dap = i + 1 < NP ? A[i + 1] - A[i] : 0.0, h = 1e-3 * fmin(dtm, dtp);
        double bp = 11 * h * h * fabs(dap) / (dtp * dtp * dtp);
        double bm = 11 * h * h * fabs(dam) / (dtm * dtm * dtm);
        double f0 = pf_form_amp_value(&a, T[i]), fp = pf_form_amp_value(&a, T[i] + h),
               fm = pf_form_amp_value(&a, T[i] - h);
        assert_true(fabs(fp - f0) / h <= bp);
        assert_true(fabs(f0 - fm) / h <= bm);
        assert_true(fabs(fp - 2 * f0 + fm) / (h * h) <= (bp + bm) / h);
        if (i + 1 < NP)    /* the linear amplitude's slope leaving the point: dA / dt */
            PF_ASSERT_NEAR((pf_form_amp_value(&lin, T[i] + h) - A[i]) / h, dap / dtp, 1e-9 * fabs(dap / dtp));
    }
}

/* Between two points the step goes one way only, and stays between them. */
static void test_smooth_monotone(void **state)
{
    (void)state;
    pf_form_amp a = amp_of(PF_FORM_AMP_SMOOTH_STEP);
    for (int i = 0; i + 1 < NP; i++) {
        double sgn = A[i + 1] > A[i] ? 1.0 : -1.0, prev = A[i];
        for (int k = 1; k <= 1000; k++) {
            double v = pf_form_amp_value(&a, T[i] + k * 1e-3 * (T[i + 1] - T[i]));
            assert_true(sgn * (v - prev) >= 0.0);
            assert_true(sgn * (v - A[i]) >= 0.0 && sgn * (A[i + 1] - v) >= -1e-15);
            prev = v;
        }
    }
}

#define CASE(def)                                                                       \
    "*BLANK, LENGTH=20, WIDTH=20, SIZE=5, NAME=B\n"                                     \
    "*MEMBRANE SECTION, ELSET=B, MATERIAL=PF_ISO_X\n 1.0\n*MATERIAL, NAME=PF_ISO_X\n"   \
    "*DENSITY\n 1e-9\n*USER MATERIAL, CONSTANTS=2\n 1000., 0.\n"                        \
    "*AMPLITUDE, NAME=UP" def "\n 0., 0., 1e-4, 1.\n"                                   \
    "*STEP\n*DYNAMIC, EXPLICIT\n , 1e-4\n"                                              \
    "*BOUNDARY, AMPLITUDE=UP\n 1, 1, 1, 0.01\n*END STEP\n"

/* The reader: the definition reaches the amplitude (TABULAR by default); a
 * misspelt one is named, with its line and the choices. */
static void test_reader(void **state)
{
    (void)state;
    const char *defs[] = {"", ", DEFINITION=TABULAR", ", DEFINITION=SMOOTH STEP"};
    const int want[] = {PF_FORM_AMP_TABULAR, PF_FORM_AMP_TABULAR, PF_FORM_AMP_SMOOTH_STEP};
    const char *texts[] = {CASE(""), CASE(", DEFINITION=TABULAR"),
                           CASE(", DEFINITION=SMOOTH STEP")};
    char err[1024];
    for (int k = 0; k < 3; k++) {
        pf_form_case fc;
        if (pf_form_case_read_string(texts[k], "amp.inp", &fc, err, sizeof err)) {
            print_error("%s: %s\n", defs[k], err);
            fail();
        }
        assert_int_equal(fc.namp, 1);
        assert_int_equal(fc.amp[0].definition, want[k]);
        PF_ASSERT_NEAR(pf_form_amp_value(&fc.amp[0], 2.5e-5),
                            want[k] == PF_FORM_AMP_TABULAR ? 0.25 : 53.0 / 512, 1e-15);
        pf_form_case_free(&fc);
    }
    pf_form_case fc;
    *err = '\0';
    assert_int_not_equal(pf_form_case_read_string(CASE(", DEFINITION=SMOOTH"), "bad.inp", &fc,
                                                  err, sizeof err), 0);
    print_message("  %s\n", err);
    assert_non_null(strstr(err, "bad.inp:9:"));
    assert_non_null(strstr(err, "SMOOTH"));
    assert_non_null(strstr(err, "SMOOTH STEP"));
    assert_non_null(strstr(err, "TABULAR"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tabular_unchanged),  cmocka_unit_test(test_smooth_values),
        cmocka_unit_test(test_smooth_derivatives), cmocka_unit_test(test_smooth_monotone),
        cmocka_unit_test(test_reader),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
