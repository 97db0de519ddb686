// Obstacle geometry: the slope fit on synthetic echoes (the gait's sway averages out, no angle from echoes
// too near the foot), attitude carried to the frame time by the gyro, a standing robot stops the distance
// coasting, and the tolerances at the 90th percentile on rendered stairs and ramps (fixed seeds,
// the truth's ROI standing in for the recogniser so the floors guard fusion alone).
#include <gtest/gtest.h>

#include <cmath>

#include "fusion/camera_distance.hpp"
#include "fusion/distance_filter.hpp"
#include "fusion/obstacle_fusion.hpp"
#include "fusion/slope_geometry.hpp"
#include "pipeline/fusion_evaluation.hpp"

using namespace ers;
using namespace ers::fusion;

namespace {
constexpr double kDeg = M_PI / 180.0;

/// Echoes of the ultrasonic cone's lower edge on a ramp of `angle_deg` while the robot walks from 1.4 m
/// to 0.8 m at 20 Hz, the sensor pitching by +-1 degree with each step (1.5 steps/s).
std::vector<SlopePoint> swaying_echoes(double angle_deg, double foot_bias_m = 0.0) {
    const SlopeGeometryParams p;
    std::vector<SlopePoint> points;
    const double tan_a = std::tan(angle_deg * kDeg);
    for (int k = 0; k < 100; ++k) {
        const double t = k / 20.0;
        const double foot = 1.4 - 0.12 * t;  // true foot, from the sensor's axis origin
        const double depression =
            0.5 * p.ultrasonic_cone_deg * kDeg + 1.0 * kDeg * std::sin(2 * M_PI * 1.5 * t);
        // Where the swayed lower ray meets the ramp z = (x - foot) tan_a, from (offset, height).
        const double dx = std::cos(depression), dz = -std::sin(depression);
        const double s = (p.ultrasonic_height_m - (p.ultrasonic_offset_m - foot) * tan_a) / (dx * tan_a - dz);
        if (auto q = slope_hit_point(foot + foot_bias_m, s, p.ultrasonic_height_m,
                                     0.5 * p.ultrasonic_cone_deg * kDeg, p.ultrasonic_offset_m)) {
            q->t = t;
            points.push_back(*q);
        }
    }
    return points;
}

const pipeline::FusionErrorRow* row(const pipeline::FusionEvaluation& e, const std::string& quantity,
                                    const std::string& obstacle, const std::string& source) {
    for (const auto& r : e.rows)
        if (r.quantity == quantity && r.obstacle == obstacle && r.source == source) return &r;
    return nullptr;
}

pipeline::FusionEvaluation evaluate(const std::string& scenario, int seeds, int first_seed = 1) {
    pipeline::FusionEvaluationParams p;
    p.scenarios = {scenario};
    p.seeds = seeds;
    p.first_seed = first_seed;
    p.frames = 300;
    auto e = pipeline::evaluate_fusion(p);
    EXPECT_TRUE(e) << (e ? "" : e.error().what());
    return e ? *e : pipeline::FusionEvaluation{};
}
}  // namespace

TEST(SlopeGeometry, FitAveragesTheSensorsSway) {
    for (double angle : {8.0, 14.0, 20.0}) {
        const auto points = swaying_echoes(angle);
        ASSERT_GT(points.size(), 50u);
        const SlopeEstimate s = fit_slope(points);
        ASSERT_TRUE(s.ok) << angle;
        EXPECT_NEAR(s.angle_deg, angle, 0.5) << angle;
        // One reading alone swings by degrees with the sway.
        double worst = 0;
        for (const auto& q : points)
            worst = std::max(worst, std::abs(std::atan2(q.height_m, q.run_m) / kDeg - angle));
        EXPECT_GT(worst, 1.0) << angle;
    }
}

