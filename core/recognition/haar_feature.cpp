#include "recognition/haar_feature.hpp"

namespace ers::recognition {

const char* to_string(HaarKind k) {
    switch (k) {
        case HaarKind::EdgeHorizontal:
            return "edge-horizontal";
        case HaarKind::EdgeVertical:
            return "edge-vertical";
        case HaarKind::LineHorizontal:
            return "line-horizontal";
        case HaarKind::LineVertical:
            return "line-vertical";
        case HaarKind::CentreSurround:
            return "centre-surround";
        case HaarKind::Diagonal:
            return "diagonal";
    }
    return "?";
}

namespace {
// Cells across (nx) and down (ny) for each kind.
void cells(HaarKind k, int& nx, int& ny) {
    switch (k) {
        case HaarKind::EdgeHorizontal:
            nx = 2, ny = 1;
            return;  // left | right
        case HaarKind::EdgeVertical:
            nx = 1, ny = 2;
            return;  // top / bottom
        case HaarKind::LineHorizontal:
            nx = 3, ny = 1;
            return;
        case HaarKind::LineVertical:
            nx = 1, ny = 3;
            return;
        case HaarKind::CentreSurround:
            nx = 3, ny = 3;
            return;
        case HaarKind::Diagonal:
            nx = 2, ny = 2;
            return;
    }
    nx = ny = 1;
}
}  // namespace

HaarFeature make_haar_feature(HaarKind kind, int x, int y, int cw, int ch, cv::Size window) {
    HaarFeature f;
    f.kind = kind;
    int nx = 1, ny = 1;
    cells(kind, nx, ny);
    const cv::Rect whole(x, y, cw * nx, ch * ny);
    if (cw < 1 || ch < 1 || x < 0 || y < 0 || whole.x + whole.width > window.width ||
        whole.y + whole.height > window.height)
        return f;
    f.rects[0] = {whole, -1.f};
    switch (kind) {
        case HaarKind::EdgeHorizontal:
            f.rects[1] = {cv::Rect(x + cw, y, cw, ch), 2.f};
            f.count = 2;
            break;
        case HaarKind::EdgeVertical:
            f.rects[1] = {cv::Rect(x, y + ch, cw, ch), 2.f};
            f.count = 2;
            break;
        case HaarKind::LineHorizontal:
            f.rects[1] = {cv::Rect(x + cw, y, cw, ch), 3.f};
            f.count = 2;
            break;
        case HaarKind::LineVertical:
            f.rects[1] = {cv::Rect(x, y + ch, cw, ch), 3.f};
            f.count = 2;
            break;
        case HaarKind::CentreSurround:
            f.rects[1] = {cv::Rect(x + cw, y + ch, cw, ch), 9.f};
            f.count = 2;
            break;
        case HaarKind::Diagonal:
            f.rects[1] = {cv::Rect(x, y, cw, ch), 2.f};
            f.rects[2] = {cv::Rect(x + cw, y + ch, cw, ch), 2.f};
            f.count = 3;
            break;
    }
    return f;
}

std::vector<HaarFeature> enumerate_haar_features(cv::Size window, const HaarFeatureParams& p) {
    std::vector<HaarFeature> out;
    std::vector<HaarKind> kinds;
    if (p.edges) kinds.insert(kinds.end(), {HaarKind::EdgeHorizontal, HaarKind::EdgeVertical});
    if (p.lines) kinds.insert(kinds.end(), {HaarKind::LineHorizontal, HaarKind::LineVertical});
    if (p.centre_surround) kinds.push_back(HaarKind::CentreSurround);
    if (p.diagonal) kinds.push_back(HaarKind::Diagonal);
    const int step = std::max(1, p.position_step_px);
    const int min_cell = std::max(1, p.min_cell_px);
    for (HaarKind k : kinds) {
        int nx = 1, ny = 1;
        cells(k, nx, ny);
        for (int cw = min_cell; cw * nx <= window.width; ++cw)
            for (int ch = min_cell; ch * ny <= window.height; ++ch)
                for (int y = 0; y + ch * ny <= window.height; y += step)
                    for (int x = 0; x + cw * nx <= window.width; x += step)
                        out.push_back(make_haar_feature(k, x, y, cw, ch, window));
    }
    return out;
}

}  // namespace ers::recognition
