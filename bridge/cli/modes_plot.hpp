// `moto modes --plot FILE.png`: the lateral modes of one or more vehicles against speed and as a
// root locus, PNG and SVG (docs/modes.md, "--plot"), drawn by the gnuplot driver
// (moto/bridge/gnuplot.hpp, moto/bridge/figure_layout.hpp).
#pragma once

#include <string>
#include <vector>

#include "moto/estimator/modes.hpp"

namespace moto::cli {

/// One vehicle's analysis for the plot.
struct ModesPlotRun {
  std::string vehicle;  ///< the vehicle's name (its file's [vehicle] name)
  ModalAnalysis analysis;
};

/// Writes `png` and its SVG: Re(lambda) and frequency against speed [km/h] and the root locus
/// Im against Re (speed as the parameter, labelled in km/h), lateral modes without heading; one
/// colour per mode name (the same in every vehicle), one dash pattern per vehicle; Re = 0 marked,
/// the unstable side shaded. `config` goes into the title. Throws std::runtime_error ("--plot: ...")
/// when there is no lateral mode or gnuplot fails.
void write_modes_plot(const std::string& png, const std::vector<ModesPlotRun>& runs, const std::string& config);

}  // namespace moto::cli
