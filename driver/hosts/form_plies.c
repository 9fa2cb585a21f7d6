#include "driver/hosts/form_plies.h"

#include "driver/hosts/abqerr.h"
#include "driver/hosts/form_coulomb.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define INSIDE 1e-10        /* facet parameter tolerance at its edges */
/* The master's extension zone: a node with no facet holding it is taken by
 * the nearest facet whose parameters lie within EXT beyond its edges (0.2 =
 * a tenth of a quadrilateral's side, as the default EXTENSION ZONE of
 * Abaqus/Standard's *CONTACT PAIR).  Why: two plies of one size have their
 * edge nodes over the master's perimeter; a slave node sliding a rounding
 * off it dropped its force and took it back at full overclosure on return,
 * a cycle that pumped energy into a stack squeezed by the holder (two plies
 * between holder and die, punch at rest: ETOTAL 91 N mm after 15 ms; the
 * same with the upper ply 6 mm smaller: 0.0016). */
#define EXT 0.2
#define MAXIT 12            /* Gauss-Newton iterations of the closest point */
#define CELLS 27           /* a facet's box's cells, at most (cover) */
#define JUMP 0.1            /* an overclosure's growth beyond the motion, of the offset */

/* The closest point of a facet: its parameters, shape functions, position,
 * unit normal (the facet's own orientation) and first tangent x_xi. */
typedef struct {
    int e;
    double xi[2], N[4], x[3], n[3], g1[3];
} foot;

/* One pair while the run goes. */
typedef struct {
    const pf_form_ply_pair *def;
    pf_form_law law;
    pf_chost_config user;
    char name[PF_CWORK_NAMELEN];
    pf_cwork w;
    int *slot;              /* slave index of each block slot */
    int ns, nf, side;
    int *snode;             /* slave node indices */
    double *soff, *sarea, *foff, *fbox;
    int nbucket, *bstart, *bitem;
    unsigned *fcell;        /* each facet's buckets (CELLS) and their count, the last hash's */
    unsigned char *fncell;
    double cell, reach;
    /* per slave node */
    foot *ft_at;            /* the facet point of the last apply */
    double *ft, *fn, *h, *s, *stress, *sed, *state;
    double *h0;             /* the overclosure it arrived with not through the face: stress free */
    unsigned char *status;
    double fsum[4];         /* the master's force on the slave ply: normal, tangential (3) */
    double kmax;            /* user law: its stiffness per area, the probe's or the largest
                             * secant seen since */
    pf_form_contact_energy e;
    int inc;
    double time;
} pair_rt;

struct pf_form_plies {
    const pf_form_mesh *m;
    int n;
    pair_rt *p;
    double *xprev;          /* every node's position at the last apply */
};

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

void pf_form_ply_pair_free(pf_form_ply_pair *p)
{
    free(p->se), free(p->me);
    p->se = p->me = NULL;
}

/* ---- the closest point on a facet ---- */

/* Shape functions and their derivatives at xi: the bilinear quadrilateral
 * (corners at xi, eta = +-1) or the linear triangle (xi, eta its area
 * coordinates of nodes 2 and 3). */
static void shape(int nen, const double xi[2], double N[4], double dN[2][4])
{
    if (nen == 3) {
        N[0] = 1.0 - xi[0] - xi[1], N[1] = xi[0], N[2] = xi[1], N[3] = 0.0;
        double d[2][4] = {{-1, 1, 0, 0}, {-1, 0, 1, 0}};
        memcpy(dN, d, sizeof d);
        return;
    }
    /* N_a = (1 + s_a xi)(1 + t_a eta) / 4, s = (-1, 1, 1, -1), t = (-1, -1, 1, 1):
     * the signs written out (1 + -1 x is 1 - x, -0.25 y is -(0.25 y): the
     * same bits as the products with +-1) */
    const double um = 1.0 - xi[0], up = 1.0 + xi[0], vm = 1.0 - xi[1], vp = 1.0 + xi[1];
    N[0] = 0.25 * um * vm, N[1] = 0.25 * up * vm, N[2] = 0.25 * up * vp, N[3] = 0.25 * um * vp;
    dN[0][0] = -0.25 * vm, dN[0][1] = 0.25 * vm, dN[0][2] = 0.25 * vp, dN[0][3] = -0.25 * vp;
    dN[1][0] = -0.25 * um, dN[1][1] = -0.25 * up, dN[1][2] = 0.25 * up, dN[1][3] = 0.25 * um;
}

static int within(int nen, const double xi[2], double tol)
{
    if (nen == 3)
        return xi[0] >= -tol && xi[1] >= -tol && xi[0] + xi[1] <= 1.0 + tol;
    return fabs(xi[0]) <= 1.0 + tol && fabs(xi[1]) <= 1.0 + tol;
}

/* 2: the point lies in the facet; 1: in its extension zone; 0: neither. */
static int inside(int nen, const double xi[2])
{
    return within(nen, xi, INSIDE) ? 2 : within(nen, xi, EXT) ? 1 : 0;
}

/* x(xi) and its tangents x_xi, x_eta from the corners xa (nen of them). */
static void place(int nen, const double xa[4][3], const double N[4], const double dN[2][4],
                  double x[3], double g[2][3])
{
    for (int i = 0; i < 3; i++) {
        double s = 0.0, s0 = 0.0, s1 = 0.0;
        for (int a = 0; a < nen; a++)
            s += N[a] * xa[a][i], s0 += dN[0][a] * xa[a][i], s1 += dN[1][a] * xa[a][i];
        x[i] = s, g[0][i] = s0, g[1][i] = s1;
    }
}

