#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "constraints/sample_hinge_cost.h"
#include "geometry/proxy_sdf.h"
#include "geometry/surface_samples.h"

namespace cogform {

// COLLISION, the default between unconnected parts: every sample ball of a stays d_gap clear of
// b's proxy and every sample ball of b of a's proxy (paper 5.2.2).
//   r_i = min(dist_b(l_i) - rho_i - d_gap, 0)   l, rho: sample centre and ball radius (mm)
// blocks: x_a (3), d_a (3), s_a (4), x_b (3), d_b (3), s_b (4); one residual per sample.
// One part's samples, shared by every pair it is in (a 500-part template has 125,000 pairs, and
// each pair's term holds two measures: copies were 2.2 GB).
using SampleSet = std::shared_ptr<const std::vector<SampleCoefficients>>;
inline SampleSet ShareSamples(std::vector<SampleCoefficients> samples) {
  return std::make_shared<const std::vector<SampleCoefficients>>(std::move(samples));
}

// How far a part's samples and its proxy reach from its position, as multiples of the proxy's
// half length h and radius r: every sample ball and the proxy itself (a cylinder or capsule of
// radius r about a core of half length h) lie within along * |h| + across * |r| of it. The
// broad phase's bound: two parts farther apart than their reaches plus the gap cannot collide.
struct SampleReach {
  double along = 1, across = 1;
};
inline SampleReach SampleReachOf(const std::vector<SampleCoefficients>& samples) {
  SampleReach reach;
  for (const auto& c : samples) {
    reach.along = std::max(reach.along, std::abs(c.along));
    reach.across = std::max(reach.across, std::abs(c.radial) + std::abs(c.ball));
  }
  return reach;
}
// That reach in mm for a part of the kind with scalars s (infinite for a half-space).
inline double ReachDistance(ComponentKind kind, const SampleReach& reach, const double* s) {
  if (KindInfo(kind).proxy == ProxyShape::kHalfSpace) return std::numeric_limits<double>::infinity();
  double r, h;
  ProxyDimensions(kind, s, &r, &h);
  return reach.along * std::abs(h) + reach.across * std::abs(r);
}

struct CollisionPair {
  static constexpr int kNumBlocks = 6;
  static constexpr int kBlockSizes[kNumBlocks] = {3, 3, 4, 3, 3, 4};
  static constexpr int kParameters = 20;

  ComponentKind kind_a, kind_b;
  SampleSet samples_a, samples_b;  // never null
  double gap;  // d_gap, plus the solver slack when solving (see constraint_term.h)
  // Per residual, when not empty: the sample is held by a smoothed hinge of width w = kHoldWidth,
  //   r_i = s (s <= -w),  -(w - s)^2 / 4w (|s| < w),  0 (s >= w)     s: slack, C1 throughout
  // which keeps a gradient on the clear side, close to the contact. A drag step holds the
  // samples its dragged part was pushed into: the projection's proximal anchor pulls the other
  // part back towards where it started, and with the plain hinge (zero, no gradient, once the
  // contact is cleared) every Gauss-Newton step fell back into the collision and the trust
  // region shrank for a dozen iterations (TAPPING in the hand: 383 iterations over the script,
  // 144 with the hold).
  std::vector<char> holds;
  static constexpr double kHoldWidth = 0.05;  // mm; 0.01 and 0.2 measured alike

  const std::vector<SampleCoefficients>& a() const { return *samples_a; }
  const std::vector<SampleCoefficients>& b() const { return *samples_b; }
  int num_residuals() const { return static_cast<int>(a().size() + b().size()); }

  // Clearance of sample i beyond d_gap (mm, negative when it collides): the residual before the
  // hinge.
  template <typename T>
  T Slack(int i, T const* const* b) const {
    T p[3], rho;
    int na = static_cast<int>(a().size());
    if (i < na) {
      SampleWorld(kind_a, a()[i], b[0], b[1], b[2], p, &rho);
      return ProxyDistance(kind_b, p, b[3], b[4], b[5]) - rho - gap;
    }
    SampleWorld(kind_b, this->b()[i - na], b[3], b[4], b[5], p, &rho);
    return ProxyDistance(kind_a, p, b[0], b[1], b[2]) - rho - gap;
  }
  // Every sample's Slack at once (out: num_residuals() values), each part placed once: what the
  // broad phase and the validity checks need, several times per solver step.
  void Slacks(double const* const* b, double* out) const {
    PlacedProxy pa = PlaceProxy(kind_a, b[0], b[1], b[2]), pb = PlaceProxy(kind_b, b[3], b[4], b[5]);
    const std::vector<SampleCoefficients>& sa = a();
    const std::vector<SampleCoefficients>& sb = this->b();
    const int na = static_cast<int>(sa.size());
    double p[3], rho;
    for (int i = 0; i < na; ++i) {
      SampleWorld(pa, sa[i], p, &rho);
      out[i] = ProxyDistance(pb, p) - rho - gap;
    }
    for (size_t i = 0; i < sb.size(); ++i) {
      SampleWorld(pb, sb[i], p, &rho);
      out[na + i] = ProxyDistance(pa, p) - rho - gap;
    }
  }
  template <typename T>
  T Residual(int i, T const* const* b) const {
    T slack = Slack(i, b);
    if (holds.empty() || !holds[i]) return Hinge(slack);
    if (slack >= T(kHoldWidth)) return T(0);
    if (slack <= T(-kHoldWidth)) return slack;
    T u = T(kHoldWidth) - slack;
    return -u * u / (4 * kHoldWidth);
  }
  // The same pair restricted to some of its samples (indices as in Residual, ascending), holding
  // those whose held flag (one per index) is set.
  CollisionPair Subset(const std::vector<int>& indices, const std::vector<char>& held = {}) const {
    std::vector<SampleCoefficients> sa, sb;
    const int na = static_cast<int>(a().size());
    for (int i : indices) (i < na ? sa : sb).push_back(i < na ? a()[i] : b()[i - na]);
    CollisionPair p{kind_a, kind_b, ShareSamples(std::move(sa)), ShareSamples(std::move(sb)), gap, {}};
    if (std::find(held.begin(), held.end(), 1) != held.end()) p.holds = held;
    return p;
  }

  static ceres::CostFunction* Create(CollisionPair pair) {
    return new SampleHingeCost<CollisionPair>(std::make_unique<CollisionPair>(std::move(pair)));
  }
};

}  // namespace cogform
