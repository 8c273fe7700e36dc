cmake_minimum_required(VERSION 3.25)
project(traj VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" TRAJ_TOP_LEVEL)
option(TRAJ_BUILD_TESTS "Build the test suite" ${TRAJ_TOP_LEVEL})
option(TRAJ_BUILD_BENCH "Build the Google Benchmark binaries" OFF)
option(TRAJ_WERROR "Treat warnings as errors" OFF)
option(TRAJ_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TRAJ_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; implies ASan+UBSan)" OFF)

# Every dependency is a Debian package; say which one when it is missing.
macro(traj_require pkg debian)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "${pkg} not found: apt-get install ${debian}")
  endif()
endmacro()
traj_require(Eigen3 libeigen3-dev 3.3 NO_MODULE)
traj_require(fmt libfmt-dev)
traj_require(nlohmann_json nlohmann-json3-dev 3.10)
traj_require(CLI11 libcli11-dev)

function(traj_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(TRAJ_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(TRAJ_SANITIZE OR TRAJ_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12's -Wmaybe-uninitialized misfires inside libstdc++ (std::regex,
    # std::function) once the sanitizers instrument it; the Release build keeps
    # the warning, so real cases are still caught there.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(TRAJ_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TRAJ_FUZZ needs clang (libFuzzer): CC=clang-14 CXX=clang++-14 cmake ... "
                        "(apt-get install clang-14 libclang-rt-14-dev)")
  endif()
  # Coverage instrumentation everywhere; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link -g)
endif()

# Each layer has its own include root, so a layer reaches only the headers of
# the layers below it (the layering test in tests/ checks the #include lines
# too, since Debian puts every dependency's headers in /usr/include):
#   include/            traj_core's public headers (traj/*.hpp)
#   src/core/           traj_core's private headers (integrators, forces, events)
#   src/io/include/     traj_io's public headers (traj/io/*.hpp)
#   src/io/             traj_io's private headers

# --- core: physics, numerics, closed forms. No JSON, no CLI, no fmt. -------
file(GLOB_RECURSE TRAJ_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(traj_core STATIC ${TRAJ_CORE_SOURCES})
add_library(traj::core ALIAS traj_core)
target_include_directories(traj_core PUBLIC include PRIVATE src/core)
target_link_libraries(traj_core PUBLIC Eigen3::Eigen)
traj_warnings(traj_core)

# --- io: scenarios, units, tables, motors, writers. The only JSON user. -----
file(GLOB_RECURSE TRAJ_IO_SOURCES CONFIGURE_DEPENDS src/io/*.cpp)
add_library(traj_io STATIC ${TRAJ_IO_SOURCES})
add_library(traj::io ALIAS traj_io)
target_include_directories(traj_io PUBLIC src/io/include PRIVATE src/io)
target_link_libraries(traj_io PUBLIC traj::core PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
traj_warnings(traj_io)

# --- the traj executable. The only CLI11 user. ------------------------------
file(GLOB TRAJ_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(traj ${TRAJ_CLI_SOURCES})
target_include_directories(traj PRIVATE src/cli)
find_package(Threads REQUIRED)
target_link_libraries(traj PRIVATE traj::io fmt::fmt CLI11::CLI11 Threads::Threads)
traj_warnings(traj)

install(TARGETS traj RUNTIME DESTINATION bin)

if(TRAJ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TRAJ_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TRAJ_FUZZ)
  add_subdirectory(fuzz)
endif()
