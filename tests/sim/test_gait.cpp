// Gait model: periodicity, phases, support, amplitudes (sim/gait.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/gait.hpp"

using namespace ers::sim;

TEST(Gait, PhaseAdvancesAtHalfTheStepFrequency) {
    Gait g;  // 1.5 steps/s: a cycle (two steps) takes 4/3 s
    EXPECT_NEAR(g.phase(0.0), 0.0, 1e-12);
    EXPECT_NEAR(g.phase(1.0 / 1.5), 0.5, 1e-9);  // right heel strike after one step
    EXPECT_NEAR(g.phase(4.0 / 3.0 + 0.1), g.phase(0.1), 1e-9);
    EXPECT_NEAR(g.speed_mps(), 0.08 * 1.5, 1e-12);
}

TEST(Gait, SupportPhasesAlternate) {
    GaitParams p;
    p.double_support = 0.2;
    Gait g(p);
    const double step = 1.0 / p.step_frequency_hz;
    EXPECT_EQ(g.support(0.05 * step), SupportPhase::Double);
    EXPECT_EQ(g.support(0.5 * step), SupportPhase::SingleLeft);
    EXPECT_EQ(g.support(1.05 * step), SupportPhase::Double);
    EXPECT_EQ(g.support(1.5 * step), SupportPhase::SingleRight);
}

TEST(Gait, BobSwayAndAttitudeHaveTheirAmplitudes) {
    GaitParams p;
    p.heel_strike_deg = 0;
    p.heel_strike_m = 0;
    Gait g(p);
    double zmin = 1, zmax = -1, ymax = 0, roll = 0, pitch = 0, yaw = 0;
    for (int i = 0; i < 4000; ++i) {
        const HeadOffset o = g.head_offset(i * 0.001);
        zmin = std::min(zmin, o.position_m.z()), zmax = std::max(zmax, o.position_m.z());
        ymax = std::max(ymax, std::abs(o.position_m.y()));
        roll = std::max(roll, std::abs(o.roll)), pitch = std::max(pitch, std::abs(o.pitch));
        yaw = std::max(yaw, std::abs(o.yaw));
    }
    EXPECT_NEAR(zmax - zmin, 2 * p.bob_m, 1e-4);
    EXPECT_NEAR(ymax, p.sway_m, 1e-4);
    EXPECT_NEAR(roll, p.roll_deg * M_PI / 180, 1e-3);
    EXPECT_NEAR(pitch, p.pitch_deg * M_PI / 180, 1e-3);
    EXPECT_NEAR(yaw, p.yaw_deg * M_PI / 180, 1e-3);
}

TEST(Gait, HeadIsLowestAtHeelStrikeAndSwaysOverTheStanceFoot) {
    Gait g;
    const double step = 1.0 / g.params().step_frequency_hz;
    EXPECT_LT(g.head_offset(0.0).position_m.z(), g.head_offset(0.5 * step).position_m.z());
    EXPECT_GT(g.head_offset(0.5 * step).position_m.y(), 0.0);  // left stance: body over the left foot
    EXPECT_LT(g.head_offset(1.5 * step).position_m.y(), 0.0);
}

TEST(Gait, HeelStrikeJoltTipsTheHeadDown) {
    GaitParams with;
    GaitParams without = with;
    without.heel_strike_deg = 0;
    const double t = 0.015;  // the jolt's peak after the first heel strike
    EXPECT_NEAR(Gait(with).head_offset(t).pitch - Gait(without).head_offset(t).pitch,
                with.heel_strike_deg * M_PI / 180, 1e-6);
}
