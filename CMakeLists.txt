# SDPH superbuild: LAMMPS (from source) with the SDPH package compiled in, plus the tests.
cmake_minimum_required(VERSION 3.18)
project(sdph CXX C)

include(cmake/LammpsSource.cmake)   # sets LAMMPS_SOURCE_DIR (the LAMMPS tree root)

option(SDPH_ENABLE_TESTS "Build the GoogleTest suite" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  message(STATUS "Using ccache: ${CCACHE_PROGRAM}")
endif()

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# LAMMPS configuration: the packages SDPH needs or is compared against.
set(BUILD_MPI ON CACHE BOOL "" FORCE)
set(BUILD_OMP OFF CACHE BOOL "")
set(LAMMPS_EXCEPTIONS ON CACHE BOOL "" FORCE)  # errors become catchable exceptions (tests)
set(PKG_GRANULAR ON CACHE BOOL "")
set(PKG_SPH ON CACHE BOOL "")
set(PKG_KSPACE ON CACHE BOOL "")
set(FFT FFTW3 CACHE STRING "")
set(WITH_JPEG OFF CACHE BOOL "")
set(WITH_PNG OFF CACHE BOOL "")
set(WITH_GZIP OFF CACHE BOOL "")
set(WITH_FFMPEG OFF CACHE BOOL "")
set(BUILD_DOC OFF CACHE BOOL "")

# Register SDPH's styles before LAMMPS generates its style headers (DESIGN.md).
set(SDPH_PACKAGE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/SDPH)
list(APPEND CMAKE_MODULE_PATH ${LAMMPS_SOURCE_DIR}/cmake/Modules)
include(StyleHeaderUtils)
RegisterStyles(${SDPH_PACKAGE_DIR})

add_subdirectory(${LAMMPS_SOURCE_DIR}/cmake lammps)

file(GLOB SDPH_SOURCES CONFIGURE_DEPENDS ${SDPH_PACKAGE_DIR}/*.cpp)
file(GLOB SDPH_HEADERS CONFIGURE_DEPENDS ${SDPH_PACKAGE_DIR}/*.h)
target_sources(lammps PRIVATE ${SDPH_SOURCES})
target_include_directories(lammps PUBLIC $<BUILD_INTERFACE:${SDPH_PACKAGE_DIR}>)
set_target_properties(lammps PROPERTIES CXX_STANDARD 17)
set_target_properties(lmp PROPERTIES CXX_STANDARD 17 RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# lmp's main() is ours: LAMMPS's aborts on a per-rank error without flushing the message
# (exceptions on); src/lmp_main.cpp says how it differs.
set(SDPH_LMP_MAIN ${CMAKE_CURRENT_SOURCE_DIR}/src/lmp_main.cpp)
set_property(TARGET lmp PROPERTY SOURCES ${SDPH_LMP_MAIN})
# Our code is warning-free; LAMMPS's own sources keep LAMMPS's flags.  The properties must
# be set in the scope of the directory that defines the lammps target (TARGET_DIRECTORY,
# CMake 3.18): set in this directory's scope alone they never reach its compile lines.
# SDPH_SANITIZE (tools/bootstrap sanitize): our sources, lmp's main and the tests with
# AddressSanitizer and UBSan; LAMMPS's own sources are left as they are.
option(SDPH_SANITIZE "Build SDPH's sources and the tests with -fsanitize=address,undefined" OFF)
# -fno-math-errno: std::sqrt is the bare instruction, without the branch to the library call
# that would set errno for a negative argument (nothing here reads errno after a math
# function); the results are the same bits, the pair 1-2 % faster (bench/README.md).
# -ffp-contract=off: no a * b + c fused where the target has FMA (GCC fuses by default in
# its GNU modes, on aarch64 or with -march=native), so that the pair's two-pairs-at-a-time
# loops (sdph_lanes.h) give the pair-by-pair loops' bits by rule, not by the compiler fusing
# both alike (GCC 12 with -march=native did, in the kernel test); a no-op on baseline
# x86-64, which has no FMA (lmp byte-identical with and without it)
set(SDPH_WARNINGS "-Wall;-Wextra;-Werror")
set(SDPH_MATH_FLAGS "-fno-math-errno;-ffp-contract=off")
set(SDPH_SANITIZE_FLAGS "")
if(SDPH_SANITIZE)
  set(SDPH_SANITIZE_FLAGS
      "-fsanitize=address,undefined;-fno-sanitize-recover=undefined;-fno-omit-frame-pointer;-g")
  target_link_options(lmp PRIVATE ${SDPH_SANITIZE_FLAGS})
endif()
set_source_files_properties(${SDPH_SOURCES} ${SDPH_LMP_MAIN} TARGET_DIRECTORY lammps
                            PROPERTIES COMPILE_OPTIONS "${SDPH_WARNINGS};${SDPH_MATH_FLAGS};${SDPH_SANITIZE_FLAGS}")

if(SDPH_ENABLE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
