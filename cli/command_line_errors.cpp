#include "command_line_errors.hpp"

#include <optional>

#include "core/did_you_mean.hpp"
#include "core/error.hpp"
#include "core/named_values.hpp"  // joined

namespace raystep::cli {

namespace {

std::string suggestion(const std::optional<std::string>& meant) {
  return meant ? "; did you mean " + *meant + "?" : "";
}

// The message of an InputError at `place` of the command line, as the other errors read.
std::string message(const std::string& place, const std::string& expected,
                    const std::string& found) {
  return InputError("command line", place, expected, found).what();
}

// The subcommand the words chose (render, trace, ...), or the program itself.
const CLI::App& chosen(const CLI::App& app) {
  const auto subs = app.get_subcommands();
  return subs.empty() ? app : *subs.front();
}

std::string name_of(const CLI::App& app, const std::string& program) {
  return app.get_parent() ? program + " " + app.get_name() : program;
}

// The long names of the options of `app` and of the program above it (--help), without the
// dashes: what a mistyped option is compared with (a one-letter option is close to them all).
std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* a = &app; a; a = a->get_parent()) {
    for (const CLI::Option* o : a->get_options()) {
      for (const auto& l : o->get_lnames()) names.push_back(l);
    }
  }
  return names;
}

std::vector<std::string> command_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  return names;
}

// "--dpth=3" -> "dpth", "-x" -> "x"; with the dashes it was written with in `dashes`.
std::string bare_option(const std::string& word, std::string* dashes) {
  const size_t start = word.rfind("--", 0) == 0 ? 2 : 1;
  *dashes = word.substr(0, start);
  return word.substr(
      start, word.find('=') == std::string::npos ? std::string::npos : word.find('=') - start);
}

std::string unknown_option(const std::string& word, const CLI::App& where,
                           const std::string& program) {
  std::string dashes;
  const std::string bare = bare_option(word, &dashes);
  std::optional<std::string> meant;
  if (bare.size() > 1) meant = did_you_mean(bare, option_names(where));
  if (meant) *meant = "--" + *meant;
  return message(dashes + bare,
                 "an option of " + name_of(where, program) + " (" + name_of(where, program) +
                     " --help lists them)",
                 "\"" + excerpt(word) + "\"") +
         suggestion(meant);
}

std::string unexpected_words(const CLI::App& app, const std::string& program) {
  const CLI::App& where = chosen(app);
  std::vector<std::string> extras = where.remaining();
  if (extras.empty()) extras = app.remaining();
  // No command chosen and the first word none: that word is the mistake ("raystep rendr").
  if (&where == &app && !command_names(app).empty() && !extras.empty() &&
      extras.front()[0] != '-') {
    return message(excerpt(extras.front()), "a command (" + joined(command_names(app)) + ")",
                   "\"" + excerpt(extras.front()) + "\"") +
           suggestion(did_you_mean(extras.front(), command_names(app)));
  }
  for (const auto& w : extras) {
    if (w.size() > 1 && w[0] == '-') return unknown_option(w, where, program);
  }
  if (extras.empty()) {
    return message("", "the arguments " + name_of(where, program) + " takes", "others");
  }
  return message(excerpt(extras.front()),
                 "no more arguments (" + name_of(where, program) + " --help lists what it takes)",
                 "\"" + excerpt(extras.front()) + "\"");
}

// CLI11 writes most of its messages as "NAME: what went wrong".
bool split_name(const std::string& text, std::string* name, std::string* rest) {
  const size_t colon = text.find(": ");
  if (colon == std::string::npos || colon == 0) return false;
  *name = text.substr(0, colon);
  if (name->find(' ') != std::string::npos) return false;
  *rest = text.substr(colon + 2);
  return true;
}

// CLI11's fixed wordings as "expected ..., found ...":
//   "Value 65 not in range 1 to 64"        (CLI::Range)       -> a number from 1 to 64, found 65
//   "1 required INT:INT in [1 - 64] missing" (no value given)  -> a value (INT ...), found none
//   "At least 4 required but received 2"   (--region 1,2)     -> 4 values, found 2
// Anything else is kept as CLI11 wrote it.
std::string reworded(const std::string& what) {
  const auto between = [&what](const std::string& a, const std::string& b, std::string* out) {
    const size_t start = what.find(a);
    if (start == std::string::npos) return false;
    const size_t end = b.empty() ? what.size() : what.find(b, start + a.size());
    if (end == std::string::npos) return false;
    *out = what.substr(start + a.size(), end - start - a.size());
    return true;
  };
  std::string value, range, type, count, received;
  if (what.rfind("Value ", 0) == 0 && between("Value ", " not in range ", &value) &&
      between(" not in range ", "", &range)) {
    return "expected a number from " + range + ", found " + excerpt(value);
  }
  if (what.ends_with(" missing") && between(" required ", " missing", &type)) {
    return "expected a value (" + type + "), found none";
  }
  if (what.rfind("At least ", 0) == 0 && between("At least ", " required", &count) &&
      between("received ", "", &received)) {
    return "expected " + count + " values, found " + received;
  }
  return what;
}

}  // namespace

CLI::Validator one_of(std::vector<std::string> names) {
  const std::string description = "{" + joined(names) + "}";
  return CLI::Validator(
      [names = std::move(names)](std::string& input) -> std::string {
        for (const auto& n : names) {
          if (n == input) return "";
        }
        return "expected one of " + joined(names) + ", found \"" + excerpt(input) + "\"" +
               suggestion(did_you_mean(input, names));
      },
      description);
}

std::string command_line_error(const CLI::ParseError& error, const CLI::App& app,
                               const std::string& program) {
  const std::string what = error.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&error)) return unexpected_words(app, program);
  if (dynamic_cast<const CLI::RequiredError*>(&error)) {
    if (what.rfind("A subcommand", 0) == 0 && app.get_subcommands().empty()) {
      // No command, or a word that is none: "raystep rendr scene.json".
      if (!app.remaining().empty()) return unexpected_words(app, program);
      return message(
          "", "a command (" + joined(command_names(app)) + "; " + program + " --help says more)",
          "none");
    }
    const std::string suffix = " is required";
    if (what.size() > suffix.size() && what.ends_with(suffix)) {
      const std::string name = what.substr(0, what.size() - suffix.size());
      return message(name, name[0] == '-' ? "a value (it is required)" : "a " + name + " file",
                     "none");
    }
  }
  // "Could not convert: --aa = maybe": a flag or number given a value it cannot be.
  const std::string unconvertible = "Could not convert: ";
  if (what.rfind(unconvertible, 0) == 0 && what.find(" = ") != std::string::npos) {
    const size_t equals = what.find(" = ");
    return message(what.substr(unconvertible.size(), equals - unconvertible.size()),
                   "a value of the option's kind (--help shows it)",
                   "\"" + excerpt(what.substr(equals + 3)) + "\"");
  }
  std::string name, rest;
  if (split_name(what, &name, &rest)) {
    rest = reworded(rest);
    if (rest.rfind("expected ", 0) == 0) return message(name, rest.substr(9), "");
    return "command line: at " + name + ": " + rest;
  }
  return "command line: " + what;
}

}  // namespace raystep::cli
