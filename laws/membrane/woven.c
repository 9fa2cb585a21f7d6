#include "laws/membrane/woven.h"

#include "laws/membrane/xchunk.h"

#include "core/frames.h"
#include "core/tensor.h"
#include "core/thermal.h"
#include "core/vatan2.h"

#include <assert.h>
#include <math.h>

#define DEG (3.14159265358979323846 / 180.0)

static const pf_prop_spec woven_props[PF_WOVEN_NPROPS_ALL] = {
    {"E1", "MPa", 0.0, PF_PROP_INF, 1, 0, "yarn 1 (warp) tensile modulus"},
    {"E2", "MPa", 0.0, PF_PROP_INF, 1, 0, "yarn 2 (weft) tensile modulus"},
    {"nu12", "-", -1.0, 1.0, 1, 1, "Poisson coupling of the yarn strains (0 for fabrics)"},
    {"kc", "-", 0.0, 1.0, 1, 0, "compression knock-down: modulus kc E_i when yarn i is shorter"},
    {"thick", "-", 0.0, 1.0, 0, 0, "thickness: 0 constant, 1 area-conserving (h A = h0 A0)"},
    {"theta1", "deg", -180.0, 180.0, 0, 0, "initial yarn 1 direction from material axis 1"},
    {"theta2", "deg", -180.0, 180.0, 0, 0, "initial yarn 2 direction from material axis 1"},
    {"c0", "MPa", -PF_PROP_INF, PF_PROP_INF, 0, 0,
     "G12 = c0 + c1 g + ... + c5 g^5, g = |gamma| in rad"},
    {"c1", "MPa", -PF_PROP_INF, PF_PROP_INF, 0, 0, "G12 coefficient of g"},
    {"c2", "MPa", -PF_PROP_INF, PF_PROP_INF, 0, 0, "G12 coefficient of g^2"},
    {"c3", "MPa", -PF_PROP_INF, PF_PROP_INF, 0, 0, "G12 coefficient of g^3"},
    {"c4", "MPa", -PF_PROP_INF, PF_PROP_INF, 0, 0, "G12 coefficient of g^4"},
    {"c5", "MPa", -PF_PROP_INF, PF_PROP_INF, 0, 0, "G12 coefficient of g^5"},
    {"tauf", "MPa", 0.0, PF_PROP_INF, 0, 0,
     "optional: inter-yarn friction stress on the frame shear (0: off)"},
    {"gf", "MPa", 0.0, PF_PROP_INF, 1, 0, "optional: stick stiffness of the friction element"},
    {"glock", "deg", 0.0, 90.0, 1, 0, "optional: locking angle"},
    {"klock", "MPa", 0.0, PF_PROP_INF, 0, 0,
     "optional: locking stiffening, G12 + klock (|gamma| - glock)^2 (rad) beyond glock"},
    {"eta", "MPa s^nv", 0.0, PF_PROP_INF, 0, 0,
     "optional: matrix viscosity on the frame shear, s_v = eta abs(r)^(nv-1) r (0: off)"},
    {"nv", "-", 0.0, 2.0, 1, 0, "optional: rate exponent of the viscous term (1 Newtonian)"},
    {"qv", "K", -1e6, 1e6, 0, 0,
     "optional: activation temperature of eta, eta exp(qv (1/(T+tzero) - 1/(tref+tzero)))"},
    {"tref", "temperature", -PF_PROP_INF, PF_PROP_INF, 0, 0, "reference temperature of eta"},
    {"tzero", "temperature", 0.0, PF_PROP_INF, 0, 0,
     "absolute zero offset: T + tzero is absolute (273.15 for Celsius)"},
};

