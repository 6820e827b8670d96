#include "cli/checked_armature.hpp"

#include <unistd.h>

#include <cstdio>
#include <vector>

#include "armlint/check.hpp"
#include "armlint/report.hpp"
#include "armlint/utf8.hpp"
#include "cli/commands.hpp"
#include "cli/terminal.hpp"

namespace armlint::cli {

std::optional<Armature> checked_armature(Source& source, const std::string& name,
                                         std::string_view doing, std::string_view refused_as,
                                         int& exit_status, bool* state_machine) {
    CheckOptions options;
    options.build_armature = true;
    FileCheck checked = check_source(source, options);
    if (const std::string problem = source.read_problem(); !problem.empty()) {
        print_error("cannot read " + name + ": " + problem);
        exit_status = kExitUsage;
        return std::nullopt;
    }
    if (checked.facts.kind == FileKind::state_machine && state_machine != nullptr) {
        *state_machine = true;
        exit_status = kExitClean;
        return std::nullopt;
    }
    if (checked.facts.kind == FileKind::state_machine) {
        print_error(name + ": it is an animation state machine; " + std::string(doing) +
                    " ASMs is not supported yet");
        exit_status = kExitUsage;
        return std::nullopt;
    }
    if (checked.sink.has_errors() || !checked.armature) {
        std::vector<FileReport> reports(1);
        reports[0].path = name;
        reports[0].diagnostics = take_in_file_order(checked.sink, reports[0].tally);
        locate(source, reports[0].diagnostics);
        ReportOptions report;
        report.color = use_color("auto", STDERR_FILENO);
        std::fputs(render_text(reports, report).c_str(), stderr);
        print_error(name + " has errors; " + std::string(refused_as));
        exit_status = kExitErrors;
        return std::nullopt;
    }
    exit_status = kExitClean;
    return std::move(checked.armature);
}

}  // namespace armlint::cli
