/* Contact between the plies of a stack in the forming host: each ply its
 * own membrane mesh (its element set, section, orientation) and, between
 * neighbouring plies, a node-to-surface penalty contact: the slave ply's
 * nodes against the master ply's facets (its M3D4R / M3D3 elements), the two
 * mid-surfaces kept (t_s + t_m) / 2 apart (the thickness offsets).  As
 * Abaqus writes it: *SURFACE, TYPE=ELEMENT on each ply's element set and
 * *CONTACT PAIR, INTERACTION=name with the slave surface, then the master.
 *
 * Geometry, per slave node p and candidate facet (x(xi, eta) = sum N_a x_a,
 * the bilinear facet or the flat triangle): the closest point by
 * Gauss-Newton on (x - p) . x_xi = (x - p) . x_eta = 0, accepted when it
 * lies in the facet; n = x_xi x x_eta / |.| turned to the slave's side (the
 * master face SPOS / SNEG, or the side the slave starts on), d = (p - x) . n
 * the distance, h = (t_s + t_m) / 2 - d the overclosure (> 0: the plies
 * overlap).  Of the candidates the facet nearest in |d| (the lowest index
 * on a tie): a node sliding across a facet edge changes facet without a
 * search order showing; of the extension zones' (a node in no facet: off
 * the master's perimeter, or over a convex kink of it) the farthest on the
 * slave's side (the largest signed d), which keeps h continuous where the
 * node leaves a facet over a kink.  An overclosure that appears in one
 * increment beyond the node's relative normal motion (round the master's
 * rim, or by a change of facet) is stress free: the law gets h less it
 * (form_plies.c, arrival).  Candidates come from a spatial hash of the
 * facets' bounding boxes (grown by the offsets and a margin) rebuilt each
 * increment: no allocation after open, O(1) per node.
 *
 * Forces: the slave node gets F = fn n + ft, the master facet's nodes
 * -N_a F (momentum is conserved, the work of F on the relative motion is
 * the interface's).  The relative motion is the slave's increment less the
 * facet point's, sum N_a (x_a - x_a_prev) at the same (xi, eta); its
 * tangential part is the slip increment ds.
 *
 * Laws (pf_form_law, driver/hosts/form_contact.h):
 *   COULOMB: the host's penalty kn = alpha s M / dt^2 with M = m_s m_m /
 *     (m_s + m_m) the two-body mass (m_m = sum N_a m_a), so the spring has
 *     omega dt = sqrt(alpha s) as against a tool; normal damping, Coulomb
 *     friction with penalty stick kt = kn and the return map to mu N.
 *   USER (entry VUINTERACTION): the law computes the pressure from its own
 *     penalty and the friction, called exactly as the contact-point host
 *     calls vuinteraction_ (driver/hosts/contact_host.h, pf_cwork_call), in
 *     blocks: rdisp = (h, s1, s2), drdisp their increments, dircos = (n, t1,
 *     t2), area the slave node's; every node with a facet in reach is
 *     passed, also when the plies have opened (PF_FRIC's adhesion acts
 *     while a bond opens).  stress = (p, tau1, tau2) on the slave: F = A (p
 *     n + tau1 t1 + tau2 t2); sed A is the spring energy, sfd A the
 *     dissipation.  The law's stiffness is its own, so the host bounds the
 *     increment with it: omega^2 = k A / M (M the two-body mass, half the
 *     node's before a facet is known) with k the larger of the law's
 *     stiffnesses at open (one probe call at a small overclosure and slip:
 *     p / h, |tau| / |ds|) and the largest normal secant p / h seen since
 *     (above the probe's overclosure), taken into
 *     the step as 1 / sqrt(1 / d^2 + omega^2 / 4) for every increment, so
 *     that the first touch is already stable and a bouncing node does not
 *     let the increment grow back.  A law stiffer than its probe (hardening
 *     in the normal direction) is seen one increment late.
 * Tangent basis: t1 the facet's first edge direction (x_xi) made normal to
 * n, t2 = n x t1. */
#ifndef PF_DRIVER_HOSTS_FORM_PLIES_H
#define PF_DRIVER_HOSTS_FORM_PLIES_H

#include <stddef.h>

#include "driver/hosts/form_contact.h"
#include "driver/hosts/form_membrane.h"

/* One contact pair between two plies, as the case file gives it. */
typedef struct {
    char slave[PF_FORM_NAME_MAX], master[PF_FORM_NAME_MAX];  /* the surfaces' names */
    int nse, nme;               /* the slave's and the master's elements */
    int *se, *me;               /* element indices (owned) */
    int side;                   /* the master's face towards the slave: +1 SPOS, -1 SNEG, 0 either */
    pf_form_law law;            /* COULOMB, or USER with entry PF_CENTRY_VUINTERACTION */
    char where[300];            /* file:line of the *CONTACT PAIR */
} pf_form_ply_pair;

void pf_form_ply_pair_free(pf_form_ply_pair *p);

typedef struct pf_form_plies pf_form_plies;

/* The pairs on the membranes mb (their thicknesses and areas).  Checks the
 * start: a slave node closer to the master than (t_s + t_m) / 2 is an error
 * naming node, surfaces and overlap ("the plies start interpenetrating"),
 * as is a slave node on the other side of the master from the rest.  0 and
 * *p, or -1 with a message. */
int pf_form_plies_open(pf_form_plies **p, const pf_form_membrane *mb,
                       const pf_form_ply_pair *pairs, int npairs, char *err, size_t errlen);
void pf_form_plies_close(pf_form_plies *p);

/* One increment of every pair at the nodes' positions x and velocities v
 * (3 per node), lumped masses mass, increment dt (ending at the step time
 * t): the contact forces added to f.  -1 naming the pair and node. */
int pf_form_plies_apply(pf_form_plies *p, const double *x, const double *v, const double *mass,
                        double dt, double *f, char *err, size_t errlen);

/* The user laws' largest contact frequency squared at the nodes' masses
 * mass over pair q's slave nodes j0 .. j1 - 1 (0 when none: a maximum, the
 * same for any split of the pairs' nodes); then the increment d of the rest
 * of the model combined with the largest, w2, of all of them. */
double pf_form_plies_omega2(const pf_form_plies *p, const double *mass, int q, int j0, int j1);
double pf_form_plies_stable(double w2, double d);

/* Energies since open, summed over the pairs. */
void pf_form_plies_energies(const pf_form_plies *p, pf_form_contact_energy *e);

/* Output: pair q's slave nodes (node indices), CPRESS (N / area), CSHEAR
 * (the tangential force on the slave over its area, global), and the total
 * normal and tangential force of the master on the slave ply. */
int pf_form_plies_npairs(const pf_form_plies *p);
int pf_form_plies_nslave(const pf_form_plies *p, int q);
int pf_form_plies_slave_node(const pf_form_plies *p, int q, int k);
double pf_form_plies_cpress(const pf_form_plies *p, int q, int k);
void pf_form_plies_cshear(const pf_form_plies *p, int q, int k, double tau[3]);
pf_form_status pf_form_plies_status(const pf_form_plies *p, int q, int k);
void pf_form_plies_force(const pf_form_plies *p, int q, double *normal, double shear[3]);
/* Adds every pair's CPRESS into cpress (one per node of the mesh). */
void pf_form_plies_add_cpress(const pf_form_plies *p, double *cpress);

#endif
