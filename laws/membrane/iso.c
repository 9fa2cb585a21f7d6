#include "laws/membrane/iso.h"

#include <assert.h>
#include <stddef.h>

static const pf_prop_spec iso_props[] = {
    {"E", "MPa", 0.0, PF_PROP_INF, 1, 0, "Young's modulus"},
    {"nu", "-", -1.0, 0.5, 1, 1, "Poisson's ratio"},
};

void pf_iso_update(double E, double nu, int plane_stress, double de[6],
                   const double s_old[6], double s_new[6])
{
    double G = E / (2.0 * (1.0 + nu));
    double lam = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    if (plane_stress)  /* ds33 = 0: lam (de11 + de22 + de33) + 2G de33 = 0 */
        de[2] = -lam * (de[0] + de[1]) / (lam + 2.0 * G);
    double tr = de[0] + de[1] + de[2];
    for (int i = 0; i < 3; i++)
        s_new[i] = s_old[i] + lam * tr + 2.0 * G * de[i];
    for (int i = 3; i < 6; i++)
        s_new[i] = s_old[i] + 2.0 * G * de[i];
    if (plane_stress)
        s_new[2] = 0.0;
}

static pf_status iso_update(const double *props, pf_xpoint *p)
{
    assert(pf_xpoint_ok(&pf_iso_law, props, p));
    pf_iso_update(props[0], props[1], p->plane_stress, p->de, p->s_old, p->s_new);
    p->e_inelas_inc = 0.0;
    return pf_status_ok();
}

/* pf_iso_update's moduli, formed as there: lam, 2 G, lam + 2 G, -lam. */
static void iso_prepare_chunk(const double *props, int nprops, pf_xprep *w)
{
    (void)nprops;
    double E = props[0], nu = props[1];
    double G = E / (2.0 * (1.0 + nu));
    double lam = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    w->v[0] = lam, w->v[1] = 2.0 * G, w->v[2] = lam + 2.0 * G, w->v[3] = -lam;
    w->chunk = 1;
}

/* pf_iso_update in plane stress on a chunk (the same operations). */
static void iso_chunk(const pf_xprep *pr, double dt, pf_xchunk *c)
{
    (void)dt;
    const double lam = pr->v[0], G2 = pr->v[1], lg = pr->v[2], nlam = pr->v[3];
    for (int i = 0; i < PF_XCHUNK; i++) {
        double d0 = c->de[0][i], d1 = c->de[1][i];
        double d2 = nlam * (d0 + d1) / lg, tr = d0 + d1 + d2;
        c->de[2][i] = d2;
        c->s_new[0][i] = c->s_old[0][i] + lam * tr + G2 * d0;
        c->s_new[1][i] = c->s_old[1][i] + lam * tr + G2 * d1;
        c->s_new[2][i] = 0.0;
        c->s_new[3][i] = c->s_old[3][i] + G2 * c->de[3][i];
        c->e_inelas[i] = 0.0;
    }
}

const pf_xlaw pf_iso_law = {
    .prefix = "PF_ISO", .props = iso_props, .nprops = 2, .update = iso_update,
    .prepare_chunk = iso_prepare_chunk, .update_chunk = iso_chunk,
};
