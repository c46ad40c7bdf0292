// Campaign figures through the project's one gnuplot driver (moto/bridge/gnuplot.hpp):
// CDF (and, histogram.cpp, histogram) of the key states' RMSE per setting, and their Spearman
// sensitivities as bar charts.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "moto/bridge/gnuplot.hpp"
#include "moto/campaign/statistics.hpp"
#include "report_data.hpp"

namespace moto::campaign::detail {

namespace fs = std::filesystem;
using bridge::gnuplot_quote;

namespace {

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.7g", x);  // 7 significant digits are below a pixel
  return b;
}

/// The series of one (scenario, plant), in setting order.
std::vector<const Series*> of_pair(const Table& t, const std::string& sc, const std::string& pl) {
  std::vector<const Series*> v;
  for (const Series& s : t.series)
    if (s.scenario == sc && s.plant == pl) v.push_back(&s);
  return v;
}

/// Datablocks $c<k>_<i>: sorted RMSE of key state i with the empirical CDF k/n.
void cdf(const std::string& png, const std::string& name, const std::vector<const Series*>& ss) {
  std::ostringstream setup, body;
  for (std::size_t k = 0; k < ss.size(); ++k)
    for (std::size_t i = 0; i < kKeyStates.size(); ++i) {
      std::vector<double> v = ss[k]->rmse[kKeyStates[i]];
      std::sort(v.begin(), v.end());
      setup << "$c" << k << "_" << i << " << EOD\n";
      for (std::size_t j = 0; j < v.size(); ++j) setup << num(v[j]) << " " << num((j + 1.0) / v.size()) << "\n";
      setup << "EOD\n";
    }
  setup << "set terminal pngcairo size 1200,900 font ',9'\n";
  body << "set grid\nset key bottom right noenhanced\nset ylabel 'fraction of draws'\nset yrange [0:1]\n"
       << "set multiplot layout 2,2 title " << gnuplot_quote(name + ": CDF of the RMSE") << " noenhanced\n";
  for (std::size_t i = 0; i < kKeyStates.size(); ++i) {
    body << "set xlabel " << gnuplot_quote(std::string("RMSE of ") + kStateNames[kKeyStates[i]] + " [" + kStateUnits[kKeyStates[i]] + "]")
         << " noenhanced\nplot ";
    for (std::size_t k = 0; k < ss.size(); ++k)
      body << (k ? ", " : "") << "$c" << k << "_" << i << " using 1:2 with steps lw 2 title " << gnuplot_quote(ss[k]->setting);
    body << "\n";
  }
  body << "unset multiplot\n";
  bridge::draw_png(png, setup.str(), body.str());
}

/// Datablocks $s<i>: one row per parameter, one column of Spearman's rho per setting.
void bars(const std::string& png, const std::string& name, const Table& t, const std::vector<const Series*>& ss) {
  std::ostringstream setup, body;
  for (std::size_t i = 0; i < kKeyStates.size(); ++i) {
    setup << "$s" << i << " << EOD\n";
    for (std::size_t p = 0; p < t.parameters.size(); ++p) {
      setup << t.parameters[p];  // catalogue names: no blanks, one gnuplot column
      for (const Series* s : ss)
        setup << " " << num(s->row.size() >= 2 ? spearman(column(t, *s, p), s->rmse[kKeyStates[i]]) : 0.0);
      setup << "\n";
    }
    setup << "EOD\n";
  }
  setup << "set terminal pngcairo size 1400,1000 font ',9'\n";
  body << "set grid ytics\nset style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.8\n"
       << "set yrange [-1:1]\nset ylabel 'Spearman rho'\nset xtics rotate by -45 noenhanced\nset key noenhanced\n"
       << "set multiplot layout 2,2 title " << gnuplot_quote(name + ": sensitivity of the RMSE") << " noenhanced\n";
  for (std::size_t i = 0; i < kKeyStates.size(); ++i) {
    body << "set title " << gnuplot_quote(std::string("RMSE of ") + kStateNames[kKeyStates[i]]) << " noenhanced\nplot ";
    for (std::size_t k = 0; k < ss.size(); ++k)
      body << (k ? ", " : "") << "$s" << i << " using " << (k + 2) << (k ? "" : ":xtic(1)") << " title "
           << gnuplot_quote(ss[k]->setting);
    body << "\n";
  }
  body << "unset multiplot\n";
  bridge::draw_png(png, setup.str(), body.str());
}

}  // namespace

std::vector<std::string> draw_figures(const Table& t, const std::string& out_dir) {
  std::vector<std::string> files;
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const Series& s : t.series)
    if (std::find(pairs.begin(), pairs.end(), std::make_pair(s.scenario, s.plant)) == pairs.end())
      pairs.emplace_back(s.scenario, s.plant);
  for (const auto& [sc, pl] : pairs) {
    const std::vector<const Series*> ss = of_pair(t, sc, pl);
    const std::string name = sc + " on " + pl, stem = sc + "_" + pl + ".png";
    cdf((fs::path(out_dir) / ("cdf_" + stem)).string(), name, ss);
    files.push_back("cdf_" + stem);
    histogram((fs::path(out_dir) / ("hist_" + stem)).string(), name, ss);
    files.push_back("hist_" + stem);
    if (!t.parameters.empty()) {
      bars((fs::path(out_dir) / ("sensitivity_" + stem)).string(), name, t, ss);
      files.push_back("sensitivity_" + stem);
    }
  }
  return files;
}

}  // namespace moto::campaign::detail
