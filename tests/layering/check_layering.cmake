# The layering test (ctest "layering"): every #include line of the three
# layers against the rules below. Linking alone does not keep them, since
# Debian installs every dependency's headers in /usr/include, where any
# target finds them.
#   cmake -DTRAJ_SOURCE_DIR=<checkout> -P check_layering.cmake
# Rules (a target is what is between the <> or ""):
#   core   src/core/**, include/traj/** (not the io root): no nlohmann/, CLI/, fmt/, traj/io/
#   public core headers include/traj/**: no core-private header (they reach consumers)
#   io     src/io/** (with src/io/include): no CLI/, no core-private header
#   io public headers src/io/include/**: no nlohmann/ or fmt/ (private dependencies of traj_io)
#   capi   src/capi/** (traj.h): no core-private header, no CLI/, nlohmann/ or fmt/
#   cli    src/cli/**: no core-private header; CLI/ only in command_line.cpp (the
#          subcommands, the help, the man page and the completions use command_line.hpp)
#   models the core has no std::get<> (its variants are visited), and no file
#          of src/ or include/ outside the force files names a model's constants
#   fmt    src/** and tests/**: fmt/format-inl.h only in src/fmt/format.cpp, and no
#          FMT_HEADER_ONLY; the CMake files link fmt only through traj::fmt (one copy of fmt's
#          implementation in each binary)
# A core-private header is a file under src/core, named relative to src/core
# ("force_model.hpp", "integrators/dopri5.hpp") or by a relative path that
# lands there; a name that resolves first in the including file's own layer
# is not one. Exits non-zero and lists every violation.
cmake_minimum_required(VERSION 3.25)
if(NOT TRAJ_SOURCE_DIR)
  message(FATAL_ERROR "usage: cmake -DTRAJ_SOURCE_DIR=<checkout> -P check_layering.cmake")
endif()
get_filename_component(root "${TRAJ_SOURCE_DIR}" REALPATH)
set(core_private "${root}/src/core")
set(io_root "${root}/src/io/include")

set(violations 0)
set(checked 0)

# The #include targets of `file`, in `out`.
function(include_targets file out)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"][^>\"]+[>\"]")
  set(targets "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"].*$" "\\1" t "${line}")
    list(APPEND targets "${t}")
  endforeach()
  set(${out} "${targets}" PARENT_SCOPE)
endfunction()

function(violation file target why)
  file(RELATIVE_PATH rel "${root}" "${file}")
  message("layering: ${rel} includes \"${target}\": ${why}")
  math(EXPR n "${violations} + 1")
  set(violations ${n} PARENT_SCOPE)
endfunction()

# A violation that is not an #include: `what` says what the file does.
function(violation_in file what why)
  file(RELATIVE_PATH rel "${root}" "${file}")
  message("layering: ${rel} ${what}: ${why}")
  math(EXPR n "${violations} + 1")
  set(violations ${n} PARENT_SCOPE)
endfunction()

# True in `out` when `target`, included from `file` whose layer searches
# `own_roots` first, names a header under src/core.
function(is_core_private file target own_roots out)
  get_filename_component(dir "${file}" DIRECTORY)
  foreach(r IN LISTS dir own_roots)
    if(EXISTS "${r}/${target}" AND NOT IS_DIRECTORY "${r}/${target}")
      get_filename_component(resolved "${r}/${target}" REALPATH)
      starts_with("${resolved}" "${core_private}/" inside)
      set(${out} ${inside} PARENT_SCOPE)
      return()
    endif()
  endforeach()
  if(EXISTS "${core_private}/${target}" AND NOT IS_DIRECTORY "${core_private}/${target}")
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

# True in `out` when `str` begins with `prefix` (no regex: paths may hold + or .).
function(starts_with str prefix out)
  string(FIND "${str}" "${prefix}" at)
  if(at EQUAL 0)
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

