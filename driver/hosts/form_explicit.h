/* The forming host's time loop: Abaqus/Explicit's central differences with
 * lumped mass on the membrane blank (driver/hosts/form_membrane.h) and the
 * rigid tools (driver/hosts/form_tool.h, form_contact.h).
 *
 * Per increment n -> n+1 (Belytschko, Liu and Moran, Box 6.1):
 *   a^n = M^-1 (f_ext^n - f_int^n);  v^{n+1/2} = v^{n-1/2} + (dt_{n-1} + dt_n)/2 a^n
 *   (prescribed degrees of freedom take their velocity at t_n + dt_n/2 and
 *   their reaction is what that needs);  x^{n+1} = x^n + dt_n v^{n+1/2};
 *   the elements at x^{n+1} give f_int^{n+1}, the tools the contact forces.
 * Stable increment: dt = SCALE (sqrt(1 + xi^2) - xi) min_e L_e / c_d, the
 * element's uniform-strain limit with lumped mass (form_membrane.c), c_d =
 * sqrt(M / rho) with the packaging call's modulus and the (scaled) density,
 * xi = 2 b1 the damping fraction the linear bulk viscosity (b1 = 0.06 on the
 * in-plane area rate) gives the highest mode (a viscous material's element
 * increment is itself damped: form_viscous.h); or the user's fixed
 * increment, made a divisor of the rest of the step (dt = rest / ceil(rest /
 * dt)) so the step ends exactly without a sliver of an increment; outputs
 * are written at the first increment ending at or after their time.
 * Mass scaling as Abaqus defines it: FACTOR multiplies the density; DT with
 * TYPE = BELOW MIN scales only the elements whose increment is below DT, to
 * DT; UNIFORM scales all by one factor so the smallest reaches DT;
 * NONUNIFORM scales every element to DT.  Fixed at the step's start or,
 * variable, again every FREQUENCY increments.
 * Energies (Abaqus' names): ALLKE = sum m |v|^2 / 2 with the last half-step
 * velocities; ALLSE the stress work sum V_mid (s_old + s_new)/2 : dE from the
 * material points; ALLAE the hourglass energy; ALLIE = ALLSE + ALLAE; ALLVD
 * the bulk-viscosity work; ALLFD the friction dissipation of the tools;
 * ALLWK the work of the reactions and concentrated loads on the blank and
 * the tools' reference points (the contact forces are inside the system),
 * each force times the centred displacement (x^{n+1} - x^{n-1})/2; the
 * contact's spring energy counts in ALLIE, its damping in ALLVD, ALLKE holds
 * the tools' (the contact between plies is booked as the tools'); ETOTAL = ALLKE + ALLIE + ALLVD + ALLFD - ALLWK, near 0 when
 * energy balances. */
#ifndef PF_DRIVER_HOSTS_FORM_EXPLICIT_H
#define PF_DRIVER_HOSTS_FORM_EXPLICIT_H

#include <stddef.h>

#include "driver/hosts/form_contact.h"
#include "driver/hosts/form_amp.h"
#include "driver/hosts/form_membrane.h"
#include "driver/hosts/form_plies.h"
#include "driver/hosts/form_shell.h"
#include "driver/hosts/form_tool.h"


/* A prescribed degree of freedom of a blank node (node >= 0) or of a tool's
 * reference point (tool >= 0): displacement value x amplitude(t), or
 * velocity value x amplitude(t). */
typedef struct {
    int node, tool, dof;    /* dof 0..2 */
    int velocity;           /* 1: TYPE=VELOCITY */
    double value;
    const pf_form_amp *amp; /* NULL: value at once (displacement: ramped, see below) */
} pf_form_bc;

/* A concentrated force on a node or a tool's reference point. */
typedef struct {
    int node, tool, dof;
    double value;
    const pf_form_amp *amp;
} pf_form_cload;

typedef struct {
    pf_form_tool tool;
    pf_form_law law;
    double mass;            /* of the reference point, for the free directions */
} pf_form_tool_def;

enum { PF_MS_NONE, PF_MS_FIXED, PF_MS_VARIABLE };
enum { PF_MS_BELOW_MIN, PF_MS_UNIFORM, PF_MS_NONUNIFORM };

typedef struct {
    int kind;               /* PF_MS_* */
    double factor;          /* > 0: FACTOR */
    double dt;              /* > 0: DT target */
    int type;               /* PF_MS_BELOW_MIN, ... */
    int frequency;          /* VARIABLE: every this many increments */
} pf_form_mscale;

typedef struct {
    double time;            /* step time */
    double dt_fixed;        /* > 0: DIRECT USER CONTROL */
    double scale;           /* SCALE FACTOR (0: 1) */
    pf_form_mscale ms;
    int field_intervals;    /* frames after the initial one */
    int history_intervals;  /* history rows after the first */
    double bulk_b1;         /* *BULK VISCOSITY's linear b1 (Abaqus' default 0.06; 0: none) */
    int nthreads;
    long max_increments;    /* 0: no limit */
    /* S4R shells on the blank's nodes, opened by the caller; NULL: none (the
     * membrane-only path).  Here rather than in pf_form_job so that the
     * job's positional initializers stay complete. */
    pf_form_shell *sh;
    /* Contact between the plies of a stack (driver/hosts/form_plies.h),
     * opened by the caller; NULL: none. */
    pf_form_plies *pl;
} pf_form_step;

/* One history row and frame: quantities the outputs read. */
typedef struct {
    double time, dt;
    long inc;
    double allke, allse, allae, allie, allvd, allfd, allwk, etotal;
} pf_form_energy;

typedef struct pf_form_run pf_form_run;

/* Called with the state at each output time; nonzero stops the run. */
typedef int (*pf_form_frame_fn)(void *ctx, const pf_form_run *r, int frame);
typedef int (*pf_form_history_fn)(void *ctx, const pf_form_run *r);

typedef struct {
    pf_form_membrane *mb;
    const pf_form_bc *bc;
    int nbc;
    const pf_form_cload *cl;
    int ncl;
    const pf_form_tool_def *tools;
    int ntools;
    pf_form_step step;
    pf_form_frame_fn frame;
    pf_form_history_fn history;
    void *ctx;
} pf_form_job;

/* Runs the step.  0, or -1 with a message naming the increment and the
 * element or node; the output callbacks have then seen every frame up to the
 * last good one. */
int pf_form_explicit_run(const pf_form_job *job, char *err, size_t errlen);

/* Read access for the output callbacks. */
const pf_form_energy *pf_form_run_energy(const pf_form_run *r);
const double *pf_form_run_x(const pf_form_run *r);          /* 3 per node */
const double *pf_form_run_reaction(const pf_form_run *r);   /* 3 per node: reactions (0 where free) */
/* Tool k: its reference point's displacement and the force of the blank on it. */
void pf_form_run_tool(const pf_form_run *r, int k, double u[3], double f[3]);
const pf_form_contact *pf_form_run_contact(const pf_form_run *r, int k);

#endif
