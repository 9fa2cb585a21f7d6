/* S4R shells alone (driver/hosts/form_shell_alone.h): plies of shells with
 * no membrane elements, membrane and bending from plyform's vugens_
 * (PF_BEND_ELASTIC with its membrane part Em: N = Em [e11, e22, e12]), the
 * masses from the section's DENSITY=, against independent references:
 *   a strip in uniaxial tension (4 S4R, Em = 100 N/mm, stretched by 10 %
 *     with a smooth step and held, fixed increments dt and dt / 2): the end
 *     force against the section's closed form Em W e, e = ln(lambda) in the
 *     limit, and at a finite increment the sum of the host's rate-form
 *     increments (lambda_n+1 - lambda_n) / lambda_n+1; the same strip as M3D4R
 *     (PF_ISO, E t = Em, nu = 0) overlaid by a membrane-free section against
 *     ln(lambda) (its strain is the log of U: no increment error);
 *   a cantilever strip under its own weight (Em = 50 N/mm, B = 119.2 N mm,
 *     4 and 8 elements) against the cantilever rig's elastica
 *     (driver/rigs/cantilever.h), and next to the overlaid strip of
 *     tests/test_form_shell.c (the same in-plane stiffness from PF_ISO);
 *   1 and 2 threads, nblock 64, 3 and 1: the same bits;
 *   bad input, each a named error. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "driver/cases/form_case.h"
#include "driver/hosts/form_shell_alone.h"
#include "driver/rigs/cantilever.h"

#include "tests/support/check.h"
#include "tests/support/form.h"
#include "tests/support/text.h"

/* ---- a case: read, bind, open (membrane carrier, shells), run ---- */

typedef struct {
    pf_form_case fc;
    pf_form_membrane mb;
    pf_form_shell sh;
} alone_job;

/* The carriers get their modulus from the opened shells (as cmd_form.c). */
static void open_job(alone_job *j, const char *text, int nblock)
{
    char err[1024];
    memset(j, 0, sizeof *j);
    form_test_read("alone.inp", text, &j->fc);
    form_test_open_shells(&j->fc, &j->mb, &j->sh, nblock);
    int rc = pf_form_shell_carry(&j->mb, &j->sh, err, sizeof err);
    PF_ASSERT_OK(rc, err);
}

static void run_job(alone_job *j, pf_form_history_fn row, void *ctx, int nthreads)
{
    pf_form_job job = form_test_job(&j->fc, &j->mb, NULL, row, ctx);
    job.step.sh = &j->sh;
    job.step.nthreads = nthreads;
    form_test_run(&job);
}

static void close_job(alone_job *j)
{
    pf_form_shell_close(&j->sh);
    pf_form_membrane_close(&j->mb);
    pf_form_case_free(&j->fc);
}

/* A strip of ne x 1 S4R alone, numbered and noded as form_test_strip's
 * shells (1001 .., ELSET=elset; nodes 1 .. ne + 1 along y = -wid / 2). */
static void alone_strip(text_buf *b, int ne, double len, double wid, const char *elset)
{
    text_put(b, "*NODE\n");
    for (int k = 0; k < 2 * (ne + 1); k++)
        text_put(b, " %d, %.17g, %.17g, 0.\n", k + 1, len * (k % (ne + 1)) / ne,
                 wid * (k / (ne + 1)) - 0.5 * wid);
    text_put(b, "*ELEMENT, TYPE=S4R, ELSET=%s\n", elset);
    for (int e = 1; e <= ne; e++)
        text_put(b, " %d, %d, %d, %d, %d\n", 1000 + e, e, e + 1, e + ne + 2, e + ne + 1);
}

/* A ply of ne x 1 elements: S4R alone (ELSET=elset), the section's
 * membrane part em (N/mm) and DENSITY=rho; or overlaid, form_test_strip's
 * M3D4R (PF_ISO, E t = em, nu = 0, density rho, t = 1 mm) under a
 * membrane-free section.  Bending modulus eb, K11 = K22 = 100 N/mm. */
