# SPH-FAILURE: a LAMMPS plugin package (SPH solid mechanics with material failure)
#
# Default: build against the LAMMPS PyPI wheel found in the active Python
# (headers under site-packages/lammps/include/lammps, MPICH from the mpich wheel).
# Other LAMMPS installs: -DLAMMPS_HEADER_DIR=/path/to/lammps/src (or an installed
# include/lammps directory) and an MPI compiler wrapper of the same MPI that
# LAMMPS was built with (e.g. -DCMAKE_CXX_COMPILER=mpicxx); see README.md.
cmake_minimum_required(VERSION 3.16)
project(sphfailure VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "build type" FORCE)
endif()

option(SPHFAILURE_BUILD_TESTS "build the GoogleTest unit tests of the physics models" OFF)
# -march=native: about 10 % faster pair loops (bench/README.md), but the plugin
# then runs only on CPUs like the build machine's; off by default
option(SPHFAILURE_NATIVE "compile for the build machine's CPU (-march=native)" OFF)
# the pair loops in two variants, x86-64-v3 (AVX2, FMA) and baseline, chosen by the
# CPU at load time (GCC 11 or later on x86-64; bench/README.md has the gain)
option(SPHFAILURE_CLONES "pair loops also for AVX2/FMA, picked at load time" ON)
set(LAMMPS_HEADER_DIR "" CACHE PATH "directory with the LAMMPS headers (pair.h, fix.h, ...)")
set(LAMMPS_VERSION_STRING "" CACHE STRING
    "LAMMPS_VERSION of the target LAMMPS, e.g. '22 Jul 2025', when its headers do not say")
set(SPHFAILURE_MPI_ROOT "" CACHE PATH "prefix of the MPI library LAMMPS uses (include/ and lib/)")

find_package(Python3 COMPONENTS Interpreter)

# ---- physics models: no LAMMPS dependency, unit-testable alone -----------------
# An OBJECT library, not a static archive: a model file is referenced only by
# its registration line (sph_registry.h), and the linker would drop it from an
# archive.
file(GLOB SPH_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/SPH-FAILURE/sph_*.cpp)
# the C API is not part of the models themselves (below: its own shared library)
list(FILTER SPH_MODEL_SOURCES EXCLUDE REGEX "/sph_capi\\.cpp$")
add_library(sphmodels OBJECT ${SPH_MODEL_SOURCES})
target_include_directories(sphmodels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/SPH-FAILURE)
# Eigen (header only): fixed-size 3x3 eigen-decompositions of the stress
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(sphmodels PUBLIC Eigen3::Eigen)

# ---- C API of the models (sph_capi.h), for the Python package ------------------
# libsphfailure_models.so: kernel support, fragment defaults and columns, material
# files as the C++ parser reads them; no LAMMPS or MPI dependency.  Linked
# PRIVATE to sphmodels so that it works with sphmodels as a STATIC (PIC) or an
# OBJECT library.
add_library(sphmodels_capi SHARED ${CMAKE_CURRENT_SOURCE_DIR}/src/SPH-FAILURE/sph_capi.cpp)
target_link_libraries(sphmodels_capi PRIVATE sphmodels)
set_target_properties(sphmodels_capi PROPERTIES OUTPUT_NAME sphfailure_models)

# ---- locate LAMMPS headers ----------------------------------------------------
if(NOT LAMMPS_HEADER_DIR AND Python3_Interpreter_FOUND)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c "import importlib.util, os; s = importlib.util.find_spec('lammps'); print(os.path.join(os.path.dirname(s.origin), 'include', 'lammps'))"
    OUTPUT_VARIABLE _lmp_inc OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _lmp_rc ERROR_QUIET)
  if(_lmp_rc EQUAL 0 AND EXISTS "${_lmp_inc}/pair.h")
    set(LAMMPS_HEADER_DIR "${_lmp_inc}")
    set(_from_wheel TRUE)
  endif()
endif()
if(NOT LAMMPS_HEADER_DIR OR NOT EXISTS "${LAMMPS_HEADER_DIR}/pair.h")
  message(FATAL_ERROR "LAMMPS headers not found: install the LAMMPS wheel in this Python "
                      "(pip install \"lammps[mpi]==2025.7.22.4.0\") or set -DLAMMPS_HEADER_DIR")
endif()
message(STATUS "LAMMPS headers: ${LAMMPS_HEADER_DIR}")

