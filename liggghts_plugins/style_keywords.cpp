// The plugin styles' keyword layer (see style_keywords.h).
#include "style_keywords.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace erodem::plugins {

namespace {

std::string join(const std::vector<std::string>& words, const char* sep = ", ") {
  std::string out;
  for (const auto& w : words)
    out += (out.empty() ? "" : sep) + w;
  return out;
}

// Shortest text that reads back as the same double (limits such as 0 or 1).
std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", x);
  return buf;
}

// "R > 0", "T >= 0", "0 < X <= 1", "X".
std::string range_text(const ValueSpec& v) {
  const bool has_min = std::isfinite(v.min);
  const bool has_max = std::isfinite(v.max);
  std::string text;
  if (has_min && has_max) {
    text = number_text(v.min) + (v.min_open ? " < " : " <= ") + v.placeholder +
           (v.max_open ? " < " : " <= ") + number_text(v.max);
  } else if (has_min) {
    text = v.placeholder + (v.min_open ? " > " : " >= ") + number_text(v.min);
  } else if (has_max) {
    text = v.placeholder + (v.max_open ? " < " : " <= ") + number_text(v.max);
  } else {
    text = v.placeholder;
  }
  return text;
}

// The range without the placeholder, for error messages: "> 0", "in 0 < X <= 1", "".
std::string bound_text(const ValueSpec& v) {
  const bool has_min = std::isfinite(v.min);
  const bool has_max = std::isfinite(v.max);
  if (has_min && has_max) return "in " + range_text(v);
  if (has_min || has_max) return range_text(v).substr(v.placeholder.size() + 1);
  return "";
}

std::string value_text(const ValueSpec& v) {
  switch (v.kind) {
  case ValueKind::Choice: {
    std::vector<std::string> quoted;
    for (const auto& c : v.choices)
      quoted.push_back("`" + c + "`");
    return join(quoted);
  }
  case ValueKind::Literal:
    return "`" + v.placeholder + "`";
  case ValueKind::Real:
  case ValueKind::Integer:
    return range_text(v);
  default:
    return v.placeholder;
  }
}

// What a value may be, for error messages.
std::string allowed(const ValueSpec& v, const std::string& units) {
  const std::string unit = units.empty() || units == "-" ? "" : " [" + units + "]";
  const std::string bound = bound_text(v);
  switch (v.kind) {
  case ValueKind::Choice:
    return "valid: " + join(v.choices);
  case ValueKind::Literal:
    return "expected '" + v.placeholder + "'";
  case ValueKind::Real:
    return "must be a number" + (bound.empty() ? "" : " " + bound) + unit;
  case ValueKind::Integer:
    return "must be an integer" + (bound.empty() ? "" : " " + bound);
  case ValueKind::Pattern:
    return "must be a file name pattern with exactly one '*'";
  case ValueKind::Path:
    return "must be a file name";
  case ValueKind::Word:
    return "must be a word";
  }
  return "";
}

bool in_range(double x, const ValueSpec& v) {
  if (v.min_open ? !(x > v.min) : !(x >= v.min)) return false;
  if (v.max_open ? !(x < v.max) : !(x <= v.max)) return false;
  return true;
}

// The syntax of one keyword with its values, for messages: "file PATH every N".
std::string usage(const KeywordSpec& k) {
  std::string text = k.name;
  for (const auto& v : k.values)
    text += " " + (v.kind == ValueKind::Choice ? join(v.choices, "|") : v.placeholder);
  if (k.repeat_last && !k.values.empty()) text += " [" + k.values.back().placeholder + " ...]";
  return text;
}

