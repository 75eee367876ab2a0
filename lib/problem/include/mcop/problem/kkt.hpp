#pragma once
/// \file kkt.hpp
/// The KKT system of one knot of a built problem, assembled for people to read (the viewer's
/// block matrix, lesson 06's checks): what contactDynamics / impulseDynamics solve there through
/// the Delassus matrix, written out whole.
///
///   contact knot:  [ M   Jᵀ ] [  v̇ ]   [ τ − h ]        impulse knot:  [ M   Jᵀ ] [  v⁺ ]   [ M v⁻    ]
///                  [ J   0  ] [ −λ ] = [ −γ    ]                        [ J   0  ] [ −Λ ] = [ −e J v⁻ ]
///
/// γ = J̇ v (+ Baumgarte terms), τ = S u. The unknown holds −λ (mind the sign: Jᵀλ is the force the
/// contacts add, so it moves to the left with a minus). A free knot has nc = 0 (K = M).
/// Allocates: not for hot paths.
#include <string>
#include <vector>

#include "mcop/contact/contact_model.hpp"
#include "mcop/problem/problem.hpp"

namespace mcop::problem {

struct KktContactRows {
  std::string name;   ///< frame, or "A–B" for a loop closure
  std::string type;   ///< planar | 3d | 6d
  bool loop = false;  ///< a loop closure (its force acts on A, the reaction on B)
  int row = 0, dim = 0;
};

struct KktSystem {
  /// contact | impulse | free | forces (the single formulation: λ is decided by the solver, v̇
  /// follows from it, and `residual` is how far the knot is from satisfying the KKT system)
  std::string kind;
  int knot = 0, nv = 0, nc = 0;
  std::vector<KktContactRows> contacts;
  std::vector<std::string> rowNames;  ///< nc: e.g. foot_contact.x, foot_contact.z
  MatrixX M;        ///< nv × nv joint-space inertia
  MatrixX J;        ///< nc × nv constraint Jacobian
  MatrixX K;        ///< (nv + nc)²: [M Jᵀ; J 0]
  VectorX rhs;      ///< nv + nc
  VectorX unknown;  ///< nv + nc: [v̇; −λ] (impulse: [v⁺; −Λ]), as the library solved it
  VectorX free;     ///< nv: v̇ without contacts M⁻¹(τ − h) (impulse: v⁻)
  VectorX forces;   ///< nc: λ (N, N·m) or Λ (N·s), each in its contact's frame
  MatrixX S;        ///< nc × nc Delassus matrix J M⁻¹ Jᵀ (without damping)
  VectorX eigS;     ///< its eigenvalues, ascending
  int rank = 0;     ///< numerical rank of J (SVD, relative tolerance 1e-9)
  double damping = 0.0, restitution = 0.0;
  bool ok = true;   ///< the library's solve succeeded (false: rank-deficient beyond the damping)
  double residual = 0.0;  ///< ‖K·unknown − rhs‖∞ (0 up to rounding when ok and undamped)
};

/// The KKT system of running knot `knot` (< T) of `built` at state x and control u (u empty at an
/// impulse knot). Contacts whose reference is captured at first use take it at this knot (their
/// Baumgarte kp term is 0 here). Throws mcop::Error for a knot out of range or a size mismatch.
KktSystem kktAt(const BuiltProblem& built, std::size_t knot, const VectorX& x, const VectorX& u);

}  // namespace mcop::problem
