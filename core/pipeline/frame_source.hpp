#pragma once
// Where frames come from: a video file, an image sequence (frames/%06d.png), a V4L2 camera (cam:N) or the
// simulated walking robot (sim:SCENARIO[,seed=S,camera=fixed|walking,size=WxH,frames=N]). Every `ers`
// command and the console open their input through this one spec string.
//   auto src = FrameSource::open("sim:people-crossing,seed=3,camera=walking");
//   if (!src) { std::cerr << src.error().what() << "\n"; return 2; }
//   cv::Mat frame;  while ((*src)->read(frame)) process(frame);
//
// Thread-safety: a FrameSource is not thread-safe; read it from one thread (hand frames to others by value).

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "common/telemetry.hpp"
#include "sim/robot.hpp"

namespace ers::pipeline {

/// A parsed `sim:` spec. Unset options keep the scenario's own choice (camera) or the defaults below.
struct SimSpec {
    std::string scenario;                  // built-in name or scenario file path
    std::uint64_t seed = 1;                // seed=S
    std::optional<sim::MountKind> camera;  // camera=fixed|walking; unset: the scenario's mount
    cv::Size size{320, 240};               // size=WxH (pixels)
    int frames = 0;                        // frames=N: end the stream after N frames; 0 = endless
};

/// Parses "sim:NAME[,key=value...]" (keys seed, camera, size, frames). Errors name the bad key or value.
Result<SimSpec> parse_sim_spec(const std::string& spec);

enum class SourceKind { Video, ImageSequence, Camera, Simulation };

class FrameSource {
  public:
    virtual ~FrameSource();

    /// The next frame (CV_8UC3 BGR) into `frame`; false at the end of the stream or when the device stops
    /// delivering (the stream then stays ended). Frames are counted from 0.
    virtual bool read(cv::Mat& frame) = 0;

    virtual SourceKind kind() const = 0;
    /// The spec it was opened from ("video.avi", "cam:0", "sim:open-floor,seed=2").
    const std::string& spec() const { return spec_; }
    /// Frames per second the source claims (video header, camera, scenario); 0 when unknown.
    virtual double fps() const = 0;
    /// Frame size in pixels (of the first frame for files whose header says nothing).
    virtual cv::Size size() const = 0;
    /// Index of the last frame read (-1 before the first read).
    int index() const { return index_; }

    /// Opens a spec: "sim:..." -> simulator, "cam:N" -> V4L2 camera N, a path containing '%' -> image
    /// sequence (starting at index 0 or 1), anything else -> video file. A missing or unreadable input is an
    /// Error whose `where` names it.
    static Result<std::unique_ptr<FrameSource>> open(const std::string& spec);

  protected:
    explicit FrameSource(std::string spec) : spec_(std::move(spec)) {}
    std::string spec_;
    int index_ = -1;
};

/// The simulated robot as a frame source, with its exact ground truth and telemetry for whoever wants them
/// (evaluations, the console's overlays, the fusion stage). Obtain it from FrameSource::open("sim:...") and
/// dynamic_cast, or construct it directly.
class SimFrameSource : public FrameSource {
  public:
    /// Loads the scenario; an Error names the scenario (or its file and field).
    static Result<std::unique_ptr<SimFrameSource>> create(const SimSpec& spec, const std::string& text = "");
    ~SimFrameSource() override;

    bool read(cv::Mat& frame) override;
    SourceKind kind() const override { return SourceKind::Simulation; }
    double fps() const override;
    cv::Size size() const override { return spec_sim_.size; }

    /// The whole last frame read: image, depth, labels and truth (valid after a successful read()).
    const sim::SimulatedRobot::Frame& last_frame() const { return last_; }
    /// Ground truth of the last frame read (objects, obstacle, camera, nearest telemetry sample).
    const sim::FrameTruth& truth() const { return last_.truth; }
    /// Telemetry samples due up to the last frame's time, each returned once.
    std::vector<Telemetry> telemetry();
    /// The robot itself (to send it motion commands).
    sim::SimulatedRobot& robot() { return *robot_; }
    const SimSpec& sim_spec() const { return spec_sim_; }

  private:
    SimFrameSource(std::string text, SimSpec spec, std::unique_ptr<sim::SimulatedRobot> robot);
    SimSpec spec_sim_;
    std::unique_ptr<sim::SimulatedRobot> robot_;
    sim::SimulatedRobot::Frame last_;
};

}  // namespace ers::pipeline
