#include "recognition/frame_cache.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>

namespace ers::recognition {

namespace {
constexpr const char* kMagic = "ers-train-frames-1";
constexpr std::int32_t kMaxSide = 1 << 14;  // larger than any frame ERS draws; guards a corrupt header

std::int32_t read_i32(std::istream& in) {
    std::int32_t v = 0;
    in.read(reinterpret_cast<char*>(&v), sizeof v);
    return v;
}
void write_i32(std::ostream& out, std::int32_t v) {
    out.write(reinterpret_cast<const char*>(&v), sizeof v);
}

// The file's frames, or false when it is not a whole file of this key.
bool read_frames(const std::filesystem::path& path, const std::string& key,
                 std::vector<LabelledFrame>& frames) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    const std::string magic(kMagic);
    std::string m(magic.size(), '\0');
    in.read(m.data(), static_cast<std::streamsize>(m.size()));
    const std::int32_t key_n = read_i32(in);
    if (!in || m != magic || key_n != static_cast<std::int32_t>(key.size())) return false;
    std::string k(key.size(), '\0');
    in.read(k.data(), static_cast<std::streamsize>(k.size()));
    const std::int32_t n = read_i32(in);
    if (!in || k != key || n < 0) return false;
    frames.clear();
    frames.resize(static_cast<std::size_t>(n));
    for (auto& f : frames) {
        const std::int32_t cls = read_i32(in);
        f.roi.x = read_i32(in);
        f.roi.y = read_i32(in);
        f.roi.width = read_i32(in);
        f.roi.height = read_i32(in);
        const std::int32_t rows = read_i32(in), cols = read_i32(in), type = read_i32(in);
        if (!in || cls < 0 || cls > static_cast<std::int32_t>(ObstacleClass::Slope) || rows < 0 || cols < 0 ||
            rows > kMaxSide || cols > kMaxSide || (type != CV_8UC1 && type != CV_8UC3))
            return false;
        f.cls = static_cast<ObstacleClass>(cls);
        if (rows > 0 && cols > 0) {
            f.image.create(rows, cols, type);
            in.read(reinterpret_cast<char*>(f.image.data),
                    static_cast<std::streamsize>(f.image.total() * f.image.elemSize()));
        }
        if (!in) return false;
    }
    in.peek();
    return in.eof();  // nothing after the last frame
}

bool write_frames(const std::filesystem::path& path, const std::string& key,
                  const std::vector<LabelledFrame>& frames) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    const std::string magic(kMagic);
    out.write(magic.data(), static_cast<std::streamsize>(magic.size()));
    write_i32(out, static_cast<std::int32_t>(key.size()));
    out.write(key.data(), static_cast<std::streamsize>(key.size()));
    write_i32(out, static_cast<std::int32_t>(frames.size()));
    for (const auto& f : frames) {
        write_i32(out, static_cast<std::int32_t>(f.cls));
        write_i32(out, f.roi.x);
        write_i32(out, f.roi.y);
        write_i32(out, f.roi.width);
        write_i32(out, f.roi.height);
        const cv::Mat img = f.image.isContinuous() ? f.image : f.image.clone();
        write_i32(out, img.rows);
        write_i32(out, img.cols);
        write_i32(out, img.empty() ? CV_8UC1 : img.type());
        if (!img.empty())
            out.write(reinterpret_cast<const char*>(img.data),
                      static_cast<std::streamsize>(img.total() * img.elemSize()));
    }
    out.flush();
    return static_cast<bool>(out);
}
}  // namespace

std::vector<LabelledFrame> cached_frames(const std::filesystem::path& dir, const std::string& key,
                                         const std::function<std::vector<LabelledFrame>()>& make,
                                         std::ostream* log) {
    if (dir.empty()) return make();
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the key names the file; the key inside decides
    for (unsigned char c : key) h = (h ^ c) * 1099511628211ull;
    char name[40];
    std::snprintf(name, sizeof name, "%016llx.frames", static_cast<unsigned long long>(h));
    const std::filesystem::path path = dir / name;
    std::vector<LabelledFrame> frames;
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) {
        if (read_frames(path, key, frames)) {
            if (log) *log << "data cache: read " << frames.size() << " frames from " << path.string() << "\n";
            return frames;
        }
        if (log) *log << "data cache: " << path.string() << " unreadable or of another key; drawing anew\n";
    }
    frames = make();
    std::filesystem::create_directories(dir, ec);
    const std::filesystem::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
    if (!write_frames(tmp, key, frames)) {
        std::filesystem::remove(tmp, ec);
        if (log) *log << "data cache: cannot write " << tmp.string() << "\n";
        return frames;
    }
    std::filesystem::rename(tmp, path, ec);
    if (log) {
        if (ec)
            *log << "data cache: cannot rename " << tmp.string() << ": " << ec.message() << "\n";
        else
            *log << "data cache: wrote " << frames.size() << " frames to " << path.string() << "\n";
    }
    if (ec) std::filesystem::remove(tmp, ec);
    return frames;
}

}  // namespace ers::recognition
