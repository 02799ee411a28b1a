// SPDX-License-Identifier: GPL-3.0-or-later
// Structured box meshes: hex8 grid, its conforming 6-tet (Kuhn) split, and quad4 cross-sections.
#include "mumodel/geometry/box.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "mumodel/errors.hpp"

namespace mumodel::geometry {
namespace {

// Hex-local index of the corner with offsets (bx, by, bz) in the VTK/Gmsh node order.
constexpr int kCorner[2][2][2] = {{{0, 4}, {3, 7}}, {{1, 5}, {2, 6}}};
// Bit offsets of each hex-local node.
constexpr int kOffset[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                               {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

// The six tets of the Kuhn split: paths 000 -> e_a -> e_a + e_b -> 111 over the permutations
// (a, b, c) of the axes. Every hex is split the same way, so neighbouring hexes cut their shared
// face along the same diagonal (the split is conforming). Each tet is ordered with positive volume.
std::array<std::array<int, 4>, 6> kuhn_tets() {
  std::array<std::array<int, 4>, 6> tets{};
  int perm[3] = {0, 1, 2};
  int n = 0;
  do {
    int b[3] = {0, 0, 0};
    std::array<int, 4> t{};
    t[0] = kCorner[0][0][0];
    for (int s = 0; s < 3; ++s) {
      b[perm[s]] = 1;
      t[s + 1] = kCorner[b[0]][b[1]][b[2]];
    }
    Mat3 J;
    for (int d = 0; d < 3; ++d)
      for (int a = 0; a < 3; ++a) J(a, d) = kOffset[t[d + 1]][a] - kOffset[t[0]][a];
    if (J.determinant() < 0) std::swap(t[1], t[2]);
    tets[n++] = t;
  } while (std::next_permutation(perm, perm + 3));
  return tets;
}

std::int64_t integer_count(Config& cfg, const std::string& key, double v) {
  if (v != std::floor(v) || v < 1 || v > 1e6) cfg.fail(key, "integers in [1, 1000000]");
  return static_cast<std::int64_t>(v);
}

}  // namespace

BoxSpec box_spec(CellType t, const Vec3& size, std::array<std::int64_t, 3> cells, const Vec3& origin) {
  BoxSpec s;
  s.cell_type = t;
  s.size = size;
  s.cells = cells;
  s.origin = origin;
  return s;
}

BoxSpec box_spec_from_config(Config& cfg) {
  BoxSpec s;
  s.cell_type = cfg.choice("cell_type", s.cell_type,
                           {{"hex8", CellType::hex8}, {"tet4", CellType::tet4}, {"quad4", CellType::quad4}},
                           "hex8; tet4 (6 tets per hex); quad4 (2D cross-section at z = 0)");
  const auto o = cfg.numbers("origin", {s.origin[0], s.origin[1], s.origin[2]}, 3, Range::any(), "m",
                             "lower corner of the box");
  const auto z = cfg.numbers("size", {s.size[0], s.size[1], s.size[2]}, 3, Range::positive(), "m",
                             "edge lengths of the box (size[2] unused for quad4)");
  const auto n = cfg.numbers("cells", {double(s.cells[0]), double(s.cells[1]), double(s.cells[2])}, 3,
                             Range::at_least(1), "1", "cells per axis (cells[2] unused for quad4)");
  for (int d = 0; d < 3; ++d) {
    s.origin[d] = o[d];
    s.size[d] = z[d];
    s.cells[d] = integer_count(cfg, "cells", n[d]);
  }
  cfg.record("cells", std::vector<std::int64_t>(s.cells.begin(), s.cells.end()));
  s.fields = field_spec_from_config(cfg);
  return s;
}

std::vector<Region> tendon_end_regions(const BoxSpec& spec, double muscle_to_tendon) {
  const double x0 = spec.origin[0], L = spec.size[0];
  const double Lt = L / (2.0 * (1.0 + muscle_to_tendon));
  Region a, b;
  a.max[0] = x0 + Lt;
  a.gamma = 0.0;
  b.min[0] = x0 + L - Lt;
  b.gamma = 0.0;
  return {a, b};
}

Mesh make_box(const BoxSpec& spec) {
  const bool flat = spec.cell_type == CellType::quad4;
  require_input(spec.cell_type != CellType::tri3, "mesh box: cell type tri3 is not generated (use quad4)");
  const int naxes = flat ? 2 : 3;
  require_input((spec.size.head(naxes).array() > 0).all() && spec.size.head(naxes).allFinite(),
                "mesh box: size must be positive");
  require_input(spec.origin.allFinite(), "mesh box: origin must be finite");
  const std::int64_t nx = spec.cells[0], ny = spec.cells[1], nz = flat ? 0 : spec.cells[2];
  require_input(nx >= 1 && ny >= 1 && (flat || nz >= 1), "mesh box: cells must be >= 1 per axis");
  const std::int64_t px = nx + 1, py = ny + 1, pz = nz + 1;
  auto node_id = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return i + px * (j + py * k); };

  Mesh m;
  m.cell_type = spec.cell_type;
  m.nodes.resize(px * py * pz, 3);
  for (std::int64_t k = 0; k < pz; ++k)
    for (std::int64_t j = 0; j < py; ++j)
      for (std::int64_t i = 0; i < px; ++i) {
        const std::int64_t id = node_id(i, j, k);
        m.nodes(id, 0) = spec.origin[0] + spec.size[0] * (double(i) / double(nx));
        m.nodes(id, 1) = spec.origin[1] + spec.size[1] * (double(j) / double(ny));
        m.nodes(id, 2) = flat ? 0.0 : spec.origin[2] + spec.size[2] * (double(k) / double(nz));
      }

  const std::int64_t nhex = nx * ny * std::max<std::int64_t>(nz, 1);
  if (flat) {
    m.cells.resize(nhex, 4);
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i) {
        const std::int64_t c = i + nx * j;
        m.cells.row(c) << node_id(i, j, 0), node_id(i + 1, j, 0), node_id(i + 1, j + 1, 0),
            node_id(i, j + 1, 0);
      }
  } else {
    const bool tets = spec.cell_type == CellType::tet4;
    const auto kuhn = kuhn_tets();
    m.cells.resize(tets ? 6 * nhex : nhex, tets ? 4 : 8);
    for (std::int64_t k = 0; k < nz; ++k)
      for (std::int64_t j = 0; j < ny; ++j)
        for (std::int64_t i = 0; i < nx; ++i) {
          const std::int64_t h = i + nx * (j + ny * k);
          std::int64_t hex[8];
          for (int a = 0; a < 8; ++a)
            hex[a] = node_id(i + kOffset[a][0], j + kOffset[a][1], k + kOffset[a][2]);
          if (!tets) {
            for (int a = 0; a < 8; ++a) m.cells(h, a) = hex[a];
          } else {
            for (int t = 0; t < 6; ++t)
              for (int a = 0; a < 4; ++a) m.cells(6 * h + t, a) = hex[kuhn[t][a]];
          }
        }
  }

