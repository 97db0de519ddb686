// `ers`: the Environment Recognition System's command-line tool. Subcommands live in cmd_*.cpp.
#include <iomanip>
#include <iostream>

#include "command.hpp"

namespace ers::cli {

std::map<std::string, Command>& registry() {
    static std::map<std::string, Command> commands;
    return commands;
}

Registrar::Registrar(std::string name, std::string summary, CommandFn fn) {
    registry()[name] = Command{name, std::move(summary), std::move(fn)};
}

}  // namespace ers::cli

namespace {
void print_usage(std::ostream& out) {
    out << "usage: ers COMMAND [options]   (ers COMMAND --help lists a command's options)\n\n"
           "Environment Recognition System for biped walking robots.\n\ncommands:\n";
    for (const auto& [name, cmd] : ers::cli::registry())
        out << "  " << std::left << std::setw(14) << name << cmd.summary << "\n";
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        print_usage(std::cerr);
        return 2;
    }
    const std::string name = argv[1];
    if (name == "--help" || name == "-h" || name == "help") {
        print_usage(std::cout);
        return 0;
    }
    auto& commands = ers::cli::registry();
    int first_arg = 2;
    auto it = commands.end();
    if (argc >= 3) {
        it = commands.find(name + " " + argv[2]);
        if (it != commands.end()) first_arg = 3;
    }
    if (it == commands.end()) it = commands.find(name);
    if (it == commands.end()) {
        std::cerr << "ers: unknown command '" << name << "'\n\n";
        print_usage(std::cerr);
        return 2;
    }
    std::vector<std::string> args(argv + first_arg, argv + argc);
    try {
        return it->second.run(args);
    } catch (const std::exception& e) {
        std::cerr << "ers " << name << ": " << e.what() << "\n";
        return 1;
    }
}
