# SPDX-License-Identifier: GPL-3.0-or-later
# test_masseter: the masseter and jaw library plus tool tests of the study's commands. The tests
# also link the geometry library: they pass its Laplace solver to make_masseter (as mesh masseter
# does) and mesh and track fibres with it; the masseter library itself links only core.
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_masseter ${srcs})
target_include_directories(test_masseter PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(test_masseter PRIVATE mumodel_core mumodel_masseter mumodel_geometry GTest::gtest_main)
mumodel_test_pch(test_masseter)
target_compile_definitions(test_masseter PRIVATE ${MUMODEL_TEST_DEFS})
gtest_discover_tests(test_masseter DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${MUMODEL_TEST_TIMEOUT})
