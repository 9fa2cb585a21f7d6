/* The shell elements of the forming host (S4R in the case file): 4 nodes,
 * one integration point, hourglass control, rotational degrees of freedom,
 * the section response from a general shell section's vugens_ called as
 * Abaqus/Explicit calls it (blocks, the packaging call, the layouts of
 * vugens/layout.h: ndir = 2, nshr = 1, tensor shear and twist).
 *
 * Formulation: Belytschko, Lin and Tsay (1984), "Explicit algorithms for the
 * nonlinear dynamics of shells", the corotational one-point Mindlin shell.
 * Why: it costs one section call and a few dozen flops per element and
 * increment, the same one-point block structure as the membranes, and its
 * rate form hands vugens_ exactly what it integrates (curvature and strain
 * increments in a local basis).  Its known limitation: the curvature of the
 * one-point rate form ignores warping, so a warped element fails the patch
 * test (the twisted-beam problem; Belytschko, Wong and Chiang 1992 added the
 * warping correction) - fine for an initially flat blank, not for warped
 * meshes.  Abaqus' S4R is not this element: the Abaqus Theory Manual
 * describes it as a finite-membrane-strain element with a warping-aware
 * curvature and its own hourglass stiffness scaled from the section's
 * stiffness; its coefficients are not reproduced here.
 *
 * Kinematics (one point at the centre, a current basis f1, f2, n):
 *   n = (x3 - x1) x (x4 - x2) / |.|; f1, f2 the reference basis (E1 = global
 *   x projected on the element, as the membranes' default) carried to n by
 *   the smallest rotation and then turned about n by R of the in-plane
 *   F = R U (the Green-Naghdi spin: the kept forces and moments turn with
 *   the material); B_Ja = dN_a/dx_J at the centre of the element
 *   projected on its plane (Belytschko-Tsay mean B), v^_a, w^_a the
 *   velocities and angular velocities in f.  With u(z) = u + z (theta x n):
 *     de = sym(sum_a v^_a (x) B_a) dt             (tensor shear)
 *     dk11 = sum B1a w^2a dt, dk22 = -sum B2a w^1a dt,
 *     dk12 = (sum B2a w^2a - B1a w^1a) dt / 2       (tensor twist)
 *     dg13 = (sum B1a v^3a + w^2a / 4) dt, dg23 = (sum B2a v^3a - w^1a / 4) dt.
 *   vugens_ gets de (strainInc, the thickness slot 0 and returned), dk
 *   (curvInc), F = [f_i . G_J] = U (defgradOld/New, G_J = sum x_a dN_a/dX_J) with
 *   F33 the integrated thickness stretch, thickness = t F33, identity
 *   direct; section forces and moments are kept in the current basis.
 * Nodal forces and moments (virtual power of the one-point element):
 *   f^1a = A (N11 B1a + N12 B2a), f^2a = A (N12 B1a + N22 B2a),
 *   f^3a = A (Q1 B1a + Q2 B2a),
 *   m^1a = -A (M22 B2a + M12 B1a + Q2 / 4), m^2a = A (M11 B1a + M12 B2a + Q1 / 4),
 *   and a drilling penalty: the rotation about n of each corner against the
 *   element's in-plane spin W = (L21 - L12) / 2, m^3a += k_d (w^3a - W) dt,
 *   k_d = D A S (its reaction on the in-plane velocities through W included;
 *   its work counts in ALLAE).  Without it (the original element) a curved
 *   strip's near-free drill and twist rotations grew from rounding under
 *   a large bending moment (the clamped strip of tests/test_form_shell.c
 *   turned over after 4 s); with it they stay at rounding.
 *
 * Bending only (Doerr et al. 2017): the membrane behaviour comes from the
 * membrane elements sharing the nodes; the section's own membrane part is
 * switched off by its props (PF_BEND_*: Em = 0), and the host passes the
 * true membrane strain increments, so a section with Em > 0 (or a user
 * section with a membrane law) carries membrane forces too.
 *
 * Transverse shear: Q += K dg, K = *TRANSVERSE SHEAR STIFFNESS (K11, K22,
 * K12, N/mm); default K11 = K22 = 5 D / t^2, K12 = 0 (5/6 G t with G =
 * E_b / 2, E_b = 12 D / t^3, D = the packaging call's dM11/dk11): a penalty
 * whose shear deflection is D / (K L^2) of the bending one on a span L.
 *
 * Hourglass (stiffness form of Belytschko-Tsay, LS-DYNA's coefficients,
 * r = 0.1): with the Flanagan-Belytschko vectors gamma_a of the current
 * element, the mode rates q = sum gamma_a (v^3a, w^1a, w^2a, v^1a, v^2a) and
 * the hourglass forces H += k q dt, k_w = r K t^2 S / 12 (K = (K11 + K22)/2,
 * S = sum |B_a|^2), k_rot = r D A S / 16, k_mem = r C A S / 8 (C the
 * membrane tangent, 0 bending only).  gamma is orthogonal to linear fields:
 * a homogeneous curvature (linear rotations) is untouched.
 *
 * Rotary inertia: I_a = max(m_a t^2 / 12, k_a d_m^2), m_a the node's
 * lumped mass (the membranes'; the shell section adds none), d_m the
 * translational stable increment, k_a the sum of its shells' elastic
 * rotational stiffness bounds kr: the rotary mass scaling LS-DYNA and
 * Abaqus/Explicit apply to thin shells (the rotational frequencies at half
 * the translational one or below).  Statics do not depend on I.
 *
 * The rotations' dashpot, implicit.  vugens_ returns only ddndde = K_e +
 * C / dt (Abaqus/Explicit reads it as the effective modulus of its stable
 * increment and documents nothing that tells a viscous part apart).  At
 * open, two probe calls on one element of each section (F = I, zero state,
 * outputs discarded in a scratch block) at dt = h = 1e-6 s and 2 h give
 * C = 2 h (K(h) - K(2 h)), exactly 0 for a tangent that does not depend on
 * dt (the elastic and Maxwell laws).  Each call's bending row bound less
 * C / dt is K_e (kr).  With a C != 0 the rotations' velocity update is
 * central differences with the dashpot at the full step, the explicit
 * Newmark scheme (beta = 0, gamma = 1/2) implicit in its damping alone:
 * the pass's moments hold the section's viscous part P w^{n-1/2}
 * (C dk / dt, dk = H w^{n-1/2} dt), and the update takes the dashpot at
 * the mean velocity of the two half-increments instead:
 *   I (w+ - w-) / dta = -mint + P w- - P (w- + w+) / 2,
 *   i.e.  (I / dta + P / 2) dw = -mint,   P = sum_e A H_e^T sym(W C) H_e,
 * H_e the element's map from its corners' global angular velocities to the
 * curvature rate (the pass's B and basis, through which it staged dk), W =
 * diag(1, 1, 2) (tensor twist): for a constant C, P is exactly the viscous
 * part of mint, nothing lumped, so one element is the section host's
 * dashpot to rounding.  The prescribed dofs' dw are given (their columns
 * to the right side, their rows the reactions); the host then hands
 * mint' = mint + P dw / 2 to the unchanged explicit update w+ = w- - dta
 * mint' / I.  The system is one profile Cholesky an increment over the free
 * rotational dofs, the nodes in reverse Cuthill-McKee order
 * (driver/hosts/skyline.h); without a viscous section there is none and
 * every bit is the explicit scheme's.
 *   Stability: for one dof, (I + dt c / 2) (w+ - w-) / dt = -k theta - c w-
 * is stable iff k dt^2 < 4 I: the dashpot drops out of the bound (for
 * symmetric P >= 0: I - dt^2 K / 4 >= 0), which is the elastic rule's.
 * Accuracy: second order in dt, the dashpot as the trapezoidal rule.  A
 * law whose viscosity moves in the run (the cross model) keeps the
 * difference to the probe's C explicit: less is an added inertia dt (P -
 * C_t) / 2, more shows in K_e as a spring (C_t - C) / dt, which k d_m^2
 * covers (I >= (C_t - C) dt, twice the dashpot's need).
 *   Why: before, the dashpot was explicit and the rotary inertia carried it
 * (I >= c dt / 2 per node, c a Gershgorin bound of C's nodal blocks): the
 * strip's bending mode then held far more rotary inertia than its damping
 * asks, a per-node floor that does not fall with the mesh.  A Voigt-Kelvin
 * strip (tau = 2 s) under an 8 s self-weight ramp (tests/
 * test_form_cantilever.c) fell 3.9 / 5.0 / 7.1 % short of the quasi-static
 * rig at t = 2 on 4 / 8 / 16 elements; implicit, 0.27 / 0.27 / 0.25 %, the
 * strip's translational inertia (the Maxwell strip's 0.16 %), the meshes
 * within 2e-4 of each other.  A diagonal (lumped) P would not do: with the
 * lagged P w- in mint it is an inertia dt c_node / 2 on every mode, the old
 * floor halved.  Its cost: the factor's n b^2 / 2 an increment (b the
 * profile's row length, about three times the nodes across a ply), some
 * 40 % of a VK strip's run and as much again as the rest on a UD
 * hemisphere's plies (docs/forming.md).
 *
 * Every call's ddndde must give dM11/dk11 > 0 and dM22/dk22 > 0: the
 * bounds below are built on them (a refused call leaves the elements'
 * state as the increment before left it).  An ORIENTATION= 1 axis within
 * 0.1 deg of an element's normal is refused (the projected fibre direction
 * would turn with the normal's rounding).
 *
 * Stable increment: per element lambda = K_t / m_min + K_r / I_min with the
 * trace bounds K_t = A K S + k_w G + 2 A C S + k_mem G, K_r = 2.5 A D' S + 2
 * k_rot G + A K / 2 (G = sum gamma_a^2, D' the largest row sum of the
 * returned ddndde's bending block less C / dt): dt_s = min 2 / sqrt(lambda)
 * (the dashpot is implicit, out of it); the time loop takes 1 / sqrt(1/d_m^2
 * + 1/dt_s^2), an upper bound of the overlaid frequencies' sum.  Shells
 * alone (form_shell_alone.h): the carrier's d_m holds the membrane
 * stiffness of the packaging call, C_0 (its largest row sum), and K_t then
 * counts only 2 A max(0, C - C_0) S, what a stiffening law adds: each
 * stiffness once.
 *
 * Threads: the blocks (runs of consecutive elements of one section,
 * nblock at most) are independent, each writes only its own elements'
 * state and corner forces, and the nodes gather their corners in a fixed
 * order afterwards: the same bits for any nblock and any thread count.
 * The forming host's workers claim the shell blocks after the membranes'
 * (form_explicit.c).
 *
 * Files (private headers of the same names, included by these alone):
 * form_shell.c the set-up, the buffers and the pass's blocks;
 * form_shell_kin.c the geometry and kinematics; form_shell_section.c the
 * vugens_ blocks, the calls' checks, the packaging and probe calls;
 * form_shell_forces.c the transverse shear, hourglass, drilling and nodal
 * forces; form_shell_stable.c the stiffness bounds, rotary inertia and
 * stable increment; form_shell_dashpot.c the rotations' dashpot. */
