# static-clap-nlos-srp with the onset front end (DESIGN §6.5): besides the ordinary 8 ms hops, the first
# arrivals after each clap's onset from 4 ms frames, each with its delay after the first.
name: static-clap-nlos-onset
description: static-clap-nlos through audio and SRP-PHAT (8-mic 0.3 m cube), with onsets
duration_s: 30
seed: 1
room:
  builtin: paper
localizer_mesh:
  reconstructed: true   # what RTAB-Map + MeshLab would give: 0.25 m grid, 1 cm jitter
source:
  signal: clap
  position: [3.5, 5.4, 1.2]
robot:
  position: [3.5, 1.4, 0.6]
frontend:
  kind: onset