class Parser {
public:
  Parser(const std::string& style, const std::vector<KeywordSpec>& specs)
      : style_(style), specs_(specs) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw KeywordError(style_ + ": " + what);
  }

  int find(const std::string& name) const {
    for (size_t i = 0; i < specs_.size(); ++i)
      if (specs_[i].name == name) return static_cast<int>(i);
    return -1;
  }

  std::string names() const {
    std::vector<std::string> all;
    for (const auto& k : specs_)
      all.push_back(k.name);
    return join(all);
  }

  // Checks one word against its value spec.
  Value convert(const KeywordSpec& k, size_t slot, const std::string& text) const {
    const ValueSpec& v = k.values[slot];
    // "drag 'x'" for single-value keywords, "file N 'x'" for the later values of several.
    const std::string what =
        k.name + (k.values.size() > 1 && v.kind != ValueKind::Literal ? " " + v.placeholder : "") +
        " '" + text + "'";
    Value out;
    out.word = text;
    switch (v.kind) {
    case ValueKind::Choice:
      if (std::find(v.choices.begin(), v.choices.end(), text) == v.choices.end())
        fail(what + " unknown; " + allowed(v, k.units));
      break;
    case ValueKind::Literal:
      if (text != v.placeholder) fail(k.name + ": " + allowed(v, k.units) + " (" + usage(k) +
                                      "), got '" + text + "'");
      break;
    case ValueKind::Real: {
      char* end = nullptr;
      errno = 0;
      out.number = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(out.number) ||
          !in_range(out.number, v))
        fail(what + " invalid; " + allowed(v, k.units));
      break;
    }
    case ValueKind::Integer: {
      char* end = nullptr;
      errno = 0;
      out.integer = std::strtoll(text.c_str(), &end, 10);
      out.number = static_cast<double>(out.integer);
      // Steps and counts: also within an int.
      if (end == text.c_str() || *end != '\0' || errno == ERANGE || !in_range(out.number, v) ||
          out.integer > INT_MAX || out.integer < INT_MIN)
        fail(what + " invalid; " + allowed(v, k.units));
      break;
    }
    case ValueKind::Pattern: {
      const size_t star = text.find('*');
      if (star == std::string::npos || text.find('*', star + 1) != std::string::npos)
        fail(what + " invalid; " + allowed(v, k.units));
      break;
    }
    case ValueKind::Path:
    case ValueKind::Word:
      break;
    }
    return out;
  }

  // Words of keyword `k` starting at arg[i]; returns the index after them.
  int values(const KeywordSpec& k, const std::vector<std::string>& words, int i,
             Values& out) const {
    const int n = static_cast<int>(words.size());
    for (size_t slot = 0; slot < k.values.size(); ++slot) {
      // A keyword of this table where a value should be (other than a literal) means the value
      // is missing: `impacts file ...`.
      const bool missing = i >= n || (k.values[slot].kind != ValueKind::Literal &&
                                      find(words[i]) >= 0);
      if (missing) {
        if (k.values.size() == 1)
          fail("keyword '" + k.name + "' needs a value; " + allowed(k.values[0], k.units));
        fail("keyword '" + k.name + "' takes " + usage(k) + "; missing " +
             (k.values[slot].kind == ValueKind::Literal ? "'" + k.values[slot].placeholder + "'"
                                                        : k.values[slot].placeholder) +
             (k.values[slot].kind == ValueKind::Literal ? ""
                                                        : " (" +
                                                              allowed(k.values[slot], k.units) +
                                                              ")"));
      }
      out.push_back(convert(k, slot, words[i++]));
    }
    if (k.repeat_last && !k.values.empty()) {
      while (i < n && find(words[i]) < 0)
        out.push_back(convert(k, k.values.size() - 1, words[i++]));
    }
    return i;
  }

  std::vector<ParsedKeyword> parse(int narg, char** arg) const {
    std::vector<ParsedKeyword> parsed;
    for (size_t r = 0; r < specs_.size(); ++r) {
      const KeywordSpec& k = specs_[r];
      if (k.default_value.empty()) continue;
      std::vector<std::string> words;
      std::string w;
      for (char c : k.default_value + " ") {
        if (c != ' ') {
          w += c;
        } else if (!w.empty()) {
          words.push_back(w);
          w.clear();
        }
      }
      ParsedKeyword p{static_cast<int>(r), {}};
      if (values(k, words, 0, p.values) != static_cast<int>(words.size()))
        throw std::logic_error(style_ + ": default of '" + k.name + "' does not parse");
      parsed.push_back(std::move(p));
    }

    const std::vector<std::string> words(arg, arg + std::max(narg, 0));
    std::vector<bool> seen(specs_.size(), false);
    int i = 0;
    while (i < static_cast<int>(words.size())) {
      const int r = find(words[i]);
      if (r < 0) fail("unknown keyword '" + words[i] + "'; valid: " + names());
      if (seen[r]) fail("keyword '" + words[i] + "' given twice");
      seen[r] = true;
      ParsedKeyword p{r, {}};
      i = values(specs_[r], words, i + 1, p.values);
      parsed.push_back(std::move(p));
    }
    for (size_t r = 0; r < specs_.size(); ++r) {
      if (specs_[r].required && !seen[r])
        fail("keyword '" + specs_[r].name + "' is required: " + usage(specs_[r]) + " (" +
             specs_[r].help + ")");
    }
    return parsed;
  }

