/* vumat_: the Abaqus/Explicit entry.  Unpacks the (nblock, ncomp) blocks,
 * dispatches on the material-name prefix and calls the kernel point by
 * point, or, for a law with a chunk kernel (laws/membrane/xlaw.h), eight
 * points at a time over the whole chunks of a plane-stress block.
 * Each point is computed from its own inputs only, in the same operation order
 * whatever nblock is and whichever path takes it, so results are
 * bit-identical for any block split. */
#include <plyform/abaqus.h>

#include "core/finite.h"
#include "core/msg.h"
#include "core/report.h"
#include "core/tensor.h"
#include "vumat/layout.h"
#include "laws/membrane/xchunk.h"
#include "laws/membrane/xlaw.h"

#include <assert.h>
#include <float.h>
#include <math.h>

#define PF_VUMAT_MAX_PROPS 256

static const pf_xlaw *find_law(const char *name, size_t len)
{
    for (int i = 0; pf_xlaws[i]; i++)
        if (pf_fortran_prefix(name, len, pf_xlaws[i]->prefix))
            return pf_xlaws[i];
    return NULL;
}

static const char *xlaw_prefix(int i)
{
    return pf_xlaws[i] ? pf_xlaws[i]->prefix : NULL;
}

/* Reports a fatal error: "<material>: <what> [: prop i (name) = v] at block point k". */
static void report(const char *cmname, size_t len, const pf_xlaw *law, pf_status st,
                   int point)
{
    pf_failure f;
    pf_failure_begin(&f, "VUMAT", "material", cmname, len, st.what);
    if (st.code == PF_ERR_UNKNOWN_NAME)
        pf_failure_prefixes(&f, xlaw_prefix);
    pf_failure_blame(&f, st, law ? law->props : NULL, law ? law->nprops : 0);
    if (point > 0)
        pf_failure_int(&f, " at block point %I", point);
    pf_failure_send(&f, PF_SOLVER_EXPLICIT);
}

static pf_status check_block(const pf_xlaw *law, int ndir, int nshr, const pf_real *props,
                             int nprops, int nstatev, double *pd)
{
    if (!pf_xlayout_ok(ndir, nshr))
        return pf_status_make(PF_ERR_LAYOUT, 0, 0.0,
                              "needs ndir=3 with nshr=3 (3D) or nshr=1 (plane stress)");
    if (nprops > PF_VUMAT_MAX_PROPS)
        return pf_status_make(PF_ERR_PROP, 0, nprops, "more than 256 props");
    for (int i = 0; i < nprops; i++)
        pd[i] = (double)props[i];
    return pf_xlaw_check(law, pd, nprops, nstatev);
}

static inline void unpack_full(const pf_real *a, int nb, int k, int nshr, int nonsym,
                               double M[9])
{
    for (int i = 0; i < 9; i++)
        M[i] = 0.0;
    if (nonsym) {
        const int (*ij)[2] = pf_xdef_ij(nshr);
        for (int j = 0; j < 3 + 2 * nshr; j++)
            M[PF_IDX(ij[j][0], ij[j][1])] = (double)a[k + j * nb];
        if (nshr == 1)
            M[8] = (double)a[k + 2 * nb];
        return;
    }
    for (int j = 0; j < 3 + nshr; j++) {
        double v = (double)a[k + j * nb];
        M[PF_IDX(pf_xsym_ij[j][0], pf_xsym_ij[j][1])] = v;
        M[PF_IDX(pf_xsym_ij[j][1], pf_xsym_ij[j][0])] = v;
    }
}

/* U and F of point k; inline with a constant nshr, the copies unroll. */
static inline void unpack_kinematics(const pf_real *U0, const pf_real *U1, const pf_real *F0,
                                     const pf_real *F1, int nb, int k, int nshr, pf_xpoint *p)
{
    unpack_full(U0, nb, k, nshr, 0, p->U_old);
    unpack_full(U1, nb, k, nshr, 0, p->U_new);
    unpack_full(F0, nb, k, nshr, 1, p->F_old);
    unpack_full(F1, nb, k, nshr, 1, p->F_new);
}

