/* Bad forming input is a named error: the keyword or parameter at
 * file:line, the element or node by its number, the tool and node that
 * start overclosed, the user's increment above the stable one.  And the
 * hourglass controls a section reads reach its elements. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include "driver/cases/form_case.h"
#include "tests/support/form.h"

#define MATERIAL                                                                        \
    "*MEMBRANE SECTION, ELSET=B, MATERIAL=PF_ISO_X\n 1.0\n*MATERIAL, NAME=PF_ISO_X\n"   \
    "*DENSITY\n 1e-9\n*USER MATERIAL, CONSTANTS=2\n 1000., 0.\n"
#define STEP "*STEP\n*DYNAMIC, EXPLICIT\n , 1e-4\n*END STEP\n"
#define SQUARE                                                                          \
    "*NODE\n 1, 0, 0\n 2, 10, 0\n 3, 10, 10\n 4, 0, 10\n"

/* Reads and runs text; returns the message ("" when it ran). */
static void run_text(const char *text, char *err, size_t errlen)
{
    pf_form_case fc;
    *err = '\0';
    if (pf_form_case_read_string(text, "bad.inp", &fc, err, errlen))
        return;
    for (int k = 0; k < fc.nmat; k++)
        fc.matl[k].vumat = vumat_;
    pf_form_membrane mb;
    if (pf_form_membrane_open(&mb, &fc.mesh, fc.sec, fc.matl, fc.nmat, 16, err, errlen) == 0) {
        pf_form_job job = {&mb, fc.bc, fc.nbc, fc.cl, fc.ncl, fc.tools, fc.ntools, fc.step,
                           NULL, NULL, NULL};
        pf_form_explicit_run(&job, err, errlen);
        pf_form_membrane_close(&mb);
    }
    pf_form_case_free(&fc);
}

static void expect(const char *text, const char *const *parts)
{
    char err[1024];
    run_text(text, err, sizeof err);
    print_message("  %s\n", err);
    for (int i = 0; parts[i]; i++)
        if (!strstr(err, parts[i])) {
            print_error("missing \"%s\" in \"%s\"\n", parts[i], err);
            fail();
        }
}

static void test_unknown_keyword(void **state)
{
    (void)state;
    expect("*NODES\n 1, 0, 0\n", (const char *const[]){"bad.inp:1:", "NODES", NULL});
    expect("*BLANK, LENGHT=10, WIDTH=10, SIZE=5\n",
           (const char *const[]){"bad.inp:1:", "LENGHT", "LENGTH", NULL});
}

static void test_mesh_errors(void **state)
{
    (void)state;
    expect(SQUARE " 5, 20, 20\n*ELEMENT, TYPE=M3D4R, ELSET=B\n 1, 1, 2, 3, 4\n" MATERIAL STEP,
           (const char *const[]){"node 5 is in no element", NULL});
    expect("*NODE\n 1, 0, 0\n 2, 10, 0\n 3, 3, 3\n 4, 0, 10\n*ELEMENT, TYPE=M3D4R, ELSET=B\n"
           " 7, 1, 2, 3, 4\n" MATERIAL STEP,
           (const char *const[]){"element 7", "inverted, degenerate or not convex", NULL});
    expect(SQUARE "*ELEMENT, TYPE=M3D4R, ELSET=B\n 7, 1, 3, 2, 4\n" MATERIAL STEP,
           (const char *const[]){"element 7 has zero area", NULL});
    expect(SQUARE "*ELEMENT, TYPE=M3D4R, ELSET=B\n 7, 1, 2, 2, 4\n" MATERIAL STEP,
           (const char *const[]){"element 7", "node 2 appears twice", NULL});
    expect(SQUARE "*ELEMENT, TYPE=M3D4R, ELSET=B\n 7, 1, 2, 3, 9\n" MATERIAL STEP,
           (const char *const[]){"element 7", "node 9 is not defined", NULL});
    /* A ply of S4R alone beside a membrane ply: the reason, not only the node. */
    expect(SQUARE " 11, 0, 0, 1\n 12, 10, 0, 1\n 13, 10, 10, 1\n 14, 0, 10, 1\n"
           "*ELEMENT, TYPE=M3D4R, ELSET=B\n 1, 1, 2, 3, 4\n"
           "*ELEMENT, TYPE=S4R, ELSET=PF_BEND_ELASTIC_A\n 201, 11, 12, 13, 14\n" MATERIAL STEP,
           (const char *const[]){"node 11 is in no element", "S4R alone beside overlaid plies",
                                 "not supported", NULL});
}

static void test_tool_inside(void **state)
{
    (void)state;
    expect("*BLANK, LENGTH=20, WIDTH=20, SIZE=5, NAME=B\n" MATERIAL
           "*TOOL, NAME=PUNCH, TYPE=SPHERE, RADIUS=5.\n 0., 0., 4.\n" STEP,
           (const char *const[]){"PUNCH", NULL});
}

