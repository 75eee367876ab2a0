// URDF loader (mcop::buildModelFromUrdfString) on any bytes, for each root joint: a model or an
// mcop::Error. A model that loads is also run once through the algorithms that size by nv (RNEA,
// CRBA) at its neutral configuration, so a model that loads and then breaks them is found too.
#include "fuzz_support.hpp"
#include "mcop/algorithms/crba.hpp"
#include "mcop/algorithms/rnea.hpp"
#include "mcop/error.hpp"
#include "mcop/multibody/configuration.hpp"
#include "mcop/multibody/data.hpp"
#include "mcop/multibody/urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string xml = fuzz::text(data, size);
  for (mcop::RootJoint root : {mcop::RootJoint::Fixed, mcop::RootJoint::Planar, mcop::RootJoint::Free}) {
    mcop::UrdfOptions o;
    o.root = root;
    try {
      const mcop::Model m = mcop::buildModelFromUrdfString(xml, o, nullptr, "<fuzz>", fuzz::sourceDir() + "/assets/robots");
      mcop::Data d(m);
      const mcop::VectorX q = mcop::neutral(m);
      const mcop::VectorX v = mcop::VectorX::Zero(m.nv);
      mcop::rnea(m, d, q, v, v);
      mcop::crba(m, d, q);
    } catch (const mcop::Error&) {
    }
  }
  return 0;
}
