#include "calib/fitcase.h"
#include "calib/fitdesign.h"
#include "calib/fitmodel.h"
#include "driver/io/interp.h"

#include "driver/io/errbuf.h"
#include "driver/rigs/rotation_bending.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* ---- rotation bending: shaft moment (N mm) vs measured rotation (rad) --- */

#define RB_CACHE 16   /* a design of 3 speeds x 3 temperatures fits */
#define RB_WINDOWS 32  /* curves located: the 9 of a fit, a gap plan's resamples share them */

/* A curve's points located in a run's rotation column.  The rotation a run
 * reads depends on the drive and the rig's parameters, never on the props,
 * so every trial of a fit finds the same segments: they are found once (by
 * the bisection of pf_interp, driver/io/interp.c) and each trial's moments
 * interpolated with pf_interp's arithmetic, so the same bits.  Kept while
 * the curve's abscissae and the run's rotation column are the ones they were
 * found for, bit for bit. */
typedef struct {
    const double *x;      /* the curve's abscissae (found by the pointer) */
    int n;
    double *xs, *col;     /* copies of the abscissae and of the rotation column */
    int nrows;
    int *seg;             /* per point: the segment's first row; -1, -2: the first, last row */
} rb_window;

typedef struct {
    pf_section_case sec;    /* the section; its props overwritten per trial */
    pf_rotbend_setup s;
    const pf_entries *e;
    int temperature;        /* the curves have a second condition: the temperature */
    pf_curves rec;          /* DRIVE=RECORD: each curve's whole (time, rotation) record */
    /* One rig run per speed (and temperature) serves every replicate there;
     * with DRIVE=RECORD one run per curve (rec: its record, else -1). */
    int ncache, next;
    double rpm[RB_CACHE], temp[RB_CACHE];
    int rec_of[RB_CACHE];
    double rig[RB_CACHE][9];     /* the free-able rig parameters of each run */
    double *props[RB_CACHE];
    pf_rig_table t[RB_CACHE];
    int xc, yc;                  /* the rig table's columns the data are */
    rb_window win[RB_WINDOWS];
    int nwin, next_win;
} rotbend_model;

static void rotbend_head(const void *ctx, const pf_material *m, char *buf, size_t n)
{
    pf_fit_section_head(&((const rotbend_model *)ctx)->sec, m, buf, n);
}

static int rotbend_open_cols(const pf_inp *inp, const pf_inp_kw *rig, const pf_entries *e,
                             int xc, int yc, void **ctx, char *err, size_t errlen)
{
    rotbend_model *rm = calloc(1, sizeof *rm);
    if (!rm) {
        pf_errbuf(err, errlen, "out of memory");
        return -1;
    }
    *ctx = rm;
    rm->e = e, rm->xc = xc, rm->yc = yc;
    if (pf_rotbend_case(rig, &rm->s, err, errlen) ||
        pf_section_read(inp, pf_inp_param(rig, "ELSET"), &rm->sec, err, errlen))
        return -1;
    rm->s.every = 1;
    return 0;
}

/* DRIVE=RECORD: every curve's record (TIME=, the fit's X) read again from
 * the fit's data without its window, since the drive needs the start-up the
 * window leaves out; times from 0, increasing. */
