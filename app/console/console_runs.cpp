#include "console_runs.h"

#include <QCoreApplication>
#include <QFile>
#include <QSettings>
#include <QTextStream>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "camera_view.h"
#include "main_window.h"
#include "recognition_panel.h"
#include "tracking_panel.h"

namespace ers::console {

namespace {
double percentile(std::vector<double> v, double q) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const double pos = q * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const auto hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
}
double ms_since(std::chrono::steady_clock::time_point t0, std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(t - t0).count();
}
}  // namespace

void BenchProbe::start(std::uint64_t frames_processed, std::uint64_t dropped) {
    t0_ = std::chrono::steady_clock::now();
    frames0_ = frames_processed;
    dropped0_ = dropped;
    samples_.clear();
    recognize_ms_.clear();
    answer_age_.clear();
}

void BenchProbe::recognition(const pipeline::FrameResult& r) {
    if (r.captured < t0_ || !r.recognition.available || r.recognition.source_frame < 0) return;
    if (r.ms.recognize_ms > 0.0) recognize_ms_.push_back(r.ms.recognize_ms);
    answer_age_.push_back(r.recognition.age_frames);
}

void BenchProbe::sample(int frame, std::chrono::steady_clock::time_point captured, double pipeline_ms) {
    const auto now = std::chrono::steady_clock::now();
    if (captured < t0_) return;  // a frame from before the benchmark began
    samples_.push_back({frame, ms_since(t0_, captured), ms_since(t0_, now), pipeline_ms});
}

bool BenchProbe::report(std::uint64_t frames_processed, std::uint64_t dropped, const QString& log_path,
                        const QString& what) const {
    const double elapsed_s = ms_since(t0_, std::chrono::steady_clock::now()) / 1000.0;
    std::vector<double> latency, pipeline;
    for (const auto& s : samples_) {
        latency.push_back(s.shown_ms - s.captured_ms);
        pipeline.push_back(s.pipeline_ms);
    }
    const auto processed = frames_processed - frames0_;
    std::printf(
        "benchmark (%s): %.1f s, %llu frames processed (%.2f fps), %zu shown (%.2f fps), %llu dropped\n",
        qPrintable(what), elapsed_s, static_cast<unsigned long long>(processed),
        static_cast<double>(processed) / elapsed_s, samples_.size(),
        static_cast<double>(samples_.size()) / elapsed_s,
        static_cast<unsigned long long>(dropped - dropped0_));
    std::printf("frame-to-overlay latency ms: median %.2f  p90 %.2f  max %.2f\n", percentile(latency, 0.5),
                percentile(latency, 0.9),
                latency.empty() ? std::nan("") : *std::max_element(latency.begin(), latency.end()));
    std::printf("pipeline ms/frame: median %.2f  p90 %.2f\n", percentile(pipeline, 0.5),
                percentile(pipeline, 0.9));
    if (!answer_age_.empty())
        std::printf(
            "recognition: %zu answers (%.1f per s), %.1f ms each (median), answer age median %.0f  p90 %.0f "
            "frames\n",
            recognize_ms_.size(), static_cast<double>(recognize_ms_.size()) / elapsed_s,
            percentile(recognize_ms_, 0.5), percentile(answer_age_, 0.5), percentile(answer_age_, 0.9));
    std::fflush(stdout);
    if (log_path.isEmpty()) return true;
    QFile f(log_path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
        std::fprintf(stderr, "ers-console: %s: cannot write the benchmark log\n", qPrintable(log_path));
        return false;
    }
    QTextStream out(&f);
    out << "frame,captured_ms,shown_ms,latency_ms,pipeline_ms\n";
    for (const auto& s : samples_)
        out << s.frame << ',' << s.captured_ms << ',' << s.shown_ms << ',' << (s.shown_ms - s.captured_ms)
            << ',' << s.pipeline_ms << '\n';
    return true;
}

