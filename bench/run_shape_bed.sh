#!/usr/bin/env bash
# Cost of a settled bed of superquadrics against the same bed of spheres, per particle-step.
#
#   bench/run_shape_bed.sh [N] [SHAPE]     N default 1000; SHAPE a fill.shape block in flow style,
#                                          default m = 4 with aspect ratios 1 : 0.7 : 0.5 (2:1)
#
# Both beds: N grains of 4 mm volume-equivalent diameter, density 2500, linear spring-dashpot
# kn = 1e5 N/m, e = 0.5, mu = 0.5, poured from a lattice into a 40 x 40 mm box and settled for
# SETTLE seconds; then TIMED steps from the restart, single thread, timed by demRun's "wall time",
# the two beds' timed runs alternating, REPEAT of each, the fastest kept.
# Both use the superquadric bed's time step (t_c/20 with its off-centre collision mass), so they
# solve the same problem. Prints particle-steps/s of each, the ratio, contacts per particle and
# the narrow phase's support evaluations per pair-step, fallbacks and unresolved contacts.
# Environment (defaults): WORK=/tmp/demfoam_shape_bed SETTLE=0.35 TIMED=3000 REPEAT=2
#   DEMRUN=<repo>/build/demCore/demRun
set -euo pipefail
N=${1:-1000}
SHAPE=${2:-"{type: superquadric, exponent: 4, aspectRatioB: 0.7, aspectRatioC: 0.5}"}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/.." && pwd)
WORK=${WORK:-/tmp/demfoam_shape_bed}
SETTLE=${SETTLE:-0.35}
TIMED=${TIMED:-3000}
REPEAT=${REPEAT:-2}
DEMRUN=${DEMRUN:-$ROOT/build/demCore/demRun}
[[ -x $DEMRUN ]] || cmake --build "$ROOT/build" -j2 --target demRun >/dev/null

# the time step of the superquadric bed: t_c / 20 from demRun's own estimate
probe=$WORK/probe
rm -rf "$probe" && mkdir -p "$probe"
sed -e "s|@END_TIME@|1e-9|; s|timeStep: @DT@|stepsPerCollision: 20|; s|@N@|$N|" \
    -e "s|@LOG_INTERVAL@|1|; s|^@SHAPE@|      shape: $SHAPE|" "$HERE/dem/shape_bed.yaml.in" \
    > "$probe/dem.yaml"
"$DEMRUN" "$probe" -threads 1 > "$probe/log" 2>&1 || { cat "$probe/log"; exit 1; }
DT=$(awk '/^dt / {print $2}' "$probe/log")
echo "time step $DT s (t_c/20 of the superquadric bed)"

report() { # dir
    awk '/wall time/ {w=$3} /simulated/ {s=$5} END {print w, s}' "$1/timed.log"
}
declare -A RATE
# both beds settled first, then their timed runs alternate (spheres, shapes, spheres, ...), so
# that a drift of this machine's speed during the run does not favour either bed
for kind in spheres shapes; do
    dir=$WORK/$kind
    rm -rf "$dir" && mkdir -p "$dir"
    shapeLine=""
    [[ $kind == shapes ]] && shapeLine="      shape: $SHAPE"
    make_case() { # endTime logInterval
        sed -e "s|@END_TIME@|$1|; s|@DT@|$DT|; s|@N@|$N|; s|@LOG_INTERVAL@|$2|" \
            -e "s|^@SHAPE@|$shapeLine|" "$HERE/dem/shape_bed.yaml.in"
    }
    make_case "$SETTLE" "$SETTLE" > "$dir/dem.yaml"
    "$DEMRUN" "$dir" -threads 1 > "$dir/settle.log" 2>&1 || { tail "$dir/settle.log"; exit 1; }
    endTimed=$(python3 -c "print($SETTLE + $TIMED * $DT)")
    # one log line, at the end of the timed phase (it gives the contact count)
    make_case "$endTimed" "$(python3 -c "print($TIMED * $DT * 0.999)")" > "$dir/dem.yaml"
done
for ((r = 1; r <= REPEAT; r++)); do
    for kind in spheres shapes; do
        dir=$WORK/$kind
        cp -r "$dir/restart" "$dir/restart.settled" 2>/dev/null || true
        "$DEMRUN" "$dir" -threads 1 -restart > "$dir/timed.log" 2>&1 || { tail "$dir/timed.log"; exit 1; }
        rm -rf "$dir/restart" && mv "$dir/restart.settled" "$dir/restart"
        read -r wall steps < <(report "$dir")
        rate=$(python3 -c "print($N * $steps / $wall)")
        RATE[$kind]=$(python3 -c "print(max(${RATE[$kind]:-0}, $rate))")
        cp "$dir/timed.log" "$dir/timed.$r.log"
    done
done
for kind in spheres shapes; do
    dir=$WORK/$kind
    contacts=$(awk '/^time / {for (k = 1; k <= NF; ++k) if ($k == "contacts") c = $(k + 1)} END {print c}' "$dir/timed.log")
    narrow=$(grep "narrow phase" "$dir/timed.log" || true)
    printf "%-8s %12.0f particle-steps/s  contacts/particle %.2f  %s\n" "$kind" "${RATE[$kind]}" \
        "$(python3 -c "print($contacts / $N)")" "${narrow:+| $narrow}"
done
python3 -c "print('superquadric bed costs %.2fx the sphere bed per particle-step' % (${RATE[spheres]} / ${RATE[shapes]}))"
