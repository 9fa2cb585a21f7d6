/* Test support: the woven membrane's closed form under the ideal trellis. */
#ifndef PF_TESTS_WOVEN_EXACT_H
#define PF_TESTS_WOVEN_EXACT_H

/* s^12(g) = int_0^g G12(x) cos(x) dx for PF_WOVEN props (its G12
 * polynomial) by 40-point Gauss-Legendre (GSL): the integrand is entire and
 * g <= 0.8 in the tests, so this is exact to rounding. */
double woven_s12_exact(const double *props, double g);

#endif
