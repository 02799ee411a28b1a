// SPDX-License-Identifier: GPL-3.0-or-later
// KappaReader, the block-by-block reader a distributed fe-solve keeps its own cells' points with:
// the kept points against the whole file's, the blocks against the file, and a fault in a later
// block refused with read_kappa's message; ArtefactReader's row reads against whole reads.
#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "mumodel/errors.hpp"
#include "mumodel/kappa.hpp"
#include "run_tool.hpp"

using namespace mumodel;
using mumodel_test::TempDir;

namespace {

// More points than one block holds (2^16), 8 per cell, 0 to 3 fractions of 4 units per point;
// every value tells its point (coordinates e, e + 0.25, e + 0.5; count e).
Kappa big_kappa(std::int64_t cells) {
  std::mt19937 rng(7);
  Kappa k;
  k.n_units = 4;
  k.rule = "test";
  k.points_per_cell = 8;
  const std::int64_t n = cells * 8;
  k.points.resize(n, 3);
  k.offsets = {0};
  for (std::int64_t e = 0; e < n; ++e) {
    k.points.row(e) << static_cast<double>(e), e + 0.25, e + 0.5;
    const int m = static_cast<int>(rng() % 4);
    for (int j = 0; j < m; ++j) {
      k.unit.push_back(j);
      k.fraction.push_back(1.0 / m);
      k.arc_distance.push_back(1e-3 * static_cast<double>(e % 97) + j);
    }
    k.offsets.push_back(static_cast<std::int64_t>(k.unit.size()));
    k.count.push_back(e);
  }
  return k;
}

// Point e of `whole` is point i of `part` (whose fractions start at its offsets[0]: a block's
// offsets are the file's).
void expect_same_point(const Kappa& whole, std::int64_t e, const Kappa& part, std::int64_t i) {
  ASSERT_EQ(whole.points.row(e), part.points.row(i));
  EXPECT_EQ(whole.count[e], part.count[i]);
  const auto n = whole.offsets[e + 1] - whole.offsets[e];
  ASSERT_EQ(part.offsets[i + 1] - part.offsets[i], n) << "point " << e;
  const auto at = part.offsets[i] - part.offsets.front();
  for (std::int64_t j = 0; j < n; ++j) {
    EXPECT_EQ(whole.unit[whole.offsets[e] + j], part.unit[at + j]);
    EXPECT_EQ(whole.fraction[whole.offsets[e] + j], part.fraction[at + j]);
    EXPECT_EQ(whole.arc_distance[whole.offsets[e] + j], part.arc_distance[at + j]);
  }
}

}  // namespace

TEST(KappaReader, KeptCellsInAnyOrderAreTheWholeFilesPoints) {
  TempDir d("kappa_reader");
  const Kappa k = big_kappa(9000);  // 72,000 points: two blocks
  write_kappa(d / "k.h5", k, Provenance::current());
  const Kappa whole = read_kappa(d / "k.h5");
  EXPECT_EQ(whole.offsets, k.offsets);
  EXPECT_EQ(whole.points, k.points);

  const KappaReader reader(d / "k.h5");
  EXPECT_EQ(reader.n_points(), 72000);
  EXPECT_TRUE(reader.has_arc_distance());
  std::vector<std::int64_t> cells{8999, 3, 8192, 8191, 0, 4500};  // both sides of the block edge
  std::int64_t seen = 0, blocks = 0;
  const Kappa part = reader.read(&cells, [&](const Kappa& block, std::int64_t first) {
    EXPECT_EQ(first, seen);
    for (std::int64_t i = 0; i < block.size(); ++i) expect_same_point(whole, first + i, block, i);
    seen += block.size();
    ++blocks;
  });
  EXPECT_EQ(seen, 72000);
  EXPECT_EQ(blocks, 2);
  ASSERT_EQ(part.size(), 8 * static_cast<std::int64_t>(cells.size()));
  EXPECT_EQ(part.offsets.front(), 0);
  for (size_t c = 0; c < cells.size(); ++c)
    for (std::int64_t q = 0; q < 8; ++q)
      expect_same_point(whole, cells[c] * 8 + q, part, static_cast<std::int64_t>(c) * 8 + q);
}

TEST(KappaReader, FaultInALaterBlockIsRefusedAsReadKappaRefusesIt) {
  TempDir d("kappa_reader");
  Kappa k = big_kappa(9000);
  // A point of the second block whose fractions do not sum to 1.
  std::int64_t e = 70001;
  while (k.offsets[e + 1] == k.offsets[e]) ++e;
  k.fraction[k.offsets[e]] += 0.5;
  // write_kappa refuses it too: bypass it by writing the valid file and patching the dataset.
  Kappa ok = k;
  ok.fraction[ok.offsets[e]] -= 0.5;
  write_kappa(d / "k.h5", ok, Provenance::current());
  {
    H5::H5File f(d / "k.h5", H5F_ACC_RDWR);
    H5::DataSet ds = f.openDataSet("fraction");
    ds.write(k.fraction.data(), H5::PredType::NATIVE_DOUBLE);
  }
  std::string whole_message, rows_message;
  try {
    read_kappa(d / "k.h5");
  } catch (const InputError& err) {
    whole_message = err.what();
  }
  std::vector<std::int64_t> first_cell{0};
  try {
    KappaReader(d / "k.h5").read(&first_cell);
  } catch (const InputError& err) {
    rows_message = err.what();
  }
  EXPECT_NE(whole_message.find("point " + std::to_string(e) + " sums to"), std::string::npos)
      << whole_message;
  EXPECT_EQ(rows_message, whole_message);
}

TEST(KappaReader, RowReadsAreSlicesOfTheWholeDataset) {
  TempDir d("kappa_reader");
  const Kappa k = big_kappa(10);
  write_kappa(d / "k.h5", k, Provenance::current());
  const ArtefactReader r(d / "k.h5", kKappaFormat, kKappaVersion);
  const auto all = r.doubles("points", {-1, 3});
  const auto rows = r.doubles_rows("points", {-1, 3}, 17, 5);
  ASSERT_EQ(rows.size(), 15u);
  EXPECT_TRUE(std::equal(rows.begin(), rows.end(), all.begin() + 17 * 3));
  const auto offsets = r.integers_rows("offsets", {81}, 80, 1);
  EXPECT_EQ(offsets, std::vector<std::int64_t>{k.offsets.back()});
  EXPECT_THROW(r.doubles_rows("points", {-1, 4}, 0, 1), InputError);  // the shape is still checked
}
