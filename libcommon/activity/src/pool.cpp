// SPDX-License-Identifier: GPL-3.0-or-later
// Pool run (Sect. 2.2.2 Steps 1-3): one CVODE system per unit, units shared out to worker threads
// by an atomic counter; a unit's result depends only on its own inputs, so not on the threads.
#include "mumodel/activity/pool.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

#include "mumodel/artefact.hpp"
#include "mumodel/checkpoint.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/progress.hpp"

namespace mumodel::activity {

namespace {
// mu-activity's state in the tools' one checkpoint format.
const CheckpointState kPoolState{"mu-activity", 1};

struct Checkpoint {
  std::vector<std::int32_t> done;  // per unit 0/1
  MatXd alpha;                     // n_t x n_units
  std::vector<double> a2max;
};

void write_checkpoint(const std::string& path, const std::string& fingerprint, const Checkpoint& c) {
  Provenance prov = Provenance::current();
  ArtefactWriter w(path, kCheckpointFormat, kCheckpointVersion, prov);
  stamp_checkpoint(w, fingerprint, kPoolState);
  w.write("done", c.done, {c.done.size()});
  w.write("alpha", c.alpha.data(),
          {static_cast<std::uint64_t>(c.alpha.rows()), static_cast<std::uint64_t>(c.alpha.cols())}, "1");
  w.write("a2max", c.a2max, {c.a2max.size()}, "1");
  w.commit();
}

bool read_checkpoint(const std::string& path, const std::string& fingerprint, Checkpoint& c) {
  const std::unique_ptr<ArtefactReader> opened = open_checkpoint(path, fingerprint, kPoolState);
  if (!opened) return false;
  const ArtefactReader& r = *opened;
  const auto n = static_cast<long long>(c.done.size());
  const auto done = r.integers("done", {n});
  const auto alpha = r.doubles("alpha", {c.alpha.rows(), n});
  const auto a2 = r.doubles("a2max", {n});
  for (long long i = 0; i < n; ++i) c.done[i] = done[i] != 0;
  c.alpha = Eigen::Map<const MatXd>(alpha.data(), c.alpha.rows(), n);
  c.a2max = a2;
  return true;
}
}  // namespace

double normalise(double a2, double a2max, int unit, double slack) {
  const double a = a2 / a2max;
  if (a < -slack || a > 1.0 + slack) {
    std::ostringstream s;
    s << "unit " << unit << ": A2 / A2max = " << a << " outside [0, 1]; the protocol stimulates it beyond "
      << "the tetanic plateau (raise normalisation.tetanic_rate)";
    throw RuntimeError(s.str());
  }
  return std::clamp(a, 0.0, 1.0);
}

PoolResult run_pool(const Settings& s, const RunOptions& o) {
  const int n = s.n_units;
  const std::vector<double> times = s.output_times();
  const auto nt = static_cast<Eigen::Index>(times.size());
  const auto trains = discharge_trains(s, o.seed);

  PoolResult res;
  res.stats.assign(static_cast<size_t>(n), SolverStats{});
  Checkpoint ck;
  ck.done.assign(static_cast<size_t>(n), 0);
  ck.alpha = MatXd::Zero(nt, n);
  ck.a2max.assign(static_cast<size_t>(n), 0.0);
  if (o.resume && !o.checkpoint.empty() && read_checkpoint(o.checkpoint, o.fingerprint, ck))
    res.resumed_units = static_cast<int>(std::count(ck.done.begin(), ck.done.end(), 1));

  // The membrane does not depend on the unit, so its tetanic orbit is computed once.
  State orbit;
  {
    UnitIntegrator integ(s.model, s.solver);
    orbit = membrane_orbit(integ, s.tetanus);
  }

  const double slack = kNormaliseSlackPerRtol * s.solver.rtol;
  std::vector<int> todo;
  for (int i = 0; i < n; ++i)
    if (!ck.done[i]) todo.push_back(i);
  std::atomic<size_t> next{0};
  std::mutex mutex;
  int since_checkpoint = 0;
  std::string error;
  bool input_error = false;
  Progress progress(o.quiet, "mu-activity units", static_cast<double>(n));
  int finished = res.resumed_units;

  auto stopped = [&]() { return o.stop && o.stop->load() != 0; };
  auto worker = [&]() {
    try {
      UnitIntegrator integ(s.model, s.solver);
      UnitIntegrator affine(s.model, s.solver, kAffineCopies);
      std::vector<State> samples;
      while (!stopped()) {
        const size_t k = next++;
        if (k >= todo.size()) break;
        const int i = todo[k];
        {
          std::lock_guard<std::mutex> lock(mutex);
          if (!error.empty()) break;
        }
        integ.reset_stats();
        affine.reset_stats();
        const double a2max = tetanic_a2max(affine, s.tetanus, orbit, s.scaling[i]);
        integ.run(s.scaling[i], trains[i], 0.0, State{}, times.back(), times, &samples);
        std::vector<double> col(static_cast<size_t>(nt));
        for (Eigen::Index t = 0; t < nt; ++t) col[t] = normalise(samples[t][kA2], a2max, i + 1, slack);

        std::lock_guard<std::mutex> lock(mutex);
        for (Eigen::Index t = 0; t < nt; ++t) ck.alpha(t, i) = col[t];
        ck.a2max[i] = a2max;
        ck.done[i] = 1;
        res.stats[i] = integ.stats();
        res.stats[i] += affine.stats();
        progress.update(++finished);
        if (!o.checkpoint.empty() && s.checkpoint_every > 0 && ++since_checkpoint >= s.checkpoint_every) {
          since_checkpoint = 0;
          write_checkpoint(o.checkpoint, o.fingerprint, ck);
        }
      }
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex);
      if (error.empty()) {
        error = e.what();
        input_error = dynamic_cast<const InputError*>(&e) != nullptr;
      }
    }
  };
  const int nthreads = std::max(1, std::min<int>(o.threads, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < nthreads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (!error.empty()) {
    if (input_error) throw InputError(error);
    throw RuntimeError(error);
  }
  if (stopped() && std::count(ck.done.begin(), ck.done.end(), 1) < n) {
    std::string where = "no checkpoint (checkpoint.every_units is 0)";
    if (!o.checkpoint.empty() && s.checkpoint_every > 0) {
      write_checkpoint(o.checkpoint, o.fingerprint, ck);
      where = "checkpoint kept in " + o.checkpoint + "; rerun with --resume";
    }
    throw RuntimeError("stopped by signal " + std::to_string(o.stop->load()) + " before the last unit; " +
                       where);
  }
  progress.done();

  Activity& a = res.activity;
  a.kind = "motor-units";
  a.time = times;
  a.alpha = ck.alpha;
  a.spike_offsets.assign(1, 0);
  for (const auto& tr : trains) {
    a.spike_times.insert(a.spike_times.end(), tr.begin(), tr.end());
    a.spike_offsets.push_back(static_cast<std::int64_t>(a.spike_times.size()));
  }
  a.thresholds = s.thresholds;
  a.peak_rates = s.peak_rates;
  a.rate_scaling = s.scaling;
  if (s.protocol.kind == ProtocolKind::drive) {
    a.drive_time = s.protocol.drive.time();
    a.drive_value = s.protocol.drive.value();
  }
  res.a2max = ck.a2max;
  return res;
}

}  // namespace mumodel::activity
