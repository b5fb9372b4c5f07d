gw_add_stage(deckflow)
# The row kernels are written as selects over whole vectors; under the default trapping math
# GCC 12 may not speculate the compares, square roots and divisions of the unselected lanes, and
# leaves the slope and face loops scalar on AVX2 targets (it vectorises them only with AVX-512
# masks). No code here reads the floating-point exception flags; every lane computes the same
# correctly rounded operations as the scalar code, so the results are unchanged.
set_source_files_properties(src/solver.cpp src/riemann.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
