// SPDX-License-Identifier: GPL-3.0-or-later
// `make test` replay of the fuzz corpus: every fuzz target (fuzz/, built without libFuzzer)
// runs on every file of testdata/fuzz/fuzz_<target>/ and on every crash ever found
// (testdata/fuzz/crashes/, plus fresh testdata/fuzz/artifacts/ of a local `make fuzz`).
// A target may refuse an input (InputError); any other exception is a failure here, and a
// crash kills the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "fuzz_target.hpp"

namespace fs = std::filesystem;

namespace {
std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename().string()[0] != '.' && e.path().extension() != ".md")
      out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void replay(const std::string& target, const std::vector<std::string>& inputs) {
  auto entry = mumodel_fuzz::registry().at(target);
  for (const auto& path : inputs) {
    const std::string bytes = slurp(path);
    try {
      entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (const std::exception& e) {
      ADD_FAILURE() << target << " on " << path << ": " << typeid(e).name() << " escaped: " << e.what();
    } catch (...) {
      ADD_FAILURE() << target << " on " << path << ": a non-standard exception escaped";
    }
  }
}

std::vector<std::string> target_names() {
  std::vector<std::string> n;
  for (const auto& [name, e] : mumodel_fuzz::registry()) n.push_back(name);
  return n;
}

class FuzzReplay : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzReplay, Corpus) {
  const auto inputs = files_in(fs::path(MUMODEL_TESTDATA) / "fuzz" / ("fuzz_" + GetParam()));
  // The corpus is part of the repository: a target without one would not be replayed at all.
  ASSERT_FALSE(inputs.empty()) << "no seed corpus in testdata/fuzz/fuzz_" << GetParam()
                               << " (run fuzz/make_corpus.sh)";
  replay(GetParam(), inputs);
}

TEST_P(FuzzReplay, EveryCrashEverFound) {
  auto inputs = files_in(fs::path(MUMODEL_TESTDATA) / "fuzz" / "crashes");
  const auto fresh = files_in(fs::path(MUMODEL_TESTDATA) / "fuzz" / "artifacts");
  inputs.insert(inputs.end(), fresh.begin(), fresh.end());
  if (inputs.empty()) GTEST_SKIP() << "no crash inputs recorded";
  replay(GetParam(), inputs);
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplay, ::testing::ValuesIn(target_names()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });
}  // namespace
