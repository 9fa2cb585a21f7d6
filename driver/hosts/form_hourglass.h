/* The physically stabilised (assumed-strain) hourglass control of the
 * forming host's M3D4R: *SECTION CONTROLS, HOURGLASS=ENHANCED.
 *
 * Why: the Flanagan-Belytschko stiffness form resists the in-plane
 * hourglass mode with an arbitrary modulus (0.005 G by default).  For a
 * woven fabric G is ~1e-6 of the yarn modulus, so the mode grows freely
 * (checkerboards of about 1 mm in 11 mm elements on the hemisphere), and a
 * larger scale factor is a guess.  But the mode is not a shear: the field
 * u1 = d1 xi eta stretches the fibre-1 direction by an amount varying
 * linearly across the element (eps11 = d1 eta / a in a 2a x 2b rectangle),
 * which a fabric resists with its yarn modulus.  Belytschko and Bindeman
 * (1991), "Assumed strain stabilization of the 4-node quadrilateral with
 * 1-point quadrature for nonlinear problems" (after Belytschko, Ong, Liu and
 * Kennedy 1984), take the hourglass stiffness from that strain field and
 * the material itself, leaving out the hourglass part of the shear strain
 * (which is what locks a fully integrated element in bending: QBI / ASQBI).
 *
 * Derivation.  Centre Jacobian j = dxi/dX (2x2), hourglass function
 * h = xi eta, whose nodal values are h_a = (1, -1, 1, -1).  The mode of
 * amplitude d_J along the axis J (J = 1, 2: the element's axes, below; X_J
 * the coordinates along them) is u_J = d_J h; its
 * FB coordinate sum_a u_a gamma_a is d_J itself (sum_a h_a gamma_a = 1).
 * Assumed strain: only the direct strain of each component,
 *   eps_JJ = d_J dh/dX_J = d_J (eta j_xi,J + xi j_eta,J),
 * shear and cross terms dropped.  Energy over the element with the centre
 * Jacobian (dA = A0/4 dxi deta, exact for a parallelogram):
 *   W = 1/2 sum_J Ebar_J h0 d_J^2 (A0/4) int int (eta j_xi,J + xi j_eta,J)^2
 *     = 1/2 sum_J Ebar_J h0 d_J^2 (A0/3) (j_xi,J^2 + j_eta,J^2),
 * and since dN_a/dX_J = (xi_a j_xi,J + eta_a j_eta,J)/4 at the centre,
 * sum_a (dN_a/dX_J)^2 = (j_xi,J^2 + j_eta,J^2)/4, so
 *   k_J = (4/3) s Ebar_J h0 A0 sum_a (dN_a/dX_J)^2,    W = 1/2 sum_J k_J d_J^2
 * (s the DISPLACEMENT HOURGLASS factor, 1 by default).  For a 2a x 2b
 * rectangle along the axes k_1 = Ebar_1 h0 A0 / (3 a^2): in pure bending
 * about the 2 axis (u1 = -kappa x y) the element's energy is then exactly
 * the beam's, 1/2 Ebar I kappa^2 2a, with no parasitic shear: the element
 * is exact in pure bending of rectangles (tests/test_form_hourglass.c).
 * Ebar_J is the uniaxial-stress modulus along J: along the section's axes
 * C_JJ - C_JK C_KJ / C_KK from the packaging call's tangent (its points
 * strained along 1 alone and 2 alone), so the bent fibre is free to
 * contract sideways as in beam theory (the Poisson part QBI's incompatible
 * modes carry): E for isotropic plane stress, the yarn modulus for the
 * woven fabric (nu12 = 0).
 *
 * Large deformation.  The fibre strain of the mode is measured where the
 * fibres are now: with G_J = sum_a x_a dN_a/dX_J = F a_J the current image
 * of axis J (3D, x_a the nodes' positions) and q = sum_a x_a gamma_a the
 * current hourglass vector, the mode's Green-Lagrange strain is
 * delta E_JJ = G_J . dq/dX_J, so d_J above becomes
 *   c_J = G_J . q,     W = 1/2 sum_J k_J c_J^2,
 * which is c_J = d_J at F = I.  W is computed from the current positions
 * (a total form, no rate to integrate, no frame): zero for every
 * homogeneous deformation, unchanged by rigid motions, and the normal part
 * of q (the warp) does not enter since G_J is in the element's plane.  The
 * nodal forces are W's exact gradient,
 *   f_a = sum_J k_J c_J (gamma_a G_J + dN_a/dX_J q),
 * so the control is conservative: ETOTAL balances.  (A first version used
 * the in-plane components in the element's current basis and left out the
 * basis' rotation: on the hemisphere that work leak drove the run
 * unstable.)  The stiffness is the packaging call's initial tangent, not
 * updated: the mode's strains are the yarns' small strains, and the
 * hourglass must not follow a law's softening to zero.
 *
 * The element's axes.  The derivation holds in any orthonormal axes of the
 * reference, and its bending is exact in the element's own (a rectangle's
 * sides).  The section's axes fail when they cross the element: with the
 * fibres along a square's diagonals (+-45 deg plies on an axis-aligned
 * mesh) the mode along the fibre, u_1 = d_1 h, is the trellis shear of the
 * element's own frame, which a drape needs, and Ebar_1, the fibre modulus,
 * resists it: the control locks (on the UD stack's hemisphere, 16 x 16
 * [45/0/-45], ALLAE / ALLIE 0.54 at 19.75 mm, 99 % of it in the +-45 deg
 * plies; 0.06 in the element's axes, and the draw then completes).  So the axes J are the element's: axis 1 the reference xi
 * direction or its normal, whichever is nearer the section's axis 1 (at
 * theta in [-45, 45] deg from it), axis 2 normal to it in the plane;
 * dN_a/dX_J the section's gradients turned by theta, G_J turned likewise at
 * every increment (q, the mode's amplitude, is no vector of the axes and
 * stays), and Ebar_J the uniaxial modulus along axis J, 1 / S'_JJ, S' the
 * packaging call's in-plane compliance (1 / G included) turned by theta:
 * for a +-45 deg UD tape ~1.6 MPa where the fibre modulus was 50,000.  The
 * control is then the element's in-plane bending stiffness in the
 * material, as Belytschko and Bindeman formulate theirs in axes that turn
 * with the element, and W and f keep their forms above (conservative).
 * An element along the section's axes (theta = 0 to rounding) keeps them,
 * bit for bit.
 *
 * Energy: W is strain energy of the assumed field (in-plane yarn bending
 * the one-point element does not see), booked in ALLAE as Abaqus books its
 * enhanced hourglass energy, and with it in ALLIE (ALLIE = ALLSE + ALLAE +
 * contact).  Out of the plane a membrane has no stiffness to derive: the
 * normal checkerboard keeps the STIFFNESS form's control (form_membrane.h).
 *
 * Kernels only: no allocation, libm. */
