// Unit tests of the plugin styles' keyword layer (liggghts_plugins/style_keywords.h) and of fix
// wear/siem's restart codec (wear_siem_restart.h): no LIGGGHTS instance, plain inputs whose
// expected results are written out by hand below.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "style_keywords.h"
#include "wear_siem_restart.h"

namespace {

using namespace erodem::plugins;

struct Opts {
  double rate;
  std::optional<double> rho;
  std::string mode;
  int every;
  std::vector<std::string> ids;
  std::string out;
};

const KeywordTable<Opts>& table() {
  static const KeywordTable<Opts> t(
      "fix test/style",
      {
          {{"ids", {word("ID")}, "-", "", "ids", true, "", true},
           [](Opts& o, const Values& v) {
             for (const auto& w : v) o.ids.push_back(w.word);
           }},
          {{"rate", {positive("R")}, "1/s", "2.5", "a rate"},
           [](Opts& o, const Values& v) { o.rate = v[0].number; }},
          {{"rho", {positive("RHO")}, "kg/m3", "", "density", false, "from the file"},
           [](Opts& o, const Values& v) { o.rho = v[0].number; }},
          {{"mode", {choice({"fast", "slow"})}, "-", "slow", "mode"},
           [](Opts& o, const Values& v) { o.mode = v[0].word; }},
          {{"file", {path("PATH"), literal("every"), integer_at_least("N", 1)}, "steps", "",
            "output", false, "no file"},
           [](Opts& o, const Values& v) {
             o.out = v[0].word;
             o.every = static_cast<int>(v[2].integer);
           }},
      });
  return t;
}

Opts parse(std::vector<std::string> words) {
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(&w[0]);
  return table().parse(static_cast<int>(argv.size()), argv.data());
}

std::string error_of(std::vector<std::string> words) {
  try {
    parse(std::move(words));
  } catch (const KeywordError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StyleKeywords, DefaultsComeFromTheTableAndUserValuesOverrideThem) {
  const Opts a = parse({"ids", "w1", "w2"});
  EXPECT_EQ(a.ids, (std::vector<std::string>{"w1", "w2"}));
  EXPECT_DOUBLE_EQ(a.rate, 2.5);
  EXPECT_FALSE(a.rho.has_value());
  EXPECT_EQ(a.mode, "slow");
  EXPECT_TRUE(a.out.empty());
  const Opts b = parse({"rate", "7", "ids", "w", "rho", "1.2", "mode", "fast", "file", "o_*.csv",
                        "every", "10"});
  EXPECT_DOUBLE_EQ(b.rate, 7.0);
  ASSERT_TRUE(b.rho.has_value());
  EXPECT_DOUBLE_EQ(*b.rho, 1.2);
  EXPECT_EQ(b.mode, "fast");
  EXPECT_EQ(b.out, "o_*.csv");
  EXPECT_EQ(b.every, 10);
  EXPECT_EQ(b.ids, (std::vector<std::string>{"w"}));  // the list ends at the next keyword
}

TEST(StyleKeywords, ErrorsNameStyleKeywordValueAndWhatIsAllowed) {
  EXPECT_EQ(error_of({"colour", "red", "ids", "w"}),
            "fix test/style: unknown keyword 'colour'; valid: ids, rate, rho, mode, file");
  // After a list the words up to the next keyword are the list's: "colour" here is an id.
  EXPECT_EQ(parse({"ids", "w", "colour"}).ids, (std::vector<std::string>{"w", "colour"}));
  EXPECT_EQ(error_of({"ids", "w", "mode", "medium"}),
            "fix test/style: mode 'medium' unknown; valid: fast, slow");
  EXPECT_EQ(error_of({"ids", "w", "rate", "-1"}),
            "fix test/style: rate '-1' invalid; must be a number > 0 [1/s]");
  EXPECT_EQ(error_of({"ids", "w", "rate", "1e999"}),
            "fix test/style: rate '1e999' invalid; must be a number > 0 [1/s]");
  EXPECT_EQ(error_of({"ids", "w", "rate", "2x"}),
            "fix test/style: rate '2x' invalid; must be a number > 0 [1/s]");
  EXPECT_EQ(error_of({"ids", "w", "rate"}),
            "fix test/style: keyword 'rate' needs a value; must be a number > 0 [1/s]");
  EXPECT_EQ(error_of({"ids", "w", "rate", "mode"}),
            "fix test/style: keyword 'rate' needs a value; must be a number > 0 [1/s]");
  EXPECT_EQ(error_of({"ids", "w", "rate", "1", "rate", "2"}),
            "fix test/style: keyword 'rate' given twice");
  EXPECT_EQ(error_of({"rate", "1"}),
            "fix test/style: keyword 'ids' is required: ids ID [ID ...] (ids)");
  EXPECT_EQ(error_of({"ids"}), "fix test/style: keyword 'ids' needs a value; must be a word");
  EXPECT_EQ(error_of({"ids", "w", "file", "o.csv", "each", "3"}),
            "fix test/style: file: expected 'every' (file PATH every N), got 'each'");
  EXPECT_EQ(error_of({"ids", "w", "file", "o.csv", "every", "0"}),
            "fix test/style: file N '0' invalid; must be an integer >= 1");
  EXPECT_EQ(error_of({"ids", "w", "file", "o.csv", "every", "3000000000"}),
            "fix test/style: file N '3000000000' invalid; must be an integer >= 1");
  EXPECT_EQ(error_of({"ids", "w", "file", "o.csv"}),
            "fix test/style: keyword 'file' takes file PATH every N; missing 'every'");
}

TEST(StyleKeywords, DocColumnsAsTheDocPagesWriteThem) {
  const auto& k = table().specs();
  EXPECT_EQ(value_syntax(k[0]), "ID [ID ...]");
  EXPECT_EQ(value_syntax(k[1]), "R > 0");
  EXPECT_EQ(value_syntax(k[3]), "`fast`, `slow`");
  EXPECT_EQ(value_syntax(k[4]), "PATH `every` N >= 1");
  EXPECT_EQ(default_cell(k[0]), "(required)");
  EXPECT_EQ(default_cell(k[1]), "`2.5`");
  EXPECT_EQ(default_cell(k[2]), "from the file");
}

TEST(WearSiemRestart, RoundTripAndFormat1) {
  WearSiemRestart data;
  data.totals = {{{3, 1.5e-9, 2.0}, {0, 0.0, 0.0}}, {{7, 2.0e-8, 1.0}}};
  data.last_impacts_time = 0.25;
  data.written_time = 0.5;
  data.written_step = 5000;
  std::vector<double> row(ImpactRecord::kSize, 0.0);
  row[ImpactRecord::kTime] = 0.3;
  row[ImpactRecord::kParticle] = 42;
  row[ImpactRecord::kWeight] = 27.0;  // a parcel of alpha 3
  data.impact_rows = {row, {}};
  const std::vector<double> buffer = encode_wear_siem_restart(data);
  // format, 2 meshes, 2 rows x 3 + count, 1 row x 3 + count, 3 times, (1 + 14) + (1 + 0)
  EXPECT_EQ(buffer.size(), 2u + 7u + 4u + 3u + 15u + 1u);
  const WearSiemRestart back = decode_wear_siem_restart(buffer.data(), 2);
  ASSERT_EQ(back.totals.size(), 2u);
  EXPECT_EQ(back.totals[0][0].id, 3);
  EXPECT_DOUBLE_EQ(back.totals[0][0].energy, 1.5e-9);
  EXPECT_DOUBLE_EQ(back.totals[1][0].impacts, 1.0);
  EXPECT_TRUE(back.has_impacts);
  EXPECT_DOUBLE_EQ(back.last_impacts_time, 0.25);
  EXPECT_DOUBLE_EQ(back.written_time, 0.5);
  EXPECT_DOUBLE_EQ(back.written_step, 5000);
  EXPECT_EQ(back.impact_rows[0], row);
  EXPECT_TRUE(back.impact_rows[1].empty());
  EXPECT_THROW(decode_wear_siem_restart(buffer.data(), 1), std::runtime_error);

  const double format1[] = {1, 1, 1, 9, 4.0e-9, 3.0};  // one mesh, one triangle, no impact data
  const WearSiemRestart old = decode_wear_siem_restart(format1, 1);
  EXPECT_FALSE(old.has_impacts);
  EXPECT_EQ(old.totals[0][0].id, 9);
  EXPECT_DOUBLE_EQ(old.totals[0][0].impacts, 3.0);
  // format 2: impact rows without the weight column, read as weight 1 (originals)
  std::vector<double> format2 = {2, 1, 0, 0.1, 0.2, 20, 1};
  for (int c = 0; c < ImpactRecord::kSizeWithoutWeight; ++c) format2.push_back(c + 0.5);
  const WearSiemRestart v2 = decode_wear_siem_restart(format2.data(), 1);
  ASSERT_EQ(v2.impact_rows[0].size(), static_cast<size_t>(ImpactRecord::kSize));
  EXPECT_DOUBLE_EQ(v2.impact_rows[0][ImpactRecord::kRadius], 12.5);
  EXPECT_DOUBLE_EQ(v2.impact_rows[0][ImpactRecord::kWeight], 1.0);
  const double unknown[] = {4, 1};
  EXPECT_THROW(decode_wear_siem_restart(unknown, 1), std::runtime_error);
}

}  // namespace
