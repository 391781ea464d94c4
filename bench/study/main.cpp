/// \file study.cpp
/// \brief The speed/accuracy study: runs both solvers over the knobs of a
///        plan (bench/study.toml), measures each run against the analytic
///        references, and writes the trade, the convergence orders, the cost
///        of each physics term and the stability map.
///
///   study --plan FILE --out DIR [--quick] [--budget S] [--np N] [--threads N]
///         [--cores N] [--dry-run]
/// Exit: 0 done; 1 a run hung or a finished run could not be read (the
/// tables are written all the same), or a run could not be started; 2 a bad
/// command line; 4 a plan that cannot be read or makes no sense.
///
/// The whole budget is stated before the first run (a CT estimate per run
/// from the scene's particle or cell count and its step estimate); runs
/// beyond it are skipped and listed. A run already in DIR/runs/ with the same
/// scene text and settings is kept. The runs share the cores: each takes
/// its OpenFOAM ranks or SPH threads (1 by default, so two runs go at once
/// on 2 cores: the short runs of the study gain nothing from a second core
/// of their own), a sweep that stops at its first failure keeps its order.
/// Each run is the solver's own command
/// (`sph run`, foam_case/Allrun), so a run that fails is stopped by the
/// solver's own checks; the study records which check fired and when. A run
/// that neither finishes nor stops on a check is recorded as "hung" (a bug
/// of the solver, not a result) when it writes no progress for 5 min (the
/// SPH reports every 2 s, the OpenFOAM case every 10 s, however loaded the
/// machine), or, as a backstop, past 20 x its estimate + 10 min.
#include "study.hpp"

using namespace impact::study;

