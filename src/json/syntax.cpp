// The bytes between tokens (comments, trailing commas), string encoding, and what went wrong
// when RapidJSON stops: the same for every file kind.
#include <fmt/format.h>
#include <rapidjson/error/error.h>

#include <algorithm>
#include <cctype>

#include "armlint/utf8.hpp"
#include "fix/make_fix.hpp"
#include "json/token_start.hpp"
#include "json/walker_core.hpp"

namespace armlint::json {

namespace {
bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::string_view closing_of(const Frame& frame) {
    return frame.mode == FrameMode::object || frame.mode == FrameMode::map ? "}" : "]";
}
}  // namespace

// Every '/' the stream loaded before this token is either inside a string token or part of a
// comment in the gap before a token. One diagnostic per gap, however many comments it holds.
void WalkerCore::scan_comments(std::size_t token_end, bool is_string) {
    std::size_t string_begin = SIZE_MAX;
    while (stream_.has_pending_slashes() && stream_.next_slash() < token_end) {
        const std::size_t slash = stream_.next_slash();
        stream_.pop_slash();
        if (is_string) {
            if (string_begin == SIZE_MAX) string_begin = find_string_begin(token_end);
            if (slash >= string_begin) continue;
        }
        if (slash < last_token_end_ || comment_gap_ == last_token_end_) continue;
        comment_gap_ = last_token_end_;
        char next = 0;
        stream_.byte_at(slash + 1, next);
        const bool hash = is_hash_comment(slash);
        DiagnosticBuilder d =
            diag(RuleId::comment, Span::exact_range(slash, slash + (hash ? 1 : 2)));
        if (!d) continue;
        d.at(container_pointer())
            .says("{}", hash          ? "line comment `#`"
                        : next == '*' ? "block comment `/* */`"
                                      : "line comment `//`");
        if (const std::optional<Span> gap = comment_run(slash)) {
            d->fix = fix::one_edit(Applicability::safe, Edit::replace(*gap, ""));
        }
    }
}

// The comments from the one at `slash` to the next token, with the blanks around them: the
// whole lines when they have nothing else on them, else from after the previous token. None
// when a comment runs past the bytes at hand.
std::optional<Span> WalkerCore::comment_run(std::size_t slash) const {
    char c = 0, next = 0;
    auto at = [this](std::size_t i, char& ch) { return stream_.byte_at(i, ch); };
    std::size_t i = slash, comments_end = slash;
    while (at(i, c)) {
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            ++i;
            continue;
        }
        if (c != '/' || !at(i + 1, next) || (next != '/' && next != '*')) break;
        if (next == '/') {
            i += 2;
            while (at(i, c) && c != '\n' && c != '\r')
                ++i;
        } else {
            i += 2;
            bool closed = false;
            while (!closed && at(i, c)) {
                closed = c == '*' && at(i + 1, next) && next == '/';
                i += closed ? 2 : 1;
            }
            if (!closed) return std::nullopt;
        }
        comments_end = i;
    }
    if (comments_end == slash) return std::nullopt;
    std::size_t begin = slash;
    while (begin > last_token_end_ && at(begin - 1, c) && (c == ' ' || c == '\t'))
        --begin;
    std::size_t end = comments_end;
    while (at(end, c) && (c == ' ' || c == '\t'))
        ++end;
    const bool line_starts = begin == 0 || (at(begin - 1, c) && c == '\n');
    if (line_starts && at(end, c) && (c == '\n' || c == '\r')) {
        end += c == '\r' && at(end + 1, next) && next == '\n' ? 2 : 1;
        return Span::exact_range(begin, end);
    }
    return Span::exact_range(begin, comments_end);
}

// The opening quote of the string token ending at `string_end`: it is after the previous token,
// so the scan back stops there.
std::size_t WalkerCore::find_string_begin(std::size_t string_end) const {
    auto byte_at = [this](std::size_t at, char& c) { return stream_.byte_at(at, c); };
    return string_token_start(string_end - 1, last_token_end_, byte_at).value_or(last_token_end_);
}

