#include "driver/hosts/section_host.h"

#include "core/msg.h"
#include "vugens/layout.h"
#include "vugens/ugens.h"
#include "driver/hosts/abqerr.h"
#include "driver/hosts/guard.h"
#include "driver/hosts/steptime.h"

#include <assert.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const pf_shost_columns[PF_SHOST_NCOLUMNS] = {
    "time", "F11", "F12", "F21", "F22", "STH", "SE1", "SE2", "SE3", "SK1", "SK2", "SK3",
    "SF1", "SF2", "SF3", "SM1", "SM2", "SM3", "ENER_INTERN", "ENER_INELAS"};

const char *pf_sentry_name(pf_sentry e)
{
    return e == PF_SENTRY_UGENS ? "UGENS" : "VUGENS";
}

/* The arrays handed to ugens_, each with its guard words (guard.h). */
enum { G_DDNDDE, G_FORCE, G_STATEV, G_SSE, G_SPD, G_PNEWDT, G_STRAN, G_DSTRAN, G_DFGRD, G_N };

typedef struct {
    const pf_shost_config *cfg;
    pf_shost_point *pts;
    double *state;           /* npoints x nstatev, point-major */
    double *sse, *spd, *tvs; /* per point: UGENS energies, VUGENS tvsDamage */
    double props0[1];        /* stands in for an empty props array */
    int jprops0[1];
    char name[80];
    pf_gens_section sec;     /* plyform's own ugens_: the section resolved once */
    /* ugens_'s arrays with their guard words, one allocation a run (every
     * entry is written before each call, the guards armed) */
    double *args;
    pf_guard g[G_N];
} shost;

static double det2(const double F[4])
{
    return F[0] * F[3] - F[1] * F[2];
}

static int finite_all(const double *a, int n, int stride)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(a[i * stride]))
            return 0;
    return 1;
}

/* Abaqus/Standard measures: [e11, e22, 2 e12, k11, k22, 2 k12]. */
static void engineering(const pf_shost_input *in, double g[6])
{
    for (int j = 0; j < 3; j++) {
        g[j] = (j == 2 ? 2.0 : 1.0) * in->e[j];
        g[3 + j] = (j == 2 ? 2.0 : 1.0) * in->k[j];
    }
}

/* F (in-plane F11, F12, F21, F22 and F33) as DFGRD(3,3), column-major. */
static void dfgrd_of(const double F[4], double f33, double d[9])
{
    memset(d, 0, 9 * sizeof *d);
    d[0] = F[0], d[3] = F[1], d[1] = F[2], d[4] = F[3], d[8] = f33;
}

/* Carves the arrays out of one allocation; NULL when out of memory. */
static double *ugens_args(int nsv, pf_guard g[G_N])
{
    static const char *const name[G_N] = {"DDNDDE", "FORCE", "STATEV", "SSE",  "SPD",
                                          "PNEWDT", "STRAN", "DSTRAN", "DFGRD"};
    const size_t n[G_N] = {36, 6, (size_t)nsv, 1, 1, 1, 6, 6, 9}, gw = pf_guard_words(1);
    size_t total = 0;
    for (int i = 0; i < G_N; i++)
        total += n[i] + gw;
    double *all = calloc(total, sizeof *all), *p = all;
    for (int i = 0; all && i < G_N; i++) {
        g[i] = (pf_guard){p, n[i], 1, PF_GUARD_POINTS, name[i],
                          i == G_STATEV ? "VARIABLES" : "entries"};
        p += n[i] + gw;
    }
    return all;
}

/* One ugens_ call for point k over increment inc.  UG_ZERO: the zero-increment
 * call (DSTRAN = 0, F at the start), whose results are thrown away but for a
 * check of DDNDDE (and a revise); UG_TRIAL: the increment to in1, thrown
 * away likewise (a revise's iteration); UG_COMMIT: the increment, kept. */
