#include "mesh/triangle_mesh.h"

#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <numbers>

namespace blaberus::mesh {

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d b;
  for (const auto& v : vertices) b.extend(v.cast<double>());
  return b;
}

void TriangleMesh::append(const TriangleMesh& other, const Eigen::Affine3d& t) {
  const auto base = static_cast<std::uint32_t>(vertices.size());
  const Eigen::Matrix3d n = t.linear().inverse().transpose();
  for (std::size_t i = 0; i < other.vertices.size(); ++i) {
    vertices.push_back((t * other.vertices[i].cast<double>()).cast<float>());
    const Eigen::Vector3d nn = n * other.normals[i].cast<double>();
    normals.push_back(nn.normalized().cast<float>());
  }
  for (const auto& tri : other.triangles) triangles.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
}

void TriangleMesh::recompute_normals() {
  TriangleMesh flat;
  for (const auto& tri : triangles) {
    const Eigen::Vector3f a = vertices[tri[0]], b = vertices[tri[1]], c = vertices[tri[2]];
    Eigen::Vector3f n = (b - a).cross(c - a);
    n = n.norm() > 0 ? n.normalized() : Eigen::Vector3f::UnitZ();
    const auto base = static_cast<std::uint32_t>(flat.vertices.size());
    for (const auto& v : {a, b, c}) {
      flat.vertices.push_back(v);
      flat.normals.push_back(n);
    }
    flat.triangles.push_back({base, base + 1, base + 2});
  }
  *this = std::move(flat);
}

double TriangleMesh::surface_area() const {
  double s = 0;
  for (const auto& t : triangles)
    s += 0.5 * (vertices[t[1]] - vertices[t[0]]).cast<double>().cross((vertices[t[2]] - vertices[t[0]]).cast<double>()).norm();
  return s;
}

double TriangleMesh::volume() const {
  double v = 0;
  for (const auto& t : triangles)
    v += vertices[t[0]].cast<double>().dot(vertices[t[1]].cast<double>().cross(vertices[t[2]].cast<double>())) / 6.0;
  return v;
}

namespace {

// The point of triangle abc nearest p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

double distance_to(const TriangleMesh& m, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity(), winding = 0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[t[0]].cast<double>(), b = m.vertices[t[1]].cast<double>(), c = m.vertices[t[2]].cast<double>();
    best = std::min(best, (closest_on_triangle(p, a, b, c) - p).norm());
    // Solid angle of the triangle seen from p (Van Oosterom and Strackee).
    const Eigen::Vector3d x = a - p, y = b - p, z = c - p;
    const double lx = x.norm(), ly = y.norm(), lz = z.norm();
    winding += 2.0 * std::atan2(x.dot(y.cross(z)), lx * ly * lz + x.dot(y) * lz + y.dot(z) * lx + z.dot(x) * ly);
  }
  return winding / (4.0 * std::numbers::pi) > 0.5 ? 0.0 : best;
}

std::string manifold_problems(const TriangleMesh& m) {
  // Weld by exact position: the generator computes shared vertices with the same expression.
  std::map<std::array<float, 3>, std::uint32_t> ids;
  std::vector<std::uint32_t> id(m.vertices.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const auto& v = m.vertices[i];
    id[i] = ids.emplace(std::array<float, 3>{v.x(), v.y(), v.z()}, static_cast<std::uint32_t>(ids.size())).first->second;
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;  // how often each directed edge occurs
  std::size_t degenerate = 0;
  for (const auto& t : m.triangles) {
    const std::uint32_t a = id[t[0]], b = id[t[1]], c = id[t[2]];
    if (a == b || b == c || c == a) {
      ++degenerate;
      continue;
    }
    for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) ++directed[{p, q}];
  }
  std::size_t holes = 0, crowded = 0, conflicts = 0;
  for (const auto& [e, n] : directed) {
    if (e.first > e.second && directed.contains({e.second, e.first})) continue;  // counted from the other side
    const auto back = directed.find({e.second, e.first});
    const int reverse = back == directed.end() ? 0 : back->second;
    if (n + reverse == 1) ++holes;
    else if (n + reverse > 2) ++crowded;
    else if (n == 2 || reverse == 2) ++conflicts;
  }
  std::string out;
  auto say = [&](std::size_t k, const char* what) {
    if (k) out += (out.empty() ? "" : ", ") + std::to_string(k) + " " + what;
  };
  say(holes, "edges on one triangle only (holes)");
  say(crowded, "edges on more than two triangles (faces touching)");
  say(conflicts, "edges run the same way by both triangles (winding conflicts)");
  say(degenerate, "degenerate triangles");
  return out;
}

