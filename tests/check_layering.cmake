# Fails when a folder includes what DESIGN.md section 2 forbids it:
# core: no Qt, no OpenCV, no other PetioLab folder; imaging/fitting/sim: no Qt;
# fitting: never sim/ or imaging/; sim: never fitting/ or imaging/.
set(_failed FALSE)

# Every line of a .h or .cpp under FOLDER that matches PATTERN is reported
# with WHY; an optional fourth argument is a regex of the files exempted.
function(forbid folder pattern why)
  file(GLOB_RECURSE _files "${ROOT}/${folder}/*.h" "${ROOT}/${folder}/*.cpp")
  foreach(_file IN LISTS _files)
    if(ARGC GREATER 3 AND _file MATCHES "${ARGV3}")
      continue()
    endif()
    file(STRINGS "${_file}" _hits REGEX "${pattern}")
    if(_hits)
      message(SEVERE_ERROR "${_file}: ${why}: ${_hits}")
      set(_failed TRUE PARENT_SCOPE)
    endif()
  endforeach()
endfunction()

set(_rules
  "core|#include *[<\"](Q[A-Za-z]+|opencv2/|imaging/|fitting/|sim/|app/)"
  "imaging|#include *[<\"](Q[A-Za-z]+|fitting/|sim/|app/)"
  "fitting|#include *[<\"](Q[A-Za-z]+|opencv2/|imaging/|sim/|app/)"
  "sim|#include *[<\"](Q[A-Za-z]+|opencv2/|imaging/|fitting/|app/)")
foreach(_rule IN LISTS _rules)
  string(REPLACE "|" ";" _parts "${_rule}")
  list(GET _parts 0 _folder)
  string(REGEX REPLACE "^[a-z]+\\|" "" _pattern "${_rule}")
  forbid(${_folder} "${_pattern}" "forbidden include for ${_folder}/")
endforeach()

# Issue 15: one place assembles a run from what a user asked for. Outside
# sim/ itself, only app/workflow/ calls the solver's runDemTest (the CLI and
# the GUI go through app/workflow's runLabSimulation, calibration and diagnosis
# through the Simulator interface); tests and benchmarks drive it directly.
foreach(_folder IN ITEMS core imaging fitting app/cli app/gui app/report)
  forbid(${_folder} "runDemTest *\\(" "assembles a run itself (runDemTest); use app/workflow's runLabSimulation")
endforeach()

# Issue 15: the test kinds are a registry, not an enum to switch on. What a
# kind is (axes, units, grips, speeds) is core/TestKindTraits; what the solver
# does for it is its protocol in sim/protocols. No switch on the kind
# elsewhere, except app/workflow/sample: the continuum truth and the sample
# study generator are the independent construction (beam and shaft theory)
# the solver is checked against, so they keep their own mechanics per kind.
forbid(core "case +TestKind::" "switches on the test kind; read core/TestKindTraits" "/core/(TestKindTraits|TestRecord)\\.cpp$")
forbid(sim "case +TestKind::" "switches on the test kind; a protocol in sim/protocols does it" "/sim/protocols/")
forbid(fitting "case +TestKind::" "switches on the test kind; read core/TestKindTraits")
forbid(imaging "case +TestKind::" "switches on the test kind")
forbid(app "case +TestKind::" "switches on the test kind; read core/TestKindTraits" "/app/workflow/sample/")

if(_failed)
  message(FATAL_ERROR "layering rules broken")
endif()
message(STATUS "layering rules hold")
