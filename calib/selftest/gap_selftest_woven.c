/* plyform gap --selftest --menu woven: twins of the woven diagnosis.
 *
 * Data: the angle grids of the Cao 2008 fixture cases (picture frame,
 * Fig. 28; bias extension, Fig. 39) through the same rigs with the props of
 * the woven-hemisphere study and a hidden effect, or none: an inter-yarn friction offset tauf
 * (prop 14), log-uniform in TAUF_LO..TAUF_HI, or a matrix viscosity (props
 * 18-19: eta log-uniform in ETA_LO..ETA_HI, nv uniform in NV_LO..NV_HI; every
 * curve on its lab's frame and speed, the rate fixture cases' *CURVE
 * SETUPS); every curve scaled by a lab factor 1 + 0.06 (2u - 1) and 0.5 %
 * uniform noise from a seeded generator.  Plan: the fixture plan's base
 * (the published model, nothing free) and the menu {friction, locking,
 * misalignment, friction + misalignment as the rung on top of friction,
 * rate}, the hidden effect's own first, fitted on the picture-frame twin,
 * judged on the bias-extension twin.  Recovered: the hidden effect the
 * ladder's top (for friction: misalignment, its rival at small angles on
 * the real data, not preferred); a false positive: any accepted when
 * nothing is hidden.  Off-menu: tauf = OFF_TAUF hidden and only locking on
 * the menu, detected when the report says the gap is not explained.
 * Coverage: the hidden twins whose interval holds the fitted models' shrink
 * on the twin's population (new labs and noise, exactly;
 * population_shrink).  The size of a hidden effect, measured without the
 * tool: the RMSE between the bias-extension truth with and without it over
 * the RMSE of the data about the truth.
 *
 * A second design, force against displacement on the two Fig. 38 specimens
 * (the fixture's gap_woven_fd_*.inp, one specimen held out at a time): a
 * hidden intra-ply slip (the rig's ESLIP, FSLIP, DFSLIP, drawn in the
 * ranges below) or none, the same lab factor and noise, menu {slip,
 * friction, friction + slip as the rung on top of slip}: the real plan's;
 * its false positives are reported apart and pooled.
 *
 * A third, thermal design: every Fig. 28 and Fig. 39 curve also at 180,
 * 200 and 220 C (fixtures/twins: the angle grids and setups, the
 * temperature on each curve's setup and as its COND1), generated through
 * gap_woven_thermal_temperature_*.inp with the viscosity drawn as for the
 * rate twins and its activation temperature QV (prop 20, TREF 200 C)
 * log-uniform in QV_LO..QV_HI, or QV = 0 (nothing hidden: an isothermal
 * viscosity); base the isothermal viscous law (ETA, NV free), menu
 * {temperature (QV free too), friction (TAUF free too: an isothermal
 * rival)}.  Recovered: temperature the ladder's top; a false positive: any
 * accepted with QV = 0.  Its size: the truth with and without QV.  On the
 * same design, the shear stiffness' temperature: G12 times exp(QG x) (the
 * model layer's QG, calib/model_membrane.c) log-uniform in QG_LO..QG_HI
 * hidden beside an isothermal viscosity, menu {stiffness temperature (QG
 * free under *FREE, RIG), temperature of the viscosity, friction}; the
 * isothermal twins' menu has it too (a false positive there).  And the
 * locking angle's temperature: on the same design with shear locking in the
 * truth (GLOCK_T at TREF, KLOCK_T) and an isothermal viscosity, GLOCK +
 * DGLOCK (T - TREF) (the model layer's DGLOCK) with DGLOCK log-uniform in
 * DGLOCK_LO..DGLOCK_HI hidden, or DGLOCK = 0 (nothing hidden); base the
 * isothermal locking and viscous law (GLOCK, KLOCK, ETA, NV free), menu
 * {locking temperature (DGLOCK free under *FREE, RIG), stiffness
 * temperature (QG), temperature of the viscosity (QV)}: the
 * gap_woven_thermal_locking_*.inp cases.
 *
 * On the angle design again, the shear locking itself: KLOCK (prop 17)
 * log-uniform in KLOCK_LO..KLOCK_HI and GLOCK (prop 16) uniform in
 * GLOCK_LO..GLOCK_HI hidden (generated through the locking case, tauf 0),
 * the friction twins' menu with locking first; recovered when locking is
 * the ladder's top (misalignment and friction its rivals at large angles);
 * its nothing-hidden twins are the friction menu's (none). */
#include "calib/gap_int.h"

#include "driver/io/errbuf.h"
#include "calib/fit.h"
#include "calib/fitcase.h"
#include "driver/io/json.h"
#include "laws/membrane/woven.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TAUF_LO 0.002   /* N/mm: sizes about 2 to 20 (docs/gap.md) */
#define TAUF_HI 0.02

