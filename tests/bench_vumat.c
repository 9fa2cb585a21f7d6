/* make bench: the membrane laws through vumat_ (PF_ISO, PF_WOVEN, PF_UD; plane
 * stress, double) at nblock 1, 16, 136, 512, and the explicit host's own cost
 * (a VUMAT that hands the old values back, through pf_xhost_run), as CPU
 * time per point-increment (CLOCK_PROCESS_CPUTIME_ID, median of repeats: a
 * loaded machine slows the figures, it does not pick the best of a lucky few).
 *
 * Two references measured in the same run over the same bytes per point
 * (every input column read, every output column written):
 *   mem   a pass over as many distinct points as the law ran on: a buffer of
 *         several times the last-level cache, so it streams from main memory
 *         (the roofline: a real explicit model touches every point each
 *         increment, far more data than any cache holds);
 *   cache the same pass over one block again and again (cache-resident).
 * The law itself runs on the same distinct points.  `bench_vumat FILE`
 * also writes the figures as JSON; `bench_vumat --host [NINC]` runs the host
 * alone (host_only); `bench_vumat --help` says so (usage). */
#include <plyform/abaqus.h>

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "driver/hosts/abqerr.h"
#include "driver/hosts/explicit_host.h"

#define NIN 44   /* doubles read per point (plane stress, up to 8 SDVs) */
#define NOUT 14  /* doubles written per point */
#define NSV 8
#define REPEATS 5

enum { C_STRAIN = 0, C_SPIN = 4, C_U0 = 5, C_U1 = 9, C_F0 = 13, C_F1 = 18, C_S0 = 23,
       C_SV0 = 27, C_EINT = 35, C_EINEL = 36, C_TEMP = 37, C_RHO = 38, C_LEN = 39,
       C_COORD = 40 };
enum { O_S = 0, O_SV = 4, O_EINT = 12, O_EINEL = 13 };

