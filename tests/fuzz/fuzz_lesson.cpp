// Lesson files (lib/problem): loadLessonString on any text, as if it were lessons/06-gauss-kkt's
// lesson.yaml (so its problem files and lesson.md resolve); then each step's problem built at its
// default parameters. Either it loads or it throws mcop::Error (LessonError names file, key, line).
#include "fuzz_support.hpp"
#include "mcop/error.hpp"
#include "mcop/problem/lesson.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string dir = fuzz::sourceDir() + "/lessons/06-gauss-kkt";
  try {
    const mcop::problem::Lesson L = mcop::problem::loadLessonString(fuzz::text(data, size), dir, "<fuzz>");
    for (const auto& step : L.steps) {
      try {
        (void)mcop::problem::buildStepProblem(L, step, {});
      } catch (const mcop::Error&) {
      }
    }
  } catch (const mcop::Error&) {
  }
  return 0;
}
