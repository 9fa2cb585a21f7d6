/* The membrane rigs as fit models: picture frame (Fnorm) and bias extension
 * (Fsh), both against the shear angle in degrees, and the bias extension's
 * force against the crosshead displacement, the one that can see intra-ply
 * slip (its ESLIP, FSLIP, DFSLIP free as *FREE, RIG).  Every membrane model
 * also offers a modifier of the woven law (PF_WOVEN) that no prop of the law
 * has: the temperature dependence of the shear stiffness itself and of the
 * locking angle, at each setup's temperature T (*CURVE SETUPS' TEMPERATURE):
 *   c0..c5 times exp(QG x),  x = 1/(T + TZERO) - 1/(TREF + TZERO),
 *   GLOCK + DGLOCK (T - TREF)   (deg),
 * TREF, TZERO the law's own (props 21-22, the matrix viscosity's reference);
 * QG (K) and DGLOCK (deg per degree) are 0 (off) until a *FREE, RIG line
 * frees them, so the gap menu composes them onto any woven case like a rig
 * effect.  The law is run with the scaled props; the kernel is unchanged.
 * In the ideal kinematics a
 * rate-independent law gives one normalised curve for every lab and specimen,
 * so one rig run serves all curves.  A rate-dependent one does not: with
 * *CURVE SETUPS each curve runs on its own lab's frame, specimen and speed. */
#include "calib/fitmodel.h"

#include "driver/io/csv_read.h"
#include "driver/io/errbuf.h"
#include "calib/fitcase.h"
#include "driver/rigs/membrane_rigs.h"
#include "core/thermal.h"
#include "laws/membrane/woven.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define MEMBRANE_MAX_SETUPS 32

typedef struct {
    pf_pframe_setup pf;
    pf_bias_setup be;
    double *last;           /* props of the cached curve */
    pf_rig_table t;
} membrane_setup;

typedef struct {
    int bias;               /* 0 picture frame, 1 bias extension */
    int xc, yc;             /* the rig table's abscissa and response */
    pf_material m;          /* a copy whose props the trials overwrite */
    pf_rig_opts opts;
    int nsetups, ncurves;
    membrane_setup setup[MEMBRANE_MAX_SETUPS];
    char (*ids)[64];        /* curve ids and their setups (with *CURVE SETUPS) */
    int *of_curve;
    double qg, dglock;      /* the woven stiffness' temperature modifier (0: off) */
} membrane_model;

static int membrane_law(const pf_inp *inp, const pf_inp_kw *rig, pf_material *m, char *err,
                        size_t errlen)
{
    return pf_rig_material(inp, rig, m, err, errlen);
}

static void membrane_head(const void *ctx, const pf_material *m, char *buf, size_t n)
{
    (void)ctx;
    snprintf(buf, n, "*MATERIAL, NAME=%s\n*USER MATERIAL, CONSTANTS=%d\n*DEPVAR\n %d,\n",
             m->name, m->nprops, m->nstatev);
}

/* The columns a setups file may set, per rig; SPEED in mm/min as on *RIG. */
static const char *const pframe_cols[] = {"FRAME", "FABRIC", "SPEED", "THICKNESS",
                                          "TEMPERATURE", NULL};
static const char *const bias_cols[] = {"WIDTH", "LENGTH", "SPEED", "THICKNESS", "TEMPERATURE",
                                        NULL};

/* Row r's non-blank cells over the rig's setup; the bias extension keeps its
 * final shear angle (d_max scales with LENGTH - WIDTH). */
static void apply_row(const pf_table *t, int r, int bias, membrane_setup *s)
{
    double D0 = s->be.length - s->be.width;
    for (int c = 0; c < t->ncols; c++) {
        double v = pf_table_get(t, r, c);
        const char *n = t->names[c];
        if (isnan(v))
            continue;
        if (strcasecmp(n, "SPEED") == 0)
            s->pf.speed = s->be.speed = v / 60.0;
        else if (strcasecmp(n, "THICKNESS") == 0)
            s->pf.h0 = s->be.h0 = v;
        else if (strcasecmp(n, "TEMPERATURE") == 0)
            s->pf.temp = s->be.temp = v;
        else if (!bias && strcasecmp(n, "FRAME") == 0)
            s->pf.frame = v;
        else if (!bias && strcasecmp(n, "FABRIC") == 0)
            s->pf.fabric = v;
        else if (bias && strcasecmp(n, "WIDTH") == 0)
            s->be.width = v;
        else if (bias && strcasecmp(n, "LENGTH") == 0)
            s->be.length = v;
    }
    if (bias)
        s->be.d_max *= (s->be.length - s->be.width) / D0;
}

