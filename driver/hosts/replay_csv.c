/* plyform replay --csv: a record's history in the columns of the host that
 * runs its entry here (driver/hosts/replay.h), so a call recorded inside a
 * solver can be plotted beside a host run.  What a host prescribes as a
 * total (the section host's strains and curvatures) is the sum of the
 * recorded increments of that point; what it accumulates (the contact
 * host's SFD) is summed the same way. */
#include "driver/hosts/replay.h"

#include "core/tensor.h"
#include "vumat/layout.h"
#include "vugens/layout.h"
#include "driver/hosts/contact_host.h"
#include "driver/hosts/explicit_host.h"
#include "driver/hosts/section_host.h"
#include "driver/hosts/xblock.h"
#include "driver/io/csvrun.h"
#include "driver/io/record_read.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Running sums of a point (element, integration point) over its calls. */
typedef struct {
    int el, pt;
    double v[6];
} point_sums;

typedef struct {
    const char *record;
    pf_record r;
    pf_record_call c;
    int first;           /* c holds the first call, not yet written */
    int nstatev, ncols;
    point_sums *sums;    /* sorted by (el, pt) */
    int nsums, cap;
    char *err;           /* where a row's failure is said */
    size_t errlen;
} csv_job;

static const char *const u_cols[] = {
    "time", "element", "point", "F11", "F12", "F13", "F21", "F22", "F23", "F31", "F32", "F33",
    "E11", "E22", "E33", "E12", "E13", "E23", "S11", "S22", "S33", "S12", "S13", "S23",
    "SSE", "DT"};
#define N_U ((int)(sizeof u_cols / sizeof u_cols[0]))

/* Output order 11, 22, 33, 12, 13, 23 from the internal 11, 22, 33, 12, 23, 31. */
static const int out_order[6] = {0, 1, 2, 3, 5, 4};

/* The sums of point (el, pt), zero the first time; NULL out of memory. */
static double *sums_of(csv_job *j, int el, int pt)
{
    int lo = 0, hi = j->nsums;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        const point_sums *m = &j->sums[mid];
        if (m->el < el || (m->el == el && m->pt < pt))
            lo = mid + 1;
        else
            hi = mid;
    }
    if (lo < j->nsums && j->sums[lo].el == el && j->sums[lo].pt == pt)
        return j->sums[lo].v;
    if (j->nsums == j->cap) {
        int cap = j->cap ? 2 * j->cap : 64;
        point_sums *s = realloc(j->sums, (size_t)cap * sizeof *s);
        if (!s) {
            snprintf(j->err, j->errlen, "replay %s: out of memory for the sums of %d points "
                     "(%zu bytes)", j->record, cap, (size_t)cap * sizeof *s);
            return NULL;
        }
        j->sums = s, j->cap = cap;
    }
    memmove(&j->sums[lo + 1], &j->sums[lo], (size_t)(j->nsums - lo) * sizeof *j->sums);
    j->sums[lo] = (point_sums){el, pt, {0}};
    j->nsums++;
    return j->sums[lo].v;
}

static int csv_header(void *ctx, pf_csv *csv, char *err, size_t errlen)
{
    csv_job *j = ctx;
    if (pf_record_open(j->record, &j->r, err, errlen))
        return -1;
    int got = pf_record_next(&j->r, &j->c, err, errlen);
    if (got <= 0) {
        if (got == 0)
            snprintf(err, errlen, "%s: no call recorded", j->record);
        return -1;
    }
    j->first = 1;
    j->nstatev = (int)j->c.sizes.nstatev;
    const char *const *cols = pf_xhost_columns;
    int n = PF_XHOST_NCOLUMNS, with_point = 1;
    switch (j->r.entry->id) {
    case PF_REC_UMAT: cols = u_cols, n = N_U, with_point = 0; break;
    case PF_REC_VUGENS: cols = pf_shost_columns, n = PF_SHOST_NCOLUMNS; break;
    case PF_REC_VUINTERACTION: cols = pf_chost_columns, n = PF_CHOST_NCOLUMNS; break;
    default: break;
    }
    j->ncols = n + with_point + j->nstatev;
    return pf_csv_header_sdv(csv, cols, n, with_point, j->nstatev, "replay", err, errlen);
}

