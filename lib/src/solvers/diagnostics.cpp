#include "mcop/solvers/diagnostics.hpp"

#include <cmath>

namespace mcop::solvers {

namespace {

template <class M>
const char* badness(const M& m) {
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    const double v = m.data()[i];
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return "inf";
  }
  return nullptr;
}

}  // namespace

std::string NonFinite::describe() const {
  return "knot " + std::to_string(knot) + ": " + quantity + " is not finite (" + what + ")";
}

std::optional<NonFinite> findNonFinite(const SolverDDP& s) {
  const auto& pb = s.problem();
  const int T = s.T();
  for (int k = 0; k <= T; ++k)
    if (const char* w = badness(s.xs()[static_cast<std::size_t>(k)])) return NonFinite{k, "state", w};
  for (int k = 0; k < T; ++k)
    if (const char* w = badness(s.us()[static_cast<std::size_t>(k)])) return NonFinite{k, "control", w};
  const auto& datas = pb.runningDatas();
  for (int k = 0; k < T; ++k) {
    const ocp::ActionData& d = *datas[static_cast<std::size_t>(k)];
    if (!std::isfinite(d.cost)) return NonFinite{k, "cost", std::isnan(d.cost) ? "NaN" : "inf"};
    const std::pair<const char*, const char*> items[] = {
        {"f(x, u)", badness(d.xnext)}, {"Fx", badness(d.Fx)}, {"Fu", badness(d.Fu)},
        {"Lx", badness(d.Lx)},         {"Lu", badness(d.Lu)}, {"Lxx", badness(d.Lxx)},
        {"Luu", badness(d.Luu)},       {"Lxu", badness(d.Lxu)}};
    for (const auto& [name, w] : items)
      if (w) return NonFinite{k, name, w};
  }
  const ocp::ActionData& dT = *pb.terminalData();
  if (!std::isfinite(dT.cost)) return NonFinite{T, "cost", std::isnan(dT.cost) ? "NaN" : "inf"};
  if (const char* w = badness(dT.Lx)) return NonFinite{T, "Lx", w};
  if (const char* w = badness(dT.Lxx)) return NonFinite{T, "Lxx", w};
  for (int k = T; k >= 0; --k) {
    const auto i = static_cast<std::size_t>(k);
    if (const char* w = badness(s.Vx()[i])) return NonFinite{k, "Vx", w};
    if (const char* w = badness(s.Vxx()[i])) return NonFinite{k, "Vxx", w};
    if (k == T) continue;
    if (const char* w = badness(s.Quu()[i])) return NonFinite{k, "Quu", w};
    if (const char* w = badness(s.k()[i])) return NonFinite{k, "k", w};
    if (const char* w = badness(s.K()[i])) return NonFinite{k, "K", w};
  }
  return std::nullopt;
}

std::string whyNotConverged(const SolverDDP& s, int maxIter) {
  if (const auto bad = findNonFinite(s)) return "a value is not finite: " + bad->describe();
  if (s.iter() < maxIter)
    return "the backward pass failed up to the largest regularisation (" + std::to_string(s.reg()) +
           "): some Quu is not positive definite";
  return "the iteration limit (" + std::to_string(maxIter) + ") was reached; stop " + std::to_string(s.stop()) +
         " ≥ " + std::to_string(s.thStop());
}

}  // namespace mcop::solvers
