#include "ik/ik_solver.h"

#include <array>
#include <utility>

#include "common/error.h"
#include "ik/kdl_ik.h"
#include "ik/levenberg_marquardt_ik.h"
#include "ik/paper_algorithm1_ik.h"

namespace isoemp {
namespace {
const std::array<std::pair<IkMethod, const char*>, 4> kMethodNames{{
    {IkMethod::kLevenbergMarquardt, "lm"},
    {IkMethod::kPaperAlgorithm1, "paper"},
    {IkMethod::kKdlNrJl, "kdl-nrjl"},
    {IkMethod::kKdlLma, "kdl-lma"},
}};
}  // namespace

IkMethod ik_method_from_name(const std::string& name, const std::string& where) {
  for (const auto& [method, text] : kMethodNames) {
    if (name == text) return method;
  }
  throw Error(where + ": unknown IK method '" + name +
              "' (expected lm, paper, kdl-nrjl or kdl-lma)");
}

std::string ik_method_name(IkMethod method) {
  for (const auto& [m, text] : kMethodNames) {
    if (m == method) return text;
  }
  return "lm";
}

std::unique_ptr<IkSolver> make_ik_solver(IkMethod method, const RobotModel& model,
                                         const IkOptions& options) {
  switch (method) {
    case IkMethod::kPaperAlgorithm1:
      return std::make_unique<PaperAlgorithm1Ik>(model, options);
    case IkMethod::kKdlNrJl:
      return std::make_unique<KdlIk>(model, options, KdlIk::Variant::kNrJl);
    case IkMethod::kKdlLma:
      return std::make_unique<KdlIk>(model, options, KdlIk::Variant::kLma);
    case IkMethod::kLevenbergMarquardt:
      break;
  }
  return std::make_unique<LevenbergMarquardtIk>(model, options);
}

}  // namespace isoemp
