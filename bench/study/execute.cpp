/// \file execute.cpp
/// \brief Making a run with the solver's own command, and what became of it.
#include "study.hpp"

namespace impact::study {

// ------------------------------------------------------------------ runs

/// The first line of a file holding `needle`, else its last non-empty line.
std::string find_line(const fs::path& file, const std::string& needle) {
  std::ifstream f(file);
  std::string line, last;
  while (std::getline(f, line)) {
    if (!needle.empty() && line.find(needle) != std::string::npos) return line;
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  }
  return last;
}

Outcome read_outcome(const Run& r) {
  Outcome o;
  if (read_text(r.dir / "stamp") != r.stamp + "\n") return o;
  std::ifstream f(r.dir / "outcome.txt");
  std::string state;
  if (!std::getline(f, state) || state.empty()) return o;
  double ct = 0.;
  std::string detail;
  f >> ct;
  f.ignore(1);
  std::getline(f, detail);
  o.state = state;
  o.ct_s = ct;
  o.detail = detail;
  return o;
}

Outcome execute(const Run& r, const Tools& tools, const impact::plan::Launcher& how, int threads) {
  fs::remove_all(r.dir);
  fs::create_directories(r.dir);
  const std::vector<std::string> argv = impact::plan::command(spec(r, threads), tools);
  {
    std::ofstream cmd(r.dir / "command.txt");
    for (const auto& a : argv) cmd << a << " ";
    cmd << "\n";
  }
  // Hung: no progress written for kStall, or (a backstop) far past the estimate.
  constexpr double kStall = 300.;
  const double limit = 20. * r.est_s + 600.;
  impact::plan::Exit x;
  try {
    x = impact::plan::run({argv, r.dir / "stdout.txt", r.dir / "stderr.txt", false, limit, kStall},
                          impact::plan::resources(spec(r, threads), tools, how));
  } catch (const std::runtime_error& e) {  // the launcher refused the job: the run did not start
    Outcome o;
    o.state = "failed";
    o.detail = e.what();
    return o;
  }
  const int rc = x.code;
  Outcome o;
  o.ct_s = x.wall_s;
  if (x.interrupted) return o;  // no outcome written: the run is made again next time
  if (x.killed) {
    o.state = "hung";
    o.detail = x.stalled ? "wrote no progress for " + str("{:.0f}", kStall) + " s: killed"
                         : "neither finished nor stopped on a check within " + str("{:.0f}", limit) + " s: killed";
  } else if (rc == impact::kExitOk) {
    o.state = "ok";
    o.detail = r.solver == "sph" ? find_line(r.dir / "stdout.txt", "CT ") : find_line(r.dir / "case" / "COMPLETE", "CT");
  } else if (rc == impact::kExitBadScene || rc == impact::kExitUsage) {
    o.state = "refused";
    o.detail = find_line(r.dir / "stderr.txt", "");
  } else {
    o.state = "failed";
    if (r.solver == "sph") {
      o.detail = find_line(r.dir / "stderr.txt", "failed:");
      if (const auto at = o.detail.rfind("failed: "); at != std::string::npos) o.detail = o.detail.substr(at + 8);
    } else {
      const fs::path checks = r.dir / "case" / "log.checks";
      o.detail = fs::exists(checks) ? find_line(checks, "") : find_line(r.dir / "stderr.txt", "");
    }
    if (o.detail.empty()) o.detail = "exit " + std::to_string(rc) + ", no message";
  }
  std::ofstream f(r.dir / "outcome.txt");
  f << o.state << "\n" << o.ct_s << " " << o.detail << "\n";
  impact::plan::write_stamp(spec(r), r.stamp);
  return o;
}


}  // namespace impact::study
