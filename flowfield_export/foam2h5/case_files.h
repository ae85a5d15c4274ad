// The plain-text parts of an OpenFOAM case that foam2h5 reads itself (before and besides VTK):
// time directories, constant/transportProperties (nu, and the `rho` entry erodem-case adds),
// the OpenFOAM version from a log header, constant/erodem_bend.json. Errors: CaseError, one line.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace erodem::foam2h5 {

class CaseError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct TimeDir {
  double value;
  std::string name;
};

// Numeric subdirectories of the case, in increasing time.
std::vector<TimeDir> list_time_dirs(const std::string& case_dir);

// Picks `requested` (matched by value) or the latest time; throws if none or no match.
TimeDir select_time(const std::string& case_dir, std::optional<double> requested);

struct Transport {
  double nu = 0;  // [m2/s]
  double rho = 0; // [kg/m3]
};
// Reads nu (and rho unless rho_override is given) from constant/transportProperties.
Transport read_transport(const std::string& case_dir, std::optional<double> rho_override);

// Value of dictionary entry `key` (a number, optionally after a dimension set) in `text`.
std::optional<double> dictionary_number(const std::string& text, const std::string& key);

// "OPENFOAM=1912 patch=200626" style build line from the case's log files (CASE/log*, or
// CASE/../logs/*.log as erodem-case lays out a run), else the banner's
// Version in the time directory's U, else "unknown".
std::string openfoam_version(const std::string& case_dir, const std::string& time_name);

// Whole file as a string; nullopt if it does not exist.
std::optional<std::string> read_text(const std::string& path);

} // namespace erodem::foam2h5
