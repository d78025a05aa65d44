# curvedit-bench: flattening quality and speed, sampling throughput, drag updates (issue 3).
# Built by default, never run by ctest: `curvedit-bench` prints the corpus table, then runs the
# Google Benchmark cases (pass --benchmark_filter=... to pick some).
file(GLOB _bench_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(curvedit-bench ${_bench_src})
target_link_libraries(curvedit-bench PRIVATE curvedit_core benchmark::benchmark)