static void strip_ply(text_buf *b, int overlaid, int ne, double len, double wid,
                      const char *elset, double em, double rho, double eb)
{
    if (overlaid) {
        form_test_strip(b, ne, len, wid, elset);
        text_put(b, "*MEMBRANE SECTION, ELSET=PLY, MATERIAL=PF_ISO_PLY\n 1.\n"
                    "*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n %.17g\n"
                    "*USER MATERIAL, CONSTANTS=2\n %.17g, 0.\n", rho, em);
        text_put(b, "*SHELL GENERAL SECTION, ELSET=%s, USER, PROPERTIES=8, VARIABLES=3\n",
                 elset);
    } else {
        alone_strip(b, ne, len, wid, elset);
        text_put(b, "*SHELL GENERAL SECTION, ELSET=%s, USER, PROPERTIES=8, VARIABLES=3, "
                    "DENSITY=%.17g\n", elset, rho);
    }
    text_put(b, " 1.\n 1., 1., 0., 90., 1., 1., %.17g, %.17g\n"
                "*TRANSVERSE SHEAR STIFFNESS\n 100., 100.\n", overlaid ? 0.0 : em, eb);
}

/* A quintic smooth step from 0 at t = 0 to 1 at t = tr, tabulated. */
static void smooth_amplitude(text_buf *b, double tr)
{
    text_put(b, "*AMPLITUDE, NAME=SMOOTH\n");
    for (int k = 0; k <= 200; k++) {
        double u = k / 200.0;
        text_put(b, " %.17g, %.17g\n", u * tr, u * u * u * (10.0 - 15.0 * u + 6.0 * u * u));
    }
}

/* ---- a strip in uniaxial tension ---- */

#define TNE 4
#define TL 100.0            /* mm */
#define TW 10.0
#define TEM 100.0           /* membrane stiffness E t, N/mm (t = 1 mm) */
#define TU 10.0             /* stretch, mm: lambda = 1.1 */
#define TR 0.04             /* ramp, s (some 130 wave transits) */
#define TT 0.045            /* ramp and hold */

static char *tension_case(int overlaid, double dt)
{
    text_buf b;
    text_open(&b, 60000);
    strip_ply(&b, overlaid, TNE, TL, TW, "PF_BEND_ELASTIC_T", TEM, 1e-9, 1000.0);
    text_put(&b, "*NSET, NSET=LEFT\n 1, %d\n*NSET, NSET=RIGHT\n %d, %d\n"
                 "*NSET, NSET=ALL, GENERATE\n 1, %d, 1\n",
             TNE + 2, TNE + 1, 2 * TNE + 2, 2 * TNE + 2);
    smooth_amplitude(&b, TR);
    text_put(&b, "*STEP\n*DYNAMIC, EXPLICIT, DIRECT USER CONTROL\n %.17g, %.17g\n"
                 "*BOUNDARY\n ALL, 3, 6\n LEFT, 1, 1\n 1, 2, 2\n"
                 "*BOUNDARY, AMPLITUDE=SMOOTH\n RIGHT, 1, 1, %.17g\n"
                 "*OUTPUT, HISTORY, NUMBER INTERVAL=10\n*END STEP\n", dt, TT, TU);
    return b.b;
}

/* The pulled end's reaction along x, the last row's. */
static int end_force(void *ctx, const pf_form_run *r)
{
    const double *rf = pf_form_run_reaction(r);
    *(double *)ctx = rf[3 * TNE] + rf[3 * (2 * TNE + 1)];
    return 0;
}

/* The end force of the strip; *mean_n: the elements' mean N11. */
static double tension(int overlaid, double dt, double *eh, double *mean_n)
{
    char *text = tension_case(overlaid, dt);
    alone_job j;
    double f = 0.0;
    open_job(&j, text, 64);
    free(text);
    run_job(&j, end_force, &f, 1);
    /* the rate form's strain, sum (lambda_n+1 - lambda_n) / lambda_n+1 */
    double lp = 1.0, e = 0.0;
    long n = lround(TT / dt);
    for (long k = 1; k <= n; k++) {
        double l = 1.0 + TU / TL * pf_form_amp_value(&j.fc.amp[0], k * dt);
        e += (l - lp) / l, lp = l;
    }
    *eh = e, *mean_n = 0.0;
    for (int k = 0; k < TNE; k++)
        *mean_n += (overlaid ? j.mb.s[4 * k] /* x t = 1 */ : j.sh.N[3 * k]) / TNE;
    close_job(&j);
    return f;
}

