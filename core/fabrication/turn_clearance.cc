#include "fabrication/turn_clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace cogform {
namespace {

// A piece of a triangle: its corners, the profile of its centroid and the radius of its ball.
struct Piece {
  Eigen::Vector3d v[3];
  Eigen::Vector2d p;
  double rho;
};

class Profiler {
 public:
  explicit Profiler(const TurnAxis& axis) : o_(axis.point), u_(axis.direction) {}
  Eigen::Vector2d operator()(const Eigen::Vector3d& x) const {
    Eigen::Vector3d d = x - o_;
    double h = d.dot(u_);
    return Eigen::Vector2d((d - h * u_).norm(), h);
  }
  Piece Make(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) const {
    Piece s{{a, b, c}, Eigen::Vector2d::Zero(), 0};
    Eigen::Vector3d m = (a + b + c) / 3;
    s.rho = std::sqrt(std::max({(a - m).squaredNorm(), (b - m).squaredNorm(), (c - m).squaredNorm()}));
    s.p = (*this)(m);
    return s;
  }
  // The four halves-of-edges children of a piece.
  void Split(const Piece& s, Piece out[4]) const {
    Eigen::Vector3d ab = 0.5 * (s.v[0] + s.v[1]), bc = 0.5 * (s.v[1] + s.v[2]), ca = 0.5 * (s.v[2] + s.v[0]);
    out[0] = Make(s.v[0], ab, ca), out[1] = Make(ab, s.v[1], bc), out[2] = Make(ca, bc, s.v[2]), out[3] = Make(ab, bc, ca);
  }

 private:
  Eigen::Vector3d o_, u_;
};

Eigen::Vector3d Centroid(const Piece& s) { return (s.v[0] + s.v[1] + s.v[2]) / 3; }

struct Box2 {
  Eigen::Vector2d min = Eigen::Vector2d::Constant(1e300), max = Eigen::Vector2d::Constant(-1e300);
  void Extend(const Eigen::Vector2d& p, double r) {
    min = min.cwiseMin(p - Eigen::Vector2d::Constant(r));
    max = max.cwiseMax(p + Eigen::Vector2d::Constant(r));
  }
  bool Reaches(const Eigen::Vector2d& p, double r) const {
    return (p.array() + r >= min.array()).all() && (p.array() - r <= max.array()).all();
  }
};

Box2 ProfileBox(const std::vector<Piece>& pieces) {
  Box2 b;
  for (const auto& s : pieces) b.Extend(s.p, s.rho);
  return b;
}

Box2 ProfileBox(const Mesh& m, const Profiler& profile) {
  Box2 b;
  for (const auto& t : m.triangles) {
    Piece s = profile.Make(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]);
    b.Extend(s.p, s.rho);
  }
  return b;
}

// The mesh's whole triangles whose profile disc comes within reach of the box. Made one at a
// time and never split here: the levels below split only what they keep.
std::vector<Piece> TrianglesReaching(const Mesh& m, const Profiler& profile, const Box2& other, double reach) {
  std::vector<Piece> out;
  for (const auto& t : m.triangles) {
    Piece s = profile.Make(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]);
    if (other.Reaches(s.p, s.rho + reach)) out.push_back(s);
  }
  return out;
}

// Profile points of a surface, at most one per square cell, covering it: every point
// of the surface's profile lies within cover() of one of them. Each is the profile of a point of
// the surface (x), so distances between two sets are also upper bounds.
struct ProfileSamples {
  std::vector<Eigen::Vector2d> p;
  std::vector<Eigen::Vector3d> x;
  double cover = 0;
};

