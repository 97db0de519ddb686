#pragma once
// The walking decision: a state machine with hysteresis that turns the fused verdict into a robot command
// (paper 2.1 and 2.3.4: walls are avoided first, then stairs or slopes are climbed with their geometry).
// A new action must be proposed on `hold_frames` consecutive frames before it replaces the current one, so a
// one-frame misclassification never makes the robot flinch. The proposal itself is made from a vote over the
// last `class_window` verdicts, not from the newest one alone: close to a wall or a flight the recogniser's
// answer flickers (wall, none, stairs on consecutive frames), and a proposal that follows it never holds for
// `hold_frames`, so the robot walked into what it had seen on most frames. Operator overrides (emergency
// stop, manual mode, a forced verdict) enter here and always win, immediately and without hysteresis.
//   Decision decision(DecisionParams{});
//   Command cmd = decision.update(verdict, free_side, mover_in_path);

#include <deque>
#include <optional>
#include <string>

#include "fusion/verdict.hpp"

namespace ers::fusion {

enum class Action { Walk, Stop, AvoidLeft, AvoidRight, ClimbStairs, ClimbSlope };
const char* to_string(
    Action a);  // "walk", "stop", "avoid_left", "avoid_right", "climb_stairs", "climb_slope"
/// The inverse of to_string; anything else is nullopt.
std::optional<Action> action_from_string(const std::string& text);

/// What the robot is told to do, with what it needs to do it (NaN / 0 where it does not apply).
struct Command {
    Action action = Action::Walk;
    double distance_m = kNaN;  // to the obstacle the command is about
    double riser_m = kNaN;     // climb_stairs
    double tread_m = kNaN;     // climb_stairs
    int steps = 0;             // climb_stairs
    double slope_deg = kNaN;   // climb_slope
    std::string reason;        // why ("wall at 0.52 m", "emergency stop", "manual",
                               // "moving object in the path at 0.84 m")
    bool manual = false;       // chosen by the operator
    /// Renewals of this action without another in between (an avoid turned once more, see
    /// DecisionParams::avoid_renew_frames): a link sends the command when the action or this changes.
    int renewal = 0;
};

/// Which side of the obstacle is free, as the pipeline sees it (from where the obstacle sits in the image).
enum class FreeSide { Unknown, Left, Right };

/// The operator's hand on the robot. The first rule that applies wins: emergency stop, manual, forced class.
struct OperatorOverride {
    bool emergency_stop = false;                // latched by the operator; Stop until cleared
    bool manual = false;                        // the operator drives: `manual_action` is the command
    Action manual_action = Action::Stop;        // in manual mode
    std::optional<ObstacleClass> forced_class;  // replaces the recogniser's class (autonomous mode)
    bool operator==(const OperatorOverride&) const = default;
};

struct DecisionParams {
    int hold_frames = 3;                 // frames a proposed action must persist before it is taken
    double act_distance_m = 0.6;         // obstacles nearer than this (metres) trigger avoid / climb
    double release_distance_m = 0.8;     // ... and release it again beyond this (distance hysteresis)
    double stop_distance_m = 0.25;       // anything nearer than this that is not climbable: stop
    double mover_stop_distance_m = 1.0;  // a moving object in the walking corridor nearer than this: stop
    bool stop_for_movers = true;         // stop while a moving object crosses the path
    /// The class acted on is the most frequent obstacle class of the last `class_window` verdicts (ties in
    /// the paper's order: wall, stairs, slope), provided obstacles make up at least `class_min_share` of
    /// them; its distance is the newest valid one of that class. 1: the newest verdict alone.
    int class_window = 9;
    double class_min_share = 1.0 / 3.0;
    /// An avoid or climb in force is released when its obstacle is seen beyond `release_distance_m`, or
    /// after this many frames in a row without it nearer than that. Losing sight of it does not release
    /// it at once: within about 0.6 m a wall fills the view and the foot of a flight leaves it, and the
    /// recogniser then says "none" or another class on many frames, which used to turn a half-done avoid
    /// back into walking (into the wall).
    int release_frames = 30;
    /// An avoid turns the robot by a fixed angle (45 degrees): in front of a wide wall it then walks on into
    /// it (ers eval mission wall-ahead seeds 5-7 bumped). So an avoid in force at least this many frames
    /// (the turn takes ~40 frames at 30 fps) whose wall is not seen clear (beyond release_distance_m:
    /// that releases it) is renewed (Command::renewal + 1: the robot turns once more) while the wall is
    /// still ahead within act_distance_m, or once when nothing is recognised (a wall seen askew after the
    /// turn often is not: wall-ahead seed 6 walked into it unseen), at most `avoid_max_renewals` times.
    /// 0: never. An avoid is not released (by its wall seen far) before this many frames either.
    int avoid_renew_frames = 45;
    int avoid_max_renewals = 3;
    /// The robot reports that it stopped against something in its way (Telemetry::blocked): whatever the
    /// verdict says, it cannot go on. An advance (walk, climb) is then turned into an avoid to the free side
    /// at once, as for a wall at contact; an avoid in force is renewed (the robot turns once more) when it
    /// is blocked again at least `blocked_settle_frames` after it was issued (earlier reports are the same
    /// bump, sent before the robot heard the avoid), at most `avoid_max_renewals` times, then it stops for
    /// the operator (latched until the operator's overrides change). Without this a robot that walked into a
    /// flight it was told was a slope stood against it for minutes while the decision, seeing the wall of a
    /// box 2 m off, told it to walk.
    bool avoid_when_blocked = true;
    int blocked_settle_frames = 15;
    /// The range sensors look ahead from the body, below much of the camera's view at contact: a person
    /// walking into the robot, a ball or a cart at its feet fill or leave the picture, and the tracker and
    /// recogniser lose them just when they matter (corridor seed 4: both sensors at 0.23 m, the console
    /// said "walk - path clear" to a wall 2.47 m off). So a walk is not sent while the nearest ultrasonic or
    /// infrared reading (observe_range()) has been under `range_stop_m` for `range_stop_samples` samples
    /// in a row (one stray echo is not enough); the stop holds until a reading beyond `range_release_m`.
    /// Manoeuvres are left alone: on a flight or a ramp the sensors meet the steps or the surface, and an
    /// avoid turns away from what they see. 0: off.
    /// A passer-by leaves within a second or so; what is still there after `range_stop_patience_frames`
    /// frames of the stop is in the way (a wall the camera does not recognise at contact: corridor seed 4
    /// stood 19 s before one), so the robot turns away from it as from a wall (0: it waits for the
    /// operator).
    double range_stop_m = 0.25;
    double range_release_m = 0.35;
    int range_stop_samples = 2;
    int range_stop_patience_frames = 60;
    /// A climb waits for its geometry (a stop, "stairs at 0.59 m: geometry not measured"), but a robot that
    /// stands there learns nothing new: the obstacle's foot has left the image and a standing camera's
    /// view does not change (slope-ahead 8, recognised as stairs whose fits found no flight, stood for the
    /// last 395 frames of its run). Still waiting after this many frames, the robot turns away from it as
    /// from an obstacle it cannot climb, and the reason says so ("... geometry not measured for 90 frames:
    /// turning away"); the operator may force the class to climb it. 0: it waits for the operator.
    int unmeasured_patience_frames = 90;
    // While an avoid or climb is in force, another avoid / climb is not taken up (the manoeuvre is finished
    // first); a stop (a mover in the path, an override) still is.
};

class Decision {
  public:
    explicit Decision(DecisionParams params = {});

