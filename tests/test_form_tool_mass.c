/* A free tool's mass in the contact penalty (driver/hosts/form_contact.h,
 * pf_form_contact_share_mass).
 *   The oscillator: a light plane tool (1e-7 t) pressed by 1 N on 100 nodes
 *     held still (1e-6 t each), the contact of driver/hosts/form_contact.h,
 *     the tool moved by central differences.  The penalty on the two-body
 *     masses has omega dt = sqrt(alpha M_c / (m + M_c)) = 0.31607, so the
 *     tool is stable when integrated at up to 2 / 0.31607 = 6.33 times the
 *     increment the penalty was set for (kn ~ 1 / dt^2: the masses times c^2
 *     at c dt give the same kn) and unstable beyond; on the nodes' own
 *     masses (no share) it is unstable at the increment itself (omega dt =
 *     sqrt(alpha M_c / m) = 10).
 *   The band: M_c counts every node within a thickness of the tool,
 *     the ones the contact's clearance bound skips included.
 *   The host: a ply on the die under a holder of 1e-8 t (M_c / m = 300)
 *     pressed by 0.1 N, 4 ms: the energy balance holds and the holder rests
 *     on the ply. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "driver/hosts/form_contact.h"
#include "driver/hosts/form_tool.h"
#include "tests/support/form.h"

#define NN 100
#define MNODE 1e-6
#define MTOOL 1e-7
#define FORCE 1.0
#define HALF_T 0.1
#define DT 1e-6

/* The tool's largest excursion from its rest position (its penetration
 * under FORCE), over nsteps increments of c DT from rest nudged by 1 % of
 * the penetration, in units of that penetration; share: the two-body
 * masses, else the nodes'. */
static double excursion(double c, int share, int nsteps)
{
    double x[3 * NN], v[3 * NN] = {0}, m[NN], mp[NN], off[NN], f[3 * NN];
    for (int k = 0; k < NN; k++) {
        x[3 * k] = k % 10, x[3 * k + 1] = k / 10, x[3 * k + 2] = 0.0;
        m[k] = MNODE, off[k] = HALF_T;
    }
    pf_form_tool t = {.kind = PF_FORM_TOOL_PLANE, .name = "HOLDER", .axis = {0, 0, -1}};
    t.ref[2] = HALF_T;
    /* every node lies within a thickness of the tool: M_c = NN MNODE */
    double beta = share ? MTOOL / (MTOOL + NN * MNODE) : 1.0;
    for (int k = 0; k < NN; k++)
        mp[k] = c * c * m[k];
    /* the static penetration F / sum kn, kn = alpha beta m / DT^2 */
    double pen = FORCE * DT * DT / (PF_FORM_CONTACT_ALPHA * beta * NN * MNODE);
    pf_form_law law = {.kind = PF_FORM_LAW_COULOMB};
    pf_form_contact *ct;
    char err[256];
    assert_int_equal(pf_form_contact_open(&ct, NN, &law, err, sizeof err), 0);
    if (share)  /* the tool's mass times c^2 too: the same beta */
        pf_form_contact_share_mass(ct, c * c * MTOOL);
    double z = -1.01 * pen, vz = 0.0, worst = 0.0;
    for (int n = 0; n < nsteps; n++) {
        double ft[3];
        t.offset[2] = z;
        memset(f, 0, sizeof f);
        assert_int_equal(pf_form_contact_apply(ct, &t, NN, x, v, mp, off, c * DT, f, ft, err,
                                               sizeof err), 0);
        vz += c * DT * (ft[2] - FORCE) / MTOOL;
        z += c * DT * vz;
        worst = fmax(worst, fabs(z + pen) / pen);
        if (!(worst < 1e6))
            break;
    }
    pf_form_contact_close(ct);
    return worst;
}

