/* Stacks in the forming host (driver/hosts/form_plies.h): two plies, each
 * its own mesh, in contact through *SURFACE / *CONTACT PAIR.
 *   Two plies sliding, the interface law PF_FRIC through vuinteraction_:
 *     the upper ply's nodes prescribed (pressed to an overclosure of 1e-4 mm
 *     in 10 ms, then slid along x at 1 mm/s for 1 s, fixed increments of
 *     1 ms), against the contact-point host (driver/hosts/contact_host.h)
 *     given the same overclosure and slip histories: the pressure and the
 *     interface shear of every slave node at every increment.
 *   A ply pressed on another (the host's penalty, Coulomb): nodal loads of a
 *     uniform 0.25 MPa on the upper ply, the lower clamped: CPRESS = force /
 *     area at every node, the total normal force the load; then dragged
 *     along x: the friction force mu N.
 *   A slave node over a convex kink of the master: the overclosure of the
 *     farther facet plane, continuous across the kink.
 *   A slave node round the master's rim: the overclosure it arrives with
 *     stress free.
 *   A user law against a tool named from the case file (*SURFACE
 *     INTERACTION, USER: PF_FRIC through vfriction_): in slip the holder's
 *     friction of fixtures/forming/press_plate.inp is its Coulomb one.
 *   Bad input: plies that start interpenetrating, plies sharing a node, a
 *     pair whose slave is no surface: named errors. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <plyform/abaqus.h>

#include "driver/cases/form_case.h"
#include "driver/hosts/contact_host.h"
#include "tests/support/form.h"

/* ---- the case: a lower ply (clamped) and an upper one ---- */

/* PF_FRIC props: KN = 1000 MPa/mm, KT = 100 MPa/mm, mu = 0.2, eta = 0.01 MPa
 * s/mm, tau0 = 0.005 MPa, no adhesion (fixtures/cases/steady_slip.inp). */
static const double FRIC[7] = {1000., 100., 0.2, 0.01, 0.005, 0., 0.};

/* Two *BLANKs: PLY1 (lower, LOWER x LOWER mm) at z = 0 and PLY2 (upper, its
 * nodes from 1001) at z = zup, both 0.3 mm thick, elements of size mm;
 * surfaces S1 (SPOS) and S2 and the pair S2 on S1 with interaction inter;
 * then the rest of the case (materials, amplitudes, step). */
static void stack_case(char *buf, size_t n, double lower, double upper, double size, double zup,
                       const char *inter, const char *rest)
{
    snprintf(buf, n,
             "*BLANK, LENGTH=%g, WIDTH=%g, SIZE=%g, NAME=PLY1\n"
             "*BLANK, LENGTH=%g, WIDTH=%g, SIZE=%g, NAME=PLY2, Z=%.17g, FIRST NODE=1001, "
             "FIRST ELEMENT=1001\n"
             "*MEMBRANE SECTION, ELSET=PLY1, MATERIAL=PF_ISO_PLY\n 0.3\n"
             "*MEMBRANE SECTION, ELSET=PLY2, MATERIAL=PF_ISO_PLY\n 0.3\n"
             "*SURFACE, TYPE=ELEMENT, NAME=S1\n PLY1, SPOS\n"
             "*SURFACE, TYPE=ELEMENT, NAME=S2\n PLY2\n"
             "%s"
             "*CONTACT PAIR, INTERACTION=PF_FRIC_PLY\n S2, S1\n%s",
             lower, lower, size, upper, upper, size, zup, inter, rest);
}

/* Runs text (named name in messages) with its ply pairs' contact, each
 * history row to row(ctx); user: the pairs' law is plyform's vuinteraction_.
 * ctx's first member is the pointer to the plies, set before the run (every
 * log below starts with it). */
static void run_stack(const char *name, const char *text, int user, pf_form_history_fn row,
                      void *ctx)
{
    pf_form_case fc;
    pf_form_membrane mb;
    pf_form_plies *pl = NULL;
    char err[1024];
    form_test_read(name, text, &fc);
    assert_true(fc.npairs >= 1);
    for (int k = 0; k < fc.npairs && user; k++) {
        assert_int_equal(fc.pairs[k].law.kind, PF_FORM_LAW_USER);
        fc.pairs[k].law.user.vuinteraction = vuinteraction_;
    }
    form_test_open(&fc, &mb, 64);
    int rc = pf_form_plies_open(&pl, &mb, fc.pairs, fc.npairs, err, sizeof err);
    if (rc)
        print_error("%s\n", err);
    assert_int_equal(rc, 0);
    *(const pf_form_plies **)ctx = pl;
    pf_form_job job = form_test_job(&fc, &mb, NULL, row, ctx);
    job.step.pl = pl;
    form_test_run(&job);
    pf_form_plies_close(pl);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
}

/* ---- two plies sliding: PF_FRIC against the contact-point host ---- */

#define NINC 1010
#define T_PRESS 0.01
#define H0 1e-4

