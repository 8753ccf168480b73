#include "stages/lammps/adhesive_pair_style.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "stages/lammps/adhesive_contact_fix.h"
#include "stages/lammps/lammps_headers.h"
#include "stages/physics/contact_mechanics.h"
#include "stages/physics/jkr_closed_form.h"

namespace ppipe::lammps {

namespace physics = ppipe::physics;

namespace {

// Calls a LAMMPS argument parser with arguments given as strings.
template <typename Call>
void with_argv(const std::vector<std::string>& words, Call call) {
  std::vector<std::string> storage = words;
  std::vector<char*> argv;
  for (auto& w : storage) argv.push_back(w.data());
  call(static_cast<int>(argv.size()), argv.data());
}

}  // namespace

AdhesivePairStyle::AdhesivePairStyle(LAMMPS_NS::LAMMPS* lmp) : LAMMPS_NS::Pair(lmp) {
  single_enable = 0;
  // Forces are tallied per pair (ev_tally_xyz), as pair granular does.
  no_virial_fdotr_compute = 1;
  finitecutflag = 1;
  beyond_contact = 1;
}

AdhesivePairStyle::~AdhesivePairStyle() {
  delete neighbour_pair_;
  if (contacts_ && modify->find_fix(AdhesiveContactFix::kFixId) >= 0)
    modify->delete_fix(AdhesiveContactFix::kFixId);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(effective_modulus_);
    memory->destroy(damping_factor_);
    memory->destroy(surface_energy_);
    memory->destroy(adhesion_root_);
    delete[] type_material_;
  }
}

void AdhesivePairStyle::allocate() {
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) setflag[i][j] = 0;
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(effective_modulus_, n, n, "pair:effective_modulus");
  memory->create(damping_factor_, n, n, "pair:damping_factor");
  memory->create(surface_energy_, n, n, "pair:surface_energy");
  memory->create(adhesion_root_, n, n, "pair:adhesion_root");
  type_material_ = new TypeMaterial[n];
}

void AdhesivePairStyle::settings(int narg, char** arg) {
  exact_damping_map_ = false;
  for (int k = 0; k < narg; k += 2) {
    if (std::strcmp(arg[k], "damping") != 0 || k + 1 >= narg)
      error->all(FLERR,
                 std::string(
                     "Illegal pair_style ppipe/jkr command: expected [damping tsuji|tsuji/exact]"));
    if (std::strcmp(arg[k + 1], "tsuji") == 0)
      exact_damping_map_ = false;
    else if (std::strcmp(arg[k + 1], "tsuji/exact") == 0)
      exact_damping_map_ = true;
    else
      error->all(FLERR,
                 std::string("Illegal pair_style ppipe/jkr damping: use tsuji or tsuji/exact"));
  }
}

void AdhesivePairStyle::coeff(int narg, char** arg) {
  if (narg != 6)
    error->all(FLERR,
               std::string("Incorrect args for pair ppipe/jkr: pair_coeff I J E nu e gamma"));
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  LAMMPS_NS::utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  LAMMPS_NS::utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  TypeMaterial m;
  m.youngs_modulus = LAMMPS_NS::utils::numeric(FLERR, arg[2], false, lmp);
  m.poisson_ratio = LAMMPS_NS::utils::numeric(FLERR, arg[3], false, lmp);
  const double restitution = LAMMPS_NS::utils::numeric(FLERR, arg[4], false, lmp);
  m.surface_energy = LAMMPS_NS::utils::numeric(FLERR, arg[5], false, lmp);
  if (m.youngs_modulus <= 0.0 || m.poisson_ratio < 0.0 || m.poisson_ratio >= 0.5 ||
      restitution <= 0.0 || restitution > 1.0 || m.surface_energy < 0.0)
    error->all(
        FLERR,
        std::string(
            "Illegal pair_coeff ppipe/jkr: need E > 0, 0 <= nu < 0.5, 0 < e <= 1, gamma >= 0"));
  // Eq. 2.9 (as LAMMPS and the thesis scripts) or the exact Tsuji map.
  m.damping_factor = exact_damping_map_ ? physics::tsuji_damping_factor_exact(restitution)
                                        : physics::tsuji_damping_factor(restitution);
  int count = 0;
  for (int i = ilo; i <= ihi; ++i) {
    for (int j = std::max(jlo, i); j <= jhi; ++j) {
      if (i == j) type_material_[i] = m;
      // Both surfaces of the given material: 1/E* = 2 (1 - nu^2) / E.
      effective_modulus_[i][j] =
          physics::effective_modulus_of_like_pair(m.youngs_modulus, m.poisson_ratio);
      damping_factor_[i][j] = m.damping_factor;
      surface_energy_[i][j] = m.surface_energy;
      setflag[i][j] = 1;
      ++count;
    }
  }
  if (count == 0) error->all(FLERR, std::string("Incorrect args for pair coefficients"));
}

