/* make bench: the forming host (`plyform form`'s time loop, no output) on the
 * woven hemispheres, as CPU time per membrane element-increment (the
 * membrane pass, contact with the three tools, the nodal update), with the
 * STIFFNESS and the ENHANCED hourglass control, on one thread and on two.
 *
 * The speed-up on two threads is a ratio of CPU times measured in the same
 * run: one thread's CPU time over the two-thread run's critical path, the
 * larger of the main thread's CPU time (CLOCK_THREAD_CPUTIME_ID: the serial
 * part and its share of the blocks) and the worker's (the process' CPU time
 * less the main thread's).
 * A thread waiting at a meeting spins (a bounded, adaptive budget:
 * form_explicit.c) before it sleeps, so on two free cores the waits count
 * as CPU time and the ratio is about the wall-clock one (printed beside
 * it).  On a loaded machine neither ratio is the idle one: the threads
 * claim the blocks and chunks as they come, and while one waits for a core
 * the other claims more, and a spin in vain counts as work
 * (docs/bench.md).
 *
 * bench_form [CASE.inp [STEP_TIME [NBLOCK]]]: the case's step shortened to
 * STEP_TIME (default: both hemispheres, 0.02 s: 4000 increments of the
 * coarse one's 5e-6 s, 8000 of the fine one's 2.5e-6 s, the punch on the
 * blank from 0.007 s), NBLOCK elements a vumat_ call (default 256, `plyform
 * form`'s): more blocks balance the two threads' shares more finely. */
#include <plyform/abaqus.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "driver/cases/form_case.h"

typedef struct {
    double process, thread, wall;
} clocks;

static clocks now(void)
{
    struct timespec p, t, w;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &p);
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    clock_gettime(CLOCK_MONOTONIC, &w);
    return (clocks){p.tv_sec + 1e-9 * p.tv_nsec, t.tv_sec + 1e-9 * t.tv_nsec,
                    w.tv_sec + 1e-9 * w.tv_nsec};
}

static int count_increments(void *ctx, const pf_form_run *r)
{
    *(long *)ctx = pf_form_run_energy(r)->inc;
    return 0;
}

/* One run of the case on nth threads: its clocks (differences) and increments. */
static int run(pf_form_case *fc, int nth, int nblock, int enhanced, clocks *c, long *ninc)
{
    char err[2048];
    for (int e = 0; e < fc->mesh.nelem; e++)
        fc->sec[e].hg.enhanced = enhanced;
    pf_form_membrane mb;
    if (pf_form_membrane_open(&mb, &fc->mesh, fc->sec, fc->matl, fc->nmat, nblock, err,
                              sizeof err)) {
        fprintf(stderr, "bench_form: %s\n", err);
        return -1;
    }
    pf_form_step step = fc->step;
    step.nthreads = nth;
    step.history_intervals = 1;
    pf_form_job job = {&mb, fc->bc, fc->nbc, fc->cl, fc->ncl, fc->tools, fc->ntools,
                       step, NULL, count_increments, ninc};
    clocks t0 = now();
    int rc = pf_form_explicit_run(&job, err, sizeof err);
    clocks t1 = now();
    pf_form_membrane_close(&mb);
    if (rc) {
        fprintf(stderr, "bench_form: %s\n", err);
        return -1;
    }
    *c = (clocks){t1.process - t0.process, t1.thread - t0.thread, t1.wall - t0.wall};
    return 0;
}

static int bench_case(const char *path, double step_time, int nblock)
{
    pf_form_case fc;
    char err[2048];
    if (pf_form_case_read(path, &fc, err, sizeof err)) {
        fprintf(stderr, "bench_form: %s\n", err);
        return -1;
    }
    for (int k = 0; k < fc.nmat; k++)
        fc.matl[k].vumat = vumat_;
    fc.step.time = step_time;
    const char *base = strrchr(path, '/') ? strrchr(path, '/') + 1 : path;
    int rc = 0;
    for (int enh = 0; rc == 0 && enh < 2; enh++) {
        clocks c1, c2;
        long n1 = 0, n2 = 0;
        rc = run(&fc, 1, nblock, enh, &c1, &n1) || run(&fc, 2, nblock, enh, &c2, &n2);
        if (rc)
            break;
        double us = 1e6 * c1.process / ((double)n1 * fc.mesh.nelem);
        double worker = c2.process - c2.thread;
        double path2 = c2.thread > worker ? c2.thread : worker;
        printf("%-32s %-9s %6d %6ld %9.3f %9.3f %8.2f %8.2f\n", base,
               enh ? "ENHANCED" : "STIFFNESS", fc.mesh.nelem, n1, us,
               1e6 * c2.process / ((double)n2 * fc.mesh.nelem), c1.process / path2,
               c1.wall / c2.wall);
    }
    pf_form_case_free(&fc);
    return rc;
}

int main(int argc, char **argv)
{
    static const char *const cases[] = {"fixtures/forming/hemisphere_woven_coarse.inp",
                                        "fixtures/forming/hemisphere_woven.inp"};
    double step_time = argc > 2 ? atof(argv[2]) : 0.02;
    int nblock = argc > 3 ? atoi(argv[3]) : 256;
    printf("forming host, PF_WOVEN hemisphere, step %g s, nblock %d: us per membrane "
           "element-increment (CPU time,\nmembrane + contact + update); 2-thread speed-up = "
           "1-thread CPU / 2-thread critical-path CPU\n", step_time, nblock);
    printf("%-32s %-9s %6s %6s %9s %9s %8s %8s\n", "case", "hourglass", "elems", "incs",
           "us 1 thr", "us 2 thr", "speedup", "wall x");
    int n = argc > 1 ? 1 : 2;
    for (int i = 0; i < n; i++)
        if (bench_case(argc > 1 ? argv[1] : cases[i], step_time, nblock))
            return 1;
    return 0;
}
