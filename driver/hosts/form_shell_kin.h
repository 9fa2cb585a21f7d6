/* The geometry and kinematics of the forming host's S4R (form_shell.h has
 * the formulation): the reference placement, the current corotational
 * basis, the Belytschko-Tsay mean B and Flanagan-Belytschko hourglass
 * vectors, and the pass's rates and increments of one element.  Private to
 * the shell's files (form_shell*.c): the rest of the host reads the basis
 * through pf_form_shell_basis.
 *
 * Why the pass keeps them per element (sh->kin) rather than in locals: the
 * section call sits between the kinematics and the forces (a block of
 * elements is staged, called once, then answered), and the rotations'
 * dashpot after the pass needs the same B and basis the curvature was
 * staged with. */
#ifndef PF_DRIVER_HOSTS_FORM_SHELL_KIN_H
#define PF_DRIVER_HOSTS_FORM_SHELL_KIN_H

#include <stddef.h>

#include "driver/hosts/form_shell.h"

/* Per-element kinematics of the pass, PF_SHK_N doubles in sh->kin. */
enum {
    PF_SHK_F = 0,       /* 9: current basis rows f1, f2, n */
    PF_SHK_B = 9,       /* 8: B_Ja, J-major */
    PF_SHK_G = 17,      /* 4: hourglass vectors */
    PF_SHK_A = 21,      /* current area */
    PF_SHK_DG = 22,     /* 2: transverse shear increments */
    PF_SHK_Q = 24,      /* 5: hourglass mode rates w, rot1, rot2, mem1, mem2 */
    PF_SHK_FN = 29,     /* 4: new in-plane F */
    PF_SHK_PS = 33,     /* 4: drilling rates w^3a - spin */
    PF_SHK_N = 40
};

static inline double *pf_form_shell_kin(const pf_form_shell *sh, int e)
{
    return sh->kin + (size_t)PF_SHK_N * e;
}

/* The coordinates of element e's four corners in x (3 per node) into xa. */
void pf_form_shell_corners(const pf_form_shell *sh, int e, const double *x, double xa[12]);

/* In-plane coordinates of the corners xa in basis f (rows f1, f2) about
 * their centroid c; B = mean dN/dx (Belytschko-Tsay), gamma the
 * Flanagan-Belytschko vectors; returns the area (<= 0: inverted, B and
 * gamma then unset). */
double pf_form_shell_plane(const double *xa, const double *f, double c[3], double B[8],
                           double gam[4]);

/* Element e's reference placement: basis X0 (E1 from its section's
 * orientation), dN/dX, area, F = I.  -1 naming the element (degenerate,
 * inverted, or an orientation along its normal). */
int pf_form_shell_reference(pf_form_shell *sh, int e, char *err, size_t errlen);

/* Element e at x with the velocities v over dt: kin's basis, B, gamma,
 * area, shear increments, mode rates, drilling rates and new F; the
 * centroid c and the increments de (tensor shear) and dk (tensor twist)
 * handed to vugens_.  -1 naming the element (degenerate, inverted or
 * turned over). */
int pf_form_shell_kinematics(pf_form_shell *sh, int e, const double *x, const double *v,
                             double dt, double c[3], double de[4], double dk[3], char *err,
                             size_t errlen);

#endif
