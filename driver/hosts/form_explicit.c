#include "driver/hosts/form_explicit.h"

#include "driver/hosts/form_meet.h"
#include "driver/hosts/form_viscous.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct worker worker;

/* The blank's nodes, then one node per tool (its reference point): the same
 * update moves both. */
struct pf_form_run {
    const pf_form_job *job;
    pf_form_membrane *mb;
    int nn, nt, ntot;       /* blank nodes, tools, all */
    double *x, *v, *m, *fint, *fext, *react, *half_t;
    double *fload;          /* the concentrated loads alone (fext less contact) */
    int *presc;             /* 3 per node: index of its bc or -1 */
    int *slot;              /* CSR: offsets into fe of each node's contributions */
    pf_form_contact **contact;
    pf_form_tool *tool;     /* current tools (offset updated) */
    double *tool_f;         /* 3 per tool: force of the blank on it */
    double *wterm;          /* 3 per node: the work of its dof's external force this increment */
    double *wrot;           /* 3 per blank node: the same of its shell rotation (reaction moment) */
    pf_form_energy en;
    double t, dt, dt_prev, t_end;
    double t_out;           /* the time the increment lands on when lands */
    int lands;
    /* With shells or ply pairs the stable increment is worked out on the
     * threads (stable_pass): the membranes' d_m and its element before,
     * and next_dt's answer and message from the meeting after. */
    int split_dt, dm_elem, dt_rc;
    double d_m;
    char dt_err[512];
    /* 1: the membrane blocks' minima of dte hold the smallest (they hold
     * every element, and a pass has run since the last mass scaling) */
    int dte_blocks, blocks_all;
    worker *wk;
    int nth;
    /* The meeting and the claims each on cache lines of their own: a
     * thread spinning at the meeting would otherwise pull in the line of
     * fields the other writes (the clock, the energies) at every store. */
    _Alignas(64) pf_form_meeting meet;
    /* What is not yet claimed, [lo, hi) packed as lo << 32 | hi (claim):
     * the nodal update's chunks of nodes and the element pass's blocks. */
    _Alignas(64) _Atomic unsigned long long chunks, unclaimed;
    /* the stable increment's: the shells' nodes' chunks, then the shells'
     * elements' and the pairs' slave nodes' */
    _Alignas(64) _Atomic unsigned long long inertia, lams;
    _Alignas(64) int quit;
    /* The workers wait at this gate until every one has started (gate 1),
     * so that when one cannot start the others are told to quit (gate 2)
     * before they reach a barrier sized for all of them. */
    pthread_mutex_t gate_mu;
    pthread_cond_t gate_cv;
    int gate;
};

struct worker {
    pf_form_run *r;
    pthread_t id;
    int tid, failed_block;
    double lmax, w2;        /* this thread's largest of the shells' lam, the pairs' w^2 */
    pf_xblock w;
    char err[1024];         /* a shell's message names its section's file:line */
};

/* Displacement bc: u(t) = value x amp(t), ramped over the step without an
 * amplitude (Abaqus would apply it at once, an infinite velocity). */
static double bc_displacement(const pf_form_bc *b, double t, double tend)
{
    return b->value * (b->amp ? pf_form_amp_value(b->amp, t) : t / tend);
}

/* The velocity of a prescribed dof over [t0, t1]. */
static double dof_velocity(const pf_form_run *r, const pf_form_bc *b, double t0, double t1)
{
    if (b->velocity)
        return b->value * pf_form_amp_value(b->amp, 0.5 * (t0 + t1));
    return (bc_displacement(b, t1, r->t_end) - bc_displacement(b, t0, r->t_end)) / (t1 - t0);
}

static int node_of(const pf_form_run *r, int node, int tool)
{
    return node >= 0 ? node : r->nn + tool;
}

/* ---- the threads' meeting point ---- */

/* Every thread of the run calls it, w its own; the last to arrive calls
 * serial(r) (when not NULL) before it lets the others go (form_meet.h).
 * On one thread, just serial(r). */
static void meet(worker *w, void (*serial)(void *))
{
    pf_form_run *r = w->r;
    if (r->nth > 1)
        pf_form_meet(&r->meet, serial, r);
    else if (serial)
        serial(r);
}

/* ---- the element pass, on nth threads (blocks claimed from both ends) ---- */

/* The element pass's blocks: the membranes', then the shells'. */
static int all_blocks(const pf_form_run *r)
{
    const pf_form_shell *sh = r->job->step.sh;
    return r->mb->nblocks + (sh ? sh->nblocks : 0);
}

/* The next item of range u for thread tid, or -1 when none is left.  The
 * main thread takes them from the top, the others from the bottom: each
 * increment's split lands near the last one's, so a block runs on the same
 * core as before and finds its state (stress, SDVs, frames) in that core's
 * cache, where blocks dealt out in turn move between the cores every
 * increment.  The nodal update's chunks are claimed alike: the nodes of a
 * block's elements are then mostly moved by the core that reads them in
 * the element pass, and the element forces they gather were mostly written
 * there (blocks and chunks both follow the mesh's numbering). */