# ---- LAMMPS version of those headers ------------------------------------------
# Oldest supported: 24 Mar 2022, the first release with the style-typed
# Comm::forward_comm()/reverse_comm() overloads and Neighbor::add_request()
# with NeighConst flags, which every SPH-FAILURE style uses (older headers have
# forward_comm_fix() etc. and NeighRequest data members, and fail to compile
# with ~100 errors).  The Modify::get_fix_by_id()/get_fix_by_style() accessors
# (27 Oct 2021) and Output::reset_dt() (around the turn of 2021/2022) are older.
set(SPHFAILURE_MIN_LAMMPS_DATE 20220324)
set(SPHFAILURE_MIN_LAMMPS_VERSION "24 Mar 2022")

# "22 Jul 2025" (LAMMPS_VERSION), "2025.7.22.4" (package version) or 20250722 -> 20250722;
# empty when the text is none of these
function(sphfailure_lammps_date text out)
  set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  set(_date "")
  string(STRIP "${text}" text)
  if(text MATCHES "^([0-9]?[0-9]) ([A-Z][a-z][a-z]) ([0-9][0-9][0-9][0-9])$")
    set(_d ${CMAKE_MATCH_1})
    set(_y ${CMAKE_MATCH_3})
    list(FIND _months "${CMAKE_MATCH_2}" _m)
    if(_m GREATER_EQUAL 0)
      math(EXPR _date "${_y} * 10000 + (${_m} + 1) * 100 + ${_d}")
    endif()
  elseif(text MATCHES "^([0-9][0-9][0-9][0-9])\\.([0-9]?[0-9])\\.([0-9]?[0-9])(\\.[0-9]+)*$")
    math(EXPR _date "${CMAKE_MATCH_1} * 10000 + ${CMAKE_MATCH_2} * 100 + ${CMAKE_MATCH_3}")
  elseif(text MATCHES "^[0-9][0-9][0-9][0-9][01][0-9][0-3][0-9]$")
    set(_date ${text})
  endif()
  set(${out} "${_date}" PARENT_SCOPE)
endfunction()

# the LAMMPS version of a header directory: version.h of a source tree, or the
# package files a LAMMPS install (or the wheel) puts beside include/lammps.
# Sets out_date (20250722, empty when not found), out_version ("22 Jul 2025",
# the LAMMPS_VERSION the plugin's registration record must carry) and out_from.
function(sphfailure_lammps_version dir out_date out_version out_from)
  set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  set(_text "")
  set(_from "")
  if(EXISTS "${dir}/version.h")
    file(STRINGS "${dir}/version.h" _line REGEX "define[ \t]+LAMMPS_VERSION[ \t]")
    if(_line MATCHES "\"([^\"]*)\"")
      set(_text "${CMAKE_MATCH_1}")
      set(_from "${dir}/version.h")
    endif()
  endif()
  get_filename_component(_prefix "${dir}/../.." ABSOLUTE)
  if(NOT _text)
    foreach(_f cmake/LAMMPS lib/cmake/LAMMPS lib64/cmake/LAMMPS share/cmake/LAMMPS)
      if(NOT _text AND EXISTS "${_prefix}/${_f}/LAMMPSConfigVersion.cmake")
        file(STRINGS "${_prefix}/${_f}/LAMMPSConfigVersion.cmake" _line
             REGEX "set\\(PACKAGE_VERSION ")
        if(_line MATCHES "\"([^\"]*)\"")
          set(_text "${CMAKE_MATCH_1}")
          set(_from "${_prefix}/${_f}/LAMMPSConfigVersion.cmake")
        endif()
      endif()
    endforeach()
  endif()
  if(NOT _text)
    foreach(_f pkgconfig lib/pkgconfig lib64/pkgconfig share/pkgconfig)
      if(NOT _text AND EXISTS "${_prefix}/${_f}/liblammps.pc")
        file(STRINGS "${_prefix}/${_f}/liblammps.pc" _line REGEX "^Version:")
        if(_line MATCHES "^Version:[ \t]*([^ \t]+)")
          set(_text "${CMAKE_MATCH_1}")
          set(_from "${_prefix}/${_f}/liblammps.pc")
        endif()
      endif()
    endforeach()
  endif()
  set(_date "")
  set(_version "")
  if(_text)
    sphfailure_lammps_date("${_text}" _date)
    if(NOT _date)
      message(FATAL_ERROR "Cannot read the LAMMPS version '${_text}' in ${_from}")
    endif()
    math(EXPR _y "${_date} / 10000")
    math(EXPR _m "(${_date} / 100) % 100 - 1")
    math(EXPR _d "${_date} % 100")
    list(GET _months ${_m} _mon)
    set(_version "${_d} ${_mon} ${_y}")
  endif()
  set(${out_date} "${_date}" PARENT_SCOPE)
  set(${out_version} "${_version}" PARENT_SCOPE)
  set(${out_from} "${_from}" PARENT_SCOPE)
