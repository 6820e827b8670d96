#include "json/lenient.hpp"

#include <rapidjson/memorystream.h>
#include <rapidjson/reader.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <optional>

#include "armlint/java_numbers.hpp"
#include "json/reader_flags.hpp"

namespace armlint::json {

namespace {

// The file, a window at a time: the lexer reads forwards and looks back a few bytes.
class Bytes {
  public:
    explicit Bytes(Source& source) : source_(source), window_(new char[kSize]) {}
    bool at(std::size_t offset, char& c) {
        if (offset < base_ || offset - base_ >= size_) {
            base_ = offset > kSize / 4 ? offset - kSize / 4 : 0;
            size_ = source_.read_at(base_, window_.get(), kSize);
            if (offset - base_ >= size_) return false;
        }
        c = window_[offset - base_];
        return true;
    }

  private:
    static constexpr std::size_t kSize = 64 * 1024;
    Source& source_;
    std::unique_ptr<char[]> window_;
    std::size_t base_ = 0;
    std::size_t size_ = 0;
};

bool is_blank(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// The bytes that end one of Gson's unquoted literals (JsonReader.isLiteral, read here anew).
bool ends_literal(char c) {
    switch (c) {
        case '/':
        case '\\':
        case ';':
        case '#':
        case '=':
        case '{':
        case '}':
        case '[':
        case ']':
        case ':':
        case ',':
        case ' ':
        case '\t':
        case '\f':
        case '\r':
        case '\n':
            return true;
        default:
            return false;
    }
}

struct StringCatcher : rapidjson::BaseReaderHandler<rapidjson::UTF8<>, StringCatcher> {
    std::optional<std::string> text;
    bool String(const char* s, rapidjson::SizeType n, bool) {
        text.emplace(s, n);
        return true;
    }
    bool Default() { return false; }
};

// What RapidJSON makes of strict JSON text holding one string; nothing if it rejects it.
std::optional<std::string> decode_string(const std::string& strict) {
    rapidjson::MemoryStream stream(strict.data(), strict.size());
    rapidjson::Reader reader;
    StringCatcher catcher;
    if (reader.Parse<kTextNumberReaderFlags>(stream, catcher).IsError()) return std::nullopt;
    return catcher.text;
}

// Whether RapidJSON refuses a JSON number only because it is too big for a double.
bool too_big_for_reader(const std::string& number) {
    rapidjson::MemoryStream stream(number.data(), number.size());
    rapidjson::Reader reader;
    rapidjson::BaseReaderHandler<> ignore;
    return reader.Parse<kTextNumberReaderFlags>(stream, ignore).Code() ==
           rapidjson::kParseErrorNumberTooBig;
}

std::string quoted(std::string_view text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            static constexpr char kHex[] = "0123456789abcdef";
            out += "\\u00";
            out += kHex[(c >> 4) & 0xF];
            out += kHex[c & 0xF];
        } else {
            out += c;
        }
    }
    return out + '"';
}

class Lexer {
  public:
    explicit Lexer(Source& source) : bytes_(source) {}

    LenientReading run() {
        char c;
        char bom[3];
        if (bytes_.at(0, bom[0]) && bytes_.at(1, bom[1]) && bytes_.at(2, bom[2]) &&
            std::memcmp(bom, "\xEF\xBB\xBF", 3) == 0) {
            pos_ = 3;  // Forge skips it, as the stream does
        }
        while (bytes_.at(pos_, c)) {
            if (is_blank(c)) {
                ++pos_;
            } else if (c == '/') {
                if (!comment()) break;
            } else if (c == '#') {
                hash_comment();
            } else if (top_done_) {
                break;  // anything else after the top-level value: Forge rejects it
            } else if (c == '"') {
                if (!double_quoted()) break;
                last_end_ = pos_;
            } else if (c == '\'') {
                if (!single_quoted()) break;
                last_end_ = pos_;
            } else if (c == '{' || c == '[') {
                stack_.push_back(c);
                expect_name_ = c == '{';
                ++pos_;
            } else if (c == '}' || c == ']') {
                if (stack_.empty()) break;
                stack_.pop_back();
                ++pos_;
                value_done();
            } else if (c == ':') {
                expect_name_ = false;
                ++pos_;
            } else if (c == '=') {
                separator_equals();
            } else if (c == ',' || c == ';') {
                if (c == ';') {
                    add_form(LenientForm::What::semicolon, pos_, pos_ + 1, ",");
                    patch(pos_, ",");
                }
                expect_name_ = !stack_.empty() && stack_.back() == '{';
                ++pos_;
            } else if (c == '\\') {
                break;
            } else {
                if (!literal()) break;
                last_end_ = pos_;
            }
        }
        return std::move(out_);
    }

