// The bytes between tokens (comments, trailing commas), string encoding, RapidJSON's errors,
// and the checks that need the whole document.
#include <fmt/format.h>
#include <rapidjson/error/en.h>

#include <algorithm>

#include "armlint/suggest.hpp"
#include "armlint/utf8.hpp"
#include "check/token_start.hpp"
#include "check/walker.hpp"

namespace armlint::detail {

namespace {
bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

}  // namespace

// Every '/' the stream loaded before this token is either inside a string token or part of a
// comment in the gap before a token. One diagnostic per gap, however many comments it holds.
void Walker::scan_comments(std::size_t token_end, bool is_string) {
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
        report(RuleId::comment, Span::exact_range(slash, slash + 2), container_pointer(),
               next == '*' ? "block comment `/* */`" : "line comment `//`");
    }
}

// The opening quote of the string token ending at `string_end`. A string too long to look back
// over counts as starting at the previous token: slashes in it are then never comments.
std::size_t Walker::find_string_begin(std::size_t string_end) const {
    auto byte_at = [this](std::size_t at, char& c) { return stream_.byte_at(at, c); };
    return string_token_start(string_end - 1, 0, byte_at).value_or(last_token_end_);
}

void Walker::check_trailing_comma(std::size_t close_offset) {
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
    } else {
        std::size_t i = close_offset;
        while (i > last_token_end_ && stream_.byte_at(i - 1, c)) {
            --i;
            if (c == ',') comma = i;
            if (!is_space(c)) break;
        }
    }
    if (comma == SIZE_MAX) return;
    stream_.byte_at(close_offset, c);
    const bool in_array = c == ']';
    Diagnostic* d =
        report(RuleId::trailing_comma, Span::exact_range(comma, comma + 1), container_pointer(),
               fmt::format("trailing comma before `{}`", in_array ? ']' : '}'));
    if (d != nullptr) {
        d->note = in_array ? "Lenient Gson reads an extra null element here; Forge cannot bind it "
                             "and the model fails to load."
                           : "Gson rejects it (\"Expected name\"): the animation is skipped.";
    }
}

void Walker::check_utf8(std::string_view text, std::size_t end) {
    if (is_valid_utf8(text)) [[likely]] {
        return;
    }
    report(RuleId::invalid_utf8, Span::string_token(end), value_pointer(),
           "the string contains bytes that are not UTF-8");
}

void Walker::report_parse_error(int error_code, std::size_t offset) {
    const auto code = static_cast<rapidjson::ParseErrorCode>(error_code);
    const Span span = Span::exact_range(offset, offset + 1);
    char c = 0;
    const bool have_char = stream_.byte_at(offset, c);
    if (code == rapidjson::kParseErrorDocumentEmpty) {
        report(RuleId::empty_document, span, "", "the file holds no JSON value");
        return;
    }
    if (code == rapidjson::kParseErrorNumberTooBig && report_huge_number(span)) return;
    std::string message = rapidjson::GetParseError_En(code);
    if (!message.empty() && message.back() == '.') message.pop_back();
    if (!message.empty()) message[0] = static_cast<char>(std::tolower(message[0]));
    if (code == rapidjson::kParseErrorDocumentRootNotSingular) {
        message = "unexpected content after the top-level value";
    }
    Diagnostic* d = report(RuleId::not_json, span, container_pointer(), message);
    if (d == nullptr) return;
    char second = 0;
    stream_.byte_at(1, second);
    if (offset == 0 && have_char && (c == '\xFF' || c == '\xFE' || second == '\0')) {
        d->help = "the file looks like UTF-16; save it as UTF-8";
    } else if (code == rapidjson::kParseErrorNumberTooBig) {
        d->help = "write a number within float range";
        d->note = "Gson reads such a number as Infinity, which makes the transform NaN.";
    } else if (have_char && c == '#') {
        d->help = "`#` comments are not JSON (Gson's lenient mode skips them); delete it";
    } else if (have_char && c == '\'') {
        d->help = "JSON strings use double quotes";
    } else if (have_char && (std::isalpha(static_cast<unsigned char>(c)) || c == '_')) {
        d->help = "names and strings must be in double quotes";
    } else if (have_char && (c == '=' || c == ';')) {
        d->help = "JSON separates names and values with `:` and members with `,`";
    }
}