void WalkerCore::check_trailing_comma(std::size_t close_offset) {
    std::size_t comma = SIZE_MAX;
    char c;
    if (comment_gap_ == last_token_end_) {
        // The gap holds comments: walk it forwards, skipping them.
        for (std::size_t i = last_token_end_; i < close_offset && stream_.byte_at(i, c); ++i) {
            char next = 0;
            stream_.byte_at(i + 1, next);
            if (c == '/' && next == '/') {
                while (i < close_offset && stream_.byte_at(i, c) && c != '\n')
                    ++i;
            } else if (c == '/' && next == '*') {
                i += 2;
                while (i + 1 < close_offset && stream_.byte_at(i, c) &&
                       !(c == '*' && stream_.byte_at(i + 1, next) && next == '/')) {
                    ++i;
                }
                ++i;
            } else if (c == ',') {
                comma = i;
            }
        }
    } else if (const char* gap = stream_.bytes_in_active(last_token_end_, close_offset)) {
        // The usual case, the whole gap in the chunk at hand: scan it in place.
        for (std::size_t i = close_offset - last_token_end_; i-- > 0;) {
            if (gap[i] == ',') comma = last_token_end_ + i;
            if (!is_space(gap[i])) break;
        }
    } else {
        std::size_t i = close_offset;
        while (i > last_token_end_ && stream_.byte_at(i - 1, c)) {
            --i;
            if (c == ',') comma = i;
            if (!is_space(c)) break;
        }
    }
    if (comma == SIZE_MAX) return;
    // The fix takes the blanks around the comma on its line too (`[0.5, ]` becomes `[0.5]`),
    // unless the gap holds comments.
    std::size_t delete_begin = comma, delete_end = comma + 1;
    if (comment_gap_ != last_token_end_) {
        while (delete_begin > last_token_end_ && stream_.byte_at(delete_begin - 1, c) &&
               (c == ' ' || c == '\t')) {
            --delete_begin;
        }
        while (delete_end < close_offset && stream_.byte_at(delete_end, c) &&
               (c == ' ' || c == '\t')) {
            ++delete_end;
        }
        if (delete_end != close_offset) delete_end = comma + 1;
    }
    stream_.byte_at(close_offset, c);
    const bool in_array = c == ']';
    DiagnosticBuilder d = diag(RuleId::trailing_comma, Span::exact_range(comma, comma + 1));
    if (!d) return;
    d.at(container_pointer()).says("trailing comma before `{}`", in_array ? ']' : '}');
    d->fix = fix::one_edit(Applicability::safe,
                           Edit::replace(Span::exact_range(delete_begin, delete_end), ""));
    d->note =
        in_array
            ? fmt::format("Lenient Gson reads an extra null element here. {}", null_element_note())
            : fmt::format(R"(Gson rejects it ("Expected name"): {})", rejected_at_load());
}

// What Forge does with the null element a trailing comma adds to the innermost array.
std::string WalkerCore::null_element_note() const {
    if (!frames_.empty()) {
        const Frame& frame = frames_.back();
        if (frame.mode == FrameMode::skip) {
            return "Under a key Forge does not read, it is skipped with the rest of the value.";
        }
        const NodeSpec& list = spec(frame.node);
        if (frame.mode == FrameMode::list && !spec(list.element).null_note.empty()) {
            return std::string(spec(list.element).null_note);
        }
    }
    return std::string(grammar_.null_note);
}

void WalkerCore::check_non_ascii(std::string_view text, std::size_t end) {
    if (is_valid_utf8(text)) [[likely]] {
        return;
    }
    if (auto d = diag(RuleId::invalid_utf8, Span::string_token(end)))
        d.at(value_pointer()).says("the string contains bytes that are not UTF-8");
}

