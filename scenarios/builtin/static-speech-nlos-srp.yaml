# The paper's speech case heard through the signal-level front end (audio + SRP-PHAT): male
# speech behind the box, 30 s, at normal vocal effort (62 dB SPL at 1 m).
name: static-speech-nlos-srp
description: static-speech-nlos through audio and SRP-PHAT (8-mic 0.3 m cube)
duration_s: 30
seed: 2
room:
  builtin: paper
source:
  signal: speech_male
  position: [3.5, 5.4, 1.2]
robot:
  position: [3.5, 1.4, 0.6]
frontend: srp-phat
