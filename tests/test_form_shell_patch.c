/* The distorted-mesh patch tests of the forming host's S4R shell
 * (driver/hosts/form_shell.h), the shells' analogue of the membranes' in
 * tests/test_form_verify.c: a patch of distorted elements, tilted into 3D
 * (the section's axes along the tilted x and y: ORIENTATION=), every node
 * prescribed on a homogeneous field, every element against the section
 * host (driver/hosts/section_host.h) through the same vugens_, every
 * increment, to rounding:
 *   curvature: linear nodal rotations theta = (-k22 y - k12 x, k11 x + k12
 *     y, 0) (local), translations held, the curvature path k(t) = KAP a(t)
 *     (a ramp to 1 and back to 0.4: the Voigt-Kelvin section's dashpot sees
 *     both), on S4R alone (the section's membrane part Em) and on S4R
 *     overlaid on M3D4R; the transverse shear forces against their closed
 *     form K theta(c) (c the mean of the corners: one-point shear);
 *   membrane (S4R alone): a homogeneous in-plane stretch F = I + t G (G
 *     symmetric: no spin), rotations held, N against the section host on
 *     the rate form's strain sum_n G F_n+1^-1 dt (the host's B at the end of
 *     the increment, as tests/test_form_alone.c measures);
 *   pure bending (transverse shear free): a cylinder bent along 30 deg to
 *     x, the nodes on the arc (exactly inextensional), their normals turned
 *     about its axis by the arc's angle; not exact for the corotational
 *     one-point element (its flat element is the chord, not the arc).
 *     What it passes: on a mesh of congruent parallelograms the centre shear
 *     B . w + theta(c) vanishes for a quadratic w (opposite edges cancel the
 *     interpolation error; c the centroid) and the twist's w-hourglass
 *     forces cancel at every interior node (gamma = h / 4 alternates round a
 *     node), so what is left is the finite rotation's, of higher order:
 *     shown by halving the curvature.  On a distorted mesh the centre shear
 *     is first order in h (edges that do not cancel), the interior nodes'
 *     forces fall about as h^2 (three meshes, the same distortion amplitude
 *     in units of h); M stays the section host's to (k h)^2.  The warped
 *     element (nodes off one plane) is not tested: form_shell.h says its
 *     curvature ignores warping. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/tensor.h"
#include "driver/cases/form_case.h"
#include "driver/hosts/form_shell_alone.h"
#include "driver/hosts/section_host.h"
#include "tests/support/check.h"
#include "tests/support/form.h"
#include "tests/support/text.h"

#define NINC 100
#define DT 0.01
#define SIDE 30.0           /* the patch spans [0, SIDE]^2 before distortion and tilt */
#define THK 0.2
#define KTS 100.0           /* *TRANSVERSE SHEAR STIFFNESS, N/mm */
#define EM 50.0             /* the alone section's membrane stiffness, N/mm */
#define ROUND (NINC * 64 * 2.220446049250313e-16)

static const double KAP[3] = {0.04, -0.015, 0.01};      /* k11, k22, k12 (tensor), 1/mm */
static const double GST[3] = {0.08, -0.03, 0.05};       /* dF/dt: G11, G22, G12 = G21 */
#define KB 0.04             /* pure bending: a cylinder of curvature KB x scale (1/mm), */
#define BDIR (M_PI / 6.0)   /* bent along xi = x cos + y sin of this angle to x */

/* The curvature's amplitude: to 1 at 0.6 s, back to 0.4 at 1 s. */
static double amp(double t)
{
    return t <= 0.6 ? t / 0.6 : 1.0 - 1.5 * (t - 0.6);
}

/* ---- the patch ---- */

typedef enum { CURVATURE, MEMBRANE, BENDING } field;

typedef struct {
    int n;                  /* n x n elements */
    double skew;            /* x += skew y: congruent parallelograms */
    double dist;            /* interior nodes moved by up to dist h */
    int overlaid;           /* M3D4R under the S4R (Em = 0 in the section) */
    field f;
    double scale;           /* of the curvature (KAP, or the cylinder's KB) */
} patch;

