#include "membrane_rigs.h"
#include "trellis.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEG (M_PI / 180.0)

/* Zone A's angle history: the kinematic one, or tabulated at the
 * increments (uniform in time) once slip has moved it off the kinematics. */
typedef struct {
    const pf_bias_setup *s;
    const double *g;        /* n + 1 angles, or NULL */
    double T;
} bias_angle;

static double bias_gamma(const void *ctx, double t)
{
    const bias_angle *a = ctx;
    if (!a->g)
        return pf_bias_kinematic_gamma(a->s, a->s->speed * t);
    double u = t / a->T * a->s->n;
    int i = u < 0 ? 0 : u >= a->s->n ? a->s->n - 1 : (int)u;
    return a->g[i] + (a->g[i + 1] - a->g[i]) * (u - i);
}

/* Cao Eq. 18 applied to a rig's own force at the kinematic angle g: the
 * labs' reduction.  The zone-B term needs Fsh at g/2, found in the rows
 * already written (gamma_kin_deg, Fsh_eq18). */
static double eq18(const pf_rig_table *t, const pf_bias_setup *s, double F, double g)
{
    double W = s->width, H = s->length, h = 0.5 * g, fh = 0.0;
    for (int r = 1; r < t->nrows; r++) {
        const double *a = t->v + (size_t)(r - 1) * t->ncols, *b = t->v + (size_t)r * t->ncols;
        double ga = a[PF_BIAS_GAMMA_KIN] * DEG, gb = b[PF_BIAS_GAMMA_KIN] * DEG;
        if (h >= ga && h <= gb && gb > ga) {
            double fa = a[PF_BIAS_FSH_EQ18], fb = b[PF_BIAS_FSH_EQ18];
            fh = fa + (fb - fa) * (h - ga) / (gb - ga);
            break;
        }
    }
    return ((H / W - 1.0) * F * (cos(h) - sin(h)) - W * fh * cos(h)) / ((2 * H - 3 * W) * cos(g));
}

/* Per increment of one run along the angle history: n + 1 rows of the
 * crosshead displacement, zone A's angle, the rig force and Fsh. */
typedef struct {
    double *d, *g, *F, *fsh;
} bias_rows;

static int bias_forces(const pf_material *m, const pf_rig_opts *opts, const bias_angle *a,
                       bias_rows *r, double *time, char *err, size_t errlen)
{
    const pf_bias_setup *s = a->s;
    double W = s->width, D = s->length - s->width;
    double AA = W * (s->length - 1.5 * W), AB = W * W;
    pf_trellis tr[2] = {{bias_gamma, a, 1.0}, {bias_gamma, a, 0.5}};
    pf_path paths[2];
    pf_trellis_path(&paths[0], &tr[0], a->T);
    pf_trellis_path(&paths[1], &tr[1], a->T);
    pf_xhist h;
    if (pf_rig_host(m, opts, paths, 2, a->T, s->n, s->temp, &h, err, errlen))
        return -1;
    for (int o = 0; o <= s->n; o++) {
        double g = bias_gamma(a, h.time[o]);
        double cA = pf_trellis_torque(pf_xhist_at(&h, o, 0), g, s->h0);
        double cB = pf_trellis_torque(pf_xhist_at(&h, o, 1), 0.5 * g, s->h0);
        /* d_kin'/gamma' = D (cos(g/2) - sin(g/2)) / 2; the slip carries F. */
        time[o] = h.time[o], r->d[o] = s->speed * h.time[o], r->g[o] = g;
        r->F[o] = (cA * AA + 0.5 * cB * AB) / (0.5 * D * (cos(0.5 * g) - sin(0.5 * g)));
        r->fsh[o] = cA / cos(g);
    }
    pf_xhist_free(&h);
    return 0;
}

#define SLIP_RUNS 50
#define SLIP_TOL 1e-12     /* rad */
/* A friction element whose stick ends in one increment or the next can keep
 * a cycle of about 1e-8 rad alive; far below the increments' own error. */
#define SLIP_FLOOR 1e-7

