/* The contract between the VUMAT adapter (vumat.c, the only code that knows
 * the Abaqus/Explicit layout) and the material kernels it dispatches to.
 *
 * A kernel sees one material point as plain doubles in the Green-Naghdi
 * corotational basis, symmetric tensors in the order 11, 22, 33, 12, 23, 31
 * with tensor shear, full 3x3 row-major F and U (or a chunk of eight
 * plane-stress points, pf_xchunk).  It never sees nblock, column-major
 * arrays, float or the material name. */
#ifndef PF_LAWS_MEMBRANE_XLAW_H
#define PF_LAWS_MEMBRANE_XLAW_H

#include "core/props.h"
#include "core/status.h"

#include <stddef.h>

#define PF_XLAW_MAX_STATEV 64
#define PF_XLAW_PREP 40
#define PF_XCHUNK 8

/* What a law derives from its props alone (yarn directions, an initial
 * angle): worked out once per block by the adapter through the law's
 * prepare hook instead of at every point. */
typedef struct {
    double v[PF_XLAW_PREP];
    int chunk;                /* 1: the law's chunk kernel covers these props */
} pf_xprep;

/* PF_XCHUNK plane-stress points as structure of arrays (x[j][i]: component
 * j of point i; symmetric order 11, 22, 33, 12), for a law's chunk kernel:
 * branch-free loops of fixed count over the chunk, which the compiler
 * vectorises, with the same operations, in the same order, as the law's
 * point update, so the same bits.  The adapter hands whole chunks only (the
 * rest of a block takes the point update).  A point the kernel cannot
 * answer (a singular frame, a density outside [0, inf)) is flagged in
 * bad[i]; the adapter then runs the block through the point updates, which
 * report it.  Used outside the packaging call only, with dt > 0 and finite
 * inputs. */
typedef struct {
    double de[4][PF_XCHUNK];      /* in; de[2] is returned (the thickness increment) */
    double U0[4][PF_XCHUNK], U1[4][PF_XCHUNK];
    double s_old[4][PF_XCHUNK], s_new[4][PF_XCHUNK];
    double sv_old[PF_XLAW_MAX_STATEV][PF_XCHUNK];
    double sv_new[PF_XLAW_MAX_STATEV][PF_XCHUNK];   /* set to sv_old on entry */
    double e_inelas[PF_XCHUNK];   /* dissipated energy per unit volume */
    double bad[PF_XCHUNK];        /* nonzero: point i needs the point update */
} pf_xchunk;

typedef struct {
    int plane_stress;         /* ndir=3, nshr=1: membranes and shells */
    int packaging;            /* the stepTime = totalTime = 0 call: respond elastically */
    double dt, step_time, total_time;
    double temp;              /* mid-increment temperature (read by laws that need it) */
    double density, char_length;
    double de[6];             /* strain increment; plane stress: de[2] is returned */
    double spin[3];           /* relSpinInc as an axial vector (3D), spin[2] in 2D */
    double U_old[9], U_new[9];
    double F_old[9], F_new[9];
    double s_old[6], s_new[6];
    int nstatev;
    double state_old[PF_XLAW_MAX_STATEV], state_new[PF_XLAW_MAX_STATEV];
    int nprops;               /* props given (a table's optional props may be absent) */
    double e_inelas_inc;      /* dissipated energy per unit volume this increment */
    const pf_xprep *prep;     /* the block's prepare result; NULL: the law prepares it */
} pf_xpoint;

typedef struct {
    const char *prefix;              /* material name prefix, upper case */
    const pf_prop_spec *props;       /* the props table */
    int nprops;                      /* entries in the table */
    int nprops_min;                  /* props required (0: all of the table) */
    const pf_sdv_spec *sdvs;         /* the state-variable table */
    int nsdvs;                       /* its entries (beyond nstatev: needed by optional props) */
    int nstatev;                     /* state variables required */
    /* Extra checks beyond the table's ranges (may be NULL). */
    pf_status (*check)(const double *props, int nprops);
    pf_status (*update)(const double *props, pf_xpoint *p);
    /* The props-only work of update, once per block (may be NULL); an
     * update handed prep = NULL does it itself, with the same operations. */
    void (*prepare)(const double *props, int nprops, pf_xprep *prep);
    /* The chunk kernel and its props-only work (both or neither), done
     * after prepare when a block fills a chunk; prepare_chunk sets
     * prep->chunk when the kernel covers these props (the law's state and
     * props counts already checked). */
    void (*prepare_chunk)(const double *props, int nprops, pf_xprep *prep);
    void (*update_chunk)(const pf_xprep *prep, double dt, pf_xchunk *c);
} pf_xlaw;

/* The registry: every explicit membrane law linked in, NULL-terminated. */
extern const pf_xlaw *const pf_xlaws[];

/* The checks of a block, the same for every adapter: props against the
 * table (and the law's own check), the state-variable count. */
pf_status pf_xlaw_check(const pf_xlaw *law, const double *props, int nprops, int nstatev);
/* What the adapters (vumat.c, umat.c) promise a kernel once pf_xlaw_check
 * and their finiteness checks have passed: the props and state counts
 * within the law's table, a finite dt >= 0 outside the packaging call,
 * finite old stress and state.  For assert() at a kernel's entry, on in the
 * sanitizer builds, compiled out with NDEBUG (the release build and the
 * Abaqus objects). */
int pf_xpoint_ok(const pf_xlaw *law, const double *props, const pf_xpoint *p);

#endif
