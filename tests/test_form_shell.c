/* The forming host's S4R shell (driver/hosts/form_shell.h), bending through
 * plyform's vugens_, against the section host and the cantilever rig:
 *   one element under a prescribed homogeneous curvature (linear nodal
 *     rotations, translations held) against driver/hosts/section_host.h
 *     through the same vugens_, for PF_BEND_ELASTIC and PF_BEND_VK
 *     (bending and twist together), every increment; the same after a
 *     picture-frame shear of the element (F != I, the frame weights and
 *     thickness of a sheared ply), also for PF_BEND_MAXWELL;
 *   a strip of shells overlaid on membranes, clamped, under its own weight
 *     (nodal loads, smooth-step ramp, held) against the cantilever rig's
 *     elastica (driver/rigs/cantilever.h) for PF_BEND_ELASTIC, on three
 *     meshes, with the observed order;
 *   a strip bent at constant rate by turning one end (the rotation-bending
 *     rig's kinematics, driver/rigs/rotation_bending.h) for PF_BEND_VK: the
 *     moment on the turned end against the rig's shaft moment;
 *   bad input, each a named error: the case's (sets, sections, shear
 *     stiffness, degenerate shells), a section with no bending stiffness in
 *     its packaging call or losing it mid-run (the element keeps its last
 *     accepted state), an orientation within 0.1 deg of the normal, a
 *     shell on a ply of a contact pair not as thick as its membrane. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "driver/cases/form_case.h"
#include "driver/hosts/form_shell_out.h"
#include "driver/hosts/section_host.h"
#include "driver/rigs/cantilever.h"
#include "driver/rigs/rotation_bending.h"
#include "tests/support/check.h"
#include "tests/support/form.h"

/* ---- a case: read, bind, open, run ---- */

typedef struct {
    pf_form_case fc;
    pf_form_membrane mb;
    pf_form_shell sh;
    pf_form_history_fn row;
    void *ctx;
} shell_job;

static void open_job(shell_job *j, const char *text)
{
    memset(j, 0, sizeof *j);
    form_test_read("shell.inp", text, &j->fc);
    form_test_open_shells(&j->fc, &j->mb, &j->sh, 64);
}

static void run_job(shell_job *j)
{
    pf_form_job job = form_test_job(&j->fc, &j->mb, NULL, j->row, j->ctx);
    job.step.sh = &j->sh;
    form_test_run(&job);
}

static void close_job(shell_job *j)
{
    pf_form_shell_close(&j->sh);
    pf_form_membrane_close(&j->mb);
    pf_form_case_free(&j->fc);
}

/* ---- one element, homogeneous curvature ---- */

#define NINC 100
#define HALF 5.0        /* the element spans [-5, 5]^2 mm */

static const double KAP[3] = {0.04, -0.015, 0.01};  /* k11, k22, k12 (tensor) at t = 1 */

typedef struct {
    double t[NINC + 1], m[NINC + 1][3];
    int n;
    const pf_form_shell *sh;
} moments;

static int keep_moments(void *ctx, const pf_form_run *r)
{
    moments *m = ctx;
    if (m->n <= NINC) {
        m->t[m->n] = pf_form_run_energy(r)->time;
        memcpy(m->m[m->n], m->sh->M, sizeof m->m[0]);
        m->n++;
    }
    return 0;
}

static int curv_input(void *ctx, int k, double t, pf_shost_input *in)
{
    (void)ctx, (void)k;
    for (int j = 0; j < 3; j++)
        in->k[j] = KAP[j] * t;
    return 0;
}

typedef struct {
    double m[NINC + 1][3];
} host_moments;

static int host_out(void *ctx, int inc, double time, int np, const pf_shost_point *pts)
{
    (void)time, (void)np;
    memcpy(((host_moments *)ctx)->m[inc], pts[0].M, sizeof pts[0].M);
    return 0;
}

/* The section host on the same section (props as the form case read them). */
static void section_host(const pf_form_shsec *s, host_moments *hm)
{
    pf_shost_config cfg = {
        .entry = PF_SENTRY_VUGENS, .vugens = vugens_, .section = s->name, .props = s->props,
        .nprops = s->nprops, .nstatev = s->nstatev, .thickness = s->thickness,
        .char_length = 1.0, .npoints = 1, .nblock = 1, .step_time = 1.0,
        .nincrements = NINC, .input = curv_input,
    };
    char err[512];
    int rc = pf_shost_run(&cfg, host_out, hm, err, sizeof err);
    PF_ASSERT_OK(rc, err);
}

/* One M3D4R and one S4R on the same four nodes (10 x 10 mm, PF_ISO
 * membrane), their sections; formats the shell's element set (twice) and
 * the rest of its *SHELL GENERAL SECTION line and data. */
#define ONE_ELEMENT_HEAD                                                                    \
    "*NODE\n 1, -5., -5.\n 2, 5., -5.\n 3, 5., 5.\n 4, -5., 5.\n"                           \
    "*NSET, NSET=ALL\n 1, 2, 3, 4\n"                                                         \
    "*ELEMENT, TYPE=M3D4R, ELSET=PLY\n 1, 1, 2, 3, 4\n"                                      \
    "*ELEMENT, TYPE=S4R, ELSET=%s\n 2, 1, 2, 3, 4\n"                                         \
    "*MEMBRANE SECTION, ELSET=PLY, MATERIAL=PF_ISO_PLY\n 0.2\n"                              \
    "*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n 1.\n"                                           \
    "*USER MATERIAL, CONSTANTS=2\n 1000., 0.\n"                                              \
    "*SHELL GENERAL SECTION, ELSET=%s, USER, %s"

/* theta = (-k22 y - k12 x, k11 x + k12 y, 0) at t = 1: the curvature KAP. */
static void one_element_case(char *buf, size_t n, const char *elset, const char *section)
{
    static const double xy[4][2] = {{-HALF, -HALF}, {HALF, -HALF}, {HALF, HALF}, {-HALF, HALF}};
    int o = snprintf(buf, n,
                     ONE_ELEMENT_HEAD
                     "*STEP\n*DYNAMIC, EXPLICIT, DIRECT USER CONTROL\n 0.01, 1.\n"
                     "*BOUNDARY\n ALL, 1, 3\n",
                     elset, elset, section);
    for (int a = 0; a < 4; a++) {
        double x = xy[a][0], y = xy[a][1];
        double th[3] = {-KAP[1] * y - KAP[2] * x, KAP[0] * x + KAP[2] * y, 0.0};
        for (int d = 0; d < 3; d++)
            o += snprintf(buf + o, n - (size_t)o, " %d, %d, %d, %.17g\n", a + 1, d + 4, d + 4,
                          th[d]);
    }
    snprintf(buf + o, n - (size_t)o, "*OUTPUT, HISTORY, NUMBER INTERVAL=%d\n*END STEP\n", NINC);
}

