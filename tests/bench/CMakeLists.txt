find_package(benchmark REQUIRED)
file(GLOB bench_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
add_executable(blaberus_bench ${bench_srcs})
target_link_libraries(blaberus_bench PRIVATE blaberus_engine benchmark::benchmark_main blaberus_warnings)
target_compile_definitions(blaberus_bench PRIVATE BLABERUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BLABERUS_BOARD="$<TARGET_FILE:blaberus-board>")
add_dependencies(blaberus_bench blaberus-board)
# `cmake --build build --target bench` builds and runs the benchmarks.
add_custom_target(bench COMMAND blaberus_bench --benchmark_min_time=0.5 DEPENDS blaberus_bench
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" USES_TERMINAL)