typedef struct {
    const pf_form_plies *pl;
    int ns;
    double p[NINC + 1][4], tau[NINC + 1][4][3];
} slide_log;

static int slide_row(void *ctx, const pf_form_run *r)
{
    slide_log *s = ctx;
    long inc = pf_form_run_energy(r)->inc;
    if (inc < 1 || inc > NINC)
        return 0;
    s->ns = pf_form_plies_nslave(s->pl, 0);
    for (int k = 0; k < s->ns && k < 4; k++) {
        s->p[inc][k] = pf_form_plies_cpress(s->pl, 0, k);
        pf_form_plies_cshear(s->pl, 0, k, s->tau[inc][k]);
    }
    return 0;
}

static int host_input(void *ctx, int k, double t, pf_chost_input *in)
{
    (void)ctx, (void)k;
    in->h = H0 * fmin(t / T_PRESS, 1.0);
    in->s[0] = fmax(0.0, t - T_PRESS);
    in->area = 25.0;
    return 0;
}

typedef struct {
    double p[NINC + 1], tau[NINC + 1];
} host_log;

static int host_out(void *ctx, int inc, double time, int np, const pf_chost_point *pts)
{
    (void)time, (void)np;
    host_log *h = ctx;
    h->p[inc] = pts[0].cpress, h->tau[inc] = pts[0].cshear[0];
    return 0;
}

static void test_sliding_against_contact_host(void **state)
{
    (void)state;
    char text[4096], inter[256];
    snprintf(inter, sizeof inter, "*SURFACE INTERACTION, NAME=PF_FRIC_PLY, USER, PROPERTIES=7, "
             "DEPVAR=8\n %g, %g, %g, %g, %g, %g, %g\n", FRIC[0], FRIC[1], FRIC[2], FRIC[3],
             FRIC[4], FRIC[5], FRIC[6]);
    stack_case(text, sizeof text, 30, 10, 10, 0.3, inter,
               "*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n 1.\n*USER MATERIAL, CONSTANTS=2\n"
               " 1000., 0.\n"
               "*AMPLITUDE, NAME=PRESS\n 0., 0., 0.01, 1., 2., 1.\n"
               "*AMPLITUDE, NAME=SLIDE\n 0., 0., 0.01, 0., 0.0100001, 1., 2., 1.\n"
               "*STEP\n*DYNAMIC, EXPLICIT, DIRECT USER CONTROL\n 0.001, 1.01\n"
               "*BOUNDARY\n PLY1, ENCASTRE\n PLY2, 2, 2\n"
               "*BOUNDARY, AMPLITUDE=PRESS\n PLY2, 3, 3, -1.e-4\n"
               "*BOUNDARY, TYPE=VELOCITY, AMPLITUDE=SLIDE\n PLY2, 1, 1, 1.\n"
               "*OUTPUT, HISTORY, NUMBER INTERVAL=1010\n*END STEP\n");
    slide_log *s = calloc(1, sizeof *s);
    host_log *h = calloc(1, sizeof *h);
    assert_non_null(s), assert_non_null(h);
    run_stack("slide.inp", text, 1, slide_row, s);
    char err[1024];

    pf_chost_config cfg = {
        .entry = PF_CENTRY_VUINTERACTION, .vuinteraction = vuinteraction_,
        .interaction = "PF_FRIC_PLY", .props = FRIC, .nprops = 7, .nstatev = 8, .ndir = 3,
        .npoints = 1, .nblock = 1, .step_time = 1.01, .nincrements = NINC,
        .input = host_input,
    };
    int rc = pf_chost_run(&cfg, host_out, h, err, sizeof err);
    if (rc)
        print_error("%s\n", err);
    assert_int_equal(rc, 0);

    /* Every slave node, every increment.  The scale: the steady shear mu p +
     * eta v + tau0 = 0.035 MPa and p = KN H0 = 0.1 MPa. */
    assert_int_equal(s->ns, 4);
    double dp = 0.0, dtau = 0.0, side = 0.0;
    for (int n = 1; n <= NINC; n++)
        for (int k = 0; k < 4; k++) {
            dp = fmax(dp, fabs(s->p[n][k] - h->p[n]));
            dtau = fmax(dtau, fabs(s->tau[n][k][0] - h->tau[n]));
            side = fmax(side, fabs(s->tau[n][k][1]) + fabs(s->tau[n][k][2]));
        }
    print_message("sliding plies vs contact host: pressure %.3g of 0.1, shear %.3g of 0.035 "
                  "MPa, off-axis %.3g; end shear %.15g (host %.15g)\n", dp, dtau, side,
                  s->tau[NINC][0][0], h->tau[NINC]);
    assert_true(fabs(h->p[NINC] - 0.1) < 1e-12);
    assert_true(fabs(h->tau[NINC] + 0.035) < 1e-9);
    /* The positions carry the overclosure and slip as differences of
     * coordinates of 0.3 and 5 mm: rounding of 1e-16 x 0.3 / 1e-4 in h and
     * 1e-16 x 5 / 1e-3 in each slip increment. */
    assert_true(dp < 1e-10 * 0.1);
    assert_true(dtau < 1e-10 * 0.035);
    assert_true(side < 1e-12);
    free(s), free(h);
}