static int claim(_Atomic unsigned long long *u, int tid)
{
    unsigned long long c = atomic_load(u), n;
    int b;
    do {
        unsigned lo = (unsigned)(c >> 32), hi = (unsigned)c;
        if (lo >= hi)
            return -1;
        b = (int)(tid == 0 ? hi - 1 : lo);
        n = tid == 0 ? (c & ~0xffffffffull) | (hi - 1) : c + (1ull << 32);
    } while (!atomic_compare_exchange_weak(u, &c, n));
    return b;
}

/* Each thread claims blocks until none is left (a block's answer does not
 * depend on the thread that computes it); one that fails stops.  The others
 * go on claiming from their end to the meeting point, so every block below
 * the lowest failing one is computed, and that one is always among those
 * computed: its error is the one reported. */
static void pass_blocks(worker *w)
{
    pf_form_run *r = w->r;
    pf_form_shell *sh = r->job->step.sh;
    const int nm = r->mb->nblocks;
    w->failed_block = -1;
    for (int b; (b = claim(&r->unclaimed, w->tid)) >= 0;)   /* the shells' after */
        if (b < nm ? pf_form_membrane_block(r->mb, b, &w->w, r->x, r->v, r->t, r->dt, w->err,
                                            sizeof w->err)
                   : pf_form_shell_block(sh, b - nm, w->tid, r->x, r->v, r->t, r->dt,
                                         r->en.inc, w->err, sizeof w->err)) {
            w->failed_block = b;
            return;
        }
}

static void pass_nodes(worker *w);
static void advance_clock(void *arg);
static int stable_pass(worker *w);

/* An increment on every thread: the nodes moved (chunks claimed from
 * both ends), the clock advanced, the element pass; the main thread's share
 * (increment) meets them at the same three points. */
static void *worker_main(void *arg)
{
    worker *w = arg;
    pthread_mutex_lock(&w->r->gate_mu);
    while (!w->r->gate)
        pthread_cond_wait(&w->r->gate_cv, &w->r->gate_mu);
    int go = w->r->gate == 1;
    pthread_mutex_unlock(&w->r->gate_mu);
    if (!go)
        return NULL;
    for (;;) {
        meet(w, NULL);
        if (w->r->quit)
            return NULL;
        if (stable_pass(w))
            continue;   /* the main thread reports it and stops the run */
        pass_nodes(w);
        meet(w, advance_clock);
        pass_blocks(w);
        meet(w, NULL);
    }
}

static int external_forces(pf_form_run *r, char *err, size_t errlen);

/* The work of the external forces over the increment, summed over the
 * degrees of freedom in their order (as one loop over them would). */
static void add_work(pf_form_run *r)
{
    const double *wt = r->wterm;
    double wk = 0.0;
    for (int q = 0; q < 3 * r->ntot; q++)
        wk += wt[q];
    const pf_form_shell *sh = r->job->step.sh;
    if (sh) {   /* the rotations' share summed apart, then added: as one loop over them */
        double wr = 0.0;
        for (int k = 0; k < r->nn; k++)
            for (int i = 0; sh->on[k] && i < 3; i++)
                wr += r->wrot[3 * k + i];
        wk += wr;
    }
    r->en.allwk += wk;
}

/* All blocks; the error of the lowest failing block is reported.  The
 * external forces at the same positions (contact, loads) need no element
 * force: this thread works them out while the others start on the blocks,
 * and their error comes after the elements'.  The internal forces are
 * assembled at the next increment's nodal update. */
static int element_pass(pf_form_run *r, char *err, size_t errlen)
{
    char ext_err[2048];
    add_work(r);
    int ext = external_forces(r, ext_err, sizeof ext_err);
    pass_blocks(&r->wk[0]);
    meet(&r->wk[0], NULL);
    int fb = -1, who = -1;
    for (int i = 0; i < r->nth; i++)
        if (r->wk[i].failed_block >= 0 && (fb < 0 || r->wk[i].failed_block < fb))
            fb = r->wk[i].failed_block, who = i;
    if (fb >= 0) {
        snprintf(err, errlen, "increment %ld, t = %g: %s", r->en.inc, r->t, r->wk[who].err);
        return -1;
    }
    if (ext)
        snprintf(err, errlen, "%s", ext_err);
    return ext ? -1 : 0;
}

static int start_threads(pf_form_run *r, char *err, size_t errlen)
{
    if (r->nth > 1 && pf_form_meeting_init(&r->meet, (unsigned)r->nth)) {
        snprintf(err, errlen, "cannot set up %d threads", r->nth);
        return -1;
    }
    pthread_mutex_init(&r->gate_mu, NULL);
    pthread_cond_init(&r->gate_cv, NULL);
    int i = 1, rc = 0;
    for (; i < r->nth && rc == 0; i++)
        if ((rc = pthread_create(&r->wk[i].id, NULL, worker_main, &r->wk[i])) != 0)
            snprintf(err, errlen, "forming host: cannot start host thread %d of %d: %s", i + 1,
                     r->nth, strerror(rc));
    pthread_mutex_lock(&r->gate_mu);
    r->gate = rc ? 2 : 1;
    pthread_cond_broadcast(&r->gate_cv);
    pthread_mutex_unlock(&r->gate_mu);
    if (rc) {   /* the ones started quit at the gate */
        for (int k = 1; k < i - 1; k++)
            pthread_join(r->wk[k].id, NULL);
        pf_form_meeting_destroy(&r->meet);
    }
    if (rc || r->nth == 1) {   /* no worker at the gate: else stop_threads */
        r->nth = 1;
        pthread_mutex_destroy(&r->gate_mu);
        pthread_cond_destroy(&r->gate_cv);
    }
    return rc ? -1 : 0;
}