set(exts hpp cpp h hh cc ipp inl)
macro(sources_of out)
  set(${out} "")
  foreach(d ${ARGN})
    foreach(e IN LISTS exts)
      file(GLOB_RECURSE found "${d}/*.${e}")
      list(APPEND ${out} ${found})
    endforeach()
  endforeach()
endmacro()

# --- core: src/core and include/traj, except the io root ----------------------
sources_of(core_files "${root}/src/core" "${root}/include/traj")
foreach(f IN LISTS core_files)
  starts_with("${f}" "${root}/include/traj/io/" in_io)
  if(in_io)
    continue()
  endif()
  starts_with("${f}" "${root}/include/" public)
  math(EXPR checked "${checked} + 1")
  include_targets("${f}" targets)
  foreach(t IN LISTS targets)
    if(t MATCHES "^(nlohmann|CLI|fmt)/" OR t MATCHES "^traj/io/")
      violation("${f}" "${t}" "the core knows nothing of JSON, the command line, fmt or io")
    elseif(public)
      is_core_private("${f}" "${t}" "${root}/include" private)
      if(private)
        violation("${f}" "${t}" "a public core header includes a private one (src/core)")
      endif()
    endif()
  endforeach()
endforeach()

# --- io: src/io, its public headers included ------------------------------------
sources_of(io_files "${root}/src/io")
foreach(f IN LISTS io_files)
  math(EXPR checked "${checked} + 1")
  starts_with("${f}" "${io_root}/" io_public)
  include_targets("${f}" targets)
  foreach(t IN LISTS targets)
    if(t MATCHES "^CLI/")
      violation("${f}" "${t}" "only the traj executable (src/cli) uses CLI11")
      continue()
    endif()
    if(io_public AND t MATCHES "^(nlohmann|fmt)/")
      violation("${f}" "${t}" "nlohmann/json and fmt are private to traj_io: not in its public headers")
      continue()
    endif()
    is_core_private("${f}" "${t}" "${root}/src/io;${io_root};${root}/include" private)
    if(private)
      violation("${f}" "${t}" "a core-private header (src/core) outside the core")
    endif()
  endforeach()
endforeach()

# --- cli: src/cli ----------------------------------------------------------------
# CLI11 costs 11-12 s in each file that includes it: only command_line.cpp does.
set(cli_files_with_cli11 command_line.cpp)
sources_of(cli_files "${root}/src/cli")
foreach(f IN LISTS cli_files)
  math(EXPR checked "${checked} + 1")
  include_targets("${f}" targets)
  get_filename_component(name "${f}" NAME)
  foreach(t IN LISTS targets)
    if(t MATCHES "^CLI/" AND NOT name IN_LIST cli_files_with_cli11)
      violation("${f}" "${t}" "CLI11 only in command_line.cpp (the others use command_line.hpp)")
      continue()
    endif()
    is_core_private("${f}" "${t}" "${root}/src/cli;${io_root};${root}/include" private)
    if(private)
      violation("${f}" "${t}" "a core-private header (src/core) outside the core")
    endif()
  endforeach()
endforeach()

# --- capi: src/capi (traj.h, libtraj), above io like the cli -----------------------
sources_of(capi_files "${root}/src/capi")
foreach(f IN LISTS capi_files)
  math(EXPR checked "${checked} + 1")
  include_targets("${f}" targets)
  foreach(t IN LISTS targets)
    if(t MATCHES "^(CLI|nlohmann|fmt)/")
      violation("${f}" "${t}" "the C interface uses the io and core libraries' public headers only")
      continue()
    endif()
    is_core_private("${f}" "${t}" "${root}/src/capi/include;${io_root};${root}/include" private)
    if(private)
      violation("${f}" "${t}" "a core-private header (src/core) outside the core")
    endif()
  endforeach()
endforeach()


