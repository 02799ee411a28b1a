// SPDX-License-Identifier: GPL-3.0-or-later
// Sliding supports (sliding.hpp): triangle surfaces, the normal at each node's closest point,
// and the rotated nodal frames in which u . n = 0 is a Dirichlet condition.
#include "mumodel/mechanics/sliding.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "mumodel/errors.hpp"
#include "mumodel/kdtree.hpp"

namespace mumodel::mechanics {

namespace {

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string e = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

TriangleSurface read_off(std::istream& in, const std::string& path) {
  std::string word;
  in >> word;
  require_input(word == "OFF", path + ": expected an OFF file starting with 'OFF'");
  long long nv = -1, nf = -1, ne = 0;
  in >> nv >> nf >> ne;
  require_input(in && nv > 0 && nf > 0, path + ": expected the OFF counts 'vertices faces edges'");
  TriangleSurface s;
  s.vertices.resize(nv, 3);
  for (long long i = 0; i < nv; ++i) in >> s.vertices(i, 0) >> s.vertices(i, 1) >> s.vertices(i, 2);
  s.triangles.resize(nf, 3);
  for (long long f = 0; f < nf; ++f) {
    int n = 0;
    in >> n;
    require_input(in && n == 3, path + ": face " + std::to_string(f) + " is not a triangle");
    for (int k = 0; k < 3; ++k) in >> s.triangles(f, k);
  }
  require_input(static_cast<bool>(in), path + ": truncated OFF file");
  return s;
}

TriangleSurface read_stl(const std::string& bytes, const std::string& path) {
  TriangleSurface s;
  std::vector<Vec3> v;
  const bool ascii = bytes.compare(0, 5, "solid") == 0 && bytes.find("facet") != std::string::npos;
  if (ascii) {
    std::istringstream in(bytes);
    std::string w;
    while (in >> w)
      if (w == "vertex") {
        Vec3 p;
        in >> p[0] >> p[1] >> p[2];
        require_input(static_cast<bool>(in), path + ": unreadable 'vertex' line");
        v.push_back(p);
      }
  } else {
    require_input(bytes.size() >= 84, path + ": neither ASCII nor binary STL");
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    require_input(bytes.size() == 84 + 50 * static_cast<size_t>(n),
                  path + ": binary STL size does not match its count");
    for (std::uint32_t t = 0; t < n; ++t)
      for (int k = 0; k < 3; ++k) {
        float f[3];
        std::memcpy(f, bytes.data() + 84 + 50 * static_cast<size_t>(t) + 12 + 12 * k, 12);
        v.emplace_back(f[0], f[1], f[2]);
      }
  }
  require_input(!v.empty() && v.size() % 3 == 0, path + ": no triangles");
  s.vertices.resize(static_cast<Eigen::Index>(v.size()), 3);
  s.triangles.resize(static_cast<Eigen::Index>(v.size() / 3), 3);
  for (size_t i = 0; i < v.size(); ++i) {
    s.vertices.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
    s.triangles(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)) = static_cast<int>(i);
  }
  return s;
}

// Closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double den = 1.0 / (va + vb + vc);
  return a + ab * (vb * den) + ac * (vc * den);
}

}  // namespace

TriangleSurface read_triangle_surface(const std::string& path, double scale) {
  std::ifstream f(path, std::ios::binary);
  require_input(static_cast<bool>(f), path + ": cannot open the sliding surface");
  std::stringstream buf;
  buf << f.rdbuf();
  const std::string bytes = buf.str();
  const std::string ext = lower_extension(path);
  TriangleSurface s;
  if (ext == "off") {
    std::istringstream in(bytes);
    s = read_off(in, path);
  } else if (ext == "stl") {
    s = read_stl(bytes, path);
  } else {
    throw InputError(path + ": expected a sliding surface in .off or .stl");
  }
  s.vertices *= scale;
  require_input(s.vertices.allFinite(), path + ": non-finite vertex coordinates");
  const double size = (s.vertices.colwise().maxCoeff() - s.vertices.colwise().minCoeff()).norm();
  for (Eigen::Index t = 0; t < s.triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k)
      require_input(s.triangles(t, k) >= 0 && s.triangles(t, k) < s.vertices.rows(),
                    path + ": triangle " + std::to_string(t) + " has a vertex index out of range");
    const Vec3 a = s.vertices.row(s.triangles(t, 0)), b = s.vertices.row(s.triangles(t, 1)),
               c = s.vertices.row(s.triangles(t, 2));
    // Relative to the surface's size: an area at round-off level has no direction.
    require_input((b - a).cross(c - a).norm() > 1e-12 * size * size,
                  path + ": triangle " + std::to_string(t) + " is degenerate (no normal)");
  }
  return s;
}

