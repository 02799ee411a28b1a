# SPDX-License-Identifier: GPL-3.0-or-later
# One GoogleTest executable per folder under tests/ (tests/<area>/*.cpp -> test_<area>).
# Tool tests run the real executables from MUMODEL_BIN and read testdata from MUMODEL_TESTDATA.
include(GoogleTest)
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
  target_compile_definitions(test_${area} PRIVATE
    MUMODEL_BIN="${CMAKE_BINARY_DIR}/bin"
    MUMODEL_SOURCE="${CMAKE_SOURCE_DIR}"
    MUMODEL_TESTDATA="${CMAKE_SOURCE_DIR}/testdata"
    MUMODEL_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(test_${area} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${MUMODEL_TEST_TIMEOUT})
endforeach()
