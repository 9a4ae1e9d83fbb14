# What cmake --install build --prefix P installs besides the plugin (P/lib/lammps/plugins):
#   P/share/tribo-sph/potentials   the tables (LAMMPS_POTENTIALS)
#   P/share/tribo-sph/python       the analysis package tribo_sph (PYTHONPATH): pure Python, so
#                                  one directory serves every python3 version; a site-packages
#                                  directory would tie it to one (lib/python3.11/...), and Debian's
#                                  python3 searches none under an arbitrary prefix anyway
#   P/share/tribo-sph/examples     the examples, without the outputs of runs (as in .gitignore)
#   P/share/tribo-sph/env.sh       sets LMP, LAMMPS_PLUGIN_PATH, LAMMPS_POTENTIALS, PYTHONPATH and
#                                  OMP_NUM_THREADS for P (written at install time, for P)
#   P/share/doc/tribo-sph          README.md, CHANGELOG.md, CITATION.cff, and html/: the manual
#                                  of tools/build-doc.sh, when it was built
set(TRIBO_SPH_DATADIR share/tribo-sph)
set(TRIBO_SPH_DOCDIR share/doc/tribo-sph)

install(DIRECTORY ${CMAKE_SOURCE_DIR}/potentials/ DESTINATION ${TRIBO_SPH_DATADIR}/potentials
        USE_SOURCE_PERMISSIONS PATTERN __pycache__ EXCLUDE PATTERN "*.pyc" EXCLUDE)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/python/tribo_sph DESTINATION ${TRIBO_SPH_DATADIR}/python
        PATTERN __pycache__ EXCLUDE PATTERN "*.pyc" EXCLUDE)
# the examples' inputs, logs, references, scripts and READMEs; what their runs write is left out
# (the patterns of .gitignore, and the log.lammps of a run in place)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/examples/ DESTINATION ${TRIBO_SPH_DATADIR}/examples
        USE_SOURCE_PERMISSIONS
        PATTERN __pycache__ EXCLUDE PATTERN "*.pyc" EXCLUDE
        PATTERN "runs*" EXCLUDE
        PATTERN "snap.*.dump" EXCLUDE PATTERN "restart.*" EXCLUDE PATTERN "final.restart" EXCLUDE
        PATTERN "log.cite" EXCLUDE PATTERN "log.lammps" EXCLUDE
        REGEX "/plasticity/[^/]*\\.dat$" EXCLUDE
        PATTERN "taylor.final" EXCLUDE PATTERN "taylor.shape" EXCLUDE)
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/CHANGELOG.md
              ${CMAKE_SOURCE_DIR}/CITATION.cff DESTINATION ${TRIBO_SPH_DOCDIR})
# the HTML manual, where tools/build-doc.sh built it (checked at install time, not now)
set(TRIBO_SPH_DOC_HTML "${CMAKE_BINARY_DIR}/doc/html" CACHE PATH
    "The HTML manual that cmake --install installs when it exists (tools/build-doc.sh)")
install(DIRECTORY ${TRIBO_SPH_DOC_HTML}/ DESTINATION ${TRIBO_SPH_DOCDIR}/html OPTIONAL
        PATTERN ".doctrees" EXCLUDE PATTERN ".buildinfo" EXCLUDE)

# LMP of the env script: the LAMMPS the plugin is built against, found again at every configure
# (LAMMPS_ROOT may change); TRIBO_SPH_LMP overrides it; without one the script keeps the caller's
# LMP (or lmp on PATH)
set(TRIBO_SPH_LMP "" CACHE FILEPATH "The LAMMPS binary that the installed env.sh sets LMP to (default: found)")
set(TRIBO_SPH_ENV_LMP "${TRIBO_SPH_LMP}")
if(NOT TRIBO_SPH_ENV_LMP AND LAMMPS_BINARY)
  set(TRIBO_SPH_ENV_LMP "${LAMMPS_BINARY}")
endif()
if(NOT TRIBO_SPH_ENV_LMP AND LAMMPS_LIBRARY)
  get_filename_component(_libdir "${LAMMPS_LIBRARY}" DIRECTORY)
  if(EXISTS "${_libdir}/../bin/lmp")
    get_filename_component(TRIBO_SPH_ENV_LMP "${_libdir}/../bin/lmp" ABSOLUTE)
  endif()
endif()
if(TRIBO_SPH_ENV_LMP)
  message(STATUS "TRIBO-SPH: the installed env.sh sets LMP=${TRIBO_SPH_ENV_LMP}")
else()
  message(STATUS "TRIBO-SPH: no lmp found for the installed env.sh (set TRIBO_SPH_LMP): it keeps LMP")
endif()
install(CODE "set(TRIBO_SPH_ENV_TEMPLATE \"${CMAKE_SOURCE_DIR}/cmake/env.sh.in\")
set(TRIBO_SPH_ENV_LMP \"${TRIBO_SPH_ENV_LMP}\")
set(TRIBO_SPH_ENV_VERSION \"${PROJECT_VERSION}\")
include(\"${CMAKE_SOURCE_DIR}/cmake/tribo_sph_install_env.cmake\")")