#ifndef PF_DRIVER_HOSTS_FORM_SHELL_H
#define PF_DRIVER_HOSTS_FORM_SHELL_H

#include <stddef.h>

#include "driver/hosts/form_membrane.h"
#include "driver/hosts/form_mesh.h"
#include "driver/hosts/skyline.h"
#include "driver/hosts/userlib.h"

/* A *SHELL GENERAL SECTION, USER with its *TRANSVERSE SHEAR STIFFNESS. */
typedef struct {
    char name[81];          /* ELSET=: cElsetName */
    char where[300];        /* file:line */
    double thickness;
    double *props;          /* owned */
    int nprops, nstatev;
    double kts[3];          /* K11, K22, K12 (N/mm); all 0: the default */
    pf_form_orient orient;  /* ORIENTATION=: the local 1 axis (none: global x) */
    pf_vugens_fn vugens;    /* the caller binds it */
    double bend, memb;      /* packaging call: dM11/dk11, dN11/de11 */
    double mrow;            /* packaging call: the membrane block's largest row sum */
    double visc[9];         /* probe calls: the viscous part C of ddndde's bending block
                             * (ddndde = K_e + C / dt; row-major, 0 for an elastic law) */
    double wvisc[9];        /* W C + (W C)^T, W = diag(1, 1, 2): the section's part of the
                             * rotations' dashpot (A / 2 of it an element), set with visc */
} pf_form_shsec;