endfunction()

sphfailure_lammps_version("${LAMMPS_HEADER_DIR}" _lmp_date _lmp_version _lmp_version_from)
if(NOT _lmp_date)
  if(NOT LAMMPS_VERSION_STRING)
    message(FATAL_ERROR "Cannot tell the LAMMPS version of the headers in ${LAMMPS_HEADER_DIR}: "
                        "no version.h there, and no LAMMPSConfigVersion.cmake or liblammps.pc "
                        "beside them. Give it as -DLAMMPS_VERSION_STRING=\"22 Jul 2025\" "
                        "(LAMMPS_VERSION in src/version.h of that LAMMPS, or 'lmp -h').")
  endif()
  sphfailure_lammps_date("${LAMMPS_VERSION_STRING}" _lmp_date)
  if(NOT _lmp_date)
    message(FATAL_ERROR "LAMMPS_VERSION_STRING='${LAMMPS_VERSION_STRING}' is not a LAMMPS "
                        "version; expected the form '22 Jul 2025'")
  endif()
  set(_lmp_version "${LAMMPS_VERSION_STRING}")
  set(_lmp_version_from "-DLAMMPS_VERSION_STRING")
elseif(LAMMPS_VERSION_STRING AND NOT LAMMPS_VERSION_STRING STREQUAL _lmp_version)
  message(WARNING "LAMMPS_VERSION_STRING='${LAMMPS_VERSION_STRING}' ignored: the headers "
                  "are LAMMPS ${_lmp_version} (${_lmp_version_from})")
endif()
message(STATUS "LAMMPS version: ${_lmp_version} (${_lmp_version_from})")
if(_lmp_date LESS SPHFAILURE_MIN_LAMMPS_DATE)
  message(FATAL_ERROR "LAMMPS ${_lmp_version} (${_lmp_version_from}) is too old for "
                      "SPH-FAILURE: it needs LAMMPS ${SPHFAILURE_MIN_LAMMPS_VERSION} or newer "
                      "(the style API of 2022: Comm::forward_comm(this), "
                      "Neighbor::add_request()). Build against a newer LAMMPS; the current "
                      "stable release is the safest choice (README.md, 'LAMMPS built from "
                      "source').")
endif()

# ---- MPI: must be the MPI that LAMMPS was built with ---------------------------
if(NOT SPHFAILURE_MPI_ROOT AND _from_wheel)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c "from importlib import metadata; import os; p=[f for f in metadata.files('mpich') if str(f).endswith('include/mpi.h')][0]; print(os.path.dirname(os.path.dirname(p.locate())))"
    OUTPUT_VARIABLE _mpi_root OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _mpi_rc ERROR_QUIET)
  if(_mpi_rc EQUAL 0)
    set(SPHFAILURE_MPI_ROOT "${_mpi_root}")
  endif()
endif()

file(GLOB SPH_STYLE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/SPH-FAILURE/pair_*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/SPH-FAILURE/fix_*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/SPH-FAILURE/compute_*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/SPH-FAILURE/sphfailureplugin.cpp)
add_library(sphfailureplugin MODULE ${SPH_STYLE_SOURCES})
set_target_properties(sphfailureplugin PROPERTIES PREFIX "" SUFFIX ".so")
target_include_directories(sphfailureplugin PRIVATE ${LAMMPS_HEADER_DIR})
target_compile_definitions(sphfailureplugin PRIVATE LAMMPS_SMALLBIG
                           LAMMPS_VERSION="${_lmp_version}")