static int known_column(const char *name, const char *key, const char *const *cols)
{
    if (strcmp(name, key) == 0)
        return 1;
    for (int k = 0; cols[k]; k++)
        if (strcasecmp(name, cols[k]) == 0)
            return 1;
    return 0;
}

/* The index of curve c's setup, a new one if no earlier curve shares it. */
static int setup_of(membrane_model *mm, const membrane_setup *s)
{
    for (int k = 0; k < mm->nsetups; k++)
        if (memcmp(&mm->setup[k].pf, &s->pf, sizeof s->pf) == 0 &&
            memcmp(&mm->setup[k].be, &s->be, sizeof s->be) == 0)
            return k;
    if (mm->nsetups == MEMBRANE_MAX_SETUPS)
        return -1;
    mm->setup[mm->nsetups] = *s;
    return mm->nsetups++;
}

/* Every curve's row of the *CURVE SETUPS file (KEY= its curve-id column). */
static int curve_setups(membrane_model *mm, const pf_inp_kw *kw, const pf_curves *cs,
                        char *err, size_t errlen)
{
    const char *data, *key;
    const char *const *cols = mm->bias ? bias_cols : pframe_cols;
    char path[1024];
    if (pf_kw_string(&pf_setups_piece, kw, "DATA", &data, err, errlen) ||
        pf_kw_string(&pf_setups_piece, kw, "KEY", &key, err, errlen))
        return -1;
    pf_fit_case_resolve(pf_inp_file(kw), data, path, sizeof path);
    pf_table t;
    if (pf_csv_read(path, &t, err, errlen))
        return -1;
    int kc = pf_table_col(&t, key), rc = 0;
    for (int c = 0; c < t.ncols && rc == 0 && kc >= 0; c++)
        if (!known_column(t.names[c], key, cols)) {
            pf_errbuf(err, errlen, "%s: column '%s' is not a setting of this rig (%s, %s, %s, "
                      "%s)", path, t.names[c], cols[0], cols[1], cols[2], cols[3]);
            rc = -1;
        }
    if (kc < 0) {
        pf_errbuf(err, errlen, "%s: no column KEY=%s", path, key);
        rc = -1;
    }
    mm->ncurves = cs->ncurves, mm->nsetups = 1;
    mm->ids = calloc((size_t)cs->ncurves, sizeof *mm->ids);
    mm->of_curve = calloc((size_t)cs->ncurves, sizeof *mm->of_curve);
    if (rc == 0 && (!mm->ids || !mm->of_curve))
        rc = -1, pf_errbuf(err, errlen, "%s:%d: out of memory for the setups of %d curves "
                           "(%zu bytes)", pf_inp_file(kw), pf_inp_line(kw), cs->ncurves,
                           (size_t)cs->ncurves * (sizeof *mm->ids + sizeof *mm->of_curve));
    for (int i = 0; i < cs->ncurves && rc == 0; i++) {
        int r = 0;
        while (r < t.nrows && strcmp(pf_table_text(&t, r, kc), cs->c[i].id) != 0)
            r++;
        membrane_setup s = mm->setup[0];
        if (r < t.nrows)
            apply_row(&t, r, mm->bias, &s);
        if (r == t.nrows || !(mm->bias ? pf_bias_valid(&s.be) : pf_pframe_valid(&s.pf))) {
            pf_errbuf(err, errlen, "%s: curve '%s': %s", path, cs->c[i].id,
                      r == t.nrows ? "no row" : "its setup cannot be run (sizes, speed, "
                      "thickness must be positive; the picture frame's FABRIC <= FRAME, "
                      "the bias extension's LENGTH >= 2 WIDTH)");
            rc = -1;
        } else if ((mm->of_curve[i] = setup_of(mm, &s)) < 0) {
            pf_errbuf(err, errlen, "%s: more than %d distinct setups", path,
                      MEMBRANE_MAX_SETUPS);
            rc = -1;
        }
        snprintf(mm->ids[i], sizeof mm->ids[i], "%s", cs->c[i].id);
    }
    pf_table_free(&t);
    return rc;
}

