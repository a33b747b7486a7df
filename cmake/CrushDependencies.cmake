# Finds every library the project uses; each failure names the Debian package to install.

function(crush_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "liggghts-crush: ${what} not found. Install the Debian package: apt-get install ${package}")
  endif()
endfunction()

find_package(Eigen3 3.3 QUIET NO_MODULE)
crush_require(Eigen3_FOUND "Eigen3" libeigen3-dev)

find_path(VORO_INCLUDE_DIR voro++.hh PATH_SUFFIXES voro++)
find_library(VORO_LIBRARY voro++)
crush_require(VORO_INCLUDE_DIR "voro++ headers" voro++-dev)
crush_require(VORO_LIBRARY "voro++ library" voro++-dev)
add_library(voro::voro UNKNOWN IMPORTED)
set_target_properties(voro::voro PROPERTIES IMPORTED_LOCATION ${VORO_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${VORO_INCLUDE_DIR})

find_path(BOOST_MATH_INCLUDE_DIR boost/math/special_functions/beta.hpp)
crush_require(BOOST_MATH_INCLUDE_DIR "Boost.Math" libboost-math-dev)
add_library(boost::math INTERFACE IMPORTED)
set_target_properties(boost::math PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${BOOST_MATH_INCLUDE_DIR})

# NLopt (C++ API nlopt.hpp): derivative-free optimisers of the calibration (src/calibration/calibration).
find_path(NLOPT_INCLUDE_DIR nlopt.hpp)
find_library(NLOPT_CXX_LIBRARY nlopt_cxx)
crush_require(NLOPT_INCLUDE_DIR "NLopt C++ headers (nlopt.hpp)" libnlopt-cxx-dev)
crush_require(NLOPT_CXX_LIBRARY "NLopt C++ library (libnlopt_cxx)" libnlopt-cxx-dev)
add_library(nlopt::nlopt_cxx UNKNOWN IMPORTED)
set_target_properties(nlopt::nlopt_cxx PROPERTIES IMPORTED_LOCATION ${NLOPT_CXX_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${NLOPT_INCLUDE_DIR})

find_package(GTest QUIET)
crush_require(GTest_FOUND "GoogleTest" libgtest-dev)

find_package(CLI11 QUIET CONFIG)
crush_require(CLI11_FOUND "CLI11" libcli11-dev)

find_package(nlohmann_json 3 QUIET CONFIG)
crush_require(nlohmann_json_FOUND "nlohmann-json" nlohmann-json3-dev)

find_package(MPI QUIET COMPONENTS C CXX)
crush_require(MPI_CXX_FOUND "MPI (Open MPI)" "libopenmpi-dev openmpi-bin")
find_program(MPIEXEC_PROGRAM NAMES mpirun mpiexec)
crush_require(MPIEXEC_PROGRAM "mpirun" openmpi-bin)

find_package(VTK 9 QUIET COMPONENTS CommonCore CommonDataModel IOGeometry IOXML IOImage
             RenderingCore RenderingOpenGL2 InteractionStyle RenderingFreeType ParallelMPI)
crush_require(VTK_FOUND "VTK 9" libvtk9-dev)

# Figures (crush-post plot, series; crush-calibrate): gnuplot with the pngcairo and svg terminals;
# off-screen pictures without a display (crush-post shapes): xvfb-run and xauth.
find_program(GNUPLOT_PROGRAM gnuplot)
crush_require(GNUPLOT_PROGRAM "gnuplot" gnuplot-nox)
find_program(XVFB_RUN_PROGRAM xvfb-run)
crush_require(XVFB_RUN_PROGRAM "xvfb-run" "xvfb xauth")
