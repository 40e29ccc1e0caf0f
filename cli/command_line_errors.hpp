#pragma once
// The command line's mistakes in the words of every other raystep error,
//   error: command line: at --dpth: expected an option of raystep render, found "--dpth";
//          did you mean --depth?
// rather than CLI11's own ("The following arguments were not expected: 3 --dpth"), with a
// did-you-mean for mistyped options, commands and the values of enum-like options.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace raystep::cli {

// A validator for an option that takes one of `names` (--stage, --accel, ...): a value not
// among them is refused with the list and, when one is close, a suggestion
// ("expected one of primary, frames, ..., found "shadws"; did you mean shadows?").
CLI::Validator one_of(std::vector<std::string> names);

// The message for a parse error of `app` (the whole program, `program` its name), without the
// leading "error: ": "command line: at PLACE: expected ..., found ...[; did you mean ...?]".
// Not for --help and --version, which CLI11 handles (app.exit).
std::string command_line_error(const CLI::ParseError& error, const CLI::App& app,
                               const std::string& program);

}  // namespace raystep::cli
