/* The forming host's threads on a blank of several node chunks: the coarse
 * woven hemisphere (fixtures/forming/hemisphere_woven_coarse.inp, 625 nodes,
 * 576 M3D4R) pressed between the holder and the die, on 1, 2 and 3 threads
 * and with blocks of 256, 64 and 37 elements, gives the same bits of the
 * positions,
 * reactions, tool forces, energies and every node's contact state (the
 * nodal update, the contact's chunks and the element pass are dealt out to
 * the threads, the sums kept in one order): with its Coulomb friction, and
 * with PF_FRIC through vfriction_ on every tool in blocks of 7 nodes.
 * The contact's passes (driver/hosts/form_contact.h) on their own: chunks
 * run in any order, on either thread's buffers, give apply's bits, and the
 * tool's force is the sum of the forces on the nodes in node order. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <plyform/abaqus.h>

#include "driver/cases/form_case.h"
#include "driver/hosts/form_contact.h"
#include "tests/support/check.h"
#include "tests/support/form.h"

#define STEP_TIME 0.006     /* 1200 increments: the holder and the die on the blank */
#define NSV 8               /* PF_FRIC's state variables */
#define NCP (5 + NSV)       /* a node's contact values kept: CPRESS, CSHEAR, slip, status, state */

/* PF_FRIC (mu 0.3 in slip, a stick spring) through vfriction_. */
static const double fric_props[7] = {1000.0, 10.0, 0.3, 0.0, 0.0, 0.0, 0.0};

typedef struct {
    int nn, nt;
    double *x, *react;      /* 3 per node */
    double tf[3][3];        /* the force of the blank on each tool */
    double *cp;             /* NCP per node and tool: the contact's outputs */
    pf_form_energy en;
    long rows;
} last_row;

/* Node k's contact values of c into v[NCP]. */
static void contact_values(const pf_form_contact *c, int k, double v[NCP])
{
    const double *sv = pf_form_contact_state(c, k);
    memset(v, 0, NCP * sizeof(double));
    v[0] = pf_form_contact_cpress(c, k);
    pf_form_contact_cshear(c, k, v + 1);
    v[4] = pf_form_contact_slip(c, k) + 10.0 * pf_form_contact_status(c, k);
    if (sv)
        memcpy(v + 5, sv, NSV * sizeof(double));
}

static int keep_row(void *ctx, const pf_form_run *r)
{
    last_row *l = ctx;
    memcpy(l->x, pf_form_run_x(r), 3 * (size_t)l->nn * sizeof(double));
    memcpy(l->react, pf_form_run_reaction(r), 3 * (size_t)l->nn * sizeof(double));
    for (int k = 0; k < l->nt; k++) {
        double u[3];
        pf_form_run_tool(r, k, u, l->tf[k]);
        for (int i = 0; i < l->nn; i++)
            contact_values(pf_form_run_contact(r, k), i, l->cp + ((size_t)k * l->nn + i) * NCP);
    }
    l->en = *pf_form_run_energy(r);
    l->rows++;
    return 0;
}

/* user: PF_FRIC through vfriction_ on every tool, 7 nodes a call. */
static void run(int nth, int nblock, int user, last_row *l)
{
    pf_form_case fc;
    pf_form_membrane mb;
    form_test_read("fixtures/forming/hemisphere_woven_coarse.inp", NULL, &fc);
    assert_true(fc.mesh.nnode > 2 * 256);    /* more than two chunks of the nodal update */
    assert_true(fc.mesh.nnode > 2 * PF_FORM_CONTACT_CHUNK);
    assert_int_equal(fc.ntools, 3);
    fc.step.time = STEP_TIME;
    fc.step.nthreads = nth;
    for (int k = 0; user && k < fc.ntools; k++) {
        pf_form_law *law = &fc.tools[k].law;
        law->kind = PF_FORM_LAW_USER, law->nblock = 7;
        law->user = (pf_chost_config){.entry = PF_CENTRY_VFRICTION, .vfriction = vfriction_,
                                      .interaction = "PF_FRIC_TOOL", .props = fric_props,
                                      .nprops = 7, .nstatev = NSV};
    }
    memset(l, 0, sizeof *l);
    l->nn = fc.mesh.nnode, l->nt = fc.ntools;
    l->x = calloc(3 * (size_t)l->nn, sizeof(double));
    l->react = calloc(3 * (size_t)l->nn, sizeof(double));
    l->cp = calloc((size_t)l->nt * l->nn * NCP, sizeof(double));
    assert_non_null(l->x);
    assert_non_null(l->react);
    assert_non_null(l->cp);
    form_test_open(&fc, &mb, nblock);
    pf_form_job job = form_test_job(&fc, &mb, NULL, keep_row, l);
    form_test_run(&job);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
}

