/* PF_BEND_MAXWELL through ugens_ / vugens_ and its branch kernel:
 * - linear branches: constant rate from rest and relaxation against the
 *   closed forms of docs/verification.md section 8 (exact integrator: error at
 *   rounding level for every increment size), a sinusoidal curvature (closed
 *   form; the measured order is that of the piecewise-linear load path, 2),
 *   no oscillation after a rate step however stiff the branch;
 * - sinh-law branches (n < 0 and 0 < n < 1): against SUNDIALS CVODE (BDF,
 *   rtol 1e-10) on the branch ODE dy/dt = w K (kappa rate - y / (w K tau(s)))
 *   for ramps, holds and rate steps, one and three components, with the
 *   observed convergence order; robustness of the kernel at s -> 0. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#include <cmocka.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "laws/bending/bend.h"
#include "tests/support/check.h"
#include "tests/test_bend_harness.h"

static const double T0 = 0.2;
#define S3 (T0 * T0 * T0 / 12.0)

typedef struct {
    double E, A, m, n;
} branch;

static int mx_props(double *p, double kT, double kS, double E0, int nb, const branch *b)
{
    int k = bh_common(p, T0, 0, kT, kS, 0.0);
    p[k++] = E0, p[k++] = nb;
    for (int i = 0; i < nb; i++)
        p[k++] = b[i].E, p[k++] = b[i].A, p[k++] = b[i].m, p[k++] = b[i].n;
    return k;
}

/* A curvature history: segments of constant rate (tensor components). */
typedef struct {
    double t_end, rate[3];
} seg;

/* Runs the history through ugens_ with nper increments per unit time,
 * recording the branch-1 moment (SDV 4..6) and M (FORCE 4..6) at the ends of
 * the segments. */
static void run_ugens(const double *p, int np, const seg *sg, int nseg, int nper,
                      const double pre[3], double (*yb)[3], double (*mt)[3])
{
    bh_ugens u;
    bh_ugens_init(&u, "PF_BEND_MAXWELL", p, np);
    bh_ugens_bend(&u, pre, 0.0, NULL); /* DTIME = 0: the instantaneous (elastic) response */
    double t = 0.0;
    for (int j = 0; j < nseg; j++) {
        int n = (int)lround((sg[j].t_end - t) * nper);
        double dt = (sg[j].t_end - t) / n;
        for (int i = 0; i < n; i++) {
            double dk[3] = {sg[j].rate[0] * dt, sg[j].rate[1] * dt, sg[j].rate[2] * dt};
            bh_ugens_bend(&u, dk, dt, NULL);
        }
        t = sg[j].t_end;
        for (int c = 0; c < 3; c++)
            yb[j][c] = u.statev[3 + c], mt[j][c] = u.force[3 + c];
    }
}

/* ---- linear branches: closed forms ---- */

static void test_linear_constant_rate_and_relaxation(void **state)
{
    (void)state;
    const branch b[2] = {{100.0, 50.0, 0.0, 0.0}, {30.0, 300.0, 0.0, 0.0}};
    const double E0 = 10.0, r = 0.05, T1 = 1.0, T2 = 3.0;
    double p[40];
    int np = mx_props(p, 1.0, 1.0, E0, 2, b);
    const int ns[4] = {10, 40, 160, 640};
    for (int q = 0; q < 4; q++) {
        bh_ugens u;
        bh_vugens v;
        bh_ugens_init(&u, "PF_BEND_MAXWELL", p, np);
        bh_vugens_init(&v, "PF_BEND_MAXWELL", p, np, 1);
        double dt = T1 / ns[q], err = 0.0, t = 0.0;
        int n = (int)lround(T2 / dt);
        for (int i = 1; i <= n; i++) {
            t = i * dt;
            int ramp = t <= T1 + 1e-12;
            double dk[3] = {ramp ? r * dt : 0.0, 0, 0};
            bh_ugens_bend(&u, dk, dt, NULL);
            bh_vugens_bend(&v, dk, dt);
            double ref = E0 * S3 * r * (ramp ? t : T1);
            for (int k = 0; k < 2; k++) {
                double tau = b[k].A / b[k].E, C = b[k].A * S3;
                double m1 = C * r * (1.0 - exp(-(ramp ? t : T1) / tau));
                ref += ramp ? m1 : m1 * exp(-(t - T1) / tau);
            }
            err = fmax(err, fabs(u.force[3] - ref) / fabs(ref));
            PF_ASSERT_NEAR(bh_vm(&v, 0, 0), ref, 1e-12 * fabs(ref));
        }
        print_message("linear Maxwell, ramp + relaxation, dt = %.5g: max rel error %.3e\n", dt,
                      err);
        assert_true(err < 1e-12); /* exact integrator: rounding only */
    }
}

