// The walking decision: hysteresis against one-frame misclassifications, the paper's order, and operator
// overrides that always win.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

// Close to a wall the recogniser's answer flickers from frame to frame; the decision acts on what most of
// the last frames saw, with that class's own distance (the stairs frames here carry a wrong one).
TEST(Decision, ActsOnAFlickeringRecognitionByItsMajority) {
    Decision dec;
    const ObstacleClass pattern[] = {ObstacleClass::Wall,   ObstacleClass::None, ObstacleClass::Wall,
                                     ObstacleClass::Stairs, ObstacleClass::None, ObstacleClass::Wall};
    // Six frames of flicker, three times over: the wall frames at 0.45 m, the stairs frame at 1 m.
    auto feed = [&](Decision& d) {
        Command c;
        for (int i = 0; i < 18; ++i) {
            const ObstacleClass k = pattern[i % 6];
            const double m = k == ObstacleClass::Stairs ? 1.0 : k == ObstacleClass::Wall ? 0.45 : NAN;
            c = d.update(verdict(k, m), FreeSide::Left);
        }
        return c;
    };
    Command c = feed(dec);
    EXPECT_EQ(c.action, Action::AvoidLeft);
    EXPECT_DOUBLE_EQ(c.distance_m, 0.45);
    // With the vote off, the same stream never holds a proposal for three frames.
    DecisionParams p;
    p.class_window = 1;
    Decision newest_only(p);
    c = feed(newest_only);
    EXPECT_EQ(c.action, Action::Walk);
    // Once the obstacle is gone from most of the window, the robot walks on (after one more turn: the
    // wall was never seen clear).
    for (int i = 0; i < 90; ++i) c = dec.update(verdict(ObstacleClass::None, NAN));
    EXPECT_EQ(c.action, Action::Walk);
}

// An avoid turns the robot by 45 degrees: a wide wall still ahead and near after the turn, or not
// recognised at all, gets the avoid renewed (sent again: Command::renewal), a bounded number of times.
TEST(Decision, AnAvoidIsRenewedWhileItsWallIsStillAhead) {
    DecisionParams p;
    Decision dec(p);
    for (int i = 0; i < 5; ++i) dec.update(verdict(ObstacleClass::Wall, 0.55), FreeSide::Right);
    ASSERT_EQ(dec.current().action, Action::AvoidRight);
    EXPECT_EQ(dec.current().renewal, 0);
    // The turn takes its time: no renewal before avoid_renew_frames.
    for (int i = 0; i < p.avoid_renew_frames - 3; ++i) dec.update(verdict(ObstacleClass::Wall, 0.5));
    EXPECT_EQ(dec.current().renewal, 0);
    for (int i = 0; i < 5; ++i) dec.update(verdict(ObstacleClass::Wall, 0.5));
    EXPECT_EQ(dec.current().action, Action::AvoidRight);
    EXPECT_EQ(dec.current().renewal, 1);
    // Still there: renewed up to avoid_max_renewals, never more.
    for (int i = 0; i < 10 * p.avoid_renew_frames; ++i) dec.update(verdict(ObstacleClass::Wall, 0.5));
    EXPECT_EQ(dec.current().action, Action::AvoidRight);
    EXPECT_EQ(dec.current().renewal, p.avoid_max_renewals);
    // Seen clear, far away: released; a new avoid starts counting afresh.
    for (int i = 0; i < 5; ++i) dec.update(verdict(ObstacleClass::Wall, 1.5));
    EXPECT_EQ(dec.current().action, Action::Walk);
    EXPECT_EQ(dec.current().renewal, 0);

    // Seen during the turn, unrecognised after it: renewed once, then released by the quiet spell.
    Decision unseen(p);
    for (int i = 0; i < 20; ++i) unseen.update(verdict(ObstacleClass::Wall, 0.55), FreeSide::Left);
    int max_renewal = 0, frames = 0;
    while (unseen.current().action != Action::Walk && frames++ < 300) {
        unseen.update(verdict(ObstacleClass::None, NAN));
        max_renewal = std::max(max_renewal, unseen.current().renewal);
    }
    EXPECT_EQ(max_renewal, 1);
    EXPECT_LT(frames, 300);

    // Off: never renewed.
    p.avoid_renew_frames = 0;
    Decision never(p);
    for (int i = 0; i < 200; ++i) never.update(verdict(ObstacleClass::Wall, 0.5), FreeSide::Left);
    EXPECT_EQ(never.current().action, Action::AvoidLeft);
    EXPECT_EQ(never.current().renewal, 0);
}

