#!/usr/bin/env bash
# DEMFoam vs LIGGGHTS 3.8.0 on identical problems, single-threaded.
#
#   bench/run_liggghts_compare.sh [N] [BENCH]        N default 30000, BENCH dense|bidisperse
#
# What it does
#   1. Writes the problem with bench/gen_bench.py (the single source of every number): the same
#      initial particles (jittered BCC lattice), masses, box walls (six unbounded planes), linear
#      spring-dashpot coefficients per pair, time step and neighbour skin for both codes.
#   2. LIGGGHTS: one process, `run SETTLE` then `run TIMED` (bench/liggghts/in.bench). The timed
#      figure is the "Loop time" of the second run (the loop only: no setup, no input reading).
#   3. DEMFoam: `demRun dem -threads 1` for the settle phase (writes a restart at its end), then
#      `demRun dem -threads 1 -restart` with endTime moved on by TIMED steps. The timed figure is
#      the "wall time" demRun prints for the restarted run: the step loop plus the final snapshot
#      and restart write (milliseconds), no case reading, no restart reading.
#      Both codes start the timed phase from their own settled state: they integrate the same
#      equations from the same start, but a granular bed is chaotic, so after the settle they
#      agree statistically (kinetic energy, contacts: printed below), not bit for bit.
#   4. Memory: peak resident set ("Maximum resident set size" of /usr/bin/time -v) of each
#      process; for DEMFoam the larger of its two runs. Reported per particle as RSS/N, and as
#      (RSS - RSS of a 1000-particle run of the same benchmark)/(N - 1000), which removes the
#      libraries (LIGGGHTS links MPI and VTK) and fixed buffers.
#   5. Repeats 2-3 REPEAT times, alternating the codes, and prints particle-steps/s =
#      N * TIMED / seconds for both from the fastest and the median run, the ratio
#      DEMFoam/LIGGGHTS, and how many cores other processes (and the hypervisor, as steal) used
#      during each measured process (from /proc/stat). All of it also goes to
#      $WORK/<bench>_<N>/results.txt. The runs are deterministic (serial), so repeats differ
#      only by machine noise: the fastest run is the least disturbed one.
#
# Single thread: OMP_NUM_THREADS=1 for both, demRun -threads 1; LIGGGHTS runs as a plain serial
# process (MPI singleton, one rank). Before measuring, the script waits until no other process
# uses more than LOAD_MAX_CPU % of a core (re-checks every LOAD_POLL s, at most LOAD_WAIT s; then
# it goes on with a warning). Set SKIP_LOAD_CHECK=1 to skip.
#
# Environment (defaults): WORK=/tmp/demfoam_liggghts_bench  SETTLE_STEPS=5000  TIMED_STEPS=5000
#   DT=1e-5  DEMRUN=<repo>/build/demCore/demRun  LIGGGHTS=liggghts  LIGGGHTS_NEIGH=bin
#   LOAD_MAX_CPU=20  LOAD_POLL=120  LOAD_WAIT=1800  REPEAT=3
#   BASELINE=1 (0: skip the 1000-particle runs)
# Needs: liggghts (apt-get install liggghts), /usr/bin/time (apt-get install time), python3.
# LIGGGHTS_NEIGH=multi is accepted but LIGGGHTS 3.8.0 builds an empty granular neighbour list
# with it (no contacts at all), so the default 'bin' is the only valid choice.
set -euo pipefail

N=${1:-30000}
BENCH=${2:-dense}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/.." && pwd)
WORK=${WORK:-/tmp/demfoam_liggghts_bench}
SETTLE_STEPS=${SETTLE_STEPS:-5000}
TIMED_STEPS=${TIMED_STEPS:-5000}
DT=${DT:-1e-5}
DEMRUN=${DEMRUN:-$ROOT/build/demCore/demRun}
LIGGGHTS=${LIGGGHTS:-liggghts}
LIGGGHTS_NEIGH=${LIGGGHTS_NEIGH:-bin}
LOAD_MAX_CPU=${LOAD_MAX_CPU:-20}
LOAD_POLL=${LOAD_POLL:-120}
LOAD_WAIT=${LOAD_WAIT:-1800}
BASELINE=${BASELINE:-1}
REPEAT=${REPEAT:-3}
export OMP_NUM_THREADS=1
# quiet MPI singleton start-up as root in a container
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none

