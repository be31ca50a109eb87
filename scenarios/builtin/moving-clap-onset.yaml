# moving-clap-srp with the onset front end (DESIGN §6.5): besides the ordinary 8 ms hops, the first
# arrivals after each clap's onset from 4 ms frames, each with its delay after the first.
name: moving-clap-onset
description: moving-clap through audio and SRP-PHAT (8-mic 0.3 m cube), with onsets
duration_s: 70
seed: 3
room:
  builtin: paper
source:
  signal: clap
  waypoints:
    - [2.0, 0.8, 1.2]
    - [0.8, 2.0, 1.2]
    - [0.8, 6.3, 1.2]
    - [2.5, 6.3, 1.2]
    - [3.5, 4.6, 1.2]
    - [4.5, 6.3, 1.2]
    - [6.2, 6.3, 1.2]
    - [6.2, 2.0, 1.2]
    - [5.0, 0.8, 1.2]
  speed_mps: 0.28
robot:
  position: [3.5, 1.4, 0.6]
frontend:
  kind: onset
