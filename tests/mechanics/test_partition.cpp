// SPDX-License-Identifier: GPL-3.0-or-later
// The ownership of a distributed fe-solve, checked by brute force on the whole mesh: whole patches
// per rank, node owners the lowest rank of their patches and numbered contiguously per rank, and
// each rank's submesh carrying every cell of its owned nodes, so that the rows its Model
// assembles there are the whole mesh's rows (hex8 one-cell and 2x2x2, and tet4 F-bar patches).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "mech_support.hpp"
#include "mumodel/mechanics/partition.hpp"

using namespace mech_test;

namespace {

Mesh twisted_box(CellType t) {
  Mesh m = box(t, Vec3(0.04, 0.01, 0.01), {9, 4, 3});
  m.gamma[0] = 0.0;  // one tendon cell: the material differs between cells
  return m;
}

}  // namespace

TEST(Partition, WholePatchesContiguousOwnersBalancedRanks) {
  for (CellType t : {CellType::hex8, CellType::tet4})
    for (int ranks : {1, 2, 3, 5}) {
      const Mesh mesh = twisted_box(t);
      const Patches patches = volume_patches(mesh, ElementOptions{});
      const Partition part = partition_patches(mesh, patches, ranks);
      ASSERT_EQ(part.patch_rank.size(), patches.size());
      std::vector<std::int64_t> cells_of(static_cast<size_t>(ranks), 0);
      for (size_t p = 0; p < patches.size(); ++p) {
        ASSERT_GE(part.patch_rank[p], 0);
        ASSERT_LT(part.patch_rank[p], ranks);
        cells_of[part.patch_rank[p]] += static_cast<std::int64_t>(patches[p].size());
      }
      // METIS balances within its default 3 % imbalance, plus one patch of granularity.
      const double mean = double(mesh.n_cells()) / ranks;
      for (int r = 0; r < ranks; ++r) EXPECT_LE(cells_of[r], 1.03 * mean + 16) << "rank " << r << " of " << ranks;
      // Owner: the lowest rank among the patches holding the node (brute force over cells).
      std::vector<int> owner(static_cast<size_t>(mesh.n_nodes()), ranks);
      for (size_t p = 0; p < patches.size(); ++p)
        for (std::int64_t c : patches[p])
          for (Eigen::Index a = 0; a < mesh.cells.cols(); ++a)
            owner[mesh.cells(c, a)] = std::min(owner[mesh.cells(c, a)], part.patch_rank[p]);
      EXPECT_EQ(part.node_rank, owner);
      // node_index is a permutation, rank r's nodes exactly [rank_first[r], rank_first[r+1]).
      std::vector<std::int64_t> sorted = part.node_index;
      std::sort(sorted.begin(), sorted.end());
      std::vector<std::int64_t> iota(sorted.size());
      std::iota(iota.begin(), iota.end(), 0);
      EXPECT_EQ(sorted, iota);
      for (std::int64_t a = 0; a < mesh.n_nodes(); ++a) {
        EXPECT_GE(part.node_index[a], part.rank_first[owner[a]]);
        EXPECT_LT(part.node_index[a], part.rank_first[owner[a] + 1]);
      }
    }
}

TEST(Partition, EveryOwnedRowIsCompleteOnItsRank) {
  for (const auto& [t, hex_patch] :
       std::vector<std::pair<CellType, HexPatch>>{{CellType::hex8, HexPatch::cell},
                                                  {CellType::hex8, HexPatch::block_2x2x2},
                                                  {CellType::tet4, HexPatch::cell}}) {
    const Mesh mesh = twisted_box(t);
    const Material mat = default_material();
    ElementOptions eo;
    eo.hex_patch = hex_patch;
    const Patches patches = volume_patches(mesh, eo);
    const Partition part = partition_patches(mesh, patches, 3);
    Model whole(mesh, mat, eo);
    const Eigen::VectorXd u = 1e-4 * random_vector(whole.n_dof(), 11);
    std::vector<double> alpha(static_cast<size_t>(whole.n_points()));
    for (size_t i = 0; i < alpha.size(); ++i) alpha[i] = 0.3 + 0.5 * double(i % 7) / 7.0;
    whole.set_activation(alpha);
    Eigen::VectorXd f;
    SparseMatrix K = whole.pattern();
    ASSERT_TRUE(whole.assemble(u, f, &K));
    const Eigen::MatrixXd Kd = Eigen::MatrixXd(K);
    std::vector<int> owned_cells(static_cast<size_t>(mesh.n_cells()), 0);
    for (int r = 0; r < 3; ++r) {
      const LocalPart lp = local_part(mesh, patches, part, r);
      for (size_t lc = 0; lc < lp.global_cell.size(); ++lc) owned_cells[lp.global_cell[lc]] += lp.cell_owned[lc];
      Model local(lp.mesh, mat, eo, &lp.patches);
      EXPECT_EQ(local.n_patches(), static_cast<int>(lp.patches.size()));
      const int nq = local.n_qp();
      std::vector<double> la(lp.global_cell.size() * static_cast<size_t>(nq));
      for (size_t lc = 0; lc < lp.global_cell.size(); ++lc)
        for (int q = 0; q < nq; ++q) la[lc * nq + q] = alpha[lp.global_cell[lc] * nq + q];
      local.set_activation(la);
      Eigen::VectorXd ul(local.n_dof()), fl;
      for (size_t l = 0; l < lp.global_node.size(); ++l) {
        ul.segment<3>(3 * l) = u.segment<3>(3 * lp.global_node[l]);
        EXPECT_EQ(lp.mesh.nodes.row(l), mesh.nodes.row(lp.global_node[l]));
      }
      SparseMatrix Kl = local.pattern();
      ASSERT_TRUE(local.assemble(ul, fl, &Kl));
      const Eigen::MatrixXd Kld = Eigen::MatrixXd(Kl);
      const double fscale = f.cwiseAbs().maxCoeff(), kscale = Kd.cwiseAbs().maxCoeff();
      for (size_t l = 0; l < lp.global_node.size(); ++l) {
        const std::int64_t g = lp.global_node[l];
        if (part.node_rank[g] != r) continue;
        for (int i = 0; i < 3; ++i) {
          EXPECT_NEAR(fl[3 * l + i], f[3 * g + i], 1e-12 * fscale);
          // The whole row: each local column is a global one, and the rest of the row is zero.
          double local_sum = 0, whole_sum = Kd.row(3 * g + i).cwiseAbs().sum();
          for (size_t m = 0; m < lp.global_node.size(); ++m)
            for (int k = 0; k < 3; ++k) {
              EXPECT_NEAR(Kld(3 * l + i, 3 * m + k), Kd(3 * g + i, 3 * lp.global_node[m] + k), 1e-12 * kscale);
              local_sum += std::abs(Kd(3 * g + i, 3 * lp.global_node[m] + k));
            }
          EXPECT_NEAR(local_sum, whole_sum, 1e-12 * kscale);
        }
      }
    }
    // Every cell is owned by exactly one rank (point data gathered once).
    for (std::int64_t c = 0; c < mesh.n_cells(); ++c) EXPECT_EQ(owned_cells[c], 1) << "cell " << c;
  }
}

