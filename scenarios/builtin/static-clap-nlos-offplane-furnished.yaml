# static-clap-nlos-offplane in the furnished room of static-clap-nlos-furnished (carpeted
# floor, wood-panelled walls and box): the source 0.4 m off the box's plane of symmetry.
name: static-clap-nlos-offplane-furnished
description: static-clap-nlos-furnished with the source 0.4 m off the box's plane of symmetry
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
  position: [3.1, 5.4, 1.2]
robot:
  position: [3.5, 1.4, 0.6]