die() { echo "run_liggghts_compare: $*" >&2; exit 1; }
[[ $N =~ ^[0-9]+$ && $N -ge 2 ]] || die "N must be an integer >= 2 (got '$N')"
[[ $BENCH == dense || $BENCH == bidisperse ]] || die "BENCH must be dense or bidisperse (got '$BENCH')"
command -v "$LIGGGHTS" >/dev/null || die "no '$LIGGGHTS' executable (apt-get install -y liggghts)"
[[ -x /usr/bin/time ]] || die "no /usr/bin/time (apt-get install -y time)"
command -v python3 >/dev/null || die "no python3"
# build if needed, wait for an idle machine, and the measuring helpers (bench/measure.sh)
source "$HERE/measure.sh"
ensure_demrun
wait_for_idle

# run_pair DIR SETTLE TIMED N REPEATS: runs both codes REPEATS times (interleaved) on the problem
# in DIR; sets the space-separated lists LIG_SETTLE LIG_TIMED DEM_SETTLE DEM_TIMED LOADS and
# LIG_RSS DEM_RSS (largest over the repeats)
run_pair() {
    local dir=$1 ns=$2 nt=$3 n=$4 reps=$5 r a b
    python3 "$HERE/gen_bench.py" --bench "$BENCH" --n "$n" --out "$dir" --settle-steps "$ns" \
        --timed-steps "$nt" --dt "$DT" > "$dir.problem.log" || die "gen_bench.py failed (see $dir.problem.log)"
    cp "$dir/dem/dem.yaml" "$dir/dem/dem.settle.yaml"
    LIG_SETTLE=""; LIG_TIMED=""; DEM_SETTLE=""; DEM_TIMED=""; LOADS=""; LIG_RSS=0; DEM_RSS=0
    for ((r = 1; r <= reps; r++)); do
        # LIGGGHTS: settle + timed in one process
        a=$(stat_now)
        ( cd "$dir/liggghts" &&
          /usr/bin/time -v -o time.$r.txt "$LIGGGHTS" -in in.bench -var neigh "$LIGGGHTS_NEIGH" \
              -log log.liggghts -echo none -nocite > screen.$r.txt 2>&1 ) ||
            die "LIGGGHTS failed: $dir/liggghts/screen.$r.txt"
        b=$(stat_now)
        grep -q '^ERROR' "$dir/liggghts/screen.$r.txt" && die "LIGGGHTS error: $dir/liggghts/screen.$r.txt"
        LOADS+="L$r:$(other_load "$a" "$b" "$dir/liggghts/time.$r.txt" | tr ' ' '/') "
        LIG_SETTLE+="$(loop_time "$dir/liggghts/screen.$r.txt" 1) "
        local lt; lt=$(loop_time "$dir/liggghts/screen.$r.txt" 2)
        [[ -n $lt ]] || die "no second 'Loop time' in $dir/liggghts/screen.$r.txt"
        LIG_TIMED+="$lt "
        local x; x=$(rss_kb "$dir/liggghts/time.$r.txt"); if (( x > LIG_RSS )); then LIG_RSS=$x; fi
        cp "$dir/liggghts/screen.$r.txt" "$dir/liggghts/screen.txt"
        # DEMFoam: settle (fresh run, writes a restart), then the timed phase from that restart
        ( cd "$dir/dem" && cp dem.settle.yaml dem.yaml &&
          /usr/bin/time -v -o time.settle.$r.txt "$DEMRUN" . -threads 1 > settle.$r.log 2>&1 ) ||
            die "demRun failed: see $dir/dem/settle.$r.log"
        a=$(stat_now)
        ( cd "$dir/dem" && cp dem.timed.yaml dem.yaml &&
          /usr/bin/time -v -o time.timed.$r.txt "$DEMRUN" . -threads 1 -restart > timed.$r.log 2>&1 ) ||
            die "demRun failed: see $dir/dem/timed.$r.log"
        b=$(stat_now)
        LOADS+="D$r:$(other_load "$a" "$b" "$dir/dem/time.timed.$r.txt" | tr ' ' '/') "
        DEM_SETTLE+="$(awk '/wall time/ {print $3}' "$dir/dem/settle.$r.log") "
        local dt_; dt_=$(awk '/wall time/ {print $3}' "$dir/dem/timed.$r.log")
        [[ -n $dt_ ]] || die "no 'wall time' in $dir/dem/timed.$r.log"
        DEM_TIMED+="$dt_ "
        x=$(rss_kb "$dir/dem/time.settle.$r.txt"); if (( x > DEM_RSS )); then DEM_RSS=$x; fi
        x=$(rss_kb "$dir/dem/time.timed.$r.txt"); if (( x > DEM_RSS )); then DEM_RSS=$x; fi
    done
}

