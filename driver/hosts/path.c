#include "driver/hosts/path.h"

#include "core/tensor.h"

#include <math.h>
#include <string.h>

void pf_path_init(pf_path *p, pf_path_kind kind, double duration)
{
    memset(p, 0, sizeof *p);
    p->kind = kind;
    p->duration = duration;
    p->stretch1 = p->stretch2 = 1.0;
    p->scale = 1.0;
    p->rot_axis[2] = 1.0;
}

static void table_eval(const pf_path *p, double t, double F[9])
{
    const double *r = p->table;
    int n = p->nrows, i = 0;
    if (t <= r[0] || n == 1) {
        memcpy(F, r + 1, 9 * sizeof(double));
        return;
    }
    while (i < n - 2 && t > r[10 * (i + 1)])
        i++;
    const double *a = r + 10 * i, *b = r + 10 * (i + 1);
    double w = (t - a[0]) / (b[0] - a[0]);
    if (w > 1.0)
        w = 1.0;
    for (int j = 0; j < 9; j++)
        F[j] = a[1 + j] + w * (b[1 + j] - a[1 + j]);
}

/* Each kind forms only what it needs (the point host evaluates every point
 * of every increment): the fraction f of the duration, then F. */
static inline __attribute__((always_inline)) void base_eval(const pf_path *p, double t,
                                                          double F[9])
{
    double f = p->duration > 0.0 ? t / p->duration : 1.0;
    if (p->kind == PF_PATH_PICTURE_FRAME) {
        double a = p->scale * p->amount * f;
        F[0] = F[4] = cos(0.5 * a);
        F[1] = F[3] = sin(0.5 * a);
        F[2] = F[5] = F[6] = F[7] = 0.0, F[8] = 1.0;
        return;
    }
    double a = p->scale * p->amount * f;
    double l1 = 1.0 + p->scale * (p->stretch1 - 1.0) * f;
    double l2 = 1.0 + p->scale * (p->stretch2 - 1.0) * f;
    pf_mat3_identity(F);
    switch (p->kind) {
    case PF_PATH_SIMPLE_SHEAR:
        F[PF_IDX(0, 1)] = a;
        break;
    case PF_PATH_PICTURE_FRAME:   /* above */
        break;
    case PF_PATH_UNIAXIAL:
        F[0] = l1;
        F[4] = F[8] = p->isochoric ? 1.0 / sqrt(l1) : 1.0;
        break;
    case PF_PATH_BIAXIAL:
        F[0] = l1;
        F[4] = l2;
        F[8] = p->isochoric ? 1.0 / (l1 * l2) : 1.0;
        break;
    case PF_PATH_TABLE:
        table_eval(p, t, F);
        break;
    case PF_PATH_FUNCTION:
        p->fn(p->fn_ctx, t, F);
        break;
    }
}

static inline __attribute__((always_inline)) void path_eval(const pf_path *p, double t,
                                                          double F[9])
{
    if (p->rot_angle == 0.0) {
        base_eval(p, t, F);
        return;
    }
    double F0[9];
    base_eval(p, t, F0);
    double Q[9], f = p->duration > 0.0 ? t / p->duration : 1.0;
    pf_mat3_rotation(p->rot_axis, p->rot_angle * f, Q);
    pf_mat3_mul(Q, F0, F);
}

void pf_path_eval(const pf_path *p, double t, double F[9])
{
    path_eval(p, t, F);
}

/* Inline here, the per-path calls and the unused components' stores go. */
void pf_path_eval_plane(const pf_path *p, int n, double t, double *cols, int nb)
{
    for (int i = 0; i < n; i++) {
        double F[9];
        path_eval(&p[i], t, F);
        cols[i] = F[0], cols[i + nb] = F[4], cols[i + 2 * nb] = F[8];
        cols[i + 3 * nb] = F[1], cols[i + 4 * nb] = F[3];
    }
}

int pf_path_in_plane(const pf_path *p)
{
    if (p->rot_angle != 0.0 && (p->rot_axis[0] != 0.0 || p->rot_axis[1] != 0.0))
        return 0;
    if (p->kind == PF_PATH_FUNCTION)
        return p->fn_in_plane;
    if (p->kind != PF_PATH_TABLE)
        return 1;
    for (int i = 0; i < p->nrows; i++) {
        const double *F = p->table + 10 * i + 1;
        if (F[2] != 0.0 || F[5] != 0.0 || F[6] != 0.0 || F[7] != 0.0)
            return 0;
    }
    return 1;
}