/* kappa = k0 sin(w t): M_i = C_i k0 w / (1 + w^2 tau^2) (cos wt + w tau sin wt - e^(-t/tau)).
 * The increments carry the chord of kappa, so the error is that of the
 * piecewise-linear path: order 2. */
static void test_linear_sinusoid_order(void **state)
{
    (void)state;
    const branch b[1] = {{100.0, 50.0, 0.0, 0.0}};
    const double E0 = 10.0, k0 = 0.1, w = 3.0, T = 2.0, tau = 0.5, C = 50.0 * S3;
    double p[40];
    int np = mx_props(p, 1.0, 1.0, E0, 1, b);
    double errs[6];
    for (int q = 0; q < 6; q++) {
        int n = 20 << q;
        double dt = T / n, err = 0.0;
        bh_ugens u;
        bh_ugens_init(&u, "PF_BEND_MAXWELL", p, np);
        for (int i = 1; i <= n; i++) {
            double t = i * dt;
            double dk[3] = {k0 * (sin(w * t) - sin(w * (t - dt))), 0, 0};
            bh_ugens_bend(&u, dk, dt, NULL);
            double ref = C * k0 * w / (1 + w * w * tau * tau) *
                         (cos(w * t) + w * tau * sin(w * t) - exp(-t / tau));
            err = fmax(err, fabs(u.statev[3] - ref));
        }
        errs[q] = err / (C * k0 * w);
        if (q > 0)
            print_message("sinusoid: dt = %.4g, max error / (C k0 w) = %.3e, order %.3f\n", dt,
                          errs[q], log2(errs[q - 1] / errs[q]));
    }
    for (int q = 1; q < 6; q++) {
        double order = log2(errs[q - 1] / errs[q]);
        assert_true(order > 1.9 && order < 2.1);
    }
    assert_true(errs[5] < 1e-5);
}

/* A branch with tau = 1e-4 s driven by dt = 0.01 s through a step in rate:
 * the branch moment is C r (1 - e^(-t/tau)) at every increment end, without
 * a change of sign (the trapezoidal rule of Doerr et al. 2017, Eq. 26, would give the factor
 * (1 - dt/2tau)/(1 + dt/2tau) = -0.98 per increment). */
static void test_stiff_branch_no_oscillation(void **state)
{
    (void)state;
    const branch b[1] = {{100.0, 0.01, 0.0, 0.0}};
    double p[40];
    int np = mx_props(p, 1.0, 1.0, 0.0, 1, b);
    bh_ugens u;
    bh_ugens_init(&u, "PF_BEND_MAXWELL", p, np);
    const double C = 0.01 * S3, tau = 1e-4, dt = 0.01;
    const double rates[3] = {0.1, 0.5, 0.0};
    for (int j = 0; j < 3; j++)
        for (int i = 1; i <= 10; i++) {
            double dk[3] = {rates[j] * dt, 0, 0};
            bh_ugens_bend(&u, dk, dt, NULL);
            /* The exact value is C r up to e^(-100) of the previous rate. */
            PF_ASSERT_NEAR(u.force[3], C * rates[j], 1e-12 * C);
            assert_true(u.force[3] >= 0.0);
        }
    (void)tau;
}

/* ---- sinh law: CVODE reference ---- */

typedef struct {
    branch b;
    double K, c, w[3], rate[3];
} ode;

static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *data)
{
    (void)t;
    const ode *o = data;
    double *Y = N_VGetArrayPointer(y), *D = N_VGetArrayPointer(ydot);
    double sig = o->c * sqrt(Y[0] * Y[0] + Y[1] * Y[1] + 2.0 * Y[2] * Y[2]);
    /* E / eta(sig) = (E/A) sinh(m sig)^(-n); the flow term (E/eta) y -> 0 at
     * y = 0 for n < 1. */
    double g = sig > 0.0 ? o->b.E / o->b.A * pow(sinh(o->b.m * sig), -o->b.n) : 0.0;
    for (int c = 0; c < 3; c++)
        D[c] = o->w[c] * o->K * o->rate[c] - (sig > 0.0 ? g * Y[c] : 0.0);
    return 0;
}

