/* Penalty contact between the blank's nodes and one analytic rigid tool
 * (driver/hosts/form_tool.h) in the forming host's explicit time loop, with
 * Coulomb friction (penalty stick, return map to the slip cone) or the
 * interface law of a user subroutine called exactly as Abaqus/Explicit calls
 * it (vfriction_: the host's normal penalty, the law's friction).  One
 * pf_form_contact per tool: it keeps each node's contact state between
 * increments.  Choices and their reasons: docs/forming.md, Contact.
 *
 * Normal: a membrane touches with the face towards the tool, so a node's gap
 * is d - offset (d = the signed distance of its mid-surface to the tool,
 * offset = half the thickness).  With penetration delta = -gap > 0
 *   N = max(0, kn delta - c vn),   kn = alpha s M / dt^2,  c = 2 xi sqrt(kn M)
 * (M the node's mass, s = SCALE PENALTY, xi = the damping fraction, vn the
 * node's velocity relative to the tool along the normal): the contact spring
 * alone has omega dt = sqrt(alpha s), 0.32 for the default, well below the
 * central-difference limit 2 (sqrt(1 + xi^2) - xi); on top of the membrane's
 * stiffness it raises omega dt from w to at most sqrt(w^2 + alpha s) (2 ->
 * 2.025), and penetration stays N dt^2 / (alpha s M).
 *
 * Friction (COULOMB): a tangential spring kt = kn on the slip increment
 * relative to the tool, trial f = f_old - kt ds (f_old projected on the
 * current tangent plane), kept if |f| <= mu N (stick), else scaled back to
 * mu N (slip); the slip beyond the elastic part, (|f_trial| - mu N) / kt,
 * dissipates mu N times its length (ALLFD).
 *
 * apply never allocates: open sizes everything for nnodes. */
#ifndef PF_DRIVER_HOSTS_FORM_CONTACT_H
#define PF_DRIVER_HOSTS_FORM_CONTACT_H

#include <stddef.h>

#include "driver/hosts/contact_host.h"
#include "driver/hosts/form_tool.h"

#define PF_FORM_CONTACT_ALPHA 0.1   /* kn = alpha M / dt^2 before SCALE PENALTY */
#define PF_FORM_CONTACT_NBLOCK 64   /* nodes per subroutine call by default */

typedef enum {
    PF_FORM_LAW_COULOMB,    /* mu, the host's penalty stick */
    PF_FORM_LAW_USER        /* an interface subroutine (user.entry = VFRICTION) */
} pf_form_law_kind;

typedef struct {
    pf_form_law_kind kind;
    double mu;              /* COULOMB: friction coefficient, >= 0 */
    double scale_penalty;   /* *CONTACT CONTROLS, SCALE PENALTY (0 means 1) */
    double damping;         /* xi: fraction of critical damping of the normal spring, [0, 1) */
    /* USER: entry (PF_CENTRY_VFRICTION), its symbol (pf_chost_bind),
     * interaction (the material's name, e.g. "PF_FRIC_GLASS"), props, nprops,
     * nstatev; ndir, ntemp and the run fields are set or ignored here. */
    pf_chost_config user;
    int nblock;             /* nodes per subroutine call (0: PF_FORM_CONTACT_NBLOCK) */
    const int *labels;      /* node numbers for messages and jConSlvUid (NULL: 1 .. nnodes); copied */
    const double *area;     /* each node's contact area (NULL: 1); copied; see set_area */
} pf_form_law;

typedef struct pf_form_contact pf_form_contact;

/* Contact state of a node after the last apply. */
typedef enum {
    PF_FORM_OPEN = 0,
    PF_FORM_STICK,
    PF_FORM_SLIP,
    PF_FORM_CLOSED          /* in contact, user law (stick or slip is the law's) */
} pf_form_status;

