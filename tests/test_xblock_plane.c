/* The forming host's in-plane fast path (pf_xblock_kinematics_plane) against
 * the general formula it replaces, as its header promises: for an in-plane F
 * and U0, strainInc and relSpinInc are sym / axial(skew) of dU Um^-1 built
 * with the general 3x3 routines of core/tensor.h, to the bit, in every
 * component an nshr = 1 block passes, and +0 in the others; R1 is a rotation
 * about e3 and R1 U1 = F1 with U1 symmetric, against the general polar
 * decomposition to rounding.  Random walks of in-plane deformation gradients
 * (stretch, shear, rotation, signed zeros, no change at all) stand for the
 * increments a membrane sees; each U0 is the previous increment's U1, as in
 * the host. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "core/polar.h"
#include "core/tensor.h"
#include "driver/hosts/xblock.h"

static uint64_t rng_state = 0x9e3779b97f4a7c15ull;

static double uniform(double lo, double hi)
{
    rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * (double)(rng_state >> 11) * 0x1.0p-53;
}

/* The general formula, written out from the public 3x3 routines. */
static int reference(const double U0[9], const double U1[9], double D[9], double S[3])
{
    double dU[9], Um[9], Umi[9], L[9], W[9];
    pf_mat3_axpby(1.0, U1, -1.0, U0, dU);
    pf_mat3_axpby(0.5, U1, 0.5, U0, Um);
    if (!pf_mat3_inverse(Um, Umi))
        return -1;
    pf_mat3_mul(dU, Umi, L);
    pf_mat3_sym(L, D);
    pf_mat3_skew(L, W);
    pf_mat3_axial(W, S);
    return 0;
}

static int same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

/* An in-plane F: stretches in [0.6, 1.6], shear up to 0.8, a rotation about
 * e3; every seventh keeps F12 a signed zero, every eleventh is F itself. */
static void next_f(const double Fold[9], int k, double F[9])
{
    if (k % 11 == 0) {
        memcpy(F, Fold, 9 * sizeof(double));
        return;
    }
    double l1 = uniform(0.6, 1.6), l2 = uniform(0.6, 1.6), g = uniform(-0.8, 0.8);
    double th = uniform(-3.1, 3.1), c = cos(th), s = sin(th);
    double U[4] = {l1, k % 7 == 0 ? -0.0 : g, 0.0, l2};   /* upper-triangular stretch */
    memset(F, 0, 9 * sizeof(double));
    F[0] = c * U[0] - s * U[2], F[1] = c * U[1] - s * U[3];
    F[3] = s * U[0] + c * U[2], F[4] = s * U[1] + c * U[3];
    F[8] = uniform(0.5, 1.5);
}

static void test_fast_path_is_the_general_formula(void **state)
{
    (void)state;
    static const int passed[5] = {0, 1, 3, 4, 8};   /* D 11, 12, 21, 22, 33 */
    static const int zero[4] = {2, 5, 6, 7};
    int checked = 0;
    for (int walk = 0; walk < 200; walk++) {
        double U0[9], F[9];
        pf_mat3_identity(U0);
        pf_mat3_identity(F);
        for (int k = 0; k < 100; k++) {
            double Fn[9], R1[9], U1[9], D[9], S[3], Dr[9] = {0}, Sr[3] = {0};
            next_f(F, walk * 100 + k, Fn);
            pf_status st = pf_xblock_kinematics_plane(U0, Fn, R1, U1, D, S);
            assert_int_equal(st.code, PF_OK);
            assert_int_equal(reference(U0, U1, Dr, Sr), 0);
            for (int i = 0; i < 5; i++)
                assert_true(same_bits(D[passed[i]], Dr[passed[i]]));
            assert_true(same_bits(S[2], Sr[2]));
            for (int i = 0; i < 4; i++)
                assert_true(same_bits(D[zero[i]], 0.0));
            assert_true(same_bits(S[0], 0.0) && same_bits(S[1], 0.0));

            double Rg[9], Ug[9], RU[9];
            assert_int_equal(pf_polar_decompose(Fn, Rg, Ug).code, PF_OK);
            pf_mat3_mul(R1, U1, RU);
            for (int i = 0; i < 9; i++) {
                assert_true(fabs(RU[i] - Fn[i]) <= 1e-14 * 4.0);
                assert_true(fabs(U1[i] - Ug[i]) <= 1e-13);
                assert_true(fabs(R1[i] - Rg[i]) <= 1e-13);
            }
            assert_true(same_bits(U1[1], U1[3]));
            assert_true(R1[2] == 0.0 && R1[5] == 0.0 && R1[6] == 0.0 && R1[7] == 0.0 &&
                        R1[8] == 1.0);
            memcpy(U0, U1, sizeof U0);
            memcpy(F, Fn, sizeof F);
            checked++;
        }
    }
    assert_int_equal(checked, 20000);
}

