#!/usr/bin/env bash
# Mesh-heavy cases, one demRun build against another (issue 21): the ball mill (a generated
# mill with lifters, ~10^4 small triangles), the hopper (a generated flat-walled silo with a
# conical outlet: long thin triangles) and the vibrating screen (a deck of many apertures on a
# vibrating rigid motion), each shortened to T simulated seconds, without function objects.
#
#   bench/run_mesh_cases.sh OLD_DEMRUN NEW_DEMRUN [T]          T default 0.5
#
# Runs each case with both builds alternating, REPEAT times (default 2), THREADS threads
# (default 1), and prints demRun's wall time of each run (the step loop and the final writes),
# the speed-up of the fastest runs, and whether the outputs of the last runs are identical to
# the bit (tools/compareOutputs.py, needs /usr/bin/python3 with h5py). Work in $WORK (default
# /tmp/demfoam_mesh_cases).
set -euo pipefail
OLD=$1 NEW=$2 T=${3:-0.5}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/.." && pwd)
WORK=${WORK:-/tmp/demfoam_mesh_cases}
REPEAT=${REPEAT:-2}
THREADS=${THREADS:-1}
export OMP_NUM_THREADS=$THREADS
rm -rf "$WORK"
mkdir -p "$WORK"
printf "%-16s %-6s %s\n" case build "wall time (s) of each run"
for c in ballMill hopper vibratingScreen; do
    for b in old new; do
        mkdir -p "$WORK/$b"
        cp -r "$ROOT/tutorials/dry/$c" "$WORK/$b/$c"
        sed -i "s/^\(  endTime:\).*/\1 $T/" "$WORK/$b/$c/dem.yaml"
        sed -i '/^functions:/,/^[a-z]/{/^functions:/d;/^  /d}' "$WORK/$b/$c/dem.yaml"
    done
    declare -A best=()
    declare -A all=()
    for r in $(seq "$REPEAT"); do
        for b in old new; do
            bin=$OLD
            [[ $b == new ]] && bin=$NEW
            rm -rf "$WORK/$b/$c/particles" "$WORK/$b/$c/restart" "$WORK/$b/$c/postProcessing"
            s=$(cd "$WORK/$b/$c" && "$bin" . --threads "$THREADS" | awk '/wall time/ {print $3}')
            all[$b]="${all[$b]:-} $s"
            if [[ -z ${best[$b]:-} ]] || awk -v a="$s" -v b="${best[$b]}" 'BEGIN {exit !(a < b)}'; then
                best[$b]=$s
            fi
        done
    done
    for b in old new; do printf "%-16s %-6s %s\n" "$c" "$b" "${all[$b]}"; done
    same=$( { /usr/bin/python3 "$ROOT/tools/compareOutputs.py" "$WORK/old/$c" "$WORK/new/$c" || true; } | tail -1)
    awk -v c="$c" -v o="${best[old]}" -v n="${best[new]}" -v s="$same" \
        'BEGIN {printf "%-16s speed-up %.2fx (fastest runs); outputs: %s\n", c, o / n, s}'
    unset best all
done
