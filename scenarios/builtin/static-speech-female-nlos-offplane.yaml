# static-speech-nlos-offplane with a female voice (pitch 220–280 Hz, female formants), so that
# the onset front end is not judged on one pitch only (issue 24).
name: static-speech-female-nlos-offplane
description: static-speech-nlos-offplane with a female talker
duration_s: 30
seed: 3
room:
  builtin: paper
source:
  signal: speech_female
  position: [3.1, 5.4, 1.2]
robot:
  position: [3.5, 1.4, 0.6]
