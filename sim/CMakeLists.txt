# sim: the DEM solver, specimen builders, virtual tests, writers. No Qt.
file(GLOB_RECURSE PETIOLAB_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(petiolab_sim STATIC ${PETIOLAB_SIM_SOURCES})
target_link_libraries(petiolab_sim
  PUBLIC petiolab_core Eigen3::Eigen
  PRIVATE petiolab_warnings)
if(OpenMP_CXX_FOUND)
  target_link_libraries(petiolab_sim PUBLIC OpenMP::OpenMP_CXX)
endif()
# sqrt without the errno branch in the force loops (nothing in sim/ reads errno).
target_compile_options(petiolab_sim PRIVATE -fno-math-errno)
# Lets a build run from anywhere find resources/presets (overridable with PETIOLAB_PRESETS).
target_compile_definitions(petiolab_sim PRIVATE PETIOLAB_SOURCE_DIR_FOR_PRESETS="${PROJECT_SOURCE_DIR}")
# The SIMD lanes (bonds, unbonded Hertz pairs): no FP-trap semantics, so the vectoriser may compute both
# sides of a select (values are unchanged; nothing in sim/ reads the FP flags);
# no fused multiply-add in the AVX2/AVX-512 clones, so every clone rounds exactly
# like the baseline scalar code (same numbers on any x86-64; an FMA's different
# rounding of |d|^2 is amplified a millionfold in the overlap Ri + Rj - |d|).
set_source_files_properties(BondLaneBatch.cpp HertzPairBatch.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-ffp-contract=off")