# --- one model, one place ----------------------------------------------------------
# The core visits its model variants (std::visit with an overload set, or
# std::get_if where one alternative is asked for), so that a new alternative
# fails to compile where it is not handled; std::get<> would throw at run
# time instead. And a model's constants (the spin models' fits) are written
# in its force file only (src/core/forces; include/traj/forces names them in
# comments): a second copy elsewhere in src/ is a violation.
set(model_constants "2\\.333" "0\\.583" "1\\.2031" "1\\.1490" "0\\.9287" "0\\.8259" "0\\.3008" "0\\.0292"
                    "0\\.1304" "0\\.0504")
sources_of(all_src "${root}/src" "${root}/include")
foreach(f IN LISTS all_src)
  file(RELATIVE_PATH rel "${root}" "${f}")
  starts_with("${rel}" "src/core/" in_core)
  starts_with("${rel}" "include/traj/" in_public_core)
  if(in_core OR in_public_core)
    file(STRINGS "${f}" gets REGEX "std::get<")
    if(gets)
      message("layering: ${rel}: std::get<> on a variant in the core (visit it, or std::get_if)")
      math(EXPR violations "${violations} + 1")
    endif()
  endif()
  starts_with("${rel}" "src/core/forces/" in_forces)
  starts_with("${rel}" "include/traj/forces/" in_force_defs)
  if(in_forces OR in_force_defs)
    continue()
  endif()
  foreach(c IN LISTS model_constants)
    file(STRINGS "${f}" hits REGEX "(^|[^0-9.])${c}([^0-9]|$)")
    if(hits)
      string(REPLACE "\\" "" shown "${c}")
      message("layering: ${rel}: names a force model's constant (${shown}) outside src/core/forces")
      math(EXPR violations "${violations} + 1")
    endif()
  endforeach()
endforeach()

# --- fmt: its implementation compiled once (src/fmt/format.cpp, the library traj_fmt) ------
sources_of(all_files "${root}/src" "${root}/include" "${root}/tests" "${root}/bench" "${root}/fuzz")
foreach(f IN LISTS all_files)
  include_targets("${f}" targets)
  if("fmt/format-inl.h" IN_LIST targets AND NOT f STREQUAL "${root}/src/fmt/format.cpp")
    violation("${f}" "fmt/format-inl.h" "fmt's implementation is compiled once, in src/fmt/format.cpp")
  endif()
  file(STRINGS "${f}" defines REGEX "^[ \t]*#[ \t]*define[ \t]+FMT_HEADER_ONLY")
  if(defines)
    violation_in("${f}" "defines FMT_HEADER_ONLY" "header-only fmt compiles its implementation again (link traj::fmt)")
  endif()
endforeach()
file(GLOB_RECURSE cmake_files "${root}/CMakeLists.txt" "${root}/*/CMakeLists.txt" "${root}/cmake/*.cmake")
foreach(f IN LISTS cmake_files)
  starts_with("${f}" "${root}/build" in_build)
  if(in_build)
    continue()
  endif()
  file(STRINGS "${f}" lines REGEX "fmt::fmt|FMT_HEADER_ONLY")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "\\$<TARGET_PROPERTY:fmt::fmt,INTERFACE_INCLUDE_DIRECTORIES>" "" rest "${line}")
    string(REGEX REPLACE "#.*$" "" rest "${rest}")
    if(rest MATCHES "fmt::fmt|FMT_HEADER_ONLY")
      violation_in("${f}" "names fmt::fmt" "link traj::fmt, the one compiled copy of fmt (not the shared or header-only fmt)")
    endif()
  endforeach()
endforeach()

if(checked LESS 50)
  message(FATAL_ERROR "layering: only ${checked} files found under ${root}: wrong TRAJ_SOURCE_DIR?")
endif()
if(violations GREATER 0)
  message(FATAL_ERROR "layering: ${violations} violation(s): includes across a layer boundary, fmt, std::get<> or model constants (${checked} files checked)")
endif()
message("layering: ${checked} files, every include within its layer")
