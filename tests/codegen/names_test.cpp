// What a design puts into generated text is validated: the namespace and the header name.
#include <gtest/gtest.h>

#include "codegen/names.hpp"

namespace rotorforge::codegen {
namespace {

TEST(Names, IdentifiersAreAcceptedAsNamespaces) {
  for (const char* ok : {"paper_bsmc", "Quad2", "q", "my_ctrl_v3"}) EXPECT_EQ(namespace_problem(ok), "") << ok;
}

TEST(Names, KeywordsNonIdentifiersAndReservedNamesAreRejected) {
  for (const char* bad : {"", "2fast", "my-ctrl", "a b", "a::b", "namespace", "class", "float", "and", "co_await",
                          "_Quad", "_q", "my__ctrl", "std", "detail", "ctrl;int"})
    EXPECT_NE(namespace_problem(bad), "") << bad;
}

TEST(Names, PlainHeaderNamesAreAccepted) {
  for (const char* ok : {"paper_bsmc.hpp", "ctrl.h", "quad-v2.hpp", "a.b.hpp"}) EXPECT_EQ(header_name_problem(ok), "") << ok;
}

TEST(Names, HeaderNamesThatWouldLeaveTheFolderOrAreNotHeadersAreRejected) {
  for (const char* bad : {"", "../x.hpp", "sub/x.hpp", "/tmp/x.hpp", "a\\b.hpp", "..hpp", ".hidden.hpp", "x.cpp",
                          "x", "x.hpp.txt", ".hpp", "x y.hpp", "x\n.hpp"})
    EXPECT_NE(header_name_problem(bad), "") << bad;
}

TEST(Names, OnlyDoubleAndFloatAreScalars) {
  EXPECT_EQ(scalar_problem("double"), "");
  EXPECT_EQ(scalar_problem("float"), "");
  EXPECT_NE(scalar_problem("long double"), "");
  EXPECT_NE(scalar_problem("Float"), "");
}

}  // namespace
}  // namespace rotorforge::codegen
