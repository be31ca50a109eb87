#!/usr/bin/env bash
# The project's two entry points (see README):
#   scripts/diffloc.sh main   install what is missing, build, run the main job
#   scripts/diffloc.sh test   install what is missing, build, run the tests (also under ASan/UBSan)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
jobs=${DIFFLOC_JOBS:-2}

"$root/scripts/install-deps.sh"

build() {  # build DIR [cmake options…]
  local dir=$1
  shift
  cmake -S "$root" -B "$dir" -G Ninja "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
}

case "${1:-}" in
  main)
    build build/release -DCMAKE_BUILD_TYPE=Release -DDIFFLOC_BUILD_TESTS=OFF -DDIFFLOC_BUILD_PYTHON=ON
    # The paper suite: every built-in scenario over 10 seeds, RA-SSL and DA-SSL under both
    # presets, the N_d sweep and Table I; tables in results/, the headline table also in README.md.
    build/release/bench/diffloc bench --out results --readme README.md
    # The figures of DESIGN §13, offscreen, from those results and from single runs.
    mkdir -p results/figures
    d=build/release/bench/diffloc
    $d render suite --results results --out results/figures/suite.png
    $d render nd-sweep --results results --out results/figures/nd_sweep.png
    $d render scene-top --scenario static-clap-nlos --out results/figures/scene_top_static_clap_nlos.png
    $d render scene-perspective --scenario static-clap-nlos \
      --out results/figures/scene_perspective_static_clap_nlos.png
    $d render scene-top --scenario partition-clap --out results/figures/scene_top_partition_clap.png
    $d render scene-top --scenario static-clap-nlos-talker-los \
      --out results/figures/scene_top_static_clap_nlos_talker_los.png
    $d render error-time --scenario static-clap-nlos --out results/figures/error_time_static_clap_nlos.png
    $d render error-time --scenario moving-clap --out results/figures/error_time_moving_clap.png
    $d render onsets --scenario static-clap-nlos-onset --out results/figures/onsets_static_clap_nlos.png
    $d render onsets --scenario static-clap-nlos-offplane-onset \
      --out results/figures/onsets_static_clap_nlos_offplane.png
    # Speed, measured with Google Benchmark (medians of 3 repetitions); never asserted.
    build/release/bench/diffloc_microbench --benchmark_repetitions=3 \
      --benchmark_report_aggregates_only=true --benchmark_out_format=json \
      --benchmark_out=results/microbench.json.tmp
    mv results/microbench.json.tmp results/microbench.json
    ;;
  test)
    # With the Python module, whose pytest suite ctest runs beside the GoogleTest one.
    build build/test -DCMAKE_BUILD_TYPE=Release -DDIFFLOC_BUILD_TESTS=ON -DDIFFLOC_BUILD_PYTHON=ON
    (cd build/test && ctest --output-on-failure -j "$jobs")
    # The same tests under AddressSanitizer + UndefinedBehaviorSanitizer (DESIGN §11), but for the
    # accuracy gates (label "slow": whole scenarios over seeds, which the Release pass has run).
    # One clang build serves them and the libFuzzer targets (its code also carries libFuzzer's
    # coverage instrumentation, which the tests ignore); a second compiler also checks that no
    # result depends on GCC (one seed, one answer).
    build build/sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DDIFFLOC_BUILD_TESTS=ON -DDIFFLOC_BUILD_BENCHMARKS=OFF -DDIFFLOC_SANITIZE=ON -DDIFFLOC_FUZZ=ON
    # Mesa's OSMesa keeps allocations for the process's life (its llvmpipe threads, compiled
    # shaders): those reports are suppressed (scripts/lsan.supp), none of diffloc's own.
    (cd build/sanitize && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
      LSAN_OPTIONS=suppressions="$root/scripts/lsan.supp" \
      ctest --output-on-failure -j "$jobs" -LE slow)
    # The readers under libFuzzer, each for a bounded time (scripts/fuzz.sh).
    "$root/scripts/fuzz.sh" build/sanitize
    ;;
  *)
    echo "usage: scripts/diffloc.sh main|test" >&2
    exit 2
    ;;
esac
