#pragma once
/// \file error.h
/// furrow's one exception type for invalid input. The CLI turns it into exit code 2.
///
/// Messages name the file (or object), the field and the bad value, as in
/// "demo.csv: row 7, column 'x': expected a number, got 'abc'".
/// Never thrown from a stepping loop: those return a status instead.

#include <stdexcept>
#include <string>

namespace furrow {

/// Invalid user input (file, argument, model or target). Exit code 2 at the CLI.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace furrow
