// Collects what VTK would print through its output window (errors, warnings) so that foam2h5 can
// turn a reader failure into its own one-line message instead of VTK's multi-line dump.
#pragma once

#include <string>
#include <vector>

namespace erodem::foam2h5 {

// Installs a capturing vtkOutputWindow for the lifetime of this object.
class VtkMessages {
public:
  VtkMessages();
  ~VtkMessages();
  VtkMessages(const VtkMessages&) = delete;
  VtkMessages& operator=(const VtkMessages&) = delete;

  bool has_errors() const;
  // First error (else first warning), condensed to one line without VTK's class/address prefix.
  std::string first() const;
  void clear();
};

} // namespace erodem::foam2h5
