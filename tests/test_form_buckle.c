/* Plate buckling in the forming host: the wrinkle mechanism in its simplest
 * form.  A simply supported square plate (a = b = 100 mm, t = 1 mm, b / t =
 * 100) under uniaxial in-plane compression, S4R shells (PF_BEND_ELASTIC) on
 * M3D4R membranes (PF_ISO), against the closed form
 *   N_cr = k pi^2 D / b^2,  k = 4 (m = n = 1),  D = E t^3 / (12 (1 - nu^2))
 * with the Mindlin plate's shear factor 1 / (1 + D k^2 / K), k^2 = 2 pi^2 /
 * b^2, K the section's transverse shear stiffness (the shell's own theory;
 * 3.9e-4 here; Timoshenko and Gere 1961), on three meshes, with the observed
 * order.
 *
 * The model: a quarter (symmetry about x = a/2 and y = b/2), n x n elements;
 * hard simple support on x = 0 and y = 0 (w = 0 and the rotation about the
 * edge's normal held: the edge stays straight, as the Kirchhoff support and
 * the Navier solution have it), the loaded edge x = 0 pushed in x, the
 * unloaded edge y = 0 free in its plane (uniform pre-buckling stress N_x).
 * The section: PF_BEND_ELASTIC with E_b = E / (1 - nu^2), kT = 1, kS = 2, so
 * D11 = D22 = D and M12 = D k12 (tensor twist): D66 = D / 2, D12 = 0, H = D12
 * + 2 D66 = D; the simply supported plate's buckling operator D11 w,xxxx + 2
 * H w,xxyy + D22 w,yyyy is the isotropic plate's (the law has no Poisson
 * coupling of the moments; the buckling load does not see it, nor does the
 * Mindlin plate's for this symmetric mode).  The membranes: PF_ISO E, nu.
 *
 * Imperfection: the stress-free mid-surface z = w0 sin(pi x / a) sin(pi y /
 * b), w0 = 0.01 t.  On a uniform mesh the nodes' sin sin is the discrete
 * plate's own buckling mode (its stencil is the same at every node, so the
 * sampled Fourier mode is an eigenvector), so below the bifurcation the
 * plate answers in that mode alone: the centre deflection w = w0 / (1 - P /
 * P_cr) of the linear theory, P the edge force of the whole plate.
 *
 * Detection (out-of-plane growth, a fit in the manner of Southwell 1932):
 * the single-mode energy of the imperfect von Karman plate with the mode's
 * inertia gives
 *   P = P_cr (1 - w0 / w) + C (w^2 - w0^2) / t^2 + mu M w'' / w,
 * M = rho t a^2 b / pi^2 the bare plate's modal mass over the geometric
 * stiffness of sin sin, C the leading membrane-stretching term; least
 * squares for P_cr, C and mu over the rows with 2 w0 <= w <= 10 w0 (P from
 * 0.5 to 0.9 of P_cr: the deflection well above the pre-buckling noise, the
 * stretching term below 2e-3).  mu is fitted because the host adds rotary
 * inertia (form_shell.h: I = k d_m^2) that the bare plate's M leaves out:
 * it comes out 2.0, 1.2, 1.05 on the 2 x 2, 4 x 4, 8 x 8 quarters.  P_cr is
 * the perfect plate's bifurcation load of the discrete model: the fit is
 * exact in the linear limit and the corrections are fitted, not neglected.
 * Why not the knee or a peak: the plate's post-buckling path is stable (no
 * peak) and its knee rounds with the imperfection (a bilinear fit's
 * intersection depends on how much of the post-buckling branch is taken).
 *
 * Loading: displacement control, explicit, as slow as it needs to be: the
 * load factor p (the edge strain over the closed form's e_cr = N_cr / (E t))
 * follows dp/dt = ALPHA om1 (PSTAR - p)^(3/2), om1 the plate's first
 * lateral frequency (closed form), PSTAR = 1.1: the lateral frequency falls
 * as sqrt(1 - p) towards the bifurcation, and this rate keeps the ratio of
 * the mode's inertia to its restoring force about ALPHA^2 / 2 on the way,
 * instead of growing as (1 - p)^-3 under a constant rate; the fit's inertia
 * term takes out what is left.  The rate rises from 0 over the first two
 * lateral periods; the step ends at p = 0.98.
 *
 * The element's limit is not the closed form: its w-hourglass stiffness adds
 * 1.3e-3 on every mesh (element_limit below).  test_section_membrane runs
 * the plate with the membrane in the shell section instead.
 *
 * test_plate_buckling_alone: the plate as S4R alone, nu = 0.
 *
 * fixtures/forming/plate_buckle.inp is this generator's n = 4 case (checked
 * here, and run from the file), plate_buckle_alone.inp the shells alone'.  PF_BUCKLE_STUDY=1 runs the mesh study
 * instead (n = 2, 4, 8, 16; make study-buckle; docs/forming.md). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_multifit.h>

#include "driver/cases/form_case.h"
#include "driver/hosts/form_shell_alone.h"
#include "tests/support/check.h"
#include "tests/support/form.h"
#include "tests/support/text.h"

#define SIDE 100.0          /* a = b, mm */
#define THK 1.0             /* mm */
#define YOUNG 1.0e4         /* MPa */
#define RHO 1.0e-9          /* t/mm^3: sets the time scale only */
#define W0 (0.01 * THK)     /* imperfection amplitude */
#define PSTAR 1.1
#define PEND 0.98
#define ALPHA 0.1
#define NAMP 200            /* points of the load's amplitude table */
#define FIT_LO 2.0          /* fit window, w / w0 */
#define FIT_HI 10.0
#define FIXTURE "fixtures/forming/plate_buckle.inp"

