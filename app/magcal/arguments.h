#pragma once
// A small, strict command-line parser shared by every sub-command: options are declared up front,
// so a misspelt option is an error that names it, never silently ignored.
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace magcal::cli {

/// Thrown for a usage error; main() prints it with the command's usage and exits with kUsage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Arguments {
 public:
  /// valueOptions take a value ("--model auto" or "--model=auto"); flags take none ("--json").
  /// Short aliases such as "-o" are declared as their own names.
  Arguments(const std::vector<std::string>& args, std::set<std::string> valueOptions,
            std::set<std::string> flags);

  [[nodiscard]] const std::vector<std::string>& positional() const { return positional_; }
  [[nodiscard]] bool flag(const std::string& name) const;
  [[nodiscard]] std::optional<std::string> value(const std::string& name) const;
  [[nodiscard]] std::string value(const std::string& name, const std::string& fallback) const;
  [[nodiscard]] std::string required(const std::string& name) const;
  [[nodiscard]] double number(const std::string& name, double fallback) const;
  [[nodiscard]] long integer(const std::string& name, long fallback) const;
  /// Comma-separated numbers, e.g. "--location 52.5,13.4,34".
  [[nodiscard]] std::vector<double> numbers(const std::string& name) const;
  /// Fails unless exactly `count` positional arguments were given, naming `what` they are.
  void requirePositional(std::size_t count, const std::string& what) const;

 private:
  std::vector<std::string> positional_;
  std::vector<std::pair<std::string, std::string>> values_;
  std::set<std::string> flagsSeen_;
};

}  // namespace magcal::cli