static void test_tension(void **state)
{
    (void)state;
    const double ref = TEM * TW * log(1.0 + TU / TL), dt = 8e-6;
    double e1, e2, eo, n1, n2, no;
    double f1 = tension(0, dt, &e1, &n1), f2 = tension(0, dt / 2, &e2, &n2);
    double fo = tension(1, dt, &eo, &no);
    double rich = 2.0 * f2 - f1;   /* first order: Richardson with 2 */
    print_message("closed form Em W ln(lambda) = %.9f N\n", ref);
    print_message("shells alone, dt %g: end force %.9f N (%+.2e), rate-form sum Em W e_h = "
                  "%.9f (%+.2e); the elements' mean N11 W %.9f (%+.2e from Em W e_h)\n", dt, f1,
                  f1 / ref - 1.0, TEM * TW * e1, f1 / (TEM * TW * e1) - 1.0, n1 * TW,
                  n1 / (TEM * e1) - 1.0);
    print_message("shells alone, dt %g: end force %.9f N (%+.2e), rate-form sum %.9f (%+.2e); "
                  "mean N11 W %.9f (%+.2e)\n", dt / 2, f2, f2 / ref - 1.0, TEM * TW * e2,
                  f2 / (TEM * TW * e2) - 1.0, n2 * TW, n2 / (TEM * e2) - 1.0);
    print_message("extrapolated (first order) %.9f N (%+.2e)\n", rich, rich / ref - 1.0);
    print_message("overlaid M3D4R (PF_ISO) + membrane-free S4R, dt %g: end force %.9f N "
                  "(%+.2e); mean S11 t W %.9f (%+.2e); shells alone extrapolated %+.2e from "
                  "it; e_h / ln(lambda) - 1 = %+.2e\n", dt, fo, fo / ref - 1.0, no * TW,
                  no * TW / ref - 1.0, rich / fo - 1.0, eo / log(1.0 + TU / TL) - 1.0);
    /* The shell's membrane strain is its rate form, first order in dt (the
     * increment's B at its end: e_h = sum dlambda / lambda_n+1), the
     * membrane's the log of U: the two strips differ by that error.  Each
     * element force is its own closed form to 1.6e-9 (shell; what is left
     * halves with dt: the rest of the host's first-order kinematics) and
     * 7e-11 (membrane); the end force adds the end nodes' inertia of the
     * ramp (under 3e-6). */
    PF_ASSERT_REL(n1, TEM * e1, 1e-8);
    PF_ASSERT_REL(n2, TEM * e2, 1e-8);
    PF_ASSERT_REL(no * TW, ref, 1e-9);
    PF_ASSERT_REL(f1, TEM * TW * e1, 3e-6);
    PF_ASSERT_REL(f2, TEM * TW * e2, 3e-6);
    PF_ASSERT_REL(rich, ref, 3e-6);
    PF_ASSERT_REL(fo, ref, 3e-6);
}

/* ---- a cantilever strip under its own weight ---- */

#define LEN 300.0
#define WID 25.0
#define QW (1600e-12 * 9810.0)  /* 1600 g/m^2 under 9810 mm/s^2: N/mm^2 */
#define EB 1430.4           /* B = 119.2 N mm at t = 1 mm */
#define CEM 50.0            /* the section's Em = the overlaid strip's PF_ISO E t */
#define TRAMP 8.0
#define THOLD 2.4

/* The strip (alone, or overlaid on PF_ISO membranes with Em = 0 in the
 * section), clamped at x = 0, its weight as nodal loads ramped over TRAMP
 * and held to tend. */
static char *cantilever_case(int overlaid, int ne, double tend)
{
    text_buf b;
    text_open(&b, 60000 + (size_t)ne * 200);
    strip_ply(&b, overlaid, ne, LEN, WID, "PF_BEND_ELASTIC_NCF", CEM, 1.6e-9, EB);
    text_put(&b, "*NSET, NSET=CLAMP\n 1, %d\n*NSET, NSET=TIP\n %d, %d\n"
                 "*NSET, NSET=MID, GENERATE\n 2, %d, 1\n*NSET, NSET=MID, GENERATE\n %d, %d, 1\n",
             ne + 2, ne + 1, 2 * ne + 2, ne, ne + 3, 2 * ne + 1);
    smooth_amplitude(&b, TRAMP);
    double f = -QW * (LEN / ne) * WID / 2.0;
    text_put(&b, "*STEP\n*DYNAMIC, EXPLICIT\n , %.17g\n*BOUNDARY\n CLAMP, ENCASTRE\n"
                 "*CLOAD, AMPLITUDE=SMOOTH\n MID, 3, %.17g\n TIP, 3, %.17g\n"
                 "*OUTPUT, HISTORY, NUMBER INTERVAL=%d\n*END STEP\n",
             tend, f, 0.5 * f, (int)(1000.0 * tend));
    return b.b;
}

