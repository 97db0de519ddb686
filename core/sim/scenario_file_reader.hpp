#pragma once
// Field-by-field reading of scenario files (cv::FileStorage nodes) with errors that name the field
// ("scene.stairs[0].riser_m: expected a number > 0"); used by scenario_file.cpp only.
//   detail::ScenarioReader r(dir);  r.number(node, "scene.stairs[0]", "riser_m", stairs.riser_m,
//   detail::kPositive);

#include <cmath>
#include <fstream>
#include <limits>
#include <opencv2/core.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace ers::sim::detail {

inline constexpr double kDeg = M_PI / 180.0;
inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct Range {
    double lo = -kInf, hi = kInf;
    bool lo_open = false;
    std::string text() const {
        std::ostringstream s;
        if (lo == -kInf && hi == kInf) return "a number";
        if (hi == kInf) {
            s << "a number " << (lo_open ? "> " : ">= ") << lo;
        } else {
            s << "a number in " << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
        }
        return s.str();
    }
    bool ok(double v) const { return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi; }
};
inline const Range kAny{};
inline const Range kPositive{0, kInf, true};
inline const Range kNonNegative{0, kInf, false};
inline const Range kFraction{0, 1, false};

class ScenarioReader {
  public:
    explicit ScenarioReader(std::string dir) : dir_(std::move(dir)) {}
    bool failed() const { return error_.has_value(); }
    const std::string& error() const { return *error_; }

    void fail(const std::string& path, const std::string& message) {
        if (!error_) error_ = path + ": " + message;
    }

    /// Checks that `map` is a mapping whose keys are all in `known`.
    bool map(const cv::FileNode& node, const std::string& path, const std::set<std::string>& known) {
        if (!node.isMap()) {
            fail(path, "expected a mapping of fields");
            return false;
        }
        for (const std::string& k : node.keys()) {
            if (known.count(k)) continue;
            std::string list;
            for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
            fail(join(path, k), "unknown field (known here: " + list + ")");
            return false;
        }
        return true;
    }

    static std::string join(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }

    void number(const cv::FileNode& m, const std::string& path, const std::string& key, double& out,
                const Range& range = kAny, double scale = 1.0) {
        const cv::FileNode n = m[key];
        if (n.empty() || n.isNone()) return;
        if (!n.isInt() && !n.isReal()) return fail(join(path, key), "expected " + range.text());
        const double v = static_cast<double>(n);
        if (!range.ok(v)) return fail(join(path, key), "expected " + range.text());
        out = v * scale;
    }
    void number(const cv::FileNode& m, const std::string& path, const std::string& key, float& out,
                const Range& range = kAny) {
        double v = out;
        number(m, path, key, v, range);
        out = static_cast<float>(v);
    }
    void integer(const cv::FileNode& m, const std::string& path, const std::string& key, int& out, int lo,
                 int hi) {
        const cv::FileNode n = m[key];
        if (n.empty() || n.isNone()) return;
        const std::string want = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        if (!n.isInt()) return fail(join(path, key), "expected " + want);
        const int v = static_cast<int>(n);
        if (v < lo || v > hi) return fail(join(path, key), "expected " + want);
        out = v;
    }
    void boolean(const cv::FileNode& m, const std::string& path, const std::string& key, bool& out) {
        const cv::FileNode n = m[key];
        if (n.empty() || n.isNone()) return;
        if (n.isInt()) {
            const int v = static_cast<int>(n);
            if (v == 0 || v == 1) {
                out = v == 1;
                return;
            }
        } else if (n.isString()) {
            const std::string s = static_cast<std::string>(n);
            if (s == "true" || s == "on" || s == "yes") return void(out = true);
            if (s == "false" || s == "off" || s == "no") return void(out = false);
        }
        fail(join(path, key), "expected true or false");
    }
    void string(const cv::FileNode& m, const std::string& path, const std::string& key, std::string& out) {
        const cv::FileNode n = m[key];
        if (n.empty() || n.isNone()) return;
        if (!n.isString()) return fail(join(path, key), "expected a string");
        out = static_cast<std::string>(n);
    }
    /// A fixed-length list of numbers.
    bool vec(const cv::FileNode& m, const std::string& path, const std::string& key, double* out, int count,
             const Range& range = kAny) {
        const cv::FileNode n = m[key];
        if (n.empty() || n.isNone()) return false;
        const std::string want = "a list of " + std::to_string(count) + " numbers";
        if (!n.isSeq() || static_cast<int>(n.size()) != count) {
            fail(join(path, key), "expected " + want);
            return false;
        }
        for (int i = 0; i < count; ++i) {
            const cv::FileNode e = n[i];
            if ((!e.isInt() && !e.isReal()) || !range.ok(static_cast<double>(e))) {
                fail(join(path, key) + "[" + std::to_string(i) + "]", "expected " + range.text());
                return false;
            }
            out[i] = static_cast<double>(e);
        }
        return true;
    }
    void xy(const cv::FileNode& m, const std::string& path, const std::string& key, Eigen::Vector2d& out) {
        double v[2];
        if (vec(m, path, key, v, 2)) out = {v[0], v[1]};
    }
    void angle(const cv::FileNode& m, const std::string& path, const std::string& key, double& out_rad) {
        double deg = out_rad / kDeg;
        number(m, path, key, deg);
        out_rad = deg * kDeg;
    }
    /// Colour given as [r, g, b] in [0, 1]; stored BGR.
    void colour(const cv::FileNode& m, const std::string& path, const std::string& key, cv::Vec3f& bgr) {
        double v[3];
        if (vec(m, path, key, v, 3, kFraction))
            bgr = {static_cast<float>(v[2]), static_cast<float>(v[1]), static_cast<float>(v[0])};
    }

