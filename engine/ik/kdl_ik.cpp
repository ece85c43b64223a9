#include "ik/kdl_ik.h"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include "common/error.h"
#include "ik/ik_result_fill.h"
#include "kinematics/kinematics_workspace.h"

namespace isoemp {
namespace {

KDL::Frame to_kdl(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                                  r(2, 1), r(2, 2)),
                    KDL::Vector(t.translation().x(), t.translation().y(), t.translation().z()));
}

// One segment per joint as kdl_parser builds them: the joint sits at its origin, its axis
// expressed in the parent frame, and the segment's tip frame is the origin.
KDL::Chain to_kdl_chain(const RobotModel& model) {
  KDL::Chain chain;
  for (const Joint& j : model.joints()) {
    const KDL::Frame origin = to_kdl(j.origin);
    const KDL::Vector axis = origin.M * KDL::Vector(j.axis.x(), j.axis.y(), j.axis.z());
    const KDL::Joint::JointType type =
        j.is_revolute() ? KDL::Joint::RotAxis : KDL::Joint::TransAxis;
    chain.addSegment(
        KDL::Segment(j.child_link, KDL::Joint(j.name, origin.p, axis, type, j.multiplier), origin));
  }
  chain.addSegment(KDL::Segment("end", KDL::Joint(KDL::Joint::None), to_kdl(model.end_offset())));
  return chain;
}

}  // namespace

struct KdlIk::Impl {
  Impl(const RobotModel& model, const IkOptions& options, Variant variant)
      : chain(to_kdl_chain(model)),
        q_min(model.dof()),
        q_max(model.dof()),
        seed(model.dof()),
        out(model.dof()),
        fk(chain),
        vel(chain),
        ws(model) {
    for (int i = 0; i < model.dof(); ++i) {
      // KDL's NR_JL wraps out-of-range values; give continuous joints a finite range.
      const Joint& j = model.joints()[i];
      q_min(i) = j.has_limits() ? j.lower : -1e10;
      q_max(i) = j.has_limits() ? j.upper : 1e10;
    }
    if (variant == Variant::kNrJl) {
      nr_jl = std::make_unique<KDL::ChainIkSolverPos_NR_JL>(
          chain, q_min, q_max, fk, vel, options.max_iterations, options.tolerance);
    } else {
      Eigen::Matrix<double, 6, 1> L;
      const double w = options.mode == IkMode::kPose ? options.orientation_weight : 0.0;
      L << 1, 1, 1, w, w, w;
      lma = std::make_unique<KDL::ChainIkSolverPos_LMA>(chain, L, options.tolerance,
                                                        options.max_iterations);
    }
  }
  KDL::Chain chain;
  KDL::JntArray q_min, q_max, seed, out;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainIkSolverVel_pinv vel;
  std::unique_ptr<KDL::ChainIkSolverPos_NR_JL> nr_jl;
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> lma;
  KinematicsWorkspace ws;
  Eigen::VectorXd q;
};

KdlIk::KdlIk(const RobotModel& model, const IkOptions& options, Variant variant)
    : IkSolver(model, options), variant_(variant) {
  if (variant == Variant::kNrJl && options.mode != IkMode::kPose) {
    throw Error("KDL NR_JL solves full poses only: use ik mode \"pose\" or another method");
  }
  impl_ = std::make_unique<Impl>(model, options, variant);
}

KdlIk::~KdlIk() = default;

std::unique_ptr<IkSolver> KdlIk::clone() const {
  return std::make_unique<KdlIk>(model_, options_, variant_);
}

void KdlIk::solve(const Eigen::Isometry3d& target, const Eigen::Ref<const Eigen::VectorXd>& seed,
                  IkResult& result) {
  Impl& s = *impl_;
  s.seed.data = seed;
  const KDL::Frame goal = to_kdl(target);
  int iterations = options_.max_iterations;
  if (s.nr_jl) {
    s.nr_jl->CartToJnt(s.seed, goal, s.out);
  } else {
    s.lma->CartToJnt(s.seed, goal, s.out);
    iterations = s.lma->lastNrOfIter;
  }
  s.q = s.out.data;
  model_.clamp(s.q);
  fill_ik_result(model_, options_, target, s.q, s.ws, result);
  result.iterations = iterations;
  result.restarts = 0;
}

}  // namespace isoemp