/* Only after start_threads succeeded: a failed one cleans up itself. */
static void stop_threads(pf_form_run *r, int started)
{
    if (r->nth <= 1 || !started)
        return;
    r->quit = 1;
    meet(&r->wk[0], NULL);
    for (int i = 1; i < r->nth; i++)
        pthread_join(r->wk[i].id, NULL);
    pf_form_meeting_destroy(&r->meet);
    pthread_mutex_destroy(&r->gate_mu);
    pthread_cond_destroy(&r->gate_cv);
}

/* ---- masses and mass scaling ---- */

static void lump_masses(pf_form_run *r)
{
    const pf_form_mesh *m = r->mb->mesh;
    for (int k = 0; k < r->nn; k++)
        r->m[k] = 0.0;
    for (int e = 0; e < m->nelem; e++) {
        int nen = pf_form_mesh_nen(m, e);
        double me = pf_form_membrane_mass(r->mb, e) / nen;
        for (int a = 0; a < nen; a++)
            r->m[m->conn[4 * e + a]] += me;
    }
    for (int k = 0; k < r->nt; k++)
        r->m[r->nn + k] = r->job->tools[k].mass;
}

/* (sqrt(1 + xi^2) - xi) x SCALE FACTOR, xi the damping fraction of the
 * linear bulk viscosity in the element's highest (in-plane dilatational)
 * mode: b1 on the area rate eps11 + eps22 damps that mode, where eps11 =
 * eps22, at 2 b1 (a bar's highest mode sees b1). */
static double stable_factor(const pf_form_step *s)
{
    double xi = 2.0 * s->bulk_b1;
    return (s->scale > 0.0 ? s->scale : 1.0) * (sqrt(1.0 + xi * xi) - xi);
}

/* New element mass factors from the present increments dte (which hold
 * the old factors) as *FIXED / *VARIABLE MASS SCALING define them. */
static void mass_scale(pf_form_run *r)
{
    const pf_form_mscale *ms = &r->job->step.ms;
    pf_form_membrane *mb = r->mb;
    double f = stable_factor(&r->job->step), suni = 1.0;
    /* A viscous material's damped increment does not grow as sqrt(s):
     * the factors come from form_viscous.h (sqrt(s) when it has none). */
    for (int e = 0; e < mb->nelem; e++) {
        double tv = mb->matl[mb->sec[e].mat].vtime;
        mb->dte[e] = pf_form_viscous_rescale(mb->dte[e], tv, mb->mscale[e], 1.0); /* unscaled */
        if (ms->dt > 0.0)
            suni = fmax(suni, pf_form_viscous_factor(f * mb->dte[e], f * tv, ms->dt));
    }
    for (int e = 0; e < mb->nelem; e++) {
        double s = 1.0, tv = mb->matl[mb->sec[e].mat].vtime;
        if (ms->factor > 0.0)
            s = ms->factor;
        if (ms->dt > 0.0) {
            double q = pf_form_viscous_factor(f * mb->dte[e], f * tv, ms->dt);
            if (ms->type == PF_MS_UNIFORM)
                s = suni;
            else if (ms->type == PF_MS_NONUNIFORM)
                s = q;
            else
                s = fmax(1.0, q);
        }
        mb->mscale[e] = s;
        mb->dte[e] = pf_form_viscous_rescale(mb->dte[e], tv, 1.0, s);
    }
    lump_masses(r);
}

static int want_mass_scaling(const pf_form_run *r)
{
    const pf_form_mscale *ms = &r->job->step.ms;
    if (ms->kind == PF_MS_FIXED)
        return r->en.inc == 0;
    if (ms->kind == PF_MS_VARIABLE)
        return r->en.inc % (ms->frequency > 0 ? ms->frequency : 1) == 0;
    return 0;
}

/* ---- the increment ---- */

/* The membranes' smallest dte from the blocks' minima where they hold it:
 * the element pass worked them out on each block's core, where this loop
 * on one thread would read every dte again while the others wait. */
static double membrane_dt(const pf_form_run *r, int *elem)
{
    double d = INFINITY;
    if (r->dte_blocks)
        d = pf_form_membrane_stable(r->mb, elem);
    else
        for (int e = 0; e < r->mb->nelem; e++)
            if (r->mb->dte[e] < d)
                d = r->mb->dte[e], *elem = e;
    return d;
}

/* The increment from the stable one ds (element e's): stable or the
 * user's, shortened to land on t_out (the step's end).  -1 when the user's
 * increment is above the stable one. */
static int take_dt(pf_form_run *r, double ds, int e, double t_out, char *err, size_t errlen)
{
    double dt = r->job->step.dt_fixed;
    if (dt > ds) {
        snprintf(err, errlen, "increment %ld, t = %g: the fixed time increment %g is above "
                 "the stable increment %g of element %d: the run would blow up",
                 r->en.inc + 1, r->t, dt, ds, r->mb->mesh->elem_id[e]);
        return -1;
    }
    if (!(dt > 0.0))
        dt = ds;
    /* The rest of the step in equal increments no longer than dt: the step
     * ends exactly, with no sliver of an increment (and no jump in what
     * depends on dt, a penalty stiffness ~ 1 / dt^2) before its end. */
    double rest = t_out - r->t, n = ceil(rest / dt * (1.0 - 1e-9));
    dt = n > 1.0 ? rest / n : rest;
    r->dt = dt;
    r->lands = r->dt == t_out - r->t, r->t_out = t_out;
    return 0;
}

