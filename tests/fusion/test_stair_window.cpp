// The stair geometry's window after the distance track restarts inside one flight: the window made at the old
// distance is cleared (ObstacleFusionParams::clear_geometry_on_restart), and the verdict states riser and
// tread again only once the new window holds a few fits (stair_min_fits_after_restart), not one fit's error.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fusion/obstacle_fusion.hpp"
#include "pipeline/frame_source.hpp"
#include "truth_feed.hpp"

using namespace ers;
using namespace ers::fusion;

namespace {
constexpr double kDeg = M_PI / 180.0;

struct Frame {
    double riser_m = kNaN, tread_m = kNaN;  // the verdict's
    double riser_true_m = kNaN, tread_true_m = kNaN;
    bool stair_fit = false;
};

/// stairs-ahead `seed` with the truth's ROI and class; on frames [fault_from, fault_to) fusion is handed a
/// camera pose pitched `fault_pitch_deg` off (its base-edge distances disagree with the track, which
/// restarts on them and again once the pose is right).
std::vector<Frame> run(int seed, ObstacleFusionParams params, int fault_from, int fault_to,
                       double fault_pitch_deg) {
    std::vector<Frame> out;
    const auto source = open_walk("stairs-ahead", seed);
    if (!source) return out;
    pipeline::SimFrameSource& src = *source;
    params.stride_m = src.robot().scenario().gait.stride_m;
    ObstacleFusion fusion(params);
    TruthFeed feed;
    cv::Mat image;
    for (int i = 0; i < 300 && src.read(image); ++i) {
        const sim::FrameTruth& truth = src.truth();
        const auto& ob = truth.obstacle;
        ObstacleFusionInput in = feed.input(src, image);
        CameraPose faulty = camera_pose(in.mount, in.latest_telemetry, in.t);
        faulty.pitch += fault_pitch_deg * kDeg;
        if (i >= fault_from && i < fault_to) in.pose_override = &faulty;
        const ObstacleFusionOutput o = fusion.update(in);
        Frame f;
        f.riser_m = o.verdict.geometry.riser_m;
        f.tread_m = o.verdict.geometry.tread_m;
        f.riser_true_m = ob.riser_m;
        f.tread_true_m = ob.tread_m;
        f.stair_fit = o.stair_fit;
        out.push_back(f);
    }
    return out;
}
}  // namespace

TEST(StairWindow, NoRiserFromOneFitAfterTheTrackRestarts) {
    constexpr int kFrom = 90, kTo = 102;
    for (const int seed : {2, 4}) {
        ObstacleFusionParams off;
        off.clear_geometry_on_restart = true;
        off.stair_min_fits_after_restart = 0;
        off.stair_agreement_share = 0;  // the flight's fits agree, the hold alone is tested
        ObstacleFusionParams on = off;
        on.stair_min_fits_after_restart = 5;
        const auto a = run(seed, off, kFrom, kTo, 5.0);
        const auto b = run(seed, on, kFrom, kTo, 5.0);
        ASSERT_EQ(a.size(), b.size());
        ASSERT_GT(a.size(), 200u);
        int stated_a = 0, stated_b = 0, bad_a = 0, bad_b = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (static_cast<int>(i) < kFrom) {
                // The track's start is not held: the same verdicts before the fault.
                EXPECT_EQ(std::isfinite(a[i].riser_m), std::isfinite(b[i].riser_m)) << "frame " << i;
                continue;
            }
            if (static_cast<int>(i) >= kFrom + 60) break;
            auto bad = [](const Frame& f) {
                return std::abs(f.riser_m - f.riser_true_m) > 0.01 ||
                       std::abs(f.tread_m - f.tread_true_m) > 0.02;
            };
            if (std::isfinite(a[i].riser_m)) ++stated_a, bad_a += bad(a[i]);
            if (std::isfinite(b[i].riser_m)) ++stated_b, bad_b += bad(b[i]);
        }
        // Without the hold the first fit after the restart, made at the faulty pose, was stated (seed 2:
        // tread 9.4 cm against 18.5 for 6 frames; seed 4: 11.5 against 16.0 for 9).
        EXPECT_GE(bad_a, 3) << "seed " << seed << ": the restart no longer leaves a wrong first fit";
        EXPECT_EQ(bad_b, 0) << "seed " << seed;
        EXPECT_LT(stated_b, stated_a) << "seed " << seed;
    }
}

// stairs-ahead 5 (riser 5.2 cm): the fit finds a flight of 5 cm risers on some frames and one of 11 cm (every
// other nose) on most, on the truth's ROI as with the recogniser's box; the window's median stated 11 cm on
// most frames. While fewer than 75 % of the window's risers agree within 1 cm (stair_agreement_share), the
// verdict states no flight.
TEST(StairWindow, NoRiserWhileTheWindowsFitsDisagree) {
    const ObstacleFusionParams off;
    ObstacleFusionParams on;
    on.stair_agreement_share = 0.75;
    const auto a = run(5, off, 0, 0, 0.0);
    const auto b = run(5, on, 0, 0, 0.0);
    ASSERT_EQ(a.size(), b.size());
    int stated_a = 0, stated_b = 0, bad_a = 0, bad_b = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::isfinite(a[i].riser_m))
            ++stated_a, bad_a += std::abs(a[i].riser_m - a[i].riser_true_m) > 0.01;
        if (std::isfinite(b[i].riser_m))
            ++stated_b, bad_b += std::abs(b[i].riser_m - b[i].riser_true_m) > 0.01;
    }
    // Measured: 156 of 300 stated frames off by more than 1 cm without, 24 of 90 with.
    EXPECT_GT(bad_a, 100);
    EXPECT_LT(bad_b, 40);
    EXPECT_LT(stated_b, stated_a);
}