#define LAB 0.06        /* lab factor 1 + LAB (2u - 1) per curve */
#define NOISE 0.005     /* relative noise, standard deviation */
#define OFF_TAUF 0.01   /* the off-menu twins' friction (size about 10) */
#define ETA_LO 0.03     /* MPa s^nv: the hidden matrix viscosity (docs/gap.md) */
#define ETA_HI 0.3
#define NV_LO 0.3       /* its rate exponent, uniform */
#define NV_HI 0.7
#define ESLIP_LO 0.02   /* the hidden intra-ply slip: ESLIP log-uniform, */
#define ESLIP_HI 0.2
#define FSLIP_LO 0.002  /* FSLIP uniform (N/mm), */
#define FSLIP_HI 0.02
#define DFSLIP_LO 0.01  /* DFSLIP log-uniform (N/mm) */
#define DFSLIP_HI 0.05
#define QV_LO 1500.0    /* K: the hidden activation temperature of the viscosity, */
#define QV_HI 25000.0   /* log-uniform (a_T(180 C) 1.15 to 10.3 about TREF 200 C) */
#define QG_LO 300.0     /* K: the hidden activation temperature of G12, log-uniform */
#define QG_HI 12000.0   /* (G12(180 C) / G12(200 C) 1.03 to 3.06) */
#define GLOCK_T 30.0    /* deg at TREF: the locking twins' truth, */
#define KLOCK_T 5.0     /* MPa (the locking fixture case's start) */
#define DGLOCK_LO 0.02  /* deg/deg: the hidden temperature slope of GLOCK, */
#define DGLOCK_HI 0.5   /* log-uniform (0.4 to 10 deg at 180 and 220 C) */
#define KLOCK_LO 1.0    /* MPa: the hidden shear locking's stiffness, log-uniform, */
#define KLOCK_HI 30.0
#define GLOCK_LO 25.0   /* deg: and its angle, uniform (the twins shear to 45 deg) */
#define GLOCK_HI 38.0

/* Hidden friction, nothing, friction off the menu, hidden matrix viscosity;
 * on the force-displacement design: hidden intra-ply slip, nothing; on the
 * thermal design: a hidden temperature dependence of the viscosity,
 * nothing (an isothermal one), one of the shear stiffness, one of the
 * locking angle, nothing beside an isothermal locking. */
typedef enum {
    WT_HIDDEN, WT_NONE, WT_OFFMENU, WT_RATE, WT_SLIP, WT_NONE_FD, WT_THERMAL, WT_NONE_T,
    WT_STIFF, WT_LOCKT, WT_NONE_L, WT_SHEARLOCK, WT_KINDS
} wkind;

/* Every kind's name (--only, the sizes' CSV). */
static const char *const KIND_NAME[WT_KINDS] = {
    "friction", "none", "offmenu", "rate", "slip", "none_fd", "temperature", "none_t", "stiffness",
    "locking", "none_l", "shearlock"};

#define WT_FD(kind) ((kind) == WT_SLIP || (kind) == WT_NONE_FD)
#define WT_T(kind) ((kind) >= WT_THERMAL && (kind) <= WT_NONE_L)
#define WT_L(kind) ((kind) == WT_LOCKT || (kind) == WT_NONE_L)
#define WT_NOTHING(kind) \
    ((kind) == WT_NONE || (kind) == WT_NONE_FD || (kind) == WT_NONE_T || (kind) == WT_NONE_L)

/* What a twin hides: props idx[0..n-1] = v, or rig parameters rig[0..nrig-1]
 * = rv; idx[0] (or rig[0]) sizes it (0 = without). */
typedef struct {
    int n, idx[5];
    double v[5];
    int nrig;
    const char *rig[3];
    double rv[3];
} hidden;

/* The hidden rig parameters on the case's model (ESLIP as given, or 0). */
static int set_rig(const pf_fit_case *fc, const hidden *h, int with)
{
    int rc = 0;
    for (int i = 0; i < h->nrig && rc == 0; i++)
        rc = fc->model->rig_set(fc->model_ctx, h->rig[i], with || i ? h->rv[i] : 0.0);
    return rc;
}

typedef struct {
    double se_effect, se_noise;   /* for the size, on the judged data */
    int ntruth;                   /* the judged truth, point by point */
    double truth[PF_GAP_SUM_PRED];
} sums;

/* One case's curves through its rig with the hidden props, scaled and
 * noised, to out. */
