# TRIBO-SPH: a LAMMPS plugin package for sliding friction and friction heat with SPH.
#
#   cmake -S . -B build -D LAMMPS_ROOT=<prefix made by tools/build-lammps.sh>
# or, against your own LAMMPS (2 Aug 2023 or later, built with PKG_PLUGIN):
#   cmake -S . -B build -D LAMMPS_SOURCE_DIR=<lammps>/src [-D LAMMPS_LIBRARY=<liblammps.so>]
cmake_minimum_required(VERSION 3.16)
project(tribosph VERSION 0.1.0 LANGUAGES CXX)    # CITATION.cff and CHANGELOG.md say the same

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are not allowed; use a build directory")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(LAMMPS_ROOT "" CACHE PATH "Install prefix of a LAMMPS built by tools/build-lammps.sh")
set(LAMMPS_SOURCE_DIR "" CACHE PATH "The src directory of the host LAMMPS")
set(LAMMPS_LIBRARY "" CACHE FILEPATH "The host's shared liblammps (needed for the tests)")
# settings that must match the host LAMMPS
option(BUILD_MPI "The host LAMMPS uses MPI (not the STUBS library)" ON)
option(BUILD_OMP "The host LAMMPS was built with OpenMP" ON)
set(LAMMPS_SIZES "smallbig" CACHE STRING "LAMMPS_SIZES of the host: smallbig, bigbig or smallsmall")
option(ENABLE_TESTING "Build the unit tests" ON)
# the pair loop runs on SIMD lanes; how wide depends on the instruction set compiled for
set(TRIBO_SPH_ARCH "native" CACHE STRING
    "Instruction set of the plugin: -march value (native: this machine's), or empty for the compiler's default")

# ASan and UBSan in the plugin and the tests; ctest preloads their runtimes where the host
# LAMMPS is not instrumented (unittest/CMakeLists.txt, README: Tests)
option(TRIBO_SPH_SANITIZE "Build the plugin and the tests with AddressSanitizer and UBSan" OFF)
if(TRIBO_SPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# a prefix from tools/build-lammps.sh decides everything (also when it changes between runs)
if(LAMMPS_ROOT)
  set(LAMMPS_SOURCE_DIR "${LAMMPS_ROOT}/share/lammps/src" CACHE PATH "" FORCE)
  set(LAMMPS_LIBRARY "${LAMMPS_ROOT}/lib/liblammps.so" CACHE FILEPATH "" FORCE)
  set(LAMMPS_BINARY "${LAMMPS_ROOT}/bin/lmp")
endif()
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/lammpsplugin.h")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR='${LAMMPS_SOURCE_DIR}' is not a LAMMPS src directory "
                      "with lammpsplugin.h; set LAMMPS_ROOT or LAMMPS_SOURCE_DIR")
endif()
file(STRINGS "${LAMMPS_SOURCE_DIR}/version.h" _lmpver REGEX "LAMMPS_VERSION")
message(STATUS "Host LAMMPS: ${_lmpver}")

