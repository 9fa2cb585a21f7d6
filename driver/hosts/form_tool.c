#include "driver/hosts/form_tool.h"

#include <math.h>
#include <stdio.h>

static const char *const kind_names[] = {"PLANE", "SPHERE", "DIE", "CYLINDER"};

const char *pf_form_tool_kind_name(pf_form_tool_kind k)
{
    return (unsigned)k < 4 ? kind_names[k] : "?";
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static int needs_axis(const pf_form_tool *t)
{
    return t->kind != PF_FORM_TOOL_SPHERE || t->shank;
}

int pf_form_tool_check(const pf_form_tool *t, char *err, size_t errlen)
{
    const char *kind = pf_form_tool_kind_name(t->kind);
    double v[] = {t->ref[0],  t->ref[1],  t->ref[2],  t->offset[0], t->offset[1],
                  t->offset[2], t->axis[0], t->axis[1], t->axis[2],   t->radius, t->fillet};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!isfinite(v[i])) {
            snprintf(err, errlen, "tool %s (%s): non-finite geometry", t->name, kind);
            return -1;
        }
    if ((unsigned)t->kind > PF_FORM_TOOL_CYLINDER)
        snprintf(err, errlen, "tool %s: unknown kind %d", t->name, (int)t->kind);
    else if (t->kind != PF_FORM_TOOL_PLANE && !(t->radius > 0.0))
        snprintf(err, errlen, "tool %s (%s): radius %g must be > 0", t->name, kind, t->radius);
    else if (t->kind == PF_FORM_TOOL_DIE && !(t->fillet >= 0.0))
        snprintf(err, errlen, "tool %s (DIE): fillet radius %g must be >= 0", t->name, t->fillet);
    else if (needs_axis(t) && fabs(sqrt(dot3(t->axis, t->axis)) - 1.0) > 1e-9)
        snprintf(err, errlen, "tool %s (%s): axis (%g, %g, %g) is not a unit vector", t->name,
                 kind, t->axis[0], t->axis[1], t->axis[2]);
    else
        return 0;
    return -1;
}

/* Also the choice of n where the closest point is a whole circle. */
void pf_form_tool_perpendicular(const double a[3], double e[3])
{
    int i = fabs(a[0]) <= fabs(a[1]) && fabs(a[0]) <= fabs(a[2]) ? 0 : fabs(a[1]) <= fabs(a[2]) ? 1 : 2;
    double c[3] = {0, 0, 0};
    c[i] = 1.0;
    double s = dot3(c, a), m = 0.0;
    for (int r = 0; r < 3; r++) {
        e[r] = c[r] - s * a[r];
        m += e[r] * e[r];
    }
    m = sqrt(m);
    for (int r = 0; r < 3; r++)
        e[r] /= m;
}

/* Distance of p to the segment of the axis line {s a : lo <= s <= hi}
 * (p relative to ref), n = the unit direction from the closest point. */
static double axis_distance(const double p[3], const double a[3], double lo, double hi, double n[3])
{
    double s = dot3(p, a);
    s = s < lo ? lo : s > hi ? hi : s;
    double q[3] = {p[0] - s * a[0], p[1] - s * a[1], p[2] - s * a[2]};
    double d = sqrt(dot3(q, q));
    if (d > 0.0)
        for (int r = 0; r < 3; r++)
            n[r] = q[r] / d;
    else if (s > lo || lo == hi)
        pf_form_tool_perpendicular(a, n);
    else
        for (int r = 0; r < 3; r++)
            n[r] = -a[r];
    return d;
}

/* The die in its meridian plane: rho from the axis, zeta along it.  The solid
 * is the quadrant {rho >= radius + fillet, zeta <= -fillet} dilated by the
 * fillet, so its signed distance is the quadrant's minus the fillet.
 * Over the flat face (rho clearly beyond radius + fillet, above the
 * quadrant's corner: where a blank holder or the die's face holds the
 * flange, most of the calls) that is w - fillet, w = zeta + fillet, with the
 * normal the axis: the general formula's values to the bit without its
 * square roots and divisions.  There u >= 0 and w > 0, so sd = sqrt(0 + w^2)
 * = w exactly (the square root of a rounded square is the number again in
 * binary floating point, short of underflow and overflow: hence the bounds
 * on w), nz = w / sd = 1 and nr = -0 / sd = -0, and n = -0 e + a, whose
 * zeros carry the sign of -q (e = q / |q|, |q| > 0). */
