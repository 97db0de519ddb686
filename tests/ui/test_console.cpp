// The operator console under QTest (issue 7's list): stage toggles reach the pipeline and the overlays; a
// stairs scenario lights the recognition panel; the pty link shows telemetry; the emergency stop reaches the
// simulated robot; settings survive a restart; a bad video is a message, not a crash; a recording replays;
// a robot walked into a wall says "(blocked)"; without a display the binary runs headless and says so.
// Runs with QT_QPA_PLATFORM=offscreen.
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>
#include <memory>

#include "camera_view.h"
#include "charts_panel.h"
#include "link_panel.h"
#include "log_panel.h"
#include "main_window.h"
#include "override_panel.h"
#include "pipeline/recording.hpp"
#include "recognition_panel.h"
#include "robot_service.hpp"
#include "tracking_panel.h"

using namespace ers;
using namespace ers::ui;

namespace {
constexpr int kTimeoutMs = 15000;

/// A window on its own INI file, so tests never touch the user's settings.
struct Console {
    /// Without `models` the recogniser is off (no bundle), which keeps the frame rate up for the tests that
    /// are not about recognition.
    explicit Console(const QString& ini, bool models = false)
        : settings(ini, QSettings::IniFormat), window(session, settings) {
        if (!models) {
            ControllerParams p;
            p.models_dir = "/nonexistent/ers-test-no-models";
            session.controller().setParams(p);
        }
        window.show();
        QObject::connect(&session.controller(), &ConsoleController::frameReady,
                         [this](const pipeline::FrameResult& r) {
                             last = r;
                             ++frames;
                         });
    }
    ~Console() {
        session.controller().stop();
        session.link().close();
    }
    /// Waits for `n` more frames.
    bool waitFrames(int n) {
        const int target = frames + n;
        QElapsedTimer t;
        t.start();
        while (frames < target && t.elapsed() < kTimeoutMs) QTest::qWait(10);
        return frames >= target;
    }
    ConsoleSession session;
    QSettings settings;
    MainWindow window;
    pipeline::FrameResult last;
    int frames = 0;
};
}  // namespace

class ConsoleTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { QVERIFY(tmp_.isValid()); }

    void togglesSwitchStagesAndOverlays() {
        Console c(tmp_.filePath("toggles.ini"));
        QVERIFY(c.session.openScenario("people-crossing", 1, /*connect_robot=*/false));
        QVERIFY(c.waitFrames(15));
        QVERIFY(c.last.tracking_ran);
        QVERIFY(c.window.cameraView()->drawnFlowVectors() > 0);

        QTest::mouseClick(c.window.trackingPanel()->trackingButton(), Qt::LeftButton);
        QVERIFY(!c.window.trackingPanel()->tracking());
        QVERIFY(!c.session.controller().trackingEnabled());
        QVERIFY(c.waitFrames(3));
        QVERIFY(!c.last.tracking_ran);
        QCOMPARE(c.window.cameraView()->drawnFlowVectors(), 0);
        QCOMPARE(c.window.cameraView()->drawnObjects(), 0);

        QTest::mouseClick(c.window.trackingPanel()->trackingButton(), Qt::LeftButton);
        QVERIFY(c.waitFrames(5));
        QVERIFY(c.last.tracking_ran);
        QVERIFY(c.window.cameraView()->drawnFlowVectors() > 0);

        // Recognition: when a bundle is there the switch stops the recogniser; without one it is disabled
        // with the reason shown.
        auto* rec = c.window.recognitionPanel()->recognitionButton();
        if (c.session.controller().recognitionAvailable()) {
            QTest::mouseClick(rec, Qt::LeftButton);
            QVERIFY(!c.session.controller().recognitionEnabled());
            QVERIFY(c.waitFrames(3));
            QVERIFY(!c.last.recognition.ran);
            QVERIFY(!c.window.cameraView()->drawnRoi());
        } else {
            QVERIFY(!rec->isEnabled());
            c.window.recognitionPanel()->setRecognition(true);
            c.session.controller().setRecognitionEnabled(false);
            QVERIFY(c.waitFrames(2));
            QVERIFY(!c.last.recognition.ran);
        }
    }

    void stairsScenarioDrivesRecognitionPanel() {
        Console c(tmp_.filePath("stairs.ini"), /*models=*/true);
        QVERIFY(c.session.openScenario("stairs-ahead", 1, false));
        if (!c.session.controller().recognitionAvailable())
            QSKIP(qPrintable("no obstacle model bundle yet: " + c.session.controller().recognitionError()));
        auto* panel = c.window.recognitionPanel();
        QTRY_VERIFY_WITH_TIMEOUT(panel->obstacleDetected() && panel->movable() &&
                                     panel->className().startsWith("stairs") && panel->distanceText() != "-",
                                 kTimeoutMs * 2);
        QVERIFY(panel->distanceText().contains(" m"));
    }

    void recognitionPanelStatesGeometryAndSd() {
        // One line in centimetres (a wrapped metre string was clipped by the next row), and the distance's
        // sd as the verdict states it (fusion's floor keeps it above "0.00").
        RecognitionPanel panel;
        pipeline::FrameResult r;
        r.verdict.cls = fusion::ObstacleClass::Stairs;
        r.verdict.climbable = true;
        r.verdict.distance.valid = true;
        r.verdict.distance.distance_m = 0.89;
        r.verdict.distance.sd_m = 0.012;
        r.verdict.geometry.riser_m = 0.025;
        r.verdict.geometry.tread_m = 0.19;
        r.verdict.geometry.steps = 4;
        panel.showResult(r);
        QCOMPARE(panel.geometryText(), QString("riser 2.5 cm, tread 19.0 cm, 4 steps"));
        QCOMPARE(panel.distanceText(), QString("0.89 \u00b1 0.01 m"));
        r.verdict.geometry.steps = 1;
        panel.showResult(r);
        QVERIFY(panel.geometryText().endsWith("1 step"));
    }

    void recognitionPanelSaysWhenTheDistanceIsOnlyPredicted() {
        // A distance with no sensor accepted this frame is the filter's dead reckoning: the panel says so
        // and names the sensors that were gated out, instead of a bare "-" beside a number.
        RecognitionPanel panel;
        pipeline::FrameResult r;
        r.verdict.cls = fusion::ObstacleClass::Wall;
        r.verdict.distance.valid = true;
        r.verdict.distance.distance_m = 2.24;
        r.verdict.distance.sd_m = 0.05;
        r.verdict.distance.used = static_cast<std::uint8_t>(fusion::DistanceSource::Camera) |
                                  static_cast<std::uint8_t>(fusion::DistanceSource::Ultrasonic);
        panel.showResult(r);
        QCOMPARE(panel.sourcesText(), QString("camera, ultrasonic"));
        r.verdict.distance.used = 0;
        r.verdict.distance.rejected = static_cast<std::uint8_t>(fusion::DistanceSource::Ultrasonic);
        r.verdict.distance.out_of_range = static_cast<std::uint8_t>(fusion::DistanceSource::Infrared);
        panel.showResult(r);
        QCOMPARE(panel.sourcesText(), QString("prediction; rejected: ultrasonic"));
        r.verdict.distance = fusion::FusedDistance{};
        panel.showResult(r);
        QCOMPARE(panel.sourcesText(), QString("-"));
    }

    void recognitionPanelNamesTheClimbInForce() {
        // Climbing a flight, the camera sees the landing's far wall and fusion's class turns "wall": the
        // panel still names the stairs being climbed, with the geometry sent, and what the camera sees.
        RecognitionPanel panel;
        pipeline::FrameResult r;
        r.verdict.cls = fusion::ObstacleClass::Wall;
        r.verdict.distance.valid = true;
        r.verdict.distance.distance_m = 0.1;
        r.verdict.distance.sd_m = 0.01;
        r.command.action = fusion::Action::ClimbStairs;
        r.command.riser_m = 0.035;
        r.command.tread_m = 0.105;
        r.command.steps = 3;
        panel.showResult(r);
        QCOMPARE(panel.className(), QString("stairs (climbing; camera sees wall)"));
        QCOMPARE(panel.geometryText(), QString("riser 3.5 cm, tread 10.5 cm, 3 steps"));
        QVERIFY(panel.movable());
        r.verdict.cls = fusion::ObstacleClass::Stairs;
        r.verdict.geometry.riser_m = 0.036;
        panel.showResult(r);
        QCOMPARE(panel.className(), QString("stairs (climbing)"));
        QVERIFY(panel.geometryText().startsWith("riser 3.6 cm"));  // the verdict's own, when it agrees
        r.command.manual = true;  // the operator drives: no claim about a climb
        r.verdict.cls = fusion::ObstacleClass::Wall;
        panel.showResult(r);
        QCOMPARE(panel.className(), QString("wall"));
        r.command = fusion::Command{};
        panel.showResult(r);
        QCOMPARE(panel.className(), QString("wall"));
    }

    void roiLabelNamesTheClimbInForce() {
        // The camera box on the landing's far wall stays "wall" (what the camera sees), and says what is
        // climbed, so a red plate alone does not read as an alarm while the robot is on the flight.
        pipeline::FrameResult r;
        r.verdict.cls = fusion::ObstacleClass::Wall;
        r.verdict.distance.valid = true;
        r.verdict.distance.distance_m = 1.25;
        QCOMPARE(roi_label(r, true), QString("wall 1.25 m"));
        QCOMPARE(roi_label(r, false), QString("wall"));
        r.command.action = fusion::Action::ClimbStairs;
        QCOMPARE(roi_label(r, true), QString("wall 1.25 m, climbing stairs"));
        r.verdict.cls = fusion::ObstacleClass::Stairs;  // the camera sees the flight climbed: nothing to add
        QCOMPARE(roi_label(r, true), QString("stairs 1.25 m"));
        r.verdict.cls = fusion::ObstacleClass::Wall;
        r.command.manual = true;  // the operator drives: no claim about a climb
        QCOMPARE(roi_label(r, true), QString("wall 1.25 m"));
        r.command = fusion::Command{};
        r.command.action = fusion::Action::ClimbSlope;
        r.recognition.age_frames = 4;
        QCOMPARE(roi_label(r, false), QString("wall (4 frames old), climbing slope"));
    }
    void ptyLinkShowsTelemetry() {
        Console c(tmp_.filePath("link.ini"));
        QVERIFY(c.session.openScenario("open-floor", 1, /*connect_robot=*/true));
        auto& link = c.session.link();
        QVERIFY(link.simulatedRobot() != nullptr);
        QVERIFY(link.status().endpoint.startsWith("/dev/pts/"));  // the real pseudo-terminal
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, QString("up"), kTimeoutMs);
        QTRY_VERIFY_WITH_TIMEOUT(c.window.linkPanel()->telemetryText() != "-", kTimeoutMs);
        QTRY_COMPARE_WITH_TIMEOUT(c.window.linkPanel()->stateText(), QString("up"), kTimeoutMs);
        QTRY_VERIFY_WITH_TIMEOUT(link.status().received > 5, kTimeoutMs);  // telemetry keeps flowing
        QCOMPARE(link.status().crc_errors, 0u);
        QVERIFY(c.window.statusLinkLabel()->text().contains("up"));
        // The robot's gyro, as the link brings it, reaches the ego-motion tracker and the panel says so.
        QTRY_VERIFY_WITH_TIMEOUT(c.last.gyro_prior, kTimeoutMs);
        QTRY_COMPARE_WITH_TIMEOUT(c.window.trackingPanel()->rotationText(), QString("gyro"), kTimeoutMs);
    }

    void emergencyStopReachesRobot() {
        Console c(tmp_.filePath("estop.ini"));
        QVERIFY(c.session.openScenario("open-floor", 1, true));
        auto& link = c.session.link();
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, QString("up"), kTimeoutMs);
        QCOMPARE(link.simulatedRobot()->status().emergency_stops, 0u);
        QTest::mouseClick(c.window.emergencyStopButton()->stopButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(link.simulatedRobot()->status().emergency_stops >= 1, kTimeoutMs);
        QTRY_VERIFY_WITH_TIMEOUT(link.simulatedRobot()->status().emergency_stopped, kTimeoutMs);
        QVERIFY(c.window.emergencyStopButton()->latched());
        // The decision obeys at once: the pipeline's command is stop.
        QVERIFY(c.waitFrames(2));
        QCOMPARE(c.last.command.action, fusion::Action::Stop);
        // Release clears it on the robot too.
        QTest::mouseClick(c.window.emergencyStopButton()->releaseButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!link.simulatedRobot()->status().emergency_stopped, kTimeoutMs);
    }

    void aBlockedRobotSaysSoInThePanelAndTheLog() {
        // A wall 0.45 m ahead; the operator drives and walks the robot into it.
        const QString yml = tmp_.filePath("wall-near.yml");
        {
            QFile f(yml);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Text));
            f.write(
                "base: open-floor\nscene:\n  walls:\n    - {centre: [0.5, 0.0], width_m: 2.0, height_m: 1.0, "
                "thickness_m: 0.1}\n");
        }
        Console c(tmp_.filePath("blocked.ini"));
        QVERIFY(c.session.openScenario(yml, 1, true));
        auto& link = c.session.link();
        QTRY_COMPARE_WITH_TIMEOUT(link.status().state, QString("up"), kTimeoutMs);
        QVERIFY(!c.window.linkPanel()->robotStateText().contains("blocked"));
        link.sendMode(true);
        link.sendManual(ManualAction::Walk);
        // 0.37 m at the gait's 0.12 m/s: the bump comes after about 3 s.
        QTRY_VERIFY_WITH_TIMEOUT(c.window.linkPanel()->robotStateText().contains("(blocked)"),
                                 2 * kTimeoutMs);
        QVERIFY(c.window.logPanel()->text().contains("Robot blocked"));
        QVERIFY(link.simulatedRobot()->status().step_count > 0);
    }

    void settingsSurviveRestart() {
        const QString ini = tmp_.filePath("restart.ini");
        {
            Console c(ini);
            QTest::mouseClick(c.window.trackingPanel()->trackingButton(), Qt::LeftButton);  // off
            c.window.trackingPanel()->showDistanceBox()->setChecked(false);
            c.window.trackingPanel()->setFeatures(450);
            c.window.trackingPanel()->setMethod(tracking::Method::Paper);
            LinkSettings s;
            s.kind = LinkSettings::Kind::Serial;
            s.port = "/dev/rfcomm7";
            s.baud = 57600;
            c.window.linkPanel()->setSettings(s);
            c.window.close();  // saves
        }
        {
            Console c(ini);
            QVERIFY(!c.window.trackingPanel()->tracking());
            QVERIFY(!c.window.trackingPanel()->showDistance());
            QCOMPARE(c.window.trackingPanel()->features(), 450);
            QCOMPARE(c.window.trackingPanel()->method(), tracking::Method::Paper);
            QCOMPARE(c.window.linkPanel()->settings().port, QString("/dev/rfcomm7"));
            QCOMPARE(c.window.linkPanel()->settings().baud, 57600);
            QVERIFY(!c.session.controller().trackingEnabled());
            c.window.resetToDefaults();
            QVERIFY(c.window.trackingPanel()->tracking());
            QCOMPARE(c.window.trackingPanel()->features(), 300);
            QCOMPARE(c.window.linkPanel()->settings().kind, LinkSettings::Kind::SimulatedRobot);
        }
    }

    void badVideoShowsMessageAndKeepsRunning() {
        Console c(tmp_.filePath("bad.ini"));
        const QString missing = tmp_.filePath("no-such-video.avi");
        QVERIFY(!c.session.openSource(missing));
        QVERIFY(c.window.logPanel()->lastError().contains(missing));
        QVERIFY(c.window.isVisible());
        // A corrupt file: bytes that are no video.
        const QString corrupt = tmp_.filePath("corrupt.avi");
        {
            QFile f(corrupt);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(QByteArray(4096, '\x5a'));
        }
        QVERIFY(!c.session.openSource(corrupt));
        QVERIFY(c.window.logPanel()->lastError().contains("corrupt.avi"));
        // A camera that cannot open.
        QVERIFY(!c.session.openSource("cam:57"));
        QVERIFY(c.window.logPanel()->lastError().contains("cam:57"));
        // The console still works.
        QVERIFY(c.session.openScenario("open-floor", 1, false));
        QVERIFY(c.waitFrames(3));
        // A port that does not exist: a message, no crash, nothing open.
        LinkSettings s;
        s.kind = LinkSettings::Kind::Serial;
        s.port = "/dev/ers-no-such-port";
        c.session.link().setAutoReconnect(false);
        QVERIFY(!c.session.link().open(s));
        QVERIFY(c.window.logPanel()->lastError().contains("/dev/ers-no-such-port"));
        QVERIFY(c.waitFrames(3));
    }

    void recordingIsReplayable() {
        Console c(tmp_.filePath("rec.ini"));
        QVERIFY(c.session.openScenario("open-floor", 1, false));
        QVERIFY(c.waitFrames(2));
        const QString dir = tmp_.filePath("recording");
        QVERIFY(c.session.controller().startRecording(dir));
        QVERIFY(c.waitFrames(10));
        QTest::mouseClick(c.window.emergencyStopButton()->stopButton(), Qt::LeftButton);
        QVERIFY(c.waitFrames(3));
        c.session.controller().stopRecording();
        auto rec = pipeline::load_recording(dir.toStdString());
        QVERIFY2(rec.ok(), rec ? "" : rec.error().what().c_str());
        QVERIFY(rec->complete);
        QVERIFY(rec->counts["frame"] >= 10);
        QVERIFY(rec->counts["operator"] >= 1);
        QCOMPARE(QString::fromStdString(rec->header.source), QString("sim:open-floor,seed=1"));
        // And the console replays it (its video through the pipeline).
        const int before = c.frames;
        QVERIFY(c.session.openRecording(dir));
        QVERIFY(c.waitFrames(5));
        QVERIFY(c.frames > before);
        QVERIFY(c.session.controller().sourceSpec().endsWith("video.avi"));
    }

    void labelPlatesKeepClearOfTheCounterAndOfEachOther() {
        // A box at the top of the frame: its plate would sit at y = 0, over the frame counter.
        const QRectF counter(6, 4, 90, 12);
        std::vector<QRectF> taken{counter};
        const QRectF first = place_label(taken, QRectF(10, 0, 60, 14));
        QVERIFY(!first.intersects(counter));
        QCOMPARE(first.left(), 10.0);  // moved down only
        QVERIFY(first.top() >= counter.bottom());
        // Two parts of one person: the second plate stacks under the first.
        const QRectF second = place_label(taken, QRectF(30, 0, 60, 14));
        QVERIFY(!second.intersects(first) && !second.intersects(counter));
        // A plate with room stays where it was asked.
        QCOMPARE(place_label(taken, QRectF(200, 100, 40, 14)), QRectF(200, 100, 40, 14));
        QCOMPARE(taken.size(), std::size_t{4});
        // A box at the frame's right edge (a person walking out of view): its plate stays in the picture.
        const QRectF frame(0, 0, 320, 240);
        const QRectF edge = place_label(taken, QRectF(300, 150, 60, 14), frame);
        QCOMPARE(edge.right(), 320.0);
        QCOMPARE(edge.top(), 150.0);
        QCOMPARE(place_label(taken, QRectF(-5, 200, 40, 14), frame).left(), 0.0);
    }

    void trackingPanelPlacesMoversOnTheFloor() {
        pipeline::FrameResult r;
        r.tracking_ran = true;
        for (int id : {3, 7, 9}) {
            tracking::TrackedObject o;
            o.id = id;
            r.tracking.objects.push_back(o);
        }
        fusion::MoverOnFloor near, cut, sky;
        near.distance_m = 0.84;
        near.in_path = true;
        cut.distance_m = 1.9;
        cut.cut_off = true;  // its foot is below the frame: nearer than that
        r.movers = {near, cut, sky};
        QCOMPARE(mover_text(r, 0), QString("#3 0.84 m in path"));
        QCOMPARE(mover_text(r, 1), QString::fromUtf8("#7 \u2264 1.90 m"));
        QCOMPARE(mover_text(r, 2), QString("#9"));         // not standing on the floor ahead
        QCOMPARE(mover_text(r, 1, false), QString("#7"));  // "Show distance" off in the camera view
        r.movers.clear();                                  // a replay without fusion's placement
        QCOMPARE(mover_text(r, 0), QString("#3"));

        r.movers = {near, cut, sky};
        TrackingPanel panel;
        panel.showResult(r);
        auto* row = panel.findChild<QLabel*>("movingObjects");
        QVERIFY(row);
        QCOMPARE(row->text(), QString::fromUtf8("3  (#3 0.84 m in path, #7 \u2264 1.90 m, #9)"));
    }

    void chartsTimeAxisFollowsTheFramesNotOneSpike() {
        ChartsPanel charts;
        charts.show();
        // 10 s of ~10 ms frames, the first one 223 ms (the models' load): the axis must show the 10 ms
        // frames, and the title the clipped spike.
        for (int i = 0; i < 300; ++i) {
            pipeline::FrameResult r;
            r.t = i / 30.0;
            r.ms.track_ms = 1.0;
            r.ms.recognize_ms = 4.0 + (i % 7);
            r.ms.fuse_ms = 0.1;
            r.ms.total_ms = i == 0 ? 223.0 : 6.0 + (i % 7);
            charts.addFrame(r);
        }
        QTRY_VERIFY_WITH_TIMEOUT(charts.timingAxisTop() > 0.0, 3000);
        QVERIFY2(charts.timingAxisTop() >= 12.0 && charts.timingAxisTop() <= 30.0,
                 qPrintable(QString::number(charts.timingAxisTop())));
        QVERIFY2(charts.timingTitle().contains("peak 223 ms"), qPrintable(charts.timingTitle()));

        // A window with no spike: every frame on the scale, the plain title.
        ChartsPanel steady;
        steady.show();
        for (int i = 0; i < 60; ++i) {
            pipeline::FrameResult r;
            r.t = i / 30.0;
            r.ms.total_ms = 40.0 + (i % 3);
            steady.addFrame(r);
        }
        QTRY_VERIFY_WITH_TIMEOUT(steady.timingAxisTop() > 0.0, 3000);
        QVERIFY(steady.timingAxisTop() >= 42.0);
        QCOMPARE(steady.timingTitle(), QString("Per-stage time"));
    }

    void headlessWithoutDisplaySaysSo() {
        QProcess p;
        const QProcessEnvironment env = without_display();
        p.setProcessEnvironment(env);
        p.start(ERS_TEST_BINARY_DIR "/bin/ers-console", {"--frames", "20", "--scenario", "open-floor",
                                                         "--models", "/nonexistent/ers-test-no-models"});
        QVERIFY(p.waitForFinished(30000));
        const QString out = QString::fromLocal8Bit(p.readAllStandardOutput());
        QCOMPARE(p.exitCode(), 0);
        QVERIFY2(out.contains("headless"), qPrintable(out));
        QVERIFY2(out.contains("20 frames shown"), qPrintable(out));
        QVERIFY2(out.contains("/dev/pts/"), qPrintable(out));  // the robot over a real pty

        QProcess bad;
        bad.setProcessEnvironment(env);
        bad.start(ERS_TEST_BINARY_DIR "/bin/ers-console", {"--source", "/nonexistent/video.avi"});
        QVERIFY(bad.waitForFinished(30000));
        QCOMPARE(bad.exitCode(), 2);
        QVERIFY(QString::fromLocal8Bit(bad.readAllStandardError()).contains("/nonexistent/video.avi"));
    }

    // A --source of frames has no robot behind it: the summary says so and names the options that give one.
    void headlessSourceSaysThereIsNoRobot() {
        QProcess p;
        const QProcessEnvironment env = without_display();
        p.setProcessEnvironment(env);
        p.start(ERS_TEST_BINARY_DIR "/bin/ers-console",
                {"--frames", "10", "--source", "sim:open-floor,seed=3", "--models",
                 "/nonexistent/ers-test-no-models"});
        QVERIFY(p.waitForFinished(30000));
        const QString out = QString::fromLocal8Bit(p.readAllStandardOutput());
        QCOMPARE(p.exitCode(), 0);
        QVERIFY2(out.contains("10 frames shown"), qPrintable(out));
        QVERIFY2(out.contains("link closed (no robot: --source gives frames only; --scenario"),
                 qPrintable(out));
    }

  private:
    // The console's environment with no display of any kind: it must run headless.
    static QProcessEnvironment without_display() {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove("DISPLAY");
        env.remove("WAYLAND_DISPLAY");
        env.remove("QT_QPA_PLATFORM");
        return env;
    }

    QTemporaryDir tmp_;
};

QTEST_MAIN(ConsoleTest)
#include "test_console.moc"
