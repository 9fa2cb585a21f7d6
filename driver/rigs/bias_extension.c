#include "membrane_rigs.h"
#include "trellis.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define DEG (M_PI / 180.0)

static double bias_gamma(const void *ctx, double t)
{
    const pf_bias_setup *s = ctx;
    double D = s->length - s->width, d = s->speed * t;
    return 0.5 * M_PI - 2.0 * acos((D + d) / (sqrt(2.0) * D));
}

/* Cao Eq. 18 applied to a rig's own force: the labs' reduction.  The zone-B
 * term needs Fsh at gamma/2, found in the rows already written. */
static double eq18(const pf_rig_table *t, const pf_bias_setup *s, double F, double g)
{
    double W = s->width, H = s->length, h = 0.5 * g, fh = 0.0;
    for (int r = 1; r < t->nrows; r++) {
        const double *a = t->v + (size_t)(r - 1) * t->ncols, *b = t->v + (size_t)r * t->ncols;
        double ga = a[3] * DEG, gb = b[3] * DEG;
        if (h >= ga && h <= gb && gb > ga) {
            fh = a[5] + (b[5] - a[5]) * (h - ga) / (gb - ga);
            break;
        }
    }
    return ((H / W - 1.0) * F * (cos(h) - sin(h)) - W * fh * cos(h)) / ((2 * H - 3 * W) * cos(g));
}

int pf_bias_run(const pf_material *m, const pf_rig_opts *opts, const pf_bias_setup *s,
                pf_rig_table *out, char *err, size_t errlen)
{
    static const char *const cols[] = {"time", "displacement", "force", "gamma_deg", "Fsh",
                                       "Fsh_eq18"};
    double W = s->width, D = s->length - s->width, T = s->d_max / s->speed;
    double AA = W * (s->length - 1.5 * W), AB = W * W;
    pf_trellis tr[2] = {{bias_gamma, s, 1.0}, {bias_gamma, s, 0.5}};
    pf_path paths[2];
    pf_trellis_path(&paths[0], &tr[0], T);
    pf_trellis_path(&paths[1], &tr[1], T);
    pf_xhist h;
    if (pf_rig_host(m, opts, paths, 2, T, s->n, &h, err, errlen))
        return -1;
    pf_rig_table_init(out, 6, cols);
    int rc = 0;
    for (int o = 0; o < h.nout && rc == 0; o++) {
        if (o % s->every != 0 && o != h.nout - 1)
            continue;
        double t = h.time[o], g = bias_gamma(s, t);
        double cA = pf_trellis_torque(pf_xhist_at(&h, o, 0), g, s->h0);
        double cB = pf_trellis_torque(pf_xhist_at(&h, o, 1), 0.5 * g, s->h0);
        /* d'/gamma' = D (cos(g/2) - sin(g/2)) / 2 */
        double F = (cA * AA + 0.5 * cB * AB) / (0.5 * D * (cos(0.5 * g) - sin(0.5 * g)));
        double row[6] = {t, s->speed * t, F, g / DEG, cA / cos(g), 0.0};
        row[5] = o == 0 ? 0.0 : eq18(out, s, F, g);
        rc = pf_rig_table_add(out, row);
    }
    pf_xhist_free(&h);
    if (rc)
        snprintf(err, errlen, "out of memory");
    return rc;
}

int pf_bias_valid(const pf_bias_setup *s)
{
    double D = s->length - s->width;
    return s->width > 0 && s->length >= 2 * s->width && s->speed > 0 && s->h0 > 0 &&
           s->d_max > 0 && s->d_max < (sqrt(2.0) - 1.0) * D && s->n >= 1 && s->every >= 1;
}

int pf_bias_case(const pf_inp_kw *kw, pf_bias_setup *s, char *err, size_t errlen)
{
    static const char *const allowed[] = {"TYPE", "MATERIAL", "WIDTH", "LENGTH", "SPEED",
                                          "THICKNESS", "DISPLACEMENT", "INC", "FREQUENCY",
                                          NULL};
    double speed_min;
    memset(s, 0, sizeof *s);
    if (pf_inp_check_params(kw, allowed, err, errlen) ||
        pf_inp_param_double(kw, "WIDTH", 0.0, &s->width, err, errlen) ||
        pf_inp_param_double(kw, "LENGTH", 0.0, &s->length, err, errlen) ||
        pf_inp_param_double(kw, "SPEED", 10.0, &speed_min, err, errlen) ||
        pf_inp_param_double(kw, "THICKNESS", 0.0, &s->h0, err, errlen) ||
        pf_inp_param_double(kw, "DISPLACEMENT", 0.0, &s->d_max, err, errlen) ||
        pf_inp_param_int(kw, "INC", 1000, &s->n, err, errlen) ||
        pf_inp_param_int(kw, "FREQUENCY", 10, &s->every, err, errlen))
        return -1;
    s->speed = speed_min / 60.0;
    double D = s->length - s->width;
    /* The ideal kinematics lock at gamma = 90 deg: d = (sqrt(2) - 1) D. */
    if (s->d_max == 0.0)
        s->d_max = 0.3 * D;
    if (!pf_bias_valid(s)) {
        snprintf(err, errlen, "%s:%d: bias extension needs WIDTH > 0, LENGTH >= 2 WIDTH, "
                 "SPEED > 0 (mm/min), THICKNESS > 0, 0 < DISPLACEMENT < (sqrt 2 - 1) "
                 "(LENGTH - WIDTH), INC >= 1", pf_inp_file(kw), pf_inp_line(kw));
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
                 "%g mm/min, h0 %g mm (Cao et al. 2008 Eqs. 12-18, three-zone kinematics)",
                 m.name, s.width, s.length, s.speed * 60.0, s.h0);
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