/* ---- the closed form ---- */

/* The plate's membrane: Poisson's ratio, and the share of E t the shell
 * section's own membrane part (PF_BEND_*'s Em, isotropic with nu = 0)
 * carries, the membranes (PF_ISO) the rest. */
typedef struct {
    double nu, share;
    int alone;          /* S4R alone (share 1, nu 0: no M3D4R, the section's DENSITY=) */
    const char *fixture;    /* its n = 4 case, or NULL */
} plate;

static const plate PLATE = {0.3, 0.0, 0, FIXTURE};
static const plate ALONE = {0.0, 1.0, 1, "fixtures/forming/plate_buckle_alone.inp"};

typedef struct {
    double D, kirchhoff, mindlin;   /* N mm; N/mm */
    double ecr, om1;                /* closed-form critical strain, first lateral frequency */
} plate_ref;

static plate_ref closed_form(plate pl)
{
    plate_ref r;
    double k2 = 2.0 * M_PI * M_PI / (SIDE * SIDE);
    r.D = YOUNG * THK * THK * THK / (12.0 * (1.0 - pl.nu * pl.nu));
    double K = 5.0 * r.D / (THK * THK);     /* the shell's default transverse shear stiffness */
    r.kirchhoff = 4.0 * M_PI * M_PI * r.D / (SIDE * SIDE);
    r.mindlin = r.kirchhoff / (1.0 + r.D * k2 / K);
    r.ecr = r.kirchhoff / (YOUNG * THK);
    r.om1 = k2 * sqrt(r.D / (RHO * THK));
    return r;
}

/* ---- the case ---- */

static int node_id(int n, int i, int j)
{
    return 1 + i + j * (n + 1);
}

/* Nodes on the imperfect surface, the M3D4R (unless alone) and S4R on
 * them, the edge sets. */
