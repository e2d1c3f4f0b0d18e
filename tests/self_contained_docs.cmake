# The repository's docs and code comments stand alone: no file cites the house plan that is
# not part of the repository. Run as `cmake -DSOURCE_DIR=... -P self_contained_docs.cmake`.
set(plan "DESIGN")  # the name is assembled so that this file does not cite it
string(APPEND plan ".md")
set(citation "DESIGN(\\.md| §)")
file(GLOB_RECURSE files RELATIVE ${SOURCE_DIR}
     ${SOURCE_DIR}/*.md ${SOURCE_DIR}/*.cpp ${SOURCE_DIR}/*.hpp ${SOURCE_DIR}/*.py
     ${SOURCE_DIR}/*.txt ${SOURCE_DIR}/*.cmake ${SOURCE_DIR}/*.sh ${SOURCE_DIR}/Makefile)
set(found "")
foreach(f ${files})
  if(f MATCHES "^(build|\\.git)")
    continue()
  endif()
  file(READ ${SOURCE_DIR}/${f} text)
  if(text MATCHES "${citation}")
    list(APPEND found ${f})
  endif()
endforeach()
if(found)
  message(FATAL_ERROR "cite docs/conventions.md or docs/architecture.md instead of ${plan} in: ${found}")
endif()
message(STATUS "${plan} is cited nowhere")
