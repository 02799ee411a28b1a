// SPDX-License-Identifier: GPL-3.0-or-later
// inspect: prints an artefact's provenance (format, version, producer, command, parameters,
// inputs; each cell set's law for an fe-solve result with materials per set) and, with
// --verify, checks that the recorded input SHA-256 hashes still match.
//   inspect out/kappa.h5
//   inspect --verify out/kappa.h5     (exit 0 all inputs match, 1 one changed or missing)
//   inspect --xdmf out/mesh.h5        (writes out/mesh.xdmf: ParaView opens the mesh in place)
#include <iostream>

#include "mumodel/inspect.hpp"
#include "mumodel/kernel.hpp"
#include "mumodel/xdmf.hpp"

using namespace mumodel;

namespace {

// inspect writes no artefact and has no parameters: none of the common options but its own -q.
class Inspect : public Kernel {
 public:
  unsigned common_options() const override { return 0; }
  bool writes_output() const override { return false; }
  void declare(CLI::App& app) override {
    app.add_option("file", file_, "an HDF5 artefact written by a mumodel tool")->required();
    app.add_flag("--verify", verify_,
                 "check that every recorded input still has its SHA-256 (exit 1 when not)");
    app.add_flag("--xdmf", xdmf_,
                 "write <file>.xdmf beside a mesh or result artefact: ParaView opens its datasets in place");
    app.add_option("--base", base_, "folder relative input paths are resolved against (default: see docs)");
    app.add_flag("-q,--quiet", quiet_,
                 "with --verify: print nothing when every input matches (--xdmf: nor the path)");
  }
  void run(RunContext&) override {
    const inspect::ArtefactInfo info = inspect::read_info(file_);
    if (xdmf_) {
      const std::string out = xdmf_path_for(file_);
      write_xdmf(out, xdmf_grid_of(file_));
      if (!quiet_) std::cout << "wrote " << out << "\n";
      if (!verify_) return;
    }
    if (!verify_) {
      std::cout << inspect::describe(info);
      return;
    }
    const inspect::VerifyReport r = inspect::verify_report(info, base_, quiet_);
    std::cout << r.text;
    if (r.n_bad) throw RuntimeError(file_ + ": " + r.failure);
  }

 private:
  std::string file_, base_;
  bool verify_ = false, quiet_ = false, xdmf_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  return run_kernel("inspect",
                    "Prints the provenance of a mumodel artefact; --verify checks its recorded input hashes",
                    std::make_unique<Inspect>(), argc, argv);
}