static int nid(const patch *p, int i, int j)
{
    return 1 + i + j * (p->n + 1);
}

/* Node (i, j)'s local coordinates (x, y): the interior nodes moved by a
 * fixed pseudo-random pattern of amplitude dist h, so that refining keeps
 * the distortion's size in units of h. */
static void local_xy(const patch *p, int i, int j, double xy[2])
{
    double h = SIDE / p->n;
    xy[0] = h * (i + p->skew * j), xy[1] = h * j;
    if (i > 0 && i < p->n && j > 0 && j < p->n) {
        xy[0] += p->dist * h * sin(2.3 * i + 5.1 * j + 0.4);
        xy[1] += p->dist * h * cos(3.7 * i - 1.9 * j + 1.1);
    }
}

static void tilt(double Q[9])
{
    double axis[3] = {1.0 / sqrt(3.0), -1.0 / sqrt(3.0), 1.0 / sqrt(3.0)};
    pf_mat3_rotation(axis, 0.7, Q);
}

/* The local rotation vector of the curvature k at (x, y) (tests/test_form_shell.c). */
static void theta_of(const double k[3], const double xy[2], double th[3])
{
    th[0] = -k[1] * xy[1] - k[2] * xy[0], th[1] = k[0] * xy[0] + k[2] * xy[1], th[2] = 0.0;
}

/* The curvature at a = 1; pure bending's that of the cylinder (k11 k22 =
 * k12^2: developable, so that its deflection can be inextensional). */
static void kap(const patch *p, double k[3])
{
    double c = cos(BDIR), s = sin(BDIR);
    const double kb[3] = {KB * c * c, KB * s * s, KB * c * s};
    for (int j = 0; j < 3; j++)
        k[j] = p->scale * (p->f == BENDING ? kb[j] : KAP[j]);
}

/* Node (i, j)'s prescribed motion, local: translations u and rotations th
 * at a = 1 (th at a is a th: amplitude PATH); pure bending's u at the
 * amplitude a, the cylinder's: xi on the arc of curvature k a, (sin z / z
 * - 1) xi along xi and w = -(1 - cos z) / (k a), z = k a xi (exactly
 * inextensional; its normal is turned by z about the cylinder's axis,
 * the rotation vector th a). */
static void node_motion(const patch *p, const double xy[2], double a, double u[3],
                        double th[3])
{
    double k[3];
    kap(p, k);
    u[0] = u[1] = u[2] = 0.0;
    theta_of(k, xy, th);
    if (p->f == MEMBRANE)
        u[0] = GST[0] * xy[0] + GST[2] * xy[1], u[1] = GST[2] * xy[0] + GST[1] * xy[1];
    if (p->f == BENDING) {
        double c = cos(BDIR), s = sin(BDIR), xi = c * xy[0] + s * xy[1];
        double z = p->scale * KB * a * xi, h = 0.5 * z;
        double sz = fabs(z) < 1e-300 ? 1.0 : sin(z) / z, hz = fabs(h) < 1e-300 ? 1.0 : sin(h) / h;
        double ul = (sz - 1.0) * xi;
        u[0] = ul * c, u[1] = ul * s, u[2] = -0.5 * z * xi * hz * hz;
    }
}

/* Pure bending's translations (global) of node (i, j) at time t. */
static void bend_u(const patch *p, const double Q[9], int i, int j, double t, double g[3])
{
    double xy[2], u[3], th[3];
    local_xy(p, i, j, xy);
    node_motion(p, xy, amp(t), u, th);
    pf_mat3_vec(Q, u, g);
}

/* Dofs d0 .. d1 (1-based, 1 .. 6) of node id: Q v (v = u for 1 .. 3, th
 * for 4 .. 6). */
