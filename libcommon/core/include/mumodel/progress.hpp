// SPDX-License-Identifier: GPL-3.0-or-later
// stderr progress for long work and wall-clock timings, for the libraries' long loops (kept apart
// from cli.hpp so that they do not compile CLI11).
#pragma once
#include <chrono>
#include <string>

namespace mumodel {

// Wall seconds since t0 (for the timings tools and benchmarks report).
inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// At most a line every `interval` seconds, prefixed with the tool's name; silent when quiet.
class Progress {
 public:
  Progress(bool quiet, std::string what, double total = 0.0, double interval_s = 1.0);
  void update(double done, const std::string& extra = "");
  void message(const std::string& line);  // always printed unless quiet
  void done(const std::string& extra = "");

 private:
  bool quiet_;
  std::string what_;
  double total_;
  double interval_;
  double start_;
  double last_;
};

}  // namespace mumodel
