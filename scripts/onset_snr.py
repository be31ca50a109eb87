#!/usr/bin/env python3
"""How far the diffracted sound stands above what is already there when it arrives (issue 11).

Given the array audio of a static clap scenario simulated twice with the same seed — once as it
is (FULL) and once with max_diffractions: 0 (NODIFF) — the difference FULL − NODIFF is exactly
the sound that passed an edge (noise, tails and claps are the same draws; the simulation is
linear). For each clap the script finds the diffracted sound's onset in that difference and
compares, in the onset front end's band (300 Hz–7 kHz, Hann-windowed, all microphones), its
energy over the window from there to the first reflection's arrival (from PATHS, a `diffloc
paths` JSON) with NODIFF's energy in the same window (sensor noise and the earlier claps'
tails), and the next window of NODIFF (the reflection) with that background.

Usage: onset_snr.py FULL.wav NODIFF.wav PATHS.json     (scripts/onset_snr.sh runs it over seeds)
"""
import array
import cmath
import json
import math
import sys

from wav_chunks import read_wav_chunks


def read_wav(path):
    """Channels of a 32-bit float WAV (as `diffloc simulate` writes it) and its rate."""
    fmt, data = read_wav_chunks(path)
    if fmt[0] != 3 or fmt[5] != 32:
        sys.exit(f"{path}: not a 32-bit float WAV")
    samples = array.array("f")
    samples.frombytes(data)
    return [samples[c::fmt[1]] for c in range(fmt[1])], fmt[2]


def band_energy(x, fs, lo_hz=300.0, hi_hz=7000.0):
    """Σ |X_k|² over the bins in [lo, hi] of the Hann-windowed frame x."""
    n = len(x)
    w = [0.5 - 0.5 * math.cos(2 * math.pi * (t + 0.5) / n) for t in range(n)]
    e = 0.0
    for k in range(1, n // 2):
        if lo_hz <= k * fs / n <= hi_hz:
            e += abs(sum(w[t] * x[t] * cmath.exp(-2j * math.pi * k * t / n) for t in range(n))) ** 2
    return e


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    full, fs = read_wav(sys.argv[1])
    nodiff, fs2 = read_wav(sys.argv[2])
    if fs2 != fs or len(full) != len(nodiff) or len(full[0]) != len(nodiff[0]):
        sys.exit("the two recordings differ in rate, channels or length")
    paths = json.load(open(sys.argv[3]))["paths"]
    t_d = min(p["delay_s"] for p in paths if p["kind"].startswith("diffraction"))
    t_r = min(p["delay_s"] for p in paths if p["kind"].startswith("reflection"))
    span = int(round((t_r - t_d) * fs))
    mics, n = len(full), len(full[0])
    snr, rise = [], []
    for second in range(n // fs):  # one clap a second
        lo, hi = second * fs, (second + 1) * fs
        diff = [[full[m][i] - nodiff[m][i] for i in range(lo, hi)] for m in range(mics)]
        env = [sum(d[i] ** 2 for d in diff) for i in range(hi - lo)]
        peak = max(env)
        if peak == 0:
            continue
        # The 10 % crossing, then back to the last sample above 1 %: the linear-phase filters
        # ring faintly before an arrival, and a lower first crossing would sit in that ringing.
        k = next(i for i, v in enumerate(env) if v > 0.1 * peak)
        while k > 0 and env[k - 1] > 0.01 * peak:
            k -= 1
        s0 = lo + k
        if s0 + 2 * span > n:
            continue
        e_d = sum(band_energy(diff[m][k:k + span], fs) for m in range(mics))
        e_b = sum(band_energy(nodiff[m][s0:s0 + span], fs) for m in range(mics))
        e_r = sum(band_energy(nodiff[m][s0 + span:s0 + 2 * span], fs) for m in range(mics))
        snr.append(10 * math.log10(e_d / e_b))
        rise.append(10 * math.log10(e_r / e_b))

    def spread(v):
        v = sorted(v)
        q = lambda p: v[round(p * (len(v) - 1))]
        return f"median {q(0.5):.1f} dB [{q(0.25):.1f}, {q(0.75):.1f}], min {v[0]:.1f}, max {v[-1]:.1f}"

    print(f"window: {span} samples ({(t_r - t_d) * 1e3:.2f} ms) from the first diffraction "
          f"({t_d * 1e3:.2f} ms) to the first reflection ({t_r * 1e3:.2f} ms); {len(snr)} claps")
    print(f"diffracted sound over what is there already: {spread(snr)}")
    print(f"the reflection's window over the same: {spread(rise)}")
    print("per clap: " + " ".join(f"{v:.1f}" for v in snr))


if __name__ == "__main__":
    main()