void WalkerCore::report_parse_error(int error_code, std::size_t offset) {
    using namespace rapidjson;
    const auto code = static_cast<ParseErrorCode>(error_code);
    char c = 0;
    const bool have_char = stream_.byte_at(offset, c) && offset < stream_.bytes_loaded();
    // At the end of the input there is no byte to point at: the span is the empty one there.
    Span span = Span::exact_range(offset, have_char ? offset + 1 : offset);
    if (code == kParseErrorDocumentEmpty) {
        if (auto d = diag(RuleId::empty_document, span)) d.says("the file holds no JSON value");
        return;
    }
    if (code == kParseErrorNumberTooBig && report_huge_number(span)) return;
    std::string message;
    std::string help;
    std::optional<Related> related;
    // RapidJSON stopped at the end of the input with brackets still open: the file is cut short.
    if (!have_char && !frames_.empty()) {
        const Frame& open = frames_.back();
        const std::string_view close = closing_of(open);
        message = fmt::format("the file ends inside the {}: its `{}` is never closed",
                              spec(open.node).label, close == "}" ? "{" : "[");
        help = fmt::format("the file is cut short: restore its end, or close it with `{}`", close);
        related = Related::at(Span::exact_range(open.begin, open.begin + 1), "opened here");
    } else if (code == kParseErrorStringEscapeInvalid && (c == '\n' || c == '\r')) {
        // A raw line break inside a string: in practice a string whose closing quote is missing.
        // The span is the string up to the line break, its start found by locate() in the source
        // (the chunks held here may no longer reach the quote, and the answer must not depend on
        // the chunk size).
        span = Span::string_token(offset + 1);
        message = "the string has no closing quote on its line";
        help = "close the string with `\"`; a line break inside a string is written `\\n`";
    } else if (code == kParseErrorStringEscapeInvalid && static_cast<unsigned char>(c) < 0x20) {
        message = fmt::format("the control character `{}` must be escaped inside a string",
                              shown(std::string_view(&c, 1)));
    } else if (code == kParseErrorObjectMissCommaOrCurlyBracket ||
               code == kParseErrorArrayMissCommaOrSquareBracket) {
        const bool object = code == kParseErrorObjectMissCommaOrCurlyBracket;
        span = Span::exact_range(last_token_end_, last_token_end_ + 1);
        message = fmt::format("missing `,` between two {}", object ? "members" : "elements");
        help = fmt::format("insert `,` here (or `{}` to end the {})", object ? "}" : "]",
                           object ? "object" : "array");
    } else if (code == kParseErrorStringMissQuotationMark) {
        message = "the string has no closing quote";
    } else {
        switch (code) {
            case kParseErrorDocumentRootNotSingular:
                message = "unexpected content after the top-level value";
                break;
            case kParseErrorObjectMissName:
                message = "expected a key in double quotes";
                break;
            case kParseErrorObjectMissColon:
                message = "missing `:` after the key";
                help = "insert `:` between the key and its value";
                break;
            case kParseErrorStringUnicodeEscapeInvalidHex:
                message = "a `\\u` escape needs four hexadecimal digits";
                break;
            case kParseErrorStringUnicodeSurrogateInvalid:
                message = "a `\\u` escape is half of a surrogate pair";
                break;
            case kParseErrorStringEscapeInvalid:
                message = "invalid escape in a string";
                help =
                    "JSON escapes are `\\\"`, `\\\\`, `\\/`, `\\b`, `\\f`, `\\n`, `\\r`, `\\t` "
                    "and `\\uXXXX`";
                break;
            case kParseErrorNumberMissFraction:
                message = "a number needs digits after its `.`";
                break;
            case kParseErrorNumberMissExponent:
                message = "a number needs digits after its exponent";
                break;
            case kParseErrorNumberTooBig:
                message = "a number too big even for a double";
                help = "write a number within float range";
                break;
            default:
                message = have_char ? fmt::format("unexpected `{}`", shown(std::string_view(&c, 1)))
                                    : "unexpected end of the file";
                break;
        }
    }
    DiagnosticBuilder d = diag(RuleId::not_json, span);
    if (!d) {
        if (have_char) read_to_end_ = false;
        return;
    }
    d.at(container_pointer()).says("{}", message);
    if (related) d->related.push_back(*related);
    char second = 0;
    stream_.byte_at(1, second);
    if (!help.empty()) {
        d->help = help;
    } else if (offset == 0 && have_char && (c == '\xFF' || c == '\xFE' || second == '\0')) {
        d->help = "the file looks like UTF-16; save it as UTF-8";
    } else if (have_char && c == '#') {
        d->help = "`#` comments are not JSON (Gson's lenient mode skips them); delete it";
    } else if (have_char && c == '\'') {
        d->help = "JSON strings use double quotes";
    } else if (have_char && (std::isalpha(static_cast<unsigned char>(c)) || c == '_')) {
        d->help = "names and strings must be in double quotes";
    } else if (have_char && (c == '=' || c == ';')) {
        d->help = "JSON separates names and values with `:` and members with `,`";
    }
    if (code == kParseErrorNumberTooBig) {
        d->note = "Gson reads such a number as Infinity, which makes the transform NaN.";
    }
    if (have_char) stop_reading(*d);
}

// RapidJSON stops at `d` with bytes left: nothing after it is checked, and every format says so.
void WalkerCore::stop_reading(Diagnostic& d) {
    read_to_end_ = false;
    d.stops_reading = true;
    if (!d.note.empty()) d.note += ' ';
    d.note += kStopsReadingNote;
}

// A number too big for a double is valid JSON that RapidJSON cannot hold; Gson reads it as
// Infinity. Where a number list expects it, the node says which rule that is.
bool WalkerCore::report_huge_number(Span span) {
    if (frames_.empty() || frames_.back().mode != FrameMode::list) return false;
    const NodeSpec& element = spec(spec(frames_.back().node).element);
    if (element.shape != Shape::number || element.too_big == RuleId::not_json) return false;
    ++frames_.back().count;
    if (DiagnosticBuilder d = diag(element.too_big, span)) {
        d.at(value_pointer()).says("the {} is too big even for a double", element.label);
        stop_reading(*d);
    } else {
        read_to_end_ = false;
    }
    return true;
}

