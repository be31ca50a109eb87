# Beyond the paper: static-clap-nlos in the same room furnished — a carpeted floor and
# wood-panelled walls (the bare concrete and plaster of the paper room ring for 3–4 s; these
# bring Eyring's T60 to 1.3 s at 500 Hz and 0.6 s at 2 kHz, nearer a lab's). The grid hears it
# through the audio front ends only (scenarios/grid/suite.yaml).
name: static-clap-nlos-furnished
description: static-clap-nlos in the same room with a carpeted floor and wood-panelled walls
duration_s: 30
seed: 1
room:
  size: [7, 7, 3]
  floor_material: carpet
  wall_material: wood
  ceiling_material: plaster
  obstacles:
    - {center: [3.5, 3.5], size: [1.6, 0.8, 2.0], material: wood}
localizer_mesh:
  reconstructed: true
source:
  signal: clap
  position: [3.5, 5.4, 1.2]
robot:
  position: [3.5, 1.4, 0.6]
