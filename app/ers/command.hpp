#pragma once
// The `ers` tool's subcommands register themselves here; each lives in its own cmd_<name>.cpp.
// A name may have two words ("eval tracking", "bench tracking"): `ers eval tracking --quick` runs it, and a
// one-word command of the same first word ("bench") still runs when the second word is not registered.
//   ERS_COMMAND(simulate, "simulate", "render a simulated walk to a video with ground truth", run_simulate);
//   ERS_COMMAND(eval_tracking, "eval tracking", "Table 1 on simulated streams", run_eval_tracking);

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ers::cli {

/// A subcommand gets the arguments after its name (args[0] is the first option) and returns the exit status:
/// 0 success, 1 failure of the work itself, 2 bad input (missing file, bad option, malformed file).
using CommandFn = std::function<int(const std::vector<std::string>& args)>;

struct Command {
    std::string name;
    std::string summary;
    CommandFn run;
};

std::map<std::string, Command>& registry();

struct Registrar {
    Registrar(std::string name, std::string summary, CommandFn fn);
};

}  // namespace ers::cli

#define ERS_COMMAND(ident, name, summary, fn) \
    static ::ers::cli::Registrar ers_command_registrar_##ident(name, summary, fn)
