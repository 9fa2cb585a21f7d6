/* The forming host's threads on a blank of several node chunks: the coarse
 * woven hemisphere (fixtures/forming/hemisphere_woven_coarse.inp, 625 nodes,
 * 576 M3D4R) pressed between the holder and the die, on 1, 2 and 3 threads
 * and with blocks of 256, 64 and 37 elements, gives the same bits of the
 * positions,
 * reactions, tool forces and energies (the nodal update and the element
 * pass are dealt out to the threads, the sums kept in one order).  A stack
 * of two plies with S4R on their membranes and a user law between them
 * likewise: with shells (and no dashpot) the nodal update with the shells'
 * gather and rotations, and the stable increment's rotary inertia and
 * largest frequencies, are dealt out too. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <plyform/abaqus.h>

#include "driver/cases/form_case.h"
#include "driver/hosts/form_meet.h"
#include "tests/support/form.h"
#include "tests/support/text.h"

#define STEP_TIME 0.002     /* 400 increments: the holder and the die on the blank */

typedef struct {
    int nn, nt;
    double *x, *react;      /* 3 per node */
    double tf[3][3];        /* the force of the blank on each tool */
    pf_form_energy en;
    long rows;
} last_row;

static int keep_row(void *ctx, const pf_form_run *r)
{
    last_row *l = ctx;
    memcpy(l->x, pf_form_run_x(r), 3 * (size_t)l->nn * sizeof(double));
    memcpy(l->react, pf_form_run_reaction(r), 3 * (size_t)l->nn * sizeof(double));
    for (int k = 0; k < l->nt; k++) {
        double u[3];
        pf_form_run_tool(r, k, u, l->tf[k]);
    }
    l->en = *pf_form_run_energy(r);
    l->rows++;
    return 0;
}

static void run(int nth, int nblock, last_row *l)
{
    pf_form_case fc;
    pf_form_membrane mb;
    form_test_read("fixtures/forming/hemisphere_woven_coarse.inp", NULL, &fc);
    assert_true(fc.mesh.nnode > 2 * 256);    /* more than two chunks of the nodal update */
    assert_int_equal(fc.ntools, 3);
    fc.step.time = STEP_TIME;
    fc.step.nthreads = nth;
    memset(l, 0, sizeof *l);
    l->nn = fc.mesh.nnode, l->nt = fc.ntools;
    l->x = calloc(3 * (size_t)l->nn, sizeof(double));
    l->react = calloc(3 * (size_t)l->nn, sizeof(double));
    assert_non_null(l->x);
    assert_non_null(l->react);
    form_test_open(&fc, &mb, nblock);
    pf_form_job job = form_test_job(&fc, &mb, NULL, keep_row, l);
    form_test_run(&job);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
}

static void drop(last_row *l)
{
    free(l->x), free(l->react);
}

static void test_threads_bits(void **state)
{
    (void)state;
    last_row ref, l;
    run(1, 256, &ref);
    assert_true(ref.en.inc >= 400);
    double fz = 0.0;
    for (int k = 0; k < 3; k++)
        fz += ref.tf[k][2] * ref.tf[k][2];
    assert_true(fz > 0.0);                  /* the tools carry the blank */
    assert_true(ref.en.allwk != 0.0);
    static const int runs[3][2] = {{2, 256}, {3, 37}, {2, 64}};
    for (int i = 0; i < 3; i++) {
        run(runs[i][0], runs[i][1], &l);
        assert_int_equal(l.rows, ref.rows);
        assert_memory_equal(l.x, ref.x, 3 * (size_t)ref.nn * sizeof(double));
        assert_memory_equal(l.react, ref.react, 3 * (size_t)ref.nn * sizeof(double));
        assert_memory_equal(l.tf, ref.tf, sizeof ref.tf);
        assert_memory_equal(&l.en, &ref.en, sizeof ref.en);
        drop(&l);
    }
    drop(&ref);
}

/* ---- a stack with shells ---- */

/* Two plies, n1 x n1 and n2 x n2 elements of 2 mm (M3D4R, then S4R on the
 * same nodes: the S4R of a ply at 5001 + its element's offset), the upper
 * pressed onto the lower by the free holder and pulled along x, the user
 * law PF_FRIC between them (fixtures/forming/stack_two_plies.inp, larger
 * and with shells). */
