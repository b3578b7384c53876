#include "app/cli/CliMain.h"

#include <new>
#include <ostream>

#include "app/cli/CommandTable.h"
#include "app/cli/UsageError.h"
#include "core/Error.h"
#include "core/Excerpt.h"

namespace petiolab::app {

int runCli(int argc, const char* const* argv, CliContext& context) {
    CLI::App app{"PetioLab: petiole biomechanics, from SEM images and test curves to a calibrated DEM model"};
    app.set_version_flag("--version", std::string("petiolab ") + PETIOLAB_VERSION);
    app.require_subcommand(1);
    addAllCommands(app, context);
    auto fail = [&](const std::string& what, int code) {
        context.err << "petiolab: error: " << what << "\n";
        return code;
    };
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e, context.out, context.err);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e, context.out, context.err);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e, context.out, context.err);
    } catch (const CLI::ParseError& e) {
        // CLI11's own codes (105, 106, 109, ...) meant nothing to a script;
        // every command-line problem is a usage error.
        const std::string first = argc > 1 ? argv[1] : "";
        bool known = false;
        if (!first.empty() && first[0] != '-') {
            for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
                known = known || sub->check_name(first);
            if (!known) return fail("unknown command " + quotedExcerpt(first) + " (see petiolab --help)", kExitUsage);
        }
        return fail(excerpt(e.what(), 300) + " (see petiolab " + (known ? first + " " : "") + "--help)", kExitUsage);
    } catch (const CancelledError&) {
        context.err << "petiolab: cancelled; files written before the cancel are intact\n";
        return kExitCancelled;
    } catch (const UsageError& e) {
        return fail(e.what(), kExitUsage);
    } catch (const Error& e) {
        return fail(e.what(), kExitFailed);
    } catch (const std::bad_alloc&) {
        return fail("out of memory (an input larger than this machine can hold; no file was changed)", kExitFailed);
    } catch (const std::exception& e) {
        return fail(excerpt(e.what(), 300), kExitFailed);
    }
    return kExitOk;
}

}  // namespace petiolab::app
