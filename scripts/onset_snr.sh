#!/usr/bin/env bash
# scripts/onset_snr.py over seeds: a static clap scenario simulated with and without diffraction
# for each seed, then the diffracted sound's level against what is already there (issue 11).
# Not part of the tests.   scripts/onset_snr.sh [SCENARIO=static-clap-nlos-onset] [SEEDS=10] [WORK]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
scenario=${1:-static-clap-nlos-onset}
seeds=${2:-10}
work=${3:-/tmp/diffloc-onset-snr}
diffloc=$root/build/release/bench/diffloc
[ -x "$diffloc" ] || { echo "build diffloc first: bash scripts/diffloc.sh main" >&2; exit 2; }
if ! command -v python3 >/dev/null; then  # the probe is Python, standard library only
  SUDO=$([ "$(id -u)" = 0 ] && echo "" || echo sudo)
  $SUDO apt-get install -y python3
fi
mkdir -p "$work"
"$diffloc" paths --scenario "$scenario" --out "$work/paths.json" >/dev/null
"$diffloc" simulate "$scenario" --out "$work/resolved" >/dev/null
grep -q '^  max_diffractions: 2$' "$work/resolved/scenario.yaml" ||
  { echo "$scenario: expected simulation.max_diffractions: 2" >&2; exit 2; }
for seed in $(seq 1 "$seeds"); do
  sed "s/^seed: .*/seed: $seed/" "$work/resolved/scenario.yaml" >"$work/full.yaml"
  sed 's/^  max_diffractions: 2$/  max_diffractions: 0/' "$work/full.yaml" >"$work/nodiff.yaml"
  "$diffloc" simulate "$work/full.yaml" --out "$work/full" >/dev/null
  "$diffloc" simulate "$work/nodiff.yaml" --out "$work/nodiff" >/dev/null
  echo "== $scenario, seed $seed"
  python3 "$root/scripts/onset_snr.py" "$work/full/audio.wav" "$work/nodiff/audio.wav" \
    "$work/paths.json"
done
