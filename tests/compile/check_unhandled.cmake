# The compile-time test (ctest "compile.unhandled_model"): a new alternative
# of a model variant that is not handled everywhere fails to compile, and the
# error names it. Each case copies one real header into a scratch include
# root that shadows the original, adds an alternative, and compiles a real
# source (-fsyntax-only) against it:
#   control   a complete force model (apply and its Lane) added to ForceModel: compiles
#   force     a force model without its Lane type: force_model.cpp does not compile
#   cd        a C_D law added to CdModel: drag.cpp's visit (cd_at) does not compile
#   lift      a lift model added to LiftModel: magnus.cpp's visits do not compile
#   cmake -DCXX=<compiler> -DTRAJ_SOURCE_DIR=<checkout> -DWORK=<scratch dir> -P check_unhandled.cmake
cmake_minimum_required(VERSION 3.25)
foreach(v CXX TRAJ_SOURCE_DIR WORK)
  if(NOT ${v})
    message(FATAL_ERROR "usage: cmake -DCXX=<c++> -DTRAJ_SOURCE_DIR=<checkout> -DWORK=<dir> -P check_unhandled.cmake")
  endif()
endforeach()
set(root "${TRAJ_SOURCE_DIR}")
set(failures 0)

# Compiles `source` with `header` (relative to `header_root`) replaced by its
# copy where `anchor` is replaced by `replacement`; `expect` is PASS, or the
# name the compiler's error must hold.
function(check_case name header_root header anchor replacement source expect)
  set(scratch "${WORK}/${name}")
  file(REMOVE_RECURSE "${scratch}")
  file(READ "${root}/${header_root}/${header}" text)
  string(FIND "${text}" "${anchor}" at)
  if(at EQUAL -1)
    message("compile.${name}: the anchor is no longer in ${header_root}/${header}: update this test")
    math(EXPR n "${failures} + 1")
    set(failures ${n} PARENT_SCOPE)
    return()
  endif()
  string(REPLACE "${anchor}" "${replacement}" text "${text}")
  file(WRITE "${scratch}/${header}" "${text}")
  # The scratch root is searched first. A quoted include is looked up in the
  # including file's own directory before any root, so a source beside a
  # private core header is compiled from a copy in the scratch root.
  set(compiled "${root}/${source}")
  if(header_root STREQUAL "src/core")
    get_filename_component(base "${source}" NAME)
    file(COPY_FILE "${root}/${source}" "${scratch}/${base}")
    set(compiled "${scratch}/${base}")
  endif()
  execute_process(COMMAND "${CXX}" -std=c++20 -fsyntax-only -I "${scratch}"
                          -I "${root}/include" -I "${root}/src/core" -isystem /usr/include/eigen3
                          "${compiled}"
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(expect STREQUAL "PASS")
    if(NOT rc EQUAL 0)
      string(SUBSTRING "${err}" 0 2000 head)
      message("compile.${name}: expected ${source} to compile, it did not:\n${head}")
      math(EXPR n "${failures} + 1")
      set(failures ${n} PARENT_SCOPE)
    else()
      message("compile.${name}: compiles, as it should")
    endif()
  else()
    if(rc EQUAL 0)
      message("compile.${name}: ${source} compiled with an unhandled ${expect}")
      math(EXPR n "${failures} + 1")
      set(failures ${n} PARENT_SCOPE)
    elseif(NOT err MATCHES "${expect}")
      string(SUBSTRING "${err}" 0 2000 head)
      message("compile.${name}: ${source} failed, but not on ${expect}:\n${head}")
      math(EXPR n "${failures} + 1")
      set(failures ${n} PARENT_SCOPE)
    else()
      message("compile.${name}: an unhandled ${expect} does not compile, as it should")
    endif()
  endif()
endfunction()

set(force_anchor "using ForceModel = std::variant<DragForce,")
set(complete "struct NewForce {
  using Lane = ByLane<NewForce>;
  void apply(const ForceInputs&, ForceSum&, Diagnostics*) const {}
};
using ForceModel = std::variant<NewForce, DragForce,")
set(no_lane "struct NewForce {
  void apply(const ForceInputs&, ForceSum&, Diagnostics*) const {}
};
using ForceModel = std::variant<NewForce, DragForce,")
check_case(control src/core force_model.hpp "${force_anchor}" "${complete}" src/core/force_model.cpp PASS)
check_case(force src/core force_model.hpp "${force_anchor}" "${no_lane}" src/core/force_model.cpp NewForce)
check_case(cd include traj/forces/drag.hpp "using CdModel = std::variant<ConstantCd,"
           "struct NewCd {};\nusing CdModel = std::variant<NewCd, ConstantCd," src/core/forces/drag.cpp NewCd)
check_case(lift include traj/forces/magnus.hpp "using LiftModel = std::variant<KuttaSphereLift,"
           "struct NewLift {};\nusing LiftModel = std::variant<NewLift, KuttaSphereLift," src/core/forces/magnus.cpp NewLift)

if(failures GREATER 0)
  message(FATAL_ERROR "compile: ${failures} case(s) failed")
endif()
