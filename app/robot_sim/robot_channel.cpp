#include "robot_channel.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <pty.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ers::robot_sim {
namespace {

std::string errno_text() {
    return std::strerror(errno);
}

void set_nonblocking(int fd) {
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
}

speed_t baud_to_speed(int baud) {
    switch (baud) {
        case 9600:
            return B9600;
        case 19200:
            return B19200;
        case 38400:
            return B38400;
        case 57600:
            return B57600;
        case 115200:
            return B115200;
        case 230400:
            return B230400;
        case 460800:
            return B460800;
        case 921600:
            return B921600;
        default:
            return B0;
    }
}

bool wait_fd(int fd, int timeout_ms) {
    pollfd p{fd, POLLIN, 0};
    int n = ::poll(&p, 1, timeout_ms);
    return n > 0 && (p.revents & (POLLIN | POLLHUP | POLLERR));
}

/// A file descriptor we read and write (pty master, serial device).
class FdChannel : public ByteChannel {
  public:
    FdChannel(int fd, int keep_fd, std::string endpoint, std::string symlink)
        : fd_(fd), keep_fd_(keep_fd), endpoint_(std::move(endpoint)), symlink_(std::move(symlink)) {}
    ~FdChannel() override {
        if (!symlink_.empty()) ::unlink(symlink_.c_str());
        if (keep_fd_ >= 0) ::close(keep_fd_);
        ::close(fd_);
    }
    std::string endpoint() const override { return endpoint_; }
    bool wait_readable(int timeout_ms) override { return wait_fd(fd_, timeout_ms); }
    std::size_t read(std::span<std::uint8_t> out) override {
        ssize_t n = ::read(fd_, out.data(), out.size());
        return n > 0 ? static_cast<std::size_t>(n) : 0;
    }
    void write(std::span<const std::uint8_t> bytes) override {
        std::size_t done = 0;
        while (done < bytes.size()) {
            ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
            if (n <= 0) break;
            done += static_cast<std::size_t>(n);
        }
        dropped_bytes_ += bytes.size() - done;
    }
    bool peer_attached() const override { return true; }

  private:
    int fd_;
    int keep_fd_;  // the pty slave, held open so the master never reads EIO while no host is attached
    std::string endpoint_;
    std::string symlink_;
};

class TcpChannel : public ByteChannel {
  public:
    TcpChannel(int listen_fd, int port) : listen_fd_(listen_fd), port_(port) {}
    ~TcpChannel() override {
        if (client_fd_ >= 0) ::close(client_fd_);
        ::close(listen_fd_);
    }
    std::string endpoint() const override { return "127.0.0.1:" + std::to_string(port_); }
    bool wait_readable(int timeout_ms) override {
        pollfd p[2] = {{listen_fd_, POLLIN, 0}, {client_fd_, POLLIN, 0}};
        int n = ::poll(p, client_fd_ >= 0 ? 2 : 1, timeout_ms);
        if (n <= 0) return false;
        if (p[0].revents & POLLIN) {
            int c = ::accept(listen_fd_, nullptr, nullptr);
            if (c >= 0) {
                if (client_fd_ >= 0) ::close(client_fd_);  // a new host replaces the old one
                client_fd_ = c;
                set_nonblocking(client_fd_);
                int one = 1;
                ::setsockopt(client_fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
            }
        }
        return client_fd_ >= 0 && (p[1].revents & (POLLIN | POLLHUP | POLLERR));
    }
    std::size_t read(std::span<std::uint8_t> out) override {
        if (client_fd_ < 0) return 0;
        ssize_t n = ::recv(client_fd_, out.data(), out.size(), 0);
        if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
            ::close(client_fd_);  // the host went away
            client_fd_ = -1;
            return 0;
        }
        return n > 0 ? static_cast<std::size_t>(n) : 0;
    }
    void write(std::span<const std::uint8_t> bytes) override {
        if (client_fd_ < 0) {
            dropped_bytes_ += bytes.size();
            return;
        }
        ssize_t n = ::send(client_fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
        std::size_t done = n > 0 ? static_cast<std::size_t>(n) : 0;
        dropped_bytes_ += bytes.size() - done;
    }
    bool peer_attached() const override { return client_fd_ >= 0; }

  private:
    int listen_fd_;
    int port_;
    int client_fd_ = -1;
};

}  // namespace

bool is_supported_baud(int baud) {
    return baud_to_speed(baud) != B0;
}

Result<std::unique_ptr<ByteChannel>> open_pty_channel(const std::string& symlink_path) {
    int master = -1, slave = -1;
    char name[256] = {0};
    if (::openpty(&master, &slave, name, nullptr, nullptr) != 0) {
        return Error{"openpty failed: " + errno_text(), "pty"};
    }
    termios tio{};
    ::tcgetattr(slave, &tio);
    ::cfmakeraw(&tio);
    ::cfsetispeed(&tio, B115200);
    ::cfsetospeed(&tio, B115200);
    ::tcsetattr(slave, TCSANOW, &tio);
    set_nonblocking(master);
    ::fcntl(master, F_SETFD, FD_CLOEXEC);
    ::fcntl(slave, F_SETFD, FD_CLOEXEC);
    if (!symlink_path.empty()) {
        ::unlink(symlink_path.c_str());
        if (::symlink(name, symlink_path.c_str()) != 0) {
            std::string why = errno_text();
            ::close(master);
            ::close(slave);
            return Error{"cannot create the symlink to " + std::string(name) + ": " + why, symlink_path};
        }
    }
    return std::unique_ptr<ByteChannel>(new FdChannel(master, slave, name, symlink_path));
}

Result<std::unique_ptr<ByteChannel>> open_serial_channel(const std::string& device, int baud) {
    if (!is_supported_baud(baud)) {
        return Error{"unsupported baud rate " + std::to_string(baud) +
                         " (9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600)",
                     device};
    }
    struct stat st {};
    if (::stat(device.c_str(), &st) != 0) return Error{"no such device: " + errno_text(), device};
    if (!S_ISCHR(st.st_mode)) return Error{"not a character device (a serial port)", device};
    int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return Error{"cannot open: " + errno_text(), device};
    termios tio{};
    if (::tcgetattr(fd, &tio) != 0) {
        ::close(fd);
        return Error{"not a terminal device: " + errno_text(), device};
    }
    ::cfmakeraw(&tio);
    tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS | CSIZE);
    tio.c_cflag |= CS8 | CLOCAL | CREAD;
    ::cfsetispeed(&tio, baud_to_speed(baud));
    ::cfsetospeed(&tio, baud_to_speed(baud));
    if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
        std::string why = errno_text();
        ::close(fd);
        return Error{"cannot apply 8N1 at " + std::to_string(baud) + ": " + why, device};
    }
    return std::unique_ptr<ByteChannel>(new FdChannel(fd, -1, device, ""));
}

Result<std::unique_ptr<ByteChannel>> open_tcp_channel(int port) {
    const std::string where = "127.0.0.1:" + std::to_string(port);
    if (port < 0 || port > 65535) return Error{"port must be 0-65535", where};
    int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return Error{"socket failed: " + errno_text(), where};
    int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(fd, 1) != 0) {
        std::string why = errno_text();
        ::close(fd);
        return Error{"cannot listen: " + why, where};
    }
    socklen_t len = sizeof addr;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
    set_nonblocking(fd);
    return std::unique_ptr<ByteChannel>(new TcpChannel(fd, ntohs(addr.sin_port)));
}

}  // namespace ers::robot_sim