/* place() of a quadrilateral, its loop over the corners unrolled (the
 * same sums in the same order). */
static void place4(const double xa[4][3], const double N[4], const double dN[2][4], double x[3],
                   double g[2][3])
{
    for (int i = 0; i < 3; i++) {
        x[i] = 0.0 + N[0] * xa[0][i] + N[1] * xa[1][i] + N[2] * xa[2][i] + N[3] * xa[3][i];
        g[0][i] = 0.0 + dN[0][0] * xa[0][i] + dN[0][1] * xa[1][i] + dN[0][2] * xa[2][i] +
                  dN[0][3] * xa[3][i];
        g[1][i] = 0.0 + dN[1][0] * xa[0][i] + dN[1][1] * xa[1][i] + dN[1][2] * xa[2][i] +
                  dN[1][3] * xa[3][i];
    }
}

/* Gauss-Newton on (x(xi) - p) . x_J = 0; *f and inside()'s answer.  The
 * corners are read once into locals and the iterates kept there: written
 * through f, every store could alias x, and the corners were read again
 * for every sum of every iteration (the same operations, the same bits). */
static int project(const pf_form_mesh *m, int e, const double *x, const double p[3], foot *f)
{
    const int nen = pf_form_mesh_nen(m, e), *c = m->conn + 4 * e;
    double dN[2][4], g[2][3], xa[4][3], N[4], xf[3];
    double xi[2] = {nen == 3 ? 1.0 / 3.0 : 0.0, nen == 3 ? 1.0 / 3.0 : 0.0};
    for (int a = 0; a < nen; a++)
        for (int i = 0; i < 3; i++)
            xa[a][i] = x[3 * c[a] + i];
    f->e = e;
    for (int it = 0; it < MAXIT; it++) {
        shape(nen, xi, N, dN);
        nen == 4 ? place4(xa, N, dN, xf, g) : place(nen, xa, N, dN, xf, g);
        double r[3] = {xf[0] - p[0], xf[1] - p[1], xf[2] - p[2]};
        double a11 = dot3(g[0], g[0]), a12 = dot3(g[0], g[1]), a22 = dot3(g[1], g[1]);
        double b1 = -dot3(r, g[0]), b2 = -dot3(r, g[1]), det = a11 * a22 - a12 * a12;
        if (!(det > 0.0))
            return 0;
        double d0 = (a22 * b1 - a12 * b2) / det, d1 = (a11 * b2 - a12 * b1) / det;
        xi[0] += d0, xi[1] += d1;
        if (fabs(xi[0]) > 10.0 || fabs(xi[1]) > 10.0)
            return 0;
        if (fabs(d0) + fabs(d1) < 1e-14)
            break;
    }
    shape(nen, xi, f->N, dN);
    nen == 4 ? place4(xa, f->N, dN, f->x, g) : place(nen, xa, f->N, dN, f->x, g);
    f->xi[0] = xi[0], f->xi[1] = xi[1];
    cross3(g[0], g[1], f->n);
    double l = sqrt(dot3(f->n, f->n));
    if (!(l > 0.0))
        return 0;
    for (int i = 0; i < 3; i++)
        f->n[i] /= l, f->g1[i] = g[0][i];
    return inside(nen, f->xi);
}

/* ---- the spatial hash of the master's facets ---- */

static unsigned cell_hash(long i, long j, long k, int nb)
{
    unsigned long h = (unsigned long)i * 73856093ul ^ (unsigned long)j * 19349663ul ^
                      (unsigned long)k * 83492791ul;
    return (unsigned)(h % (unsigned long)nb);
}

static long cell_of(double x, double cell)
{
    return (long)floor(x / cell);
}

/* The facets' boxes at x, grown by reach, and the cell size that puts a box
 * in at most two cells along each axis.  The bounds by comparisons, not
 * fmin / fmax calls: the same values (a NaN coordinate is passed over as
 * they pass it; the sign of a zero bound can differ, and is lost in the
 * growth by reach > 0).  The first facet with a corner not finite, or -1:
 * the comparisons would pass such a corner over and the facet be searched
 * with a NaN in its shape. */
static int boxes(pair_rt *q, const pf_form_mesh *m, const double *x)
{
    double big = 0.0;
    for (int f = 0; f < q->nf; f++) {
        int e = q->def->me[f], nen = pf_form_mesh_nen(m, e);
        double *b = q->fbox + 6 * f;
        for (int i = 0; i < 3; i++)
            b[i] = INFINITY, b[3 + i] = -INFINITY;
        for (int a = 0; a < nen; a++)
            for (int i = 0; i < 3; i++) {
                double xa = x[3 * m->conn[4 * e + a] + i];
                if (!isfinite(xa))
                    return f;
                b[i] = xa < b[i] ? xa : b[i], b[3 + i] = xa > b[3 + i] ? xa : b[3 + i];
            }
        double ext = 0.0;     /* the extension zone: EXT / 2 of the facet's extent */
        for (int i = 0; i < 3; i++) {
            double w = 0.5 * EXT * (b[3 + i] - b[i]);
            ext = w > ext ? w : ext;
        }
        for (int i = 0; i < 3; i++) {
            b[i] -= q->reach + ext, b[3 + i] += q->reach + ext;
            big = b[3 + i] - b[i] > big ? b[3 + i] - b[i] : big;
        }
    }
    q->cell = big;
    return -1;
}

/* The buckets of the cells facet f's box covers, kept for the filing pass
 * (CELLS of them: two cells along each axis, three should the rounding of
 * x / cell put a box as wide as the cell across two borders), and counted.
 * A box that is not finite, or wider than that, is refused (-1) before a
 * cell is filed: a NaN corner would make the cell range (long) NaN and the
 * loops run for ever or past CELLS. */
