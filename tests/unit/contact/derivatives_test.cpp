// Analytical derivatives of contact and impulse dynamics against central finite differences taken
// through mcop::integrate (DESIGN.md convention 9), for every contact type, with zero Baumgarte
// gains and with kp = 10, kd = 3 (reference placements at a nearby configuration). The step is
// h = 1e-6; the tolerance 1e-6 · (1 + scale) covers truncation O(h²) and rounding O(ε |f| / h).
#include <gtest/gtest.h>

#include <tuple>

#include "contact_fixtures.hpp"

namespace mcop::test {
namespace {

constexpr double kStep = 1e-6;
constexpr int kStates = 2;

using Param = std::tuple<std::string, bool>;  // scene, with Baumgarte gains

class Derivatives : public ::testing::TestWithParam<Param> {
 protected:
  void SetUp() override {
    const bool gains = std::get<1>(GetParam());
    scene_ = makeScene(std::get<0>(GetParam()), gains ? 10.0 : 0.0, gains ? 3.0 : 0.0);
    if (!scene_) GTEST_SKIP() << std::get<0>(GetParam()) << ": ../shared is absent";
  }
  const Model& model() const { return *scene_->model; }
  /// A random state; with gains, the contact references are set at q ⊕ (small random tangent).
  State state(std::mt19937& rng) {
    const State s = randomState(model(), rng);
    const VectorX qref = integrate(model(), s.q, randomVector(rng, model().nv, 0.2));
    if (std::get<1>(GetParam())) setReferencesAt(model(), scene_->contacts, qref);
    return s;
  }
  const std::vector<RigidContact>& contacts() const { return scene_->contacts; }

