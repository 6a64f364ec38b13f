// The project's one exception type. Readers throw it at the io/ boundary with the file,
// line and field of the problem; library floors throw it without a file when an input they
// were handed is unusable (a missing joint, a degenerate frame). Only main() catches it.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace mannequin {

struct ErrorLocation {
  std::string file;   // path as the user gave it; empty when not from a file
  int line = 0;       // 1-based line (or record) number; 0 when not applicable
  std::string field;  // what was being read, e.g. "node 5 x"
};

class Error : public std::runtime_error {
 public:
  Error(ErrorLocation where, const std::string& what)
      : std::runtime_error(Format(where, what)), where_(std::move(where)), what_(what) {}
  explicit Error(const std::string& what) : Error(ErrorLocation{}, what) {}

  const ErrorLocation& where() const { return where_; }
  // The message without the location prefix.
  const std::string& problem() const { return what_; }

 private:
  static std::string Format(const ErrorLocation& where, const std::string& what) {
    std::string out;
    if (!where.file.empty()) {
      out += where.file;
      if (where.line > 0) out += ":" + std::to_string(where.line);
      out += ": ";
    }
    if (!where.field.empty()) out += where.field + ": ";
    return out + what;
  }

  ErrorLocation where_;
  std::string what_;
};

}  // namespace mannequin
