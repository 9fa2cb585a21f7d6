/* make bench: the section laws through vugens_ (PF_BEND_VK, PF_BEND_MAXWELL
 * with a linear and with a sinh-law branch; double) at nblock 1, 16, 136,
 * 512, as CPU time per point-increment (median of repeats), against a pass
 * from main memory and a cache-resident pass over the same bytes per point
 * (tests/bench_common.h).  The bytes are the arrays vugens_ reads (strainInc,
 * curvInc, forceOld, stateOld, the energies, temperatures and both defgrads:
 * 31 doubles) and writes (forceNew, momentNew, stateNew, the energies and
 * the 36 of ddndde: 51 doubles); the arrays it never reads (coordMp, direct,
 * thickness, momentOld, tvsDamage) point at one small shared buffer.
 * `bench_vugens FILE [POINTS]` also writes the figures as JSON. */
#include <plyform/abaqus.h>

#include <string.h>

#include "tests/bench_common.h"

#define NSV 7   /* PF_BEND_VK, PF_BEND_MAXWELL with one branch */
#define MAXNB 512

/* Input columns of a point (a block's column j at in + j nb). */
enum { C_STRAIN = 0, C_CURV = 4, C_F0 = 7, C_SV0 = 10, C_EINT = 17, C_EINEL = 18,
       C_TEMP0 = 19, C_TEMP1 = 20, C_DEF0 = 21, C_DEF1 = 26, NIN = 31 };
enum { O_F1 = 0, O_M1 = 3, O_SV1 = 6, O_EINT = 13, O_EINEL = 14, O_DDN = 15, NOUT = 51 };

typedef struct {
    const char *name;
    double props[13];
    int nprops;
} law;

/* The rotation-bending fits' sections at their optima (docs/bench.md):
 * the Voigt-Kelvin tape, a linear Maxwell branch and the sinh-law one. */
static const law laws[] = {
    {"PF_BEND_VK_BENCH", {0.2, 1., 0., 90., 1., 1., 0., 114.8, 1205., 0., 0., 1.}, 12},
    {"PF_BEND_MAXWELL_LINEAR",
     {0.2, 1., 0., 90., 1., 1., 0., 104.4, 1., 1602.7, 2000., 0., 0.}, 13},
    {"PF_BEND_MAXWELL_SINH",
     {0.2, 1., 0., 90., 1., 1., 0., 104.4, 1., 1602.7, 19883., 25.54, -0.1872}, 13},
};

/* A bent, slightly sheared point mid-test (1 rpm, 20 mm bending length):
 * curvature increment 1e-4 1/mm over dt = 0.02 s, moments of about 0.02
 * N mm/mm in the spring and the branch, each point a little different. */
static void fill_point(double *in, int nb, int k, long id)
{
    double g = 1e-3 * (double)(id % 1000) / 1000.0, f = 1.0 + 1e-9 * (double)(id % 997);
    const double F[5] = {f, 1.0, 1.0, g, g};   /* F11, F22, F33, F12, F21 */
    for (int j = 0; j < 5; j++)
        in[k + (C_DEF0 + j) * nb] = F[j], in[k + (C_DEF1 + j) * nb] = F[j];
    in[k + C_CURV * nb] = 1e-4 * f;
    in[k + (C_CURV + 1) * nb] = 1e-6;
    const double sv[NSV] = {0.02 * f, 1e-4, 0.0, 0.02, 1e-4, 0.0, 3.0};
    for (int j = 0; j < NSV; j++)
        in[k + (C_SV0 + j) * nb] = sv[j];
    in[k + C_TEMP0 * nb] = in[k + C_TEMP1 * nb] = 260.0;
}

static double unread[9 * MAXNB];   /* the arrays vugens_ does not read */

static void call_block(const void *lv, int nb, double *in, double *out)
{
    const law *L = lv;
    int ndir = 2, nshr = 1, nsv = NSV, nfv = 0, kpt = 1, kinc = 100, np = L->nprops;
    static int jelem[MAXNB];
    double t = 1.0, dt = 0.02;
    char name[80];
    memset(name, ' ', sizeof name);
    memcpy(name, L->name, strlen(L->name));
    double *c = in, *o = out;
    vugens_(&nb, &ndir, &nshr, &nsv, &nfv, jelem, &kpt, &kinc, &t, &t, &dt, name, unread,
            c + C_STRAIN * nb, c + C_CURV * nb, c + C_TEMP0 * nb, unread, c + C_DEF0 * nb,
            unread, &np, L->props, unread, c + C_TEMP1 * nb, unread, c + C_DEF1 * nb,
            c + C_F0 * nb, unread, c + C_SV0 * nb, c + C_EINT * nb, c + C_EINEL * nb,
            o + O_F1 * nb, o + O_M1 * nb, o + O_SV1 * nb, o + O_EINT * nb, o + O_EINEL * nb,
            o + O_DDN * nb, unread, 80);
}

static const char *law_name(int l) { return laws[l].name; }
static const void *law_at(int l) { return &laws[l]; }

static void fill(const bench_region *r, int l)
{
    if (l > 0)
        return;   /* the laws do not change their inputs but e33: one fill serves */
    for (long b = 0; b < r->nblocks; b++)
        for (int k = 0; k < r->nb; k++)
            fill_point(bench_block_in(r, b), r->nb, k, b * r->nb + k);
}

int main(int argc, char **argv)
{
    enum { NLAWS = sizeof laws / sizeof laws[0] };
    static double ns[NLAWS][BENCH_NSIZES][3];
    const bench_spec sp = {"bench_vugens", "vugens_, double", NIN, NOUT, NLAWS, law_name,
                           law_at, call_block, fill};
    return bench_main(&sp, argc, argv, ns);
}