/* The curvature the outputs report (driver/hosts/form_shell_out.h) after
 * the ramp to KAP over 1 s: K = KAP, its magnitude the largest principal
 * |k| = |m| + sqrt(d^2 + k12^2) (m, d the mean and half difference of k11,
 * k22), the rate that over 1 s, and the ply's means the element's. */
static void check_curvature(const pf_form_shell *sh)
{
    double m = 0.5 * (KAP[0] + KAP[1]), d = 0.5 * (KAP[0] - KAP[1]);
    double mag = fabs(m) + sqrt(d * d + KAP[2] * KAP[2]), k, r;
    pf_form_shell_curvature(sh, 0, &k, &r);
    pf_form_ply_curvature c;
    pf_form_shell_ply(sh, 0, &c);
    print_message("  curvature %.15g, rate %.15g 1/(mm s) (closed form %.15g), ply mean %.15g, "
                  "wrinkle %g\n", k, r, mag, c.kappa, c.wrinkle);
    for (int j = 0; j < 3; j++)
        assert_true(fabs(sh->K[j] - KAP[j]) < 1e-14);
    assert_true(fabs(k - mag) < 1e-14 && fabs(r - mag) < 1e-12);
    assert_true(c.kappa == k && c.rate == r && c.kappa_max == k && c.wrinkle == 0.0);
}

static double one_element(const char *elset, const char *section)
{
    char text[4096];
    one_element_case(text, sizeof text, elset, section);
    shell_job j;
    moments m = {.n = 0};
    open_job(&j, text);
    m.sh = &j.sh;
    j.row = keep_moments, j.ctx = &m;
    run_job(&j);
    host_moments hm;
    section_host(&j.fc.shell.secs[0], &hm);
    assert_int_equal(m.n, NINC + 1);
    double worst = 0.0, scale = 0.0;
    for (int i = 1; i <= NINC; i++) {
        assert_true(fabs(m.t[i] - 0.01 * i) < 1e-12);
        for (int c = 0; c < 3; c++) {
            worst = fmax(worst, fabs(m.m[i][c] - hm.m[i][c]));
            scale = fmax(scale, fabs(hm.m[i][c]));
        }
    }
    print_message("%s: max |M - M_section host| = %.3g of %.6g N mm/mm (M11 %.9g at t = 1)\n",
                  elset, worst, scale, m.m[NINC][0]);
    check_curvature(&j.sh);
    close_job(&j);
    return worst / scale;
}

static void test_one_element_elastic(void **state)
{
    (void)state;
    double e = one_element("PF_BEND_ELASTIC", "PROPERTIES=8, VARIABLES=3\n 0.2\n"
                           " 0.2, 1., 0., 90., 1., 1., 0., 125.\n");
    assert_true(e < 1e-13);
}

static void test_one_element_vk(void **state)
{
    (void)state;
    double e = one_element("PF_BEND_VK_10", "PROPERTIES=12, VARIABLES=7\n 0.2\n"
                           " 0.2, 1., 0., 90., 1., 1., 0., 125.\n 250., 0., 0., 1.\n");
    assert_true(e < 1e-13);
}

/* ---- one element sheared, then bent ---- */

#define TS 0.5              /* picture-frame shear to GMAX over [0, TS], then held */
#define GMAX 0.6            /* rad */
#define NSH 50              /* shear table points (one per increment) */

static void frame_F(double g, double F[4])
{
    double c = cos(0.5 * g), s = sin(0.5 * g);
    F[0] = c, F[1] = s, F[2] = s, F[3] = c;
}

/* F(t): the picture frame at the table times, linear between them (what the
 * nodes' tabulated displacements give). */
static void sheared_F(double t, double F[4])
{
    double u = fmin(t, TS) / TS * NSH;
    int i = (int)floor(u);
    if (i >= NSH)
        i = NSH - 1;
    double F0[4], F1[4], f = u - i;
    frame_F(GMAX * i / NSH, F0);
    frame_F(GMAX * (i + 1) / NSH, F1);
    for (int j = 0; j < 4; j++)
        F[j] = F0[j] + f * (F1[j] - F0[j]);
}

static double bend_ramp(double t)
{
    return t > TS ? (t - TS) / (1.0 - TS) : 0.0;
}

static int sheared_input(void *ctx, int k, double t, pf_shost_input *in)
{
    (void)ctx, (void)k;
    for (int j = 0; j < 3; j++)
        in->k[j] = KAP[j] * bend_ramp(t);
    sheared_F(t, in->F);
    return 0;
}

/* The nodes on x = F(t) X (an amplitude per node and direction), then the
 * rotations of the curvature KAP in the sheared element's coordinates. */
static void sheared_case(char *buf, size_t n, const char *elset, const char *section)
{
    static const double X[4][2] = {{-HALF, -HALF}, {HALF, -HALF}, {HALF, HALF}, {-HALF, HALF}};
    int o = snprintf(buf, n,
                     ONE_ELEMENT_HEAD
                     "*AMPLITUDE, NAME=BEND\n 0., 0., %g, 0., 1., 1.\n", elset, elset, section, TS);
    for (int a = 0; a < 4; a++)
        for (int d = 0; d < 2; d++) {
            o += snprintf(buf + o, n - (size_t)o, "*AMPLITUDE, NAME=U%d%d\n", a, d);
            for (int i = 0; i <= NSH; i++) {
                double F[4];
                frame_F(GMAX * i / NSH, F);
                double u = F[2 * d] * X[a][0] + F[2 * d + 1] * X[a][1] - X[a][d];
                o += snprintf(buf + o, n - (size_t)o, " %.17g, %.17g\n", TS * i / NSH, u);
            }
        }
    o += snprintf(buf + o, n - (size_t)o,
                  "*STEP\n*DYNAMIC, EXPLICIT, DIRECT USER CONTROL\n 0.01, 1.\n"
                  "*BOUNDARY\n ALL, 3, 3\n");
    double F[4];
    frame_F(GMAX, F);
    for (int a = 0; a < 4; a++) {
        double x = F[0] * X[a][0] + F[1] * X[a][1], y = F[2] * X[a][0] + F[3] * X[a][1];
        double th[3] = {-KAP[1] * y - KAP[2] * x, KAP[0] * x + KAP[2] * y, 0.0};
        for (int d = 0; d < 2; d++)
            o += snprintf(buf + o, n - (size_t)o, "*BOUNDARY, AMPLITUDE=U%d%d\n %d, %d, %d, 1.\n",
                          a, d, a + 1, d + 1, d + 1);
        o += snprintf(buf + o, n - (size_t)o, "*BOUNDARY, AMPLITUDE=BEND\n");
        for (int d = 0; d < 3; d++)
            o += snprintf(buf + o, n - (size_t)o, " %d, %d, %d, %.17g\n", a + 1, d + 4, d + 4,
                          th[d]);
    }
    snprintf(buf + o, n - (size_t)o, "*OUTPUT, HISTORY, NUMBER INTERVAL=%d\n*END STEP\n", NINC);
}