static void test_unstable_increment(void **state)
{
    (void)state;
    expect("*BLANK, LENGTH=20, WIDTH=20, SIZE=5, NAME=B\n" MATERIAL
           "*STEP\n*DYNAMIC, EXPLICIT, DIRECT USER CONTROL\n 1e-5, 1e-4\n*END STEP\n",
           (const char *const[]){"fixed time increment 1e-05", "stable increment",
                                 "element", NULL});
}

static void test_hourglass_input(void **state)
{
    (void)state;
    const char *sq = SQUARE "*ELEMENT, TYPE=M3D4R, ELSET=B\n 1, 1, 2, 3, 4\n";
    char text[2048];
    snprintf(text, sizeof text, "%s*MEMBRANE SECTION, ELSET=B, MATERIAL=M, CONTROLS=HG\n 1.0\n"
             "*MATERIAL, NAME=M\n*DENSITY\n 1e-9\n*USER MATERIAL, CONSTANTS=2\n 1000., 0.\n"
             STEP, sq);
    expect(text, (const char *const[]){"bad.inp:8:", "no *SECTION CONTROLS, NAME=HG", NULL});
    snprintf(text, sizeof text, "%s" MATERIAL "*HOURGLASS STIFFNESS\n 1.\n" STEP, sq);
    expect(text, (const char *const[]){"bad.inp:15:", "MEMBRANE SECTION", NULL});
    snprintf(text, sizeof text, "%s*MEMBRANE SECTION, ELSET=B, MATERIAL=PF_ISO_X\n 1.0\n"
             "*HOURGLASS STIFFNESS\n -2.\n*MATERIAL, NAME=PF_ISO_X\n*DENSITY\n 1e-9\n"
             "*USER MATERIAL, CONSTANTS=2\n 1000., 0.\n" STEP, sq);
    expect(text, (const char *const[]){"bad.inp:11:", "must be > 0", NULL});
    snprintf(text, sizeof text, "%s*SECTION CONTROLS, NAME=HG, HOURGLASS=VISKOUS\n"
             "*MEMBRANE SECTION, ELSET=B, MATERIAL=PF_ISO_X, CONTROLS=HG\n 1.0\n"
             "*MATERIAL, NAME=PF_ISO_X\n*DENSITY\n 1e-9\n*USER MATERIAL, CONSTANTS=2\n"
             " 1000., 0.\n" STEP, sq);
    expect(text, (const char *const[]){"bad.inp:8:", "VISKOUS", NULL});
}

/* The hourglass coefficient of a 10 x 10 square (sum |dN/dX|^2 = 0.02, A0
 * = 100, h0 = 1): by default 0.005 G with G = E / 2 from the packaging call
 * (PF_ISO, E = 1000, nu = 0), else the *HOURGLASS STIFFNESS value times the
 * DISPLACEMENT HOURGLASS factor; the viscous form flagged. */
static void test_hourglass_controls(void **state)
{
    (void)state;
    static const char *const extra[] = {
        "", "*HOURGLASS STIFFNESS\n 2.5\n", "*HOURGLASS STIFFNESS\n 2.5\n"};
    static const char *const ctl[] = {"", ", CONTROLS=HG", ", CONTROLS=HG"};
    static const char *const form[] = {"STIFFNESS", "STIFFNESS", "VISCOUS"};
    const double want[] = {0.005 * 500.0 * 100.0 * 0.02, 0.5 * 2.5 * 100.0 * 0.02, -1.0};
    for (int k = 0; k < 3; k++) {
        char text[2048];
        snprintf(text, sizeof text, SQUARE "*ELEMENT, TYPE=M3D4R, ELSET=B\n 1, 1, 2, 3, 4\n"
                 "*SECTION CONTROLS, NAME=HG, HOURGLASS=%s, DISPLACEMENT HOURGLASS=0.5\n"
                 "*MEMBRANE SECTION, ELSET=B, MATERIAL=PF_ISO_X%s\n 1.0\n%s"
                 "*MATERIAL, NAME=PF_ISO_X\n*DENSITY\n 1e-9\n*USER MATERIAL, CONSTANTS=2\n"
                 " 1000., 0.\n" STEP, form[k], ctl[k], extra[k]);
        pf_form_case fc;
        form_test_read("hg.inp", text, &fc);
        pf_form_membrane mb;
        form_test_open(&fc, &mb, 4);
        assert_float_equal(fc.matl[0].shear, 500.0, 1e-9 * 500.0);
        assert_int_equal(fc.sec[0].hg.viscous, k == 2);
        if (want[k] > 0.0)
            assert_float_equal(mb.khg[0], want[k], 1e-12 * want[k]);
        pf_form_membrane_close(&mb);
        pf_form_case_free(&fc);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_unknown_keyword), cmocka_unit_test(test_mesh_errors),
        cmocka_unit_test(test_tool_inside), cmocka_unit_test(test_unstable_increment),
        cmocka_unit_test(test_hourglass_input), cmocka_unit_test(test_hourglass_controls),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