static int cover(pair_rt *q, int f)
{
    const double *b = q->fbox + 6 * f;
    unsigned *cells = q->fcell + CELLS * (size_t)f;
    long lo[3], hi[3];
    int n = 0;
    for (int i = 0; i < 3; i++) {
        const double l = floor(b[i] / q->cell), h = floor(b[3 + i] / q->cell);
        if (!(l >= -1e15 && h <= 1e15 && h - l <= 2.0 && h >= l))
            return -1;
        lo[i] = (long)l, hi[i] = (long)h;
    }
    for (long i = lo[0]; i <= hi[0]; i++)
        for (long j = lo[1]; j <= hi[1]; j++)
            for (long k = lo[2]; k <= hi[2]; k++) {
                unsigned h = cell_hash(i, j, k, q->nbucket);
                cells[n++] = h;
                q->bstart[h + 1]++;
            }
    q->fncell[f] = (unsigned char)n;
    return 0;
}

/* The hash of the master's facets at x; -1 and the culprit in err when a
 * facet cannot be hashed (a corner not finite, or so far out that its
 * cells overflow a long). */
static int build_hash(pair_rt *q, const pf_form_mesh *m, const double *x, char *err,
                      size_t errlen)
{
    int bad = boxes(q, m, x);
    memset(q->bstart, 0, ((size_t)q->nbucket + 1) * sizeof(int));
    for (int f = 0; f < q->nf && bad < 0; f++)
        if (cover(q, f))
            bad = f;
    if (bad >= 0) {
        snprintf(err, errlen, "%s: contact pair %s, %s: element %d of %s has a corner that "
                 "is not finite or too far out to hash", q->def->where, q->def->slave,
                 q->def->master, m->elem_id[q->def->me[bad]], q->def->master);
        return -1;
    }
    for (int h = 0; h < q->nbucket; h++)
        q->bstart[h + 1] += q->bstart[h];
    int *next = q->bstart + q->nbucket + 1;     /* a second row, the fill cursor */
    memcpy(next, q->bstart, (size_t)q->nbucket * sizeof(int));
    for (int f = 0; f < q->nf; f++)
        for (int c = 0; c < q->fncell[f]; c++)
            q->bitem[next[q->fcell[CELLS * (size_t)f + c]]++] = f;
    return 0;
}

/* The facet nearest to p (in |d|, the lowest index on a tie) among those
 * whose box holds p and that hold p, or else the farthest on the slave's
 * side (the largest side d; |d| before the side is known) among those
 * whose extension zone holds it; 1 and *best, or 0.
 * Why the farthest: a node over a convex kink of the master (a ply bent
 * over the die's edge or a wrinkle's crest, seen from the slave) lies in
 * no facet, in the extension zones of both, and each facet's d falls
 * short of the distance to the kink.  Where it leaves facet A's interior,
 * d_A >= d_B: the largest d is continuous there, the nearest jumped
 * by about 2 d theta^2 (theta the kink's half angle) into a compressed
 * penalty, an energy gain every time a vibrating node crossed the border.
 * On the [0/90]s UD hemisphere of docs/forming.md (8 x 8 per ply, the
 * plies alone, no shells) the interface gave the plies 7.6 N mm more than
 * it took by 5,000 increments, and ETOTAL reached the order of ALLWK by
 * 8 mm; now 0.2 % of ALLWK to 13.75 mm, with the shells.  Signed: of a
 * node touching one extrapolated facet (d = +off) and through another (d
 * = -off, a warped facet's corner zone) |d| cannot tell. */
static int find_foot(const pair_rt *q, const pf_form_mesh *m, const double *x,
                     const double p[3], foot *best)
{
    unsigned h = cell_hash(cell_of(p[0], q->cell), cell_of(p[1], q->cell),
                           cell_of(p[2], q->cell), q->nbucket);
    double dbest = 0.0;
    int found = 0;      /* the best's inside() */
    for (int j = q->bstart[h]; j < q->bstart[h + 1]; j++) {
        int f = q->bitem[j];
        const double *b = q->fbox + 6 * f;
        if (p[0] < b[0] || p[0] > b[3] || p[1] < b[1] || p[1] > b[4] || p[2] < b[2] ||
            p[2] > b[5])
            continue;
        foot t;
        int in = project(m, q->def->me[f], x, p, &t);
        if (in < found || in == 0)
            continue;
        double d[3] = {p[0] - t.x[0], p[1] - t.x[1], p[2] - t.x[2]}, sd = dot3(d, t.n);
        double ad = in == 2 || q->side == 0 ? fabs(sd) : q->side * sd;
        /* the buckets hold the facets in ascending order: ties keep the lowest */
        if (in > found || (in == 2 ? ad < dbest : ad > dbest)) {
            dbest = ad, *best = t, best->e = f;     /* e: the facet's index in the pair */
            found = in;
        }
    }
    return found > 0;
}

/* ---- opening: the slave nodes, offsets, areas, buffers ---- */

