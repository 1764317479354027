# Writes OUTPUT (a header defining DEM_GIT_HASH) from `git describe` of
# SOURCE_DIR, with "-dirty" for uncommitted changes. Run at every build (not
# at configure time) so a binary names the commit it was built from; the file
# is rewritten only when the text changes, so nothing recompiles needlessly.
execute_process(COMMAND git -C ${SOURCE_DIR} describe --always --dirty --abbrev=7
                OUTPUT_VARIABLE hash OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT hash)
    set(hash "unknown")
endif()
set(text "#pragma once\n#define DEM_GIT_HASH \"${hash}\"\n")
if(EXISTS ${OUTPUT})
    file(READ ${OUTPUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
    file(WRITE ${OUTPUT} "${text}")
endif()
