// The one escaper of each output language (src/report/escape.hpp).
#include "report/escape.hpp"

#include <gtest/gtest.h>

#include <string>

namespace armlint {
namespace {

TEST(Escape, XmlEntitiesAreSafeInEitherAttributeQuote) {
    EXPECT_EQ(escape_xml("a<b>&\"c'd"), "a&lt;b&gt;&amp;&quot;c&#39;d");
}

TEST(Escape, XmlKeepsLineBreaksAndReplacesWhatXmlCannotHold) {
    EXPECT_EQ(escape_xml(std::string("a\tb\nc\r\x01\0", 8)), "a\tb\nc\r\xEF\xBF\xBD\xEF\xBF\xBD");
    EXPECT_EQ(escape_xml("x\xFFy"), "x\xEF\xBF\xBDy");  // invalid UTF-8, as Java decodes it
}

TEST(Escape, JsonStringUsesShortEscapesWhereJsonHasThem) {
    EXPECT_EQ(json_string("a\"b\\c\n\t\b\f\r\x01"), R"("a\"b\\c\n\t\b\f\r\u0001")");
    std::string out = "[";
    json_string(out, "caf\xC3\xA9");
    EXPECT_EQ(out, "[\"caf\xC3\xA9\"");
}

TEST(Escape, CsvQuotesOnlyWhatNeedsIt) {
    EXPECT_EQ(csv_field("plain"), "plain");
    EXPECT_EQ(csv_field("a,\"b\""), "\"a,\"\"b\"\"\"");
    EXPECT_EQ(csv_field(" padded"), "\" padded\"");
}

}  // namespace
}  // namespace armlint