/* 1 when every entry of the block's variables (column-major: the n nb
 * entries of each at a[0 .. n nb)) is finite, by their sum: a NaN or an
 * infinity makes it NaN or infinite, and so, rarely, may finite entries
 * (an overflow), which only sends the block to the search below.  Sixteen
 * running sums (scalars, which gcc packs in vectors), one addition an
 * entry.  Only when this fails are the points searched one by one for
 * the culprit. */
PF_XCHUNK_CLONES static int block_finite(const pf_finite_var *v, int nvars, int nb)
{
    double z0 = 0, z1 = 0, z2 = 0, z3 = 0, z4 = 0, z5 = 0, z6 = 0, z7 = 0;
    double z8 = 0, z9 = 0, z10 = 0, z11 = 0, z12 = 0, z13 = 0, z14 = 0, z15 = 0;
    for (int m = 0; m < nvars; m++) {
        size_t len = v[m].n > 0 ? (size_t)v[m].n * (size_t)nb : 0, i = 0;
        const pf_real *a = v[m].a;
        for (; i + 16 <= len; i += 16) {
            z0 += (double)a[i], z1 += (double)a[i + 1], z2 += (double)a[i + 2];
            z3 += (double)a[i + 3], z4 += (double)a[i + 4], z5 += (double)a[i + 5];
            z6 += (double)a[i + 6], z7 += (double)a[i + 7], z8 += (double)a[i + 8];
            z9 += (double)a[i + 9], z10 += (double)a[i + 10], z11 += (double)a[i + 11];
            z12 += (double)a[i + 12], z13 += (double)a[i + 13], z14 += (double)a[i + 14];
            z15 += (double)a[i + 15];
        }
        for (; i < len; i++)
            z0 += (double)a[i];
    }
    double t = ((z0 + z1) + (z2 + z3)) + ((z4 + z5) + (z6 + z7)) + ((z8 + z9) + (z10 + z11)) +
               ((z12 + z13) + (z14 + z15));
    return t - t == 0.0;
}

/* The first point below k whose results are not finite (they are checked
 * together after the loop, or before a failure at point k is reported, so
 * that the first failure in point order is the one reported). */
static int first_bad_result(const pf_finite_var *out, int nout, int k, pf_status *st)
{
    for (int i = 0; i < k; i++) {
        *st = pf_finite_check_vars(out, nout, i);
        if (st->code != PF_OK)
            return i;
    }
    return -1;
}

/* A failure at point k (k = nblock: none, only a non-finite result), or
 * the first non-finite result before it, whichever comes first in point
 * order (nout = 0: no results to look at). */
static void report_first(const char *cmname, size_t len, const pf_xlaw *law,
                         const pf_finite_var *out, int nout, int k, pf_status st)
{
    pf_status bad;
    int i = nout > 0 ? first_bad_result(out, nout, k, &bad) : -1;
    if (i >= 0)
        report(cmname, len, law, bad, i + 1);
    else if (st.code != PF_OK)
        report(cmname, len, law, st, k + 1);
}

/* The arrays of a block the chunk path reads and writes. */
typedef struct {
    int nb, nsv;
    const pf_real *stretch0, *stretch1, *stress0, *state0, *eint0, *einel0, *density;
    pf_real *strain, *stress1, *state1, *eint1, *einel1;
} xarrays;

/* A column's eight values at src into a chunk row and back, written out:
 * gcc makes a loop of copies a call to memcpy, eight statements a vector
 * load and store or two. */
static_assert(PF_XCHUNK == 8, "row_in and row_out copy eight lanes");
PF_XCHUNK_INLINE void row_in(double *restrict d, const pf_real *restrict s)
{
    d[0] = (double)s[0], d[1] = (double)s[1], d[2] = (double)s[2], d[3] = (double)s[3];
    d[4] = (double)s[4], d[5] = (double)s[5], d[6] = (double)s[6], d[7] = (double)s[7];
}

PF_XCHUNK_INLINE void row_out(pf_real *restrict d, const double *restrict s)
{
    d[0] = (pf_real)s[0], d[1] = (pf_real)s[1], d[2] = (pf_real)s[2], d[3] = (pf_real)s[3];
    d[4] = (pf_real)s[4], d[5] = (pf_real)s[5], d[6] = (pf_real)s[6], d[7] = (pf_real)s[7];
}

