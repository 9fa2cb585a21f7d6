/* Polar decomposition F = R U of a 3x3 deformation gradient.
 *
 * By a one-sided Jacobi SVD of F (see polar.c): accurate to rounding for
 * stretches from 1e-3 to 1e3 and for near-rigid motions (no squaring of the
 * condition number as with C = F^T F), deterministic, no allocation. */
#ifndef PF_CORE_POLAR_H
#define PF_CORE_POLAR_H

#include "core/status.h"

/* PF_ERR_SINGULAR if det F <= 0 (or not finite), PF_ERR_NOCONV if the
 * iteration fails (not seen for condition numbers below 1e12). */
pf_status pf_polar_decompose(const double F[9], double R[9], double U[9]);

/* The same for an F that does not couple the plane and its normal (F13 =
 * F23 = F31 = F32 = 0, not read) with F33 > 0: the in-plane 2x2 part in
 * closed form, U = (C + sqrt(det C) I) / sqrt(tr C + 2 sqrt(det C)) with C =
 * F^T F, R = F U^-1 a rotation about the normal, U33 = F33, R33 = 1.  Every
 * entry of U is a sum of positive terms but U12 (no cancellation), so it
 * agrees with pf_polar_decompose to a few ulp of |U| (tests/test_polar.c),
 * at about a tenth of its cost.  PF_ERR_SINGULAR if the in-plane det or F33
 * is <= 0 (or not finite).
 *
 * A twin, not a copy: the Explicit hosts have their own in-plane closed
 * form (driver/hosts/xblock.c, polar_plane: R first, its scale by hypot,
 * U = sym(R^T F)), which rounds differently.  Each one's bits are fixed by
 * what is built on them: this one by the bending laws' answers (laws/
 * bending/bend.c), which may call only core/; the hosts' by every point
 * and rig output and by the forming host and `plyform replay`, which
 * rebuild R with it.  One formula for both would move the last digits of
 * one side's outputs, so both stay. */
pf_status pf_polar_decompose_plane(const double F[9], double R[9], double U[9]);

#endif
