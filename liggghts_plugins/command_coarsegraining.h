// `coarsegraining ALPHA [keywords]` or `coarsegraining per_type A1 ... AN [keywords]`: each
// particle of the run is a parcel of alpha^3 originals (docs/command_coarsegraining.md).
//
// LIGGGHTS-PFM's command (absent from LIGGGHTS-PUBLIC 3.8, whose Force still has setCG and the
// per-type factors) with PFM's syntax: the first command of a script (before the box and any fix),
// `model_check error|warn`. erodem adds `per_type` (PFM has one alpha for all types) and
// `friction` (the paper's eq. 30). The command only records: LIGGGHTS' Force::setCG (read by
// fix cfd/frozen and the stock models' checks), and erodem's settings read by the parcel contact
// law (parcel_contact.h), particletemplate/sphere and set diameter.
#pragma once

#include "pointers.h"
#include "style_keywords.h"

namespace erodem::plugins {

struct CoarseGrainingOptions {
  bool model_check_error = true;
  bool friction_sqrt_alpha = false;
};

class CommandCoarsegraining : protected LAMMPS_NS::Pointers {
public:
  explicit CommandCoarsegraining(LAMMPS_NS::LAMMPS* lmp) : Pointers(lmp) {}
  void command(int narg, char** arg);
  static const KeywordTable<CoarseGrainingOptions>& keywords();
};

}  // namespace erodem::plugins
