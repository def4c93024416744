#pragma once
// The three kinds of error in teleopsim (docs/architecture.md, "Errors"), never mixed:
//  - programmer error: TELEOPSIM_CHECK aborts with a message (always armed, not assert);
//  - bad user input: InputError names the file and the field; the CLI prints what() on one
//    line and exits with code 2;
//  - runtime outcome (solver failure, lost link, left road, collision): a value in results.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace teleopsim {

class InputError : public std::runtime_error {
 public:
  // what() reads "FILE: FIELD: MESSAGE" (FIELD may be a line:column or a CLI option).
  InputError(const std::string& file, const std::string& field, const std::string& message)
      : std::runtime_error(Compose(file, field, message)), file_(file), field_(field) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  static std::string Compose(const std::string& file, const std::string& field, const std::string& message) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (!field.empty()) s += ": " + field;
    return s + ": " + message;
  }
  std::string file_, field_;
};

[[noreturn]] inline void CheckFailed(const char* expr, const char* file, int line, const char* msg) {
  std::fprintf(stderr, "teleopsim: internal error: %s (%s) at %s:%d\n", msg, expr, file, line);
  std::abort();
}

}  // namespace teleopsim

#define TELEOPSIM_CHECK(cond, msg)                                           \
  do {                                                                       \
    if (!(cond)) ::teleopsim::CheckFailed(#cond, __FILE__, __LINE__, (msg)); \
  } while (0)
