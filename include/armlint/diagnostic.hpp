// A diagnostic is data: a rule, a byte span and words for a person. Turning byte offsets into
// line:column and drawing the source line happen later (locate.hpp, report.hpp), as in clang.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "armlint/rules.hpp"

namespace armlint {

// How to find a token's first byte when only its end is known. The checker never scans backwards
// on the hot path: a string or scalar token records where it ends, and locate.cpp reads the
// source line to find where it starts, only for tokens that a diagnostic points at.
enum class SpanStart : std::uint8_t {
    exact,          // begin is the first byte
    string_ending,  // end is one past a closing quote; begin is the matching opening quote
    scalar_ending,  // end is one past a number or literal; begin is the first byte of it
};

// Which file a span is in, handed out by the SourceManager (source_manager.hpp). 0 is the file
// the diagnostic belongs to, so one file's checks never need to know their own id.
using FileId = std::uint32_t;
inline constexpr FileId kThisFile = 0;
// A file that does not exist (a missing model): a related location that is a path alone.
inline constexpr FileId kNoFile = ~FileId{0};

struct Span {
    std::size_t begin = 0;  // byte offset of the first byte (when start == exact)
    std::size_t end = 0;    // byte offset one past the last byte
    SpanStart start = SpanStart::exact;
    FileId file = kThisFile;

    static Span exact_range(std::size_t b, std::size_t e) { return {b, e, SpanStart::exact}; }
    static Span string_token(std::size_t e) { return {e, e, SpanStart::string_ending}; }
    static Span scalar_token(std::size_t e) { return {e, e, SpanStart::scalar_ending}; }
};

// 1-based; columns count characters (a tab is one); end_column is one past the last character.
struct Position {
    std::uint32_t line = 0;
    std::uint32_t column = 0;
};

struct Location {
    Position start;
    Position end;
    std::string line_text;          // the source line holding `start` (possibly shortened)
    std::uint32_t text_column = 1;  // column in line_text that corresponds to line_text[0]
};

// A second place that belongs to the same problem ("first defined here"), maybe in another
// file (span.file), which `path` then names (filled when it is placed).
struct Related {
    Span span;
    std::string message;
    Location location;
    std::string path;

    static Related at(Span span, std::string message) { return {span, std::move(message), {}, {}}; }
    // The path of a file that does not exist, with no line (kNoFile).
    static Related missing_file(std::string path, std::string message) {
        Span nowhere;
        nowhere.file = kNoFile;
        return {nowhere, std::move(message), {}, std::move(path)};
    }
};

// A fix is byte-range edits of the file the diagnostic belongs to (clang's fix-its), made where
// the diagnostic is made. Safe: the fixed file does in Forge what the original does, or the
// original fails and the fix has one evident meaning. Unsafe: a guess (--unsafe-fixes).
enum class Applicability : std::uint8_t { safe, unsafe };
std::string_view applicability_name(Applicability a);

struct Edit {
    Span span;  // the bytes replaced (an insertion when begin == end)
    // When set, the edit ends where this token begins instead (a member up to the next key);
    // locate() resolves it into span.end.
    std::optional<Span> until;
    std::string content;  // what replaces them
    Position start;       // filled by locate()
    Position end;

    static Edit replace(Span span, std::string content) {
        return {span, std::nullopt, std::move(content), {}, {}};
    }
    static Edit insert(std::size_t at, std::string content) {
        return {Span::exact_range(at, at), std::nullopt, std::move(content), {}, {}};
    }
};

struct Fix {
    Applicability applicability = Applicability::safe;
    std::vector<Edit> edits;  // non-overlapping; applied all together or not at all
};

struct Diagnostic {
    RuleId rule = RuleId::not_json;
    Severity severity = Severity::error;
    Span span;
    std::string pointer;  // RFC 6901 JSON pointer of the value or key at fault
    std::string message;
    std::string help;  // how to fix it ("did you mean `offset_x`?"); may be empty
    std::string note;  // what Forge does with it; defaults to the rule's Forge text
    std::vector<Related> related;
    // What several diagnostics of one rule have in common (`mod:block/x, which has no model`):
    // the text summary counts them under it. Empty: the diagnostic stands alone.
    std::string cause;
    Location location;  // filled by locate()
    // Set when a later duplicate key discards the value this diagnostic is about (Forge
    // never binds it), so the diagnostic is not reported.
    bool discarded = false;
    // armlint cannot read the file past this diagnostic: the rest of the file is not checked.
    // Every output format says so (the note ends with kStopsReadingNote).
    bool stops_reading = false;
    std::optional<Fix> fix;
};

inline constexpr std::string_view kStopsReadingNote =
    "armlint cannot read past this point: the rest of the file is not checked.";

// Warnings and infos kept per file; the rest are counted.
inline constexpr std::size_t kDefaultDiagnosticCap = 1000;

// Everything the policy kept for one file, whether the cap kept it or not.
struct Tally {
    struct RuleCount {
        RuleId rule;
        Severity severity;
        std::size_t count;
    };
    std::vector<RuleCount> by_rule;  // rules with a non-zero count, in rule-table order
    std::size_t errors = 0;
    std::size_t warnings = 0;
    std::size_t infos = 0;
    std::size_t not_shown = 0;  // counted but not kept (over the cap)
    std::size_t cap = kDefaultDiagnosticCap;
    // --severity: diagnostics below it are counted (above) but never kept, so they take no
    // place under the cap.
    Severity lowest_shown = Severity::info;

    std::size_t total() const { return errors + warnings + infos; }
    std::size_t of(Severity s) const;
    std::size_t hidden() const;  // counted but below lowest_shown
};

struct FileReport {
    std::string path;                     // as the user named it (or --stdin-filename)
    std::vector<Diagnostic> diagnostics;  // the kept ones, located
    Tally tally;                          // every diagnostic the policy kept, shown or not
    bool unreadable = false;              // the path could not be read (exit status 2)
    bool unreadable_folder = false;       // ... and it is a folder met in a walk
    std::string read_error;
    // False when armlint could not read the file to its end (a syntax error it cannot read past):
    // what follows that point is not checked.
    bool read_to_end = true;
    // Where the checked bytes came from, for --fix: a file on disk (its path), standard input,
    // or an archive member (never rewritten).
    enum class Origin : std::uint8_t { file, standard_input, archive_member };
    Origin origin = Origin::file;
    std::string file_path;  // the file on disk, when origin is file
    // With RunOptions::fix, for a file with fixes: its bytes and what the fixes make of them,
    // and the rule of each fix applied. When the run wrote it (RunOptions::write_fixed) or it
    // is standard input, the diagnostics above are those of the fixed text; `fix_error` says
    // why a file could not be written (its diagnostics are then the original's).
    std::optional<std::string> original_text;
    std::optional<std::string> fixed_text;
    std::vector<RuleId> fixed;
    bool fix_applied = false;
    std::string fix_error;
};

struct Summary {
    std::size_t files = 0;
    std::size_t files_with_diagnostics = 0;  // any kept diagnostic, shown or hidden (JSON)
    std::size_t files_with_shown = 0;        // a diagnostic at a shown severity (text)
    std::size_t skipped = 0;                 // named files that are no animation file
    std::size_t errors = 0;
    std::size_t warnings = 0;
    std::size_t infos = 0;
    std::size_t unreadable = 0;
    // The counts above are real; those of severities below this one were not shown.
    Severity lowest_shown = Severity::info;
    std::size_t hidden() const;
};

Summary summarize(const std::vector<FileReport>& reports, std::size_t skipped = 0);

}  // namespace armlint
