#include "lsp/json_cursor.hpp"

#include <algorithm>
#include <functional>

namespace armlint::lsp {

namespace {

void append_utf8(std::string& out, unsigned code) {
    if (code < 0x80) {
        out += static_cast<char>(code);
    } else if (code < 0x800) {
        out += static_cast<char>(0xC0 | (code >> 6));
        out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
        out += static_cast<char>(0xE0 | (code >> 12));
        out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (code >> 18));
        out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (code & 0x3F));
    }
}

int hex4(std::string_view s, std::size_t at) {
    if (at + 4 > s.size()) return -1;
    int v = 0;
    for (std::size_t i = at; i < at + 4; ++i) {
        const char c = s[i];
        const int d = c >= '0' && c <= '9'   ? c - '0'
                      : c >= 'a' && c <= 'f' ? c - 'a' + 10
                      : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                             : -1;
        if (d < 0) return -1;
        v = v * 16 + d;
    }
    return v;
}

struct Frame {
    bool object = false;
    bool awaiting_key = true;  // object: the next string is a key
    std::string key;
    std::size_t index = 0;
    std::vector<std::string> keys;
};

std::vector<PathStep> path_of(const std::vector<Frame>& stack) {
    std::vector<PathStep> path;
    for (const Frame& f : stack) {
        if (f.object) {
            path.push_back({false, f.key, 0});
        } else {
            path.push_back({true, {}, f.index});
        }
    }
    return path;
}

// One forward scan; `token(frames, begin, end, is_string, is_key)` for each string or scalar.
using OnToken =
    std::function<bool(const std::vector<Frame>&, std::size_t, std::size_t, bool, bool)>;
using OnPunct = std::function<bool(const std::vector<Frame>&, std::size_t)>;

void scan(std::string_view text, const OnToken& token, const OnPunct& punct) {
    std::vector<Frame> stack;
    std::size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        if (c == '"') {
            std::size_t j = i + 1;
            while (j < text.size() && text[j] != '"' && text[j] != '\n') {
                j += text[j] == '\\' ? 2 : 1;
            }
            // An unclosed string (being typed) ends with its line.
            const std::size_t end =
                j < text.size() && text[j] == '"' ? j + 1 : std::min(j, text.size());
            const bool is_key = !stack.empty() && stack.back().object && stack.back().awaiting_key;
            if (is_key) {
                stack.back().key =
                    decode_string(text.substr(i + 1, std::min(j, text.size()) - i - 1));
                stack.back().keys.push_back(stack.back().key);
            }
            if (!token(stack, i, end, true, is_key)) return;
            i = end;
            continue;
        }
        const bool blank = c == ' ' || c == '\t' || c == '\r' || c == '\n';
        const bool structural = std::string_view("{}[],:").find(c) != std::string_view::npos;
        if (c == '/' && i + 1 < text.size() && (text[i + 1] == '/' || text[i + 1] == '*')) {
            // Comments (Gson reads them): skipped whole.
            const bool line = text[i + 1] == '/';
            const std::size_t close = text.find(line ? "\n" : "*/", i + 2);
            i = close == std::string_view::npos ? text.size() : close + (line ? 1 : 2);
            continue;
        }
        if (!blank && !structural) {
            std::size_t j = i;
            while (j < text.size() &&
                   std::string_view(" \t\r\n,:{}[]\"").find(text[j]) == std::string_view::npos) {
                ++j;
            }
            if (!token(stack, i, j, false, false)) return;
            i = j;
            continue;
        }
        // Told before it takes effect: a place right before a `{` is outside that object.
        if (!punct(stack, i)) return;
        if (c == '{' || c == '[') {
            Frame f;
            f.object = c == '{';
            stack.push_back(std::move(f));
        } else if ((c == '}' || c == ']') && !stack.empty()) {
            stack.pop_back();
        } else if (c == ',' && !stack.empty()) {
            if (stack.back().object) {
                stack.back().awaiting_key = true;
            } else {
                ++stack.back().index;
            }
        } else if (c == ':' && !stack.empty() && stack.back().object) {
            stack.back().awaiting_key = false;
        }
        ++i;
    }
}

}  // namespace