static int write_curves(const pf_entries *e, const char *case_path, const hidden *h,
                        unsigned long long *rng, const char *out, sums *z, char *err,
                        size_t errlen)
{
    pf_fit_case fc;
    if (pf_fit_case_read(case_path, e, &fc, err, errlen))
        return -1;
    if (h->nrig && !fc.model->rig_set) {
        pf_errbuf(err, errlen, "%s: rig %s has no parameter %s to hide", case_path,
                  fc.model->rig, h->rig[0]);
        pf_fit_case_free(&fc);
        return -1;
    }
    FILE *f = fopen(out, "w");
    int rc = f ? 0 : -1;
    if (f) {
        fprintf(f, "# plyform gap woven twin of %s", case_path);
        for (int i = 0; i < h->nrig; i++)
            fprintf(f, ", %s = %g", h->rig[i], h->rv[i]);
        if (!h->nrig)
            fprintf(f, ", prop %d = %g", h->idx[0] + 1, h->v[0]);
        fprintf(f, "\n");
        fprintf(f, "series,x,y");
        for (int j = 0; j < fc.curves.ncond; j++)
            fprintf(f, ",c%d", j + 1);
        fprintf(f, "\n");
    }
    double props[256];
    for (int k = 0; rc == 0 && k < fc.curves.ncurves; k++) {
        const pf_curve *c = &fc.curves.c[k];
        double *y = malloc(2 * ((size_t)c->n + 1) * sizeof *y), *y0 = y ? y + c->n + 1 : NULL;
        double lab = 1 + LAB * (2 * pf_fit_uniform(rng) - 1);
        pf_fit_case_props(&fc, fc.start, c, props);
        for (int i = 0; i < h->n; i++)
            props[h->idx[i]] = h->v[i];
        rc = y ? set_rig(&fc, h, 1) : -1;
        if (rc == 0)
            rc = fc.model->eval(fc.model_ctx, props, c, y, err, errlen);
        if (h->n)
            props[h->idx[0]] = 0;
        if (rc == 0)
            rc = set_rig(&fc, h, 0);
        if (rc == 0)
            rc = fc.model->eval(fc.model_ctx, props, c, y0, err, errlen);
        for (int i = 0; rc == 0 && i < c->n; i++) {
            double d = y[i] * (lab + NOISE * (2 * pf_fit_uniform(rng) - 1) * sqrt(3.0));
            fprintf(f, "%s,%.17g,%.17g", c->id, c->x[i], d);
            for (int j = 0; j < fc.curves.ncond; j++)
                fprintf(f, ",%.17g", c->cond[j]);
            fprintf(f, "\n");
            z->se_effect += (y[i] - y0[i]) * (y[i] - y0[i]), z->se_noise += (d - y[i]) * (d - y[i]);
            if (z->ntruth < PF_GAP_SUM_PRED)
                z->truth[z->ntruth++] = y[i];
        }
        free(y);
    }
    if (f && fclose(f) && rc == 0)
        rc = -1;
    if (rc && !err[0])
        pf_errbuf(err, errlen, "cannot write %s", out);
    pf_fit_case_free(&fc);
    return rc;
}

/* A fixture case with DATA= the twin's file and X=, Y=, COND1.. its
 * columns; a *CURVE SETUPS file stays the fixture's (its path made
 * absolute). */
static int write_case(const char *fixture, const char *data, const char *out)
{
    static const char su[] = "*CURVE SETUPS, DATA=";
    char text[16384], *p;
    FILE *f = fopen(fixture, "r");
    size_t n = f ? fread(text, 1, sizeof text - 1, f) : 0;
    if (f)
        fclose(f);
    text[n] = '\0';
    if (n == sizeof text - 1)   /* a longer case would be cut: refuse it */
        return -1;
    if (!(p = strstr(text, "*FIT, DATA=")) || !(f = fopen(out, "w")))
        return -1;
    const char *rest = strstr(p, ", MEASURE="), *slash = strrchr(fixture, '/');
    const char *eol = strchr(p, '\n');
    char *setups = strstr(p, su), conds[64] = "", key[16];
    for (int j = 1; j <= PF_CURVE_MAX_COND; j++) {
        snprintf(key, sizeof key, "COND%d=", j);
        const char *c = strstr(p, key);
        if (c && (!eol || c < eol))
            snprintf(conds + strlen(conds), sizeof conds - strlen(conds), ", COND%d=c%d", j, j);
    }
    if (setups)
        *setups = '\0';
    fprintf(f, "%.*s*FIT, DATA=%s, CURVE=series, X=x, Y=y%s%s", (int)(p - text), text, data,
            conds, rest ? rest : "\n");
    if (setups)
        fprintf(f, "%s%.*s/%s", su, slash ? (int)(slash - fixture) : 1, slash ? fixture : ".",
                setups + sizeof su - 1);
    return fclose(f);
}

