# Test suite (Catch2 v2). `ctest` runs every test case as its own test.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_subdirectory(engine)
add_subdirectory(cli)
add_subdirectory(capi)
add_subdirectory(nodes)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/geometry/CMakeLists.txt)
  add_subdirectory(geometry)
endif()

# Every example graph (and every valid test graph) matches the shipped JSON Schema; graphs
# that break the shape are rejected by it.
file(GLOB example_graphs ${CMAKE_SOURCE_DIR}/graphs/*.json ${CMAKE_SOURCE_DIR}/graphs/lib/*.json)
add_test(NAME "schema: example graphs match docs/graph.schema.json"
  COMMAND ${VAULTGRAPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schema_check.py
          ${CMAKE_SOURCE_DIR}/docs/graph.schema.json
          --valid ${example_graphs} ${CMAKE_CURRENT_SOURCE_DIR}/data/cli/two_outputs.json
                  ${CMAKE_CURRENT_SOURCE_DIR}/data/cli/output_formats.json
          --invalid ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/version_missing.json
                    ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/version_unsupported.json
                    ${CMAKE_CURRENT_SOURCE_DIR}/data/schema/bad_port_ref.json
                    ${CMAKE_CURRENT_SOURCE_DIR}/data/schema/bad_top_level.json
                    ${CMAKE_CURRENT_SOURCE_DIR}/data/schema/bad_output_formats.json
                    ${CMAKE_CURRENT_SOURCE_DIR}/data/schema/bad_domain_loop.json)

# Docs and code comments stand alone: they cite the repository's docs, never a file outside it.
add_test(NAME "docs: no file cites a plan outside the repository"
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/self_contained_docs.cmake)

# The installed package works for a host: install into a temporary prefix, build
# examples/host against it with find_package(vaultgraph), run it.
add_test(NAME "install: examples/host builds against the installed package and runs"
  COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_BINARY_DIR}/install-test
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_host_test.cmake)
add_subdirectory(processing)
add_subdirectory(assessment)

# Sweeps as shards under GNU parallel (Debian package `parallel`), merged, equal to one run.
add_test(NAME "sweep: GNU parallel shards merged equal one process"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_parallel_test.sh $<TARGET_FILE:vaultgraph_cli>
          ${CMAKE_SOURCE_DIR}/graphs/dome.json ${CMAKE_BINARY_DIR}/sweep-parallel-test)

# Sweeps as a Slurm job array (Debian packages slurm-wlm, munge): a private one-node cluster on
# localhost runs the script of docs/sweeps.md; merged shards equal one process. Skips where
# Slurm cannot start (not root, no binaries).
add_test(NAME "sweep: Slurm job array of docs/sweeps.md merged equals one process"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:vaultgraph_cli>
          ${CMAKE_SOURCE_DIR})
set_tests_properties("sweep: Slurm job array of docs/sweeps.md merged equals one process"
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)

# The Python module under Debian's python3 (stdlib unittest), and the stdlib session client.
if(VAULTGRAPH_BUILD_PYTHON)
  add_test(NAME "python: the vaultgraph module"
    COMMAND ${VAULTGRAPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_vaultgraph.py -v)
  set_tests_properties("python: the vaultgraph module" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;VAULTGRAPH_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()
add_test(NAME "session: the example Python client drives the real binary"
  COMMAND ${VAULTGRAPH_PYTHON} ${CMAKE_SOURCE_DIR}/examples/session-client/client.py
          $<TARGET_FILE:vaultgraph_cli> ${CMAKE_SOURCE_DIR}/graphs/dome.json)
set_tests_properties("session: the example Python client drives the real binary" PROPERTIES
  PASS_REGULAR_EXPRESSION "after a heavier masonry \\(25 kN/m3\\): max z 0\\.942538.*did you mean 'density'.*'hs': 2, 'ld': 2, 'pts': 1")

# Every example in the docs runs: graphs validate and run, CLI lines exit 0, Python and C++
# snippets run (tests/docs_examples.py lists the few run by other tests instead).
add_test(NAME "docs: every example in the docs runs"
  COMMAND ${VAULTGRAPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs_examples.py ${CMAKE_SOURCE_DIR}
          $<TARGET_FILE:vaultgraph_cli> ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/python
          ${CMAKE_CXX_COMPILER})
set_tests_properties("docs: every example in the docs runs" PROPERTIES TIMEOUT 600)
add_test(NAME "server: serve over HTTP and WebSocket (traversal, bad messages, disconnects, two clients, cancel of the running and queued evaluations, power diagram arrays, reload, --open runs $BROWSER or xdg-open and survives without one)"
  COMMAND ${VAULTGRAPH_PYTHON} -W ignore ${CMAKE_CURRENT_SOURCE_DIR}/server/serve_test.py
          $<TARGET_FILE:vaultgraph_cli> ${CMAKE_BINARY_DIR}/web ${CMAKE_SOURCE_DIR}/graphs/dome.json)
# The page's decoder on the server's replies, in Node.js (no browser; exits 77 without ws)
add_test(NAME "server: the page's decoder reproduces full arrays from reduced updates (unchanged, z_only, sparse rows, parts)"
  COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/server/page_decoder_test.mjs
          $<TARGET_FILE:vaultgraph_cli> ${CMAKE_BINARY_DIR}/web ${CMAKE_SOURCE_DIR}/graphs/dome.json)
set_tests_properties("server: the page's decoder reproduces full arrays from reduced updates (unchanged, z_only, sparse rows, parts)"
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
# The 3D view's topology helpers against plain references, in Node.js (exits 77 without three.js)
add_test(NAME "web: the 3D view's face side ids, boundary and draft faces = plain references (jittered grids with holes)"
  COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/web/draft_topology_test.mjs)
set_tests_properties("web: the 3D view's face side ids, boundary and draft faces = plain references (jittered grids with holes)"
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
# In a real browser (Debian chromium via puppeteer-core from web/node_modules); exits 77
# (skipped) where the browser cannot start, except in CI (CI=true) where that fails.
set(studio_page_test "browser: the studio page in chromium (3D canvas drawn, rise and reaction arrows = run, slider = run --set, saved edit reloads, broken save shows the located error, .glb and .3dm parse back, Number slider, linked param, graph panel fitted and 1:1)")
add_test(NAME "${studio_page_test}"
  COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/browser/studio_browser_test.mjs
          $<TARGET_FILE:vaultgraph_cli> ${CMAKE_BINARY_DIR}/web ${CMAKE_SOURCE_DIR}/graphs/dome.json
          ${CMAKE_BINARY_DIR}/browser-shots)
set_tests_properties("${studio_page_test}" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
set(studio_interaction_test "browser: studio interactions in chromium (PNG export decoded, colour bar unit, plan/elevation/axo presets, hover highlights the edge in 3D, plan and force diagram with run's r_e, controls of the current mode only, failing node red with its located error, two pages see each other's changes, only the cone re-runs, --set list, force diagram > 5000 edges = run's, hidden vertices, CIMC progress bar and cancel, no CDN)")
add_test(NAME "${studio_interaction_test}"
  COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/browser/studio_interaction_test.mjs
          $<TARGET_FILE:vaultgraph_cli> ${CMAKE_BINARY_DIR}/web ${CMAKE_SOURCE_DIR}/graphs
          ${CMAKE_BINARY_DIR}/browser-shots)
set_tests_properties("${studio_interaction_test}" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400)
# A browser test: node tests/browser/SCRIPT VAULTGRAPH WEB_ROOT ARGS... (exit 77: skipped).
function(vaultgraph_browser_test name script)
  add_test(NAME "${name}" COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/browser/${script}
           $<TARGET_FILE:vaultgraph_cli> ${CMAKE_BINARY_DIR}/web ${ARGN})
  set_tests_properties("${name}" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endfunction()
vaultgraph_browser_test("browser: studio controls as a user drives them (dropdown, slider dragged, expression typed, toggle clicked = run --set; bad expression located), graph panel fitted on load and reload with the session's times and cache hits, metrics = run"
  studio_controls_test.mjs ${CMAKE_SOURCE_DIR}/graphs ${CMAKE_BINARY_DIR}/browser-shots)
vaultgraph_browser_test("browser: the 3D view: pipes sized and coloured by run's r_e·|e| along the colour bar; the camera with the mouse (orbit by 2π·dx/height at the same distance, pan keeps the target under the cursor, wheel zoom by 0.95^-steps; the picture changes), plan and axo presets"
  studio_camera_test.mjs ${CMAKE_SOURCE_DIR}/graphs/dome.json ${CMAKE_BINARY_DIR}/browser-shots)
# The skip rule itself: without a browser the browser tests say so and exit 77 (skipped).
add_test(NAME "browser: without a browser the browser tests say so and skip (exit 77)"
  COMMAND sh -c "env -u CI CHROMIUM=/nonexistent/chromium node \"$0\" \"$1\" \"$2\" \"$3\" \"$4\"; echo exit=$?"
          ${CMAKE_CURRENT_SOURCE_DIR}/browser/studio_interaction_test.mjs
          $<TARGET_FILE:vaultgraph_cli> ${CMAKE_BINARY_DIR}/web ${CMAKE_SOURCE_DIR}/graphs
          ${CMAKE_BINARY_DIR}/browser-shots)
set_tests_properties("browser: without a browser the browser tests say so and skip (exit 77)"
  PROPERTIES PASS_REGULAR_EXPRESSION "^SKIP: no browser at /nonexistent/chromium [^\n]*\nexit=77")
add_test(NAME "browser: the studio's update path (only changed arrays sent, geometry updated in place = run --set, stale moves skipped)"
  COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/browser/studio_update_test.mjs
          $<TARGET_FILE:vaultgraph_cli> ${CMAKE_BINARY_DIR}/web ${CMAKE_SOURCE_DIR}/graphs/dome.json)
set_tests_properties("browser: the studio's update path (only changed arrays sent, geometry updated in place = run --set, stale moves skipped)"
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# A sub-graph with span, rise and thickness inputs, given and linked (graphs/vault_family.json)
add_test(NAME "graphs: vault_family.json, lib/masonry_vault.json with span, rise, thickness given and linked"
  COMMAND ${VAULTGRAPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/graphs/vault_family_test.py
          $<TARGET_FILE:vaultgraph_cli> ${CMAKE_SOURCE_DIR}/graphs)
add_test(NAME "formats: run --format glb parses back to the JSON's doubles 1e4 m from the origin"
  COMMAND ${VAULTGRAPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/formats/glb_roundtrip_test.py
          $<TARGET_FILE:vaultgraph_cli> ${CMAKE_SOURCE_DIR}/graphs/dome.json)