/* ---- a ply pressed on another, then dragged (Coulomb) ---- */

#define Q 0.25      /* MPa */

typedef struct {
    const pf_form_plies *pl;
    double pmin, pmax, fn_held, fn_slide, fs_slide;
    int nheld, nslide;
    pf_form_energy last;
} press_log;

static int press_row(void *ctx, const pf_form_run *r)
{
    press_log *p = ctx;
    double t = pf_form_run_energy(r)->time, fn, fs[3];
    p->last = *pf_form_run_energy(r);
    pf_form_plies_force(p->pl, 0, &fn, fs);
    if (t >= 0.006 && t <= 0.008) {
        for (int k = 0; k < pf_form_plies_nslave(p->pl, 0); k++) {
            double c = pf_form_plies_cpress(p->pl, 0, k);
            p->pmin = fmin(p->pmin, c), p->pmax = fmax(p->pmax, c);
        }
        p->fn_held += fn, p->nheld++;
    }
    if (t >= 0.011)
        p->fn_slide += fn, p->fs_slide += fs[0], p->nslide++;
    return 0;
}

/* Per node of the upper ply (20 x 20 mm, 2 mm elements, nodes 1001..1121)
 * the load of Q on its area. */
static void nodal_loads(char *buf, size_t n)
{
    size_t at = (size_t)snprintf(buf, n, "*CLOAD, AMPLITUDE=LOAD\n");
    for (int j = 0; j <= 10; j++)
        for (int i = 0; i <= 10; i++) {
            double a = (i == 0 || i == 10 ? 1.0 : 2.0) * (j == 0 || j == 10 ? 1.0 : 2.0);
            at += (size_t)snprintf(buf + at, n - at, " %d, 3, %.17g\n", 1001 + 11 * j + i,
                                   -Q * a);
        }
}

/* The upper ply (20 x 20 mm) loaded by the pressure Q under amplitude load
 * and dragged along x at 10 mm/s under amplitude drag, on the clamped lower
 * one (30 x 30 mm), 2 mm elements, to the step time; history every interval
 * increments; the plies' interaction inter. */
static void drag_case(char *text, size_t n, const char *load, const char *drag, double step,
                      int interval, const char *inter)
{
    char loads[8192], rest[12288];
    nodal_loads(loads, sizeof loads);
    snprintf(rest, sizeof rest,
             "*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n 1.5e-9\n*USER MATERIAL, CONSTANTS=2\n"
             " 1000., 0.\n"
             "*AMPLITUDE, NAME=LOAD\n %s\n*AMPLITUDE, NAME=DRAG\n %s\n"
             "*STEP\n*DYNAMIC, EXPLICIT\n , %g\n"
             "*BOUNDARY\n PLY1, ENCASTRE\n PLY2, 2, 2\n"
             "*BOUNDARY, TYPE=VELOCITY, AMPLITUDE=DRAG\n PLY2, 1, 1, 10.\n%s"
             "*OUTPUT, HISTORY, NUMBER INTERVAL=%d\n*END STEP\n", load, drag, step, loads,
             interval);
    stack_case(text, n, 30, 20, 2, 0.3, inter, rest);
}

static void test_pressed_and_dragged(void **state)
{
    (void)state;
    char text[16384];
    drag_case(text, sizeof text, "0., 0., 0.004, 1., 1., 1.", "0., 0., 0.008, 0., 0.0085, 1., "
              "1., 1.", 0.012, 2400, "*SURFACE INTERACTION, NAME=PF_FRIC_PLY\n*FRICTION\n 0.3\n"
              "*CONTACT DAMPING, DEFINITION=CRITICAL DAMPING FRACTION\n 0.5\n");
    press_log p;
    memset(&p, 0, sizeof p);
    p.pmin = INFINITY, p.pmax = -INFINITY;
    run_stack("press.inp", text, 0, press_row, &p);
    double fn = p.fn_held / p.nheld, mu = -p.fs_slide / p.fn_slide;
    print_message("pressed ply: CPRESS %.6f .. %.6f MPa (force / area %g), normal force %.6f "
                  "N (load 100); dragged: friction / normal %.6f (mu 0.3), normal %.4f N\n",
                  p.pmin, p.pmax, Q, fn, mu, p.fn_slide / p.nslide);
    assert_true(p.nheld > 100 && p.nslide > 100);
    assert_true(fabs(p.pmin - Q) < 1e-3 * Q && fabs(p.pmax - Q) < 1e-3 * Q);
    assert_true(fabs(fn - 100.0) < 1e-3 * 100.0);
    assert_true(fabs(mu - 0.3) < 1e-6);
    /* the work of the load and the drag goes into the springs, the
     * friction and the damping: the interface conserves energy */
    const pf_form_energy *e = &p.last;
    print_message("energies: ALLWK %.6g, ALLFD %.6g, ALLVD %.6g, ALLIE %.6g, ALLKE %.3g, "
                  "ETOTAL %.3g N mm\n", e->allwk, e->allfd, e->allvd, e->allie, e->allke,
                  e->etotal);
    assert_true(fabs(e->etotal) < 1e-3 * e->allwk);
}

