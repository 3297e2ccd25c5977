#include "furrow/experiments/plot.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "furrow/experiments/csv.h"
#include "furrow/planner/error.h"

namespace furrow::io {

void run_gnuplot(const std::string& script, const std::string& png) {
  const std::string tmp = png + ".tmp." + std::to_string(::getpid());
  const std::string script_path = tmp + ".gp";
  {
    std::ofstream file(script_path);
    file << "out = '" << tmp << "'\n" << script;
    file.close();
    if (!file) {
      std::remove(script_path.c_str());
      throw Error(png + ": cannot write the gnuplot script " + script_path + " (" + std::strerror(errno) + ")");
    }
  }
  const std::string cmd = "gnuplot " + script_path + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) throw Error(png + ": cannot start gnuplot");
  std::string output;
  char buf[512];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), pipe)) > 0) output.append(buf, n);
  const int status = ::pclose(pipe);
  std::remove(script_path.c_str());
  if (status != 0 || !std::filesystem::exists(tmp)) {
    std::remove(tmp.c_str());
    throw Error(png + ": gnuplot failed (is gnuplot installed? ./furrow installs gnuplot-nox): " + output);
  }
  // gnuplot exits 0 on a full disk with the PNG cut short: a whole PNG ends with its IEND chunk
  static const std::string kIend("IEND\xae\x42\x60\x82", 8);
  std::ifstream written(tmp, std::ios::binary | std::ios::ate);
  const std::streamoff size = written.tellg();
  std::string tail(8, '\0');
  if (size >= 8) {
    written.seekg(size - 8);
    written.read(tail.data(), 8);
  }
  if (size < 8 || tail != kIend) {
    std::remove(tmp.c_str());
    std::error_code ec;
    const auto space = std::filesystem::space(std::filesystem::path(png).parent_path(), ec);
    const bool full = !ec && space.available < (1u << 20);
    throw Error(png + ": gnuplot wrote an incomplete PNG (" + std::to_string(size) + " bytes" +
                (full ? std::string(": ") + std::strerror(ENOSPC) : std::string()) + ")");
  }
  std::filesystem::rename(tmp, png);
}

void plot_demos(const std::string& png, const sim::TaskSpec& task,
                const std::vector<sim::Demonstration>& demos) {
  // one data block per demo: x y z
  const std::string data = png + ".dat";
  {
    std::ofstream out(data);
    for (const sim::Demonstration& d : demos) {
      for (int k = 0; k < d.tool.n_samples(); ++k) {
        out << format_double(d.tool.values(k, 0)) << " " << format_double(d.tool.values(k, 1)) << " "
            << format_double(d.tool.values(k, 2)) << "\n";
      }
      out << "\n\n";
    }
    out << "\n\n";
    for (const sim::Demonstration& d : demos) {
      out << d.target.x() << " " << d.target.y() << " " << d.target.z() << "\n";
    }
  }
  const sim::Box& w = task.workspace;
  const int n = static_cast<int>(demos.size());
  std::string s;
  s += "set terminal pngcairo size 1400,640 font 'sans,11'\nset output out\n";
  s += "set multiplot layout 1,2 title '" + task.name + ": " + std::to_string(n) +
       " simulated demonstrations (tool frame, base\\_footprint)'\n";
  s += "set grid\nset size ratio -1\nunset key\nset cbrange [0:1]\nunset colorbox\n";
  const auto range = [](const char* axis, double lo, double hi) {
    return std::string("set ") + axis + "range [" + std::to_string(lo - 0.05) + ":" + std::to_string(hi + 0.05) + "]\n";
  };
  s += range("x", w.min.x(), w.max.x()) + range("y", w.min.y(), w.max.y());
  s += "set object 1 rect from " + std::to_string(w.min.x()) + "," + std::to_string(w.min.y()) + " to " +
       std::to_string(w.max.x()) + "," + std::to_string(w.max.y()) + " fs empty border lc rgb '#cc0000' dt 2\n";
  s += "set title 'top view (dashed: workspace box; colour: target id, dark 0 .. light " +
       std::to_string(n - 1) + "; dots: targets)'\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n";
  s += "plot for [i=0:" + std::to_string(n - 1) + "] '" + data +
       "' index i using 1:2 with lines lw 1 lc palette frac i/" + std::to_string(std::max(n - 1, 1)) +
       ".0, '" + data + "' index " + std::to_string(n) + " using 1:2 with points pt 7 ps 0.8 lc rgb 'black'\n";
  s += "unset object 1\nset object 2 rect from " + std::to_string(w.min.x()) + "," + std::to_string(w.min.z()) +
       " to " + std::to_string(w.max.x()) + "," + std::to_string(w.max.z()) +
       " fs empty border lc rgb '#cc0000' dt 2\n";
  s += "set title 'side view'\nset xlabel 'x [m]'\nset ylabel 'z [m]'\n" + range("y", w.min.z(), w.max.z());
  s += "plot for [i=0:" + std::to_string(n - 1) + "] '" + data +
       "' index i using 1:3 with lines lw 1 lc palette frac i/" + std::to_string(std::max(n - 1, 1)) +
       ".0, '" + data + "' index " + std::to_string(n) + " using 1:3 with points pt 7 ps 0.8 lc rgb 'black'\n";
  s += "unset multiplot\n";
  try {
    run_gnuplot(s, png);
  } catch (...) {
    std::remove(data.c_str());
    throw;
  }
  std::remove(data.c_str());
}

}  // namespace furrow::io
