# Beyond the paper: an L-shaped corridor, the source around the corner.
name: l-corridor-clap
description: Clapping source around the corner of an L-shaped corridor
duration_s: 30
seed: 4
room:
  builtin: l-corridor
source:
  signal: clap
  position: [7.0, 6.0, 1.2]
robot:
  position: [1.5, 1.0, 0.6]
