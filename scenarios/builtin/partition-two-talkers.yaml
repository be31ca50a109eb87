# Beyond the paper (issue 28): the absorbing room of partition-clap with a talker on either side
# of the screen — a man 0.6 m behind it (hidden from the robot) and a woman on the robot's side,
# in view. Both speak throughout, in their own spurts.
name: partition-two-talkers
description: Two talkers on either side of a thin partition, one hidden, one in view
duration_s: 30
seed: 1
room:
  size: [8, 6, 3]
  floor_material: carpet
  wall_material: ceiling_tile
  ceiling_material: ceiling_tile
  obstacles:
    - {center: [4.0, 3.0], size: [0.0, 3.0, 2.2], material: wood}
localizer_mesh:
  reconstructed: true
sources:
  - signal: speech_male
    position: [4.6, 3.3, 1.2]
  - signal: speech_female
    position: [2.6, 5.0, 1.5]
robot:
  position: [1.0, 2.8, 0.6]