int main(int argc, char** argv) {
  CLI::App app{"The speed/accuracy study of both solvers (see bench/study.toml)"};
  std::string plan_file, out_dir;
  bool quick = false;
  std::optional<double> budget;
  Tools tools;
  app.add_option("--plan", plan_file, "The study plan (TOML)")->required();
  app.add_option("--out", out_dir, "Results folder (runs/ and the tables)")->required();
  app.add_flag("--quick", quick, "The plan's reduced grid and budget");
  bool dry_run = false;
  app.add_flag("--dry-run", dry_run, "State the plan and its budget, run nothing");
  app.add_option("--budget", budget, "Budget of the runs' wall-clock time [s] (their CT estimates over the cores), instead of the plan's")->check(CLI::PositiveNumber);
  app.add_option("--np", tools.np, "MPI ranks of each OpenFOAM run (default 1)")->check(CLI::PositiveNumber);
  int threads = 1;
  app.add_option("--threads", threads, "Threads of each SPH run (default 1)")->check(CLI::Range(1, 1024));
  int cores = impact::plan::machine_cores();
  app.add_option("--cores", cores, "Cores the runs share: a run starts once its ranks or threads are free "
                                   "(default: the cores this process may run on)")
      ->check(CLI::Range(1, 1024));
  std::string launcher_name = "local";
  std::vector<std::string> slurm_args;
  app.add_option("--launcher", launcher_name, "Where the runs run: local (child processes) or slurm (one sbatch job per run)")
      ->check(CLI::IsMember({"local", "slurm"}));
  app.add_option("--slurm-arg", slurm_args, "A further sbatch option for every job (e.g. --partition=compute); repeatable")
      ->allow_extra_args(false);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? impact::kExitOk : impact::kExitUsage;
  }
  const fs::path build = std::getenv("IMPACT_BUILD_DIR") ? fs::path(std::getenv("IMPACT_BUILD_DIR")) : fs::path(IMPACT_BUILD_DIR);
  tools.sph = fs::absolute(build / "sph" / "sph");
  tools.foam_allrun = fs::path(IMPACT_SOURCE_DIR) / "foam_case" / "Allrun";
  impact::plan::catch_interrupts();
  impact::plan::Launcher launcher;
  launcher.kind = impact::plan::launcher_kind(launcher_name);
  launcher.extra = slurm_args;
  try {
    const fs::path out = fs::absolute(out_dir);
    fs::create_directories(out);
    Plan p = read_plan(plan_file, out, quick, budget);
    std::vector<Measured> M(p.runs.size());

    // The budget, up front.
    double planned = 0.;
    std::printf("study: %zu runs (%s); CT estimate per run from particle/cell count x steps\n", p.runs.size(),
                quick ? "quick" : "full");
    std::printf("%-22s %-28s %-6s %10s  %s\n", "group", "run", "solver", "estimate", "plan");
    for (std::size_t k = 0; k < p.runs.size(); ++k) {
      const Run& r = p.runs[k];
      std::string plan;
      if (!r.refused.empty()) {
        M[k].outcome = {"refused", 0., r.refused};
        plan = "refused by the scene";
      } else if (const Outcome o = read_outcome(r); o.state != "not run") {
        M[k].outcome = o;
        plan = "kept (" + o.state + ")";
      } else if (r.same_as) {
        const Run& f = p.runs[*r.same_as];
        if (M[*r.same_as].outcome.state == "skipped") M[k].outcome = M[*r.same_as].outcome;
        plan = M[k].outcome.state == "skipped" ? "skipped (as " + f.group + " " + f.label + ")"
                                               : "the same run as " + f.group + " " + f.label;
      } else if ((planned + r.est_s) / cores > p.budget_s) {
        M[k].outcome = {"skipped", 0., "estimate " + str("{:.0f}", r.est_s) + " s beyond the budget of " +
                                           str("{:.0f}", p.budget_s) + " s"};
        plan = "skipped (over budget)";
      } else {
        planned += r.est_s;
        plan = "run";
      }
      std::printf("%-22s %-28s %-6s %8.0f s  %s\n", r.group.c_str(), r.label.c_str(), r.solver.c_str(), r.est_s,
                  plan.c_str());
    }
    std::printf("study: budget %.0f s; runs to make: estimate %.0f s of CT, %.0f s on %d core(s)\n", p.budget_s,
                planned, planned / cores, cores);
    std::fflush(stdout);
    if (dry_run) return impact::kExitOk;

    // The runs, as jobs of one pool on the cores: each takes its ranks or
    // threads; a sweep that stops at its first failure runs in order (each of
    // its runs waits for the one before), and the jobs are listed longest
    // chain first, so that no long run is left to end alone.
    const auto t0 = std::chrono::steady_clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    std::mutex print;
    static const std::string kSweepFailed = "the sweep failed at an earlier value";
    double done_est = 0.;
    int made = 0;
    // A run made once for several of the plan's (same_as) waits for the first.
    struct Link {
      std::size_t run;
      std::optional<std::size_t> before;  ///< the run before it in a sweep that stops at a failure
      double chain_s = 0.;                ///< its estimate and those of the runs that wait for it
    };
    std::vector<Link> links;
    for (const Group& G : p.groups) {
      const std::size_t first = links.size();
      for (std::size_t i = 0; i < G.runs.size(); ++i) {
        const std::size_t k = G.runs[i];
        if (!G.until_failure && M[k].outcome.state != "not run") continue;
        links.push_back({k, G.until_failure && i > 0 ? std::optional{G.runs[i - 1]} : std::nullopt});
      }
      double rest = 0.;  // a sweep's runs, from its last
      for (std::size_t j = links.size(); j-- > first;) {
        const std::size_t k = links[j].run;
        const double own = M[k].outcome.state == "not run" && !p.runs[k].same_as ? p.runs[k].est_s : 0.;
        rest = G.until_failure ? rest + own : own;
        links[j].chain_s = rest;
      }
    }
    std::stable_sort(links.begin(), links.end(), [](const Link& a, const Link& b) { return a.chain_s > b.chain_s; });
    std::vector<std::size_t> job_of(p.runs.size(), links.size());
    for (std::size_t j = 0; j < links.size(); ++j) job_of[links[j].run] = j;
    // A run is measured as soon as it ends, on the core its solver leaves,
    // one at a time (the HDF5 library is not thread-safe); a run made once
    // for two of the plan's is read once.
    std::mutex measuring;
    std::vector<char> measured(p.runs.size(), 0);
    const auto measure_run = [&](std::size_t k) {
      const std::lock_guard g(measuring);
      measured[k] = 1;
      if (M[k].outcome.state != "ok" || p.runs[k].kind == "stability") return;
      if (const auto f = p.runs[k].same_as; f && measured[*f] && M[*f].outcome.state == "ok" &&
                                            p.runs[*f].kind != "stability" && p.runs[*f].term == p.runs[k].term) {
        M[k].metrics = M[*f].metrics;
        M[k].measure_error = M[*f].measure_error;
        return;
      }
      try {
        M[k].metrics = measure(p.runs[k]);
      } catch (const std::exception& e) {
        M[k].measure_error = e.what();
      }
    };
    std::vector<impact::plan::Job> jobs;
    for (const Link& l : links) {
      const Run& r = p.runs[l.run];
      impact::plan::Job job;
      job.cores = r.solver == "sph" ? threads : tools.np;
      if (l.before) job.after.push_back(job_of[*l.before]);
      if (r.same_as && job_of[*r.same_as] < links.size()) job.after.push_back(job_of[*r.same_as]);
      job.work = [&, k = l.run, before = l.before] {
        if (before) {
          const auto& st = M[*before].outcome.state;
          const bool failed_before = st == "failed" || st == "hung" || st == "refused" ||
                                     (st == "not run" && M[*before].outcome.detail == kSweepFailed);
          if (failed_before && M[k].outcome.state != "refused") {
            M[k].outcome = {"not run", 0., kSweepFailed};
            return;
          }
        }
        if (M[k].outcome.state != "not run" || impact::plan::interrupted()) return;
        const Run& run = p.runs[k];
        if (run.same_as && M[*run.same_as].outcome.state != "not run") {  // made (or kept) as the first
          const std::lock_guard g(print);
          M[k].outcome = M[*run.same_as].outcome;
          return;
        }
        {
          const std::lock_guard g(print);
          std::printf("study: [%.0f s] %s %s (%s, estimate %.0f s) started\n", elapsed(), run.group.c_str(),
                      run.label.c_str(), run.solver.c_str(), run.est_s);
          std::fflush(stdout);
        }
        const Outcome o = execute(run, tools, launcher, threads);
        {
          const std::lock_guard g(print);
          M[k].outcome = o;
          if (impact::plan::interrupted()) return;
          done_est += run.est_s;
          ++made;
          const double el = elapsed();
          std::printf("study: [%.0f s, ETA %.0f s] %s %s: %s in %.1f s%s\n", el,
                      done_est > 0. ? (planned - done_est) * el / done_est : planned - done_est, run.group.c_str(),
                      run.label.c_str(), o.state.c_str(), o.ct_s, o.state == "ok" ? "" : (": " + o.detail).c_str());
          std::fflush(stdout);
        }
        measure_run(k);
      };
      jobs.push_back(std::move(job));
    }
    std::printf("study: the runs share %d core(s): each OpenFOAM run on %d rank(s), each SPH run on %d "
                "thread(s), as many at once as the cores hold\n", cores, tools.np, threads);
    std::fflush(stdout);
    impact::plan::run_pool(jobs, cores);
    if (impact::plan::interrupted()) {
      std::printf("study: interrupted; the runs done are kept for the next call\n");
      return impact::kExitFailed;
    }
    const double spent = elapsed();

    // Metrics of every finished run not measured as it ended (those kept from an earlier call).
    for (std::size_t k = 0; k < p.runs.size(); ++k)
      if (!measured[k]) measure_run(k);
    relative_metrics(p, M);

    std::ostringstream conv_md, cost_md;
    impact::compare::write_file(out / "trade.csv", trade_csv(p, M));
    impact::compare::write_file(out / "convergence.csv", convergence_csv(p, M, conv_md));
    impact::compare::write_file(out / "cost.csv", cost_csv(p, M, cost_md));
    impact::compare::write_file(out / "stability.csv", stability_csv(p, M));
    {
      std::ostringstream o;
      o << "group,run,solver,kind,estimate_s,ct_s,state,detail,dir\n";
      for (std::size_t k = 0; k < p.runs.size(); ++k) {
        const Run& r = p.runs[k];
        o << csv_quote(r.group) << "," << csv_quote(r.label) << "," << r.solver << "," << r.kind << ","
          << number(r.est_s, 4) << "," << number(M[k].outcome.ct_s, 4) << "," << M[k].outcome.state << ","
          << csv_quote(M[k].outcome.detail) << "," << csv_quote(fs::relative(r.dir, out).string()) << "\n";
      }
      impact::compare::write_file(out / "runs.csv", o.str());
    }
    figures(p, M, out);
    study_md(p, M, conv_md, cost_md, out, planned / cores, spent,
             fmt::format("the runs of this call sharing {} core(s), each OpenFOAM run on {} rank(s) and each SPH "
                         "run on {} thread(s), as many at once as the cores hold",
                         cores, tools.np, threads));
    int hung = 0, unreadable = 0;
    for (const auto& m : M) {
      hung += m.outcome.state == "hung";
      unreadable += !m.measure_error.empty();
    }
    std::printf("study: %d runs made in %.0f s; %s/study.md, trade.csv, pareto.png, convergence.csv, cost.csv, "
                "stability.csv, stability.png written\n", made, spent, out.c_str());
    if (hung || unreadable) {
      std::fprintf(stderr, "study: %d run(s) hung and %d finished run(s) could not be read (see runs.csv)\n", hung,
                   unreadable);
      return impact::kExitFailed;
    }
    return impact::kExitOk;
  } catch (const PlanError& e) {
    std::fprintf(stderr, "study: %s\n", e.what());
    return impact::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "study: %s\n", e.what());
    return impact::kExitFailed;
  }
}