mkdir -p "$WORK"
CASE=$WORK/${BENCH}_$N
echo "== $BENCH, N = $N, settle $SETTLE_STEPS + timed $TIMED_STEPS steps, dt $DT, $REPEAT repeat(s), in $CASE"
REV="$(cd "$ROOT" && git rev-parse --short HEAD 2>/dev/null || echo '?')$(cd "$ROOT" && git diff --quiet 2>/dev/null || echo ', dirty tree')"
if [[ $DEMRUN == "$ROOT/build/demCore/demRun" ]]; then
    echo "   DEMFoam: $DEMRUN (repository at $REV)"
else
    echo "   DEMFoam: $DEMRUN (DEMRUN override; the repository is at $REV)"
fi
echo "   LIGGGHTS: $(command -v "$LIGGGHTS") ($(dpkg-query -W -f='${Version}' liggghts 2>/dev/null || echo '?')), neighbor $LIGGGHTS_NEIGH"
echo "   CPU: $(awk -F: '/model name/ {print $2; exit}' /proc/cpuinfo | sed 's/^ //'), $(getconf _NPROCESSORS_ONLN) cores"

BASE_LIG_RSS=0; BASE_DEM_RSS=0
if [[ $BASELINE == 1 && $N -gt 1000 ]]; then
    run_pair "$WORK/${BENCH}_baseline1000" 10 10 1000 1
    BASE_LIG_RSS=$LIG_RSS; BASE_DEM_RSS=$DEM_RSS
fi
run_pair "$CASE" "$SETTLE_STEPS" "$TIMED_STEPS" "$N" "$REPEAT"
cat "$CASE.problem.log"

# physics cross-check at the end of each phase
lig_thermo() {  # last thermo line of run k: step atoms ke erot ncon cpu
    awk -v k="$2" '/^ +Step +Atoms/ {c++; next} /^Loop time/ {if (c==k) print last} c==k && $1 ~ /^[0-9]+$/ {last=$0}' "$1"
}
dem_state() {  # last log line of a DEMFoam run: "KE contacts" (contacts: pairs + wall touches)
    awk '/^time .* contacts / {for (i = 1; i < NF; i++) {if ($i == "contacts") c = $(i+1); if ($i == "KE") k = $(i+1)}}
         END {if (c != "") print k, c}' "$1"
}
wall_touches() {  # wall touches (one per face) in a LIGGGHTS dump: id type radius x y z
    awk -v hx="$2" -v hy="$3" -v hz="$4" 'f && NF == 6 {r = $3;
        n += ($4 < r) + (hx - $4 < r) + ($5 < r) + (hy - $5 < r) + ($6 < r) + (hz - $6 < r)}
        /^ITEM: ATOMS/ {f = 1} END {print n + 0}' "$1"
}
box() { awk -v k="$1" '$1 == "variable" && $2 == k {print $4}' "$CASE/liggghts/params.in"; }
HX=$(box xhi); HY=$(box yhi); HZ=$(box zhi)
L1=$(lig_thermo "$CASE/liggghts/screen.txt" 1) W1=$(wall_touches "$CASE/liggghts/dump.settle" "$HX" "$HY" "$HZ")
L2=$(lig_thermo "$CASE/liggghts/screen.txt" 2) W2=$(wall_touches "$CASE/liggghts/dump.timed" "$HX" "$HY" "$HZ")
D1=$(dem_state "$CASE/dem/settle.$REPEAT.log" || true)
D2=$(dem_state "$CASE/dem/timed.$REPEAT.log" || true)

