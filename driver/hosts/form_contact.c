#include "driver/hosts/form_contact.h"

#include "driver/hosts/abqerr.h"
#include "driver/hosts/form_coulomb.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* vfriction_ fStickForce: no kinematic cap, the law's own stick spring holds
 * the node (as the contact-point host passes it). */
#define STICK_FORCE 1e30

struct pf_form_contact {
    int n;
    pf_form_law law;        /* labels, area point into our copies */
    pf_chost_config user;   /* the entry point, ndir = 3, nblock = the block capacity */
    char name[PF_CWORK_NAMELEN];
    pf_cwork w;
    int *slot;              /* node of each block slot */
    /* An apply's nodes the clearance bound did not clear (first pass), in node
     * order: node, distance to the tool less its offset, normal there (3 a
     * node) and movement relative to the tool (3), in arrays for
     * pf_form_tool_gaps. */
    int *nk;
    double *ngap, *nnorm, *ndx;
    double tool_mass;       /* > 0: a free tool, the masses shared (pf_form_contact_share_mass) */
    int *labels;
    double *area, *xprev, *ft, *fn, *slip, *state;
    double *gap0, *moved;   /* clear_of_tool's bound of each node's gap */
    unsigned char *status;
    double off_prev[3];
    int inc;                /* applies so far: jFlags(2), and 0 = no previous positions */
    double time;            /* sum of the increments: rData(1..2) */
    pf_form_contact_energy e;
};

/* What an increment gives every node. */
typedef struct {
    const pf_form_tool *t;
    const double *x, *v, *mass, *offset;
    double dt, dtool[3], vtool[3];
    double tsize;           /* |ref|_1 + |offset|_1 + radius + fillet: the tool's scale */
    double beta;            /* the nodes' mass factor: 1, or a free tool's share */
    double *f;
    double tf[3];           /* the sum for tool_force, copied out once (not stored per node) */
    int moving;             /* the nodes have previous positions (c->inc > 1) */
} step;

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static int check_law(const pf_form_law *l, int nnodes, char *err, size_t errlen)
{
    const pf_chost_config *u = &l->user;
    if (nnodes < 1)
        snprintf(err, errlen, "contact needs at least one node (got %d)", nnodes);
    else if (!(l->scale_penalty >= 0.0) || !isfinite(l->scale_penalty))
        snprintf(err, errlen, "SCALE PENALTY %g must be > 0 (0: the default, 1)", l->scale_penalty);
    else if (!(l->damping >= 0.0 && l->damping < 1.0))
        snprintf(err, errlen, "contact damping %g must be in [0, 1)", l->damping);
    else if (l->nblock < 0)
        snprintf(err, errlen, "nblock %d must be >= 1", l->nblock);
    else if (l->kind == PF_FORM_LAW_COULOMB && !(l->mu >= 0.0 && isfinite(l->mu)))
        snprintf(err, errlen, "friction coefficient %g must be >= 0", l->mu);
    else if (l->kind == PF_FORM_LAW_USER && (u->entry != PF_CENTRY_VFRICTION || !u->vfriction))
        snprintf(err, errlen, "a user contact law needs a bound vfriction_ (got %s)",
                 pf_centry_name(u->entry));
    else if (l->kind == PF_FORM_LAW_USER &&
             (!u->interaction || u->nstatev < 0 || u->nprops < 0 || (u->nprops && !u->props)))
        snprintf(err, errlen, "a user contact law needs its name, props and nstatev >= 0");
    else if (l->kind != PF_FORM_LAW_COULOMB && l->kind != PF_FORM_LAW_USER)
        snprintf(err, errlen, "unknown contact law %d", (int)l->kind);
    else
        return 0;
    return -1;
}

