#pragma once
// Result<T>: a value or an Error the caller can show to a person (std::expected-style; C++20 has none).
// Bad input (a file, a field, a port) is reported through this, never by crashing.
//   auto scenario = load_scenario_file(path);
//   if (!scenario) { std::cerr << scenario.error().message << "\n"; return 2; }

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace ers {

/// What went wrong, worded for the operator. `where` names the file, field or device at fault.
struct Error {
    std::string message;
    std::string where;

    /// "where: message", or just the message when nothing is named.
    std::string what() const { return where.empty() ? message : where + ": " + message; }
};

template <typename T>
class Result {
  public:
    Result(T value) : state_(std::move(value)) {}      // NOLINT: implicit by design, like std::expected
    Result(Error error) : state_(std::move(error)) {}  // NOLINT

    bool ok() const { return std::holds_alternative<T>(state_); }
    explicit operator bool() const { return ok(); }

    T& value() & { return std::get<T>(state_); }
    const T& value() const& { return std::get<T>(state_); }
    T&& value() && { return std::get<T>(std::move(state_)); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }

    const Error& error() const { return std::get<Error>(state_); }

  private:
    std::variant<T, Error> state_;
};

/// For operations that return nothing but can fail.
class Status {
  public:
    Status() = default;
    Status(Error error) : error_(std::move(error)) {}  // NOLINT
    bool ok() const { return !error_.has_value(); }
    explicit operator bool() const { return ok(); }
    const Error& error() const { return *error_; }

  private:
    std::optional<Error> error_;
};

}  // namespace ers
