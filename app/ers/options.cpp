#include "options.hpp"

#include <charconv>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace ers::cli {

Options::Options(std::string program, std::string description)
    : program_(std::move(program)), description_(std::move(description)) {}

Options::Option& Options::add(const std::string& name, Kind kind, const std::string& help) {
    auto opt = std::make_unique<Option>();
    opt->name = name;
    opt->kind = kind;
    opt->help = help;
    options_.push_back(std::move(opt));
    return *options_.back();
}

std::string& Options::add_string(const std::string& name, std::string fallback, const std::string& help,
                                 bool required) {
    Option& o = add(name, Kind::String, help);
    o.fallback_text = fallback;
    o.required = required;
    o.s = std::make_unique<std::string>(std::move(fallback));
    return *o.s;
}

int& Options::add_int(const std::string& name, int fallback, const std::string& help) {
    Option& o = add(name, Kind::Int, help);
    o.fallback_text = std::to_string(fallback);
    o.i = std::make_unique<int>(fallback);
    return *o.i;
}

double& Options::add_double(const std::string& name, double fallback, const std::string& help) {
    Option& o = add(name, Kind::Double, help);
    std::ostringstream text;
    text << fallback;
    o.fallback_text = text.str();
    o.d = std::make_unique<double>(fallback);
    return *o.d;
}

bool& Options::add_flag(const std::string& name, const std::string& help) {
    Option& o = add(name, Kind::Flag, help);
    o.b = std::make_unique<bool>(false);
    return *o.b;
}

std::string& Options::add_positional(const std::string& name, const std::string& help, bool required) {
    auto opt = std::make_unique<Option>();
    opt->name = name;
    opt->kind = Kind::String;
    opt->help = help;
    opt->required = required;
    opt->s = std::make_unique<std::string>();
    positionals_.push_back(std::move(opt));
    return *positionals_.back()->s;
}

bool Options::given(const std::string& name) const {
    for (const auto& o : options_)
        if (o->name == name) return o->seen;
    for (const auto& o : positionals_)
        if (o->name == name) return o->seen;
    return false;
}

int Options::parse(const std::vector<std::string>& args) {
    std::size_t next_positional = 0;
    for (std::size_t k = 0; k < args.size(); ++k) {
        const std::string& a = args[k];
        if (a == "--help" || a == "-h") {
            print_help(std::cout);
            return 0;
        }
        if (a.size() > 2 && a.rfind("--", 0) == 0) {
            std::string name = a.substr(2);
            std::string value;
            bool inline_value = false;
            if (auto eq = name.find('='); eq != std::string::npos) {
                value = name.substr(eq + 1);
                name = name.substr(0, eq);
                inline_value = true;
            }
            Option* opt = nullptr;
            for (auto& o : options_)
                if (o->name == name) opt = o.get();
            if (!opt) {
                std::cerr << program_ << ": unknown option --" << name << " (see --help)\n";
                return 2;
            }
            opt->seen = true;
            if (opt->kind == Kind::Flag) {
                *opt->b = !inline_value || (value != "0" && value != "false");
                continue;
            }
            if (!inline_value) {
                if (k + 1 >= args.size()) {
                    std::cerr << program_ << ": option --" << name << " needs a value\n";
                    return 2;
                }
                value = args[++k];
            }
            if (opt->kind == Kind::String) {
                *opt->s = value;
            } else if (opt->kind == Kind::Int) {
                int v = 0;
                auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
                if (ec != std::errc() || p != value.data() + value.size()) {
                    std::cerr << program_ << ": option --" << name << " wants an integer, got '" << value
                              << "'\n";
                    return 2;
                }
                *opt->i = v;
            } else {
                char* end = nullptr;
                double v = std::strtod(value.c_str(), &end);
                if (value.empty() || end != value.c_str() + value.size()) {
                    std::cerr << program_ << ": option --" << name << " wants a number, got '" << value
                              << "'\n";
                    return 2;
                }
                *opt->d = v;
            }
            continue;
        }
        if (next_positional >= positionals_.size()) {
            std::cerr << program_ << ": unexpected argument '" << a << "' (see --help)\n";
            return 2;
        }
        positionals_[next_positional]->seen = true;
        *positionals_[next_positional++]->s = a;
    }
    for (const auto& p : positionals_) {
        if (p->required && !p->seen) {
            std::cerr << program_ << ": missing " << p->name << " (see --help)\n";
            return 2;
        }
    }
    for (const auto& o : options_) {
        if (o->required && !o->seen) {
            std::cerr << program_ << ": missing --" << o->name << " (see --help)\n";
            return 2;
        }
    }
    return -1;
}

void Options::print_help(std::ostream& out) const {
    out << "usage: " << program_;
    for (const auto& p : positionals_)
        out << (p->required ? " " : " [") << p->name << (p->required ? "" : "]");
    out << " [options]\n\n" << description_ << "\n";
    if (!positionals_.empty()) {
        out << "\narguments:\n";
        for (const auto& p : positionals_)
            out << "  " << std::left << std::setw(26) << p->name << p->help << "\n";
    }
    out << "\noptions:\n";
    for (const auto& o : options_) {
        std::string left = "--" + o->name;
        if (o->kind == Kind::String) left += " TEXT";
        if (o->kind == Kind::Int) left += " N";
        if (o->kind == Kind::Double) left += " X";
        out << "  " << std::left << std::setw(26) << left << o->help;
        if (o->required)
            out << " (required)";
        else if (o->kind != Kind::Flag && !o->fallback_text.empty())
            out << " (default " << o->fallback_text << ")";
        out << "\n";
    }
    out << "  " << std::left << std::setw(26) << "--help"
        << "show this help\n";
}

bool JsonlOutput::open(const std::string& path, const std::string& program) {
    out_ = nullptr;
    if (path.empty()) return true;
    if (path == "-") {
        out_ = &std::cout;
        return true;
    }
    file_ = std::make_unique<std::ofstream>(path);
    if (!*file_) {
        std::cerr << program << ": cannot write " << path << "\n";
        return false;
    }
    out_ = file_.get();
    return true;
}

bool parse_size(const std::string& text, int& width, int& height) {
    auto x = text.find('x');
    if (x == std::string::npos) return false;
    int w = 0, h = 0;
    auto [p1, e1] = std::from_chars(text.data(), text.data() + x, w);
    auto [p2, e2] = std::from_chars(text.data() + x + 1, text.data() + text.size(), h);
    if (e1 != std::errc() || e2 != std::errc() || p1 != text.data() + x || p2 != text.data() + text.size())
        return false;
    if (w < 16 || h < 16 || w > 8192 || h > 8192) return false;
    width = w;
    height = h;
    return true;
}

}  // namespace ers::cli
