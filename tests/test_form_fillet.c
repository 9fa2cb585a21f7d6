/* A membrane strip drawn over a die's fillet, the mechanism that makes the
 * woven hemisphere's punch force depend on the mesh (docs/forming.md, "The
 * punch force against the mesh").  The strip lies on the die's flat top, wraps
 * its 5 mm fillet by 90 deg and hangs down the bore; its flange end is held
 * back by T1 (a *CLOAD), its bore end pulled down at constant speed.  Closed
 * form, the belt-friction (capstan) law of a belt sliding over a drum:
 *   T2 = T1 exp(mu theta),  theta = pi / 2.
 * The contact is node to surface: a strip whose elements are long against
 * the fillet turns at a few nodes, each of which takes more than its share
 * of friction (a node turning the strip by phi, its normal on the bisector,
 * passes (1 + mu tan(phi/2)) / (1 - mu tan(phi/2)) > exp(mu phi); one on the
 * flat top's edge, its normal vertical, 1 / (cos phi - mu sin phi), which
 * locks beyond tan(phi) = 1 / mu).  The mean of T2 / T1 over the pull must
 * match the discretised strip's closed form (polygon below) to 1 % from 4.3
 * mm elements down, and approach exp(mu theta) as they shrink, to 1 % on the
 * finest (1.1 mm, an eighth of the fillet's arc). */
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

#define MU 0.3
#define T1 10.0         /* N, the flange end's hold-back */
#define BORE 500.0      /* mm: the die's opening, large so that the strip is straight across */
#define FILLET 5.0
#define THICK 1.0
#define GAP 1e-2        /* mm: the initial clearance of every node (the width
                         * across the round bore takes 0.004) */
#define L1 16.0         /* mm of strip on the flat top */
#define L2 10.0         /* mm of strip down the bore */
#define SPEED 20.0      /* mm/s: the pull */
#define HOLD 0.05       /* s: T1 ramped in, the bore end held */
#define PULL 0.5        /* s of pulling (10 mm) */
#define STRIP_LENGTH (L1 + 0.5 * M_PI * (FILLET + 0.5 * THICK + GAP) + L2)

typedef struct {
    pf_form_case fc;
    pf_form_membrane mb;
    int n;              /* elements along the strip */
    double sum;         /* of T2 over the sampled rows */
    int rows;
} strip;

/* The mid-surface point at arc length s from the flange end. */
static void path(double s, double x[3])
{
    double rf = FILLET + 0.5 * THICK + GAP, arc = 0.5 * M_PI * rf;
    double cx = BORE + FILLET, cz = -FILLET;
    if (s <= L1) {
        x[0] = cx + L1 - s, x[2] = cz + rf;
    } else if (s <= L1 + arc) {
        double a = (s - L1) / rf;
        x[0] = cx - rf * sin(a), x[2] = cz + rf * cos(a);
    } else {
        x[0] = cx - rf, x[2] = cz - (s - L1 - arc);
    }
}

