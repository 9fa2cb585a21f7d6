/* S4R shells alone: a ply of shells with no membrane elements on its nodes,
 * its membrane response as well as its bending from the general shell
 * section's vugens_ (driver/hosts/form_shell.h passes the true membrane
 * strain increments; a section with a membrane part returns N).
 *
 * Why a carrier: the time loop, the contact with the tools and between
 * plies, the mass scaling and the frames all work on the blank's membrane
 * elements (their lumped masses, thickness offsets, faces, stable
 * increments).  Shells alone put each S4R into the blank's mesh as well,
 * with a "carrier" section (pf_form_matl.carrier, built by the reader from
 * the shell section: its thickness, DENSITY= and ORIENTATION=) that has no
 * law: it is in no vumat_ block, gives no force and no hourglass control,
 * and so adds nothing to the shell's response.  What it gives:
 *   masses: DENSITY x thickness x A0 per element, lumped in quarters (as
 *     the membranes'), scaled by *FIXED / *VARIABLE MASS SCALING;
 *   the increment: its M = C / t, C = dN11/de11 of the section's packaging
 *     call, the in-plane wave speed sqrt(M / rho) over the element's
 *     characteristic length, d_m of the shells' rotary inertia and of the
 *     mass scaling's target; the shells' own bound (shear, bending,
 *     hourglass, and of the membrane tangent only what it gains over the
 *     packaging call's, which the carrier holds: form_shell.h) is added to
 *     it as for overlaid shells, each stiffness once;
 *   contact: the shell's thickness as the offsets and the element's faces;
 *   outputs: the frames' cells take the shell's values (this header).
 * A section without a membrane part (PF_BEND_* with Em = 0: the bending-only
 * section of shells on membranes) is refused: nothing would hold the ply
 * in its plane and no in-plane increment could be derived. */
#ifndef PF_DRIVER_HOSTS_FORM_SHELL_ALONE_H
#define PF_DRIVER_HOSTS_FORM_SHELL_ALONE_H

#include <stddef.h>

#include "driver/hosts/form_membrane.h"
#include "driver/hosts/form_shell.h"

/* Gives the carrier materials of mb their modulus M = C / t from the opened
 * shells sh (the carrier elements are the shell elements, in one order).
 * Call after both are open and before the run; nothing to do without
 * carriers.  -1 naming the section (file:line) whose packaging call shows
 * no membrane stiffness, or a carrier that is not the shells' mesh. */
int pf_form_shell_carry(pf_form_membrane *mb, pf_form_shell *sh, char *err, size_t errlen);

/* The frame's cell values of shell element e, as pf_form_membrane_output
 * gives a membrane's: S = N / (t f33) (the section forces over the current
 * thickness: the mean Cauchy stress), LE = log U with ln f33, both in global
 * components 11, 22, 33, 12, 23, 31; the shear angle between the section's
 * 1 and 2 axes (rad, positive when they close) from U; the thickness t f33. */
void pf_form_shell_cell(const pf_form_shell *sh, int e, double S[6], double LE[6],
                        double *shear, double *thickness);

#endif