static const pf_sdv_spec woven_sdvs[PF_WOVEN_NSTATEV + 2] = {
    {"S11F", "MPa", "stress component s^11 on the yarn frame"},
    {"S22F", "MPa", "stress component s^22 on the yarn frame"},
    {"S12F", "MPa", "stress component s^12 on the yarn frame"},
    {"GAMMA", "deg", "shear angle: initial minus current angle between the yarns"},
    {"LAMBDA1", "-", "stretch of yarn 1"},
    {"LAMBDA2", "-", "stretch of yarn 2"},
    {"SFRIC", "MPa", "friction part of S12F (only with tauf > 0: DEPVAR 7)"},
    {"SVISC", "MPa", "viscous part of S12F (only with eta > 0: DEPVAR 8)"},
};

double pf_woven_g12(const double *props, double gamma)
{
    const double *c = props + PF_WOVEN_C0;
    double g = c[5];
    for (int k = 4; k >= 0; k--)
        g = g * gamma + c[k];
    return g;
}

pf_status pf_woven_affine(const double *props, int nprops)
{
    if (nprops > PF_WOVEN_TAUF && props[PF_WOVEN_TAUF] > 0.0)
        return pf_status_make(PF_ERR_PROP, PF_WOVEN_TAUF + 1, props[PF_WOVEN_TAUF],
                              "UMAT: the friction element is not affine in DSTRAN, so "
                              "DDSDDE cannot be exact (use tauf = 0, or the VUMAT)");
    if (nprops > PF_WOVEN_NV && props[PF_WOVEN_ETA] > 0.0 && props[PF_WOVEN_NV] != 1.0)
        return pf_status_make(PF_ERR_PROP, PF_WOVEN_NV + 1, props[PF_WOVEN_NV],
                              "UMAT: a power-law dashpot (nv != 1) is not affine in DSTRAN, "
                              "so DDSDDE cannot be exact (use nv = 1, or the VUMAT)");
    return pf_status_ok();
}

static pf_status woven_check(const double *props, int nprops)
{
    if (nprops > PF_WOVEN_QV && nprops < PF_WOVEN_NPROPS_ALL)
        return pf_status_make(PF_ERR_NPROPS, PF_WOVEN_NPROPS_ALL, nprops,
                              "the temperature props qv, tref, tzero come together");
    if (nprops >= PF_WOVEN_NPROPS_ALL) {
        pf_status st = pf_thermal_check_ref(props[PF_WOVEN_QV] != 0.0, props[PF_WOVEN_TREF],
                                            props[PF_WOVEN_TZERO], PF_WOVEN_TREF + 1);
        if (st.code != PF_OK)
            return st;
    }
    double nu21 = props[PF_WOVEN_NU12] * props[PF_WOVEN_E2] / props[PF_WOVEN_E1];
    if (!(props[PF_WOVEN_NU12] * nu21 < 1.0))
        return pf_status_make(PF_ERR_PROP, PF_WOVEN_NU12 + 1, props[PF_WOVEN_NU12],
                              "nu12^2 E2/E1 must be < 1 (positive definite yarn stiffness)");
    if (props[PF_WOVEN_THICK] != 0.0 && props[PF_WOVEN_THICK] != 1.0)
        return pf_status_make(PF_ERR_PROP, PF_WOVEN_THICK + 1, props[PF_WOVEN_THICK],
                              "thickness mode must be 0 or 1");
    if (fmod(fabs(props[PF_WOVEN_THETA1] - props[PF_WOVEN_THETA2]), 180.0) == 0.0)
        return pf_status_make(PF_ERR_PROP, PF_WOVEN_THETA2 + 1, props[PF_WOVEN_THETA2],
                              "the two yarn directions must differ");
    return pf_status_ok();
}

static void yarn_dirs(const double *props, double a1[3], double a2[3])
{
    double t1 = props[PF_WOVEN_THETA1] * DEG, t2 = props[PF_WOVEN_THETA2] * DEG;
    a1[0] = cos(t1), a1[1] = sin(t1), a1[2] = 0.0;
    a2[0] = cos(t2), a2[1] = sin(t2), a2[2] = 0.0;
}

static void sym6_to_mat(const double v[6], double M[9])
{
    M[0] = v[0], M[4] = v[1], M[8] = v[2];
    M[1] = M[3] = v[3], M[5] = M[7] = v[4], M[2] = M[6] = v[5];
}

