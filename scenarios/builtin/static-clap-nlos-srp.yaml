# The paper's static case heard through the signal-level front end (DESIGN §6.4): the 8-mic
# cube's audio (paths + diffuse tail + noise) and SRP-PHAT directions, as a real robot hears it.
name: static-clap-nlos-srp
description: static-clap-nlos through audio and SRP-PHAT (8-mic 0.3 m cube)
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
frontend: srp-phat
