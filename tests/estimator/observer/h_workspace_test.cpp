// Tests of h on an HWorkspace (dynamics/h_workspace.hpp) and of the sigma-point passes that use it
// (kalman_model.cpp, kalman_augmented_model.cpp): a workspace reused across points, steps,
// Models and models of different sizes gives bit for bit what a fresh evaluation gives, keeps the
// configuration stages exactly when the Model is the same and the coordinates are bitwise equal,
// and forgets them when an evaluation throws. Bitwise, not to a tolerance: the reuse must not move one byte of any output
// (docs/model.md sec. 15.5).
#define BOOST_TEST_MODULE h_workspace_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "kalman_fixtures.hpp"
#include "../model_samples.hpp"
#include "moto/estimator/dynamics/algorithms.hpp"
#include "moto/estimator/dynamics/h_workspace.hpp"
#include "moto/estimator/observer/kalman_augmented_model.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/weights_loader.hpp"

using namespace moto;

namespace {

template <class A, class B> bool same_bits(const A& a, const B& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

/// h at X on a fresh Data (the reference).
State fresh_h(const Model& m, const State& X, const Input& u) {
  Data<double> d;
  d.want_force_directions = false;
  return h<double>(m, d, X, u);
}

/// The danger filters' noise model and switches (data/danger/kalman.toml: load transfer, the
/// suspension pitch in the IMU model, round tyres): every branch the library's runs take.
obs::DesignWeights danger_weights() { return io::load_weights(test::source_path("data/danger/kalman.toml")); }
ModelConfig danger_config(const obs::DesignWeights& w) {
  ModelConfig cfg;
  cfg.load_transfer = w.load_transfer;
  cfg.pitch_compliance = w.pitch_compliance;
  return cfg;
}

/// Sigma points of (x, S) (n x (2 n + 1)) as ukf.cpp forms them, S a random lower factor with
/// positive diagonal of entries ~ scale.
Eigen::MatrixXd sigma_points(const Eigen::VectorXd& x, const Eigen::VectorXd& scale, double gamma, test::StateSampler& s) {
  const Eigen::Index n = x.size();
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j; i < n; ++i) S(i, j) = (i == j ? s.uniform(0.5, 1.0) : s.uniform(-0.3, 0.3)) * scale(i);
  Eigen::MatrixXd X(n, 2 * n + 1);
  X.col(0) = x;
  X.middleCols(1, n) = (gamma * S).colwise() + x;
  X.middleCols(n + 1, n) = (-gamma * S).colwise() + x;
  return X;
}

}  // namespace

BOOST_AUTO_TEST_CASE(reused_workspace_equals_fresh_h_bitwise_and_keeps_only_equal_coordinates) {
  // Per vehicle (thin discs, round tyres) x the 8 formulation/profile/contact configurations x load
  // transfer off/on: 30 random states, each followed by 3 states with its coordinates and new
  // speeds, forces and inputs (kept), then three states that each move one more coordinate by one
  // ulp from the state before them: phi alone, then psi alone, then delta alone (each redone:
  // bitwise, not approximately, equal coordinates), and the base state again (redone). A key that
  // ignores any one of psi, phi, delta keeps a stale configuration at that coordinate's step and
  // fails the bitwise comparison and the kept count.
  test::StateSampler s(20261217);
  long evaluations = 0, kept = 0;
  for (const VehicleParams* p : {&test::gsxr1000(), &test::gsxr1000_round()}) {
    for (ModelConfig cfg : test::all_configs()) {
      for (bool lt : {false, true}) {
        cfg.load_transfer = lt;
        const Model m(*p, cfg);
        HWorkspace w;
        w.d.want_force_directions = false;
        long expect_kept = 0;
        for (int k = 0; k < 30; ++k) {
          const State X0 = s.state();
          std::vector<State> seq{X0};
          for (int r = 0; r < 3; ++r) {
            State X = s.state();
            X.head<3>() = X0.head<3>();  // same (psi, phi, delta)
            seq.push_back(X);
          }
          State X1 = s.state();
          X1.head<3>() = X0.head<3>();
          X1(ix::phi) = std::nextafter(X0(ix::phi), 1.0);  // phi alone moved from X0's
          seq.push_back(X1);
          State X2 = X1;
          X2(ix::psi) = std::nextafter(X1(ix::psi), 4.0);  // psi alone moved from X1's (heading axes, poses)
          seq.push_back(X2);
          State X3 = X2;
          X3(ix::delta) = std::nextafter(X2(ix::delta), 1.0);  // delta alone moved from X2's (front poses)
          seq.push_back(X3);
          seq.push_back(X0);
          expect_kept += 3;
          for (const State& X : seq) {
            const Input u = s.input();
            const State ref = fresh_h(m, X, u);
            const State& got = h(m, w, X, u);
            ++evaluations;
            if (!same_bits(got, ref)) BOOST_ERROR("h on a reused workspace differs from h at state " << evaluations);
            BOOST_CHECK(same_bits(w.d.X_dot, ref));
          }
        }
        BOOST_CHECK_EQUAL(w.kept, expect_kept);
        kept += w.kept;
      }
    }
  }
  BOOST_TEST_MESSAGE(kept << " of " << evaluations << " evaluations kept the configuration stages");
  BOOST_CHECK_EQUAL(kept, 2L * 8 * 2 * 30 * 3);
}

