# Shared by the side-by-side benchmarks (run_liggghts_compare.sh, run_drum_compare.sh): sourced,
# not run. Expects ROOT, DEMRUN, LOAD_MAX_CPU, LOAD_POLL, LOAD_WAIT and a `die` function.

# Builds demRun when DEMRUN is not there yet.
ensure_demrun() {
    if [[ ! -x $DEMRUN ]]; then
        echo "building demRun ..."
        cmake --build "$ROOT/build" -j2 --target demRun >/dev/null || die "cannot build $DEMRUN"
    fi
}

# Processes (not ours) above LOAD_MAX_CPU % in one top sample.
busy_procs() {
    top -bn2 -d 1 -w 200 | awk -v lim="$LOAD_MAX_CPU" '
        /^top -/ {n++} n==2 && $1 ~ /^[0-9]+$/ && $9+0 > lim && $12 != "top" {print $1, $9"%", $12}'
}

# Waits until no other process is busy (re-checks every LOAD_POLL s, at most LOAD_WAIT s, then
# goes on with a warning); SKIP_LOAD_CHECK=1 skips it.
wait_for_idle() {
    [[ ${SKIP_LOAD_CHECK:-0} == 1 ]] && return 0
    local waited=0 b
    while :; do
        b=$(busy_procs || true)
        [[ -z $b ]] && break
        if (( waited >= LOAD_WAIT )); then
            echo "WARNING: still busy after ${waited}s, measuring anyway:" >&2; echo "$b" >&2; break
        fi
        echo "machine busy (pid %cpu command):"; echo "$b"; echo "  re-checking in ${LOAD_POLL}s (waited ${waited}s)"
        sleep "$LOAD_POLL"; waited=$((waited + LOAD_POLL))
    done
}

rss_kb() { awk -F: '/Maximum resident set size/ {gsub(/ /,"",$2); print $2}' "$1"; }
own_cpu_s() { awk -F: '/User time|System time/ {s += $2} END {printf "%.2f", s}' "$1"; }
# loop_time FILE [K]: the K-th (default first) "Loop time of X" in a LIGGGHTS screen output
loop_time() { awk -v k="${2:-1}" '/^Loop time of/ {c++; if (c==k) print $4}' "$1"; }
stat_now() {   # wall seconds, busy jiffies of all CPUs, steal jiffies
    local t; t=$(date +%s.%N)
    awk -v t="$t" '/^cpu / {print t, $2+$3+$4+$7+$8, $9; exit}' /proc/stat
}
# other_load BEFORE AFTER TIMEFILE: average number of cores busy with other work during the run,
# and the hypervisor steal in cores (both from /proc/stat, USER_HZ = 100)
other_load() {
    local own; own=$(own_cpu_s "$3")
    awk -v a="$1" -v b="$2" -v own="$own" 'BEGIN {split(a, x); split(b, y); w = y[1] - x[1];
        printf "%.2f %.2f", ((y[2] - x[2]) / 100 - own) / w, (y[3] - x[3]) / 100 / w}'
}
