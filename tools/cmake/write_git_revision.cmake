# Writes OUT, a source file that names the sources' git revision (for `sketchstage --version`),
# only when it differs from what OUT holds, so that a build without a new commit compiles nothing.
# Run at every build: cmake -DSOURCE=DIR -DOUT=FILE -P write_git_revision.cmake
set(revision "not from a git checkout")
find_program(GIT git)
if(GIT AND EXISTS ${SOURCE}/.git)
  execute_process(COMMAND ${GIT} -C ${SOURCE} rev-parse --short=12 HEAD
                  OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed ERROR_QUIET)
  if(NOT failed)
    set(revision "git ${head}")
    execute_process(COMMAND ${GIT} -C ${SOURCE} status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(changes)
      string(APPEND revision " with uncommitted changes")
    endif()
  endif()
endif()
set(text "// Written at build time by tools/cmake/write_git_revision.cmake.\n#include \"game/version.hpp\"\n\nnamespace sks::game {\n\nconst char* const source_revision = \"${revision}\";\n\n}  // namespace sks::game\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUT} "${text}")
endif()