static void plate_mesh(text_buf *t, int n, int alone)
{
    double h = 0.5 * SIDE / n;
    text_put(t, "*NODE\n");
    for (int j = 0; j <= n; j++)
        for (int i = 0; i <= n; i++)
            text_put(t, " %d, %.15g, %.15g, %.15g\n", node_id(n, i, j), i * h, j * h,
                W0 * sin(M_PI * i * h / SIDE) * sin(M_PI * j * h / SIDE));
    static const char *const blocks[2][2] = {{"M3D4R", "PLY"}, {"S4R", "PF_BEND_ELASTIC_PLATE"}};
    for (int k = alone; k < 2; k++) {
        text_put(t, "*ELEMENT, TYPE=%s, ELSET=%s\n", blocks[k][0], blocks[k][1]);
        for (int j = 0; j < n; j++)
            for (int i = 0; i < n; i++) {
                int a = node_id(n, i, j);
                text_put(t, " %d, %d, %d, %d, %d\n", 100000 * k + 1 + i + j * n, a, a + 1,
                         a + n + 2, a + n + 1);
            }
    }
    /* LOADED: x = 0; SSY: y = 0; SYMX: x = a/2; SYMY: y = b/2 */
    static const char *const sets[4] = {"LOADED", "SSY", "SYMX", "SYMY"};
    for (int s = 0; s < 4; s++) {
        text_put(t, "*NSET, NSET=%s\n", sets[s]);
        for (int k = 0; k <= n; k++) {
            int i = s == 0 ? 0 : s == 2 ? n : k, j = s == 1 ? 0 : s == 3 ? n : k;
            text_put(t, " %d\n", node_id(n, i, j));
        }
    }
}

/* The load factor's schedule (see the top): 1 / sqrt(PSTAR - p) grows
 * linearly in the schedule's time tau, at ALPHA om1 / 2; tau = t^2 / (2 ts)
 * over the first ts = 2 (2 pi / om1), then t - ts / 2: the load rate rises
 * from 0 over two lateral periods (a jump in rate would set the mode
 * ringing; a linear rise over whole periods leaves it almost still). */
static double ramp_time(double om1)
{
    return 4.0 * M_PI / om1;
}

static double schedule_tau(double p, double om1)
{
    return 2.0 * (1.0 / sqrt(PSTAR - p) - 1.0 / sqrt(PSTAR)) / (ALPHA * om1);
}

static double schedule_p(double t, double om1)
{
    double ts = ramp_time(om1), tau = t < ts ? 0.5 * t * t / ts : t - 0.5 * ts;
    double s = 1.0 / sqrt(PSTAR) + 0.5 * ALPHA * om1 * tau;
    return PSTAR - 1.0 / (s * s);
}

/* The case text; numbers to 15 digits, so that a libm a last bit apart from
 * this one still writes the fixture's text. */
