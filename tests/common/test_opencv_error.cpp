// opencv_error_text on the exceptions OpenCV's own parsers throw: a parse error names its line and message,
// not the parser's function or the in-memory text; other exceptions keep their message and name
// OpenCV's function.

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <string>

#include "common/opencv_error.hpp"

namespace {

std::string parse_error_of(const std::string& text, int format) {
    try {
        cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY | format);
    } catch (const cv::Exception& e) {
        return ers::opencv_error_text(e);
    }
    return "no exception";
}

}  // namespace

TEST(OpenCvErrorText, AJsonParseErrorNamesItsLineAndNotTheParserOrTheText) {
    const std::string text = "{\n  \"scene\": {\n    \"walls\": [1, 2,,]\n  }\n}\n";
    const std::string what = parse_error_of(text, cv::FileStorage::FORMAT_JSON);
    EXPECT_EQ(what.rfind("line 3: ", 0), 0u) << what;
    EXPECT_EQ(what.find("walls"), std::string::npos) << what;  // not the buffer echoed back
    EXPECT_EQ(what.find("parseValue"), std::string::npos) << what;
    EXPECT_EQ(what.find("OpenCV("), std::string::npos) << what;
}

TEST(OpenCvErrorText, TheLineMarkInsideTheTextItselfIsNotTakenForTheParsersOwn) {
    // The in-memory text is echoed as SOURCE and holds "(7): " itself; the parser's mark comes after it.
    const std::string text = "{\"a (7): b\": [1,\n";
    const std::string what = parse_error_of(text, cv::FileStorage::FORMAT_JSON);
    EXPECT_EQ(what.rfind("line ", 0), 0u) << what;
    EXPECT_EQ(what.rfind("line 7", 0), std::string::npos) << what;
}

TEST(OpenCvErrorText, OtherExceptionsKeepTheirMessage) {
    try {
        cv::Mat a(2, 2, CV_8U), b(3, 3, CV_8U), c;
        cv::add(a, b, c);
        FAIL() << "cv::add of different sizes did not throw";
    } catch (const cv::Exception& e) {
        const std::string what = ers::opencv_error_text(e);
        EXPECT_FALSE(what.empty());
        EXPECT_EQ(what.rfind(e.err, 0), 0u) << what;
        EXPECT_NE(what.find(e.func), std::string::npos) << what;
    }
}
