/* A cantilever strip of S4R shells on M3D4R membranes under its own weight
 * in the forming host, against the cantilever rig (driver/rigs/
 * cantilever.h: the quasi-static elastica through ugens_) on the same
 * section, for the viscous laws: generalized Maxwell and Voigt-Kelvin
 * (PF_BEND_MAXWELL, PF_BEND_VK).  The elastic law's strip is
 * tests/test_form_shell.c's (a smooth ramp and a hold: its static part does
 * not depend on the load's history); here the history is the rig's.
 *
 * The strip: 300 x 25 mm, t = 1 mm, ne x 1 elements, x = 0 clamped
 * (ENCASTRE), 1600 g/m^2 under g as nodal loads q A ramped linearly over
 * T = 8 s, as the rig loads its gravity; the tip deflection at t = 2, 4, 6
 * and 8 s against the rig run to that time with that share of the load
 * (the same history).  Both laws are rate dependent over the ramp: the
 * Maxwell branches (relaxation times 2 s and 0.1 s on an equilibrium
 * spring of half the elastic fixture's modulus) relax while it loads; VK's
 * retardation time eta / E = 2 s holds the tip back early in the ramp.
 *
 * The rig's reference at each time: 80 segments and 20 load steps a
 * second, extrapolated in its steps (Maxwell's exponential integrator is
 * exact on the rig's piecewise-linear curvature path, which is second
 * order; VK's dashpot on it is backward Euler, first order: observed 1.93
 * and 1.20 over 5 / 10 / 20 steps a second, asserted within 0.3) and in
 * its segments (second order, tests/test_cantilever.c: 40 and 80).
 *
 * What the comparison measures (numbers in docs/forming.md):
 *   Maxwell: the shells' mesh, order 2.2 at t = 8 (4, 8, 16 elements),
 *     extrapolated to 1.4e-4 above the rig: 6e-5 of it the strip's inertia
 *     (the rig has none; a quarter of the density, the nodal loads
 *     unchanged, takes 4.4e-5 off on 8 elements, and it goes with the
 *     density), the rest the membrane's stretch (E t = 50 N/mm; the rig is
 *     inextensible) as on the elastic strip; at t = 2, where the tip moves
 *     fastest, the inertia leads: 1.6e-3 short on any mesh, 2.5e-4 with a
 *     quarter of the density.
 *   VK: the same at t = 8 (order 2.17, extrapolated +1.0e-4); early in
 *     the ramp the strip's translational inertia as the Maxwell strip's,
 *     more of it: 2.7e-3 short at t = 2 on every mesh, 7.4e-4 with a
 *     quarter of the density (0.28 of it: the deficit goes with the
 *     density), extrapolated to no inertia within 2.1e-4 of the rig at
 *     every time.  The section's dashpot on the
 *     rotations is implicit (form_shell.h, "The rotations' dashpot"); when
 *     the rotary inertia carried it (I >= c dt / 2 a node), the strip fell
 *     3.9 / 5.0 / 7.1 % short at t = 2 on 4 / 8 / 16 elements, the per-node
 *     floor growing against the bending mode's damping with the mesh. */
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
#define EB 1430.4           /* the elastic fixture's modulus: E t^3 / 12 = 119.2 N mm */
#define NT 4                /* compared at t = 2, 4, 6, 8 s */
#define NROW 800            /* history rows over the ramp */

typedef struct {
    const char *elset;
    int nprops, nstatev;
    double props[17];
    double rig_order;       /* the rig's order in its load steps */
} law;

static const law MAXWELL = {"PF_BEND_MAXWELL_STRIP", 17, 11,
                            {THK, 1, 0, 90, 1, 1, 0, 0.5 * EB, 2, 0.5 * EB, EB, 0, 0, EB,
                             0.1 * EB, 0, 0},
                            2.0};
static const law VK = {"PF_BEND_VK_STRIP", 12, 7, {THK, 1, 0, 90, 1, 1, 0, EB, 2.0 * EB, 0, 0, 1},
                       1.0};

static double t_at(int i)
{
    return TRAMP * (i + 1) / NT;
}

/* ---- the shells ---- */

static char *strip_case(const law *l, int ne, double rho)
{
    text_buf b;
    text_open(&b, 40000 + (size_t)ne * 200);
    double f = -QW * (LEN / ne) * WID / 2.0;
    form_test_strip(&b, ne, LEN, WID, l->elset);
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
                 "*OUTPUT, HISTORY, NUMBER INTERVAL=%d\n*END STEP\n",
             TRAMP, TRAMP, f, 0.5 * f, NROW);
    return b.b;
}

/* The tip's deflection (downward, the two tip nodes' mean) at the NT
 * times, linear between the history rows that bracket each. */
typedef struct {
    int ne, next;
    double t0, w0, w[NT];
    long inc;
    double emax, allwk;     /* the largest |ETOTAL| of the rows, ALLWK at the end */
} tip;