static void drop(last_row *l)
{
    free(l->x), free(l->react), free(l->cp);
}

static void threads_bits(int user)
{
    last_row ref, l;
    run(1, 256, user, &ref);
    assert_true(ref.en.inc >= 400);
    double fz = 0.0;
    for (int k = 0; k < 3; k++)
        fz += ref.tf[k][2] * ref.tf[k][2];
    assert_true(fz > 0.0);                  /* the tools carry the blank */
    assert_true(ref.en.allwk != 0.0);
    /* Nodes pressed and held by friction, between the die and the holder:
     * the two tools' forces on a node added in their order (the free
     * holder's pass after its share, the die's before). */
    int closed[3] = {0, 0, 0}, held[3] = {0, 0, 0};
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < ref.nn; i++) {
            const double *v = ref.cp + ((size_t)k * ref.nn + i) * NCP;
            closed[k] += v[0] > 0.0, held[k] += v[1] != 0.0 || v[2] != 0.0;
        }
    for (int k = 1; k < 3; k++)
        assert_true(closed[k] > 2 * PF_FORM_CONTACT_CHUNK && held[k] > 2 * PF_FORM_CONTACT_CHUNK);
    if (user)
        assert_true(ref.en.allfd != 0.0);
    static const int runs[3][2] = {{2, 256}, {3, 37}, {2, 64}};
    for (int i = 0; i < 3; i++) {
        run(runs[i][0], runs[i][1], user, &l);
        assert_int_equal(l.rows, ref.rows);
        assert_memory_equal(l.x, ref.x, 3 * (size_t)ref.nn * sizeof(double));
        assert_memory_equal(l.react, ref.react, 3 * (size_t)ref.nn * sizeof(double));
        assert_memory_equal(l.tf, ref.tf, sizeof ref.tf);
        assert_memory_equal(&l.en, &ref.en, sizeof ref.en);
        assert_memory_equal(l.cp, ref.cp, (size_t)ref.nt * ref.nn * NCP * sizeof(double));
        drop(&l);
    }
    drop(&ref);
}

static void test_threads_bits(void **state)
{
    (void)state;
    threads_bits(0);
}

static void test_threads_bits_user_law(void **state)
{
    (void)state;
    threads_bits(1);
}

/* The loop over every element's dte that the smallest increment was
 * (strict <: the first, lowest element of equal ones). */
static double loop_min(const pf_form_membrane *mb, int *elem)
{
    double d = INFINITY;
    for (int e = 0; e < mb->nelem; e++)
        if (mb->dte[e] < d)
            d = mb->dte[e], *elem = e;
    return d;
}

/* The blocks' minima (pf_form_membrane_stable, what the time loop takes the
 * stable increment from) against that loop, after a pass of every block of
 * 37 elements: at the reference, where the blank's equal squares tie, and
 * with the nodes moved apart so that no two increments are alike. */
