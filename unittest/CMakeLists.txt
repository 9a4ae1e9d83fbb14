# TRIBO-SPH tests: GoogleTest executables driven by ctest, linked to the host's liblammps;
# the tests load the plugin in-process with 'plugin load'.

find_package(GTest REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
if(NOT LAMMPS_LIBRARY OR NOT EXISTS "${LAMMPS_LIBRARY}")
  message(FATAL_ERROR "The tests need the host's shared liblammps: set LAMMPS_LIBRARY or LAMMPS_ROOT")
endif()

find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec)
set(MPIEXEC_FLAGS --oversubscribe)
# mpirun refuses root unless told; CI runs as root
execute_process(COMMAND id -u OUTPUT_VARIABLE _uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(_uid STREQUAL "0")
  list(APPEND MPIEXEC_FLAGS --allow-run-as-root)
endif()

add_library(tribo_test_main STATIC test_main.cpp)
target_link_libraries(tribo_test_main PUBLIC GTest::gtest MPI::MPI_CXX)

set(TEST_ENV "OMP_NUM_THREADS=1;OMPI_MCA_rmaps_base_oversubscribe=1;LAMMPS_POTENTIALS=${CMAKE_SOURCE_DIR}/potentials")
# the tests load the plugin under test themselves: LAMMPS must not auto-load another one from
# the caller's LAMMPS_PLUGIN_PATH (which build/env.sh sets for one's own runs)
set(TEST_ENV_MOD "LAMMPS_PLUGIN_PATH=unset:")

# TRIBO_SPH_SANITIZE: the test executables are linked with the ASan and UBSan runtimes, but the
# stock lmp is not: the tests that run it get a wrapper that preloads them into lmp only (so
# that python and mpirun, not instrumented either, do not report their own leaks)
set(TEST_LMP ${LAMMPS_BINARY})
if(TRIBO_SPH_SANITIZE)
  set(SANITIZER_PRELOAD "")
  foreach(_lib libasan.so libubsan.so)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${_lib}
                    OUTPUT_VARIABLE _so OUTPUT_STRIP_TRAILING_WHITESPACE)
    get_filename_component(_so "${_so}" REALPATH)
    if(NOT EXISTS "${_so}")
      message(FATAL_ERROR "TRIBO_SPH_SANITIZE: ${CMAKE_CXX_COMPILER} has no ${_lib}")
    endif()
    list(APPEND SANITIZER_PRELOAD ${_so})
  endforeach()
  string(REPLACE ";" ":" SANITIZER_PRELOAD "${SANITIZER_PRELOAD}")
  set(SANITIZER_ENV
      # fast_unwind_on_malloc=0: complete allocation stacks through Open MPI (no frame
      # pointers) for the suppressions
      "ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:fast_unwind_on_malloc=0"
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer.supp:print_suppressions=0"
      "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
  if(LAMMPS_BINARY)
    set(_wrapper ${CMAKE_CURRENT_BINARY_DIR}/sanitize/lmp-sanitize)
    file(WRITE ${_wrapper} "#!/bin/sh\n# ${LAMMPS_BINARY} with the sanitizer runtimes preloaded\n"
                           "LD_PRELOAD=${SANITIZER_PRELOAD} exec ${LAMMPS_BINARY} \"$@\"\n")
    file(COPY ${_wrapper} DESTINATION ${CMAKE_CURRENT_BINARY_DIR}
         FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                          WORLD_READ WORLD_EXECUTE)
    set(TEST_LMP ${CMAKE_CURRENT_BINARY_DIR}/lmp-sanitize)
  endif()
endif()

# add_tribo_test(name RANKS 1 2 SOURCES ...): GoogleTest executables, label cpp (the suite that
# tools/run-sanitized.sh runs under the sanitizers)
# add_tribo_test(name [OWNMAIN] RANKS 1 2 SOURCES ... [ARGS ...] [SUFFIX s ENV var=value ...])
# (SUFFIX names a second set of tests of the same executable, run with ENV added)
function(add_tribo_test name)
  cmake_parse_arguments(T "OWNMAIN" "SUFFIX" "RANKS;SOURCES;ARGS;ENV" ${ARGN})
  if(NOT TARGET ${name})
    add_executable(${name} ${T_SOURCES})
    if(T_OWNMAIN)
      target_link_libraries(${name} PRIVATE GTest::gtest MPI::MPI_CXX)
    else()
      target_link_libraries(${name} PRIVATE tribo_test_main)
    endif()
    target_link_libraries(${name} PRIVATE lammps_headers "${LAMMPS_LIBRARY}" yaml-cpp Eigen3::Eigen)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                             ${CMAKE_SOURCE_DIR}/src/TRIBO-SPH)
  target_compile_definitions(${name} PRIVATE
    "TRIBO_SPH_PLUGIN=\"$<TARGET_FILE:tribosphplugin>\""
    "TRIBO_SPH_WRONG_VERSION_PLUGIN=\"$<TARGET_FILE:tribosph_wrongversion>\""
    "TRIBO_SPH_MISSING_ISA_PLUGIN=\"$<TARGET_FILE:tribosph_missingisa>\""
    "TRIBO_SPH_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\""
    "TRIBO_SPH_TEST_DATA=\"${CMAKE_CURRENT_SOURCE_DIR}\"")
    add_dependencies(${name} tribosphplugin)
    # the plugins that refuse to load are test_plugin's alone
    if(name STREQUAL "test_plugin")
      add_dependencies(${name} tribosph_wrongversion tribosph_missingisa)
    endif()
  endif()
  set(tname ${name})
  if(T_ARGS)
    list(GET T_ARGS -1 _last)
    if(_last MATCHES "\\.yaml$")
      get_filename_component(_stem ${_last} NAME_WE)
      set(tname ${name}_${_stem})
    endif()
  endif()
  set(tname ${tname}${T_SUFFIX})
  if(NOT T_RANKS)
    set(T_RANKS 1)
  endif()
  foreach(n ${T_RANKS})
    if(n EQUAL 1)
      set(_t ${tname})
      add_test(NAME ${_t} COMMAND ${name} ${T_ARGS})
    else()
      set(_t ${tname}_np${n})
      add_test(NAME ${_t}
               COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_FLAGS} -np ${n} $<TARGET_FILE:${name}> ${T_ARGS})
    endif()
    # the runs of one executable write the same scratch files (tables, restart files) in
    # this directory: under ctest -j they must not run at the same time
    set_tests_properties(${_t} PROPERTIES ENVIRONMENT "${TEST_ENV};${T_ENV}"
                         ENVIRONMENT_MODIFICATION "${TEST_ENV_MOD}" LABELS cpp
                         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} RESOURCE_LOCK ${name})
  endforeach()