/* The runs until the slip and the force agree (one without slip). */
static int bias_converge(const pf_material *m, const pf_rig_opts *opts, const pf_bias_setup *s,
                         bias_rows *r, double *time, double *work, char *err, size_t errlen)
{
    size_t n1 = (size_t)s->n + 1;
    double *gpath = work, *gnew = work + n1, *fmax = work + 2 * n1;
    bias_angle a = {s, NULL, s->d_max / s->speed};
    for (int run = 1;; run++) {
        if (bias_forces(m, opts, &a, r, time, err, errlen))
            return -1;
        if (s->eslip == 0.0)
            return 0;
        double change = pf_bias_slip_update(s, r->d, r->g, r->F, fmax, (int)n1, gnew);
        if (change <= SLIP_TOL || (run == SLIP_RUNS && change <= SLIP_FLOOR))
            return 0;
        if (run == SLIP_RUNS) {
            snprintf(err, errlen, "bias extension with slip (ESLIP %g, FSLIP %g, DFSLIP %g): "
                     "material %s's angle history still moved by %.3g rad after %d runs "
                     "(the slip is found by re-running the material, which converges for "
                     "rate-independent laws only)", s->eslip, s->fslip, s->dfslip, m->name,
                     change, run);
            return -1;
        }
        memcpy(gpath, gnew, n1 * sizeof *gnew);
        a.g = gpath;
    }
}

int pf_bias_run(const pf_material *m, const pf_rig_opts *opts, const pf_bias_setup *s,
                pf_rig_table *out, char *err, size_t errlen)
{
    static const char *const cols[PF_BIAS_NCOLS] = {"time", "displacement", "force",
                                                    "gamma_deg", "Fsh", "Fsh_eq18", "slip",
                                                    "gamma_kin_deg"};
    size_t n1 = (size_t)s->n + 1;
    double *buf = malloc(8 * n1 * sizeof *buf);
    if (!buf) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    bias_rows r = {buf, buf + n1, buf + 2 * n1, buf + 3 * n1};
    double *time = buf + 4 * n1;
    if (bias_converge(m, opts, s, &r, time, buf + 5 * n1, err, errlen)) {
        free(buf);
        return -1;
    }
    pf_rig_table_init(out, PF_BIAS_NCOLS, cols);
    int rc = 0;
    double Fmax = 0.0;
    for (int o = 0; o <= s->n && rc == 0; o++) {
        Fmax = fmax(Fmax, r.F[o]);
        if (o % s->every != 0 && o != s->n)
            continue;
        double gk = pf_bias_kinematic_gamma(s, r.d[o]);
        double row[PF_BIAS_NCOLS] = {
            time[o], r.d[o], r.F[o], r.g[o] / DEG, r.fsh[o], 0.0,
            (s->length - s->width) * pf_bias_slip_strain(s, Fmax / s->width), gk / DEG};
        row[PF_BIAS_FSH_EQ18] = o == 0 ? 0.0 : eq18(out, s, r.F[o], gk);
        rc = pf_rig_table_add(out, row);
    }
    free(buf);
    if (rc)
        snprintf(err, errlen, "out of memory");
    return rc;
}

int pf_bias_valid(const pf_bias_setup *s)
{
    double D = s->length - s->width;
    return s->width > 0 && s->length >= 2 * s->width && s->speed > 0 && s->h0 > 0 &&
           s->d_max > 0 && s->d_max < (sqrt(2.0) - 1.0) * D && s->n >= 1 && s->every >= 1 &&
           s->eslip >= 0 && s->eslip < 1 && s->fslip >= 0 && (s->eslip == 0 || s->dfslip > 0);
}

