// `ers eval view-band` (session 22, issue 4): where the aligned view's band finder (obstacle_band /
// obstacle_columns, recognition/aligned_view.hpp) puts the obstacle against the truth's box, on the TRUE
// context square and on the first cascade detection on the truth grown as the view rule grows it
// (view_region). A measurement, no training: per stream and pooled per class and seed, the band's top /
// bottom and the columns' left / right error in pixels (signed mean, median of the absolute). Optionally it
// dumps the view's resampled band images (PNG, magnified) and writes one row a frame (the errors and a cue:
// the band rows' brightness ripple) for offline distributions.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "command.hpp"
#include "options.hpp"
#include "pipeline/sim_camera_view.hpp"
#include "recognition/aligned_view.hpp"
#include "recognition/obstacle_evidence.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "recognition/training_samples.hpp"
#include "sim/robot.hpp"
#include "sim/scenario.hpp"

namespace {

using namespace ers;
using recognition::ObstacleClass;

using recognition::overlap_of_smaller;

std::vector<long long> ll_list(const std::string& s) {
    std::vector<long long> out;
    std::stringstream in(s);
    std::string tok;
    while (std::getline(in, tok, ','))
        if (!tok.empty()) out.push_back(std::stoll(tok));
    return out;
}

const char* texture_name(sim::TextureKind k) {
    static const char* n[] = {"flat",     "bricks",  "tiles", "wood", "carpet",
                              "concrete", "plaster", "noise", "image"};
    return n[static_cast<int>(k)];
}

// The band (padded as the view pads it) and the view's rectangle, as aligned_view_vector cuts them.
struct Cut {
    cv::Rect band, cols, view;
};

Cut cut_of(const cv::Mat& grey, const cv::Rect& box, double pad, const recognition::ColumnSearch& search) {
    const cv::Rect b = box & cv::Rect(0, 0, grey.cols, grey.rows);
    Cut c;
    c.band = recognition::obstacle_band(grey, b);
    c.cols = recognition::obstacle_columns(grey, b, c.band, search);
    const int p = static_cast<int>(std::lround(pad * c.band.height));
    c.view = cv::Rect(c.cols.x, c.band.y - p, c.cols.width, c.band.height + 2 * p) & b;
    return c;
}

// Brightness ripple of a rectangle's rows: over its central 60 % of columns the per-row mean, minus that
// profile smoothed over a quarter of the rows; the residual's RMS over the profile's own spread. A flight's
// risers and treads face the light differently (stripes a few px high); a ramp's rows change slowly.
double row_ripple(const cv::Mat& grey, const cv::Rect& r0) {
    const cv::Rect r = r0 & cv::Rect(0, 0, grey.cols, grey.rows);
    if (r.height < 8 || r.width < 8) return 0.0;
    const int c0 = r.x + r.width / 5, c1 = r.x + r.width - r.width / 5;
    std::vector<double> m(static_cast<std::size_t>(r.height));
    for (int y = 0; y < r.height; ++y) {
        const uchar* p = grey.ptr<uchar>(r.y + y);
        double s = 0;
        for (int x = c0; x < c1; ++x) s += p[x];
        m[static_cast<std::size_t>(y)] = s / std::max(1, c1 - c0);
    }
    const int h = std::max(2, r.height / 8);
    double res2 = 0, mu = 0, var = 0;
    for (double v : m) mu += v;
    mu /= static_cast<double>(m.size());
    for (int y = 0; y < r.height; ++y) {
        double s = 0;
        int n = 0;
        for (int d = -h; d <= h; ++d)
            if (y + d >= 0 && y + d < r.height) s += m[static_cast<std::size_t>(y + d)], ++n;
        const double e = m[static_cast<std::size_t>(y)] - s / n;
        res2 += e * e;
        var += (m[static_cast<std::size_t>(y)] - mu) * (m[static_cast<std::size_t>(y)] - mu);
    }
    return std::sqrt(res2 / r.height) / (std::sqrt(var / r.height) + 1.0);
}

// The same on the view's rectangle resampled as the view resamples it: does the resampling keep the cue?
double resampled_jaggedness(const cv::Mat& grey, const cv::Rect& r, cv::Size size) {
    if (r.width < 2 || r.height < 2) return -1.0;
    cv::Mat v;
    const bool shrink = r.width >= size.width && r.height >= size.height;
    cv::resize(grey(r), v, size, 0, 0, shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
    return recognition::side_jaggedness(v, cv::Rect(0, 0, size.width, size.height));
}

cv::Mat magnified(const cv::Mat& grey, const cv::Rect& r, cv::Size size, int scale) {
    cv::Mat v, big, bgr;
    const bool shrink = r.width >= size.width && r.height >= size.height;
    cv::resize(grey(r), v, size, 0, 0, shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
    cv::resize(v, big, cv::Size(size.width * scale, size.height * scale), 0, 0, cv::INTER_NEAREST);
    cv::cvtColor(big, bgr, cv::COLOR_GRAY2BGR);
    return bgr;
}

// One panel row: the box (overlays: truth green, band red, columns / view blue) at 192 px high, the view
// resampled to 64 x 24 (x8) and to 192 x 64 (x3).
cv::Mat panel_row(const cv::Mat& grey, const cv::Rect& box0, const Cut& c, const cv::Rect& roi) {
    const cv::Rect box = box0 & cv::Rect(0, 0, grey.cols, grey.rows);
    cv::Mat crop;
    cv::cvtColor(grey(box), crop, cv::COLOR_GRAY2BGR);
    const double s = 192.0 / box.height;
    cv::resize(crop, crop, cv::Size(std::max(1, static_cast<int>(box.width * s)), 192), 0, 0,
               cv::INTER_NEAREST);
    auto draw = [&](const cv::Rect& r, cv::Scalar col) {
        const cv::Rect q(static_cast<int>((r.x - box.x) * s), static_cast<int>((r.y - box.y) * s),
                         static_cast<int>(r.width * s), static_cast<int>(r.height * s));
        cv::rectangle(crop, q, col, 1);
    };
    draw(roi, {0, 255, 0});
    draw(c.band, {0, 0, 255});
    draw(c.view, {255, 128, 0});
    cv::Mat a = magnified(grey, c.view, {64, 24}, 8), b = magnified(grey, c.view, {192, 64}, 3);
    cv::Mat row(192, crop.cols + a.cols + b.cols + 8, CV_8UC3, cv::Scalar(40, 40, 40));
    crop.copyTo(row(cv::Rect(0, 0, crop.cols, 192)));
    a.copyTo(row(cv::Rect(crop.cols + 4, 0, a.cols, a.rows)));
    b.copyTo(row(cv::Rect(crop.cols + a.cols + 8, 0, b.cols, b.rows)));
    return row;
}

struct Acc {
    std::vector<double> top, bottom, left, right;
    int n = 0;
    void add(const Cut& c, const cv::Rect& roi) {
        ++n;
        top.push_back(c.band.y - roi.y);
        bottom.push_back((c.band.y + c.band.height) - (roi.y + roi.height));
        left.push_back(c.cols.x - roi.x);
        right.push_back((c.cols.x + c.cols.width) - (roi.x + roi.width));
    }
    void append(const Acc& o) {
        n += o.n;
        top.insert(top.end(), o.top.begin(), o.top.end());
        bottom.insert(bottom.end(), o.bottom.begin(), o.bottom.end());
        left.insert(left.end(), o.left.begin(), o.left.end());
        right.insert(right.end(), o.right.begin(), o.right.end());
    }
    static std::string stat(std::vector<double> v) {
        if (v.empty()) return "-";
        double mean = 0;
        for (double x : v) mean += x;
        mean /= static_cast<double>(v.size());
        for (double& x : v) x = std::abs(x);
        std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
        char b[64];
        std::snprintf(b, sizeof b, "%+.1f / %.1f", mean, v[v.size() / 2]);
        return b;
    }
    std::string line() const {
        return std::to_string(n) + " | " + stat(top) + " | " + stat(bottom) + " | " + stat(left) + " | " +
               stat(right);
    }
};

int run_eval_view_band(const std::vector<std::string>& args) {
    cli::Options opts("ers eval view-band",
                      "Session 22: the aligned view's band / columns against the truth's box, on the true "
                      "context square and on the first cascade detection grown by --region; errors in px "
                      "(signed mean / median of |error|: band top, band bottom, columns left, right).");
    auto& models = opts.add_string("models", "", "bundle whose cascade gives the detections", true);
    auto& seeds = opts.add_string("seeds", "1,2,3,4", "stream seeds");
    auto& streams = opts.add_int("streams", 10, "streams per class and seed");
    auto& frames = opts.add_int("frames", 60, "frames per stream");
    auto& region = opts.add_string("region", "0.3,0.15,0.35", "D,U,S: the detection grown as view_region");
    auto& pad = opts.add_double("pad", 0.15, "the view's band padding (AlignedViewSpec::pad)");
    auto& dump = opts.add_string("dump", "", "directory for PNG panels of --dump-streams");
    auto& dump_streams = opts.add_string("dump-streams", "", "stream seeds (e.g. 900004200) to dump");
    auto& dump_every = opts.add_int("dump-every", 15, "dump every N-th frame of those streams");
    auto& frames_csv =
        opts.add_string("frames-csv", "", "one row a frame: errors, row ripple and side jaggedness");
    auto& share = opts.add_double("share", 0.3, "session 23: the columns' share of the peak (ColumnSearch)");
    auto& bridge = opts.add_double("bridge", 0.0, "session 23: gaps bridged, fraction of the band's width");
    auto& profile = opts.add_string("profile", "", "session 23: stream seeds whose column scores to print");
    if (int rc = opts.parse(args); rc >= 0) return rc;
    recognition::ColumnSearch search;
    search.share = share;
    search.bridge = bridge;
    std::set<long long> to_profile;
    for (long long s : ll_list(profile)) to_profile.insert(s);
    double g[3] = {0, 0, 0};
    if (std::sscanf(region.c_str(), "%lf,%lf,%lf", &g[0], &g[1], &g[2]) != 3) {
        std::cerr << "ers eval view-band: --region wants D,U,S\n";
        return 2;
    }
    auto rec = recognition::ObstacleRecognizer::load(models);
    if (!rec) {
        std::cerr << "ers eval view-band: cannot load " << models << "\n";
        return 2;
    }
    cv::setNumThreads(1);
    std::set<long long> to_dump;
    for (long long s : ll_list(dump_streams)) to_dump.insert(s);
    if (!dump.empty()) std::filesystem::create_directories(dump.c_str());
    std::ofstream csv;
    if (!frames_csv.empty()) {
        csv.open(frames_csv.c_str());
        csv << "stream,class,look,frame,roi_y,roi_h,roi_x,roi_w,box,top,bottom,left,right,ripple_truth,"
               "ripple_view,jag_truth,jag_view,jag_view64,jag_view192,cjag_truth,cjag_view\n";
    }
    std::cout << "| stream | look | box | frames | band top | band bottom | columns left | columns right |\n"
                 "|---|---|---|---|---|---|---|---|\n";
    const char* scen[] = {"slope-ahead", "stairs-ahead"};
    const ObstacleClass cls[] = {ObstacleClass::Slope, ObstacleClass::Stairs};
    Acc pooled[2][2];
    for (long long seed : ll_list(seeds)) {
        Acc per_seed[2][2];
        for (int c = 0; c < 2; ++c)
            for (int i = 0; i < streams; ++i) {
                const auto s = static_cast<std::uint64_t>(900000000ll + seed * 1000ll + (c + 1) * 100 + i);
                auto sc = sim::load_scenario(scen[c], s);
                if (!sc) continue;
                char look[160] = "";
                const auto& sn = sc->scene;
                if (c == 1 && !sn.stairs.empty()) {
                    const auto& st = sn.stairs[0];
                    std::snprintf(look, sizeof look, "%s/%s on %s, %d x %.1f cm",
                                  texture_name(st.tread_material.texture),
                                  texture_name(st.riser_material.texture), texture_name(sn.floor.texture),
                                  st.steps, 100 * st.riser_m);
                } else if (c == 0 && !sn.slopes.empty()) {
                    const auto& sl = sn.slopes[0];
                    std::snprintf(look, sizeof look, "%s on %s, %.1f deg", texture_name(sl.material.texture),
                                  texture_name(sn.floor.texture), sl.angle_deg);
                }
                sim::SimulatedRobot robot(std::move(*sc), {320, 240}, s);
                pipeline::SimCameraView cams(robot);
                Acc acc[2];
                for (int k = 0; k < frames; ++k) {
                    auto fr = robot.next_frame();
                    if (fr.truth.obstacle.cls != cls[c]) continue;
                    const auto& t = fr.truth.obstacle.roi;
                    const cv::Rect roi(t[0], t[1], t[2], t[3]);
                    if (roi.area() <= 0) continue;
                    cv::Mat grey;
                    cv::cvtColor(fr.image, grey, cv::COLOR_BGR2GRAY);
                    cv::Rect boxes[2] = {recognition::context_square(roi, grey.size()), cv::Rect()};
                    for (const auto& d : rec->detect(grey, cams.at(fr.truth.t)))
                        if (overlap_of_smaller(d.box, roi) >= 0.5) {
                            boxes[1] = recognition::view_region(d.box, grey.size(), g[0], g[1], g[2]);
                            break;
                        }
                    cv::Mat rows[2];
                    for (int b = 0; b < 2; ++b) {
                        if (boxes[b].area() <= 0) continue;
                        const Cut cut = cut_of(grey, boxes[b], pad, search);
                        if (to_profile.count(static_cast<long long>(s))) {
                            const cv::Rect bb = boxes[b] & cv::Rect(0, 0, grey.cols, grey.rows);
                            std::cerr << s << " f" << k << (b ? " cascade" : " true") << " band x "
                                      << cut.band.x << " truth " << roi.x << "-" << roi.x + roi.width
                                      << " cols " << cut.cols.x << "-" << cut.cols.x + cut.cols.width << ":";
                            for (double v : recognition::obstacle_column_scores(grey, bb, cut.band))
                                std::cerr << " " << static_cast<int>(std::lround(10 * v));
                            std::cerr << "\n";
                        }
                        acc[b].add(cut, roi);
                        if (csv.is_open())
                            csv << s << "," << (c ? "stairs" : "slope") << ",\"" << look << "\"," << k << ","
                                << roi.y << "," << roi.height << "," << roi.x << "," << roi.width << ","
                                << (b ? "cascade" : "true") << "," << acc[b].top.back() << ","
                                << acc[b].bottom.back() << "," << acc[b].left.back() << ","
                                << acc[b].right.back() << "," << row_ripple(grey, roi) << ","
                                << row_ripple(grey, cut.view) << ","
                                << recognition::side_jaggedness(grey, roi) << ","
                                << recognition::side_jaggedness(grey, cut.view) << ","
                                << resampled_jaggedness(grey, cut.view, {64, 24}) << ","
                                << resampled_jaggedness(grey, cut.view, {192, 64}) << ","
                                << recognition::side_jaggedness(grey, roi, recognition::SideFit::Consensus)
                                << ","
                                << recognition::side_jaggedness(grey, cut.view,
                                                                recognition::SideFit::Consensus)
                                << "\n";
                        if (!dump.empty() && to_dump.count(static_cast<long long>(s)) &&
                            k % std::max(1, static_cast<int>(dump_every)) == 0)
                            rows[b] = panel_row(grey, boxes[b], cut, roi);
                    }
                    if (!rows[0].empty()) {
                        cv::Mat out = rows[0];
                        if (!rows[1].empty()) {
                            const int w = std::max(out.cols, rows[1].cols);
                            cv::Mat both(192 * 2 + 6, w, CV_8UC3, cv::Scalar(0, 0, 0));
                            out.copyTo(both(cv::Rect(0, 0, out.cols, 192)));
                            rows[1].copyTo(both(cv::Rect(0, 198, rows[1].cols, 192)));
                            out = both;
                        }
                        cv::imwrite((std::filesystem::path(dump.c_str()) /
                                     (std::to_string(s) + "-f" + std::to_string(k) + ".png"))
                                        .string(),
                                    out);
                    }
                }
                for (int b = 0; b < 2; ++b) {
                    std::cout << "| " << s << " | " << look << " | " << (b ? "cascade grown" : "true square")
                              << " | " << acc[b].line() << " |\n";
                    per_seed[c][b].append(acc[b]);
                }
            }
        for (int c = 0; c < 2; ++c)
            for (int b = 0; b < 2; ++b) {
                std::cout << "| seed " << seed << " " << scen[c] << " | | "
                          << (b ? "cascade grown" : "true square") << " | " << per_seed[c][b].line()
                          << " |\n";
                pooled[c][b].append(per_seed[c][b]);
            }
    }
    for (int c = 0; c < 2; ++c)
        for (int b = 0; b < 2; ++b)
            std::cout << "| pooled " << scen[c] << " | | " << (b ? "cascade grown" : "true square") << " | "
                      << pooled[c][b].line() << " |\n";
    return 0;
}

}  // namespace

ERS_COMMAND(eval_view_band, "eval view-band",
            "session 22: the aligned view's band / columns against the truth's box (px errors, PNG dumps)",
            run_eval_view_band);
