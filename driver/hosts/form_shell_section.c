#include "driver/hosts/form_shell_section.h"

#include "core/msg.h"
#include "driver/hosts/abqerr.h"
#include "vugens/layout.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The first increment of the probes (s): small against any increment the
 * shells will take, so that C / dt dominates K_e in both probes unless the
 * law's viscous time is below 1e-6 of it, and C comes out to rounding. */
#define PROBE_DT 1e-6

static const double NO_OFF[9] = {0};

size_t pf_form_shbuf_per(int nsv)
{
    return 3 + 4 + 3 + 1 + 1 + 5 + 5 + 9 + 1 + 12 + 2 * (size_t)(nsv > 0 ? nsv : 1) + 4 + 36 + 1;
}

void pf_form_shbuf_carve(double *p, int n, int nsv, pf_form_shbuf *b)
{
    const size_t m = (size_t)n, s = (size_t)(nsv > 0 ? nsv : 1);
#define TAKE(f, k) (b->f = p, p += m * (size_t)(k))
    TAKE(coord, 3), TAKE(strain, 4), TAKE(curv, 3), TAKE(temp, 1), TAKE(field, 1);
    TAKE(def0, 5), TAKE(def1, 5), TAKE(direct, 9), TAKE(thick, 1);
    TAKE(f0, 3), TAKE(f1, 3), TAKE(m0, 3), TAKE(m1, 3), TAKE(s0, s), TAKE(s1, s);
    TAKE(e0, 1), TAKE(e1, 1), TAKE(i0, 1), TAKE(i1, 1), TAKE(ddn, 36), TAKE(tvs, 1);
#undef TAKE
}

void pf_form_shbuf_blank(const pf_form_shbuf *b, int n)
{
    const size_t m = (size_t)n;
    memset(b->temp, 0, m * sizeof(double));
    memset(b->field, 0, m * sizeof(double));
    memset(b->direct, 0, 9 * m * sizeof(double));
    for (size_t i = 0; i < m; i++)
        b->direct[i] = b->direct[i + 4 * m] = b->direct[i + 8 * m] = b->tvs[i] = 1.0;
    memset(b->ddn, 0, 36 * m * sizeof(double));
}

void pf_form_shell_stage(const pf_form_shell *sh, const pf_form_shbuf *b, int n, int i, int e,
                         const double *c, const double de[4], const double dk[3],
                         const double Fn[4])
{
    const pf_form_shsec *sec = &sh->def->secs[sh->def->sec[e]];
    const int nsv = sh->nsv;
    for (int j = 0; j < 3; j++)
        b->coord[i + j * n] = c[j], b->curv[i + j * n] = dk[j];
    for (int j = 0; j < 4; j++)
        b->strain[i + j * n] = de[j];
    pf_vugens_pack_defgrad(b->def0, n, i, sh->F + 4 * e, sh->f33[e]);
    pf_vugens_pack_defgrad(b->def1, n, i, Fn, sh->f33[e]);
    b->thick[i] = sec->thickness * sh->f33[e];
    for (int j = 0; j < 3; j++) {
        b->f0[i + j * n] = b->f1[i + j * n] = sh->N[3 * e + j];
        b->m0[i + j * n] = b->m1[i + j * n] = sh->M[3 * e + j];
    }
    for (int j = 0; j < nsv; j++)
        b->s0[i + j * n] = b->s1[i + j * n] = sh->sv[(size_t)e * nsv + j];
    b->e0[i] = b->e1[i] = sh->eint[e];
    b->i0[i] = b->i1[i] = sh->einel[e];
}

double pf_form_shbuf_bound(const pf_form_shbuf *b, int n, int i, int r0, const double off[9])
{
    const double *o = off ? off : NO_OFF;
    double best = 0.0;
    for (int r = 0; r < 3; r++) {
        double s = 0.0;
        for (int c = 0; c < 3; c++)
            s += fabs(b->ddn[i + n * (r0 + r + 6 * (r0 + c))] - o[3 * r + c]);
        best = s > best ? s : best;     /* fmax's answer (s >= +0 or NaN), not its call */
    }
    return best;
}

static int finite_n(const double *a, int k, int n, int i)
{
    for (int j = 0; j < k; j++)
        if (!isfinite(a[i + j * n]))
            return 0;
    return 1;
}

