// SPDX-License-Identifier: GPL-3.0-or-later
// Patch partitioning with METIS and the per-rank submeshes of a distributed fe-solve.
#include "mumodel/mechanics/partition.hpp"

#include <metis.h>

#include <algorithm>
#include <numeric>

#include "mumodel/errors.hpp"

namespace mumodel::mechanics {

Partition partition_patches(const Mesh& mesh, const Patches& patches, int n_ranks) {
  require_input(n_ranks >= 1, "partition: rank count must be at least 1");
  const std::int64_t np = static_cast<std::int64_t>(patches.size());
  require_input(np >= n_ranks, "the mesh has " + std::to_string(np) + " volume patches, fewer than the " +
                                   std::to_string(n_ranks) + " ranks: run on fewer ranks");
  const std::int64_t nn = mesh.n_nodes();
  const int npc = static_cast<int>(mesh.cells.cols());
  std::vector<std::vector<idx_t>> node_patches(static_cast<size_t>(nn));
  for (std::int64_t p = 0; p < np; ++p)
    for (std::int64_t c : patches[p])
      for (int a = 0; a < npc; ++a) {
        auto& v = node_patches[static_cast<size_t>(mesh.cells(c, a))];
        if (v.empty() || v.back() != p) v.push_back(static_cast<idx_t>(p));
      }
  Partition part;
  part.n_ranks = n_ranks;
  part.patch_rank.assign(static_cast<size_t>(np), 0);
  if (n_ranks > 1) {
    std::vector<idx_t> xadj{0}, adjncy, nbr;
    for (std::int64_t p = 0; p < np; ++p) {
      nbr.clear();
      for (std::int64_t c : patches[p])
        for (int a = 0; a < npc; ++a)
          for (idx_t q : node_patches[static_cast<size_t>(mesh.cells(c, a))])
            if (q != p) nbr.push_back(q);
      std::sort(nbr.begin(), nbr.end());
      nbr.erase(std::unique(nbr.begin(), nbr.end()), nbr.end());
      adjncy.insert(adjncy.end(), nbr.begin(), nbr.end());
      xadj.push_back(static_cast<idx_t>(adjncy.size()));
    }
    // Weighted by cells, so that tet4 patches of 4 and 12 cells count for what they cost.
    std::vector<idx_t> vwgt(static_cast<size_t>(np));
    for (std::int64_t p = 0; p < np; ++p) vwgt[p] = static_cast<idx_t>(patches[p].size());
    idx_t nv = static_cast<idx_t>(np), ncon = 1, nparts = n_ranks, cut = 0;
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_SEED] = 1;
    std::vector<idx_t> where(static_cast<size_t>(np));
    const int rc = METIS_PartGraphKway(&nv, &ncon, xadj.data(), adjncy.data(), vwgt.data(), nullptr, nullptr,
                                       &nparts, nullptr, nullptr, options, &cut, where.data());
    if (rc != METIS_OK) throw RuntimeError("METIS could not partition the " + std::to_string(np) + " patches");
    for (std::int64_t p = 0; p < np; ++p) part.patch_rank[p] = static_cast<int>(where[p]);
  }
  part.node_rank.assign(static_cast<size_t>(nn), n_ranks);
  for (std::int64_t a = 0; a < nn; ++a)
    for (idx_t p : node_patches[static_cast<size_t>(a)])
      part.node_rank[a] = std::min(part.node_rank[a], part.patch_rank[p]);
  for (std::int64_t a = 0; a < nn; ++a)
    require_input(part.node_rank[a] < n_ranks, "node " + std::to_string(a) + " belongs to no cell");
  part.rank_first.assign(static_cast<size_t>(n_ranks) + 1, 0);
  for (std::int64_t a = 0; a < nn; ++a) ++part.rank_first[part.node_rank[a] + 1];
  std::partial_sum(part.rank_first.begin(), part.rank_first.end(), part.rank_first.begin());
  std::vector<std::int64_t> next(part.rank_first.begin(), part.rank_first.end() - 1);
  part.node_index.resize(static_cast<size_t>(nn));
  for (std::int64_t a = 0; a < nn; ++a) part.node_index[a] = next[part.node_rank[a]]++;
  return part;
}