/* ---- plies parted under shear (PF_FRIC): the released energy ---- */

/* The tangential spring energy the law holds, sum A |tau|^2 / (2 KT), and
 * the energies of the last row. */
typedef struct {
    const pf_form_plies *pl;
    double kt, stored, closed_after;
    pf_form_energy last;
} part_log;

static int part_row(void *ctx, const pf_form_run *r)
{
    part_log *p = ctx;
    double e = 0.0;
    int closed = 0;
    p->last = *pf_form_run_energy(r);
    for (int k = 0; k < pf_form_plies_nslave(p->pl, 0); k++) {
        double tau[3];
        /* the upper ply's nodes follow the lower's 16 x 16 */
        int n = pf_form_plies_slave_node(p->pl, 0, k) - 256, i = n % 11, j = n / 11;
        double a = (i == 0 || i == 10 ? 1.0 : 2.0) * (j == 0 || j == 10 ? 1.0 : 2.0);
        pf_form_plies_cshear(p->pl, 0, k, tau);
        e += a * (tau[0] * tau[0] + tau[1] * tau[1] + tau[2] * tau[2]) / (2.0 * p->kt);
        closed += pf_form_plies_status(p->pl, 0, k) != PF_FORM_OPEN;
    }
    if (p->last.time <= 0.0105)
        p->stored = e;      /* the last row before the plies part */
    if (p->last.time > 0.013)
        p->closed_after += closed;
    return 0;
}

/* PF_FRIC with KT = 10 MPa/mm: pressed with 0.25 MPa, dragged along x at
 * 10 mm/s (slipping, |tau| = mu p + eta v + tau0), then the load turned to
 * a small pull: the upper ply lifts off while it slides, and the law
 * releases its tangential spring energy (docs/interface.md, separation).
 * vuinteraction_ reports it in sfd, so the balance holds; before, ETOTAL
 * lost it. */
static void test_parted_under_shear(void **state)
{
    (void)state;
    char text[16384];
    drag_case(text, sizeof text, "0., 0., 0.004, 1., 0.01, 1., 0.0105, -0.004, 1., -0.004",
              "0., 0., 0.006, 0., 0.0065, 1., 1., 1.", 0.014, 280,
              "*SURFACE INTERACTION, NAME=PF_FRIC_PLY, USER, PROPERTIES=7, DEPVAR=8\n"
              " 1000., 10., 0.2, 0.01, 0.005, 0., 0.\n");
    part_log p;
    memset(&p, 0, sizeof p);
    p.kt = 10.0;
    run_stack("parted.inp", text, 1, part_row, &p);
    const pf_form_energy *e = &p.last;
    print_message("parted under shear: tangential spring energy before parting %.6g N mm; "
                  "ALLWK %.6g, ALLFD %.6g, ALLIE %.6g, ALLKE %.4g, ETOTAL %.3g N mm\n",
                  p.stored, e->allwk, e->allfd, e->allie, e->allke, e->etotal);
    assert_true(p.closed_after == 0.0);          /* apart at the end */
    assert_true(p.stored > 0.05 * e->allwk);     /* what the balance missed: a lot */
    assert_true(fabs(e->etotal) < 1e-2 * p.stored);
}

/* ---- a user law against a tool, named from the case file ---- */

typedef struct {
    double f[3];
} tool_force;

static int last_force(void *ctx, const pf_form_run *r)
{
    double u[3];
    pf_form_run_tool(r, 0, u, ((tool_force *)ctx)->f);
    return 0;
}

/* fixtures/forming/press_plate.inp as it is, or with its Coulomb mu = 0.3
 * replaced by PF_FRIC (mu = 0.3, eta = tau0 = 0, KT = 10 MPa/mm) through
 * vfriction_: the holder's force at the end, in slip. */