/* ---- the stable increment with shells or ply pairs, on nth threads ---- */

/* Nodes per chunk of the nodal update and of the shells' rotary inertia.
 * A node's internal force, velocity, reaction and position (and rotary
 * inertia) depend on that node alone, and the work of the external forces
 * is kept per degree of freedom (wterm, wrot the rotations') and summed in
 * their order by one thread (add_work): the bits are those of one loop
 * over the nodes for any chunk size and thread count. */
#define NODE_CHUNK 256

/* Shell elements and slave nodes per chunk of the stable increment's
 * largest frequencies: each chunk's largest, then each thread's, then the
 * largest of the threads' (finish_dt), the same for any split. */
#define LAM_CHUNK 512

/* The chunks of size items that n items make, and where chunk c ends. */
static int nchunks(int n, int size)
{
    return (n + size - 1) / size;
}

static int chunk_end(int c, int size, int n)
{
    return (c + 1) * size < n ? (c + 1) * size : n;
}

/* The items of the frequencies' range: the shells' chunks, then each
 * pair's. */
static int lam_items(const pf_form_run *r)
{
    const pf_form_shell *sh = r->job->step.sh;
    const pf_form_plies *pl = r->job->step.pl;
    int n = sh ? nchunks(sh->nel, LAM_CHUNK) : 0;
    for (int q = 0; pl && q < pf_form_plies_npairs(pl); q++)
        n += nchunks(pf_form_plies_nslave(pl, q), LAM_CHUNK);
    return n;
}

/* Item c of that range into w's largest lam or w^2. */
static void lam_item(pf_form_run *r, worker *w, int c)
{
    const pf_form_shell *sh = r->job->step.sh;
    const pf_form_plies *pl = r->job->step.pl;
    int nsh = sh ? nchunks(sh->nel, LAM_CHUNK) : 0;
    if (c < nsh) {
        int e1 = chunk_end(c, LAM_CHUNK, sh->nel);
        double l = pf_form_shell_lam(sh, r->m, c * LAM_CHUNK, e1);
        w->lmax = l > w->lmax ? l : w->lmax;
        return;
    }
    c -= nsh;
    for (int q = 0;; q++) {
        int ns = pf_form_plies_nslave(pl, q), nc = nchunks(ns, LAM_CHUNK);
        if (c < nc) {
            int j1 = chunk_end(c, LAM_CHUNK, ns);
            w->w2 = fmax(w->w2, pf_form_plies_omega2(pl, r->m, q, c * LAM_CHUNK, j1));
            return;
        }
        c -= nc;
    }
}

/* The last thread at the frequencies' meeting: the largest of the
 * threads', the shells' bound added to d_m, then the pairs', and the
 * increment. */
static void finish_dt(void *arg)
{
    pf_form_run *r = arg;
    double lmax = 0.0, w2 = 0.0, d = r->d_m;
    for (int i = 0; i < r->nth; i++) {
        lmax = r->wk[i].lmax > lmax ? r->wk[i].lmax : lmax;
        w2 = fmax(w2, r->wk[i].w2);
    }
    if (r->job->step.sh)     /* rotary inertia, then the shells' frequencies added */
        d = pf_form_shell_stable(lmax, d);
    if (r->job->step.pl)     /* the user interface laws' own penalties */
        d = pf_form_plies_stable(w2, d);
    r->dt_rc = take_dt(r, stable_factor(&r->job->step) * d, r->dm_elem, r->t_out, r->dt_err,
                       sizeof r->dt_err);
}

/* This thread's share of the stable increment (with split_dt): the
 * shells' rotary inertia by chunks of nodes, then, every node's in, the
 * largest frequencies by chunks.  -1 when the increment is refused (the
 * message in dt_err), on every thread. */
static int stable_pass(worker *w)
{
    pf_form_run *r = w->r;
    pf_form_shell *sh = r->job->step.sh;
    if (!r->split_dt)
        return 0;
    for (int c; sh && (c = claim(&r->inertia, w->tid)) >= 0;) {
        int k1 = chunk_end(c, NODE_CHUNK, r->nn);
        pf_form_shell_inertia(sh, r->m, r->d_m, c * NODE_CHUNK, k1);
    }
    if (sh)
        meet(w, NULL);
    w->lmax = w->w2 = 0.0;
    for (int c; (c = claim(&r->lams, w->tid)) >= 0;)
        lam_item(r, w, c);
    meet(w, finish_dt);
    return r->dt_rc;
}

/* The increment: next_dt's on one thread without shells or pairs (the
 * membranes' minima are the blocks'), else the membranes' d_m here and the
 * rest on the threads (stable_pass, after the workers start). */