TEST(SlopeGeometry, NoAngleFromEchoesNearTheFoot) {
    std::vector<SlopePoint> low;
    for (int k = 0; k < 40; ++k) low.push_back({k / 20.0, 0.1, 0.02});  // 2 cm up the ramp
    EXPECT_FALSE(fit_slope(low).ok);
    std::vector<SlopePoint> high;
    for (int k = 0; k < 40; ++k) high.push_back({k / 20.0, 0.3, 0.08});
    const SlopeEstimate s = fit_slope(high);
    ASSERT_TRUE(s.ok);
    EXPECT_NEAR(s.angle_deg, std::atan2(0.08, 0.3) / kDeg, 1e-6);
}

TEST(SlopeGeometry, FitResidualIsSmallOnARampAndLargeOnRiserFaces) {
    // Echoes on a 15-degree ramp, and echoes on the riser faces of a flight (runs 0 and 0.3 m, heights
    // anywhere up the face): the line through the foot fits the first, not the second.
    std::vector<SlopePoint> ramp, flight;
    const double t = std::tan(15.0 * kDeg);
    for (int k = 0; k < 40; ++k) {
        const double run = 0.2 + 0.01 * k;
        ramp.push_back({k / 20.0, run, run * t});
        flight.push_back({k / 20.0, k % 2 ? 0.3 : 0.02, 0.06 + 0.004 * k});
    }
    const SlopeEstimate r = fit_slope(ramp), f = fit_slope(flight);
    ASSERT_TRUE(r.ok);
    EXPECT_LT(r.height_rms_m, 1e-9);
    EXPECT_GT(f.height_rms_m, 0.05);
}

TEST(FusionAttitude, GyroCarriesTheSampleToTheFrameTime) {
    CameraMount mount;
    Telemetry sample;
    sample.t = 1.00;
    sample.pitch = 0.20;
    sample.roll = 0.01;
    sample.gyro_rad_s[0] = -0.1;
    sample.gyro_rad_s[1] = 0.4;
    const CameraPose now = camera_pose(mount, &sample, 1.04);
    EXPECT_NEAR(now.pitch, 0.20 + 0.4 * 0.04, 1e-12);
    EXPECT_NEAR(now.roll, 0.01 - 0.1 * 0.04, 1e-12);
    // Never backwards, and never further than the limit.
    EXPECT_NEAR(camera_pose(mount, &sample, 0.9).pitch, 0.20, 1e-12);
    EXPECT_NEAR(camera_pose(mount, &sample, 5.0, 0.1).pitch, 0.20 + 0.4 * 0.1, 1e-12);
}

TEST(KalmanDistance, StandingRobotStopsCoasting) {
    // Walking in at 0.12 m/s, then the robot stops and the camera loses the obstacle.
    DistanceFilter walking, standing;
    for (int i = 0; i <= 60; ++i) {
        const double t = i / 30.0, d = 1.5 - 0.12 * t;
        walking.update(t, {{DistanceSource::Camera, d, 0.01}});
        standing.update(t, {{DistanceSource::Camera, d, 0.01}});
    }
    const double stop = 1.5 - 0.12 * 2.0;
    FusedDistance a, b;
    for (int i = 61; i <= 120; ++i) {
        const double t = i / 30.0;
        a = walking.update(t, {});
        standing.observe_rate(t, 0.0, 0.01);
        b = standing.update(t, {});
    }
    EXPECT_GT(std::abs(a.distance_m - stop), 0.08);  // coasting on the closing speed
    EXPECT_NEAR(b.distance_m, stop, 0.03);
    EXPECT_NEAR(b.rate_m_s, 0.0, 0.02);
}

