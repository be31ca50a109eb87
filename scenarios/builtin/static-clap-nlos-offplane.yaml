# static-clap-nlos with the source 0.4 m off the box's plane of symmetry (x = 3.5). On the
# plane the first sound is two equal arrivals at the same instant around the box's two vertical
# edges, which one short SRP-PHAT frame merges into a phantom, midway or at its mirror behind the
# array (docs/decisions/2026-12-25-on-plane-clap.md); here one edge's path is shorter, so the
# first arrival is one path. Still behind the box: its depth
# blocks the direct path and every single-edge path. Heard through the onset front end.
name: static-clap-nlos-offplane
description: static-clap-nlos with the source 0.4 m off the box's plane of symmetry
duration_s: 30
seed: 1
room:
  builtin: paper
localizer_mesh:
  reconstructed: true   # what RTAB-Map + MeshLab would give: 0.25 m grid, 1 cm jitter
source:
  signal: clap
  position: [3.1, 5.4, 1.2]
robot:
  position: [3.5, 1.4, 0.6]
