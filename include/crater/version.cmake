# Writes generated/crater/version.hpp from version.hpp.in with the tree's `git describe`; run at
# configure time and again by the target crater_revision at every build, so a binary never carries
# the revision of an older tree. configure_file leaves the header untouched when nothing changed,
# so an unchanged tree recompiles nothing.
#   cmake -DSOURCE_DIR=... -DOUTPUT=... -DPROJECT_VERSION=... -P version.cmake
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE CRATER_REVISION
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CRATER_REVISION)
  set(CRATER_REVISION "unknown")
endif()
configure_file(${SOURCE_DIR}/include/crater/version.hpp.in ${OUTPUT} @ONLY)