static int alloc_arrays(pf_form_contact *c, int cap, int nsv)
{
    size_t n = (size_t)c->n;
    c->slot = calloc((size_t)cap, sizeof *c->slot);
    c->labels = calloc(n, sizeof *c->labels);
    c->area = calloc(n, sizeof *c->area);
    c->xprev = calloc(3 * n, sizeof *c->xprev);
    c->ft = calloc(3 * n, sizeof *c->ft);
    c->fn = calloc(n, sizeof *c->fn);
    c->slip = calloc(n, sizeof *c->slip);
    c->state = calloc(n * (size_t)nsv + 1, sizeof *c->state);
    c->status = calloc(n, sizeof *c->status);
    c->gap0 = calloc(n, sizeof *c->gap0);
    c->moved = calloc(n, sizeof *c->moved);
    c->nk = calloc(n, sizeof *c->nk);
    c->ngap = calloc(n, sizeof *c->ngap);
    c->nnorm = calloc(3 * n, sizeof *c->nnorm);
    c->ndx = calloc(3 * n, sizeof *c->ndx);
    return c->slot && c->labels && c->area && c->xprev && c->ft && c->fn && c->slip &&
           c->state && c->status && c->gap0 && c->moved && c->nk && c->ngap && c->nnorm && c->ndx &&
           pf_cwork_alloc(&c->w, cap, 3, nsv);
}

int pf_form_contact_open(pf_form_contact **out, int nnodes, const pf_form_law *law, char *err,
                         size_t errlen)
{
    *out = NULL;
    if (check_law(law, nnodes, err, errlen))
        return -1;
    pf_form_contact *c = calloc(1, sizeof *c);
    int cap = law->nblock > 0 ? law->nblock : PF_FORM_CONTACT_NBLOCK;
    int nsv = law->kind == PF_FORM_LAW_USER ? law->user.nstatev : 0;
    if (!c || (c->n = nnodes, !alloc_arrays(c, cap, nsv))) {
        pf_form_contact_close(c);
        snprintf(err, errlen, "contact: out of memory for %d nodes", nnodes);
        return -1;
    }
    c->law = *law;
    if (c->law.scale_penalty == 0.0)
        c->law.scale_penalty = 1.0;
    c->user = law->user;
    c->user.ndir = 3, c->user.ntemp = 0, c->user.nblock = cap;
    if (law->kind == PF_FORM_LAW_USER)
        pf_cwork_name(c->name, law->user.interaction);
    for (int k = 0; k < nnodes; k++) {
        c->labels[k] = law->labels ? law->labels[k] : k + 1;
        c->area[k] = law->area ? law->area[k] : 1.0;
        c->gap0[k] = -INFINITY;     /* no bound before the first distance */
    }
    c->law.labels = c->labels, c->law.area = c->area;
    for (int i = 0; i < cap; i++)
        for (int j = 0; j < PF_CWORK_NNODMST; j++) {
            c->w.ids[cap + i * PF_CWORK_NNODMST + j] = j + 1;
            c->w.shape[i * PF_CWORK_NNODMST + j] = 1.0 / PF_CWORK_NNODMST;
        }
    *out = c;
    return 0;
}

void pf_form_contact_close(pf_form_contact *c)
{
    if (!c)
        return;
    pf_cwork_free(&c->w);
    free(c->slot);
    free(c->labels);
    free(c->area);
    free(c->xprev);
    free(c->ft);
    free(c->fn);
    free(c->slip);
    free(c->state);
    free(c->status);
    free(c->gap0);
    free(c->moved);
    free(c->nk);
    free(c->ngap);
    free(c->nnorm);
    free(c->ndx);
    free(c);
}

void pf_form_contact_set_area(pf_form_contact *c, const double *area)
{
    memcpy(c->area, area, (size_t)c->n * sizeof *area);
}

void pf_form_contact_share_mass(pf_form_contact *c, double tool_mass)
{
    c->tool_mass = tool_mass;
}

/* Node k's force on f, less on the tool's sum tf. */
static inline void add_force(double *f, double tf[3], int k, const double n[3], double fn,
                             const double ft[3])
{
    for (int r = 0; r < 3; r++) {
        double fr = fn * n[r] + ft[r];
        f[3 * k + r] += fr;
        tf[r] -= fr;
    }
}