static int alloc_pair(pair_rt *q, int nsv)
{
    size_t n = (size_t)q->ns + 1, nf = (size_t)q->nf + 1;
    int cap = q->law.nblock > 0 ? q->law.nblock : PF_FORM_CONTACT_NBLOCK;
    q->nbucket = 2 * q->nf + 1;
    q->soff = calloc(n, sizeof(double)), q->sarea = calloc(n, sizeof(double));
    q->foff = calloc(nf, sizeof(double)), q->fbox = calloc(6 * nf, sizeof(double));
    q->bstart = calloc(2 * (size_t)q->nbucket + 2, sizeof(int));
    q->bitem = calloc(CELLS * nf, sizeof(int));
    q->fcell = calloc(CELLS * nf, sizeof(unsigned)), q->fncell = calloc(nf, 1);
    q->ft_at = calloc(n, sizeof *q->ft_at);
    q->ft = calloc(3 * n, sizeof(double)), q->fn = calloc(n, sizeof(double));
    q->h = calloc(n, sizeof(double)), q->s = calloc(2 * n, sizeof(double));
    q->h0 = calloc(n, sizeof(double));
    q->stress = calloc(3 * n, sizeof(double)), q->sed = calloc(n, sizeof(double));
    q->state = calloc(n * (size_t)nsv + 1, sizeof(double));
    q->status = calloc(n, 1), q->slot = calloc((size_t)cap, sizeof(int));
    return q->soff && q->sarea && q->foff && q->fbox && q->bstart && q->bitem && q->fcell &&
           q->fncell && q->ft_at &&
           q->ft && q->fn && q->h && q->s && q->h0 && q->stress && q->sed && q->state &&
           q->status && q->slot && pf_cwork_alloc(&q->w, cap, 3, nsv);
}

static void free_pair(pair_rt *q)
{
    free(q->snode), free(q->soff), free(q->sarea), free(q->foff), free(q->fbox);
    free(q->bstart), free(q->bitem), free(q->fcell), free(q->fncell), free(q->ft_at);
    free(q->ft), free(q->fn), free(q->h);
    free(q->s), free(q->h0), free(q->stress), free(q->sed), free(q->state), free(q->status);
    free(q->slot);
    pf_cwork_free(&q->w);
}

/* The slave ply's nodes (in node order), their half thicknesses and areas;
 * the master facets' half thicknesses. */
static int slave_nodes(pair_rt *q, const pf_form_membrane *mb, int *mark)
{
    const pf_form_mesh *m = mb->mesh;
    const pf_form_ply_pair *d = q->def;
    for (int k = 0; k < m->nnode; k++)
        mark[k] = -1;
    for (int i = 0; i < d->nse; i++)
        for (int a = 0; a < pf_form_mesh_nen(m, d->se[i]); a++)
            mark[m->conn[4 * d->se[i] + a]] = 0;
    q->ns = 0;
    for (int k = 0; k < m->nnode; k++)
        if (mark[k] == 0)
            mark[k] = q->ns++;
    q->nf = d->nme;
    if (!(q->snode = malloc(((size_t)q->ns + 1) * sizeof(int))) ||
        !alloc_pair(q, q->law.kind == PF_FORM_LAW_USER ? q->law.user.nstatev : 0))
        return 0;
    for (int k = 0; k < m->nnode; k++)
        if (mark[k] >= 0)
            q->snode[mark[k]] = k;
    for (int i = 0; i < d->nse; i++) {
        int e = d->se[i], nen = pf_form_mesh_nen(m, e);
        for (int a = 0; a < nen; a++) {
            int j = mark[m->conn[4 * e + a]];
            q->soff[j] = fmax(q->soff[j], 0.5 * mb->sec[e].thickness);
            q->sarea[j] += mb->area0[e] / nen;
        }
    }
    double smax = 0.0, fmax_ = 0.0;
    for (int j = 0; j < q->ns; j++)
        smax = fmax(smax, q->soff[j]);
    for (int f = 0; f < q->nf; f++)
        fmax_ = fmax(fmax_, q->foff[f] = 0.5 * mb->sec[d->me[f]].thickness);
    q->reach = 2.0 * (smax + fmax_);
    return 1;
}

static int check_pair_law(const pf_form_ply_pair *d, char *err, size_t errlen)
{
    const pf_form_law *l = &d->law;
    if (d->nse < 1 || d->nme < 1)
        snprintf(err, errlen, "%s: contact pair %s, %s has an empty surface", d->where,
                 d->slave, d->master);
    else if (l->kind == PF_FORM_LAW_USER &&
             (l->user.entry != PF_CENTRY_VUINTERACTION || !l->user.vuinteraction))
        snprintf(err, errlen, "%s: contact pair %s, %s: a user law between plies needs a "
                 "bound vuinteraction_", d->where, d->slave, d->master);
    else if (l->kind == PF_FORM_LAW_COULOMB && !(l->mu >= 0.0))
        snprintf(err, errlen, "%s: friction coefficient %g must be >= 0", d->where, l->mu);
    else if (!(l->damping >= 0.0 && l->damping < 1.0))
        snprintf(err, errlen, "%s: contact damping %g must be in [0, 1)", d->where,
                 l->damping);
    else
        return 0;
    return -1;
}

/* Slave node j's facet point at x and its signed distance (along the
 * facet's own normal); 0 when no facet is in reach. */
static int node_foot(const pair_rt *q, const pf_form_mesh *m, const double *x, int j, foot *f,
                     double *dist)
{
    const double *p = x + 3 * q->snode[j];
    if (!find_foot(q, m, x, p, f))
        return 0;
    double r[3] = {p[0] - f->x[0], p[1] - f->x[1], p[2] - f->x[2]};
    *dist = dot3(r, f->n);
    return 1;
}

/* At the start: the side of the master the slave is on (the face given, or
 * the side most of its nodes in reach lie on) and no node closer than the
 * offsets.  With no node in reach the side is taken at the first touch. */
