#include "driver/rigs/rotation_bending.h"

#include "driver/cases/casekw.h"
#include "driver/cases/check.h"
#include "driver/io/errbuf.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

typedef struct {
    const pf_rotbend_setup *s;
    int n;
    double T, L;            /* duration, effective bending length */
    double *phi, *dphi, *ddphi;   /* at t_i = i T / n */
} rotbend;

static double command(const pf_rotbend_setup *s, double t)
{
    return s->rpm * 2.0 * M_PI / 60.0 * t;
}

/* The servo's rotation: RK4 on (phi, phi') with 20 substeps an increment;
 * without inertia the rotation is the command. */
static void kinematics(rotbend *r)
{
    const pf_rotbend_setup *s = r->s;
    double h = r->T / r->n, w = s->rpm * 2.0 * M_PI / 60.0;
    double y[2] = {0.0, 0.0};
    for (int i = 0; i <= r->n; i++) {
        double t = i * h;
        if (!s->inertia) {
            r->phi[i] = command(s, t), r->dphi[i] = w, r->ddphi[i] = 0.0;
            continue;
        }
        r->phi[i] = y[0], r->dphi[i] = y[1];
        r->ddphi[i] = s->wn * s->wn * (command(s, t) - y[0]) - 2 * s->zeta * s->wn * y[1];
        for (int k = 0; k < 20 && i < r->n; k++) {
            double dt = h / 20, tk = t + k * dt, f[4][2], z[2];
            for (int st = 0; st < 4; st++) {
                double c = st == 0 ? 0.0 : (st == 3 ? 1.0 : 0.5);
                double *prev = st ? f[st - 1] : NULL;
                z[0] = y[0] + (prev ? c * dt * prev[0] : 0.0);
                z[1] = y[1] + (prev ? c * dt * prev[1] : 0.0);
                f[st][0] = z[1];
                f[st][1] = s->wn * s->wn * (command(s, tk + c * dt) - z[0]) -
                           2 * s->zeta * s->wn * z[1];
            }
            for (int j = 0; j < 2; j++)
                y[j] += dt / 6 * (f[0][j] + 2 * f[1][j] + 2 * f[2][j] + f[3][j]);
        }
    }
}

/* The record's slope of rows j..j+1. */
static double chord(const pf_rotbend_setup *s, int j)
{
    return (s->rec_phi[j + 1] - s->rec_phi[j]) / (s->rec_t[j + 1] - s->rec_t[j]);
}

/* The record's rate at row j: the slopes either side weighted by the other
 * side's spacing (second order on uneven rows), one-sided at the ends. */
static double record_rate(const pf_rotbend_setup *s, int j)
{
    const double *t = s->rec_t;
    int k = j < 1 ? 1 : (j > s->rec_n - 2 ? s->rec_n - 2 : j);
    double h0 = t[k] - t[k - 1], h1 = t[k + 1] - t[k], c0 = chord(s, k - 1), c1 = chord(s, k);
    double mid = (c0 * h1 + c1 * h0) / (h0 + h1);
    if (j == 0)
        return c0 - h0 * (c1 - c0) / (h0 + h1);
    return j == s->rec_n - 1 ? c1 + h1 * (c1 - c0) / (h0 + h1) : mid;
}

/* The record's acceleration at an inner row k: the difference of the slopes
 * either side over the half span. */
static double accel3(const pf_rotbend_setup *s, int k)
{
    return 2.0 * (chord(s, k) - chord(s, k - 1)) / (s->rec_t[k + 1] - s->rec_t[k - 1]);
}

/* ... and at any row: the end rows extrapolated linearly from the two inner
 * rows next to them (second order, as inside), or their neighbour's on a
 * three-row record. */
static double record_accel(const pf_rotbend_setup *s, int j)
{
    int n = s->rec_n;
    const double *t = s->rec_t;
    if (j > 0 && j < n - 1)
        return accel3(s, j);
    if (n < 4)
        return accel3(s, 1);
    int a = j == 0 ? 1 : n - 2, b = j == 0 ? 2 : n - 3;
    return accel3(s, a) + (t[j] - t[a]) * (accel3(s, b) - accel3(s, a)) / (t[b] - t[a]);
}

