#include "app/magcal/arguments.h"

#include <cerrno>
#include <cstdlib>
#include <sstream>

namespace magcal::cli {

Arguments::Arguments(const std::vector<std::string>& args, std::set<std::string> valueOptions,
                     std::set<std::string> flags) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.size() < 2 || arg[0] != '-' || arg == "--" || (arg[1] >= '0' && arg[1] <= '9')) {
      positional_.push_back(arg);  // "-5" is a number, not an option
      continue;
    }
    std::string name = arg, inlineValue;
    bool hasInline = false;
    if (auto eq = arg.find('='); eq != std::string::npos) {
      name = arg.substr(0, eq);
      inlineValue = arg.substr(eq + 1);
      hasInline = true;
    }
    if (flags.count(name)) {
      if (hasInline) throw UsageError("option " + name + " takes no value");
      flagsSeen_.insert(name);
    } else if (valueOptions.count(name)) {
      if (hasInline) {
        values_.emplace_back(name, inlineValue);
      } else {
        if (i + 1 >= args.size()) throw UsageError("option " + name + " needs a value");
        values_.emplace_back(name, args[++i]);
      }
    } else {
      throw UsageError("unknown option " + name);
    }
  }
}

bool Arguments::flag(const std::string& name) const { return flagsSeen_.count(name) > 0; }

std::optional<std::string> Arguments::value(const std::string& name) const {
  std::optional<std::string> last;
  for (const auto& [key, v] : values_)
    if (key == name) last = v;
  return last;
}

std::string Arguments::value(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

std::string Arguments::required(const std::string& name) const {
  auto v = value(name);
  if (!v) throw UsageError("option " + name + " is required");
  return *v;
}

static double parseNumber(const std::string& option, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    throw UsageError("option " + option + ": '" + text + "' is not a number");
  return v;
}

double Arguments::number(const std::string& name, double fallback) const {
  auto v = value(name);
  return v ? parseNumber(name, *v) : fallback;
}

long Arguments::integer(const std::string& name, long fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  double d = parseNumber(name, *v);
  if (d != static_cast<double>(static_cast<long>(d)))
    throw UsageError("option " + name + ": '" + *v + "' is not a whole number");
  return static_cast<long>(d);
}

std::vector<double> Arguments::numbers(const std::string& name) const {
  std::vector<double> out;
  auto v = value(name);
  if (!v) return out;
  std::stringstream ss(*v);
  std::string part;
  while (std::getline(ss, part, ',')) out.push_back(parseNumber(name, part));
  return out;
}

void Arguments::requirePositional(std::size_t count, const std::string& what) const {
  if (positional_.size() != count)
    throw UsageError("expected " + what + " (" + std::to_string(count) + " argument" +
                     (count == 1 ? "" : "s") + "), got " + std::to_string(positional_.size()));
}

}  // namespace magcal::cli
