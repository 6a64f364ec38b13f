#!/usr/bin/env bash
# Builds the libFuzzer targets with clang in build-fuzz/ (FUZZ_BUILD) and runs each for a
# bounded time.
#   scripts/fuzz.sh            bounded run (CI): FUZZ_SECONDS per target, default 10, two
#                              targets at a time (FUZZ_PARALLEL)
#   scripts/fuzz.sh --long     long run (make fuzz-long): FUZZ_SECONDS per target, default 600,
#                              printing executions, execs/s, coverage and crashes per target
# FUZZ_TARGETS="bvh trc" limits the run to those targets (default: all of them).
# FUZZ_PARALLEL targets run at a time (default 2 bounded, 1 long); FUZZ_JOBS builds (default 2).
# FUZZ_BUILD is the build folder (default build-fuzz; any CMake generator: CMAKE_GENERATOR=Ninja
# works), FUZZ_SHARED_DATA the real files seeds are derived from (default ../shared/data; a
# clone without them fuzzes from the committed seeds alone).
# Each target starts from its committed seeds (fuzz/corpus/<name>/) plus seeds derived at fuzz
# time from the real files in ../shared/data and Debian's assimp-testmodels (cut to a few
# frames, never committed), minimised together with -merge=1 in a temporary folder.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=bounded
if [ "${1:-}" = "--long" ]; then mode=long; fi
if [ "$mode" = long ]; then seconds=${FUZZ_SECONDS:-600}; else seconds=${FUZZ_SECONDS:-10}; fi
if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not found; run scripts/setup.sh" >&2
  exit 1
fi
shared=${FUZZ_SHARED_DATA:-../shared/data}
build=${FUZZ_BUILD:-build-fuzz}
assimp_models=/usr/share/assimp/models
launcher=()
# ccache when it is there and enabled: without a launcher the build precompiles headers and
# compiles the libraries as unity batches instead (CMakeLists.txt), which a clean build (CI's)
# gains from and a cached one would not.
if command -v ccache >/dev/null && [ "${CCACHE_DISABLE:-0}" != 1 ]; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# Release (-O3 -DNDEBUG) plus the sanitizers: an empty CMAKE_BUILD_TYPE becomes Release in
# CMakeLists.txt anyway, so the -O1 this line once gave was overridden (and -O1 compiles no
# faster than -O3 with ASan + UBSan). -gline-tables-only: reports keep function, file and
# line (inlined frames too), without the full debug info that was a quarter of the compile time.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" \
  -DCMAKE_CXX_FLAGS="-gline-tables-only -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" \
  -DMANNEQUIN_BUILD_FUZZ=ON -DMANNEQUIN_BUILD_TESTS=OFF -DMANNEQUIN_BUILD_BENCH=OFF >/dev/null
# The targets are fuzz/CMakeLists.txt's rule, fuzz/<name>_fuzzer.cc -> fuzz_<name>, read from the
# sources rather than from a generator's own listing (Make's `help` is not Ninja's).
all_targets=$(for f in fuzz/*_fuzzer.cc; do
  n=${f##*/}
  echo "fuzz_${n%_fuzzer.cc}"
done)
targets=$all_targets
if [ -n "${FUZZ_TARGETS:-}" ]; then
  targets=$(for t in $FUZZ_TARGETS; do echo "fuzz_$t"; done)
fi
# The build's and the runs' times on their own lines, for CI's log (.ci/run times the rest).
TIMEFORMAT="fuzz: build of the fuzz targets %R s wall, %U s user, %S s sys"
time cmake --build "$build" -j "${FUZZ_JOBS:-2}" --target $targets
runs_start=$SECONDS

