#pragma once
// The robot end of the link as a POSIX byte channel: a pseudo-terminal pair (openpty; the host opens the
// slave, as it would a Bluetooth /dev/rfcomm0), a real serial device (termios, 8N1) or a TCP listener on
// 127.0.0.1. Non-blocking; bytes only, no protocol. Used by RobotService (robot_service.hpp).
//   auto ch = open_pty_channel("");  if (!ch) { std::cerr << ch.error().what(); return 2; }
//   std::cout << (*ch)->endpoint() << "\n";   // "/dev/pts/5"
//
// Thread-safety: none; one thread (the service loop) uses a channel.

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "common/result.hpp"

namespace ers::robot_sim {

class ByteChannel {
  public:
    virtual ~ByteChannel() = default;
    /// Where the host connects: the pty slave path, the device path, or "127.0.0.1:PORT".
    virtual std::string endpoint() const = 0;
    /// Waits up to `timeout_ms` for input (accepting a TCP client meanwhile); true when read() has bytes.
    virtual bool wait_readable(int timeout_ms) = 0;
    /// Reads what is there without blocking, at most `out.size()` bytes; 0 when nothing.
    virtual std::size_t read(std::span<std::uint8_t> out) = 0;
    /// Writes without blocking. Bytes the OS cannot take now (no reader, full buffer) are dropped and
    /// counted: a radio link drops too, and the protocol copes.
    virtual void write(std::span<const std::uint8_t> bytes) = 0;
    /// A host is attached (TCP client connected; always true for a pty or device).
    virtual bool peer_attached() const = 0;
    std::uint64_t dropped_bytes() const { return dropped_bytes_; }

  protected:
    std::uint64_t dropped_bytes_ = 0;
};

/// A new pseudo-terminal pair in raw mode. `symlink_path` (optional) is made a symlink to the slave, replaced
/// if it exists, so a host can reconnect under the same name after the simulator restarts.
Result<std::unique_ptr<ByteChannel>> open_pty_channel(const std::string& symlink_path = "");
/// An existing serial device at `baud` (9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600), 8N1.
/// Errors name the device ("no such device", "permission denied", "unsupported baud rate").
Result<std::unique_ptr<ByteChannel>> open_serial_channel(const std::string& device, int baud);
/// Listens on 127.0.0.1:`port` (0 = any free port; endpoint() tells which) for one host at a time.
Result<std::unique_ptr<ByteChannel>> open_tcp_channel(int port);

/// The termios speed for a baud rate, or false when unsupported.
bool is_supported_baud(int baud);

}  // namespace ers::robot_sim