BOOST_AUTO_TEST_CASE(speeds_stages_are_kept_only_for_equal_coordinates_speeds_and_input) {
  // The speeds stages (rates, Q_r, applied forces, contacts) are kept when q, v and u all equal the
  // last evaluation's bit for bit: a state with the same (psi, phi, delta) and speeds and new tyre
  // forces F (the UKF's points of columns 10..13) keeps them, and with load transfer on, F_fx and
  // F_rx move the loads, which the kept contacts must not freeze (the loads are recomputed from
  // them), nor the laws at the old loads (a law reused at a new load gives the old forces). A
  // state moving F_fy, F_ry alone keeps the loads: both laws reused. Then one ulp on each speed in
  // turn, on each input in turn and on phi, each alone from the base: each must recompute (the
  // result differs from the stale one's otherwise, and the counts say so). Both vehicles, every
  // configuration, load transfer off/on, force directions off/on.
  test::StateSampler s(20261219);
  long kept_rates = 0, evaluations = 0;
  for (const VehicleParams* p : {&test::gsxr1000(), &test::gsxr1000_round()}) {
    for (ModelConfig cfg : test::all_configs()) {
      for (bool lt : {false, true}) {
        cfg.load_transfer = lt;
        const Model m(*p, cfg);
        for (bool directions : {false, true}) {
          HWorkspace w;
          w.d.want_force_directions = directions;
          long expect_kept_rates = 0, expect_kept = 0, expect_laws = 0;
          for (int k = 0; k < 6; ++k) {
            const State X0 = s.state();
            const Input u0 = s.input();
            std::vector<std::pair<State, Input>> seq{{X0, u0}};
            State Xy = X0;  // new lateral forces only: kept, and the loads are X0's (the laws reused)
            Xy.segment<2>(ix::F_fy) = s.state().segment<2>(ix::F_fy);
            seq.emplace_back(Xy, u0);
            for (int r = 0; r < 2; ++r) {  // all four F new: kept; with load transfer new loads (laws redone)
              State X = X0;
              X.segment<4>(ix::F_fx) = s.state().segment<4>(ix::F_fx);
              seq.emplace_back(X, u0);
            }
            for (int j = ix::v0; j < ix::v0 + 7; ++j) {  // one speed moved: configuration kept, speeds redone
              State X = X0;
              X(j) = std::nextafter(X0(j), 1e3);
              seq.emplace_back(X, u0);
              seq.emplace_back(X0, u0);  // back to the base: redone (the last evaluation had the moved speed)
            }
            for (int j = 0; j < iu::n; ++j) {  // one input moved
              Input u = u0;
              u(j) = std::nextafter(u0(j), 1e4);
              seq.emplace_back(X0, u);
              seq.emplace_back(X0, u0);
            }
            State Xq = X0;  // phi moved: everything redone
            Xq(ix::phi) = std::nextafter(X0(ix::phi), 1.0);
            seq.emplace_back(Xq, u0);
            seq.emplace_back(X0, u0);
            expect_kept_rates += 3;
            expect_laws += lt ? 2 : 6;  // both tyres: after Xy; without load transfer also after the other two
            expect_kept += 3 + 2 * 7 + 2 * iu::n;  // the speed and input steps keep the configuration
            for (const auto& [X, u] : seq) {
              Data<double> fresh;
              fresh.want_force_directions = directions;
              const State ref = h<double>(m, fresh, X, u);
              const State& got = h(m, w, X, u);
              ++evaluations;
              if (!same_bits(got, ref)) BOOST_ERROR("h with kept speeds stages differs from h at evaluation " << evaluations);
              BOOST_CHECK(same_bits(w.d.Q_a, fresh.Q_a));  // the tyres' forces added once, to the kept Q_a
              for (int t = 0; t < 2; ++t) {
                BOOST_CHECK_EQUAL(w.d.tyre[t].Fz, fresh.tyre[t].Fz);
                BOOST_CHECK_EQUAL(w.d.tyre[t].M_roll, fresh.tyre[t].M_roll);
                BOOST_CHECK_EQUAL(w.d.tyre[t].Fx_ss, fresh.tyre[t].Fx_ss);
                BOOST_CHECK_EQUAL(w.d.tyre[t].Fy_ss, fresh.tyre[t].Fy_ss);
              }
              if (directions) {
                BOOST_CHECK(same_bits(w.d.G_F, fresh.G_F));
                BOOST_CHECK(same_bits(w.d.G_u, fresh.G_u));
              }
            }
          }
          BOOST_CHECK_EQUAL(w.kept_rates, expect_kept_rates);
          BOOST_CHECK_EQUAL(w.kept, expect_kept);
          BOOST_CHECK_EQUAL(w.law.reused, expect_laws);
          kept_rates += w.kept_rates;
        }
      }
    }
  }
  BOOST_TEST_MESSAGE(kept_rates << " of " << evaluations << " evaluations kept the speeds stages");
  BOOST_CHECK_EQUAL(kept_rates, 2L * 8 * 2 * 2 * 6 * 3);
}

