/* The membrane host's whole-block kinematics (pf_xblock_kinematics_lanes_rot,
 * form_membrane.c's stage_lanes) against the point form it replaces there
 * (pf_xblock_kinematics_plane and pf_xblock_stage, the fallback): R1's
 * cosine and sine, the staged strainInc, relSpinInc, stretchNew,
 * defgradNew and U1's columns to the bit, for blocks of less than a chunk,
 * a chunk and a rest, and whole chunks, over increments of a rotating,
 * shearing membrane (each U0 the last U1, as in the host); the Old arrays
 * of pf_xblock_stage_old are pf_xblock_stage's.  A point with det F <= 0
 * anywhere fails the block. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "core/tensor.h"
#include "driver/hosts/xblock.h"

static int same(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

/* Point i's F at increment k: a rotation about e3 of an upper-triangular
 * stretch, a thickness stretch; at k % 5 == 0 a symmetric F (b = 0, no
 * hypot), at k % 3 == 0 a signed zero shear. */
static void f_at(int i, int k, double F[9])
{
    double t = 0.01 * k + 0.3 * i, th = k % 5 == 0 ? 0.0 : 1.7 * sin(t + i);
    double l1 = 1.0 + 0.3 * sin(2.0 * t), l2 = 1.0 - 0.2 * cos(t), g = 0.4 * sin(3.0 * t + i);
    double c = cos(th), s = sin(th), u12 = k % 3 == 0 ? -0.0 : g;
    memset(F, 0, 9 * sizeof(double));
    F[0] = c * l1, F[1] = c * u12 - s * l2;
    F[3] = s * l1, F[4] = s * u12 + c * l2;
    F[8] = 1.0 - 0.1 * sin(t);
}

static void check_block(int n)
{
    pf_xblock w, v;
    assert_true(pf_xblock_alloc(&w, n, 0) && pf_xblock_alloc(&v, n, 0));
    double U0[32][9], F0[32][9], Fc[5 * 32], U1c[6 * 32];
    for (int i = 0; i < n; i++)
        pf_mat3_identity(U0[i]), pf_mat3_identity(F0[i]);
    for (int k = 0; k < 40; k++) {
        double R1[32][9], U1[32][9];
        for (int i = 0; i < n; i++) {
            double F1[9], D[9], S[3];
            f_at(i, k, F1);
            const double col[5] = {F1[0], F1[4], F1[8], F1[1], F1[3]};
            for (int j = 0; j < 5; j++)
                Fc[i + j * n] = col[j];
            assert_int_equal(pf_xblock_kinematics_plane(U0[i], F1, R1[i], U1[i], D, S).code,
                             PF_OK);
            pf_xblock_stage(&v, n, i, 1, D, S, U0[i], U1[i], F0[i], F1);
            pf_xblock_stage_old(&w, n, i, U0[i], F0[i]);
            memcpy(F0[i], F1, sizeof F1);
        }
        assert_int_equal(pf_xblock_kinematics_lanes_rot(&w, n, Fc, w.stretch0, U1c, U1c + 4 * n),
                         0);
        for (int i = 0; i < n; i++) {
            assert_true(same(U1c[i + 4 * n], R1[i][0]) && same(U1c[i + 4 * n], R1[i][4]));
            assert_true(same(U1c[i + 5 * n], R1[i][3]) && same(-U1c[i + 5 * n], R1[i][1]));
            const double u[4] = {U1[i][0], U1[i][4], U1[i][8], U1[i][1]};
            for (int j = 0; j < 4; j++)
                assert_true(same(U1c[i + j * n], u[j]));
            memcpy(U0[i], U1[i], sizeof U1[i]);
        }
        for (int j = 0; j < 4 * n; j++)
            assert_true(same(w.strain[j], v.strain[j]) && same(w.stretch1[j], v.stretch1[j]) &&
                        same(w.stretch0[j], v.stretch0[j]));
        for (int j = 0; j < 5 * n; j++)
            assert_true(same(w.defgrad1[j], v.defgrad1[j]) &&
                        same(w.defgrad0[j], v.defgrad0[j]));
        for (int j = 0; j < n; j++)
            assert_true(same(w.spin[j], v.spin[j]));
    }
    Fc[n / 2] = -Fc[n / 2];   /* point n/2's first row: det F < 0 */
    Fc[n / 2 + 3 * n] = -Fc[n / 2 + 3 * n];
    assert_int_equal(pf_xblock_kinematics_lanes_rot(&w, n, Fc, w.stretch0, U1c, U1c + 4 * n),
                     -1);
    pf_xblock_free(&w), pf_xblock_free(&v);
}

static void test_lanes_rot_is_the_point_form(void **state)
{
    (void)state;
    static const int sizes[5] = {1, 5, 8, 19, 32};
    for (int z = 0; z < 5; z++)
        check_block(sizes[z]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lanes_rot_is_the_point_form),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