static void stack_text(text_buf *b, int n1, int n2)
{
    text_put(b, "*BLANK, LENGTH=%d, WIDTH=%d, SIZE=2, NAME=PLY1\n"
                "*BLANK, LENGTH=%d, WIDTH=%d, SIZE=2, NAME=PLY2, Z=0.3, FIRST NODE=%d, "
                "FIRST ELEMENT=%d\n", 2 * n1, 2 * n1, 2 * n2, 2 * n2, 1001 + n1 * n1,
             1001 + n1 * n1);
    text_put(b, "*MEMBRANE SECTION, ELSET=PLY1, MATERIAL=PF_ISO_PLY\n 0.3\n"
                "*MEMBRANE SECTION, ELSET=PLY2, MATERIAL=PF_ISO_PLY\n 0.3\n"
                "*ELEMENT, TYPE=S4R, ELSET=PF_BEND_ELASTIC_UD\n");
    for (int p = 0, id = 5001; p < 2; p++) {
        int n = p ? n2 : n1, first = p ? 1001 + n1 * n1 : 1;
        for (int j = 0; j < n; j++)
            for (int i = 0; i < n; i++, id++) {
                int k = first + j * (n + 1) + i;
                text_put(b, " %d, %d, %d, %d, %d\n", id, k, k + 1, k + n + 2, k + n + 1);
            }
    }
    text_put(b, "*SHELL GENERAL SECTION, ELSET=PF_BEND_ELASTIC_UD, USER, PROPERTIES=8, "
                "VARIABLES=3\n 0.3\n 0.3, 1., 0., 90., 5., 3., 0., 125.\n"
                "*MATERIAL, NAME=PF_ISO_PLY\n*DENSITY\n 1.0e-09,\n"
                "*USER MATERIAL, CONSTANTS=2\n 1000., 0.\n"
                "*TOOL, NAME=HOLDER, TYPE=PLANE, MASS=1e-4\n 0., 0., 0.45, 0., 0., -1.\n"
                "*TOOL, NAME=DIE, TYPE=PLANE\n 0., 0., -0.15, 0., 0., 1.\n"
                "*SURFACE, TYPE=ELEMENT, NAME=LOWER\n PLY1, SPOS\n"
                "*SURFACE, TYPE=ELEMENT, NAME=UPPER\n PLY2\n"
                "*SURFACE INTERACTION, NAME=FRIC\n*FRICTION\n 0.3\n"
                "*CONTACT DAMPING, DEFINITION=CRITICAL DAMPING FRACTION\n 0.3\n"
                "*SURFACE INTERACTION, NAME=PF_FRIC_PLY, USER, PROPERTIES=7, DEPVAR=8\n"
                " 1000., 100., 0.2, 0.01, 0.005, 0., 0.\n"
                "*CONTACT PAIR, INTERACTION=FRIC\n PLY2, HOLDER\n PLY1, DIE\n"
                "*CONTACT PAIR, INTERACTION=PF_FRIC_PLY\n UPPER, LOWER\n"
                "*AMPLITUDE, NAME=LOAD\n 0., 0., 0.0005, 1., 0.03, 1.\n"
                "*AMPLITUDE, NAME=PULL\n 0., 0., 0.0005, 1., 0.03, 1.\n"
                "*STEP\n*DYNAMIC, EXPLICIT\n , 0.03\n"
                "*BOUNDARY\n HOLDER, 1, 2\n DIE, 1, 3\n PLY1, 1, 2\n PLY2, 2, 2\n"
                "*BOUNDARY, TYPE=VELOCITY, AMPLITUDE=PULL\n PLY2, 1, 1, 10.\n"
                "*CLOAD, AMPLITUDE=LOAD\n HOLDER, 3, -100.\n"
                "*OUTPUT, HISTORY, NUMBER INTERVAL=10\n*END STEP\n");
}

#define STACK_TIME 0.0008

typedef struct {
    last_row l;
    double *rot, *w;        /* the shells' rotations and angular velocities */
    const pf_form_shell *sh;
} stack_row;

static int keep_stack_row(void *ctx, const pf_form_run *r)
{
    stack_row *s = ctx;
    memcpy(s->rot, s->sh->rot, 3 * (size_t)s->l.nn * sizeof(double));
    memcpy(s->w, s->sh->w, 3 * (size_t)s->l.nn * sizeof(double));
    return keep_row(&s->l, r);
}

static void run_stack(int nth, stack_row *s)
{
    pf_form_case fc;
    pf_form_membrane mb;
    pf_form_shell sh;
    pf_form_plies *pl = NULL;
    text_buf b;
    text_open(&b, 1 << 16);
    stack_text(&b, 17, 15);
    form_test_read("stack_shells.inp", b.b, &fc);
    free(b.b);
    for (int k = 0; k < fc.npairs; k++)
        fc.pairs[k].law.user.vuinteraction = vuinteraction_;
    fc.step.time = STACK_TIME;
    fc.step.nthreads = nth;
    form_test_open_shells(&fc, &mb, &sh, 64);
    /* more than two chunks of nodes and of shell elements (256 and 512) */
    assert_true(fc.mesh.nnode > 2 * 256);
    assert_true(sh.nel > 512);
    char err[1024];
    int rc = pf_form_plies_open(&pl, &mb, fc.pairs, fc.npairs, err, sizeof err);
    if (rc)
        print_error("%s\n", err);
    assert_int_equal(rc, 0);
    memset(s, 0, sizeof *s);
    s->l.nn = fc.mesh.nnode, s->l.nt = fc.ntools, s->sh = &sh;
    s->l.x = calloc(3 * (size_t)s->l.nn, sizeof(double));
    s->l.react = calloc(3 * (size_t)s->l.nn, sizeof(double));
    s->rot = calloc(3 * (size_t)s->l.nn, sizeof(double));
    s->w = calloc(3 * (size_t)s->l.nn, sizeof(double));
    assert_true(s->l.x && s->l.react && s->rot && s->w);
    pf_form_job job = form_test_job(&fc, &mb, NULL, keep_stack_row, s);
    job.step.sh = &sh;
    job.step.pl = pl;
    form_test_run(&job);
    s->sh = NULL;
    pf_form_plies_close(pl);
    pf_form_shell_close(&sh);
    pf_form_membrane_close(&mb);
    pf_form_case_free(&fc);
}