    void material(const cv::FileNode& parent, const std::string& parent_path, const std::string& key,
                  Material& out) {
        const cv::FileNode n = parent[key];
        if (n.empty() || n.isNone()) return;
        const std::string path = join(parent_path, key);
        if (!map(n, path, {"texture", "colour", "second_colour", "scale_m", "contrast", "image", "seed"}))
            return;
        if (!n["texture"].empty()) {
            static const std::vector<std::pair<std::string, TextureKind>> kinds{
                {"flat", TextureKind::Flat},       {"bricks", TextureKind::Bricks},
                {"tiles", TextureKind::Tiles},     {"wood", TextureKind::Wood},
                {"carpet", TextureKind::Carpet},   {"concrete", TextureKind::Concrete},
                {"plaster", TextureKind::Plaster}, {"noise", TextureKind::Noise},
                {"image", TextureKind::Image}};
            std::string name;
            string(n, path, "texture", name);
            bool found = false;
            for (const auto& [k, v] : kinds)
                if (k == name) out.texture = v, found = true;
            if (!found && !failed())
                fail(join(path, "texture"),
                     "expected one of flat, bricks, tiles, wood, carpet, concrete, plaster, "
                     "noise, image");
        }
        colour(n, path, "colour", out.colour);
        colour(n, path, "second_colour", out.second_colour);
        number(n, path, "scale_m", out.scale_m, kPositive);
        number(n, path, "contrast", out.contrast, kFraction);
        if (!n["image"].empty()) {
            string(n, path, "image", out.image_path);
            if (!out.image_path.empty() && out.image_path[0] != '/' && !dir_.empty())
                out.image_path = dir_ + "/" + out.image_path;
            out.texture = TextureKind::Image;
            if (!failed() && !std::ifstream(out.image_path).good())
                fail(join(path, "image"), "cannot read image file " + out.image_path);
        }
        double seed = out.seed;
        number(n, path, "seed", seed, Range{0, 4294967295.0, false});
        out.seed = static_cast<std::uint32_t>(seed);
    }

    /// A list of items; `each` reads one.
    template <typename T, typename Fn>
    void list(const cv::FileNode& parent, const std::string& parent_path, const std::string& key,
              std::vector<T>& out, Fn each) {
        const cv::FileNode n = parent[key];
        if (n.empty() || n.isNone()) return;
        const std::string path = join(parent_path, key);
        if (!n.isSeq()) return fail(path, "expected a list");
        out.clear();
        for (int i = 0; i < static_cast<int>(n.size()) && !failed(); ++i) {
            T item{};
            each(n[i], path + "[" + std::to_string(i) + "]", item);
            out.push_back(item);
        }
    }

  private:
    std::string dir_;
    std::optional<std::string> error_;
};

}  // namespace ers::sim::detail