static int next_dt(pf_form_run *r, double t_out, char *err, size_t errlen)
{
    int e = 0;
    double d = membrane_dt(r, &e);
    if (!r->split_dt)
        return take_dt(r, stable_factor(&r->job->step) * d, e, t_out, err, errlen);
    r->d_m = d, r->dm_elem = e, r->t_out = t_out, r->dt_rc = 0;
    atomic_store(&r->inertia, (unsigned long long)nchunks(r->nn, NODE_CHUNK));
    atomic_store(&r->lams, (unsigned long long)lam_items(r));
    return 0;
}

/* A viscous section's rotations: the dashpot made implicit through mint
 * (form_shell.h), one system over the blank. */
static void rotations_dashpot(pf_form_run *r, double dta, double t0, double t1)
{
    pf_form_shell *sh = r->job->step.sh;
    for (int q = 0; q < 3 * r->nn; q++)
        if (sh->presc[q] >= 0)
            sh->wbc[q] = dof_velocity(r, &r->job->bc[sh->presc[q]], t0, t1);
    pf_form_shell_dashpot(sh, dta);
}

/* The shells' rotational degrees of freedom of the blank's nodes k0 .. k1
 * - 1, updated as the translations: w^{n+1/2}, the reaction moments and
 * their work terms (wrot, summed by add_work). */
static void move_rotations(pf_form_run *r, int k0, int k1, double dta, double t0, double t1)
{
    pf_form_shell *sh = r->job->step.sh;
    for (int k = k0; k < k1; k++)
        for (int i = 0; sh->on[k] && i < 3; i++) {
            int q = 3 * k + i, b = sh->presc[q];
            double wold = sh->w[q], wnew;
            if (b >= 0) {
                wnew = dof_velocity(r, &r->job->bc[b], t0, t1);
                sh->react[q] = sh->I[k] * (wnew - wold) / dta + sh->mint[q];
            } else {
                wnew = wold - dta * sh->mint[q] / sh->I[k];
                sh->react[q] = 0.0;
            }
            r->wrot[q] = sh->react[q] * 0.5 * ((r->en.inc == 0 ? 0.0 : r->dt_prev * wold) +
                                               r->dt * wnew);
            sh->w[q] = wnew;
            sh->rot[q] += r->dt * wnew;
        }
}

/* ---- the nodal update, on nth threads (chunks of nodes claimed from both ends) ---- */

/* f_int of the blank's nodes k0 .. k1 - 1 from the last element pass, each
 * node's contributions in element order. */
static void gather_fint(pf_form_run *r, int k0, int k1)
{
    const int *start = r->mb->mesh->node_elems_start, *slot = r->slot;
    const double *fe = r->mb->fe;
    double *fint = r->fint;
    for (int k = k0; k < k1; k++) {
        double f0 = 0.0, f1 = 0.0, f2 = 0.0;
        for (int j = start[k]; j < start[k + 1]; j++) {
            const double *g = fe + slot[j];
            f0 += g[0], f1 += g[1], f2 += g[2];
        }
        fint[3 * k] = f0, fint[3 * k + 1] = f1, fint[3 * k + 2] = f2;
    }
}

/* The velocity update's step: (dt_{n-1} + dt_n) / 2, dt_0 / 2 at first. */
static double mid_dt(const pf_form_run *r)
{
    return r->en.inc == 0 ? 0.5 * r->dt : 0.5 * (r->dt_prev + r->dt);
}

/* v^{n+1/2}, reactions, x^{n+1} and the work terms of nodes k0 .. k1 - 1
 * (the blank's, then the tools' reference points).  The run's fields are
 * read into locals once: a store through x, v or react could otherwise
 * alias them, and they would be read again for every degree of freedom. */
static void move_nodes(pf_form_run *r, int k0, int k1)
{
    const int first = r->en.inc == 0, nn = r->nn, *presc = r->presc;
    const double dt = r->dt, dtp = r->dt_prev, dta = mid_dt(r);
    const double *fint = r->fint, *m = r->m;
    double *x = r->x, *v = r->v, *react = r->react, *wterm = r->wterm;
    double *fext = r->fext, *fload = r->fload;
    double t0 = r->t, t1 = r->t + dt;
    for (int k = k0; k < k1; k++)
        for (int i = 0; i < 3; i++) {
            int q = 3 * k + i, b = presc[q];
            double fnet = fext[q] - (k < nn ? fint[q] : 0.0), vold = v[q], vnew;
            if (b >= 0) {
                vnew = dof_velocity(r, &r->job->bc[b], t0, t1);
                react[q] = m[k] * (vnew - vold) / dta - fnet;
            } else {
                vnew = vold + dta * fnet / m[k];
                react[q] = 0.0;
            }
            double dxc = 0.5 * ((first ? 0.0 : dtp * vold) + dt * vnew);
            wterm[q] = (fload[q] + react[q]) * dxc;   /* contact is inside the system */
            fext[q] = fload[q] = 0.0;   /* for external_forces: see there */
            v[q] = vnew;
            x[q] += dt * vnew;
        }
}

/* The nodes k0 .. k1 - 1 moved: their forces gathered (the first
 * increment has no element forces yet: f_int = 0), then their translations
 * and, with shells, rotations (a viscous section's after its dashpot, with
 * all of the nodes). */
