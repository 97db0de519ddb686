// The walking decision: hysteresis against one-frame misclassifications, the paper's order, and operator
// overrides that always win.
#include <gtest/gtest.h>

#include "fusion/decision.hpp"

using namespace ers::fusion;

namespace {
Verdict verdict(ObstacleClass c, double d) {
    Verdict v;
    v.cls = c;
    v.distance.valid = std::isfinite(d);
    v.distance.distance_m = d;
    v.distance.sd_m = 0.02;
    v.geometry.riser_m = 0.05;
    v.geometry.tread_m = 0.12;
    v.geometry.steps = 4;
    return v;
}
}  // namespace

TEST(Decision, DoesNotFlickerOnOneFrameMisclassification) {
    Decision dec;
    for (int i = 0; i < 10; ++i) dec.update(verdict(ObstacleClass::Stairs, 0.5));
    ASSERT_EQ(dec.current().action, Action::ClimbStairs);
    // One frame says wall: nothing changes.
    EXPECT_EQ(dec.update(verdict(ObstacleClass::Wall, 0.5), FreeSide::Left).action, Action::ClimbStairs);
    for (int i = 0; i < 5; ++i)
        EXPECT_EQ(dec.update(verdict(ObstacleClass::Stairs, 0.5)).action, Action::ClimbStairs);
    // One frame of nothing: still climbing.
    EXPECT_EQ(dec.update(verdict(ObstacleClass::None, NAN)).action, Action::ClimbStairs);
}

TEST(Decision, ChangesAfterHoldFrames) {
    DecisionParams p;
    p.hold_frames = 3;
    Decision dec(p);
    EXPECT_EQ(dec.update(verdict(ObstacleClass::Wall, 0.5), FreeSide::Left).action, Action::Walk);
    EXPECT_EQ(dec.update(verdict(ObstacleClass::Wall, 0.5), FreeSide::Left).action, Action::Walk);
    EXPECT_EQ(dec.update(verdict(ObstacleClass::Wall, 0.5), FreeSide::Left).action, Action::AvoidLeft);
}

TEST(Decision, FarObstacleKeepsWalkingAndClimbCarriesGeometry) {
    Decision dec;
    for (int i = 0; i < 5; ++i)
        EXPECT_EQ(dec.update(verdict(ObstacleClass::Stairs, 1.5)).action, Action::Walk);
    Command c;
    for (int i = 0; i < 5; ++i) c = dec.update(verdict(ObstacleClass::Stairs, 0.5));
    EXPECT_EQ(c.action, Action::ClimbStairs);
    EXPECT_DOUBLE_EQ(c.riser_m, 0.05);
    EXPECT_EQ(c.steps, 4);
}

TEST(Decision, WallAvoidsTowardsTheFreeSide) {
    Decision dec;
    Command c;
    for (int i = 0; i < 5; ++i) c = dec.update(verdict(ObstacleClass::Wall, 0.5), FreeSide::Right);
    EXPECT_EQ(c.action, Action::AvoidRight);
}

TEST(Decision, EmergencyStopWinsImmediately) {
    Decision dec;
    for (int i = 0; i < 5; ++i) dec.update(verdict(ObstacleClass::Stairs, 0.5));
    OperatorOverride o;
    o.emergency_stop = true;
    o.manual = true;
    o.manual_action = Action::Walk;  // even manual mode cannot walk through an emergency stop
    dec.set_override(o);
    const Command c = dec.update(verdict(ObstacleClass::Stairs, 0.5));
    EXPECT_EQ(c.action, Action::Stop);
    EXPECT_EQ(c.reason, "emergency stop");
    dec.set_override({});
    EXPECT_EQ(dec.update(verdict(ObstacleClass::Stairs, 0.5)).action, Action::ClimbStairs);
}

TEST(Decision, ManualModeAndForcedVerdictWin) {
    Decision dec;
    OperatorOverride o;
    o.manual = true;
    o.manual_action = Action::AvoidLeft;
    dec.set_override(o);
    EXPECT_EQ(dec.update(verdict(ObstacleClass::None, NAN)).action, Action::AvoidLeft);
    o = {};
    o.forced_class = ObstacleClass::Slope;
    dec.set_override(o);
    // The recogniser says stairs; the operator says slope, and it takes effect on this very frame.
    EXPECT_EQ(dec.update(verdict(ObstacleClass::Stairs, 0.5)).action, Action::ClimbSlope);
}

TEST(Decision, MoverInPathStops) {
    Decision dec;
    Command c;
    for (int i = 0; i < 5; ++i) c = dec.update(verdict(ObstacleClass::None, NAN), FreeSide::Unknown, true);
    EXPECT_EQ(c.action, Action::Stop);
}

TEST(Decision, ActionNamesRoundTrip) {
    for (Action a : {Action::Walk, Action::Stop, Action::AvoidLeft, Action::AvoidRight, Action::ClimbStairs,
                     Action::ClimbSlope})
        EXPECT_EQ(action_from_string(to_string(a)), a);
    EXPECT_FALSE(action_from_string("fly").has_value());
}