/* The S4R elements of a case: numbers, nodes (indices), section. */
typedef struct {
    int nel, cap;
    int *id, *conn, *sec;
    int nsec;
    pf_form_shsec *secs;
} pf_form_shell_def;

void pf_form_shell_def_free(pf_form_shell_def *d);

typedef struct {
    const pf_form_mesh *mesh;
    const pf_form_shell_def *def;
    int nel, nnode, nsv, nblock;
    double *X0;             /* 9 per element: reference basis rows E1, E2, N */
    double *dn;             /* 8: dN_a/dX_J in E */
    double *area0;
    double *F, *f33;        /* 4 + 1: F of the last increment, thickness stretch */
    double *N, *M, *Q;      /* 3, 3, 2: section forces, moments, shear forces */
    double *H;              /* 5: hourglass forces w, rot1, rot2, mem1, mem2 */
    double *Dr;             /* 4: drilling moments about n at the corners */
    double *sv, *eint, *einel;
    double *wq, *wh;        /* transverse shear and hourglass work (per element) */
    double *tan;            /* 2: the elastic bending row-sum bound (ddndde's bending block
                             * less C / dt) and membrane tangent, last call */
    double *kt, *kr;        /* translational and rotational stiffness bounds */
    double *fe;             /* 24: force and moment on each node (global) */
    double *kin;            /* PF_SHK_N per element: the pass's kinematics (form_shell_kin.h) */
    double *K, *Kdot;       /* 3: curvature k11, k22, k12 (tensor twist; the sum of the
                             * increments handed to vugens_) and its rate dk / dt of the
                             * last increment, in the current basis */
    /* nodes */
    int *on;                /* 1: the node carries rotations */
    double *w, *rot, *I;    /* angular velocity, sum of w dt, rotary inertia */
    double *tn;             /* thickness of its thickest shell */
    double *mint, *react;   /* internal moments, reaction moments (3 per node) */
    int *presc;             /* 3 per node: the index of its *BOUNDARY or -1 */
    int *ne_start, *ne;     /* CSR node -> (element, corner) slots into fe */
    double *blk;            /* vugens_ block buffers (one allocation, nth of them) */
    int *jelem;             /* nth x nblock */
    int nblocks, *blk_first, *blk_n, nth;
    /* the rotations' dashpot, implicit (set up by pf_form_shell_threads when a
     * section has a viscous part, else drow is NULL) */
    int *drow;              /* 3 per node: the dof's row in its system, -1 prescribed/none */
    pf_skyline dash;        /* I / dta + P / 2 over the free rotational dofs */
    double *wbc;            /* 3 per node: the prescribed dofs' next velocities (the caller's) */
    double *dw, *db;        /* 3 per node: the velocity change; the system's right side */
    int ndel, *del;         /* the elements of the viscous sections */
    double *dmap;           /* 45 per listed element: its H (3 x 12) and A sym(W C) of the
                             * last pass, worked out once an increment */
    int dash_bad;           /* a node whose pivot was not positive, -1 none */
    int carried;            /* shells alone: the carrier's increment holds the packaging
                             * call's membrane stiffness (form_shell_alone.h) */
} pf_form_shell;

