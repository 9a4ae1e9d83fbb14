# Run by cmake --install (TriboSPHInstall.cmake): writes share/tribo-sph/env.sh for the prefix of
# this install (CMAKE_INSTALL_PREFIX, made absolute; under DESTDIR when that is set).
get_filename_component(_prefix "${CMAKE_INSTALL_PREFIX}" ABSOLUTE)
set(TRIBO_SPH_PREFIX "${_prefix}")
set(TRIBO_SPH_VERSION "${TRIBO_SPH_ENV_VERSION}")
# single quotes: a prefix with $ or spaces stays as it is
if(TRIBO_SPH_ENV_LMP)
  set(TRIBO_SPH_LMP_WORD "'${TRIBO_SPH_ENV_LMP}'")
else()
  set(TRIBO_SPH_LMP_WORD "\"\${LMP:-lmp}\"")
endif()
set(_env "$ENV{DESTDIR}${_prefix}/share/tribo-sph/env.sh")
message(STATUS "Installing: ${_env}")
configure_file("${TRIBO_SPH_ENV_TEMPLATE}" "${_env}" @ONLY)
list(APPEND CMAKE_INSTALL_MANIFEST_FILES "${_prefix}/share/tribo-sph/env.sh")    # as CMake lists its own: without DESTDIR
