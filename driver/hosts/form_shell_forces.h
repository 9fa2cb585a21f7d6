/* The forming host's S4R after its section call (form_shell.h): the
 * transverse shear penalty, the hourglass control of Belytschko-Tsay's
 * stiffness form and the drilling penalty, their stiffness and their work,
 * and the corners' forces and moments from the virtual power of the
 * one-point element.  Private to the shell's files (form_shell*.c).
 *
 * Why these three live outside the section: vugens_ answers the section
 * (N, M) alone; the shear and the stabilisation are the host's, and their
 * stiffness scales with the section's packaging-call tangents (D, C). */
#ifndef PF_DRIVER_HOSTS_FORM_SHELL_FORCES_H
#define PF_DRIVER_HOSTS_FORM_SHELL_FORCES_H

#include "driver/hosts/form_shell.h"

/* The stiffness of an element of section sec with mean B, hourglass
 * vectors gam and area A: k = (k_w, k_rot, k_mem, k_d), the hourglass's
 * transverse, rotational and membrane coefficients and the drilling
 * penalty; S = sum |B_a|^2 and G = sum gamma_a^2, which scale them. */
void pf_form_shell_stiffness(const pf_form_shsec *sec, const double B[8], const double gam[4],
                             double A, double k[4], double *S, double *G);

/* Element e after its accepted call over dt (its kin of the pass, N and M
 * the section's answer, k its pf_form_shell_stiffness): the shear forces,
 * hourglass forces and drilling moments advanced, their work, and the
 * corners' forces and moments in sh->fe (global). */
void pf_form_shell_forces(pf_form_shell *sh, int e, const double k[4], double dt);

#endif
