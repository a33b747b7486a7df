# Command-line tests of crush-post on synthetic run files (JSON answers, PNG/SVG/VTP validity,
# file:line errors with nothing written).
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOXMLParser)
add_executable(test_post_cli test_post_cli.cpp)
target_link_libraries(test_post_cli PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json
                      VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOXMLParser crush_warnings)
target_compile_definitions(test_post_cli PRIVATE CRUSH_POST_EXE="$<TARGET_FILE:crush-post>")
add_dependencies(test_post_cli crush-post)
gtest_discover_tests(test_post_cli DISCOVERY_TIMEOUT 60)
