// SPDX-License-Identifier: GPL-3.0-or-later
// inspect: prints the provenance of an artefact and, with --verify, detects an input that was
// changed or removed after the artefact was made (exit 1), refusing non-artefacts (exit 2).
#include <gtest/gtest.h>

#include <filesystem>

#include "fixtures.hpp"
#include "mumodel/mesh.hpp"
#include "run_tool.hpp"

namespace fs = std::filesystem;
using mumodel_test::run;
using mumodel_test::TempDir;
using namespace mumodel_hardening;

namespace {

const std::string kInspect = mumodel_test::bin("inspect");
// SHA-256("abc"), the FIPS 180-2 example value.
const std::string kShaAbc = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";

// An artefact made from one input file holding "abc".
struct Made {
  TempDir dir{"inspect"};
  std::string input = dir / "input.txt", artefact = dir / "mesh.h5";
  Made() {
    write_text(input, "abc");
    mumodel::Provenance p;
    p.producer = "maker 9.9";
    p.command = "maker --flag input.txt";
    p.parameters = {{"spacing", 0.5}, {"nested", {{"k", "v"}}}};
    p.add_input(input);
    mumodel::write_mesh(artefact, tiny_mesh(), p);
  }
};

TEST(Inspect, PrintsFormatProducerCommandParametersAndInputs) {
  Made m;
  auto r = run(kInspect + " " + m.artefact);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const std::string& s : std::vector<std::string>{"mumodel.mesh (version 1)", "maker 9.9", "maker --flag input.txt", "\"spacing\": 0.5",
                              "\"k\": \"v\"", m.input, kShaAbc})
    EXPECT_NE(r.out.find(s), std::string::npos) << "missing '" << s << "' in:\n" << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(Inspect, VerifyPassesWhileInputsAreUnchanged) {
  Made m;
  auto r = run(kInspect + " --verify " + m.artefact);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("ok  " + m.input), std::string::npos) << r.out;
}

TEST(Inspect, VerifyDetectsModifiedInput) {
  Made m;
  write_text(m.input, "abd");
  auto r = run(kInspect + " --verify " + m.artefact);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_EQ(r.err.rfind("inspect: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("'" + m.input + "' changed"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("recorded " + kShaAbc), std::string::npos) << r.out;
  // Restoring the content restores the match: the check is on content, not on time stamps.
  write_text(m.input, "abc");
  EXPECT_EQ(run(kInspect + " --verify " + m.artefact).code, 0);
}

TEST(Inspect, VerifyDetectsMissingInput) {
  Made m;
  fs::remove(m.input);
  auto r = run(kInspect + " --verify " + m.artefact);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("'" + m.input + "' missing"), std::string::npos) << r.err;
}

TEST(Inspect, RefusesWhatIsNotAnArtefact) {
  TempDir dir("inspect-bad");
  write_text(dir / "text.h5", "not hdf5\n");
  write_valid(dir.path.string());
  write_bytes(dir / "cut.h5", read_bytes(dir / "mesh.h5").substr(0, 3000));
  for (const std::string f : {"text.h5", "cut.h5", "absent.h5"}) {
    auto r = run(kInspect + " --verify " + (dir / f));
    EXPECT_EQ(r.code, 2) << f << ": " << r.err;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    EXPECT_NE(r.err.find(dir / f), std::string::npos) << r.err;
  }
}

// Relative input paths are recorded as the producing tool saw them; inspect run from another
// folder finds them next to the artefact.
TEST(Inspect, VerifyResolvesRelativeInputsNextToTheArtefact) {
  MUMODEL_NEEDS(mumodel_test::exists(mumodel_test::bin("fibre-track")), "fibre-track is not built");
  TempDir dir("inspect-rel");
  auto made = run("cd " + dir.path.string() + " && " + mumodel_test::bin("mesh") + " box --quiet --cells 4 2 2 -o mesh.h5 && " +
                  mumodel_test::bin("fibre-track") + " mesh.h5 --quiet -o scaffolds.h5");
  ASSERT_EQ(made.code, 0) << made.err;
  auto r = run(kInspect + " --verify " + (dir / "scaffolds.h5"));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("ok  mesh.h5 (" + (dir / "mesh.h5") + ")"), std::string::npos) << r.out;
  auto rebuilt = run(mumodel_test::bin("mesh") + " box --quiet --cells 4 2 3 -o " + (dir / "mesh.h5"));
  ASSERT_EQ(rebuilt.code, 0) << rebuilt.err;
  EXPECT_EQ(run(kInspect + " --verify " + (dir / "scaffolds.h5")).code, 1);
}

}  // namespace
