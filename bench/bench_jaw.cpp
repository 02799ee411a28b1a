// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark of the finite-element jaw (pipelines/masseter/jaw.mk, Sect. 2.3.3 Step 3), each part
// timed as processes (wall and CPU time, peak memory, Newton iterations), at the study's default
// material and fibres (read from jaw.mk): (1) mesh + fibres and the maximal bite at the default
// resolution (config/jaw/mesh.json, 3 mm); (2) one distribution of the study from nothing (mesh,
// seeds, innervation, homogenisation, solve, bite, territory); (3) the whole study (make -j2 all);
// (4) the maximal bite at the two finer levels of jaw-convergence (2.5 and 2 mm). Repeats:
// MUMODEL_BENCH_REPEAT (default 3) for (1) and (2), MUMODEL_BENCH_STUDY_REPEAT (default 1; 0 skips
// it) for (3), MUMODEL_BENCH_FINE_REPEAT (default 1; 0 skips them) for (4); medians printed.
// Targets (the masseter study's issue): one distribution under 2 minutes, the study under 15.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "bench_process.hpp"
#include "mumodel/config.hpp"
#include "mumodel/mechanics/result.hpp"

using Run = bench::ProcessRun;
using bench::median;

namespace {

const std::string kBin = MUMODEL_BIN, kPipe = std::string(MUMODEL_SOURCE) + "/pipelines/masseter";
const std::string kCd = "cd " + kPipe + " && ";

int env_count(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::max(0, std::atoi(v)) : fallback;
}

// The study's default material and fibres, as jaw.mk sets them.
bool jaw_defaults(std::string& material, std::string& fibres) {
  FILE* p = popen(("make -s -C " + kPipe + " -f jaw.mk jaw-defaults").c_str(), "r");
  if (!p) return false;
  char buf[512] = {0};
  const bool got = std::fgets(buf, sizeof buf, p) != nullptr;
  pclose(p);
  std::istringstream in(got ? buf : "");
  return static_cast<bool>(in >> material >> fibres);
}

struct Solve {
  long iterations = 0, steps = 0, cells = 0;
};

Solve solve_stats(const std::string& result) {
  const auto res = mumodel::mechanics::read_result(result);
  Solve s;
  s.steps = static_cast<long>(res.history.n_steps());
  for (auto i : res.history.iterations) s.iterations += i;
  s.cells = static_cast<long>(res.cells.rows());
  return s;
}

mumodel::json peak_of(const std::string& bite_json) {
  std::ifstream js(bite_json);
  return mumodel::json::parse(js)["peak"];
}

void print_peak(const mumodel::json& j) {
  std::printf(
      "    peak bite %.2f N at %.2f s: F_LR %.2f, F_PA %.2f, F_CC %.2f N, horizontal angle %.2f deg, "
      "elevation "
      "%.2f deg\n",
      j["magnitude_N"].get<double>(), j["time_s"].get<double>(), j["F_LR_N"].get<double>(),
      j["F_PA_N"].get<double>(), j["F_CC_N"].get<double>(), j["angle_deg"].get<double>(),
      j["elevation_deg"].get<double>());
}

// Mesh + fibres at `size_flag` and the maximal bite, into dir; false when a step fails.
bool mesh_and_max(const std::string& dir, const std::string& size_flag, const std::string& material,
                  const std::string& fibres, const std::string& max_activity, Run& mesh, Run& solve) {
  std::filesystem::create_directories(dir);
  mesh =
      bench::timed_process(kCd + kBin + "/mesh from-surface --config config/jaw/mesh.json " + size_flag +
                           " --seed 1 -q -o " + dir + "/surface.h5 && " + kBin + "/mesh fibres --laplace " +
                           dir + "/surface.h5 --config " + fibres + " -q -o " + dir + "/mesh.h5");
  if (mesh.status != 0) return false;
  solve = bench::timed_process(
      kCd + kBin + "/fe-solve --mesh " + dir + "/mesh.h5 --activity " + max_activity + " --material " +
      material + " --bc config/jaw/bc.json --config config/jaw/fe.json -q -o " + dir + "/result.h5");
  if (solve.status != 0) return false;
  return bench::timed_process(kBin + "/metrics bite --reactions " + dir +
                              "/result.h5 --set right_occlusal -q --summary " + dir + "/bite.json -o " + dir +
                              "/bite.csv")
             .status == 0;
}

std::string study_make(const std::string& out, const std::string& extra) {
  return "make -s -C " + kPipe + " BIN=" + kBin + " OUT=" + out + " " + extra + " > " + out + ".log 2>&1";
}

// Medians over `n` runs of mesh_and_max into dir; false (with a message) when a run fails.
struct MaxBite {
  double mesh_wall = 0, mesh_cpu = 0, solve_wall = 0, solve_cpu = 0, mem_mb = 0;
  Solve st;
};

bool repeated_max_bite(const std::string& dir, const std::string& size_flag, int n,
                       const std::string& material, const std::string& fibres,
                       const std::string& max_activity, MaxBite& r) {
  std::vector<double> mesh_wall, mesh_cpu, solve_wall, solve_cpu, mem;
  for (int k = 0; k < n; ++k) {
    Run m, s;
    if (!mesh_and_max(dir, size_flag, material, fibres, max_activity, m, s)) {
      std::cerr << "bench_jaw: the maximal bite in " << dir << " failed\n";
      return false;
    }
    mesh_wall.push_back(m.seconds);
    mesh_cpu.push_back(m.cpu);
    solve_wall.push_back(s.seconds);
    solve_cpu.push_back(s.cpu);
    mem.push_back(s.max_rss_kb / 1024.0);
    r.st = solve_stats(dir + "/result.h5");
  }
  r.mesh_wall = median(mesh_wall);
  r.mesh_cpu = median(mesh_cpu);
  r.solve_wall = median(solve_wall);
  r.solve_cpu = median(solve_cpu);
  r.mem_mb = median(mem);
  return true;
}
}  // namespace