/* A row; non-finite cells as text. */
static int csv_put(const csv_job *j, pf_csv *csv, int n, const double *v)
{
    int any = 0;
    for (int i = 0; i < n; i++)
        any |= !isfinite(v[i]);
    if (!any)
        return pf_csv_row(csv, n, v);
    const char **text = calloc((size_t)n, sizeof *text);
    if (!text) {
        snprintf(j->err, j->errlen, "replay %s: out of memory for a row of %d cells (%zu bytes)",
                 j->record, n, (size_t)n * sizeof *text);
        return -1;
    }
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i]))
            text[i] = isnan(v[i]) ? "nan" : v[i] > 0 ? "inf" : "-inf";
    int rc = pf_csv_row_mixed(csv, n, text, v);
    free(text);
    return rc;
}

/* Column-major block array a, component j (0-based) of row r. */
static double at(const pf_record_call *c, int a, int j, int r, int after)
{
    return pf_record_real(after ? c->after[a] : c->before[a], r + (long)j * c->nrows);
}

/* Row r of a vumat_ call as the explicit host's output (cli/run_point.c). */
static int x_row(const csv_job *j, pf_csv *csv, int r, double *v)
{
    const pf_record_call *c = &j->c;
    int nshr = (int)c->sizes.nshr, nds = 3 + nshr, n = 0;
    double F[9] = {0}, U[9] = {0}, R[9], Ur[9], s[9] = {0}, S[9], lnU[9], lnV[9], gn[6] = {0};
    const int (*ij)[2] = pf_xdef_ij(nshr);
    for (int k = 0; k < 3 + 2 * nshr; k++)
        F[PF_IDX(ij[k][0], ij[k][1])] = at(c, 27, k, r, 0);      /* defgradNew */
    for (int k = 0; k < nds; k++) {
        int p = pf_xsym_ij[k][0], q = pf_xsym_ij[k][1];
        U[PF_IDX(p, q)] = U[PF_IDX(q, p)] = at(c, 26, k, r, 0);   /* stretchNew */
        s[PF_IDX(p, q)] = s[PF_IDX(q, p)] = gn[k] = at(c, 29, k, r, 1);   /* stressNew */
    }
    if (pf_xblock_polar(F, R, Ur).code != PF_OK)   /* the host's R, to the bit */
        pf_mat3_identity(R);
    pf_mat3_rotate(R, s, S);
    pf_mat3_sym_log(U, lnU);
    pf_mat3_rotate(R, lnU, lnV);
    v[n++] = pf_record_real(c->before[8], 0);   /* totalTime */
    v[n++] = pf_record_row(c, r);
    for (int k = 0; k < 9; k++)
        v[n++] = F[k];
    for (int k = 0; k < 6; k++) {
        int p = pf_xsym_ij[out_order[k]][0], q = pf_xsym_ij[out_order[k]][1];
        v[n++] = (k < 3 ? 1.0 : 2.0) * lnV[PF_IDX(p, q)];
    }
    for (int k = 0; k < 6; k++)
        v[n++] = S[PF_IDX(pf_xsym_ij[out_order[k]][0], pf_xsym_ij[out_order[k]][1])];
    for (int k = 0; k < 6; k++)
        v[n++] = gn[out_order[k]];
    v[n++] = at(c, 31, 0, r, 1);
    v[n++] = at(c, 32, 0, r, 1);
    for (int k = 0; k < j->nstatev; k++)
        v[n++] = at(c, 30, k, r, 1);
    return csv_put(j, csv, n, v);
}

/* A umat_ call: tensors 11, 22, 33, 12, 13, 23 as Abaqus/Standard stores them. */
static int u_row(const csv_job *j, pf_csv *csv, double *v)
{
    const pf_record_call *c = &j->c;
    int ndi = (int)c->sizes.ndir, nshr = (int)c->sizes.nshr, n = 0;
    double e6[6] = {0}, s6[6] = {0};
    for (int k = 0; k < ndi + nshr && k < 6; k++) {
        int o = k < ndi ? k : 3 + (k - ndi);
        e6[o] = pf_record_real(c->before[10], k) + pf_record_real(c->before[11], k);
        s6[o] = pf_record_real(c->after[0], k);
    }
    v[n++] = pf_record_real(c->before[12], 1) + pf_record_real(c->before[13], 0);
    v[n++] = pf_record_int(c->before[31], 0);
    v[n++] = pf_record_int(c->before[32], 0);
    for (int k = 0; k < 9; k++)   /* dfgrd1 (3, 3) column-major: row by row out */
        v[n++] = pf_record_real(c->before[30], (k % 3) * 3 + k / 3);
    for (int k = 0; k < 6; k++)
        v[n++] = e6[k];
    for (int k = 0; k < 6; k++)
        v[n++] = s6[k];
    v[n++] = pf_record_real(c->after[3], 0);
    v[n++] = pf_record_real(c->before[13], 0);
    for (int k = 0; k < j->nstatev; k++)
        v[n++] = pf_record_real(c->after[1], k);
    return csv_put(j, csv, n, v);
}