static int load_records(const pf_inp *inp, const pf_inp_kw *rig, rotbend_model *rm,
                        char *err, size_t errlen)
{
    const pf_inp_kw *fit = pf_inp_kw_at(inp, pf_inp_find(inp, "FIT", -1));
    const char *data = fit ? pf_inp_param(fit, "DATA") : NULL;
    const char *x = fit ? pf_inp_param(fit, "X") : NULL, *tc = pf_inp_param(rig, "TIME");
    if (!data || !x) {
        pf_errbuf(err, errlen, "%s:%d: DRIVE=RECORD reads the records from *FIT, DATA= "
                  "(X= the rotation)", pf_inp_file(rig), pf_inp_line(rig));
        return -1;
    }
    char path[1024];
    pf_fit_case_resolve(pf_inp_file(fit), data, path, sizeof path);
    pf_window all = {-HUGE_VAL, HUGE_VAL, -HUGE_VAL};
    if (pf_curves_load(path, pf_inp_param(fit, "CURVE"), tc, x, NULL, 0, &all, &rm->rec, err,
                       errlen))
        return -1;
    for (int k = 0; k < rm->rec.ncurves; k++) {
        const pf_curve *c = &rm->rec.c[k];
        int bad = c->n < 3 || c->x[0] != 0.0;
        for (int i = 1; i < c->n && !bad; i++)
            if (!(c->x[i] > c->x[i - 1])) {
                pf_errbuf(err, errlen, "%s: curve '%s': DRIVE=RECORD needs %s increasing; "
                          "point %d is at %g after %g", path, c->id, tc, i + 1, c->x[i],
                          c->x[i - 1]);
                return -1;
            }
        if (bad) {
            pf_errbuf(err, errlen, "%s: curve '%s': DRIVE=RECORD needs at least 3 points, "
                      "%s from 0 (it has %d, from %g)", path, c->id, tc, c->n, c->x[0]);
            return -1;
        }
    }
    return 0;
}

/* The moment at the measured rotation (rig columns rotation, moment), at
 * the curve's speed (first condition) and, when the curves have a second
 * condition, at that temperature (passed to the section as TEMP). */
static int rotbend_open(const pf_inp *inp, const pf_inp_kw *rig, const pf_material *m,
                        const pf_entries *e, const pf_curves *cs, void **ctx, char *err,
                        size_t errlen)
{
    (void)m;
    int rc = rotbend_open_cols(inp, rig, e, 1, 3, ctx, err, errlen);
    rotbend_model *rm = *ctx;
    if (rc == 0)
        rm->temperature = cs->ncond >= 2;
    return rc == 0 && rm->s.record ? load_records(inp, rig, rm, err, errlen) : rc;
}

/* The rotation at the measured time (columns time, rotation): the drive
 * alone, for the servo's WN and ZETA from the records' time column. */
static int drive_open(const pf_inp *inp, const pf_inp_kw *rig, const pf_material *m,
                      const pf_entries *e, const pf_curves *cs, void **ctx, char *err,
                      size_t errlen)
{
    (void)m, (void)cs;
    int rc = rotbend_open_cols(inp, rig, e, 0, 1, ctx, err, errlen);
    if (rc == 0 && ((rotbend_model *)*ctx)->s.record) {
        pf_errbuf(err, errlen, "%s:%d: ROTATION BENDING DRIVE fits the servo to the records; "
                  "DRIVE=RECORD has no servo to fit", pf_inp_file(rig), pf_inp_line(rig));
        rc = -1;
    }
    return rc;
}

/* The run at the curve's speed (its first condition, when there is one)
 * with these props: from the cache, or the rig to the case's ROTATION. */
static void rig_values(const pf_rotbend_setup *s, double v[9])
{
    v[0] = s->wn, v[1] = s->zeta, v[2] = s->J, v[3] = s->mf, v[4] = s->phi_f, v[5] = s->offset;
    v[6] = s->phi0, v[7] = s->mdrift, v[8] = s->cdrive;
}

