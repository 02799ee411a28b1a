// SPDX-License-Identifier: GPL-3.0-or-later
// The volume patches of the F-bar formulation: the cells that share one J_bar = v_P / V_P (and,
// in the pressure split, one pressure unknown).
#include <algorithm>
#include <array>
#include <map>

#include "mumodel/errors.hpp"
#include "mumodel/mechanics/model.hpp"

namespace mumodel::mechanics {

namespace {

using Patches = std::vector<std::vector<std::int64_t>>;

// The face neighbours of every cell, sorted (interior faces only).
std::vector<std::vector<std::int64_t>> face_neighbours(const Mesh& mesh) {
  const std::int64_t nc = mesh.n_cells();
  std::map<std::array<std::int64_t, 4>, std::vector<std::int64_t>> faces;
  for (std::int64_t c = 0; c < nc; ++c)
    for (int f = 0; f < faces_per_cell(mesh.cell_type); ++f) {
      const auto fn = face_nodes(mesh.cell_type, f);
      std::array<std::int64_t, 4> key{-1, -1, -1, -1};
      for (size_t i = 0; i < fn.size(); ++i) key[i] = mesh.cells(c, fn[i]);
      std::sort(key.begin(), key.end());
      faces[key].push_back(c);
    }
  std::vector<std::vector<std::int64_t>> nbr(static_cast<size_t>(nc));
  for (auto& kv : faces)
    if (kv.second.size() == 2) {
      nbr[kv.second[0]].push_back(kv.second[1]);
      nbr[kv.second[1]].push_back(kv.second[0]);
    }
  for (auto& v : nbr) std::sort(v.begin(), v.end());
  return nbr;
}

// Macro-elements of hex8 cells: the free cells around a node, taken in node order when there
// are 8 of them (a 2x2x2 block), then, for what is left, when there are at least 4 (a 2x2 block
// of a layer one cell thick, as on a face of an odd cell count) and at least 2. On a structured
// grid numbered along its axes the first pass tiles the grid wherever the cell counts are even.
void seed_hex_blocks(const Mesh& mesh, const MaterialMap* mat, std::vector<int>& owner, Patches& patches) {
  std::vector<std::vector<std::int64_t>> node_cells(static_cast<size_t>(mesh.n_nodes()));
  for (std::int64_t c = 0; c < mesh.n_cells(); ++c)
    for (int a = 0; a < 8; ++a) node_cells[mesh.cells(c, a)].push_back(c);
  std::vector<std::int64_t> free;
  for (size_t least : {8, 4, 2})
    for (const auto& cells : node_cells) {
      free.clear();
      for (std::int64_t c : cells)
        if (owner[c] < 0) free.push_back(c);
      if (free.size() < least) continue;
      if (mat && std::any_of(free.begin(), free.end(),
                             [&](std::int64_t c) { return mat->of_cell(c) != mat->of_cell(free[0]); }))
        continue;  // left to grow_patches, which keeps laws apart
      for (std::int64_t c : free) owner[c] = static_cast<int>(patches.size());
      patches.push_back(free);
    }
}

// Greedy agglomeration of face neighbours, in cell order (deterministic), of the cells not yet
// in a patch. Patches smaller than half the target are then merged into their smallest
// neighbouring patch, so that no patch has so few cells that its one volume constraint locks.
void grow_patches(const std::vector<std::vector<std::int64_t>>& nbr, const MaterialMap* mat, size_t target,
                  std::vector<int>& owner, Patches& patches) {
  const auto law = [mat](std::int64_t c) { return mat ? mat->of_cell(c) : 0; };
  const std::int64_t nc = static_cast<std::int64_t>(owner.size());
  const size_t seeded = patches.size();
  for (std::int64_t s = 0; s < nc; ++s) {
    if (owner[s] >= 0) continue;
    const int pid = static_cast<int>(patches.size());
    std::vector<std::int64_t> cells{s};
    owner[s] = pid;
    for (size_t i = 0; i < cells.size() && cells.size() < target; ++i)
      for (std::int64_t n : nbr[cells[i]])
        if (owner[n] < 0 && cells.size() < target && law(n) == law(s)) {
          owner[n] = pid;
          cells.push_back(n);
        }
    patches.push_back(cells);
  }
  for (size_t p = seeded; p < patches.size(); ++p) {
    if (patches[p].empty() || patches[p].size() * 2 >= target) continue;
    int best = -1;
    for (std::int64_t c : patches[p])
      for (std::int64_t n : nbr[c]) {
        const int q = owner[n];
        if (q != static_cast<int>(p) && law(n) == law(c) &&
            (best < 0 || patches[q].size() < patches[best].size()))
          best = q;
      }
    if (best < 0) continue;
    for (std::int64_t c : patches[p]) owner[c] = best;
    patches[best].insert(patches[best].end(), patches[p].begin(), patches[p].end());
    patches[p].clear();
  }
  patches.erase(std::remove_if(patches.begin(), patches.end(), [](const auto& v) { return v.empty(); }),
                patches.end());
}

}  // namespace

Patches volume_patches(const Mesh& mesh, const ElementOptions& opt, const MaterialMap* materials) {
  const MaterialMap* mat = materials && !materials->single() ? materials : nullptr;
  const std::int64_t nc = mesh.n_cells();
  const bool hex = mesh.cell_type == CellType::hex8;
  const size_t target =
      hex ? (opt.hex_patch == HexPatch::block_2x2x2 ? 8 : 1) : static_cast<size_t>(opt.tet_patch_size);
  Patches patches;
  if (opt.volumetric != Volumetric::fbar || target <= 1) {
    for (std::int64_t c = 0; c < nc; ++c) patches.push_back({c});
    return patches;
  }
  std::vector<int> owner(static_cast<size_t>(nc), -1);
  if (hex) seed_hex_blocks(mesh, mat, owner, patches);
  grow_patches(face_neighbours(mesh), mat, target, owner, patches);
  return patches;
}

}  // namespace mumodel::mechanics
