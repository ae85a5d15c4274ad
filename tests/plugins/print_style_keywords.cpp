// Prints the keyword table of every plugin style of the registry (liggghts_plugins/
// erodem_styles.cpp), one keyword per line, tab-separated: style, keyword, value syntax, units,
// default, help (style_keywords.h, print_keyword_tsv). Read by style_keywords_doc.py, which
// compares it with the keyword tables of the doc pages. No LIGGGHTS instance is created.
#include <cstdio>
#include <string>

#include "style_registry.h"

int main() {
  for (const auto& entry : erodem::plugins::plugin_styles()) {
    if (entry.keywords == nullptr) continue;
    const std::string style = std::string(erodem::plugins::kind_name(entry.kind)) + " " + entry.name;
    erodem::plugins::print_keyword_tsv(stdout, style, *entry.keywords());
  }
  return 0;
}
