// Cutting JSON text into members and elements without reading the values: keys decoded for
// comparison, every value's text kept byte for byte.
#include "io/json_members.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

namespace curvedit::io {
namespace {

TEST(JsonMembers, ObjectMembersKeepTheirTextAndOrder) {
    const std::string text = " {\"b\" : 1.10 ,\n \"caf\\u00e9\":{\"x\": [1e2, \"a,}]\\\"b\"]},\"a\":-0, \"n\":null}  ";
    const auto m = objectMembers(text);
    ASSERT_EQ(m.size(), 4u);
    EXPECT_EQ(m[0].key, "b");
    EXPECT_EQ(m[0].keyText, "\"b\"");
    EXPECT_EQ(m[0].valueText, "1.10");
    EXPECT_EQ(m[1].key, "caf\xc3\xa9");
    EXPECT_EQ(m[1].keyText, "\"caf\\u00e9\"");
    EXPECT_EQ(m[1].valueText, "{\"x\": [1e2, \"a,}]\\\"b\"]}");
    EXPECT_EQ(m[2].valueText, "-0");
    EXPECT_EQ(m[3].valueText, "null");
    EXPECT_TRUE(objectMembers("{}").empty());
    EXPECT_TRUE(objectMembers(" { \n } ").empty());
}

TEST(JsonMembers, ArrayElementsKeepTheirText) {
    const auto e = arrayElements("[ 12345678901234567890123, {\"a\": [1, 2]} ,\"]\", [] ]");
    ASSERT_EQ(e.size(), 4u);
    EXPECT_EQ(e[0], "12345678901234567890123");
    EXPECT_EQ(e[1], "{\"a\": [1, 2]}");
    EXPECT_EQ(e[2], "\"]\"");
    EXPECT_EQ(e[3], "[]");
    EXPECT_TRUE(arrayElements("[]").empty());
}

TEST(JsonMembers, CompactingDropsOnlyTheSpaceOutsideStrings) {
    EXPECT_EQ(compactJson("{ \"a b\" : [ 1.50 ,\t2E+3 ]\r\n}"), "{\"a b\":[1.50,2E+3]}");
    EXPECT_EQ(compactJson("\" \\\" \""), "\" \\\" \"");
    // What nlohmann reads from the compact text is what it reads from the original.
    const std::string text = "{\"k\": [0.1, -0, \"\\u0041 \\n\", {\"z\": true}], \"e\": 1.0e-3}";
    EXPECT_EQ(nlohmann::json::parse(compactJson(text)), nlohmann::json::parse(text));
}

TEST(JsonMembers, SettingAndRemovingAMemberKeepsTheOthersAsWritten) {
    EXPECT_EQ(withMember("", "m", "1"), "{\"m\":1}");
    EXPECT_EQ(withMember("{\"a\":1.10}", "m", "{\"t\":2}"), "{\"a\":1.10,\"m\":{\"t\":2}}");
    EXPECT_EQ(withMember("{\"m\":0,\"a\":1.10}", "m", "3"), "{\"m\":3,\"a\":1.10}");
    EXPECT_EQ(withMember("{}", "say \"hi\"", "1"), "{\"say \\\"hi\\\"\":1}");
    EXPECT_EQ(withoutMember("{\"a\":1.10,\"m\":3}", "m"), "{\"a\":1.10}");
    EXPECT_EQ(withoutMember("{\"m\":3}", "m"), "");
    EXPECT_EQ(withoutMember("", "m"), "");
    EXPECT_EQ(withoutMember("{\"a\":1}", "m"), "{\"a\":1}");
}

}  // namespace
}  // namespace curvedit::io