static void put_dofs(text_buf *t, int id, int d0, int d1, const double Q[9], const double u[3],
                     const double th[3])
{
    double gu[3], gt[3];
    pf_mat3_vec(Q, u, gu);
    pf_mat3_vec(Q, th, gt);
    for (int d = d0; d <= d1; d++)
        text_put(t, " %d, %d, %d, %.17g\n", id, d, d, d <= 3 ? gu[d - 1] : gt[d - 4]);
}

/* Pure bending's translations: a table per node and dof (U<node>_<dof>,
 * every increment), its *BOUNDARY (after *STEP) when step is 1. */
static void bend_tables(text_buf *t, const patch *p, const double Q[9], int step)
{
    for (int j = 0; j <= p->n; j++)
        for (int i = 0; i <= p->n; i++)
            for (int d = 0; d < 3; d++) {
                int id = nid(p, i, j);
                if (step) {
                    text_put(t, "*BOUNDARY, AMPLITUDE=U%d_%d\n %d, %d, %d, 1.\n", id, d + 1,
                             id, d + 1, d + 1);
                    continue;
                }
                text_put(t, "*AMPLITUDE, NAME=U%d_%d\n", id, d + 1);
                for (int n = 0; n <= NINC; n++) {
                    double g[3];
                    bend_u(p, Q, i, j, n * DT, g);
                    text_put(t, " %.17g, %.17g\n", n * DT, g[d]);
                }
            }
}

/* Every node's prescribed motion: amplitude PATH for the rotations, LINEAR
 * for the stretch, pure bending's translations tabulated. */
static void patch_motion(text_buf *t, const patch *p, const double Q[9])
{
    text_put(t, "*AMPLITUDE, NAME=PATH\n 0., 0., 0.6, 1., 1., 0.4\n"
                "*AMPLITUDE, NAME=LINEAR\n 0., 0., 1., 1.\n");
    if (p->f == BENDING)
        bend_tables(t, p, Q, 0);
    text_put(t, "*STEP\n*DYNAMIC, EXPLICIT, DIRECT USER CONTROL\n %g, 1.\n", DT);
    static const char *const head[3] = {"*BOUNDARY\n ALL, 1, 3\n*BOUNDARY, AMPLITUDE=PATH\n",
                                        "*BOUNDARY\n ALL, 4, 6\n*BOUNDARY, AMPLITUDE=LINEAR\n",
                                        "*BOUNDARY, AMPLITUDE=PATH\n"};
    static const int dofs[3][2] = {{4, 6}, {1, 3}, {4, 6}};
    text_put(t, "%s", head[p->f]);
    for (int j = 0; j <= p->n; j++)
        for (int i = 0; i <= p->n; i++) {
            double xy[2], u[3], th[3];
            local_xy(p, i, j, xy);
            node_motion(p, xy, 1.0, u, th);
            put_dofs(t, nid(p, i, j), dofs[p->f][0], dofs[p->f][1], Q, u, th);
        }
    if (p->f == BENDING)
        bend_tables(t, p, Q, 1);
    text_put(t, "*OUTPUT, HISTORY, NUMBER INTERVAL=%d\n*END STEP\n", NINC);
}

