#include "hybridyn/prs3/forward_kinematics.hpp"

namespace hybridyn {

void complete_outputs(const Model& m, const HybridStructure& s, ForwardKinematicsResult& r, RowMatrix& F) {
  frames(m, r.q, F);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.tool_rotation(i, j) = F(s.tool_frame, 3 * i + j);
    r.tool_position[i] = F(s.tool_frame, 9 + i);
  }
  r.passive_angles.resize(m.generated().nderived);
  derived(m, r.q, r.passive_angles);
}

void complete_outputs(const Model& m, const HybridStructure& s, ForwardKinematicsResult& r) {
  RowMatrix F(m.generated().nframes, 12);
  complete_outputs(m, s, r, F);
}

ForwardKinematicsWorkspace::ForwardKinematicsWorkspace(const Model& m, const HybridStructure& s)
    : assembly(m), F(m.generated().nframes, 12) {
  if (assembly.roles.loop_passive != s.loop_passive || assembly.roles.actuated != s.actuated)
    throw std::invalid_argument("forward_kinematics: the hybrid structure was read from another model");
  solution.q.resize(m.nq());
}

ForwardKinematicsResult forward_kinematics(const Model& m, const HybridStructure& s,
                                           const Eigen::Ref<const Eigen::VectorXd>& actuated,
                                           const Eigen::Ref<const Eigen::VectorXd>& seed,
                                           const ForwardKinematicsOptions& o) {
  ForwardKinematicsWorkspace ws(m, s);
  ForwardKinematicsResult r;
  forward_kinematics(m, s, actuated, seed, ws, r, o);
  return r;
}

void forward_kinematics(const Model& m, const HybridStructure& s, const Eigen::Ref<const Eigen::VectorXd>& actuated,
                        const Eigen::Ref<const Eigen::VectorXd>& seed, ForwardKinematicsWorkspace& ws,
                        ForwardKinematicsResult& r, const ForwardKinematicsOptions& o) {
  AssemblyOptions a;
  a.tolerance = o.tolerance;
  a.max_iterations = o.max_iterations;
  a.max_condition = o.max_condition;
  a.max_step = o.max_step;
  a.name = "forward kinematics";
  assemble(m, actuated, seed, ws.assembly, ws.solution, a);
  r.q = ws.solution.q;  // no allocation once sized
  r.iterations = ws.solution.iterations;
  r.residual = ws.solution.residual;
  complete_outputs(m, s, r, ws.F);
}

}  // namespace hybridyn
