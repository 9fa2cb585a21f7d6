/* The identification tools: Nelder-Mead and Levenberg-Marquardt recover
 * known parameters; LM's standard errors equal the ordinary-least-squares
 * closed form on a linear model; fits are reproducible; bounds hold. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "tests/support/check.h"
#include "calib/fit.h"
#include "calib/measure.h"

#define N 40

static double xs[N], ys[N];

static int linear(void *ctx, const double *p, double *r)
{
    (void)ctx;
    for (int i = 0; i < N; i++)
        r[i] = p[0] + p[1] * xs[i] - ys[i];
    return 0;
}

/* Deterministic "noise": a fixed pseudo-random sequence in (-1, 1). */
static double noise(int i)
{
    return fmod(sin(12.9898 * (i + 1)) * 43758.5453, 1.0);
}

static void test_linear_standard_errors(void **state)
{
    (void)state;
    for (int i = 0; i < N; i++) {
        xs[i] = 0.25 * i;
        ys[i] = 1.5 + 0.8 * xs[i] + 0.05 * noise(i);
    }
    /* OLS closed form. */
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int i = 0; i < N; i++)
        sx += xs[i], sy += ys[i], sxx += xs[i] * xs[i], sxy += xs[i] * ys[i];
    double det = N * sxx - sx * sx, b = (N * sxy - sx * sy) / det, a = (sy - b * sx) / N;
    double rss = 0;
    for (int i = 0; i < N; i++)
        rss += (a + b * xs[i] - ys[i]) * (a + b * xs[i] - ys[i]);
    double s2 = rss / (N - 2), sa = sqrt(s2 * sxx / det), sb = sqrt(s2 * N / det);
    double rab = -sx / sqrt(sxx * N);
    const double lo[2] = {-HUGE_VAL, -HUGE_VAL}, hi[2] = {HUGE_VAL, HUGE_VAL}, p0[2] = {0, 0};
    const char *names[2] = {"a", "b"};
    pf_fit_problem pb = {2, N, names, lo, hi, linear, NULL, NULL, NULL, NULL, 0};
    pf_fit_options o = {PF_FIT_LEVENBERG_MARQUARDT, 0, 1e-12, 1, 0};
    pf_fit_result r;
    char err[256];
    assert_int_equal(pf_fit_run(&pb, p0, &o, &r, err, sizeof err), 0);
    PF_ASSERT_REL(r.p[0], a, 1e-9);
    PF_ASSERT_REL(r.p[1], b, 1e-9);
    assert_true(r.have_covariance);
    /* Central differences of a linear model are exact to rounding. */
    PF_ASSERT_REL(r.stderr_[0], sa, 1e-6);
    PF_ASSERT_REL(r.stderr_[1], sb, 1e-6);
    PF_ASSERT_NEAR(r.corr[1], rab, 1e-6);
    print_message("OLS a = %.6f +- %.6f, b = %.6f +- %.6f, corr %.4f; LM matches\n", a, sa, b,
                  sb, rab);
}

/* M(t) = A exp(-t / tau) + C: a relaxation curve. */
static int relax(void *ctx, const double *p, double *r)
{
    (void)ctx;
    for (int i = 0; i < N; i++) {
        double m = p[0] * exp(-xs[i] / p[1]) + p[2];
        r[i] = pf_measure_residual(PF_MEASURE_RSSN, m, ys[i], 0.0);
    }
    return 0;
}

static void test_recovers_relaxation(void **state)
{
    (void)state;
    for (int i = 0; i < N; i++) {
        xs[i] = 0.1 * i;
        ys[i] = 2.0 * exp(-xs[i] / 0.7) + 0.3;
    }
    const double lo[3] = {0.01, 0.01, 0.0}, hi[3] = {10, 10, 5}, p0[3] = {1, 2, 1};
    const char *names[3] = {"A", "tau", "C"};
    pf_fit_problem pb = {3, N, names, lo, hi, relax, NULL, NULL, NULL, NULL, 0};
    for (int m = 0; m < 2; m++) {
        pf_fit_options o = {m ? PF_FIT_LEVENBERG_MARQUARDT : PF_FIT_NELDER_MEAD, 0, 1e-12, 1,
                            0};
        pf_fit_result r;
        char err[256];
        assert_int_equal(pf_fit_run(&pb, p0, &o, &r, err, sizeof err), 0);
        print_message("%s: A = %.9f, tau = %.9f, C = %.9f, RSSN = %.2e, %d iterations\n",
                      m ? "LM" : "NM", r.p[0], r.p[1], r.p[2], r.f, r.iterations);
        PF_ASSERT_REL(r.p[0], 2.0, 1e-5);
        PF_ASSERT_REL(r.p[1], 0.7, 1e-5);
        PF_ASSERT_REL(r.p[2], 0.3, 1e-5);
        assert_true(r.f < 1e-12);
    }
}

