# web/: the studio page of `vaultgraph serve`, copied with its three.js and rhino3dm files
# (from the npm packages pinned in web/package-lock.json; scripts/install-deps runs `npm ci`) into
# build/web, which the server serves. No CDN: the page works offline.
set(VAULTGRAPH_THREE "${CMAKE_CURRENT_SOURCE_DIR}/node_modules/three")
file(GLOB VAULTGRAPH_WEB_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*")
set(VAULTGRAPH_THREE_FILES
  "${VAULTGRAPH_THREE}/build/three.module.js"
  "${VAULTGRAPH_THREE}/build/three.core.js"
  "${VAULTGRAPH_THREE}/examples/jsm/controls/OrbitControls.js"
  "${VAULTGRAPH_THREE}/examples/jsm/exporters/GLTFExporter.js")
# rhino3dm (OpenNURBS in WebAssembly) for the .3dm export: the module finds its .wasm beside it
set(VAULTGRAPH_RHINO3DM "${CMAKE_CURRENT_SOURCE_DIR}/node_modules/rhino3dm")
if(EXISTS "${VAULTGRAPH_RHINO3DM}/rhino3dm.module.js")
  list(APPEND VAULTGRAPH_THREE_FILES "${VAULTGRAPH_RHINO3DM}/rhino3dm.module.js"
       "${VAULTGRAPH_RHINO3DM}/rhino3dm.wasm")
elseif(EXISTS "${VAULTGRAPH_THREE}/build/three.module.js")
  message(WARNING "web/node_modules has no rhino3dm (run `npm ci` in web/ again): the page's .3dm export will fail")
endif()
if(EXISTS "${VAULTGRAPH_THREE}/build/three.module.js")
  set(outputs)
  # copies `file` to build/web/`folder`, appending the copy to `outputs`
  function(vaultgraph_web_copy file folder)
    get_filename_component(name "${file}" NAME)
    set(target "${CMAKE_BINARY_DIR}/web/${folder}${name}")
    add_custom_command(OUTPUT "${target}"
      COMMAND ${CMAKE_COMMAND} -E copy_if_different "${file}" "${target}" DEPENDS "${file}")
    set(outputs ${outputs} "${target}" PARENT_SCOPE)
  endfunction()
  foreach(f ${VAULTGRAPH_WEB_SOURCES})
    vaultgraph_web_copy("${f}" "")
  endforeach()
  foreach(f ${VAULTGRAPH_THREE_FILES})
    vaultgraph_web_copy("${f}" "vendor/")
  endforeach()
  add_custom_target(web ALL DEPENDS ${outputs})
  install(DIRECTORY "${CMAKE_BINARY_DIR}/web/" DESTINATION "${CMAKE_INSTALL_DATADIR}/vaultgraph/web")
else()
  message(WARNING "web/node_modules is missing (run scripts/install-deps or `npm ci` in web/): "
                  "`vaultgraph serve` will have no page")
endif()