static int check_start(pair_rt *q, const pf_form_mesh *m, char *err, size_t errlen)
{
    const pf_form_ply_pair *d = q->def;
    foot f;
    double dist, sum = 0.0;
    if (build_hash(q, m, m->X, err, errlen))
        return -1;
    for (int j = 0; q->side == 0 && j < q->ns; j++)
        if (node_foot(q, m, m->X, j, &f, &dist))
            sum += dist > 0.0 ? 1.0 : dist < 0.0 ? -1.0 : 0.0;
    if (q->side == 0)
        q->side = sum > 0.0 ? 1 : sum < 0.0 ? -1 : 0;
    for (int j = 0; j < q->ns; j++) {
        q->h[j] = NAN;
        if (!node_foot(q, m, m->X, j, &f, &dist))
            continue;
        double off = q->soff[j] + q->foff[f.e], side = q->side ? q->side : 1.0;
        q->h[j] = off - side * dist;
        if (q->h[j] > 1e-9 * off) {
            snprintf(err, errlen, "%s: the plies start interpenetrating: node %d of surface %s "
                     "is %g from the mid-surface of %s (element %d), closer than the offset "
                     "(t1 + t2)/2 = %g: overlap %g", d->where, m->node_id[q->snode[j]],
                     d->slave, side * dist, d->master, m->elem_id[d->me[f.e]], off, q->h[j]);
            return -1;
        }
    }
    return 0;
}

/* The user law's stiffness before any contact: one call at a small
 * overclosure h and slip h along t1 (a fresh state, then dropped), k =
 * max(p / h, |tau| / h), so the first touch already has its increment. */
static int probe(pair_rt *q, char *err, size_t errlen)
{
    pf_cwork *w = &q->w;
    const double h = 1e-6 * q->reach;
    static const double dc[9] = {0, 0, 1, 1, 0, 0, 0, 1, 0};
    memset(w->state, 0, (size_t)q->user.nstatev * sizeof(double));
    memcpy(w->dircos, dc, sizeof dc);
    for (int r = 0; r < 3; r++)
        w->stress[r] = 0.0, w->rdisp[r] = w->drdisp[r] = r < 2 ? h : 0.0;
    w->sed[0] = 0.0, w->area[0] = 1.0, w->ids[0] = 0;
    pf_cwork_call(&q->user, w, q->name, 1, 0, 0.0, 1.0);
    const double *st = w->stress;
    q->kmax = fmax(st[0], sqrt(st[1] * st[1] + st[2] * st[2])) / h;
    if (pf_abqerr_failed() || !(q->kmax > 0.0) || !isfinite(q->kmax)) {
        snprintf(err, errlen, "%s: contact pair %s, %s: %s at an overclosure of %g shows no "
                 "stiffness for the stable increment (pressure %g, shear %g, %g)%s%s",
                 q->def->where, q->def->slave, q->def->master, pf_centry_name(q->user.entry), h,
                 st[0], st[1], st[2], pf_abqerr_failed() ? ": " : "",
                 pf_abqerr_failed() ? pf_abqerr_message() : "");
        return -1;
    }
    return 0;
}

static int open_pair(pair_rt *q, const pf_form_membrane *mb, const pf_form_ply_pair *d, int *mark,
                     char *err, size_t errlen)
{
    q->def = d, q->law = d->law, q->side = d->side;
    if (q->law.scale_penalty == 0.0)
        q->law.scale_penalty = 1.0;
    if (check_pair_law(d, err, errlen))
        return -1;
    if (!slave_nodes(q, mb, mark)) {
        snprintf(err, errlen, "%s: out of memory for contact pair %s, %s", d->where, d->slave,
                 d->master);
        return -1;
    }
    q->user = d->law.user;
    q->user.ndir = 3, q->user.ntemp = 0, q->user.nblock = q->w.cap;
    for (int j = 0; j < q->ns; j++)
        q->ft_at[j].e = -1;
    if (q->law.kind == PF_FORM_LAW_USER) {
        pf_cwork_name(q->name, d->law.user.interaction);
        if (probe(q, err, errlen))
            return -1;
    }
    return check_start(q, mb->mesh, err, errlen);
}

int pf_form_plies_open(pf_form_plies **out, const pf_form_membrane *mb,
                       const pf_form_ply_pair *pairs, int npairs, char *err, size_t errlen)
{
    const pf_form_mesh *m = mb->mesh;
    pf_form_plies *p = calloc(1, sizeof *p);
    int *mark = malloc(((size_t)m->nnode + 1) * sizeof(int));
    *out = NULL;
    if (p)
        p->m = m, p->p = calloc((size_t)npairs + 1, sizeof *p->p);
    if (p && p->p)
        p->xprev = malloc((3 * (size_t)m->nnode + 1) * sizeof(double));
    if (!p || !p->p || !p->xprev || !mark) {
        free(mark);
        pf_form_plies_close(p);
        snprintf(err, errlen, "out of memory for %d ply contact pairs", npairs);
        return -1;
    }
    memcpy(p->xprev, m->X, 3 * (size_t)m->nnode * sizeof(double));
    int rc = 0;
    for (int k = 0; rc == 0 && k < npairs; k++, p->n++)
        rc = open_pair(&p->p[k], mb, &pairs[k], mark, err, errlen);
    free(mark);
    if (rc) {
        pf_form_plies_close(p);
        return -1;
    }
    *out = p;
    return 0;
}

void pf_form_plies_close(pf_form_plies *p)
{
    if (!p)
        return;
    for (int k = 0; p->p && k < p->n; k++)
        free_pair(&p->p[k]);
    free(p->p), free(p->xprev), free(p);
}

/* ---- one increment ---- */

