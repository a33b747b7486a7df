# crush_liggghts: the glue between LIGGGHTS and crush_model (the only code that includes LIGGGHTS).
file(GLOB CRUSH_GLUE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(crush_liggghts STATIC ${CRUSH_GLUE_SOURCES})
target_include_directories(crush_liggghts PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(crush_liggghts PUBLIC liggghts::liggghts crush_model ${CMAKE_DL_LIBS}
                      PRIVATE crush_warnings VTK::ParallelMPI)
