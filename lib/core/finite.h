// Finite or flagged (docs/results.md, "Finite results"): a number that must
// be finite (a policy, a Hessian, a basis, a code, a reward) and is not makes
// the run fail with a DivergenceError instead of reaching a result file as a
// bare nan or a null.
//
// The error is thrown where the value appears, saying what went non-finite
// (`what`); each layer above adds what it knows as it passes through:
// where it happened (a session, a curve, a presentation), the subject (PG or
// a method), the trial and the setting that likely caused it, so the message
// reads e.g.
//
//   pg.learning_rate=1e+100 likely made tadell diverge on trial 1,
//   presentation 5 (training task 2): the basis L is non-finite after the update
//
// It is an InputError (exit status 2): the numbers overflow because of the
// settings, not because of a bug, so the user has something to change.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/check.h"

namespace tadell {

class DivergenceError : public InputError {
 public:
  explicit DivergenceError(std::string what) : InputError(what), what_(std::move(what)) {
    Compose();
  }

  const char* what() const noexcept override { return message_.c_str(); }

  // Where it happened, outermost first once every layer has added its part
  // (each layer prepends: the innermost site is added first).
  DivergenceError& AddWhere(std::string where) {
    where_.insert(where_.begin(), std::move(where));
    Compose();
    return *this;
  }
  // PG, or the method whose learner or policy diverged; the first one set wins.
  DivergenceError& SetSubject(std::string subject) {
    if (subject_.empty()) subject_ = std::move(subject);
    Compose();
    return *this;
  }
  DivergenceError& SetTrial(int trial) {
    trial_ = trial;
    Compose();
    return *this;
  }
  // The settings that likely caused it ("pg.sigma=1e-100"), or, when none
  // stands out, a hint of what to look at.
  DivergenceError& SetCauses(std::vector<std::string> causes, std::string hint) {
    causes_ = std::move(causes);
    hint_ = std::move(hint);
    Compose();
    return *this;
  }

  const std::string& bare_what() const { return what_; }
  const std::string& subject() const { return subject_; }

 private:
  void Compose() {
    const std::string subject = subject_.empty() ? "the run" : subject_;
    std::string causes;
    for (std::size_t i = 0; i < causes_.size(); ++i)
      causes += (i == 0 ? "" : i + 1 == causes_.size() ? " and " : ", ") + causes_[i];
    std::string m =
        causes.empty() ? subject + " diverged" : causes + " likely made " + subject + " diverge";
    if (trial_ >= 0) m += " on trial " + std::to_string(trial_);
    for (std::size_t i = 0; i < where_.size(); ++i) m += (i == 0 ? " in " : ", ") + where_[i];
    m += ": " + what_;
    if (causes.empty() && !hint_.empty()) m += " (" + hint_ + ")";
    message_ = std::move(m);
  }

  std::string what_;
  std::vector<std::string> where_;
  std::string subject_;
  int trial_ = -1;
  std::vector<std::string> causes_;
  std::string hint_;
  std::string message_;
};

// Runs f(); a DivergenceError thrown by it gets where() added (where() is
// only called then, so the normal path builds no strings).
template <class F, class Where>
decltype(auto) AddingWhere(Where&& where, F&& f) {
  try {
    return f();
  } catch (DivergenceError& e) {
    e.AddWhere(where());
    throw;
  }
}

}  // namespace tadell