#define EFF_F "*EFFECT, NAME=friction, CASE=friction_pf.inp, VALIDATE=friction_be.inp\n"
#define EFF_L "*EFFECT, NAME=locking, CASE=locking_pf.inp, VALIDATE=locking_be.inp\n"
#define EFF_M "*EFFECT, NAME=misalignment, CASE=misalignment_pf.inp, " \
              "VALIDATE=misalignment_be.inp, SEPARATE=the fabric placed at known misalignments\n"
#define EFF_FM "*EFFECT, NAME=friction + misalignment, CASE=friction_misalignment_pf.inp, " \
               "VALIDATE=friction_misalignment_be.inp, AFTER=friction, ADDS=misalignment\n"
#define EFF_R "*EFFECT, NAME=rate, CASE=rate_pf.inp, VALIDATE=rate_be.inp\n"

#define EFF_T "*EFFECT, NAME=temperature, CASE=thermal_temperature_pf.inp, " \
              "VALIDATE=thermal_temperature_be.inp\n"
#define EFF_TF "*EFFECT, NAME=friction, CASE=thermal_friction_pf.inp, " \
               "VALIDATE=thermal_friction_be.inp\n"
#define EFF_G "*EFFECT, NAME=stiffness temperature, CASE=thermal_stiffness_pf.inp, " \
              "VALIDATE=thermal_stiffness_be.inp\n"

#define EFF_LD "*EFFECT, NAME=locking temperature, CASE=thermal_locking_dglock_pf.inp, " \
               "VALIDATE=thermal_locking_dglock_be.inp\n"
#define EFF_LG "*EFFECT, NAME=stiffness temperature, CASE=thermal_locking_qg_pf.inp, " \
               "VALIDATE=thermal_locking_qg_be.inp\n"
#define EFF_LV "*EFFECT, NAME=temperature, CASE=thermal_locking_qv_pf.inp, " \
               "VALIDATE=thermal_locking_qv_be.inp\n"

#define EFF_S "*EFFECT, NAME=slip, CASE=fd_slip.inp, RIG\n"
#define EFF_SF "*EFFECT, NAME=friction, CASE=fd_friction.inp\n"
#define EFF_FS "*EFFECT, NAME=friction + slip, CASE=fd_friction_slip.inp, AFTER=slip, " \
               "ADDS=friction\n"

/* The hidden effect's own first (the scores read effect 0). */
static const char *const menus[WT_KINDS] = {EFF_F EFF_L EFF_M EFF_FM EFF_R,
                                            EFF_F EFF_L EFF_M EFF_FM EFF_R, EFF_L,
                                            EFF_R EFF_F EFF_L EFF_M EFF_FM,
                                            EFF_S EFF_SF EFF_FS, EFF_S EFF_SF EFF_FS,
                                            EFF_T EFF_TF, EFF_T EFF_TF EFF_G, EFF_G EFF_T EFF_TF,
                                            EFF_LD EFF_LG EFF_LV, EFF_LD EFF_LG EFF_LV,
                                            EFF_L EFF_F EFF_M EFF_FM EFF_R};

/* One test's twin: dir/NAME.csv generated through the fixture case
 * gap_woven_PRE GEN SUF.inp, and the fixture cases gap_woven_PRE KIND
 * SUF.inp copied to dir/PRE KIND SUF.inp reading it. */
static int write_test(const pf_entries *e, const char *fx, const char *dir, const char *pre,
                      const char *suf, const char *name, const char *gen,
                      const char *const *kinds, int nk, const hidden *h,
                      unsigned long long *rng, sums *z, char *err, size_t errlen)
{
    char in[1200], out[1200], data[1200];
    snprintf(in, sizeof in, "%s/cases/gap_woven_%s%s%s.inp", fx, pre, gen, suf);
    snprintf(data, sizeof data, "%s/%s.csv", dir, name);
    if (write_curves(e, in, h, rng, data, z, err, errlen))
        return -1;
    for (int k = 0; k < nk; k++) {
        snprintf(in, sizeof in, "%s/cases/gap_woven_%s%s%s.inp", fx, pre, kinds[k], suf);
        snprintf(out, sizeof out, "%s/%s%s%s.inp", dir, pre, kinds[k], suf);
        if (write_case(in, data, out)) {
            pf_errbuf(err, errlen, "cannot copy %s to %s", in, out);
            return -1;
        }
    }
    return 0;
}

/* An angle design's fixture cases gap_woven_PRE KIND_{pf,be}.inp: kinds[0]
 * is the base, gen the generator of the twin's curves. */