  // Faces: a node lies on face (axis d, side s) when its grid index along d is 0 or n_d; a cell
  // side belongs to the face when all its nodes do.
  const char* names[3][2] = {{"xmin", "xmax"}, {"ymin", "ymax"}, {"zmin", "zmax"}};
  const std::int64_t last[3] = {nx, ny, nz};
  auto grid_index = [&](std::int64_t id, int d) {
    return d == 0 ? id % px : d == 1 ? (id / px) % py : id / (px * py);
  };
  const int nf = faces_per_cell(m.cell_type);
  std::vector<std::vector<int>> faces(nf);
  for (int f = 0; f < nf; ++f) faces[f] = face_nodes(m.cell_type, f);
  for (int d = 0; d < naxes; ++d)
    for (int s = 0; s < 2; ++s) {
      const std::int64_t target = s ? last[d] : 0;
      auto& ns = m.node_sets[names[d][s]];
      for (std::int64_t id = 0; id < m.n_nodes(); ++id)
        if (grid_index(id, d) == target) ns.push_back(id);
      auto& ss = m.side_sets[names[d][s]];
      const std::int64_t layer = s ? last[d] - 1 : 0;  // hex/quad layer along the face
      for (std::int64_t c = 0; c < m.n_cells(); ++c) {
        const std::int64_t h = m.cell_type == CellType::tet4 ? c / 6 : c;
        const std::int64_t hi[3] = {h % nx, (h / nx) % ny, h / (nx * ny)};
        if (hi[d] != layer) continue;
        for (int f = 0; f < nf; ++f) {
          bool on = true;
          for (int a : faces[f]) on = on && grid_index(m.cells(c, a), d) == target;
          if (on) ss.push_back(Side{c, static_cast<std::int32_t>(f)});
        }
      }
    }
  apply_fields(m, spec.fields, "mesh box");
  return m;
}

}  // namespace mumodel::geometry
