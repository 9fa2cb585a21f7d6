/* The guards of the forming host's vumat_ blocks (pf_xblock_call: 19 arrays
 * of up to 256 points, guard.c's pass over all their words at once, at
 * AVX2 or AVX-512 where the CPU has them): intact guards pass, and one bit
 * changed in any word of any guard, first, last or between, at a block
 * size whose guard is whole vector steps (256 points) or not (1, 3, 37
 * points), is caught and named (the first changed array, the component its
 * furthest changed word belongs to). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "driver/hosts/guard.h"

enum { NG = 19 };

static void flip(double *w)
{
    uint64_t bits;
    memcpy(&bits, w, sizeof bits);
    bits ^= UINT64_C(1) << 17;
    memcpy(w, &bits, sizeof bits);
}

static void check_size(size_t nb)
{
    static char names[NG][16];
    pf_guard g[NG];
    size_t total = 0, gw = pf_guard_words(nb);
    for (int m = 0; m < NG; m++)
        total += (size_t)(m % 6) * nb + gw;
    double *all = calloc(total, sizeof(double)), *p = all;
    assert_non_null(all);
    for (int m = 0; m < NG; m++) {
        snprintf(names[m], sizeof names[m], "array%d", m);
        g[m] = (pf_guard){p, (size_t)(m % 6), nb, PF_GUARD_COLUMNS, names[m], "components"};
        p += g[m].n * nb + gw;
    }
    char err[400];
    pf_guard_arm(g, NG);
    assert_int_equal(pf_guard_check(g, NG, "vumat_", err, sizeof err), 0);
    for (int m = 0; m < NG; m++) {
        double *end = g[m].a + g[m].n * nb;
        const size_t at[4] = {0, gw / 2, gw - 2, gw - 1};
        for (int k = 0; k < 4; k++) {
            flip(&end[at[k]]);
            assert_int_equal(pf_guard_check(g, NG, "vumat_", err, sizeof err), -1);
            char want[400];
            snprintf(want, sizeof want, "vumat_ wrote past %s: components %zu, writes reach at "
                     "least %zu", names[m], g[m].n, g[m].n + at[k] / nb + 1);
            assert_string_equal(err, want);
            flip(&end[at[k]]);
            assert_int_equal(pf_guard_check(g, NG, "vumat_", err, sizeof err), 0);
        }
    }
    free(all);
}

static void test_every_guard_word_is_checked(void **state)
{
    (void)state;
    static const size_t sizes[4] = {1, 3, 37, 256};
    for (int z = 0; z < 4; z++)
        check_size(sizes[z]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_guard_word_is_checked),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
