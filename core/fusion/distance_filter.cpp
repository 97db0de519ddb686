#include "fusion/distance_filter.hpp"

#include <algorithm>
#include <cmath>

namespace ers::fusion {

DistanceFilter::DistanceFilter(DistanceFilterParams params) : params_(params) {}

const RangeSensorModel& DistanceFilter::model(DistanceSource s) const {
    switch (s) {
        case DistanceSource::Ultrasonic:
            return params_.ultrasonic;
        case DistanceSource::Infrared:
            return params_.infrared;
        case DistanceSource::Camera:
            break;
    }
    return params_.camera;
}

void DistanceFilter::reset() {
    initialised_ = false;
    rejection_streak_ = 0;
    estimate_ = FusedDistance{};
}

void DistanceFilter::initialise(double t, double d, double sd) {
    ++starts_;
    initialised_ = true;
    t_ = t;
    last_accept_t_ = t;
    rejection_streak_ = 0;
    x_ << d, 0.0;
    P_ << sd * sd, 0.0, 0.0, params_.initial_rate_sd_m_s * params_.initial_rate_sd_m_s;
}

void DistanceFilter::predict_to(double t) {
    const double dt = std::max(0.0, t - t_);
    t_ = std::max(t_, t);
    if (dt <= 0.0) return;
    Eigen::Matrix2d F;
    F << 1.0, dt, 0.0, 1.0;
    // Piecewise-constant white acceleration.
    const double q = params_.accel_sd_m_s2 * params_.accel_sd_m_s2;
    Eigen::Matrix2d Q;
    Q << dt * dt * dt * dt / 4.0, dt * dt * dt / 2.0, dt * dt * dt / 2.0, dt * dt;
    x_ = F * x_;
    P_ = F * P_ * F.transpose() + q * Q;
}

FusedDistance DistanceFilter::snapshot() const {
    FusedDistance f;
    f.valid = initialised_;
    if (initialised_) {
        f.distance_m = x_(0);
        f.sd_m = std::sqrt(std::max(0.0, P_(0, 0)));
        f.rate_m_s = x_(1);
    }
    return f;
}

FusedDistance DistanceFilter::predict(double t) {
    if (initialised_) predict_to(t);
    estimate_ = snapshot();
    return estimate_;
}

void DistanceFilter::observe_rate(double t, double rate_m_s, double sd_m_s) {
    if (!initialised_ || !std::isfinite(rate_m_s) || !(sd_m_s > 0)) return;
    predict_to(t);
    const double s = P_(1, 1) + sd_m_s * sd_m_s;
    const Eigen::Vector2d k = P_.col(1) / s;
    x_ += k * (rate_m_s - x_(1));
    P_ = (Eigen::Matrix2d::Identity() - k * Eigen::RowVector2d(0.0, 1.0)) * P_;
    P_ = 0.5 * (P_ + P_.transpose()).eval();
    estimate_ = snapshot();
}

FusedDistance DistanceFilter::update(double t, const std::vector<DistanceMeasurement>& measurements) {
    struct Reading {
        DistanceSource source;
        double z, r;  // metres, variance
    };
    std::vector<Reading> readings;
    std::uint8_t out_of_range = 0;
    for (const auto& m : measurements) {
        const RangeSensorModel& model = this->model(m.source);
        const auto bit = static_cast<std::uint8_t>(m.source);
        if (!std::isfinite(m.distance_m) || !model.in_range(m.distance_m)) {
            out_of_range |= bit;
            continue;
        }
        const double z = m.distance_m + model.offset_m;
        const double sd = std::isfinite(m.sd_m) && m.sd_m > 0 ? m.sd_m : model.sd(m.distance_m);
        readings.push_back({m.source, z, sd * sd});
    }
    std::sort(readings.begin(), readings.end(), [](const Reading& a, const Reading& b) { return a.r < b.r; });

    // A long gap only ends the track when there is something new to start from.
    if (initialised_ && !readings.empty() && t - last_accept_t_ > params_.max_gap_s) initialised_ = false;
    std::uint8_t used = 0, rejected = 0;
    if (!initialised_ && !readings.empty()) {
        // Start from the readings that agree with the most precise one (a floor echo must not seed it).
        const Reading& best = readings.front();
        initialise(t, best.z, std::sqrt(best.r));
        used |= static_cast<std::uint8_t>(best.source);
        readings.erase(readings.begin());
    } else if (initialised_) {
        predict_to(t);
    }
    if (initialised_) {
        bool any_accepted = used != 0;
        for (const auto& m : readings) {
            const double innovation = m.z - x_(0);
            const double s = P_(0, 0) + m.r;
            if (innovation * innovation / s > params_.gate_chi2) {
                rejected |= static_cast<std::uint8_t>(m.source);
                continue;
            }
            const Eigen::Vector2d k = P_.col(0) / s;
            x_ += k * innovation;
            // Joseph-free form is fine for a 2-state filter with a scalar measurement.
            const Eigen::Matrix2d KH = k * Eigen::RowVector2d(1.0, 0.0);
            P_ = (Eigen::Matrix2d::Identity() - KH) * P_;
            P_ = 0.5 * (P_ + P_.transpose()).eval();
            used |= static_cast<std::uint8_t>(m.source);
            any_accepted = true;
        }
        if (any_accepted) {
            rejection_streak_ = 0;
            last_accept_t_ = t;
        } else if (rejected) {
            // Every reading disagrees with the track for several updates: the obstacle changed.
            if (++rejection_streak_ >= params_.reset_after_rejections) {
                initialised_ = false;
                return update(t, measurements);
            }
        }
    }
    estimate_ = snapshot();
    estimate_.used = used;
    estimate_.rejected = rejected;
    estimate_.out_of_range = out_of_range;
    return estimate_;
}

}  // namespace ers::fusion