static const pf_rig_table *rotbend_table(rotbend_model *rm, const double *props, double rpm,
                                         double temp, int rec, char *err, size_t errlen)
{
    size_t bytes = (size_t)rm->sec.nprops * sizeof(double);
    double rig[9];
    rig_values(&rm->s, rig);
    for (int i = 0; i < rm->ncache; i++)
        if (rm->rpm[i] == rpm && rm->temp[i] == temp && rm->rec_of[i] == rec &&
            memcmp(rm->props[i], props, bytes) == 0 && memcmp(rm->rig[i], rig, sizeof rig) == 0)
            return &rm->t[i];
    int k = rm->next;
    rm->next = (rm->next + 1) % RB_CACHE;
    if (k < rm->ncache)
        pf_rig_table_free(&rm->t[k]);
    else
        rm->ncache++;
    rm->props[k] = rm->props[k] ? rm->props[k] : calloc((size_t)rm->sec.nprops + 1, sizeof(double));
    pf_rotbend_setup s = rm->s;
    s.rpm = rpm, s.temperature = temp;
    if (rec >= 0)
        s.rec_t = rm->rec.c[rec].x, s.rec_phi = rm->rec.c[rec].y, s.rec_n = rm->rec.c[rec].n;
    memcpy(rm->sec.props, props, bytes);
    rm->rpm[k] = NAN;   /* invalid until the run succeeds */
    if (!rm->props[k] || pf_rotbend_run(&rm->sec, rm->e, &s, &rm->t[k], err, errlen)) {
        memset(&rm->t[k], 0, sizeof rm->t[k]);
        return NULL;
    }
    memcpy(rm->props[k], props, bytes);
    memcpy(rm->rig[k], rig, sizeof rig);
    rm->rpm[k] = rpm, rm->temp[k] = temp, rm->rec_of[k] = rec;
    return &rm->t[k];
}

/* The curve's record, by id; -1 without DRIVE=RECORD. */
static int record_of(const rotbend_model *rm, const pf_curve *c)
{
    for (int k = 0; rm->s.record && k < rm->rec.ncurves; k++)
        if (strcmp(rm->rec.c[k].id, c->id) == 0)
            return k;
    return -1;
}

/* DRIVE=RECORD: the moment at each point's time in the record (the point
 * found by its rotation, the same text read twice), so that a rotation that
 * goes back in a record is no trouble. */
static int record_interp(const pf_rig_table *t, const pf_curve *rec, const pf_curve *c,
                         double *y, char *err, size_t errlen)
{
    for (int i = 0, j = 0; i < c->n; i++, j++) {
        while (j < rec->n && rec->y[j] != c->x[i])
            j++;
        if (j == rec->n) {
            pf_errbuf(err, errlen, "curve '%s': rotation %g is not in its record", c->id,
                      c->x[i]);
            return -1;
        }
        y[i] = pf_interp(t->v, t->v + 3, (size_t)t->ncols, t->nrows, rec->x[j],
                         PF_INTERP_CLAMP);
    }
    return 0;
}

/* n doubles at a and at strided b (stride s) the same bits. */
static int same_bits(const double *a, const double *b, size_t s, int n)
{
    for (int i = 0; i < n; i++) {
        uint64_t u, v;
        memcpy(&u, &a[i], sizeof u), memcpy(&v, &b[(size_t)i * s], sizeof v);
        if (u != v)
            return 0;
    }
    return 1;
}

/* Where pf_interp (PF_INTERP_CLAMP) takes a on column x of n >= 1 rows,
 * stride s: -1 the first row, -2 the last, else the segment [lo, lo + 1]. */
static int locate(const double *x, size_t s, int n, double a)
{
    if (n < 2 || a <= x[0])
        return -1;
    if (a >= x[(size_t)(n - 1) * s])
        return -2;
    int lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        *(x[(size_t)mid * s] <= a ? &lo : &hi) = mid;
    }
    return lo;
}

static void window_free(rb_window *w)
{
    free(w->xs), free(w->col), free(w->seg);
    memset(w, 0, sizeof *w);
}

/* The curve's window in t, found again unless its abscissae and t's
 * rotation column are its own; NULL when out of memory. */
