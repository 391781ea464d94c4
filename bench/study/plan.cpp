/// \file plan.cpp
/// \brief The plan (bench/study.toml): its groups and runs, each with its overrides, CT estimate, stamp and folder.
#include "study.hpp"

namespace impact::study {

// CT of a run on one core beside another run (the study's default: two at
// once on the 2-core machine), fitted to the full study's runs. The SPH's
// cost per particle-step grows with the pairs (the kernel's support area:
// 4 h^2 over the paper kernel's (2.6 d0)^2) and with shifting, whose sums
// ride on every corrector pass (every particle, or those in tension: none
// before the acoustic phase ends); an OpenFOAM run adds its set-up (mesh,
// fields, decomposition).
constexpr double kSphPerParticleStep = 2.4e-7;
constexpr double kShiftingAll = 1.3;      // fitted to the jet's runs (1110 ns a particle-step against 545 by the support alone, on fewer steps than estimated)
constexpr double kShiftingTension = 1.8;  // the short term: 410-440 ns against 230-250 in the very short
constexpr double kFoamPerCellStep = 1.27e-6;
constexpr double kInterFoamPerCellStep = 0.72e-6;
constexpr double kFoamSetup = 6.;

std::string slug(const std::string& s) {
  std::string o;
  for (char c : s) o += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_';
  return o;
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream b;
  b << f.rdbuf();
  return b.str();
}

std::string str(fmt::format_string<double> f, double v) { return fmt::vformat(f, fmt::make_format_args(v)); }

std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

[[noreturn]] void plan_error(const fs::path& plan, const std::string& what) {
  throw PlanError(plan.string() + ": " + what);
}

/// The overrides a term adds: the very short term ends at 1.45 h0/c0 of the
/// run's own c0, its field peak read at 0.84 h0/c0; the short term runs to
/// 0.01 s; the long term keeps the scene's end.
std::vector<std::string> term_sets(const std::string& term, const impact::scene::Scene& s) {
  const double tA = s.acoustic_time();
  if (term == "very_short")
    return {"run.end_time=" + number(1.45 * tA, 6), "run.snapshot_times=[" + number(0.84 * tA, 6) + "]"};
  if (term == "short")
    return {"run.end_time=0.01",
            "run.snapshot_times=[" + (0.84 * tA < 0.01 ? number(0.84 * tA, 6) + ", " : std::string{}) + "0.01]"};
  return {};
}

double estimate(const Run& r, const impact::scene::Scene& s) {
  if (r.solver == "sph") {
    const double n = static_cast<double>(s.sph_particle_count() + s.sph_inflow_count());
    const double support = 2. * s.sph.h_over_d0 / 2.6;
    double shifting = 1.;
    if (s.physics.shifting)
      shifting = s.sph.shifting_scope == impact::scene::ShiftingScope::all ? kShiftingAll
                 : s.run.end_time > 2. * s.acoustic_time()                  ? kShiftingTension
                                                                            : 1.;
    return n * (s.run.end_time / s.sph_dt_estimate()) * kSphPerParticleStep * support * support * shifting + 1.;
  }
  const double cells = (s.geometry.L / s.foam.cell) * (s.geometry.height / s.foam.cell);
  if (s.physics.compressible) return cells * (s.run.end_time / s.foam_dt()) * kFoamPerCellStep + kFoamSetup;
  // interFoam: graded rows above the water, the step from maxCo on the
  // fastest water (about 2 sqrt(g h0) + 2.5 v0 in the run-up)
  const double u = 2. * std::sqrt(s.fluid.g * s.geometry.h0) + 2.5 * s.geometry.v0;
  return 0.7 * cells * (s.run.end_time / (s.foam.courant * s.foam.cell / u)) * kInterFoamPerCellStep + kFoamSetup;
}

Plan read_plan(const fs::path& file, const fs::path& out, bool quick, std::optional<double> budget) {
  toml::table t;
  try {
    t = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    plan_error(file, std::string("TOML error: ") + std::string(e.description()));
  }
  Plan p;
  std::map<std::string, std::size_t> first_of;  // a stamp's first run
  const double b = t["budget"][quick ? "quick_s" : "full_s"].value_or(-1.);
  if (b <= 0.) plan_error(file, std::string("[budget] ") + (quick ? "quick_s" : "full_s") + " missing or not positive");
  p.budget_s = budget.value_or(b);
  const auto* groups = t["group"].as_array();
  if (!groups || groups->empty()) plan_error(file, "no [[group]]");
  auto strings = [&](const toml::node_view<const toml::node> n, const std::string& where) {
    std::vector<std::string> v;
    if (!n) return v;
    const auto* a = n.as_array();
    if (!a) plan_error(file, where + ": expected a list of strings");
    for (const auto& e : *a) {
      if (!e.is_string()) plan_error(file, where + ": expected a list of strings");
      v.push_back(*e.value<std::string>());
    }
    return v;
  };
  for (const auto& gn : *groups) {
    const auto* gt = gn.as_table();
    if (!gt) plan_error(file, "[[group]] is not a table");
    const toml::node_view<const toml::node> g{gt};
    Group G;
    G.name = g["name"].value_or(std::string{});
    const std::string where = "group '" + G.name + "'";
    G.solver = g["solver"].value_or(std::string{});
    G.term = g["term"].value_or(std::string{});
    G.kind = g["kind"].value_or(std::string{});
    G.knob = g["knob"].value_or(std::string{});
    G.unit = g["unit"].value_or(std::string{});
    G.convergence = g["convergence"].value_or(false);
    G.until_failure = g["until_failure"].value_or(false);
    if (G.name.empty()) plan_error(file, "a [[group]] without a name");
    if (G.solver != "sph" && G.solver != "foam") plan_error(file, where + ": solver must be \"sph\" or \"foam\"");
    if (G.term != "very_short" && G.term != "short" && G.term != "long")
      plan_error(file, where + ": term must be \"very_short\", \"short\" or \"long\"");
    if (G.kind != "trade" && G.kind != "cost" && G.kind != "stability")
      plan_error(file, where + ": kind must be \"trade\", \"cost\" or \"stability\"");
    if (!G.unit.empty() && G.unit != "cell/c0") plan_error(file, where + ": unit must be \"cell/c0\"");
    const fs::path scene = fs::weakly_canonical(file.parent_path() / g["scene"].value_or(std::string{}));
    if (!fs::is_regular_file(scene)) plan_error(file, where + ": no scene file " + scene.string());
    const auto base = strings(g["set"], where + " set");

    // The runs: (label, value, overrides)
    struct Item {
      std::string label;
      std::optional<double> value;
      std::vector<std::string> sets;
    };
    std::vector<Item> items;
    if (const auto* vals = g["values"].as_array()) {
      if (G.knob.empty()) plan_error(file, where + ": values without a knob");
      for (const auto& v : *vals) {
        const auto x = v.value<double>();
        if (!x) plan_error(file, where + ": values must be numbers");
        items.push_back({G.knob + "=" + number(*x, 6), *x, {}});
      }
    } else if (const auto* vars = g["variants"].as_array()) {
      for (const auto& v : *vars) {
        const auto* a = v.as_array();
        if (!a || a->empty() || !(*a)[0].is_string()) plan_error(file, where + ": a variant is [label, sets...]");
        Item it{*(*a)[0].value<std::string>(), std::nullopt, {}};
        for (std::size_t k = 1; k < a->size(); ++k) {
          if (!(*a)[k].is_string()) plan_error(file, where + ": a variant's sets are strings");
          it.sets.push_back(*(*a)[k].value<std::string>());
        }
        items.push_back(std::move(it));
      }
    } else {
      plan_error(file, where + ": neither values nor variants");
    }
    if (quick) {
      std::vector<Item> kept;
      if (const auto* q = g["quick"].as_array()) {
        for (const auto& e : *q)
          for (const auto& it : items)
            if ((e.is_number() && it.value && std::abs(*it.value - *e.value<double>()) < 1e-12 * std::abs(*it.value)) ||
                (e.is_string() && it.label == *e.value<std::string>()))
              kept.push_back(it);
      }
      items = std::move(kept);
    }
    for (const auto& it : items) {
      Run r;
      r.group = G.name;
      r.label = it.label;
      r.solver = G.solver;
      r.term = G.term;
      r.kind = G.kind;
      r.knob = G.knob.empty() ? "variant" : G.knob;
      r.scene = scene;
      r.value = it.value;
      r.sets = base;
      r.sets.insert(r.sets.end(), it.sets.begin(), it.sets.end());
      try {
        if (it.value) {
          double v = *it.value;
          if (G.unit == "cell/c0") {  // the step in units of the run's cell / c0
            const auto s0 = impact::scene::load(scene, r.sets);
            v *= s0.foam.cell / s0.fluid.c0;
          }
          r.sets.push_back(G.knob + "=" + number(v, 10));
        }
        const auto s1 = impact::scene::load(scene, r.sets);
        for (auto& x : term_sets(G.term, s1)) r.sets.push_back(x);
        const auto s = impact::scene::load(scene, r.sets);
        if (G.solver == "foam") r.refused = s.foam_refusal();
        r.resolution = G.solver == "sph" ? s.sph.d0 : s.foam.cell;
        r.end_time = s.run.end_time;
        r.cells_over_h0 = s.geometry.h0 / s.foam.cell;
        r.est_s = estimate(r, s);
      } catch (const std::exception& e) {
        r.refused = e.what();
      }
      r.dir = out / "runs" / slug(G.name) / slug(it.label);
      r.stamp = impact::plan::stamp(spec(r));
      if (r.refused.empty()) {
        if (const auto [at, fresh] = first_of.try_emplace(r.stamp, p.runs.size()); !fresh) {
          r.same_as = at->second;
          r.dir = p.runs[at->second].dir;
        }
      }
      G.runs.push_back(p.runs.size());
      p.runs.push_back(std::move(r));
    }
    p.groups.push_back(std::move(G));
  }
  return p;
}


}  // namespace impact::study