static double one_sheared(const char *elset, const char *section)
{
    size_t n = 40000;
    char *text = malloc(n);
    assert_non_null(text);
    sheared_case(text, n, elset, section);
    shell_job j;
    moments m = {.n = 0};
    open_job(&j, text);
    free(text);
    m.sh = &j.sh;
    j.row = keep_moments, j.ctx = &m;
    run_job(&j);
    const pf_form_shsec *s = &j.fc.shell.secs[0];
    pf_shost_config cfg = {
        .entry = PF_SENTRY_VUGENS, .vugens = vugens_, .section = s->name, .props = s->props,
        .nprops = s->nprops, .nstatev = s->nstatev, .thickness = s->thickness,
        .char_length = 1.0, .npoints = 1, .nblock = 1, .step_time = 1.0,
        .nincrements = NINC, .input = sheared_input,
    };
    host_moments hm;
    char err[512];
    int rc = pf_shost_run(&cfg, host_out, &hm, err, sizeof err);
    PF_ASSERT_OK(rc, err);
    assert_int_equal(m.n, NINC + 1);
    double worst = 0.0, scale = 0.0;
    for (int i = 1; i <= NINC; i++)
        for (int c = 0; c < 3; c++) {
            worst = fmax(worst, fabs(m.m[i][c] - hm.m[i][c]));
            scale = fmax(scale, fabs(hm.m[i][c]));
        }
    print_message("%s sheared %.2f rad, then bent: max |M - M_section host| = %.3g of %.6g "
                  "N mm/mm (M11 %.9g at t = 1, thickness stretch %.9g)\n", elset, GMAX, worst,
                  scale, m.m[NINC][0], j.sh.f33[0]);
    close_job(&j);
    return worst / scale;
}

static void test_one_element_sheared(void **state)
{
    (void)state;
    assert_true(one_sheared("PF_BEND_ELASTIC", "PROPERTIES=8, VARIABLES=3\n 0.2\n"
                            " 0.2, 1., 0., 90., 1., 1., 0., 125.\n") < 1e-13);
    assert_true(one_sheared("PF_BEND_VK_10", "PROPERTIES=12, VARIABLES=7\n 0.2\n"
                            " 0.2, 1., 0., 90., 1., 1., 0., 125.\n 250., 0., 0., 1.\n") < 1e-13);
    assert_true(one_sheared("PF_BEND_MAXWELL_TAPE", "PROPERTIES=17, VARIABLES=11\n 0.2\n"
                            " 0.2, 1., 0., 90., 1., 1., 0., 50.\n"
                            " 2., 500., 1000., 0., 0., 500., 100., 0.,\n 0.\n") < 1e-13);
}

/* ---- the curvature oscillation (the wrinkle measure) ---- */

#define NS 6                /* elements of 10 x 10 mm along x */
#define KU 0.004            /* 1/mm: ply A bent uniformly */
#define TH0 0.01            /* rad: ply B's nodal rotations alternate +-TH0 along x */

/* Two strips of NS M3D4R + S4R, nodes from first, at y0; their S4R set
 * elset; the rotations about y (dof 5) of each node column i at t = 1:
 * KU x_i (strip A) or TH0 (-1)^i (strip B); translations and the other
 * rotations held. */
static int strip_ply(char *buf, size_t n, int first, double y0, const char *elset, int zigzag)
{
    int o = snprintf(buf, n, "*NODE, NSET=ALL\n");
    for (int j = 0; j < 2; j++)
        for (int i = 0; i <= NS; i++)
            o += snprintf(buf + o, n - (size_t)o, " %d, %d., %g\n", first + j * (NS + 1) + i,
                          10 * i, y0 + 10 * j);
    const char *types[2][2] = {{"M3D4R", "PLY"}, {"S4R", elset}};
    for (int t = 0; t < 2; t++) {
        o += snprintf(buf + o, n - (size_t)o, "*ELEMENT, TYPE=%s, ELSET=%s\n", types[t][0],
                      types[t][1]);
        for (int i = 0; i < NS; i++) {
            int a = first + i;
            o += snprintf(buf + o, n - (size_t)o, " %d, %d, %d, %d, %d\n",
                          first + 1000 * t + i, a, a + 1, a + NS + 2, a + NS + 1);
        }
    }
    o += snprintf(buf + o, n - (size_t)o, "*SHELL GENERAL SECTION, ELSET=%s, USER, "
                  "PROPERTIES=8, VARIABLES=3\n 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 125.\n"
                  "*BOUNDARY\n", elset);
    for (int j = 0; j < 2; j++)
        for (int i = 0; i <= NS; i++) {
            int k = first + j * (NS + 1) + i;
            double th = zigzag ? (i % 2 ? -TH0 : TH0) : KU * 10 * i;
            o += snprintf(buf + o, n - (size_t)o, " %d, 4, 4\n %d, 6, 6\n %d, 5, 5, %.17g\n", k,
                          k, k, th);
        }
    return o;
}

static void test_curvature_oscillation(void **state)
{
    (void)state;
    size_t n = 20000;
    char *text = malloc(n);
    assert_non_null(text);
    int o = snprintf(text, n, "*MEMBRANE SECTION, ELSET=PLY, MATERIAL=PF_ISO_PLY\n 0.2\n"
                     "*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n 1.\n"
                     "*USER MATERIAL, CONSTANTS=2\n 1000., 0.\n"
                     "*STEP\n*DYNAMIC, EXPLICIT, DIRECT USER CONTROL\n 0.01, 1.\n"
                     "*BOUNDARY\n ALL, 1, 3\n");
    o += strip_ply(text + o, n - (size_t)o, 1, 0.0, "PF_BEND_ELASTIC_A", 0);
    o += strip_ply(text + o, n - (size_t)o, 101, 30.0, "PF_BEND_ELASTIC_B", 1);
    snprintf(text + o, n - (size_t)o, "*OUTPUT, HISTORY, NUMBER INTERVAL=1\n*END STEP\n");
    shell_job j;
    open_job(&j, text);
    free(text);
    run_job(&j);
    pf_form_ply_curvature a, b;
    pf_form_shell_ply(&j.sh, 0, &a);
    pf_form_shell_ply(&j.sh, 1, &b);
    print_message("uniform bending: curvature %.15g (KU %g), wrinkle %.3g; alternating "
                  "rotations: curvature %.15g, wrinkle %.15g (closed form 2 TH0 / h = %g)\n",
                  a.kappa, KU, a.wrinkle, b.kappa, b.wrinkle, 2 * TH0 / 10);
    assert_true(fabs(a.kappa - KU) < 1e-14 && fabs(a.kappa_max - KU) < 1e-14);
    assert_true(a.wrinkle < 1e-15);
    assert_true(fabs(b.kappa - 2 * TH0 / 10) < 1e-14 && fabs(b.wrinkle - 2 * TH0 / 10) < 1e-14);
    for (int e = 0; e < j.sh.nel; e++)
        if (j.sh.def->sec[e] == 1)
            assert_true(fabs(fabs(pf_form_shell_oscillation(&j.sh, e)) - 2 * TH0 / 10) < 1e-14);
    close_job(&j);
}

