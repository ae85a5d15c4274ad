// The keyword layer every plugin style shares: each keyword is declared once (name, the kind and
// range of its values, units, default, one-line help) in a table, and that table drives parsing
// into the style's parameter struct, the error messages, `erodem -h` and the doc page's keyword
// table (tests/plugins/style_keywords_doc.py compares the two).
//
//   static const KeywordTable<Options> table("fix foo/bar", {
//       {{"rho", {positive("R")}, "kg/m3", "1.2", "gas density"},
//        [](Options& o, const Values& v) { o.rho = v[0].number; }},
//       ...});
//   Options o = table.parse(narg - 3, arg + 3);  // throws KeywordError
//
// A keyword's default is given once, as the words a user would type: it is parsed and applied
// like user input before the user's keywords, so the parameter struct needs no defaults of its
// own. A keyword without a default value is either required or leaves its field untouched (e.g.
// an empty std::optional), with `default_text` saying what that means ("from the file").
#pragma once

#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace erodem::plugins {

// Thrown by the parser; what() is one line starting with the style, e.g.
// "fix cfd/frozen: drag 'difelic' unknown; valid: difelice, schiller_naumann, off".
class KeywordError : public std::invalid_argument {
public:
  using std::invalid_argument::invalid_argument;
};

enum class ValueKind {
  Word,    // any word, e.g. an ID
  Path,    // a file name
  Pattern, // a file name pattern with exactly one '*'
  Real,    // a finite number in [min, max] (either end may be open)
  Integer, // an integer in [min, max]
  Choice,  // one of `choices`
  Literal, // exactly the word `placeholder` (`every` in `file PATH every N`)
};

// One word after a keyword.
struct ValueSpec {
  ValueKind kind = ValueKind::Word;
  std::string placeholder; // in the syntax: PATH, N, R; the word itself for Literal
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
  std::vector<std::string> choices;
};

ValueSpec word(const char* placeholder);
ValueSpec path(const char* placeholder);
ValueSpec pattern(const char* placeholder);
ValueSpec literal(const char* word);
ValueSpec choice(std::vector<std::string> words);
ValueSpec positive(const char* placeholder);                         // > 0
ValueSpec non_negative(const char* placeholder);                     // >= 0
ValueSpec integer_at_least(const char* placeholder, long long min);  // integer >= min

struct KeywordSpec {
  std::string name;
  std::vector<ValueSpec> values; // the words after the keyword, in order
  std::string units;             // "-" if none
  std::string default_value;     // words parsed as if the user had typed them; "" if none
  std::string help;              // one line
  bool required = false;
  std::string default_text{};    // without a default value and not required: what happens
  // The last value repeats: one or more words, up to the next keyword of the table.
  bool repeat_last = false;
};

// The syntax of the values, as on the doc page: "`difelice`, `off`", "R > 0", "PATH `every` N >= 1",
// "MESHID [MESHID ...]".
std::string value_syntax(const KeywordSpec& k);
// The default column: "`4.0`", "(required)" or default_text.
std::string default_cell(const KeywordSpec& k);

// One parsed value word.
struct Value {
  std::string word;
  double number = 0.0;    // Real, Integer
  long long integer = 0;  // Integer
};
using Values = std::vector<Value>;

struct ParsedKeyword {
  int index;     // row of the table
  Values values;
};

// Parses `keyword value ...` words against `specs`: first the defaults, then the user's keywords
// in their order. `style` prefixes every error ("fix wear/siem").
std::vector<ParsedKeyword> parse_keywords(const std::string& style,
                                          const std::vector<KeywordSpec>& specs, int narg,
                                          char** arg);

// `erodem -h`: the table as aligned text, each line starting with `indent`.
void print_keyword_table(std::FILE* out, const std::vector<KeywordSpec>& specs,
                         const char* indent);
// Machine-readable: one line per keyword, tab-separated: name, value syntax, units, default, help.
void print_keyword_tsv(std::FILE* out, const std::string& style,
                       const std::vector<KeywordSpec>& specs);

// A keyword table bound to a parameter struct: each row sets its field(s) from its values.
template <class Params> struct Keyword {
  KeywordSpec spec;
  void (*apply)(Params&, const Values&);
};

template <class Params> class KeywordTable {
public:
  KeywordTable(std::string style, std::vector<Keyword<Params>> rows)
      : style_(std::move(style)), rows_(std::move(rows)) {
    for (const auto& row : rows_)
      specs_.push_back(row.spec);
  }

  // Throws KeywordError (one line naming the style, keyword, bad value and what is allowed).
  Params parse(int narg, char** arg) const {
    Params params{};
    for (const ParsedKeyword& k : parse_keywords(style_, specs_, narg, arg))
      rows_[k.index].apply(params, k.values);
    return params;
  }

  const std::string& style() const { return style_; }
  const std::vector<KeywordSpec>& specs() const { return specs_; }

private:
  std::string style_;
  std::vector<Keyword<Params>> rows_;
  std::vector<KeywordSpec> specs_;
};

} // namespace erodem::plugins
