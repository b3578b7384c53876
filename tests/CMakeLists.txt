# One GoogleTest executable per folder; every *_test.cpp in the folder is part
# of it, linked to LIBS, labelled with the folder's name. Tests find their
# fixtures through PETIOLAB_SOURCE_DIR. TIMEOUT (s) where a folder's tests need
# longer than the suite's default (scripts/test.sh: 600 s).
function(petiolab_add_test_folder folder)
  cmake_parse_arguments(PARSE_ARGV 1 _arg "" "TIMEOUT" "LIBS")
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT _sources)
    return()
  endif()
  set(_target petiolab_${folder}_tests)
  add_executable(${_target} ${_sources})
  target_link_libraries(${_target} PRIVATE ${_arg_LIBS} GTest::gtest GTest::gtest_main petiolab_warnings)
  target_compile_definitions(${_target} PRIVATE
    PETIOLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PETIOLAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(_properties LABELS ${folder})
  if(_arg_TIMEOUT)
    list(APPEND _properties TIMEOUT ${_arg_TIMEOUT})
  endif()
  gtest_discover_tests(${_target} DISCOVERY_TIMEOUT 60 PROPERTIES ${_properties})
endfunction()

petiolab_add_test_folder(core LIBS petiolab_core)
petiolab_add_test_folder(fitting LIBS petiolab_fitting)
petiolab_add_test_folder(imaging LIBS petiolab_imaging)
petiolab_add_test_folder(sim LIBS petiolab_sim)
petiolab_add_test_folder(app LIBS petiolab_cli)
# Calibrations of studies from a continuum truth against the issue-12 bounds:
# a few minutes each on two cores.
petiolab_add_test_folder(accuracy LIBS petiolab_cli TIMEOUT 1500)

# The hostile command lines of issue 16 against the real binary, under a
# memory limit and a timeout (tests/cli/hostile_cli.sh).
add_test(NAME cli.hostile_inputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile_cli.sh $<TARGET_FILE:petiolab> ${PROJECT_SOURCE_DIR}
          ${PROJECT_BINARY_DIR}/test-tmp/hostile "${PETIOLAB_SANITIZE}")
set_tests_properties(cli.hostile_inputs PROPERTIES LABELS app TIMEOUT 1200)

# Layering rules of DESIGN.md section 2, checked on every run.
add_test(NAME layering.dependencies_point_one_way
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt AND TARGET petiolab_gui_lib)
  add_subdirectory(gui)
endif()
