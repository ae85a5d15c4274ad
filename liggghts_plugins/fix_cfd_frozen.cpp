// fix cfd/frozen (see fix_cfd_frozen.h and docs/fix_cfd_frozen.md).
//
// Per particle i of the group, with the gas state (u_f, curl u_f) interpolated at its centre,
// slip u = u_f - v_i and relative rotation Omega = curl u_f / 2 - omega_i:
//   F_i += F_drag(u) + F_Saffman(u, curl u_f) + F_Magnus(u, Omega) + F_buoyancy(g)
//   T_i += T_fluid(Omega)
// (docs/model.md eqs. 11-13 / Schiller-Naumann / 14, 15-19, 20-23, 24, 25-26; functions in
// coupling/physics). For a superquadric every force takes the volume-equivalent diameter d_v
// (its radius is the bounding radius) and the drag is Hoelzer-Sommerfeld's with the sphericities
// of its shape at the slip's direction in its body frame (coupling/superquadric/drag_shape.h,
// one DragShape per distinct shape, built on first use).
// A particle whose centre lies outside the gas mesh sees the no-slip wall state the field library
// returns there (u_f = 0, curl u_f = 0): it is slowed towards rest, gets no shear lift, and is
// counted (thermo f_ID[7], per-atom f_ID[13]).
// `every N`: the forces are evaluated on steps that are multiples of N (and in every run's setup,
// and on a particle's first step) and held in between. The held force/torque and the per-atom
// output columns are fix property/atom vectors, so they migrate with the particle and restart.
// `dispersion drw|crw`: every force sees u_f + u', u' the particle's turbulent fluctuation
// (fluctuation(), physics/dispersion.h); its eddy state is a third property/atom. A DRW eddy that
// ends between two evaluations of `every N` triggers an evaluation of that particle at once.
#include "fix_cfd_frozen.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_gravity.h"
#include "fix_property_atom.h"
#include "force.h"
#include "modify.h"
#include "physics/buoyancy.h"
#include "physics/dispersion.h"
#include "physics/drag.h"
#include "physics/lift.h"
#include "physics/near_wall.h"
#include "physics/torque.h"
#include "superquadric/drag_shape.h"
#include "update.h"
#include "wall_profile.h"

