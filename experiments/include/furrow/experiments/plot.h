#pragma once
/// \file plot.h
/// Plots drawn with gnuplot (pngcairo). Each PNG is written to a temporary name and renamed.

#include <string>
#include <vector>

#include "furrow/sim/demonstrator.h"

namespace furrow::io {

/// Top (x-y) and side (x-z) views of every demonstration's tool path, with the targets and the
/// workspace box. Throws furrow::Error when gnuplot fails.
void plot_demos(const std::string& png, const sim::TaskSpec& task,
                const std::vector<sim::Demonstration>& demos);

/// Runs gnuplot on `script` (which must write `png`'s temporary name, passed as the gnuplot
/// variable `out`), then renames it into place.
void run_gnuplot(const std::string& script, const std::string& png);

}  // namespace furrow::io
