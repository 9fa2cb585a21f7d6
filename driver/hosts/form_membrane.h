/* The membrane elements of the forming host: M3D4R (4 nodes, one
 * integration point, hourglass control) and M3D3 (3 nodes, constant
 * strain), corotational, their material points driven through a VUMAT in
 * blocks exactly as driver/hosts/xblock.h packs them.
 *
 * Kinematics of an element (one point at its centre):
 *   reference basis E1, E2, N: N the normal of the node order, E1 the
 *   orientation's (or global x's) projection on the element, turned by the
 *   orientation's angle about N, E2 = N x E1;
 *   G_J = sum_a x_a dN_a/dX_J (J = 1, 2 in E1, E2), n = G_1 x G_2 / |...|;
 *   current basis e_i = the reference basis carried to n by the smallest
 *   rotation (so a blank lying in a plane keeps its in-plane axes);
 *   F = [e_i . G_J] (2x2) with F33 the material's thickness stretch.
 * From F the VUMAT gets what the material-point host gives it (U, strainInc
 * and relSpinInc from U, the packaging call; F = R U in the closed form of an
 * in-plane F, driver/hosts/xblock.h); its stress, in the
 * Green-Naghdi basis R of F = R U, is turned to the current basis and gives
 * the nodal forces f_a = V (sigma . F^-T dN_a/dX) with V = A0 h0 det F.
 * Stress, U and the stress power do not depend on the current basis chosen
 * (only defgrad's left index does): it is a frame of the output only.
 *
 * Hourglass control (M3D4R): the Flanagan-Belytschko (1981) hourglass
 * vectors gamma_a = (h_a - (h . X_J) dN_a/dX_J)/4, h = (1, -1, 1, -1):
 * gamma is orthogonal to every linear field, so the control never acts on a
 * homogeneous deformation (the patch test is unaffected), nor on a flat
 * element's rigid and draping motions.  The mode rate q_i = sum_a (v_a .
 * e_i) gamma_a resists in the two in-plane directions and, at 1e-4 of
 * that, along the normal (the out-of-plane checkerboard is a zero-energy
 * mode of the one-point element too and grows under a punch without it).
 * Three forms, as *SECTION CONTROLS, HOURGLASS= chooses:
 *   STIFFNESS (the default): Q += k q dt, elastic, its energy Q^2 / 2k;
 *     k = s r G h0 A0 sum_a |dN_a/dX|^2 with r G the hourglass modulus:
 *     the *HOURGLASS STIFFNESS value when given, else r = 0.005 (Abaqus'
 *     default membrane hourglass scaling of the initial shear modulus) times
 *     the material's G below; s the DISPLACEMENT HOURGLASS factor (1).
 *     Abaqus scales with G, not with a stiffer modulus, because the mode
 *     is a shear-like distortion: scaled with the woven fabric's yarn
 *     modulus (35,400 MPa against a shear stiffness ~0.05 MPa) the control
 *     stiffens the drape and holds most of the internal energy.
 *   VISCOUS: Q = c q, c = s 0.1 h0 A0 sqrt(sum_a |dN_a/dX|^2) rho c_d (rho
 *     the scaled density, c_d the wave speed below), Flanagan and
 *     Belytschko's viscous form with their middle coefficient 0.1; its work
 *     is dissipated.
 *   ENHANCED: in the plane the assumed-strain control of
 *     driver/hosts/form_hourglass.h (k_J from the material's uniaxial
 *     moduli Ebar_J of the packaging call along the element's own axes and
 *     the element's geometry, a total form in the reference); along the
 *     normal the STIFFNESS form's.
 * ALLAE is the stiffness form's energy plus the viscous form's work, or the
 * assumed field's strain energy plus the normal control's.
 *
 * Wave-speed modulus M (per material, for the stable increment, the bulk
 * viscosity and the hourglass): from the packaging call, whose block holds
 * four points with the fictitious in-plane strains 1e-6 x (1,0,0), (0,1,0),
 * (1,1,0) and a pure shear: M = max |dsigma| / |deps| (tensor norms).  For
 * isotropic plane stress that is E/(1 - nu), the equal-biaxial (dilatational)
 * modulus; for the woven fabric the yarn modulus.  Shear modulus G (for the
 * hourglass stiffness): d sigma12 / d gamma12 of the same call's pure-shear
 * point, stressNew(4, 4) / (2 strainInc(4, 4)) with strainInc(4, 4) = 1e-6
 * (gamma12 = 2e-6): PF_ISO's E / 2(1 + nu), PF_WOVEN's G12(0) = c0.
 * Uniaxial moduli Ebar_J (for ENHANCED): C_JJ - C_JK C_KJ / C_KK from the
 * points strained along 1 alone and 2 alone, along an element's axes at
 * theta to the section's 1 / S'_JJ from those and G (form_hourglass.h).
 *
 * Nothing here allocates after pf_form_membrane_open. */
