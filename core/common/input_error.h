#pragma once
// Bad input (a malformed file, a missing column, a garbage value) is reported with where it was.
// Programs map it to exit status 2.
#include <stdexcept>
#include <string>

namespace magcal {

class InputError : public std::runtime_error {
 public:
  InputError(std::string source, long line, const std::string& problem)
      : std::runtime_error(format(source, line, problem)), source_(std::move(source)), line_(line) {}
  const std::string& source() const { return source_; }
  long line() const { return line_; }  ///< 1-based line, or 0 when the problem is the whole input

 private:
  static std::string format(const std::string& source, long line, const std::string& problem) {
    return line > 0 ? source + ":" + std::to_string(line) + ": " + problem : source + ": " + problem;
  }
  std::string source_;
  long line_;
};

}  // namespace magcal
