#include "moto/suite/plants.hpp"

#include <memory>
#include <stdexcept>

#include "moto/suite/paper_suite.hpp"
#ifdef MOTO_HAVE_SIMBODY
#include "moto/engines/realistic_run.hpp"
#include "moto/engines/simbody_run.hpp"
#include "moto/reference_sim/realistic_truth_log.hpp"
#endif

namespace moto::suite {

std::vector<std::string> available_plants() {
#ifdef MOTO_HAVE_SIMBODY
  return {"jourdain", "matched", "realistic"};
#else
  return {"jourdain"};
#endif
}

std::vector<std::string> default_plants() {
#ifdef MOTO_HAVE_SIMBODY
  return {"matched", "realistic"};
#else
  return {"jourdain"};
#endif
}

namespace {
std::string allowed() {
  std::string s;
  for (const auto& p : available_plants()) s += (s.empty() ? "" : ", ") + p;
  return s;
}
}  // namespace

#ifdef MOTO_HAVE_SIMBODY
namespace {
/// The parts every Simbody run has in common (SimbodyRun, RealisticScenarioRun).
template <class Run>
bridge::PlantRecord record_of(const std::string& plant, const SensorSet& sensors, Run& run) {
  bridge::PlantRecord r;
  r.plant = plant;
  r.sensors = sensors;
  r.status = run.status;
  r.rows = std::move(run.rows);
  r.y = std::move(run.y);
  return r;
}
}  // namespace
#endif

bridge::PlantRecord run_plant(const std::string& plant, const rider::Scenario& s, const SensorSet& sensors) {
  if (plant == "jourdain") return bridge::record_jourdain(s, sensors);
#ifdef MOTO_HAVE_SIMBODY
  if (plant == "matched") {
    engines::SimbodyRunOptions o;
    o.sensors = &sensors;
    engines::SimbodyRun run = engines::run_simbody(s, o);
    return record_of(plant, sensors, run);
  }
  if (plant == "realistic") {
    engines::RealisticRunOptions o;
    o.sensors = &sensors;
    // The plant's own straight-running steady state (issue 5): 3 s of settling before t = 0,
    // ~15 time constants of the slowest settling mode (docs/paper_suite.md).
    o.settle_time = kRealisticSettleTime;
    engines::RealisticScenarioRun run = engines::run_realistic(s, o);
    bridge::PlantRecord r = record_of(plant, sensors, run);
    // The realistic log: the standard columns plus pitch, heave and suspension travel (issue 6).
    auto samples = std::make_shared<sim::RealisticRun>(std::move(run.run));
    r.write_truth = [samples](const std::string& path) { sim::write_realistic_run(path, *samples); };
    return r;
  }
#endif
  throw std::invalid_argument("plant '" + plant + "' is not available in this build; allowed: " + allowed());
}

}  // namespace moto::suite
