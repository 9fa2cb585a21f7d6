#include "driver/hosts/form_shell_alone.h"

#include "core/tensor.h"
#include "vumat/layout.h"

#include <math.h>
#include <stdio.h>

int pf_form_shell_carry(pf_form_membrane *mb, pf_form_shell *sh, char *err, size_t errlen)
{
    int any = 0;
    for (int k = 0; k < mb->nmat; k++)
        any |= mb->matl[k].carrier;
    if (!any)
        return 0;
    if (!sh || sh->nel != mb->nelem) {
        snprintf(err, errlen, "forming host: the shells' carrier holds %d elements, the "
                 "shells %d", mb->nelem, sh ? sh->nel : 0);
        return -1;
    }
    for (int e = 0; e < mb->nelem; e++) {
        pf_form_matl *ml = &mb->matl[mb->sec[e].mat];
        const pf_form_shsec *s = &sh->def->secs[sh->def->sec[e]];
        if (sh->def->id[e] != mb->mesh->elem_id[e] || !ml->carrier) {
            snprintf(err, errlen, "forming host: element %d is not carried by shell element "
                     "%d", mb->mesh->elem_id[e], sh->def->id[e]);
            return -1;
        }
        if (!(s->memb > 0.0)) {
            snprintf(err, errlen, "shell section %s (%s): shells alone (no membrane elements "
                     "on their nodes) need the section's membrane stiffness, and its "
                     "packaging call gives dN11/de11 = %g (PF_BEND_*: give Em > 0; Em = 0 is "
                     "the bending-only section of shells on membranes)", s->name, s->where,
                     s->memb);
            return -1;
        }
        ml->modulus = s->memb / s->thickness;
    }
    pf_form_shell_set_carried(sh);
    return 0;
}

/* A (symmetric, in the shell's current basis f) to global components. */
static void to_global(const double f[9], const double A[9], double out[6])
{
    double Q[9], G[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            Q[3 * i + j] = f[3 * j + i];   /* columns f1, f2, n */
    pf_mat3_rotate(Q, A, G);
    for (int j = 0; j < 6; j++)
        out[j] = G[PF_IDX(pf_xsym_ij[j][0], pf_xsym_ij[j][1])];
}

void pf_form_shell_cell(const pf_form_shell *sh, int e, double S[6], double LE[6],
                        double *shear, double *thickness)
{
    const pf_form_shsec *s = &sh->def->secs[sh->def->sec[e]];
    const double *U = sh->F + 4 * e, *N = sh->N + 3 * e, *f = pf_form_shell_basis(sh, e);
    double th = s->thickness * sh->f33[e], u12 = 0.5 * (U[1] + U[2]);
    double U3[9] = {U[0], u12, 0.0, u12, U[3], 0.0, 0.0, 0.0, sh->f33[e]}, L[9];
    double Sl[9] = {N[0] / th, N[2] / th, 0.0, N[2] / th, N[1] / th, 0.0, 0.0, 0.0, 0.0};
    pf_mat3_sym_log(U3, L);
    to_global(f, Sl, S);
    to_global(f, L, LE);
    double c12 = U[0] * u12 + u12 * U[3];
    double l1 = sqrt(U[0] * U[0] + u12 * u12), l2 = sqrt(u12 * u12 + U[3] * U[3]);
    *shear = asin(fmax(-1.0, fmin(1.0, c12 / (l1 * l2))));
    *thickness = th;
}