/* Row r of a vugens_ call as the section host's output (cli/run_section.c):
 * SE and SK the sums of the point's strainInc and curvInc (engineering
 * shear and twist), STH thickness exp(strainInc(k, 3) returned). */
static int g_row(csv_job *j, pf_csv *csv, int r, double *v)
{
    const pf_record_call *c = &j->c;
    int el = pf_record_int(c->before[5], r), pt = pf_record_int(c->before[6], 0), n = 0;
    double *sum = sums_of(j, el, pt);
    if (!sum)
        return -1;
    static const int e_slot[3] = {0, 1, 3};   /* e11, e22, e12 of strainInc */
    for (int k = 0; k < 3; k++) {
        sum[k] += at(c, 13, e_slot[k], r, 0);
        sum[3 + k] += at(c, 14, k, r, 0);
    }
    v[n++] = pf_record_real(c->before[9], 0);   /* totalTime */
    v[n++] = el;
    static const int f_slot[4] = {0, 3, 4, 1};   /* F11, F12, F21, F22 of defgradNew */
    for (int k = 0; k < 4; k++)
        v[n++] = at(c, 24, f_slot[k], r, 0);
    v[n++] = at(c, 21, 0, r, 0) * exp(at(c, 13, PF_VUGENS_E33, r, 1));
    for (int k = 0; k < 6; k++)
        v[n++] = (k % 3 == 2 ? 2.0 : 1.0) * sum[k];
    for (int k = 0; k < 3; k++)
        v[n++] = at(c, 30, k, r, 1);
    for (int k = 0; k < 3; k++)
        v[n++] = at(c, 31, k, r, 1);
    v[n++] = at(c, 33, 0, r, 1);
    v[n++] = at(c, 34, 0, r, 1);
    for (int k = 0; k < j->nstatev; k++)
        v[n++] = at(c, 32, k, r, 1);
    return csv_put(j, csv, n, v);
}

/* Row r of a vuinteraction_ call as the contact host's output
 * (cli/run_contact.c): point-major arrays; SFD the sum of the point's sfd,
 * VSLIP |drdisp(2..nDir)| / rData(3); what nDir or nTemp leave out is 0. */
static int i_row(csv_job *j, pf_csv *csv, int r, double *v)
{
    const pf_record_call *c = &j->c;
    int nd = (int)c->sizes.ndir, nt = (int)c->sizes.ntemp, n = 0;
    long nslv = c->sizes.nnodslv, nns = c->sizes.nnodstate;
    int uid = nslv > 0 ? pf_record_int(c->before[22], (long)r * nslv) : r + 1;
    double *sum = sums_of(j, uid, 0);
    if (!sum)
        return -1;
    sum[0] += pf_record_real(c->after[4], r);
    double dt = pf_record_real(c->before[18], 2), ds2 = 0.0, in[3] = {0}, tr[3] = {0};
    for (int k = 0; k < nd && k < 3; k++) {
        double d = pf_record_real(c->before[26], (long)r * nd + k);
        ds2 += k > 0 ? d * d : 0.0;
        in[k] = pf_record_real(c->before[25], (long)r * nd + k);
        tr[k] = pf_record_real(c->after[0], (long)r * nd + k);
    }
    v[n++] = pf_record_real(c->before[18], 1);   /* rData(2): the total time */
    v[n++] = uid;
    for (int k = 0; k < 3; k++)
        v[n++] = in[k];
    v[n++] = nt > 0 ? pf_record_real(c->before[29], (long)r * nt) : 0.0;
    v[n++] = pf_record_real(c->before[28], r);
    for (int k = 0; k < 3; k++)
        v[n++] = tr[k];
    v[n++] = dt > 0.0 ? sqrt(ds2) / dt : 0.0;
    v[n++] = sum[0];
    v[n++] = pf_record_real(c->after[3], r);
    v[n++] = 0.0;   /* SPD: vuinteraction_ returns none */
    for (int k = 0; k < j->nstatev; k++)   /* the first node's state */
        v[n++] = nns > 0 ? pf_record_real(c->after[5], (long)r * j->nstatev * nns + k) : 0.0;
    return csv_put(j, csv, n, v);
}

