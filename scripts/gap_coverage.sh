#!/bin/sh
# make coverage-gap: the gap self-tests' shrink-interval coverage on the
# curve-bootstrap designs, 60 twins a scenario, the readings 120 (docs/gap.md,
# "Measured guarantees"), each family's coverage placed against the 90-98 %
# band by its exact binomial (Clopper-Pearson) 95 % interval
# (scripts/clopper_pearson.py): inside (the point in the band), cannot place
# (the point outside, the interval reaching the band: the count of scored
# twins at that rate that would decide it is printed), outside (the interval
# missing the band: exit 1).  Too long
# for make test (minutes of CPU); TWINS from the environment, and FAMILIES
# (default: readings startup adhesion bending) to run some of them only,
# or the woven ones, not in the default (about half a minute of CPU a twin):
# rate (the matrix viscosity), locking (the locking angle's temperature),
# shearlock (the shear locking itself);
# thinning runs the bending shear-thinning twins alone (bending runs them
# with the others and places the temperature and thinning rows too); relax
# (a Maxwell branch) and sinh (the sinh law) the bending twins that only
# --only runs (not in bending's).
# Each family runs only its hidden scenario (--only): the coverage is
# scored on those twins alone, and the others (nothing hidden, off the menu)
# are the self-tests' own business.  RESCORE=1 runs nothing and places the
# JSON summaries already in OUTDIR.
# Usage: scripts/gap_coverage.sh BUILD OUTDIR
#        scripts/gap_coverage.sh --check   (the intervals against known values)
set -eu
here=$(dirname "$0")
if [ "${1:-}" = --check ]; then
    exec python3 "$here/clopper_pearson.py" --check
fi
python3 "$here/clopper_pearson.py" --check > /dev/null
build=$1
out=$2
twins=${TWINS:-60}
families=${FAMILIES:-readings startup adhesion bending}
mkdir -p "$out"
p="$build/plyform gap --selftest --quiet --twins $twins"
for f in $families; do
    [ "${RESCORE:-}" = 1 ] && break
    case $f in
    # the readings at twice the count: some 60 scored zero offsets, whose
    # exact interval (about +-8 points) can tell 80 % from the band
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
    thinning|relax|sinh)
        $p --refit 0 --procedure 0 --only $f --json "$out/$f.json" > "$out/$f.out" ;;
    rate|locking|shearlock)
        $p --menu woven --only $f --json "$out/woven_$f.json" > "$out/woven_$f.out" ;;
    *)
        echo "gap_coverage.sh: FAMILIES: '$f' is not readings, startup, adhesion, bending," \
             "thinning, relax, sinh, rate, locking or shearlock" >&2
        exit 2 ;;
    esac
done
python3 -B - "$out" "$here" $families <<'PY'
import json, os, sys
out, here, families = sys.argv[1], sys.argv[2], sys.argv[3:]
sys.path.insert(0, here)
import clopper_pearson as cp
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
    rows += [("bending: Voigt-Kelvin, curve bootstrap", b["coverage"], b["hidden_scored"]),
             ("bending: temperature", b["coverage_temperature"], b["temperature_scored"]),
             ("bending: shear thinning", b["coverage_thinning"], b["thinning_scored"])]
for f, name in (("thinning", "bending: shear thinning"), ("relax", "bending: Maxwell branch"),
                ("sinh", "bending: sinh law")):
    if f in families:
        t = load(f)
        rows.append((name, t[f"coverage_{f}"], t[f"{f}_scored"]))
for f, name in (("rate", "woven: matrix viscosity"), ("locking", "woven: locking temperature"),
                ("shearlock", "woven: shear locking")):
    if f in families:
        w = load(f"woven_{f}")
        rows.append((name, w[f"coverage_{f}"], w[f"{f}_scored"]))
bad = 0
print(f"{'family':40s} {'covered':>9s}  point    95 % CI (Clopper-Pearson)  verdict "
      f"(band 90-98 %)")
for name, cov, n in rows:
    n = int(n)
    if n == 0 or cov is None:
        print(f"{name:40s} no twin scored (raise TWINS): outside")
        bad += 1
        continue
    k = round(cov * n)
    lo, hi = cp.interval(k, n)
    v = cp.verdict(k, n)
    note = ""
    if v == "cannot place":
        m = cp.needed(k, n)
        note = f" (about {m} scored twins at this rate would put it outside)" if m else ""
    bad += v == "outside"
    print(f"{name:40s} {k:>3d} of {n:<3d}  {100 * k / n:5.1f} %  [{100 * lo:5.1f}, "
          f"{100 * hi:5.1f}] %           {v}{note}")
sys.exit(1 if bad else 0)
PY
