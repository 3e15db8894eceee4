// What spec text may become in generated files (docs/bad-input.md, classes 1 and 2), over
// generated strings: names hold to the file-name set, gnuplot strings never hold a line
// break, and Markdown text never renders as markup or raw HTML.
#include <gtest/gtest.h>

#include <random>
#include <regex>
#include <string>

#include "design/common/text_checks.hpp"
#include "design/report/gnuplot.hpp"
#include "design/report/html_report.hpp"

namespace rotorforge {
namespace {

std::string random_text(std::mt19937& rng, const std::string& alphabet, std::size_t max_len) {
  std::uniform_int_distribution<std::size_t> len(0, max_len), pick(0, alphabet.size() - 1);
  std::string s;
  for (std::size_t i = len(rng); i > 0; --i) s += alphabet[pick(rng)];
  return s;
}

// Every character class a name or description must refuse, and a NUL; the length comes from
// the array, so the string holds exactly these characters.
constexpr char kHostileChars[] = "abcXYZ019_.+-/\\ `'\"$@!|*[]()<>#&;:\n\r\t\x1b\x7f";
const std::string kHostileText = std::string(kHostileChars, sizeof kHostileChars - 1) + std::string(1, '\0');

TEST(TextChecks, NamesAreExactlyThePlainFileNameSubset) {
  std::mt19937 rng(7);
  const std::regex ok(R"([A-Za-z0-9][A-Za-z0-9_.+-]{0,63})");
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    const std::string s = random_text(rng, i % 2 ? "abZ09_.+-" : kHostileText, 12);
    const bool valid = std::regex_match(s, ok) && s.find("..") == std::string::npos;
    EXPECT_EQ(name_problem(s).empty(), valid) << '`' << s << '`';
    if (valid) {
      ++accepted;
      EXPECT_EQ(plain_file_name_problem(s + "_bsmc.csv"), "");
    }
  }
  EXPECT_GT(accepted, 1000);
  EXPECT_FALSE(name_problem(std::string(65, 'a')).empty());
}

TEST(TextChecks, DescriptionsRefuseEveryControlCharacter) {
  for (int c = 0; c < 256; ++c) {
    const std::string s = "before" + std::string(1, static_cast<char>(c)) + "after";
    EXPECT_EQ(text_problem(s).empty(), !(c < 0x20 || c == 0x7f)) << c;
  }
  EXPECT_FALSE(text_problem(std::string(201, 'a')).empty());
}

TEST(TextChecks, GnuplotStringsNeverEndTheLineTheyAreOn) {
  std::mt19937 rng(11);
  for (int i = 0; i < 5000; ++i) {
    const std::string q = report::gp_quote(random_text(rng, kHostileText, 40));
    ASSERT_GE(q.size(), 2u);
    EXPECT_EQ(q.front(), '\'');
    EXPECT_EQ(q.back(), '\'');
    for (char c : q) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7f) << q;
    // Inside, every quote is doubled: the literal ends only at its last character.
    const std::string inner = q.substr(1, q.size() - 2);
    for (std::size_t p = 0; (p = inner.find('\'', p)) != std::string::npos; p += 2) EXPECT_EQ(inner[p + 1], '\'') << q;
  }
}

TEST(TextChecks, MarkdownTextRendersAsWrittenNeverAsMarkupOrHtml) {
  std::mt19937 rng(13);
  const std::vector<std::string> seeds = {"<script>alert(1)</script>", "<img src=x onerror=alert(1)>", "[a](javascript:x)",
                                          "| a | b |", "**bold** _it_", "`code`", "# heading", "&lt;", "![i](x.png)"};
  for (int i = 0; i < 600; ++i) {
    const std::string s = i < static_cast<int>(seeds.size()) ? seeds[static_cast<std::size_t>(i)]
                                                              : random_text(rng, "<>ab/=&|*_`[]()!#", 24);
    const std::string html = report::markdown_to_html("Spec: " + markdown_text(s) + ".\n", "/nonexistent", "t");
    const std::string body = html.substr(html.find("<body>"));
    // The only tags are the page's own paragraph; nothing of the text became a tag, a link,
    // an image, code or emphasis.
    for (const char* tag : {"<script", "<img", "<a ", "<code", "<em", "<strong", "<table", "<h1"})
      EXPECT_EQ(body.find(tag), std::string::npos) << s << "\n" << body;
  }
}

}  // namespace
}  // namespace rotorforge
