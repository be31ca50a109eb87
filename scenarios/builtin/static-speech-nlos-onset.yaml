# The paper's speech case (static-speech-nlos) heard from audio through the onset front end: male
# speech behind the box, on its plane of symmetry, where the first sound of each syllable is two
# equal arrivals around the box's two vertical edges (issue 24).
name: static-speech-nlos-onset
description: static-speech-nlos through audio and the onset front end (syllable onsets)
duration_s: 30
seed: 2
room:
  builtin: paper
source:
  signal: speech_male
  position: [3.5, 5.4, 1.2]
robot:
  position: [3.5, 1.4, 0.6]
frontend:
  kind: onset
