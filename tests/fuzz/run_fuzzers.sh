#!/usr/bin/env bash
# Runs each libFuzzer target of the fuzz preset for a bounded time (FUZZ_SECONDS, default 45) on a
# copy of its seed corpus (tests/fuzz/corpus/<target>; the new inputs stay in the build folder).
# A crash, a sanitizer report, a leak, an input slower than 1 s or above 2 GB fails the run; the
# input is kept as build/fuzz/artifacts/<target>-crash-… (add it to tests/fuzz/regressions/<target>/).
# Usage: tests/fuzz/run_fuzzers.sh [BUILD_DIR] [TARGET…]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/fuzz}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(expression scenario batch cli windcsv)
seconds=${FUZZ_SECONDS:-45}
mkdir -p "$build/artifacts"
for t in "${targets[@]}"; do
  work="$build/corpus/$t"
  mkdir -p "$work"
  seeds=("tests/fuzz/corpus/$t")
  [[ -d tests/fuzz/regressions/$t ]] && seeds+=("tests/fuzz/regressions/$t")
  start=$SECONDS
  if ! ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=0} "$build/tests/fuzz_$t" -max_total_time="$seconds" -timeout=1 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build/artifacts/$t-" "$work" "${seeds[@]}" \
      >"$build/fuzz_$t.log" 2>&1; then
    tail -n 60 "$build/fuzz_$t.log"
    echo "fuzz: $t FAILED after $((SECONDS - start)) s; the input is in $build/artifacts/" >&2
    exit 1
  fi
  echo "fuzz: $t: $(grep -m1 '^Done' "$build/fuzz_$t.log") ($((SECONDS - start)) s)"
done
