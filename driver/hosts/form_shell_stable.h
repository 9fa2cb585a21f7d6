/* The stable increment of the forming host's S4R (form_shell.h, "Stable
 * increment" and "Rotary inertia"): each element's trace bounds of its
 * translational and rotational stiffness, kt and kr, kept up to date by the
 * pass, from which the time loop takes the rotary inertia and the shells'
 * bound (pf_form_shell_inertia, pf_form_shell_lam, pf_form_shell_stable).  Private to the shell's files
 * (form_shell*.c); the public calls are in form_shell.h.
 *
 * Why the pass keeps kt and kr rather than the stable call working them
 * out: they need the element's B, hourglass vectors and area, which only
 * the pass has (the last section call's tangents too). */
#ifndef PF_DRIVER_HOSTS_FORM_SHELL_STABLE_H
#define PF_DRIVER_HOSTS_FORM_SHELL_STABLE_H

#include "driver/hosts/form_shell.h"

/* Element e's bounds kt, kr with mean B, hourglass vectors gam and area A
 * (and its last tangents sh->tan); k its pf_form_shell_stiffness. */
void pf_form_shell_bounds(pf_form_shell *sh, int e, const double B[8], const double gam[4],
                          double A, double k[4]);

/* The bounds of every element in its reference placement. */
void pf_form_shell_bound_all(pf_form_shell *sh);

#endif