bool open_from_options(ui::ConsoleSession& session, const ConsoleOptions& o, const QString& scenario,
                       std::uint64_t seed) {
    bool ok = false;
    const bool other_robot = !o.serial.isEmpty() || !o.tcp.isEmpty();
    if (!o.replay.isEmpty())
        ok = session.openRecording(o.replay);
    else if (!o.source.isEmpty())
        ok = session.openSource(o.source);
    else
        ok = session.openScenario(scenario, seed, !o.no_robot && !other_robot);
    if (!o.serial.isEmpty()) {
        ui::LinkSettings s;
        s.kind = ui::LinkSettings::Kind::Serial;
        s.port = o.serial;
        s.baud = o.baud;
        session.link().open(s);
    } else if (!o.tcp.isEmpty()) {
        ui::LinkSettings s;
        s.kind = ui::LinkSettings::Kind::Tcp;
        const int colon = o.tcp.lastIndexOf(':');
        s.host = colon > 0 ? o.tcp.left(colon) : o.tcp;
        s.tcp_port = colon > 0 ? o.tcp.mid(colon + 1).toInt() : 5760;
        session.link().open(s);
    }
    if (ok && !o.record.isEmpty()) session.controller().startRecording(o.record);
    return ok;
}

int run_headless(ui::ConsoleSession& session, const ConsoleOptions& o) {
    auto& c = session.controller();
    QObject::connect(&session, &ui::ConsoleSession::message, [](const QString& text, bool error) {
        std::fprintf(error ? stderr : stdout, "%s%s\n", error ? "ers-console: " : "", qPrintable(text));
        std::fflush(error ? stderr : stdout);
    });
    if (!open_from_options(session, o, o.scenario.isEmpty() ? "stairs-ahead" : o.scenario,
                           o.seed < 0 ? 1 : static_cast<std::uint64_t>(o.seed)))
        return 2;

    BenchProbe probe;
    probe.start(0, 0);
    int shown = 0;
    std::uint64_t telemetry = 0;
    pipeline::FrameResult last;
    std::map<std::string, int> actions;
    int mover_frames = 0, in_path_frames = 0;
    QObject::connect(&session.link(), &ui::RobotLink::telemetryReceived,
                     [&](const Telemetry&) { ++telemetry; });
    QObject::connect(&c, &ui::ConsoleController::frameReady, [&](const pipeline::FrameResult& r) {
        probe.sample(r.frame, r.captured, r.ms.total_ms);
        probe.recognition(r);
        ++actions[fusion::to_string(r.command.action)];
        if (!r.tracking.objects.empty()) ++mover_frames;
        if (std::any_of(r.movers.begin(), r.movers.end(), [](const auto& m) { return m.in_path; }))
            ++in_path_frames;
        last = r;
        ++shown;
        if (o.bench_s <= 0 && shown >= o.frames) QCoreApplication::quit();
    });
    QObject::connect(&c, &ui::ConsoleController::sourceEnded,
                     [] { QTimer::singleShot(100, [] { QCoreApplication::quit(); }); });
    if (o.bench_s > 0)
        QTimer::singleShot(static_cast<int>(o.bench_s * 1000), [] { QCoreApplication::quit(); });
    QCoreApplication::exec();

    const auto stats = c.stats();
    const auto link = session.link().status();
    c.stop();
    c.stopRecording();
    std::printf("summary: source %s, %d frames shown, %llu processed, %llu dropped\n",
                qPrintable(c.sourceSpec()), shown, static_cast<unsigned long long>(c.stats().frames),
                static_cast<unsigned long long>(stats.dropped));
    std::printf("  recognition %s%s\n", c.recognitionAvailable() ? "on" : "unavailable: ",
                c.recognitionAvailable() ? "" : qPrintable(c.recognitionError()));
    QString note;
    const fusion::Verdict v = ui::shown_verdict(last, &note);
    std::printf("  last frame %d: verdict %s%s, distance %s, %s; command %s\n", last.frame,
                fusion::to_string(v.cls), qPrintable(note), qPrintable(ui::distance_text(v.distance)),
                qPrintable(ui::geometry_text(v)), qPrintable(ui::command_text(last.command)));
    QStringList movers;
    for (std::size_t i = 0; i < last.tracking.objects.size(); ++i) movers << ui::mover_text(last, i);
    std::printf("  tracking %s: moving objects on %d of %d frames (in the path on %d); last frame %s\n",
                last.tracking_ran ? "on" : "off", mover_frames, shown, in_path_frames,
                movers.isEmpty() ? "none" : qPrintable(movers.join(", ")));
    std::printf("  commands over the run:");
    for (const auto& [a, n] : actions) std::printf(" %s=%d", a.c_str(), n);
    // A source of frames alone (a video, a camera, sim:...) has no robot behind it: say how to get one.
    const QString endpoint = !link.endpoint.isEmpty() ? link.endpoint
                             : !o.source.isEmpty()
                                 ? QStringLiteral(
                                       "no robot: --source gives frames only; --scenario runs the "
                                       "simulated robot, --serial / --tcp a real one")
                                 : QStringLiteral("no robot");
    std::printf(
        "\n  link %s (%s): %llu frames received, %llu lost, %llu CRC errors, %llu telemetry samples\n",
        qPrintable(link.state), qPrintable(endpoint), static_cast<unsigned long long>(link.received),
        static_cast<unsigned long long>(link.lost), static_cast<unsigned long long>(link.crc_errors),
        static_cast<unsigned long long>(telemetry));
    if (o.bench_s > 0 &&
        !probe.report(stats.frames, stats.dropped, o.bench_log, QStringLiteral("headless, no window")))
        return 2;
    session.link().close();
    return 0;
}