/* Columns 0 .. n-1 of points k0 .. k0+PF_XCHUNK-1 into a chunk's rows. */
PF_XCHUNK_INLINE void load_cols(double (*restrict dst)[PF_XCHUNK], const pf_real *restrict src,
                                int n, int nb, int k0)
{
    for (int j = 0; j < n; j++)
        row_in(dst[j], src + (size_t)j * (size_t)nb + (size_t)k0);
}

PF_XCHUNK_INLINE void store_cols(pf_real *restrict dst, const double (*restrict src)[PF_XCHUNK],
                                 int n, int nb, int k0)
{
    for (int j = 0; j < n; j++)
        row_out(dst + (size_t)j * (size_t)nb + (size_t)k0, src[j]);
}

/* Points k0 .. k0+PF_XCHUNK-1 into a chunk; a density outside [0, inf)
 * flags its point (check_density reports it). */
PF_XCHUNK_INLINE void chunk_load(const xarrays *a, int k0, pf_xchunk *c)
{
    load_cols(c->de, a->strain, 4, a->nb, k0);
    load_cols(c->U0, a->stretch0, 4, a->nb, k0);
    load_cols(c->U1, a->stretch1, 4, a->nb, k0);
    load_cols(c->s_old, a->stress0, 4, a->nb, k0);
    load_cols(c->sv_old, a->state0, a->nsv, a->nb, k0);
    load_cols(c->sv_new, a->state0, a->nsv, a->nb, k0);
    double rho[PF_XCHUNK];   /* a local row: the block's arrays may alias c */
    row_in(rho, a->density + k0);
    for (int i = 0; i < PF_XCHUNK; i++) {
        double b = rho[i] >= 0.0 ? 0.0 : 1.0;
        c->bad[i] = rho[i] <= DBL_MAX ? b : 1.0;   /* selects: a && would be a branch */
    }
}

/* The chunk's answers, with the energies formed as the point path forms
 * them (the zero 23, 31 terms included). */
PF_XCHUNK_INLINE void chunk_store(const xarrays *a, int k0, const pf_xchunk *c)
{
    store_cols(a->stress1, c->s_new, 4, a->nb, k0);
    store_cols(a->strain + 2 * (size_t)a->nb, c->de + 2, 1, a->nb, k0);
    store_cols(a->state1, c->sv_new, a->nsv, a->nb, k0);
    double rho[PF_XCHUNK], ei[PF_XCHUNK], en[PF_XCHUNK];   /* local rows, as in chunk_load */
    row_in(rho, a->density + k0), row_in(ei, a->eint0 + k0), row_in(en, a->einel0 + k0);
    for (int i = 0; i < PF_XCHUNK; i++) {
        double w = 0.0 + 0.5 * (c->s_old[0][i] + c->s_new[0][i]) * c->de[0][i] +
                   0.5 * (c->s_old[1][i] + c->s_new[1][i]) * c->de[1][i] +
                   0.5 * (c->s_old[2][i] + c->s_new[2][i]) * c->de[2][i] +
                   1.0 * (c->s_old[3][i] + c->s_new[3][i]) * c->de[3][i] + 0.0 + 0.0;
        /* rho, or 1 for rho = 0: a select of 1.0 itself would be a branch around w / 1 */
        double r = rho[i] + (rho[i] > 0.0 ? 0.0 : 1.0);
        ei[i] = ei[i] + w / r, en[i] = en[i] + c->e_inelas[i] / r;
    }
    row_out(a->eint1 + k0, ei), row_out(a->einel1 + k0, en);
}

/* The whole chunks of a plane-stress block through the law's chunk kernel:
 * the points done (the rest go through the point path), or 0 when a point
 * needs the point path, which then runs the block from its start and
 * reports it in point order (it reads nothing the chunks wrote: the
 * thickness slot of strainInc is an output in plane stress). */
PF_XCHUNK_CLONES static int run_chunks(const pf_xlaw *law, const pf_xprep *prep, double dt,
                                       const xarrays *a)
{
    pf_xchunk c;
    int k0 = 0;
    for (; k0 + PF_XCHUNK <= a->nb; k0 += PF_XCHUNK) {
        chunk_load(a, k0, &c);
        law->update_chunk(prep, dt, &c);
        double bad = 0.0;
        for (int i = 0; i < PF_XCHUNK; i++)
            bad += c.bad[i];
        if (bad != 0.0)
            return 0;
        chunk_store(a, k0, &c);
    }
    return k0;
}