// An avoid in force outlives the frames where the wall, now filling the view, is not recognised, and a
// far reading of another class; the wall itself seen far away, or a long quiet spell, releases it.
TEST(Decision, AnAvoidInForceIsReleasedOnlyByItsObstacleOrAQuietSpell) {
    DecisionParams p;
    Decision dec(p);
    for (int i = 0; i < 5; ++i) dec.update(verdict(ObstacleClass::Wall, 0.5), FreeSide::Left);
    ASSERT_EQ(dec.current().action, Action::AvoidLeft);
    for (int i = 0; i < 12; ++i) dec.update(verdict(ObstacleClass::None, NAN));
    EXPECT_EQ(dec.current().action, Action::AvoidLeft);
    for (int i = 0; i < 12; ++i) dec.update(verdict(ObstacleClass::Stairs, 1.2));
    EXPECT_EQ(dec.current().action, Action::AvoidLeft);
    EXPECT_DOUBLE_EQ(dec.current().distance_m, 0.5);  // the stairs' reading is not the wall's
    // (not before its turn is done: avoid_renew_frames)
    for (int i = 0; i < p.avoid_renew_frames; ++i) dec.update(verdict(ObstacleClass::Wall, 1.2));
    EXPECT_EQ(dec.current().action, Action::Walk);
    Decision quiet(p);
    for (int i = 0; i < 5; ++i) quiet.update(verdict(ObstacleClass::Wall, 0.5), FreeSide::Left);
    int frames = 0;
    while (quiet.update(verdict(ObstacleClass::None, NAN)).action != Action::Walk && frames < 100) ++frames;
    EXPECT_GE(frames, p.release_frames - 1);
    // (an avoid's turn is not cut short, and a wall unseen after it gets one more turn: avoid_renew_frames)
    EXPECT_LE(frames, 2 * p.avoid_renew_frames + p.class_window + p.hold_frames);
}

// At the foot of a flight the riser fills the view and is recognised as a wall: the climb in force is
// finished, not turned into an avoid; a mover in the path still stops it.
TEST(Decision, AClimbInForceIsNotTurnedIntoAnotherManoeuvre) {
    Decision dec;
    for (int i = 0; i < 5; ++i) dec.update(verdict(ObstacleClass::Stairs, 0.5));
    ASSERT_EQ(dec.current().action, Action::ClimbStairs);
    for (int i = 0; i < 20; ++i) dec.update(verdict(ObstacleClass::Wall, 0.1), FreeSide::Left);
    EXPECT_EQ(dec.current().action, Action::ClimbStairs);
    for (int i = 0; i < 5; ++i) dec.update(verdict(ObstacleClass::Wall, 0.1), FreeSide::Left, true);
    EXPECT_EQ(dec.current().action, Action::Stop);
}

// A climb needs its geometry: without a measured angle the robot stops in front of the slope instead of
// being sent a command it must refuse, and climbs once the angle is there.
TEST(Decision, AClimbWaitsForItsGeometry) {
    Decision dec;
    Verdict v = verdict(ObstacleClass::Slope, 0.5);
    for (int i = 0; i < 5; ++i) dec.update(v);
    EXPECT_EQ(dec.current().action, Action::Stop);
    EXPECT_EQ(dec.current().reason, "slope at 0.50 m: geometry not measured");
    v.geometry.slope_deg = 12.0;
    for (int i = 0; i < 5; ++i) dec.update(v);
    EXPECT_EQ(dec.current().action, Action::ClimbSlope);
    EXPECT_DOUBLE_EQ(dec.current().slope_deg, 12.0);
    // An avoid in force is not stopped by a slope without an angle (after the turn the wall is seen
    // askew and read as a slope): the manoeuvre is seen through.
    Decision avoiding;
    for (int i = 0; i < 5; ++i) avoiding.update(verdict(ObstacleClass::Wall, 0.5), FreeSide::Left);
    for (int i = 0; i < 20; ++i) avoiding.update(verdict(ObstacleClass::Slope, 0.4));
    EXPECT_EQ(avoiding.current().action, Action::AvoidLeft);
}

