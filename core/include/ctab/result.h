// Errors as values: the core never prints and never throws for bad input. Every
// function that can fail on a user's file returns a Result (or Status) whose error
// message is one line that names the file and says what is wrong.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace ctab {

/// @brief A failure, described for the user in one line ("table.ctab: CRC mismatch ...").
struct Error {
  std::string message;
};

/// @brief Either a value or an Error. Check ok() before value().
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT: implicit on purpose
  Result(Error error) : state_(std::move(error)) {}  // NOLINT

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<T>(state_); }
  const T& value() const& { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const Error& error() const { return std::get<Error>(state_); }

 private:
  std::variant<T, Error> state_;
};

/// @brief Success, or an Error: the Result of an operation that yields nothing.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)), failed_(true) {}  // NOLINT

  bool ok() const { return !failed_; }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return error_; }

 private:
  Error error_;
  bool failed_ = false;
};

/// @brief "path: what" — the one shape every file error message has.
/// @brief An error about a file: "PATH: WHAT", always one line. Control characters
/// (a library's message quoting the byte it choked on, a newline in a file name) are
/// written as \xNN, so that a script's line-per-error parsing never breaks.
inline Error fileError(const std::string& path, const std::string& what) {
  std::string line = path + ": " + what;
  std::string out;
  out.reserve(line.size());
  for (const char c : line) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) {
      static const char digits[] = "0123456789abcdef";
      out += "\\x";
      out += digits[byte >> 4];
      out += digits[byte & 15];
    } else {
      out += c;
    }
  }
  return Error{out};
}

}  // namespace ctab