typedef struct {
    const char *pre, *gen;
    int nk;
    const char *const *kinds;
} design;

/* The twin's data, cases and plan in dir; zbe gets the size's sums and the
 * judged truth (the bias extension's; both specimens' on the
 * force-displacement design, the Fig. 38 cases: one specimen held out at a
 * time, the real plan's stated noise floor). */
static int write_twin(const pf_entries *e, const pf_gap_selftest_opts *o, const char *dir,
                      wkind kind, const hidden *h, unsigned long long *rng, sums *zbe,
                      char *err, size_t errlen)
{
    static const char *const kinds[6] = {"seed", "friction", "locking", "misalignment",
                                         "friction_misalignment", "rate"};
    static const char *const thermal[4] = {"rate", "temperature", "friction", "stiffness"};
    static const char *const locking[4] = {"locking", "locking_dglock", "locking_qg",
                                           "locking_qv"};
    static const char *const fd[4] = {"seed", "slip", "friction", "friction_slip"};
    static const char *const tests[2] = {"pf", "be"};
    const char *fx = o->fixtures, *iv = pf_gap_selftest_interval(o, 1);
    char plan[1024], suf[4];
    /* two specimens: the percentile interval whatever the option (the
     * bootstrap-t bounds nothing below PF_GAP_T_MIN curves) */
    if (WT_FD(kind)) {
        if (write_test(e, fx, dir, "fd_", "", "fd", "slip", fd, 4, h, rng, zbe, err, errlen))
            return -1;
        snprintf(plan, sizeof plan, "*GAP, NAME=woven_fd_twin\n*BASE, CASE=fd_seed.inp\n%s"
                 "*REGIMES\n 0., 10., 20., 30., 50., 105.\n*NOISE, FLOOR=0.1\n"
                 "*BOOTSTRAP, B=200, SEED=1\n", menus[kind]);
        return pf_gap_twin_text(dir, "plan.inp", plan);
    }
    design d = {"", kind == WT_RATE ? "rate" : kind == WT_SHEARLOCK ? "locking" : "friction", 6,
                kinds};
    if (WT_L(kind))
        d = (design){"thermal_", "locking_dglock", 4, locking};
    else if (WT_T(kind))
        d = (design){"thermal_", "temperature", 4, thermal};
    sums zpf = {0};
    for (int t = 0; t < 2; t++) {
        snprintf(suf, sizeof suf, "_%s", tests[t]);
        if (write_test(e, fx, dir, d.pre, suf, tests[t], d.gen, d.kinds, d.nk, h, rng,
                       t ? zbe : &zpf, err, errlen))
            return -1;
    }
    snprintf(plan, sizeof plan, "*GAP, NAME=woven_twin\n*BASE, CASE=%s%s_pf.inp, "
             "VALIDATE=%s%s_be.inp\n%s*REGIMES\n 1., 10., 20., 30., 40., 45.\n"
             "*BOOTSTRAP, B=200, SEED=1%s\n", d.pre, d.kinds[0], d.pre, d.kinds[0],
             menus[kind], iv);
    return pf_gap_twin_text(dir, "plan.inp", plan);
}

/* The shrink the interval should hold: the fitted models' held-out
 * predictions on the twin's population, new labs and noise on the same
 * truth: E(b - y0 (L + e))^2 = (b - y0)^2 + y0^2 (LAB^2 / 3 + NOISE^2). */
static int population_shrink(const sums *z, const pf_gap_summary *s, double *shrink,
                             char *err, size_t errlen)
{
    if (z->ntruth != s->npred) {
        pf_errbuf(err, errlen, "woven twin: %d held-out points, %d truth points", s->npred,
                  z->ntruth);
        return -1;
    }
    double sb = 0, se = 0, v = LAB * LAB / 3 + NOISE * NOISE;
    for (int k = 0; k < s->npred; k++) {
        double y0 = z->truth[k], b = s->pred[k][2], f = s->pred[k][3];
        sb += (b - y0) * (b - y0) + y0 * y0 * v, se += (f - y0) * (f - y0) + y0 * y0 * v;
    }
    *shrink = se > 0 ? sqrt(sb / se) : NAN;
    return 0;
}

typedef struct {
    int n[WT_KINDS], hits[WT_KINDS];        /* hidden kinds: size >= 3 */
    int nsmall[WT_KINDS], small_hits[WT_KINDS], covered[WT_KINDS];
    int rival, confounded;        /* hidden friction: misalignment accepted too, or confounded */
    double size_lo, size_hi;
} wtally;

typedef struct {
    const pf_entries *e;
    const pf_gap_selftest_opts *o;
    wkind kind;
    const hidden *h;
    unsigned long long *rng;
    sums *z;
} wtwin_job;

