# two-rooms-speech heard from audio through the onset front end: the talker in the next room,
# heard round the doorway's edges.
name: two-rooms-speech-onset
description: two-rooms-speech through audio and the onset front end
duration_s: 30
seed: 5
room:
  builtin: two-rooms
source:
  signal: speech_male
  position: [6.5, 0.8, 1.2]
robot:
  position: [1.5, 1.5, 0.6]
frontend:
  kind: onset
