# fuzz/: libFuzzer harnesses (fuzz/README.md). Each harness is one LLVMFuzzerTestOneInput;
#  - with VAULTGRAPH_FUZZ (clang): HARNESS_fuzzer, linked with libFuzzer (`make fuzz`);
#  - with the tests (any compiler): HARNESS_replay, the same entry point driven by
#    replay_main.cpp over the seed corpora and fuzz/regressions/, run by ctest.
# Each links the smallest library holding the code under test.

file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/seeds.txt seed_lines REGEX "^[a-z]")

function(vaultgraph_fuzz_harness name source)
  cmake_parse_arguments(H "" "" "LIBS;DEFINES;SOURCES;INCLUDES" ${ARGN})
  set(targets)
  if(VAULTGRAPH_FUZZ)
    add_executable(${name}_fuzzer ${source})
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers ${name}_fuzzer)
    list(APPEND targets ${name}_fuzzer)
  endif()
  if(VAULTGRAPH_BUILD_TESTS)
    add_executable(${name}_replay ${source} replay_main.cpp)
    list(APPEND targets ${name}_replay)
    # the seed folders named in seeds.txt, the harness's own corpus and its regressions
    set(inputs)
    foreach(line IN LISTS seed_lines)
      string(REGEX REPLACE "[ \t]+" ";" fields "${line}")
      list(POP_FRONT fields harness)
      if(harness STREQUAL name)
        foreach(folder IN LISTS fields)
          list(APPEND inputs ${CMAKE_SOURCE_DIR}/${folder})
        endforeach()
      endif()
    endforeach()
    foreach(folder corpus/${name} regressions/${name})
      if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
        list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
      endif()
    endforeach()
    add_test(NAME "fuzz: ${name} replays its seed corpus and regression inputs"
      COMMAND ${name}_replay ${inputs})
  endif()
  foreach(target IN LISTS targets)
    target_sources(${target} PRIVATE ${H_SOURCES})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${H_INCLUDES})
    target_link_libraries(${target} PRIVATE ${H_LIBS})
    target_compile_definitions(${target} PRIVATE ${H_DEFINES})
    vaultgraph_warnings(${target})
  endforeach()
endfunction()

if(VAULTGRAPH_FUZZ)
  add_custom_target(fuzzers)
endif()

# graph files: the located JSON parser and validation against the built-in node types
vaultgraph_fuzz_harness(json_graph json_graph_fuzzer.cpp LIBS vaultgraph)
# mesh files: the geometry library's reader, one harness per format
foreach(format obj off ply)
  vaultgraph_fuzz_harness(${format} mesh_reader_fuzzer.cpp LIBS vaultgraph_geometry
    DEFINES VAULTGRAPH_FUZZ_MESH_EXT=".${format}")
endforeach()
# CSV points and COMPAS / RhinoVAULT files: readers of the nodes library
set(node_readers vaultgraph_nodes vaultgraph_engine vaultgraph_geometry)
vaultgraph_fuzz_harness(csv_points csv_points_fuzzer.cpp LIBS ${node_readers}
  INCLUDES ${CMAKE_SOURCE_DIR}/nodes)
vaultgraph_fuzz_harness(compas compas_fuzzer.cpp LIBS ${node_readers}
  INCLUDES ${CMAKE_SOURCE_DIR}/nodes)
# the CLI's session lines and --set assignments, over the shared library as the CLI links it
set(cli_dir ${CMAKE_SOURCE_DIR}/cli)
vaultgraph_fuzz_harness(session_line session_line_fuzzer.cpp LIBS vaultgraph
  SOURCES ${cli_dir}/session_command.cpp ${cli_dir}/set_assignment.cpp INCLUDES ${cli_dir})
vaultgraph_fuzz_harness(set_assignment set_assignment_fuzzer.cpp LIBS vaultgraph
  SOURCES ${cli_dir}/set_assignment.cpp INCLUDES ${cli_dir})
