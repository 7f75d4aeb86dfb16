#include "app/magcal/command_registry.h"

namespace magcal::cli {

std::map<std::string, Command>& commandRegistry() {
  static std::map<std::string, Command> registry;  // function-local: safe during static init
  return registry;
}

CommandRegistrar::CommandRegistrar(Command command) {
  auto name = command.name;
  commandRegistry().emplace(std::move(name), std::move(command));
}

}  // namespace magcal::cli