  private:
    bool in_object() const { return !stack_.empty() && stack_.back() == '{'; }
    bool naming() const { return in_object() && expect_name_; }
    void value_done() {
        expect_name_ = false;
        if (stack_.empty()) top_done_ = true;
    }
    void patch(std::size_t at, std::string bytes) {
        out_.patches.push_back({at, std::move(bytes)});
    }
    LenientForm& add_form(LenientForm::What what, std::size_t begin, std::size_t end,
                          std::string strict) {
        LenientForm form;
        form.what = what;
        form.begin = begin;
        form.end = end;
        form.name = naming();
        form.strict = std::move(strict);
        form.fix_begin = begin;
        out_.forms.push_back(std::move(form));
        return out_.forms.back();
    }

    bool comment() {
        char next;
        if (!bytes_.at(pos_ + 1, next) || (next != '/' && next != '*')) return false;
        char c;
        if (next == '/') {
            pos_ += 2;
            while (bytes_.at(pos_, c) && c != '\n' && c != '\r')
                ++pos_;
            return true;
        }
        for (pos_ += 2; bytes_.at(pos_, c); ++pos_) {
            if (c == '*' && bytes_.at(pos_ + 1, next) && next == '/') {
                pos_ += 2;
                return true;
            }
        }
        return false;  // never closed
    }

    // `#` to the end of the line. With something after the `#` it becomes `//` (its first
    // byte taken), which the walker reports as any comment; a bare `#` becomes a blank and is
    // reported from here (after the top-level value it stays: RapidJSON rejects it, as Forge).
    void hash_comment() {
        const std::size_t hash = pos_;
        char c;
        std::size_t end = hash + 1;
        while (bytes_.at(end, c) && c != '\n' && c != '\r')
            ++end;
        pos_ = end;
        if (end > hash + 1) {
            patch(hash, "//");
            out_.hash_comments.push_back(hash);
            return;
        }
        if (top_done_) return;
        patch(hash, " ");
        LenientForm& form = add_form(LenientForm::What::bare_hash, hash, hash + 1, "");
        form.name = false;
        std::size_t begin = hash;
        while (begin > 0 && bytes_.at(begin - 1, c) && (c == ' ' || c == '\t'))
            --begin;
        const bool line_starts = begin == 0 || (bytes_.at(begin - 1, c) && c == '\n');
        std::size_t finish = end;
        if (line_starts && bytes_.at(finish, c)) {
            char next = 0;
            finish += c == '\r' && bytes_.at(finish + 1, next) && next == '\n' ? 2 : 1;
        } else if (!line_starts) {
            finish = hash + 1;
        }
        form.delete_begin = begin;
        form.delete_end = finish;
    }

    bool double_quoted() {
        char c;
        for (++pos_; bytes_.at(pos_, c); ++pos_) {
            if (c == '\\') {
                ++pos_;
            } else if (c == '"') {
                ++pos_;
                if (!naming()) value_done();
                expect_name_ = false;
                return true;
            }
        }
        return false;
    }

    // A string in single quotes. The patched bytes are a double-quoted string of the same
    // length: a `"` inside becomes `'` and `\'` becomes `\/`; when that changes what is read,
    // the walker takes the text from the token.
    bool single_quoted() {
        const std::size_t begin = pos_;
        std::string raw;  // the bytes between the quotes
        char c;
        std::size_t i = begin + 1;
        bool closed = false;
        while (bytes_.at(i, c)) {
            if (c == '\\') {
                char escaped;
                if (!bytes_.at(i + 1, escaped)) return false;
                raw += c;
                raw += escaped;
                i += 2;
                continue;
            }
            if (static_cast<unsigned char>(c) < 0x20) return false;  // left to RapidJSON
            if (c == '\'') {
                closed = true;
                break;
            }
            raw += c;
            ++i;
        }
        if (!closed) return false;
        const std::size_t end = i + 1;
        std::string strict = "\"", bytes = "\"";
        bool differs = false;
        for (std::size_t k = 0; k < raw.size(); ++k) {
            if (raw[k] == '\\' && raw[k + 1] == '\'') {
                strict += '\'';
                bytes += "\\/";
                differs = true;
                ++k;
            } else if (raw[k] == '\\') {
                strict += raw.substr(k, 2);
                bytes += raw.substr(k, 2);
                ++k;
            } else if (raw[k] == '"') {
                strict += "\\\"";
                bytes += '\'';
                differs = true;
            } else {
                strict += raw[k];
                bytes += raw[k];
            }
        }
        strict += '"';
        bytes += '"';
        std::optional<std::string> text = decode_string(strict);
        if (!text) return false;  // a bad escape: RapidJSON reports it
        add_form(LenientForm::What::single_quotes, begin, end, strict);
        patch(begin, std::move(bytes));
        if (differs) out_.tokens.push_back({begin, end, std::move(*text), true});
        pos_ = end;
        if (!naming()) value_done();
        expect_name_ = false;
        return true;
    }