/* The section's bending stiffness the host builds on (the stable increment,
 * the rotary inertia, the hourglass and drilling stiffness, the default
 * transverse shear): dM11/dk11 and dM22/dk22 of every slot's ddndde, both
 * > 0.  A law whose tangent vanished (or softened past zero) would leave
 * the increment bounded by the hourglass alone, and the run would blow up
 * without naming the section. */
static int check_bending(const pf_form_shsec *sec, const pf_form_shbuf *b, int n,
                         const int *jelem, const char *what, char *err, size_t errlen)
{
    for (int i = 0; i < n; i++) {
        double d11 = b->ddn[i + n * (3 + 6 * 3)], d22 = b->ddn[i + n * (4 + 6 * 4)];
        if (!(d11 > 0.0 && d22 > 0.0)) {
            snprintf(err, errlen, "section %s (%s): vugens_ %s, element %d: ddndde gives the "
                     "bending stiffness dM11/dk11 = %g, dM22/dk22 = %g: the shell needs both "
                     "> 0 (its stable increment, rotary inertia, hourglass and default "
                     "transverse shear are built on them)", sec->name, sec->where, what,
                     jelem[i], d11, d22);
            return -1;
        }
    }
    return 0;
}

/* Whether all k n entries of a are finite (a column-major block's k
 * columns at once, in memory order). */
static int finite_all(const double *a, int k, int n)
{
    const size_t m = (size_t)k * (size_t)n;
    int ok = 1;
    for (size_t j = 0; j < m; j++)
        ok &= isfinite(a[j]) != 0;
    return ok;
}

/* A non-finite answer or a thickness strain increment >= 2 (the thickness
 * stretch exp(de33) would run away) in any slot.  The whole arrays are
 * scanned in memory order first; only a call with a bad answer is searched
 * slot by slot, for the first element holding one. */
static int check_answers(const pf_form_shsec *sec, const pf_form_shbuf *b, int n,
                         const int *jelem, const char *what, char *err, size_t errlen)
{
    int ok = finite_all(b->f1, 3, n) & finite_all(b->m1, 3, n) & finite_all(b->ddn, 36, n);
    for (int i = 0; i < n; i++)
        ok &= fabs(b->strain[i + PF_VUGENS_E33 * n]) < 2.0;
    if (ok)
        return 0;
    for (int i = 0; i < n; i++)
        if (!finite_n(b->f1, 3, n, i) || !finite_n(b->m1, 3, n, i) ||
            !finite_n(b->ddn, 36, n, i) || !(fabs(b->strain[i + PF_VUGENS_E33 * n]) < 2.0)) {
            snprintf(err, errlen, "section %s (%s): vugens_ %s, element %d: a non-finite "
                     "forceNew, momentNew or ddndde, or a thickness strain increment >= 2",
                     sec->name, sec->where, what, jelem[i]);
            return -1;
        }
    return 0;
}

int pf_form_shell_call(const pf_form_shell *sh, const pf_form_shsec *sec, const pf_form_shbuf *b,
                       int n, const int *jelem, long inc, double t, double dt, char *err,
                       size_t errlen)
{
    int ndir = 2, nshr = 1, nsv = sh->nsv, nfv = 0, kpt = 1, kinc = (int)inc;
    int np = sec->nprops;
    double zero[1] = {0.0};
    char name[80];
    pf_fortran_name(name, sizeof name, sec->name);
    pf_abqerr_reset();
    sec->vugens(&n, &ndir, &nshr, &nsv, &nfv, jelem, &kpt, &kinc, &t, &t, &dt, name, b->coord,
                b->strain, b->curv, b->temp, b->field, b->def0, b->direct, &np,
                np > 0 ? sec->props : zero, b->thick, b->temp, b->field, b->def1, b->f0, b->m0,
                b->s0, b->e0, b->i0, b->f1, b->m1, b->s1, b->e1, b->i1, b->ddn, b->tvs, 80);
    const char *what = inc > 0 ? "call" : dt > 0.0 ? "probe call (t = 0, dt > 0)"
                                                    : "packaging call (t = 0)";
    if (pf_abqerr_failed()) {
        snprintf(err, errlen, "section %s (%s): vugens_ %s, elements %d..: %s", sec->name,
                 sec->where, what, jelem[0], pf_abqerr_message());
        return -1;
    }
    if (check_answers(sec, b, n, jelem, what, err, errlen))
        return -1;
    return check_bending(sec, b, n, jelem, what, err, errlen);
}

