#include "fabrication/polygon2d.h"

#include <algorithm>
#include <cmath>

namespace cogform {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Eigen::Vector2d ab = b - a;
  double l2 = ab.squaredNorm();
  double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

void SimplifyRange(const Polygon2& p, int i, int j, double tol, std::vector<char>* keep) {
  // p[i] .. p[j] (indices modulo size, j after i)
  int n = static_cast<int>(p.size());
  double worst = -1;
  int at = -1;
  for (int k = i + 1; k < j; ++k) {
    double d = SegmentDistance(p[k % n], p[i % n], p[j % n]);
    if (d > worst) worst = d, at = k;
  }
  if (at < 0 || worst <= tol) return;
  (*keep)[at % n] = 1;
  SimplifyRange(p, i, at, tol, keep);
  SimplifyRange(p, at, j, tol, keep);
}

bool InTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return Cross(b - a, p - a) >= 0 && Cross(c - b, p - b) >= 0 && Cross(a - c, p - c) >= 0;
}

}  // namespace

double SignedArea(const Polygon2& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) a += Cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

Polygon2 Simplify(const Polygon2& p, double tolerance) {
  int n = static_cast<int>(p.size());
  if (n < 8) return p;
  // Split at two far-apart points so that each half is an open chain.
  int far = 0;
  for (int k = 1; k < n; ++k)
    if ((p[k] - p[0]).squaredNorm() > (p[far] - p[0]).squaredNorm()) far = k;
  std::vector<char> keep(n, 0);
  keep[0] = keep[far] = 1;
  SimplifyRange(p, 0, far, tolerance, &keep);
  SimplifyRange(p, far, n, tolerance, &keep);
  Polygon2 out;
  for (int k = 0; k < n; ++k)
    if (keep[k]) out.push_back(p[k]);
  return out;
}

std::vector<Eigen::Vector2d> SimplifyChain(const std::vector<Eigen::Vector2d>& chain, double tolerance) {
  int n = static_cast<int>(chain.size());
  if (n < 3) return chain;
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  SimplifyRange(chain, 0, n - 1, tolerance, &keep);
  std::vector<Eigen::Vector2d> out;
  for (int k = 0; k < n; ++k)
    if (keep[k]) out.push_back(chain[k]);
  return out;
}

int SidesFor(double r, double tolerance, int min_sides) {
  if (r <= tolerance) return min_sides;
  int n = static_cast<int>(std::ceil(M_PI / std::acos(1 - tolerance / r)));
  return std::clamp(n, min_sides, 720);
}

Polygon2 CircleOutline(double r, double tolerance, int min_sides) {
  int n = SidesFor(r, tolerance, min_sides);
  Polygon2 p;
  for (int i = 0; i < n; ++i) p.emplace_back(r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n));
  return p;
}

Result<std::vector<std::array<int, 3>>> Triangulate(const Polygon2& p) {
  int n = static_cast<int>(p.size());
  if (n < 3) return MakeError("a polygon needs 3 points");
  if (SignedArea(p) <= 0) return MakeError("the polygon is not counter-clockwise");
  std::vector<int> prev(n), next(n);
  for (int i = 0; i < n; ++i) prev[i] = (i + n - 1) % n, next[i] = (i + 1) % n;
  std::vector<char> reflex(n);
  auto is_reflex = [&](int i) { return Cross(p[i] - p[prev[i]], p[next[i]] - p[i]) <= 0; };
  for (int i = 0; i < n; ++i) reflex[i] = is_reflex(i);
  std::vector<int> reflex_list;
  auto is_ear = [&](int i) {
    if (reflex[i]) return false;
    const auto &a = p[prev[i]], &b = p[i], &c = p[next[i]];
    for (int k = next[next[i]]; k != prev[i]; k = next[k])
      if (reflex[k] && InTriangle(p[k], a, b, c) && (p[k] - a).norm() > 0 && (p[k] - c).norm() > 0) return false;
    return true;
  };
  std::vector<std::array<int, 3>> tris;
  int remaining = n, i = 0, stalled = 0;
  while (remaining > 3) {
    if (is_ear(i)) {
      tris.push_back({prev[i], i, next[i]});
      int a = prev[i], c = next[i];
      next[a] = c, prev[c] = a;
      reflex[a] = is_reflex(a), reflex[c] = is_reflex(c);
      --remaining;
      i = c;
      stalled = 0;
    } else {
      i = next[i];
      if (++stalled > remaining) {
        // Only collinear or degenerate corners left: clip the least reflex one.
        int best = i;
        double best_cross = -1e300;
        for (int k = 0, j = i; k < remaining; ++k, j = next[j]) {
          double cr = Cross(p[j] - p[prev[j]], p[next[j]] - p[j]);
          if (cr > best_cross) best_cross = cr, best = j;
        }
        if (best_cross < -1e-9) return MakeError("the polygon intersects itself");
        reflex[best] = 0;
        i = best;
        stalled = 0;
      }
    }
  }
  tris.push_back({prev[i], i, next[i]});
  return tris;
}