/* The case text: n elements of equal length along the path, 2 mm wide. */
static char *strip_case(int n)
{
    char *text = NULL;
    size_t len = 0;
    FILE *o = open_memstream(&text, &len);
    assert_non_null(o);
    double total = STRIP_LENGTH, x[3];
    fprintf(o, "*NODE\n");
    for (int i = 0; i <= n; i++) {
        path(total * i / n, x);
        fprintf(o, " %d, %.17g, 0., %.17g\n %d, %.17g, 2., %.17g\n", 2 * i + 1, x[0], x[2],
                2 * i + 2, x[0], x[2]);
    }
    fprintf(o, "*ELEMENT, TYPE=M3D4R, ELSET=STRIP\n");
    for (int i = 0; i < n; i++)
        fprintf(o, " %d, %d, %d, %d, %d\n", i + 1, 2 * i + 1, 2 * i + 3, 2 * i + 4, 2 * i + 2);
    fprintf(o, "*NSET, NSET=HELD\n 1, 2\n*NSET, NSET=PULLED\n %d, %d\n", 2 * n + 1, 2 * n + 2);
    fprintf(o, "*NSET, NSET=ALL, GENERATE\n 1, %d, 1\n", 2 * n + 2);
    fprintf(o, "*SECTION CONTROLS, NAME=HG, HOURGLASS=ENHANCED\n"
               "*MEMBRANE SECTION, ELSET=STRIP, MATERIAL=PF_ISO_STRIP, CONTROLS=HG\n %g\n"
               "*MATERIAL, NAME=PF_ISO_STRIP\n*DENSITY\n 1e-6,\n"
               "*USER MATERIAL, CONSTANTS=2\n 1000., 0.\n"
               "*TOOL, NAME=DIE, TYPE=DIE, RADIUS=%g, FILLET=%g\n 0., 0., 0., 0., 0., 1.\n"
               "*SURFACE INTERACTION, NAME=FRIC\n*FRICTION\n %g\n"
               "*CONTACT DAMPING, DEFINITION=CRITICAL DAMPING FRACTION\n 0.1\n"
               "*CONTACT PAIR, INTERACTION=FRIC\n STRIP, DIE\n"
               "*AMPLITUDE, NAME=LOAD\n 0., 0., %g, 1., 1., 1.\n"
               "*AMPLITUDE, NAME=PULL\n 0., 0., %g, 0., %g, 1., 1., 1.\n"
               "*STEP\n*DYNAMIC, EXPLICIT\n , %g\n"
               "*BOUNDARY\n ALL, 2, 2\n DIE, 1, 3\n PULLED, 1, 1\n"
               "*BOUNDARY, TYPE=VELOCITY, AMPLITUDE=PULL\n PULLED, 3, 3, %g\n"
               "*CLOAD, AMPLITUDE=LOAD\n HELD, 1, %g\n"
               "*OUTPUT, FIELD, NUMBER INTERVAL=1\n*OUTPUT, HISTORY, NUMBER INTERVAL=2000\n"
               "*END STEP\n",
            THICK, BORE, FILLET, MU, 0.8 * HOLD, HOLD, 1.2 * HOLD, HOLD + PULL, -SPEED,
            0.5 * T1);
    fclose(o);
    return text;
}

/* T2, the pulled end's reaction, over the second half of the pull (the
 * strip in steady sliding over the fillet). */
static int sample(void *ctx, const pf_form_run *r)
{
    strip *c = ctx;
    const double *rf = pf_form_run_reaction(r);
    if (pf_form_run_energy(r)->time >= HOLD + 0.5 * PULL) {
        c->sum += -(rf[3 * 2 * c->n + 2] + rf[3 * (2 * c->n + 1) + 2]);
        c->rows++;
    }
    return 0;
}

static double ratio(int n)
{
    strip c;
    memset(&c, 0, sizeof c);
    c.n = n;
    char *text = strip_case(n);
    form_test_read("test_form_fillet.c (strip)", text, &c.fc);
    free(text);
    form_test_open(&c.fc, &c.mb, 64);
    pf_form_job job = form_test_job(&c.fc, &c.mb, NULL, sample, &c);
    form_test_run(&job);
    pf_form_membrane_close(&c.mb);
    pf_form_case_free(&c.fc);
    assert_true(c.rows > 100);
    return c.sum / c.rows / T1;
}

/* The closed form of the discretised strip: nodes on the arc (radius rf,
 * the mid-surface's) h apart, each turning it by d = h / rf with its normal
 * on the bisector, pass (1 + mu tan(d/2)) / (1 - mu tan(d/2)) each, over
 * theta / d of them; -> exp(mu theta) as h -> 0, its error
 * mu theta (1 + mu^2) d^2 / 12 to the first order: order 2. */
static double polygon(double h)
{
    double d = h / (FILLET + 0.5 * THICK + GAP), m = MU * tan(0.5 * d);
    return pow((1.0 + m) / (1.0 - m), 0.5 * M_PI / d);
}

static void test_capstan(void **state)
{
    (void)state;
    const double exact = exp(MU * 0.5 * M_PI);
    const int n[] = {4, 8, 16, 32};     /* elements of 8.7 .. 1.1 mm; the fillet's arc is 8.7 mm */
    double err[4];
    for (int i = 0; i < 4; i++) {
        double h = STRIP_LENGTH / n[i], q = ratio(n[i]), p = polygon(h);
        err[i] = q / exact - 1.0;
        print_message("%2d elements of %.3f mm: T2 / T1 = %.4f; exp(mu pi / 2) = %.4f (%+.2f %%"
                      "), the polygon's %.4f (%+.2f %%)", n[i], h, q, exact, 100.0 * err[i], p,
                      100.0 * (q / p - 1.0));
        if (i > 0)
            print_message(", order %.2f", log2(fabs(err[i - 1] / err[i])));
        print_message("\n");
        if (i > 0)
            assert_true(fabs(q / p - 1.0) < 0.01);
    }
    for (int i = 1; i < 4; i++)
        assert_true(fabs(err[i]) < fabs(err[i - 1]));
    assert_true(fabs(err[3]) < 0.01);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_capstan)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
