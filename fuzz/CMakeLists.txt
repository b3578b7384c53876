# Fuzz targets (issue 16). Each target_*.cpp defines LLVMFuzzerTestOneInput.
#  - With PETIOLAB_FUZZ=ON (clang): real libFuzzer binaries, petiolab_fuzz_<name>,
#    run by scripts/fuzz.sh for a fixed budget from fuzz/corpus/<name>.
#  - Always: a replay binary per target (ReplayMain.cpp) and a CTest test that
#    runs the seed corpus and tests/fuzz-regressions/<name> (inputs of past
#    findings) through it, under whatever compiler and sanitizers the build has.
set(PETIOLAB_FUZZ_TARGETS curve_csv image_loader study_json import_table run_cache design_csv)
set(_libs_curve_csv petiolab_core)
set(_libs_image_loader petiolab_imaging)
set(_libs_study_json petiolab_core)
set(_libs_import_table petiolab_workflow)
set(_libs_run_cache petiolab_fitting)
set(_libs_design_csv petiolab_fitting)

foreach(_t IN LISTS PETIOLAB_FUZZ_TARGETS)
  set(_src ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${_t}.cpp)
  if(PETIOLAB_FUZZ)
    add_executable(petiolab_fuzz_${_t} ${_src})
    target_link_libraries(petiolab_fuzz_${_t} PRIVATE ${_libs_${_t}} petiolab_warnings)
    target_include_directories(petiolab_fuzz_${_t} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_options(petiolab_fuzz_${_t} PRIVATE -fsanitize=fuzzer)
    target_link_options(petiolab_fuzz_${_t} PRIVATE -fsanitize=fuzzer)
    set_target_properties(petiolab_fuzz_${_t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  endif()
  if(PETIOLAB_BUILD_TESTS)
    add_executable(petiolab_replay_${_t} ${_src} ${CMAKE_CURRENT_SOURCE_DIR}/ReplayMain.cpp)
    target_link_libraries(petiolab_replay_${_t} PRIVATE ${_libs_${_t}} petiolab_warnings)
    target_include_directories(petiolab_replay_${_t} PRIVATE ${PROJECT_SOURCE_DIR})
    set(_inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_t})
    if(EXISTS ${PROJECT_SOURCE_DIR}/tests/fuzz-regressions/${_t})
      list(APPEND _inputs ${PROJECT_SOURCE_DIR}/tests/fuzz-regressions/${_t})
    endif()
    add_test(NAME fuzz.replay_${_t} COMMAND petiolab_replay_${_t} ${_inputs})
    set_tests_properties(fuzz.replay_${_t} PROPERTIES LABELS fuzz TIMEOUT 600)
  endif()
endforeach()