TriangleMesh box(const Eigen::Vector3d& h) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(static_cast<float>(i & 1 ? h.x() : -h.x()), static_cast<float>(i & 2 ? h.y() : -h.y()),
                            static_cast<float>(i & 4 ? h.z() : -h.z()));
  // Two counter-clockwise (seen from outside) triangles per face.
  const std::array<std::array<std::uint32_t, 4>, 6> faces{{{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
  for (const auto& f : faces) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  m.normals.assign(m.vertices.size(), Eigen::Vector3f::UnitZ());
  m.recompute_normals();
  return m;
}

TriangleMesh cylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int sides) {
  TriangleMesh m;
  const Eigen::Vector3d axis = b - a;
  const double len = axis.norm();
  if (len <= 0 || radius <= 0 || sides < 3) return m;
  const Eigen::Vector3d w = axis / len;
  const Eigen::Vector3d u = w.unitOrthogonal();
  const Eigen::Vector3d v = w.cross(u);
  const auto n = static_cast<std::uint32_t>(sides);
  // Side: smooth normals; caps: their own vertices with the axis normal.
  for (std::uint32_t i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    const Eigen::Vector3d r = std::cos(t) * u + std::sin(t) * v;
    m.vertices.push_back((a + radius * r).cast<float>());
    m.vertices.push_back((b + radius * r).cast<float>());
    m.normals.push_back(r.cast<float>());
    m.normals.push_back(r.cast<float>());
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    m.triangles.push_back({2 * i, 2 * j, 2 * j + 1});
    m.triangles.push_back({2 * i, 2 * j + 1, 2 * i + 1});
  }
  for (int end = 0; end < 2; ++end) {
    const Eigen::Vector3d c = end ? b : a;
    const Eigen::Vector3f nrm = (end ? w : Eigen::Vector3d(-w)).cast<float>();
    const auto centre = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back(c.cast<float>());
    m.normals.push_back(nrm);
    for (std::uint32_t i = 0; i < n; ++i) {
      const double t = 2.0 * std::numbers::pi * i / n;
      m.vertices.push_back((c + radius * (std::cos(t) * u + std::sin(t) * v)).cast<float>());
      m.normals.push_back(nrm);
    }
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t p = centre + 1 + i, q = centre + 1 + (i + 1) % n;
      if (end) m.triangles.push_back({centre, p, q});
      else m.triangles.push_back({centre, q, p});
    }
  }
  return m;
}

TriangleMesh sphere(double radius, int rings, int sectors) {
  // One vertex per pole and `sectors` per ring: the seam and the poles are shared, so the
  // sphere is closed (a ring's last vertex at 2 pi would differ from its first in the last bits).
  TriangleMesh m;
  auto add = [&](const Eigen::Vector3d& n) {
    m.vertices.push_back((radius * n).cast<float>());
    m.normals.push_back(n.cast<float>());
  };
  add(Eigen::Vector3d::UnitZ());
  for (int r = 1; r < rings; ++r) {
    const double phi = std::numbers::pi * r / rings;
    for (int s = 0; s < sectors; ++s) {
      const double th = 2.0 * std::numbers::pi * s / sectors;
      add(Eigen::Vector3d(std::sin(phi) * std::cos(th), std::sin(phi) * std::sin(th), std::cos(phi)));
    }
  }
  add(-Eigen::Vector3d::UnitZ());
  const auto n = static_cast<std::uint32_t>(sectors);
  const auto bottom = static_cast<std::uint32_t>(m.vertices.size() - 1);
  auto at = [n](int ring, std::uint32_t s) { return 1 + static_cast<std::uint32_t>(ring - 1) * n + s % n; };
  for (std::uint32_t s = 0; s < n; ++s) {
    m.triangles.push_back({0, at(1, s), at(1, s + 1)});
    for (int r = 1; r + 1 < rings; ++r) {
      m.triangles.push_back({at(r, s), at(r + 1, s), at(r + 1, s + 1)});
      m.triangles.push_back({at(r, s), at(r + 1, s + 1), at(r, s + 1)});
    }
    m.triangles.push_back({at(rings - 1, s), bottom, at(rings - 1, s + 1)});
  }
  return m;
}

}  // namespace blaberus::mesh