namespace erodem::plugins {

namespace {

using erodem::physics::Vec3;
constexpr const char* kStyle = "fix cfd/frozen";
// A DRW eddy ends when less than half a step of it is left: it lasts its eddy-interaction time
// rounded to whole steps (at least one), free of the round-off of summing dt.
constexpr double kEddyEnd = 0.5;

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// "off" or a law of physics::kDragLawNames.
constexpr const char* kDragOff = "off";

std::vector<std::string> drag_choices() {
  std::vector<std::string> names;
  for (const auto& law : erodem::physics::kDragLawNames) names.emplace_back(law.name);
  names.emplace_back(kDragOff);
  return names;
}

std::optional<erodem::physics::DragLaw> drag_law(const std::string& name) {
  for (const auto& law : erodem::physics::kDragLawNames)
    if (name == law.name) return law.law;
  return std::nullopt;  // "off": the table allows nothing else
}

}  // namespace

// --- keywords: declared once, driving parsing, error text, erodem -h and the doc page's table -----
const KeywordTable<CfdFrozenOptions>& FixCfdFrozen::keywords() {
  using O = CfdFrozenOptions;
  static const KeywordTable<CfdFrozenOptions> table(
      kStyle,
      {
          {{"file", {path("PATH")}, "-", "", "field.h5 written by foam2h5", /*required=*/true},
           [](O& o, const Values& v) { o.file = v[0].word; }},
          {{"drag", {choice(drag_choices())}, "-", "difelice",
            "drag law (Di Felice eqs. 11-13 at gas fraction 1; Hoelzer-Sommerfeld eq. 14)"},
           [](O& o, const Values& v) { o.drag = drag_law(v[0].word); }},
          {{"lift", {choice({"saffman_mei", "off"})}, "-", "saffman_mei",
            "shear (Saffman) lift with Mei's correction (eqs. 15-19)"},
           [](O& o, const Values& v) { o.lift = v[0].word != "off"; }},
          {{"magnus", {choice({"oesterle_dinh", "off"})}, "-", "oesterle_dinh",
            "rotation (Magnus) lift (eqs. 20-23)"},
           [](O& o, const Values& v) { o.magnus = v[0].word != "off"; }},
          {{"buoyancy", {choice({"yes", "no"})}, "-", "yes",
            "buoyancy -V rho_f g, g of the fix gravity (eq. 24)"},
           [](O& o, const Values& v) { o.buoyancy = v[0].word == "yes"; }},
          {{"torque", {choice({"rubinow_keller", "off"})}, "-", "rubinow_keller",
            "fluid torque on the particle's spin (eqs. 25-26)"},
           [](O& o, const Values& v) { o.torque = v[0].word != "off"; }},
          {{"rho", {positive("R")}, "kg/m3", "", "gas density", /*required=*/false,
            /*default_text=*/"from the file"},
           [](O& o, const Values& v) { o.rho = v[0].number; }},
          {{"mu", {positive("M")}, "Pa s", "", "gas dynamic viscosity", /*required=*/false,
            /*default_text=*/"from the file (rho nu)"},
           [](O& o, const Values& v) { o.mu = v[0].number; }},
          {{"every", {integer_at_least("N", 1)}, "-", "1",
            "re-evaluate the gas forces on steps that are multiples of N, hold them in between"},
           [](O& o, const Values& v) { o.every = static_cast<int>(v[0].integer); }},
          {{"dispersion", {choice({"off", "drw", "crw"})}, "-", "off",
            "turbulent dispersion: discrete (eddy-interaction) or continuous (Langevin) random walk"},
           [](O& o, const Values& v) {
             o.dispersion = v[0].word == "drw"   ? O::Dispersion::Drw
                            : v[0].word == "crw" ? O::Dispersion::Crw
                                                 : O::Dispersion::Off;
           }},
          {{"lagrangian_time", {positive("C")}, "-", "0.15",
            "C_L of the Lagrangian time T_L = C_L k/eps (DRW eddy lifetime 2 T_L)"},
           [](O& o, const Values& v) { o.lagrangian_time = v[0].number; }},
          {{"crossing", {choice({"yes", "no", "csanady"})}, "-", "yes",
            "eddy crossing time L_e/|u_rel| limits the eddy-interaction time; csanady (crw): "
            "Csanady's time scales along and across the slip"},
           [](O& o, const Values& v) {
             o.crossing = v[0].word == "yes";
             o.csanady = v[0].word == "csanady";
           }},
          {{"fluctuation", {choice({"components", "random_direction"})}, "-", "components",
            "DRW draw: 2k/3 per component, or OpenFOAM's sqrt(2k/3) N(0,1) along a random direction"},
           [](O& o, const Values& v) { o.random_direction = v[0].word == "random_direction"; }},
          {{"seed", {integer_at_least("S", 1)}, "-", "1",
            "seed of the per-particle random stream (with the atom tag and the eddy counter)"},
           [](O& o, const Values& v) { o.seed = v[0].integer; }},
          {{"near_wall", {choice({"off", "damping"})}, "-", "off",
            "damping (drw): wall-normal fluctuation variance 2k/3 times the channel-DNS profile "
            "<v'v'>+(y+)/<v'v'>+(30) in y+ < 30 of the wall cells"},
           [](O& o, const Values& v) { o.near_wall_damping = v[0].word == "damping"; }},
          {{"wall_profile", {choice({"linear", "spalding"})}, "-", "linear",
            "mean gas velocity below the wall-cell centres: the linear interpolant, or Spalding's "
            "law of the wall with u_tau = C_mu^(1/4) k^(1/2)"},
           [](O& o, const Values& v) { o.wall_profile = v[0].word == "spalding"; }},
      });
  return table;
}

// --------------------------------------------------------------------------------------------------

FixCfdFrozen::FixCfdFrozen(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg)
    : LAMMPS_NS::Fix(lmp, narg, arg) {
  try {
    options_ = keywords().parse(narg - 3, arg + 3);
  } catch (const KeywordError& e) {
    error->all(FLERR, e.what());
  }
  // A superquadric's radius is its bounding radius: its forces take the volume-equivalent
  // diameter, and of the drag laws only Hoelzer-Sommerfeld knows a shape (the sphere laws on d_v
  // would silently drop the orientation).
  superquadric_ = atom->superquadric_flag != 0;
  if (superquadric_ && options_.drag &&
      *options_.drag != erodem::physics::DragLaw::HoelzerSommerfeld)
    error->all(FLERR, (std::string(kStyle) + ": drag " +
                       erodem::physics::drag_law_name(*options_.drag) +
                       " is a sphere law; atom_style superquadric needs drag holzer_sommerfeld "
                       "(or drag off)")
                          .c_str());
  if (superquadric_) drag_shapes_ = std::make_unique<erodem::superquadric::DragShapeTable>();
  try {
    field_ = erodem::field::FrozenField::load(options_.file);
  } catch (const std::exception& e) {  // FieldError, or bad_alloc on a huge corrupt file
    error->all(FLERR, (std::string(kStyle) + ": " + e.what()).c_str());
  }

  rho_ = options_.rho.value_or(field_->density());
  mu_ = options_.mu.value_or(field_->viscosity());
  if (!(rho_ > 0) || !(mu_ > 0))
    error->all(FLERR, (std::string(kStyle) + ": gas density and viscosity must be positive (file " +
                       options_.file + " gives rho = " + num(field_->density()) +
                       " kg/m3, mu = " + num(field_->viscosity()) +
                       " Pa s); set them with rho R and mu M")
                          .c_str());

  const bool needs_vorticity = options_.lift || options_.magnus || options_.torque;
  if (needs_vorticity && !field_->has_vorticity()) {
    const char* which = options_.lift ? "lift saffman_mei" : options_.magnus ? "magnus oesterle_dinh"
                                                                              : "torque rubinow_keller";
    error->all(FLERR, (std::string(kStyle) + ": " + which + " needs the gas vorticity, which " +
                       options_.file + " does not contain; export it with vorticity or turn it off")
                          .c_str());
  }
  if (options_.dispersion != CfdFrozenOptions::Dispersion::Off && !field_->has_turbulence())
    error->all(FLERR, (std::string(kStyle) + ": dispersion needs k and epsilon, which " +
                       options_.file + " does not contain; export them or use dispersion off")
                          .c_str());
  const bool drw = options_.dispersion == CfdFrozenOptions::Dispersion::Drw;
  const bool crw = options_.dispersion == CfdFrozenOptions::Dispersion::Crw;
  if (options_.csanady && !crw)
    error->all(FLERR, (std::string(kStyle) + ": crossing csanady needs dispersion crw (its "
                       "time scales differ along and across the slip; a drw eddy holds all three "
                       "components together)")
                          .c_str());
  if (options_.near_wall_damping && !drw)
    error->all(FLERR, (std::string(kStyle) + ": near_wall damping needs dispersion drw (crw: "
                       "its well-mixed drift for an anisotropic variance is not implemented)")
                          .c_str());
  if ((options_.near_wall_damping || options_.wall_profile) && !field_->has_walls())
    error->all(FLERR, (std::string(kStyle) + ": " +
                       (options_.wall_profile ? "wall_profile spalding" : "near_wall damping") +
                       " needs a wall patch (a patch whose name contains 'wall') in " +
                       options_.file)
                          .c_str());
  if (options_.wall_profile && !field_->has_turbulence())
    error->all(FLERR, (std::string(kStyle) + ": wall_profile spalding needs k (u_tau = C_mu^(1/4) "
                       "k^(1/2)), which " + options_.file + " does not contain")
                          .c_str());
  nu_wall_ = field_->viscosity() / field_->density();
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, (std::string(kStyle) +
                       ": needs per-particle radius and mass (atom_style sphere or granular)")
                          .c_str());
  if ((options_.magnus || options_.torque) && (!atom->omega_flag || !atom->torque_flag))
    error->all(FLERR, (std::string(kStyle) +
                       ": magnus and torque need particle spin and torque (atom_style sphere or "
                       "granular); or use magnus off torque off")
                          .c_str());

