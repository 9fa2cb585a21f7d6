/* Prescribed deformation paths F(t) for the material-point hosts.
 *
 * Each path ramps linearly in time from F = I at t = 0 to its final value at
 * t = duration (the tabulated path interpolates its rows instead).  A rigid
 * rotation Q(t) about a fixed axis, growing linearly to rot_angle, can be
 * superposed on any path: F <- Q(t) F(t).  `scale` multiplies the magnitude
 * (amount, stretch - 1) so the points of one block follow distinct paths. */
#ifndef PF_DRIVER_HOSTS_PATH_H
#define PF_DRIVER_HOSTS_PATH_H

typedef enum {
    PF_PATH_SIMPLE_SHEAR,   /* F = I + k e1 (x) e2, k ramps to `amount` */
    PF_PATH_PICTURE_FRAME,  /* pure trellising, shear angle ramps to `amount` (rad) */
    PF_PATH_UNIAXIAL,       /* F = diag(l, lat, lat), l ramps to stretch1 */
    PF_PATH_BIAXIAL,        /* F = diag(l1, l2, l3), l1, l2 ramp to stretch1, stretch2 */
    PF_PATH_TABLE,          /* rows (t, F11, F12, F13, F21, ..., F33), linear between */
    PF_PATH_FUNCTION        /* F = fn(ctx, t): rigs and elements supply their own */
} pf_path_kind;

typedef void (*pf_path_fn)(const void *ctx, double t, double F[9]);

typedef struct {
    pf_path_kind kind;
    double duration;
    double amount;
    double stretch1, stretch2;
    int isochoric;          /* uniaxial: lat = l^-1/2; biaxial: l3 = 1/(l1 l2); else 1 */
    double scale;
    int nrows;              /* table: rows of 10 values, not owned */
    const double *table;
    pf_path_fn fn;          /* function path: F(t), and whether it stays in plane */
    const void *fn_ctx;
    int fn_in_plane;
    double rot_axis[3];     /* unit axis of the superposed rotation */
    double rot_angle;       /* rad, reached at t = duration */
} pf_path;

/* A path with the defaults: scale 1, no rotation. */
void pf_path_init(pf_path *p, pf_path_kind kind, double duration);
void pf_path_eval(const pf_path *p, double t, double F[9]);
/* F of the n paths p[0..n-1] at t as the columns of an nshr = 1 block of nb
 * rows: F11, F22, F33, F12, F21 (column j of path i at cols[i + j nb]); the
 * out-of-plane components are not written. */
void pf_path_eval_plane(const pf_path *p, int n, double t, double *cols, int nb);
/* 1 if every F of the path keeps e3 out of plane (F13=F23=F31=F32=0): what a
 * plane-stress (membrane) host needs.  Checked on the table rows or by kind. */
int pf_path_in_plane(const pf_path *p);

#endif