/* CVODE (BDF, dense Newton, rtol 1e-10) over the segments, restarted at each
 * change of rate; the branch moment at the segment ends. */
static void cvode_reference(const branch *b, const double w[3], const seg *sg, int nseg,
                            const double pre[3], double (*yref)[3])
{
    SUNContext ctx;
    assert_int_equal(SUNContext_Create(NULL, &ctx), 0);
    N_Vector y = N_VNew_Serial(3, ctx);
    ode o = {*b, b->E * S3, 6.0 / (T0 * T0), {w[0], w[1], w[2]}, {0, 0, 0}};
    for (int c = 0; c < 3; c++) /* the instantaneous response to the preload */
        N_VGetArrayPointer(y)[c] = w[c] * o.K * pre[c];
    void *mem = CVodeCreate(CV_BDF, ctx);
    assert_int_equal(CVodeInit(mem, rhs, 0.0, y), CV_SUCCESS);
    assert_int_equal(CVodeSStolerances(mem, 1e-10, 1e-18), CV_SUCCESS);
    SUNMatrix A = SUNDenseMatrix(3, 3, ctx);
    SUNLinearSolver LS = SUNLinSol_Dense(y, A, ctx);
    assert_int_equal(CVodeSetLinearSolver(mem, LS, A), CV_SUCCESS);
    assert_int_equal(CVodeSetUserData(mem, &o), CV_SUCCESS);
    assert_int_equal(CVodeSetMaxNumSteps(mem, 1000000), CV_SUCCESS);
    double t = 0.0;
    for (int j = 0; j < nseg; j++) {
        for (int c = 0; c < 3; c++)
            o.rate[c] = sg[j].rate[c];
        assert_int_equal(CVodeReInit(mem, t, y), CV_SUCCESS);
        assert_int_equal(CVodeSetStopTime(mem, sg[j].t_end), CV_SUCCESS);
        double tret;
        assert_true(CVode(mem, sg[j].t_end, y, &tret, CV_NORMAL) >= 0);
        t = sg[j].t_end;
        double *Y = N_VGetArrayPointer(y);
        for (int c = 0; c < 3; c++)
            yref[j][c] = Y[c];
    }
    CVodeFree(&mem);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    N_VDestroy(y);
    SUNContext_Free(&ctx);
}

/* Kernel vs CVODE at increasing resolution (10 * 2^q increments per second,
 * q = 0..nq-1): the branch moment at every segment end, error relative to the
 * largest reference moment.  The observed orders of the levels q >= qmin
 * must lie in [lo, hi]; returns the finest error. */
static double sinh_case(const char *label, const branch *b, double kT, double kS, const seg *sg,
                        int nseg, const double pre[3], int nq, int qmin, double lo, double hi)
{
    const double w[3] = {1.0, 1.0 / kT, 2.0 / kS};
    double yref[8][3], yb[8][3], mt[8][3], p[40];
    cvode_reference(b, w, sg, nseg, pre, yref);
    int np = mx_props(p, kT, kS, 5.0, 1, b);
    double scale = 0.0;
    for (int j = 0; j < nseg; j++)
        for (int c = 0; c < 3; c++)
            scale = fmax(scale, fabs(yref[j][c]));
    double errs[10];
    pf_abqerr_reset();
    for (int q = 0; q < nq; q++) {
        run_ugens(p, np, sg, nseg, 10 << q, pre, yb, mt);
        double e = 0.0;
        for (int j = 0; j < nseg; j++)
            for (int c = 0; c < 3; c++)
                e = fmax(e, fabs(yb[j][c] - yref[j][c]));
        errs[q] = e / scale;
        if (q > 0)
            print_message("%s: dt = 1/%d s, max rel error vs CVODE %.3e, order %.3f\n", label,
                          10 << q, errs[q], log2(errs[q - 1] / errs[q]));
    }
    assert_false(pf_abqerr_failed());
    for (int q = qmin; q < nq; q++) {
        double order = log2(errs[q - 1] / errs[q]);
        if (!(order >= lo && order <= hi)) {
            print_error("%s: order %.3f at q = %d outside [%.2f, %.2f]\n", label, order, q, lo,
                        hi);
            fail();
        }
    }
    return errs[nq - 1];
}

