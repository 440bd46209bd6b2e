#pragma once
// The error thrown for an input file the builder cannot use: the message names the file and
// says what is wrong (and where), so the CLI can print it as is and exit 1.
#include <stdexcept>
#include <string>

namespace isoquad {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& what)
      : std::runtime_error(file + ": " + what), file_(file) {}
  // The file the error is about.
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace isoquad
