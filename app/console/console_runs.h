#pragma once
// The ways ers-console runs: with its window, headless (no display: the same ConsoleSession, a summary on
// stdout after --frames N), and the benchmark probe both use (frame-to-overlay latency per shown frame).
//   return run_headless(session, options);

#include <QObject>
#include <QString>
#include <chrono>
#include <vector>

#include "console_options.h"
#include "console_session.h"

namespace ers::console {

/// Collects one sample per frame that reached the operator (painted in the window, or handed to the
/// headless consumer): capture time and shown time. Prints fps, dropped frames and latency percentiles.
class BenchProbe {
  public:
    void start(std::uint64_t frames_processed, std::uint64_t dropped);
    void sample(int frame, std::chrono::steady_clock::time_point captured, double pipeline_ms);
    /// Every pipeline result: how often a new recogniser answer arrived and how old the answers were.
    void recognition(const pipeline::FrameResult& result);
    /// Prints the figures to stdout; writes the CSV log when `log_path` is given. Returns false when the
    /// log cannot be written.
    bool report(std::uint64_t frames_processed, std::uint64_t dropped, const QString& log_path,
                const QString& what) const;

  private:
    struct Sample {
        int frame;
        double captured_ms;  // since start
        double shown_ms;
        double pipeline_ms;
    };
    std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
    std::uint64_t frames0_ = 0, dropped0_ = 0;
    std::vector<Sample> samples_;
    std::vector<double> recognize_ms_;  // per new answer
    std::vector<double> answer_age_;    // frames, per frame with an answer shown
};

/// Opens what the options ask for (replay, source, scenario; serial / TCP robot; recording). Returns false
/// when the source could not be opened (the error went out through the session's message()).
bool open_from_options(ui::ConsoleSession& session, const ConsoleOptions& o, const QString& scenario,
                       std::uint64_t seed);

int run_headless(ui::ConsoleSession& session, const ConsoleOptions& o);
int run_window(ui::ConsoleSession& session, const ConsoleOptions& o);

}  // namespace ers::console
