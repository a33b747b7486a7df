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
include(GNUInstallDirs)       # CMAKE_INSTALL_BINDIR, CMAKE_INSTALL_DATADIR (the decks: share/liggghts-crush)
include(CrushDependencies)    # Eigen3, voro++, Boost.Math, GTest, CLI11, nlohmann_json, VTK, MPI
include(LiggghtsHeaders)      # staged LIGGGHTS headers + generated style headers -> target liggghts::liggghts
include(CrushSanitize)        # -DCRUSH_SANITIZE=ON: ASan + UBSan build, tests labelled sanitize

# Warnings for our own code only; LIGGGHTS and other libraries come in as system headers.
add_library(crush_warnings INTERFACE)
target_compile_options(crush_warnings INTERFACE -Wall -Wextra)

add_subdirectory(src/model)
add_subdirectory(src/calibration)
add_subdirectory(src/liggghts)
add_subdirectory(src/tools)
add_subdirectory(post)
add_subdirectory(bench)

add_executable(liggghts-crush src/main.cpp)
target_link_libraries(liggghts-crush PRIVATE crush_liggghts crush_warnings)
# The executable exports its symbols so that the style re-registration hook in
# src/liggghts/style_registry.cpp interposes on LIGGGHTS (see that file).
set_target_properties(liggghts-crush PROPERTIES ENABLE_EXPORTS ON)

# cmake --install BUILD [--prefix DIR]: the executables in bin/, the decks (input/: includes and
# shapes), the tester meshes, the examples and the ParaView macro and state in share/liggghts-crush/,
# where liggghts-crush and crush-calibrate find them from any working directory (${crush_root},
# src/model/deck_root.h). The documentation goes to share/doc/liggghts-crush/ as the source tree
# lays it out (README.md, docs/, post/README.md, bench/results/), so that its links hold there too.
set(CRUSH_DOCDIR ${CMAKE_INSTALL_DATAROOTDIR}/doc/liggghts-crush)
install(TARGETS liggghts-crush crush-post crush-mesh crush-shape crush-calibrate
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY input meshes examples DESTINATION ${CMAKE_INSTALL_DATADIR}/liggghts-crush
        USE_SOURCE_PERMISSIONS PATTERN "*.tmp" EXCLUDE)
install(DIRECTORY post/paraview/ DESTINATION ${CMAKE_INSTALL_DATADIR}/liggghts-crush/paraview)
install(DIRECTORY docs DESTINATION ${CRUSH_DOCDIR})
install(DIRECTORY bench/results DESTINATION ${CRUSH_DOCDIR}/bench)
install(FILES README.md LICENSE DESTINATION ${CRUSH_DOCDIR})
install(FILES post/README.md DESTINATION ${CRUSH_DOCDIR}/post)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