static void press_plate(int user, double f[3])
{
    FILE *fp = fopen("fixtures/forming/press_plate.inp", "r");
    assert_non_null(fp);
    static char text[8192], out[8192];
    size_t n = fread(text, 1, sizeof text - 1, fp);
    fclose(fp);
    text[n] = '\0';
    const char *from = "*SURFACE INTERACTION, NAME=FRIC\n*FRICTION\n 0.3\n";
    char *at = strstr(text, from);
    assert_non_null(at);
    snprintf(out, sizeof out, "%.*s%s%s", (int)(at - text), text,
             user ? "*SURFACE INTERACTION, NAME=PF_FRIC_TOOL, USER, PROPERTIES=7, DEPVAR=8\n"
                    " 1000., 10., 0.3, 0., 0., 0., 0.\n" : from, at + strlen(from));
    char *pair = user ? strstr(out, "*CONTACT PAIR, INTERACTION=FRIC\n") : NULL;
    if (user) {     /* the pair names the law: PF_FRIC_TOOL */
        assert_non_null(pair);
        pair += strlen("*CONTACT PAIR, INTERACTION=");
        memmove(pair + strlen("PF_FRIC_TOOL"), pair + 4, strlen(pair + 4) + 1);
        memcpy(pair, "PF_FRIC_TOOL", strlen("PF_FRIC_TOOL"));
    }
    pf_form_case fc;
    pf_form_membrane mb;
    form_test_read("press_plate.inp", out, &fc);
    assert_int_equal(fc.tools[0].law.kind, user ? PF_FORM_LAW_USER : PF_FORM_LAW_COULOMB);
    if (user) {
        assert_int_equal(fc.tools[0].law.user.entry, PF_CENTRY_VFRICTION);
        assert_int_equal(fc.tools[0].law.user.nprops, 7);
        for (int k = 0; k < fc.ntools; k++)
            fc.tools[k].law.user.vfriction = vfriction_;
    }
    form_test_open(&fc, &mb, 64);
    tool_force t;
    pf_form_job job = form_test_job(&fc, &mb, NULL, last_force, &t);
    form_test_run(&job);
    memcpy(f, t.f, sizeof t.f);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
}

static void test_user_law_on_a_tool(void **state)
{
    (void)state;
    double c[3], u[3];
    press_plate(0, c);
    press_plate(1, u);
    print_message("holder force at the end, Coulomb (%.15g, %.15g) N, PF_FRIC through "
                  "vfriction_ (%.15g, %.15g) N\n", c[0], c[2], u[0], u[2]);
    /* In slip both are mu N of the same N: the law's stick stiffness only
     * changes the stick phase before. */
    assert_true(fabs(u[0] - c[0]) < 1e-9 * fabs(c[0]) && fabs(u[2] - c[2]) < 1e-9 * fabs(c[2]));
    assert_true(fabs(fabs(u[0]) - 0.3 * fabs(u[2])) < 1e-9 * fabs(u[0]));
}

/* ---- bad input ---- */

static const char *const REST =
    "*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n 1.5e-9\n*USER MATERIAL, CONSTANTS=2\n 1000., 0.\n"
    "*STEP\n*DYNAMIC, EXPLICIT\n , 0.001\n*BOUNDARY\n PLY1, ENCASTRE\n*END STEP\n";
static const char *const COULOMB = "*SURFACE INTERACTION, NAME=PF_FRIC_PLY\n*FRICTION\n 0.3\n";

/* The message of opening the plies of text (read and membranes succeed). */
static void open_error(const char *text, char *err, size_t errlen)
{
    pf_form_case fc;
    pf_form_membrane mb;
    pf_form_plies *pl = NULL;
    form_test_read("bad.inp", text, &fc);
    form_test_open(&fc, &mb, 64);
    assert_int_equal(pf_form_plies_open(&pl, &mb, fc.pairs, fc.npairs, err, errlen), -1);
    assert_null(pl);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
}

static void read_error(const char *text, char *err, size_t errlen)
{
    pf_form_case fc;
    assert_int_equal(pf_form_case_read_string(text, "bad.inp", &fc, err, errlen), -1);
}

static void expect(const char *err, const char *what)
{
    print_message("  %s\n", err);
    assert_non_null(strstr(err, what));
}

