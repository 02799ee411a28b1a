// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmarks of mumodel_geometry: point location and fibre-track (Eq. 8 / RK4) at the masseter's
// size (about 1200 scaffolds through a few thousand cells), and CGAL Mesh_3 of both BodyParts3D
// masseters with the mandible (several surfaces, one conforming mesh); medians of several runs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <vector>

#include "mumodel/geometry/box.hpp"
#include "mumodel/geometry/fibre_track.hpp"
#include "mumodel/geometry/surface_mesh.hpp"

using namespace mumodel;
using namespace mumodel::geometry;

namespace {

double median_seconds(int runs, const std::function<void()>& f) {
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    const auto a = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// A 50 x 25 x 25 mm muscle with a node-located a0 that bends 30 degrees along its length, so the
// scaffolds are curved and cross many cells.
Mesh muscle(CellType t, std::array<std::int64_t, 3> cells) {
  BoxSpec b;
  b.cell_type = t;
  b.size = Vec3(0.05, 0.025, 0.025);
  b.cells = cells;
  b.fields.fibre_location = FieldLocation::node;
  Mesh m = make_box(b);
  for (std::int64_t n = 0; n < m.n_nodes(); ++n) {
    const double ang = (M_PI / 6) * (m.nodes(n, 0) / 0.05 - 0.5);
    m.fibre_direction.row(n) << std::cos(ang), std::sin(ang), 0.0;
  }
  return m;
}

void bench_track(const char* name, const Mesh& m, TrackMethod method) {
  FibreTrackOptions o;
  o.seeds.spacing = 0.025 / 35;  // 35 x 35 lattice, cut by the plane: about 1200 seeds
  o.trace.step = 5e-4;
  o.trace.method = method;
  Scaffolds s;
  const double t = median_seconds(5, [&] { s = track_fibres(m, o); });
  std::printf("fibre-track %-5s %-6s %6lld cells: %5lld scaffolds, %7lld points, median %.3f s\n",
              method == TrackMethod::rk4 ? "rk4" : "euler", name, (long long)m.n_cells(), (long long)s.size(),
              (long long)s.points.rows(), t);
}

// Both masseters (two parts each) and the mandible of BodyParts3D (mm), from the configured
// MUMODEL_DATA_DIR (not distributed with mumodel, docs/parameters.md).
void bench_jaw() {
  const std::string d = std::string(MUMODEL_DATA_DIR) + "/bodyparts3d/";
  if (!std::filesystem::exists(d + "FMA52748.stl")) {
    std::printf("masseters + mandible: skipped (no %s; configure with -DMUMODEL_DATA_DIR=FOLDER)\n",
                d.c_str());
    return;
  }
  for (double size : {0.003, 0.0015}) {
    SurfaceMeshOptions o;
    o.scale = 1e-3;
    o.size = size;
    o.parts = {{d + "FMA52748.stl", "mandible", true, 3},
               {d + "FMA49004.stl", "right_superficial", true, 2},
               {d + "FMA49001.stl", "right_deep", true, 1},
               {d + "FMA49005.stl", "left_superficial", true, 2},
               {d + "FMA49002.stl", "left_deep", true, 1}};
    Mesh m;
    // 1.5 mm takes minutes (600,000 tets): one run; 3 mm the median of three.
    const double t = median_seconds(size < 0.002 ? 1 : 3, [&] { m = mesh_surfaces(o); });
    std::printf("masseters + mandible, size %.1f mm: %lld tets, %lld nodes, %.2f s;", 1e3 * size,
                (long long)m.n_cells(), (long long)m.n_nodes(), t);
    for (const auto& [name, cells] : m.cell_sets) std::printf(" %s %zu", name.c_str(), cells.size());
    std::printf("\n");
  }
}

}  // namespace

int main() {
  bench_jaw();
  for (auto [t, name] : {std::pair{CellType::hex8, "hex8"}, std::pair{CellType::tet4, "tet4"}}) {
    const Mesh m = muscle(t, t == CellType::hex8 ? std::array<std::int64_t, 3>{20, 10, 10}
                                                 : std::array<std::int64_t, 3>{10, 6, 6});
    PointLocator* keep = nullptr;
    const double tb = median_seconds(5, [&] {
      delete keep;
      keep = new PointLocator(m);
    });
    std::mt19937_64 g(1);
    std::vector<Vec3> pts(200000);
    for (auto& p : pts)
      p = Vec3(0.05 * double(g() >> 11) * 0x1.0p-53, 0.025 * double(g() >> 11) * 0x1.0p-53,
               0.025 * double(g() >> 11) * 0x1.0p-53);
    std::size_t found = 0;
    const double tl = median_seconds(5, [&] {
      found = 0;
      for (const auto& p : pts) found += keep->locate(p).has_value();
    });
    std::printf("locator %-6s %6lld cells: build %.2f ms, %.2f us per locate (%zu of %zu inside)\n", name,
                (long long)m.n_cells(), 1e3 * tb, 1e6 * tl / double(pts.size()), found, pts.size());
    delete keep;
    bench_track(name, m, TrackMethod::euler);
    bench_track(name, m, TrackMethod::rk4);
  }
  BoxSpec big;
  big.cells = {100, 100, 100};
  Mesh m;
  const double tbox = median_seconds(3, [&] { m = make_box(big); });
  std::printf("mesh box hex8 100^3 = %lld cells: median %.2f s\n", (long long)m.n_cells(), tbox);
  return 0;
}