// A standing robot learns nothing new about an obstacle whose foot has left the image: a climb that has
// waited unmeasured_patience_frames for its geometry turns away and says why, instead of standing for ever.
TEST(Decision, AClimbThatNeverGetsItsGeometryTurnsAway) {
    Verdict v = verdict(ObstacleClass::Stairs, 0.57);
    v.geometry.riser_m = v.geometry.tread_m = NAN;
    v.geometry.steps = 0;
    Decision dec;
    Command c;
    int stops = 0;
    for (int i = 0; i < 200 && c.action != Action::AvoidRight; ++i) {
        c = dec.update(v, FreeSide::Right);
        stops += c.action == Action::Stop;
    }
    EXPECT_EQ(c.action, Action::AvoidRight);
    EXPECT_EQ(stops, 89);  // the hold's 3 frames of walk, then 89 of stop; the 90th turns away
    EXPECT_EQ(c.reason, "stairs at 0.57 m: geometry not measured for 90 frames: turning away");
    // The turn is seen through while the flight is still in view, and says why.
    for (int i = 0; i < 20; ++i) c = dec.update(v);
    EXPECT_EQ(c.action, Action::AvoidRight);
    EXPECT_EQ(c.reason, "stairs at 0.57 m: geometry not measured, turning away");
    // Off: the robot waits for the operator.
    DecisionParams p;
    p.unmeasured_patience_frames = 0;
    Decision waiting(p);
    for (int i = 0; i < 400; ++i) c = waiting.update(v, FreeSide::Right);
    EXPECT_EQ(c.action, Action::Stop);
    EXPECT_EQ(c.reason, "stairs at 0.57 m: geometry not measured");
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

TEST(Decision, AWalkPastASeenObstacleSaysWhy) {
    // "path clear" beside a panel that shows a slope reads as a contradiction to the operator.
    Decision dec;
    EXPECT_EQ(dec.update(verdict(ObstacleClass::None, NAN)).reason, "path clear");
    Decision far;
    Command c;
    for (int i = 0; i < 5; ++i) c = far.update(verdict(ObstacleClass::Stairs, 2.5));
    EXPECT_EQ(c.action, Action::Walk);
    EXPECT_EQ(c.reason, "stairs at 2.50 m, not near yet");
    Decision unmeasured;
    for (int i = 0; i < 5; ++i) c = unmeasured.update(verdict(ObstacleClass::Slope, NAN));
    EXPECT_EQ(c.action, Action::Walk);
    EXPECT_EQ(c.reason, "slope seen, distance not measured");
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

// The robot reports a bump while the decision, from a verdict that missed the obstacle, tells it to walk or
// climb: it turns away at once, turns once more only on a bump after its turn had time to start, and after
// avoid_max_renewals turns it stops until the operator acts.
TEST(Decision, ABlockedRobotTurnsAwayThenStopsForTheOperator) {
    DecisionParams p;
    Decision dec(p);
    const Verdict far_wall = verdict(ObstacleClass::Wall, 2.07);
    for (int i = 0; i < 5; ++i) ASSERT_EQ(dec.update(far_wall, FreeSide::Right).action, Action::Walk);
    Command c = dec.update(far_wall, FreeSide::Right, false, NAN, true);
    EXPECT_EQ(c.action, Action::AvoidRight);
    EXPECT_EQ(c.renewal, 0);
    EXPECT_EQ(c.reason, "blocked: the robot stopped against something ahead");
    EXPECT_TRUE(std::isnan(c.distance_m));
    // The same bump, reported until the robot heard the avoid: nothing more.
    for (int i = 1; i < p.blocked_settle_frames; ++i)
        EXPECT_EQ(dec.update(far_wall, FreeSide::Right, false, NAN, true).renewal, 0);
    for (int k = 1; k <= p.avoid_max_renewals; ++k) {
        c = dec.update(far_wall, FreeSide::Right, false, NAN, true);
        EXPECT_EQ(c.action, Action::AvoidRight);
        EXPECT_EQ(c.renewal, k);
        for (int i = 1; i < p.blocked_settle_frames; ++i) dec.update(far_wall, FreeSide::Right);
    }
    c = dec.update(far_wall, FreeSide::Right, false, NAN, true);
    EXPECT_EQ(c.action, Action::Stop);
    EXPECT_EQ(c.reason, "blocked after every turn: stopped for the operator");
    // Latched: the robot is no longer blocked (it heard the stop), the verdict asks for nothing, still stop.
    for (int i = 0; i < 40; ++i)
        EXPECT_EQ(dec.update(verdict(ObstacleClass::None, NAN)).action, Action::Stop);
    // The operator acts (here: forces a verdict, then lifts it): the latch is gone.
    OperatorOverride o;
    o.forced_class = ObstacleClass::None;
    dec.set_override(o);
    dec.update(verdict(ObstacleClass::None, NAN));
    dec.set_override({});
    for (int i = 0; i < 5; ++i) c = dec.update(verdict(ObstacleClass::None, NAN));
    EXPECT_EQ(c.action, Action::Walk);
}

TEST(Decision, ABlockedClimbTurnsAwayAndTheRuleCanBeSwitchedOff) {
    Decision dec;
    for (int i = 0; i < 5; ++i) dec.update(verdict(ObstacleClass::Stairs, 0.5), FreeSide::Left);
    ASSERT_EQ(dec.current().action, Action::ClimbStairs);
    EXPECT_EQ(dec.update(verdict(ObstacleClass::Stairs, 0.3), FreeSide::Left, false, NAN, true).action,
              Action::AvoidLeft);

    DecisionParams off;
    off.avoid_when_blocked = false;
    Decision plain(off);
    for (int i = 0; i < 5; ++i) plain.update(verdict(ObstacleClass::Stairs, 0.5));
    EXPECT_EQ(plain.update(verdict(ObstacleClass::Stairs, 0.3), FreeSide::Left, false, NAN, true).action,
              Action::ClimbStairs);
}

// The range sensors see something close that the camera does not (a person walking into the robot, a ball
// at its feet): no walk is sent into it; one stray echo is not enough; the stop holds until the reading is
// clearly farther; a climb in force is left alone (its sensors meet the steps).
TEST(Decision, ANearRangeReadingHoldsAWalkBack) {
    DecisionParams p;
    Decision dec(p);
    const Verdict far_wall = verdict(ObstacleClass::Wall, 2.47);
    for (int i = 0; i < 5; ++i) ASSERT_EQ(dec.update(far_wall).action, Action::Walk);
    // One stray echo between clear ones: still walking.
    dec.observe_range(0.20);
    dec.observe_range(1.80);
    EXPECT_EQ(dec.update(far_wall).action, Action::Walk);
    dec.observe_range(0.23);
    EXPECT_EQ(dec.update(far_wall).action, Action::Walk);
    dec.observe_range(0.22);
    Command c = dec.update(far_wall);
    EXPECT_EQ(c.action, Action::Stop);
    EXPECT_EQ(c.reason, "range sensors: something 0.22 m ahead");
    EXPECT_NEAR(c.distance_m, 0.22, 1e-9);
    // Between the stop and the release distance: the stop holds (not long enough to turn away).
    for (int i = 0; i < 10; ++i) {
        dec.observe_range(0.30);
        EXPECT_EQ(dec.update(far_wall).action, Action::Stop);
    }
    // Clear (farther, or no echo at all): walking again after the usual hold.
    dec.observe_range(NAN);
    EXPECT_FALSE(dec.range_stop());
    for (int i = 0; i < p.hold_frames; ++i) c = dec.update(far_wall);
    EXPECT_EQ(c.action, Action::Walk);

    // Still there after the patience: it is in the way, the robot turns away as from a wall.
    Decision stays(p);
    for (int i = 0; i < 5; ++i) stays.update(far_wall, FreeSide::Right);
    for (int i = 1; i < p.range_stop_patience_frames; ++i) {
        stays.observe_range(0.24);
        stays.observe_range(0.24);
        ASSERT_EQ(stays.update(verdict(ObstacleClass::None, NAN)).action, Action::Stop) << i;
    }
    stays.observe_range(0.24);
    c = stays.update(verdict(ObstacleClass::None, NAN));
    EXPECT_EQ(c.action, Action::AvoidRight);
    EXPECT_EQ(c.reason, "range sensors: something 0.24 m ahead for 60 frames");

    // A climb in force: the sensors meet the flight's steps, the climb goes on.
    Decision climb;
    for (int i = 0; i < 5; ++i) climb.update(verdict(ObstacleClass::Stairs, 0.5));
    ASSERT_EQ(climb.current().action, Action::ClimbStairs);
    for (int i = 0; i < 5; ++i) {
        climb.observe_range(0.12);
        EXPECT_EQ(climb.update(verdict(ObstacleClass::Stairs, 0.3)).action, Action::ClimbStairs);
    }
    // Switched off: walks on.
    p.range_stop_m = 0;
    Decision off(p);
    for (int i = 0; i < 5; ++i) {
        off.observe_range(0.1);
        EXPECT_EQ(off.update(far_wall).action, Action::Walk);
    }
}