 private:
  std::optional<Scene> scene_;
};

double tolerance(const MatrixX& analytic, const MatrixX& value) {
  return 1e-6 * (1.0 + std::max(scaleOf(analytic), scaleOf(value)));
}

TEST_P(Derivatives, ContactDynamicsMatchesFiniteDifferences) {
  const Model& m = model();
  Data d(m), dfd(m);
  ContactData cd(m, contacts()), cfd(m, contacts());
  std::mt19937 rng(21);
  for (int n = 0; n < kStates; ++n) {
    SCOPED_TRACE("state " + std::to_string(n));
    const State s = state(rng);
    ASSERT_EQ(contactDynamics(m, d, contacts(), cd, s.q, s.v, s.tau), ContactStatus::Ok);
    contactDynamicsDerivatives(m, d, contacts(), cd, s.q, s.v, s.tau);
    const VectorX ddq = cd.ddq, lambda = cd.lambda;
    // f(q, v, τ) = [v̇; λ]
    auto f = [&](const VectorX& q, const VectorX& v, const VectorX& tau) {
      contactDynamics(m, dfd, contacts(), cfd, q, v, tau);
      VectorX out(m.nv + cfd.nc);
      out << cfd.ddq, cfd.lambda;
      return out;
    };
    const MatrixX fq = fdConfiguration(m, s.q, kStep, [&](const VectorX& q) { return f(q, s.v, s.tau); });
    const MatrixX fv = fdVector(s.v, kStep, [&](const VectorX& v) { return f(s.q, v, s.tau); });
    const MatrixX ft = fdVector(s.tau, kStep, [&](const VectorX& t) { return f(s.q, s.v, t); });
    const int nv = m.nv, nc = cd.nc;
    expectMatrixNear(cd.ddq_dq, fq.topRows(nv), tolerance(cd.ddq_dq, ddq), "ddq_dq");
    expectMatrixNear(cd.ddq_dv, fv.topRows(nv), tolerance(cd.ddq_dv, ddq), "ddq_dv");
    expectMatrixNear(cd.ddq_dtau, ft.topRows(nv), tolerance(cd.ddq_dtau, ddq), "ddq_dtau");
    expectMatrixNear(cd.dlambda_dq, fq.bottomRows(nc), tolerance(cd.dlambda_dq, lambda), "dlambda_dq");
    expectMatrixNear(cd.dlambda_dv, fv.bottomRows(nc), tolerance(cd.dlambda_dv, lambda), "dlambda_dv");
    expectMatrixNear(cd.dlambda_dtau, ft.bottomRows(nc), tolerance(cd.dlambda_dtau, lambda),
                     "dlambda_dtau");
  }
}

TEST_P(Derivatives, ImpulseDynamicsMatchesFiniteDifferences) {
  const Model& m = model();
  Data d(m), dfd(m);
  ContactData cd(m, contacts()), cfd(m, contacts());
  std::mt19937 rng(22);
  for (const double e : {0.0, 0.5}) {
    SCOPED_TRACE("restitution " + std::to_string(e));
    const State s = state(rng);
    const VectorX& vminus = s.v;
    ASSERT_EQ(impulseDynamics(m, d, contacts(), cd, s.q, vminus, e), ContactStatus::Ok);
    impulseDynamicsDerivatives(m, d, contacts(), cd, s.q, vminus, e);
    const VectorX vplus = cd.vplus, impulse = cd.impulse;
    auto f = [&](const VectorX& q, const VectorX& v) {
      impulseDynamics(m, dfd, contacts(), cfd, q, v, e);
      VectorX out(m.nv + cfd.nc);
      out << cfd.vplus, cfd.impulse;
      return out;
    };
    const MatrixX fq = fdConfiguration(m, s.q, kStep, [&](const VectorX& q) { return f(q, vminus); });
    const MatrixX fv = fdVector(vminus, kStep, [&](const VectorX& v) { return f(s.q, v); });
    const int nv = m.nv, nc = cd.nc;
    expectMatrixNear(cd.dvplus_dq, fq.topRows(nv), tolerance(cd.dvplus_dq, vplus), "dvplus_dq");
    expectMatrixNear(cd.dvplus_dvminus, fv.topRows(nv), tolerance(cd.dvplus_dvminus, vplus),
                     "dvplus_dvminus");
    expectMatrixNear(cd.dimpulse_dq, fq.bottomRows(nc), tolerance(cd.dimpulse_dq, impulse),
                     "dimpulse_dq");
    expectMatrixNear(cd.dimpulse_dvminus, fv.bottomRows(nc),
                     tolerance(cd.dimpulse_dvminus, impulse), "dimpulse_dvminus");
  }
}

TEST_P(Derivatives, DerivativesDoNotDependOnEarlierCalls) {
  // contactDynamicsDerivatives at state B after a full evaluation at state A gives the same
  // matrices as on fresh workspaces: nothing stale is reused from the previous point.
  const Model& m = model();
  std::mt19937 rng(23);
  const State a = state(rng), b = state(rng);
  Data d(m), fresh(m);
  ContactData cd(m, contacts()), cf(m, contacts());
  contactDynamics(m, d, contacts(), cd, a.q, a.v, a.tau);
  contactDynamicsDerivatives(m, d, contacts(), cd, a.q, a.v, a.tau);
  impulseDynamics(m, d, contacts(), cd, a.q, a.v, 0.3);
  impulseDynamicsDerivatives(m, d, contacts(), cd, a.q, a.v, 0.3);
  contactDynamics(m, d, contacts(), cd, b.q, b.v, b.tau);
  contactDynamicsDerivatives(m, d, contacts(), cd, b.q, b.v, b.tau);
  contactDynamics(m, fresh, contacts(), cf, b.q, b.v, b.tau);
  contactDynamicsDerivatives(m, fresh, contacts(), cf, b.q, b.v, b.tau);
  expectMatrixNear(cd.ddq_dq, cf.ddq_dq, 1e-12 * (1.0 + scaleOf(cf.ddq_dq)), "ddq_dq (reused)");
  expectMatrixNear(cd.dlambda_dv, cf.dlambda_dv, 1e-12 * (1.0 + scaleOf(cf.dlambda_dv)),
                   "dlambda_dv (reused)");
}

TEST(DampedDerivatives, MatchFiniteDifferencesOfTheDampedSolve) {
  // With damping μ the residual is J v̇ + γ + μ λ = 0, whose derivative gives the same formula with
  // S + μ I; the derivatives must follow the damped solve, also on a rank-deficient set (the same
  // foot twice), where only the damping makes the solve well posed.
  const Model& m = *contactRobot("quadruped.urdf", RootJoint::Free);
  const auto c = [&](const char* f) { return makeContact(m, f, ContactType::Point3D, 10.0, 3.0); };
  std::mt19937 rng(24);
  for (const auto& [cs, damping] : std::vector<std::pair<std::vector<RigidContact>, double>>{
           {{c("FL_FOOT"), c("FR_FOOT"), c("HL_FOOT"), c("HR_FOOT")}, 1e-2},
           {{c("FL_FOOT"), c("HR_FOOT"), c("FL_FOOT")}, 1e-3}}) {
    const double mu = damping;  // (clang 14 cannot capture a structured binding)
    SCOPED_TRACE("damping " + std::to_string(mu));
    std::vector<RigidContact> contacts = cs;
    const State s = randomState(m, rng);
    setReferencesAt(m, contacts, integrate(m, s.q, randomVector(rng, m.nv, 0.2)));
    Data d(m), dfd(m);
    ContactData cd(m, contacts), cfd(m, contacts);
    ASSERT_EQ(contactDynamics(m, d, contacts, cd, s.q, s.v, s.tau, mu), ContactStatus::Ok);
    contactDynamicsDerivatives(m, d, contacts, cd, s.q, s.v, s.tau);
    auto f = [&](const VectorX& q, const VectorX& v, const VectorX& tau) {
      contactDynamics(m, dfd, contacts, cfd, q, v, tau, mu);
      VectorX out(m.nv + cfd.nc);
      out << cfd.ddq, cfd.lambda;
      return out;
    };
    const VectorX value = f(s.q, s.v, s.tau);
    const MatrixX fq = fdConfiguration(m, s.q, kStep, [&](const VectorX& q) { return f(q, s.v, s.tau); });
    const MatrixX fv = fdVector(s.v, kStep, [&](const VectorX& v) { return f(s.q, v, s.tau); });
    const MatrixX ft = fdVector(s.tau, kStep, [&](const VectorX& t) { return f(s.q, s.v, t); });
    MatrixX aq(m.nv + cd.nc, m.nv), av(m.nv + cd.nc, m.nv), at(m.nv + cd.nc, m.nv);
    aq << cd.ddq_dq, cd.dlambda_dq;
    av << cd.ddq_dv, cd.dlambda_dv;
    at << cd.ddq_dtau, cd.dlambda_dtau;
    expectMatrixNear(aq, fq, tolerance(aq, value), "[ddq; lambda]_dq (damped)");
    expectMatrixNear(av, fv, tolerance(av, value), "[ddq; lambda]_dv (damped)");
    expectMatrixNear(at, ft, tolerance(at, value), "[ddq; lambda]_dtau (damped)");
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Derivatives,
                         ::testing::Combine(::testing::ValuesIn(sceneNames()), ::testing::Bool()),
                         [](const ::testing::TestParamInfo<Param>& info) {
                           return std::get<0>(info.param) +
                                  (std::get<1>(info.param) ? "_baumgarte" : "_nogains");
                         });

}  // namespace
}  // namespace mcop::test

namespace mcop::test {
namespace {
// The four-bar linkage's loop closure on a fixed base (no contact with the ground at all).
INSTANTIATE_TEST_SUITE_P(FourBar, Derivatives,
                         ::testing::Combine(::testing::Values(std::string("four_bar_loop")), ::testing::Bool()),
                         [](const ::testing::TestParamInfo<Param>& info) {
                           return std::get<0>(info.param) +
                                  (std::get<1>(info.param) ? "_baumgarte" : "_nogains");
                         });
}  // namespace
}  // namespace mcop::test