/* ---- a cantilever strip under its own weight ---- */

#define LEN 300.0           /* overhang, mm */
#define WID 25.0            /* width, mm */
#define QW (1600e-12 * 9810.0)  /* 1600 g/m^2 under 9810 mm/s^2: N/mm^2 */
#define EB 1430.4           /* PF_BEND_ELASTIC's E (t = 1 mm): B = 119.2 N mm */
#define TRAMP 8.0           /* smooth-step ramp of the load, s (some 13 bending periods) */
#define THOLD 2.4           /* then held, s (about 4 periods) */
#define MAXROW 12000

typedef struct {
    int ne, nrow;
    double t[MAXROW], w[MAXROW], x;     /* the tip's deflection over the hold */
} strip_tip;

static int tip_row(void *ctx, const pf_form_run *r)
{
    strip_tip *s = ctx;
    double t = pf_form_run_energy(r)->time;
    if (t < TRAMP || s->nrow == MAXROW)
        return 0;
    const double *x = pf_form_run_x(r);
    int a = s->ne, b = 2 * s->ne + 1;       /* the two tip nodes */
    s->t[s->nrow] = t, s->w[s->nrow++] = -0.5 * (x[3 * a + 2] + x[3 * b + 2]);
    s->x = 0.5 * (x[3 * a] + x[3 * b]);
    return 0;
}

/* The undamped strip oscillates about its equilibrium after the ramp: the
 * static deflection is c0 of the least-squares fit w = c0 + c1 cos(om t) +
 * c2 sin(om t) over the hold, om the best of a scan (1 to 30 rad/s); *amp
 * the oscillation's amplitude, *rms the fit's residual. */
static double static_part(const strip_tip *s, double *amp, double *rms)
{
    double best = INFINITY, c0 = 0.0;
    for (double om = 1.0; om <= 30.0; om += 0.005) {
        double A[9] = {0}, y[3] = {0}, c[3];
        for (int i = 0; i < s->nrow; i++) {
            double f[3] = {1.0, cos(om * s->t[i]), sin(om * s->t[i])};
            for (int p = 0; p < 3; p++) {
                y[p] += f[p] * s->w[i];
                for (int q = 0; q < 3; q++)
                    A[3 * p + q] += f[p] * f[q];
            }
        }
        /* Cramer's rule on the 3 x 3 normal equations */
        double d = A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) +
                   A[2] * (A[3] * A[7] - A[4] * A[6]);
        for (int k = 0; k < 3; k++) {
            double M[9];
            memcpy(M, A, sizeof M);
            for (int p = 0; p < 3; p++)
                M[3 * p + k] = y[p];
            c[k] = (M[0] * (M[4] * M[8] - M[5] * M[7]) - M[1] * (M[3] * M[8] - M[5] * M[6]) +
                    M[2] * (M[3] * M[7] - M[4] * M[6])) / d;
        }
        double r2 = 0.0;
        for (int i = 0; i < s->nrow; i++) {
            double e = s->w[i] - c[0] - c[1] * cos(om * s->t[i]) - c[2] * sin(om * s->t[i]);
            r2 += e * e;
        }
        if (r2 < best)
            best = r2, c0 = c[0], *amp = hypot(c[1], c[2]);
    }
    *rms = sqrt(best / s->nrow);
    return c0;
}

/* A strip of ne x 1 M3D4R (element set PLY) and S4R (element set elset)
 * on the same nodes, length len, width wid, centred on y = 0, written into
 * a new buffer of n bytes; *used: the characters written. */
static char *strip_mesh(size_t n, int ne, double len, double wid, const char *elset, int *used)
{
    char *b = malloc(n);
    assert_non_null(b);
    double h = len / ne;
    int o = snprintf(b, n, "*NODE\n");
    for (int j = 0; j < 2; j++)
        for (int i = 0; i <= ne; i++)
            o += snprintf(b + o, n - (size_t)o, " %d, %.17g, %.17g, 0.\n", 1 + i + j * (ne + 1),
                          i * h, j * wid - 0.5 * wid);
    o += snprintf(b + o, n - (size_t)o, "*ELEMENT, TYPE=M3D4R, ELSET=PLY\n");
    for (int i = 0; i < ne; i++)
        o += snprintf(b + o, n - (size_t)o, " %d, %d, %d, %d, %d\n", i + 1, i + 1, i + 2,
                      i + ne + 3, i + ne + 2);
    o += snprintf(b + o, n - (size_t)o, "*ELEMENT, TYPE=S4R, ELSET=%s\n", elset);
    for (int i = 0; i < ne; i++)
        o += snprintf(b + o, n - (size_t)o, " %d, %d, %d, %d, %d\n", 100001 + i, i + 1, i + 2,
                      i + ne + 3, i + ne + 2);
    *used = o;
    return b;
}

/* ne x 1 M3D4R (PF_ISO, E t = 50 N/mm: the strip stretches by < 1e-4) and
 * S4R (PF_BEND_ELASTIC, K = 100 N/mm: shear adds D / (K L^2) = 1.3e-5 of
 * the deflection) on the same nodes; x = 0 clamped (ENCASTRE: 1..6), the
 * weight q per unit area as nodal -z loads, ramped (quintic smooth step,
 * tabulated) and held. */
