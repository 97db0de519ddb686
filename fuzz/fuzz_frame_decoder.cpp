// libFuzzer target for the link's byte-facing code (docs/fuzzing.md): the streaming FrameDecoder fed in
// chunks the input itself chooses, a LinkSupervisor on the same bytes, and the round trip of every frame
// it accepts. Crashes, sanitizer reports and broken invariants (abort) are findings.
// Built by CMake with -DERS_FUZZ=ON and clang++ (docs/fuzzing.md); by hand, one command line:
//   clang++ -std=c++20 -fsanitize=fuzzer,address,undefined -I core
//           fuzz/fuzz_frame_decoder.cpp core/link/*.cpp

#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "link/frame_codec.hpp"
#include "link/frame_decoder.hpp"
#include "link/link_supervisor.hpp"

using namespace ers::link;

namespace {
void check(bool ok) {
    if (!ok) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    // First byte picks the chunk size, so the same stream is also decoded in pieces.
    const std::size_t chunk = 1 + data[0] % 64;
    std::span<const std::uint8_t> stream(data + 1, size - 1);

    FrameDecoder whole, pieces;
    auto a = whole.feed(stream, 0.0);
    std::vector<DecodedFrame> b, tmp;
    for (std::size_t i = 0; i < stream.size(); i += chunk) {
        pieces.feed(stream.subspan(i, std::min(chunk, stream.size() - i)), 0.001 * static_cast<double>(i),
                    tmp);
        b.insert(b.end(), tmp.begin(), tmp.end());
    }
    // Chunking never changes what is decoded.
    check(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        check(a[i].message == b[i].message && a[i].sequence == b[i].sequence);
    check(whole.stats().frames == a.size());
    check(whole.stats().bytes == stream.size());

    // Every accepted frame re-encodes to bytes that decode to the same message.
    for (const auto& f : a) {
        auto bytes = encode_frame(f.message, f.sequence);
        check(bytes.size() <= kMaxFrameSize);
        FrameDecoder again;
        auto back = again.feed(bytes);
        check(back.size() == 1 && back[0].message == f.message);
    }

    // The supervisor takes anything without crashing and keeps its books straight.
    double now = 0.0;
    LinkSupervisor sup({.role = Role::Host}, [&] { return now; });
    sup.set_handlers({.on_message = [&](const DecodedFrame& f) {
        if (auto* c = std::get_if<Command>(&f.message))
            sup.acknowledge(MessageId::Command, c->command_id, AckResult::Accepted);
    }});
    sup.send_command({.kind = CommandKind::Walk});
    for (std::size_t i = 0; i < stream.size(); i += chunk) {
        sup.receive(stream.subspan(i, std::min(chunk, stream.size() - i)));
        now += 0.05;
        sup.tick();
        (void)sup.take_outgoing();
    }
    check(sup.counters().rx.frames == a.size());
    return 0;
}
