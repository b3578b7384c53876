# Fails when a folder includes what DESIGN.md section 2 forbids it:
# core: no Qt, no OpenCV, no other PetioLab folder; imaging/fitting/sim: no Qt;
# fitting: never sim/ or imaging/; sim: never fitting/ or imaging/.
set(_rules
  "core|#include *[<\"](Q[A-Za-z]+|opencv2/|imaging/|fitting/|sim/|app/)"
  "imaging|#include *[<\"](Q[A-Za-z]+|fitting/|sim/|app/)"
  "fitting|#include *[<\"](Q[A-Za-z]+|opencv2/|imaging/|sim/|app/)"
  "sim|#include *[<\"](Q[A-Za-z]+|opencv2/|imaging/|fitting/|app/)")
set(_failed FALSE)
foreach(_rule IN LISTS _rules)
  string(REPLACE "|" ";" _parts "${_rule}")
  list(GET _parts 0 _folder)
  string(REGEX REPLACE "^[a-z]+\\|" "" _pattern "${_rule}")
  file(GLOB_RECURSE _files "${ROOT}/${_folder}/*.h" "${ROOT}/${_folder}/*.cpp")
  foreach(_file IN LISTS _files)
    file(STRINGS "${_file}" _hits REGEX "${_pattern}")
    if(_hits)
      message(SEVERE_ERROR "${_file}: forbidden include for ${_folder}/: ${_hits}")
      set(_failed TRUE)
    endif()
  endforeach()
endforeach()
# Issue 15: one place assembles a run from what a user asked for. Outside
# sim/ itself, only app/workflow/ calls the solver's runDemTest (the CLI and
# the GUI go through app/workflow's runLabSimulation, calibration and diagnosis
# through the Simulator interface); tests and benchmarks drive it directly.
foreach(_folder IN ITEMS core imaging fitting app/cli app/gui app/report)
  file(GLOB_RECURSE _files "${ROOT}/${_folder}/*.h" "${ROOT}/${_folder}/*.cpp")
  foreach(_file IN LISTS _files)
    file(STRINGS "${_file}" _hits REGEX "runDemTest *\\(")
    if(_hits)
      message(SEVERE_ERROR "${_file}: assembles a run itself (runDemTest); use app/workflow's runLabSimulation: ${_hits}")
      set(_failed TRUE)
    endif()
  endforeach()
endforeach()
if(_failed)
  message(FATAL_ERROR "layering rules broken")
endif()
message(STATUS "layering rules hold")