static char *strip_case(int ne)
{
    size_t n = 60000 + (size_t)ne * 400;
    double h = LEN / ne;
    int o;
    char *b = strip_mesh(n, ne, LEN, WID, "PF_BEND_ELASTIC_NCF", &o);
    o += snprintf(b + o, n - (size_t)o,
                  "*NSET, NSET=CLAMP\n 1, %d\n*NSET, NSET=TIP\n %d, %d\n"
                  "*NSET, NSET=MID, GENERATE\n 2, %d, 1\n*NSET, NSET=MID, GENERATE\n"
                  " %d, %d, 1\n",
                  ne + 2, ne + 1, 2 * ne + 2, ne, ne + 3, 2 * ne + 1);
    o += snprintf(b + o, n - (size_t)o,
                  "*MEMBRANE SECTION, ELSET=PLY, MATERIAL=PF_ISO_PLY\n 1.\n"
                  "*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n 1.6e-9\n"
                  "*USER MATERIAL, CONSTANTS=2\n 50., 0.\n"
                  "*SHELL GENERAL SECTION, ELSET=PF_BEND_ELASTIC_NCF, USER, PROPERTIES=8, "
                  "VARIABLES=3\n 1.\n 1., 1., 0., 90., 1., 1., 0., %.17g\n"
                  "*TRANSVERSE SHEAR STIFFNESS\n 100., 100.\n"
                  "*AMPLITUDE, NAME=SMOOTH\n",
                  EB);
    for (int k = 0; k <= 200; k++) {
        double u = k / 200.0;
        o += snprintf(b + o, n - (size_t)o, " %.17g, %.17g\n", u * TRAMP,
                      u * u * u * (10.0 - 15.0 * u + 6.0 * u * u));
    }
    double f = -QW * h * WID / 2.0;
    o += snprintf(b + o, n - (size_t)o,
                  "*STEP\n*DYNAMIC, EXPLICIT\n , %.17g\n*BOUNDARY\n CLAMP, ENCASTRE\n"
                  "*CLOAD, AMPLITUDE=SMOOTH\n MID, 3, %.17g\n TIP, 3, %.17g\n"
                  "*OUTPUT, HISTORY, NUMBER INTERVAL=%d\n*END STEP\n",
                  TRAMP + THOLD, f, 0.5 * f, 10400);
    return b;
}

static double strip_tip_w(int ne, double *xtip, double *amp, double *rms)
{
    char *text = strip_case(ne);
    shell_job j;
    strip_tip *tp = calloc(1, sizeof *tp);
    assert_non_null(tp);
    tp->ne = ne;
    open_job(&j, text);
    free(text);
    j.row = tip_row, j.ctx = tp;
    run_job(&j);
    close_job(&j);
    assert_true(tp->nrow > 1000);
    *xtip = tp->x;
    double w = static_part(tp, amp, rms);
    free(tp);
    return w;
}

static double rig_tip_w(int nseg, double *xtip)
{
    static const double p[8] = {1, 1, 0, 90, 1, 1, 0, EB};
    pf_cantilever_setup s = {.length = LEN, .width = WID, .q = QW, .g = 9810.0, .time = 1.0,
                             .tol = 1e-12, .nseg = nseg, .steps = 10, .maxit = 30};
    return form_test_rig_tip("PF_BEND_ELASTIC_NCF", 1.0, p, 8, 3, &s, xtip);
}

static void test_cantilever_strip(void **state)
{
    (void)state;
    double xr, xr2, wr = rig_tip_w(400, &xr), wr2 = rig_tip_w(200, &xr2);
    print_message("rig: w_tip %.9g (400 segments), %.9g (200), x_tip %.9g mm\n", wr, wr2, xr);
    static const int ne[3] = {2, 4, 8};
    double w[3], x[3], amp[3], rms[3];
    for (int k = 0; k < 3; k++) {
        w[k] = strip_tip_w(ne[k], &x[k], &amp[k], &rms[k]);
        print_message("%2d shells: w_tip %.9g mm (rig %+.3e relative), x_tip %.9g; left "
                      "oscillating +-%.2e mm (fit residual %.1e)\n", ne[k], w[k],
                      w[k] / wr - 1.0, x[k], amp[k], rms[k]);
    }
    double p = log2((w[1] - w[0]) / (w[2] - w[1]));
    double winf = w[2] + (w[2] - w[1]) / (pow(2.0, p) - 1.0);
    print_message("observed order of w_tip: %.3f; extrapolated %.9g mm (rig %+.2e)\n", p, winf,
                  winf / wr - 1.0);
    /* Converging monotonically from above at about second order, to the
     * rig's elastica within 4e-4 on 8 elements; the oscillation left after
     * the ramp is far below the differences between the meshes. */
    assert_true(w[0] > w[1] && w[1] > w[2] && w[2] > wr);
    assert_true(p > 1.8 && p < 3.0);
    assert_true(w[2] / wr - 1.0 < 4e-4);
    for (int k = 0; k < 3; k++)
        assert_true(rms[k] < 1e-3 * (w[1] - w[2]));
}

/* ---- a strip bent at constant rate (rotation bending) ---- */

#define RB_L 20.0           /* bending length, mm */
#define RB_W 25.0
#define RB_RATE (10.0 * 2.0 * M_PI / 60.0)  /* 10 rpm */
#define RB_PHI 0.5          /* final rotation, rad */
#define RB_ROWS 10

typedef struct {
    int ne, n;
    double t[RB_ROWS + 1], m[RB_ROWS + 1];
    const pf_form_shell *sh;
} shaft;

/* The moment about y the turned end (x = L, nodes ne + 1 and 2 ne + 2) takes. */
static int shaft_row(void *ctx, const pf_form_run *r)
{
    shaft *s = ctx;
    if (s->n <= RB_ROWS) {
        int a = s->ne, b = 2 * s->ne + 1;
        s->t[s->n] = pf_form_run_energy(r)->time;
        s->m[s->n++] = s->sh->react[3 * a + 1] + s->sh->react[3 * b + 1];
    }
    return 0;
}

/* ne x 1 shells (PF_BEND_VK, Doerr et al. 2017 Table 1 at 10 rpm) on
 * membranes (PF_ISO, E t = 25 N/mm), x = 0 clamped, x = L turned about y
 * at the rig's speed, free to move. */
