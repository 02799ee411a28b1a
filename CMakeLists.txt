# SPDX-License-Identifier: GPL-3.0-or-later
# mumodel: motor-unit-enriched skeletal-muscle models as a pipeline of small tools.
cmake_minimum_required(VERSION 3.20)
project(mumodel VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

option(MUMODEL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
# Per-test time limit [s] of ctest; sanitized code runs several times slower.
set(MUMODEL_TEST_TIMEOUT 600)
if(MUMODEL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  set(MUMODEL_TEST_TIMEOUT 2400)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)

set(MUMODEL_VERSION ${PROJECT_VERSION})
enable_testing()

add_subdirectory(libcommon)

# Every folder under tools/ with a CMakeLists.txt is one tool.
file(GLOB tool_dirs LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/tools/*)
foreach(dir ${tool_dirs})
  if(EXISTS ${dir}/CMakeLists.txt AND EXISTS ${dir}/main.cpp)
    add_subdirectory(${dir})
  endif()
endforeach()

add_subdirectory(tests)
option(MUMODEL_FUZZ "Build libFuzzer targets (clang only)" OFF)
if(MUMODEL_FUZZ AND EXISTS ${CMAKE_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
