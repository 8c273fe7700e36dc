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
# How the traj executable links its runtime (README "Benchmarks"): "static"
# (static-pie, no shared libraries: the fastest start-up), "static-runtime" (libstdc++ and
# libgcc static, glibc shared) or "dynamic". fmt is always compiled in (its
# header-only form), since Debian ships no static libfmt.
set(TRAJ_LINK static CACHE STRING "Link of the traj executable: static, static-runtime or dynamic")
set_property(CACHE TRAJ_LINK PROPERTY STRINGS static static-runtime dynamic)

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
set(TRAJ_FMT fmt::fmt-header-only)

function(traj_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # The ensemble's SIMD lanes (src/core/lanes.hpp) pass 64-byte vectors by
  # value, whose ABI differs with and without AVX-512: GCC notes it on every
  # such function. They are all inlined into the one function built per
  # instruction set, so no call crosses between the two.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-psabi)
  endif()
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
# The lanes' square roots as one vector instruction, without a call to set
# errno (which nothing reads) for a negative argument in any lane.
set_source_files_properties(src/core/ensemble.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)

# --- io: scenarios, units, tables, motors, writers. The only JSON user. -----
# The standard drag functions of data/ (README "Standard drag functions") are
# built into traj_io, so an installed traj needs no data directory: their text
# becomes string literals in traj_drag_functions.inc, parsed at run time by the
# same reader as any cd_table. Editing a data file re-runs CMake.
set(TRAJ_DRAG_FUNCTIONS G1 G2 G5 G6 G7 G8 GI GS RA4)
set(TRAJ_DRAG_FUNCTION_ENTRIES "")
foreach(name IN LISTS TRAJ_DRAG_FUNCTIONS)
  string(TOLOWER "${name}" stem)
  set(csv "${PROJECT_SOURCE_DIR}/data/${stem}.csv")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${csv}")
  file(READ "${csv}" text)
  string(APPEND TRAJ_DRAG_FUNCTION_ENTRIES "    {\"${name}\", \"data/${stem}.csv\", R\"traj_csv(${text})traj_csv\"},\n")
endforeach()
file(CONFIGURE OUTPUT "${PROJECT_BINARY_DIR}/generated/traj_drag_functions.inc" @ONLY
     CONTENT "// Generated by CMake from data/*.csv: {name, file, text} of each standard drag function.\n@TRAJ_DRAG_FUNCTION_ENTRIES@")

file(GLOB_RECURSE TRAJ_IO_SOURCES CONFIGURE_DEPENDS src/io/*.cpp)
add_library(traj_io STATIC ${TRAJ_IO_SOURCES})
add_library(traj::io ALIAS traj_io)
target_include_directories(traj_io PUBLIC src/io/include PRIVATE src/io "${PROJECT_BINARY_DIR}/generated")
target_link_libraries(traj_io PUBLIC traj::core PRIVATE ${TRAJ_FMT} nlohmann_json::nlohmann_json)
traj_warnings(traj_io)

# --- the traj executable. The only CLI11 user. ------------------------------
file(GLOB TRAJ_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(traj ${TRAJ_CLI_SOURCES})
target_include_directories(traj PRIVATE src/cli)
find_package(Threads REQUIRED)
target_link_libraries(traj PRIVATE traj::io ${TRAJ_FMT} CLI11::CLI11 Threads::Threads)
if(TRAJ_SANITIZE OR TRAJ_FUZZ OR TRAJ_LINK STREQUAL "dynamic")
  # the sanitizers' runtimes need the shared libraries
elseif(TRAJ_LINK STREQUAL "static")
  # static-pie, not -static: a -static binary registers its unwind tables at
  # start and sorts them on the first exception (10^7 instructions for any
  # error or --version); static-pie finds them through PT_GNU_EH_FRAME, and
  # keeps ASLR. Needs PIE objects: Debian's g++ compiles PIE by default.
  target_link_options(traj PRIVATE -static-pie -Wl,-O1 -Wl,--gc-sections)
elseif(TRAJ_LINK STREQUAL "static-runtime")
  target_link_options(traj PRIVATE -static-libstdc++ -static-libgcc -Wl,-O1 -Wl,--as-needed)
else()
  message(FATAL_ERROR "TRAJ_LINK=${TRAJ_LINK}: expected static, static-runtime or dynamic")
endif()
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
