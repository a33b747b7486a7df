# Command-line tools built on crush_model: one executable per crush-<name>.cpp file, and
# crush-calibrate from calibrate/ (one file per sub-command, as post/), built on crush_calibration.
file(GLOB CRUSH_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/crush-*.cpp)
foreach(src ${CRUSH_TOOL_SOURCES})
  get_filename_component(tool ${src} NAME_WE)
  add_executable(${tool} ${src})
  target_link_libraries(${tool} PRIVATE crush_model CLI11::CLI11 nlohmann_json::nlohmann_json crush_warnings)
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()

file(GLOB CRUSH_CALIBRATE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/calibrate/*.cpp)
add_executable(crush-calibrate ${CRUSH_CALIBRATE_SOURCES})
target_link_libraries(crush-calibrate PRIVATE crush_calibration crush_model CLI11::CLI11 nlohmann_json::nlohmann_json
                      crush_warnings)
set_target_properties(crush-calibrate PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
