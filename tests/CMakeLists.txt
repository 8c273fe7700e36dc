traj_require(GTest libgtest-dev)
include(GoogleTest)

# The material beside the checkout (README "shared/"): real motors, drag tables.
# A git worktree elsewhere than beside it points here with -DTRAJ_SHARED_DIR=.
set(TRAJ_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ directory (motors, drag tables)")

# One test executable per area (libjxl style); private headers visible to tests only.
# traj_test(name [TIMEOUT seconds] sources...): TIMEOUT per test case, default 300 s.
function(traj_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TIMEOUT" "")
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif()
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE traj::io traj::fmt GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src/core ${PROJECT_SOURCE_DIR}/src/io
                                                ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    TRAJ_EXE="$<TARGET_FILE:traj>"
    TRAJ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TRAJ_SHARED_DIR="${TRAJ_SHARED_DIR}")
  traj_warnings(${name})
  # The system headers nearly every test file includes (GoogleTest, Eigen through
  # traj/vec.hpp, the standard library's), parsed once per test executable
  # rather than once per file: both of .ci/run's builds compile every test.
  target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <Eigen/Core> <algorithm> <cmath> <filesystem> <fstream>
                            <functional> <numbers> <optional> <sstream> <string> <string_view> <vector>)
  # With the standard headers precompiled, GCC 12 at -O3 no longer treats what it
  # inlines from libstdc++'s char_traits as system-header code and reports its
  # known false -Warray-bounds / -Wstringop-overflow there (in 3 of the test
  # files), and -Wmaybe-uninitialized in std::variant's move assignment (an
  # optional<DragDef> assigned in a test). The tests only: the product's own
  # files keep all three warnings.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${name} PRIVATE -Wno-array-bounds -Wno-stringop-overflow -Wno-maybe-uninitialized)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${arg_TIMEOUT})
endfunction()

