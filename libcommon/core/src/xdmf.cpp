// SPDX-License-Identifier: GPL-3.0-or-later
// XDMF3 files over HDF5 artefacts (xdmf.hpp): every heavy DataItem is a reference
// `file.h5:/dataset`, a time step's slice a hyperslab of it (start, stride, count).
#include "mumodel/xdmf.hpp"

#include <filesystem>
#include <sstream>

#include "mumodel/artefact.hpp"
#include "mumodel/errors.hpp"

namespace mumodel {

namespace {
std::string dims(const std::vector<std::uint64_t>& shape) {
  std::string s;
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? " " : "") + std::to_string(shape[i]);
  return s;
}

const char* topology_name(CellType t) {
  switch (t) {
    case CellType::hex8:
      return "Hexahedron";
    case CellType::tet4:
      return "Tetrahedron";
    case CellType::quad4:
      return "Quadrilateral";
    case CellType::tri3:
      return "Triangle";
  }
  return "Mixed";
}

void heavy(std::ostream& o, const std::string& indent, const std::string& file, const std::string& dataset,
           const std::vector<std::uint64_t>& shape, bool integer) {
  o << indent << "<DataItem Dimensions=\"" << dims(shape) << "\" NumberType=\"" << (integer ? "Int" : "Float")
    << "\" Precision=\"8\" Format=\"HDF\">" << file << ":" << dataset << "</DataItem>\n";
}

// A hyperslab of a dataset in XDMF3's form of an HDF5 item,
// `file:/dataset|start:stride:count:dataspace` (XDMF2's ItemType="HyperSlab" is not read by the
// XDMF3 readers): the slice `step` of the first axis (step_axis) and/or one column of the last.
void slice(std::ostream& o, const std::string& indent, const std::string& file, const XdmfField& f,
           std::uint64_t step) {
  std::vector<std::uint64_t> start(f.shape.size(), 0), stride(f.shape.size(), 1), count(f.shape);
  if (f.step_axis) start[0] = step, count[0] = 1;
  if (f.column >= 0) start.back() = static_cast<std::uint64_t>(f.column), count.back() = 1;
  o << indent << "<DataItem Dimensions=\"" << dims(count)
    << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << file << ":" << f.dataset << "|"
    << dims(start) << ":" << dims(stride) << ":" << dims(count) << ":" << dims(f.shape) << "</DataItem>\n";
}

void uniform(std::ostream& o, const XdmfGrid& g, const std::string& indent, const std::string& name,
             const double* time, std::uint64_t step) {
  o << indent << "<Grid Name=\"" << name << "\" GridType=\"Uniform\">\n";
  const std::string in = indent + "  ";
  if (time) {
    std::ostringstream t;
    t.precision(17);
    t << *time;
    o << in << "<Time Value=\"" << t.str() << "\"/>\n";
  }
  o << in << "<Topology TopologyType=\"" << topology_name(g.cell_type) << "\" NumberOfElements=\""
    << g.n_cells << "\">\n";
  heavy(o, in + "  ", g.h5_file, g.cells,
        {g.n_cells, static_cast<std::uint64_t>(nodes_per_cell(g.cell_type))}, true);
  o << in << "</Topology>\n" << in << "<Geometry GeometryType=\"XYZ\">\n";
  heavy(o, in + "  ", g.h5_file, g.nodes, {g.n_nodes, 3}, false);
  o << in << "</Geometry>\n";
  for (const auto& f : g.fields) {
    const size_t lead = f.step_axis ? 1 : 0;
    const bool vector = f.column < 0 && f.shape.size() == lead + 2 && f.shape.back() == 3;
    o << in << "<Attribute Name=\"" << f.name << "\" AttributeType=\"" << (vector ? "Vector" : "Scalar")
      << "\" Center=\"" << (f.on_cells ? "Cell" : "Node") << "\">\n";
    if (f.step_axis || f.column >= 0)
      slice(o, in + "  ", g.h5_file, f, step);
    else
      heavy(o, in + "  ", g.h5_file, f.dataset, f.shape, false);
    o << in << "</Attribute>\n";
  }
  o << indent << "</Grid>\n";
}
}  // namespace

