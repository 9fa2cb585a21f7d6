#include "driver/hosts/form_shell_dashpot.h"

#include "driver/hosts/form_shell_kin.h"
#include "driver/hosts/form_shell_section.h"

#include <stdlib.h>

/* The global dof (3 per node) of element e's local rotational dof j
 * (0 .. 11: corner j / 3, component j % 3). */
static int dof_of(const int *conn, int e, int j)
{
    return 3 * conn[4 * e + j / 3] + j % 3;
}

int pf_form_shell_damped(const pf_form_shell *sh)
{
    int damped = 0;
    for (int s = 0; s < sh->def->nsec; s++)
        damped |= pf_form_shsec_viscous(&sh->def->secs[s]);
    return damped;
}

/* The node graph of the shells (nodes sharing an element), CSR, for the
 * ordering; -1 out of memory. */
static int node_graph(const pf_form_shell *sh, int **start, int **adj)
{
    const int nn = sh->nnode, *conn = sh->def->conn;
    int *st = calloc((size_t)nn + 1, sizeof(int)), *mark = malloc(((size_t)nn + 1) * sizeof(int));
    int *a = calloc(16 * (size_t)sh->nel + 1, sizeof(int));
    if (!st || !mark || !a) {
        free(st), free(mark), free(a);
        return -1;
    }
    for (int k = 0, n = 0; k < nn; k++) {
        mark[k] = -1;
        for (int j = sh->ne_start[k]; j < sh->ne_start[k + 1]; j++)
            for (int b = 0, e = sh->ne[j] / 24; b < 4; b++) {
                int u = conn[4 * e + b];
                if (u != k && mark[u] != k)
                    mark[u] = k, a[n++] = u;
            }
        st[k + 1] = n;
    }
    free(mark);
    *start = st, *adj = a;
    return 0;
}

/* drow: the free rotational dofs numbered node by node in the order perm
 * (their nodes'); returns their count. */
static int number_rows(pf_form_shell *sh, const int *perm)
{
    int n = 0;
    for (int q = 0; q < 3 * sh->nnode; q++)
        sh->drow[q] = -1;
    for (int p = 0; p < sh->nnode; p++)
        for (int i = 0, k = perm[p]; sh->on[k] && i < 3; i++)
            if (sh->presc[3 * k + i] < 0)
                sh->drow[3 * k + i] = n++;
    return n;
}

/* first[r]: the first column of row r of the n rows in the profile the
 * elements' 12 x 12 blocks fill. */
static void profile(const pf_form_shell *sh, int n, int *first)
{
    const int *conn = sh->def->conn;
    for (int r = 0; r < n; r++)
        first[r] = r;
    for (int e = 0; e < sh->nel; e++) {
        int lo = n;
        for (int j = 0; j < 12; j++) {
            int r = sh->drow[dof_of(conn, e, j)];
            if (r >= 0 && r < lo)
                lo = r;
        }
        for (int j = 0; j < 12; j++) {
            int r = sh->drow[dof_of(conn, e, j)];
            if (r >= 0 && lo < first[r])
                first[r] = lo;
        }
    }
}

/* The elements of the viscous sections, and their maps' room; -1 out of
 * memory. */
static int list_elements(pf_form_shell *sh)
{
    sh->del = malloc(((size_t)sh->nel + 1) * sizeof(int));
    if (!sh->del)
        return -1;
    sh->ndel = 0;
    for (int e = 0; e < sh->nel; e++)
        if (pf_form_shsec_viscous(&sh->def->secs[sh->def->sec[e]]))
            sh->del[sh->ndel++] = e;
    sh->dmap = malloc((45 * (size_t)sh->ndel + 1) * sizeof(double));
    return sh->dmap ? 0 : -1;
}

int pf_form_shell_dash_open(pf_form_shell *sh)
{
    const int nn = sh->nnode;
    int *start = NULL, *adj = NULL;
    sh->drow = malloc(3 * ((size_t)nn + 1) * sizeof(int));
    sh->wbc = calloc(3 * (size_t)nn + 1, sizeof(double));
    sh->dw = calloc(3 * (size_t)nn + 1, sizeof(double));
    sh->db = calloc(6 * (size_t)nn + 1, sizeof(double));     /* the dofs', then the rows' */
    int *perm = malloc(3 * ((size_t)nn + 1) * sizeof(int));  /* order and work; then first */
    if (!sh->drow || !sh->wbc || !sh->dw || !sh->db || !perm || list_elements(sh) ||
        node_graph(sh, &start, &adj)) {
        free(perm);
        return -1;
    }
    pf_skyline_rcm(nn, start, adj, perm, perm + nn + 1);
    free(start), free(adj);
    int n = number_rows(sh, perm);
    profile(sh, n, perm);
    int rc = pf_skyline_open(&sh->dash, n, perm);
    free(perm);
    sh->dash_bad = -1;
    return rc;
}

/* Element e's curvature-rate map H (3 x 12: k11, k22, k12 from the corners'
 * global angular velocities, H_a = G_a [f1; f2], the kinematics' rows) and
 * S = A sym(W C), W = diag(1, 1, 2), of the last pass, into map (H row by
 * row, then S). */
