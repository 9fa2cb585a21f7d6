#include "driver/hosts/form_coulomb.h"

int pf_form_coulomb(double ft[3], const double n[3], const double ds[3], double kt, double lim,
                    double *dissipated, double *mag)
{
    return pf_form_coulomb_inline(ft, n, ds, kt, lim, dissipated, mag);
}
