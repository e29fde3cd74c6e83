find_package(benchmark REQUIRED)
file(GLOB bench_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
# MuJoCo (Debian's libmujoco-dev) is the yardstick of mujoco_bench.cpp only: found optionally,
# linked into blaberus_bench alone, never into the engine or the blaberus binary.
find_package(mujoco QUIET CONFIG)
if(NOT mujoco_FOUND)
  list(FILTER bench_srcs EXCLUDE REGEX "/mujoco_bench\\.cpp$")
  message(STATUS "MuJoCo not found (Debian: libmujoco-dev): blaberus_bench is built without the MuJoCo benchmark")
endif()
add_executable(blaberus_bench ${bench_srcs})
target_link_libraries(blaberus_bench PRIVATE blaberus_engine benchmark::benchmark_main blaberus_warnings)
if(mujoco_FOUND)
  target_link_libraries(blaberus_bench PRIVATE mujoco::mujoco)
endif()
target_compile_definitions(blaberus_bench PRIVATE BLABERUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BLABERUS_BOARD="$<TARGET_FILE:blaberus-board>")
add_dependencies(blaberus_bench blaberus-board)
# `cmake --build build --target bench` builds and runs the benchmarks.
add_custom_target(bench COMMAND blaberus_bench --benchmark_min_time=0.5 DEPENDS blaberus_bench
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" USES_TERMINAL)
