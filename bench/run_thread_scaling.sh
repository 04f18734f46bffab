#!/usr/bin/env bash
# OpenMP scaling of demRun on a settled bed of the LIGGGHTS comparison (issue 3: 2 threads at
# least 1.7x one thread on benchmark 1).
#
#   bench/run_thread_scaling.sh [DIR] [THREADS...]
#
# DIR (default /tmp/demfoam_liggghts_bench/dense_30000/dem) is the DEMFoam side of a finished
# run_liggghts_compare.sh run: its settle restart (step SETTLE_STEPS) is the start of every timed
# run here. Each run is `demRun . -threads T -restart` for the comparison's timed steps, in a
# scratch copy, the thread counts alternating, REPEAT (default 3) times. Prints particle-steps/s
# of each run, the speed-up of each thread count's fastest run over the first count's fastest,
# and the median over the repeats of the speed-up within a repeat (runs next to each other in
# time share the machine's state, which on a shared virtual machine drifts by tens of per cent).
# Environment: DEMRUN (default <repo>/build/demCore/demRun), REPEAT, SETTLE_STEPS (5000).
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/.." && pwd)
DIR=${1:-/tmp/demfoam_liggghts_bench/dense_30000/dem}
shift || true
THREADS=("$@")
[[ ${#THREADS[@]} -gt 0 ]] || THREADS=(1 2)
DEMRUN=${DEMRUN:-$ROOT/build/demCore/demRun}
REPEAT=${REPEAT:-3}
SETTLE_STEPS=${SETTLE_STEPS:-5000}

die() { echo "run_thread_scaling: $*" >&2; exit 1; }
[[ -x $DEMRUN ]] || die "no demRun at $DEMRUN (set DEMRUN)"
[[ -f $DIR/dem.timed.yaml ]] || die "$DIR has no dem.timed.yaml: run bench/run_liggghts_compare.sh first"
START=$(printf 'restart_%010d.bin' "$SETTLE_STEPS")
[[ -f $DIR/restart/$START ]] || die "no settle restart $DIR/restart/$START"

WORK=$(mktemp -d /tmp/demfoam_threads.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
cp "$DIR/dem.timed.yaml" "$WORK/dem.yaml"
cp "$DIR/particles.txt" "$WORK/" 2>/dev/null || true

declare -A BEST ALL
for ((r = 1; r <= REPEAT; r++)); do
    for t in "${THREADS[@]}"; do
        rm -rf "$WORK/restart" "$WORK/particles" "$WORK/postProcessing"
        mkdir -p "$WORK/restart"
        cp "$DIR/restart/$START" "$WORK/restart/"
        echo "$START" > "$WORK/restart/latest"
        ( cd "$WORK" && OMP_NUM_THREADS=$t "$DEMRUN" . -threads "$t" -restart > "run.$t.$r.log" 2>&1 ) ||
            { tail -n 20 "$WORK/run.$t.$r.log" >&2; die "demRun failed (its log above; the scratch copy is removed)"; }
        ps=$(awk '/wall time/ {gsub(/[(,]/, ""); print $7}' "$WORK/run.$t.$r.log")
        [[ -n $ps ]] || die "no 'wall time' in $WORK/run.$t.$r.log"
        ALL[$t]+="$ps "
        if [[ -z ${BEST[$t]:-} ]] || awk -v a="$ps" -v b="${BEST[$t]}" 'BEGIN {exit !(a > b)}'; then
            BEST[$t]=$ps
        fi
    done
done

echo "demRun: $DEMRUN"
echo "bed: $DIR (timed phase from step $SETTLE_STEPS), $REPEAT run(s) per thread count"
printf '%8s  %-44s  %-18s  %s\n' threads "particle-steps/s (each run)" "speed-up (fastest)" \
    "speed-up (median of repeats)"
for t in "${THREADS[@]}"; do
    paired=$(awk -v a="${ALL[$t]}" -v b="${ALL[${THREADS[0]}]}" 'BEGIN {
        n = split(a, x, " "); split(b, y, " ")
        for (i = 1; i <= n; ++i) r[i] = x[i] / y[i]
        for (i = 1; i <= n; ++i) for (j = i + 1; j <= n; ++j) if (r[j] < r[i]) { s = r[i]; r[i] = r[j]; r[j] = s }
        print (n % 2) ? r[(n + 1) / 2] : 0.5 * (r[n / 2] + r[n / 2 + 1]) }')
    printf '%8s  %-44s  %-18.2f  %.2f\n' "$t" "${ALL[$t]}" \
        "$(awk -v a="${BEST[$t]}" -v b="${BEST[${THREADS[0]}]}" 'BEGIN {print a / b}')" "$paired"
done