static char *rotbend_case(int ne)
{
    size_t n = 20000 + (size_t)ne * 200;
    int o;
    char *b = strip_mesh(n, ne, RB_L, RB_W, "PF_BEND_VK_T1", &o);
    snprintf(b + o, n - (size_t)o,
             "*NSET, NSET=CLAMP\n 1, %d\n*NSET, NSET=END\n %d, %d\n"
             "*MEMBRANE SECTION, ELSET=PLY, MATERIAL=PF_ISO_PLY\n 0.2\n"
             "*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n 1.5e-9\n"
             "*USER MATERIAL, CONSTANTS=2\n 125., 0.\n"
             "*SHELL GENERAL SECTION, ELSET=PF_BEND_VK_T1, USER, PROPERTIES=12, VARIABLES=7\n"
             " 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 125.\n 250., 0., 0., 1.\n"
             "*STEP\n*DYNAMIC, EXPLICIT\n , %.17g\n*BOUNDARY\n CLAMP, ENCASTRE\n"
             "*BOUNDARY, TYPE=VELOCITY\n END, 5, 5, %.17g\n"
             "*OUTPUT, HISTORY, NUMBER INTERVAL=%d\n*END STEP\n",
             ne + 2, ne + 1, 2 * ne + 2, RB_PHI / RB_RATE, RB_RATE, RB_ROWS);
    return b;
}

static void test_rotation_bending_vk(void **state)
{
    (void)state;
    pf_entries e;
    pf_entries_builtin(&e);
    pf_section_case sec = {0};
    snprintf(sec.elset, sizeof sec.elset, "PF_BEND_VK_T1");
    sec.thickness = 0.2, sec.nprops = 12, sec.nstatev = 7;
    double p[12] = {0.2, 1, 0, 90, 1, 1, 0, 125, 250, 0, 0, 1};
    sec.props = p;
    pf_rotbend_setup rs = {.rpm = 10.0, .length = RB_L, .width = RB_W, .phi_max = RB_PHI,
                           .n = 500, .every = 500 / RB_ROWS, .entry = PF_SENTRY_VUGENS};
    pf_rig_table tab;
    char err[512];
    int rc = pf_rotbend_run(&sec, &e, &rs, &tab, err, sizeof err);
    PF_ASSERT_OK(rc, err);
    assert_int_equal(tab.nrows, RB_ROWS + 1);
    static const int ne[2] = {4, 8};
    for (int k = 0; k < 2; k++) {
        char *text = rotbend_case(ne[k]);
        shell_job j;
        shaft sf = {.ne = ne[k]};
        open_job(&j, text);
        free(text);
        sf.sh = &j.sh;
        j.row = shaft_row, j.ctx = &sf;
        run_job(&j);
        close_job(&j);
        assert_int_equal(sf.n, RB_ROWS + 1);
        double worst = 0.0;
        for (int i = 2; i <= RB_ROWS; i++) {
            /* rows: time, phi, k, M, SM1; M affine in t at a constant rate, so the
             * rig's rows i-1, i give it at the shell's output time (at most one
             * increment after the row's) */
            const double *r0 = tab.v + (size_t)(i - 1) * tab.ncols, *r1 = r0 + tab.ncols;
            assert_true(sf.t[i] >= r1[0] - 1e-12 && sf.t[i] - r1[0] < 1e-4);
            double mr = r1[3] + (r1[3] - r0[3]) * (sf.t[i] - r1[0]) / (r1[0] - r0[0]);
            worst = fmax(worst, fabs(sf.m[i] / mr - 1.0));
        }
        double mend = tab.v[(size_t)RB_ROWS * tab.ncols + 3], dend = sf.m[RB_ROWS] / mend - 1.0;
        print_message("%d shells, VK at 10 rpm: shaft moment %.9g N mm at phi = %.3g (rig "
                      "%.9g, %+.2e); worst relative difference from t = %.3g s on: %.2e\n",
                      ne[k], sf.m[RB_ROWS], RB_PHI, mend, dend, sf.t[2], worst);
        /* the start-up transient of the step in speed (the rig has no inertia)
         * and the mesh: measured 2.85e-3 / 2.04e-3 from 0.1 s on; the end row
         * +9.6e-6 / +1.1e-5 (with the rotary inertia that carried the
         * section's dashpot before it was made implicit, form_shell.h, the
         * heavy rotations rang: 6.7e-3 / 3.0e-3 and +1.9e-4 / +1.6e-4);
         * tests/test_form_rotbend.c starts smoothly */
        assert_true(worst < (k == 0 ? 3e-3 : 2.2e-3));
        assert_true(fabs(dend) < 1e-4);
    }
    pf_rig_table_free(&tab);
}

/* ---- bad input: named errors ---- */

/* plyform's vugens_, broken by section name as a user routine dispatches:
 * PF_BEND_ELASTIC_S gives the solver no tangent (ddndde thrown away);
 * PF_BEND_ELASTIC_LOST softens past zero from increment 5 on (dM22/dk22
 * negated), a tangent the stable increment cannot be built on;
 * PF_BEND_ELASTIC_NAN answers a NaN in an off-diagonal membrane entry of the
 * last slot's ddndde from increment 3 on (an entry no bound reads). */
static void vugens_faulty(const int *nblock, const int *ndir, const int *nshr,
                              const int *nstatev, const int *nfieldv, const int *jElem,
                              const int *kIntPt, const int *kIncr, const pf_real *stepTime,
                              const pf_real *totalTime, const pf_real *dt, const char *name,
                              const pf_real *coordMp, pf_real *strainInc, const pf_real *curvInc,
                              const pf_real *tempOld, const pf_real *fieldOld,
                              const pf_real *defgradOld, const pf_real *direct, const int *nprops,
                              const pf_real *props, const pf_real *thickness,
                              const pf_real *tempNew, const pf_real *fieldNew,
                              const pf_real *defgradNew, const pf_real *forceOld,
                              const pf_real *momentOld, const pf_real *stateOld,
                              const pf_real *enerInternOld, const pf_real *enerInelasOld,
                              pf_real *forceNew, pf_real *momentNew, pf_real *stateNew,
                              pf_real *enerInternNew, pf_real *enerInelasNew, pf_real *ddndde,
                              pf_real *tvsDamage, pf_strlen len)
{
    vugens_(nblock, ndir, nshr, nstatev, nfieldv, jElem, kIntPt, kIncr, stepTime, totalTime, dt,
            name, coordMp, strainInc, curvInc, tempOld, fieldOld, defgradOld, direct, nprops,
            props, thickness, tempNew, fieldNew, defgradNew, forceOld, momentOld, stateOld,
            enerInternOld, enerInelasOld, forceNew, momentNew, stateNew, enerInternNew,
            enerInelasNew, ddndde, tvsDamage, len);
    const size_t nb = (size_t)*nblock;
    if (strncmp(name, "PF_BEND_ELASTIC_S ", 18) == 0)
        memset(ddndde, 0, 36 * nb * sizeof *ddndde);
    if (strncmp(name, "PF_BEND_ELASTIC_LOST ", 21) == 0 && *kIncr >= 5)
        for (size_t i = 0; i < nb; i++)
            ddndde[i + nb * (4 + 6 * 4)] = -ddndde[i + nb * (4 + 6 * 4)];
    if (strncmp(name, "PF_BEND_ELASTIC_NAN ", 20) == 0 && *kIncr >= 3)
        ddndde[nb - 1 + nb * (1 + 6 * 2)] = NAN;
}

