# SPDX-License-Identifier: GPL-3.0-or-later
# test_mechanics: unit tests of the mechanics library plus tool tests of fe-solve; meshes come
# from the geometry library's box generator.
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_mechanics ${srcs})
target_include_directories(test_mechanics PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(test_mechanics PRIVATE mumodel_core mumodel_mechanics mumodel_geometry mumodel_masseter GTest::gtest_main)
mumodel_test_pch(test_mechanics)
target_compile_definitions(test_mechanics PRIVATE ${MUMODEL_TEST_DEFS})
gtest_discover_tests(test_mechanics DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${MUMODEL_TEST_TIMEOUT})
# The collective writer's test driver (MPI build), started under mpirun by test_collective_write.cpp.
if(TARGET mumodel_mechanics_mpi)
  add_executable(collective-write-probe mpi/collective_write_probe.cpp)
  target_link_libraries(collective-write-probe PRIVATE mumodel_mechanics_mpi)
  set_target_properties(collective-write-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(test_mechanics collective-write-probe)
  target_compile_definitions(test_mechanics PRIVATE
    MUMODEL_COLLECTIVE_PROBE="${CMAKE_CURRENT_BINARY_DIR}/collective-write-probe")
endif()
