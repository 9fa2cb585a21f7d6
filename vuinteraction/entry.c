#include "vuinteraction/entry.h"

#include "core/finite.h"
#include "core/msg.h"
#include "core/report.h"

#include <math.h>

#define PF_ICALL_MAX_PROPS 256

/* "plyform <ENTRY>, interaction <NAME>: <what>[: prop i (NAME) = v] [at contact point k]" */
void pf_icall_fail(const pf_icall *c, pf_status st, int point)
{
    pf_failure f;
    pf_failure_begin(&f, c->entry, "interaction", c->name, c->len, st.what);
    if (st.code == PF_ERR_UNKNOWN_NAME)
        pf_failure_text(&f, "; known prefixes: " PF_FRIC_PREFIX);
    pf_failure_blame(&f, st, pf_fric_props, PF_FRIC_NPROPS);
    if (point > 0)
        pf_failure_int(&f, " at contact point %I", point);
    pf_failure_send(&f, PF_SOLVER_EXPLICIT);
}

static pf_status check_block(const pf_real *props, int nprops, int nstates, int ndir,
                             int ntan, int ntemp, pf_fric_params *m)
{
    if (ndir != 2 && ndir != 3)
        return pf_status_make(PF_ERR_LAYOUT, 3, ndir, "nDir must be 2 or 3");
    if (ntan < 1 || ntan > ndir - 1)
        return pf_status_make(PF_ERR_LAYOUT, ndir - 1, ntan,
                              "number of tangential directions must be 1 .. nDir-1");
    if (nprops < 0 || nprops > PF_ICALL_MAX_PROPS)
        return pf_status_make(PF_ERR_NPROPS, PF_ICALL_MAX_PROPS, nprops,
                              "props count out of range 0 .. 256");
    double pd[PF_ICALL_MAX_PROPS];
    for (int i = 0; i < nprops; i++)
        pd[i] = (double)props[i];
    pf_status st = pf_fric_params_set(pd, nprops, m);
    if (st.code != PF_OK)
        return st;
    if (nstates < PF_FRIC_NSTATEV)
        return pf_status_make(PF_ERR_NSTATEV, PF_FRIC_NSTATEV, nstates,
                              "too few state variables (DEPVAR)");
    if (m->thermal && ntemp < 1)
        return pf_status_make(PF_ERR_LAYOUT, 1, ntemp,
                              "temperature-dependent props (QMU, QETA or QTAU0 non-zero) "
                              "but no temperature is passed (nTemp)");
    return pf_status_ok();
}

int pf_icall_begin(const pf_icall *c, const pf_real *props, int nprops, int nstates, int ndir,
                   int ntan, int ntemp, pf_fric_params *m)
{
    if (!pf_fortran_prefix(c->name, c->len, PF_FRIC_PREFIX)) {
        pf_icall_fail(c, pf_status_make(PF_ERR_UNKNOWN_NAME, 0, 0.0, "unknown interaction"),
                      0);
        return 0;
    }
    pf_status st = check_block(props, nprops, nstates, ndir, ntan, ntemp, m);
    if (st.code != PF_OK) {
        pf_icall_fail(c, st, 0);
        return 0;
    }
    return 1;
}

void pf_icall_load(const pf_real *sv, const pf_ibasis *b, pf_fric_point *pt)
{
    double tg[3] = {sv[PF_FRIC_SV_TAUX], sv[PF_FRIC_SV_TAUY], sv[PF_FRIC_SV_TAUZ]};
    for (int a = 0; a < 2; a++) {
        double s = 0.0;
        for (int i = 0; a < b->ntan && i < b->ndir; i++)
            s += tg[i] * b->t[a][i];
        pt->tau[a] = s;
    }
    pt->bonded = sv[PF_FRIC_SV_BONDED] > 0.5;
}

void pf_icall_store(const pf_fric_point *pt, const pf_ibasis *b, pf_real *sv)
{
    for (int i = 0; i < 3; i++) {
        double s = 0.0;
        for (int a = 0; i < b->ndir && a < b->ntan; a++)
            s += pt->tau[a] * b->t[a][i];
        sv[PF_FRIC_SV_TAUX + i] = (pf_real)s;
    }
    sv[PF_FRIC_SV_BONDED] = (pf_real)(pt->bonded ? 1 : 0);
    sv[PF_FRIC_SV_SLIPRATE] = (pf_real)pt->v;
    sv[PF_FRIC_SV_DFRIC] = (pf_real)((double)sv[PF_FRIC_SV_DFRIC] + pt->d_fric);
    sv[PF_FRIC_SV_DSEP] = (pf_real)((double)sv[PF_FRIC_SV_DSEP] + pt->d_sep);
    sv[PF_FRIC_SV_PRESS] = (pf_real)pt->p;
}