// Odometry: the step counter rises at 1.5 steps/s while the camera keeps seeing the same (wrong: constant)
// distance; with the gait's stride known the filter's closing speed follows stride x cadence, without it the
// constant readings hold it near 0.
TEST(ObstacleFusion, StepCounterGivesTheClosingSpeed) {
    auto run = [](double stride_m, double* odometry) {
        ObstacleFusionParams params;
        params.stride_m = stride_m;
        ObstacleFusion fusion(params);
        const cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(90, 100, 110));  // no edges: the ROI's bottom
        ObstacleFusionOutput out;
        Telemetry last;  // the newest sample, as the pipeline keeps it
        for (int i = 0; i < 150; ++i) {
            ObstacleFusionInput in;
            in.frame = frame;
            in.t = i / 30.0;
            in.intrinsics = CameraIntrinsics::from_hfov(320, 240, 56.0);
            in.detected = true;
            in.cls = ObstacleClass::Slope;
            in.roi = cv::Rect(100, 120, 120, 60);
            in.roi_kind = RoiKind::Outline;  // its bottom is the base
            if (i % 3 != 2) {                // 20 Hz telemetry
                Telemetry s;
                s.t = in.t;
                s.walking = true;
                s.step_count = static_cast<std::uint32_t>(1.5 * in.t);
                s.pitch = 12.0 * kDeg;
                s.ultrasonic_m = s.infrared_m = NAN;
                in.telemetry.push_back(s);
                last = s;
            }
            in.latest_telemetry = i > 0 ? &last : nullptr;
            out = fusion.update(in);
        }
        *odometry = fusion.odometry_speed_m_s();
        return out.verdict.distance;
    };
    double with_speed = 0, without_speed = 0;
    const FusedDistance with = run(0.08, &with_speed), without = run(0.0, &without_speed);
    ASSERT_TRUE(with.valid && without.valid);
    EXPECT_NEAR(with_speed, 0.12, 0.01);
    EXPECT_TRUE(std::isnan(without_speed));
    EXPECT_LT(with.rate_m_s, -0.06);
    EXPECT_GT(without.rate_m_s, -0.03);
}

// The tolerances, read at the 90th percentile (a robot that misjudges one stair in ten falls).
TEST(FusionGeometry, RenderedStairsWithinToleranceAtP90) {
    const auto e = evaluate("stairs-ahead", 2);
    const auto* riser = row(e, "riser", "stairs", "vision");
    const auto* tread = row(e, "tread", "stairs", "vision");
    const auto* distance = row(e, "distance", "stairs", "fused");
    ASSERT_TRUE(riser && tread && distance);
    EXPECT_GT(riser->n, 300);
    EXPECT_LT(riser->p90, 1.0);     // cm
    EXPECT_LT(tread->p90, 2.0);     // cm
    EXPECT_LT(distance->p90, 5.0);  // %
}

// Seeds 12 and 19 of stairs-ahead (risers 6.5 / 7.2 cm, treads 17.7 / 13.0 cm): beyond 1.5 m a tread spans
// 2-4 px, its nose and the next riser's foot (edges of opposite sign) blur into each other and their profile
// peaks move apart, so the fit stretched the tread (windowed tread +2.3 / +3.5 cm median at 1.5-2 m). The
// fit now looks for each edge where its blurred peak lies (StairGeometryParams::edge_interaction_sigma_px).
TEST(FusionGeometry, NoTreadBiasAtFarRange) {
    for (const int seed : {12, 19}) {
        pipeline::FusionEvaluationParams p;
        p.scenarios = {"stairs-ahead"};
        p.seeds = 1;
        p.first_seed = seed;
        p.frames = 300;
        p.by_distance = true;
        auto e = pipeline::evaluate_fusion(p);
        ASSERT_TRUE(e) << e.error().what();
        int bins = 0;
        for (const auto& b : e->by_distance) {
            if (b.quantity != "tread" || b.from_m < 1.5 || b.n < 20) continue;
            ++bins;
            EXPECT_LT(std::abs(b.signed_median), 1.5) << "seed " << seed << " at " << b.from_m << " m";
        }
        EXPECT_GE(bins, 2) << "seed " << seed;
    }
}

