# Output files of the decks read back (VTK): particle dumps at the chosen interval of simulated time
# before and after the timestep changes, the .pvd collections with the right times, the named
# per-sphere fields, the time series' step and peak-force columns.
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOXMLParser)
add_executable(test_output_files test_output_files.cpp)
target_link_libraries(test_output_files PRIVATE GTest::gtest_main VTK::CommonCore VTK::CommonDataModel VTK::IOXML
                      VTK::IOXMLParser crush_warnings)
target_compile_definitions(test_output_files PRIVATE CRUSH_EXE="$<TARGET_FILE:liggghts-crush>"
                           CRUSH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CRUSH_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(test_output_files liggghts-crush)
gtest_discover_tests(test_output_files DISCOVERY_TIMEOUT 60 TEST_PREFIX output. PROPERTIES TIMEOUT 300)

# cmake --install into a fresh prefix, then the plate deck run from another folder (short), also
# with an own particle given as a binary STL file (its mass from the file).
add_test(NAME output.install_plate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_plate.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install)
set_tests_properties(output.install_plate PROPERTIES TIMEOUT 300)
