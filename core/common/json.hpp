#pragma once
// A small JSON value with a writer and a strict parser, for the JSON-lines streams ERS reads and writes
// (gt.jsonl, ers track/recognize/run output, recordings, manifests). Non-finite numbers are written as null.
//   ers::Json o = ers::Json::object();  o["frame"] = 3;  o["bbox"] = ers::Json::array({1, 2, 3, 4});
//   std::cout << o.dump() << "\n";
//   auto parsed = ers::Json::parse(line);  // Result<Json>, error says where parsing stopped

#include <cstdint>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.hpp"

namespace ers {

class Json {
  public:
    enum class Type { Null, Bool, Number, String, Array, Object };

    Json() = default;  // null
    Json(std::nullptr_t) {}
    Json(bool b) : type_(Type::Bool), bool_(b) {}
    Json(int v) : type_(Type::Number), number_(v) {}
    Json(long v) : type_(Type::Number), number_(static_cast<double>(v)) {}
    Json(long long v) : type_(Type::Number), number_(static_cast<double>(v)) {}
    Json(unsigned v) : type_(Type::Number), number_(v) {}
    Json(unsigned long v) : type_(Type::Number), number_(static_cast<double>(v)) {}
    Json(unsigned long long v) : type_(Type::Number), number_(static_cast<double>(v)) {}
    Json(double v) : type_(Type::Number), number_(v) {}
    Json(float v) : type_(Type::Number), number_(v) {}
    Json(const char* s) : type_(Type::String), string_(s) {}
    Json(std::string s) : type_(Type::String), string_(std::move(s)) {}
    Json(std::string_view s) : type_(Type::String), string_(s) {}

    static Json array(std::initializer_list<Json> items = {});
    static Json object();
    /// Number of `v` or null when `v` is NaN/inf: for optional quantities ("riser_m": null).
    static Json number_or_null(double v);

    Type type() const { return type_; }
    bool is_null() const { return type_ == Type::Null; }
    bool is_number() const { return type_ == Type::Number; }
    bool is_string() const { return type_ == Type::String; }
    bool is_bool() const { return type_ == Type::Bool; }
    bool is_array() const { return type_ == Type::Array; }
    bool is_object() const { return type_ == Type::Object; }

    double as_number(double fallback = 0.0) const { return type_ == Type::Number ? number_ : fallback; }
    bool as_bool(bool fallback = false) const { return type_ == Type::Bool ? bool_ : fallback; }
    const std::string& as_string() const { return string_; }

    // Arrays
    void push_back(Json v);
    std::size_t size() const;
    const Json& operator[](std::size_t i) const;
    Json& operator[](std::size_t i);
    const std::vector<Json>& items() const { return array_; }

    // Objects: keys keep insertion order so streams read the way they were documented.
    Json& operator[](const std::string& key);      // inserts null when missing (turns null into object)
    const Json& at(const std::string& key) const;  // null value when missing
    bool contains(const std::string& key) const;
    const std::vector<std::pair<std::string, Json>>& members() const { return object_; }

    /// Compact one-line text (JSON-lines friendly). Numbers with up to `precision` significant digits.
    std::string dump(int precision = 10) const;
    static Result<Json> parse(std::string_view text);

  private:
    void dump_to(std::string& out, int precision) const;

    Type type_ = Type::Null;
    bool bool_ = false;
    double number_ = 0.0;
    std::string string_;
    std::vector<Json> array_;
    std::vector<std::pair<std::string, Json>> object_;
};

}  // namespace ers
