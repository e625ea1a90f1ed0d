#include "domains/quadrotor.h"

#include "core/check.h"

namespace tadell {

DomainSpec Quadrotor::Spec() {
  DomainSpec s;
  s.name = "quadrotor";
  s.summary = "quadrotor attitude: rigid-body rates with rotor gyroscopic coupling, hover";
  s.state_names = {"roll", "pitch", "yaw", "rolldot", "pitchdot", "yawdot"};
  s.action_names = {"u_roll", "u_pitch", "u_yaw"};
  s.params = {{"Ixx", 4.5e-3, 6.5e-3, "inertia about x"},
              {"Iyy", 4.2e-3, 5.2e-3, "inertia about y"},
              {"Izz", 1.5e-2, 2.1e-2, "inertia about z"},
              {"l", 0.27, 0.30, "arm length"}};
  s.start_box = {{-0.5, 0.5}, {-0.5, 0.5}, {-0.5, 0.5}, {-1.0, 1.0}, {-1.0, 1.0}, {-1.0, 1.0}};
  s.dt = kDt;
  s.failure = "|roll| > pi/2 or |pitch| > pi/2";
  s.base_learner = "reinforce";
  return s;
}

Quadrotor::Params Quadrotor::FromVector(const std::vector<double>& v) {
  TADELL_CHECK_EQ(v.size(), 4u);
  return {v[0], v[1], v[2], v[3]};  // Jr keeps the model's value
}

Linearization Quadrotor::Linearize(const Params& p) {
  // At x = 0, u = 0 every term of the right-hand side that is not linear is a
  // product of two factors that both vanish there:
  //  - the rigid-body terms pitchd yawd, rolld yawd, rolld pitchd are products
  //    of two rates, so their derivatives (one rate times the other) are 0;
  //  - the gyroscopic terms are rate * Wr(u). At zero action the four W_i^2
  //    all equal U1 / (4 b_t) > 0, so Wr(0) = -W + W - W + W = 0 and
  //    d(rate Wr)/d(rate) = Wr(0) = 0. Their derivative in u is
  //    rate * dWr/du, which is 0 at rate = 0: dWr/du is finite at hover
  //    (dW_i/du = (dW_i^2/du) / (2 W_i), W_i > 0, far from the clip at 0),
  //    so it does not matter that it is non-zero.
  // What is left is the chain of integrators angle' = rate and the torques:
  //   A = [0 I; 0 0],  B = [0; diag(l/Ixx, l/Iyy, 1/Izz)].
  // Jr, mass, b_t and d_t do not appear; l enters through roll and pitch.
  Linearization lin;
  lin.A = Eigen::MatrixXd::Zero(6, 6);
  lin.A.topRightCorner(3, 3).setIdentity();
  lin.B = Eigen::MatrixXd::Zero(6, 3);
  lin.B(3, 0) = p.l / p.Ixx;
  lin.B(4, 1) = p.l / p.Iyy;
  lin.B(5, 2) = 1.0 / p.Izz;
  return lin;
}

}  // namespace tadell
