# liggghts-crush: LIGGGHTS extension for impact crushing (GPL-2.0-or-later).
cmake_minimum_required(VERSION 3.25)
project(liggghts_crush VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CrushDependencies)    # Eigen3, voro++, Boost.Math, GTest, CLI11, nlohmann_json, VTK, MPI
include(LiggghtsHeaders)      # staged LIGGGHTS headers + generated style headers -> target liggghts::liggghts

# Warnings for our own code only; LIGGGHTS and other libraries come in as system headers.
add_library(crush_warnings INTERFACE)
target_compile_options(crush_warnings INTERFACE -Wall -Wextra)

add_subdirectory(src/model)
add_subdirectory(src/liggghts)
add_subdirectory(src/tools)
add_subdirectory(post)
add_subdirectory(bench)

add_executable(liggghts-crush src/main.cpp)
target_link_libraries(liggghts-crush PRIVATE crush_liggghts crush_warnings)
# The executable exports its symbols so that the style re-registration hook in
# src/liggghts/style_registry.cpp interposes on LIGGGHTS (see that file).
set_target_properties(liggghts-crush PROPERTIES ENABLE_EXPORTS ON)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
