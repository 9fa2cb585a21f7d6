/* The assumed-strain hourglass control (HOURGLASS=ENHANCED,
 * driver/hosts/form_hourglass.h) against beam theory: an in-plane
 * cantilever strip of M3D4R (PF_ISO, E = 1000 MPa, nu = 0, plane stress),
 * L = 100, H = 10, h = 1 mm, root clamped, brought to its static limit by a
 * damped central-difference loop over the forming host's element.
 *   pure end moment M, one element across: Euler-Bernoulli's tip deflection
 *     M L^2 / 2 E I is exact for rectangles (the element's bending energy is
 *     the beam's); the default stiffness form (0.005 G) is far too soft;
 *   the same on a trapezoidal mesh: the error against the elements along
 *     the length, and its observed order;
 *   end shear P, two elements across: PL^3/3EI + PL/(kappa G A)
 *     (Timoshenko, kappa = 5/6), converging as the mesh is refined;
 *   the forces are the gradient of the energy W (a finite-difference check
 *     on a distorted element).
 * And the element's axes (form_hourglass.h), ENHANCED's assumed strain taken
 * along the element's own axes, not the section's, so that fibres along an
 * element's diagonals do not lock its trellis shear:
 *   a square under a 45 deg orientation: its axes at 45 deg from the
 *     section's, Ebar along them 1 / S'_KK (the woven fabric's 4 / (2 / E +
 *     1 / G), the UD tape's 1.6 MPa, not their fibre moduli), k_K = (4/3)
 *     Ebar_K h0 A0 sum_a (dN_a/dX_K)^2, and the host's energy of the mode
 *     along each element axis 1/2 k_K d^2;
 *   the turned forces against central differences of the turned energy on
 *     a distorted, sheared, warped, tilted element at 30 deg, and equal to
 *     the untouched kernel's with the gradients along the element's axes;
 *   an element along the section's axes (to rounding, or turned by 90 deg)
 *     keeps them bit for bit: axes, gradients, moduli, k, forces, energy;
 *   no positive modulus along the element's axes (a negative G) is an error
 *     naming the element. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "driver/cases/form_case.h"
#include "tests/support/form.h"
#include "driver/hosts/form_hourglass.h"

#define LEN 100.0
#define HGT 10.0
#define YOUNG 1000.0
#define INERTIA (1.0 * HGT * HGT * HGT / 12.0)

typedef struct {
    int nx, ny;             /* elements along and across */
    double skew;            /* trapezoids: interior nodes shifted along x by +-skew x dx */
    const char *form;       /* HOURGLASS= */
    int moment;             /* 1: end moment M, 0: end shear P */
    double load;            /* M or P */
} beam;

/* The strip as a case file: nodes row by row (ny + 1 rows of nx + 1). */
static void beam_text(const beam *b, char *t, size_t n)
{
    size_t k = (size_t)snprintf(t, n, "*NODE\n");
    double dx = LEN / b->nx, dy = HGT / b->ny;
    for (int j = 0; j <= b->ny; j++)
        for (int i = 0; i <= b->nx; i++) {
            double s = i > 0 && i < b->nx ? ((i + j) % 2 ? 1.0 : -1.0) * b->skew * dx : 0.0;
            k += (size_t)snprintf(t + k, n - k, " %d, %.17g, %.17g, 0\n", 1 + j * (b->nx + 1) + i,
                                  i * dx + s, j * dy - 0.5 * HGT);
        }
    k += (size_t)snprintf(t + k, n - k, "*ELEMENT, TYPE=M3D4R, ELSET=B\n");
    for (int j = 0; j < b->ny; j++)
        for (int i = 0; i < b->nx; i++) {
            int a = 1 + j * (b->nx + 1) + i;
            k += (size_t)snprintf(t + k, n - k, " %d, %d, %d, %d, %d\n", 1 + j * b->nx + i, a,
                                  a + 1, a + b->nx + 2, a + b->nx + 1);
        }
    snprintf(t + k, n - k,
             "*SECTION CONTROLS, NAME=HG, HOURGLASS=%s\n"
             "*MEMBRANE SECTION, ELSET=B, MATERIAL=PF_ISO_BEAM, CONTROLS=HG\n 1.0\n"
             "*MATERIAL, NAME=PF_ISO_BEAM\n*DENSITY\n 1e-9\n*USER MATERIAL, CONSTANTS=2\n"
             " %g, 0.\n*STEP\n*DYNAMIC, EXPLICIT\n , 1.\n*END STEP\n", b->form, YOUNG);
}

