#include "design/lmi/condition.hpp"

#include <cstdio>

namespace rotorforge::observer {

Condition make_condition(std::string name, std::string meaning, double value, Relation relation,
                         double limit, std::string explanation_if_failed) {
  Condition c;
  c.name = std::move(name);
  c.meaning = std::move(meaning);
  c.value = value;
  c.relation = relation;
  c.limit = limit;
  switch (relation) {
    case Relation::less:
      c.passed = value < limit;
      break;
    case Relation::greater:
      c.passed = value > limit;
      break;
    case Relation::equal:
      c.passed = value == limit;
      break;
  }
  // NaN compares false above, so a non-finite measurement never passes.
  if (!c.passed) c.explanation = std::move(explanation_if_failed);
  return c;
}

std::string relation_symbol(Relation r) {
  switch (r) {
    case Relation::less:
      return "<";
    case Relation::greater:
      return ">";
    case Relation::equal:
      return "==";
  }
  return "?";
}

// snprintf rather than a stream: every condition's explanation is formatted when the condition
// is made, and a stream's construction was the largest cost of a small problem's certificate.
std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace rotorforge::observer