/* The case: nodes (tilted by Q), elements, sections, the motion. */
static char *patch_case(const patch *p)
{
    double Q[9];
    tilt(Q);
    int n = p->n, nn = (n + 1) * (n + 1);
    text_buf t;
    text_open(&t, 30000 + (size_t)nn * (600 + 3 * 50 * (NINC + 2)));
    text_put(&t, "*NODE\n");
    for (int j = 0; j <= n; j++)
        for (int i = 0; i <= n; i++) {
            double xy[2], X[3], x[3];
            local_xy(p, i, j, xy);
            X[0] = xy[0], X[1] = xy[1], X[2] = 0.0;
            pf_mat3_vec(Q, X, x);
            text_put(&t, " %d, %.17g, %.17g, %.17g\n", nid(p, i, j), x[0], x[1], x[2]);
        }
    for (int b = !p->overlaid; b < 2; b++) {
        text_put(&t, "*ELEMENT, TYPE=%s, ELSET=%s\n", b ? "S4R" : "M3D4R",
                 b ? "PF_BEND_VK_P" : "PLY");
        for (int j = 0; j < n; j++)
            for (int i = 0; i < n; i++) {
                int a = nid(p, i, j);
                text_put(&t, " %d, %d, %d, %d, %d\n", 1000 * b + 1 + i + n * j, a, a + 1,
                         a + n + 2, a + n + 1);
            }
    }
    text_put(&t, "*NSET, NSET=ALL, GENERATE\n 1, %d, 1\n"
                 "*ORIENTATION, NAME=TILT\n %.17g, %.17g, %.17g, %.17g, %.17g, %.17g\n",
             nn, Q[0], Q[3], Q[6], Q[1], Q[4], Q[7]);
    if (p->overlaid)
        text_put(&t, "*MEMBRANE SECTION, ELSET=PLY, MATERIAL=PF_ISO_PLY, ORIENTATION=TILT\n"
                     " %g\n*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n 1.\n"
                     "*USER MATERIAL, CONSTANTS=2\n 1000., 0.\n", THK);
    text_put(&t, "*SHELL GENERAL SECTION, ELSET=PF_BEND_VK_P, USER, PROPERTIES=12, "
                 "VARIABLES=7, ORIENTATION=TILT%s\n %g\n %g, 1., 0., 90., 1., 2., %g, 125.\n"
                 " 250., 0., 0., 1.\n*TRANSVERSE SHEAR STIFFNESS\n %g, %g\n",
             p->overlaid ? "" : ", DENSITY=1.", THK, THK, p->overlaid ? 0.0 : EM, KTS, KTS);
    patch_motion(&t, p, Q);
    return t.b;
}

/* ---- the section host on the same path ---- */

typedef struct {
    double k[3];
    double N[NINC + 1][3], M[NINC + 1][3];
    double e[NINC + 1][3], F[NINC + 1][4];   /* the membrane path at t_n */
} host_path;

/* The stretch's path: F_n = I + t_n G, and the rate form's strain. */
static void membrane_path(host_path *hp)
{
    memset(hp->e, 0, sizeof hp->e);
    for (int n = 0; n <= NINC; n++) {
        double t = n * DT;
        double F[4] = {1.0 + t * GST[0], t * GST[2], t * GST[2], 1.0 + t * GST[1]};
        memcpy(hp->F[n], F, sizeof F);
        if (n == 0)
            continue;
        double det = F[0] * F[3] - F[1] * F[2];
        double Fi[4] = {F[3] / det, -F[1] / det, -F[2] / det, F[0] / det};
        /* de = G F^-1 dt (symmetric: G and F commute) */
        hp->e[n][0] = hp->e[n - 1][0] + (GST[0] * Fi[0] + GST[2] * Fi[2]) * DT;
        hp->e[n][1] = hp->e[n - 1][1] + (GST[2] * Fi[1] + GST[1] * Fi[3]) * DT;
        hp->e[n][2] = hp->e[n - 1][2] + (GST[0] * Fi[1] + GST[2] * Fi[3]) * DT;
    }
}

static int host_input(void *ctx, int k, double t, pf_shost_input *in)
{
    const host_path *hp = ctx;
    (void)k;
    int n = (int)lround(t / DT);
    for (int c = 0; c < 3; c++)
        in->k[c] = hp->k[c] * amp(t), in->e[c] = hp->e[n][c];
    memcpy(in->F, hp->F[n], sizeof in->F);
    return 0;
}

static int host_out(void *ctx, int inc, double time, int np, const pf_shost_point *pts)
{
    host_path *hp = ctx;
    (void)time, (void)np;
    memcpy(hp->N[inc], pts[0].N, sizeof pts[0].N);
    memcpy(hp->M[inc], pts[0].M, sizeof pts[0].M);
    return 0;
}