BOOST_AUTO_TEST_CASE(signed_zero_coordinates_are_not_equal_and_a_throw_forgets_the_configuration) {
  // +0 and -0 compare equal as numbers but are different inputs (sin(-0) = -0): the workspace keeps
  // the configuration only for equal bits. A throw (a non-finite mass matrix) clears `configured`,
  // so the stale factor of the failed evaluation is never reused.
  const Model m(test::gsxr1000_round(), ModelConfig{});
  test::StateSampler s(7);
  HWorkspace w;
  State X = s.state();
  const Input u = s.input();
  X(ix::psi) = 0.0;
  h(m, w, X, u);
  State Xm = X;
  Xm(ix::psi) = -0.0;
  BOOST_CHECK(same_bits(h(m, w, Xm, u), fresh_h(m, Xm, u)));
  BOOST_CHECK_EQUAL(w.kept, 0);
  State Xn = X;
  Xn(ix::phi) = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_THROW(h(m, w, Xn, u), std::domain_error);
  BOOST_CHECK(!w.configured);
  BOOST_CHECK(same_bits(h(m, w, X, u), fresh_h(m, X, u)));
  BOOST_CHECK_EQUAL(w.kept, 0);
  BOOST_CHECK(same_bits(h(m, w, X, u), fresh_h(m, X, u)));
  BOOST_CHECK_EQUAL(w.kept, 1);
}

