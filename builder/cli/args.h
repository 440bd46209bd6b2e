#pragma once
// The one argument parser of the isoquad subcommands: declared options, generated --help,
// unknown flags are errors. A subcommand declares its options, calls parse(), then reads them.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace isoquad::cli {

// Returns the name in `names` nearest to `given` by edit distance (insertions, deletions,
// substitutions and swaps of neighbours), or "" when none is close enough to be a typo: no
// edit for up to 2 letters, 1 for up to 4, 2 for longer, or `given` a prefix of the name.
std::string nearestName(const std::string& given, const std::vector<std::string>& names);

class Args {
 public:
  Args(std::string command, std::string synopsis, std::string description);

  // A boolean flag (--name), a valued option (--name VALUE or --name=VALUE; `repeatable`
  // collects every occurrence) and positional arguments (named for the help text).
  void flag(const std::string& name, const std::string& help);
  void option(const std::string& name, const std::string& metavar, const std::string& help,
              std::optional<std::string> default_value = std::nullopt, bool repeatable = false);
  void positional(const std::string& metavar, const std::string& help, int min_count = 1,
                  int max_count = 1);  // max_count < 0: unbounded

  // Parses argv (after the subcommand name). Returns false and fills `error` on a bad
  // command line; sets helpRequested() on --help/-h.
  bool parse(int argc, char** argv, std::string& error);
  // parse() plus the common reactions: prints the help (returns 0) or "isoquad <command>:
  // <error>" on stderr (returns 2); returns -1 when the command should go on.
  int parseOrExit(int argc, char** argv);
  bool helpRequested() const { return help_requested_; }
  std::string help() const;

  bool has(const std::string& name) const;  // flag given, or option given/defaulted
  std::string get(const std::string& name) const;  // option value ("" if absent)
  std::vector<std::string> getAll(const std::string& name) const;
  // Numeric readers: false + error message naming the option when not a finite number.
  bool getDouble(const std::string& name, double& out, std::string& error) const;
  bool getInt(const std::string& name, long& out, std::string& error) const;
  const std::vector<std::string>& positionals() const { return positional_values_; }

 private:
  struct Spec {
    std::string metavar, help;
    std::optional<std::string> default_value;
    bool takes_value = false, repeatable = false;
  };
  struct Positional {
    std::string metavar, help;
    int min_count, max_count;
  };
  // "; did you mean --NAME?" for the declared option nearest to an unknown `name`, or "".
  std::string suggestion(const std::string& name) const;
  std::string command_, synopsis_, description_;
  std::vector<std::string> order_;
  std::map<std::string, Spec> specs_;
  std::vector<Positional> positional_specs_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_values_;
  bool help_requested_ = false;
};

}  // namespace isoquad::cli