static void section_host(const pf_form_shsec *s, const patch *p, host_path *hp)
{
    memset(hp, 0, sizeof *hp);
    if (p->f == MEMBRANE) {
        membrane_path(hp);
    } else {
        kap(p, hp->k);
        for (int n = 0; n <= NINC; n++)
            hp->F[n][0] = hp->F[n][3] = 1.0;
    }
    pf_shost_config cfg = {
        .entry = PF_SENTRY_VUGENS, .vugens = vugens_, .section = s->name, .props = s->props,
        .nprops = s->nprops, .nstatev = s->nstatev, .thickness = s->thickness,
        .char_length = 1.0, .npoints = 1, .nblock = 1, .step_time = 1.0,
        .nincrements = NINC, .input = host_input, .input_ctx = hp,
    };
    char err[512];
    int rc = pf_shost_run(&cfg, host_out, hp, err, sizeof err);
    PF_ASSERT_OK(rc, err);
}

/* ---- the run, compared every increment ---- */

typedef struct {
    const patch *p;
    const host_path *hp;
    const pf_form_shell *sh;
    const pf_form_mesh *mesh;
    int rows;
    double dm, dn, dq;      /* largest |M - M_host|, |N - N_host|, |Q - Q_cf| */
    double ms, ns;          /* their scales: largest |M_host|, |N_host| */
    double rf, rm;          /* largest interior internal force, moment (BENDING) */
    double *mass;           /* the nodes' lumped masses (DENSITY 1 x t x A0 / 4) */
} compare;

/* The closed form of the curvature field's shear force at t in element e
 * (local): K theta(c) a(t), c the corners' mean (transverse shear of the
 * one-point element with w = 0), or 0 for pure bending. */
static void shear_closed(const compare *c, int e, double t, double q[2])
{
    q[0] = q[1] = 0.0;
    if (c->p->f != CURVATURE)
        return;
    const patch *p = c->p;
    int i = e % p->n, j = e / p->n;
    double m[2] = {0, 0}, k[3], th[3];
    static const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
    for (int a = 0; a < 4; a++) {
        double xy[2];
        local_xy(p, i + di[a], j + dj[a], xy);
        m[0] += 0.25 * xy[0], m[1] += 0.25 * xy[1];
    }
    kap(p, k);
    theta_of(k, m, th);
    q[0] = KTS * th[1] * amp(t), q[1] = -KTS * th[0] * amp(t);
}

/* The interior nodes' internal forces and moments in pure bending: their
 * reactions less the inertia of the prescribed translations, m times
 * their second difference (the rotations are linear in a: none), away
 * from the kink at 0.6 s and the start. */
static void interior(compare *c, const pf_form_run *r, double t)
{
    if (t < 1.5 * DT || fabs(t - 0.6) < 1.5 * DT || t > 1.0 - 0.5 * DT)
        return;
    const double *rf = pf_form_run_reaction(r), *react = c->sh->react;
    const patch *p = c->p;
    double Q[9];
    tilt(Q);
    for (int j = 1; j < p->n; j++)
        for (int i = 1; i < p->n; i++) {
            int q = pf_form_mesh_node_index(c->mesh, nid(p, i, j));
            double um[3], u0[3], up[3];
            bend_u(p, Q, i, j, t - DT, um);
            bend_u(p, Q, i, j, t, u0);
            bend_u(p, Q, i, j, t + DT, up);
            for (int d = 0; d < 3; d++) {
                double inertia = c->mass[q] * (up[d] - 2.0 * u0[d] + um[d]) / (DT * DT);
                c->rf = fmax(c->rf, fabs(rf[3 * q + d] - inertia));
                c->rm = fmax(c->rm, fabs(react[3 * q + d]));
            }
        }
}

