#include "mcop/ocp/shooting_problem.hpp"

#include <exception>

#include "mcop/error.hpp"

namespace mcop::ocp {

ShootingProblem::ShootingProblem(const VectorX& x0,
                                 std::vector<std::shared_ptr<ActionModel>> running,
                                 std::shared_ptr<ActionModel> terminal)
    : x0_(x0), running_(std::move(running)), terminal_(std::move(terminal)) {
  if (!terminal_) throw Error("ShootingProblem: no terminal model");
  for (std::size_t k = 0; k < running_.size(); ++k) {
    if (!running_[k]) throw Error("ShootingProblem: running model " + std::to_string(k) + " is null");
    if (running_[k]->state().nx() != terminal_->state().nx())
      throw Error("ShootingProblem: running model " + std::to_string(k) +
                  " has another state size than the terminal model");
    runningDatas_.push_back(running_[k]->createData());
  }
  terminalData_ = terminal_->createData();
  setX0(x0);
}

void ShootingProblem::setX0(const VectorX& x0) {
  if (x0.size() != terminal_->state().nx())
    throw Error("ShootingProblem: x0 has " + std::to_string(x0.size()) + " entries, nx = " +
                std::to_string(terminal_->state().nx()));
  if (!x0.allFinite()) throw Error("ShootingProblem: x0 is not finite");
  x0_ = x0;
}

// Knots are independent given (xs, us): with threads_ > 1 (and OpenMP) they are evaluated in
// parallel, each in its own data; the total is summed afterwards in knot order, so results do not
// depend on the number of threads. An exception thrown at a knot is rethrown on the calling thread
// (the one of the lowest such knot, as the serial loop would have), never out of the parallel region.
namespace {
template <class F>
void forEachKnot(int n, [[maybe_unused]] int threads, const F& f) {
#ifdef MCOP_USE_OPENMP
  if (threads > 1 && n > 1) {
    std::exception_ptr first;
    int firstKnot = n;
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int k = 0; k < n; ++k) {
      try {
        f(k);
      } catch (...) {
#pragma omp critical(mcop_knot_error)
        if (k < firstKnot) {
          firstKnot = k;
          first = std::current_exception();
        }
      }
    }
    if (first) std::rethrow_exception(first);
    return;
  }
#endif
  for (int k = 0; k < n; ++k) f(k);
}
}  // namespace

bool ShootingProblem::parallelAvailable() {
#ifdef MCOP_USE_OPENMP
  return true;
#else
  return false;
#endif
}

void ShootingProblem::setThreads(int n) {
  if (n < 1 || n > 256)
    throw Error("ShootingProblem: threads must be between 1 and 256, got " + std::to_string(n));
  if (n > 1 && !parallelAvailable())
    throw Error("ShootingProblem: " + std::to_string(n) +
                " threads asked for, but this build has no OpenMP (configure with -DMCOP_OPENMP=ON "
                "and a compiler that supports it)");
  threads_ = n;
}

double ShootingProblem::calc(const std::vector<VectorX>& xs, const std::vector<VectorX>& us) {
  const int n = T();
  forEachKnot(n, threads_, [&](int k) { running_[k]->calc(*runningDatas_[k], xs[k], us[k]); });
  terminal_->calc(*terminalData_, xs[n]);
  double cost = 0.0;
  for (int k = 0; k < n; ++k) cost += runningDatas_[k]->cost;
  return cost + terminalData_->cost;
}

void ShootingProblem::calcDiff(const std::vector<VectorX>& xs, const std::vector<VectorX>& us) {
  const int n = T();
  forEachKnot(n, threads_, [&](int k) { running_[k]->calcDiff(*runningDatas_[k], xs[k], us[k]); });
  terminal_->calcDiff(*terminalData_, xs[n]);
}

void ShootingProblem::rollout(const std::vector<VectorX>& us, std::vector<VectorX>& xs) {
  xs[0] = x0_;
  for (int k = 0; k < T(); ++k) {
    running_[k]->calc(*runningDatas_[k], xs[k], us[k]);
    xs[k + 1] = runningDatas_[k]->xnext;
  }
}

void ShootingProblem::quasiStatic(std::vector<VectorX>& us, const std::vector<VectorX>& xs) {
  for (int k = 0; k < T(); ++k) running_[k]->quasiStatic(*runningDatas_[k], us[k], xs[k]);
}

}  // namespace mcop::ocp