string(TOUPPER "${LAMMPS_SIZES}" _sizes)
set(TRIBO_SPH_HOST_DEFINES "LAMMPS_${_sizes}")
if(BUILD_OMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  list(APPEND TRIBO_SPH_HOST_DEFINES "LAMMPS_OMP_COMPAT=4")
endif()
if(BUILD_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# the host's headers, definitions and MPI; symbols resolve against the host at load time
add_library(lammps_headers INTERFACE)
target_include_directories(lammps_headers INTERFACE "${LAMMPS_SOURCE_DIR}")
target_compile_definitions(lammps_headers INTERFACE ${TRIBO_SPH_HOST_DEFINES})
if(BUILD_MPI)
  target_link_libraries(lammps_headers INTERFACE MPI::MPI_CXX)
else()
  target_include_directories(lammps_headers INTERFACE "${LAMMPS_SOURCE_DIR}/STUBS")
endif()
if(BUILD_OMP)
  target_link_libraries(lammps_headers INTERFACE OpenMP::OpenMP_CXX)
endif()

file(GLOB TRIBO_SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/TRIBO-SPH/*.cpp)
# the OPENMP variants need a host built with the OPENMP package (its symbols come from there)
if(BUILD_OMP AND EXISTS "${LAMMPS_SOURCE_DIR}/OPENMP/thr_omp.h")
  set(_omp_default ON)
else()
  set(_omp_default OFF)
endif()
option(TRIBO_SPH_OPENMP "Build the /omp variants (the host must have the OPENMP package)" ${_omp_default})
if(TRIBO_SPH_OPENMP)
  file(GLOB _omp_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/TRIBO-SPH/OPENMP/*.cpp)
  list(APPEND TRIBO_SPH_SOURCES ${_omp_sources})
endif()

# fix tribo/halfspace transforms its grid with FFTW3's MPI interface, distributed over the
# ranks (Debian: libfftw3-dev libfftw3-mpi-dev); without it, or without MPI, the fix is not
# built and the plugin registers the other styles
find_path(FFTW3_INCLUDE_DIR fftw3-mpi.h)
find_library(FFTW3_LIBRARY fftw3)
find_library(FFTW3_MPI_LIBRARY fftw3_mpi)
if(BUILD_MPI AND FFTW3_INCLUDE_DIR AND FFTW3_LIBRARY AND FFTW3_MPI_LIBRARY)
  set(TRIBO_SPH_FFTW ON)
  message(STATUS "TRIBO-SPH: FFTW3 with MPI found (${FFTW3_MPI_LIBRARY}): fix tribo/halfspace is built")
else()
  set(TRIBO_SPH_FFTW OFF)
  list(REMOVE_ITEM TRIBO_SPH_SOURCES ${CMAKE_SOURCE_DIR}/src/TRIBO-SPH/fix_tribo_halfspace.cpp)
  message(WARNING "TRIBO-SPH: FFTW3's MPI interface (fftw3-mpi.h, libfftw3_mpi) or MPI not "
                  "found: fix tribo/halfspace is not built. Install it (Debian: libfftw3-dev "
                  "libfftw3-mpi-dev) for that style")
endif()

include(CheckCXXCompilerFlag)
set(TRIBO_SPH_SIMD_FLAGS "")
check_cxx_compiler_flag(-fopenmp-simd TRIBO_SPH_HAS_OPENMP_SIMD)
if(TRIBO_SPH_HAS_OPENMP_SIMD)
  list(APPEND TRIBO_SPH_SIMD_FLAGS -fopenmp-simd)
endif()
if(TRIBO_SPH_ARCH)
  check_cxx_compiler_flag(-march=${TRIBO_SPH_ARCH} TRIBO_SPH_HAS_ARCH_${TRIBO_SPH_ARCH})
  if(NOT TRIBO_SPH_HAS_ARCH_${TRIBO_SPH_ARCH})
    message(FATAL_ERROR "The compiler does not take -march=${TRIBO_SPH_ARCH}; set TRIBO_SPH_ARCH "
                        "to another value, or to an empty string for the compiler's default")
  endif()
  list(APPEND TRIBO_SPH_SIMD_FLAGS -march=${TRIBO_SPH_ARCH})
  # GCC keeps AVX-512 code to 256-bit vectors unless told; the pair loop is 15 % faster at 512
  check_cxx_compiler_flag(-mprefer-vector-width=512 TRIBO_SPH_HAS_VECTOR_WIDTH)
  if(TRIBO_SPH_HAS_VECTOR_WIDTH)
    list(APPEND TRIBO_SPH_SIMD_FLAGS -mprefer-vector-width=512)
  endif()
endif()
message(STATUS "TRIBO-SPH compile flags for the pair loop: ${TRIBO_SPH_SIMD_FLAGS}")
# with AVX-512 the pair loop runs on SIMD lanes (TRIBO_SPH_SIMD in tribo_sph_kernel.h)
include(CheckCXXSourceCompiles)
string(REPLACE ";" " " CMAKE_REQUIRED_FLAGS "${TRIBO_SPH_SIMD_FLAGS}")
unset(TRIBO_SPH_AVX512 CACHE)    # checked again at every configure: TRIBO_SPH_ARCH may change
check_cxx_source_compiles("#ifndef __AVX512F__\n#error scalar\n#endif\nint main() { return 0; }"
                          TRIBO_SPH_AVX512)
unset(CMAKE_REQUIRED_FLAGS)

# the instruction sets the plugin's code needs (from -march): the plugin refuses to register
# its styles on a CPU without them instead of dying with SIGILL (tribo_sph_cpu.cpp)
string(REPLACE ";" " " _simd_flags "${TRIBO_SPH_SIMD_FLAGS}")
separate_arguments(_simd_args UNIX_COMMAND "${_simd_flags}")
execute_process(COMMAND ${CMAKE_CXX_COMPILER} ${_simd_args} -dM -E -x c++ /dev/null
                OUTPUT_VARIABLE _macros ERROR_QUIET)
set(_isa "")
foreach(f AVX AVX2 FMA BMI BMI2 AVX512F AVX512CD AVX512DQ AVX512BW AVX512VL AVX512IFMA
          AVX512VBMI AVX512VBMI2 AVX512VNNI AVX512BITALG AVX512VPOPCNTDQ AVX512BF16)
  if(_macros MATCHES "#define __${f}__ 1")
    string(TOLOWER ${f} _name)
    list(APPEND _isa ${_name})
  endif()
endforeach()
string(REPLACE ";" "," TRIBO_SPH_REQUIRED_ISA "${_isa}")
message(STATUS "TRIBO-SPH needs these instruction sets: ${TRIBO_SPH_REQUIRED_ISA}")
# the check and the registration run before anything else: compiled for the generic target
set(_generic_sources ${CMAKE_SOURCE_DIR}/src/TRIBO-SPH/tribosphplugin.cpp
                     ${CMAKE_SOURCE_DIR}/src/TRIBO-SPH/tribo_sph_cpu.cpp)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(${_generic_sources} PROPERTIES COMPILE_OPTIONS "-march=x86-64;-mtune=generic")
endif()
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/TRIBO-SPH/tribosphplugin.cpp PROPERTIES
                            COMPILE_DEFINITIONS "TRIBO_SPH_REQUIRED_ISA=\"${TRIBO_SPH_REQUIRED_ISA}\"")

# the version and git commit that the plugin prints when it loads: a header that
# cmake/tribo_sph_version.cmake writes at configure time and again at every build, rewritten
# only when its text changes (a new commit, sources modified or not), so that a commit
# recompiles tribosphplugin.cpp alone, the only file that includes it
find_package(Git QUIET)
set(TRIBO_SPH_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
set(_version_args -D "SOURCE_DIR=${CMAKE_SOURCE_DIR}"
                  -D "OUTPUT=${TRIBO_SPH_GENERATED_DIR}/tribo_sph_version.h"
                  -D "VERSION=${PROJECT_VERSION}" -D "GIT_EXECUTABLE=${GIT_EXECUTABLE}"
                  -P ${CMAKE_SOURCE_DIR}/cmake/tribo_sph_version.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${_version_args})
add_custom_target(tribo_sph_version COMMAND ${CMAKE_COMMAND} ${_version_args}
                  BYPRODUCTS ${TRIBO_SPH_GENERATED_DIR}/tribo_sph_version.h VERBATIM)

function(add_tribosph_plugin target outname)
  add_library(${target} MODULE ${TRIBO_SPH_SOURCES})
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/src/TRIBO-SPH
                                               ${TRIBO_SPH_GENERATED_DIR})
  add_dependencies(${target} tribo_sph_version)
  if(TRIBO_SPH_OPENMP)
    target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/src/TRIBO-SPH/OPENMP
                                                 ${LAMMPS_SOURCE_DIR}/OPENMP)
    target_compile_definitions(${target} PRIVATE TRIBO_SPH_OPENMP)
  endif()
  target_link_libraries(${target} PRIVATE lammps_headers)
  if(TRIBO_SPH_FFTW)
    target_include_directories(${target} PRIVATE ${FFTW3_INCLUDE_DIR})
    target_link_libraries(${target} PRIVATE ${FFTW3_MPI_LIBRARY} ${FFTW3_LIBRARY})
    target_compile_definitions(${target} PRIVATE TRIBO_SPH_FFTW)
  endif()
  target_compile_options(${target} PRIVATE -Wall -Wextra ${TRIBO_SPH_SIMD_FLAGS})
  set_target_properties(${target} PROPERTIES PREFIX "" SUFFIX ".so" OUTPUT_NAME ${outname}
                                             LINK_FLAGS "-rdynamic")
endfunction()

# a name ending in plugin.so, so that LAMMPS_PLUGIN_PATH auto-loading finds it
add_tribosph_plugin(tribosphplugin tribosphplugin)
install(TARGETS tribosphplugin LIBRARY DESTINATION lib/lammps/plugins)
# and the potentials, the analysis package, the examples, the HTML manual and an env script for
# the prefix (cmake --install build --prefix P; cmake/TriboSPHInstall.cmake)
include(${CMAKE_SOURCE_DIR}/cmake/TriboSPHInstall.cmake)

if(ENABLE_TESTING)
  enable_testing()
  # the same plugin, compiled as if for another LAMMPS version: the load must refuse it
  add_tribosph_plugin(tribosph_wrongversion tribosph_wrongversion)
  target_compile_definitions(tribosph_wrongversion PRIVATE "TRIBO_SPH_BUILT_FOR=\"1 Jan 2000\"")
  # the same plugin on a CPU that lacks one of its instruction sets: the load must refuse it
  add_tribosph_plugin(tribosph_missingisa tribosph_missingisa)
  target_compile_definitions(tribosph_missingisa PRIVATE "TRIBO_SPH_PRETEND_MISSING=\"avx512f\"")
  # the same plugin with the scalar pair loop, so that the pair tests check both loops
  if(TRIBO_SPH_AVX512)
    add_tribosph_plugin(tribosph_scalar tribosph_scalar)
    target_compile_definitions(tribosph_scalar PRIVATE TRIBO_SPH_SIMD=0 TRIBO_SPH_SIMD_MIXED=0)
  endif()
  add_subdirectory(unittest)
endif()
add_subdirectory(bench)