typedef struct {
    int ne, n;
    double sum, lo, hi;     /* the tip's deflection over the hold */
    long inc;               /* increments to the end */
} tip_log;

static int tip_row(void *ctx, const pf_form_run *r)
{
    tip_log *s = ctx;
    s->inc = pf_form_run_energy(r)->inc;
    if (pf_form_run_energy(r)->time < TRAMP)
        return 0;
    const double *x = pf_form_run_x(r);
    double w = -0.5 * (x[3 * s->ne + 2] + x[3 * (2 * s->ne + 1) + 2]);
    s->sum += w, s->n++;
    s->lo = s->n == 1 ? w : fmin(s->lo, w), s->hi = s->n == 1 ? w : fmax(s->hi, w);
    return 0;
}

/* The tip's mean deflection over the hold (its undamped oscillation, of
 * half-range *amp, about four periods long: the mean is off the static
 * deflection by at most amp / (4 pi)); the mean increment in *dt. */
static double cantilever(int overlaid, int ne, double *amp, double *dt)
{
    char *text = cantilever_case(overlaid, ne, TRAMP + THOLD);
    alone_job j;
    tip_log s = {.ne = ne};
    open_job(&j, text, 64);
    free(text);
    run_job(&j, tip_row, &s, 1);
    close_job(&j);
    assert_true(s.n > 1000);
    *amp = 0.5 * (s.hi - s.lo);
    *dt = (TRAMP + THOLD) / (double)s.inc;
    return s.sum / s.n;
}

static double rig_tip(int nseg)
{
    const double p[8] = {1, 1, 0, 90, 1, 1, 0, EB};
    pf_cantilever_setup su = {.length = LEN, .width = WID, .q = QW, .g = 9810.0, .time = 1.0,
                              .tol = 1e-12, .nseg = nseg, .steps = 10, .maxit = 30};
    return form_test_rig_tip("PF_BEND_ELASTIC_NCF", 1.0, p, 8, 3, &su, NULL);
}

static void test_cantilever(void **state)
{
    (void)state;
    double wr = rig_tip(400), a4, a8, ao, d4, d8, dto;
    double w4 = cantilever(0, 4, &a4, &d4), w8 = cantilever(0, 8, &a8, &d8);
    double wo = cantilever(1, 8, &ao, &dto);
    print_message("rig (400 segments): w_tip %.9f mm\n", wr);
    print_message("shells alone, 4 elements: mean w_tip %.9f mm (%+.2e), oscillating +-%.2e\n",
                  w4, w4 / wr - 1.0, a4);
    print_message("shells alone, 8 elements: mean w_tip %.9f mm (%+.2e), oscillating +-%.2e\n",
                  w8, w8 / wr - 1.0, a8);
    print_message("overlaid, 8 elements: mean w_tip %.9f mm (%+.2e), oscillating +-%.2e; "
                  "alone %+.2e from it\n", wo, wo / wr - 1.0, ao, w8 / wo - 1.0);
    print_message("mean increment: alone %.4g s (4 elements), %.4g s (8), overlaid %.4g s (8): "
                  "alone / overlaid - 1 = %+.2e\n", d4, d8, dto, d8 / dto - 1.0);
    /* As the overlaid strip (tests/test_form_shell.c: +1.2e-3, +3.5e-4 on 4,
     * 8 elements), from above towards the elastica; alone and overlaid share
     * the stiffness and the masses, the mean's bias is amp / (4 pi). */
    assert_true(w4 > w8 && w8 > wr);
    assert_true(w8 / wr - 1.0 < 4e-4);
    PF_ASSERT_NEAR(w8, wo, 2.0 * (a8 + ao) / (4.0 * M_PI));
    /* the increment: each stiffness once (the in-plane one in the carrier's
     * wave speed, not again in the shells' bound), the overlaid strip's but
     * for the shells' membrane hourglass stiffness, which alone they carry
     * (before: the in-plane stiffness twice, 15 % below the overlaid) */
    assert_true(d8 <= dto && d8 > 0.98 * dto);
}

