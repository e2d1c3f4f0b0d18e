# `cmake --install`: headers, the shared library, the CLI and a CMake package config so a
# host can `find_package(vaultgraph)` and link `vaultgraph::vaultgraph`.
include(CMakePackageConfigHelpers)

install(DIRECTORY engine/include/ nodes/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES bindings/c/vaultgraph.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS vaultgraph EXPORT vaultgraphTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS vaultgraph_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT vaultgraphTargets NAMESPACE vaultgraph::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vaultgraph)

configure_package_config_file(cmake/vaultgraphConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/vaultgraphConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vaultgraph)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vaultgraphConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vaultgraphConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/vaultgraphConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vaultgraph)