/* Reads the one-element case with the shell lines replaced and opens its
 * shells, the sections bound to fn: 0, or -1 and the message in err. */
static int try_open(const char *shell, pf_vugens_fn fn, char *err, size_t errlen)
{
    char text[4096];
    snprintf(text, sizeof text,
             "*NODE\n 1, 0., 0.\n 2, 10., 0.\n 3, 10., 10.\n 4, 0., 10.\n"
             "*ELEMENT, TYPE=M3D4R, ELSET=PLY\n 1, 1, 2, 3, 4\n%s"
             "*MEMBRANE SECTION, ELSET=PLY, MATERIAL=PF_ISO_PLY\n 0.2\n"
             "*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n 1.\n"
             "*USER MATERIAL, CONSTANTS=2\n 1000., 0.\n"
             "*STEP\n*DYNAMIC, EXPLICIT\n , 1.\n*BOUNDARY\n 1, 1, 6\n*END STEP\n", shell);
    pf_form_case fc;
    err[0] = '\0';
    int rc = pf_form_case_read_string(text, "bad.inp", &fc, err, errlen);
    if (rc == 0) {
        for (int k = 0; k < fc.shell.nsec; k++)
            fc.shell.secs[k].vugens = fn;
        pf_form_shell sh;
        rc = pf_form_shell_open(&sh, &fc.mesh, &fc.shell, 8, err, errlen);
        if (rc == 0)
            pf_form_shell_close(&sh);
        pf_form_case_free(&fc);
    }
    return rc;
}

/* The same: an error containing want. */
static void refused_by(const char *shell, const char *want, pf_vugens_fn fn)
{
    char err[1024];
    int rc = try_open(shell, fn, err, sizeof err);
    print_message("%s\n", err);
    assert_int_equal(rc, -1);
    assert_non_null(strstr(err, want));
}

static void refused(const char *shell, const char *want)
{
    refused_by(shell, want, vugens_);
}

static void test_bad_input(void **state)
{
    (void)state;
    const char *sec = "*SHELL GENERAL SECTION, ELSET=PF_BEND_ELASTIC_S, USER, PROPERTIES=8, "
                      "VARIABLES=3\n 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 125.\n";
    char t[2048];
    /* rotations on a mesh without shells: the membrane's message, as before */
    refused("", "a membrane node has only the displacements 1..3");
    snprintf(t, sizeof t, "*ELEMENT, TYPE=S4R\n 2, 1, 2, 3, 4\n%s", sec);
    refused(t, "bad.inp:8: an S4R block needs ELSET=");
    snprintf(t, sizeof t, "*ELEMENT, TYPE=S4R, ELSET=PF_BEND_ELASTIC_S\n 2, 1, 2, 3, 9\n%s",
             sec);
    refused(t, "bad.inp:9: element 2: node 9 is not a node of the membranes");
    refused("*ELEMENT, TYPE=S4R, ELSET=OTHER\n 2, 1, 2, 3, 4\n" /* no section for it */
            "*SHELL GENERAL SECTION, ELSET=PF_BEND_ELASTIC_S, USER, PROPERTIES=8, VARIABLES=3\n"
            " 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 125.\n",
            "element 2 (ELSET=OTHER) is in no *SHELL GENERAL SECTION");
    snprintf(t, sizeof t, "*ELEMENT, TYPE=S4R, ELSET=PF_BEND_ELASTIC_S\n 2, 1, 2, 3, 4\n%s"
             "*TRANSVERSE SHEAR STIFFNESS\n 10., -1.\n", sec);
    refused(t, "*TRANSVERSE SHEAR STIFFNESS takes K11 > 0, K22 > 0");
    snprintf(t, sizeof t, "*ELEMENT, TYPE=S4R, ELSET=PF_BEND_ELASTIC_S\n 2, 1, 3, 2, 4\n%s",
             sec);
    refused(t, "shell element 2: degenerate");
    /* a section whose packaging call shows no bending stiffness (E = 0) */
    refused("*ELEMENT, TYPE=S4R, ELSET=PF_BEND_ELASTIC_S\n 2, 1, 2, 3, 4\n"
            "*SHELL GENERAL SECTION, ELSET=PF_BEND_ELASTIC_S, USER, PROPERTIES=8, VARIABLES=3\n"
            " 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 0.\n",
            "section PF_BEND_ELASTIC_S");
    snprintf(t, sizeof t, "*ELEMENT, TYPE=S4R, ELSET=PF_BEND_ELASTIC_S\n 2, 1, 2, 3, 4\n%s",
             sec);
    refused_by(t, "section PF_BEND_ELASTIC_S (bad.inp:10): vugens_ packaging call (t = 0), "
               "element 2: ddndde gives the bending stiffness dM11/dk11 = 0, dM22/dk22 = 0: "
               "the shell needs both > 0", vugens_faulty);
    /* an orientation whose 1 axis is 0.05 deg off the normal: its
     * projection, the fibre direction, would turn with the rounding of the
     * normal; 0.2 deg off it is taken */
#define TILT                                                                                \
    "*ELEMENT, TYPE=S4R, ELSET=PF_BEND_ELASTIC_S\n 2, 1, 2, 3, 4\n"                            \
    "*SHELL GENERAL SECTION, ELSET=PF_BEND_ELASTIC_S, USER, PROPERTIES=8, VARIABLES=3, "       \
    "ORIENTATION=TILT\n 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 125.\n"                          \
    "*ORIENTATION, NAME=TILT\n %.17g, 0., 1., 0., 1., 0.\n"
    snprintf(t, sizeof t, TILT, tan(0.05 * M_PI / 180.0));
    refused(t, "shell element 2 (section PF_BEND_ELASTIC_S, bad.inp:10): the orientation's 1 "
            "axis is 0.05 deg from the element normal, not in the ply's plane");
    char err[1024];
    snprintf(t, sizeof t, TILT, tan(0.2 * M_PI / 180.0));
    int rc = try_open(t, vugens_, err, sizeof err);
    PF_ASSERT_OK(rc, err);
}

/* Two plies 0.35 mm apart, each an M3D4R (0.3 mm) with an S4R on it (ply
 * 1's 0.3 mm, ply 2's thickness t2), in contact: with t2 = 0.5 the shells'
 * faces would start 0.05 mm inside each other where the contact (the
 * membranes' offsets, 0.3) sees them apart: refused, naming the pair's
 * line, the surface, the shell and its section, the membrane. */