/* An open node has fn = ft = 0 (only this sets PF_FORM_OPEN, and calloc
 * starts every node so): most nodes stay open, and are not written again.
 * Inline: the first pass calls it for most nodes of every tool, and the
 * call cost more than its test. */
static inline __attribute__((always_inline)) void open_node(pf_form_contact *c, int k)
{
    if (c->status[k] == PF_FORM_OPEN)
        return;
    c->fn[k] = 0.0;
    c->ft[3 * k] = c->ft[3 * k + 1] = c->ft[3 * k + 2] = 0.0;
    c->status[k] = PF_FORM_OPEN;
}

/* Whether node k, moved by dx relative to the tool since the last apply,
 * is certainly clear of it without its distance.  The gap is a signed
 * distance (form_tool.h), whose change is at most the node's movement
 * relative to the tool: since it was last worked out (gap0, less a margin
 * far above its rounding) it can have fallen by at most moved, the sum of
 * |dx|_1 >= |dx|_2 (with an allowance for the sum's rounding and an axis
 * unit to 1e-9).  Most of the blank is far from each tool at any time: those
 * nodes skip the distance, and the ones not cleared are worked out as
 * before, so the answers are the same bits.  The nodes' offsets must not
 * change between applies. */
static inline int clear_of_tool(double *moved, const double *gap0, int k,
                                const double dx[3])
{
    moved[k] += fabs(dx[0]) + fabs(dx[1]) + fabs(dx[2]);
    return moved[k] * (1.0 + 1e-6) < gap0[k];
}

/* An apply's constants and sums across its near nodes, in a local that never
 * escapes: in c and s the stores to the nodes' arrays would make the
 * compiler load them again at every node.  The sums start from c->e and
 * s->tf and go back to them once, so they are the same sums in the same
 * order. */
typedef struct {
    double kfac;            /* PF_FORM_CONTACT_ALPHA scale_penalty, over dt2 below */
    double dt, dt2, damp2, mu, beta, vtool[3];
    double damping, elastic, friction, tf[3];
} pass;

#define PASS_STEP static inline __attribute__((always_inline))

/* The normal part at near node i (node k): 0 open, 1 in contact with
 * the normal n = c->nnorm + 3 i, the normal force in c->fn[k], the tangential
 * slip increment relative to the tool ds and the penalty stiffness *kn; -1 on
 * bad input. */
PASS_STEP int normal_contact(pf_form_contact *c, const step *s, pass *p, int i, double ds[3],
                             double *kn, char *err, size_t errlen)
{
    const int k = c->nk[i];
    const double *v = s->v + 3 * k, *n = c->nnorm + 3 * i, *dx = c->ndx + 3 * i, gap = c->ngap[i];
    const double m = p->beta * s->mass[k];   /* 1 x m is m */
    if (!isfinite(gap) || !isfinite(dot3(v, v))) {
        snprintf(err, errlen, "node %d: non-finite position or velocity at tool %s",
                 c->labels[k], s->t->name);
        return -1;
    }
    if (gap >= 0.0) {
        open_node(c, k);
        return 0;
    }
    if (!(m > 0.0)) {
        snprintf(err, errlen, "node %d: mass %g in contact with tool %s must be > 0",
                 c->labels[k], m, s->t->name);
        return -1;
    }
    *kn = p->kfac * m / p->dt2;
    double damp = p->damp2 * sqrt(*kn * m), vn = 0.0, dn = dot3(dx, n);
    for (int r = 0; r < 3; r++)
        vn += (v[r] - p->vtool[r]) * n[r], ds[r] = dx[r] - dn * n[r];
    double spring = -*kn * gap, fn = spring - damp * vn;
    fn = fn > 0.0 ? fn : 0.0;
    p->damping -= (fn - spring) * vn * p->dt;
    p->elastic += 0.5 * spring * -gap;
    c->fn[k] = fn;
    c->slip[k] += sqrt(dot3(ds, ds));
    return 1;
}