static int tip_row(void *ctx, const pf_form_run *r)
{
    tip *s = ctx;
    const double *x = pf_form_run_x(r);
    int a = s->ne, b = 2 * s->ne + 1;
    const pf_form_energy *en = pf_form_run_energy(r);
    double t = en->time, w = -0.5 * (x[3 * a + 2] + x[3 * b + 2]);
    s->inc = en->inc, s->emax = fmax(s->emax, fabs(en->etotal)), s->allwk = en->allwk;
    while (s->next < NT && t >= t_at(s->next) - 1e-12) {
        double tn = t_at(s->next);
        s->w[s->next++] = t > s->t0 ? s->w0 + (w - s->w0) * (tn - s->t0) / (t - s->t0) : w;
    }
    s->t0 = t, s->w0 = w;
    return 0;
}

static void strip_tip(const law *l, int ne, double rho, double w[NT])
{
    pf_form_case fc;
    pf_form_membrane mb;
    pf_form_shell sh;
    char *txt = strip_case(l, ne, rho);
    form_test_read("cantilever.inp", txt, &fc);
    free(txt);
    form_test_open_shells(&fc, &mb, &sh, 64);
    tip s = {.ne = ne};
    pf_form_job job = form_test_job(&fc, &mb, NULL, tip_row, &s);
    job.step.sh = &sh;
    form_test_run(&job);
    pf_form_shell_close(&sh);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
    assert_int_equal(s.next, NT);
    assert_true(fabs(s.t0 - TRAMP) < 1e-9);
    /* stable: the energy stays balanced (no growth from the rotations) */
    print_message("  %d shells%s: %ld increments (mean %.4g s), largest |ETOTAL| %.2e of "
                  "ALLWK %.4g N mm\n", ne, rho < RHO ? " (density / 4)" : "", s.inc,
                  TRAMP / (double)s.inc, s.emax, s.allwk);
    assert_true(s.emax < 1e-3 * s.allwk);
    memcpy(w, s.w, sizeof s.w);
}

/* ---- the rig ---- */

/* The rig's tip at time t with the load q t / T (the same linear history),
 * nseg segments, rate load steps a second. */
static double rig_tip(const law *l, int nseg, double rate, double t)
{
    pf_cantilever_setup s = {.length = LEN, .width = WID, .q = QW * t / TRAMP, .g = GRAV,
                             .time = t, .tol = 1e-12, .nseg = nseg,
                             .steps = (int)lround(rate * t), .maxit = 30};
    return form_test_rig_tip(l->elset, THK, l->props, l->nprops, l->nstatev, &s, NULL);
}

/* The rig's reference at the NT times: 80 segments at 20 steps a second,
 * extrapolated in steps (order rig_order, from 10 a second) and segments
 * (order 2, from 40).  At t = 8 the order in steps is observed (5, 10, 20
 * a second) and asserted. */
static void rig_reference(const law *l, double ref[NT])
{
    double w5 = rig_tip(l, 80, 5.0, TRAMP), w10 = rig_tip(l, 80, 10.0, TRAMP);
    double w20 = rig_tip(l, 80, 20.0, TRAMP), p = log2((w5 - w10) / (w10 - w20));
    print_message("%s rig at t = %g: %.10g / %.10g / %.10g mm at 5 / 10 / 20 steps a second: "
                  "order %.3f\n", l->elset, TRAMP, w5, w10, w20, p);
    assert_true(fabs(p - l->rig_order) < 0.3);
    for (int i = 0; i < NT; i++) {
        double t = t_at(i), a = i == NT - 1 ? w20 : rig_tip(l, 80, 20.0, t);
        double b = i == NT - 1 ? w10 : rig_tip(l, 80, 10.0, t), c = rig_tip(l, 40, 20.0, t);
        ref[i] = a + (a - b) / (pow(2.0, l->rig_order) - 1.0) + (a - c) / 3.0;
        print_message("  t = %g s: rig %.10g mm (steps %+.2e, segments %+.2e)\n", t, ref[i],
                      (a - b) / (pow(2.0, l->rig_order) - 1.0), (a - c) / 3.0);
    }
}

static void show(const char *what, const double w[NT], const double ref[NT])
{
    print_message("  %-26s", what);
    for (int i = 0; i < NT; i++)
        print_message(" %10.6f (%+.2e)", w[i], w[i] / ref[i] - 1.0);
    print_message("\n");
}

/* The law's rig reference, its strip on 4, 8, 16 elements (w) and on 8
 * with a quarter of the density (wq), shown against the reference. */
static void run_law(const law *l, double ref[NT], double w[3][NT], double wq[NT])
{
    rig_reference(l, ref);
    for (int k = 0; k < 3; k++) {
        char what[40];
        strip_tip(l, 4 << k, RHO, w[k]);
        snprintf(what, sizeof what, "%d shells:", 4 << k);
        show(what, w[k], ref);
    }
    strip_tip(l, 8, 0.25 * RHO, wq);
    show("8 shells, density / 4:", wq, ref);
}

