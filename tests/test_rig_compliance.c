/* The rotation-bending rig's drive compliance (*RIG, COMPLIANCE, CDRIVE=) on
 * a non-linear law: a generalized Maxwell section with sinh-law branches
 * behind a compliant drive, against SUNDIALS CVODE (BDF, dense Newton,
 * rtol 1e-10) on the rig's own kinematics.
 *
 * The rig (driver/rigs/rotation_bending.c): the motor turns at the constant
 * speed w_m, phi(t) = w_m t; the specimen turns by phi_s = phi - c M with
 * the shaft moment M = W (E0 s phi_s / L + sum_i y_i) (W the width, s =
 * t^3 / 12, L the bending length, y_i the branch moments per width) and
 * bends to the curvature kappa = phi_s / L.  The branches obey the law's ODE
 * (docs/bending.md) dy_i/dt = K_i dkappa/dt - y_i / tau_i(sigma_i), K_i =
 * E_i s, 1 / tau_i = (E_i / A_i) sinh(m_i sigma_i)^(-n_i), sigma_i =
 * (6 / t^2) |y_i|.  Differentiating the constraint phi_s + c M = phi
 * eliminates dM/dt:
 *   dphi_s/dt (1 + c W (E0 s + sum_i K_i) / L) = w_m + c W sum_i y_i / tau_i,
 * an ODE in (y_1, y_2, phi_s) from rest.
 *
 * The cross-viscosity Voigt-Kelvin law (eta(gdot) of Doerr et al. 2017,
 * Eq. 30) behind the drive: phi_s + c (k_s phi_s + Mv(dphi_s/dt)) = w_m t,
 * k_s = W E s / L, Mv(v) = W s eta(gdot) v / L, gdot = (t / 2) v / L: an
 * implicit ODE in phi_s, its rate the root of a monotone equation.
 *
 * The rig solves each increment's phi_s by Newton's method on the section's
 * answers (driver/rigs/rotation_bending.c); what remains is the law's own
 * order (2 for the sinh branches, tests/test_bend_maxwell.c; 1 for the
 * dashpot on the increment's mean rate), measured at 200 to 1600
 * increments with the constraint's residual. */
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

#include <math.h>

#include "driver/rigs/rotation_bending.h"
#include "tests/support/check.h"

#define W 25.0
#define L 20.0
#define T0 0.2
#define S3 (T0 * T0 * T0 / 12.0)
#define E0 50.0
#define RPM 10.0
#define ROWS 40

typedef struct {
    double E, A, m, n;
} branch;

/* two sinh-law branches, n < 0 (smooth: the law alone is order 2) */
static const branch B[2] = {{500.0, 50.0, 1.0, -0.5}, {200.0, 100.0, 0.5, -2.0}};

typedef struct {
    double c, wm;
} drive;

static double inv_tau(const branch *b, double y)
{
    double sig = 6.0 / (T0 * T0) * fabs(y);
    return sig > 0.0 ? b->E / b->A * pow(sinh(b->m * sig), -b->n) : 0.0;
}

static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *data)
{
    (void)t;
    const drive *d = data;
    double *Y = N_VGetArrayPointer(y), *D = N_VGetArrayPointer(ydot);
    double flow = 0.0, stiff = E0 * S3;
    for (int i = 0; i < 2; i++)
        flow += Y[i] * inv_tau(&B[i], Y[i]), stiff += B[i].E * S3;
    D[2] = (d->wm + d->c * W * flow) / (1.0 + d->c * W * stiff / L);
    for (int i = 0; i < 2; i++)
        D[i] = B[i].E * S3 * D[2] / L - Y[i] * inv_tau(&B[i], Y[i]);
    return 0;
}

/* A reference: CVODE on rhs (dim states from rest) behind the drive c; the
 * shaft moment moment(Y) at the ROWS times t_r = r T / ROWS, r = 1..ROWS. */
static void cvode_reference(CVRhsFn rhs, int dim, double (*moment)(const double *Y, double t,
                            const drive *d), double c, double T, double *m)
{
    SUNContext ctx;
    assert_int_equal(SUNContext_Create(NULL, &ctx), 0);
    N_Vector y = N_VNew_Serial(dim, ctx);
    N_VConst(0.0, y);
    drive d = {c, RPM * 2.0 * M_PI / 60.0};
    void *mem = CVodeCreate(CV_BDF, ctx);
    assert_int_equal(CVodeInit(mem, rhs, 0.0, y), CV_SUCCESS);
    assert_int_equal(CVodeSStolerances(mem, 1e-10, 1e-16), CV_SUCCESS);
    SUNMatrix A = SUNDenseMatrix(dim, dim, ctx);
    SUNLinearSolver LS = SUNLinSol_Dense(y, A, ctx);
    assert_int_equal(CVodeSetLinearSolver(mem, LS, A), CV_SUCCESS);
    assert_int_equal(CVodeSetUserData(mem, &d), CV_SUCCESS);
    assert_int_equal(CVodeSetMaxNumSteps(mem, 1000000), CV_SUCCESS);
    for (int r = 1; r <= ROWS; r++) {
        double tr = r * T / ROWS, tret;
        assert_int_equal(CVodeSetStopTime(mem, tr), CV_SUCCESS);
        assert_true(CVode(mem, tr, y, &tret, CV_NORMAL) >= 0);
        m[r - 1] = moment(N_VGetArrayPointer(y), tr, &d);
    }
    CVodeFree(&mem);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    N_VDestroy(y);
    SUNContext_Free(&ctx);
}

