# Beyond the paper: a cluttered lab; the source is behind a tall cabinet.
name: cluttered-clap
description: Clapping source behind a cabinet in a room with desks and a shelf
duration_s: 30
seed: 6
room:
  builtin: cluttered
source:
  signal: clap
  position: [2.0, 5.5, 1.2]
robot:
  position: [1.2, 1.0, 0.6]
