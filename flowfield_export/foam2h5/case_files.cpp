// See case_files.h. OpenFOAM dictionaries are parsed only as far as foam2h5 needs: comments
// stripped, then `key [dimensions] value;`.
#include "case_files.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace erodem::foam2h5 {
namespace fs = std::filesystem;
namespace {

// Relative tolerance when matching --time against directory names (written with timePrecision).
constexpr double kTimeMatchTolerance = 1e-9;

std::string strip_comments(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 2, "//") == 0) {
      while (i < s.size() && s[i] != '\n')
        ++i;
      out += '\n';
    } else if (s.compare(i, 2, "/*") == 0) {
      const std::size_t end = s.find("*/", i + 2);
      i = end == std::string::npos ? s.size() : end + 1;
      out += ' ';
    } else {
      out += s[i];
    }
  }
  return out;
}

bool parse_double(const std::string& s, double& v) {
  try {
    std::size_t used = 0;
    v = std::stod(s, &used);
    return used == s.size();
  } catch (...) {
    return false;
  }
}

} // namespace

std::optional<std::string> read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<TimeDir> list_time_dirs(const std::string& case_dir) {
  std::vector<TimeDir> times;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(case_dir, ec)) {
    if (!e.is_directory()) continue;
    const std::string name = e.path().filename().string();
    double v = 0;
    if (parse_double(name, v) && std::isfinite(v)) times.push_back({v, name});
  }
  std::sort(times.begin(), times.end(),
            [](const TimeDir& a, const TimeDir& b) { return a.value < b.value; });
  return times;
}

TimeDir select_time(const std::string& case_dir, std::optional<double> requested) {
  const std::vector<TimeDir> times = list_time_dirs(case_dir);
  if (times.empty())
    throw CaseError("case '" + case_dir + "' has no time directory (0/, 100/, ...): " +
                    (fs::is_directory(case_dir + "/processor0")
                         ? std::string("it is decomposed (run reconstructPar first)")
                         : std::string("nothing to export (run the solver first)")));
  if (!requested) return times.back();
  for (const TimeDir& t : times)
    if (std::fabs(t.value - *requested) <= kTimeMatchTolerance * std::max(1.0, std::fabs(t.value)))
      return t;
  std::string names;
  for (const TimeDir& t : times)
    names += (names.empty() ? "" : " ") + t.name;
  std::ostringstream req;
  req << *requested;
  throw CaseError("--time " + req.str() + ": no such time directory in '" + case_dir +
                  "' (available: " + names + ")");
}

std::optional<double> dictionary_number(const std::string& text, const std::string& key) {
  const std::string clean = strip_comments(text);
  const std::regex entry("(^|[\\s;{}])" + key + "\\s+(\\[[^\\]]*\\]\\s*)?([-+0-9.eE]+)\\s*;");
  std::smatch m;
  if (!std::regex_search(clean, m, entry)) return std::nullopt;
  double v = 0;
  if (!parse_double(m[3].str(), v)) return std::nullopt;
  return v;
}

Transport read_transport(const std::string& case_dir, std::optional<double> rho_override) {
  const std::string path = case_dir + "/constant/transportProperties";
  const std::optional<std::string> text = read_text(path);
  if (!text) throw CaseError("missing " + path + " (needed for nu and rho)");
  Transport t;
  const auto nu = dictionary_number(*text, "nu");
  if (!nu || !(*nu > 0))
    throw CaseError(path + ": no valid 'nu' entry (kinematic viscosity > 0 in m2/s)");
  t.nu = *nu;
  if (rho_override) {
    if (!(*rho_override > 0)) throw CaseError("--rho must be > 0 kg/m3");
    t.rho = *rho_override;
  } else {
    const auto rho = dictionary_number(*text, "rho");
    if (!rho || !(*rho > 0))
      throw CaseError(path + ": no valid 'rho' entry (gas density > 0 in kg/m3; erodem-case "
                             "writes it, or pass --rho)");
    t.rho = *rho;
  }
  return t;
}

std::string openfoam_version(const std::string& case_dir, const std::string& time_name) {
  // OpenFOAM's own habit: CASE/log.*; erodem-case's: CASE/../logs/*.log (CASE is RUN/foam).
  std::vector<fs::path> logs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(case_dir, ec))
    if (e.is_regular_file() && e.path().filename().string().rfind("log", 0) == 0)
      logs.push_back(e.path());
  const fs::path run_logs = fs::path(case_dir).parent_path() / "logs";
  for (const auto& e : fs::directory_iterator(run_logs, ec))
    if (e.is_regular_file() && e.path().extension() == ".log") logs.push_back(e.path());
  std::sort(logs.begin(), logs.end());
  const std::regex build("^Build\\s*:\\s*(.+?)\\s*$");
  for (const fs::path& p : logs) {
    std::ifstream in(p);
    std::string line;
    for (int n = 0; n < 40 && std::getline(in, line); ++n) {
      std::smatch m;
      if (std::regex_match(line, m, build)) return m[1].str();
    }
  }
  // Banner "| \\  /    O peration     | Version:  v1912 |" in a field file written by OpenFOAM.
  std::ifstream in(case_dir + "/" + time_name + "/U");
  const std::regex banner("Version:\\s+([^\\s|]+)");
  std::string line;
  for (int n = 0; n < 20 && std::getline(in, line); ++n) {
    std::smatch m;
    if (std::regex_search(line, m, banner)) return m[1].str();
  }
  return "unknown";
}

} // namespace erodem::foam2h5
