#!/usr/bin/env bash
# scripts/fuzz.sh [BUILD_DIR]: runs every libFuzzer target of BUILD_DIR (default build/sanitize,
# configured with -DDIFFLOC_FUZZ=ON; see fuzz/) for a bounded time: first on the inputs
# kept in fuzz/regressions/TARGET (crashes found earlier, fixed), then fuzzing from the seed corpus
# fuzz/corpus/TARGET (the project's own outputs) for DIFFLOC_FUZZ_SECONDS (default 20) seconds.
# Exits non-zero on the first crash, leak, sanitizer report or timeout; libFuzzer writes the input
# as crash-*/leak-*/timeout-* in BUILD_DIR/findings. Leaks inside system libraries listed in
# scripts/lsan.supp are suppressed.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${DIFFLOC_FUZZ_SECONDS:-20}
build=${1:-build/sanitize}
[[ "$build" = /* ]] || build="$root/$build"
targets=(odas tum scenario params wav mesh)  # fuzz/CMakeLists.txt builds these
for target in "${targets[@]}"; do
  [[ -x "$build/fuzz/fuzz_$target" ]] ||
    { echo "fuzz.sh: $build/fuzz/fuzz_$target is missing (configure with -DDIFFLOC_FUZZ=ON)" >&2; exit 2; }
done
findings="$build/findings"
mkdir -p "$findings"
# Leaks inside system libraries the project cannot free are suppressed (scripts/lsan.supp, the
# same list as the sanitizer tests, says which and why); everything else still fails the run.
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
for target in "${targets[@]}"; do
  exe="$build/fuzz/fuzz_$target"
  work="$build/corpus/$target"
  mkdir -p "$work"
  if compgen -G "$root/fuzz/regressions/$target/*" >/dev/null; then
    "$exe" "$root"/fuzz/regressions/"$target"/* 2>"$findings/$target-regressions.log" ||
      { cat "$findings/$target-regressions.log" >&2; exit 1; }
  fi
  "$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$findings/" "$work" "$root/fuzz/corpus/$target" \
    2>"$findings/$target.log" || { tail -40 "$findings/$target.log" >&2; exit 1; }
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$findings/$target.log" | grep -o '[0-9]*$')
  echo "fuzz_$target: $runs executions in ${seconds} s, no crash"
done