  vector_flag = 1;
  size_vector = kOutputs;
  global_freq = 1;
  extvector = 1;
  peratom_flag = 1;
  size_peratom_cols = kColumns;
  peratom_freq = 1;
  restart_global = 1;

  hint_name_ = std::string("cfd_frozen_hint_") + id;
  state_name_ = std::string("cfd_frozen_state_") + id;
  held_name_ = std::string("cfd_frozen_held_") + id;
  eddy_name_ = std::string("cfd_frozen_eddy_") + id;
}

FixCfdFrozen::~FixCfdFrozen() = default;

int FixCfdFrozen::setmask() { return LAMMPS_NS::FixConst::POST_FORCE; }

// The location hint per particle is a LIGGGHTS property/atom: it migrates with the particle, goes
// into restart files and starts at kNoHint (-1, global search) for inserted particles. A hint is a
// tetrahedron index stored in a double (exact below 2^53). The per-atom output columns and the
// held force/torque (with the evaluated flag) are two more, all zero for a new particle.
void FixCfdFrozen::post_create() {
  if (!modify->find_fix_property(hint_name_.c_str(), "property/atom", "scalar", 0, 0, style,
                                 false)) {
    const std::string no_hint = std::to_string(erodem::field::kNoHint);
    std::vector<std::string> words = {hint_name_, "all", "property/atom", hint_name_, "scalar",
                                      "yes", "no", "no", no_hint};
    std::vector<char*> args;
    for (auto& w : words) args.push_back(&w[0]);
    modify->add_fix_property_atom(static_cast<int>(args.size()), args.data(), style);
  }
  const bool dispersion = options_.dispersion != CfdFrozenOptions::Dispersion::Off;
  const std::pair<const std::string*, int> vectors[] = {
      {&state_name_, kColumns}, {&held_name_, kHeldColumns}, {&eddy_name_, kEddyColumns}};
  for (const auto& [name, columns] : vectors) {
    if (name == &eddy_name_ && !dispersion) continue;
    if (modify->find_fix_property(name->c_str(), "property/atom", "vector", columns, 0, style,
                                  false))
      continue;
    std::vector<std::string> words = {*name, "all", "property/atom", *name, "vector",
                                      "yes", "no", "no"};
    for (int c = 0; c < columns; ++c) words.emplace_back("0");
    std::vector<char*> args;
    for (auto& w : words) args.push_back(&w[0]);
    modify->add_fix_property_atom(static_cast<int>(args.size()), args.data(), style);
  }
}

