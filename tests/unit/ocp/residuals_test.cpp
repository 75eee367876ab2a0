// Every residual's Rx and Ru against central finite differences through StateMultibody::integrate
// (DESIGN.md convention 9), on the four scenes: running knots evaluated through the free or
// contact differential model, terminal knots through calcTerminal / calcDiffTerminal.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "mcop/error.hpp"
#include "mcop/lie/se3.hpp"
#include "mcop/algorithms/centroidal.hpp"
#include "mcop/algorithms/com.hpp"
#include "mcop/ocp/activations.hpp"
#include "mcop/ocp/residuals_centroidal.hpp"
#include "mcop/ocp/residuals_contact.hpp"
#include "mcop/ocp/residuals_frame.hpp"
#include "mcop/ocp/residuals_joint.hpp"
#include "ocp_fixtures.hpp"

namespace mcop::test {
namespace {

using namespace mcop::ocp;

// All residuals applicable to the scene, with references near the nominal values so that the
// logarithms stay away from their cut (‖ω‖ = π).
std::shared_ptr<CostSum> allResiduals(const OcpScene& s, const VectorX& x0, bool withControl,
                                      std::mt19937& rng) {
  const int nu = s.actuation->nu();
  auto costs = std::make_shared<CostSum>(s.state, nu);
  Data d(*s.model);
  forwardKinematics(*s.model, d, x0.head(s.model->nq));
  const SE3 oMf = updateFramePlacement(*s.model, d, s.frame);
  Vector6 pert = randomVector(rng, 6, 0.3);
  const SE3 ref = oMf * lie::exp6(pert);
  costs->add("placement", std::make_shared<ResidualFramePlacement>(s.state, s.frame, ref, nu), 1.0);
  costs->add("rotation", std::make_shared<ResidualFrameRotation>(s.state, s.frame, ref.R, nu), 1.0);
  costs->add("velocity_local", std::make_shared<ResidualFrameVelocity>(
      s.state, s.frame, Vector6(randomVector(rng, 6)), ReferenceFrame::LOCAL, nu), 1.0);
  costs->add("velocity_lwa", std::make_shared<ResidualFrameVelocity>(
      s.state, s.frame, Vector6(randomVector(rng, 6)), ReferenceFrame::LOCAL_WORLD_ALIGNED, nu), 1.0);
  costs->add("com", std::make_shared<ResidualCoMPosition>(s.state, Vector3(0.1, 0.2, 0.3), nu), 1.0);
  costs->add("momentum", std::make_shared<ResidualCentroidalMomentum>(s.state, Vector6(randomVector(rng, 6)), nu), 1.0);
  costs->add("com_velocity", std::make_shared<ResidualCoMVelocity>(s.state, Vector3(randomVector(rng, 3)), nu), 1.0);
  costs->add("joint_position", std::make_shared<ResidualJointPosition>(s.state, nu), 1.0);
  VectorX xref = x0;
  s.state->integrate(x0, randomVector(rng, s.state->ndx(), 0.3), xref);
  costs->add("state", std::make_shared<ResidualState>(s.state, xref, nu), 1.0);
  if (s.model->joints[1].type != JointType::Planar)
    costs->add("state_naive", std::make_shared<ResidualStateNaive>(s.state, xref, nu), 1.0);
  if (!withControl) return costs;
  costs->add("joint_torque", std::make_shared<ResidualJointTorque>(s.state, nu), 1.0);
  costs->add("control", std::make_shared<ResidualControl>(s.state, randomVector(rng, nu)), 1.0);
  const std::vector<int>& dofs = s.actuation->dofs();
  for (std::size_t c = 0; c < s.contacts.size(); ++c) {
    const int ci = static_cast<int>(c);
    const std::string tag = std::to_string(c);
    costs->add("force" + tag, std::make_shared<ResidualContactForce>(
        s.state, s.contacts, ci, VectorX::Constant(s.contacts[c].dim(), 1.0), dofs), 1.0);
    costs->add("cone" + tag, std::make_shared<ResidualContactFrictionCone>(
        s.state, s.contacts, ci, 0.7, dofs), 1.0);
    if (s.contacts[c].type == ContactType::Flat6D) {
      costs->add("cop" + tag, std::make_shared<ResidualContactCoP>(
          s.state, s.contacts, ci, 0.1, 0.05, dofs), 1.0);
      costs->add("wrench" + tag, std::make_shared<ResidualContactWrenchCone>(
          s.state, s.contacts, ci, 0.7, 0.1, 0.05, dofs), 1.0);
    }
  }
  return costs;
}

// The blocks a residual declares zero (usesConfiguration / usesVelocity / usesControl) are zero
// in the finite-difference Jacobians, and the block it declares identity (identityJacobianAfter)
// is exactly the identity in its analytical one: CostSum skips those blocks.
void checkDeclaredStructure(const Residual& res, const MatrixX& RxFd, const MatrixX& RuFd,
                            const ResidualData& rd, bool terminal, const std::string& what) {
  const int nv = static_cast<int>(RxFd.cols()) / 2;
  const double tol = 1e-7 * (1.0 + scaleOf(RxFd) + scaleOf(RuFd));
  if (!res.usesConfiguration()) {
    EXPECT_LT(RxFd.leftCols(nv).cwiseAbs().maxCoeff(), tol) << what << ": depends on q";
  }
  if (!res.usesVelocity()) {
    EXPECT_LT(RxFd.rightCols(nv).cwiseAbs().maxCoeff(), tol) << what << ": depends on v";
  }
  if (!res.usesControl() && !terminal && RuFd.size() > 0) {
    EXPECT_LT(RuFd.cwiseAbs().maxCoeff(), tol) << what << ": depends on u";
  }
  const int k = res.identityJacobianAfter();
  if (k < 0) return;
  const bool usesX = res.usesConfiguration() || res.usesVelocity();
  ASSERT_NE(usesX, res.usesControl()) << what << ": an identity block needs one variable";
  if (!usesX && terminal) return;
  const MatrixX& R = usesX ? rd.Rx : rd.Ru;
  ASSERT_EQ(R.rows(), R.cols()) << what;
  const int n = static_cast<int>(R.rows()) - k;
  EXPECT_EQ(R.bottomRightCorner(n, n), MatrixX::Identity(n, n)) << what << ": not the identity";
  EXPECT_EQ(R.topRightCorner(k, n).norm() + R.bottomLeftCorner(n, k).norm(), 0.0) << what;
}

// The model a scene's knot runs the costs through: the free one at terminal knots (calcTerminal),
// the scene's own (free or contact) at running knots.
std::shared_ptr<DiffActionModel> diffFor(const OcpScene& s, std::shared_ptr<CostSum> costs, bool terminal) {
  if (terminal) return std::make_shared<DiffActionFreeFwd>(s.state, *s.actuation, std::move(costs));
  return makeDiff(s, std::move(costs));
}

// calc then calcDiff at (x, u), or their terminal versions at x.
void evaluate(const DiffActionModel& diff, DiffActionData& d, bool terminal, const VectorX& x, const VectorX& u) {
  if (terminal) {
    diff.calcTerminal(d, x);
    diff.calcDiffTerminal(d, x);
  } else {
    diff.calc(d, x, u);
    diff.calcDiff(d, x, u);
  }
}

void checkScene(const std::string& name, bool terminal) {
  const OcpScene s = makeOcpScene(name);
  std::mt19937 rng(7);
  const VectorX x = randomStateNear(s, rng);
  const VectorX u = randomVector(rng, s.actuation->nu(), 2.0);
  auto costs = allResiduals(s, x, !terminal, rng);
  auto diff = diffFor(s, costs, terminal);
  auto d = diff->createData();
  auto dfd = diff->createData();
  evaluate(*diff, *d, terminal, x, u);
  const double h = 1e-6;
  for (std::size_t i = 0; i < costs->terms().size(); ++i) {
    const CostTerm& t = costs->terms()[i];
    const ResidualData& rd = *d->costs->residuals[i];
    auto rOfX = [&](const VectorX& xx) -> VectorX {
      if (terminal) diff->calcTerminal(*dfd, xx); else diff->calc(*dfd, xx, u);
      return dfd->costs->residuals[i]->r;
    };
    auto rOfU = [&](const VectorX& uu) -> VectorX {
      diff->calc(*dfd, x, uu);
      return dfd->costs->residuals[i]->r;
    };
    const MatrixX Rx = fdState(*s.state, x, h, rOfX);
    const std::string what = name + (terminal ? " terminal " : " ") + t.name;
    expectMatrixNear(rd.Rx, Rx, fdTolerance(h, scaleOf(Rx)), what + " Rx");
    MatrixX Ru = MatrixX::Zero(t.residual->nr(), s.actuation->nu());
    if (!terminal && s.actuation->nu() > 0) {
      Ru = fdVector(u, h, rOfU);
      expectMatrixNear(rd.Ru, Ru, fdTolerance(h, scaleOf(Ru)), what + " Ru");
    }
    checkDeclaredStructure(*t.residual, Rx, Ru, rd, terminal, what);
  }
}

// CostSum's ℓ_x, ℓ_u, ℓ_xx, ℓ_xu, ℓ_uu, which skip zero and identity blocks, against the dense
// Gauss–Newton sums Σ w Rxᵀ Ar, Σ w Rxᵀ diag(Arr) Rx, … of the same residual data, with weights
// and activations whose Hessians are not the identity (weighted quadratic, barrier).
void checkCostSumAgainstDenseSums(const std::string& name) {
  const OcpScene s = makeOcpScene(name);
  std::mt19937 rng(11);
  const VectorX x = randomStateNear(s, rng);
  const int nu = s.actuation->nu(), ndx = s.state->ndx();
  const VectorX u = randomVector(rng, nu, 2.0);
  auto base = allResiduals(s, x, true, rng);
  auto costs = std::make_shared<CostSum>(s.state, nu);
  std::uniform_real_distribution<double> weight(0.5, 3.0);
  for (std::size_t i = 0; i < base->terms().size(); ++i) {
    const CostTerm& t = base->terms()[i];
    const int nr = t.residual->nr();
    std::shared_ptr<Activation> act;
    if (i % 3 == 0) act = std::make_shared<ActivationWeightedQuad>(
        VectorX(randomVector(rng, nr).cwiseAbs()));
    else if (i % 3 == 1) act = std::make_shared<ActivationQuadraticBarrier>(
        VectorX::Constant(nr, -0.05), VectorX::Constant(nr, 0.05));
    else act = std::make_shared<ActivationQuad>(nr);
    costs->add(t.name, t.residual, act, weight(rng));
  }
  auto diff = makeDiff(s, costs);
  auto d = diff->createData();
  diff->calc(*d, x, u);
  diff->calcDiff(*d, x, u);
  VectorX Lx = VectorX::Zero(ndx), Lu = VectorX::Zero(nu);
  MatrixX Lxx = MatrixX::Zero(ndx, ndx), Lxu = MatrixX::Zero(ndx, nu), Luu = MatrixX::Zero(nu, nu);
  for (std::size_t i = 0; i < costs->terms().size(); ++i) {
    const double w = costs->terms()[i].weight;
    const ResidualData& r = *d->costs->residuals[i];
    const ActivationData& a = *d->costs->activations[i];
    Lx += w * r.Rx.transpose() * a.Ar;
    Lu += w * r.Ru.transpose() * a.Ar;
    Lxx += w * r.Rx.transpose() * a.Arr.asDiagonal() * r.Rx;
    Lxu += w * r.Rx.transpose() * a.Arr.asDiagonal() * r.Ru;
    Luu += w * r.Ru.transpose() * a.Arr.asDiagonal() * r.Ru;
  }
  const CostData& c = *d->costs;
  const double tol = 1e-12;
  expectMatrixNear(c.Lx, Lx, tol * (1.0 + scaleOf(Lx)), name + " Lx");
  expectMatrixNear(c.Lu, Lu, tol * (1.0 + scaleOf(Lu)), name + " Lu");
  expectMatrixNear(c.Lxx, Lxx, tol * (1.0 + scaleOf(Lxx)), name + " Lxx");
  expectMatrixNear(c.Lxu, Lxu, tol * (1.0 + scaleOf(Lxu)), name + " Lxu");
  expectMatrixNear(c.Luu, Luu, tol * (1.0 + scaleOf(Luu)), name + " Luu");
}

// Residual::framesRead: each residual alone in a cost sum, so that the action model places only
// the frames it says it reads, on a Data whose every frame placement was first set to NaN, gives
// the values and Jacobians it gives with every frame placed (a second term that does not say
// forces that) — at running and terminal knots. A residual that reads a frame it does not list
// reads NaN there, which `Liar` shows the check catches.
class Undeclared : public Residual {  // says nothing: every frame is placed
 public:
  Undeclared(std::shared_ptr<const StateMultibody> state, int nu) : Residual(std::move(state), 1, nu) {}
  void calc(ResidualData& d, const ResidualContext&, RefConstVector, RefConstVector) const override { d.r.setZero(); }
  void calcDiff(ResidualData&, const ResidualContext&, RefConstVector, RefConstVector) const override {}
  std::string name() const override { return "undeclared"; }
};
class Liar : public ResidualFrameTranslation {  // reads its frame, says it reads none
 public:
  using ResidualFrameTranslation::ResidualFrameTranslation;
  bool framesRead(std::vector<int>&) const override { return true; }
};

struct Evaluated {
  VectorX r;
  MatrixX Rx, Ru;
};
Evaluated evaluateAlone(const OcpScene& s, const CostTerm& t, bool placeAll, bool terminal,
                        const VectorX& x, const VectorX& u) {
  const int nu = s.actuation->nu();
  auto costs = std::make_shared<CostSum>(s.state, nu);
  costs->add(t.name, t.residual, 1.0);
  if (placeAll) {
    costs->add("undeclared", std::make_shared<Undeclared>(s.state, nu), 1.0);
    EXPECT_EQ(costs->framesRead(), nullptr);
  } else {
    EXPECT_NE(costs->framesRead(), nullptr) << t.name << " does not say which frames it reads";
  }
  auto diff = diffFor(s, costs, terminal);
  auto d = diff->createData();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (SE3& oMf : d->pin.oMf) {
    oMf.R.setConstant(nan);
    oMf.p.setConstant(nan);
  }
  evaluate(*diff, *d, terminal, x, u);
  const ResidualData& rd = *d->costs->residuals[0];
  return {rd.r, rd.Rx, rd.Ru};
}

void checkFramesRead(const std::string& name, bool terminal) {
  const OcpScene s = makeOcpScene(name);
  std::mt19937 rng(5);
  const VectorX x = randomStateNear(s, rng);
  const VectorX u = randomVector(rng, s.actuation->nu(), 2.0);
  auto all = allResiduals(s, x, !terminal, rng);
  for (const CostTerm& t : all->terms()) {
    std::vector<int> frames;
    ASSERT_TRUE(t.residual->framesRead(frames)) << name << " " << t.name << " does not say";
    for (int f : frames) ASSERT_TRUE(f >= 0 && f < static_cast<int>(s.model->frames.size())) << t.name;
    const Evaluated own = evaluateAlone(s, t, false, terminal, x, u);
    const Evaluated ref = evaluateAlone(s, t, true, terminal, x, u);
    const std::string what = name + (terminal ? " terminal " : " ") + t.name;
    ASSERT_TRUE(ref.r.allFinite() && ref.Rx.allFinite() && ref.Ru.allFinite()) << what;
    EXPECT_EQ(own.r, ref.r) << what;
    EXPECT_EQ(own.Rx, ref.Rx) << what;
    EXPECT_EQ(own.Ru, ref.Ru) << what;
  }
  int notContact = 1;  // a frame the contact solve does not place either
  auto placedByContacts = [&](int f) {
    return std::any_of(s.contacts.begin(), s.contacts.end(), [f](const auto& c) { return c.frame == f || c.frame2 == f; });
  };
  while (placedByContacts(notContact)) ++notContact;
  const CostTerm liar{"liar", std::make_shared<Liar>(s.state, notContact, Vector3::Zero(), s.actuation->nu()), nullptr, 1.0};
  EXPECT_FALSE(evaluateAlone(s, liar, false, terminal, x, u).r.allFinite()) << name << ": the NaN frames are not read";
}

class ResidualScenes : public ::testing::TestWithParam<std::string> {};

TEST_P(ResidualScenes, RunningJacobiansMatchFiniteDifferences) { checkScene(GetParam(), false); }
TEST_P(ResidualScenes, TerminalJacobiansMatchFiniteDifferences) { checkScene(GetParam(), true); }
TEST_P(ResidualScenes, CostSumEqualsDenseGaussNewtonSums) {
  checkCostSumAgainstDenseSums(GetParam());
}
TEST_P(ResidualScenes, RunningKnotsPlaceOnlyTheFramesTheCostsRead) { checkFramesRead(GetParam(), false); }
TEST_P(ResidualScenes, TerminalKnotsPlaceOnlyTheFramesTheCostsRead) { checkFramesRead(GetParam(), true); }

INSTANTIATE_TEST_SUITE_P(Scenes, ResidualScenes, ::testing::ValuesIn(ocpSceneNames()),
                         [](const auto& info) { return info.param; });

// Oracles with a closed form: at the reference, placement / rotation residuals vanish; the CoM
// residual equals the library's centerOfMass; the frame velocity equals frameVelocity.
TEST(Residuals, ValuesAgreeWithKinematics) {
  const OcpScene s = makeOcpScene("quadruped_3d");
  std::mt19937 rng(3);
  const VectorX x = randomStateNear(s, rng);
  const int nu = s.actuation->nu();
  Data d(*s.model);
  forwardKinematics(*s.model, d, x.head(s.model->nq), x.tail(s.model->nv));
  updateFramePlacements(*s.model, d);
  ResidualContext ctx;
  ctx.pin = &d;
  const VectorX u = VectorX::Zero(nu);
  ResidualFramePlacement place(s.state, s.frame, d.oMf[s.frame], nu);
  auto pd = place.createData();
  place.calc(*pd, ctx, x, u);
  EXPECT_LT(pd->r.norm(), 1e-12);
  ResidualFrameRotation rot(s.state, s.frame, d.oMf[s.frame].R, nu);
  auto rdd = rot.createData();
  rot.calc(*rdd, ctx, x, u);
  EXPECT_LT(rdd->r.norm(), 1e-12);
  ResidualCoMPosition com(s.state, Vector3::Zero(), nu);
  auto cd = com.createData();
  com.calc(*cd, ctx, x, u);
  Data d2(*s.model);
  EXPECT_LT((cd->r - centerOfMass(*s.model, d2, x.head(s.model->nq))).norm(), 1e-12);
  ResidualFrameVelocity vel(s.state, s.frame, Vector6::Zero(), ReferenceFrame::LOCAL, nu);
  auto vd = vel.createData();
  vel.calc(*vd, ctx, x, u);
  EXPECT_LT((vd->r - frameVelocity(*s.model, d, s.frame, ReferenceFrame::LOCAL)).norm(), 1e-12);
  // the momentum residuals against the algorithm and the CoM Jacobian
  ResidualCentroidalMomentum hg(s.state, Vector6::Zero(), nu);
  auto hd = hg.createData();
  hg.calc(*hd, ctx, x, u);
  Data d3(*s.model);
  CentroidalTerms t(*s.model);
  EXPECT_LT((hd->r - computeCentroidalMomentum(*s.model, d3, t, x.head(s.model->nq), x.tail(s.model->nv))).norm(), 1e-12);
  ResidualCoMVelocity cv(s.state, Vector3::Zero(), nu);
  auto cvd = cv.createData();
  cv.calc(*cvd, ctx, x, u);
  Data d4(*s.model);
  const Vector3 vcom = jacobianCenterOfMass(*s.model, d4, x.head(s.model->nq)) * x.tail(s.model->nv);
  EXPECT_LT((cvd->r - vcom).norm(), 1e-12 * (1.0 + vcom.norm()));
}

TEST(Residuals, ContactResidualsRejectBadContacts) {
  const OcpScene s = makeOcpScene("quadruped_3d");
  const std::vector<int>& dofs = s.actuation->dofs();
  EXPECT_THROW(ResidualContactForce(s.state, s.contacts, 4, VectorX::Zero(3), dofs), Error);
  EXPECT_THROW(ResidualContactCoP(s.state, s.contacts, 0, 0.1, 0.1, dofs), Error);
  // Used outside contact dynamics: a clear error, not a crash.
  ResidualContactForce f(s.state, s.contacts, 0, VectorX::Zero(3), dofs);
  auto fd = f.createData();
  Data d(*s.model);
  ResidualContext ctx;
  ctx.pin = &d;
  EXPECT_THROW(f.calc(*fd, ctx, s.state->zero(), VectorX::Zero(s.actuation->nu())), Error);
}

}  // namespace
}  // namespace mcop::test
