# nodes/: the built-in node types, one per file, each a thin adapter over nodes/geometry.
add_library(vaultgraph_nodes OBJECT
  assessment/envelope_node.cpp
  assessment/envelope_value.cpp
  assessment/section_value.cpp
  assessment/thrust_in_envelope_node.cpp
  builtin_nodes.cpp
  compas_json.cpp
  import_network_node.cpp
  force_density_node.cpp
  height_solve_node.cpp
  height_solver_pool.cpp
  loads/loads_node.cpp
  loads/loads_params.cpp
  loads/loads_value.cpp
  node_params.cpp
  plan_json.cpp
  point_set_node.cpp
  power_dual_node.cpp
  regular_triangulate_node.cpp
  streamed_json.cpp
  value_arrays.cpp
  values.cpp
  weights_node.cpp
  processing_params.cpp
  cimc_smooth_node.cpp
  odt_remesh_node.cpp
  qp_edit_node.cpp
  qp_editor_pool.cpp
  fit_weights_node.cpp
  weights_from_reciprocal_node.cpp
  values/choice_node.cpp
  values/expression_node.cpp
  values/integer_node.cpp
  values/math_node.cpp
  values/number_list_node.cpp
  values/number_node.cpp
  values/point_node.cpp
  values/record_node.cpp
  values/slider.cpp
  values/text_node.cpp
  values/toggle_node.cpp
)
target_include_directories(vaultgraph_nodes PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vaultgraph_nodes PUBLIC vaultgraph_engine vaultgraph_geometry)
target_compile_definitions(vaultgraph_nodes PRIVATE VAULTGRAPH_VERSION="${PROJECT_VERSION}")
vaultgraph_warnings(vaultgraph_nodes)
