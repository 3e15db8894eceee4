// What a spec string may contain before it reaches generated text (docs/bad-input.md, class
// 1 and 2). Names (scenario names) become file names (`<name>_bsmc.csv`, `<name>_tracking.png`),
// Markdown table cells and gnuplot titles, so they are held to an identifier-like set at load;
// free text (descriptions) may hold anything printable but no control character, which is
// what would end a line of a gnuplot script or a C++ comment. Text that reaches Markdown is
// escaped there as well (markdown_text), and gnuplot titles by gp_quote.
#pragma once

#include <cstddef>
#include <string>

namespace rotorforge {

// Longest name and description a spec may give (docs/spec.md, "Limits").
constexpr std::size_t kMaxNameLength = 64;
constexpr std::size_t kMaxDescriptionLength = 200;

// Empty when `name` is usable as a name that becomes part of a file name: 1 to kMaxNameLength
// characters of [A-Za-z0-9_.+-], starting with a letter or digit, without "..". Else the reason.
std::string name_problem(const std::string& name);

// Empty when `text` is one line of printable text (no byte below 0x20, no DEL) of at most
// kMaxDescriptionLength bytes. Else the reason.
std::string text_problem(const std::string& text);

// Empty when `name` is a plain file name inside a folder: not empty, no '/', no NUL, not "."
// or "..". The last line of defence of OutputDir::stage.
std::string plain_file_name_problem(const std::string& name);

// `text` for Markdown inline text: every ASCII punctuation character that Markdown or
// GitHub tables give a meaning (`*_[]<>|#!&\` and backquotes, ...) is backslash-escaped and
// control characters become spaces, so the text renders as written and never as markup or
// raw HTML.
std::string markdown_text(const std::string& text);

}  // namespace rotorforge
