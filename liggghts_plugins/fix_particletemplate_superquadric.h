// fix ID group particletemplate/superquadric SEED keyword values ...: the particle template of
// superquadric particles for fix particledistribution/discrete and fix insert/*
// (docs/fix_particletemplate_superquadric.md).
//
// LIGGGHTS-PUBLIC's own FixTemplateSuperquadric is compiled out of Debian's LIGGGHTS 3.8; the
// distribution and insertion fixes only need a fix whose style starts with `particletemplate/`
// and is a FixTemplateSphere (exported). This subclass keeps the base's seeds, random states and
// their restart, and overrides what depends on the particle: the list of particles to insert
// (a ParticleToInsert subclass that writes shape, blockiness, orientation, inertia, volume,
// area, bounding radius, density and mass into the new atom), the expected volume and mass (the
// mass flow of insert/stream), and the radii (the bounding radius: overlap checks and neighbour
// cut-offs see the bounding sphere, which is conservative for any orientation).
// The geometry comes from coupling/superquadric (erodem::superquadric).
#pragma once

#include "fix_template_sphere.h"
#include "style_keywords.h"
#include "superquadric/superquadric.h"

namespace erodem::plugins {

struct ParticletemplateSuperquadricOptions {
  int atom_type = 1;
  double density = 0.0;       // kg/m3
  double volume_limit = 0.0;  // m3
  superquadric::Shape shape;  // half-axes [m], blockiness
};

class FixParticletemplateSuperquadric : public LAMMPS_NS::FixTemplateSphere {
public:
  FixParticletemplateSuperquadric(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  ~FixParticletemplateSuperquadric() override;

  static const KeywordTable<ParticletemplateSuperquadricOptions>& keywords();

  double volexpect() override;
  double massexpect() override;
  double min_rad() override;
  double max_rad() override;
  double max_r_bound() override;

  void randomize_single() override;
  void init_ptilist(int n_random_max, const bool enforce_single = false,
                    LAMMPS_NS::FixPropertyAtom* const fix_release = nullptr) override;
  void randomize_ptilist(int n_random, int distribution_groupbit, int distorder) override;
  void direct_set_ptlist(const int i, const void* const data, const int distribution_groupbit,
                         const int distorder) override;
  unsigned int generate_hash() override;

private:
  struct Parsed;  // the user's keywords and the argument list the base class gets
  FixParticletemplateSuperquadric(LAMMPS_NS::LAMMPS* lmp, Parsed&& parsed);
  // Fills one particle to insert with this template's particle (position and motion zero);
  // distorder_of_p < 0 keeps the particle's distribution order as it is.
  void fill(LAMMPS_NS::ParticleToInsert* p, int groupbit_of_p, int distorder_of_p) const;

  ParticletemplateSuperquadricOptions options_;
  double bounding_radius_ = 0.0;  // m
};

} // namespace erodem::plugins