#ifndef PF_DRIVER_HOSTS_FORM_HOURGLASS_H
#define PF_DRIVER_HOSTS_FORM_HOURGLASS_H

/* Uniaxial-stress moduli Ebar_1, Ebar_2 from the in-plane tangent
 * C[I][J] = d sigma_II / d eps_JJ; -1 when one is not positive. */
int pf_form_hg_uniaxial(const double C[2][2], double ebar[2]);

/* k_1, k_2 of an M3D4R: dn its reference dN_a/dX_J (8), h0 A0 thickness and
 * area, s the DISPLACEMENT HOURGLASS factor. */
void pf_form_hg_enhanced_k(const double dn[8], double h0, double area0, const double ebar[2],
                           double s, double k[2]);

/* ENHANCED's element axes from the reference gradients dn (dN_a/dX_J along
 * the section's axes): cs = (cos, sin) of theta, the angle from the
 * section's axis 1 to the element's, and dnr = dN_a/dX_K along the
 * element's axes.  cs = (1, 0) and dnr = dn exactly when the element is
 * along the section's axes to PF_FORM_HG_ALIGNED in sin theta. */
#define PF_FORM_HG_ALIGNED 1e-9
void pf_form_hg_axes(const double dn[8], double cs[2], double dnr[8]);

/* Uniaxial moduli along the element's axes cs: 1 / S'_KK, S = the inverse of
 * the in-plane tangent C (its normal part, the shear uncoupled: orthotropic
 * in the section's axes) with S_66 = 1 / G.  ebar (the section's axes'
 * moduli) itself when cs = (1, 0).  -1 when one is not positive. */
int pf_form_hg_axis_moduli(const double C[2][2], double G, const double ebar[2],
                           const double cs[2], double eax[2]);

/* Hourglass forces f (global, per node) and the energy W: x the nodes'
 * positions (any origin), gamma and dn the reference hourglass vector and
 * gradients. */
double pf_form_hg_enhanced_force(const double x[4][3], const double gamma[4],
                                 const double dn[8], const double k[2], double f[4][3]);

/* The same from the current fibres G_J = sum_a x_a dN_a/dX_J and hourglass
 * vector q = sum_a x_a gamma_a (the warp's measure has them,
 * form_warp.h). */
double pf_form_hg_enhanced_fibres(const double G[2][3], const double q[3], const double gamma[4],
                                  const double dn[8], const double k[2], double f[4][3]);

/* The same with G along the section's axes, turned to the element's cs
 * (pf_form_hg_axes) before use, dnr its gradients along them: exactly
 * pf_form_hg_enhanced_fibres when cs = (1, 0). */
double pf_form_hg_enhanced_turned(const double G[2][3], const double cs[2], const double q[3],
                                  const double gamma[4], const double dnr[8], const double k[2],
                                  double f[4][3]);

#endif
