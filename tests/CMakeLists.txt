# GoogleTest suites, run by ctest.
#   tests/unit/*.cpp    LAMMPS-free physics (kernels, closures, drag, FVM ...)   -> sdph_unit_tests
#   tests/lammps/*.cpp  drive LAMMPS through its C++ API, one process           -> sdph_lammps_tests
#   tests/mpi/*.cpp     the same on 2 MPI ranks (mpirun -np 2), e.g. 1 vs 2 ranks -> sdph_mpi_tests
# Labels: unit, lammps, mpi, tools, regression (ctest -L NAME; one label per gtest-discovered test:
# gtest_discover_tests splits a list "a;b" into words and sets no label then).  Every test has a
# TIMEOUT (a hang fails); tools/bootstrap runs ctest with --no-tests=error (a label or -R that
# selects no test fails).
find_package(GTest REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
include(GoogleTest)

set(SDPH_TEST_WARNINGS -Wall -Wextra -Werror ${SDPH_SANITIZE_FLAGS})
# Per-test time limits (s), 3-80 times the slowest test of the group in a full ctest -j2 on
# the shared 2-core machine: unit 0.7 s, lammps 251 s (the fluidisation curve), mpi 220 s
# (the bubble scene on 2 ranks), tools 13 s.
set(SDPH_UNIT_TIMEOUT 60)
set(SDPH_LAMMPS_TIMEOUT 900)
set(SDPH_MPI_TIMEOUT 900)
set(SDPH_TOOLS_TIMEOUT 120)

file(GLOB SDPH_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
file(GLOB SDPH_LAMMPS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lammps/*.cpp)
file(GLOB SDPH_MPI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*.cpp)

# The LAMMPS-free physics units src/SDPH/sdph_*.cpp (they include no LAMMPS header) are
# compiled straight into the unit-test program.
file(GLOB SDPH_PHYSICS_SOURCES CONFIGURE_DEPENDS ${SDPH_PACKAGE_DIR}/sdph_*.cpp)

if(SDPH_UNIT_TEST_SOURCES)
  add_executable(sdph_unit_tests ${SDPH_UNIT_TEST_SOURCES} ${SDPH_PHYSICS_SOURCES})
  target_include_directories(sdph_unit_tests PRIVATE ${SDPH_PACKAGE_DIR})
  target_link_libraries(sdph_unit_tests PRIVATE GTest::gtest GTest::gtest_main)
  target_link_options(sdph_unit_tests PRIVATE ${SDPH_SANITIZE_FLAGS})
  # the kernel test compares the two-pair form with the scalar bit for bit (CMakeLists.txt)
  target_compile_options(sdph_unit_tests PRIVATE ${SDPH_TEST_WARNINGS} ${SDPH_MATH_FLAGS})
  set_target_properties(sdph_unit_tests PROPERTIES CXX_STANDARD 17)
  gtest_discover_tests(sdph_unit_tests TEST_PREFIX "unit."
                       PROPERTIES LABELS unit TIMEOUT ${SDPH_UNIT_TIMEOUT} DISCOVERY_TIMEOUT 60)
endif()

# src/SDPH/lammps_compat.h compiled against the configured LAMMPS tree with LAMMPS's include
# paths, but without building LAMMPS first: a compile-only check that holds while the style
# classes do not build on that tree yet (issue 19).
add_library(sdph_lammps_compat_check OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/compat/lammps_compat_check.cpp)
target_include_directories(sdph_lammps_compat_check PRIVATE
                           $<TARGET_PROPERTY:lammps,INCLUDE_DIRECTORIES>)
target_compile_definitions(sdph_lammps_compat_check PRIVATE
                           $<TARGET_PROPERTY:lammps,COMPILE_DEFINITIONS>)
target_link_libraries(sdph_lammps_compat_check PRIVATE MPI::MPI_CXX)
target_compile_options(sdph_lammps_compat_check PRIVATE ${SDPH_TEST_WARNINGS})
set_target_properties(sdph_lammps_compat_check PROPERTIES CXX_STANDARD 17)

add_library(sdph_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/lammps_fixture.cpp
                                     ${CMAKE_CURRENT_SOURCE_DIR}/support/mpi_main.cpp)
target_include_directories(sdph_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(sdph_test_support PUBLIC lammps GTest::gtest MPI::MPI_CXX)
target_link_options(sdph_test_support PUBLIC ${SDPH_SANITIZE_FLAGS})
target_compile_options(sdph_test_support PRIVATE ${SDPH_TEST_WARNINGS})
set_target_properties(sdph_test_support PROPERTIES CXX_STANDARD 17)
target_compile_definitions(sdph_test_support PUBLIC
  SDPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SDPH_LMP_BINARY="$<TARGET_FILE:lmp>")

if(SDPH_LAMMPS_TEST_SOURCES)
  add_executable(sdph_lammps_tests ${SDPH_LAMMPS_TEST_SOURCES})
  target_link_libraries(sdph_lammps_tests PRIVATE sdph_test_support)
  target_compile_options(sdph_lammps_tests PRIVATE ${SDPH_TEST_WARNINGS})
  set_target_properties(sdph_lammps_tests PROPERTIES CXX_STANDARD 17)
  # the 4-rank comparison (it starts mpirun itself) and the bubble scene's regression guard are
  # ctest entries of their own, below
  gtest_discover_tests(sdph_lammps_tests TEST_PREFIX "lammps."
                       TEST_FILTER "-FixFvmGasFourRanks.*:BubbleSceneRegression.*"
                       PROPERTIES LABELS lammps TIMEOUT ${SDPH_LAMMPS_TIMEOUT}
                       DISCOVERY_TIMEOUT 120)
  add_test(NAME mpi.test_fix_fvm_gas_four_ranks
           COMMAND sdph_lammps_tests --sdph-file=test_fix_fvm_gas_four_ranks)
  set_tests_properties(mpi.test_fix_fvm_gas_four_ranks PROPERTIES LABELS mpi PROCESSORS 4
                       TIMEOUT ${SDPH_MPI_TIMEOUT})
  # a pinned result, not a physics check: label regression (ctest -L regression, -LE regression)
  add_test(NAME regression.bubble_scene_res2
           COMMAND sdph_lammps_tests --gtest_filter=BubbleSceneRegression.*)
  set_tests_properties(regression.bubble_scene_res2 PROPERTIES LABELS "lammps;regression"
                       TIMEOUT ${SDPH_LAMMPS_TIMEOUT})
endif()

if(SDPH_MPI_TEST_SOURCES)
  add_executable(sdph_mpi_tests ${SDPH_MPI_TEST_SOURCES})
  target_link_libraries(sdph_mpi_tests PRIVATE sdph_test_support)
  target_compile_options(sdph_mpi_tests PRIVATE ${SDPH_TEST_WARNINGS})
  set_target_properties(sdph_mpi_tests PROPERTIES CXX_STANDARD 17)
  # One ctest entry per source file: its suites run on 2 ranks.
  foreach(src ${SDPH_MPI_TEST_SOURCES})
    get_filename_component(stem ${src} NAME_WE)
    add_test(NAME mpi.${stem}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
                     --allow-run-as-root $<TARGET_FILE:sdph_mpi_tests> --sdph-file=${stem})
    set_tests_properties(mpi.${stem} PROPERTIES LABELS mpi PROCESSORS 2
                          TIMEOUT ${SDPH_MPI_TIMEOUT})
  endforeach()
endif()

# Post-processing tools: Debian's python3, which has python3-numpy and python3-matplotlib
# (a python3 earlier in PATH, e.g. pyenv's, may lack them).
find_program(SDPH_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(SDPH_PYTHON NAMES python3)
set(Python3_EXECUTABLE ${SDPH_PYTHON})
if(SDPH_PYTHON)
  file(GLOB SDPH_TOOL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_*.py)
  foreach(script ${SDPH_TOOL_TESTS})
    get_filename_component(stem ${script} NAME_WE)
    add_test(NAME tools.${stem} COMMAND ${Python3_EXECUTABLE} ${script})
    set_tests_properties(tools.${stem} PROPERTIES LABELS tools TIMEOUT ${SDPH_TOOLS_TIMEOUT})
  endforeach()
endif()

# The mutation check of the input handling (tests/tools/mutate_inputs.py, issue 21): a fixed
# sample of mutated example inputs run briefly with the lmp binary; fails on a crash, hang,
# non-finite output or a failure without an ERROR line.  40 mutations on 1 rank, 10 on 2.
if(SDPH_PYTHON)
  add_test(NAME tools.mutation_sample_1rank
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/mutate_inputs.py
                   --lmp $<TARGET_FILE:lmp> --np 1 --sample 40 --seed 21 --timeout 60)
  add_test(NAME tools.mutation_sample_2ranks
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/mutate_inputs.py
                   --lmp $<TARGET_FILE:lmp> --np 2 --sample 10 --seed 22 --timeout 60)
  set_tests_properties(tools.mutation_sample_1rank PROPERTIES LABELS tools TIMEOUT 900)
  set_tests_properties(tools.mutation_sample_2ranks PROPERTIES LABELS tools TIMEOUT 900
                       PROCESSORS 2)
endif()