/* Coulomb with penalty stick kt = kn and the return map to mu N. */
PASS_STEP void coulomb(pf_form_contact *c, const step *s, pass *p, int k, const double n[3],
                       const double ds[3], double kt)
{
    double *ft = c->ft + 3 * k, mag, fn = c->fn[k];
    c->status[k] = pf_form_coulomb_inline(ft, n, ds, kt, p->mu * fn, &p->friction, &mag)
                       ? PF_FORM_SLIP
                       : PF_FORM_STICK;
    p->elastic += 0.5 * mag * mag / kt;
    add_force(s->f, p->tf, k, n, fn, ft);
}

/* Block slot i <- node k, as the contact-point host stages vfriction_. */
static void stage(pf_form_contact *c, const step *s, int i, int k, const double n[3],
                  const double ds[3])
{
    pf_cwork *w = &c->w;
    const int nsv = c->user.nstatev;
    double mag = sqrt(dot3(ds, ds)), t1[3];
    if (mag > 0.0)
        for (int r = 0; r < 3; r++)
            t1[r] = ds[r] / mag;
    else
        pf_form_tool_perpendicular(n, t1);
    for (int r = 0; r < 3; r++) {
        w->dslip[3 * i + r] = ds[r];
        w->dirn[3 * i + r] = n[r];
        w->dirsl[3 * i + r] = t1[r];
        w->fprev[3 * i + r] = c->ft[3 * k + r];
        w->vel[3 * i + r] = s->v[3 * k + r] - s->vtool[r];
    }
    w->fnormal[i] = c->fn[k];
    w->area[i] = c->area[k];
    w->stick[i] = STICK_FORCE;
    w->ids[i] = c->labels[k];
    memcpy(w->state + (size_t)i * nsv, c->state + (size_t)k * nsv, (size_t)nsv * sizeof(double));
    c->slot[i] = k;
    c->status[k] = PF_FORM_CLOSED;
}

/* Calls the law on slots 0 .. nb-1 and takes its forces back. */
static int flush(pf_form_contact *c, step *s, int nb, char *err, size_t errlen)
{
    pf_cwork *w = &c->w;
    const int nsv = c->user.nstatev;
    if (nb == 0)
        return 0;
    pf_cwork_call(&c->user, w, c->name, nb, c->inc, c->time, s->dt);
    if (pf_abqerr_failed()) {
        snprintf(err, errlen, "tool %s, nodes %d..%d: %s", s->t->name, w->ids[0], w->ids[nb - 1],
                 pf_abqerr_message());
        return -1;
    }
    for (int i = 0; i < nb; i++) {
        int k = c->slot[i];
        const double *n = w->dirn + 3 * i, *t1 = w->dirsl + 3 * i, *ds = w->dslip + 3 * i;
        double t2[3] = {n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2],
                        n[0] * t1[1] - n[1] * t1[0]};
        double *ft = c->ft + 3 * k;
        for (int r = 0; r < 3; r++)
            ft[r] = w->ft[2 * i] * t1[r] + w->ft[2 * i + 1] * t2[r];
        if (!isfinite(dot3(ft, ft))) {
            snprintf(err, errlen, "node %d, tool %s: %s returned a non-finite force",
                     c->labels[k], s->t->name, pf_centry_name(c->user.entry));
            return -1;
        }
        c->e.friction -= dot3(ft, ds);
        memcpy(c->state + (size_t)k * nsv, w->state + (size_t)i * nsv,
               (size_t)nsv * sizeof(double));
        add_force(s->f, s->tf, k, n, c->fn[k], ft);
    }
    return 0;
}

