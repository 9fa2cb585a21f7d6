/* UGENS and VUGENS component layouts: the one place that knows them (used by
 * the adapters to unpack and by the section hosts to pack).  Evidence:
 * docs/abaqus.md sections 5 and 6; the prototypes in
 * include/plyform/abaqus.h.
 *
 * UGENS (Abaqus/Standard), 3D shells: ndi = 2, nshr = 1, nsecv = 6.
 *   force  = [N11, N22, N12, M11, M22, M12]
 *   stran, dstran = [e11, e22, g12, k11, k22, 2 k12]: ENGINEERING membrane
 *     shear and twist (documented).
 *   ddndde(nsecv, nsecv), column-major: d force_i / d stran_j at
 *     ddndde[i + nsecv j], in the same engineering measures.
 *   dfgrd(3, 3), column-major F_ij at dfgrd[i + 3 j]: the deformation gradient
 *     of the reference surface in the local shell basis [inferred from the
 *     name; the in-plane 2x2 part is used].
 *
 * VUGENS (Abaqus/Explicit), 3D shells: ndir = 2, nshr = 1.  Blocks are
 * column-major: component j of point k at a[k + j nblock].
 *   strainInc(nblock, 4) = [de11, de22, de33 (thickness), de12] TENSOR shear
 *     (documented); de33 written back (incompressibility).
 *   curvInc(nblock, 3) = [dk11, dk22, dk12]: the twist taken as a TENSOR
 *     component like the shear [RECONSTRUCTED: not stated by the docs].
 *   defgradOld/New(nblock, 5) = [F11, F22, F33, F12, F21], the VUMAT shell
 *     order [RECONSTRUCTED].
 *   forceOld/New, momentOld/New(nblock, 3) = [11, 22, 12] [RECONSTRUCTED].
 *   ddndde(nblock, 6, 6): [k + nblock (i + 6 j)] = d [N; M]_i / d [e; k]_j,
 *     tensor measures, symmetric [RECONSTRUCTED].
 *   stateOld/New(nblock, nstatev), enerInternOld/New, enerInelasOld/New(nblock)
 *     per unit reference area [RECONSTRUCTED]. */
#ifndef PF_VUGENS_LAYOUT_H
#define PF_VUGENS_LAYOUT_H

#define PF_GENS_NSECV 6         /* [N11, N22, N12, M11, M22, M12] */
#define PF_VUGENS_NSTRAIN 4     /* e11, e22, e33, e12 */
#define PF_VUGENS_NFORCE 3      /* 11, 22, 12 */
#define PF_VUGENS_NDEFGRAD 5    /* F11, F22, F33, F12, F21 */
#define PF_VUGENS_E33 2         /* slot of the thickness strain in strainInc */

/* Row-major (i, j) of each defgrad slot. */
static const int pf_vugens_def_ij[PF_VUGENS_NDEFGRAD][2] = {
    {0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 0}};

/* An in-plane F (row-major 2x2) and the thickness stretch f33 into slot i
 * of a defgradOld/New block of n points: the one packer both hosts use. */
static inline void pf_vugens_pack_defgrad(double *a, int n, int i, const double F[4], double f33)
{
    const double F9[9] = {F[0], F[1], 0.0, F[2], F[3], 0.0, 0.0, 0.0, f33};
    for (int j = 0; j < PF_VUGENS_NDEFGRAD; j++)
        a[i + j * n] = F9[3 * pf_vugens_def_ij[j][0] + pf_vugens_def_ij[j][1]];
}

static inline int pf_ugens_layout_ok(int ndi, int nshr, int nsecv)
{
    return ndi == 2 && nshr == 1 && nsecv == PF_GENS_NSECV;
}

static inline int pf_vugens_layout_ok(int ndir, int nshr)
{
    return ndir == 2 && nshr == 1;
}

#endif