static char *plate_case(int n, plate pl)
{
    plate_ref r = closed_form(pl);
    text_buf t;
    text_open(&t, 60000 + (size_t)(n + 1) * (n + 1) * 200);
    assert_true(pl.share == 0.0 || pl.nu == 0.0);   /* the section's membrane has nu = 0 */
    assert_true(!pl.alone || pl.share == 1.0);
    text_put(&t, "** plyform form: a simply supported square plate under uniaxial compression,\n"
            "** the quarter by symmetry (tests/test_form_buckle.c writes this case for n = %d\n"
            "** and checks it against this file).  a = b = %g mm, t = %g mm, E = %g MPa,\n"
            "** nu = %g: N_cr = 4 pi^2 D / b^2 = %.6g N/mm (D = %.6g N mm).\n",
        n, SIDE, THK, YOUNG, pl.nu, r.kirchhoff, r.D);
    if (pl.alone)
        text_put(&t, "** S4R alone: the membrane from the section's Em = E t (nu = 0).\n");
    text_put(&t, "*HEADING\n plyform form: plate buckling, %d x %d quarter\n", n, n);
    plate_mesh(&t, n, pl.alone);
    if (!pl.alone)
        text_put(&t, "*MEMBRANE SECTION, ELSET=PLY, MATERIAL=PF_ISO_PLATE\n %g\n"
                "*MATERIAL, NAME=PF_ISO_PLATE\n*DENSITY\n %g\n*USER MATERIAL, CONSTANTS=2\n"
                " %g, %g\n", THK, RHO, (1.0 - pl.share) * YOUNG, pl.nu);
    text_put(&t, "*SHELL GENERAL SECTION, ELSET=PF_BEND_ELASTIC_PLATE, USER, PROPERTIES=8, "
            "VARIABLES=3");
    if (pl.alone)
        text_put(&t, ", DENSITY=%g", RHO);
    text_put(&t, "\n %g\n %g, 1., 0., 90., 1., 2., %.15g, %.15g\n", THK, THK,
        pl.share * YOUNG * THK, YOUNG / (1.0 - pl.nu * pl.nu));
    text_put(&t, "*AMPLITUDE, NAME=LOAD\n");
    double tend = schedule_tau(PEND, r.om1) + 0.5 * ramp_time(r.om1);
    for (int k = 0; k <= NAMP; k++) {
        double tk = tend * k / NAMP;
        text_put(&t, " %.15g, %.15g\n", tk, k == NAMP ? PEND : schedule_p(tk, r.om1));
    }
    double u_cr = r.ecr * 0.5 * SIDE;   /* the quarter's edge displacement at e_cr */
    text_put(&t, "*STEP\n*DYNAMIC, EXPLICIT\n , %.15g\n"
            "*BOUNDARY\n LOADED, 3, 4\n SSY, 3, 3\n SSY, 5, 5\n SYMX, 1, 1\n SYMX, 5, 6\n"
            " SYMY, 2, 2\n SYMY, 4, 4\n SYMY, 6, 6\n"
            "*BOUNDARY, AMPLITUDE=LOAD\n LOADED, 1, 1, %.15g\n"
            "*OUTPUT, FIELD, NUMBER INTERVAL=20\n*OUTPUT, HISTORY, NUMBER INTERVAL=400\n"
            "*END STEP\n",
        tend, u_cr);
    return t.b;
}

/* ---- the run: edge force and centre deflection every increment ---- */

typedef struct {
    int nrow, cap, centre, nedge;
    int *edge;                  /* the loaded edge's nodes */
    double *t, *P, *w, *u;      /* P: the whole plate's edge force; u: the edge's displacement */
    double x0;                  /* the edge's reference x */
} curve;

static int curve_row(void *ctx, const pf_form_run *r)
{
    curve *c = ctx;
    if (c->nrow == c->cap)
        return 1;
    const double *x = pf_form_run_x(r), *re = pf_form_run_reaction(r);
    double P = 0.0;
    for (int k = 0; k < c->nedge; k++)
        P += re[3 * c->edge[k]];
    int i = c->nrow++;
    c->t[i] = pf_form_run_energy(r)->time;
    c->P[i] = 2.0 * P;          /* the quarter carries half the width */
    c->u[i] = x[3 * c->edge[0]] - c->x0;
    c->w[i] = x[3 * c->centre + 2];
    return 0;
}

/* Runs the case (the file path, or text), every increment a row. */
static void plate_run(const char *path, const char *txt, int n, curve *c)
{
    pf_form_case fc;
    pf_form_membrane mb;
    pf_form_shell sh;
    char err[1024];
    form_test_read(path, txt, &fc);
    for (int s = 0; s < fc.shell.nsec; s++)
        fc.shell.secs[s].vugens = vugens_;
    form_test_open(&fc, &mb, 64);
    int rc = pf_form_shell_open(&sh, &fc.mesh, &fc.shell, 64, err, sizeof err);
    PF_ASSERT_OK(rc, err);
    rc = pf_form_shell_carry(&mb, &sh, err, sizeof err);     /* shells alone: the carriers */
    PF_ASSERT_OK(rc, err);
    memset(c, 0, sizeof *c);
    c->cap = 250000;            /* rows: some 83600 increments on the 16 x 16 quarter */
    c->nedge = n + 1;
    c->t = malloc(4 * (size_t)c->cap * sizeof(double));
    c->edge = malloc((size_t)c->nedge * sizeof(int));
    assert_true(c->t && c->edge);
    c->P = c->t + c->cap, c->w = c->P + c->cap, c->u = c->w + c->cap;
    for (int j = 0; j <= n; j++)
        c->edge[j] = pf_form_mesh_node_index(&fc.mesh, node_id(n, 0, j));
    c->centre = pf_form_mesh_node_index(&fc.mesh, node_id(n, n, n));
    c->x0 = fc.mesh.X[3 * c->edge[0]];
    pf_form_job job = form_test_job(&fc, &mb, NULL, curve_row, c);
    job.step.sh = &sh;
    job.step.history_intervals = c->cap;    /* a row after every increment */
    form_test_run(&job);
    pf_form_shell_close(&sh);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
}