    /// One frame: the verdict, the free side for avoiding, and whether a moving object blocks the path
    /// (with the nearest such mover's distance, for the command's reason). Returns the command in force
    /// after this frame.
    /// `robot_blocked`: the newest telemetry's Telemetry::blocked (see DecisionParams::avoid_when_blocked).
    Command update(const Verdict& verdict, FreeSide free_side = FreeSide::Unknown, bool mover_in_path = false,
                   double mover_distance_m = kNaN, bool robot_blocked = false);

    /// One telemetry sample's nearest range reading (the smaller of ultrasonic and infrared in range; NaN:
    /// neither echoes), in the order received, before the frame's update(). See DecisionParams::range_stop_m.
    void observe_range(double nearest_m);
    /// Whether the range sensors hold a walk back now (DecisionParams::range_stop_m).
    bool range_stop() const { return range_stop_; }

    /// The operator's overrides; they take effect on the next update() and always win.
    /// A change of them also lifts a stop latched by avoid_when_blocked.
    void set_override(const OperatorOverride& o) {
        if (!(o == override_)) blocked_stop_ = false;
        override_ = o;
    }
    const OperatorOverride& override_state() const { return override_; }

    /// The action the verdict alone would ask for on this frame (no hysteresis, no vote, no override).
    Action propose(const Verdict& verdict, FreeSide free_side, bool mover_in_path) const;
    /// The verdict the last `class_window` verdicts vote for (see DecisionParams::class_window).
    Verdict voted(const Verdict& newest) const;

    const Command& current() const { return current_; }
    void reset();
    const DecisionParams& params() const { return params_; }

  private:
    Command make_command(Action a, const Verdict& v) const;
    /// The command in force when the robot reports itself blocked; nullopt: the rule does not apply.
    std::optional<Command> when_blocked(const Verdict& v);

    DecisionParams params_;
    OperatorOverride override_;
    Command current_;
    Action candidate_ = Action::Walk;
    int candidate_frames_ = 0;
    int quiet_frames_ = 0;        // consecutive frames without the acted-on obstacle within release distance
    int issued_frames_ = 0;       // frames since the current command's action was issued (or renewed)
    bool mover_in_path_ = false;  // this frame's, for make_command's reason
    double mover_distance_m_ = kNaN;
    ObstacleClass current_class_ = ObstacleClass::None;  // the class the current command acts on
    FreeSide last_free_side_ = FreeSide::Unknown;
    std::deque<Verdict> recent_;  // the last class_window verdicts, newest last
    bool blocked_stop_ = false;   // blocked after every turn: stopped until the operator acts
    int range_near_samples_ = 0;  // observe_range(): samples in a row under range_stop_m
    bool range_stop_ = false;
    bool range_holding_ = false;  // the command in force is the range sensors' stop
    int range_held_frames_ = 0;   // ... for this many frames
    double range_m_ = kNaN;       // the newest range reading (for the stop's reason)
    int unmeasured_frames_ = 0;   // frames in a row of a stop that waits for a climb's geometry
};

}  // namespace ers::fusion
