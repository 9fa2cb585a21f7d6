#include "driver/hosts/form_amp.h"

double pf_form_amp_value(const pf_form_amp *a, double t)
{
    if (!a)
        return 1.0;
    if (t <= a->t[0])
        return a->a[0];
    for (int i = 1; i < a->n; i++)
        if (t <= a->t[i])
            return a->a[i - 1] + (a->a[i] - a->a[i - 1]) * (t - a->t[i - 1]) /
                                     (a->t[i] - a->t[i - 1]);
    return a->a[a->n - 1];
}
