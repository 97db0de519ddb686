// stairs-ahead 54 (tan risers, dark blue treads, a floor lighter than the risers): the stair fit scored the
// first riser's foot (floor against riser) with the sign of the other feet (tread against riser), so the true
// flight lost that edge and a flight with its first nose there (hidden foot, 0.85 of the distance, 6.5 x 7 cm
// for 7.3 x 15.3 cm) won on about half the fits (docs/fusion.md, session 22 fus26). Two switches: the foot's
// own sign (StairGeometryParams::free_first_foot_sign, off by default) and the tread's agreement
// (ObstacleFusionParams::stair_tread_agreement_share, on by default since session 22).
#include <gtest/gtest.h>

#include <cmath>

#include "fusion/obstacle_fusion.hpp"
#include "pipeline/fusion_evaluation.hpp"

using namespace ers;
using namespace ers::fusion;

namespace {
struct Rows {
    double riser_p90 = NAN, tread_p90 = NAN;
    int riser_n = 0, tread_n = 0;
};
Rows stairs_ahead_54(const std::string& switches) {
    pipeline::FusionEvaluationParams p;
    p.scenarios = {"stairs-ahead"};
    p.seeds = 1;
    p.first_seed = 54;
    p.use_recognizer = true;
    std::string bad;
    EXPECT_TRUE(switches.empty() || set_fusion_switches(p.fusion, switches, &bad)) << bad;
    auto e = pipeline::evaluate_fusion(p);
    EXPECT_TRUE(e) << (e ? "" : e.error().what());
    Rows out;
    if (!e) return out;
    for (const auto& r : e->rows) {
        if (r.obstacle != "stairs" || r.source != "vision") continue;
        if (r.quantity == "riser") out.riser_p90 = r.p90, out.riser_n = r.n;
        if (r.quantity == "tread") out.tread_p90 = r.p90, out.tread_n = r.n;
    }
    return out;
}
}  // namespace

TEST(StairFitTread, TheFirstFootsOwnSignKeepsTheTrueFlight) {
    const Rows off = stairs_ahead_54("tread_agreement=off");
    const Rows on = stairs_ahead_54("tread_agreement=off,stair_foot_sign=on");
    EXPECT_GT(off.riser_p90, 3.0) << "the hidden-foot flight no longer wins";  // cm (3.91)
    EXPECT_GT(off.tread_p90, 15.0);                                            // cm (23.7)
    EXPECT_GE(on.riser_n, off.riser_n);
    EXPECT_LT(on.riser_p90, 1.0);  // cm (0.22)
    EXPECT_LT(on.tread_p90, 2.0);  // cm (1.36)
}

TEST(StairFitTread, ATreadTheWindowDisagreesOnIsNotStated) {
    const Rows off = stairs_ahead_54("tread_agreement=off");
    const Rows on = stairs_ahead_54("");     // the default
    EXPECT_GT(off.tread_p90, 15.0);          // cm (23.7)
    EXPECT_EQ(on.riser_n, off.riser_n);      // the riser is still stated
    EXPECT_LT(on.tread_n, off.tread_n / 2);  // frames with a tread (201 -> 75)
    EXPECT_LT(on.tread_p90, 8.0);            // cm (5.80)
}