BOOST_AUTO_TEST_CASE(a_second_model_on_the_same_coordinates_recomputes_the_configuration) {
  // The key covers the Model: one workspace, the same X, alternately the thin-disc and the round-tyre
  // vehicle (their poses, M and L differ at equal coordinates: the round tyres' crown radii move the
  // contact geometry). Each evaluation must equal its own model's fresh h bitwise, so none may keep
  // the other model's stages (kept stays 0); the same model twice in a row keeps them (kept 1).
  const Model thin(test::gsxr1000(), ModelConfig{});
  const Model round(test::gsxr1000_round(), ModelConfig{});
  test::StateSampler s(20261218);
  HWorkspace w;
  w.d.want_force_directions = false;
  const State X = s.state();
  const Input u = s.input();
  const State ref_thin = fresh_h(thin, X, u), ref_round = fresh_h(round, X, u);
  BOOST_REQUIRE(!same_bits(ref_thin, ref_round));  // the case means something only if they differ
  for (int k = 0; k < 2; ++k) {
    BOOST_CHECK(same_bits(h(thin, w, X, u), ref_thin));
    BOOST_CHECK(w.model == &thin);
    BOOST_CHECK(same_bits(h(round, w, X, u), ref_round));
    BOOST_CHECK(w.model == &round);
  }
  BOOST_CHECK_EQUAL(w.kept, 0);
  BOOST_CHECK(same_bits(h(round, w, X, u), ref_round));
  BOOST_CHECK_EQUAL(w.kept, 1);
}

BOOST_AUTO_TEST_CASE(sigma_point_passes_equal_one_point_at_a_time_for_14_and_17_states) {
  // propagate_points / measure_points over all 2 n + 1 points share one workspace; the same pass
  // on each point alone (a one-column X: a fresh workspace) is the reference, bitwise. The
  // 14-state danger model and its 17-state augmentation with the IMU biases (data/augmentation/
  // kalman_imu_bias.toml), alternated on 5 random means each, so no state carries over between
  // calls or sizes. gamma = sqrt(14), the UKF's default (ukf.hpp).
  const obs::DesignWeights wts = danger_weights();
  const ModelConfig cfg = danger_config(wts);
  const auto base = std::make_shared<const obs::JourdainKalmanModel>(test::gsxr1000(), cfg, test::imu_set(), wts);
  const obs::Augmentation aug = io::load_augmentation(test::source_path("data/augmentation/kalman_imu_bias.toml"));
  const auto augd = std::make_shared<const obs::AugmentedJourdainKalmanModel>(test::gsxr1000(), cfg, test::imu_set(), wts, aug);
  test::StateSampler s(17);
  for (int k = 0; k < 5; ++k) {
    for (const obs::KalmanModel* model : {static_cast<const obs::KalmanModel*>(base.get()),
                                          static_cast<const obs::KalmanModel*>(augd.get())}) {
      const int n = model->states();
      Eigen::VectorXd x = Eigen::VectorXd::Zero(n), scale = Eigen::VectorXd::Constant(n, 1e-3);
      x.head<ix::n>() = s.state();
      scale.head<ix::n>() = 0.01 * obs::nominal_state_scale(test::gsxr1000());
      const Eigen::VectorXd u = s.input();
      const Eigen::MatrixXd X = sigma_points(x, scale, std::sqrt(14.0), s);
      Eigen::MatrixXd Y, Qd, Z, Y1, Qd1, Z1;
      model->propagate_points(X, x, u, Y, Qd);
      model->measure_points(X, u, Z);
      for (Eigen::Index i = 0; i < X.cols(); ++i) {
        model->propagate_points(X.col(i), x, u, Y1, Qd1);
        model->measure_points(X.col(i), u, Z1);
        if (!same_bits(Eigen::VectorXd(Y.col(i)), Y1)) BOOST_ERROR("propagate_points, n = " << n << ", point " << i);
        if (!same_bits(Eigen::VectorXd(Z.col(i)), Z1)) BOOST_ERROR("measure_points, n = " << n << ", point " << i);
        BOOST_CHECK(same_bits(Qd, Qd1));
      }
    }
  }
}
