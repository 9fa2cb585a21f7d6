#include "driver/hosts/skyline.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int pf_skyline_open(pf_skyline *s, int n, const int *first)
{
    memset(s, 0, sizeof *s);
    s->n = n;
    s->first = malloc(((size_t)n + 1) * sizeof(int));
    s->at = malloc(((size_t)n + 1) * sizeof(size_t));
    if (!s->first || !s->at) {
        pf_skyline_close(s);
        return -1;
    }
    size_t len = 0;
    for (int i = 0; i < n; i++) {
        s->first[i] = first[i];
        len += (size_t)(i - first[i]) + 1;
        s->at[i] = len - 1;
    }
    if (!(s->L = calloc(len + 1, sizeof(double)))) {
        pf_skyline_close(s);
        return -1;
    }
    return 0;
}

void pf_skyline_close(pf_skyline *s)
{
    free(s->first), free(s->at), free(s->L);
    memset(s, 0, sizeof *s);
}

void pf_skyline_zero(pf_skyline *s)
{
    if (s->n > 0)
        memset(s->L, 0, (s->at[s->n - 1] + 1) * sizeof(double));
}

/* Row-wise (Crout) Cholesky: row i's entries from the rows above it, each
 * dot product over the two rows' common profile. */
int pf_skyline_factor(pf_skyline *s, int *row)
{
    double *L = s->L;
    for (int i = 0; i < s->n; i++) {
        const int fi = s->first[i];
        double *ri = L + s->at[i] - i;          /* ri[j]: entry (i, j) */
        for (int j = fi; j <= i; j++) {
            const int fj = s->first[j], k0 = fi > fj ? fi : fj;
            const double *rj = L + s->at[j] - j;
            double a = ri[j];
            for (int k = k0; k < j; k++)
                a -= ri[k] * rj[k];
            if (j < i) {
                ri[j] = a / rj[j];
            } else if (a > 0.0) {
                ri[i] = sqrt(a);
            } else {
                *row = i;
                return -1;
            }
        }
    }
    return 0;
}

void pf_skyline_solve(const pf_skyline *s, double *b)
{
    const double *L = s->L;
    for (int i = 0; i < s->n; i++) {            /* L y = b */
        const double *ri = L + s->at[i] - i;
        double a = b[i];
        for (int k = s->first[i]; k < i; k++)
            a -= ri[k] * b[k];
        b[i] = a / ri[i];
    }
    for (int i = s->n - 1; i >= 0; i--) {       /* L^T x = y, column by column */
        const double *ri = L + s->at[i] - i;
        b[i] /= ri[i];
        for (int k = s->first[i]; k < i; k++)
            b[k] -= ri[k] * b[i];
    }
}

static int degree(const int *start, int v)
{
    return start[v + 1] - start[v];
}

void pf_skyline_rcm(int n, const int *start, const int *adj, int *perm, int *work)
{
    int *seen = work, tail = 0;
    memset(seen, 0, (size_t)n * sizeof(int));
    for (int v = 0; v < n; v++)     /* the isolated vertices at once: no search for each */
        if (degree(start, v) == 0)
            seen[v] = 1, perm[tail++] = v;
    while (tail < n) {
        int root = -1;
        for (int v = 0; v < n; v++)
            if (!seen[v] && (root < 0 || degree(start, v) < degree(start, root)))
                root = v;
        seen[root] = 1, perm[tail++] = root;
        for (int head = tail - 1; head < tail; head++) {
            const int v = perm[head], from = tail;
            for (int j = start[v]; j < start[v + 1]; j++) {
                int u = adj[j];
                if (seen[u])
                    continue;
                seen[u] = 1;
                int p = tail++;     /* insertion by degree into this vertex's run */
                while (p > from && degree(start, perm[p - 1]) > degree(start, u))
                    perm[p] = perm[p - 1], p--;
                perm[p] = u;
            }
        }
    }
    for (int i = 0, j = n - 1; i < j; i++, j--) {
        int t = perm[i];
        perm[i] = perm[j], perm[j] = t;
    }
}
