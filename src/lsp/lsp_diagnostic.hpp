// An armlint diagnostic as an LSP Diagnostic: the same message as the CLI (and its help line),
// the rule's code with a link to its documentation, the related places (maybe in other files),
// and the `unnecessary` tag for names nothing reaches.
#pragma once

#include <string>
#include <string_view>

#include "armlint/diagnostic.hpp"
#include "lsp/file_texts.hpp"
#include "lsp/json.hpp"

namespace armlint::lsp {

// Where a rule's documentation is (codeDescription.href).
std::string rule_href(RuleId rule);

// `own`: the text the diagnostic's spans are in; `texts`: the other files', by path.
void write_diagnostic(JsonWriter& w, const Diagnostic& d, const std::string& uri,
                      const IndexedText& own, FileTexts& texts);

// An error at the file's start: the file could not be read.
void write_unreadable(JsonWriter& w, std::string_view message);

}  // namespace armlint::lsp
