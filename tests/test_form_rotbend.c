/* A strip of S4R shells on M3D4R membranes bent at constant rate in the
 * forming host, against the rotation-bending rig (driver/rigs/
 * rotation_bending.h) on the same section through the same vugens_, for the
 * elastic, Voigt-Kelvin and generalized Maxwell laws (PF_BEND_ELASTIC,
 * PF_BEND_VK, PF_BEND_MAXWELL), on 4 and 8 elements (VK on 16 too).
 *
 * The strip: L x W = 20 x 25 mm, t = 0.2 mm, ne x 1 elements, x = 0 clamped,
 * the end x = L turned about y and free to move (the rig's bending length
 * bent to uniform curvature phi / L), the end's reaction moment against the
 * rig's shaft moment.  The speed: the rig's 10 rpm after a smooth start, the
 * end's angular velocity rising as a quintic smooth step over TS = 0.1 s,
 * and the rig driven by the same rotation (DRIVE=RECORD: the rotation the
 * shells' end is given, integrated from the same velocity table).  Why not
 * a step in speed, as tests/test_form_shell.c's Voigt-Kelvin case has: the
 * elastic strip has nothing to damp the ringing it sets off (its first
 * bending period is some 0.04 s) and the Maxwell branches little (their
 * relaxation times, 2 s and 0.2 s, are long against it): with the step the
 * end moment was off the rig's by up to 15 % (elastic) and 5 % (Maxwell)
 * from 0.1 s on, against 1.2 % for Voigt-Kelvin; the rig has no inertia. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "driver/cases/form_case.h"
#include "driver/rigs/rotation_bending.h"
#include "tests/support/check.h"
#include "tests/support/form.h"
#include "tests/support/text.h"

#define LEN 20.0            /* bending length, mm */
#define WID 25.0
#define THK 0.2
#define OMEGA (10.0 * 2.0 * M_PI / 60.0)    /* 10 rpm */
#define PHI 0.5             /* final rotation, rad */
#define TS 0.1              /* the smooth start, s */
#define NS 50               /* velocity table points over the start */
#define NROW 100            /* rows compared */
#define NRIG 5000           /* the rig's increments */

typedef struct {
    const char *elset;
    int nprops, nstatev;
    double props[17];
    int meshes;                 /* 4, 8 (and 16) elements */
    double worst[3], end[3];    /* relative differences allowed on them: the worst from
                                 * TS on, at the end */
} law;

/* Doerr et al. 2017 Table 1 at 10 rpm (VK), its E alone (elastic), the
 * rig-fit fixture's two-branch Maxwell (fixtures/cases/
 * fit_maxwell_rotation_bending.inp).  Measured (worst from TS on; at the
 * end) on 4 / 8 elements: elastic 1.8e-3 / 9.1e-4; -1.6e-4 / -2.2e-5 (the
 * ringing the start leaves, the mesh); Maxwell 1.4e-4 / 8.3e-5; -1.5e-5 /
 * -9.6e-6; VK, on 16 elements too, 3.62e-5 / 3.44e-5 / 3.58e-5; -3.62e-5 /
 * -3.38e-5 / -3.26e-5 (the mesh converging at first order to about
 * -3.1e-5; the section's dashpot implicit, form_shell.h: with the rotary
 * inertia that carried it, 4.0e-5 / 5.9e-5 worst on 4 / 8). */
static const law LAWS[3] = {
    {"PF_BEND_ELASTIC_STRIP", 8, 3, {THK, 1, 0, 90, 1, 1, 0, 125}, 2, {2.5e-3, 1.2e-3},
     {2.5e-4, 4e-5}},
    {"PF_BEND_VK_T1", 12, 7, {THK, 1, 0, 90, 1, 1, 0, 125, 250, 0, 0, 1}, 3,
     {3.7e-5, 3.5e-5, 3.65e-5}, {3.7e-5, 3.45e-5, 3.3e-5}},
    {"PF_BEND_MAXWELL_TAPE", 17, 11,
     {THK, 1, 0, 90, 1, 1, 0, 50, 2, 500, 1000, 0, 0, 500, 100, 0, 0}, 2,
     {2.5e-4, 1.5e-4}, {3e-5, 2e-5}},
};

/* ---- the end's rotation ---- */

static double smooth(double u)
{
    return u >= 1.0 ? 1.0 : u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
}

static double step_time(void)
{
    return PHI / OMEGA + 0.5 * TS;      /* the smooth start lags TS / 2 */
}

/* The velocity table (amplitude of OMEGA) at point j = 0..NS, then 1 to the
 * end; phi at its points, exact for the host's linear interpolation. */
static void table(double t[NS + 2], double a[NS + 2], double phi[NS + 2])
{
    for (int j = 0; j <= NS; j++)
        t[j] = TS * j / NS, a[j] = smooth((double)j / NS);
    t[NS + 1] = step_time(), a[NS + 1] = 1.0;
    phi[0] = 0.0;
    for (int j = 1; j <= NS + 1; j++)
        phi[j] = phi[j - 1] + 0.5 * OMEGA * (a[j] + a[j - 1]) * (t[j] - t[j - 1]);
}

/* ---- the shells ---- */

