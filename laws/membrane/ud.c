#include "laws/membrane/ud.h"

#include "laws/membrane/xchunk.h"

#include "core/frames.h"
#include "core/tensor.h"

#include <assert.h>
#include <math.h>

#define DEG (3.14159265358979323846 / 180.0)

static const pf_prop_spec ud_props[PF_UD_NPROPS] = {
    {"Ef", "MPa", 0.0, PF_PROP_INF, 1, 0, "fibre penalty modulus (inextensibility reaction T)"},
    {"G", "MPa", 0.0, PF_PROP_INF, 0, 0, "matrix spring shear modulus"},
    {"eta0", "MPa s", 0.0, PF_PROP_INF, 0, 0, "zero-rate viscosity (Eq. 30)"},
    {"etainf", "MPa s", 0.0, PF_PROP_INF, 0, 0, "infinite-rate viscosity (Eq. 30)"},
    {"m", "s^(1-n)", 0.0, PF_PROP_INF, 0, 0, "cross-model time constant (Eq. 30)"},
    {"n", "-", 0.0, 1.0, 0, 0, "cross-model rate index (Eq. 30), 1: Newtonian"},
    {"theta", "deg", -180.0, 180.0, 0, 0, "initial fibre direction from material axis 1"},
};

static const pf_sdv_spec ud_sdvs[PF_UD_NSTATEV] = {
    {"T", "MPa", "fibre reaction stress"},
    {"TAUE_FF", "MPa", "matrix spring stress, fibre-fibre"},
    {"TAUE_TT", "MPa", "matrix spring stress, transverse"},
    {"TAUE_FT", "MPa", "matrix spring stress, in-plane shear"},
    {"TAUE_33", "MPa", "matrix spring stress, thickness"},
    {"ETA", "MPa s", "viscosity of the last increment"},
    {"GDOT", "1/s", "equivalent shear rate sqrt(2 D:D) of the last increment"},
    {"LAMBDA", "-", "fibre stretch"},
};

double pf_ud_viscosity(const double *props, double gd)
{
    double e0 = props[PF_UD_ETA0], ei = props[PF_UD_ETAINF];
    double n = props[PF_UD_N], m = props[PF_UD_M];
    /* gd^(1-n) with gd = 0: 0 for n < 1, 1 for n = 1 (pow(0, 0) = 1). */
    return (e0 - ei) / (1.0 + m * pow(gd, 1.0 - n)) + ei;
}

static pf_status ud_update(const double *props, pf_xpoint *p)
{
    assert(pf_xpoint_ok(&pf_ud_law, props, p));
    if (!p->plane_stress)
        return pf_status_make(PF_ERR_LAYOUT, 0, 0.0,
                              "membrane law: needs plane stress (ndir=3, nshr=1)");
    if (p->nstatev < PF_UD_NSTATEV)
        return pf_status_make(PF_ERR_NSTATEV, PF_UD_NSTATEV, p->nstatev,
                              "too few state variables");
    double th = props[PF_UD_THETA] * DEG;
    double a[3] = {cos(th), sin(th), 0.0}, b[3] = {-sin(th), cos(th), 0.0};
    double Um[9];
    pf_mat3_axpby(0.5, p->U_old, 0.5, p->U_new, Um);
    pf_frame mid, end, fib;
    pf_status st = pf_frame_ortho(Um, a, b, &mid);
    if (st.code == PF_OK)
        st = pf_frame_ortho(p->U_new, a, b, &end);
    if (st.code != PF_OK)
        return st;
    /* Frame strain increments; the thickness one from incompressibility. */
    double D[9] = {p->de[0], p->de[3], 0, p->de[3], p->de[1], 0, 0, 0, 0}, e[3];
    pf_frame_strain(&mid, D, e);
    double e33 = -(e[0] + e[1]);
    double gd = 0.0, eta = 0.0;
    /* dt -> 0 makes the dashpot rigid: no elastic answer is right there. */
    if (!p->packaging && !(p->dt > 0.0) && (props[PF_UD_ETA0] > 0.0 || props[PF_UD_ETAINF] > 0.0))
        return pf_status_make(PF_ERR_NONFINITE, 0, p->dt,
                              "viscous matrix (eta0 or etainf > 0): needs a time increment "
                              "dt > 0 outside the packaging call");
    if (p->dt > 0.0 && !p->packaging) {
        gd = sqrt(2.0 * (e[0] * e[0] + e[1] * e[1] + 2.0 * e[2] * e[2] + e33 * e33)) / p->dt;
        eta = pf_ud_viscosity(props, gd);
    }
    const double *so = p->state_old;
    double *sn = p->state_new, G2 = 2.0 * props[PF_UD_G];
    sn[PF_UD_T] = so[PF_UD_T] + props[PF_UD_EF] * e[0];
    sn[PF_UD_TFF] = so[PF_UD_TFF] + G2 * e[0];
    sn[PF_UD_TTT] = so[PF_UD_TTT] + G2 * e[1];
    sn[PF_UD_TFT] = so[PF_UD_TFT] + G2 * e[2];
    sn[PF_UD_T33] = so[PF_UD_T33] + G2 * e33;
    /* tau = tau_e + 2 eta D; the dashpot's rate is de/dt. */
    double v = p->dt > 0.0 ? 2.0 * eta / p->dt : 0.0;
    double tff = sn[PF_UD_TFF] + v * e[0], ttt = sn[PF_UD_TTT] + v * e[1];
    double tft = sn[PF_UD_TFT] + v * e[2], t33 = sn[PF_UD_T33] + v * e33;
    double s[3] = {sn[PF_UD_T] + tff - t33, ttt - t33, tft}, sig[9];
    pf_frame_stress(&end, s, sig);
    p->s_new[0] = sig[0], p->s_new[1] = sig[4], p->s_new[2] = 0.0, p->s_new[3] = sig[1];
    p->s_new[4] = p->s_new[5] = 0.0;
    p->de[2] = -(p->de[0] + p->de[1]);
    sn[PF_UD_ETA] = eta, sn[PF_UD_GDOT] = gd;
    pf_frame_nonortho(p->U_new, a, b, &fib);
    sn[PF_UD_LAMBDA] = fib.stretch1;
    /* Dissipation: the dashpot's power over the increment, v (e : e). */
    p->e_inelas_inc = v * (e[0] * e[0] + e[1] * e[1] + 2.0 * e[2] * e[2] + e33 * e33);
    return pf_status_ok();
}

