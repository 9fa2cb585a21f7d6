#!/usr/bin/env python3
"""The report of make study-ud-hemisphere (docs/forming.md, UD stacks).

Reads OUT/ud_<layup>_<law>/ (history CSV, shell frames) and OUT/*.time, writes
OUT/report.md (the tables), OUT/rates.dat, OUT/wrinkle.dat and, with gnuplot,
OUT/ud_curvature_rates.png and OUT/ud_wrinkle.png.  Usage:
    ud_hemisphere_report.py OUT [STROKE]
(STROKE, the cases' --stroke, is no longer needed: the punch's last position
is read from the histories.)
Definitions (so the numbers can be checked):
  stroke       the punch's displacement -U3_PUNCH (mm)
  wrinkle      the stack's WRINKLE: the mean over its plies of the history's
               WRINKLE_<ply> (area rms of the element mean-curvature less its
               neighbours', 1/mm; form_shell_out.h)
  onset        the first stroke from which the [45/0/-45] stack's wrinkle
               stays above twice the [0/90]s one's (same law)
  balanced     the stroke up to which |ETOTAL| <= 5 % of ALLWK (after the
               first 2 mm): results beyond it are not reported
  rates        per shell frame, each element's curvature rate over the frame
               interval, |CURVATURE_k - CURVATURE_k-1| / (t_k - t_k-1) (the
               history's and the frames' CURVATURE_RATE are the last
               increment's, which the rotations' explicit oscillation
               dominates); its area median and 90th percentile, and the area
               fractions below, inside and above the rig's characterized range
               0.0005 .. 0.05 1/(mm s)
  remaining    the frame 9.5 mm before the punch's last position (the
               largest last stroke of the runs: 37.75 mm on the study's
               38 mm with the 0.01 s start, whose speed ramp loses 0.25 mm)
  quasi-static ALLKE / ALLIE at fixed strokes, and the last stroke at which
               it is above 1, 0.1 and 0.05 (after the first history row);
               the largest |ETOTAL| / ALLWK after 2 mm and ALLAE / ALLIE
               after 5 mm
  same pattern between two laws at that frame (the same mesh, so element
               by element and node by node): the correlation of the elements'
               CURVATURE_OSCILLATION, of their CURVATURE, and of the nodes'
               out-of-plane deviation dz (a node's z less the mean z of its
               ply's nodes within the same 2.5 mm ring of deformed radius: the
               shape's non-axisymmetric part, where the wrinkles are), over
               the stack and ply by ply (the elements and nodes of one ply),
               and ply by ply against the second law's fields turned by a half
               turn about the punch axis (the element or node at (-X, -Y) of
               the same ply, reference coordinates): the problem is symmetric
               under it, so a pattern and its turned image are two branches
               of one solution, and a run that breaks the symmetry picks one
  flange dz    the rms over the sectors of the profile below (mm)
  positions    the top ply's dz in the flange (deformed radius >= 57.5 mm,
               the die opening and fillet) averaged in 10 deg sectors: the
               profile's correlation between two laws, and its extrema (crests
               and troughs above half the largest |dz|) of one law with an
               extremum of the same sign of the other within 15 deg, as a
               fraction of both laws' extrema
"""
import csv
import glob
import math
import os
import re
import subprocess
import sys

LO, HI = 0.0005, 0.05
LAYUPS = [("090s", "[0/90]s"), ("45045", "[45/0/-45]")]
LAWS = ["GM", "VK", "EB", "EI"]
PAIRS = [("GM", "VK"), ("GM", "EI"), ("GM", "EB"), ("EI", "VK"), ("EI", "EB"), ("VK", "EB")]