static void test_bad_stacks(void **state)
{
    (void)state;
    char text[4096], err[1024];
    /* the upper ply 0.2 mm above the lower: the offsets want 0.3 */
    stack_case(text, sizeof text, 30, 10, 10, 0.2, COULOMB, REST);
    open_error(text, err, sizeof err);
    expect(err, "bad.inp:15: the plies start interpenetrating: node 1001 of surface S2");
    expect(err, "overlap 0.1");
    /* exactly apart by the offsets: no error */
    stack_case(text, sizeof text, 30, 10, 10, 0.3, COULOMB, REST);
    pf_form_case fc;
    pf_form_membrane mb;
    pf_form_plies *pl = NULL;
    form_test_read("ok.inp", text, &fc);
    form_test_open(&fc, &mb, 64);
    assert_int_equal(pf_form_plies_open(&pl, &mb, fc.pairs, fc.npairs, err, sizeof err), 0);
    pf_form_plies_close(pl);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
    /* a ply below the lower one's SPOS face */
    stack_case(text, sizeof text, 30, 10, 10, -0.5, COULOMB, REST);
    open_error(text, err, sizeof err);
    expect(err, "the plies start interpenetrating: node 1001 of surface S2 is -0.5 from");
    /* the slave is an element set, not a surface */
    snprintf(text, sizeof text,
             "*BLANK, LENGTH=10, WIDTH=10, SIZE=10, NAME=PLY1\n"
             "*BLANK, LENGTH=10, WIDTH=10, SIZE=10, NAME=PLY2, Z=1, FIRST NODE=11, "
             "FIRST ELEMENT=11\n"
             "*MEMBRANE SECTION, ELSET=PLY1, MATERIAL=PF_ISO_PLY\n 0.3\n"
             "*MEMBRANE SECTION, ELSET=PLY2, MATERIAL=PF_ISO_PLY\n 0.3\n"
             "*SURFACE, TYPE=ELEMENT, NAME=S1\n PLY1\n%s"
             "*CONTACT PAIR, INTERACTION=PF_FRIC_PLY\n PLY2, S1\n%s", COULOMB, REST);
    read_error(text, err, sizeof err);
    expect(err, "bad.inp:13: no *SURFACE, NAME=PLY2 (the slave ply");
    /* two plies on the same nodes */
    snprintf(text, sizeof text,
             "*BLANK, LENGTH=10, WIDTH=10, SIZE=10, NAME=PLY1\n"
             "*ELEMENT, TYPE=M3D4R, ELSET=PLY2\n 7, 1, 2, 4, 3\n"
             "*MEMBRANE SECTION, ELSET=PLY1, MATERIAL=PF_ISO_PLY\n 0.3\n"
             "*MEMBRANE SECTION, ELSET=PLY2, MATERIAL=PF_ISO_PLY\n 0.3\n"
             "*SURFACE, TYPE=ELEMENT, NAME=S1\n PLY1\n*SURFACE, TYPE=ELEMENT, NAME=S2\n PLY2\n%s"
             "*CONTACT PAIR, INTERACTION=PF_FRIC_PLY\n S2, S1\n%s", COULOMB, REST);
    read_error(text, err, sizeof err);
    expect(err, "surfaces S2 and S1 share node 1: each ply of a stack is its own mesh");
    /* a face that is neither SPOS nor SNEG */
    stack_case(text, sizeof text, 30, 10, 10, 0.3, COULOMB, REST);
    char *f = strstr(text, "PLY1, SPOS");
    memcpy(f, "PLY1, SPOT", 10);
    read_error(text, err, sizeof err);
    expect(err, "a *SURFACE, TYPE=ELEMENT line is: element set[, SPOS | SNEG]");
    /* a node-based surface as a ply: named as such, not as a missing *ELSET */
    snprintf(text, sizeof text,
             "*BLANK, LENGTH=10, WIDTH=10, SIZE=10, NAME=PLY1\n"
             "*BLANK, LENGTH=10, WIDTH=10, SIZE=10, NAME=PLY2, Z=1, FIRST NODE=11, "
             "FIRST ELEMENT=11\n"
             "*MEMBRANE SECTION, ELSET=PLY1, MATERIAL=PF_ISO_PLY\n 0.3\n"
             "*MEMBRANE SECTION, ELSET=PLY2, MATERIAL=PF_ISO_PLY\n 0.3\n"
             "*NSET, NSET=TOP\n 11, 12, 13, 14\n"
             "*SURFACE, TYPE=ELEMENT, NAME=S1\n PLY1\n*SURFACE, TYPE=NODE, NAME=S2\n TOP\n%s"
             "*CONTACT PAIR, INTERACTION=PF_FRIC_PLY\n S2, S1\n%s", COULOMB, REST);
    read_error(text, err, sizeof err);
    expect(err, "bad.inp:11: surface S2 is TYPE=NODE: a ply of a stack's contact pair is a "
                "*SURFACE, TYPE=ELEMENT");
}

/* ---- a slave node over a convex kink of the master ---- */

/* Two plies of 20 x 20 mm, 10 mm elements, 0.2 mm apart, PF_FRIC (KN =
 * 1000 MPa/mm) between them, opened for positions given (no run). */
static pf_form_plies *given_plies(const char *name, pf_form_case *fc, pf_form_membrane *mb)
{
    char text[4096], err[1024];
    pf_form_plies *pl = NULL;
    stack_case(text, sizeof text, 20, 20, 10, 0.5,
               "*SURFACE INTERACTION, NAME=PF_FRIC_PLY, USER, PROPERTIES=7, DEPVAR=8\n"
               " 1000., 100., 0.2, 0.01, 0.005, 0., 0.\n", REST);
    form_test_read(name, text, fc);
    fc->pairs[0].law.user.vuinteraction = vuinteraction_;
    form_test_open(fc, mb, 64);
    int rc = pf_form_plies_open(&pl, mb, fc->pairs, fc->npairs, err, sizeof err);
    if (rc)
        print_error("%s\n", err);
    assert_int_equal(rc, 0);
    return pl;
}

#define KINK_A 0.1      /* the master's slope on either side of its ridge */
#define KINK_Z 0.29     /* the slave ply's height above the ridge (offset 0.3) */

