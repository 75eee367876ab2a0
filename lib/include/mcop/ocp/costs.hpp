#pragma once
/// \file costs.hpp
/// A sum of weighted cost terms ℓ = Σ_i w_i a_i(r_i(x, u)), with Gauss–Newton derivatives
///   ℓ_x = Σ w Rxᵀ Ar,  ℓ_xx ≈ Σ w Rxᵀ Arr Rx,  ℓ_xu ≈ Σ w Rxᵀ Arr Ru,  ℓ_uu ≈ Σ w Ruᵀ Arr Ru.
#include <string>
#include <vector>

#include "mcop/ocp/activation.hpp"
#include "mcop/ocp/residual.hpp"

namespace mcop::ocp {

struct CostTerm {
  std::string name;
  std::shared_ptr<Residual> residual;
  std::shared_ptr<Activation> activation;
  double weight = 1.0;
};

struct CostData {
  CostData(int ndx, int nu) : Lx(VectorX::Zero(ndx)), Lu(VectorX::Zero(nu)),
        Lxx(MatrixX::Zero(ndx, ndx)), Lxu(MatrixX::Zero(ndx, nu)), Luu(MatrixX::Zero(nu, nu)) {}
  double cost = 0.0;
  VectorX Lx, Lu;
  MatrixX Lxx, Lxu, Luu;
  std::vector<std::shared_ptr<ResidualData>> residuals;
  std::vector<std::shared_ptr<ActivationData>> activations;
  std::vector<double> values;  ///< each term's weighted cost
  MatrixX ArrRx;               ///< workspace: max nr × ndx
  MatrixX ArrRu;               ///< workspace: max nr × nu
};

class CostSum {
 public:
  CostSum(std::shared_ptr<const StateMultibody> state, int nu) : state_(std::move(state)), nu_(nu) {}
  /// Add a term; the activation's size must match the residual's. Throws mcop::Error otherwise.
  void add(const std::string& name, std::shared_ptr<Residual> residual,
           std::shared_ptr<Activation> activation, double weight);
  /// Add a term with the quadratic activation ½‖r‖².
  void add(const std::string& name, std::shared_ptr<Residual> residual, double weight);
  const std::vector<CostTerm>& terms() const { return terms_; }
  /// Changes the weight of term i (an outer loop between solver iterations; not thread-safe
  /// against a concurrent calc). Throws mcop::Error for an index out of range or a weight < 0.
  void setWeight(std::size_t i, double weight);
  int nu() const { return nu_; }
  /// The frames whose placement the terms read (Residual::framesRead), sorted and unique; null
  /// when some term does not say, and every frame must then be placed.
  const std::vector<int>* framesRead() const { return allFrames_ ? nullptr : &frames_; }

  void calc(CostData& d, const ResidualContext& ctx, RefConstVector x, RefConstVector u) const;
  void calcDiff(CostData& d, const ResidualContext& ctx, RefConstVector x, RefConstVector u) const;
  std::shared_ptr<CostData> createData() const;

 private:
  std::shared_ptr<const StateMultibody> state_;
  int nu_;
  std::vector<CostTerm> terms_;
  std::vector<int> frames_;
  bool allFrames_ = false;
};

}  // namespace mcop::ocp
