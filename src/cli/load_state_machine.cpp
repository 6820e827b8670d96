#include "cli/load_state_machine.hpp"

#include <unistd.h>

#include <cstdio>
#include <vector>

#include "armlint/check.hpp"
#include "armlint/report.hpp"
#include "cli/commands.hpp"
#include "cli/terminal.hpp"

namespace armlint::cli {

std::optional<StateMachine> load_state_machine(Source& source, const std::string& name,
                                               int& exit_status) {
    CheckOptions options;
    options.build_state_machine = true;
    FileCheck checked = check_file(source, FileKind::state_machine, options);
    Tally tally;
    std::vector<Diagnostic> diagnostics = take_in_file_order(checked.sink, tally);
    exit_status = kExitErrors;
    if (tally.errors > 0) {
        locate(source, diagnostics);
        std::vector<FileReport> reports(1);
        reports[0].path = name;
        reports[0].diagnostics = std::move(diagnostics);
        reports[0].tally = std::move(tally);
        ReportOptions report;
        report.color = use_color("auto", STDERR_FILENO);
        std::fputs(render_text(reports, report).c_str(), stderr);
        print_error(name + " has errors; it is not sampled");
        return std::nullopt;
    }
    if (!checked.state_machine) {
        print_error(name +
                    ": this state machine could not be built (it has load errors, or this "
                    "armlint does not read ASM files yet); it is not sampled");
        return std::nullopt;
    }
    exit_status = kExitClean;
    return std::move(checked.state_machine);
}

}  // namespace armlint::cli