/* The measured drive: the record interpolated by cubic Hermite segments
 * through the rows' rates, so that the section sees a rate second order in
 * the spacing (a piecewise-linear record would hand it the chord slopes,
 * first order, and bias J); the acceleration interpolated between rows. */
static void recorded(rotbend *r)
{
    const pf_rotbend_setup *s = r->s;
    const double *tr = s->rec_t, *pr = s->rec_phi;
    int j = 0;
    for (int i = 0; i <= r->n; i++) {
        double t = i < r->n ? i * (r->T / r->n) : r->T;
        while (j < s->rec_n - 2 && t >= tr[j + 1])
            j++;
        double h = tr[j + 1] - tr[j], u = (t - tr[j]) / h, u2 = u * u, u3 = u2 * u;
        double m0 = h * record_rate(s, j), m1 = h * record_rate(s, j + 1);
        r->phi[i] = (2 * u3 - 3 * u2 + 1) * pr[j] + (u3 - 2 * u2 + u) * m0 +
                    (3 * u2 - 2 * u3) * pr[j + 1] + (u3 - u2) * m1;
        r->dphi[i] = ((6 * u2 - 6 * u) * (pr[j] - pr[j + 1]) + (3 * u2 - 4 * u + 1) * m0 +
                      (3 * u2 - 2 * u) * m1) / h;
        r->ddphi[i] = record_accel(s, j) + u * (record_accel(s, j + 1) - record_accel(s, j));
    }
}

static double at(const rotbend *r, const double *v, double t)
{
    double x = t / r->T * r->n;
    int i = (int)floor(x);
    if (i < 0)
        return v[0];
    if (i >= r->n)
        return v[r->n];
    return v[i] + (x - i) * (v[i + 1] - v[i]);
}

static int input(void *ctx, int k, double t, pf_shost_input *in)
{
    (void)k;
    const rotbend *r = ctx;
    memset(in, 0, sizeof *in);
    in->k[0] = at(r, r->phi, t) / r->L;
    in->F[0] = in->F[3] = 1.0;
    in->temp = r->s->temperature;
    return 0;
}

typedef struct {
    const rotbend *r;
    pf_rig_table *t;
} rb_out;

/* COMPLIANCE: the specimen's rotation at the increment's end solves
 * r(phi_s) = phi_s + c M(phi_s) - phi = 0 (phi the motor's), by Newton's
 * method on the section's answers: from the zero increment (call 0: its
 * moment, the jump a viscous law makes when the rate drops, and its tangent
 * dM/dphi_s), then from trial increments to each iterate until |r| is
 * rounding (1e-12 of phi + c |M|).  A law linear in the increment (elastic,
 * Voigt-Kelvin) is solved by the first step, the trial only confirms it.
 * One step is not enough for a law whose moment depends on the increment's
 * rate non-linearly: the cross-viscosity Voigt-Kelvin law's tangent at zero
 * rate holds eta0, not the eta(gdot) of the running rate, and one step left
 * the moment 25 % off at every increment count (tests/test_rig_compliance.c
 * against CVODE).  The sinh-law Maxwell branches converged with one step
 * (a constraint residual of third order, below the law's own second-order
 * error) and converge the same way now. */
static int revise(void *ctx, int k, double t, int it, const pf_shost_input *x,
                  const double zf[6], const double zd[36], pf_shost_input *in1)
{
    (void)k;
    const rotbend *r = ctx;
    double c = r->s->cdrive, w = r->s->width, phi = at(r, r->phi, t), phi_x = x->k[0] * r->L;
    double M = zf[3] * w, K = zd[21] * w / r->L;   /* FORCE(4), DDNDDE(4,4) */
    double res = phi_x + c * M - phi, den = 1.0 + c * K;
    if (!(den > 0) || !isfinite(res))
        return -1;
    if (it > 0 && fabs(res) <= 1e-12 * (fabs(phi) + c * fabs(M)))
        return 0;
    in1->k[0] = (phi_x - res / den) / r->L;
    return 1;
}

