# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmarks: every bench/bench_<area>.cpp becomes build/bin/bench_<area>; `make bench` runs them.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_custom_target(bench_all)
set(bench_libs mumodel_core)
foreach(lib mumodel_geometry mumodel_anatomy mumodel_activity mumodel_mechanics mumodel_masseter mumodel_emg)
  if(TARGET ${lib})
    list(APPEND bench_libs ${lib})
  endif()
endforeach()
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} EXCLUDE_FROM_ALL ${src})
  target_link_libraries(${name} PRIVATE ${bench_libs})
  target_compile_definitions(${name} PRIVATE MUMODEL_BIN="${CMAKE_BINARY_DIR}/bin"
    MUMODEL_SOURCE="${CMAKE_SOURCE_DIR}" MUMODEL_DATA_DIR="${MUMODEL_DATA_DIR}")
  add_dependencies(bench_all ${name})
endforeach()
# The mechanics benchmark times the library's solves as fe-solve runs them, with its process tuning.
target_link_libraries(bench_mechanics PRIVATE fe_solve_heap fe_solve_blas)
