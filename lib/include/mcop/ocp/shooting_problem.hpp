#pragma once
/// \file shooting_problem.hpp
/// A multiple-shooting problem: initial state x0, T running action models and a terminal one.
///   min Σ_k ℓ_k(x_k, u_k) + ℓ_T(x_T)  s.t.  x_{k+1} = f_k(x_k, u_k), x_0 = x0.
#include <vector>

#include "mcop/ocp/action.hpp"

namespace mcop::ocp {

class ShootingProblem {
 public:
  ShootingProblem(const VectorX& x0, std::vector<std::shared_ptr<ActionModel>> running,
                  std::shared_ptr<ActionModel> terminal);

  int T() const { return static_cast<int>(running_.size()); }
  const VectorX& x0() const { return x0_; }
  void setX0(const VectorX& x0);
  const std::vector<std::shared_ptr<ActionModel>>& runningModels() const { return running_; }
  const std::shared_ptr<ActionModel>& terminalModel() const { return terminal_; }
  std::vector<std::shared_ptr<ActionData>>& runningDatas() { return runningDatas_; }
  const std::vector<std::shared_ptr<ActionData>>& runningDatas() const { return runningDatas_; }
  std::shared_ptr<ActionData>& terminalData() { return terminalData_; }
  const std::shared_ptr<ActionData>& terminalData() const { return terminalData_; }

  /// Threads that calc and calcDiff evaluate the knots with: 1 (the default) is the calling
  /// thread alone; n > 1 needs a build with OpenMP (the CMake option MCOP_OPENMP, on by default
  /// when the compiler has it) and throws otherwise. Each knot is computed in its own data and the
  /// cost summed in knot order, so every result is bit-identical whatever the count. rollout is
  /// sequential by nature and always runs on the calling thread.
  void setThreads(int n);
  int threads() const { return threads_; }
  /// Whether this build can evaluate knots in parallel (it was built with OpenMP).
  static bool parallelAvailable();

  /// calc at every knot for the trajectory (xs: T+1, us: T); returns the total cost.
  double calc(const std::vector<VectorX>& xs, const std::vector<VectorX>& us);
  /// calcDiff at every knot (after calc on the same trajectory).
  void calcDiff(const std::vector<VectorX>& xs, const std::vector<VectorX>& us);
  /// xs from x0 and us through the dynamics; returns it in `xs` (T+1 preallocated entries).
  void rollout(const std::vector<VectorX>& us, std::vector<VectorX>& xs);
  /// Controls that keep each x_k still (ActionModel::quasiStatic).
  void quasiStatic(std::vector<VectorX>& us, const std::vector<VectorX>& xs);

 private:
  VectorX x0_;
  std::vector<std::shared_ptr<ActionModel>> running_;
  std::shared_ptr<ActionModel> terminal_;
  std::vector<std::shared_ptr<ActionData>> runningDatas_;
  std::shared_ptr<ActionData> terminalData_;
  int threads_ = 1;
};

}  // namespace mcop::ocp