/* det F <= 0 in the plane or through the thickness: a named singular
 * status, never a NaN stretch. */
static void test_inverted_f_is_refused(void **state)
{
    (void)state;
    double U0[9], R1[9], U1[9], D[9], S[3];
    pf_mat3_identity(U0);
    double flip[9] = {-1, 0, 0, 0, 1, 0, 0, 0, 1}, flat[9] = {1, 0, 0, 0, 1, 0, 0, 0, 0};
    assert_int_equal(pf_xblock_kinematics_plane(U0, flip, R1, U1, D, S).code,
                     PF_ERR_SINGULAR);
    assert_int_equal(pf_xblock_kinematics_plane(U0, flat, R1, U1, D, S).code,
                     PF_ERR_SINGULAR);
}

/* The whole-block form (pf_xblock_kinematics_lanes, the point host's) is
 * the point form and pf_xblock_stage_new to the bit, for blocks of whole
 * chunks, a chunk and a rest, and less than a chunk; one inverted F
 * anywhere in the block fails it. */
static void test_block_form_is_the_point_form(void **state)
{
    (void)state;
    static const int sizes[5] = {1, 7, 8, 13, 24};
    for (int z = 0; z < 5; z++) {
        int n = sizes[z];
        pf_xblock w, v;
        assert_true(pf_xblock_alloc(&w, n, 0) && pf_xblock_alloc(&v, n, 0));
        double Fp[24][9], Up[24][9], Fc[5 * 24], Uc[4 * 24], U1c[4 * 24];
        for (int i = 0; i < n; i++) {
            pf_mat3_identity(Fp[i]), pf_mat3_identity(Up[i]);
            for (int j = 0; j < 4; j++)
                Uc[i + j * n] = j < 3 ? 1.0 : 0.0;
        }
        for (int k = 0; k < 60; k++) {
            for (int i = 0; i < n; i++) {
                double Fn[9], R1[9], U1[9], D[9], S[3];
                next_f(Fp[i], 1000 * z + 100 * i + k, Fn);
                const double col[5] = {Fn[0], Fn[4], Fn[8], Fn[1], Fn[3]};
                for (int j = 0; j < 5; j++)
                    Fc[i + j * n] = col[j];
                assert_int_equal(pf_xblock_kinematics_plane(Up[i], Fn, R1, U1, D, S).code,
                                 PF_OK);
                pf_xblock_stage_new(&v, n, i, 1, D, S, U1, Fn);
                memcpy(Fp[i], Fn, sizeof Fn), memcpy(Up[i], U1, sizeof U1);
            }
            assert_int_equal(pf_xblock_kinematics_lanes(&w, n, Fc, Uc, U1c), 0);
            for (int j = 0; j < 4 * n; j++) {
                assert_true(same_bits(w.strain[j], v.strain[j]));
                assert_true(same_bits(w.stretch1[j], v.stretch1[j]));
                assert_true(same_bits(U1c[j], v.stretch1[j]));
            }
            for (int j = 0; j < n; j++)
                assert_true(same_bits(w.spin[j], v.spin[j]));
            for (int j = 0; j < 5 * n; j++)
                assert_true(same_bits(w.defgrad1[j], v.defgrad1[j]));
            memcpy(Uc, U1c, 4 * (size_t)n * sizeof(double));
        }
        Fc[n - 1] = -Fc[n - 1];   /* the last point's first row: det F < 0 */
        Fc[n - 1 + 3 * n] = -Fc[n - 1 + 3 * n];
        assert_int_equal(pf_xblock_kinematics_lanes(&w, n, Fc, Uc, U1c), -1);
        pf_xblock_free(&w), pf_xblock_free(&v);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fast_path_is_the_general_formula),
        cmocka_unit_test(test_inverted_f_is_refused),
        cmocka_unit_test(test_block_form_is_the_point_form),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