endfunction()

add_tribo_test(test_kernel SOURCES test_kernel.cpp)
add_tribo_test(test_contact_physics SOURCES test_contact_physics.cpp)
add_tribo_test(test_plugin SOURCES test_plugin.cpp ${CMAKE_SOURCE_DIR}/src/TRIBO-SPH/tribo_sph_cpu.cpp
               ARGS --gtest_filter=-PluginMismatch.*)
# in a process of its own: newer LAMMPS versions keep plugins loaded across instances
set_source_files_properties(test_plugin.cpp PROPERTIES
                            COMPILE_DEFINITIONS "TRIBO_SPH_REQUIRED_ISA=\"${TRIBO_SPH_REQUIRED_ISA}\"")
add_test(NAME test_plugin_mismatch COMMAND test_plugin --gtest_filter=PluginMismatch.*)
set_tests_properties(test_plugin_mismatch PROPERTIES ENVIRONMENT "${TEST_ENV}"
                     ENVIRONMENT_MODIFICATION "${TEST_ENV_MOD}" LABELS cpp
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_tribo_test(test_pair_tribo_sph RANKS 1 2 4 SOURCES test_pair_tribo_sph.cpp)
add_tribo_test(test_fix_tribo_sph RANKS 1 2 4 SOURCES test_fix_tribo_sph.cpp)
add_tribo_test(test_fix_tribo_heat RANKS 1 2 4 SOURCES test_fix_tribo_heat.cpp)
add_tribo_test(test_bad_input SOURCES test_bad_input.cpp)
add_tribo_test(test_hostile_input RANKS 1 2 SOURCES test_hostile_input.cpp)
add_tribo_test(test_second_law RANKS 1 2 SOURCES test_second_law.cpp)
add_tribo_test(test_pair_tribo_contact RANKS 1 2 4 8 SOURCES test_pair_tribo_contact.cpp)
add_tribo_test(test_fix_tribo_source RANKS 1 2 SOURCES test_fix_tribo_source.cpp)
if(TRIBO_SPH_FFTW)
  add_tribo_test(test_fix_tribo_halfspace RANKS 1 2 3 8 SOURCES test_fix_tribo_halfspace.cpp)
endif()
add_tribo_test(test_correction RANKS 1 2 SOURCES test_correction.cpp)
add_tribo_test(test_defects RANKS 1 2 SOURCES test_defects.cpp
               ${CMAKE_SOURCE_DIR}/src/TRIBO-SPH/tribo_thermal_table.cpp
               ${CMAKE_SOURCE_DIR}/src/TRIBO-SPH/tribo_table_reader.cpp)
add_tribo_test(test_plasticity RANKS 1 2 SOURCES test_plasticity.cpp
               ${CMAKE_SOURCE_DIR}/src/TRIBO-SPH/tribo_elastic_table.cpp
               ${CMAKE_SOURCE_DIR}/src/TRIBO-SPH/tribo_thermal_table.cpp
               ${CMAKE_SOURCE_DIR}/src/TRIBO-SPH/tribo_table_reader.cpp)

# one ctest per YAML file; regenerate a file's references with: test_yaml_styles -g file.yaml
# (on 4 and 8 ranks too, oversubscribed: subdomains with a few atoms, or none, and ghosts of
# ghosts' owners; the pair, the contact, the hub and the heat decomposed as a cluster would)
file(GLOB STYLE_YAMLS ${CMAKE_CURRENT_SOURCE_DIR}/force-styles/*.yaml)
foreach(y ${STYLE_YAMLS})
  add_tribo_test(test_yaml_styles OWNMAIN RANKS 1 2 4 8 SOURCES test_yaml_styles.cpp ARGS ${y})
endforeach()
add_tribo_test(test_tribology RANKS 1 2 SOURCES test_tribology.cpp)

# the YAML references again through the OPENMP variants, with 2 threads
if(BUILD_OMP)
  foreach(y ${STYLE_YAMLS})
    add_tribo_test(test_yaml_styles OWNMAIN ARGS ${y} SUFFIX _omp ENV "TRIBO_SPH_TEST_OMP=2")
  endforeach()
endif()

# the pair tests again against the scalar pair loop, where the plugin's is the SIMD one
if(TARGET tribosph_scalar)
  add_dependencies(test_pair_tribo_sph tribosph_scalar)
  set(_scalar SUFFIX _scalar ENV "TRIBO_SPH_TEST_PLUGIN=$<TARGET_FILE:tribosph_scalar>")
  add_tribo_test(test_pair_tribo_sph ${_scalar})
  foreach(y ${STYLE_YAMLS})
    add_tribo_test(test_yaml_styles OWNMAIN ARGS ${y} ${_scalar})
  endforeach()
endif()

# the host LAMMPS itself (only when it came from tools/build-lammps.sh, which gives LAMMPS_ROOT)
if(LAMMPS_BINARY)
  string(REGEX REPLACE ".*\"(.*)\".*" "\\1" _version "${_lmpver}")
  add_test(NAME test_host COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_host.sh ${LAMMPS_BINARY}
                                  $<TARGET_FILE_DIR:tribosphplugin> "${_version}")
endif()

# tools/debian-mirror.sh (the archive build-lammps.sh fetches from) on apt configurations of its own
add_test(NAME test_debian_mirror COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_debian_mirror.sh
                                         ${CMAKE_SOURCE_DIR}/tools/debian-mirror.sh)

# the plugin's sources, syntax only, against the headers of the newest LAMMPS (Debian
# unstable's source package, fetched once into the cache of tools/build-lammps.sh: the network
# on the first run), without building it: an API change there fails here, not at the release
if(BUILD_MPI AND BUILD_OMP)
  add_test(NAME lammps_newest_headers
           COMMAND bash ${CMAKE_SOURCE_DIR}/tools/check-lammps-headers.sh unstable)
  set_tests_properties(lammps_newest_headers PROPERTIES LABELS network TIMEOUT 900
    ENVIRONMENT "CXX=${CMAKE_CXX_COMPILER};TRIBO_SPH_ARCH=${TRIBO_SPH_ARCH};LAMMPS_SIZES=${LAMMPS_SIZES}")
endif()

# the Python tests import the analysis package python/tribo_sph (Debian's Python: numpy,
# scipy, matplotlib)
set(PYTHON_TEST_ENV "MPLBACKEND=Agg;PYTHONPATH=${CMAKE_SOURCE_DIR}/python")

# the friction-iron analysis
if(EXISTS /usr/bin/python3)
  add_test(NAME test_analysis COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_analysis.py)
  set_tests_properties(test_analysis PROPERTIES ENVIRONMENT "${PYTHON_TEST_ENV}")
  # the Hertz analysis of examples/contact-mechanics on synthetic pressures
  add_test(NAME test_hertz COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_hertz.py)
  set_tests_properties(test_hertz PROPERTIES ENVIRONMENT "${PYTHON_TEST_ENV}")
endif()

# the closed forms the checks compare with: Jaeger's moving band source, and the thermally
# activated Prandtl-Tomlinson friction of Sang, Dube and Grant (with a Langevin reference);
# the generator of rough faces against the spectrum and rms it was asked for; the tools of
# examples/halfspace/in.kappa (Westergaard, the faces, the rms gradient)
if(EXISTS /usr/bin/python3)
  foreach(_t test_jaeger test_thermal_pt test_rough test_kappa)
    add_test(NAME ${_t} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${_t}.py)
    set_tests_properties(${_t} PROPERTIES TIMEOUT 300 ENVIRONMENT "${PYTHON_TEST_ENV}")
  endforeach()
endif()

# the paper's scene (the study's archived Case 2) against its rigid-column reduction (1 s)
if(EXISTS /usr/bin/python3)
  add_test(NAME test_rigid_column COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_rigid_column.py)
  set_tests_properties(test_rigid_column PROPERTIES TIMEOUT 60 ENVIRONMENT "${PYTHON_TEST_ENV}")
endif()

# the scene tests: python scripts that run the stock lmp with the plugin,
# add_scene_test(name timeout)
function(add_scene_test name timeout)
  if(NOT (LAMMPS_BINARY AND EXISTS /usr/bin/python3))
    return()
  endif()
  add_test(NAME ${name} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py
                                ${TEST_LMP} $<TARGET_FILE_DIR:tribosphplugin>
                                ${CMAKE_SOURCE_DIR}/potentials)
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} ENVIRONMENT "${PYTHON_TEST_ENV}")
endfunction()

# the moving band source against Jaeger's solution, two resolutions on 2 ranks (about 5 s)
add_scene_test(test_jaeger_scene 300)
# thermally activated Prandtl-Tomlinson friction (nanometre tips, Langevin noise) against the
# law of Sang, Dube and Grant, two speeds and an athermal reference, 1 rank (about 60 s)
add_scene_test(test_thermal_pt_scene 600)
# the paper's scene, quick variant, on 2 ranks (about 40 s here)
add_scene_test(test_scene_quick 900)
# the main job's mode (rigid bodies) against SPH solids on the quick scene, 2 ranks
add_scene_test(test_scene_rigid 900)
# the friction-contact scene, quick variant, on 2 ranks (about 12 s here)
add_scene_test(test_contact_quick 600)
# the friction-rough scene, quick variant, at two loads on 2 ranks (about 30 s here)
add_scene_test(test_rough_quick 600)
# the friction-rough scene on 4 and 8 ranks (and balance shift) against 1 rank, to 1e-10 (20 s)
add_scene_test(test_rough_ranks 600)
# the friction-rough slide in three jobs chained over restart files against one run (10 s)
add_scene_test(test_rough_restart 600)
# Hertz's line and point contact, Tabor's hardness and a flat-on-flat shear through pair
# tribo/contact and SPH solids, on 2 ranks (about 70 s)
add_scene_test(test_contact_mechanics 300)
# fix tribo/halfspace beneath SPH layers: a sinusoidal pressure and Hertz's line contact on a
# thin layer against closed forms, with their held-base controls, 2 ranks (about 40 s)
if(TRIBO_SPH_FFTW)
  add_scene_test(test_halfspace_scene 300)
endif()
# pair tribo/sph correction gradient: conduction at a free surface and a small cube's stiffness
# against closed forms (50 s)
add_scene_test(test_correction_scene 300)
# J2 plasticity on homogeneous deformations of a periodic lattice against closed forms (40 s)
add_scene_test(test_plasticity_scene 300)
# the Taylor test against a measured 4340 steel rod (House et al. 1995), 1 rank (about 3 s)
add_scene_test(test_taylor_measured 300)
# a kill while a restart file is written: run-study resumes from the complete one (1 rank)
add_scene_test(test_resume_truncated 900)
# hard cases of the scene: the paper's dt, V = 200 m/s, a hot slider, lift-off, the contact
# across sub-domains (1 and 2 ranks)
add_scene_test(test_hard_cases 900)

# TRIBO_SPH_SANITIZE: any sanitizer report fails the test; leaks that are not ours are
# suppressed in sanitizer.supp (one comment per entry)
if(TRIBO_SPH_SANITIZE)
  get_property(_tests DIRECTORY PROPERTY TESTS)
  foreach(_t ${_tests})
    set_property(TEST ${_t} APPEND PROPERTY ENVIRONMENT ${SANITIZER_ENV})
  endforeach()
  # test_host checks the stock lmp itself (its libraries), and loads the plugin into it
  if(TEST test_host)
    set_property(TEST test_host APPEND PROPERTY ENVIRONMENT "LD_PRELOAD=${SANITIZER_PRELOAD}")
  endif()
endif()

# The install and the version (test_install.sh, test_version.sh; label install).
# test_install: cmake --install of this build tree into a temporary prefix, then
# examples/heat-conduction run from a copy outside the checkout with nothing but the installed
# env script (env -i), its paths checked to point into the prefix, and Debian's python3 importing
# tribo_sph from there.  test_version: the version line at plugin load (screen and log, once on
# 2 ranks, also from a refused plugin), CITATION.cff and CHANGELOG.md at PROJECT_VERSION.
# Under TRIBO_SPH_SANITIZE the sanitizer runtimes go to the lmp runs only.
if(TRIBO_SPH_ENV_LMP)
  set(_lmp_env "")
  if(TRIBO_SPH_SANITIZE)
    string(REPLACE ";" " " _lmp_env "LD_PRELOAD=${SANITIZER_PRELOAD};${SANITIZER_ENV}")
  endif()
  if(EXISTS /usr/bin/python3)
    add_test(NAME test_install
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_COMMAND}
                     ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${TRIBO_SPH_DOC_HTML})
    set_tests_properties(test_install PROPERTIES TIMEOUT 300 LABELS install
                         ENVIRONMENT "TRIBO_SPH_TEST_LMP_ENV=${_lmp_env}")
  endif()
  set(_np2 "")
  if(BUILD_MPI AND MPIEXEC_EXECUTABLE)
    set(_np2 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_FLAGS})
  endif()
  add_test(NAME test_version
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_version.sh ${TRIBO_SPH_ENV_LMP}
                   $<TARGET_FILE:tribosphplugin> $<TARGET_FILE:tribosph_wrongversion>
                   ${PROJECT_VERSION} ${CMAKE_SOURCE_DIR} ${_np2})
  set_tests_properties(test_version PROPERTIES TIMEOUT 120 LABELS install
                       ENVIRONMENT "${TEST_ENV};TRIBO_SPH_TEST_LMP_ENV=${_lmp_env}")
endif()

# every LAMMPS block of doc/*.rst and README.md runs (test_doc_inputs.py: a complete input as
# it is with short runs, a fragment inside a small scene that the harness supplies, a syntax
# template against the plugin's styles; skips marked in the page; about 15 s on 2 cores).
# Defined after the sanitizer block above, so it takes that block's settings here.
add_scene_test(test_doc_inputs 300)
if(TEST test_doc_inputs AND TRIBO_SPH_SANITIZE)
  # lmp under the sanitizers takes about 12 s a run here: some 35 runs on 2 workers
  set_property(TEST test_doc_inputs APPEND PROPERTY ENVIRONMENT ${SANITIZER_ENV})
  set_tests_properties(test_doc_inputs PROPERTIES TIMEOUT 900)
endif()

# The HTML manual in a real browser (tools/test-manual.sh; label doc): tools/build-doc.sh
# builds it into TRIBO_SPH_DOC_HTML (default build/doc/html, where cmake --install finds it;
# Sphinx with warnings as errors), tools/check-manual.py --self-test shows that the checker
# finds planted defects (a missing image, a broken link, ...), then every page opens in
# headless Chromium over http and as file://: no console error, every image decoded, every
# internal link and anchor resolves, the math typeset by MathJax, no request to the network.
# About 2 min on 2 cores; needs python3-sphinx, python3-myst-parser, libjs-mathjax and chromium
# (tools/setup.sh installs them) and fails without them.
if(NOT TRIBO_SPH_DOC_HTML)
  set(TRIBO_SPH_DOC_HTML ${CMAKE_BINARY_DIR}/doc/html)
endif()
add_test(NAME test_manual
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/test-manual.sh ${TRIBO_SPH_DOC_HTML})
set_tests_properties(test_manual PROPERTIES TIMEOUT 1200 LABELS doc)
