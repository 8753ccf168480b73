// The project's adhesive contact model as a LAMMPS pair style, "ppipe/jkr":
// the JKR normal force with hysteresis, Tsuji-style normal damping, and no
// tangential force (frictionless spheres).
//
// Why it exists: the JKR of the LAMMPS that Debian 12 ships (29 Sep 2021)
// releases a contact at the overlap of the largest tension (-0.48 delta_c,
// F = -F_c) instead of at the tear-off overlap -delta_c, so it dissipates
// only 49 % of the JKR first-contact energy and particles stick only below
// 0.70 of the JKR sticking velocity (docs/contact-models.md).
//
//   pair_style ppipe/jkr [damping tsuji|tsuji/exact]
//   pair_coeff I J E nu e gamma
//
// E, nu: Young's modulus and Poisson ratio; e: restitution coefficient, mapped
// to the Tsuji damping factor by thesis Eq. 2.9 (`tsuji`, the default, as
// LAMMPS's `damping tsuji` and the thesis scripts) or by the exact map
// (`tsuji/exact`, which realises e in the Hertz limit); gamma: surface energy
// (work of adhesion 2 gamma). Pairs set only as I I and J J mix as
// 1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j, gamma = sqrt(gamma_i gamma_j),
// alpha = sqrt(alpha_i alpha_j).
//
// Requirements, checked at init: atom style sphere, `comm_modify vel yes`,
// `newton off` (the contact memory is kept by each atom's owner, so every
// pair must be seen from both sides), and a neighbour skin larger than the
// largest delta_c (a tensile contact must stay in the size-based list).
//
// Neighbour lists: this LAMMPS does not install the header that lets a pair
// style ask for the size-based granular list (r < r_i + r_j + skin), which a
// polydisperse packing needs. The style therefore owns an inner, never
// computed `gran/hooke` pair whose own init_style makes that request, and
// reads the list LAMMPS hands to it.
//
// Under `neighbor multi` with `collection/interval` and finitecutflag set,
// LAMMPS sizes the collections' stencils and ghost shells from the outer
// pair's radii2cut and sorts atoms into collections by its atom2cut, not
// from init_one: the defaults of both return 0, which left every stencil at
// the skin alone and the list without pairs. This style supplies both.
#pragma once

#include "stages/lammps/lammps_headers.h"

namespace ppipe::lammps {

class AdhesiveContactFix;

class AdhesivePairStyle : public LAMMPS_NS::Pair {
 public:
  static constexpr const char* kStyleName = "ppipe/jkr";

  explicit AdhesivePairStyle(LAMMPS_NS::LAMMPS* lmp);
  ~AdhesivePairStyle() override;

  void compute(int eflag, int vflag) override;
  void settings(int narg, char** arg) override;
  void coeff(int narg, char** arg) override;
  void init_style() override;
  double init_one(int i, int j) override;
  double atom2cut(int i) override;
  double radii2cut(double r1, double r2) override;

 private:
  struct TypeMaterial {
    double youngs_modulus = 0.0, poisson_ratio = 0.0, damping_factor = 0.0, surface_energy = 0.0;
  };
  void allocate();
  void make_inner_neighbour_pair();
  double largest_radius() const;

  bool exact_damping_map_ = false;
  LAMMPS_NS::Pair* neighbour_pair_ = nullptr;  // gran/hooke, only for its list
  AdhesiveContactFix* contacts_ = nullptr;
  double max_radius_ = 0.0;
  double max_reach_ = 0.0;  // largest delta_c over all type pairs

  TypeMaterial* type_material_ = nullptr;  // [type], from I I coefficients
  double** effective_modulus_ = nullptr;   // [itype][jtype]
  double** damping_factor_ = nullptr;
  double** surface_energy_ = nullptr;
  // sqrt(pi gamma / E*), the one material constant the closed-form JKR
  // force needs per pair (physics/jkr_closed_form.h).
  double** adhesion_root_ = nullptr;
};

}  // namespace ppipe::lammps