python3 - "$N" "$TIMED_STEPS" "$SETTLE_STEPS" "$LIG_TIMED" "$DEM_TIMED" "$LIG_SETTLE" "$DEM_SETTLE" \
    "$LIG_RSS" "$DEM_RSS" "$BASE_LIG_RSS" "$BASE_DEM_RSS" "$L1 $W1" "$L2 $W2" "${D1:-}" "${D2:-}" "$LOADS" <<'EOF' | tee "$CASE/results.txt"
import statistics, sys
a = sys.argv[1:]
n, nt, ns = int(a[0]), int(a[1]), int(a[2])
lt, dtm, ls, ds = ([float(x) for x in a[i].split()] for i in range(3, 7))
lr, dr, blr, bdr = map(float, a[7:11])
L1, L2, D1, D2, loads = a[11:16]
def ps(steps, t): return n * steps / t
def show(name, code, steps, ts):
    print("%-7s %-9s %9.3f %9.3f   %.4g   %s" % (name, code, min(ts), statistics.median(ts),
          ps(steps, min(ts)), " ".join("%.3f" % t for t in ts)))
print("\nphase   code      min (s)  median(s)  particle-steps/s (min)   all runs (s)")
show("settle", "LIGGGHTS", ns, ls)
show("settle", "DEMFoam", ns, ds)
show("timed", "LIGGGHTS", nt, lt)
show("timed", "DEMFoam", nt, dtm)
print("timed ratio DEMFoam/LIGGGHTS (particle-steps/s): %.3f from the fastest runs, %.3f from the medians"
      % (min(lt) / min(dtm), statistics.median(lt) / statistics.median(dtm)))
print("other load per measured process, in cores: busy with other work / hypervisor steal")
print("  (L = LIGGGHTS process, settle + timed; D = DEMFoam timed run; ~0/0 = a quiet machine)")
print("  " + loads)
print("\npeak RSS      LIGGGHTS %.1f MiB = %.0f B/particle   DEMFoam %.1f MiB = %.0f B/particle"
      % (lr / 1024, lr * 1024 / n, dr / 1024, dr * 1024 / n))
if blr > 0 and n > 1000:
    print("RSS above a 1000-particle run: LIGGGHTS %.0f B/particle   DEMFoam %.0f B/particle"
          % ((lr - blr) * 1024 / (n - 1000), (dr - bdr) * 1024 / (n - 1000)))
def lig(s):
    f = s.split()
    if len(f) < 7:
        return "?"
    pairs = round(float(f[4]) / 2)
    return "KE %.4e J, contacts %d (%d pairs + %d wall)" % (float(f[2]) + float(f[3]), pairs + int(f[6]), pairs, int(f[6]))
def dem(s):
    f = s.split()
    return "KE %.4e J, contacts %d (pairs + wall)" % (float(f[0]), int(f[1])) if len(f) == 2 else "?"
print("\nstate at the end of the settle phase:  LIGGGHTS %s;  DEMFoam %s" % (lig(L1), dem(D1)))
print("state at the end of the timed phase:   LIGGGHTS %s;  DEMFoam %s" % (lig(L2), dem(D2)))
EOF