/* Energies of the contact since open (per tool; add them over the tools). */
typedef struct {
    double friction;        /* ALLFD: frictional dissipation (user law: -sum f . ds) */
    double damping;         /* dissipated by the normal damping */
    double elastic;         /* now stored in the penalty springs, normal and tangential */
} pf_form_contact_energy;

/* 0 and *c, or -1 with a message (bad law, out of memory). */
int pf_form_contact_open(pf_form_contact **c, int nnodes, const pf_form_law *law, char *err,
                         size_t errlen);
void pf_form_contact_close(pf_form_contact *c);

/* Replaces the nodes' contact areas (nnodes values, > 0): the pressure is
 * N / area, and a user law receives the area as areaCont. */
void pf_form_contact_set_area(pf_form_contact *c, const double *area);

/* Makes the tool free: a rigid body of mass tool_mass (> 0) that the
 * contact forces move; 0: a fixed or driven tool (the default).  Each apply
 * then gives every node the mass beta m[k] in its penalty: beta = tool_mass
 * / (tool_mass + M_c), M_c the mass of the nodes the tool touches whose face
 * lies within a thickness of its surface (distance < 3 offset, offset the
 * half thickness), at this apply's positions.  Why: the penalty kn = alpha
 * M / dt^2 of every node acts on the tool too, whose mode then has
 * (omega dt)^2 = alpha (1 + M_c / tool_mass) on nodes held still: no
 * increment bounds that, since kn grows as the increment shrinks.  With the
 * two-body mass beta m each node's spring keeps omega dt <= sqrt(alpha)
 * against a single node, as against a fixed tool, and the tool's own mode
 * has (omega dt)^2 = alpha M_c / (tool_mass + M_c) < alpha (Abaqus/
 * Explicit's penalty also softens against a light rigid body: it penetrates
 * more).  The tool's penetration under a force F is then about F dt^2 /
 * (alpha tool_mass), its own inertia's.  M_c comes from the distances the
 * apply works out anyway: a free tool's clearance bound is kept against the
 * band, so a node it skips is certainly outside. */
void pf_form_contact_share_mass(pf_form_contact *c, double tool_mass);

/* One increment: x, v the nodes' positions and velocities (3 per node,
 * node-major), mass their lumped masses (a free tool shares them, above),
 * offset their half thicknesses (the same at every apply: a node's gap is
 * bounded between applies from how far it moved), dt the time increment; the tool at its current offset, which
 * moved by offset - (its offset at the previous apply) since then.  Adds the
 * contact and friction forces on the nodes to f, sets tool_force to the force
 * of the blank on the tool.  Only the nodes the tool touches
 * (pf_form_tool_touches) are in contact; the others stay open.  0, or -1
 * with a message naming the node and tool. */
int pf_form_contact_apply(pf_form_contact *c, const pf_form_tool *t, int nnodes, const double *x,
                          const double *v, const double *mass, const double *offset, double dt,
                          double *f, double tool_force[3], char *err, size_t errlen);

/* 0, or -1 naming the first node the tool touches (labels[k], NULL: k + 1)
 * whose face (x, offset as for apply) starts inside it: the pair would start
 * overclosed. */
int pf_form_contact_check_clear(const pf_form_tool *t, int nnodes, const double *x,
                                const double *offset, const int *labels, char *err,
                                size_t errlen);

/* Output of node k (0-based) after the last apply. */
double pf_form_contact_cpress(const pf_form_contact *c, int k);            /* CPRESS, N / area */
void pf_form_contact_cshear(const pf_form_contact *c, int k, double tau[3]); /* CSHEAR, on the node, global */
double pf_form_contact_force(const pf_form_contact *c, int k);             /* N */
double pf_form_contact_slip(const pf_form_contact *c, int k);              /* path length slipped in contact */
pf_form_status pf_form_contact_status(const pf_form_contact *c, int k);
/* The user law's state variables of node k (nstatev), NULL for COULOMB. */
const double *pf_form_contact_state(const pf_form_contact *c, int k);
void pf_form_contact_energies(const pf_form_contact *c, pf_form_contact_energy *e);

#endif
