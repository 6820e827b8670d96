// The one escaper of each output language armlint writes by hand: XML (also HTML and SVG), JSON
// strings and CSV fields. Every renderer (the junit report, the sample tables, plots and
// previews) and every fix that writes a JSON string uses these, so that a character is made safe
// the same way in every output. The json and sarif reports write through RapidJSON's writer,
// which escapes for itself.
#pragma once

#include <string>
#include <string_view>

namespace armlint {

// Text for XML, HTML and SVG, in element content and in attribute values quoted either way:
// `&`, `<`, `>`, `"` and `'` become entities (`'` as `&#39;`, which HTML 4 reads too, unlike
// `&apos;`), invalid UTF-8 is replaced as Java's decoder does (valid_utf8), and the control
// characters XML 1.0 cannot hold (all below U+0020 but tab, LF and CR) become U+FFFD.
std::string escape_xml(std::string_view text);

// `text` as a JSON string literal, quotes included: `"` and `\` escaped, control characters as
// `\n`-style short escapes where JSON has one and `\u00XX` otherwise; UTF-8 passes unchanged.
void json_string(std::string& out, std::string_view text);
std::string json_string(std::string_view text);

// A CSV field (RFC 4180): quoted, with quotes doubled, when it holds a comma, a quote or a line
// break, or starts or ends with a space (which spreadsheets would trim).
std::string csv_field(std::string_view text);

}  // namespace armlint