std::vector<Vec3> closest_normals(const TriangleSurface& s, const MatX3& points, double tolerance,
                                  const std::string& where) {
  const Eigen::Index nt = s.triangles.rows();
  MatX3 centroid(nt, 3);
  std::vector<Vec3> normal(static_cast<size_t>(nt));
  double reach = 0;  // largest centroid-vertex distance
  for (Eigen::Index t = 0; t < nt; ++t) {
    const Vec3 a = s.vertices.row(s.triangles(t, 0)), b = s.vertices.row(s.triangles(t, 1)),
               c = s.vertices.row(s.triangles(t, 2));
    const Vec3 g = (a + b + c) / 3.0;
    centroid.row(t) = g.transpose();
    normal[static_cast<size_t>(t)] = (b - a).cross(c - a).normalized();
    reach = std::max({reach, (a - g).norm(), (b - g).norm(), (c - g).norm()});
  }
  const double size = (s.vertices.colwise().maxCoeff() - s.vertices.colwise().minCoeff()).norm();
  const double tie = 1e-9 * size;  // distances this close count as the same closest point
  const KdTree tree(centroid);
  std::vector<Vec3> out;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Vec3 p = points.row(i).transpose();
    double d2 = 0;
    tree.nearest(p, &d2);
    // Every triangle with a point closer than the nearest centroid has its centroid within
    // that distance plus its reach.
    const auto cand = tree.within(p, std::sqrt(d2) + reach + tie);
    std::vector<std::pair<double, size_t>> dist;
    double best = std::numeric_limits<double>::infinity();
    for (size_t t : cand) {
      const auto T = static_cast<Eigen::Index>(t);
      const Vec3 q =
          closest_on_triangle(p, s.vertices.row(s.triangles(T, 0)), s.vertices.row(s.triangles(T, 1)),
                              s.vertices.row(s.triangles(T, 2)));
      const double d = (p - q).norm();
      dist.emplace_back(d, t);
      best = std::min(best, d);
    }
    require_input(best <= tolerance,
                  where + ": node at (" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " +
                      std::to_string(p[2]) + ") is " + std::to_string(best) +
                      " m from the surface, farther than the tolerance " + std::to_string(tolerance) + " m");
    // The mean of the (consistently oriented) faces at the closest point: faces at more than
    // 120 degrees to each other there (a fold, or faces of opposite orientation) give no normal
    // to slide along.
    Vec3 n = Vec3::Zero();
    int count = 0;
    for (const auto& [d, t] : dist)
      if (d <= best + tie) n += normal[t], ++count;
    require_input(n.norm() > 0.5 * count, where + ": node at (" + std::to_string(p[0]) + ", " +
                                              std::to_string(p[1]) + ", " + std::to_string(p[2]) +
                                              ") is closest to a fold of the surface (no usable normal)");
    out.push_back(n.normalized());
  }
  return out;
}

int NodeFrames::find(std::int64_t n) const {
  const auto it = std::lower_bound(node.begin(), node.end(), n);
  return it != node.end() && *it == n ? static_cast<int>(it - node.begin()) : -1;
}

NodeFrames make_frames(const std::vector<std::int64_t>& nodes, const std::vector<Vec3>& normals) {
  std::vector<size_t> order(nodes.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return nodes[a] < nodes[b]; });
  NodeFrames f;
  // Two normals this close to parallel are one plane (|n1 x n2| is the sine of their angle).
  constexpr double parallel = 1e-8;
  for (size_t i = 0; i < order.size();) {
    const std::int64_t a = nodes[order[i]];
    std::vector<Vec3> basis;  // orthonormalised constrained directions
    for (; i < order.size() && nodes[order[i]] == a; ++i) {
      Vec3 n = normals[order[i]];
      for (const Vec3& b : basis) n -= b * b.dot(n);
      if (n.norm() > parallel) basis.push_back(n.normalized());
    }
    Mat3 Q;
    const int k = static_cast<int>(basis.size());
    for (int j = 0; j < k; ++j) Q.col(3 - k + j) = basis[static_cast<size_t>(j)];
    if (k == 1) {
      // Free directions: any orthonormal pair, from the axis least aligned with n.
      const Vec3& n = basis[0];
      Eigen::Index m = 0;
      n.cwiseAbs().minCoeff(&m);
      const Vec3 t1 = n.cross(Vec3::Unit(m)).normalized();
      Q.col(0) = t1;
      Q.col(1) = n.cross(t1);
    } else if (k == 2) {
      Q.col(0) = basis[0].cross(basis[1]).normalized();
    }
    f.node.push_back(a);
    f.Q.push_back(Q);
    f.k.push_back(k);
  }
  return f;
}