static double cpu(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

typedef struct {
    const char *name;
    double props[13];
    int nprops, nsv;
} law;

static const law laws[] = {
    {"PF_ISO_BENCH", {1000.0, 0.3}, 2, 0},
    {"PF_WOVEN_GLASS_PP",
     {35400., 35400., 0., 1., 1., 0., 90., 0.051, -0.83, 6.1275, -12.0972, 8.48, 0.}, 13, 6},
    {"PF_UD_BENCH", {1e5, 0.5, 100.0, 1.0, 1.0, 0.5, 0.0}, 7, 8},
};

/* Block b of nb points starts at in + b nb NIN (column-major inside). */
typedef struct {
    int nb;
    long nblocks;
    double *in, *out;
} region;

/* Points in a picture-frame state near 20 deg, each slightly different. */
static void fill_point(double *in, int nb, int k, long id)
{
    double g = 0.35 + 1e-7 * (double)(id % 100000), dg = 1e-5;
    double c = cos(g / 2), s = sin(g / 2), c1 = cos((g + dg) / 2), s1 = sin((g + dg) / 2);
    double U0[5] = {c, c, 1 / cos(g), s, s}, U1[5] = {c1, c1, 1 / cos(g + dg), s1, s1};
    in[k + C_STRAIN * nb] = in[k + (C_STRAIN + 1) * nb] = -0.5 * dg * sin(g) / cos(g);
    in[k + (C_STRAIN + 3) * nb] = 0.5 * dg;
    for (int j = 0; j < 4; j++)
        in[k + (C_U0 + j) * nb] = U0[j], in[k + (C_U1 + j) * nb] = U1[j];
    for (int j = 0; j < 5; j++)
        in[k + (C_F0 + j) * nb] = U0[j], in[k + (C_F1 + j) * nb] = U1[j];
    for (int j = 0; j < 4; j++)
        in[k + (C_S0 + j) * nb] = j == 3 ? 0.01 : 0.004;
    const double sv[NSV] = {0, 0, 0.01, g * 180 / M_PI, 1, 1, 0, 1};
    for (int j = 0; j < NSV; j++)
        in[k + (C_SV0 + j) * nb] = sv[j];
    in[k + C_RHO * nb] = 2.53e-9, in[k + C_LEN * nb] = 1.0;
}

static int region_make(region *r, int nb, long points)
{
    r->nb = nb, r->nblocks = (points + nb - 1) / nb;
    size_t n = (size_t)r->nblocks * nb;
    r->in = calloc(n * NIN, sizeof(double));
    r->out = calloc(n * NOUT, sizeof(double));
    if (!r->in || !r->out)
        return 0;
    for (long b = 0; b < r->nblocks; b++)
        for (int k = 0; k < nb; k++)
            fill_point(r->in + (size_t)b * nb * NIN, nb, k, b * nb + k);
    return 1;
}

static void call_block(const law *L, int nb, double *in, double *out)
{
    int ndir = 3, nshr = 1, nsv = L->nsv, nfv = 0, np = L->nprops, ann = 0;
    double t = 1.0, dt = 1e-4;
    char name[80];
    memset(name, ' ', sizeof name);
    memcpy(name, L->name, strlen(L->name));
    double *c = in;
    vumat_(&nb, &ndir, &nshr, &nsv, &nfv, &np, &ann, &t, &t, &dt, name, c + C_COORD * nb,
           c + C_LEN * nb, L->props, c + C_RHO * nb, c + C_STRAIN * nb, c + C_SPIN * nb,
           c + C_TEMP * nb, c + C_U0 * nb, c + C_F0 * nb, c + C_TEMP * nb, c + C_S0 * nb,
           c + C_SV0 * nb, c + C_EINT * nb, c + C_EINEL * nb, c + C_TEMP * nb, c + C_U1 * nb,
           c + C_F1 * nb, c + C_TEMP * nb, out + O_S * nb, out + O_SV * nb, out + O_EINT * nb,
           out + O_EINEL * nb, 80);
}

/* The reference pass over one block: every input column read, every output written. */
static void pass_block(int nb, const double *in, double *out)
{
    for (int j = 0; j < NOUT; j++) {
        double *o = out + (size_t)j * nb;
        const double *a = in + (size_t)j * nb, *b = in + (size_t)(j + NOUT) * nb;
        const double *c = in + (size_t)(j + 2 * NOUT) * nb;
        const double *d = j + 3 * NOUT < NIN ? in + (size_t)(j + 3 * NOUT) * nb : a;
        for (int k = 0; k < nb; k++)
            o[k] = a[k] + b[k] + c[k] + d[k];
    }
}

typedef enum { RUN_LAW, RUN_MEM, RUN_CACHE } run_kind;

/* CPU seconds of one sweep over the region's points. */
static double sweep(const region *r, const law *L, run_kind kind)
{
    size_t bi = (size_t)r->nb * NIN, bo = (size_t)r->nb * NOUT;
    double t0 = cpu();
    for (long b = 0; b < r->nblocks; b++) {
        size_t o = kind == RUN_CACHE ? 0 : (size_t)b;
        if (kind == RUN_LAW)
            call_block(L, r->nb, r->in + o * bi, r->out + o * bo);
        else
            pass_block(r->nb, r->in + o * bi, r->out + o * bo);
    }
    return cpu() - t0;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* The least a valid VUMAT does: the old stress, state and energies handed
 * back, a zero thickness strain increment (plane stress), nothing computed.
 * Doing nothing at all would leave the results undefined, which the host
 * rightly reports (a non-finite stressNew) or warns of (strainInc(k, 3)). */
static void null_vumat(const int *nblock, const int *ndir, const int *nshr, const int *nstatev,
                       const int *nfieldv, const int *nprops, const int *lanneal,
                       const pf_real *stepTime, const pf_real *totalTime, const pf_real *dt,
                       const char *cmname, const pf_real *coordMp, const pf_real *charLength,
                       const pf_real *props, const pf_real *density, pf_real *strainInc,
                       const pf_real *relSpinInc, const pf_real *tempOld,
                       const pf_real *stretchOld, const pf_real *defgradOld,
                       const pf_real *fieldOld, const pf_real *stressOld,
                       const pf_real *stateOld, const pf_real *enerInternOld,
                       const pf_real *enerInelasOld, const pf_real *tempNew,
                       const pf_real *stretchNew, const pf_real *defgradNew,
                       const pf_real *fieldNew, pf_real *stressNew, pf_real *stateNew,
                       pf_real *enerInternNew, pf_real *enerInelasNew, pf_strlen cmname_len)
{
    (void)ndir, (void)nfieldv, (void)nprops;
    (void)lanneal, (void)stepTime, (void)totalTime, (void)dt, (void)cmname, (void)coordMp;
    (void)charLength, (void)props, (void)density, (void)relSpinInc;
    (void)tempOld, (void)stretchOld, (void)defgradOld, (void)fieldOld, (void)tempNew;
    (void)stretchNew, (void)defgradNew, (void)fieldNew, (void)cmname_len;
    const int nb = *nblock, nc = 3 + *nshr;
    for (int i = 0; i < nb * nc; i++)
        stressNew[i] = stressOld[i];
    for (int i = 0; i < nb * *nstatev; i++)
        stateNew[i] = stateOld[i];
    for (int k = 0; k < nb; k++) {
        enerInternNew[k] = enerInternOld[k], enerInelasNew[k] = enerInelasOld[k];
        if (*nshr == 1)
            strainInc[k + 2 * nb] = 0.0;
    }
}

/* What `plyform point` asks of the points it writes (the CSV itself aside). */
static int read_points(void *ctx, int inc, double time, int npoints, const pf_xhost_point *pts)
{
    double *sum = ctx;
    (void)inc, (void)time;
    for (int k = 0; k < npoints; k++)
        *sum += pts[k].s[0] + pts[k].le[0];
    return 0;
}

/* ns per point-increment of the explicit host around vumat (null_vumat:
 * the host's own cost), nincs increments of 136 points on picture-frame
 * paths, as `plyform point` runs them with *OUTPUT, FREQUENCY=100 (the host
 * forms the global stress and log strain for the increments written only);
 * the median of `repeats` runs. */
static double host_cost(pf_vumat_fn vumat, const law *L, int nb, int nincs, int repeats)
{
    enum { NP = 136 };
    static pf_path paths[NP];
    for (int k = 0; k < NP; k++) {
        pf_path_init(&paths[k], PF_PATH_PICTURE_FRAME, 1.0);
        paths[k].amount = 50.0 * M_PI / 180.0, paths[k].scale = 1.0 + 1e-3 * k;
    }
    pf_xhost_config c = {.vumat = vumat, .material = L->name, .props = L->props,
                         .nprops = L->nprops, .nstatev = L->nsv, .density = 1.0,
                         .char_length = 1.0, .plane_stress = 1, .npoints = NP, .paths = paths,
                         .nblock = nb, .nthreads = 1, .step_time = 1.0, .nincrements = nincs,
                         .out_every = 100};
    double t[REPEATS], sum = 0.0;
    char err[512];
    for (int r = 0; r < repeats; r++) {
        double t0 = cpu();
        if (pf_xhost_run(&c, read_points, &sum, err, sizeof err)) {
            fprintf(stderr, "bench: host: %s\n", err);
            exit(1);
        }
        t[r] = (cpu() - t0) / ((double)NP * nincs);
    }
    if (!isfinite(sum)) {
        fprintf(stderr, "bench: host: non-finite output\n");
        exit(1);
    }
    return 1e9 * median(t, repeats);
}

/* The null VUMAT's law: six states, as PF_WOVEN's. */
static const law null_law = {"NULL", {0}, 13, 6};

/* bench_vumat --host [NINC [NBLOCK]]: the host alone, around the null
 * VUMAT, PF_ISO and PF_WOVEN (the laws' time included), nblock 1, 16, 136,
 * 512; NINC increments (default 2000).  With NBLOCK: one run of the null
 * VUMAT's at that nblock, for callgrind (two runs, NINC apart, cancel the
 * start-up). */
static int host_only(const int sizes[4], int nincs, int nblock)
{
    if (nblock > 0) {
        printf("explicit host alone, 136 points, nblock %d, %d increments: %.1f ns per "
               "point-increment, CPU time, one run\n", nblock, nincs,
               host_cost(null_vumat, &null_law, nblock, nincs, 1));
        return 0;
    }
    printf("explicit host, 136 points, %d increments, output every 100th: ns per "
           "point-increment, CPU time, median of %d\n%-18s", nincs, REPEATS, "vumat");
    for (int i = 0; i < 4; i++)
        printf(" %9s%-4d", "nblock ", sizes[i]);
    printf("\n");
    for (int l = -1; l < 2; l++) {
        const law *L = l < 0 ? &null_law : &laws[l];
        printf("%-18s", l < 0 ? "null (host alone)" : L->name);
        for (int i = 0; i < 4; i++)
            printf(" %13.1f", host_cost(l < 0 ? null_vumat : vumat_, L, sizes[i], nincs, REPEATS));
        printf("\n");
    }
    return 0;
}

/* Points: four times the last-level cache the system reports, at most 1/4
 * of free memory.  Not capped lower: on this project's VM (508 MB reported)
 * a pass streams at the main-memory rate only beyond about 2 GB, and at
 * nearly twice that rate up to 1 GB (docs/bench.md). */
static long mem_points(void)
{
    long llc = sysconf(_SC_LEVEL3_CACHE_SIZE), avail = sysconf(_SC_AVPHYS_PAGES);
    double bytes = 4.0 * (llc > 0 ? (double)llc : 64e6);
    double cap = avail > 0 ? 0.25 * (double)avail * (double)sysconf(_SC_PAGESIZE) : 1e9;
    return (long)(fmin(bytes, cap) / ((NIN + NOUT) * sizeof(double)));
}

static void usage(FILE *f)
{
    fprintf(f, "usage: bench_vumat [FILE [POINTS]]   the laws, the references and the host;\n"
               "                                     FILE: the figures as JSON too, POINTS:\n"
               "                                     distinct points (default: 4 x the\n"
               "                                     last-level cache, at most 1/4 of free\n"
               "                                     memory)\n"
               "       bench_vumat --host [NINC [NBLOCK]]\n"
               "                                     the explicit host alone, NINC\n"
               "                                     increments (default 2000); NBLOCK: one\n"
               "                                     run at that nblock (for callgrind)\n"
               "       bench_vumat --help\n");
}

/* 0 and *value set when argv[i] is a whole number in 1..max, or is not
 * there (*value kept); else 2, having said why. */
static int count_arg(int argc, char **argv, int i, long max, long *value)
{
    if (i >= argc)
        return 0;
    char *end;
    errno = 0;
    long v = strtol(argv[i], &end, 10);
    if (end != argv[i] && *end == '\0' && errno == 0 && v > 0 && v <= max) {
        *value = v;
        return 0;
    }
    fprintf(stderr, "bench_vumat: '%s' is not a whole number from 1 to %ld\n", argv[i], max);
    usage(stderr);
    return 2;
}

int main(int argc, char **argv)
{
    static const int sizes[4] = {1, 16, 136, 512};
    int host = argc > 1 && strcmp(argv[1], "--host") == 0;
    if (argc > 1 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
        usage(stdout);
        return 0;
    }
    if (argc > 1 && argv[1][0] == '-' && !host) {
        fprintf(stderr, "bench_vumat: unknown option %s\n", argv[1]);
        usage(stderr);
        return 2;
    }
    if (argc > (host ? 4 : 3)) {
        fprintf(stderr, "bench_vumat: too many arguments\n");
        usage(stderr);
        return 2;
    }
    long nincs = 2000, nblock = 0, points = 0;
    if (host) {
        if (count_arg(argc, argv, 2, INT_MAX, &nincs) || count_arg(argc, argv, 3, 100000, &nblock))
            return 2;
        return host_only(sizes, (int)nincs, (int)nblock);
    }
    if (count_arg(argc, argv, 2, LONG_MAX, &points))
        return 2;
    FILE *js = argc > 1 ? fopen(argv[1], "w") : NULL;
    if (argc > 1 && !js) {
        fprintf(stderr, "bench: cannot write %s\n", argv[1]);
        return 1;
    }
    if (points == 0)
        points = mem_points();
    printf("vumat_, plane stress, double: ns per point-increment, CPU time, median of %d;\n"
           "%ld distinct points (%.0f MB, last-level cache %ld MB)\n", REPEATS, points,
           points * (NIN + NOUT) * 8e-6, sysconf(_SC_LEVEL3_CACHE_SIZE) >> 20);
    printf("%-18s %6s %9s %9s %9s %9s %9s %8s\n", "law", "nblock", "law ns", "mem ns",
           "cache ns", "law/mem", "law/cache", "mem GB/s");
    if (js)
        fprintf(js, "{\"points\": %ld, \"repeats\": %d, \"laws\": [", points, REPEATS);
    int first = 1;
    for (int i = 0; i < 4; i++) {
        region r;
        if (!region_make(&r, sizes[i], points)) {
            fprintf(stderr, "bench: out of memory\n");
            return 1;
        }
        double n = (double)r.nblocks * r.nb;
        for (size_t l = 0; l < sizeof laws / sizeof laws[0]; l++) {
            double tl[REPEATS], tm[REPEATS], tc[REPEATS];
            pf_abqerr_reset();
            for (int k = 0; k < REPEATS; k++) {
                tl[k] = sweep(&r, &laws[l], RUN_LAW) / n * 1e9;
                tm[k] = sweep(&r, NULL, RUN_MEM) / n * 1e9;
                tc[k] = sweep(&r, NULL, RUN_CACHE) / n * 1e9;
            }
            if (pf_abqerr_failed()) {
                fprintf(stderr, "bench: %s\n", pf_abqerr_message());
                return 1;
            }
            double a = median(tl, REPEATS), m = median(tm, REPEATS), c = median(tc, REPEATS);
            double gbs = (NIN + NOUT) * 8.0 / m;   /* bytes per ns = GB/s */
            printf("%-18s %6d %9.1f %9.2f %9.2f %9.1f %9.1f %8.1f\n", laws[l].name, r.nb, a, m,
                   c, a / m, a / c, gbs);
            if (js)
                fprintf(js, "%s\n  {\"law\": \"%s\", \"nblock\": %d, \"ns\": %.4g, "
                        "\"mem_ns\": %.4g, \"cache_ns\": %.4g, \"law_over_mem\": %.4g, "
                        "\"law_over_cache\": %.4g}", first ? "" : ",", laws[l].name, r.nb, a,
                        m, c, a / m, a / c);
            first = 0;
        }
        free(r.in), free(r.out);
    }
    printf("explicit host's own cost (a VUMAT that hands the old values back, 136 points, "
           "output every 100th increment):\n");
    if (js)
        fprintf(js, "\n], \"host\": [");
    for (int i = 0; i < 4; i++) {
        double h = host_cost(null_vumat, &null_law, sizes[i], 2000, REPEATS);
        printf("  nblock %4d: %8.1f ns per point-increment\n", sizes[i], h);
        if (js)
            fprintf(js, "%s{\"nblock\": %d, \"ns\": %.4g}", i ? ", " : "", sizes[i], h);
    }
    if (js) {
        fprintf(js, "]}\n");
        fclose(js);
    }
    return 0;
}
