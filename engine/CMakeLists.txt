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
blaberus_module(gait DEPS blaberus_ik)
blaberus_module(record DEPS blaberus_common hdf5::hdf5)
blaberus_module(plot DEPS blaberus_common PkgConfig::PLPLOT)
blaberus_module(mesh DEPS blaberus_kinematics assimp::assimp PkgConfig::BULLET)
blaberus_module(render DEPS blaberus_mesh blaberus_record PkgConfig::OSMESA PkgConfig::CAIRO PNG::PNG)
blaberus_module(urdf DEPS blaberus_mesh)
blaberus_module(pneumatics DEPS blaberus_model)
# The seam between control and the world, and the controllers: neither links Bullet (a test
# builds an executable from them alone, tests/seam/).
blaberus_module(seam DEPS blaberus_model)
# Puppet files (joint targets against time): read, checked and interpolated; the model only.
blaberus_module(puppet DEPS blaberus_model)
blaberus_module(control DEPS blaberus_seam blaberus_pneumatics blaberus_gait blaberus_puppet)
blaberus_module(sim DEPS blaberus_seam blaberus_kinematics blaberus_pneumatics PkgConfig::BULLET)
blaberus_module(analysis DEPS blaberus_seam blaberus_gait blaberus_record)
# The hardware backend's plant and link live in the top-level hardware/ folder (hardware/CMakeLists.txt).
blaberus_module(assemble DEPS blaberus_sim blaberus_control blaberus_record blaberus_ik blaberus_hardware)
blaberus_module(tasks DEPS blaberus_assemble blaberus_analysis blaberus_kinematics blaberus_ik blaberus_gait blaberus_record blaberus_plot
                blaberus_render blaberus_control)

# A finished run as animated glTF: the renderer's reading of the signals, the Bullet plant's
# terrain, tinygltf (Debian's libtinygltf-dev) for the document and the .glb container.
blaberus_module(gltf DEPS blaberus_render blaberus_sim TinyGLTF::TinyGLTF)

# report.html: report.md through cmark-gfm (Debian's libcmark-gfm-dev: GitHub's CommonMark with
# tables), the run's glTF embedded as base64 (libsodium), the replay script found in engine/web/dist.
pkg_check_modules(CMARK_GFM REQUIRED IMPORTED_TARGET libcmark-gfm)
find_library(CMARK_GFM_EXTENSIONS cmark-gfm-extensions REQUIRED)
pkg_check_modules(SODIUM_HTML REQUIRED IMPORTED_TARGET libsodium)
blaberus_module(html DEPS blaberus_gltf PkgConfig::CMARK_GFM ${CMARK_GFM_EXTENSIONS} PkgConfig::SODIUM_HTML)
target_compile_definitions(blaberus_html PRIVATE BLABERUS_WEB_DIST="${PROJECT_SOURCE_DIR}/engine/web/dist")

# Design-variant studies: variants as child processes of the engine's own executable.
blaberus_module(study DEPS blaberus_tasks blaberus_plot blaberus_render blaberus_html)
if(BLABERUS_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    target_link_libraries(blaberus_study PRIVATE MPI::MPI_CXX)
    target_compile_definitions(blaberus_study PRIVATE BLABERUS_WITH_MPI=1)
  else()
    message(WARNING "BLABERUS_MPI is on but MPI was not found: `study run --mpi` will refuse to run")
  endif()
endif()

add_library(blaberus_engine INTERFACE)
target_link_libraries(blaberus_engine INTERFACE blaberus_tasks blaberus_urdf blaberus_gltf blaberus_html blaberus_study)

add_executable(blaberus cli/main.cpp)
file(GLOB cli_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
target_sources(blaberus PRIVATE ${cli_srcs})
target_link_libraries(blaberus PRIVATE blaberus_engine CLI11::CLI11 blaberus_warnings)
set_target_properties(blaberus PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