#ifndef PF_DRIVER_HOSTS_FORM_MEMBRANE_H
#define PF_DRIVER_HOSTS_FORM_MEMBRANE_H

#include <stddef.h>

#include "driver/hosts/form_mesh.h"
#include "driver/hosts/form_warp.h"
#include "driver/hosts/material.h"
#include "driver/hosts/xblock.h"

/* Reference frames of the sections: the orientation's 1 axis (projected on
 * each element) and an angle about the normal; none: global x. */
typedef struct {
    double a[3];
    double angle;           /* rad */
    int given;              /* 0: Abaqus' default (global x, or z near x) */
} pf_form_orient;

/* Reference basis of an element with unit normal N (rows E1, E2, N): E1
 * from the orientation (Abaqus' default: global x projected, global z when
 * x is within 0.1 deg of the normal), turned by its angle about N.  -1
 * when the orientation's 1 axis is along N (not in the element's plane).
 * The membranes' and the shells' (form_shell.c). */
int pf_form_ref_basis(const pf_form_orient *o, const double N[3], double E[9]);

typedef struct {
    const pf_material *mat;
    pf_vumat_fn vumat;
    char name[80];          /* blank padded, upper case */
    double modulus;         /* M, from the packaging call */
    double shear;           /* G, from the packaging call */
    double vtime;           /* V / M, the viscous part's time (form_viscous.h; 0: none) */
    double ebar[2];         /* uniaxial moduli along 1 and 2 (0: none), packaging call */
    double tangent[2][2];   /* d sigma_II / d eps_JJ there (ENHANCED's turned moduli) */
    /* 1: no law, the carrier of shells alone (driver/hosts/form_shell_alone.h):
     * its elements lump the shell section's mass, give the contact its
     * thickness and faces and M its in-plane wave speed, and are in no block
     * (no vumat_ call, no force, no hourglass control). */
    int carrier;
} pf_form_matl;

/* Hourglass control of a section (*SECTION CONTROLS, *HOURGLASS
 * STIFFNESS); zeros are the defaults. */
typedef struct {
    int viscous;            /* 1: VISCOUS */
    int enhanced;           /* 1: ENHANCED (neither: STIFFNESS) */
    double scale;           /* DISPLACEMENT HOURGLASS factor s (0: 1) */
    double stiffness;       /* r G of *HOURGLASS STIFFNESS (0: 0.005 G) */
} pf_form_hgctl;

/* Per-element section, as *MEMBRANE SECTION gives it. */
typedef struct {
    int mat;                /* index into the materials */
    double thickness;
    pf_form_orient orient;
    pf_form_hgctl hg;
} pf_form_section;