/* Ramp, step up in rate, hold, reverse ramp (rad/(mm s)). */
static const seg hist1[4] = {
    {0.5, {0.2, 0, 0}}, {1.0, {1.0, 0, 0}}, {2.0, {0, 0, 0}}, {2.5, {-0.6, 0, 0}}};
/* Three components, rates stepping independently (single components change
 * sign; the invariant is zero only at the start unless the last segment is run). */
static const seg hist3[4] = {{0.5, {0.3, -0.2, 0.1}},
                             {1.0, {1.0, 0.1, -0.3}},
                             {2.0, {0, 0, 0}},
                             {2.5, {-0.6, 0.4, 0.2}}};

/* Ramp, step up in rate, hold (the branch stress stays positive). */
static const seg hist_up[3] = {{0.5, {0.2, 0, 0}}, {1.0, {1.0, 0, 0}}, {2.0, {0, 0, 0}}};
static const double no_pre[3] = {0, 0, 0}, pre1[3] = {0.05, 0, 0};

/* n < 0: viscosity -> inf at zero stress, s/eta(s) smooth: order 2 throughout,
 * agreement 1e-7 at 2560 increments per second. */
static void test_sinh_negative_n_vs_cvode(void **state)
{
    (void)state;
    const branch b = {50.0, 50.0, 0.5, -0.5}, b2 = {50.0, 20.0, 1.0, -2.0};
    double e[3];
    e[0] = sinh_case("sinh n=-0.5, 1 comp", &b, 1.0, 1.0, hist1, 4, no_pre, 9, 1, 1.9, 2.1);
    e[1] = sinh_case("sinh n=-0.5, 3 comp", &b, 2.0, 3.0, hist3, 4, no_pre, 9, 1, 1.9, 2.1);
    e[2] = sinh_case("sinh n=-2, 1 comp", &b2, 1.0, 1.0, hist1, 4, no_pre, 9, 1, 1.9, 2.1);
    for (int i = 0; i < 3; i++)
        assert_true(e[i] < 1e-6);
}

/* 0 < n < 1: s/eta(s) ~ s^(1-n) is not differentiable at s = 0.
 * - Preloaded (DTIME = 0 increment) and loaded so that s stays > 0: order 2.
 * - From rest: near t = 0 the solution is y = a t - b t^(2-n), whose third
 *   derivative ~ t^(-1-n) makes the local errors sum to O(dt^(2-n)): order
 *   1.5 for n = 0.5 (measured 1.87 at coarse steps falling to 1.62 at 1/2560 s).
 * - Through zero stress (reverse ramp): the same singularity at the crossing;
 *   convergence without a clean order (measured and reported only). */
static void test_sinh_positive_n_vs_cvode(void **state)
{
    (void)state;
    const branch b = {50.0, 50.0, 0.5, 0.5};
    double e0 = sinh_case("sinh n=+0.5, preloaded", &b, 1.0, 1.0, hist_up, 3, pre1, 9, 1, 1.9,
                          2.1);
    assert_true(e0 < 1e-6);
    /* Pre-asymptotic orders lie between 2 and the asymptotic 2 - n = 1.5. */
    sinh_case("sinh n=+0.5, from rest", &b, 1.0, 1.0, hist_up, 3, no_pre, 9, 1, 1.45, 2.05);
    sinh_case("sinh n=+0.5, 3 comp, from rest", &b, 2.0, 3.0, hist3, 3, no_pre, 9, 1, 1.45,
              2.05);
    double ez = sinh_case("sinh n=+0.5, through zero", &b, 1.0, 1.0, hist1, 4, no_pre, 9, 1,
                          0.5, 3.0);
    assert_true(ez < 1e-5);
}

/* The kernel at and near zero branch stress: finite moments and tangent for
 * n < 0 (tau -> inf) and 0 < n < 1 (tau -> 0), from y = 0 and towards it. */