/* The lower ply (20 x 20 mm, 10 mm elements) folded along its middle row
 * of nodes x = xc into a ridge z = -KINK_A |x - xc| (two flat facets a
 * side), the upper ply flat at KINK_Z, slid along x by s across the
 * ridge in steps of 1 um (PF_FRIC, KN = 1000 MPa/mm, positions given, no
 * run).  Over the ridge the slave's middle nodes lie in neither facet
 * (for |s| < KINK_Z sin(theta), theta = atan KINK_A), only in both
 * facets' extension zones; the overclosure is then the smaller of the
 * two facets' (the farther plane), continuous with each facet's own
 * where the node enters it: h = 0.3 - (KINK_Z + KINK_A |s|) / sqrt(1 +
 * KINK_A^2) > 0 for every s, so p = KN h.  Before, the nearer plane was
 * taken there: h jumped by 2 KINK_A |s| / sqrt(1 + KINK_A^2) (up to 5.7
 * um; p off by 5.6 MPa against 8.6-11.4) each time a node crossed the
 * zone's border, a penalty compressed from nothing: on the UD
 * hemisphere's plies over the die's edge, the energy gain of
 * docs/forming.md (UD stacks). */
static void test_over_a_kink(void **state)
{
    (void)state;
    char err[1024];
    pf_form_case fc;
    pf_form_membrane mb;
    pf_form_plies *pl = given_plies("kink.inp", &fc, &mb);
    const pf_form_mesh *m = mb.mesh;
    const int nn = m->nnode;
    double *x = calloc(3 * (size_t)nn, sizeof(double)), *v = calloc(3 * (size_t)nn, sizeof(double));
    double *mass = malloc((size_t)nn * sizeof(double)), *f = calloc(3 * (size_t)nn, sizeof(double));
    assert_true(x && v && mass && f);
    double xc = 0.0, worst = 0.0, pmax = 0.0;
    for (int k = 0; k < nn; k++)
        xc += m->X[3 * k] / nn, mass[k] = 1e-9;
    int nmid = 0;
    for (int i = -100; i <= 100; i++) {
        double s = 1e-3 * i;
        for (int k = 0; k < nn; k++) {
            const double *X = m->X + 3 * k;
            int up = m->node_id[k] >= 1001;
            x[3 * k] = X[0] + (up ? s : 0.0), x[3 * k + 1] = X[1];
            x[3 * k + 2] = up ? KINK_Z : -KINK_A * fabs(X[0] - xc);
        }
        assert_int_equal(pf_form_plies_apply(pl, x, v, mass, 1e-3, f, err, sizeof err), 0);
        double h = 0.3 - (KINK_Z + KINK_A * fabs(s)) / sqrt(1.0 + KINK_A * KINK_A);
        for (int j = 0; j < pf_form_plies_nslave(pl, 0); j++) {
            int k = pf_form_plies_slave_node(pl, 0, j);
            if (fabs(m->X[3 * k] - xc) > 1e-9)
                continue;   /* the others are far from the sunken master */
            double p = pf_form_plies_cpress(pl, 0, j);
            worst = fmax(worst, fabs(p - 1000.0 * h)), pmax = fmax(pmax, p), nmid += i == 0;
        }
    }
    print_message("over a kink: the middle slave nodes' pressure against 1000 h of the "
                  "farther plane: largest difference %.3g MPa (pressures up to %.4g MPa)\n",
                  worst, pmax);
    assert_int_equal(nmid, 3);
    assert_true(pmax > 1.0);
    assert_true(worst < 1e-9 * pmax);
    free(x), free(v), free(mass), free(f);
    pf_form_plies_close(pl);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
}

/* ---- a slave node round the master's rim ---- */

/* The pressure at the middle node of the upper ply's right column after
 * that column is put at (xr, zr) (x from the plies' right edge), the rest
 * of the upper ply at z = 0.5, the lower at 0; *k_edge its slave index. */
static double rim_step(pf_form_plies *pl, const pf_form_mesh *m, double *x, double xr, double zr,
                       int *k_edge)
{
    static double v[3 * 32], mass[32], f[3 * 32];
    char err[1024];
    double right = -INFINITY, mid = 0.0;
    assert_true(m->nnode <= 32);
    for (int k = 0; k < m->nnode; k++)
        right = fmax(right, m->X[3 * k]), mid += m->X[3 * k + 1] / m->nnode;
    for (int k = 0; k < m->nnode; k++) {
        const double *X = m->X + 3 * k;
        int up = m->node_id[k] >= 1001, edge = up && X[0] > right - 1e-9;
        mass[k] = 1e-9;
        x[3 * k] = edge ? right + xr : X[0], x[3 * k + 1] = X[1];
        x[3 * k + 2] = edge ? zr : up ? 0.5 : 0.0;
    }
    assert_int_equal(pf_form_plies_apply(pl, x, v, mass, 1e-3, f, err, sizeof err), 0);
    for (int j = 0; j < pf_form_plies_nslave(pl, 0); j++) {
        const double *X = m->X + 3 * pf_form_plies_slave_node(pl, 0, j);
        if (X[0] > right - 1e-9 && fabs(X[1] - mid) < 1e-9)
            *k_edge = j;
    }
    return pf_form_plies_cpress(pl, 0, *k_edge);
}

