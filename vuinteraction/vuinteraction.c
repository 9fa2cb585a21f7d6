/* vuinteraction_: Abaqus/Explicit general-contact user interaction.  The
 * argument list is RECONSTRUCTED (docs/abaqus.md section 7: no public page
 * gives it); the prototype is in plyform/abaqus.h and every layout fact this adapter
 * relies on is here, each marked [V] verbatim in the Abaqus VUINTERACTION
 * page, [S] as in the documented sibling VFRICTION / VUINTER, or [I] inferred:
 *   nBlock contact (proximity) points [V wording; I for the name]
 *   arrays point-major: a(i, k) of a(nDir, nBlock) is a[i + k*nDir] [S]
 *   rData = (timStep, timGlb, dTimCur, tracking thickness): dt = rData(3) [S],
 *       tracking thickness rData(4) [V]
 *   dircos(nDir, nDir, nBlock): dircos(:, 1, k) the normal, dircos(:, 2.., k)
 *       the tangents t1 (t2) [I, as VUINTER's alocaldir]
 *   rdisp(1, k) > 0 overclosure (current); drdisp(2.., k) slip increments of
 *       the slave relative to the master along t1 (t2) [I, as VUINTER]
 *   stress(1, k) contact pressure (> 0 compressive), stress(2.., k) the
 *       tangential traction on the slave along t1 (t2), opposing its slip [I]
 *   state(nStates, nNodState, nBlock): the PF_FRIC state in state(:, 1, k) [S]
 *   sed(k): elastic energy per area at the end (overwritten); sfd(k):
 *       dissipation of the increment, friction plus what separation
 *       releases (there is no spd); fluxSlv, fluxMst: 0 [I]
 *   tempSlv(k): the temperature (if nTemp >= 1) [S]
 * Points with a gap and no adhesive bond get zero tractions. */
#include <plyform/abaqus.h>

#include "core/msg.h"
#include "vuinteraction/entry.h"

#include <stddef.h>

void vuinteraction_(pf_real *stress, pf_real *fluxSlv, pf_real *fluxMst, pf_real *sed,
                    pf_real *sfd, pf_real *state, const int *nBlock, const int *nBlockAnal,
                    const int *nBlockEdge, const int *nNodState, const int *nNodSlv,
                    const int *nNodMst, const int *nDir, const int *nStates, const int *nProps,
                    const int *nTemp, const int *nFields, const int *jFlags,
                    const pf_real *rData, const char *surfInt, const char *surfSlv,
                    const char *surfMst, const int *jConSlvUid, const int *jConMstUid,
                    const pf_real *props, const pf_real *rdisp, const pf_real *drdisp,
                    const pf_real *dircos, const pf_real *area, const pf_real *tempSlv,
                    const pf_real *tempMst, const pf_real *fieldSlv, const pf_real *fieldMst,
                    pf_strlen surfInt_len, pf_strlen surfSlv_len, pf_strlen surfMst_len)
{
    (void)nBlockAnal, (void)nBlockEdge, (void)nNodSlv, (void)nNodMst, (void)nFields;
    (void)jFlags, (void)surfSlv, (void)surfMst, (void)jConSlvUid, (void)jConMstUid;
    (void)area, (void)tempMst, (void)fieldSlv, (void)fieldMst, (void)surfSlv_len;
    (void)surfMst_len;
    pf_icall c = {"VUINTERACTION", surfInt, pf_fortran_len(surfInt_len)};
    const int nd = *nDir, nsv = *nStates, nns = *nNodState;
    pf_fric_params m;
    if (!pf_icall_begin(&c, props, *nProps, nsv, nd, nd - 1, *nTemp, &m))
        return;
    pf_iblock blk = {*nBlock, nd, rData[2], rdisp, drdisp, dircos,
                     *nTemp >= 1 ? tempSlv : NULL, stress, state, sed, sfd, NULL,
                     (size_t)nns * (size_t)nsv};
    if (!pf_icall_penalty_block(&c, &m, &blk))
        return;
    for (int k = 0; k < *nBlock; k++)
        fluxSlv[k] = fluxMst[k] = 0;
}