static void test_light_tool_oscillator(void **state)
{
    (void)state;
    const double cs[] = {1.0, 3.0, 6.2, 6.45, 8.0};
    double e[5];
    for (int i = 0; i < 5; i++)
        e[i] = excursion(cs[i], 1, 400);
    double alone = excursion(1.0, 0, 400);
    print_message("shared masses, excursion / penetration at 1, 3, 6.2, 6.45, 8 times the "
                  "increment: %.3g %.3g %.3g %.3g %.3g (limit 6.33); the nodes' own masses at "
                  "1: %.3g\n", e[0], e[1], e[2], e[3], e[4], alone);
    /* bounded: the 1 % nudge, amplified near the limit by at most
     * 1 / sqrt(1 - (omega dt / 2)^2) = 5 at 6.2 */
    assert_true(e[0] < 0.02 && e[1] < 0.05 && e[2] < 0.1);
    assert_true(e[3] > 100.0 && e[4] > 100.0);
    assert_true(alone > 100.0);
}

/* ---- the band: M_c from the apply's own distances ---- */

/* 200 nodes of distinct masses below a free plane tool (axis -z), node 0
 * pressed into it, the others drifting up and down through the band of a
 * thickness at their own speeds, the tool moving down: at every apply node
 * 0's normal force is kn (-gap) with kn = alpha beta m_0 / dt^2, beta from
 * M_c summed over every node whose distance is below 3 half thicknesses
 * (worked out here for each node, as the contact's clearance bound skips
 * most of them).  A node the bound skipped inside the band would change
 * beta in its 3rd digit or more (each node's mass is 1/200 of M_c or so). */
#define NB 200
static void test_share_counts_the_band(void **state)
{
    (void)state;
    double x[3 * NB], v[3 * NB] = {0}, m[NB], off[NB], f[3 * NB], w[NB];
    for (int k = 0; k < NB; k++) {
        x[3 * k] = k % 20, x[3 * k + 1] = k / 20;
        x[3 * k + 2] = k == 0 ? 0.001 : -0.05 * (k % 37);   /* 0 to 1.8 below */
        w[k] = k == 0 ? 0.0 : 4e-3 * ((k % 7) - 3);          /* per apply */
        m[k] = MNODE * (1.0 + k / 100.0), off[k] = HALF_T;
    }
    pf_form_tool t = {.kind = PF_FORM_TOOL_PLANE, .name = "HOLDER", .axis = {0, 0, -1}};
    t.ref[2] = HALF_T;
    pf_form_law law = {.kind = PF_FORM_LAW_COULOMB};
    pf_form_contact *ct;
    char err[256];
    assert_int_equal(pf_form_contact_open(&ct, NB, &law, err, sizeof err), 0);
    pf_form_contact_share_mass(ct, MTOOL);
    int nin_min = NB, nin_max = 0;
    double worst = 0.0;
    for (int n = 0; n < 400; n++) {
        double ft[3], nrm[3], mc = 0.0;
        t.offset[2] = -1e-5 * n;
        for (int k = 1; k < NB; k++)
            x[3 * k + 2] += w[k] * (n % 200 < 100 ? 1.0 : -1.0);
        int nin = 0;
        for (int k = 0; k < NB; k++)
            if (pf_form_tool_gap(&t, x + 3 * k, nrm) < 3.0 * off[k])
                mc += m[k], nin++;
        nin_min = nin < nin_min ? nin : nin_min, nin_max = nin > nin_max ? nin : nin_max;
        memset(f, 0, sizeof f);
        assert_int_equal(pf_form_contact_apply(ct, &t, NB, x, v, m, off, DT, f, ft, err,
                                               sizeof err), 0);
        double gap = pf_form_tool_gap(&t, x, nrm) - off[0];
        double kn = PF_FORM_CONTACT_ALPHA * MTOOL / (MTOOL + mc) * m[0] / (DT * DT);
        worst = fmax(worst, fabs(pf_form_contact_force(ct, 0) / (kn * -gap) - 1.0));
    }
    pf_form_contact_close(ct);
    print_message("nodes in the band: %d to %d of %d; node 0's force against kn (-gap) with "
                  "M_c counted here: largest relative difference %.2g\n", nin_min, nin_max, NB,
                  worst);
    assert_true(nin_min < NB / 2 && nin_max > nin_min + 20);
    assert_true(worst < 1e-12);
}