/* die_gap's flat face: 1 and *gap, n there, or 0 where p is not clearly
 * over it (cc = (radius + fillet)^2 (1 + 1e-9), the bound on the distance
 * from the axis). */
static inline __attribute__((always_inline)) int die_flat(const double a[3], double f,
                                                         double cc, const double p[3],
                                                         double n[3], double *gap)
{
    double zeta = dot3(p, a);
    double w0 = zeta + f, q[3] = {p[0] - zeta * a[0], p[1] - zeta * a[1], p[2] - zeta * a[2]};
    if (!(w0 > 1e-100 && w0 < 1e100 && dot3(q, q) > cc))
        return 0;
    for (int r = 0; r < 3; r++)
        n[r] = -0.0 * q[r] + a[r];
    *gap = w0 - f;
    return 1;
}

static double die_gap(const pf_form_tool *t, const double p[3], double n[3])
{
    const double *a = t->axis, f = t->fillet, c = t->radius + f;
    double zeta = dot3(p, a), e[3], gap;
    if (die_flat(a, f, c * c * (1.0 + 1e-9), p, n, &gap))
        return gap;
    double rho = axis_distance(p, a, zeta, zeta, e);
    double u = rho - (t->radius + f), w = zeta + f; /* Q = {u >= 0, w <= 0} */
    double du = u < 0.0 ? -u : 0.0, dw = w > 0.0 ? w : 0.0, sd, nr, nz;
    if (du > 0.0 || dw > 0.0) {
        sd = sqrt(du * du + dw * dw);
        nr = -du / sd, nz = dw / sd;
    } else if (w >= -u) {
        sd = w, nr = 0.0, nz = 1.0;     /* nearer the top face */
    } else {
        sd = -u, nr = -1.0, nz = 0.0;   /* nearer the bore's wall */
    }
    for (int r = 0; r < 3; r++)
        n[r] = nr * e[r] + nz * a[r];
    return sd - f;
}

double pf_form_tool_gap(const pf_form_tool *t, const double x[3], double n[3])
{
    static const double z[3] = {0.0, 0.0, 1.0};
    double p[3];
    for (int r = 0; r < 3; r++)
        p[r] = x[r] - t->ref[r] - t->offset[r];
    switch (t->kind) {
    case PF_FORM_TOOL_PLANE:
        for (int r = 0; r < 3; r++)
            n[r] = t->axis[r];
        return dot3(p, t->axis);
    case PF_FORM_TOOL_SPHERE:
        if (t->shank)
            return axis_distance(p, t->axis, 0.0, INFINITY, n) - t->radius;
        return axis_distance(p, z, 0.0, 0.0, n) - t->radius;
    case PF_FORM_TOOL_CYLINDER:
        return axis_distance(p, t->axis, -INFINITY, INFINITY, n) - t->radius;
    case PF_FORM_TOOL_DIE:
        return die_gap(t, p, n);
    }
    n[0] = n[1] = 0.0, n[2] = 1.0;
    return INFINITY;
}

void pf_form_tool_gaps(const pf_form_tool *t, const double *x, int m, const int *k, double *d,
                       double *n)
{
    if (t->kind != PF_FORM_TOOL_DIE) {
        for (int i = 0; i < m; i++)
            d[i] = pf_form_tool_gap(t, x + 3 * k[i], n + 3 * i);
        return;
    }
    /* the die's constants in locals, across the points' stores */
    const double a[3] = {t->axis[0], t->axis[1], t->axis[2]}, f = t->fillet;
    const double c = t->radius + f, cc = c * c * (1.0 + 1e-9);
    const double r0 = t->ref[0], r1 = t->ref[1], r2 = t->ref[2];
    const double o0 = t->offset[0], o1 = t->offset[1], o2 = t->offset[2];
    for (int i = 0; i < m; i++) {
        const double *xi = x + 3 * k[i];
        double p[3] = {xi[0] - r0 - o0, xi[1] - r1 - o1, xi[2] - r2 - o2};   /* as gap's */
        if (!die_flat(a, f, cc, p, n + 3 * i, d + i))
            d[i] = die_gap(t, p, n + 3 * i);
    }
}