    // `=` or `=>`; the fix writes `:` right after the name, as JSON is usually written.
    void separator_equals() {
        char next = 0;
        const bool arrow = bytes_.at(pos_ + 1, next) && next == '>';
        LenientForm& form = add_form(arrow ? LenientForm::What::arrow : LenientForm::What::equals,
                                     pos_, pos_ + (arrow ? 2 : 1), ":");
        patch(pos_, arrow ? ": " : ":");
        char c = 0;
        while (form.fix_begin > last_end_ && bytes_.at(form.fix_begin - 1, c) &&
               (c == ' ' || c == '\t')) {
            --form.fix_begin;
        }
        pos_ += arrow ? 2 : 1;
        expect_name_ = false;
    }

    // A bare word: a keyword, a number, or (unquoted) a name or a string.
    bool literal() {
        const std::size_t begin = pos_;
        std::string text;
        char c;
        while (bytes_.at(pos_, c) && !ends_literal(c)) {
            text += c;
            ++pos_;
        }
        const std::size_t end = pos_;
        // A byte that ends a literal without being blank (a form feed): Gson reads an empty
        // literal there, which is a syntax error. Stop, rather than read nothing forever.
        if (text.empty()) return false;
        const bool name = naming();
        if (!name) {
            std::string lower = text;
            std::transform(lower.begin(), lower.end(), lower.begin(),
                           [](char ch) { return ch >= 'A' && ch <= 'Z' ? ch + ('a' - 'A') : ch; });
            if (lower == "true" || lower == "false" || lower == "null") {
                if (lower != text) {
                    add_form(LenientForm::What::keyword_case, begin, end, lower).original = text;
                    patch(begin, lower);
                }
                value_done();
                return true;
            }
            if (text == "NaN" || text == "Infinity" || text == "-Infinity") {
                value_done();
                return true;  // RapidJSON reads these (rule S009)
            }
            if (is_json_number(text)) {
                if (too_big_for_reader(text)) {
                    // Gson reads Infinity. The patched bytes are a zero of the same length.
                    std::string zero = text[0] == '-' ? "-0." : "0.";
                    zero.append(text.size() - zero.size(), '0');
                    patch(begin, std::move(zero));
                    out_.tokens.push_back({begin, end, text, false});
                }
                value_done();
                return true;
            }
            const char first = text[0];
            if (is_digit(first) || first == '-' || first == '+' || first == '.') {
                return false;  // a number Gson reads as a string: not (yet) read here
            }
        }
        // An unquoted name or string. A one-byte name has no same-length quoted form.
        if (name && text.size() < 2) return false;
        add_form(LenientForm::What::unquoted, begin, end, quoted(text)).original = text;
        if (text.size() >= 2) {
            patch(begin, "\"" + std::string(text.size() - 2, '_') + "\"");
        } else {
            patch(begin, "0");  // the token says it is a string
        }
        out_.tokens.push_back({begin, end, text, true});
        if (!name) value_done();
        expect_name_ = false;
        return true;
    }

    Bytes bytes_;
    std::size_t pos_ = 0;
    std::vector<char> stack_;
    bool expect_name_ = false;
    bool top_done_ = false;
    std::size_t last_end_ = 0;  // where the last name or string ended
    LenientReading out_;
};

}  // namespace

LenientReading read_lenient(Source& source) {
    Lexer lexer(source);
    return lexer.run();
}

std::size_t PatchedSource::read_at(std::size_t offset, char* buffer, std::size_t size) {
    const std::size_t n = base_.read_at(offset, buffer, size);
    const auto& patches = reading_.patches;
    auto it = std::lower_bound(patches.begin(), patches.end(), offset,
                               [](const LenientReading::Patch& p, std::size_t at) {
                                   return p.offset + p.bytes.size() <= at;
                               });
    for (; it != patches.end() && it->offset < offset + n; ++it) {
        for (std::size_t k = 0; k < it->bytes.size(); ++k) {
            const std::size_t at = it->offset + k;
            if (at >= offset && at < offset + n) buffer[at - offset] = it->bytes[k];
        }
    }
    return n;
}

}  // namespace armlint::json
