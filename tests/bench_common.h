/* What the block benchmarks of the section and interface laws share
 * (tests/bench_vugens.c, tests/bench_vuinter.c): CPU time, the median of
 * repeats, and the two references a law's time per point-increment is set
 * against, measured in the same run over the same bytes per point:
 *   mem   one pass over as many distinct points as the law ran on, a buffer
 *         several times the last-level cache, so it streams from main
 *         memory: the roofline (a real explicit model touches every point
 *         once an increment, far more data than any cache holds);
 *   cache the same pass over one block again and again (cache-resident).
 * A region holds the distinct points block after block, each block's
 * inputs and outputs column-major (component j of point k at [k + j nb]),
 * as Abaqus/Explicit hands them over. */
#ifndef PF_TESTS_BENCH_COMMON_H
#define PF_TESTS_BENCH_COMMON_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "driver/hosts/abqerr.h"

#define BENCH_REPEATS 5

static inline double bench_cpu(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static inline int bench_cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static inline double bench_median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, bench_cmp);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Distinct points for a pass from main memory: four times the last-level
 * cache the system reports, at most a quarter of free memory (docs/bench.md:
 * on this project's VM a pass streams at the main-memory rate only beyond
 * about 2 GB). */
static inline long bench_mem_points(size_t bytes_per_point)
{
    long llc = sysconf(_SC_LEVEL3_CACHE_SIZE), avail = sysconf(_SC_AVPHYS_PAGES);
    double bytes = 4.0 * (llc > 0 ? (double)llc : 64e6);
    double cap = avail > 0 ? 0.25 * (double)avail * (double)sysconf(_SC_PAGESIZE) : 1e9;
    return (long)(fmin(bytes, cap) / (double)bytes_per_point);
}

/* nblocks blocks of nb points, nin doubles read and nout written a point. */
typedef struct {
    int nb, nin, nout;
    long nblocks;
    double *in, *out;
} bench_region;

static inline int bench_region_make(bench_region *r, int nb, int nin, int nout, long points)
{
    r->nb = nb, r->nin = nin, r->nout = nout, r->nblocks = (points + nb - 1) / nb;
    size_t n = (size_t)r->nblocks * (size_t)nb;
    r->in = calloc(n * (size_t)nin, sizeof(double));
    r->out = calloc(n * (size_t)nout, sizeof(double));
    return r->in && r->out;
}

static inline void bench_region_free(bench_region *r)
{
    free(r->in), free(r->out);
    r->in = r->out = NULL;
}

static inline double *bench_block_in(const bench_region *r, long b)
{
    return r->in + (size_t)b * (size_t)r->nb * (size_t)r->nin;
}

static inline double *bench_block_out(const bench_region *r, long b)
{
    return r->out + (size_t)b * (size_t)r->nb * (size_t)r->nout;
}

/* The reference pass over one block: every input column read, every output
 * column written (output j the sum of inputs j, j + nout, ... below nin;
 * input j mod nin alone when j >= nin). */
static inline void bench_pass(int nb, int nin, int nout, const double *in, double *out)
{
    for (int j = 0; j < nout; j++) {
        double *o = out + (size_t)j * nb;
        const double *a = in + (size_t)(j % nin) * nb;
        for (int k = 0; k < nb; k++)
            o[k] = a[k];
        for (int c = j + nout; c < nin; c += nout) {
            a = in + (size_t)c * nb;
            for (int k = 0; k < nb; k++)
                o[k] += a[k];
        }
    }
}

typedef enum { BENCH_LAW, BENCH_MEM, BENCH_CACHE } bench_kind;

/* One block's law call: the block's inputs and outputs. */
typedef void (*bench_call_fn)(const void *law, int nb, double *in, double *out);

/* CPU seconds of one sweep over the region's points. */
static inline double bench_sweep(const bench_region *r, bench_call_fn call, const void *law,
                                 bench_kind kind)
{
    double t0 = bench_cpu();
    for (long b = 0; b < r->nblocks; b++) {
        long o = kind == BENCH_CACHE ? 0 : b;
        if (kind == BENCH_LAW)
            call(law, r->nb, bench_block_in(r, o), bench_block_out(r, o));
        else
            bench_pass(r->nb, r->nin, r->nout, bench_block_in(r, o), bench_block_out(r, o));
    }
    return bench_cpu() - t0;
}

/* ns per point-increment of the law, of the mem and of the cache pass,
 * medians of BENCH_REPEATS sweeps taken in turn. */
