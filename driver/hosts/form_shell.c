#include "driver/hosts/form_shell.h"

#include "core/tensor.h"
#include "driver/hosts/form_shell_dashpot.h"
#include "driver/hosts/form_shell_forces.h"
#include "driver/hosts/form_shell_kin.h"
#include "driver/hosts/form_shell_section.h"
#include "driver/hosts/form_shell_stable.h"
#include "vugens/layout.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void pf_form_shell_def_free(pf_form_shell_def *d)
{
    for (int s = 0; s < d->nsec; s++)
        free(d->secs[s].props);
    free(d->secs), free(d->id), free(d->conn), free(d->sec);
    memset(d, 0, sizeof *d);
}

/* The nodes' corner slots (CSR into fe) and which nodes carry rotations.
 * Why slots rather than each element adding into the nodes: the blocks run
 * on any thread, and a node summing its corners in one fixed order gives
 * the same bits for any schedule. */
static int build_nodes(pf_form_shell *sh)
{
    const int nn = sh->nnode;
    sh->ne_start = calloc((size_t)nn + 1, sizeof(int));
    sh->ne = malloc(4 * (size_t)sh->nel * sizeof(int) + 1);
    if (!sh->ne_start || !sh->ne)
        return -1;
    for (int e = 0; e < sh->nel; e++)
        for (int a = 0; a < 4; a++)
            sh->ne_start[sh->def->conn[4 * e + a] + 1]++;
    for (int k = 0; k < nn; k++)
        sh->ne_start[k + 1] += sh->ne_start[k];
    int *fill = calloc((size_t)nn + 1, sizeof(int));
    if (!fill)
        return -1;
    for (int e = 0; e < sh->nel; e++)
        for (int a = 0; a < 4; a++) {
            int k = sh->def->conn[4 * e + a];
            sh->ne[sh->ne_start[k] + fill[k]++] = 24 * e + 6 * a;
            sh->on[k] = 1;
            sh->tn[k] = fmax(sh->tn[k], sh->def->secs[sh->def->sec[e]].thickness);
        }
    free(fill);
    for (int q = 0; q < 3 * nn; q++)
        sh->presc[q] = -1;
    return 0;
}

static int alloc_shell(pf_form_shell *sh)
{
    const size_t ne = (size_t)sh->nel + 1, nn = (size_t)sh->nnode + 1;
    struct { double **p; size_t n; } d[] = {
        {&sh->X0, 9 * ne}, {&sh->dn, 8 * ne}, {&sh->area0, ne}, {&sh->F, 4 * ne},
        {&sh->f33, ne}, {&sh->N, 3 * ne}, {&sh->M, 3 * ne}, {&sh->Q, 2 * ne},
        {&sh->H, 5 * ne}, {&sh->Dr, 4 * ne}, {&sh->sv, ne * (size_t)(sh->nsv + 1)}, {&sh->eint, ne},
        {&sh->einel, ne}, {&sh->wq, ne}, {&sh->wh, ne}, {&sh->tan, 2 * ne}, {&sh->kt, ne},
        {&sh->kr, ne}, {&sh->fe, 24 * ne}, {&sh->kin, PF_SHK_N * ne}, {&sh->K, 3 * ne},
        {&sh->Kdot, 3 * ne}, {&sh->w, 3 * nn},
        {&sh->rot, 3 * nn}, {&sh->I, nn}, {&sh->tn, nn}, {&sh->mint, 3 * nn},
        {&sh->react, 3 * nn},
        {&sh->blk, pf_form_shbuf_per(sh->nsv) * (size_t)sh->nblock}};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++)
        if (!(*d[i].p = calloc(d[i].n, sizeof(double))))
            return -1;
    sh->on = calloc(nn, sizeof(int));
    sh->presc = malloc(3 * nn * sizeof(int));
    sh->jelem = calloc((size_t)sh->nblock, sizeof(int));
    sh->blk_first = malloc(ne * sizeof(int));
    sh->blk_n = malloc(ne * sizeof(int));
    sh->nth = 1;
    return sh->on && sh->presc && sh->jelem && sh->blk_first && sh->blk_n ? 0 : -1;
}

/* Blocks: runs of consecutive elements of one section, nblock at most. */
static void make_blocks(pf_form_shell *sh)
{
    sh->nblocks = 0;
    for (int e = 0; e < sh->nel;) {
        int n = 0, s = sh->def->sec[e];
        sh->blk_first[sh->nblocks] = e;
        while (e < sh->nel && n < sh->nblock && sh->def->sec[e] == s)
            n++, e++;
        sh->blk_n[sh->nblocks++] = n;
    }
}

/* The reference placement of every element, then the packaging and probe
 * calls of every section; -1 naming the culprit. */
