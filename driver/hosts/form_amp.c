#include "driver/hosts/form_amp.h"

double pf_form_amp_value(const pf_form_amp *a, double t)
{
    if (!a)
        return 1.0;
    if (t <= a->t[0])
        return a->a[0];
    for (int i = 1; i < a->n; i++)
        if (t <= a->t[i]) {
            double da = a->a[i] - a->a[i - 1], dt = a->t[i] - a->t[i - 1];
            if (a->definition == PF_FORM_AMP_TABULAR)    /* as it always was, bit for bit */
                return a->a[i - 1] + da * (t - a->t[i - 1]) / dt;
            double xi = (t - a->t[i - 1]) / dt;
            return a->a[i - 1] + da * (xi * xi * xi * (10.0 + xi * (-15.0 + 6.0 * xi)));
        }
    return a->a[a->n - 1];
}
