#!/usr/bin/env bash
# Rotating drum, DEMFoam vs LIGGGHTS 3.8.0 on the identical problem (issue 21), single-threaded.
#
#   bench/run_drum_compare.sh [STEPS]              STEPS default 80000
#
# The problem (all of it in bench/gen_drum.py, printed into $WORK/problem.txt): a drum of
# R = 0.1 m, L = 0.05 m, axis +y, closed by end caps, as a 96-segment STL that both codes read,
# turning at 30 rpm about +y; 13,080 spheres of 3 mm (density 2500) start at rest on a simple-cubic
# lattice in its lower part, the same positions for both; linear spring-dashpot with kn = kt = 1e4
# N/m, absolute dashpots Cn = Ct = 0.1812 N s/m (DEMFoam: the restitution and tangential damping
# ratio that give them, per pair kind), friction 0.5, dt = 5e-6 s, skin 0.6 mm. STEPS = 80000 is
# 0.4 s of drum time, 0.2 turns.
#
# What it does
#   1. Writes the problem with bench/gen_drum.py into $WORK (files listed in its header).
#   2. The equal-physics check (not timed): both codes run CHECK_STEPS steps from the identical
#      start, writing the kinetic energy every CHECK_EVERY steps (LIGGGHTS thermo, DEMFoam
#      snapshots); the grains fall, touch the shell and each other, and the two codes' kinetic
#      energies must agree closely.
#      Then bench/drum_pair_check.py (PAIR_CHECK=1): eight single collisions (grain-grain and
#      grain-wall: head-on, oblique, oblique without sliding, on the turning drum) in both codes,
#      from the same numbers.
#   3. The timed runs, REPEAT times, alternating: LIGGGHTS `run STEPS` in one process (time = its
#      "Loop time": the step loop, including the thermo output every SAMPLE steps, no setup, no
#      input reading); then `demRun dem -threads THREADS` (time = the "wall time" demRun prints:
#      the step loop, including the snapshots every SAMPLE steps (13,080 particles, a few ms
#      each) and the final snapshot and restart write; no case reading). Both run all STEPS from
#      the start, the fall included. Neither has any other output during the run: no dumps, no
#      DEMFoam function objects (an `energy` function would switch on the energy books, which
#      LIGGGHTS does not keep).
#   4. The samples: every SAMPLE steps, the angle of the charge's centre of mass from the downward
#      vertical (degrees, positive in the direction of rotation) and the total (translational +
#      rotational) kinetic energy; LIGGGHTS from thermo (compute com, ke, erotate/sphere), DEMFoam
#      from its snapshots. bench/drum_analysis.py prints both per sample and their mean and
#      standard deviation over the samples at or after WARMUP.
#   5. Prints (and writes to $WORK/results.txt) the time, steps/s and particle-steps/s of both
#      (fastest and median of the repeats), the ratio DEMFoam/LIGGGHTS of the speeds, the peak RSS
#      of each (/usr/bin/time -v), how many cores other processes used meanwhile (/proc/stat),
#      the damping that demRun computed against LIGGGHTS' numbers, the check table, the samples
#      and the contact counts at the end.
#
# Environment (defaults):
#   WORK=/tmp/demfoam_drum_bench  SAMPLE=10000  WARMUP=STEPS/2  REPEAT=1
#   CHECK_STEPS=2000 (0: no check)  CHECK_EVERY=100  PAIR_CHECK=1 (0: no single collisions)
#   THREADS=1        demRun -threads (OMP_NUM_THREADS is set to it)
#   LIGGGHTS_NP=1    MPI ranks of LIGGGHTS; > 1 runs mpirun --allow-run-as-root --oversubscribe -np N
#                    (peak RSS is then that of the largest rank)
#   WALL=mesh        mesh: DEMFoam reads the STL, as LIGGGHTS; cylinder: DEMFoam's analytic capped
#                    cylinder instead (what the mesh costs; LIGGGHTS keeps the STL)
#   TANGENTIAL=      when set, DEMFoam's two linearSpringDashpot interactions get
#                    `tangentialCap: $TANGENTIAL` (e.g. springOnly, LIGGGHTS' cap, in builds that
#                    have the key); when empty the key is left out (DEMFoam's own law)
#   DEMRUN=<repo>/build/demCore/demRun  LIGGGHTS=liggghts  PYTHON=/usr/bin/python3 (numpy, h5py)
#   LOAD_MAX_CPU=20  LOAD_POLL=120  LOAD_WAIT=1800  SKIP_LOAD_CHECK=0: before measuring, wait until
#                    no other process uses more than LOAD_MAX_CPU % of a core (as run_liggghts_compare.sh)
# Needs: liggghts (apt-get install liggghts), /usr/bin/time (apt-get install time), python3 with
# numpy and h5py (apt-get install python3-h5py).
set -euo pipefail