static double mx_moment(const double *Y, double t, const drive *d)
{
    (void)t, (void)d;
    return W * (E0 * S3 * Y[2] / L + Y[0] + Y[1]);
}

/* The rig at n increments: its largest moment error over the rows relative
 * to the largest reference moment. */
static double rig_error(const pf_section_case *sec, const pf_entries *e, double c, int n,
                        const double *ref, double *resid)
{
    pf_rotbend_setup s = {.rpm = RPM, .length = L, .width = W, .phi_max = 0.5, .n = n,
                          .every = n / ROWS, .entry = PF_SENTRY_UGENS, .compliance = c > 0,
                          .cdrive = c};
    pf_rig_table t;
    char err[512];
    assert_int_equal(pf_rotbend_run(sec, e, &s, &t, err, sizeof err), 0);
    assert_int_equal(t.nrows, ROWS + 1);
    double worst = 0.0, top = 0.0;
    *resid = 0.0;
    for (int r = 1; r <= ROWS; r++) {
        const double *row = t.v + r * t.ncols;
        worst = fmax(worst, fabs(row[3] - ref[r - 1]));
        top = fmax(top, fabs(ref[r - 1]));
        /* the Newton step's own error: phi_s + c M - phi, relative to phi */
        *resid = fmax(*resid, fabs(row[2] * L + c * row[3] - row[1]) / row[1]);
    }
    pf_rig_table_free(&t);
    return worst / top;
}

/* The rig against the reference at 200, 400, 800, 1600 increments: the
 * observed orders must lie in [lo, hi] and the constraint hold to the
 * iteration's tolerance (1e-12 of phi + c |M| <= 2 phi: 2e-12 of phi);
 * returns the finest error. */
static double study(const char *label, const pf_section_case *sec, CVRhsFn rhs, int dim,
                    double (*moment)(const double *Y, double t, const drive *d), double c,
                    double lo, double hi)
{
    pf_entries e;
    pf_entries_builtin(&e);
    const int ns[4] = {200, 400, 800, 1600};
    double ref[ROWS], err[4], resid;
    cvode_reference(rhs, dim, moment, c, 0.5 / (RPM * 2.0 * M_PI / 60.0), ref);
    for (int q = 0; q < 4; q++) {
        err[q] = rig_error(sec, &e, c, ns[q], ref, &resid);
        print_message("%s behind CDRIVE %g: %4d increments, error %.3e, constraint residual "
                      "%.1e", label, c, ns[q], err[q], resid);
        if (q)
            print_message(", order %.3f", log2(err[q - 1] / err[q]));
        print_message("\n");
        assert_true(resid < 3e-12);
        if (q && !(log2(err[q - 1] / err[q]) >= lo && log2(err[q - 1] / err[q]) <= hi)) {
            print_error("%s: order outside [%.2f, %.2f]\n", label, lo, hi);
            fail();
        }
    }
    return err[3];
}

/* Two sinh branches (n = -0.5, -2): the law's own order 2 with or without
 * the drive (one Newton step already converged at order 2 here, its
 * constraint residual third order: 4.4e-9 of phi at 1600 increments with
 * CDRIVE 0.5); measured 5.9e-8 (no drive), 3.5e-8 (CDRIVE 0.5) and 1.4e-8
 * (CDRIVE 2) at 1600 increments, asserted below 1e-7. */
static void test_sinh_maxwell_vs_cvode(void **state)
{
    (void)state;
    double p[20] = {T0, 1, 0, 90, 1, 1, 0, E0, 2};
    for (int i = 0; i < 2; i++)
        p[9 + 4 * i] = B[i].E, p[10 + 4 * i] = B[i].A, p[11 + 4 * i] = B[i].m,
                  p[12 + 4 * i] = B[i].n;
    pf_section_case sec = {.thickness = T0, .nprops = 20, .nstatev = 11, .props = p};
    snprintf(sec.elset, sizeof sec.elset, "PF_BEND_MAXWELL_T");
    const double cs[3] = {0.0, 0.5, 2.0};
    for (int k = 0; k < 3; k++)
        assert_true(study("sinh Maxwell", &sec, rhs, 3, mx_moment, cs[k], 1.9, 2.1) < 1e-7);
}

/* ---- the cross-viscosity Voigt-Kelvin law ----------------------------- */

/* eta(gdot) of the cross model (Doerr et al. 2017, Eq. 30) */
#define VK_E 100.0
#define ETA0 500.0
#define ETAI 25.0
#define MC 100.0
#define NC 0.3

