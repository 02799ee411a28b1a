# SPDX-License-Identifier: GPL-3.0-or-later
# tests/hardening: fuzz-corpus replay (test_fuzz_replay), the bad-input sweep, full disk,
# make -k pipelines and inspect (test_hardening), and the corpus generator make_fuzz_corpus.
include(GoogleTest)
include(${CMAKE_SOURCE_DIR}/fuzz/targets.cmake)

set(hardening_defs ${MUMODEL_TEST_DEFS})

add_library(mumodel_hardening_fixtures STATIC fixtures.cpp bad_input_table.cpp)
target_link_libraries(mumodel_hardening_fixtures PUBLIC mumodel_core)

add_executable(make_fuzz_corpus make_fuzz_corpus.cpp)
target_link_libraries(make_fuzz_corpus PRIVATE mumodel_hardening_fixtures)

# The fuzz targets compiled as plain functions (no libFuzzer) and replayed over testdata/fuzz.
mumodel_fuzz_available(fuzz_names)
set(replay_src fuzz_replay.cpp)
set(replay_libs)
foreach(name ${fuzz_names})
  list(APPEND replay_src ${MUMODEL_FUZZ_SRC_${name}})
  list(APPEND replay_libs ${MUMODEL_FUZZ_LIBS_${name}})
endforeach()
list(REMOVE_DUPLICATES replay_libs)
add_executable(test_fuzz_replay ${replay_src})
target_include_directories(test_fuzz_replay PRIVATE ${CMAKE_SOURCE_DIR}/fuzz)
target_compile_definitions(test_fuzz_replay PRIVATE MUMODEL_FUZZ_REPLAY ${hardening_defs})
target_link_libraries(test_fuzz_replay PRIVATE ${replay_libs} GTest::gtest_main)
mumodel_test_pch(test_fuzz_replay)
gtest_discover_tests(test_fuzz_replay DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${MUMODEL_TEST_TIMEOUT})

file(GLOB hardening_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(hardening_tests)
  add_executable(test_hardening ${hardening_tests})
  target_include_directories(test_hardening PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
  target_compile_definitions(test_hardening PRIVATE ${hardening_defs})
  target_link_libraries(test_hardening PRIVATE mumodel_hardening_fixtures GTest::gtest_main)
  mumodel_test_pch(test_hardening)
  gtest_discover_tests(test_hardening DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${MUMODEL_TEST_TIMEOUT})
endif()
