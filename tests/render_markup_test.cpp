// Making user text safe for SVG and HTML, and the small formatting helpers.
#include "render/markup.hpp"

#include <gtest/gtest.h>

#include "armlint/utf8.hpp"

namespace armlint::render {
namespace {

TEST(PreviewMarkup, EscapesMarkupCharacters) {
    EXPECT_EQ(escape_markup("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
}

TEST(PreviewMarkup, MakesControlCharactersAndInvalidBytesPrintable) {
    EXPECT_EQ(printable(std::string("a\x01"
                                    "b\n\x7f",
                                    5)),
              "a\\x01b\\n\\x7F");
    EXPECT_EQ(printable("x\xFFy"), "x\\xFFy");
    EXPECT_EQ(printable("\xC2\x85"), "\\u0085");      // C1 NEL
    EXPECT_EQ(printable("\xEF\xBF\xBE"), "\\uFFFE");  // not allowed in XML
    EXPECT_EQ(printable("caf\xC3\xA9 \xE2\x86\xBA"), "caf\xC3\xA9 \xE2\x86\xBA");  // kept
    EXPECT_TRUE(is_valid_utf8(escape_markup("\xE2\x82")));  // a truncated sequence
    EXPECT_EQ(escape_markup(std::string("\0<", 2)), "\\x00&lt;");
}

TEST(PreviewMarkup, NumbersDropTrailingZerosAndNegativeZero) {
    EXPECT_EQ(number(1.5), "1.5");
    EXPECT_EQ(number(2.0), "2");
    EXPECT_EQ(number(-0.001), "0");
    EXPECT_EQ(number(0.123456, 4), "0.1235");
}

TEST(PreviewMarkup, Base64) {
    EXPECT_EQ(base64(""), "");
    EXPECT_EQ(base64("f"), "Zg==");
    EXPECT_EQ(base64("fo"), "Zm8=");
    EXPECT_EQ(base64("foo"), "Zm9v");
    EXPECT_EQ(base64(std::string("\x89PNG", 4)), "iVBORw==");
}

}  // namespace
}  // namespace armlint::render