// A number too big for a double is valid JSON that RapidJSON cannot hold; Gson reads it as
// Infinity. Where that is a sample or a weight, say so with the rule for it.
bool Walker::report_huge_number(Span span) {
    if (frames_.empty() || frames_.back().mode != FrameMode::list) return false;
    const Node element = node_spec(frames_.back().node).element;
    if (element != Node::sample && element != Node::weight) return false;
    ++frames_.back().count;
    Diagnostic* d =
        report(element == Node::sample ? RuleId::sample_out_of_range : RuleId::non_finite_weight,
               span, value_pointer(),
               fmt::format("the {} is too big even for a double", node_spec(element).label));
    if (d != nullptr) {
        d->note += " armlint cannot read past such a number: the rest of the file is not checked.";
    }
    return true;
}

void Walker::finish(bool parse_ok, int error_code, std::size_t error_offset) {
    if (stream_.starts_with_bom()) {
        report(RuleId::byte_order_mark, Span::exact_range(0, 3), "",
               "the file starts with a UTF-8 byte order mark");
    }
    if (!parse_ok) {
        report_parse_error(error_code, error_offset);
        return;
    }
    if (!stream_.at_end()) {
        report(RuleId::not_json, Span::exact_range(stream_.Tell(), stream_.Tell() + 1), "",
               "unexpected NUL byte after the top-level value");
        return;
    }
    syntax_ok_ = true;
    if (stream_.has_pending_slashes()) {
        const std::size_t slash = stream_.next_slash();
        while (stream_.has_pending_slashes())
            stream_.pop_slash();
        report(RuleId::comment_after_value, Span::exact_range(slash, slash + 2), "",
               "comment after the top-level value");
        syntax_ok_ = false;
    }
    end_document();
}

void Walker::end_document() {
    if (!root_is_object_) return;
    const std::uint32_t present = root_.object.present;
    if (asm_keys_ > 0 && !(present & 0b01)) {
        // An animation state machine kept under armatures/: its findings as an armature are
        // meaningless, so only the syntax ones stay.
        discard_range({}, sink_.mark());
        report(RuleId::asm_file, Span::exact_range(root_begin_, root_begin_ + 1), "",
               "this is an animation state machine, not an armature; it is not checked");
        return;
    }
    if (present & 0b01) {  // `joints` given: every joint_clips name must be declared
        std::vector<std::string_view> declared;
        for (const auto& [name, key_end] : root_.declared_joints)
            declared.push_back(name);
        std::sort(declared.begin(), declared.end());
        for (const auto& ref : root_.references) {
            if (root_.declared_joints.contains(ref.joint)) continue;
            std::string pointer = ref.pointer;
            if (pointer.empty()) {
                pointer = "/clips";
                append_pointer_token(pointer, ref.clip);
                pointer += "/joint_clips";
                append_pointer_token(pointer, ref.joint);
            }
            Diagnostic* d = report(
                RuleId::undeclared_joint, Span::string_token(ref.key_end), std::move(pointer),
                fmt::format("joint `{}` is not declared in `joints`", ref.joint));
            if (d == nullptr) continue;
            if (auto best = closest_name(ref.joint, declared)) {
                d->help = fmt::format("did you mean `{}`?", *best);
            }
        }
    }
    if (present & 0b10) {  // `clips` given: every joint should be animated somewhere
        for (const auto& [name, key_end] : root_.declared_joints) {
            if (root_.animated_joints.contains(name)) continue;
            std::string pointer = "/joints";
            append_pointer_token(pointer, name);
            report(RuleId::unused_joint, Span::string_token(key_end), std::move(pointer),
                   fmt::format("no clip animates joint `{}`", name));
        }
    }
}

}  // namespace armlint::detail