typedef struct {
    pf_form_case fc;
    pf_form_membrane mb;
    pf_xblock w;
    int nn;
    double *x, *v, *m, *f, *fx;     /* fx: the end loads */
    int *fixed;                     /* per node: clamped */
} dr_state;

static void dr_open(dr_state *s, const beam *b)
{
    static char text[1 << 16];
    beam_text(b, text, sizeof text);
    memset(s, 0, sizeof *s);
    form_test_read("beam.inp", text, &s->fc);
    form_test_open(&s->fc, &s->mb, 64);
    assert_int_equal(pf_form_membrane_work(&s->mb, &s->w), 0);
    int nn = s->nn = s->fc.mesh.nnode;
    s->x = calloc(3 * (size_t)nn, sizeof(double)), s->v = calloc(3 * (size_t)nn, sizeof(double));
    s->f = calloc(3 * (size_t)nn, sizeof(double)), s->fx = calloc(3 * (size_t)nn, sizeof(double));
    s->m = calloc((size_t)nn, sizeof(double)), s->fixed = calloc((size_t)nn, sizeof(int));
    memcpy(s->x, s->fc.mesh.X, 3 * (size_t)nn * sizeof(double));
    for (int e = 0; e < s->mb.nelem; e++)
        for (int a = 0; a < 4; a++)
            s->m[s->fc.mesh.conn[4 * e + a]] += 0.25 * pf_form_membrane_mass(&s->mb, e);
    /* node indices follow the numbers (written in order) */
    for (int j = 0; j <= b->ny; j++) {
        int root = j * (b->nx + 1), tip = root + b->nx;
        double y = s->fc.mesh.X[3 * tip + 1];
        s->fixed[root] = 1;
        if (b->moment)      /* linear traction: its consistent loads, M = F H */
            s->fx[3 * tip] = (j == 0 || j == b->ny ? 1.0 : 0.0) * b->load / HGT * (y > 0 ? 1 : -1);
        else                /* uniform (the sum is what the beam sees) */
            s->fx[3 * tip + 1] = -b->load / b->ny * (j == 0 || j == b->ny ? 0.5 : 1.0);
    }
}

static void dr_close(dr_state *s)
{
    pf_xblock_free(&s->w);
    pf_form_membrane_close(&s->mb);
    pf_form_case_free(&s->fc);
    free(s->x), free(s->v), free(s->m), free(s->f), free(s->fx), free(s->fixed);
}

/* Internal forces at x moved with v over dt. */
static void internal(dr_state *s, double t, double dt)
{
    char err[1024];
    for (int b = 0; b < s->mb.nblocks; b++)
        assert_int_equal(pf_form_membrane_block(&s->mb, b, &s->w, s->x, s->v, t, dt, err,
                                                sizeof err), 0);
    memset(s->f, 0, 3 * (size_t)s->nn * sizeof(double));
    for (int e = 0; e < s->mb.nelem; e++)
        for (int a = 0; a < 4; a++)
            for (int i = 0; i < 3; i++)
                s->f[3 * s->fc.mesh.conn[4 * e + a] + i] += s->mb.fe[12 * e + 3 * a + i];
}

/* Dynamic relaxation: central differences with mass-proportional damping
 * c = 2 omega, omega from the Rayleigh quotient of the displacement (the
 * response is linear: f_int(u) = K u), until the out-of-balance force is
 * tol of the load.  Returns the tip's mean y displacement. */
static double dr_solve(dr_state *s, double tol, long *steps)
{
    pf_form_membrane_init_dt(&s->mb);
    double dt = INFINITY, fnorm = 0.0, c = 0.0, t = 0.0;
    for (int e = 0; e < s->mb.nelem; e++)
        dt = fmin(dt, 0.8 * s->mb.dte[e]);
    for (int q = 0; q < 3 * s->nn; q++)
        fnorm += s->fx[q] * s->fx[q];
    fnorm = sqrt(fnorm);
    long n;
    for (n = 0; n < 2000000; n++) {
        double res = 0.0, uku = 0.0, umu = 0.0;
        for (int k = 0; k < s->nn; k++)
            for (int i = 0; i < 3; i++) {
                int q = 3 * k + i;
                double r = s->fx[q] - s->f[q], u = s->x[q] - s->fc.mesh.X[q];
                if (s->fixed[k] || i == 2)
                    continue;
                res += r * r, uku += u * s->f[q], umu += u * u * s->m[k];
                s->v[q] = ((1.0 - 0.5 * c * dt) * s->v[q] + dt * r / s->m[k]) /
                          (1.0 + 0.5 * c * dt);
                s->x[q] += dt * s->v[q];
            }
        if (n > 10 && sqrt(res) < tol * fnorm)
            break;
        if (n % 50 == 0 && umu > 0.0 && uku > 0.0)
            c = 2.0 * sqrt(uku / umu);
        t += dt;
        internal(s, t, dt);
    }
    *steps = n;
    double tip = 0.0;
    int nt = 0;
    for (int k = 0; k < s->nn; k++)
        if (fabs(s->fc.mesh.X[3 * k] - LEN) < 1e-9)
            tip += s->x[3 * k + 1] - s->fc.mesh.X[3 * k + 1], nt++;
    return tip / nt;
}

