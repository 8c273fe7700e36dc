traj_require(benchmark libbenchmark-dev)
find_package(Boost 1.74 QUIET)
if(NOT Boost_FOUND)
  message(FATAL_ERROR "Boost not found: apt-get install libboost-dev")
endif()
file(GLOB TRAJ_BENCH_SOURCES CONFIGURE_DEPENDS *.cpp)
if(TRAJ_BENCH_SOURCES)
  add_executable(traj_bench ${TRAJ_BENCH_SOURCES})
  # traj::io for the G7 table and the motor file of the bullet and rocket cases
  target_link_libraries(traj_bench PRIVATE traj::io benchmark::benchmark Boost::headers)
  target_compile_definitions(traj_bench PRIVATE TRAJ_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  traj_warnings(traj_bench)
endif()

# Loop driver for callgrind instruction counts (see loop/golf_loop.cpp).
add_executable(traj_golf_loop loop/golf_loop.cpp)
target_include_directories(traj_golf_loop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(traj_golf_loop PRIVATE traj::core Boost::headers)
traj_warnings(traj_golf_loop)
