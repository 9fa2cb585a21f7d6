/* The rotations' dashpot of the forming host's S4R, implicit (form_shell.h,
 * "The rotations' dashpot, implicit"): the system I / dta + P / 2 over the
 * free rotational dofs, P = sum_e A H_e^T sym(W C) H_e, its profile in the
 * nodes' reverse Cuthill-McKee order (driver/hosts/skyline.h), and the
 * products with P.  The time loop's call, pf_form_shell_dashpot, is in
 * form_shell.h; this header is private to the shell's files.
 *
 * Why a system of its own rather than a lumped dashpot: a lumped P against
 * the lagged P w- in the pass's moments is an inertia dt c_node / 2 on every
 * mode, a per-node floor that does not fall with the mesh. */
#ifndef PF_DRIVER_HOSTS_FORM_SHELL_DASHPOT_H
#define PF_DRIVER_HOSTS_FORM_SHELL_DASHPOT_H

#include "driver/hosts/form_shell.h"

/* Whether a section of the shells has a viscous part (the dashpot's system
 * is needed). */
int pf_form_shell_damped(const pf_form_shell *sh);

/* The system's rows (drow), profile and buffers, after the *BOUNDARY
 * rotations are in presc.  0, or -1 out of memory. */
int pf_form_shell_dash_open(pf_form_shell *sh);

#endif
