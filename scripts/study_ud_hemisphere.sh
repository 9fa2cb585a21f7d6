#!/bin/sh
# make study-ud-hemisphere: the UD-tape hemisphere study of docs/forming.md
# (UD stacks), after Doerr et al. 2017: the bending laws' props from
# `plyform fit` on the bundled rotation-bending fixtures (its JSON), then the layups
# [0/90]s and [45/0/-45] with each law (scripts/ud_hemisphere.py writes the
# cases), JOBS runs at a time on one thread each, nice -n NICE, and the report
# (scripts/ud_hemisphere_report.py: the table and the gnuplot figures).
#   usage: scripts/study_ud_hemisphere.sh BUILD OUT   (N, DT, RAMP, START,
#   HOLDER_MASS, STROKE, JOBS, LAWS, LAYUPS, NICE from the environment: elements per ply
#   side, mass scaling target in s, the time in s over which the punch's speed and
#   the holder's force rise and how (linear or smooth: ud_hemisphere.py --ramp,
#   --start), the holder's mass in t, the cases' --stroke in mm (default: 37.75 mm
#   of travel whatever the ramp), parallel runs, the laws, the layups (angles:tag),
#   the runs' niceness)
set -e
BUILD=${1:-build}
OUT=${2:-$BUILD/study-ud-hemisphere}
N=${N:-16}
# Quasi-static (docs/forming.md, UD stacks: ALLKE / ALLIE < 0.1 from 4 mm): the
# runs before took DT=4e-5 RAMP=0.01 START=linear HOLDER_MASS=1, whose 1 t holder
# bounced on the flange (its force 12-309 N about the 100 N applied). DT 1e-5, not
# 2e-5: at 2e-5 the [45/0/-45] wrinkle pattern is not converged in the mass scaling
# (GM's fields at 27.7 mm correlate 0.69 with DT 1e-5's, 1e-5's 0.98 with 5e-6's).
DT=${DT:-1e-5}
RAMP=${RAMP:-0.1}
START=${START:-smooth}
HOLDER_MASS=${HOLDER_MASS:-1e-3}
# the ramp travels speed x RAMP / 2 less than --stroke (50 mm/s)
STROKE=${STROKE:-$(awk -v r="$RAMP" 'BEGIN { print 37.75 + 25 * r }')}
JOBS=${JOBS:-2}
LAWS=${LAWS:-"GM EB EI VK"}
LAYUPS=${LAYUPS:-"0,90,90,0:090s 45,0,-45:45045"}
NICE=${NICE:-5}
PF=${PF:-$BUILD/plyform}     # PF: another binary (the study of a fixed commit)
mkdir -p "$OUT/fit"

# The props: each law's `plyform fit` run, rerun every time (seconds of CPU),
# its JSON read by ud_hemisphere.py, so the cases carry what the fits give now.
case_of() {
    case $1 in GM) echo maxwell_sinh ;; VK) echo vk ;; EB) echo elastic ;;
        EI) echo elastic_initial ;; *) echo "unknown law $1" >&2; exit 2 ;; esac
}
for law in $LAWS; do
    f=$(case_of "$law")
    nice -n 5 "$PF" fit "fixtures/cases/fit_${f}_rotation_bending.inp" -q \
        --json "$OUT/fit/$f.json" > "$OUT/fit/$f.log" 2>&1
    for lay in $LAYUPS; do
        python3 scripts/ud_hemisphere.py --n "$N" --layup "${lay%%:*}" --law "$law" \
            --stroke "$STROKE" --dt "$DT" --ramp "$RAMP" --start "$START" --frames 16 \
            --rows 380 --holder-mass "$HOLDER_MASS" \
            --fit "$OUT/fit/$f.json" > "$OUT/ud_${lay##*:}_$law.inp"
        echo "$OUT/ud_${lay##*:}_$law.inp"
    done
done > "$OUT/runs.txt"

# Each run, in the order of LAWS: its CPU time (user + sys), wall time and the
# load at its start (.time), what it ran (.tree: the binary and its checksum;
# the commit, the sources changed against it and their diff's checksum at the
# run's start, the binary's sources only if it was built from them; the start).
xargs -P "$JOBS" -I{} sh -c '
    c={}; n=$(basename "$c" .inp); d=$(dirname "$c")
    load=$(cut -d" " -f1 /proc/loadavg)
    { echo '"$PF"' $(sha1sum '"$PF"' | cut -c1-12); git rev-parse --short HEAD;
      git status --porcelain -- core laws vugens driver | tr "\n" " "; echo;
      git diff HEAD -- core laws vugens driver | sha1sum | cut -c1-12; date -u +%H:%M; } > "$d/$n.tree" 2>/dev/null
    /usr/bin/time -f "%U %S %e" -o "$d/$n.time" nice -n '"$NICE"' '"$PF"' form "$c" -o "$d/$n" -q \
        > "$d/$n.log" 2>&1 || true
    echo "$load" >> "$d/$n.time"' < "$OUT/runs.txt"
python3 scripts/ud_hemisphere_report.py "$OUT"
