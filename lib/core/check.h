// Always-on checks (OpenSpiel's SPIEL_CHECK_*): a failed check throws
// tadell::CheckError naming the file, line, expression and values, so a
// run fails with a message instead of producing wrong numbers.
#pragma once

#include <exception>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace tadell {

// A failed internal check: a bug, not the user's input. what() is
// "<file>:<line>: check failed: <check>"; the parts are fields too.
class CheckError : public std::logic_error {
 public:
  CheckError(std::string file, int line, std::string check)
      : std::logic_error(file + ":" + std::to_string(line) + ": check failed: " + check),
        file_(std::move(file)),
        line_(line),
        check_(std::move(check)) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& check() const { return check_; }

 private:
  std::string file_;
  int line_;
  std::string check_;
};

// An error in the user's input (config, command line, files): reported
// without a stack of internals, exit status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace internal {
[[noreturn]] inline void CheckFailed(const char* file, int line, const std::string& what) {
  throw CheckError(file, line, what);
}
}  // namespace internal

// The one line a user sees for an error: its message, except that a failed
// internal check reads "internal error: <check> (please report; at
// file.cc:line)", without the build's source path.
inline std::string ErrorText(const std::exception& e) {
  const auto* check = dynamic_cast<const CheckError*>(&e);
  if (check == nullptr) return e.what();
  std::string where = check->file();
  if (const std::size_t slash = where.find_last_of('/'); slash != std::string::npos)
    where = where.substr(slash + 1);
  return "internal error: " + check->check() + " (please report; at " + where + ":" +
         std::to_string(check->line()) + ")";
}

}  // namespace tadell

#define TADELL_CHECK(cond)                                                   \
  do {                                                                       \
    if (!(cond)) ::tadell::internal::CheckFailed(__FILE__, __LINE__, #cond); \
  } while (0)

#define TADELL_CHECK_MSG(cond, msg)                                                \
  do {                                                                             \
    if (!(cond)) {                                                                 \
      std::ostringstream tadell_check_os_;                                         \
      tadell_check_os_ << #cond << " (" << msg << ")";                             \
      ::tadell::internal::CheckFailed(__FILE__, __LINE__, tadell_check_os_.str()); \
    }                                                                              \
  } while (0)

#define TADELL_CHECK_OP(a, op, b)                                                            \
  do {                                                                                       \
    const auto& tadell_a_ = (a);                                                             \
    const auto& tadell_b_ = (b);                                                             \
    if (!(tadell_a_ op tadell_b_)) {                                                         \
      std::ostringstream tadell_check_os_;                                                   \
      tadell_check_os_ << #a " " #op " " #b " (" << tadell_a_ << " vs " << tadell_b_ << ")"; \
      ::tadell::internal::CheckFailed(__FILE__, __LINE__, tadell_check_os_.str());           \
    }                                                                                        \
  } while (0)

#define TADELL_CHECK_EQ(a, b) TADELL_CHECK_OP(a, ==, b)
#define TADELL_CHECK_LT(a, b) TADELL_CHECK_OP(a, <, b)
#define TADELL_CHECK_LE(a, b) TADELL_CHECK_OP(a, <=, b)
#define TADELL_CHECK_GT(a, b) TADELL_CHECK_OP(a, >, b)
#define TADELL_CHECK_GE(a, b) TADELL_CHECK_OP(a, >=, b)
