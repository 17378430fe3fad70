#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace hmd_sim {

//! `--name value` command-line flags and bare `--switch`es. Unknown flags, missing values and
//! malformed numbers throw std::invalid_argument naming the flag and what it expects.
class CliArgs {
 public:
  CliArgs(int argc, char** argv, const std::set<std::string>& known_flags,
          const std::set<std::string>& known_switches = {});

  bool has(const std::string& flag) const { return values_.count(flag) > 0; }
  bool isSet(const std::string& switch_name) const { return switches_.count(switch_name) > 0; }
  const std::vector<std::string>& positional() const { return positional_; }

  std::string text(const std::string& flag, const std::string& fallback) const;
  std::string requiredText(const std::string& flag) const;
  //! A required comma-separated list (`--data a.bag,b.bag`); an empty item throws naming the flag.
  std::vector<std::string> requiredList(const std::string& flag) const;
  int64_t integer(const std::string& flag, int64_t fallback, int64_t min, int64_t max) const;
  uint64_t unsignedInteger(const std::string& flag, uint64_t fallback) const;
  double real(const std::string& flag, double fallback, double min, double max) const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> switches_;
  std::vector<std::string> positional_;
};

}  // namespace hmd_sim
