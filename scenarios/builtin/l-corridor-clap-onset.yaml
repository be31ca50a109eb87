# l-corridor-clap heard through audio, SRP-PHAT and the onset front end (DESIGN §6.5): every
# arrival passes the corner's edge, so directions alone leave the range open; delays close it.
name: l-corridor-clap-onset
description: Clapping source around the corner of an L-shaped corridor, through audio and the onset front end
duration_s: 30
seed: 4
room:
  builtin: l-corridor
source:
  signal: clap
  position: [7.0, 6.0, 1.2]
robot:
  position: [1.5, 1.0, 0.6]
frontend:
  kind: onset
