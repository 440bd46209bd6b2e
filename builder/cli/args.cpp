#include "cli/args.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace isoquad::cli {
namespace {

// Optimal string alignment distance (Levenshtein plus transposition of adjacent letters).
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace

std::string nearestName(const std::string& given, const std::vector<std::string>& names) {
  std::string best;
  size_t best_distance = SIZE_MAX;
  for (const std::string& n : names) {
    const bool prefix = given.size() >= 2 && n.compare(0, given.size(), given) == 0;
    const size_t distance = prefix ? 1 : editDistance(given, n);
    if (distance < best_distance) best = n, best_distance = distance;
  }
  // One letter is one edit from every other one-letter option: no suggestion there.
  const size_t allowed = given.size() <= 2 ? 0 : given.size() <= 4 ? 1 : 2;
  return best_distance <= allowed ? best : "";
}

Args::Args(std::string command, std::string synopsis, std::string description)
    : command_(std::move(command)), synopsis_(std::move(synopsis)),
      description_(std::move(description)) {}

void Args::flag(const std::string& name, const std::string& help) {
  order_.push_back(name);
  specs_[name] = Spec{"", help, std::nullopt, false, false};
}

void Args::option(const std::string& name, const std::string& metavar, const std::string& help,
                  std::optional<std::string> default_value, bool repeatable) {
  order_.push_back(name);
  specs_[name] = Spec{metavar, help, std::move(default_value), true, repeatable};
}

void Args::positional(const std::string& metavar, const std::string& help, int min_count,
                      int max_count) {
  positional_specs_.push_back(Positional{metavar, help, min_count, max_count});
}

bool Args::parse(int argc, char** argv, std::string& error) {
  bool only_positionals = false;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (!only_positionals && a == "--") {
      only_positionals = true;
      continue;
    }
    if (!only_positionals && (a == "--help" || a == "-h")) {
      help_requested_ = true;
      return true;
    }
    // A declared one-letter option may also be spelled with one dash (-o FILE).
    const bool short_option = !only_positionals && a.size() == 2 && a[0] == '-' &&
                              std::isalpha(static_cast<unsigned char>(a[1])) && specs_.count(a.substr(1));
    if (!only_positionals && ((a.size() > 2 && a.compare(0, 2, "--") == 0) || short_option)) {
      std::string name = a.substr(short_option ? 1 : 2), value;
      bool inline_value = false;
      if (auto eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        inline_value = true;
      }
      auto it = specs_.find(name);
      if (it == specs_.end()) {
        error = "unknown option --" + name + suggestion(name) + " (see 'isoquad " + command_ + " --help')";
        return false;
      }
      if (!it->second.takes_value) {
        if (inline_value) {
          error = "option --" + name + " takes no value";
          return false;
        }
        values_[name].push_back("1");
        continue;
      }
      if (!inline_value) {
        if (i + 1 >= argc) {
          error = "option --" + name + " needs a value (" + it->second.metavar + ")";
          return false;
        }
        value = argv[++i];
      }
      auto& slot = values_[name];
      if (!slot.empty() && !it->second.repeatable) {
        error = "option --" + name + " given more than once";
        return false;
      }
      slot.push_back(value);
      continue;
    }
    if (!only_positionals && a.size() > 1 && a[0] == '-' && !std::isdigit(static_cast<unsigned char>(a[1])) && a[1] != '.') {
      error = "unknown option " + a + suggestion(a.substr(a.compare(0, 2, "--") == 0 ? 2 : 1)) +
              " (see 'isoquad " + command_ + " --help')";
      return false;
    }
    positional_values_.push_back(a);
  }
  // Distribute the positionals over their specs, checking counts.
  size_t min_total = 0;
  bool unbounded = false;
  size_t max_total = 0;
  for (const auto& p : positional_specs_) {
    min_total += static_cast<size_t>(p.min_count);
    if (p.max_count < 0) unbounded = true; else max_total += static_cast<size_t>(p.max_count);
  }
  if (positional_values_.size() < min_total) {
    std::string names;
    for (const auto& p : positional_specs_) names += " " + p.metavar;
    error = "missing argument:" + names + " (see 'isoquad " + command_ + " --help')";
    return false;
  }
  if (!unbounded && positional_values_.size() > max_total) {
    error = "unexpected argument '" + positional_values_[max_total] + "'";
    return false;
  }
  return true;
}

std::string Args::suggestion(const std::string& name) const {
  std::vector<std::string> names = order_;
  names.push_back("help");
  const std::string near = nearestName(name, names);
  if (near.empty()) return "";
  return "; did you mean " + std::string(near.size() == 1 ? "-" : "--") + near + "?";
}

int Args::parseOrExit(int argc, char** argv) {
  std::string error;
  if (!parse(argc, argv, error)) {
    std::fprintf(stderr, "isoquad %s: %s\n", command_.c_str(), error.c_str());
    return 2;
  }
  if (help_requested_) {
    std::fputs(help().c_str(), stdout);
    return 0;
  }
  return -1;
}

std::string Args::help() const {
  std::ostringstream o;
  o << "usage: isoquad " << command_ << " " << synopsis_ << "\n\n" << description_ << "\n";
  if (!positional_specs_.empty()) {
    o << "\narguments:\n";
    for (const auto& p : positional_specs_) o << "  " << p.metavar << "\n      " << p.help << "\n";
  }
  o << "\noptions:\n";
  for (const auto& name : order_) {
    const Spec& s = specs_.at(name);
    o << (name.size() == 1 ? "  -" : "  --") << name;
    if (s.takes_value) o << " " << s.metavar;
    o << "\n      " << s.help;
    if (s.default_value) o << " (default: " << *s.default_value << ")";
    if (s.repeatable) o << " (repeatable)";
    o << "\n";
  }
  o << "  --help\n      show this help\n";
  return o.str();
}

bool Args::has(const std::string& name) const {
  if (values_.count(name)) return true;
  auto it = specs_.find(name);
  return it != specs_.end() && it->second.default_value.has_value();
}

std::string Args::get(const std::string& name) const {
  if (auto it = values_.find(name); it != values_.end() && !it->second.empty())
    return it->second.back();
  if (auto it = specs_.find(name); it != specs_.end() && it->second.default_value)
    return *it->second.default_value;
  return "";
}

std::vector<std::string> Args::getAll(const std::string& name) const {
  if (auto it = values_.find(name); it != values_.end()) return it->second;
  if (auto it = specs_.find(name); it != specs_.end() && it->second.default_value)
    return {*it->second.default_value};
  return {};
}

bool Args::getDouble(const std::string& name, double& out, std::string& error) const {
  std::string v = get(name);
  char* end = nullptr;
  errno = 0;
  double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(d)) {
    error = "option --" + name + ": '" + v + "' is not a finite number";
    return false;
  }
  out = d;
  return true;
}

bool Args::getInt(const std::string& name, long& out, std::string& error) const {
  std::string v = get(name);
  char* end = nullptr;
  errno = 0;
  long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno == ERANGE) {
    error = "option --" + name + ": '" + v + "' is not an integer";
    return false;
  }
  out = n;
  return true;
}

}  // namespace isoquad::cli
