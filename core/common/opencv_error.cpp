#include "common/opencv_error.hpp"

#include <cctype>

namespace ers {

std::string opencv_error_text(const cv::Exception& e) {
    if (e.code == cv::Error::StsParseError) {
        // The last "(DIGITS): " in func: SOURCE, an in-memory text, may hold that pattern itself.
        const std::string& f = e.func;
        for (std::size_t close = f.rfind("): "); close != std::string::npos && close > 0;
             close = f.rfind("): ", close - 1)) {
            std::size_t open = close;
            while (open > 0 && std::isdigit(static_cast<unsigned char>(f[open - 1]))) --open;
            if (open < close && open > 0 && f[open - 1] == '(')
                return "line " + f.substr(open, close - open) + ": " + f.substr(close + 3);
        }
    }
    if (e.err.empty()) return e.what();
    return e.func.empty() ? e.err : e.err + " (OpenCV, in " + e.func + ")";
}

}  // namespace ers
