#pragma once
// Serial ports a robot may be on: what QSerialPortInfo lists plus Bluetooth RFCOMM (/dev/rfcomm*) and USB
// serial adapters (/dev/ttyUSB*, /dev/ttyACM*), and how a vanished port is found again under a new name
// (an adapter re-plugged as ttyUSB1, an rfcomm re-bound as rfcomm1).
//   QStringList ports = availablePorts();
//   QString again = findReplacementPort("/dev/ttyUSB0", ports);  // "/dev/ttyUSB1" or empty

#include <QString>
#include <QStringList>

namespace ers::transport {

/// Full device paths, sorted, without duplicates.
QStringList availablePorts();
/// The device family of a path: "/dev/ttyUSB", "/dev/ttyACM", "/dev/rfcomm", or empty for any other.
QString portFamily(const QString& device);
/// A port in `available` of the same family as `lost` (not `lost` itself), preferring the lowest number;
/// empty when the family is unknown or none is there. Pure: testable without hardware.
QString findReplacementPort(const QString& lost, const QStringList& available);

}  // namespace ers::transport
