// SPDX-License-Identifier: GPL-3.0-or-later
// Provenance of any mumodel artefact (docs/design.md, "Artefacts"): the root attributes format,
// format_version, producer, command, parameters and inputs, and a check of the input hashes.
#pragma once
#include <string>
#include <vector>

#include "mumodel/config.hpp"

namespace mumodel::inspect {

struct ArtefactInfo {
  std::string path, format, producer, command;
  long long format_version = 0;
  json parameters = json::object();
  json inputs = json::array();  // [{"path":..., "sha256":...}]
};

// Reads the root attributes of any kind of artefact; InputError when the file is missing, not
// HDF5, or lacks the attributes every artefact carries.
ArtefactInfo read_info(const std::string& path);

// The human-readable summary `inspect FILE` prints (with each cell set's law for an fe-solve
// result with materials per set).
std::string describe(const ArtefactInfo& info);

enum class InputState { ok, changed, missing };
struct InputCheck {
  std::string recorded;  // path as recorded
  std::string resolved;  // the file hashed (empty when missing)
  std::string expected, found;
  InputState state = InputState::missing;
};

// Where a recorded input path is looked for: `base`/path when base is given; otherwise the path
// as recorded (relative to the current folder, as the producing tool saw it), then relative to
// the artefact's folder, then the bare file name in the artefact's folder.
std::vector<InputCheck> verify_inputs(const ArtefactInfo& info, const std::string& base = "");

// What `inspect --verify` prints: a line per input ("ok", "changed" with both hashes, "missing";
// with `quiet` only those that do not match), and, when any does not, the one-line failure
// "<n> input(s) do(es) not match the recorded SHA-256: '<path>' changed, ...".
struct VerifyReport {
  std::string text, failure;
  int n_bad = 0;
};
VerifyReport verify_report(const ArtefactInfo& info, const std::string& base, bool quiet);

}  // namespace mumodel::inspect