static void curve_free(curve *c)
{
    free(c->t), free(c->edge);
}

/* ---- the critical load ---- */

typedef struct {
    double pcr, C, mu, rms;     /* P_cr (N, the whole edge), stretching, inertia terms; residual */
    int npts;
} fit;

/* Least squares of P = P_cr (1 - w0 / w) + C (w^2 - w0^2) / t^2 + mu M w'' / w
 * over the rows with lo w0 <= w <= hi w0 (M = rho t a^2 b / pi^2, the bare
 * plate's; mu fitted); w'' by central differences over about a 32nd of the
 * lateral period. */
static fit fit_pcr(const curve *c, double om1, double lo, double hi)
{
    const double mg = RHO * THK * SIDE * SIDE * SIDE / (M_PI * M_PI);
    double span = 2.0 * M_PI / om1 / 32.0, dt = c->t[c->nrow - 1] / (c->nrow - 1);
    int k = (int)fmax(1.0, floor(span / dt + 0.5)), m = 0;
    for (int i = k; i + k < c->nrow; i++)
        m += c->w[i] >= lo * W0 && c->w[i] <= hi * W0;
    fit f = {.npts = m};
    assert_true(m > 3);
    gsl_matrix *X = gsl_matrix_alloc((size_t)m, 3), *cov = gsl_matrix_alloc(3, 3);
    gsl_vector *y = gsl_vector_alloc((size_t)m), *b = gsl_vector_alloc(3);
    gsl_multifit_linear_workspace *ws = gsl_multifit_linear_alloc((size_t)m, 3);
    assert_true(X && cov && y && b && ws);
    size_t r = 0;
    for (int i = k; i + k < c->nrow; i++) {
        double w = c->w[i];
        if (w < lo * W0 || w > hi * W0)
            continue;
        double acc = ((c->w[i + k] - c->w[i]) / (c->t[i + k] - c->t[i]) -
                      (c->w[i] - c->w[i - k]) / (c->t[i] - c->t[i - k])) /
                     (0.5 * (c->t[i + k] - c->t[i - k]));
        gsl_matrix_set(X, r, 0, 1.0 - W0 / w);
        gsl_matrix_set(X, r, 1, (w * w - W0 * W0) / (THK * THK));
        gsl_matrix_set(X, r, 2, mg * acc / w);
        gsl_vector_set(y, r++, c->P[i]);
    }
    double chisq;
    assert_int_equal(gsl_multifit_linear(X, y, b, cov, &chisq, ws), 0);
    f.pcr = gsl_vector_get(b, 0), f.C = gsl_vector_get(b, 1), f.mu = gsl_vector_get(b, 2);
    f.rms = sqrt(chisq / m);
    gsl_multifit_linear_free(ws);
    gsl_matrix_free(X), gsl_matrix_free(cov), gsl_vector_free(y), gsl_vector_free(b);
    return f;
}

/* ---- the meshes ---- */

static char *read_all(const char *path)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)n + 1);
    assert_non_null(b);
    assert_int_equal(fread(b, 1, (size_t)n, f), (size_t)n);
    b[n] = '\0';
    fclose(f);
    return b;
}