void FixCfdFrozen::pre_delete(bool unfixflag) {
  if (!unfixflag) return;
  if (modify->find_fix_id(hint_name_.c_str())) modify->delete_fix(hint_name_.c_str());
  if (modify->find_fix_id(state_name_.c_str())) modify->delete_fix(state_name_.c_str());
  if (modify->find_fix_id(held_name_.c_str())) modify->delete_fix(held_name_.c_str());
  if (modify->find_fix_id(eddy_name_.c_str())) modify->delete_fix(eddy_name_.c_str());
}

void FixCfdFrozen::init() {
  hint_ = static_cast<LAMMPS_NS::FixPropertyAtom*>(
      modify->find_fix_property(hint_name_.c_str(), "property/atom", "scalar", 0, 0, style));
  state_ = static_cast<LAMMPS_NS::FixPropertyAtom*>(modify->find_fix_property(
      state_name_.c_str(), "property/atom", "vector", kColumns, 0, style));
  held_ = static_cast<LAMMPS_NS::FixPropertyAtom*>(modify->find_fix_property(
      held_name_.c_str(), "property/atom", "vector", kHeldColumns, 0, style));
  eddy_ = options_.dispersion == CfdFrozenOptions::Dispersion::Off
              ? nullptr
              : static_cast<LAMMPS_NS::FixPropertyAtom*>(modify->find_fix_property(
                    eddy_name_.c_str(), "property/atom", "vector", kEddyColumns, 0, style));
  array_atom = state_->array_atom;
  gravity_ = nullptr;
  if (options_.buoyancy) {
    const int n = modify->n_fixes_style_strict("gravity");
    if (n != 1)
      error->all(FLERR, (std::string(kStyle) + ": buoyancy yes takes g from exactly one fix gravity (" +
                         std::to_string(n) + " defined); define one or use buoyancy no")
                            .c_str());
    gravity_ = static_cast<LAMMPS_NS::FixGravity*>(modify->find_fix_style_strict("gravity", 0));
  }
  log_settings();
}