// Pieces split until their radius is at most eps, one kept per cell of side eps / 2. A piece whose profile disc
// falls wholly in cells already taken is covered and dropped: a surface of revolution (a wheel's
// tread, the arch cut round it) has one profile for all its triangles, and only the first ring of
// them is split fine. nullopt: more cells than max_cells would be needed.
std::optional<ProfileSamples> Sample(const std::vector<Piece>& pieces, const Profiler& profile, double eps, size_t max_cells) {
  ProfileSamples out;
  const double side = 0.5 * eps;  // of a cell
  out.cover = eps + std::sqrt(2.0) * side;
  if (pieces.empty()) return out;
  Box2 box = ProfileBox(pieces);
  double nx_d = std::ceil((box.max.x() - box.min.x()) / side) + 1, ny_d = std::ceil((box.max.y() - box.min.y()) / side) + 1;
  if (nx_d * ny_d > static_cast<double>(max_cells)) return std::nullopt;
  const long nx = static_cast<long>(nx_d), ny = static_cast<long>(ny_d);
  std::vector<bool> taken(static_cast<size_t>(nx * ny), false);
  auto cell = [&](double v, double lo) { return static_cast<long>(std::floor((v - lo) / side)); };
  auto covered = [&](const Piece& f) {
    long cx = cell(f.p.x(), box.min.x()), cy = cell(f.p.y(), box.min.y());  // the centre's cell first: most pieces fail there
    if (cx < 0 || cy < 0 || cx >= nx || cy >= ny || !taken[static_cast<size_t>(cy * nx + cx)]) return false;
    long x0 = std::max(0L, cell(f.p.x() - f.rho, box.min.x())), x1 = std::min(nx - 1, cell(f.p.x() + f.rho, box.min.x()));
    long y0 = std::max(0L, cell(f.p.y() - f.rho, box.min.y())), y1 = std::min(ny - 1, cell(f.p.y() + f.rho, box.min.y()));
    for (long y = y0; y <= y1; ++y)
      for (long x = x0; x <= x1; ++x)
        if (!taken[static_cast<size_t>(y * nx + x)]) return false;
    return true;
  };
  std::vector<Piece> stack;
  for (const Piece& piece : pieces) {
    stack.assign(1, piece);
    while (!stack.empty()) {
      Piece f = stack.back();
      stack.pop_back();
      if (f.rho <= 4 * eps && covered(f)) continue;
      if (f.rho > eps) {
        Piece kids[4];
        profile.Split(f, kids);
        stack.insert(stack.end(), kids, kids + 4);
        continue;
      }
      long ix = cell(f.p.x(), box.min.x()), iy = cell(f.p.y(), box.min.y());
      if (ix < 0 || iy < 0 || ix >= nx || iy >= ny) continue;
      size_t k = static_cast<size_t>(iy * nx + ix);
      if (taken[k]) continue;
      taken[k] = true;
      out.p.push_back(f.p);
      out.x.push_back(Centroid(f));
    }
  }
  return out;
}

// Profile points in buckets, for the nearest within a radius.
class Buckets {
 public:
  Buckets(const std::vector<Eigen::Vector2d>& p, double cell) : p_(p), cell_(cell) {
    for (uint32_t i = 0; i < p.size(); ++i) cells_[Key(Cell(p[i].x()), Cell(p[i].y()))].push_back(i);
  }
  // Whether some point lies within radius of q.
  bool Any(const Eigen::Vector2d& q, double radius) const {
    for (int gx = Cell(q.x() - radius); gx <= Cell(q.x() + radius); ++gx)
      for (int gy = Cell(q.y() - radius); gy <= Cell(q.y() + radius); ++gy) {
        auto it = cells_.find(Key(gx, gy));
        if (it == cells_.end()) continue;
        for (uint32_t i : it->second)
          if ((p_[i] - q).squaredNorm() < radius * radius) return true;
      }
    return false;
  }
  // The nearest point within radius of q: its index and distance, or -1.
  std::pair<int, double> Nearest(const Eigen::Vector2d& q, double radius) const {
    std::pair<int, double> best{-1, radius};
    for (int gx = Cell(q.x() - radius); gx <= Cell(q.x() + radius); ++gx)
      for (int gy = Cell(q.y() - radius); gy <= Cell(q.y() + radius); ++gy) {
        auto it = cells_.find(Key(gx, gy));
        if (it == cells_.end()) continue;
        for (uint32_t i : it->second) {
          double d = (p_[i] - q).norm();
          if (d < best.second) best = {static_cast<int>(i), d};
        }
      }
    return best;
  }

 private:
  int Cell(double v) const { return static_cast<int>(std::floor(v / cell_)); }
  static uint64_t Key(int x, int y) { return (static_cast<uint64_t>(static_cast<uint32_t>(x)) << 32) | static_cast<uint32_t>(y); }
  const std::vector<Eigen::Vector2d>& p_;
  double cell_;
  std::unordered_map<uint64_t, std::vector<uint32_t>> cells_;
};

// The nearest pair of the two sets within radius: the distance and b's point; infinity when none.
double NearestPair(const ProfileSamples& a, const ProfileSamples& b, double radius, Eigen::Vector3d* at) {
  Buckets buckets(b.p, std::max(0.25, radius / 4));
  double best = radius;
  bool any = false;
  for (const auto& q : a.p) {
    auto [i, d] = buckets.Nearest(q, best);
    if (i >= 0) best = d, *at = b.x[i], any = true;
  }
  return any ? best : std::numeric_limits<double>::infinity();
}

}  // namespace