/* Angle between the yarns of a frame, accurate near 0 and 90 degrees;
 * pf_vatan2, not atan2, so that the chunk kernel's lanes give these bits. */
static double yarn_angle(const pf_frame *f)
{
    double x[3];
    pf_vec3_cross(f->g1, f->g2, x);
    return pf_vatan2(pf_vec3_norm(x), f->cos12);
}

/* The props-only part of an update (pf_xprep): the yarn directions a_i, a_i
 * / |a_i|, their initial cosine and angle; for the chunk kernel also the
 * G12 polynomial, the locking, the thickness mode and the yarn stiffness
 * (q E1, nu21, q E2) for each yarn in tension or knocked down. */
enum { WP_A1 = 0, WP_A2 = 3, WP_U1 = 6, WP_U2 = 9, WP_COS0 = 12, WP_ANGLE0 = 13,
       WP_C = 14, WP_GLOCK = 20, WP_KLOCK = 21, WP_THICK = 22, WP_NU12 = 23, WP_K = 24,
       WP_END = WP_K + 12 };

/* Yarn stiffness of membrane_update for yarn i knocked down (bit i of k):
 * q E1, nu21, q E2, formed as there, so the same bits. */
static void stiffness(const double *props, int k, double out[3])
{
    double E1 = props[PF_WOVEN_E1], E2 = props[PF_WOVEN_E2], nu12 = props[PF_WOVEN_NU12];
    if (k & 1)
        E1 *= props[PF_WOVEN_KC];
    if (k & 2)
        E2 *= props[PF_WOVEN_KC];
    double nu21 = nu12 * E2 / E1, q = 1.0 / (1.0 - nu12 * nu21);
    out[0] = q * E1, out[1] = nu21, out[2] = q * E2;
}

/* The chunk kernel's constants (after woven_prepare's); it covers PF_WOVEN
 * without friction and viscosity (their return map and power law stay in
 * membrane_update). */
static void chunk_prepare(const double *props, int nprops, pf_xprep *w)
{
    static_assert(WP_END <= PF_XLAW_PREP, "pf_xprep holds the chunk constants");
    for (int k = 0; k < 6; k++)
        w->v[WP_C + k] = props[PF_WOVEN_C0 + k];
    w->v[WP_GLOCK] = nprops > PF_WOVEN_GLOCK ? props[PF_WOVEN_GLOCK] * DEG : 0.0;
    w->v[WP_KLOCK] = nprops > PF_WOVEN_KLOCK ? props[PF_WOVEN_KLOCK] : 0.0;
    w->v[WP_THICK] = props[PF_WOVEN_THICK];
    w->v[WP_NU12] = props[PF_WOVEN_NU12];
    for (int k = 0; k < 4; k++)
        stiffness(props, k, w->v + WP_K + 3 * k);
    w->chunk = !(nprops > PF_WOVEN_TAUF && props[PF_WOVEN_TAUF] > 0.0) &&
               !(nprops > PF_WOVEN_ETA && props[PF_WOVEN_ETA] > 0.0);
}

static void woven_prepare(const double *props, int nprops, pf_xprep *w)
{
    (void)nprops;
    double *a1 = w->v + WP_A1, *a2 = w->v + WP_A2;
    yarn_dirs(props, a1, a2);
    /* (cos t, sin t, 0) has unit length to rounding: no zero-length yarn */
    pf_status s1 = pf_frame_unit(a1, w->v + WP_U1, 1), s2 = pf_frame_unit(a2, w->v + WP_U2, 2);
    assert(s1.code == PF_OK && s2.code == PF_OK);
    (void)s1, (void)s2;
    w->v[WP_COS0] = pf_vec3_dot(a1, a2);
    pf_frame init = {{a1[0], a1[1], 0}, {a2[0], a2[1], 0}, 1.0, 1.0, w->v[WP_COS0]};
    w->v[WP_ANGLE0] = yarn_angle(&init);
}

