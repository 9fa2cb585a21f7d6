#!/usr/bin/env python3
"""The figures of a woven-hemisphere run of `plyform form` (docs/forming.md, the
study's variations): the energy ratios at the end and their largest value over the
second half of the stroke, the shear angle's range over the blank and per quadrant
(the elements by their initial centroid) and along the diagonals, the punch force at
the end and its maximum, each holder's rise, and the punch force at fixed strokes with
where its work goes (below).

    usage: scripts/hemisphere_report.py DIR [NAME]   (NAME: the only DIR/*_history.csv's)
           scripts/hemisphere_report.py --series DIR...   (a mesh series, coarse to fine)

Reads DIR/NAME_history.csv and the first and last DIR/NAME_NNNN.vtu (ASCII).

At a fixed stroke s the punch force is the mean of the rows within 1 mm of it (the
force of a coarse mesh jumps as a row of nodes passes the die's fillet, so one row is
no measure of it), and the work it does per mm of stroke, d ALLWK / ds over the same
rows, is split into friction (d ALLFD / ds), the blank's internal energy (d ALLIE / ds)
and the rest (kinetic energy and damping).  --series prints that force and the punch's
work up to fixed strokes (which sums over the jumps) for each mesh (named by its
elements along the blank's edge, read from the first frame; a quarter model's forces
times 4) and, for every three meshes of one refinement ratio r, the
observed order p = log(|F1 - F2| / |F2 - F3|) / log(r) and the Richardson limit
F3 + (F3 - F2) / (r^p - 1)."""
import csv
import glob
import os
import math
import re
import sys


def arrays(path):
    text = open(path).read()
    pat = r'<DataArray[^>]*Name="([^"]+)"[^>]*>(.*?)</DataArray>'
    return {m.group(1): [float(v) for v in m.group(2).split()]
            for m in re.finditer(pat, text, re.S)}


def cells(first, last):
    """(x0, y0, shear) per element: the initial centroid and the last shear angle."""
    x, conn = first["Points"], [int(v) for v in first["connectivity"]]
    out, s = [], 0
    for e, o in enumerate(int(v) for v in first["offsets"]):
        nodes, s = conn[s:o], o
        cx = sum(x[3 * n] for n in nodes) / len(nodes)
        cy = sum(x[3 * n + 1] for n in nodes) / len(nodes)
        out.append((cx, cy, last["SHEAR_ANGLE"][e]))
    return out


def energies(rows):
    f = lambda r, k: float(r[k])
    last, t = rows[-1], float(rows[-1]["time"])
    ke = [f(r, "ALLKE") / f(r, "ALLIE") for r in rows
          if f(r, "time") >= t / 2 and f(r, "ALLIE") > 0]
    print(f"  t = {t:.4g} s, {last['increment']} increments")
    print(f"  ALLKE / ALLIE {100 * f(last, 'ALLKE') / f(last, 'ALLIE'):.2f} % "
          f"(largest over the second half {100 * max(ke):.1f} %), "
          f"ETOTAL / ALLWK {100 * abs(f(last, 'ETOTAL')) / f(last, 'ALLWK'):.2f} %, "
          f"ALLAE / ALLIE {100 * f(last, 'ALLAE') / f(last, 'ALLIE'):.3f} %, "
          f"ALLIE {f(last, 'ALLIE'):.4g} N mm")
    for k in last:
        if k == "RF3_PUNCH":
            fp = [abs(f(r, k)) for r in rows]
            print(f"  punch force at the end {fp[-1]:.1f} N (largest {max(fp):.1f} N)")
        if k.startswith("U3_HOLDER"):
            print(f"  {k[3:]}: at the end {f(last, k):.4f} mm, "
                  f"largest rise {max(f(r, k) for r in rows):.4f} mm")