private:
  const std::string& style_;
  const std::vector<KeywordSpec>& specs_;
};

ValueSpec make(ValueKind kind, const char* placeholder) {
  ValueSpec v;
  v.kind = kind;
  v.placeholder = placeholder;
  return v;
}

} // namespace

ValueSpec word(const char* placeholder) { return make(ValueKind::Word, placeholder); }
ValueSpec path(const char* placeholder) { return make(ValueKind::Path, placeholder); }
ValueSpec pattern(const char* placeholder) { return make(ValueKind::Pattern, placeholder); }
ValueSpec literal(const char* word) { return make(ValueKind::Literal, word); }

ValueSpec choice(std::vector<std::string> words) {
  ValueSpec v = make(ValueKind::Choice, "");
  v.choices = std::move(words);
  return v;
}

ValueSpec positive(const char* placeholder) {
  ValueSpec v = make(ValueKind::Real, placeholder);
  v.min = 0.0;
  v.min_open = true;
  return v;
}

ValueSpec non_negative(const char* placeholder) {
  ValueSpec v = make(ValueKind::Real, placeholder);
  v.min = 0.0;
  return v;
}

ValueSpec integer_at_least(const char* placeholder, long long min) {
  ValueSpec v = make(ValueKind::Integer, placeholder);
  v.min = static_cast<double>(min);
  return v;
}

std::string value_syntax(const KeywordSpec& k) {
  std::vector<std::string> parts;
  for (const auto& v : k.values)
    parts.push_back(value_text(v));
  if (k.repeat_last && !k.values.empty())
    parts.push_back("[" + k.values.back().placeholder + " ...]");
  return join(parts, " ");
}

std::string default_cell(const KeywordSpec& k) {
  if (!k.default_value.empty()) return "`" + k.default_value + "`";
  if (k.required) return "(required)";
  return k.default_text;
}

std::vector<ParsedKeyword> parse_keywords(const std::string& style,
                                          const std::vector<KeywordSpec>& specs, int narg,
                                          char** arg) {
  return Parser(style, specs).parse(narg, arg);
}

void print_keyword_table(std::FILE* out, const std::vector<KeywordSpec>& specs,
                         const char* indent) {
  if (out == nullptr) return;
  std::vector<std::vector<std::string>> rows = {{"keyword", "value", "units", "default", "meaning"}};
  for (const auto& k : specs) {
    std::string value = value_syntax(k);
    value.erase(std::remove(value.begin(), value.end(), '`'), value.end());
    std::string def = default_cell(k);
    def.erase(std::remove(def.begin(), def.end(), '`'), def.end());
    rows.push_back({k.name, value, k.units, def, k.help});
  }
  size_t width[4] = {0, 0, 0, 0};
  for (const auto& row : rows)
    for (int c = 0; c < 4; ++c)
      width[c] = std::max(width[c], row[c].size());
  for (const auto& row : rows) {
    std::fprintf(out, "%s", indent);
    for (int c = 0; c < 4; ++c)
      std::fprintf(out, "%-*s  ", static_cast<int>(width[c]), row[c].c_str());
    std::fprintf(out, "%s\n", row[4].c_str());
  }
}

void print_keyword_tsv(std::FILE* out, const std::string& style,
                       const std::vector<KeywordSpec>& specs) {
  for (const auto& k : specs) {
    std::fprintf(out, "%s\t%s\t%s\t%s\t%s\t%s\n", style.c_str(), k.name.c_str(),
                 value_syntax(k).c_str(), k.units.c_str(), default_cell(k).c_str(),
                 k.help.c_str());
  }
}

} // namespace erodem::plugins