/* tol: 1e-7 (its floor is ~1e-8, the rounding of the nodal forces) where
 * the answer is exact, 1e-5 where the discretisation error is > 1e-3. */
static double tip_deflection(const beam *b, double tol, long *steps)
{
    dr_state s;
    dr_open(&s, b);
    double d = dr_solve(&s, tol, steps);
    dr_close(&s);
    return d;
}

/* Pure moment on rectangles: exact for ENHANCED (to the relaxation's
 * residual, 1e-7 of the load), 0.005 G far too soft. */
static void test_pure_moment_rectangles(void **state)
{
    (void)state;
    double M = 1.0 / 6.0, exact = -M * LEN * LEN / (2.0 * YOUNG * INERTIA);
    static const int nx[] = {1, 4};
    for (int i = 0; i < 2; i++) {
        long n;
        beam b = {nx[i], 1, 0.0, "ENHANCED", 1, M};
        double d = tip_deflection(&b, 1e-7, &n);
        print_message("pure moment, %2d x 1 rectangles, ENHANCED: tip %.8e, M L^2 / 2EI "
                      "%.8e, error %.2e (%ld steps)\n", nx[i], d, exact,
                      fabs(d - exact) / fabs(exact), n);
        assert_true(fabs(d - exact) < 1e-5 * fabs(exact));
    }
    long n;
    beam b = {4, 1, 0.0, "STIFFNESS", 1, M};
    double d = tip_deflection(&b, 1e-5, &n);
    print_message("pure moment,  4 x 1 rectangles, STIFFNESS (0.005 G): tip %.6e = %.1f x "
                  "M L^2 / 2EI (%ld steps)\n", d, d / exact, n);
    assert_true(d / exact > 10.0);
}

/* Trapezoids (interior nodes shifted along x by +-0.1 dx, alternately, so
 * every element is a trapezoid of the same shape at every refinement): not
 * exact (the one-point element's centre gradient of the bending field has
 * a parasitic shear on a trapezoid, MacNeal's trapezoidal locking, O(h/H)^2
 * of the bending energy), converging; the observed order from successive
 * meshes, still rising towards 2 on these. */
static void test_pure_moment_trapezoids(void **state)
{
    (void)state;
    double M = 1.0 / 6.0, exact = -M * LEN * LEN / (2.0 * YOUNG * INERTIA), err[4];
    for (int i = 0; i < 4; i++) {
        long n;
        beam b = {4 << i, 1 << i, 0.1, "ENHANCED", 1, M};
        double d = tip_deflection(&b, 1e-5, &n);
        err[i] = fabs(d - exact) / fabs(exact);
        print_message("pure moment, %2d x %d trapezoids, ENHANCED: tip %.6e, error %.3e (%ld "
                      "steps)%s", b.nx, b.ny, d, err[i], n, i ? "" : "\n");
        if (i)
            print_message(", order %.2f\n", log(err[i - 1] / err[i]) / log(2.0));
    }
    assert_true(err[3] < err[2] && err[2] < err[1] && err[1] < err[0]);
    assert_true(log(err[2] / err[3]) / log(2.0) > 1.5);
}

/* End shear, two elements across: Timoshenko's tip deflection, the error
 * falling with the mesh. */
static void test_end_shear(void **state)
{
    (void)state;
    double P = 0.01, G = YOUNG / 2.0;
    double ref = -(P * LEN * LEN * LEN / (3.0 * YOUNG * INERTIA) +
                   P * LEN / (5.0 / 6.0 * G * HGT * 1.0)), err[3];
    static const int nx[] = {5, 10, 20};
    for (int i = 0; i < 3; i++) {
        long n;
        beam b = {nx[i], 2, 0.0, "ENHANCED", 0, P};
        double d = tip_deflection(&b, 1e-5, &n);
        err[i] = fabs(d - ref) / fabs(ref);
        print_message("end shear, %2d x 2 rectangles, ENHANCED: tip %.6e, Timoshenko %.6e, "
                      "difference %.3e (%ld steps)\n", nx[i], d, ref, err[i], n);
    }
    assert_true(err[2] < err[1] && err[1] < err[0] && err[2] < 0.01);
}

