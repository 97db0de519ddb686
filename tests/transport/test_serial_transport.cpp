// Serial transport pieces that need no robot: settings, port families, a device that does not exist.
#include <gtest/gtest.h>

#include <pty.h>
#include <termios.h>
#include <unistd.h>
#include <QTemporaryDir>

#include "qt_test_support.hpp"
#include "transport/port_discovery.hpp"
#include "transport/robot_link.hpp"
#include "transport/serial_transport.hpp"

namespace ers::transport {
namespace {

TEST(PortDiscovery, FindsARenamedUsbOrRfcommPortOfTheSameFamily) {
    const QStringList ports = {"/dev/pts/3", "/dev/rfcomm1", "/dev/ttyACM0", "/dev/ttyUSB3", "/dev/ttyUSB1"};
    EXPECT_EQ(findReplacementPort("/dev/ttyUSB0", ports), "/dev/ttyUSB1");
    EXPECT_EQ(findReplacementPort("/dev/rfcomm0", ports), "/dev/rfcomm1");
    EXPECT_EQ(findReplacementPort("/dev/ttyACM0", ports), "");  // only itself
    EXPECT_EQ(findReplacementPort("/dev/pts/2", ports), "");    // a pty has no family to follow
    EXPECT_EQ(portFamily("/dev/ttyUSB12"), "/dev/ttyUSB");
    EXPECT_EQ(portFamily("/dev/ttyS0"), "");
}

TEST(SerialSettings, ValidatesBaudAndDevice) {
    EXPECT_FALSE(SerialSettings{}.validate().isEmpty());  // no device
    SerialSettings s{.device = "/dev/ttyUSB0", .baud = 115200};
    EXPECT_TRUE(s.validate().isEmpty());
    for (int baud : {9600, 921600}) {
        s.baud = baud;
        EXPECT_TRUE(s.validate().isEmpty()) << baud;
    }
    s.baud = 1234;
    EXPECT_TRUE(s.validate().contains("1234"));
}

TEST(SerialSettings, AreRememberedInQSettings) {
    testing::app();
    QTemporaryDir dir;
    const QString ini = dir.filePath("ers.ini");
    SerialSettings s{.device = "/dev/rfcomm0", .baud = 57600, .auto_reconnect = false};
    {
        QSettings q(ini, QSettings::IniFormat);
        s.save(q);
    }
    QSettings q(ini, QSettings::IniFormat);
    EXPECT_EQ(SerialSettings::load(q), s);
    TcpSettings t{.host = "10.0.0.2", .port = 6000};
    t.save(q);
    EXPECT_EQ(TcpSettings::load(q), t);
}

TEST(SerialTransport, ADeviceThatDoesNotExistIsAClearError) {
    testing::app();
    RobotLink link;
    QStringList errors;
    QObject::connect(&link, &RobotLink::errorOccurred, [&](const QString& e) { errors << e; });
    EXPECT_FALSE(link.connectSerial({.device = "/dev/ttyERS_no_such_port", .auto_reconnect = false}));
    ASSERT_FALSE(errors.isEmpty());
    EXPECT_TRUE(errors.first().contains("/dev/ttyERS_no_such_port")) << errors.first().toStdString();
    EXPECT_TRUE(errors.first().contains("no such device")) << errors.first().toStdString();
    EXPECT_FALSE(link.transportOpen());
}

TEST(SerialTransport, InvalidBaudIsRefusedBeforeOpening) {
    testing::app();
    SerialTransport port({.device = "/dev/null", .baud = 12345});
    QString error;
    QObject::connect(&port, &Transport::errorOccurred, [&](const QString& e) { error = e; });
    EXPECT_FALSE(port.open());
    EXPECT_TRUE(error.contains("12345"));
}

TEST(SerialTransport, AppliesBaudAnd8N1ToTheDevice) {
    testing::app();
    int master = -1, slave = -1;
    char name[256] = {0};
    ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
    ::close(slave);
    for (int baud : {9600, 57600, 921600}) {
        SerialTransport port({.device = name, .baud = baud, .auto_reconnect = false});
        ASSERT_TRUE(port.open()) << name;
        // A pty's master reads back the line settings the slave was given.
        termios tio{};
        ASSERT_EQ(::tcgetattr(master, &tio), 0);
        const speed_t expected = baud == 9600 ? B9600 : baud == 57600 ? B57600 : B921600;
        EXPECT_EQ(::cfgetospeed(&tio), expected) << baud;
        EXPECT_EQ(tio.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
        EXPECT_EQ(tio.c_cflag & PARENB, 0u);
        EXPECT_EQ(tio.c_cflag & CSTOPB, 0u);
        EXPECT_EQ(tio.c_cflag & CRTSCTS, 0u);
        EXPECT_EQ(port.settings().baud, baud);
        EXPECT_TRUE(port.endpoint().contains(QString::number(baud)));
        port.close();
    }
    ::close(master);
}

TEST(RobotSim, ADeviceThatDoesNotExistExitsWithStatus2) {
    testing::app();
    QProcess p;
    p.start(testing::robot_sim_binary(), {"--device", "/dev/ttyERS_no_such_port", "--baud", "115200"});
    ASSERT_TRUE(p.waitForFinished(10000));
    EXPECT_EQ(p.exitCode(), 2);
    const QString err = QString::fromUtf8(p.readAllStandardError());
    EXPECT_TRUE(err.contains("/dev/ttyERS_no_such_port")) << err.toStdString();
    EXPECT_TRUE(err.contains("no such device")) << err.toStdString();
}

TEST(RobotSim, BadOptionsExitWithStatus2) {
    testing::app();
    for (QStringList args : {QStringList{"--baud", "1234"}, QStringList{"--scenario", "no-such-scenario"},
                             QStringList{"--frobnicate"}}) {
        QProcess p;
        p.start(testing::robot_sim_binary(), args);
        ASSERT_TRUE(p.waitForFinished(10000));
        EXPECT_EQ(p.exitCode(), 2) << args.join(' ').toStdString();
    }
}

}  // namespace
}  // namespace ers::transport
