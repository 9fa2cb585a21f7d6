/* Coulomb friction with penalty stick, the one return map of the forming
 * host's penalty contacts (the tools, driver/hosts/form_contact.h, and the
 * plies of a stack, driver/hosts/form_plies.h): the trial force is the last
 * tangential force turned to the current tangent plane less kt times the
 * tangential slip increment; kept when within the cone mu N (stick), scaled
 * back to it otherwise (slip), the slip beyond the spring's part,
 * (|trial| - mu N) / kt, dissipating mu N times its length. */
#ifndef PF_DRIVER_HOSTS_FORM_COULOMB_H
#define PF_DRIVER_HOSTS_FORM_COULOMB_H

#include <math.h>

/* ft in: the last tangential force, out: the new one; n the unit normal, ds
 * the tangential slip increment, kt the stick stiffness, lim = mu N.
 * Adds the increment's dissipation to *dissipated, sets *mag = |ft|;
 * returns 1 when slipping, 0 when stuck. */
int pf_form_coulomb(double ft[3], const double n[3], const double ds[3], double kt, double lim,
                    double *dissipated, double *mag);

/* pf_form_coulomb itself, inline for the tools' contact loop over its nodes
 * (a call there makes the loop store and reload its sums and constants: no
 * floating-point register survives a call). */
static inline int pf_form_coulomb_inline(double ft[3], const double n[3], const double ds[3],
                                         double kt, double lim, double *dissipated,
                                         double *mag)
{
    double on = ft[0] * n[0] + ft[1] * n[1] + ft[2] * n[2];
    for (int r = 0; r < 3; r++)
        ft[r] = ft[r] - on * n[r] - kt * ds[r];
    *mag = sqrt(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]);
    if (!(*mag > lim))
        return 0;
    for (int r = 0; r < 3; r++)
        ft[r] *= lim / *mag;
    *dissipated += lim * (*mag - lim) / kt;
    *mag = lim;
    return 1;
}

#endif