static void test_stable_from_blocks(void **state)
{
    (void)state;
    pf_form_case fc;
    pf_form_membrane mb;
    form_test_read("fixtures/forming/hemisphere_woven_coarse.inp", NULL, &fc);
    form_test_open(&fc, &mb, 37);
    assert_true(mb.nblocks > 10);
    pf_xblock w;
    assert_int_equal(pf_form_membrane_work(&mb, &w), 0);
    size_t n3 = 3 * (size_t)fc.mesh.nnode;
    double *x = malloc(n3 * sizeof(double)), *v = calloc(n3, sizeof(double));
    assert_non_null(x);
    assert_non_null(v);
    for (int moved = 0; moved < 2; moved++) {
        for (size_t q = 0; q < n3; q++)   /* 0.01 mm at most: the elements stay whole */
            x[q] = fc.mesh.X[q] + (moved ? 0.01 * sin(1.7 * (double)q) : 0.0);
        char err[1024];
        for (int b = 0; b < mb.nblocks; b++)
            assert_int_equal(pf_form_membrane_block(&mb, b, &w, x, v, 1e-6, 1e-6, err,
                                                    sizeof err), 0);
        int e_loop = -1, e_blocks = -1;
        double d_loop = loop_min(&mb, &e_loop), d_blocks = pf_form_membrane_stable(&mb,
                                                                                   &e_blocks);
        assert_memory_equal(&d_blocks, &d_loop, sizeof d_loop);
        assert_int_equal(e_blocks, e_loop);
        int ties = 0;
        for (int e = 0; e < mb.nelem; e++)
            ties += mb.dte[e] == d_loop;
        if (moved == 0) {   /* ties across blocks: the lowest element's */
            assert_true(ties > 37);
            assert_int_equal(e_loop, 0);
        } else {
            assert_int_equal(ties, 1);
        }
    }
    free(x), free(v);
    pf_xblock_free(&w);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
}

/* ---- the contact's passes in any order ---- */

#define GRID 21             /* 441 nodes: four chunks, the last one short */
#define NG (GRID * GRID)
#define NSTEP 8
#define CDT 1e-4

/* A sphere pressed onto a grid of nodes resting on a free plane, the nodes
 * sliding at speeds that make some stick and some slip. */
typedef struct {
    pf_form_tool t[2];
    double x[3 * NG], v[3 * NG], m[NG], off[NG];
} grid_case;

static void grid_init(grid_case *g)
{
    memset(g, 0, sizeof *g);
    g->t[0] = (pf_form_tool){.kind = PF_FORM_TOOL_SPHERE, .name = "PUNCH", .radius = 6.0,
                             .ref = {0.3, -0.2, 5.5}};
    g->t[1] = (pf_form_tool){.kind = PF_FORM_TOOL_PLANE, .name = "PLATE", .axis = {0, 0, 1},
                             .ref = {0.0, 0.0, -0.095}};
    for (int k = 0; k < NG; k++) {
        g->x[3 * k] = k % GRID - 10.0, g->x[3 * k + 1] = k / GRID - 10.0;
        g->v[3 * k] = 20.0 * sin(0.7 * k), g->v[3 * k + 1] = 20.0 * cos(1.3 * k);
        g->v[3 * k + 2] = -1.0 - sin((double)k);
        g->m[k] = 1e-6 * (1.0 + 0.01 * (k % 7)), g->off[k] = 0.1;
    }
}

static void grid_step(grid_case *g, int n)
{
    for (int q = 0; q < 3 * NG; q++)
        g->x[q] += CDT * g->v[q];
    g->t[0].offset[2] = -0.002 * n;
    g->t[1].offset[2] = 1e-4 * sin((double)n);
}

static pf_form_contact *grid_contact(int user, int tool)
{
    pf_form_law law = {.kind = PF_FORM_LAW_COULOMB, .mu = 0.3, .damping = 0.1};
    if (user) {
        law.kind = PF_FORM_LAW_USER, law.nblock = 5;
        law.user = (pf_chost_config){.entry = PF_CENTRY_VFRICTION, .vfriction = vfriction_,
                                     .interaction = "PF_FRIC_TOOL", .props = fric_props,
                                     .nprops = 7, .nstatev = NSV};
    }
    pf_form_contact *c;
    char err[256];
    PF_ASSERT_OK(pf_form_contact_open(&c, NG, &law, err, sizeof err), err);
    assert_int_equal(pf_form_contact_threads(c, 2), 0);
    if (tool == 1)
        pf_form_contact_share_mass(c, 2e-5);    /* M_c is 4.5e-4: beta 0.04 */
    return c;
}

/* The same increments through apply (a) and through the passes (b), each
 * tool's chunks in a different scrambled order on alternate threads'
 * buffers (the tools' forces in arrays of their own, so that their order on
 * a node is free); every answer compared bit for bit, the tools' forces also
 * against the sum of the forces on the nodes in node order. */
