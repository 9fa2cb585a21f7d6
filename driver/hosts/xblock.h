/* One vumat_ call's worth of points, packed the way Abaqus/Explicit packs
 * them: the piece the material-point host (explicit_host.c) and the forming
 * host (form_membrane.c) share, so both hand a VUMAT the same arguments
 * built by the same operations.
 *
 * Per point and increment, from the stretch U0 at the start and the
 * deformation gradient F1 at the end (F1 = R1 U1):
 *   strainInc  = sym(dU Um^-1),  dU = U1 - U0, Um = (U0 + U1)/2
 *   relSpinInc = axial(skew(dU Um^-1))
 * (docs/host.md says why these are the Green-Naghdi rates).  Buffers are
 * column-major blocks (component j of point i at a[i + j*nb]), one set per
 * thread; nothing here allocates after pf_xblock_alloc. */
#ifndef PF_DRIVER_HOSTS_XBLOCK_H
#define PF_DRIVER_HOSTS_XBLOCK_H

#include "core/status.h"
#include "driver/hosts/userlib.h"

#include <math.h>

typedef struct {
    double *strain, *spin, *stretch0, *stretch1, *defgrad0, *defgrad1;
    double *stress0, *stress1, *state0, *state1;
    double *eint0, *eint1, *einel0, *einel1;
    double *coord, *charlen, *density, *temp, *field;
    double *F1, *R1, *U1;    /* staged end-of-increment kinematics, row-major */
    double *all;
    int cap, nstatev;        /* as allocated: the most a call may pass */
    /* Two sets of the buffers above (pf_xblock_shape): one for blocks of
     * cap points, one for the shorter ones.  Per set, the call shape (n,
     * nshr, nstatev) whose guard words are known intact (armed, and checked
     * after the last call), or n = 0: the host writes only inside a call's
     * arrays, so the next call of the same shape need not re-arm them. */
    double *base[2];
    int set, armed[2][3];
} pf_xblock;

/* Room for cap points with nstatev states; 0 when out of memory. */
int pf_xblock_alloc(pf_xblock *w, int cap, int nstatev);
void pf_xblock_free(pf_xblock *w);

/* Points the buffers at the set for calls of n points: blocks of cap
 * points and the shorter ones use different sets, so a host whose block
 * sizes alternate (the full blocks and the last, shorter one) finds each
 * set's guard words armed for its size.  Call before staging n points;
 * without it every call uses the first set. */
void pf_xblock_shape(pf_xblock *w, int n);

/* Symmetric M (components 11, 22, 33, 12[, 23, 31]: nc of them) and the
 * deformation gradient (Abaqus order for nshr) into slot i of a block. */
void pf_xblock_pack_sym(double *a, int nb, int i, int nc, const double M[9]);
void pf_xblock_pack_def(double *a, int nb, int i, int nshr, const double F[9]);

/* The host's polar decomposition F = R U: pf_xblock_kinematics_plane's
 * closed form where F is in plane (F13 = F23 = F31 = F32 = 0), the general
 * one (core/polar.h) otherwise and where the closed form fails (its
 * PF_ERR_SINGULAR / PF_ERR_NOCONV, value det F).  For whoever rebuilds R
 * from a recorded F: the R the host had, to the bit. */
pf_status pf_xblock_polar(const double F[9], double R[9], double U[9]);

/* The increment's kinematics: R1, U1 of F1 as pf_xblock_polar has them and
 * the rate D and relative spin S (axial vector) times dt: in plane, those of
 * pf_xblock_kinematics_plane.  PF_ERR_SINGULAR / PF_ERR_NOCONV from the
 * general polar decomposition (its value det F), or PF_ERR_SINGULAR with
 * index 1 when the mid-increment stretch is singular. */
pf_status pf_xblock_kinematics(const double U0[9], const double F1[9], double R1[9],
                               double U1[9], double D[9], double S[3]);

/* The kinematics for an in-plane F (F13 = F23 = F31 = F32 = 0): R1 a rotation
 * about e3 in closed form, tan theta = (F21 - F12) / (F11 + F22), U1 = R1^T F1
 * (F33 its own stretch).  Exact to rounding for any in-plane F with det > 0,
 * and a fraction of the general decomposition's cost.  With an in-plane U0
 * (13, 23, 31, 32 zero: this function's U1 or I) D and S are the general
 * formula's to the bit in the components an nshr = 1 block passes (D 11,
 * 22, 33, 12 and S3), and D's out-of-plane shears, S1 and S2 are +0.  PF_ERR_SINGULAR (value det F) when det F <= 0. */