int main() {
  const char* env_out = std::getenv("MUMODEL_BENCH_OUT");
  const std::string out =
      env_out ? env_out : (std::filesystem::temp_directory_path() / "mumodel-bench-jaw").string();
  const int repeat = std::max(1, env_count("MUMODEL_BENCH_REPEAT", 3));
  const int study_repeat = env_count("MUMODEL_BENCH_STUDY_REPEAT", 1);
  const int fine_repeat = env_count("MUMODEL_BENCH_FINE_REPEAT", 1);
  std::string material, fibres;
  if (!jaw_defaults(material, fibres)) {
    std::cerr << "bench_jaw: make -f jaw.mk jaw-defaults gave no material and fibres\n";
    return 1;
  }
  std::filesystem::create_directories(out);
  // The activity (no innervation: every unit tetanic) is made once, outside the timing.
  const std::string max_activity = out + "/max-activity.h5";
  if (bench::timed_process(kCd + kBin + "/mu-activity --config config/activity-small.json -q -o " + out +
                           "/activity.h5 && " + kBin + "/mu-activity constant --activity " + out +
                           "/activity.h5 --tetanic -q -o " + max_activity)
          .status != 0) {
    std::cerr << "bench_jaw: mu-activity failed\n";
    return 1;
  }
  std::printf("finite-element jaw (pipelines/masseter/jaw.mk): material %s, fibres %s\n", material.c_str(),
              fibres.c_str());

  // (1) The maximal bite at the default resolution.
  {
    MaxBite r;
    if (!repeated_max_bite(out + "/max", "", repeat, material, fibres, max_activity, r)) return 1;
    std::printf("  maximal bite at the default resolution (3 mm), median of %d\n", repeat);
    std::printf("    mesh (from-surface + fibres): %.1f s wall, %.1f s CPU; %ld tet4 cells\n", r.mesh_wall,
                r.mesh_cpu, r.st.cells);
    std::printf(
        "    fe-solve: %.1f s wall, %.1f s CPU, %ld steps, %ld Newton iterations, peak memory %.0f MB\n",
        r.solve_wall, r.solve_cpu, r.st.steps, r.st.iterations, r.mem_mb);
    print_peak(peak_of(out + "/max/bite.json"));
  }

  // (2) One distribution of the study from nothing: a copy of the study's table with distribution 1.
  {
    std::ifstream in(kPipe + "/config/jaw/study.json");
    auto study = mumodel::json::parse(in);
    auto kept = mumodel::json::array();
    for (const auto& d : study["distributions"])
      if (d["name"] == "1") kept.push_back(d);
    study["distributions"] = kept;
    std::ofstream(out + "/study-1.json") << study.dump(1);
    std::vector<double> wall, cpu;
    Solve st;
    const std::string one = out + "/one";
    for (int k = 0; k < repeat; ++k) {
      std::filesystem::remove_all(one);
      const Run r = bench::timed_process(study_make(
          one, "STUDY=" + out + "/study-1.json " + one + "/1/bite.json " + one + "/1/territory.json"));
      if (r.status != 0) {
        std::cerr << "bench_jaw: one distribution failed (" << one << ".log)\n";
        return 1;
      }
      wall.push_back(r.seconds);
      cpu.push_back(r.cpu);
      st = solve_stats(one + "/1/result.h5");
    }
    std::printf(
        "  one distribution from nothing (mesh, seeds, innervation, homogenise, fe-solve, bite, territory), "
        "median of "
        "%d: %.1f s wall, %.1f s CPU; %ld steps, %ld Newton iterations (target < 120 s)\n",
        repeat, median(wall), median(cpu), st.steps, st.iterations);
    print_peak(peak_of(one + "/1/bite.json"));
  }

  // (3) The whole study (7 distributions, the status quo, the maximal bite, tables, figures).
  if (study_repeat > 0) {
    std::vector<double> wall, cpu;
    const std::string whole = out + "/study";
    for (int k = 0; k < study_repeat; ++k) {
      std::filesystem::remove_all(whole);
      const Run r = bench::timed_process(study_make(whole, "-j2 all"));
      if (r.status != 0) {
        std::cerr << "bench_jaw: the study failed (" << whole << ".log)\n";
        return 1;
      }
      wall.push_back(r.seconds);
      cpu.push_back(r.cpu);
    }
    std::printf(
        "  the whole study (make -j2 all, from nothing), median of %d: %.1f s wall, %.1f s CPU (target < 900 "
        "s)\n",
        study_repeat, median(wall), median(cpu));
  }

  // (4) The finer levels of jaw-convergence: the maximal bite at 2.5 and 2 mm.
  for (const char* size : {"0.0025", "0.002"}) {
    if (fine_repeat == 0) break;
    MaxBite r;
    const std::string dir = out + "/conv-" + size;
    if (!repeated_max_bite(dir, std::string("--size ") + size, fine_repeat, material, fibres, max_activity,
                           r))
      return 1;
    std::printf(
        "  maximal bite at %g mm, median of %d: mesh %.1f s wall, %.1f s CPU; fe-solve %.1f s wall, %.1f s "
        "CPU, "
        "%ld tet4 cells, %ld Newton iterations, peak memory %.0f MB\n",
        std::atof(size) * 1e3, fine_repeat, r.mesh_wall, r.mesh_cpu, r.solve_wall, r.solve_cpu, r.st.cells,
        r.st.iterations, r.mem_mb);
    print_peak(peak_of(dir + "/bite.json"));
  }
  return 0;
}