Result<Mesh> ExtrudeOutline(const Polygon2& outline, const Eigen::Isometry3d& frame, double z0, double z1) {
  return LoftOutline(outline, [&](const Eigen::Vector2d& q, int face) {
    return frame * Eigen::Vector3d(q.x(), q.y(), face ? z1 : z0);
  });
}

Result<Mesh> LoftOutline(const Polygon2& outline,
                         const std::function<Eigen::Vector3d(const Eigen::Vector2d&, int)>& map) {
  auto tris = Triangulate(outline);
  if (!tris) return tris.error();
  int n = static_cast<int>(outline.size());
  Mesh m;
  for (int face = 0; face < 2; ++face)
    for (const auto& q : outline) m.vertices.push_back(map(q, face));
  for (const auto& t : *tris) {
    m.triangles.push_back({t[0], t[2], t[1]});              // face 0 looks down
    m.triangles.push_back({n + t[0], n + t[1], n + t[2]});  // face 1 looks up
  }
  for (int i = 0; i < n; ++i) {
    int j = (i + 1) % n;
    m.triangles.push_back({i, j, n + j});
    m.triangles.push_back({i, n + j, n + i});
  }
  return m;
}

Result<Mesh> RevolveProfile(const Polygon2& profile, const Eigen::Isometry3d& frame, int segments) {
  int n = static_cast<int>(profile.size());
  if (n < 3 || segments < 3) return MakeError("a revolved profile needs 3 points and 3 segments");
  if (SignedArea(profile) <= 0) return MakeError("the revolved profile is not counter-clockwise");
  Mesh m;
  // Vertex ids per profile point and segment (an axis point has one id for all segments).
  std::vector<std::vector<int>> id(n, std::vector<int>(segments));
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& q = profile[i];
    if (q.x() < -1e-12) return MakeError("the revolved profile crosses the axis");
    if (q.x() <= 1e-12) {
      m.vertices.push_back(frame * Eigen::Vector3d(0, 0, q.y()));
      std::fill(id[i].begin(), id[i].end(), static_cast<int>(m.vertices.size()) - 1);
      continue;
    }
    for (int k = 0; k < segments; ++k) {
      double a = 2 * M_PI * k / segments;
      m.vertices.push_back(frame * Eigen::Vector3d(q.x() * std::cos(a), q.x() * std::sin(a), q.y()));
      id[i][k] = static_cast<int>(m.vertices.size()) - 1;
    }
  }
  // The profile runs counter-clockwise in (r, z): its outward normal is to the right of each
  // edge, so (edge, turning direction) gives outward faces with this winding.
  for (int i = 0; i < n; ++i) {
    int j = (i + 1) % n;
    for (int k = 0; k < segments; ++k) {
      int k1 = (k + 1) % segments;
      int a = id[i][k], b = id[j][k], c = id[j][k1], d = id[i][k1];
      if (a != d && b != c) {
        m.triangles.push_back({a, d, c});
        m.triangles.push_back({a, c, b});
      } else if (a == d && b != c) {
        m.triangles.push_back({a, c, b});
      } else if (a != d && b == c) {
        m.triangles.push_back({a, d, b});
      }
    }
  }
  return m;
}

