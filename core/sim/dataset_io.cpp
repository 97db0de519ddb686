// Writing and reading a data set directory (sim/dataset.hpp): PNG frames and crops plus labels.jsonl.
#include <atomic>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "common/json.hpp"
#include "sim/dataset.hpp"

namespace ers::sim {

namespace {
namespace fs = std::filesystem;

std::string numbered(int i) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%06d.png", i);
    return buf;
}

std::string crop_dir(ObstacleClass c) {
    return c == ObstacleClass::None ? "negative" : to_string(c);
}

std::string frame_file(int i) {
    return "frames/" + numbered(i);
}
std::string crop_file(const DatasetCrop& c, int i) {
    return "crops/" + crop_dir(c.cls) + "/" + numbered(i);
}
}  // namespace

Status write_dataset(const Dataset& d, const std::string& dir) {
    std::error_code ec;
    for (const char* sub : {"frames", "crops/wall", "crops/slope", "crops/stairs", "crops/negative"})
        fs::create_directories(fs::path(dir) / sub, ec);
    if (ec) return Error{"cannot create directory: " + ec.message(), dir};
    const std::string labels_path = (fs::path(dir) / "labels.jsonl").string();
    std::ofstream labels(labels_path);
    if (!labels) return Error{"cannot write", labels_path};
    Json head = Json::object();
    head["kind"] = "dataset";
    head["window"] = d.window;
    head["frames"] = static_cast<unsigned long>(d.frames.size());
    head["crops"] = static_cast<unsigned long>(d.crops.size());
    labels << head.dump() << "\n";
    for (std::size_t i = 0; i < d.frames.size(); ++i) {
        const DatasetFrame& f = d.frames[i];
        Json j = Json::object();
        j["kind"] = "frame";
        j["index"] = static_cast<unsigned long>(i);
        j["file"] = frame_file(static_cast<int>(i));
        j["class"] = to_string(f.cls);
        j["roi"] = f.cls == ObstacleClass::None ? Json()
                                                : Json::array({f.roi.x, f.roi.y, f.roi.width, f.roi.height});
        j["obstacle"] = to_json(f.truth);
        labels << j.dump() << "\n";
    }
    for (std::size_t i = 0; i < d.crops.size(); ++i) {
        const DatasetCrop& c = d.crops[i];
        Json j = Json::object();
        j["kind"] = "crop";
        j["index"] = static_cast<unsigned long>(i);
        j["file"] = crop_file(c, static_cast<int>(i));
        j["class"] = c.cls == ObstacleClass::None ? "negative" : to_string(c.cls);
        j["frame"] = c.frame;
        labels << j.dump() << "\n";
    }
    labels.close();
    if (!labels) return Error{"write failed", labels_path};

    // PNG encoding dominates: spread it over the cores.
    const std::size_t total = d.frames.size() + d.crops.size();
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    const std::vector<int> png{cv::IMWRITE_PNG_COMPRESSION, 1};
    auto worker = [&] {
        for (std::size_t i = next++; i < total; i = next++) {
            bool ok;
            if (i < d.frames.size())
                ok = cv::imwrite((fs::path(dir) / frame_file(static_cast<int>(i))).string(),
                                 d.frames[i].image, png);
            else {
                const std::size_t k = i - d.frames.size();
                ok = cv::imwrite((fs::path(dir) / crop_file(d.crops[k], static_cast<int>(k))).string(),
                                 d.crops[k].image, png);
            }
            if (!ok) failed = true;
        }
    };
    const unsigned threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (failed) return Error{"cannot write the PNG images", dir};
    return {};
}

Result<Dataset> read_dataset(const std::string& dir) {
    const std::string labels_path = (fs::path(dir) / "labels.jsonl").string();
    std::ifstream in(labels_path);
    if (!in) return Error{"cannot open (is this an `ers dataset` directory?)", labels_path};
    Dataset d;
    std::string line;
    int line_no = 0;
    auto where = [&] { return labels_path + ":" + std::to_string(line_no); };
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty()) continue;
        auto parsed = Json::parse(line);
        if (!parsed) return Error{parsed.error().what(), where()};
        const Json& j = *parsed;
        const std::string kind = j.at("kind").is_string() ? j.at("kind").as_string() : "";
        if (kind == "dataset") {
            d.window = static_cast<int>(j.at("window").as_number(25));
            continue;
        }
        if (kind != "frame" && kind != "crop") return Error{"kind: expected dataset, frame or crop", where()};
        if (!j.at("file").is_string()) return Error{"file: expected a string", where()};
        const std::string file = (fs::path(dir) / j.at("file").as_string()).string();
        const std::string cls = j.at("class").is_string() ? j.at("class").as_string() : "";
        if (kind == "frame") {
            DatasetFrame f;
            f.image = cv::imread(file, cv::IMREAD_COLOR);
            if (f.image.empty()) return Error{"cannot read image " + file, where()};
            f.cls = obstacle_class_from_string(cls);
            const Json& roi = j.at("roi");
            if (roi.is_array() && roi.size() == 4)
                f.roi = cv::Rect(static_cast<int>(roi[0].as_number()), static_cast<int>(roi[1].as_number()),
                                 static_cast<int>(roi[2].as_number()), static_cast<int>(roi[3].as_number()));
            auto truth = obstacle_truth_from_json(j.at("obstacle"));
            if (!truth) return Error{truth.error().what(), where()};
            f.truth = *truth;
            d.frames.push_back(std::move(f));
        } else {
            DatasetCrop c;
            c.image = cv::imread(file, cv::IMREAD_GRAYSCALE);
            if (c.image.empty()) return Error{"cannot read image " + file, where()};
            c.cls = cls == "negative" ? ObstacleClass::None : obstacle_class_from_string(cls);
            if (cls != "negative" && c.cls == ObstacleClass::None)
                return Error{"class: expected wall, slope, stairs or negative", where()};
            c.frame = static_cast<int>(j.at("frame").as_number(-1));
            d.crops.push_back(std::move(c));
        }
    }
    return d;
}

}  // namespace ers::sim