std::string decode_string(std::string_view s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '\\' || i + 1 >= s.size()) {
            out += s[i];
            continue;
        }
        const char e = s[++i];
        switch (e) {
            case 'n':
                out += '\n';
                break;
            case 't':
                out += '\t';
                break;
            case 'r':
                out += '\r';
                break;
            case 'b':
                out += '\b';
                break;
            case 'f':
                out += '\f';
                break;
            case 'u': {
                int code = hex4(s, i + 1);
                if (code < 0) {
                    out += "\\u";
                    break;
                }
                i += 4;
                if (code >= 0xD800 && code < 0xDC00 && i + 2 < s.size() && s[i + 1] == '\\' &&
                    s[i + 2] == 'u') {
                    const int low = hex4(s, i + 3);
                    if (low >= 0xDC00 && low < 0xE000) {
                        code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
                        i += 6;
                    }
                }
                append_utf8(out, static_cast<unsigned>(code));
                break;
            }
            default:
                out += e;  // \" \\ \/ and what Gson reads leniently
        }
    }
    return out;
}

Cursor cursor_at(std::string_view text, std::size_t offset) {
    Cursor cursor;
    const auto on_token = [&](const std::vector<Frame>& stack, std::size_t begin, std::size_t end,
                              bool is_string, bool is_key) {
        if (begin > offset) return false;
        if (offset > end || (offset == end && is_string && end > begin && text[end - 1] == '"' &&
                             end - begin > 1)) {
            return true;  // past it (an offset right after a closed string is past it)
        }
        cursor.on = is_key ? Cursor::On::key : Cursor::On::value;
        cursor.path = path_of(stack);
        cursor.begin = begin;
        cursor.end = end;
        cursor.is_string = is_string;
        const std::size_t close = end > begin + 1 && text[end - 1] == '"' ? end - 1 : end;
        cursor.text = is_string ? decode_string(text.substr(begin + 1, close - begin - 1))
                                : std::string(text.substr(begin, end - begin));
        if (!stack.empty()) cursor.sibling_keys = stack.back().keys;
        return false;
    };
    const auto on_punct = [&](const std::vector<Frame>& stack, std::size_t at) {
        if (at < offset) return true;
        if (stack.empty()) return false;
        const bool key_slot = stack.back().object && stack.back().awaiting_key;
        cursor.on = key_slot ? Cursor::On::key_slot : Cursor::On::value_slot;
        cursor.path = path_of(stack);
        if (key_slot) cursor.path.pop_back();  // in the object itself, not at a key
        cursor.begin = cursor.end = offset;
        cursor.sibling_keys = stack.back().keys;
        return false;
    };
    scan(text, on_token, on_punct);
    if (cursor.on == Cursor::On::key || cursor.on == Cursor::On::key_slot) {
        // The object's keys after the cursor count too (completion offers what is missing).
        std::vector<PathStep> container = cursor.path;
        if (cursor.on == Cursor::On::key && !container.empty()) container.pop_back();
        cursor.sibling_keys.clear();
        for (const Token& t : string_tokens(text, container.size() + 1)) {
            if (t.is_key && t.path.size() == container.size() + 1 &&
                std::equal(container.begin(), container.end(), t.path.begin())) {
                cursor.sibling_keys.push_back(t.text);
            }
        }
    }
    return cursor;
}

std::vector<Token> string_tokens(std::string_view text, std::size_t max_depth) {
    std::vector<Token> tokens;
    scan(
        text,
        [&](const std::vector<Frame>& stack, std::size_t begin, std::size_t end, bool is_string,
            bool is_key) {
            if (!is_string || stack.size() > max_depth) return true;
            const std::size_t close = end > begin + 1 && text[end - 1] == '"' ? end - 1 : end;
            tokens.push_back({path_of(stack), is_key, begin, end,
                              decode_string(text.substr(begin + 1, close - begin - 1))});
            return true;
        },
        [](const std::vector<Frame>&, std::size_t) { return true; });
    return tokens;
}

}  // namespace armlint::lsp

namespace armlint::lsp {

std::optional<std::pair<std::size_t, std::size_t>> find_at(std::string_view text,
                                                           const std::vector<PathStep>& path,
                                                           bool key) {
    std::optional<std::pair<std::size_t, std::size_t>> found;
    scan(
        text,
        [&](const std::vector<Frame>& stack, std::size_t begin, std::size_t end, bool,
            bool is_key) {
            if (is_key == key && path_of(stack) == path) found = {begin, end};
            return !found;
        },
        [&](const std::vector<Frame>& stack, std::size_t at) {
            const bool opens = text[at] == '{' || text[at] == '[';
            if (!key && opens && path_of(stack) == path &&
                (stack.empty() || !stack.back().object || !stack.back().awaiting_key)) {
                found = {at, at + 1};
            }
            return !found;
        });
    return found;
}

}  // namespace armlint::lsp
