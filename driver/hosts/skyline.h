/* A symmetric positive definite matrix in profile (skyline) storage, its
 * Cholesky factor in place and the solves with it.
 *
 * Why this storage: the forming host's shells solve one such system an
 * increment (the rotations' dashpot, form_shell.h), whose pattern is fixed
 * by the mesh and whose values change with the geometry; the profile of a
 * mesh in a bandwidth-reducing order (reverse Cuthill-McKee, George and
 * Liu 1981, "Computer solution of large sparse positive definite
 * systems") holds the factor without fill outside it, with no pivoting
 * and no allocation after the open.  Cost: the factor n b^2 / 2 flops and
 * a solve 2 n b, b the mean row length of the profile. */
#ifndef PF_DRIVER_HOSTS_SKYLINE_H
#define PF_DRIVER_HOSTS_SKYLINE_H

#include <stddef.h>

typedef struct {
    int n;
    int *first;     /* row i holds columns first[i] .. i */
    size_t *at;     /* row i's entries at L[at[i] - i + j], j = first[i] .. i (diagonal at at[i]) */
    double *L;
} pf_skyline;

/* The profile of n rows with these first columns (first[i] <= i), zeroed
 * (the caller adds a(i, j), i >= j, into L[at[i] - i + j]).  0, or -1 out
 * of memory. */
int pf_skyline_open(pf_skyline *s, int n, const int *first);
void pf_skyline_close(pf_skyline *s);
void pf_skyline_zero(pf_skyline *s);
/* L L^T = a in place.  -1 when a pivot is not positive (row in *row). */
int pf_skyline_factor(pf_skyline *s, int *row);
/* b := a^-1 b with the factor. */
void pf_skyline_solve(const pf_skyline *s, double *b);

/* The reverse Cuthill-McKee order of a graph of n vertices (CSR adjacency
 * start, adj): perm[k] the vertex at position k; work holds n ints.
 * Each component from a vertex of least degree, neighbours by degree. */
void pf_skyline_rcm(int n, const int *start, const int *adj, int *perm, int *work);

#endif
