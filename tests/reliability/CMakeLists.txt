# Bad input across decks, styles and tools: each row is refused with the expected exit
# status, a message naming the variable/keyword/file, the value and what is allowed, no crash, no
# garbage bytes, no hang (TIMEOUT). Rows are "NAME|ARGUMENT|PATTERN" (crush_bad_input_entry); in a
# PATTERN ". " stands for the "; " of the message and "?" for a square bracket (expect_refusal.sh).
set(REFUSE ${CMAKE_CURRENT_SOURCE_DIR}/expect_refusal.sh)
set(BAD_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)

# A deck run with -var arguments: liggghts-crush must stop with exit status 1 before it simulates.
function(crush_bad_deck_table prefix deck)
  foreach(entry ${ARGN})
    crush_bad_input_entry("${entry}" name argument pattern)
    separate_arguments(vars UNIX_COMMAND "${argument}")
    add_test(NAME reliability.${prefix}.${name}
             COMMAND ${REFUSE} 1 "ERROR: ${pattern}" ${CRUSH_EXE} -in ${deck} -log none -echo none ${vars}
                     -var out ${BAD_OUT}/${prefix}.${name}  # the first -var of a name wins
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(reliability.${prefix}.${name} PROPERTIES TIMEOUT 120 LABELS bad_input)
  endforeach()
endfunction()

set(RESTARTS ${CMAKE_CURRENT_BINARY_DIR}/restarts)  # restart files that are not one of ours
file(WRITE ${RESTARTS}/empty.restart "")
file(WRITE ${RESTARTS}/foreign.restart "LAMMPS (restart of another program)\n")
set(BAD_STL ${CMAKE_CURRENT_BINARY_DIR}/stl)
# Particle STL files that are no solid's surface (tests/reliability/CMakeLists.txt, particle_stl rows).
file(WRITE ${BAD_STL}/open.stl "solid open\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0.02 0\n  vertex 0.02 0 0\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0.02 0 0\n  vertex 0 0 0.02\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0 0.02\n  vertex 0 0.02 0\n endloop\nendfacet\nendsolid open\n")
file(WRITE ${BAD_STL}/flipped.stl "solid flipped\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0.02 0\n  vertex 0.02 0 0\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0.02 0 0\n  vertex 0 0 0.02\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0 0.02\n  vertex 0 0.02 0\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0.02 0 0\n  vertex 0 0 0.02\n  vertex 0 0.02 0\n endloop\nendfacet\nendsolid flipped\n")
file(WRITE ${BAD_STL}/dented.stl "solid dented\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0.02 0\n  vertex 0.02 0 0\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0.02 0 0\n  vertex 0 0 0.02\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0 0.02\n  vertex 0 0.02 0\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0.02 0 0\n  vertex 0 0.02 0\n  vertex 0.0033333333333333335 0.0033333333333333335 0.0033333333333333335\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0 0.02 0\n  vertex 0 0 0.02\n  vertex 0.0033333333333333335 0.0033333333333333335 0.0033333333333333335\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0.02\n  vertex 0.02 0 0\n  vertex 0.0033333333333333335 0.0033333333333333335 0.0033333333333333335\n endloop\nendfacet\nendsolid dented\n")
file(WRITE ${BAD_STL}/cut.stl "solid cut\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0.02 0\n  vertex 0.02 0 0\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0.02 0 0\n  vertex 0 0 0.02\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0 0.02\n  vertex 0 0.02 0\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0.02 0 0\n  vertex 0 0.02 0\n  vertex 0 0 0.02\n endloop\nendfacet\n")
# A closed, consistently oriented tetrahedron (legs 0.02 m, d_eq 13.7 mm) at other scales: in
# millimetres (legs 20 "m"), 5 times larger (wider than the rotary feed tube), 1000 times smaller.
set(TETRA "solid tetra\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0.02 0\n  vertex 0.02 0 0\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0.02 0 0\n  vertex 0 0 0.02\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0 0.02\n  vertex 0 0.02 0\n endloop\nendfacet\nfacet normal 0 0 0\n outer loop\n  vertex 0.02 0 0\n  vertex 0 0.02 0\n  vertex 0 0 0.02\n endloop\nendfacet\nendsolid tetra\n")
foreach(scale "mm|20" "wide|0.1" "tiny|0.00002")
  string(REPLACE "|" ";" scale "${scale}")
  list(GET scale 0 name)
  list(GET scale 1 leg)
  string(REPLACE "0.02" "${leg}" tetra "${TETRA}")
  file(WRITE ${BAD_STL}/tetra_${name}.stl "${tetra}")
endforeach()
crush_bad_deck_table(plate input/impact_plate/in.impact_plate
  "speed_text|-var speed abc|impact_plate: variable speed: 'abc' is not a number. allowed is a number in (0, 200? m/s"
  "speed_negative|-var speed -25.2|impact_plate: variable speed: -25.2 is not allowed. allowed is in (0, 200? m/s"
  "speed_huge|-var speed 1e9|impact_plate: variable speed: 1e9 is not allowed. allowed is in (0, 200? m/s"
  "tend_negative|-var tend -1|impact_plate: variable tend: -1 is not allowed. allowed is > 0 s"
  "tend_text|-var tend 4ms|impact_plate: variable tend: '4ms' is not a number. allowed is a number > 0 s"
  "gap_inside_plate|-var gap -0.01|impact_plate: variable gap: -0.01 is not allowed. allowed is 0 to 0.1 m"
  "v_rest_huge|-var v_rest 1e9|impact_plate: variable v_rest: 1e9 is not allowed. allowed is 0 to 1 m/s"
  "dump_dt_zero|-var dump_dt 0|impact_plate: variable dump_dt: 0 is not allowed. allowed is > 0 s"
  "progress_dt_zero|-var progress_dt 0|impact_plate: variable progress_dt: 0 is not allowed. allowed is > 0 s"
  "skin_zero|-var skin 0|impact_plate: variable skin: 0 is not allowed. allowed is in (0, 0.02? m"
  "shape_range|-var shape 9|particle.in: variable shape: 9 is not allowed. allowed is an integer from 1 to 7"
  "shape_fraction|-var shape 2.5|particle.in: variable shape: '2.5' is not an integer. allowed is an integer from 1 to 7"
  "seed_zero|-var seed 0|seeds.in: variable seed: 0 is not allowed. allowed is an integer from 1 to 400"
  "seed_large|-var seed 401|seeds.in: variable seed: 401 is not allowed. allowed is an integer from 1 to 400"
  "particle|-var particle cube|particle.in: variable particle: 'cube' is not allowed. allowed are polyhedron, sphere"
  "softening|-var softening 2|contact.in: variable softening: 2 is not allowed. allowed is in (0, 1?"
  "dt_fraction_text|-var dt_fraction 0.1abc|contact.in: variable dt_fraction: '0.1abc' is not a number. allowed is a number in (0, 1?"
  "dt_fraction_zero|-var dt_fraction 0|contact.in: variable dt_fraction: 0 is not allowed. allowed is in (0, 1?"
  "settle|-var settle -1|run_until_rest: variable settle: -1 is not allowed. allowed is >= 0 s"
  "series_dt|-var series_dt 0|run_until_rest: variable series_dt: 0 is not allowed. allowed is > 0 s"
  "breakage|-var breakage maybe|feed.in: variable breakage: 'maybe' is not allowed. allowed are yes, no"
  "fragment_fill|-var fragment_fill sphere|feed.in: variable fragment_fill: 'sphere' is not allowed. allowed are cell, clump"
  "feed_clump|-var feed_clump medial|feed.in: variable feed_clump: 'medial' is not allowed. allowed are cover, surface"
  "fragment_clump|-var fragment_clump medial|feed.in: variable fragment_clump: 'medial' is not allowed. allowed are cover, surface"
  "inherited|-var inherited all|feed.in: variable inherited: 'all' is not allowed. allowed are discount, count"
  "t10_norm|-var t10_norm impact|feed.in: variable t10_norm: 'impact' is not allowed. allowed are e50b, fracture, dimensional"
  "spheres|-var spheres 0|feed.in: variable spheres: 0 is not allowed. allowed is an integer from 1 to 1000"
  "feed_spheres|-var feed_spheres 1.5|feed.in: variable feed_spheres: '1.5' is not an integer. allowed is an integer from 1 to 1000"
  "min_size|-var min_size -1|fix breakage/tavares: tavares: min_size = -1 is not allowed. min_size must be finite and > 0"
  "restart_missing|-var restart nowhere.restart|impact_plate: variable restart: cannot read 'nowhere.restart'. allowed is none or a restart file"
  "out_unwritable|-var out /proc/nowhere|impact_plate: variable out: cannot write into '/proc/nowhere'. allowed is a folder that can be created and written"
  "restart_empty|-var restart ${RESTARTS}/empty.restart|impact_plate: variable restart: '${RESTARTS}/empty.restart' is empty (0 bytes). allowed is none or a restart file written by a run"
  "restart_foreign|-var restart ${RESTARTS}/foreign.restart|impact_plate: variable restart: '${RESTARTS}/foreign.restart' is cut short or not a restart file of liggghts-crush (no seal at its end). allowed is none or a restart file"
  "stl_open|-var particle_stl ${BAD_STL}/open.stl|crush/stl: STL file ${BAD_STL}/open.stl is not closed: 3 edges do not belong to exactly two triangles. allowed is the closed surface of a solid"
  "stl_flipped|-var particle_stl ${BAD_STL}/flipped.stl|crush/stl: STL file ${BAD_STL}/flipped.stl is not consistently oriented: 3 edges are run along the same way by both their triangles. allowed is a surface whose triangles all face outwards"
  "stl_dented|-var particle_stl ${BAD_STL}/dented.stl|crush/stl: STL file ${BAD_STL}/dented.stl is not convex: the mesh holds 6.667e-07 m^3, its convex hull 1.333e-06 m^3 (the particle, the hull, is 100 % heavier). allowed is a convex shape, or -var hull yes to run its convex hull"
  "stl_cut|-var particle_stl ${BAD_STL}/cut.stl|crush/stl: STL file ${BAD_STL}/cut.stl is cut short: no 'endsolid' after its last facet"
  "hull_word|-var hull maybe|particle.in: variable hull: 'maybe' is not allowed. allowed are yes, no"
  "beta_table_none|-var progeny beta|feed.in: variable beta_table: none is not allowed with progeny beta. allowed is a file of rows"
  "beta_table_missing|-var progeny beta -var beta_table nowhere.txt|feed.in: variable beta_table: cannot read 'nowhere.txt'. allowed is none or a file that can be read"
  "single_sphere_size_metres|-var single_sphere_size 4|feed.in: variable single_sphere_size: 4 is not allowed. allowed is < 0.185336 m"
  "min_size_metres|-var min_size 2|feed.in: variable min_size: 2 is not allowed. allowed is < 0.185336 m"
  "stl_millimetres|-var particle_stl ${BAD_STL}/tetra_mm.stl|particle.in: variable particle_stl: ${BAD_STL}/tetra_mm.stl makes a particle of d_eq 13.6557 m. allowed is d_eq < 0.15 m (half the width of the simulation box, 0.3 m). an STL in millimetres where metres belong is 1000 times too large"
  "stl_tiny|-var particle_stl ${BAD_STL}/tetra_tiny.stl|particle.in: variable particle_stl: ${BAD_STL}/tetra_tiny.stl makes a particle of d_eq 1.36557e-05 m. allowed is d_eq >= 0.001 m (1 mm. the STL is read in metres)"
  "unknown_var|-var spead 30|variable 'spead' is not used by this deck. its variables are . the nearest is 'speed'. a driver that passes more variables than a deck reads gives -var unused_vars warn"
  "unknown_vars|-var rpm 1000 -var sede 2|variable 'rpm' is not used by this deck. its variables are . not used either: 'sede'"
  "unused_vars_mode|-var unused_vars maybe -var rpm 1000|variable unused_vars: 'maybe' is not allowed. allowed are error, warn")

# -var breakage_file (input/common/breakage.in), read by every deck: a missing file and one with a
# line that is no breakage variable are refused, naming the variable, the file and the line.
set(BAD_BREAKAGE ${CMAKE_CURRENT_BINARY_DIR}/breakage)
file(WRITE ${BAD_BREAKAGE}/typo.in "# fitted\nvariable tav_a equal 30\n")
file(WRITE ${BAD_BREAKAGE}/word.in "variable progeny index cubic\n")
foreach(deck plate|input/impact_plate/in.impact_plate rotary|input/rotary_impact/in.rotary_impact stream|input/stream/in.stream)
  string(REPLACE "|" ";" deck "${deck}")
  list(GET deck 0 prefix)
  list(GET deck 1 file)
  crush_bad_deck_table(${prefix}.breakage_file ${file}
    "missing|-var breakage_file nowhere/fit.in|breakage.in: variable breakage_file: cannot read 'nowhere/fit.in'. allowed is none or a file of breakage variables"
    "typo|-var breakage_file ${BAD_BREAKAGE}/typo.in|breakage.in: variable breakage_file: ${BAD_BREAKAGE}/typo.in:2: variable 'tav_a' is not a breakage variable. allowed are '#' comments"
    "word|-var breakage_file ${BAD_BREAKAGE}/word.in|breakage.in: variable breakage_file: ${BAD_BREAKAGE}/word.in:1: variable progeny: 'cubic' is not allowed. allowed are linear, gaudin-schumann, beta")
endforeach()

# hull yes: the dented particle runs as its convex hull, with a warning naming both volumes.
add_test(NAME reliability.plate.stl_hull_yes
         COMMAND ${REFUSE} 0 "WARNING: crush/stl: STL file ${BAD_STL}/dented.stl is not convex: the mesh holds 6.667e-07 m^3, its convex hull 1.333e-06 m^3 (the particle, the hull, is 100 % heavier). its convex hull is run (hull yes)"
                 ${CRUSH_EXE} -in input/impact_plate/in.impact_plate -log none -echo none -var particle_stl ${BAD_STL}/dented.stl
                 -var hull yes -var tend 0.0005 -var out ${BAD_OUT}/plate.stl_hull_yes
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(reliability.plate.stl_hull_yes PROPERTIES TIMEOUT 120 LABELS bad_input)

# Paths with spaces (out, the log, particle_stl): the deck reads them through links without spaces
# (LIGGGHTS splits deck lines at spaces); the run completes in the spaced folder, the links go.
add_test(NAME reliability.plate.spaced_paths
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/spaced_paths.sh ${CRUSH_EXE} "${CMAKE_CURRENT_BINARY_DIR}/spaced paths"
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(reliability.plate.spaced_paths PROPERTIES TIMEOUT 120 LABELS bad_input
                     PASS_REGULAR_EXPRESSION "spaced paths: out, log and particle_stl with spaces: exit 0")

crush_bad_deck_table(rotary input/rotary_impact/in.rotary_impact
  "rpm_zero|-var rpm 0|rotary_impact: variable rpm: 0 is not allowed. allowed is in (0, 5000? rev/min"
  "rpm_text|-var rpm fast|rotary_impact: variable rpm: 'fast' is not a number. allowed is a number in (0, 5000? rev/min"
  "rpm_huge|-var rpm 99999|rotary_impact: variable rpm: 99999 is not allowed. allowed is in (0, 5000? rev/min"
  "ramp|-var ramp -1|rotary_impact: variable ramp: -1 is not allowed. allowed is >= 0 s"
  "rotor|-var rotor spinning|rotary_impact: variable rotor: 'spinning' is not allowed. allowed are fast, reference, static"
  "fast|-var fast 2|rotary_impact: variable fast: '2' is not allowed. allowed are 0, 1"
  "offset_negative|-var offset -0.001|rotary_impact: variable offset: -0.001 is not allowed. allowed is >= 0 m"
  "offset_tube|-var offset 0.01|rotary_impact: variable offset: 0.01 is not allowed: the particle would touch the feed tube. allowed is < 0.0079486 m"
  "z0_negative|-var z0 -1|rotary_impact: variable z0: -1 is not allowed. allowed is in (0, 0.3? m"
  "z0_in_cone|-var z0 0.015|rotary_impact: variable z0: 0.015 is not allowed: the particle would start in the dividing cone. allowed is >="
  "v0|-var v0 -1|rotary_impact: variable v0: -1 is not allowed. allowed is 0 to 100 m/s"
  "binsize|-var binsize 0|rotary_impact: variable binsize: 0 is not allowed. allowed is > 0 m"
  "tend_before_fall|-var tend 0.05|rotary_impact: variable tend: 0.05 is not allowed: the clock starts at z0 (0.097941 s to the cone). allowed is > 0.097941 s"
  "restart_missing|-var restart nowhere.restart|rotary_impact: variable restart: cannot read 'nowhere.restart'"
  "stl_wider_than_tube|-var particle_stl ${BAD_STL}/tetra_wide.stl|particle.in: variable particle_stl: ${BAD_STL}/tetra_wide.stl makes a particle of d_eq 0.0682784 m. allowed is d_eq < 0.04 m (the inner diameter of the feed tube). an STL in millimetres where metres belong is 1000 times too large"
  "stl_millimetres|-var particle_stl ${BAD_STL}/tetra_mm.stl|particle.in: variable particle_stl: ${BAD_STL}/tetra_mm.stl makes a particle of d_eq 13.6557 m. allowed is d_eq < 0.04 m (the inner diameter of the feed tube)")
# A ramp longer than the run: allowed (a start-up study), with a warning that rpm is never reached.
add_test(NAME reliability.rotary.ramp_beyond_tend
         COMMAND ${REFUSE} 0 "WARNING: rotary_impact: variable ramp: 2 s is longer than the run (tend 0.11 s): the rotor turns at 55 rev/min at tend, not at rpm 1000 rev/min. allowed (a start-up study), but nothing meets the rotor at rpm"
                 ${CRUSH_EXE} -in input/rotary_impact/in.rotary_impact -log none -echo none -var ramp 2 -var tend 0.11
                 -var breakage no -var out ${BAD_OUT}/rotary.ramp_beyond_tend
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(reliability.rotary.ramp_beyond_tend PROPERTIES TIMEOUT 120 LABELS bad_input)

crush_bad_deck_table(stream input/stream/in.stream
  "rate|-var rate 0|stream: variable rate: 0 is not allowed. allowed is > 0 kg/s"
  "duration|-var duration -1|stream: variable duration: -1 is not allowed. allowed is > 0 s"
  "rpm|-var rpm -5|stream: variable rpm: -5 is not allowed. allowed is in (0, 5000? rev/min"
  "z0|-var z0 0|stream: variable z0: 0 is not allowed. allowed is 0.075 to 0.3 m"
  "v_rest|-var v_rest -1|stream: variable v_rest: -1 is not allowed. allowed is 0 to 1 m/s"
  "restart|-var restart out/stream/restart.interrupted|stream: variable restart: cannot read 'out/stream/restart.interrupted'. allowed is none or a restart file"
  "particle_stl|-var particle_stl ${BAD_STL}/tetra_wide.stl|stream: variable particle_stl: '${BAD_STL}/tetra_wide.stl' is not allowed. allowed is none"
  "particle_sphere|-var particle sphere|stream: variable particle: 'sphere' is not allowed. allowed is polyhedron")

# Deck lines (tests/reliability/in.bad_line completed by LINE; "\n" separates lines): our styles'
# arguments, contact properties and the start checks of crush/feed.
set(P5 "crush/feed b shape input/shapes/particle5.stl density 2700 position")
set(WALL "model hysteretic/linear tangential linear/coulomb")
set(CRUSH_BAD_LINES
    "checkpoint_no_restart|fix c all crush/checkpoint tend 1|fix crush/checkpoint: keyword restart is required"
    "checkpoint_unknown|fix c all crush/checkpoint restart r.restart every 5|fix crush/checkpoint: unknown keyword every. allowed are restart, ledger, tend, keep"
    "checkpoint_tend|fix c all crush/checkpoint restart r.restart tend -1|fix crush/checkpoint: keyword tend: -1 is not allowed. allowed is > 0 s"
    "check_rule|variable x index 1\ncrush/check deck x colour red|crush/check: unknown rule colour. use crush/check WHO NAME real"
    "check_no_variable|crush/check deck nothere real|crush/check: no variable nothere"
    "error_numbers|crush/error deck: variable a: 1.23456789012 is not allowed|ERROR: deck: variable a: 1.23457 is not allowed"
    "mu_s_negative|fix m4 all property/global coefficientFriction peratomtypepair 2 -0.5 0.6 0.6 0.6|tangential linear/coulomb: coefficientFriction (mu_s) -0.5 for types 1 1 is not allowed. use mu_s >= 0"
    "softening_huge|fix m5 all property/global stiffnessSoftening scalar 1e308|model hysteretic/linear: stiffnessSoftening = 1e+308 is not allowed. allowed is in (0, 1?"
    "softening_zero|fix m5 all property/global stiffnessSoftening scalar 0|model hysteretic/linear: stiffnessSoftening = 0 is not allowed. allowed is in (0, 1?"
    "residual_one|fix m5 all property/global residualForceFactor scalar 1|model hysteretic/linear: residualForceFactor = 1 is not allowed. allowed is in ?0, 1)"
    "stiffness_ratio|fix m5 all property/global tangentialStiffnessRatio scalar 0|tangential linear/coulomb: tangentialStiffnessRatio = 0 is not allowed. allowed is > 0"
    "feed_outside_box|${P5} 0 0 0.095|crush/feed: particle 1 fed to fix b (input/shapes/particle5.stl at 0 0 0.095 m) reaches outside the simulation box: it spans z"
    "feed_in_plane|fix p all wall/gran ${WALL} primitive type 2 zplane 0.0\n${P5} 0 0 0|crush/feed: particle 1 fed to fix b (input/shapes/particle5.stl at 0 0 0 m) overlaps the primitive wall of fix p"
    "feed_in_mesh|fix plate all mesh/surface file meshes/impact_plate.stl type 2\nfix w all wall/gran ${WALL} mesh n_meshes 1 meshes plate\n${P5} 0 0 0.005|crush/feed: particle 1 fed to fix b (input/shapes/particle5.stl at 0 0 0.005 m) overlaps the mesh of fix plate"
    # feed_clump_in_plane: the plane lies 0.07 mm below particle 5, where its cover clump starts (checked
    # by hand) and its surface clump, reaching about 0.35 mm out of the polyhedron, does not.
    "feed_clump_in_plane|fix p all wall/gran ${WALL} primitive type 2 zplane -0.0106\n${P5} 0 0 0 clump surface spheres 40|crush/feed: particle 1 fed to fix b (input/shapes/particle5.stl at 0 0 0 m) overlaps the primitive wall of fix p"
    "feed_on_feed|${P5} 0 0 0\n${P5} 0.01 0 0|crush/feed: particle 2 fed to fix b (input/shapes/particle5.stl at 0.01 0 0 m) overlaps particle 1 fed to fix b before it"
    "keyword_twice_checkpoint|fix c all crush/checkpoint restart r.restart tend 1 tend 2|fix crush/checkpoint: keyword tend given twice. give it once"
    "keyword_twice_breakage|fix b all breakage/tavares seed 1 seed 2|fix breakage/tavares: keyword seed given twice. give it once"
    "keyword_twice_contact|fix crush_contact all crush/contact dt_fraction 0.1 dt_fraction 0.9|fix crush/contact: keyword dt_fraction given twice. give it once"
    "keyword_twice_feed|${P5} 0 0 0 spheres 2 spheres 4|crush/feed: keyword spheres given twice. give it once"
    "second_contact|fix other all crush/contact|fix crush/contact: fixes crush_contact and other are both crush/contact. allowed is one per run"
    "feed_mass_scale|${P5} 0 0 0 mass 0.009 scale 2|crush/feed: keywords mass and scale given together: mass sets the size, so scale would be dropped. allowed is one of them"
    "feed_velocity_huge|${P5} 0 0 0 velocity 0 0 1e308|crush/feed: keyword velocity: 1e308 is not allowed. allowed is -1000 to 1000 m/s"
    "feed_omega_huge|${P5} 0 0 0 omega 1e9 0 0|crush/feed: keyword omega: 1e9 is not allowed. allowed is -100000 to 100000 rad/s"
    "feed_on_body|${P5} 0 0 0\n${P5} 0.05 0 0\nrun 1\n${P5} 0.051 0 0|crush/feed: particle 3 fed to fix b (input/shapes/particle5.stl at 0.051 0 0 m) overlaps atom")
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/in.bad_line bad_line_template)
foreach(entry ${CRUSH_BAD_LINES})
  crush_bad_input_entry("${entry}" name line pattern)
  string(REPLACE "\${line}" "${line}" deck "${bad_line_template}")
  string(REPLACE "\\n" "\n" deck "${deck}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/lines/in.${name} "${deck}")
  add_test(NAME reliability.line.${name}
           COMMAND ${REFUSE} 1 "${pattern}" ${CRUSH_EXE} -in ${CMAKE_CURRENT_BINARY_DIR}/lines/in.${name} -log none -echo none
                   -var out ${BAD_OUT}/line.${name}  # the breakage fix writes its files there, not in the source tree
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(reliability.line.${name} PROPERTIES TIMEOUT 120 LABELS bad_input)
endforeach()

# crush-post: a wrong command line is exit status 2 (CLI11's message), a bad or incomplete input
# file exit status 1 naming it. The files are written here; ledger rows are one intact body.
set(POST_FILES ${CMAKE_CURRENT_BINARY_DIR}/post_files)
set(ROW "body,1,0,0,0.009,3.3333333333333333e-06,0.0185,0.0185,0.02,0.018,0.015,0,0,0,0,0,0,1,0,0,0")
set(COLUMNS "kind,id,parent,generation,mass,volume,d_eq,d_sieve,a,b,c,x,y,z,vx,vy,vz,qw,qx,qy,qz")
set(HEADER "# crush-ledger v1 feed_mass=0.009 feed_size=0.0185 seed=1")
file(WRITE ${POST_FILES}/good/ledger.csv "${HEADER} time=0.004 speed=25.2\n${COLUMNS}\n${ROW}\n")
file(WRITE ${POST_FILES}/interrupted/ledger.csv
     "${HEADER} time=0.0012 speed=25.2 interrupted=SIGTERM tend=0.004\n${COLUMNS}\n${ROW}\n")
file(WRITE ${POST_FILES}/failed/ledger.csv "${HEADER} time=0.004 speed=25.2\n${COLUMNS}\n${ROW}\n")
file(WRITE ${POST_FILES}/failed/FAILED "exit 1: ERROR: ...\n")
set(HEADER2 "# crush-ledger v3 status=complete feed_mass=0.009 feed_size=0.0185 seed=1 min_size=0.0015")
file(WRITE ${POST_FILES}/complete/ledger.csv "${HEADER2} time=0.004 speed=25.2\n${COLUMNS}\n${ROW}\n")
file(WRITE ${POST_FILES}/running/ledger.csv
     "# crush-ledger v3 status=running feed_mass=0.009 feed_size=0.0185 seed=1 time=0.002 min_size=0.0015 speed=25.2\n${COLUMNS}\n${ROW}\n")
file(WRITE ${POST_FILES}/running/timeseries.txt "# time(s) step\n0 0\n")
file(WRITE ${POST_FILES}/marked/ledger.csv "${HEADER2} time=0.004 speed=25.2\n${COLUMNS}\n${ROW}\n")
file(WRITE ${POST_FILES}/marked/RUNNING "")
file(WRITE ${POST_FILES}/slip/ledger.csv
     "${HEADER2} time=0.004\n${COLUMNS}\nbody,1,0,0,0.009,3.3333333333333333e-06,18.5,18.5,20,18,15,0,0,0,0,0,0,1,0,0,0\n")
file(WRITE ${POST_FILES}/heavy/ledger.csv
     "# crush-ledger v3 status=complete feed_mass=9 feed_size=0.0185 seed=1 time=0.004 min_size=0.0015\n${COLUMNS}\nbody,1,0,0,9,3.3333333333333333e-06,0.0185,0.0185,0.02,0.018,0.015,0,0,0,0,0,0,1,0,0,0\n")
file(WRITE ${POST_FILES}/version/ledger.csv "# crush-ledger v9 feed_mass=0.009 feed_size=0.0185 seed=1 time=0.004\n${COLUMNS}\n${ROW}\n")
file(WRITE ${POST_FILES}/mass/ledger.csv "# crush-ledger v1 feed_mass=0.01 feed_size=0.0185 seed=1 time=0.004\n${COLUMNS}\n${ROW}\n")
string(REPLACE "0.009,3.33" "heavy,3.33" bad_row "${ROW}")
file(WRITE ${POST_FILES}/number/ledger.csv "${HEADER} time=0.004\n${COLUMNS}\n${bad_row}\n")
file(WRITE ${POST_FILES}/events.csv "# crush-events v1\ntime,step,kind\n")
set(POST $<TARGET_FILE:crush-post>)
function(crush_bad_post_table status)
  foreach(entry ${ARGN})
    crush_bad_input_entry("${entry}" name argument pattern)
    separate_arguments(words UNIX_COMMAND "${argument}")
    add_test(NAME reliability.post.${name} COMMAND ${REFUSE} ${status} "${pattern}" ${POST} ${words}
             WORKING_DIRECTORY ${POST_FILES})
    set_tests_properties(reliability.post.${name} PROPERTIES TIMEOUT 60 LABELS bad_input)
  endforeach()
endfunction()
crush_bad_post_table(2
  "no_command||A subcommand is required"
  "unknown_option|product good/ledger.csv --colour|The following argument was not expected: --colour"
  "bin_negative|product good/ledger.csv --bin -1|--bin: '-1' is not allowed. allowed is a number > 0 (mm)"
  "sieves_text|product good/ledger.csv --sieves 1,abc|--sieves: 'abc' is not allowed. allowed is a number > 0 (mm)"
  "size|product good/ledger.csv --size d_max|--size: d_max not in {d_eq,d_sieve}"
  "missing_ledger|product nowhere.csv|LEDGER: File does not exist: nowhere.csv"
  "batch_no_dir|batch|DIR is required"
  "series_window|series good --window 0 --out series|--window: '0' is not allowed. allowed is a number > 0 (ms)")
crush_bad_post_table(1
  "interrupted|product interrupted/ledger.csv|interrupted/ledger.csv: the run was interrupted by SIGTERM at time 0.0012 s of tend 0.004 s"
  "interrupted_plot|plot interrupted/ledger.csv --out plot|interrupted/ledger.csv: the run was interrupted by SIGTERM at time 0.0012 s of tend 0.004 s"
  "interrupted_batch|batch interrupted good|interrupted/ledger.csv: the run was interrupted by SIGTERM. --allow-incomplete reads it anyway"
  "failed_folder|batch failed|failed/ledger.csv: the run failed: its folder has the mark failed/FAILED of scripts/sweep"
  "failed_shapes|shapes failed/ledger.csv --vtp x.vtp|the run failed: its folder has the mark"
  "running|product running/ledger.csv|running/ledger.csv: the run has not finished (status=running in its header at time 0.002 s: it is still running, or it was killed or ended before its final write. see its log). --allow-incomplete reads it anyway"
  "running_batch|batch complete running|running/ledger.csv: the run has not finished (status=running"
  "running_plot|plot running/ledger.csv --out plot|running/ledger.csv: the run has not finished (status=running"
  "running_series|series running --out series|running/ledger.csv: the run has not finished (status=running"
  "running_shapes|shapes running/ledger.csv --vtp x.vtp|running/ledger.csv: the run has not finished (status=running"
  "running_mark|batch marked|marked/ledger.csv: the run has not finished: its folder has the mark marked/RUNNING of scripts/sweep"
  "size_slip|product slip/ledger.csv|slip/ledger.csv: body 1 has d_eq 18500 mm, 1e+03 times the feed size 18.5 mm: no fragment outgrows its feed, so the sizes are likely in mm where metres belong. allowed is a ledger whose sizes are in metres"
  "version|product version/ledger.csv|version/ledger.csv:1: unknown ledger format version 'v9'"
  "mass_balance|product mass/ledger.csv|mass/ledger.csv:1: feed_mass = 0.01 kg but the rows' masses add up to 0.009 kg (relative difference 0.1, allowed 1e-9)"
  "number|product number/ledger.csv|number/ledger.csv:3: mass = 'heavy' is not a finite number"
  "events_columns|events events.csv|events.csv:2: column row must be"
  "stream_not_stream|stream good --out stream|stream: good is not a stream run: its ledger.csv is of a single-particle deck (no rate_kg_s key)")
# --allow-incomplete reads them (with a warning), before or after the command's options.
add_test(NAME reliability.post.allow_incomplete
         COMMAND ${REFUSE} 0 "warning: interrupted/ledger.csv: the run was interrupted by SIGTERM"
                 ${POST} product interrupted/ledger.csv --allow-incomplete
         WORKING_DIRECTORY ${POST_FILES})
add_test(NAME reliability.post.mass_slip
         COMMAND ${REFUSE} 0 "crush-post: warning: heavy/ledger.csv: feed_mass 9 kg and feed_size 0.0185 m make a density of 2.71e+06 kg/m^3 (limestone 2700): likely a mass in g or a size in mm"
                 ${POST} product heavy/ledger.csv
         WORKING_DIRECTORY ${POST_FILES})
set_tests_properties(reliability.post.mass_slip PROPERTIES LABELS bad_input)
add_test(NAME reliability.post.complete
         COMMAND ${REFUSE} 0 "complete/ledger.csv" ${POST} product complete/ledger.csv
         WORKING_DIRECTORY ${POST_FILES})
set_tests_properties(reliability.post.complete PROPERTIES LABELS bad_input)
add_test(NAME reliability.post.allow_incomplete_batch
         COMMAND ${REFUSE} 0 "2 runs in 1 parameter sets"
                 ${POST} --allow-incomplete batch interrupted good
         WORKING_DIRECTORY ${POST_FILES})

# crush-calibrate: numbers inside their columns' ranges that no test can have (the unit slip named),
# refused before any run; a t10 fit from one energy says A and b' are not determined.
set(CAL_FILES ${CMAKE_CURRENT_BINARY_DIR}/calibrate_files)
file(WRITE ${CAL_FILES}/heavy.csv "experiment,shape,mass_kg,speed_m_per_s,sieve_mm,passing_percent\nA,5,9,25,4.75,50\n")
file(WRITE ${CAL_FILES}/metres.csv "experiment,shape,speed_m_per_s,sieve_mm,passing_percent\nA,5,25,0.00236,20\nA,5,25,0.00475,50\n")
file(WRITE ${CAL_FILES}/largest.csv "experiment,shape,speed_m_per_s,sieve_mm,passing_percent,largest_mm\nA,5,25,4.75,50,45\n")
file(WRITE ${CAL_FILES}/t10_one_energy.csv "e_J_per_kg,t10_percent,size_m\n300,3.5,0.002\n300,3.6,0.002\n300,3.4,0.002\n")
set(CALIBRATE $<TARGET_FILE:crush-calibrate>)
foreach(entry
    "mass_kg|heavy.csv|heavy.csv:2: experiment A: field mass_kg: 9 kg is a limestone particle of 185.336 mm (volume-equivalent), too large for the impact plate deck. likely a mass in g given as kg. allowed is the particle's mass in kg"
    "sieve_metres|metres.csv|metres.csv:2: experiment A: field sieve_mm: every sieve is below 0.1 mm (the largest 0.00475 mm) for a particle of 18.5336 mm. likely sieves in metres. allowed is the apertures in mm"
    "largest_above_feed|largest.csv|largest.csv:2: experiment A: field largest_mm: 45 mm is above the particle's own size 18.5336 mm (volume-equivalent). the largest fragment cannot outgrow its particle, so it is likely in another unit")
  crush_bad_input_entry("${entry}" name file pattern)
  add_test(NAME reliability.calibrate.${name}
           COMMAND ${REFUSE} 1 "${pattern}" ${CALIBRATE} dem --experiments ${file} --out ${name}.out --no-plots
           WORKING_DIRECTORY ${CAL_FILES})
  set_tests_properties(reliability.calibrate.${name} PROPERTIES TIMEOUT 60 LABELS bad_input)
endforeach()
add_test(NAME reliability.calibrate.t10_one_energy
         COMMAND ${REFUSE} 0 "note: A and b' are not determined by the data: every record has the same normalised energy"
                 ${CALIBRATE} lab --t10 t10_one_energy.csv --out t10.out --no-plots
         WORKING_DIRECTORY ${CAL_FILES})
set_tests_properties(reliability.calibrate.t10_one_energy PROPERTIES TIMEOUT 60 LABELS bad_input)

# Interruption: SIGTERM/SIGINT mid-run and in set-up, the marked ledger refused by crush-post, and
# the run resumed with -var restart to the uninterrupted run's ledger; a run ending with an error
# marks its ledger failed (interrupt.sh says more).
foreach(case resume sigint setup mpi error running diskfull cost)
  add_test(NAME reliability.interrupt.${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh ${CRUSH_EXE} $<TARGET_FILE:crush-post> ${case}
                   ${CMAKE_CURRENT_BINARY_DIR}/interrupt.${case} ${CMAKE_SOURCE_DIR}/scripts/mpirun
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(reliability.interrupt.${case} PROPERTIES TIMEOUT 300 LABELS interrupt)
endforeach()
set_tests_properties(reliability.interrupt.mpi PROPERTIES PROCESSORS 2)
set_tests_properties(reliability.interrupt.diskfull PROPERTIES SKIP_RETURN_CODE 77)

# scripts/sweep with one run refused (rpm 99999): the other run completes and enters the batch, the
# failed one is listed with its reason and the sweep exits 1.
add_test(NAME reliability.sweep_failed_run
         COMMAND ${CMAKE_SOURCE_DIR}/scripts/sweep --rpm "1000 99999" --seeds 1 --jobs 2
                 --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_failed -- -var tend 0.11 -var breakage no
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(reliability.sweep_failed_run PROPERTIES PROCESSORS 2 TIMEOUT 600
                     ENVIRONMENT CRUSH_BUILD=${CMAKE_BINARY_DIR}
                     PASS_REGULAR_EXPRESSION "failed run .*rpm99999_shape7_seed1: exit 1: ERROR: rotary_impact: variable rpm: 99999 is not allowed.*batch tables and plots in .* \\(1 failed runs\\)")

# scripts/sweep in a folder with spaces, stopped by SIGTERM: its runs stop, are waited for and marked.
add_test(NAME reliability.interrupt.sweep_stop
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_stop.sh ${CMAKE_CURRENT_BINARY_DIR}/sweep_stop
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(reliability.interrupt.sweep_stop PROPERTIES PROCESSORS 2 TIMEOUT 300 LABELS interrupt
                     ENVIRONMENT CRUSH_BUILD=${CMAKE_BINARY_DIR})