STEPS=${1:-80000}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/.." && pwd)
WORK=${WORK:-/tmp/demfoam_drum_bench}
SAMPLE=${SAMPLE:-10000}
WARMUP=${WARMUP:-$((STEPS / 2))}
REPEAT=${REPEAT:-1}
CHECK_STEPS=${CHECK_STEPS:-2000}
CHECK_EVERY=${CHECK_EVERY:-100}
PAIR_CHECK=${PAIR_CHECK:-1}
THREADS=${THREADS:-1}
LIGGGHTS_NP=${LIGGGHTS_NP:-1}
WALL=${WALL:-mesh}
TANGENTIAL=${TANGENTIAL:-}
DEMRUN=${DEMRUN:-$ROOT/build/demCore/demRun}
LIGGGHTS=${LIGGGHTS:-liggghts}
PYTHON=${PYTHON:-/usr/bin/python3}
LOAD_MAX_CPU=${LOAD_MAX_CPU:-20}
LOAD_POLL=${LOAD_POLL:-120}
LOAD_WAIT=${LOAD_WAIT:-1800}
export OMP_NUM_THREADS=$THREADS
# quiet MPI singleton start-up as root in a container
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none

die() { echo "run_drum_compare: $*" >&2; exit 1; }
isint() { [[ $1 =~ ^[0-9]+$ ]]; }
isint "$STEPS" && (( STEPS >= 1 )) || die "STEPS must be an integer >= 1 (got '$STEPS')"
isint "$SAMPLE" && (( SAMPLE >= 1 )) || die "SAMPLE must be an integer >= 1 (got '$SAMPLE')"
isint "$WARMUP" && (( WARMUP <= STEPS )) || die "WARMUP must be an integer in [0, STEPS] (got '$WARMUP')"
isint "$REPEAT" && (( REPEAT >= 1 )) || die "REPEAT must be an integer >= 1 (got '$REPEAT')"
isint "$CHECK_STEPS" || die "CHECK_STEPS must be an integer >= 0 (got '$CHECK_STEPS')"
isint "$CHECK_EVERY" && (( CHECK_EVERY >= 1 )) || die "CHECK_EVERY must be an integer >= 1"
isint "$THREADS" && (( THREADS >= 1 )) || die "THREADS must be an integer >= 1 (got '$THREADS')"
isint "$LIGGGHTS_NP" && (( LIGGGHTS_NP >= 1 )) || die "LIGGGHTS_NP must be an integer >= 1"
[[ $WALL == mesh || $WALL == cylinder ]] || die "WALL must be mesh or cylinder (got '$WALL')"
command -v "$LIGGGHTS" >/dev/null || die "no '$LIGGGHTS' executable (apt-get install -y liggghts)"
[[ -x /usr/bin/time ]] || die "no /usr/bin/time (apt-get install -y time)"
"$PYTHON" -c 'import numpy, h5py' 2>/dev/null || die "$PYTHON lacks numpy or h5py (apt-get install -y python3-h5py)"
if (( LIGGGHTS_NP > 1 )); then
    command -v mpirun >/dev/null || die "LIGGGHTS_NP=$LIGGGHTS_NP needs mpirun"
    LIG_CMD=(mpirun --allow-run-as-root --oversubscribe -np "$LIGGGHTS_NP" "$LIGGGHTS")
