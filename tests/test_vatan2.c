/* pf_vatan2 (core/vatan2.h): its error against a long double atan2 over
 * dense sweeps (every quadrant, ratios from the smallest subnormal to the
 * largest double, subnormal and huge arguments), libm's special values to
 * the bit, the lanes form equal to the scalar one to the bit, and PF_WOVEN
 * (whose angles it computes, in the chunk kernel and the point update
 * alike) giving the same bits for any nblock through vumat_. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <string.h>

#include "core/vatan2.h"
#include "driver/hosts/abqerr.h"
#include "tests/support/check.h"

#include <plyform/abaqus.h>

/* The measured maximum (core/vatan2.h: 1.54 ulp), rounded up. */
#define BOUND_ULP 1.6

static unsigned long long rng = 88172645463325252ULL;
static double uniform(void)
{
    rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(rng >> 11) / 9007199254740992.0;
}

/* |a - atan2(y, x)| in ulps of the exact value (long double reference). */
static double ulps(double a, double y, double x)
{
    long double r = atan2l((long double)y, (long double)x);
    int e;
    frexp((double)r, &e);
    double u = (double)r == 0.0 ? 0x1p-1074 : fmax(ldexp(1.0, e - 53), 0x1p-1074);
    return (double)(fabsl((long double)a - r) / u);
}

typedef struct {
    double worst, y, x;
    long n;
} sweep;

static void probe(sweep *w, double y, double x)
{
    double e = ulps(pf_vatan2(y, x), y, x);
    w->n++;
    if (e > w->worst)
        w->worst = e, w->y = y, w->x = x;
}

static void test_error_bound(void **state)
{
    (void)state;
    sweep w = {0};
    /* every angle of the circle, at radii from 2^-1000 to 2^1000 */
    for (int k = 0; k < 400000; k++) {
        double th = -M_PI + 2.0 * M_PI * (k + uniform()) / 400000.0;
        double r = ldexp(1.0 + uniform(), (int)(2000.0 * uniform()) - 1000);
        probe(&w, r * sin(th), r * cos(th));
    }
    /* ratios near the reduction's seams (2/3 and 1) and near 0 */
    for (int k = 0; k < 200000; k++) {
        double t = k % 2 ? 2.0 / 3.0 : 1.0, d = ldexp(uniform() - 0.5, -(k % 50));
        double s = k % 4 < 2 ? 1.0 : -1.0, c = k % 8 < 4 ? 1.0 : -1.0;
        probe(&w, s * (t + d * t), c * 1.0);
        probe(&w, c * 1.0, s * (t + d * t));
    }
    /* results just below and above the powers of two (a quotient one
     * binade above its arctangent: the worst cases) and pi/2, 3 pi/4 */
    const double th0[] = {0.125, 0.25, 0.5, 1.0, 2.0, M_PI / 2, 0.75 * M_PI};
    for (int k = 0; k < 210000; k++) {
        double th = th0[k % 7] * (1.0 + 2e-6 * (uniform() - 0.5));
        probe(&w, sin(th), cos(th));
    }
    /* both arguments anywhere in the doubles: subnormal, huge, ratios from
     * 2^-2097 to 2^2097 (the result underflows or is pi/2 to rounding) */
    for (int k = 0; k < 400000; k++) {
        double y = ldexp(2.0 * uniform() - 1.0, (int)(2098.0 * uniform()) - 1074);
        double x = ldexp(2.0 * uniform() - 1.0, (int)(2098.0 * uniform()) - 1074);
        probe(&w, y, x);
    }
    /* subnormal against subnormal: a few units of 2^-1074 */
    for (int i = -40; i <= 40; i++)
        for (int j = -40; j <= 40; j++)
            probe(&w, i * 0x1p-1074, j * 0x1p-1074);
    print_message("  %ld arguments: worst %.3f ulp at atan2(%a, %a)\n", w.n, w.worst, w.y, w.x);
    assert_true(w.worst <= BOUND_ULP);
}

/* The same bits as libm's atan2 (or both NaN). */
static void assert_same(double y, double x)
{
    double a = pf_vatan2(y, x), b = atan2(y, x);
    if (isnan(a) && isnan(b))
        return;
    if (memcmp(&a, &b, sizeof a) != 0) {
        print_error("pf_vatan2(%a, %a) = %a, atan2 = %a\n", y, x, a, b);
        fail();
    }
}