static int write_job(void *ctx, const char *dir, char *err, size_t errlen)
{
    wtwin_job *j = ctx;
    return write_twin(j->e, j->o, dir, j->kind, j->h, j->rng, j->z, err, errlen) ? -1 : 0;
}

/* On the two-specimen design no interval is drawn (too few curves to bound
 * a shrink, calib/gap_interval.c), so nothing is accepted: the effect the
 * report names is the one of largest shrink above 1.2 whose interval is
 * reported too few (-1: none).  Elsewhere the ladder's top. */
static int named(const pf_gap_summary *s, wkind kind)
{
    if (!WT_FD(kind))
        return pf_gap_top(s);
    int best = -1;
    for (int i = 0; i < s->neffects; i++)
        if (isnan(s->lo[i]) && s->shrink[i] > 1.2 && (best < 0 || s->shrink[i] > s->shrink[best]))
            best = i;
    return best;
}

static int one_twin(const pf_entries *e, const pf_gap_selftest_opts *o, wkind kind,
                    const hidden *h,
                    unsigned long long *rng, wtally *t, char *err, size_t errlen)
{
    sums z = {0};
    pf_gap_summary s;
    wtwin_job j = {e, o, kind, h, rng, &z};
    int rc = pf_gap_twin_run(e, write_job, &j, &s, err, errlen);
    if (rc != 0)
        return rc;
    double size = sqrt(z.se_effect / z.se_noise), truth = NAN;
    int top = named(&s, kind);
    if (!WT_NOTHING(kind) && kind != WT_OFFMENU &&
        (rc = pf_gap_sizes_add(o, KIND_NAME[kind], size, &s, top, err, errlen)) != 0)
        return rc;
    if (WT_NOTHING(kind))
        t->n[kind]++, t->hits[kind] += top >= 0;
    else if (kind == WT_OFFMENU)
        t->n[kind]++, t->hits[kind] += s.unexplained;
    else if (size < 3)
        t->nsmall[kind]++, t->small_hits[kind] += top == 0;
    else if ((rc = population_shrink(&z, &s, &truth, err, errlen)) == 0) {
        t->n[kind]++, t->hits[kind] += top == 0;
        if (kind == WT_HIDDEN) {
            t->rival += strcmp(s.verdict[2], "accepted") == 0;
            t->confounded += strcmp(s.verdict[2], "confounded") == 0;
        }
        t->covered[kind] += kind == WT_SLIP ? isnan(s.lo[0])
                                            : truth >= s.lo[0] && truth <= s.hi[0];
        t->size_lo = fmin(t->size_lo, size), t->size_hi = fmax(t->size_hi, size);
    }
    return rc;
}

/* What a twin of this kind hides, drawn from rng. */
static hidden draw_hidden(wkind kind, unsigned long long *rng)
{
    hidden h = {.n = 1, .idx = {PF_WOVEN_TAUF}};
    if (kind == WT_OFFMENU)
        h.v[0] = OFF_TAUF;
    else if (kind == WT_HIDDEN)
        h.v[0] = TAUF_LO * pow(TAUF_HI / TAUF_LO, pf_fit_uniform(rng));
    else if (kind == WT_RATE) {
        h.n = 2, h.idx[0] = PF_WOVEN_ETA, h.idx[1] = PF_WOVEN_NV;
        h.v[0] = ETA_LO * pow(ETA_HI / ETA_LO, pf_fit_uniform(rng));
        h.v[1] = NV_LO + (NV_HI - NV_LO) * pf_fit_uniform(rng);
    } else if (WT_T(kind)) {
        h.n = 3, h.idx[0] = PF_WOVEN_QV, h.idx[1] = PF_WOVEN_ETA, h.idx[2] = PF_WOVEN_NV;
        h.v[0] = QV_LO * pow(QV_HI / QV_LO, pf_fit_uniform(rng));
        h.v[1] = ETA_LO * pow(ETA_HI / ETA_LO, pf_fit_uniform(rng));
        h.v[2] = NV_LO + (NV_HI - NV_LO) * pf_fit_uniform(rng);
        if (kind != WT_THERMAL)
            h.v[0] = 0;   /* the same viscosity, isothermal */
        if (kind == WT_STIFF) {   /* QG sizes it (QV = 0 either way) */
            h.nrig = 1, h.rig[0] = "QG";
            h.rv[0] = QG_LO * pow(QG_HI / QG_LO, pf_fit_uniform(rng));
        } else if (WT_L(kind)) {   /* DGLOCK sizes it, the locking kept without */
            h.n = 5, h.idx[3] = PF_WOVEN_GLOCK, h.idx[4] = PF_WOVEN_KLOCK;
            h.v[3] = GLOCK_T, h.v[4] = KLOCK_T;
            h.nrig = 1, h.rig[0] = "DGLOCK";
            h.rv[0] = kind == WT_LOCKT
                          ? DGLOCK_LO * pow(DGLOCK_HI / DGLOCK_LO, pf_fit_uniform(rng))
                          : 0.0;
        }
    } else if (kind == WT_SHEARLOCK) {   /* KLOCK sizes it */
        h.n = 2, h.idx[0] = PF_WOVEN_KLOCK, h.idx[1] = PF_WOVEN_GLOCK;
        h.v[0] = KLOCK_LO * pow(KLOCK_HI / KLOCK_LO, pf_fit_uniform(rng));
        h.v[1] = GLOCK_LO + (GLOCK_HI - GLOCK_LO) * pf_fit_uniform(rng);
    } else if (WT_FD(kind)) {
        hidden fd = {.nrig = 3, .rig = {"ESLIP", "FSLIP", "DFSLIP"}};
        h = fd;
        if (kind == WT_SLIP) {
            h.rv[0] = ESLIP_LO * pow(ESLIP_HI / ESLIP_LO, pf_fit_uniform(rng));
            h.rv[1] = FSLIP_LO + (FSLIP_HI - FSLIP_LO) * pf_fit_uniform(rng);
            h.rv[2] = DFSLIP_LO * pow(DFSLIP_HI / DFSLIP_LO, pf_fit_uniform(rng));
        } else
            h.rv[2] = DFSLIP_LO;   /* ESLIP 0: nothing hidden */
    }
    return h;
}