# Real files cut small (a few frames or bytes), so that each execution stays fast.
derive_seeds() {
  local name=$1 out=$2 f
  case $name in
    bvh)
      for f in "$shared"/cmu/*.bvh "$assimp_models"/BVH/*.bvh; do
        [ -f "$f" ] || continue
        # The hierarchy, then two frames (declared as 2), and the file's own declared count.
        awk 'd && c >= 2 {exit} /^[[:space:]]*Frames:/ {print "Frames: 2"; next} {print} d {c++} /Frame Time:/ {d = 1}' \
          "$f" >"$out/$(basename "$f" .bvh)_2frames.bvh"
        awk 'd && c >= 3 {exit} {print} d {c++} /Frame Time:/ {d = 1}' \
          "$f" >"$out/$(basename "$f" .bvh)_declared.bvh"
      done ;;
    trc)
      for f in "$shared"/opensim/*.trc; do
        [ -f "$f" ] || continue
        head -n 9 "$f" >"$out/$(basename "$f" .trc)_4rows.trc"
      done ;;
    c3d)
      for f in "$shared"/btk/*.c3d; do
        [ -f "$f" ] || continue
        # Header, parameter section and the first 8 KB of point data.
        local start
        start=$(od -An -tu2 -j16 -N2 "$f" | tr -d ' ')
        # A file too short to name its first data block (word 9) is no seed.
        if [ -z "$start" ] || [ "$start" -lt 2 ]; then continue; fi
        head -c $(( (start - 1) * 512 + 8192 )) "$f" >"$out/$(basename "$f" .c3d)_cut.c3d"
      done ;;
  esac
  # No real file (a clone without ../shared) derives no seed, which is no failure: the last
  # test of a loop that found nothing must not end the run under set -e.
  return 0
}

# One target: merge its seeds, fuzz it, and write its summary line (and ok/FAILED) to
# $build/<target>.result.
run_target() {
  local t=$1 name work derived seeds status execs rate cov ft cpu per_cpu line
  name=${t#fuzz_}
  work=$(mktemp -d)
  derived=$(mktemp -d)
  derive_seeds "$name" "$derived"
  "$build"/fuzz/"$t" -merge=1 -rss_limit_mb=2048 -timeout=10 "$work" "fuzz/corpus/$name" "$derived" \
    >"$build"/"$t"-merge.log 2>&1 || cp -r "fuzz/corpus/$name"/. "$work"/ 2>/dev/null || true
  seeds=$(find "$work" -type f | wc -l)
  # CPU seconds (user + system) beside wall time: on a shared machine the wall-clock rate
  # says more about the load than about the target.
  if { TIMEFORMAT='%U %S'; time "$build"/fuzz/"$t" -max_total_time="$seconds" -rss_limit_mb=2048 \
       -timeout=10 -print_final_stats=1 -artifact_prefix="$build"/"$t"- "$work" \
       >"$build"/"$t".log 2>&1; } 2>"$build"/"$t".cpu; then
    status=ok
  else
    status=FAILED
  fi
  # A target that crashed before its first coverage line still gets its summary line.
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build"/"$t".log | tail -1 || true)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$build"/"$t".log | tail -1 || true)
  cov=$(grep -o 'cov: [0-9]*' "$build"/"$t".log | tail -1 | tr -dc 0-9 || true)
  ft=$(grep -o 'ft: [0-9]*' "$build"/"$t".log | tail -1 | tr -dc 0-9 || true)
  cpu=$(awk '{printf "%.0f", $1 + $2}' "$build"/"$t".cpu)
  per_cpu=$(awk -v e="${execs:-0}" '{c = $1 + $2; printf "%.0f", (c > 0 ? e / c : 0)}' "$build"/"$t".cpu)
  line="$t $status ${seconds}s seeds=$seeds execs=${execs:-?} execs/s=${rate:-?} cpu=${cpu}s"
  line+=" execs/cpu-s=$per_cpu cov=${cov:-?} ft=${ft:-?}"
  printf '%s\n%s\n' "$status" "$line" >"$build"/"$t".result
  rm -rf "$work" "$derived"
}

# FUZZ_PARALLEL targets at a time (bounded run: 2, one per core of CI, so 18 targets x 10 s take
# half the wall time at the same seconds each; long run: 1, so that each target has a core to
# itself for its figures). Results are printed in target order.
if [ "$mode" = long ]; then parallel=${FUZZ_PARALLEL:-1}; else parallel=${FUZZ_PARALLEL:-2}; fi
running=0
for t in $targets; do
  rm -f "$build"/"$t".result
  if [ "$running" -ge "$parallel" ]; then
    wait -n || true
    running=$((running - 1))
  fi
  run_target "$t" &
  running=$((running + 1))
done
wait || true

passed=0
failed=0
summary=""
for t in $targets; do
  if [ -f "$build"/"$t".result ]; then
    status=$(sed -n 1p "$build"/"$t".result)
    line=$(sed -n 2p "$build"/"$t".result)
  else
    status=FAILED
    line="$t FAILED (no result)"
  fi
  if [ "$status" = ok ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "fuzz: $t FAILED, see $build/$t.log:" >&2
    tail -30 "$build"/"$t".log >&2
  fi
  echo "fuzz: $line"
  summary+="$line"$'\n'
done
if [ "$mode" = long ]; then printf 'fuzz-long summary:\n%s' "$summary"; fi
echo "fuzz: $passed passed, $failed failed, runs $((SECONDS - runs_start)) s wall"
[ "$failed" -eq 0 ]
