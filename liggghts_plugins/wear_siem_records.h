// The rows fix wear/siem keeps and exchanges between its parts (mesh module, restart codec, CSV
// writers): plain data, no LIGGGHTS types.
#pragma once

namespace erodem::plugins {

// One impact (a contact episode that begins, inside the window) as a row of doubles, in this
// order. The speeds and the angle of the impacts file are derived from these when it is written.
struct ImpactRecord {
  static constexpr int kTime = 0;      // simulated time of the step [s]
  static constexpr int kParticle = 1;  // atom tag
  static constexpr int kTriangle = 2;  // global triangle id
  static constexpr int kPoint = 3;     // contact point = centre + delta [m], 3 components
  static constexpr int kNormal = 6;    // delta/|delta|, into the wall, 3 components
  static constexpr int kVelocity = 9;  // v - v_wall of the particle centre [m/s], 3 components
  static constexpr int kRadius = 12;   // particle radius [m]
  static constexpr int kWeight = 13;   // originals the particle stands for: alpha^3 of its type
                                       // under coarsegraining, 1 without
  static constexpr int kSize = 14;
  static constexpr int kSizeWithoutWeight = 13;  // rows of restart format 2
};

// One row of a triangle's accumulated state, for restart and output (global triangle id).
struct SiemTriangleTotals {
  int id;
  double energy;
  double impacts;
  int local = -1; // index in this rank's mesh (owned_totals only)
};

} // namespace erodem::plugins
