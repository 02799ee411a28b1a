# SPDX-License-Identifier: GPL-3.0-or-later
# mumodel_masseter: what is specific to the jaw and the masseter study: the parametric two-head
# masseter and the rigid-mandible bite equilibrium. Like every area it links only core: general
# meshing and fibre fields live in mumodel_geometry, and make_masseter takes its Laplace field
# from the caller (mesh masseter, the tests).
file(GLOB masseter_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mumodel_masseter STATIC ${masseter_src})
target_include_directories(mumodel_masseter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mumodel_masseter PUBLIC mumodel_core)
