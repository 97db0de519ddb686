#include "common/resources.hpp"

#include <cstdlib>
#include <filesystem>

namespace ers {

std::string resource_path(const std::string& relative) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (const char* env = std::getenv("ERS_RESOURCES"); env && *env) {
        fs::path p = fs::path(env) / relative;
        if (fs::exists(p, ec)) return p.string();
    }
    const fs::path source = fs::path(ERS_SOURCE_RESOURCES) / relative;
    if (fs::exists(source, ec)) return source.string();
    const fs::path installed = fs::path(ERS_INSTALL_DATADIR) / relative;
    if (fs::exists(installed, ec)) return installed.string();
    return source.string();
}

}  // namespace ers
