# Benchmarks. Numbers go to docs/performance.md; tests only smoke-run them (no timing asserts).
add_subdirectory(engine)
add_subdirectory(processing)
add_subdirectory(pipeline)
add_subdirectory(loads)
add_subdirectory(safety)
add_subdirectory(sweep)
