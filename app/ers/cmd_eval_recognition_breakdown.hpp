#pragma once
// `ers eval recognition --models DIR --breakdown [--frames-jsonl F]`: per stream, how many frames of the
// held-out streams are right and why the others are lost (no box, verifier rejected, box off the truth,
// classifier wrong on a good box, false alarm). See cmd_eval_recognition_breakdown.cpp.
#include <cstdint>
#include <string>

namespace ers::cli {

struct BreakdownParams {
    std::string models;
    int streams = 3;
    int none_streams = 3;
    int frames = 60;
    std::uint64_t seed = 1;
    int threads = 1;
    std::string frames_jsonl;      // one line per frame with every detection ("" : none)
    double classify_scale = -1;    // > 0: overrides the manifest's "classify_scale" (-1: the bundle's)
    int classify_votes = -1;       // >= 0: overrides the manifest's "classify_votes" (-1: the bundle's)
    int verifier_votes = -1;       // >= 0: overrides the manifest's "verifier_votes" (-1: the bundle's)
    std::string dump_dir;          // every 10th lost frame of each cause and stream as PNG ("": none)
    bool looks = false;            // also print each stream's look (scene parameters, distances, ROI sizes)
    bool probe_verifier = false;   // --frames-jsonl: each box also gets "probe", its verifier margins under
                                   // other boxes and widen factors (see cmd_eval_recognition_breakdown.cpp)
    bool outline_records = false;  // --frames-jsonl: also "jag_bridge", "jag_consensus", "recentred" (rec25)
    /// Session 24: "SCENARIO:SEED" scores that one stream instead of the held-out set (the scenario's seed
    /// as `sim:SCENARIO,seed=SEED` and `ers eval mission` draw it; no none streams). "": the held-out set.
    std::string stream;
};

/// Prints the markdown table; 0 on success, 2 when the bundle or the jsonl file cannot be opened.
int run_recognition_breakdown(const BreakdownParams& params);

}  // namespace ers::cli
