#pragma once
// OpenCV's cascade XML for a HaarCascade (the format opencv_traincascade wrote and cv::CascadeClassifier
// reads: cascadedetect.cpp, CascadeClassifierImpl::Data::read and HaarEvaluator::read): stageType BOOST,
// featureType HAAR, width / height, stageParams, featureParams, stages of weakClassifiers with
// internalNodes "left right featureIndex threshold" and leafValues "left right", and features / rects
// "x y w h weight". Floats are written with 9 significant digits, so a written cascade reads back exactly.
//   if (auto st = write_cascade_xml(cascade, "cascade.xml", info); !st) ...;
//   cv::CascadeClassifier cc("cascade.xml");

#include <string>

#include "common/result.hpp"
#include "recognition/haar_cascade.hpp"

namespace ers::recognition {

/// Training settings recorded in stageParams (informational for OpenCV).
struct CascadeXmlInfo {
    std::string boost_type = "GAB";  // "GAB" (Gentle) or "DAB" (Discrete)
    double min_hit_rate = 0.995;
    double max_false_alarm = 0.5;
    int max_weak_count = 0;  // 0: the largest stage's count
};

Status write_cascade_xml(const HaarCascade& cascade, const std::string& path,
                         const CascadeXmlInfo& info = {});
/// Reads a stump cascade (maxDepth 1, upright HAAR features) back; errors name the file and the node.
Result<HaarCascade> read_cascade_xml(const std::string& path);

}  // namespace ers::recognition
