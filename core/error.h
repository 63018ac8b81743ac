// Errors: user errors are exceptions naming the input; programmer errors are CHECK macros.
#pragma once

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace inkflow {

/// Bad user input: a missing or corrupt file, malformed JSON, a region off the
/// image, nonsense parameters. The message names the input and the problem.
/// The command line maps it to exit code 2.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& input, const std::string& problem)
      : std::runtime_error(input + ": " + problem), input_(input) {}
  /// The input (file path, option name, JSON key) the problem is about.
  const std::string& input() const { return input_; }

 private:
  std::string input_;
};

/// A failure while processing valid input (e.g. nothing could be extracted).
/// The command line maps it to exit code 1.
class ProcessingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An output that could not be written completely once opened (disk full, an
/// I/O error, a file-size limit): the run failed, the old file is kept. The
/// command line maps it to exit code 1.
class WriteError : public ProcessingError {
 public:
  WriteError(const std::string& output, const std::string& problem)
      : ProcessingError(output + ": " + problem), output_(output) {}
  const std::string& output() const { return output_; }

 private:
  std::string output_;
};

namespace detail {
[[noreturn]] inline void check_failed(const char* file, int line, const std::string& what) {
  std::cerr << "inkflow: internal check failed at " << file << ":" << line << ": " << what
            << std::endl;
  std::abort();
}
}  // namespace detail

}  // namespace inkflow

/// Programmer-error checks: print the failed condition (and operands) and abort.
#define INKFLOW_CHECK(cond)                                                  \
  do {                                                                       \
    if (!(cond)) ::inkflow::detail::check_failed(__FILE__, __LINE__, #cond); \
  } while (0)

#define INKFLOW_CHECK_OP(a, op, b)                                                        \
  do {                                                                                    \
    const auto& inkflow_a_ = (a);                                                         \
    const auto& inkflow_b_ = (b);                                                         \
    if (!(inkflow_a_ op inkflow_b_)) {                                                    \
      std::ostringstream inkflow_os_;                                                     \
      inkflow_os_ << #a " " #op " " #b " (" << inkflow_a_ << " vs " << inkflow_b_ << ")"; \
      ::inkflow::detail::check_failed(__FILE__, __LINE__, inkflow_os_.str());             \
    }                                                                                     \
  } while (0)

#define INKFLOW_CHECK_EQ(a, b) INKFLOW_CHECK_OP(a, ==, b)
#define INKFLOW_CHECK_LT(a, b) INKFLOW_CHECK_OP(a, <, b)
#define INKFLOW_CHECK_LE(a, b) INKFLOW_CHECK_OP(a, <=, b)
#define INKFLOW_CHECK_GT(a, b) INKFLOW_CHECK_OP(a, >, b)
#define INKFLOW_CHECK_GE(a, b) INKFLOW_CHECK_OP(a, >=, b)
