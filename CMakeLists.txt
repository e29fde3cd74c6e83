cmake_minimum_required(VERSION 3.25)
project(blaberus VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BLABERUS_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(BLABERUS_WERROR "Treat warnings in our code as errors" OFF)
option(BLABERUS_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(BLABERUS_TESTS "Build the tests" ON)
option(BLABERUS_MPI "study run --mpi through MPI (OpenMPI from Debian)" ON)
option(BLABERUS_BENCH "Build the benchmarks" ON)

# Warnings for our code only; third-party headers come in as SYSTEM.
add_library(blaberus_warnings INTERFACE)
target_compile_options(blaberus_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${BLABERUS_WERROR}>:-Werror>
  # GCC 12 at -O2 reports false positives inside libstdc++'s std::string for ordinary string
  # concatenation and brace-initialised structs holding strings (GCC bugs 105329, 105651).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict -Wno-maybe-uninitialized>)
if(BLABERUS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(assimp REQUIRED)                               # mesh import/export
find_package(PNG REQUIRED)                                  # rendered snapshots
find_package(TinyGLTF REQUIRED)                             # glTF export (Debian's libtinygltf-dev)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)   # offscreen OpenGL (llvmpipe)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)     # text labels on snapshots
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)   # convex hulls of meshes; float64, the build the Bullet backend uses

# Where the engine finds its shipped data (scenarios, robot files) when run from the build tree.
set(BLABERUS_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")
execute_process(COMMAND git -C "${CMAKE_CURRENT_SOURCE_DIR}" rev-parse --short=12 HEAD
  OUTPUT_VARIABLE BLABERUS_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT BLABERUS_GIT_HASH)
  set(BLABERUS_GIT_HASH "unknown")
endif()

add_subdirectory(engine)
add_subdirectory(hardware)
if(BLABERUS_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BLABERUS_BENCH)
  add_subdirectory(tests/bench)
endif()
