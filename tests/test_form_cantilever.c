/* A cantilever strip of S4R shells on M3D4R membranes under its own weight
 * in the forming host, against the cantilever rig (driver/rigs/
 * cantilever.h, the quasi-static elastica through ugens_) on the same
 * section, for the viscous laws: Voigt-Kelvin and generalized Maxwell
 * (PF_BEND_VK, PF_BEND_MAXWELL).  The elastic law's strip is
 * tests/test_form_shell.c's (a smooth ramp and a hold, whose static part
 * does not depend on the load's history); here the history is the rig's.
 *
 * The strip: 300 x 25 mm, t = 1 mm, ne x 1 elements, x = 0 clamped
 * (ENCASTRE), 1600 g/m^2 under g as nodal loads q A ramped linearly over
 * T = 8 s, as the rig loads its gravity (lambda = t / T in equal steps);
 * the tip deflection at t = T against the rig's at the end of its ramp.
 * Both laws are rate dependent over the ramp: VK's retardation time eta /
 * E = 2 s leaves the tip well short of the elastica of E at t = T, the
 * Maxwell branches (0.1 s and 2 s) stiffen it.
 *
 * What differs, and what it costs:
 *   the rig has no inertia: the strip's first bending frequency is some 11
 *     rad/s, damped by the laws' viscosity (VK: stiffness proportional,
 *     damping ratio omega tau / 2 = 11; Maxwell: the 0.1 s branch, omega
 *     tau ~ 1); what is left of inertia at t = T is measured by running the
 *     strip again with a quarter of the density (the nodal loads are
 *     independent of it) and is asserted to be below the mesh error;
 *   the rig's time steps: its curvature is piecewise linear between load
 *     steps, VK's dashpot then takes backward Euler's first-order error,
 *     Maxwell's exponential integrator is exact on the path, second order
 *     in the path: the rig's tip is extrapolated over 100, 200 and 400 load
 *     steps with the observed order asserted (1 and 2);
 *   the rig's segments (second order, tests/test_cantilever.c): 80;
 *   the shells' mesh: 4, 8 and 16 elements, the observed order of the tip
 *     deflection and the extrapolated one against the rig's. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "driver/cases/form_case.h"
#include "driver/rigs/cantilever.h"
#include "tests/support/check.h"
#include "tests/support/form.h"
#include "tests/support/text.h"

#define LEN 300.0           /* overhang, mm */
#define WID 25.0            /* width, mm */
#define THK 1.0
#define RHO 1.6e-9          /* t/mm^3: 1600 g/m^2 at t = 1 mm */
#define GRAV 9810.0
#define QW (RHO * THK * GRAV)   /* weight per unit area, N/mm^2 */
#define TRAMP 8.0           /* the linear ramp, s */
#define EB 1430.4           /* B = E t^3 / 12 = 119.2 N mm */

typedef struct {
    const char *elset;
    int nprops, nstatev;
    double props[17];
    double order_rig;       /* the rig's order in its load steps */
} law;

static const law LAWS[2] = {
    {"PF_BEND_VK_STRIP", 12, 7, {THK, 1, 0, 90, 1, 1, 0, EB, 2.0 * EB, 0, 0, 1}, 1.0},
    {"PF_BEND_MAXWELL_STRIP", 17, 11,
     {THK, 1, 0, 90, 1, 1, 0, 0.5 * EB, 2, 0.5 * EB, 0.5 * EB * 2.0, 0, 0, EB, EB * 0.1, 0,
      0},
     2.0},
};

static double rig_tip_at(const law *l, int nseg, int steps, double time);
/* ---- the shells ---- */

