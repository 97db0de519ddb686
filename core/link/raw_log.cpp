#include "link/raw_log.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace ers::link {

Status RawLogWriter::open(const std::string& path) {
    std::lock_guard lock(mutex_);
    out_.close();
    out_.clear();
    out_.open(path, std::ios::out | std::ios::trunc);
    if (!out_) return Error{"cannot open the raw log for writing", path};
    out_ << "# ers raw link log: <t_s> <rx|tx> <hex bytes>\n";
    return {};
}

void RawLogWriter::close() {
    std::lock_guard lock(mutex_);
    out_.close();
}

bool RawLogWriter::is_open() const {
    std::lock_guard lock(mutex_);
    return out_.is_open();
}

void RawLogWriter::write(double t_s, Direction direction, std::span<const std::uint8_t> bytes) {
    if (bytes.empty()) return;
    std::string line = format_raw_log_line({t_s, direction, {bytes.begin(), bytes.end()}});
    std::lock_guard lock(mutex_);
    if (!out_.is_open()) return;
    out_ << line << '\n';
    if (t_s - last_flush_s_ >= 1.0 || t_s < last_flush_s_) {
        out_.flush();
        last_flush_s_ = t_s;
    }
}

std::string format_raw_log_line(const RawLogRecord& record) {
    static constexpr char kHex[] = "0123456789abcdef";
    char head[48];
    std::snprintf(head, sizeof head, "%.6f %s ", record.t_s, record.direction == Direction::Rx ? "rx" : "tx");
    std::string line(head);
    line.reserve(line.size() + 2 * record.bytes.size());
    for (std::uint8_t b : record.bytes) {
        line.push_back(kHex[b >> 4]);
        line.push_back(kHex[b & 0xF]);
    }
    return line;
}

namespace {
int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}
}  // namespace

Result<RawLogRecord> parse_raw_log_line(const std::string& line) {
    std::istringstream in(line);
    std::string t_text, dir, hex, extra;
    if (!(in >> t_text >> dir >> hex)) return Error{"expected '<t_s> <rx|tx> <hex>'", ""};
    if (in >> extra) return Error{"unexpected text after the hex bytes", ""};
    RawLogRecord r;
    char* end = nullptr;
    r.t_s = std::strtod(t_text.c_str(), &end);
    if (end == t_text.c_str() || *end != '\0') return Error{"bad time '" + t_text + "'", ""};
    if (dir == "rx") {
        r.direction = Direction::Rx;
    } else if (dir == "tx") {
        r.direction = Direction::Tx;
    } else {
        return Error{"direction must be rx or tx, not '" + dir + "'", ""};
    }
    if (hex.size() % 2 != 0) return Error{"odd number of hex digits", ""};
    r.bytes.reserve(hex.size() / 2);
    for (std::size_t i = 0; i < hex.size(); i += 2) {
        int hi = hex_value(hex[i]), lo = hex_value(hex[i + 1]);
        if (hi < 0 || lo < 0) return Error{"bad hex digit", ""};
        r.bytes.push_back(static_cast<std::uint8_t>(hi * 16 + lo));
    }
    return r;
}

Result<std::vector<RawLogRecord>> read_raw_log(const std::string& path) {
    std::ifstream in(path);
    if (!in) return Error{"cannot open the raw log", path};
    std::vector<RawLogRecord> records;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (line.empty() || line[0] == '#') continue;
        auto r = parse_raw_log_line(line);
        if (!r) return Error{r.error().message, path + ":" + std::to_string(number)};
        records.push_back(std::move(*r));
    }
    return records;
}

RawLogReplay replay_raw_log(const std::vector<RawLogRecord>& records, Direction direction) {
    RawLogReplay replay;
    FrameDecoder decoder;
    std::vector<DecodedFrame> frames;
    for (const auto& r : records) {
        if (r.direction != direction) continue;
        decoder.feed(r.bytes, r.t_s, frames);
        for (auto& f : frames) {
            replay.frames.push_back(std::move(f));
            replay.frame_times_s.push_back(r.t_s);
        }
    }
    replay.stats = decoder.stats();
    return replay;
}

Result<RawLogReplay> replay_raw_log(const std::string& path, Direction direction) {
    auto records = read_raw_log(path);
    if (!records) return records.error();
    return replay_raw_log(*records, direction);
}

}  // namespace ers::link
