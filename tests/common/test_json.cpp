#include <gtest/gtest.h>

#include <cmath>

#include "common/json.hpp"

TEST(Json, WritesCompactObjectsInInsertionOrder) {
    ers::Json o = ers::Json::object();
    o["frame"] = 3;
    o["t"] = 0.1;
    o["bbox"] = ers::Json::array({1, 2, 3, 4});
    o["riser_m"] = ers::Json::number_or_null(std::nan(""));
    o["name"] = "a \"quoted\"\nline";
    EXPECT_EQ(o.dump(), R"({"frame":3,"t":0.1,"bbox":[1,2,3,4],"riser_m":null,"name":"a \"quoted\"\nline"})");
}

TEST(Json, ParsesWhatItWrites) {
    auto parsed = ers::Json::parse(R"({"a": [1, 2.5, -3e2], "b": {"c": true, "d": null}, "s": "x\u00e9"})");
    ASSERT_TRUE(parsed.ok()) << parsed.error().what();
    const ers::Json& j = *parsed;
    EXPECT_EQ(j.at("a").size(), 3u);
    EXPECT_DOUBLE_EQ(j.at("a")[2].as_number(), -300.0);
    EXPECT_TRUE(j.at("b").at("c").as_bool());
    EXPECT_TRUE(j.at("b").at("d").is_null());
    EXPECT_TRUE(j.at("missing").is_null());
    EXPECT_EQ(j.at("s").as_string(), "x\xc3\xa9");
    auto again = ers::Json::parse(j.dump());
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again->dump(), j.dump());
}

TEST(Json, RejectsMalformedTextWithAPosition) {
    for (const char* bad : {"{", "[1,]", "{\"a\" 1}", "tru", "\"open", "1 2", "{\"a\":1,}"}) {
        auto parsed = ers::Json::parse(bad);
        EXPECT_FALSE(parsed.ok()) << bad;
        if (!parsed.ok()) {
            EXPECT_NE(parsed.error().where.find("offset"), std::string::npos);
        }
    }
}