static char *strip_case(const law *l, int ne)
{
    double t[NS + 2], a[NS + 2], phi[NS + 2];
    table(t, a, phi);
    text_buf b;
    text_open(&b, 40000);
    form_test_strip(&b, ne, LEN, WID, l->elset);
    text_put(&b, "*NSET, NSET=CLAMP\n 1, %d\n*NSET, NSET=END\n %d, %d\n"
                 "*MEMBRANE SECTION, ELSET=PLY, MATERIAL=PF_ISO_PLY\n %g\n"
                 "*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n 1.5e-9\n"
                 "*USER MATERIAL, CONSTANTS=2\n 125., 0.\n"
                 "*SHELL GENERAL SECTION, ELSET=%s, USER, PROPERTIES=%d, VARIABLES=%d\n %g\n",
             ne + 2, ne + 1, 2 * ne + 2, THK, l->elset, l->nprops, l->nstatev, THK);
    for (int p = 0; p < l->nprops; p++)
        text_put(&b, "%s%.17g%s", p % 8 ? ", " : " ", l->props[p],
                 p % 8 == 7 || p == l->nprops - 1 ? "\n" : "");
    text_put(&b, "*AMPLITUDE, NAME=SPEED\n");
    for (int j = 0; j <= NS + 1; j++)
        text_put(&b, " %.17g, %.17g\n", t[j], a[j]);
    text_put(&b, "*STEP\n*DYNAMIC, EXPLICIT\n , %.17g\n*BOUNDARY\n CLAMP, ENCASTRE\n"
                 "*BOUNDARY, TYPE=VELOCITY, AMPLITUDE=SPEED\n END, 5, 5, %.17g\n"
                 "*OUTPUT, HISTORY, NUMBER INTERVAL=%d\n*END STEP\n",
             step_time(), OMEGA, NROW);
    return b.b;
}

/* The history of the reaction moment about y on the node set END. */
typedef struct {
    const pf_form_set *end;
    const pf_form_shell *sh;
    int nrow;
    double t[NROW + 1], m[NROW + 1];
} end_moment;

static int end_row(void *ctx, const pf_form_run *r)
{
    end_moment *h = ctx;
    if (h->nrow > NROW)
        return 1;
    double m = 0.0;
    for (int k = 0; k < h->end->n; k++)
        m += h->sh->react[3 * h->end->item[k] + 1];
    h->t[h->nrow] = pf_form_run_energy(r)->time, h->m[h->nrow++] = m;
    return 0;
}

static void run_strip(const law *l, int ne, end_moment *h)
{
    pf_form_case fc;
    pf_form_membrane mb;
    pf_form_shell sh;
    char *txt = strip_case(l, ne);
    form_test_read("strip.inp", txt, &fc);
    free(txt);
    form_test_open_shells(&fc, &mb, &sh, 64);
    memset(h, 0, sizeof *h);
    h->end = pf_form_mesh_find_set(&fc.mesh, PF_FORM_NSET, "END"), h->sh = &sh;
    assert_non_null(h->end);
    pf_form_job job = form_test_job(&fc, &mb, NULL, end_row, h);
    job.step.sh = &sh;
    form_test_run(&job);
    h->end = NULL, h->sh = NULL;
    pf_form_shell_close(&sh);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
    assert_int_equal(h->nrow, NROW + 1);
}

/* ---- the rig ---- */

/* The rig's shaft moment at the rows' times (NROW + 1 rows, uniform in time). */
static void run_rig(const law *l, pf_rig_table *tab)
{
    double t[NS + 2], a[NS + 2], phi[NS + 2];
    table(t, a, phi);
    pf_entries e;
    pf_entries_builtin(&e);
    pf_section_case sec = {0};
    snprintf(sec.elset, sizeof sec.elset, "%s", l->elset);
    sec.thickness = THK, sec.nprops = l->nprops, sec.nstatev = l->nstatev;
    sec.props = (double *)l->props;
    pf_rotbend_setup rs = {.rpm = 10.0, .length = LEN, .width = WID, .phi_max = PHI,
                           .n = NRIG, .every = NRIG / NROW, .entry = PF_SENTRY_VUGENS,
                           .record = 1, .rec_n = NS + 2, .rec_t = t, .rec_phi = phi};
    char err[512];
    int rc = pf_rotbend_run(&sec, &e, &rs, tab, err, sizeof err);
    PF_ASSERT_OK(rc, err);
    assert_int_equal(tab->nrows, NROW + 1);
}

/* The rig's moment at time t: its rows (time, rotation, curvature, moment,
 * SM1) linear between, the shells' rows ending at most an increment after
 * the rig's. */
static double rig_moment(const pf_rig_table *tab, double t)
{
    double h = step_time() / NROW;
    int i = (int)fmin(floor(t / h), NROW - 1);
    const double *r0 = tab->v + (size_t)i * tab->ncols, *r1 = r0 + tab->ncols;
    return r0[3] + (r1[3] - r0[3]) * (t - r0[0]) / (r1[0] - r0[0]);
}

static void test_rotation_bending_laws(void **state)
{
    (void)state;
    for (int k = 0; k < 3; k++) {
        const law *l = &LAWS[k];
        pf_rig_table tab;
        run_rig(l, &tab);
        for (int q = 0; q < l->meshes; q++) {
            int ne = 4 << q;
            end_moment s;
            run_strip(l, ne, &s);
            double worst = 0.0;
            for (int i = 0; i <= NROW; i++)
                if (s.t[i] >= TS)
                    worst = fmax(worst, fabs(s.m[i] / rig_moment(&tab, s.t[i]) - 1.0));
            double mr = tab.v[(size_t)NROW * tab.ncols + 3], end = s.m[NROW] / mr - 1.0;
            print_message("%-21s %d shells: end moment %.9g N mm at phi = %.3g (rig %.9g, "
                          "%+.2e); worst relative difference from t = %g s on: %.2e\n",
                          l->elset, ne, s.m[NROW], PHI, mr, end, TS, worst);
            assert_true(worst < l->worst[q]);
            assert_true(fabs(end) < l->end[q]);
        }
        pf_rig_table_free(&tab);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rotation_bending_laws),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