void AdhesivePairStyle::make_inner_neighbour_pair() {
  const auto creator = force->pair_map->find("gran/hooke");
  if (creator == force->pair_map->end())
    error->all(
        FLERR,
        std::string("Pair ppipe/jkr needs pair style gran/hooke (GRANULAR package) for its list"));
  neighbour_pair_ = creator->second(lmp);
  // kn kt gamma_n gamma_t xmu dampflag: never used, the pair is never computed.
  with_argv({"1.0", "NULL", "0.0", "NULL", "0.0", "0"},
            [&](int n, char** a) { neighbour_pair_->settings(n, a); });
}

double AdhesivePairStyle::largest_radius() const {
  double local_max = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) local_max = std::max(local_max, atom->radius[i]);
  double global_max = 0.0;
  MPI_Allreduce(&local_max, &global_max, 1, MPI_DOUBLE, MPI_MAX, world);
  return global_max;
}

void AdhesivePairStyle::init_style() {
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR,
               std::string(
                   "Pair ppipe/jkr requires atom attributes radius and rmass (atom_style sphere)"));
  if (comm->ghost_velocity == 0)
    error->all(
        FLERR,
        std::string("Pair ppipe/jkr requires ghost atoms store velocity (comm_modify vel yes)"));
  if (force->newton_pair)
    error->all(FLERR,
               std::string("Pair ppipe/jkr requires newton pair off (newton off before the box)"));

  if (!neighbour_pair_) make_inner_neighbour_pair();
  with_argv({"*", "*"}, [&](int n, char** a) { neighbour_pair_->coeff(n, a); });
  neighbour_pair_->init_style();  // requests the size-based half list

  if (modify->find_fix(AdhesiveContactFix::kFixId) < 0)
    modify->add_fix(std::string(AdhesiveContactFix::kFixId) + " all " +
                    AdhesiveContactFix::kStyleName);
  contacts_ =
      dynamic_cast<AdhesiveContactFix*>(modify->fix[modify->find_fix(AdhesiveContactFix::kFixId)]);
  if (!contacts_)
    error->all(FLERR, std::string("Pair ppipe/jkr: contact memory fix has the wrong style"));

  max_radius_ = largest_radius();
  max_reach_ = 0.0;
}

double AdhesivePairStyle::init_one(int i, int j) {
  if (setflag[i][j] == 0) {
    const TypeMaterial& a = type_material_[i];
    const TypeMaterial& b = type_material_[j];
    effective_modulus_[i][j] = physics::effective_modulus(a.youngs_modulus, a.poisson_ratio,
                                                          b.youngs_modulus, b.poisson_ratio);
    damping_factor_[i][j] = std::sqrt(a.damping_factor * b.damping_factor);
    surface_energy_[i][j] = std::sqrt(a.surface_energy * b.surface_energy);  // Sec. 2.2.1.2
  }
  effective_modulus_[j][i] = effective_modulus_[i][j];
  damping_factor_[j][i] = damping_factor_[i][j];
  surface_energy_[j][i] = surface_energy_[i][j];
  adhesion_root_[i][j] = adhesion_root_[j][i] =
      physics::jkr_adhesion_root(surface_energy_[i][j], effective_modulus_[i][j]);

  // delta_c grows with R*^(1/3): the two largest spheres reach farthest.
  const physics::JkrContact largest{surface_energy_[i][j], 0.5 * max_radius_,
                                    effective_modulus_[i][j]};
  const double reach = physics::jkr_critical_overlap(largest);
  if (reach >= neighbor->skin)
    error->all(FLERR, fmt::format("Pair ppipe/jkr: neighbor skin {} must exceed the tear-off "
                                  "overlap {} of the largest spheres",
                                  neighbor->skin, reach));
  max_reach_ = std::max(max_reach_, reach);
  return 2.0 * max_radius_ + reach;
}

// The collection an atom belongs to under `neighbor multi`: the first
// interval whose upper bound (a diameter, lammps_input.cpp) covers this
// value. The diameter, as the interval bounds are diameters; the reach
// beyond contact belongs to the pair cut-off below, and adding it here would
// push the largest spheres past the last bound.
double AdhesivePairStyle::atom2cut(int i) { return 2.0 * atom->radius[i]; }

// The farthest centre distance at which two spheres of radii r1, r2
// interact: touching plus the largest tear-off overlap delta_c (thesis
// Sec. 2.2.1.2), as init_one's cut-off for the largest pair. LAMMPS adds
// the skin and sizes the stencil between two collections from it, with
// r1, r2 the collections' largest radii.
double AdhesivePairStyle::radii2cut(double r1, double r2) { return r1 + r2 + max_reach_; }