static void drop_stack(stack_row *s)
{
    drop(&s->l);
    free(s->rot), free(s->w);
}

static void test_stack_shells_bits(void **state)
{
    (void)state;
    stack_row ref, s;
    run_stack(1, &ref);
    size_t n3 = 3 * (size_t)ref.l.nn;
    double rmax = 0.0;
    for (size_t q = 0; q < n3; q++)
        rmax = fmax(rmax, fabs(ref.rot[q]));
    print_message("%ld increments, ALLWK %.6g, ALLIE %.6g, largest rotation %.3g\n",
                  ref.l.en.inc, ref.l.en.allwk, ref.l.en.allie, rmax);
    assert_true(ref.l.en.inc > 100);
    assert_true(rmax > 0.0);                    /* the shells bend */
    assert_true(ref.l.en.allwk != 0.0);
    assert_true(ref.l.tf[0][2] != 0.0);         /* the holder presses */
    for (int nth = 2; nth <= 3; nth++) {
        run_stack(nth, &s);
        assert_int_equal(s.l.rows, ref.l.rows);
        assert_memory_equal(s.l.x, ref.l.x, n3 * sizeof(double));
        assert_memory_equal(s.l.react, ref.l.react, n3 * sizeof(double));
        assert_memory_equal(s.rot, ref.rot, n3 * sizeof(double));
        assert_memory_equal(s.w, ref.w, n3 * sizeof(double));
        assert_memory_equal(s.l.tf, ref.l.tf, sizeof ref.l.tf);
        assert_memory_equal(&s.l.en, &ref.l.en, sizeof ref.l.en);
        drop_stack(&s);
    }
    drop_stack(&ref);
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

/* The meeting (form_meet.h) on three threads: after each meeting every
 * thread sees what the others wrote before it and what the serial part
 * wrote, run once per meeting.  One thread in 50 comes 2 ms late (past
 * PF_FORM_YIELD_NS): the others go to sleep and must be woken. */
#define MEET_THREADS 3
#define MEETINGS 2000

typedef struct {
    pf_form_meeting m;
    long serial_runs;                   /* written by the serial part alone */
    long seen[MEET_THREADS];            /* each thread's meetings so far */
    int bad[MEET_THREADS];
} meet_test;

typedef struct {
    meet_test *t;
    int tid;
} meet_arg;

static void count_meeting(void *arg)
{
    meet_test *t = arg;
    t->serial_runs++;
}

static void *meet_thread(void *arg)
{
    meet_arg *a = arg;
    meet_test *t = a->t;
    for (long i = 1; i <= MEETINGS; i++) {
        if (i % 50 == a->tid + 1) {
            struct timespec late = {0, 2 * PF_FORM_YIELD_NS};
            nanosleep(&late, NULL);
        }
        t->seen[a->tid] = i;
        pf_form_meet(&t->m, count_meeting, t);
        for (int k = 0; k < MEET_THREADS; k++)
            t->bad[a->tid] += t->seen[k] < i;
        t->bad[a->tid] += t->serial_runs != i;
        pf_form_meet(&t->m, NULL, NULL);   /* nobody writes before all have read */
    }
    return NULL;
}

static void test_meeting(void **state)
{
    (void)state;
    meet_test t;
    memset(&t, 0, sizeof t);
    assert_int_equal(pf_form_meeting_init(&t.m, MEET_THREADS), 0);
    pthread_t id[MEET_THREADS];
    meet_arg a[MEET_THREADS];
    for (int k = 0; k < MEET_THREADS; k++) {
        a[k] = (meet_arg){&t, k};
        if (k > 0)
            assert_int_equal(pthread_create(&id[k], NULL, meet_thread, &a[k]), 0);
    }
    meet_thread(&a[0]);
    for (int k = 1; k < MEET_THREADS; k++)
        assert_int_equal(pthread_join(id[k], NULL), 0);
    pf_form_meeting_destroy(&t.m);
    assert_int_equal(t.serial_runs, MEETINGS);
    for (int k = 0; k < MEET_THREADS; k++) {
        assert_int_equal(t.seen[k], MEETINGS);
        assert_int_equal(t.bad[k], 0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_threads_bits),
        cmocka_unit_test(test_stack_shells_bits),
        cmocka_unit_test(test_stable_from_blocks),
        cmocka_unit_test(test_meeting),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
