// foam2h5: OpenFOAM case -> field.h5 (schema: docs/field_h5_schema.md, usage: docs/foam2h5.md).
// Reads one time of the case with VTK, adds vorticity (curl U) if the case lacks it, nu and rho
// from constant/transportProperties, the bend description, and writes the frozen-field file.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "case_files.h"
#include "field_data.h"
#include "field_summary.h"
#include "foam_case_reader.h"
#include "vorticity.h"

namespace {

constexpr const char* kUsage =
    "usage: foam2h5 CASE -o FIELD.h5 [--time T] [--rho RHO]\n"
    "       foam2h5 --summary FIELD.h5\n"
    "Converts one time of an OpenFOAM case (latest by default) into an erodem field.h5:\n"
    "mesh, cell and point values of U, p, k, epsilon, nut and vorticity, gas properties.\n"
    "  -o FIELD.h5      output file (overwritten)\n"
    "  --time T         export time T instead of the latest time directory\n"
    "  --rho RHO        gas density [kg/m3] (default: `rho` in constant/transportProperties)\n"
    "  --summary FILE   print a summary of an existing field.h5 and exit\n"
    "  --help           this text\n";

struct Options {
  std::string case_dir, output, summary;
  std::optional<double> time, rho;
};

[[noreturn]] void usage_error(const std::string& msg) {
  std::cerr << "foam2h5: " << msg << " (see foam2h5 --help)\n";
  std::exit(2);
}

double number_arg(const std::string& opt, const char* value) {
  try {
    std::size_t used = 0;
    const double v = std::stod(value, &used);
    if (used == std::string(value).size()) return v;
  } catch (...) {
  }
  usage_error(opt + " '" + value + "' is not a number");
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else if (a == "-o" || a == "--output") {
      o.output = value();
    } else if (a == "--time") {
      o.time = number_arg(a, value());
    } else if (a == "--rho") {
      o.rho = number_arg(a, value());
    } else if (a == "--summary") {
      o.summary = value();
    } else if (!a.empty() && a[0] == '-') {
      usage_error("unknown option '" + a + "'; valid: -o, --time, --rho, --summary, --help");
    } else if (o.case_dir.empty()) {
      o.case_dir = a;
    } else {
      usage_error("unexpected argument '" + a + "' (one CASE directory only)");
    }
  }
  if (!o.summary.empty()) {
    if (!o.case_dir.empty() || !o.output.empty()) usage_error("--summary takes no CASE or -o");
    return o;
  }
  if (o.case_dir.empty()) usage_error("missing CASE directory");
  if (o.output.empty()) usage_error("missing -o FIELD.h5");
  return o;
}

int convert(const Options& o) {
  namespace field = erodem::field;
  namespace f2h = erodem::foam2h5;
  std::string case_dir = o.case_dir;
  while (case_dir.size() > 1 && case_dir.back() == '/')
    case_dir.pop_back();
  field::FieldData data;
  if (!std::filesystem::exists(case_dir))
    throw f2h::CaseError("case directory '" + case_dir + "' does not exist");
  if (!std::filesystem::is_directory(case_dir))
    throw f2h::CaseError("case '" + case_dir +
                         "' is not a directory (give the OpenFOAM case "
                         "directory, not a file in it)");
  const f2h::TimeDir time = f2h::select_time(case_dir, o.time);
  const f2h::Transport gas = f2h::read_transport(case_dir, o.rho);
  f2h::read_foam_case(case_dir, time, data);
  if (!data.find("vorticity"))
    data.fields.push_back(f2h::compute_vorticity(data.mesh, *data.find("U")));
  for (const char* name : {"p", "k", "epsilon", "nut"})
    if (!data.find(name))
      std::cerr << "foam2h5: warning: case has no " << name << " at time " << time.name
                << "; not exported\n";
  if (time.value == 0)
    std::cerr << "foam2h5: warning: exporting time 0 (initial conditions): was the case solved?\n";
  data.source_case = std::filesystem::absolute(case_dir).lexically_normal().string();
  data.time = time.value;
  data.openfoam_version = f2h::openfoam_version(case_dir, time.name);
  data.created_by = "foam2h5 (erodem " ERODEM_VERSION ")";
  data.created_at = field::utc_now_iso8601();
  data.rho = gas.rho;
  data.nu = gas.nu;
  if (auto bend = f2h::read_text(case_dir + "/constant/erodem_bend.json")) data.bend_json = *bend;
  field::write_field_h5(o.output, data);
  f2h::print_summary(std::cout, data, o.output);
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  try {
    if (!o.summary.empty()) {
      erodem::foam2h5::print_summary(std::cout, erodem::field::read_field_h5(o.summary), o.summary);
      return 0;
    }
    return convert(o);
  } catch (const std::exception& e) {
    std::cerr << "foam2h5: " << e.what() << "\n";
    return 1;
  }
}
