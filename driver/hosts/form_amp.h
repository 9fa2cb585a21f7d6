#ifndef PF_DRIVER_HOSTS_FORM_AMP_H
#define PF_DRIVER_HOSTS_FORM_AMP_H

/* Amplitudes of the forming host's boundary conditions and loads, as
 * Abaqus' *AMPLITUDE: a multiplier of the prescribed value against step
 * time. */

#include "driver/hosts/form_mesh.h"

/* A tabular amplitude (linear between points, constant outside). */
typedef struct {
    char name[PF_FORM_NAME_MAX];
    int n;
    double *t, *a;
} pf_form_amp;

double pf_form_amp_value(const pf_form_amp *a, double t);

#endif
