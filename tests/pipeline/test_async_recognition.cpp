// recognize_async: the recogniser on its own thread. Its answers arrive a few frames late, say which frame
// they were computed on, equal the synchronous recogniser's answer for that very frame, and an answer in
// flight when recognition is switched off never shows up afterwards.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <thread>

#include "common/resources.hpp"
#include "pipeline/pipeline.hpp"
#include "recognition/obstacle_recognizer.hpp"

using namespace ers;
using namespace ers::pipeline;

namespace {

PipelineParams async_params() {
    PipelineParams p;
    p.recognize_async = true;
    p.tracking_enabled = false;  // only the recogniser matters here
    return p;
}

// Steps until a frame carries an answer computed on a frame >= `from` (or `max_frames` pass).
std::optional<FrameResult> step_until_answer(Pipeline& p, int from, std::map<int, cv::Mat>* images,
                                             int max_frames = 300) {
    for (int i = 0; i < max_frames; ++i) {
        auto r = p.step();
        if (!r) return std::nullopt;
        if (images) (*images)[r->frame] = r->image;
        if (r->recognition.source_frame >= from) return r;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));  // let the recogniser's thread run
    }
    return std::nullopt;
}

}  // namespace

TEST(AsyncRecognition, AnswersNameTheirFrameAndEqualTheSynchronousRecogniser) {
    auto p = Pipeline::open("sim:stairs-ahead,seed=2", async_params());
    ASSERT_TRUE(p) << p.error().what();
    ASSERT_TRUE((*p)->recognition_available());
    auto sync = recognition::ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(sync) << sync.error().what();

    std::map<int, cv::Mat> images;
    int answers = 0;
    int from = 0;
    for (int round = 0; round < 3; ++round) {
        auto r = step_until_answer(**p, from, &images);
        ASSERT_TRUE(r) << "no recogniser answer arrived";
        const RecognitionOutput& a = r->recognition;
        EXPECT_FALSE(a.ran);  // computed beside this frame, not in its step
        EXPECT_TRUE(a.available);
        EXPECT_EQ(a.age_frames, r->frame - a.source_frame);
        EXPECT_GE(a.age_frames, 0);
        ASSERT_TRUE(images.count(a.source_frame));
        const recognition::Recognition expected = sync->recognize(images.at(a.source_frame));
        EXPECT_EQ(a.detected, expected.detected) << "frame " << a.source_frame;
        EXPECT_EQ(a.cls, expected.cls) << "frame " << a.source_frame;
        if (expected.detected) {
            EXPECT_EQ(a.roi, expected.roi) << "frame " << a.source_frame;
        }
        from = r->frame + 1;
        ++answers;
    }
    EXPECT_EQ(answers, 3);
}

TEST(AsyncRecognition, SwitchingOffVoidsTheAnswerInFlight) {
    auto p = Pipeline::open("sim:stairs-ahead,seed=3", async_params());
    ASSERT_TRUE(p) << p.error().what();
    auto first = step_until_answer(**p, 0, nullptr);
    ASSERT_TRUE(first);
    // Hand it a frame (the recogniser starts on it), then switch off at once.
    auto handed = (*p)->step();
    ASSERT_TRUE(handed);
    (*p)->set_recognition_enabled(false);
    for (int i = 0; i < 20; ++i) {
        auto r = (*p)->step();
        ASSERT_TRUE(r);
        EXPECT_EQ(r->recognition.source_frame, -1);
        EXPECT_FALSE(r->recognition.detected);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    (*p)->set_recognition_enabled(true);
    auto back = (*p)->step();
    ASSERT_TRUE(back);
    // Whatever arrives from now on was computed on a frame handed over after the switch came back on.
    auto next = step_until_answer(**p, 0, nullptr);
    ASSERT_TRUE(next);
    EXPECT_GE(next->recognition.source_frame, back->frame);
}
