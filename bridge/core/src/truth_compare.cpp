// Estimate versus truth (truth_compare.hpp).
#include "moto/bridge/truth_compare.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "moto/bridge/display_units.hpp"
#include "moto/bridge/gnuplot.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/log_csv.hpp"
#include "moto/io/number_format.hpp"

namespace moto::bridge {

TruthSeries read_truth_csv(const std::string& path) {
  std::vector<io::ColumnSpec> cols;
  for (int i = 0; i < ix::n; ++i) cols.push_back({kStateNames[static_cast<std::size_t>(i)], kStateUnits[static_cast<std::size_t>(i)]});
  io::LogReadOptions ro;
  ro.require_uniform = false;  // interpolated onto the estimate's times anyway
  const io::LogTable tab = io::read_log_csv(path, cols, ro);
  TruthSeries t;
  t.t = tab.time;
  t.X.assign(tab.time.size(), State::Zero());
  for (std::size_t k = 0; k < tab.time.size(); ++k)
    for (int i = 0; i < ix::n; ++i) t.X[k](i) = tab.columns[static_cast<std::size_t>(i)][k];
  return t;
}

TruthComparison compare_with_truth(const std::string& truth_path, const TruthSeries& truth, const EstimateSeries& s,
                                   double final_window, const State& scales) {
  const double tol = 1e-9 * (truth.t.back() - truth.t.front()) / static_cast<double>(truth.t.size() - 1);
  TruthComparison c;
  c.t = s.t;
  c.final_window = std::min(final_window, s.t.back() - s.t.front());
  std::vector<State> X(s.t.size());
  std::size_t j = 0;  // truth interval [t_j, t_j+1] holding t_k
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    const double t = s.t[k];
    if (t < truth.t.front() - tol || t > truth.t.back() + tol) {
      std::ostringstream os;
      os.precision(10);
      os << "covers " << truth.t.front() << " .. " << truth.t.back() << " s, but the estimate has t = " << t
         << " s; allowed: a truth covering the whole log";
      throw InputError(truth_path, "column 'time'", os.str());
    }
    while (j + 2 < truth.t.size() && truth.t[j + 1] <= t) ++j;
    const double w = std::clamp((t - truth.t[j]) / (truth.t[j + 1] - truth.t[j]), 0.0, 1.0);
    X[k] = w == 0.0 ? truth.X[j] : w == 1.0 ? truth.X[j + 1] : State(truth.X[j] + w * (truth.X[j + 1] - truth.X[j]));
    c.error.push_back(s.X_hat[k] - X[k]);
  }
  std::vector<double> tr(s.t.size()), est(s.t.size());
  for (int i = 0; i < ix::n; ++i) {
    for (std::size_t k = 0; k < s.t.size(); ++k) {
      tr[k] = X[k](i);
      est[k] = s.X_hat[k](i);
    }
    c.metrics[static_cast<std::size_t>(i)] = error_metrics(s.t, tr, est, c.final_window, scales(i));
  }
  return c;
}

std::string truth_metrics_json(const TruthComparison& c, const std::string& estimate_file, const std::string& truth_file) {
  nlohmann::json j;
  j["format"] = "moto.estimate_metrics";
  j["version"] = 1;
  j["estimate"] = estimate_file;
  j["truth"] = truth_file;
  j["samples"] = c.t.size();
  j["final_window_s"] = c.final_window;
  nlohmann::json st = nlohmann::json::object();
  for (int i = 0; i < ix::n; ++i) {
    const ErrorMetrics& m = c.metrics[static_cast<std::size_t>(i)];
    const DisplayValue f = display_scale(i);
    st[kStateNames[static_cast<std::size_t>(i)]] = {
        {"unit", f.unit},
        {"static_error", f.value * m.static_error},
        {"rmse", f.value * m.rmse},
        {"peak_error", f.value * m.peak_error},
        {"si_unit", kStateUnits[static_cast<std::size_t>(i)]},
        {"static_error_si", m.static_error},
        {"rmse_si", m.rmse},
        {"peak_error_si", m.peak_error},
        {"scale_si", m.scale},
        {"static_error_rel", m.static_error_rel},
        {"rmse_rel", m.rmse_rel},
        {"peak_error_rel", m.peak_error_rel}};
  }
  j["states"] = st;
  return j.dump(2) + "\n";
}

void draw_error_figure(const std::string& png, const TruthComparison& c, const std::string& title) {
  // One panel per quantity; its axis unit is the display unit of its states (display_units.hpp),
  // which every state of a panel shares (v_x in km/h and v_y in m/s get a panel each).
  struct Panel {
    const char* quantity;
    std::vector<int> states;
  };
  const Panel panels[] = {{"angle error", {ix::phi, ix::delta}},
                          {"forward speed error", {ix::v_x}},
                          {"lateral speed error", {ix::v_y}},
                          {"rate error", {ix::psi_dot, ix::phi_dot, ix::delta_dot}},
                          {"tyre force error", {ix::F_fx, ix::F_rx, ix::F_fy, ix::F_ry}}};
  std::ostringstream setup, body;
  setup << "$e << EOD\n";  // columns: t, then the 14 errors in display units
  for (std::size_t k = 0; k < c.t.size(); ++k) {
    setup << io::format_number(c.t[k]);
    for (int i = 0; i < ix::n; ++i) setup << " " << io::format_number(to_display(i, c.error[k](i)).value);
    setup << "\n";
  }
  setup << "EOD\nset terminal pngcairo size 1200,1200 font ',9'\n";
  body << "set grid\nset key top right noenhanced\nset xlabel 'time [s]'\n"
       << "set multiplot layout 3,2 title " << gnuplot_quote(title + ": estimate - truth") << " noenhanced\n";
  for (const Panel& p : panels) {
    const char* unit = display_unit(p.states.front()).unit;
    for (int i : p.states)
      if (std::string(display_unit(i).unit) != unit) throw std::logic_error("draw_error_figure: mixed units in a panel");
    body << "set ylabel " << gnuplot_quote(std::string(p.quantity) + " [" + unit + "]") << "\nplot ";
    for (std::size_t s = 0; s < p.states.size(); ++s)
      body << (s ? ", " : "") << "$e using 1:" << (p.states[s] + 2) << " with lines lw 1.5 title "
           << gnuplot_quote(kStateNames[static_cast<std::size_t>(p.states[s])]);
    body << "\n";
  }
  body << "unset multiplot\n";
  draw_png(png, setup.str(), body.str());
}

}  // namespace moto::bridge
