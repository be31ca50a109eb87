// diffloc: a uniform grid over wedges, so that a ray's diffraction test looks only at the
// wedges near it (DESIGN §10: no scan of every wedge for every ray on a mesh with thousands).
#pragma once

#include <vector>

#include "core/wedge.h"

namespace diffloc {

class WedgeIndex {
 public:
  // Cells of `cell_m` metres over the wedges' bounds (larger where that would make more than
  // kMaxCells); each wedge is listed in every cell its segment's bounding box touches.
  explicit WedgeIndex(const std::vector<Wedge>& wedges, double cell_m = 0.5);

  // Indices of the wedges whose own bounding boxes meet the box, each once, in increasing order.
  // Meshes with few wedges (a box room has 8) and boxes over much of the grid are scanned
  // directly; the rest through the grid.
  std::vector<int> Query(const Box3& box) const;

  static constexpr std::size_t kDirectScanMax = 64;
  // At most about this many cells: on a mesh so large that `cell_m` would give more, the cells
  // are made larger.
  static constexpr double kMaxCells = 1 << 21;
  // Boxes over at least 1/kDirectScanCellFraction of the grid's cells are scanned directly too.
  static constexpr long long kDirectScanCellFraction = 8;
  std::size_t size() const { return num_wedges_; }

 private:
  Eigen::Vector3i Cell(const Vec3& p) const;
  Box3 bounds_;
  double cell_ = 0.5;
  Eigen::Vector3i dims_ = Eigen::Vector3i::Ones();
  std::vector<std::vector<int>> cells_;
  std::vector<Box3> wedge_boxes_;
  std::size_t num_wedges_ = 0;
};

}  // namespace diffloc