/* The layouts the hosts' columns are built from: a call of another one
 * (a hostile record, or a solver's element this host has no columns for)
 * is refused, naming it. */
static int layout_ok(const csv_job *j, char *err, size_t errlen)
{
    const pf_rec_sizes *z = &j->c.sizes;
    const char *want = NULL;
    switch (j->r.entry->id) {
    case PF_REC_VUMAT:
        if (z->ndir != 3 || (z->nshr != 1 && z->nshr != 3))
            want = "ndir 3, nshr 1 or 3";
        break;
    case PF_REC_UMAT:
        if (z->ndir < 0 || z->nshr < 0 || z->ndir + z->nshr != z->nds || z->nds > 6 ||
            z->ndir > 3)
            want = "ndi <= 3 and ndi + nshr = ntens <= 6";
        break;
    case PF_REC_VUGENS:
        if (z->ndir != 2 || z->nshr != 1)
            want = "ndir 2, nshr 1 (a 3D shell section)";
        break;
    default:
        if (z->ndir < 1 || z->ndir > 3)
            want = "nDir 1 to 3";
        break;
    }
    if (!want)
        return 0;
    snprintf(err, errlen, "%s: call %llu of %s has ndir %ld, nshr %ld: --csv writes its host's "
             "columns for %s", j->record, (unsigned long long)j->c.number, j->r.entry->symbol,
             z->ndir, z->nshr, want);
    return -1;
}

/* One call's rows; the Explicit entries' packaging call (dt = 0) left out. */
static int csv_call(csv_job *j, pf_csv *csv, double *v)
{
    const pf_record_call *c = &j->c;
    int rc = 0;
    switch (j->r.entry->id) {
    case PF_REC_UMAT: return u_row(j, csv, v);
    case PF_REC_VUMAT:
        for (int r = 0; rc == 0 && pf_record_real(c->before[9], 0) != 0.0 && r < c->nrows; r++)
            rc = x_row(j, csv, r, v);
        return rc;
    case PF_REC_VUGENS:
        for (int r = 0; rc == 0 && pf_record_real(c->before[10], 0) != 0.0 && r < c->nrows;
             r++)
            rc = g_row(j, csv, r, v);
        return rc;
    default:
        for (int r = 0; rc == 0 && r < c->nrows; r++)
            rc = i_row(j, csv, r, v);
        return rc;
    }
}

static int csv_body(void *ctx, pf_csv *csv, char *err, size_t errlen)
{
    csv_job *j = ctx;
    j->err = err, j->errlen = errlen;
    double *v = calloc((size_t)j->ncols + 1, sizeof *v);
    int rc = v ? 0 : -1, got = 1;
    if (!v)
        snprintf(err, errlen, "replay %s: out of memory for a CSV row of %d columns (%zu bytes)",
                 j->record, j->ncols, ((size_t)j->ncols + 1) * sizeof *v);
    for (; rc == 0 && (j->first || (got = pf_record_next(&j->r, &j->c, err, errlen)) == 1);
         j->first = 0) {
        if (j->c.sizes.nstatev != j->nstatev) {
            snprintf(err, errlen, "%s: call %llu has %ld state variables, the first %d",
                     j->record, (unsigned long long)j->c.number, j->c.sizes.nstatev,
                     j->nstatev);
            rc = -1;
        } else if ((rc = layout_ok(j, err, errlen)) == 0) {
            rc = csv_call(j, csv, v);
        }
    }
    if (got < 0)
        rc = -1;
    free(v);
    return rc;
}

int pf_replay_csv(const char *record, const char *out_path, char *err, size_t errlen)
{
    csv_job j = {.record = record};
    int rc = pf_csv_run(out_path, csv_header, csv_body, &j, err, errlen);
    pf_record_close(&j.r);
    free(j.sums);
    return rc;
}
