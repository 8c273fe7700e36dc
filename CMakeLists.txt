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

# The libraries (docs/library.md): static by default; -DBUILD_SHARED_LIBS=ON builds
# libtraj_core, libtraj_io and libtraj (the C interface) as shared libraries that
# export only the installed headers' API (namespace traj TRAJ_API, traj.h): everything
# else is compiled with hidden visibility. The test executables reach private
# symbols, so a shared build builds none, and its traj links the shared libraries.
option(BUILD_SHARED_LIBS "Build the traj libraries as shared libraries" OFF)
if(BUILD_SHARED_LIBS)
  set(CMAKE_CXX_VISIBILITY_PRESET hidden)
  set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(TRAJ_BUILD_TESTS)
    message(STATUS "BUILD_SHARED_LIBS=ON: the tests need the libraries' private symbols and are not built")
    set(TRAJ_BUILD_TESTS OFF CACHE BOOL "Build the test suite" FORCE)
  endif()
  if(NOT TRAJ_LINK STREQUAL "dynamic")
    message(STATUS "BUILD_SHARED_LIBS=ON: the traj executable links the shared libraries (TRAJ_LINK=dynamic)")
    set(TRAJ_LINK dynamic CACHE STRING "Link of the traj executable: static, static-runtime or dynamic" FORCE)
  endif()
endif()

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

# ThreadSanitizer, for the C interface's threads check (tests/capi/check_tsan.sh). The
# ensemble's target_clones resolvers run while the program is relocated, before
# TSan's runtime is up, and crash when instrumented: that one file is built without it
# (its state is per call; the callers around it are instrumented).
option(TRAJ_TSAN "Build with ThreadSanitizer (tests/capi/check_tsan.sh)" OFF)
if(TRAJ_TSAN)
  add_compile_options(-fsanitize=thread -g)
  add_link_options(-fsanitize=thread)
endif()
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
target_include_directories(traj_fmt SYSTEM PUBLIC $<BUILD_INTERFACE:$<TARGET_PROPERTY:fmt::fmt,INTERFACE_INCLUDE_DIRECTORIES>>)
set_target_properties(traj_fmt PROPERTIES EXPORT_NAME fmt)
traj_warnings(traj_fmt)
# The static libraries are position-independent, so that libtraj.so (below) can hold
# them; without semantic interposition GCC still inlines their global functions.
function(traj_pic target)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  endif()
endfunction()
traj_pic(traj_fmt)