std::optional<TurnAxis> CommonTurnAxis(const std::vector<Eigen::Isometry3d>& poses, const Eigen::Vector3d& centre,
                                       double reach_mm, double tolerance_mm) {
  // The axis of the pose that turns most, then every pose checked against it.
  const Eigen::Isometry3d* most = nullptr;
  double most_angle = 0;
  for (const auto& T : poses) {
    double angle = Eigen::AngleAxisd(T.linear()).angle();
    if (angle > most_angle) most_angle = angle, most = &T;
  }
  if (!most || most_angle * reach_mm < tolerance_mm) return std::nullopt;
  Eigen::AngleAxisd aa(most->linear());
  Eigen::Vector3d u = aa.axis().normalized(), t = most->translation();
  if (std::abs(t.dot(u)) > tolerance_mm) return std::nullopt;  // slides along its axis
  // A point of the axis: (I - R) c = t, with t across the axis.
  Eigen::Vector3d across = t - t.dot(u) * u;
  double half = 0.5 * aa.angle();
  Eigen::Vector3d c = 0.5 * (across + u.cross(across) / std::tan(half));
  c += (centre - c).dot(u) * u;  // the axis's point nearest the parts
  TurnAxis axis{c, u};
  for (const auto& T : poses) {
    if ((T * c - c).norm() > tolerance_mm) return std::nullopt;
    if ((T.linear() * u - u).norm() * (reach_mm + (centre - c).norm()) > tolerance_mm) return std::nullopt;
  }
  return axis;
}

TurnClearance ClearanceOverATurn(const Mesh& a, const Mesh& b, const TurnAxis& axis, double reach_mm, double need_mm,
                                 double resolution_mm, size_t max_cells) {
  TurnClearance out;
  Profiler profile(axis);
  // The triangles whose profile comes within reach of the other surface's profile box; each
  // level below splits them as its cells need.
  const double coarse = 0.25;
  Box2 box_a = ProfileBox(a, profile), box_b = ProfileBox(b, profile);
  std::vector<Piece> pa = TrianglesReaching(a, profile, box_b, reach_mm), pb = TrianglesReaching(b, profile, box_a, reach_mm);
  // Covers ever finer, each level keeping only the pieces that can still come nearer than the
  // nearest pair found so far; the last level's covers are the resolution. A level whose bound
  // already decides against need stops there.
  double finest = 0.5 * resolution_mm / (1 + 0.5 * std::sqrt(2.0));
  std::vector<double> levels = {coarse};
  for (double eps : {0.1, 0.05})
    if (eps > finest) levels.push_back(eps);
  levels.push_back(finest);
  // Pieces dropped at a level cannot come nearer than the pair found there, so the smallest
  // distance is at least the least of those pairs and the last level's bound.
  double best = std::numeric_limits<double>::infinity();
  for (size_t level = 0; level < levels.size(); ++level) {
    auto sa = Sample(pa, profile, levels[level], max_cells), sb = Sample(pb, profile, levels[level], max_cells);
    if (!sa || !sb) return out;
    double covers = sa->cover + sb->cover;
    Eigen::Vector3d at;
    double found = NearestPair(*sa, *sb, std::min(best, reach_mm) + covers, &at);
    out.samples = sa->p.size() + sb->p.size();
    if (found == std::numeric_limits<double>::infinity()) {
      if (level == 0) {  // nothing within reach
        out.complete = true, out.within_reach = false;
        out.lower_mm = out.upper_mm = reach_mm;
        return out;
      }
      found = best + covers;  // no nearer pair than best here (best's points are within the covers)
    }
    if (found < best) best = found, out.at = at;
    out.upper_mm = best;
    out.lower_mm = std::min(found - covers, best);
    out.within_reach = true;
    if (best < need_mm) {  // two points of the surfaces nearer than need: the turn brings them together
      out.complete = true;
      out.lower_mm = -std::numeric_limits<double>::infinity();
      return out;
    }
    if (out.lower_mm >= need_mm || level + 1 == levels.size()) break;
    // The pieces that may hold a point nearer than best, split until they are no larger than a
    // coarse cell, so that what is dropped is dropped at that size.
    auto keep_near = [&](std::vector<Piece>* pieces, const ProfileSamples& other) {
      Buckets buckets(other.p, std::max(0.25, best));
      std::vector<Piece> kept, stack;
      for (const Piece& piece : *pieces) {
        stack.assign(1, piece);
        while (!stack.empty()) {
          Piece s = stack.back();
          stack.pop_back();
          if (!buckets.Any(s.p, best + s.rho + other.cover)) continue;
          if (s.rho <= coarse) {
            kept.push_back(s);
            continue;
          }
          Piece kids[4];
          profile.Split(s, kids);
          stack.insert(stack.end(), kids, kids + 4);
        }
      }
      *pieces = std::move(kept);
    };
    keep_near(&pa, *sb);
    keep_near(&pb, *sa);
  }
  out.complete = true;
  return out;
}

}  // namespace cogform
