#pragma once
// Labelled training frames kept on disk between `ers train` commands. Drawing the simulator's frames is a
// large share of a training step, and the default recipe (scripts/train-default-bundle.sh) runs several
// commands that ask for the same frames: each set is stored once under a key that names every parameter
// that drew it, and read back bit for bit. A file that is unreadable, truncated or of another key is drawn
// anew (and rewritten), never trusted.
//   auto frames = cached_frames(dir, "streams seed=1 ...", [&] { return draw(); });

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "recognition/obstacle_training.hpp"

namespace ers::recognition {

/// The frames stored under `key` in `dir`, else those `make` returns (then stored there, atomically: a
/// temporary file renamed into place, so a concurrent reader never sees half a file). An empty `dir`
/// just calls `make`. Lines about what happened go to `log` when given.
std::vector<LabelledFrame> cached_frames(const std::filesystem::path& dir, const std::string& key,
                                         const std::function<std::vector<LabelledFrame>()>& make,
                                         std::ostream* log = nullptr);

}  // namespace ers::recognition
