// fix ID group insert/sample file PATH massrate M seed S centre X Y Z axis AX AY AZ e1 EX EY EZ
//     radius R density RHO [type T] [every N] [mass MTOT]: spheres fed through a circular face,
// each one's cross-section position, velocity, spin and diameter drawn from a recorded sample
// (docs/fix_insert_sample.md; the sample's CSV schema is there).
//
// The sample holds the particles that crossed a plane of a development run, in that plane's frame
// (axial, e1, e2 = axis x e1). The fix maps each drawn row into the face's frame given here.
// Particle k (k = 0, 1, ...) is row draw(seed, k) of the sample (a counter-based hash: the same
// on every rank, nothing to store for a restart) and crosses the face at
//     t_k = t_start + (mass of particles 0..k-1 + m_k / 2) / M,
// so the fed mass follows M t to within half a particle. Every N steps (in pre_exchange, on a step
// this fix makes a reneighbouring one, as LIGGGHTS' own insert fixes) the particles whose t_k has
// passed are created at the position they reached since crossing in free flight. Every rank walks
// the same sequence; a particle is created by the rank whose subdomain holds its position, with
// the tag (largest tag so far) + its place in the batch, so the run is the same on any rank count.
// The restart file keeps the start step, the count and the mass fed.
#pragma once

#include <string>
#include <vector>

#include "fix.h"
#include "style_keywords.h"

namespace erodem::plugins {

struct InsertSampleOptions {
  std::string file;
  double massrate = 0.0; // [kg/s]
  long long seed = 0;
  double centre[3] = {0.0, 0.0, 0.0}; // [m] centre of the face
  double axis[3] = {0.0, 0.0, 0.0};   // into the pipe (normalised by the fix)
  double e1[3] = {0.0, 0.0, 0.0};     // the face's first cross-section direction
  double radius = 0.0;                // [m] of the face: every sampled sphere must lie inside it
  double density = 0.0;               // [kg/m3]
  int type = 1;
  int every = 1;
  double mass_limit = 0.0;            // [kg] stop after this much (0: no limit)
};

// One row of the sample, in the sampling plane's frame.
struct SampleRow {
  double x1, x2;      // [m] position in the cross-section
  double ua, u1, u2;  // [m/s] velocity: axial, along e1, along e2
  double wa, w1, w2;  // [rad/s] spin
  double diameter;    // [m]
};

// Reads and checks a sample CSV (schema in docs/fix_insert_sample.md); throws KeywordError
// naming the file, row and value (missing file, wrong columns, a sphere outside face_radius).
std::vector<SampleRow> read_inlet_sample(const std::string& path, double face_radius);

// Row index of particle k: a splitmix64 hash of (seed, k) mapped onto [0, n).
long long sample_draw(long long seed, long long k, long long n);

class FixInsertSample : public LAMMPS_NS::Fix {
public:
  FixInsertSample(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  double compute_vector(int i) override; // 1: particles inserted, 2: their mass [kg]
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;

  static const KeywordTable<InsertSampleOptions>& keywords();

private:
  double particle_mass(const SampleRow& row) const;
  bool feed_done() const;  // the next particle would exceed `mass`
  void schedule_next();

  InsertSampleOptions options_;
  std::vector<SampleRow> sample_;
  double e2_[3] = {0.0, 0.0, 0.0};
  long long start_step_ = -1;  // the step the feed started on (t_start)
  long long inserted_ = 0;     // particles inserted so far (k of the next one)
  double mass_inserted_ = 0.0; // [kg]
};

} // namespace erodem::plugins
