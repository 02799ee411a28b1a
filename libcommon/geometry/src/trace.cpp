// SPDX-License-Identifier: GPL-3.0-or-later
// Fibre scaffold tracing: X(r+1) = X(r) + a0(X(r)) Delta_f (Eq. 8), or RK4 with the same step.
#include "mumodel/geometry/trace.hpp"

#include <optional>

#include "mumodel/errors.hpp"

namespace mumodel::geometry {
namespace {

// A closing step shorter than this fraction of Delta_f would nearly duplicate the last point
// (and double its weight in Eq. 13), so it is dropped.
constexpr double kMinEndFraction = 1e-6;

// a0 at x aligned with `dir` (a0 is a line field: its sign carries no meaning).
bool aligned(const DirectionField& f, const Vec3& x, const Vec3& dir, Vec3& a) {
  if (!f(x, a)) return false;
  if (a.dot(dir) < 0) a = -a;
  return true;
}

// One step of length h from x, whose aligned a0 is ax; nullopt when any evaluation point or the
// end point is outside. On success `dir` is the increment direction and `a_end` a0 at the end.
std::optional<Vec3> step(const DirectionField& f, TrackMethod method, const Vec3& x, const Vec3& ax, double h,
                         Vec3& dir, Vec3& a_end) {
  Vec3 inc = ax;
  if (method == TrackMethod::rk4) {
    Vec3 k2, k3, k4;
    if (!aligned(f, x + 0.5 * h * ax, ax, k2)) return std::nullopt;
    if (!aligned(f, x + 0.5 * h * k2, ax, k3)) return std::nullopt;
    if (!aligned(f, x + h * k3, ax, k4)) return std::nullopt;
    inc = (ax + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
  }
  const Vec3 y = x + h * inc;
  if (!aligned(f, y, inc, a_end)) return std::nullopt;
  dir = inc;
  return y;
}

}  // namespace

TraceResult trace(const DirectionField& field, const Vec3& start, const Vec3& initial,
                  const TraceOptions& opt) {
  require_input(opt.step > 0, "trace: step must be positive");
  TraceResult r;
  Vec3 a;
  if (!aligned(field, start, initial, a)) return r;
  Vec3 x = start;
  for (std::int64_t n = 0;; ++n) {
    if (n >= opt.max_steps) {
      r.hit_max_steps = true;
      break;
    }
    Vec3 dir, a_next;
    if (auto y = step(field, opt.method, x, a, opt.step, dir, a_next)) {
      r.points.push_back(*y);
      x = *y;
      a = a_next;
      continue;
    }
    if (opt.end_at_boundary) {
      // Largest fraction of the step that stays inside, by bisection.
      double lo = 0.0, hi = opt.step;
      std::optional<Vec3> best;
      for (int i = 0; i < opt.boundary_bisections; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (auto y = step(field, opt.method, x, a, mid, dir, a_next)) {
          lo = mid;
          best = y;
        } else {
          hi = mid;
        }
      }
      if (best && lo >= kMinEndFraction * opt.step) r.points.push_back(*best);
    }
    break;
  }
  return r;
}

bool MeshDirectionField::operator()(const Vec3& x, Vec3& a) {
  const auto loc = loc_.locate(x, hint_);
  if (!loc) return false;
  hint_ = loc->cell;
  if (threshold_ && !(loc_.mesh().gamma[loc->cell] > *threshold_)) return false;
  if (!within_.empty() && !within_[loc->cell]) return false;
  a = loc_.mesh().fibre_at(loc->cell, loc->xi.data());
  return true;
}

}  // namespace mumodel::geometry
