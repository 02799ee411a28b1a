// SPDX-License-Identifier: GPL-3.0-or-later
// Collective artefact writes over parallel HDF5 (MPI build only; docs/parallel.md "Output"):
// each process writes its rows with collective MPI-IO, failures are agreed by every process.
#include "collective_artefact.hpp"

#ifdef H5_HAVE_PARALLEL
#include <filesystem>
#include <stdexcept>

#include "mumodel/errors.hpp"

namespace mumodel {

namespace {
// The deepest entry of HDF5's error stack (what failed, e.g. the MPI-IO write), or a default.
std::string h5_error_text() {
  std::string text;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
        if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
        return 0;
      },
      &text);
  return text.empty() ? "HDF5 error" : text;
}

std::string what_of(std::exception_ptr p) {
  try {
    std::rethrow_exception(p);
  } catch (const H5::Exception& e) {
    return e.getDetailMsg();
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown error";
  }
}
}  // namespace

ArtefactWriter::Shared::Shared(const std::string& p) : path(p) {
  int up = 0;
  MPI_Initialized(&up);
  if (!up) throw std::logic_error(p + ": a collective artefact needs MPI to be initialised");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::string message;
  bool ok = true;
  if (rank == 0) try {
      file = std::make_unique<AtomicFile>(p);
      temporary = std::filesystem::absolute(file->temporary()).string();
    } catch (...) {
      ok = false, message = what_of(std::current_exception());
    }
  if (!agree(ok, message)) throw RuntimeError(message);
  unsigned long n = temporary.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG, 0, MPI_COMM_WORLD);
  temporary.resize(n);
  MPI_Bcast(temporary.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
}

ArtefactWriter::Shared::~Shared() = default;  // rank 0's uncommitted AtomicFile removes the temporary

bool ArtefactWriter::Shared::agree(bool ok, std::string& message) {
  int first = ok ? size : rank;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == size) return true;
  unsigned long n = message.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG, first, MPI_COMM_WORLD);
  message.resize(n);
  MPI_Bcast(message.data(), static_cast<int>(n), MPI_CHAR, first, MPI_COMM_WORLD);
  if (size > 1) message += " (rank " + std::to_string(first) + ")";
  failed = true;
  return false;
}

void ArtefactWriter::Shared::step(const std::function<void()>& prepare, const std::function<void()>& act) {
  std::string message;
  bool ok = true;
  if (prepare) try {
      prepare();
    } catch (...) {
      ok = false, message = what_of(std::current_exception());
    }
  if (!agree(ok, message)) throw RuntimeError(message);
  try {
    act();
  } catch (...) {
    ok = false, message = what_of(std::current_exception());
  }
  if (!agree(ok, message)) throw RuntimeError(message);
}

H5::FileAccPropList ArtefactWriter::Shared::access() const {
  H5::FileAccPropList p;
  H5Pset_fapl_mpio(p.getId(), MPI_COMM_WORLD, MPI_INFO_NULL);
  // The metadata is flushed by all processes in one collective write, not rank by rank.
  H5Pset_coll_metadata_write(p.getId(), true);
  return p;
}

void ArtefactWriter::Shared::check_part(const std::string& name, const std::vector<hsize_t>& dims,
                                        const Part& part) {
  if (!part.rows) return;
  if (part.axis < 0 || static_cast<size_t>(part.axis) >= dims.size())
    throw std::logic_error(name + ": part along axis " + std::to_string(part.axis) + " of a " +
                           std::to_string(dims.size()) + "-dimensional dataset");
  std::uint64_t end = 0;
  for (const auto& [first, count] : part.rows->runs)
    if (first < end || first + count > dims[part.axis])
      throw std::logic_error(name + ": rows not sorted or beyond the dataset's extent");
    else
      end = first + count;
}

std::string ArtefactWriter::Shared::write(const H5::DataSet& ds, const H5::PredType& mem_type, const void* data,
                                          const std::vector<hsize_t>& dims, const Part& part, Written& w) const {
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t dxpl = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE);
  if (!part.rows) {
    rank == 0 ? H5Sselect_all(space) : H5Sselect_none(space);
  } else {
    H5Sselect_none(space);
    std::vector<hsize_t> start(dims.size(), 0), count(dims);
    bool first = true;
    for (const auto& [f, n] : part.rows->runs) {
      if (n == 0) continue;
      start[part.axis] = f, count[part.axis] = n;
      H5Sselect_hyperslab(space, first ? H5S_SELECT_SET : H5S_SELECT_OR, start.data(), nullptr, count.data(), nullptr);
      first = false;
    }
  }
  w.elements = static_cast<std::uint64_t>(H5Sget_select_npoints(space));
  // The same selection in memory (the whole array) and in the file: rows land where they belong.
  // A compact part holds its rows only, in order: HDF5 fills the file's selection in row-major
  // order, which is the order of sorted runs along one axis.
  hid_t mem = space;
  if (part.rows && part.compact) {
    std::vector<hsize_t> held(dims);
    held[part.axis] = part.rows->size();
    mem = H5Screate_simple(static_cast<int>(held.size()), held.data(), nullptr);
  }
  const herr_t rc = H5Dwrite(ds.getId(), mem_type.getId(), mem, space, dxpl, data);
  if (mem != space) H5Sclose(mem);
  std::string error = rc < 0 ? h5_error_text() : "";
  H5D_mpio_actual_io_mode_t mode = H5D_MPIO_NO_COLLECTIVE;
  H5Pget_mpio_actual_io_mode(dxpl, &mode);
  w.collective = rc >= 0 && mode == H5D_MPIO_CONTIGUOUS_COLLECTIVE;
  H5Pclose(dxpl);
  H5Sclose(space);
  return error;
}

}  // namespace mumodel
#endif
