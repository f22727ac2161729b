#include "geometry/axis_map.h"

#include <algorithm>

namespace cogform {

AxisMap AxisMap::Scale(double factor) {
  AxisMap m;
  m.left_slope_ = m.right_slope_ = factor;
  m.Finish();
  return m;
}

AxisMap AxisMap::StretchBeyond(double at, double factor) {
  AxisMap m;
  m.knots_ = {{at, at}};
  m.left_slope_ = 1, m.right_slope_ = factor;
  m.Finish();
  return m;
}

void AxisMap::Finish() {
  slopes_.resize(knots_.size());
  for (size_t i = 0; i + 1 < knots_.size(); ++i)
    slopes_[i] = (knots_[i + 1].y - knots_[i].y) / (knots_[i + 1].x - knots_[i].x);
  slopes_.back() = right_slope_;
}

AxisMap AxisMap::Then(const AxisMap& next) const {
  // The composite bends where this map does and where this map reaches one of next's knots.
  std::vector<double> xs;
  for (const Knot& k : knots_) xs.push_back(k.x);
  const AxisMap inverse = Inverse();
  for (const Knot& k : next.knots_) xs.push_back(inverse(k.x));
  std::sort(xs.begin(), xs.end());
  AxisMap m;
  m.knots_.clear();
  for (double x : xs)
    if (m.knots_.empty() || x > m.knots_.back().x) m.knots_.push_back({x, next((*this)(x))});
  m.left_slope_ = left_slope_ * next.left_slope_;
  m.right_slope_ = right_slope_ * next.right_slope_;
  m.Finish();
  return m;
}

AxisMap AxisMap::Inverse() const {
  AxisMap m;
  m.knots_.clear();
  for (const Knot& k : knots_) m.knots_.push_back({k.y, k.x});
  m.left_slope_ = 1 / left_slope_, m.right_slope_ = 1 / right_slope_;
  m.Finish();
  return m;
}

double AxisMap::min_slope() const { return std::min(left_slope_, *std::min_element(slopes_.begin(), slopes_.end())); }
double AxisMap::max_slope() const { return std::max(left_slope_, *std::max_element(slopes_.begin(), slopes_.end())); }

bool AxisMap::is_identity() const {
  for (const Knot& k : knots_)
    if (k.x != k.y) return false;
  return min_slope() == 1 && max_slope() == 1;
}

}  // namespace cogform