static void dash_map(const pf_form_shell *sh, int e, double *map)
{
    const double *kin = pf_form_shell_kin(sh, e), *f = kin + PF_SHK_F, *B = kin + PF_SHK_B;
    const double *wc = sh->def->secs[sh->def->sec[e]].wvisc;
    double *H0 = map, *H1 = map + 12, *H2 = map + 24, *S = map + 36;
    for (int a = 0; a < 4; a++)
        for (int i = 0; i < 3; i++) {
            double b1 = B[a], b2 = B[4 + a];
            H0[3 * a + i] = b1 * f[3 + i];
            H1[3 * a + i] = -b2 * f[i];
            H2[3 * a + i] = 0.5 * (b2 * f[3 + i] - b1 * f[i]);
        }
    for (int j = 0; j < 9; j++)
        S[j] = 0.5 * kin[PF_SHK_A] * wc[j];
}

/* out += s P dw, P = sum_e H^T S H: into every dof, or the system's rows
 * alone (free_only). */
static void dash_apply(const pf_form_shell *sh, const double *dw, double s, double *out,
                       int free_only)
{
    const int *conn = sh->def->conn;
    for (int d = 0; d < sh->ndel; d++) {
        const int e = sh->del[d];
        const double *H = sh->dmap + 45 * (size_t)d, *S = H + 36;
        double k[3] = {0, 0, 0}, m[3];
        for (int j = 0; j < 12; j++)
            for (int r = 0; r < 3; r++)
                k[r] += H[12 * r + j] * dw[dof_of(conn, e, j)];
        for (int r = 0; r < 3; r++)
            m[r] = s * (S[3 * r] * k[0] + S[3 * r + 1] * k[1] + S[3 * r + 2] * k[2]);
        for (int j = 0; j < 12; j++) {
            int q = dof_of(conn, e, j);
            if (!free_only || sh->drow[q] >= 0)
                out[q] += H[j] * m[0] + H[12 + j] * m[1] + H[24 + j] * m[2];
        }
    }
}

/* Listed element d's block H^T S H / 2 added into the system's lower
 * profile, at its free rows. */
static void dash_element(pf_form_shell *sh, int d)
{
    const int *conn = sh->def->conn, e = sh->del[d];
    const double *H = sh->dmap + 45 * (size_t)d, *S = H + 36;
    pf_skyline *K = &sh->dash;
    double SH[3][12];
    int row[12];
    for (int j = 0; j < 12; j++) {
        row[j] = sh->drow[dof_of(conn, e, j)];
        for (int r = 0; r < 3; r++)     /* S H / 2 */
            SH[r][j] = 0.5 * (S[3 * r] * H[j] + S[3 * r + 1] * H[12 + j] +
                              S[3 * r + 2] * H[24 + j]);
    }
    for (int j = 0; j < 12; j++) {
        if (row[j] < 0)
            continue;
        double *rj = K->L + K->at[row[j]] - row[j];    /* rj[c]: entry (row j, c) */
        for (int l = 0; l < 12; l++)
            if (row[l] >= 0 && row[l] <= row[j])
                rj[row[l]] += H[l] * SH[0][j] + H[12 + l] * SH[1][j] + H[24 + l] * SH[2][j];
    }
}

/* The system I / dta + P / 2 over the free rows, from the maps of the pass. */
static void dash_assemble(pf_form_shell *sh, double dta)
{
    pf_skyline *K = &sh->dash;
    pf_skyline_zero(K);
    for (int q = 0; q < 3 * sh->nnode; q++)
        if (sh->drow[q] >= 0)
            K->L[K->at[sh->drow[q]]] += sh->I[q / 3] / dta;
    for (int d = 0; d < sh->ndel; d++)
        dash_element(sh, d);
}

/* Centred (trapezoidal) dashpot on the rotations: the pass's moments hold
 * P w^{n-1/2}; the update I (w+ - w-) / dta = -mint + P w- - P (w- + w+) / 2
 * is (I / dta + P / 2) dw = -mint, the prescribed dofs' dw given. */
void pf_form_shell_dashpot(pf_form_shell *sh, double dta)
{
    const int n3 = 3 * sh->nnode;
    int bad = -1, given = 0;
    for (int q = 0; q < n3; q++) {
        sh->dw[q] = sh->presc[q] >= 0 && sh->on[q / 3] ? sh->wbc[q] - sh->w[q] : 0.0;
        sh->db[q] = -sh->mint[q];
        given |= sh->dw[q] != 0.0;
    }
    for (int d = 0; d < sh->ndel; d++)  /* once: the products and the system share them */
        dash_map(sh, sh->del[d], sh->dmap + 45 * (size_t)d);
    if (given)      /* the prescribed rotations' columns */
        dash_apply(sh, sh->dw, -0.5, sh->db, 1);
    dash_assemble(sh, dta);
    if (pf_skyline_factor(&sh->dash, &bad)) {
        for (int q = 0; q < n3; q++)
            if (sh->drow[q] == bad)
                sh->dash_bad = q / 3;
        return;
    }
    double *b = sh->db + n3;
    for (int q = 0; q < n3; q++)
        if (sh->drow[q] >= 0)
            b[sh->drow[q]] = sh->db[q];
    pf_skyline_solve(&sh->dash, b);
    for (int q = 0; q < n3; q++)
        if (sh->drow[q] >= 0)
            sh->dw[q] = b[sh->drow[q]];
    dash_apply(sh, sh->dw, 0.5, sh->mint, 0);
}
