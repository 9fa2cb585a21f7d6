/* pf_form_tool_gaps (the contact's near nodes at once) against
 * pf_form_tool_gap point by point, to the bit (distance and normal): every
 * tool kind, a die and a blank holder (axis down) moved off its reference,
 * with points over the flat face, the fillet, the bore, on the axis, at the
 * flat face's bound, signed zeros and non-finite coordinates (a NaN for a
 * NaN), through an index list that skips and repeats nodes. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "driver/hosts/form_tool.h"

#define NP 64

static int same(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0 || (isnan(a) && isnan(b));
}

/* Points around a die of opening 77.5 and fillet 5 at about z = 0. */
static void points(double x[3 * NP])
{
    double c = 82.5;
    for (int i = 0; i < NP; i++) {
        double th = 0.37 * i, r = 40.0 + 1.7 * i, z = 0.6 - 0.05 * (i % 7);
        x[3 * i] = r * cos(th), x[3 * i + 1] = r * sin(th), x[3 * i + 2] = z;
    }
    x[0] = 0.0, x[1] = -0.0, x[2] = 0.6;                      /* on the axis */
    x[3] = c * (1.0 + 0.5e-9), x[4] = 0.0, x[5] = 0.6;          /* at the face's bound */
    x[6] = c, x[7] = -0.0, x[8] = -0.0;                          /* the fillet's corner */
    x[9] = 77.5, x[10] = 0.0, x[11] = -10.0;                     /* on the bore's wall */
    x[12] = NAN, x[13] = 1.0, x[14] = 0.6;
    x[15] = INFINITY, x[16] = 0.0, x[17] = 0.6;
    x[18] = 1e120, x[19] = 0.0, x[20] = 1e120;                   /* w0 beyond 1e100 */
}

static void check_tool(const pf_form_tool *t)
{
    double x[3 * NP], d[NP], n[3 * NP];
    int k[NP], m = 0;
    points(x);
    for (int i = 0; i < NP; i += 1 + i % 3)     /* skips some nodes */
        k[m++] = i;
    k[m++] = 5, k[m++] = 0;                     /* and repeats two */
    pf_form_tool_gaps(t, x, m, k, d, n);
    for (int i = 0; i < m; i++) {
        double n1[3], d1 = pf_form_tool_gap(t, x + 3 * k[i], n1);
        assert_true(same(d[i], d1));
        for (int r = 0; r < 3; r++)
            assert_true(same(n[3 * i + r], n1[r]));
    }
    pf_form_tool_gaps(t, x, 0, k, d, n);        /* no points: nothing written */
}

static void test_die_and_holder(void **state)
{
    (void)state;
    pf_form_tool die = {PF_FORM_TOOL_DIE, "DIE", {0.0, 0.0, -0.601}, {0.0, 0.0, 0.0},
                        {0.0, 0.0, 1.0}, 77.5, 5.0, 0, NULL};
    check_tool(&die);
    pf_form_tool holder = {PF_FORM_TOOL_DIE, "HOLDER", {0.0, 0.0, 0.601}, {0.1, -0.2, -0.003},
                           {0.0, 0.0, -1.0}, 77.5, 5.0, 0, NULL};
    check_tool(&holder);
    double s = sqrt(0.5);
    pf_form_tool tilted = {PF_FORM_TOOL_DIE, "TILTED", {1.0, 2.0, 0.0}, {0.0, 0.0, 0.5},
                           {0.0, s, s}, 77.5, 0.0, 0, NULL};  /* no fillet, an axis off z */
    check_tool(&tilted);
}

static void test_other_kinds(void **state)
{
    (void)state;
    pf_form_tool punch = {PF_FORM_TOOL_SPHERE, "PUNCH", {0.0, 0.0, 76.2}, {0.0, 0.0, -1.0},
                          {0.0, 0.0, 1.0}, 75.0, 0.0, 1, NULL};
    check_tool(&punch);
    punch.shank = 0;
    check_tool(&punch);
    pf_form_tool plane = {PF_FORM_TOOL_PLANE, "PLANE", {0.0, 0.0, 0.5}, {0.0, 0.0, 0.0},
                          {0.0, 0.0, -1.0}, 0.0, 0.0, 0, NULL};
    check_tool(&plane);
    pf_form_tool cyl = {PF_FORM_TOOL_CYLINDER, "CYL", {0.0, 0.0, 60.0}, {0.0, 0.0, 0.0},
                        {1.0, 0.0, 0.0}, 50.0, 0.0, 0, NULL};
    check_tool(&cyl);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_die_and_holder),
                                       cmocka_unit_test(test_other_kinds)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