typedef struct {
    double tauf, gf, glock, klock;   /* glock in rad */
    double eta, nv;
} woven_effects;

/* The optional props, when given (PF_WOVEN only: PF_ORTHO_GN's table stops
 * at 13 and it has no effects). */
static pf_status effects(const double *props, const pf_xpoint *p, woven_effects *fx)
{
    int n = p->nprops;
    fx->tauf = n > PF_WOVEN_TAUF ? props[PF_WOVEN_TAUF] : 0.0;
    fx->gf = n > PF_WOVEN_GF ? props[PF_WOVEN_GF] : 1.0;
    fx->glock = n > PF_WOVEN_GLOCK ? props[PF_WOVEN_GLOCK] * DEG : 0.0;
    fx->klock = n > PF_WOVEN_KLOCK ? props[PF_WOVEN_KLOCK] : 0.0;
    fx->eta = n > PF_WOVEN_ETA ? props[PF_WOVEN_ETA] : 0.0;
    fx->nv = n > PF_WOVEN_NV ? props[PF_WOVEN_NV] : 1.0;
    if (fx->eta > 0.0 && n >= PF_WOVEN_NPROPS_ALL && props[PF_WOVEN_QV] != 0.0) {
        pf_status st = pf_thermal_scale(props[PF_WOVEN_QV], p->temp, props[PF_WOVEN_TREF],
                                        props[PF_WOVEN_TZERO], &fx->eta);
        if (st.code != PF_OK)
            return st;
    }
    if (fx->tauf > 0.0 && p->nstatev <= PF_WOVEN_SFRIC)
        return pf_status_make(PF_ERR_NSTATEV, PF_WOVEN_SFRIC + 1, p->nstatev,
                              "inter-yarn friction (tauf > 0) keeps SFRIC: too few state "
                              "variables");
    if (fx->eta > 0.0 && p->nstatev <= PF_WOVEN_SVISC)
        return pf_status_make(PF_ERR_NSTATEV, PF_WOVEN_SVISC + 1, p->nstatev,
                              "matrix viscosity (eta > 0) keeps SVISC: too few state "
                              "variables");
    /* dt -> 0 makes the dashpot rigid: no elastic answer is right there. */
    if (fx->eta > 0.0 && !p->packaging && !(p->dt > 0.0))
        return pf_status_make(PF_ERR_NONFINITE, 0, p->dt,
                              "matrix viscosity (eta > 0): needs a time increment dt > 0 "
                              "outside the packaging call");
    return pf_status_ok();
}

/* The viscous frame shear of the increment: the rate r = 2 e12 / dt, exact
 * for a constant rate over the increment.  No rate in the packaging call
 * (dt = 0 elsewhere is refused by effects), and none at r = 0 (pow(0, nv - 1)
 * is inf for nv < 1). */
static double viscous_shear(const woven_effects *fx, const pf_xpoint *p, double e12)
{
    if (fx->eta <= 0.0 || p->packaging || !(p->dt > 0.0) || e12 == 0.0)
        return 0.0;
    double r = 2.0 * e12 / p->dt;
    return fx->nv == 1.0 ? fx->eta * r : fx->eta * pow(fabs(r), fx->nv - 1.0) * r;
}

