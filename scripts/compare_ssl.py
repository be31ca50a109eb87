#!/usr/bin/env python3
"""Compare two ODAS SSL JSON streams of the same recording (ours from `diffloc simulate` or
`diffloc doa`, and the real odaslive's): which hops pass an energy threshold in each, the hop
offset between their time stamps, the angle between their strongest directions on our active
hops, and the energy of the strongest direction on the hops under the threshold.

Usage: compare_ssl.py OURS.json ODAS.json [THRESHOLD=0.3]"""
import json
import math
import sys


def load(path):
    """{timeStamp: [src, ...]} from a file of concatenated JSON objects."""
    text = open(path).read()
    decoder = json.JSONDecoder()
    frames, i = {}, 0
    while True:
        while i < len(text) and text[i].isspace():
            i += 1
        if i >= len(text):
            return frames
        obj, i = decoder.raw_decode(text, i)
        frames.setdefault(obj["timeStamp"], obj["src"])  # an onset object after its hop is skipped


def angle_deg(a, b):
    dot = sum(a[k] * b[k] for k in "xyz")
    norm = math.sqrt(sum(a[k] ** 2 for k in "xyz") * sum(b[k] ** 2 for k in "xyz"))
    return math.degrees(math.acos(max(-1.0, min(1.0, dot / norm)))) if norm > 0 else float("nan")


def quantile(values, q):
    return values[int(q * (len(values) - 1))] if values else float("nan")


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    ours, odas = load(sys.argv[1]), load(sys.argv[2])
    threshold = float(sys.argv[3]) if len(sys.argv) == 4 else 0.3
    active = lambda frames: {t for t, s in frames.items() if s and s[0]["E"] >= threshold}
    a, b = active(ours), active(odas)
    offset = max(range(-8, 9), key=lambda k: len(a & {t - k for t in b}))
    print(f"hops: ours {len(ours)}, odas {len(odas)}; E >= {threshold}: ours {len(a)}, odas {len(b)}")
    print(f"time stamp offset (odas - ours): {offset} hops; active in both at that offset: "
          f"{len(a & {t - offset for t in b})}")
    angles = sorted(angle_deg(ours[t][0], odas[t + offset][0]) for t in a if odas.get(t + offset))
    print(f"strongest direction, ours vs odas on our active hops: median {quantile(angles, 0.5):.1f} deg,"
          f" p90 {quantile(angles, 0.9):.1f} deg, max {quantile(angles, 1.0):.1f} deg (n = {len(angles)})")
    for name, frames, act in (("ours", ours, a), ("odas", odas, {t - offset for t in b})):
        quiet = sorted(s[0]["E"] for t, s in frames.items() if s and t not in a | act)
        print(f"{name}: strongest E on the hops under the threshold (reverberant tails included): median {quantile(quiet, 0.5):.3f}, "
              f"p99 {quantile(quiet, 0.99):.3f}")


if __name__ == "__main__":
    main()
