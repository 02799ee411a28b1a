// SPDX-License-Identifier: GPL-3.0-or-later
// Homogenisation (Step 4, Eq. 13): every micro point votes for its nearest evaluation point
// (docs/parameters.md reading 5); kappa_i = N_micro,i / N_micro at each evaluation point, as CSR.
#pragma once
#include <cstdint>
#include <string>

#include "mumodel/config.hpp"
#include "mumodel/innervation.hpp"
#include "mumodel/kappa.hpp"
#include "mumodel/mesh.hpp"
#include "mumodel/scaffolds.hpp"

namespace mumodel {
class Progress;
}

namespace mumodel::anatomy {

// The initialisers are the config's defaults (read_homogenise_settings takes them from here).
struct HomogeniseSettings {
  bool quadrature = true;    // fe-solve's quadrature points (true) or cell centroids
  bool fill_empty = false;   // copy the row of the nearest evaluation point that got votes
  bool arc_distance = true;  // fill Kappa::arc_distance
  int threads = 2;           // nearest-point queries split in contiguous blocks (deterministic)
};

HomogeniseSettings read_homogenise_settings(Config& cfg);

struct HomogeniseReport {
  std::int64_t micro_points = 0;         // points that voted (innervated scaffolds)
  std::int64_t uninnervated_points = 0;  // points of scaffolds without a unit (did not vote)
  std::int64_t empty_points = 0;         // evaluation points that received no vote
  std::int64_t filled_points = 0;        // of those, filled from a neighbour
};

// Evaluation points (rule, points, points_per_cell) of a mesh; no rows yet.
Kappa evaluation_points(const Mesh& mesh, bool quadrature);

// Votes micro points (n x 3) with units (n, -1 = none) and arc distances (n, may be empty)
// into kappa's rows; kappa must carry its points and n_units.
void vote(Kappa& kappa, const MatX3& micro, const std::vector<std::int32_t>& unit,
          const std::vector<double>& arc, const HomogeniseSettings& s, HomogeniseReport* report);

// vote() with the points of every scaffold, each with its scaffold's unit.
void vote_scaffolds(Kappa& kappa, const Scaffolds& sc, const Innervation& inn, const HomogeniseSettings& s,
                    HomogeniseReport* report);

// Arc length of every scaffold point from its scaffold's seed point, along the scaffold [m].
std::vector<double> arc_from_seed(const Scaffolds& sc);

Kappa homogenise(const Mesh& mesh, const Scaffolds& sc, const Innervation& inn, const HomogeniseSettings& s,
                 HomogeniseReport* report = nullptr);

// One muscle of a mesh of several bodies: its cells (the union of cell sets) and its own
// scaffolds and innervation. Unit i of every part is the same unit index (one activity drives it).
struct HomogenisePart {
  std::vector<std::string> cell_sets;
  const Scaffolds* scaffolds = nullptr;
  const Innervation* innervation = nullptr;
};

// One kappa for the whole mesh: the evaluation points of each part's cells get the rows of
// homogenise() run on those cells alone (a part's micro points vote only among its own points);
// points of cells in no part (bone) get empty rows (no activation). Parts must not share a cell
// and must have the same number of units. `reports` gets one report per part.
Kappa homogenise_parts(const Mesh& mesh, const std::vector<HomogenisePart>& parts,
                       const HomogeniseSettings& s, std::vector<HomogeniseReport>* reports = nullptr);

// One run of the homogenise tool over its files: one muscle (the whole mesh: `scaffolds` and
// `innervation`) or several (`parts`, each on its cell sets with its own two files).
struct HomogeniseFiles {
  std::string mesh, scaffolds, innervation;
  struct Part {
    std::vector<std::string> cell_sets;
    std::string scaffolds, innervation;
  };
  std::vector<Part> parts;
};
struct HomogeniseRun {
  Kappa kappa;
  json derived;                     // micro, uninnervated, empty and filled points (per part)
  json parts;                       // with parts: their cell sets and files, as recorded
  std::vector<std::string> inputs;  // the files read, in the order the artefact records them
  std::string summary;              // the line the tool prints
};
HomogeniseRun run_homogenise(const HomogeniseFiles& files, const HomogeniseSettings& s);

}  // namespace mumodel::anatomy
