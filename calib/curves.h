/* Measured curves for identification: one CSV, one row per point, a curve
 * id column, condition columns (speed, temperature, ...), the abscissa and
 * the response; the fit's window applied at load time. */
#ifndef PF_CALIB_CURVES_H
#define PF_CALIB_CURVES_H

#include <stddef.h>

#include "calib/measure.h"

#define PF_CURVE_MAX_COND 4

typedef struct {
    char id[64];
    double cond[PF_CURVE_MAX_COND];   /* the curve's condition values (first row's) */
    int n;
    double *x, *y;                    /* points inside the window, file order */
} pf_curve;

typedef struct {
    int ncurves, ncond;
    int hold;                         /* the condition a gap diagnosis holds out and groups
                                       * its regimes by (an index of cond; 0 unless its plan
                                       * names another: *GAP, BY=) */
    char cond_names[PF_CURVE_MAX_COND][32];
    pf_curve *c;
} pf_curves;

/* curve_col NULL: the whole file is one curve.  x_col/y_col by name; 0 on
 * success, -1 with "path: ..." otherwise (unknown column, empty curve). */
int pf_curves_load(const char *path, const char *curve_col, const char *x_col,
                   const char *y_col, const char *const *cond_cols, int ncond,
                   const pf_window *w, pf_curves *out, char *err, size_t errlen);
void pf_curves_free(pf_curves *cs);

#endif