void FixCfdFrozen::log_settings() const {
  if (comm->me != 0) return;
  const char* drag = options_.drag ? erodem::physics::drag_law_name(*options_.drag) : kDragOff;
  char gas[160];
  std::snprintf(gas, sizeof gas, "rho = %.6g kg/m3 (%s), mu = %.6g Pa s (%s)", rho_,
                options_.rho ? "given" : "file", mu_, options_.mu ? "given" : "file");
  std::string disp = "off";
  if (options_.dispersion != CfdFrozenOptions::Dispersion::Off) {
    char b[200];
    std::snprintf(b, sizeof b, "%s (T_L = %.4g k/eps, crossing %s%s, seed %lld)",
                  options_.dispersion == CfdFrozenOptions::Dispersion::Drw ? "drw" : "crw",
                  options_.lagrangian_time,
                  options_.csanady ? "csanady" : options_.crossing ? "yes" : "no",
                  options_.dispersion == CfdFrozenOptions::Dispersion::Drw
                      ? (options_.random_direction ? ", fluctuation random_direction"
                                                   : ", fluctuation components")
                      : "",
                  options_.seed);
    disp = b;
  }
  const std::string text =
      std::string(kStyle) + " " + id + ": " + field_->source() + "; " + gas + "; drag " + drag +
      ", lift " + (options_.lift ? "saffman_mei" : "off") + ", magnus " +
      (options_.magnus ? "oesterle_dinh" : "off") + ", buoyancy " + (options_.buoyancy ? "yes" : "no") +
      ", torque " + (options_.torque ? "rubinow_keller" : "off") +
      (superquadric_ ? " (superquadrics: every force on the volume-equivalent diameter, drag "
                       "with the sphericities at the current orientation)"
                     : "") +
      ", dispersion " + disp + (options_.near_wall_damping ? ", near_wall damping" : "") +
      (options_.wall_profile ? ", wall_profile spalding" : "") + ", every " +
      std::to_string(options_.every) +
      (options_.every > 1 ? " (forces re-evaluated every " + std::to_string(options_.every) +
                                " steps, held in between)"
                          : "") +
      "\n";
  if (screen) std::fputs(text.c_str(), screen);
  if (logfile) std::fputs(text.c_str(), logfile);
}

// Forces exist from step 0 on (as for fix addforce); the setup pass is not a time step, so it is
// not counted in the particle-steps outside.
void FixCfdFrozen::setup(int vflag) {
  in_setup_ = true;
  post_force(vflag);
  in_setup_ = false;
}

