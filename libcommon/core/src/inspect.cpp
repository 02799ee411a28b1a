// SPDX-License-Identifier: GPL-3.0-or-later
// Root-attribute reading of any artefact kind (the C API, since the kind and its version are
// not known in advance) and the SHA-256 check of recorded inputs.
#include "mumodel/inspect.hpp"

#include <H5Cpp.h>

#include <filesystem>
#include <sstream>

#include "h5_string.hpp"
#include "mumodel/artefact.hpp"
#include "mumodel/errors.hpp"

namespace mumodel::inspect {

namespace fs = std::filesystem;

namespace {
using h5string::Id;

bool has_attr(hid_t file, const char* key) { return H5Aexists_by_name(file, "/", key, H5P_DEFAULT) > 0; }

std::string read_string(hid_t file, const std::string& path, const char* key) {
  if (!has_attr(file, key)) throw InputError(path + ": no '" + key + "' attribute (not a mumodel artefact?)");
  Id a{H5Aopen_by_name(file, "/", key, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (a.id < 0) throw InputError(path + ": attribute '" + key + "' cannot be read");
  try {
    const auto v = h5string::read_attribute(a.id);
    if (v.size() != 1) throw InputError(path + ": attribute '" + key + "' is not a string");
    return v[0];
  } catch (const h5string::Problem& p) {
    throw InputError(path + ": attribute '" + key + "' " + p.what());
  }
}

long long read_int(hid_t file, const std::string& path, const char* key) {
  if (!has_attr(file, key)) throw InputError(path + ": no '" + key + "' attribute (not a mumodel artefact?)");
  Id a{H5Aopen_by_name(file, "/", key, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  Id t{H5Aget_type(a.id), H5Tclose};
  Id space{H5Aget_space(a.id), H5Sclose};
  long long v = 0;
  if (a.id < 0 || H5Tget_class(t.id) != H5T_INTEGER || H5Sget_simple_extent_npoints(space.id) != 1 ||
      H5Aread(a.id, H5T_NATIVE_LLONG, &v) < 0)
    throw InputError(path + ": attribute '" + key + "' is not an integer");
  return v;
}

json read_json(hid_t file, const std::string& path, const char* key) {
  try {
    return json::parse(read_string(file, path, key));
  } catch (const json::exception&) {
    throw InputError(path + ": attribute '" + key + "' is not valid JSON");
  }
}
}  // namespace

ArtefactInfo read_info(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a folder, expected an HDF5 artefact");
  H5::Exception::dontPrint();
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw InputError(path + ": not an HDF5 file (expected a mumodel artefact)");
  Id f{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (f.id < 0) throw InputError(path + ": cannot open HDF5 file (truncated or corrupted?)");
  ArtefactInfo info;
  info.path = path;
  info.format = read_string(f.id, path, "format");
  info.format_version = read_int(f.id, path, "format_version");
  info.producer = read_string(f.id, path, "producer");
  info.command = has_attr(f.id, "command") ? read_string(f.id, path, "command") : "";
  info.parameters = read_json(f.id, path, "parameters");
  info.inputs = read_json(f.id, path, "inputs");
  if (!info.inputs.is_array()) throw InputError(path + ": attribute 'inputs' is not a JSON list");
  for (const auto& in : info.inputs)
    if (!in.is_object() || !in.contains("path") || !in["path"].is_string() || !in.contains("sha256") ||
        !in["sha256"].is_string())
      throw InputError(path + ": attribute 'inputs': every entry needs string 'path' and 'sha256'");
  return info;
}

std::string describe(const ArtefactInfo& info) {
  std::ostringstream s;
  s << "file:       " << info.path << "\n"
    << "format:     " << info.format << " (version " << info.format_version << ")\n"
    << "producer:   " << info.producer << "\n"
    << "command:    " << info.command << "\n"
    << "inputs:     " << (info.inputs.empty() ? "(none)" : "") << "\n";
  for (const auto& in : info.inputs)
    s << "  " << in["path"].get<std::string>() << "  sha256 " << in["sha256"].get<std::string>() << "\n";
  s << "parameters:\n" << info.parameters.dump(2) << "\n";
  if (info.parameters.contains("material_of_set")) {
    s << "materials:\n";
    for (const auto& [set, law] : info.parameters.at("material_of_set").items())
      s << "  " << set << ": " << law.get<std::string>() << "\n";
  }
  return s.str();
}

std::vector<InputCheck> verify_inputs(const ArtefactInfo& info, const std::string& base) {
  std::vector<InputCheck> out;
  const fs::path dir =
      fs::path(info.path).has_parent_path() ? fs::path(info.path).parent_path() : fs::path(".");
  for (const auto& in : info.inputs) {
    InputCheck c;
    c.recorded = in["path"].get<std::string>();
    c.expected = in["sha256"].get<std::string>();
    const fs::path rec(c.recorded);
    std::vector<fs::path> candidates;
    if (rec.is_absolute()) {
      candidates = {rec};
    } else if (!base.empty()) {
      candidates = {fs::path(base) / rec};
    } else {
      candidates = {rec, dir / rec, dir / rec.filename()};
    }
    std::error_code ec;
    for (const auto& p : candidates)
      if (fs::is_regular_file(p, ec)) {
        c.resolved = p.string();
        break;
      }
    if (!c.resolved.empty()) {
      c.found = sha256_file(c.resolved);
      c.state = c.found == c.expected ? InputState::ok : InputState::changed;
    }
    out.push_back(c);
  }
  return out;
}

VerifyReport verify_report(const ArtefactInfo& info, const std::string& base, bool quiet) {
  VerifyReport r;
  std::ostringstream text;
  std::string bad;
  for (const InputCheck& c : verify_inputs(info, base)) {
    const char* word = c.state == InputState::ok        ? "ok"
                       : c.state == InputState::changed ? "changed"
                                                        : "missing";
    if (!quiet || c.state != InputState::ok)
      text << word << "  " << c.recorded
           << (c.resolved.empty() || c.resolved == c.recorded ? "" : " (" + c.resolved + ")")
           << (c.state == InputState::changed ? "  recorded " + c.expected + ", now " + c.found : "") << "\n";
    if (c.state != InputState::ok)
      bad += (r.n_bad++ ? ", " : "") + std::string("'") + c.recorded + "' " + word;
  }
  r.text = text.str();
  if (r.n_bad)
    r.failure = std::to_string(r.n_bad) + " input" + (r.n_bad > 1 ? "s do" : " does") +
                " not match the recorded SHA-256: " + bad;
  return r;
}

}  // namespace mumodel::inspect
