# One GoogleTest executable per library folder; every *_test.cpp in the folder
# is part of it. Tests find their fixtures through PETIOLAB_SOURCE_DIR.
function(petiolab_add_test_folder folder)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT _sources)
    return()
  endif()
  set(_target petiolab_${folder}_tests)
  add_executable(${_target} ${_sources})
  target_link_libraries(${_target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main petiolab_warnings)
  target_compile_definitions(${_target} PRIVATE
    PETIOLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PETIOLAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${_target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder})
endfunction()

petiolab_add_test_folder(core petiolab_core)
petiolab_add_test_folder(fitting petiolab_fitting)
petiolab_add_test_folder(imaging petiolab_imaging)
petiolab_add_test_folder(sim petiolab_sim)
petiolab_add_test_folder(app petiolab_cli)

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