// Drag, lift, Magnus and torque of particle i from the gas at its centre, into its state row.
void FixCfdFrozen::evaluate(int i, const Vec3& g, double* s, double* held) {
  namespace ph = erodem::physics;
  using ph::operator+;  // Vec3 is std::array: argument-dependent lookup does not find these
  using ph::operator-;
  using ph::operator*;
  double** x = atom->x;
  double** v = atom->v;
  double* hint = hint_->vector_atom;

  const Vec3 xi{x[i][0], x[i][1], x[i][2]};
  auto h = static_cast<erodem::field::Hint>(hint[i]);
  erodem::field::GasSample gas;
  erodem::field::WallPoint wall;
  bool in_wall_cell = false;
  const bool outside =
      (options_.wall_profile
           ? erodem::field::sample_wall_profile(*field_, xi, h, nu_wall_, gas, &wall, &in_wall_cell)
           : field_->sample(xi, h, gas)) == erodem::field::Location::Outside;
  if (!outside && options_.near_wall_damping && !options_.wall_profile)
    in_wall_cell = field_->wall_point(h, xi, wall);
  hint[i] = static_cast<double>(h);

  // Coarse-graining ratio alpha (docs/model.md eqs. 31-34): LIGGGHTS' per-type factor, 1 unless a
  // coarse-graining command set it; the correlations then act on the originals d/alpha.
  const double alpha = force->cg(atom->type[i]);
  const Vec3 vi{v[i][0], v[i][1], v[i][2]};
  // Turbulent dispersion: every force sees the gas velocity plus the particle's fluctuation.
  const Vec3 slip =
      (eddy_ && !outside ? gas.U + fluctuation(i, gas, h, vi, in_wall_cell ? &wall : nullptr)
                         : gas.U) -
      vi;
  const erodem::superquadric::DragShape* shape =
      superquadric_ ? &drag_shapes_->get({atom->shape[i][0], atom->shape[i][1], atom->shape[i][2],
                                          atom->blockiness[i][0], atom->blockiness[i][1]})
                    : nullptr;
  // Sphere: 2 r. Superquadric: the volume-equivalent diameter (docs/fix_cfd_frozen.md).
  const double d = shape ? shape->equivalent_diameter() : 2.0 * atom->radius[i];
  const bool spin = options_.magnus || options_.torque;
  // Relative rotation of the originals: a parcel's originals spin at alpha omega (coarse_graining.h).
  const Vec3 rotation =
      spin ? 0.5 * gas.vorticity - Vec3{ph::cg_original_spin(atom->omega[i][0], alpha),
                                         ph::cg_original_spin(atom->omega[i][1], alpha),
                                         ph::cg_original_spin(atom->omega[i][2], alpha)}
           : Vec3{0, 0, 0};
  const Vec3 zero{0.0, 0.0, 0.0};
  Vec3 drag = zero;
  if (options_.drag && shape) {
    const double* q = atom->quaternion[i];  // body -> world, (w, x, y, z)
    const erodem::superquadric::Vec3 f = erodem::superquadric::hoelzer_sommerfeld_drag_force(
        *shape, Eigen::Quaterniond(q[0], q[1], q[2], q[3]), {slip[0], slip[1], slip[2]}, rho_, mu_,
        alpha);
    drag = {f[0], f[1], f[2]};
  } else if (options_.drag) {
    drag = ph::drag_force(*options_.drag, slip, d, rho_, mu_, alpha);
  }
  const Vec3 lift =
      options_.lift ? ph::saffman_mei_lift_force(slip, gas.vorticity, d, rho_, mu_, alpha) : zero;
  const Vec3 magnus =
      options_.magnus ? ph::oesterle_dinh_lift_force(slip, rotation, d, rho_, mu_, alpha) : zero;
  const Vec3 fluid_torque =
      options_.torque ? ph::rotational_torque(rotation, d, rho_, mu_, alpha) : zero;

  const Vec3 buoy =
      options_.buoyancy ? ph::buoyancy_force(g, d, rho_, alpha) : Vec3{0.0, 0.0, 0.0};
  const Vec3 total = drag + lift + magnus + buoy;
  if (!std::isfinite(total[0] + total[1] + total[2] + fluid_torque[0] + fluid_torque[1] +
                     fluid_torque[2])) {
    const std::string msg = std::string(kStyle) + ": non-finite gas force on particle " +
                            std::to_string(atom->tag[i]) + " at (" + num(xi[0]) + ", " +
                            num(xi[1]) + ", " + num(xi[2]) + ") m, step " +
                            std::to_string(update->ntimestep);
    error->one(FLERR, msg.c_str());
  }
  for (int k = 0; k < 3; ++k) {
    s[kDragX + k] = drag[k];
    s[kLiftX + k] = lift[k];
    s[kMagnusX + k] = magnus[k];
    s[kTorqueX + k] = fluid_torque[k];
    held[kHeldForceX + k] = total[k];
    held[kHeldTorqueX + k] = fluid_torque[k];
  }
  s[kOutside] = held[kHeldOutside] = outside ? 1.0 : 0.0;
  held[kHeldEvaluated] = 1.0;
}

