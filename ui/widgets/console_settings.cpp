#include "console_settings.h"

namespace ers::ui {

ConsoleSettings ConsoleSettings::load(QSettings& q) {
    ConsoleSettings s;
    const ConsoleSettings d;
    s.scenario = q.value("source/scenario", d.scenario).toString();
    s.seed = q.value("source/seed", static_cast<qulonglong>(d.seed)).toULongLong();
    s.last_video = q.value("source/last_video", d.last_video).toString();
    s.tracking = q.value("tracking/on", d.tracking).toBool();
    s.show_distance = q.value("tracking/show_distance", d.show_distance).toBool();
    s.method = q.value("tracking/method", "egomotion").toString() == "paper" ? tracking::Method::Paper
                                                                             : tracking::Method::EgoMotion;
    s.features = std::clamp(q.value("tracking/features", d.features).toInt(), 20, 2000);
    s.recognition = q.value("recognition/on", d.recognition).toBool();
    const int kind = q.value("link/kind", static_cast<int>(d.link.kind)).toInt();
    s.link.kind = (kind >= 0 && kind <= 2) ? static_cast<LinkSettings::Kind>(kind) : d.link.kind;
    s.link.port = q.value("link/port", d.link.port).toString();
    s.link.baud = q.value("link/baud", d.link.baud).toInt();
    s.link.host = q.value("link/host", d.link.host).toString();
    s.link.tcp_port = q.value("link/tcp_port", d.link.tcp_port).toInt();
    s.auto_connect = q.value("link/auto_connect", d.auto_connect).toBool();
    s.record_dir = q.value("recording/dir", d.record_dir).toString();
    s.geometry = q.value("window/geometry").toByteArray();
    s.window_state = q.value("window/state").toByteArray();
    s.link.scenario = s.scenario;
    s.link.seed = s.seed;
    return s;
}

void ConsoleSettings::save(QSettings& q) const {
    q.setValue("source/scenario", scenario);
    q.setValue("source/seed", static_cast<qulonglong>(seed));
    q.setValue("source/last_video", last_video);
    q.setValue("tracking/on", tracking);
    q.setValue("tracking/show_distance", show_distance);
    q.setValue("tracking/method", QString::fromLatin1(tracking::to_string(method)));
    q.setValue("tracking/features", features);
    q.setValue("recognition/on", recognition);
    q.setValue("link/kind", static_cast<int>(link.kind));
    q.setValue("link/port", link.port);
    q.setValue("link/baud", link.baud);
    q.setValue("link/host", link.host);
    q.setValue("link/tcp_port", link.tcp_port);
    q.setValue("link/auto_connect", auto_connect);
    q.setValue("recording/dir", record_dir);
    q.setValue("window/geometry", geometry);
    q.setValue("window/state", window_state);
    q.sync();
}

void ConsoleSettings::reset(QSettings& q) {
    q.clear();
    q.sync();
}

}  // namespace ers::ui
