// `ers version`: what this build is.
#include <iostream>
#include <opencv2/core/version.hpp>

#include "command.hpp"
#include "options.hpp"

namespace {
int run_version(const std::vector<std::string>& args) {
    ers::cli::Options opts("ers version", "Print the ERS version and the libraries it was built with.");
    if (int rc = opts.parse(args); rc >= 0) return rc;
    std::cout << "ers 0.1.0 (OpenCV " << CV_VERSION << ")\n";
    return 0;
}
}  // namespace

ERS_COMMAND(version, "version", "print the version and the libraries it was built with", run_version);
