#include "fabrication/gear_profile.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <thread>
#include <cstdio>
#include <cstdlib>

namespace cogform {
namespace {

// Simplification of a traced outline: a convex flank loses at most this much to the chords.
constexpr double kOutlineToleranceMm = 0.002;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Eigen::Vector2d ab = b - a;
  double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Exact signed distance to a convex counter-clockwise polygon.
double ConvexDistance(const std::array<Eigen::Vector2d, 4>& v, const Eigen::Vector2d& p) {
  double d = 1e300;
  bool inside = true;
  for (int i = 0; i < 4; ++i) {
    const auto &a = v[i], &b = v[(i + 1) % 4];
    d = std::min(d, SegmentDistance(p, a, b));
    if (Cross(b - a, p - a) < 0) inside = false;
  }
  return inside ? -d : d;
}

// The rack's tooth in its own coordinates: u across the tooth (0 at its middle), y outward from
// the gear measured from the rack's reference line. Rounded at the tip by the fillet radius.
class RackTooth {
 public:
  explicit RackTooth(const RackCutter& c, double pitch) {
    double m = c.module, ta = std::tan(c.pressure_angle), ca = std::cos(c.pressure_angle);
    double w0 = pitch / 4 + c.backlash / 4, depth = c.dedendum * m;
    auto w = [&](double y) { return w0 + y * ta; };
    // The fillet must leave the tip's inner corner a width of zero or more.
    double rho_max = (w(-depth)) / (1 / ca - ta);
    rho_ = std::clamp(c.fillet * m, 0.0, 0.98 * std::max(rho_max, 0.0));
    double yb = -depth + rho_, yt = 4 * m + depth;
    double half_b = w(yb) - rho_ / ca, half_t = w(yt) - rho_ / ca;
    inner_ = {Eigen::Vector2d(-half_b, yb), Eigen::Vector2d(half_b, yb), Eigen::Vector2d(half_t, yt),
              Eigen::Vector2d(-half_t, yt)};
  }
  double Distance(const Eigen::Vector2d& q) const { return ConvexDistance(inner_, q) - rho_; }

