// magcal: command-line front end of MagCal Workstation. Dispatches to the registered sub-commands.
#include <exception>
#include <iostream>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "core/common/input_error.h"

namespace {

void printHelp() {
  std::cout << "magcal " MAGCAL_VERSION " - magnetometer calibration and heading correction\n\n"
               "usage: magcal COMMAND [options]\n\ncommands:\n";
  for (const auto& [name, command] : magcal::cli::commandRegistry())
    std::cout << "  " << name << std::string(name.size() < 12 ? 12 - name.size() : 1, ' ')
              << command.summary << "\n";
  std::cout << "\n'magcal help COMMAND' shows a command's options.\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace magcal::cli;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
    if (args.size() >= 2) {
      auto it = commandRegistry().find(args[1]);
      if (it == commandRegistry().end()) {
        std::cerr << "magcal: unknown command '" << args[1] << "'\n";
        return kUsage;
      }
      std::cout << it->second.usage << "\n";
      return kOk;
    }
    printHelp();
    return args.empty() ? kUsage : kOk;
  }
  if (args[0] == "--version") {
    std::cout << "magcal " MAGCAL_VERSION "\n";
    return kOk;
  }
  auto it = commandRegistry().find(args[0]);
  if (it == commandRegistry().end()) {
    std::cerr << "magcal: unknown command '" << args[0] << "' (see 'magcal help')\n";
    return kUsage;
  }
  try {
    return it->second.run(std::vector<std::string>(args.begin() + 1, args.end()));
  } catch (const UsageError& e) {
    std::cerr << "magcal " << args[0] << ": " << e.what() << "\n\n" << it->second.usage << "\n";
    return kUsage;
  } catch (const magcal::InputError& e) {
    std::cerr << "magcal " << args[0] << ": " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "magcal " << args[0] << ": " << e.what() << "\n";
    return kFailure;
  }
}