static pf_status membrane_update(const double *props, pf_xpoint *p, int track)
{
    assert(pf_xpoint_ok(track ? &pf_woven_law : &pf_ortho_gn_law, props, p));
    if (!p->plane_stress)
        return pf_status_make(PF_ERR_LAYOUT, 0, 0.0,
                              "membrane law: needs plane stress (ndir=3, nshr=1)");
    if (p->nstatev < PF_WOVEN_NSTATEV)
        return pf_status_make(PF_ERR_NSTATEV, PF_WOVEN_NSTATEV, p->nstatev,
                              "too few state variables");
    pf_xprep own;
    const pf_xprep *pr = p->prep;
    if (!pr) {
        woven_prepare(props, p->nprops, &own);
        pr = &own;
    }
    const double *a1 = pr->v + WP_A1, *a2 = pr->v + WP_A2;
    double Um[9], D[9], e[3];
    pf_mat3_axpby(0.5, p->U_old, 0.5, p->U_new, Um);
    /* The yarns themselves, at mid and end of the increment. */
    pf_frame mid, end;
    pf_status st = pf_frame_nonortho_unit(Um, pr->v + WP_U1, pr->v + WP_U2, &mid);
    if (st.code == PF_OK)
        st = pf_frame_nonortho_unit(p->U_new, pr->v + WP_U1, pr->v + WP_U2, &end);
    if (st.code != PF_OK)
        return st;
    pf_frame init = {{a1[0], a1[1], 0}, {a2[0], a2[1], 0}, 1.0, 1.0, pr->v[WP_COS0]};
    double angle0 = pr->v[WP_ANGLE0], gamma = angle0 - yarn_angle(&mid);
    /* The frame the law works on: the yarns, or (PF_ORTHO_GN) the material
     * axes frozen in the GN basis. */
    const pf_frame *fm = track ? &mid : &init, *fe = track ? &end : &init;
    p->de[2] = 0.0;  /* in-plane strains only enter the law */
    sym6_to_mat(p->de, D);
    pf_frame_strain(fm, D, e);
    double E1 = props[PF_WOVEN_E1], E2 = props[PF_WOVEN_E2], nu12 = props[PF_WOVEN_NU12];
    double kc = props[PF_WOVEN_KC];
    if (mid.stretch1 < 1.0)
        E1 *= kc;
    if (mid.stretch2 < 1.0)
        E2 *= kc;
    double nu21 = nu12 * E2 / E1, q = 1.0 / (1.0 - nu12 * nu21);
    const double *so = p->state_old;
    woven_effects fx = {0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
    pf_status se = track ? effects(props, p, &fx) : pf_status_ok();
    if (se.code != PF_OK)
        return se;
    /* A balanced weave shears alike both ways (its mirror image across a
     * yarn turns gamma into -gamma), and the polynomial is fitted on a
     * picture frame, gamma >= 0: the stiffness and the locking go by |gamma|.
     * Signed, an odd fitted polynomial made the glass/PP fabric 25 times
     * stiffer at -47 deg than at +47 deg. */
    double ag = fabs(gamma), g12 = pf_woven_g12(props, ag);
    if (fx.klock > 0.0 && ag > fx.glock)
        g12 += fx.klock * (ag - fx.glock) * (ag - fx.glock);
    /* The friction element: trial, then back onto |s_f| <= tauf. */
    double sf_old = fx.tauf > 0.0 ? so[PF_WOVEN_SFRIC] : 0.0, sf = 0.0;
    if (fx.tauf > 0.0) {
        sf = sf_old + fx.gf * 2.0 * e[2];
        if (fabs(sf) > fx.tauf)
            sf = sf > 0 ? fx.tauf : -fx.tauf;
        /* dissipated: tauf times the slip, the frame shear not taken by the stick */
        p->e_inelas_inc = fx.tauf * fabs(2.0 * e[2] - (sf - sf_old) / fx.gf);
    }
    /* The dashpot in parallel: S12F carries it, so the old one comes off. */
    double sv_old = fx.eta > 0.0 ? so[PF_WOVEN_SVISC] : 0.0, sv = viscous_shear(&fx, p, e[2]);
    p->e_inelas_inc += sv * 2.0 * e[2];
    double s[3] = {so[PF_WOVEN_S11] + q * E1 * (e[0] + nu21 * e[1]),
                   so[PF_WOVEN_S22] + q * E2 * (nu12 * e[0] + e[1]),
                   so[PF_WOVEN_S12] - sf_old - sv_old + g12 * 2.0 * e[2] + sf + sv};
    double sig[3];
    pf_frame_stress_plane(fe, s, sig);
    p->s_new[0] = sig[0], p->s_new[1] = sig[1], p->s_new[2] = 0.0, p->s_new[3] = sig[2];
    p->s_new[4] = p->s_new[5] = 0.0;
    p->de[2] = props[PF_WOVEN_THICK] == 1.0 ? -(p->de[0] + p->de[1]) : 0.0;
    double *sn = p->state_new;
    sn[PF_WOVEN_S11] = s[0], sn[PF_WOVEN_S22] = s[1], sn[PF_WOVEN_S12] = s[2];
    sn[PF_WOVEN_GAMMA] = (angle0 - yarn_angle(&end)) / DEG;
    sn[PF_WOVEN_LAMBDA1] = end.stretch1, sn[PF_WOVEN_LAMBDA2] = end.stretch2;
    if (fx.tauf > 0.0)
        sn[PF_WOVEN_SFRIC] = sf;
    if (fx.eta > 0.0)
        sn[PF_WOVEN_SVISC] = sv;
    return pf_status_ok();
}

/* The chunk kernel: membrane_update's operations on PF_XCHUNK points at
 * once, each lane a point (laws/membrane/xchunk.h).  What membrane_update
 * does by branch (the knock-down, the locking, its failures) is a select
 * or a flag here; the angles are pf_vatan2's, in lanes too. */
enum { W = PF_XCHUNK };

/* One of the four yarn stiffness sets k[0..3] (knock-down of yarn 1: bit
 * 0, of yarn 2: bit 1) by the yarns' stretches. */
PF_XCHUNK_INLINE double pick(const double k[4], double n1, double n2)
{
    double tense2 = n1 < 1.0 ? k[1] : k[0], short2 = n1 < 1.0 ? k[3] : k[2];
    return n2 < 1.0 ? short2 : tense2;
}

/* G12(|gamma|) and the locking of each lane (pf_woven_g12, membrane_update). */
PF_XCHUNK_INLINE void chunk_g12(const pf_xprep *restrict pr, const double gm[restrict W],
                                double g[restrict W])
{
    const double *p = pr->v + WP_C, glock = pr->v[WP_GLOCK], klock = pr->v[WP_KLOCK];
    for (int i = 0; i < W; i++) {
        double ag = fabs(gm[i]);
        g[i] = ((((p[5] * ag + p[4]) * ag + p[3]) * ag + p[2]) * ag + p[1]) * ag + p[0];
    }
    if (klock > 0.0)
        for (int i = 0; i < W; i++) {
            double ag = fabs(gm[i]), dl = ag - glock, locked = g[i] + klock * dl * dl;
            g[i] = ag > glock ? locked : g[i];
        }
}

/* The frame stresses, the stress, the thickness and the state of a lane. */
PF_XCHUNK_INLINE void chunk_law(const pf_xprep *restrict pr,
                                const pf_xchunk_frame *restrict m,
                                const pf_xchunk_frame *restrict e, const double gm[restrict W],
                                const double ge[restrict W], pf_xchunk *restrict c)
{
    const double *v = pr->v;
    double K[3][4];   /* in registers: a select between loads is a branch */
    for (int j = 0; j < 3; j++)
        for (int k = 0; k < 4; k++)
            K[j][k] = v[WP_K + 3 * k + j];
    const double nu12 = v[WP_NU12];
    double g[W];
    chunk_g12(pr, gm, g);
    for (int i = 0; i < W; i++) {
        double d0 = c->de[0][i], d1 = c->de[1][i], d3 = c->de[3][i];
        double g1[3] = {m->g[0][0][i], m->g[0][1][i], m->g[0][2][i]};
        double g2[3] = {m->g[1][0][i], m->g[1][1][i], m->g[1][2][i]};
        double e0 = pf_xchunk_bilin(d0, d1, d3, g1, g1);
        double e1 = pf_xchunk_bilin(d0, d1, d3, g2, g2);
        double e2 = pf_xchunk_bilin(d0, d1, d3, g1, g2);
        double n1 = m->n[0][i], n2 = m->n[1][i];
        double qE1 = pick(K[0], n1, n2), nu21 = pick(K[1], n1, n2), qE2 = pick(K[2], n1, n2);
        double g12 = g[i];
        c->e_inelas[i] = 0.0 + 0.0 * 2.0 * e2;
        double s[3] = {c->sv_old[PF_WOVEN_S11][i] + qE1 * (e0 + nu21 * e1),
                       c->sv_old[PF_WOVEN_S22][i] + qE2 * (nu12 * e0 + e1),
                       c->sv_old[PF_WOVEN_S12][i] - 0.0 - 0.0 + g12 * 2.0 * e2 + 0.0 + 0.0};
        double a0 = e->g[0][0][i], a1 = e->g[0][1][i], b0 = e->g[1][0][i], b1 = e->g[1][1][i];
        c->s_new[0][i] = pf_xchunk_sig(s, a0, a0, b0, b0);
        c->s_new[1][i] = pf_xchunk_sig(s, a1, a1, b1, b1);
        c->s_new[2][i] = 0.0;
        c->s_new[3][i] = pf_xchunk_sig(s, a0, a1, b0, b1);
        c->de[2][i] = -(d0 + d1);
        c->sv_new[PF_WOVEN_S11][i] = s[0], c->sv_new[PF_WOVEN_S22][i] = s[1];
        c->sv_new[PF_WOVEN_S12][i] = s[2];
        c->sv_new[PF_WOVEN_GAMMA][i] = ge[i] / DEG;
        c->sv_new[PF_WOVEN_LAMBDA1][i] = e->n[0][i], c->sv_new[PF_WOVEN_LAMBDA2][i] = e->n[1][i];
    }
    if (v[WP_THICK] != 1.0)   /* a select in the loop above would stop it vectorising */
        for (int i = 0; i < W; i++)
            c->de[2][i] = 0.0;
}

PF_XCHUNK_CLONES static void woven_chunk(const pf_xprep *pr, double dt, pf_xchunk *c)
{
    (void)dt;
    double um[4][W], gm[W], ge[W];
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < W; i++)
            um[j][i] = 0.5 * c->U0[j][i] + 0.5 * c->U1[j][i];
    pf_xchunk_frame mid, end;
    pf_xchunk_frame_of(um, pr->v + WP_U1, pr->v + WP_U2, &mid, c->bad);
    pf_xchunk_frame_of(c->U1, pr->v + WP_U1, pr->v + WP_U2, &end, c->bad);
    pf_xchunk_roots(mid.s, W);
    pf_xchunk_roots(end.s, W);
    pf_vatan2_lanes(W, mid.s, mid.c, gm);
    pf_vatan2_lanes(W, end.s, end.c, ge);
    const double angle0 = pr->v[WP_ANGLE0];
    for (int i = 0; i < W; i++)
        gm[i] = angle0 - gm[i], ge[i] = angle0 - ge[i];
    chunk_law(pr, &mid, &end, gm, ge, c);
}

static pf_status woven_update(const double *props, pf_xpoint *p)
{
    return membrane_update(props, p, 1);
}

static pf_status ortho_gn_update(const double *props, pf_xpoint *p)
{
    return membrane_update(props, p, 0);
}

const pf_xlaw pf_woven_law = {
    .prefix = "PF_WOVEN", .props = woven_props, .nprops = PF_WOVEN_NPROPS_ALL,
    .nprops_min = PF_WOVEN_NPROPS, .sdvs = woven_sdvs,
    .nsdvs = sizeof woven_sdvs / sizeof woven_sdvs[0], .nstatev = PF_WOVEN_NSTATEV,
    .check = woven_check, .update = woven_update, .prepare = woven_prepare,
    .prepare_chunk = chunk_prepare, .update_chunk = woven_chunk,
};

const pf_xlaw pf_ortho_gn_law = {
    .prefix = "PF_ORTHO_GN", .props = woven_props, .nprops = PF_WOVEN_NPROPS,
    .sdvs = woven_sdvs, .nsdvs = PF_WOVEN_NSTATEV, .nstatev = PF_WOVEN_NSTATEV,
    .check = woven_check, .update = ortho_gn_update, .prepare = woven_prepare,
};
