# Beyond the paper (issue 28): the L corridor with a static source and a moving one — the
# clapping source around the corner (as l-corridor-clap) while a man talks as he walks from the
# robot's leg round the corner (0.3 m/s, 7.5 m in 25 s, then stands).
name: l-corridor-clap-walker
description: Clap around the corner of the L corridor while a talker walks round it
duration_s: 30
seed: 4
room:
  builtin: l-corridor
sources:
  - signal: clap
    position: [7.0, 6.0, 1.2]
  - signal: speech_male
    waypoints:
      - [3.0, 1.0, 1.6]
      - [7.0, 1.0, 1.6]
      - [7.0, 4.5, 1.6]
    speed_mps: 0.3
robot:
  position: [1.5, 1.0, 0.6]
