# Benchmarks and accuracy measurements, run by hand (not part of ctest).
add_executable(progeny_accuracy progeny_accuracy.cpp)
target_link_libraries(progeny_accuracy PRIVATE crush_model crush_warnings)

add_executable(split_fill split_fill.cpp)
target_link_libraries(split_fill PRIVATE crush_model crush_warnings)

# Lower bound on the inscribed spheres a clump needs for a surface distance (NLopt).
add_executable(clump_bound clump_bound.cpp)
target_link_libraries(clump_bound PRIVATE crush_model nlopt::nlopt_cxx crush_warnings)

add_executable(breakage_event breakage_event.cpp)
target_link_libraries(breakage_event PRIVATE crush_model CLI11::CLI11 crush_warnings)

# Student-t quantiles (Boost.Math, as crush-post) for bench/rotor_product.sh.
add_executable(student_t student_t.cpp)
target_link_libraries(student_t PRIVATE crush_model crush_warnings)

# Speed against error of the settings of a scene (bench/speed_error.sh): Welch tests, Boost.Math.
add_executable(compare_settings compare_settings.cpp)
target_link_libraries(compare_settings PRIVATE boost::math crush_warnings)