static const double SX[4] = {-1, 1, 1, -1}, SY[4] = {-1, -1, 1, 1}, H[4] = {1, -1, 1, -1};

/* Reference gradients and gamma of the quadrilateral X (section axes), as
 * form_membrane.c builds them. */
static void reference(const double X[4][2], double dn[8], double gam[4])
{
    double J[2][2] = {{0, 0}, {0, 0}}, hx = 0, hy = 0;
    for (int a = 0; a < 4; a++)
        for (int i = 0; i < 2; i++)
            J[i][0] += X[a][i] * 0.25 * SX[a], J[i][1] += X[a][i] * 0.25 * SY[a];
    double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    for (int a = 0; a < 4; a++) {
        dn[2 * a] = (J[1][1] * 0.25 * SX[a] - J[1][0] * 0.25 * SY[a]) / det;
        dn[2 * a + 1] = (-J[0][1] * 0.25 * SX[a] + J[0][0] * 0.25 * SY[a]) / det;
        hx += H[a] * X[a][0], hy += H[a] * X[a][1];
    }
    for (int a = 0; a < 4; a++)
        gam[a] = 0.25 * (H[a] - hx * dn[2 * a] - hy * dn[2 * a + 1]);
}

/* The turned energy and forces at x, G and q from the section's gradients
 * dn as the warp measure forms them. */
static double turned(const double x[4][3], const double dn[8], const double gam[4],
                     const double cs[2], const double dnr[8], const double k[2], double f[4][3])
{
    double G[2][3] = {{0, 0, 0}, {0, 0, 0}}, q[3] = {0, 0, 0};
    for (int a = 0; a < 4; a++)
        for (int i = 0; i < 3; i++) {
            G[0][i] += x[a][i] * dn[2 * a], G[1][i] += x[a][i] * dn[2 * a + 1];
            q[i] += x[a][i] * gam[a];
        }
    return pf_form_hg_enhanced_turned((const double (*)[3])G, cs, q, gam, dnr, k, f);
}

/* A distorted element (section axes), deformed by F3 plus an hourglass
 * displacement with a normal part. */
static void deformed(const double X[4][2], double x[4][3])
{
    const double F3[3][2] = {{1.2, 0.3}, {-0.1, 0.9}, {0.4, 0.2}};
    const double hgv[3] = {0.7, -0.4, 0.9};
    for (int a = 0; a < 4; a++)
        for (int i = 0; i < 3; i++)
            x[a][i] = F3[i][0] * X[a][0] + F3[i][1] * X[a][1] + hgv[i] * H[a];
}

/* The forces are the gradient of W: central differences on a distorted
 * element, stretched, sheared, warped and tilted out of its plane. */
static void test_force_gradient(void **state)
{
    (void)state;
    const double X[4][2] = {{0, 0}, {12, 1}, {11, 9}, {-1, 8}};
    double dn[8], gam[4], k[2] = {3.0, 5.0}, x[4][3], f[4][3], g[4][3];
    reference(X, dn, gam);
    deformed(X, x);
    double worst = 0.0, fmaxabs = 0.0;
    pf_form_hg_enhanced_force(x, gam, dn, k, f);
    for (int a = 0; a < 4; a++)
        for (int i = 0; i < 3; i++) {
            double e = 1e-6, w[2];
            for (int s = 0; s < 2; s++) {
                double y[4][3];
                memcpy(y, x, sizeof y);
                y[a][i] += s ? e : -e;
                w[s] = pf_form_hg_enhanced_force(y, gam, dn, k, g);
            }
            double d = (w[1] - w[0]) / (2.0 * e);
            worst = fmax(worst, fabs(d - f[a][i]));
            fmaxabs = fmax(fmaxabs, fabs(f[a][i]));
        }
    print_message("forces vs dW/dx by central differences: %.2e of %.3g\n", worst, fmaxabs);
    assert_true(worst < 1e-7 * fmaxabs);
}

