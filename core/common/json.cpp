#include "common/json.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace ers {

namespace {
const Json kNull;

void escape_to(std::string& out, const std::string& s) {
    out.push_back('"');
    for (char c : s) {
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\r':
                out += "\\r";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", c);
                    out += buf;
                } else {
                    out.push_back(c);
                }
        }
    }
    out.push_back('"');
}

class Parser {
  public:
    explicit Parser(std::string_view text) : text_(text) {}

    Result<Json> run() {
        Json v;
        if (!value(v)) return fail();
        skip_ws();
        if (pos_ != text_.size()) {
            error_ = "unexpected trailing characters";
            return fail();
        }
        return v;
    }

  private:
    Error fail() const { return Error{error_, "JSON at offset " + std::to_string(pos_)}; }

    void skip_ws() {
        while (pos_ < text_.size() &&
               (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' || text_[pos_] == '\r'))
            ++pos_;
    }
    bool literal(std::string_view word) {
        if (text_.substr(pos_, word.size()) != word) {
            error_ = "invalid literal";
            return false;
        }
        pos_ += word.size();
        return true;
    }
    bool value(Json& out) {
        if (++depth_ > 200) {
            error_ = "nesting too deep";
            return false;
        }
        skip_ws();
        if (pos_ >= text_.size()) {
            error_ = "unexpected end of input";
            return false;
        }
        bool ok = false;
        char c = text_[pos_];
        if (c == '{')
            ok = object(out);
        else if (c == '[')
            ok = array(out);
        else if (c == '"') {
            std::string s;
            ok = string(s);
            out = Json(std::move(s));
        } else if (c == 't')
            ok = literal("true") && (out = Json(true), true);
        else if (c == 'f')
            ok = literal("false") && (out = Json(false), true);
        else if (c == 'n')
            ok = literal("null") && (out = Json(), true);
        else
            ok = number(out);
        --depth_;
        return ok;
    }
    bool number(Json& out) {
        std::size_t start = pos_;
        if (pos_ < text_.size() && (text_[pos_] == '-' || text_[pos_] == '+')) ++pos_;
        while (pos_ < text_.size() &&
               (std::isdigit(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '.' ||
                text_[pos_] == 'e' || text_[pos_] == 'E' || text_[pos_] == '-' || text_[pos_] == '+'))
            ++pos_;
        double v = 0;
        auto [ptr, ec] = std::from_chars(text_.data() + start, text_.data() + pos_, v);
        if (ec != std::errc() || ptr != text_.data() + pos_ || pos_ == start) {
            pos_ = start;
            error_ = "invalid number";
            return false;
        }
        out = Json(v);
        return true;
    }
    bool string(std::string& out) {
        ++pos_;  // opening quote
        while (pos_ < text_.size()) {
            char c = text_[pos_++];
            if (c == '"') return true;
            if (c != '\\') {
                out.push_back(c);
                continue;
            }
            if (pos_ >= text_.size()) break;
            char e = text_[pos_++];
            switch (e) {
                case '"':
                    out.push_back('"');
                    break;
                case '\\':
                    out.push_back('\\');
                    break;
                case '/':
                    out.push_back('/');
                    break;
                case 'b':
                    out.push_back('\b');
                    break;
                case 'f':
                    out.push_back('\f');
                    break;
                case 'n':
                    out.push_back('\n');
                    break;
                case 'r':
                    out.push_back('\r');
                    break;
                case 't':
                    out.push_back('\t');
                    break;
                case 'u': {
                    if (pos_ + 4 > text_.size()) {
                        error_ = "truncated \\u escape";
                        return false;
                    }
                    unsigned code = 0;
                    auto [p, ec] = std::from_chars(text_.data() + pos_, text_.data() + pos_ + 4, code, 16);
                    if (ec != std::errc() || p != text_.data() + pos_ + 4) {
                        error_ = "invalid \\u escape";
                        return false;
                    }
                    pos_ += 4;
                    // UTF-8 encode the BMP code point (surrogate pairs are kept as two code points).
                    if (code < 0x80)
                        out.push_back(static_cast<char>(code));
                    else if (code < 0x800) {
                        out.push_back(static_cast<char>(0xC0 | (code >> 6)));
                        out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
                    } else {
                        out.push_back(static_cast<char>(0xE0 | (code >> 12)));
                        out.push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
                        out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
                    }
                    break;
                }
                default:
                    error_ = "invalid escape";
                    return false;
            }
        }
        error_ = "unterminated string";
        return false;
    }
    bool array(Json& out) {
        ++pos_;
        out = Json::array();
        skip_ws();
        if (pos_ < text_.size() && text_[pos_] == ']') {
            ++pos_;
            return true;
        }
        while (true) {
            Json item;
            if (!value(item)) return false;
            out.push_back(std::move(item));
            skip_ws();
            if (pos_ < text_.size() && text_[pos_] == ',') {
                ++pos_;
                continue;
            }
            if (pos_ < text_.size() && text_[pos_] == ']') {
                ++pos_;
                return true;
            }
            error_ = "expected ',' or ']'";
            return false;
        }
    }
    bool object(Json& out) {
        ++pos_;
        out = Json::object();
        skip_ws();
        if (pos_ < text_.size() && text_[pos_] == '}') {
            ++pos_;
            return true;
        }
        while (true) {
            skip_ws();
            if (pos_ >= text_.size() || text_[pos_] != '"') {
                error_ = "expected a key string";
                return false;
            }
            std::string key;
            if (!string(key)) return false;
            skip_ws();
            if (pos_ >= text_.size() || text_[pos_] != ':') {
                error_ = "expected ':'";
                return false;
            }
            ++pos_;
            Json v;
            if (!value(v)) return false;
            out[key] = std::move(v);
            skip_ws();
            if (pos_ < text_.size() && text_[pos_] == ',') {
                ++pos_;
                continue;
            }
            if (pos_ < text_.size() && text_[pos_] == '}') {
                ++pos_;
                return true;
            }
            error_ = "expected ',' or '}'";
            return false;
        }
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    int depth_ = 0;
    std::string error_;
};
}  // namespace

Json Json::array(std::initializer_list<Json> items) {
    Json j;
    j.type_ = Type::Array;
    j.array_.assign(items.begin(), items.end());
    return j;
}

Json Json::object() {
    Json j;
    j.type_ = Type::Object;
    return j;
}

Json Json::number_or_null(double v) {
    return std::isfinite(v) ? Json(v) : Json();
}

void Json::push_back(Json v) {
    if (type_ == Type::Null) type_ = Type::Array;
    array_.push_back(std::move(v));
}

std::size_t Json::size() const {
    if (type_ == Type::Array) return array_.size();
    if (type_ == Type::Object) return object_.size();
    return 0;
}

const Json& Json::operator[](std::size_t i) const {
    return i < array_.size() ? array_[i] : kNull;
}
Json& Json::operator[](std::size_t i) {
    return array_.at(i);
}

Json& Json::operator[](const std::string& key) {
    if (type_ == Type::Null) type_ = Type::Object;
    for (auto& [k, v] : object_)
        if (k == key) return v;
    object_.emplace_back(key, Json());
    return object_.back().second;
}

const Json& Json::at(const std::string& key) const {
    for (const auto& [k, v] : object_)
        if (k == key) return v;
    return kNull;
}

bool Json::contains(const std::string& key) const {
    for (const auto& [k, v] : object_)
        if (k == key) return true;
    return false;
}

std::string Json::dump(int precision) const {
    std::string out;
    dump_to(out, precision);
    return out;
}

void Json::dump_to(std::string& out, int precision) const {
    switch (type_) {
        case Type::Null:
            out += "null";
            break;
        case Type::Bool:
            out += bool_ ? "true" : "false";
            break;
        case Type::Number: {
            if (!std::isfinite(number_)) {
                out += "null";
                break;
            }
            if (number_ == std::floor(number_) && std::fabs(number_) < 1e15) {
                out += std::to_string(static_cast<long long>(number_));
                break;
            }
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.*g", precision, number_);
            out += buf;
            break;
        }
        case Type::String:
            escape_to(out, string_);
            break;
        case Type::Array: {
            out.push_back('[');
            for (std::size_t i = 0; i < array_.size(); ++i) {
                if (i) out.push_back(',');
                array_[i].dump_to(out, precision);
            }
            out.push_back(']');
            break;
        }
        case Type::Object: {
            out.push_back('{');
            for (std::size_t i = 0; i < object_.size(); ++i) {
                if (i) out.push_back(',');
                escape_to(out, object_[i].first);
                out.push_back(':');
                object_[i].second.dump_to(out, precision);
            }
            out.push_back('}');
            break;
        }
    }
}

Result<Json> Json::parse(std::string_view text) {
    return Parser(text).run();
}

}  // namespace ers
