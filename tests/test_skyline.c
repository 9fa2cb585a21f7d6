/* The profile Cholesky of driver/hosts/skyline.h against dense arithmetic:
 * a banded SPD matrix with a ragged profile (the 1D Laplacian plus a
 * diagonal and some longer couplings) solved for a known x, the solution
 * back to rounding; a matrix that is not positive definite refused at its
 * row; the reverse Cuthill-McKee order of a ladder graph numbered badly
 * (rungs last) brought to a band of two rungs. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>

#include "driver/hosts/skyline.h"
#include "tests/support/check.h"

#define N 12

static double *entry(pf_skyline *s, int i, int j)
{
    return s->L + s->at[i] - i + j;
}

static void test_solve(void **state)
{
    (void)state;
    int first[N];
    double a[N][N] = {{0}}, x[N], b[N];
    for (int i = 0; i < N; i++) {
        a[i][i] = 2.5 + 0.1 * i;
        if (i > 0)
            a[i][i - 1] = a[i - 1][i] = -1.0;
        if (i >= 4 && i % 3 == 0)     /* a longer coupling: the profile is ragged */
            a[i][i - 4] = a[i - 4][i] = 0.3;
        first[i] = i >= 4 && i % 3 == 0 ? i - 4 : i > 0 ? i - 1 : 0;
        x[i] = sin(1.0 + i);
    }
    pf_skyline s;
    assert_int_equal(pf_skyline_open(&s, N, first), 0);
    for (int i = 0; i < N; i++)
        for (int j = first[i]; j <= i; j++)
            *entry(&s, i, j) = a[i][j];
    for (int i = 0; i < N; i++) {
        b[i] = 0.0;
        for (int j = 0; j < N; j++)
            b[i] += a[i][j] * x[j];
    }
    int row = -1;
    assert_int_equal(pf_skyline_factor(&s, &row), 0);
    pf_skyline_solve(&s, b);
    for (int i = 0; i < N; i++)
        PF_ASSERT_NEAR(b[i], x[i], 1e-14);
    /* not positive definite: the row whose pivot fails */
    pf_skyline_zero(&s);
    for (int i = 0; i < N; i++)
        for (int j = first[i]; j <= i; j++)
            *entry(&s, i, j) = i == 7 && j == 7 ? -a[i][j] : a[i][j];
    assert_int_equal(pf_skyline_factor(&s, &row), -1);
    assert_int_equal(row, 7);
    pf_skyline_close(&s);
}

/* A ladder of 8 rungs, rails 0..7 and 8..15 numbered so that each rung
 * joins k and 15 - k: natural bandwidth 15, the order's at most 3. */
static void test_rcm(void **state)
{
    (void)state;
    enum { R = 8, V = 2 * R };
    int start[V + 1] = {0}, adj[6 * V], perm[V], work[V], pos[V], n = 0;
    for (int v = 0; v < V; v++) {
        int rail = v < R ? v : V - 1 - v, other = V - 1 - v;
        adj[n++] = other;
        if (rail > 0)
            adj[n++] = v < R ? v - 1 : v + 1;
        if (rail < R - 1)
            adj[n++] = v < R ? v + 1 : v - 1;
        start[v + 1] = n;
    }
    pf_skyline_rcm(V, start, adj, perm, work);
    for (int k = 0; k < V; k++)
        pos[perm[k]] = k;
    int band = 0, seen = 0;
    for (int v = 0; v < V; v++) {
        seen |= 1 << pos[v];
        for (int j = start[v]; j < start[v + 1]; j++)
            band = abs(pos[v] - pos[adj[j]]) > band ? abs(pos[v] - pos[adj[j]]) : band;
    }
    assert_int_equal(seen, (1 << V) - 1);   /* a permutation */
    assert_true(band <= 3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_solve),
        cmocka_unit_test(test_rcm),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