static const rb_window *window_of(rotbend_model *rm, const pf_rig_table *t, const pf_curve *c)
{
    const size_t s = (size_t)t->ncols;
    const double *col = t->v + rm->xc;
    rb_window *w = NULL;
    for (int i = 0; i < rm->nwin && !w; i++)
        w = rm->win[i].x == c->x ? &rm->win[i] : NULL;
    if (w && w->n == c->n && w->nrows == t->nrows && same_bits(w->xs, c->x, 1, c->n) &&
        same_bits(w->col, col, s, t->nrows))
        return w;
    if (!w) {
        w = &rm->win[rm->next_win];
        rm->next_win = (rm->next_win + 1) % RB_WINDOWS;
        rm->nwin += rm->nwin < RB_WINDOWS;
    }
    window_free(w);
    w->xs = malloc(((size_t)c->n + 1) * sizeof(double));
    w->col = malloc(((size_t)t->nrows + 1) * sizeof(double));
    w->seg = malloc(((size_t)c->n + 1) * sizeof(int));
    if (!w->xs || !w->col || !w->seg) {
        window_free(w);
        return NULL;
    }
    w->x = c->x, w->n = c->n, w->nrows = t->nrows;
    memcpy(w->xs, c->x, (size_t)c->n * sizeof(double));
    for (int r = 0; r < t->nrows; r++)
        w->col[r] = col[(size_t)r * s];
    for (int i = 0; i < c->n; i++)
        w->seg[i] = locate(col, s, t->nrows, c->x[i]);
    return w;
}

/* pf_fit_table_interp of column yc at the curve's points, through its window
 * (the expression of pf_interp); a table without rows gives NaN, as there. */
static void curve_interp(rotbend_model *rm, const pf_rig_table *t, const pf_curve *c, double *y)
{
    const rb_window *w = t->nrows > 0 ? window_of(rm, t, c) : NULL;
    if (!w) {
        pf_fit_table_interp(t, rm->xc, rm->yc, c, y);
        return;
    }
    const size_t s = (size_t)t->ncols;
    const double *x = t->v + rm->xc, *v = t->v + rm->yc;
    for (int i = 0; i < c->n; i++) {
        int lo = w->seg[i];
        if (lo < 0) {
            y[i] = v[lo == -1 ? 0 : (size_t)(t->nrows - 1) * s];
            continue;
        }
        double xl = x[(size_t)lo * s], xh = x[(size_t)(lo + 1) * s];
        double yl = v[(size_t)lo * s], yh = v[(size_t)(lo + 1) * s];
        y[i] = xh > xl ? yl + (yh - yl) * (c->x[i] - xl) / (xh - xl) : yl;
    }
}

static int rotbend_eval(void *ctx, const double *props, const pf_curve *c, double *y,
                        char *err, size_t errlen)
{
    rotbend_model *rm = ctx;
    int rec = record_of(rm, c);
    if (rm->s.record && rec < 0) {
        pf_errbuf(err, errlen, "curve '%s' has no record (DRIVE=RECORD)", c->id);
        return -1;
    }
    const pf_rig_table *t = rotbend_table(rm, props, c->cond[0] > 0 ? c->cond[0] : rm->s.rpm,
                                          rm->temperature ? c->cond[1] : rm->s.temperature,
                                          rec, err, errlen);
    if (!t)
        return -1;
    if (rec >= 0)
        return record_interp(t, &rm->rec.c[rec], c, y, err, errlen);
    curve_interp(rm, t, c, y);
    return 0;
}

/* The hold's record, a row an increment: the ramp in as many increments as
 * the case's INC gives the ramp at this speed (10 at least), then the hold
 * at that step, at most HOLD_INC increments in all (a coarser step past
 * that). */
#define HOLD_INC 20000

static int hold_record(const rotbend_model *rm, const pf_fit_test *t, double **rt, double **rp)
{
    double w = t->cond[0] * 2.0 * M_PI / 60.0, t1 = t->x / w;
    double dt = rm->s.phi_max / w / rm->s.n;
    int m = (int)ceil(t1 / dt - 1e-9);
    m = m < 10 ? 10 : m;
    double step = fmax(t1 / m, (t1 + t->duration) / HOLD_INC);
    m = (int)fmax(10.0, ceil(t1 / step - 1e-9));
    int n = m + (int)ceil(t->duration / step - 1e-9);
    *rt = malloc(2 * ((size_t)n + 1) * sizeof(double));
    if (!*rt)
        return -1;
    *rp = *rt + n + 1;
    for (int i = 0; i <= n; i++) {
        (*rt)[i] = i <= m ? t1 * i / m : t1 + (t->duration * (i - m)) / (n - m);
        (*rp)[i] = i <= m ? t->x * i / m : t->x;
    }
    return n;
}