static void move_chunk(pf_form_run *r, int k0, int k1)
{
    pf_form_shell *sh = r->job->step.sh;
    const int kb = k1 < r->nn ? k1 : r->nn;    /* the blank's nodes of the chunk */
    if (r->en.inc > 0) {
        gather_fint(r, k0, kb);
        if (sh)
            pf_form_shell_gather(sh, r->fint, k0, kb);
    }
    move_nodes(r, k0, k1);
    if (sh) {
        if (sh->drow)
            rotations_dashpot(r, mid_dt(r), r->t, r->t + r->dt);
        move_rotations(r, k0, kb, mid_dt(r), r->t, r->t + r->dt);
    }
}

/* This thread's share of the nodal update.  A viscous section's dashpot
 * spans the blank: with one the main thread moves every node. */
static void pass_nodes(worker *w)
{
    pf_form_run *r = w->r;
    const pf_form_shell *sh = r->job->step.sh;
    const int ntot = r->ntot;
    if (sh && sh->drow) {
        if (w->tid == 0)
            move_chunk(r, 0, ntot);
        return;
    }
    for (int c; (c = claim(&r->chunks, w->tid)) >= 0;) {
        move_chunk(r, c * NODE_CHUNK, chunk_end(c, NODE_CHUNK, ntot));
    }
}

/* After the nodal update, before the element pass (meet's serial part). */
static void advance_clock(void *arg)
{
    pf_form_run *r = arg;
    r->t = r->lands ? r->t_out : r->t + r->dt;
    r->en.inc++;
}

/* A tool with a direction neither prescribed nor fixed: it has a mass. */
static int tool_is_free(const pf_form_run *r, int k)
{
    const int *p = r->presc + 3 * (r->nn + k);
    return p[0] < 0 || p[1] < 0 || p[2] < 0;
}

/* Concentrated loads and contact at the new positions: f_ext^{n+1}, onto
 * the zeros the nodal update left in fext and fload (each node's by the
 * thread that moved it, in its cache, rather than this thread clearing
 * them all); fload gets the loads alone, the same sums. */
static int external_forces(pf_form_run *r, char *err, size_t errlen)
{
    const pf_form_job *j = r->job;
    for (int c = 0; c < j->ncl; c++) {
        const pf_form_cload *cl = &j->cl[c];
        int q = 3 * node_of(r, cl->node, cl->tool) + cl->dof;
        double f = cl->value * pf_form_amp_value(cl->amp, r->t);
        r->fext[q] += f, r->fload[q] += f;
    }
    for (int k = 0; k < r->nt; k++) {
        pf_form_tool *t = &r->tool[k];
        for (int i = 0; i < 3; i++)
            t->offset[i] = r->x[3 * (r->nn + k) + i] - t->ref[i];
        double *tf = r->tool_f + 3 * k;
        if (pf_form_contact_apply(r->contact[k], t, r->nn, r->x, r->v, r->m, r->half_t, r->dt,
                                  r->fext, tf, err, errlen))
            return -1;
        for (int i = 0; i < 3; i++)
            r->fext[3 * (r->nn + k) + i] += tf[i];
    }
    pf_form_plies *pl = j->step.pl;
    return pl ? pf_form_plies_apply(pl, r->x, r->v, r->m, r->dt, r->fext, err, errlen) : 0;
}

static void energies(pf_form_run *r)
{
    pf_form_energy *e = &r->en;
    const pf_form_membrane *mb = r->mb;
    double ke = 0.0, se = 0.0, ae = 0.0, vd = 0.0, fd = 0.0, ce = 0.0;
    for (int k = 0; k < r->ntot; k++)
        for (int i = 0; i < 3; i++)
            ke += 0.5 * r->m[k] * r->v[3 * k + i] * r->v[3 * k + i];
    for (int el = 0; el < mb->nelem; el++) {
        se += mb->wse[el], vd += mb->wvd[el];
        ae += pf_form_membrane_hg_energy(mb, el);
    }
    if (r->job->step.sh) {
        double k, s, a;
        pf_form_shell_energies(r->job->step.sh, &k, &s, &a);
        ke += k, se += s, ae += a;
    }
    for (int k = 0; k < r->nt + (r->job->step.pl != NULL); k++) {
        pf_form_contact_energy c;
        if (k < r->nt)
            pf_form_contact_energies(r->contact[k], &c);
        else
            pf_form_plies_energies(r->job->step.pl, &c);
        fd += c.friction, vd += c.damping, ce += c.elastic;
    }
    e->allke = ke, e->allse = se, e->allae = ae, e->allie = se + ae + ce;
    e->allvd = vd, e->allfd = fd;
    e->etotal = ke + e->allie + vd + fd - e->allwk;
    e->time = r->t, e->dt = r->dt;
}

static int increment(pf_form_run *r, double t_out, char *err, size_t errlen)
{
    if (want_mass_scaling(r))
        mass_scale(r), r->dte_blocks = 0;
    if (next_dt(r, t_out, err, errlen))
        return -1;
    atomic_store(&r->chunks, (unsigned long long)nchunks(r->ntot, NODE_CHUNK));
    atomic_store(&r->unclaimed, (unsigned long long)all_blocks(r));   /* [0, all) */
    meet(&r->wk[0], NULL);      /* the workers start */
    if (stable_pass(&r->wk[0])) {
        snprintf(err, errlen, "%s", r->dt_err);
        return -1;
    }
    pass_nodes(&r->wk[0]);
    meet(&r->wk[0], advance_clock);
    if (element_pass(r, err, errlen))
        return -1;
    r->dte_blocks = r->blocks_all;
    r->dt_prev = r->dt;
    return 0;
}