/* density(k): finite and >= 0 (0: energies per unit volume). */
static pf_status check_density(double rho)
{
    if (isfinite(rho) && rho >= 0.0)
        return pf_status_ok();
    return pf_status_make(PF_ERR_NONFINITE, 0, rho,
                          "density must be finite and >= 0 (0: energies per unit volume)");
}

void vumat_(const int *nblock, const int *ndir, const int *nshr, const int *nstatev,
            const int *nfieldv, const int *nprops, const int *lanneal, const pf_real *stepTime,
            const pf_real *totalTime, const pf_real *dt, const char *cmname,
            const pf_real *coordMp, const pf_real *charLength, const pf_real *props,
            const pf_real *density, pf_real *strainInc, const pf_real *relSpinInc,
            const pf_real *tempOld, const pf_real *stretchOld, const pf_real *defgradOld,
            const pf_real *fieldOld, const pf_real *stressOld, const pf_real *stateOld,
            const pf_real *enerInternOld, const pf_real *enerInelasOld, const pf_real *tempNew,
            const pf_real *stretchNew, const pf_real *defgradNew, const pf_real *fieldNew,
            pf_real *stressNew, pf_real *stateNew, pf_real *enerInternNew,
            pf_real *enerInelasNew, pf_strlen cmname_len)
{
    (void)nfieldv, (void)coordMp, (void)fieldOld, (void)fieldNew;
    size_t len = pf_fortran_len(cmname_len);
    const pf_xlaw *law = find_law(cmname, len);
    if (!law) {
        report(cmname, len, NULL,
               pf_status_make(PF_ERR_UNKNOWN_NAME, 0, 0.0, "unknown material"), 0);
        return;
    }
    double pd[PF_VUMAT_MAX_PROPS];
    pf_status st = check_block(law, *ndir, *nshr, props, *nprops, *nstatev, pd);
    if (st.code != PF_OK) {
        report(cmname, len, law, st, 0);
        return;
    }
    const int nb = *nblock, ns = *nshr, nc = 3 + ns, nsv = *nstatev;
    if (!(*stepTime == 0 && *totalTime == 0))   /* the packaging call reads no dt */
        st = pf_finite_dt(*dt, "time increment dt must be finite and >= 0");
    if (st.code != PF_OK) {
        report(cmname, len, law, st, 0);
        return;
    }
    const size_t b = (size_t)nb;
    const pf_finite_var in[] = {
        {strainInc, nc, 1, b, "non-finite input strainInc"},
        {stressOld, nc, 1, b, "non-finite input stressOld"},
        {stateOld, nsv, 1, b, "non-finite input stateOld"},
        {enerInternOld, 1, 1, b, "non-finite input enerInternOld"},
        {enerInelasOld, 1, 1, b, "non-finite input enerInelasOld"},
        {tempOld, 1, 1, b, "non-finite input tempOld"},
        {tempNew, 1, 1, b, "non-finite input tempNew"},
        {relSpinInc, ns, 1, b, "non-finite input relSpinInc"},
        {stretchOld, nc, 1, b, "non-finite input stretchOld"},
        {stretchNew, nc, 1, b, "non-finite input stretchNew"},
        {defgradOld, 3 + 2 * ns, 1, b, "non-finite input defgradOld"},
        {defgradNew, 3 + 2 * ns, 1, b, "non-finite input defgradNew"},
    };
    const pf_finite_var out[] = {
        {stressNew, nc, 1, b, "non-finite result stressNew"},
        {strainInc, nc, 1, b, "non-finite result strainInc"},
        {stateNew, nsv, 1, b, "non-finite result stateNew"},
        {enerInternNew, 1, 1, b, "non-finite result enerInternNew"},
        {enerInelasNew, 1, 1, b, "non-finite result enerInelasNew"},
    };
    const int nin = (int)(sizeof in / sizeof *in), nout = (int)(sizeof out / sizeof *out);
    const int inputs_finite = block_finite(in, nin, nb);
    pf_xprep prep;
    prep.chunk = 0;
    if (law->prepare)
        law->prepare(pd, *nprops, &prep);
    const int packaging = *stepTime == 0 && *totalTime == 0;
    if (law->update_chunk && nb >= PF_XCHUNK && ns == 1 && *lanneal != 1 && !packaging &&
        *dt > 0 && inputs_finite)
        law->prepare_chunk(pd, *nprops, &prep);
    const xarrays arr = {nb, nsv, stretchOld, stretchNew, stressOld, stateOld, enerInternOld,
                         enerInelasOld, density, strainInc, stressNew, stateNew, enerInternNew,
                         enerInelasNew};
    int k = prep.chunk ? run_chunks(law, &prep, *dt, &arr) : 0;
    /* Zeroed once, and only for the point path (its 1.7 kB cost as much as a
     * law): per point, every field a kernel reads is set below and every one
     * it writes reset. */
    pf_xpoint p;
    if (k < nb) {
        p = (pf_xpoint){0};
        p.prep = law->prepare ? &prep : NULL;
    }
    for (; k < nb; k++) {
        st = inputs_finite ? pf_status_ok() : pf_finite_check_vars(in, nin, k);
        if (st.code == PF_OK)
            st = check_density((double)density[k]);
        if (st.code != PF_OK) {
            report_first(cmname, len, law, out, *lanneal == 1 ? 0 : nout, k, st);
            return;
        }
        if (*lanneal == 1) {
            for (int j = 0; j < nc; j++)
                stressNew[k + j * nb] = stressOld[k + j * nb];
            for (int j = 0; j < nsv; j++)
                stateNew[k + j * nb] = 0;
            enerInternNew[k] = enerInternOld[k];
            enerInelasNew[k] = enerInelasOld[k];
            continue;
        }
        for (int j = 0; j < 6; j++)
            p.de[j] = p.s_old[j] = p.s_new[j] = 0.0;
        p.e_inelas_inc = 0.0;
        p.plane_stress = (ns == 1);
        p.packaging = (*stepTime == 0 && *totalTime == 0);
        p.dt = *dt, p.step_time = *stepTime, p.total_time = *totalTime;
        p.temp = 0.5 * ((double)tempOld[k] + (double)tempNew[k]);
        p.density = density[k], p.char_length = charLength[k];
        for (int j = 0; j < nc; j++) {
            p.de[j] = strainInc[k + j * nb];
            p.s_old[j] = stressOld[k + j * nb];
        }
        for (int j = 0; j < ns; j++)
            p.spin[ns == 1 ? 2 : j] = relSpinInc[k + j * nb];
        if (ns == 1)
            unpack_kinematics(stretchOld, stretchNew, defgradOld, defgradNew, nb, k, 1, &p);
        else
            unpack_kinematics(stretchOld, stretchNew, defgradOld, defgradNew, nb, k, 3, &p);
        p.nstatev = nsv;
        p.nprops = *nprops;
        for (int j = 0; j < nsv; j++)
            p.state_old[j] = p.state_new[j] = stateOld[k + j * nb];
        st = law->update(pd, &p);
        if (st.code != PF_OK) {
            report_first(cmname, len, law, out, nout, k, st);
            return;
        }
        double w = 0.0;
        for (int j = 0; j < 6; j++)
            w += (j < 3 ? 0.5 : 1.0) * (p.s_old[j] + p.s_new[j]) * p.de[j];
        double rho = p.density > 0.0 ? p.density : 1.0;
        for (int j = 0; j < nc; j++)
            stressNew[k + j * nb] = (pf_real)p.s_new[j];
        if (p.plane_stress)
            strainInc[k + 2 * nb] = (pf_real)p.de[2];
        for (int j = 0; j < nsv; j++)
            stateNew[k + j * nb] = (pf_real)p.state_new[j];
        enerInternNew[k] = (pf_real)(enerInternOld[k] + w / rho);
        enerInelasNew[k] = (pf_real)(enerInelasOld[k] + p.e_inelas_inc / rho);
    }
    if (*lanneal != 1 && !block_finite(out, nout, nb))
        report_first(cmname, len, law, out, nout, nb, st);
}
