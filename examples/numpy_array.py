#!/usr/bin/env python3
"""A hidden clap heard by an array given as numpy positions, localized from numpy audio.

The array is a 3 × M array of microphone positions, as pyroomacoustics writes them (two rings of
six, one above the other); diffloc simulates the paper's room with that array and hands back the
recording as an M × N numpy array. The recording then goes through a step of the caller's own in
numpy (a high-pass below 100 Hz and a fan's hum added, as a real robot's recording has), diffloc's
onset front end, the localizer and the score. With a diffloc command line at hand (DIFFLOC_CLI or
build/release/bench/diffloc) it draws the scene from above, offscreen, into top.png.

    PYTHONPATH=build/release/python python3 examples/numpy_array.py [--out DIR]
"""
import argparse
import os
import subprocess
import sys

import numpy as np

import diffloc


def two_rings(radius=0.15, height=0.2, per_ring=6):
    """Microphone positions, 3 × M, metres, in the array's frame."""
    angles = 2 * np.pi * np.arange(per_ring) / per_ring
    rings = [np.stack([radius * np.cos(angles + k * np.pi / per_ring),
                       radius * np.sin(angles + k * np.pi / per_ring),
                       np.full(per_ring, z)]) for k, z in enumerate((-height / 2, height / 2))]
    return np.concatenate(rings, axis=1)


def scene_yaml(mics):
    positions = ", ".join(f"[{x:.4f}, {y:.4f}, {z:.4f}]" for x, y, z in mics.T)
    return f"""\
name: numpy-array
description: The paper's hidden clap, heard by a two-ring array
duration_s: 10
seed: 3
room:
  builtin: paper
source:
  signal: clap
  position: [1.5, 5.0, 1.2]
robot:
  position: [3.5, 1.4, 0.6]
frontend:
  kind: onset
  array:
    microphones: [{positions}]
"""


def own_processing(audio, fs, rng):
    """What a caller might do in numpy: a fan's 120 Hz hum, then a high-pass at 100 Hz."""
    t = np.arange(audio.shape[1]) / fs
    audio = audio + 0.02 * np.sin(2 * np.pi * 120 * t + rng.uniform(0, 2 * np.pi, (len(audio), 1)))
    spectrum = np.fft.rfft(audio, axis=1)
    spectrum[:, np.fft.rfftfreq(audio.shape[1], 1 / fs) < 100] = 0
    return np.fft.irfft(spectrum, n=audio.shape[1], axis=1).astype(np.float32)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=".", help="folder for estimates.csv and top.png")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    mics = two_rings()
    scene = diffloc.Scenario.from_yaml(scene_yaml(mics))
    sim = scene.simulate()
    audio = own_processing(sim.audio, sim.fs, np.random.default_rng(7))
    heard = diffloc.doa(audio, sim.fs, mics, onset=True)
    estimates = diffloc.Localizer(scene.localizer_mesh(), seed=1).run(heard, sim.poses)
    score = diffloc.score(estimates, sim.truth)
    print(f"{mics.shape[1]} microphones, {audio.shape[1] / sim.fs:.0f} s of audio, "
          f"{len(heard)} directions heard; {score['estimated_windows']} of "
          f"{score['active_windows']} windows with sound have an estimate; cut-off error "
          f"{score['cutoff_error_m']:.2f} m, mean error {score['mean_l2_m']:.2f} m")

    estimates_csv = os.path.join(args.out, "estimates.csv")
    truth_csv = os.path.join(args.out, "truth.csv")
    with open(estimates_csv, "w") as f:
        f.write(estimates.to_csv())
    with open(truth_csv, "w") as f:
        f.write(sim.truth.to_csv())
    cli = os.environ.get("DIFFLOC_CLI", "build/release/bench/diffloc")
    if os.path.exists(cli):
        mesh_file = os.path.join(args.out, "localizer_mesh.ply")
        scene.localizer_mesh().save(mesh_file)
        pose = ",".join(f"{v:g}" for v in sim.poses[0, 1:4])
        subprocess.run([cli, "render", "scene-top", "--mesh", mesh_file, "--pose", pose,
                        "--estimates", estimates_csv, "--truth", truth_csv,
                        "--out", os.path.join(args.out, "top.png")], check=True)
    else:
        print(f"no diffloc command line at {cli}: top.png not drawn", file=sys.stderr)


if __name__ == "__main__":
    main()