pf_status pf_xblock_kinematics_plane(const double U0[9], const double F1[9], double R1[9],
                                     double U1[9], double D[9], double S[3]);

/* pf_xblock_kinematics_plane and pf_xblock_stage_new for a whole nshr = 1
 * block of n points at once (its columns vectorised, to the bit the same):
 * F1 the end-of-increment defgrad columns (11, 22, 33, 12, 21) and U0 the
 * start-of-increment stretch columns (11, 22, 33, 12, U0 symmetric and in
 * plane), column-major with n rows.  Stages strainInc, relSpinInc,
 * stretchNew and defgradNew (nb = n) and writes U1's stretch columns for the
 * caller's record; R1 is not formed (pf_xblock_polar of F1 has it).  0, or -1
 * when the closed form failed at some point (nothing said: the point
 * functions, point by point, have the message and the fallback). */
int pf_xblock_kinematics_lanes(pf_xblock *w, int n, const double *F1, const double *U0,
                               double *U1);

/* The same, and R1 = [c -s; s c] (pf_xblock_kinematics_plane's, to the bit)
 * as its columns c, s in cs (2 n). */
int pf_xblock_kinematics_lanes_rot(pf_xblock *w, int n, const double *F1, const double *U0,
                                   double *U1, double *cs);

/* strainInc, relSpinInc, stretch and defgrad of slot i (nshr 1 or 3). */
void pf_xblock_stage(pf_xblock *w, int nb, int i, int nshr, const double D[9],
                     const double S[3], const double U0[9], const double U1[9],
                     const double F0[9], const double F1[9]);

/* The same less stretchOld and defgradOld: for a host that keeps a block's
 * last answer in vumat_'s layout and copies it into the Old arrays whole. */
void pf_xblock_stage_new(pf_xblock *w, int nb, int i, int nshr, const double D[9],
                         const double S[3], const double U1[9], const double F1[9]);

/* stretchOld and defgradOld of slot i of an nshr = 1 block (pf_xsym_ij's
 * and pf_xdef2_ij's order): the rest of pf_xblock_stage, for a host whose
 * kinematics run as pf_xblock_kinematics_lanes_rot; inline, its 9 stores
 * cost less than a call. */
static inline void pf_xblock_stage_old(pf_xblock *w, int nb, int i, const double U0[9],
                                       const double F0[9])
{
    double *s = w->stretch0 + i, *d = w->defgrad0 + i;
    s[0] = U0[0], s[nb] = U0[4], s[2 * nb] = U0[8], s[3 * nb] = U0[1];
    d[0] = F0[0], d[nb] = F0[4], d[2 * nb] = F0[8], d[3 * nb] = F0[1], d[4 * nb] = F0[3];
}

/* vumat_ on the n staged points at time t (stepTime = totalTime = t) with
 * increment dt; name is the 80-character blank-padded material name.  0, or
 * -1 when the VUMAT reported an error through the host's message routine,
 * or wrote past an array it was handed (guard.h) (the message:
 * pf_abqerr_message()). */
int pf_xblock_call(pf_xblock *w, pf_vumat_fn vumat, int n, int nshr, int nstatev,
                   const double *props, int nprops, double t, double dt, const char *name);

/* The thickness stretch after a plane-stress increment: the mid-point rule
 * de = dF33 / F33_mid on the strain increment e the VUMAT returned in
 * strainInc(k,3).  0 and *F33 set, or -1 when e is not finite or |e| >= 2;
 * _of is the rule alone (inline: the point host runs it over whole blocks). */
static inline double pf_xblock_thickness_of(double F33_old, double e)
{
    return F33_old * (1.0 + 0.5 * e) / (1.0 - 0.5 * e);
}

static inline int pf_xblock_thickness(double F33_old, double e, double *F33)
{
    if (!(fabs(e) < 2.0))   /* not finite, or |e| >= 2 */
        return -1;
    *F33 = pf_xblock_thickness_of(F33_old, e);
    return 0;
}

/* Blank-padded upper-case copy of a material name, as Abaqus passes it. */
void pf_xblock_name(const char *material, char name[80]);

#endif