static inline void bench_measure(const bench_region *r, bench_call_fn call, const void *law,
                                 double ns[3])
{
    double t[3][BENCH_REPEATS], n = (double)r->nblocks * r->nb;
    for (int k = 0; k < BENCH_REPEATS; k++)
        for (int i = 0; i < 3; i++)
            t[i][k] = bench_sweep(r, call, law, (bench_kind)i) / n * 1e9;
    for (int i = 0; i < 3; i++)
        ns[i] = bench_median(t[i], BENCH_REPEATS);
}

static inline void bench_header(const char *what, int nin, int nout, long points)
{
    printf("%s: ns per point-increment, CPU time, median of %d;\n"
           "%ld distinct points (%.0f MB; %d doubles read, %d written a point; last-level "
           "cache %ld MB)\n", what, BENCH_REPEATS, points,
           (double)points * (nin + nout) * 8e-6, nin, nout, sysconf(_SC_LEVEL3_CACHE_SIZE) >> 20);
    printf("%-24s %6s %9s %9s %9s %9s %9s %8s\n", "law", "nblock", "law ns", "mem ns",
           "cache ns", "law/mem", "law/cache", "mem GB/s");
}

/* A row of the table (and of the JSON when js is open; first: no comma). */
static inline void bench_row(FILE *js, int *first, const char *name, const bench_region *r,
                             const double ns[3])
{
    double gbs = (r->nin + r->nout) * 8.0 / ns[1];   /* bytes per ns = GB/s */
    printf("%-24s %6d %9.1f %9.2f %9.2f %9.1f %9.1f %8.1f\n", name, r->nb, ns[0], ns[1], ns[2],
           ns[0] / ns[1], ns[0] / ns[2], gbs);
    if (js)
        fprintf(js, "%s\n  {\"law\": \"%s\", \"nblock\": %d, \"ns\": %.4g, \"mem_ns\": %.4g, "
                "\"cache_ns\": %.4g, \"law_over_mem\": %.4g, \"law_over_cache\": %.4g}",
                *first ? "" : ",", name, r->nb, ns[0], ns[1], ns[2], ns[0] / ns[1],
                ns[0] / ns[2]);
    *first = 0;
}

/* A benchmark: its laws, each run on the same region at every nblock. */
#define BENCH_NSIZES 4
static const int bench_sizes[BENCH_NSIZES] = {1, 16, 136, 512};

typedef struct {
    const char *prog, *what;     /* the program, for messages; the table's title */
    int nin, nout;               /* doubles read and written a point */
    int nlaws;
    const char *(*name)(int l);
    const void *(*law)(int l);   /* what call() is handed */
    bench_call_fn call;
    void (*fill)(const bench_region *r, int l);   /* the inputs before law l runs */
} bench_spec;

/* `PROG [FILE [POINTS]]`: the table on stdout (and the JSON in FILE), the
 * figures in ns[law][size] (law, mem, cache); 0, or 1 with a message. */
static inline int bench_main(const bench_spec *sp, int argc, char **argv,
                             double (*ns)[BENCH_NSIZES][3])
{
    FILE *js = argc > 1 ? fopen(argv[1], "w") : NULL;
    if (argc > 1 && !js) {
        fprintf(stderr, "%s: cannot write %s\n", sp->prog, argv[1]);
        return 1;
    }
    size_t bytes = (size_t)(sp->nin + sp->nout) * sizeof(double);
    long points = argc > 2 ? atol(argv[2]) : bench_mem_points(bytes);
    bench_header(sp->what, sp->nin, sp->nout, points);
    if (js)
        fprintf(js, "{\"points\": %ld, \"repeats\": %d, \"laws\": [", points, BENCH_REPEATS);
    int first = 1, rc = 0;
    for (int i = 0; i < BENCH_NSIZES && rc == 0; i++) {
        bench_region r;
        if (!bench_region_make(&r, bench_sizes[i], sp->nin, sp->nout, points)) {
            fprintf(stderr, "%s: out of memory for %ld points\n", sp->prog, points);
            rc = 1;
        }
        for (int l = 0; l < sp->nlaws && rc == 0; l++) {
            sp->fill(&r, l);
            pf_abqerr_reset();
            bench_measure(&r, sp->call, sp->law(l), ns[l][i]);
            if (pf_abqerr_failed()) {
                fprintf(stderr, "%s: %s\n", sp->prog, pf_abqerr_message());
                rc = 1;
            } else
                bench_row(js, &first, sp->name(l), &r, ns[l][i]);
        }
        bench_region_free(&r);
    }
    if (js) {
        fprintf(js, "\n]}\n");
        fclose(js);
    }
    return rc;
}

#endif
