#!/bin/bash
# Reruns the fuzzers of the readers (tests/fuzz/FuzzTargets.hpp): builds them with clang
# (libFuzzer, ASan, UBSan) in build-fuzz/, seeds each from the project's own files (tutorials,
# cases, the bad-case corpus, a fresh restart), runs it for RUNS executions, keeps any crasher
# in tests/fuzz/crashers/<target>/ and merges what it learnt into tests/fuzz/corpus/<target>/
# (which the unit test test_fuzz_replay replays). Prints executions, coverage and findings.
#
#   tools/fuzz/run.sh [RUNS] [TARGET ...]     RUNS default 1000000; targets default all four
#   JOBS=2 tools/fuzz/run.sh                  run that many targets side by side
#   WORKERS=2 tools/fuzz/run.sh RUNS caseFile  split a target's RUNS over that many processes
#   MAX_TIME=3600                             stop each process after that many seconds
#   KEEP=150                                  files per target kept in tests/fuzz/corpus
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
runs=${1:-1000000}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(caseFile stlFile numberTable restartFile)
jobs=${JOBS:-1}

if ! command -v clang++ >/dev/null; then
    echo "installing clang (libFuzzer comes with it)"
    apt-get install -y -q clang >/dev/null
fi
build=$root/build-fuzz
CC=clang CXX=clang++ cmake -S . -B "$build" -DDEM_FUZZ=ON -DDEM_BUILD_TESTS=OFF \
    -DDEM_BUILD_BENCH=OFF -DDEM_WITH_OPENFOAM=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j"$(nproc)" --target demRun $(printf 'fuzz_%s ' "${targets[@]}")

seeds=$build/seeds
rm -rf "$seeds"
mkdir -p "$seeds"/{caseFile,stlFile,numberTable,restartFile}
# cases: every tutorial and study, the restart case and the bad-case corpus
for f in tutorials/dry/*/dem.yaml cases/*/dem.yaml; do
    cp "$f" "$seeds/caseFile/$(basename "$(dirname "$f")").yaml"
done
cp tests/cases/bad/*.yaml "$seeds/caseFile/"
cp tests/fuzz/restartCase/dem.yaml "$seeds/caseFile/restartCase.yaml"
# STL: the ASCII floor and the same as binary (written by demRun's own writer through a case)
cp tests/fuzz/caseFiles/constant/floor.stl "$seeds/stlFile/floor_ascii.stl"
# number tables: the first byte picks the reader (0 particle file, 1 height grid, 2 motion)
for k in 0:bed 1:terrain 2:motion; do
    { printf "\\x0${k%%:*}"; cat "tests/fuzz/caseFiles/constant/${k#*:}.txt"; } \
        >"$seeds/numberTable/${k#*:}.txt"
done
# a restart of the current format, with pair and wall contacts in it
tmp=$(mktemp -d)
cp -r tests/fuzz/restartCase/. "$tmp/"
OMP_NUM_THREADS=1 "$build/demCore/demRun" "$tmp" >/dev/null
cp "$tmp/restart/$(cat "$tmp/restart/latest")" "$seeds/restartFile/fresh.bin"
python3 - "$seeds/stlFile/floor_binary.stl" <<'PY'
import struct, sys
tris = [((0, 0, 0), (0.02, 0, 0), (0.02, 0.02, 0)), ((0, 0, 0), (0.02, 0.02, 0), (0, 0.02, 0))]
with open(sys.argv[1], "wb") as f:
    f.write(b"binary floor".ljust(80, b"\0") + struct.pack("<I", len(tris)))
    for t in tris:
        f.write(struct.pack("<3f", 0, 0, 1) + b"".join(struct.pack("<3f", *v) for v in t) + b"\0\0")
PY
rm -rf "$tmp"

run_one() {
    local t=$1
    local work=$build/corpus/$t log=$build/logs/$t.log
    mkdir -p "$work" "$build/logs" "tests/fuzz/crashers/$t"
    # -timeout: an input taking over 10 s is a hang; -rss_limit_mb: one over 2 GB a runaway
    # allocation; outputs of the code under test go to the log's end only on a finding
    # WORKERS processes share the target's executions (each runs RUNS / WORKERS from the same
    # corpus; new inputs go to the shared work folder), logs $t.log, $t.2.log, ...
    local w wlog
    for ((w = 1; w <= workers; ++w)); do
        wlog=$log
        [ "$w" = 1 ] || wlog=$build/logs/$t.$w.log
        OMP_NUM_THREADS=1 "$build/tests/fuzz/fuzz_$t" -runs=$((runs / workers)) -timeout=10 \
            -rss_limit_mb=2048 -max_len=65536 -close_fd_mask=1 -print_final_stats=1 \
            -max_total_time="${MAX_TIME:-0}" \
            -seed="$((1000 + w))" -artifact_prefix="tests/fuzz/crashers/$t/" \
            "$work" "tests/fuzz/corpus/$t" "$seeds/$t" >"$wlog" 2>&1 ||
            echo "$t: FINDING (see $wlog)" &
    done
    wait
    # the kept corpus: the smallest set with the coverage of all seen so far
    local merged=$build/merged/$t
    rm -rf "$merged"
    mkdir -p "$merged"
    OMP_NUM_THREADS=1 "$build/tests/fuzz/fuzz_$t" -merge=1 -close_fd_mask=3 "$merged" \
        "tests/fuzz/corpus/$t" "$work" "$seeds/$t" >"$build/logs/$t.merge.log" 2>&1
    # kept in git: at most KEEP files (a restart seed is 18 kB; the merged set of 1e6 runs
    # held 590 of them), a random subset by name (the names are content hashes); the whole
    # set stays in build-fuzz/corpus for the next run
    ls "$merged" | sort | tail -n +$((${KEEP:-150} + 1)) | (cd "$merged" && xargs -r rm -f)
    rm -rf "tests/fuzz/corpus/$t"
    mv "$merged" "tests/fuzz/corpus/$t"
}

export -f run_one
workers=${WORKERS:-1}
export build runs seeds KEEP workers MAX_TIME
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}'

printf '\n%-12s %12s %8s %8s %10s %s\n' target executions "exec/s" coverage "corpus" crashers
for t in "${targets[@]}"; do
    logs=("$build/logs/$t.log")
    for ((w = 2; w <= workers; ++w)); do logs+=("$build/logs/$t.$w.log"); done
    # executions and exec/s summed over the workers, coverage the highest any reached
    execs=$(for l in "${logs[@]}"; do
        grep -ao 'stat::number_of_executed_units: [0-9]*' "$l" | awk '{print $2}' | tail -1
    done | awk '{s += $1} END {print s}')
    speed=$(for l in "${logs[@]}"; do
        grep -ao 'stat::average_exec_per_sec: *[0-9]*' "$l" | awk '{print $2}' | tail -1
    done | awk '{s += $1} END {print s}')
    cov=$(for l in "${logs[@]}"; do
        grep -ao 'cov: [0-9]*' "$l" | tail -1 | awk '{print $2}'
    done | sort -n | tail -1)
    printf '%-12s %12s %8s %8s %10s %s\n' "$t" "${execs:-?}" "${speed:-?}" "${cov:-?}" \
        "$(ls "tests/fuzz/corpus/$t" | wc -l)" "$(ls "tests/fuzz/crashers/$t" | wc -l)"
done