// Everything after the top-level value from its end on (only blanks and comments are there),
// keeping the file's last line break.
Edit WalkerCore::trailing_comment_deletion(std::size_t slash) const {
    char c = 0;
    std::size_t begin = slash;
    while (begin > last_token_end_ && stream_.byte_at(begin - 1, c) &&
           (c == ' ' || c == '\t' || c == '\n' || c == '\r')) {
        --begin;
    }
    const std::size_t end = stream_.bytes_loaded();
    std::string ending;
    if (end > 0 && stream_.byte_at(end - 1, c) && c == '\n') {
        ending = end > 1 && stream_.byte_at(end - 2, c) && c == '\r' ? "\r\n" : "\n";
    }
    return Edit::replace(Span::exact_range(begin, end), ending);
}

bool WalkerCore::is_hash_comment(std::size_t slash) const {
    return lenient_ != nullptr && std::binary_search(lenient_->hash_comments.begin(),
                                                     lenient_->hash_comments.end(), slash);
}

const LenientToken* WalkerCore::lenient_token_at(std::size_t end) {
    const std::vector<LenientToken>& tokens = lenient_->tokens;
    while (next_lenient_token_ < tokens.size() && tokens[next_lenient_token_].end < end)
        ++next_lenient_token_;
    if (next_lenient_token_ < tokens.size() && tokens[next_lenient_token_].end == end) {
        return &tokens[next_lenient_token_++];
    }
    return nullptr;
}

namespace {
std::string lenient_message(const LenientForm& form, std::string_view original) {
    using What = LenientForm::What;
    switch (form.what) {
        case What::single_quotes:
            return form.name ? "a name in single quotes" : "a string in single quotes";
        case What::unquoted:
            return fmt::format("the {} `{}` is not in double quotes", form.name ? "name" : "string",
                               shown(original));
        case What::equals:
            return "`=` between a name and its value";
        case What::arrow:
            return "`=>` between a name and its value";
        case What::semicolon:
            return "`;` as a separator";
        case What::keyword_case:
            return fmt::format("`{}` is not written in lower case", shown(original));
        case What::bare_hash:
            break;
    }
    return "line comment `#`";
}
}  // namespace

// The forms of the lenient reading that begin before `upto`, reported where the walker is.
void WalkerCore::report_lenient_forms(std::size_t upto) {
    const std::vector<LenientForm>& forms = lenient_->forms;
    for (; next_form_ < forms.size() && forms[next_form_].begin < upto; ++next_form_) {
        const LenientForm& form = forms[next_form_];
        const Span span = Span::exact_range(form.begin, form.end);
        if (form.what == LenientForm::What::bare_hash) {
            if (DiagnosticBuilder d = diag(RuleId::comment, span)) {
                d.at(container_pointer()).says("line comment `#`");
                d->fix = fix::one_edit(
                    Applicability::safe,
                    Edit::replace(Span::exact_range(form.delete_begin, form.delete_end), ""));
            }
            continue;
        }
        DiagnosticBuilder d = diag(RuleId::lenient_syntax, span);
        if (!d) continue;
        d.at(container_pointer()).says("{}", lenient_message(form, form.original));
        if (form.strict.size() <= 60) d->help = fmt::format("write `{}`", printable(form.strict));
        d->fix =
            fix::one_edit(Applicability::safe,
                          Edit::replace(Span::exact_range(form.fix_begin, form.end), form.strict));
    }
}

bool WalkerCore::finish(bool parse_ok, int error_code, std::size_t error_offset) {
    if (stream_.starts_with_bom()) {
        if (DiagnosticBuilder d = diag(RuleId::byte_order_mark, Span::exact_range(0, 3))) {
            d.says("the file starts with a UTF-8 byte order mark");
            d->fix = fix::one_edit(Applicability::safe, Edit::replace(Span::exact_range(0, 3), ""));
        }
    }
    if (!parse_ok) {
        // The lenient forms before the place RapidJSON stopped at; none after it is read.
        if (lenient_ != nullptr) report_lenient_forms(error_offset);
        report_parse_error(error_code, error_offset);
        return false;
    }
    if (lenient_ != nullptr) report_lenient_forms(SIZE_MAX);
    if (!stream_.at_end()) {
        if (auto d = diag(RuleId::not_json, Span::exact_range(stream_.Tell(), stream_.Tell() + 1)))
            d.says("unexpected NUL byte after the top-level value");
        return false;
    }
    if (stream_.has_pending_slashes()) {
        const std::size_t slash = stream_.next_slash();
        while (stream_.has_pending_slashes())
            stream_.pop_slash();
        const Span span = Span::exact_range(slash, slash + 2);
        if (DiagnosticBuilder d = diag(RuleId::comment_after_value, span)) {
            d.says("comment after the top-level value");
            d->fix = fix::one_edit(Applicability::safe, trailing_comment_deletion(slash));
        }
        return false;
    }
    syntax_ok_ = true;
    return true;
}

}  // namespace armlint::json
