#!/usr/bin/env python3
"""Replays an ODAS SSL JSON file (one object per hop, as odaslive or `diffloc simulate` writes it)
to standard output at the pace it was recorded: the object of time stamp k is written k·hop seconds
after the start (divided by --speed), flushed at once. For measuring `diffloc live` as a robot
would run it:

    python3 scripts/replay_odas.py sim/observations.json | \\
        diffloc live --mesh sim/localizer_mesh.ply --poses sim/poses.txt --odas -

live's summary on standard error then gives the latency from each window's closing hop to its
estimate."""
import argparse
import json
import sys
import time


def objects(text):
    """The top-level JSON objects of `text`, in order (a bare sequence or inside an array)."""
    decoder = json.JSONDecoder()
    at = 0
    while True:
        at = text.find("{", at)
        if at < 0:
            return
        obj, end = decoder.raw_decode(text, at)
        yield text[at:end], obj
        at = end


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("observations")
    parser.add_argument("--hop", type=float, default=0.008, help="seconds per time stamp")
    parser.add_argument("--speed", type=float, default=1.0, help="replay this many times faster")
    args = parser.parse_args()
    if not (args.hop > 0 and args.speed > 0):
        sys.exit("replay_odas: --hop and --speed must be > 0")
    with open(args.observations) as f:
        text = f.read()
    start = time.monotonic()
    out = sys.stdout
    for raw, obj in objects(text):
        due = start + obj["timeStamp"] * args.hop / args.speed
        delay = due - time.monotonic()
        if delay > 0:
            time.sleep(delay)
        out.write(raw + "\n")
        out.flush()


if __name__ == "__main__":
    try:
        main()
    except BrokenPipeError:
        sys.exit(0)
