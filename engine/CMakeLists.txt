# One static library per concern folder. Each folder's *.cpp files form the library;
# dependencies between folders are declared here, in one place, so the graph stays readable.
function(blaberus_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  add_library(blaberus_${name} STATIC ${srcs})
  target_include_directories(blaberus_${name} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(blaberus_${name} PUBLIC ${M_DEPS} PRIVATE blaberus_warnings)
endfunction()

configure_file(common/version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/common/version.h" @ONLY)

blaberus_module(common DEPS fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(blaberus_common PUBLIC "${CMAKE_CURRENT_BINARY_DIR}/generated")
blaberus_module(dsl DEPS blaberus_common yaml-cpp)
blaberus_module(model DEPS blaberus_dsl Eigen3::Eigen)
blaberus_module(kinematics DEPS blaberus_model)
blaberus_module(ik DEPS blaberus_kinematics)
blaberus_module(sim DEPS blaberus_model)
blaberus_module(gait DEPS blaberus_ik)
blaberus_module(record DEPS blaberus_common hdf5::hdf5)
blaberus_module(plot DEPS blaberus_common PkgConfig::PLPLOT)
blaberus_module(tasks DEPS blaberus_kinematics blaberus_ik blaberus_gait blaberus_record blaberus_plot blaberus_sim)

add_library(blaberus_engine INTERFACE)
target_link_libraries(blaberus_engine INTERFACE blaberus_tasks)

add_executable(blaberus cli/main.cpp)
file(GLOB cli_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
target_sources(blaberus PRIVATE ${cli_srcs})
target_link_libraries(blaberus PRIVATE blaberus_engine CLI11::CLI11 blaberus_warnings)
set_target_properties(blaberus PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