int pf_bias_case(const pf_inp_kw *kw, pf_bias_setup *s, char *err, size_t errlen)
{
    static const char *const allowed[] = {"TYPE", "MATERIAL", "WIDTH", "LENGTH", "SPEED",
                                          "THICKNESS", "DISPLACEMENT", "INC", "FREQUENCY",
                                          "ESLIP", "FSLIP", "DFSLIP", "TEMPERATURE", NULL};
    double speed_min;
    memset(s, 0, sizeof *s);
    if (pf_inp_check_params(kw, allowed, err, errlen) ||
        pf_inp_param_double(kw, "WIDTH", 0.0, &s->width, err, errlen) ||
        pf_inp_param_double(kw, "LENGTH", 0.0, &s->length, err, errlen) ||
        pf_inp_param_double(kw, "SPEED", 10.0, &speed_min, err, errlen) ||
        pf_inp_param_double(kw, "THICKNESS", 0.0, &s->h0, err, errlen) ||
        pf_inp_param_double(kw, "DISPLACEMENT", 0.0, &s->d_max, err, errlen) ||
        pf_inp_param_int(kw, "INC", 1000, &s->n, err, errlen) ||
        pf_inp_param_int(kw, "FREQUENCY", 10, &s->every, err, errlen) ||
        pf_inp_param_double(kw, "ESLIP", 0.0, &s->eslip, err, errlen) ||
        pf_inp_param_double(kw, "FSLIP", 0.0, &s->fslip, err, errlen) ||
        pf_inp_param_double(kw, "DFSLIP", 0.0, &s->dfslip, err, errlen) ||
        pf_inp_param_double(kw, "TEMPERATURE", 0.0, &s->temp, err, errlen))
        return -1;
    s->speed = speed_min / 60.0;
    double D = s->length - s->width;
    /* The ideal kinematics lock at gamma = 90 deg: d = (sqrt(2) - 1) D. */
    if (s->d_max == 0.0)
        s->d_max = 0.3 * D;
    if (!pf_bias_valid(s)) {
        snprintf(err, errlen, "%s:%d: bias extension needs WIDTH > 0, LENGTH >= 2 WIDTH, "
                 "SPEED > 0 (mm/min), THICKNESS > 0, 0 < DISPLACEMENT < (sqrt 2 - 1) "
                 "(LENGTH - WIDTH), INC >= 1; slip 0 <= ESLIP < 1, FSLIP >= 0 (N/mm), "
                 "DFSLIP > 0 (N/mm) with ESLIP > 0", pf_inp_file(kw), pf_inp_line(kw));
        return -1;
    }
    return 0;
}

static int bias_rig(const pf_inp *inp, const pf_inp_kw *kw, const pf_rig_opts *opts,
                    char *err, size_t errlen)
{
    pf_bias_setup s;
    pf_material m;
    if (pf_bias_case(kw, &s, err, errlen) || pf_rig_material(inp, kw, &m, err, errlen))
        return -1;
    pf_rig_table t;
    int rc = pf_bias_run(&m, opts, &s, &t, err, errlen);
    if (rc == 0) {
        char note[512];
        snprintf(note, sizeof note, "plyform rig bias-extension: material %s, %g x %g mm, "
                 "%g mm/min, h0 %g mm (Cao et al. 2008 Eqs. 12-18, three-zone kinematics); "
                 "intra-ply slip ESLIP %g, FSLIP %g N/mm, DFSLIP %g N/mm",
                 m.name, s.width, s.length, s.speed * 60.0, s.h0, s.eslip, s.fslip, s.dfslip);
        rc = pf_rig_table_write(&t, opts->out, note, err, errlen);
        /* Force-displacement data (two columns) or Fsh-angle data (series). */
        int fd = opts->data && strstr(opts->data, "force_displacement") != NULL;
        if (rc == 0)
            rc = pf_rig_plot(opts, fd ? "displacement" : "gamma_deg", fd ? "force" : "Fsh",
                             fd ? "displacement (mm)" : "shear angle (deg)",
                             fd ? "force (N)" : "Fsh (N/mm)", err, errlen);
    }
    pf_rig_table_free(&t);
    pf_material_free(&m);
    return rc;
}

const pf_rig pf_rig_bias_extension = {
    "BIAS EXTENSION", "Cao 2008 bias extension: force vs displacement, Fsh vs shear angle",
    bias_rig,
};