enum { NFAM = 7 };
static const wkind fam[NFAM] = {WT_HIDDEN, WT_RATE,  WT_SLIP,     WT_THERMAL,
                                WT_STIFF,  WT_LOCKT, WT_SHEARLOCK};
static const char *const fname[NFAM] = {"friction",  "rate",    "slip",     "temperature",
                                        "stiffness", "locking", "shearlock"};

/* The pooled rates of a tally.  The coverage is the angle designs' (Fig. 39
 * and thermal): with two specimens the slip twins get no interval, and
 * their "coverage" counts the twins reported too few to bound
 * (slip_too_few_rate). */
typedef struct {
    int nh, ns;
    double rec, small, cov, fp, fp_fd, fp_t, fp_l, off;
} wrates;

static wrates pooled(const wtally *t)
{
    wrates r = {0};
    int hits = 0, small_hits = 0, covered = 0;
    for (int f = 0; f < NFAM; f++)
        r.nh += t->n[fam[f]], r.ns += t->nsmall[fam[f]], hits += t->hits[fam[f]],
        small_hits += t->small_hits[fam[f]],
        covered += fam[f] != WT_SLIP ? t->covered[fam[f]] : 0;
    r.rec = pf_gap_rate(hits, r.nh), r.small = pf_gap_rate(small_hits, r.ns);
    r.cov = pf_gap_rate(covered, r.nh - t->n[WT_SLIP]);
    int fp_hits = 0, fp_n = 0;
    for (int k = 0; k < WT_KINDS; k++)
        if (WT_NOTHING(k))
            fp_hits += t->hits[k], fp_n += t->n[k];
    r.fp = pf_gap_rate(fp_hits, fp_n);
    r.fp_fd = pf_gap_rate(t->hits[WT_NONE_FD], t->n[WT_NONE_FD]);
    r.fp_t = pf_gap_rate(t->hits[WT_NONE_T], t->n[WT_NONE_T]);
    r.fp_l = pf_gap_rate(t->hits[WT_NONE_L], t->n[WT_NONE_L]);
    r.off = pf_gap_rate(t->hits[WT_OFFMENU], t->n[WT_OFFMENU]);
    return r;
}

/* "12.5 % of 8", or "no twins scored" */
static const char *rate_of(char *b, size_t len, int hits, int n)
{
    if (n)
        snprintf(b, len, "%5.1f %% of %d", 100 * pf_gap_rate(hits, n), n);
    else
        snprintf(b, len, "no twins scored");
    return b;
}