typedef struct {
    const pf_form_mesh *mesh;
    int nelem, nmat, nsv;   /* nsv: state stride (largest nstatev) */
    pf_form_matl *matl;
    const pf_form_section *sec;  /* nelem */
    /* reference, per element */
    double *dn;             /* 8: dN_a/dX_J in the reference basis */
    double *hg;             /* 4: Flanagan-Belytschko gamma (0 for M3D3) */
    double *E;              /* 9: rows E1, E2, N */
    double *area0, *mscale; /* mscale: mass-scaling factor (1 = none) */
    double *khg;            /* hourglass k, or viscous c / sqrt(mscale) */
    double *kenh;           /* 2: ENHANCED's in-plane k_1, k_2 (form_hourglass.h) */
    double *hgax;           /* 2: ENHANCED's element axes, cos and sin of theta */
    double *dnax;           /* 8: dN_a/dX_K along them (dn when theta = 0) */
    double *kap;            /* 2: the warp's kappa_J (form_warp.h; M3D4R) */
    /* state, per element */
    double *F, *U;          /* 9 each: F = R U in the current / GN bases */
    double *R;              /* 4: R's in-plane block 11, 12, 21, 22 (R13 .. R32 0, R33 1) */
    double *frame;          /* 9: current basis rows e1, e2, n */
    double *s;              /* 4: stress 11, 22, 33, 12 in the GN basis */
    double *sv, *eint, *einel;
    double *Q;              /* 3: hourglass force in e1, e2, n */
    double *whg;            /* viscous hourglass work, accumulated */
    double *wenh;           /* ENHANCED's in-plane energy W at the last increment */
    /* answers of the last increment, per element */
    double *fe;             /* 12: internal force on each node (global) */
    double *dte;            /* stable increment */
    double *lchar;          /* characteristic length */
    double *wse, *wvd;      /* stress and bulk-viscosity work, accumulated */
    /* the increment's kinematics, from staging to the forces, per element */
    double *sw;             /* 2: the warp's s_J (1: flat, M3D3) */
    double *grad;           /* 8: grad_x N_a = F^-T dN_a/dX (4 x 2) */
    pf_form_warp_geom *geom;     /* the warp measure (M3D4R) */
    /* blocks: elements grouped by material, nblock at most per block */
    int nblocks, *blk_first, *blk_n, *blk_mat, *order;
    /* each block's smallest dte after its last pass and its lowest element
     * attaining it (pf_form_membrane_stable) */
    double *blk_dte;
    int *blk_dte_e;
    int nblock;
    double bulk_b1;         /* linear bulk viscosity (the time loop sets it) */
} pf_form_membrane;

/* Sets up the reference of every element (errors: an element of zero area,
 * inverted or not convex, an orientation along the normal, an M3D4R with
 * the stiffness or enhanced form whose material shows no shear stiffness
 * and no *HOURGLASS STIFFNESS, or with the enhanced form and no positive
 * uniaxial stiffness along the section's or the element's axes), the
 * blocks, and makes the packaging call of every material.  w: one block
 * buffer of nblock points (max nstatev), used for the packaging call. */
int pf_form_membrane_open(pf_form_membrane *mb, const pf_form_mesh *mesh,
                          const pf_form_section *sec, pf_form_matl *matl, int nmat, int nblock,
                          char *err, size_t errlen);
void pf_form_membrane_close(pf_form_membrane *mb);
/* A block buffer the size this membrane set needs. */
int pf_form_membrane_work(const pf_form_membrane *mb, pf_xblock *w);

/* Block b at the nodes x (3 per node), moved with the velocities v over the
 * increment dt ending at time t: kinematics, one vumat_ call, element forces
 * fe, stable increments dte, energies.  -1 with a message naming the element. */
int pf_form_membrane_block(pf_form_membrane *mb, int b, pf_xblock *w, const double *x,
                           const double *v, double t, double dt, char *err, size_t errlen);

/* The smallest dte and (*elem) the lowest element attaining it, from the
 * blocks' minima of their last pass: the answer of one loop over the
 * elements with strict <, without reading every element's dte again.
 * Only when the blocks hold every element and every dte is that of the
 * last pass (not after init_dt or a mass scaling). */
double pf_form_membrane_stable(const pf_form_membrane *mb, int *elem);

/* Characteristic lengths and stable increments (dte, with the current mass
 * scaling) of the reference configuration, before the first increment. */
void pf_form_membrane_init_dt(pf_form_membrane *mb);
/* Mass of element e (density x mscale x A0 x h0). */
double pf_form_membrane_mass(const pf_form_membrane *mb, int e);
/* Output quantities of element e: global Cauchy stress and log strain
 * (11, 22, 33, 12, 23, 31), the shear angle between the section's 1 and 2
 * directions (rad, positive when they close) and the thickness. */
void pf_form_membrane_output(const pf_form_membrane *mb, int e, double S[6], double LE[6],
                             double *shear, double *thickness);
/* Hourglass energy (ALLAE) of element e: the stiffness form's elastic
 * energy, the viscous form's work, or ENHANCED's W plus its normal part. */
double pf_form_membrane_hg_energy(const pf_form_membrane *mb, int e);

#endif
