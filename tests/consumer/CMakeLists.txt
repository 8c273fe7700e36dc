# An out-of-tree program built against an installed traj (tests/consumer/check_consumer.sh
# installs one into a scratch prefix and builds this with -DCMAKE_PREFIX_PATH=PREFIX):
# the C++ API through find_package(traj), as docs/library.md shows it, and the C program
# against the static C library (traj::c). The script builds the C program again with
# pkg-config alone, against libtraj.so.
cmake_minimum_required(VERSION 3.25)
project(traj_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(traj CONFIG REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE traj::io)
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
# A C program on the static libtraj.a: CMake links it with the C++ runtime it needs.
add_executable(c_consumer_static consumer.c)
target_link_libraries(c_consumer_static PRIVATE traj::c m)
target_compile_options(c_consumer_static PRIVATE -Wall -Wextra -Wpedantic -Werror)
set_target_properties(c_consumer_static PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
