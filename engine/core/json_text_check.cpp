#include "core/json_text_check.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <unordered_set>
#include <vector>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/text_position.hpp"

namespace raystep {

namespace {

// One open array or object, and where the scan is inside it (for the JSON pointer).
struct Container {
  bool is_object = false;
  bool expecting_key = false;  // objects: the next string is a member name
  size_t index = 0;            // arrays: the element being read
  std::string key;             // objects: the member being read
  std::unordered_set<std::string> keys;
};

// The JSON pointer of the value being read: one token per open container.
std::string pointer_of(const std::vector<Container>& open) {
  std::string p;
  for (const Container& c : open) {
    p += "/" + (c.is_object ? json_pointer_token(excerpt(c.key)) : std::to_string(c.index));
  }
  return p.empty() ? "/" : p;
}

void append_utf8(std::string& out, unsigned code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (code >> 18));
    out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

// A member name as the parser will store it, escapes decoded, so that "a" and "\u0061" are
// found to be the same name. `raw` is the text between the quotes.
std::string decoded_name(const std::string& raw) {
  if (raw.find('\\') == std::string::npos) return raw;
  std::string out;
  for (size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] != '\\' || i + 1 >= raw.size()) {
      out += raw[i];
      continue;
    }
    const char e = raw[++i];
    switch (e) {
      case 'b':
        out += '\b';
        break;
      case 'f':
        out += '\f';
        break;
      case 'n':
        out += '\n';
        break;
      case 'r':
        out += '\r';
        break;
      case 't':
        out += '\t';
        break;
      case 'u': {
        if (i + 4 >= raw.size()) return raw;  // cut short: the parser reports it
        unsigned code =
            static_cast<unsigned>(std::strtoul(raw.substr(i + 1, 4).c_str(), nullptr, 16));
        i += 4;
        // A surrogate pair is one character.
        if (code >= 0xD800 && code < 0xDC00 && i + 6 < raw.size() && raw[i + 1] == '\\' &&
            raw[i + 2] == 'u') {
          const unsigned low =
              static_cast<unsigned>(std::strtoul(raw.substr(i + 3, 4).c_str(), nullptr, 16));
          if (low >= 0xDC00 && low < 0xE000) {
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
            i += 6;
          }
        }
        append_utf8(out, code);
        break;
      }
      default:
        out += e;  // \" \\ \/
    }
  }
  return out;
}

// RFC 8259 asks for UTF-8. The first two bytes of a JSON text tell UTF-16 and UTF-32 apart,
// with or without a byte-order mark, since its first character is ASCII.
void check_encoding(const std::string& text, const std::string& file) {
  auto byte = [&](size_t i) {
    return i < text.size() ? static_cast<unsigned char>(text[i]) : 0x100u;
  };
  std::string found;
  if (byte(0) == 0xFF && byte(1) == 0xFE) {
    found = byte(2) == 0 && byte(3) == 0 ? "UTF-32 text (little-endian, with a byte-order mark)"
                                         : "UTF-16 text (little-endian, with a byte-order mark)";
  } else if (byte(0) == 0xFE && byte(1) == 0xFF) {
    found = "UTF-16 text (big-endian, with a byte-order mark)";
  } else if (byte(0) == 0 && byte(1) == 0 && byte(2) == 0xFE && byte(3) == 0xFF) {
    found = "UTF-32 text (big-endian, with a byte-order mark)";
  } else if (text.size() >= 2 && byte(0) == 0 && byte(1) != 0) {
    found = "UTF-16 text (big-endian)";
  } else if (text.size() >= 2 && byte(0) != 0 && byte(1) == 0) {
    found = "UTF-16 text (little-endian)";
  }
  if (!found.empty()) {
    throw InputError(file, "line 1, column 1", "UTF-8 text (save the file as UTF-8)", found);
  }
}

