#include <gtest/gtest.h>

#include "design/common/errors.hpp"
#include "design/sim/input_replay.hpp"

namespace rotorforge::sim {
namespace {

void expect_error(const std::string& csv, int line, const std::string& field) {
  try {
    parse_input_csv(csv, "U.csv");
    FAIL() << "accepted: " << csv;
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find("U.csv"), std::string::npos);
  }
}

TEST(InputCsv, ParsesRowsWithTheContractHeader) {
  const auto rows = parse_input_csv("t,U1,U2,U3,U4\n0,0,0,0,9.81\n1.5, 0.1,0,0,10\n", "U.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].t, 1.5);
  EXPECT_EQ(rows[1].u[0], 0.1);
}

TEST(InputCsv, RejectsBadRowsNamingLineAndColumn) {
  expect_error("", 0, "header");
  expect_error("t,U1,U2,U3\n", 1, "header");
  expect_error("t,U1,U2,U3,U5\n", 1, "header");
  expect_error("t,U1,U2,U3,U4\n", 0, "rows");
  expect_error("t,U1,U2,U3,U4\n0,0,0,0\n", 2, "row");
  expect_error("t,U1,U2,U3,U4\n0,0,x,0,9.81\n", 2, "U2");
  expect_error("t,U1,U2,U3,U4\n0,0,0,0,nan\n", 2, "U4");
  expect_error("t,U1,U2,U3,U4\n0,0,0,0,9.81\n0,0,0,0,9.81\n", 3, "t");
  expect_error("t,U1,U2,U3,U4\n-1,0,0,0,9.81\n", 2, "t");
}

TEST(InputReplay, HoldsEachRowUntilTheNext) {
  InputReplay r(parse_input_csv("t,U1,U2,U3,U4\n0,0,0,0,9.81\n0.002,0,0,0,12\n", "U.csv"), paper_vehicle<double>(),
                0.001);
  const double x[12] = {};
  const Reference<double> ref{};
  EXPECT_DOUBLE_EQ(r.update(x, ref).u[3], 9.81);  // t = 0
  EXPECT_DOUBLE_EQ(r.update(x, ref).u[3], 9.81);  // t = 0.001
  EXPECT_DOUBLE_EQ(r.update(x, ref).u[3], 12.0);  // t = 0.002
  EXPECT_DOUBLE_EQ(r.update(x, ref).u[3], 12.0);
}

}  // namespace
}  // namespace rotorforge::sim
