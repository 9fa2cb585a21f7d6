#!/bin/sh
# make study-hemisphere: the woven-hemisphere study's variations of
# docs/forming.md ("The study's variations"), each run of `plyform form` with
# the figures scripts/hemisphere_report.py prints (energies, shear per
# quadrant and diagonal, punch force, holder rise) and its CPU time:
#   fine      the 50 x 50 fixture (hemisphere_woven.inp, two threads; the
#             longest, 15 min of CPU or more)
#   quarter   the base quarter (hemisphere_woven_quarter.inp)
#   asym      two holder segments, 100 N on the quadrants x y >= 0, 1000 N on
#             x y <= 0 (hemisphere_woven_asym.inp); asym10 (10 and 90 N) and
#             asym0 (0 and 100 N) change only its *CLOAD
#   d45       the yarns at +-45 deg to the blank's edges on a yarn-aligned
#             mesh (hemisphere_woven_45_quarter.inp)
#   shell     the quarter with S4R shells overlaid (hemisphere_woven_shell_quarter.inp);
#             shell100 with a hundredth of its bending stiffness
#   userlib   the quarter with a user's woven VUMAT (fixtures/users/vumat_woven.f,
#             plyform build-user) through --lib
#   meshN     the quarter on N x N elements (hemisphere_woven_quarter_mesh.sh N;
#             mesh12 is the quarter's own mesh), for the punch force against the
#             mesh: the series mesh6 .. mesh36 is printed last with its orders
#             (hemisphere_report.py --series)
# Each run is named after its case file (the fixture's, or for a derived case
# the fixture's with the change, e.g. hemisphere_woven_asym_10_90), which the
# pictures' titles show; the asymmetric holder's map is copied to
# docs/img/hemisphere_asym_shear.png.
# JOBS runs at a time (default 2), one thread each, nice -n 5; RUNS picks some.
#   usage: scripts/study_hemisphere.sh BUILD OUT
set -e
BUILD=${1:-build}
OUT=${2:-$BUILD/study-hemisphere}
JOBS=${JOBS:-2}
MESHES="mesh6 mesh8 mesh12 mesh16 mesh18 mesh24 mesh36"
RUNS=${RUNS:-"fine quarter asym asym10 asym0 d45 shell shell100 userlib $MESHES"}
PF=$BUILD/plyform
F=fixtures/forming
mkdir -p "$OUT"

# case NAME: the case file of run NAME (written into OUT when derived).
case_of() {
    case $1 in
    fine) echo $F/hemisphere_woven.inp ;;
    quarter | userlib) echo $F/hemisphere_woven_quarter.inp ;;
    asym) echo $F/hemisphere_woven_asym.inp ;;
    asym10 | asym0)
        a=10 b=90
        [ "$1" = asym0 ] && a=0 b=100
        sed -e "s/^ HOLDER_A, 3, -100\.$/ HOLDER_A, 3, -$a./" \
            -e "s/^ HOLDER_B, 3, -1000\.$/ HOLDER_B, 3, -$b./" \
            -e "s/100 N on A, 1000 N on B/$a N on A, $b N on B/" \
            $F/hemisphere_woven_asym.inp > "$OUT/hemisphere_woven_asym_${a}_$b.inp"
        echo "$OUT/hemisphere_woven_asym_${a}_$b.inp" ;;
    d45) echo $F/hemisphere_woven_45_quarter.inp ;;
    shell) echo $F/hemisphere_woven_shell_quarter.inp ;;
    shell100)
        sed "s/^ 1.2, 0., 0., 90., 1., 1., 0., 827.78$/ 1.2, 0., 0., 90., 1., 1., 0., 8.2778/" \
            $F/hemisphere_woven_shell_quarter.inp > "$OUT/hemisphere_woven_shell_quarter_b100.inp"
        echo "$OUT/hemisphere_woven_shell_quarter_b100.inp" ;;
    mesh*)
        sh $F/hemisphere_woven_quarter_mesh.sh "${1#mesh}" > "$OUT/hemisphere_woven_quarter_${1#mesh}.inp"
        echo "$OUT/hemisphere_woven_quarter_${1#mesh}.inp" ;;
    esac
}

run() {
    opts="--threads 1"
    [ "$1" = fine ] && opts="--threads 2"
    [ "$1" = userlib ] && opts="$opts --lib $OUT/libvumat_woven.so"
    inp=$(case_of "$1")
    # shellcheck disable=SC2086
    /usr/bin/time -f "$1: %U s user, %S s system, %e s wall (%P of a core)" \
        nice -n 5 "$PF" form "$inp" -o "$OUT/$1" $opts -q > "$OUT/$1.log" 2>&1
    python3 scripts/hemisphere_report.py "$OUT/$1" > "$OUT/$1.txt"
    tail -1 "$OUT/$1.log" >> "$OUT/$1.txt"
}

case " $RUNS " in *" userlib "*)
    "$PF" build-user fixtures/users/vumat_woven.f -o "$OUT/libvumat_woven.so" ;;
esac
n=0
for r in $RUNS; do
    run "$r" &
    n=$((n + 1))
    if [ "$n" -ge "$JOBS" ]; then wait; n=0; fi
done
wait
for r in $RUNS; do cat "$OUT/$r.txt"; done
ran=""
for m in $MESHES; do
    case " $RUNS " in *" $m "*) ran="$ran $OUT/$m" ;; esac
done
# shellcheck disable=SC2086
[ -n "$ran" ] && python3 scripts/hemisphere_report.py --series $ran
case " $RUNS " in *" asym "*)
    cp "$OUT/asym/hemisphere_woven_asym_shear.png" docs/img/hemisphere_asym_shear.png ;;
esac
echo "machine load (uptime): $(uptime)"