static int two_plies(double t2, char *err, size_t errlen)
{
    char text[4096];
    snprintf(text, sizeof text,
             "*NODE\n 1, 0., 0.\n 2, 10., 0.\n 3, 10., 10.\n 4, 0., 10.\n"
             " 11, 0., 0., 0.35\n 12, 10., 0., 0.35\n 13, 10., 10., 0.35\n 14, 0., 10., 0.35\n"
             "*ELEMENT, TYPE=M3D4R, ELSET=PLY1\n 1, 1, 2, 3, 4\n"
             "*ELEMENT, TYPE=M3D4R, ELSET=PLY2\n 11, 11, 12, 13, 14\n"
             "*ELEMENT, TYPE=S4R, ELSET=PF_BEND_ELASTIC_A\n 2, 1, 2, 3, 4\n"
             "*ELEMENT, TYPE=S4R, ELSET=PF_BEND_ELASTIC_B\n 12, 11, 12, 13, 14\n"
             "*MEMBRANE SECTION, ELSET=PLY1, MATERIAL=PF_ISO_PLY\n 0.3\n"
             "*MEMBRANE SECTION, ELSET=PLY2, MATERIAL=PF_ISO_PLY\n 0.3\n"
             "*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n 1.\n"
             "*USER MATERIAL, CONSTANTS=2\n 1000., 0.\n"
             "*SHELL GENERAL SECTION, ELSET=PF_BEND_ELASTIC_A, USER, PROPERTIES=8, VARIABLES=3\n"
             " 0.3\n 0.3, 1., 0., 90., 1., 1., 0., 125.\n"
             "*SHELL GENERAL SECTION, ELSET=PF_BEND_ELASTIC_B, USER, PROPERTIES=8, VARIABLES=3\n"
             " %g\n %g, 1., 0., 90., 1., 1., 0., 125.\n"
             "*SURFACE, TYPE=ELEMENT, NAME=S1\n PLY1\n*SURFACE, TYPE=ELEMENT, NAME=S2\n PLY2\n"
             "*SURFACE INTERACTION, NAME=FRIC\n*FRICTION\n 0.3\n"
             "*CONTACT PAIR, INTERACTION=FRIC\n S2, S1\n"
             "*STEP\n*DYNAMIC, EXPLICIT\n , 1.\n*BOUNDARY\n 1, 1, 6\n*END STEP\n", t2, t2);
    pf_form_case fc;
    err[0] = '\0';
    int rc = pf_form_case_read_string(text, "plies.inp", &fc, err, errlen);
    if (rc == 0) {
        assert_int_equal(fc.npairs, 1);
        pf_form_case_free(&fc);
    }
    return rc;
}

static void test_ply_thickness(void **state)
{
    (void)state;
    char err[1024];
    int rc = two_plies(0.3, err, sizeof err);
    PF_ASSERT_OK(rc, err);
    assert_int_equal(two_plies(0.5, err, sizeof err), -1);
    print_message("%s\n", err);
    assert_non_null(strstr(err, "plies.inp:41: surface S2: shell element 12 (section "
                                "PF_BEND_ELASTIC_B, plies.inp:30) is 0.5 thick on membrane "
                                "element 11 of 0.3: the contact between the plies keeps the "
                                "membranes' offsets"));
}

/* The curvature and moments of the last history row. */
typedef struct {
    long inc;
    double K[3], M[3];
    const pf_form_shell *sh;
} last_row;

static int keep_last(void *ctx, const pf_form_run *r)
{
    last_row *l = ctx;
    l->inc = pf_form_run_energy(r)->inc;
    memcpy(l->K, l->sh->K, sizeof l->K), memcpy(l->M, l->sh->M, sizeof l->M);
    return 0;
}

/* The one-element case on section `name` run through vugens_faulty to its
 * error (rc -1, printed), into err; l keeps the last increment accepted. */
static void run_faulty(shell_job *j, const char *name, last_row *l, char *err, size_t errlen)
{
    char text[4096];
    one_element_case(text, sizeof text, name,
                     "PROPERTIES=8, VARIABLES=3\n 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 125.\n");
    open_job(j, text);
    j->fc.shell.secs[0].vugens = vugens_faulty;
    *l = (last_row){.inc = -1, .sh = &j->sh};
    pf_form_job job = form_test_job(&j->fc, &j->mb, NULL, keep_last, l);
    job.step.sh = &j->sh;
    int rc = pf_form_explicit_run(&job, err, errlen);
    print_message("%s\n", err);
    assert_int_equal(rc, -1);
}

/* A section whose tangent softens past zero during the run: the increment
 * that meets it stops the run naming it, and the element keeps the state
 * of the increment before (curvature, moments: nothing half-written). */
static void test_bending_lost_mid_run(void **state)
{
    (void)state;
    char err[1024];
    shell_job j;
    last_row l;
    run_faulty(&j, "PF_BEND_ELASTIC_LOST", &l, err, sizeof err);
    assert_non_null(strstr(err, "increment 5, t = 0.05: section PF_BEND_ELASTIC_LOST "
                                "(shell.inp:19): vugens_ call, element 2: ddndde gives the "
                                "bending stiffness dM11/dk11 = "));
    assert_non_null(strstr(err, ", dM22/dk22 = -"));
    assert_int_equal(l.inc, 4);
    assert_memory_equal(j.sh.K, l.K, sizeof l.K);
    assert_memory_equal(j.sh.M, l.M, sizeof l.M);
    assert_true(l.M[0] != 0.0);
    close_job(&j);
}

/* A non-finite entry anywhere in a call's answers stops the run at that
 * increment naming the section and the element (the answers are scanned
 * whole first, slot by slot only when one is bad). */
static void test_nonfinite_answer(void **state)
{
    (void)state;
    char err[1024];
    shell_job j;
    last_row l;
    run_faulty(&j, "PF_BEND_ELASTIC_NAN", &l, err, sizeof err);
    assert_non_null(strstr(err, "increment 3, t = 0.03: section PF_BEND_ELASTIC_NAN "
                                "(shell.inp:19): vugens_ call, element 2: a non-finite "
                                "forceNew, momentNew or ddndde"));
    assert_int_equal(l.inc, 2);
    close_job(&j);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_one_element_elastic),
        cmocka_unit_test(test_one_element_vk),
        cmocka_unit_test(test_one_element_sheared),
        cmocka_unit_test(test_curvature_oscillation),
        cmocka_unit_test(test_cantilever_strip),
        cmocka_unit_test(test_rotation_bending_vk),
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_bending_lost_mid_run),
        cmocka_unit_test(test_nonfinite_answer),
        cmocka_unit_test(test_ply_thickness),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
