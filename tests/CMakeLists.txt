# Unit tests (GoogleTest, one executable per tests/model/test_*.cpp) and scene tests (decks run
# through liggghts-crush, serially and with MPI via scripts/mpirun).
include(GoogleTest)

file(GLOB CRUSH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/test_*.cpp)
foreach(src ${CRUSH_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE crush_model GTest::gtest_main crush_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()

set(CRUSH_EXE $<TARGET_FILE:liggghts-crush>)
set(SCENES ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
set(TUTORIALS /usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public)
if(NOT EXISTS ${TUTORIALS})
  message(FATAL_ERROR "liggghts-crush: LIGGGHTS tutorials not found. Install the Debian package: apt-get install liggghts-doc")
endif()

# Drop-in check: same thermo output as /usr/bin/liggghts on shortened Debian tutorials.
foreach(nprocs 1 2)
  add_test(NAME dropin.movingMeshGran.np${nprocs}
           COMMAND ${SCENES}/dropin.sh ${TUTORIALS}/movingMeshGran in.movingMeshGran 10 ${nprocs}
                   ${CMAKE_CURRENT_BINARY_DIR}/dropin/movingMeshGran.np${nprocs} ${CRUSH_EXE}
                   ${LIGGGHTS_EXECUTABLE})
  add_test(NAME dropin.multisphere.np${nprocs}
           COMMAND ${SCENES}/dropin.sh ${TUTORIALS}/multisphere_stone_restitution in.multisphere 2
                   ${nprocs} ${CMAKE_CURRENT_BINARY_DIR}/dropin/multisphere.np${nprocs} ${CRUSH_EXE}
                   ${LIGGGHTS_EXECUTABLE})
  set_tests_properties(dropin.movingMeshGran.np${nprocs} dropin.multisphere.np${nprocs}
                       PROPERTIES PROCESSORS ${nprocs})
endforeach()

# Registration of our styles survives `clear`; bad arguments give an error naming the style.
add_test(NAME registry.styles_survive_clear
         COMMAND ${SCENES}/expect_output.sh ${CRUSH_EXE} ${SCENES}/in.registry_clear
                 "crush/contact: lightest body" 2 0)
add_test(NAME registry.bad_args_after_clear
         COMMAND ${SCENES}/expect_output.sh ${CRUSH_EXE} ${SCENES}/in.registry_bad_args
                 "fix crush/contact: unknown keyword loud" 1 1)
# Every registered style used by name in a deck (LIGGGHTS's own style maps, not the help table),
# its contact styles with our model's forces, before and after `clear`.
add_test(NAME registry.styles_in_maps
         COMMAND ${CRUSH_EXE} -in tests/scenes/in.registry_maps -var out ${CMAKE_CURRENT_BINARY_DIR}/registry_maps
                 -log none
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(registry.styles_in_maps PROPERTIES
                     PASS_REGULAR_EXPRESSION "pass 1 used every style.*pass 2 used every style"
                     FAIL_REGULAR_EXPRESSION "ERROR|registry_maps: FAIL")
add_test(NAME registry.help_lists_styles COMMAND ${CRUSH_EXE} -h)
set_tests_properties(registry.help_lists_styles PROPERTIES PASS_REGULAR_EXPRESSION
                     "breakage/tavares.*crush/contact.*crush/feed.*hysteretic/linear")

# Contact model hysteretic/linear + linear/coulomb (docs/model.md §2): head-on collisions against
# the analytic restitution, contact time, peak force and residual overlap, for limestone and
# steel particles against a sphere, a primitive wall and a mesh wall.
foreach(partner sphere primitive mesh)
  foreach(material limestone steel)
    if(material STREQUAL limestone)
      set(E 1.54e10)
    else()
      set(E 2.4e11)
    endif()
    if(partner STREQUAL sphere)
      set(Ew ${E})
    else()
      set(Ew 2.4e11)
    endif()
    add_test(NAME contact.collision.${partner}.${material}
             COMMAND ${SCENES}/contact/collision.sh ${CRUSH_EXE} ${partner} ${E} ${Ew} 0.1 0.2 0.5 0.9 1.0
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  endforeach()
endforeach()
# An entry "NAME|ARGUMENT|PATTERN" of the bad-input tables below (and of tests/calibration), split
# into the variables named by name_var, argument_var and pattern_var.
function(crush_bad_input_entry entry name_var argument_var pattern_var)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 argument)
  list(GET parts 2 pattern)
  set(${name_var} "${name}" PARENT_SCOPE)
  set(${argument_var} "${argument}" PARENT_SCOPE)
  set(${pattern_var} "${pattern}" PARENT_SCOPE)
endfunction()

add_subdirectory(post)
add_subdirectory(output)
add_subdirectory(calibration)
add_subdirectory(reliability)

# Contact model, further checks (tests/scenes/contact/*.sh; each says what it asserts).
# Multisphere bodies: restitution of the equivalent plain sphere, stiffness from the body size.
add_test(NAME contact.multisphere_vs_sphere
         COMMAND ${SCENES}/contact/multisphere.sh ${CRUSH_EXE} 0.2 0.9
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# Sliding to rolling on a primitive floor (5/7 v0, sliding distance 12 v0^2/(49 mu_d g)), and
# LIGGGHTS's rolling_friction epsd2 composed with our model (rolling deceleration 5/7 mu_r g).
add_test(NAME contact.slide_to_roll
         COMMAND ${SCENES}/contact/rolling.sh ${CRUSH_EXE} slide WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME contact.rolling_friction_epsd2
         COMMAND ${SCENES}/contact/rolling.sh ${CRUSH_EXE} epsd2 WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# Work of moving mesh walls summed in the contacts (fix crush/contact f_ID[5]): a lifting plate, a
# conveyor plate, a static plate; the sum kept in a restart file, read on 1 and 2 ranks.
add_test(NAME contact.wall_work
         COMMAND ${SCENES}/contact/wall_work.sh ${CRUSH_EXE} ${CMAKE_SOURCE_DIR}/scripts/mpirun
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(contact.wall_work PROPERTIES PROCESSORS 2)
# Flat multisphere block on an incline (tilted gravity): sticks below mu_s, slides at g(sin - mu_d cos).
foreach(mode stick slide)
  add_test(NAME contact.incline_block.${mode}
           COMMAND ${SCENES}/contact/incline.sh ${CRUSH_EXE} ${mode} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
# e = 1, mu = 0: energy of a gas of spheres in a box conserved over > 10^4 collisions.
add_test(NAME contact.elastic_gas_energy
         COMMAND ${SCENES}/contact/gas.sh ${CRUSH_EXE} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# dt_action follow: a light sphere after a long flight at the deck's large step rebounds from a mesh
# or a sphere as with its own small fixed step (2 %), in 5x fewer steps; the large step held fixed
# does not (the control).
foreach(partner mesh sphere)
  add_test(NAME contact.follow_flight.${partner}
           COMMAND ${SCENES}/contact/follow_flight.sh ${CRUSH_EXE} ${partner}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
# Golden regression data of the contact models (tests/scenes/golden): 32 spheres and a mesh plate,
# forces, torques and contact energies after setup and after 100 and 200 steps, to 1e-12 relative,
# serially, on 2 ranks and after a restart read on 1 and 2 ranks.
add_test(NAME contact.golden
         COMMAND ${SCENES}/golden/golden.sh ${CRUSH_EXE} ${CMAKE_SOURCE_DIR}/scripts/mpirun
                 ${CMAKE_CURRENT_BINARY_DIR}/golden
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(contact.golden PROPERTIES PROCESSORS 2)
# Serial and 2 ranks give the same thermo output (to 1e-9 relative: summation order).
add_test(NAME contact.serial_vs_mpi
         COMMAND ${SCENES}/contact/mpi.sh ${CRUSH_EXE} ${CMAKE_SOURCE_DIR}/scripts/mpirun
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(contact.serial_vs_mpi PROPERTIES PROCESSORS 2)
# Bad input: an error naming the property or keyword, the value and what is allowed, exit 1; the
# timestep check warns (and runs on) or stops.
function(crush_contact_expect name pattern count status)
  add_test(NAME contact.input.${name}
           COMMAND ${SCENES}/expect_output.sh ${CRUSH_EXE} ${SCENES}/contact/in.error_${name}
                   "${pattern}" ${count} ${status})
endfunction()
crush_contact_expect(restitution_zero
  "ERROR: model hysteretic/linear: coefficientRestitution 0 for types 1 1 is not allowed; use 0 < e <= 1" 1 1)
crush_contact_expect(restitution_above_one
  "ERROR: model hysteretic/linear: coefficientRestitution 1.2 for types 1 1 is not allowed; use 0 < e <= 1" 1 1)
crush_contact_expect(dynamic_friction
  "ERROR: tangential linear/coulomb: coefficientFrictionDynamic 0.6 for types 1 1 is not allowed; use 0 <= mu_d <= coefficientFriction (0.5)" 1 1)
crush_contact_expect(residual_factor
  "ERROR: model hysteretic/linear: residualForceFactor = 1.5 is not allowed; allowed is in .0, 1)" 1 1)
crush_contact_expect(negative_modulus
  "ERROR: model hysteretic/linear: youngsModulus -1e+07 of type 1 must be > 0" 1 1)
crush_contact_expect(dt_fraction
  "ERROR: fix crush/contact: keyword dt_fraction: 2 is not allowed; allowed is in (0, 1]" 1 1)
crush_contact_expect(dt_fraction_high
  "WARNING: fix crush/contact: dt_fraction 0.5 is above 0.2: the stiffest unloading (restitution 0.1) spans fewer than 4 steps, and rebounds depend on the step" 1 0)
crush_contact_expect(dt_follow_primitive
  "ERROR: fix crush/contact: dt_action follow works with mesh walls only; fix wall is a primitive wall (use a mesh, or dt_action adapt)" 1 1)
crush_contact_expect(dt_fraction_text
  "ERROR: fix crush/contact: keyword dt_fraction: '0.1abc' is not a number; allowed is a number in (0, 1]" 1 1)
crush_contact_expect(dt_action
  "ERROR: fix crush/contact: keyword dt_action: 'loud' is not allowed; allowed are warn, error, none, adapt, follow" 1 1)
crush_contact_expect(unknown_keyword
  "ERROR: fix crush/contact: unknown keyword dt_fractoin; allowed are dt_fraction, dt_action, travel, dt_ceiling" 1 1)
crush_contact_expect(dt_ceiling_adapt
  "ERROR: fix crush/contact: dt_ceiling 4 needs dt_action follow .the other actions never go above the deck's timestep." 1 1)
crush_contact_expect(dt_ceiling_range
  "ERROR: fix crush/contact: keyword dt_ceiling: 0.5 is not allowed; allowed is 1 to 64" 1 1)
crush_contact_expect(dt_warn
  "WARNING: fix crush/contact: timestep 5e-05 s is 0.210261 of the critical time 0.0002378 s, above dt_fraction 0.1" 1 0)
crush_contact_expect(dt_error
  "ERROR: fix crush/contact: timestep 5e-05 s is 0.210261 of the critical time 0.0002378 s, above dt_fraction 0.1" 1 1)
# The contact energy per atom of fix crush/contact (f_ID[1]) = ½(F_n² + |F_t|²)/K_i' (docs/model.md
# §2.4) from LIGGGHTS's own force on the atom, and f_ID[2] = the normal force: head-on and oblique
# on a primitive wall, oblique on a mesh wall and across its triangles' edge, oblique sphere pair,
# serially and on 2 ranks with one sphere on each.
foreach(case head oblique mesh mesh_edge pair pair_mpi)
  add_test(NAME contact.energy.${case}
           COMMAND ${SCENES}/contact/contact_energy.sh ${CRUSH_EXE} ${case} ${CMAKE_SOURCE_DIR}/scripts/mpirun
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
set_tests_properties(contact.energy.pair_mpi PROPERTIES PROCESSORS 2)
# Energy budget of a head-on collision without breakage (docs/model.md §8): kinetic = kinetic +
# elastic + dissipated at every step within 1 %, dissipated = (1 - e^2) KE_0 within 1 %; a sphere
# pair and a mesh wall, e = 1 and 0.5, and the pair as a ghost pair on 2 ranks.
foreach(partner sphere mesh)
  foreach(e 1 0.5)
    add_test(NAME contact.energy_budget.${partner}.e${e}
             COMMAND ${SCENES}/contact/energy_budget.sh ${CRUSH_EXE} ${partner} ${e}
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  endforeach()
endforeach()
add_test(NAME contact.energy_budget.sphere.np2
         COMMAND ${SCENES}/contact/energy_budget.sh ${CRUSH_EXE} sphere 0.5 ${CMAKE_SOURCE_DIR}/scripts/mpirun
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(contact.energy_budget.sphere.np2 PROPERTIES PROCESSORS 2)
# (end of the contact checks)

# Scene checks (meshes, rotary impact, impact plate and stream decks), short runs of the decks in
# input/ from the repository root (the contact model of docs/model.md §2; particle polyhedron unless
# said otherwise); outputs under the build tree.
set(SCENE_OUT ${CMAKE_CURRENT_BINARY_DIR}/scenes)
foreach(seed 1 2)
  add_test(NAME scene.rotary_exit.seed${seed}
           COMMAND ${SCENES}/scene_rotary_exit.sh ${CRUSH_EXE} ${SCENE_OUT}/rotary_exit.seed${seed} ${seed})
endforeach()
foreach(case "1000;0" "1500;0" "1000;0.3")
  list(GET case 0 rpm)
  list(GET case 1 ramp)
  add_test(NAME scene.rotor_speed.rpm${rpm}.ramp${ramp}
           COMMAND ${SCENES}/scene_rotor_speed.sh ${CRUSH_EXE} ${SCENE_OUT}/rotor_speed.${rpm}.${ramp} ${rpm} ${ramp})
endforeach()
# the committed ParaView state opens what the rotary deck writes (docs/paraview.md)
add_test(NAME scene.paraview_state COMMAND ${SCENES}/scene_paraview_state.sh ${CRUSH_EXE} ${SCENE_OUT}/paraview_state)
foreach(case "25.2;5" "10;1")
  list(GET case 0 speed)
  list(GET case 1 shape)
  add_test(NAME scene.impact_plate.speed${speed}.shape${shape}
           COMMAND ${SCENES}/scene_impact_plate.sh ${CRUSH_EXE} ${SCENE_OUT}/impact_plate.${speed}.${shape} ${speed} ${shape})
endforeach()
# The unbreakable sphere of the decks (particle sphere): rebound ratio = e of limestone-steel.
add_test(NAME scene.impact_plate.sphere
         COMMAND ${SCENES}/scene_impact_plate.sh ${CRUSH_EXE} ${SCENE_OUT}/impact_plate.sphere 25.2 5
                 -var particle sphere)
# Messages: timesteps in 4 significant digits, LIGGGHTS's repeated multisphere warning once.
add_test(NAME scene.messages COMMAND ${SCENES}/scene_messages.sh ${CRUSH_EXE} ${SCENE_OUT}/messages)
# Each deck header's "NAME [DEFAULT]" is the value the deck runs with (a short run of each deck).
foreach(entry "impact_plate|input/impact_plate/in.impact_plate|0.0003"
              "rotary_impact|input/rotary_impact/in.rotary_impact|0.099"
              "stream|input/stream/in.stream|0.001")
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 name)
  list(GET fields 1 deck)
  list(GET fields 2 tend)
  add_test(NAME scene.deck_defaults.${name}
           COMMAND ${SCENES}/deck_defaults.sh ${CRUSH_EXE} ${SCENE_OUT}/deck_defaults.${name} ${deck} ${tend})
endforeach()
# The stream of breakable polyhedra (input/stream, quick settings) with breakage on 2 ranks, and a
# restart written on 1 rank read on 2: mass balance exact, no body lost, bodies broken on both sides
# of the rank boundary, the feed at the rate asked and going on after the restart.
add_test(NAME scene.stream.np2
         COMMAND ${SCENES}/scene_stream.sh ${CRUSH_EXE} ${CMAKE_SOURCE_DIR}/scripts/mpirun ${SCENE_OUT}/stream.np2 np2)
add_test(NAME scene.stream.restart_np1_to_np2
         COMMAND ${SCENES}/scene_stream.sh ${CRUSH_EXE} ${CMAKE_SOURCE_DIR}/scripts/mpirun ${SCENE_OUT}/stream.restart restart)
set_tests_properties(scene.stream.np2 scene.stream.restart_np1_to_np2 PROPERTIES PROCESSORS 2)
# Bad feed rates, mixes and sizes of the stream deck: the error names the variable (keyword), the
# value and what is allowed. NAME|VARIABLE|VALUE|MESSAGE
foreach(case "rate_zero|rate|0|stream: variable rate: 0 is not allowed. allowed is > 0 kg/s"
             "rate_unit|rate_unit|kg/h|stream: variable rate_unit: 'kg/h' is not allowed. allowed are kg/s, t/h"
             "rate_too_high|rate|100|keyword rate: 100 kg/s is not allowed: the feed tube .radius 20 mm. takes one particle every .* allowed is above 0 and at most .* kg/s"
             "mix_sum|mix|5:0.5,7:0.6|keyword mix: '5:0.5,7:0.6' is not allowed: the fractions add up to 1.1. allowed is VALUE:FRACTION"
             "mix_shape|mix|8:1|keyword mix: '8:1' is not allowed: entry '8:1': 8 is not one of integers 1 to 7"
             "mix_twice|mix|7:0.5,7:0.5|keyword mix: '7:0.5,7:0.5' is not allowed: 7 appears twice"
             "mix_form|mix|5-7|keyword mix: '5-7' is not allowed: entry '5-7' is not VALUE:FRACTION"
             "sizes_too_big|sizes|40:1|keyword sizes: '40:1' is not allowed: particle 7 at 40 mm reaches .* allowed for this shape are sizes below")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 variable)
  list(GET fields 2 value)
  list(GET fields 3 message)
  add_test(NAME scene.stream.input.${name}
           COMMAND ${CRUSH_EXE} -in input/stream/in.stream -var ${variable} ${value} -log none
                   -var out ${SCENE_OUT}/stream.input.${name}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(scene.stream.input.${name} PROPERTIES PASS_REGULAR_EXPRESSION "ERROR: .*${message}")
endforeach()
# The rotary scene with breakage (quick preset): rotor work into the particle, dissipation at the
# anvils, breakage, ledger mass balance.
add_test(NAME scene.rotary_breakage
         COMMAND ${SCENES}/scene_rotary_breakage.sh ${CRUSH_EXE} ${SCENE_OUT}/rotary_breakage)
# The energy budget of the decks, recomputed from the component columns of the time series, closes
# within 1e-4 at every row (docs/model.md §8): the plate deck (25.2 m/s, shape 5, seed 1; breakage
# takes energy out of the contacts: e_fracture >= 0; the static plate does no work and the input is
# the shot's kinetic energy 25.2^2/2 J/kg), the rotary scene's quick preset (the rotor works), and
# the rotary scene at its recommended preset through the particle's landing on the rotor and the
# first push of a pipe (seed 7: without velocity Verlet's offset of §8.1, 3.2e-4 at the landing).
add_test(NAME scene.energy_budget.impact_plate
         COMMAND ${SCENES}/scene_energy_budget.sh ${CRUSH_EXE} ${SCENE_OUT}/energy_budget.plate
                 input/impact_plate/in.impact_plate 1e-4 positive static:25.2 -var speed 25.2 -var shape 5
                 -var seed 1 -var series_dt 2e-6 -var dump_dt 1)
add_test(NAME scene.energy_budget.rotary
         COMMAND ${SCENES}/scene_energy_budget.sh ${CRUSH_EXE} ${SCENE_OUT}/energy_budget.rotary
                 input/rotary_impact/in.rotary_impact 1e-4 any moving -var fast 1 -var seed 1 -var tend 0.22
                 -var dump_dt 1 -var progress_dt 0.01)
add_test(NAME scene.energy_budget.rotary_landing
         COMMAND ${SCENES}/scene_energy_budget.sh ${CRUSH_EXE} ${SCENE_OUT}/energy_budget.rotary_landing
                 input/rotary_impact/in.rotary_impact 1e-4 any moving -var preset recommended -var seed 7
                 -var tend 0.14 -var dump_dt 1)
# The rotary scene serially and on 2 ranks: the same energies and rotor work.
add_test(NAME scene.rotary_serial_vs_mpi
         COMMAND ${SCENES}/scene_rotary_mpi.sh ${CRUSH_EXE} ${CMAKE_SOURCE_DIR}/scripts/mpirun ${SCENE_OUT}/rotary_mpi)
set_tests_properties(scene.rotary_serial_vs_mpi PROPERTIES PROCESSORS 2)
# The settle stop of the decks (-var settle S): where it stops, and the product unchanged.
# Bodies taken out of the simulation: those leaving the box as lost (no crash, mass kept), those
# at rest retired by -var retire 1; energy budget closed.
foreach(mode lost retire)
  add_test(NAME scene.retire.${mode}
           COMMAND ${SCENES}/scene_retire.sh ${CRUSH_EXE} ${SCENE_OUT}/retire.${mode} ${mode})
endforeach()
add_test(NAME scene.settle COMMAND ${SCENES}/scene_settle.sh ${CRUSH_EXE} ${SCENE_OUT}/settle)
# -var breakage_file: the file's parameters (an equal-style and an index variable) are the run's.
add_test(NAME scene.breakage_file COMMAND ${SCENES}/scene_breakage_file.sh ${CRUSH_EXE} ${SCENE_OUT}/breakage_file)
add_test(NAME scene.settle_bad_value
         COMMAND ${CRUSH_EXE} -in input/impact_plate/in.impact_plate -var settle -1 -log none
                 -var out ${SCENE_OUT}/settle_bad_value
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(scene.settle_bad_value PROPERTIES PASS_REGULAR_EXPRESSION
                     "ERROR: run_until_rest: variable settle: -1 is not allowed. allowed is >= 0 s")
# The rotary deck names a bad -var rotor and what is allowed (before it builds anything).
add_test(NAME scene.rotary_bad_rotor
         COMMAND ${CRUSH_EXE} -in input/rotary_impact/in.rotary_impact -var rotor spinning -log none
                 -var out ${SCENE_OUT}/rotary_bad_rotor
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(scene.rotary_bad_rotor PROPERTIES PASS_REGULAR_EXPRESSION
                     "ERROR: rotary_impact: variable rotor: 'spinning' is not allowed. allowed are fast, reference, static")
# Stability on hard cases (label hard; tests/scenes/hard/hard_case.sh says what each asserts): no
# NaN/inf, no body through a mesh or lost, mass exact, energy budget within 1 %, and the hard
# condition itself happened.
foreach(case rpm3000 stiff_unloading light_fragments glancing same_step_ranks pile cross_rank stowaway)
  add_test(NAME scene.hard.${case}
           COMMAND ${SCENES}/hard/hard_case.sh ${case} ${CRUSH_EXE} $<TARGET_FILE:crush-post>
                   ${CMAKE_SOURCE_DIR}/scripts/mpirun ${SCENE_OUT}/hard.${case})
  set_tests_properties(scene.hard.${case} PROPERTIES LABELS hard)
endforeach()
set_tests_properties(scene.hard.same_step_ranks scene.hard.cross_rank scene.hard.stowaway PROPERTIES PROCESSORS 2)
# (end of the scene checks)

# fix breakage/tavares + crush/feed (docs/model.md §3): damage, repeated damage until breakage,
# breakage with conservation checks and serial = 2-rank ledgers, and errors for bad input.
foreach(case damage repeat break sphere pair restart cascade squeeze)
  add_test(NAME breakage.plate.${case}
           COMMAND ${SCENES}/breakage/plate.sh ${CRUSH_EXE} $<TARGET_FILE:crush-post> ${case}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
set_tests_properties(breakage.plate.break breakage.plate.restart PROPERTIES PROCESSORS 2)
set(CRUSH_BAD_BREAKAGE
    "unknown_keyword|fix b all breakage/tavares colour red|unknown keyword colour"
    "sigma2|fix b all breakage/tavares sigma2 -1|sigma2"
    "progeny|fix b all breakage/tavares progeny fancy|progeny"
    "spheres|fix b all breakage/tavares spheres 0|keyword spheres"
    "not_a_number|fix b all breakage/tavares e_inf abc|is not a number"
    "inherited|fix b all breakage/tavares inherited all|inherited = 'all' is not allowed. inherited must be discount or count"
    "fragment_fill|fix b all breakage/tavares fragment_fill sphere|keyword fragment_fill: 'sphere' is not allowed. allowed are cell, clump"
    "fragment_clump|fix b all breakage/tavares fragment_clump medial|keyword fragment_clump: 'medial' is not allowed. allowed are cover, surface"
    "t10_norm|fix b all breakage/tavares t10_norm impact|t10_norm must be e50b, fracture or dimensional"
    "single_sphere_size|fix b all breakage/tavares single_sphere_size -1|keyword single_sphere_size"
    "feed_no_density|fix b all breakage/tavares\ncrush/feed b shape input/shapes/particle7.stl position 0 0 0|keyword density"
    "feed_no_fix|crush/feed nofix shape input/shapes/particle7.stl density 2700 position 0 0 0|no fix breakage/tavares with ID nofix"
    "feed_bad_number|fix b all breakage/tavares\ncrush/feed b shape input/shapes/particle7.stl density 2700 position 0 0 0.0z|keyword position: '0.0z' is not a number. allowed is any number (m)"
    "feed_spheres_fraction|fix b all breakage/tavares\ncrush/feed b shape input/shapes/particle7.stl density 2700 position 0 0 0 spheres 2.5|keyword spheres: '2.5' is not an integer. allowed is an integer from 1 to"
    "feed_bad_file|fix b all breakage/tavares\ncrush/feed b shape nowhere.stl density 2700 position 0 0 0|cannot read STL file nowhere.stl"
    "feed_clump|fix b all breakage/tavares\ncrush/feed b shape input/shapes/particle7.stl density 2700 position 0 0 0 clump medial|crush/feed: keyword clump: 'medial' is not allowed. allowed are cover, surface")
foreach(entry ${CRUSH_BAD_BREAKAGE})
  crush_bad_input_entry("${entry}" name line pattern)
  set(deck ${CMAKE_CURRENT_BINARY_DIR}/breakage_bad/in.${name})
  file(READ ${SCENES}/breakage/in.bad_input template)
  string(REPLACE "\${fix_line}" "${line}" template "${template}")
  string(REPLACE "\\n" "\n" template "${template}")
  file(WRITE ${deck} "${template}")
  add_test(NAME breakage.input.${name}
           COMMAND ${SCENES}/expect_output.sh ${CRUSH_EXE} ${deck} "${pattern}" 1 1)
endforeach()

# fix crush/rotor against the every-step fix move/mesh reference: exit speed and wall
# force within 1 %, every 1 = reference, the lag rule's bound, the hold during a fall and its catch-up,
# the hold while a body is inside the pipes' inner ends (the swept profile).
foreach(case exit every1 lag drop fly)
  add_test(NAME rotor.pipe.${case}
           COMMAND ${SCENES}/rotor/rotor_pipe.sh ${CRUSH_EXE} ${CMAKE_CURRENT_BINARY_DIR}/rotor/${case} ${case})
endforeach()
# Bad arguments of fix crush/rotor: an error naming the keyword, the value and what is allowed
# (patterns for grep: "." stands for the message's semicolon, which would split the CMake list).
set(CRUSH_BAD_ROTOR
    "omega_text|omega fast|keyword omega: 'fast' is not a number. allowed is any number (rad/s)"
    "every_fraction|omega 1 every 2.5|keyword every: '2.5' is not an integer. allowed is an integer from 1 to 1000000000"
    "lag_range|omega 1 lag 2|keyword lag: 2 is not allowed. allowed is 0 to 1"
    "margin_text|omega 1 margin 1mm|keyword margin: '1mm' is not a number. allowed is a number >= 0 m"
    "pause|omega 1 pause maybe|keyword pause: 'maybe' is not allowed. allowed are yes, no"
    "origin_short|omega 1 origin 0 0|keyword origin needs 3 values"
    "axis_twice|omega 1 axis 0 0 1|keyword axis given twice. give it once")
foreach(entry ${CRUSH_BAD_ROTOR})
  crush_bad_input_entry("${entry}" name extra pattern)
  set(deck ${CMAKE_CURRENT_BINARY_DIR}/rotor_bad/in.${name})
  file(READ ${SCENES}/rotor/in.bad_input template)
  set(origin "origin 0 0 0 ")
  if(extra MATCHES "origin")  # the case's own origin, not given twice
    set(origin "")
  endif()
  string(REPLACE "\${fix_line}" "fix r all crush/rotor mesh m ${origin}axis 0 0 1 ${extra}" template "${template}")
  file(WRITE ${deck} "${template}")
  add_test(NAME rotor.input.${name}
           COMMAND ${SCENES}/expect_output.sh ${CRUSH_EXE} ${deck} "ERROR: fix crush/rotor: ${pattern}" 1 1)
endforeach()
# (end of the rotor checks)

# scripts/sweep: two short runs side by side, batch tables and plots.
add_test(NAME scripts.sweep
         COMMAND ${CMAKE_SOURCE_DIR}/scripts/sweep --rpm 1000 --seeds "1 2" --jobs 2
                 --out ${CMAKE_CURRENT_BINARY_DIR}/sweep -- -var tend 0.11 -var breakage no
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(scripts.sweep PROPERTIES PROCESSORS 2 ENVIRONMENT CRUSH_BUILD=${CMAKE_BINARY_DIR}
                     PASS_REGULAR_EXPRESSION "batch tables and plots in .* \\(0 failed runs\\)")
# Its options: --help prints the usage of the header; an unknown option is named, with the allowed
# ones (no semicolon in a regular expression: CMake would split it into a list of alternatives).
add_test(NAME scripts.sweep_help COMMAND ${CMAKE_SOURCE_DIR}/scripts/sweep --help)
set_tests_properties(scripts.sweep_help PROPERTIES PASS_REGULAR_EXPRESSION "^Batch sweep .*scripts/sweep \\[--rpm")
# crush/run_scope and crush/screen (the driver deck of sweep --mode partitions): a bad word, restore
# without mark, crush/screen without a file or into a missing folder.
foreach(entry "word|crush/run_scope sideways|crush/run_scope: 'sideways' is not allowed. allowed is mark or restore"
              "unmarked|crush/run_scope restore|crush/run_scope restore: no crush/run_scope mark before it"
              "screen_args|crush/screen|crush/screen: needs one FILE. allowed is crush/screen FILE"
              "screen_folder|crush/screen /nonexistent/folder/screen.txt|crush/screen: cannot write '/nonexistent/folder/screen.txt'. allowed is a file in a folder that exists")
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 line)
  list(GET parts 2 pattern)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/run_scope_bad/in.${name} "${line}\n")
  add_test(NAME registry.run_scope_${name}
           COMMAND ${SCENES}/expect_output.sh ${CRUSH_EXE} ${CMAKE_CURRENT_BINARY_DIR}/run_scope_bad/in.${name} "ERROR: ${pattern}" 1 1)
endforeach()
# scripts/sweep and scripts/study on a 2 x 2 x 2 mini-matrix of short runs (tests/scenes/sweep_matrix.sh):
# as partitions on 2 ranks and as processes, relaunches that keep the finished runs, a broken run,
# the study's tables and figures, the SLURM dry run, bad matrix options.
foreach(case partitions processes broken study slurm bad)
  add_test(NAME scripts.sweep_matrix.${case}
           COMMAND ${SCENES}/sweep_matrix.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sweep_matrix.${case} ${case})
  set_tests_properties(scripts.sweep_matrix.${case} PROPERTIES PROCESSORS 2 TIMEOUT 300 PASS_REGULAR_EXPRESSION "PASS ${case}")
endforeach()
add_test(NAME scripts.sweep_bad_option
         COMMAND bash -c "msg=$(\"$0\" --speed 1000 2>&1); echo \"exit $? $msg\"" ${CMAKE_SOURCE_DIR}/scripts/sweep)
set_tests_properties(scripts.sweep_bad_option PROPERTIES
                     PASS_REGULAR_EXPRESSION "^exit 2 sweep: unknown option '--speed'. allowed: --rpm")