LocalPart local_part(const Mesh& mesh, const Patches& patches, const Partition& part, int rank) {
  LocalPart lp;
  const int npc = static_cast<int>(mesh.cells.cols());
  std::vector<char> used(static_cast<size_t>(mesh.n_nodes()), 0);
  for (size_t p = 0; p < patches.size(); ++p) {
    const bool own = part.patch_rank[p] == rank;
    bool ghost = false;
    for (std::int64_t c : patches[p])
      for (int a = 0; a < npc && !own && !ghost; ++a) ghost = part.node_rank[mesh.cells(c, a)] == rank;
    if (!own && !ghost) continue;
    std::vector<std::int64_t> lc;
    for (std::int64_t c : patches[p]) {
      lc.push_back(static_cast<std::int64_t>(lp.global_cell.size()));
      lp.global_cell.push_back(c);
      lp.cell_owned.push_back(own ? 1 : 0);
      for (int a = 0; a < npc; ++a) used[static_cast<size_t>(mesh.cells(c, a))] = 1;
    }
    lp.patches.push_back(std::move(lc));
  }
  // Local nodes in global order: owned and ghost nodes mixed, as the assembly does not care.
  std::vector<std::int64_t> local(static_cast<size_t>(mesh.n_nodes()), -1);
  for (std::int64_t g = 0; g < mesh.n_nodes(); ++g)
    if (used[g]) {
      local[g] = static_cast<std::int64_t>(lp.global_node.size());
      lp.global_node.push_back(g);
    }
  Mesh& m = lp.mesh;
  m.cell_type = mesh.cell_type;
  m.fibre_location = mesh.fibre_location;
  const auto nl = static_cast<Eigen::Index>(lp.global_node.size());
  const auto cl = static_cast<Eigen::Index>(lp.global_cell.size());
  m.nodes.resize(nl, 3);
  for (Eigen::Index i = 0; i < nl; ++i) m.nodes.row(i) = mesh.nodes.row(lp.global_node[i]);
  m.cells.resize(cl, npc);
  m.gamma.resize(cl);
  for (Eigen::Index i = 0; i < cl; ++i) {
    const std::int64_t c = lp.global_cell[i];
    for (int a = 0; a < npc; ++a) m.cells(i, a) = local[mesh.cells(c, a)];
    m.gamma[i] = mesh.gamma[c];
  }
  const bool at_cells = mesh.fibre_location == FieldLocation::cell;
  const auto& src = at_cells ? lp.global_cell : lp.global_node;
  m.fibre_direction.resize(static_cast<Eigen::Index>(src.size()), 3);
  for (size_t i = 0; i < src.size(); ++i)
    m.fibre_direction.row(static_cast<Eigen::Index>(i)) = mesh.fibre_direction.row(src[i]);
  return lp;
}

Ownership owned_by(const Partition& part, const Patches& patches, int rank) {
  Ownership own;
  for (size_t a = 0; a < part.node_rank.size(); ++a)
    if (part.node_rank[a] == rank) own.nodes.push_back(static_cast<std::int64_t>(a));
  for (size_t p = 0; p < patches.size(); ++p)
    if (part.patch_rank[p] == rank) own.cells.insert(own.cells.end(), patches[p].begin(), patches[p].end());
  std::sort(own.cells.begin(), own.cells.end());
  return own;
}

LocalLayout LocalLayout::whole(const Mesh& mesh) {
  LocalLayout l;
  l.own.nodes.resize(static_cast<size_t>(mesh.n_nodes()));
  std::iota(l.own.nodes.begin(), l.own.nodes.end(), std::int64_t{0});
  l.own.cells.resize(static_cast<size_t>(mesh.n_cells()));
  std::iota(l.own.cells.begin(), l.own.cells.end(), std::int64_t{0});
  l.cells = l.owned_at = l.own.cells;
  return l;
}

LocalLayout layout_of(const LocalPart& lp, const Ownership& own) {
  LocalLayout l;
  l.own = own;
  l.cells = lp.global_cell;
  l.distributed = true;
  std::vector<std::int64_t> order;
  for (size_t i = 0; i < lp.global_cell.size(); ++i)
    if (lp.cell_owned[i]) order.push_back(static_cast<std::int64_t>(i));
  std::sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) {
    return lp.global_cell[static_cast<size_t>(a)] < lp.global_cell[static_cast<size_t>(b)];
  });
  l.owned_at = std::move(order);
  return l;
}

}  // namespace mumodel::mechanics
