#include "moto/bridge/gnuplot.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <unistd.h>
#include <utility>
#include <vector>

#include "moto/io/atomic_file.hpp"

namespace moto::bridge {

namespace fs = std::filesystem;

std::string gnuplot_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string svg_path(const std::string& png) { return fs::path(png).replace_extension(".svg").string(); }

namespace {

/// One output of a script: gnuplot writes `tmp`, which becomes `target`.
struct Output {
  std::string tmp, target;
};

/// Runs gnuplot on `script` (written next to `first`, the figure named in messages); then moves
/// every output's temporary to its target through the atomic writer. Temporaries are removed on
/// every path.
void run_gnuplot(const std::string& first, const std::string& script_text, const std::vector<Output>& outputs) {
  const std::string script = first + ".tmp." + std::to_string(::getpid()) + ".gp";
  std::error_code ec;
  auto remove_tmps = [&] {
    for (const Output& o : outputs) fs::remove(o.tmp, ec);
  };
  {
    std::ofstream gp(script);
    if (!gp) throw std::runtime_error("cannot write the gnuplot script " + script);
    gp << script_text;
    if (!gp) throw std::runtime_error("cannot write the gnuplot script " + script);
  }
  const std::string cmd = "gnuplot " + gnuplot_quote(script) + " 2>&1";
  std::string out;
  int status = -1;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    status = ::pclose(p);
  }
  fs::remove(script, ec);
  bool all = true;
  for (const Output& o : outputs) all = all && fs::exists(o.tmp);
  if (status != 0 || !all) {
    remove_tmps();
    throw std::runtime_error("gnuplot failed (status " + std::to_string(status) + ") drawing " + first +
                             (out.empty() ? std::string() : ": " + out) +
                             "; install gnuplot (Debian package gnuplot-nox; scripts/setup.sh does)");
  }
  // gnuplot's own outputs are the temporaries; the figures reach their targets through the one atomic writer.
  for (const Output& o : outputs) {
    std::string bytes;
    {
      std::ifstream in(o.tmp, std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    io::write_file_atomic(o.target, [&bytes](std::ostream& os) { os.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
  }
  remove_tmps();
}

std::string tmp_name(const std::string& target, const char* ext) {
  return target + ".tmp." + std::to_string(::getpid()) + ext;
}

}  // namespace

void draw_png(const std::string& png, const std::string& setup, const std::string& body) {
  const Output o{tmp_name(png, ".png"), png};
  run_gnuplot(png, setup + "set output " + gnuplot_quote(o.tmp) + "\n" + body + "set output\n", {o});
}

void draw_png_and_svg(const std::string& png, const FigureCanvas& c, const std::string& data, const std::string& body) {
  const Output p{tmp_name(png, ".png"), png}, s{tmp_name(png, ".svg"), svg_path(png)};
  const std::string size = " size " + std::to_string(c.width) + "," + std::to_string(c.height);
  std::ostringstream gp;
  gp << data << "set terminal pngcairo" << size << " font 'sans," << c.font_pt << "'\n"
     << "set output " << gnuplot_quote(p.tmp) << "\n" << body << "set output\n"
     // The svg terminal: fixed size (the PNG's), the same font; `body` is drawn again from the parsed data.
     << "set terminal svg" << size << " fixed font 'sans," << c.font_pt << "'\n"
     << "set output " << gnuplot_quote(s.tmp) << "\n" << body << "set output\n";
  run_gnuplot(png, gp.str(), {p, s});
}

}  // namespace moto::bridge