static int output(void *ctx, int inc, double time, int np, const pf_shost_point *pts)
{
    (void)np;
    rb_out *o = ctx;
    const pf_rotbend_setup *s = o->r->s;
    if (inc % s->every != 0 && inc != o->r->n)
        return 0;
    double phi = at(o->r, o->r->phi, time), M = pts[0].M[0] * s->width;
    if (s->inertia)
        M += s->J * at(o->r, o->r->ddphi, time);
    if (s->friction && phi > s->phi_f)
        M += s->mf * (phi - s->phi_f) / s->phi_f * (at(o->r, o->r->dphi, time) >= 0 ? 1 : -1);
    if (s->drift)
        M += s->mdrift * time;
    double read = phi - (s->zero ? s->phi0 : 0.0);
    double row[5] = {time, read, pts[0].in.k[0], M, pts[0].M[0]};
    return pf_rig_table_add(o->t, row) ? 1 : 0;   /* > 0: out of memory, said by the caller */
}

int pf_rotbend_run(const pf_section_case *sec, const pf_entries *e, const pf_rotbend_setup *s,
                   pf_rig_table *out, char *err, size_t errlen)
{
    static const char *const cols[] = {"time", "rotation", "curvature", "moment", "SM1"};
    if (s->record && !(s->rec_n >= 3 && s->rec_t && s->rec_phi && s->rec_t[0] == 0.0)) {
        pf_errbuf(err, errlen, "rotation bending DRIVE=RECORD needs a record of at least 3 "
                  "rows from time 0");
        return -1;
    }
    /* with a zero offset, on to phi_max read */
    double phi_end = s->phi_max + (s->zero ? fmax(s->phi0, 0.0) : 0.0);
    double T = s->record ? s->rec_t[s->rec_n - 1] : phi_end / (s->rpm * 2.0 * M_PI / 60.0);
    rotbend r = {s, s->n, T, s->length + (s->pivot ? s->offset : 0.0), NULL, NULL, NULL};
    r.phi = calloc((size_t)(3 * (s->n + 1)), sizeof(double));
    if (!r.phi) {
        pf_errbuf(err, errlen, "rotation bending rig: out of memory for %d increments", s->n);
        return -1;
    }
    r.dphi = r.phi + s->n + 1, r.ddphi = r.dphi + s->n + 1;
    if (s->record)
        recorded(&r);
    else
        kinematics(&r);
    pf_shost_config c = pf_rig_section_config(sec, s->entry);
    c.npoints = 1, c.step_time = r.T, c.nincrements = s->n, c.input = input, c.input_ctx = &r;
    c.revise = s->compliance ? revise : NULL;
    pf_rig_table_init(out, 5, cols);
    rb_out o = {&r, out};
    int rc = pf_rig_section_run(&c, e, output, &o, err, errlen);
    if (rc > 0)
        pf_errbuf(err, errlen, "rotation bending rig: out of memory for its table");
    free(r.phi);
    if (rc)
        pf_rig_table_free(out);
    return rc ? -1 : 0;
}

