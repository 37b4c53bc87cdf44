cmake_minimum_required(VERSION 3.16)
project(riemannsph CXX)

# LAMMPS_SOURCE_DIR: the LAMMPS src/ directory (headers); LAMMPS_LIBRARY: its liblammps.so
set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS src/ directory")
set(LAMMPS_LIBRARY "" CACHE FILEPATH "liblammps.so to link against (optional)")
set(LAMMPS_SIZES "smallbig" CACHE STRING "LAMMPS integer sizes (must match the library)")
option(RSPH_NATIVE "compile with -march=native" ON)
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/lammps.h")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR must point to a LAMMPS src/ directory (lammps.h not found in '${LAMMPS_SOURCE_DIR}')")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(MPI_CXX_SKIP_MPICXX TRUE)
find_package(MPI REQUIRED COMPONENTS CXX)
string(TOUPPER ${LAMMPS_SIZES} SIZES)

file(GLOB RSPH_SOURCES ${CMAKE_SOURCE_DIR}/src/USER-RIEMANNSPH/*.cpp)

function(rsph_plugin name)
  add_library(${name} MODULE ${RSPH_SOURCES})
  target_include_directories(${name} PRIVATE ${LAMMPS_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src/USER-RIEMANNSPH)
  target_compile_definitions(${name} PRIVATE LAMMPS_${SIZES})
  target_link_libraries(${name} PRIVATE MPI::MPI_CXX)
  set_target_properties(${name} PROPERTIES PREFIX "" SUFFIX ".so"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  # atom_style rsph lives in atom->avec_map past plugin_clear(): never unload
  target_link_options(${name} PRIVATE "LINKER:-z,nodelete")
  # sqrt without the errno branch (nothing here reads errno)
  target_compile_options(${name} PRIVATE -fno-math-errno)
  if(RSPH_NATIVE)
    target_compile_options(${name} PRIVATE -march=native)
  endif()
  if(LAMMPS_LIBRARY)
    target_link_libraries(${name} PRIVATE ${LAMMPS_LIBRARY})
    target_link_options(${name} PRIVATE "LINKER:--no-undefined")
  endif()
endfunction()

rsph_plugin(riemannsphplugin)
# a copy that claims another LAMMPS version, for the version-mismatch test
rsph_plugin(rsph_mismatch_test)
target_compile_definitions(rsph_mismatch_test PRIVATE RSPH_BUILT_FOR_LAMMPS_VERSION="1 Jan 2000")

# C++ unit tests of the header-only physics pieces
enable_testing()
find_package(GTest)
find_package(Eigen3 3.3 NO_MODULE)
if(GTest_FOUND AND Eigen3_FOUND)
  add_executable(test_physics tests/unit/test_physics.cpp)
  target_include_directories(test_physics PRIVATE ${CMAKE_SOURCE_DIR}/src/USER-RIEMANNSPH)
  target_link_libraries(test_physics PRIVATE GTest::gtest_main Eigen3::Eigen)
  add_test(NAME physics COMMAND test_physics)
endif()
