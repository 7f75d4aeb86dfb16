#pragma once
// Sub-commands of the magcal CLI. Each commands/<name>.cpp defines one and registers it with
// MAGCAL_REGISTER_COMMAND, so adding a command never touches main.cpp.
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace magcal::cli {

/// Exit statuses shared by every command.
enum ExitStatus : int { kOk = 0, kFailure = 1, kBadInput = 2, kUsage = 64 };

struct Command {
  std::string name;
  std::string summary;  ///< one line for `magcal help`
  std::string usage;    ///< full usage text for `magcal help NAME` and usage errors
  std::function<int(const std::vector<std::string>& args)> run;  ///< args exclude the command name
};

std::map<std::string, Command>& commandRegistry();

struct CommandRegistrar {
  explicit CommandRegistrar(Command command);
};

}  // namespace magcal::cli

#define MAGCAL_CONCAT_INNER(a, b) a##b
#define MAGCAL_CONCAT(a, b) MAGCAL_CONCAT_INNER(a, b)
#define MAGCAL_REGISTER_COMMAND(...) \
  static const ::magcal::cli::CommandRegistrar MAGCAL_CONCAT(magcalCommand_, __LINE__){__VA_ARGS__}
