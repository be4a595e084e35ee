# Writes the version header (libdel/core/version.hpp.in) with the git revision of the source tree:
# the short hash of HEAD, "-dirty" appended when tracked files have uncommitted changes, and
# "unknown" when there is no git or no repository. Run at every build (cmake -P, from the
# del_version target of the top-level CMakeLists.txt), so the stamp follows each commit;
# configure_file leaves the header untouched while its text is unchanged, so an unchanged
# revision rebuilds nothing.
#   cmake -DSOURCE_DIR=<tree> -DTEMPLATE=<version.hpp.in> -DOUTPUT=<version.hpp>
#         -DPROJECT_VERSION=<x.y.z> -P GitRevision.cmake
foreach(var SOURCE_DIR TEMPLATE OUTPUT PROJECT_VERSION)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "GitRevision.cmake: -D${var}=... is required")
  endif()
endforeach()

set(DEL_GIT_REVISION "unknown")
find_program(DEL_GIT git)
if(DEL_GIT)
  execute_process(COMMAND ${DEL_GIT} -C ${SOURCE_DIR} rev-parse --short=12 HEAD
                  OUTPUT_VARIABLE hash OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE hash_rc ERROR_QUIET)
  if(hash_rc EQUAL 0 AND hash)
    set(DEL_GIT_REVISION ${hash})
    # Untracked files (build folders, run outputs) do not make the tree dirty; edits do.
    execute_process(COMMAND ${DEL_GIT} -C ${SOURCE_DIR} status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE changes ERROR_QUIET)
    if(changes)
      set(DEL_GIT_REVISION "${hash}-dirty")
    endif()
  endif()
endif()

configure_file(${TEMPLATE} ${OUTPUT} @ONLY)