static void test_special_values(void **state)
{
    (void)state;
    const double v[] = {0.0, -0.0, 0x1p-1074, -0x1p-1074, DBL_MIN, 1.0, -1.0,
                        DBL_MAX, -DBL_MAX, INFINITY, -INFINITY, NAN, -NAN};
    const int n = (int)(sizeof v / sizeof v[0]);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double y = v[i], x = v[j];
            int special = y == 0.0 || x == 0.0 || isinf(y) || isinf(x) || isnan(y) || isnan(x);
            if (special)
                assert_same(y, x);
            else
                assert_true(ulps(pf_vatan2(y, x), y, x) <= BOUND_ULP);
        }
    /* exact multiples of pi/4 where libm's are */
    assert_same(1.0, 1.0), assert_same(1.0, -1.0), assert_same(-1.0, -1.0);
    assert_same(1.0, 0.0), assert_same(-3.0, -0.0), assert_same(DBL_MAX, DBL_MAX);
    assert_same(0x1p-1074, 0x1p-1074), assert_same(-0x1p-1074, -0x1p-1074);
}

/* pf_vatan2_lanes (the chunk kernels' form, vectorised) and pf_vatan2 (the
 * point update's) agree to the bit. */
static void test_lanes_equal_scalar(void **state)
{
    (void)state;
    enum { N = 8 };
    for (int k = 0; k < 100000; k++) {
        double y[N], x[N], a[N];
        for (int i = 0; i < N; i++) {
            double th = -M_PI + 2.0 * M_PI * uniform();
            int e = k % 3 == 0 ? (int)(2098.0 * uniform()) - 1074 : 0;
            y[i] = ldexp(sin(th), e), x[i] = ldexp(cos(th), k % 5 == 0 ? -e : e);
        }
        if (k == 0)
            y[1] = 0.0, x[1] = -0.0, y[2] = INFINITY, x[3] = NAN, y[4] = -INFINITY,
            x[4] = -INFINITY;
        pf_vatan2_lanes(N, y, x, a);
        for (int i = 0; i < N; i++) {
            double b = pf_vatan2(y[i], x[i]);
            assert_memory_equal(&a[i], &b, sizeof b);
        }
    }
}

/* PF_WOVEN through vumat_ on NP points, in blocks of nb (the last one
 * shorter): the chunk kernel takes whole chunks of eight, the point update
 * the rest. */
enum { NP = 136, NSV = 6 };

typedef struct {
    double de[4], U0[4], U1[4], s0[4], sv0[NSV];
    double de_out[4], s1[4], sv1[NSV], e1, i1;
} wpoint;

/* Distinct states: shear angles of both signs up to 60 deg (the angles'
 * reduction seams), yarns stretched and in compression (the knock-down). */
static void make_points(wpoint *p)
{
    for (int k = 0; k < NP; k++) {
        double g = (k % 2 ? -1.0 : 1.0) * 1.05 * (k + 0.5) / NP, dg = 1e-3 * (1.0 + k % 3);
        double l1 = 0.97 + 0.06 * uniform(), l2 = 0.97 + 0.06 * uniform();
        double U0[4] = {l1 * cos(g / 2), l2 * cos(g / 2), 1.0 / cos(g), sin(g / 2)};
        double U1[4] = {l1 * cos((g + dg) / 2), l2 * cos((g + dg) / 2), 1.0 / cos(g + dg),
                        sin((g + dg) / 2)};
        memset(&p[k], 0, sizeof p[k]);
        for (int j = 0; j < 4; j++)
            p[k].U0[j] = U0[j], p[k].U1[j] = U1[j], p[k].s0[j] = 0.01 * uniform();
        p[k].de[0] = 1e-4 * (uniform() - 0.5), p[k].de[1] = 1e-4 * (uniform() - 0.5);
        p[k].de[3] = 0.5 * dg;
        double sv[NSV] = {0.1 * uniform(), 0.1 * uniform(), 0.01, g * 180.0 / M_PI, l1, l2};
        memcpy(p[k].sv0, sv, sizeof sv);
    }
}

