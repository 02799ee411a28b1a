// SPDX-License-Identifier: GPL-3.0-or-later
// CSV and gnuplot views of an EMG (see output.hpp).
#include "mumodel/emg/output.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "mumodel/artefact.hpp"
#include "mumodel/atomic_file.hpp"
#include "mumodel/errors.hpp"

namespace mumodel::emg {

void write_signals_csv(const std::string& path, const Emg& e, const Montage& m) {
  TextWriter w(path);
  std::ostream& o = w.out();
  o << "time";
  for (const Channel& c : m.channels) o << "," << c.name;
  o << "\n" << std::setprecision(10);
  for (size_t j = 0; j < e.time.size(); ++j) {
    o << e.time[j];
    for (Eigen::Index c = 0; c < e.signals.rows(); ++c) o << "," << e.signals(c, j);
    o << "\n";
  }
  w.commit();
}

std::vector<double> peak_to_peak(const Emg& e, int unit) {
  const MatXd& T = e.templates.at(unit);
  std::vector<double> v(T.rows());
  for (Eigen::Index c = 0; c < T.rows(); ++c) v[c] = T.row(c).maxCoeff() - T.row(c).minCoeff();
  return v;
}

std::vector<int> default_figure_units(const Emg& e) {
  std::vector<int> with;
  for (size_t u = 0; u < e.templates.size(); ++u)
    if (e.templates[u].size() && e.templates[u].cwiseAbs().maxCoeff() > 0)
      with.push_back(static_cast<int>(u) + 1);
  if (with.size() <= 3) return with;
  return {with.front(), with[with.size() / 2], with.back()};
}

namespace {

struct Scratch {
  std::string dir;
  Scratch() {
    char tmpl[] = "/tmp/emg-plot-XXXXXX";
    if (!mkdtemp(tmpl)) throw RuntimeError("plot: cannot create a temporary folder");
    dir = tmpl;
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  std::string file(const std::string& n) const { return dir + "/" + n; }
};

}  // namespace

void plot_emg(const std::string& png, const Emg& e, const Montage& m, const std::vector<int>& units) {
  for (int u : units)
    require_input(
        u >= 1 && u <= static_cast<int>(e.templates.size()),
        "figure.units: unit " + std::to_string(u) + " is not in 1.." + std::to_string(e.templates.size()));
  const Group& g = m.groups.front();
  Scratch s;
  std::ostringstream gp;
  const int panels = static_cast<int>(units.size()) + 1;
  AtomicFile out(png);
  gp << "set terminal pngcairo size " << 360 * panels << ",520 font 'sans,10'\n"
     << "set output '" << out.temporary() << "'\n"
     << "set multiplot layout 1," << panels << " title 'EMG of group " << g.name << " ("
     << name_of(g.derivation, kDerivations) << ")'\n";
  for (int u : units) {
    const auto p2p = peak_to_peak(e, u - 1);
    const std::string f = s.file("map" + std::to_string(u));
    std::ofstream d(f);
    d << std::setprecision(8);
    for (int r = 0; r < g.channel_rows; ++r) {
      for (int c = 0; c < g.columns; ++c)
        d << (c ? " " : "") << 1e6 * p2p[g.first_channel + r * g.columns + c];
      d << "\n";
    }
    if (!d) throw RuntimeError("plot: cannot write " + f);
    gp << "set title 'unit " << u
       << ": MUAP peak-to-peak [uV]'\nset xlabel 'column'\nset ylabel 'row (along direction)'\n"
       << "set size ratio -1\nset palette rgb 21,22,23\nunset key\n"
       << "set xrange [-0.5:" << g.columns - 0.5 << "]\nset yrange [-0.5:" << g.channel_rows - 0.5 << "]\n"
       << "plot '" << f << "' matrix with image\n";
  }
  const int col = g.columns / 2;
  const std::string f = s.file("column");
  std::ofstream d(f);
  d << std::setprecision(8);
  double span = 0.0;
  for (int r = 0; r < g.channel_rows; ++r) {
    const Eigen::Index ch = g.first_channel + r * g.columns + col;
    span = std::max(span, e.signals.row(ch).cwiseAbs().maxCoeff());
  }
  if (span <= 0) span = 1e-6;
  for (size_t j = 0; j < e.time.size(); ++j) {
    d << e.time[j];
    for (int r = 0; r < g.channel_rows; ++r)
      d << " " << e.signals(g.first_channel + r * g.columns + col, j) / (2 * span) + r;
    d << "\n";
  }
  if (!d) throw RuntimeError("plot: cannot write " + f);
  d.close();
  char scale[64];
  std::snprintf(scale, sizeof scale, "%.3g", 2e3 * span);
  gp << "set size noratio\nset autoscale\nset title 'column " << col + 1 << ": signals (1 row = " << scale
     << " mV)'\n"
     << "set xlabel 'time [s]'\nset ylabel 'channel row'\nset yrange [-1:" << g.channel_rows << "]\nplot ";
  for (int r = 0; r < g.channel_rows; ++r)
    gp << (r ? ", " : "") << "'" << f << "' using 1:" << r + 2 << " with lines lc rgb 'black' lw 0.7 notitle";
  gp << "\nunset multiplot\n";
  const std::string script = s.file("emg.gp");
  {
    std::ofstream sc(script);
    sc << gp.str();
  }
  const std::string cmd = "gnuplot '" + script + "' 2>/dev/null";
  const int rc = std::system(cmd.c_str());
  std::error_code ec;
  if (rc != 0 || std::filesystem::file_size(out.temporary(), ec) == 0 || ec)
    throw RuntimeError("plot: gnuplot failed (is gnuplot installed?) drawing " + png);
  out.commit();
}

}  // namespace mumodel::emg
