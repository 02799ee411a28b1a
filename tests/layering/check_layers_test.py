#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""check_layers.py on a small made-up libcommon: it lists each include and link that crosses from
one area to another or from core to an area (and only those), and passes once they are mended."""
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # the source tree stays clean
sys.path.insert(0, os.path.join(HERE, "..", "support"))
from made_up_tree import checker, write  # noqa: E402

run = checker(os.path.join(HERE, "check_layers.py"))


def main():
    with tempfile.TemporaryDirectory() as root:
        write(root, "libcommon/core/src/mesh.cpp",
              '#include "mumodel/mesh.hpp"\n#include "mumodel/geometry/box.hpp"\n')
        write(root, "libcommon/core/CMakeLists.txt",
              "add_library(mumodel_core a.cpp)\ntarget_link_libraries(mumodel_core PUBLIC Eigen3::Eigen)\n")
        write(root, "libcommon/geometry/src/box.cpp",
              '#include "mumodel/geometry/box.hpp"\n#include "mumodel/config.hpp"\n')
        write(root, "libcommon/geometry/CMakeLists.txt",
              "# links only core, not mumodel_mechanics\n"
              "target_link_libraries(mumodel_geometry PUBLIC mumodel_core PRIVATE CGAL::CGAL)\n")
        write(root, "libcommon/masseter/src/head.cpp",
              '#include <cmath>\n#include "mumodel/masseter/head.hpp"\n'
              '#include <mumodel/geometry/laplace_fibres.hpp>\n')
        write(root, "libcommon/masseter/CMakeLists.txt",
              "add_library(mumodel_masseter STATIC x.cpp)\n"
              "target_link_libraries(mumodel_masseter\n  PUBLIC mumodel_core\n  mumodel_geometry)\n")
        write(root, "libcommon/mechanics/src/parallel/part.cpp", '#include "mumodel/mechanics/newton.hpp"\n')
        write(root, "libcommon/mechanics/CMakeLists.txt",
              "target_link_libraries(mumodel_mechanics_objects PUBLIC mumodel_core_objects)\n"
              "target_link_libraries(mumodel_mechanics_mpi PUBLIC mumodel_core_mpi mumodel_metrics)\n")
        write(root, "libcommon/metrics/include/mumodel/metrics/bite.hpp", "#pragma once\n")
        code, lines = run(root)
        expected = sorted([
            "libcommon/core/src/mesh.cpp:2: core includes area geometry's header mumodel/geometry/",
            "libcommon/masseter/CMakeLists.txt:4: masseter links area geometry's target mumodel_geometry",
            "libcommon/masseter/src/head.cpp:3: masseter includes area geometry's header mumodel/geometry/",
            "libcommon/mechanics/CMakeLists.txt:2: mechanics links area metrics's target mumodel_metrics",
        ])
        if code != 1 or lines != expected:
            print("expected exit 1 with\n  " + "\n  ".join(expected) + f"\ngot exit {code} with\n  " +
                  "\n  ".join(lines))
            return 1
        # Mended, the same tree passes.
        write(root, "libcommon/core/src/mesh.cpp", '#include "mumodel/mesh.hpp"\n')
        write(root, "libcommon/masseter/src/head.cpp", '#include "mumodel/masseter/head.hpp"\n')
        write(root, "libcommon/masseter/CMakeLists.txt",
              "target_link_libraries(mumodel_masseter PUBLIC mumodel_core)\n")
        write(root, "libcommon/mechanics/CMakeLists.txt",
              "target_link_libraries(mumodel_mechanics_mpi PUBLIC mumodel_core_mpi)\n")
        code, lines = run(root)
        if code != 0:
            print(f"expected the mended tree to pass; got exit {code} with\n  " + "\n  ".join(lines))
            return 1
    print("check_layers_test: every planted crossing found, the mended tree passes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