/* ---- masses and the contact's thickness from the shell section ---- */

/* The tension strip (alone) moved rigidly along x at 100 mm/s (every node
 * prescribed), with a mass-scaling factor (0: none), the shell thickness t
 * and the die, a plane at z = -zd under the strip (a contact pair). */
static char *moving_case(double factor, double t, double zd)
{
    text_buf b;
    text_open(&b, 8000);
    alone_strip(&b, TNE, TL, TW, "PF_BEND_ELASTIC_T");
    text_put(&b, "*NSET, NSET=ALL, GENERATE\n 1, %d, 1\n"
                 "*SHELL GENERAL SECTION, ELSET=PF_BEND_ELASTIC_T, USER, PROPERTIES=8, "
                 "VARIABLES=3, DENSITY=1e-9\n %.17g\n %.17g, 1., 0., 90., 1., 1., %.17g, 1000.\n"
                 "*TOOL, NAME=DIE, TYPE=PLANE\n 0., 0., %.17g, 0., 0., 1.\n"
                 "*SURFACE INTERACTION, NAME=FRIC\n*FRICTION\n 0.\n"
                 "*CONTACT PAIR, INTERACTION=FRIC\n PF_BEND_ELASTIC_T, DIE\n"
                 "*STEP\n*DYNAMIC, EXPLICIT\n , 1e-4\n", 2 * TNE + 2, t, t, TEM, -zd);
    if (factor > 0.0)
        text_put(&b, "*FIXED MASS SCALING, FACTOR=%.17g\n", factor);
    text_put(&b, "*BOUNDARY\n ALL, 2, 6\n DIE, 1, 3\n*BOUNDARY, TYPE=VELOCITY\n ALL, 1, 1, 100.\n"
                 "*OUTPUT, HISTORY, NUMBER INTERVAL=2\n*END STEP\n");
    return b.b;
}

static int kinetic(void *ctx, const pf_form_run *r)
{
    *(double *)ctx = pf_form_run_energy(r)->allke;
    return 0;
}

static double moving_ke(double factor)
{
    char *text = moving_case(factor, 1.0, 0.6);
    alone_job j;
    double ke = 0.0;
    open_job(&j, text, 64);
    free(text);
    run_job(&j, kinetic, &ke, 1);
    close_job(&j);
    return ke;
}

static void test_mass_contact(void **state)
{
    (void)state;
    /* ALLKE of the rigid motion: rho t L W v^2 / 2 from DENSITY= and the
     * thickness (no rotation, no other mass), times the scaling factor */
    const double ke = 0.5 * 1e-9 * 1.0 * TL * TW * 100.0 * 100.0;
    double k1 = moving_ke(0.0), k4 = moving_ke(4.0);
    print_message("ALLKE of the moving strip %.17g (rho t A v^2 / 2 = %.17g), with FACTOR=4 "
                  "%.17g\n", k1, ke, k4);
    PF_ASSERT_REL(k1, ke, 1e-14);
    PF_ASSERT_REL(k4, 4.0 * ke, 1e-14);
    /* the die 0.6 below the mid-surface: clear of a 1 mm shell (its faces
     * 0.5 off: the runs above), overclosed by 0.4 by a 2 mm one (the
     * shell's own thickness is the contact's offset) */
    alone_job j;
    char err[1024] = "", *text = moving_case(0.0, 2.0, 0.6);
    open_job(&j, text, 64);
    free(text);
    pf_form_job job = form_test_job(&j.fc, &j.mb, NULL, NULL, NULL);
    job.step.sh = &j.sh;
    assert_int_not_equal(pf_form_explicit_run(&job, err, sizeof err), 0);
    PF_ASSERT_SAYS(err, "node 1 starts inside tool DIE");
    PF_ASSERT_SAYS(err, "overclosure 0.4");
    close_job(&j);
}

/* ---- threads and block sizes ---- */

/* The final positions of a run (its last history row). */
static int last_x(void *ctx, const pf_form_run *r)
{
    memcpy(ctx, pf_form_run_x(r), 30 * sizeof(double));
    return 0;
}