static const pf_param_spec rig_params[] = {
    PF_P_TEXT_REQ("TYPE", "ROTATION BENDING"),
    PF_P_TEXT("ELSET", NULL, "the *SHELL GENERAL SECTION run (needed when there are several)"),
    PF_P_GT0("RPM", "1", "the commanded shaft speed (rpm)"),
    PF_P_GT0("LENGTH", "20", "the free bending length L_b (mm)"),
    PF_P_GT0("WIDTH", "25", "the specimen width (mm)"),
    PF_P_GT0("ROTATION", "0.5", "the final commanded rotation (rad)"),
    PF_P_REAL("TEMPERATURE", "0", "passed to the section as TEMP"),
    PF_P_INT("INC", 1, PF_MAX_INC, "500", "increments of the run"),
    PF_P_INT("FREQUENCY", 1, PF_MAX_INC, "1", "a row every n increments (and the last)"),
    PF_P_CHOICE("ENTRY", "UGENS", "the entry point", "UGENS", "VUGENS"),
    PF_P_FLAG("INERTIA", "drive inertia: the rotation follows the command through a servo (WN, "
              "ZETA) and the shaft moment includes J phi''"),
    PF_P_GT0("WN", NULL, "the servo's natural frequency (rad/s; needed with INERTIA unless "
             "DRIVE=RECORD)"),
    PF_P_GE0("ZETA", "0", "the servo's damping ratio"),
    PF_P_GE0("J", "0", "the drive's inertia (N mm s^2)"),
    PF_P_FLAG("FRICTION", "fixture friction at large rotation: MF (phi - PHIF) / PHIF once "
              "phi > PHIF"),
    PF_P_GE0("MF", "0", "the friction torque scale (N mm)"),
    PF_P_GT0("PHIF", NULL, "the rotation where friction starts (rad; needed with FRICTION)"),
    PF_P_FLAG("PIVOT", "a pivot offset: the bending length is LENGTH + OFFSET"),
    PF_P_REAL("OFFSET", "0", "the pivot offset (mm)"),
    PF_P_FLAG("ZERO", "a rotation zero offset: the rotation column reads phi - PHI0 (not with "
              "DRIVE=RECORD)"),
    PF_P_REAL("PHI0", "0", "the rotation reading's zero offset (rad)"),
    PF_P_FLAG("DRIFT", "a moment drift: the moment column reads M + MDRIFT t"),
    PF_P_REAL("MDRIFT", "0", "the moment reading's drift (N mm/s)"),
    PF_P_FLAG("COMPLIANCE", "a compliant drive: the specimen turns by the rotation read minus "
              "CDRIVE times its moment"),
    PF_P_GE0("CDRIVE", "0", "the drive's compliance 1 / k_drive (rad/(N mm))"),
    PF_P_CHOICE("DRIVE", "COMMAND", "RECORD: each curve's measured rotation drives the rig "
                "(plyform fit only; TIME= names its time column)", "COMMAND", "RECORD"),
    PF_P_TEXT("TIME", NULL, "DRIVE=RECORD: the data's time column"),
    {0},
};
static const pf_kw_spec rig_kws[] = {
    {.name = "RIG", .meaning = "the rheometer (Doerr et al. 2017, section 3.1; uniform "
     "curvature kappa = phi / L_b; docs/rotation-bending.md)", .required = 1,
     .params = PF_PARAMS(rig_params)},
    {0},
};
static const pf_kw_piece rig_piece = {
    "rotation-bending rig", "The shaft moment against the rotation of a specimen bent in a "
    "rheometer.", rig_kws};

const pf_schema pf_rig_rotation_bending_schema = {
    "rig", "TYPE=ROTATION BENDING", "rig-case",
    "rheometer rotation bending: shaft moment vs rotation",
    (const pf_kw_piece *const[]){&rig_piece, &pf_section_piece, &pf_fit_piece,
                                 &pf_check_piece, NULL}};

