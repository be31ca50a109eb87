# Beyond the paper: two rooms joined by a doorway; the talker is in the other room.
name: two-rooms-speech
description: Male speech in the next room, heard through a 1 m doorway
duration_s: 30
seed: 5
room:
  builtin: two-rooms
source:
  signal: speech_male
  position: [6.5, 0.8, 1.2]
robot:
  position: [1.5, 1.5, 0.6]
