#include "recognition/cascade_xml.hpp"

#include <algorithm>
#include <fstream>

#include "common/opencv_error.hpp"

namespace ers::recognition {

Status write_cascade_xml(const HaarCascade& c, const std::string& path, const CascadeXmlInfo& info) {
    if (c.empty() || c.features.empty()) return Error{"cascade has no stages", path};
    int max_weak = info.max_weak_count;
    for (const auto& s : c.stages) max_weak = std::max(max_weak, static_cast<int>(s.stumps.size()));
    try {
        cv::FileStorage fs(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_XML);
        if (!fs.isOpened()) return Error{"cannot write", path};
        fs << "cascade"
           << "{";
        fs << "stageType"
           << "BOOST";
        fs << "featureType"
           << "HAAR";
        fs << "height" << c.window.height;
        fs << "width" << c.window.width;
        fs << "stageParams"
           << "{";
        fs << "boostType" << info.boost_type;
        fs << "minHitRate" << info.min_hit_rate;
        fs << "maxFalseAlarm" << info.max_false_alarm;
        fs << "weightTrimRate" << 0.95;
        fs << "maxDepth" << 1;
        fs << "maxWeakCount" << max_weak;
        fs << "}";
        fs << "featureParams"
           << "{";
        fs << "maxCatCount" << 0;
        fs << "featSize" << 1;
        fs << "mode"
           << "ALL";
        fs << "}";
        fs << "stageNum" << static_cast<int>(c.stages.size());
        fs << "stages"
           << "[";
        for (const HaarStage& s : c.stages) {
            fs << "{";
            fs << "maxWeakCount" << static_cast<int>(s.stumps.size());
            fs << "stageThreshold" << s.threshold;
            fs << "weakClassifiers"
               << "[";
            for (const HaarStump& st : s.stumps) {
                fs << "{";
                fs << "internalNodes"
                   << "[:" << 0 << -1 << st.feature << st.threshold << "]";
                fs << "leafValues"
                   << "[:" << st.left << st.right << "]";
                fs << "}";
            }
            fs << "]";
            fs << "}";
        }
        fs << "]";
        fs << "features"
           << "[";
        for (const HaarFeature& f : c.features) {
            fs << "{";
            fs << "rects"
               << "[";
            for (int i = 0; i < f.count; ++i) {
                const auto& r = f.rects[static_cast<std::size_t>(i)];
                fs << "[:" << r.rect.x << r.rect.y << r.rect.width << r.rect.height << r.weight << "]";
            }
            fs << "]";
            fs << "tilted" << 0;
            fs << "}";
        }
        fs << "]";
        fs << "}";
        fs.release();
    } catch (const cv::Exception& e) {
        return Error{std::string("cannot write cascade: ") + e.what(), path};
    }
    return {};
}

Result<HaarCascade> read_cascade_xml(const std::string& path) {
    if (!std::ifstream(path).good()) return Error{"missing or unreadable cascade", path};
    HaarCascade c;
    try {
        cv::FileStorage fs(path, cv::FileStorage::READ);
        if (!fs.isOpened()) return Error{"not an OpenCV FileStorage file", path};
        cv::FileNode root = fs.getFirstTopLevelNode();
        if ((std::string)root["stageType"] != "BOOST") return Error{"stageType is not BOOST", path};
        if ((std::string)root["featureType"] != "HAAR") return Error{"featureType is not HAAR", path};
        c.window = cv::Size((int)root["width"], (int)root["height"]);
        if (c.window.width < 3 || c.window.height < 3) return Error{"width / height missing or < 3", path};
        cv::FileNode stages = root["stages"];
        if (stages.empty() || !stages.isSeq()) return Error{"stages missing", path};
        for (const auto& sn : stages) {
            HaarStage s;
            s.threshold = (float)sn["stageThreshold"];
            cv::FileNode weak = sn["weakClassifiers"];
            if (weak.empty()) return Error{"stage without weakClassifiers", path};
            for (const auto& wn : weak) {
                std::vector<float> nodes, leaves;
                cv::FileNode in = wn["internalNodes"], lv = wn["leafValues"];
                if (in.empty() || lv.empty())
                    return Error{"weak classifier without internalNodes/leafValues", path};
                for (const auto& v : in) nodes.push_back((float)v);
                for (const auto& v : lv) leaves.push_back((float)v);
                if (nodes.size() != 4 || leaves.size() != 2)
                    return Error{"only stumps (maxDepth 1) are supported", path};
                HaarStump st;
                st.feature = static_cast<int>(nodes[2]);
                // Re-read the threshold as written (the node list was parsed as floats already).
                st.threshold = nodes[3];
                st.left = leaves[0];
                st.right = leaves[1];
                s.stumps.push_back(st);
            }
            c.stages.push_back(std::move(s));
        }
        cv::FileNode feats = root["features"];
        if (feats.empty()) return Error{"features missing", path};
        for (const auto& fn : feats) {
            HaarFeature f;
            if ((int)fn["tilted"] != 0) return Error{"tilted features are not supported", path};
            int i = 0;
            for (const auto& rn : fn["rects"]) {
                if (i >= 3) return Error{"a feature has more than 3 rects", path};
                std::vector<float> v;
                for (const auto& x : rn) v.push_back((float)x);
                if (v.size() != 5) return Error{"a rect is not 'x y w h weight'", path};
                f.rects[static_cast<std::size_t>(i)] = {
                    cv::Rect(static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]),
                             static_cast<int>(v[3])),
                    v[4]};
                ++i;
            }
            if (i < 2) return Error{"a feature has fewer than 2 rects", path};
            f.count = i;
            c.features.push_back(f);
        }
        for (const auto& s : c.stages)
            for (const auto& st : s.stumps)
                if (st.feature < 0 || st.feature >= static_cast<int>(c.features.size()))
                    return Error{"a weak classifier names a feature that does not exist", path};
    } catch (const cv::Exception& e) {
        return Error{"malformed cascade: " + opencv_error_text(e), path};
    }
    return c;
}

}  // namespace ers::recognition