/* ---- set-up and the step ---- */

static int alloc_run(pf_form_run *r)
{
    size_t n3 = 3 * (size_t)r->ntot + 1;
    double **d[] = {&r->x, &r->v, &r->fint, &r->fext, &r->react, &r->fload, &r->wterm,
                    &r->wrot};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++)
        if (!(*d[i] = calloc(n3, sizeof(double))))
            return -1;
    const pf_form_mesh *m = r->mb->mesh;
    r->m = calloc((size_t)r->ntot + 1, sizeof(double));
    r->half_t = calloc((size_t)r->nn + 1, sizeof(double));
    r->presc = malloc(n3 * sizeof(int));
    r->slot = malloc(((size_t)m->node_elems_start[m->nnode] + 1) * sizeof(int));
    r->contact = calloc((size_t)r->nt + 1, sizeof *r->contact);
    r->tool = calloc((size_t)r->nt + 1, sizeof *r->tool);
    r->tool_f = calloc(3 * (size_t)r->nt + 1, sizeof(double));
    r->wk = calloc((size_t)r->nth, sizeof *r->wk);
    if (!r->m || !r->half_t || !r->presc || !r->slot || !r->contact || !r->tool ||
        !r->tool_f || !r->wk)
        return -1;
    for (int i = 0; i < r->nth; i++) {
        r->wk[i].r = r, r->wk[i].tid = i;
        if (pf_form_membrane_work(r->mb, &r->wk[i].w))
            return -1;
    }
    return 0;
}

static void free_run(pf_form_run *r)
{
    free(r->x), free(r->v), free(r->fint), free(r->fext), free(r->react), free(r->m);
    free(r->fload), free(r->wterm), free(r->wrot);
    free(r->half_t), free(r->presc), free(r->slot), free(r->tool), free(r->tool_f);
    for (int k = 0; r->contact && k < r->nt; k++)
        pf_form_contact_close(r->contact[k]);
    free(r->contact);
    for (int i = 0; r->wk && i < r->nth; i++)
        pf_xblock_free(&r->wk[i].w);
    free(r->wk);
}

/* Where each node finds its share of the element forces. */
static void build_slots(pf_form_run *r)
{
    const pf_form_mesh *m = r->mb->mesh;
    for (int k = 0; k < m->nnode; k++)
        for (int j = m->node_elems_start[k]; j < m->node_elems_start[k + 1]; j++) {
            int e = m->node_elems[j], a = 0;
            while (m->conn[4 * e + a] != k)
                a++;
            r->slot[j] = 12 * e + 3 * a;
        }
}

static int setup_tools(pf_form_run *r, char *err, size_t errlen)
{
    const pf_form_job *j = r->job;
    const pf_form_mesh *m = r->mb->mesh;
    double *area = calloc((size_t)r->nn + 1, sizeof(double));
    if (!area) {
        snprintf(err, errlen, "forming host: out of memory for the nodal areas of %d nodes "
                 "(%zu bytes)", r->nn, ((size_t)r->nn + 1) * sizeof(double));
        return -1;
    }
    for (int e = 0; e < m->nelem; e++) {
        int nen = pf_form_mesh_nen(m, e);
        for (int a = 0; a < nen; a++)
            area[m->conn[4 * e + a]] += r->mb->area0[e] / nen;
    }
    int rc = 0;
    for (int k = 0; rc == 0 && k < r->nt; k++) {
        r->tool[k] = j->tools[k].tool;
        pf_form_law law = j->tools[k].law;
        law.labels = m->node_id, law.area = area;
        rc = pf_form_tool_check(&r->tool[k], err, errlen) ||
             pf_form_contact_check_clear(&r->tool[k], r->nn, r->x, r->half_t, m->node_id, err,
                                         errlen) ||
             pf_form_contact_open(&r->contact[k], r->nn, &law, err, errlen);
        if (rc == 0 && tool_is_free(r, k))  /* its penalty on the two-body masses */
            pf_form_contact_share_mass(r->contact[k], j->tools[k].mass);
        for (int i = 0; i < 3; i++)
            r->x[3 * (r->nn + k) + i] = r->tool[k].ref[i] + r->tool[k].offset[i];
        for (int i = 0; rc == 0 && i < 3; i++)
            if (r->presc[3 * (r->nn + k) + i] < 0 && !(j->tools[k].mass > 0.0)) {
                snprintf(err, errlen, "tool %s: direction %d is neither prescribed (*BOUNDARY) "
                         "nor given a mass (MASS=)", r->tool[k].name, i + 1);
                rc = -1;
            }
    }
    free(area);
    return rc ? -1 : 0;
}