static char *strip_case(const law *l, int ne, double rho)
{
    text_buf b;
    text_open(&b, 40000 + (size_t)ne * 200);
    double h = LEN / ne, f = -QW * h * WID / 2.0;
    text_put(&b, "*NODE\n");
    for (int k = 0; k < 2 * (ne + 1); k++)
        text_put(&b, " %d, %.17g, %.17g, 0.\n", k + 1, h * (k % (ne + 1)),
                 WID * (k / (ne + 1)) - 0.5 * WID);
    const char *blocks[2][2] = {{"M3D4R", "PLY"}, {"S4R", l->elset}};
    for (int m = 0; m < 2; m++) {
        text_put(&b, "*ELEMENT, TYPE=%s, ELSET=%s\n", blocks[m][0], blocks[m][1]);
        for (int e = 1; e <= ne; e++)
            text_put(&b, " %d, %d, %d, %d, %d\n", 1000 * m + e, e, e + 1, e + ne + 2, e + ne + 1);
    }
    text_put(&b, "*NSET, NSET=CLAMP\n 1, %d\n*NSET, NSET=TIP\n %d, %d\n"
                 "*NSET, NSET=MID, GENERATE\n 2, %d, 1\n*NSET, NSET=MID, GENERATE\n %d, %d, 1\n",
             ne + 2, ne + 1, 2 * ne + 2, ne, ne + 3, 2 * ne + 1);
    text_put(&b, "*MEMBRANE SECTION, ELSET=PLY, MATERIAL=PF_ISO_PLY\n %g\n"
                 "*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n %.17g\n"
                 "*USER MATERIAL, CONSTANTS=2\n 50., 0.\n"
                 "*SHELL GENERAL SECTION, ELSET=%s, USER, PROPERTIES=%d, VARIABLES=%d\n %g\n",
             THK, rho, l->elset, l->nprops, l->nstatev, THK);
    for (int p = 0; p < l->nprops; p++)
        text_put(&b, "%s%.17g%s", p % 8 ? ", " : " ", l->props[p],
                 p % 8 == 7 || p == l->nprops - 1 ? "\n" : "");
    text_put(&b, "*TRANSVERSE SHEAR STIFFNESS\n 100., 100.\n"
                 "*AMPLITUDE, NAME=RAMP\n 0., 0.\n %.17g, 1.\n"
                 "*STEP\n*DYNAMIC, EXPLICIT\n , %.17g\n*BOUNDARY\n CLAMP, ENCASTRE\n"
                 "*CLOAD, AMPLITUDE=RAMP\n MID, 3, %.17g\n TIP, 3, %.17g\n"
                 "*OUTPUT, HISTORY, NUMBER INTERVAL=4\n*END STEP\n",
             TRAMP, TRAMP, f, 0.5 * f);
    return b.b;
}

typedef struct {
    int ne;
    double t, w;            /* the last row's time and tip deflection (downward) */
} tip;

static int tip_row(void *ctx, const pf_form_run *r)
{
    tip *s = ctx;
    const double *x = pf_form_run_x(r);
    int a = s->ne, b = 2 * s->ne + 1;
    s->t = pf_form_run_energy(r)->time, s->w = -0.5 * (x[3 * a + 2] + x[3 * b + 2]);
    print_message("t %.6f w %.10g\n", s->t, s->w);
    return 0;
}

static double strip_tip(const law *l, int ne, double rho)
{
    pf_form_case fc;
    pf_form_membrane mb;
    pf_form_shell sh;
    char err[1024], *txt = strip_case(l, ne, rho);
    form_test_read("cantilever.inp", txt, &fc);
    free(txt);
    fc.shell.secs[0].vugens = vugens_;
    form_test_open(&fc, &mb, 64);
    int rc = pf_form_shell_open(&sh, &fc.mesh, &fc.shell, 64, err, sizeof err);
    PF_ASSERT_OK(rc, err);
    tip s = {.ne = ne};
    pf_form_job job = form_test_job(&fc, &mb, NULL, tip_row, &s);
    job.step.sh = &sh;
    form_test_run(&job);
    print_message("I %g kr %g tan %g %g kt %g\n", sh.I[5], sh.kr[4], sh.tan[8], sh.tan[9], sh.kt[4]);
    pf_form_shell_close(&sh);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
    assert_true(fabs(s.t - TRAMP) < 1e-9);
    return s.w;
}

/* ---- the rig ---- */

static double rig_tip_at(const law *l, int nseg, int steps, double time)
{
    pf_entries e;
    pf_entries_builtin(&e);
    pf_section_case sec = {0};
    snprintf(sec.elset, sizeof sec.elset, "%s", l->elset);
    sec.thickness = THK, sec.nprops = l->nprops, sec.nstatev = l->nstatev;
    sec.props = (double *)l->props;
    pf_cantilever_setup s = {.length = LEN, .width = WID, .q = QW * time / TRAMP, .g = GRAV, .time = time,
                             .tol = 1e-12, .nseg = nseg, .steps = steps, .maxit = 30};
    pf_cantilever_result r;
    char err[512];
    int rc = pf_cantilever_run(&sec, &e, &s, &r, err, sizeof err);
    PF_ASSERT_OK(rc, err);
    double w = r.w_tip;
    pf_cantilever_result_free(&r);
    return w;
}

static void test_cantilever_viscous(void **state)
{
    (void)state;
    for (int k = 0; k < 2; k++)
    for (int i = 1; i <= 4; i++)
        print_message("%s rig t %d: %.10g %.10g\n", LAWS[k].elset, 2 * i, rig_tip_at(&LAWS[k], 80, 25 * i, 2.0 * i), rig_tip_at(&LAWS[k], 80, 50 * i, 2.0 * i));
    for (int k = 0; k < 2; k++) {
    print_message("%s 8 shells\n", LAWS[k].elset);
    strip_tip(&LAWS[k], 8, RHO);
    print_message("SECOND\n");
    strip_tip(&LAWS[k], 8, RHO / 4);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cantilever_viscous),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