typedef struct {
    int n;
    fit f, f5;          /* the fit on [2, 10] w0, and on [2, 5] w0 (its sensitivity) */
    double ncr, err;    /* N_cr = P_cr / b; against the Mindlin closed form */
    double slope;       /* pre-buckling dP/du over p < 0.3, against 2 E t b / a */
    int nrow;
} mesh_result;

/* n x n quarter of pl: its fixture's case for n = 4 (checked against the
 * generator), else the generator's. */
static mesh_result run_mesh(int n, plate pl)
{
    plate_ref r = closed_form(pl);
    char *txt = plate_case(n, pl);
    int fixture = n == 4 && pl.fixture;
    if (fixture) {
        char *file = read_all(pl.fixture);
        if (strcmp(file, txt) != 0)
            print_error("%s is not plate_case(4)'s text: write it again from the generator\n",
                        pl.fixture);
        assert_string_equal(file, txt);
        free(file);
    }
    curve c;
    plate_run(fixture ? pl.fixture : "plate.inp", fixture ? NULL : txt, n, &c);
    free(txt);
    mesh_result m = {.n = n, .nrow = c.nrow};
    m.f = fit_pcr(&c, r.om1, FIT_LO, FIT_HI);
    m.f5 = fit_pcr(&c, r.om1, FIT_LO, 5.0);
    m.ncr = m.f.pcr / SIDE, m.err = m.ncr / r.mindlin - 1.0;
    double su = 0, sp = 0, suu = 0, sup = 0;
    int np = 0;
    for (int i = 0; i < c.nrow; i++)
        if (c.u[i] < 0.3 * r.ecr * 0.5 * SIDE) {
            su += c.u[i], sp += c.P[i], suu += c.u[i] * c.u[i], sup += c.u[i] * c.P[i];
            np++;
        }
    m.slope = (np * sup - su * sp) / (np * suu - su * su) / (2.0 * YOUNG * THK) - 1.0;
    curve_free(&c);
    print_message("%2d x %-2d quarter (nu %g, section membrane %g%s): %6d increments, N_cr %.7g "
                  "N/mm (%+.3e against the closed form; [2, 5] w0: %+.1e), C %.3f, mu %.3f, "
                  "fit rms %.1e of P_cr, %d rows; pre-buckling stiffness %+.1e of 2 E t\n",
                  n, n, pl.nu, pl.share, pl.alone ? ", S4R alone" : "", c.nrow - 1, m.ncr, m.err, m.f5.pcr / m.f.pcr - 1.0,
                  m.f.C / m.f.pcr, m.f.mu, m.f.rms / m.f.pcr, m.f.npts, m.slope);
    return m;
}

/* The limit the element converges to: the closed form with the energy of
 * the shell's w-hourglass stiffness (form_shell.h: k_w = r K t^2 S / 12, r =
 * 0.1, on the Flanagan-Belytschko projection q = sum gamma_a w_a).  That
 * projection removes only linear fields, so the twist w,xy of a smooth
 * deflection counts: q = w,xy h^2 / 4 on a square element of side h, the
 * energy k_w q^2 / 2 = 5 r D w,xy^2 h^2 / 192 (K = 5 D / t^2, S = 2 / h^2),
 * per unit area 5 r D w,xy^2 / 192 whatever h.  Against the bending energy D
 * (lap w)^2 / 2 of sin sin (the mean of w,xy^2 a quarter of that of (lap
 * w)^2) it adds 10 r / 768 = 1.3e-3 to the buckling load on every mesh. */
#define HG_R_SHELL 0.1
static double element_limit(const plate_ref *r)
{
    return r->mindlin * (1.0 + 10.0 * HG_R_SHELL / 768.0);
}

