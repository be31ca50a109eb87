# static-clap-nlos-srp-furnished with the onset front end (DESIGN §6.5): besides the ordinary 8 ms hops, the first
# arrivals after each clap's onset from 4 ms frames, each with its delay after the first.
name: static-clap-nlos-onset-furnished
description: static-clap-nlos-srp in the same room with a carpeted floor and wood-panelled walls, with onsets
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
frontend:
  kind: onset
