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
# The dev preset (CMakePresets.json) compiles through ccache when it is installed; an
# explicit -DCMAKE_CXX_COMPILER_LAUNCHER wins.
option(TRAJ_CCACHE "Compile through ccache when it is installed" OFF)
if(TRAJ_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(TRAJ_CCACHE_PROGRAM ccache)
  if(TRAJ_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${TRAJ_CCACHE_PROGRAM}")
  endif()
endif()
# How the traj executable links its runtime (docs/development.md "Benchmarks"): "static"
# (static-pie, no shared libraries: the fastest start-up), "static-runtime" (libstdc++ and
# libgcc static, glibc shared) or "dynamic". fmt is always compiled in (traj_fmt below),
# since Debian ships no static libfmt.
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

function(traj_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # The ensemble's SIMD lanes (src/core/lanes.hpp) pass 64-byte vectors by
  # value, whose ABI differs with and without AVX-512: GCC notes it on every
  # such function. They are all inlined into the one function built per
  # instruction set, so no call crosses between the two. Clang (the fuzz
  # build) warns the same and takes the same flag.
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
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

# --- fmt, compiled once: src/fmt/format.cpp holds fmt's implementation (Debian's
# fmt/format-inl.h), and every other file includes only its declarations. Debian
# ships no static libfmt, and header-only mode compiled the implementation again
# in each of ~35 files (4-5 s each). Whatever uses fmt links traj::fmt (never
# fmt::fmt, the shared library, nor fmt::fmt-header-only), so each binary holds
# exactly one copy, and the static traj stays static.
add_library(traj_fmt STATIC src/fmt/format.cpp)
add_library(traj::fmt ALIAS traj_fmt)
target_include_directories(traj_fmt SYSTEM PUBLIC $<TARGET_PROPERTY:fmt::fmt,INTERFACE_INCLUDE_DIRECTORIES>)
traj_warnings(traj_fmt)

# --- core: physics, numerics, closed forms. No JSON, no CLI, no fmt. -------
file(GLOB_RECURSE TRAJ_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(traj_core STATIC ${TRAJ_CORE_SOURCES})
add_library(traj::core ALIAS traj_core)
target_include_directories(traj_core PUBLIC include PRIVATE src/core)
target_link_libraries(traj_core PUBLIC Eigen3::Eigen)
traj_warnings(traj_core)
# The lanes' square roots as one vector instruction, without a call to set
# errno (which nothing reads) for a negative argument in any lane; and no
# fused multiply-adds where the instruction set has them, so each lane
# computes what the one-trajectory code (built for the baseline, which has
# none) computes, to the last bit.
set_source_files_properties(src/core/ensemble.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-ffp-contract=off")

# --- io: scenarios, units, tables, motors, writers. The only JSON user. -----
# The standard drag functions of data/ (docs/physics.md "Standard drag functions") are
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

# The Sobol' direction numbers of --sampler sobol (data/sobol_joe_kuo.txt, Joe & Kuo's
# new-joe-kuo-6.21201, its first 64 dimensions) are built in the same way.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/data/sobol_joe_kuo.txt")
file(READ "${PROJECT_SOURCE_DIR}/data/sobol_joe_kuo.txt" TRAJ_SOBOL_TEXT)
file(CONFIGURE OUTPUT "${PROJECT_BINARY_DIR}/generated/traj_sobol_directions.inc" @ONLY
     CONTENT "// Generated by CMake from data/sobol_joe_kuo.txt.\nR\"traj_sobol(@TRAJ_SOBOL_TEXT@)traj_sobol\"\n")

file(GLOB_RECURSE TRAJ_IO_SOURCES CONFIGURE_DEPENDS src/io/*.cpp)
add_library(traj_io STATIC ${TRAJ_IO_SOURCES})
add_library(traj::io ALIAS traj_io)
target_include_directories(traj_io PUBLIC src/io/include PRIVATE src/io "${PROJECT_BINARY_DIR}/generated")
target_link_libraries(traj_io PUBLIC traj::core PRIVATE traj::fmt nlohmann_json::nlohmann_json)
traj_warnings(traj_io)

# --- the traj executable. The only CLI11 user. ------------------------------
file(GLOB TRAJ_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(traj ${TRAJ_CLI_SOURCES})
target_include_directories(traj PRIVATE src/cli)
find_package(Threads REQUIRED)
target_link_libraries(traj PRIVATE traj::io traj::fmt CLI11::CLI11 Threads::Threads)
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

# --- install and package (README "Install"). -----------------------------------
# bin/traj; its man page; data/ (drag tables, motors) in share/traj/data; the
# scenarios as examples in share/doc/traj/examples/scenarios, with a data/ link
# beside them so their "../data/..." paths resolve as in the source tree.
include(GNUInstallDirs)
# Where the data files a scenario names are searched last (io::find_data_file).
set_source_files_properties(src/io/tables.cpp PROPERTIES COMPILE_DEFINITIONS
  "TRAJ_INSTALL_DATADIR=\"${CMAKE_INSTALL_FULL_DATADIR}/traj/data\"")
set(TRAJ_EXAMPLES_DOCDIR "${CMAKE_INSTALL_DOCDIR}/examples")
file(RELATIVE_PATH TRAJ_EXAMPLES_FROM_BIN "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DOCDIR}/examples")
set_source_files_properties(src/cli/manual.cpp PROPERTIES COMPILE_DEFINITIONS
  "TRAJ_EXAMPLES_DOCDIR=\"${TRAJ_EXAMPLES_DOCDIR}\";TRAJ_EXAMPLES_FROM_BIN=\"${TRAJ_EXAMPLES_FROM_BIN}\"")

# traj(1) from the same CLI11 definitions as --help (src/cli/manual.cpp), gzipped as
# Debian installs man pages.
set(TRAJ_MANPAGE "${PROJECT_BINARY_DIR}/traj.1")
add_custom_command(OUTPUT "${TRAJ_MANPAGE}" "${TRAJ_MANPAGE}.gz"
                   COMMAND traj manpage -o "${TRAJ_MANPAGE}"
                   COMMAND gzip -9nkf "${TRAJ_MANPAGE}"
                   DEPENDS traj
                   COMMENT "Writing the man page traj.1" VERBATIM)
add_custom_target(traj_manpage ALL DEPENDS "${TRAJ_MANPAGE}" "${TRAJ_MANPAGE}.gz")

install(TARGETS traj RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES "${TRAJ_MANPAGE}.gz" DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/traj/data)
install(DIRECTORY scenarios DESTINATION ${TRAJ_EXAMPLES_DOCDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs FILES_MATCHING PATTERN "*.svg" PATTERN "*.md")
file(RELATIVE_PATH TRAJ_EXAMPLES_DATA_LINK "${CMAKE_INSTALL_FULL_DOCDIR}/examples"
     "${CMAKE_INSTALL_FULL_DATADIR}/traj/data")
install(CODE "file(CREATE_LINK \"${TRAJ_EXAMPLES_DATA_LINK}\"
  \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${TRAJ_EXAMPLES_DOCDIR}/data\" SYMBOLIC)
message(STATUS \"Installing: \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${TRAJ_EXAMPLES_DOCDIR}/data -> ${TRAJ_EXAMPLES_DATA_LINK}\")")

# cpack -G DEB: build/traj_VERSION_ARCH.deb (tests/package checks it).
if(TRAJ_TOP_LEVEL)
  set(CPACK_PACKAGE_NAME traj)
  set(CPACK_PACKAGE_VENDOR "traj")
  set(TRAJ_DEB_MAINTAINER "traj maintainers <maintainers@traj.invalid>" CACHE STRING
      "The Maintainer field of the .deb (Name <address>)")
  set(CPACK_PACKAGE_CONTACT "${TRAJ_DEB_MAINTAINER}")
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "projectile trajectory calculator (closed forms, drag, spin, rockets)")
  # The extended description below the summary line (CPack indents each line).
  string(CONCAT CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "traj computes projectile flights from JSON scenarios: the closed forms without\n"
    "drag, and an integrator with drag (standard drag functions, C_D tables),\n"
    "wind, atmosphere, spin (Magnus lift), Earth's rotation, rockets with staging\n"
    "and recovery devices. It writes summaries, trajectories and range tables as\n"
    "CSV or JSON, SVG plots, firing solutions, sweeps and Monte Carlo dispersion.")
  set(CPACK_DEBIAN_PACKAGE_SECTION science)
  set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
  set(CPACK_STRIP_FILES ON)
  # Depends: none for the static-pie traj (it loads no shared library); otherwise computed
  # by dpkg-shlibdeps (libc6 for static-runtime). CPack runs `file` on every packaged file
  # to find the ELF ones (20 s under load), so only when there is something to find.
  if(TRAJ_LINK STREQUAL "static" AND NOT TRAJ_SANITIZE AND NOT TRAJ_FUZZ)
    set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)
  else()
    set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  endif()
  set(CPACK_GENERATOR DEB)
  include(CPack)
endif()

# --- shell completions: written by traj itself (traj completion bash|zsh) from
# its option definitions and the table of scenario keys, so they cannot drift.
set(TRAJ_COMPLETIONS_DIR "${PROJECT_BINARY_DIR}/completions")
add_custom_command(
  OUTPUT "${TRAJ_COMPLETIONS_DIR}/traj.bash" "${TRAJ_COMPLETIONS_DIR}/_traj"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${TRAJ_COMPLETIONS_DIR}"
  COMMAND traj completion bash -o "${TRAJ_COMPLETIONS_DIR}/traj.bash"
  COMMAND traj completion zsh -o "${TRAJ_COMPLETIONS_DIR}/_traj"
  DEPENDS traj
  COMMENT "Generating the bash and zsh completions"
  VERBATIM)
add_custom_target(traj_completions ALL DEPENDS "${TRAJ_COMPLETIONS_DIR}/traj.bash" "${TRAJ_COMPLETIONS_DIR}/_traj")
install(FILES "${TRAJ_COMPLETIONS_DIR}/traj.bash" DESTINATION share/bash-completion/completions RENAME traj)
install(FILES "${TRAJ_COMPLETIONS_DIR}/_traj" DESTINATION share/zsh/vendor-completions)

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
