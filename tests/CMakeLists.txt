find_package(GTest REQUIRED)
find_package(PNG REQUIRED)  # the plot tests decode the PNGs they make
include(GoogleTest)

# Every tests/unit/<name>_test.cpp is its own test binary, linked against the whole engine.
file(GLOB unit_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp")
foreach(src ${unit_tests})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE blaberus_engine blaberus_hwlink GTest::gtest_main PNG::PNG blaberus_warnings)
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
# The longest (every README example, every shipped figure: minutes under the sanitizers) start
# first, so they run beside the rest instead of after it.
set_tests_properties(cli.readme_examples cli.figure_audit PROPERTIES COST 10000 LABELS heavy TIMEOUT 1500)
# Hardware in the loop runs a real-time controller and the board emulator side by side: each
# takes both cores, so neither shares the machine with another test.
set_tests_properties(cli.hardware_hil cli.hardware_faults cli.hardware_tools cli.readme_robot PROPERTIES PROCESSORS 2 LABELS hardware)
# A puppet file recorded on Bullet and played through the board emulator: the same, both cores.
set_tests_properties(cli.puppet_hil cli.stance_control PROPERTIES PROCESSORS 2 LABELS hardware)
# The one-node Slurm tests exit 77 where slurmd cannot start (never under CI=true: a failure there).
set_tests_properties(cli.study_slurm cli.slurm_local_selftest PROPERTIES SKIP_RETURN_CODE 77 LABELS cluster)

# The seam and the controllers link without Bullet: this executable is built from blaberus_control
# alone (with the seam, pneumatics, gait, IK, model and DSL libraries it depends on) and drives
# the walking controller on a mock plant; links_without_bullet.sh reads its symbols and needs.
add_executable(seam_without_bullet_test seam/walking_controller_without_bullet_test.cpp)
target_include_directories(seam_without_bullet_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/unit")
target_link_libraries(seam_without_bullet_test PRIVATE blaberus_control GTest::gtest_main blaberus_warnings)
target_compile_definitions(seam_without_bullet_test PRIVATE BLABERUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BLABERUS_CLI="")
gtest_discover_tests(seam_without_bullet_test WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" DISCOVERY_TIMEOUT 60)
add_test(NAME seam.links_without_bullet
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/seam/links_without_bullet.sh $<TARGET_FILE:seam_without_bullet_test> $<TARGET_FILE:blaberus>)

# Behaviour golden files: shipped scenarios (shortened) against their metrics and column hashes
# recorded from an earlier commit under the test preset (tests/golden/behaviour.py says how to
# record them again).
file(GLOB golden_cases CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/data/golden/behaviour/*.json")
foreach(golden ${golden_cases})
  get_filename_component(name ${golden} NAME_WE)
  add_test(NAME golden.${name} COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/golden/behaviour.py check --cli $<TARGET_FILE:blaberus> ${golden})
  set_tests_properties(golden.${name} PROPERTIES LABELS golden)
endforeach()

if(BLABERUS_FUZZ AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt")
  add_subdirectory(fuzz)
endif()
