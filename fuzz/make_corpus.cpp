// Writes the seed corpus for fuzz_frame_decoder (fuzz/corpus/frame_decoder): every message as one frame,
// a mixed stream, and streams with garbage and truncation. Run once; the files are committed.
//   g++ -std=c++20 -I core fuzz/make_corpus.cpp build/core/link/libers_link.a -o /tmp/mc
//   /tmp/mc fuzz/corpus/frame_decoder
#include <fstream>
#include <string>

#include "../tests/link/link_test_messages.hpp"
#include "link/frame_codec.hpp"

using namespace ers::link;

static void write(const std::string& path, std::uint8_t chunk, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.put(static_cast<char>(chunk));
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

int main(int argc, char** argv) {
    const std::string dir = argc > 1 ? argv[1] : ".";
    const auto messages = ers::link::testing::every_message();
    std::vector<std::uint8_t> all;
    for (std::size_t i = 0; i < messages.size(); ++i) {
        auto f = encode_frame(messages[i], static_cast<std::uint8_t>(i));
        write(dir + "/message_" + std::to_string(i) + ".bin", 63, f);
        all.insert(all.end(), f.begin(), f.end());
    }
    write(dir + "/stream_all.bin", 7, all);
    auto noisy = all;
    noisy.insert(noisy.begin() + 10, {0xEB, 0x07, 0x01, 0x00});
    noisy.insert(noisy.begin() + 100, {0x00, 0xEB, 0xEB, 0x40});
    write(dir + "/stream_noisy.bin", 1, noisy);
    auto truncated = std::vector<std::uint8_t>(all.begin(), all.begin() + 30);
    truncated.insert(truncated.end(), all.begin(), all.end());
    write(dir + "/stream_truncated.bin", 13, truncated);
    std::vector<std::uint8_t> unknown = {0xEB, 4, 1, 99, 0, 1, 2, 3, 4, 0xAA, 0xBB};
    auto hb = encode_frame(Heartbeat{}, 1);
    unknown.insert(unknown.end(), hb.begin(), hb.end());
    write(dir + "/unknown_id.bin", 5, unknown);
    return 0;
}