static int setup(pf_form_run *r, char *err, size_t errlen)
{
    const pf_form_job *j = r->job;
    const pf_form_mesh *m = r->mb->mesh;
    if (alloc_run(r)) {
        snprintf(err, errlen, "forming host: out of memory for the state of %d nodes and %d "
                 "tools", r->nn, r->nt);
        return -1;
    }
    memcpy(r->x, m->X, 3 * (size_t)r->nn * sizeof(double));
    for (int e = 0; e < m->nelem; e++)
        for (int a = 0; a < pf_form_mesh_nen(m, e); a++) {
            int k = m->conn[4 * e + a];
            r->half_t[k] = fmax(r->half_t[k], 0.5 * r->mb->sec[e].thickness);
        }
    for (int q = 0; q < 3 * r->ntot; q++)
        r->presc[q] = -1;
    for (int b = 0; b < j->nbc; b++) {
        if (j->bc[b].dof > 2) {     /* a rotation: only shell nodes have them */
            const pf_form_bc *c = &j->bc[b];
            if (j->step.sh && c->node >= 0 && j->step.sh->on[c->node]) {
                int q = 3 * c->node + c->dof - 3;
                j->step.sh->presc[q] = b;
                j->step.sh->w[q] = c->velocity ? c->value * pf_form_amp_value(c->amp, 0.0) : 0.0;
            }
            continue;
        }
        int q = 3 * node_of(r, j->bc[b].node, j->bc[b].tool) + j->bc[b].dof;
        r->presc[q] = b;
        r->v[q] = j->bc[b].velocity ? j->bc[b].value * pf_form_amp_value(j->bc[b].amp, 0.0)
                                    : 0.0;
    }
    build_slots(r);
    int in_blocks = 0;
    for (int b = 0; b < r->mb->nblocks; b++)
        in_blocks += r->mb->blk_n[b];
    r->blocks_all = in_blocks == r->mb->nelem;
    r->mb->bulk_b1 = j->step.bulk_b1;
    pf_form_membrane_init_dt(r->mb);
    lump_masses(r);
    if (setup_tools(r, err, errlen))
        return -1;
    return 0;
}

int pf_form_explicit_run(const pf_form_job *job, char *err, size_t errlen)
{
    pf_form_run r;
    memset(&r, 0, sizeof r);
    r.job = job, r.mb = job->mb, r.nn = job->mb->mesh->nnode, r.nt = job->ntools;
    r.ntot = r.nn + r.nt, r.t_end = job->step.time;
    r.nth = job->step.nthreads > 1 ? job->step.nthreads : 1;
    r.split_dt = job->step.sh || job->step.pl;
    int rc = setup(&r, err, errlen);
    if (rc == 0 && job->step.sh && pf_form_shell_threads(job->step.sh, r.nth)) {
        snprintf(err, errlen, "out of memory for the shells' buffers of %d threads", r.nth);
        rc = -1;
    }
    int started = rc == 0 && start_threads(&r, err, errlen) == 0;
    if (rc == 0 && !started)
        rc = -1;
    if (rc == 0) {
        energies(&r);
        rc = (job->frame && job->frame(job->ctx, &r, 0)) ||
             (job->history && job->history(job->ctx, &r));
        if (rc)
            snprintf(err, errlen, "output failed at t = 0");
    }
    int nf = job->step.field_intervals > 0 ? job->step.field_intervals : 1;
    int nh = job->step.history_intervals > 0 ? job->step.history_intervals : 1;
    /* Outputs at the first increment ending at or after each output time
     * (and at the step's end exactly): the increments are not shortened for
     * them, so what an increment's length changes (a penalty stiffness
     * ~ 1 / dt^2) does not show in the outputs. */
    int kf = 1, kh = 1;
    double tol = 1e-9 * r.t_end;
    while (rc == 0 && r.t < r.t_end) {
        if (job->step.max_increments > 0 && r.en.inc >= job->step.max_increments) {
            snprintf(err, errlen, "t = %g: %ld increments and the step is not over (stable "
                     "increment %g): mass scaling?", r.t, r.en.inc, r.dt);
            rc = -1;
            break;
        }
        if ((rc = increment(&r, r.t_end, err, errlen)) != 0)
            break;
        int hist = 0, frame = 0;
        while (kh <= nh && r.t >= (kh == nh ? r.t_end : kh * (r.t_end / nh)) - tol)
            kh++, hist = 1;
        while (kf <= nf && r.t >= (kf == nf ? r.t_end : kf * (r.t_end / nf)) - tol)
            kf++, frame = 1;
        if (hist || frame)  /* only the outputs read them: not worked out in between */
            energies(&r);
        if (hist && job->history && job->history(job->ctx, &r)) {
            snprintf(err, errlen, "history output failed at t = %g", r.t);
            rc = -1;
        }
        if (rc == 0 && frame && job->frame && job->frame(job->ctx, &r, kf - 1)) {
            snprintf(err, errlen, "field output failed at t = %g", r.t);
            rc = -1;
        }
    }
    stop_threads(&r, started);
    free_run(&r);
    return rc ? -1 : 0;
}

const pf_form_energy *pf_form_run_energy(const pf_form_run *r)
{
    return &r->en;
}

const double *pf_form_run_x(const pf_form_run *r)
{
    return r->x;
}

const double *pf_form_run_reaction(const pf_form_run *r)
{
    return r->react;
}

void pf_form_run_tool(const pf_form_run *r, int k, double u[3], double f[3])
{
    for (int i = 0; i < 3; i++) {
        u[i] = r->tool[k].offset[i];
        f[i] = r->tool_f[3 * k + i];
    }
}

const pf_form_contact *pf_form_run_contact(const pf_form_run *r, int k)
{
    return r->contact[k];
}
