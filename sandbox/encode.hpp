#pragma once
// JSON codecs of the sandbox (sandbox/API.md): the model's visual description, trajectories
// (world placements of every visual element per knot, centre of mass, frame trails, contact
// forces — computed here, so the browser only draws), the solver's traces and the full matrices
// of one backward pass.
#include <Eigen/Eigenvalues>
#include <cstdint>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mcop/algorithms/centroidal.hpp"
#include "mcop/multibody/data.hpp"
#include "mcop/problem/kkt.hpp"
#include "mcop/problem/lesson.hpp"
#include "mcop/problem/problem.hpp"
#include "mcop/solvers/ddp.hpp"

namespace sandbox {

using nlohmann::json;

/// Steady-clock microseconds (CLOCK_MONOTONIC: comparable between processes of one machine).
std::int64_t stampMicros();

/// x rounded to 7 significant digits (finite values; others unchanged).
double round7(double x);

/// Turns states and controls of one problem into trajectory objects. Owns a Data for the
/// kinematics; one encoder per session, used by one thread at a time.
class TrajectoryEncoder {
 public:
  explicit TrajectoryEncoder(const mcop::problem::BuiltProblem& built);
  /// The `model` event's payload (without stamp/session/lesson keys).
  json model() const;
  /// The costs whose target has a place in space (API.md, `goals`): points, placements, the CoM
  /// target, and reference postures (placements of every visual at the reference q).
  json goals();
  /// A trajectory object of xs (T + 1) and us (T) as JSON text (written directly: these are the
  /// large payloads of the stream). When `problem` is given, its running datas must hold calc at
  /// (xs, us): contact forces are read from them.
  std::string trajectory(const std::vector<mcop::VectorX>& xs, const std::vector<mcop::VectorX>& us,
                         const mcop::ocp::ShootingProblem* problem);
  /// The phases for the viewer: knots, dynamics, contact frames and their friction coefficients
  /// (in `model`, and again in every `initial`: a parameter can change them).
  json phases() const;
  /// Box around the robot over xs: {"min": [3], "max": [3]}.
  json bounds(const std::vector<mcop::VectorX>& xs);

 private:
  const mcop::problem::BuiltProblem& built_;
  mcop::Data data_;
  mcop::CentroidalTerms centroidal_;  ///< h_G of each state for the trajectory's `momentum`
  std::vector<std::string> frameNames_;  ///< output frames, then the goals' frames
  std::vector<int> frameIds_;
  // workspaces of trajectory(), reused between calls
  struct ContactForce {
    const std::string* frame;
    mcop::Vector3 position, force;  ///< force (N), or the impulse (N·s) at an impulse knot
    bool impulse = false;
  };
  std::vector<double> pose_, com_, trail_, momentum_;
  std::vector<ContactForce, Eigen::aligned_allocator<ContactForce>> contacts_;
  std::vector<std::size_t> contactStart_;
};

/// The scalars of the backward half of a trace (its per-knot summaries: knotsText).
json backwardJson(const mcop::solvers::IterationTrace& t);
/// The per-knot summaries as JSON text, with the smallest eigenvalue of each Quu (`quuEig`).
std::string knotsText(const mcop::solvers::IterationTrace& t,
                      const std::vector<mcop::VectorX>& quuEig);
/// One line-search trial (index = its position in the trace).
json trialJson(const mcop::solvers::IterationTrace& t, std::size_t index);
/// The whole trace but the per-knot summaries (sent with the backward event); trials without
/// trajectories.
json iterationJson(const mcop::solvers::IterationTrace& t);

/// The matrices of one backward pass, copied right after it (GET …/iterations/{n}).
struct BackwardMatrices {
  int iteration = 0;
  double reg = 0.0;
  std::vector<mcop::VectorX> Qx, Qu, k, Vx, QuuEig;
  std::vector<mcop::MatrixX> Qxx, Qux, Quu, K, Vxx;
  std::size_t bytes = 0;
  /// Copies the solver's matrices after a backward pass (in place when the sizes match).
  void assign(const mcop::solvers::SolverDDP& solver, int iteration,
              Eigen::SelfAdjointEigenSolver<mcop::MatrixX>& es);
  /// All knots, or only knot `only` (with the terminal Vx, Vxx either way).
  json toJson(std::optional<std::size_t> only = std::nullopt) const;
};

json matrixJson(const mcop::MatrixX& m);
/// The KKT system of a knot for GET /api/sessions/{id}/kkt (API.md): blocks, labels, solution.
json kktJson(const mcop::problem::KktSystem& k, const mcop::Model& model);
/// One figure's result as the `checks` event and `sandbox run --json` write it (API.md).
json figureJson(const mcop::problem::FigureResult& f);
json vectorJson(const mcop::VectorX& v, bool rounded = false);

/// The trajectory as CSV: t, q0…, v0…, u0… (controls empty on the last row).
std::string trajectoryCsv(const mcop::Model& model, double dt, const std::vector<mcop::VectorX>& xs,
                          const std::vector<mcop::VectorX>& us);

}  // namespace sandbox
