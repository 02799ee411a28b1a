# SPDX-License-Identifier: GPL-3.0-or-later
# mumodel_activity: motor-unit recruitment (Eq. 14), Aliev-Panfilov membrane, Razumova
# cross-bridges and alpha_i = A2_i / A2_i^max (Eq. 15), integrated with SUNDIALS CVODE.
# Debian's SUNDIALS CMake package drags in MPI/PETSc targets, so the plain libraries are used.
set(MUMODEL_SUNDIALS_LIBS)
foreach(lib sundials_cvode sundials_sunlinsoldense sundials_sunlinsolband
            sundials_sunmatrixdense sundials_sunmatrixband sundials_nvecserial)
  find_library(${lib}_path NAMES ${lib} REQUIRED)
  list(APPEND MUMODEL_SUNDIALS_LIBS ${${lib}_path})
endforeach()
find_path(MUMODEL_CVODE_INCLUDE cvode/cvode.h REQUIRED)

file(GLOB activity_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mumodel_activity STATIC ${activity_src})
target_include_directories(mumodel_activity PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${MUMODEL_CVODE_INCLUDE})
target_link_libraries(mumodel_activity PUBLIC mumodel_core ${MUMODEL_SUNDIALS_LIBS} Threads::Threads)
# The fibre cell kernel runs in SIMD clones (target_clones); without contraction every clone and
# lane rounds exactly as the scalar right-hand side does, so the bytes do not depend on the CPU.
# It skips the precompiled header: GCC 12 gives the clones of a file that includes one the
# PCH's optimisation options (-ffp-contract=fast) instead of the file's own, and the AVX-512
# clone (AVX-512F has fused multiply-add) then contracts: other last bits than a build without
# precompiled headers, measured as 176 vfmadd instructions in the object against none.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/cell_kernel.cpp PROPERTIES
  COMPILE_OPTIONS -ffp-contract=off SKIP_PRECOMPILE_HEADERS ON)
