// SPDX-License-Identifier: GPL-3.0-or-later
// Tests' reader of Wavefront OBJ surfaces as triangle soups (polygons fanned into triangles),
// for the tests that read ArtiSynth dynjaw's surfaces from MUMODEL_DATA_DIR.
#pragma once
#include <array>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mumodel/types.hpp"

namespace mumodel_test {

struct Soup {
  std::vector<mumodel::Vec3> v;
  std::vector<std::array<int, 3>> f;
};

// Vertices times `scale`; "i/j/k" face entries keep the vertex index.
inline Soup read_obj(const std::string& path, double scale = 1.0) {
  Soup s;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      mumodel::Vec3 p;
      ls >> p[0] >> p[1] >> p[2];
      s.v.push_back(scale * p);
    } else if (tag == "f") {
      std::vector<int> ids;
      std::string tok;
      while (ls >> tok) ids.push_back(std::stoi(tok.substr(0, tok.find('/'))) - 1);
      for (size_t k = 1; k + 1 < ids.size(); ++k) s.f.push_back({ids[0], ids[k], ids[k + 1]});
    }
  }
  return s;
}

}  // namespace mumodel_test