std::vector<Mat3> reaction_shares(const std::vector<Vec3>& normals) {
  constexpr double parallel = 1e-8;  // as in make_frames
  std::vector<Vec3> dir;             // distinct directions
  std::vector<int> of(normals.size()), count;
  for (size_t j = 0; j < normals.size(); ++j) {
    const Vec3 n = normals[j].normalized();
    int d = 0;
    while (d < static_cast<int>(dir.size()) && dir[static_cast<size_t>(d)].cross(n).norm() > parallel) ++d;
    if (d == static_cast<int>(dir.size())) dir.push_back(n), count.push_back(0);
    of[j] = d;
    ++count[static_cast<size_t>(d)];
  }
  const int k = static_cast<int>(dir.size());
  Eigen::MatrixXd D(3, k);
  for (int d = 0; d < k; ++d) D.col(d) = dir[static_cast<size_t>(d)];
  // r = D a with a = (D^T D)^-1 D^T r: the coefficients of r over the distinct normals.
  const Eigen::MatrixXd W = (D.transpose() * D).inverse() * D.transpose();
  std::vector<Mat3> P(normals.size());
  for (size_t j = 0; j < normals.size(); ++j) {
    const int d = of[j];
    P[j] = dir[static_cast<size_t>(d)] * W.row(d) / count[static_cast<size_t>(d)];
  }
  return P;
}

void rotate_tangent(SparseMatrix& K, const std::vector<int>& frame_of, const NodeFrames& frames) {
  if (frames.empty()) return;
  const int* ptr = K.outerIndexPtr();
  const int* rows = K.innerIndexPtr();
  double* val = K.valuePtr();
  const int nn = static_cast<int>(K.cols() / 3);
  // Columns: the three columns of a node have the same rows, so K T mixes them entry by entry.
  for (int b = 0; b < nn; ++b) {
    const int f = frame_of[static_cast<size_t>(b)];
    if (f < 0) continue;
    const Mat3& Q = frames.Q[static_cast<size_t>(f)];
    const int len = ptr[3 * b + 1] - ptr[3 * b];
    for (int p = 0; p < len; ++p) {
      double* v[3] = {val + ptr[3 * b] + p, val + ptr[3 * b + 1] + p, val + ptr[3 * b + 2] + p};
      const Eigen::RowVector3d old(*v[0], *v[1], *v[2]);
      const Eigen::RowVector3d now = old * Q;
      for (int k = 0; k < 3; ++k) *v[k] = now[k];
    }
  }
  // Rows: each node's three rows are consecutive in every column.
  for (int j = 0; j < K.cols(); ++j)
    for (int p = ptr[j]; p < ptr[j + 1]; p += 3) {
      const int f = frame_of[static_cast<size_t>(rows[p] / 3)];
      if (f < 0) continue;
      const Vec3 old(val[p], val[p + 1], val[p + 2]);
      const Vec3 now = frames.Q[static_cast<size_t>(f)].transpose() * old;
      for (int k = 0; k < 3; ++k) val[p + k] = now[k];
    }
}

void rotate_vector(Eigen::VectorXd& v, const std::vector<int>& frame_of, const NodeFrames& frames,
                   bool to_local) {
  if (frames.empty()) return;
  for (size_t a = 0; a < frame_of.size(); ++a) {
    const int f = frame_of[a];
    if (f < 0) continue;
    const Mat3& Q = frames.Q[static_cast<size_t>(f)];
    auto x = v.segment<3>(3 * static_cast<Eigen::Index>(a));
    if (to_local) {
      x = (Q.transpose() * x).eval();
    } else {
      for (int k = 3 - frames.k[static_cast<size_t>(f)]; k < 3; ++k) x[k] = 0.0;
      x = (Q * x).eval();
    }
  }
}

void project_normals(Eigen::VectorXd& v, const std::vector<int>& frame_of, const NodeFrames& frames,
                     bool keep_normal) {
  if (frames.empty()) return;
  for (size_t a = 0; a < frame_of.size(); ++a) {
    const int f = frame_of[a];
    if (f < 0) continue;
    const Mat3& Q = frames.Q[static_cast<size_t>(f)];
    const int k = frames.k[static_cast<size_t>(f)];
    auto x = v.segment<3>(3 * static_cast<Eigen::Index>(a));
    Vec3 normal_part = Vec3::Zero();
    for (int j = 3 - k; j < 3; ++j) normal_part += Q.col(j) * Q.col(j).dot(x);
    if (keep_normal)
      x = normal_part;
    else
      x -= normal_part;
  }
}

}  // namespace mumodel::mechanics