std::string xdmf_text(const XdmfGrid& g) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
  if (g.times.empty()) {
    uniform(o, g, "    ", "mesh", nullptr, 0);
  } else {
    o << "    <Grid Name=\"steps\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (size_t k = 0; k < g.times.size(); ++k)
      uniform(o, g, "      ", "step " + std::to_string(k), &g.times[k], k);
    o << "    </Grid>\n";
  }
  o << "  </Domain>\n</Xdmf>\n";
  return o.str();
}

void write_xdmf(const std::string& path, const XdmfGrid& grid) {
  TextWriter w(path);
  w.out() << xdmf_text(grid);
  w.commit();
}

XdmfGrid xdmf_grid_of(const std::string& h5_path) {
  const std::string format = artefact_format(h5_path);
  XdmfGrid g;
  g.h5_file = std::filesystem::path(h5_path).filename().string();
  if (format == "mumodel.mesh") {
    const ArtefactReader r(h5_path, format, 1);
    g.cell_type = cell_type_from_string(r.attr_string("cells", "cell_type"));
    g.n_nodes = r.shape("nodes").at(0), g.n_cells = r.shape("cells").at(0);
    const bool on_cells = r.attr_string("fields/fibre_direction", "location") == "cell";
    g.fields = {
        {"fibre_direction", "/fields/fibre_direction", r.shape("fields/fibre_direction"), on_cells, false},
        {"gamma", "/fields/gamma", r.shape("fields/gamma"), true, false}};
    return g;
  }
  if (format == "mumodel.result") {
    const ArtefactReader r(h5_path, format, 1);
    g.cell_type = cell_type_from_string(r.attr_string("/", "cell_type"));
    g.nodes = "/mesh/nodes", g.cells = "/mesh/cells";
    g.n_nodes = r.shape("mesh/nodes").at(0), g.n_cells = r.shape("mesh/cells").at(0);
    g.times = r.doubles("snapshots/time", {-1});
    g.fields = {{"displacement", "/snapshots/displacement", r.shape("snapshots/displacement"), false, true}};
    for (const char* f : {"alpha_m", "J", "fibre_stretch"})
      g.fields.push_back(
          {f, std::string("/snapshots/") + f, r.shape(std::string("snapshots/") + f), true, true});
    if (r.has("fields/unit_fraction")) {
      const auto shape = r.shape("fields/unit_fraction");
      if (shape.size() != 2 || shape[0] != g.n_cells)
        r.fail("fields/unit_fraction", "expected shape (n_cells, n_units)");
      const size_t width = std::to_string(shape[1] > 0 ? shape[1] - 1 : 0).size();
      for (std::uint64_t i = 0; i < shape[1]; ++i) {
        const std::string n = std::to_string(i);
        g.fields.push_back({"kappa_" + std::string(width - n.size(), '0') + n, "/fields/unit_fraction", shape,
                            true, false, static_cast<std::int64_t>(i)});
      }
    }
    return g;
  }
  if (format == "mumodel.fe-failure") {
    // fe-solve's failure report: two states (the last converged one, the failing iterate).
    const ArtefactReader r(h5_path, format, 1);
    g.cell_type = cell_type_from_string(r.attr_string("/", "cell_type"));
    g.nodes = "/mesh/nodes", g.cells = "/mesh/cells";
    g.n_nodes = r.shape("mesh/nodes").at(0), g.n_cells = r.shape("mesh/cells").at(0);
    g.times = r.doubles("states/time", {2});
    g.fields = {{"displacement", "/states/displacement", r.shape("states/displacement"), false, true},
                {"residual", "/states/residual", r.shape("states/residual"), false, true},
                {"newton_update", "/states/update", r.shape("states/update"), false, true},
                {"quality", "/cells/quality", r.shape("cells/quality"), true, false},
                {"cell_set", "/cells/set", r.shape("cells/set"), true, false}};
    for (const char* f : {"J_min", "quality_deformed", "alpha_m", "fibre_stretch"})
      g.fields.push_back({f, std::string("/states/") + f, r.shape(std::string("states/") + f), true, true});
    return g;
  }
  throw InputError(h5_path + ": a " +
                   (format.empty() ? std::string("file without a mumodel format") : format) +
                   " has no grid for XDMF (mumodel.mesh, mumodel.result and mumodel.fe-failure have)");
}

std::string xdmf_path_for(const std::string& h5_path) {
  const std::filesystem::path p(h5_path);
  if (p.extension() == ".h5") return std::filesystem::path(p).replace_extension(".xdmf").string();
  return h5_path + ".xdmf";
}

}  // namespace mumodel
