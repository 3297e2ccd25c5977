#include "furrow/io/plot.h"

#include <algorithm>
#include <sstream>

#include "furrow/io/csv.h"
#include "furrow/io/files.h"
#include "furrow/io/process.h"
#include "furrow/planner/error.h"

namespace furrow::io {

std::string gnuplot_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      throw Error("refused a control character in a plot's text '" + printable(text) + "'");
    }
    if (c == '\'') out += "''";
    else if (c == '_') out += "\\_";
    else out += c;
  }
  return out + "'";
}

void run_gnuplot(const std::string& script, const std::string& png) {
  const ProcessResult r = run_process({"gnuplot"}, "out = '/dev/stdout'\n" + script);
  if (!r.started || r.exit_code != 0) {
    std::string why = r.err.substr(0, 400);
    std::replace(why.begin(), why.end(), '\n', ' ');
    throw Error(png + ": gnuplot failed (is gnuplot installed? ./furrow installs gnuplot-nox)" +
                (why.empty() ? std::string() : ": " + why));
  }
  // a whole PNG ends with its IEND chunk
  static const std::string kIend("IEND\xae\x42\x60\x82", 8);
  if (r.out.size() < 8 || r.out.compare(r.out.size() - 8, 8, kIend) != 0) {
    throw Error(png + ": gnuplot drew no whole PNG (" + std::to_string(r.out.size()) + " bytes)");
  }
  write_file_atomically(png, r.out);
}

void plot_demos(const std::string& png, const sim::TaskSpec& task,
                const std::vector<sim::Demonstration>& demos) {
  // one data block per demo (x y z), then the targets: inline, so that gnuplot opens no file
  std::ostringstream data;
  data << "$d << EOD\n";
  for (const sim::Demonstration& d : demos) {
    for (int k = 0; k < d.tool.n_samples(); ++k) {
      data << format_double(d.tool.values(k, 0)) << " " << format_double(d.tool.values(k, 1)) << " "
           << format_double(d.tool.values(k, 2)) << "\n";
    }
    data << "\n\n";
  }
  for (const sim::Demonstration& d : demos) {
    data << d.target.x() << " " << d.target.y() << " " << d.target.z() << "\n";
  }
  data << "EOD\n";
  const sim::Box& w = task.workspace;
  const int n = static_cast<int>(demos.size());
  std::string s = data.str();
  s += "set terminal pngcairo size 1400,640 font 'sans,11'\nset output out\n";
  s += "set multiplot layout 1,2 title " +
       gnuplot_quote(task.name + ": " + std::to_string(n) + " simulated demonstrations (tool frame, base_footprint)") +
       "\n";
  s += "set grid\nset size ratio -1\nunset key\nset cbrange [0:1]\nunset colorbox\n";
  const auto range = [](const char* axis, double lo, double hi) {
    return std::string("set ") + axis + "range [" + std::to_string(lo - 0.05) + ":" + std::to_string(hi + 0.05) + "]\n";
  };
  s += range("x", w.min.x(), w.max.x()) + range("y", w.min.y(), w.max.y());
  s += "set object 1 rect from " + std::to_string(w.min.x()) + "," + std::to_string(w.min.y()) + " to " +
       std::to_string(w.max.x()) + "," + std::to_string(w.max.y()) + " fs empty border lc rgb '#cc0000' dt 2\n";
  s += "set title 'top view (dashed: workspace box; colour: target id, dark 0 .. light " +
       std::to_string(n - 1) + "; dots: targets)'\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n";
  s += "plot for [i=0:" + std::to_string(n - 1) +
       "] $d index i using 1:2 with lines lw 1 lc palette frac i/" + std::to_string(std::max(n - 1, 1)) +
       ".0, $d index " + std::to_string(n) + " using 1:2 with points pt 7 ps 0.8 lc rgb 'black'\n";
  s += "unset object 1\nset object 2 rect from " + std::to_string(w.min.x()) + "," + std::to_string(w.min.z()) +
       " to " + std::to_string(w.max.x()) + "," + std::to_string(w.max.z()) +
       " fs empty border lc rgb '#cc0000' dt 2\n";
  s += "set title 'side view'\nset xlabel 'x [m]'\nset ylabel 'z [m]'\n" + range("y", w.min.z(), w.max.z());
  s += "plot for [i=0:" + std::to_string(n - 1) +
       "] $d index i using 1:3 with lines lw 1 lc palette frac i/" + std::to_string(std::max(n - 1, 1)) +
       ".0, $d index " + std::to_string(n) + " using 1:3 with points pt 7 ps 0.8 lc rgb 'black'\n";
  s += "unset multiplot\n";
  run_gnuplot(s, png);
}

}  // namespace furrow::io