TEST(Partition, MoreRanksThanPatchesIsRefused) {
  const Mesh mesh = box(CellType::hex8, Vec3(0.01, 0.01, 0.01), {1, 1, 2});
  const Patches patches = volume_patches(mesh, ElementOptions{});
  EXPECT_THROW(partition_patches(mesh, patches, 3), InputError);
  EXPECT_NO_THROW(partition_patches(mesh, patches, 2));
}

// The rows each rank writes of a collective result: over all ranks every node and every cell
// once, nodes where the partition puts them, cells with their patch, in ascending order.
TEST(Partition, OwnershipCoversEveryNodeAndCellOnce) {
  for (CellType t : {CellType::hex8, CellType::tet4})
    for (int ranks : {1, 3}) {
      const Mesh mesh = twisted_box(t);
      const Patches patches = volume_patches(mesh, ElementOptions{});
      const Partition part = partition_patches(mesh, patches, ranks);
      std::vector<int> patch_of(static_cast<size_t>(mesh.n_cells()), -1);
      for (size_t p = 0; p < patches.size(); ++p)
        for (std::int64_t c : patches[p]) patch_of[c] = static_cast<int>(p);
      std::vector<int> node_writer(static_cast<size_t>(mesh.n_nodes()), -1), cell_writer(patch_of.size(), -1);
      for (int r = 0; r < ranks; ++r) {
        const Ownership own = owned_by(part, patches, r);
        EXPECT_TRUE(std::is_sorted(own.nodes.begin(), own.nodes.end()));
        EXPECT_TRUE(std::is_sorted(own.cells.begin(), own.cells.end()));
        for (std::int64_t a : own.nodes) {
          EXPECT_EQ(node_writer[a], -1) << "node " << a << " owned twice";
          node_writer[a] = r;
        }
        for (std::int64_t c : own.cells) {
          EXPECT_EQ(cell_writer[c], -1) << "cell " << c << " owned twice";
          cell_writer[c] = r;
        }
      }
      EXPECT_EQ(node_writer, part.node_rank);
      for (size_t c = 0; c < patch_of.size(); ++c) EXPECT_EQ(cell_writer[c], part.patch_rank[patch_of[c]]) << c;
    }
}

// What a rank's Newton vectors and activations hold (LocalLayout): its owned nodes in the order
// of its PETSc block rows (node_index, rank-contiguous), its local part's cells for the
// activation, and for every owned cell, in mesh order, where it sits among them.
TEST(Partition, LayoutPutsOwnedRowsInBlockOrderAndFindsOwnedCells) {
  for (CellType t : {CellType::hex8, CellType::tet4})
    for (int ranks : {1, 3}) {
      const Mesh mesh = twisted_box(t);
      const Patches patches = volume_patches(mesh, ElementOptions{});
      const Partition part = partition_patches(mesh, patches, ranks);
      std::int64_t dofs = 0;
      for (int r = 0; r < ranks; ++r) {
        const LocalPart lp = local_part(mesh, patches, part, r);
        const LocalLayout lay = layout_of(lp, owned_by(part, patches, r));
        EXPECT_TRUE(lay.distributed);
        dofs += lay.n_local_dofs();
        for (size_t i = 0; i < lay.own.nodes.size(); ++i)
          EXPECT_EQ(part.node_index[lay.own.nodes[i]], part.rank_first[r] + static_cast<std::int64_t>(i));
        EXPECT_EQ(lay.cells, lp.global_cell);
        ASSERT_EQ(lay.owned_at.size(), lay.own.cells.size());
        for (size_t i = 0; i < lay.owned_at.size(); ++i) {
          const auto at = static_cast<size_t>(lay.owned_at[i]);
          EXPECT_EQ(lay.cells[at], lay.own.cells[i]);
          EXPECT_TRUE(lp.cell_owned[at]);
        }
      }
      EXPECT_EQ(dofs, 3 * mesh.n_nodes());
      const LocalLayout whole = LocalLayout::whole(mesh);
      EXPECT_FALSE(whole.distributed);
      EXPECT_EQ(whole.n_local_dofs(), 3 * mesh.n_nodes());
      for (std::int64_t c = 0; c < mesh.n_cells(); ++c) {
        EXPECT_EQ(whole.cells[c], c);
        EXPECT_EQ(whole.owned_at[c], c);
      }
    }
}
