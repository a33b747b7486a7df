# Unit tests of crush_calibration (GoogleTest, one executable per test_*.cpp here): the fits on
# synthetic data and the DEM fit with a stand-in runner.
file(GLOB CRUSH_CALIBRATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${CRUSH_CALIBRATION_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE crush_calibration GTest::gtest_main crush_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()

# crush-calibrate (docs/calibration.md): the example run, and bad input named by file, line and
# field with exit status 1. The fits themselves are tested in test_calibration.cpp here.
# In the patterns ". " stands for the message's "; " (a semicolon would split the CMake list);
# expect_error.sh puts it back. Square brackets would group list items, so none are used.
set(CALIBRATE $<TARGET_FILE:crush-calibrate>)
set(CAL_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME calibrate.example
         COMMAND ${CAL_DIR}/example.sh ${CALIBRATE} ${CRUSH_EXE} ${CMAKE_CURRENT_BINARY_DIR}/example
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

# crush-calibrate dem (docs/calibration.md, "DEM fit"): synthetic truth recovered, outputs, resume
# from the cache (dem.sh), the discrete choice that made the data found (dem_variants.sh), each
# about 1 min on 2 cores; bad experiment files and options named by file, line and field (or
# option) before any run.
add_test(NAME calibrate.dem.synthetic_A
         COMMAND ${CAL_DIR}/dem.sh ${CALIBRATE} ${CMAKE_CURRENT_BINARY_DIR}/dem
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME calibrate.dem.variant_found
         COMMAND ${CAL_DIR}/dem_variants.sh ${CALIBRATE} ${CMAKE_CURRENT_BINARY_DIR}/dem_variants
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(calibrate.dem.synthetic_A calibrate.dem.variant_found PROPERTIES TIMEOUT 600 PROCESSORS 2)
# Both testers (docs/calibration.md, "DEM fit"): synthetic truth made with the plate and the
# rotary deck at a coarse setting; A recovered from the rotary experiment alone, with the resume
# (dem_rotary.sh), then from plate and rotary experiments fitted jointly (dem_joint.sh, in the
# same folder: the rotary runs come from the cache), and crush-calibrate validate on that fit
# (dem_validate.sh: data made with the fitted parameters pass, data made with others fail, and
# the figure draws the table). About 2.5, 1 and 1.5 min on 2 cores.
# The progeny's shape fitted: alpha of a beta table's row recovered from plate data (dem_beta.sh,
# about 30 s on 2 cores).
add_test(NAME calibrate.dem.beta_shape COMMAND ${CAL_DIR}/dem_beta.sh ${CALIBRATE} ${CMAKE_CURRENT_BINARY_DIR}/dem_beta
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(calibrate.dem.beta_shape PROPERTIES TIMEOUT 600 PROCESSORS 2)
set(DEM_BOTH ${CMAKE_CURRENT_BINARY_DIR}/dem_both)
add_test(NAME calibrate.dem.rotary_A COMMAND ${CAL_DIR}/dem_rotary.sh ${CALIBRATE} ${DEM_BOTH} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME calibrate.dem.joint_A COMMAND ${CAL_DIR}/dem_joint.sh ${CALIBRATE} ${DEM_BOTH} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME calibrate.dem.validate COMMAND ${CAL_DIR}/dem_validate.sh ${CALIBRATE} ${DEM_BOTH} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(calibrate.dem.rotary_A PROPERTIES FIXTURES_SETUP dem_both)
set_tests_properties(calibrate.dem.joint_A PROPERTIES FIXTURES_REQUIRED dem_both FIXTURES_SETUP dem_joint)
set_tests_properties(calibrate.dem.validate PROPERTIES FIXTURES_REQUIRED "dem_both;dem_joint")
set_tests_properties(calibrate.dem.rotary_A calibrate.dem.joint_A calibrate.dem.validate PROPERTIES TIMEOUT 600 PROCESSORS 2)
set(CRUSH_BAD_DEM
    "dem_missing_column|dem_missing_column.csv:2: the header lacks the column passing_percent"
    "dem_passing_falls|dem_passing_falls.csv:3: field passing_percent: 20 at sieve 4.75 mm is below 30 at sieve 2.36 mm (line 2)"
    "dem_passing_range|dem_passing_range.csv:2: field passing_percent: 130 is not allowed. allowed is a cumulative mass % passing in"
    "dem_speed_range|dem_speed_range.csv:2: field speed_m_per_s: -3 is not allowed. allowed is an impact speed in m/s in (0, 300"
    "dem_unknown_shape|dem_unknown_shape.csv:2: field shape: 'cube' is not allowed. allowed is a particle 1..7 of docs/model.md"
    "dem_speed_differs|dem_speed_differs.csv:3: field speed_m_per_s: '20' differs from '25.2' on line 2 of experiment plate"
    "dem_fraction_range|dem_fraction_range.csv:2: field fraction_broken: 1.5 is not allowed. allowed is the fraction of particles that broke"
    "dem_unknown_scene|dem_unknown_scene.csv:3: field scene: 'crusher' is not allowed. allowed are plate (the impact plate, the default) and rotary"
    "dem_rpm_zero|dem_rpm_zero.csv:2: field rpm: 0 is not allowed. allowed is a rotor speed in rev/min in (0, 5000"
    "dem_rotary_speed|dem_rotary_speed.csv:2: field speed_m_per_s: '20' given for a rotary experiment. allowed is rpm for rotary rows"
    "dem_rotary_passing_falls|dem_rotary_passing_falls.csv:3: field passing_percent: 20 at sieve 4.75 mm is below 30 at sieve 2.36 mm (line 2)"
    "dem_sieves_unsorted|dem_sieves_unsorted.csv:4: field sieve_mm: 4.75 mm after 9.5 mm (line 3) breaks the increasing order of experiment rotor's sieves. allowed is its sieves sorted, increasing or decreasing"
    "dem_weight_zero|dem_weight_zero.csv:3: field experiment_weight: 0 is not allowed. allowed is a weight > 0 of all the experiment's terms")
foreach(entry ${CRUSH_BAD_DEM})
  string(FIND "${entry}" "|" bar)
  string(SUBSTRING "${entry}" 0 ${bar} name)
  math(EXPR bar "${bar} + 1")
  string(SUBSTRING "${entry}" ${bar} -1 pattern)
  add_test(NAME calibrate.input.${name}
           COMMAND ${CAL_DIR}/expect_error.sh ${CALIBRATE} "${pattern}" dem --out ${CMAKE_CURRENT_BINARY_DIR}/dem_bad
                   --experiments ${CAL_DIR}/bad/${name}.csv)
endforeach()
set(DEM_TEMPLATE ${CAL_DIR}/dem/synthetic_template.csv)
# The example file is read (the experiments come first), then the missing executable is named.
add_test(NAME calibrate.input.dem_example_no_liggghts
         COMMAND ${CAL_DIR}/expect_error.sh ${CALIBRATE} "--liggghts /nonexistent/liggghts-crush: no such executable" dem
                 --out ${CMAKE_CURRENT_BINARY_DIR}/dem_bad --experiments examples/calibration/dem_experiments.csv
                 --liggghts /nonexistent/liggghts-crush
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set(CRUSH_BAD_DEM_OPTIONS
    "fit_unknown|--fit foo=1:2: unknown parameter 'foo'. allowed are e_inf, d0, phi, sigma2, emax_ratio, gamma, A, b_prime|--fit|foo=1:2"
    "fit_range|--fit A=20:120: the interval's end 120 is refused: tavares: A = 120 is not allowed|--fit|A=20:120"
    "set_unknown|--set foo=1: allowed is KEY=VALUE with KEY one of e_inf|--set|foo=1"
    "deck_var_reserved|--deck-var seed=3: seed is set by crush-calibrate itself|--deck-var|seed=3"
    "progeny_beta|--progeny beta: needs --beta-table FILE|--progeny|beta")
foreach(entry ${CRUSH_BAD_DEM_OPTIONS})
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 name)
  list(GET fields 1 pattern)
  list(GET fields 2 option)
  list(GET fields 3 value)
  add_test(NAME calibrate.input.dem_${name}
           COMMAND ${CAL_DIR}/expect_error.sh ${CALIBRATE} "${pattern}" dem --out ${CMAKE_CURRENT_BINARY_DIR}/dem_bad
                   --experiments ${DEM_TEMPLATE} ${option} ${value})
endforeach()
# crush-calibrate validate: a folder without a fit, and seeds the fit used, refused before any run.
set(FAKE_FIT ${CMAKE_CURRENT_BINARY_DIR}/validate_fake_fit)
file(WRITE ${FAKE_FIT}/fit.json "{\"seeds\": 3, \"preset\": \"recommended\", \"deck_vars\": []}\n")
file(WRITE ${FAKE_FIT}/breakage.in "variable tav_A equal 30\n")
add_test(NAME calibrate.input.validate_no_fit
         COMMAND ${CAL_DIR}/expect_error.sh ${CALIBRATE} "--fit ${CMAKE_CURRENT_BINARY_DIR}/nowhere: no ${CMAKE_CURRENT_BINARY_DIR}/nowhere/fit.json. allowed is the --out folder of crush-calibrate dem"
                 validate --experiments ${DEM_TEMPLATE} --fit ${CMAKE_CURRENT_BINARY_DIR}/nowhere --out ${CMAKE_CURRENT_BINARY_DIR}/validate_bad)
add_test(NAME calibrate.input.validate_fit_seeds
         COMMAND ${CAL_DIR}/expect_error.sh ${CALIBRATE} "--first-seed 2 --seeds 20: the fit used seeds 1..3. allowed are seeds the fit did not use"
                 validate --experiments ${DEM_TEMPLATE} --fit ${FAKE_FIT} --first-seed 2 --out ${CMAKE_CURRENT_BINARY_DIR}/validate_bad)
# The beta table's parameters: an interval whose end makes t_n grow with n, and a fit of them
# without progeny beta, refused before any run.
set(BETA_TRUTH ${CAL_DIR}/dem/beta_truth.txt)
add_test(NAME calibrate.input.dem_fit_beta_monotone
         COMMAND ${CAL_DIR}/expect_error.sh ${CALIBRATE} "--fit beta_alpha_2=0.2:0.9: the interval's end 0.9 is refused: tavares: beta table gives t_n"
                 dem --out ${CMAKE_CURRENT_BINARY_DIR}/dem_bad --experiments ${DEM_TEMPLATE} --progeny beta --beta-table ${BETA_TRUTH}
                 --fit beta_alpha_2=0.2:0.9)
add_test(NAME calibrate.input.dem_fit_beta_without_beta
         COMMAND ${CAL_DIR}/expect_error.sh ${CALIBRATE} "--fit beta_alpha_2: the beta table's parameters act only with --progeny beta"
                 dem --out ${CMAKE_CURRENT_BINARY_DIR}/dem_bad --experiments ${DEM_TEMPLATE} --beta-table ${BETA_TRUTH}
                 --fit beta_alpha_2=0.2:0.6)
