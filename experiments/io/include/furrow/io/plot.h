#pragma once
/// \file plot.h
/// Plots drawn with gnuplot (pngcairo). gnuplot is started without a shell, reads its script from
/// a pipe and writes the PNG to another: it opens no file of furrow's. Each PNG is then written
/// to a temporary name and renamed. Every string placed in a script goes through gnuplot_quote.

#include <string>
#include <vector>

#include "furrow/sim/demonstrator.h"

namespace furrow::io {

/// Top (x-y) and side (x-z) views of every demonstration's tool path, with the targets and the
/// workspace box. Throws furrow::Error when gnuplot fails.
void plot_demos(const std::string& png, const sim::TaskSpec& task,
                const std::vector<sim::Demonstration>& demos);

/// Runs gnuplot on `script` (whose `set output out` is its stdout) and writes the PNG it draws to
/// `png`. \throws furrow::Error naming `png` when gnuplot fails or draws no whole PNG.
void run_gnuplot(const std::string& script, const std::string& png);

/// `text` as a single-quoted gnuplot string ('' for a quote, "\\_" so that an underscore shows
/// as one in enhanced text). \throws furrow::Error for a control character (a newline would end
/// the string's command and start another).
std::string gnuplot_quote(const std::string& text);

}  // namespace furrow::io
