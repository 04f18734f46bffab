#!/usr/bin/env bash
# Two builds of demRun timed on the same settled beds, runs alternating: is a change free?
#
#   bench/run_ab_compare.sh OLD_DEMRUN NEW_DEMRUN [N]
#
# Beds (N particles, default 30000 dense / 1000 shaped):
#   dense  the LIGGGHTS comparison's dense bed (bench/gen_bench.py --bench dense): N spheres of
#          4 mm settled for SETTLE_STEPS steps, then TIMED_STEPS steps timed from its restart;
#   shape  run_shape_bed.sh's bed of superquadrics (m = 4, 1 : 0.7 : 0.5), 1000 grains poured
#          and settled, then TIMED steps timed from its restart.
# Each bed is settled once by NEW; the timed phase then runs from a fresh copy of that restart
# with OLD, NEW, OLD, NEW, ... (REPEAT of each, single thread), and the restart files the two
# write are compared byte for byte. Prints the fastest wall time of each and the ratio.
# Environment (defaults): WORK=/tmp/demfoam_ab  REPEAT=3  SETTLE_STEPS=3000  TIMED_STEPS=3000
#   TIMED=3000 (shape bed)  BEDS="dense shape"
set -euo pipefail
OLD=$(readlink -f "$1")
NEW=$(readlink -f "$2")
N=${3:-30000}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
WORK=${WORK:-/tmp/demfoam_ab}
REPEAT=${REPEAT:-3}
SETTLE_STEPS=${SETTLE_STEPS:-3000}
TIMED_STEPS=${TIMED_STEPS:-3000}
TIMED=${TIMED:-3000}
BEDS=${BEDS:-"dense shape"}
export OMP_NUM_THREADS=1
mkdir -p "$WORK"

wall() { awk '/wall time/ {print $3}' "$1"; }

# time_bed NAME SETTLED_DIR: the timed phase from SETTLED_DIR (a case whose restart/latest is
# the settled state and whose dem.yaml ends the timed phase), alternating the two builds
time_bed() {
    local name=$1 base=$2 r b
    for ((r = 1; r <= REPEAT; ++r)); do
        for b in old new; do
            local exe=$OLD
            [[ $b == new ]] && exe=$NEW
            local d=$WORK/$name.$b.$r
            rm -rf "$d" && cp -r "$base" "$d"
            "$exe" "$d" -threads 1 -restart > "$d/timed.log" 2>&1 || { cat "$d/timed.log"; exit 1; }
            echo "$name $b $r $(wall "$d/timed.log")" | tee -a "$WORK/times.txt"
        done
    done
    local same=yes
    for ((r = 1; r <= REPEAT; ++r)); do
        cmp -s "$WORK/$name.old.$r/restart/$(cat "$WORK/$name.old.$r/restart/latest")" \
            "$WORK/$name.new.$r/restart/$(cat "$WORK/$name.new.$r/restart/latest")" || same=no
    done
    python3 - "$WORK/times.txt" "$name" "$same" <<'EOF'
import sys
rows = [l.split() for l in open(sys.argv[1]) if l.split()[0] == sys.argv[2]]
best = {b: min(float(r[3]) for r in rows if r[1] == b) for b in ("old", "new")}
print(f"{sys.argv[2]}: old {best['old']:.3f} s, new {best['new']:.3f} s, new/old "
      f"{best['new'] / best['old']:.4f} (fastest of each); restarts identical: {sys.argv[3]}")
EOF
}

: > "$WORK/times.txt"
for bed in $BEDS; do
    case $bed in
    dense)
        dir=$WORK/dense_base
        rm -rf "$dir" && python3 "$HERE/gen_bench.py" --bench dense --n "$N" --out "$dir" \
            --settle-steps "$SETTLE_STEPS" --timed-steps "$TIMED_STEPS" > "$WORK/dense.problem.log"
        "$NEW" "$dir/dem" -threads 1 > "$dir/dem/settle.log" 2>&1 || { cat "$dir/dem/settle.log"; exit 1; }
        cp "$dir/dem/dem.timed.yaml" "$dir/dem/dem.yaml"
        time_bed dense "$dir/dem"
        ;;
    shape)
        dir=$WORK/shape_base
        rm -rf "$dir" && mkdir -p "$dir"
        # the bed of bench/run_shape_bed.sh: settled for 0.35 s, then TIMED steps
        sed -e "s|@END_TIME@|0.35|; s|timeStep: @DT@|stepsPerCollision: 20|; s|@N@|1000|" \
            -e "s|@LOG_INTERVAL@|0.05|" \
            -e "s|^@SHAPE@|      shape: {type: superquadric, exponent: 4, aspectRatioB: 0.7, aspectRatioC: 0.5}|" \
            "$HERE/dem/shape_bed.yaml.in" > "$dir/dem.yaml"
        "$NEW" "$dir" -threads 1 > "$dir/settle.log" 2>&1 || { cat "$dir/settle.log"; exit 1; }
        dt=$(awk '/^dt / {print $2}' "$dir/settle.log")
        end=$(python3 -c "print(0.35 + $TIMED * $dt)")
        sed -i "s|endTime: 0.35|endTime: $end|" "$dir/dem.yaml"
        grep -q "endTime: $end" "$dir/dem.yaml" || { echo "cannot set the timed phase's end"; exit 1; }
        time_bed shape "$dir"
        ;;
    esac
done
