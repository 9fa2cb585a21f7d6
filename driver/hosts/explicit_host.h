/* The Abaqus/Explicit material-point host: drives a VUMAT along prescribed
 * deformation paths and hands it exactly what Abaqus/Explicit would.
 *
 * Per increment [t0, t1] and point:
 *   F1 from the path; F1 = R1 U1 (polar decomposition);
 *   strainInc  = sym(dU Um^-1),  dU = U1 - U0, Um = (U0 + U1)/2
 *   relSpinInc = axial(skew(dU Um^-1))
 * In the Green-Naghdi basis R^T D R = sym(Udot U^-1) and R^T (W - Omega) R =
 * skew(Udot U^-1), so these are the corotational rate of deformation and the
 * spin relative to the GN frame, times dt, at mid-increment (second order).
 * Built from U alone, they are unchanged by any superposed rigid rotation, to
 * rounding.  Times passed are end-of-increment values, so the only call with
 * stepTime = totalTime = 0 is the packaging call made before increment 1
 * with fictitious strains (its results only checked, then discarded).
 * Plane stress (ndir=3, nshr=1): the VUMAT returns the thickness strain
 * increment in strainInc(k,3); the host integrates F33 with it.  The host
 * hands a sentinel there and warns once per run (stderr) when it comes back
 * unchanged on every increment: a law that never writes it leaves F33 = 1.
 * Plane strain and axisymmetric (ndir=3, nshr=1 too): F33 is the path's,
 * strainInc(k,3) its increment, and what the VUMAT leaves there is ignored. */
#ifndef PF_DRIVER_HOSTS_EXPLICIT_HOST_H
#define PF_DRIVER_HOSTS_EXPLICIT_HOST_H

#include <stddef.h>

#include "driver/hosts/userlib.h"
#include "driver/hosts/path.h"

typedef struct {
    pf_vumat_fn vumat;
    const char *material;    /* as in *MATERIAL, NAME=; upper-cased, padded to 80 */
    const double *props;
    int nprops;
    int nstatev;
    double density;
    double char_length;
    int plane_stress;        /* 0: 3D (ndir=3, nshr=3); 1: ndir=3, nshr=1 */
    int plane_strain;        /* 1: ndir=3, nshr=1 with F33 from the path (CPE*, CAX*) */
    int npoints;             /* distinct points, each with its own path */
    const pf_path *paths;    /* npoints paths */
    int nblock;              /* points per vumat_ call (last block shorter) */
    int nthreads;            /* >1: blocks dealt out in turn to threads */
    double step_time;
    int nincrements;
    double temperature;      /* tempOld = tempNew of every point (0: none defined) */
    int out_every;           /* pf_xhost_run calls out at increments 0, out_every,
                                2 out_every, ... and the last (0 or 1: every one) */
} pf_xhost_config;

typedef struct {
    double F[9], R[9], U[9]; /* row-major, end of increment */
    double s_gn[6];          /* stress in the GN basis: 11, 22, 33, 12, 23, 31 */
    double s[6];             /* global Cauchy stress, same order */
    double le[6];            /* global log strain ln V, tensor components */
    const double *state;     /* nstatev values */
    double e_intern, e_inelas;
} pf_xhost_point;

/* Called after every increment (inc = 1..n; with out_every, after those
 * increments only) and once with inc = 0 for the initial state; a nonzero
 * return stops the run (and is returned). */
typedef int (*pf_xhost_output_fn)(void *ctx, int inc, double time, int npoints,
                                  const pf_xhost_point *pts);

/* 0 on success; otherwise -1 and a message naming the increment, point and
 * the reason (the VUMAT's own message when it reported one). */
/* The columns of the history the point host writes (cli/run_point.c) and
 * plyform replay --csv rebuilds: time, then the Abaqus output names F (row
 * by row), LE (ln V, engineering shear), S (Cauchy, global basis), GN_S
 * (the corotational stress the VUMAT sees), ENER_INTERN, ENER_INELAS; a
 * point column after time and SDVn at the end (pf_csv_header_sdv). */
#define PF_XHOST_NCOLUMNS 30
extern const char *const pf_xhost_columns[PF_XHOST_NCOLUMNS];

int pf_xhost_run(const pf_xhost_config *cfg, pf_xhost_output_fn out, void *ctx, char *err,
                 size_t errlen);

/* The same host one increment at a time, for a rig whose path depends on
 * the material's answer (the bias extension's slip): an increment may be
 * tried any number of times, each from the state after the last accepted
 * one (the paths are evaluated at its end time at every try), and becomes
 * that state when accepted.  pf_xhost_run is open, then try and accept per
 * increment.  cfg must outlive the host; open makes the packaging call. */
typedef struct pf_xhost pf_xhost;
int pf_xhost_open(const pf_xhost_config *cfg, pf_xhost **h, char *err, size_t errlen);
/* Increment n (1..nincrements): 0 and the VUMAT's answer in *pts (npoints,
 * valid until the next try), or -1 and a message as pf_xhost_run's. */
int pf_xhost_try(pf_xhost *h, int n, const pf_xhost_point **pts, char *err, size_t errlen);
void pf_xhost_accept(pf_xhost *h);
/* The end time of increment n (0..nincrements), as the host passes it. */
double pf_xhost_time(const pf_xhost *h, int n);
/* The points after the last accepted increment (after open: the initial state). */
const pf_xhost_point *pf_xhost_points(const pf_xhost *h);
void pf_xhost_close(pf_xhost *h);

#endif