static int membrane_open(const pf_inp *inp, const pf_inp_kw *rig, const pf_material *m,
                         const pf_entries *e, const pf_curves *cs, int bias, int xc, int yc,
                         void **ctx, char *err, size_t errlen)
{
    membrane_model *mm = calloc(1, sizeof *mm);
    if (!mm) {
        pf_errbuf(err, errlen, "%s:%d: out of memory for the membrane rig model (%zu "
                  "bytes)", pf_inp_file(rig), pf_inp_line(rig), sizeof *mm);
        return -1;
    }
    *ctx = mm;
    mm->bias = bias, mm->xc = xc, mm->yc = yc;
    membrane_setup *s0 = &mm->setup[0];
    mm->nsetups = 1;
    if (bias ? pf_bias_case(rig, &s0->be, err, errlen) : pf_pframe_case(rig, &s0->pf, err, errlen))
        return -1;
    /* Fsh is the material's at zone A's angle; with slip a lab's Fsh-angle
     * record depends on how it measured the angle. */
    if (bias && yc == PF_BIAS_FSH && s0->be.eslip > 0) {
        pf_errbuf(err, errlen, "%s:%d: intra-ply slip (ESLIP > 0) is fitted on force against "
                  "displacement: *RIG, TYPE=BIAS EXTENSION FORCE", pf_inp_file(rig),
                  pf_inp_line(rig));
        return -1;
    }
    s0->pf.every = s0->be.every = 1;
    const pf_inp_kw *su = pf_inp_kw_at(inp, pf_inp_find(inp, "CURVE SETUPS", -1));
    if (su && curve_setups(mm, su, cs, err, errlen))
        return -1;
    mm->m = *m;
    mm->m.props = calloc((size_t)m->nprops, sizeof(double));
    mm->opts.entries = e;
    int ok = mm->m.props != NULL;
    for (int k = 0; ok && k < mm->nsetups; k++)
        ok = (mm->setup[k].last = calloc((size_t)m->nprops, sizeof(double))) != NULL;
    if (!ok)
        pf_errbuf(err, errlen, "%s:%d: out of memory for the %d props of material %s in "
                  "%d setups (%zu bytes)", pf_inp_file(rig), pf_inp_line(rig), m->nprops,
                  m->name, mm->nsetups,
                  ((size_t)mm->nsetups + 1) * (size_t)m->nprops * sizeof(double));
    return ok ? 0 : -1;
}

static int pframe_open(const pf_inp *inp, const pf_inp_kw *rig, const pf_material *m,
                       const pf_entries *e, const pf_curves *cs, void **ctx, char *err,
                       size_t errlen)
{
    return membrane_open(inp, rig, m, e, cs, 0, PF_PFRAME_GAMMA, PF_PFRAME_FNORM, ctx, err,
                         errlen);
}

static int bias_open(const pf_inp *inp, const pf_inp_kw *rig, const pf_material *m,
                     const pf_entries *e, const pf_curves *cs, void **ctx, char *err,
                     size_t errlen)
{
    return membrane_open(inp, rig, m, e, cs, 1, PF_BIAS_GAMMA, PF_BIAS_FSH, ctx, err, errlen);
}

static int force_open(const pf_inp *inp, const pf_inp_kw *rig, const pf_material *m,
                      const pf_entries *e, const pf_curves *cs, void **ctx, char *err,
                      size_t errlen)
{
    return membrane_open(inp, rig, m, e, cs, 1, PF_BIAS_DISP, PF_BIAS_FORCE, ctx, err, errlen);
}

/* The setup a curve runs on: its own with *CURVE SETUPS, else the rig's. */
static membrane_setup *setup_for(membrane_model *mm, const pf_curve *c, char *err,
                                 size_t errlen)
{
    if (!mm->ids)
        return &mm->setup[0];
    for (int i = 0; i < mm->ncurves; i++)
        if (strcmp(mm->ids[i], c->id) == 0)
            return &mm->setup[mm->of_curve[i]];
    pf_errbuf(err, errlen, "curve '%s' was not in the case when its setups were read", c->id);
    return NULL;
}

/* The woven stiffness' temperature modifier on the trial props q (mm->m's)
 * at the setup's temperature T: 0, or -1 naming what is missing. */
static int stiffness_at(const membrane_model *mm, double T, double *q, char *err,
                        size_t errlen)
{
    if (mm->qg == 0.0 && mm->dglock == 0.0)
        return 0;
    const char *woven = pf_woven_law.prefix;
    if (strncasecmp(mm->m.name, woven, strlen(woven)) != 0 ||
        mm->m.nprops < PF_WOVEN_NPROPS_ALL) {
        pf_errbuf(err, errlen, "material %s: QG and DGLOCK (the shear stiffness' temperature) "
                  "modify %s with its TREF and TZERO (props %d-%d); it has %d props",
                  mm->m.name, woven, PF_WOVEN_TREF + 1, PF_WOVEN_TZERO + 1, mm->m.nprops);
        return -1;
    }
    double f = 1.0;
    pf_status st = pf_thermal_scale(mm->qg, T, q[PF_WOVEN_TREF], q[PF_WOVEN_TZERO], &f);
    if (st.code != PF_OK) {
        pf_errbuf(err, errlen, "material %s, QG = %g at %g: %s", mm->m.name, mm->qg, T,
                  st.what);
        return -1;
    }
    for (int k = 0; k < 6; k++)
        q[PF_WOVEN_C0 + k] *= f;
    q[PF_WOVEN_GLOCK] += mm->dglock * (T - q[PF_WOVEN_TREF]);
    return 0;
}

