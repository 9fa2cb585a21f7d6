/* make bench: PF_FRIC through vuinter_ at nblock 1, 16, 136, 512, every
 * contact point slipping, with the linear slip condition (7 props: the
 * closed-form return) and with the Stribeck term (14 props: Newton on the
 * concave slip condition) in two regimes, a mild one (the residual
 * monotone) and a stiff one (velocity weakening beyond the penalty, DMU p /
 * (dt VS) > KT): CPU time per point-increment (median of repeats) against a
 * pass from main memory and a cache-resident pass over the same bytes per
 * point (tests/bench_common.h).  The bytes: what vuinter_ reads (stress,
 * statev, rdisp, drdisp, alocaldir: 26 doubles) and writes (stress and
 * statev in place, sed, sfd, spd, scd, svd, fluxSlv, fluxMst: 18); the
 * arrays it never reads point at one small shared buffer.  The points keep
 * slipping from sweep to sweep (stress and statev are updated in place), so
 * every sweep sees the same steady slip.  `bench_vuinter FILE [POINTS]` also
 * writes the figures as JSON. */
#include <plyform/abaqus.h>

#include <string.h>

#include "tests/bench_common.h"

#define ND 3
#define NSV 8
#define MAXNB 512

/* A block's arrays: in + j nb for the point-major (component fastest)
 * arrays of vuinter_, in the order read. */
enum { C_STRESS = 0, C_STATE = 3, C_RDISP = 11, C_DRDISP = 14, C_DIR = 17, NIN = 26 };
enum { O_SED = 0, O_SFD, O_SPD, O_SCD, O_SVD, O_FS, O_FM, NOUT = 18 };

typedef struct {
    const char *name;
    double props[14];
    int nprops;
} law;

static const law laws[] = {
    {"PF_FRIC linear", {1000, 100, 0.2, 0.002, 0.005, 0, 0}, 7},
    {"PF_FRIC Stribeck mild", {1000, 100, 0.2, 0.002, 0.005, 0, 0, 0, 0, 0, 20, 273.15, 0.1, 2.0},
     14},
    {"PF_FRIC Stribeck stiff",
     {1000, 100, 0.2, 0.002, 0.005, 0, 0, 0, 0, 0, 20, 273.15, 0.3, 0.01}, 14},
};

#define DT 1e-3

/* In contact (p = 0.1 MPa) and slipping along t1 at 1 to 2 mm/s. */
static void fill_block(double *in, int nb, long first)
{
    static const double d[9] = {0, 0, 1, 1, 0, 0, 0, 1, 0};
    for (int k = 0; k < nb; k++) {
        double v = 1.0 + (double)((first + k) % 1000) / 1000.0;
        in[C_RDISP * nb + k * ND] = 1e-4;
        in[C_DRDISP * nb + k * ND + 1] = v * DT;
        memcpy(in + C_DIR * nb + k * 9, d, sizeof d);
    }
}

static double unread[4 * ND * MAXNB];
static int ids[4 * MAXNB];

static void call_block(const void *lv, int nb, double *in, double *out)
{
    const law *L = lv;
    char name[80], blank[80];
    memset(name, ' ', 80), memset(blank, ' ', 80);
    memcpy(name, "PF_FRIC_BENCH", 13);
    const int one = 1, nd = ND, nsurf = 2, nfac = 4, nsv = NSV, zero = 0, np = L->nprops;
    const double tstep = 0.0, tglb = 0.0, dt = DT;
    double *o = out;
    vuinter_(o + O_SFD * nb, o + O_SCD * nb, o + O_SPD * nb, o + O_SVD * nb, in + C_STRESS * nb,
             o + O_FS * nb, o + O_FM * nb, o + O_SED * nb, in + C_STATE * nb, &one, &one, &nfac,
             &nb, &nb, &nsurf, &nd, &nsv, &np, &zero, &zero, &one, ids, ids, ids, &tstep, &tglb,
             &dt, name, blank, blank, in + C_RDISP * nb, in + C_DRDISP * nb, unread, unread,
             unread, unread, unread, unread, in + C_DIR * nb, L->props, unread, unread, unread,
             unread, unread, unread, unread, unread, unread, 80, 80, 80);
}

static const char *law_name(int l) { return laws[l].name; }
static const void *law_at(int l) { return &laws[l]; }

/* Before each law: every point back to the start of its slip. */
static void fill(const bench_region *r, int l)
{
    (void)l;
    for (long b = 0; b < r->nblocks; b++) {
        memset(bench_block_in(r, b), 0, (size_t)r->nb * NIN * sizeof(double));
        fill_block(bench_block_in(r, b), r->nb, b * r->nb);
    }
}

int main(int argc, char **argv)
{
    enum { NLAWS = sizeof laws / sizeof laws[0] };
    static double ns[NLAWS][BENCH_NSIZES][3];
    const bench_spec sp = {"bench_vuinter", "vuinter_ (PF_FRIC), double, every point slipping",
                           NIN, NOUT, NLAWS, law_name, law_at, call_block, fill};
    int rc = bench_main(&sp, argc, argv, ns);
    if (rc == 0)
        printf("Stribeck over linear at nblock 136: mild %.2f, stiff %.2f\n",
               ns[1][2][0] / ns[0][2][0], ns[2][2][0] / ns[0][2][0]);
    return rc;
}
