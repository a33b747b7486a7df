# -DCRUSH_SANITIZE=ON (scripts/sanitize, build folder build-asan): our code (src/, post/, tests/)
# built with AddressSanitizer and UndefinedBehaviorSanitizer (LIGGGHTS, MPI and the other
# libraries stay as Debian built them, uninstrumented). Tests without a label of their own get the
# label `sanitize`; scripts/sanitize runs them all.
option(CRUSH_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer; tests get the label sanitize" OFF)
if(CRUSH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  set_property(DIRECTORY ${CMAKE_SOURCE_DIR} APPEND PROPERTY LABELS sanitize)
endif()