static int on_row(void *ctx, const pf_form_run *r)
{
    compare *c = ctx;
    double t = pf_form_run_energy(r)->time;
    int n = (int)lround(t / DT);
    assert_true(n >= 0 && n <= NINC && fabs(t - n * DT) < 1e-12);
    c->rows++;
    const pf_form_shell *sh = c->sh;
    for (int e = 0; e < sh->nel; e++) {
        double q[2];
        shear_closed(c, e, t, q);
        for (int k = 0; k < 3; k++) {
            c->dm = fmax(c->dm, fabs(sh->M[3 * e + k] - c->hp->M[n][k]));
            c->dn = fmax(c->dn, fabs(sh->N[3 * e + k] - c->hp->N[n][k]));
            if (k < 2)
                c->dq = fmax(c->dq, fabs(sh->Q[2 * e + k] - q[k]));
        }
    }
    for (int k = 0; k < 3; k++)
        c->ms = fmax(c->ms, fabs(c->hp->M[n][k])), c->ns = fmax(c->ns, fabs(c->hp->N[n][k]));
    if (c->p->f == BENDING)
        interior(c, r, t);
    return 0;
}

static compare run_patch(const patch *p)
{
    char err[1024];
    char *text = patch_case(p);
    pf_form_case fc;
    pf_form_membrane mb;
    pf_form_shell sh;
    form_test_read("patch.inp", text, &fc);
    free(text);
    form_test_open_shells(&fc, &mb, &sh, 3);
    int rc = pf_form_shell_carry(&mb, &sh, err, sizeof err);
    PF_ASSERT_OK(rc, err);
    host_path hp;
    section_host(&fc.shell.secs[0], p, &hp);
    compare c = {.p = p, .hp = &hp, .sh = &sh, .mesh = &fc.mesh};
    c.mass = calloc((size_t)fc.mesh.nnode, sizeof(double));
    assert_non_null(c.mass);
    for (int e = 0; e < sh.nel; e++)
        for (int a = 0; a < 4; a++)
            c.mass[fc.shell.conn[4 * e + a]] += 0.25 * THK * sh.area0[e];
    pf_form_job job = form_test_job(&fc, &mb, NULL, on_row, &c);
    job.step.sh = &sh;
    job.step.history_intervals = NINC;
    form_test_run(&job);
    assert_int_equal(c.rows, NINC + 1);
    pf_form_shell_close(&sh);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
    free(c.mass);
    c.hp = NULL, c.mass = NULL;
    return c;
}

static const char *const FIELD[3] = {"curvature", "membrane stretch", "pure bending"};

static void report(const patch *p, const compare *c)
{
    print_message("%s, %d x %d %s%s (skew %g, distortion %g h), curvature x %g: |M - M_host| "
                  "%.2e of %.4g N mm/mm, |N - N_host| %.2e of %.4g N/mm, |Q - closed form| "
                  "%.2e N/mm\n", FIELD[p->f], p->n, p->n,
                  p->overlaid ? "M3D4R + S4R" : "S4R alone",
                  p->f == CURVATURE ? ", translations held" : "", p->skew, p->dist, p->scale,
                  c->dm, c->ms, c->dn, c->ns, c->dq);
    if (p->f == BENDING)
        print_message("  M / h %.3g N/mm; interior nodes' internal forces %.2e N, moments %.2e "
                      "N mm (M h %.3g)\n", c->ms * p->n / SIDE, c->rf, c->rm,
                      c->ms * SIDE / p->n);
}

/* ---- the tests ---- */

static void curvature(int overlaid)
{
    const patch p = {3, 0.0, 0.25, overlaid, CURVATURE, 1.0};
    compare c = run_patch(&p);
    report(&p, &c);
    assert_true(c.ms > 1e-3);
    assert_true(c.dm < ROUND * c.ms);
    assert_true(c.dn < ROUND * c.ms);       /* no membrane strain: N = 0 */
    assert_true(c.dq < ROUND * KTS * 0.04 * SIDE);
}

static void test_curvature_alone(void **state)
{
    (void)state;
    curvature(0);
}

static void test_curvature_overlaid(void **state)
{
    (void)state;
    curvature(1);
}

