// magcal: command-line front end of MagCal Workstation. Dispatches to the registered sub-commands.
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "core/common/input_error.h"

namespace {

void printHelp() {
  std::cout << "magcal " MAGCAL_VERSION
               " - magnetometer calibration and heading correction\n\n"
               "usage: magcal COMMAND [options]\n\ncommands:\n";
  for (const auto& [name, command] : magcal::cli::commandRegistry())
    std::cout << "  " << name << std::string(name.size() < 12 ? 12 - name.size() : 1, ' ')
              << command.summary << "\n";
  std::cout << "\n'magcal help COMMAND' shows a command's options.\n";
}

/// A command's report on standard output is a writer too (`magcal history list --json >
/// FILE`): on a full disk or an I/O error it must fail with the reason, not exit 0 with a
/// truncated file. std::cout is synchronised with stdio, so both end in stdout.
int finishStandardOutput(const std::string& command, int status) {
  std::cout.flush();
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  int error = errno;
  if (flushed && !std::ferror(stdout) && std::cout) return status;
  // The failing write was an earlier buffer flush, whose errno is gone: one more byte (a
  // newline, harmless on an output already cut short) meets the same full or failing device.
  if (error == 0 && ::write(STDOUT_FILENO, "\n", 1) < 0) error = errno;
  std::cerr << "magcal " << command << ": standard output: cannot write: "
            << (error != 0 ? std::strerror(error) : "write error") << "\n";
  return magcal::cli::kFailure;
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
    const int status = it->second.run(std::vector<std::string>(args.begin() + 1, args.end()));
    return finishStandardOutput(args[0], status);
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
