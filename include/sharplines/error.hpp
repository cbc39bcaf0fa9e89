// Errors: one exception type for bad input (the command line turns it into one line on
// stderr and exit code 2). Anything else escaping is an internal failure (exit code 1).
#pragma once

#include <stdexcept>
#include <string>

namespace sharplines {

class InputError : public std::runtime_error {
 public:
  // `file` may be empty when the problem is not tied to a file (a bad parameter).
  InputError(std::string file, std::string reason)
      : std::runtime_error(file.empty() ? reason : file + ": " + reason),
        file_(std::move(file)),
        reason_(std::move(reason)) {}

  const std::string& file() const { return file_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::string reason_;
};

}  // namespace sharplines