static void bits(int nthreads, int nblock, double x[30], double rot[30])
{
    char *text = cantilever_case(0, 4, 1.0);
    alone_job j;
    open_job(&j, text, nblock);
    free(text);
    run_job(&j, last_x, x, nthreads);
    memcpy(rot, j.sh.rot, 30 * sizeof(double));
    close_job(&j);
}

static void test_threads(void **state)
{
    (void)state;
    double x0[30], r0[30], x[30], r[30];
    bits(1, 64, x0, r0);
    assert_true(x0[3 * 4 + 2] < -1.0);   /* the tip has come down */
    static const int runs[3][2] = {{2, 64}, {2, 3}, {1, 1}};
    for (int k = 0; k < 3; k++) {
        bits(runs[k][0], runs[k][1], x, r);
        assert_memory_equal(x, x0, sizeof x);
        assert_memory_equal(r, r0, sizeof r);
    }
}

/* ---- bad input ---- */

#define NODES "*NODE\n 1, 0, 0\n 2, 10, 0\n 3, 10, 10\n 4, 0, 10\n"
#define SEC(extra, t, em)                                                                   \
    "*SHELL GENERAL SECTION, ELSET=PF_BEND_ELASTIC_S, USER, PROPERTIES=8, VARIABLES=3" extra \
    "\n " t "\n 0.2, 1., 0., 90., 1., 1., " em ", 125.\n"
#define STEP "*STEP\n*DYNAMIC, EXPLICIT\n , 1e-3\n*END STEP\n"

static void refused_read(const char *text, const char *want)
{
    pf_form_case fc;
    char err[1024] = "";
    assert_int_not_equal(pf_form_case_read_string(text, "bad.inp", &fc, err, sizeof err), 0);
    PF_ASSERT_SAYS(err, want);
}

static void test_bad_input(void **state)
{
    (void)state;
    refused_read(NODES "*ELEMENT, TYPE=S4R, ELSET=OTHER\n 2, 1, 2, 3, 4\n"
                 SEC(", DENSITY=1e-9", "0.2", "10.") STEP,
                 "element 2 (ELSET=OTHER) is in no *SHELL GENERAL SECTION");
    refused_read(NODES "*ELEMENT, TYPE=S4R, ELSET=PF_BEND_ELASTIC_S\n 2, 1, 2, 3, 4\n"
                 SEC("", "0.2", "10.") STEP,
                 "bad.inp:8: shell section PF_BEND_ELASTIC_S: shells alone (no membrane "
                 "elements in the case) need DENSITY= > 0");
    refused_read(NODES "*ELEMENT, TYPE=S4R, ELSET=PF_BEND_ELASTIC_S\n 2, 1, 2, 3, 4\n"
                 SEC(", DENSITY=1e-9", "0.", "10.") STEP,
                 "bad.inp:9: the section thickness must be > 0");
    refused_read(NODES "*ELEMENT, TYPE=S4R, ELSET=PF_BEND_ELASTIC_S\n 2, 1, 2, 3, 4\n"
                 SEC(", DENSITY=1e-9", "0.2", "10.")
                 "*MEMBRANE SECTION, ELSET=PF_BEND_ELASTIC_S, MATERIAL=M\n 0.2\n"
                 "*MATERIAL, NAME=M\n*DENSITY\n 1e-9\n*USER MATERIAL, CONSTANTS=2\n 1., 0.\n"
                 STEP,
                 "bad.inp:11: the case has no membrane elements (S4R shells alone)");
    /* a bending-only section (Em = 0) alone: no membrane stiffness */
    alone_job j;
    char err[1024] = "";
    memset(&j, 0, sizeof j);
    form_test_read("bad.inp", NODES "*ELEMENT, TYPE=S4R, ELSET=PF_BEND_ELASTIC_S\n"
                   " 2, 1, 2, 3, 4\n" SEC(", DENSITY=1e-9", "0.2", "0.") STEP, &j.fc);
    form_test_open_shells(&j.fc, &j.mb, &j.sh, 64);
    assert_int_not_equal(pf_form_shell_carry(&j.mb, &j.sh, err, sizeof err), 0);
    PF_ASSERT_SAYS(err, "shell section PF_BEND_ELASTIC_S (bad.inp:8): shells alone (no "
                        "membrane elements on their nodes) need the section's membrane "
                        "stiffness");
    close_job(&j);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tension),
        cmocka_unit_test(test_cantilever),
        cmocka_unit_test(test_mass_contact),
        cmocka_unit_test(test_threads),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
