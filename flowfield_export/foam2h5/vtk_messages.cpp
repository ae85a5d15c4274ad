// See vtk_messages.h. VTK formats each message as "ERROR: In FILE, line N\nCLASS (0xADDR): text";
// only the text is useful to a user.
#include "vtk_messages.h"

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

namespace erodem::foam2h5 {
namespace {

class CapturingWindow : public vtkOutputWindow {
public:
  static CapturingWindow* New();
  vtkTypeMacro(CapturingWindow, vtkOutputWindow);
  void DisplayErrorText(const char* t) override { errors.emplace_back(t ? t : ""); }
  void DisplayWarningText(const char* t) override { warnings.emplace_back(t ? t : ""); }
  void DisplayGenericWarningText(const char* t) override { warnings.emplace_back(t ? t : ""); }
  void DisplayText(const char*) override {}
  void DisplayDebugText(const char*) override {}
  std::vector<std::string> errors, warnings;
};
vtkStandardNewMacro(CapturingWindow);

CapturingWindow* g_window = nullptr;

std::string condense(const std::string& raw) {
  // Drop the "ERROR: In file, line n" line and the "vtkClass (0x...): " prefix; join the rest.
  std::string out;
  std::size_t pos = 0;
  while (pos <= raw.size()) {
    std::size_t end = raw.find('\n', pos);
    if (end == std::string::npos) end = raw.size();
    std::string line = raw.substr(pos, end - pos);
    pos = end + 1;
    if (line.empty() || line.rfind("ERROR: In ", 0) == 0 || line.rfind("Warning: In ", 0) == 0)
      continue;
    const std::size_t addr = line.find(" (0x");
    const std::size_t colon = line.find("): ");
    if (addr != std::string::npos && colon != std::string::npos && addr < colon)
      line = line.substr(colon + 3);
    if (!out.empty()) out += " ";
    out += line;
  }
  return out;
}

} // namespace

VtkMessages::VtkMessages() {
  g_window = CapturingWindow::New();
  vtkOutputWindow::SetInstance(g_window);
  // VTK 9 also logs every error to stderr through vtkLogger; the captured text is enough.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

VtkMessages::~VtkMessages() {
  vtkOutputWindow::SetInstance(nullptr);
  g_window->Delete();
  g_window = nullptr;
}

bool VtkMessages::has_errors() const {
  return !g_window->errors.empty();
}

std::string VtkMessages::first() const {
  if (!g_window->errors.empty()) return condense(g_window->errors.front());
  if (!g_window->warnings.empty()) return condense(g_window->warnings.front());
  return {};
}

void VtkMessages::clear() {
  g_window->errors.clear();
  g_window->warnings.clear();
}

} // namespace erodem::foam2h5
