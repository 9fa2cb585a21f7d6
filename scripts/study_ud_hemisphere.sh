#!/bin/sh
# make study-ud-hemisphere: the UD-tape hemisphere study of docs/forming.md
# (UD stacks), after Doerr et al. 2017: the bending laws' props from
# `plyform fit` on the bundled rotation-bending fixtures, then the layups
# [0/90]s and [45/0/-45] with each law (scripts/ud_hemisphere.py writes the
# cases), JOBS runs at a time on one thread each, nice -n NICE, and the report
# (scripts/ud_hemisphere_report.py: the table and the gnuplot figures).
#   usage: scripts/study_ud_hemisphere.sh BUILD OUT   (N, STROKE, DT, JOBS, LAWS,
#   NICE from the environment: elements per ply side, punch travel in mm, mass
#   scaling target in s, parallel runs, the laws, the runs' niceness)
set -e
BUILD=${1:-build}
OUT=${2:-$BUILD/study-ud-hemisphere}
N=${N:-16}
STROKE=${STROKE:-38}
DT=${DT:-4e-5}
JOBS=${JOBS:-2}
LAWS=${LAWS:-"GM VK EB EI"}
NICE=${NICE:-5}
PF=$BUILD/plyform
mkdir -p "$OUT/fit"

# The props: one fit per law (its log has "  NAME = value +- sd" lines).
fit() {
    nice -n 5 "$PF" fit "fixtures/cases/fit_$1_rotation_bending.inp" -o "$OUT/fit/$1" \
        > "$OUT/fit/$1.log" 2>&1
}
val() { awk -v k="$2" '$1 == k && $2 == "=" { print $3; exit }' "$OUT/fit/$1.log"; }
if [ ! -s "$OUT/props.txt" ]; then     # fitted once per OUT
    for f in elastic elastic_initial vk maxwell_sinh; do fit $f; done
    echo "--eb $(val elastic E) --ei $(val elastic_initial E) --evk $(val vk E) \
--eta $(val vk eta0) --e0 $(val maxwell_sinh E0) --e1 $(val maxwell_sinh E_1) \
--a1 $(val maxwell_sinh A_1) --m1 $(val maxwell_sinh m_1) --n1 $(val maxwell_sinh n_1)" \
        > "$OUT/props.txt"
fi
PROPS=$(cat "$OUT/props.txt")

for lay in 0,90,90,0:090s 45,0,-45:45045; do
    for law in $LAWS; do
        # shellcheck disable=SC2086
        python3 scripts/ud_hemisphere.py --n "$N" --layup "${lay%%:*}" --law "$law" \
            --stroke "$STROKE" --dt "$DT" --frames 16 --rows 380 --holder-mass 1 $PROPS \
            > "$OUT/ud_${lay##*:}_$law.inp"
    done
done

# Each run: its CPU time (user + sys), wall time and the load at its start.
ls "$OUT"/ud_*.inp | xargs -P "$JOBS" -I{} sh -c '
    c={}; n=$(basename "$c" .inp); d=$(dirname "$c")
    load=$(cut -d" " -f1 /proc/loadavg)
    /usr/bin/time -f "%U %S %e" -o "$d/$n.time" nice -n '"$NICE"' '"$PF"' form "$c" -o "$d/$n" -q \
        > "$d/$n.log" 2>&1 || true
    echo "$load" >> "$d/$n.time"'
python3 scripts/ud_hemisphere_report.py "$OUT" "$STROKE"
