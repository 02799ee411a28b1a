// SPDX-License-Identifier: GPL-3.0-or-later
// inspect's text without a process: the verify report of an unchanged, a changed and a missing
// input (SHA-256 of "abc" from FIPS 180-2's example, of "abd" from Python's hashlib), its quiet form and
// failure line, and the materials listing of a result with a law per cell set.
#include <gtest/gtest.h>

#include <fstream>

#include "mumodel/inspect.hpp"
#include "run_tool.hpp"

using namespace mumodel;

namespace {
const char* const kAbc = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";
const char* const kAbd =
    "a52d159f262b2c6ddb724a61840befc36eb30c88877a4030b65cbe86298449c9";  // Python hashlib
}  // namespace

TEST(InspectReport, VerifyNamesChangedAndMissingInputs) {
  mumodel_test::TempDir d("inspect-report");
  const std::string same = (d.path / "same.txt").string(), changed = (d.path / "changed.txt").string();
  std::ofstream(same) << "abc";
  std::ofstream(changed) << "abd";
  inspect::ArtefactInfo info;
  info.path = (d.path / "artefact.h5").string();
  info.inputs = json::array({{{"path", same}, {"sha256", kAbc}},
                             {{"path", changed}, {"sha256", kAbc}},
                             {{"path", (d.path / "gone.txt").string()}, {"sha256", kAbc}}});
  const inspect::VerifyReport r = inspect::verify_report(info, "", false);
  EXPECT_EQ(r.n_bad, 2);
  EXPECT_EQ(r.text, "ok  " + same + "\nchanged  " + changed + "  recorded " + kAbc + ", now " + kAbd +
                        "\nmissing  " + (d.path / "gone.txt").string() + "\n");
  EXPECT_EQ(r.failure, "2 inputs do not match the recorded SHA-256: '" + changed + "' changed, '" +
                           (d.path / "gone.txt").string() + "' missing");
  // Quiet: only what does not match.
  EXPECT_EQ(inspect::verify_report(info, "", true).text.rfind("changed  ", 0), 0u);
  info.inputs = json::array({info.inputs[0]});
  const inspect::VerifyReport ok = inspect::verify_report(info, "", true);
  EXPECT_EQ(ok.n_bad, 0);
  EXPECT_EQ(ok.text, "");
  EXPECT_EQ(ok.failure, "");
}

TEST(InspectReport, DescribeListsTheLawOfEachCellSet) {
  inspect::ArtefactInfo info;
  info.path = "result.h5";
  info.parameters = {{"material_of_set", {{"bone", "bone"}, {"muscle", "muscle"}}}};
  const std::string text = inspect::describe(info);
  EXPECT_NE(text.find("\nmaterials:\n  bone: bone\n  muscle: muscle\n"), std::string::npos) << text;
  info.parameters = json::object();
  EXPECT_EQ(inspect::describe(info).find("materials:"), std::string::npos);
}