 private:
  std::array<Eigen::Vector2d, 4> inner_;
  double rho_ = 0;
};

struct Raster {
  Eigen::Vector2d origin;
  double q;
  int nx, ny;
  std::vector<float> v;
  float& at(int i, int j) { return v[static_cast<size_t>(j) * nx + i]; }
  float at(int i, int j) const { return v[static_cast<size_t>(j) * nx + i]; }
  Eigen::Vector2d point(int i, int j) const { return origin + q * Eigen::Vector2d(i, j); }
};

// Marching squares: the loops of {v < 0}, counter-clockwise around the inside.
std::vector<Polygon2> ContourLoops(const Raster& r) {
  // Crossing on an edge: horizontal edge (i, j)-(i+1, j) has key 2 (j nx + i), vertical (i, j)-(i, j+1) key 2 (j nx + i) + 1.
  auto inside = [&](int i, int j) { return r.at(i, j) < 0; };
  auto crossing = [&](int i0, int j0, int i1, int j1) -> Eigen::Vector2d {
    double a = r.at(i0, j0), b = r.at(i1, j1);
    double t = a / (a - b);
    return r.point(i0, j0) + t * (r.point(i1, j1) - r.point(i0, j0));
  };
  struct Step {
    long long to;
    double x, y;  // where the contour crosses the edge it leaves from
  };
  std::map<long long, Step> next;  // from edge -> the next edge
  for (int j = 0; j + 1 < r.ny; ++j)
    for (int i = 0; i + 1 < r.nx; ++i) {
      bool c[4] = {inside(i, j), inside(i + 1, j), inside(i + 1, j + 1), inside(i, j + 1)};
      int code = c[0] | (c[1] << 1) | (c[2] << 2) | (c[3] << 3);
      if (code == 0 || code == 15) continue;
      // Edges: 0 bottom, 1 right, 2 top, 3 left.
      long long key[4] = {2LL * (static_cast<long long>(j) * r.nx + i), 2LL * (static_cast<long long>(j) * r.nx + i + 1) + 1,
                          2LL * (static_cast<long long>(j + 1) * r.nx + i), 2LL * (static_cast<long long>(j) * r.nx + i) + 1};
      Eigen::Vector2d pt[4] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
      bool has[4] = {c[0] != c[1], c[1] != c[2], c[2] != c[3], c[3] != c[0]};
      if (has[0]) pt[0] = crossing(i, j, i + 1, j);
      if (has[1]) pt[1] = crossing(i + 1, j, i + 1, j + 1);
      if (has[2]) pt[2] = crossing(i + 1, j + 1, i, j + 1);
      if (has[3]) pt[3] = crossing(i, j + 1, i, j);
      // Pairs of edges joined in this cell, each around the corner between them (edge e and e+1
      // share corner e+1).
      std::vector<std::pair<int, int>> pairs;
      int count = has[0] + has[1] + has[2] + has[3];
      if (count == 2) {
        int e[2] = {0, 0}, n = 0;
        for (int k = 0; k < 4; ++k)
          if (has[k]) e[n++] = k;
        pairs.push_back({e[0], e[1]});
      } else {
        double centre = 0.25 * (r.at(i, j) + r.at(i + 1, j) + r.at(i + 1, j + 1) + r.at(i, j + 1));
        // Corners that differ from the centre are cut off on their own.
        bool centre_inside = centre < 0;
        if (c[1] != centre_inside) pairs.push_back({0, 1}), pairs.push_back({2, 3});
        else pairs.push_back({1, 2}), pairs.push_back({3, 0});
      }
      const bool corner_inside[4] = {c[0], c[1], c[2], c[3]};
      for (auto [a, b] : pairs) {
        // Orient with the inside on the left: test a corner next to edge a.
        Eigen::Vector2d corners[4] = {r.point(i, j), r.point(i + 1, j), r.point(i + 1, j + 1), r.point(i, j + 1)};
        int k = (a + 1) % 4;  // the corner after edge a
        bool k_inside = corner_inside[k];
        double side = Cross(pt[b] - pt[a], corners[k] - pt[a]);
        bool forward = (side > 0) == k_inside;
        if (forward) next[key[a]] = Step{key[b], pt[a].x(), pt[a].y()};
        else next[key[b]] = Step{key[a], pt[b].x(), pt[b].y()};
      }
    }
  std::vector<Polygon2> loops;
  while (!next.empty()) {
    Polygon2 loop;
    long long start = next.begin()->first, at = start;
    for (size_t guard = 0, limit = next.size(); guard <= limit; ++guard) {
      auto it = next.find(at);
      if (it == next.end()) break;
      loop.emplace_back(it->second.x, it->second.y);
      at = it->second.to;
      next.erase(it);
      if (at == start) break;
    }
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace

PitchCurve PitchCurve::Circle(double radius, int points) {
  PitchCurve c;
  for (int i = 0; i < points; ++i) {
    double a = 2 * M_PI * i / points;
    c.points_.emplace_back(radius * std::cos(a), radius * std::sin(a));
    c.angles_.push_back(a);
  }
  c.cumulative_.push_back(0);
  for (int i = 0; i < points; ++i) c.cumulative_.push_back(c.cumulative_.back() + (c.points_[(i + 1) % points] - c.points_[i]).norm());
  return c;
}

PitchCurve PitchCurve::EllipseAboutFocus(double a, double e, int points) {
  PitchCurve c;
  for (int i = 0; i < points; ++i) {
    double q = 2 * M_PI * i / points, r = a * (1 - e * e) / (1 + e * std::cos(q));
    c.points_.emplace_back(r * std::cos(q), r * std::sin(q));
    c.angles_.push_back(q);
  }
  c.cumulative_.push_back(0);
  for (int i = 0; i < points; ++i) c.cumulative_.push_back(c.cumulative_.back() + (c.points_[(i + 1) % points] - c.points_[i]).norm());
  return c;
}

void PitchCurve::At(double s, Eigen::Vector2d* point, Eigen::Vector2d* tangent) const {
  double L = length();
  s = std::fmod(s, L);
  if (s < 0) s += L;
  int n = static_cast<int>(points_.size());
  int i = static_cast<int>(std::upper_bound(cumulative_.begin(), cumulative_.end(), s) - cumulative_.begin()) - 1;
  i = std::clamp(i, 0, n - 1);
  double seg = cumulative_[i + 1] - cumulative_[i];
  double f = seg > 0 ? (s - cumulative_[i]) / seg : 0;
  const Eigen::Vector2d &a = points_[i], &b = points_[(i + 1) % n];
  *point = a + f * (b - a);
  // Tangents at the points (central differences), interpolated: smooth along the curve.
  auto vertex_tangent = [&](int k) -> Eigen::Vector2d {
    return (points_[(k + 1) % n] - points_[(k + n - 1) % n]).normalized();
  };
  *tangent = ((1 - f) * vertex_tangent(i) + f * vertex_tangent((i + 1) % n)).normalized();
}

double PitchCurve::Distance(const Eigen::Vector2d& p) const {
  int n = static_cast<int>(points_.size());
  double q = std::atan2(p.y(), p.x());
  while (q < angles_.front()) q += 2 * M_PI;
  while (q >= angles_.front() + 2 * M_PI) q -= 2 * M_PI;
  int i = static_cast<int>(std::upper_bound(angles_.begin(), angles_.end(), q) - angles_.begin()) - 1;
  i = std::clamp(i, 0, n - 1);
  // Inside when closer to the centre than the curve along the same ray.
  const Eigen::Vector2d &a = points_[i], &b = points_[(i + 1) % n];
  bool inside = Cross(b - a, p - a) > 0;
  // The closest point is no farther than a is, so it lies within twice that of a.
  double bound = (p - a).norm(), best = bound;
  for (int dir = -1; dir <= 1; dir += 2)
    for (int k = 0; k < n; ++k) {
      int j = ((i + dir * k) % n + n) % n, j1 = (j + 1) % n;
      best = std::min(best, SegmentDistance(p, points_[j], points_[j1]));
      if (k > 1 && (points_[j] - a).norm() > 2 * bound + (points_[j1] - points_[j]).norm()) break;
    }
  return inside ? -best : best;
}

double PitchCurve::RadialOffset(const Eigen::Vector2d& p) const {
  int n = static_cast<int>(points_.size());
  double q = std::atan2(p.y(), p.x());
  while (q < angles_.front()) q += 2 * M_PI;
  while (q >= angles_.front() + 2 * M_PI) q -= 2 * M_PI;
  int i = std::clamp(static_cast<int>(std::upper_bound(angles_.begin(), angles_.end(), q) - angles_.begin()) - 1, 0, n - 1);
  const Eigen::Vector2d &a = points_[i], &b = points_[(i + 1) % n];
  // Where the ray from the centre through p crosses the segment a-b.
  Eigen::Vector2d dir = p.norm() > 0 ? Eigen::Vector2d(p.normalized()) : Eigen::Vector2d(1, 0);
  double denom = Cross(dir, b - a);
  double t = std::abs(denom) > 1e-300 ? Cross(a, b - a) / denom : a.norm();
  return p.norm() - t;
}

double ProfileShiftFor(double teeth) { return std::clamp(1 - teeth / 17.0, 0.0, 0.6); }

namespace {

// The gear's signed distance (negative in the material) on a raster over box: its blank less the
// rack at every rolling position with contact in [s_from, s_to] (arc length; may pass 0).
Raster Envelope(const PitchCurve& curve, double pitch, const RackCutter& c, double q, double s_from, double s_to,
                const Box3& box) {
  double m = c.module;
  double tip = (c.addendum + c.profile_shift) * m;  // the blank's reach outside the pitch curve
  Raster raster;
  raster.q = q;
  raster.origin = Eigen::Vector2d(box.min.x(), box.min.y());
  raster.nx = static_cast<int>(std::ceil(box.size().x() / q)) + 1;
  raster.ny = static_cast<int>(std::ceil(box.size().y() / q)) + 1;
  raster.v.assign(static_cast<size_t>(raster.nx) * raster.ny, 0.f);
  RackTooth tooth(c, pitch);
  double y_ref = c.profile_shift * m;  // the rack's reference line, outside the pitch curve
  double y_lo = y_ref - c.dedendum * m - 2 * q, y_hi = tip + 2 * q;
  double window = 0.5 * pitch + 1.5 * m;
  double ds = std::min(3 * q, pitch / 40);
  int placements = static_cast<int>(std::ceil((s_to - s_from) / ds)) + 1;
  unsigned threads = std::max(1u, std::min(std::thread::hardware_concurrency(), 8u));
  threads = std::min<unsigned>(threads, std::max(1, raster.ny / 16));
  // Rows are split among threads: each owns its rows of the raster, so no two write one cell.
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      int j0 = static_cast<int>(raster.ny * t / threads), j1 = static_cast<int>(raster.ny * (t + 1) / threads);
      // The blank: the pitch curve grown by the addendum; exact near its edge, a bound elsewhere.
      for (int j = j0; j < j1; ++j)
        for (int i = 0; i < raster.nx; ++i) {
          Eigen::Vector2d p = raster.point(i, j);
          double radial = curve.RadialOffset(p);
          bool near_tip = std::abs(radial - tip) < 0.5 * m + 4 * q;
          raster.at(i, j) = static_cast<float>((near_tip ? curve.Distance(p) : radial) - tip);
        }
      std::vector<float> rack(static_cast<size_t>(raster.nx) * std::max(0, j1 - j0), 1e30f);
      for (int k = 0; k < placements; ++k) {
        double s = s_from + k * ds;
        Eigen::Vector2d e, tgt;
        curve.At(s, &e, &tgt);
        Eigen::Vector2d nrm(tgt.y(), -tgt.x());
        Box3 b;
        for (double x : {-window, window})
          for (double y : {y_lo, y_hi}) {
            Eigen::Vector2d w = e + x * tgt + y * nrm;
            b.Extend(Eigen::Vector3d(w.x(), w.y(), 0));
          }
        int i_lo = std::max(0, static_cast<int>(std::floor((b.min.x() - raster.origin.x()) / q)));
        int i_hi = std::min(raster.nx - 1, static_cast<int>(std::ceil((b.max.x() - raster.origin.x()) / q)));
        int jj_lo = std::max(j0, static_cast<int>(std::floor((b.min.y() - raster.origin.y()) / q)));
        int jj_hi = std::min(j1 - 1, static_cast<int>(std::ceil((b.max.y() - raster.origin.y()) / q)));
        for (int j = jj_lo; j <= jj_hi; ++j)
          for (int i = i_lo; i <= i_hi; ++i) {
            Eigen::Vector2d d = raster.point(i, j) - e;
            double x = d.dot(tgt), y = d.dot(nrm);
            if (std::abs(x) > window || y < y_lo || y > y_hi) continue;
            // The rack's material coordinate here, and its nearest tooth (teeth at pitch/2 + k pitch).
            double xi = s + x - 0.5 * pitch;
            double u = xi - pitch * std::round(xi / pitch);
            float v = static_cast<float>(tooth.Distance(Eigen::Vector2d(u, y - y_ref)));
            float& slot = rack[static_cast<size_t>(j - j0) * raster.nx + i];
            slot = std::min(slot, v);
          }
      }
      for (int j = j0; j < j1; ++j)
        for (int i = 0; i < raster.nx; ++i) {
          float& g = raster.at(i, j);
          g = std::max(g, -rack[static_cast<size_t>(j - j0) * raster.nx + i]);
          if (g == 0) g = 1e-9f;
        }
    });
  for (auto& th : pool) th.join();
  // A closed border, so every contour closes.
  for (int i = 0; i < raster.nx; ++i) raster.at(i, 0) = raster.at(i, raster.ny - 1) = 1;
  for (int j = 0; j < raster.ny; ++j) raster.at(0, j) = raster.at(raster.nx - 1, j) = 1;
  return raster;
}

const Polygon2* LargestLoop(const std::vector<Polygon2>& loops) {
  const Polygon2* best = nullptr;
  double best_area = 0;
  for (const auto& l : loops) {
    double a = SignedArea(l);
    if (a > best_area) best_area = a, best = &l;
  }
  return best;
}

}  // namespace

Result<Polygon2> GenerateGearOutline(const PitchCurve& curve, int teeth, const RackCutter& c, double pixel) {
  double m = c.module;
  if (!(m > 0) || teeth < 3) return MakeError("a gear needs a positive module and at least 3 teeth");
  double L = curve.length(), pitch = L / teeth;
  if (std::abs(pitch - M_PI * m) > 1e-6 * std::max(1.0, pitch))
    return MakeError("the pitch curve's length " + std::to_string(L) + " mm does not hold " + std::to_string(teeth) +
                     " teeth of module " + std::to_string(m));
  double q = pixel > 0 ? pixel : m / 40;
  Box3 box;
  for (const auto& p : curve.points()) box.Extend(Eigen::Vector3d(p.x(), p.y(), 0));
  double pad = (c.addendum + std::max(c.profile_shift, 0.0)) * m + 4 * q;
  box.Extend(box.min - Eigen::Vector3d(pad, pad, 0));
  box.Extend(box.max + Eigen::Vector3d(pad, pad, 0));
  if (box.size().x() * box.size().y() / (q * q) > 6e7) return MakeError("the gear is too large for its raster");
  Raster raster = Envelope(curve, pitch, c, q, 0, L, box);
  std::vector<Polygon2> loops = ContourLoops(raster);
  const Polygon2* best = LargestLoop(loops);
  if (!best) return MakeError("the gear's outline could not be traced");
  return Simplify(*best, std::min(q / 8, kOutlineToleranceMm));
}

Result<std::vector<Eigen::Vector2d>> GenerateToothPiece(double radius, double teeth, const RackCutter& c, double pixel) {
  double m = c.module;
  if (!(m > 0) || !(teeth >= 3) || !(radius > 0)) return MakeError("a gear needs a positive module and at least 3 teeth");
  if (std::abs(2 * M_PI * radius / teeth - M_PI * m) > 1e-6 * m)
    return MakeError("the pitch radius does not match the module and teeth");
  double q = pixel > 0 ? pixel : m / 40;
  double pitch = M_PI * m, half = M_PI / teeth;
  double root = radius + (c.profile_shift - c.dedendum) * m;
  if (root <= 2 * q) return MakeError("the gear's root circle is below its centre: too few teeth for the dedendum");
  PitchCurve circle = PitchCurve::Circle(radius);
  double tip = radius + (c.addendum + std::max(c.profile_shift, 0.0)) * m + 4 * q;
  // The sector of one tooth (its centre on +x), between the two space centres.
  Box3 box;
  double inner = std::max(0.0, root - 4 * q);
  for (double a : {-half, 0.0, half})
    for (double r : {inner, tip}) box.Extend(Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0));
  box.Extend(Eigen::Vector3d(tip, 0, 0));
  box.Extend(box.min - Eigen::Vector3d(4 * q, 4 * q, 0));
  box.Extend(box.max + Eigen::Vector3d(4 * q, 4 * q, 0));
  double reach = 0.5 * pitch + 2 * m;  // rolling positions that can touch the sector
  Raster raster = Envelope(circle, pitch, c, q, -(0.5 * pitch + reach), 0.5 * pitch + reach, box);
  // Keep only the wedge of the tooth and the ring above the inner edge: the rest is artificial.
  for (int j = 0; j < raster.ny; ++j)
    for (int i = 0; i < raster.nx; ++i) {
      Eigen::Vector2d p = raster.point(i, j);
      double wedge = std::max(std::sin(-half) * p.x() - std::cos(-half) * p.y(), std::cos(half) * p.y() - std::sin(half) * p.x());
      double ring = inner - p.norm();
      raster.at(i, j) = std::max({raster.at(i, j), static_cast<float>(wedge), static_cast<float>(ring)});
      if (raster.at(i, j) == 0) raster.at(i, j) = 1e-9f;
    }
  std::vector<Polygon2> loops = ContourLoops(raster);
  const Polygon2* loop = LargestLoop(loops);
  if (!loop) return MakeError("the gear's tooth could not be traced");
  // The run of the loop strictly inside the wedge and above the root, from the -half side to the
  // +half side; then its ends put exactly on the root circle at the space centres.
  int n = static_cast<int>(loop->size());
  double eps = 1.5 * q / root;
  auto inner_point = [&](int k) {
    const Eigen::Vector2d& p = (*loop)[((k % n) + n) % n];
    double a = std::atan2(p.y(), p.x());
    return std::abs(a) < half - eps && p.norm() > root - 1.5 * q;
  };
  int start = -1;
  for (int k = 0; k < n; ++k)
    if (!inner_point(k - 1) && inner_point(k)) {
      start = k;
      break;
    }
  if (start < 0) return MakeError("the gear's tooth could not be traced");
  std::vector<Eigen::Vector2d> piece;
  piece.emplace_back(root * std::cos(-half), root * std::sin(-half));
  for (int k = start; inner_point(k) && static_cast<int>(piece.size()) <= n; ++k) piece.push_back((*loop)[k % n]);
  piece.emplace_back(root * std::cos(half), root * std::sin(half));
  if (std::atan2(piece[1].y(), piece[1].x()) > std::atan2(piece[piece.size() - 2].y(), piece[piece.size() - 2].x()))
    return MakeError("the gear's tooth was traced the wrong way round");
  return SimplifyChain(piece, std::min(q / 8, kOutlineToleranceMm));
}

Result<Polygon2> GenerateSpurOutline(double radius, int teeth, const RackCutter& c, double pixel) {
  auto piece = GenerateToothPiece(radius, teeth, c, pixel);
  if (!piece) return piece.error();
  Polygon2 out;
  for (int k = 0; k < teeth; ++k) {
    double a = 2 * M_PI * k / teeth, ca = std::cos(a), sa = std::sin(a);
    // The piece's last point is the next piece's first: drop it.
    for (size_t i = 0; i + 1 < piece->size(); ++i) {
      const Eigen::Vector2d& p = (*piece)[i];
      out.emplace_back(ca * p.x() - sa * p.y(), sa * p.x() + ca * p.y());
    }
  }
  return out;
}

double ToothThicknessAt(const Polygon2& outline, double radius, double centre) {
  double lo = -M_PI, hi = M_PI;
  size_t n = outline.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d &a = outline[i], &b = outline[(i + 1) % n];
    Eigen::Vector2d d = b - a;
    // |a + t d| = radius
    double A = d.squaredNorm(), B = 2 * a.dot(d), C = a.squaredNorm() - radius * radius;
    double disc = B * B - 4 * A * C;
    if (A <= 0 || disc < 0) continue;
    for (double sign : {-1.0, 1.0}) {
      double t = (-B + sign * std::sqrt(disc)) / (2 * A);
      if (t < 0 || t > 1) continue;
      Eigen::Vector2d p = a + t * d;
      double ang = std::remainder(std::atan2(p.y(), p.x()) - centre, 2 * M_PI);
      if (ang >= 0) hi = std::min(hi, ang);
      else lo = std::max(lo, ang);
    }
  }
  return radius * (hi - lo);
}

}  // namespace cogform