def history(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    out = []
    for r in rows:
        d = {k: float(v) for k, v in r.items() if v not in ("", None)}
        plies = sorted({k[len("WRINKLE_"):] for k in d if k.startswith("WRINKLE_")})
        d["stroke"] = -d.get("U3_PUNCH", 0.0)
        d["wrinkle"] = sum(d["WRINKLE_" + p] for p in plies) / max(1, len(plies))
        d["curv"] = sum(d["CURV_" + p] for p in plies) / max(1, len(plies))
        d["rate"] = sum(d["CURVRATE_" + p] for p in plies) / max(1, len(plies))
        d["ratemax"] = max([d["CURVRATE_MAX_" + p] for p in plies] or [0.0])
        out.append(d)
    return out


def vtu_cells(path):
    """CellData arrays and the cells' areas of a shell frame."""
    s = open(path).read()
    arr = {}
    for m in re.finditer(r'<DataArray type="\w+" Name="([^"]+)"(?: NumberOfComponents="(\d+)")?'
                         r'[^>]*>(.*?)</DataArray>', s, re.S):
        name, nc, body = m.groups()
        v = [float(x) for x in body.split()]
        nc = int(nc) if nc else 1
        arr[name] = [v[i:i + nc] for i in range(0, len(v), nc)]
    P, conn = arr["Points"], [int(c[0]) for c in arr["connectivity"]]
    area = []
    for e in range(len(conn) // 4):
        a, b, c, d = (P[conn[4 * e + k]] for k in range(4))
        u = [c[i] - a[i] for i in range(3)]
        w = [d[i] - b[i] for i in range(3)]
        x = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        area.append(0.5 * math.sqrt(sum(t * t for t in x)))
    return arr, area


def frames(run):
    pvd = glob.glob(os.path.join(run, "*_shell.pvd"))
    if not pvd:
        return []
    out = []
    for m in re.finditer(r'timestep="([^"]+)"[^>]*file="([^"]+)"', open(pvd[0]).read()):
        out.append((float(m.group(1)), os.path.join(run, m.group(2))))
    return out


def rate_split(rates, area):
    tot = below = above = 0.0
    for r, a in zip(rates, area):
        tot += a
        below += a if r < LO else 0.0
        above += a if r > HI else 0.0
    return below / tot, (tot - below - above) / tot, above / tot


def quantile(rates, area, q):
    pairs = sorted(zip(rates, area))
    tot, acc = sum(area), 0.0
    for r, a in pairs:
        acc += a
        if acc >= q * tot:
            return r
    return pairs[-1][0]


def frame_rates(fr):
    """(t, rates, area, arrays) per frame after the first: the rate over the interval."""
    out, prev = [], None
    for t, path in fr:
        arr, area = vtu_cells(path)
        k = [c[0] for c in arr["CURVATURE"]]
        if prev is not None and t > prev[0]:
            out.append((t, [abs(a - b) / (t - prev[0]) for a, b in zip(k, prev[1])], area, arr))
        prev = (t, k)
    return out


def balanced(h):
    """The stroke up to which |ETOTAL| <= 5 % of ALLWK (from 2 mm on)."""
    last = h[0]["stroke"]
    for d in h:
        if d["stroke"] > 2.0 and abs(d["ETOTAL"]) > 0.05 * abs(d["ALLWK"]):
            return last
        last = d["stroke"]
    return last


def correlation(x, y):
    n = len(x)
    mx, my = sum(x) / n, sum(y) / n
    sxy = sum((a - mx) * (b - my) for a, b in zip(x, y))
    sxx = sum((a - mx) ** 2 for a in x)
    syy = sum((b - my) ** 2 for b in y)
    return sxy / math.sqrt(sxx * syy) if sxx > 0 and syy > 0 else float("nan")


RING, SECTOR, FLANGE, MATCH = 2.5, 10.0, 57.5, 15.0


def deviation(arr):
    """Per node: its ply, its out-of-plane deviation dz and its polar angle (deg)."""
    P, conn = arr["Points"], [int(c[0]) for c in arr["connectivity"]]
    ply = [0] * len(P)
    for e, c in enumerate(arr["PLY"]):
        for k in range(4):
            ply[conn[4 * e + k]] = int(c[0])
    r = [math.hypot(p[0], p[1]) for p in P]
    ring = [(q, int(x / RING)) for q, x in zip(ply, r)]
    tot = {}
    for key, p in zip(ring, P):
        t = tot.setdefault(key, [0.0, 0])
        t[0] += p[2]
        t[1] += 1
    dz = [p[2] - tot[key][0] / tot[key][1] for key, p in zip(ring, P)]
    ang = [math.degrees(math.atan2(p[1], p[0])) % 360.0 for p in P]
    return ply, dz, r, ang


def profile(dev):
    """The top ply's mean dz in the flange by 10 deg sector (None: a sector without nodes)."""
    ply, dz, r, ang = dev
    top, n = max(ply), int(round(360.0 / SECTOR))
    acc = [[0.0, 0] for _ in range(n)]
    for q, d, x, a in zip(ply, dz, r, ang):
        if q == top and x >= FLANGE:
            acc[int(a / SECTOR) % n][0] += d
            acc[int(a / SECTOR) % n][1] += 1
    return [a / c if c else None for a, c in acc]


def extrema(prof):
    """(angle, sign) of the profile's crests and troughs above half its largest |dz|."""
    v = [x if x is not None else 0.0 for x in prof]
    big, n = max(abs(x) for x in v) if v else 0.0, len(v)
    out = []
    for i, x in enumerate(v):
        a, b = v[i - 1], v[(i + 1) % n]
        if abs(x) > 0.5 * big and ((x > 0 and x >= a and x >= b) or (x < 0 and x <= a and x <= b)):
            out.append(((i + 0.5) * SECTOR, 1 if x > 0 else -1))
    return out


def matched(ea, eb):
    """The fraction of both lists' extrema with one of the same sign in the other within 15 deg."""
    def hits(x, y):
        return sum(1 for a, s in x if any(t == s and abs((a - b + 180.0) % 360.0 - 180.0)
                                          <= MATCH for b, t in y))
    n = len(ea) + len(eb)
    return (hits(ea, eb) + hits(eb, ea)) / n if n else float("nan")


def same_pattern(fa, fb):
    """The correlations and the positions' agreement of two laws' fields at one frame."""
    pa, pb = profile(fa["dev"]), profile(fb["dev"])
    both = [(a, b) for a, b in zip(pa, pb) if a is not None and b is not None]
    ea, eb = extrema(pa), extrema(pb)
    return (correlation(fa["osc"], fb["osc"]), correlation(fa["curv"], fb["curv"]),
            correlation(fa["dev"][1], fb["dev"][1]),
            correlation([a for a, _ in both], [b for _, b in both]), matched(ea, eb),
            len(ea), len(eb))


def half_turn(arr):
    """The node and element at (-X, -Y) of the same ply, by reference coordinates (Points - U):
    the problem is symmetric under a half turn about the punch axis (each ply's fibres are)."""
    P, U, conn = arr["Points"], arr["U"], [int(c[0]) for c in arr["connectivity"]]
    ply, _, _, _ = deviation(arr)
    X = [(round(p[0] - u[0], 3), round(p[1] - u[1], 3)) for p, u in zip(P, U)]
    node = {(q, x): i for i, (q, x) in enumerate(zip(ply, X))}
    nmap = [node.get((q, (-x[0] + 0.0, -x[1] + 0.0))) for q, x in zip(ply, X)]
    elem = {frozenset(conn[4 * e:4 * e + 4]): e for e in range(len(conn) // 4)}
    emap = []
    for e in range(len(conn) // 4):
        turned = [nmap[n] for n in conn[4 * e:4 * e + 4]]
        emap.append(elem.get(frozenset(turned)) if None not in turned else None)
    return nmap, emap


def ply_pattern(fa, fb, turn=False):
    """Per ply (bottom up): the correlations of the oscillation, the curvature and dz; with
    turn, against the second field turned by a half turn (the symmetric problem's other
    branch of the same pattern)."""
    nmap, emap = fb["turn"] if turn else (range(len(fb["dev"][1])), range(len(fb["osc"])))
    out = []
    for q in sorted(set(fa["eply"])):
        es = [e for e, p in enumerate(fa["eply"]) if p == q and emap[e] is not None]
        ns = [i for i, p in enumerate(fa["dev"][0]) if p == q and nmap[i] is not None]
        out.append((correlation([fa["osc"][e] for e in es], [fb["osc"][emap[e]] for e in es]),
                    correlation([fa["curv"][e] for e in es],
                                [fb["curv"][emap[e]] for e in es]),
                    correlation([fa["dev"][1][i] for i in ns],
                                [fb["dev"][1][nmap[i]] for i in ns])))
    return out


def at_stroke(h, s):
    return min(h, key=lambda d: abs(d["stroke"] - s))


def at_time(h, t):
    return min(h, key=lambda d: abs(d["time"] - t))


def main():
    out = sys.argv[1]
    runs, rep = {}, []
    for lay, _ in LAYUPS:
        for law in LAWS:
            name = "ud_%s_%s" % (lay, law)
            run = os.path.join(out, name)
            hist = os.path.join(run, name + "_history.csv")
            if not os.path.exists(hist):
                continue
            # "%U %S %e" then the load (GNU time puts "Command exited ..." first on failure)
            t = [x for x in open(os.path.join(out, name + ".time")).read().split("\n")
                 if x and not x.startswith("Command")]
            t = " ".join(t).split()
            log = open(os.path.join(out, name + ".log")).read().strip()
            h = history(hist)
            runs[(lay, law)] = dict(h=h, fr=frame_rates(frames(run)), bal=balanced(h),
                                    cpu=float(t[0]) + float(t[1]), wall=float(t[2]),
                                    load=t[3] if len(t) > 3 else "?", log=log)
    w = rep.append
    w("# UD hemisphere: %s\n" % out)
    w("| run | end stroke (mm) | increments | CPU s | wall s | load at start | balanced to "
      "(mm) | ALLKE/ALLIE there | ETOTAL/ALLWK at the end | message |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    for (lay, law), r in runs.items():
        e, b = r["h"][-1], at_stroke(r["h"], r["bal"])
        w("| %s %s | %.2f | %d | %.0f | %.0f | %s | %.1f | %.3f | %.2g | %s |" % (
            lay, law, e["stroke"], e["increment"], r["cpu"], r["wall"], r["load"], r["bal"],
            b["ALLKE"] / b["ALLIE"] if b["ALLIE"] else float("nan"),
            e["ETOTAL"] / e["ALLWK"] if e["ALLWK"] else float("nan"), r["log"][:80] or "ok"))
    # wrinkle and curvature rate histories (the gnuplot data)
    with open(os.path.join(out, "wrinkle.dat"), "w") as f:
        for (lay, law), r in runs.items():
            f.write("# %s %s: stroke wrinkle curv rate ratemax\n" % (lay, law))
            for d in r["h"]:     # up to the stroke the run is balanced to
                if d["stroke"] > r["bal"]:
                    break
                f.write("%.4f %.6g %.6g %.6g %.6g\n" % (d["stroke"], d["wrinkle"], d["curv"],
                                                        d["rate"], d["ratemax"]))
            f.write("\n\n")
    s_end = max(r["h"][-1]["stroke"] for r in runs.values())
    kinetic(w, runs, s_end)
    w("\n## Wrinkle (stack mean of WRINKLE, 1/mm) by stroke\n")
    marks = [5, 10, 15, 20, 25, s_end - 9.5, s_end]
    w("| run | " + " | ".join("%.2f mm" % s for s in marks) + " | onset (mm) |")
    w("|---|" + "---|" * (len(marks) + 1))
    for (lay, law), r in runs.items():
        h = r["h"]
        cells = []
        for s in marks:
            d = at_stroke(h, s)
            ok = abs(d["stroke"] - s) < 0.5 and s <= r["bal"] + 1e-3
            cells.append("%.2e" % d["wrinkle"] if ok else "-")
        onset = "-"
        if lay == "45045" and ("090s", law) in runs:
            ref = runs[("090s", law)]["h"]
            on = None
            top = min(r["bal"], runs[("090s", law)]["bal"])
            for d in h:
                rd = at_stroke(ref, d["stroke"])
                if abs(rd["stroke"] - d["stroke"]) > 0.5 or d["stroke"] > top or d["stroke"] < 2:
                    continue
                above = d["wrinkle"] > 2.0 * rd["wrinkle"]
                on = (on if on is not None else d["stroke"]) if above else None
            onset = "%.1f" % on if on is not None else "none"
        w("| %s %s | %s | %s |" % (lay, law, " | ".join(cells), onset))
    # curvature rates against the rig's range, per frame
    w("\n## Curvature rates against the rig's range (area fractions below / inside / above "
      "0.0005 .. 0.05 1/(mm s)), per shell frame\n")
    with open(os.path.join(out, "rates.dat"), "w") as f:
        for (lay, law), r in runs.items():
            f.write("# %s %s: stroke below inside above median p90\n" % (lay, law))
            row = []
            for t, rates, area, _ in r["fr"]:
                d = at_time(r["h"], t)
                if d["stroke"] > r["bal"]:
                    break
                b, i, a = rate_split(rates, area)
                f.write("%.3f %.4f %.4f %.4f %.6g %.6g\n" % (
                    d["stroke"], b, i, a, quantile(rates, area, 0.5), quantile(rates, area, 0.9)))
                row.append("%.1f mm: %.2f/%.2f/%.2f" % (d["stroke"], b, i, a))
            f.write("\n\n")
            w("- %s %s: %s" % (lay, law, "; ".join(row)))
    # the laws at the remaining stroke of 9.5 mm
    s95 = s_end - 9.5
    w("\n## The laws at a remaining stroke of 9.5 mm (stroke %.2f mm), or at the largest "
      "stroke all four are balanced to\n" % s95)
    w("| layup | stroke (mm) | law | wrinkle (1/mm) | mean curvature (1/mm) | rates inside the "
      "range | flange dz rms (mm) | correlation of the oscillation with GM | with EI |")
    w("|---|---|---|---|---|---|---|---|---|")
    pairs = []
    for lay, label in LAYUPS:
        fields = {}
        bals = [runs[(lay, law)]["bal"] for law in LAWS if (lay, law) in runs]
        s_use = min([s95] + bals)
        # the last frame at or below s_use
        cands = [q for q in runs[(lay, LAWS[0])]["fr"]
                 if at_time(runs[(lay, LAWS[0])]["h"], q[0])["stroke"] <= s_use + 1e-9] \
            if (lay, LAWS[0]) in runs else []
        if cands:
            s_use = at_time(runs[(lay, LAWS[0])]["h"], cands[-1][0])["stroke"]
        for law in LAWS:
            r = runs.get((lay, law))
            if not r or not r["fr"]:
                continue
            t, rates, area, arr = min(r["fr"], key=lambda q: abs(at_time(r["h"], q[0])["stroke"]
                                                                 - s_use))
            d = at_time(r["h"], t)
            if abs(d["stroke"] - s_use) > 0.5 or d["stroke"] > r["bal"] + 0.5:
                continue
            fields[law] = dict(osc=[c[0] for c in arr["CURVATURE_OSCILLATION"]],
                               curv=[c[0] for c in arr["CURVATURE"]], dev=deviation(arr),
                               eply=[int(c[0]) for c in arr["PLY"]], turn=half_turn(arr),
                               d=d, split=rate_split(rates, area))
        for law, f in fields.items():
            cg = correlation(f["osc"], fields["GM"]["osc"]) if "GM" in fields else float("nan")
            ce = correlation(f["osc"], fields["EI"]["osc"]) if "EI" in fields else float("nan")
            prof = [x for x in profile(f["dev"]) if x is not None]
            w("| %s | %.1f | %s | %.3e | %.4f | %.2f | %.2e | %.2f | %.2f |" % (
                label, f["d"]["stroke"], law, f["d"]["wrinkle"], f["d"]["curv"], f["split"][1],
                math.sqrt(sum(x * x for x in prof) / max(1, len(prof))), cg, ce))
        pairs += [(label, a, b, fields[a]["d"]["stroke"], same_pattern(fields[a], fields[b]),
                   ply_pattern(fields[a], fields[b]), ply_pattern(fields[a], fields[b], True))
                  for a, b in PAIRS if a in fields and b in fields]
    w("\n## The same pattern? Two laws at that frame (definitions in the header)\n")
    w("| layup | stroke (mm) | laws | corr. oscillation | corr. curvature | corr. dz | "
      "corr. flange profile | extrema matched (counts) |")
    w("|---|---|---|---|---|---|---|---|")
    for label, a, b, st, (co, cc, cd, cp, m, na, nb), _, _ in pairs:
        w("| %s | %.1f | %s-%s | %.2f | %.2f | %.2f | %.2f | %.2f (%d, %d) |" % (
            label, st, a, b, co, cc, cd, cp, m, na, nb))
    w("\n## The same pattern, ply by ply (bottom up): oscillation / curvature / dz, and "
      "against the second law's fields turned by a half turn (the same pattern's other "
      "branch: the problem is symmetric under it)\n")
    nply = max([len(pp) for *_, pp, _ in pairs] or [0])
    w("| layup | stroke (mm) | laws | " + " | ".join("ply %d" % (q + 1) for q in range(nply))
      + " | " + " | ".join("ply %d turned" % (q + 1) for q in range(nply)) + " |")
    w("|---|---|---|" + "---|" * (2 * nply))
    for label, a, b, st, _, pp, pt in pairs:
        w("| %s | %.1f | %s-%s | %s |" % (label, st, a, b, " | ".join(
            "%.2f / %.2f / %.2f" % c for c in pp + pt)))
    open(os.path.join(out, "report.md"), "w").write("\n".join(rep) + "\n")
    plot(out, runs)
    print("\n".join(rep))


def kinetic(w, runs, s_end):
    """The quasi-static table: ALLKE / ALLIE along the stroke, the balance."""
    marks = [1, 2, 5, 10, 15, 20, 25, s_end - 9.5, s_end]
    w("\n## Quasi-static? ALLKE / ALLIE by stroke, the last stroke above 1 / 0.1 / 0.05, "
      "max |ETOTAL| / ALLWK after 2 mm, max ALLAE / ALLIE after 5 mm\n")
    w("| run | " + " | ".join("%.2f mm" % s for s in marks) +
      " | last > 1 | last > 0.1 | last > 0.05 | ETOTAL/ALLWK | ALLAE/ALLIE |")
    w("|---|" + "---|" * (len(marks) + 5))
    for (lay, law), r in runs.items():
        h = [d for d in r["h"][1:] if d["ALLIE"] > 0]
        ke = [(d["stroke"], d["ALLKE"] / d["ALLIE"]) for d in h]
        cells = []
        for s in marks:
            d = at_stroke(h, s)
            cells.append("%.3f" % (d["ALLKE"] / d["ALLIE"]) if abs(d["stroke"] - s) < 0.5
                         else "-")
        last = [("%.1f" % max(st for st, q in ke if q > th)) if any(q > th for _, q in ke)
                else "none" for th in (1, 0.1, 0.05)]
        et = max([abs(d["ETOTAL"]) / d["ALLWK"] for d in h if d["stroke"] >= 2 and d["ALLWK"]]
                 or [float("nan")])
        ae = max([d["ALLAE"] / d["ALLIE"] for d in h if d["stroke"] >= 5] or [float("nan")])
        w("| %s %s | %s | %s | %.4f | %.3f |" % (lay, law, " | ".join(cells), " | ".join(last),
                                                et, ae))


def plot(out, runs):
    keys = list(runs)
    idx = {k: i for i, k in enumerate(keys)}
    rates = os.path.join(out, "rates.dat")
    wr = os.path.join(out, "wrinkle.dat")
    g = ["set terminal pngcairo size 1100,450 font ',10'",
         "set output '%s'" % os.path.join(out, "ud_curvature_rates.png"),
         "set multiplot layout 1,2",
         "set logscale y", "set format y '10^{%L}'", "set xlabel 'stroke (mm)'",
         "set ylabel 'curvature rate (1/(mm s)); shaded: the rig range'",
         "set yrange [1e-4:10]", "set xrange [0:*]", "set key top left font ',8'",
         "set object 1 rect from graph 0, first %g to graph 1, first %g fc rgb '#ddeeff' "
         "fs solid 0.5 behind" % (LO, HI)]
    for lay, label in LAYUPS:
        g.append("set title '%s: element rates, area median (lines), 90th pct (points)'"
                 % label)
        parts = []
        for law in LAWS:
            if (lay, law) in idx:
                i = idx[(lay, law)]
                c = LAWS.index(law) + 1
                parts.append("'%s' index %d using 1:($5 > 0 ? $5 : 1/0) with linespoints pt 6 "
                             "lc %d title '%s median'" % (rates, i, c, law))
                parts.append("'%s' index %d using 1:($6 > 0 ? $6 : 1/0) with points pt 7 "
                             "ps 0.6 lc %d title '%s p90'" % (rates, i, c, law))
        if parts:
            g.append("plot " + ", ".join(parts))
    g.append("unset multiplot")
    g += ["set terminal pngcairo size 800,450 font ',10'",
          "set output '%s'" % os.path.join(out, "ud_wrinkle.png"), "unset object 1",
          "set yrange [*:*]", "unset logscale y", "set format y '%g'",
          "set title 'wrinkle measure (stack mean of WRINKLE), up to the balanced stroke'",
          "set ylabel 'WRINKLE (1/mm)'", "set key top left"]
    parts = []
    for (lay, law), i in idx.items():
        parts.append("'%s' index %d using 1:($2 > 0 ? $2 : 1/0) with lines title '%s %s'"
                     % (wr, i, dict(LAYUPS)[lay], law))
    g.append("plot " + ", ".join(parts))
    subprocess.run(["gnuplot"], input="\n".join(g), text=True, check=False)


if __name__ == "__main__":
    main()
