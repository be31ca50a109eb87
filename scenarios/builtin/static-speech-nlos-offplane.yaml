# static-speech-nlos with the talker 0.4 m off the box's plane of symmetry, as
# static-clap-nlos-offplane moves the clap: one edge's path is shorter, so the first sound of a
# syllable is one path (issue 24's target scene, heard through the onset front end).
name: static-speech-nlos-offplane
description: static-speech-nlos with the talker 0.4 m off the box's plane of symmetry
duration_s: 30
seed: 2
room:
  builtin: paper
source:
  signal: speech_male
  position: [3.1, 5.4, 1.2]
robot:
  position: [3.5, 1.4, 0.6]
