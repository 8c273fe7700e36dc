# libFuzzer targets, one file per target: fuzz/fuzz_<name>.cpp -> executable fuzz_<name>.
# Configured only with -DTRAJ_FUZZ=ON and clang (see docs/development.md "Fuzzing"); the
# whole project is then compiled with -fsanitize=fuzzer-no-link,address,undefined
# so coverage reaches traj_io and traj_core.
file(GLOB TRAJ_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${TRAJ_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE traj::io nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  traj_warnings(${name})
endforeach()
