# The paper's speech case: male speech at the same place behind the box, 30 s.
name: static-speech-nlos
description: Male speech behind the obstacle of the paper's room
duration_s: 30
seed: 2
room:
  builtin: paper
source:
  signal: speech_male
  position: [3.5, 5.4, 1.2]
robot:
  position: [3.5, 1.4, 0.6]
