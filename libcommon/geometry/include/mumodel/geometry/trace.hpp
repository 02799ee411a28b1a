// SPDX-License-Identifier: GPL-3.0-or-later
// Streamline tracing of a fibre direction field a0: Eq. 8 (explicit Euler) and classical RK4,
// step Delta_f, until the scaffold leaves the domain.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "mumodel/geometry/point_locator.hpp"
#include "mumodel/types.hpp"

namespace mumodel::geometry {

enum class TrackMethod { euler, rk4 };

// a0 at x; returns false when x is outside the domain. The sign of a0 is irrelevant: the tracer
// aligns every evaluation with the current direction of travel.
using DirectionField = std::function<bool(const Vec3& x, Vec3& a)>;

struct TraceOptions {
  TrackMethod method = TrackMethod::rk4;
  double step = 5e-4;               // Delta_f [m]
  std::int64_t max_steps = 100000;  // guard against closed streamlines
  bool end_at_boundary = true;      // finish with a shortened step that ends on the boundary
  int boundary_bisections = 30;     // shortened step found to within step * 2^-bisections
};

struct TraceResult {
  std::vector<Vec3> points;  // after the start point, in order of travel
  bool hit_max_steps = false;
};

// Traces from `start` (inside the domain) in the direction of a0 aligned with `initial`.
TraceResult trace(const DirectionField& field, const Vec3& start, const Vec3& initial,
                  const TraceOptions& opt);

// a0 of a mesh at a point: the containing cell by the locator, interpolated there (Mesh::fibre_at).
// With a gamma threshold, cells with gamma <= threshold (tendon) count as outside; with a
// non-empty `within` (per cell), so do cells it marks 0 (e.g. bone bonded to the muscle, whose
// gamma is 1 too). Remembers the last cell as a hint, so one instance serves one thread.
class MeshDirectionField {
 public:
  explicit MeshDirectionField(const PointLocator& loc, std::optional<double> muscle_threshold = std::nullopt,
                              std::vector<char> within = {})
      : loc_(loc), threshold_(muscle_threshold), within_(std::move(within)) {}
  bool operator()(const Vec3& x, Vec3& a);
  DirectionField as_function() {
    return [this](const Vec3& x, Vec3& a) { return (*this)(x, a); };
  }

 private:
  const PointLocator& loc_;
  std::optional<double> threshold_;
  std::vector<char> within_;
  std::int64_t hint_ = -1;
};

}  // namespace mumodel::geometry