/* The control as a case file sets it: HOURGLASS=ENHANCED reaches the
 * element, Ebar from the packaging call is the uniaxial modulus E also for
 * nu = 0.3 (C11 - C12^2 / C22 of plane stress), and k_1 = k_2 = (4/3) E h0
 * A0 sum_a (dN_a/dX_J)^2 = (4/3) 1000 x 100 x 0.01 for a 10 x 10 square. */
static void test_enhanced_input(void **state)
{
    (void)state;
    const char *text = "*NODE\n 1, 0, 0\n 2, 10, 0\n 3, 10, 10\n 4, 0, 10\n"
                       "*ELEMENT, TYPE=M3D4R, ELSET=B\n 1, 1, 2, 3, 4\n"
                       "*SECTION CONTROLS, NAME=HG, HOURGLASS=ENHANCED\n"
                       "*MEMBRANE SECTION, ELSET=B, MATERIAL=PF_ISO_X, CONTROLS=HG\n 1.0\n"
                       "*MATERIAL, NAME=PF_ISO_X\n*DENSITY\n 1e-9\n"
                       "*USER MATERIAL, CONSTANTS=2\n 1000., 0.3\n"
                       "*STEP\n*DYNAMIC, EXPLICIT\n , 1e-4\n*END STEP\n";
    pf_form_case fc;
    form_test_read("hg.inp", text, &fc);
    pf_form_membrane mb;
    form_test_open(&fc, &mb, 4);
    assert_true(fc.sec[0].hg.enhanced && !fc.sec[0].hg.viscous);
    double want = 4.0 / 3.0 * 1000.0 * 100.0 * 0.01;
    print_message("ENHANCED, PF_ISO E = 1000, nu = 0.3: Ebar = %.12g, %.12g; k = %.12g, %.12g "
                  "(%.12g)\n", fc.matl[0].ebar[0], fc.matl[0].ebar[1], mb.kenh[0], mb.kenh[1],
                  want);
    for (int J = 0; J < 2; J++) {
        assert_float_equal(fc.matl[0].ebar[J], 1000.0, 1e-9 * 1000.0);
        assert_float_equal(mb.kenh[J], want, 1e-9 * want);
    }
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
}

static void test_turned_gradient(void **state)
{
    (void)state;
    /* a distorted element whose xi direction is x, turned by 30 deg in the
     * section's axes */
    const double X0[4][2] = {{0, 0}, {12, -1}, {11, 9}, {-1, 8}};
    double X[4][2], c30 = cos(M_PI / 6.0), s30 = sin(M_PI / 6.0);
    for (int a = 0; a < 4; a++)
        X[a][0] = c30 * X0[a][0] - s30 * X0[a][1], X[a][1] = s30 * X0[a][0] + c30 * X0[a][1];
    double dn[8], gam[4], cs[2], dnr[8], dn0[8], gam0[4];
    reference(X, dn, gam);
    reference(X0, dn0, gam0);
    pf_form_hg_axes(dn, cs, dnr);
    /* the axes found are its xi direction's, so dnr is X0's gradients */
    double th = atan2(cs[1], cs[0]) * 180.0 / M_PI, dd = 0;
    for (int j = 0; j < 8; j++)
        dd = fmax(dd, fabs(dnr[j] - dn0[j]));
    print_message("axes of the element at 30 deg: theta = %.15g deg, gradients along them "
                  "%.1e off the unturned element's\n", th, dd);
    assert_float_equal(th, 30.0, 1e-12);
    assert_true(dd < 1e-15);
    double k[2] = {3.0, 5.0}, x[4][3], f[4][3], g[4][3], y[4][3];
    deformed(X, x);
    double W = turned((const double (*)[3])x, dn, gam, cs, dnr, k, f), worst = 0, fmaxabs = 0;
    for (int a = 0; a < 4; a++)
        for (int i = 0; i < 3; i++) {
            double e = 1e-6, w[2];
            for (int s = 0; s < 2; s++) {
                memcpy(y, x, sizeof y);
                y[a][i] += s ? e : -e;
                w[s] = turned((const double (*)[3])y, dn, gam, cs, dnr, k, g);
            }
            worst = fmax(worst, fabs((w[1] - w[0]) / (2.0 * e) - f[a][i]));
            fmaxabs = fmax(fmaxabs, fabs(f[a][i]));
        }
    /* the turned G is the G of the gradients along the element's axes */
    double W2 = pf_form_hg_enhanced_force((const double (*)[3])x, gam, dnr, k, g), df = 0;
    for (int a = 0; a < 4; a++)
        for (int i = 0; i < 3; i++)
            df = fmax(df, fabs(g[a][i] - f[a][i]));
    print_message("turned forces vs dW/dx by central differences: %.2e of %.3g; against the "
                  "kernel on the turned gradients: W %.2e of %.4g, f %.2e\n", worst, fmaxabs,
                  fabs(W2 - W), W, df);
    assert_true(worst < 1e-7 * fmaxabs);
    assert_true(fabs(W2 - W) < 1e-12 * W && df < 1e-12 * fmaxabs);
}

