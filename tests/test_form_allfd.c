/* `plyform form`'s history: the friction dissipation per tool (ALLFD_TOOL)
 * and of the contact between plies (ALLFD_PLIES), after the other columns,
 * add up to ALLFD in every row (the host's own sum, in the same order: to
 * the bit, as the CSV prints every double exactly).
 *
 * The case: two plies between a fixed die and a free holder pressed by
 * 100 N over 2 ms, the upper ply then pulled along x at 10 mm/s (a shorter
 * copy of fixtures/forming/stack_two_plies.inp): Coulomb mu = 0.3 against
 * the holder and the die, the PF_FRIC law between the plies; the lower ply
 * held in y and at its edge x = 0 in x, so that the upper one drags it
 * over the die, stretching it: each of the three dissipates. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "tests/support/cli.h"

#define CASE                                                                               \
    "*BLANK, LENGTH=26, WIDTH=26, SIZE=2, NAME=PLY1\n"                                      \
    "*BLANK, LENGTH=20, WIDTH=20, SIZE=2, NAME=PLY2, Z=0.3, FIRST NODE=1001, "             \
    "FIRST ELEMENT=1001\n"                                                                 \
    "*MEMBRANE SECTION, ELSET=PLY1, MATERIAL=PF_ISO_PLY\n 0.3\n"                           \
    "*MEMBRANE SECTION, ELSET=PLY2, MATERIAL=PF_ISO_PLY\n 0.3\n"                           \
    "*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n 1.0e-09,\n*USER MATERIAL, CONSTANTS=2\n"       \
    " 1000., 0.\n"                                                                         \
    "*TOOL, NAME=HOLDER, TYPE=PLANE, MASS=1e-4\n 0., 0., 0.45, 0., 0., -1.\n"              \
    "*TOOL, NAME=DIE, TYPE=PLANE\n 0., 0., -0.15, 0., 0., 1.\n"                            \
    "*SURFACE, TYPE=ELEMENT, NAME=LOWER\n PLY1, SPOS\n"                                    \
    "*SURFACE, TYPE=ELEMENT, NAME=UPPER\n PLY2\n"                                          \
    "*SURFACE INTERACTION, NAME=FRIC\n*FRICTION\n 0.3\n"                                   \
    "*CONTACT DAMPING, DEFINITION=CRITICAL DAMPING FRACTION\n 0.3\n"                       \
    "*SURFACE INTERACTION, NAME=PF_FRIC_PLY, USER, PROPERTIES=7, DEPVAR=8\n"               \
    " 1000., 100., 0.2, 0.01, 0.005, 0., 0.\n"                                             \
    "*CONTACT PAIR, INTERACTION=FRIC\n PLY2, HOLDER\n PLY1, DIE\n"                         \
    "*CONTACT PAIR, INTERACTION=PF_FRIC_PLY\n UPPER, LOWER\n"                              \
    "*AMPLITUDE, NAME=LOAD\n 0., 0., 0.002, 1., 0.006, 1.\n"                               \
    "*AMPLITUDE, NAME=PULL\n 0., 0., 0.003, 0., 0.0035, 1., 0.006, 1.\n"                   \
    "*STEP\n*DYNAMIC, EXPLICIT\n , 0.006\n"                                                \
    "*BOUNDARY\n HOLDER, 1, 2\n DIE, 1, 3\n PLY1, 2, 2\n PLY1_XMIN, 1, 1\n PLY2, 2, 2\n"     \
    "*BOUNDARY, TYPE=VELOCITY, AMPLITUDE=PULL\n PLY2, 1, 1, 10.\n"                         \
    "*CLOAD, AMPLITUDE=LOAD\n HOLDER, 3, -100.\n"                                          \
    "*OUTPUT, FIELD, NUMBER INTERVAL=1\n*OUTPUT, HISTORY, NUMBER INTERVAL=60\n*END STEP\n"

static void test_allfd_columns_add_up(void **state)
{
    (void)state;
    char err[4096];
    cli_write("stack.inp", CASE);
    int rc = cli_plyform("form %s/stack.inp -o %s -q", err, sizeof err);
    if (rc != 0)
        print_error("%s\n", err);
    assert_int_equal(rc, 0);
    pf_table h;
    cli_load("stack_history.csv", &h);
    static const char *const part[] = {"ALLFD_HOLDER", "ALLFD_DIE", "ALLFD_PLIES"};
    int c0 = pf_table_col(&h, "ALLFD");
    assert_true(c0 >= 0);
    /* the three are the last columns, in this order */
    for (int i = 0; i < 3; i++)
        assert_int_equal(pf_table_col(&h, part[i]), h.ncols - 3 + i);
    assert_int_equal(h.nrows, 61);
    double worst = 0.0;
    for (int r = 0; r < h.nrows; r++) {
        double sum = 0.0;
        for (int i = 0; i < 3; i++)
            sum += cli_cell(&h, r, part[i]);
        worst = fmax(worst, fabs(sum - cli_cell(&h, r, "ALLFD")));
    }
    int last = h.nrows - 1;
    print_message("last row: ALLFD %.6g = holder %.6g + die %.6g + plies %.6g N mm; largest "
                  "|sum - ALLFD| over %d rows %.3g\n", cli_cell(&h, last, "ALLFD"),
                  cli_cell(&h, last, part[0]), cli_cell(&h, last, part[1]),
                  cli_cell(&h, last, part[2]), h.nrows, worst);
    assert_true(worst == 0.0);
    for (int i = 0; i < 3; i++)   /* each dissipates */
        assert_true(cli_cell(&h, last, part[i]) > 1e-3 * cli_cell(&h, last, "ALLFD"));
    pf_table_free(&h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_allfd_columns_add_up)};
    return cmocka_run_group_tests(tests, cli_setup, cli_teardown);
}
