// SRDF loader (mcop::loadSrdfPostures) on any bytes, against the arm and the planar hopper (a
// revolute chain, and a planar root whose configuration is not a vector space): postures or an
// mcop::Error. The loader reads a file, so each input is written to one per process.
#include <unistd.h>

#include <fstream>

#include "fuzz_support.hpp"
#include "mcop/error.hpp"
#include "mcop/multibody/srdf.hpp"
#include "mcop/multibody/urdf.hpp"

namespace {
const mcop::Model& arm() {
  static const mcop::Model m = mcop::buildModelFromUrdf(fuzz::sourceDir() + "/assets/robots/arm7.urdf");
  return m;
}
const mcop::Model& hopper() {
  static const mcop::Model m = [] {
    mcop::UrdfOptions o;
    o.root = mcop::RootJoint::Planar;
    return mcop::buildModelFromUrdf(fuzz::sourceDir() + "/assets/robots/planar_hopper.urdf", o);
  }();
  return m;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/mcop_fuzz_srdf_" + std::to_string(getpid()) + ".srdf";
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  for (const mcop::Model* m : {&arm(), &hopper()}) {
    try {
      (void)mcop::loadSrdfPostures(*m, path);
    } catch (const mcop::Error&) {
    }
  }
  return 0;
}
