# crush_model: the physics and geometry, plain C++17 with Eigen, voro++, Boost.Math and NLopt
# (the surface clump's refinement, clump.cpp).
# No LIGGGHTS, no MPI and no calibration (src/calibration builds on this library, never the
# other way), so everything is testable on its own.
file(GLOB CRUSH_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(crush_model STATIC ${CRUSH_MODEL_SOURCES})
target_include_directories(crush_model PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(crush_model PUBLIC Eigen3::Eigen voro::voro boost::math PRIVATE crush_warnings nlopt::nlopt_cxx
                      VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry)  # VTK: reading STL files (stl.cpp)
target_compile_definitions(crush_model PRIVATE CRUSH_VERSION="${PROJECT_VERSION}")
# Where the decks are (deck_root.cpp): the installed share folder relative to the executable's
# prefix, else this source tree.
set_source_files_properties(deck_root.cpp PROPERTIES COMPILE_DEFINITIONS
                            "CRUSH_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\";CRUSH_INSTALL_DATADIR=\"${CMAKE_INSTALL_DATADIR}/liggghts-crush\"")