enum { UG_COMMIT, UG_ZERO, UG_TRIAL };
static int ugens_call(shost *h, int k, int inc, double t0, double dt,
                      const pf_shost_input *in1, int mode, char *err, size_t errlen)
{
    const int zero = mode == UG_ZERO;
    const pf_shost_config *c = h->cfg;
    pf_shost_point *p = &h->pts[k];
    const pf_shost_input *in0 = &p->in;
    const int nsv = c->nstatev;
    double g1[6], tss[2] = {0.0, 0.0};
    double time[2] = {t0, t0}, temp = in0->temp, dtemp = zero ? 0.0 : in1->temp - in0->temp;
    double predef[1] = {0.0}, dpred[1] = {0.0}, coords[3] = {(double)k, 0.0, 0.0};
    double celent = c->char_length, thick = c->thickness, curv[4] = {0, 0, 0, 0};
    double basis[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    int ndi = 2, nshr = 1, nsecv = PF_GENS_NSECV, nstatv = nsv, nprops = c->nprops;
    int njprop = c->njprops, noel = k + 1, npt = 1, kstep = 1, kinc = inc, nit = zero ? 0 : 1;
    int linper = 0;
    pf_guard *g = h->g;
    double *ddn = g[G_DDNDDE].a, *force = g[G_FORCE].a, *statev = g[G_STATEV].a;
    double *stran = g[G_STRAN].a, *dstran = g[G_DSTRAN].a, *dfgrd = g[G_DFGRD].a;
    double *sse = g[G_SSE].a, *spd = g[G_SPD].a, *pnewdt = g[G_PNEWDT].a;
    *sse = h->sse[k], *spd = h->spd[k], *pnewdt = 1.0;
    memcpy(statev, h->state + (size_t)k * nsv, (size_t)nsv * sizeof *statev);
    engineering(in0, stran);
    engineering(in1, g1);
    for (int j = 0; j < 6; j++) {
        dstran[j] = zero ? 0.0 : g1[j] - stran[j];
        force[j] = j < 3 ? p->N[j] : p->M[j - 3];
    }
    memset(ddn, 0, 36 * sizeof *ddn);
    const double *F = zero ? in0->F : in1->F;
    dfgrd_of(F, 1.0 / det2(F), dfgrd);
    pf_guard_arm(g, G_N);
    pf_abqerr_reset();
#define UGENS_ARGS                                                                          \
    ddn, force, statev, sse, spd, pnewdt, stran, dstran, tss, time, &dt, &temp, &dtemp, predef, \
        dpred, h->name, &ndi, &nshr, &nsecv, &nstatv, c->nprops > 0 ? c->props : h->props0,   \
        c->njprops > 0 ? c->jprops : h->jprops0, &nprops, &njprop, coords, &celent, &thick,    \
        dfgrd, curv, basis, &noel, &npt, &kstep, &kinc, &nit, &linper, 80
    /* plyform's own ugens_ keeps its section look-up here (vugens/ugens.h) */
    if (c->ugens == ugens_)
        pf_ugens_with(&h->sec, UGENS_ARGS);
    else
        c->ugens(UGENS_ARGS);
#undef UGENS_ARGS
    int ok = 0;
    const char *what = zero ? "zero-increment call" : (mode == UG_TRIAL ? "trial call" : "call");
    char past[200];
    if (pf_guard_check(g, G_N, "ugens_", past, sizeof past))
        snprintf(err, errlen, "ugens_ %s, increment %d, point %d: %s", what, inc, k + 1, past);
    else if (pf_abqerr_failed())
        snprintf(err, errlen, "ugens_ %s, increment %d, point %d: %s", what, inc, k + 1,
                 pf_abqerr_message());
    else if (!finite_all(ddn, 36, 1) || (!zero && !finite_all(force, 6, 1)))
        snprintf(err, errlen, "ugens_ %s, increment %d, point %d: non-finite %s", what, inc,
                 k + 1, finite_all(ddn, 36, 1) ? "FORCE" : "DDNDDE");
    else if (!zero && *pnewdt < 1.0)
        snprintf(err, errlen, "ugens_ asked for a smaller increment (PNEWDT = %g) at increment "
                 "%d, point %d; the section host uses fixed increments: raise INC on *STEP",
                 *pnewdt, inc, k + 1);
    else
        ok = 1;
    if (ok && mode == UG_COMMIT) {
        for (int j = 0; j < 3; j++)
            p->N[j] = force[j], p->M[j] = force[3 + j];
        memcpy(h->state + (size_t)k * nsv, statev, (size_t)nsv * sizeof *statev);
        memcpy(p->ddndde, ddn, 36 * sizeof *ddn);
        h->sse[k] = *sse, h->spd[k] = *spd;
        p->e_intern = *sse + *spd, p->e_inelas = *spd;
        p->f33 = 1.0 / det2(in1->F);
        p->in = *in1;
    }
    return ok;
}

/* Column-major block buffers for one vugens_ call. */
typedef struct {
    double *coord, *strain, *curv, *temp0, *temp1, *field, *def0, *def1, *direct, *thick;
    double *force0, *force1, *mom0, *mom1, *state0, *state1;
    double *eint0, *eint1, *einel0, *einel1, *ddn, *tvs;
    int *jelem;
    double *all;
} vblock;

/* Each array followed by its guard words (guard.h). */
static double *carve(double **next, int cap, int ncomp)
{
    double *r = *next;
    *next += (size_t)cap * (size_t)(ncomp > 0 ? ncomp : 1) + pf_guard_words((size_t)cap);
    return r;
}

enum { VG_N = 22 };   /* the double arrays handed to vugens_ */

static int vblock_alloc(vblock *b, int cap, int nsv)
{
    int per = 3 + 4 + 3 + 1 + 1 + 1 + 5 + 5 + 9 + 1 + 4 * 3 + 2 * (nsv > 0 ? nsv : 1) + 4 + 36 + 1;
    b->all = calloc((size_t)cap * (size_t)per + VG_N * pf_guard_words((size_t)cap),
                    sizeof(double));
    b->jelem = calloc((size_t)cap, sizeof(int));
    if (!b->all || !b->jelem)
        return 0;
    double *n = b->all;
    b->coord = carve(&n, cap, 3), b->strain = carve(&n, cap, 4), b->curv = carve(&n, cap, 3);
    b->temp0 = carve(&n, cap, 1), b->temp1 = carve(&n, cap, 1), b->field = carve(&n, cap, 1);
    b->def0 = carve(&n, cap, 5), b->def1 = carve(&n, cap, 5), b->direct = carve(&n, cap, 9);
    b->thick = carve(&n, cap, 1);
    b->force0 = carve(&n, cap, 3), b->force1 = carve(&n, cap, 3);
    b->mom0 = carve(&n, cap, 3), b->mom1 = carve(&n, cap, 3);
    b->state0 = carve(&n, cap, nsv), b->state1 = carve(&n, cap, nsv);
    b->eint0 = carve(&n, cap, 1), b->eint1 = carve(&n, cap, 1);
    b->einel0 = carve(&n, cap, 1), b->einel1 = carve(&n, cap, 1);
    b->ddn = carve(&n, cap, 36), b->tvs = carve(&n, cap, 1);
    return 1;
}

/* The inputs of point k into slot i of a block of n; in1 NULL: packaging. */
static void vstage(const shost *h, vblock *b, int n, int i, int k, const pf_shost_input *in1)
{
    const pf_shost_config *c = h->cfg;
    const pf_shost_point *p = &h->pts[k];
    const int nsv = c->nstatev;
    /* Packaging call: small fictitious increments, as for a VUMAT's data check. */
    static const double fe[4] = {1e-6, -3e-7, 0.0, 2e-7}, fk[3] = {1e-6, -5e-7, 3e-7};
    static const double I2[4] = {1.0, 0.0, 0.0, 1.0};
    b->jelem[i] = k + 1;
    for (int j = 0; j < 3; j++)
        b->coord[i + j * n] = j == 0 ? (double)k : 0.0;
    for (int j = 0; j < 4; j++) {
        int m = j < 2 ? j : j - 1; /* strainInc slot j -> e index (slot 2 is e33) */
        b->strain[i + j * n] = j == PF_VUGENS_E33 ? 0.0 : in1 ? in1->e[m] - p->in.e[m] : fe[j];
    }
    for (int j = 0; j < 3; j++)
        b->curv[i + j * n] = in1 ? in1->k[j] - p->in.k[j] : fk[j];
    b->temp0[i] = p->in.temp;
    b->temp1[i] = in1 ? in1->temp : p->in.temp;
    b->field[i] = 0.0;
    pf_vugens_pack_defgrad(b->def0, n, i, in1 ? p->in.F : I2, in1 ? p->f33 : 1.0);
    pf_vugens_pack_defgrad(b->def1, n, i, in1 ? in1->F : I2, in1 ? p->f33 : 1.0);
    for (int j = 0; j < 9; j++)
        b->direct[i + j * n] = (j % 4 == 0) ? 1.0 : 0.0;
    b->thick[i] = c->thickness * (in1 ? p->f33 : 1.0);
    /* New values start as the old ones: what a routine leaves alone keeps. */
    for (int j = 0; j < 3; j++) {
        b->force0[i + j * n] = b->force1[i + j * n] = in1 ? p->N[j] : 0.0;
        b->mom0[i + j * n] = b->mom1[i + j * n] = in1 ? p->M[j] : 0.0;
    }
    for (int j = 0; j < nsv; j++)
        b->state0[i + j * n] = b->state1[i + j * n] = h->state[(size_t)k * nsv + j];
    b->eint0[i] = b->eint1[i] = in1 ? p->e_intern : 0.0;
    b->einel0[i] = b->einel1[i] = in1 ? p->e_inelas : 0.0;
    for (int j = 0; j < 36; j++)
        b->ddn[i + j * n] = 0.0;
    b->tvs[i] = h->tvs[k];
}

/* The answer for point k from slot i back into the host; 0 with a message
 * if it is not usable. */
static int vunstage(shost *h, vblock *b, int n, int i, int k, const pf_shost_input *in1,
                    char *err, size_t errlen)
{
    const int nsv = h->cfg->nstatev;
    pf_shost_point *p = &h->pts[k];
    double e33 = b->strain[i + PF_VUGENS_E33 * n];
    const char *bad = !finite_all(b->force1 + i, 3, n) ? "a non-finite forceNew"
                      : !finite_all(b->mom1 + i, 3, n) ? "a non-finite momentNew"
                      : !finite_all(b->ddn + i, 36, n) ? "a non-finite ddndde"
                      : !(isfinite(e33) && fabs(e33) < 2.0) ? "thickness strain increment"
                                                           : NULL;
    if (bad) {
        snprintf(err, errlen, "vugens_ %s, point %d: the routine returned %s", in1 ? "call"
                 : "packaging call (t = 0)", k + 1, bad);
        if (bad[0] == 't')
            snprintf(err + strlen(err), errlen - strlen(err), " %g in strainInc(k,3)", e33);
        return 0;
    }
    if (!in1)
        return 1;
    for (int j = 0; j < 3; j++)
        p->N[j] = b->force1[i + j * n], p->M[j] = b->mom1[i + j * n];
    for (int j = 0; j < nsv; j++)
        h->state[(size_t)k * nsv + j] = b->state1[i + j * n];
    for (int j = 0; j < 36; j++)
        p->ddndde[j] = b->ddn[i + j * n];
    p->e_intern = b->eint1[i], p->e_inelas = b->einel1[i];
    h->tvs[k] = b->tvs[i];
    p->f33 *= exp(e33);
    p->in = *in1;
    return 1;
}

/* The arrays of a call on n points, as sized for it. */
static void vguards(const vblock *b, int n, int nsv, pf_guard g[VG_N])
{
    const size_t m = (size_t)n, s = (size_t)nsv;
    const char *c = "components";
    const pf_guard all[VG_N] = {
        {b->coord, 3, m, PF_GUARD_COLUMNS, "coordMp", c},
        {b->strain, PF_VUGENS_NSTRAIN, m, PF_GUARD_COLUMNS, "strainInc", c},
        {b->curv, 3, m, PF_GUARD_COLUMNS, "curvInc", c},
        {b->temp0, 1, m, PF_GUARD_COLUMNS, "tempOld", c},
        {b->temp1, 1, m, PF_GUARD_COLUMNS, "tempNew", c},
        {b->field, 0, m, PF_GUARD_COLUMNS, "fieldOld/fieldNew (nfieldv 0)", c},
        {b->def0, PF_VUGENS_NDEFGRAD, m, PF_GUARD_COLUMNS, "defgradOld", c},
        {b->def1, PF_VUGENS_NDEFGRAD, m, PF_GUARD_COLUMNS, "defgradNew", c},
        {b->direct, 9, m, PF_GUARD_COLUMNS, "direct", c},
        {b->thick, 1, m, PF_GUARD_COLUMNS, "thickness", c},
        {b->force0, 3, m, PF_GUARD_COLUMNS, "forceOld", c},
        {b->force1, 3, m, PF_GUARD_COLUMNS, "forceNew", c},
        {b->mom0, 3, m, PF_GUARD_COLUMNS, "momentOld", c},
        {b->mom1, 3, m, PF_GUARD_COLUMNS, "momentNew", c},
        {b->state0, s, m, PF_GUARD_COLUMNS, "stateOld", "VARIABLES"},
        {b->state1, s, m, PF_GUARD_COLUMNS, "stateNew", "VARIABLES"},
        {b->eint0, 1, m, PF_GUARD_COLUMNS, "enerInternOld", c},
        {b->eint1, 1, m, PF_GUARD_COLUMNS, "enerInternNew", c},
        {b->einel0, 1, m, PF_GUARD_COLUMNS, "enerInelasOld", c},
        {b->einel1, 1, m, PF_GUARD_COLUMNS, "enerInelasNew", c},
        {b->ddn, 36, m, PF_GUARD_COLUMNS, "ddndde", c},
        {b->tvs, 1, m, PF_GUARD_COLUMNS, "tvsDamage", c},
    };
    memcpy(g, all, sizeof all);
}

/* One vugens_ call on points first .. first+n-1; in1 NULL: packaging. */
static int vugens_block(shost *h, vblock *b, int first, int n, int inc, double t1, double dt,
                        const pf_shost_input *in1, char *err, size_t errlen)
{
    const pf_shost_config *c = h->cfg;
    assert(n >= 1 && n <= c->nblock && first >= 0 && first + n <= c->npoints &&
           "a block within the buffers vblock_alloc made");
    for (int i = 0; i < n; i++)
        vstage(h, b, n, i, first + i, in1 ? &in1[first + i] : NULL);
    int ndir = 2, nshr = 1, nsv = c->nstatev, nfv = 0, kpt = 1, kinc = inc, np = c->nprops;
    double time = in1 ? t1 : 0.0, h_dt = in1 ? dt : 0.0;
    pf_guard g[VG_N];
    vguards(b, n, nsv, g);
    pf_guard_arm(g, VG_N);
    pf_abqerr_reset();
    c->vugens(&n, &ndir, &nshr, &nsv, &nfv, b->jelem, &kpt, &kinc, &time, &time, &h_dt,
              h->name, b->coord, b->strain, b->curv, b->temp0, b->field, b->def0, b->direct,
              &np, np > 0 ? c->props : h->props0, b->thick, b->temp1, b->field, b->def1,
              b->force0, b->mom0, b->state0, b->eint0, b->einel0, b->force1, b->mom1,
              b->state1, b->eint1, b->einel1, b->ddn, b->tvs, 80);
    char past[200];
    if (pf_guard_check(g, VG_N, "vugens_", past, sizeof past))
        pf_abqerr_host_error(past);   /* the cause of whatever else went wrong */
    if (pf_abqerr_failed()) {
        snprintf(err, errlen, "vugens_ %s, points %d..%d: %s",
                 in1 ? "call" : "packaging call (t = 0)", first + 1, first + n,
                 pf_abqerr_message());
        if (in1)
            snprintf(err + strlen(err), errlen - strlen(err), " (increment %d)", inc);
        return 0;
    }
    for (int i = 0; i < n; i++)
        if (!vunstage(h, b, n, i, first + i, in1 ? &in1[first + i] : NULL, err, errlen)) {
            if (in1)
                snprintf(err + strlen(err), errlen - strlen(err), " (increment %d)", inc);
            return 0;
        }
    return 1;
}

static int vugens_increment(shost *h, vblock *b, int inc, double t1, double dt,
                            const pf_shost_input *in1, char *err, size_t errlen)
{
    const pf_shost_config *c = h->cfg;
    for (int first = 0; first < c->npoints; first += c->nblock) {
        int n = c->npoints - first < c->nblock ? c->npoints - first : c->nblock;
        if (!vugens_block(h, b, first, n, inc, t1, dt, in1, err, errlen))
            return 0;
    }
    return 1;
}

static int check_config(const pf_shost_config *c, char *err, size_t errlen)
{
    if ((c->entry == PF_SENTRY_UGENS && !c->ugens) ||
        (c->entry == PF_SENTRY_VUGENS && !c->vugens))
        snprintf(err, errlen, "no %s entry point to call", pf_sentry_name(c->entry));
    else if (c->npoints < 1 || c->nblock < 1 || c->nincrements < 1 || !(c->step_time > 0.0))
        snprintf(err, errlen, "need points >= 1, nblock >= 1, increments >= 1, time > 0");
    else if (c->nstatev < 0 || c->nprops < 0 || c->njprops < 0 || !c->input)
        snprintf(err, errlen, "negative nstatev or nprops, or no input histories");
    else if (!(c->thickness > 0.0) || !(c->char_length > 0.0))
        snprintf(err, errlen, "need thickness > 0 and a characteristic length > 0");
    else if (c->revise && c->entry != PF_SENTRY_UGENS)
        snprintf(err, errlen, "an input revised from a zero increment needs UGENS");
    else
        return 1;
    return 0;
}

/* Histories of every point at time t into in[]; 0 with a message on error. */
static int inputs_at(const pf_shost_config *c, double t, pf_shost_input *in, char *err,
                     size_t errlen)
{
    for (int k = 0; k < c->npoints; k++) {
        memset(&in[k], 0, sizeof in[k]);
        in[k].F[0] = in[k].F[3] = 1.0;
        if (c->input(c->input_ctx, k, t, &in[k]) != 0) {
            snprintf(err, errlen, "no input for point %d at t = %g", k + 1, t);
            return 0;
        }
        if (!(det2(in[k].F) > 0.0)) {
            snprintf(err, errlen, "point %d at t = %g: in-plane det F = %g <= 0", k + 1, t,
                     det2(in[k].F));
            return 0;
        }
    }
    return 1;
}

/* cfg->revise on point k's end-of-increment input, from the zero-increment
 * call just made (its FORCE and DDNDDE still in the arguments), then from
 * trial calls to the revised input while the revise asks; 0 with a message
 * on error. */
static int revised(shost *h, int k, int inc, double t0, double t1, pf_shost_input *in1,
                   char *err, size_t errlen)
{
    const pf_shost_config *c = h->cfg;
    if (!c->revise)
        return 1;
    const pf_shost_input *x = &h->pts[k].in;
    for (int it = 0; it < PF_SHOST_REVISE_MAX; it++) {
        if (it > 0 && !ugens_call(h, k, inc, t0, t1 - t0, in1, UG_TRIAL, err, errlen))
            return 0;
        int rc = c->revise(c->input_ctx, k, t1, it, x, h->g[G_FORCE].a, h->g[G_DDNDDE].a, in1);
        if (rc < 0) {
            snprintf(err, errlen, "no revised input for point %d at t = %g", k + 1, t1);
            return 0;
        }
        if (rc == 0)
            return 1;
        x = in1;
    }
    snprintf(err, errlen, "the revised input for point %d at t = %g did not settle in %d "
             "calls of ugens_", k + 1, t1, PF_SHOST_REVISE_MAX);
    return 0;
}

int pf_shost_bind(pf_shost_config *cfg, const pf_entries *e, char *err, size_t errlen)
{
    cfg->ugens = e->ugens;
    cfg->vugens = e->vugens;
    if ((cfg->entry == PF_SENTRY_UGENS && e->ugens) ||
        (cfg->entry == PF_SENTRY_VUGENS && e->vugens))
        return 0;
    snprintf(err, errlen, "%s does not export %s", e->origin,
             cfg->entry == PF_SENTRY_UGENS ? "ugens_" : "vugens_");
    return -1;
}

int pf_shost_run(const pf_shost_config *cfg, pf_shost_output_fn out, void *ctx, char *err,
                 size_t errlen)
{
    if (!check_config(cfg, err, errlen))
        return -1;
    const int np = cfg->npoints, nsv = cfg->nstatev;
    shost h = {cfg, NULL, NULL, NULL, NULL, NULL, {0.0}, {0}, {0}, PF_GENS_SECTION_INIT,
               NULL, {{0}}};
    pf_fortran_name(h.name, sizeof h.name, cfg->section);
    vblock b = {0};
    pf_shost_input *in1 = calloc((size_t)np, sizeof *in1);
    h.pts = calloc((size_t)np, sizeof *h.pts);
    h.state = calloc((size_t)np * (size_t)nsv + 1, sizeof(double));
    h.sse = calloc(3 * (size_t)np, sizeof(double));
    int rc = -1;
    if (!in1 || !h.pts || !h.state || !h.sse ||
        (cfg->entry == PF_SENTRY_VUGENS && !vblock_alloc(&b, cfg->nblock, nsv))) {
        snprintf(err, errlen, "section host: out of memory for %d points", np);
        goto done;
    }
    if (cfg->entry == PF_SENTRY_UGENS && !(h.args = ugens_args(nsv, h.g))) {
        snprintf(err, errlen, "section host: out of memory for the arguments of ugens_");
        goto done;
    }
    h.spd = h.sse + np, h.tvs = h.sse + 2 * np;
    if (!inputs_at(cfg, 0.0, in1, err, errlen))
        goto done;
    for (int k = 0; k < np; k++) {
        h.pts[k].in = in1[k];
        h.pts[k].f33 = 1.0 / det2(in1[k].F);
        h.pts[k].state = h.state + (size_t)k * nsv;
        h.tvs[k] = 1.0;
    }
    if (cfg->entry == PF_SENTRY_VUGENS &&
        !vugens_increment(&h, &b, 0, 0.0, 0.0, NULL, err, errlen))
        goto done;
    if (out && (rc = out(ctx, 0, 0.0, np, h.pts)) != 0)
        goto done;
    rc = -1;
    double t0 = 0.0;
    for (int n = 1; n <= cfg->nincrements; n++) {
        double t1 = pf_step_time(cfg->step_time, cfg->nincrements, n);
        if (!inputs_at(cfg, t1, in1, err, errlen))
            goto done;
        if (cfg->entry == PF_SENTRY_VUGENS) {
            if (!vugens_increment(&h, &b, n, t1, t1 - t0, in1, err, errlen))
                goto done;
        } else {
            for (int k = 0; k < np; k++) {
                int zero = n == 1 || cfg->zero_increments || cfg->revise;
                double dt = t1 - t0;
                if ((zero && !ugens_call(&h, k, n, t0, dt, &in1[k], UG_ZERO, err, errlen)) ||
                    !revised(&h, k, n, t0, t1, &in1[k], err, errlen) ||
                    !ugens_call(&h, k, n, t0, dt, &in1[k], UG_COMMIT, err, errlen))
                    goto done;
            }
        }
        if (out && (rc = out(ctx, n, t1, np, h.pts)) != 0)
            goto done;
        rc = -1;
        t0 = t1;
    }
    rc = 0;
done:
    free(h.args);
    free(b.all);
    free(b.jelem);
    free(in1);
    free(h.pts);
    free(h.state);
    free(h.sse);
    return rc;
}
