/// \file run.cpp
#include "impact/plan/run.hpp"

#include "impact/h5/h5.hpp"
#include "impact/h5/run_file.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace impact::plan {

namespace fs = std::filesystem;

const char* to_string(Solver s) noexcept { return s == Solver::sph ? "sph" : "foam"; }

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw std::runtime_error(p.string() + ": cannot be read");
  std::ostringstream b;
  b << f.rdbuf();
  return b.str();
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

bool sph_complete(const fs::path& file) {
  if (!fs::exists(file)) return false;
  try {
    namespace a = h5::run_file::attr;
    const h5::File f = h5::File::open_read(file);
    return h5::has_attr(f.id(), a::complete) && h5::read_attr_int(f.id(), a::complete) == 1;
  } catch (const std::exception&) {
    return false;  // unreadable: not a complete run
  }
}

}  // namespace

std::string stamp(const RunSpec& r) {
  std::string key = std::string(to_string(r.solver)) + "\n" + read_text(r.scene);
  for (const auto& s : r.sets) key += "\n" + s;
  return fmt::format("{:016x}", fnv1a(key));
}

bool up_to_date(const RunSpec& r, const std::string& st) {
  std::ifstream f(r.dir / "stamp");
  std::string line;
  if (!std::getline(f, line) || line != st) return false;
  return r.solver == Solver::sph ? sph_complete(r.output) : fs::exists(r.output / "COMPLETE");
}

void write_stamp(const RunSpec& r, const std::string& st) {
  std::ofstream f(r.dir / "stamp");
  f << st << "\n";
  if (!f) throw std::runtime_error((r.dir / "stamp").string() + ": cannot be written");
}

void clear_stamp(const RunSpec& r) {
  std::error_code ec;
  fs::remove(r.dir / "stamp", ec);
}

Schedule schedule(double foam_cells, int np_asked, bool sph_only, int cores) {
  Schedule sc;
  cores = std::max(1, cores);
  sc.np = np_asked > 0 ? np_asked : foam_cells >= kCellsForEveryCore ? cores : 1;
  sc.side_by_side = !sph_only && sc.np < cores;
  if (sc.side_by_side) sc.sph_threads = cores - sc.np;
  return sc;
}

std::vector<std::string> command(const RunSpec& r, const Tools& t) {
  std::vector<std::string> argv;
  if (r.solver == Solver::sph) {
    argv = {t.sph.string(), "run", r.scene.string(), "--out", r.output.parent_path().string(), "--name",
            r.output.stem().string()};
    if (r.threads > 0) argv.insert(argv.end(), {"--threads", std::to_string(r.threads)});
  } else {
    argv = {t.foam_allrun.string(), r.scene.string(), "--out", r.output.string(), "--np", std::to_string(t.np)};
  }
  for (const auto& s : r.sets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  return argv;
}

Launcher resources(const RunSpec& r, const Tools& t, Launcher how) {
  if (r.solver == Solver::foam) {
    how.tasks = t.np;
    how.cpus_per_task = 1;
  } else {
    how.tasks = 1;
    how.cpus_per_task = r.threads > 0 ? r.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  return how;
}

}  // namespace impact::plan