/* The distance to element_limit falling at the observed order p of the
 * last three meshes (from their differences, which need no limit), the
 * detection's window moving the load by under a tenth of the last
 * refinement's change, the finest mesh within tol_fine of the closed form,
 * Richardson's limit within tol_lim of element_limit; shells alone: every
 * mesh above the closed form, and the limit from element_limit - tol_lim
 * to its value with the section's thickness at the bifurcation + tol_lim
 * (PF_BEND_*'s t = t0 f33, f33 = 1 / det F in the plane, laws/bending/bend.c:
 * compressed to e_cr with e22 = 0 the plate is 1 / (1 - e_cr) thicker, D
 * ~ t^3 up by 3 e_cr = 9.9e-4 at N_cr, less on the fit's rows at 0.5 to
 * 0.9 of it). */
static void converges(const mesh_result *m, int k, plate pl, double tol_fine, double tol_lim)
{
    plate_ref r = closed_form(pl);
    const mesh_result *a = &m[k - 3], *b = &m[k - 2], *c = &m[k - 1];
    double p = log2((b->ncr - a->ncr) / (c->ncr - b->ncr));
    double lim = c->ncr + (c->ncr - b->ncr) / (pow(2.0, p) - 1.0), el = element_limit(&r);
    print_message("closed form: Kirchhoff %.7g N/mm, Mindlin (K = 5 D / t^2) %.7g, with the "
                  "w-hourglass energy %.7g; observed order %.3f (n = %d, %d, %d); Richardson "
                  "%.7g N/mm (%+.2e against the closed form, %+.2e against the latter)\n",
                  r.kirchhoff, r.mindlin, el, p, a->n, b->n, c->n, lim, lim / r.mindlin - 1.0,
                  lim / el - 1.0);
    for (int i = 0; i < k; i++) {
        assert_true(m[i].f.npts > 1000);
        assert_true(fabs(m[i].f5.pcr - m[i].f.pcr) < 0.1 * fabs(c->f.pcr - b->f.pcr));
        assert_true(fabs(m[i].slope) < 2e-3);
        if (i > 0)
            assert_true(fabs(m[i].ncr - el) < fabs(m[i - 1].ncr - el));
    }
    assert_true(p > 1.8 && p < 2.2);
    assert_true(fabs(c->err) < tol_fine);
    if (!pl.alone) {
        assert_true(fabs(lim / el - 1.0) < tol_lim);
        return;
    }
    for (int i = 0; i < k; i++)
        assert_true(m[i].err > 0.0);
    double thick = 3.0 * el / (YOUNG * THK);
    print_message("S4R alone: the limit %+.2e from the hourglass term's, the thickness stretch "
                  "at the bifurcation %+.2e\n", lim / el - 1.0, thick);
    assert_true(lim / el - 1.0 > -tol_lim && lim / el - 1.0 < thick + tol_lim);
}

/* The meshes 2, 4, .. 2^k of pl, converging (k = 3: the test, 4: the study). */
static void mesh_study(plate pl, int k, double tol_fine, double tol_lim)
{
    static const int ns[4] = {2, 4, 8, 16};
    mesh_result m[4];
    for (int i = 0; i < k; i++)
        m[i] = run_mesh(ns[i], pl);
    converges(m, k, pl, tol_fine, tol_lim);
}

static void test_plate_buckling(void **state)
{
    (void)state;
    /* measured: order 1.96, -1.7e-3 on 8 x 8, the limit +3.6e-4 off
     * element_limit: the section's thickness stretch t = t0 f33 under the
     * pre-buckling strain (D ~ t^3; 3.4e-4 on 8 x 8, measured with it off) */
    mesh_study(PLATE, 3, 2.5e-3, 5e-4);
}

