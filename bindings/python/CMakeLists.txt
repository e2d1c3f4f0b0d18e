# The Python module `vaultgraph` for Debian's /usr/bin/python3 (pybind11).
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE ${VAULTGRAPH_PYTHON})
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(vaultgraph_python MODULE NO_EXTRAS vaultgraph_py.cpp)
set_target_properties(vaultgraph_python PROPERTIES OUTPUT_NAME vaultgraph
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(vaultgraph_python PRIVATE vaultgraph)
target_compile_options(vaultgraph_python PRIVATE -Wall -Wextra -Werror)
