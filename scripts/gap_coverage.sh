#!/bin/sh
# make coverage-gap: the gap self-tests' shrink-interval coverage on the
# curve-bootstrap designs, 60 twins a scenario, the readings 120 (docs/gap.md,
# "Measured guarantees"), each family's coverage checked against the 90-98 %
# band widened by two binomial standard errors of its scored twins.  Too long
# for make test (minutes of CPU); TWINS from the environment, and FAMILIES
# (default: readings startup adhesion bending) to run some of them only,
# or the woven ones, not in the default (about half a minute of CPU a twin):
# rate (the matrix viscosity), locking (the locking angle's temperature).
# Each family runs only its hidden scenario (--only): the coverage is
# scored on those twins alone, and the others (nothing hidden, off the menu)
# are the self-tests' own business.
# Usage: scripts/gap_coverage.sh BUILD OUTDIR
set -eu
build=$1
out=$2
twins=${TWINS:-60}
families=${FAMILIES:-readings startup adhesion bending}
mkdir -p "$out"
p="$build/plyform gap --selftest --quiet --twins $twins"
for f in $families; do
    case $f in
    # the readings at twice the count: 60 scored zero offsets, whose band
    # (82.3 % and up) an interval of 80 % fails
    readings)
        for s in zero drift; do
            $build/plyform gap --selftest --quiet --twins $((2 * twins)) --menu readings \
                --only $s --json "$out/readings_$s.json" > "$out/readings_$s.out"
        done ;;
    startup)
        $p --menu startup --only inertia --json "$out/startup.json" > "$out/startup.out" ;;
    adhesion)
        $p --menu interface --only adhesion --json "$out/adhesion.json" > "$out/adhesion.out" ;;
    bending)
        $p --refit 0 --procedure 0 --json "$out/bending.json" > "$out/bending.out" ;;
    rate|locking)
        $p --menu woven --only $f --json "$out/woven_$f.json" > "$out/woven_$f.out" ;;
    *)
        echo "gap_coverage.sh: FAMILIES: '$f' is not readings, startup, adhesion, bending," \
             "rate or locking" >&2
        exit 2 ;;
    esac
done
python3 - "$out" $families <<'PY'
import json, math, os, sys
out, families = sys.argv[1], sys.argv[2:]
def load(n):
    with open(f"{out}/{n}.json") as f:
        return json.load(f)
rows = []
if "readings" in families:
    z, d = load("readings_zero"), load("readings_drift")
    rows += [("readings: zero offset", z["coverage_zero"], z["zero_scored"]),
             ("readings: moment drift", d["coverage_drift"], d["drift_scored"])]
if "startup" in families:
    s = load("startup")
    rows.append(("start-up: drive inertia", s["coverage"], s["hidden_scored"]))
if "adhesion" in families:
    a = load("adhesion")
    rows.append(("interface: adhesion", a["coverage_adhesion"], a["adhesion_scored"]))
if "bending" in families:
    b = load("bending")
    rows.append(("bending: Voigt-Kelvin, curve bootstrap", b["coverage"], b["hidden_scored"]))
for f, name in (("rate", "woven: matrix viscosity"), ("locking", "woven: locking temperature")):
    if f in families:
        w = load(f"woven_{f}")
        rows.append((name, w[f"coverage_{f}"], w[f"{f}_scored"]))
bad = 0
print(f"{'family':40s} coverage  (covered of scored)  2 SE   band (90-98 % -+ 2 SE)")
for name, cov, n in rows:
    n = int(n)
    if n == 0 or cov is None:
        print(f"{name:40s} no twin scored (raise TWINS) OUTSIDE")
        bad += 1
        continue
    lo = 0.90 - 2 * math.sqrt(0.90 * 0.10 / n)
    hi = 0.98 + 2 * math.sqrt(0.98 * 0.02 / n)
    se2 = 200 * math.sqrt(cov * (1 - cov) / n)
    ok = lo <= cov <= hi
    bad += not ok
    print(f"{name:40s} {100 * cov:5.1f} %  ({round(cov * n)} of {n})  +-{se2:4.1f}  "
          f"{100 * lo:.1f}-{min(100.0, 100 * hi):.1f} %  {'inside' if ok else 'OUTSIDE'}")
sys.exit(1 if bad else 0)
PY
