#include "core/wedge_index.h"

#include <algorithm>
#include <cmath>

namespace diffloc {

WedgeIndex::WedgeIndex(const std::vector<Wedge>& wedges, double cell_m)
    : cell_(cell_m), num_wedges_(wedges.size()) {
  for (const Wedge& w : wedges) bounds_.extend(w.a).extend(w.b);
  if (wedges.empty()) bounds_ = Box3(Vec3::Zero(), Vec3::Zero());
  const Vec3 size = bounds_.sizes();
  // Cells grow where `cell_m` would make more than kMaxCells of them (a huge or mis-scaled
  // mesh): the answers are the same, only the grid is coarser.
  const double cells_at_cell_m = (size / cell_).array().ceil().max(1.0).prod();
  if (!(cells_at_cell_m <= kMaxCells)) cell_ *= std::cbrt(cells_at_cell_m / kMaxCells) * (1 + 1e-9);
  if (!std::isfinite(cell_) || cell_ <= 0) cell_ = 1.0;
  for (int k = 0; k < 3; ++k)
    dims_[k] = std::max(1, static_cast<int>(std::ceil(size[k] / cell_)) + 1);
  cells_.resize(static_cast<std::size_t>(dims_.prod()));
  for (std::size_t i = 0; i < wedges.size(); ++i) {
    const Box3 box = Box3(wedges[i].a).extend(wedges[i].b);
    wedge_boxes_.push_back(box);
    const Eigen::Vector3i lo = Cell(box.min()), hi = Cell(box.max());
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z)
          cells_[(static_cast<std::size_t>(z) * dims_.y() + y) * dims_.x() + x].push_back(
              static_cast<int>(i));
  }
}

Eigen::Vector3i WedgeIndex::Cell(const Vec3& p) const {
  Eigen::Vector3i c;
  for (int k = 0; k < 3; ++k)
    c[k] = std::clamp(static_cast<int>(std::floor((p[k] - bounds_.min()[k]) / cell_)), 0,
                      dims_[k] - 1);
  return c;
}

std::vector<int> WedgeIndex::Query(const Box3& box) const {
  std::vector<int> out;
  if (num_wedges_ == 0 || box.isEmpty()) return out;
  // Boxes that miss the wedges' bounds entirely find nothing.
  const Box3 grown(bounds_.min() - Vec3::Constant(1e-9), bounds_.max() + Vec3::Constant(1e-9));
  if (!grown.intersects(box)) return out;
  const Eigen::Vector3i lo = Cell(box.min()), hi = Cell(box.max());
  // A box over many cells lists most wedges several times: scanning every wedge's box once is
  // cheaper than gathering, sorting and de-duplicating the cells' lists (a room-sized box of a
  // ray crossing a scan), and gives the same answer.
  const long long cells =
      static_cast<long long>(hi.x() - lo.x() + 1) * (hi.y() - lo.y() + 1) * (hi.z() - lo.z() + 1);
  if (num_wedges_ <= kDirectScanMax || cells * kDirectScanCellFraction >= dims_.prod()) {
    for (std::size_t i = 0; i < num_wedges_; ++i)
      if (wedge_boxes_[i].intersects(box)) out.push_back(static_cast<int>(i));
    return out;
  }
  for (int x = lo.x(); x <= hi.x(); ++x)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int z = lo.z(); z <= hi.z(); ++z) {
        const auto& cell = cells_[(static_cast<std::size_t>(z) * dims_.y() + y) * dims_.x() + x];
        out.insert(out.end(), cell.begin(), cell.end());
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  std::erase_if(out, [&](int i) { return !wedge_boxes_[i].intersects(box); });
  return out;
}

}  // namespace diffloc
