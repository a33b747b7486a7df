# crush_calibration: fits of the Tavares breakage model to laboratory data and to impact tests
# simulated by running the plate deck as processes (docs/calibration.md). Built on crush_model;
# crush_model never uses it. NLopt does the fits.
file(GLOB CRUSH_CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(crush_calibration STATIC ${CRUSH_CALIBRATION_SOURCES})
target_include_directories(crush_calibration PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(crush_calibration PUBLIC crush_model PRIVATE nlopt::nlopt_cxx crush_warnings)