/* What an increment gives every node of a pair. */
typedef struct {
    const pf_form_mesh *m;
    const double *x, *v, *mass, *xprev;
    double dt, *f;
} step;

/* The slave node's force F and -N_a F on the facet's nodes. */
static void push(const step *s, const pair_rt *q, int j, const foot *ft, const double F[3])
{
    const int e = q->def->me[ft->e], nen = pf_form_mesh_nen(s->m, e), k = q->snode[j];
    for (int i = 0; i < 3; i++) {
        s->f[3 * k + i] += F[i];
        for (int a = 0; a < nen; a++)
            s->f[3 * s->m->conn[4 * e + a] + i] -= ft->N[a] * F[i];
    }
}

/* The motion of a slave node relative to its facet point: over the
 * increment (dx) and now (dv), and the two-body mass M.  Worked out once a
 * node and increment, for the arrival test and then the law. */
typedef struct {
    double dx[3], dv[3], M;
} motion;

static motion relative(const step *s, const pair_rt *q, int j, const foot *ft)
{
    const int e = q->def->me[ft->e], nen = pf_form_mesh_nen(s->m, e), k = q->snode[j];
    motion r;
    double mm = 0.0, *dx = r.dx, *dv = r.dv;
    for (int i = 0; i < 3; i++) {
        dx[i] = s->x[3 * k + i] - s->xprev[3 * k + i];
        dv[i] = s->v[3 * k + i];
    }
    for (int a = 0; a < nen; a++) {
        int b = s->m->conn[4 * e + a];
        mm += ft->N[a] * s->mass[b];
        for (int i = 0; i < 3; i++) {
            dx[i] -= ft->N[a] * (s->x[3 * b + i] - s->xprev[3 * b + i]);
            dv[i] -= ft->N[a] * s->v[3 * b + i];
        }
    }
    double ms = s->mass[k];
    r.M = ms * mm / (ms + mm);
    return r;
}

static void open_node(pair_rt *q, int j)
{
    q->fn[j] = 0.0;
    for (int i = 0; i < 3; i++)
        q->ft[3 * j + i] = q->stress[3 * j + i] = 0.0;
    q->sed[j] = 0.0;
    q->status[j] = PF_FORM_OPEN;
}

/* The host's penalty, normal damping and Coulomb friction at node j, whose
 * overclosure h > 0 along n. */
static int coulomb(pair_rt *q, const step *s, int j, const foot *ft, const motion *r,
                   const double n[3], double h, char *err, size_t errlen)
{
    const double *dx = r->dx, *dv = r->dv, M = r->M;
    if (!(M > 0.0)) {
        snprintf(err, errlen, "%s: node %d: two-body mass %g must be > 0", q->def->where,
                 s->m->node_id[q->snode[j]], M);
        return -1;
    }
    double kn = PF_FORM_CONTACT_ALPHA * q->law.scale_penalty * M / (s->dt * s->dt);
    double vn = dot3(dv, n), dn = dot3(dx, n), spring = kn * h;
    double fn = fmax(0.0, spring - 2.0 * q->law.damping * sqrt(kn * M) * vn);
    double *t = q->ft + 3 * j, ds[3], mag;
    q->e.damping -= (fn - spring) * vn * s->dt;
    for (int i = 0; i < 3; i++)
        ds[i] = dx[i] - dn * n[i];
    q->status[j] = pf_form_coulomb(t, n, ds, kn, q->law.mu * fn, &q->e.friction, &mag)
                       ? PF_FORM_SLIP
                       : PF_FORM_STICK;
    q->e.elastic += 0.5 * spring * h + 0.5 * mag * mag / kn;
    q->fn[j] = fn;
    double F[3] = {fn * n[0] + t[0], fn * n[1] + t[1], fn * n[2] + t[2]};
    push(s, q, j, ft, F);
    return 0;
}

/* Block slot i <- slave node j, as the contact-point host stages
 * vuinteraction_: rdisp = (h, s1, s2), drdisp their increments, dircos
 * columns (n, t1, t2), the last stress and sed, the state. */
static void stage(pair_rt *q, const step *s, int i, int j, const foot *ft, const double dx[3],
                  const double n[3], double h)
{
    pf_cwork *w = &q->w;
    const int nsv = q->user.nstatev, e = q->def->me[ft->e], nen = pf_form_mesh_nen(s->m, e);
    double t1[3], t2[3], g = dot3(ft->g1, n);
    for (int r = 0; r < 3; r++)
        t1[r] = ft->g1[r] - g * n[r];
    double l = sqrt(dot3(t1, t1)), dn = dot3(dx, n), ds[3];
    for (int r = 0; r < 3; r++)
        t1[r] /= l, ds[r] = dx[r] - dn * n[r];
    cross3(n, t1, t2);
    double d1 = dot3(ds, t1), d2 = dot3(ds, t2), *dc = w->dircos + 9 * (size_t)i;
    w->rdisp[3 * i] = h, w->rdisp[3 * i + 1] = q->s[2 * j] + d1;
    w->rdisp[3 * i + 2] = q->s[2 * j + 1] + d2;
    w->drdisp[3 * i] = isnan(q->h[j]) ? 0.0 : h - q->h[j];
    w->drdisp[3 * i + 1] = d1, w->drdisp[3 * i + 2] = d2;
    for (int r = 0; r < 3; r++)
        dc[r] = n[r], dc[r + 3] = t1[r], dc[r + 6] = t2[r], w->stress[3 * i + r] = q->stress[3 * j + r];
    w->sed[i] = q->sed[j];
    w->area[i] = q->sarea[j];
    w->ids[i] = s->m->node_id[q->snode[j]];
    for (int a = 0; a < PF_CWORK_NNODMST; a++) {
        w->ids[w->cap + i * PF_CWORK_NNODMST + a] = a < nen ? s->m->node_id[s->m->conn[4 * e + a]] : 0;
        w->shape[i * PF_CWORK_NNODMST + a] = ft->N[a];
    }
    memcpy(w->state + (size_t)i * nsv, q->state + (size_t)j * nsv, (size_t)nsv * sizeof(double));
    q->ft_at[j] = *ft;
    q->slot[i] = j;
}

