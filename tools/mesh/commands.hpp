// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh tool's kernels, one per cmd_*.cpp; main.cpp lists them in its command table.
#pragma once
#include <memory>

#include "mumodel/kernel.hpp"

namespace mesh_tool {

// A config's `scale` without the key: the file's lengths are metres (mesh import, mesh sets).
inline constexpr double kMetresPerFileUnit = 1.0;

std::unique_ptr<mumodel::Kernel> make_box();
std::unique_ptr<mumodel::Kernel> make_fibres();
std::unique_ptr<mumodel::Kernel> make_from_surface();
std::unique_ptr<mumodel::Kernel> make_import();
std::unique_ptr<mumodel::Kernel> make_masseter();
std::unique_ptr<mumodel::Kernel> make_sets();

}  // namespace mesh_tool
