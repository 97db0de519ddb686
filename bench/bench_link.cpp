// Link codec speed: encoding frames, decoding a 20 Hz telemetry + heartbeat stream in port-sized chunks,
// and the supervisor on top. Figures only (docs/protocol.md: 1250 bytes/s is the robot's steady traffic).
#include <benchmark/benchmark.h>

#include <random>

#include "link/frame_codec.hpp"
#include "link/frame_decoder.hpp"
#include "link/link_supervisor.hpp"

namespace {

using namespace ers::link;

Telemetry sample_telemetry(std::uint32_t i) {
    Telemetry t;
    t.time_ms = i * 50;
    t.ultrasonic_m = 1.0f + 0.001f * static_cast<float>(i % 100);
    t.infrared_m = 0.5f;
    t.gait_phase = static_cast<float>(i % 20) / 20.0f;
    t.step_count = i / 10;
    t.battery_mv = 7400;
    return t;
}

std::vector<std::uint8_t> robot_stream(int seconds) {
    FrameEncoder enc;
    std::vector<std::uint8_t> out;
    for (int i = 0; i < seconds * 20; ++i) {
        enc.encode_into(sample_telemetry(static_cast<std::uint32_t>(i)), out);
        if (i % 4 == 0) enc.encode_into(Heartbeat{Role::Robot}, out);
    }
    return out;
}

void BM_EncodeTelemetryFrame(benchmark::State& state) {
    FrameEncoder enc;
    std::vector<std::uint8_t> out;
    out.reserve(kMaxFrameSize);
    std::uint32_t i = 0;
    for (auto _ : state) {
        out.clear();
        enc.encode_into(sample_telemetry(i++), out);
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EncodeTelemetryFrame);

// Decode 60 s of robot traffic delivered in chunks of range(0) bytes (a serial port hands out 1-4096).
void BM_DecodeRobotStream(benchmark::State& state) {
    const auto stream = robot_stream(60);
    const std::size_t chunk = static_cast<std::size_t>(state.range(0));
    std::vector<DecodedFrame> frames;
    std::size_t total_frames = 0;
    for (auto _ : state) {
        FrameDecoder dec;
        for (std::size_t i = 0; i < stream.size(); i += chunk) {
            total_frames +=
                dec.feed(std::span(stream).subspan(i, std::min(chunk, stream.size() - i)), 0.0, frames);
        }
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
    state.counters["frames/s"] =
        benchmark::Counter(static_cast<double>(total_frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DecodeRobotStream)->Arg(1)->Arg(16)->Arg(256)->Arg(4096);

// Random bytes: the hunt for a start byte and resynchronisation.
void BM_DecodeNoise(benchmark::State& state) {
    std::mt19937 rng(1);
    std::vector<std::uint8_t> noise(1 << 16);
    for (auto& b : noise) b = static_cast<std::uint8_t>(rng());
    std::vector<DecodedFrame> frames;
    for (auto _ : state) {
        FrameDecoder dec;
        dec.feed(noise, 0.0, frames);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * noise.size()));
}
BENCHMARK(BM_DecodeNoise);

void BM_SupervisorReceive(benchmark::State& state) {
    const auto stream = robot_stream(60);
    double now = 0;
    for (auto _ : state) {
        LinkSupervisor sup({.role = Role::Host}, [&] { return now; });
        for (std::size_t i = 0; i < stream.size(); i += 64) {
            sup.receive(std::span(stream).subspan(i, std::min<std::size_t>(64, stream.size() - i)));
            now += 0.05;
            sup.tick();
            benchmark::DoNotOptimize(sup.take_outgoing());
        }
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
}
BENCHMARK(BM_SupervisorReceive);

}  // namespace
