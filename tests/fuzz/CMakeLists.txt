# libFuzzer targets (-DBLABERUS_FUZZ=ON, clang only). Configure with
#   cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
#         -DBLABERUS_SANITIZE=ON -DBLABERUS_FUZZ=ON -DBLABERUS_BENCH=OFF
# and run `ctest --test-dir build-fuzz -R fuzz` (60 s of fuzzing per target).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "BLABERUS_FUZZ=ON needs clang (libFuzzer); ${CMAKE_CXX_COMPILER_ID} found, fuzz targets skipped")
  return()
endif()

set(BLABERUS_FUZZ_SECONDS 60 CACHE STRING "How long the fuzz.* ctest tests fuzz")
set(blaberus_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)

add_executable(scenario_parser_fuzz scenario_parser_fuzz.cpp)
target_compile_options(scenario_parser_fuzz PRIVATE ${blaberus_fuzz_flags})
target_link_options(scenario_parser_fuzz PRIVATE ${blaberus_fuzz_flags})
target_link_libraries(scenario_parser_fuzz PRIVATE blaberus_engine blaberus_warnings)
target_compile_definitions(scenario_parser_fuzz PRIVATE BLABERUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Coverage feedback from the code under test, not only from the target's own file: the scenario
# language and the text helpers get the fuzzer's edge counters. The counters' callbacks come from
# the sanitizer runtime, which every binary links when BLABERUS_SANITIZE is on.
if(BLABERUS_SANITIZE)
  foreach(lib blaberus_dsl blaberus_common blaberus_model)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
else()
  message(WARNING "BLABERUS_FUZZ without BLABERUS_SANITIZE: the engine libraries are not coverage-instrumented; "
                  "the fuzzer only sees the edges of its own file and the headers it instantiates")
endif()

add_test(NAME fuzz.scenario_parser
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh" $<TARGET_FILE:scenario_parser_fuzz>
          "${CMAKE_CURRENT_SOURCE_DIR}/corpus" "${CMAKE_CURRENT_BINARY_DIR}/scenario_parser"
          "${CMAKE_CURRENT_SOURCE_DIR}/scenario.dict" ${BLABERUS_FUZZ_SECONDS})
set_tests_properties(fuzz.scenario_parser PROPERTIES TIMEOUT 600 LABELS fuzz)