int run_window(ui::ConsoleSession& session, const ConsoleOptions& o) {
    std::unique_ptr<QSettings> settings =
        o.settings_file.isEmpty() ? std::make_unique<QSettings>()
                                  : std::make_unique<QSettings>(o.settings_file, QSettings::IniFormat);
    if (o.reset_settings) ui::ConsoleSettings::reset(*settings);
    ui::MainWindow window(session, *settings);
    window.show();
    const bool explicit_source = !o.replay.isEmpty() || !o.source.isEmpty() || !o.scenario.isEmpty() ||
                                 !o.serial.isEmpty() || !o.tcp.isEmpty() || o.no_robot || !o.record.isEmpty();
    if (explicit_source) {
        const auto s = window.currentSettings();
        open_from_options(session, o, o.scenario.isEmpty() ? s.scenario : o.scenario,
                          o.seed < 0 ? s.seed : static_cast<std::uint64_t>(o.seed));
    } else {
        window.start();
    }
    BenchProbe probe;
    if (o.bench_s > 0) {
        // Warm-up of one second, then the measured run.
        QTimer::singleShot(1000, [&] {
            const auto st = session.controller().stats();
            probe.start(st.frames, st.dropped);
            QObject::connect(window.cameraView(), &ui::CameraView::framePainted,
                             [&](int frame, std::chrono::steady_clock::time_point captured) {
                                 probe.sample(frame, captured, 0.0);
                             });
            QObject::connect(&session.controller(), &ui::ConsoleController::frameReady,
                             [&](const pipeline::FrameResult& r) { probe.recognition(r); });
        });
        QTimer::singleShot(static_cast<int>((o.bench_s + 1.0) * 1000), [&] { window.close(); });
    }
    if (!o.screenshot.isEmpty())
        QTimer::singleShot(static_cast<int>(o.screenshot_after_s * 1000), [&] {
            window.saveScreenshot(o.screenshot);
            window.close();
        });
    if (o.quit_after_s > 0)
        QTimer::singleShot(static_cast<int>(o.quit_after_s * 1000), [&] { window.close(); });
    const int rc = QCoreApplication::exec();
    if (o.bench_s > 0) {
        const auto st = session.controller().stats();
        if (!probe.report(st.frames, st.dropped, o.bench_log, QStringLiteral("window, overlays painted")))
            return 2;
    }
    return rc;
}

}  // namespace ers::console