/* The chunk kernel's constants: the unit fibre and transverse directions
 * (pf_frame_unit's, which pf_frame_ortho forms at every call), the moduli
 * and the viscosity's, all as ud_update forms them. */
enum { UP_A = 0, UP_B = 3, UP_EF = 6, UP_G2 = 7, UP_DETA = 8, UP_EINF = 9, UP_M = 10,
       UP_EXP = 11, UP_VISC = 12 };

static void ud_prepare_chunk(const double *props, int nprops, pf_xprep *w)
{
    (void)nprops;
    double th = props[PF_UD_THETA] * DEG;
    double a[3] = {cos(th), sin(th), 0.0}, b[3] = {-sin(th), cos(th), 0.0};
    /* (cos t, sin t, 0) has unit length to rounding: no zero-length fibre */
    pf_status sa = pf_frame_unit(a, w->v + UP_A, 1), sb = pf_frame_unit(b, w->v + UP_B, 2);
    assert(sa.code == PF_OK && sb.code == PF_OK);
    (void)sa, (void)sb;
    w->v[UP_EF] = props[PF_UD_EF], w->v[UP_G2] = 2.0 * props[PF_UD_G];
    w->v[UP_DETA] = props[PF_UD_ETA0] - props[PF_UD_ETAINF], w->v[UP_EINF] = props[PF_UD_ETAINF];
    w->v[UP_M] = props[PF_UD_M], w->v[UP_EXP] = 1.0 - props[PF_UD_N];
    w->chunk = 1;
}

/* e_2 = g_2 - (g_2.g_1) g_1 normalised (orthogonalise of core/frames.c). */
PF_XCHUNK_INLINE void chunk_orthogonalise(pf_xchunk_frame *f)
{
    double m[PF_XCHUNK];
    for (int i = 0; i < PF_XCHUNK; i++) {
        double c = f->c[i], e0 = f->g[1][0][i] - c * f->g[0][0][i];
        double e1 = f->g[1][1][i] - c * f->g[0][1][i], e2 = f->g[1][2][i] - c * f->g[0][2][i];
        f->g[1][0][i] = e0, f->g[1][1][i] = e1, f->g[1][2][i] = e2;
        m[i] = e0 * e0 + e1 * e1 + e2 * e2;
    }
    pf_xchunk_roots(m, PF_XCHUNK);
    for (int i = 0; i < PF_XCHUNK; i++)
        for (int j = 0; j < 3; j++)
            f->g[1][j][i] /= m[i];
}