# --- core: physics, numerics, closed forms. No JSON, no CLI, no fmt. -------
file(GLOB_RECURSE TRAJ_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(traj_core ${TRAJ_CORE_SOURCES})
add_library(traj::core ALIAS traj_core)
target_include_directories(traj_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                           PRIVATE src/core)
set_target_properties(traj_core PROPERTIES EXPORT_NAME core VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_link_libraries(traj_core PUBLIC Eigen3::Eigen)
traj_warnings(traj_core)
traj_pic(traj_core)
# The lanes' square roots as one vector instruction, without a call to set
# errno (which nothing reads) for a negative argument in any lane; and no
# fused multiply-adds where the instruction set has them, so each lane
# computes what the one-trajectory code (built for the baseline, which has
# none) computes, to the last bit.
set_source_files_properties(src/core/ensemble.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-ffp-contract=off")
if(TRAJ_TSAN)
  set_property(SOURCE src/core/ensemble.cpp APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=thread)
endif()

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
add_library(traj_io ${TRAJ_IO_SOURCES})
add_library(traj::io ALIAS traj_io)
target_include_directories(traj_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src/io/include>
                           PRIVATE src/io "${PROJECT_BINARY_DIR}/generated")
# nlohmann/json is header-only and private: an installed traj_io does not ask for it.
target_link_libraries(traj_io PUBLIC traj::core PRIVATE traj::fmt $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
set_target_properties(traj_io PROPERTIES EXPORT_NAME io VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
traj_warnings(traj_io)
traj_pic(traj_io)

# --- the C interface (src/capi/include/traj.h): libtraj, over traj_io. ------
add_library(traj_c src/capi/traj_c.cpp)
add_library(traj::c ALIAS traj_c)
target_include_directories(traj_c PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src/capi/include>)
target_link_libraries(traj_c PRIVATE traj::io)
target_compile_definitions(traj_c PRIVATE TRAJ_VERSION_STRING="${PROJECT_VERSION}")
set_target_properties(traj_c PROPERTIES OUTPUT_NAME traj EXPORT_NAME c VERSION ${PROJECT_VERSION}
                                        SOVERSION ${PROJECT_VERSION_MAJOR})
traj_warnings(traj_c)
# A static build has libtraj.so too, for what loads a library at run time (C#, Godot,
# Python's ctypes: python/traj) and for C programs that link -ltraj without the C++
# runtime: the static libraries inside it, its only exports the traj_* functions of traj.h.
set(TRAJ_LIBRARY_TARGETS traj_core traj_io traj_c traj_fmt)
# (Not in a sanitizer build: a shared library there needs the sanitizers' runtime loaded first.)
if(NOT BUILD_SHARED_LIBS AND NOT TRAJ_SANITIZE AND NOT TRAJ_FUZZ AND NOT TRAJ_TSAN)
  add_library(traj_c_shared SHARED src/capi/traj_c.cpp)
  target_include_directories(traj_c_shared PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src/capi/include>)
  target_link_libraries(traj_c_shared PRIVATE traj::io)
  target_compile_definitions(traj_c_shared PRIVATE TRAJ_VERSION_STRING="${PROJECT_VERSION}")
  set_target_properties(traj_c_shared PROPERTIES OUTPUT_NAME traj EXPORT_NAME c_shared VERSION ${PROJECT_VERSION}
                        SOVERSION ${PROJECT_VERSION_MAJOR} CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  # The C++ runtime inside it too: a C program, or a Python, loads it with libc alone
  # (the .deb's one dependency, below).
  target_link_options(traj_c_shared PRIVATE -static-libstdc++ -static-libgcc -Wl,--exclude-libs,ALL
                      -Wl,--version-script=${PROJECT_SOURCE_DIR}/cmake/libtraj.map -Wl,--no-undefined -Wl,-O1)
  set_property(TARGET traj_c_shared APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/libtraj.map)
  traj_warnings(traj_c_shared)
  list(APPEND TRAJ_LIBRARY_TARGETS traj_c_shared)
endif()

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
if(BUILD_SHARED_LIBS)
  set_target_properties(traj PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  # Each library finds the ones under it beside itself, wherever the prefix is.
  set_target_properties(traj_io traj_c PROPERTIES INSTALL_RPATH "$ORIGIN")
endif()

# The libraries, their headers, a CMake package (find_package(traj CONFIG): traj::core,
# traj::io, traj::c) and traj.pc (pkg-config: the C interface; docs/library.md).
install(TARGETS ${TRAJ_LIBRARY_TARGETS} EXPORT trajTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/traj DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY src/io/include/traj/io DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/traj)
install(FILES src/capi/include/traj.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
include(CMakePackageConfigHelpers)
set(TRAJ_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/traj)
install(EXPORT trajTargets NAMESPACE traj:: DESTINATION ${TRAJ_CMAKEDIR})
configure_package_config_file(cmake/trajConfig.cmake.in "${PROJECT_BINARY_DIR}/trajConfig.cmake"
                              INSTALL_DESTINATION ${TRAJ_CMAKEDIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/trajConfigVersion.cmake" COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/trajConfig.cmake" "${PROJECT_BINARY_DIR}/trajConfigVersion.cmake"
        DESTINATION ${TRAJ_CMAKEDIR})
# The Python module (python/traj: ctypes over libtraj.so), where Debian's python3 looks.
set(TRAJ_PYTHON_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the Python module traj (relative to the prefix: it finds libtraj.so from there)")
install(DIRECTORY python/traj DESTINATION ${TRAJ_PYTHON_DIR} PATTERN "__pycache__" EXCLUDE)
# pkg-config: -ltraj, and with --static the libraries under it and the C++ runtime.
if(BUILD_SHARED_LIBS)
  set(TRAJ_PC_LIBS_PRIVATE "-ltraj_io -ltraj_core -lstdc++ -lm")
else()
  set(TRAJ_PC_LIBS_PRIVATE "-ltraj_io -ltraj_core -ltraj_fmt -lstdc++ -lm")
endif()
# Relocatable: the prefix is found from the .pc file's own place (cmake --install --prefix, DESTDIR).
file(RELATIVE_PATH TRAJ_PC_TO_PREFIX "${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig" "${CMAKE_INSTALL_PREFIX}")
configure_file(cmake/traj.pc.in "${PROJECT_BINARY_DIR}/traj.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/traj.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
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
  if(TRAJ_LINK STREQUAL "static" AND NOT TRAJ_SANITIZE AND NOT TRAJ_FUZZ AND NOT BUILD_SHARED_LIBS)
    set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)
    # libtraj.so (the C interface, with the C++ runtime linked in) needs glibc alone.
    # python3: for the Python module in lib/python3/dist-packages/traj (Debian policy; lintian).
    set(CPACK_DEBIAN_PACKAGE_DEPENDS "libc6, python3")
  else()
    set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
    set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3")  # with what dpkg-shlibdeps finds
  endif()
  set(CPACK_GENERATOR DEB)
  # libtraj.so: a shlibs file and the ldconfig trigger (lintian's no-shlibs, lacks-ldconfig-trigger).
  set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
  set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY ">=")
  set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${PROJECT_SOURCE_DIR}/packaging/triggers")
  set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
  # The Debian changelog of a native package, usr/share/doc/traj/changelog.gz, from
  # packaging/changelog.Debian.in with the maintainer above.
  configure_file(packaging/changelog.Debian.in "${PROJECT_BINARY_DIR}/changelog" @ONLY)
  add_custom_command(OUTPUT "${PROJECT_BINARY_DIR}/changelog.gz"
                     COMMAND gzip -9nkf "${PROJECT_BINARY_DIR}/changelog"
                     DEPENDS "${PROJECT_BINARY_DIR}/changelog" VERBATIM)
  add_custom_target(traj_changelog ALL DEPENDS "${PROJECT_BINARY_DIR}/changelog.gz")
  install(FILES "${PROJECT_BINARY_DIR}/changelog.gz" DESTINATION ${CMAKE_INSTALL_DOCDIR})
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
