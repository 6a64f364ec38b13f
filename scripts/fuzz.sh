#!/usr/bin/env bash
# Builds the libFuzzer targets with clang in build-fuzz/ and runs each for a bounded time
# from its seed corpus. FUZZ_SECONDS (default 10) bounds each target.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-10}
if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not found; run scripts/setup.sh" >&2
  exit 1
fi
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="-O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" \
  -DMANNEQUIN_BUILD_FUZZ=ON -DMANNEQUIN_BUILD_TESTS=OFF -DMANNEQUIN_BUILD_BENCH=OFF >/dev/null
targets=$(cmake --build build-fuzz --target help | sed -n 's/^\.\.\. \(fuzz_[a-z0-9_]*\).*/\1/p')
cmake --build build-fuzz -j "$(nproc)" --target $targets
passed=0
failed=0
for t in $targets; do
  corpus=fuzz/corpus/${t#fuzz_}
  work=$(mktemp -d)
  cp -r "$corpus"/. "$work"/ 2>/dev/null || true
  if build-fuzz/fuzz/$t -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
       -artifact_prefix=build-fuzz/"$t"- "$work" >build-fuzz/"$t".log 2>&1; then
    echo "fuzz: $t ok ($(grep -c . build-fuzz/"$t".log) log lines, ${seconds}s)"
    passed=$((passed + 1))
  else
    echo "fuzz: $t FAILED, see build-fuzz/$t.log:" >&2
    tail -30 build-fuzz/"$t".log >&2
    failed=$((failed + 1))
  fi
  rm -rf "$work"
done
echo "fuzz: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