static double cross_eta(double gd)
{
    return (ETA0 - ETAI) / (1.0 + MC * pow(gd, 1.0 - NC)) + ETAI;
}

/* The viscous moment (N mm) at the specimen's rotation rate v (rad/s). */
static double vk_viscous(double v)
{
    double kd = v / L;
    return W * S3 * cross_eta(0.5 * T0 * fabs(kd)) * kd;
}

/* phi_s + c (k_s phi_s + Mv(dphi_s/dt)) = w_m t: dphi_s/dt is the root of
 * c Mv(v) = w_m t - (1 + c k_s) phi_s, Mv increasing in v (eta + gdot
 * eta' >= eta_inf > 0): bisection to rounding. */
static int vk_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *data)
{
    const drive *d = data;
    double ps = N_VGetArrayPointer(y)[0], ks = W * S3 * VK_E / L;
    double target = (d->wm * t - (1.0 + d->c * ks) * ps) / d->c, lo = 0.0, hi = 1.0;
    if (target < 0.0)
        return 1;   /* recoverable: CVODE retries a shorter step */
    while (vk_viscous(hi) < target)
        hi *= 2.0;
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; i++) {
        double mid = 0.5 * (lo + hi);
        *(vk_viscous(mid) < target ? &lo : &hi) = mid;
    }
    N_VGetArrayPointer(ydot)[0] = 0.5 * (lo + hi);
    return 0;
}

/* the constraint: M = (phi - phi_s) / c */
static double vk_moment(const double *Y, double t, const drive *d)
{
    return (d->wm * t - Y[0]) / d->c;
}

/* mc = 100, nc = 0.3: eta falls to about a third of eta0 at the running
 * rate.  One Newton step from the zero increment (tangent with eta0) left
 * the moment 25 % (CDRIVE 0.25) and 28 % (CDRIVE 1) off at every count
 * from 200 to 1600 increments, the constraint 42 % off; iterated, the law's
 * own first order (the dashpot on the increment's mean rate, as the linear
 * Voigt-Kelvin closed form in tests/test_gap_compliance.c): measured
 * 1.28e-3 and 3.3e-4 at 1600 increments, asserted below 2.6e-3. */
static void test_cross_vk_vs_cvode(void **state)
{
    (void)state;
    double p[12] = {T0, 1, 0, 90, 1, 1, 0, VK_E, ETA0, ETAI, MC, NC};
    pf_section_case sec = {.thickness = T0, .nprops = 12, .nstatev = 7, .props = p};
    snprintf(sec.elset, sizeof sec.elset, "PF_BEND_VK_T");
    const double cs[2] = {0.25, 1.0};
    for (int k = 0; k < 2; k++)
        assert_true(study("cross Voigt-Kelvin", &sec, vk_rhs, 1, vk_moment, cs[k], 0.95,
                          1.05) < 2.6e-3);
}

/* ---- the iteration's cap ------------------------------------------------ */

static int ramp(void *ctx, int k, double t, pf_shost_input *in)
{
    (void)ctx, (void)k;
    *in = (pf_shost_input){.k = {0.01 * t}, .F = {1, 0, 0, 1}};
    return 0;
}

/* a revise that never accepts: asks for one more trial every call */
static int restless(void *ctx, int k, double t, int it, const pf_shost_input *x,
                    const double zf[6], const double zd[36], pf_shost_input *in1)
{
    (void)k, (void)t, (void)x, (void)zf, (void)zd;
    int *calls = ctx;
    ++*calls;
    in1->k[0] *= 1.0 + 1e-3 / (it + 1);
    return 1;
}

/* The section host stops an iteration that does not settle after
 * PF_SHOST_REVISE_MAX calls, naming the point and the time. */
static void test_revise_cap(void **state)
{
    (void)state;
    pf_entries e;
    pf_entries_builtin(&e);
    double p[8] = {T0, 1, 0, 90, 1, 1, 0, 100};
    pf_section_case sec = {.thickness = T0, .nprops = 8, .nstatev = 3, .props = p};
    snprintf(sec.elset, sizeof sec.elset, "PF_BEND_ELASTIC_T");
    pf_shost_config c = pf_rig_section_config(&sec, PF_SENTRY_UGENS);
    int calls = 0;
    c.npoints = 1, c.step_time = 1, c.nincrements = 4, c.input = ramp, c.input_ctx = &calls;
    c.revise = restless;
    char err[512];
    assert_int_not_equal(pf_rig_section_run(&c, &e, NULL, NULL, err, sizeof err), 0);
    assert_string_equal(err, "the revised input for point 1 at t = 0.25 did not settle in 20 "
                             "calls of ugens_");
    assert_int_equal(calls, PF_SHOST_REVISE_MAX);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sinh_maxwell_vs_cvode),
        cmocka_unit_test(test_cross_vk_vs_cvode),
        cmocka_unit_test(test_revise_cap),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
