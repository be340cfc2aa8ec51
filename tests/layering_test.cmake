# Layering test (ctest: layering): no module of the pipeline includes a header
# of a later stage, so data flows one way (README.md, "Layout"). Run as
#   cmake -DSOURCE_DIR=<repo> -P tests/layering_test.cmake
# Fails listing every offending #include with its file and line.
#
# The stages in order. A file in src/dogwalk/<stage>/ may include headers of
# its own stage and of earlier ones only; src/cli/ comes after every stage.
set(STAGES common script dog gait skeleton motion render output app cli)
# Headers only their own stage (and the app, which reports a dog that cannot
# be read at the script's `dog` line) may include: the dog file's tokens are
# read by the loader alone; later stages see its plain RawDog.
set(PRIVATE_HEADERS "dog/dog_file.h:dog app")

if(NOT SOURCE_DIR)
  get_filename_component(SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
endif()

file(GLOB_RECURSE files RELATIVE "${SOURCE_DIR}/src"
     "${SOURCE_DIR}/src/*.h" "${SOURCE_DIR}/src/*.cpp")
set(problems "")
set(checked 0)
foreach(rel IN LISTS files)
  # dogwalk/<stage>/file or cli/file
  string(REGEX MATCH "^dogwalk/([^/]+)/" m "${rel}")
  if(m)
    set(stage "${CMAKE_MATCH_1}")
  elseif(rel MATCHES "^cli/")
    set(stage cli)
  else()
    continue()
  endif()
  list(FIND STAGES "${stage}" rank)
  if(rank EQUAL -1)
    string(APPEND problems "src/${rel}: stage '${stage}' is not in the layering order; add it to STAGES in tests/layering_test.cmake and to README.md (Layout)\n")
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  file(STRINGS "${SOURCE_DIR}/src/${rel}" lines)
  set(line_no 0)
  foreach(line IN LISTS lines)
    math(EXPR line_no "${line_no} + 1")
    if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"dogwalk/([^/\"]+)/([^\"]+)\"")
      continue()
    endif()
    set(dep "${CMAKE_MATCH_1}")
    set(header "${CMAKE_MATCH_1}/${CMAKE_MATCH_2}")
    list(FIND STAGES "${dep}" dep_rank)
    if(dep_rank EQUAL -1)
      string(APPEND problems "src/${rel}:${line_no}: includes dogwalk/${header} of unknown stage '${dep}'\n")
    elseif(dep_rank GREATER rank)
      string(APPEND problems "src/${rel}:${line_no}: stage '${stage}' includes dogwalk/${header} of the later stage '${dep}'\n")
    endif()
    foreach(rule IN LISTS PRIVATE_HEADERS)
      string(REPLACE ":" ";" parts "${rule}")
      list(GET parts 0 private_header)
      list(GET parts 1 allowed)
      string(REPLACE " " ";" allowed "${allowed}")
      if(header STREQUAL private_header)
        list(FIND allowed "${stage}" ok)
        if(ok EQUAL -1)
          string(APPEND problems "src/${rel}:${line_no}: stage '${stage}' includes dogwalk/${header}, which only the stages ${allowed} may include\n")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

if(checked EQUAL 0)
  message(FATAL_ERROR "layering: no source files found under ${SOURCE_DIR}/src")
endif()
if(problems)
  message(FATAL_ERROR "layering: includes against the stage order ${STAGES}:\n${problems}")
endif()
message(STATUS "layering: ${checked} files follow the stage order ${STAGES}")