/* The shell section's own membrane part through vugens_ (the nearest this
 * host comes to shells alone: the membranes still carry the mass): the
 * plate with nu = 0, its E t carried by the membranes (PF_ISO) alone, then
 * 90 % of it by the section (PF_BEND_ELASTIC's Em = 0.9 E t, isotropic with
 * nu = 0: N12 = Em e12) and 10 % by the membranes, on 2 x 2 and 4 x 4.  The
 * pre-buckling stiffness is 2 E t only if the section's membrane forces
 * reach the nodes.  The critical load differs on a coarse mesh, by the
 * membranes' warp term (form_warp.h: the fibre stretch a warped M3D4R hides
 * from its centre, which adds the twist of w within an element to their
 * geometric stiffness; the shell's in-plane forces act in the plane of the
 * element's centre normal, without it): +15 % on 2 x 2, +3.6 % on 4 x 4,
 * +0.9 % on 8 x 8, second order to the same limit (with the warp term off
 * in a scratch build the two agree on 4 x 4 to 1.5e-4). */
static void test_section_membrane(void **state)
{
    (void)state;
    const plate bare = {0.0, 0.0, 0, NULL}, sect = {0.0, 0.9, 0, NULL};
    double d[2];
    for (int k = 0; k < 2; k++) {
        mesh_result a = run_mesh(2 << k, bare), b = run_mesh(2 << k, sect);
        d[k] = b.ncr / a.ncr - 1.0;
        print_message("%d x %d, section membrane: N_cr %+.3e against the membranes' alone; "
                      "pre-buckling stiffness %+.1e / %+.1e of 2 E t\n", 2 << k, 2 << k, d[k],
                      a.slope, b.slope);
        assert_true(fabs(a.slope) < 2e-3 && fabs(b.slope) < 2e-3);
    }
    double p = log2(d[0] / d[1]);
    print_message("the difference falls at order %.3f\n", p);
    assert_true(d[0] > d[1] && d[1] > 0.0);
    assert_true(p > 1.8 && p < 2.4);
}

/* S4R alone (driver/hosts/form_shell_alone.h): no membrane elements, the
 * plate's E t from the section's membrane part (PF_BEND_ELASTIC's Em = E t,
 * N = Em [e11, e22, e12]: isotropic with nu = 0), the mass from its
 * DENSITY=.  The closed form with nu = 0: D = E t^3 / 12 = 833.3 N mm, k = 4
 * (a / b = 1, simply supported on four edges, one half-wave each way: k =
 * (m b / a + a / (m b))^2 is least, 4, at m = 1), N_cr = 4 pi^2 D / b^2 =
 * 3.290 N/mm, and the same Mindlin and hourglass terms as above (they come
 * from the shell, not from the membrane).  The meshes come from above (the
 * overlaid plate's from below): with no membranes there is no warp term
 * (test_section_membrane), the one-point shell's in-plane forces see the
 * slope at the element's centre only, so the destabilising N w,x^2 / 2
 * misses the slope's variation within each element; second order, to the
 * same limit plus the section's thickness stretch (converges). */
static void test_plate_buckling_alone(void **state)
{
    (void)state;
    /* measured: +11.5 %, +2.8 %, +0.82 %, order 2.13, the limit +1.03e-3
     * (the study's 4, 8, 16: order 2.04, +5.3e-4) */
    mesh_study(ALONE, 3, 1e-2, 2e-4);
}

/* The study of docs/forming.md (PF_BUCKLE_STUDY=1, make study-buckle). */
static void test_plate_buckling_study(void **state)
{
    (void)state;
    mesh_study(PLATE, 4, 1e-3, 5e-4);
}

static void test_plate_buckling_alone_study(void **state)
{
    (void)state;
    mesh_study(ALONE, 4, 4e-3, 2e-4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_plate_buckling),
        cmocka_unit_test(test_section_membrane),
        cmocka_unit_test(test_plate_buckling_alone),
    };
    const struct CMUnitTest study[] = {
        cmocka_unit_test(test_plate_buckling_study),
        cmocka_unit_test(test_plate_buckling_alone_study),
    };
    if (getenv("PF_BUCKLE_STUDY"))
        return cmocka_run_group_tests(study, NULL, NULL);
    return cmocka_run_group_tests(tests, NULL, NULL);
}
