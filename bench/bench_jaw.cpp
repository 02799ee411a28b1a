// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark of the finite-element jaw (pipelines/masseter/jaw.mk, Sect. 2.3.3 Step 3): the mesh of
// both BodyParts3D masseters, the mandible and both first molars at the default resolution
// (config/jaw/mesh.json, 3 mm), the per-head fibres, and one solve of both sides under the
// tetanic ramp (the maximal bite), each timed as a process: wall and CPU time, peak memory,
// Newton iterations. Repeats: MUMODEL_BENCH_REPEAT (default 3), medians printed. Target: one
// distribution (mesh + solve) under 2 minutes on the 2-core machine.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "bench_process.hpp"
#include "mumodel/config.hpp"
#include "mumodel/mechanics/result.hpp"

using Run = bench::ProcessRun;
using bench::median;

int main() {
  const std::string bin = MUMODEL_BIN, pipe = std::string(MUMODEL_SOURCE) + "/pipelines/masseter";
  const char* env_out = std::getenv("MUMODEL_BENCH_OUT");
  const std::string out =
      env_out ? env_out : (std::filesystem::temp_directory_path() / "mumodel-bench-jaw").string();
  const int repeat =
      std::getenv("MUMODEL_BENCH_REPEAT") ? std::max(1, std::atoi(std::getenv("MUMODEL_BENCH_REPEAT"))) : 3;
  std::filesystem::create_directories(out + "/max");
  const std::string cd = "cd " + pipe + " && ";
  // The activity (no innervation: every unit tetanic) is made once, outside the timing.
  const Run prep = bench::timed_process(cd + bin + "/mu-activity --config config/activity-small.json -q -o " +
                                        out + "/activity.h5 && " + bin + "/mu-activity constant --activity " +
                                        out + "/activity.h5 --tetanic -q -o " + out + "/max/activity.h5");
  if (prep.status != 0) {
    std::cerr << "bench_jaw: mu-activity failed\n";
    return 1;
  }
  std::printf("finite-element jaw (pipelines/masseter/jaw.mk, default resolution, maximal bite)\n");
  std::vector<double> mesh_wall, mesh_cpu, solve_wall, solve_cpu, total_wall, mem;
  long iterations = 0, steps = 0, cells = 0;
  for (int k = 0; k < repeat; ++k) {
    const Run m =
        bench::timed_process(cd + bin + "/mesh from-surface --config config/jaw/mesh.json --seed 1 -q -o " +
                             out + "/surface.h5 && " + bin + "/mesh fibres --laplace " + out +
                             "/surface.h5 --config config/jaw/fibres.json -q -o " + out + "/mesh.h5");
    if (m.status != 0) {
      std::cerr << "bench_jaw: mesh failed\n";
      return 1;
    }
    mesh_wall.push_back(m.seconds);
    mesh_cpu.push_back(m.cpu);
    const Run s =
        bench::timed_process(cd + bin + "/fe-solve --mesh " + out + "/mesh.h5 --activity " + out +
                             "/max/activity.h5 --material config/jaw/material.json --bc config/jaw/bc.json "
                             "--config config/jaw/fe.json -q -o " +
                             out + "/max/result.h5");
    if (s.status != 0) {
      std::cerr << "bench_jaw: fe-solve failed\n";
      return 1;
    }
    solve_wall.push_back(s.seconds);
    solve_cpu.push_back(s.cpu);
    total_wall.push_back(m.seconds + s.seconds);
    mem.push_back(s.max_rss_kb / 1024.0);
    const auto res = mumodel::mechanics::read_result(out + "/max/result.h5");
    steps = static_cast<long>(res.history.n_steps());
    iterations = 0;
    for (auto i : res.history.iterations) iterations += i;
    cells = static_cast<long>(res.cells.rows());
  }
  const Run b = bench::timed_process(bin + "/metrics bite --reactions " + out +
                                     "/max/result.h5 --set right_occlusal -q --summary " + out +
                                     "/bite.json -o " + out + "/bite.csv");
  if (b.status != 0) {
    std::cerr << "bench_jaw: metrics bite failed\n";
    return 1;
  }
  std::ifstream js(out + "/bite.json");
  const auto j = mumodel::json::parse(js)["peak"];
  std::printf("  mesh (from-surface + fibres), median of %d: %.1f s wall, %.1f s CPU; %ld tet4 cells\n",
              repeat, median(mesh_wall), median(mesh_cpu), cells);
  std::printf(
      "  fe-solve, median of %d: %.1f s wall, %.1f s CPU, %ld steps, %ld Newton iterations, peak memory %.0f "
      "MB\n",
      repeat, median(solve_wall), median(solve_cpu), steps, iterations, median(mem));
  std::printf("  one distribution (mesh + solve): %.1f s wall (target < 120 s)\n", median(total_wall));
  std::printf(
      "  peak bite %.2f N at %.2f s: F_LR %.2f, F_PA %.2f, F_CC %.2f N, horizontal angle %.2f deg, elevation "
      "%.2f deg\n",
      j["magnitude_N"].get<double>(), j["time_s"].get<double>(), j["F_LR_N"].get<double>(),
      j["F_PA_N"].get<double>(), j["F_CC_N"].get<double>(), j["angle_deg"].get<double>(),
      j["elevation_deg"].get<double>());
  return 0;
}
