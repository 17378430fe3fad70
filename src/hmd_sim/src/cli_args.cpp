#include "hmd_sim/cli_args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace hmd_sim {

CliArgs::CliArgs(int argc, char** argv, const std::set<std::string>& known_flags,
                 const std::set<std::string>& known_switches) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) {
      positional_.push_back(arg);
      continue;
    }
    const std::string flag = arg.substr(2);
    if (known_switches.count(flag) > 0) {
      switches_.insert(flag);
      continue;
    }
    if (known_flags.count(flag) == 0) {
      std::string message = "unknown flag " + arg + "; expected one of:";
      for (const auto& k : known_flags) message.append(" --").append(k).append(" VALUE");
      for (const auto& k : known_switches) message.append(" --").append(k);
      throw std::invalid_argument(message);
    }
    if (i + 1 >= argc) throw std::invalid_argument("flag " + arg + " needs a value");
    values_[flag] = argv[++i];
  }
}

std::string CliArgs::text(const std::string& flag, const std::string& fallback) const {
  const auto it = values_.find(flag);
  return it == values_.end() ? fallback : it->second;
}

std::string CliArgs::requiredText(const std::string& flag) const {
  const auto it = values_.find(flag);
  if (it == values_.end() || it->second.empty()) {
    throw std::invalid_argument("flag --" + flag + " is required");
  }
  return it->second;
}

std::vector<std::string> CliArgs::requiredList(const std::string& flag) const {
  const std::string text = requiredText(flag);
  std::vector<std::string> items;
  size_t begin = 0;
  while (true) {
    const size_t comma = text.find(',', begin);
    items.push_back(
        text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (items.back().empty()) {
      throw std::invalid_argument(
          "flag --" + flag + ": expected ITEM[,ITEM...] without empty items, got '" + text + "'");
    }
    if (comma == std::string::npos) return items;
    begin = comma + 1;
  }
}

int64_t CliArgs::integer(const std::string& flag, int64_t fallback, int64_t min,
                         int64_t max) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(it->second.c_str(), &end, 10);
  if (errno != 0 || end == it->second.c_str() || *end != '\0' || value < min || value > max) {
    throw std::invalid_argument("flag --" + flag + ": '" + it->second + "' is not an integer in [" +
                                std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return value;
}

uint64_t CliArgs::unsignedInteger(const std::string& flag, uint64_t fallback) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = std::strtoull(it->second.c_str(), &end, 10);
  if (errno != 0 || end == it->second.c_str() || *end != '\0' || it->second[0] == '-') {
    throw std::invalid_argument("flag --" + flag + ": '" + it->second +
                                "' is not a non-negative integer");
  }
  return value;
}

double CliArgs::real(const std::string& flag, double fallback, double min, double max) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  const double value = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0' || !std::isfinite(value) || value < min ||
      value > max) {
    throw std::invalid_argument("flag --" + flag + ": '" + it->second + "' is not a number in [" +
                                std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return value;
}

}  // namespace hmd_sim
