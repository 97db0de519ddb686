#pragma once
// A timestamped log of every raw byte a link received and sent, and its replay through the same
// FrameDecoder (docs/protocol.md, section "Raw log"). One text line per chunk as the port delivered it:
//   <seconds, 6 decimals> <rx|tx> <hex bytes, lower case, no separators>
//   RawLogWriter log;  log.open("link.rawlog");  log.write(now_s, Direction::Rx, bytes);
//   auto replay = replay_raw_log("link.rawlog", Direction::Rx);  // frames + decoder counters

#include <cstdint>
#include <fstream>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "link/frame_decoder.hpp"

namespace ers::link {

enum class Direction : std::uint8_t { Rx, Tx };

struct RawLogRecord {
    double t_s = 0.0;  // seconds on the writer's clock
    Direction direction = Direction::Rx;
    std::vector<std::uint8_t> bytes;
};

/// Thread-safe: write() may be called from the reading and the writing thread at once.
class RawLogWriter {
  public:
    /// Opens (truncates) `path`. Error names the path.
    Status open(const std::string& path);
    void close();
    bool is_open() const;
    /// Appends one record; flushes at least once a second of log time so a killed process loses little.
    void write(double t_s, Direction direction, std::span<const std::uint8_t> bytes);

  private:
    mutable std::mutex mutex_;
    std::ofstream out_;
    double last_flush_s_ = -1e300;
};

/// Parses one line (no newline). Error says what is wrong with it.
Result<RawLogRecord> parse_raw_log_line(const std::string& line);
std::string format_raw_log_line(const RawLogRecord& record);

/// Every record of a log. Errors name the file and line ("link.rawlog:12: bad hex").
Result<std::vector<RawLogRecord>> read_raw_log(const std::string& path);

struct RawLogReplay {
    std::vector<DecodedFrame> frames;
    std::vector<double> frame_times_s;  // time of the chunk that completed each frame
    DecoderStats stats;
};

/// Feeds the records of one direction, in order, through a fresh FrameDecoder.
RawLogReplay replay_raw_log(const std::vector<RawLogRecord>& records, Direction direction);
Result<RawLogReplay> replay_raw_log(const std::string& path, Direction direction);

}  // namespace ers::link