// The fluctuation u' particle i sees at this evaluation (docs/fix_cfd_frozen.md "Turbulent
// dispersion"). DRW: a new eddy when the last one has ended (time left <= 0, set by post_force),
// else the held u'. CRW: the Ornstein-Uhlenbeck process advanced from its last update to this
// step, plus the well-mixed drift. The slip relative to the eddy (crossing time) is taken with the
// fluctuation the particle has seen so far, as OpenFOAM's stochasticDispersionRAS does.
Vec3 FixCfdFrozen::fluctuation(int i, const erodem::field::GasSample& gas, erodem::field::Hint tet,
                               const Vec3& v, const erodem::field::WallPoint* wall) {
  namespace ph = erodem::physics;
  using ph::operator+;
  using ph::operator-;
  using ph::operator*;
  double* e = eddy_->array_atom[i];
  Vec3 u{e[kEddyUX], e[kEddyUX + 1], e[kEddyUX + 2]};
  const double k = gas.k, eps = gas.epsilon;
  if (!(k > 0.0) || !(eps > 0.0)) {  // no turbulence here (e.g. a laminar region): no fluctuation
    for (int c = 0; c < 3; ++c) e[kEddyUX + c] = 0.0;
    // A new eddy (DRW) or a fresh stationary draw (CRW) where turbulence is met again; the draw
    // counter keeps running (DRW) so that draws are never repeated.
    e[kEddyClock] = options_.dispersion == CfdFrozenOptions::Dispersion::Drw ? 0.0 : -1.0;
    return {0.0, 0.0, 0.0};
  }
  const double sigma2 = ph::fluctuation_variance(k);
  const Vec3 rel = gas.U + u - v;
  const double slip = std::sqrt(rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2]);
  const double t_int =
      ph::eddy_interaction_time(options_.lagrangian_time, k, eps, slip, options_.crossing);
  const auto seed = static_cast<std::uint64_t>(options_.seed);
  const auto tag = static_cast<std::uint64_t>(atom->tag[i]);
  if (options_.dispersion == CfdFrozenOptions::Dispersion::Drw) {
    if (e[kEddyClock] <= kEddyEnd * update->dt) {  // ended (or none yet): a new eddy
      e[kEddyDraws] += 1.0;
      u = ph::eddy_fluctuation(
          ph::counter_normals(seed, tag, static_cast<std::uint64_t>(e[kEddyDraws])), sigma2,
          options_.random_direction);
      if (options_.near_wall_damping && wall) {  // the wall-normal component's rms damped
        const double y_plus = wall->y * ph::friction_velocity_from_k(wall->k_centre) / nu_wall_;
        u = ph::damp_normal_component(u, wall->normal, ph::wall_normal_damping(y_plus));
      }
      e[kEddyClock] = t_int;
    }
  } else {
    const double step = static_cast<double>(update->ntimestep);
    if (e[kEddyDraws] == 0.0 || e[kEddyClock] < 0.0) {  // (re)entering turbulence: a draw from
      e[kEddyDraws] += 1.0;                                 // the stationary state
      u = ph::eddy_fluctuation(
          ph::counter_normals(seed, tag, static_cast<std::uint64_t>(e[kEddyDraws])), sigma2, false);
    } else if (step > e[kEddyClock]) {
      const double dt = (step - e[kEddyClock]) * update->dt;
      e[kEddyDraws] += 1.0;
      const auto n = ph::counter_normals(seed, tag, static_cast<std::uint64_t>(e[kEddyDraws]));
      const double T = 0.5 * t_int;  // the OU integral time: T_L, or half the crossing time
      const Vec3 grad = (2.0 / 3.0) * field_->k_gradient(tet);  // grad sigma^2
      const Vec3 drift = ph::well_mixed_drift(u, sigma2, grad);
      if (options_.csanady && slip > 0.0) {  // T_L along and across the slip (Csanady 1963)
        const auto t = ph::csanady_time_scales(ph::lagrangian_time(options_.lagrangian_time, k, eps),
                                               sigma2, slip, ph::csanady_beta(options_.lagrangian_time));
        u = ph::ou_step_axisymmetric(u, sigma2, t[0], t[1], (1.0 / slip) * rel, dt,
                                     {n[0], n[1], n[2]}) +
            dt * drift;
      } else {
        for (int c = 0; c < 3; ++c) u[c] = ph::ou_step(u[c], sigma2, T, dt, n[c]) + drift[c] * dt;
      }
    }
    e[kEddyClock] = step;
  }
  for (int c = 0; c < 3; ++c) e[kEddyUX + c] = u[c];
  return u;
}

