find_package(GTest REQUIRED)
find_package(PNG REQUIRED)  # the plot tests decode the PNGs they make
include(GoogleTest)

# Every tests/unit/<name>_test.cpp is its own test binary, linked against the whole engine.
file(GLOB unit_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp")
foreach(src ${unit_tests})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE blaberus_engine GTest::gtest_main PNG::PNG blaberus_warnings)
  target_compile_definitions(${name} PRIVATE
    BLABERUS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    BLABERUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BLABERUS_CLI="$<TARGET_FILE:blaberus>")
  add_dependencies(${name} blaberus)
  gtest_discover_tests(${name} WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" DISCOVERY_TIMEOUT 60)
endforeach()

# Command-level tests (shell scripts driving the built CLI) live in tests/cli/*.sh.
file(GLOB cli_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh")
foreach(script ${cli_tests})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:blaberus> ${PROJECT_SOURCE_DIR})
endforeach()

if(BLABERUS_FUZZ AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt")
  add_subdirectory(fuzz)
endif()