/* Takes slot i's answer back: forces, state, energies, the stiffness seen. */
static int unstage(pair_rt *q, const step *s, int i, char *err, size_t errlen)
{
    const pf_cwork *w = &q->w;
    const int j = q->slot[i], nsv = q->user.nstatev;
    const double *dc = w->dircos + 9 * (size_t)i, *st = w->stress + 3 * i, A = q->sarea[j];
    double F[3];
    for (int r = 0; r < 3; r++) {
        q->ft[3 * j + r] = A * (st[1] * dc[r + 3] + st[2] * dc[r + 6]);
        F[r] = A * st[0] * dc[r] + q->ft[3 * j + r];
    }
    if (!isfinite(dot3(F, F)) || !isfinite(w->sed[i]) || !isfinite(w->sfd[i])) {
        snprintf(err, errlen, "%s: node %d: %s returned a non-finite traction or energy",
                 q->def->where, w->ids[i], pf_centry_name(q->user.entry));
        return -1;
    }
    /* The normal secant above the probe's overclosure (below it p / h is
     * rounding); the tangential stiffness is the probe's (a secant of the
     * traction in a turning tangent basis over a small slip is noise). */
    double h = w->rdisp[3 * i];
    if (h > 1e-6 * q->reach)
        q->kmax = fmax(q->kmax, st[0] / h);
    q->fn[j] = A * st[0];
    q->h[j] = h, q->s[2 * j] = w->rdisp[3 * i + 1], q->s[2 * j + 1] = w->rdisp[3 * i + 2];
    memcpy(q->stress + 3 * j, st, 3 * sizeof(double));
    q->sed[j] = w->sed[i];
    memcpy(q->state + (size_t)j * nsv, w->state + (size_t)i * nsv, (size_t)nsv * sizeof(double));
    q->e.elastic += A * w->sed[i];
    q->e.friction += A * w->sfd[i];
    q->status[j] = st[0] != 0.0 || st[1] != 0.0 || st[2] != 0.0 ? PF_FORM_CLOSED : PF_FORM_OPEN;
    push(s, q, j, &q->ft_at[j], F);
    return 0;
}

static int flush(pair_rt *q, const step *s, int nb, char *err, size_t errlen)
{
    if (nb == 0)
        return 0;
    pf_cwork_call(&q->user, &q->w, q->name, nb, q->inc, q->time, s->dt);
    if (pf_abqerr_failed()) {
        snprintf(err, errlen, "%s: contact pair %s, %s, nodes %d..%d: %s", q->def->where,
                 q->def->slave, q->def->master, q->w.ids[0], q->w.ids[nb - 1],
                 pf_abqerr_message());
        return -1;
    }
    for (int i = 0; i < nb; i++)
        if (unstage(q, s, i, err, errlen))
            return -1;
    return 0;
}

/* Node j's overclosure h (raw, along n) less what it arrived with not
 * through the master's face, h0, which is stress free: an overclosure that
 * appears in one increment beyond the node's relative normal motion
 * |dx . n| (and JUMP of the offset off for the facets' own turning) came
 * from a change of facet (a fold's far side, a warped facet's corner
 * zone) or round the rim (no facet the increment before); h0 then falls
 * with h, so the node parts stress free, and further overclosure is
 * resisted as usual.  Why: on the UD hemisphere of docs/forming.md a
 * slave edge node that had sunk below the master's plane off its rim came
 * back into the extension zone 0.67 mm overclosed (16 x 16, [45/0/-45],
 * 13.5 mm: PF_FRIC's spring held 175 N mm from nothing at once), and on
 * 8 x 8 an edge node switched to a fold's facet 1.32 mm overclosed (2,724
 * N mm).  Through the face a node comes from a facet found with h <= 0
 * (the facets' boxes are grown by reach = twice the offsets, so out of
 * reach in z is h <= -off, not NaN) and h grows by its motion. */
static double arrival(pair_rt *q, int j, const double dx[3], const double n[3], double h,
                      double off)
{
    double hp = isnan(q->h[j]) ? 0.0 : fmax(q->h[j] + q->h0[j], 0.0);
    if (isnan(q->h[j]))
        q->h0[j] = 0.0;
    if (h > 0.0 && h - hp > JUMP * off + fabs(dot3(dx, n)))
        q->h0[j] += h - hp;
    q->h0[j] = fmin(q->h0[j], fmax(h, 0.0));
    return h - q->h0[j];
}

/* Slave node j: its facet, side, overclosure; then the law.  *nb counts
 * the user law's staged slots. */