static void test_membrane_alone(void **state)
{
    (void)state;
    const patch p = {3, 0.0, 0.25, 0, MEMBRANE, 1.0};
    compare c = run_patch(&p);
    report(&p, &c);
    assert_true(c.ns > 1.0);
    assert_true(c.dn < ROUND * c.ns);
    assert_true(c.dm < ROUND * c.ns * THK);    /* no curvature: M = 0 */
}

/* Pure bending: the one-point element's centre shear and the finite
 * rotation's terms.  On congruent parallelograms halving the curvature
 * divides the moment's error (the chord's, 0.3 to 0.4 (k h)^2 of M), the
 * shear force and the interior moments by 8 (third order; relative to M
 * second), the interior forces by 4 (second order: the membrane's chord
 * strain, N = 2.9e-3 N/mm).  On the distorted meshes (the same curvature)
 * the shear is the first-order centre-shear error, Q = 0.2 K k h on 6 x 6
 * and 12 x 12, 1e4 times the parallelograms' on 3 x 3, halving with h; the
 * moment's error falls as h^2, the interior forces about as h^2 (3.7).
 * M3D4R + S4R on the parallelograms: the same moment and shear. */
static void test_pure_bending(void **state)
{
    (void)state;
    compare a[2], d[3];
    for (int k = 0; k < 2; k++) {
        const patch p = {3, 0.3, 0.0, 0, BENDING, 0.05 / (1 << k)};
        a[k] = run_patch(&p);
        report(&p, &a[k]);
    }
    for (int k = 0; k < 3; k++) {
        const patch p = {3 << k, 0.0, 0.25, 0, BENDING, 0.05};
        d[k] = run_patch(&p);
        report(&p, &d[k]);
    }
    const patch po = {3, 0.3, 0.0, 1, BENDING, 0.05};
    compare o = run_patch(&po);
    report(&po, &o);
    print_message("overlaid: |M - M_host| %+.2e, Q %+.2e from S4R alone's\n", o.dm / a[0].dm - 1.0,
                  o.dq / a[0].dq - 1.0);
    /* the shell's kinematics do not depend on what carries the membrane */
    PF_ASSERT_REL(o.dm, a[0].dm, 1e-12);
    PF_ASSERT_REL(o.dq, a[0].dq, 1e-12);
    double rm = a[0].dm / a[1].dm, rq = a[0].dq / a[1].dq, rf = a[0].rf / a[1].rf;
    double rr = a[0].rm / a[1].rm;
    print_message("parallelograms, curvature halved: moment error / %.3f, shear / %.3f, "
                  "interior forces / %.3f, moments / %.3f\n", rm, rq, rf, rr);
    assert_true(rm > 7.0 && rm < 9.0 && rq > 7.0 && rq < 9.0 && rr > 7.0 && rr < 9.0);
    assert_true(rf > 3.5 && rf < 9.0);
    double kh[3], qd[3];
    for (int k = 0; k < 3; k++) {
        kh[k] = 0.05 * KB * SIDE / (3 << k);
        qd[k] = d[k].dq / (KTS * kh[k]);
        print_message("distorted %d x %d: Q / (K k h) = %.3f, |M - M_host| / (M (k h)^2) = %.3f\n",
                      3 << k, 3 << k, qd[k], d[k].dm / (d[k].ms * kh[k] * kh[k]));
    }
    /* the distorted mesh's shear: first order, far above the parallelograms' */
    assert_true(d[0].dq > 1e3 * a[0].dq);
    assert_true(d[1].dq / d[2].dq > 1.6 && d[1].dq / d[2].dq < 2.4);
    for (int k = 1; k < 3; k++) {
        double r = d[k - 1].dm / d[k].dm;
        assert_true(r > 3.0 && r < 5.0);
    }
    assert_true(d[1].rf / d[2].rf > 3.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_curvature_alone),
        cmocka_unit_test(test_curvature_overlaid),
        cmocka_unit_test(test_membrane_alone),
        cmocka_unit_test(test_pure_bending),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