/* Along the section's axes to rounding, or turned by exactly 90 deg (eta
 * along the section's 1): the section's axes, and every answer the same
 * bits as the kernel without the turn. */
static void test_aligned_unchanged(void **state)
{
    (void)state;
    const double R[2][4][2] = {{{0, 0}, {12, 1e-12}, {12, 8}, {0, 8}},
                               {{0, 0}, {0, 12}, {-8, 12}, {-8, 0}}};
    for (int r = 0; r < 2; r++) {
        double dn[8], gam[4], cs[2], dnr[8], k[2] = {3.0, 5.0}, x[4][3], f0[4][3], f1[4][3];
        reference(R[r], dn, gam);
        pf_form_hg_axes(dn, cs, dnr);
        assert_true(cs[0] == 1.0 && cs[1] == 0.0);
        assert_memory_equal(dnr, dn, sizeof dn);
        const double C[2][2] = {{50002.0, 1.0}, {1.0, 2.0}}, ebar[2] = {50001.5, 1.99998};
        double eax[2];
        assert_int_equal(pf_form_hg_axis_moduli(C, 0.5, ebar, cs, eax), 0);
        assert_memory_equal(eax, ebar, sizeof eax);
        deformed(R[r], x);
        double G[2][3] = {{0, 0, 0}, {0, 0, 0}}, q[3] = {0, 0, 0};
        for (int a = 0; a < 4; a++)
            for (int i = 0; i < 3; i++) {
                G[0][i] += x[a][i] * dn[2 * a], G[1][i] += x[a][i] * dn[2 * a + 1];
                q[i] += x[a][i] * gam[a];
            }
        double W0 = pf_form_hg_enhanced_fibres((const double (*)[3])G, q, gam, dn, k, f0);
        double W1 = pf_form_hg_enhanced_turned((const double (*)[3])G, cs, q, gam, dnr, k, f1);
        assert_memory_equal(&W0, &W1, sizeof W0);
        assert_memory_equal(f0, f1, sizeof f0);
    }
    print_message("along the section's axes (a node 1e-12 off, and turned by 90 deg): the "
                  "section's axes, gradients, moduli, W and forces bit for bit\n");
}

/* Three 10 x 10 squares, h0 = 1: the woven fabric and the UD tape under a
 * 45 deg orientation, the fabric without one. */
static const char *const CASE =
    "*NODE\n 1, 0, 0\n 2, 10, 0\n 3, 10, 10\n 4, 0, 10\n"
    " 5, 20, 0\n 6, 30, 0\n 7, 30, 10\n 8, 20, 10\n"
    " 9, 40, 0\n 10, 50, 0\n 11, 50, 10\n 12, 40, 10\n"
    "*ELEMENT, TYPE=M3D4R, ELSET=W45\n 1, 1, 2, 3, 4\n"
    "*ELEMENT, TYPE=M3D4R, ELSET=U45\n 2, 5, 6, 7, 8\n"
    "*ELEMENT, TYPE=M3D4R, ELSET=W0\n 3, 9, 10, 11, 12\n"
    "*ORIENTATION, NAME=O45, SYSTEM=RECTANGULAR, DEFINITION=COORDINATES\n"
    " 1., 0., 0., 0., 1., 0.\n 3, 45.\n"
    "*SECTION CONTROLS, NAME=HG, HOURGLASS=ENHANCED\n"
    "*MEMBRANE SECTION, ELSET=W45, MATERIAL=PF_WOVEN_GLASS_PP, ORIENTATION=O45, CONTROLS=HG\n"
    " 1.0\n"
    "*MEMBRANE SECTION, ELSET=U45, MATERIAL=PF_UD_TAPE, ORIENTATION=O45, CONTROLS=HG\n 1.0\n"
    "*MEMBRANE SECTION, ELSET=W0, MATERIAL=PF_WOVEN_GLASS_PP, CONTROLS=HG\n 1.0\n"
    "*MATERIAL, NAME=PF_WOVEN_GLASS_PP\n*DENSITY\n 2.53e-09,\n*USER MATERIAL, CONSTANTS=13\n"
    " 35400., 35400., 0., 1., 1., 0., 90., 0.051,\n -0.83, 6.1275, -12.0972, 8.48, 0.\n"
    "*DEPVAR\n 6,\n"
    "*MATERIAL, NAME=PF_UD_TAPE\n*DENSITY\n 1.5e-09,\n*USER MATERIAL, CONSTANTS=7\n"
    " 50000., 0.5, 0.01, 0.001, 2., 0.4, 0.\n*DEPVAR\n 8,\n"
    "*STEP\n*DYNAMIC, EXPLICIT\n , 1e-4\n*END STEP\n";