// Seed 6 of stairs-ahead: riser and tread share their luminance, so the grey profile's inner edges are weak
// beside the flight's foot and far landing edge; the fit took two "steps" of three risers each (tread p90
// 34.5 cm) until every edge was made to count alike (clipped profiles) and the colour channels were scored.
TEST(FusionGeometry, StairsFitDoesNotSkipWeakInnerEdges) {
    const auto e = evaluate("stairs-ahead", 1, 6);
    const auto* riser = row(e, "riser", "stairs", "vision");
    const auto* tread = row(e, "tread", "stairs", "vision");
    ASSERT_TRUE(riser && tread);
    EXPECT_GT(riser->n, 150);
    EXPECT_LT(riser->p90, 1.0);  // cm (was 6.5)
    EXPECT_LT(tread->p90, 4.0);  // cm (was 34.5)
}

// Seed 7 of stairs-ahead: floor and risers of one colour, so the flight's foot shows no edge and the base
// edge is the first nose; the camera put the flight 11 % too far (fused p90 13.3 %) and the fit's tread was
// 14.7 cm off. The fit now also tries a first riser hidden below the base edge's ray, and fusion lifts the
// base edge to the riser's height when more than 75 % of the window's fits say so.
TEST(FusionGeometry, StairsWithoutAnEdgeAtTheirFoot) {
    const auto e = evaluate("stairs-ahead", 1, 7);
    const auto* riser = row(e, "riser", "stairs", "vision");
    const auto* tread = row(e, "tread", "stairs", "vision");
    const auto* distance = row(e, "distance", "stairs", "fused");
    ASSERT_TRUE(riser && tread && distance);
    EXPECT_GT(tread->n, 0.9 * tread->frames_in_range);
    EXPECT_LT(distance->p90, 5.0);  // % (was 13.3)
    EXPECT_LT(riser->p90, 1.0);     // cm
    EXPECT_LT(tread->p90, 4.0);     // cm (was 14.7)
}

// Seed 15 of stairs-ahead: riser and tread of one material, inner edges at the texture's level (about 1 grey
// level per pixel): the fit found r 3 / t 25-30 cm (truth 3.8 / 13). It now says "no estimate" on nearly
// every frame instead, while the distance (from the flight's foot) stays.
TEST(FusionGeometry, StairsAtTheTexturesLevelGiveNoEstimate) {
    const auto e = evaluate("stairs-ahead", 1, 15);
    const auto* tread = row(e, "tread", "stairs", "vision");
    const auto* distance = row(e, "distance", "stairs", "fused");
    ASSERT_TRUE(tread && distance);
    EXPECT_LT(tread->n, 0.1 * tread->frames_in_range);
    EXPECT_LT(distance->p90, 5.0);  // %
    // A flight with clear edges is still measured (seed 3's are the weakest of seeds 1-16 that fit right).
    // Seed 3's distance track restarts at 0.9 m and the stair window's hold after a restart
    // (stair_min_fits_after_restart, session 17) states nothing for 30 frames: 247 -> 213 of 247 frames.
    const auto e3 = evaluate("stairs-ahead", 1, 3);
    const auto* tread3 = row(e3, "tread", "stairs", "vision");
    ASSERT_TRUE(tread3);
    EXPECT_GT(tread3->n, 0.8 * tread3->frames_in_range);
    EXPECT_LT(tread3->p90, 2.0);  // cm
}

TEST(FusionGeometry, RenderedSlopeAngleWithinToleranceAtP90) {
    const auto e = evaluate("slope-ahead", 2);
    const auto* slope = row(e, "slope", "slope", "ultrasonic+camera");
    const auto* distance = row(e, "distance", "slope", "fused");
    ASSERT_TRUE(slope && distance);
    // Once the ramp's foot leaves the image, the step counter's cadence times the stride keeps the
    // distance from coasting (it was 5.25 % p90 on seeds 1-4 without odometry).
    EXPECT_LT(distance->p90, 5.0);                      // %
    EXPECT_GT(slope->n, 0.4 * slope->frames_in_range);  // the angle is claimed from about 1.2 m on
    EXPECT_LT(slope->p90, 2.0);                         // degrees
}