/* Two plies of one size (20 x 20 mm, 10 mm elements, PF_FRIC, KN = 1000
 * MPa/mm), positions given: the upper ply's right column moved 3 mm off
 * the lower's rim (beyond the extension zone's 1 mm: no facet), down to
 * z = 0.1, then back to 0.5 mm off the rim (in the extension zone)
 * 0.2 mm overclosed: it came round the rim, stress free (before: p = 200
 * MPa, a spring of 0.5 KN A h^2 from nothing); pushed 0.05 mm further, p
 * = KN 0.05; lifted to z = 0.35 (open) and lowered to 0.25 at the same
 * place, it touches through the face: p = KN 0.05. */
static void test_round_the_rim(void **state)
{
    (void)state;
    pf_form_case fc;
    pf_form_membrane mb;
    pf_form_plies *pl = given_plies("rim.inp", &fc, &mb);
    double x[3 * 32], p[6];
    int k = -1;
    p[0] = rim_step(pl, mb.mesh, x, 3.0, 0.5, &k);
    p[1] = rim_step(pl, mb.mesh, x, 3.0, 0.1, &k);
    p[2] = rim_step(pl, mb.mesh, x, 0.5, 0.1, &k);
    p[3] = rim_step(pl, mb.mesh, x, 0.5, 0.05, &k);
    p[4] = rim_step(pl, mb.mesh, x, 0.5, 0.35, &k);
    p[5] = rim_step(pl, mb.mesh, x, 0.5, 0.25, &k);
    print_message("round the rim: the edge node's pressure off the rim %g, %g; back over it "
                  "0.2 mm overclosed %g; 0.05 mm further %.15g; lifted %g; lowered 0.05 mm "
                  "into it %.15g MPa\n", p[0], p[1], p[2], p[3], p[4], p[5]);
    assert_true(k >= 0);
    assert_true(p[0] == 0.0 && p[1] == 0.0 && p[2] == 0.0 && p[4] == 0.0);
    assert_true(fabs(p[3] - 50.0) < 1e-9 && fabs(p[5] - 50.0) < 1e-9);
    pf_form_plies_close(pl);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
}

/* A mesh blown up: a corner of the master ply, then a node of the slave,
 * not at a finite position.  Refused naming the element / node, where the
 * boxes passed a NaN corner over (the facet then searched with NaN shapes,
 * its contact lost without a word) and an all-NaN box sent the facets' hash
 * into (long) NaN cell ranges, loops of about 2^64 cells, past a facet's
 * CELLS buckets. */
static void test_not_finite(void **state)
{
    (void)state;
    char err[1024];
    pf_form_case fc;
    pf_form_membrane mb;
    pf_form_plies *pl = given_plies("nan.inp", &fc, &mb);
    const pf_form_mesh *m = mb.mesh;
    double x[3 * 32], v[3 * 32] = {0}, mass[32], f[3 * 32] = {0};
    assert_true(m->nnode <= 32);
    int lower = -1, upper = -1;
    for (int k = 0; k < m->nnode; k++) {
        memcpy(x + 3 * k, m->X + 3 * k, 3 * sizeof(double)), mass[k] = 1e-9;
        if (m->node_id[k] >= 1001 && upper < 0)
            upper = k;
        if (m->node_id[k] < 1001 && lower < 0)
            lower = k;
    }
    assert_int_equal(pf_form_plies_apply(pl, x, v, mass, 1e-3, f, err, sizeof err), 0);
    x[3 * lower + 2] = NAN;
    assert_int_equal(pf_form_plies_apply(pl, x, v, mass, 1e-3, f, err, sizeof err), -1);
    print_message("a NaN corner of the master: %s\n", err);
    expect(err, "contact pair S2, S1: element 1 of S1 has a corner that is not finite or too far");
    x[3 * lower + 2] = m->X[3 * lower + 2];
    x[3 * upper] = INFINITY;
    assert_int_equal(pf_form_plies_apply(pl, x, v, mass, 1e-3, f, err, sizeof err), -1);
    print_message("an infinite slave node: %s\n", err);
    expect(err, "contact pair S2, S1: node 1001 of S2 is not at a finite position");
    pf_form_plies_close(pl);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sliding_against_contact_host),
        cmocka_unit_test(test_pressed_and_dragged),
        cmocka_unit_test(test_parted_under_shear),
        cmocka_unit_test(test_over_a_kink),
        cmocka_unit_test(test_round_the_rim),
        cmocka_unit_test(test_user_law_on_a_tool),
        cmocka_unit_test(test_bad_stacks),
        cmocka_unit_test(test_not_finite),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