static void print_rates(const wtally *t, const wrates *r, const pf_gap_selftest_opts *o)
{
    printf("plyform gap self-test: %d twin%s per scenario (woven, Cao 2008 rigs%s)\n", o->ntwins, o->ntwins == 1 ? "" : "s",
           pf_gap_selftest_interval(o, 1));
    printf("  hidden effect recovered              %7s  (target >= 90; %d twins, sizes "
           "%.1f-%.1f x noise)\n", PF_GAP_PCT_OF(r->rec, 1), r->nh, t->size_lo, t->size_hi);
    for (int f = 0; f < NFAM; f++)
        printf("    %-11s recovered %s, below three times the noise %s, %s %7s\n",
               fname[f], rate_of((char[48]){0}, 48, t->hits[fam[f]], t->n[fam[f]]),
               rate_of((char[48]){0}, 48, t->small_hits[fam[f]], t->nsmall[fam[f]]),
               fam[f] == WT_SLIP ? "too few to bound" : "coverage",
               PF_GAP_PCT(t->covered[fam[f]], t->n[fam[f]], 1));
    printf("  ... misalignment accepted beside friction %7s, confounded with it %7s\n",
           PF_GAP_PCT(t->rival, t->n[WT_HIDDEN], 1),
           PF_GAP_PCT(t->confounded, t->n[WT_HIDDEN], 1));
    printf("  false positives, nothing hidden      %7s  (target <= 10; force-displacement "
           "design %7s, three temperatures %7s, with locking %7s)\n", PF_GAP_PCT_OF(r->fp, 1),
           PF_GAP_PCT_OF(r->fp_fd, 1), PF_GAP_PCT_OF(r->fp_t, 1), PF_GAP_PCT_OF(r->fp_l, 1));
    printf("  shrink intervals holding the truth   %7s  (target 90-98; the angle designs: "
           "two specimens bound nothing)\n", PF_GAP_PCT_OF(r->cov, 1));
    printf("  off-menu friction (menu: locking) reported unexplained %7s\n",
           PF_GAP_PCT_OF(r->off, 1));
}

static int write_rates(const wtally *t, const wrates *r, const pf_gap_selftest_opts *o,
                       char *err, size_t errlen)
{
    pf_json j;
    pf_gap_selftest_json_begin(&j, "woven", o->ntwins);
    pf_json_number(&j, "recovery_rate", r->rec);
    pf_json_number(&j, "hidden_scored", r->nh);
    pf_json_number(&j, "hidden_below_3x", r->ns);
    pf_json_number(&j, "recovery_rate_below_3x", r->small);
    for (int f = 0; f < NFAM; f++)
        pf_gap_json_family(&j, fname[f], t->hits[fam[f]], t->n[fam[f]],
                           fam[f] == WT_SLIP ? 0 : t->covered[fam[f]]);   /* slip: no interval */
    pf_json_number(&j, "misalignment_accepted_rate", pf_gap_rate(t->rival, t->n[WT_HIDDEN]));
    pf_json_number(&j, "misalignment_confounded_rate",
                   pf_gap_rate(t->confounded, t->n[WT_HIDDEN]));
    pf_json_number(&j, "false_positive_rate", r->fp);
    pf_json_number(&j, "false_positive_rate_force_displacement", r->fp_fd);
    pf_json_number(&j, "false_positive_rate_three_temperatures", r->fp_t);
    pf_json_number(&j, "false_positive_rate_locking", r->fp_l);
    pf_json_number(&j, "coverage", r->cov);
    pf_json_number(&j, "slip_too_few_rate", pf_gap_rate(t->covered[WT_SLIP], t->n[WT_SLIP]));
    pf_json_number(&j, "offmenu_detected", r->off);
    return pf_gap_selftest_json_end(&j, o, err, errlen);
}

int pf_gap_selftest_woven(const pf_entries *e, const pf_gap_selftest_opts *o, char *err,
                          size_t errlen)
{
    wtally t = {.size_lo = INFINITY};
    int rc = pf_gap_sizes_begin(o, err, errlen), ntwins = o->ntwins;
    for (int k = 0; rc == 0 && k < ntwins; k++)
        for (int kind = 0; rc == 0 && kind < WT_KINDS; kind++) {
            if ((rc = pf_gap_only(o, KIND_NAME, WT_KINDS, kind, err, errlen)) != 0) {
                rc = rc < 0 ? rc : 0;
                continue;
            }
            /* the first two kinds keep the seeds of the two-scenario version */
            unsigned long long rng = 0x9E3779B97F4A7C15ULL *
                (unsigned long long)(kind < 2 ? 2 * k + kind + 1 : kind * ntwins + k + 1);
            hidden h = draw_hidden((wkind)kind, &rng);
            pf_gap_selftest_step(o, k * WT_KINDS + kind, ntwins * WT_KINDS);
            rc = one_twin(e, o, (wkind)kind, &h, &rng, &t, err, errlen);
        }
    pf_gap_selftest_step(o, ntwins * WT_KINDS, ntwins * WT_KINDS);
    if (rc)
        return rc;
    wrates r = pooled(&t);
    print_rates(&t, &r, o);
    return write_rates(&t, &r, o, err, errlen);
}