/* ---- the host: a ply under a light holder ---- */

typedef struct {
    pf_form_energy e;
    double uz, uzmax;   /* the holder's displacement, last and largest */
} holder_log;

static int holder_row(void *ctx, const pf_form_run *r)
{
    holder_log *h = ctx;
    double u[3], f[3];
    h->e = *pf_form_run_energy(r);
    pf_form_run_tool(r, 0, u, f);
    h->uz = u[2], h->uzmax = fmax(h->uzmax, fabs(u[2]));
    return 0;
}

static void test_light_holder_in_the_host(void **state)
{
    (void)state;
    static const char text[] =
        "*BLANK, LENGTH=40, WIDTH=40, SIZE=4, NAME=PLY\n"
        "*MEMBRANE SECTION, ELSET=PLY, MATERIAL=PF_ISO_PLY\n 0.2\n"
        "*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n 1.5e-9\n*USER MATERIAL, CONSTANTS=2\n"
        " 1000., 0.\n"
        "*TOOL, NAME=HOLDER, TYPE=PLANE, MASS=1e-8\n 0., 0., 0.1001, 0., 0., -1.\n"
        "*TOOL, NAME=DIE, TYPE=PLANE\n 0., 0., -0.1001, 0., 0., 1.\n"
        "*SURFACE INTERACTION, NAME=FRIC\n*FRICTION\n 0.3\n"
        "*CONTACT DAMPING, DEFINITION=CRITICAL DAMPING FRACTION\n 0.3\n"
        "*CONTACT PAIR, INTERACTION=FRIC\n PLY, HOLDER\n PLY, DIE\n"
        "*AMPLITUDE, NAME=LOAD\n 0., 0., 0.002, 1., 1., 1.\n"
        "*STEP\n*DYNAMIC, EXPLICIT\n , 0.004\n"
        "*BOUNDARY\n HOLDER, 1, 2\n DIE, 1, 3\n PLY, 1, 2\n"
        "*CLOAD, AMPLITUDE=LOAD\n HOLDER, 3, -0.1\n"
        "*OUTPUT, HISTORY, NUMBER INTERVAL=40\n*END STEP\n";
    pf_form_case fc;
    pf_form_membrane mb;
    form_test_read("light_holder.inp", text, &fc);
    form_test_open(&fc, &mb, 64);
    holder_log h;
    memset(&h, 0, sizeof h);
    pf_form_job job = form_test_job(&fc, &mb, NULL, holder_row, &h);
    form_test_run(&job);
    const pf_form_energy *e = &h.e;
    print_message("ply under a 1e-8 t holder, 0.1 N: holder at %.4g mm (largest %.4g), ALLWK "
                  "%.6g, ALLIE %.6g, ALLVD %.6g, ALLKE %.3g, ETOTAL %.3g N mm\n", h.uz,
                  h.uzmax, e->allwk, e->allie, e->allvd, e->allke, e->etotal);
    /* it closes the two gaps of 1e-4 mm and rests on the ply, sunk in by
     * F / sum kn = F dt^2 (m + M_c) / (alpha m M_c), M_c the ply's mass,
     * and the ply into the die (a fixed tool) by F dt^2 / (alpha M_c) */
    double mc = 1.5e-9 * 0.2 * 40 * 40, dt = e->dt;
    double pen = 0.1 * dt * dt * (1e-8 + mc) / (PF_FORM_CONTACT_ALPHA * 1e-8 * mc);
    double die = 0.1 * dt * dt / (PF_FORM_CONTACT_ALPHA * mc), at = -2e-4 - pen - die;
    print_message("predicted: at %.4g mm (penetration %.4g, into the die %.3g)\n", at, pen, die);
    assert_true(fabs(h.uz - at) < 1e-2 * pen && h.uzmax < 1.1 * fabs(h.uz));
    assert_true(fabs(e->etotal) < 1e-3 * e->allwk);
    assert_true(e->allke < 1e-2 * e->allwk);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_light_tool_oscillator),
        cmocka_unit_test(test_share_counts_the_band),
        cmocka_unit_test(test_light_holder_in_the_host),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
