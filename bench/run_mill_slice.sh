#!/usr/bin/env bash
# A slice of a mill with a million spheres (bench/gen_mill_slice.py): demRun's time per step and
# memory per particle at industrial size (issue 21).
#
#   bench/run_mill_slice.sh [COUNT] [STEPS]        COUNT default 1000000, STEPS default 300
#
# Writes the case into $WORK (default /tmp/demfoam_mill_slice), runs `demRun . --threads
# THREADS` (default 2) under /usr/bin/time -v, and prints demRun's log lines (steps/s of each
# stretch of 100 steps, with its contact count), its wall time (the step loop and the final
# snapshot and restart write; not the case reading nor the lattice's generation) and the peak
# resident set per particle. Needs python3 and /usr/bin/time (apt-get install time).
set -euo pipefail
COUNT=${1:-1000000}
STEPS=${2:-300}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/.." && pwd)
WORK=${WORK:-/tmp/demfoam_mill_slice}
THREADS=${THREADS:-2}
DEMRUN=${DEMRUN:-$ROOT/build/demCore/demRun}
rm -rf "$WORK"
python3 "$HERE/gen_mill_slice.py" --out "$WORK" --count "$COUNT" --steps "$STEPS"
cd "$WORK"
export OMP_NUM_THREADS=$THREADS
/usr/bin/time -v -o time.txt "$DEMRUN" . --threads "$THREADS" > run.log 2>&1 || { tail -20 run.log; exit 1; }
grep -E "^time |wall time" run.log
rss=$(awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); print $2}' time.txt)
echo "peak RSS $((rss / 1024)) MiB, $((rss * 1024 / COUNT)) B per particle ($COUNT spheres, $THREADS threads)"