/* ---- the open's calls ---- */

/* One call of section sec on element e's slot of b at F = I, zero forces
 * and the state the element has (the open's: zero), with fictitious
 * increments over dt (0: the packaging call).  Its outputs stay in b, a
 * scratch buffer: nothing the host keeps changes. */
static int probe(const pf_form_shell *sh, const pf_form_shsec *sec, int e,
                 const pf_form_shbuf *b, double dt, char *err, size_t errlen)
{
    static const double de[4] = {1e-6, -3e-7, 0.0, 2e-7}, dk[3] = {1e-6, -5e-7, 3e-7};
    static const double I2[4] = {1.0, 0.0, 0.0, 1.0};
    double c[3] = {0.0, 0.0, 0.0};
    pf_form_shbuf_blank(b, 1);
    pf_form_shell_stage(sh, b, 1, 0, e, c, de, dk, I2);
    for (int j = 0; j < 3; j++)
        b->f0[j] = b->f1[j] = b->m0[j] = b->m1[j] = 0.0;
    int id = sh->def->id[e];
    return pf_form_shell_call(sh, sec, b, 1, &id, 0, 0.0, dt, err, errlen);
}

/* The bending block of the one-slot call's ddndde, row-major. */
static void bending_block(const pf_form_shbuf *b, double K[9])
{
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            K[3 * r + c] = b->ddn[3 + r + 6 * (3 + c)];
}

/* The viscous part C of section sec's bending tangent: ddndde = K_e + C /
 * dt at two increments, C = 2 h (K(h) - K(2 h)), exactly 0 for a tangent
 * that does not depend on dt (the elastic and Maxwell laws' bound). */
static int probe_viscous(const pf_form_shell *sh, pf_form_shsec *sec, int e,
                         const pf_form_shbuf *b, char *err, size_t errlen)
{
    double k1[9], k2[9];
    if (probe(sh, sec, e, b, PROBE_DT, err, errlen))
        return -1;
    bending_block(b, k1);
    if (probe(sh, sec, e, b, 2.0 * PROBE_DT, err, errlen))
        return -1;
    bending_block(b, k2);
    for (int j = 0; j < 9; j++)
        sec->visc[j] = 2.0 * PROBE_DT * (k1[j] - k2[j]);
    const double W[3] = {1.0, 1.0, 2.0};    /* the tensor twist's weight */
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            sec->wvisc[3 * r + c] = W[r] * sec->visc[3 * r + c] + W[c] * sec->visc[3 * c + r];
    return 0;
}

int pf_form_shell_package(pf_form_shell *sh, int s, char *err, size_t errlen)
{
    pf_form_shsec *sec = &sh->def->secs[s];
    int e = 0;
    while (e < sh->nel && sh->def->sec[e] != s)
        e++;
    if (e == sh->nel)
        return 0;
    pf_form_shbuf b;
    pf_form_shbuf_carve(sh->blk, 1, sh->nsv, &b);
    if (probe(sh, sec, e, &b, 0.0, err, errlen))
        return -1;
    sec->bend = b.ddn[3 + 6 * 3], sec->memb = fmax(0.0, b.ddn[0]);
    sec->mrow = pf_form_shbuf_bound(&b, 1, 0, 0, NULL);
    if (sec->kts[0] == 0.0 && sec->kts[1] == 0.0 && sec->kts[2] == 0.0) {
        double t = sec->thickness;
        sec->kts[0] = sec->kts[1] = 5.0 * sec->bend / (t * t);
    }
    for (int k = 0; k < sh->nel; k++)
        if (sh->def->sec[k] == s) {
            sh->tan[2 * k] = pf_form_shbuf_bound(&b, 1, 0, 3, NULL);
            sh->tan[2 * k + 1] = pf_form_shbuf_bound(&b, 1, 0, 0, NULL);
        }
    return probe_viscous(sh, sec, e, &b, err, errlen);
}

int pf_form_shsec_viscous(const pf_form_shsec *sec)
{
    for (int j = 0; j < 9; j++)
        if (sec->visc[j] != 0.0)
            return 1;
    return 0;
}