static void run_block(const double *props, int nprops, wpoint *p, int nb)
{
    enum { C = 4 };
    double de[C * NP], U0[C * NP], U1[C * NP], s0[C * NP], sv0[NSV * NP], s1[C * NP],
        sv1[NSV * NP], F0[5 * NP], F1[5 * NP], zero[3 * NP] = {0}, one[NP], e0[NP], i0[NP],
        e1[NP], i1[NP], rho[NP];
    for (int k = 0; k < nb; k++) {
        for (int j = 0; j < C; j++) {
            de[k + j * nb] = p[k].de[j], U0[k + j * nb] = p[k].U0[j];
            U1[k + j * nb] = p[k].U1[j], s0[k + j * nb] = p[k].s0[j];
            F0[k + j * nb] = p[k].U0[j], F1[k + j * nb] = p[k].U1[j];
        }
        F0[k + 4 * nb] = p[k].U0[3], F1[k + 4 * nb] = p[k].U1[3];
        for (int j = 0; j < NSV; j++)
            sv0[k + j * nb] = p[k].sv0[j];
        one[k] = 1.0, e0[k] = 0.5, i0[k] = 0.0, rho[k] = 1.5e-9;
    }
    const int ndir = 3, nshr = 1, nsv = NSV, nfv = 0, lanneal = 0;
    const double t = 0.1, dt = 1e-4;
    char name[80];
    memset(name, ' ', sizeof name);
    memcpy(name, "PF_WOVEN_VATAN2", 15);
    vumat_(&nb, &ndir, &nshr, &nsv, &nfv, &nprops, &lanneal, &t, &t, &dt, name, zero, one,
           props, rho, de, zero, zero, U0, F0, zero, s0, sv0, e0, i0, zero, U1, F1, zero, s1,
           sv1, e1, i1, 80);
    for (int k = 0; k < nb; k++) {
        for (int j = 0; j < C; j++)
            p[k].de_out[j] = de[k + j * nb], p[k].s1[j] = s1[k + j * nb];
        for (int j = 0; j < NSV; j++)
            p[k].sv1[j] = sv1[k + j * nb];
        p[k].e1 = e1[k], p[k].i1 = i1[k];
    }
}

static void run_all(const double *props, int nprops, int nb, wpoint *p)
{
    make_points(p);
    pf_abqerr_reset();
    for (int b = 0; b < NP; b += nb)
        run_block(props, nprops, p + b, nb < NP - b ? nb : NP - b);
    assert_false(pf_abqerr_failed());
}

/* nblock 7, 8, 13, 136 against nblock 1, every output to the bit; the
 * last point sheared to gamma_min deg at least (past the angles'
 * reduction seams), the points distinct. */
static void check_nblock(const double *props, int nprops, double gamma_min)
{
    static wpoint one[NP], other[NP];
    unsigned long long seed = rng;
    run_all(props, nprops, 1, one);
    const int sizes[] = {7, 8, 13, 136};
    for (int i = 0; i < 4; i++) {
        rng = seed;
        run_all(props, nprops, sizes[i], other);
        for (int k = 0; k < NP; k++)
            if (memcmp(&one[k], &other[k], sizeof one[k]) != 0) {
                print_error("nblock %d, point %d: other bits than nblock 1\n", sizes[i], k);
                fail();
            }
    }
    assert_true(fabs(one[NP - 1].sv1[3]) >= gamma_min && one[0].s1[3] != one[1].s1[3]);
}

static void test_woven_nblock(void **state)
{
    (void)state;
    /* glass/PP, yarns 0/90, area-conserving thickness */
    const double glass[13] = {35400., 35400., 0., 1., 1., 0., 90., 0.051, -0.83, 6.1275,
                              -12.0972, 8.48, 0.};
    check_nblock(glass, 13, 55.0);
    /* yarns at +-45 (the same U stretches one, shortens the other: the
     * knock-down), Poisson coupling, constant thickness, locking */
    const double bias[17] = {20000., 15000., 0.1, 0.01, 0., 45., -45., 0.5, 0.1, 0.2, 0., 0.,
                             0.,     0.,     1.,  30.,  50.};
    check_nblock(bias, 17, 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_error_bound),
        cmocka_unit_test(test_special_values),
        cmocka_unit_test(test_lanes_equal_scalar),
        cmocka_unit_test(test_woven_nblock),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
