#include "config/toml_guard.hpp"

#include <fmt/format.h>

namespace armlint {

namespace {

enum class Context { code, comment, basic, literal, multiline_basic, multiline_literal };

bool is_ascii(char c) {
    return static_cast<unsigned char>(c) < 0x80;
}

bool is_blank(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}

// The code point of the UTF-8 sequence at the start of `bytes` (0 when it is not one).
char32_t code_point(std::string_view bytes) {
    const auto lead = static_cast<unsigned char>(bytes[0]);
    const int length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 0;
    if (length == 0 || bytes.size() < static_cast<std::size_t>(length)) return 0;
    char32_t c = lead & (0x7F >> length);
    for (int i = 1; i < length; ++i)
        c = (c << 6) | (static_cast<unsigned char>(bytes[i]) & 0x3F);
    return c;
}

// The characters toml++ 3.3.0's is_non_ascii_horizontal_whitespace() reaches
// __builtin_unreachable for (its table's blocks of 0x3FA characters that hold whitespace, less
// that whitespace). In an invalid document toml++ may ask about any character, in a string or a
// comment too, so these are refused wherever they are.
bool toml_cannot_classify(char32_t c) {
    return (c > 0xA0 && c < 0x49A) || (c >= 0x2D6E && c < 0x3168 && c != 0x3000) ||
           (c >= 0xFB06 && c < 0xFEFF);
}

// Walks the text once, knowing which bytes are in strings and comments.
class Scanner {
  public:
    explicit Scanner(std::string_view text) : text_(text) {}

    std::optional<TomlHazard> run() {
        while (at_ < text_.size()) {
            if (auto hazard = step()) return hazard;
        }
        return std::nullopt;
    }

  private:
    std::optional<TomlHazard> step() {
        const char c = text_[at_];
        if (const char32_t cp = code_point(text_.substr(at_)); toml_cannot_classify(cp)) {
            return hazard(fmt::format(
                "armlint's TOML reader cannot take the character U+{:04X} (toml++ 3.3 misreads "
                "it): write it as \\u{:04X} inside a string, or leave it out",
                static_cast<std::uint32_t>(cp), static_cast<std::uint32_t>(cp)));
        }
        switch (context_) {
            case Context::code:
                if (!is_ascii(c)) {
                    return hazard(
                        "a non-ASCII character outside a string or a comment (TOML "
                        "allows them only there: quote the key or the value)");
                }
                if (c == '#') context_ = Context::comment;
                if (c == '"') open('"', Context::basic, Context::multiline_basic);
                if (c == '\'') open('\'', Context::literal, Context::multiline_literal);
                break;
            case Context::comment:
                if (c == '\n') context_ = Context::code;
                break;
            case Context::basic:
            case Context::literal:
                if (c == '\n' || c == (context_ == Context::basic ? '"' : '\'')) {
                    context_ = Context::code;
                } else if (c == '\\' && context_ == Context::basic) {
                    skip_escaped();
                }
                break;
            case Context::multiline_basic:
                if (c == '\\') return after_backslash();
                close_multiline('"');
                break;
            case Context::multiline_literal:
                close_multiline('\'');
                break;
        }
        advance();
        return std::nullopt;
    }

    bool starts_with(std::string_view s) const { return text_.substr(at_).starts_with(s); }

    // At a quote in code: a one-line or a multi-line string starts.
    void open(char quote, Context one_line, Context multi_line) {
        if (starts_with(std::string(3, quote))) {
            context_ = multi_line;
            advance(), advance();
        } else {
            context_ = one_line;
        }
    }

    // Three quotes end a multi-line string, with up to two more quotes that belong to it.
    void close_multiline(char quote) {
        if (!starts_with(std::string(3, quote))) return;
        advance(), advance();
        for (int extra = 0; extra < 2 && at_ + 1 < text_.size() && text_[at_ + 1] == quote;
             ++extra) {
            advance();
        }
        context_ = Context::code;
    }

    // At a backslash in a multi-line basic string: an escape, or a line-ending backslash, after
    // which toml++ skips whitespace and line breaks by asking of each character.
    std::optional<TomlHazard> after_backslash() {
        std::size_t next = at_ + 1;
        while (next < text_.size() && is_blank(text_[next]))
            ++next;
        if (next >= text_.size() || text_[next] != '\n') {
            skip_escaped();  // an ordinary escape
            advance();
            return std::nullopt;
        }
        while (next < text_.size() && (is_blank(text_[next]) || text_[next] == '\n'))
            ++next;
        while (at_ < next)
            advance();
        if (at_ < text_.size() && !is_ascii(text_[at_])) {
            return hazard(
                "a non-ASCII character first after a line-ending backslash (armlint's "
                "TOML reader cannot take it there: put a space or the text before it)");
        }
        return std::nullopt;
    }

    // After a backslash: the escaped character cannot end the string. Escapes are ASCII; a
    // non-ASCII character there is left to the next step, which checks it.
    void skip_escaped() {
        if (at_ + 1 < text_.size() && is_ascii(text_[at_ + 1])) advance();
    }

    void advance() {
        if (at_ >= text_.size()) return;
        const char c = text_[at_++];
        if (c == '\n') {
            ++line_, column_ = 1;
        } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
            ++column_;
        }
    }

    TomlHazard hazard(std::string message) const { return {line_, column_, std::move(message)}; }

    std::string_view text_;
    std::size_t at_ = 0;
    std::uint32_t line_ = 1;
    std::uint32_t column_ = 1;
    Context context_ = Context::code;
};

}  // namespace

std::optional<TomlHazard> find_toml_hazard(std::string_view text) {
    return Scanner(text).run();
}

}  // namespace armlint
