// The one file that includes CLI11 (parser.hpp says why).
#include "cli/parser.hpp"

#include <CLI/CLI.hpp>

namespace armlint::cli {

OptionRef& OptionRef::text(const std::string& syntax) {
    option_->option_text(syntax);
    return *this;
}

OptionRef& OptionRef::required() {
    option_->required();
    return *this;
}

OptionRef& OptionRef::one_value_each() {
    option_->allow_extra_args(false);
    return *this;
}

OptionRef& OptionRef::comma_separated() {
    option_->delimiter(',');
    return *this;
}

OptionRef& OptionRef::one_of(std::initializer_list<const char*> words) {
    option_->check(CLI::IsMember(words));
    return *this;
}

OptionRef& OptionRef::one_of(const std::vector<std::string>& words) {
    option_->check(CLI::IsMember(words));
    return *this;
}

OptionRef& OptionRef::in_range(int lowest, int highest) {
    option_->check(CLI::Range(lowest, highest));
    return *this;
}

OptionRef& OptionRef::in_range(unsigned lowest, unsigned highest) {
    option_->check(CLI::Range(lowest, highest));
    return *this;
}

OptionRef& OptionRef::in_range(std::size_t lowest, std::size_t highest) {
    option_->check(CLI::Range(lowest, highest));
    return *this;
}

OptionRef& OptionRef::existing_directory() {
    option_->check(CLI::ExistingDirectory);
    return *this;
}

OptionRef& OptionRef::check(ValueCheck check) {
    option_->check(CLI::Validator(std::move(check.check), std::move(check.name)));
    return *this;
}

OptionRef Command::option(const std::string& names, std::string& value, const std::string& about) {
    return OptionRef(app_->add_option(names, value, about));
}

OptionRef Command::option(const std::string& names, std::vector<std::string>& values,
                          const std::string& about) {
    return OptionRef(app_->add_option(names, values, about));
}

OptionRef Command::option(const std::string& names, int& value, const std::string& about) {
    return OptionRef(app_->add_option(names, value, about));
}

OptionRef Command::option(const std::string& names, unsigned& value, const std::string& about) {
    return OptionRef(app_->add_option(names, value, about));
}

OptionRef Command::option(const std::string& names, std::size_t& value, const std::string& about) {
    return OptionRef(app_->add_option(names, value, about));
}

OptionRef Command::option(const std::string& names, std::int64_t& value, const std::string& about) {
    return OptionRef(app_->add_option(names, value, about));
}

OptionRef Command::option(const std::string& names, std::optional<long long>& value,
                          const std::string& about) {
    return OptionRef(app_->add_option(names, value, about));
}

void Command::flag(const std::string& names, bool& value, const std::string& about) {
    app_->add_flag(names, value, about);
}

void Command::describe(const std::string& option_name, const std::string& about) {
    app_->get_option(option_name)->description(about);
}

CommandFacts Command::facts() const {
    CommandFacts facts{app_->get_name(), app_->get_description(), !app_->get_group().empty(), {}};
    for (const CLI::Option* opt : app_->get_options()) {
        facts.options.push_back({opt->get_name(), opt->get_snames(), opt->get_lnames(),
                                 opt->get_description(), opt->get_option_text(),
                                 opt->get_positional(), opt->get_expected_max(),
                                 opt->get_delimiter() == ','});
    }
    return facts;
}

std::vector<std::string> Command::given() const {
    std::vector<std::string> names;
    for (const CLI::Option* opt : app_->get_options()) {
        if (opt->count() == 0) continue;
        const std::vector<std::string>& long_names = opt->get_lnames();
        names.push_back(long_names.empty() ? opt->get_name() : "--" + long_names.front());
    }
    return names;
}

std::vector<std::string> Command::remaining() const {
    return app_->remaining();
}

const std::string& Command::name() const {
    return app_->get_name();
}

Parser::Parser(const std::string& description, const std::string& version)
    : app_(std::make_unique<CLI::App>(description, "armlint")) {
    app_->set_version_flag("--version", version);
    app_->require_subcommand(1);
}

Parser::~Parser() = default;

Command Parser::add_command(const std::string& name, const std::string& description) {
    return Command(app_->add_subcommand(name, description));
}

namespace {

std::vector<CLI::App*> every_command(CLI::App& app) {
    return app.get_subcommands([](CLI::App*) { return true; });
}

}  // namespace

std::vector<CommandFacts> Parser::commands() const {
    std::vector<CommandFacts> out;
    for (CLI::App* sub : every_command(*app_))
        out.push_back(Command(sub).facts());
    return out;
}

ParseOutcome Parser::parse(int argc, char** argv) {
    ParseOutcome outcome;
    try {
        app_->parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        outcome.exit_status = app_->exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        outcome.exit_status = app_->exit(e);
    } catch (const CLI::CallForVersion& e) {
        outcome.exit_status = app_->exit(e);
    } catch (const CLI::ParseError& e) {
        // CLI11's own exit codes must not leak out: the caller reports it as a usage error.
        outcome.failed = true;
        outcome.error = e.what();
        outcome.unexpected_words = dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr;
    }
    return outcome;
}

std::vector<Command> Parser::selected() const {
    std::vector<Command> out;
    for (CLI::App* sub : app_->get_subcommands())
        out.emplace_back(sub);
    return out;
}

std::string Parser::help() const {
    // app.help() would print the help of the command being run.
    return app_->get_formatter()->make_help(app_.get(), "armlint", CLI::AppFormatMode::Normal);
}

std::string Parser::command_help(const std::string& name) const {
    for (CLI::App* sub : every_command(*app_)) {
        if (sub->get_name() == name) return sub->help("armlint");
    }
    return {};
}

std::optional<Command> Parser::find(const std::string& name) const {
    for (CLI::App* sub : every_command(*app_)) {
        if (sub->get_name() == name) return Command(sub);
    }
    return std::nullopt;
}

}  // namespace armlint::cli