def shear(cs):
    print(f"  shear angle {min(c[2] for c in cs):.1f} .. {max(c[2] for c in cs):.1f} deg")
    names = ("x > 0, y > 0", "x < 0, y > 0", "x < 0, y < 0", "x > 0, y < 0")
    for q, name in enumerate(names):
        sel = [c for c in cs
               if int((math.atan2(c[1], c[0]) % (2 * math.pi)) // (math.pi / 2)) == q]
        if not sel:
            continue
        diag = [c[2] for c in sel if abs(abs(c[0]) - abs(c[1])) < 8.0]
        print(f"  quadrant {name}: {min(c[2] for c in sel):6.1f} .. "
              f"{max(c[2] for c in sel):6.1f} deg; along its diagonal "
              f"{min(diag):6.1f} .. {max(diag):6.1f} deg ({len(diag)} elements)")


STROKES = (25, 50, 60, 70, 74)
WINDOW = 1.0    # mm either side of a stroke
WORKS = (50, 60, 70, 75)


def at_stroke(rows, s):
    """(punch force, d ALLWK, d ALLFD, d ALLIE per mm) over the rows within WINDOW of s."""
    sel = [r for r in rows if abs(-float(r["U3_PUNCH"]) - s) <= WINDOW]
    if len(sel) < 2:
        return None
    ds = float(sel[0]["U3_PUNCH"]) - float(sel[-1]["U3_PUNCH"])
    rate = lambda k: (float(sel[-1][k]) - float(sel[0][k])) / ds
    force = sum(-float(r["RF3_PUNCH"]) for r in sel) / len(sel)
    return force, rate("ALLWK"), rate("ALLFD"), rate("ALLIE")


def strokes(rows, scale=1.0):
    print(f"  punch force at fixed strokes (mean within {WINDOW:g} mm; "
          "its work per mm: friction + internal + rest)")
    for s in STROKES:
        a = at_stroke(rows, s)
        if a:
            f, wk, fd, ie = (scale * v for v in a)
            print(f"    {s:3d} mm: {f:7.1f} N; {wk:7.1f} = {fd:6.1f} + {ie:6.1f} + "
                  f"{wk - fd - ie:5.1f} N")


def run_of(d):
    """(name, rows, frames) of the run in DIR d."""
    hist = glob.glob(f"{d}/*_history.csv")
    if len(hist) != 1:
        sys.exit(f"hemisphere_report.py: {d}: {len(hist)} history files, not 1")
    name = os.path.basename(hist[0])[: -len("_history.csv")]
    frames = sorted(glob.glob(f"{d}/{name}_[0-9][0-9][0-9][0-9].vtu"))
    return name, list(csv.DictReader(open(hist[0]))), frames


def work(rows, s):
    """The punch's work up to stroke s (trapezoids over the rows)."""
    w, prev = 0.0, None
    for r in rows:
        u, f = -float(r["U3_PUNCH"]), -float(r["RF3_PUNCH"])
        if u > s:
            break
        if prev:
            w += 0.5 * (f + prev[1]) * (u - prev[0])
        prev = (u, f)
    return w


def orders(meshes):
    """Observed order and Richardson limit of every three meshes of one ratio."""
    triples = [(a, b, c) for i, a in enumerate(meshes) for j, b in enumerate(meshes[i + 1:])
               for c in meshes[i + j + 2:] if abs(c[0] * a[0] - b[0] ** 2) < 1e-9]
    for (n1, f1), (n2, f2), (n3, f3) in triples:
        r = n2 / n1
        out = []
        for a, b, c in zip(f1, f2, f3):
            if (a - b) * (b - c) <= 0:
                out.append("   not monotone")
                continue
            p = math.log(abs(a - b) / abs(b - c)) / math.log(r)
            out.append(f"  p {p:4.2f} -> {c + (c - b) / (r ** p - 1):6.0f}")
        print(f"  {n1}/{n2}/{n3}:" + "".join(out))


def series(dirs):
    """The punch force at fixed strokes and its work against the mesh, with orders."""
    force, wk = [], []
    for d in dirs:
        name, rows, frames = run_of(d)
        first = arrays(frames[0])
        quarter = min(first["Points"][0::3]) > -1e-9
        n = round(math.sqrt(len(first["offsets"]))) * (2 if quarter else 1)
        k = 4 if quarter else 1
        f = [at_stroke(rows, s) for s in STROKES]
        force.append((n, [k * a[0] if a else float("nan") for a in f]))
        wk.append((n, [k * work(rows, s) for s in WORKS]))
    print("punch force (N) at the stroke; elements along the blank's edge (a quarter's x 4)")
    print("  mesh " + "".join(f"  {s:3d} mm" for s in STROKES))
    for n, f in force:
        print(f"  {n:4d} " + "".join(f"  {v:6.1f}" for v in f))
    orders(force)
    print("punch work (N mm) up to the stroke")
    print("  mesh " + "".join(f"  {s:5d} mm" for s in WORKS))
    for n, f in wk:
        print(f"  {n:4d} " + "".join(f"  {v:8.0f}" for v in f))
    orders(wk)


def main():
    if sys.argv[1] == "--series":
        series([d.rstrip("/") for d in sys.argv[2:]])
        return
    d = sys.argv[1].rstrip("/")
    if len(sys.argv) > 2:
        name = sys.argv[2]
        rows = list(csv.DictReader(open(f"{d}/{name}_history.csv")))
        frames = sorted(glob.glob(f"{d}/{name}_[0-9][0-9][0-9][0-9].vtu"))
    else:
        name, rows, frames = run_of(d)
    print(name)
    energies(rows)
    strokes(rows)
    shear(cells(arrays(frames[0]), arrays(frames[-1])))


if __name__ == "__main__":
    main()
