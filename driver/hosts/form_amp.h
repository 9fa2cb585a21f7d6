#ifndef PF_DRIVER_HOSTS_FORM_AMP_H
#define PF_DRIVER_HOSTS_FORM_AMP_H

/* Amplitudes of the forming host's boundary conditions and loads, as
 * Abaqus' *AMPLITUDE: a multiplier of the prescribed value against step
 * time. */

#include "driver/hosts/form_mesh.h"

/* How the amplitude goes between its points. */
enum {
    PF_FORM_AMP_TABULAR = 0,    /* linear */
    /* Abaqus' SMOOTH STEP: A_i + (A_{i+1} - A_i) xi^3 (10 - 15 xi + 6 xi^2),
     * xi = (t - t_i) / (t_{i+1} - t_i): first and second derivatives zero at
     * every point, so a displacement that follows it starts and stops at rest
     * without a jump of acceleration. */
    PF_FORM_AMP_SMOOTH_STEP = 1
};

/* An amplitude through its points, constant outside them. */
typedef struct {
    char name[PF_FORM_NAME_MAX];
    int definition;    /* PF_FORM_AMP_* */
    int n;
    double *t, *a;
} pf_form_amp;

/* The amplitude at t; 1 for no amplitude (a NULL a). */
double pf_form_amp_value(const pf_form_amp *a, double t);

#endif
