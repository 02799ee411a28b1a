// SPDX-License-Identifier: GPL-3.0-or-later
// Eq. 13 on a mesh of several bodies: each muscle (a union of cell sets with its own scaffolds and
// innervation) is homogenised on its own evaluation points; cells in no muscle stay passive.
#include <string>

#include "mumodel/anatomy/homogenise.hpp"
#include "mumodel/errors.hpp"

namespace mumodel::anatomy {

Kappa homogenise_parts(const Mesh& mesh, const std::vector<HomogenisePart>& parts,
                       const HomogeniseSettings& s, std::vector<HomogeniseReport>* reports) {
  require_input(!parts.empty(), "no part to homogenise");
  // Part of every cell (-1: none), refusing unknown sets and cells claimed by two parts.
  std::vector<int> part_of(static_cast<std::size_t>(mesh.n_cells()), -1);
  std::vector<std::string> set_of(part_of.size());
  for (std::size_t p = 0; p < parts.size(); ++p) {
    require_input(!parts[p].cell_sets.empty(), "part " + std::to_string(p + 1) + " names no cell set");
    require_input(parts[p].scaffolds && parts[p].innervation,
                  "part " + std::to_string(p + 1) + " has no scaffolds");
    require_input(std::int64_t(parts[p].innervation->unit.size()) == parts[p].scaffolds->size(),
                  "part " + std::to_string(p + 1) + ": the innervation is for " +
                      std::to_string(parts[p].innervation->unit.size()) + " scaffolds, not " +
                      std::to_string(parts[p].scaffolds->size()));
    require_input(parts[p].innervation->n_units == parts[0].innervation->n_units,
                  "part " + std::to_string(p + 1) + " has " + std::to_string(parts[p].innervation->n_units) +
                      " motor units, part 1 " + std::to_string(parts[0].innervation->n_units) +
                      " (the parts share one unit numbering)");
    for (const auto& name : parts[p].cell_sets) {
      const auto it = mesh.cell_sets.find(name);
      require_input(it != mesh.cell_sets.end(),
                    "part " + std::to_string(p + 1) + ": the mesh has no cell set '" + name + "'");
      for (const std::int64_t c : it->second) {
        if (part_of[c] >= 0 && part_of[c] != int(p))
          throw InputError("parts " + std::to_string(part_of[c] + 1) + " and " + std::to_string(p + 1) +
                           " overlap: cell " + std::to_string(c) + " is in cell sets '" + set_of[c] +
                           "' and '" + name + "'");
        part_of[c] = int(p);
        set_of[c] = name;
      }
    }
  }

  Kappa all = evaluation_points(mesh, s.quadrature);
  all.n_units = parts[0].innervation->n_units;
  const std::int64_t ppc = all.points_per_cell, n_eval = all.size();
  // Each part on its own points, in cell order: the same points, in the same order, as the
  // mesh of that part's cells alone would have.
  std::vector<Kappa> sub(parts.size());
  std::vector<std::vector<std::int64_t>> local(parts.size());  // evaluation point of each sub row
  std::vector<HomogeniseReport> reps(parts.size());
  for (std::size_t p = 0; p < parts.size(); ++p) {
    for (std::int64_t e = 0; e < n_eval; ++e)
      if (part_of[e / ppc] == int(p)) local[p].push_back(e);
    require_input(!local[p].empty(), "part " + std::to_string(p + 1) + ": its cell sets hold no cell");
    Kappa& k = sub[p];
    k.rule = all.rule;
    k.points_per_cell = ppc;
    k.n_units = all.n_units;
    k.points.resize(std::int64_t(local[p].size()), 3);
    for (std::size_t i = 0; i < local[p].size(); ++i)
      k.points.row(std::int64_t(i)) = all.points.row(local[p][i]);
    vote_scaffolds(k, *parts[p].scaffolds, *parts[p].innervation, s, &reps[p]);
  }

  // Merged in evaluation-point order.
  std::vector<std::int64_t> row_of(n_eval, -1);
  for (std::size_t p = 0; p < parts.size(); ++p)
    for (std::size_t i = 0; i < local[p].size(); ++i) row_of[local[p][i]] = std::int64_t(i);
  const bool arc = s.arc_distance;
  all.offsets.assign(n_eval + 1, 0);
  all.count.assign(n_eval, 0);
  for (std::int64_t e = 0; e < n_eval; ++e) {
    const int p = part_of[e / ppc];
    if (p >= 0) {
      const Kappa& k = sub[p];
      const std::int64_t r = row_of[e];
      all.count[e] = k.count[r];
      for (std::int64_t j = k.offsets[r]; j < k.offsets[r + 1]; ++j) {
        all.unit.push_back(k.unit[j]);
        all.fraction.push_back(k.fraction[j]);
        if (arc) all.arc_distance.push_back(k.arc_distance[j]);
      }
    }
    all.offsets[e + 1] = std::int64_t(all.unit.size());
  }
  if (reports) *reports = reps;
  return all;
}

}  // namespace mumodel::anatomy
