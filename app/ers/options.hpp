#pragma once
// A small option parser shared by every `ers` subcommand, so `ers SUB --help` always lists every option.
//   Options opts("ers simulate", "Render a simulated walk.");
//   auto& frames = opts.add_int("frames", 300, "number of frames to render");
//   auto& out = opts.add_string("out", "", "output directory", /*required=*/true);
//   if (int rc = opts.parse(args); rc >= 0) return rc;   // printed help (0) or an error (2)

#include <fstream>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace ers::cli {

class Options {
  public:
    Options(std::string program, std::string description);

    std::string& add_string(const std::string& name, std::string fallback, const std::string& help,
                            bool required = false);
    int& add_int(const std::string& name, int fallback, const std::string& help);
    double& add_double(const std::string& name, double fallback, const std::string& help);
    bool& add_flag(const std::string& name, const std::string& help);
    /// Positional arguments, in order (e.g. INPUT).
    std::string& add_positional(const std::string& name, const std::string& help, bool required = true);

    /// Returns -1 when the program should go on, 0 after --help, 2 on an error (already printed to stderr).
    int parse(const std::vector<std::string>& args);
    void print_help(std::ostream& out) const;
    /// True when the option was given on the command line (not just defaulted).
    bool given(const std::string& name) const;

  private:
    enum class Kind { String, Int, Double, Flag };
    struct Option {
        std::string name;
        Kind kind;
        std::string help;
        std::string fallback_text;
        bool required = false;
        bool seen = false;
        std::unique_ptr<std::string> s;
        std::unique_ptr<int> i;
        std::unique_ptr<double> d;
        std::unique_ptr<bool> b;
    };
    Option& add(const std::string& name, Kind kind, const std::string& help);

    std::string program_;
    std::string description_;
    std::vector<std::unique_ptr<Option>> options_;
    std::vector<std::unique_ptr<Option>> positionals_;
};

/// Where a command's JSON lines go: "-" is standard output, "" is nowhere (stream() is nullptr), anything
/// else a file created for writing. open() prints "PROGRAM: cannot write PATH" and returns false when it
/// cannot.
class JsonlOutput {
  public:
    bool open(const std::string& path, const std::string& program);
    std::ostream* stream() const { return out_; }

  private:
    std::unique_ptr<std::ofstream> file_;
    std::ostream* out_ = nullptr;
};

/// Parses "WxH" (e.g. "320x240"). Returns false on anything else.
bool parse_size(const std::string& text, int& width, int& height);

}  // namespace ers::cli
