# SPDX-License-Identifier: GPL-3.0-or-later
# libcommon: one static library per area; tools link only the areas they use.
add_subdirectory(core)
file(GLOB area_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${area_dirs})
  get_filename_component(name ${dir} NAME)
  file(GLOB_RECURSE area_src ${dir}/src/*.cpp)
  if(NOT name STREQUAL "core" AND EXISTS ${dir}/CMakeLists.txt AND area_src)
    add_subdirectory(${dir})
  endif()
endforeach()

# The one-process libraries' sources share one precompiled header of Eigen, nlohmann-json (through
# config.hpp) and the standard headers most of them include, built with core's shared objects.
# (The MPI libraries, compiled with MPI's flags, parse them themselves.)
target_precompile_headers(mumodel_core_objects PRIVATE <Eigen/Dense> <Eigen/Sparse> <nlohmann/json.hpp>
  <algorithm> <cmath> <filesystem> <map> <sstream> <string> <vector>)
foreach(lib mumodel_core mumodel_mechanics_objects mumodel_mechanics mumodel_geometry mumodel_anatomy
            mumodel_activity mumodel_masseter)
  if(TARGET ${lib})
    target_precompile_headers(${lib} REUSE_FROM mumodel_core_objects)
  endif()
endforeach()
