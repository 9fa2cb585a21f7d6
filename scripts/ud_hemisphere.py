#!/usr/bin/env python3
"""The UD-tape hemisphere of docs/forming.md (UD stacks): a plyform form case.

After Doerr, Schirmaier, Henning, Kaerger (2017), "A viscoelastic approach for
modeling bending behavior in finite element forming simulation of continuously
fiber reinforced composites", Composites Part A 94:113-123, its hemisphere
study: each ply a PF_UD membrane (fibres by *ORIENTATION) overlaid with S4R
shells whose section (PF_BEND_*, bending only, the same ORIENTATION) carries
the bending law, PF_FRIC between neighbouring plies (vuinteraction_), Coulomb
to the tools, punch at 50 mm/s.

Geometry and process values the paper's copy here does not give are ASSUMED
and marked so in the case's header.  Usage:

  ud_hemisphere.py --n 24 --layup 0,90,90,0 --law GM --fit maxwell_sinh.json \
      --stroke 45 > case.inp

laws: GM (generalized Maxwell, one sinh-law branch), VK (Voigt-Kelvin, one E
and eta), EB (elastic, best fit), EI (elastic, initial stiffness); the law's
props are read from the JSON of its `plyform fit` run (--fit, written by
`plyform fit CASE --json`, docs/fit.md): the props after the 7 common ones of
fixtures/cases/fit_<case>_rotation_bending.inp (docs/rotation-bending.md), so
the cases carry exactly what the fit identified.
"""
import argparse
import json
import os
import sys

# t0, frame (1: orthogonal, UD), theta1, theta2 (from the local axis 1, which
# the ply's ORIENTATION turns to the fibre), kT, kS (ASSUMED), Em = 0 (bending only)
HEAD = "{t}, 1., 0., 90., {kt}, {ks}, 0."
# law: (material, props, state variables, the fit case of fixtures/cases/)
LAWS = {
    # E0, branches = 1, E1, A1, m1, n1
    "GM": ("PF_BEND_MAXWELL", 13, 7, "maxwell_sinh"),
    # E, eta0, eta_inf = 0, mc = 0 (constant), nc = 1
    "VK": ("PF_BEND_VK", 12, 7, "vk"),
    # E (best fit over the window)
    "EB": ("PF_BEND_ELASTIC", 8, 3, "elastic"),
    # E (0.1 to 0.15 rad)
    "EI": ("PF_BEND_ELASTIC", 8, 3, "elastic_initial"),
}
NCOMMON = 7     # t0, frame, theta1, theta2, kT, kS, Em (PF_BEND_NCOMMON)


def fitted(path, law):
    """The law's own props from a `plyform fit --json` file, and a line naming the fit."""
    name, nprops, _, case = LAWS[law]
    with open(path) as f:
        fit = json.load(f)
    want = "fit_%s_rotation_bending.inp" % case
    if (os.path.basename(fit["case"]) != want or not fit["material"].startswith(name)
            or len(fit["props"]) != nprops):
        raise SystemExit("%s: the fit of %s (%s, %d props), not %s's %s (%s, %d props)" % (
            path, fit["case"], fit["material"], len(fit["props"]), law, want, name, nprops))
    if not fit.get("converged"):
        sys.stderr.write("%s: warning: the fit did not converge\n" % path)
    how = "%s, %s, objective %.8g%s" % (os.path.basename(fit["case"]), fit["optimizer"],
                                        fit["objective"],
                                        "" if fit.get("converged") else " (NOT converged)")
    return fit["props"][NCOMMON:], how


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=24, help="elements per side of each ply")
    ap.add_argument("--layup", default="0,90,90,0", help="ply angles, bottom up (deg)")
    ap.add_argument("--law", default="GM", choices=sorted(LAWS))
    ap.add_argument("--stroke", type=float, default=45.0, help="punch travel (mm)")
    ap.add_argument("--speed", type=float, default=50.0, help="punch speed (mm/s)")
    ap.add_argument("--dt", type=float, default=2e-5, help="mass scaling target (s)")
    ap.add_argument("--ramp", type=float, default=0.01,
                    help="time (s) over which the punch's speed and the holder's force rise "
                         "from 0 (the punch travels speed x ramp / 2 less than --stroke)")
    ap.add_argument("--start", default="linear", choices=["linear", "smooth"],
                    help="their rise: linear (TABULAR: a jump of acceleration at 0 and at "
                         "the ramp's end) or smooth (SMOOTH STEP: none)")
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--rows", type=int, default=200)
    ap.add_argument("--inter", default="PF_FRIC_PLY", help="ply-ply interaction (FRIC: Coulomb)")
    ap.add_argument("--noshell", action="store_true", help="membranes only (diagnosis)")
    ap.add_argument("--holder-mass", type=float, default=1e-3,
                    help="t (a free tool: its mass is in the contact penalty, form_tool.h)")
    ap.add_argument("--fit", required=True, metavar="FIT.json",
                    help="plyform fit --json of the law's case (fit_<case>_rotation_bending.inp)")
    a = ap.parse_args()
    angles = [float(x) for x in a.layup.split(",")]
    print(case(a, angles, *fitted(a.fit, a.law)))