static void test_kernel_near_zero_stress(void **state)
{
    (void)state;
    const double ns[5] = {-3.0, -0.5, 0.0, 0.5, 0.9}, c = 6.0 / (T0 * T0);
    for (int i = 0; i < 5; i++) {
        pf_bend_branch b = {50.0, 50.0, ns[i] == 0.0 ? 0.0 : 0.5, ns[i]};
        const double kw[3] = {50.0 * S3, 25.0 * S3, 10.0 * S3};
        const double dks[4] = {0.0, 1e-300, 1e-12, 1e-3};
        for (int j = 0; j < 4; j++) {
            double y0[3] = {0, 0, 0}, y1[3], J[9] = {0}, sm;
            double dk[3] = {dks[j], -0.5 * dks[j], 0.0};
            pf_status st = pf_bend_branch_step(&b, 0.01, c, y0, kw, dk, y1, J, &sm);
            assert_int_equal(st.code, PF_OK);
            for (int k = 0; k < 9; k++)
                assert_true(isfinite(J[k]));
            for (int k = 0; k < 3; k++) {
                assert_true(isfinite(y1[k]));
                /* From rest the branch moment cannot exceed the elastic increment. */
                assert_true(fabs(y1[k]) <= fabs(kw[k] * dk[k]) * (1 + 1e-12));
            }
        }
        /* Relaxation from a small stress towards zero: monotone, finite. */
        double y[3] = {1e-6, 0, 0}, prev = y[0];
        for (int k = 0; k < 200; k++) {
            double y1[3], J[9] = {0}, sm, dk[3] = {0, 0, 0};
            pf_status st = pf_bend_branch_step(&b, 0.05, c, y, kw, dk, y1, J, &sm);
            assert_int_equal(st.code, PF_OK);
            assert_true(isfinite(y1[0]) && y1[0] >= 0.0 && y1[0] <= prev);
            prev = y1[0];
            memcpy(y, y1, sizeof y);
        }
    }
}

/* An S-shaped residual (a forming job's flange corner at 7,400 times the
 * characterised curvature rate; the inputs as the host passed them): Newton
 * alone crawled 300 iterations inside the bracket and reported no
 * convergence.  The update must converge, and sigma must be the invariant of
 * the mid-increment moment it returns. */
static void test_sinh_s_shaped_residual(void **state)
{
    (void)state;
    pf_bend_branch b = {0x1.90b1a5119ce07p+10, 0x1.2d6b73b645a1dp+14, 0x1.4b58eeae9ee46p+4,
                        -0x1.d8e4ea24f75b4p-3};
    const double h = 0x1.ef34c2e1c723fp-16, c = 0x1.eec7789f65c61p+5;
    const double y0[3] = {0x1.527cea4a8f35cp-5, 0x1.8708ba51eda7p-10, 0x1.0cefa2cac2854p-8};
    const double kw[3] = {0x1.024b8d0ede83ap+2, 0x1.9d45ae7e30d29p-2, 0x1.9d45ae7e30d29p-1};
    const double dk[3] = {0x1.b74fb2bdbf1eap-8, 0x1.2afe1ed48d2fcp-8, 0x1.57a08a1870c12p-8};
    double y1[3], J[9] = {0}, sm;
    pf_status st = pf_bend_branch_step(&b, h, c, y0, kw, dk, y1, J, &sm);
    assert_int_equal(st.code, PF_OK);
    double m[3], n2 = 0.0;
    for (int k = 0; k < 3; k++)
        m[k] = 0.5 * (y0[k] + y1[k]), n2 += m[k] * m[k] * (k == 2 ? 2.0 : 1.0);
    assert_true(sm > 0.0 && fabs(sm - c * sqrt(n2)) <= 1e-13 * sm);
    for (int k = 0; k < 9; k++)
        assert_true(isfinite(J[k]));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_constant_rate_and_relaxation),
        cmocka_unit_test(test_linear_sinusoid_order),
        cmocka_unit_test(test_stiff_branch_no_oscillation),
        cmocka_unit_test(test_sinh_negative_n_vs_cvode),
        cmocka_unit_test(test_sinh_positive_n_vs_cvode),
        cmocka_unit_test(test_kernel_near_zero_stress),
        cmocka_unit_test(test_sinh_s_shaped_residual),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
