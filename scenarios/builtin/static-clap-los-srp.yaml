# Beyond the paper: a reference in line of sight — the clapping source in view beside the box
# (the direct path passes west of it), heard through audio and SRP-PHAT.
name: static-clap-los-srp
description: Clapping source in view beside the obstacle, through audio and SRP-PHAT
duration_s: 30
seed: 4
room:
  builtin: paper
localizer_mesh:
  reconstructed: true
source:
  signal: clap
  position: [1.5, 5.0, 1.2]
robot:
  position: [3.5, 1.4, 0.6]
frontend: srp-phat