static int begin_step(pf_form_contact *c, step *s, int nnodes, char *err, size_t errlen)
{
    if (nnodes != c->n) {
        snprintf(err, errlen, "tool %s: contact opened for %d nodes, applied to %d", s->t->name,
                 c->n, nnodes);
        return -1;
    }
    if (!(s->dt > 0.0) || !isfinite(s->dt)) {
        snprintf(err, errlen, "tool %s: time increment %g must be > 0", s->t->name, s->dt);
        return -1;
    }
    c->inc++;
    c->time += s->dt;
    s->moving = c->inc > 1;
    s->tsize = fabs(s->t->radius) + fabs(s->t->fillet);
    for (int r = 0; r < 3; r++) {
        s->tsize += fabs(s->t->ref[r]) + fabs(s->t->offset[r]);
        s->dtool[r] = c->inc > 1 ? s->t->offset[r] - c->off_prev[r] : 0.0;
        s->vtool[r] = s->dtool[r] / s->dt;
        c->off_prev[r] = s->t->offset[r];
        s->tf[r] = 0.0;
    }
    c->e.elastic = 0.0;
    return 0;
}

/* The first pass of an apply: each node the tool acts on that the
 * clearance test does not clear, with its distance, normal and movement
 * relative to the tool, in node order (the count returned), and *mc the mass
 * of those whose face lies within a thickness of the tool (for a free tool's
 * share, pf_form_contact_share_mass).  For a free tool each node's bound is
 * kept against that band (its gap less twice its offset), so that a node
 * cleared is outside it: M_c is the sum over every node, in node order, as
 * if each distance were worked out.  The test is written out here on local
 * copies, which the compiler keeps in registers across the node's stores;
 * the distances of the nodes it leaves come after it, all at once
 * (pf_form_tool_gaps). */
static int near_nodes(pf_form_contact *c, const step *s, int nnodes, double *mc)
{
    const double *x = s->x, *v = s->v, *off = s->offset, *mass = s->mass;
    double *xprev = c->xprev, *moved = c->moved, *gap0 = c->gap0, sum = 0.0;
    const double d0 = s->dtool[0], d1 = s->dtool[1], d2 = s->dtool[2], tsize = s->tsize;
    const double band = c->tool_mass > 0.0 ? 2.0 : 0.0;
    const unsigned char *touch = s->t->touch;
    const int moving = s->moving;
    int *nk = c->nk, nn = 0;
    double *ndx = c->ndx, *ngap = c->ngap;
    for (int k = 0; k < nnodes; k++) {
        double dx[3] = {0.0, 0.0, 0.0};
        if (touch && !touch[k])
            continue;   /* not on the slave surface of the tool's pair: stays open */
        const double *vk = v + 3 * k, x0 = x[3 * k], x1 = x[3 * k + 1], x2 = x[3 * k + 2];
        double *xp = xprev + 3 * k;
        if (moving)
            dx[0] = x0 - xp[0] - d0, dx[1] = x1 - xp[1] - d1, dx[2] = x2 - xp[2] - d2;
        xp[0] = x0, xp[1] = x1, xp[2] = x2;
        if (clear_of_tool(moved, gap0, k, dx) && isfinite(dot3(vk, vk))) {
            open_node(c, k);
            continue;
        }
        nk[nn] = k;
        ndx[3 * nn] = dx[0], ndx[3 * nn + 1] = dx[1], ndx[3 * nn + 2] = dx[2];
        nn++;
    }
    pf_form_tool_gaps(s->t, x, nn, nk, ngap, c->nnorm);
    for (int i = 0; i < nn; i++) {
        const int k = nk[i];
        const double *xk = x + 3 * k, d = ngap[i];
        double size = fabs(xk[0]) + fabs(xk[1]) + fabs(xk[2]) + tsize + fabs(off[k]);
        double gap = d - off[k];
        ngap[i] = gap;
        gap0[k] = gap - band * off[k] - 1e-9 * size, moved[k] = 0.0;
        if (band > 0.0 && d < 3.0 * off[k])
            sum += mass[k];
    }
    *mc = sum;
    return nn;
}

/* The second pass: the law on each near node the tool touches, in node
 * order, with the nodes' masses or, for a free tool, their two-body shares
 * beta m (form_contact.h). */
