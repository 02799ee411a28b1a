// SPDX-License-Identifier: GPL-3.0-or-later
// Writer and reader of mumodel.result and fe-solve's mumodel.checkpoint, sharing one history layout
// (docs/artefacts.md), plus the ParaView and CSV views.
#include "mumodel/mechanics/result.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <memory>

#include "mumodel/atomic_file.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/mechanics/partition.hpp"
#include "mumodel/mechanics/unit_fractions.hpp"

namespace mumodel::mechanics {

using u64 = std::uint64_t;

static std::vector<double> flatten(const std::vector<std::vector<double>>& v) {
  std::vector<double> out;
  for (const auto& r : v) out.insert(out.end(), r.begin(), r.end());
  return out;
}

// The rows a rank writes of a collective artefact: its nodes and the cells of its patches, of
// the whole mesh it holds (`compact` false) or of the snapshots and states, of which it holds
// its rows alone. Without ownership the parts stay empty and one process writes everything.
struct Shares {
  Rows nodes, cells;
  bool on = false;
  explicit Shares(const Ownership* own) : on(own != nullptr) {
    if (own) nodes = Rows::of(own->nodes), cells = Rows::of(own->cells);
  }
  Part node(int axis, bool compact) const { return on ? Part{&nodes, axis, compact} : Part{}; }
  Part cell(int axis, bool compact) const { return on ? Part{&cells, axis, compact} : Part{}; }
};

static std::unique_ptr<ArtefactWriter> writer(const std::string& path, const char* format, int version,
                                              const Provenance& prov, const Ownership* own) {
  if (own) return std::make_unique<ArtefactWriter>(path, format, version, prov, ArtefactWriter::Collective{});
  return std::make_unique<ArtefactWriter>(path, format, version, prov);
}

static void write_history(ArtefactWriter& w, const Mesh& mesh, const Boundary& bc, const History& h,
                          const Shares& share) {
  const u64 ns = h.n_steps(), nk = h.snap_step.size();
  const u64 nn = static_cast<u64>(mesh.n_nodes()), nc = static_cast<u64>(mesh.n_cells());
  w.attribute("/", "cell_type", to_string(mesh.cell_type));
  w.write("mesh/nodes", mesh.nodes.data(), {nn, 3}, "m", share.node(0, false));
  w.write("mesh/cells", mesh.cells.data(), {nc, static_cast<u64>(mesh.cells.cols())}, "1",
          share.cell(0, false));
  w.write("time", h.time, {ns}, "s");
  w.write("mean_activation", h.mean_activation, {ns}, "1");
  w.write("newton/iterations", h.iterations, {ns}, "1");
  w.write("newton/cutbacks", h.cutbacks, {ns}, "1");
  w.write("newton/residual", h.residual, {ns}, "N");
  w.write("newton/residual_offsets", h.residual_offsets, {ns + 1}, "1");
  w.write("newton/residual_log", h.residual_log, {static_cast<u64>(h.residual_log.size())}, "N");
  for (const auto& rs : bc.reactions) {
    w.write("reactions/" + rs.set + "/force", h.force.at(rs.set), {ns, 3}, "N");
    w.write("reactions/" + rs.set + "/moment", h.moment.at(rs.set), {ns, 3}, "N m");
    w.write("reactions/" + rs.set + "/point", std::vector<double>{rs.point[0], rs.point[1], rs.point[2]}, {3},
            "m");
  }
  w.write("snapshots/step", h.snap_step, {nk}, "1");
  w.write("snapshots/time", h.snap_time, {nk}, "s");
  w.write("snapshots/displacement", flatten(h.snap_u), {nk, nn, 3}, "m", share.node(1, true));
  w.write("snapshots/alpha_m", flatten(h.snap_alpha), {nk, nc}, "1", share.cell(1, true));
  w.write("snapshots/J", flatten(h.snap_J), {nk, nc}, "1", share.cell(1, true));
  w.write("snapshots/fibre_stretch", flatten(h.snap_stretch), {nk, nc}, "1", share.cell(1, true));
}

static std::vector<std::vector<double>> rows(const std::vector<double>& flat, size_t n, size_t width) {
  std::vector<std::vector<double>> out(n);
  for (size_t i = 0; i < n; ++i) out[i].assign(flat.begin() + i * width, flat.begin() + (i + 1) * width);
  return out;
}

// The rows `rows` (each once, any order) of a dataset's axis lead.size(), `group` consecutive
// entries of it per row, at the leading indices `lead`: in the order of `rows`, read 2^16 rows
// at a time so that the whole dataset is never held.
static std::vector<double> rows_of(const ArtefactReader& r, const std::string& name,
                                   const std::vector<long long>& expected, const std::vector<u64>& lead,
                                   u64 group, const std::vector<std::int64_t>& rows) {
  std::vector<u64> start(lead), extent(lead.size(), 1);
  start.push_back(0), extent.push_back(0);
  r.doubles_box(name, expected, start, extent);  // the shape, whatever rows this process wants
  const auto shape = r.shape(name);
  const size_t axis = lead.size();
  u64 width = group;
  for (size_t a = axis + 1; a < shape.size(); ++a) width *= shape[a];
  const u64 n_rows = shape[axis] / group;
  std::vector<std::pair<std::int64_t, size_t>> want;
  for (size_t i = 0; i < rows.size(); ++i) want.emplace_back(rows[i], i);
  std::sort(want.begin(), want.end());
  std::vector<double> out(rows.size() * width);
  constexpr u64 kBlock = u64{1} << 16;
  for (size_t i = 0; i < want.size();) {
    const u64 b = static_cast<u64>(want[i].first) / kBlock * kBlock, nb = std::min(kBlock, n_rows - b);
    start.back() = b * group, extent.back() = nb * group;
    const auto v = r.doubles_box(name, expected, start, extent);
    for (; i < want.size() && static_cast<u64>(want[i].first) < b + nb; ++i)
      std::copy(v.begin() + static_cast<std::ptrdiff_t>((static_cast<u64>(want[i].first) - b) * width),
                v.begin() + static_cast<std::ptrdiff_t>((static_cast<u64>(want[i].first) - b + 1) * width),
                out.begin() + static_cast<std::ptrdiff_t>(want[i].second * width));
  }
  return out;
}

static History read_history(const ArtefactReader& r, std::map<std::string, Vec3>* points,
                            const KeptRows* keep = nullptr) {
  History h;
  h.time = r.doubles("time", {-1});
  const long long ns = static_cast<long long>(h.time.size());
  h.mean_activation = r.doubles("mean_activation", {ns});
  for (auto v : r.integers("newton/iterations", {ns})) h.iterations.push_back(static_cast<std::int32_t>(v));
  for (auto v : r.integers("newton/cutbacks", {ns})) h.cutbacks.push_back(static_cast<std::int32_t>(v));
  h.residual = r.doubles("newton/residual", {ns});
  h.residual_offsets = r.integers("newton/residual_offsets", {ns + 1});
  h.residual_log = r.doubles("newton/residual_log", {-1});
  if (h.residual_offsets.front() != 0 ||
      h.residual_offsets.back() != static_cast<std::int64_t>(h.residual_log.size()))
    r.fail("newton/residual_offsets", "offsets do not span newton/residual_log");
  for (const std::string& s : r.members("reactions")) {
    h.reaction_sets.push_back(s);
    h.force[s] = r.doubles("reactions/" + s + "/force", {ns, 3});
    h.moment[s] = r.doubles("reactions/" + s + "/moment", {ns, 3});
    auto p = r.doubles("reactions/" + s + "/point", {3});
    if (points) (*points)[s] = Vec3(p[0], p[1], p[2]);
  }
  h.snap_step = r.integers("snapshots/step", {-1});
  const long long nk = static_cast<long long>(h.snap_step.size());
  h.snap_time = r.doubles("snapshots/time", {nk});
  auto sh = r.shape("snapshots/displacement");
  if (sh.size() != 3 || static_cast<long long>(sh[0]) != nk || sh[2] != 3)
    r.fail("snapshots/displacement", "expected shape (n_snapshots, n_nodes, 3)");
  const size_t nn = sh[1];
  auto sc = r.shape("snapshots/alpha_m");
  if (sc.size() != 2) r.fail("snapshots/alpha_m", "expected shape (n_snapshots, n_cells)");
  const long long nc = static_cast<long long>(sc[1]);
  if (keep) {
    // One process's rows of a mesh of known size, one snapshot at a time.
    const long long n_nodes = keep->n_nodes, n_cells = keep->n_cells;
    for (long long k = 0; k < nk; ++k) {
      const std::vector<u64> at{static_cast<u64>(k)};
      h.snap_u.push_back(
          rows_of(r, "snapshots/displacement", {nk, n_nodes, 3}, at, 1, keep->layout->own.nodes));
      h.snap_alpha.push_back(rows_of(r, "snapshots/alpha_m", {nk, n_cells}, at, 1, keep->layout->own.cells));
      h.snap_J.push_back(rows_of(r, "snapshots/J", {nk, n_cells}, at, 1, keep->layout->own.cells));
      h.snap_stretch.push_back(
          rows_of(r, "snapshots/fibre_stretch", {nk, n_cells}, at, 1, keep->layout->own.cells));
    }
    return h;
  }
  h.snap_u = rows(r.doubles("snapshots/displacement", {nk, static_cast<long long>(nn), 3}), nk, nn * 3);
  h.snap_alpha = rows(r.doubles("snapshots/alpha_m", {nk, nc}), nk, nc);
  h.snap_J = rows(r.doubles("snapshots/J", {nk, nc}), nk, nc);
  h.snap_stretch = rows(r.doubles("snapshots/fibre_stretch", {nk, nc}), nk, nc);
  return h;
}

std::map<std::string, ArtefactWriter::Written> write_result(const std::string& path, const Mesh& mesh,
                                                            const Boundary& bc, const History& h,
                                                            const Provenance& prov, const Ownership* own,
                                                            const UnitFractions* fractions) {
  const auto w = writer(path, kResultFormat, kResultVersion, prov, own);
  const Shares share(own);
  write_history(*w, mesh, bc, h, share);
  if (fractions && fractions->n_units > 0)
    w->write("fields/unit_fraction", fractions->values,
             {static_cast<u64>(mesh.n_cells()), static_cast<u64>(fractions->n_units)}, "1",
             share.cell(0, true));
  w->commit();
  return w->written();
}

Result read_result(const std::string& path) {
  ArtefactReader r(path, kResultFormat, kResultVersion);
  Result res;
  res.history = read_history(r, &res.reaction_points);
  res.cell_type = r.attr_string("/", "cell_type");
  auto nodes = r.doubles("mesh/nodes", {-1, 3});
  res.nodes = Eigen::Map<MatX3>(nodes.data(), static_cast<Eigen::Index>(nodes.size() / 3), 3);
  auto cs = r.shape("mesh/cells");
  if (cs.size() != 2) r.fail("mesh/cells", "expected a 2D dataset");
  auto cells = r.integers("mesh/cells", {-1, static_cast<long long>(cs[1])});
  res.cells =
      Eigen::Map<MatXi>(cells.data(), static_cast<Eigen::Index>(cs[0]), static_cast<Eigen::Index>(cs[1]));
  return res;
}

// The newest increment keeps its earlier name; the j-th before it is "<base>_<j + 1>".
static std::string increment_name(const std::string& base, size_t j) {
  return j == 0 ? base : base + "_" + std::to_string(j + 1);
}

void write_checkpoint(const std::string& path, const Mesh& mesh, const Boundary& bc, const History& h,
                      const Eigen::VectorXd& u, const CarriedState& carried, const std::string& fingerprint,
                      const Provenance& prov, const LocalLayout* layout) {
  const Ownership* own = layout ? &layout->own : nullptr;
  const auto wp = writer(path, kCheckpointFormat, kCheckpointVersion, prov, own);
  stamp_checkpoint(*wp, fingerprint, kFeCheckpointState);
  ArtefactWriter& w = *wp;
  const Shares share(own);
  write_history(w, mesh, bc, h, share);
  // Node-major vectors (3 per node) and point values (the same number per cell), this process's
  // rows of each.
  const Rows dofs = share.nodes.scaled(3);
  const Part by_dof = share.on ? Part{&dofs, 0, true} : Part{};
  const u64 n_dof = 3 * static_cast<u64>(mesh.n_nodes());
  w.write("state/u", u.data(), {n_dof}, "m", by_dof);
  const PreconditionerState& prec = carried.preconditioner;
  for (size_t j = 0; j < carried.past.size(); ++j) {
    const Eigen::VectorXd& du = carried.past.increments[j];
    w.write(increment_name("state/increment", j), du.data(), {n_dof}, "m", by_dof);
    w.attribute("/", increment_name("increment_span", j), carried.past.spans[j]);
  }
  w.attribute("/", "predictor_order", static_cast<std::int64_t>(carried.order));
  w.attribute("/", "substep_depth", static_cast<std::int64_t>(carried.depth));
  if (prec.valid) {
    w.write("state/preconditioner_u", prec.u.data(), {n_dof}, "m", by_dof);
    // The activation covers the layout's cells, ghosts too: the owned ones' points are written.
    const size_t n_cells = layout ? layout->cells.size() : static_cast<size_t>(mesh.n_cells());
    const u64 nq = n_cells > 0 ? prec.alpha.size() / n_cells : 0;
    std::vector<double> alpha;
    if (layout)
      for (std::int64_t i : layout->owned_at)
        alpha.insert(alpha.end(), prec.alpha.begin() + i * nq, prec.alpha.begin() + (i + 1) * nq);
    const Rows points = share.cells.scaled(nq);
    if (layout)
      w.write("state/preconditioner_alpha", alpha, {nq * static_cast<u64>(mesh.n_cells())}, "1",
              Part{&points, 0, true});
    else
      w.write("state/preconditioner_alpha", prec.alpha, {static_cast<u64>(prec.alpha.size())}, "1");
  }
  w.attribute("/", "preconditioner_stale", static_cast<std::int64_t>(prec.stale));
  w.attribute("/", "solver_mode", static_cast<std::int64_t>(prec.solver_mode));
  w.attribute("/", "steps_done", static_cast<std::int64_t>(h.n_steps()));
  w.commit();
}

bool read_checkpoint(const std::string& path, const std::string& fingerprint, History& h, Eigen::VectorXd& u,
                     CarriedState& carried, const KeptRows* keep) {
  const std::unique_ptr<ArtefactReader> opened = open_checkpoint(path, fingerprint, kFeCheckpointState);
  if (!opened) return false;
  const ArtefactReader& r = *opened;
  h = read_history(r, nullptr, keep);
  // A node-major vector of 3 dofs per node: whole, or this process's nodes' rows.
  const auto dofs = [&](const std::string& name, long long n) {
    const auto v =
        keep ? rows_of(r, name, {3 * keep->n_nodes}, {}, 3, keep->layout->own.nodes) : r.doubles(name, {n});
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
  };
  u = dofs("state/u", -1);
  const long long n_dof = keep ? 3 * keep->n_nodes : static_cast<long long>(u.size());
  carried = CarriedState{};
  for (size_t j = 0; r.has(increment_name("state/increment", j)); ++j) {
    const std::string name = increment_name("state/increment", j);
    Eigen::VectorXd inc = dofs(name, n_dof);
    const double span = r.attr_double("/", increment_name("increment_span", j));
    if (!(span > 0) || !std::isfinite(span) || !inc.allFinite())
      r.fail(name, "expected finite values and a positive finite " + increment_name("increment_span", j));
    carried.past.increments.push_back(std::move(inc));
    carried.past.spans.push_back(span);
  }
  const std::int64_t order = r.attr_int("/", "predictor_order");
  if (order < 1 || order > 5) r.fail("predictor_order", "expected 1 to 5, found " + std::to_string(order));
  carried.order = static_cast<int>(order);
  const std::int64_t depth = r.attr_int("/", "substep_depth");
  if (depth < 0 || depth > 30)
    r.fail("substep_depth", "expected 0 to 30 bisections, found " + std::to_string(depth));
  carried.depth = static_cast<int>(depth);
  PreconditionerState& prec = carried.preconditioner;
  if (r.has("state/preconditioner_u")) {
    prec.u = dofs("state/preconditioner_u", n_dof);
    prec.alpha = keep ? rows_of(r, "state/preconditioner_alpha", {keep->n_cells * keep->nq}, {},
                                static_cast<u64>(keep->nq), keep->layout->cells)
                      : r.doubles("state/preconditioner_alpha", {-1});
    prec.valid = true;
  }
  prec.stale = r.attr_int("/", "preconditioner_stale") != 0;
  prec.solver_mode = static_cast<int>(r.attr_int("/", "solver_mode"));
  if (r.attr_int("/", "steps_done") != static_cast<std::int64_t>(h.n_steps()))
    r.fail("time", "steps_done does not match the recorded steps");
  return true;
}

// VTK cell type codes (VTK_TETRA 10, VTK_HEXAHEDRON 12); our hex8/tet4 node orders are VTK's.
static int vtk_cell_type(CellType t) { return t == CellType::hex8 ? 12 : 10; }

// A VTK XML DataArray: ASCII text, or `binary` (base64 of a UInt64 byte count and the raw
// little-endian values, VTK's inline binary form), which ParaView reads as it is.
template <class T>
static void write_array(std::ostream& o, const char* type, const std::string& name, int ncomp,
                        const std::vector<T>& v, bool binary) {
  o << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << ncomp
    << "\" format=\"" << (binary ? "binary" : "ascii") << "\">\n";
  if (binary) {
    const std::uint64_t bytes = v.size() * sizeof(T);
    std::string raw(sizeof bytes + bytes, '\0');
    std::memcpy(raw.data(), &bytes, sizeof bytes);
    if (bytes) std::memcpy(raw.data() + sizeof bytes, v.data(), bytes);
    std::string text(4 * ((raw.size() + 2) / 3) + 1, '\0');
    const int n =
        EVP_EncodeBlock(reinterpret_cast<unsigned char*>(text.data()),
                        reinterpret_cast<const unsigned char*>(raw.data()), static_cast<int>(raw.size()));
    o.write(text.data(), n);
  } else {
    for (size_t i = 0; i < v.size(); ++i) o << +v[i] << ((i + 1) % 9 == 0 ? "\n" : " ");
  }
  o << "\n        </DataArray>\n";
}

// The steps are published as one AtomicFolder: <stem>.vtu/<content hash>/step_NNNNNN.vtu, named
// by the .pvd, so two runs writing the same output never leave a .pvd over another run's steps.
static std::string steps_folder(const std::string& pvd_path) {
  const std::filesystem::path pvd(pvd_path);
  return (pvd.parent_path() / (pvd.stem().string() + ".vtu")).string();
}

PvdWriter::PvdWriter(const std::string& pvd_path, const Mesh& mesh, bool binary)
    : mesh_(mesh),
      binary_(binary),
      steps_(std::make_unique<AtomicFolder>(pvd_path, steps_folder(pvd_path))),
      gamma_(mesh.gamma.data(), mesh.gamma.data() + mesh.gamma.size()) {}

PvdWriter::~PvdWriter() = default;

void PvdWriter::step(std::int64_t step, double time, const std::vector<double>& u,
                     const std::vector<double>& alpha, const std::vector<double>& J,
                     const std::vector<double>& stretch) {
  const Mesh& mesh = mesh_;
  char name[64];
  std::snprintf(name, sizeof name, "step_%06lld.vtu", static_cast<long long>(step));
  files_.push_back(name);
  times_.push_back(time);
  TextWriter tw(steps_->file(name));
  std::ostream& o = tw.out();
  o << std::setprecision(12);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
       "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
    << "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << mesh.n_nodes() << "\" NumberOfCells=\""
    << mesh.n_cells() << "\">\n      <Points>\n";
  const bool b = binary_;
  write_array(o, "Float64", "Points", 3,
              std::vector<double>(mesh.nodes.data(), mesh.nodes.data() + mesh.nodes.size()), b);
  o << "      </Points>\n      <Cells>\n";
  std::vector<std::int64_t> connectivity, offsets;
  for (std::int64_t c = 0; c < mesh.n_cells(); ++c) {
    for (Eigen::Index a = 0; a < mesh.cells.cols(); ++a) connectivity.push_back(mesh.cells(c, a));
    offsets.push_back((c + 1) * mesh.cells.cols());
  }
  write_array(o, "Int64", "connectivity", 1, connectivity, b);
  write_array(o, "Int64", "offsets", 1, offsets, b);
  const auto type = static_cast<std::uint8_t>(vtk_cell_type(mesh.cell_type));
  write_array(o, "UInt8", "types", 1, std::vector<std::uint8_t>(static_cast<size_t>(mesh.n_cells()), type),
              b);
  o << "      </Cells>\n      <PointData Vectors=\"displacement\">\n";
  write_array(o, "Float64", "displacement", 3, u, b);
  o << "      </PointData>\n      <CellData Scalars=\"alpha_m\">\n";
  write_array(o, "Float64", "alpha_m", 1, alpha, b);
  write_array(o, "Float64", "J", 1, J, b);
  write_array(o, "Float64", "fibre_stretch", 1, stretch, b);
  write_array(o, "Float64", "gamma", 1, gamma_, b);
  o << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  tw.commit();
}

void PvdWriter::commit() {
  steps_->commit([&](std::ostream& o, const std::string& folder) {
    o << std::setprecision(12);
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
    for (size_t k = 0; k < files_.size(); ++k)
      o << "    <DataSet timestep=\"" << times_[k] << "\" part=\"0\" file=\"" << folder << '/' << files_[k]
        << "\"/>\n";
    o << "  </Collection>\n</VTKFile>\n";
  });
}

void write_pvd(const std::string& pvd_path, const Mesh& mesh, const History& h, bool binary) {
  PvdWriter w(pvd_path, mesh, binary);
  for (size_t k = 0; k < h.snap_step.size(); ++k)
    w.step(h.snap_step[k], h.snap_time[k], h.snap_u[k], h.snap_alpha[k], h.snap_J[k], h.snap_stretch[k]);
  w.commit();
}

void write_reaction_csv(const std::string& path, const History& h) {
  TextWriter tw(path);
  std::ostream& o = tw.out();
  o << std::setprecision(12) << "time_s";
  for (const auto& s : h.reaction_sets)
    for (const char* c : {"fx_N", "fy_N", "fz_N", "mx_Nm", "my_Nm", "mz_Nm"}) o << ',' << s << '_' << c;
  o << '\n';
  for (size_t i = 0; i < h.n_steps(); ++i) {
    o << h.time[i];
    for (const auto& s : h.reaction_sets) {
      for (int k = 0; k < 3; ++k) o << ',' << h.force.at(s)[3 * i + k];
      for (int k = 0; k < 3; ++k) o << ',' << h.moment.at(s)[3 * i + k];
    }
    o << '\n';
  }
  tw.commit();
}

}  // namespace mumodel::mechanics
