# Command-line tools built on crush_model and crush_calibration: one executable per crush-<name>.cpp file.
file(GLOB CRUSH_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/crush-*.cpp)
foreach(src ${CRUSH_TOOL_SOURCES})
  get_filename_component(tool ${src} NAME_WE)
  add_executable(${tool} ${src})
  target_link_libraries(${tool} PRIVATE crush_model crush_calibration CLI11::CLI11 nlohmann_json::nlohmann_json crush_warnings)
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