/* References, the packaging call of every section (an error when its
 * ddndde shows no bending stiffness), default shear stiffness.  An error
 * names the element or the section and its file:line. */
int pf_form_shell_open(pf_form_shell *sh, const pf_form_mesh *mesh,
                       const pf_form_shell_def *def, int nblock, char *err, size_t errlen);
void pf_form_shell_close(pf_form_shell *sh);

/* Shells alone (form_shell_alone.h): from now on the shells' own bound
 * counts only the membrane tangent above the packaging call's, which the
 * carrier's increment holds. */
void pf_form_shell_set_carried(pf_form_shell *sh);

/* The stable increment in three parts, so that the nodes and the elements
 * may be split between threads (form_explicit.c): the rotary inertia of
 * the nodes k0 .. k1 - 1 from the nodal masses m and the translational
 * stable increment d_m; once every node has its inertia, the largest
 * frequency squared of the elements e0 .. e1 - 1 (0 when none); from the
 * largest over all of them, the combined bound 1 / sqrt(1/d_m^2 +
 * 1/dt_s^2).  The largest is the same for any split (a maximum). */
void pf_form_shell_inertia(pf_form_shell *sh, const double *m, double d_m, int k0, int k1);
double pf_form_shell_lam(const pf_form_shell *sh, const double *m, int e0, int e1);
double pf_form_shell_stable(double lmax, double d_m);

