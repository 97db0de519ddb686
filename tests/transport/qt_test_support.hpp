#pragma once
// Helpers for the transport tests: one QCoreApplication, waiting on the event loop, running ers-robot-sim.

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QProcess>
#include <QThread>
#include <QTimer>
#include <algorithm>
#include <functional>
#include <string>

namespace ers::transport::testing {

inline QCoreApplication* app() {
    static int argc = 1;
    static char name[] = "test_transport";
    static char* argv[] = {name, nullptr};
    static QCoreApplication* instance =
        QCoreApplication::instance() ? nullptr : new QCoreApplication(argc, argv);
    (void)instance;
    return QCoreApplication::instance();
}

/// Runs the event loop until `done()` or `timeout_ms`; true when done.
inline bool wait_until(const std::function<bool()>& done, int timeout_ms) {
    app();
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > timeout_ms) return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QThread::msleep(2);
    }
    return true;
}

inline void spin(int ms) {
    wait_until([] { return false; }, ms);
}

/// Measures how late the event loop runs (the machine's load): the longest gap between 5 ms timer ticks,
/// beyond the 5 ms. Timing assertions add it as slack, so they test the link logic, not the scheduler.
class LoopLatency {
  public:
    LoopLatency() {
        timer_.setInterval(5);
        timer_.setTimerType(Qt::PreciseTimer);
        QObject::connect(&timer_, &QTimer::timeout, [this] {
            const qint64 now = clock_.elapsed();
            if (last_ >= 0) max_gap_ms_ = std::max(max_gap_ms_, now - last_ - 5);
            last_ = now;
        });
        clock_.start();
        timer_.start();
    }
    void reset() {
        max_gap_ms_ = 0;
        last_ = -1;
    }
    double max_gap_s() const { return static_cast<double>(max_gap_ms_) / 1000.0; }

  private:
    QTimer timer_;
    QElapsedTimer clock_;
    qint64 last_ = -1;
    qint64 max_gap_ms_ = 0;
};

inline QString robot_sim_binary() {
    return QString(ERS_TEST_BINARY_DIR) + "/bin/ers-robot-sim";
}

/// Starts ers-robot-sim with `args`; returns the endpoint it printed ("/dev/pts/5", "127.0.0.1:4321") or
/// empty on failure.
inline QString start_robot_sim(QProcess& process, const QStringList& args) {
    app();
    process.setProgram(robot_sim_binary());
    process.setArguments(args);
    process.setProcessChannelMode(QProcess::SeparateChannels);
    process.start();
    if (!process.waitForStarted(5000)) return {};
    QString line;
    wait_until(
        [&] {
            if (!process.canReadLine()) return process.state() == QProcess::NotRunning;
            line = QString::fromUtf8(process.readLine()).trimmed();
            return true;
        },
        10000);
    // "ers-robot-sim: pty /dev/pts/5"
    const QStringList parts = line.split(' ');
    return parts.size() == 3 ? parts[2] : QString();
}

}  // namespace ers::transport::testing