int pf_rotbend_case(const pf_inp_kw *kw, pf_rotbend_setup *s, char *err, size_t errlen)
{
    const pf_kw_piece *p = &rig_piece;
    const char *time;
    int entry = 0;
    memset(s, 0, sizeof *s);
    if (pf_kw_real(p, kw, "RPM", &s->rpm, err, errlen) ||
        pf_kw_real(p, kw, "LENGTH", &s->length, err, errlen) ||
        pf_kw_real(p, kw, "WIDTH", &s->width, err, errlen) ||
        pf_kw_real(p, kw, "ROTATION", &s->phi_max, err, errlen) ||
        pf_kw_real(p, kw, "TEMPERATURE", &s->temperature, err, errlen) ||
        pf_kw_int(p, kw, "INC", &s->n, err, errlen) ||
        pf_kw_int(p, kw, "FREQUENCY", &s->every, err, errlen) ||
        pf_kw_choice(p, kw, "ENTRY", &entry, err, errlen) ||
        pf_kw_flag(p, kw, "INERTIA", &s->inertia, err, errlen) ||
        pf_kw_real(p, kw, "WN", &s->wn, err, errlen) ||
        pf_kw_real(p, kw, "ZETA", &s->zeta, err, errlen) ||
        pf_kw_real(p, kw, "J", &s->J, err, errlen) ||
        pf_kw_flag(p, kw, "FRICTION", &s->friction, err, errlen) ||
        pf_kw_real(p, kw, "MF", &s->mf, err, errlen) ||
        pf_kw_real(p, kw, "PHIF", &s->phi_f, err, errlen) ||
        pf_kw_flag(p, kw, "PIVOT", &s->pivot, err, errlen) ||
        pf_kw_real(p, kw, "OFFSET", &s->offset, err, errlen) ||
        pf_kw_flag(p, kw, "ZERO", &s->zero, err, errlen) ||
        pf_kw_real(p, kw, "PHI0", &s->phi0, err, errlen) ||
        pf_kw_flag(p, kw, "DRIFT", &s->drift, err, errlen) ||
        pf_kw_real(p, kw, "MDRIFT", &s->mdrift, err, errlen) ||
        pf_kw_flag(p, kw, "COMPLIANCE", &s->compliance, err, errlen) ||
        pf_kw_real(p, kw, "CDRIVE", &s->cdrive, err, errlen) ||
        pf_kw_choice(p, kw, "DRIVE", &s->record, err, errlen) ||
        pf_kw_string(p, kw, "TIME", &time, err, errlen))
        return -1;
    s->entry = entry ? PF_SENTRY_VUGENS : PF_SENTRY_UGENS;
    if (s->record && !time)
        return pf_kw_fail(kw, -1, err, errlen, "rotation bending DRIVE=RECORD needs TIME= the "
                          "data's time column");
    if (s->record && s->zero)
        return pf_kw_fail(kw, -1, err, errlen, "rotation bending ZERO shifts the commanded "
                          "rotation's reading; with DRIVE=RECORD the record is the reading");
    if (s->compliance && s->entry != PF_SENTRY_UGENS)
        return pf_kw_fail(kw, -1, err, errlen, "rotation bending COMPLIANCE solves each "
                          "increment from the section's answer to a zero increment, which "
                          "ugens_ gives: ENTRY=UGENS");
    if ((s->inertia && !s->record && !(s->wn > 0)) || (s->friction && !(s->phi_f > 0)) ||
        (s->pivot && !(s->length + s->offset > 0)))
        return pf_kw_fail(kw, -1, err, errlen, "rotation bending needs WN > 0 with INERTIA "
                          "(unless DRIVE=RECORD), PHIF > 0 with FRICTION and LENGTH + OFFSET > "
                          "0 with PIVOT");
    return 0;
}

static int rotbend_rig(const pf_inp *inp, const pf_inp_kw *kw, const pf_rig_opts *opts,
                       char *err, size_t errlen)
{
    pf_rotbend_setup s;
    pf_section_case sec = {0};
    if (pf_schema_check(inp, &pf_rig_rotation_bending_schema, err, errlen) ||
        pf_rotbend_case(kw, &s, err, errlen))
        return -1;
    if (s.record) {
        pf_errbuf(err, errlen, "%s:%d: DRIVE=RECORD follows a data curve's measured rotation: "
                  "it is for `plyform fit` (the curves of *FIT, DATA=), not `plyform rig`",
                  pf_inp_file(kw), pf_inp_line(kw));
        return -1;
    }
    if (pf_section_read(inp, pf_inp_param(kw, "ELSET"), &sec, err, errlen)) {
        pf_section_case_free(&sec);
        return -1;
    }
    pf_rig_table t = {0};
    int rc = pf_rotbend_run(&sec, opts->entries, &s, &t, err, errlen);
    if (rc == 0) {
        char note[512];
        snprintf(note, sizeof note, "plyform rig rotation-bending: section %s through %s, "
                 "%g rpm, bending length %g mm, width %g mm (Doerr et al. 2017, section 3.1; "
                 "uniform curvature kappa = phi / L_b)%s%s%s%s%s%s", sec.elset,
                 pf_sentry_name(s.entry), s.rpm, s.length, s.width,
                 s.inertia ? "; drive inertia" : "", s.friction ? "; fixture friction" : "",
                 s.pivot ? "; pivot offset" : "", s.zero ? "; rotation zero offset" : "",
                 s.drift ? "; moment drift" : "", s.compliance ? "; drive compliance" : "");
        rc = pf_rig_write(opts, &t, note, &(pf_rig_axes){"rotation", "moment",
                          "rotation (rad)", "moment (N mm)"}, err, errlen);
        pf_rig_table_free(&t);
    }
    pf_section_case_free(&sec);
    return rc;
}

const pf_rig pf_rig_rotation_bending = {
    "ROTATION BENDING", "rheometer rotation bending: shaft moment vs rotation", rotbend_rig,
    &pf_rig_rotation_bending_schema,
};
