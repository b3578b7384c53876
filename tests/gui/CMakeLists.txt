# Qt Test widget tests, run in Qt's offscreen platform (no display needed).
find_package(Qt6 REQUIRED COMPONENTS Test)
# The widget tests run the solver; under the sanitizers it is about ten times
# slower (scripts/test-sanitize.sh), so they get longer there.
set(_gui_timeout 300)
if(PETIOLAB_SANITIZE)
  set(_gui_timeout 1500)
endif()
file(GLOB _gui_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(_src ${_gui_tests})
  get_filename_component(_name ${_src} NAME_WE)
  set(_target petiolab_gui_${_name})
  add_executable(${_target} ${_src} ${CMAKE_CURRENT_SOURCE_DIR}/GuiTestStudy.cpp)
  target_include_directories(${_target} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(${_target} PROPERTIES AUTOMOC ON)
  target_link_libraries(${_target} PRIVATE petiolab_gui_lib Qt6::Test petiolab_warnings)
  target_compile_definitions(${_target} PRIVATE
    PETIOLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PETIOLAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME gui.${_name} COMMAND ${_target})
  set_tests_properties(gui.${_name} PROPERTIES
    LABELS gui TIMEOUT ${_gui_timeout}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endforeach()
# The report test runs the two front ends headless.
if(TARGET petiolab_gui_report_test)
  add_dependencies(petiolab_gui_report_test petiolab petiolab-gui)
endif()
# The simulation test runs `petiolab simulate` beside the page.
if(TARGET petiolab_gui_simulation_test)
  add_dependencies(petiolab_gui_simulation_test petiolab)
endif()