// Scans a number from text[i]; returns the index after it. Only a number whose decimal
// exponent could pass 308 is converted, so the common short numbers cost one pass of the loop.
size_t check_number(const std::string& text, size_t i, const std::string& file,
                    const std::vector<Container>& open) {
  const size_t start = i;
  size_t digits_before_point = 0;
  bool in_mantissa = true, after_point = false;
  long exponent = 0;
  int exponent_sign = 1;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c >= '0' && c <= '9') {
      if (in_mantissa && !after_point)
        ++digits_before_point;
      else if (!in_mantissa && exponent < 100000)
        exponent = exponent * 10 + (c - '0');
    } else if (c == '.' && in_mantissa) {
      after_point = true;
    } else if ((c == 'e' || c == 'E') && in_mantissa) {
      in_mantissa = false;
    } else if ((c == '+' || c == '-') && (i == start || text[i - 1] == 'e' || text[i - 1] == 'E')) {
      if (!in_mantissa && c == '-') exponent_sign = -1;
    } else {
      break;
    }
  }
  const long magnitude = static_cast<long>(digits_before_point) + exponent_sign * exponent;
  if (magnitude > 300) {
    const std::string token = text.substr(start, i - start);
    errno = 0;
    const double x = std::strtod(token.c_str(), nullptr);
    if (errno == ERANGE && std::isinf(x)) {
      throw InputError(file, line_and_column(text, start) + " (" + pointer_of(open) + ")",
                       "a number that fits in a double (magnitude below 1.8e308)", excerpt(token));
    }
  }
  return i;
}

}  // namespace

std::string json_pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

void check_json_text(const std::string& text, const std::string& file, int max_depth) {
  check_encoding(text, file);
  std::vector<Container> open;
  auto place = [&](size_t at) { return line_and_column(text, at) + " (" + pointer_of(open) + ")"; };
  size_t i = 0;
  // One Ctrl-C must stop the check of a file of hundreds of megabytes.
  for (uint32_t steps = 0; i < text.size(); ++steps) {
    if ((steps & 0xfffff) == 0xfffff && interrupt_requested())
      throw InputError(file, "", "the file to be read", "interrupted");
    const char c = text[i];
    switch (c) {
      case '\0':
        throw InputError(file, place(i), "text without NUL bytes (JSON has none)", "a NUL byte");
      case '"': {
        // A string: to its closing quote, past escaped ones.
        const size_t begin = i + 1;
        size_t end = begin;
        while (end < text.size() && text[end] != '"') {
          if (text[end] == '\0') {
            throw InputError(file, place(end), "text without NUL bytes (JSON has none)",
                             "a NUL byte inside a string");
          }
          end += text[end] == '\\' ? 2 : 1;
        }
        if (end >= text.size()) return;  // unterminated: the parser reports it
        if (!open.empty() && open.back().is_object && open.back().expecting_key) {
          Container& object = open.back();
          std::string name = decoded_name(text.substr(begin, end - begin));
          if (!object.keys.insert(name).second) {
            object.key = name;
            throw InputError(file, place(i), "each member name once in an object",
                             "\"" + excerpt(name) + "\" a second time");
          }
          object.key = std::move(name);
          object.expecting_key = false;
        }
        i = end + 1;
        break;
      }
      case '{':
      case '[':
        if (static_cast<int>(open.size()) >= max_depth) {
          throw InputError(
              file, place(i),
              "arrays and objects nested at most " + std::to_string(max_depth) + " deep",
              "deeper nesting");
        }
        open.emplace_back();
        open.back().is_object = c == '{';
        open.back().expecting_key = c == '{';
        ++i;
        break;
      case '}':
      case ']':
        if (open.empty() || open.back().is_object != (c == '}')) return;  // the parser reports it
        open.pop_back();
        ++i;
        break;
      case ',':
        if (!open.empty()) {
          if (open.back().is_object)
            open.back().expecting_key = true;
          else
            ++open.back().index;
        }
        ++i;
        break;
      default:
        if (c == '-' || (c >= '0' && c <= '9'))
          i = check_number(text, i, file, open);
        else
          ++i;
    }
  }
}

}  // namespace raystep