static void test_reproducible_multistart_and_bounds(void **state)
{
    (void)state;
    for (int i = 0; i < N; i++) {
        xs[i] = 0.1 * i;
        ys[i] = 2.0 * exp(-xs[i] / 0.7) + 0.3 + 0.01 * noise(i);
    }
    const double lo[3] = {0.01, 0.01, 0.0}, hi[3] = {10, 10, 5}, p0[3] = {5, 5, 4};
    pf_fit_problem pb = {3, N, NULL, lo, hi, relax, NULL, NULL, NULL, NULL, 0};
    pf_fit_options o = {PF_FIT_NELDER_MEAD, 0, 1e-10, 6, 42};
    pf_fit_result r1, r2;
    char err[256];
    assert_int_equal(pf_fit_run(&pb, p0, &o, &r1, err, sizeof err), 0);
    assert_int_equal(pf_fit_run(&pb, p0, &o, &r2, err, sizeof err), 0);
    assert_memory_equal(&r1, &r2, sizeof r1);
    /* An optimum outside the box: C is held below 0.2, so it sits on it. */
    const double hi2[3] = {10, 10, 0.2}, p1[3] = {1, 1, 0.1};
    pb.hi = hi2;
    o.starts = 1;
    assert_int_equal(pf_fit_run(&pb, p1, &o, &r1, err, sizeof err), 0);
    assert_true(r1.p[2] <= 0.2 && r1.p[2] > 0.199);
    /* A start outside the bounds is refused, naming the parameter. */
    const char *names[3] = {"A", "tau", "C"};
    pb.names = names;
    const double bad[3] = {1, 1, 0.5};
    assert_int_equal(pf_fit_run(&pb, bad, &o, &r1, err, sizeof err), -1);
    assert_non_null(strstr(err, "start C = 0.5 outside its bounds"));
}

/* relax on a context that counts its calls: which worker ran what. */
static int relax_counted(void *ctx, const double *p, double *r)
{
    ++*(long *)ctx;
    return relax(NULL, p, r);
}

/* The starts dealt to threads give the same bits as the starts in turn,
 * for NM and LM, on 2 and 3 workers (6 starts). */
static void test_multistart_threads_same_bits(void **state)
{
    (void)state;
    for (int i = 0; i < N; i++) {
        xs[i] = 0.1 * i;
        ys[i] = 2.0 * exp(-xs[i] / 0.7) + 0.3 + 0.01 * noise(i);
    }
    const double lo[3] = {0.01, 0.01, 0.0}, hi[3] = {10, 10, 5}, p0[3] = {5, 5, 4};
    for (int m = 0; m < 2; m++) {
        long calls[3] = {0};
        void *ctx[3] = {&calls[0], &calls[1], &calls[2]};
        pf_fit_problem pb = {3, N, NULL, lo, hi, relax_counted, &calls[0], NULL, NULL, NULL, 0};
        pf_fit_options o = {m ? PF_FIT_LEVENBERG_MARQUARDT : PF_FIT_NELDER_MEAD, 0, 1e-10, 6,
                            42};
        pf_fit_result serial, threaded;
        char err[256];
        assert_int_equal(pf_fit_run(&pb, p0, &o, &serial, err, sizeof err), 0);
        long in_turn = calls[0];
        for (int nw = 2; nw <= 3; nw++) {
            memset(calls, 0, sizeof calls);
            pb.worker_ctx = ctx, pb.nworkers = nw;
            assert_int_equal(pf_fit_run(&pb, p0, &o, &threaded, err, sizeof err), 0);
            assert_memory_equal(&serial, &threaded, sizeof serial);
            /* the same evaluations, however the threads took the starts */
            assert_int_equal(calls[0] + calls[1] + calls[2], in_turn);
        }
    }
}

static void test_measures(void **state)
{
    (void)state;
    const double m[3] = {1.1, 2.0, 2.7}, d[3] = {1.0, 2.0, 3.0};
    /* Eq. 29: (0.1^2 + 0 + 0.1^2) / 3 */
    PF_ASSERT_REL(pf_measure_value(PF_MEASURE_RSSN, m, d, NULL, 3), 0.02 / 3, 1e-14);
    PF_ASSERT_REL(pf_measure_value(PF_MEASURE_RMSE, m, d, NULL, 3), sqrt(0.1 / 3), 1e-14);
    PF_ASSERT_REL(pf_measure_value(PF_MEASURE_NRMSE, m, d, NULL, 3), sqrt(0.1 / 3) / 2, 1e-14);
    pf_window w = {0.0, 0.5, 0.05};
    assert_true(pf_window_keeps(&w, 0.3));
    assert_false(pf_window_keeps(&w, 0.6));
    assert_false(pf_window_keeps(&w, 0.01));
    assert_int_equal(pf_measure_parse("rssn"), PF_MEASURE_RSSN);
    assert_int_equal(pf_measure_parse("L1"), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_standard_errors),
        cmocka_unit_test(test_recovers_relaxation),
        cmocka_unit_test(test_reproducible_multistart_and_bounds),
        cmocka_unit_test(test_multistart_threads_same_bits),
        cmocka_unit_test(test_measures),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