/* 1 / S'(45 deg) = 4 / (S11 + S22 + 2 S12 + 1 / G) from the packaging call's
 * moduli (S11 = 1 / Ebar_1, S22 = 1 / Ebar_2 for any C). */
static double ebar45(const pf_form_matl *ml)
{
    const double (*C)[2] = (const double (*)[2])ml->tangent;
    double s12 = -0.5 * (C[0][1] + C[1][0]) / (C[0][0] * C[1][1] - C[0][1] * C[1][0]);
    return 4.0 / (1.0 / ml->ebar[0] + 1.0 / ml->ebar[1] + 2.0 * s12 + 1.0 / ml->shear);
}

/* The host's W of element e with its nodes moved by d h_a along u (global). */
static double mode_energy(pf_form_case *fc, pf_form_membrane *mb, pf_xblock *w, int e,
                          const double u[3], double d)
{
    int nn = fc->mesh.nnode;
    double x[36], v[36] = {0};
    assert_true(nn == 12);
    memcpy(x, fc->mesh.X, 3 * (size_t)nn * sizeof(double));
    for (int a = 0; a < 4; a++)
        for (int i = 0; i < 3; i++)
            x[3 * fc->mesh.conn[4 * e + a] + i] += d * H[a] * u[i];
    char err[1024];
    for (int b = 0; b < mb->nblocks; b++)
        assert_int_equal(pf_form_membrane_block(mb, b, w, x, v, 1e-6, 1e-6, err, sizeof err), 0);
    return mb->wenh[e];
}

static void test_host_45(void **state)
{
    (void)state;
    pf_form_case fc;
    form_test_read("axes.inp", CASE, &fc);
    pf_form_membrane mb;
    form_test_open(&fc, &mb, 4);
    pf_xblock w;
    assert_int_equal(pf_form_membrane_work(&mb, &w), 0);
    /* nominal: the fabric's 4 / (1/E1 + 1/E2 + 1/c0) (nu12 = 0); the tape's
     * C = [[Ef + 4G, 2G], [2G, 4G]] (incompressible matrix, G) */
    double Ef = 50000.0, G = 0.5, Cu[2][2] = {{Ef + 4 * G, 2 * G}, {2 * G, 4 * G}};
    double du = Cu[0][0] * Cu[1][1] - Cu[0][1] * Cu[1][0];
    double nominal[2] = {4.0 / (2.0 / 35400.0 + 1.0 / 0.051),
                         4.0 / ((Cu[1][1] + Cu[0][0] - 2.0 * Cu[0][1]) / du + 1.0 / G)};
    for (int e = 0; e < 2; e++) {
        const pf_form_matl *ml = &fc.matl[fc.sec[e].mat];
        const double *cs = mb.hgax + 2 * e, *E = mb.E + 9 * e;
        double th = atan2(cs[1], cs[0]) * 180.0 / M_PI, eb = ebar45(ml);
        double want = 4.0 / 3.0 * eb * 1.0 * 100.0 * 0.01;     /* sum_a (dN/dX_K)^2 = 4 / 400 */
        /* the element's axes, global: the section's turned by theta */
        double u[2][3];
        for (int i = 0; i < 3; i++) {
            u[0][i] = cs[0] * E[i] + cs[1] * E[3 + i];
            u[1][i] = -cs[1] * E[i] + cs[0] * E[3 + i];
        }
        double d = 1e-3, W[2];
        for (int K = 0; K < 2; K++)
            W[K] = mode_energy(&fc, &mb, &w, e, u[K], d);
        print_message("%s at 45 deg: axes at theta = %.12g deg; Ebar along them %.9g (nominal "
                      "%.9g, fibre %.9g); k %.9g %.9g (want %.9g); W of d = 1e-3 along each "
                      "%.9e %.9e (1/2 k d^2 %.9e)\n", ml->mat->name, th, eb, nominal[e],
                      ml->ebar[0], mb.kenh[2 * e], mb.kenh[2 * e + 1], want, W[0], W[1],
                      0.5 * want * d * d);
        assert_float_equal(fabs(th), 45.0, 1e-9);
        assert_float_equal(eb, nominal[e], 1e-4 * nominal[e]);
        for (int K = 0; K < 2; K++) {
            assert_float_equal(mb.kenh[2 * e + K], want, 1e-12 * want);
            assert_float_equal(W[K], 0.5 * want * d * d, 1e-9 * 0.5 * want * d * d);
        }
    }
    assert_float_equal(ebar45(&fc.matl[fc.sec[1].mat]), 1.6, 1e-4);
    /* without the orientation: the section's axes and moduli, k as before */
    const pf_form_matl *ml = &fc.matl[fc.sec[2].mat];
    double k0[2];
    pf_form_hg_enhanced_k(mb.dn + 16, 1.0, mb.area0[2], ml->ebar, 1.0, k0);
    assert_true(mb.hgax[4] == 1.0 && mb.hgax[5] == 0.0);
    assert_memory_equal(mb.kenh + 4, k0, sizeof k0);
    print_message("%s along the axes: k %.9g %.9g, the section's as before, bit for bit\n",
                  ml->mat->name, mb.kenh[4], mb.kenh[5]);
    pf_xblock_free(&w);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
}