double pf_fit_hold_time(const pf_fit_test *t, int i, int n)
{
    double t0 = t->duration / HOLD_INC;   /* about the rig's first step of the hold */
    return t0 * pow(t->duration / t0, (double)(i + 1) / n);
}

int pf_fit_rotbend_hold(void *ctx, const double *props, const pf_fit_test *t, int n, double *y,
                        char *err, size_t errlen)
{
    rotbend_model *rm = ctx;
    double *rt, *rp;
    int rows = hold_record(rm, t, &rt, &rp);
    if (rows < 0) {
        pf_errbuf(err, errlen, "out of memory for a hold's record");
        return -1;
    }
    pf_rotbend_setup s = rm->s;
    s.rpm = t->cond[0], s.record = 1, s.rec_t = rt, s.rec_phi = rp, s.rec_n = rows + 1;
    s.n = rows;
    if (rm->temperature && !isnan(t->cond[1]))
        s.temperature = t->cond[1];
    memcpy(rm->sec.props, props, (size_t)rm->sec.nprops * sizeof(double));
    pf_rig_table tab;
    int rc = pf_rotbend_run(&rm->sec, rm->e, &s, &tab, err, errlen);
    double t1 = t->x / (t->cond[0] * 2.0 * M_PI / 60.0);
    for (int i = 0; rc == 0 && i < n; i++)
        y[i] = pf_interp(tab.v, tab.v + 3, (size_t)tab.ncols, tab.nrows,
                         t1 + pf_fit_hold_time(t, i, n), PF_INTERP_CLAMP);
    if (rc == 0)
        pf_rig_table_free(&tab);
    free(rt);
    return rc;
}

/* The fixture-effect parameters (docs/rotation-bending.md). */
static double *rig_param(rotbend_model *rm, const char *name)
{
    static const char *const names[9] = {"WN", "ZETA", "J", "MF", "PHIF", "OFFSET", "PHI0",
                                         "MDRIFT", "CDRIVE"};
    double *slots[9] = {&rm->s.wn, &rm->s.zeta, &rm->s.J, &rm->s.mf, &rm->s.phi_f,
                        &rm->s.offset, &rm->s.phi0, &rm->s.mdrift, &rm->s.cdrive};
    for (int i = 0; i < 9; i++)
        if (strcasecmp(name, names[i]) == 0)
            return slots[i];
    return NULL;
}

static int rotbend_rig_get(void *ctx, const char *name, double *v)
{
    double *p = rig_param(ctx, name);
    if (p)
        *v = *p;
    return p ? 0 : -1;
}

static int rotbend_rig_set(void *ctx, const char *name, double v)
{
    double *p = rig_param(ctx, name);
    if (p)
        *p = v;
    return p ? 0 : -1;
}

static void rotbend_close(void *ctx)
{
    rotbend_model *rm = ctx;
    for (int i = 0; i < RB_CACHE; i++) {
        pf_rig_table_free(&rm->t[i]);
        free(rm->props[i]);
    }
    for (int i = 0; i < RB_WINDOWS; i++)
        window_free(&rm->win[i]);
    pf_section_case_free(&rm->sec);
    pf_curves_free(&rm->rec);
    free(rm);
}

const pf_fit_model pf_fit_model_rotation_bending = {
    "ROTATION BENDING", "rotation (rad)", "moment (N mm)", pf_fit_section_law, rotbend_open,
    rotbend_eval, rotbend_close, rotbend_rig_get, rotbend_rig_set, rotbend_head,
    &pf_rig_rotation_bending_schema,
};

const pf_fit_model pf_fit_model_rotation_drive = {
    "ROTATION BENDING DRIVE", "time (s)", "rotation (rad)", pf_fit_section_law, drive_open,
    rotbend_eval, rotbend_close, rotbend_rig_get, rotbend_rig_set, rotbend_head,
    &pf_rig_rotation_bending_schema,
};
