# crush-calibrate (docs/calibration.md): the example run, and bad input named by file, line and
# field with exit status 1. The fits themselves are tested in tests/model/test_calibration.cpp.
# In the patterns ". " stands for the message's "; " (a semicolon would split the CMake list);
# expect_error.sh puts it back. Square brackets would group list items, so none are used.
set(CALIBRATE $<TARGET_FILE:crush-calibrate>)
set(CAL_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME calibrate.example
         COMMAND ${CAL_DIR}/example.sh ${CALIBRATE} ${LIGGGHTS_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/example
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set(CRUSH_BAD_CALIBRATION
    "unknown_column|--strength|unknown_column.csv:1: unknown column 'energy' in the header. strength files have the columns size_m,fracture_energy_J_per_kg"
    "not_a_number|--strength|not_a_number.csv:4: field fracture_energy_J_per_kg: 'abc' is not a number. allowed is a specific energy > 0 (J/kg)"
    "size_in_mm|--strength|size_in_mm.csv:2: field size_m: 4 is not allowed. allowed is a size in metres in (0, 1"
    "extra_field|--strength|extra_field.csv:2: 3 fields, the header has 2"
    "one_size|--strength|one_size.csv: strength fit: 1 size class(es) cannot determine 3 free parameters"
    "impacts_fraction|--repeated|impacts_fraction.csv:2: field impacts_to_breakage: 2.5 is not allowed. allowed is a whole number >= 1"
    "broken_value|--repeated|broken_value.csv:3: field broken: 2 is not allowed. allowed is 1 (broke at impacts_to_breakage) or 0"
    "missing_t10|--t10|missing_t10.csv:1: the header lacks the column t10_percent"
    "t10_above_100|--t10|t10_above_100.csv:2: field t10_percent: 120 is not allowed. allowed is a percentage in")
foreach(entry ${CRUSH_BAD_CALIBRATION})
  crush_bad_input_entry("${entry}" name option pattern)
  add_test(NAME calibrate.input.${name}
           COMMAND ${CAL_DIR}/expect_error.sh ${CALIBRATE} "${pattern}" lab ${option} ${CAL_DIR}/bad/${name}.csv)
endforeach()
add_test(NAME calibrate.input.no_file
         COMMAND ${CAL_DIR}/expect_error.sh ${CALIBRATE} "lab: give at least one of --strength, --t10, --repeated" lab)
add_test(NAME calibrate.input.bad_set
         COMMAND ${CAL_DIR}/expect_error.sh ${CALIBRATE} "--set foo=1: allowed is KEY=VALUE with KEY one of e_inf, d0, phi, sigma2, emax_ratio"
                 lab --set foo=1 --strength ${CAL_DIR}/bad/one_size.csv)
