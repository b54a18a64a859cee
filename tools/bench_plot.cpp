#include "bench_plot.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fx9/atomic_file.h"

extern char** environ;

namespace fx9_tools {

namespace {

namespace fs = std::filesystem;

// Runs `gnuplot args...` with stdout and stderr into `log`; the exit status, or -1 when it could
// not be started.
int run_gnuplot(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  std::string program = "gnuplot";
  argv.push_back(program.data());
  std::vector<std::string> copies = args;
  for (std::string& a : copies) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A gnuplot string literal: double quotes, so that a newline in `s` breaks the line.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\n')
      out += "\\n";
    else if (c == '"' || c == '\\')
      out += std::string("\\") + c;
    else
      out += c;
  }
  return out + "\"";
}

}  // namespace

std::string gnuplot_missing() {
  std::error_code ec;
  fs::path log = fs::temp_directory_path(ec) / ("fx9-gnuplot-" + std::to_string(getpid()));
  int rc = run_gnuplot({"--version"}, log.string());
  fs::remove(log, ec);
  return rc == 0 ? "" : "--plot needs gnuplot (Debian: apt-get install gnuplot-nox)";
}

std::string plot_bench(const std::vector<PlotBar>& bars, const std::string& title,
                       const std::string& png) {
  if (bars.empty()) return "nothing to plot";
  std::error_code ec;
  std::string dir_template = (fs::temp_directory_path(ec) / "fx9-plot-XXXXXX").string();
  if (!mkdtemp(dir_template.data())) return "cannot create a temporary folder for the chart";
  fs::path dir = dir_template;
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  } cleanup{dir};

  // One row per bar: label, median, min, max, colour, row index (top to bottom).
  std::ostringstream data;
  double smallest = bars.front().min_ms, largest = bars.front().max_ms;
  for (size_t i = 0; i < bars.size(); ++i) {
    const PlotBar& b = bars[i];
    std::string label = b.label;
    std::replace(label.begin(), label.end(), '"', '\'');
    data << '"' << label << "\" " << b.median_ms << ' ' << b.min_ms << ' ' << b.max_ms << ' '
         << b.rgb << ' ' << i << '\n';
    smallest = std::min(smallest, std::max(b.min_ms, 1e-3));
    largest = std::max(largest, b.max_ms);
  }
  const double left = smallest / 3, right = largest * 12;  // room for the labels on the right
  std::ostringstream script;
  script << "set terminal pngcairo size 1100," << 120 + 34 * bars.size()
         << " font 'DejaVu Sans,10'\n"
         << "set output " << quoted((dir / "chart.png").string()) << "\n"
         << "set title " << quoted(title) << " noenhanced\n"
         << "set logscale x\nset xrange [" << left << ":" << right << "]\n"
         << "set yrange [" << bars.size() << "-0.4:-0.6]\n"
         << "set xlabel 'wall time per frame, ms (log scale; bar: median, line: min to max)'\n"
         << "set ytics noenhanced nomirror\nset grid xtics\nunset key\n"
         << "set style fill solid 0.85 noborder\n"
         << "plot " << quoted((dir / "bars.dat").string()) << " using (sqrt(" << left << "*$2)):6:("
         << left << "):2:($6-0.35):($6+0.35):5:ytic(1) with boxxyerror lc rgb variable, \\\n"
         << "  '' using 2:6:3:4 with xerrorbars lc rgb '#222222' pt -1, \\\n"
         << "  '' using 4:6:(sprintf('  %.3g ms  (%.1f fps)', $2, 1000/$2)) with labels left "
            "noenhanced\n";
  {
    std::ofstream(dir / "bars.dat") << data.str();
    std::ofstream(dir / "chart.gp") << script.str();
  }
  std::string log = (dir / "gnuplot.log").string();
  int rc = run_gnuplot({(dir / "chart.gp").string()}, log);
  std::ifstream log_in(log);
  std::string message((std::istreambuf_iterator<char>(log_in)), {});
  if (rc != 0) return rc < 0 ? gnuplot_missing() : "gnuplot failed: " + message.substr(0, 2000);
  std::ifstream in(dir / "chart.png", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  if (bytes.empty()) return "gnuplot wrote no chart: " + message.substr(0, 2000);
  if (!fx9::write_file_atomically(png, bytes)) return "cannot write " + png;
  return "";
}

}  // namespace fx9_tools
