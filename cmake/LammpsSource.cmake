# Locate the LAMMPS source tree.  Either given with -DLAMMPS_SOURCE_DIR=<tree root>, or
# Debian's source package (LAMMPS 29 Sep 2021, update 2) unpacked by tools/fetch-lammps
# into a cache outside the build tree.
set(SDPH_CACHE_DIR "$ENV{HOME}/.cache/sdph" CACHE PATH "Where the LAMMPS source is cached")
if(DEFINED ENV{XDG_CACHE_HOME})
  set(SDPH_CACHE_DIR "$ENV{XDG_CACHE_HOME}/sdph" CACHE PATH "Where the LAMMPS source is cached" FORCE)
endif()

if(NOT LAMMPS_SOURCE_DIR)
  set(_sdph_marker ${SDPH_CACHE_DIR}/lammps-src)
  if(NOT EXISTS ${_sdph_marker}/src/version.h)
    message(STATUS "Fetching LAMMPS source with apt-get source into ${SDPH_CACHE_DIR}")
    execute_process(COMMAND ${CMAKE_CURRENT_LIST_DIR}/../tools/fetch-lammps ${SDPH_CACHE_DIR}
                    RESULT_VARIABLE _sdph_fetch_rc)
    if(NOT _sdph_fetch_rc EQUAL 0)
      message(FATAL_ERROR "Could not fetch the LAMMPS source (tools/fetch-lammps failed); "
                          "pass -DLAMMPS_SOURCE_DIR=<LAMMPS tree> instead")
    endif()
  endif()
  set(LAMMPS_SOURCE_DIR ${_sdph_marker} CACHE PATH "LAMMPS source tree (the folder holding src/ and cmake/)")
endif()

if(NOT EXISTS ${LAMMPS_SOURCE_DIR}/cmake/CMakeLists.txt OR NOT EXISTS ${LAMMPS_SOURCE_DIR}/src/version.h)
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not a LAMMPS source tree")
endif()
file(STRINGS ${LAMMPS_SOURCE_DIR}/src/version.h _sdph_lammps_version REGEX "LAMMPS_VERSION")
message(STATUS "LAMMPS source: ${LAMMPS_SOURCE_DIR} (${_sdph_lammps_version})")