def case(a, angles, tail, how):
    L, t, R, gap = 200.0, 0.2, 50.0, 0.001
    h = L / a.n
    law, nprops, nsv, _ = LAWS[a.law]
    out = []
    w = out.append
    w("** UD-tape hemisphere, layup [%s] (bottom up), bending law %s, %d x %d M3D4R +"
      % ("/".join("%g" % x for x in angles), a.law, a.n, a.n))
    w("** S4R per ply; generated by scripts/ud_hemisphere.py (docs/forming.md, UD stacks).")
    w("** After Doerr et al. 2017 (its hemisphere study). ASSUMED (not in our copy of the")
    w("** paper): punch radius %g mm, die opening %g mm with a 5 mm fillet, holder ring," % (R, R + 2.5))
    w("** blank %g x %g mm, plies %g mm, holder force 100 N, PF_UD Ef = 50000 MPa" % (L, L, t))
    w("** (a penalty), G = 0.5 MPa, cross viscosity eta0 = 0.01, etainf = 0.001 MPa s, m = 2,")
    w("** n = 0.4; bending knock-downs kT = kS = 10; PF_FRIC KN = 10 MPa/mm, KT = 1 MPa/mm,")
    w("** mu = 0.2, eta = 0.01 MPa s/mm, tau0 = 0.005 MPa; Coulomb 0.3 to the tools.")
    w("** Bending props (%s) from plyform fit: %s." % (a.law, how))
    w("*HEADING")
    w(" plyform form: UD hemisphere [%s] %s" % ("/".join("%g" % x for x in angles), a.law))
    w("*SECTION CONTROLS, NAME=HG, HOURGLASS=ENHANCED")
    for k in range(len(angles)):
        p = k + 1
        w("*BLANK, LENGTH=%g, WIDTH=%g, SIZE=%.10g, NAME=PLY%d, Z=%g, FIRST NODE=%d, "
          "FIRST ELEMENT=%d" % (L, L, h, p, k * t, 100000 * p + 1, 100000 * p + 1))
    # the law's first prop ends the 8-value line of the common ones, the rest the next
    props = HEAD.format(t=t, kt=10., ks=10.) + ", %.17g" % tail[0]
    if len(tail) > 1:
        props += "\n " + ", ".join("%.17g" % v for v in tail[1:])
    for k, ang in enumerate(angles):
        p = k + 1
        sec = "%s_PLY%d" % (law, p)
        w("*ORIENTATION, NAME=ORI%d\n 1., 0., 0., 0., 1., 0.\n 3, %g" % (p, ang))
        w("*MEMBRANE SECTION, ELSET=PLY%d, MATERIAL=PF_UD_TAPE, ORIENTATION=ORI%d, "
          "CONTROLS=HG\n %g" % (p, p, t))
        w("*SURFACE, TYPE=ELEMENT, NAME=S%d\n PLY%d" % (p, p))
        if a.noshell:
            continue
        w("*ELEMENT, TYPE=S4R, ELSET=%s" % sec)
        n0 = 100000 * p + 1
        for j in range(a.n):
            for i in range(a.n):
                c = n0 + j * (a.n + 1) + i
                w(" %d, %d, %d, %d, %d" % (100000 * p + 50001 + j * a.n + i, c, c + 1,
                                           c + a.n + 2, c + a.n + 1))
        w("*SHELL GENERAL SECTION, ELSET=%s, USER, PROPERTIES=%d, VARIABLES=%d, "
          "ORIENTATION=ORI%d\n %g\n %s" % (sec, nprops, nsv, p, t, props))
    top = (len(angles) - 1) * t
    w("*MATERIAL, NAME=PF_UD_TAPE\n*DENSITY\n 1.5e-09,\n*USER MATERIAL, CONSTANTS=7")
    w(" 50000., 0.5, 0.01, 0.001, 2., 0.4, 0.\n*DEPVAR\n 8,")
    w("*TOOL, NAME=PUNCH, TYPE=SPHERE, RADIUS=%g, SHANK\n 0., 0., %g, 0., 0., 1."
      % (R, top + t / 2 + R + 0.05))
    w("*TOOL, NAME=DIE, TYPE=DIE, RADIUS=%g, FILLET=5.\n 0., 0., %g, 0., 0., 1."
      % (R + 2.5, -t / 2 - gap))
    w("*TOOL, NAME=HOLDER, TYPE=DIE, RADIUS=%g, FILLET=5., MASS=%g\n 0., 0., %g, 0., 0., -1."
      % (R + 2.5, a.holder_mass, top + t / 2 + gap))
    w("*SURFACE INTERACTION, NAME=FRIC\n*FRICTION\n 0.3")
    w("*CONTACT DAMPING, DEFINITION=CRITICAL DAMPING FRACTION\n 0.1")
    w("*SURFACE INTERACTION, NAME=PF_FRIC_PLY, USER, PROPERTIES=7, DEPVAR=8")
    w(" 10., 1., 0.2, 0.01, 0.005, 0., 0.")
    n = len(angles)
    w("*CONTACT PAIR, INTERACTION=FRIC\n PLY%d, PUNCH\n PLY1, DIE\n PLY%d, HOLDER" % (n, n))
    if n > 1:
        w("*CONTACT PAIR, INTERACTION=%s" % a.inter)
        for k in range(1, n):
            w(" S%d, S%d" % (k + 1, k))
    w("*AMPLITUDE, NAME=START%s\n 0., 0., %g, 1., 100., 1."
      % (", DEFINITION=SMOOTH STEP" if a.start == "smooth" else "", a.ramp))
    w("*STEP, NAME=DRAW\n*DYNAMIC, EXPLICIT\n , %g" % (a.stroke / a.speed))
    w("*VARIABLE MASS SCALING, DT=%g, TYPE=BELOW MIN, FREQUENCY=100" % a.dt)
    w("*BOUNDARY\n DIE, 1, 3\n HOLDER, 1, 2\n PUNCH, 1, 2")
    w("*BOUNDARY, TYPE=VELOCITY, AMPLITUDE=START\n PUNCH, 3, 3, -%g" % a.speed)
    w("*CLOAD, AMPLITUDE=START\n HOLDER, 3, -100.")
    w("*OUTPUT, FIELD, NUMBER INTERVAL=%d" % a.frames)
    w("*OUTPUT, HISTORY, NUMBER INTERVAL=%d\n*END STEP" % a.rows)
    return "\n".join(out)


if __name__ == "__main__":
    main()