static int open_elements(pf_form_shell *sh, char *err, size_t errlen)
{
    for (int e = 0; e < sh->nel; e++)
        if (pf_form_shell_reference(sh, e, err, errlen))
            return -1;
    for (int s = 0; s < sh->def->nsec; s++)
        if (pf_form_shell_package(sh, s, err, errlen))
            return -1;
    return 0;
}

int pf_form_shell_open(pf_form_shell *sh, const pf_form_mesh *mesh,
                       const pf_form_shell_def *def, int nblock, char *err, size_t errlen)
{
    memset(sh, 0, sizeof *sh);
    sh->mesh = mesh, sh->def = def, sh->nel = def->nel, sh->nnode = mesh->nnode;
    sh->nblock = nblock > 0 ? nblock : 256;
    for (int s = 0; s < def->nsec; s++) {
        if (!def->secs[s].vugens) {
            snprintf(err, errlen, "section %s: no vugens_ bound", def->secs[s].name);
            return -1;
        }
        if (def->secs[s].nstatev > sh->nsv)
            sh->nsv = def->secs[s].nstatev;
    }
    if (alloc_shell(sh) || build_nodes(sh)) {
        pf_form_shell_close(sh);
        snprintf(err, errlen, "out of memory for %d shell elements", def->nel);
        return -1;
    }
    make_blocks(sh);
    if (open_elements(sh, err, errlen)) {
        pf_form_shell_close(sh);
        return -1;
    }
    pf_form_shell_bound_all(sh);
    return 0;
}

void pf_form_shell_close(pf_form_shell *sh)
{
    double *d[] = {sh->X0, sh->dn, sh->area0, sh->F, sh->f33, sh->N, sh->M, sh->Q, sh->H, sh->Dr,
                   sh->sv, sh->eint, sh->einel, sh->wq, sh->wh, sh->tan, sh->kt, sh->kr,
                   sh->fe, sh->kin, sh->K, sh->Kdot, sh->w, sh->rot, sh->I, sh->tn,
                   sh->mint, sh->react, sh->blk};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++)
        free(d[i]);
    free(sh->on), free(sh->presc), free(sh->jelem), free(sh->ne_start), free(sh->ne);
    free(sh->blk_first), free(sh->blk_n);
    free(sh->drow), free(sh->wbc), free(sh->dw), free(sh->db), free(sh->del), free(sh->dmap);
    pf_skyline_close(&sh->dash);
    memset(sh, 0, sizeof *sh);
}

int pf_form_shell_threads(pf_form_shell *sh, int nth)
{
    if (!sh->drow && pf_form_shell_damped(sh) && pf_form_shell_dash_open(sh))
        return -1;
    if (nth <= sh->nth)
        return 0;
    size_t per = pf_form_shbuf_per(sh->nsv) * (size_t)sh->nblock;
    double *b = realloc(sh->blk, per * (size_t)nth * sizeof(double));
    if (b)
        sh->blk = b;
    int *j = realloc(sh->jelem, (size_t)sh->nblock * (size_t)nth * sizeof(int));
    if (j)
        sh->jelem = j;
    if (!b || !j)
        return -1;
    sh->nth = nth;
    return 0;
}

/* Block k's elements first .. first + n - 1 into the slots of b: their
 * kinematics, inputs and numbers. */
static int stage_block(pf_form_shell *sh, int first, int n, const pf_form_shbuf *b, int *jelem,
                       const double *x, const double *v, double dt, char *err, size_t errlen)
{
    pf_form_shbuf_blank(b, n);
    for (int i = 0; i < n; i++) {
        int e = first + i;
        double c[3], de[4], dk[3];
        if (pf_form_shell_kinematics(sh, e, x, v, dt, c, de, dk, err, errlen))
            return -1;
        pf_form_shell_stage(sh, b, n, i, e, c, de, dk, pf_form_shell_kin(sh, e) + PF_SHK_FN);
        jelem[i] = sh->def->id[e];
    }
    return 0;
}

/* Element e from slot i of the accepted call on n over dt: its section
 * state, curvature, F and thickness stretch, its tangents (cdt the
 * section's C / dt, the viscous part of the bending block), then its
 * bounds and forces. */
