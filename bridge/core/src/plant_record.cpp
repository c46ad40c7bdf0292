#include "moto/bridge/plant_record.hpp"

#include <stdexcept>

namespace moto::bridge {

SensorSet merged_sensor_set(const SensorSet& a, const SensorSet& b) {
  SensorSet m = b;
  m.name = a.name + "+" + b.name;
  m.channels = a.channels;
  for (const ChannelSpec& c : b.channels) {
    for (const ChannelSpec& e : a.channels)
      if (e.channel == c.channel)
        throw std::invalid_argument(std::string("merged_sensor_set: channel ") + to_string(c.channel) +
                                    " is in both '" + a.name + "' and '" + b.name + "'");
    m.channels.push_back(c);
  }
  return m;
}

std::vector<Eigen::VectorXd> channel_slice(const std::vector<Eigen::VectorXd>& y, int offset, int count) {
  std::vector<Eigen::VectorXd> out;
  out.reserve(y.size());
  for (const auto& v : y) {
    if (offset < 0 || count < 0 || offset + count > v.size())
      throw std::invalid_argument("channel_slice: channels out of range of the measurement vector");
    out.push_back(v.segment(offset, count));
  }
  return out;
}

PlantRecord record_jourdain(const rider::Scenario& s, const SensorSet& sensors) {
  const ModelConfig cfg;  // corrected profile, exact contact, body speeds
  rider::JourdainRun run = rider::run_jourdain(s, cfg);
  PlantRecord r;
  r.plant = "jourdain";
  r.sensors = sensors;
  r.status = run.status;
  r.y.reserve(run.rows.size());
  for (const rider::TruthRow& row : run.rows) r.y.push_back(measure(s.vehicle, cfg, sensors, row.X, row.u));
  r.rows = std::move(run.rows);
  return r;
}

}  // namespace moto::bridge