static void test_cantilever_maxwell(void **state)
{
    (void)state;
    double ref[NT], w[3][NT], wq[NT];
    run_law(&MAXWELL, ref, w, wq);
    const int e = NT - 1;
    double p = log2((w[0][e] - w[1][e]) / (w[1][e] - w[2][e]));
    double winf = w[2][e] + (w[2][e] - w[1][e]) / (pow(2.0, p) - 1.0);
    print_message("  order of the tip at t = %g: %.3f; extrapolated %.9g mm (rig %+.2e)\n",
                  TRAMP, p, winf, winf / ref[e] - 1.0);
    /* at t = 8 the mesh: converging from above at second order to 1.4e-4
     * above the rig, inertia and membrane stretch (the head comment); the
     * inertia (8 elements, a quarter of the density) -4.4e-5 there */
    assert_true(w[0][e] > w[1][e] && w[1][e] > w[2][e] && w[2][e] > ref[e]);
    assert_true(p > 1.8 && p < 2.6);
    assert_true(fabs(winf / ref[e] - 1.0) < 2e-4);
    assert_true(fabs(wq[e] / w[1][e] - 1.0) < 1e-4);
    /* at t = 2 the strip's inertia: 1.6e-3 short on 8 elements, 2.5e-4
     * with a quarter of the density; over the ramp within 2e-3, 16 elements */
    assert_true(w[1][0] < ref[0] && fabs(w[1][0] / ref[0] - 1.0) < 2e-3);
    assert_true(fabs(wq[0] / ref[0] - 1.0) < 0.25 * fabs(w[1][0] / ref[0] - 1.0));
    for (int i = 0; i < NT; i++)
        assert_true(fabs(w[2][i] / ref[i] - 1.0) < 2e-3);
}

static void test_cantilever_vk(void **state)
{
    (void)state;
    double ref[NT], w[3][NT], wq[NT];
    run_law(&VK, ref, w, wq);
    const int e = NT - 1;
    double p = log2((w[0][e] - w[1][e]) / (w[1][e] - w[2][e]));
    double winf = w[2][e] + (w[2][e] - w[1][e]) / (pow(2.0, p) - 1.0);
    double d = w[1][0] / ref[0] - 1.0, dq = wq[0] / ref[0] - 1.0, spread = 0.0;
    for (int i = 0; i < NT - 1; i++)
        for (int k = 0; k < 2; k++)
            spread = fmax(spread, fabs(w[k][i] / w[2][i] - 1.0));
    print_message("  order of the tip at t = %g: %.3f; extrapolated %.9g mm (rig %+.2e); "
                  "t = 2 .. 6: 4 and 8 shells within %.2e of 16\n", TRAMP, p, winf,
                  winf / ref[e] - 1.0, spread);
    print_message("  deficit at t = %g: %.3e, with a quarter of the density %.3e (ratio %.3f; "
                  "translational inertia, as the density: 0.25)\n", t_at(0), d, dq, dq / d);
    print_message("  8 shells extrapolated to no inertia:");
    double w0[NT];
    for (int i = 0; i < NT; i++) {
        w0[i] = (4.0 * wq[i] - w[1][i]) / 3.0;   /* the deficit ~ density */
        print_message(" %10.6f (%+.2e)", w0[i], w0[i] / ref[i] - 1.0);
    }
    print_message("\n");
    /* Measured (4 / 8 / 16 elements at t = 2, 4, 6, 8): -2.71e-3, -4.67e-4,
     * +1.51e-4, +5.45e-4; -2.65e-3, -4.93e-4, +3.5e-6, +1.99e-4; -2.51e-3,
     * -4.69e-4, -2.24e-5, +1.22e-4.  At t = 8 the mesh, from above at second
     * order (2.17, extrapolated +1.0e-4) as the Maxwell strip's; before t = 8
     * the meshes agree to 2e-4 (1.96e-4)
     * (the implicit dashpot: with the rotary inertia that carried it, 3.9 /
     * 5.0 / 7.1 % short at t = 2, growing with the mesh), and what is left
     * of the rig is the strip's translational inertia (the rig has none) */
    static const double tol[NT] = {2.75e-3, 5e-4, 1.55e-4, 5.5e-4};
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < NT; i++)
            assert_true(fabs(w[k][i] / ref[i] - 1.0) < tol[i]);
    assert_true(w[0][e] > w[1][e] && w[1][e] > w[2][e] && w[2][e] > ref[e]);
    assert_true(p > 2.1 && p < 2.25);
    assert_true(fabs(winf / ref[e] - 1.0) < 1.05e-4);
    assert_true(spread < 2e-4);
    /* the mark of that cause: a quarter of the density, about a quarter of
     * the deficit (0.280), and the 8 elements extrapolated to no inertia
     * agree with the rig to what the Maxwell strip's mesh and membrane
     * stretch leave (measured -1.07e-4, +8.6e-5, +1.43e-4, +2.10e-4) */
    assert_true(d < 0.0 && dq / d > 0.27 && dq / d < 0.29);
    for (int i = 0; i < NT; i++)
        assert_true(fabs(w0[i] / ref[i] - 1.0) < 2.2e-4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cantilever_maxwell),
        cmocka_unit_test(test_cantilever_vk),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
