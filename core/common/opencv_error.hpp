#pragma once
// The operator-facing text of a cv::Exception thrown while reading a file.
//
// OpenCV 4.6's FileStorage parsers pass their arguments to cv::error() swapped: a parse error's `err` is the
// parser's function name ("skipSpaces", "parseValue") and its `func` is "SOURCE(LINE): MESSAGE", where SOURCE
// is the file name, or the whole text when the storage was opened from memory. Shown as is, a malformed
// scenario file reads "malformed file: skipSpaces"; e.what() adds OpenCV's source path. This gives "line 3:
// Unrecognized value" for a parse error and "ERR (OpenCV, in FUNC)" for every other exception.
//   catch (const cv::Exception& e) { return Error{"malformed file: " + opencv_error_text(e), path}; }

#include <opencv2/core.hpp>

#include <string>

namespace ers {

std::string opencv_error_text(const cv::Exception& e);

}  // namespace ers
