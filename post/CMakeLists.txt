# crush-post: product measures, batch statistics, plots (gnuplot), event summaries and fragment
# pictures (VTK) from the files a run writes. Output goes to build/crush-post.
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore FiltersGeometry FiltersSources IOXML IOImage
             RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType InteractionStyle)
file(GLOB CRUSH_POST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(crush-post ${CRUSH_POST_SOURCES})
target_include_directories(crush-post PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(crush-post PRIVATE crush_model crush_calibration CLI11::CLI11 nlohmann_json::nlohmann_json
                      VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeometry VTK::FiltersSources
                      VTK::IOXML VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2
                      VTK::RenderingAnnotation VTK::RenderingFreeType VTK::InteractionStyle
                      crush_warnings)
set_target_properties(crush-post PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
vtk_module_autoinit(TARGETS crush-post MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
                    VTK::InteractionStyle)