// Per pair, cheapest test first: pairs beyond the reach of any contact, and
// pairs apart that were not in contact, are dropped on the squared distance
// alone. The contact radius, the one costly step, comes from the closed form
// of physics/jkr_closed_form.h (one cube root) rather than from
// physics::jkr_contact_radius's Newton iteration, which it matches to
// round-off.
void AdhesivePairStyle::compute(int eflag, int vflag) {
  ev_init(eflag, vflag);
  double** x = atom->x;
  double** v = atom->v;
  double** f = atom->f;
  const double* radius = atom->radius;
  const double* rmass = atom->rmass;
  const int* type = atom->type;
  const LAMMPS_NS::tagint* tag = atom->tag;
  const int nlocal = atom->nlocal;
  const LAMMPS_NS::NeighList* pairs = neighbour_pair_->list;

  for (int ii = 0; ii < pairs->inum; ++ii) {
    const int i = pairs->ilist[ii];
    const int* neighbours = pairs->firstneigh[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const double radius_i = radius[i];
    const int itype = type[i];
    // Atom i's force is summed in registers and added once after its
    // neighbours, rather than read and written back in memory per pair.
    double fxi = 0.0, fyi = 0.0, fzi = 0.0;
    for (int jj = 0; jj < pairs->numneigh[i]; ++jj) {
      const int j = neighbours[jj] & NEIGHMASK;
      const double dx = xi - x[j][0], dy = yi - x[j][1], dz = zi - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double radsum = radius_i + radius[j];
      const bool was_in_contact = contacts_->in_contact(i, tag[j]);
      if (rsq >= (radsum + max_reach_) * (radsum + max_reach_)) {
        if (was_in_contact) {
          contacts_->set_contact(i, tag[j], false);
          if (j < nlocal) contacts_->set_contact(j, tag[i], false);
        }
        continue;
      }
      // Apart and not in contact: no force, nothing to record.
      if (!was_in_contact && rsq > radsum * radsum) continue;
      const int jtype = type[j];
      const double g = adhesion_root_[itype][jtype];
      const double modulus = effective_modulus_[itype][jtype];
      const double r_eff = radius_i * radius[j] / radsum;  // 1/R* = 1/R_i + 1/R_j
      const double r = std::sqrt(rsq);
      const double overlap = radsum - r;
      // Hysteresis (Fig. 2.1): a contact forms at overlap 0 on approach and,
      // once formed, holds down to the tear-off overlap -delta_c.
      const bool in_contact =
          overlap >= 0.0 || (was_in_contact && physics::jkr_contact_holds(g, r_eff, overlap));
      if (in_contact != was_in_contact) {
        contacts_->set_contact(i, tag[j], in_contact);
        if (j < nlocal) contacts_->set_contact(j, tag[i], in_contact);
      }
      if (!in_contact) continue;

      const double root_radius = physics::jkr_root_contact_radius(g, r_eff, overlap);
      const double elastic =
          physics::jkr_force_from_root_contact_radius(g, r_eff, modulus, root_radius);
      const double inverse_r = 1.0 / r;
      const double nx = dx * inverse_r, ny = dy * inverse_r, nz = dz * inverse_r;  // j to i
      // Normal relative velocity, positive when the spheres separate.
      const double separating_speed =
          (v[i][0] - v[j][0]) * nx + (v[i][1] - v[j][1]) * ny + (v[i][2] - v[j][2]) * nz;
      const double m_eff = rmass[i] * rmass[j] / (rmass[i] + rmass[j]);  // 1/m* = 1/m_i + 1/m_j
      // Eq. 2.8, as physics::tsuji_damping_coefficient: eta_n = alpha sqrt(4/3 m* E* a),
      // with sqrt(a) the root just found, so that this square root does not
      // wait for it.
      const double eta =
          damping_factor_[itype][jtype] * std::sqrt(4.0 / 3.0 * m_eff * modulus) * root_radius;
      const double normal_force = elastic - eta * separating_speed;  // > 0 pushes apart

      const double fx = normal_force * nx, fy = normal_force * ny, fz = normal_force * nz;
      fxi += fx;
      fyi += fy;
      fzi += fz;
      // newton off: a ghost's owner computes this pair for its own atom.
      if (j < nlocal) {
        f[j][0] -= fx;
        f[j][1] -= fy;
        f[j][2] -= fz;
      }
      if (evflag) ev_tally_xyz(i, j, nlocal, 0, 0.0, 0.0, fx, fy, fz, dx, dy, dz);
    }
    f[i][0] += fxi;
    f[i][1] += fyi;
    f[i][2] += fzi;
  }
}

}  // namespace ppipe::lammps