file(GLOB TRAJ_UNIT_TESTS CONFIGURE_DEPENDS unit/*.cpp)
traj_test(traj_unit_tests ${TRAJ_UNIT_TESTS})
file(GLOB TRAJ_NUMERIC_TESTS CONFIGURE_DEPENDS numeric/*.cpp)
traj_test(traj_numeric_tests ${TRAJ_NUMERIC_TESTS})
file(GLOB TRAJ_CLI_TESTS CONFIGURE_DEPENDS cli/*.cpp)
traj_test(traj_cli_tests ${TRAJ_CLI_TESTS} support/run_traj.cpp)
add_dependencies(traj_cli_tests traj)
# The CLI tests parse traj's JSON output with an independent parser.
target_link_libraries(traj_cli_tests PRIVATE nlohmann_json::nlohmann_json)
# The C interface (traj.h, tests/cli/capi_test.cpp) against the CLI's output.
target_link_libraries(traj_cli_tests PRIVATE traj::c)
# The derivation equivalence test walks the shipped scenarios with the same independent parser.
target_link_libraries(traj_unit_tests PRIVATE nlohmann_json::nlohmann_json)

# The layering (STYLE "The shape of the house"): no core file includes nlohmann,
# CLI11, fmt or io; no io file includes CLI11; nothing outside the core includes
# its private headers. A grep over the #include lines, in CMake (no other tool).
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DTRAJ_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                               -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.cmake)
set_tests_properties(layering PROPERTIES TIMEOUT 60)
add_test(NAME compile.unhandled_model COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
                               -DTRAJ_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/compile
                               -P ${CMAKE_CURRENT_SOURCE_DIR}/compile/check_unhandled.cmake)
set_tests_properties(compile.unhandled_model PROPERTIES TIMEOUT 300)

# Every shipped scenario runs through the executable (CLI11's examples pattern).
file(GLOB TRAJ_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.json)
foreach(sc ${TRAJ_SCENARIOS})
  get_filename_component(stem ${sc} NAME_WE)
  add_test(NAME scenario.${stem}.summary COMMAND traj summary ${sc})
  add_test(NAME scenario.${stem}.run COMMAND traj run ${sc} -o ${CMAKE_CURRENT_BINARY_DIR}/${stem}.csv)
endforeach()

# The manual (src/cli/manual.cpp): traj.1 renders with groff -ww without a warning and
# names every option of every subcommand; each --help ends with its two examples, and
# each example runs with exit 0 from a directory of scenarios/ and data/.
foreach(mode manpage examples)
  add_test(NAME manual.${mode} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/manual/check_manual.sh $<TARGET_FILE:traj>
                                       ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/traj.1 ${mode})
  set_tests_properties(manual.${mode} PROPERTIES TIMEOUT 120)
endforeach()

# The installed library (docs/library.md): a scratch `cmake --install`, then a C++
# program through find_package(traj) and a C one through pkg-config, built against it.
find_program(TRAJ_C_COMPILER NAMES cc gcc)
if(TRAJ_C_COMPILER AND NOT TRAJ_SANITIZE AND NOT TRAJ_FUZZ)
  add_test(NAME consumer.installed COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_consumer.sh
                                           ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${TRAJ_C_COMPILER})
  set_tests_properties(consumer.installed PROPERTIES TIMEOUT 300)
else()
  message(STATUS "no C compiler (or a sanitizer build): the test consumer.installed is not registered")
endif()

# The Debian package (cpack -G DEB), checked in a scratch root. Release builds only: the
# package is of the Release traj (~5-15 s, mostly cpack).
if(NOT TRAJ_SANITIZE AND NOT TRAJ_FUZZ)
  add_test(NAME package.deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/check_deb.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(package.deb PROPERTIES TIMEOUT 300)
endif()

# Pictures: traj plot's SVG parses as XML with the expected elements (xmllint),
# and renders inside its frame in headless Chromium. Each skips (77) without its tool.
add_test(NAME plot.svg_xml COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/plot/check_svg.sh $<TARGET_FILE:traj>
                                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_xml)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME plot.render_chromium COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plot/check_render.py
                                             $<TARGET_FILE:traj> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_render)
  set_tests_properties(plot.render_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  # plot --montecarlo: the ellipses' axes are montecarlo's statistics, drawn to scale; bad input.
  add_test(NAME plot.montecarlo COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plot/check_montecarlo.py
                                        $<TARGET_FILE:traj> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_montecarlo)
  set_tests_properties(plot.montecarlo PROPERTIES TIMEOUT 120)
else()
  message(STATUS "python3 not found: the Chromium render test plot.render_chromium is not registered")
endif()
set_tests_properties(plot.svg_xml PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)

# The independent point-mass reference (tests/reference/README.md): Debian's
# python3 with python3-scipy; skips (77) when scipy is not importable.
if(EXISTS /usr/bin/python3)
  set(TRAJ_REFERENCE_PYTHON /usr/bin/python3)
elseif(Python3_FOUND)
  set(TRAJ_REFERENCE_PYTHON ${Python3_EXECUTABLE})
endif()
if(TRAJ_REFERENCE_PYTHON)
  add_test(NAME reference.g7_point_mass COMMAND ${TRAJ_REFERENCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/compare_table.py
                                                $<TARGET_FILE:traj> ${PROJECT_SOURCE_DIR})
  set_tests_properties(reference.g7_point_mass PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  # The line-of-sight range table (issue 23: the .308 at 30 deg) against an independent scipy model.
  add_test(NAME reference.line_of_sight COMMAND ${TRAJ_REFERENCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/compare_line_of_sight.py
                                                $<TARGET_FILE:traj> ${PROJECT_SOURCE_DIR})
  set_tests_properties(reference.line_of_sight PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
  # traj schema against the parser on every shipped scenario (Debian's python3-jsonschema; skips, 77, without it).
  add_test(NAME schema.validate COMMAND ${TRAJ_REFERENCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schema/check_schema.py
                                        $<TARGET_FILE:traj> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/schema)
  set_tests_properties(schema.validate PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
else()
  message(STATUS "python3 not found: the tests reference.g7_point_mass, reference.line_of_sight and schema.validate are not registered")
endif()

# The Python module (python/traj) against the CLI, over the build's libtraj.so.
if(TRAJ_REFERENCE_PYTHON AND TARGET traj_c_shared)
  add_test(NAME python.module COMMAND ${TRAJ_REFERENCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_traj.py
                                      $<TARGET_FILE:traj> ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.module PROPERTIES TIMEOUT 120 ENVIRONMENT
    "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;TRAJ_LIBRARY=$<TARGET_FILE:traj_c_shared>;PYTHONDONTWRITEBYTECODE=1")
endif()

# The golden test: every shipped scenario through summary, run and table, byte for byte
# against tests/golden/expected/ (tests/golden/README.md: how a change records it anew).
if(TRAJ_REFERENCE_PYTHON)
  add_test(NAME golden COMMAND ${TRAJ_REFERENCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_golden.py
                               $<TARGET_FILE:traj> ${PROJECT_SOURCE_DIR})
  set_tests_properties(golden PROPERTIES TIMEOUT 300)
endif()

# Hardening (docs/development.md "Hardening"): numerical extremes and output safety, each
# case bounded in time so a hang fails instead of stalling CI.
file(GLOB TRAJ_HARDENING_TESTS CONFIGURE_DEPENDS hardening/*.cpp)
traj_test(traj_hardening_tests TIMEOUT 120 ${TRAJ_HARDENING_TESTS} support/run_traj.cpp)
add_dependencies(traj_hardening_tests traj)

# The bad-input corpus: one ctest test per tests/bad_inputs/NAME.json, checked
# against NAME.expect by check.sh (exit code, message, one line, no output).
file(GLOB TRAJ_BAD_INPUTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/*.json)
foreach(bad ${TRAJ_BAD_INPUTS})
  get_filename_component(stem ${bad} NAME_WE)
  add_test(NAME bad_input.${stem} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/check.sh $<TARGET_FILE:traj> ${bad})
  set_tests_properties(bad_input.${stem} PROPERTIES TIMEOUT 60)
endforeach()

# Shell completion: the generated bash script's candidates for typical command
# lines (subcommands, options, option values, scenario keys after --set/--vary).
add_test(NAME completion.bash COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/completion/check_bash.sh
                                      ${PROJECT_BINARY_DIR}/completions/traj.bash ${PROJECT_BINARY_DIR}/completions/_traj)
set_tests_properties(completion.bash PROPERTIES TIMEOUT 60)

# --shard: four shards through GNU parallel concatenate to the single run
# (skips, 77, without parallel); --shard auto from Slurm/Kubernetes variables.
foreach(mode parallel auto)
  add_test(NAME shard.${mode} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/shard/check_shards.sh $<TARGET_FILE:traj>
                                      ${PROJECT_SOURCE_DIR}/scenarios/same_level_si.json ${mode})
  set_tests_properties(shard.${mode} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()

# Every ```sh block of README.md and docs/*.md runs against the built traj and
# its `# →` lines are checked (docs/development.md, "Documentation examples").
if(TRAJ_REFERENCE_PYTHON)
  add_test(NAME doc_examples COMMAND ${TRAJ_REFERENCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_examples.py
                                     $<TARGET_FILE:traj> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/doc_examples)
  set_tests_properties(doc_examples PROPERTIES TIMEOUT 300)  # ~110 traj runs: 5 s in Release, 80 s under ASan on a busy 2-core machine
else()
  message(STATUS "python3 not found: the documentation examples test doc_examples is not registered")
endif()
