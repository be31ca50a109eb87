# Beyond the paper (issue 28): two sources at once in the paper's room — the clapping source
# behind the box (as static-clap-nlos) while a man talks in view of the robot, 2.3 m to its left.
# The array hears their sum; a one-source localizer is pulled between them.
name: static-clap-nlos-talker-los
description: Clap behind the box of the paper's room while a talker speaks in view
duration_s: 30
seed: 1
room:
  builtin: paper
localizer_mesh:
  reconstructed: true
sources:
  - signal: clap
    position: [3.5, 5.4, 1.2]
  - signal: speech_male
    position: [1.4, 2.4, 1.6]
robot:
  position: [3.5, 1.4, 0.6]
