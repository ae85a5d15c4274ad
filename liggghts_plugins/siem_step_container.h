// One step's per-triangle increment of fix wear/siem's mesh module (mesh_module_siem.h): a
// LIGGGHTS "comm_reverse" element property, so the mesh sums the ghost copies onto their owners
// in its reverse communication as for any such property, that also lists the entries that may
// be nonzero. Clearing and folding then cost the triangles touched in the step, not the mesh
// size (with a handful of particles on a 10,000-triangle wall the full passes were a third of a
// step: docs/fix_wear_siem.md, "Cost per step").
//
// An entry becomes nonzero only through add() (this rank's contacts) or the reverse
// communication (other ranks' contacts on triangles owned here: popElemListFromBufferReverse
// records them). Elements the mesh creates (border exchange, migration) start at zero: LIGGGHTS
// creates the elements of comm_reverse properties as 0 and never copies their values between
// ranks. clearReverse, which the mesh calls for all its reverse properties before every force
// pass, zeroes the listed entries only; the module normally has zeroed them already.
#pragma once

#include <vector>

#include "scalar_container.h"

namespace erodem::plugins {

class SiemStepContainer : public LAMMPS_NS::ScalarContainer<double> {
public:
  // The signature LIGGGHTS' CustomValueTracker::addElementProperty constructs with.
  SiemStepContainer(const char* id, const char* comm, const char* ref, const char* restart,
                    int scale_power)
      : LAMMPS_NS::ScalarContainer<double>(id, comm, ref, restart, scale_power) {}

  void add(int i, double value) {
    (*this)(i) += value;
    touched_.push_back(i);
  }
  // Local indices that may hold a nonzero value since the last forget_touched(), unsorted, with
  // repeats.
  const std::vector<int>& touched() const { return touched_; }
  void forget_touched() { touched_.clear(); }

  void clearReverse(bool, bool, bool) override {
    for (const int i : touched_) (*this)(i) = 0.0;
    touched_.clear();
  }

  int popElemListFromBufferReverse(int n, int* list, double* buf, int operation, bool scale,
                                   bool translate, bool rotate) override {
    const int m = LAMMPS_NS::ScalarContainer<double>::popElemListFromBufferReverse(
        n, list, buf, operation, scale, translate, rotate);
    // m values were added, buf[k] onto entry list[k] (one double per element).
    for (int k = 0; k < m && k < n; ++k)
      if (buf[k] != 0.0) touched_.push_back(list[k]);
    return m;
  }

private:
  std::vector<int> touched_;
};

} // namespace erodem::plugins
