#pragma once
/// \file action.hpp
/// Discrete action models (Crocoddyl's ActionModel / ActionData): one knot of a shooting problem,
///   x⁺ = f(x, u),  cost ℓ(x, u),
/// with calc (values) and calcDiff (first derivatives of f, first and second derivatives of ℓ, in
/// the tangent space of the state: Fx is ndx × ndx, Fu ndx × nu). calcDiff uses what calc stored
/// at the same (x, u). Terminal knots are evaluated with calc(data, x) / calcDiff(data, x).
#include <memory>
#include <string>

#include "mcop/ocp/state.hpp"

namespace mcop::ocp {

/// What the backward pass may know of Fx and Fu beyond their values (nv = 0: nothing, they are
/// dense). Semi-implicit Euler on a multibody state (ndx = 2 nv) gives
///   Fx = E + P G,  Fu = P H,  with G = Fx.bottomRows(nv) (∂v⁺/∂x), H = Fu.bottomRows(nv) (∂v⁺/∂u),
///   P = [dt J̃v; I],  E = [J̃q 0; 0 0],
/// J̃q = blockdiag(Jq, I) and J̃v = blockdiag(Jv, I), Jq and Jv the leading lie × lie blocks of
/// dIntegrate at (q, v⁺ dt) (the other dofs' are identity): Fxᵀ V Fx then costs about half the
/// flops of the dense product (SolverDDP::backwardPass).
struct DynamicsStructure {
  int nv = 0;
  int lie = 0;
  double dt = 0.0;
  const MatrixX* Jq = nullptr;  ///< its top-left lie × lie corner is Jq
  const MatrixX* Jv = nullptr;  ///< its top-left lie × lie corner is Jv
};

/// Workspace of one action model (preallocated; calc/calcDiff do not allocate).
struct ActionData {
  ActionData(int nx, int ndx, int nu)
      : xnext(VectorX::Zero(nx)), Fx(MatrixX::Zero(ndx, ndx)), Fu(MatrixX::Zero(ndx, nu)),
        Lx(VectorX::Zero(ndx)), Lu(VectorX::Zero(nu)), Lxx(MatrixX::Zero(ndx, ndx)),
        Lxu(MatrixX::Zero(ndx, nu)), Luu(MatrixX::Zero(nu, nu)) {}
  virtual ~ActionData() = default;
  /// The structure of Fx and Fu after calcDiff (see DynamicsStructure; default: none).
  virtual DynamicsStructure structure() const { return {}; }
  double cost = 0.0;  ///< ℓ(x, u) (already multiplied by dt for integrated running models)
  VectorX xnext;      ///< nx: f(x, u)
  MatrixX Fx;         ///< ndx × ndx: ∂f/∂x
  MatrixX Fu;         ///< ndx × nu: ∂f/∂u
  VectorX Lx;         ///< ndx
  VectorX Lu;         ///< nu
  MatrixX Lxx;        ///< ndx × ndx
  MatrixX Lxu;        ///< ndx × nu
  MatrixX Luu;        ///< nu × nu
};

class ActionModel {
 public:
  ActionModel(std::shared_ptr<State> state, int nu) : state_(std::move(state)), nu_(nu) {}
  virtual ~ActionModel() = default;

  const State& state() const { return *state_; }
  std::shared_ptr<State> statePtr() const { return state_; }
  int nu() const { return nu_; }

  /// Values at a running knot: data.xnext, data.cost.
  virtual void calc(ActionData& data, RefConstVector x, RefConstVector u) const = 0;
  /// Values at a terminal knot (no control): data.cost; data.xnext = x.
  virtual void calc(ActionData& data, RefConstVector x) const = 0;
  /// Derivatives at the (x, u) of the last calc.
  virtual void calcDiff(ActionData& data, RefConstVector x, RefConstVector u) const = 0;
  /// Terminal derivatives (Lx, Lxx) at the x of the last calc(data, x).
  virtual void calcDiff(ActionData& data, RefConstVector x) const = 0;
  virtual std::shared_ptr<ActionData> createData() const = 0;

  /// Control that keeps x still if it can (default: zeros). Used for quasi-static guesses.
  virtual void quasiStatic(ActionData& data, RefVector u, RefConstVector x) const;

  /// Control bounds (nu each); hasControlLimits() is false when all are infinite.
  const VectorX& uLower() const { return uLower_; }
  const VectorX& uUpper() const { return uUpper_; }
  bool hasControlLimits() const;
  void setControlLimits(const VectorX& lower, const VectorX& upper);

  /// Time step of the knot (0 for terminal-only or impulse models): used for reporting.
  virtual double dt() const { return 0.0; }
  virtual std::string name() const { return "action"; }

 protected:
  std::shared_ptr<State> state_;
  int nu_;
  VectorX uLower_, uUpper_;
};

}  // namespace mcop::ocp
