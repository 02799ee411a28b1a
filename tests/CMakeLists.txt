# SPDX-License-Identifier: GPL-3.0-or-later
# One GoogleTest executable per folder under tests/ (tests/<area>/*.cpp -> test_<area>).
# Tool tests run the real executables from MUMODEL_BIN and read testdata from MUMODEL_TESTDATA.
include(GoogleTest)
# The test executables share one precompiled header of the heavy third-party headers their files
# include (GoogleTest, Eigen, nlohmann-json): each of about 80 test files parsed them again, 2 to 3
# s of its compile time. Each test folder registers its executables here; after the last,
# test_core builds the header and the others reuse it. Only external headers, so editing the
# project's own does not rebuild it.
function(mumodel_test_pch target)
  set_property(GLOBAL APPEND PROPERTY MUMODEL_PCH_TESTS ${target})
endfunction()
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  get_filename_component(area ${dir} NAME)
  if(area STREQUAL "support" OR NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
    continue()
  endif()
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT srcs)
    continue()
  endif()
  add_executable(test_${area} ${srcs})
  target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  set(libs mumodel_core)
  if(TARGET mumodel_${area})
    list(APPEND libs mumodel_${area})
  endif()
  target_link_libraries(test_${area} PRIVATE ${libs} GTest::gtest_main)
  mumodel_test_pch(test_${area})
  target_compile_definitions(test_${area} PRIVATE ${MUMODEL_TEST_DEFS})
  gtest_discover_tests(test_${area} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${MUMODEL_TEST_TIMEOUT})
endforeach()

get_property(pch_tests GLOBAL PROPERTY MUMODEL_PCH_TESTS)
target_precompile_headers(test_core PRIVATE <gtest/gtest.h> <Eigen/Dense> <Eigen/Sparse>
  <nlohmann/json.hpp> <algorithm> <cmath> <filesystem> <fstream> <map> <sstream> <string> <vector>)
list(REMOVE_ITEM pch_tests test_core)
foreach(t ${pch_tests})
  target_precompile_headers(${t} REUSE_FROM test_core)
endforeach()
# The test files themselves at -O1 in a release build: what they check runs in the libraries and
# tools (-O3); optimising the test code itself only lengthened the build. They also compile in
# unity batches of 8 files: each file otherwise instantiated GoogleTest's and the project's
# templates again, and test_core compiled in 34 instead of 67 CPU seconds. The files of one folder
# therefore share one namespace per batch: a helper two of them need lives in a header
# (tests/support, or the folder's own), never twice. MUMODEL_UNITY_TESTS=OFF compiles them one by
# one (to find which file a compile error is in, or to rebuild one edited file faster).
option(MUMODEL_UNITY_TESTS "Compile the test files in unity batches" ON)
foreach(t test_core ${pch_tests})
  target_compile_options(${t} PRIVATE $<$<CONFIG:Release>:-O1>)
  set_target_properties(${t} PROPERTIES UNITY_BUILD ${MUMODEL_UNITY_TESTS} UNITY_BUILD_BATCH_SIZE 8)
endforeach()