/* All shells at the nodes x with the velocities v (3 per node) and the
 * shell's angular velocities over the increment dt ending at t: their
 * forces added into fint, moments into mint.  -1 naming the element.
 * The blocks, then pf_form_shell_gather. */
int pf_form_shell_pass(pf_form_shell *sh, const double *x, const double *v, double t,
                       double dt, long inc, double *fint, char *err, size_t errlen);

/* Buffers for nth threads, and the dashpot's system (after the *BOUNDARY
 * rotations are in presc, before the time loop).  0, or -1 out of memory. */
int pf_form_shell_threads(pf_form_shell *sh, int nth);
/* With drow: the rotations' dashpot over the next half-increment dta made
 * implicit (the head comment, "Rotary inertia"), wbc holding the
 * prescribed dofs' new velocities: mint becomes the moments whose explicit
 * update gives its velocities (and the prescribed dofs' reactions).  A
 * pivot that is not positive (rounding only) leaves mint as it was and
 * fails the next pass naming the node. */
void pf_form_shell_dashpot(pf_form_shell *sh, double dta);
/* Block k (0 .. nblocks - 1) on thread tid's buffers: its elements' state
 * and corner forces.  -1 naming the element (no increment in the message). */
int pf_form_shell_block(pf_form_shell *sh, int k, int tid, const double *x, const double *v,
                        double t, double dt, long inc, char *err, size_t errlen);
/* The corners' forces into fint (added) and the moments into mint of the
 * nodes k0 .. k1 - 1, each node's corners in a fixed order: a node's sums
 * depend on it alone, so the nodes may be split between threads. */
void pf_form_shell_gather(pf_form_shell *sh, double *fint, int k0, int k1);

/* Rotational kinetic energy, section + transverse shear energy, hourglass. */
void pf_form_shell_energies(const pf_form_shell *sh, double *ke, double *se, double *ae);
/* Element e's current basis (rows f1, f2, n) of the last pass; zeros
 * before the first. */
const double *pf_form_shell_basis(const pf_form_shell *sh, int e);

#endif