else
    LIG_CMD=("$LIGGGHTS")
fi
# build if needed, wait for an idle machine, and the measuring helpers (bench/measure.sh)
source "$HERE/measure.sh"
ensure_demrun
wait_for_idle

mkdir -p "$WORK"
echo "== rotating drum, $STEPS steps (samples every $SAMPLE from step $WARMUP), wall $WALL${TANGENTIAL:+, tangentialCap $TANGENTIAL}, $REPEAT repeat(s), in $WORK"
REV="$(cd "$ROOT" && git rev-parse --short HEAD 2>/dev/null || echo '?')$(cd "$ROOT" && git diff --quiet 2>/dev/null || echo ', dirty tree')"
if [[ $DEMRUN == "$ROOT/build/demCore/demRun" ]]; then
    echo "   DEMFoam: $DEMRUN -threads $THREADS (repository at $REV)"
else
    echo "   DEMFoam: $DEMRUN -threads $THREADS (DEMRUN override; the repository is at $REV)"
fi
echo "   LIGGGHTS: $(command -v "$LIGGGHTS") ($(dpkg-query -W -f='${Version}' liggghts 2>/dev/null || echo '?')), $LIGGGHTS_NP rank(s)"
echo "   CPU: $(awk -F: '/model name/ {print $2; exit}' /proc/cpuinfo | sed 's/^ //'), $(getconf _NPROCESSORS_ONLN) cores"

GEN_ARGS=(--out "$WORK" --steps "$STEPS" --sample "$SAMPLE" --warmup "$WARMUP"
          --check-steps "$CHECK_STEPS" --check-every "$CHECK_EVERY" --wall "$WALL")
[[ -n $TANGENTIAL ]] && GEN_ARGS+=(--tangential-cap "$TANGENTIAL")
"$PYTHON" "$HERE/gen_drum.py" "${GEN_ARGS[@]}" > "$WORK/problem.log" || die "gen_drum.py failed (see $WORK/problem.log)"
LIG=$WORK/liggghts DEM=$WORK/dem CHK=$WORK/check

# --- the equal-physics check ------------------------------------------------------------------
if (( CHECK_STEPS > 0 )); then
    echo "-- check run: $CHECK_STEPS steps of both codes from the identical start"
    ( cd "$CHK" && "$DEMRUN" . -threads "$THREADS" > run.log 2>&1 ) || die "demRun check run failed: $CHK/run.log"
    ( cd "$LIG" && "${LIG_CMD[@]}" -in in.drum -var params check.in -log log.check -echo none -nocite \
          > screen.check.txt 2>&1 ) || die "LIGGGHTS check run failed: $LIG/screen.check.txt"
    grep -q '^ERROR' "$LIG/screen.check.txt" && die "LIGGGHTS error: $LIG/screen.check.txt"
fi

rm -f "$WORK/pair.txt"
if [[ $PAIR_CHECK == 1 ]]; then
    echo "-- single collisions (bench/drum_pair_check.py)"
    PAIR_ARGS=(--out "$WORK/pair" --demrun "$DEMRUN" --liggghts "$LIGGGHTS")
    [[ -n $TANGENTIAL ]] && PAIR_ARGS+=(--tangential-cap "$TANGENTIAL")
    "$PYTHON" "$HERE/drum_pair_check.py" "${PAIR_ARGS[@]}" > "$WORK/pair.txt" 2>&1 ||
        die "drum_pair_check.py failed: $WORK/pair.txt"
fi

