#include "moto/runs/jourdain_plant.hpp"

#include "moto/estimator/jourdain.hpp"
#include "moto/estimator/simulate.hpp"

namespace moto::runs {

Eigen::VectorXd jourdain_contacts(const VehicleParams& p, const ModelConfig& cfg, const FullState& Z, const Input& u) {
  const State X = Z.head<ix::n>();
  const Vec7<double> q = coordinates_of<double>(X, Z(ifull::x), Z(ifull::y));
  const ModelEval<double> e = evaluate_model<double>(p, cfg, q, X.segment<7>(ix::v0), X.segment<4>(ix::F_fx), u);
  Eigen::VectorXd c(icontact::n);
  for (int w = 0; w < 2; ++w) {  // front, rear
    c(icontact::F_fz + w) = e.tyre[w].Fz;
    c(icontact::kappa_f + w) = e.tyre[w].kappa;
    c(icontact::beta_f + w) = e.tyre[w].beta;
    c(icontact::gamma_f + w) = e.tyre[w].gamma;
  }
  return c;
}

SimOptions detail::jourdain_sim_options(const rider::Scenario& s, const RunOptions& opt) {
  SimOptions so = s.sim_options();
  so.integrator = opt.integrator;
  so.max_evaluations_per_second = opt.budgets.max_evaluations_per_second;
  so.max_evaluations = opt.budgets.max_evaluations;
  so.max_wall_seconds = opt.budgets.max_wall_seconds;
  return so;
}

RunRecord JourdainPlant::run(const rider::Scenario& s, const RunOptions& opt) const {
  const SimOptions so = detail::jourdain_sim_options(s, opt);
  const Trajectory tr = noise_.enabled() ? detail::simulate_with_process_noise(s, cfg_, noise_, so)
                                         : simulate(s.vehicle, cfg_, rider::initial_state(s, cfg_),
                                                    rider::make_policy(s, cfg_), so);
  RunRecord r;
  r.plant = PlantKind::jourdain;
  if (opt.sensors) r.sensors = *opt.sensors;
  r.extra_columns = contact_columns();
  r.samples.resize(tr.t.size());
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    Sample& smp = r.samples[k];
    smp.t = tr.t[k];
    smp.Z = tr.Z[k];
    smp.u = tr.u[k];  // moto::simulate: the input held over [t_k, t_k+1)
    smp.extras = jourdain_contacts(s.vehicle, cfg_, smp.Z, smp.u);
    if (opt.sensors) smp.y = measure(s.vehicle, cfg_, *opt.sensors, smp.X(), smp.u);
  }
  r.status.status = tr.status;
  r.status.message = tr.message;
  r.status.samples = r.samples.size();
  r.status.t_end = tr.t.empty() ? 0.0 : tr.t.back();
  r.status.engine = "jourdain";
  return r;
}

}  // namespace moto::runs
