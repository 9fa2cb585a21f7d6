/* The section-point host: drives a user general shell section along
 * prescribed histories of membrane strain, curvature and in-plane
 * deformation gradient, and calls it as its solver would, through the
 * Fortran-callable symbol (plyform's own or a --lib library), never a kernel:
 *
 *   ugens_   Abaqus/Standard: one point per call, engineering shear and
 *            twist, STRAN at the start of the increment and DSTRAN, FORCE and
 *            STATEV at the start of the increment on entry; the first
 *            increment (every increment with zero_increments = 1, as with
 *            extrapolation suppressed) starts with a zero-increment call
 *            (DSTRAN = 0) whose results other than DDNDDE are discarded.
 *   vugens_  Abaqus/Explicit: blocks of nblock points in the layout of
 *            include/plyform/abaqus.h (RECONSTRUCTED after `direct`), tensor
 *            shear and twist, a packaging call at t = 0 (dt = 0, fictitious
 *            increments, results checked and discarded), end-of-increment
 *            times; the thickness strain returned in strainInc(:, 3) is
 *            integrated into F33.
 *
 * Per increment [t0, t1] and point the host evaluates the histories at t0
 * and t1; the increments are their differences (so the strains a step adds
 * up to are exactly the prescribed ones).  Every array the routine may read
 * is allocated, with at least one element (docs/section-host.md lists what
 * is passed).  Points are independent: results do not depend on nblock. */
#ifndef PF_DRIVER_HOSTS_SECTION_HOST_H
#define PF_DRIVER_HOSTS_SECTION_HOST_H

#include <stddef.h>

#include "driver/hosts/userlib.h"

typedef enum { PF_SENTRY_UGENS, PF_SENTRY_VUGENS } pf_sentry;

/* "UGENS", "VUGENS". */
const char *pf_sentry_name(pf_sentry e);

/* What is prescribed at a point at time t, in the local shell basis. */
typedef struct {
    double e[3];            /* membrane strain e11, e22, e12 (TENSOR shear) */
    double k[3];            /* curvature k11, k22, k12 (TENSOR twist), 1/mm */
    double F[4];            /* in-plane deformation gradient F11, F12, F21, F22 */
    double temp;            /* temperature */
} pf_shost_input;

/* Fills *in for point k (0-based) at time t; nonzero return stops the run. */
typedef int (*pf_shost_input_fn)(void *ctx, int k, double t, pf_shost_input *in);
/* UGENS only: revises point k's input at an increment's end t (*in1) from
 * the section's answer at x: FORCE zf (N11, N22, N12, M11, M22, M12) and
 * DDNDDE zd (column-major 6 x 6), for a rig whose input depends on the
 * section's response (a compliant drive: a Newton iteration an increment).
 * Call 0 has x = the increment's start and the answer to a zero increment;
 * a positive return asks for call it + 1 with x = *in1 and the answer to a
 * trial (uncommitted) increment to it, up to PF_SHOST_REVISE_MAX calls;
 * 0 accepts *in1, negative stops the run. */
#define PF_SHOST_REVISE_MAX 20
typedef int (*pf_shost_revise_fn)(void *ctx, int k, double t, int it, const pf_shost_input *x,
                                  const double zf[6], const double zd[36], pf_shost_input *in1);

typedef struct {
    pf_sentry entry;
    pf_ugens_fn ugens;      /* the one matching `entry` must be set */
    pf_vugens_fn vugens;
    const char *section;    /* element-set name (CENAME / cElsetName): upper-cased, padded to 80 */
    const double *props;
    int nprops;
    const int *jprops;      /* UGENS integer props (may be NULL when njprops = 0) */
    int njprops;
    int nstatev;            /* VARIABLES= */
    double thickness;       /* THICK / thickness(k): the section thickness */
    double char_length;     /* CELENT */
    int zero_increments;    /* UGENS: 0 first increment only, 1 every increment */
    int npoints;
    int nblock;             /* VUGENS points per call (last block shorter) */
    double step_time;
    int nincrements;
    pf_shost_input_fn input;
    void *input_ctx;
    pf_shost_revise_fn revise;   /* NULL, or (UGENS) called with input_ctx after a
                                    zero-increment call made every increment */
} pf_shost_config;

/* One point after an increment. */
typedef struct {
    pf_shost_input in;      /* what was prescribed at the end of the increment */
    double N[3], M[3];      /* section forces and moments 11, 22, 12 (N/mm, N mm/mm) */
    double f33;             /* thickness stretch: UGENS 1/det F_in (passed as DFGRD(3,3)),
                             * VUGENS integrated from the returned strainInc(:, 3) */
    double ddndde[36];      /* last DDNDDE / ddndde, column-major 6 x 6 (UGENS
                             * engineering, VUGENS tensor measures) */
    double e_intern;        /* UGENS SSE + SPD, VUGENS enerInternNew (per unit area) */
    double e_inelas;        /* UGENS SPD, VUGENS enerInelasNew */
    const double *state;    /* nstatev values */
} pf_shost_point;

/* After every increment (inc = 1..n) and once with inc = 0 for the initial
 * state; a nonzero return stops the run (and is returned). */
typedef int (*pf_shost_output_fn)(void *ctx, int inc, double time, int npoints,
                                  const pf_shost_point *pts);

/* 0 on success; -1 and a message naming the call, increment, points and the
 * reason (the subroutine's own message when it reported one) otherwise; the
 * output callback's nonzero value when it stopped the run. */
/* The columns of the section host's history (cli/run_section.c, plyform
 * replay --csv; docs/section-host.md): time, F, STH, SE, SK, SF, SM and the
 * energies; a point column after time and SDVn at the end. */
#define PF_SHOST_NCOLUMNS 20
extern const char *const pf_shost_columns[PF_SHOST_NCOLUMNS];

int pf_shost_run(const pf_shost_config *cfg, pf_shost_output_fn out, void *ctx, char *err,
                 size_t errlen);

/* Sets cfg's symbol for cfg->entry from e; -1 with a message if e does not
 * export it. */
int pf_shost_bind(pf_shost_config *cfg, const pf_entries *e, char *err, size_t errlen);

#endif
