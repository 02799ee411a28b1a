// SPDX-License-Identifier: GPL-3.0-or-later
// The MPI side of a collective ArtefactWriter (artefact.hpp): the temporary rank 0 reserves and
// renames, agreement of every process on each step's success, collective MPI-IO of each part.
#pragma once
#include <H5Cpp.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mumodel/artefact.hpp"
#include "mumodel/atomic_file.hpp"

namespace mumodel {

#ifdef H5_HAVE_PARALLEL
struct ArtefactWriter::Shared {
  // Rank 0 reserves the temporary next to `path` (an AtomicFile); every rank learns its name.
  // RuntimeError on every rank when rank 0 cannot.
  explicit Shared(const std::string& path);
  ~Shared();
  Shared(const Shared&) = delete;
  Shared& operator=(const Shared&) = delete;

  // One step of the writer on every process: `prepare` (local work, may be empty), agreement
  // that every process got there, `act` (the collective HDF5 calls), agreement that they
  // succeeded. A failure anywhere throws the same RuntimeError on every process.
  void step(const std::function<void()>& prepare, const std::function<void()>& act);
  // False on every process when `ok` is false on any; `message` is then the first failing
  // process's, with its rank. Pairs with the same call on every other process.
  bool agree(bool ok, std::string& message);

  H5::FileAccPropList access() const;  // MPI-IO on MPI_COMM_WORLD, collective metadata writes
  // Writes this process's part of `ds` (the whole data in `data`) with collective MPI-IO.
  // Returns the HDF5 error text, empty on success; `w` says what was written.
  std::string write(const H5::DataSet& ds, const H5::PredType& mem_type, const void* data,
                    const std::vector<hsize_t>& dims, const Part& part, Written& w) const;
  // The runs of `part` lie inside dims (std::logic_error otherwise: a caller's mistake).
  static void check_part(const std::string& name, const std::vector<hsize_t>& dims, const Part& part);

  std::string path;
  int rank = 0, size = 1;
  std::string temporary;               // absolute; the same name on every process
  std::unique_ptr<AtomicFile> file;    // rank 0: the reserved temporary, renamed by commit()
  bool failed = false;                 // every process knows that one failed
};
#else
struct ArtefactWriter::Shared {};
#endif

}  // namespace mumodel
