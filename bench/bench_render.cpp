// Speed of the simulated head camera (issue 2 "Speed"): frames per second of Renderer::render at 320x240 on
// one core, for a realistic scene (a brick wall, a flight of 5 stairs, a slope, 3 boxes, 2 walking humans,
// textured floor, shadows on), with the sensor effects off and all on (SensorEffects::all()).
//   build/bin/bench_render            # prints frames_per_s for each case

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "sim/renderer.hpp"

namespace {

using namespace ers::sim;

Material textured(TextureKind kind, cv::Vec3f a, cv::Vec3f b, float scale, std::uint32_t seed) {
    Material m;
    m.texture = kind;
    m.colour = a;
    m.second_colour = b;
    m.scale_m = scale;
    m.contrast = 0.8f;
    m.seed = seed;
    return m;
}

Scene realistic_scene() {
    Scene s;
    s.floor = textured(TextureKind::Tiles, {0.7f, 0.72f, 0.75f}, {0.3f, 0.3f, 0.3f}, 0.6f, 1);
    Wall w;
    w.centre = {3.0, 0.0};
    w.width_m = 4.0;
    w.height_m = 1.5;
    w.material = textured(TextureKind::Bricks, {0.25f, 0.3f, 0.6f}, {0.75f, 0.75f, 0.75f}, 0.5f, 2);
    s.walls.push_back(w);
    Stairs st;
    st.start = {1.2, -0.6};
    st.steps = 5;
    st.riser_m = 0.06;
    st.tread_m = 0.14;
    st.tread_material = textured(TextureKind::Wood, {0.2f, 0.4f, 0.6f}, {0.1f, 0.25f, 0.4f}, 0.5f, 3);
    st.riser_material = textured(TextureKind::Plaster, {0.8f, 0.85f, 0.85f}, {0.7f, 0.7f, 0.7f}, 0.5f, 4);
    s.stairs.push_back(st);
    Slope sl;
    sl.start = {1.3, 0.7};
    sl.width_m = 0.6;
    sl.material = textured(TextureKind::Carpet, {0.2f, 0.5f, 0.3f}, {0.1f, 0.3f, 0.2f}, 0.3f, 5);
    s.slopes.push_back(sl);
    for (int i = 0; i < 3; ++i) {
        Box b;
        b.centre = {0.9 + 0.3 * i, -0.2 + 0.35 * i};
        b.yaw = 0.3 * i;
        b.material = textured(TextureKind::Concrete, {0.3f * i, 0.5f, 0.6f}, {0.4f, 0.4f, 0.4f}, 0.3f, 6 + i);
        s.boxes.push_back(b);
    }
    for (int i = 0; i < 2; ++i) {
        Mover h;
        h.id = 1 + i;
        h.path = {{1.8 + 0.6 * i, 1.2}, {1.8 + 0.6 * i, -1.2}};
        h.material = textured(TextureKind::Noise, {0.1f, 0.1f, 0.7f}, {0.1f, 0.1f, 0.4f}, 0.2f, 10 + i);
        h.second_material = textured(TextureKind::Flat, {0.3f, 0.2f, 0.1f}, {0.3f, 0.2f, 0.1f}, 0.2f, 0);
        s.movers.push_back(h);
    }
    return s;
}

void render_frames(benchmark::State& state, const SensorEffects& effects) {
    const Scene scene = realistic_scene();
    const Renderer renderer(scene, ers::CameraIntrinsics::from_hfov(320, 240, 56.0));
    int frame = 0;
    for (auto _ : state) {
        // A swaying walking camera: a little pitch/roll/yaw change per frame, so blur has motion to follow.
        const double t = frame / 30.0;
        ers::CameraPose pose, previous;
        pose.position = {std::fmod(0.02 * frame, 1.0), 0.0, 0.45 + 0.01 * std::sin(9.4 * t)};
        pose.pitch = 12.0 * M_PI / 180 + 0.02 * std::sin(9.4 * t);
        pose.roll = 0.03 * std::sin(4.7 * t);
        pose.yaw = 0.04 * std::sin(4.7 * t);
        const double te = t - 1.0 / 60;
        previous.position = {pose.position.x() - 0.005, 0.0, 0.45 + 0.01 * std::sin(9.4 * te)};
        previous.pitch = 12.0 * M_PI / 180 + 0.02 * std::sin(9.4 * te);
        previous.roll = 0.03 * std::sin(4.7 * te);
        previous.yaw = 0.04 * std::sin(4.7 * te);
        RenderedFrame f = renderer.render(pose, t, effects, &previous, static_cast<std::uint64_t>(frame));
        benchmark::DoNotOptimize(f.image.data);
        ++frame;
    }
    state.counters["frames_per_s"] =
        benchmark::Counter(static_cast<double>(frame), benchmark::Counter::kIsRate);
}

void BM_Render320x240_EffectsOff(benchmark::State& state) {
    render_frames(state, SensorEffects::none());
}
void BM_Render320x240_EffectsAll(benchmark::State& state) {
    render_frames(state, SensorEffects::all());
}

/// One effect at its SensorEffects::all() strength, the others off (argument: 0 noise, 1 motion blur,
/// 2 exposure jitter, 3 vignetting, 4 JPEG).
void BM_Render320x240_OneEffect(benchmark::State& state) {
    const SensorEffects all = SensorEffects::all();
    SensorEffects e = SensorEffects::none();
    const char* names[] = {"noise", "motion blur", "exposure jitter", "vignetting", "jpeg"};
    const auto which = static_cast<int>(state.range(0));
    if (which == 0) e.noise_sigma = all.noise_sigma;
    if (which == 1) e.motion_blur = all.motion_blur;
    if (which == 2) e.exposure_jitter = all.exposure_jitter;
    if (which == 3) e.vignetting = all.vignetting;
    if (which == 4) e.jpeg_quality = all.jpeg_quality;
    state.SetLabel(names[std::clamp(which, 0, 4)]);
    render_frames(state, e);
}

BENCHMARK(BM_Render320x240_EffectsOff)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Render320x240_EffectsAll)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Render320x240_OneEffect)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

}  // namespace