target_link_libraries(sphfailureplugin PRIVATE sphmodels)
# sqrt without the errno branch in the pair loops (nothing here reads errno)
target_compile_options(sphfailureplugin PRIVATE -fno-math-errno)
# the 4-wide vectors of the 3-D CRKSPH pass never cross a call (always
# inlined); GCC would still note the AVX calling convention of the baseline clone
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(sphfailureplugin PRIVATE -Wno-psabi)
endif()
target_compile_options(sphmodels PRIVATE -fno-math-errno)
# OpenMP threads of pair sph/solid/omp and of fix sph/solid under package omp.  The plugin
# uses the OpenMP runtime LAMMPS itself loaded: the LAMMPS wheel bundles its
# own libgomp (lammps.libs/libgomp-*.so), which the plugin links by name, so
# that one process never holds two OpenMP runtimes; elsewhere the compiler's.
option(SPHFAILURE_OPENMP "OpenMP threads for the /omp styles" ON)
if(SPHFAILURE_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
  if(OpenMP_CXX_FOUND)
    target_compile_options(sphfailureplugin PRIVATE ${OpenMP_CXX_FLAGS})
    set(_omp_runtime "")
    if(_from_wheel)
      file(GLOB _omp_runtime "${LAMMPS_HEADER_DIR}/../../../lammps.libs/libgomp*.so*")
    endif()
    if(_omp_runtime)
      list(GET _omp_runtime 0 _omp_runtime)
      message(STATUS "OpenMP: ${OpenMP_CXX_FLAGS}, runtime of the LAMMPS wheel ${_omp_runtime}")
      target_link_libraries(sphfailureplugin PRIVATE "${_omp_runtime}")
      # LAMMPS has loaded it already; the path serves a plugin opened alone
      get_filename_component(_omp_dir "${_omp_runtime}" DIRECTORY)
      set_target_properties(sphfailureplugin PROPERTIES BUILD_RPATH "${_omp_dir}"
                            INSTALL_RPATH "$ORIGIN/../lammps.libs")
    else()
      message(STATUS "OpenMP: ${OpenMP_CXX_FLAGS}")
      target_link_libraries(sphfailureplugin PRIVATE OpenMP::OpenMP_CXX)
    endif()
  else()
    message(STATUS "OpenMP: not found; the /omp styles stop with an error")
  endif()
endif()
if(NOT SPHFAILURE_CLONES)
  target_compile_definitions(sphfailureplugin PRIVATE SPHFAILURE_NO_CLONES)
endif()
if(SPHFAILURE_NATIVE)
  target_compile_options(sphfailureplugin PRIVATE -march=native)
  target_compile_options(sphmodels PRIVATE -march=native)
endif()
if(SPHFAILURE_MPI_ROOT)
  message(STATUS "MPI: ${SPHFAILURE_MPI_ROOT}")
  target_include_directories(sphfailureplugin PRIVATE ${SPHFAILURE_MPI_ROOT}/include)
  # libmpi is already loaded by liblammps; the plugin resolves MPI symbols from it
else()
  # no MPI C++ bindings (LAMMPS uses none either): Open MPI's libmpi_cxx builds
  # MPI::COMM_WORLD when it is loaded, with an MPI call on its own communicator,
  # so that in a LAMMPS with another MPI the plugin would abort inside dlopen,
  # before its MPI check (sphfailureplugin.cpp) could say why
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(sphfailureplugin PRIVATE MPI::MPI_CXX)
endif()

if(SKBUILD)
  set(_dest sphfailure)
else()
  set(_dest lib/sphfailure)
endif()
install(TARGETS sphfailureplugin sphmodels_capi LIBRARY DESTINATION ${_dest})
# material files beside the plugin: pair_coeff finds them by name
install(DIRECTORY potentials/ DESTINATION ${_dest}/potentials)
# the examples' input scripts, which the builders of sphfailure.problems run
install(FILES examples/tensile_rod/in.tensile_rod examples/tensile_disk/in.tensile_disk
        examples/flyer_plate/in.flyer_plate DESTINATION ${_dest}/inputs)

if(SPHFAILURE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB SPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unittest/cpp/test_*.cpp)
  add_executable(test_sphmodels ${SPH_TEST_SOURCES})
  target_link_libraries(test_sphmodels PRIVATE sphmodels GTest::gtest GTest::gtest_main)
  # the documentation test reads doc/ of this source tree
  target_compile_definitions(test_sphmodels PRIVATE
                             SPHFAILURE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  include(GoogleTest)
  gtest_discover_tests(test_sphmodels)
endif()
