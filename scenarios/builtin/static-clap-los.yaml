# Beyond the paper: a reference in line of sight — the clapping source in view beside the box
# (the direct path passes west of it), through the geometric front end.
name: static-clap-los
description: Clapping source in view beside the obstacle, geometric front end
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