static void take_answer(pf_form_shell *sh, const pf_form_shbuf *b, int n, int i, int e,
                        const double cdt[9], double dt)
{
    const double *kin = pf_form_shell_kin(sh, e);
    for (int j = 0; j < 3; j++) {   /* curvInc is the increment staged, unchanged */
        sh->K[3 * e + j] += b->curv[i + j * n], sh->Kdot[3 * e + j] = b->curv[i + j * n] / dt;
        sh->N[3 * e + j] = b->f1[i + j * n], sh->M[3 * e + j] = b->m1[i + j * n];
    }
    for (int j = 0; j < sh->nsv; j++)
        sh->sv[(size_t)e * sh->nsv + j] = b->s1[i + j * n];
    sh->eint[e] = b->e1[i], sh->einel[e] = b->i1[i];
    memcpy(sh->F + 4 * e, kin + PF_SHK_FN, 4 * sizeof(double));
    const double d33 = b->strain[i + PF_VUGENS_E33 * n];
    if (d33 != 0.0)     /* a bending-only section's (Em = 0): exp(0) = 1, no call */
        sh->f33[e] *= exp(d33);
    sh->tan[2 * e] = pf_form_shbuf_bound(b, n, i, 3, cdt);
    sh->tan[2 * e + 1] = pf_form_shbuf_bound(b, n, i, 0, NULL);
    double k[4];
    pf_form_shell_bounds(sh, e, kin + PF_SHK_B, kin + PF_SHK_G, kin[PF_SHK_A], k);
    pf_form_shell_forces(sh, e, k, dt);
}

/* Block k (elements first .. first + n - 1, one section) on thread tid's
 * buffers: kinematics, one call, the answers.  The elements' state changes
 * only after the call is accepted: a refused one leaves it as the last
 * increment left it. */
int pf_form_shell_block(pf_form_shell *sh, int k, int tid, const double *x, const double *v,
                        double t, double dt, long inc, char *err, size_t errlen)
{
    pf_form_shbuf b;
    const int first = sh->blk_first[k], n = sh->blk_n[k];
    int *jelem = sh->jelem + (size_t)tid * sh->nblock;
    pf_form_shbuf_carve(sh->blk + (size_t)tid * pf_form_shbuf_per(sh->nsv) * sh->nblock, n,
                        sh->nsv, &b);
    if (k == 0 && sh->drow && sh->dash_bad >= 0) {
        snprintf(err, errlen, "shells: the rotations' dashpot system has a pivot <= 0 at node "
                 "%d (rotary inertia against the section's viscous part beyond rounding)",
                 sh->mesh->node_id[sh->dash_bad]);
        return -1;
    }
    const pf_form_shsec *sec = &sh->def->secs[sh->def->sec[first]];
    if (stage_block(sh, first, n, &b, jelem, x, v, dt, err, errlen) ||
        pf_form_shell_call(sh, sec, &b, n, jelem, inc, t, dt, err, errlen))
        return -1;
    double cdt[9];      /* once a block: dt and the section are the same for all of it */
    for (int j = 0; j < 9; j++)
        cdt[j] = sec->visc[j] / dt;
    for (int i = 0; i < n; i++)
        take_answer(sh, &b, n, i, first + i, cdt, dt);
    return 0;
}

int pf_form_shell_pass(pf_form_shell *sh, const double *x, const double *v, double t,
                       double dt, long inc, double *fint, char *err, size_t errlen)
{
    for (int k = 0; k < sh->nblocks; k++)
        if (pf_form_shell_block(sh, k, 0, x, v, t, dt, inc, err, errlen)) {
            char msg[700];
            snprintf(msg, sizeof msg, "%s", err);
            snprintf(err, errlen, "increment %ld, t = %g: %s", inc, t, msg);
            return -1;
        }
    pf_form_shell_gather(sh, fint, 0, sh->nnode);
    return 0;
}

void pf_form_shell_gather(pf_form_shell *sh, double *fint, int k0, int k1)
{
    for (int k = k0; k < k1; k++) {
        if (!sh->on[k])
            continue;
        double f[6] = {0, 0, 0, 0, 0, 0};
        for (int j = sh->ne_start[k]; j < sh->ne_start[k + 1]; j++)
            for (int i = 0; i < 6; i++)
                f[i] += sh->fe[sh->ne[j] + i];
        for (int i = 0; i < 3; i++)
            fint[3 * k + i] += f[i], sh->mint[3 * k + i] = f[3 + i];
    }
}

void pf_form_shell_energies(const pf_form_shell *sh, double *ke, double *se, double *ae)
{
    *ke = *se = *ae = 0.0;
    for (int k = 0; k < sh->nnode; k++)
        if (sh->on[k])
            *ke += 0.5 * sh->I[k] * pf_vec3_dot(sh->w + 3 * k, sh->w + 3 * k);
    for (int e = 0; e < sh->nel; e++)
        *se += sh->area0[e] * sh->eint[e] + sh->wq[e], *ae += sh->wh[e];
}

const double *pf_form_shell_basis(const pf_form_shell *sh, int e)
{
    return pf_form_shell_kin(sh, e) + PF_SHK_F;
}
