// Exact held-input step of a continuous linear observer (held_zoh_step.hpp).
#include "moto/estimator/observer/held_zoh_step.hpp"

#include "moto/estimator/linear/discretize.hpp"

namespace moto::obs {

HeldZohStep::HeldZohStep(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                         const Eigen::MatrixXd& D, const Eigen::MatrixXd& G)
    : F_(A - G * C) {  // eq. (50a): A - G C
  Bw_.resize(A.rows(), B.cols() + G.cols());
  Bw_ << B - G * D, G;  // eq. (50a): [B - G D, G]
  w_.resize(Bw_.cols());
  next_.resize(A.rows());
}

void HeldZohStep::advance(Eigen::Ref<Eigen::VectorXd> x, const Eigen::Ref<const Eigen::VectorXd>& du,
                          const Eigen::Ref<const Eigen::VectorXd>& dy, double dt) {
  if (dt != dt_cached_) {
    const linear::ZohResult z = linear::zoh(F_, Bw_, dt);  // exact for u, y held over the interval
    Phi_ = z.Ad;
    Gamma_ = z.Bd;
    dt_cached_ = dt;
  }
  w_.head(du.size()) = du;
  w_.tail(dy.size()) = dy;
  next_.noalias() = Phi_ * x;
  next_.noalias() += Gamma_ * w_;
  x = next_;
}

}  // namespace moto::obs
