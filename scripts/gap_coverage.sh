#!/bin/sh
# make coverage-gap: the gap self-tests' shrink-interval coverage on the
# curve-bootstrap designs, 60 twins a scenario, the readings 120 (docs/gap.md,
# "Measured guarantees"), each family's coverage checked against the 90-98 %
# band widened by two binomial standard errors of its scored twins.  Too long
# for make test (minutes of CPU); TWINS from the environment.
# Usage: scripts/gap_coverage.sh BUILD OUTDIR
set -eu
build=$1
out=$2
twins=${TWINS:-60}
mkdir -p "$out"
p="$build/plyform gap --selftest --quiet --twins $twins"
# the readings at twice the count: 60 scored zero offsets, whose band (82.3 % and
# up) an interval of 80 % fails
$build/plyform gap --selftest --quiet --twins $((2 * twins)) --menu readings \
    --json "$out/readings.json" > "$out/readings.out"
$p --menu startup --json "$out/startup.json" > "$out/startup.out"
$p --menu interface --only adhesion --json "$out/adhesion.json" > "$out/adhesion.out"
$p --refit 0 --procedure 0 --json "$out/bending.json" > "$out/bending.out"
python3 - "$out" <<'PY'
import json, math, sys
out = sys.argv[1]
def load(n):
    with open(f"{out}/{n}.json") as f:
        return json.load(f)
r, s, a, b = load("readings"), load("startup"), load("adhesion"), load("bending")
rows = [("readings: zero offset", r["coverage_zero"], r["zero_scored"]),
        ("readings: moment drift", r["coverage_drift"], r["drift_scored"]),
        ("start-up: drive inertia", s["coverage"], s["hidden_scored"]),
        ("interface: adhesion", a["coverage_adhesion"], a["adhesion_scored"]),
        ("bending: Voigt-Kelvin, curve bootstrap", b["coverage"], b["hidden_scored"])]
bad = 0
for name, cov, n in rows:
    n = int(n)
    lo = 0.90 - 2 * math.sqrt(0.90 * 0.10 / n)
    hi = 0.98 + 2 * math.sqrt(0.98 * 0.02 / n)
    ok = lo <= cov <= hi
    bad += not ok
    print(f"{name:40s} {100 * cov:5.1f} % ({round(cov * n)} of {n}; band "
          f"{100 * lo:.1f}-{min(100.0, 100 * hi):.1f} %) {'ok' if ok else 'OUTSIDE'}")
sys.exit(1 if bad else 0)
PY
