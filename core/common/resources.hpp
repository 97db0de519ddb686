#pragma once
// Where ERS finds its shipped resources (trained model bundles, textures), from the build tree or an install.
//   std::string models = ers::resource_path("models/obstacles");

#include <string>

namespace ers {

/// First existing of: $ERS_RESOURCES/relative, the source tree's resources/, the installed share/ers/.
/// Returns the source-tree candidate when none exists, so error messages name a sensible path.
std::string resource_path(const std::string& relative);

}  // namespace ers