/* A material whose packaging call shows a negative shear stiffness (the
 * fabric with G12 = c0 = -0.01 MPa, *HOURGLASS STIFFNESS given) has no
 * positive modulus across the fibres: along the section's axes ENHANCED
 * still has its Ebar, at 45 deg it is an error naming the element, the
 * material and the angle. */
static void test_axes_no_shear(void **state)
{
    (void)state;
    char text[2048], err[1024];
    for (int turned = 0; turned < 2; turned++) {
        snprintf(text, sizeof text,
                 "*NODE\n 1, 0, 0\n 2, 10, 0\n 3, 10, 10\n 4, 0, 10\n"
                 "*ELEMENT, TYPE=M3D4R, ELSET=B\n 7, 1, 2, 3, 4\n"
                 "*ORIENTATION, NAME=O45, SYSTEM=RECTANGULAR, DEFINITION=COORDINATES\n"
                 " 1., 0., 0., 0., 1., 0.\n 3, 45.\n"
                 "*SECTION CONTROLS, NAME=HG, HOURGLASS=ENHANCED\n"
                 "*MEMBRANE SECTION, ELSET=B, MATERIAL=PF_WOVEN_NEG_G, CONTROLS=HG%s\n 1.0\n"
                 "*HOURGLASS STIFFNESS\n 1.\n"
                 "*MATERIAL, NAME=PF_WOVEN_NEG_G\n*DENSITY\n 2.53e-09,\n"
                 "*USER MATERIAL, CONSTANTS=13\n 35400., 35400., 0., 1., 1., 0., 90., -0.01,\n"
                 " 0., 0., 0., 0., 0.\n*DEPVAR\n 6,\n"
                 "*STEP\n*DYNAMIC, EXPLICIT\n , 1e-4\n*END STEP\n",
                 turned ? ", ORIENTATION=O45" : "");
        pf_form_case fc;
        form_test_read("negative_g.inp", text, &fc);
        pf_form_membrane mb;
        int rc = pf_form_membrane_open(&mb, &fc.mesh, fc.sec, fc.matl, fc.nmat, 4, err,
                                       sizeof err);
        print_message("%s: %s\n", turned ? "at 45 deg" : "along the axes", rc ? err : "opens");
        if (turned) {
            assert_int_not_equal(rc, 0);
            assert_non_null(strstr(err, "element 7"));
            assert_non_null(strstr(err, "PF_WOVEN_NEG_G"));
            assert_non_null(strstr(err, "along the element's axes"));
        } else {
            assert_int_equal(rc, 0);
            pf_form_membrane_close(&mb);
        }
        pf_form_case_free(&fc);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_enhanced_input),
        cmocka_unit_test(test_force_gradient),
        cmocka_unit_test(test_pure_moment_rectangles),
        cmocka_unit_test(test_pure_moment_trapezoids),
        cmocka_unit_test(test_end_shear),
        cmocka_unit_test(test_turned_gradient),
        cmocka_unit_test(test_aligned_unchanged),
        cmocka_unit_test(test_host_45),
        cmocka_unit_test(test_axes_no_shear),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