static void chunks_any_order(int user)
{
    static grid_case g;
    grid_init(&g);
    pf_form_contact *a[2], *b[2];
    for (int k = 0; k < 2; k++)
        a[k] = grid_contact(user, k), b[k] = grid_contact(user, k);
    const int nc = pf_form_contact_nchunks(a[0]);
    assert_int_equal(nc, 4);
    assert_true(pf_form_contact_is_free(a[1]) && !pf_form_contact_is_free(a[0]));
    static const int order[2][4] = {{2, 0, 3, 1}, {3, 2, 1, 0}};
    static double fa[2][3 * NG], fb[2][3 * NG];
    int slip = 0, stick = 0, in[2] = {0, 0};
    char err[512];
    for (int n = 1; n <= NSTEP; n++) {
        grid_step(&g, n);
        memset(fa, 0, sizeof fa), memset(fb, 0, sizeof fb);
        double ta[2][3], tb[2][3];
        for (int k = 0; k < 2; k++) {
            PF_ASSERT_OK(pf_form_contact_apply(a[k], &g.t[k], NG, g.x, g.v, g.m, g.off, CDT,
                                               fa[k], ta[k], err, sizeof err), err);
            PF_ASSERT_OK(pf_form_contact_begin(b[k], &g.t[k], NG, g.x, g.v, g.m, g.off, CDT,
                                               fb[k], err, sizeof err), err);
        }
        for (int i = 0; i < nc; i++)
            for (int k = 1; k >= 0; k--)
                pf_form_contact_near(b[k], order[k][nc - 1 - i]);
        for (int k = 0; k < 2; k++)
            pf_form_contact_share(b[k]);
        for (int i = 0; i < nc; i++)
            for (int k = 0; k < 2; k++)
                PF_ASSERT_OK(pf_form_contact_chunk(b[k], order[k][i], (i + k) % 2, err,
                                                   sizeof err), err);
        for (int k = 0; k < 2; k++) {
            pf_form_contact_end(b[k], tb[k]);
            assert_memory_equal(fb[k], fa[k], sizeof fa[k]);
            assert_memory_equal(tb[k], ta[k], sizeof ta[k]);
            double sum[3] = {0.0, 0.0, 0.0};
            for (int q = 0; q < NG; q++)
                for (int r = 0; r < 3; r++)
                    sum[r] -= fa[k][3 * q + r];
            assert_memory_equal(ta[k], sum, sizeof sum);
            pf_form_contact_energy ea, eb;
            pf_form_contact_energies(a[k], &ea), pf_form_contact_energies(b[k], &eb);
            assert_memory_equal(&eb, &ea, sizeof ea);
            for (int q = 0; q < NG; q++) {
                double va[NCP], vb[NCP];
                contact_values(a[k], q, va), contact_values(b[k], q, vb);
                assert_memory_equal(vb, va, sizeof va);
                pf_form_status st = pf_form_contact_status(a[k], q);
                slip += st == PF_FORM_SLIP, stick += st == PF_FORM_STICK;
                in[k] += st != PF_FORM_OPEN;
            }
        }
    }
    /* Not a trivial case: both tools in contact over several chunks (the
     * plate under every node), Coulomb both sticking and slipping. */
    assert_true(in[0] > NSTEP * 10 && in[1] == NSTEP * NG);
    if (!user)
        assert_true(slip > NSTEP * 10 && stick > NSTEP * 10);
    pf_form_contact_energy e;
    pf_form_contact_energies(a[1], &e);
    assert_true(e.friction > 0.0 && e.damping != 0.0 && e.elastic > 0.0);
    for (int k = 0; k < 2; k++)
        pf_form_contact_close(a[k]), pf_form_contact_close(b[k]);
}

static void test_contact_chunks_any_order(void **state)
{
    (void)state;
    chunks_any_order(0);
}

static void test_contact_chunks_any_order_user_law(void **state)
{
    (void)state;
    chunks_any_order(1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_threads_bits),
        cmocka_unit_test(test_threads_bits_user_law),
        cmocka_unit_test(test_contact_chunks_any_order),
        cmocka_unit_test(test_contact_chunks_any_order_user_law),
        cmocka_unit_test(test_stable_from_blocks),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