// Evaluates the particles that are due (all of them every `every` steps and in setup; a particle
// without an evaluation yet, e.g. just inserted, at once), then applies every particle's held
// forces. With every 1 all particles are evaluated every step.
void FixCfdFrozen::post_force(int) {
  double** f = atom->f;
  double** torque = atom->torque;
  const int* mask = atom->mask;
  const int nlocal = atom->nlocal;
  double** state = state_->array_atom;
  double** held = held_->array_atom;
  array_atom = state;  // the property/atom reallocates as atoms arrive: refresh each step

  Vec3 g{0.0, 0.0, 0.0};
  if (gravity_) gravity_->get_gravity(g.data());
  const bool due = in_setup_ || update->ntimestep % options_.every == 0;
  const bool apply_torque = options_.torque;
  reduced_ = false;  // the force sums for thermo are formed on demand (compute_vector)
  double outside_now = 0.0;

  // DRW: an eddy's clock runs every step (not in setup, which is not a time step); a particle
  // whose eddy ends on a held step is evaluated at once, so a hold never outlasts an eddy.
  double** eddy = eddy_ && options_.dispersion == CfdFrozenOptions::Dispersion::Drw
                      ? eddy_->array_atom
                      : nullptr;
  const double dt = update->dt;

  for (int i = 0; i < nlocal; ++i) {
    double* h = held[i];
    if (!(mask[i] & groupbit)) {
      for (int c = 0; c < kColumns; ++c) state[i][c] = 0.0;
      for (int c = 0; c < kHeldColumns; ++c) h[c] = 0.0;
      continue;
    }
    bool eddy_ended = false;
    if (eddy && !in_setup_ && eddy[i][kEddyClock] > kEddyEnd * dt)
      eddy_ended = (eddy[i][kEddyClock] -= dt) <= kEddyEnd * dt;
    if (due || eddy_ended || h[kHeldEvaluated] == 0.0) evaluate(i, g, state[i], h);
    // The held-step path: one 64-byte row read, force and torque added.
    for (int k = 0; k < 3; ++k) f[i][k] += h[kHeldForceX + k];
    if (apply_torque)
      for (int k = 0; k < 3; ++k) torque[i][k] += h[kHeldTorqueX + k];
    outside_now += h[kHeldOutside];
  }
  local_[kNowOutside] = outside_now;
  if (!in_setup_) local_[kStepsOutside] += outside_now;
}

double FixCfdFrozen::compute_vector(int n) {
  if (!reduced_) {
    const double* const* state = state_->array_atom;
    for (int c = 0; c < kNowOutside; ++c) local_[c] = 0.0;
    for (int i = 0; i < atom->nlocal; ++i)  // zero rows outside the group
      for (int k = 0; k < 3; ++k) {
        local_[kSumDragX + k] += state[i][kDragX + k];
        local_[kSumLiftX + k] += state[i][kLiftX + k] + state[i][kMagnusX + k];
      }
    MPI_Allreduce(local_.data(), global_.data(), kOutputs, MPI_DOUBLE, MPI_SUM, world);
    reduced_ = true;
  }
  return n == kStepsOutside ? global_[n] + steps_outside_total_ : global_[n];
}

// Global restart state: the particle-steps spent outside the gas mesh so far.
void FixCfdFrozen::write_restart(FILE* fp) {
  double total = 0.0;
  MPI_Allreduce(&local_[kStepsOutside], &total, 1, MPI_DOUBLE, MPI_SUM, world);
  total += steps_outside_total_;
  if (comm->me == 0) {
    const int size = sizeof(double);
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(&total, sizeof(double), 1, fp);
  }
}

void FixCfdFrozen::restart(char* buf) {
  std::memcpy(&steps_outside_total_, buf, sizeof(double));
  local_[kStepsOutside] = 0.0;
}

}  // namespace erodem::plugins