static int apply_nodes(pf_form_contact *c, step *s, int nnodes, char *err, size_t errlen)
{
    double mc;
    int nnear = near_nodes(c, s, nnodes, &mc), nb = 0;
    s->beta = c->tool_mass > 0.0 ? c->tool_mass / (c->tool_mass + mc) : 1.0;
    pass p = {PF_FORM_CONTACT_ALPHA * c->law.scale_penalty, s->dt, s->dt * s->dt,
              2.0 * c->law.damping, c->law.mu, s->beta,
              {s->vtool[0], s->vtool[1], s->vtool[2]}, c->e.damping, c->e.elastic,
              c->e.friction, {s->tf[0], s->tf[1], s->tf[2]}};
    const int coulomb_law = c->law.kind == PF_FORM_LAW_COULOMB;
    int rc = 0;
    for (int i = 0; rc == 0 && i < nnear; i++) {
        double ds[3], kn;
        const int k = c->nk[i];
        const double *n = c->nnorm + 3 * i;
        int in = normal_contact(c, s, &p, i, ds, &kn, err, errlen);
        if (in <= 0) {
            rc = in;
            continue;
        }
        if (coulomb_law) {
            coulomb(c, s, &p, k, n, ds, kn);
            continue;
        }
        stage(c, s, nb++, k, n, ds);
        if (nb == c->w.cap)
            rc = flush(c, s, nb, err, errlen), nb = 0;
    }
    c->e.damping = p.damping, c->e.elastic = p.elastic;
    if (coulomb_law) {  /* flush sums a user law's into c->e and s->tf itself */
        c->e.friction = p.friction;
        for (int r = 0; r < 3; r++)
            s->tf[r] = p.tf[r];
    }
    return rc ? -1 : flush(c, s, nb, err, errlen);
}

int pf_form_contact_apply(pf_form_contact *c, const pf_form_tool *t, int nnodes, const double *x,
                          const double *v, const double *mass, const double *offset, double dt,
                          double *f, double tool_force[3], char *err, size_t errlen)
{
    step s = {t, x, v, mass, offset, dt, {0, 0, 0}, {0, 0, 0}, 0.0, 1.0, f, {0, 0, 0}, 0};
    if (begin_step(c, &s, nnodes, err, errlen))
        return -1;
    int rc = apply_nodes(c, &s, nnodes, err, errlen);
    for (int r = 0; r < 3; r++)
        tool_force[r] = s.tf[r];
    return rc;
}

int pf_form_contact_check_clear(const pf_form_tool *t, int nnodes, const double *x,
                                const double *offset, const int *labels, char *err,
                                size_t errlen)
{
    for (int k = 0; k < nnodes; k++) {
        double n[3], gap = pf_form_tool_gap(t, x + 3 * k, n) - offset[k];
        if (!(gap >= 0.0) && pf_form_tool_touches(t, k)) {
            snprintf(err, errlen, "node %d starts inside tool %s (%s): overclosure %g",
                     labels ? labels[k] : k + 1, t->name, pf_form_tool_kind_name(t->kind), -gap);
            return -1;
        }
    }
    return 0;
}

double pf_form_contact_cpress(const pf_form_contact *c, int k)
{
    return c->fn[k] / c->area[k];
}

void pf_form_contact_cshear(const pf_form_contact *c, int k, double tau[3])
{
    for (int r = 0; r < 3; r++)
        tau[r] = c->ft[3 * k + r] / c->area[k];
}

double pf_form_contact_force(const pf_form_contact *c, int k)
{
    return c->fn[k];
}

double pf_form_contact_slip(const pf_form_contact *c, int k)
{
    return c->slip[k];
}

pf_form_status pf_form_contact_status(const pf_form_contact *c, int k)
{
    return (pf_form_status)c->status[k];
}

const double *pf_form_contact_state(const pf_form_contact *c, int k)
{
    return c->law.kind == PF_FORM_LAW_USER ? c->state + (size_t)k * c->user.nstatev : NULL;
}

void pf_form_contact_energies(const pf_form_contact *c, pf_form_contact_energy *e)
{
    *e = c->e;
}
