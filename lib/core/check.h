// Always-on checks (OpenSpiel's SPIEL_CHECK_*): a failed check throws
// tadell::CheckError naming the file, line, expression and values, so a
// run fails with a message instead of producing wrong numbers.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace tadell {

class CheckError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// An error in the user's input (config, command line, files): reported
// without a stack of internals, exit status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace internal {
[[noreturn]] inline void CheckFailed(const char* file, int line, const std::string& what) {
  std::ostringstream os;
  os << file << ":" << line << ": check failed: " << what;
  throw CheckError(os.str());
}
}  // namespace internal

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