double RevolvedDistance(const Polygon2& profile, double r, double z) {
  double best = 1e300;
  bool inside = false;
  const Eigen::Vector2d q(r, z);
  for (size_t i = 0, n = profile.size(); i < n; ++i) {
    const Eigen::Vector2d &a = profile[i], &b = profile[(i + 1) % n];
    if ((a.y() > z) != (b.y() > z) && r < a.x() + (z - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) inside = !inside;
    if (a.x() <= 1e-12 && b.x() <= 1e-12) continue;
    Eigen::Vector2d e = b - a;
    double t = e.squaredNorm() > 0 ? std::clamp((q - a).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (q - a - t * e).squaredNorm());
  }
  best = std::sqrt(best);
  return inside ? -best : best;
}

std::vector<float> PolygonDistanceRaster(const Polygon2& p, int x0, int y0, int nx, int ny, double band) {
  std::vector<float> out(static_cast<size_t>(nx) * ny, static_cast<float>(band));
  const size_t n = p.size();
  // Distances: each edge to the lattice points of the rows within band of it, from where the
  // edge enters the row's strip of half-width band to where it leaves, widened by band.
  for (size_t e = 0; e < n; ++e) {
    const Eigen::Vector2d &a = p[e], &b = p[(e + 1) % n];
    const Eigen::Vector2d ab = b - a;
    int j0 = std::max(0, static_cast<int>(std::ceil(std::min(a.y(), b.y()) - band)) - y0);
    int j1 = std::min(ny - 1, static_cast<int>(std::floor(std::max(a.y(), b.y()) + band)) - y0);
    for (int j = j0; j <= j1; ++j) {
      const double y = y0 + j;
      double t0 = 0, t1 = 1;
      if (ab.y() != 0) {
        t0 = (y - band - a.y()) / ab.y(), t1 = (y + band - a.y()) / ab.y();
        if (t0 > t1) std::swap(t0, t1);
        t0 = std::max(t0, 0.0), t1 = std::min(t1, 1.0);
        if (t0 > t1) continue;
      }
      double xa = a.x() + t0 * ab.x(), xb = a.x() + t1 * ab.x();
      int i0 = std::max(0, static_cast<int>(std::ceil(std::min(xa, xb) - band)) - x0);
      int i1 = std::min(nx - 1, static_cast<int>(std::floor(std::max(xa, xb) + band)) - x0);
      float* row = out.data() + static_cast<size_t>(j) * nx;
      for (int i = i0; i <= i1; ++i) {
        float d = static_cast<float>(SegmentDistance(Eigen::Vector2d(x0 + i, y), a, b));
        if (d < row[i]) row[i] = d;
      }
    }
  }
  // Signs: along each row, the points between the 1st and 2nd crossing, the 3rd and 4th, ...
  std::vector<double> crossings;
  for (int j = 0; j < ny; ++j) {
    const double y = y0 + j;
    crossings.clear();
    for (size_t e = 0; e < n; ++e) {
      const Eigen::Vector2d &a = p[e], &b = p[(e + 1) % n];
      if ((a.y() <= y) != (b.y() <= y)) crossings.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
    std::sort(crossings.begin(), crossings.end());
    float* row = out.data() + static_cast<size_t>(j) * nx;
    for (size_t k = 0; k + 1 < crossings.size(); k += 2) {
      int i0 = std::max(0, static_cast<int>(std::floor(crossings[k])) + 1 - x0);
      int i1 = std::min(nx - 1, static_cast<int>(std::ceil(crossings[k + 1])) - 1 - x0);
      for (int i = i0; i <= i1; ++i) row[i] = -row[i];
    }
  }
  return out;
}

void AppendMesh(const Mesh& add, Mesh* into) {
  int base = static_cast<int>(into->vertices.size());
  into->vertices.insert(into->vertices.end(), add.vertices.begin(), add.vertices.end());
  for (const auto& t : add.triangles) into->triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

}  // namespace cogform
