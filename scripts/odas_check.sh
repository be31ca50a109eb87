#!/usr/bin/env bash
# Runs the real odaslive on a scenario's simulated array audio with the configuration
# `diffloc odas-config` writes, and compares its SSL output with diffloc's own front end.
# Not part of the tests (it needs ODAS's source, which the project does not vendor).
#   scripts/odas_check.sh ODAS_SOURCE_DIR [SCENARIO=static-clap-nlos-srp] [WORK=/tmp/diffloc-odas]
# ODAS_SOURCE_DIR: a checkout of https://github.com/introlab/odas (checked with bcb8454).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
odas_src=${1:?usage: odas_check.sh ODAS_SOURCE_DIR [SCENARIO] [WORK]}
scenario=${2:-static-clap-nlos-srp}
work=${3:-/tmp/diffloc-odas}
diffloc=$root/build/release/bench/diffloc
[ -x "$diffloc" ] || { echo "build diffloc first: bash scripts/diffloc.sh main" >&2; exit 2; }

# ODAS's own dependencies (Debian packages), then ODAS itself, outside the project.
missing=()
for p in libconfig-dev libasound2-dev libpulse-dev libfftw3-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=$([ "$(id -u)" = 0 ] && echo "" || echo sudo)
  $SUDO apt-get install -y "${missing[@]}"
fi
mkdir -p "$work/odas-build"
cmake -S "$odas_src" -B "$work/odas-build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/odas-build" -j "${DIFFLOC_JOBS:-2}" >/dev/null
odaslive=$work/odas-build/bin/odaslive

# The scenario's audio as odaslive reads it: raw interleaved 16-bit.
rm -rf "$work/run"
"$diffloc" simulate "$scenario" --out "$work/run"
PYTHONPATH="$root/scripts" python3 - "$work/run/audio.wav" "$work/run/audio.raw" <<'PY'
import array, sys
from wav_chunks import read_wav_chunks
fmt, samples = read_wav_chunks(sys.argv[1])
tag, bits = fmt[0], fmt[5]
x = array.array("f" if (tag, bits) == (3, 32) else "h")
x.frombytes(samples)
gain = 0.9 * 32767 / max(1e-12, max(abs(v) for v in x)) if x.typecode == "f" else 1
array.array("h", [int(round(v * gain)) for v in x]).tofile(open(sys.argv[2], "wb"))
PY
(cd "$work/run" && "$diffloc" odas-config --array cube --out odas.cfg && "$odaslive" -c odas.cfg >odas.log)
python3 "$root/scripts/compare_ssl.py" "$work/run/observations.json" "$work/run/ssl.json"
echo "odaslive's output: $work/run/ssl.json (localize it with: $diffloc localize --mesh" \
  "$work/run/localizer_mesh.ply --observations $work/run/ssl.json --poses $work/run/poses.txt)"
