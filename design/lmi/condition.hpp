// One checked condition of an observer certificate: what it asserts, the number measured,
// and whether it holds. Conditions are reported in order; the first failing one is named.
#pragma once

#include <string>
#include <type_traits>
#include <utility>

namespace rotorforge::observer {

enum class Relation { less, greater, equal };

struct Condition {
  std::string name;     // stable identifier, e.g. "lyapunov_51"
  std::string meaning;  // what the condition asserts
  double value = 0.0;   // the measured number
  Relation relation = Relation::less;
  double limit = 0.0;  // passes iff value <relation> limit
  bool passed = false;
  std::string explanation;  // why it failed, in plain words (empty when it holds)
};

// Fills passed from value, relation and limit; explanation is kept only on failure.
Condition make_condition(std::string name, std::string meaning, double value, Relation relation,
                         double limit, std::string explanation_if_failed);

// The same with the explanation made only when the condition fails: a certificate checks
// some twenty conditions per answer and nearly all hold, and formatting their numbers was a
// measurable part of a small problem's design.
template <class Explain, class = std::enable_if_t<std::is_invocable_r_v<std::string, Explain&>>>
Condition make_condition(std::string name, std::string meaning, double value, Relation relation,
                         double limit, Explain&& explain_if_failed) {
  Condition c = make_condition(std::move(name), std::move(meaning), value, relation, limit, std::string());
  if (!c.passed) c.explanation = explain_if_failed();
  return c;
}

std::string relation_symbol(Relation r);

// A measured number in a condition's explanation: 6 significant digits (printf's %.6g).
std::string format_number(double v);

}  // namespace rotorforge::observer