# --- the timed runs ---------------------------------------------------------------------------
LIG_T=""; DEM_T=""; LOADS=""; LIG_RSS=0; DEM_RSS=0
for ((r = 1; r <= REPEAT; r++)); do
    echo "-- timed run $r/$REPEAT: LIGGGHTS"
    a=$(stat_now)
    ( cd "$LIG" && /usr/bin/time -v -o time.$r.txt "${LIG_CMD[@]}" -in in.drum -log log.liggghts \
          -echo none -nocite > screen.$r.txt 2>&1 ) || die "LIGGGHTS failed: $LIG/screen.$r.txt"
    b=$(stat_now)
    grep -q '^ERROR' "$LIG/screen.$r.txt" && die "LIGGGHTS error: $LIG/screen.$r.txt"
    lt=$(loop_time "$LIG/screen.$r.txt"); [[ -n $lt ]] || die "no 'Loop time' in $LIG/screen.$r.txt"
    LIG_T+="$lt "; LOADS+="L$r:$(other_load "$a" "$b" "$LIG/time.$r.txt" | tr ' ' '/') "
    x=$(rss_kb "$LIG/time.$r.txt"); (( x > LIG_RSS )) && LIG_RSS=$x
    cp "$LIG/screen.$r.txt" "$LIG/screen.txt"

    echo "-- timed run $r/$REPEAT: DEMFoam"
    a=$(stat_now)
    ( cd "$DEM" && /usr/bin/time -v -o time.$r.txt "$DEMRUN" . -threads "$THREADS" > run.$r.log 2>&1 ) ||
        die "demRun failed: see $DEM/run.$r.log"
    b=$(stat_now)
    dt_=$(awk '/wall time/ {print $3}' "$DEM/run.$r.log"); [[ -n $dt_ ]] || die "no 'wall time' in $DEM/run.$r.log"
    DEM_T+="$dt_ "; LOADS+="D$r:$(other_load "$a" "$b" "$DEM/time.$r.txt" | tr ' ' '/') "
    x=$(rss_kb "$DEM/time.$r.txt"); (( x > DEM_RSS )) && DEM_RSS=$x
    cp "$DEM/run.$r.log" "$DEM/run.log"
done

{
    cat "$WORK/problem.log"
    "$PYTHON" - "$STEPS" "$LIG_T" "$DEM_T" "$LIG_RSS" "$DEM_RSS" "$LOADS" "$THREADS" "$LIGGGHTS_NP" "$WORK/problem.json" <<'EOF'
import json, statistics, sys
a = sys.argv[1:]
steps = int(a[0]); n = json.load(open(a[8]))["n"]
lt, dtm = ([float(x) for x in s.split()] for s in a[1:3])
lr, dr = float(a[3]), float(a[4])
loads, threads, np_ = a[5], a[6], a[7]
print("\ntimed run: %d steps from the start, samples included (see the script's header)" % steps)
print("code                    min (s)  median (s)  steps/s (min)  particle-steps/s (min)  all runs (s)")
for name, ts in (("LIGGGHTS, %s rank(s)" % np_, lt), ("DEMFoam, %s thread(s)" % threads, dtm)):
    print("%-22s %9.3f %10.3f %13.1f %20.4g   %s" % (name, min(ts), statistics.median(ts),
          steps / min(ts), n * steps / min(ts), " ".join("%.3f" % t for t in ts)))
print("ratio DEMFoam/LIGGGHTS (steps/s): %.3f from the fastest runs, %.3f from the medians"
      % (min(lt) / min(dtm), statistics.median(lt) / statistics.median(dtm)))
print("other load per measured process, in cores: busy with other work / hypervisor steal")
print("  (L = LIGGGHTS, D = DEMFoam; ~0/0 = a quiet machine)  " + loads)
print("peak RSS: LIGGGHTS %.1f MiB, DEMFoam %.1f MiB" % (lr / 1024, dr / 1024))
EOF
    echo
    "$PYTHON" "$HERE/drum_analysis.py" "$WORK"
    if [[ -f $WORK/pair.txt ]]; then echo; cat "$WORK/pair.txt"; fi
} | tee "$WORK/results.txt"
