#include "app/cli/CommandTable.h"
#include "app/cli/CalibrateCommand.h"

#include "app/cli/CurveCommand.h"
#include "app/cli/DiagnoseCommand.h"
#include "app/cli/DoeCommand.h"
#include "app/cli/GapBenchmarkCommand.h"
#include "app/cli/OptimiseCommand.h"
#include "app/cli/RsmCommand.h"
#include "app/cli/SampleImageCommand.h"
#include "app/cli/SampleStudyCommand.h"
#include "app/cli/SectionCommand.h"
#include "app/cli/SimulateCommand.h"
#include "app/cli/SteepestCommand.h"
#include "app/cli/ReportCommand.h"
#include "app/cli/StudyCommand.h"
#include "app/cli/TruthStudyCommand.h"

namespace petiolab::app {

// One line per command file; keep alphabetical.
// (declarations of each addXxxCommand live in the command's own header)

void addAllCommands(CLI::App& app, CliContext& context) {
    addCalibrateCommand(app, context);
    addCurveCommand(app, context);
    addDiagnoseCommand(app, context);
    addDoeCommand(app, context);
    addGapBenchmarkCommand(app, context);
    addOptimiseCommand(app, context);
    addRsmCommand(app, context);
    addSampleImageCommand(app, context);
    addSampleStudyCommand(app, context);
    addSectionCommand(app, context);
    addSimulateCommand(app, context);
    addSteepestCommand(app, context);
    addReportCommand(app, context);
    addStudyCommand(app, context);
    addTruthStudyCommand(app, context);
}

}  // namespace petiolab::app