/* The setup's rig run for the props, cached. */
static int membrane_eval(void *ctx, const double *props, const pf_curve *c, double *y,
                         char *err, size_t errlen)
{
    membrane_model *mm = ctx;
    membrane_setup *s = setup_for(mm, c, err, errlen);
    size_t bytes = (size_t)mm->m.nprops * sizeof(double);
    if (!s)
        return -1;
    if (!s->t.v || memcmp(props, s->last, bytes) != 0) {
        pf_rig_table_free(&s->t);
        memcpy(mm->m.props, props, bytes);
        if (stiffness_at(mm, mm->bias ? s->be.temp : s->pf.temp, mm->m.props, err, errlen))
            return -1;
        if (mm->bias ? pf_bias_run(&mm->m, &mm->opts, &s->be, &s->t, err, errlen)
                     : pf_pframe_run(&mm->m, &mm->opts, &s->pf, &s->t, err, errlen))
            return -1;
        memcpy(s->last, props, bytes);
    }
    pf_fit_table_interp(&s->t, mm->xc, mm->yc, c, y);
    return 0;
}

/* The slip parameters, alike on every curve's setup (a changed one drops
 * the cached runs). */
static double *slip_param(pf_bias_setup *be, const char *name)
{
    static const char *const names[3] = {"ESLIP", "FSLIP", "DFSLIP"};
    double *slots[3] = {&be->eslip, &be->fslip, &be->dfslip};
    for (int i = 0; i < 3; i++)
        if (strcasecmp(name, names[i]) == 0)
            return slots[i];
    return NULL;
}

/* The modifier's parameters, of the model (every setup's runs dropped when
 * one changes). */
static double *modifier_param(membrane_model *mm, const char *name)
{
    return strcasecmp(name, "QG") == 0 ? &mm->qg : strcasecmp(name, "DGLOCK") == 0 ? &mm->dglock
                                                                                 : NULL;
}

static int is_force(const membrane_model *mm)
{
    return mm->bias && mm->yc == PF_BIAS_FORCE;
}

static int membrane_rig_get(void *ctx, const char *name, double *v)
{
    membrane_model *mm = ctx;
    double *p = modifier_param(mm, name);
    if (!p && is_force(mm))
        p = slip_param(&mm->setup[0].be, name);
    if (p)
        *v = *p;
    return p ? 0 : -1;
}

/* A changed value drops the runs it changes: every setup's for the
 * modifier, a setup's own for its slip. */
static int membrane_rig_set(void *ctx, const char *name, double v)
{
    membrane_model *mm = ctx;
    double *p = modifier_param(mm, name);
    if (p && *p != v)
        for (int k = 0; k < mm->nsetups; k++)
            pf_rig_table_free(&mm->setup[k].t);
    if (p) {
        *p = v;
        return 0;
    }
    for (int k = 0; k < mm->nsetups; k++) {
        double *q = is_force(mm) ? slip_param(&mm->setup[k].be, name) : NULL;
        if (!q)
            return -1;
        if (*q != v) {
            *q = v;
            pf_rig_table_free(&mm->setup[k].t);
        }
    }
    return 0;
}

static void membrane_close(void *ctx)
{
    membrane_model *mm = ctx;
    for (int k = 0; k < mm->nsetups; k++) {
        pf_rig_table_free(&mm->setup[k].t);
        free(mm->setup[k].last);
    }
    free(mm->m.props);
    free(mm->ids);
    free(mm->of_curve);
    free(mm);
}

const pf_fit_model pf_fit_model_picture_frame = {
    "PICTURE FRAME", "shear angle (deg)", "Fnorm (N/mm)", membrane_law, pframe_open,
    membrane_eval, membrane_close, membrane_rig_get, membrane_rig_set, membrane_head,
    &pf_rig_picture_frame_schema,
};

const pf_fit_model pf_fit_model_bias_extension = {
    "BIAS EXTENSION", "shear angle (deg)", "Fsh (N/mm)", membrane_law, bias_open,
    membrane_eval, membrane_close, membrane_rig_get, membrane_rig_set, membrane_head,
    &pf_rig_bias_extension_schema,
};

const pf_fit_model pf_fit_model_bias_force = {
    "BIAS EXTENSION FORCE", "displacement (mm)", "force (N)", membrane_law, force_open,
    membrane_eval, membrane_close, membrane_rig_get, membrane_rig_set, membrane_head,
    &pf_rig_bias_extension_schema,
};