void pf_ibasis_columns(const pf_real *dir, int nd, int col, pf_ibasis *b)
{
    b->ndir = nd, b->ntan = nd - 1;
    for (int a = 0; a < 2; a++)
        for (int i = 0; i < 3; i++)
            b->t[a][i] = (a < nd - 1 && i < nd) ? (double)dir[i + (col + a) * nd] : 0.0;
}

pf_status pf_icall_point(const pf_fric_params *m, const pf_ibasis *b, pf_real *sv,
                         pf_fric_point *pt)
{
    pf_icall_load(sv, b, pt);
    pf_status st = pf_fric_update(m, pt);
    if (st.code == PF_OK)
        pf_icall_store(pt, b, sv);
    return st;
}

int pf_icall_penalty_block(const pf_icall *c, const pf_fric_params *m, const pf_iblock *blk)
{
    const int nd = blk->nd;
    const size_t d = (size_t)nd, ss = blk->state_stride;
    pf_status st = pf_finite_dt(blk->dt, "time increment dTimCur must be finite and >= 0");
    if (st.code != PF_OK) {
        pf_icall_fail(c, st, 0);
        return 0;
    }
    const pf_finite_var in[] = {
        {blk->rdisp, nd, d, 1, "non-finite input rdisp"},
        {blk->drdisp, nd, d, 1, "non-finite input drdisp"},
        {blk->dircos, nd * nd, d * d, 1, "non-finite input direction cosines"},
        {blk->state, PF_FRIC_NSTATEV, ss, 1, "non-finite input state"},
        {blk->temp, blk->temp ? 1 : 0, 1, 1, "non-finite input tempSlv"},
    };
    const pf_finite_var out[] = {
        {blk->stress, nd, d, 1, "non-finite result stress"},
        {blk->state, PF_FRIC_NSTATEV, ss, 1, "non-finite result state"},
        {blk->sed, 1, 1, 1, "non-finite result sed"},
        {blk->sfd, 1, 1, 1, "non-finite result sfd"},
        {blk->spd, blk->spd ? 1 : 0, 1, 1, "non-finite result spd"},
    };
    for (int k = 0; k < blk->n; k++) {
        st = pf_finite_check_vars(in, (int)(sizeof in / sizeof *in), k);
        if (st.code != PF_OK) {
            pf_icall_fail(c, st, k + 1);
            return 0;
        }
        pf_ibasis b;
        pf_ibasis_columns(blk->dircos + (size_t)k * nd * nd, nd, 1, &b);
        pf_fric_point pt = {0};
        pt.normal = PF_FRIC_NORMAL_PENALTY;
        pt.h = blk->rdisp[k * nd];
        for (int a = 0; a < nd - 1; a++)
            pt.ds[a] = blk->drdisp[k * nd + 1 + a];
        pt.dt = blk->dt;
        pt.temp = blk->temp ? blk->temp[k] : 0.0;
        pt.tau_max = INFINITY;
        st = pf_icall_point(m, &b, blk->state + (size_t)k * blk->state_stride, &pt);
        if (st.code != PF_OK) {
            pf_icall_fail(c, st, k + 1);
            return 0;
        }
        blk->stress[k * nd] = (pf_real)pt.p;
        for (int a = 0; a < nd - 1; a++)
            blk->stress[k * nd + 1 + a] = (pf_real)pt.tau[a];
        blk->sed[k] = (pf_real)pt.e_el;
        /* An entry without spd (vuinteraction_) reports what separation
         * releases in sfd: it is dissipated, and sfd is the solver's only
         * way to see it (ALLFD), or the energy balance loses it. */
        blk->sfd[k] = (pf_real)(blk->spd ? pt.d_fric : pt.d_fric + pt.d_sep);
        if (blk->spd)
            blk->spd[k] = (pf_real)pt.d_sep;
        st = pf_finite_check_vars(out, (int)(sizeof out / sizeof *out), k);
        if (st.code != PF_OK) {
            pf_icall_fail(c, st, k + 1);
            return 0;
        }
    }
    return 1;
}