static int node_apply(pair_rt *q, const step *s, int j, int *nb, char *err, size_t errlen)
{
    foot ft;
    double dist;
    const double *p = s->x + 3 * q->snode[j];
    if (!isfinite(p[0] + p[1] + p[2])) {
        snprintf(err, errlen, "%s: contact pair %s, %s: node %d of %s is not at a finite "
                 "position", q->def->where, q->def->slave, q->def->master,
                 s->m->node_id[q->snode[j]], q->def->slave);
        return -1;
    }
    if (!node_foot(q, s->m, s->x, j, &ft, &dist)) {
        open_node(q, j);
        q->h[j] = NAN;
        return 0;
    }
    if (q->side == 0)
        q->side = dist < 0.0 ? -1 : 1;
    double n[3], off = q->soff[j] + q->foff[ft.e];
    for (int r = 0; r < 3; r++)
        n[r] = q->side * ft.n[r];
    motion r = relative(s, q, j, &ft);
    double h = arrival(q, j, r.dx, n, off - q->side * dist, off);
    if (q->law.kind == PF_FORM_LAW_COULOMB) {
        q->ft_at[j] = ft;
        if (h <= 0.0)
            open_node(q, j);
        q->h[j] = h;
        return h > 0.0 ? coulomb(q, s, j, &ft, &r, n, h, err, errlen) : 0;
    }
    if (h <= -off) {    /* out of reach: not handed to the law */
        open_node(q, j);
        q->h[j] = h;
        return 0;
    }
    stage(q, s, (*nb)++, j, &ft, r.dx, n, h);
    if (*nb < q->w.cap)
        return 0;
    int rc = flush(q, s, *nb, err, errlen);
    *nb = 0;
    return rc;
}

static int pair_apply(pair_rt *q, const step *s, char *err, size_t errlen)
{
    if (!(s->dt > 0.0) || !isfinite(s->dt)) {
        snprintf(err, errlen, "%s: time increment %g must be > 0", q->def->where, s->dt);
        return -1;
    }
    q->inc++, q->time += s->dt;
    q->e.elastic = 0.0;
    if (build_hash(q, s->m, s->x, err, errlen))
        return -1;
    int nb = 0;
    for (int j = 0; j < q->ns; j++)
        if (node_apply(q, s, j, &nb, err, errlen))
            return -1;
    if (flush(q, s, nb, err, errlen))
        return -1;
    memset(q->fsum, 0, sizeof q->fsum);
    for (int j = 0; j < q->ns; j++) {
        q->fsum[0] += q->fn[j];
        for (int r = 0; r < 3; r++)
            q->fsum[1 + r] += q->ft[3 * j + r];
    }
    return 0;
}

int pf_form_plies_apply(pf_form_plies *p, const double *x, const double *v, const double *mass,
                        double dt, double *f, char *err, size_t errlen)
{
    step s = {p->m, x, v, mass, p->xprev, dt, f};
    for (int k = 0; k < p->n; k++)
        if (pair_apply(&p->p[k], &s, err, errlen))
            return -1;
    memcpy(p->xprev, x, 3 * (size_t)p->m->nnode * sizeof(double));
    return 0;
}

/* The largest k A / M of the slave nodes j0 .. j1 - 1 of pair q: M the
 * two-body mass with the facet of the last apply, or half the node's mass
 * before one. */
double pf_form_plies_omega2(const pf_form_plies *p, const double *mass, int qi, int j0, int j1)
{
    const pair_rt *q = &p->p[qi];
    const pf_form_mesh *m = p->m;
    double w2 = 0.0;
    for (int j = j0; q->kmax > 0.0 && j < j1; j++) {
        double ms = mass[q->snode[j]], mm = ms;
        if (q->ft_at[j].e >= 0) {
            int e = q->def->me[q->ft_at[j].e];
            mm = 0.0;
            for (int a = 0; a < pf_form_mesh_nen(m, e); a++)
                mm += q->ft_at[j].N[a] * mass[m->conn[4 * e + a]];
        }
        w2 = fmax(w2, q->kmax * q->sarea[j] * (ms + mm) / (ms * mm));
    }
    return w2;
}

double pf_form_plies_stable(double w2, double d)
{
    return w2 > 0.0 ? 1.0 / sqrt(1.0 / (d * d) + 0.25 * w2) : d;
}

void pf_form_plies_energies(const pf_form_plies *p, pf_form_contact_energy *e)
{
    memset(e, 0, sizeof *e);
    for (int k = 0; k < p->n; k++)
        e->friction += p->p[k].e.friction, e->damping += p->p[k].e.damping,
            e->elastic += p->p[k].e.elastic;
}

/* ---- output ---- */

int pf_form_plies_npairs(const pf_form_plies *p)
{
    return p->n;
}

int pf_form_plies_nslave(const pf_form_plies *p, int q)
{
    return p->p[q].ns;
}

int pf_form_plies_slave_node(const pf_form_plies *p, int q, int k)
{
    return p->p[q].snode[k];
}

double pf_form_plies_cpress(const pf_form_plies *p, int q, int k)
{
    return p->p[q].fn[k] / p->p[q].sarea[k];
}

void pf_form_plies_cshear(const pf_form_plies *p, int q, int k, double tau[3])
{
    for (int r = 0; r < 3; r++)
        tau[r] = p->p[q].ft[3 * k + r] / p->p[q].sarea[k];
}

pf_form_status pf_form_plies_status(const pf_form_plies *p, int q, int k)
{
    return (pf_form_status)p->p[q].status[k];
}

void pf_form_plies_force(const pf_form_plies *p, int q, double *normal, double shear[3])
{
    *normal = p->p[q].fsum[0];
    memcpy(shear, p->p[q].fsum + 1, 3 * sizeof(double));
}

void pf_form_plies_add_cpress(const pf_form_plies *p, double *cpress)
{
    for (int q = 0; q < p->n; q++)
        for (int k = 0; k < p->p[q].ns; k++)
            cpress[p->p[q].snode[k]] += pf_form_plies_cpress(p, q, k);
}
