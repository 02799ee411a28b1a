// SPDX-License-Identifier: GPL-3.0-or-later
// The masseter with the fibre field `mesh masseter` gives it: make_masseter with the geometry
// area's Laplace solver passed in (the tests, like the tool, may see both areas).
#pragma once
#include "mumodel/geometry/laplace_fibres.hpp"
#include "mumodel/masseter/geometry.hpp"

namespace mumodel_test {

inline mumodel::MatX3 laplace_a0(const mumodel::Mesh& m, const std::string& from_set,
                                 const std::string& to_set) {
  mumodel::geometry::LaplaceOptions opt;
  opt.from_set = from_set;
  opt.to_set = to_set;
  return mumodel::geometry::laplace_fibres(m, opt, "mesh masseter").direction;
}

inline mumodel::Mesh masseter_mesh(const mumodel::masseter::MasseterSpec& spec) {
  return mumodel::masseter::make_masseter(spec, laplace_a0);
}

}  // namespace mumodel_test