/* The frame strains, the viscosity's rate (gd) and, by a libm pow, eta. */
PF_XCHUNK_INLINE void chunk_rates(const pf_xprep *restrict pr,
                                  const pf_xchunk_frame *restrict m, const pf_xchunk *restrict c,
                                  double dt, double e[restrict 4][PF_XCHUNK],
                                  double gd[restrict PF_XCHUNK], double eta[restrict PF_XCHUNK])
{
    for (int i = 0; i < PF_XCHUNK; i++) {
        double d0 = c->de[0][i], d1 = c->de[1][i], d3 = c->de[3][i];
        double g1[3] = {m->g[0][0][i], m->g[0][1][i], m->g[0][2][i]};
        double g2[3] = {m->g[1][0][i], m->g[1][1][i], m->g[1][2][i]};
        e[0][i] = pf_xchunk_bilin(d0, d1, d3, g1, g1);
        e[1][i] = pf_xchunk_bilin(d0, d1, d3, g2, g2);
        e[2][i] = pf_xchunk_bilin(d0, d1, d3, g1, g2);
        e[3][i] = -(e[0][i] + e[1][i]);
        gd[i] = 2.0 * (e[0][i] * e[0][i] + e[1][i] * e[1][i] + 2.0 * e[2][i] * e[2][i] +
                       e[3][i] * e[3][i]);
    }
    pf_xchunk_roots(gd, PF_XCHUNK);
    const double *v = pr->v;
    for (int i = 0; i < PF_XCHUNK; i++) {
        gd[i] /= dt;
        eta[i] = v[UP_DETA] / (1.0 + v[UP_M] * pow(gd[i], v[UP_EXP])) + v[UP_EINF];
    }
}

/* ud_update on a chunk (outside the packaging call, dt > 0), built per
 * vector width (xchunk.h). */
PF_XCHUNK_CLONES static void ud_chunk(const pf_xprep *pr, double dt, pf_xchunk *c)
{
    const double *v = pr->v;
    double um[4][PF_XCHUNK], e[4][PF_XCHUNK], gd[PF_XCHUNK], eta[PF_XCHUNK];
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < PF_XCHUNK; i++)
            um[j][i] = 0.5 * c->U0[j][i] + 0.5 * c->U1[j][i];
    pf_xchunk_frame mid, end;
    pf_xchunk_frame_of(um, v + UP_A, v + UP_B, &mid, c->bad);
    pf_xchunk_frame_of(c->U1, v + UP_A, v + UP_B, &end, c->bad);
    double lambda[PF_XCHUNK];   /* pf_frame_nonortho's stretch1: end's, before Gram-Schmidt */
    for (int i = 0; i < PF_XCHUNK; i++)
        lambda[i] = end.n[0][i];
    chunk_orthogonalise(&mid);
    chunk_orthogonalise(&end);
    chunk_rates(pr, &mid, c, dt, e, gd, eta);
    const double Ef = v[UP_EF], G2 = v[UP_G2];
    for (int i = 0; i < PF_XCHUNK; i++) {
        double (*sv)[PF_XCHUNK] = c->sv_new;
        const double (*so)[PF_XCHUNK] = c->sv_old;
        double e0 = e[0][i], e1 = e[1][i], e2 = e[2][i], e33 = e[3][i];
        sv[PF_UD_T][i] = so[PF_UD_T][i] + Ef * e0;
        sv[PF_UD_TFF][i] = so[PF_UD_TFF][i] + G2 * e0;
        sv[PF_UD_TTT][i] = so[PF_UD_TTT][i] + G2 * e1;
        sv[PF_UD_TFT][i] = so[PF_UD_TFT][i] + G2 * e2;
        sv[PF_UD_T33][i] = so[PF_UD_T33][i] + G2 * e33;
        double vi = 2.0 * eta[i] / dt;
        double tff = sv[PF_UD_TFF][i] + vi * e0, ttt = sv[PF_UD_TTT][i] + vi * e1;
        double tft = sv[PF_UD_TFT][i] + vi * e2, t33 = sv[PF_UD_T33][i] + vi * e33;
        double s[3] = {sv[PF_UD_T][i] + tff - t33, ttt - t33, tft};
        double a0 = end.g[0][0][i], a1 = end.g[0][1][i], b0 = end.g[1][0][i];
        double b1 = end.g[1][1][i];
        c->s_new[0][i] = pf_xchunk_sig(s, a0, a0, b0, b0);
        c->s_new[1][i] = pf_xchunk_sig(s, a1, a1, b1, b1);
        c->s_new[2][i] = 0.0;
        c->s_new[3][i] = pf_xchunk_sig(s, a0, a1, b0, b1);
        c->de[2][i] = -(c->de[0][i] + c->de[1][i]);
        sv[PF_UD_ETA][i] = eta[i], sv[PF_UD_GDOT][i] = gd[i];
        sv[PF_UD_LAMBDA][i] = lambda[i];
        c->e_inelas[i] = vi * (e0 * e0 + e1 * e1 + 2.0 * e2 * e2 + e33 * e33);
    }
}

const pf_xlaw pf_ud_law = {
    .prefix = "PF_UD", .props = ud_props, .nprops = PF_UD_NPROPS, .sdvs = ud_sdvs,
    .nsdvs = PF_UD_NSTATEV, .nstatev = PF_UD_NSTATEV, .update = ud_update,
    .prepare_chunk = ud_prepare_chunk, .update_chunk = ud_chunk,
};
